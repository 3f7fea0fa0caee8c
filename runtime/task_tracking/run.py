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

from runtime import holonomic, layout
from runtime.experiments.crack_sealing_control import settle_time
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

    bar = Progress(name or "task_line_control", enabled=progress)

    def singular(t: float, x: np.ndarray) -> float:  # solve_ivp marks it terminal
        return loop.margin(t, x)

    project = holonomic.state_projector(k, p)  # None without configuration constraints
    res = simulate(plant, loop, x0 if project is None else project(x0), None, su.integrator,
                   progress=bar, ivp_events=lambda mem: [singular],
                   on_ivp_event=loop.on_event, project=project)
    bar.close()
    ts, xs = np.append(res.t, res.t_final), np.vstack([res.x, res.x_final])
    q, eta = state.split(xs)
    out = [su.output(qi, ei, p) for qi, ei in zip(q, eta, strict=True)]  # the plant's task
    x = np.array([o[0] for o in out])
    xd = np.array([su.task.at(t)[0] for t in ts])
    e = xd - x
    tau = np.vstack([res.u, loop.torque(res.t_final, res.x_final)]) if res.completed else \
        np.vstack([res.u, res.u[-1:]]) if len(res.u) else np.zeros((1, len(k.INPUTS)))
    det = np.array([ctl.det(qi, ei) for qi, ei in zip(q, eta, strict=True)])
    cond = np.array([np.linalg.cond(ctl.jacobian(qi, ei)) for qi, ei in zip(q, eta, strict=True)])
    tip, tip_d = x[:, su.tip], xd[:, su.tip]
    line = np.array([su.task.x0[su.tip], su.task.x1[su.tip]])
    tip_err = np.linalg.norm(tip - tip_d, axis=1)
    dist = line_distance(tip, *line)
    base = [i for i in range(x.shape[1]) if i not in su.tip]
    bound = ctl_t["error_bound"]
    peak = np.abs(tau).max(0)
    stop = None if res.completed else float(res.t_final)
    metrics = {
        "final_time": float(ts[-1]),
        "initial_tip_error": float(tip_err[0]), "final_tip_error": float(tip_err[-1]),
        "max_tip_error": float(tip_err.max()),
        "tip_error_below_bound_after": settle_time(ts, tip_err, bound),
        "max_tip_line_distance": float(dist.max()),
        "max_task_error": float(np.abs(e).max()), "final_task_error": float(np.abs(e[-1]).max()),
        "error_bound": bound,
        "peak_torques": dict(zip(k.INPUTS, peak.tolist(), strict=True)),
        "min_abs_det_J": float(np.abs(det).min()), "max_cond_J": float(cond.max()),
        "kp": ctl_t["kp"], "kv": ctl_t["kv"], "exact_model": bool(np.array_equal(p, su.p_ctl)),
    }
    summary = {"scenario": name, "kind": "task_line_control", "title": scenario.get("title", ""),
               "model": su.model, "family": su.family, "completed": res.completed,
               "events": res.events, "metrics": metrics, "params": su.params,
               "controller_params": dict(zip(k.PARAMS, su.p_ctl.tolist(), strict=True)),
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
