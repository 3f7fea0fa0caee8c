"""Experiment ``kind = "path_following"``: paper 000's dynamic path following (Figs. 4-11).

Scenario tables (every number in SI units unless the key says ``_deg``):

``[plant]``
    ``model`` (default "wmr"), ``params`` (overrides of the model defaults).
``[controller]``
    ``params`` (the controller's model; defaults to the plant's parameters when absent,
    otherwise the model defaults overridden by these), gains ``k1``, ``k2``, ``k3``,
    ``speed`` (desired y2d [m/s]), ``temporary_path``, ``modified_output`` (bools),
    ``a1_min``; sub-tables ``[controller.generator]`` (``margin``, ``trigger``,
    ``line_trigger``, ``line_gain``, ``line_offset``, ``hand_back_angle``) and
    ``[controller.singularity]`` (``cond_max``).
``[initial]``
    ``x``, ``y`` (wheel-axis centre [m]), ``heading_deg``, ``speed`` [m/s], ``yaw_rate``
    [rad/s]; the wheel angles are set to theta_r = phi0/(2c), theta_l = -phi0/(2c).
``[path]``
    see :func:`runtime.paths.parse_path`.
``[integrator]``
    see :data:`runtime.integrate.INTEGRATOR_SCHEMA`.
``[output]``
    ``log_every`` (control periods per CSV row), ``robot_every`` [s], ``figures``,
    ``settle_distance`` [m], ``settle_speed`` [m/s] (the convergence tolerances).
``[expect]``
    what the scenario is meant to show, checked by ``tests/scenarios``: ``completed``,
    ``singular``, ``direction`` ("along" / "against"), ``distance_error_max``,
    ``speed_error_max`` (final errors), ``converged``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path as FsPath
from typing import Any

import numpy as np

from runtime import kernels as kernel_loader
from runtime.config import Field, ScenarioError, check_params, check_table
from runtime.controllers.path_following import (
    DIAG,
    Gains,
    Options,
    PathFollowingController,
)
from runtime.integrate import (
    INTEGRATOR_SCHEMA,
    IntegratorConfig,
    Progress,
    Result,
    simulate,
)
from runtime.output import RunOutput
from runtime.paths import Circle, Path, parse_path
from runtime.singularity import SingularityMonitor
from runtime.temporary_path import GeneratorOptions

__all__ = ["SCHEMA", "Run", "Setup", "build", "execute", "run", "simulate_setup", "summarise"]

_GEN = GeneratorOptions()

SCHEMA: dict[str, Field] = {
    "kind": Field(str, choices=("path_following",)),
    "title": Field(str, doc="one-line title shown by --list"),
    "description": Field(str, required=False, default=""),
    "plant": Field(dict, schema={
        "model": Field(str, required=False, default="wmr"),
        "params": Field(dict, required=False, default=None),
    }),
    "controller": Field(dict, schema={
        "params": Field(dict, required=False, default=None,
                        doc="controller's model parameters"),
        "k1": Field(float, required=False, default=40.0, bound="positive"),
        "k2": Field(float, required=False, default=400.0, bound="positive"),
        "k3": Field(float, required=False, default=4.0, bound="positive"),
        "speed": Field(float, doc="desired speed y2d [m/s]"),
        "temporary_path": Field(bool, doc="use the temporary path generator"),
        "modified_output": Field(bool, doc="use the modified speed output"),
        "a1_min": Field(float, required=False, default=0.1, bound="positive",
                        check=lambda v: None if v < 1 else "must be below 1"),
        "generator": Field(dict, required=False, default={}, schema={
            "margin": Field(float, required=False, default=_GEN.margin, bound="positive"),
            "trigger": Field(float, required=False, default=_GEN.trigger, bound="positive"),
            "line_trigger": Field(float, required=False, default=_GEN.line_trigger,
                                  bound="positive"),
            "line_gain": Field(float, required=False, default=_GEN.line_gain,
                               bound="nonnegative"),
            "line_offset": Field(float, required=False, default=_GEN.line_offset,
                                 bound="nonnegative"),
            "hand_back_angle": Field(float, required=False, default=_GEN.hand_back_angle,
                                     bound="positive"),
        }),
        "singularity": Field(dict, required=False, default={}, schema={
            # defaults: the monitor's own (one place, runtime.singularity)
            "cond_max": Field(float, required=False, default=SingularityMonitor.cond_max,
                              bound="positive"),
            "factor_min": Field(float, required=False, default=SingularityMonitor.factor_min,
                                bound="nonnegative"),
            "torque_max": Field(float, required=False, default=SingularityMonitor.torque_max,
                                bound="positive"),
        }),
    }),
    "initial": Field(dict, schema={
        "x": Field(float, doc="wheel-axis centre x [m]"),
        "y": Field(float, doc="wheel-axis centre y [m]"),
        "heading_deg": Field(float, doc="heading [deg]"),
        "speed": Field(float, required=False, default=0.0, doc="forward speed [m/s]"),
        "yaw_rate": Field(float, required=False, default=0.0, doc="[rad/s]"),
    }),
    "path": Field(dict),
    "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
    "output": Field(dict, required=False, default={}, schema={
        "log_every": Field(int, required=False, default=10, bound="positive"),
        "robot_every": Field(float, required=False, default=2.0, bound="positive"),
        "figures": Field(bool, required=False, default=True),
        "settle_distance": Field(float, required=False, default=1e-3, bound="positive"),
        "settle_speed": Field(float, required=False, default=1e-3, bound="positive"),
    }),
    "expect": Field(dict, required=False, default={}, schema={
        "completed": Field(bool, required=False),
        "singular": Field(bool, required=False),
        "converged": Field(bool, required=False),
        "direction": Field(str, required=False, choices=("along", "against")),
        "distance_error_max": Field(float, required=False, bound="positive"),
        "speed_error_max": Field(float, required=False, bound="positive"),
    }),
}


class Setup:
    """A validated scenario turned into objects (no file written yet).

    Attributes
    ----------
    K : module
        Kernels (plant and controller share the model).
    p_plant, p_ctrl : ndarray
        Plant and controller parameter vectors.
    controller : PathFollowingController
    path : Path
    x0 : ndarray, shape (6,)
    integrator : IntegratorConfig
    table : dict
        The normalised scenario.
    """

    def __init__(self, table: dict[str, Any], K: Any, p_plant: np.ndarray, p_ctrl: np.ndarray,
                 controller: PathFollowingController, path: Path, x0: np.ndarray,
                 integrator: IntegratorConfig):
        self.table = table
        self.K = K
        self.p_plant = p_plant
        self.p_ctrl = p_ctrl
        self.controller = controller
        self.path = path
        self.x0 = x0
        self.integrator = integrator

    def plant(self, t: float, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Plant right-hand side [q', eta'] = forward_dynamics(q, eta, tau, p_plant)."""
        return self.K.forward_dynamics(x[:4], x[4:], tau, self.p_plant)

    def advance(self, x: np.ndarray, tau: np.ndarray, h: float, substeps: int) -> np.ndarray:
        """``substeps`` RK4 steps of ``h`` with ``tau`` held, in one compiled call (C only)."""
        out = self.K.rk4_forward_dynamics(x[:4], x[4:], tau, self.p_plant, h, substeps)
        return out[-1] if len(out) == substeps else np.full_like(x, np.nan)


