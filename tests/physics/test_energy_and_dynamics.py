"""Kinetic energy, reduced dynamics and power balance against references typed in by hand.

Nothing here comes from the derivation's own intermediate results: the wmr energy and
reduced dynamics are the textbook unicycle-with-offset forms (Sarkar, Yun & Kumar 1994;
Fierro & Lewis 1997, written in (v, omega) and mapped to the wheel rates); the
manipulators' energy is built from the bodies' centre-of-mass positions of paper 001
(Fig. 1-2, eq. 17) differentiated numerically along q' = S(q) v with the paper's S (eq. 21,
9c/11, typed in tests/manipulators/mm_helpers.py).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from runtime.package import kernels as kernel_loader

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "manipulators"))
from mm_helpers import paper_null_space  # noqa: E402

WMR = kernel_loader.load("wmr")
RNG_SEED = 20241215


def _wmr_params():
    return dict(zip(WMR.PARAMS, (float(v) for v in WMR.DEFAULTS), strict=True))


def _wmr_states(n):
    rng = np.random.default_rng(RNG_SEED)
    return rng.uniform(-3, 3, (n, 4)), rng.uniform(-20, 20, (n, 2))


def _unicycle(pn):
    """(J, m, I): [v, omega] = J eta, and the unicycle's mass and yaw inertia about the axle
    centre (platform, wheels' translation, spin and diameter inertia)."""
    r, b = pn["r"], pn["b"]
    J = np.array([[r / 2, r / 2], [r / (2 * b), -r / (2 * b)]])
    m = pn["m_c"] + 2 * pn["m_w"] + 2 * pn["I_w"] / r**2
    Iz = pn["I_c"] + pn["m_c"] * pn["d"] ** 2 + 2 * pn["m_w"] * b**2 + 2 * pn["I_m"] \
        + 2 * pn["I_w"] * b**2 / r**2
    return J, m, Iz


def test_wmr_kinetic_energy_is_the_sum_over_the_bodies():
    """T = 1/2 m_c (v^2 + d^2 w^2) + 1/2 I_c w^2 + 1/2 m_w r^2 (eta1^2 + eta2^2)
    + 1/2 I_w (eta1^2 + eta2^2) + I_m w^2, with v = r (eta1 + eta2) / 2 the axle speed,
    w = r (eta1 - eta2) / (2 b) the yaw rate; the wheel centres move at r eta1, r eta2."""
    pn = _wmr_params()
    q, eta = _wmr_states(200)
    e1, e2 = eta[:, 0], eta[:, 1]
    v = pn["r"] * (e1 + e2) / 2
    w = pn["r"] * (e1 - e2) / (2 * pn["b"])
    T_hand = (0.5 * pn["m_c"] * (v**2 + pn["d"] ** 2 * w**2) + 0.5 * pn["I_c"] * w**2
              + 0.5 * pn["m_w"] * pn["r"] ** 2 * (e1**2 + e2**2)
              + 0.5 * pn["I_w"] * (e1**2 + e2**2) + pn["I_m"] * w**2)
    T = WMR.kinetic_energy(q, eta, WMR.DEFAULTS)
    np.testing.assert_allclose(T, T_hand, rtol=1e-12, atol=0)
    # and T = 1/2 q'^T M q' with q' = S eta from the full mass matrix and the paper's S (eq. 6)
    phi = pn["r"] / (2 * pn["b"]) * (q[:, 2] - q[:, 3])
    qd = np.column_stack([v * np.cos(phi), v * np.sin(phi), e1, e2])
    M = WMR.mass_matrix(q, WMR.DEFAULTS)
    np.testing.assert_allclose(0.5 * np.einsum("ni,nij,nj->n", qd, M, qd), T_hand,
                               rtol=1e-12, atol=0)


def test_wmr_reduced_dynamics_are_the_unicycles():
    """m v' - m_c d w^2 = F, Iz w' + m_c d w v = N (Fierro & Lewis), with [F, N] = J^-T tau:
    M' = J^T diag(m, Iz) J and V' = J^T [-m_c d w^2, m_c d w v]."""
    pn = _wmr_params()
    J, m, Iz = _unicycle(pn)
    q, eta = _wmr_states(200)
    Mr = WMR.reduced_mass_matrix(q, WMR.DEFAULTS)
    np.testing.assert_allclose(Mr, np.broadcast_to(J.T @ np.diag([m, Iz]) @ J, Mr.shape),
                               rtol=1e-12, atol=0)
    vw = eta @ J.T
    v, w = vw[:, 0], vw[:, 1]
    md = pn["m_c"] * pn["d"]
    V_hand = np.column_stack([-md * w**2, md * w * v]) @ J
    Vr = WMR.reduced_bias(q, eta, WMR.DEFAULTS)
    np.testing.assert_allclose(Vr, V_hand, rtol=1e-11, atol=1e-12 * np.abs(V_hand).max())
    # and the plant's acceleration is M'^-1 (tau - V') with these hand forms
    tau = np.random.default_rng(RNG_SEED + 1).normal(size=(200, 2))
    acc = WMR.forward_dynamics(q, eta, tau, WMR.DEFAULTS)[:, 4:]
    want = np.linalg.solve(J.T @ np.diag([m, Iz]) @ J, (tau - V_hand).T).T
    np.testing.assert_allclose(acc, want, rtol=1e-10, atol=1e-12 * np.abs(want).max())
    # and the linearizing torque of eq. (9)-(13) is M' u + V' with them
    u = np.random.default_rng(RNG_SEED + 3).normal(size=(200, 2))
    tau_lin = WMR.linearizing_torque(q, eta, u, WMR.DEFAULTS)
    want = u @ (J.T @ np.diag([m, Iz]) @ J).T + V_hand
    np.testing.assert_allclose(tau_lin, want, rtol=1e-11, atol=1e-12 * np.abs(want).max())


def _mm_energy_by_hand(q, qd, pn):
    """T of paper 001 eq. (17): 1/2 sum m_i |v_ci|^2 + 1/2 sum J_i w_i^2, the centre-of-mass
    velocities by central differences of their positions along q' (step 1e-6 s)."""

    def coms(qq):
        xF, yF, phi, t1, t2 = qq
        a1, a12 = phi + t1, phi + t1 + t2
        back = pn["l"] - pn["d0"]
        return np.array([
            [xF - back * np.cos(phi), yF - back * np.sin(phi)],
            [xF + pn["lc1"] * np.cos(a1), yF + pn["lc1"] * np.sin(a1)],
            [xF + pn["l1"] * np.cos(a1) + pn["lc2"] * np.cos(a12),
             yF + pn["l1"] * np.sin(a1) + pn["lc2"] * np.sin(a12)]])

    h = 1e-6
    vel = (coms(q + h * qd) - coms(q - h * qd)) / (2 * h)
    w = np.array([qd[2], qd[2] + qd[3], qd[2] + qd[3] + qd[4]])
    masses = np.array([pn["m0"], pn["m1"], pn["m2"]])
    inert = np.array([pn["J0"], pn["J1"], pn["J2"]])
    return 0.5 * float(masses @ np.sum(vel**2, axis=1) + inert @ w**2)


@pytest.mark.parametrize("model", ["ddmm", "clmm"])
def test_manipulator_kinetic_energy_from_the_bodies_of_paper_001(model):
    k = kernel_loader.load(model)
    pn = dict(zip(k.PARAMS, (float(v) for v in k.DEFAULTS), strict=True))
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(30):
        q = np.r_[rng.uniform(-2, 2, 2), rng.uniform(-np.pi, np.pi, 3)]
        v = rng.uniform(-2, 2, 4)
        qd = paper_null_space(model, q, pn) @ v
        T_hand = _mm_energy_by_hand(q, qd, pn)
        # difference quotient error ~ h^2 |x'''| / 6 relative: well below 1e-8
        assert float(k.kinetic_energy(q, v, k.DEFAULTS)) == pytest.approx(T_hand, rel=1e-8)
        M = k.mass_matrix(q, k.DEFAULTS)
        assert 0.5 * qd @ M @ qd == pytest.approx(T_hand, rel=1e-8)


@pytest.mark.parametrize("model", ["wmr", "ddmm", "clmm"])
def test_work_of_the_inputs_equals_the_change_of_kinetic_energy(model):
    """dT/dt = tau . v (the rolling constraints do no work, no potential): over 3 s of a
    time-varying input, T(3) - T(0) = int tau . v dt. Catches a wrong V' even where
    eta . V' = 0 (wmr) through the hand forms above, and here wherever it is not."""
    k = kernel_loader.load(model)
    n, m = len(k.COORDINATES), len(k.SPEEDS)
    p = np.asarray(k.DEFAULTS, dtype=float)
    rng = np.random.default_rng(RNG_SEED + 2)
    amp, freq = rng.uniform(0.5, 2.0, m), rng.uniform(0.5, 2.0, m)
    tau = lambda t: amp * np.sin(freq * t + 0.3)  # noqa: E731
    q0 = np.r_[0.3, -0.2, 0.4, 0.0] if model == "wmr" else np.r_[0.5, 0.5, 2.09, -0.52, -0.35]
    v0 = rng.uniform(-1, 1, m)

    def rhs(t, x):
        xd = np.asarray(k.forward_dynamics(x[:n], x[n:n + m], tau(t), p), dtype=float)
        return np.r_[xd, tau(t) @ x[n:n + m]]  # last state: the work done

    sol = solve_ivp(rhs, (0.0, 3.0), np.r_[q0, v0, 0.0], method="DOP853", rtol=1e-11,
                    atol=1e-12)
    assert sol.success
    xf = sol.y[:, -1]
    dT = float(k.kinetic_energy(xf[:n], xf[n:n + m], p)) - float(k.kinetic_energy(q0, v0, p))
    work = xf[-1]
    assert abs(work) > 0.05  # the inputs did real work (not vacuous)
    assert dT == pytest.approx(work, rel=1e-7, abs=1e-9)
