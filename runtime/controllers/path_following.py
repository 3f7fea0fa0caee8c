"""Dynamic path following of a differential-drive robot (Sarkar, Yun & Kumar; paper 000).

Outputs (generated kernels ``<family>_output``): the look-ahead distance to the path y1
(eq. 14 or 25) and a speed output y2 (eq. 17, or the modified eq. 29). Input-output
linearization through the decoupling matrix Phi (``<family>_decoupling``, ``_drift``):

    [y1'', y2'] = drift + Phi u,   u = eta',    tau = M' u + V'   (``linearizing_torque``)

with the designed error dynamics (eq. 20-21; Table 1: k1 = 40, k2 = 400, k3 = 4)

    v1 = -k1 y1' - k2 y1,     v2 = y2d' - k3 (y2 - y2d),     u = Phi^-1 (v - drift).

The OCR of eq. (20) reads "-k1 y1 - k2 y1'"; we read v1 = -k1 y1' - k2 y1, which with
Table 1's gains is a critically damped double pole at -20 (the other reading, s^2 + 400 s +
40, is badly overdamped).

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

The controller is a pure function of (state, memory): :meth:`PathFollowingController.step`
returns the torque, the new :class:`Memory` and a diagnostics vector and mutates nothing.
It is the reference for the batch version (:mod:`runtime.controllers.path_following_batch`),
which calls :meth:`law` for the members it flags.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from runtime.integrate import StopRun
from runtime.paths import Circle, Path, Primitive
from runtime.singularity import DetFactors, SingularityMonitor, cond2, solve2
from runtime.temporary_path import GeneratorOptions, TemporaryPath, generate, remaining_arc

__all__ = ["DIAG", "Gains", "Memory", "Options", "PathFollowingController", "TermsLayout",
           "heading_turn", "terms_layout"]

#: Names of the diagnostics vector returned by :meth:`PathFollowingController.step`.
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


@dataclass(frozen=True)
class TermsLayout:
    """Where each block of the generated ``<family>_terms`` vector is (indices).

    Attributes
    ----------
    y : list of int
        y1, y2, y1_dot.
    phi : list of int
        Phi11, Phi12, Phi21, Phi22 (row-major).
    drift : list of int
    factors : list of int
        The det Phi factors, in the manifest's ``singular_set`` order.
    grad : list of int
        d factor_i / d q_j, row-major (factors x coordinates).
    """

    y: list[int]
    phi: list[int]
    drift: list[int]
    factors: list[int]
    grad: list[int]


def heading_turn(cgain: float) -> np.ndarray:
    """dq of a unit turn of the heading phi = c (theta_r - theta_l) at fixed position, the
    direction the det Phi factors are measured along (runtime.singularity)."""
    return np.array([0.0, 0.0, 0.5 / cgain, -0.5 / cgain])


def terms_layout(kernels: ModuleType, family: str) -> TermsLayout:
    """:class:`TermsLayout` of ``<family>_terms`` from its manifest blocks."""
    blocks = kernels.KERNELS[f"{family}_terms"]["blocks"]

    def span(block: str) -> list[int]:
        off, shape = blocks[block]["offset"], blocks[block]["shape"]
        return list(range(off, off + int(np.prod(shape))))

    out = kernels.FAMILIES[family]["output_entries"]
    return TermsLayout([span("output")[out.index(n)] for n in ("y1", "y2", "y1_dot")],
                       span("decoupling"), span("drift"), span("det_factors"),
                       span("det_factors_D_q"))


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
class Memory:
    """The controller's discrete state, updated at the control instants.

    Attributes
    ----------
    segment : int
        Active segment of the desired path.
    temp : TemporaryPath or None
        The temporary path being followed.
    sigma : float
        Arc angle still to travel on the temporary path to its tangent point [rad].
    a1, a2 : float
        Modified-output weights of the current period.
    det_prev : float
        det Phi at the previous instant on the same active path (nan after a switch).
    n_temporary : int
        Temporary paths generated so far.
    n_hand_back : int
        Hand-backs to the desired path so far.
    """

    segment: int = 0
    temp: TemporaryPath | None = None
    sigma: float = math.nan
    a1: float = 1.0
    a2: float = 1.0
    det_prev: float = math.nan
    n_temporary: int = 0
    n_hand_back: int = 0


class PathFollowingController:
    """Sarkar-Yun-Kumar dynamic path following with the options of paper 000.

    Parameters
    ----------
    kernels : module
        Generated ``wmr`` kernels.
    p : ndarray, shape (len(PARAMS),)
        The controller's model parameters (may differ from the plant's).
    path : Path
        Desired path.
    gains : Gains
    options : Options
    """

    def __init__(self, kernels: ModuleType, p: np.ndarray, path: Path, gains: Gains,
                 options: Options):
        self.K = kernels
        self.p = np.asarray(p, dtype=float)
        self.pn = {n: float(v) for n, v in zip(kernels.PARAMS, self.p, strict=True)}
        self.path = path
        self.gains = gains
        self.opts = options
        self.cgain = self.pn["r"] / (2.0 * self.pn["b"])  # c = r / (2b)
        self.L = self.pn["L"]
        # one kernel call per instant: outputs, Phi, drift, det Phi factors and their q-Jacobian
        self._fam: dict[str, tuple[Any, TermsLayout]] = {}
        for base in ("circle", "line"):
            fam = self.family_name(base)
            self._fam[base] = (getattr(kernels, f"{fam}_terms"),
                               terms_layout(kernels, fam))
        self._lin = kernels.linearizing_torque
        # Factors of det Phi (generated kernel + manifest singular_set) per family in use,
        # measured against a unit turn of the heading phi = c (theta_r - theta_l) at fixed
        # position (runtime.singularity, "Normalisation").
        self._factors = {fam: DetFactors(kernels, fam, self.p)
                         for fam in {self.family_name(b) for b in ("circle", "line")}}
        self._turn = heading_turn(self.cgain)

    # ------------------------------------------------------------------ geometry
    def heading(self, x: np.ndarray) -> float:
        """Heading phi = c (theta_r - theta_l) [rad] (controller's model)."""
        return self.cgain * (float(x[2]) - float(x[3]))

    def lookahead(self, x: np.ndarray) -> tuple[float, float, float]:
        """(xL, yL, phi) of state ``x``."""
        phi = self.heading(x)
        return (float(x[0]) + self.L * math.cos(phi), float(x[1]) + self.L * math.sin(phi), phi)

    def active(self, mem: Memory) -> Primitive:
        """The primitive being tracked: the temporary circle or the desired segment's."""
        return mem.temp.circle if mem.temp is not None else self.path.primitive(mem.segment)

    def family_name(self, base: str) -> str:
        """Generated output family for a path primitive's family ``base``."""
        return base + ("_modified" if self.opts.modified_output else "")

    def family(self, mem: Memory) -> str:
        """Generated output family in use for ``mem``."""
        return self.family_name(self.active(mem).family)

    def _event_state(self, x: np.ndarray) -> dict[str, float]:
        names = ("x0", "y0", "theta_r", "theta_l", "theta_r_dot", "theta_l_dot")
        st = {n: float(v) for n, v in zip(names, x, strict=True)}
        st["phi_deg"] = math.degrees(self.heading(x))
        return st

    def constants(self, mem: Memory) -> np.ndarray:
        """Kernel constants of the active family (with a1, a2 for the modified output)."""
        c = self.active(mem).constants
        if self.opts.modified_output:
            return np.concatenate([c, [mem.a1, mem.a2]])
        return c

    # ------------------------------------------------------------------ control law
    def initial_memory(self, x: np.ndarray) -> Memory:
        """Memory before the first instant (desired path, first segment)."""
        return Memory()

    def decide(self, t: float, x: np.ndarray, mem: Memory) -> Memory:
        """Discrete decisions at a control instant: segment, temporary path, a1 and a2."""
        px, py, phi = self.lookahead(x)
        temp, sigma = mem.temp, mem.sigma
        seg, n_tmp, n_back = mem.segment, mem.n_temporary, mem.n_hand_back
        switched = False
        if temp is not None:
            s_new = remaining_arc(temp.circle, px, py, *temp.tangent_point)
            if s_new <= self.opts.generator.hand_back_angle or s_new - sigma > math.pi:
                temp, sigma, n_back, switched = None, math.nan, n_back + 1, True
            else:
                sigma = s_new
        if temp is None:
            seg_new = self.path.advance(seg, px, py)
            switched = switched or seg_new != seg
            seg = seg_new
            if self.opts.temporary_path:
                new = generate(self.path.primitive(seg), px, py, phi, self.opts.generator)
                if new is not None:
                    temp, sigma, n_tmp, switched = new, new.sigma0, n_tmp + 1, True
        prim: Primitive = temp.circle if temp is not None else self.path.primitive(seg)
        a1, a2 = 1.0, 1.0
        if self.opts.modified_output:
            ux, uy = math.cos(phi), math.sin(phi)
            # a1 from xi at the point closest to the wheel-axis centre, whose velocity is
            # along u: in steady state on the path xi0 = u, so a1 = 1 and y2 = v exactly.
            xi0 = prim.project(float(x[0]), float(x[1])).tangent
            a1 = max(0.5 * (1.0 + xi0[0] * ux + xi0[1] * uy), self.opts.a1_min)
            # a2 from xi at the point closest to the look-ahead point: it flips where the
            # heading's component along (P_L - closest point) vanishes, which keeps det Phi
            # continuous (a2 * alpha = |alpha| up to the path's sense).
            xil = prim.project(px, py).tangent
            cross = ux * xil[1] - uy * xil[0]  # (u x xi) . k
            a2 = 1.0 if cross >= 0.0 else -1.0
        return Memory(seg, temp, sigma, a1, a2, math.nan if switched else mem.det_prev,
                      n_tmp, n_back)

    def law(self, t: float, x: np.ndarray, mem: Memory,
            check: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Torque and diagnostics for ``x`` with the decisions in ``mem`` held.

        Raises
        ------
        StopRun
            With a ``singular_phi`` event when Phi is singular (if ``check``).
        """
        q, eta = x[:4], x[4:]
        f_terms, lay = self._fam[self.active(mem).family]
        c = self.constants(mem)
        T = f_terms(q, eta, c, self.p)
        y1, y2, y1d = (float(T[i]) for i in lay.y)
        Phi = T[lay.phi].reshape(2, 2)
        drift = T[lay.drift]
        g = self.gains
        v1 = -g.k1 * y1d - g.k2 * y1
        v2 = -g.k3 * (y2 - self.opts.speed)
        u, det = solve2(Phi, np.array([v1 - float(drift[0]), v2 - float(drift[1])]))
        cond = cond2(Phi)
        mon = self.opts.monitor
        if check:
            fac = self._factors[self.family(mem)]
            vals = T[lay.factors]
            norm = fac.normalised(q, eta, c, self._turn, vals,
                                  T[lay.grad].reshape(len(vals), len(q)))
            reason = mon.check(det, mem.det_prev, cond, fac.state_min(norm))
            if reason is not None:
                raise StopRun(self.singular_event(t, x, mem, reason, terms=T))
        tau = self._lin(q, eta, u, self.p)
        if check and not (abs(float(tau[0])) <= mon.torque_max
                          and abs(float(tau[1])) <= mon.torque_max):
            ev = self.singular_event(t, x, mem,
                                     f"linearizing torque {np.max(np.abs(tau)):.3g} N m exceeds "
                                     f"torque_max = {mon.torque_max:.3g} N m", terms=T)
            ev["type"] = "diverged"
            ev["message"] = "diverged: " + ev["message"].replace("singular decoupling matrix", "")
            raise StopRun(ev)
        px, py, _ = self.lookahead(x)
        y1_des = self.path.project(mem.segment, px, py).distance
        tmp = mem.temp
        diag = np.array([y1_des, y1, y1d, y2, det, cond, 0.0 if tmp is None else 1.0,
                         float(mem.segment), 0.0 if tmp is None else float(tmp.case),
                         mem.a1, mem.a2, v1, v2])
        return np.asarray(tau, dtype=float), diag

    def singular_event(self, t: float, x: np.ndarray, mem: Memory, reason: str,
                       terms: np.ndarray | None = None) -> dict[str, Any]:
        """The ``singular_phi`` event at (t, x) under ``mem``: the one place events are built.

        Used by the monitor checks of :meth:`law` and by the ``solve_ivp`` zero crossing of
        :meth:`det_event`. ``terms`` is the family's ``<fam>_terms`` at (t, x), if
        already evaluated.
        """
        q, eta = x[:4], x[4:]
        f_terms, lay = self._fam[self.active(mem).family]
        c = self.constants(mem)
        T = f_terms(q, eta, c, self.p) if terms is None else terms
        Phi = T[lay.phi].reshape(2, 2)
        fac = self._factors[self.family(mem)]
        vals = T[lay.factors]
        norm = fac.normalised(q, eta, c, self._turn, vals, T[lay.grad].reshape(len(vals), len(q)))
        det = float(Phi[0, 0] * Phi[1, 1] - Phi[0, 1] * Phi[1, 0])
        return self.opts.monitor.event(t=t, x=x, factors=fac, c=c, det=det, cond=cond2(Phi),
                                       reason=reason, state=self._event_state(x), values=vals,
                                       norm=norm, dq=self._turn)

    def step(self, t: float, x: np.ndarray, mem: Memory) -> tuple[np.ndarray, Memory, np.ndarray]:
        """One control instant: decide, compute the torque, remember det Phi.

        Parameters
        ----------
        t : float
            Time [s].
        x : ndarray, shape (6,)
            [x0, y0, theta_r, theta_l, theta_r_dot, theta_l_dot].
        mem : Memory

        Returns
        -------
        tau : ndarray, shape (2,)
            Wheel torques [N m] to hold over the period.
        mem : Memory
            Updated memory.
        diag : ndarray, shape (len(DIAG),)
        """
        m1 = self.decide(t, x, mem)
        tau, diag = self.law(t, x, m1)
        return tau, Memory(m1.segment, m1.temp, m1.sigma, m1.a1, m1.a2, float(diag[4]),
                           m1.n_temporary, m1.n_hand_back), diag

    def torque(self, t: float, x: np.ndarray, mem: Memory) -> np.ndarray:
        """Torque for continuous feedback (decisions of ``mem`` held, no monitor checks)."""
        return self.law(t, x, mem, check=False)[0]

    def det_event(self, mem: Memory) -> list[Any]:
        """``solve_ivp`` terminal event: det Phi of the active family crossing zero."""
        base = self.active(mem).family
        fam = base + ("_modified" if self.opts.modified_output else "")
        f_det = getattr(self.K, f"{fam}_det_decoupling")
        c = self.constants(mem)

        def g(t: float, x: np.ndarray) -> float:
            return float(f_det(x[:4], x[4:], c, self.p))

        g.terminal = True  # type: ignore[attr-defined]
        return [g]

    def temporary_circle(self, mem: Memory) -> Circle | None:
        """The temporary circle in ``mem`` (None when following the desired path)."""
        return mem.temp.circle if mem.temp is not None else None
