"""The generic crack-sealing kind against paper 001's own controller (issue 29, item 4).

kind = "crack_sealing_task" on the DDMM, with paper 001 Fig. 6's tables (scenarios/paper001/
fig6.toml: the same posture, offsets, paths, crack, gains and integrator), computes eta'* =
J^-1 (x''* - J' eta) and tau = M' eta'* + V' (runtime/controllers/task_square.py); the
paper's kind computes tau = J^T (Mbar x''* + Vbar) (eq. 25-26, runtime/crack_sealing/
control.py). With Mbar = J^-T M' J^-1 and Vbar = J^-T V' - Mbar J' eta the two are one law,
so the recorded motions agree to the csv's ten digits and the torques to 1e-9.
"""

from __future__ import annotations

import copy
import csv
from pathlib import Path

import numpy as np

from runtime.config import load_scenario
from runtime.experiments import crack_sealing_control, crack_sealing_task

FIG6 = Path(__file__).resolve().parents[2] / "scenarios" / "paper001" / "fig6.toml"


def _columns(path: Path) -> dict[str, np.ndarray]:
    rows = list(csv.reader(path.open()))
    return {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}


def test_the_generic_kind_reproduces_paper_001_fig6_on_the_ddmm(tmp_path):
    doc = load_scenario(FIG6)
    off = doc["plant"]["initial_offset"]
    generic = {
        "kind": "crack_sealing_task",
        "plant": {"model": "ddmm", "initial_offset": {
            "x_F": off["dx_F"], "y_F": off["dy_F"], "phi_deg": off["dphi_deg"],
            "th1_deg": off["dth1_deg"], "th2_deg": off["dth2_deg"]}},
        "initial": doc["initial"],
        "task": {"duration": doc["task"]["duration"], "base": ["x_F", "y_F"],
                 "tip": ["x_E", "y_E"], "end_base": doc["task"]["end_F"],
                 "end_tip": doc["task"]["end_E"]},
        "platform_path": doc["platform_path"], "crack": doc["crack"],
        "controller": doc["controller"], "integrator": doc["integrator"],
    }
    a = crack_sealing_task.run(copy.deepcopy(generic), tmp_path / "generic", "numpy")
    b = crack_sealing_control.run(copy.deepcopy(doc), tmp_path / "paper", "numpy", False)
    assert a["completed"] and b["completed"] and not a["metrics"]["redundant"]
    A, B = _columns(tmp_path / "generic" / "trajectory.csv"), _columns(tmp_path / "paper" /
                                                                        "trajectory.csv")
    assert np.array_equal(A["t"], B["t"])
    for n in ("x_F", "y_F", "phi", "th1", "th2", "x_E", "y_E"):
        assert np.abs(A[n] - B[n]).max() <= 1e-9 * max(1.0, np.abs(B[n]).max()), n
    for n in ("tau_l", "tau_r", "tau_1", "tau_2"):
        assert np.abs(A[n] - B[n]).max() < 1e-9, n
    assert a["metrics"]["tip_error_below_bound_after"] == b["metrics"]["E_error_below_bound_after"]
