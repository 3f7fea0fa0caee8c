"""Paper 000's experiments (Figs. 4-11) as scenarios: the acceptance bullets of issue 3.

Each scenario is simulated once per session (no files written). The default suite runs
them with the horizon cut to what the claim needs; ``@pytest.mark.slow`` reruns the full
horizons written in the scenario files. Directions and errors are measured here from the
recorded states with plain geometry, not taken from the runtime's own diagnostics.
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

#: Horizons [s] long enough for each claim (the files' own horizons run in the slow tests).
SHORT = {"fig4": 1.0, "fig5": 6.0, "fig8": 4.0, "fig9": 9.0, "fig10": 23.0, "fig11": 18.0}

_CACHE: dict[tuple[str, bool], pf.Run] = {}


def run(name: str, full: bool = False) -> pf.Run:
    """Simulate ``scenarios/paper000/<name>.toml`` once (short horizon unless ``full``)."""
    key = (name, full)
    if key not in _CACHE:
        s = load_scenario(SCEN / f"{name}.toml")
        if not full:
            s["integrator"]["duration"] = min(s["integrator"]["duration"], SHORT[name])
        _CACHE[key] = pf.execute(s)
    return _CACHE[key]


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
    L = s.controller.L
    x = r.result.x
    phi, _ = _heading_and_projection(r)
    circ = s.path.primitive(0)
    y1 = np.hypot(x[:, 0] + L * np.cos(phi) - circ.xf, x[:, 1] + L * np.sin(phi) - circ.yf) \
        - circ.R
    v = pn["r"] / 2 * (x[:, 4] + x[:, 5])
    return y1, v - s.controller.opts.speed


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
    (heading,) = [f for f in r.setup.controller.K.MANIFEST["families"]["circle"]["singular_set"]
                  if f["kind"] == "state"]
    assert ev["factor"] == heading["factor"] and ev["factor_kind"] == "state"
    assert ev["factor_condition"] == heading["condition"]
    assert 0.0 < ev["time"] < 1.0
    for key in ("x0", "y0", "theta_r", "theta_l", "theta_r_dot", "theta_l_dot", "phi_deg"):
        assert math.isfinite(ev["state"][key])
    assert np.all(np.isfinite(r.data))  # stopped cleanly: no NaN in what was recorded


def test_fig5_same_start_completes_and_converges_below_1mm():
    r4, r5 = run("fig4"), run("fig5")
    np.testing.assert_array_equal(r4.setup.x0, r5.setup.x0)  # same start as Fig. 4
    assert r5.result.completed and r5.summary["completed"]
    assert r5.setup.controller.opts.temporary_path and r5.setup.controller.opts.modified_output
    tc = _assert_converged_from(r5)
    assert tc < 5.0
    m = r5.summary["metrics"]
    assert m["temporary_paths"] >= 1 and m["hand_backs"] >= 1
    assert m["peak_torque"] is not None and 0 < m["peak_torque"] < 100.0
    assert m["peak_torque_after_1s"] < 1.0  # "the input torque is reasonably small"


def test_fig8_travels_against_the_desired_direction():
    r = run("fig8")
    assert r.result.completed
    assert not r.setup.controller.opts.temporary_path
    assert not r.setup.controller.opts.modified_output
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
                "peak_torque", "peak_torque_r", "peak_torque_l"):
        assert m[key] is not None and math.isfinite(m[key])
    assert m["final_distance_error"] > 0  # the model error leaves a (small) residual
    assert m["peak_torque"] < 20.0


@pytest.mark.parametrize("name", NAMES)
def test_constraint_residual_stays_below_1e8(name):
    r = run(name)
    K = r.setup.K
    x = r.result.x
    qd = K.forward_dynamics(x[:, :4], x[:, 4:], r.result.u, r.setup.p_plant)[:, :4]
    A = K.constraint_matrix(x[:, :4], r.setup.p_plant)
    resid = np.abs(np.einsum("nij,nj->ni", A, qd)).max()
    assert resid < 1e-8
    assert r.summary["metrics"]["max_constraint_residual"] < 1e-8


@pytest.mark.parametrize("name", NAMES)
def test_scenario_files_name_their_figure_and_readings(name):
    text = (SCEN / f"{name}.toml").read_text()
    fig = re.sub(r"\D", "", name)
    head = "\n".join(line for line in text.splitlines() if line.startswith("#"))
    assert re.search(rf"Fig(s)?\. {fig}\b", head), "comment must name the figure"
    assert "Table 1" in head or "fig4.toml" in head, "comment must give the readings"
    assert "start" in head.lower() or "initial" in head.lower()


@pytest.mark.slow
@pytest.mark.parametrize("name", NAMES)
def test_full_horizon_meets_its_own_expectations(name):
    r = run(name, full=True)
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
