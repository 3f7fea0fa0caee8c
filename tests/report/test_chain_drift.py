"""The report prints the circle drifts by the chain rule through d_k, e_x, e_y (issue 11); with
every name substituted back they must equal the engine's drift, and the report's rewriting of
det Phi in the names must be the engine's det Phi."""

import random

import sympy as sp

from derive.emit.forms import Names
from derive.emit.latex import Report, chain_drift


def at_random_points(a, b, rng, n=5):
    syms = sorted(a.free_symbols | b.free_symbols, key=sp.default_sort_key)
    f = sp.lambdify(syms, a - b, "math")
    g = sp.lambdify(syms, b, "math")
    worst = 0.0
    for _ in range(n):
        vals = [rng.uniform(0.3, 1.7) for _ in syms]
        worst = max(worst, abs(f(*vals)) / (1 + abs(g(*vals))))
    return worst


def test_chain_rule_drift_equals_the_engines(wmr_derivation):
    dv = wmr_derivation
    rp = Report(dv)
    rng = random.Random(3)
    for fa in dv.families:
        if not fa.family.report_names:
            continue
        names = Names(dv.model, dv.model.report_names + fa.family.report_names)
        lines, drift, cnames = chain_drift(rp, fa, names)
        subs = dict(lines)
        for mine, engine in zip(drift, fa.drift, strict=True):
            e = mine
            for _ in range(3):  # z'' -> z' -> z (the chain lines refer to each other)
                e = e.subs(subs)
            e = dv.model.expand_abbreviations(cnames.expand(e))
            ref = dv.model.expand_abbreviations(engine)
            assert at_random_points(e, ref, rng) < 1e-9, fa.family.name


def test_det_phi_in_the_names_is_the_engines(wmr_derivation):
    dv = wmr_derivation
    rng = random.Random(4)
    for fa in dv.families:
        names = Names(dv.model, dv.model.report_names + fa.family.report_names)
        back = names.expand(names.rewrite(fa.det))
        assert at_random_points(back, fa.det, rng) < 1e-9, fa.family.name


def test_a_model_that_names_no_sub_expressions_still_gets_its_drifts_printed(wmr_derivation):
    """A wmr copy without report names (a user's robot): the circle drift, a root of a long
    sum, is shown through named sub-expressions rather than expanded (expanding it took more
    than ten minutes), and the kappa lines substituted back give the engine's drift."""
    import dataclasses

    from derive.emit.latex import family_report

    dv = wmr_derivation
    bare = dataclasses.replace(dv.model, report_names=())
    fa = next(f for f in dv.families if f.family.name == "circle")
    fa = dataclasses.replace(fa, family=dataclasses.replace(fa.family, report_names=()))
    rp = Report(dataclasses.replace(dv, model=bare, families=(fa,)))
    out = family_report(rp, fa)
    drift = out["drift"]
    nonzero = [(i, e) for i, e in enumerate(fa.drift) if e != 0]
    assert len(drift["rows"]) == len(nonzero) and drift["where"]  # entries and kappa lines
    subs, reduced = drift["cse"]
    rng = random.Random(5)
    for row, (i, engine) in zip(drift["rows"], nonzero, strict=True):
        assert row[0].startswith(rf"\delta_{{{i + 1}}}")
        e = reduced[(i, 0)]
        for z, sub in reversed(subs):  # substitute the kappa lines back, last first
            e = e.subs(z, sub)
        assert at_random_points(e, engine, rng) < 1e-12, i
