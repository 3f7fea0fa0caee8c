"""The compiled path-following stepper (kernels.c, "Path-following stepper"; issue 20,
acceptance 3): rows that meet a decision inside one multi-instant call stop at exactly that
instant, with the state and memory the Python controller has there, while the other rows
go on to the end of the call.

The instants are found independently, by stepping the Python controller
(``PathFollowing.step`` with the compiled RK4 of the plant) one instant at a time: the first
instant whose decision moves the active segment of a composite path, and the instant at which
the monitor stops fig4 (singular Phi).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
from ck_helpers import ROOT

from runtime.config import load_scenario
from runtime.controllers import stepper
from runtime.controllers.path_following import PathFollowing
from runtime.path_following.scenario import build

SCEN = ROOT / "scenarios" / "paper000"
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
    return [build(seg, "c"), build(mon, "c")]


def _python_instants(setup, kmax):
    """States, memories and decisions of the Python controller, instant by instant, until
    the first segment change or stop: (k, kind, x at k, memory before k)."""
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
def stepped(cbuilt):
    cbuilt("wmr")
    setups = _setups()
    K = setups[0].K
    if not hasattr(K, "path_following_run"):
        pytest.fail("the wmr C backend has no path-following stepper (run `make derive`)")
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
            "nrec": nrec, "rec": rec, "kend": kend}


def test_each_row_stops_at_exactly_its_first_decision(stepped):
    stops = stepped["K"].PATH_FOLLOWING_LAYOUT["stops"]
    assert stepped["stopped"] == 2
    for i, (k_ref, kind, _x, _mem) in enumerate(stepped["ref"]):
        assert 0 < k_ref < stepped["kend"] - 1  # inside the call, not at its ends
        assert stepped["k"][i] == k_ref, (i, kind, stepped["k"][i], k_ref)
        assert stops[stepped["why"][i]] == kind
        assert stepped["nrec"][i] == k_ref  # every instant before it recorded, none after


def test_a_stopped_row_has_the_python_controllers_state_and_memory(stepped):
    from runtime.controllers.path_following import _FIELDS

    for i, (_k, _kind, x_ref, mem_ref) in enumerate(stepped["ref"]):
        x = stepped["x"][i]
        assert np.all(np.abs(x - x_ref) <= 1e-12 * np.maximum(1.0, np.abs(x_ref)))
        got = stepped["mem"][:, i]
        want = mem_ref.a[:, 0]
        for j, name in enumerate(_FIELDS):
            if np.isnan(want[j]):
                assert np.isnan(got[j]), name
            else:
                assert abs(got[j] - want[j]) <= 1e-12 * max(1.0, abs(want[j])), name


def test_the_stepper_records_what_the_python_loop_records(stepped):
    """Row 0's recorded states equal the Python controller's up to the stop."""
    from runtime.path_following.run import simulate_setup

    setup = _setups()[0]
    setup.integrator = type(setup.integrator)(**{**vars(setup.integrator),
                                                 "duration": stepped["k"][0] * 1e-3})
    res = simulate_setup(setup)
    n = stepped["nrec"][0]
    x = stepped["rec"][0, :n, :len(setup.x0)]
    assert np.all(np.abs(x - res.x[:n]) <= 1e-12 * np.maximum(1.0, np.abs(res.x[:n])))
