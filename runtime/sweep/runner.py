"""A sweep's execution: chunks as Dask tasks on a local or a given cluster, resumed from disk.

The runs are split into chunks of ``--chunk`` runs, one Dask task per chunk
(:func:`run_chunk`: one batched simulation, :func:`runtime.batch.simulate_batch`, over the C
kernels where built). Default: a ``LocalCluster`` started by this process with 2 worker
processes (``--threads``: workers as threads of this process, slower as they share the GIL);
``--scheduler`` connects to an existing cluster (checked first: runtime/sweep/cluster.py).
Each finished chunk is written (by the client, atomically: temp file + rename) to
``OUT/sweep/<name>/chunks/chunk-<index>-<hash>.parquet`` as it completes, where ``<hash>``
identifies the sweep specification; rerunning the same command skips the chunks on disk that
verify (resume: runtime/sweep/store.py; a chunk that does not is recomputed, with a notice).
Tasks are submitted with ``retries`` so a chunk whose worker died is recomputed; as files are
keyed by chunk index a recomputed chunk replaces, never duplicates. A finished chunk's result
is asked of the scheduler with a timeout (:func:`fetch`), never waited on without one: a
result lost with its worker makes the chunk pending again, under the watchdog. A cluster with
no worker for ``--worker-timeout`` seconds, or with no chunk finished or running for
``--stall-timeout`` s, ends the sweep (:class:`~runtime.sweep.cluster.ClusterError`) keeping
the finished chunks.
At the end: ``results.parquet``, ``summary.json`` and the figures (runtime/sweep/figures.py).
"""

from __future__ import annotations

import contextlib
import copy
import json
import logging
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from runtime import estimate as cost
from runtime.batch import simulate_batch
from runtime.output import safe_name
from runtime.sweep.cluster import ClusterError, Watchdog, connect
from runtime.sweep.figures import basin_maps, outcome_fractions
from runtime.sweep.spec import SweepSpec, apply_values, code_hash, model_hashes
from runtime.sweep.store import (
    check_root,
    chunk_path,
    clean_temporaries,
    merge,
    prepare_root,
    read_verified,
    stale_chunks,
    write_atomic,
    write_chunk,
)
from runtime.sweep.tables import chunk_columns, summarise_table, to_table

__all__ = ["PROBE_RUNS", "probe_runs", "run_chunk", "run_sweep"]


#: Test hook, read by each chunk task in the worker's environment: a folder. When it is set,
#: chunk ``i`` starts computing only once the file ``<folder>/<i>`` exists, so a test stops a
#: sweep at a state it chose (tests/sweep/test_sweep.py: killed with chunk 0 on disk and the
#: others held), never at a time a fast stepper may beat. Unset (always, outside tests): no
#: effect.
GATE_ENV = "NHGEN_SWEEP_GATE"


def wait_at_gate(index: int, bound: float = 600.0) -> None:
    """Hold chunk ``index`` until ``$NHGEN_SWEEP_GATE/<index>`` exists (:data:`GATE_ENV`).

    Raises
    ------
    RuntimeError
        If the gate stayed closed for ``bound`` seconds (a test that never opened it).
    """
    gate = os.environ.get(GATE_ENV)
    if not gate:
        return
    door, deadline = Path(gate) / str(index), time.monotonic() + bound
    while not door.exists():
        if time.monotonic() > deadline:
            raise RuntimeError(f"chunk {index}: {door} not created within {bound:.0f} s")
        time.sleep(0.01)


#: Threads of a chunk's compiled stepper. A sweep's parallelism is its workers; a second
#: thread (the stepper's rows in parts the threads take in turn) lets a worker left alone at
#: the end of a sweep, its peers done, use a second core, and while every worker is busy
#: the threads share the cores.
CHUNK_THREADS = 2


def run_chunk(scenario: dict[str, Any], vary: list[tuple[str, list[float]]],
              controllers: list[str] | None, chunk: int, index: int,
              backend: str = "auto") -> dict[str, list[Any]]:
    """Simulate chunk ``index`` of a sweep (a Dask task): columns as lists."""
    from runtime.experiments.path_following import build

    wait_at_gate(index)
    spec = SweepSpec.of_task(scenario, vary, controllers, chunk, backend)
    runs = spec.chunk_runs(index)
    vals = [spec.values(r) for r in runs]
    setups = [build(apply_values(scenario, v), backend) for v in vals]
    res = simulate_batch(setups, threads=CHUNK_THREADS)
    used = getattr(setups[0].K, "BACKEND", "numpy")
    return chunk_columns(index, runs, vals, res.members, [n for n, _ in vary], used)


