"""``runtime.sim --out`` in the cases the hostile re-trial found (issue 22, item 1): a symlink
to an earlier result, a dangling one, a user's folder named like our partial folder, two runs
to one folder, a full disk, a read-only folder. Each: the exit status, the one line, and every
file that was there before byte-identical afterwards."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import ROOT, error_line, run_cli, snapshot


def sim(args, cwd, **env):
    return run_cli("runtime.sim", [*args, "--quiet"], cwd, **env)


def names(folder):
    return sorted(p.name for p in folder.iterdir())


def test_a_symlink_to_an_earlier_result_is_followed_and_nothing_is_left(tmp_path, quick):
    real = tmp_path / "results" / "run1"
    assert sim([str(quick), "--out", str(real)], tmp_path).returncode == 0
    link = tmp_path / "L"
    link.symlink_to(real)
    proc = sim([str(quick), "--out", str(link)], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert link.is_symlink() and link.resolve() == real.resolve()
    assert json.loads((real / "summary.json").read_text())["completed"] is True
    assert names(tmp_path) == ["L", "quick.toml", "results"]
    assert names(tmp_path / "results") == ["run1"]  # no .run1.old-PID, no temp left


def test_a_dangling_symlink_is_refused_up_front(tmp_path, quick):
    (tmp_path / "gone").symlink_to(tmp_path / "nowhere")
    proc = sim([str(quick), "--out", str(tmp_path / "gone")], tmp_path)
    assert proc.returncode == 2 and "dangling symlink" in error_line(proc)
    assert names(tmp_path) == ["gone", "quick.toml"]


def test_a_users_folder_named_like_the_partial_one_is_refused_up_front(tmp_path, quick):
    (tmp_path / "OUT.partial").mkdir()
    (tmp_path / "OUT.partial" / "thesis.tex").write_text("mine")
    before = snapshot(tmp_path)
    proc = sim([str(quick), "--out", str(tmp_path / "OUT")], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert "OUT.partial beside it is not an nhgen output" in line
    assert snapshot(tmp_path) == before and names(tmp_path) == ["OUT.partial", "quick.toml"]


def test_two_runs_to_one_folder_the_second_is_refused_while_the_first_runs(tmp_path, quick):
    out = tmp_path / "C"
    assert sim([str(quick), "--out", str(out)], tmp_path).returncode == 0
    long = tmp_path / "long.toml"
    long.write_text(quick.read_text().replace("duration = 0.05", "duration = 300.0"))
    # NumPy: a 300 s run on C's stepper can end before the second writer starts
    first = subprocess.Popen([sys.executable, "-m", "runtime.sim", str(long), "--out", str(out),
                              "--backend", "numpy"],
                             cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    try:
        deadline = time.time() + 120
        while time.time() < deadline:  # the first progress line: it is simulating
            if "%" in first.stderr.readline():
                break
        before = snapshot(out)
        second = sim([str(quick), "--out", str(out)], tmp_path)
        assert second.returncode == 2
        assert f"another nhgen run (pid {first.pid}) is writing it" in error_line(second)
        assert snapshot(out) == before
    finally:
        first.send_signal(signal.SIGINT)
        stdout, _ = first.communicate(timeout=120)
    assert first.returncode == 130 and "C.partial" in stdout
    assert names(tmp_path) == ["C", "C.partial", "long.toml", "quick.toml"]  # no lock left


def _tmpfs(where, size):
    where.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here ({r.stderr.strip()})")


def test_a_full_disk_is_one_line_the_earlier_result_intact_no_temp_left(tmp_path, quick):
    disk = tmp_path / "disk"
    _tmpfs(disk, "1m")
    try:
        out = disk / "run"
        assert sim([str(quick), "--out", str(out)], tmp_path).returncode == 0
        st = os.statvfs(disk)
        (disk / "filler").write_bytes(b"\0" * (st.f_bavail * st.f_frsize - 40 * 1024))
        big = tmp_path / "big.toml"  # a trajectory (~150 kB) larger than the 40 kB left
        big.write_text(quick.read_text().replace("duration = 0.05", "duration = 2.0"))
        before = snapshot(disk)
        proc = sim([str(big), "--out", str(out)], tmp_path)
        assert proc.returncode in (1, 2)
        line = error_line(proc)
        assert "No space left on device" in line and "nothing was written" in line
        assert snapshot(disk) == before and names(disk) == ["filler", "run"]
    finally:
        subprocess.run(["umount", str(disk)], capture_output=True)


def test_a_read_only_folder_is_one_line_before_the_simulation(tmp_path, quick):
    disk = tmp_path / "ro"
    _tmpfs(disk, "1m")
    try:
        out = disk / "run"
        assert sim([str(quick), "--out", str(out)], tmp_path).returncode == 0
        subprocess.run(["mount", "-o", "remount,ro", str(disk)], check=True)
        before = snapshot(disk)
        proc = sim([str(quick), "--out", str(out)], tmp_path)
        assert proc.returncode == 2
        assert "Read-only file system" in error_line(proc)
        assert snapshot(disk) == before
    finally:
        subprocess.run(["umount", str(disk)], capture_output=True)