def build(scenario: dict[str, Any], backend: str = "numpy") -> Setup:
    """Validate a path-following scenario and build its objects.

    Raises
    ------
    ScenarioError
        Naming the key and value at fault.
    """
    t = check_table(scenario, SCHEMA, "")
    model = t["plant"]["model"]
    K = kernel_loader.load(model, backend)
    man = kernel_loader.manifest(model)
    for fam in ("circle", "line", "circle_modified", "line_modified"):
        if fam not in getattr(K, "FAMILIES", {}):
            raise ScenarioError(f"plant.model = {model!r}: has no '{fam}' output family; "
                                "path following needs the wmr families")
    p_plant = check_params(t["plant"]["params"], K, "plant.params", man)
    ctl = t["controller"]
    if ctl["params"] is None:
        p_ctrl = p_plant.copy()
    else:
        p_ctrl = check_params(ctl["params"], K, "controller.params", man)
    path = parse_path(t["path"], "path")
    g = ctl["generator"]
    opts = Options(
        speed=ctl["speed"],
        temporary_path=ctl["temporary_path"],
        modified_output=ctl["modified_output"],
        a1_min=ctl["a1_min"],
        generator=GeneratorOptions(**g),
        monitor=SingularityMonitor(**ctl["singularity"]),
    )
    controller = PathFollowingController(K, p_ctrl, path, Gains(ctl["k1"], ctl["k2"], ctl["k3"]),
                                         opts)
    ini = t["initial"]
    pn = dict(zip(K.PARAMS, p_plant, strict=True))
    c = pn["r"] / (2.0 * pn["b"])
    phi0 = math.radians(ini["heading_deg"])
    # speed v = c b (eta1 + eta2), yaw rate w = c (eta1 - eta2)
    s = ini["speed"] / (c * pn["b"])
    dlt = ini["yaw_rate"] / c
    x0 = np.array([ini["x"], ini["y"], phi0 / (2 * c), -phi0 / (2 * c), 0.5 * (s + dlt),
                   0.5 * (s - dlt)])
    integ = IntegratorConfig(**t["integrator"])
    if integ.n_steps < 1:
        raise ScenarioError(f"integrator.duration = {integ.duration!r}: shorter than one "
                            "control period")
    return Setup(t, K, p_plant, p_ctrl, controller, path, x0, integ)


