"""The factoring's shortcuts (derive/emit/factoring.py, issue 28 item 5) build exactly what
SymPy builds: a product less one factor and a negated product are taken from the product's
own canonical factors instead of being built (flattened, sorted) again, which is where large
sums spent their time. Wherever a shortcut answers, its expression is SymPy's, node for node
(srepr), so the kernels' bytes and operation counts do not change; where SymPy would
distribute a number over a sum, the shortcut declines."""

from __future__ import annotations

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from derive.emit.factoring import _factor_sum, _factors, _negated, _quotient

x, y, z, w = sp.symbols("x y z w", real=True)
ATOMS = [x, y, z, w, sp.sin(x), sp.cos(y), x + y, z - w, sp.sqrt(2), 1 / z]
numbers = st.sampled_from([1, -1, 2, -3, sp.Rational(1, 2), sp.Rational(-5, 3)])
factor = st.tuples(st.sampled_from(ATOMS), st.integers(1, 3)).map(lambda t: t[0] ** t[1])
product = st.tuples(numbers, st.lists(factor, min_size=1, max_size=4)).map(
    lambda t: sp.Mul(t[0], *t[1]))


@settings(max_examples=300, derandomize=True, deadline=None)
@given(product)
def test_a_product_less_one_factor_is_sympys_quotient(t):
    for base, exp in _factors(t).items():
        q = _quotient(t, base, exp)
        if q is not None:
            assert sp.srepr(q) == sp.srepr(t / base), (t, base)


@settings(max_examples=300, derandomize=True, deadline=None)
@given(product)
def test_a_negated_product_is_sympys_negation(t):
    n = _negated(t)
    if n is not None:
        assert sp.srepr(n) == sp.srepr(-t), t


def test_a_number_times_a_sum_is_left_to_sympy():
    t = 2 * x * (y + z)
    assert _quotient(t, x, 1) is None  # SymPy gives 2*y + 2*z, a sum, not 2*(y + z)
    assert t / x == 2 * y + 2 * z
    assert _quotient(x ** 2 * y, x, 2) is None  # y*x: the factor's place may move


@settings(max_examples=150, derandomize=True, deadline=None)
@given(st.lists(product, min_size=1, max_size=8))
def test_a_factored_sum_keeps_its_value(terms):
    total = sp.Add(*terms)
    got = _factor_sum(list(sp.Add.make_args(total)))
    assert sp.expand(got - total) == 0


def test_the_shortcuts_answer_for_plain_products():
    t = -2 * x * y * sp.sin(z)
    assert sp.srepr(_quotient(t, y, 1)) == sp.srepr(-2 * x * sp.sin(z))
    assert sp.srepr(_quotient(-x * y, x, 1)) == sp.srepr(-y)
    assert sp.srepr(_negated(t)) == sp.srepr(2 * x * y * sp.sin(z))
    assert sp.srepr(_negated(-x)) == sp.srepr(x)
