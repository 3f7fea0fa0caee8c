"""Dask preload for the sweep tests: a worker that dies at a chosen state, not at a time.

Environment of the worker process: ``NHGEN_DIE_ON`` picks the point, ``NHGEN_DIE_SEEN`` is
the sweep's chunks folder (the client's disk). The point is a state the client has reached,
N chunk files written, so no stepper is too fast for it and no machine too slow:

- ``fetch:N`` -- once N chunks are on the client's disk, die (``os._exit``) on the next
  result fetch (the scheduler's ``get_data`` call that brings a finished chunk to the
  client): that chunk is finished on the worker and the scheduler and the client know it,
  but its result is lost before it is fetched (the case where ``fut.result()`` in
  runtime/sweep/runner.py hung).
- ``start:N`` -- the chunk task that starts after N others (the worker's ``run_chunk``)
  waits until those N are on the client's disk, then the worker dies: a chunk lost while
  computing, N kept.
"""

from __future__ import annotations

import os
import threading
import time
from pathlib import Path
from typing import Any


class DieOn:
    """The ``get_data`` wrapper and the chunk-task wrapper of one worker process."""

    def __init__(self, worker: Any, mode: str, n: int, seen: Path):
        import runtime.sweep.runner as runner

        self.mode, self.n, self.seen = mode, n, seen
        self.started, self.lock = 0, threading.Lock()
        self.get_data = worker.handlers["get_data"]
        worker.handlers["get_data"] = self.fetch
        # a task's function travels by reference (module and name), so the worker's tasks
        # call this module attribute: the wrapper counts chunk starts in this process
        self.run_chunk = runner.run_chunk
        runner.run_chunk = self.chunk

    def on_disk(self) -> int:
        return len(list(self.seen.glob("chunk-*.parquet")))

    async def fetch(self, comm: Any, keys: Any, who: Any = None,
                    serializers: Any = None) -> Any:
        if self.mode == "fetch" and self.on_disk() >= self.n:
            os._exit(1)
        return await self.get_data(comm, keys=keys, who=who, serializers=serializers)

    def chunk(self, *args: Any, **kwargs: Any) -> Any:
        with self.lock:
            self.started += 1
            late = self.started > self.n
        if self.mode == "start" and late:
            deadline = time.monotonic() + 120
            while self.on_disk() < self.n and time.monotonic() < deadline:
                time.sleep(0.01)
            os._exit(1)
        return self.run_chunk(*args, **kwargs)


def dask_setup(worker: Any) -> None:
    """Called by Dask in the worker process once it starts (``--preload``)."""
    mode, n = os.environ["NHGEN_DIE_ON"].split(":")
    DieOn(worker, mode, int(n), Path(os.environ["NHGEN_DIE_SEEN"]))  # held by its wrappers
