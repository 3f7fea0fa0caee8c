"""Dynamics of the mobile manipulators (paper 001 eq. 16-24).

Acceptance: M' symmetric positive definite; with tau = 0, energy conserved over 5 s (to 2x
the measured 2.2e-12 relative) and the constraint satisfied by the integrated states (q' by
central differences of the trajectory, not S v). The kinetic energy itself is checked
against the bodies of paper 001 in tests/physics.
"""

from __future__ import annotations

import numpy as np
import pytest
from mm_helpers import MODELS, kernels, random_states
from scipy.integrate import solve_ivp


@pytest.mark.parametrize("model", MODELS)
def test_reduced_mass_matrix_is_symmetric_positive_definite(model, rng):
    k = kernels(model)
    p = k.DEFAULTS
    for q in random_states(rng, 40):
        Mr = k.reduced_mass_matrix(q, p)
        assert np.abs(Mr - Mr.T).max() < 1e-12
        assert np.linalg.eigvalsh(Mr).min() > 1e-6
        S, M, E = k.null_space(q, p), k.mass_matrix(q, p), k.input_matrix(q, p)
        np.testing.assert_allclose(Mr, S.T @ M @ S, rtol=0, atol=1e-12)  # eq. (23)
        np.testing.assert_allclose(S.T @ E, np.eye(4), rtol=0, atol=1e-13)  # E' = S^T E = I


#: No-side-slip residual of the integrated states, 2x the measured value (the difference
#: quotient's round-off and truncation at step 1e-4 s; measured with the paper-001 geometry
#: l_c2 = 0.12 m, d0 = 0).
SLIP_MAX = {"ddmm": 2 * 8.2e-10, "clmm": 2 * 5.8e-8}


@pytest.mark.parametrize("model", MODELS)
def test_unforced_motion_conserves_energy_and_the_constraint(model, rng):
    k = kernels(model)
    p = k.DEFAULTS
    n = len(k.COORDINATES)
    tau = np.zeros(4)
    q0 = random_states(rng, 1)[0]
    v0 = rng.uniform(-1.0, 1.0, 4) * ([5.0, 5.0, 1.0, 1.0] if model == "ddmm" else 1.0)
    sol = solve_ivp(lambda t, x: k.forward_dynamics(x[:n], x[n:], tau, p), (0.0, 5.0),
                    np.concatenate([q0, v0]), method="DOP853", rtol=1e-12, atol=1e-12,
                    dense_output=True)
    assert sol.success
    ts = np.linspace(0.0, 5.0, 501)
    xs = sol.sol(ts).T
    T0 = k.kinetic_energy(q0, v0, p)
    T = np.array([k.kinetic_energy(x[:n], x[n:], p) for x in xs])
    assert T0 > 1.0
    assert np.abs(T - T0).max() / T0 < 2 * 2.2e-12  # measured 5.8e-13 (ddmm), 2.2e-12 (clmm)
    # q' from the integrated trajectory itself (central differences), not from S v
    h = 1e-4
    qdot = (sol.sol(ts[1:-1] + h)[:n] - sol.sol(ts[1:-1] - h)[:n]).T / (2 * h)
    # eq. (2): x_F' sin phi - y_F' cos phi + l phi' = 0, by hand
    ell = dict(zip(k.PARAMS, p, strict=True))["l"]
    phi = xs[1:-1, 2]
    slip = qdot[:, 0] * np.sin(phi) - qdot[:, 1] * np.cos(phi) + ell * qdot[:, 2]
    assert np.abs(slip).max() < SLIP_MAX[model]


def test_operational_space_terms_give_the_linearizing_torque(rng):
    """eq. (24)-(25): J^T (Mbar a + Vbar) = M' J^-1 (a - J' v) + V'."""
    k = kernels("ddmm")
    p = k.DEFAULTS
    for q in random_states(rng, 10):
        v, a = rng.normal(size=4), rng.normal(size=4)
        J = k.task_decoupling(q, v, p)
        Mbar = k.task_operational_mass(q, p)
        Ji = np.linalg.inv(J)
        np.testing.assert_allclose(Mbar, Ji.T @ k.reduced_mass_matrix(q, p) @ Ji, rtol=1e-9,
                                   atol=1e-9 * np.abs(Mbar).max())
        tau = J.T @ (Mbar @ a + k.task_operational_bias(q, v, p))
        ref = (k.reduced_mass_matrix(q, p) @ np.linalg.solve(J, a - k.task_drift(q, v, p))
               + k.reduced_bias(q, v, p))
        # solves with J: round-off grows with cond(J) (th2 kept away from 0 and pi)
        tol = 1e-12 * np.linalg.cond(J)
        np.testing.assert_allclose(tau, ref, rtol=tol, atol=tol * np.abs(ref).max())
        np.testing.assert_allclose(k.task_linearizing_torque(q, v, a, p), ref, rtol=tol,
                                   atol=tol * np.abs(ref).max())
