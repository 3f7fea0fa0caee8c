"""One path-following run: simulate a :class:`~runtime.path_following.scenario.Setup`, turn
the samples into trajectory columns and the summary (metrics: runtime/metrics.py)."""

from __future__ import annotations

import time
from pathlib import Path as FsPath
from typing import Any

import numpy as np

from runtime import holonomic, layout, metrics
from runtime.controllers import stepper
from runtime.controllers.path_following import DIAG, PathFollowing, SingleRun
from runtime.integrate import Progress, Result, simulate
from runtime.output import RunOutput
from runtime.path_following import figures
from runtime.path_following.scenario import Setup, build
from runtime.path_following.simulated import Run
from runtime.paths import project

__all__ = ["Run", "columns", "execute", "probe", "run", "simulate_setup", "summarise"]


def controller(setup: Setup) -> SingleRun:
    """The setup's controller, a batch of one."""
    return SingleRun(PathFollowing(setup.K, [setup.member]))


def simulate_setup(setup: Setup, progress: Any = None, keep_memory: bool = True) -> Result:
    """Run the closed loop of a :class:`Setup`."""
    ctrl = controller(setup)
    project = holonomic.state_projector(setup.K, setup.p_plant)  # f(q) = 0 kept, if any
    if project is None and stepper.available(setup.K, setup.integrator, single=True):
        return stepper.simulate(setup, ctrl.ctrl, progress=progress, keep_memory=keep_memory)
    return simulate(
        setup.plant, ctrl, setup.x0 if project is None else project(setup.x0),
        ctrl.initial_memory(), setup.integrator,
        ivp_events=ctrl.det_event if setup.integrator.method != "rk4" else None,
        on_ivp_event=lambda te, xe, mem: ctrl.singular_event(
            te, xe, mem, "det Phi changed sign (solve_ivp zero crossing)"),
        progress=progress,
        keep_memory=keep_memory,
        advance=setup.advance if hasattr(setup.K, "rk4_forward_dynamics") else None,
        project=project,
    )


def columns(setup: Setup, res: Result) -> tuple[list[str], np.ndarray, dict[str, np.ndarray]]:
    """Trajectory columns computed from the recorded samples: t, the state, the inputs, the
    model's observables (points as ``<name>_x``, ``<name>_y``; plant parameters), the speed
    error, the controller diagnostics (:data:`DIAG`), the heading projected on the desired
    path's tangent at the wheel-axis centre and the constraint residual |A(q) q'|."""
    K = setup.K
    t = res.t
    n = len(t)
    st = setup.state
    x = res.x if n else np.zeros((0, len(st.names)))
    q, eta = (np.ascontiguousarray(v) for v in st.split(x))
    u = res.u if n else np.zeros((0, len(K.INPUTS)))
    d = res.diag if len(res.diag) else np.zeros((0, len(DIAG)))
    cols: dict[str, np.ndarray] = {"t": t}
    for j, name in enumerate(st.names):
        cols[name] = x[:, j]
    for j, name in enumerate(K.INPUTS):
        cols[name] = u[:, j]
    obs = layout.Observables(K)
    ob = obs(q, eta, setup.p_plant) if n else None
    for name, blk in obs.blocks.items():
        if blk.shape:
            cols[f"{name}_x"], cols[f"{name}_y"] = (ob.point(name) if n else (np.zeros(0),) * 2)
        else:
            cols[name] = np.broadcast_to(ob[name], (n,)).copy() if n else np.zeros(0)
    cols["speed_error"] = cols["forward_speed"] - setup.member.options.speed
    for j, name in enumerate(DIAG):
        cols[name] = d[:, j]
    # Heading's projection on the desired path tangent, measured at the wheel-axis centre.
    proj = np.empty(n)
    seg = d[:, DIAG.index("segment")].astype(int)
    for k in np.unique(seg):
        at = seg == k
        _, tx, ty = project(*setup.path.primitive(int(k)).row, cols["axle_x"][at],
                            cols["axle_y"][at])
        proj[at] = tx * np.cos(cols["heading"][at]) + ty * np.sin(cols["heading"][at])
    cols["heading_projection"] = proj
    # Constraint residual |A(q) q'| with q' from the plant's forward dynamics (batched).
    if n:
        xdot = K.forward_dynamics(q, eta, u, setup.p_plant)
        qd = st.split(xdot)[0]
        cols["constraint_residual"] = np.linalg.norm(
            K.constraint_residual(q, np.ascontiguousarray(qd), setup.p_plant), axis=-1)
    else:
        cols["constraint_residual"] = np.zeros(0)
    names = list(cols)
    data = np.column_stack([cols[c] for c in names]) if n else np.zeros((0, len(names)))
    return names, data, cols


