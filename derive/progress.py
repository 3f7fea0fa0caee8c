"""Progress of ``python -m derive``: one line on stderr as each stage of a model starts, one
with its time as it ends, and before a stage expected to be long, an estimate.

    derive: ur5: dynamics ... (expected about 40 s: its last run)
    derive: ur5: dynamics 38.2 s

A stage's expected time is the time it took the last time this model went through it (kept in
``timings.json`` of the derivation store, derive/derivation.py), else a rough figure scaled
from the nearest recorded model by its number of coordinates (the engine's cost grows about
with the cube of it); none is printed when nothing has been recorded yet.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

#: A stage is announced with its estimate when it is expected to take at least this long (s).
LONG = 5.0


def say(text: str) -> None:
    """``text`` and its newline on stderr in one write: stderr writes through, so ``print``'s two
    writes (text, then newline) from parallel model processes would interleave mid-line."""
    sys.stderr.write(text + "\n")
    sys.stderr.flush()


def _line(text: str) -> None:
    say(f"derive: {text}")


class Progress:
    """Stage lines of one model; ``record`` collects each stage's seconds (returned to the
    caller, which keeps them for the next run's estimates: :func:`remember`)."""

    def __init__(self, model: str, history: dict | None = None, size: int | None = None,
                 out: Callable[[str], None] = _line):
        self.model = model
        self.history = history or {}
        self.size = size
        self.record: dict[str, float] = {}
        self.out = out
        self._current: tuple[str, float] | None = None

    def begin(self, name: str, note: str = "") -> None:
        """Start stage ``name`` (ending the one before, if any): its line, with the estimate
        when it is expected to be long."""
        self.done()
        guess = expected(self.history, self.model, name, self.size)
        hint = f" (expected about {guess[0]:.0f} s: {guess[1]})" \
            if guess and guess[0] >= LONG else ""
        self.out(f"{self.model}: {name}{note} ...{hint}")
        self._current = (name, time.perf_counter())

    def done(self) -> None:
        """End the current stage: its line with its time (nothing when none runs)."""
        current, self._current = self._current, None
        if current is not None:
            took = time.perf_counter() - current[1]
            self.record[current[0]] = self.record.get(current[0], 0.0) + took
            self.out(f"{self.model}: {current[0]} {took:.1f} s")

    @contextmanager
    def stage(self, name: str, note: str = "") -> Iterator[None]:
        """``begin`` ... ``done`` around a block (no end line when the block raises)."""
        self.begin(name, note)
        yield
        self.done()


def expected(history: dict, model: str, stage: str, size: int | None
             ) -> tuple[float, str] | None:
    """(seconds, where the figure comes from) for ``stage`` of ``model``, or None."""
    own = history.get(model, {})
    if stage in own.get("stages", {}):
        return own["stages"][stage], "its last run"
    if size is None:
        return None
    known = [(abs(v.get("size", 0) - size), m, v) for m, v in sorted(history.items())
             if stage in v.get("stages", {}) and v.get("size")]
    if not known:
        return None
    _, ref, v = min(known)
    return v["stages"][stage] * (size / v["size"]) ** 3, \
        f"rough, from {ref} ({v['size']} coordinates) scaled to {size}"


def history_file(cache: Path) -> Path:
    return Path(cache) / "timings.json"


def load_history(cache: Path) -> dict:
    """The recorded stage times ({} when there are none or the file is unreadable)."""
    try:
        data = json.loads(history_file(cache).read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def remember(cache: Path, model: str, size: int | None, stages: dict[str, float]) -> None:
    """Record one model's stage times for the next run's estimates (best effort: a read-only
    or missing store only loses the estimate)."""
    if not stages:
        return
    data = load_history(cache)
    entry = data.get(model, {}) if isinstance(data.get(model), dict) else {}
    entry = {"size": size or entry.get("size"),
             "stages": {**entry.get("stages", {}), **{k: round(v, 2) for k, v in stages.items()}}}
    data[model] = entry
    path = history_file(cache)
    part = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        part.write_text(json.dumps(data, indent=1, sort_keys=True))
        os.replace(part, path)
    except OSError:
        part.unlink(missing_ok=True)
