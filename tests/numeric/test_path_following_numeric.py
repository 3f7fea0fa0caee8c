"""Numeric checks of the path-following runtime (issue 3).

* input-output linearization really linearizes: with an exact model, continuous feedback
  and no switching, y1(t) equals the solution of y1'' + k1 y1' + k2 y1 = 0 to 1e-6 and
  y2(t) that of y2' = -k3 (y2 - y2d);
* the temporary path generator's circles pass through the look-ahead point, are tangent to
  the desired path with its direction, and the shorter-arc candidate is chosen;
* paths (circle, line, composite) and the active-segment tracking;
* the integrator (RK4 order, zero-order hold, StopRun);
* the controller step is pure;
* L = 0 makes Phi singular for every state (eq. 23-24): the run stops at t = 0 naming L.
"""

import copy
import math

import numpy as np
import pytest
from scipy.linalg import expm

from runtime.config import ScenarioError
from runtime.experiments import path_following as pf
from runtime.integrate import IntegratorConfig, StopRun, rk4_step, simulate
from runtime.path_following.run import controller
from runtime.paths import Circle, Line, parse_path
from runtime.temporary_path import GeneratorOptions, generate, is_tangent, remaining_arc

BASE = {
    "kind": "path_following",
    "title": "numeric test",
    "plant": {"model": "wmr"},
    "controller": {"speed": 0.5, "temporary_path": False, "modified_output": False},
    "initial": {"x": 0.05, "y": -1.15, "heading_deg": 10.0, "speed": 0.3},
    "path": {"type": "circle", "center": [0.0, 0.0], "radius": 1.0, "direction": "ccw"},
    "integrator": {"method": "rk4", "duration": 1.5, "control_rate": 1000.0,
                   "feedback": "continuous"},
    "output": {"figures": False},
}


def _scenario(**updates):
    s = copy.deepcopy(BASE)
    for key, value in updates.items():
        if isinstance(value, dict) and key != "path":
            s[key].update(value)
        else:
            s[key] = value
    return s


def _geometric_y1(run, prim):
    """y1 from the recorded states by plain geometry (not the output kernels)."""
    pn = dict(zip(run.setup.K.PARAMS, run.setup.p_ctrl, strict=True))
    c = pn["r"] / (2 * pn["b"])
    x = run.result.x
    phi = c * (x[:, 2] - x[:, 3])
    xl = x[:, 0] + pn["L"] * np.cos(phi)
    yl = x[:, 1] + pn["L"] * np.sin(phi)
    if isinstance(prim, Circle):
        return np.hypot(xl - prim.xf, yl - prim.yf) - prim.R
    A, B, C = prim.constants
    return (A * xl + B * yl + C) / math.hypot(A, B)


def _designed_y1(t, y0, yd0, k1, k2):
    """Solution of y'' + k1 y' + k2 y = 0 from (y0, yd0) at times t."""
    Am = np.array([[0.0, 1.0], [-k2, -k1]])
    h = t[1] - t[0]
    assert np.allclose(np.diff(t), h)
    step = expm(Am * h)  # exact transition over one sample period
    out = np.empty(len(t))
    z = np.array([y0, yd0])
    for i in range(len(t)):
        out[i] = z[0]
        z = step @ z
    return out


def _y1_dot(run, x, prim) -> float:
    """dy1/dt at state ``x`` from the generated output kernel of ``prim``'s family."""
    K = run.setup.K
    entries = K.FAMILIES[prim.family]["output_entries"]
    out = getattr(K, f"{prim.family}_output")(x[:4], x[4:], prim.constants, run.setup.p_ctrl)
    return float(out[entries.index("y1_dot")])


@pytest.mark.parametrize("path", [
    {"type": "circle", "center": [0.0, 0.0], "radius": 1.0, "direction": "ccw"},
    {"type": "line", "point": [0.0, -1.0], "heading_deg": 0.0},
])
def test_input_output_linearization_gives_the_designed_error_dynamics(path):
    run = pf.execute(_scenario(path=path))
    assert run.result.completed
    prim = run.setup.path.primitive(0)
    t = run.result.t
    y1 = _geometric_y1(run, prim)
    # initial y1' from the output kernel at t = 0 (the only kernel value used)
    x0 = run.result.x[0]
    y1d0 = _y1_dot(run, x0, prim)
    k = run.setup.member.gains
    expected = _designed_y1(t, y1[0], y1d0, k.k1, k.k2)
    assert abs(y1[0]) > 0.05, "the test needs a visible initial error"
    assert np.max(np.abs(y1 - expected)) < 1e-6
    # speed output: y2' = -k3 (y2 - y2d)
    pn = dict(zip(run.setup.K.PARAMS, run.setup.p_ctrl, strict=True))
    y2 = pn["r"] / 2 * (run.result.x[:, 4] + run.result.x[:, 5])
    y2_expected = 0.5 + (y2[0] - 0.5) * np.exp(-k.k3 * (t - t[0]))
    assert np.max(np.abs(y2 - y2_expected)) < 1e-6


