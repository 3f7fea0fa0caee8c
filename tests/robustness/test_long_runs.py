"""Long and large runs are visible and bounded (issue 13, item 4)."""

from __future__ import annotations

import json
import time
import tracemalloc

import pytest
import tomllib
from conftest import BASIN, QUICK, run_cli, snapshot

from runtime import estimate, sim
from runtime.integrate import Progress


def test_a_million_second_scenario_is_refused_up_front(tmp_path):
    scen = tmp_path / "huge.toml"
    scen.write_text(QUICK.replace("duration = 0.05", "duration = 1e6"))
    before = snapshot(tmp_path)
    proc = run_cli("runtime.sim", [str(scen), "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2
    (line,) = [ln for ln in proc.stderr.splitlines() if ln.startswith("error")]
    # 1e6 s at 1 kHz: 1e9 control steps, 2 TB if recorded, ~1 day at 100 us a step
    assert "1e9 control steps" in line and "TB memory" in line and "days" in line
    assert "--force" in line
    assert snapshot(tmp_path) == before


def test_absurd_control_rate_is_refused_too():
    est = estimate.estimate_run({"integrator": {"duration": 20.0, "control_rate": 1e300}})
    assert est.refusal() and "--force" in est.refusal()
    assert estimate.estimate_run({"integrator": {"duration": 20.0}}).refusal() is None


def test_forced_run_records_within_the_memory_bound(tmp_path, monkeypatch, capsys):
    """A 1 s run at 1 kHz (1000 steps) made 'absurd' by a tiny limit: refused, then with
    --force it runs and records every 10th instant for a budget of ~100 samples."""
    scen = tmp_path / "s.toml"
    scen.write_text(QUICK.replace("duration = 0.05", "duration = 1.0"))
    monkeypatch.setattr(estimate, "MAX_SECONDS", 0.01)
    out = tmp_path / "o"
    assert sim.main([str(scen), "--out", str(out), "--quiet"]) == 2
    assert not out.exists()
    budget_mb = 100 * estimate.SAMPLE_BYTES / 1e6
    assert sim.main([str(scen), "--out", str(out), "--quiet", "--force",
                     "--max-memory", str(budget_mb)]) == 0
    err = capsys.readouterr().err
    assert "recording every 10th control instant" in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["integrator"]["record_every"] == 10
    assert summary["metrics"]["steps"] == 1000  # the metrics saw every instant
    # the record kept instants 0, 10, ..., 990 and the last, 999
    assert summary["integrator"]["recorded_samples"] == 101
    assert summary["completed"] is True


def test_decimated_recording_holds_less_memory(tmp_path):
    """Traced peak memory of the closed loop over 20,000 steps: every instant vs every 25th
    (the stepper's block of at most 4096 instants is the fixed cost beside the record)."""
    import tomllib

    from runtime.experiments.path_following import build, simulate_setup

    doc = tomllib.loads(QUICK.replace("duration = 0.05", "duration = 20.0"))
    peaks = {}
    for every in (1, 25):
        doc["integrator"]["record_every"] = every
        setup = build(doc, "numpy")
        tracemalloc.start()
        res = simulate_setup(setup)
        peaks[every] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert len(res.t) == (20000 if every == 1 else 801)  # 0, 25, ..., 19975 and 19999
    assert peaks[25] < peaks[1] / 5, peaks


def test_progress_shows_rate_and_eta():
    bar = Progress("run", enabled=False, total=10_000)
    line = bar.line(0.5)
    assert "50.0%" in line and "steps/s" in line and "ETA" in line


def test_sweep_estimate_refuses_without_force(tmp_path):
    """200 runs of 1e6 s at 200 Hz: 4e10 run-steps, ~2 h on 2 workers at 400 ns each."""
    from conftest import BASIN

    proc = run_cli("runtime.sweep", [str(BASIN), "--vary", "x0=-2:2:200", "--duration",
                                     "1e6", "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2
    (line,) = [ln for ln in proc.stderr.splitlines() if ln.startswith("error")]
    assert "200 runs x 200,000,000 control steps" in line and "--force" in line
    assert not (tmp_path / "o").exists()


# ---- sweeps: estimated with their start-up, measured on their own runs (issue 30, Why 9)

def test_a_sweep_over_an_hour_by_its_measured_cost_is_refused(tmp_path, monkeypatch, capsys):
    """The issue's case: the reference figures (steps x 400 ns) said minutes for a sweep of
    hours, as they did not count what each run costs besides its steps (its scenario built
    and checked, the controller's decisions in Python). Here the reference per-run costs are
    zeroed, so only the measurement (a sample of the sweep's own runs, timed) can refuse:
    10^7 runs of at least the ~1.2 ms a build takes are hours on any 2 cores."""
    from conftest import BASIN

    from runtime.sweep.cli import main

    monkeypatch.setattr(estimate, "RUN_SECONDS", 0.0)
    monkeypatch.setattr(estimate, "RUN_STEP_SECONDS", {"c": 1e-12, "numpy": 1e-12})
    t0 = time.perf_counter()
    code = main([str(BASIN), "--vary", "x0=-3:3:1000", "--vary", "y0=-3:3:1000",
                 "--vary", "heading=0:315:10", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2, err
    (line,) = [ln for ln in err.splitlines() if ln.startswith("error")]
    assert line.startswith("error: sweep sweep_basin: 10,000,000 runs x 1,200 control steps")
    assert "refusing a run over 1 h" in line and "--force" in line
    assert time.perf_counter() - t0 < 120 and not (tmp_path / "o").exists()


def test_the_issues_million_run_sweep_is_refused_before_it_runs(tmp_path):
    """Why 9: the basin sweep of 10^6 runs (1,200 control steps each) was estimated at 4 min
    and ran about 67 min. On one worker (what a loaded 2-core machine gives a sweep,
    estimate.parallel) the reference costs alone -- each run's build, check and row
    (RUN_SECONDS) and its steps -- say 66 min: refused in one line before the cluster starts
    or a run is probed, nothing written. (Wall time against the estimate is measured by
    bench/sweep_estimate.py, not asserted here.)"""
    proc = run_cli("runtime.sweep", [str(BASIN), "--vary", "x0=-3:3:1000", "--vary",
                                     "y0=-3:3:1000", "--workers", "1", "--out",
                                     str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2, proc.stderr
    (line,) = [ln for ln in proc.stderr.splitlines() if ln.startswith("error")]
    assert line.startswith("error: sweep sweep_basin: 1,000,000 runs x 1,200 control steps")
    assert "~1.11 h estimated" in line and "refusing a run over 1 h" in line
    assert "--force" in line and "sweep sweep_basin: chunks" not in proc.stderr
    assert not (tmp_path / "o").exists()


def test_a_sweeps_start_up_and_runs_in_its_estimate(monkeypatch):
    """The estimate's terms: the cluster's start-up (1.5 s, and 1 s per worker process, 0.3 s
    per thread) plus the chunks' rounds times a chunk's runs x each run's fixed cost and
    steps; on two idle cores the million-run sweep is half the one-worker figure, under an
    hour; a loaded machine's cores give it one round at a time, over an hour."""
    sc = tomllib.loads(BASIN.read_text())
    monkeypatch.setattr(estimate, "load_ratio", lambda: 0.0)
    assert estimate.startup_seconds(2) == estimate.CLUSTER_SECONDS + 2 * 1.0
    assert estimate.startup_seconds(4, processes=False) == estimate.CLUSTER_SECONDS + 4 * 0.3
    run = estimate.RUN_SECONDS + 1200 * estimate.RUN_STEP_SECONDS["c"]
    idle = estimate.estimate_sweep(sc, 10**6, 2, 1000, "c")
    assert idle.seconds == pytest.approx(estimate.startup_seconds(2) + 500 * 1000 * run)
    assert idle.refusal() is None
    monkeypatch.setattr(estimate, "load_ratio", lambda: 5.0)
    loaded = estimate.estimate_sweep(sc, 10**6, 2, 1000, "c")
    assert loaded.seconds == pytest.approx(estimate.startup_seconds(2) + 1000 * 1000 * run)
    assert loaded.refusal() is not None


def test_a_sweeps_chunks_run_in_rounds_on_the_idle_cores(monkeypatch):
    """The wall time holds whole rounds of chunks (the last one as long as its longest chunk);
    on a loaded machine a second worker shares the first's cores (measured: 4,000 runs in
    15.1 s on one worker, 16.7 s on two, at a load of 10 on 2 cores)."""
    monkeypatch.setattr(estimate.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(estimate, "load_ratio", lambda: 0.0)
    assert estimate.chunk_rounds(4000, 2, 1000) == 2.0
    assert estimate.chunk_rounds(3200, 2, 1000) == 2.0   # chunks of 1000, 1000 | 1000, 200
    assert estimate.chunk_rounds(2200, 2, 1000) == 1.2   # 1000, 1000 | 200
    assert estimate.chunk_rounds(200, 2, 1000) == 0.2    # one chunk of 200 runs
    assert estimate.chunk_rounds(4000, 8, 1000) == 2.0   # 2 cores, whatever the workers
    assert estimate.chunk_rounds(4000, 8, 1000, local=False) == 1.0  # a cluster's own
    monkeypatch.setattr(estimate, "load_ratio", lambda: 1.0)  # every core busy already
    assert estimate.chunk_rounds(4000, 2, 1000) == 4.0
