"""Deriving and rendering models without writing them: one, or several in worker processes.

:func:`build_model` derives one model (or takes its stored derivation) and renders its files;
:func:`build_all` runs it for several models, in ``spawn``-ed processes, one per core
(``python -m derive``, derive/__main__.py, writes what they return).
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from derive.derivation import stored
from derive.emit.render import inputs_hash, render_model
from derive.errors import ModelError
from derive.models import FOLDER, source
from runtime.integrity import up_to_date


def build_model(name: str, out: Path, force: bool,
                folder: Path | None = None) -> tuple[str, dict | None, str]:
    """Derive and render one model (no writing): (digest, files or None if unchanged, note)."""
    digest = inputs_hash(name, folder)
    if not force and up_to_date(out / name, digest):  # same inputs, no file edited by hand
        return digest, None, "unchanged, skipped"
    t0 = time.perf_counter()
    origin = None if folder is None or Path(folder).resolve() == FOLDER else \
        source(name, folder).resolve()
    files = render_model(stored(name, refresh=force, folder=folder), digest, origin)
    took = time.perf_counter() - t0
    return digest, files, f"derived and emitted {len(files)} files in {took:.1f} s"


def build_all(names: list[str], out: Path, force: bool, folder: Path | None
               ) -> Iterator[tuple[str, tuple[str, dict | None, str] | None, Exception | None]]:
    """(name, :func:`build_model`'s result or None, its exception or None) per model as each
    finishes: one model in this process, several in ``spawn``-ed processes, one per core.
    Spawned, not forked: a forked worker inherits the caller's threads' locks and state
    (pytest's, a Dask client's) and can die on them; so ``python -m derive``'s main() also
    works in-process. (A spawned worker imports this module to find :func:`build_model`:
    it cannot live in ``derive/__main__.py``, which a spawned process does not import.)
    After a :class:`ModelError` the models not started are cancelled (nothing is written)."""
    if len(names) == 1:
        try:
            result = build_model(names[0], out, force, folder)
        except Exception as exc:  # noqa: BLE001 - reported by the caller, as a worker's is
            yield names[0], None, exc
        else:
            yield names[0], result, None
        return
    workers = max(1, min(len(names), os.cpu_count() or 1))
    with ProcessPoolExecutor(max_workers=workers,
                             mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(build_model, name, out, force, folder): name for name in names}
        for fut in as_completed(futures):
            if fut.cancelled():
                continue
            exc = fut.exception()
            yield futures[fut], None if exc else fut.result(), exc
            if isinstance(exc, ModelError):
                for other in futures:
                    other.cancel()
