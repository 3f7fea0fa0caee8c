"""Sweep resume that verifies its chunks; no hang without a message (issue 13, items 2, 5, 6)."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from conftest import BASIN, ROOT, run_cli, snapshot

from runtime.config import ScenarioError, load_scenario
from runtime.sweep.cli import main
from runtime.sweep.runner import run_sweep
from runtime.sweep.spec import SweepSpec
from runtime.sweep.store import chunk_path, merge, verify_chunk

SMALL = ["--vary", "x0=-2:2:3", "--vary", "y0=-2:1:2", "--controller",
         "baseline,generator+modified", "--duration", "0.3", "--chunk", "3", "--quiet",
         "--no-figures"]


def small_spec() -> SweepSpec:
    return SweepSpec(load_scenario(BASIN), [("x0", [-2.0, 0.0, 2.0]), ("y0", [-2.0, 1.0])],
                     ["baseline", "generator+modified"], chunk=3, duration=0.3)


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    """A complete small sweep (4 chunks of 3 runs) and its table."""
    out = tmp_path_factory.mktemp("fresh")
    s = run_sweep(small_spec(), out, "s", progress=False, figures=False)
    return out, pq.read_table(s["table"]).to_pydict()


def _copy(fresh, tmp_path) -> Path:
    shutil.copytree(fresh[0] / "sweep", tmp_path / "sweep")
    return tmp_path / "sweep" / "s" / "chunks"


def _resume(tmp_path, capsys):
    s = run_sweep(small_spec(), tmp_path, "s", progress=False, figures=False)
    return pq.read_table(s["table"]).to_pydict(), capsys.readouterr().err


def test_a_chunk_swapped_for_another_is_recomputed(fresh, tmp_path, capsys):
    chunks = _copy(fresh, tmp_path)
    dg = small_spec().digest()
    shutil.copy(chunk_path(chunks, 0, dg), chunk_path(chunks, 2, dg))
    table, err = _resume(tmp_path, capsys)
    assert table == fresh[1]
    assert table["run"] == list(range(12))
    (line,) = [ln for ln in err.splitlines() if "recomputing" in ln]
    assert "chunk 2" in line and "expected 2" in line


def test_a_truncated_chunk_is_recomputed(fresh, tmp_path, capsys):
    chunks = _copy(fresh, tmp_path)
    victim = chunk_path(chunks, 1, small_spec().digest())
    victim.write_bytes(victim.read_bytes()[:200])
    table, err = _resume(tmp_path, capsys)
    assert table == fresh[1]
    assert "chunk 1" in err and "unreadable" in err


def test_an_edited_chunk_fails_its_checksum(fresh, tmp_path):
    chunks = _copy(fresh, tmp_path)
    spec = small_spec()
    path = chunk_path(chunks, 3, spec.digest())
    t = pq.read_table(path)
    outcome = ["converged"] * t.num_rows
    edited = t.set_column(t.column_names.index("outcome"), "outcome", pa.array(outcome))
    pq.write_table(edited.replace_schema_metadata(t.schema.metadata), path)
    assert "checksum" in verify_chunk(path, spec.digest(), 3, spec.chunk_runs(3))
    assert verify_chunk(chunk_path(chunks, 0, spec.digest()), spec.digest(), 0,
                        spec.chunk_runs(0)) == ""


def test_merge_refuses_a_missing_or_duplicated_run():
    a = pa.table({"run": [0, 1]})
    with pytest.raises(RuntimeError, match="missing \\[2\\], 1 duplicated"):
        merge([a, pa.table({"run": [1]})], 3)
    assert merge([pa.table({"run": [2]}), a], 3)["run"].to_pylist() == [0, 1, 2]


@pytest.mark.parametrize("workers", ["0", "-1"])
def test_workers_below_one_is_exit_2(tmp_path, workers):
    proc = run_cli("runtime.sweep", [str(BASIN), *SMALL, "--workers", workers, "--out",
                                     str(tmp_path / "o")], tmp_path, timeout=60)
    assert proc.returncode == 2 and f"--workers {workers}: must be at least 1" in proc.stderr
    assert not (tmp_path / "o").exists()


def _silent_server():
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    held = []

    def accept():
        while True:
            try:
                held.append(srv.accept()[0])
            except OSError:
                return

    threading.Thread(target=accept, daemon=True).start()
    return srv, held


def test_a_non_dask_server_is_exit_2_within_the_timeout(tmp_path):
    srv, held = _silent_server()
    try:
        port = srv.getsockname()[1]
        t0 = time.perf_counter()
        proc = run_cli("runtime.sweep", [str(BASIN), *SMALL, "--scheduler",
                                         f"tcp://127.0.0.1:{port}", "--connect-timeout", "2",
                                         "--out", str(tmp_path / "o")], tmp_path, timeout=60)
        elapsed = time.perf_counter() - t0
    finally:
        srv.close()
        for c in held:
            c.close()
    assert proc.returncode == 2
    assert "not a Dask scheduler (the server said nothing within 2 s)" in proc.stderr
    assert "Traceback" not in proc.stderr
    # 2 s of timeout plus interpreter and kernel start-up (~2 s measured), factor 2
    assert elapsed < 8.0, elapsed
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("address,why", [
    ("http://127.0.0.1:8786", "unknown scheme 'http'"),
    ("tcp://127.0.0.1:notaport", "port in 1..65535"),
    ("tcp://127.0.0.1:0", "port in 1..65535"),
    ("127.0.0.1:8786", "expected SCHEME://HOST:PORT"),
])
def test_bad_scheduler_addresses_are_one_line(tmp_path, address, why):
    proc = run_cli("runtime.sweep", [str(BASIN), *SMALL, "--scheduler", address, "--out",
                                     str(tmp_path / "o")], tmp_path, timeout=60)
    assert proc.returncode == 2 and why in proc.stderr and "Traceback" not in proc.stderr


def test_axis_and_base_errors_name_the_right_flag(tmp_path):
    sc = load_scenario(BASIN)
    with pytest.raises(ScenarioError, match=r"^--duration -1: must be a positive"):
        SweepSpec(sc, [("x0", [0.0])], duration=-1.0)
    with pytest.raises(ScenarioError, match=r"^--control-rate 0: must be a positive"):
        SweepSpec(sc, [("x0", [0.0])], control_rate=0.0)
    bad = BASIN.read_text().replace("radius = 1.0", "radius = -1.0")
    assert bad != BASIN.read_text()
    (tmp_path / "bad.toml").write_text(bad)
    for extra in (["--controller", "baseline"], []):  # also a sweep without --vary
        proc = run_cli("runtime.sweep", [str(tmp_path / "bad.toml"), *extra, "--duration",
                                         "0.1", "--out", str(tmp_path / "o")], tmp_path,
                       timeout=60)
        assert proc.returncode == 2
        (line,) = [ln for ln in proc.stderr.splitlines() if ln.startswith("error")]
        assert line == "error: path.radius = -1.0: must be positive"
    assert not (tmp_path / "o").exists()


def _wait_port(port: int, timeout: float = 30.0) -> None:
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
            return
        except OSError:
            time.sleep(0.1)
    raise RuntimeError("scheduler did not start")


DYING_WORKER = Path(__file__).with_name("dying_worker.py")


@pytest.mark.parametrize("die_on", [
    "start:1",  # lost while computing a chunk (after one chunk reached the client)
    "fetch:1",  # lost after finishing a chunk, before its result is fetched: hung before
])
def test_a_sweep_whose_workers_all_die_reports_and_resumes(tmp_path, die_on):
    """A scheduler and one worker as separate processes on 127.0.0.1; the worker dies at a
    set state, one chunk on the client's disk (tests/robustness/dying_worker.py), never at a
    timed kill. The sweep ends with exit 1 and the no-worker message (--worker-timeout 3 s)
    instead of waiting forever, keeps the chunk that reached it, and the same command on a
    local cluster resumes it."""
    with socket.socket() as sk:
        sk.bind(("127.0.0.1", 0))
        port = sk.getsockname()[1]
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    sched = subprocess.Popen([*dask, "--host", "127.0.0.1", "--port", str(port),
                              "--no-dashboard"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    worker = sweep = None
    out = tmp_path / "o"
    args = [str(BASIN), "--vary", "x0=-2:2:4", "--vary", "y0=-2:2:2", "--controller",
            "generator+modified", "--duration", "0.5", "--chunk", "2", "--out", str(out),
            "--name", "k", "--quiet", "--no-figures"]
    chunks = out / "sweep" / "k" / "chunks"
    try:
        _wait_port(port)
        worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker",
                                   f"tcp://127.0.0.1:{port}", "--nthreads", "1", "--no-nanny",
                                   "--no-dashboard", "--host", "127.0.0.1", "--preload",
                                   str(DYING_WORKER)], cwd=ROOT,
                                  env={**os.environ, "NHGEN_DIE_ON": die_on,
                                       "NHGEN_DIE_SEEN": str(chunks)},
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        sweep = subprocess.Popen([sys.executable, "-m", "runtime.sweep", *args, "--scheduler",
                                  f"tcp://127.0.0.1:{port}", "--worker-timeout", "3"],
                                 cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True)
        # the bound on a hang (the old runner's fetch waited for ever): start-up, a chunk,
        # 3 s without a worker, polled each second: ~10 s measured; a hang fails here
        _, err = sweep.communicate(timeout=120)
        assert worker.wait(timeout=10) == 1  # it died where it was told to (os._exit(1))
    finally:
        for p in (sweep, worker, sched):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait()
    assert sweep.returncode == 1, err
    assert "no Dask worker for 3 s" in err and "rerun the same command to resume" in err
    assert "Traceback" not in err
    kept = {p.name: p.read_bytes() for p in chunks.glob("chunk-*.parquet")}
    assert len(kept) == 1  # the chunk that reached the client before the death, only it
    assert main(args) == 0
    t = pq.read_table(out / "sweep" / "k" / "results.parquet").to_pydict()
    assert t["run"] == list(range(8))
    assert all((chunks / n).read_bytes() == b for n, b in kept.items())  # kept, not redone


def test_a_bad_base_scenario_fails_before_any_cluster(tmp_path):
    scen = tmp_path / "b.toml"
    scen.write_text(BASIN.read_text().replace('kind = "path_following"', 'kind = "nope"'))
    before = snapshot(tmp_path)
    proc = run_cli("runtime.sweep", [str(scen), "--out", str(tmp_path / "o")], tmp_path,
                   timeout=60)
    assert proc.returncode == 2 and "kind = 'nope'" in proc.stderr
    assert snapshot(tmp_path) == before


def test_a_file_as_sweep_out_is_refused_before_the_cluster(tmp_path):
    (tmp_path / "plain").write_text("x")
    before = snapshot(tmp_path)
    proc = run_cli("runtime.sweep", [str(BASIN), *SMALL, "--out", str(tmp_path / "plain")],
                   tmp_path, timeout=60)
    assert proc.returncode == 2 and "is a file, not a folder" in proc.stderr
    assert snapshot(tmp_path) == before
