"""The Whipple bicycle declared as a kinematic tree (tests/fixtures/constrained_models/
bicycle_tree.py) against the same bicycle declared as bodies (bicycle.py).

- Geometry: the tree's world frames (its joint transforms multiplied along the tree) put
  every body's centre of mass and orientation where bicycle.py's bodies have them, and the
  wheels' frames where the Wheel declarations put the centres and spin axes.
- Dynamics: the tree's recursions (derive/mechanics/tree/dynamics.py: CRBA, RNEA, named
  definitions evaluated as straight-line code) give the M, V, G of bicycle.py's bodies,
  evaluated numerically without the tree and without canonical forms:

      M = sum_b m_b J_b^T J_b + J_w,b^T I_b J_w,b          (J_w,b body-frame angular Jacobian)
      V = (dM/dt) q' - 1/2 d(q'^T M q')/dq,   G = dU/dq,   U = -sum_b m_b g . p_b

  (Lagrange's equations at q'' = 0), the derivatives by complex steps (Im f(q + i h v) / h,
  exact to rounding), at five random states and parameter sets, to 1e-10 relative.
- Constraints: the engine's constraint stage gives the same A and f for both files (slow:
  two constraint stages of about 20 s each).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.mechanics import spatial
from derive.mechanics.tree.dynamics import tree_dynamics
from derive.mechanics.tree.kinematics import check_tree, displacements, transform
from derive.mechanics.tree.named import numeric
from derive.models import load
from derive.spec import Var, rate, rot_z

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "constrained_models"
BODIES = load("bicycle", FIXTURES)
TREE = load("bicycle_tree", FIXTURES)
Q, QD, P = list(BODIES.q), list(BODIES.qd), list(BODIES.p)
N = len(Q)
TOL = 1e-10
STEP = 1e-30


def states(count: int, seed: int = 28):
    """(q, q', p): angles anywhere, rates of order one, each parameter its default times a
    random factor in [0.5, 1.5] (the defaults repeat values, x_B = r_R = 0.3, that would
    hide a swapped symbol)."""
    rng = np.random.default_rng(seed)
    defaults = np.array([prm.default for prm in BODIES.params])
    for _ in range(count):
        yield (rng.uniform(-np.pi, np.pi, N), rng.uniform(-2, 2, N),
               defaults * rng.uniform(0.5, 1.5, len(defaults)))


def relative(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.abs(a - b).max() / np.abs(b).max())


def test_the_tree_file_is_the_bicycle_with_its_bodies_as_a_tree():
    assert TREE.tree_dynamics
    check_tree(TREE)
    for field in ("coordinates", "speeds", "inputs", "params", "wheels", "dependent",
                  "gravity", "holonomic", "actuated_rates"):
        assert getattr(TREE, field) == getattr(BODIES, field), field
    assert [b.name for b in TREE.bodies] == ["rear_wheel", "front_wheel"]
    assert all(b.mass == 0 for b in TREE.bodies)
    assert {b.name for b in TREE.tree.bodies} == {b.name for b in BODIES.bodies}


def world_frames(model) -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    """{frame: (R_w, p_w)}: the tree's joint transforms multiplied from the floor base."""
    tree, theta = model.tree, displacements(model)
    x, y, yaw = model.q[:3]
    world = {tree.root: (rot_z(yaw), sp.Matrix([x, y, tree.height]))}
    for j in tree.joints:
        R, d = transform(j, theta.get(j.name))
        Rw, pw = world[j.parent]
        world[j.child] = (Rw * R, pw + Rw * d)
    return world


def test_tree_frames_are_the_bodies_and_wheels_of_bicycle_py():
    world = world_frames(TREE)
    pairs = []  # (from the tree, as bicycle.py declares it)
    for b in BODIES.bodies:
        Rw, pw = world[b.name]
        com = sp.Matrix(TREE.tree.body(b.name).com)
        pairs += [(pw + Rw * com, b.point), (Rw, b.rotation)]
    for body in TREE.bodies:  # the massless wheel bodies the rolling rows read
        pairs.append((world[body.name][0], body.rotation))
    for wheel in TREE.wheels:
        Rw, pw = world[wheel.body]
        pairs += [(pw, sp.Matrix(wheel.centre)), (Rw[:, 1], sp.Matrix(wheel.axis))]
    f = sp.lambdify([Q, P], [[a, b] for a, b in pairs], "numpy")
    for q, _, p in states(5):
        for k, (a, b) in enumerate(f(q, p)):
            np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float),
                                       rtol=0, atol=1e-12, err_msg=f"pair {k}")


