"""The runtime knows a robot only through what its model file declares.

tests/fixtures/models/diffdrive.py is wmr's physics with every symbol renamed and the
coordinates, speeds, inputs and parameters in another order. Paper 000's scenarios run on it
give wmr's trajectories and results: any formula or index of wmr typed into runtime/ would
break this.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest

from runtime.batch import simulate_batch
from runtime.config import load_scenario
from runtime.experiments import path_following as pf

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"

#: wmr name -> diffdrive name (coordinates, speeds, inputs, parameters).
NAMES = {"x0": "px", "y0": "py", "theta_r": "ar", "theta_l": "al",
         "theta_r_dot": "v", "theta_l_dot": "u", "tau_r": "tau_right", "tau_l": "tau_left",
         "m_c": "M_body", "m_w": "m_wheel", "I_c": "J_body", "I_w": "J_spin", "I_m": "J_diam",
         "d": "offset", "b": "half_w", "r": "rad", "L": "ell"}

#: Columns that are the same physical quantity on both models.
SAME = ("t", "axle_x", "axle_y", "lookahead_x", "lookahead_y", "heading", "forward_speed",
        "yaw_rate", "speed_error", "y1", "y1_active", "y1_dot_active", "y2_active", "cond_phi",
        "mode", "segment", "case", "a1", "a2", "v1", "v2", "heading_projection")


def _on_diffdrive(sc: dict) -> dict:
    """The scenario with plant.model = "diffdrive" and its parameter overrides renamed."""
    out = copy.deepcopy(sc)
    out["plant"]["model"] = "diffdrive"
    for table in (out["plant"], out.get("controller", {})):
        if table.get("params") is not None:
            table["params"] = {NAMES[k]: v for k, v in table["params"].items()}
    return out


@pytest.fixture(scope="module")
def runs(diffdrive_kernels):
    out = {}
    for name in ("fig4", "fig5", "fig8", "fig9", "fig10", "fig11"):
        sc = load_scenario(SCEN / f"{name}.toml")
        out[name] = (pf.execute(sc), pf.execute(_on_diffdrive(sc)))
    return out


@pytest.mark.parametrize("name", ["fig4", "fig5", "fig8", "fig9", "fig10", "fig11"])
def test_paper000_scenario_gives_the_same_run_on_the_reordered_model(runs, name):
    a, b = runs[name]
    assert a.setup.K.COORDINATES != b.setup.K.COORDINATES  # really another layout
    assert a.summary["completed"] == b.summary["completed"]
    assert len(a.cols["t"]) == len(b.cols["t"]) > 0
    for col in SAME:
        np.testing.assert_allclose(b.cols[col], a.cols[col], atol=1e-9, rtol=1e-9,
                                   err_msg=f"{name}: {col}")
    for wmr_name in (*a.setup.state.names, *a.setup.K.INPUTS):
        np.testing.assert_allclose(b.cols[NAMES[wmr_name]], a.cols[wmr_name], atol=1e-9,
                                   rtol=1e-9, err_msg=f"{name}: {wmr_name}")
    # the speeds are in the other order, so Phi's columns are too: det Phi changes sign
    np.testing.assert_allclose(np.abs(b.cols["det_phi"]), np.abs(a.cols["det_phi"]),
                               atol=1e-9, rtol=1e-9)
    ma, mb = a.summary["metrics"], b.summary["metrics"]
    for key in ("converged", "convergence_time", "direction", "temporary_paths", "hand_backs",
                "mode_switch_times"):
        assert mb[key] == ma[key], f"{name}: {key}"
    for key in ("final_distance_error", "final_speed_error", "peak_torque"):
        assert mb[key] == pytest.approx(ma[key], abs=1e-9, rel=1e-9), f"{name}: {key}"
    assert [e["type"] for e in b.summary["events"]] == [e["type"] for e in a.summary["events"]]
    for ea, eb in zip(a.summary["events"], b.summary["events"], strict=True):
        assert eb["time"] == ea["time"] and eb["reason"] == ea["reason"]
        np.testing.assert_allclose(eb["point"], ea["point"], atol=1e-9)


def test_fig4_singular_event_names_the_reordered_models_own_factor(runs):
    a, b = runs["fig4"]
    (ea,), (eb,) = a.summary["events"], b.summary["events"]
    assert ea["type"] == eb["type"] == "singular_phi"
    assert eb["factor_kind"] == "state"
    assert "px" in eb["factor"] and "x0" in ea["factor"]  # each in its own model's names
    assert set(eb["state"]) == {*b.setup.state.names, "heading_deg"}


def test_batch_of_the_reordered_model_equals_wmr(diffdrive_kernels):
    """The batched path (a sweep's) on both models: same outcomes and metrics."""
    scs = [load_scenario(SCEN / f"{n}.toml") for n in ("fig4", "fig5", "fig8", "fig11")]
    for sc in scs:
        sc["integrator"]["duration"] = 2.0
    a = simulate_batch([pf.build(sc) for sc in scs])
    b = simulate_batch([pf.build(_on_diffdrive(sc)) for sc in scs])
    for ma, mb in zip(a.members, b.members, strict=True):
        assert (mb.outcome, mb.steps, mb.temporary_paths) == (ma.outcome, ma.steps,
                                                             ma.temporary_paths)
        assert mb.convergence_time == ma.convergence_time
        assert mb.peak_torque == pytest.approx(ma.peak_torque, rel=1e-9)
        assert mb.final_distance_error == pytest.approx(ma.final_distance_error, abs=1e-9)
