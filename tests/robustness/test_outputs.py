"""Outputs never destroy what they did not write (issue 13, item 1)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import ROOT, run_cli, snapshot

from runtime.output import MARKER, OutputError, RunOutput, check_destination, safe_name


def sim(args, cwd):
    return run_cli("runtime.sim", [*args, "--quiet"], cwd)


def one_error_line(proc) -> str:
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()
             and not ln.startswith("nhgen: ")]  # the C-fallback notice where nothing is built
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    return lines[0]


def test_a_users_folder_survives_out(tmp_path, quick):
    user = tmp_path / "results"
    (user / "sub").mkdir(parents=True)
    (user / "important.txt").write_text("mine")
    (user / "sub" / "data.csv").write_text("1,2\n")
    before = snapshot(tmp_path)
    proc = sim([str(quick), "--out", str(user)], tmp_path)
    assert proc.returncode == 2
    line = one_error_line(proc)
    assert "not an nhgen output" in line and "important.txt" in line
    assert snapshot(tmp_path) == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_a_file_given_as_out_is_left_alone(tmp_path, quick):
    target = tmp_path / "notes.txt"
    target.write_text("keep me")
    before = snapshot(tmp_path)
    proc = sim([str(quick), "--out", str(target)], tmp_path)
    assert proc.returncode == 2 and "is a file" in one_error_line(proc)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("out", [".", "", "..", "/"])
def test_current_folder_and_empty_out_are_clear_errors(tmp_path, quick, out):
    work = tmp_path / "work"
    work.mkdir()
    (work / "x.txt").write_text("x")
    before = snapshot(tmp_path)
    proc = sim([str(quick), "--out", out], work)
    assert proc.returncode == 2
    line = one_error_line(proc)
    assert ("empty path" in line) if out == "" else ("current folder" in line)
    assert snapshot(tmp_path) == before


def test_unwritable_out_is_refused_before_the_simulation(tmp_path, quick):
    (tmp_path / "plain").write_text("a file")
    slow = quick.read_text().replace("duration = 0.05", "duration = 60.0")
    (tmp_path / "slow.toml").write_text(slow)
    t0 = time.perf_counter()
    proc = sim([str(tmp_path / "slow.toml"), "--out", str(tmp_path / "plain" / "run")],
               tmp_path)
    elapsed = time.perf_counter() - t0
    assert proc.returncode == 2 and "is a file, not a folder" in one_error_line(proc)
    # the 60-s scenario takes ~5 s to simulate; refused before it, at interpreter start-up
    # speed (the measured refusal is ~1.5 s; 4 s leaves a factor 2.5 for a loaded machine)
    assert elapsed < 4.0, elapsed


def test_an_earlier_run_is_replaced_and_marked(tmp_path, quick):
    out = tmp_path / "run"
    assert sim([str(quick), "--out", str(out)], tmp_path).returncode == 0
    assert (out / MARKER).is_file()
    (out / "summary.json").write_text(json.dumps({"completed": True, "old": 1}))
    assert sim([str(quick), "--out", str(out)], tmp_path).returncode == 0
    assert "old" not in json.loads((out / "summary.json").read_text())
    assert sorted(p.name for p in tmp_path.iterdir()) == ["quick.toml", "run"]


def test_legacy_run_folder_without_marker_is_still_ours(tmp_path):
    old = tmp_path / "old"
    old.mkdir()
    (old / "summary.json").write_text('{"completed": true}')
    (old / "path.png").write_bytes(b"png")
    assert check_destination(old) == old.resolve()
    (old / "notes.md").write_text("user file")
    with pytest.raises(OutputError, match="not an nhgen output"):
        check_destination(old)


def test_temp_folders_of_a_killed_run_are_cleaned_by_the_next(tmp_path):
    dest = tmp_path / "run"
    dead = 2**22 + 12345  # beyond pid_max on Linux by default: no such process
    for name in (f".run.tmp-{dead}-abc", f".run.partial.tmp-{dead}-x"):
        (tmp_path / name).mkdir()
        (tmp_path / name / MARKER).write_text("{}")
        (tmp_path / name / "trajectory.csv").write_text("half")
    foreign = tmp_path / f".run.tmp-{dead}-foreign"
    foreign.mkdir()
    (foreign / "user.txt").write_text("not ours: left alone")
    with RunOutput(dest) as out:
        out.write_summary({"completed": True})
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["run", foreign.name])


def test_killed_between_the_two_renames_restores_the_old_result(tmp_path):
    dest = tmp_path / "run"
    old = tmp_path / f".run.old-{2**22 + 7}"
    old.mkdir()
    (old / MARKER).write_text("{}")
    (old / "summary.json").write_text('{"completed": true, "v": "old"}')
    with pytest.raises(RuntimeError):
        with RunOutput(dest) as out:
            out.write_summary({"completed": True})
            raise RuntimeError("crash before commit")
    assert json.loads((dest / "summary.json").read_text())["v"] == "old"
    assert not old.exists()


def test_an_incomplete_result_never_replaces_a_complete_one(tmp_path):
    dest = tmp_path / "run"
    with RunOutput(dest) as out:
        out.write_summary({"completed": True, "v": 1})
    before = snapshot(dest)
    with RunOutput(dest) as out:
        summary = {"completed": False, "v": 2, "out_dir": str(dest)}
        out.write_summary(summary)
    assert snapshot(dest) == before
    assert summary["out_dir"] == str(dest) + ".partial"
    assert json.loads((tmp_path / "run.partial" / "summary.json").read_text())["v"] == 2
    with RunOutput(tmp_path / "fresh") as out:  # nothing complete there: written in place
        out.write_summary({"completed": False})
    assert (tmp_path / "fresh" / "summary.json").is_file()


def test_ctrl_c_keeps_the_complete_result_and_writes_the_partial_beside(tmp_path, quick):
    out = tmp_path / "run"
    assert sim([str(quick), "--out", str(out)], tmp_path).returncode == 0
    before = snapshot(out)
    long = tmp_path / "long.toml"
    long.write_text(quick.read_text().replace("duration = 0.05", "duration = 300.0"))
    # NumPy: the C backend runs the 300 s in about a second, before the signal could land
    proc = subprocess.Popen([sys.executable, "-m", "runtime.sim", str(long), "--out", str(out),
                             "--backend", "numpy"],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    deadline = time.time() + 60
    err = ""
    while time.time() < deadline:  # wait for the first progress line: the loop is running
        line = proc.stderr.readline()
        err += line
        if "%" in line:
            break
    proc.send_signal(signal.SIGINT)
    stdout, rest = proc.communicate(timeout=60)
    assert proc.returncode == 130, err + rest
    assert "Traceback" not in err + rest
    assert snapshot(out) == before
    partial = json.loads((tmp_path / "run.partial" / "summary.json").read_text())
    assert partial["completed"] is False
    assert partial["events"][-1]["type"] == "interrupted"
    assert "run.partial" in stdout and "earlier complete result is kept" in stdout


@pytest.mark.parametrize("name", ["../../x", "/abs", "..", "a/../../b", ""])
def test_sweep_names_cannot_escape_the_output_root(tmp_path, name):
    with pytest.raises(OutputError):
        safe_name(name)
    before = snapshot(tmp_path)
    proc = run_cli("runtime.sweep", [str(ROOT / "scenarios" / "paper000" / "sweep_basin.toml"),
                                     "--vary", "x0=0,1", "--duration", "0.1", "--out",
                                     str(tmp_path / "o"), "--name", name, "--quiet"], tmp_path)
    assert proc.returncode == 2 and "--name" in one_error_line(proc)
    assert snapshot(tmp_path) == before and not (tmp_path / "o").exists()
