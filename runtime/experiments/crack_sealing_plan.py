"""Crack-sealing plan (paper 001 section 3, 6.1; Figs. 3-5): kind = "crack_sealing_plan".

The end effector follows the crack and the mount point F the platform path, both on the
scenario's time law; the inverse differential kinematics (runtime.crack_sealing.planner)
gives the wheel rates (DDMM) or the drive rate and steering angle (CLMM) and the joint rates,
and phi by integration. Writes trajectory.csv, summary.json, paths.png (Fig. 3),
snapshots.png (Fig. 4 or 5), rates.png and with --animate animation.gif.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from runtime import layout
from runtime.config import Field, check_table
from runtime.crack_sealing import figures
from runtime.crack_sealing.planner import (
    E,
    F,
    Plan,
    drive_and_steering,
    plan,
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
)
from runtime.integrate import INTEGRATOR_SCHEMA, parse_integrator
from runtime.output import RunOutput

PLOT = {
    "snapshots": Field(int, required=False, default=8, bound="positive",
                       doc="postures drawn in snapshots.png"),
    "frames": Field(int, required=False, default=60, bound="positive",
                    doc="frames of animation.gif"),
}
SCHEMA = {
    "kind": Field(str, choices=("crack_sealing_plan",)),
    "title": Field(str, required=False, default=""),
    "description": Field(str, required=False, default=""),
    "plant": Field(dict, schema=PLANT),
    "initial": Field(dict, schema=INITIAL),
    "task": Field(dict, schema=TASK),
    "platform_path": Field(dict, schema=PLATFORM_PATH),
    "crack": Field(dict, schema=CRACK),
    "check": Field(dict, required=False, default={}, schema=CHECK),
    "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
    "plot": Field(dict, required=False, default={}, schema=PLOT),
}


def cusp_times(t: np.ndarray, forward_speed: np.ndarray, eps: float = 1e-6) -> list[float]:
    """Times where the axle centre G reverses (its speed along the axis changes sign)."""
    moving = np.abs(forward_speed) > eps
    sign = np.sign(forward_speed[moving])
    tm = t[moving]
    flips = np.nonzero(np.diff(sign))[0]
    return [float(0.5 * (tm[i] + tm[i + 1])) for i in flips]


def axle_centre(K: Any, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The model's point ``axle`` (G) at the postures q (N, n), shape (N, 2)."""
    obs = layout.Observables(K)
    obs.require("axle")
    return np.column_stack(obs(q, np.zeros(len(layout.state(K).eta_names)), p).point("axle"))


def platform_extras(K: Any, p: np.ndarray, pl: Plan) -> dict[str, np.ndarray]:
    """G's forward speed and the heading along the plan; where the model declares them, the
    front-wheel drive rate omega and steering angle gamma (:func:`drive_and_steering`)."""
    obs = layout.Observables(K)
    obs.require("forward_speed", "heading")
    v = obs(pl.q, pl.v, p)
    out = {"forward_speed": v["forward_speed"], "heading": v["heading"]}
    if "steering_angle" in obs.names:
        obs.require("front_wheel_rate", "wheel_radius")
        out["omega"], out["gamma"] = drive_and_steering(v["front_wheel_rate"],
                                                        v["steering_angle"], v["wheel_radius"])
    return out


