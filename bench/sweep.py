"""Sweep throughput for ``make bench``: a basin sweep's wall time (issue 20's 15 s target)."""

from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from runtime.config import load_scenario
from runtime.sweep.runner import run_sweep
from runtime.sweep.spec import SweepSpec


def sweep_throughput(n_runs: int = 10_000, duration: float = 20.0,
                     control_rate: float = 1000.0, chunk: int = 2500, workers: int = 2,
                     processes: bool = True, backend: str = "auto",
                     out_dir: str | Path | None = None,
                     stall_timeout: float = 1800.0) -> dict[str, Any]:
    """Wall time of a basin sweep, for the bench (issues 6 and 20: 10,000 runs of 20 s at
    1 kHz on 2 workers, each chunk one batch through the compiled path-following stepper).

    The fig9 scenario (generator + modified output, CW circle, 0.1 m/s) over a square grid
    of starts x0, y0 in [-2, 2] m. Returns ``runs``, ``wall_time`` [s], ``runs_per_second``,
    the wall time of 10,000 runs at that rate, the kernels used and the outcome counts.
    """
    root = Path(__file__).resolve().parent.parent
    sc = load_scenario(root / "scenarios" / "paper000" / "fig9.toml")
    side = max(1, int(round(math.sqrt(n_runs))))
    spec = SweepSpec(sc, [("x0", list(np.linspace(-2.0, 2.0, side))),
                          ("y0", list(np.linspace(-2.0, 2.0, max(1, n_runs // side))))],
                     None, chunk, duration=duration, control_rate=control_rate,
                     backend=backend)
    import pyarrow.parquet as pq

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        summary = run_sweep(spec, Path(out_dir or tmp), "throughput", progress=False,
                            workers=workers, processes=processes, figures=False,
                            stall_timeout=stall_timeout)  # a loaded machine is slow, not stalled
        wall = time.perf_counter() - t0
        used = sorted(set(pq.read_table(summary["table"], columns=["backend"])
                          ["backend"].to_pylist()))
    return {"runs": spec.n_runs, "duration": duration, "control_rate": control_rate,
            "chunk": chunk, "workers": workers, "processes": processes,
            "backend": ",".join(used), "wall_time": wall, "runs_per_second": spec.n_runs / wall,
            "target_s": 15.0, "outcomes": summary["controllers"]["scenario"]["outcomes"]}
