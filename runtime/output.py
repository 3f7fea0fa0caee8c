"""Run output folders: ``trajectory.csv``, ``summary.json`` and figures, published atomically.

A run writes into a hidden temporary folder next to its destination and renames it into place
only at the end (:meth:`RunOutput.commit`), so a crash never leaves a half-written folder that
looks complete. Runs that stop early (singular decoupling matrix, integration failure) are
still written, with ``"completed": false`` and the events that stopped them.

Outputs never destroy what nhgen did not write (issue 13):

* every folder we write holds a marker file :data:`MARKER`; an existing non-empty folder
  without it (a user's folder, a file, the current folder) is refused with an
  :class:`OutputError` before anything is simulated (:func:`check_destination`);
* a complete result is replaced only by a complete one: a run that stopped early (Ctrl-C,
  singular decoupling matrix, ...) goes beside it, into ``<name>.partial/``
  (:func:`partial_dir`); with no complete result there, it goes to ``<name>/`` itself;
* temporary and half-swapped folders left by a killed run (``.<name>.tmp-<pid>-*``,
  ``.<name>.old-<pid>``) are cleaned, or the old result restored, by the next run;
* a symlink given as the destination is followed (the result goes where it points, the link
  stays); a dangling one is refused up front; a folder ``<name>.partial/`` that is not ours
  is refused up front (:func:`check_run_destination`), never written into;
* two writers of one destination are serialised: the second is refused in one line while
  the first holds :func:`claim` (an ``flock`` on ``.<name>.lock`` beside it, removed after);
* a write that fails (disk full, read-only) discards the temporary folder: the earlier
  result stays as it was (:class:`OutputError` is raised by :meth:`RunOutput.commit`).

Example::

    with RunOutput(Path("out/paper000/fig5")) as out:
        out.write_trajectory(["t", "x"], data)
        out.write_summary({"completed": True, "metrics": {...}, "events": []})
        out.save_figure(fig, "path.png")
    # folder renamed into place here; on an exception the temporary folder is removed
"""

from __future__ import annotations

import contextlib
import errno
import json
import math
import os
import re
import shutil
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from runtime.config import ScenarioError

try:
    import fcntl
except ImportError:  # not POSIX (Windows): outputs are not locked there
    fcntl = None

__all__ = ["MARKER", "OutputError", "RunOutput", "check_destination", "check_run_destination",
           "claim", "is_ours", "partial_dir", "safe_name", "to_jsonable", "write_csv",
           "write_error", "write_marker"]

#: File that marks a folder as written by nhgen (a run, a sweep); JSON ``{"tool": "nhgen"}``.
MARKER = ".nhgen-output"
#: Files a run folder written before the marker existed may hold (still recognised as ours).
_LEGACY_SUFFIXES = (".csv", ".json", ".png", ".gif")


class OutputError(ScenarioError):
    """An output location that cannot be used (exit 2, nothing written): one line."""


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


def write_marker(folder: Path, kind: str) -> None:
    """Mark ``folder`` as an nhgen output of ``kind`` ("run", "sweep")."""
    (Path(folder) / MARKER).write_text(json.dumps({"tool": "nhgen", "kind": kind}) + "\n")


def is_ours(folder: Path) -> bool:
    """True if ``folder`` was written by nhgen: it holds :data:`MARKER`, or (a run written
    before the marker existed) only CSV/JSON/PNG/GIF files with a ``summary.json`` that has
    ``"completed"``."""
    folder = Path(folder)
    if (folder / MARKER).is_file():
        return True
    try:
        entries = list(folder.iterdir())
        summary = json.loads((folder / "summary.json").read_text())
    except (OSError, ValueError):
        return False
    return (isinstance(summary, dict) and "completed" in summary
            and all(p.is_file() and p.suffix in _LEGACY_SUFFIXES for p in entries))


def _listing(folder: Path, most: int = 3) -> str:
    names = sorted(p.name + ("/" if p.is_dir() else "") for p in folder.iterdir())
    more = f", ... ({len(names)} entries)" if len(names) > most else ""
    return ", ".join(names[:most]) + more


