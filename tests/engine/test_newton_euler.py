"""The forward-dynamics kernel's V' + G' by the recursive Newton-Euler algorithm
(derive/emit/newton_euler.py) against the derivation's V' + G' (Christoffel form and its
reduction: derive/mechanics/lagrangian.py, reduced.py, polynomial_dynamics.py): two
formulations of the same forces, equal at random states and parameters to 1e-10 relative,
with and without a null space S(q) (the rolling disc's S' eta enters as the root of the
recursion's accelerations). The frame offsets rebuild every centre of mass exactly, and a
model whose points do not hang on its chains gets no recursion (the kernel keeps V' + G')."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from derive.emit import newton_euler
from derive.emit.kernels import kernel_specs
from derive.mechanics.trigform import product_form
from derive.spec import ROTATIONS

from .conftest import stored

MODELS = ["ur5", "double_pendulum", "rolling_disc",
          pytest.param("mobile_ur5", marks=pytest.mark.slow)]


def _numeric(dv, exprs):
    mdl = dv.model
    args = [*mdl.q, *mdl.eta, *(p.symbol for p in mdl.params)]
    return sp.lambdify(args, [mdl.expand_abbreviations(e) for e in exprs], modules="math")


@pytest.mark.parametrize("name", MODELS)
def test_recursive_bias_equals_the_derived_v_and_g(name):
    dv = stored(name)
    mdl = dv.model
    recursive = newton_euler.bias(mdl, dv.S)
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
    # spatial_mm's forearm turns by th2 + th3 in one factor, but its elbow moves with th2
    # alone: no constant offsets along its chain reach the point
    dv = stored("spatial_mm")
    assert newton_euler.offsets(dv.model) is None
    assert newton_euler.bias(dv.model, dv.S) is None
    fd = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    assert fd.blocks["Vr"] == dv.V_red + dv.G_red


def test_the_ur5_kernel_evaluates_the_recursion():
    dv = stored("ur5")
    fd = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    assert fd.blocks["Vr"] == newton_euler.bias(dv.model, dv.S)
    assert fd.blocks["Vr"] != dv.V_red + dv.G_red  # not the Christoffel form's expressions
