"""Sweeps on Dask: same table on any cluster, resume after a kill, the paper's claim."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from runtime.config import ScenarioError, load_scenario
from runtime.sweep.cli import main
from runtime.sweep.runner import GATE_ENV, run_sweep
from runtime.sweep.spec import SweepSpec, parse_vary
from runtime.sweep.store import chunk_path

ROOT = Path(__file__).resolve().parents[2]
BASIN = ROOT / "scenarios" / "paper000" / "sweep_basin.toml"

SMALL = ["--vary", "x0=-2:2:3", "--vary", "y0=-2:1:2", "--controller",
         "baseline,generator+modified", "--duration", "0.3", "--chunk", "3", "--quiet",
         "--no-figures"]


def small_spec() -> SweepSpec:
    return SweepSpec(load_scenario(BASIN), [("x0", [-2.0, 0.0, 2.0]), ("y0", [-2.0, 1.0])],
                     ["baseline", "generator+modified"], chunk=3, duration=0.3)


def rows(path: Path) -> dict:
    return pq.read_table(path).to_pydict()


def test_parse_vary():
    assert parse_vary("x0=-1:1:3") == ("x0", [-1.0, 0.0, 1.0])
    assert parse_vary("heading=0,90") == ("heading", [0.0, 90.0])
    for bad in ("x0", "x0=1:2", "x0=1:2:0", "x0=a:b:c"):
        with pytest.raises(ScenarioError):
            parse_vary(bad)
    with pytest.raises(ScenarioError, match="unknown axis"):
        SweepSpec(load_scenario(BASIN), [("nope", [1.0])])
    # a non-physical value anywhere on an axis fails before any run, naming axis and value
    with pytest.raises(ScenarioError, match=r"--vary mass_scale=-1: plant.params.m_c .* "
                                            "must be positive"):
        SweepSpec(load_scenario(BASIN), [("x0", [0.0, 1.0]), ("mass_scale", [1.0, -1.0])])


def test_same_table_on_default_and_on_a_tcp_local_cluster(tmp_path):
    from dask.distributed import LocalCluster

    spec = small_spec()
    a = run_sweep(spec, tmp_path / "a", "s", progress=False, figures=False)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp",
                      host="127.0.0.1", dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        b = run_sweep(spec, tmp_path / "b", "s", scheduler=cluster.scheduler_address,
                      progress=False, figures=False)
    ta, tb = rows(Path(a["table"])), rows(Path(b["table"]))
    assert ta == tb
    assert ta["run"] == list(range(spec.n_runs)) == list(range(12))
    assert a["controllers"] == b["controllers"]


def test_killed_sweep_resumes_with_no_row_missing_or_duplicated(tmp_path):
    """The sweep process is killed (SIGKILL) at a state it reached, not after a time: chunk 0
    on disk and the other seven held at the gate (runtime/sweep/runner.py GATE_ENV), so a
    fast stepper cannot end the sweep first. The same command resumes it."""
    out, gate = tmp_path / "out", tmp_path / "gate"
    gate.mkdir()
    (gate / "0").touch()  # only chunk 0 may compute
    args = [str(BASIN), "--vary", "x0=-2:2:4", "--vary", "y0=-2:2:4", "--controller",
            "generator+modified", "--duration", "4.0", "--chunk", "2", "--out", str(out),
            "--name", "k", "--quiet", "--no-figures"]
    chunks = out / "sweep" / "k" / "chunks"
    proc = subprocess.Popen([sys.executable, "-m", "runtime.sweep", *args], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env={**os.environ, GATE_ENV: str(gate)})
    try:
        deadline = time.time() + 120
        while time.time() < deadline and not list(chunks.glob("chunk-*.parquet")):
            assert proc.poll() is None, "the sweep ended with its chunks 1..7 held"
            time.sleep(0.01)
    finally:
        proc.kill()
        proc.wait()
        for i in range(8):  # a worker the kill orphaned finishes its chunk and goes
            (gate / str(i)).touch()
    first = {p.name: p.stat().st_mtime_ns for p in chunks.glob("chunk-*.parquet")}
    assert [n[:13] for n in first] == ["chunk-000000-"], first  # chunk 0, no other
    assert not (out / "sweep" / "k" / "results.parquet").exists()
    assert main(args) == 0
    t = rows(out / "sweep" / "k" / "results.parquet")
    assert sorted(t["run"]) == t["run"] == list(range(16))
    assert len(list(chunks.glob("chunk-*.parquet"))) == 8
    assert not list(chunks.glob(".*tmp"))
    for name, mt in first.items():           # finished chunks were kept, not recomputed
        assert (chunks / name).stat().st_mtime_ns == mt


def test_deleted_chunk_is_recomputed_identically(tmp_path):
    spec = small_spec()
    s = run_sweep(spec, tmp_path, "d", progress=False, figures=False)
    full = rows(Path(s["table"]))
    chunks = tmp_path / "sweep" / "d" / "chunks"
    victim = chunk_path(chunks, 2, spec.digest())
    keep = chunk_path(chunks, 0, spec.digest())
    mt = keep.stat().st_mtime_ns
    victim.unlink()
    s2 = run_sweep(spec, tmp_path, "d", progress=False, figures=False)
    assert rows(Path(s2["table"])) == full
    assert keep.stat().st_mtime_ns == mt
    # a different spec gets its own chunk files (hash), never mixes with these
    other = SweepSpec(spec.scenario, spec.vary, spec.controllers, chunk=4)
    assert other.digest() != spec.digest()


def test_unreachable_scheduler_is_a_clear_error(tmp_path):
    import socket

    with socket.socket() as sk:  # a free port nobody listens on
        sk.bind(("127.0.0.1", 0))
        port = sk.getsockname()[1]
    with pytest.raises(ScenarioError, match="cannot connect to a Dask scheduler"):
        run_sweep(small_spec(), tmp_path, "u", scheduler=f"tcp://127.0.0.1:{port}",
                  progress=False, figures=False, connect_timeout=1.0)


def test_model_error_sweep_draws_outcomes_per_mass_scale(tmp_path):
    from runtime.sweep.figures import basin_maps, outcome_fractions

    sc = load_scenario(ROOT / "scenarios" / "paper000" / "sweep_model_error.toml")
    spec = SweepSpec(sc, [("mass_scale", [0.5, 1.0, 4.0])], ["baseline", "generator+modified"],
                     chunk=6, duration=0.5)
    s = run_sweep(spec, tmp_path, "m", progress=False, figures=False)
    t = pq.read_table(s["table"])
    assert sorted(set(t["mass_scale"].to_pylist())) == [0.5, 1.0, 4.0]
    assert outcome_fractions(t, spec, tmp_path / "o.png", "m")
    assert (tmp_path / "o.png").stat().st_size > 10_000
    assert not basin_maps(t, spec, tmp_path / "b.png", "m")  # no x0, y0: no map


def test_basin_map_holds_the_other_axes_at_one_value(tmp_path):
    from runtime.sweep.figures import basin_maps, map_slice

    sc = load_scenario(ROOT / "scenarios" / "paper000" / "sweep_model_error.toml")
    spec = SweepSpec(sc, [("mass_scale", [0.5, 1.0]), ("x0", [-2.0, 2.0])], ["baseline"],
                     chunk=4, duration=0.2)
    t = pq.read_table(run_sweep(spec, tmp_path, "h", progress=False, figures=False)["table"])
    drawn, held = map_slice(t, spec)
    assert held == {"mass_scale": 1.0}
    assert drawn.num_rows == 2 and set(drawn["mass_scale"].to_pylist()) == {1.0}
    assert sorted(drawn["x0"].to_pylist()) == [-2.0, 2.0]
    assert basin_maps(t, spec, tmp_path / "b.png", "h")


def test_killing_a_worker_mid_sweep_still_gives_the_full_table(tmp_path, monkeypatch):
    """One of two worker processes is killed at a state, not at a time: chunk 0 on disk and
    the other seven held at the gate (runtime/sweep/runner.py GATE_ENV); the gate then opens
    and the surviving worker computes the rest, the lost chunk retried."""
    from dask.distributed import Client, LocalCluster

    spec = SweepSpec(load_scenario(BASIN), [("x0", [-2.0, -1.0, 1.0, 2.0]),
                                            ("y0", [-2.0, -1.5, 1.5, 2.0])],
                     ["generator+modified"], chunk=2, duration=2.0)
    gate = tmp_path / "gate"
    gate.mkdir()
    (gate / "0").touch()
    monkeypatch.setenv(GATE_ENV, str(gate))  # inherited by the worker processes
    seen: dict = {}
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, protocol="tcp",
                      host="127.0.0.1", dashboard_address=None) as cluster:
        import threading

        with Client(cluster.scheduler_address) as c:  # asked while the workers are idle
            pids = c.run(os.getpid)

        def killer() -> None:  # waits for an event (a chunk on disk), not for a time
            chunks = tmp_path / "sweep" / "w" / "chunks"
            deadline = time.time() + 120
            while time.time() < deadline and not list(chunks.glob("chunk-*.parquet")):
                time.sleep(0.01)
            seen["done_at_kill"] = len(list(chunks.glob("chunk-*.parquet")))
            os.kill(next(iter(pids.values())), 9)   # one worker process dies mid-sweep
            for i in range(spec.n_chunks):
                (gate / str(i)).touch()

        th = threading.Thread(target=killer, daemon=True)
        th.start()
        s = run_sweep(spec, tmp_path, "w", scheduler=cluster.scheduler_address,
                      progress=False, figures=False)
        th.join()
    assert seen["done_at_kill"] == 1 < spec.n_chunks, seen
    t = rows(Path(s["table"]))
    assert t["run"] == list(range(16))


def test_paper_claim_generator_and_modified_output_converge_from_more_starts(tmp_path, capsys):
    out = tmp_path / "o"
    code = main([str(BASIN), "--vary", "x0=-2:2:3", "--vary", "y0=-2:2:3", "--vary",
                 "heading=0,180", "--controller", "baseline,generator+modified",
                 "--chunk", "6", "--out", str(out), "--name", "claim", "--quiet"])
    assert code == 0
    root = out / "sweep" / "claim"
    summary = json.loads((root / "summary.json").read_text())
    base = summary["controllers"]["baseline"]["fraction_converged"]
    gm = summary["controllers"]["generator+modified"]["fraction_converged"]
    assert gm > base, (gm, base)
    assert gm >= 0.8 and base <= 0.3
    text = capsys.readouterr().out
    assert "baseline" in text and "generator+modified" in text
    assert f"{100 * base:.1f} %" in text and f"{100 * gm:.1f} %" in text
    assert (root / "basin.png").stat().st_size > 10_000
    t = rows(root / "results.parquet")
    assert set(t["outcome"]) <= {"converged", "singular_phi", "wrong_direction",
                                 "not_converged", "diverged"}
    conv = [c for c, o in zip(t["convergence_time"], t["outcome"], strict=True)
            if o == "converged"]
    assert conv and all(0 <= c <= 6.0 for c in conv)
    assert all(p is None or p > 0 for p in t["peak_torque"])