#: Runs of a sweep its estimate probes (evenly spread over the run ids: every controller
#: option and every part of the axes is sampled).
PROBE_RUNS = 32


def probe_runs(spec: SweepSpec, steps: int, sample: int = PROBE_RUNS) -> tuple[float, int]:
    """(seconds, runs): a sample of the sweep's runs over ``steps`` control steps on one core,
    their scenarios built and checked as :func:`run_chunk` does, nothing written (what
    :func:`runtime.estimate.calibrate_sweep` times)."""
    from runtime.experiments.path_following import build

    runs = sorted({int(r) for r in np.linspace(0, spec.n_runs - 1, min(sample, spec.n_runs))})
    base = copy.deepcopy(spec.scenario)
    base["integrator"]["duration"] = steps / float(base["integrator"].get("control_rate",
                                                                          1000.0))
    t0 = time.perf_counter()
    setups = [build(apply_values(base, spec.values(r)), spec.backend) for r in runs]
    simulate_batch(setups, threads=1)
    return time.perf_counter() - t0, len(runs)


@contextlib.contextmanager
def quiet_dask() -> Iterator[None]:
    """Dask's loggers at CRITICAL for the duration (its shutdown chatter is not ours to show)."""
    names = ("distributed", "distributed.nanny", "distributed.worker", "distributed.scheduler",
             "distributed.core", "distributed.client", "tornado", "asyncio")
    levels = {n: logging.getLogger(n).level for n in names}
    for n in names:
        logging.getLogger(n).setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for n, lv in levels.items():
            logging.getLogger(n).setLevel(lv)


