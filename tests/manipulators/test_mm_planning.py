"""Crack-sealing planning (paper 001 section 3, 6.1) through `python -m runtime.sim`.

Acceptance: the planned motion ends with F at (2, -2) m and E at (1.9, -1.9) m at t = 6 s
within 1 mm, for both platforms; a crack that leaves the arm's reach gives a reported
workspace event.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from mm_helpers import SCENARIOS, kernels, params, scenario

from runtime.config import ScenarioError
from runtime.crack_sealing.curves import QuadraticPath, TimeLaw, WavyCrack
from runtime.crack_sealing.planner import Task, check_reach
from runtime.experiments import crack_sealing_plan
from runtime.sim import main, run_scenario


def _trajectory(out):
    with open(out / "trajectory.csv") as fh:
        header = fh.readline().strip().split(",")
    return header, np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)


@pytest.mark.parametrize("fig", ["fig4", "fig5"])
def test_planned_motion_ends_at_the_papers_final_points(fig, tmp_path):
    summary = run_scenario(SCENARIOS / f"{fig}.toml", tmp_path / fig)
    assert summary["completed"] and summary["events"] == []
    m = summary["metrics"]
    assert m["final_time"] == pytest.approx(6.0, abs=1e-12)
    assert m["final_F_error"] < 1e-3 and m["final_E_error"] < 1e-3
    header, data = _trajectory(tmp_path / fig)
    last = dict(zip(header, data[-1], strict=True))
    assert last["t"] == pytest.approx(6.0)
    assert np.hypot(last["x_F"] - 2.0, last["y_F"] + 2.0) < 1e-3
    assert np.hypot(last["x_E"] - 1.9, last["y_E"] + 1.9) < 1e-3
    # E followed the crack all along (not only at the end)
    e = np.hypot(data[:, header.index("x_E")] - data[:, header.index("x_E_d")],
                 data[:, header.index("y_E")] - data[:, header.index("y_E_d")])
    assert e.max() < 1e-6
    for name in ("paths.png", "snapshots.png", "rates.png", "summary.json"):
        assert (tmp_path / fig / name).is_file()


def test_both_platforms_share_the_mount_point_kinematics(tmp_path):
    """Eq. (2) and (8) are the same constraint: with one l and one F path, one heading."""
    s4 = run_scenario(SCENARIOS / "fig4.toml", tmp_path / "a")
    s5 = run_scenario(SCENARIOS / "fig5.toml", tmp_path / "b")
    assert s4["metrics"]["final_phi_deg"] == pytest.approx(s5["metrics"]["final_phi_deg"],
                                                           abs=1e-6)
    assert s5["metrics"]["peak_steering_deg"] <= 90.0
    assert len(s4["metrics"]["cusp_times"]) == 1  # the platform reverses once (Figs. 4-5)


def test_crack_leaving_the_reach_is_a_workspace_event(tmp_path, capsys):
    sc = scenario("fig4", crack={"amplitude": 0.3})
    out = tmp_path / "wide"
    summary = crack_sealing_plan.run(sc, out, "numpy", False)
    assert summary["completed"] is False
    ev = summary["events"][0]
    assert ev["type"] == "workspace"
    assert 0.0 < ev["time"] < 6.0
    # the reported place is the crack point at the reported time, on the reach limit
    F, E = np.array(ev["platform_point"]), np.array(ev["crack_point"])
    assert np.hypot(*(E - F)) == pytest.approx(ev["reach"][1], abs=1e-9)
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk["completed"] is False and on_disk["events"][0]["type"] == "workspace"
    header, data = _trajectory(out)
    assert data[-1, 0] == pytest.approx(ev["time"], abs=1e-9)
    assert np.all(np.isfinite(data))


def test_workspace_event_through_the_cli(tmp_path, capsys):
    text = (SCENARIOS / "fig5.toml").read_text().replace("amplitude = 0.1", "amplitude = 0.3")
    path = tmp_path / "wide.toml"
    path.write_text(text)
    assert main([str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 1
    assert "beyond the arm's reach" in capsys.readouterr().err


def test_check_reach_finds_the_exact_exit_time():
    """E moves straight away from a fixed-speed F: |E - F| = 0.1 + 0.9 sigma(t)."""
    law = TimeLaw(1.0)
    task = Task(QuadraticPath((0.0, 0.0), (1.0, 0.0), 0.0),
                WavyCrack((0.0, 0.1), (1.0, 1.0), 0.0, 0.0), law)
    ev = check_reach(task, (0.05, 0.65), 1.0)
    # |E - F| = hypot(0, 0.1 + 0.9 sigma) = 0.65 at sigma = 0.6111
    sigma = (0.65 - 0.1) / 0.9
    assert law(ev["time"])[0] == pytest.approx(sigma, abs=1e-9)
    assert check_reach(task, (0.05, 1.5), 1.0) is None


def test_near_stretched_arm_stops_at_the_singularity_and_names_the_cause(tmp_path):
    sc = scenario("fig4", crack={"amplitude": 0.3}, check={"reach_margin": 0.0,
                                                            "singular_tol": 1e-2})
    summary = crack_sealing_plan.run(sc, tmp_path / "s", "numpy", False)
    types = [e["type"] for e in summary["events"]]
    assert types == ["singular", "workspace"]
    assert summary["events"][0]["time"] <= summary["events"][1]["time"]


def test_free_path_of_the_car_like_platform_respects_the_steering_limit(tmp_path):
    """Section 3: a free F path chosen smooth and within the steering limit (here 30 deg)."""
    sc = scenario("fig5", initial={"phi_deg": -60.0, "th1_deg": 150.0},
                  platform_path={"kind": "free", "start": "forward"},
                  check={"steering_limit_deg": 30.0})
    summary = crack_sealing_plan.run(sc, tmp_path / "free", "numpy", False)
    m = summary["metrics"]
    assert summary["completed"], summary["events"]
    assert m["peak_steering_deg"] <= 30.0
    assert m["final_F_error"] < 1e-3 and m["final_E_error"] < 1e-3


def test_steering_limit_violation_is_reported(tmp_path):
    sc = scenario("fig5", check={"steering_limit_deg": 45.0})
    summary = crack_sealing_plan.run(sc, tmp_path / "lim", "numpy", False)
    assert summary["completed"] is False
    assert summary["events"][0]["type"] == "steering_limit"
    assert abs(summary["events"][0]["gamma_deg"]) > 45.0


@pytest.mark.parametrize("changes, key", [
    ({"crack": {"kind": "wavy", "amplitdue": 0.1}}, "crack.amplitdue"),
    ({"crack": {"kind": "points", "points": [[0.0, 0.0], [1.9, -1.9]]}}, "crack.points[0]"),
    ({"plant": {"model": "ddmm", "params": {"l1": -0.3}}}, "plant.params.l1"),
    ({"task": {"duration": 6.0, "end_F": [2.0], "end_E": [1.9, -1.9]}}, "task.end_F"),
])
def test_bad_scenarios_name_the_key(changes, key, tmp_path):
    sc = scenario("fig4")
    sc.update(changes)
    with pytest.raises(ScenarioError, match=key.replace("[", r"\[").replace("]", r"\]")):
        crack_sealing_plan.run(sc, tmp_path / "bad", "numpy", False)
    assert not (tmp_path / "bad").exists()


def test_crack_through_points_is_followed(tmp_path):
    k = kernels("ddmm")
    par = params(k)
    E0 = [0.5 + par["l2"] * np.cos(np.radians(70)), 0.8 + par["l2"] * np.sin(np.radians(70))]
    pts = [E0, [0.9, 0.6], [1.3, -0.5], [1.6, -1.3], [1.9, -1.9]]
    sc = scenario("fig4", crack={"kind": "points", "points": pts})
    summary = crack_sealing_plan.run(sc, tmp_path / "pts", "numpy", False)
    assert summary["completed"], summary["events"]
    assert summary["metrics"]["final_E_error"] < 1e-3