def check_destination(out_dir: str | Path, what: str = "--out") -> Path:
    """Check that a run may write ``out_dir``; return it resolved (absolute).

    Allowed: a folder that does not exist yet, an empty one, or an earlier nhgen output
    (:func:`is_ours`), whose nearest existing ancestor is a writable folder.

    Parameters
    ----------
    out_dir : str or Path
    what : str
        How the message names the location (``--out`` or ``output folder``).

    Raises
    ------
    OutputError
        One line naming the location: an empty path, the current folder or one of its
        parents, a file, a folder of someone else's files, or a place we cannot write.
    """
    text = str(out_dir)
    label = f"{what} {json.dumps(text) if not text or text.strip() != text else text}"
    if not text.strip():
        raise OutputError(f"{label}: empty path; give a folder such as out/run")
    given = Path(text).expanduser()
    if given.is_symlink() and not given.exists():
        raise OutputError(f"{label}: is a dangling symlink (to {os.readlink(given)}); remove "
                          "it or give another folder")
    dest = given.resolve()
    cwd = Path.cwd().resolve()
    if dest == cwd or dest in cwd.parents:
        raise OutputError(f"{label}: is the current folder or one of its parents; give a "
                          "new folder (or an earlier run's) such as out/run")
    if dest.exists() and not dest.is_dir():
        raise OutputError(f"{label}: is a file, not a folder; give a folder path")
    if dest.is_dir() and not is_ours(dest) and any(dest.iterdir()):
        raise OutputError(f"{label}: folder exists and is not an nhgen output (it holds "
                          f"{_listing(dest)}); give a new folder or an earlier run's")
    probe_writable(dest.parent, label)
    return dest


def check_run_destination(out_dir: str | Path, what: str = "--out") -> Path:
    """:func:`check_destination` of a run's folder and of its ``<name>.partial`` sibling (where
    an interrupted run goes): a user's folder of that name is refused up front."""
    dest = check_destination(out_dir, what)
    part = partial_dir(dest)
    usable = part.is_dir() and (is_ours(part) or not any(part.iterdir()))
    if part.is_symlink() or (part.exists() and not usable):
        raise OutputError(f"{what} {out_dir}: {part.name} beside it is not an nhgen output; "
                          "an interrupted run is written there, so move it away or give "
                          "another folder")
    return dest


@contextlib.contextmanager
def claim(dest: str | Path, what: str = "--out") -> Iterator[Path]:
    """Hold the write lock of output ``dest`` (resolved) for the duration; a second writer is
    refused at once with an :class:`OutputError` naming the holder's pid. The lock file
    ``.<name>.lock`` beside ``dest`` exists only while it is held."""
    dest = Path(dest).expanduser().resolve()
    if fcntl is None:
        yield dest
        return
    dest.parent.mkdir(parents=True, exist_ok=True)
    lock = dest.with_name(f".{dest.name}.lock")
    while True:
        fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            os.close(fd)
            if exc.errno not in (errno.EAGAIN, errno.EACCES):
                raise
            raise OutputError(f"{what} {dest}: another nhgen run (pid {holder}) is writing "
                              "it; wait for it to finish or give another folder") from None
        try:
            same = os.fstat(fd).st_ino == os.stat(lock).st_ino
        except FileNotFoundError:
            same = False
        if same:  # not a file its last holder unlinked while we waited to lock it
            break
        os.close(fd)
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield dest
    finally:
        with contextlib.suppress(OSError):
            os.unlink(lock)
        os.close(fd)


def write_error(exc: OSError, where: str | Path) -> OutputError:
    """The one line of a write that failed (disk full, read-only, permission)."""
    why = exc.strerror or type(exc).__name__
    return OutputError(f"cannot write in {where} ({why}); nothing was written and an earlier "
                       "result there, if any, is unchanged")


def probe_writable(folder: Path, label: str) -> None:
    """OutputError unless a folder can be made in ``folder`` or in its nearest existing
    ancestor (checked before any work starts, not after it)."""
    base = Path(folder)
    while not base.exists():
        base = base.parent
    if not base.is_dir():
        raise OutputError(f"{label}: {base} is a file, not a folder")
    try:
        tempfile.TemporaryDirectory(prefix=".nhgen-probe-", dir=base).cleanup()
    except OSError as exc:
        raise OutputError(f"{label}: cannot write in {base} ({exc.strerror})") from None


def partial_dir(out_dir: Path) -> Path:
    """Where an interrupted run's result goes: ``<out_dir>.partial`` beside the complete one."""
    out_dir = Path(out_dir)
    return out_dir.with_name(out_dir.name + ".partial")


def safe_name(name: str, what: str = "--name") -> str:
    """A user-given name of an output below a root: relative, no ``..``, not empty.

    Raises
    ------
    OutputError
        If the name could escape the output root.
    """
    parts = Path(name).parts
    steps = name.split("/")
    if (not name.strip() or Path(name).is_absolute() or ".." in parts
            or any(p.startswith("~") for p in parts) or "\\" in name
            or any(step in ("", ".") for step in steps)):
        raise OutputError(f"{what} {json.dumps(name)}: must be a plain relative name (no '.', "
                          "'..' or empty part, not absolute) so the output stays in its own "
                          "folder under --out")
    return Path(name).as_posix()


def _complete(folder: Path) -> bool:
    """True if ``folder`` holds a result whose ``summary.json`` says ``"completed": true``."""
    try:
        return json.loads((Path(folder) / "summary.json").read_text()).get("completed") is True
    except (OSError, ValueError, AttributeError):
        return False


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True
    return pid > 0


