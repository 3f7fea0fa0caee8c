"""The forward-dynamics kernel's M' by the composite-rigid-body algorithm
(derive/mechanics/composite_inertia.py) against the derivation's M' = S^T M S (lagrangian.py,
reduced.py): two formulations of the same kinetic energy, equal at random states and
parameters to 1e-12 relative, for a fixed base (the UR5), a differential-drive base carrying
an arm (spatial_mm, mobile_ur5: the yaw and the translation enter through S) and a leaning,
rolling wheel. The kernel takes the algorithm only where it is the shorter code (counted
after CSE and the factoring of sums, derive/emit/factoring.py). A model with a kinematic tree
(the URDF robots) takes the composite inertias over the tree instead (derive/mechanics/tree/),
checked here against the same derived M'."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp

from derive.emit.kernels import kernel_specs
from derive.mechanics import composite_inertia, newton_euler
from derive.mechanics.tree import dynamics as tree_dynamics

from .conftest import stored


def _at_random_states(dv, exprs, k=6):
    mdl = dv.model
    args = [*mdl.q, *mdl.eta, *(p.symbol for p in mdl.params)]
    f = sp.lambdify(args, [mdl.expand_abbreviations(e) for e in exprs], modules="math")
    rng = np.random.default_rng(21)
    defaults = np.array([p.default for p in mdl.params], dtype=float)
    return [np.array(f(*rng.uniform(-2, 2, len(mdl.q) + len(mdl.eta)),
                       *(defaults * rng.uniform(0.8, 1.2, len(defaults)))))
            for _ in range(k)]


def _composite(dv, over_tree: bool):
    if over_tree:
        return tree_dynamics.reduced_mass(dv.model, dv.S)
    return composite_inertia.steps(dv.model, dv.S)


@pytest.mark.parametrize("name, over_tree", [
    ("ur5", False), ("spatial_mm", False), ("double_pendulum", False),
    ("rolling_disc", False), pytest.param("mobile_ur5", False, marks=pytest.mark.slow),
    ("ur5", True), ("double_pendulum", True),
    pytest.param("mobile_ur5", True, marks=pytest.mark.slow)])
def test_composite_inertia_mass_matrix_equals_the_derived_one(name, over_tree):
    dv = stored(name)
    found = _composite(dv, over_tree)
    assert found is not None
    m = len(dv.model.eta)
    got = _at_random_states(dv, list(newton_euler.resolve(*found)))
    want = _at_random_states(dv, list(dv.M_red))
    for a, b in zip(got, want, strict=True):
        assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b)), (a, b)
        M = a.reshape(m, m)
        assert np.allclose(M, M.T, rtol=0, atol=1e-14 * np.max(np.abs(M)))


def test_a_chain_that_skips_a_joint_gets_no_composite_inertias():
    # the frames are the Newton-Euler recursion's: spatial_mm's forearm turned by th3 alone
    # (its elbow still moves with th2) has no constant offsets, so no composite inertias
    dv = stored("spatial_mm")
    th3 = next(s for s in dv.model.q if s.name == "th3")
    bodies = tuple(dataclasses.replace(b, orientation=(b.orientation[0], ("y", -th3)))
                   if b.name == "forearm" else b for b in dv.model.bodies)
    assert composite_inertia.steps(dataclasses.replace(dv.model, bodies=bodies), dv.S) is None


def _forward_dynamics_mass(dv):
    fd = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    return newton_euler.resolve(fd.definitions, fd.blocks["Mr"])


@pytest.mark.parametrize("name", ["spatial_mm", pytest.param("mobile_ur5",
                                                               marks=pytest.mark.slow)])
def test_the_kernel_evaluates_the_composite_inertias_where_they_are_shorter(name):
    dv = stored(name)  # spatial_mm over the chains of its bodies, mobile_ur5 over its tree
    assert _forward_dynamics_mass(dv) == newton_euler.resolve(
        *_composite(dv, dv.model.tree is not None))
    assert _forward_dynamics_mass(dv) != dv.M_red


@pytest.mark.parametrize("name", ["double_pendulum", "rolling_disc", "ur5"])
def test_the_kernel_keeps_the_derived_mass_matrix_where_that_is_shorter(name):
    # 17 operations against 19 and 60 by the composite inertias; the UR5's derived M' is the
    # longer after CSE (398 against 285) but the shorter once its sums are factored
    dv = stored(name)
    assert _forward_dynamics_mass(dv) == dv.M_red
