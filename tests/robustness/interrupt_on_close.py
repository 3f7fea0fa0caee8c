"""``python -m runtime.sweep`` with a Ctrl-C that lands while the local cluster closes.

The sweep's ``LocalCluster.close`` is wrapped to send this process SIGINT (as a terminal's
Ctrl-C would) before it starts closing: a state, not a time, so the test sees the case the
hostile trial met by chance (two tracebacks from Dask's shutdown). Arguments: those of
``python -m runtime.sweep``.
"""

from __future__ import annotations

import os
import signal
import sys

from runtime.sweep import runner
from runtime.sweep.cli import main

_local_cluster = runner.local_cluster


def local_cluster(workers: int, processes: bool):
    cluster, client = _local_cluster(workers, processes)
    close = cluster.close

    def closing(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)
        return close(*args, **kwargs)

    cluster.close = closing
    return cluster, client


runner.local_cluster = local_cluster

if __name__ == "__main__":
    signal.signal(signal.SIGINT, signal.default_int_handler)
    sys.exit(main(sys.argv[1:]))
