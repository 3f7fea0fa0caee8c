"""Cost of a run or a sweep, estimated before it starts (issue 13, item 4).

From the scenario's ``[integrator]`` table alone: control steps = duration x control_rate,
memory = recorded samples x :data:`SAMPLE_BYTES`, wall time = steps x the measured cost of
one control step (:data:`STEP_SECONDS`; for sweeps :data:`RUN_STEP_SECONDS` per run and step,
divided over the workers). A run whose estimate exceeds :data:`MAX_SECONDS` is refused
unless forced; memory is bounded by recording every k-th control instant
(``integrator.record_every``, :func:`record_every`) rather than refused.

A run's time is calibrated where the experiment can be probed (:func:`calibrate`, path
following): two short timed runs of the scenario itself on the backend it will use (~0.2 s in
all) give the fixed cost and the cost per control step on this machine, now; the estimate is
their extrapolation to the whole horizon. On a loaded machine (load average above the core
count) it is stated as a range, the probe's figure divided and multiplied by the square root
of the load ratio (the probe ran under the same load, which may change while the run goes).
Refusals (:meth:`Estimate.refusal`) use the reference machine's costs below: conservative,
and known before anything runs.

Measured on the 2-core reference machine (fig5 at 200 s, 200,000 steps): 74 us per control
step with the C kernels, 83 us with NumPy (the scalar controller dominates), 1.6 KB of memory
per recorded sample; paper 001's DOP853 runs take <= 3 ms per control period; the batched
sweep, through the compiled stepper, 150-200 ns of CPU per run and control step (fig9's
basin, 20 s at 1 kHz; :data:`RUN_STEP_SECONDS` keeps 400 ns, conservative, docs/sweeps.md).
"""

from __future__ import annotations

import copy
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

__all__ = ["MAX_SECONDS", "MEMORY_BUDGET", "Estimate", "calibrate", "calibrate_sweep",
           "chunk_rounds", "estimate_run", "estimate_sweep", "load_ratio", "ordinal",
           "parallel", "record_every", "size_text", "startup_seconds"]

#: Wall-clock seconds of one control step (scalar runs), by integrator kind; rounded up.
STEP_SECONDS = {"rk4": 1.0e-4, "solve_ivp": 3.0e-3}
#: Extra seconds per RK4 substep beyond the first.
SUBSTEP_SECONDS = 1.0e-5
#: Seconds per run and control step of a batched sweep chunk (C kernels; NumPy ~3x).
RUN_STEP_SECONDS = {"c": 4.0e-7, "numpy": 1.2e-6}
#: Seconds per run of a sweep besides its steps: its scenario built and checked (~1.2 ms
#: idle) and its row written, on the reference machine under its usual load (5 agents on 2
#: cores, load average 5-10): a basin chunk of 1,000 runs (1,200 steps) took 2.9-3.0 s in
#: one process at a load of 4.6; whole sweeps through the CLI 2.8 ms (10,000 runs in 36 s at
#: a load of 9.6) to 5.1 ms a run (51 s at 10.5); rounded up from the steps' share. So a
#: 10^6-run basin sweep on one worker's core is estimated 66 min before anything runs (the
#: issue's 67 min, refused over an hour), 33 min on two idle cores.
RUN_SECONDS = 3.5e-3
#: Seconds to start a local cluster and to close it, and per worker process (each imports
#: NumPy, the runtime and the kernels before its first chunk): measured on the reference
#: machine under load, 4.3 s to start 2 worker processes and 7.2 s for 4, 1.6 s for their
#: first chunk, 0.6-2.2 s to close; on an idle machine a whole 1,200-run sweep on 2 workers
#: took 3.0 s, so these sit between the two (within 2x of either); worker threads share this
#: process's imports.
CLUSTER_SECONDS = 1.5
WORKER_SECONDS = {"processes": 1.0, "threads": 0.3}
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
    #: (low, high) seconds when the machine is loaded (:func:`calibrate`), else None
    spread: tuple[float, float] | None = None
    #: "probed" when the seconds come from timed probes on this machine
    basis: str = "reference machine"

    def line(self) -> str:
        """One line: steps, memory and time."""
        runs = f"{self.runs:,} runs x " if self.runs > 1 else ""
        when = (f"{_duration(self.spread[0])} to {_duration(self.spread[1])} estimated "
                "(machine loaded)" if self.spread else f"~{_duration(self.seconds)} estimated")
        return (f"{runs}{_count(self.steps)} control steps, ~{size_text(self.memory)} memory, "
                f"{when}")

    def refusal(self, force_flag: str = "--force") -> str | None:
        """The message refusing this run, or None if it is within :data:`MAX_SECONDS`."""
        if self.seconds <= MAX_SECONDS:
            return None
        return (f"{self.line()}; refusing a run over {_duration(MAX_SECONDS)} (shorten "
                f"integrator.duration or lower integrator.control_rate, or give {force_flag} "
                "to run it anyway)")


