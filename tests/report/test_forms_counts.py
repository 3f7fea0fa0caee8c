"""The report's shortcuts compute what SymPy computes (derive/emit/forms.py): forms.count_ops
is sp.count_ops, counted once per distinct sub-expression; the shortcuts only change the
report's emission time, never its text."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from derive.derivation import stored
from derive.emit import forms

x, y, z = sp.symbols("x y z", real=True)
LEAVES = [x, y, z, sp.Integer(2), sp.Integer(-3), sp.Rational(1, 2), sp.Rational(-5, 3),
          sp.pi, sp.E, sp.Float(0.25), sp.Integer(1), sp.Integer(-1)]


def _build(tree):
    op, *args = tree
    args = [_build(a) if isinstance(a, tuple) else a for a in args]
    return {"add": lambda a, b: a + b, "sub": lambda a, b: a - b, "mul": lambda a, b: a * b,
            "div": lambda a, b: a / b if b != 0 else a, "neg": lambda a, b: -a * b,
            "pow": lambda a, b: a ** sp.Rational(b.p % 5 - 2, 2) if b.is_Rational else a,
            "sin": lambda a, b: sp.sin(a) * b, "cos": lambda a, b: sp.cos(a + b),
            "sqrt": lambda a, b: sp.sqrt(a ** 2 + b ** 2), "exp": lambda a, b: sp.exp(a) - b,
            "abs": lambda a, b: sp.Abs(a) * b}[op](*args)


TREES = st.recursive(st.sampled_from(LEAVES),
                     lambda inner: st.tuples(st.sampled_from(
                         ["add", "sub", "mul", "div", "neg", "pow", "sin", "cos", "sqrt",
                          "exp", "abs"]), inner, inner), max_leaves=12)


@settings(max_examples=400, deadline=None)
@given(TREES)
def test_count_ops_is_sympys_on_random_expressions(tree):
    e = _build(tree) if isinstance(tree, tuple) else tree
    forms.forget()
    assert forms.count_ops(e) == sp.count_ops(e)
    assert forms.count_ops(sp.expand(e)) == sp.count_ops(sp.expand(e))


def test_count_ops_is_sympys_on_the_entries_a_report_prints():
    """M, V and V' of a planar and a spatial model, whole and per sub-expression (the memo
    holds the sub-expressions' counts: a count taken from it must be the fresh one)."""
    for name in ("ddmm", "spatial_mm"):
        dv = stored(name)
        for X in (dv.M, dv.V, dv.V_red):
            for e in X:
                assert forms.count_ops(e) == sp.count_ops(e)
                for sub in sp.preorder_traversal(e):
                    if isinstance(sub, sp.Expr):
                        assert forms.count_ops(sub) == sp.count_ops(sub), sub


def _blocks():
    """Every block of eliminating report names a report solves (forms.Names.blocks): the
    model's names, each family's, and the paper check's union of them."""
    from derive.emit.paper import _names
    from derive.models import load

    out = []
    for name in ("wmr", "ddmm", "clmm", "tractor_trailer", "spatial_mm"):
        mdl = load(name)
        sets = [mdl.report_names, *(mdl.report_names + f.report_names for f in mdl.outputs)]
        for names in [forms.Names(mdl, tuple(s)) for s in sets] + [_names(stored(name))]:
            out += [b for b in names.blocks() if isinstance(b, tuple) and b not in out]
    return out


def test_linear_solution_is_linsolves_for_every_block_of_names():
    blocks = _blocks()
    assert len(blocks) >= 4  # wmr's c, its circle's, its line's and its alpha, beta
    for blk in blocks:
        syms = [sp.Symbol(nm.eliminates, real=True) for nm in blk]
        eqs = [nm.definition - nm.symbol for nm in blk]
        (sol,) = sp.linsolve(eqs, syms)
        assert forms.linear_solution(eqs, syms) == dict(zip(syms, sol, strict=True))


def test_linear_solution_keeps_linsolves_form_and_its_errors():
    a, b = sp.symbols("a b", real=True)
    c, s = sp.cos(x), sp.sin(x)
    eqs = [a * c + b * s - y, b * c - a * s - z]
    (sol,) = sp.linsolve(eqs, [a, b])
    got = forms.linear_solution(eqs, [a, b])
    assert got == dict(zip([a, b], sol, strict=True))
    assert got[a] == y * c / (s**2 + c**2) - z * s / (s**2 + c**2)  # not simplified to 1
    with pytest.raises(ValueError):
        forms.linear_solution([a * sp.cos(a) - y], [a])
    with pytest.raises(ValueError):
        forms.linear_solution([a * b - y, a - z], [a, b])