def _zoh_y1(t, y0, yd0, k1, k2):
    """y1 of the double integrator y1'' = v1 with v1 = -k1 y1' - k2 y1 sampled and held over
    each period (the exact zero-order-hold discretisation)."""
    h = t[1] - t[0]
    Ad, Bd = np.array([[1.0, h], [0.0, 1.0]]), np.array([h * h / 2, h])
    z, out = np.array([y0, yd0]), np.empty(len(t))
    for i in range(len(t)):
        out[i] = z[0]
        z = Ad @ z + Bd * (-k1 * z[1] - k2 * z[0])
    return out


def test_sampled_control_is_the_zero_order_hold_of_the_designed_dynamics():
    """With the torque held over each 1 ms period, y1 departs from the continuous design by
    the zero-order-hold error (5.46e-4 m here) and follows the held double integrator to
    what the drift's change within a period leaves (measured 6.6e-6 m; bound 2x)."""
    run = pf.execute(_scenario(integrator={"feedback": "sampled"}))
    prim = run.setup.path.primitive(0)
    y1 = _geometric_y1(run, prim)
    x0 = run.result.x[0]
    y1d0 = _y1_dot(run, x0, prim)
    t, k1, k2 = run.result.t, run.setup.member.gains.k1, run.setup.member.gains.k2
    continuous = _designed_y1(t, y1[0], y1d0, k1, k2)
    held = _zoh_y1(t, y1[0], y1d0, k1, k2)
    zoh_error = np.max(np.abs(held - continuous))
    assert np.max(np.abs(y1 - held)) < 2 * 6.6e-6
    assert np.max(np.abs(y1 - continuous)) > 0.9 * zoh_error  # not exact: the ZOH error


def test_model_error_breaks_the_exact_linearization():
    """A plant heavier than the controller's model does not follow the designed dynamics."""
    heavy = {"m_c": 4 * 9.6, "I_c": 4 * 0.08}
    run = pf.execute(_scenario(plant={"model": "wmr", "params": heavy},
                               controller={"params": {}}))
    prim = run.setup.path.primitive(0)
    y1 = _geometric_y1(run, prim)
    x0 = run.result.x[0]
    y1d0 = _y1_dot(run, x0, prim)
    g = run.setup.member.gains
    expected = _designed_y1(run.result.t, y1[0], y1d0, g.k1, g.k2)
    assert np.max(np.abs(y1 - expected)) > 1e-3


def test_solve_ivp_with_continuous_feedback_also_linearizes():
    s = _scenario(integrator={"method": "DOP853", "duration": 0.4, "rtol": 1e-11,
                              "atol": 1e-12, "control_rate": 100.0})
    run = pf.execute(s)
    assert run.result.completed
    prim = run.setup.path.primitive(0)
    y1 = _geometric_y1(run, prim)
    x0 = run.result.x[0]
    y1d0 = _y1_dot(run, x0, prim)
    g = run.setup.member.gains
    expected = _designed_y1(run.result.t, y1[0], y1d0, g.k1, g.k2)
    assert np.max(np.abs(y1 - expected)) < 1e-6


def test_zero_lookahead_makes_phi_singular_for_every_state():
    """Eq. (23)-(24): with the wheel-axis centre as output point Phi is always singular."""
    run = pf.execute(_scenario(plant={"model": "wmr", "params": {"L": 0.0}}))
    assert not run.result.completed
    ev = run.result.events[0]
    assert ev["type"] == "singular_phi"
    assert ev["time"] == 0.0
    assert ev["factor"] == "L"


def test_controller_step_is_pure():
    setup = pf.build(_scenario(controller={"temporary_path": True, "modified_output": True},
                               initial={"x": 0.0, "y": -3.0, "heading_deg": 180.0}))
    ctrl = controller(setup)
    x = setup.x0.copy()
    mem = ctrl.initial_memory()
    before = mem.a.copy()
    tau1, mem1, d1 = ctrl.step(0.0, x, mem)
    tau2, mem2, d2 = ctrl.step(0.0, x, mem)
    np.testing.assert_array_equal(tau1, tau2)
    np.testing.assert_array_equal(d1, d2)
    np.testing.assert_array_equal(mem1.a, mem2.a)
    assert mem1 is not mem and mem1.temps == mem2.temps
    np.testing.assert_array_equal(mem.a, before)  # the input memory is untouched
    assert mem.temps[0] is None and mem1.temps[0] is not None
    np.testing.assert_array_equal(x, setup.x0)


