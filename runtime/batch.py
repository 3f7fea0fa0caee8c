"""Batched closed-loop simulation of many path-following members (issue 6).

One call integrates N members -- each a :class:`runtime.experiments.path_following.Setup`
(its own initial state, plant parameters, controller and options) -- with the same
fixed-step RK4 and zero-order hold as :func:`runtime.integrate.simulate` (``method =
"rk4"``, ``feedback = "sampled"``):

* at each control instant the controller of every still-running member is evaluated in
  Python (``PathFollowingController.step`` is a pure function of state and memory, so it is
  mapped over the members); a member whose controller raises :class:`StopRun` (singular
  Phi, diverging torque) stops there and is classified, the others go on;
* the plant of all running members is then advanced in one batched RK4 step over the
  generated kernels: ``forward_dynamics`` called once per RK4 stage on arrays of shape
  (N_running, n) with the per-member plant parameters (N_running, len(PARAMS)); a member
  whose state becomes non-finite stops as ``diverged``.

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

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from runtime.integrate import StopRun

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
    P = np.array([s.p_plant for s in setups], dtype=float)        # (N, np)
    ctrls = [s.controller for s in setups]
    mems = [c.initial_memory(X[i]) for i, c in enumerate(ctrls)]
    ip = {name: j for j, name in enumerate(K.PARAMS)}
    cb = P[:, ip["r"]] / 2.0                                      # c b = r / 2 (plant)
    cgain = P[:, ip["r"]] / (2.0 * P[:, ip["b"]])
    y2d = np.array([c.opts.speed for c in ctrls])
    sd = np.array([s.table["output"]["settle_distance"] for s in setups])
    ss = np.array([s.table["output"]["settle_speed"] for s in setups])

    running = np.ones(N, bool)
    completed = np.ones(N, bool)
    steps = np.zeros(N, int)
    t_final = np.zeros(N)
    last_bad = np.full(N, -1)                 # last instant where the settle test failed
    last_ok = np.zeros(N, bool)
    peak_tau = np.zeros(N)
    last_y1 = np.full(N, np.nan)
    last_ev = np.full(N, np.nan)
    proj_sum = np.zeros(N)
    proj_cnt = np.zeros(N, int)
    events: list[dict[str, Any] | None] = [None] * N
    rec_t: list[list[float]] = [[] for _ in range(N)] if record else []
    rec_x: list[list[np.ndarray]] = [[] for _ in range(N)] if record else []
    rec_u: list[list[np.ndarray]] = [[] for _ in range(N)] if record else []
    U = np.zeros((N, len(K.INPUTS)))

    def stop(i: int, ev: dict[str, Any], t: float) -> None:
        running[i] = False
        completed[i] = False
        events[i] = ev
        t_final[i] = t

    for k in range(n):
        t = k * h
        idx = np.flatnonzero(running)
        if not len(idx):
            break
        for i in idx:
            x = X[i]
            try:
                u, mem, diag = ctrls[i].step(t, x, mems[i])
            except StopRun as e:
                stop(i, e.event, t)
                continue
            mems[i] = mem
            U[i] = u
            steps[i] = k + 1
            if record:
                rec_t[i].append(t)
                rec_x[i].append(x.copy())
                rec_u[i].append(np.array(u, dtype=float))
            y1 = diag[0]
            ev = cb[i] * (x[4] + x[5]) - y2d[i]
            last_y1[i], last_ev[i] = y1, ev
            ok = abs(y1) < sd[i] and abs(ev) < ss[i]
            last_ok[i] = ok
            if not ok:
                last_bad[i] = k
            a = max(abs(float(u[0])), abs(float(u[1])))
            if a > peak_tau[i]:
                peak_tau[i] = a
            if k >= tail_from:
                seg = int(diag[7])
                tg = setups[i].path.project(seg, float(x[0]), float(x[1])).tangent
                phi = cgain[i] * (x[2] - x[3])
                proj_sum[i] += tg[0] * math.cos(phi) + tg[1] * math.sin(phi)
                proj_cnt[i] += 1
            if not abs(y1) <= distance_max:
                stop(i, {"type": "diverged", "time": t,
                         "message": f"diverged: |y1| = {abs(y1):.3g} m > {distance_max} m"}, t)
        idx = np.flatnonzero(running)
        if not len(idx):
            break
        # Batched plant: RK4 with the torque held, all running members at once.
        Xa, Ua, Pa = X[idx], U[idx], P[idx]

        def f(_t: float, xx: np.ndarray, Ua: np.ndarray = Ua, Pa: np.ndarray = Pa) -> np.ndarray:
            return K.forward_dynamics(xx[:, :4], xx[:, 4:], Ua, Pa)

        xn = Xa
        for j in range(cfg.substeps):
            tj = t + j * hsub
            k1 = f(tj, xn)
            k2 = f(tj + 0.5 * hsub, xn + 0.5 * hsub * k1)
            k3 = f(tj + 0.5 * hsub, xn + 0.5 * hsub * k2)
            k4 = f(tj + hsub, xn + hsub * k3)
            xn = xn + (hsub / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        fin = np.all(np.isfinite(xn), axis=1)
        for jj in np.flatnonzero(~fin):
            stop(int(idx[jj]), {"type": "integration_failure", "time": t + h,
                                "message": "state became non-finite"}, t + h)
        X[idx[fin]] = xn[fin]
        t_final[idx[fin]] = t + h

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
            temporary_paths=int(getattr(mems[i], "n_temporary", 0)),
            x_final=X[i].copy(),
        )
        if record:
            r.t = np.array(rec_t[i])
            r.x = np.array(rec_x[i]).reshape(len(rec_x[i]), X.shape[1])
            r.u = np.array(rec_u[i]).reshape(len(rec_u[i]), U.shape[1])
        out.append(r)
    return BatchResult(out, time.perf_counter() - wall0, control_steps=n)
