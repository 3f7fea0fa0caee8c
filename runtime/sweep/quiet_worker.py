"""Dask preload of the sweep's local worker processes: Ctrl-C is left to the client.

A terminal's Ctrl-C goes to the whole process group, local workers included; each would die
printing a KeyboardInterrupt traceback from its event loop. Ignoring SIGINT in them lets the
client (runtime/sweep/runner.py) stop the sweep and close them quietly.
"""

from __future__ import annotations

import signal
import threading
from typing import Any


def dask_setup(worker: Any) -> None:
    """Called by Dask in the worker process once it starts (``preload``)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
