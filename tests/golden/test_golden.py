"""Paper 000 equals its golden results (issue 20, item 3): every scenario on both backends
and the outcomes of sweep_basin.toml, against what the controller gave before the law was
generated (commit 04167d0, recorded by tests/golden/golden_record.py).

Trajectories: every sampled row, and each column's sum, sum of |.|, min and max over all rows,
within 1e-12 of the column's peak |value|, at least 1 (the rule of
tests/ckernels/test_c_scenarios.py; the floor for columns of rounding noise, such as the
constraint residual). Summaries: the same events (type,
time, family, factor, reason) with their numbers within 1e-9 relative, and the metrics within
1e-12 of their magnitude (at least 1). Sweep: every run's outcome, direction and event type
identical, its times, errors and peak torque within 1e-9.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from golden_record import (
    CATEGORIES,
    NUMBERS,
    OUT,
    ROOT,
    SCENARIOS,
    clean_summary,
    column_stats,
    sampled_rows,
    sweep_table,
)

from runtime.config import load_scenario
from runtime.path_following.run import execute


def _close(a, b, rel: float, path: str = "") -> None:
    """Nested JSON values equal, floats within ``rel`` of max(1, |b|)."""
    if isinstance(b, dict):
        assert isinstance(a, dict) and sorted(a) == sorted(b), (path, sorted(a), sorted(b))
        for k in b:
            _close(a[k], b[k], rel, f"{path}.{k}")
    elif isinstance(b, list):
        assert isinstance(a, list) and len(a) == len(b), (path, a, b)
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _close(x, y, rel, f"{path}[{i}]")
    elif isinstance(b, float) and not isinstance(a, bool):
        assert isinstance(a, int | float), (path, a, b)
        if math.isnan(b):
            assert math.isnan(a), (path, a, b)
        else:
            assert abs(a - b) <= rel * max(1.0, abs(b)), (path, a, b)
    else:
        assert a == b, (path, a, b)


def compare_run(name: str, backend: str) -> None:
    r = execute(load_scenario(ROOT / "scenarios" / "paper000" / f"{name}.toml"), backend)
    assert getattr(r.setup.K, "BACKEND", "numpy") == backend
    g = np.load(OUT / f"{name}-{backend}.npz")
    assert list(g["columns"]) == r.columns
    assert len(r.data) == int(g["n"])
    stats = g["stats"]
    peak = np.maximum(np.maximum(np.abs(stats[2]), np.abs(stats[3])), 1.0)
    rows = sampled_rows(len(r.data))
    got, want = r.data[rows], g["sample"]
    assert np.array_equal(np.isnan(got), np.isnan(want))
    bad = np.abs(np.nan_to_num(got - want)) > 1e-12 * peak
    assert not bad.any(), [(r.columns[j], float(np.max(np.abs(got[:, j] - want[:, j]))),
                            float(peak[j])) for j in np.flatnonzero(bad.any(axis=0))]
    n = len(r.data)
    tol = np.array([n, n, 1, 1])[:, None] * 1e-12 * peak
    dev = np.abs(np.nan_to_num(column_stats(r.data) - stats))
    assert (dev <= tol).all(), [r.columns[j] for j in np.flatnonzero((dev > tol).any(axis=0))]
    want_s = json.loads((OUT / f"{name}-{backend}.json").read_text())
    got_s = clean_summary(r.summary)
    # recorded since the golden results (issue 30): the backend and the samples kept
    assert got_s.pop("backend") == backend
    assert got_s["integrator"].pop("recorded_samples") == len(r.data)
    if not got_s["completed"]:
        # a run stopped before the last 20 % of its horizon has no direction: the batch's
        # rule (runtime/metrics.py Tracker), since issue 30 the single run's too (the golden
        # results took the last 20 % of the instants it ran)
        from runtime.metrics import tail_start

        assert got_s["metrics"]["steps"] < tail_start(r.setup.integrator.n_steps)
        for key in ("direction", "mean_heading_projection_last_20pct"):
            assert got_s["metrics"].pop(key) is None
            want_s["metrics"].pop(key)
    _close(got_s["events"], want_s["events"], 1e-9, "events")
    _close(got_s["metrics"], want_s["metrics"], 1e-12, "metrics")
    _close({k: v for k, v in got_s.items() if k not in ("events", "metrics")},
           {k: v for k, v in want_s.items() if k not in ("events", "metrics")}, 0.0)


@pytest.mark.parametrize("name", SCENARIOS)
def test_c_runs_equal_their_golden_results(cbuilt, name):
    cbuilt("wmr")
    compare_run(name, "c")


@pytest.mark.parametrize("name", SCENARIOS)
def test_numpy_runs_equal_their_golden_results(name):
    compare_run(name, "numpy")


def _compare_sweep(runs: list[int] | None) -> None:
    want = dict(np.load(OUT / "sweep_basin.npz"))
    got = sweep_table("c", runs)
    sel = np.searchsorted(want["run"], got["run"])
    assert np.array_equal(want["run"][sel], got["run"])
    for k in CATEGORIES:
        diff = np.flatnonzero(want[k][sel] != got[k])
        assert not len(diff), (k, got["run"][diff[:10]].tolist())
    for k in NUMBERS:
        a, b = got[k], want[k][sel]
        assert np.array_equal(np.isnan(a), np.isnan(b)), k
        ok = np.isnan(b) | (np.abs(np.nan_to_num(a - b)) <= 1e-9 * np.maximum(1, np.abs(b)))
        assert ok.all(), (k, got["run"][~ok][:10].tolist())


def test_sweep_basin_sample_has_its_golden_outcomes(cbuilt):
    """Every 41st run of the 23,064 (563 runs, all three controllers)."""
    cbuilt("wmr")
    _compare_sweep(list(range(0, 23064, 41)))


@pytest.mark.slow
def test_sweep_basin_has_its_golden_outcomes(cbuilt):
    """All 23,064 runs (make test-all)."""
    cbuilt("wmr")
    _compare_sweep(None)
