"""Model-based control of the DDMM (paper 001 section 5, 6.2; Figs. 6-7):
kind = "crack_sealing_control".

The desired task is the planned crack-sealing motion (same tables as crack_sealing_plan);
the plant starts off it by ``plant.initial_offset`` and at rest, integrates the reduced
dynamics through the generated ``forward_dynamics`` kernel, and is driven by
tau = J^T (Mbar x''* + Vbar) (eq. 25-26) computed with the controller's own parameters.
The summary reports the final and peak errors, the time after which both errors stay below
``controller.error_bound``, the peak wheel and joint torques, and how far the error departs
from the solution of e'' + Kv e' + Kp e = 0 (eq. 27). Writes trajectory.csv, summary.json,
wheel_torques.png (Fig. 6), joint_torques.png (Fig. 7), errors.png, paths.png and, with
--animate, animation.gif.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from runtime import kernels as kernel_packages
from runtime import layout
from runtime.config import Field, ScenarioError, check_params, check_table
from runtime.crack_sealing import figures
from runtime.crack_sealing.control import ModelBasedController, linear_error_response
from runtime.crack_sealing.planner import (
    E,
    F,
    check_reach,
    conditioning,
    reach_limits,
    speed_groups,
)
from runtime.crack_sealing.scenario import (
    CHECK,
    CRACK,
    INITIAL,
    PLANT,
    PLATFORM_PATH,
    TASK,
    build_setup,
    posture,
)
from runtime.experiments.crack_sealing_plan import axle_centre
from runtime.integrate import INTEGRATOR_SCHEMA, Progress, StopRun, parse_integrator, simulate
from runtime.output import RunOutput

OFFSET = {
    "dx_F": Field(float, required=False, default=0.0, doc="[m]"),
    "dy_F": Field(float, required=False, default=0.0, doc="[m]"),
    "dphi_deg": Field(float, required=False, default=0.0, doc="[deg]"),
    "dth1_deg": Field(float, required=False, default=0.0, doc="[deg]"),
    "dth2_deg": Field(float, required=False, default=0.0, doc="[deg]"),
}
PLANT_CONTROL = dict(PLANT, initial_offset=Field(dict, required=False, default={},
                                                 schema=OFFSET,
                                                 doc="plant posture minus the planned one"))
CONTROLLER = {
    "kp": Field(float, bound="positive", doc="Kp [1/s^2] (eq. 26)"),
    "kv": Field(float, bound="positive", doc="Kv [1/s] (eq. 26)"),
    "params": Field(dict, required=False, default=None,
                    doc="the controller's model parameters (default: the plant's)"),
    "error_bound": Field(float, required=False, default=1e-4, bound="positive",
                         doc="error bound for the reported settling time [m]"),
}
SCHEMA = {
    "kind": Field(str, choices=("crack_sealing_control",)),
    "title": Field(str, required=False, default=""),
    "description": Field(str, required=False, default=""),
    "plant": Field(dict, schema=PLANT_CONTROL),
    "controller": Field(dict, schema=CONTROLLER),
    "initial": Field(dict, schema=INITIAL),
    "task": Field(dict, schema=TASK),
    "platform_path": Field(dict, schema=PLATFORM_PATH),
    "crack": Field(dict, schema=CRACK),
    "check": Field(dict, required=False, default={}, schema=CHECK),
    "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
}


class _Loop:
    """The controller in runtime.integrate's protocol (continuous feedback on x = [q, v])."""

    def __init__(self, ctl: ModelBasedController, state: layout.StateLayout,
                 singular_tol: float):
        self.ctl, self.state, self.tol = ctl, state, singular_tol

    def torque(self, t: float, x: np.ndarray, mem: Any = None) -> np.ndarray:
        return self.ctl.torque(t, *self.state.split(x))

    def step(self, t: float, x: np.ndarray, mem: Any) -> tuple[np.ndarray, Any, np.ndarray]:
        q, v = self.state.split(x)
        J = self.ctl.kernels.task_decoupling(q, v, self.ctl.p)
        if conditioning(J) < self.tol:
            raise StopRun({"type": "singular", "time": float(t), "state": x.tolist(),
                           "message": f"task Jacobian singular at t = {t:.4f} s"})
        return self.torque(t, x), mem, np.array([np.linalg.det(J)])


def settle_time(t: np.ndarray, err: np.ndarray, bound: float) -> float | None:
    """First time after which ``err`` stays below ``bound`` (None if it never does)."""
    above = np.nonzero(err >= bound)[0]
    if above.size == 0:
        return float(t[0])
    return None if above[-1] == len(t) - 1 else float(t[above[-1] + 1])


