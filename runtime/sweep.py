"""Robustness sweeps of a path-following scenario on Dask (issue 6).

    python -m runtime.sweep SCENARIO --vary NAME=START:STOP:COUNT ... \
        [--controller baseline,generator,generator+modified] [--chunk N] [--out DIR] \
        [--scheduler tcp://HOST:PORT | --workers N [--threads]] [--backend auto|c|numpy] \
        [--duration S] [--control-rate HZ] [--name NAME] [--no-figures] [--quiet] [--force]
        [--worker-timeout S] [--stall-timeout S]

The runs are the Cartesian product of the controller axis and the ``--vary`` axes (in that
order, the last axis varying fastest); each is the scenario with the run's values set,
simulated by :func:`runtime.batch.simulate_batch` and classified (``converged``,
``singular_phi``, ``wrong_direction``, ``not_converged``, ``diverged``).

Axis names (``--vary``): ``x0``, ``y0`` (initial wheel-axis centre [m]), ``heading`` (initial
heading [deg]), ``speed`` (desired speed y2d [m/s]; the initial speed follows it unless
``initial_speed`` is varied too), ``initial_speed`` [m/s], ``mass_scale`` (the plant's
masses and inertias times this factor, the controller keeps the nominal model: the model
error of Fig. 11), ``plant.<param>`` (one plant parameter, controller nominal), or any dotted
scenario key (``controller.k1``, ``controller.a1_min``, ...). ``NAME=v1,v2,...`` gives
explicit values. Controller options (one axis): ``baseline`` (no generator, standard
output), ``generator`` (temporary path generator only), ``generator+modified`` (generator
and modified output), ``modified`` (modified output only); default: the scenario's own.

Execution: the runs are split into chunks of ``--chunk`` runs, one Dask task per chunk (a
batched simulation over the C kernels where built). Default: a ``LocalCluster`` started by
this process with 2 worker processes (``--threads``: workers as threads of this process,
slower as they share the GIL); ``--scheduler`` connects to an existing cluster (checked
first: runtime/sweep_cluster.py). Each finished chunk is written (by the client, atomically:
temp file + rename) to ``OUT/sweep/<name>/chunks/chunk-<index>-<hash>.parquet`` as it
completes, where ``<hash>`` identifies the sweep specification; rerunning the same command
skips the chunks on disk that verify (resume: runtime/sweep_store.py; a chunk that does not
is recomputed, with a notice). Tasks are submitted with ``retries`` so a chunk whose worker
died is recomputed; as files are keyed by chunk index a recomputed chunk replaces, never
duplicates. A cluster with no worker for ``--worker-timeout`` seconds, or with no chunk
finished for ``--stall-timeout`` seconds, ends the sweep (exit status 1) keeping the
finished chunks. Before the cluster starts the sweep is estimated (runs, steps, time); one
over an hour needs ``--force``. At the end: ``results.parquet`` (all runs, ordered by
``run``, checked one row per run id, with the kernel backend each chunk ran on),
``summary.json`` (fraction converged per controller), ``basin.png`` (outcome over x0, y0,
one row per heading and one panel per controller) and, when other axes are varied (model
error, speed, gains), ``outcomes.png`` (fraction of runs per outcome against each such
axis). Ctrl-C stops the sweep keeping every finished chunk (exit status 130); rerun the same
command to resume.
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from runtime import estimate as cost
from runtime.batch import OUTCOMES, simulate_batch
from runtime.config import ScenarioError, load_scenario
from runtime.output import safe_name
from runtime.sweep_cluster import ClusterError, Watchdog, check_address, connect
from runtime.sweep_store import (
    check_root,
    chunk_path,
    clean_temporaries,
    merge,
    prepare_root,
    read_verified,
    write_atomic,
    write_chunk,
)

__all__ = ["CONTROLLERS", "SweepSpec", "chunk_path", "main", "parse_vary", "run_chunk",
           "run_sweep", "sweep_throughput"]

#: Controller option presets of the controller axis: (temporary_path, modified_output).
CONTROLLERS = {
    "baseline": (False, False),
    "generator": (True, False),
    "generator+modified": (True, True),
    "modified": (False, True),
}

_ALIASES = {
    "x0": ("initial", "x"),
    "y0": ("initial", "y"),
    "heading": ("initial", "heading_deg"),
    "heading_deg": ("initial", "heading_deg"),
    "initial_speed": ("initial", "speed"),
}

#: Mass and inertia parameters scaled by ``mass_scale``.
_MASS_PARAMS = ("m_c", "m_w", "I_c", "I_w", "I_m")

SCHEMA_VERSION = 3  # 2: batch controller vectorised, backend column; 3: chunk metadata


def parse_vary(text: str) -> tuple[str, list[float]]:
    """``NAME=START:STOP:COUNT`` (linspace) or ``NAME=v1,v2,...`` -> (name, values)."""
    if "=" not in text:
        raise ScenarioError(f"--vary {text!r}: expected NAME=START:STOP:COUNT")
    name, rhs = text.split("=", 1)
    name = name.strip()
    try:
        if ":" in rhs:
            parts = rhs.split(":")
            if len(parts) != 3:
                raise ValueError
            a, b, n = float(parts[0]), float(parts[1]), int(parts[2])
            if n < 1:
                raise ValueError
            vals = [float(v) for v in np.linspace(a, b, n)]
        else:
            vals = [float(v) for v in rhs.split(",") if v.strip()]
            if not vals:
                raise ValueError
    except ValueError:
        raise ScenarioError(f"--vary {text!r}: expected NAME=START:STOP:COUNT with COUNT >= 1 "
                            "or NAME=v1,v2,...") from None
    return name, vals


class SweepSpec:
    """A sweep: base scenario, controller axis, varied axes, chunking.

    Parameters
    ----------
    scenario : dict
        Parsed scenario TOML (kind path_following).
    vary : list of (name, values)
    controllers : list of str or None
        Names from :data:`CONTROLLERS` (None: the scenario's own options only).
    chunk : int
        Runs per chunk.
    duration, control_rate : float, optional
        Override ``[integrator]``.
    backend : str
    """

    def __init__(self, scenario: dict[str, Any], vary: list[tuple[str, list[float]]],
                 controllers: list[str] | None = None, chunk: int = 1000,
                 duration: float | None = None, control_rate: float | None = None,
                 backend: str = "auto"):
        if scenario.get("kind") != "path_following":
            raise ScenarioError(f"kind = {scenario.get('kind')!r}: sweeps need path_following")
        for c in controllers or []:
            if c not in CONTROLLERS:
                raise ScenarioError(f"--controller {c!r}: unknown (known: "
                                    + ", ".join(CONTROLLERS) + ")")
        names = [n for n, _ in vary]
        if len(set(names)) != len(names):
            raise ScenarioError("--vary: an axis is given twice")
        if chunk < 1:
            raise ScenarioError(f"--chunk {chunk}: must be at least 1")
        for flag, v in (("--duration", duration), ("--control-rate", control_rate)):
            if v is not None and not (math.isfinite(v) and v > 0):
                raise ScenarioError(f"{flag} {v:g}: must be a positive finite number")
        sc = copy.deepcopy(scenario)
        sc.pop("expect", None)
        integ = sc.setdefault("integrator", {})
        if duration is not None:
            integ["duration"] = float(duration)
        if control_rate is not None:
            integ["control_rate"] = float(control_rate)
        integ["method"] = "rk4"
        integ["feedback"] = "sampled"
        sc.setdefault("output", {})["figures"] = False
        self.scenario = sc
        self.vary = [(n, list(map(float, v))) for n, v in vary]
        self.controllers = list(controllers) if controllers else None
        self.chunk = int(chunk)
        self.backend = backend
        sizes = [len(v) for _, v in self.vary]
        self.n_runs = (len(self.controllers) if self.controllers else 1) * int(
            np.prod(sizes) if sizes else 1)
        # Validate the base scenario, then every axis value (bad keys and non-physical values
        # fail before any cluster starts, blamed on the scenario or on the axis that is at
        # fault): each value once, the other axes at their first value.
        from runtime.experiments.path_following import build

        build(self.scenario, backend)
        first = {n: v[0] for n, v in self.axes()}
        for n, vals in self.axes():
            for v in vals:
                try:
                    build(apply_values(self.scenario, {**first, n: v}), backend)
                except ScenarioError as e:
                    raise ScenarioError(f"--vary {n}={v:g}: {e}" if n != "controller"
                                        else f"--controller {v}: {e}") from None

    @property
    def n_chunks(self) -> int:
        """Number of chunks."""
        return math.ceil(self.n_runs / self.chunk)

    def digest(self) -> str:
        """Hash of everything that determines the table (12 hex digits)."""
        doc = {"v": SCHEMA_VERSION, "scenario": self.scenario, "vary": self.vary,
               "controllers": self.controllers, "chunk": self.chunk, "backend": self.backend}
        blob = json.dumps(doc, sort_keys=True, default=str).encode()
        return hashlib.sha256(blob).hexdigest()[:12]

    def axes(self) -> list[tuple[str, list[Any]]]:
        """All axes, controller first."""
        ax: list[tuple[str, list[Any]]] = []
        if self.controllers:
            ax.append(("controller", self.controllers))
        return ax + [(n, v) for n, v in self.vary]  # type: ignore[misc]

    def values(self, run: int) -> dict[str, Any]:
        """The axis values of run ``run``."""
        ax = self.axes()
        out: dict[str, Any] = {}
        rem = run
        for name, vals in reversed(ax):
            out[name] = vals[rem % len(vals)]
            rem //= len(vals)
        return {n: out[n] for n, _ in ax}

    def member_scenario(self, run: int) -> dict[str, Any]:
        """The scenario of run ``run``."""
        return apply_values(self.scenario, self.values(run))

    def chunk_runs(self, index: int) -> list[int]:
        """Run indices of chunk ``index``."""
        return list(range(index * self.chunk, min(self.n_runs, (index + 1) * self.chunk)))


def apply_values(scenario: dict[str, Any], values: dict[str, Any]) -> dict[str, Any]:
    """A copy of ``scenario`` with a run's axis values set."""
    sc = copy.deepcopy(scenario)
    ctl = sc.setdefault("controller", {})
    for name, v in values.items():
        if name == "controller":
            ctl["temporary_path"], ctl["modified_output"] = CONTROLLERS[v]
        elif name in _ALIASES:
            a, b = _ALIASES[name]
            sc.setdefault(a, {})[b] = float(v)
        elif name == "speed":
            ctl["speed"] = float(v)
            if "initial_speed" not in values:
                sc.setdefault("initial", {})["speed"] = float(v)
        elif name == "mass_scale":
            _nominal_controller(sc)
            pp = sc["plant"].setdefault("params", {})
            for pn, dv in _defaults(sc).items():
                if pn in _MASS_PARAMS:
                    pp[pn] = float(pp.get(pn, dv)) * float(v)
        elif name.startswith("plant.") and name.count(".") == 1:
            _nominal_controller(sc)
            sc["plant"].setdefault("params", {})[name.split(".", 1)[1]] = float(v)
        elif "." in name:
            keys = name.split(".")
            d = sc
            for k in keys[:-1]:
                d = d.setdefault(k, {})
            d[keys[-1]] = float(v)
        else:
            raise ScenarioError(f"--vary {name}: unknown axis (x0, y0, heading, speed, "
                                "initial_speed, mass_scale, plant.<param>, or a dotted key)")
    return sc


def _defaults(sc: dict[str, Any]) -> dict[str, float]:
    from runtime import kernels

    K = kernels.load(sc.get("plant", {}).get("model", "wmr"), "numpy")
    return dict(zip(K.PARAMS, map(float, K.DEFAULTS), strict=True))


def _nominal_controller(sc: dict[str, Any]) -> None:
    """Freeze the controller's model at the plant's current parameters before a change."""
    ctl = sc.setdefault("controller", {})
    if ctl.get("params") is None:
        ctl["params"] = dict(sc.setdefault("plant", {}).get("params") or {})
    sc["plant"].setdefault("params", {})


# ------------------------------------------------------------------------------ chunk task

COLUMNS = ("run", "chunk", "controller", "outcome", "completed", "convergence_time",
           "peak_torque", "final_distance_error", "final_speed_error", "direction",
           "event_type", "event_time", "t_final", "temporary_paths", "backend")


def run_chunk(scenario: dict[str, Any], vary: list[tuple[str, list[float]]],
              controllers: list[str] | None, chunk: int, index: int,
              backend: str = "auto") -> dict[str, list[Any]]:
    """Simulate chunk ``index`` of a sweep (a Dask task): columns as lists."""
    from runtime.experiments.path_following import build

    spec = SweepSpec.__new__(SweepSpec)
    spec.scenario, spec.vary, spec.controllers, spec.chunk = scenario, vary, controllers, chunk
    spec.backend = backend
    sizes = [len(v) for _, v in vary]
    spec.n_runs = (len(controllers) if controllers else 1) * int(np.prod(sizes) if sizes else 1)
    runs = spec.chunk_runs(index)
    vals = [spec.values(r) for r in runs]
    setups = [build(apply_values(scenario, v), backend) for v in vals]
    res = simulate_batch(setups)
    cols: dict[str, list[Any]] = {c: [] for c in COLUMNS}
    axis_names = [n for n, _ in vary]
    for n in axis_names:
        cols[n] = []
    used = getattr(setups[0].K, "BACKEND", "numpy")
    for r, v, m in zip(runs, vals, res.members, strict=True):
        cols["run"].append(r)
        cols["chunk"].append(index)
        cols["controller"].append(v.get("controller", "scenario"))
        for c in COLUMNS[3:-1]:
            cols[c].append(getattr(m, c))
        cols["backend"].append(used)
        for n in axis_names:
            cols[n].append(float(v[n]))
    return cols


def _to_table(cols: dict[str, list[Any]]) -> Any:
    import pyarrow as pa

    types = {"run": pa.int64(), "chunk": pa.int64(), "controller": pa.string(),
             "outcome": pa.string(), "completed": pa.bool_(), "direction": pa.string(),
             "event_type": pa.string(), "temporary_paths": pa.int64(), "backend": pa.string()}
    arrays = {k: pa.array(v, type=types.get(k, pa.float64())) for k, v in cols.items()}
    return pa.table(arrays)


# ------------------------------------------------------------------------------ the sweep

def run_sweep(spec: SweepSpec, out_dir: Path, name: str, scheduler: str | None = None,
              progress: bool = True, workers: int = 2, processes: bool = True,
              retries: int = 3, figures: bool = True, connect_timeout: float = 10.0,
              worker_timeout: float = 30.0, stall_timeout: float | None = None,
              poll: float = 1.0) -> dict[str, Any]:
    """Run (or resume) a sweep and write its table, summary and maps.

    Chunks already on disk are verified (runtime/sweep_store.py) and kept; any that fails
    is recomputed after a one-line notice on stderr.

    Parameters
    ----------
    worker_timeout : float
        Seconds the cluster may have no worker while chunks are pending.
    stall_timeout : float, optional
        Seconds with no chunk finished (default: 60 s plus 10x the estimated chunk time).
    poll : float
        Seconds between watchdog checks.

    Raises
    ------
    ScenarioError
        If ``scheduler`` is not a reachable Dask scheduler within ``connect_timeout``
        seconds, ``name`` would leave ``out_dir``, or the sweep folder is not ours.
    ClusterError
        If the cluster lost its workers or stalled (the finished chunks are kept).

    Returns
    -------
    dict
        The summary (also ``summary.json``); ``summary["table"]`` is the Parquet file.
    """
    from dask.distributed import Client, LocalCluster, wait

    root = Path(out_dir) / "sweep" / safe_name(name)
    check_root(root)  # created once the cluster is up: nothing written on a bad address
    chunks_dir = root / "chunks"
    dg = spec.digest()
    t0 = time.perf_counter()

    def bad_chunks(notice: bool) -> list[int]:
        bad = []
        for i in range(spec.n_chunks):
            path = chunk_path(chunks_dir, i, dg)
            if not path.is_file():
                bad.append(i)
                continue
            table, why = read_verified(path, dg, i, spec.chunk_runs(i))
            if table is None:
                if notice:
                    print(f"sweep {name}: chunk {i} ({path.name}) {why}; recomputing it",
                          file=sys.stderr)
                path.unlink(missing_ok=True)
                bad.append(i)
        return bad

    todo = bad_chunks(notice=True)
    done_chunks = spec.n_chunks - len(todo)
    done_runs = spec.n_runs - sum(len(spec.chunk_runs(i)) for i in todo)

    def show(final: bool = False) -> None:
        if progress:
            el = time.perf_counter() - t0
            rate = done_runs / el if el > 0 else 0.0
            eta = (f", ETA {(spec.n_runs - done_runs) / rate:.0f} s"
                   if 0 < done_runs < spec.n_runs and rate > 0 else "")
            sys.stderr.write(f"\rsweep {name}: chunks {done_chunks}/{spec.n_chunks}, runs "
                             f"{done_runs}/{spec.n_runs} ({el:.1f} s, {rate:.0f} runs/s{eta})")
            if final:
                sys.stderr.write("\n")
            sys.stderr.flush()

    if stall_timeout is None:
        est = cost.estimate_sweep(spec.scenario, min(spec.chunk, spec.n_runs), 1, spec.chunk,
                                  spec.backend)
        stall_timeout = 60.0 + 10.0 * (est.seconds if est else 0.0)
    show()
    for _attempt in range(2):  # a second pass recomputes chunks that fail verification
        if not todo:
            break
        cluster = None
        if scheduler:
            client = connect(scheduler, connect_timeout)
        else:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                   processes=processes, dashboard_address=None)
            client = Client(cluster)
        try:
            prepare_root(root)
            clean_temporaries(chunks_dir)
            pending = {client.submit(run_chunk, spec.scenario, spec.vary, spec.controllers,
                                     spec.chunk, i, spec.backend, key=f"sweep-{dg}-chunk-{i}",
                                     retries=retries, pure=False): i for i in todo}
            dog = Watchdog(client, worker_timeout, stall_timeout)
            while pending:
                try:
                    # as_current: another Client opened in this process (a user's, a test's)
                    # must not become the one that waits on these futures.
                    with client.as_current():
                        done, _ = wait(list(pending), timeout=poll, return_when="FIRST_COMPLETED")
                except TimeoutError:
                    done = set()
                for fut in done:
                    idx = pending.pop(fut)
                    try:
                        cols = fut.result()
                    except Exception as exc:  # noqa: BLE001 - a task that failed for good
                        raise ClusterError(f"chunk {idx} failed on the cluster "
                                           f"({type(exc).__name__}: "
                                           f"{' '.join(str(exc).split())[:160]})") from None
                    write_chunk(_to_table(cols), chunks_dir, idx, dg)
                    done_chunks += 1
                    done_runs += len(cols["run"])
                    dog.progressed()
                    show()
                    fut.release()
                if pending:
                    dog.check()
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        todo = bad_chunks(notice=True)
    show(final=True)
    if todo:
        raise ClusterError(f"chunks {todo[:5]} failed verification twice")
    prepare_root(root)
    tables = [read_verified(chunk_path(chunks_dir, i, dg), dg, i, spec.chunk_runs(i))[0]
              for i in range(spec.n_chunks)]
    table = merge(tables, spec.n_runs)
    table_path = root / "results.parquet"
    write_atomic(table, table_path)
    summary = summarise_table(table, spec)
    summary.update({"table": str(table_path), "digest": dg, "wall_time":
                    time.perf_counter() - t0})
    tmp = root / ".summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2, default=float) + "\n")
    os.replace(tmp, root / "summary.json")
    if figures:
        basin_maps(table, spec, root / "basin.png", name)
        outcome_fractions(table, spec, root / "outcomes.png", name)
    return summary


