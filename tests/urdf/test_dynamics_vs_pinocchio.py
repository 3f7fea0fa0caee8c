"""The generated kernels of every imported robot against Pinocchio on the same URDF text, at
20 random states each, to 1e-9 relative (pin_reference.py gives the projection):

    fixed base:  M = CRBA,  V = RNEA(q, q', 0) - g,  G = g (RNEA at rest), q'' = ABA;
    on wheels:   M' = S_pin^T M_pin S_pin,  V' = S_pin^T (M_pin S_pin' eta + b_pin),
                 G' = S_pin^T g_pin,  S_pin = T S (nhgen's S, Pinocchio's planar root joint).
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402
from urdf_kernels import derived, kernels  # noqa: E402
from urdf_robots import imported, reference  # noqa: E402

TOL = 1e-9


def close(a, b, what):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.linalg.norm(a - b) <= TOL * max(np.linalg.norm(b), 1e-300), (
        f"{what}: |nhgen - pinocchio| = {np.linalg.norm(a - b):.3g}, |pinocchio| = "
        f"{np.linalg.norm(b):.3g}")


@pytest.mark.parametrize("key", ["double_pendulum", "ur5"])
def test_fixed_base_crba_and_rnea(key):
    k, p = kernels(key)
    pm, mp = reference(key)
    data = pm.createData()
    n = len(imported(key).coordinates)
    rng = np.random.default_rng(1900)
    for _ in range(20):
        q, qd = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, n)
        qp = mp.q(q)
        M = pin.crba(pm, data, qp)
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(pm, data, qp)
        close(k.mass_matrix(q, p), M, "M")
        close(k.gravity(q, p), g, "G")
        close(k.bias(q, qd, p), pin.nonLinearEffects(pm, data, qp, qd) - g, "V")
        close(k.reduced_mass_matrix(q, p), M, "M'")
        close(k.reduced_gravity(q, p), g, "G'")
        tau = rng.uniform(-5, 5, n)  # and the forward dynamics is Pinocchio's ABA
        close(k.forward_dynamics(q, qd, tau, p)[n:], pin.aba(pm, data, qp, qd, tau), "ABA")


@pytest.mark.skipif(not derived("mobile_ur5"), reason="generated/mobile_ur5 not derived "
                    "(make derive)")
@pytest.mark.parametrize("key", ["mobile_ur5"])
def test_wheeled_base_projected_through_S(key):
    k, p = kernels(key)
    robot = imported(key)
    pm, mp = reference(key)
    q_sym = [v.symbol for v in robot.coordinates]
    S_sym = robot.null_space
    n, m = S_sym.shape
    qd_sym = sp.symbols(f"_qd0:{n}", real=True)
    S_dot = sp.lambdify([q_sym, qd_sym], sum(
        (S_sym.diff(qi) * qdi for qi, qdi in zip(q_sym, qd_sym, strict=True)), sp.zeros(n, m)))
    rng = np.random.default_rng(1901)
    for _ in range(20):
        q, eta = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, m)
        S = np.asarray(k.null_space(q, p), float)
        Sd = np.asarray(S_dot(q, S @ eta), float)
        M_red, V_red, G_red = pin_reference.reduced(pm, mp, q, eta, S, Sd)
        close(k.reduced_mass_matrix(q, p), M_red, "S^T M S")
        close(k.reduced_bias(q, eta, p), V_red, "S^T (M S' eta + V)")
        close(k.reduced_gravity(q, p), G_red, "S^T G")
        # the unreduced terms agree too, through T: M = T^T M_pin T
        T = mp.T(q)
        M_pin = pin.crba(pm, pm.createData(), mp.q(q))
        M_pin = np.triu(M_pin) + np.triu(M_pin, 1).T
        close(k.mass_matrix(q, p), T.T @ M_pin @ T, "M = T^T M_pin T")
