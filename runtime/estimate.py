"""Cost of a run or a sweep, estimated before it starts (issue 13, item 4).

From the scenario's ``[integrator]`` table alone: control steps = duration x control_rate,
memory = recorded samples x :data:`SAMPLE_BYTES`, wall time = steps x the measured cost of
one control step (:data:`STEP_SECONDS`; for sweeps :data:`RUN_STEP_SECONDS` per run and step,
divided over the workers). A run whose estimate exceeds :data:`MAX_SECONDS` is refused
unless forced; memory is bounded by recording every k-th control instant
(``integrator.record_every``, :func:`record_every`) rather than refused.

Measured on the 2-core reference machine (fig5 at 200 s, 200,000 steps): 74 us per control
step with the C kernels, 83 us with NumPy (the scalar controller dominates), 1.6 KB of memory
per recorded sample; paper 001's DOP853 runs take <= 3 ms per control period; the batched
sweep ~300 ns per run and control step (docs/sweeps.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = ["MAX_SECONDS", "MEMORY_BUDGET", "Estimate", "estimate_run", "estimate_sweep",
           "record_every"]

#: Wall-clock seconds of one control step (scalar runs), by integrator kind; rounded up.
STEP_SECONDS = {"rk4": 1.0e-4, "solve_ivp": 3.0e-3}
#: Extra seconds per RK4 substep beyond the first.
SUBSTEP_SECONDS = 1.0e-5
#: Seconds per run and control step of a batched sweep chunk (C kernels; NumPy ~3x).
RUN_STEP_SECONDS = {"c": 4.0e-7, "numpy": 1.2e-6}
#: Bytes held per recorded sample (state, input, diagnostics, controller memory), rounded up.
SAMPLE_BYTES = 2048
#: Default memory budget of the recorded trajectory [bytes].
MEMORY_BUDGET = 1 << 30
#: Runs estimated longer than this are refused unless forced [s].
MAX_SECONDS = 3600.0


@dataclass(frozen=True)
class Estimate:
    """What a run or sweep will cost (before it starts)."""

    steps: float
    memory: float
    seconds: float
    runs: int = 1

    def line(self) -> str:
        """One line: steps, memory and time."""
        runs = f"{self.runs:,} runs x " if self.runs > 1 else ""
        return (f"{runs}{_count(self.steps)} control steps, ~{_bytes(self.memory)} memory, "
                f"~{_duration(self.seconds)} estimated")

    def refusal(self, force_flag: str = "--force") -> str | None:
        """The message refusing this run, or None if it is within :data:`MAX_SECONDS`."""
        if self.seconds <= MAX_SECONDS:
            return None
        return (f"{self.line()}; refusing a run over {_duration(MAX_SECONDS)} (shorten "
                f"integrator.duration or lower integrator.control_rate, or give {force_flag} "
                "to run it anyway)")


def _count(n: float) -> str:
    return f"{n:,.0f}" if n < 1e9 else f"{n:.3g}".replace("e+0", "e").replace("e+", "e")


def _bytes(b: float) -> str:
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if b >= size:
            return f"{b / size:.3g} {unit}"
    return f"{b:.0f} B"


def _duration(s: float) -> str:
    if not math.isfinite(s):
        return "forever"
    for unit, size in (("years", 3.15e7), ("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if s >= size:
            return f"{s / size:.3g} {unit}"
    return f"{s:.2g} s"


def _integrator(scenario: dict[str, Any]) -> tuple[float, float, int, str, int] | None:
    """(duration, rate, substeps, kind, record_every) if the table's values are numbers."""
    table = scenario.get("integrator")
    if not isinstance(table, dict):
        return None
    dur, rate = table.get("duration"), table.get("control_rate", 1000.0)
    sub, rec = table.get("substeps", 1), table.get("record_every", 1)
    method = table.get("method", "rk4")
    nums = (dur, rate, sub, rec)
    if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in nums):
        return None
    if not all(math.isfinite(v) and v > 0 for v in nums):
        return None  # the experiment's validation names the key
    return float(dur), float(rate), int(sub), ("rk4" if method == "rk4" else "solve_ivp"), \
        max(1, int(rec))


def estimate_run(scenario: dict[str, Any]) -> Estimate | None:
    """Steps, memory and time of one scenario run (None if its integrator is invalid)."""
    it = _integrator(scenario)
    if it is None:
        return None
    dur, rate, sub, kind, rec = it
    steps = dur * rate
    per = STEP_SECONDS[kind] + SUBSTEP_SECONDS * (sub - 1)
    return Estimate(steps, steps / rec * SAMPLE_BYTES, steps * per)


def estimate_sweep(scenario: dict[str, Any], runs: int, workers: int, chunk: int,
                   backend: str) -> Estimate | None:
    """Steps per run, memory of one chunk's batch, and wall time of a sweep."""
    it = _integrator(scenario)
    if it is None:
        return None
    dur, rate, sub, _kind, _rec = it
    steps = dur * rate
    per = RUN_STEP_SECONDS["numpy" if backend == "numpy" else "c"] * (1 + 0.25 * (sub - 1))
    # A chunk holds a few KB per member; the workers share the chunks.
    memory = min(chunk, runs) * 8192 * max(1, workers)
    return Estimate(steps, memory, runs * steps * per / max(1, min(workers, runs)), runs)


def record_every(estimate: Estimate, budget: float = MEMORY_BUDGET) -> int:
    """Keep every k-th control instant so the recorded trajectory fits ``budget`` bytes."""
    if estimate.memory <= budget:
        return 1
    return int(math.ceil(estimate.memory / budget))
