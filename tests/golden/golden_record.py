"""Record the golden results of paper 000 (issue 20, item 3): every scenario on both backends
and the outcomes of ``scenarios/paper000/sweep_basin.toml``.

Recorded once from commit 04167d0 (the controller as one NumPy array law, before the law was
generated) with::

    .venv/bin/python tests/golden/golden_record.py            # the scenarios (~1 min)
    .venv/bin/python tests/golden/golden_record.py --sweep    # also the 23,064-run sweep (~1 min)

What is kept, compact enough to commit (``tests/golden/paper000/``):

* ``<scenario>-<backend>.npz``: the trajectory columns' names, every ``SAMPLE_EVERY``-th row
  and the last at full precision, and per column the sum, the sum of absolute values, the
  minimum and the maximum over *all* rows (a change anywhere in a column moves them);
* ``<scenario>-<backend>.json``: the summary without the wall times (events and metrics);
* ``sweep_basin.npz``: per run (in run order) the outcome, direction and event type as
  indices, and the convergence time, event time, final time, peak torque, final errors and
  temporary-path count.

tests/golden/test_golden.py compares the current code against them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

OUT = Path(__file__).resolve().parent / "paper000"
SCENARIOS = ("fig4", "fig5", "fig8", "fig9", "fig10", "fig11")
BACKENDS = ("numpy", "c")
SAMPLE_EVERY = 100
#: The sweep of the README and the issue-12 closing note.
SWEEP_VARY = (("x0", (-3.0, 3.0, 31)), ("y0", (-3.0, 3.0, 31)), ("heading", (0.0, 315.0, 8)))
SWEEP_CONTROLLERS = ("baseline", "generator", "generator+modified")
SWEEP_CHUNK = 256
#: Categorical sweep columns, stored as indices into these tuples.
CATEGORIES = {
    "outcome": ("converged", "singular_phi", "wrong_direction", "not_converged", "diverged"),
    "direction": (None, "along", "against"),
    "event_type": (None, "singular_phi", "diverged", "integration_failure"),
}
NUMBERS = ("convergence_time", "event_time", "t_final", "peak_torque", "final_distance_error",
           "final_speed_error", "temporary_paths")


def column_stats(data: np.ndarray) -> np.ndarray:
    """(4, columns): sum, sum of |.|, min and max of every column (nan-aware)."""
    return np.stack([np.nansum(data, axis=0), np.nansum(np.abs(data), axis=0),
                     np.nanmin(data, axis=0), np.nanmax(data, axis=0)])


def sampled_rows(n: int) -> np.ndarray:
    rows = np.arange(0, n, SAMPLE_EVERY)
    return np.r_[rows, n - 1] if n and rows[-1] != n - 1 else rows


def clean_summary(summary: dict) -> dict:
    """The summary without what varies between runs of the same code (wall times, paths)."""
    s = json.loads(json.dumps(summary, default=float))
    for k in ("wall_time", "total_wall_time"):
        s["metrics"].pop(k, None)
    s.pop("out_dir", None)
    return s


def record_scenario(name: str, backend: str) -> None:
    from runtime.config import load_scenario
    from runtime.path_following.run import execute

    r = execute(load_scenario(ROOT / "scenarios" / "paper000" / f"{name}.toml"), backend)
    rows = sampled_rows(len(r.data))
    np.savez_compressed(OUT / f"{name}-{backend}.npz", columns=np.array(r.columns),
                        rows=rows, sample=r.data[rows], stats=column_stats(r.data),
                        n=len(r.data))
    (OUT / f"{name}-{backend}.json").write_text(
        json.dumps(clean_summary(r.summary), indent=1, sort_keys=True) + "\n")
    print(f"{name} {backend}: {len(r.data)} rows, wall {r.summary['metrics']['wall_time']:.2f} s")


def sweep_values() -> list[tuple[str, list[float]]]:
    return [(n, [float(v) for v in np.linspace(a, b, k)]) for n, (a, b, k) in SWEEP_VARY]


def sweep_table(backend: str = "c", runs: list[int] | None = None) -> dict[str, np.ndarray]:
    """The sweep's per-run columns (all runs, or the runs ``runs``), on ``backend``, as the
    sweep's own chunk function computes them, in this process."""
    from runtime.config import load_scenario
    from runtime.sweep.runner import run_chunk

    sc = load_scenario(ROOT / "scenarios" / "paper000" / "sweep_basin.toml")
    vary = sweep_values()
    n_runs = len(SWEEP_CONTROLLERS) * int(np.prod([len(v) for _, v in vary]))
    cols: dict[str, list] = {}
    if runs is None:
        for i in range(-(-n_runs // SWEEP_CHUNK)):
            part = run_chunk(sc, vary, list(SWEEP_CONTROLLERS), SWEEP_CHUNK, i, backend)
            for k, v in part.items():
                cols.setdefault(k, []).extend(v)
    else:
        from runtime.batch import simulate_batch
        from runtime.experiments.path_following import build
        from runtime.sweep.spec import SweepSpec, apply_values
        from runtime.sweep.tables import chunk_columns

        spec = SweepSpec.of_task(sc, vary, list(SWEEP_CONTROLLERS), SWEEP_CHUNK, backend)
        vals = [spec.values(r) for r in runs]
        res = simulate_batch([build(apply_values(sc, v), backend) for v in vals])
        cols = chunk_columns(0, list(runs), vals, res.members, [n for n, _ in vary], backend)
    out = {"run": np.array(cols["run"])}
    for k, cats in CATEGORIES.items():
        out[k] = np.array([cats.index(v) for v in cols[k]], dtype=np.int8)
    for k in NUMBERS:
        out[k] = np.array([np.nan if v is None else v for v in cols[k]], dtype=float)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sweep", action="store_true", help="also record the sweep")
    ap.add_argument("--only-sweep", action="store_true")
    a = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if not a.only_sweep:
        for name in SCENARIOS:
            for backend in BACKENDS:
                record_scenario(name, backend)
    if a.sweep or a.only_sweep:
        t = sweep_table("c")
        np.savez_compressed(OUT / "sweep_basin.npz", **t)
        counts = np.bincount(t["outcome"], minlength=5)
        print("sweep:", dict(zip(CATEGORIES["outcome"], counts.tolist(), strict=True)))


if __name__ == "__main__":
    main()
