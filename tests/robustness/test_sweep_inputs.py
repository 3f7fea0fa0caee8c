"""Sweep inputs the hostile re-trial found (issue 22, items 7-9): a huge axis estimated and
validated in seconds, ``START:STOP:1``, ``--duration`` beyond the cap, the backend in
summary.json, a quiet local cluster (no dashboard warning, no Dask traceback on Ctrl-C), and
the plain-tcp warning (tested on the address alone: no traffic leaves this machine)."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest
from conftest import BASIN, ROOT, error_line, run_cli, snapshot

from runtime.sweep.cluster import is_loopback, plain_tcp_warning
from runtime.sweep.runner import GATE_ENV
from runtime.sweep.spec import SAMPLED, checked_values


def sweep(args, cwd, timeout=300):
    return run_cli("runtime.sweep", [str(BASIN), *args], cwd, timeout=timeout)


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]  # closed again on return: nothing listens there


def test_a_million_value_axis_is_estimated_and_checked_in_seconds(tmp_path):
    """Before: ~1.6 ms per axis value validated before any estimate (minutes of silence).
    Now the estimate line comes first and the axis is validated on a sample; the sweep then
    stops at the (closed, local) scheduler address, exit 2."""
    t0 = time.perf_counter()
    proc = sweep(["--vary", "x0=-3:3:1000000", "--duration", "0.01", "--out",
                  str(tmp_path / "o"), "--scheduler", f"tcp://127.0.0.1:{_closed_port()}",
                  "--connect-timeout", "2"], tmp_path)
    took = time.perf_counter() - t0
    lines = proc.stderr.splitlines()
    assert lines[0].startswith("sweep sweep_basin: 1,000,000 runs x 2 control steps"), \
        proc.stderr
    assert proc.returncode == 2 and lines[-1].startswith("error: --scheduler")
    assert "cannot connect" in lines[-1]
    assert took < 60, took  # was ~30 min; measured ~5 s here, x10 for a loaded machine
    assert not (tmp_path / "o").exists()


def test_a_long_axis_is_checked_at_its_ends_extremes_and_a_sample():
    vals = [float(v) for v in range(10_000)]
    vals[7777] = -5.0  # the smallest value inside the axis, not at an end
    picked = checked_values(vals)
    assert picked[0] == 0.0 and picked[-1] == 9999.0 and -5.0 in picked
    assert len(picked) <= SAMPLED + 4
    assert checked_values(vals[:SAMPLED]) == vals[:SAMPLED]  # a short axis: every value


def test_a_bad_value_at_the_end_of_a_long_axis_is_still_caught(tmp_path):
    proc = sweep(["--vary", "controller.k1=40:-1:200", "--duration", "0.1", "--out",
                  str(tmp_path / "o"), "--quiet"], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert line.startswith("error: --vary controller.k1=-") and "must be positive" in line
    assert not (tmp_path / "o").exists()


def test_count_one_with_a_different_stop_is_refused(tmp_path):
    before = snapshot(tmp_path)
    proc = sweep(["--vary", "x0=-3:3:1", "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2
    assert "COUNT 1 gives START alone (STOP would be dropped)" in error_line(proc)
    assert snapshot(tmp_path) == before


def test_a_duration_beyond_the_cap_names_the_flag(tmp_path):
    proc = sweep(["--vary", "x0=0,1", "--duration", "1e13", "--out", str(tmp_path / "o")],
                 tmp_path)
    assert proc.returncode == 2
    assert error_line(proc).startswith("error: --duration 1e+13: must be a positive finite")


def test_tls_flags_are_checked_before_anything(tmp_path):
    proc = sweep(["--vary", "x0=0,1", "--scheduler", "tcp://127.0.0.1:9", "--tls-cert",
                  str(tmp_path / "c.pem")], tmp_path)
    assert proc.returncode == 2 and "only with a tls:// scheduler" in error_line(proc)
    proc = sweep(["--vary", "x0=0,1", "--scheduler", "tls://127.0.0.1:9", "--tls-ca-file",
                  str(tmp_path / "ca.pem"), "--tls-cert", str(tmp_path / "c.pem")], tmp_path)
    assert proc.returncode == 2 and "no such readable file" in error_line(proc)


@pytest.mark.parametrize("address, warned", [
    ("tcp://10.1.2.3:8786", True), ("tcp://scheduler.example.org:8786", True),
    ("tcp://[2001:db8::1]:8786", True), ("tcp://127.0.0.1:8786", False),
    ("tcp://127.8.9.1:8786", False), ("tcp://localhost:8786", False),
    ("tcp://[::1]:8786", False), ("tls://10.1.2.3:8786", False),
])
def test_plain_tcp_off_this_machine_is_warned_with_the_tls_way(address, warned):
    line = plain_tcp_warning(address)
    assert (line is not None) == warned
    if warned:
        assert "\n" not in line and "unencrypted" in line
        assert "tls:// with --tls-ca-file, --tls-cert and --tls-key" in line


def test_is_loopback_resolves_no_names():
    assert is_loopback("LOCALHOST") and is_loopback("127.0.0.2") and is_loopback("::1")
    assert not is_loopback("localhost.example.org")  # a name is not looked up


def test_a_local_sweep_is_quiet_and_records_the_backend_it_ran_on(tmp_path):
    proc = sweep(["--vary", "x0=0,1", "--duration", "0.05", "--workers", "1", "--backend",
                  "numpy", "--out", str(tmp_path / "o"), "--no-figures", "--quiet"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == "", proc.stderr  # no "port 8787 is already in use", no Dask logs
    summary = json.loads((tmp_path / "o" / "sweep" / "sweep_basin" / "summary.json")
                         .read_text())
    assert summary["backend"] == ["numpy"] and summary["backend_requested"] == "numpy"


def test_ctrl_c_of_a_local_sweep_is_one_line_no_dask_traceback(tmp_path):
    """Ctrl-C while the workers hold chunks: chunk 0 done and the rest held at the gate
    (runtime/sweep/runner.py GATE_ENV), so the sweep cannot end before the signal."""
    gate = tmp_path / "gate"
    gate.mkdir()
    (gate / "0").touch()
    args = [sys.executable, "-m", "runtime.sweep", str(BASIN), "--vary", "x0=-3:3:4",
            "--vary", "y0=-3:3:4", "--duration", "0.5", "--chunk", "2", "--out",
            str(tmp_path / "o"), "--no-figures"]
    # SIGINT as a terminal leaves it: a shell's background job (CI, a loop) ignores SIGINT, and
    # an ignored signal stays ignored across exec, so the sweep would never see the Ctrl-C
    held = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        proc = subprocess.Popen(args, cwd=tmp_path, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True,
                                env={**os.environ, "PYTHONPATH": str(ROOT), GATE_ENV: str(gate)})
    finally:
        signal.signal(signal.SIGINT, held)
    deadline = time.time() + 180
    seen = ""
    while time.time() < deadline:  # the first progress line: the cluster is up and working
        ch = proc.stderr.read(1)
        seen += ch
        if "chunks 1/" in seen or not ch:  # a chunk finished: the workers are running
            break
    os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
    try:
        _, rest = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:  # a failure, not a process left behind
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    err = seen + rest
    assert proc.returncode == 130, err
    for noise in ("Traceback", "CancelledError", "nanny", "distributed."):
        assert noise not in err, err
    assert err.rstrip().splitlines()[-1].startswith("interrupted: 1/8 chunks are on disk")


def test_the_default_stall_timeout_follows_the_measured_chunk_time(monkeypatch):
    """A loaded machine (chunks 30 s apart) is slow, not stalled: the default timeout grows
    to 10x the measured mean chunk time; an explicit --stall-timeout stays as given."""
    from runtime.sweep import cluster

    clock = [1000.0]
    monkeypatch.setattr(cluster.time, "monotonic", lambda: clock[0])

    class Client:
        busy: list = []

        def scheduler_info(self):
            return {"workers": {"w1": {}}}

        def processing(self):
            return {"w1": list(self.busy)}

    dog = cluster.Watchdog(Client(), worker_timeout=30, stall_timeout=60, adaptive=True)
    fixed = cluster.Watchdog(Client(), worker_timeout=30, stall_timeout=60)
    for _ in range(3):
        clock[0] += 30.0
        dog.progressed()
        fixed.progressed()
    assert dog.timeout == 300.0 and fixed.timeout == 60
    clock[0] += 200.0
    dog.check()  # 200 s without a chunk: within 10 x 30 s
    with pytest.raises(cluster.ClusterError, match="no chunk finished or running for 60 s"):
        fixed.check()
    clock[0] += 101.0
    with pytest.raises(cluster.ClusterError, match="no chunk finished or running for 300 s"):
        dog.check()


def test_a_chunk_being_computed_is_progress_however_long_it_takes(monkeypatch):
    """The stall is an event (no chunk finished and none running), not a time: the
    worker-kill test no longer fails on a loaded machine."""
    from runtime.sweep import cluster

    clock = [0.0]
    monkeypatch.setattr(cluster.time, "monotonic", lambda: clock[0])

    class Client:
        busy = ["sweep-x-chunk-3"]

        def scheduler_info(self):
            return {"workers": {"w1": {}}}

        def processing(self):
            return {"w1": list(self.busy)}

    client = Client()
    dog = cluster.Watchdog(client, worker_timeout=30, stall_timeout=60)
    for _ in range(10):  # ten minutes on one slow chunk
        clock[0] += 60.0
        dog.check()
    client.busy = []  # the worker went idle with chunks pending: that is a stall
    clock[0] += 61.0
    with pytest.raises(cluster.ClusterError, match="no chunk finished or running"):
        dog.check()