def run(scenario: dict[str, Any], out_dir: Path, backend: str, animate: bool,
        progress: bool = False, name: str | None = None) -> dict[str, Any]:
    """Validate, simulate the closed loop, write the output folder; return the summary."""
    sc = check_table(scenario, SCHEMA)
    if sc["plant"]["model"] != "ddmm":
        raise ScenarioError(f"plant.model = {sc['plant']['model']!r}: model-based control is "
                            "derived for the DDMM (paper 001 section 5); use \"ddmm\"")
    plant_table = {k: v for k, v in scenario["plant"].items() if k != "initial_offset"}
    setup = build_setup(dict(scenario, plant=plant_table), backend)
    cfg = parse_integrator(scenario["integrator"])
    k, p, par = setup.kernels, setup.p, setup.params
    ctl_t = sc["controller"]
    p_ctl = (p.copy() if ctl_t["params"] is None else
             check_params(ctl_t["params"], k, "controller.params",
                          kernel_packages.manifest(setup.model)))
    reach = check_reach(setup.task, reach_limits(k, p), setup.task.law.duration,
                        setup.check["reach_margin"])
    if reach is not None:
        raise ScenarioError(f"task: the desired motion leaves the arm's reach: "
                            f"{reach['message']}")
    off = sc["plant"]["initial_offset"]
    dq = posture(k, {key.removeprefix("d").removesuffix("_deg"):
                     np.radians(val) if key.endswith("_deg") else val
                     for key, val in off.items()}, "plant.initial_offset")
    state = layout.state(k)
    x0 = np.zeros(len(state.names))
    x0[state.q] = setup.q0 + dq  # at rest: eta = 0
    ctl = ModelBasedController(k, p_ctl, setup.task, ctl_t["kp"], ctl_t["kv"])
    loop = _Loop(ctl, state, setup.check["singular_tol"])

    def plant(t: float, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        return k.forward_dynamics(*state.split(x), tau, p)

    bar = Progress(name or "crack_sealing_control", enabled=progress)
    res = simulate(plant, loop, x0, None, cfg, progress=bar)
    bar.close()
    ts = np.append(res.t, res.t_final)
    xs = np.vstack([res.x, res.x_final])
    tau = np.vstack([res.u, loop.torque(res.t_final, res.x_final)])
    q, v = state.split(xs)
    task_x = np.array([ctl.task_state(qi, vi)[0] for qi, vi in zip(q, v, strict=True)])
    task_xd = np.array([ctl.task_state(qi, vi)[1] for qi, vi in zip(q, v, strict=True)])
    des = [setup.task.at(t) for t in ts]
    xd = np.array([d[0] for d in des])
    xd_dot = np.array([d[1] for d in des])
    e, e_dot = xd - task_x, xd_dot - task_xd
    e_lin = linear_error_response(e[0], e_dot[0], ctl_t["kp"], ctl_t["kv"], ts)
    err_F = np.hypot(*e[:, F].T)
    err_E = np.hypot(*e[:, E].T)
    det_J = np.array([k.task_det_decoupling(qi, vi, p) for qi, vi in zip(q, v, strict=True)])
    bound = ctl_t["error_bound"]
    names = list(k.INPUTS)
    wheels, joints = speed_groups(k)  # tau = J^T (...) is indexed like the speeds, eq. (25)
    wheel_names, joint_names = [names[i] for i in wheels], [names[i] for i in joints]
    peak = np.abs(tau).max(0)
    metrics = {
        "final_time": float(ts[-1]),
        "initial_F_error": float(err_F[0]), "initial_E_error": float(err_E[0]),
        "final_F_error": float(err_F[-1]), "final_E_error": float(err_E[-1]),
        "F_error_below_bound_after": settle_time(ts, err_F, bound),
        "E_error_below_bound_after": settle_time(ts, err_E, bound),
        "error_bound": bound,
        "max_error_after_3s": float(np.abs(e[ts >= 3.0]).max()) if ts[-1] >= 3.0 else None,
        "peak_torques": dict(zip(names, peak, strict=True)),
        "peak_wheel_torque": float(peak[wheels].max()),
        "peak_joint_torque": float(peak[joints].max()),
        "error_model_deviation": float(np.abs(e - e_lin).max()),
        "min_abs_det_J": float(np.abs(det_J).min()),
        "kp": ctl_t["kp"], "kv": ctl_t["kv"],
        "exact_model": bool(np.array_equal(p, p_ctl)),
    }
    summary = {"scenario": name, "kind": sc["kind"], "title": sc["title"], "model": setup.model,
               "completed": res.completed, "events": res.events, "metrics": metrics,
               "params": par, "controller_params": dict(zip(k.PARAMS, p_ctl, strict=True)),
               "out_dir": str(out_dir)}
    cols = ["t", *k.COORDINATES, *k.SPEEDS, "x_E", "y_E", "x_F_d", "y_F_d", "x_E_d", "y_E_d",
            "e_x_F", "e_y_F", "e_x_E", "e_y_E", *names, "det_J"]
    data = np.hstack([ts[:, None], q, v, task_x[:, E], xd, e, tau, det_J[:, None]])
    with RunOutput(out_dir) as out:
        out.write_trajectory(cols, data)
        out.write_summary(summary)
        out.save_figure(figures.fig_series(ts, tau[:, wheels], wheel_names, "torque (N m)",
                                           "DDMM driving wheel torques (paper 001 Fig. 6)"),
                        "wheel_torques.png")
        out.save_figure(figures.fig_series(ts, tau[:, joints], joint_names, "torque (N m)",
                                           "DDMM manipulator torques (paper 001 Fig. 7)"),
                        "joint_torques.png")
        out.save_figure(figures.fig_errors(ts, err_F, err_E, bound,
                                           f"DDMM tracking errors (Kp = {ctl_t['kp']:g}, "
                                           f"Kv = {ctl_t['kv']:g})"), "errors.png")
        crack, platform = setup.task.crack.sample(), setup.task.platform.sample()
        out.save_figure(figures.fig_paths(task_x, crack, platform, axle_centre(k, p, q),
                                          "DDMM under model-based control"), "paths.png")
        if animate:
            figures.animate(out.file("animation.gif"), k, p, ts, q, crack, platform)
    return summary
