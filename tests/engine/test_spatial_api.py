"""The spatial model API (notes/spatial_api.md): elementary rotations, spatial bodies, and a
model with no constraint at all (a fixed-base arm: S = I, speeds = coordinate rates) that
derives, emits and simulates; its kinetic energy against finite differences of p(q), R(q)."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.derivation import derive
from derive.models import load
from derive.spec import Body, chain_matrix, rot_x, rot_y, rot_z

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures" / "spatial_models"
t = sp.Symbol("t", real=True)


def test_elementary_rotations_are_right_handed_and_orthonormal():
    ex, ey, ez = sp.eye(3)[:, 0], sp.eye(3)[:, 1], sp.eye(3)[:, 2]
    assert rot_z(sp.pi / 2) * ex == ey and rot_x(sp.pi / 2) * ey == ez
    assert rot_y(sp.pi / 2) * ez == ex
    for R in (rot_x(t), rot_y(t), rot_z(t)):
        assert sp.simplify(R.T * R) == sp.eye(3) and sp.simplify(R.det()) == 1


def test_a_chain_multiplies_body_axes_on_the_right_and_space_axes_on_the_left():
    a, b = sp.symbols("a b", real=True)
    assert chain_matrix((("z", a), ("y", b))) == rot_z(a) * rot_y(b)
    assert chain_matrix((("z", a), ("Y", b))) == rot_y(b) * rot_z(a)


@pytest.mark.parametrize("kwargs, match", [
    ({"position": (1,)}, "position: 1 entries"),
    ({"position": (0, 0, 0), "orientation": (("w", t),)}, "not an elementary rotation"),
    ({"position": (0, 0, 0), "inertia": (1, 1, 1)}, "inertia: 3 entries"),
    ({"position": (0, 0, 0), "rotations": ((1, t),)}, "planar rotations and a spatial"),
    ({"position": (0, 0, 0), "orientation": sp.eye(2)}, "a rotation matrix is 3x3"),
])
def test_malformed_bodies_name_the_field(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Body("b", 1, **kwargs)


@pytest.fixture(scope="module")
def arm():
    return derive(load("arm", FIXTURES))


def test_a_model_without_constraints_has_S_identity(arm):
    assert arm.A.shape == (0, 2) and arm.S == sp.eye(2)
    assert arm.M_red == arm.M


def _numeric_T(model, q, qd, p, h=1e-6):
    """T from central differences of the bodies' p(q(t)) and R(q(t)) along q + t qd:
    skew(w) = R^T R', T = sum 1/2 m |p'|^2 + 1/2 w^T I w; no engine code."""
    subs = dict(zip(model.p, p, strict=True))

    def at(expr, tt):
        pt = {**subs, **dict(zip(model.q, q + tt * qd, strict=True))}
        return np.array(sp.Matrix(expr).xreplace(pt).evalf().tolist(), dtype=float)

    T = 0.0
    for b in model.bodies:
        m = float(sp.sympify(b.mass).xreplace(subs))
        pd = (at(b.point, h) - at(b.point, -h)) / (2 * h)
        T += 0.5 * m * float(pd.ravel() @ pd.ravel())
        if b.rotation is not None and b.inertia is not None:
            R, Rd = at(b.rotation, 0), (at(b.rotation, h) - at(b.rotation, -h)) / (2 * h)
            W = R.T @ Rd
            w = np.array([W[2, 1], W[0, 2], W[1, 0]])
            T += 0.5 * float(w @ at(b.inertia_tensor, 0) @ w)
    return T


def test_arm_kinetic_energy_matches_finite_differences(arm):
    rng = np.random.default_rng(1)
    mdl = arm.model
    p = [prm.default for prm in mdl.params]
    Mf = sp.lambdify([list(mdl.q), list(mdl.p)], arm.M)
    for _ in range(3):
        q, qd = rng.uniform(-1.5, 1.5, 2), rng.uniform(-1.5, 1.5, 2)
        T = 0.5 * qd @ np.array(Mf(q, p), dtype=float) @ qd
        assert T == pytest.approx(_numeric_T(mdl, q, qd, p), rel=1e-8)


def test_arm_derives_emits_and_hangs_under_gravity(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "derive", "--models", str(FIXTURES),
                           "--model", "arm", "--out", str(tmp_path)],
                          cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    spec = importlib.util.spec_from_file_location("arm_kernels", tmp_path / "arm" / "kernels.py")
    K = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(K)
    assert "constraint_matrix" not in K.KERNELS and "reduced_gravity" in K.KERNELS
    p = K.DEFAULTS
    m2, l1, g = p[1], p[2], p[4]
    q = np.array([0.3, 0.4])
    # the link's weight pulls its pitch down: G' = S^T G = (0, m2 g l1/2 cos q2)
    np.testing.assert_allclose(K.reduced_gravity(q, p), [0, m2 * g * l1 / 2 * np.cos(0.4)],
                               atol=1e-12)
    qdd = K.forward_dynamics(q, np.zeros(2), np.zeros(2), p)[2:]
    assert qdd[0] == pytest.approx(0, abs=1e-12) and qdd[1] < 0
    tau = K.reduced_gravity(q, p)  # holding torque: at rest stays at rest
    np.testing.assert_allclose(K.forward_dynamics(q, np.zeros(2), tau, p)[2:], 0, atol=1e-12)


def test_chain_and_matrix_routes_give_the_same_angular_velocity():
    """The factor-by-factor Jacobians of a chain (body and space axes mixed) equal
    vee(R^T dR/dq) of its matrix, in the body and in the world frame."""
    from derive.mechanics.planar import canon
    from derive.mechanics.spatial import angular_jacobian, chain_jacobians

    mdl = load("rolling_disc")
    psi, theta, phi = mdl.q[2:]
    chain = (("z", psi), ("X", theta), ("y", phi), ("Z", 2 * psi + theta))
    Jw, JW = chain_jacobians(mdl, chain)
    R = chain_matrix(chain)
    assert (Jw - angular_jacobian(mdl, R)).applyfunc(canon) == sp.zeros(3, 5)
    assert (JW - R * Jw).applyfunc(canon) == sp.zeros(3, 5)


def test_the_product_form_is_a_normal_form():
    from derive.mechanics.trigform import product_form

    a, b = sp.symbols("a b", real=True)
    assert product_form(sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1) == 0
    assert product_form(sp.cos(a + b) - sp.cos(a) * sp.cos(b) + sp.sin(a) * sp.sin(b)) == 0
    assert product_form(sp.sin(2 * a)) == product_form(2 * sp.sin(a) * sp.cos(a))
    assert product_form(sp.sin(a) ** 3) == product_form(sp.sin(a) - sp.sin(a) * sp.cos(a) ** 2)


@pytest.mark.slow  # ~25 s of CPU (two derivations and a KanesMethod build)
def test_long_alternating_chains_are_derived_in_the_product_form():
    """tests/fixtures/spatial_models/wrist.py: five alternating axes; its M against finite
    differences of p(q) and R(q) of both links."""
    dv = derive(load("wrist", FIXTURES))
    assert dv.trig_form == "product"
    assert derive(load("rolling_disc")).trig_form == "fourier"
    mdl = dv.model
    p = [prm.default for prm in mdl.params]
    Mf = sp.lambdify([list(mdl.q), list(mdl.p)], dv.M)
    rng = np.random.default_rng(3)
    for _ in range(2):
        q, qd = rng.uniform(-1.5, 1.5, 5), rng.uniform(-1.5, 1.5, 5)
        T = 0.5 * qd @ np.array(Mf(q, p), dtype=float) @ qd
        assert T == pytest.approx(_numeric_T(mdl, q, qd, p), rel=1e-8)
    assert dv.M_red == dv.M  # no constraint: S = I
    # V' + G' (Euler's equations in the body frames, product form) against KanesMethod
    from derive.emit import kanes

    kane = kanes.build(mdl, dv.S)
    args = [list(mdl.q), list(mdl.eta), list(mdl.p)]
    Vf = sp.lambdify(args, dv.V_red + dv.G_red)
    for _ in range(2):
        q, eta = rng.uniform(-1.5, 1.5, 5), rng.uniform(-1.5, 1.5, 5)
        MK, VK = kanes.reduced(kane, dv.S, q, eta, np.array(p))
        np.testing.assert_allclose(np.array(Vf(q, eta, p), dtype=float).ravel(), VK,
                                   rtol=1e-10, atol=1e-10 * np.abs(VK).max())
