"""The polynomial ring of derive/mechanics/trigpoly.py is the product form, computed faster:
a normal form (identities reduce to zero), the same expressions as trigform.product_form and
factor_terms, derivatives by the chain rule equal to SymPy's."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from derive.mechanics.trigform import _reduce_sines
from derive.mechanics.trigpoly import NotTrigPolynomial, TrigPolys, product_normal_form

a, b, c = sp.symbols("a b c", real=True)
x, y = sp.symbols("x y", real=True)


def product_form(e: sp.Expr) -> sp.Expr:
    """The product form by expression rewriting (trigform.product_form's own route)."""
    e = sp.expand(_reduce_sines(sp.expand(sp.expand_trig(e))))
    return sp.factor_terms(sp.expand(_reduce_sines(e)))


def test_identities_reduce_to_zero():
    zero = [sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1,
            sp.cos(a + b) - sp.cos(a) * sp.cos(b) + sp.sin(a) * sp.sin(b),
            sp.sin(2 * a - b) - sp.sin(2 * a) * sp.cos(b) + sp.cos(2 * a) * sp.sin(b),
            sp.sin(a) ** 3 - sp.sin(a) + sp.sin(a) * sp.cos(a) ** 2,
            x * (sp.sin(a + b + c) ** 2 + sp.cos(a + b + c) ** 2) - x]
    for e in zero:
        assert product_normal_form(e) == 0, e
    assert product_normal_form(sp.sin(2 * a)) == 2 * sp.sin(a) * sp.cos(a)


def _random_trig_polynomial(rng: random.Random) -> sp.Expr:
    atoms = [sp.sin(a), sp.cos(a), sp.sin(a + b), sp.cos(b - 2 * c), sp.sin(-c), x, y, 1 / y]
    coeffs = [1, -1, 2, -3, sp.Rational(1, 2), sp.Rational(-3, 4), sp.Rational(7, 3)]
    return sp.Add(*(rng.choice(coeffs) * sp.Mul(*rng.sample(atoms, rng.randint(0, 3)))
                    * rng.choice(atoms) ** rng.randint(0, 2) for _ in range(rng.randint(1, 4))))


def test_the_ring_gives_the_expressions_of_the_product_form():
    rng = random.Random(19)
    for _ in range(100):
        e = _random_trig_polynomial(rng) * _random_trig_polynomial(rng)
        assert product_normal_form(e) == product_form(e), e


def test_derivatives_follow_the_chain_rule():
    rng = random.Random(20)
    P = TrigPolys([a, b, c], [x, y, a], inverted=[y])
    for _ in range(40):
        e = _random_trig_polynomial(rng) + a * x * sp.cos(b)
        for v in (a, b, x, y):
            assert P.expr(P.diff(P(e), v)) == product_form(sp.diff(e, v)), (e, v)


def test_what_is_no_trigonometric_polynomial_is_refused():
    for e in (x / (x + y) * sp.sin(a), sp.sqrt(x) * sp.sin(a), sp.cos(a + sp.pi / 4),
              sp.Float(0.5) * sp.sin(a), sp.sin(a) / sp.cos(b)):
        with pytest.raises(NotTrigPolynomial):
            product_normal_form(e)


def test_the_ring_gives_the_expressions_of_the_fourier_form():
    from derive.mechanics import planar
    from derive.mechanics.trigpoly import fourier_normal_form

    rng = random.Random(21)
    for _ in range(60):
        e = _random_trig_polynomial(rng) * _random_trig_polynomial(rng)
        got = fourier_normal_form(e, planar._coefficient)
        assert got == planar._canon_by_expansion(e), e
    assert fourier_normal_form(sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1, planar._coefficient) == 0
    assert fourier_normal_form(2 * sp.sin(a) * sp.cos(b), planar._coefficient) == (
        sp.sin(a - b) + sp.sin(a + b))
