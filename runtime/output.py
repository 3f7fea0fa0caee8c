"""Run output folders: ``trajectory.csv``, ``summary.json`` and figures, published atomically.

A run writes into a hidden temporary folder next to its destination and renames it into place
only at the end (:meth:`RunOutput.commit`), so a crash never leaves a half-written folder that
looks complete. Runs that stop early (singular decoupling matrix, Ctrl-C, integration failure)
are still written, with ``"completed": false`` and the events that stopped them.

Example::

    with RunOutput(Path("out/paper000/fig5")) as out:
        out.write_trajectory(["t", "x"], data)
        out.write_summary({"completed": True, "metrics": {...}, "events": []})
        out.save_figure(fig, "path.png")
    # folder renamed into place here; on an exception the temporary folder is removed
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

__all__ = ["RunOutput", "to_jsonable", "write_csv"]


def to_jsonable(obj: Any) -> Any:
    """Convert NumPy scalars/arrays, tuples and Paths to JSON types; NaN and inf become None.

    Parameters
    ----------
    obj : object
        Nested dicts, lists, tuples, NumPy arrays and scalars.
    """
    if isinstance(obj, Mapping):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, np.bool_ | bool):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.floating | float):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, Path):
        return str(obj)
    return obj


def write_csv(path: Path, columns: Sequence[str], data: np.ndarray) -> None:
    """Write a 2-D array as CSV with a header row.

    Parameters
    ----------
    path : Path
        Destination file.
    columns : sequence of str
        Column names, ``len(columns) == data.shape[1]``.
    data : numpy.ndarray, shape (rows, len(columns))
    """
    data = np.asarray(data, dtype=float)
    if data.ndim != 2 or data.shape[1] != len(columns):
        raise ValueError(f"data shape {data.shape} does not match {len(columns)} columns")
    np.savetxt(path, data, delimiter=",", header=",".join(columns), comments="", fmt="%.10g")


class RunOutput:
    """A run's output folder, written into a temporary sibling and renamed at the end.

    Parameters
    ----------
    out_dir : Path
        The final folder (e.g. ``out/paper000/fig5``). An existing folder of that name is
        replaced when the new one is committed, never before.

    Notes
    -----
    Used as a context manager, a normal exit commits and an exception discards the
    temporary folder (nothing is left at ``out_dir`` from this run).
    """

    def __init__(self, out_dir: str | Path):
        self.out_dir = Path(out_dir)
        self._tmp: Path | None = None
        self.committed = False

    @property
    def path(self) -> Path:
        """The temporary folder files are written into (created on first use)."""
        if self._tmp is None:
            self.out_dir.parent.mkdir(parents=True, exist_ok=True)
            self._tmp = Path(tempfile.mkdtemp(prefix=f".{self.out_dir.name}.tmp-",
                                              dir=self.out_dir.parent))
        return self._tmp

    def file(self, name: str) -> Path:
        """Path of a file ``name`` inside the (temporary) folder."""
        return self.path / name

    def write_trajectory(self, columns: Sequence[str], data: np.ndarray,
                         name: str = "trajectory.csv") -> Path:
        """Write the time series (one row per logged sample, header row first)."""
        dest = self.file(name)
        write_csv(dest, columns, data)
        return dest

    def write_summary(self, summary: Mapping[str, Any], name: str = "summary.json") -> Path:
        """Write ``summary.json``; it must contain ``"completed"`` (bool)."""
        if "completed" not in summary:
            raise ValueError("summary must contain 'completed'")
        dest = self.file(name)
        dest.write_text(json.dumps(to_jsonable(summary), indent=2, sort_keys=False,
                                   allow_nan=False) + "\n")
        return dest

    def save_figure(self, fig: Any, name: str, dpi: int = 110) -> Path:
        """Save a matplotlib figure as ``name`` (PNG unless the suffix says otherwise)."""
        import matplotlib.pyplot as plt

        dest = self.file(name)
        fig.savefig(dest, dpi=dpi)
        plt.close(fig)
        return dest

    def commit(self) -> Path:
        """Rename the temporary folder to ``out_dir`` (replacing an older run) and return it."""
        tmp = self.path
        old: Path | None = None
        if self.out_dir.exists():
            old = self.out_dir.with_name(f".{self.out_dir.name}.old-{os.getpid()}")
            if old.exists():
                shutil.rmtree(old)
            os.replace(self.out_dir, old)
        os.replace(tmp, self.out_dir)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        self._tmp = None
        self.committed = True
        return self.out_dir

    def discard(self) -> None:
        """Remove the temporary folder (the destination is left untouched)."""
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None

    def __enter__(self) -> RunOutput:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if exc_type is None:
            if not self.committed:
                self.commit()
        else:
            self.discard()