def _count(n: float) -> str:
    return f"{n:,.0f}" if n < 1e9 else f"{n:.3g}".replace("e+0", "e").replace("e+", "e")


def size_text(b: float) -> str:
    """A byte count as text: ``32.8 kB``, ``1.07 GB``."""
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if b >= size:
            return f"{b / size:.3g} {unit}"
    return f"{b:.0f} B"


def ordinal(k: int) -> str:
    """``1st``, ``2nd``, ``3rd``, ``4th``, ..., ``11th``, ``21st``."""
    suffix = "th" if k % 100 in (11, 12, 13) else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"{k}{suffix}"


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


def startup_seconds(workers: int, processes: bool = True, local: bool = True) -> float:
    """Seconds a sweep spends starting and closing its cluster (:data:`CLUSTER_SECONDS`,
    :data:`WORKER_SECONDS` per worker; a given scheduler's workers are running already)."""
    if not local:
        return WORKER_SECONDS["threads"]
    return CLUSTER_SECONDS + workers * WORKER_SECONDS["processes" if processes else "threads"]


def parallel(workers: int, runs: int, chunk: int, local: bool = True) -> int:
    """Chunks computed at once: no more than the workers, the chunks, or -- for a local
    cluster's workers, which share this machine -- its idle cores (the cores less the load
    average: on a loaded machine a second worker shares the cores the first has, measured:
    4,000 runs took 15.1 s on one worker and 16.7 s on two at a load of 10 on 2 cores)."""
    chunks = max(1, math.ceil(runs / max(1, chunk)))
    par = min(workers, chunks)
    if local:
        cores = os.cpu_count() or 1
        par = min(par, max(1, round(cores - load_ratio() * cores)))
    return max(1, par)


def chunk_rounds(runs: int, workers: int, chunk: int, local: bool = True) -> float:
    """Chunk times a sweep's wall time holds: its chunks in rounds of :func:`parallel`, the
    last round's partly full (4 chunks of 1000 runs on 2 workers: 2 rounds, not 1.6 as runs
    over workers would say)."""
    full, rest = divmod(runs, max(1, chunk))
    par = parallel(workers, runs, chunk, local)
    rounds, left = divmod(full, par)
    if left or rest:  # the last round: its chunks side by side, the longest full
        rounds += 1 if left else rest / max(1, chunk)
    return float(max(rounds, 1e-9))


def estimate_sweep(scenario: dict[str, Any], runs: int, workers: int, chunk: int,
                   backend: str, processes: bool = True, local: bool = True) -> Estimate | None:
    """Steps per run, memory of one chunk's batch, and wall time of a sweep on the reference
    machine's costs: the cluster's start-up (:func:`startup_seconds`) and its chunks' rounds
    (:func:`chunk_rounds`) times a chunk's runs x each run's fixed cost (:data:`RUN_SECONDS`)
    and steps (:data:`RUN_STEP_SECONDS`)."""
    it = _integrator(scenario)
    if it is None or chunk < 1 or runs < 1:
        return None
    dur, rate, sub, _kind, _rec = it
    steps = dur * rate
    per = RUN_STEP_SECONDS["numpy" if backend == "numpy" else "c"] * (1 + 0.25 * (sub - 1))
    # A chunk holds a few KB per member; the workers share the chunks.
    memory = min(chunk, runs) * 8192 * max(1, workers)
    per_run = RUN_SECONDS + steps * per
    return Estimate(steps, memory, startup_seconds(workers, processes, local)
                    + chunk_rounds(runs, workers, chunk, local) * chunk * per_run,
                    runs)


