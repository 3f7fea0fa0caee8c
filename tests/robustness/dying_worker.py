"""Dask preload for the sweep tests: a worker that dies at a chosen point, not at a random one.

``NHGEN_DIE_ON`` (environment of the worker process) picks the point, counted in result
fetches the worker has served (a fetch is the scheduler's ``get_data`` call that brings a
finished chunk to the client):

- ``fetch:N`` -- serve N fetches, then die (``os._exit``) on the next one: that chunk is
  finished on the worker and the scheduler and the client know it, but its result is lost
  before it is fetched (the case where ``fut.result()`` in runtime/sweep/runner.py hung).
- ``start:N`` -- after N served fetches, die as the next chunk starts: lost while computing.
"""

from __future__ import annotations

import os
from typing import Any


class DieOn:
    """The worker plugin (its ``transition`` hook) and the ``get_data`` wrapper."""

    def __init__(self, worker: Any, mode: str, served: int):
        self.mode, self.left = mode, served
        self.get_data = worker.handlers["get_data"]
        worker.handlers["get_data"] = self.fetch

    async def fetch(self, comm: Any, keys: Any, who: Any = None,
                    serializers: Any = None) -> Any:
        if self.left == 0 and self.mode == "fetch":
            os._exit(1)
        out = await self.get_data(comm, keys=keys, who=who, serializers=serializers)
        self.left -= 1
        return out

    def transition(self, key: Any, start: str, finish: str, **kwargs: Any) -> None:
        if self.left <= 0 and self.mode == "start" and finish == "executing":
            os._exit(1)


def dask_setup(worker: Any) -> None:
    """Called by Dask in the worker process once it starts (``--preload``)."""
    mode, served = os.environ["NHGEN_DIE_ON"].split(":")
    worker.plugins["die-on"] = DieOn(worker, mode, int(served))
