"""One path-following run: simulate a :class:`~runtime.path_following.scenario.Setup`, turn
the samples into trajectory columns and the summary (metrics: runtime/metrics.py)."""

from __future__ import annotations

import time
from pathlib import Path as FsPath
from typing import Any

import numpy as np

from runtime import holonomic, metrics
from runtime.controllers import stepper
from runtime.controllers.path_following import DIAG, PathFollowing, SingleRun
from runtime.integrate import Progress, Result, simulate
from runtime.output import RunOutput
from runtime.package import layout
from runtime.path_following import figures
from runtime.path_following.scenario import Setup, build
from runtime.path_following.simulated import Run
from runtime.paths import project

__all__ = ["Reduction", "Run", "columns", "execute", "probe", "run", "simulate_setup",
           "summarise"]


def controller(setup: Setup) -> SingleRun:
    """The setup's controller, a batch of one."""
    return SingleRun(PathFollowing(setup.K, [setup.member]))


def simulate_setup(setup: Setup, progress: Any = None, keep_memory: bool = True,
                   observe: Any = None) -> Result:
    """Run the closed loop of a :class:`Setup` (``observe``: every control instant, in
    blocks, whatever is recorded: a :class:`Reduction`)."""
    ctrl = controller(setup)
    project = holonomic.state_projector(setup.K, setup.p_plant)  # f(q) = 0 kept, if any
    if project is None and stepper.available(setup.K, setup.integrator, single=True):
        # the law between decisions
        return stepper.simulate(setup, ctrl.ctrl, progress=progress, keep_memory=keep_memory,
                                observe=observe)
    return simulate(
        setup.plant, ctrl, setup.x0 if project is None else project(setup.x0),
        ctrl.initial_memory(), setup.integrator,
        ivp_events=ctrl.det_event if setup.integrator.method != "rk4" else None,
        on_ivp_event=lambda te, xe, mem: ctrl.singular_event(
            te, xe, mem, "det Phi changed sign (solve_ivp zero crossing)"),
        progress=progress,
        keep_memory=keep_memory,
        advance=setup.advance if hasattr(setup.K, "rk4_forward_dynamics") else None,
        observe=observe,
        project=project,
    )


class Reduction:
    """The metrics of one run over every control instant, accumulated block by block as the
    simulation hands the instants over (``observe``), whatever the record keeps: the columns
    of :func:`columns` for each block, reduced to peaks, minima, the last values, the mode
    switches and the settling and direction rules of :class:`runtime.metrics.Tracker` (the
    one definition batches and sweeps use)."""

    def __init__(self, setup: Setup):
        out = setup.table["output"]
        self.setup = setup
        self.h = setup.integrator.control_dt
        self.tracker = metrics.Tracker(np.array([out["settle_distance"]]),
                                       np.array([out["settle_speed"]]),
                                       setup.integrator.n_steps, self.h)
        self.instants = 0
        self.t_first: float | None = None
        self.mode: float | None = None
        self.switches: list[float] = []
        self.peak = {n: 0.0 for n in ("y1", "speed_error", *setup.K.INPUTS)}
        self.peak_after_1s: float | None = None  # None until an instant 1 s in
        self.det_min, self.cond_max, self.residual_max = np.inf, -np.inf, -np.inf
        self.final_projection: float | None = None

    def __call__(self, block: Any) -> None:
        """Reduce a block of instants (:class:`runtime.integrate.Samples`)."""
        self.add(columns(self.setup, block)[2])

    def add(self, cols: dict[str, np.ndarray]) -> None:
        """Reduce the next instants, given as their :func:`columns`."""
        t = cols["t"]
        if not len(t):
            return
        k = np.rint(t / self.h).astype(int)
        tau = np.abs(np.column_stack([cols[n] for n in self.setup.K.INPUTS]))
        y1, ev, proj = cols["y1"], cols["speed_error"], cols["heading_projection"]
        self.tracker.add_many(np.zeros(len(t), int), k, y1, ev, tau.max(axis=1), proj)
        if self.t_first is None:
            self.t_first = float(t[0])
        self.instants += len(t)
        mode = cols["mode"]
        prev = np.r_[mode[0] if self.mode is None else self.mode, mode[:-1]]
        self.switches += [float(v) for v in t[mode != prev]]
        self.mode = float(mode[-1])
        pk = self.peak
        pk["y1"] = max(pk["y1"], float(np.max(np.abs(y1))))
        pk["speed_error"] = max(pk["speed_error"], float(np.max(np.abs(ev))))
        for j, name in enumerate(self.setup.K.INPUTS):
            pk[name] = max(pk[name], float(np.max(tau[:, j])))
        late = t >= self.t_first + 1.0
        if late.any():
            self.peak_after_1s = max(self.peak_after_1s or 0.0, float(np.max(tau[late])))
        self.det_min = min(self.det_min, float(np.min(np.abs(cols["det_phi"]))))
        self.cond_max = max(self.cond_max, float(np.max(cols["cond_phi"])))
        self.residual_max = max(self.residual_max, float(np.max(cols["constraint_residual"])))
        self.final_projection = float(proj[-1])

    def metrics(self, completed: bool) -> metrics.Metrics:
        """The :class:`runtime.metrics.Metrics` of the run."""
        self.tracker.retire(np.array([0]), np.array([0]))
        return self.tracker.result(0, completed)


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


