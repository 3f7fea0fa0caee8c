"""The Whipple bicycle (tests/fixtures/constrained_models/bicycle_tree.py) linearized about
upright straight-ahead rolling by derive.linearize.linearize on its derivation (the engine's
wheel rows and contact height, S as the named solve of the partition A = [A_d A_i], M', V',
G' by the tree's recursions; complex-step derivatives through the named values) against the
published benchmark, written here without the engine: Meijaard, Papadopoulos, Ruina, Schwab
(2007), Proc. R. Soc. A 463, eq. (A 2)-(A 5),

    M q'' + v C1 q' + (g K0 + v^2 K2) q = 0,   q = (lean, steer),

with the benchmark's M, C1, K0, K2 (its Table 1 parameters, the fixture's; 14 digits) and
the weave and capsize speeds they give, about 4.2924 and 6.0243 m/s. The benchmark's
frame has z down: its steer angle is the fixture's with the opposite sign, so the
comparison is made with q = (phi, -delta).
"""

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from derive.linearize import derived, linearize
from derive.models import load

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "constrained_models"
MODEL = load("bicycle_tree", FIXTURES)
R_R = 0.3  # rear wheel radius (fixture default)

M = np.array([[80.81722, 2.31941332208709], [2.31941332208709, 0.29784188199686]])
C1 = np.array([[0.0, 33.86641391492494], [-0.85035641456978, 1.68540397397560]])
K0 = np.array([[-80.95, -2.59951685249872], [-2.59951685249872, -0.80329488458618]])
K2 = np.array([[0.0, 76.59734589573222], [0.0, 2.65431523794604]])
G = 9.81


def benchmark(v):
    """The benchmark's state matrix of (phi, -delta, phi', -delta')."""
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((2, 2)), np.eye(2)],
                     [-Minv @ (G * K0 + v**2 * K2), -Minv @ (v * C1)]])


@pytest.fixture(scope="module")
def dv(bicycle):
    return bicycle


def lean_steer(dv, v):
    """The fixture's state matrix of (phi, -delta, phi', -delta') at forward speed v."""
    lin = linearize(dv, np.zeros(8), [0.0, 0.0, v / R_R], keep=("phi", "delta"))
    assert lin.states == ("phi", "delta", "phi_dot", "delta_dot", "theta_r_dot")
    assert np.abs(lin.etad).max() < 1e-12  # rolling straight upright is a steady motion
    D = np.diag([1.0, -1.0, 1.0, -1.0])
    # the rear wheel rate neither drives nor is driven by lean and steer at first order
    assert np.abs(lin.A[:4, 4]).max() < 1e-9 and np.abs(lin.A[4, :4]).max() < 1e-9
    return D @ lin.A[:4, :4] @ D


@pytest.mark.parametrize("v", [0.0, 2.0, 4.0, 5.0, 7.5])
def test_lean_and_steer_match_the_benchmark(dv, v):
    ours, ref = lean_steer(dv, v), benchmark(v)
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def _speeds(matrix):
    """(weave, capsize) speeds of a state matrix function of v: where the oscillatory
    pair's real part and the real eigenvalue near zero cross zero."""
    def weave(v):
        return max(e.real for e in np.linalg.eigvals(matrix(v)) if abs(e.imag) > 1e-6)

    def capsize(v):
        return min((e.real for e in np.linalg.eigvals(matrix(v)) if abs(e.imag) < 1e-9),
                   key=abs)

    return brentq(weave, 3.5, 5.0, xtol=1e-13), brentq(capsize, 5.5, 6.5, xtol=1e-13)


def test_weave_and_capsize_speeds_are_the_benchmarks(dv):
    ref = _speeds(benchmark)
    assert ref == pytest.approx((4.2924, 6.0243), abs=1e-4)  # as the paper prints them
    ours = _speeds(lambda v: lean_steer(dv, v))
    assert ours == pytest.approx(ref, abs=1e-9)


def test_a_small_lean_at_a_self_stable_speed_follows_the_linearization(dv):
    """From upright rolling at 5 m/s (between the weave and capsize speeds: self-stable)
    with a lean of 0.02 rad, RK4 on the derivation's reduced dynamics (through its named
    values), the pitch put back on the front contact's constraint after each step: both
    wheels' rolling rows A q' = 0 and the contact height f(q) = 0 stay below 1e-9, and
    after 4 s the lean is the linearization's exp(4 A) x0 to within 5 % of the
    perturbation (the rest is second order), having decayed."""
    from scipy.linalg import expm

    reduced = derived(dv)
    p = np.array([prm.default for prm in MODEL.params])
    names = [v.name for v in MODEL.coordinates]
    A = sp.lambdify([list(MODEL.q), list(MODEL.p)], dv.A, "numpy")
    height = sp.lambdify([list(MODEL.q), list(MODEL.p)], list(dv.holonomic), "numpy")
    lean0, v = 0.02, 5.0
    q = reduced.on_manifold(np.eye(8)[names.index("phi")] * lean0, p).real
    eta = np.array([0.0, 0.0, v / R_R])

    def f(q, eta):
        qd, etad = reduced.rates(q.astype(complex), eta.astype(complex), np.zeros(3), p)
        return qd.real, etad.real

    dt, steps, worst = 2e-2, 200, 0.0  # 4 s
    for _ in range(steps):
        k1 = f(q, eta)
        k2 = f(q + dt / 2 * k1[0], eta + dt / 2 * k1[1])
        k3 = f(q + dt / 2 * k2[0], eta + dt / 2 * k2[1])
        k4 = f(q + dt * k3[0], eta + dt * k3[1])
        q = q + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        eta = eta + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        q = reduced.on_manifold(q, p).real
        rows = np.asarray(A(q, p), dtype=float) @ f(q, eta)[0]
        worst = max(worst, np.abs(rows).max(), np.abs(height(q, p)).max())
    assert worst <= 1e-9
    linear = expm(steps * dt * lean_steer(dv, v)) @ np.array([lean0, 0.0, 0.0, 0.0])
    lean = q[names.index("phi")]
    assert abs(lean - linear[0]) < 0.05 * lean0
