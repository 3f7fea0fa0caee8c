"""The path-following controller of :mod:`runtime.controllers.path_following`, vectorised
over the members of a batch (issue 6).

:class:`BatchPathFollowing` holds one row per running member (struct of arrays: pose
decisions, active primitive, modified-output weights, det Phi of the previous instant) and
evaluates a control instant for all rows at once: the generated ``<family>_terms``
kernel (outputs, Phi, drift, det Phi factors and their Jacobian) is called once per output
family in use and ``linearizing_torque`` once, on arrays of shape (rows, ...) -- the
batched C entry points where built -- and the decisions of
:meth:`PathFollowingController.decide` (hand-back, segment advance, generator trigger, a1
and a2) are array expressions of the same formulas.

The scalar controller stays the reference and the authority at the edges:

* a temporary path is generated (rare: once or twice per run) by the scalar
  :func:`runtime.temporary_path.generate` for the rows that trigger it;
* a row that the vectorised monitor flags (singular Phi, torque above ``torque_max``, or
  within a relative 1e-9 of those bounds, so that last-bit differences between the array
  and the scalar arithmetic are settled by the scalar) is re-evaluated by the scalar
  :meth:`PathFollowingController.law` with the same memory, which raises the
  :class:`StopRun` event the single run would report (or, on the regular side, gives the
  torque that is used);
* segment advance on composite paths is the scalar :meth:`Path.advance` (rows on a
  one-segment path, the sweeps' case, skip it).

``tests/sweep/test_batch_equals_single.py`` checks that a batch equals the single runs to
1e-9.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from runtime.controllers.path_following import Memory, heading_turn, terms_layout
from runtime.integrate import StopRun
from runtime.paths import TWO_PI, Circle, Line, Primitive
from runtime.singularity import rate_normalised
from runtime.temporary_path import TemporaryPath, generate, trigger_threshold

__all__ = ["BatchPathFollowing", "Rows"]

#: Relative band around the monitor's bounds inside which a row is re-checked by the
#: scalar controller.
GUARD = 1e-9


class Rows:
    """Per-row arrays of the batch; :meth:`keep` drops rows from every array at once."""

    def keep(self, sel: np.ndarray) -> None:
        """Keep the rows ``sel`` (bool mask or indices) of every array attribute."""
        for k, v in vars(self).items():
            setattr(self, k, v[sel])


def _prim_row(prim: Primitive) -> tuple[float, float, float, float, float]:
    """(kind, a, b, c, d): circle (0, xf, yf, R, sense), line (1, x, y, dx, dy)."""
    if isinstance(prim, Circle):
        return (0.0, prim.xf, prim.yf, prim.R, prim.sense)
    assert isinstance(prim, Line)
    return (1.0, prim.x, prim.y, prim.dx, prim.dy)


def project(kind: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray,
            px: np.ndarray, py: np.ndarray, any_line: bool, any_circle: bool,
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Signed distance and unit tangent (xi) at the closest point, per row.

    The formulas of :meth:`Circle.project` (outside positive, the +x radius at the centre)
    and :meth:`Line.project` (left positive), selected by ``kind`` (0 circle, 1 line).
    """
    if any_circle:
        ex, ey = px - a, py - b
        rho = np.hypot(ex, ey)
        pos = rho > 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            erx = np.where(pos, ex / rho, 1.0)
            ery = np.where(pos, ey / rho, 0.0)
        dist, tx, ty = rho - c, -d * ery, d * erx
        if not any_line:
            return dist, tx, ty
    ldist = -(px - a) * d + (py - b) * c
    if not any_circle:
        return ldist, c.copy(), d.copy()  # callers may write into the tangent
    line = kind == 1.0
    return np.where(line, ldist, dist), np.where(line, c, tx), np.where(line, d, ty)


