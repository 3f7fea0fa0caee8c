"""Paper 001's crack-sealing task on any robot with a task family (kind =
"crack_sealing_task"): the tool's ground point follows the crack while the base point
drives the platform path, on one time law, by computed torque through the generated kernels.

The law is the task-line one (runtime/task_tracking/control.py): x''* = x_d'' + Kv (x_d' -
x') + Kp (x_d - x), eta'* from the square J (task_square.py) or, for a redundant task, the
weighted pseudo-inverse with a posture task in its null space (task_redundant.py), tau =
M' eta'* + V' + G'. The square J is watched by the det J monitor, a redundant one by its
smallest singular value; either stops the run at a singular posture (exit 1). The metrics
are computed at every control instant (the ``observe`` stream of runtime.integrate.simulate),
whatever ``integrator.record_every`` keeps; the summary says what was kept and the backend.
Writes trajectory.csv, summary.json, paths.png (crack, platform path and the motion, as paper 001
Fig. 3), torques.png, errors.png, sigma_J.png or det_J.png, posture.png where the package
draws its robot, and with --animate posture.gif.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runtime import holonomic, posture
from runtime.controllers.task_redundant import sigma_min  # noqa: E402
from runtime.crack_sealing import figures  # noqa: E402
from runtime.crack_sealing.run import Settling  # noqa: E402
from runtime.crack_sealing.task_scenario import build  # noqa: E402
from runtime.integrate import Progress, simulate  # noqa: E402
from runtime.output import RunOutput  # noqa: E402
from runtime.package import layout  # noqa: E402
from runtime.posture import Path3  # noqa: E402
from runtime.task_tracking import figures as task_figures  # noqa: E402
from runtime.task_tracking.control import ComputedTorque, Loop  # noqa: E402
from runtime.task_tracking.sigma_loop import SigmaLoop  # noqa: E402


def fig_paths(crack: np.ndarray, platform: np.ndarray, tip: np.ndarray, base: np.ndarray,
              title: str) -> Any:
    """The crack and the platform path (desired) with the tool's and base point's motion."""
    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    ax.plot(*crack.T, "k--", lw=1.2, label="crack (tool's desired path)")
    ax.plot(*platform.T, "b:", lw=1.2, label="base point's desired path")
    ax.plot(*tip.T, "-", color="tab:red", lw=1.4, label="tool (ground point)")
    ax.plot(*base.T, "-", color="tab:blue", lw=1.0, label="base point")
    ax.plot(*tip[0], "o", color="tab:red", ms=4)
    ax.plot(*base[0], "o", color="tab:blue", ms=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="best")
    return fig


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

    def singular(t: float, x: np.ndarray) -> float:  # solve_ivp marks it terminal
        return loop.margin(t, x)

    base, tip = list(su.task.base), list(su.task.tip)

    def series(t: np.ndarray, xs: np.ndarray, tau: np.ndarray) -> dict[str, np.ndarray]:
        """The per-instant quantities of the summary and the trajectory at times ``t``."""
        q, eta = state.split(xs)
        states = list(zip(q, eta, strict=True))
        x = np.array([su.output(qi, ei, p)[0] for qi, ei in states])
        xd = np.array([su.task.at(ti)[0] for ti in t])
        e = xd - x
        sigma = np.array([sigma_min(ctl.jacobian(qi, ei)) for qi, ei in states])
        # a square J: det J; a redundant one: sigma_min(J) and the null-space posture error
        return {"t": t, "q": q, "eta": eta, "task_x": x, "xd": xd, "e": e, "tau": tau,
                "sigma": sigma,
                "det": sigma if redundant else np.array([ctl.det(qi, ei) for qi, ei in states]),
                "posture_err": np.array([su.resolver.posture_error(qi, ei)
                                         for qi, ei in states]) if redundant else np.zeros(len(t)),
                "err_B": np.linalg.norm(e[:, base], axis=1),
                "err_T": np.linalg.norm(e[:, tip], axis=1)}

    bound = ctl_t["error_bound"]
    seen = _TaskMetrics(bound)
    bar = Progress(name or "crack_sealing_task", enabled=progress)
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
    ts, q, eta, x, xd, tau = (cs[c] for c in ("t", "q", "eta", "task_x", "xd", "tau"))
    det, sigma, err_B, err_T = (cs[c] for c in ("det", "sigma", "err_B", "err_T"))
    posture_err = cs["posture_err"] if redundant else None
    metrics: dict[str, Any] = {
        "final_time": float(res.t_final),
        "initial_base_error": seen.initial[0], "initial_tip_error": seen.initial[1],
        "final_base_error": float(final["err_B"][0]),
        "final_tip_error": float(final["err_T"][0]),
        "base_error_below_bound_after": seen.settle_B.time,
        "tip_error_below_bound_after": seen.settle_T.time,
        "max_task_error": seen.max_task_error,
        "final_task_error": float(np.abs(final["e"][0]).max()),
        "error_bound": bound,
        "peak_torques": dict(zip(k.INPUTS, seen.peak.tolist(), strict=True)),
        "min_sigma_J": seen.sigma_min, "redundant": redundant,
        "kp": ctl_t["kp"], "kv": ctl_t["kv"], "exact_model": bool(np.array_equal(p, su.p_ctl)),
        "steps": steps,
    }
    if redundant:
        metrics.update({"initial_posture_error": seen.initial_posture_error,
                        "final_posture_error": float(final["posture_err"][0])})
    else:
        metrics["min_abs_det_J"] = seen.det_min
    summary = {"scenario": name, "kind": "crack_sealing_task",
               "title": scenario.get("title", ""), "model": su.model, "family": su.family,
               "completed": res.completed, "events": res.events, "metrics": metrics,
               "params": su.params,
               "controller_params": dict(zip(k.PARAMS, su.p_ctl.tolist(), strict=True)),
               "integrator": su.integrator.summary(len(res.t)),
               "backend": getattr(k, "BACKEND", "numpy"),
               "out_dir": str(out_dir)}
    names = su.output.names
    cols = ["t", *k.COORDINATES, *k.SPEEDS, *names, *(f"{n}_d" for n in names), *k.INPUTS,
            "sigma_min_J" if redundant else "det_J", "base_error", "tip_error",
            *(["posture_error"] if redundant else [])]
    data = np.hstack([ts[:, None], q, eta, x, xd, tau, det[:, None], err_B[:, None],
                      err_T[:, None], *([posture_err[:, None]] if redundant else [])])
    title = scenario.get("title") or su.model
    crack, platform = su.task.crack.sample(), su.task.platform.sample()
    stop = None if res.completed else float(res.t_final)
    with RunOutput(out_dir) as folder:
        folder.write_trajectory(cols, data)
        folder.write_summary(summary)
        folder.save_figure(fig_paths(crack, platform, x[:, tip], x[:, base],
                                     f"{su.model}: crack sealing (paper 001's task)"),
                           "paths.png")
        folder.save_figure(figures.fig_series(ts, tau, list(k.INPUTS), "torque (N m)",
                                              f"{su.model}: input torques"), "torques.png")
        folder.save_figure(figures.fig_errors(ts, err_B, err_T, bound,
                                              f"{su.model}: base point (F) and tool (E) "
                                              f"errors (Kp = {ctl_t['kp']:g}, "
                                              f"Kv = {ctl_t['kv']:g})"), "errors.png")
        if redundant:
            folder.save_figure(task_figures.fig_sigma(ts, sigma, su.sigma_min, posture_err,
                                                      f"{su.model}: redundant task", stop),
                               "sigma_J.png")
        else:
            folder.save_figure(task_figures.fig_det(ts, det, f"{su.model}: |det J|", stop),
                               "det_J.png")
        if posture.available(k):
            paths = [Path3(np.c_[crack, np.zeros(len(crack))], "k--", "crack"),
                     Path3(np.c_[x[:, tip], np.zeros(len(x))], "r-", "tool (ground point)"),
                     Path3(np.c_[x[:, base], np.zeros(len(x))], "b-", "base point (ground)")]
            folder.save_figure(posture.fig_posture(k, p, ts, q, paths, title,
                                                   su.plot["snapshots"]), "posture.png")
            if animate:
                posture.animate(folder.file("posture.gif"), k, p, ts, q, paths, su.model,
                                su.plot["frames"])
    return summary


class _TaskMetrics:
    """The crack-sealing task's metrics over every control instant (and the final state),
    block by block: the first base point and tool errors, their settling times
    (:class:`~runtime.crack_sealing.run.Settling`), the largest task error, peak torques, the
    smallest |det J| and sigma_min(J), the first null-space posture error (a redundant task)."""

    def __init__(self, bound: float):
        self.settle_B, self.settle_T = Settling(bound), Settling(bound)
        self.initial: tuple[float | None, float | None] = (None, None)
        self.initial_posture_error: float | None = None
        self.max_task_error = 0.0
        self.peak: np.ndarray | None = None
        self.det_min, self.sigma_min = np.inf, np.inf
        self.instants = 0

    def add(self, s: dict[str, np.ndarray]) -> None:
        """The next instants' series (``series`` of :func:`run`)."""
        if not len(s["t"]):
            return
        if self.initial[0] is None:
            self.initial = (float(s["err_B"][0]), float(s["err_T"][0]))
            self.initial_posture_error = float(s["posture_err"][0])
        self.instants += len(s["t"])
        self.settle_B.add(s["t"], s["err_B"])
        self.settle_T.add(s["t"], s["err_T"])
        self.max_task_error = max(self.max_task_error, float(np.abs(s["e"]).max()))
        peak = np.abs(s["tau"]).max(0)
        self.peak = peak if self.peak is None else np.maximum(self.peak, peak)
        self.det_min = min(self.det_min, float(np.abs(s["det"]).min()))
        self.sigma_min = min(self.sigma_min, float(s["sigma"].min()))
