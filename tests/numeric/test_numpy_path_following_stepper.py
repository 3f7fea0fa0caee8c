"""The NumPy backend's path-following stepper (kernels.py ``path_following_run``, the Python
rendering of the C stepper from the same law description; issue 20, acceptance 3 on NumPy):

* rows that meet a decision inside one multi-instant call stop at exactly that instant --
  a segment end of a composite path and the monitor's stop of fig4 (singular Phi) -- found
  independently by stepping the Python controller (``PathFollowing.step`` and the plant's
  RK4) one instant at a time; the stopped row holds the controller's state and memory there;
* a whole run through the stepper (runtime/controllers/stepper.py:simulate) records what the
  Python loop (runtime/integrate.py:simulate, the controller at every instant) records, to
  the bit, on fig5's temporary paths and modified output.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from stepper_reference import (
    check_each_row_stops_at_its_first_decision,
    decision_setups,
    run_decisions,
)

from runtime.config import load_scenario
from runtime.controllers import stepper
from runtime.controllers.path_following import _FIELDS, PathFollowing, SingleRun
from runtime.integrate import simulate
from runtime.path_following.scenario import build

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"


@pytest.fixture(scope="module")
def stepped():
    setups = decision_setups("numpy")
    K = setups[0].K
    assert getattr(K, "BACKEND", "numpy") == "numpy" and hasattr(K, "path_following_run")
    return run_decisions(setups)


def test_each_row_stops_at_exactly_its_first_decision(stepped):
    check_each_row_stops_at_its_first_decision(stepped)


def test_a_stopped_row_has_the_python_controllers_state_and_memory(stepped):
    for i, (_k, _kind, x_ref, mem_ref) in enumerate(stepped["ref"]):
        np.testing.assert_array_equal(stepped["x"][i], x_ref)
        got, want = stepped["mem"][:, i], mem_ref.a[:, 0]
        for j, name in enumerate(_FIELDS):
            assert got[j] == want[j] or (np.isnan(got[j]) and np.isnan(want[j])), name


@pytest.mark.parametrize("every", [1, 7])
def test_a_run_through_the_stepper_records_what_the_python_loop_records(every):
    sc = load_scenario(SCEN / "fig5.toml")
    sc["integrator"].update({"duration": 4.0, "record_every": every})
    setup = build(sc, "numpy")
    cfg = setup.integrator
    assert stepper.available(setup.K, cfg, single=True)
    assert not stepper.available(setup.K, cfg)  # batches: the array law over the rows
    ctrl = SingleRun(PathFollowing(setup.K, [setup.member]))
    fast = stepper.simulate(setup, ctrl.ctrl)
    slow = simulate(setup.plant, ctrl, setup.x0, ctrl.initial_memory(), cfg, keep_memory=True)
    assert slow.completed and fast.completed
    assert max(m.n_temporary[0] for m in slow.mem) >= 1  # a temporary path was generated
    for f in ("t", "x", "u", "diag", "x_final"):
        np.testing.assert_array_equal(getattr(fast, f), getattr(slow, f), err_msg=f)
    # the memory after the last instant (the stepper's driver gives an instant applied in a
    # multi-instant call the memory at the call's end)
    assert len(fast.mem) == len(slow.mem)
    assert np.array_equal(fast.mem[-1].a, slow.mem[-1].a, equal_nan=True)
