"""Data lost or misplaced, hangs, tracebacks and cryptic lines of the hostile trial (issue 30),
each through the command a user would type.

* ``runtime.sweep --out ""`` wrote ``./sweep/`` into the current folder, ``--name .`` wrote
  at ``OUT/sweep/``: both refused in one line, nothing written;
* Ctrl-C on a ``task_line_control`` run kept nothing: the partial result is written (in
  ``OUT.partial/`` beside an earlier complete one), also when the Ctrl-C lands while the
  figures are drawn;
* ``--workers 200`` started 200 workers on 2 cores (45 Dask warnings, 1200 leaked
  semaphores): refused in one line;
* a Ctrl-C while the sweep's cluster closes printed two tracebacks: one line, exit 130;
* a singular start printed matplotlib's log-scale warning; ``--chunk -5`` was estimated at
  -81920 B; a single run's summary.json named no backend.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import warnings

import pytest
from conftest import BASIN, QUICK, ROOT, error_line, run_cli, snapshot

from runtime import sim

TIP_LINE = ROOT / "scenarios" / "spatial" / "tip_line.toml"


def sweep(args, cwd, timeout=300):
    return run_cli("runtime.sweep", [str(BASIN), *args], cwd, timeout=timeout)


def test_an_empty_out_is_refused_not_the_current_folder(tmp_path):
    before = snapshot(tmp_path)
    proc = sweep(["--vary", "x0=0,1", "--duration", "0.05", "--out", ""], tmp_path)
    assert proc.returncode == 2
    assert error_line(proc).startswith('error: --out "": empty path')
    assert snapshot(tmp_path) == before and not (tmp_path / "sweep").exists()


@pytest.mark.parametrize("name", [".", "./", "a/./b", "a//b"])
def test_a_name_that_is_not_a_folder_of_its_own_is_refused(tmp_path, name):
    before = snapshot(tmp_path)
    proc = sweep(["--vary", "x0=0,1", "--duration", "0.05", "--out", str(tmp_path / "o"),
                  "--name", name], tmp_path)
    assert proc.returncode == 2
    assert error_line(proc).startswith(f"error: --name {json.dumps(name)}: must be a plain")
    assert snapshot(tmp_path) == before


def test_too_many_local_workers_are_refused_at_once(tmp_path):
    t0 = time.perf_counter()
    proc = sweep(["--vary", "x0=0,1", "--duration", "0.05", "--out", str(tmp_path / "o"),
                  "--workers", "200"], tmp_path)
    assert proc.returncode == 2 and time.perf_counter() - t0 < 60
    line = error_line(proc)
    assert line.startswith("error: --workers 200: more local workers than this machine's")
    assert f"give --workers {4 * (os.cpu_count() or 1)} or fewer" in line
    assert not (tmp_path / "o").exists()


def test_a_negative_chunk_is_refused_before_any_estimate(tmp_path):
    proc = sweep(["--vary", "x0=0,1", "--duration", "0.05", "--out", str(tmp_path / "o"),
                  "--chunk", "-5"], tmp_path)
    assert proc.returncode == 2
    assert error_line(proc) == "error: --chunk -5: must be at least 1 (runs per chunk)"
    assert " B " not in proc.stderr and "estimated" not in proc.stderr


def test_ctrl_c_while_the_cluster_closes_is_one_line(tmp_path):
    """tests/robustness/interrupt_on_close.py sends the Ctrl-C as the close begins."""
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "robustness" / "interrupt_on_close.py"),
         str(BASIN), "--vary", "x0=0,1", "--duration", "0.05", "--out", str(tmp_path / "o"),
         "--no-figures", "--quiet"], cwd=tmp_path, capture_output=True, text=True,
        timeout=300, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.returncode == 130, proc.stderr
    assert "Traceback" not in proc.stderr and "KeyboardInterrupt" not in proc.stderr
    (line,) = proc.stderr.strip().splitlines()
    assert line.startswith("interrupted: 1/1 chunks are on disk and kept")


def _long_tip_line(tmp_path, duration: float):
    text = TIP_LINE.read_text().replace("duration = 5.0 ", f"duration = {duration} ")
    assert f"duration = {duration} " in text
    path = tmp_path / "tip_line.toml"
    path.write_text(text)
    return path


def test_ctrl_c_of_a_task_line_run_keeps_the_partial_result(tmp_path):
    out = tmp_path / "run"
    short = _long_tip_line(tmp_path, 0.2)
    assert run_cli("runtime.sim", [str(short), "--out", str(out), "--quiet"],
                   tmp_path).returncode == 0
    before = snapshot(out)
    long = _long_tip_line(tmp_path, 300.0)
    held = signal.signal(signal.SIGINT, signal.default_int_handler)  # see test_sweep_inputs
    try:
        proc = subprocess.Popen([sys.executable, "-m", "runtime.sim", str(long), "--out",
                                 str(out), "--backend", "numpy", "--force"], cwd=tmp_path,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                env={**os.environ, "PYTHONPATH": str(ROOT)})
    finally:
        signal.signal(signal.SIGINT, held)
    err = ""
    deadline = time.time() + 120
    while time.time() < deadline:  # the first progress line past 0 %: the loop is running
        line = proc.stderr.readline()
        err += line
        if "%" in line and "  0.0%" not in line or not line:
            break
    proc.send_signal(signal.SIGINT)
    stdout, rest = proc.communicate(timeout=120)
    assert proc.returncode == 130, err + rest
    assert "Traceback" not in err + rest
    assert snapshot(out) == before  # the earlier complete result, untouched
    partial = json.loads((tmp_path / "run.partial" / "summary.json").read_text())
    assert partial["completed"] is False and partial["events"][-1]["type"] == "interrupted"
    assert partial["metrics"]["steps"] > 0 and partial["backend"] == "numpy"
    rows = (tmp_path / "run.partial" / "trajectory.csv").read_text().splitlines()
    assert len(rows) - 1 == partial["integrator"]["recorded_samples"] + 1  # and the end state
    assert "run.partial" in stdout


def test_ctrl_c_while_the_figures_are_drawn_keeps_what_is_written(tmp_path, monkeypatch,
                                                                  capsys):
    from runtime.task_tracking import figures

    def interrupted(*_args, **_kw):
        raise KeyboardInterrupt

    monkeypatch.setattr(figures, "fig_errors", interrupted)  # the last figure
    out = tmp_path / "run"
    assert sim.main([str(_long_tip_line(tmp_path, 0.2)), "--out", str(out), "--quiet"]) == 130
    err = capsys.readouterr().err
    assert "interrupted while writing; partial output in" in err and "Traceback" not in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is False
    assert summary["events"][-1]["message"].startswith("interrupted by the user (Ctrl-C) "
                                                       "while the output was written")
    assert (out / "trajectory.csv").is_file() and (out / "tip_path.png").is_file()


def test_a_run_singular_at_its_start_draws_its_figures_without_warnings(tmp_path):
    """tip_line started at th3 = 0 (the arm stretched: det J = 0): the run stops at once,
    exit 1; its |det J| figure has no positive value to draw on a log scale."""
    text = TIP_LINE.read_text().replace("th3_deg = -60.0", "th3_deg = 0.0").replace(
        "th3_deg = 1.0", "th3_deg = 0.0")
    scen = tmp_path / "s.toml"
    scen.write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        proc = run_cli("runtime.sim", [str(scen), "--out", str(tmp_path / "o"), "--quiet"],
                       tmp_path, PYTHONWARNINGS="error::UserWarning")
    assert proc.returncode == 1, proc.stderr
    assert "Warning" not in proc.stderr and "log-scale" not in proc.stderr, proc.stderr
    assert (tmp_path / "o" / "det_J.png").is_file()


@pytest.mark.parametrize("backend", ["numpy", "c"])
def test_a_single_runs_summary_names_its_backend(tmp_path, backend, cbuilt):
    if backend == "c":
        cbuilt("wmr")
    scen = tmp_path / "q.toml"
    scen.write_text(QUICK)
    proc = run_cli("runtime.sim", [str(scen), "--out", str(tmp_path / "o"), "--quiet",
                                   "--backend", backend], tmp_path)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["backend"] == backend
    assert summary["integrator"]["record_every"] == 1
