"""A thinned record is only a thinned trajectory (issue 30, Why 2 and Deliver 3).

Each experiment that integrates a closed loop -- path following (paper 000 Fig. 5), the
crack-sealing control (paper 001 Fig. 6), the spatial tip line and the crack-sealing task on a
square (spatial_mm) and a redundant (mobile_ur5) task -- is run through
``python -m runtime.sim`` twice, in full and with a ``--max-memory`` so small that only every
k-th control instant is recorded: the summaries' metrics are the same numbers (the metrics
are computed at every control instant, whatever is kept), the thinned summary says what was
kept (``integrator.record_every``, ``integrator.recorded_samples``) and both name the kernel
backend they ran on.
"""

from __future__ import annotations

import json

import pytest
import tomllib
from conftest import ROOT

from runtime import sim

#: scenario, horizon [s] (shortened: each run a second or two), --max-memory [MB]
CASES = [("paper000/fig5", 2.0, 0.05), ("paper001/fig6", 2.0, 0.02),
         ("spatial/tip_line", 1.0, 0.02), ("spatial/crack_sealing", 1.0, 0.01),
         ("urdf/mobile_ur5_crack_sealing", 0.5, 0.005)]

#: Metrics that measure the machine, not the run.
TIMINGS = {"wall_time", "total_wall_time"}


def _scenario(tmp_path, name: str, duration: float):
    doc = (ROOT / "scenarios" / f"{name}.toml").read_text()
    assert tomllib.loads(doc)["integrator"]["duration"] > duration  # it is shortened
    lines = [f"duration = {duration}" if ln.split("=")[0].strip() == "duration"
             and in_integrator else ln
             for ln, in_integrator in _with_table(doc.splitlines(), "integrator")]
    path = tmp_path / f"{name.replace('/', '_')}.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def _with_table(lines: list[str], table: str):
    current = ""
    for ln in lines:
        if ln.startswith("["):
            current = ln.strip("[] ").split("]")[0]
        yield ln, current == table


@pytest.mark.parametrize(("name", "duration", "budget"), CASES)
def test_thinned_record_keeps_every_metric(tmp_path, capsys, name, duration, budget):
    scen = _scenario(tmp_path, name, duration)
    full, thin = tmp_path / "full", tmp_path / "thin"
    assert sim.main([str(scen), "--out", str(full), "--quiet"]) == 0
    capsys.readouterr()
    assert sim.main([str(scen), "--out", str(thin), "--quiet", "--max-memory", str(budget)]) == 0
    err = capsys.readouterr().err
    a = json.loads((full / "summary.json").read_text())
    b = json.loads((thin / "summary.json").read_text())
    every = b["integrator"]["record_every"]
    assert every > 1 and a["integrator"]["record_every"] == 1
    # the notice names the budget as given (not "0 MB") and the instant kept
    assert f"{budget * 1e3:.3g} kB" in err and "control instant" in err, err
    assert b["integrator"]["recorded_samples"] < a["integrator"]["recorded_samples"] / 5
    assert a["backend"] == b["backend"] and a["backend"] in ("c", "numpy")
    ma = {k: v for k, v in a["metrics"].items() if k not in TIMINGS}
    mb = {k: v for k, v in b["metrics"].items() if k not in TIMINGS}
    assert ma == mb
    assert ma["steps"] == round(duration * a["integrator"]["control_rate"])


def test_a_peak_between_kept_samples_is_still_the_peak(tmp_path, capsys):
    """Fig. 5's peak speed error (0.61 m/s) is met in its first instants, between the samples
    a record of every 820th instant keeps: computed from that record it would be a fraction
    of it (the bug of issue 30: 0.614 -> 0.021); the metric is the full run's."""
    scen = _scenario(tmp_path, "paper000/fig5", 2.0)
    full, thin = tmp_path / "full", tmp_path / "thin"
    assert sim.main([str(scen), "--out", str(full), "--quiet"]) == 0
    assert sim.main([str(scen), "--out", str(thin), "--quiet", "--max-memory", "0.005"]) == 0
    peak = json.loads((full / "summary.json").read_text())["metrics"]["peak_speed_error"]
    summary = json.loads((thin / "summary.json").read_text())
    rows = (thin / "trajectory.csv").read_text().splitlines()
    j = rows[0].split(",").index("speed_error")
    recorded = max(abs(float(r.split(",")[j])) for r in rows[1:])
    assert summary["integrator"]["record_every"] > 100
    assert recorded < 0.5 * peak
    assert summary["metrics"]["peak_speed_error"] == peak > 0.5
