"""The forward-dynamics kernel's V' + G' by the recursive Newton-Euler algorithm
(derive/mechanics/newton_euler.py) against the derivation's V' + G' (Christoffel form and its
reduction: derive/mechanics/lagrangian.py, reduced.py, polynomial_dynamics.py): two
formulations of the same forces, equal at random states and parameters to 1e-10 relative,
with and without a null space S(q) (the rolling disc's S' eta enters as the root of the
recursion's accelerations). The frame offsets rebuild every centre of mass exactly, a model
whose points do not hang on its chains gets no recursion, and the kernel takes the recursion
only where it is the shorter code (the UR5, not the double pendulum). A model with a kinematic
tree (the URDF robots) takes the recursion over the tree instead (derive/mechanics/tree/),
checked here against the same derived V' + G'."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp

from derive.emit.kernels import kernel_specs
from derive.mechanics import newton_euler
from derive.mechanics.tree import dynamics as tree_dynamics
from derive.mechanics.trigform import product_form
from derive.spec import ROTATIONS

from .conftest import stored


def _numeric(dv, exprs):
    mdl = dv.model
    args = [*mdl.q, *mdl.eta, *(p.symbol for p in mdl.params)]
    return sp.lambdify(args, [mdl.expand_abbreviations(e) for e in exprs], modules="math")


def _recursive_bias(dv, over_tree: bool):
    if over_tree:
        return newton_euler.resolve(*tree_dynamics.bias_and_gravity(dv.model, dv.S))
    return newton_euler.bias(dv.model, dv.S)


@pytest.mark.parametrize("name, over_tree", [
    ("ur5", False), ("spatial_mm", False), ("double_pendulum", False),
    ("rolling_disc", False), pytest.param("mobile_ur5", False, marks=pytest.mark.slow),
    ("ur5", True), ("double_pendulum", True),
    pytest.param("mobile_ur5", True, marks=pytest.mark.slow)])
def test_recursive_bias_equals_the_derived_v_and_g(name, over_tree):
    dv = stored(name)
    mdl = dv.model
    recursive = _recursive_bias(dv, over_tree)
    assert recursive is not None
    derived = dv.V_red + (dv.G_red if dv.G_red is not None else sp.zeros(len(mdl.eta), 1))
    f, g = _numeric(dv, recursive), _numeric(dv, derived)
    rng = np.random.default_rng(20)
    defaults = np.array([p.default for p in mdl.params], dtype=float)
    for _ in range(6):
        x = [*rng.uniform(-2, 2, len(mdl.q) + len(mdl.eta)),
             *(defaults * rng.uniform(0.8, 1.2, len(defaults)))]
        got, want = np.array(f(*x)), np.array(g(*x))
        assert np.max(np.abs(got - want)) <= 1e-10 * np.max(np.abs(want)), (got, want)


def test_the_offsets_rebuild_every_centre_of_mass():
    mdl = stored("ur5").model
    t, edges, com = newton_euler.offsets(mdl)
    assert t == sp.zeros(3, 1)  # a fixed base
    for b in mdl.bodies:
        R, p = sp.eye(3), t
        for j, (axis, angle) in enumerate(b.orientation):
            p = p + R * edges[b.orientation[:j + 1]]
            R = R * ROTATIONS[axis](angle)
        p = p + R * com[b.name]
        assert all(product_form(e) == 0 for e in p - sp.Matrix(b.point)), b.name


def test_a_chain_that_skips_a_joint_gets_no_recursion():
    # spatial_mm's forearm turned by th3 alone: its elbow still moves with th2, which no
    # factor of that chain turns by, so no constant offsets along it reach the point
    mdl = stored("spatial_mm").model
    th3 = next(s for s in mdl.q if s.name == "th3")
    bodies = tuple(dataclasses.replace(b, orientation=(b.orientation[0], ("y", -th3)))
                   if b.name == "forearm" else b for b in mdl.bodies)
    skipped = dataclasses.replace(mdl, bodies=bodies)
    assert newton_euler.offsets(mdl) is not None
    assert newton_euler.offsets(skipped) is None
    assert newton_euler.bias(skipped, stored("spatial_mm").S) is None


def _forward_dynamics_bias(dv):
    """The kernel's V' + G' block, its definitions substituted."""
    fd = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    return newton_euler.resolve(fd.definitions, fd.blocks["Vr"])


@pytest.mark.parametrize("name", ["ur5", "spatial_mm"])
def test_the_kernel_evaluates_the_recursion_where_it_is_shorter(name):
    dv = stored(name)  # the UR5 over its tree, spatial_mm over the chains of its bodies
    assert _forward_dynamics_bias(dv) == _recursive_bias(dv, dv.model.tree is not None)
    assert _forward_dynamics_bias(dv) != dv.V_red + dv.G_red  # not the derived expressions


def test_the_kernel_keeps_the_derived_bias_where_that_is_shorter():
    dv = stored("double_pendulum")  # 52 operations, more by the recursion
    assert _recursive_bias(dv, True) is not None
    assert _forward_dynamics_bias(dv) == dv.V_red + dv.G_red
