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

import copy
from pathlib import Path

import numpy as np
import pytest

from runtime.config import load_scenario
from runtime.controllers import stepper
from runtime.controllers.path_following import _FIELDS, PathFollowing, SingleRun
from runtime.integrate import simulate
from runtime.path_following.scenario import build

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"
COMPOSITE = {"type": "composite", "start": [0.0, -0.05], "heading_deg": 0.0,
             "segments": [{"kind": "line", "length": 0.6},
                          {"kind": "arc", "radius": 0.5, "angle_deg": 90.0},
                          {"kind": "line", "length": 3.0}]}


def _setups():
    seg = load_scenario(SCEN / "fig5.toml")
    seg["path"] = copy.deepcopy(COMPOSITE)
    seg["initial"].update({"x": 0.0, "y": 0.0, "heading_deg": 10.0, "speed": 0.5})
    seg["controller"].update({"speed": 0.5})
    mon = load_scenario(SCEN / "fig4.toml")
    for sc in (seg, mon):
        sc["integrator"]["duration"] = 1.5
    return [build(seg, "numpy"), build(mon, "numpy")]


def _python_instants(setup, kmax):
    """(k, kind, x at k, memory before k) of the first segment change or stop."""
    ctrl = PathFollowing(setup.K, [setup.member])
    mem = ctrl.initial_memory()
    x = setup.x0.copy()
    h = setup.integrator.control_dt
    for k in range(kmax):
        tau, new, _sample, stops = ctrl.step(k * h, x[None, :], mem)
        if stops:
            return k, "monitor", x, mem
        if new.segment[0] != mem.segment[0]:
            return k, "segment", x, mem
        x = setup.advance(x, tau[0], h, 1)
        mem = new
    raise AssertionError("no decision within the horizon")


@pytest.fixture(scope="module")
def stepped():
    setups = _setups()
    K = setups[0].K
    assert getattr(K, "BACKEND", "numpy") == "numpy" and hasattr(K, "path_following_run")
    ctrls = [PathFollowing(K, [s.member]) for s in setups]
    mems = [c.initial_memory() for c in ctrls]
    n = len(setups)
    kend = setups[0].integrator.n_steps
    h = setups[0].integrator.control_dt
    x = np.array([s.x0 for s in setups])
    mem = np.ascontiguousarray(np.concatenate([m.a for m in mems], axis=1))
    pc = np.array([s.p_ctrl for s in setups])
    pp = np.array([s.p_plant for s in setups])
    sets = np.vstack([stepper.settings(c, m) for c, m in zip(ctrls, mems, strict=True)])
    width = len(x[0]) + len(K.INPUTS) + len(K.PATH_FOLLOWING_LAYOUT["diag"])
    rec = np.zeros((n, kend + 1, width))
    k = np.zeros(n, dtype=np.int_)
    nrec = np.zeros(n, dtype=np.int_)
    last = np.zeros((n, width))
    why = np.zeros(n, dtype=np.intc)
    stopped = K.path_following_run(x, mem, pc, pp, sets, k, kend, h, 1, 1, rec, nrec, last,
                                   why)
    ref = [_python_instants(s, kend) for s in setups]
    return {"K": K, "k": k, "why": why, "x": x, "mem": mem, "ref": ref, "stopped": stopped,
            "nrec": nrec, "kend": kend}


def test_each_row_stops_at_exactly_its_first_decision(stepped):
    stops = stepped["K"].PATH_FOLLOWING_LAYOUT["stops"]
    assert stepped["stopped"] == 2
    for i, (k_ref, kind, _x, _mem) in enumerate(stepped["ref"]):
        assert 0 < k_ref < stepped["kend"] - 1  # inside the call, not at its ends
        assert stepped["k"][i] == k_ref, (i, kind, stepped["k"][i], k_ref)
        assert stops[stepped["why"][i]] == kind
        assert stepped["nrec"][i] == k_ref  # every instant before it recorded, none after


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