class BatchPathFollowing:
    """N path-following controllers (one per member) evaluated together.

    Parameters
    ----------
    controllers : sequence of PathFollowingController
        One per member; they must share the kernel module.
    x0 : ndarray, shape (N, 6)
        Initial states (the memory starts as :meth:`PathFollowingController.initial_memory`).
    """

    def __init__(self, controllers: Sequence[Any], x0: np.ndarray):
        self.ctrls = list(controllers)
        K = self.ctrls[0].K
        self.K = K
        N = len(self.ctrls)
        r = Rows()
        r.member = np.arange(N)
        r.p = np.array([c.p for c in self.ctrls], dtype=float)
        r.cg = np.array([c.cgain for c in self.ctrls])
        r.L = np.array([c.L for c in self.ctrls])
        r.k1 = np.array([c.gains.k1 for c in self.ctrls])
        r.k2 = np.array([c.gains.k2 for c in self.ctrls])
        r.k3 = np.array([c.gains.k3 for c in self.ctrls])
        r.speed = np.array([c.opts.speed for c in self.ctrls])
        r.a1_min = np.array([c.opts.a1_min for c in self.ctrls])
        r.gen = np.array([c.opts.temporary_path for c in self.ctrls])
        r.mod = np.array([c.opts.modified_output for c in self.ctrls])
        r.hand_back = np.array([c.opts.generator.hand_back_angle for c in self.ctrls])
        r.cond_max = np.array([c.opts.monitor.cond_max for c in self.ctrls])
        r.factor_min = np.array([c.opts.monitor.factor_min for c in self.ctrls])
        r.torque_max = np.array([c.opts.monitor.torque_max for c in self.ctrls])
        r.multi = np.array([len(c.path) > 1 for c in self.ctrls])
        # memory (runtime.controllers.path_following.Memory, field by field)
        mems = [c.initial_memory(x) for c, x in zip(self.ctrls, x0, strict=True)]
        r.seg = np.array([m.segment for m in mems], dtype=int)
        r.sigma = np.array([m.sigma for m in mems], dtype=float)
        r.a1 = np.array([m.a1 for m in mems], dtype=float)
        r.a2 = np.array([m.a2 for m in mems], dtype=float)
        r.det_prev = np.array([m.det_prev for m in mems], dtype=float)
        r.n_tmp = np.array([m.n_temporary for m in mems], dtype=int)
        r.n_back = np.array([m.n_hand_back for m in mems], dtype=int)
        r.has_temp = np.array([m.temp is not None for m in mems])
        # desired primitive of the active segment, and the temporary circle
        r.dk, r.da, r.db, r.dc, r.dd = np.array(
            [_prim_row(c.path.primitive(m.segment)) for c, m in zip(self.ctrls, mems,
                                                                   strict=True)]).T.copy()
        r.dthr = np.array([trigger_threshold(c.path.primitive(m.segment), c.opts.generator)
                           for c, m in zip(self.ctrls, mems, strict=True)])
        r.tx = np.zeros(N)    # temporary circle centre, radius, sense
        r.ty = np.zeros(N)
        r.tR = np.ones(N)
        r.ts = np.ones(N)
        r.t_angle = np.zeros(N)  # polar angle of its tangent point T about its centre
        self.r = r
        self._kinds()
        self._n_temporary = r.n_tmp.copy()  # by member, kept for rows that stopped
        self.temps: list[TemporaryPath | None] = [m.temp for m in mems]  # by member
        self._families: dict[tuple[str, bool], tuple[Any, ...]] = {}
        for base in ("circle", "line"):
            for mod in (False, True):
                self._families[(base, mod)] = self._family(base + ("_modified" if mod else ""))
        # Output buffers of the batched C entry points (a fresh large array per call costs
        # page faults); sliced to the running rows.
        self._bufs: dict[str, np.ndarray] = {}

    def _family(self, fam: str) -> tuple[Any, ...]:
        """The ``<fam>_terms`` kernel and the columns the batch reads from it."""
        K = self.K
        name = f"{fam}_terms"
        lay = terms_layout(K, fam)
        kinds = [e["kind"] for e in K.MANIFEST["families"][fam]["singular_set"]]
        n = len(K.COORDINATES)
        state = [j for j, kd in enumerate(kinds) if kd == "state"]
        # a factor's rate along the scalar controller's heading turn (heading_turn(c) =
        # heading_turn(1) / c): the columns of its nonzero q-derivatives and their weights
        turn = heading_turn(1.0)
        rate = [[(lay.grad[j * n + k], float(turn[k])) for k in np.flatnonzero(turn)]
                for j in state]
        return (getattr(K, name), getattr(K, name + "_batch", None),
                int(K.KERNELS[name]["shape"][0]), lay.y, lay.phi, lay.drift,
                [lay.factors[j] for j in state], rate)

    def _call(self, key: str, fn: Any, fb: Any, width: int, *args: np.ndarray) -> np.ndarray:
        """``fn(*args)``, through the batched entry into a reused buffer when there is one."""
        if fb is None:
            return fn(*args)
        n = len(args[0])
        buf = self._bufs.get(key)
        if buf is None or len(buf) < n:
            buf = self._bufs[key] = np.empty((max(n, len(self.ctrls)), width))
        return fb(*args, out=buf[:n])

    def __len__(self) -> int:
        return len(self.r.member)

    def _kinds(self) -> None:
        """Cache which primitive kinds and output families the rows use."""
        r = self.r
        self._lines = bool(r.dk.any())
        self._circles = not bool(r.dk.all())
        self._mods = (False, True) if r.mod.any() and not r.mod.all() else (bool(r.mod.all()),)

    def desired_kinds(self) -> tuple[bool, bool]:
        """(any line, any circle) among the rows' desired primitives (for :func:`project`)."""
        return self._lines, self._circles

    def keep(self, sel: np.ndarray) -> None:
        """Drop the rows not in ``sel`` (members that stopped)."""
        self._n_temporary[self.r.member] = self.r.n_tmp
        self.r.keep(sel)
        self._kinds()

    def temporary_paths(self) -> np.ndarray:
        """Temporary paths generated so far, by member."""
        self._n_temporary[self.r.member] = self.r.n_tmp
        return self._n_temporary.copy()

    # ------------------------------------------------------------------ decisions
    def _decide(self, X: np.ndarray, px: np.ndarray, py: np.ndarray, phi: np.ndarray,
                ux: np.ndarray, uy: np.ndarray, y1: np.ndarray, xix: np.ndarray,
                xiy: np.ndarray) -> tuple[set[int], bool, tuple[np.ndarray, ...]]:
        """:meth:`PathFollowingController.decide` for every row.

        Returns the rows that generated a temporary path at this instant, whether any row
        follows one, and the active primitive per row (:meth:`_active`).

        ``(ux, uy)`` is the unit heading, ``y1`` and ``(xix, xiy)`` the distance and tangent
        of P_L's projection on the desired primitive (updated here on a segment change).
        """
        r = self.r
        switched = np.zeros(len(r.member), bool)
        if r.has_temp.any():
            T = r.has_temp
            s_new = np.mod(r.ts * (r.t_angle - np.arctan2(py - r.ty, px - r.tx)), TWO_PI)
            back = T & ((s_new <= r.hand_back) | (s_new - r.sigma > math.pi))
            r.sigma = np.where(T, np.where(back, math.nan, s_new), r.sigma)
            if back.any():
                r.has_temp = r.has_temp & ~back
                r.n_back = r.n_back + back
                switched |= back
                for m in r.member[back]:
                    self.temps[m] = None
        free = ~r.has_temp
        if r.multi.any():
            for i in np.flatnonzero(free & r.multi):
                c = self.ctrls[r.member[i]]
                s = c.path.advance(int(r.seg[i]), float(px[i]), float(py[i]))
                if s != r.seg[i]:
                    r.seg[i] = s
                    switched[i] = True
                    prim = c.path.primitive(s)
                    r.dk[i], r.da[i], r.db[i], r.dc[i], r.dd[i] = _prim_row(prim)
                    r.dthr[i] = trigger_threshold(prim, c.opts.generator)
                    pr = prim.project(float(px[i]), float(py[i]))
                    y1[i] = pr.distance
                    xix[i], xiy[i] = pr.tangent
            self._kinds()
        generated: set[int] = set()
        cand = free & r.gen
        if cand.any():
            for i in np.flatnonzero(cand & (np.abs(y1) > r.dthr)):
                m = r.member[i]
                c = self.ctrls[m]
                new = generate(c.path.primitive(int(r.seg[i])), float(px[i]), float(py[i]),
                               float(phi[i]), c.opts.generator)
                if new is None:
                    continue
                circ = new.circle
                self.temps[m] = new
                r.has_temp[i] = True
                r.sigma[i] = new.sigma0
                r.n_tmp[i] += 1
                generated.add(int(i))
                switched[i] = True
                r.tx[i], r.ty[i], r.tR[i], r.ts[i] = circ.xf, circ.yf, circ.R, circ.sense
                r.t_angle[i] = circ.angle_of(*new.tangent_point)
        temp = bool(r.has_temp.any())
        k, a, b, c, d = active = self._active(temp)
        if True in self._mods:
            al, ac = self._lines, self._circles or temp
            _, x0x, x0y = project(k, a, b, c, d, X[:, 0], X[:, 1], al, ac)
            a1 = np.maximum(0.5 * (1.0 + x0x * ux + x0y * uy), r.a1_min)
            if temp:
                _, xix, xiy = project(k, a, b, c, d, px, py, al, ac)
            a2 = np.where(ux * xiy - uy * xix >= 0.0, 1.0, -1.0)
            if self._mods == (True,):
                r.a1, r.a2 = a1, a2
            else:
                r.a1 = np.where(r.mod, a1, 1.0)
                r.a2 = np.where(r.mod, a2, 1.0)
        if switched.any():
            r.det_prev = np.where(switched, math.nan, r.det_prev)
        return generated, temp, active

    def _active(self, temp: bool) -> tuple[np.ndarray, ...]:
        """Active primitive per row (temporary circle or desired segment's primitive);
        ``temp``: whether any row follows a temporary circle."""
        r = self.r
        if not temp:
            return r.dk, r.da, r.db, r.dc, r.dd
        T = r.has_temp
        return (np.where(T, 0.0, r.dk), np.where(T, r.tx, r.da), np.where(T, r.ty, r.db),
                np.where(T, r.tR, r.dc), np.where(T, r.ts, r.dd))

    def memory(self, i: int) -> Memory:
        """The scalar controller's :class:`Memory` of row ``i`` (after the decisions)."""
        r = self.r
        return Memory(int(r.seg[i]), self.temps[r.member[i]], float(r.sigma[i]),
                      float(r.a1[i]), float(r.a2[i]), float(r.det_prev[i]), int(r.n_tmp[i]),
                      int(r.n_back[i]))

    # ------------------------------------------------------------------ control law
    def step(self, t: float, X: np.ndarray,
             ) -> tuple[np.ndarray, np.ndarray, dict[int, dict[str, Any]]]:
        """One control instant for every row.

        Parameters
        ----------
        t : float
        X : ndarray, shape (rows, 6)

        Returns
        -------
        tau : ndarray, shape (rows, 2)
            Torques to hold over the period (rows that stopped: zeros).
        y1 : ndarray, shape (rows,)
            Look-ahead distance to the desired path (diagnostic ``y1``).
        stops : dict
            Row -> the :class:`StopRun` event of the rows that stopped at this instant.
        """
        r = self.r
        n = len(r.member)
        q, eta = np.ascontiguousarray(X[:, :4]), np.ascontiguousarray(X[:, 4:])
        phi = r.cg * (X[:, 2] - X[:, 3])
        ux, uy = np.cos(phi), np.sin(phi)
        px = X[:, 0] + r.L * ux
        py = X[:, 1] + r.L * uy
        y1_des, xix, xiy = project(r.dk, r.da, r.db, r.dc, r.dd, px, py, self._lines,
                                   self._circles)
        generated, temp, (k, a, b, c, d) = self._decide(X, px, py, phi, ux, uy, y1_des, xix,
                                                        xiy)
        # kernel constants: circle [xf, yf, R], line [A, B, C] (runtime.paths), + [a1, a2]
        C = np.empty((n, 5))
        if self._lines:
            line = k == 1.0
            C[:, 0] = np.where(line, -d, a)
            C[:, 1] = np.where(line, c, b)
            C[:, 2] = np.where(line, d * a - c * b, c)
        else:
            line = None
            C[:, 0], C[:, 1], C[:, 2] = a, b, c
        C[:, 3] = r.a1
        C[:, 4] = r.a2
        y, Phi, drift, smin = self._terms(q, eta, C, line, temp)
        v1 = -r.k1 * y[:, 2] - r.k2 * y[:, 0]
        v2 = -r.k3 * (y[:, 1] - r.speed)
        pa, pb, pc, pd = Phi[:, 0], Phi[:, 1], Phi[:, 2], Phi[:, 3]  # row-major
        det = pa * pd - pb * pc
        r0, r1 = v1 - drift[:, 0], v2 - drift[:, 1]
        U = np.empty((n, 2))
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            U[:, 0] = (pd * r0 - pb * r1) / det
            U[:, 1] = (pa * r1 - pc * r0) / det
            f2 = pa * pa + pb * pb + pc * pc + pd * pd
            cond = (f2 + np.sqrt(np.maximum(f2 * f2 - 4.0 * det * det, 0.0))) / (2.0 * np.abs(det))
        dp = r.det_prev
        # singular (runtime.singularity.SingularityMonitor.check), vectorised, with a relative
        # guard band of GUARD so the scalar law settles borderline rows; a zero or
        # non-finite det gives a nan/inf cond, caught by the cond test
        bad = ((smin < r.factor_min * (1.0 + GUARD)) | ~(cond <= r.cond_max * (1.0 - GUARD))
               | ((det > 0) != (dp > 0)) & (dp == dp) & (dp != 0.0))
        U[bad] = 0.0
        tau = self._call("tau", self.K.linearizing_torque,
                         getattr(self.K, "linearizing_torque_batch", None), 2, q, eta, U, r.p)
        tm = r.torque_max * (1.0 - GUARD)
        bad |= ~((np.abs(tau[:, 0]) <= tm) & (np.abs(tau[:, 1]) <= tm))
        stops: dict[int, dict[str, Any]] = {}
        tau = tau.copy()  # the buffer is reused by the next call
        if bad.any():
            for i in np.flatnonzero(bad):
                mem = self.memory(i)
                try:
                    tau[i], diag = self.ctrls[r.member[i]].law(t, X[i], mem)
                    det[i] = diag[4]
                except StopRun as e:
                    stops[int(i)] = e.event
                    tau[i] = 0.0
                    if i in generated:  # as in a single run, a stopped instant's path
                        r.n_tmp[i] -= 1  # does not count
        r.det_prev = det
        return tau, y1_des, stops

    def _terms(self, q: np.ndarray, eta: np.ndarray, C: np.ndarray, line: np.ndarray | None,
               temp: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Outputs (y1, y2, y1_dot), Phi (row-major), drift and the smallest normalised
        state factor per row: one ``<family>_terms`` call per output family in use
        (circle or line, standard or modified), on that family's rows."""
        r = self.r
        n = len(q)
        keys = [(base, mod) for base, on in (("circle", self._circles or temp),
                                             ("line", self._lines)) if on
                for mod in self._mods]
        y, Phi, drift = np.empty((n, 3)), np.empty((n, 4)), np.empty((n, 2))
        smin = np.full(n, math.inf)
        for base, mod in keys:
            fn, fb, width, iy, iphi, idr, ifac, rate = self._families[(base, mod)]
            nc = 5 if mod else 3  # the modified families take a1, a2 too
            if len(keys) == 1:
                T = self._call(f"{base}{mod}", fn, fb, width, q, eta,
                               np.ascontiguousarray(C[:, :nc]), r.p)
                return T[:, iy], T[:, iphi], T[:, idr], self._state_min(T, ifac, rate, r.cg)
            sel = np.ones(n, bool) if line is None else (line if base == "line" else ~line)
            if len(self._mods) > 1:
                sel = sel & (r.mod if mod else ~r.mod)
            if not sel.any():
                continue
            T = self._call(f"{base}{mod}", fn, fb, width, q[sel], eta[sel],
                           np.ascontiguousarray(C[sel, :nc]), r.p[sel])
            y[sel], Phi[sel], drift[sel] = T[:, iy], T[:, iphi], T[:, idr]
            smin[sel] = self._state_min(T, ifac, rate, r.cg[sel])
        return y, Phi, drift, smin

    @staticmethod
    def _state_min(T: np.ndarray, ifac: list[int], rate: list[list[tuple[int, float]]],
                   cg: np.ndarray) -> np.ndarray:
        """Smallest normalised ``state`` factor per row (:meth:`DetFactors.normalised` along
        the heading turn): the factors in columns ``ifac`` of the terms ``T``, each factor's
        rate from its (column, weight) list ``rate``, weights divided by ``cg``."""
        out = np.full(len(T), math.inf)
        for j, cols in zip(ifac, rate, strict=True):
            dr = sum(T[:, g] * (w / cg) for g, w in cols)
            out = np.minimum(out, rate_normalised(T[:, j], dr * dr))
        return out