def summarise_table(table: Any, spec: SweepSpec) -> dict[str, Any]:
    """Fraction converged and outcome counts per controller."""
    d = table.to_pydict()
    per: dict[str, Any] = {}
    names = spec.controllers or ["scenario"]
    for c in names:
        sel = [i for i, v in enumerate(d["controller"]) if v == c]
        n = len(sel)
        counts = {o: sum(1 for i in sel if d["outcome"][i] == o) for o in OUTCOMES}
        ct = [d["convergence_time"][i] for i in sel if d["outcome"][i] == "converged"]
        per[c] = {"runs": n, "fraction_converged": counts["converged"] / n if n else None,
                  "outcomes": counts,
                  "median_convergence_time": float(np.median(ct)) if ct else None}
    return {"runs": table.num_rows, "chunks": spec.n_chunks,
            "axes": {n: v for n, v in spec.axes()}, "controllers": per,
            "duration": spec.scenario["integrator"]["duration"]}


#: Axes drawn by :func:`basin_maps` rather than :func:`outcome_fractions`.
_MAP_AXES = ("x0", "y0", "heading")


_COLORS = {"converged": "#2ca02c", "singular_phi": "#d62728", "wrong_direction": "#ff7f0e",
           "not_converged": "#7f7f7f", "diverged": "#000000"}


