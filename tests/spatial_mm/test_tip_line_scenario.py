"""scenarios/spatial/tip_line.toml: the spatial manipulator's tip along a straight line in space
while the base drives, by computed torque through the generated kernels; and two variants
whose lines lead into a singular posture, which stop the run with the posture named.

The checks are geometric and read the recorded states, not the controller's own numbers: the
tip (computed here from q and the model's geometry, by hand) stays on its line, converges to
the desired point, F reaches its end and the heading turned; det J of the recorded postures
(by hand: (l r^2/b) l1 l2 sin th3 (l1 cos th2 + l2 cos(th2 + th3))) is small where a variant
stops and names the factor that vanished.
"""

from __future__ import annotations

import copy
import csv
import json
from pathlib import Path

import numpy as np
import pytest

from runtime import sim
from runtime.config import load_scenario
from runtime.experiments import task_line_control

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "spatial" / "tip_line.toml"
TIP = ("x_E", "y_E", "z_E")


def _run(doc_or_path, out: Path) -> tuple[dict, dict[str, np.ndarray]]:
    """Run a scenario file through the CLI's entry (or a scenario dict through the
    experiment); the summary and trajectory.csv's columns by name."""
    if isinstance(doc_or_path, Path):
        summary = sim.run_scenario(doc_or_path, out_dir=out, backend="numpy")
    else:
        summary = task_line_control.run(doc_or_path, out, "numpy", False)
    with (out / "trajectory.csv").open() as fh:
        rows = list(csv.reader(fh))
    cols = {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}
    assert json.loads((out / "summary.json").read_text())["completed"] == summary["completed"]
    return summary, cols


def _tip_by_hand(cols: dict[str, np.ndarray], p: dict[str, float]) -> np.ndarray:
    a, t2, t23 = cols["phi"] + cols["th1"], cols["th2"], cols["th2"] + cols["th3"]
    reach = p["l1"] * np.cos(t2) + p["l2"] * np.cos(t23)
    return np.c_[cols["x_F"] + reach * np.cos(a), cols["y_F"] + reach * np.sin(a),
                 p["h"] + p["l1"] * np.sin(t2) + p["l2"] * np.sin(t23)]


def _line_distance(points, a, b):
    d = (b - a) / np.linalg.norm(b - a)
    rel = points - a
    return np.linalg.norm(rel - np.outer(rel @ d, d), axis=1)


@pytest.fixture(scope="module")
def nominal(tmp_path_factory):
    summary, cols = _run(SCENARIO, tmp_path_factory.mktemp("tip_line") / "out")
    doc = load_scenario(SCENARIO)
    return doc, summary, cols


def test_the_tip_follows_its_straight_line_in_space(nominal):
    doc, summary, cols = nominal
    assert summary["completed"] and not summary["events"]
    tip = _tip_by_hand(cols, summary["params"])
    assert np.abs(tip - np.c_[tuple(cols[n] for n in TIP)]).max() < 1e-8  # csv: 10 digits
    end = np.array([doc["task"]["end"][n] for n in TIP])
    # the line from the tip's start (the planned posture's tip) to task.end
    start = np.array([cols[f"{n}_d"][0] for n in TIP])
    assert np.linalg.norm(end - start) > 0.9  # a long line, up and to the side
    dist = _line_distance(tip, start, end)
    err = np.linalg.norm(tip - np.c_[tuple(cols[f"{n}_d"] for n in TIP)], axis=1)
    late = cols["t"] >= 1.0  # the 1-degree joint offsets decay with e'' + 20 e' + 100 e = 0
    assert err[0] > 5e-3  # the plant starts off the line
    assert err[late].max() < 1e-3 and dist[late].max() < 1e-3
    assert err[-1] < 1e-6  # at rest at the end of the line
    assert summary["metrics"]["max_tip_line_distance"] == pytest.approx(dist.max(), rel=1e-6)


def test_the_base_drives_while_the_tip_tracks(nominal):
    doc, summary, cols = nominal
    F = np.c_[cols["x_F"], cols["y_F"]]
    assert np.linalg.norm(F[-1] - [doc["task"]["end"]["x_F"], doc["task"]["end"]["y_F"]]) < 1e-6
    assert np.ptp(cols["phi"]) > 0.1  # the platform turned towards F's oblique path
    wheel = np.c_[cols["theta_l_dot"], cols["theta_r_dot"]]
    assert np.abs(wheel).max() > 1.0  # [rad/s]: the wheels drove
    # det J (recorded) is the hand form above, and stayed away from zero all the way
    p = summary["params"]
    det = (p["l"] * p["r"] ** 2 / p["b"] * p["l1"] * p["l2"] * np.sin(cols["th3"])
           * (p["l1"] * np.cos(cols["th2"]) + p["l2"] * np.cos(cols["th2"] + cols["th3"])))
    assert np.abs(np.abs(cols["det_J"]) - np.abs(det)).max() <= 1e-8 * np.abs(det).max()
    assert np.abs(det).min() > 0.1 * np.abs(det).max()


def test_figures_are_written(nominal, tmp_path):
    _, summary, _ = nominal
    out = Path(summary["out_dir"])
    for name in ("tip_path.png", "angles.png", "det_J.png", "errors.png"):
        assert (out / name).stat().st_size > 10_000, name


@pytest.mark.parametrize("end_E, factor, word", [
    ((2.1, 0.3, 0.6), "sin(th3)", "stretched"),
    ((0.9, 0.3, 1.0), "cos(th2", "over the shoulder axis"),
], ids=["arm_stretched", "tip_over_the_shoulder_axis"])
def test_a_singular_posture_stops_the_run_and_is_named(tmp_path, end_E, factor, word):
    """A line out of the arm's reach (the arm stretches, sin th3 -> 0), or one over the yaw
    axis (the tip passes over the shoulder, l1 cos th2 + l2 cos(th2 + th3) -> 0): the monitor
    stops the run there and the event names the factor and the posture."""
    doc = copy.deepcopy(load_scenario(SCENARIO))
    doc["task"]["end"].update(dict(zip(TIP, end_E, strict=True)))
    doc["plant"]["initial_offset"] = {}
    summary, cols = _run(doc, tmp_path / "out")
    assert not summary["completed"]
    (ev,) = summary["events"]
    assert ev["type"] == "singular_phi" and ev["family"] == "task"
    assert ev["factor_kind"] == "state" and factor in ev["factor"], (word, ev["factor"])
    assert ev["time"] < doc["task"]["duration"]
    for name in ("th1", "th2", "th3", "x_F", "phi"):  # the posture by coordinate name
        assert f"{name} = " in ev["message"]
    # the recorded posture at the stop is the singular one the factor says
    p = summary["params"]
    th2, th3 = cols["th2"][-1], cols["th3"][-1]
    size = {"sin(th3)": abs(np.sin(th3)),
            "cos(th2": abs(p["l1"] * np.cos(th2) + p["l2"] * np.cos(th2 + th3))}[factor]
    assert size < 0.05
    assert ev["cond_phi"] > 1e3
