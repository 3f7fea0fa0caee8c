"""The paper-agreement table (issue 11): every status is pinned, the table covers the papers'
numbered equations, and each "differs" is re-derived here from the model file alone (not from
the engine) so that the stated difference is shown independently.

Paper 000 eq. 1-38 are covered by wmr, paper 001 eq. 1-27 by ddmm and clmm together.
"""

import json
from pathlib import Path

import pytest
import sympy as sp

from derive.models import load

GENERATED = Path(__file__).resolve().parents[2] / "generated"

# (paper, eq) -> status, per model (eq. 21 of paper 001 and eq. 9 have two rows, keyed by their
# quantity); a change of any status fails the test. The six statuses say how a row was
# decided: exact, at random points, shape only, against the project's reading of a garbled or
# unprinted equation (never "agrees", issue 31), differs, not derived.
EXACT, RANDOM, SHAPE = "agrees (exact)", "agrees (at random points)", "agrees (shape only)"
READING = "matches our reading"
EXPECTED = {
    "wmr": {
        **{("000", eq): EXACT for eq in
           ("1", "2", "3", "4", "6", "7", "14", "15", "16", "17", "18", "23-24", "25", "26",
            "27", "28")},
        ("000", "29"): READING,  # the OCR's last factor is uncertain
        ("000", "21"): READING,  # the printed matrix is illegible
        ("000", "9", "E_red"): EXACT, ("000", "9", "V_red"): EXACT,
        ("000", "5"): SHAPE,  # the paper prints no entries of M, V, E
        ("000", "12"): EXACT,  # the feedback of section 4 against the paper's form
        ("000", "22"): RANDOM,
        ("000", "37"): READING, ("000", "38"): READING,  # zero dynamics: a count, q' = 0
        ("000", "31"): "differs",  # the runtime's a2 has the opposite sign, deliberately
        **{("000", eq): "not derived" for eq in
           ("8", "10", "11", "13", "19", "20", "30", "32", "33", "34", "35", "36a")},
        ("000", "36b"): "differs",
    },
    "ddmm": {
        **{("001", eq): EXACT for eq in
           ("1", "2", "3", "4", "5", "6", "7", "16", "20", "23")},
        ("001", "21", "S"): EXACT, ("001", "21", "gram_det"): "differs",
        ("001", "17"): RANDOM, ("001", "22"): RANDOM,
        ("001", "19"): SHAPE,  # M q'' + V = E tau - A^T lambda: shapes only
        ("001", "14"): "differs",
        **{("001", eq): "not derived" for eq in ("18", "24", "25", "26")},
        # the error dynamics need relative degree 2 per output; the gains critical damping
        ("001", "27"): EXACT, ("001", "27b"): READING,
    },
    "clmm": {
        **{("001", eq): EXACT for eq in ("8", "9")},
        **{("001", eq): READING for eq in ("11", "12", "13")},  # the garbled eq. 11-13
        ("001", "10"): "not derived",
        ("001", "15"): "differs",
    },
}


def table(model: str) -> list[dict]:
    return json.loads((GENERATED / model / "manifest.json").read_text())["paper_agreement"]


@pytest.mark.parametrize("model", sorted(EXPECTED))
def test_every_status_is_as_recorded(model):
    rows = table(model)
    keys = [(r["paper"], r["eq"]) for r in rows]
    got = {}
    for r, key in zip(rows, keys, strict=True):
        if keys.count(key) > 1:
            key = (*key, r["quantity"])
        assert key not in got, key
        got[key] = r["status"]
    assert got == EXPECTED[model]


def test_the_statuses_are_the_six_of_the_report():
    from derive.emit.paper import STATUSES

    assert STATUSES == (EXACT, RANDOM, SHAPE, READING, "differs", "not derived")
    assert {r["status"] for m in EXPECTED for r in table(m)} == set(STATUSES)


def test_the_tables_cover_both_papers_numbered_equations():
    """Paper 000 eq. 1-38 in wmr (zero dynamics included); paper 001 eq. 1-27 in ddmm and clmm
    together (controller and gains included; eq. 15 and 8-13 are the CLMM's)."""
    def numbers(rows):
        out = set()
        for r in rows:
            for part in r["eq"].split("-"):
                out.add(int("".join(ch for ch in part if ch.isdigit())))
            if "-" in r["eq"]:
                a, b = (int(x) for x in r["eq"].split("-"))
                out |= set(range(a, b + 1))
        return out
    assert numbers(table("wmr")) >= set(range(1, 39))
    assert numbers(table("ddmm")) | numbers(table("clmm")) >= set(range(1, 28))