def summarise(setup: Setup, res: Result, cols: dict[str, np.ndarray]) -> dict[str, Any]:
    """Metrics and events of a run (the body of ``summary.json``)."""
    out = setup.table["output"]
    t = cols["t"]
    n = len(t)
    y1 = cols["y1"]
    ev = cols["speed_error"]
    tau = np.abs(np.column_stack([cols[name] for name in setup.K.INPUTS])) if n else \
        np.zeros((0, len(setup.K.INPUTS)))
    mt = metrics.from_series(t, y1, ev, tau, cols["heading_projection"], out["settle_distance"],
                             out["settle_speed"], res.completed)
    proj = cols["heading_projection"]
    mode = cols["mode"]
    switches = np.flatnonzero(np.diff(mode)) + 1 if len(mode) > 1 else np.zeros(0, int)
    det = cols["det_phi"]
    last = res.mem[-1] if res.mem else None
    metrics_: dict[str, Any] = {
        "duration": float(t[-1] - t[0]) if n else 0.0,
        "final_time": res.t_final,
        "steps": int(n),
        "final_distance_error": mt.final_distance_error,
        "final_speed_error": mt.final_speed_error,
        "peak_distance_error": float(np.max(np.abs(y1))) if n else None,
        "peak_speed_error": float(np.max(np.abs(ev))) if n else None,
        "settle_distance": out["settle_distance"],
        "settle_speed": out["settle_speed"],
        "converged": mt.convergence_time is not None,
        "convergence_time": mt.convergence_time,
        "peak_torque": mt.peak_torque,
        **{f"peak_torque_{name}": float(np.max(tau[:, j])) if n else None
           for j, name in enumerate(setup.K.INPUTS)},
        "peak_torque_after_1s": (float(np.max(tau[t >= t[0] + 1.0]))
                                 if n and np.any(t >= t[0] + 1.0) else None),
        "final_heading_projection": float(proj[-1]) if n else None,
        "mean_heading_projection_last_20pct": mt.mean_projection,
        "direction": mt.direction,
        "temporary_paths": int(last.n_temporary[0]) if last is not None else 0,
        "hand_backs": int(last.n_hand_back[0]) if last is not None else 0,
        "mode_switch_times": [float(t[i]) for i in switches],
        "min_abs_det_phi": float(np.min(np.abs(det))) if len(det) else None,
        "max_cond_phi": float(np.max(cols["cond_phi"])) if len(det) else None,
        "max_constraint_residual": float(np.max(cols["constraint_residual"])) if n else None,
        "wall_time": res.wall_time,
    }
    m = setup.member
    return {
        "scenario": setup.table["title"],
        "kind": "path_following",
        "completed": res.completed,
        "events": res.events,
        "metrics": metrics_,
        "controller": {
            "temporary_path": m.options.temporary_path,
            "modified_output": m.options.modified_output,
            "k1": m.gains.k1, "k2": m.gains.k2, "k3": m.gains.k3,
            "speed": m.options.speed, "a1_min": m.options.a1_min,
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


def execute(scenario: dict[str, Any], backend: str = "numpy", progress: Any = None) -> Run:
    """Validate and simulate a scenario; nothing is written (see :func:`run`)."""
    t0 = time.perf_counter()
    setup = build(scenario, backend)
    res = simulate_setup(setup, progress=progress)
    names, data, cols = columns(setup, res)
    summary = summarise(setup, res, cols)
    summary["metrics"]["total_wall_time"] = time.perf_counter() - t0
    return Run(setup, res, names, data, cols, summary)


def probe(scenario: dict[str, Any], backend: str = "numpy") -> None:
    """Simulate a scenario and compute its columns and summary, writing nothing: what
    :func:`runtime.estimate.calibrate` times."""
    execute(scenario, backend)


probe.cheap = True  # type: ignore[attr-defined]  # a fraction of a second: probed every run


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
    if not write:
        r.summary["out_dir"] = None
        return r.summary
    out_dir = FsPath(out_dir)
    with RunOutput(out_dir) as out:
        every = r.setup.table["output"]["log_every"]
        rows = np.arange(0, len(r.data), every)
        if len(r.data) and rows[-1] != len(r.data) - 1:
            rows = np.r_[rows, len(r.data) - 1]
        out.write_trajectory(r.columns, r.data[rows])
        if r.setup.table["output"]["figures"]:
            figures.figures(r, out)
        if animate:
            figures.animation(r, out)
        r.summary["out_dir"] = str(out_dir)
        out.write_summary(r.summary)
    return r.summary
