"""Compact results: no term that cancels survives in M, M', V, V', T or a drift. Each entry is
compared with sympy's own trigsimp of it (an independent simplifier): the engine's form may
not count more than 1.5 times the operations (measured worst 1.29, a drift entry of clmm; a
surviving sin^2 + cos^2 or cos 4 theta pair would exceed it). Entries above 80 operations and
square roots are left out to keep the test to seconds. The same bound holds for the models in
the product form (ur5, mobile_ur5), whose entries are compacted from it
(trigform.compact_product): the plain product form exceeded it on 22 of ur5's 50 checked
entries (an angle sum of the parallel joints expanded: 27 operations where trigsimp has 8),
one level of folding still on 12 of 66 (65 operations where trigsimp has 39)."""

from __future__ import annotations

import pytest
import sympy as sp

from derive.mechanics.trigform import (
    compact,
    compact_product,
    mixed_form,
    nested_fold,
    product_form,
    sine_form,
)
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


def _param(n):
    return pytest.param(n, marks=[pytest.mark.slow] if n in SLOW else [])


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


d = sp.Symbol("d", real=True)


@pytest.mark.parametrize(("entry", "compacted"), [
    # ur5's M[5]: the angle sum of its three parallel joints, expanded by the product form
    (-m * sp.sin(a + b + c) * sp.sin(d), -m * sp.sin(a + b + c) * sp.sin(d)),
    # ur5's M[21]: a wrist's sin^2 a sin^2 b, which the product form writes with cos^2
    (m * sp.sin(a) ** 2 * sp.sin(b) ** 2 + k, m * sp.sin(a) ** 2 * sp.sin(b) ** 2 + k),
    # a single angle: the product form is already the compact one
    (m * sp.cos(a) * sp.sin(b) + k, m * sp.cos(a) * sp.sin(b) + k),
])
def test_compact_product_folds_angle_sums_and_picks_the_reduction(entry, compacted):
    """From the product normal form (each sin of degree one, the engine's form of ur5) to
    the form that counts fewest operations; exact, and never more than the product form."""
    product = product_form(entry)
    assert product_form(product) == product
    got = compact_product(product)
    assert product_form(got - entry) == 0  # exact
    assert sp.count_ops(got) == sp.count_ops(compacted) <= sp.count_ops(product)
    assert product_form(sine_form(product) - entry) == 0


def test_nested_fold_pairs_terms_within_a_shared_factor():
    """ur5's M[1]: sin 2d (sin(a - b) - sin(a + b)), a pair the mixed form cannot see, as
    its terms are products of two sines; folded within the shared sin 2d, and the cos a it
    gives then shared with k cos a."""
    e = m * sp.sin(2 * d) * sp.sin(a - b) - m * sp.sin(2 * d) * sp.sin(a + b) + k * sp.cos(a)
    want = (k - 2 * m * sp.sin(b) * sp.sin(2 * d)) * sp.cos(a)
    got = nested_fold(e)
    assert product_form(got - e) == 0  # exact
    assert sp.count_ops(got) == sp.count_ops(want) < sp.count_ops(e)
    assert nested_fold(k * sp.cos(a) + m * sp.sin(b)) == k * sp.cos(a) + m * sp.sin(b)