def test_differences_are_stated_in_the_manifest():
    by = {(m, r["eq"], r["quantity"]): r for m in EXPECTED for r in table(m)}
    assert by[("ddmm", "21", "gram_det")]["ratio"] == "r**2"
    assert by[("ddmm", "14", "family:task:det")]["ratio"] == "1/b"
    assert by[("clmm", "15", "family:task:det")]["ratio"] == "r**(-2)"
    L, b, beta, dk = sp.symbols("L b beta d_k")
    diff = sp.sympify(by[("wmr", "36b", "family:circle_modified:det")]["difference"],
                      locals={"L": L, "b": b, "beta": beta, "d_k": dk})
    assert sp.expand(diff - (L - b) * beta * (beta + dk)) == 0  # zero only when L = b


# -- each difference re-derived from the model file --------------------------------------

def sym(name):
    return sp.Symbol(name, real=True)


def test_gram_determinant_has_r4_where_paper_001_prints_r2():
    """Eq. (21): det(S^T S) of the model's S is r^4 (1 + l^2)/b^2; the paper prints
    (1 + l^2) r^2 / b^2, smaller by the factor r^2."""
    S = load("ddmm").null_space
    r, b, ell = sym("r"), sym("b"), sym("l")
    det = sp.factor(sp.trigsimp(sp.expand((S.T * S).det())))
    assert sp.simplify(det - r**4 * (1 + ell**2) / b**2) == 0
    assert sp.simplify(det / ((1 + ell**2) * r**2 / b**2)) == r**2


def _task_jacobian(name):
    mdl = load(name)
    h = sp.Matrix([o.expr for o in mdl.outputs[-1].outputs])
    return mdl, mdl.jacobian(h) * mdl.null_space


def test_det_J_carries_a_1_over_b_the_ocr_omits():
    """Eq. (14): det J = l l1 l2 r^2 sin(th2) / b for the model's J = dh/dq S; the OCR reads
    l l1 l2 r^2 sin(th2)."""
    mdl, J = _task_jacobian("ddmm")
    det = sp.factor(sp.trigsimp(sp.expand(J.det())))
    printed = sym("l") * sym("l1") * sym("l2") * sym("r") ** 2 * sp.sin(sym("th2"))
    assert sp.simplify(det / printed) == 1 / sym("b")


def test_det_Jc_lacks_the_r2_of_paper_001_because_the_speeds_differ():
    """Eq. (15): with eq. (11)'s speeds u1, u2 (velocities of F) det J_c = l1 l2 sin(th2); the
    paper prints l1 l2 r^2 sin(th2), whose speeds carry the wheel radius."""
    mdl, J = _task_jacobian("clmm")
    det = sp.factor(sp.trigsimp(sp.expand(J.det())))
    printed = sym("l1") * sym("l2") * sym("r") ** 2 * sp.sin(sym("th2"))
    assert sp.simplify(det / printed) == sym("r") ** -2


def test_eq_36b_holds_only_when_the_look_ahead_equals_b():
    """Paper 000 eq. (36b): with a2 = 1 and a1 = (1 + beta/d_k)/2 the modified output's
    det Phi vanishes where L beta^2 + (L d_k + b alpha) beta - b d_k alpha = 0, which is
    b (beta^2 + (d_k + alpha) beta - d_k alpha), the printed form, only for L = b."""
    mdl = load("wmr")
    fam = next(f for f in mdl.outputs if f.name == "circle_modified")
    S = mdl.null_space
    y1, y2 = (o.expr for o in fam.outputs)
    row1 = mdl.jacobian(sp.Matrix([y1])) * S  # d(y1')/d eta
    row2 = sp.Matrix([y2]).jacobian(mdl.eta)
    det = sp.Matrix.vstack(row1, row2).det()
    al, be, dk, L, b = sp.Symbol("alpha"), sp.Symbol("beta"), sp.Symbol("d_k", positive=True), \
        sym("L"), sym("b")
    phi, xf, yf = sym("phi"), sym("xf"), sym("yf")
    ex = -al * sp.cos(phi) + be * sp.sin(phi)
    ey = -al * sp.sin(phi) - be * sp.cos(phi)
    det = det.subs({sym("x0"): ex - L * sp.cos(phi) + xf, sym("y0"): ey - L * sp.sin(phi) + yf})
    det = det.subs({sym("a2"): 1, sym("a1"): (1 + be / dk) / 2})
    det = sp.simplify(sp.trigsimp(det).subs(sp.sqrt(al**2 + be**2), dk))
    num = sp.factor(sp.numer(sp.together(det)))
    derived = L * be**2 + (L * dk + b * al) * be - b * dk * al
    printed = be**2 + (dk + al) * be - dk * al
    assert sp.simplify(num / derived).free_symbols <= {sym("r"), b}  # a constant factor
    assert sp.expand(derived - b * printed) == sp.expand((L - b) * be * (be + dk))
    assert sp.expand(derived.subs(L, b) - b * printed) == 0