# ----------------------------------------------------------------------------- generator

_OPTS = GeneratorOptions()


def _check_temp(prim, px, py, heading=0.0, opts=_OPTS):
    tmp = generate(prim, px, py, heading, opts)
    assert tmp is not None
    assert abs(tmp.circle.project(px, py).distance) < 1e-9, "must pass through P_L"
    assert is_tangent(prim, tmp), "must touch the desired path with its direction"
    return tmp


@pytest.mark.parametrize("ccw", [True, False])
def test_case1_outside_circle(ccw):
    rng = np.random.default_rng(7)
    prim = Circle(0.3, -0.2, 1.0, ccw)
    for _ in range(30):
        ang, rho = rng.uniform(-math.pi, math.pi), rng.uniform(1.6, 6.0)
        px, py = 0.3 + rho * math.cos(ang), -0.2 + rho * math.sin(ang)
        tmp = _check_temp(prim, px, py)
        assert tmp.case == 1
        assert tmp.circle.R == pytest.approx(rho - 1.0 + 0.01)  # R_t = y1 + zeta
        assert tmp.circle.ccw is (not ccw)  # externally tangent: opposite sense
        # the other candidate (mirror image about the line P_f P_L) has the longer arc
        mx = 2 * (px - 0.3) * ((tmp.circle.xf - 0.3) * (px - 0.3) + (tmp.circle.yf + 0.2) * (
            py + 0.2)) / rho**2 + 0.3 - (tmp.circle.xf - 0.3)
        my = 2 * (py + 0.2) * ((tmp.circle.xf - 0.3) * (px - 0.3) + (tmp.circle.yf + 0.2) * (
            py + 0.2)) / rho**2 - 0.2 - (tmp.circle.yf + 0.2)
        other = Circle(mx, my, tmp.circle.R, tmp.circle.ccw)
        assert abs(other.project(px, py).distance) < 1e-9
        d = math.hypot(mx - 0.3, my + 0.2)
        T2 = (0.3 + (mx - 0.3) / d, -0.2 + (my + 0.2) / d)
        assert remaining_arc(other, px, py, *T2) > tmp.sigma0
    assert generate(prim, 0.3 + 1.4, -0.2, 0.0, GeneratorOptions()) is None  # y1 < R/2


@pytest.mark.parametrize("ccw", [True, False])
def test_case2_inside_circle(ccw):
    prim = Circle(0.0, 0.0, 1.0, ccw)
    for px, py in [(0.2, -0.3), (-0.4, 0.1), (0.0, 0.45)]:
        tmp = _check_temp(prim, px, py)
        assert tmp.case == 2
        assert tmp.circle.R == pytest.approx((1.0 + math.hypot(px, py)) / 2)
        assert tmp.circle.ccw is ccw
        assert tmp.sigma0 == pytest.approx(math.pi)
    tmp = _check_temp(prim, 0.0, 0.0, heading=0.3)  # at the centre: R/2, along the heading
    assert tmp.circle.R == pytest.approx(0.5)
    tx, ty = tmp.circle.project(0.0, 0.0).tangent
    assert (tx, ty) == pytest.approx((math.cos(0.3), math.sin(0.3)))


def test_case3_off_a_line():
    rng = np.random.default_rng(8)
    for _ in range(30):
        prim = Line.through(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3))
        nx, ny = -prim.dy, prim.dx
        e = rng.choice([-1, 1]) * rng.uniform(0.6, 4.0)
        s = rng.uniform(-2, 2)
        px = prim.x + s * prim.dx + e * nx
        py = prim.y + s * prim.dy + e * ny
        tmp = _check_temp(prim, px, py)
        assert tmp.case == 3
        assert tmp.circle.R == pytest.approx(abs(e) + 0.01)  # line_gain 1, offset 0.01
        # the chosen tangent point lies ahead along the direction of travel
        ahead = (tmp.tangent_point[0] - px) * prim.dx + (tmp.tangent_point[1] - py) * prim.dy
        assert ahead > 0
        assert tmp.sigma0 < math.pi


def test_generator_hands_back_on_the_desired_path():
    run = pf.execute(_scenario(
        controller={"temporary_path": True, "modified_output": True, "speed": 1.0},
        initial={"x": 0.0, "y": -3.0, "heading_deg": 180.0, "speed": 1.0},
        integrator={"duration": 4.0, "feedback": "sampled"}))
    assert run.result.completed
    mode = run.cols["mode"]
    assert mode[0] == 1 and mode[-1] == 0, "temporary path first, desired path at the end"
    i = int(np.flatnonzero(np.diff(mode))[0]) + 1
    # at hand-back the look-ahead point is on the desired circle (tangent point)
    assert abs(run.cols["y1"][i]) < 5e-3
    assert run.summary["metrics"]["hand_backs"] == 1


