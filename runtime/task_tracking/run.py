"""Run a task-line scenario: simulate the plant (the generated ``forward_dynamics`` of
M' eta' + V' + G' = tau) under computed torque and write trajectory.csv, summary.json and the
figures tip_path.png, angles.png, det_J.png (a redundant task: sigma_J.png, the smallest
singular value of J and the null-space posture error), errors.png and, where the package
draws its robot (runtime/posture.py), posture.png (posture.gif with --animate).

The summary's metrics: the tip's error |E - E_d| (initial, final, peak, and the time after
which it stays below ``controller.error_bound``), the tip's largest distance from its line
(geometry, whatever the timing), the whole task error, peak torques, the smallest |det J| and
the largest cond J met; a singular posture is an event that stops the run (exit 1 at the CLI).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from runtime import holonomic, posture
from runtime.controllers.task_redundant import sigma_min
from runtime.crack_sealing.run import Settling
from runtime.integrate import Progress, simulate
from runtime.output import RunOutput
from runtime.package import layout
from runtime.posture import Path3
from runtime.task_tracking import figures
from runtime.task_tracking.control import ComputedTorque, Loop
from runtime.task_tracking.scenario import build
from runtime.task_tracking.sigma_loop import SigmaLoop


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
    ctl = ComputedTorque(k, su.p_ctl, su.task, ctl_t["kp"], ctl_t["kv"], su.family,
                         su.resolver)
    redundant = su.resolver is not None
    loop: Loop | SigmaLoop = SigmaLoop(ctl, su.sigma_min) if redundant else Loop(ctl, su.monitor)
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
        states = list(zip(q, eta, strict=True))
        Js = [ctl.jacobian(qi, ei) for qi, ei in states]
        sigma = np.array([sigma_min(J) for J in Js])
        # a square J: det J; a redundant one: sigma_min(J) and the null-space posture error
        return {"t": t, "q": q, "eta": eta, "task_x": x, "xd": xd, "e": xd - x, "tau": tau,
                "det": sigma if redundant else np.array([ctl.det(qi, ei) for qi, ei in states]),
                "sigma": sigma, "cond": np.array([np.linalg.cond(J) for J in Js]),
                "posture_err": np.array([su.resolver.posture_error(qi, ei)
                                         for qi, ei in states]) if redundant else np.zeros(len(t)),
                "tip_err": np.linalg.norm(tip - xd[:, su.tip], axis=1),
                "dist": line_distance(tip, *line)}

    seen = _LineMetrics(bound)
    bar = Progress(name or "task_line_control", enabled=progress)

    def singular(t: float, x: np.ndarray) -> float:  # solve_ivp marks it terminal
        return loop.margin(t, x)

    thinned = su.integrator.record_every > 1  # else the record holds every instant
    project = holonomic.state_projector(k, p)  # None without configuration constraints
    res = simulate(plant, loop, x0 if project is None else project(x0), None, su.integrator,
                   progress=bar, ivp_events=lambda mem: [singular], on_ivp_event=loop.on_event,
                   observe=(lambda b: seen.add(series(b.t, b.x, b.u))) if thinned else None,
                   project=project)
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
    det, cond, tip_err, dist, posture_err = (
        cs[c] for c in ("det", "cond", "tip_err", "dist", "posture_err"))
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
        "max_cond_J": seen.cond_max, "min_sigma_J": seen.sigma_min,
        "kp": ctl_t["kp"], "kv": ctl_t["kv"], "exact_model": bool(np.array_equal(p, su.p_ctl)),
        "redundant": redundant, "steps": steps,
    }
    if redundant:
        metrics.update({"initial_posture_error": seen.initial_posture_error,
                        "final_posture_error": float(final["posture_err"][0]),
                        "max_posture_error": seen.max_posture_error})
    else:
        metrics["min_abs_det_J"] = seen.det_min
    summary = {"scenario": name, "kind": "task_line_control", "title": scenario.get("title", ""),
               "model": su.model, "family": su.family, "completed": res.completed,
               "events": res.events, "metrics": metrics, "params": su.params,
               "controller_params": dict(zip(k.PARAMS, su.p_ctl.tolist(), strict=True)),
               "integrator": su.integrator.summary(len(res.t)),
               "backend": getattr(k, "BACKEND", "numpy"),
               "out_dir": str(out_dir)}
    names = su.output.names
    cols = ["t", *k.COORDINATES, *k.SPEEDS, *names, *(f"{n}_d" for n in names), *k.INPUTS,
            "sigma_min_J" if redundant else "det_J", "cond_J", "tip_error", "tip_line_distance",
            *(["posture_error"] if redundant else [])]
    data = np.hstack([ts[:, None], q, eta, x, xd, tau, det[:, None], cond[:, None],
                      tip_err[:, None], dist[:, None],
                      *([posture_err[:, None]] if redundant else [])])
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
        if redundant:
            folder.save_figure(figures.fig_sigma(ts, cs["sigma"], su.sigma_min, posture_err,
                                                 f"{su.model}: redundant task ({su.family})",
                                                 stop), "sigma_J.png")
        else:
            why = next((e.get("factor_condition") for e in res.events if "factor" in e), None)
            folder.save_figure(figures.fig_det(
                ts, det, f"{su.model}: |det J| ({su.family})"
                + (f", stopped where {why}" if why else ""), stop), "det_J.png")
        folder.save_figure(figures.fig_errors(ts, tip_err, dist, np.linalg.norm(e, axis=1),
                                              bound, title), "errors.png")
        if posture.available(k):  # the robot itself, from the package's posture kernels
            paths = task_paths(tip, line, x[:, base] if len(base) == 2 else None)
            folder.save_figure(posture.fig_posture(k, p, ts, q, paths, title), "posture.png")
            if animate:
                posture.animate(folder.file("posture.gif"), k, p, ts, q, paths, su.model)
    return summary


class _LineMetrics:
    """The task-line run's metrics over every control instant (and the final state), block by
    block: the first tip error, the largest tip error, line distance and task error, the tip's
    settling time (:class:`~runtime.crack_sealing.run.Settling`), peak torques, the smallest
    |det J| and sigma_min(J), the largest cond J and the null-space posture error (a
    redundant task)."""

    def __init__(self, bound: float):
        self.settle = Settling(bound)
        self.initial_tip_error: float | None = None
        self.max_tip_error = self.max_line_distance = self.max_task_error = 0.0
        self.peak: np.ndarray | None = None
        self.det_min, self.cond_max, self.sigma_min = np.inf, 0.0, np.inf
        self.initial_posture_error: float | None = None
        self.max_posture_error = 0.0
        self.instants = 0

    def add(self, s: dict[str, np.ndarray]) -> None:
        """The next instants' series (``series`` of :func:`run`)."""
        if not len(s["t"]):
            return
        if self.initial_tip_error is None:
            self.initial_tip_error = float(s["tip_err"][0])
            self.initial_posture_error = float(s["posture_err"][0])
        self.instants += len(s["t"])
        self.settle.add(s["t"], s["tip_err"])
        self.max_tip_error = max(self.max_tip_error, float(s["tip_err"].max()))
        self.max_line_distance = max(self.max_line_distance, float(s["dist"].max()))
        self.max_task_error = max(self.max_task_error, float(np.abs(s["e"]).max()))
        peak = np.abs(s["tau"]).max(0)
        self.peak = peak if self.peak is None else np.maximum(self.peak, peak)
        self.det_min = min(self.det_min, float(np.abs(s["det"]).min()))
        self.cond_max = max(self.cond_max, float(s["cond"].max()))
        self.sigma_min = min(self.sigma_min, float(s["sigma"].min()))
        self.max_posture_error = max(self.max_posture_error, float(s["posture_err"].max()))


def task_paths(tip: np.ndarray, line: np.ndarray, base: np.ndarray | None) -> list[Path3]:
    """The tip's path and its desired line (on the ground where the tip is planar) and the
    base point's path on the ground, for the posture figure."""

    def space(pts: np.ndarray) -> np.ndarray:
        return pts if pts.shape[1] == 3 else np.c_[pts, np.zeros(len(pts))]

    out = [Path3(space(line), "k--", "desired tip path"), Path3(space(tip), "r-", "tip")]
    if base is not None:
        out.append(Path3(space(base), "b-", "base point (ground)"))
    return out
