"""The recursions over a kinematic tree (derive/mechanics/tree/) against the expression route
(lagrangian.py: M from the bodies' Jacobians, V by Christoffel symbols, G = dU/dq) on the
same robot declared twice: once as a tree (one line per joint), once as bodies whose world
positions and orientations this test multiplies out itself (homogeneous transforms,
Rodrigues' formula). The tree has every joint type: a floor base (x, y, yaw), a revolute
joint about a tilted axis behind a general origin, a prismatic joint, a fixed joint and a
mimic joint (q = 2 q1 + pi/2); M, V, G, M', V', G' and U agree at random states to 1e-10.
Origins are exact rational rotations (Pythagorean triples), so the expression route's
canonical forms stay small.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp

from derive.spec import KinematicTree, Model, Param, TreeBody, TreeJoint, Var, rate

g, m1 = sp.symbols("g m1", real=True)
R = sp.Rational


def turn(axis: int, c: sp.Rational, s: sp.Rational) -> sp.Matrix:
    """An exact rational rotation about x, y or z (cos c, sin s: a Pythagorean triple)."""
    out = sp.eye(3)
    i, j = [k for k in range(3) if k != axis]
    out[i, i], out[i, j], out[j, i], out[j, j] = c, -s, s, c
    return out if axis != 1 else out.T


# a general origin with exact entries: turned about z, then about x
ORIGIN = turn(2, R(3, 5), R(4, 5)) * turn(0, R(5, 13), R(12, 13))
JOINTS = (
    TreeJoint("tilt", "revolute", "base", "arm", xyz=(R(1, 10), 0, R(3, 10)), rotation=ORIGIN,
              axis=(R(3, 5), 0, R(4, 5)), coordinate="q1"),
    TreeJoint("slide", "prismatic", "arm", "slider", xyz=(0, R(1, 5), R(1, 20)),
              axis=(0, 0, 1), coordinate="q2"),
    TreeJoint("weld", "fixed", "slider", "tool", xyz=(R(1, 20), 0, R(1, 10)),
              rotation=turn(1, R(8, 17), R(15, 17))),
    TreeJoint("follow", "revolute", "tool", "fin", xyz=(0, 0.1, 0), axis=(1, 0, 0),
              mimic=("tilt", 2, sp.pi / 2)),
)
BODIES = (
    TreeBody("base", 5, (0.01, -0.02, 0.1), (0.3, 0.4, 0.5, 0.01, 0, 0.02)),
    TreeBody("arm", m1, (0.05, 0.01, 0.02), (0.02, 0.03, 0.04, 0.001, 0.002, 0)),
    TreeBody("slider", 0.8, (0, 0, 0.05), (0.01, 0.01, 0.005, 0, 0, 0)),
    TreeBody("tool", 0.3, (0.02, 0.01, 0), (0.001, 0.002, 0.002, 0, 0, 0.0001)),
    TreeBody("fin", 0.2, (0, 0.03, 0.01), (0.0005, 0.001, 0.001, 0, 0.0001, 0)),
)
NAMES = ("x", "y", "yaw", "q1", "q2")


def rodrigues(axis, angle):
    x, y, z = (sp.nsimplify(a) for a in axis)
    K = sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return sp.eye(3) + sp.sin(angle) * K + (1 - sp.cos(angle)) * K * K


def model(as_tree: bool) -> Model:
    q = {n: sp.Symbol(n, real=True) for n in NAMES}
    common = dict(
        name="tree_or_bodies", title="every joint type", source="tests/engine/test_tree.py",
        coordinates=tuple(Var(n, "m" if n in ("x", "y", "q2") else "rad", n) for n in NAMES),
        speeds=tuple(Var(f"u_{n}", "1/s", f"rate of {n}") for n in NAMES),
        inputs=tuple(Var(f"tau_{n}", "N", f"input on {n}") for n in NAMES),
        params=(Param("m1", 1.5, "kg", "arm mass"), Param("g", 9.81, "m/s^2", "gravity")),
        constraints=(), actuated_rates=tuple(rate(s) for s in q.values()),
        gravity=(0, 0, -g),
    )
    if as_tree:
        return Model(**common, bodies=(), frame_angle=q["yaw"],
                     tree=KinematicTree("floor", "base", BODIES, JOINTS, height=0.2))
    # the same robot as bodies: world frames multiplied out here, independently of the tree
    world = {"base": (rodrigues((0, 0, 1), q["yaw"]), sp.Matrix([q["x"], q["y"], 0.2]))}
    theta = {"tilt": q["q1"], "slide": q["q2"], "follow": 2 * q["q1"] + sp.pi / 2}
    for j in JOINTS:
        R, p = world[j.parent]
        Ro = j.rotation if j.rotation is not None else sp.eye(3)
        po = sp.Matrix([sp.nsimplify(v) for v in j.xyz])
        if j.kind == "revolute":
            world[j.child] = (R * Ro * rodrigues(j.axis, theta[j.name]), p + R * po)
        elif j.kind == "prismatic":
            axis = sp.Matrix([sp.nsimplify(v) for v in j.axis])
            world[j.child] = (R * Ro, p + R * (po + Ro * axis * theta[j.name]))
        else:
            world[j.child] = (R * Ro, p + R * po)
    from derive.spec import Body

    bodies = []
    for b in BODIES:
        R, p = world[b.name]
        com = p + R * sp.Matrix([sp.nsimplify(c) for c in b.com])
        bodies.append(Body(b.name, sp.nsimplify(b.mass), tuple(com), orientation=R,
                           inertia=tuple(sp.nsimplify(i) for i in b.inertia)))
    return Model(**common, bodies=tuple(bodies), frame_angle=q["yaw"])


@functools.cache
def derivation(as_tree: bool):
    from derive.derivation import derive

    return derive(model(as_tree))


def values(dv, state):
    from derive.mechanics.tree.named import numeric

    mdl = dv.model
    U = sp.Matrix([dv.potential_energy])
    parts = [dv.M, dv.V, dv.G, dv.M_red, dv.V_red, dv.G_red, U]
    f = numeric(dv.definitions, [e for X in parts for e in X],
                [*mdl.q, *mdl.qd, *mdl.eta, *mdl.p])
    out = np.array(f(*state, *[prm.default for prm in mdl.params]), float)
    sizes = np.cumsum([0] + [len(X) for X in parts])
    return [out[a:b] for a, b in zip(sizes[:-1], sizes[1:], strict=True)]


@pytest.mark.slow
def test_the_tree_recursions_equal_the_expression_route_at_random_states():
    tree, bodies = derivation(True), derivation(False)
    assert tree.model.tree_dynamics and tree.definitions
    assert not bodies.model.tree_dynamics and not bodies.definitions
    rng = np.random.default_rng(2803)
    names = ("M", "V", "G", "M'", "V'", "G'", "U")
    for _ in range(10):
        q, qd = rng.uniform(-2, 2, 5), rng.uniform(-2, 2, 5)
        state = [*q, *qd, *qd]
        for name, a, b in zip(names, values(tree, state), values(bodies, state), strict=True):
            assert np.linalg.norm(a - b) <= 1e-10 * max(np.linalg.norm(b), 1), name


def test_a_mimic_joint_is_its_leader_projected():
    """A mimic joint as its own coordinate, projected by q_f = 2 q1 + pi/2, q_f' = 2 q1':
    M'_mimic = P^T M_free P, V'_mimic = P^T V_free (P the 6 x 5 map), G likewise."""
    from derive.mechanics.tree.dynamics import tree_dynamics
    from derive.mechanics.tree.named import numeric

    mimic = model(True)
    free_joints = (*JOINTS[:3], TreeJoint("follow", "revolute", "tool", "fin",
                                          xyz=(0, 0.1, 0), axis=(1, 0, 0), coordinate="qf"))
    free = Model(**{**mimic.__dict__, "coordinates": (*mimic.coordinates,
                                                     Var("qf", "rad", "fin")),
                    "speeds": (*mimic.speeds, Var("u_qf", "1/s", "fin rate")),
                    "tree": KinematicTree("floor", "base", BODIES, free_joints, height=0.2)})
    P = sp.zeros(6, 5)
    P[:5, :5] = sp.eye(5)
    P[5, 3] = 2
    a, b = tree_dynamics(mimic, sp.eye(5)), tree_dynamics(free, sp.eye(6))
    qf = sp.Symbol("qf", real=True)
    q1 = sp.Symbol("q1", real=True)
    fa = numeric(a.definitions, [*a.M, *a.V, *a.G], [*mimic.q, *mimic.qd, *mimic.p])
    fb = numeric(b.definitions, [*b.M, *b.V, *b.G], [*free.q, *free.qd, *free.p])
    rng = np.random.default_rng(2804)
    Pn = np.array(P.tolist(), float)
    for _ in range(5):
        q, qd = rng.uniform(-2, 2, 5), rng.uniform(-2, 2, 5)
        qb = np.append(q, 2 * q[3] + np.pi / 2)
        got = np.array(fa(*q, *qd, 1.5, 9.81), float)
        ref = np.array(fb(*qb, *(Pn @ qd), 1.5, 9.81), float)
        Ma, Mb = got[:25].reshape(5, 5), ref[:36].reshape(6, 6)
        assert np.allclose(Ma, Pn.T @ Mb @ Pn, rtol=1e-12, atol=1e-12)
        assert np.allclose(got[25:30], Pn.T @ ref[36:42], rtol=1e-12, atol=1e-12)
        assert np.allclose(got[30:], Pn.T @ ref[42:], rtol=1e-12, atol=1e-12)
    assert q1 in mimic.q and qf not in mimic.q


@pytest.mark.parametrize("joint, message", [
    (TreeJoint("tilt", "revolute", "base", "arm", axis=(1, 1, 0), coordinate="q1"),
     "has length 1.41421; give a unit vector"),
    (TreeJoint("tilt", "revolute", "base", "arm", coordinate="nope"),
     "'nope' is not a coordinate of the model"),
    (TreeJoint("tilt", "revolute", "base", "arm", mimic=("ghost", 1, 0)),
     "its leader 'ghost' is not a moving joint of the tree"),
])
def test_a_wrong_joint_is_one_clear_error(joint, message):
    from derive.derivation import derive
    from derive.errors import ModelError

    mdl = model(True)
    bad = Model(**{**mdl.__dict__, "tree": KinematicTree(
        "floor", "base", BODIES, (joint, *JOINTS[1:]), height=0.2)})
    with pytest.raises(ModelError, match=message.replace("(", r"\(").replace(")", r"\)")):
        derive(bad)


def test_a_tree_declaration_with_a_body_off_the_tree_is_refused():
    with pytest.raises(ValueError, match="'loose' is not joined to the tree"):
        KinematicTree("fixed", "base", (*BODIES, TreeBody("loose", 1)), JOINTS)