def map_slice(table: Any, spec: SweepSpec) -> tuple[Any, dict[str, float]]:
    """The rows a basin map draws: every varied axis other than x0, y0 and heading held at
    one value (1 for ``mass_scale`` if swept, else its first value); returns the rows and
    the held values."""
    held = {n: (1.0 if n == "mass_scale" and 1.0 in v else v[0])
            for n, v in spec.vary if n not in _MAP_AXES and len(v) > 1}
    if not held:
        return table, held
    import pyarrow.compute as pc

    mask = None
    for n, v in held.items():
        m = pc.equal(table[n], v)
        mask = m if mask is None else pc.and_(mask, m)
    return table.filter(mask), held


def basin_maps(table: Any, spec: SweepSpec, path: Path, name: str) -> bool:
    """Outcome over (x0, y0): one row per heading, one panel per controller; any other
    varied axis is held at one value (:func:`map_slice`, named in the title;
    :func:`outcome_fractions` shows them all). False if the sweep varies neither x0 nor
    y0."""
    if "x0" not in table.column_names and "y0" not in table.column_names:
        return False
    table, held = map_slice(table, spec)
    d = table.to_pydict()
    from matplotlib.patches import Patch, Rectangle

    from runtime import plots  # also selects the Agg backend
    from runtime.paths import parse_path

    xs = d.get("x0") or [float(spec.scenario["initial"]["x"])] * table.num_rows
    ys = d.get("y0") or [float(spec.scenario["initial"]["y"])] * table.num_rows
    hs = d.get("heading") or [float(spec.scenario["initial"]["heading_deg"])] * table.num_rows
    ctrls = spec.controllers or ["scenario"]
    heads = sorted(set(hs))
    if len(heads) > 8:
        heads = [heads[i] for i in np.linspace(0, len(heads) - 1, 8).astype(int)]
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(3.2 * len(ctrls), 3.0 * len(heads) + 0.6), layout="constrained")
    axs = fig.subplots(len(heads), len(ctrls), squeeze=False)
    dx = np.diff(sorted(set(xs))).min() if len(set(xs)) > 1 else 0.1
    dy = np.diff(sorted(set(ys))).min() if len(set(ys)) > 1 else 0.1
    try:
        pts = parse_path(copy.deepcopy(spec.scenario["path"]), "path").sample(extend=3.0)
    except Exception:  # noqa: BLE001 - the path only decorates the map
        pts = None
    for r, hd in enumerate(heads):
        for c, cn in enumerate(ctrls):
            ax = axs[r][c]
            sel = [i for i in range(table.num_rows) if d["controller"][i] == cn and hs[i] == hd]
            for i in sel:
                ax.add_patch(Rectangle(
                    (xs[i] - dx / 2, ys[i] - dy / 2), dx, dy, color=_COLORS[d["outcome"][i]],
                    lw=0))
            if pts is not None:
                ax.plot(pts[:, 0], pts[:, 1], color="k", lw=0.8)
            conv = sum(1 for i in sel if d["outcome"][i] == "converged")
            ax.set_title(f"{cn}, heading {hd:g} deg\nconverged {conv}/{len(sel)}", fontsize=8)
            if sel:
                ax.set_xlim(min(xs) - dx, max(xs) + dx)
                ax.set_ylim(min(ys) - dy, max(ys) + dy)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
    fig.legend(handles=[Patch(color=v, label=k) for k, v in _COLORS.items()],
               loc="outside lower center", ncol=len(_COLORS), fontsize=8)
    at = ", ".join(f"{n} = {v:g}" for n, v in held.items())
    fig.suptitle(f"basin of attraction: {name}" + (f" (at {at})" if at else ""), fontsize=10)
    plots.save_atomic(fig, path)
    return True


