"""Batched closed-loop simulation of many path-following members (issue 6).

One call integrates N members -- each a :class:`runtime.experiments.path_following.Setup`
(its own initial state, plant parameters, controller and options) -- with the fixed-step
RK4 and zero-order hold of :func:`runtime.integrate.simulate` (``method = "rk4"``,
``feedback = "sampled"``):

* at each control instant the one path-following controller
  (:class:`runtime.controllers.path_following.PathFollowing`) evaluates all running
  members together; a member the monitor stops (singular Phi, diverging torque) is dropped
  with its event, the others go on;
* the plant of all running members is then advanced over the control period in one
  batched RK4 call (``rk4_forward_dynamics_batch`` of the C kernels; with the NumPy
  kernels :func:`runtime.integrate.rk4_step` on arrays of shape (N_running, n)), each
  member with its own plant parameters; a member whose state becomes non-finite stops as
  ``integration_failure``.

On the C backend with the compiled path-following stepper the batch goes through it instead
(runtime/controllers/stepper.py: the rows advanced in C in lane blocks -- the law, the plant's
RK4 and the metrics for a block of rows at a time, vectorized across the rows, and the rows
split over threads -- between the instants at which the controller decides, those instants
in Python as above; the same results to rounding).

No trajectory is kept by default; the run metrics (runtime/metrics.py: convergence time,
peak torque, direction, final errors) are accumulated on line. ``record=True`` also keeps
every member's samples (t, x, u).

Outcomes (:data:`OUTCOMES`): ``converged`` (completed, settled from some instant to the
end, heading along the path), ``wrong_direction`` (the same but travelling against the
path), ``not_converged`` (the horizon ended first), ``singular_phi`` (the singularity
monitor stopped it), ``diverged`` (torque above ``torque_max``, a non-finite state, or the
look-ahead point farther than ``distance_max`` from the path).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from runtime.controllers import stepper
from runtime.controllers.path_following import PathFollowing
from runtime.integrate import rk4_step
from runtime.metrics import Tracker
from runtime.package import layout
from runtime.paths import project

__all__ = ["OUTCOMES", "BatchResult", "MemberResult", "classify",
           "simulate_batch"]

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
                   distance_max: float = 1e3, threads: int | None = None) -> BatchResult:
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
    threads : int, optional
        Threads the compiled stepper splits the rows over (default: every core; a sweep's
        workers use 1).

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
    state = layout.state(K)
    obs = layout.Observables(K)
    obs.require("forward_speed", "heading", "axle")

    ctrl = PathFollowing(K, [s.member for s in setups])
    mem = ctrl.initial_memory()
    X = np.array([s.x0 for s in setups], dtype=float)
    P = np.array([s.p_plant for s in setups], dtype=float)       # plant parameters by row
    rows = np.arange(N)                                          # member of each row
    same_p = np.array_equal(P, ctrl.rows.p)
    y2d = np.array([s.member.options.speed for s in setups])  # by row
    out = [s.table["output"] for s in setups]
    tracker = Tracker(np.array([o["settle_distance"] for o in out]),
                      np.array([o["settle_speed"] for o in out]), n, h)
    if stepper.available(K, cfg):  # C: rows between decisions in C
        got = stepper.simulate_rows(ctrl, mem, X, P, y2d, tracker, cfg, distance_max, record,
                                    same_p, threads)
        return _results(K, N, X.shape[1], got, tracker, record, wall0, n, h)
    completed = np.ones(N, bool)
    steps = np.zeros(N, int)
    t_final = np.zeros(N)
    x_final = X.copy()
    n_tmp = np.zeros(N, int)
    events: list[dict[str, Any] | None] = [None] * N
    rec: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = []
    rk4_batch = getattr(K, "rk4_forward_dynamics_batch", None)
    # C steps write into two buffers in turn (never the one being read)
    xbufs = (np.empty_like(X), np.empty_like(X)) if rk4_batch is not None else ()
    cur = 0

    def stop(sel: np.ndarray, n_steps: int, t: float, evs: list[dict[str, Any]] | None,
             m: Any) -> None:
        """Members of the rows ``sel`` end here (``evs``: their events; None: completed)."""
        i = rows[sel]
        steps[i], t_final[i], x_final[i] = n_steps, t, X[sel]
        n_tmp[i] = m.n_temporary[sel]
        tracker.retire(sel, i)
        if evs is not None:
            completed[i] = False
            for j, ev in zip(i, evs, strict=True):
                events[j] = ev

    def drop(keep: np.ndarray) -> Any:
        """Keep only the rows ``keep`` of the controller, tracker and per-row arrays; returns
        the memory of those rows."""
        nonlocal rows, P, y2d
        ctrl.keep(keep)
        tracker.keep(keep)
        rows, P, y2d = rows[keep], P[keep], y2d[keep]
        return mem.keep(keep)

    k = -1
    for k in range(n):
        t = k * h
        U, mem, sample, stops = ctrl.step(t, X, mem)
        ok = np.ones(len(rows), bool)
        if stops:  # stopped before this instant's sample
            sel = np.fromiter(stops, int, len(stops))
            ok[sel] = False
            stop(sel, k, t, [stops[i] for i in sel], mem)
        if record:
            rec.append((k, rows[ok], X[ok], U[ok]))
        if same_p:  # the plant's observables are the controller's
            ob = sample.obs
        else:
            ob = obs(*(np.ascontiguousarray(v) for v in state.split(X)), P)
        proj = None
        if tracker.wants_projection(k):
            _, tgx, tgy = project(mem.dk, mem.da, mem.db, mem.dc, mem.dd, *ob.point("axle"))
            phi = ob["heading"]
            proj = tgx * np.cos(phi) + tgy * np.sin(phi)
        y1 = sample.y1
        tracker.add(k, y1, ob["forward_speed"] - y2d, U, proj)  # stopped rows: retired above
        far = ok & ~(np.abs(y1) <= distance_max)
        if far.any():
            sel = np.flatnonzero(far)
            stop(sel, k + 1, t, [{"type": "diverged", "time": t, "message":
                                  f"diverged: |y1| = {abs(y1[i]):.3g} m > {distance_max} m"}
                                 for i in sel], mem)
            ok &= ~far
        if not ok.all():
            keep = np.flatnonzero(ok)
            mem = drop(keep)
            X, U = X[keep], U[keep]
        if not len(rows):
            break
        # Batched plant: RK4 with the torque held, all running members at once.
        if rk4_batch is not None:
            cur ^= 1
            xn = rk4_batch(X, U, P, hsub, cfg.substeps, out=xbufs[cur][:len(X)])
        else:
            def f(_t: float, x: np.ndarray, U: np.ndarray = U, P: np.ndarray = P) -> np.ndarray:
                return K.forward_dynamics(*state.split(x), U, P)

            xn = X
            for j in range(cfg.substeps):
                xn = rk4_step(f, t + j * hsub, xn, hsub)
        fin = np.isfinite(xn).all(axis=1)
        if not fin.all():
            sel = np.flatnonzero(~fin)
            stop(sel, k + 1, t + h, [{"type": "integration_failure", "time": t + h,
                                      "message": "state became non-finite"} for _ in sel], mem)
            keep = np.flatnonzero(fin)
            mem = drop(keep)
            xn = xn[keep]
        X = xn
    if len(rows):
        stop(np.arange(len(rows)), k + 1, (k + 1) * h, None, mem)
    recs: list[tuple[list[float], list[np.ndarray], list[np.ndarray]]] | None = None
    if record:
        recs = [([], [], []) for _ in range(N)]
        for kk, mk, xk, uk in rec:
            for j, i in enumerate(mk):
                recs[i][0].append(kk * h)
                recs[i][1].append(xk[j])
                recs[i][2].append(uk[j])
    got = {"completed": completed, "steps": steps, "t_final": t_final, "x_final": x_final,
           "n_tmp": n_tmp, "events": events, "recs": recs}
    return _results(K, N, X.shape[1], got, tracker, record, wall0, n, h)


def _results(K: Any, N: int, nx: int, got: dict[str, Any], tracker: Tracker, record: bool,
             wall0: float, n: int, h: float) -> BatchResult:
    """The members' results from the run's per-member arrays and the retired metrics."""
    completed, steps, t_final, x_final = (got[k] for k in ("completed", "steps", "t_final",
                                                            "x_final"))
    n_tmp, events, recs = got["n_tmp"], got["events"], got["recs"]
    nu = len(K.INPUTS)
    results: list[MemberResult] = []
    for i in range(N):
        ev = events[i]
        etype = ev.get("type") if ev else None
        mt = tracker.result(i, bool(completed[i]))
        r = MemberResult(
            outcome=classify(bool(completed[i]), etype, mt.convergence_time is not None,
                             mt.direction),
            completed=bool(completed[i]),
            t_final=float(t_final[i]),
            steps=int(steps[i]),
            convergence_time=mt.convergence_time,
            peak_torque=mt.peak_torque,
            final_distance_error=mt.final_distance_error,
            final_speed_error=mt.final_speed_error,
            direction=mt.direction,
            event_type=etype,
            event_time=float(ev["time"]) if ev and "time" in ev else None,
            event_message=str(ev.get("message", "")) if ev else None,
            temporary_paths=int(n_tmp[i]),
            x_final=x_final[i].copy(),
        )
        if record:
            ts, xs, us = recs[i]
            r.t = np.array(ts)
            r.x = np.array(xs).reshape(len(xs), nx)
            r.u = np.array(us).reshape(len(us), nu)
        results.append(r)
    return BatchResult(results, time.perf_counter() - wall0, control_steps=n)