def simulate_setup(setup: Setup, progress: Any = None, keep_memory: bool = True) -> Result:
    """Run the closed loop of a :class:`Setup`."""
    ctrl = setup.controller
    return simulate(
        setup.plant, ctrl, setup.x0, ctrl.initial_memory(setup.x0), setup.integrator,
        ivp_events=ctrl.det_event if setup.integrator.method != "rk4" else None,
        on_ivp_event=lambda te, xe, mem: ctrl.singular_event(
            te, xe, mem, "det Phi changed sign (solve_ivp zero crossing)"),
        progress=progress,
        keep_memory=keep_memory,
        advance=setup.advance if hasattr(setup.K, "rk4_forward_dynamics") else None,
    )


# ----------------------------------------------------------------------------------------
# Post-processing
# ----------------------------------------------------------------------------------------

def _columns(setup: Setup, res: Result) -> tuple[list[str], np.ndarray, dict[str, np.ndarray]]:
    """Trajectory columns computed from the recorded samples."""
    K = setup.K
    pn = dict(zip(K.PARAMS, setup.p_plant, strict=True))
    c = pn["r"] / (2.0 * pn["b"])
    x = res.x
    t = res.t
    q, eta = x[:, :4], x[:, 4:]
    phi = c * (q[:, 2] - q[:, 3])
    speed = c * pn["b"] * (eta[:, 0] + eta[:, 1])
    Lc = setup.controller.L
    xl = q[:, 0] + Lc * np.cos(phi)
    yl = q[:, 1] + Lc * np.sin(phi)
    d = res.diag if len(res.diag) else np.zeros((0, len(DIAG)))
    # Constraint residual |A(q) q'| with q' from the plant's forward dynamics (batched).
    if len(t):
        xdot = K.forward_dynamics(q, eta, res.u, setup.p_plant)
        resid = np.linalg.norm(K.constraint_residual(q, xdot[:, :4], setup.p_plant), axis=-1)
    else:
        resid = np.zeros(0)
    # Heading's projection on the desired path tangent, measured at the wheel-axis centre.
    proj = np.empty(len(t))
    for i in range(len(t)):
        seg = int(d[i, DIAG.index("segment")]) if len(d) else 0
        tg = setup.path.project(seg, q[i, 0], q[i, 1]).tangent
        proj[i] = tg[0] * math.cos(phi[i]) + tg[1] * math.sin(phi[i])
    cols = {
        "t": t, "x0": q[:, 0], "y0": q[:, 1], "theta_r": q[:, 2], "theta_l": q[:, 3],
        "theta_r_dot": eta[:, 0], "theta_l_dot": eta[:, 1], "phi": phi, "xL": xl, "yL": yl,
        "tau_r": res.u[:, 0] if len(t) else np.zeros(0),
        "tau_l": res.u[:, 1] if len(t) else np.zeros(0),
        "speed": speed, "speed_error": speed - setup.controller.opts.speed,
    }
    for j, name in enumerate(DIAG):
        cols[name] = d[:, j] if len(d) else np.zeros(0)
    cols["heading_projection"] = proj
    cols["constraint_residual"] = resid
    names = list(cols)
    data = np.column_stack([cols[n] for n in names]) if len(t) else np.zeros((0, len(names)))
    return names, data, cols