# ----------------------------------------------------------------------------- paths

def test_composite_path_is_tangent_continuous_and_tracks_segments():
    path = parse_path({"type": "composite", "start": [0.0, 0.0], "heading_deg": 0.0,
                       "segments": [{"kind": "line", "length": 2.0},
                                    {"kind": "arc", "radius": 1.0, "angle_deg": 90.0},
                                    {"kind": "line", "length": 1.0},
                                    {"kind": "arc", "radius": 0.5, "angle_deg": -180.0}]})
    assert len(path) == 4
    assert path.segments[1].start == pytest.approx((2.0, 0.0))
    assert path.segments[1].end() == pytest.approx((3.0, 1.0))
    assert path.segments[2].end() == pytest.approx((3.0, 2.0))
    assert path.segments[3].primitive.ccw is False
    assert path.segments[3].end() == pytest.approx((4.0, 2.0))
    for a, b in zip(path.segments, path.segments[1:], strict=False):
        assert a.end() == pytest.approx(b.start)
        ta = a.primitive.project(*a.end()).tangent
        tb = b.primitive.project(*b.start).tangent
        assert ta == pytest.approx(tb, abs=1e-12)
    assert path.advance(0, 1.0, 0.1) == 0
    assert path.advance(0, 2.05, 0.1) == 1
    assert path.advance(1, 3.05, 1.2) == 2
    assert path.advance(0, 3.2, 2.5) == 3  # several segments at once
    assert path.advance(3, 10.0, 10.0) == 3  # never beyond the last


def test_line_constants_match_the_signed_distance():
    line = Line.through(1.0, 2.0, math.radians(30))
    A, B, C = line.constants
    for px, py in [(0.0, 0.0), (3.0, -1.0), (1.0, 5.0)]:
        assert A * px + B * py + C == pytest.approx(line.project(px, py).distance)
    assert line.project(1.0 - 0.5, 2.0 + 0.5 * math.sqrt(3)).distance > 0  # left is positive


def test_composite_path_run_follows_segments():
    s = _scenario(
        path={"type": "composite", "start": [0.0, 0.0], "heading_deg": 0.0,
              "segments": [{"kind": "line", "length": 1.5},
                           {"kind": "arc", "radius": 1.0, "angle_deg": 90.0},
                           {"kind": "line", "length": 3.0}]},
        initial={"x": -0.5, "y": 0.1, "heading_deg": 0.0, "speed": 0.5},
        controller={"temporary_path": True, "modified_output": True},
        integrator={"duration": 8.0, "feedback": "sampled"})
    run = pf.execute(s)
    assert run.result.completed
    seg = run.cols["segment"]
    assert list(np.unique(seg)) == [0.0, 1.0, 2.0]
    assert np.all(np.diff(seg) >= 0)
    assert abs(run.cols["y1"][-1]) < 1e-3
    assert run.cols["heading_projection"][-1] > 0.99


# ----------------------------------------------------------------------------- integrator

def test_rk4_is_fourth_order():
    f = lambda t, x: -x  # noqa: E731
    errs = []
    for h in (0.1, 0.05):
        x = np.array([1.0])
        for k in range(int(round(1 / h))):
            x = rk4_step(f, k * h, x, h)
        errs.append(abs(x[0] - math.exp(-1)))
    assert 12 < errs[0] / errs[1] < 20


class _Hold:
    """u = -x sampled every period (zero-order hold)."""

    def step(self, t, x, mem):
        if t >= 0.5 and mem == "stop":
            raise StopRun({"type": "test_stop", "time": t})
        return -x.copy(), mem, np.array([t])


def test_zero_order_hold_matches_the_exact_sampled_solution():
    cfg = IntegratorConfig(duration=1.0, control_rate=10.0, substeps=4)
    res = simulate(lambda t, x, u: u, _Hold(), np.array([1.0]), None, cfg)
    # x' = u_k on each period: x_{k+1} = x_k (1 - h)
    assert res.completed
    assert res.x_final[0] == pytest.approx(0.9**10, rel=1e-12)


def test_stop_run_ends_cleanly():
    cfg = IntegratorConfig(duration=1.0, control_rate=10.0)
    res = simulate(lambda t, x, u: u, _Hold(), np.array([1.0]), "stop", cfg)
    assert not res.completed
    assert res.events == [{"type": "test_stop", "time": 0.5}]
    assert len(res.t) == 5


def test_integrator_table_is_validated():
    with pytest.raises(ScenarioError, match=r"integrator.method = \"euler\""):
        pf.build(_scenario(integrator={"method": "euler"}))
    with pytest.raises(ScenarioError, match=r"integrator.duration = -1.0: must be positive"):
        pf.build(_scenario(integrator={"duration": -1.0}))
