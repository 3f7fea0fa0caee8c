"""The rolling disc (derive/models/rolling_disc.py) against references written without the
engine: sympy.physics.mechanics' KanesMethod on the classical minimal formulation, the
steady-turning condition from Newton-Euler, and energy along RK4 runs.

KanesMethod reference (the textbook disc, e.g. Kane & Levinson, Dynamics: Theory and
Applications, sec. 6.?; sympy's own rolling-disc example): frames Y = N rotated by psi about
N.z, L = Y by theta about Y.x, R = L by phi about L.y; the contact point C at rest, the centre
D = C + r L.z with v_D = v2pt(C, N, R) (rolling without slipping), speeds u = (psi', theta',
phi'), gravity -m g N.z at D. Its M_K u' = f_K gives M' = M_K and V' + G' = -f_K.
"""

import functools

import numpy as np
import pytest
import sympy as sp
from sympy.physics import mechanics as me

from runtime.package.kernels import load

K = load("rolling_disc")
P = K.DEFAULTS  # m, r, g


@functools.cache
def kane_disc():
    """(M_K, f_K) as functions of (q = (psi, theta, phi), u, (m, r, g))."""
    q1, q2, q3 = me.dynamicsymbols("q1 q2 q3")
    u1, u2, u3 = me.dynamicsymbols("u1 u2 u3")
    m, r, g = sp.symbols("m r g", positive=True)
    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", (q1, N.z))
    L = Y.orientnew("L", "Axis", (q2, Y.x))
    R = L.orientnew("R", "Axis", (q3, L.y))
    kd = [q1.diff() - u1, q2.diff() - u2, q3.diff() - u3]
    to_u = {q1.diff(): u1, q2.diff(): u2, q3.diff(): u3}
    R.set_ang_vel(N, R.ang_vel_in(N).subs(to_u))
    C = me.Point("C")
    C.set_vel(N, 0)
    D = C.locatenew("D", r * L.z)
    D.v2pt_theory(C, N, R)
    disc = me.RigidBody("disc", D, R, m, (me.inertia(L, m * r**2 / 4, m * r**2 / 2,
                                                   m * r**2 / 4), D))
    kane = me.KanesMethod(N, q_ind=[q1, q2, q3], u_ind=[u1, u2, u3], kd_eqs=kd)
    kane.kanes_equations([disc], [(D, -m * g * N.z)])
    args = [q1, q2, q3, u1, u2, u3, m, r, g]
    return (sp.lambdify(args, kane.mass_matrix, "numpy"),
            sp.lambdify(args, kane.forcing, "numpy"))