def _settle_time(t: np.ndarray, ok: np.ndarray) -> float | None:
    """Earliest time from which ``ok`` holds to the end (None if it fails at the end)."""
    if len(ok) == 0 or not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return float(t[0]) if len(bad) == 0 else float(t[bad[-1] + 1])


def summarise(setup: Setup, res: Result, cols: dict[str, np.ndarray]) -> dict[str, Any]:
    """Metrics and events of a run (the body of ``summary.json``)."""
    out = setup.table["output"]
    t = cols["t"]
    y1 = cols["y1"]
    ev = cols["speed_error"]
    tau = np.abs(np.c_[cols["tau_r"], cols["tau_l"]]) if len(t) else np.zeros((0, 2))
    ok = (np.abs(y1) < out["settle_distance"]) & (np.abs(ev) < out["settle_speed"])
    settle = _settle_time(t, ok) if res.completed else None
    proj = cols["heading_projection"]
    tail = proj[int(0.8 * len(proj)):] if len(proj) else proj
    mode = cols["mode"]
    switches = np.flatnonzero(np.diff(mode)) + 1 if len(mode) > 1 else np.zeros(0, int)
    det = cols["det_phi"]
    metrics: dict[str, Any] = {
        "duration": float(t[-1] - t[0]) if len(t) else 0.0,
        "final_time": res.t_final,
        "steps": int(len(t)),
        "final_distance_error": float(abs(y1[-1])) if len(t) else None,
        "final_speed_error": float(abs(ev[-1])) if len(t) else None,
        "peak_distance_error": float(np.max(np.abs(y1))) if len(t) else None,
        "peak_speed_error": float(np.max(np.abs(ev))) if len(t) else None,
        "settle_distance": out["settle_distance"],
        "settle_speed": out["settle_speed"],
        "converged": settle is not None,
        "convergence_time": settle,
        "peak_torque": float(np.max(tau)) if len(t) else None,
        "peak_torque_r": float(np.max(tau[:, 0])) if len(t) else None,
        "peak_torque_l": float(np.max(tau[:, 1])) if len(t) else None,
        "peak_torque_after_1s": (float(np.max(tau[t >= t[0] + 1.0]))
                                 if len(t) and np.any(t >= t[0] + 1.0) else None),
        "final_heading_projection": float(proj[-1]) if len(proj) else None,
        "mean_heading_projection_last_20pct": float(np.mean(tail)) if len(tail) else None,
        "direction": (None if not len(tail) else
                      ("along" if np.mean(tail) > 0 else "against")),
        "temporary_paths": int(res.mem[-1].n_temporary) if res.mem else 0,
        "hand_backs": int(res.mem[-1].n_hand_back) if res.mem else 0,
        "mode_switch_times": [float(t[i]) for i in switches],
        "min_abs_det_phi": float(np.min(np.abs(det))) if len(det) else None,
        "max_cond_phi": float(np.max(cols["cond_phi"])) if len(det) else None,
        "max_constraint_residual": float(np.max(cols["constraint_residual"])) if len(t)
        else None,
        "wall_time": res.wall_time,
    }
    ctl = setup.controller
    return {
        "scenario": setup.table["title"],
        "kind": "path_following",
        "completed": res.completed,
        "events": res.events,
        "metrics": metrics,
        "controller": {
            "temporary_path": ctl.opts.temporary_path,
            "modified_output": ctl.opts.modified_output,
            "k1": ctl.gains.k1, "k2": ctl.gains.k2, "k3": ctl.gains.k3,
            "speed": ctl.opts.speed, "a1_min": ctl.opts.a1_min,
            "params": dict(zip(setup.K.PARAMS, setup.p_ctrl.tolist(), strict=True)),
        },
        "plant": {"params": dict(zip(setup.K.PARAMS, setup.p_plant.tolist(), strict=True))},
        "integrator": {
            "method": setup.integrator.method,
            "control_rate": setup.integrator.control_rate,
            "substeps": setup.integrator.substeps,
            "feedback": setup.integrator.feedback,
            "record_every": setup.integrator.record_every,
        },
    }


# ----------------------------------------------------------------------------------------
# Figures
# ----------------------------------------------------------------------------------------

def _temp_circles(res: Result) -> list[tuple[float, Circle, tuple[float, float]]]:
    seen: list[tuple[float, Circle, tuple[float, float]]] = []
    last = None
    for tt, m in zip(res.t, res.mem, strict=False):
        if m.temp is not None and m.temp is not last:
            seen.append((float(tt), m.temp.circle, m.temp.tangent_point))
        last = m.temp
    return seen


