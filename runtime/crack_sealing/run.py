"""The crack-sealing runs of paper 001: the plan (kind = "crack_sealing_plan", section 3, 6.1;
Figs. 3-5) and the model-based control (kind = "crack_sealing_control", section 5, 6.2;
Figs. 6-7), each validated, computed and written to its output folder.

Plan: the end effector follows the crack and the mount point F the platform path, both on the
scenario's time law; the inverse differential kinematics (runtime.crack_sealing.planner)
gives the wheel rates (DDMM) or the drive rate and steering angle (CLMM) and the joint rates,
and phi by integration. Writes trajectory.csv, summary.json, paths.png (Fig. 3),
snapshots.png (Fig. 4 or 5), rates.png and with --animate animation.gif.

Control: the desired task is the planned crack-sealing motion (same tables as the plan); the
plant starts off it by ``plant.initial_offset`` and at rest, integrates the reduced dynamics
through the generated ``forward_dynamics`` kernel, and is driven by tau = J^T (Mbar x''* +
Vbar) (eq. 25-26) computed with the controller's own parameters. The summary reports the final
and peak errors, the time after which both errors stay below ``controller.error_bound``, the
peak wheel and joint torques, and how far the error departs from the solution of
e'' + Kv e' + Kp e = 0 (eq. 27). Writes trajectory.csv, summary.json, wheel_torques.png
(Fig. 6), joint_torques.png (Fig. 7), errors.png, paths.png and, with --animate,
animation.gif.

Scenario tables: runtime/crack_sealing/scenario.py; figures: runtime/crack_sealing/figures.py.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from runtime import holonomic
from runtime.config import ScenarioError, check_body, check_params, check_table
from runtime.crack_sealing import figures
from runtime.crack_sealing.control import ModelBasedController, linear_error_response
from runtime.crack_sealing.planner import (
    E,
    F,
    Plan,
    check_reach,
    conditioning,
    drive_and_steering,
    plan,
    reach_limits,
    speed_groups,
)
from runtime.crack_sealing.scenario import CONTROL_SCHEMA, PLAN_SCHEMA, build_setup, posture
from runtime.integrate import Progress, StopRun, parse_integrator, simulate
from runtime.output import RunOutput
from runtime.package import kernels as kernel_packages
from runtime.package import layout

__all__ = ["Settling", "axle_centre", "cusp_times", "platform_extras", "probe", "run_control",
           "run_plan"]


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


def run_plan(scenario: dict[str, Any], out_dir: Path, backend: str, animate: bool,
        progress: bool = False, name: str | None = None) -> dict[str, Any]:
    """Validate, plan, write the output folder; return the summary."""
    sc = check_table(scenario, PLAN_SCHEMA)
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
               "params": par, "backend": getattr(k, "BACKEND", "numpy"),
               # the plan keeps every instant it plans, whatever integrator.record_every says
               "integrator": {**cfg.summary(len(pl.t)), "record_every": 1},
               "out_dir": str(out_dir)}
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


class Settling:
    """The first time after which an error stays below a bound, over samples that come in
    blocks (every control instant of a run, whatever its record keeps): the time of the
    sample after the last one at or above the bound, the first sample's time if none is,
    None while the latest sample is."""

    def __init__(self, bound: float):
        self.bound = bound
        self.time: float | None = None
        self._first = True

    def add(self, t: np.ndarray, err: np.ndarray) -> None:
        """The next samples ``err`` at times ``t``."""
        if not len(t):
            return
        above = np.nonzero(np.asarray(err) >= self.bound)[0]
        if self._first:
            self.time, self._first = float(t[0]), False
        if above.size == 0:
            if self.time is None:  # the sample before this block was above
                self.time = float(t[0])
            return
        self.time = None if above[-1] == len(t) - 1 else float(t[above[-1] + 1])


def run_control(scenario: dict[str, Any], out_dir: Path, backend: str, animate: bool,
        progress: bool = False, name: str | None = None) -> dict[str, Any]:
    """Validate, simulate the closed loop, write the output folder; return the summary."""
    sc = check_table(scenario, CONTROL_SCHEMA)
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
    man = kernel_packages.manifest(setup.model)
    check_body(k, p, "plant.params", plant_table.get("params"), x0[state.q], man)
    if ctl_t["params"] is not None:
        check_body(k, p_ctl, "controller.params", ctl_t["params"], setup.q0, man)
    ctl = ModelBasedController(k, p_ctl, setup.task, ctl_t["kp"], ctl_t["kv"])
    loop = _Loop(ctl, state, setup.check["singular_tol"])

    def plant(t: float, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        return k.forward_dynamics(*state.split(x), tau, p)

    names = list(k.INPUTS)
    wheels, joints = speed_groups(k)  # tau = J^T (...) is indexed like the speeds, eq. (25)
    wheel_names, joint_names = [names[i] for i in wheels], [names[i] for i in joints]
    bound = ctl_t["error_bound"]

    def series(t: np.ndarray, xs: np.ndarray, tau: np.ndarray) -> dict[str, np.ndarray]:
        """The per-instant quantities of the summary and the trajectory at times ``t``."""
        q, v = state.split(xs)
        task = [ctl.task_state(qi, vi) for qi, vi in zip(q, v, strict=True)]
        des = [setup.task.at(ti) for ti in t]
        task_x = np.array([a for a, _ in task])
        e = np.array([d[0] for d in des]) - task_x
        e_dot = np.array([d[1] for d in des]) - np.array([b for _, b in task])
        det = np.array([k.task_det_decoupling(qi, vi, p) for qi, vi in zip(q, v, strict=True)])
        return {"t": t, "q": q, "speeds": v, "task_x": task_x, "xd": e + task_x, "e": e,
                "e_dot": e_dot, "tau": tau, "err_F": np.hypot(*e[:, F].T),
                "err_E": np.hypot(*e[:, E].T), "det_J": det}

    seen = _ControlMetrics(bound, ctl_t["kp"], ctl_t["kv"])
    bar = Progress(name or "crack_sealing_control", enabled=progress)
    thinned = cfg.record_every > 1  # else the record holds every instant
    project = holonomic.state_projector(k, p)  # None without configuration constraints
    res = simulate(plant, loop, x0 if project is None else project(x0), None, cfg,
                   progress=bar, project=project,
                   observe=(lambda b: seen.add(series(b.t, b.x, b.u))) if thinned else None)
    bar.close()
    rec = series(res.t, res.x, res.u) if len(res.t) else None
    if rec is not None and not thinned:
        seen.add(rec)
    tau_final = loop.torque(res.t_final, res.x_final)
    final = series(np.array([res.t_final]), res.x_final[None, :], tau_final[None, :])
    steps = seen.instants  # control instants applied
    seen.add(final)  # the state the run ended in, as the record's last row
    cs = {c: np.concatenate([rec[c], final[c]]) if rec is not None else final[c]
          for c in final}
    ts, q, v, tau, e, task_x = (cs[c] for c in ("t", "q", "speeds", "tau", "e", "task_x"))
    xd, err_F, err_E, det_J = cs["xd"], cs["err_F"], cs["err_E"], cs["det_J"]
    peak = seen.peak
    metrics = {
        "final_time": float(res.t_final),
        "initial_F_error": seen.initial[0], "initial_E_error": seen.initial[1],
        "final_F_error": float(final["err_F"][0]), "final_E_error": float(final["err_E"][0]),
        "F_error_below_bound_after": seen.settle_F.time,
        "E_error_below_bound_after": seen.settle_E.time,
        "error_bound": bound,
        "max_error_after_3s": seen.after_3s if res.t_final >= 3.0 else None,
        "peak_torques": dict(zip(names, peak, strict=True)),
        "peak_wheel_torque": float(peak[wheels].max()),
        "peak_joint_torque": float(peak[joints].max()),
        "error_model_deviation": seen.deviation,
        "min_abs_det_J": seen.det_min,
        "kp": ctl_t["kp"], "kv": ctl_t["kv"],
        "exact_model": bool(np.array_equal(p, p_ctl)),
        "steps": steps,
    }
    summary = {"scenario": name, "kind": sc["kind"], "title": sc["title"], "model": setup.model,
               "completed": res.completed, "events": res.events, "metrics": metrics,
               "params": par, "controller_params": dict(zip(k.PARAMS, p_ctl, strict=True)),
               "integrator": cfg.summary(len(res.t)),
               "backend": getattr(k, "BACKEND", "numpy"),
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


class _ControlMetrics:
    """The control run's metrics over every control instant (and the final state), block by
    block: initial and peak values, settling times (:class:`Settling`), the largest error
    after 3 s, the largest departure from e'' + Kv e' + Kp e = 0 started at the first
    instant's error (eq. 27), the smallest |det J|."""

    def __init__(self, bound: float, kp: float, kv: float):
        self.kp, self.kv = kp, kv
        self.settle_F, self.settle_E = Settling(bound), Settling(bound)
        self.start: tuple[np.ndarray, np.ndarray] | None = None
        self.initial: tuple[float, float] = (np.nan, np.nan)
        self.peak: np.ndarray | None = None
        self.after_3s: float | None = None
        self.deviation = 0.0
        self.det_min = np.inf
        self.instants = 0

    def add(self, s: dict[str, np.ndarray]) -> None:
        """The next instants' series (``series`` of :func:`run_control`)."""
        t = s["t"]
        if not len(t):
            return
        if self.start is None:
            self.start = (s["e"][0], s["e_dot"][0])
            self.initial = (float(s["err_F"][0]), float(s["err_E"][0]))
        self.instants += len(t)
        self.settle_F.add(t, s["err_F"])
        self.settle_E.add(t, s["err_E"])
        peak = np.abs(s["tau"]).max(0)
        self.peak = peak if self.peak is None else np.maximum(self.peak, peak)
        late = t >= 3.0
        if late.any():
            self.after_3s = max(self.after_3s or 0.0, float(np.abs(s["e"][late]).max()))
        e_lin = linear_error_response(*self.start, self.kp, self.kv, t)
        self.deviation = max(self.deviation, float(np.abs(s["e"] - e_lin).max()))
        self.det_min = min(self.det_min, float(np.abs(s["det_J"]).min()))


def probe(scenario: dict[str, Any], backend: str = "numpy") -> None:
    """Run a crack-sealing scenario into a scratch folder (figures included) and discard it:
    what :func:`runtime.estimate.calibrate` times."""
    import tempfile

    run = run_plan if scenario.get("kind") == "crack_sealing_plan" else run_control
    with tempfile.TemporaryDirectory(prefix="nhgen-probe-") as tmp:
        run(scenario, Path(tmp) / "probe", backend, False)
