"""Sweep members whose outcome the paper defines, written literally (not from classify()),
and the model-error axis checked against the model's parameter values.

The members run through the sweep's own path (``run_chunk``: apply_values -> build ->
simulate_batch), so the batched controller, the batch RK4 and the outcome rule are all under
test; the expected values come from the paper's figures, not from the code.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from runtime.config import load_scenario
from runtime.experiments.path_following import build
from runtime.sweep.runner import run_chunk
from runtime.sweep.spec import apply_values

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"


def _rows(cols):
    return [dict(zip(cols, vals, strict=True)) for vals in zip(*cols.values(), strict=True)]


def test_fig4_and_fig5_start_singular_without_and_converged_with_the_generator():
    """Paper 000 Fig. 4: from (0, -3) m heading 180 deg at 1 m/s the plain controller hits a
    singular Phi; Fig. 5: with the generator and the modified output it converges."""
    sc = load_scenario(SCEN / "sweep_basin.toml")
    vary = [("x0", [0.0]), ("y0", [-3.0]), ("heading", [180.0])]
    cols = run_chunk(sc, vary, ["baseline", "generator+modified"], 2, 0, "numpy")
    got = {r["controller"]: r for r in _rows(cols)}
    assert got["baseline"]["outcome"] == "singular_phi"
    assert got["baseline"]["event_type"] == "singular_phi"
    # the normal to the circle is crossed within the first 0.03 s (fig4: 0.029 s at 1 kHz)
    assert 0.0 < got["baseline"]["event_time"] < 0.06
    assert got["generator+modified"]["outcome"] == "converged"
    assert got["generator+modified"]["direction"] == "along"
    assert got["generator+modified"]["temporary_paths"] >= 1


def test_fig8_goes_the_wrong_way_and_fig9_the_right_way():
    """Fig. 8: without the generator on the CW path the robot follows the circle against its
    direction; Fig. 9: with the generator and the modified output, along. Horizons: past
    the settling instants of the full runs (0.27 s and 5.96 s, test_paper000) by 2 s."""
    out = {}
    for name, ctl, horizon in (("fig8", "baseline", 2.3), ("fig9", "generator+modified", 8.0)):
        sc = load_scenario(SCEN / f"{name}.toml")
        sc["integrator"]["duration"] = horizon
        (row,) = _rows(run_chunk(sc, [], [ctl], 1, 0, "numpy"))
        out[name] = row
    assert out["fig8"]["outcome"] == "wrong_direction" and out["fig8"]["direction"] == "against"
    assert out["fig9"]["outcome"] == "converged" and out["fig9"]["direction"] == "along"


def test_mass_scale_scales_every_mass_and_inertia_of_the_plant_and_nothing_else():
    """mass_scale = 4 is Fig. 11's +300 %: m_c, m_w, I_c, I_w, I_m of the plant times 4
    (Table 1 values typed in), the geometry and the controller's model unchanged."""
    sc = load_scenario(SCEN / "sweep_model_error.toml")
    s = build(apply_values(sc, {"mass_scale": 4.0}), "numpy")
    plant = dict(zip(s.K.PARAMS, s.p_plant, strict=True))
    ctrl = dict(zip(s.K.PARAMS, s.p_ctrl, strict=True))
    table1 = {"m_c": 9.6, "m_w": 0.5, "I_c": 0.08, "I_w": 0.0016, "I_m": 0.0008,
              "d": 0.05, "b": 0.3, "r": 0.08, "L": 0.2}
    heavier = {"m_c": 38.4, "m_w": 2.0, "I_c": 0.32, "I_w": 0.0064, "I_m": 0.0032,
               "d": 0.05, "b": 0.3, "r": 0.08, "L": 0.2}
    assert plant == pytest.approx(heavier, rel=1e-15, abs=0)
    assert ctrl == pytest.approx(table1, rel=1e-15, abs=0)


def test_model_error_leaves_a_residual_that_the_exact_model_does_not():
    """Same start, generator + modified output: the exact model converges to round-off (the
    closed loop is exactly linear); the 4x heavier plant keeps a residual distance error
    (measured 3.1e-5 m at 30 s; bound: that value within a factor 2)."""
    sc = load_scenario(SCEN / "sweep_model_error.toml")
    cols = run_chunk(sc, [("mass_scale", [1.0, 4.0])], ["generator+modified"], 2, 0, "numpy")
    got = {r["mass_scale"]: r for r in _rows(cols)}
    assert got[1.0]["outcome"] == got[4.0]["outcome"] == "converged"
    assert got[1.0]["final_distance_error"] < 1e-9
    assert 3.1e-5 / 2 < got[4.0]["final_distance_error"] < 3.1e-5 * 2
