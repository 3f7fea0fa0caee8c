"""Bad models get a ModelError that names the model and the quantity."""

import dataclasses

import pytest
import sympy as sp

from derive.derivation import derive
from derive.errors import ModelError
from derive.mechanics import constraints, lagrangian, outputs
from derive.models.wmr import MODEL, phi, x0
from derive.spec import Output, OutputFamily, rate


def test_constraint_not_linear_in_velocities():
    bad = dataclasses.replace(MODEL, constraints=(rate(x0) ** 2, *MODEL.constraints[1:]))
    with pytest.raises(ModelError, match=r"model 'wmr': constraint 0: not linear"):
        constraints.constraint_matrix(bad)


def test_constraint_with_velocity_free_term():
    bad = dataclasses.replace(MODEL, constraints=(rate(x0) + 1, *MODEL.constraints[1:]))
    with pytest.raises(ModelError, match="velocity-free term"):
        constraints.constraint_matrix(bad)


def test_null_space_not_annihilated():
    S = MODEL.null_space.copy()
    S[0, 0] = sp.sin(phi)
    bad = dataclasses.replace(MODEL, null_space=S)
    A = constraints.constraint_matrix(bad)
    with pytest.raises(ModelError, match=r"null space S: not in the null space"):
        constraints.check_null_space(bad, A, S)


def test_null_space_rank_deficient():
    S = sp.Matrix.hstack(MODEL.null_space[:, 0], MODEL.null_space[:, 0])
    bad = dataclasses.replace(MODEL, null_space=S)
    A = constraints.constraint_matrix(bad)
    with pytest.raises(ModelError, match="rank deficient"):
        constraints.check_null_space(bad, A, S)


def test_singular_mass_matrix():
    massless = tuple(dataclasses.replace(bd, mass=0, rotations=()) for bd in MODEL.bodies)
    bad = dataclasses.replace(MODEL, bodies=massless)
    with pytest.raises(ModelError, match=r"mass matrix M: singular"):
        lagrangian.mass_matrix(bad)


def test_output_with_undeclared_symbol():
    z = sp.Symbol("zeta", real=True)
    fam = OutputFamily("bad", "uses zeta", (Output("y1", x0 + z, "bad"),
                                            Output("y2", x0, "fine")))
    bad = dataclasses.replace(MODEL, outputs=(fam,))
    with pytest.raises(ModelError, match=r"output bad.y1: uses undeclared symbol\(s\) zeta"):
        outputs.check_symbols(bad, fam)
    with pytest.raises(ModelError, match="model 'wmr'"):
        derive(bad)
