"""Model-based control of the DDMM (paper 001 eq. 25-27, Figs. 6-7).

Acceptance: under model-based control the end-effector and platform errors fall below 1e-4 m
within 3 s, peak wheel and joint torques are reported in summary.json, and the closed-loop
error matches e'' + Kv e' + Kp e = 0 to 1e-6 with an exact model.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from mm_helpers import SCENARIOS, scenario

from runtime.config import ScenarioError
from runtime.experiments import crack_sealing_control
from runtime.sim import run_scenario


@pytest.fixture(scope="module")
def fig6(tmp_path_factory):
    out = tmp_path_factory.mktemp("fig6")
    return run_scenario(SCENARIOS / "fig6.toml", out), out


def test_errors_fall_below_the_bound_within_3_s(fig6):
    summary, _ = fig6
    m = summary["metrics"]
    assert summary["completed"]
    assert m["initial_F_error"] > 1e-3 and m["initial_E_error"] > 1e-3  # it had work to do
    assert m["F_error_below_bound_after"] <= 3.0
    assert m["E_error_below_bound_after"] <= 3.0
    assert m["max_error_after_3s"] < 2 * 2.9e-9  # measured 2.9e-9 m (bound of the issue: 1e-4)


def test_peak_torques_are_reported(fig6):
    _, out = fig6
    m = json.loads((out / "summary.json").read_text())["metrics"]
    peaks = m["peak_torques"]
    assert set(peaks) == {"tau_l", "tau_r", "tau_1", "tau_2"}
    # Figs. 6-7: wheel torques "within a few N m", arm torques within ~3 N m; measured
    # 2.71, 2.75, 0.64, 0.25 N m: each within a factor 2 of that
    measured = {"tau_l": 2.71, "tau_r": 2.75, "tau_1": 0.64, "tau_2": 0.25}
    for name, v in measured.items():
        assert v / 2 < peaks[name] < 2 * v, name
    assert m["peak_wheel_torque"] == max(peaks["tau_l"], peaks["tau_r"])
    assert m["peak_joint_torque"] == max(peaks["tau_1"], peaks["tau_2"])
    for name in ("wheel_torques.png", "joint_torques.png", "errors.png", "trajectory.csv"):
        assert (out / name).is_file()


def test_closed_loop_error_obeys_the_linear_error_equation(fig6):
    """From rest, e' (0) = 0, so e(t) = e(0) (1 + 6 t) exp(-6 t) for Kp = 36, Kv = 12."""
    summary, out = fig6
    assert summary["metrics"]["exact_model"]
    assert summary["metrics"]["error_model_deviation"] < 2 * 8.4e-14  # measured 8.4e-14
    with open(out / "trajectory.csv") as fh:
        header = fh.readline().strip().split(",")
    data = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    t = data[:, 0]
    e = data[:, [header.index(c) for c in ("e_x_F", "e_y_F", "e_x_E", "e_y_E")]]
    expected = e[0] * ((1 + 6 * t) * np.exp(-6 * t))[:, None]
    assert np.abs(e - expected).max() < 1e-6


def test_an_inexact_model_departs_from_the_linear_error_equation(tmp_path):
    """The check above can fail: a controller that believes m0 = 75 kg (plant 50 kg)."""
    sc = scenario("fig6", controller={"kp": 36.0, "kv": 12.0, "params": {"m0": 75.0}},
                  integrator={"method": "DOP853", "duration": 1.0, "control_rate": 20.0,
                              "feedback": "continuous", "rtol": 1e-9, "atol": 1e-11})
    summary = crack_sealing_control.run(sc, tmp_path / "inexact", "numpy", False)
    assert summary["completed"]
    assert summary["metrics"]["exact_model"] is False
    assert summary["metrics"]["error_model_deviation"] > 1e-5


def test_control_needs_the_ddmm(tmp_path):
    sc = scenario("fig6", plant={"model": "clmm"})
    with pytest.raises(ScenarioError, match="plant.model"):
        crack_sealing_control.run(sc, tmp_path / "x", "numpy", False)