def summarise(setup: Setup, res: Result, seen: Reduction) -> dict[str, Any]:
    """Metrics and events of a run (the body of ``summary.json``): computed over every control
    instant (``seen``, the :class:`Reduction` the simulation fed), not over the record."""
    out = setup.table["output"]
    n = seen.instants
    mt = seen.metrics(res.completed)
    last = res.mem[-1] if res.mem else None
    metrics_: dict[str, Any] = {
        "duration": float(res.t[-1] - res.t[0]) if len(res.t) else 0.0,
        "final_time": res.t_final,
        "steps": int(n),
        "final_distance_error": mt.final_distance_error,
        "final_speed_error": mt.final_speed_error,
        "peak_distance_error": seen.peak["y1"] if n else None,
        "peak_speed_error": seen.peak["speed_error"] if n else None,
        "settle_distance": out["settle_distance"],
        "settle_speed": out["settle_speed"],
        "converged": mt.convergence_time is not None,
        "convergence_time": mt.convergence_time,
        "peak_torque": mt.peak_torque,
        **{f"peak_torque_{name}": seen.peak[name] if n else None for name in setup.K.INPUTS},
        "peak_torque_after_1s": seen.peak_after_1s,
        "final_heading_projection": seen.final_projection,
        "mean_heading_projection_last_20pct": mt.mean_projection,
        "direction": mt.direction,
        "temporary_paths": int(last.n_temporary[0]) if last is not None else 0,
        "hand_backs": int(last.n_hand_back[0]) if last is not None else 0,
        "mode_switch_times": seen.switches,
        "min_abs_det_phi": seen.det_min if n else None,
        "max_cond_phi": seen.cond_max if n else None,
        "max_constraint_residual": seen.residual_max if n else None,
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
        "integrator": setup.integrator.summary(len(res.t)),
        "backend": getattr(setup.K, "BACKEND", "numpy"),
    }


def execute(scenario: dict[str, Any], backend: str = "numpy", progress: Any = None) -> Run:
    """Validate and simulate a scenario; nothing is written (see :func:`run`)."""
    t0 = time.perf_counter()
    setup = build(scenario, backend)
    seen = Reduction(setup)
    thinned = setup.integrator.record_every > 1  # else the record holds every instant
    res = simulate_setup(setup, progress=progress, observe=seen if thinned else None)
    names, data, cols = columns(setup, res)
    if not thinned:
        seen.add(cols)
    summary = summarise(setup, res, seen)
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
        r.summary["out_dir"] = str(out_dir)
        out.write_summary(r.summary)  # before the figures: a Ctrl-C while they are drawn keeps it
        if r.setup.table["output"]["figures"]:
            figures.figures(r, out)
        if animate:
            figures.animation(r, out)
    return r.summary
