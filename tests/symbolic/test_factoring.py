"""The straight-line code the kernels print (derive/emit/factoring.py, derive/emit/pybody.py):

* sums factored by the factors their terms share take fewer operations, the factored sums
  several entries share are computed once, and every kernel of a model keeps its values;
* the NumPy body leaves out the terms of a closed-form solve's zero entries and gathers the
  parameter-only operands of a product or sum, so that they are one hoisted constant.
"""

from __future__ import annotations

import ast

import numpy as np
import pytest
import sympy as sp

from derive.derivation import stored
from derive.emit.factoring import _ops, factored
from derive.emit.kernels import cse_with_definitions, kernel_specs
from derive.emit.pybody import _gathered, _without_zeros
from derive.mechanics.planar import trig_form

a, b, u, v, x, y, z = sp.symbols("a b u v x y z")


def values(replacements, reduced, point):
    env = dict(point)
    for s, e in replacements:
        env[s] = sp.sympify(e).xreplace(env)
    return np.array([complex(sp.sympify(e).xreplace(env)) for e in reduced])


def test_a_sum_of_products_sharing_factors_takes_each_factor_once():
    e = -a * x - a * y - a * z - b * u - b * v  # 5 products, 1 negation, 4 sums
    (repl, (got,)) = factored([], [e])
    assert repl == [] and got == -a * (x + y + z) - b * (u + v)
    assert _ops([], [got]) < _ops([], [e])


def test_a_factored_sum_that_two_entries_share_is_computed_once():
    repl, got = factored([], [a * x + a * y + a * z, b * x + b * y + b * z])
    assert len(repl) == 1 and repl[0][1] == x + y + z
    assert got == [a * repl[0][0], b * repl[0][0]]


def test_a_common_number_leaves_the_bracket_beside_the_factor():
    (_, (got,)) = factored([], [2 * a * x + 2 * a * y + u])
    assert got == 2 * a * (x + y) + u


@pytest.mark.parametrize("model", ["clmm", "wmr"])
def test_every_kernel_keeps_its_values_and_takes_no_more_operations(model):
    dv = stored(model)
    rng = np.random.default_rng(7)
    with trig_form(getattr(dv, "trig_form", "fourier")):
        for spec in kernel_specs(dv):
            repl, red = cse_with_definitions([e for blk in spec.blocks.values() for e in blk],
                                             spec.definitions)
            got = factored(repl, red)
            assert _ops(*got) <= _ops(repl, red), spec.name
            assert factored(repl, red) == got, spec.name  # deterministic
            point = {s: sp.Float(rng.uniform(0.5, 1.5)) for a in spec.args for s in a.symbols}
            point |= {s: sp.Float(rng.uniform(0.5, 1.5)) for s, _ in dv.model.abbreviations}
            want = values(repl, red, point)
            np.testing.assert_allclose(values(*got, point), want, rtol=1e-12,
                                       atol=1e-12 * max(1.0, np.abs(want).max(initial=0)),
                                       err_msg=spec.name)


@pytest.mark.parametrize(("code", "want"), [
    ("_rhs_0 * _s0 + _rhs_1 * (_k3 + _tmp6 * 0)", "_rhs_0 * _s0 + _rhs_1 * _k3"),
    ("0 * 0 - _Mr_1_1 * _tmp6", "-(_Mr_1_1 * _tmp6)"),
    ("_inv * (_b0 * _s2 + _b1 * (-_a0 * 0 + 0 * _a1) + _b2 * (_a0 * _a1 - 0 * 0))",
     "_inv * (_b0 * _s2 + _b2 * (_a0 * _a1))"),
    ("_x + _y * (0 - _z * _w)", "_x - _y * (_z * _w)"),
    ("_x * _y", "_x * _y"),
])
def test_the_terms_of_zero_entries_are_left_out(code, want):
    assert _without_zeros(code) == want


@pytest.mark.parametrize(("code", "want"), [
    ("m * x * l * y", "m * l * x * y"),
    ("J + x + m - y", "J + m + x - y"),
    ("-J + x - m", "-J - m + x"),
    ("x - J - m", "x - (J + m)"),
    ("2.0 * x * m", "2.0 * m * x"),
    ("m * x + y", "m * x + y"),  # one parameter-only operand: nothing to gather
])
def test_parameter_only_operands_come_first_to_fold_into_one_constant(code, want):
    tree = _gathered(ast.parse(code, mode="eval").body, {"x", "y"})
    assert ast.unparse(tree) == want