def _clean_stale(dest: Path) -> None:
    """Remove the temporary folders a killed run left next to ``dest``; restore ``dest``
    from ``.<name>.old-<pid>`` if a run died between its two renames."""
    if not dest.parent.is_dir():
        return
    pat = re.compile(rf"^\.{re.escape(dest.name)}\.(tmp|old)-(\d+)(-.*)?$")
    for p in dest.parent.iterdir():
        m = pat.match(p.name)
        if m is None or not p.is_dir() or _alive(int(m.group(2))):
            continue
        if not (p / MARKER).is_file() and any(p.iterdir()):
            continue  # not ours: leave it
        if m.group(1) == "old" and not dest.exists():
            os.replace(p, dest)
        else:
            shutil.rmtree(p, ignore_errors=True)


class RunOutput:
    """A run's output folder, written into a temporary sibling and renamed at the end.

    Parameters
    ----------
    out_dir : Path
        The final folder (e.g. ``out/paper000/fig5``). An existing folder of that name is
        replaced when the new one is committed, never before, and only if it is an earlier
        nhgen output (or empty): :func:`check_destination`.

    Notes
    -----
    Used as a context manager, a normal exit commits and an exception discards the
    temporary folder (nothing is left at ``out_dir`` from this run). A summary with
    ``"completed": false`` is committed to :func:`partial_dir` instead when ``out_dir``
    holds a complete result, which is left as it was.
    """

    def __init__(self, out_dir: str | Path):
        given = Path(out_dir).expanduser()
        # a symlink is followed: the result goes where it points and the link stays
        self.out_dir = given.resolve() if given.is_symlink() and given.exists() else given
        self._tmp: Path | None = None
        self.committed = False
        self.incomplete = False
        self._summary: dict[str, Any] | None = None  # as last written

    @property
    def destination(self) -> Path:
        """Where :meth:`commit` puts the folder: ``out_dir``, or beside it for an incomplete
        result when ``out_dir`` holds a complete one."""
        if self.incomplete and _complete(self.out_dir):
            return partial_dir(self.out_dir)
        return self.out_dir

    @property
    def path(self) -> Path:
        """The temporary folder files are written into (created on first use)."""
        if self._tmp is None:
            check_run_destination(self.out_dir, "output folder")
            _clean_stale(self.out_dir)
            _clean_stale(partial_dir(self.out_dir))
            self.out_dir.parent.mkdir(parents=True, exist_ok=True)
            self._tmp = Path(tempfile.mkdtemp(prefix=f".{self.out_dir.name}.tmp-{os.getpid()}-",
                                              dir=self.out_dir.parent))
            umask = os.umask(0)
            os.umask(umask)
            self._tmp.chmod(0o777 & ~umask)  # as mkdir would: mkdtemp's 0700 stays on rename
            write_marker(self._tmp, "run")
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

    def write_summary(self, summary: dict[str, Any], name: str = "summary.json") -> Path:
        """Write ``summary.json``; it must contain ``"completed"`` (bool).

        ``"completed": false`` makes this an incomplete result; its ``"out_dir"`` (if
        present) is set to :attr:`destination`, where :meth:`commit` will put it.
        """
        if "completed" not in summary:
            raise ValueError("summary must contain 'completed'")
        self.incomplete = not summary["completed"]
        self._summary = summary
        if "out_dir" in summary:
            summary["out_dir"] = str(self.destination)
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
        """Rename the temporary folder into place (replacing an earlier run) and return it.

        On any failure the temporary folder is removed and the earlier result is left (or put
        back) where it was; an OSError (disk full, read-only) becomes one OutputError line.
        """
        tmp = self.path
        dest = self.destination
        old: Path | None = None
        try:
            check_destination(dest, "output folder")
            if dest.exists():
                old = dest.with_name(f".{dest.name}.old-{os.getpid()}")
                if old.exists():
                    shutil.rmtree(old)
                os.replace(dest, old)
            os.replace(tmp, dest)
        except BaseException as exc:
            if old is not None and old.exists() and not dest.exists():
                os.replace(old, dest)
            self.discard()
            if isinstance(exc, OSError):
                raise write_error(exc, dest.parent) from None
            raise
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        self._tmp = None
        self.committed = True
        return dest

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
        elif isinstance(exc, KeyboardInterrupt) and self._summary is not None \
                and not self.committed:
            # Ctrl-C while figures were drawn: what is written is kept, marked incomplete
            # (beside an earlier complete result, as an interrupted run); the caller learns
            # where from the exception's ``out_dir``
            summary = dict(self._summary, completed=False)
            summary["events"] = [*summary.get("events", []), {
                "type": "interrupted", "message": "interrupted by the user (Ctrl-C) while "
                "the output was written: figures may be missing"}]
            self.write_summary(summary)
            exc.out_dir = self.commit()  # type: ignore[union-attr]
        else:
            self.discard()
            if isinstance(exc, OSError):  # disk full, read-only: one line, nothing left
                raise write_error(exc, self.out_dir.parent) from None