@contextlib.contextmanager
def sigint_held() -> Iterator[None]:
    """SIGINT deferred for the duration (in the main thread; elsewhere there is no handler to
    change): what must finish once started -- closing the cluster -- is not interrupted
    half-way, so there is no traceback from Dask's shutdown; a Ctrl-C pressed meanwhile is
    raised as KeyboardInterrupt once it is done."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pressed: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda *_: pressed.append(1))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if pressed:
        raise KeyboardInterrupt


def local_cluster(workers: int, processes: bool) -> tuple[Any, Any]:
    """A quiet LocalCluster and its client: no dashboard and its HTTP port a free one (no
    "port 8787 in use" warning), Dask's logs at CRITICAL, and worker processes that ignore
    SIGINT (runtime/sweep/quiet_worker.py), so a Ctrl-C stops only this process, which ends
    the sweep and closes them: no CancelledError or nanny traceback."""
    from dask.distributed import Client, LocalCluster

    with quiet_dask():
        # dashboard off, and the scheduler's HTTP endpoints (health, metrics) on a free
        # local port instead of 8787 (taken by another cluster: a 4-line warning)
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=processes,
                               dashboard_address=None,
                               scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
                               silence_logs=logging.CRITICAL,
                               **({"preload": ["runtime.sweep.quiet_worker"]} if processes
                                  else {}))
        client = Client(cluster)
    return cluster, client


#: Seconds a finished chunk's result may take to reach the client before the fetch is given
#: up and the chunk waited on again (a result is ~100 kB: milliseconds from a live worker);
#: doubled for that chunk at each timeout, so a slow link is slow, never a fetch loop.
FETCH_TIMEOUT = 2.0


def fetch(client: Any, fut: Any, idx: int, timeout: float) -> dict[str, list[Any]] | None:
    """The result of finished chunk ``idx``, or None if it is lost or late (``timeout`` s).

    Not ``fut.result()``: that can block for ever. When the worker holding a finished result
    dies before the result is fetched, the client's gather resets the future to pending and
    waits for the scheduler to recompute it -- which never happens when that was the last
    worker (dask/distributed#1110: gather waits on the computation, not on the worker); and
    a timeout on it leaves an orphaned task that logs a traceback at exit. The scheduler's
    own ``gather`` (the one call the client's makes) answers at once, "error" for a lost
    key; the scheduler then tells the client the data is lost, the future is pending again,
    and the caller's watchdog (:class:`~runtime.sweep.cluster.Watchdog`) sees the lost
    workers and ends the sweep, or a live worker recomputes the chunk.

    Raises
    ------
    ClusterError
        If the chunk failed for good on the cluster (its retries exhausted) or was cancelled.
    """
    if fut.status in ("error", "cancelled"):  # result() raises at once, no gather
        try:
            fut.result()
        except Exception as exc:  # noqa: BLE001 - a task that failed for good
            raise ClusterError(f"chunk {idx} failed on the cluster ({type(exc).__name__}: "
                               f"{' '.join(str(exc).split())[:160]})") from None
    if fut.status != "finished":  # lost since it was seen finished: pending again
        return None
    try:
        reply = client.sync(client.scheduler.gather, keys=[fut.key], callback_timeout=timeout)
    except (TimeoutError, OSError):  # late, or a connection that broke: asked again
        return None
    return reply["data"][fut.key] if reply.get("status") == "OK" else None


def run_sweep(spec: SweepSpec, out_dir: Path, name: str, scheduler: str | None = None,
              progress: bool = True, workers: int = 2, processes: bool = True,
              retries: int = 3, figures: bool = True, connect_timeout: float = 10.0,
              worker_timeout: float = 30.0, stall_timeout: float | None = None,
              poll: float = 1.0, security: Any = None) -> dict[str, Any]:
    """Run (or resume) a sweep and write its table, summary and maps.

    Chunks already on disk are verified (runtime/sweep/store.py) and kept; any that fails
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
    from dask.distributed import wait

    root = Path(out_dir) / "sweep" / safe_name(name)
    check_root(root)  # created once the cluster is up: nothing written on a bad address
    chunks_dir = root / "chunks"
    dg = spec.digest()
    t0 = time.perf_counter()

    verified: dict[int, Any] = {}  # chunk -> its table as last read from disk and verified

    def bad_chunks(notice: bool) -> list[int]:
        bad = []
        for i in range(spec.n_chunks):
            verified.pop(i, None)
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
            else:
                verified[i] = table
        return bad

    identity = {"models": model_hashes(spec.scenario), "code": code_hash()[:12]}
    stale, why = stale_chunks(chunks_dir, dg, identity)
    if stale:  # another sweep's rows: never resumed on, never merged
        print(f"sweep {name}: {why} since the {len(stale)} chunk(s) on disk were computed; "
              "starting afresh (they are removed)", file=sys.stderr)
        for path in [*stale, *(root / f for f in ("results.parquet", "summary.json",
                                                  "basin.png", "outcomes.png"))]:
            path.unlink(missing_ok=True)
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

    adaptive = stall_timeout is None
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
            client = connect(scheduler, connect_timeout, security)
        else:
            cluster, client = local_cluster(workers, processes)
        try:
            prepare_root(root)
            clean_temporaries(chunks_dir)
            pending = {client.submit(run_chunk, spec.scenario, spec.vary, spec.controllers,
                                     spec.chunk, i, spec.backend, key=f"sweep-{dg}-chunk-{i}",
                                     retries=retries, pure=False): i for i in todo}
            dog = Watchdog(client, worker_timeout, stall_timeout, adaptive)
            fetch_timeout: dict[int, float] = {}  # doubled per chunk at each timeout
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
                    cols = fetch(client, fut, idx, fetch_timeout.get(idx, FETCH_TIMEOUT))
                    if cols is None:  # lost with its worker, or slow: watched, waited again
                        pending[fut] = idx
                        fetch_timeout[idx] = 2.0 * fetch_timeout.get(idx, FETCH_TIMEOUT)
                        continue
                    write_chunk(to_table(cols), chunks_dir, idx, dg, identity)
                    done_chunks += 1
                    done_runs += len(cols["run"])
                    dog.progressed()
                    show()
                    fut.release()
                if pending:
                    dog.check()
        finally:
            # closing on Ctrl-C: no CancelledError or nanny traceback, and a second Ctrl-C
            # while the cluster closes does not break into Dask's shutdown
            with quiet_dask(), sigint_held():
                client.close()
                if cluster is not None:
                    cluster.close()
        todo = bad_chunks(notice=True)
    show(final=True)
    if todo:
        raise ClusterError(f"chunks {todo[:5]} failed verification twice")
    prepare_root(root)
    table = merge([verified[i] for i in range(spec.n_chunks)], spec.n_runs)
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
