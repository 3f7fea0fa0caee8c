"""Differential kinematics of the DDMM and CLMM (paper 001 eq. 3-15, 21).

Acceptance: J and J_c from the engine equal a finite-difference Jacobian of the forward
kinematics at random states; det J and det J_c vanish exactly on the reported singular sets.
"""

from __future__ import annotations

import numpy as np
import pytest
from mm_helpers import MODELS, forward_kinematics, kernels, paper_null_space, params, random_states

from runtime.package import kernels as kernel_packages


@pytest.mark.parametrize("model", MODELS)
def test_null_space_and_constraint_are_the_papers(model, rng):
    """S of eq. (21) / (9c, 11) and A = [sin phi, -cos phi, l, 0, 0] of eq. (16) / (8)."""
    k = kernels(model)
    p, par = k.DEFAULTS, params(k)
    for q in random_states(rng, 20):
        S = k.null_space(q, p)
        np.testing.assert_allclose(S, paper_null_space(model, q, par), rtol=0, atol=1e-13)
        A = np.array([[np.sin(q[2]), -np.cos(q[2]), par["l"], 0.0, 0.0]])
        np.testing.assert_allclose(k.constraint_matrix(q, p), A, rtol=0, atol=1e-15)


@pytest.mark.parametrize("model", MODELS)
def test_task_jacobian_equals_finite_differences_of_forward_kinematics(model, rng):
    """J (eq. 7) / J_c (eq. 13): column j is dx/dt for the speed vector e_j."""
    k = kernels(model)
    p, par = k.DEFAULTS, params(k)
    eps = 1e-6
    for q in random_states(rng, 25):
        v = rng.normal(size=4)
        J = k.task_decoupling(q, v, p)
        S = paper_null_space(model, q, par)
        fd = np.column_stack([
            (forward_kinematics(q + eps * S[:, j], par) - forward_kinematics(q - eps * S[:, j],
                                                                             par)) / (2 * eps)
            for j in range(4)])
        assert np.abs(J - fd).max() < 1e-8 * max(1.0, np.abs(fd).max())
        # The output kernel's first entries are the forward kinematics, then x' = J v.
        y = k.task_output(q, v, p)
        np.testing.assert_allclose(y[:4], forward_kinematics(q, par), rtol=0, atol=1e-13)
        np.testing.assert_allclose(y[4:8], J @ v, rtol=0, atol=1e-12)
        # drift = J' v along q' = S v
        Jp = k.task_decoupling(q + eps * S @ v, v, p)
        Jm = k.task_decoupling(q - eps * S @ v, v, p)
        np.testing.assert_allclose(k.task_drift(q, v, p), (Jp - Jm) @ v / (2 * eps), rtol=0,
                                   atol=1e-7)


def closed_form_det(model: str, q: np.ndarray, par: dict[str, float]) -> float:
    """Eq. (14)-(15) as derived: det J = l l1 l2 r^2 sin(th2) / b, det J_c = l1 l2 sin(th2)."""
    if model == "ddmm":
        return par["l"] * par["l1"] * par["l2"] * par["r"] ** 2 * np.sin(q[4]) / par["b"]
    return par["l1"] * par["l2"] * np.sin(q[4])


@pytest.mark.parametrize("model", MODELS)
def test_det_J_vanishes_exactly_on_the_singular_set(model, rng):
    k = kernels(model)
    p, par = k.DEFAULTS, params(k)
    zero = np.zeros(4)
    for q in random_states(rng, 20):
        det = k.task_det_decoupling(q, zero, p)
        assert det == pytest.approx(closed_form_det(model, q, par), rel=1e-12)
        assert det == pytest.approx(np.linalg.det(k.task_decoupling(q, zero, p)), rel=1e-9)
        assert abs(det) > 1e-6  # regular away from the set
        for th2 in (0.0, np.pi, -np.pi):  # arm stretched or folded
            qs = q.copy()
            qs[4] = th2
            assert abs(k.task_det_decoupling(qs, zero, p)) < 1e-15
            assert np.linalg.matrix_rank(k.task_decoupling(qs, zero, p), tol=1e-10) == 3
    if model == "ddmm":  # l = 0: the arm on the wheel axis (eq. 4)
        p0 = p.copy()
        p0[k.PARAMS.index("l")] = 0.0
        for q in random_states(rng, 5):
            assert abs(k.task_det_decoupling(q, zero, p0)) < 1e-15


@pytest.mark.parametrize("model", MODELS)
def test_manifest_reports_the_singular_set(model, rng):
    """The engine's factored det J: sin(th2) is the state factor, l = 0 a parameter one (DDMM),
    and det J vanishes on each reported state factor's zero set."""
    family = kernel_packages.manifest(model)["families"]["task"]
    factors = {(f["kind"], f["factor"].replace(" ", "")) for f in family["singular_set"]}
    states = {f for kind, f in factors if kind == "state"}
    assert states == {"sin(th2)"}
    params_ = {f for kind, f in factors if kind == "parameter"}
    assert params_ == ({"l"} if model == "ddmm" else set())
    # zero set of sin(th2): th2 = 0, pi (stretched, folded); det J vanishes there
    k = kernels(model)
    for q in random_states(rng, 5):
        for th2 in (0.0, np.pi):
            q[4] = th2
            assert abs(k.task_det_decoupling(q, np.zeros(4), k.DEFAULTS)) < 1e-15


def test_det_StS_of_the_ddmm(rng):
    """Paper eq. (21) prints det(S^T S) = (1 + l^2) r^2 / b^2; the derivation gives r^4."""
    k = kernels("ddmm")
    names = k.PARAMS
    for q in random_states(rng, 10):
        p = k.DEFAULTS.copy()
        for name, lo, hi in (("l", 0.05, 0.6), ("r", 0.05, 0.3), ("b", 0.2, 0.8)):
            p[names.index(name)] = rng.uniform(lo, hi)
        ell, r, b = (p[names.index(n)] for n in ("l", "r", "b"))
        S = k.null_space(q, p)
        assert np.linalg.det(S.T @ S) == pytest.approx((1 + ell**2) * r**4 / b**2, rel=1e-10)


@pytest.mark.parametrize("model", MODELS)
def test_geometry_reading_and_reach_of_the_papers_offsets(model):
    """Fig. 1-2 labels l1, l_c1, l2, l_c2 = 0.30, 0.15, 0.35, 0.12 m; the platform's centre of
    mass is the axle centre G (eq. 17, d0 = 0); rod inertias match the link lengths; the arm
    reaches section 6.1's initial and final offsets."""
    k = kernels(model)
    par = params(k)
    assert (par["l1"], par["lc1"], par["l2"], par["lc2"]) == (0.30, 0.15, 0.35, 0.12)
    assert par["d0"] == 0.0
    assert par["J1"] == pytest.approx(par["m1"] * par["l1"] ** 2 / 12, rel=1e-9)
    assert par["J2"] == pytest.approx(par["m2"] * par["l2"] ** 2 / 12, rel=0.02)
    assert par["J0"] == pytest.approx(par["m0"] * (0.5**2 + 0.3**2) / 12, rel=1e-3)
    lo, hi = abs(par["l1"] - par["l2"]), par["l1"] + par["l2"]
    q0 = np.array([0.5, 0.5, np.radians(120), np.radians(-30), np.radians(-20)])
    x0 = forward_kinematics(q0, par)
    for offset in (x0[2:] - x0[:2], np.array([1.9, -1.9]) - np.array([2.0, -2.0])):
        d = np.hypot(*offset)
        assert lo < d < hi, (d, lo, hi)
