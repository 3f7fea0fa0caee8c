"""The Whipple bicycle (tests/fixtures/constrained_models/bicycle.py): the engine's
constraint stage -- both wheels' rolling rows, the front contact's height as a configuration
constraint with its square root, the pitch it determines, the partition A = [A_d A_i] --
against the geometry written here again in NumPy from the benchmark's description (Meijaard
et al. 2007: steer axis tilted back by lambda, trail c, wheel base w), without the engine.

The bicycle's linearization against the published benchmark is tests/engine/
test_bicycle_linear.py."""

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from derive.mechanics import constraints
from derive.models import load

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "constrained_models"
MODEL = load("bicycle", FIXTURES)
NAMES = [v.name for v in MODEL.coordinates]
P = {prm.name: prm.default for prm in MODEL.params}


def rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def frames(q):
    """(lean frame, rear frame, front frame) of the benchmark's description."""
    x, y, psi, pitch, _, lean, steer, _ = q
    L = rz(psi) @ rx(lean)
    B = L @ ry(pitch)
    H = B @ ry(-P["lam"]) @ rz(steer) @ ry(P["lam"])
    return L, B, H


def front_wheel(q):
    """(centre, spin axis) of the front wheel: it turns with H about the steer axis, which
    meets the ground c ahead of the front contact in the upright reference."""
    L, B, H = frames(q)
    rear = np.array([q[0], q[1], 0.0]) + P["r_R"] * L[:, 2]
    s0 = np.array([P["w"] + P["c"], 0.0, -P["r_R"]])
    centre = rear + B @ s0 + H @ (np.array([P["w"], 0.0, P["r_F"] - P["r_R"]]) - s0)
    return centre, H[:, 1]


def lowest(centre, axis, r):
    down = axis[2] * axis - (axis @ axis) * np.array([0.0, 0.0, 1.0])
    return centre + r * down / np.linalg.norm(down)


def front_height(q):
    return lowest(*front_wheel(q), P["r_F"])[2]


@pytest.fixture(scope="module")
def rows(bicycle_rows):
    return bicycle_rows


def numeric(expr):
    return sp.lambdify([list(MODEL.q), list(MODEL.p)], expr, "numpy")


PV = np.array([prm.default for prm in MODEL.params])


def random_states(count, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q = rng.uniform(-0.6, 0.6, 8)
        q[NAMES.index("theta_b")] = brentq(
            lambda b, q=q: front_height(np.r_[q[:3], b, q[4:]]), -0.5, 0.5)
        yield q


def test_the_rows_are_both_wheels_and_the_front_contact_height(rows):
    assert rows.labels == ("wheel 'rear' longitudinal", "wheel 'rear' lateral",
                           "wheel 'front' longitudinal", "wheel 'front' lateral",
                           "wheel 'front' contact height")
    assert rows.dependent == (NAMES.index("theta_b"),)
    # upright, the frame is level: the benchmark's reference configuration
    assert np.abs(rows.q_reference).max() < 1e-12


def test_the_front_contact_height_is_the_lowest_rim_point(rows):
    f = numeric(rows.f)
    rng = np.random.default_rng(1)
    for _ in range(10):
        q = rng.uniform(-0.8, 0.8, 8)
        assert float(np.ravel(f(q, PV))[0]) == pytest.approx(front_height(q), abs=1e-12)


def test_the_pitch_it_determines_is_the_geometrys(rows):
    """Newton on theta_b with the engine's f and F (what the runtime does) lands where the
    front wheel's lowest point touches the ground; to first order the pitch does not move
    with lean or steer at the upright (the benchmark's linear model has no pitch)."""
    f, F = numeric(rows.f), numeric(rows.F)
    b = NAMES.index("theta_b")
    for q in random_states(5, 2):
        guess = q.copy()
        guess[b] = 0.0
        for _ in range(30):
            guess[b] -= float(np.ravel(f(guess, PV))[0]) / np.asarray(F(guess, PV))[0, b]
        assert guess[b] == pytest.approx(q[b], abs=1e-12)
    grad = np.asarray(F(np.zeros(8), PV), dtype=float).ravel()
    assert abs(grad[b]) > 0.1
    assert np.abs(np.delete(grad, b)).max() < 1e-12


def test_rates_in_ker_A_leave_both_contacts_at_rest(rows):
    """For q' in the null space of the engine's A: the material points of both wheels at
    their contacts have zero velocity (v = c' + Omega x (P - c), differences of the NumPy
    geometry) and the front contact stays on the ground."""
    A = numeric(rows.A)
    h = 1e-7

    def rear_wheel(q):
        L, _, _ = frames(q)
        return np.array([q[0], q[1], 0.0]) + P["r_R"] * L[:, 2], L[:, 1]

    def wheel_frame(q, which):
        L, _, H = frames(q)
        if which == "rear":
            return L @ ry(q[NAMES.index("theta_r")])
        return H @ ry(q[NAMES.index("theta_f")])

    for q in random_states(4, 3):
        Aq = np.asarray(A(q, PV), dtype=float)
        assert np.linalg.matrix_rank(Aq) == 5
        basis = np.linalg.svd(Aq)[2][5:].T
        qd = basis @ np.random.default_rng(4).uniform(-1, 1, 3)
        for which, geometry, r in (("rear", rear_wheel, P["r_R"]),
                                   ("front", front_wheel, P["r_F"])):
            c0, a0 = geometry(q)
            contact = lowest(c0, a0, r)
            vc = (geometry(q + h * qd)[0] - geometry(q - h * qd)[0]) / (2 * h)
            Rd = (wheel_frame(q + h * qd, which) - wheel_frame(q - h * qd, which)) / (2 * h)
            W = Rd @ wheel_frame(q, which).T
            omega = np.array([W[2, 1], W[0, 2], W[1, 0]])
            v = vc + np.cross(omega, contact - c0)
            assert np.abs(v).max() < 1e-7 * max(1.0, np.abs(qd).max()), (which, v)


def test_the_partition_makes_lean_steer_and_rear_wheel_rates_the_speeds(rows):
    dep = constraints.dependent_speeds(MODEL, rows.A, rows.dependent)
    assert [NAMES[i] for i in dep] == ["theta_b", "x", "y", "psi", "theta_f"]
    assert [NAMES[i] for i in range(8) if i not in dep] == ["phi", "delta", "theta_r"]


def test_bodies_written_as_expressions_over_the_solve_budget_are_one_clear_error(rows):
    """bicycle.py (its bodies as expressions, no tree) would need A_d inverted in print, a
    determinant of some 30,000 terms: the engine stops at once, naming A_d's columns and
    the way out (a tree: bicycle_tree.py), instead of expanding for hours."""
    from derive.errors import ModelError

    with pytest.raises(ModelError, match=r"A_d \(the columns of theta_b, x, y, psi, theta_f\)"
                       r".*declare the bodies as a kinematic tree"):
        constraints.null_space(MODEL, rows.A, rows.dependent)
