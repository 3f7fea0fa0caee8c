"""Run a task-line scenario: simulate the plant (the generated ``forward_dynamics`` of
M' eta' + V' + G' = tau) under computed torque and write trajectory.csv, summary.json and the
figures tip_path.png, angles.png, det_J.png, errors.png.

The summary's metrics: the tip's error |E - E_d| (initial, final, peak, and the time after
which it stays below ``controller.error_bound``), the tip's largest distance from its line
(geometry, whatever the timing), the whole task error, peak torques, the smallest |det J| and
the largest cond J met; a singular posture is an event that stops the run (exit 1 at the CLI).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from runtime import layout
from runtime.crack_sealing.run import Settling
from runtime.integrate import Progress, simulate
from runtime.output import RunOutput
from runtime.task_tracking import figures
from runtime.task_tracking.control import ComputedTorque, Loop
from runtime.task_tracking.scenario import build


def line_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point (N, d) from the straight line through a and b."""
    d = (b - a) / np.linalg.norm(b - a)
    rel = points - a
    return np.linalg.norm(rel - np.outer(rel @ d, d), axis=1)


def run(scenario: dict[str, Any], out_dir: Path, backend: str, animate: bool = False,
        progress: bool = False, name: str | None = None) -> dict[str, Any]:
    """Validate, simulate the closed loop, write the output folder; return the summary."""
    su = build(scenario, backend)
    k, p, ctl_t = su.kernels, su.p, su.controller
    state = layout.state(k)
    ctl = ComputedTorque(k, su.p_ctl, su.task, ctl_t["kp"], ctl_t["kv"], su.family)
    loop = Loop(ctl, su.monitor)
    x0 = np.zeros(len(state.names))
    x0[state.q] = su.q0  # at rest

    def plant(t: float, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        return k.forward_dynamics(*state.split(x), tau, p)

    line = np.array([su.task.x0[su.tip], su.task.x1[su.tip]])
    base = [i for i in range(len(su.output.names)) if i not in su.tip]
    bound = ctl_t["error_bound"]

    def series(t: np.ndarray, xs: np.ndarray, tau: np.ndarray) -> dict[str, np.ndarray]:
        """The per-instant quantities of the summary and the trajectory at times ``t``."""
        q, eta = state.split(xs)
        x = np.array([su.output(qi, ei, p)[0] for qi, ei in zip(q, eta, strict=True)])
        xd = np.array([su.task.at(ti)[0] for ti in t])
        tip = x[:, su.tip]
        return {"t": t, "q": q, "eta": eta, "task_x": x, "xd": xd, "e": xd - x, "tau": tau,
                "det": np.array([ctl.det(qi, ei) for qi, ei in zip(q, eta, strict=True)]),
                "cond": np.array([np.linalg.cond(ctl.jacobian(qi, ei))
                                  for qi, ei in zip(q, eta, strict=True)]),
                "tip_err": np.linalg.norm(tip - xd[:, su.tip], axis=1),
                "dist": line_distance(tip, *line)}

    seen = _LineMetrics(bound)
    bar = Progress(name or "task_line_control", enabled=progress)

    def singular(t: float, x: np.ndarray) -> float:  # solve_ivp marks it terminal
        return loop.margin(t, x)

    thinned = su.integrator.record_every > 1  # else the record holds every instant
    res = simulate(plant, loop, x0, None, su.integrator, progress=bar,
                   ivp_events=lambda mem: [singular], on_ivp_event=loop.on_event,
                   observe=(lambda b: seen.add(series(b.t, b.x, b.u))) if thinned else None)
    bar.close()
    rec = series(res.t, res.x, res.u) if len(res.t) else None
    if rec is not None and not thinned:
        seen.add(rec)
    steps = seen.instants  # control instants applied
    tau_final = loop.torque(res.t_final, res.x_final) if res.completed else \
        res.u[-1] if len(res.u) else np.zeros(len(k.INPUTS))
    final = series(np.array([res.t_final]), res.x_final[None, :], tau_final[None, :])
    seen.add(final)  # the state the run ended in, as the record's last row
    cs = {c: np.concatenate([rec[c], final[c]]) if rec is not None else final[c]
          for c in final}
    ts, q, eta, x, xd, e, tau = (cs[c] for c in ("t", "q", "eta", "task_x", "xd", "e", "tau"))
    det, cond, tip_err, dist = (cs[c] for c in ("det", "cond", "tip_err", "dist"))
    tip = x[:, su.tip]
    stop = None if res.completed else float(res.t_final)
    metrics = {
        "final_time": float(res.t_final),
        "initial_tip_error": seen.initial_tip_error,
        "final_tip_error": float(final["tip_err"][0]),
        "max_tip_error": seen.max_tip_error,
        "tip_error_below_bound_after": seen.settle.time,
        "max_tip_line_distance": seen.max_line_distance,
        "max_task_error": seen.max_task_error,
        "final_task_error": float(np.abs(final["e"][0]).max()),
        "error_bound": bound,
        "peak_torques": dict(zip(k.INPUTS, seen.peak.tolist(), strict=True)),
        "min_abs_det_J": seen.det_min, "max_cond_J": seen.cond_max,
        "kp": ctl_t["kp"], "kv": ctl_t["kv"], "exact_model": bool(np.array_equal(p, su.p_ctl)),
        "steps": steps,
    }
    summary = {"scenario": name, "kind": "task_line_control", "title": scenario.get("title", ""),
               "model": su.model, "family": su.family, "completed": res.completed,
               "events": res.events, "metrics": metrics, "params": su.params,
               "controller_params": dict(zip(k.PARAMS, su.p_ctl.tolist(), strict=True)),
               "integrator": su.integrator.summary(len(res.t)),
               "backend": getattr(k, "BACKEND", "numpy"),
               "out_dir": str(out_dir)}
    names = su.output.names
    cols = ["t", *k.COORDINATES, *k.SPEEDS, *names, *(f"{n}_d" for n in names), *k.INPUTS,
            "det_J", "cond_J", "tip_error", "tip_line_distance"]
    data = np.hstack([ts[:, None], q, eta, x, xd, tau, det[:, None], cond[:, None],
                      tip_err[:, None], dist[:, None]])
    angles = [i for i, c in enumerate(k.MANIFEST["coordinates"]) if c.get("unit") == "rad"]
    title = scenario.get("title") or su.model
    with RunOutput(out_dir) as folder:
        folder.write_trajectory(cols, data)
        folder.write_summary(summary)
        folder.save_figure(figures.fig_tip_path(
            tip, line, x[:, base] if len(base) == 2 else None,
            np.array([su.task.x0[base], su.task.x1[base]]) if len(base) == 2 else None,
            f"{su.model}: tip against its line"), "tip_path.png")
        folder.save_figure(figures.fig_angles(ts, q[:, angles], [k.COORDINATES[i] for i in angles],
                                              f"{su.model}: posture angles", stop), "angles.png")
        why = next((e.get("factor_condition") for e in res.events if "factor" in e), None)
        folder.save_figure(figures.fig_det(
            ts, det, f"{su.model}: |det J| ({su.family})"
            + (f", stopped where {why}" if why else ""), stop), "det_J.png")
        folder.save_figure(figures.fig_errors(ts, tip_err, dist, np.linalg.norm(e, axis=1),
                                              bound, title), "errors.png")
    return summary


class _LineMetrics:
    """The task-line run's metrics over every control instant (and the final state), block by
    block: the first tip error, the largest tip error, line distance and task error, the tip's
    settling time (:class:`~runtime.crack_sealing.run.Settling`), peak torques, the smallest
    |det J| and the largest cond J."""

    def __init__(self, bound: float):
        self.settle = Settling(bound)
        self.initial_tip_error: float | None = None
        self.max_tip_error = self.max_line_distance = self.max_task_error = 0.0
        self.peak: np.ndarray | None = None
        self.det_min, self.cond_max = np.inf, 0.0
        self.instants = 0

    def add(self, s: dict[str, np.ndarray]) -> None:
        """The next instants' series (``series`` of :func:`run`)."""
        if not len(s["t"]):
            return
        if self.initial_tip_error is None:
            self.initial_tip_error = float(s["tip_err"][0])
        self.instants += len(s["t"])
        self.settle.add(s["t"], s["tip_err"])
        self.max_tip_error = max(self.max_tip_error, float(s["tip_err"].max()))
        self.max_line_distance = max(self.max_line_distance, float(s["dist"].max()))
        self.max_task_error = max(self.max_task_error, float(np.abs(s["e"]).max()))
        peak = np.abs(s["tau"]).max(0)
        self.peak = peak if self.peak is None else np.maximum(self.peak, peak)
        self.det_min = min(self.det_min, float(np.abs(s["det"]).min()))
        self.cond_max = max(self.cond_max, float(s["cond"].max()))
