"""Compact results: no term that cancels survives in M, M', V, V', T or a drift. Each entry is
compared with sympy's own trigsimp of it (an independent simplifier): the engine's form may
not count more than 1.5 times the operations (measured worst 1.29, a drift entry of clmm; a
surviving sin^2 + cos^2 or cos 4 theta pair would exceed it). Entries above 80 operations and
square roots are left out to keep the test to seconds."""

from __future__ import annotations

import pytest
import sympy as sp

from derive.mechanics.trigform import compact, mixed_form
from derive.models import NAMES

from .conftest import stored

LIMIT = 80
SLOW = ("ddmm", "clmm",  # trigsimp of their arm entries takes ~10 s each: `make test-all`
        "ur5", "mobile_ur5")  # six-joint URDF arms: minutes


def quantities(dv):
    yield "M", dv.M
    yield "M'", dv.M_red
    yield "V", dv.V
    yield "V'", dv.V_red
    yield "T", sp.Matrix([dv.kinetic_energy])
    for fa in dv.families:
        yield f"drift {fa.family.name}", fa.drift


#: Product-form models (URDF arms) are not compacted entry by entry: the angle sums of a
#: UR5's parallel joints stay expanded (M[5]: 27 operations, trigsimp 8). Compacting each
#: entry's product, sine and Fourier forms was tried and costs 10-13x the derivation
#: (mobile_ur5 4.6 -> 62 s CPU, past issue 19's 60 s); the kernels are CSE'd either way.
UNCOMPACTED = ("ur5", "mobile_ur5")


def _param(n):
    marks = [pytest.mark.slow] if n in SLOW else []
    if n in UNCOMPACTED:
        marks.append(pytest.mark.xfail(strict=True, reason="product form not compacted per "
                                                           "entry (UNCOMPACTED)"))
    return pytest.param(n, marks=marks)


@pytest.mark.parametrize("name", [_param(n) for n in NAMES])
def test_no_cancelling_terms(name):
    dv = stored(name)
    checked = 0
    for label, X in quantities(dv):
        for idx, e in enumerate(X):
            ops = sp.count_ops(e)
            roots = any(p.exp.is_Rational and p.exp.q != 1 for p in e.atoms(sp.Pow))
            if ops == 0 or ops > LIMIT or roots:
                continue
            ref = sp.count_ops(sp.trigsimp(e))
            assert ops <= 1.5 * ref, f"{name} {label}[{idx}]: {ops} ops, trigsimp {ref}: {e}"
            checked += 1
    assert checked >= 10


a, b, c, m, k = sp.symbols("a b c m k", real=True)


@pytest.mark.parametrize(("fourier", "mixed"), [
    (sp.sin(a - b) + sp.sin(a + b), 2 * sp.sin(a) * sp.cos(b)),
    (sp.sin(a + b) - sp.sin(a - b), 2 * sp.cos(a) * sp.sin(b)),
    (m * sp.cos(a - b) / 2 + m * sp.cos(a + b) / 2, m * sp.cos(a) * sp.cos(b)),
    ((m + k) * (sp.cos(a - b) - sp.cos(a + b)), 2 * sp.sin(a) * sp.sin(b) * (m + k)),
    # spatial_mm's M[3]: a heading-shoulder angle times the cosine of the elbow (+ wrist)
    (-m * sp.sin(a + b - c) / 2 - m * sp.sin(a + b + c) / 2, -m * sp.sin(a + b) * sp.cos(c)),
])
def test_sum_to_product_pairs(fourier, mixed):
    """sin u + sin v = 2 sin x cos y etc. with x = (u + v)/2, y = (u - v)/2, for two terms
    whose coefficients are equal or opposite; and compact picks it, having fewer ops."""
    got = mixed_form(fourier)
    assert sp.expand(got - mixed) == 0 and sp.count_ops(got) == sp.count_ops(mixed)
    assert sp.expand(sp.expand_trig(got - fourier)) == 0  # exact
    assert sp.count_ops(compact(fourier)) == sp.count_ops(mixed) < sp.count_ops(fourier)


@pytest.mark.parametrize("fourier", [
    sp.cos(a) + sp.cos(b),  # x = (a + b)/2: half angles, never
    m * sp.sin(a - b) + k * sp.sin(a + b),  # coefficients neither equal nor opposite
    sp.sin(a - b) + sp.cos(a + b),  # a sine and a cosine
])
def test_no_pair_without_whole_angles_and_matching_coefficients(fourier):
    assert mixed_form(fourier) == fourier