def calibrate_sweep(estimate: Estimate, probe: Callable[[int], tuple[float, int]],
                    runs: int, workers: int, chunk: int, processes: bool = True,
                    local: bool = True, budget: float = 1.0) -> Estimate:
    """``estimate`` with its seconds measured on this machine: ``probe(steps)`` simulates a
    sample of the sweep's own runs (their scenarios built and checked, as a chunk does) over
    ``steps`` control steps on one core and returns (seconds, runs simulated); timed over P1
    and over P2 steps (sized to take about ``budget`` s), a run costs fixed + n slope with
    slope = (t2 - t1) / (P2 - P1) per run; the sweep, its start-up
    (:func:`startup_seconds`) plus its chunks' rounds (:func:`chunk_rounds`) times a chunk's
    runs x that. A probe that fails leaves the estimate as it was (the sweep itself
    reports the error)."""
    n = max(1, int(round(estimate.steps)))
    try:
        probe(1)  # loads the kernels and warms the caches: not counted
        p1 = min(n, 20)
        t1, m = probe(p1)
        if p1 >= n:
            per_run = t1 / m
        else:
            p2 = int(min(n, max(4 * p1, p1 * budget / max(t1, 1e-6))))
            t2, m2 = probe(p2)
            slope = max(t2 / m2 - t1 / m, 0.0) / (p2 - p1)
            per_run = max(t1 / m - slope * p1, 0.0) + slope * n
    except Exception:  # noqa: BLE001 - the sweep itself reports a bad scenario in one line
        return estimate
    seconds = startup_seconds(workers, processes, local) + chunk_rounds(
        runs, workers, chunk, local) * chunk * per_run
    ratio = load_ratio()
    spread = (seconds / math.sqrt(ratio), seconds * math.sqrt(ratio)) if ratio > 1.2 else None
    return replace(estimate, seconds=seconds, spread=spread, basis="probed")


def record_every(estimate: Estimate, budget: float = MEMORY_BUDGET) -> int:
    """Keep every k-th control instant so the recorded trajectory fits ``budget`` bytes."""
    if estimate.memory <= budget:
        return 1
    return int(math.ceil(estimate.memory / budget))


def load_ratio() -> float:
    """One-minute load average over the core count (0 where the platform has none)."""
    try:
        return os.getloadavg()[0] / max(1, os.cpu_count() or 1)
    except (AttributeError, OSError):
        return 0.0


def _shortened(scenario: dict[str, Any], steps: int, rate: float) -> dict[str, Any]:
    sc = copy.deepcopy(scenario)
    sc["integrator"]["duration"] = steps / rate
    return sc


def calibrate(estimate: Estimate, scenario: dict[str, Any],
              probe: Callable[[dict[str, Any]], Any], budget: float = 0.2) -> Estimate:
    """``estimate`` with its seconds measured on this machine: ``probe(scenario)`` (the
    experiment's simulation, nothing written) timed, after one untimed step that loads the
    kernels, over a short horizon of P1 control steps
    and over one of P2 steps sized to take about ``budget`` seconds; the estimate is
    fixed + n (t2 - t1) / (P2 - P1) with fixed = t1 - P1 (t2 - t1) / (P2 - P1), or the probe
    itself when it covered the whole run; a run extrapolated under ``budget`` is timed whole
    (milliseconds of C: the fixed costs and the load's noise would dominate a fit). A probe
    that fails (bad input) leaves the estimate as it was: the run reports the error itself."""
    it = _integrator(scenario)
    if it is None:
        return estimate
    dur, rate, _sub, _kind, _rec = it
    n = int(round(dur * rate))

    def timed(steps: int) -> float:
        t0 = time.perf_counter()
        probe(_shortened(scenario, steps, rate))
        return time.perf_counter() - t0

    try:
        timed(1)  # loads the kernels and warms the caches: not counted
        p1 = max(1, min(n, 50))
        t1 = timed(p1)
        if p1 >= n:
            seconds = t1
        else:
            p2 = int(min(n, max(4 * p1, p1 * budget / max(t1, 1e-6))))
            t2 = timed(p2)
            if p2 >= n:
                seconds = t2
            else:
                slope = max(t2 - t1, 0.0) / (p2 - p1)
                seconds = max(t1 - slope * p1, 0.0) + slope * n
                if seconds < budget:  # a run this short: the probe is the run itself
                    seconds = timed(n)
    except Exception:  # noqa: BLE001 - the run itself reports a bad scenario in one line
        return estimate
    ratio = load_ratio()
    spread = (seconds / math.sqrt(ratio), seconds * math.sqrt(ratio)) if ratio > 1.2 else None
    return replace(estimate, seconds=seconds, spread=spread, basis="probed")
