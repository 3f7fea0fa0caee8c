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
from stepper_reference import (
    COMPOSITE,
    check_each_row_stops_at_its_first_decision,
    decision_setups,
    python_instants,
    run_decisions,
)

from runtime.config import load_scenario
from runtime.controllers import stepper
from runtime.controllers.path_following import PathFollowing
from runtime.path_following.scenario import build

SCEN = ROOT / "scenarios" / "paper000"


def _setups():
    return decision_setups("c")


@pytest.fixture(scope="module")
def stepped(cbuilt):
    cbuilt("wmr")
    setups = _setups()
    if not hasattr(setups[0].K, "path_following_run"):
        pytest.fail("the wmr C backend has no path-following stepper (run `make derive`)")
    return run_decisions(setups)


def test_each_row_stops_at_exactly_its_first_decision(stepped):
    check_each_row_stops_at_its_first_decision(stepped)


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


# -- many rows in one call: the lane block (kernels.c, pf_run_block) --------------------------

def _reference(setup, kmax):
    """As :func:`_python_instants`, or (kmax, "end", x at kmax, memory) when the Python
    controller takes no decision before the horizon."""
    try:
        return python_instants(setup, kmax)
    except AssertionError:
        ctrl = PathFollowing(setup.K, [setup.member])
        mem = ctrl.initial_memory()
        x = setup.x0.copy()
        h = setup.integrator.control_dt
        for k in range(kmax):
            tau, mem, _sample, _stops = ctrl.step(k * h, x[None, :], mem)
            x = setup.advance(x, tau[0], h, 1)
        return kmax, "end", x, mem


def _block_setups():
    """Eleven rows (one lane block of eight and three that lanes take over when their rows
    stop): composite paths whose first segment ends at different instants (starts further
    along the line), fig4's monitor stop, and fig9 runs that meet no decision."""
    segs = []
    for x0 in (0.0, 0.12, 0.25, 0.33, 0.4):
        sc = load_scenario(SCEN / "fig5.toml")
        sc["path"] = copy.deepcopy(COMPOSITE)
        sc["initial"].update({"x": x0, "y": 0.0, "heading_deg": 10.0, "speed": 0.5})
        sc["controller"].update({"speed": 0.5})
        segs.append(sc)
    mon = load_scenario(SCEN / "fig4.toml")
    runs = []
    for y0 in (-1.1, -1.05, -1.15):
        sc = load_scenario(SCEN / "fig9.toml")
        sc["initial"]["y"] = y0
        runs.append(sc)
    order = [segs[0], runs[0], mon, segs[1], runs[1], segs[2], copy.deepcopy(mon), segs[3],
             runs[2], segs[4], copy.deepcopy(mon)]
    for sc in order:
        sc["integrator"]["duration"] = 1.2
    return [build(sc, "c") for sc in order]


def _run(K, setups, rows, threads=1):
    """path_following_run over ``rows`` of ``setups`` in one call, from instant 0."""
    ctrls = [PathFollowing(K, [setups[i].member]) for i in rows]
    mems = [c.initial_memory() for c in ctrls]
    n = len(rows)
    kend = setups[0].integrator.n_steps
    x = np.array([setups[i].x0 for i in rows])
    mem = np.ascontiguousarray(np.concatenate([m.a for m in mems], axis=1))
    sets = np.vstack([stepper.settings(c, m) for c, m in zip(ctrls, mems, strict=True)])
    width = len(x[0]) + len(K.INPUTS) + len(K.PATH_FOLLOWING_LAYOUT["diag"])
    rec = np.zeros((n, kend + 1, width))
    k = np.zeros(n, dtype=np.int_)
    nrec = np.zeros(n, dtype=np.int_)
    why = np.zeros(n, dtype=np.intc)
    K.path_following_run(x, mem, np.array([setups[i].p_ctrl for i in rows]),
                         np.array([setups[i].p_plant for i in rows]), sets, k, kend,
                         setups[0].integrator.control_dt, 1, 1, rec, nrec, None, why,
                         threads=threads)
    return {"x": x, "mem": mem, "k": k, "why": why, "nrec": nrec, "rec": rec, "kend": kend}


@pytest.fixture(scope="module")
def block(cbuilt):
    cbuilt("wmr")
    setups = _block_setups()
    K = setups[0].K
    got = _run(K, setups, list(range(len(setups))))
    got["ref"] = [_reference(s, got["kend"]) for s in setups]
    got["K"], got["setups"] = K, setups
    return got


def test_rows_of_one_lane_block_stop_at_their_own_instants_and_the_others_go_on(block):
    from runtime.controllers.path_following import _FIELDS

    stops = block["K"].PATH_FOLLOWING_LAYOUT["stops"]
    kinds = [r[1] for r in block["ref"]]
    assert {"segment", "monitor", "end"} <= set(kinds)
    assert len({r[0] for r in block["ref"] if r[1] == "segment"}) == 5  # five instants
    for i, (k_ref, kind, x_ref, mem_ref) in enumerate(block["ref"]):
        assert block["k"][i] == k_ref, (i, kind, block["k"][i], k_ref)
        assert stops[block["why"][i]] == kind, (i, stops[block["why"][i]], kind)
        assert block["nrec"][i] == k_ref
        x = block["x"][i]
        assert np.all(np.abs(x - x_ref) <= 1e-12 * np.maximum(1.0, np.abs(x_ref))), i
        got, want = block["mem"][:, i], mem_ref.a[:, 0]
        for j, name in enumerate(_FIELDS):
            assert (np.isnan(got[j]) and np.isnan(want[j])
                    or abs(got[j] - want[j]) <= 1e-12 * max(1.0, abs(want[j]))), (i, name)


def test_a_row_in_a_lane_block_has_the_bits_of_the_row_alone(block):
    """The block's vectorized kernels give exactly the one-row call's numbers."""
    K, setups = block["K"], block["setups"]
    for i in (0, 1, 2, 9):
        alone = _run(K, setups, [i])
        assert alone["k"][0] == block["k"][i]
        assert np.array_equal(alone["x"][0], block["x"][i])
        n = alone["nrec"][0]
        assert np.array_equal(alone["rec"][0, :n], block["rec"][i, :n])


def test_rows_split_over_threads_give_the_same_bits(block):
    """Forty-four rows (four copies of the eleven) over two threads, as on one."""
    from runtime.package.cbackend import STEPPER_PARALLEL_MIN

    K, setups = block["K"], block["setups"]
    rows = list(range(len(setups))) * 4
    assert len(rows) >= STEPPER_PARALLEL_MIN
    one, two = _run(K, setups, rows, threads=1), _run(K, setups, rows, threads=2)
    for key in ("x", "mem", "k", "why", "nrec", "rec"):
        assert np.array_equal(one[key], two[key], equal_nan=key in ("mem", "rec")), key
    assert np.array_equal(one["k"][:len(setups)], block["k"])
