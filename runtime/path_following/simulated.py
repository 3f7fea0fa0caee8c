"""What one simulated path-following scenario holds before anything is written: the
:class:`Run` that run.py builds and figures.py draws (neither imports the other for it)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.integrate import Result
from runtime.path_following.scenario import Setup


@dataclass
class Run:
    """Everything about one simulated scenario (before anything is written).

    Attributes
    ----------
    setup : Setup
    result : Result
    columns : list of str
        Trajectory column names.
    data : ndarray, shape (steps, len(columns))
        Full-rate trajectory (every control instant).
    cols : dict
        ``{name: column}`` views of ``data``.
    summary : dict
        The ``summary.json`` contents.
    """

    setup: Setup
    result: Result
    columns: list[str]
    data: np.ndarray
    cols: dict[str, np.ndarray]
    summary: dict[str, Any]
