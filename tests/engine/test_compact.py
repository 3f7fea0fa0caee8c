"""Compact results: no term that cancels survives in M, M', V, V', T or a drift. Each entry is
compared with sympy's own trigsimp of it (an independent simplifier): the engine's form may
not count more than 1.5 times the operations (measured worst 1.29, a drift entry of clmm; a
surviving sin^2 + cos^2 or cos 4 theta pair would exceed it). Entries above 80 operations and
square roots are left out to keep the test to seconds."""

from __future__ import annotations

import pytest
import sympy as sp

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


#: Known gap, kept visible: spatial_mm's M and M' entries such as sin(a - b) + sin(a + b) stay in
#: the Fourier form, because trigform.compact chooses between the Fourier and the fully expanded
#: product form and neither is 2 sin a cos b (34 ops against trigsimp's 16). Strict: the test
#: fails once the engine folds them, so the mark must then go.
GAPS = {"spatial_mm": pytest.mark.xfail(strict=True, reason="mixed trig form not found")}


def _param(n):
    marks = [pytest.mark.slow] if n in SLOW else []
    return pytest.param(n, marks=[*marks, *([GAPS[n]] if n in GAPS else [])])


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