def outcome_fractions(table: Any, spec: SweepSpec, path: Path, name: str) -> bool:
    """Fraction of runs per outcome against each varied axis that the basin maps do not
    show (model error, speed, gains, ...; heading too when neither x0 nor y0 is varied):
    one row per axis, one panel per controller, the other axes pooled. False if there is
    no such axis."""
    mapped = any(n in ("x0", "y0") for n, _ in spec.vary)  # basin_maps draws those
    axes = [(n, v) for n, v in spec.vary if len(v) > 1 and not (mapped and n in _MAP_AXES)]
    if not axes:
        return False
    import matplotlib.pyplot as plt

    from runtime import plots  # also selects the Agg backend

    d = table.to_pydict()
    ctrls = spec.controllers or ["scenario"]
    fig = plt.figure(figsize=(3.6 * len(ctrls), 2.8 * len(axes) + 0.6), layout="constrained")
    axs = fig.subplots(len(axes), len(ctrls), squeeze=False)
    outcome = np.array(d["outcome"])
    ctrl = np.array(d["controller"])
    x = np.arange(max(len(v) for _, v in axes))
    for r, (an, vals) in enumerate(axes):
        col = np.array(d[an], dtype=float)
        for c, cn in enumerate(ctrls):
            ax = axs[r][c]
            bottom = np.zeros(len(vals))
            for k, v in enumerate(vals):
                sel = outcome[(ctrl == cn) & (col == v)]
                for o in OUTCOMES:
                    frac = float(np.mean(sel == o)) if sel.size else 0.0
                    ax.bar(x[k], frac, bottom=bottom[k], color=_COLORS[o], width=0.9)
                    bottom[k] += frac
            conv = np.mean(outcome[ctrl == cn] == "converged") if np.any(ctrl == cn) else 0.0
            ax.set_title(f"{cn}: converged {100 * conv:.1f} % (all runs)", fontsize=8)
            ax.set_xticks(x[:len(vals)], [f"{v:g}" for v in vals], fontsize=7, rotation=45)
            ax.set_xlabel(an, fontsize=8)
            ax.set_ylim(0, 1)
            ax.set_ylabel("fraction of runs", fontsize=8)
            ax.tick_params(labelsize=7)
    fig.legend(handles=[plt.Rectangle((0, 0), 1, 1, color=_COLORS[o]) for o in OUTCOMES],
               labels=list(OUTCOMES), loc="outside lower center", ncol=len(OUTCOMES),
               fontsize=8)
    fig.suptitle(f"outcomes per axis value: {name}", fontsize=10)
    plots.save_atomic(fig, path)
    return True