def states(count, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q = rng.uniform(-1.2, 1.2, 5)
        yield q, rng.uniform(-2, 2, 3), P * rng.uniform(0.8, 1.2, 3)


def _kane(q, eta, p):
    mass, forcing = kane_disc()
    args = (*q[2:], *eta, *p)
    return np.array(mass(*args), dtype=float), np.array(forcing(*args), dtype=float).ravel()


def test_M_V_G_and_forward_dynamics_match_kanes_method():
    for q, eta, p in states(6, 1):
        MK, fK = _kane(q, eta, p)
        _, fK0 = _kane(q, eta, p * [1, 1, 0])  # no gravity: the velocity terms alone
        scale = np.abs(MK).max()
        np.testing.assert_allclose(K.reduced_mass_matrix(q, p), MK, rtol=0, atol=1e-10 * scale)
        np.testing.assert_allclose(K.reduced_bias(q, eta, p), -fK0, rtol=0,
                                   atol=1e-10 * np.abs(fK0).max())
        G = -(fK - fK0)
        np.testing.assert_allclose(K.reduced_gravity(q, p), G, rtol=0,
                                   atol=1e-10 * np.abs(G).max())
        tau = np.random.default_rng(2).uniform(-1, 1, 3)
        etad = np.linalg.solve(MK, fK + tau)
        np.testing.assert_allclose(K.forward_dynamics(q, eta, tau, p)[5:], etad, rtol=1e-10,
                                   atol=1e-10 * np.abs(etad).max())


def steady_spin(theta, omega, p):
    """Spin rate phi' of steady turning at lean theta and heading rate omega (closed form).

    Newton-Euler about the centre D of the disc turning steadily (theta' = 0, psi' = Omega,
    phi' = s): the contact point circles at radius Y = r s / Omega, the centre's acceleration
    is horizontal, the contact force F = m a_D + m g e_z; with the axial and diametral moments
    A = m r^2/2, B = m r^2/4 and omega_3 = Omega sin theta + s, the angular momentum turns at
    Omega: Omega e_z x H = (P - D) x F reads
        -Omega cos theta (A omega_3 - B Omega sin theta)
            = m r (g sin theta + cos theta Omega^2 (r sin theta + Y)),
    linear in s. For a large circle (R = Y, v = Omega R) it is the textbook
    tan theta = -(3/2) v^2 / (g R): a rolling coin leans into its turn.
    """
    m, r, g = p
    A, B = m * r**2 / 2, m * r**2 / 4
    st, ct = np.sin(theta), np.cos(theta)
    return -(m * r * g * st + omega**2 * ct * st * (m * r**2 + A - B)) / (
        omega * ct * (A + m * r**2))


@pytest.mark.parametrize("theta, omega", [(0.3, 2.0), (-0.5, 4.0), (0.05, -1.0), (1.0, 6.0)])
def test_steady_turning_is_an_equilibrium_of_the_reduced_dynamics(theta, omega):
    s = steady_spin(theta, omega, P)
    q = np.array([0.4, -0.2, 0.7, theta, 0.1])
    eta = np.array([omega, 0.0, s])
    etad = K.forward_dynamics(q, eta, np.zeros(3), P)[5:]
    assert np.abs(etad).max() <= 1e-10 * (1 + np.abs(eta).max() ** 2)
    # and off the closed form it is not: a spin 10 % off makes the disc fall or rise
    etad = K.forward_dynamics(q, eta * [1, 0, 1.1], np.zeros(3), P)[5:]
    assert abs(etad[1]) > 1e-3


def test_large_circles_lean_as_the_textbook_says():
    v, radius = 2.0, 50.0
    m, r, g = P
    omega = v / radius
    s = v / r  # spin of a coin rolling at v (the lean correction is of order r/R)
    lean = np.arctan(-1.5 * v**2 / (g * radius))
    assert steady_spin(lean, omega, P) == pytest.approx(s, rel=2e-2)


def rk4(x, tau, p, dt, steps):
    f = lambda x: K.forward_dynamics(x[:5], x[5:], tau, p)  # noqa: E731
    for _ in range(steps):
        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        yield x


X0 = np.array([0.0, 0.0, 0.3, 0.2, 0.0, 1.5, -0.4, 8.0])


@pytest.mark.parametrize("gravity", [False, True])
def test_energy_is_conserved_over_five_seconds(gravity):
    p = P * [1, 1, 1 if gravity else 0]

    def energy(x):
        T = K.kinetic_energy(x[:5], x[5:], p)
        return T + (K.potential_energy(x[:5], p) if gravity else 0.0)

    E0, worst, worst_row = energy(X0), 0.0, 0.0
    for x in rk4(X0.copy(), np.zeros(3), p, 1e-3, 5000):
        worst = max(worst, abs(energy(x) - E0))
        qd = K.null_space(x[:5], p) @ x[5:]
        worst_row = max(worst_row, np.abs(K.constraint_residual(x[:5], qd, p)).max())
    assert worst <= 1e-9 * abs(E0)
    assert worst_row <= 1e-9  # rolling without slipping all along
    assert abs(x[3]) < 1.2  # it neither fell over nor blew up


@pytest.mark.parametrize("factor, stable", [(0.97, False), (1.03, True), (2.0, True)])
def test_upright_rolling_is_stable_above_the_textbook_critical_speed(factor, stable):
    """Linearized about rolling straight and upright at spin s (a steady motion: x, y and phi
    advance, and the dynamics do not depend on them or on the heading), the lean is stable
    exactly when s^2 > g / (3 r), the thin disc's critical speed v^2 = g r / 3."""
    from derive.derivation import stored
    from derive.linearize import linearize

    m, r, g = P
    s = factor * np.sqrt(g / (3 * r))
    lin = linearize(stored("rolling_disc"), np.zeros(5), [0.0, 0.0, s], keep=("theta",))
    assert lin.states == ("theta", "psi_dot", "theta_dot", "phi_dot")
    assert np.abs(lin.etad).max() < 1e-12  # a steady motion
    growth = np.linalg.eigvals(lin.A).real.max()
    assert (growth < 1e-9) if stable else (growth > 1e-2)
