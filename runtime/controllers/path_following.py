"""Dynamic path following of a differential-drive robot (Sarkar, Yun & Kumar; paper 000).

One controller for one member or ten thousand: :class:`PathFollowing` evaluates a control
instant for N >= 1 members at once (one row each; a single run is a batch of one).

Outputs (generated kernel ``<family>_law``, block ``output``): the look-ahead distance to
the path y1 (eq. 14 or 25) and a speed output y2 (eq. 17, or the modified eq. 29).
Input-output linearization through the decoupling matrix Phi (the law's blocks
``designed``, ``accelerations``, ``tau``; derive/emit/law.py):

    [y1'', y2'] = drift + Phi u,   u = eta',    tau = M' u + V'

with the designed error dynamics (eq. 20-21; Table 1: k1 = 40, k2 = 400, k3 = 4)

    v1 = -k1 y1' - k2 y1,     v2 = y2d' - k3 (y2 - y2d),     u = Phi^-1 (v - drift).

The OCR of eq. (20) reads "-k1 y1 - k2 y1'"; we read v1 = -k1 y1' - k2 y1, which with
Table 1's gains is a critically damped double pole at -20 (the other reading, s^2 + 400 s +
40, is badly overdamped).

What the controller knows of the robot is what its model file declares (runtime/package/layout.py):
the observables ``heading``, the points ``axle`` (wheel-axis centre) and ``lookahead``,
``heading_turn`` (dq of a unit heading turn at fixed position, along which the det Phi
factors are measured, runtime/singularity.py) and the output families ``circle``, ``line``,
``circle_modified``, ``line_modified`` with constants [centre x, centre y, radius] and
[A, B, C] (+ [a1, a2] for the modified ones).

Options, each switched by one scenario flag so the paper's comparisons are one code path:

* ``temporary_path``: the temporary path generator of section 3 (:mod:`runtime.temporary_path`);
* ``modified_output``: y2 = a1 c b (eta1 + eta2) + a2 (1 - a1) c b (eta1 - eta2) (eq. 29),
  a1 = max((1 + xi . u) / 2, a1_min) (eq. 30 with the lower bound of eq. 32-36),
  a2 = sign((u x xi) . k) (eq. 31, see below), u the unit heading and xi the unit path
  direction; a1 and a2 are computed at each control instant and held over the period.
  Where xi is taken (the paper does not say): for a1 at the point of the active path
  closest to the wheel-axis centre (in steady state on a circle the heading is tangent to
  the axle's concentric circle, so a1 = 1 and y2 = v exactly; at the look-ahead point's
  closest point xi differs from u by the chord angle, leaving a1 < 1 and a permanent speed
  error of ~0.7 % on R = 1 m); for a2 at the point closest to the look-ahead point, where
  its sign flips exactly when the heading's component alpha along P_L - P_f vanishes, so
  det Phi stays continuous (with the axle's xi, a2 would flip while alpha != 0 and det Phi
  would jump in sign without Phi being singular).

Sign of a2. The OCR reads a2 = sign((xi x u) . k). With the paper's own conventions
(phi = c (theta_r - theta_l), so eta1 > eta2 turns the robot counter-clockwise) that choice
makes y2 = y2d > 0 turn the robot *away* from the path direction when it is nearly reversed
(a1 ~ 0, y2 ~ a2 b phi'), so it chatters about the reversed heading; the opposite order
(u x xi) turns it towards xi, which is what eq. (31) says a2 is for ("the direction in which
the platform has to move"). We use sign((u x xi) . k); see docs/path-following.md.

The controller is a pure function of (state, memory): :meth:`PathFollowing.step` returns
the torques, a new :class:`Memory` and the instant's :class:`Sample` and mutates nothing.
Rare decisions (a segment change, generating a temporary path) are taken per row by the
scalar :meth:`runtime.paths.Path.advance` and :func:`runtime.temporary_path.generate`.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

import numpy as np

from runtime.config import ScenarioError
from runtime.integrate import StopRun
from runtime.package import layout
from runtime.paths import Path, Primitive, kernel_constants, project
from runtime.singularity import (
    TORQUE,
    DetFactors,
    SingularityMonitor,
    solve_rows,
)
from runtime.temporary_path import (
    GeneratorOptions,
    TemporaryPath,
    arc_to,
    generate,
    trigger_threshold,
)

__all__ = ["DIAG", "Gains", "Member", "Memory", "Options", "PathFollowing", "Sample", "SingleRun",
           "require"]

#: Names of the diagnostics vector of a single run (:meth:`Sample.diag`).
DIAG = (
    "y1",              # look-ahead distance to the desired path [m]
    "y1_active",       # output y1 of the active (desired or temporary) path [m]
    "y1_dot_active",   # its rate [m/s]
    "y2_active",       # speed output (forward speed or modified) [m/s]
    "det_phi",         # det of the decoupling matrix
    "cond_phi",        # its 2-norm condition number
    "mode",            # 0 desired path, 1 temporary path
    "segment",         # active segment of the desired path
    "case",            # temporary path case (1, 2, 3), 0 when none
    "a1",              # modified output weight (1 without the modified output)
    "a2",              # modified output turning side
    "v1",              # designed y1'' [m/s^2]
    "v2",              # designed y2' [m/s^2]
)

#: Path-following families: (primitive family, modified output) -> output family name.
FAMILIES = {(base, mod): base + ("_modified" if mod else "")
            for base in ("circle", "line") for mod in (False, True)}

#: Observables path following reads (declared by the model file): the controller's, and
#: the forward speed of the run metrics.
OBSERVABLES = ("heading", "axle", "lookahead", "forward_speed")


@dataclass(frozen=True)
class Gains:
    """Linear gains of the designed error dynamics (Table 1: 40, 400, 4)."""

    k1: float = 40.0
    k2: float = 400.0
    k3: float = 4.0


@dataclass(frozen=True)
class Options:
    """Controller switches and settings.

    Attributes
    ----------
    speed : float
        Desired speed y2d [m/s] (constant, so y2d' = 0).
    temporary_path : bool
        Use the temporary path generator.
    modified_output : bool
        Use the modified speed output (eq. 29-31).
    a1_min : float
        Lower bound on a1 (positive).
    generator : GeneratorOptions
    monitor : SingularityMonitor
    """

    speed: float = 1.0
    temporary_path: bool = False
    modified_output: bool = False
    a1_min: float = 0.1
    generator: GeneratorOptions = GeneratorOptions()
    monitor: SingularityMonitor = SingularityMonitor()


@dataclass(frozen=True)
class Member:
    """One member's controller: its model parameters, desired path, gains and options."""

    p: np.ndarray
    path: Path
    gains: Gains = Gains()
    options: Options = Options()


# The controller's discrete state, one entry per row: the active segment and its desired
# primitive (kind, a, b, c, d as runtime.paths.project takes it, and its generator
# trigger), the temporary circle (flag, centre, radius, sense, polar angle of its tangent
# point, case) and the arc sigma still to travel on it, the modified-output weights, det Phi
# at the previous instant on the same path (nan after a switch), and the counters.
_FIELDS = ("segment", "dk", "da", "db", "dc", "dd", "dthr",
           "temp", "tx", "ty", "tR", "ts", "t_angle", "case", "sigma",
           "a1", "a2", "det_prev", "n_temporary", "n_hand_back")
_DESIRED = slice(_FIELDS.index("dk"), _FIELDS.index("dd") + 1)     # a primitive's row
_TEMPORARY = slice(_FIELDS.index("temp"), _FIELDS.index("case") + 1)


class Memory:
    """The controller's discrete state over the rows (fields: ``_FIELDS``, each an array).

    ``temps`` holds each row's :class:`TemporaryPath` (None when on the desired path).
    """

    __slots__ = ("a", "temps", "active")  # active: the instant's active primitive, once known

    def __init__(self, a: np.ndarray, temps: list[TemporaryPath | None]):
        self.a = a
        self.temps = temps
        self.active: tuple[Any, ...] | None = None  # the active primitive, once computed

    def copy(self) -> Memory:
        return Memory(self.a.copy(), list(self.temps))

    def keep(self, sel: np.ndarray) -> Memory:
        """The rows ``sel`` (indices)."""
        temps = self.temps
        return Memory(self.a[:, sel], [temps[i] for i in sel.tolist()])

    def __len__(self) -> int:
        return self.a.shape[1]


def _field(i: int) -> property:
    def get(self: Memory) -> np.ndarray:
        return self.a[i]

    def put(self: Memory, v: Any) -> None:
        self.a[i] = v

    return property(get, put)


for _i, _name in enumerate(_FIELDS):
    setattr(Memory, _name, _field(_i))


@dataclass
class Sample:
    """What a control instant computed, per row (arrays of shape (rows,))."""

    y1: np.ndarray          # look-ahead distance to the desired path
    y: np.ndarray           # (rows, 3): y1, y2, y1_dot of the active family
    det: np.ndarray
    cond: np.ndarray
    v1: np.ndarray
    v2: np.ndarray
    mem: Memory = field(repr=False)
    obs: layout.Values | None = field(default=None, repr=False)  # observables (controller's p)

    def diag(self, i: int = 0) -> np.ndarray:
        """Row ``i`` as the :data:`DIAG` vector."""
        m = self.mem
        return np.array([self.y1[i], self.y[i, 0], self.y[i, 2], self.y[i, 1], self.det[i],
                         self.cond[i], m.temp[i], m.segment[i], m.case[i], m.a1[i], m.a2[i],
                         self.v1[i], self.v2[i]])


class _Rows:
    """Per-row settings (arrays over the rows); :meth:`keep` drops rows from all of them."""

    def keep(self, sel: np.ndarray) -> None:
        for k, v in vars(self).items():
            setattr(self, k, v[sel])


class _Family:
    """An output family's generated law ``<family>_law`` (derive/emit/law.py): kernel,
    batch entry, and the columns of its blocks."""

    def __init__(self, K: ModuleType, fam: str):
        name = f"{fam}_law"
        b = layout.blocks(K, name)
        self.name = fam
        self.fn = getattr(K, name)
        self.fb = getattr(K, name + "_batch", None)
        self.width = layout.width(K, name)
        self.nc = len(layout.family(K, fam).constants)
        out = b["output"]
        self.y = [out.offset + layout.entry(K, name, n) for n in ("y1", "y2", "y1_dot")]
        self.v, self.factors, self.tau = b["designed"].cols, b["factors"].cols, b["tau"].cols
        self.det, self.cond = b["det"].offset, b["cond"].offset


#: Kernel modules that passed :func:`require` (a sweep builds thousands of setups on one
#: module: checked once).
_SATISFIED: set[ModuleType] = set()


def require(K: ModuleType) -> None:
    """Raise a :class:`ScenarioError` unless the model ``K`` declares what path following
    reads: the observables of :data:`OBSERVABLES`, ``heading_turn`` and the four families."""
    if K in _SATISFIED:
        return
    _require(K)
    _SATISFIED.add(K)


def _require(K: ModuleType) -> None:
    model = getattr(K, "MANIFEST", {}).get("model", "?")
    if "observables" not in getattr(K, "KERNELS", {}):
        raise ScenarioError(f"plant.model = {model!r}: declares no observables; path following "
                            f"needs {', '.join(OBSERVABLES)} (docs/adding-a-robot.md, 'What "
                            "the runtime reads')")
    layout.Observables(K).require(*OBSERVABLES)
    for fam in FAMILIES.values():
        if fam not in layout.families(K):
            raise ScenarioError(f"plant.model = {model!r}: has no '{fam}' output family; path "
                                "following needs circle, line, circle_modified and "
                                "line_modified (docs/adding-a-robot.md)")
    for (_, mod), fam in FAMILIES.items():
        if f"{fam}_law" not in getattr(K, "KERNELS", {}):
            raise ScenarioError(f"plant.model = {model!r}: has no generated '{fam}_law' kernel "
                                "(run `make derive`)")
        n = len(layout.family(K, fam).constants)
        if n != (5 if mod else 3):
            raise ScenarioError(f"plant.model = {model!r}: family '{fam}' takes {n} constants; "
                                "path following passes [centre x, centre y, radius] or [A, B, "
                                "C]" + (", then [a1, a2]" if mod else ""))
    if not hasattr(K, "heading_turn"):
        raise ScenarioError(f"plant.model = {model!r}: declares no pose map, so no "
                            "heading_turn kernel (docs/adding-a-robot.md, 'What the runtime "
                            "reads')")


class PathFollowing:
    """Sarkar-Yun-Kumar dynamic path following with the options of paper 000, over rows.

    Parameters
    ----------
    kernels : module
        Generated kernels of the controller's model (``runtime.package.kernels.load``).
    members : sequence of Member
        One per row.
    """

    def __init__(self, kernels: ModuleType, members: Sequence[Member]):
        K = self.K = kernels
        require(K)
        self.members = list(members)
        self.state = layout.state(K)
        self.obs = layout.Observables(K)
        self._fam = {key: _Family(K, fam) for key, fam in FAMILIES.items()}
        self._nc = {f.name: f.nc for f in self._fam.values()}
        self._turn = (K.heading_turn, getattr(K, "heading_turn_batch", None),
                      layout.width(K, "heading_turn"))
        self._obs = (K.observables, getattr(K, "observables_batch", None),
                     layout.width(K, "observables"))
        ms = self.members
        r = self.rows = _Rows()
        r.member = np.arange(len(ms))
        r.p = np.array([m.p for m in ms], dtype=float)
        for k in ("k1", "k2", "k3"):
            setattr(r, k, np.array([getattr(m.gains, k) for m in ms], dtype=float))
        r.speed = np.array([m.options.speed for m in ms], dtype=float)
        r.a1_min = np.array([m.options.a1_min for m in ms], dtype=float)
        r.gen = np.array([m.options.temporary_path for m in ms], dtype=bool)
        r.mod = np.array([m.options.modified_output for m in ms], dtype=bool)
        r.hand_back = np.array([m.options.generator.hand_back_angle for m in ms], dtype=float)
        for k in ("cond_max", "factor_min", "torque_max"):
            setattr(r, k, np.array([getattr(m.options.monitor, k) for m in ms], dtype=float))
        r.multi = np.array([len(m.path) > 1 for m in ms], dtype=bool)
        self._bufs: dict[str, np.ndarray] = {}
        self._modes()

    def __len__(self) -> int:
        return len(self.rows.member)

    def keep(self, sel: np.ndarray) -> None:
        """Drop the rows not in ``sel`` (indices; members that stopped)."""
        self.rows.keep(sel)
        self._modes()

    def subset(self, sel: np.ndarray) -> PathFollowing:
        """The controller of the rows ``sel`` only (this one unchanged): the rows the compiled
        stepper hands back at one instant (runtime/controllers/stepper.py)."""
        sub = copy.copy(self)
        sub.rows = copy.copy(self.rows)
        sub.rows.keep(sel)
        sub._bufs = {}
        sub._modes()
        return sub

    def _modes(self) -> None:
        """Which outputs the rows use: all the modified one, none, or some."""
        mod = self.rows.mod
        self._mod = (True,) if mod.all() else (False,) if not mod.any() else (False, True)

    def _split(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q, eta = self.state.split(X)
        return np.ascontiguousarray(q), np.ascontiguousarray(eta)

    # ------------------------------------------------------------------ memory
    def initial_memory(self) -> Memory:
        """Memory before the first instant: desired path, first segment, no temporary path."""
        n = len(self.members)
        a = np.zeros((len(_FIELDS), n))
        mem = Memory(a, [None] * n)
        mem.sigma = math.nan
        mem.det_prev = math.nan
        mem.a1 = 1.0
        mem.a2 = 1.0
        mem.tR = 1.0
        mem.ts = 1.0
        for i, m in enumerate(self.members):
            self._set_segment(mem, i, m.path.primitive(0), m.options.generator)
        return mem

    @staticmethod
    def _set_segment(mem: Memory, i: int, prim: Primitive, gen: GeneratorOptions) -> None:
        mem.a[_DESIRED, i] = prim.row
        mem.dthr[i] = trigger_threshold(prim, gen)

    @staticmethod
    def _active(mem: Memory) -> tuple[Any, ...]:
        """Active primitive per row, as :func:`runtime.paths.project` takes it."""
        if mem.active is None:
            T = mem.temp == 1.0
            if not T.any():
                mem.active = (mem.dk, mem.da, mem.db, mem.dc, mem.dd)
            else:
                mem.active = (np.where(T, 0.0, mem.dk), np.where(T, mem.tx, mem.da),
                              np.where(T, mem.ty, mem.db), np.where(T, mem.tR, mem.dc),
                              np.where(T, mem.ts, mem.dd))
        return mem.active

    def observables(self, q: np.ndarray, eta: np.ndarray) -> layout.Values:
        """The model's observables at the rows' states, with the controller's parameters."""
        return layout.Values(self._call("obs", *self._obs, q, eta, self.rows.p),
                             self.obs.blocks)

    # ------------------------------------------------------------------ decisions
    def decide(self, t: float, X: np.ndarray, mem: Memory,
               ) -> tuple[Memory, np.ndarray, layout.Values]:
        """Discrete decisions at a control instant: hand-back, segment, temporary path,
        a1 and a2. Returns the new memory, y1 to the desired path (look-ahead point) and the
        observables at ``X``."""
        r = self.rows
        q, eta = self._split(X)
        ob = self.observables(q, eta)
        phi = ob["heading"]
        px, py = ob.point("lookahead")
        mem = mem.copy()
        switched = np.zeros(len(mem), bool)
        T = mem.temp == 1.0
        if T.any():
            s_new = arc_to(mem.tx, mem.ty, mem.ts, mem.t_angle, px, py)
            back = T & ((s_new <= r.hand_back) | (s_new - mem.sigma > math.pi))
            mem.sigma = np.where(T, np.where(back, math.nan, s_new), mem.sigma)
            if back.any():
                T = T & ~back
                mem.temp = np.where(back, 0.0, mem.temp)
                mem.case = np.where(back, 0.0, mem.case)
                mem.n_hand_back = mem.n_hand_back + back
                switched |= back
                for i in np.flatnonzero(back):
                    mem.temps[i] = None
        free = ~T
        if r.multi.any():
            for i in np.flatnonzero(free & r.multi):
                m = self.members[r.member[i]]
                s = m.path.advance(int(mem.segment[i]), float(px[i]), float(py[i]))
                if s != mem.segment[i]:
                    mem.segment[i] = s
                    switched[i] = True
                    self._set_segment(mem, i, m.path.primitive(s), m.options.generator)
        y1, xix, xiy = project(mem.dk, mem.da, mem.db, mem.dc, mem.dd, px, py)
        cand = free & r.gen
        if cand.any():
            for i in np.flatnonzero(cand & (np.abs(y1) > mem.dthr)):
                m = self.members[r.member[i]]
                new = generate(m.path.primitive(int(mem.segment[i])), float(px[i]),
                               float(py[i]), float(phi[i]), m.options.generator)
                if new is None:
                    continue
                circ = new.circle
                mem.temps[i] = new
                mem.a[_TEMPORARY, i] = (1.0, circ.xf, circ.yf, circ.R, circ.sense,
                                  circ.angle_of(*new.tangent_point), new.case)
                mem.sigma[i] = new.sigma0
                mem.n_temporary[i] += 1
                switched[i] = True
                T[i] = True
        if True in self._mod:
            ux, uy = np.cos(phi), np.sin(phi)
            active = self._active(mem)
            ax, ay = ob.point("axle")
            # a1 from xi at the point closest to the wheel-axis centre, whose velocity is
            # along u: in steady state on the path xi0 = u, so a1 = 1 and y2 = v exactly.
            _, x0x, x0y = project(*active, ax, ay)
            a1 = np.maximum(0.5 * (1.0 + x0x * ux + x0y * uy), r.a1_min)
            # a2 from xi at the point closest to the look-ahead point: it flips where the
            # heading's component along (P_L - closest point) vanishes, which keeps det Phi
            # continuous (a2 * alpha = |alpha| up to the path's sense).
            if T.any():
                _, xix, xiy = project(*active, px, py)
            a2 = np.where(ux * xiy - uy * xix >= 0.0, 1.0, -1.0)  # (u x xi) . k
            if self._mod == (True,):
                mem.a1, mem.a2 = a1, a2
            else:
                mem.a1 = np.where(r.mod, a1, 1.0)
                mem.a2 = np.where(r.mod, a2, 1.0)
        if switched.any():
            mem.det_prev = np.where(switched, math.nan, mem.det_prev)
        return mem, y1, ob

    # ------------------------------------------------------------------ control law
    def _constants(self, mem: Memory) -> tuple[np.ndarray, np.ndarray]:
        """Kernel constants per row (runtime.paths.kernel_constants, then [a1, a2]) and which
        rows are on a line."""
        active = self._active(mem)
        C = np.empty((len(mem), 5))
        C[:, :3] = kernel_constants(*active)
        C[:, 3] = mem.a1
        C[:, 4] = mem.a2
        return C, active[0] == 1.0

    def constants(self, mem: Memory, i: int) -> np.ndarray:
        """Kernel constants of row ``i`` (:meth:`_constants`)."""
        prim = [float(v[i]) for v in self._active(mem)]
        return np.r_[kernel_constants(*prim), mem.a1[i], mem.a2[i]]

    def _call(self, key: str, fn: Any, fb: Any, width: int, *args: np.ndarray) -> np.ndarray:
        """``fn(*args)`` over rows, shape (rows, width): for one row the kernel's single-state
        call (several times faster), else the batched C entry into a reused buffer when there
        is one (a fresh large array per call costs page faults)."""
        n = len(args[0])
        if n == 1:
            return np.asarray(fn(*(a[0] for a in args))).reshape(1, width)
        if fb is None:
            return fn(*args)
        buf = self._bufs.get(key)
        if buf is None or len(buf) < n:
            buf = self._bufs[key] = np.empty((max(n, len(self.members)), width))
        return fb(*args, out=buf[:n])

    def _groups(self, line: np.ndarray) -> list[tuple[_Family, Any]]:
        """(family, rows) of every output family in use; rows None when all rows share it."""
        lines = bool(line.any())
        bases = ("line",) if lines and line.all() else ("circle", "line") if lines else \
            ("circle",)
        if len(bases) == 1 and len(self._mod) == 1:
            return [(self._fam[(bases[0], self._mod[0])], None)]
        mod = self.rows.mod
        out = []
        for base in bases:
            for m in self._mod:
                sel = (line if base == "line" else ~line) & (mod if m else ~mod)
                if sel.any():
                    out.append((self._fam[(base, m)], np.flatnonzero(sel)))
        return out

    def evaluate(self, q: np.ndarray, eta: np.ndarray, mem: Memory) -> tuple[np.ndarray, ...]:
        """The continuous part of the law per row: one generated ``<family>_law`` call per
        family in use (derive/emit/law.py). Returns the outputs (y1, y2, y1_dot), v (v1, v2),
        det Phi, cond Phi, the smallest normalised ``state`` factor (0 where it is 0/0;
        runtime/singularity.py, "Normalisation") and the linearizing torque."""
        r = self.rows
        C, line = self._constants(mem)
        g = np.stack([r.k1, r.k2, r.k3, r.speed], axis=1)
        n = len(q)
        nu = len(self.K.INPUTS)
        y, v, tau = np.empty((n, 3)), np.empty((n, 2)), np.empty((n, nu))
        det, cond, smin = np.empty(n), np.empty(n), np.empty(n)
        for fam, sel in self._groups(line):
            rows = slice(None) if sel is None else sel
            with np.errstate(all="ignore"):  # det Phi = 0: inf and nan, which the monitor reads
                T = self._call(fam.name, fam.fn, fam.fb, fam.width, q[rows], eta[rows],
                               np.ascontiguousarray(C[rows, :fam.nc]), g[rows], r.p[rows])
            f = T[:, fam.factors]
            y[rows], v[rows], tau[rows] = T[:, fam.y], T[:, fam.v], T[:, fam.tau]
            det[rows], cond[rows] = T[:, fam.det], T[:, fam.cond]
            smin[rows] = np.min(np.where(np.isnan(f), 0.0, f), axis=1, initial=math.inf)
        return y, v, det, cond, smin, tau

    def law(self, t: float | np.ndarray, X: np.ndarray, mem: Memory, check: bool = True,
            ) -> tuple[np.ndarray, np.ndarray, Sample, dict[int, dict[str, Any]]]:
        """Torques for the rows ``X`` with the decisions in ``mem`` held (``t``: the time, or
        each row's, for the events: nothing else depends on it).

        Returns the torques (zeros on stopped rows), the monitor code per row (0 regular,
        see :data:`runtime.singularity.REASONS`), the :class:`Sample` (its ``y1`` is left to
        the caller) and the stop event of every row the monitor stopped (``check``).
        """
        r = self.rows
        q, eta = self._split(X)
        y, v, det, cond, smin, tau = self.evaluate(q, eta, mem)
        v1, v2 = v[:, 0], v[:, 1]
        code = (SingularityMonitor.codes(det, mem.det_prev, cond, smin, r.cond_max,
                                         r.factor_min) if check else np.zeros(len(q), int))
        bad = code != 0
        if not check:
            tau = np.where(np.isfinite(tau), tau, 0.0)  # continuous feedback: no stop
        if check:
            big = ~((np.abs(tau) <= r.torque_max[:, None]).all(axis=1)) & ~bad
            code = np.where(big, TORQUE, code)
            bad |= big
        sample = Sample(np.empty(0), y, det, cond, v1, v2, mem)
        stops: dict[int, dict[str, Any]] = {}
        for i in np.flatnonzero(bad):
            m = self.members[r.member[i]].options.monitor
            reason = m.reason(int(code[i]), float(cond[i]), float(smin[i]),
                              float(np.max(np.abs(tau[i]))))
            ti = float(t[i]) if np.ndim(t) else t
            stops[int(i)] = self.event(ti, X[i], mem, int(i), reason, diverged=code[i] == TORQUE)
            tau[i] = 0.0
        return tau, code, sample, stops

    def step(self, t: float | np.ndarray, X: np.ndarray, mem: Memory,
             ) -> tuple[np.ndarray, Memory, Sample, dict[int, dict[str, Any]]]:
        """One control instant for every row: decide, torque, remember det Phi.

        Parameters
        ----------
        t : float or ndarray, shape (rows,)
            The instant's time, or each row's (rows at different instants: the decisions
            and torques do not depend on it, the stop events carry it).
        X : ndarray, shape (rows, n)
        mem : Memory

        Returns
        -------
        tau : ndarray, shape (rows, inputs)
            Torques to hold over the period (stopped rows: zeros).
        mem : Memory
            After the decisions (stopped rows: as they were before this instant).
        sample : Sample
        stops : dict
            Row -> event of the rows that stopped at this instant.
        """
        new, y1, ob = self.decide(t, X, mem)
        tau, _code, sample, stops = self.law(t, X, new)
        sample.y1, sample.obs = y1, ob
        new.det_prev = sample.det
        if stops:
            rows = list(stops)
            new.a[:, rows] = mem.a[:, rows]  # a stopped instant's decisions do not count
            new.active = None
            for i in rows:
                new.temps[i] = mem.temps[i]
        return tau, new, sample, stops

    # ------------------------------------------------------------------ events
    def family(self, mem: Memory, i: int) -> str:
        """Output family row ``i`` of ``mem`` uses."""
        line = (mem.temp[i] == 0.0) and mem.dk[i] == 1.0
        return FAMILIES[("line" if line else "circle", bool(self.rows.mod[i]))]

    def event(self, t: float, x: np.ndarray, mem: Memory, i: int, reason: str,
              diverged: bool = False) -> dict[str, Any]:
        """The stop event of row ``i`` at (t, x) under ``mem``: the one place they are built
        (the monitor's stops of :meth:`law` and the ``solve_ivp`` zero crossing)."""
        r = self.rows
        fam = self.family(mem, i)
        c = self.constants(mem, i)[:self._nc[fam]]
        p = r.p[i]
        q, eta = (np.asarray(v, dtype=float) for v in self.state.split(np.asarray(x)))
        Phi = np.asarray(getattr(self.K, f"{fam}_decoupling")(q, eta, c, p)).reshape(1, -1)
        _, det, cond = solve_rows(Phi, np.zeros((1, 2)))
        dq = np.asarray(self._turn[0](q, p), dtype=float)
        ob = self.obs(q, eta, p)
        st = dict(zip(self.state.names, (float(v) for v in x), strict=True))
        st["heading_deg"] = math.degrees(float(ob["heading"]))
        ax, ay = ob.point("axle")
        ev = self.members[r.member[i]].options.monitor.event(
            t=t, q=q, eta=eta, factors=DetFactors(self.K, fam, p), c=c,
            det=float(det[0]), cond=float(cond[0]), reason=reason, state=st, dq=dq,
            point=(float(ax), float(ay)))
        if diverged:
            ev["type"] = "diverged"
            ev["message"] = "diverged: " + ev["message"].replace("singular decoupling matrix", "")
        return ev


class SingleRun:
    """A one-member :class:`PathFollowing` as :func:`runtime.integrate.simulate` takes a
    controller: ``step(t, x, mem) -> (tau, mem, diag)`` raising :class:`StopRun`."""

    def __init__(self, ctrl: PathFollowing):
        if len(ctrl) != 1:
            raise ValueError("SingleRun: the controller must have one member")
        self.ctrl = ctrl

    def initial_memory(self) -> Memory:
        return self.ctrl.initial_memory()

    def step(self, t: float, x: np.ndarray, mem: Memory) -> tuple[np.ndarray, Memory, np.ndarray]:
        tau, new, sample, stops = self.ctrl.step(t, x[None, :], mem)
        if stops:
            raise StopRun(stops[0])
        return tau[0], new, sample.diag(0)

    def torque(self, t: float, x: np.ndarray, mem: Memory) -> np.ndarray:
        """Torque for continuous feedback (decisions of ``mem`` held, no monitor checks)."""
        return self.ctrl.law(t, x[None, :], mem, check=False)[0][0]

    def det_event(self, mem: Memory) -> list[Any]:
        """``solve_ivp`` terminal event: det Phi of the active family crossing zero."""
        ctrl = self.ctrl
        fam = ctrl.family(mem, 0)
        f_det = getattr(ctrl.K, f"{fam}_det_decoupling")
        c = ctrl.constants(mem, 0)[:ctrl._nc[fam]]
        p = ctrl.rows.p[0]
        split = ctrl.state.split

        def g(t: float, x: np.ndarray) -> float:
            q, eta = split(x)
            return float(f_det(q, eta, c, p))

        g.terminal = True  # type: ignore[attr-defined]
        return [g]

    def singular_event(self, t: float, x: np.ndarray, mem: Memory, reason: str) -> dict[str, Any]:
        """The ``singular_phi`` event at (t, x) (the ``solve_ivp`` zero crossing)."""
        return self.ctrl.event(t, x, mem, 0, reason)
