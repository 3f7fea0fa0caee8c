"""The C and NumPy backends give the same runs: states and torques to 1e-12 of each column's
peak on every paper-000 scenario (shortened), and the same trajectory.csv (written to 10
significant digits) on the other scenarios."""

from __future__ import annotations

import copy
import csv
from pathlib import Path

import numpy as np
import pytest
from ck_helpers import ROOT

from runtime.config import load_scenario

SCENARIOS = sorted((ROOT / "scenarios").rglob("*.toml"))


def _kind(path: Path) -> str:
    return str(load_scenario(path).get("kind"))


@pytest.mark.parametrize("path", [p for p in SCENARIOS if _kind(p) == "path_following"],
                         ids=lambda p: p.relative_to(ROOT / "scenarios").as_posix())
def test_path_following_backends_agree(cbuilt, path):
    from runtime.experiments import path_following as pf

    cbuilt("wmr")
    sc = copy.deepcopy(load_scenario(path))
    sc["integrator"]["duration"] = min(float(sc["integrator"]["duration"]), 0.4)
    a, b = pf.execute(sc, "numpy"), pf.execute(sc, "c")
    assert getattr(b.setup.K, "BACKEND", "") == "c"
    assert a.summary["completed"] == b.summary["completed"]
    assert [e.get("type") for e in a.result.events] == [e.get("type") for e in b.result.events]
    xa = np.c_[a.result.x, a.result.u]
    xb = np.c_[b.result.x, b.result.u]
    assert xa.shape == xb.shape
    scale = np.max(np.abs(xa), axis=0)
    assert np.all(np.abs(xa - xb) <= 1e-12 * scale), np.max(np.abs(xa - xb) / scale)


def _csv(path: Path) -> np.ndarray:
    rows = list(csv.reader(path.open()))[1:]
    return np.array([[float(x) if x not in ("", "nan") else np.nan for x in r] for r in rows])


@pytest.mark.parametrize("path", [p for p in SCENARIOS if _kind(p) != "path_following"],
                         ids=lambda p: p.relative_to(ROOT / "scenarios").as_posix())
def test_other_scenarios_backends_agree(cbuilt, path, tmp_path, monkeypatch):
    from runtime import sim

    monkeypatch.setenv("MPLBACKEND", "Agg")
    doc = load_scenario(path)
    model = doc.get("plant", {}).get("model") if isinstance(doc.get("plant"), dict) else None
    if model:
        cbuilt(model)
    out = {b: tmp_path / b for b in ("numpy", "c")}
    summ = {b: sim.run_scenario(path, out_dir=out[b], backend=b) for b in out}
    assert summ["numpy"].get("completed") == summ["c"].get("completed")
    for f in sorted(out["numpy"].glob("*.csv")):
        a, b = _csv(f), _csv(out["c"] / f.name)
        assert a.shape == b.shape, f.name
        if a.size:
            scale = np.nanmax(np.abs(a), axis=0)
            scale[scale < 1e-9] = np.inf  # round-off level columns carry no relative accuracy
            ok = (np.abs(a - b) <= 1e-9 * scale) | (np.isnan(a) & np.isnan(b))
            assert ok.all(), f.name