def run(scenario: dict[str, Any], out_dir: Path, backend: str, animate: bool,
        progress: bool = False, name: str | None = None) -> dict[str, Any]:
    """Validate, plan, write the output folder; return the summary."""
    sc = check_table(scenario, SCHEMA)
    setup = build_setup(scenario, backend)
    cfg = parse_integrator(scenario["integrator"])
    k, p, par, model = setup.kernels, setup.p, setup.params, setup.model
    chk = setup.check
    pl = plan(k, p, setup.q0, setup.task, cfg, reach_limits(k, p), chk["reach_margin"],
              chk["singular_tol"], chk["clik_gain"])
    extra = platform_extras(k, p, pl)
    wheels, joints = speed_groups(k)
    speeds = layout.state(k).eta_names
    wheel_names, joint_names = [speeds[i] for i in wheels], [speeds[i] for i in joints]
    events = list(pl.events)
    metrics: dict[str, Any] = {}
    if model == "clmm":
        limit = np.radians(chk["steering_limit_deg"])
        over = np.nonzero(np.abs(extra["gamma"]) > limit + 1e-12)[0]
        if over.size:
            i = over[0]
            events.append({"type": "steering_limit", "time": float(pl.t[i]),
                           "state": pl.q[i].tolist(),
                           "gamma_deg": float(np.degrees(extra["gamma"][i])),
                           "message": f"steering angle {np.degrees(extra['gamma'][i]):.2f} deg "
                                      f"beyond the limit {chk['steering_limit_deg']} deg at "
                                      f"t = {pl.t[i]:.3f} s"})
        metrics["peak_steering_deg"] = float(np.degrees(np.abs(extra["gamma"]).max()))
        metrics["peak_drive_rate"] = float(np.abs(extra["omega"]).max())
    else:
        metrics["peak_wheel_rates"] = dict(zip(wheel_names, np.abs(pl.v[:, wheels]).max(0),
                                               strict=True))
    end_F, end_E = np.array(sc["task"]["end_F"]), np.array(sc["task"]["end_E"])
    metrics.update({
        "final_time": float(pl.t[-1]),
        "final_F": pl.x[-1, F], "final_E": pl.x[-1, E],
        "final_F_error": float(np.hypot(*(pl.x[-1, F] - end_F))),
        "final_E_error": float(np.hypot(*(pl.x[-1, E] - end_E))),
        "final_q": pl.q[-1], "final_phi_deg": float(np.degrees(extra["heading"][-1])),
        "peak_task_deviation": float(np.abs(pl.x - pl.x_d).max()),
        "peak_joint_rates": dict(zip(joint_names, np.abs(pl.v[:, joints]).max(0), strict=True)),
        "reach_distance_range": [float(d) for d in (
            np.hypot(*(pl.x[:, E] - pl.x[:, F]).T).min(),
            np.hypot(*(pl.x[:, E] - pl.x[:, F]).T).max())],
        "min_abs_det_J": float(np.abs(pl.det_J).min()),
        "min_cond_J": float(pl.cond_J.min()),
        "cusp_times": cusp_times(pl.t, extra["forward_speed"]),
    })
    summary = {"scenario": name, "kind": sc["kind"], "title": sc["title"], "model": model,
               "completed": not events, "events": events, "metrics": metrics,
               "params": par, "out_dir": str(out_dir)}
    cols = (["t", *k.COORDINATES, *k.SPEEDS, "x_E", "y_E", "x_F_d", "y_F_d", "x_E_d", "y_E_d",
             "det_J", "cond_J"] + (["omega", "gamma"] if model == "clmm" else []))
    data = [pl.t[:, None], pl.q, pl.v, pl.x[:, E], pl.x_d, pl.det_J[:, None], pl.cond_J[:, None]]
    if model == "clmm":
        data += [extra["omega"][:, None], extra["gamma"][:, None]]
    crack = setup.task.crack.sample()
    platform = setup.task.platform.sample()
    gamma = extra.get("gamma")
    with RunOutput(out_dir) as out:
        out.write_trajectory(cols, np.hstack(data))
        out.write_summary(summary)
        label = "DDMM" if model == "ddmm" else "CLMM"
        out.save_figure(figures.fig_paths(pl.x, crack, platform, axle_centre(k, p, pl.q),
                                          f"{label}: desired paths (paper 001 Fig. 3)"),
                        "paths.png")
        fig_no = "4" if model == "ddmm" else "5"
        out.save_figure(figures.fig_snapshots(k, p, pl, crack, sc["plot"]["snapshots"],
                                              f"{label} motion (paper 001 Fig. {fig_no})", gamma),
                        "snapshots.png")
        if model == "ddmm":
            series, labels = pl.v, list(k.SPEEDS)
        else:
            series = np.column_stack([extra["omega"], np.degrees(extra["gamma"]),
                                      pl.v[:, joints]])
            labels = ["omega (rad/s)", "gamma (deg)", *joint_names]
        out.save_figure(figures.fig_series(pl.t, series, labels, "rate",
                                           f"{label}: planned actuator rates"), "rates.png")
        if animate:
            figures.animate(out.file("animation.gif"), k, p, pl.t, pl.q, crack, platform, gamma,
                            sc["plot"]["frames"])
    return summary
