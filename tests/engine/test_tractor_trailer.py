"""The tractor with one on-axle-hitched passive trailer (derive/models/tractor_trailer.py):
its kinematics, reduced mass matrix and energy, from the generated kernels and the derivation.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from derive.mechanics.planar import canon
from runtime.integrate import rk4_step
from runtime.package.kernels import load

K = load("tractor_trailer")
P = K.DEFAULTS
RNG = np.random.default_rng(7)
STATES = [(RNG.uniform(-3, 3, 4), RNG.uniform(-2, 2, 2)) for _ in range(20)]


@pytest.mark.parametrize("q, eta", STATES[:5])
def test_trailer_heading_rate(q, eta):
    """theta1' = (v / d1) sin(theta0 - theta1): the trailer axle does not slip sideways."""
    qdot = K.forward_dynamics(q, eta, np.zeros(2), P)[:4]
    d1 = P[K.PARAMS.index("d1")]
    assert qdot[3] == pytest.approx(eta[0] / d1 * np.sin(q[2] - q[3]), abs=1e-14)
    assert qdot[:3] == pytest.approx([eta[0] * np.cos(q[2]), eta[0] * np.sin(q[2]), eta[1]],
                                     abs=1e-14)


def test_reduced_mass_matrix_is_the_hand_form(tt):
    """M' = diag(m0 + m1 cos^2 d + (m1 e1^2 + J1) sin^2 d / d1^2, J0 + m0 d0^2), d = th0 - th1,
    exactly (the difference has the canonical form 0) and with nothing left to cancel."""
    m0, J0, d0, m1, J1, d1, e1 = sp.symbols("m0 J0 d0 m1 J1 d1 e1", real=True)
    th0, th1 = sp.symbols("theta0 theta1", real=True)
    d = th0 - th1
    hand = sp.diag(m0 + m1 * sp.cos(d) ** 2 + (m1 * e1**2 + J1) * sp.sin(d) ** 2 / d1**2,
                   J0 + m0 * d0**2)
    assert (tt.M_red - hand).applyfunc(canon) == sp.zeros(2, 2)
    assert not tt.M_red.has(sp.cos(th0), sp.sin(th0))  # no tractor heading left over


@pytest.mark.parametrize("q, eta", STATES[:5])
def test_reduced_mass_matrix_symmetric_positive_definite(q, eta):
    Mr = K.reduced_mass_matrix(q, P)
    assert np.array_equal(Mr, Mr.T)
    assert np.linalg.eigvalsh(Mr).min() > 0


def test_energy_conserved_with_zero_input():
    """No input, no dissipation (the constraint forces do no work): T stays constant over
    5 s of RK4 at h = 1 ms. Measured worst relative drift 9.6e-15; bound 2x that."""
    x = np.array([0.0, 0.0, 0.6, -0.4, 1.2, 0.8])
    tau = np.zeros(2)

    def f(t, x):
        return K.forward_dynamics(x[:4], x[4:], tau, P)

    T0 = K.kinetic_energy(x[:4], x[4:], P)
    worst = 0.0
    for k in range(5000):
        x = rk4_step(f, k * 1e-3, x, 1e-3)
        worst = max(worst, abs(K.kinetic_energy(x[:4], x[4:], P) - T0) / T0)
    assert worst < 2 * 9.6e-15
    assert abs(x[3] - (-0.4)) > 0.1  # the trailer did swing: the test moved something
