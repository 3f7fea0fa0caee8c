"""The Whipple bicycle (tests/fixtures/constrained_models/bicycle.py) linearized about
upright straight-ahead rolling by derive.linearize.linearize_numeric (the engine's wheel
rows and contact height, A_d solved at each state, Kane's equations assembled numerically,
complex-step derivatives) against the published benchmark, written here without the engine:
Meijaard, Papadopoulos, Ruina, Schwab (2007), Proc. R. Soc. A 463, eq. (A 2)-(A 5),

    M q'' + v C1 q' + (g K0 + v^2 K2) q = 0,   q = (lean, steer),

with the benchmark's M, C1, K0, K2 (its Table 1 parameters, the fixture's) and its weave and
capsize speeds v_w = 4.292382799920155, v_c = 6.024262155444138 m/s. The benchmark's
frame has z down: its steer angle is the fixture's with the opposite sign, so the
comparison is made with q = (phi, -delta).
"""

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from derive.linearize import _Assembly, linearize_numeric
from derive.mechanics import constraints
from derive.mechanics.planar import trig_form
from derive.mechanics.trigform import choose
from derive.models import load

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "constrained_models"
MODEL = load("bicycle", FIXTURES)
R_R = 0.3  # rear wheel radius (fixture default)

M = np.array([[80.81722, 2.31941332208709], [2.31941332208709, 0.29784188199686]])
C1 = np.array([[0.0, 33.86641391492494], [-0.85035641456978, 1.68540397397560]])
K0 = np.array([[-80.95, -2.59951685249872], [-2.59951685249872, -0.80329488458618]])
K2 = np.array([[0.0, 76.59734589573222], [0.0, 2.65431523794604]])
G = 9.81
V_WEAVE, V_CAPSIZE = 4.292382799920155, 6.024262155444138


def benchmark(v):
    """The benchmark's state matrix of (phi, -delta, phi', -delta')."""
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((2, 2)), np.eye(2)],
                     [-Minv @ (G * K0 + v**2 * K2), -Minv @ (v * C1)]])


@pytest.fixture(scope="module")
def assembly():
    with trig_form(choose(MODEL)):
        return _Assembly(MODEL, constraints.all_constraints(MODEL))


def lean_steer(assembly, v):
    """The fixture's state matrix of (phi, -delta, phi', -delta') at forward speed v."""
    lin = linearize_numeric(MODEL, np.zeros(8), [0.0, 0.0, v / R_R], keep=("phi", "delta"),
                            assembly=assembly)
    assert lin.states == ("phi", "delta", "phi_dot", "delta_dot", "theta_r_dot")
    assert np.abs(lin.etad).max() < 1e-12  # rolling straight upright is a steady motion
    D = np.diag([1.0, -1.0, 1.0, -1.0])
    # the rear wheel rate neither drives nor is driven by lean and steer at first order
    assert np.abs(lin.A[:4, 4]).max() < 1e-9 and np.abs(lin.A[4, :4]).max() < 1e-9
    return D @ lin.A[:4, :4] @ D


@pytest.mark.parametrize("v", [0.0, 2.0, 4.0, 5.0, 7.5])
def test_lean_and_steer_match_the_benchmark(assembly, v):
    ours, ref = lean_steer(assembly, v), benchmark(v)
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def test_weave_and_capsize_speeds_are_the_benchmarks(assembly):
    def weave(v):  # the largest real part of the oscillatory pair
        ev = np.linalg.eigvals(lean_steer(assembly, v))
        return max(e.real for e in ev if abs(e.imag) > 1e-6)

    def capsize(v):  # the real eigenvalue near zero
        ev = np.linalg.eigvals(lean_steer(assembly, v))
        return min((e.real for e in ev if abs(e.imag) < 1e-9), key=abs)

    assert brentq(weave, 3.5, 5.0, xtol=1e-12) == pytest.approx(V_WEAVE, abs=1e-7)
    assert brentq(capsize, 5.5, 6.5, xtol=1e-12) == pytest.approx(V_CAPSIZE, abs=1e-7)
