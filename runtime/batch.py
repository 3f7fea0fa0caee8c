"""Batched closed-loop simulation of many path-following members (issue 6).

One call integrates N members -- each a :class:`runtime.experiments.path_following.Setup`
(its own initial state, plant parameters, controller and options) -- with the same
fixed-step RK4 and zero-order hold as :func:`runtime.integrate.simulate` (``method =
"rk4"``, ``feedback = "sampled"``):

* at each control instant the controllers of all running members are evaluated together
  by :class:`runtime.controllers.path_following_batch.BatchPathFollowing` (the scalar
  controller's decisions and law as array expressions over the members, one call of the
  generated ``<family>_terms`` and ``linearizing_torque`` kernels per output
  family in use); a member the monitor stops (singular Phi, diverging torque: the scalar
  controller's :class:`StopRun` event) is classified there and dropped, the others go on;
* the plant of all running members is then advanced over the control period in one
  batched RK4 call (``rk4_forward_dynamics_batch`` of the C kernels; with the NumPy
  kernels ``forward_dynamics`` once per RK4 stage on arrays of shape (N_running, n)), each
  member with its own plant parameters; a member whose state becomes non-finite stops as
  ``diverged``.

No trajectory is kept by default; the run metrics the sweep needs (convergence time, peak
torque, direction, final errors) are accumulated on line with the same definitions as
:func:`runtime.experiments.path_following.summarise`. ``record=True`` also keeps every
member's samples (t, x, u), for the batched == single-run test.

Outcomes (:data:`OUTCOMES`): ``converged`` (completed, |y1| < settle_distance and
|v - y2d| < settle_speed from some instant to the end, heading along the path),
``wrong_direction`` (the same but travelling against the path), ``not_converged`` (the
horizon ended first), ``singular_phi`` (the singularity monitor stopped it), ``diverged``
(torque above ``torque_max``, a non-finite state, or the look-ahead point farther than
``distance_max`` from the path).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from runtime.controllers.path_following_batch import BatchPathFollowing, Rows, project

__all__ = ["OUTCOMES", "BatchResult", "MemberResult", "classify", "simulate_batch"]

OUTCOMES = ("converged", "singular_phi", "wrong_direction", "not_converged", "diverged")


@dataclass
class MemberResult:
    """Metrics of one member (``None`` where undefined)."""

    outcome: str
    completed: bool
    t_final: float
    steps: int
    convergence_time: float | None
    peak_torque: float | None
    final_distance_error: float | None
    final_speed_error: float | None
    direction: str | None
    event_type: str | None
    event_time: float | None
    event_message: str | None
    temporary_paths: int
    x_final: np.ndarray
    # record=True only
    t: np.ndarray | None = None
    x: np.ndarray | None = None
    u: np.ndarray | None = None


@dataclass
class BatchResult:
    """What :func:`simulate_batch` returns."""

    members: list[MemberResult]
    wall_time: float
    control_steps: int = 0
    extra: dict[str, Any] = field(default_factory=dict)


def classify(completed: bool, event_type: str | None, settled: bool,
             direction: str | None) -> str:
    """Outcome of a run from its end state (see the module docstring)."""
    if not completed:
        if event_type == "singular_phi":
            return "singular_phi"
        return "diverged"
    if settled:
        return "converged" if direction != "against" else "wrong_direction"
    return "not_converged"


def simulate_batch(setups: Sequence[Any], record: bool = False,
                   distance_max: float = 1e3) -> BatchResult:
    """Simulate N path-following setups together.

    Parameters
    ----------
    setups : sequence of Setup
        Built by :func:`runtime.experiments.path_following.build`; they must share the
        kernel module and the integrator's duration, control rate and substeps, with
        ``method = "rk4"`` and ``feedback = "sampled"``.
    record : bool
        Keep every member's samples in ``MemberResult.t/x/u``.
    distance_max : float
        A completed step with the look-ahead point farther than this from the desired path
        [m] stops the member as ``diverged``.

    Returns
    -------
    BatchResult
    """
    wall0 = time.perf_counter()
    N = len(setups)
    if N == 0:
        return BatchResult([], 0.0)
    s0 = setups[0]
    K = s0.K
    cfg = s0.integrator
    for s in setups:
        c = s.integrator
        if s.K is not K:
            raise ValueError("simulate_batch: members use different kernel modules")
        if (c.duration, c.control_rate, c.substeps) != (cfg.duration, cfg.control_rate,
                                                        cfg.substeps):
            raise ValueError("simulate_batch: members have different integrator settings")
        if c.method != "rk4" or c.feedback != "sampled":
            raise ValueError("simulate_batch: needs method = 'rk4', feedback = 'sampled'")
    h = cfg.control_dt
    n = cfg.n_steps
    hsub = h / cfg.substeps
    tail_from = int(0.8 * n)

    X = np.array([s.x0 for s in setups], dtype=float)            # (N, 6)
    ctrl = BatchPathFollowing([s.controller for s in setups], X)
    ip = {name: j for j, name in enumerate(K.PARAMS)}
    # Per-row plant parameters and run metrics, dropped with the rows that stop; a row's
    # metrics are written to the member arrays (``res``) when it stops or at the end.
    a = Rows()
    a.member = np.arange(N)
    a.x = X
    a.p = np.array([s.p_plant for s in setups], dtype=float)     # (N, np)
    a.cb = a.p[:, ip["r"]] / 2.0                                   # c b = r / 2 (plant)
    a.cgain = a.p[:, ip["r"]] / (2.0 * a.p[:, ip["b"]])
    a.y2d = np.array([s.controller.opts.speed for s in setups])
    a.sd = np.array([s.table["output"]["settle_distance"] for s in setups])
    a.ss = np.array([s.table["output"]["settle_speed"] for s in setups])
    a.last_bad = np.full(N, -1)          # last instant where the settle test failed
    a.last_ok = np.zeros(N, bool)
    a.peak_tau = np.zeros(N)
    a.last_y1 = np.full(N, np.nan)
    a.last_ev = np.full(N, np.nan)
    a.proj_sum = np.zeros(N)
    a.proj_cnt = np.zeros(N, int)
    res = {k: getattr(a, k).copy() for k in ("x", "last_bad", "last_ok", "peak_tau",
                                             "last_y1", "last_ev", "proj_sum", "proj_cnt")}
    completed = np.ones(N, bool)
    steps = np.zeros(N, int)
    t_final = np.zeros(N)
    events: list[dict[str, Any] | None] = [None] * N
    rec: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = []
    rk4_batch = getattr(K, "rk4_forward_dynamics_batch", None)
    # C steps write into two buffers in turn (never the one being read)
    xbufs = (np.empty_like(X), np.empty_like(X)) if rk4_batch is not None else ()
    cur = 0

    def flush(rows: np.ndarray, n_steps: int, t: float,
              evs: list[dict[str, Any]] | None = None) -> None:
        """Write the metrics of ``rows`` to the member arrays (they stop here)."""
        m = a.member[rows]
        for k, v in res.items():
            v[m] = getattr(a, k)[rows]
        steps[m] = n_steps
        t_final[m] = t
        if evs is not None:
            completed[m] = False
            for i, ev in zip(m, evs, strict=True):
                events[i] = ev

    def drop(keep: np.ndarray) -> None:
        ctrl.keep(keep)
        a.keep(keep)

    k = -1
    for k in range(n):
        t = k * h
        U, y1, stops = ctrl.step(t, a.x)
        if stops:  # the controller stopped these rows before this instant's sample
            rows = np.fromiter(stops, int, len(stops))
            flush(rows, k, t, [stops[i] for i in rows])
        if record:
            ok = np.ones(len(a.member), bool)
            ok[list(stops)] = False
            rec.append((k, a.member[ok], a.x[ok], U[ok]))
        ev = a.cb * (a.x[:, 4] + a.x[:, 5]) - a.y2d
        a.last_y1, a.last_ev = y1, ev
        a.last_ok = (np.abs(y1) < a.sd) & (np.abs(ev) < a.ss)
        a.last_bad = np.where(a.last_ok, a.last_bad, k)
        a.peak_tau = np.maximum(a.peak_tau, np.maximum(np.abs(U[:, 0]), np.abs(U[:, 1])))
        if k >= tail_from:
            r = ctrl.r
            _, tgx, tgy = project(r.dk, r.da, r.db, r.dc, r.dd, a.x[:, 0], a.x[:, 1],
                                  *ctrl.desired_kinds())
            phi = a.cgain * (a.x[:, 2] - a.x[:, 3])
            a.proj_sum = a.proj_sum + (tgx * np.cos(phi) + tgy * np.sin(phi))
            a.proj_cnt = a.proj_cnt + 1
        far = ~(np.abs(y1) <= distance_max)
        if stops:
            far[list(stops)] = False
        if far.any():
            rows = np.flatnonzero(far)
            flush(rows, k + 1, t, [{"type": "diverged", "time": t, "message":
                                    f"diverged: |y1| = {abs(y1[i]):.3g} m > {distance_max} m"}
                                   for i in rows])
        if stops or far.any():
            keep = ~far
            keep[list(stops)] = False
            U = U[keep]
            drop(keep)
        if not len(a.member):
            break
        # Batched plant: RK4 with the torque held, all running members at once.
        if rk4_batch is not None:
            cur ^= 1
            xn = rk4_batch(a.x, U, a.p, hsub, cfg.substeps, out=xbufs[cur][:len(a.x)])
        else:
            xn = a.x
            for _ in range(cfg.substeps):
                k1 = K.forward_dynamics(xn[:, :4], xn[:, 4:], U, a.p)
                x2 = xn + 0.5 * hsub * k1
                k2 = K.forward_dynamics(x2[:, :4], x2[:, 4:], U, a.p)
                x3 = xn + 0.5 * hsub * k2
                k3 = K.forward_dynamics(x3[:, :4], x3[:, 4:], U, a.p)
                x4 = xn + hsub * k3
                k4 = K.forward_dynamics(x4[:, :4], x4[:, 4:], U, a.p)
                xn = xn + (hsub / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        fin = np.isfinite(xn).all(axis=1)
        if not fin.all():
            rows = np.flatnonzero(~fin)
            flush(rows, k + 1, t + h, [{"type": "integration_failure", "time": t + h,
                                        "message": "state became non-finite"} for _ in rows])
            drop(fin)
            xn = xn[fin]
        a.x = xn
    if len(a.member):
        flush(np.arange(len(a.member)), k + 1, (k + 1) * h)
    X = res["x"]
    last_bad, last_ok, peak_tau = res["last_bad"], res["last_ok"], res["peak_tau"]
    last_y1, last_ev = res["last_y1"], res["last_ev"]
    proj_sum, proj_cnt = res["proj_sum"], res["proj_cnt"]
    n_tmp = ctrl.temporary_paths()
    if record:
        nx, nu = X.shape[1], len(K.INPUTS)
        rec_t: list[list[float]] = [[] for _ in range(N)]
        rec_x: list[list[np.ndarray]] = [[] for _ in range(N)]
        rec_u: list[list[np.ndarray]] = [[] for _ in range(N)]
        for kk, mk, xk, uk in rec:
            for j, i in enumerate(mk):
                rec_t[i].append(kk * h)
                rec_x[i].append(xk[j])
                rec_u[i].append(uk[j])
    out: list[MemberResult] = []
    for i in range(N):
        ev = events[i]
        etype = ev.get("type") if ev else None
        settled = bool(completed[i] and steps[i] > 0 and last_ok[i])
        conv = float((last_bad[i] + 1) * h) if settled else None
        direction = (None if proj_cnt[i] == 0 else
                     ("along" if proj_sum[i] / proj_cnt[i] > 0 else "against"))
        outcome = classify(bool(completed[i]), etype, settled, direction)
        r = MemberResult(
            outcome=outcome,
            completed=bool(completed[i]),
            t_final=float(t_final[i]),
            steps=int(steps[i]),
            convergence_time=conv,
            peak_torque=float(peak_tau[i]) if steps[i] else None,
            final_distance_error=float(abs(last_y1[i])) if steps[i] else None,
            final_speed_error=float(abs(last_ev[i])) if steps[i] else None,
            direction=direction,
            event_type=etype,
            event_time=float(ev["time"]) if ev and "time" in ev else None,
            event_message=str(ev.get("message", "")) if ev else None,
            temporary_paths=int(n_tmp[i]),
            x_final=X[i].copy(),
        )
        if record:
            r.t = np.array(rec_t[i])
            r.x = np.array(rec_x[i]).reshape(len(rec_x[i]), nx)
            r.u = np.array(rec_u[i]).reshape(len(rec_u[i]), nu)
        out.append(r)
    return BatchResult(out, time.perf_counter() - wall0, control_steps=n)
