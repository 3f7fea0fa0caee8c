"""The path-following stepper's decision cases, shared by its C and NumPy tests
(tests/ckernels/test_c_path_following_stepper.py and
tests/numeric/test_numpy_path_following_stepper.py).

Two rows that meet a decision inside one multi-instant call: a segment end of a composite path
(fig5's controller on line - arc - line) and the monitor's stop of fig4 (singular Phi). The
instants are found independently, by stepping the Python controller (``PathFollowing.step``
with the backend's RK4 of the plant) one instant at a time.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np

from runtime.config import load_scenario
from runtime.controllers import stepper
from runtime.controllers.path_following import PathFollowing
from runtime.path_following.scenario import build

SCEN = Path(__file__).resolve().parents[1] / "scenarios" / "paper000"
COMPOSITE = {"type": "composite", "start": [0.0, -0.05], "heading_deg": 0.0,
             "segments": [{"kind": "line", "length": 0.6},
                          {"kind": "arc", "radius": 0.5, "angle_deg": 90.0},
                          {"kind": "line", "length": 3.0}]}


def decision_setups(backend: str) -> list:
    """[segment-end row, monitor-stop row], 1.5 s each, on ``backend``."""
    seg = load_scenario(SCEN / "fig5.toml")
    seg["path"] = copy.deepcopy(COMPOSITE)
    seg["initial"].update({"x": 0.0, "y": 0.0, "heading_deg": 10.0, "speed": 0.5})
    seg["controller"].update({"speed": 0.5})
    mon = load_scenario(SCEN / "fig4.toml")
    for sc in (seg, mon):
        sc["integrator"]["duration"] = 1.5
    return [build(seg, backend), build(mon, backend)]


def python_instants(setup, kmax):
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


def run_decisions(setups: list) -> dict:
    """Both rows through one ``path_following_run`` call over the whole horizon, beside the
    Python controller's reference instants."""
    K = setups[0].K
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
    ref = [python_instants(s, kend) for s in setups]
    return {"K": K, "k": k, "why": why, "x": x, "mem": mem, "ref": ref, "stopped": stopped,
            "nrec": nrec, "rec": rec, "kend": kend}


def check_each_row_stops_at_its_first_decision(stepped: dict) -> None:
    """Each row stopped inside the call at its reference instant, for its reason, with every
    instant before it recorded and none after."""
    stops = stepped["K"].PATH_FOLLOWING_LAYOUT["stops"]
    assert stepped["stopped"] == 2
    for i, (k_ref, kind, _x, _mem) in enumerate(stepped["ref"]):
        assert 0 < k_ref < stepped["kend"] - 1  # inside the call, not at its ends
        assert stepped["k"][i] == k_ref, (i, kind, stepped["k"][i], k_ref)
        assert stops[stepped["why"][i]] == kind
        assert stepped["nrec"][i] == k_ref
