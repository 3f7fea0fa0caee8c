"""The count the forward dynamics' form is chosen by without a CSE (derive/emit/factoring.py,
``shared_ops``, issue 28 item 5): straight-line code computing every distinct subexpression
once. It never exceeds the tree count (SymPy's count_ops without rewriting), counts a
repeated subexpression once, and is what a CSE of the expressions leaves, give or take the
sums and products CSE pairs up by their arguments."""

from __future__ import annotations

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from derive.emit.factoring import _ops, shared_ops

x, y, z = sp.symbols("x y z", real=True)
ATOMS = [x, y, z, sp.sin(x), sp.cos(y), sp.Rational(3, 7)]


def _tree_ops(exprs):
    return _ops([], exprs)


def test_a_repeated_subexpression_is_counted_once():
    s = sp.sin(x + y)  # two operations: x + y, sin
    assert shared_ops([s * z, s + z]) == 2 + 1 + 1
    assert _tree_ops([s * z, s + z]) == 2 * 2 + 1 + 1


def test_names_and_numbers_cost_nothing():
    assert shared_ops([x, sp.Integer(3), sp.Rational(1, 2)]) == 0


expressions = st.recursive(st.sampled_from(ATOMS), lambda inner: st.one_of(
    st.lists(inner, min_size=2, max_size=3).map(lambda a: sp.Add(*a)),
    st.lists(inner, min_size=2, max_size=3).map(lambda a: sp.Mul(*a)),
    inner.map(sp.sin)), max_leaves=12)


@settings(max_examples=200, derandomize=True, deadline=None)
@given(st.lists(expressions, min_size=1, max_size=4))
def test_the_shared_count_is_at_most_the_tree_count_and_at_least_the_cse(exprs):
    shared = shared_ops(exprs)
    assert shared <= _tree_ops(exprs)
    replacements, reduced = sp.cse(exprs, order="canonical")
    assert _ops(replacements, reduced) <= shared