def sweep_throughput(n_runs: int = 10_000, duration: float = 20.0,
                     control_rate: float = 1000.0, chunk: int = 2500, workers: int = 2,
                     processes: bool = True, backend: str = "auto",
                     out_dir: str | Path | None = None) -> dict[str, Any]:
    """Wall time of a basin sweep, for the bench (issue 6: 10,000 runs of 20 s at 1 kHz).

    The fig9 scenario (generator + modified output, CW circle, 0.1 m/s) over a square grid
    of starts x0, y0 in [-2, 2] m. Returns ``runs``, ``wall_time`` [s], ``runs_per_second``,
    the wall time of 10,000 runs at that rate, the kernels used and the outcome counts.
    """
    import tempfile

    root = Path(__file__).resolve().parent.parent
    sc = load_scenario(root / "scenarios" / "paper000" / "fig9.toml")
    side = max(1, int(round(math.sqrt(n_runs))))
    spec = SweepSpec(sc, [("x0", list(np.linspace(-2.0, 2.0, side))),
                          ("y0", list(np.linspace(-2.0, 2.0, max(1, n_runs // side))))],
                     None, chunk, duration=duration, control_rate=control_rate,
                     backend=backend)
    import pyarrow.parquet as pq

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        summary = run_sweep(spec, Path(out_dir or tmp), "throughput", progress=False,
                            workers=workers, processes=processes, figures=False)
        wall = time.perf_counter() - t0
        used = sorted(set(pq.read_table(summary["table"], columns=["backend"])
                          ["backend"].to_pylist()))
    return {"runs": spec.n_runs, "duration": duration, "control_rate": control_rate,
            "chunk": chunk, "workers": workers, "processes": processes,
            "backend": ",".join(used), "wall_time": wall, "runs_per_second": spec.n_runs / wall,
            "target_s": 60.0, "outcomes": summary["controllers"]["scenario"]["outcomes"]}


# ------------------------------------------------------------------------------ CLI

def main(argv: list[str] | None = None) -> int:
    """Command line entry point (see the module docstring)."""
    ap = argparse.ArgumentParser(prog="python -m runtime.sweep", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--vary", action="append", default=[], metavar="NAME=START:STOP:COUNT")
    ap.add_argument("--controller", default=None,
                    help="comma-separated: " + ", ".join(CONTROLLERS))
    ap.add_argument("--chunk", type=int, default=1000,
                    help="runs per chunk, each one batched simulation (default 1000)")
    ap.add_argument("--out", default="out", help="output root (default out/)")
    ap.add_argument("--name", default=None, help="sweep name (default: the scenario's stem)")
    ap.add_argument("--scheduler", default=None, help="tcp://HOST:PORT of a Dask scheduler")
    ap.add_argument("--workers", type=int, default=2, help="local cluster workers (default 2)")
    ap.add_argument("--threads", action="store_true",
                    help="local cluster workers as threads of this process (default: worker "
                         "processes; threads share the GIL and run ~2.5x slower)")
    ap.add_argument("--duration", type=float, default=None, help="override the horizon [s]")
    ap.add_argument("--control-rate", type=float, default=None, help="override [Hz]")
    ap.add_argument("--backend", default="auto", choices=("numpy", "c", "auto"),
                    help="kernels: auto (C where built, default), c or numpy")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--quiet", action="store_true", help="no estimate or progress line")
    ap.add_argument("--force", action="store_true",
                    help="run even if the estimate is over an hour")
    ap.add_argument("--connect-timeout", type=float, default=10.0, metavar="S",
                    help="seconds to reach --scheduler (default 10)")
    ap.add_argument("--worker-timeout", type=float, default=30.0, metavar="S",
                    help="end the sweep when the cluster has had no worker this long "
                         "(default 30)")
    ap.add_argument("--stall-timeout", type=float, default=None, metavar="S",
                    help="end the sweep when no chunk finished this long (default 60 s + "
                         "10x the estimated chunk time)")
    a = ap.parse_args(argv)
    try:
        sc = load_scenario(a.scenario)
        vary = [parse_vary(v) for v in a.vary]
        ctrls = [c.strip() for c in a.controller.split(",")] if a.controller else None
        spec = SweepSpec(sc, vary, ctrls, a.chunk, a.duration, a.control_rate, a.backend)
        if a.workers < 1:
            raise ScenarioError(f"--workers {a.workers}: must be at least 1")
        for flag, v in (("--connect-timeout", a.connect_timeout),
                        ("--worker-timeout", a.worker_timeout),
                        ("--stall-timeout", a.stall_timeout)):
            if v is not None and not (math.isfinite(v) and v > 0):
                raise ScenarioError(f"{flag} {v:g}: must be a positive number of seconds")
        name = safe_name(a.name) if a.name is not None else Path(a.scenario).stem
        if a.scheduler:
            check_address(a.scheduler)
        est = cost.estimate_sweep(spec.scenario, spec.n_runs, 2 if a.scheduler else a.workers,
                                  spec.chunk, spec.backend)
        if est is not None:
            refusal = est.refusal("--force")
            if refusal and not a.force:
                raise ScenarioError(f"sweep {name}: {refusal}")
            if not a.quiet:
                print(f"sweep {name}: {est.line()}", file=sys.stderr)
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    try:
        summary = run_sweep(spec, Path(a.out), name, a.scheduler, progress=not a.quiet,
                            workers=a.workers, processes=not a.threads,
                            figures=not a.no_figures, connect_timeout=a.connect_timeout,
                            worker_timeout=a.worker_timeout, stall_timeout=a.stall_timeout)
    except ClusterError as e:
        done = len(list((Path(a.out) / "sweep" / name / "chunks").glob(
            f"chunk-*-{spec.digest()}.parquet")))
        print(f"\nerror: sweep {name}: {e}; {done}/{spec.n_chunks} chunks are on disk and "
              "kept; fix the cluster and rerun the same command to resume", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        done = len(list((Path(a.out) / "sweep" / name / "chunks").glob(
            f"chunk-*-{spec.digest()}.parquet")))
        print(f"\ninterrupted: {done}/{spec.n_chunks} chunks are on disk and kept; rerun the "
              "same command to compute the rest", file=sys.stderr)
        return 130
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"sweep {name}: {summary['runs']} runs in {summary['chunks']} chunks -> "
          f"{summary['table']}")
    for c, s in summary["controllers"].items():
        fr = s["fraction_converged"]
        oc = ", ".join(f"{k} {v}" for k, v in s["outcomes"].items() if v)
        print(f"  {c:20s} converged {s['outcomes']['converged']}/{s['runs']} "
              f"({100 * fr:.1f} %)  [{oc}]" if fr is not None else f"  {c}: no runs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