def _figures(setup: Setup, res: Result, cols: dict[str, np.ndarray], out: RunOutput,
             summary: dict[str, Any]) -> None:
    from runtime import plots

    pn = dict(zip(setup.K.PARAMS, setup.p_plant, strict=True))
    t = cols["t"]
    title = setup.table["title"]
    events = [(float(e["time"]), e.get("type", "")) for e in res.events if "time" in e]
    # Path with the robot drawn at intervals and the temporary paths.
    fig, ax = plots.new_figure(6.5, 6.0)
    pts = setup.path.sample(extend=max(5.0, float(np.ptp(cols["x0"])) if len(t) else 5.0))
    ax.plot(pts[:, 0], pts[:, 1], color="0.3", lw=1.5, label="desired path")
    n = len(pts)
    if n > 2:
        k = max(1, n // 12)
        ax.annotate("", xy=pts[k], xytext=pts[0],
                    arrowprops={"arrowstyle": "->", "color": "0.3", "lw": 1.5})
    for i, (_tt, circ, T) in enumerate(_temp_circles(res)):
        a = np.linspace(0, 2 * np.pi, 200)
        ax.plot(circ.xf + circ.R * np.cos(a), circ.yf + circ.R * np.sin(a), ls="--",
                color="C2", lw=0.9, label="temporary path" if i == 0 else None)
        ax.plot(*T, "x", color="C2")
    if len(t):
        ax.plot(cols["x0"], cols["y0"], color="C0", lw=1.0, label="wheel-axis centre")
        ax.plot(cols["xL"], cols["yL"], color="C1", lw=0.8, ls=":", label="look-ahead point")
        for i in plots.robot_poses_at(t, setup.table["output"]["robot_every"]):
            plots.draw_robot(ax, cols["x0"][i], cols["y0"][i], cols["phi"][i],
                             half_track=pn["b"], wheel_radius=pn["r"],
                             lookahead=setup.controller.L, color="C0", alpha=0.7)
    for e in res.events:
        st = e.get("state")
        if isinstance(st, dict):
            ax.plot(st["x0"], st["y0"], "r*", ms=12, label=e.get("type"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, loc="best")
    status = "completed" if res.completed else "STOPPED: " + ", ".join(
        e.get("type", "") for e in res.events)
    ax.set_title(f"{title}\n({status})", fontsize=9)
    out.save_figure(fig, "path.png")
    if not len(t):
        return
    S = plots.Series
    fig = plots.time_series([
        plots.Panel("y1 [m]", [S(t, cols["y1"], "desired path"),
                               S(t, cols["y1_active"], "active path", {"ls": "--"})],
                    title="distance error (look-ahead point)", hlines=(0.0,)),
        plots.Panel("v - y2d [m/s]", [S(t, cols["speed_error"], "speed error")],
                    title="velocity error", hlines=(0.0,)),
        plots.Panel("heading . tangent", [S(t, cols["heading_projection"])],
                    title="direction: heading projected on the desired path tangent",
                    hlines=(0.0,)),
    ], title=title, markers=events)
    out.save_figure(fig, "errors.png")
    fig = plots.time_series([
        plots.Panel("torque [N m]", [S(t, cols["tau_r"], "tau_r"), S(t, cols["tau_l"], "tau_l")],
                    title="wheel torques", symlog=1.0),
    ], title=title, markers=events, height_per_panel=2.8)
    out.save_figure(fig, "torques.png")
    fig = plots.time_series([
        plots.Panel("|det Phi|", [S(t, np.abs(cols["det_phi"]) + 1e-300)], logy=True,
                    title="decoupling matrix determinant"),
        plots.Panel("cond Phi", [S(t, cols["cond_phi"])], logy=True),
        plots.Panel("mode / a1", [S(t, cols["mode"], "temporary path (1)"),
                                  S(t, cols["a1"], "a1", {"ls": "--"})]),
    ], title=title, markers=events)
    out.save_figure(fig, "det_phi.png")


def _animation(setup: Setup, res: Result, cols: dict[str, np.ndarray], out: RunOutput) -> None:
    from runtime import plots

    pn = dict(zip(setup.K.PARAMS, setup.p_plant, strict=True))
    t = cols["t"]
    if not len(t):
        return
    idx = plots.robot_poses_at(t, max(0.05, (t[-1] - t[0]) / 200))
    fig, ax = plots.new_figure(5.5, 5.0)
    pts = setup.path.sample(extend=5.0)
    pad = 0.5
    xs = np.r_[cols["x0"], pts[:, 0]]
    ys = np.r_[cols["y0"], pts[:, 1]]
    temps = _temp_circles(res)

    def draw(k: int) -> None:
        i = idx[k]
        ax.clear()
        ax.plot(pts[:, 0], pts[:, 1], color="0.3", lw=1.2)
        for tt, circ, _T in temps:
            if tt <= t[i]:
                a = np.linspace(0, 2 * np.pi, 100)
                ax.plot(circ.xf + circ.R * np.cos(a), circ.yf + circ.R * np.sin(a), "--",
                        color="C2", lw=0.8)
        ax.plot(cols["x0"][: i + 1], cols["y0"][: i + 1], color="C0", lw=1.0)
        plots.draw_robot(ax, cols["x0"][i], cols["y0"][i], cols["phi"][i], half_track=pn["b"],
                         wheel_radius=pn["r"], lookahead=setup.controller.L)
        ax.set_xlim(xs.min() - pad, xs.max() + pad)
        ax.set_ylim(ys.min() - pad, ys.max() + pad)
        ax.set_aspect("equal")
        ax.set_title(f"{setup.table['title'][:60]}\nt = {t[i]:.2f} s", fontsize=8)

    plots.write_gif(out.file("animation.gif"), fig, draw, len(idx))


@dataclass
class Run:
    """Everything about one simulated scenario (before anything is written).

    Attributes
    ----------
    setup : Setup
    result : Result
    columns : list of str
        Trajectory column names.
    data : ndarray, shape (steps, len(columns))
        Full-rate trajectory (every control instant).
    cols : dict
        ``{name: column}`` views of ``data``.
    summary : dict
        The ``summary.json`` contents.
    """

    setup: Setup
    result: Result
    columns: list[str]
    data: np.ndarray
    cols: dict[str, np.ndarray]
    summary: dict[str, Any]


def execute(scenario: dict[str, Any], backend: str = "numpy", progress: Any = None) -> Run:
    """Validate and simulate a scenario; nothing is written (see :func:`run`)."""
    t0 = time.perf_counter()
    setup = build(scenario, backend)
    res = simulate_setup(setup, progress=progress)
    names, data, cols = _columns(setup, res)
    summary = summarise(setup, res, cols)
    summary["metrics"]["total_wall_time"] = time.perf_counter() - t0
    return Run(setup, res, names, data, cols, summary)


def run(scenario: dict[str, Any], out_dir: FsPath, backend: str = "numpy", animate: bool = False,
        progress: bool = False, name: str = "path_following",
        write: bool = True) -> dict[str, Any]:
    """Validate, simulate and write one path-following scenario.

    Parameters
    ----------
    scenario : dict
        Parsed TOML.
    out_dir : Path
        Output folder (written atomically at the end; untouched on bad input).
    backend : {"numpy", "c"}
    animate : bool
        Also write ``animation.gif``.
    progress : bool
        Percentage line on stderr.
    name : str
        Label for the progress line.
    write : bool
        Write the output folder (False: just simulate and return the summary).

    Returns
    -------
    dict
        The summary; ``summary["out_dir"]`` is the folder written.
    """
    prog = Progress(name, enabled=progress)
    r = execute(scenario, backend, progress=prog)
    prog.close()
    setup, res, names, data, cols, summary = (r.setup, r.result, r.columns, r.data, r.cols,
                                              r.summary)
    if not write:
        summary["out_dir"] = None
        return summary
    out_dir = FsPath(out_dir)
    with RunOutput(out_dir) as out:
        every = setup.table["output"]["log_every"]
        rows = np.arange(0, len(data), every)
        if len(data) and rows[-1] != len(data) - 1:
            rows = np.r_[rows, len(data) - 1]
        out.write_trajectory(names, data[rows])
        if setup.table["output"]["figures"]:
            _figures(setup, res, cols, out, summary)
        if animate:
            _animation(setup, res, cols, out)
        summary["out_dir"] = str(out_dir)
        out.write_summary(summary)
    return summary
