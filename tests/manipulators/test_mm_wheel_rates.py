"""The planned motions of paper 001 (Figs. 4-5) against the paper's kinematics, by finite
differences of the recorded postures: q' = S(q) v with the paper's S (eq. 3, 21 for the DDMM;
eq. 9, 11 for the CLMM), the no-side-slip constraint (eq. 2, 8) and, for the CLMM, the front
wheel's rate and steering angle (eq. 9: x_F' = omega r cos(phi + gamma), y_F' = omega r
sin(phi + gamma), phi' = omega r sin(gamma) / l).
"""

from __future__ import annotations

import numpy as np
import pytest
from mm_helpers import paper_null_space, scenario

from runtime.crack_sealing.planner import plan, reach_limits
from runtime.crack_sealing.scenario import build_setup
from runtime.experiments import crack_sealing_plan
from runtime.integrate import parse_integrator

RATE = 400.0  # [Hz] recorded samples
#: Largest central-difference error at RATE relative to the peak rate, measured 6.4e-6 (the
#: truncation h^2/6 |q'''| of the difference quotient); bound = 2x measured.
FD_REL = 1.3e-5


def _plan(fig):
    sc = scenario(fig, integrator={"control_rate": RATE})
    setup = build_setup(sc, "numpy")
    cfg = parse_integrator(sc["integrator"])
    chk = setup.check
    pl = plan(setup.kernels, setup.p, setup.q0, setup.task, cfg,
              reach_limits(setup.kernels, setup.p),
              chk["reach_margin"], chk["singular_tol"], chk["clik_gain"])
    assert not pl.events, pl.events
    return setup, pl


def _central(pl):
    """(q, q') at the interior samples: q' by central differences of the recorded q."""
    h = np.diff(pl.t)
    assert np.allclose(h, 1.0 / RATE, rtol=1e-9, atol=0)
    qd = (pl.q[2:] - pl.q[:-2]) / (2.0 / RATE)
    return pl.q[1:-1], qd, pl.v[1:-1]


@pytest.mark.parametrize("fig", ["fig4", "fig5"])
def test_recorded_postures_move_as_the_papers_null_space_says(fig):
    setup, pl = _plan(fig)
    q, qd, v = _central(pl)
    model = "ddmm" if fig == "fig4" else "clmm"
    assert setup.model == model
    want = np.einsum("nij,nj->ni", np.array([paper_null_space(model, qi, setup.params)
                                             for qi in q]), v)
    err = np.abs(qd - want).max(axis=0)
    peak = np.abs(want).max(axis=0)
    assert np.all(err <= FD_REL * np.maximum(peak, 1.0)), (err, peak)
    # no side slip of G, eq. (2)/(8), on the recorded states: x_F' sin phi - y_F' cos phi +
    # l phi' = 0
    slip = qd[:, 0] * np.sin(q[:, 2]) - qd[:, 1] * np.cos(q[:, 2]) + setup.params["l"] * qd[:, 2]
    assert np.abs(slip).max() < FD_REL * peak[:2].max()  # measured 7.2e-6


def test_front_wheel_rate_and_steering_reproduce_the_recorded_motion():
    setup, pl = _plan("fig5")
    par = setup.params
    extra = crack_sealing_plan.platform_extras(setup.kernels, setup.p, pl)
    omega, gamma = extra["omega"], extra["gamma"]
    q, qd, _ = _central(pl)
    om, ga = omega[1:-1], gamma[1:-1]
    speed = om * par["r"]
    want = np.column_stack([speed * np.cos(q[:, 2] + ga), speed * np.sin(q[:, 2] + ga),
                            speed * np.sin(ga) / par["l"]])
    peak = np.abs(want).max()
    assert peak > 0.3  # the platform really drove and turned
    # a 1 % error in omega would be 1e-2 of the peak, ~800x beyond the bound
    np.testing.assert_allclose(qd[:, :3], want, rtol=0, atol=FD_REL * peak)
