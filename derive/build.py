"""Deriving and rendering models without writing them: one, or several in worker processes.

:func:`build_model` derives one model (or takes its stored derivation) and renders its files,
printing each stage (derive/progress.py); :func:`build_all` runs it for several models, in
``spawn``-ed processes, one per core (``python -m derive``, derive/__main__.py, writes what
they return).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures import TimeoutError as FuturesTimeout
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from derive.derivation import CACHE, stored
from derive.emit.render import inputs_hash, render_model
from derive.errors import ModelError
from derive.models import FOLDER, source
from derive.progress import Progress, load_history
from runtime.package.integrity import up_to_date


class Timeout(BaseException):
    """``--timeout`` ran out (a BaseException, like KeyboardInterrupt: no ``except Exception``
    on the way swallows it)."""


def build_model(name: str, out: Path, force: bool, folder: Path | None = None,
                command: str = "make derive") -> tuple[str, dict | None, str, dict]:
    """Derive and render one model (no writing): (digest, files or None if unchanged, note,
    {"size": coordinates, "stages": {stage: seconds}}), each stage printed as it runs;
    ``command`` is what regenerates the package (named in every file's header)."""
    digest = inputs_hash(name, folder)
    if not force and up_to_date(out / name, digest):  # same inputs, no file edited by hand
        return digest, None, "unchanged, skipped", {}
    t0 = time.perf_counter()
    origin = None if folder is None or Path(folder).resolve() == FOLDER else \
        source(name, folder).resolve()
    prog = Progress(name, load_history(CACHE))
    dv = stored(name, refresh=force, folder=folder, progress=prog)
    prog.size = len(dv.model.coordinates)
    files = render_model(dv, digest, origin, progress=prog, command=command)
    prog.done()
    took = time.perf_counter() - t0
    return digest, files, f"derived and emitted {len(files)} files in {took:.1f} s", \
        {"size": prog.size, "stages": prog.record}


def _worker_init() -> None:
    """Workers leave Ctrl-C to the parent, which stops them (no traceback per worker)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class Failed(Exception):
    """An engine failure (not a model error) as one picklable line: "Type: message"."""


def _build_one(job: tuple) -> tuple[str, tuple | None, Exception | None]:
    name = job[0]
    try:
        return name, build_model(*job), None
    except ModelError as exc:
        return name, None, exc
    except Exception as exc:  # noqa: BLE001 - reported by the parent in one line
        return name, None, Failed(f"{type(exc).__name__}: {' '.join(str(exc).split())}")


def build_all(names: list[str], out: Path, force: bool, folder: Path | None,
              commands: dict[str, str] | None = None, deadline: float | None = None
              ) -> Iterator[tuple[str, tuple | None, Exception | None]]:
    """(name, :func:`build_model`'s result or None, its exception or None) per model as each
    finishes: one model in this process, several in ``spawn``-ed processes, one per core;
    ``commands``: {name: the command that regenerates it} (default ``make derive``).
    Spawned, not forked: a forked worker inherits the caller's threads' locks and state
    (pytest's, a Dask client's) and can die on them; so ``python -m derive``'s main() also
    works in-process. (A spawned worker imports this module to find :func:`build_model`:
    it cannot live in ``derive/__main__.py``, which a spawned process does not import.)

    After a :class:`ModelError`, past ``deadline`` (``time.monotonic()``: :class:`Timeout`)
    or on Ctrl-C the workers are stopped at once (terminated): nothing is written, since the
    caller writes only after every model is done. A worker that dies (a model file calling
    ``os._exit``) fails its model in one line."""
    jobs = [(name, out, force, folder, (commands or {}).get(name, "make derive"))
            for name in names]
    if len(names) == 1:
        yield _build_one(jobs[0])
        return
    workers = max(1, min(len(names), os.cpu_count() or 1))
    with _starting():
        pool = ProcessPoolExecutor(max_workers=workers, initializer=_worker_init,
                                   mp_context=multiprocessing.get_context("spawn"))
        futures = {pool.submit(_build_one, job): job[0] for job in jobs}
    try:
        wait = None if deadline is None else max(0.0, deadline - time.monotonic())
        try:
            for fut in as_completed(futures, timeout=wait):
                if isinstance(fut.exception(), BrokenProcessPool):
                    yield futures[fut], None, Failed(
                        "its worker process died (does the model file end the process, "
                        "e.g. os._exit, or crash the interpreter?)")
                    return
                name, result, exc = fut.result()
                yield name, result, exc
                if isinstance(exc, ModelError):
                    return
        except FuturesTimeout:
            raise Timeout from None
    finally:
        _stop(pool)


@contextlib.contextmanager
def _starting() -> Iterator[None]:
    """Ctrl-C ignored while the pool starts its processes (the workers and multiprocessing's
    resource tracker), which keep that disposition as they start: a Ctrl-C while one is still
    importing is then not a KeyboardInterrupt traceback of its start-up (before
    :func:`_worker_init` runs). The parent's handler is back once they are started."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    before = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, before)


def _stop(pool: ProcessPoolExecutor) -> None:
    """Shut the pool down now: pending models cancelled, running workers terminated (their
    half-done work is only in their memory)."""
    for proc in list((getattr(pool, "_processes", None) or {}).values()):
        if proc.is_alive():
            proc.terminate()  # the executor has no public way to stop a running task
    pool.shutdown(wait=True, cancel_futures=True)
