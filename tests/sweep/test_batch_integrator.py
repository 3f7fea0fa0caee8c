"""The batch's plant integration is the classical RK4: fourth order in the RK4 step.

With the torque held over a control period (zero-order hold), the state at the control
instants depends on the RK4 step h = period / substeps only through the integration
error, O(h^4): halving h divides the error by about 16. Checked on both kernel backends
(the NumPy path is runtime.integrate.rk4_step, the C path the kernels' one RK4)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runtime.batch import simulate_batch
from runtime.config import load_scenario
from runtime.experiments.path_following import build

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"


@pytest.mark.parametrize("backend", ["numpy", "c"])
def test_batch_rk4_error_falls_as_h_to_the_fourth(backend, cbuilt):
    if backend == "c":
        cbuilt("wmr")
    sc = load_scenario(SCEN / "fig5.toml")
    sc["integrator"].update({"duration": 0.5, "control_rate": 20.0})

    def final(substeps: int) -> np.ndarray:
        s = dict(sc, integrator=dict(sc["integrator"], substeps=substeps))
        (m,) = simulate_batch([build(s, backend)]).members
        assert m.completed
        return m.x_final

    ref = final(64)
    e1, e2 = (np.max(np.abs(final(n) - ref)) for n in (4, 8))  # measured ratio 15.0
    assert e1 > 1e-9  # the test needs a visible integration error
    assert 13 < e1 / e2 < 19