@pytest.fixture(scope="module")
def tree_mvg():
    """M, V, G of the tree as one float function of (q, q', p) (the unreduced forms: the
    eight rates as the speeds, S = 1)."""
    model = replace(TREE, speeds=tuple(Var(rate(v.symbol).name, "1/s", v.meaning)
                                       for v in TREE.coordinates))
    dyn = tree_dynamics(model, sp.eye(N))
    f = numeric(dyn.definitions, [*dyn.M, *dyn.V, *dyn.G], [*Q, *QD, *P])

    def mvg(q, qd, p):
        out = np.array(f(*q, *qd, *p), float)
        return out[:N * N].reshape(N, N), out[N * N:N * N + N], out[N * N + N:]

    return mvg


@pytest.fixture(scope="module")
def bodies_mvg():
    """M, V, G of bicycle.py's bodies (module docstring), complex-safe."""
    parts = [(BODIES.jacobian(b.point), spatial.body_angular_jacobians(BODIES, b)[0])
             for b in BODIES.bodies]
    jac = sp.lambdify([Q, P], parts, "numpy", cse=True)
    inertia = sp.lambdify([P], [(b.mass, b.inertia_tensor) for b in BODIES.bodies], "numpy")
    potential = sp.lambdify([Q, P], spatial.potential_energy(BODIES), "numpy")

    def mass(q, p):
        M = np.zeros((N, N), complex)
        for (Jp, Jw), (m, I_b) in zip(jac(q, p), inertia(p), strict=True):
            Jp, Jw = np.asarray(Jp, complex), np.asarray(Jw, complex)
            M += m * Jp.T @ Jp + Jw.T @ np.asarray(I_b, float) @ Jw
        return M

    def along(fn, q, v, p):  # directional derivative d fn(q) / dq . v
        return np.imag(fn(q + 1j * STEP * v, p)) / STEP

    def mvg(q, qd, p):
        unit = np.eye(N)
        Mdot = along(mass, q, qd, p)
        dT = [qd @ along(mass, q, unit[k], p) @ qd for k in range(N)]
        G = [along(potential, q, unit[k], p) for k in range(N)]
        return mass(q, p).real, Mdot @ qd - 0.5 * np.array(dT), np.array(G)

    return mvg


def test_tree_recursions_give_the_bodies_m_v_g(tree_mvg, bodies_mvg):
    for q, qd, p in states(5):
        (M, V, G), (M0, V0, G0) = tree_mvg(q, qd, p), bodies_mvg(q, qd, p)
        assert relative(M, M0) < TOL
        assert relative(V, V0) < TOL
        assert relative(G, G0) < TOL
        assert np.linalg.eigvalsh(M).min() > 0


@pytest.mark.slow
def test_both_files_give_the_same_constraint_rows():
    from derive.mechanics import constraints
    from derive.mechanics.planar import trig_form
    from derive.mechanics.trigform import choose

    rows = {}
    for model in (BODIES, TREE):
        with trig_form(choose(model)):
            rows[model.name] = constraints.all_constraints(model)
    a, b = rows["bicycle"], rows["bicycle_tree"]
    assert a.dependent == b.dependent and a.A.shape == b.A.shape == (5, N)
    fa, fb = (sp.lambdify([Q, P], [r.A, r.f], "numpy") for r in (a, b))
    for q, _, p in states(5):
        for x, y in zip(fa(q, p), fb(q, p), strict=True):
            np.testing.assert_allclose(np.asarray(x, float), np.asarray(y, float),
                                       rtol=1e-12, atol=1e-12)
