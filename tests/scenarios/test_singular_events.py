"""The singular-Phi event of paper 000's Fig. 4, checked against the recorded states.

The vanishing factor of the circle family is the heading normal to the circle, eq. (27):
beta = (y0 - yf) cos(phi) - (x0 - xf) sin(phi) with phi = r/(2b) (theta_r - theta_l).
Both integrator paths must stop where beta crosses zero: RK4 at the control instants through
the monitor, solve_ivp at the root of its det Phi terminal event.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from runtime.config import load_scenario
from runtime.experiments import path_following as pf
from runtime.integrate import StopRun
from runtime.path_following.run import controller

FIG4 = Path(__file__).resolve().parents[2] / "scenarios" / "paper000" / "fig4.toml"


def _beta(setup, q):
    """beta of eq. (27) about the desired circle's centre, by hand from the coordinates."""
    pn = dict(zip(setup.K.PARAMS, setup.p_plant, strict=True))
    q = np.atleast_2d(q)
    phi = pn["r"] / (2.0 * pn["b"]) * (q[:, 2] - q[:, 3])
    circ = setup.path.primitive(0)
    return (q[:, 1] - circ.yf) * np.cos(phi) - (q[:, 0] - circ.xf) * np.sin(phi)


def _heading_factor(setup):
    (f,) = [f for f in setup.K.MANIFEST["families"]["circle"]["singular_set"]
            if f["kind"] == "state"]
    return f


def _fig4(**integrator):
    s = load_scenario(FIG4)
    s["integrator"]["duration"] = 1.0
    s["integrator"].update(integrator)
    if integrator.get("method", "rk4") != "rk4":
        # the monitor loosened so that only the solve_ivp event can stop the run
        s["controller"]["singularity"] = {"factor_min": 1e-12, "cond_max": 1e12}
    return pf.execute(s)


def test_rk4_run_stops_at_the_first_control_instant_after_the_recorded_beta_crossing():
    r = _fig4()
    (ev,) = r.summary["events"]
    assert ev["type"] == "singular_phi" and ev["factor"] == _heading_factor(r.setup)["factor"]
    # beta at every control instant, the stopping state (x_final, at the event time) included
    t = np.append(r.result.t, r.result.t_final)
    beta = _beta(r.setup, np.vstack([r.result.x[:, :4], r.result.x_final[:4]]))
    changed = np.flatnonzero(np.sign(beta) != np.sign(beta[0]))
    assert changed.size, "beta never crossed zero: fig4 would not be singular"
    k = int(changed[0])
    assert k == len(t) - 1  # no recorded instant beyond the first one past the crossing
    # the crossing, linearly interpolated between the two instants that bracket it
    t_cross = t[k - 1] + beta[k - 1] / (beta[k - 1] - beta[k]) * (t[k] - t[k - 1])
    dt = 1.0 / r.setup.integrator.control_rate
    assert 0.0 < ev["time"] - t_cross <= dt
    assert ev["time"] == pytest.approx(t[k], abs=1e-12, rel=0)
    assert ev["reason"] == "det Phi changed sign within a control period"


def test_monitor_flags_a_heading_within_factor_min_of_the_normal_and_not_beyond():
    """factor_min = 1e-3 is the angular distance [rad] to beta = 0 that stops a run: a
    heading 0.5 mrad off the circle's normal is singular, one 2 mrad off is not."""
    r = _fig4()
    ctrl = controller(r.setup)
    pn = dict(zip(r.setup.K.PARAMS, r.setup.p_plant, strict=True))
    c = pn["r"] / (2.0 * pn["b"])
    circ = r.setup.path.primitive(0)

    def stops(delta):
        # robot at (0, -3) about the centre (0, 0): the normal is phi = +-90 deg
        phi = math.pi / 2 + delta
        x = np.array([circ.xf, circ.yf - 3.0, phi / (2 * c), -phi / (2 * c), 1.0, 1.0])
        assert abs(_beta(r.setup, x[:4])[0]) == pytest.approx(3.0 * abs(math.sin(delta)))
        try:
            ctrl.step(0.0, x, ctrl.initial_memory())
        except StopRun as stop:
            return stop.event
        return None

    ev = stops(0.5e-3)
    assert ev is not None and ev["type"] == "singular_phi"
    assert ev["reason"].startswith("normalised factor")
    assert stops(2e-3) is None
    assert stops(-2e-3) is None


def test_solve_ivp_run_reports_the_singular_phi_at_the_beta_root():
    r = _fig4(method="RK45", control_rate=50.0)
    assert not r.summary["completed"]
    (ev,) = r.summary["events"]
    assert ev["type"] == "singular_phi"
    f = _heading_factor(r.setup)
    assert (ev["factor"], ev["factor_kind"], ev["factor_condition"]) == \
        (f["factor"], "state", f["condition"])
    assert ev["family"] == "circle"
    st = ev["state"]
    q_ev = np.array([st["x0"], st["y0"], st["theta_r"], st["theta_l"]])
    # at the root of the event det Phi, hence beta, is zero (solve_ivp's root tolerance)
    assert abs(_beta(r.setup, q_ev)[0]) < 1e-9
    assert abs(ev["det_phi"]) < 1e-9
    # the root lies in the period after the last recorded control instant, and beta had not
    # yet changed sign at any recorded instant
    beta = _beta(r.setup, r.result.x[:, :4])
    assert np.all(np.sign(beta) == np.sign(beta[0]))
    t_last = r.result.t[-1]
    assert t_last < ev["time"] <= t_last + 1.0 / 50.0
    assert math.isfinite(ev["time"]) and "singular decoupling matrix" in ev["message"]
