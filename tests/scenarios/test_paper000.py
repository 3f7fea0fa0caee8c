"""Paper 000's experiments (Figs. 4-11) as scenarios: the acceptance bullets of issue 3.

Each scenario is simulated once per session over the horizon its file gives (no files
written; ~12 s for the six). Directions, errors and constraint residuals are measured here
from the recorded states with plain geometry, not taken from the runtime's own diagnostics;
bounds on measured quantities are the measured value within a factor 2 (stated at each).
The fig4 event time is checked against the recorded beta crossing in test_singular_events.
"""

import math
import re
from pathlib import Path

import numpy as np
import pytest

from runtime.config import load_scenario
from runtime.experiments import path_following as pf

ROOT = Path(__file__).resolve().parents[2]
SCEN = ROOT / "scenarios" / "paper000"
NAMES = ("fig4", "fig5", "fig8", "fig9", "fig10", "fig11")

_CACHE: dict[str, pf.Run] = {}


def run(name: str) -> pf.Run:
    """Simulate ``scenarios/paper000/<name>.toml`` once, over its own horizon."""
    if name not in _CACHE:
        _CACHE[name] = pf.execute(load_scenario(SCEN / f"{name}.toml"))
    return _CACHE[name]


def _heading_and_projection(r: pf.Run):
    """Heading phi and its projection on the desired circle's tangent (at the axle)."""
    s = r.setup
    pn = dict(zip(s.K.PARAMS, s.p_plant, strict=True))
    x = r.result.x
    phi = pn["r"] / (2 * pn["b"]) * (x[:, 2] - x[:, 3])
    circ = s.path.primitive(0)
    ex, ey = x[:, 0] - circ.xf, x[:, 1] - circ.yf
    rho = np.hypot(ex, ey)
    sense = 1.0 if circ.ccw else -1.0
    tx, ty = -sense * ey / rho, sense * ex / rho
    return phi, tx * np.cos(phi) + ty * np.sin(phi)


def _errors(r: pf.Run):
    """Look-ahead distance to the desired circle and speed error, from the states."""
    s = r.setup
    pn = dict(zip(s.K.PARAMS, s.p_plant, strict=True))
    L = dict(zip(s.K.PARAMS, s.p_ctrl, strict=True))["L"]
    x = r.result.x
    phi, _ = _heading_and_projection(r)
    circ = s.path.primitive(0)
    y1 = np.hypot(x[:, 0] + L * np.cos(phi) - circ.xf, x[:, 1] + L * np.sin(phi) - circ.yf) \
        - circ.R
    v = pn["r"] / 2 * (x[:, 4] + x[:, 5])
    return y1, v - s.member.options.speed


def _assert_converged_from(r: pf.Run, tol_d=1e-3, tol_v=1e-3):
    m = r.summary["metrics"]
    assert m["converged"], m
    tc = m["convergence_time"]
    assert tc is not None and tc < r.result.t[-1]
    y1, ev = _errors(r)
    after = r.result.t >= tc
    assert after.sum() > 100
    assert np.all(np.abs(y1[after]) < tol_d)
    assert np.all(np.abs(ev[after]) < tol_v)
    assert m["final_distance_error"] < tol_d and m["final_speed_error"] < tol_v
    return tc


def test_fig4_stops_with_a_reported_singular_phi_event():
    r = run("fig4")
    assert not r.result.completed and not r.summary["completed"]
    (ev,) = r.summary["events"]
    assert ev["type"] == "singular_phi"
    # the vanished factor is the manifest's state factor of the circle family: the heading
    # normal to the circle, eq. (27): (x0 - xf) sin(phi) - (y0 - yf) cos(phi) = 0
    (heading,) = [f for f in r.setup.K.MANIFEST["families"]["circle"]["singular_set"]
                  if f["kind"] == "state"]
    assert ev["factor"] == heading["factor"] and ev["factor_kind"] == "state"
    assert ev["factor_condition"] == heading["condition"]
    for key in ("x0", "y0", "theta_r", "theta_l", "theta_r_dot", "theta_l_dot", "heading_deg"):
        assert math.isfinite(ev["state"][key])
    assert np.all(np.isfinite(r.data))  # stopped cleanly: no NaN in what was recorded


def test_fig5_same_start_completes_and_converges_below_1mm():
    r4, r5 = run("fig4"), run("fig5")
    np.testing.assert_array_equal(r4.setup.x0, r5.setup.x0)  # same start as Fig. 4
    assert r5.result.completed and r5.summary["completed"]
    assert r5.setup.member.options.temporary_path and r5.setup.member.options.modified_output
    tc = _assert_converged_from(r5)
    assert tc < 5.0
    m = r5.summary["metrics"]
    assert m["temporary_paths"] >= 1 and m["hand_backs"] >= 1
    # "the input torque is reasonably small": measured 19.2 N m peak (the first instants),
    # 0.186 N m after 1 s; bounds: those values within a factor 2
    assert 19.2 / 2 < m["peak_torque"] < 19.2 * 2
    assert m["peak_torque_after_1s"] < 0.186 * 2


def test_fig8_travels_against_the_desired_direction():
    r = run("fig8")
    assert r.result.completed
    assert not r.setup.member.options.temporary_path
    assert not r.setup.member.options.modified_output
    assert r.setup.path.primitive(0).ccw is False  # CW path
    _, proj = _heading_and_projection(r)
    tail = proj[len(proj) // 2:]
    assert np.all(tail < -0.95)
    assert r.summary["metrics"]["direction"] == "against"


def test_fig9_travels_along_the_desired_direction():
    r8, r9 = run("fig8"), run("fig9")
    np.testing.assert_array_equal(r8.setup.x0, r9.setup.x0)
    _, proj = _heading_and_projection(r9)
    assert proj[0] < 0  # starts reversed
    tail = proj[int(0.8 * len(proj)):]
    assert np.all(tail > 0.95)
    assert r9.summary["metrics"]["direction"] == "along"
    _assert_converged_from(r9)


def test_fig10_starts_inside_and_converges():
    r = run("fig10")
    y1, _ = _errors(r)
    assert y1[0] < -0.5  # inside the circle
    assert r.result.completed
    assert 2.0 in set(r.cols["case"])  # generator case 2 was used
    _assert_converged_from(r)
    _, proj = _heading_and_projection(r)
    assert proj[-1] > 0.99


def test_fig11_heavier_plant_converges_and_reports_errors_and_torques():
    r = run("fig11")
    s = r.setup
    pp = dict(zip(s.K.PARAMS, s.p_plant, strict=True))
    pc = dict(zip(s.K.PARAMS, s.p_ctrl, strict=True))
    for name in ("m_c", "m_w", "I_c", "I_w", "I_m"):
        assert pp[name] == pytest.approx(4 * pc[name])  # +300 % in the plant only
        assert pc[name] == pytest.approx(float(s.K.DEFAULTS[s.K.PARAMS.index(name)]))
    assert r.result.completed
    _assert_converged_from(r)
    m = r.summary["metrics"]
    for key in ("final_distance_error", "final_speed_error", "peak_distance_error",
                "peak_torque", "peak_torque_tau_r", "peak_torque_tau_l"):
        assert m[key] is not None and math.isfinite(m[key])
    # the model error leaves a small residual that the exact model (fig9: 4e-11 m) does not:
    # measured 3.1e-5 m; peak torque measured 2.12 N m. Bounds: measured within a factor 2.
    assert 3.1e-5 / 2 < m["final_distance_error"] < 3.1e-5 * 2
    assert run("fig9").summary["metrics"]["final_distance_error"] < 1e-9
    assert 2.12 / 2 < m["peak_torque"] < 2.12 * 2


@pytest.mark.parametrize("name", NAMES)
def test_recorded_trajectory_satisfies_the_rolling_constraints(name):
    """Eq. (2)-(3) on the integrated states, q' by central differences of the recorded q:
    no side slip x0' sin phi - y0' cos phi = 0 and rolling x0' cos phi + y0' sin phi =
    c b (theta_r' + theta_l'). The bound is the difference quotient's own error,
    h^2/6 max|q'''| with q''' from third differences of the same samples (factor 2)."""
    r = run(name)
    s = r.setup
    pn = dict(zip(s.K.PARAMS, s.p_plant, strict=True))
    c, b = pn["r"] / (2 * pn["b"]), pn["b"]
    q, t = r.result.x[:, :4], r.result.t
    h = 1.0 / s.integrator.control_rate
    np.testing.assert_allclose(np.diff(t), h, rtol=1e-9, atol=0)
    qd = (q[2:] - q[:-2]) / (2 * h)
    qm = q[1:-1]
    phi = c * (qm[:, 2] - qm[:, 3])
    slip = qd[:, 0] * np.sin(phi) - qd[:, 1] * np.cos(phi)
    roll = qd[:, 0] * np.cos(phi) + qd[:, 1] * np.sin(phi) - c * b * (qd[:, 2] + qd[:, 3])
    fd = h**2 / 6 * np.abs(np.diff(q, 3, axis=0)).max(axis=0) / h**3
    assert np.abs(slip).max() <= 2 * (fd[0] + fd[1])
    assert np.abs(roll).max() <= 2 * (fd[0] + fd[1] + c * b * (fd[2] + fd[3]))
    speed = np.abs(c * b * (qd[:, 2] + qd[:, 3])).max()
    assert speed > 0.09  # the robot moved (fig8-11 at 0.1 m/s, fig4-5 at 1 m/s)


@pytest.mark.parametrize("name", NAMES)
def test_scenario_files_name_their_figure_and_readings(name):
    text = (SCEN / f"{name}.toml").read_text()
    fig = re.sub(r"\D", "", name)
    head = "\n".join(line for line in text.splitlines() if line.startswith("#"))
    assert re.search(rf"Fig(s)?\. {fig}\b", head), "comment must name the figure"
    assert "Table 1" in head or "fig4.toml" in head, "comment must give the readings"
    assert "start" in head.lower() or "initial" in head.lower()


@pytest.mark.parametrize("name", NAMES)
def test_full_horizon_meets_its_own_expectations(name):
    r = run(name)
    exp = r.setup.table["expect"]
    m = r.summary["metrics"]
    if exp.get("completed") is not None:
        assert r.summary["completed"] is exp["completed"]
    if exp.get("singular"):
        assert any(e["type"] == "singular_phi" for e in r.summary["events"])
    if exp.get("converged") is not None:
        assert m["converged"] is exp["converged"]
    if exp.get("direction"):
        assert m["direction"] == exp["direction"]
    if exp.get("distance_error_max"):
        assert m["final_distance_error"] < exp["distance_error_max"]
    if exp.get("speed_error_max"):
        assert m["final_speed_error"] < exp["speed_error_max"]
