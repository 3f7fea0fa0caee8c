"""The report at normal zoom (issue 21): every piece of mathematics typeset as mathematics,
matrices at full size, multi-letter symbols as one symbol, the simplifications and the
singular sets' meanings stated, and template words only where they hold.

The checks of derive/emit/texlint.py (which ``make report`` runs) are specified here on small
inputs, then run on every emitted report.
"""

import json
import re
from pathlib import Path

import pytest
import sympy as sp

from derive.emit import texlint
from derive.emit.texmath import ReportPrinter, decimals, markup, spread, symbol_tex, unit_tex

GENERATED = Path(__file__).resolve().parents[2] / "generated"
MODELS = ("wmr", "ddmm", "clmm", "tractor_trailer", "double_pendulum", "ur5", "mobile_ur5")
DOC = r"\begin{document}"


def tex(model: str) -> str:
    return (GENERATED / model / "equations.tex").read_text()


def lint(body: str, names=("xL", "th1", "lc1", "x_F")) -> list[str]:
    return texlint.problems(DOC + body, names)


# -- the checks, on small inputs ----------------------------------------------------------

@pytest.mark.parametrize("body", [
    r"$\begin{bmatrix} \frac{r}{2} & 0 \end{bmatrix}$",
    r"\begin{equation*} \begin{bmatrix} 1 \\ \tfrac12 \end{bmatrix} \end{equation*}",
])
def test_a_text_style_fraction_in_a_matrix_fails(body):
    assert any("fraction in a matrix" in p for p in lint(body))


def test_a_display_style_fraction_in_a_matrix_passes():
    assert lint(r"$\begin{bmatrix} \displaystyle \frac{r}{2} & 0 \\[1ex] 1 & c \end{bmatrix}$") \
        == []


@pytest.mark.parametrize("prose", [
    "speeds v = [theta_l', theta_r']", "the q'' term", "kg m^2", "l1 * l2", "l1 lc2 cos(th2)",
    "omega = hypot(u1, u2)", "gamma = atan2(u2, u1)", "E tau - A^T lambda", "mount point x_F",
])
def test_an_ascii_formula_in_prose_fails(prose):
    assert lint(markup(prose)), prose


def test_ascii_in_a_text_group_inside_math_fails():
    assert lint(r"\begin{align*} c &= \frac{r}{2b} && \text{(th1 in the OCR)} \end{align*}")


@pytest.mark.parametrize("prose", [
    "the paper's sign; the links' centre of mass", "a distance $l$ ahead of $G$",
    r"$\dot x_F = R(\phi)\,[u_1, u_2]$, $M'\dot\eta + V' = S^{T}E\tau - A^{T}\lambda$",
    r"$\gamma = \operatorname{atan2}(u_2, u_1)$", "eq. (5)-(7), Table 1, 2\\% settling",
])
def test_mathematics_in_math_markup_passes(prose):
    assert lint(markup(prose)) == [], prose


def test_a_multi_letter_symbol_set_as_a_product_fails():
    assert any("set as a product" in p for p in lint(r"$y = xL + lc_{1}$"))
    assert lint(r"$y = x_{L} + l_{c1}$") == []


SCI = r"\cdot 10^"


def test_a_tiny_factor_before_a_bracket_of_huge_coefficients_fails():
    one = (r"\begin{align*} M &= - 2.0 \cdot 10^{-13} s_{1} \Bigl( 8.34276 \cdot 10^{10} "
           r"c_{3}^{2} \\ &\quad {}+ 1.18278 \cdot 10^{12} \Bigr) \end{align*}")
    assert any("scientific notation" in p for p in lint(one))
    assert any("scientific notation" in p
               for p in lint(r"$2.0 \cdot 10^{-9} g (4.7325 \cdot 10^{7} m + 1)$"))


@pytest.mark.parametrize("body", [
    r"$0.0166855 s_{1} c_{3}^{2} + 0.236556 s_{1}$",  # the factor spread into the terms
    r"$1.0 \cdot 10^{-14} ( - 19371 s_{1} + 20 c_{2})$",  # plain numbers in the bracket
    r"$1.28771 \cdot 10^{-11} \sin{(q )} + 2.0 \cdot 10^{6} (x + 1)$",
    r"$2.0 \cdot 10^{-13} \sin{(x )} + (3.1 \cdot 10^{8} y + 1)$",  # a new term, not a factor
])
def test_a_scientific_number_without_such_a_bracket_passes(body):
    assert lint(body) == [], body


def test_a_pulled_out_gcd_prints_spread_into_the_sum():
    """factor_terms' gcd of URDF decimals, 2e-13 (8.34276e10 cos^2 y + 1.18278e12), prints
    as 0.0166855 cos^2 y + 0.236556 times sin x: the same value, no scientific notation."""
    x, y, m = sp.symbols("x y m")
    inner = sp.Rational(834276, 10) * 10**6 * sp.cos(y) ** 2 + sp.Rational(118278, 10**5) * 10**12
    e = sp.Rational(-1, 5 * 10**12) * sp.sin(x) * inner + m
    pr = ReportPrinter({}, {})
    assert SCI in sp.latex(decimals(e))  # as SymPy prints it
    out = pr.tex(e)
    assert SCI not in out and "0.0166855" in out and "0.236556" in out, out
    assert sp.simplify(spread(e) - e) == 0
    small = sp.Rational(3, 40) * sp.sin(x) * (2 * m + 1)  # nothing printed in scientific form
    assert spread(small) == small


def test_urdf_parameters_and_inputs_print_with_the_link_or_joint_name():
    report = tex("mobile_ur5")
    assert r"m_{\texttt{wrist\_3\_link}}" in report and r"\mathrm{m\_wrist" not in report
    # joint coordinates print q_i, inputs tau_i, the joint's name in the coordinate table
    assert r"$\tau_{1}$" in report and r"\tau_{left wheel}" not in report
    assert r"torque at joint $\texttt{left\_wheel\_joint}$" in report


def test_symbols_from_the_models_names():
    assert symbol_tex("xL") == "x_{L}" and symbol_tex("lc1") == "l_{c1}"
    assert symbol_tex("th2") == r"\theta_{2}" and symbol_tex("theta0") == r"\theta_{0}"
    assert symbol_tex("m0") == sp.latex(sp.Symbol("m0"))
    assert symbol_tex("elbow") == r"\mathrm{elbow}"  # a word stays a word
    assert unit_tex("kg m^2") == r"\mathrm{kg}\,\mathrm{m}^{2}"
    assert unit_tex("rad/s") == r"\mathrm{rad}/\mathrm{s}"


def test_markup_keeps_math_and_escapes_text():
    assert markup(r"wheel $\dot\theta_r$ of a_b & c") == r"wheel $\dot\theta_r$ of a\_b \& c"
    with pytest.raises(ValueError, match="unbalanced"):
        markup("a $b")


# -- the emitted reports ------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_every_report_passes_the_checks(model):
    manifest = json.loads((GENERATED / model / "manifest.json").read_text())
    assert texlint.problems(tex(model), texlint.model_names(manifest)) == []


@pytest.mark.parametrize("model", MODELS)
def test_no_identity_rows(model):
    """An output that is a coordinate is named, not 'derived' (no x_F = x_F)."""
    for line in tex(model).splitlines():
        m = re.match(r"^(.+?) &= (.+?)( \\\\)?$", line)
        assert not (m and m.group(1).strip() == m.group(2).strip()), line


def _section(text: str, start: str, end: str) -> str:
    return text.split(start, 1)[1].split(end, 1)[0]


@pytest.mark.parametrize("family", ["circle_modified", "line_modified"])
def test_held_constants_are_stated_beside_the_drift(family):
    """wmr's modified families hold a1, a2 constant: the drift section says so, and what it
    means (a sampled-data law)."""
    sec = _section(tex("wmr"), rf"\label{{sec:fam-{family}}}", r"\subsection")
    drift = _section(sec, "Drift", "Determinant")
    assert r"$a_1$ and $a_2$ are treated as constants" in drift
    assert "sampled-data" in drift and "one control period" in drift
    summary = tex("wmr").split(r"\newpage")[0]
    assert summary.count("sampled-data") == 2  # beside each modified family's det Phi


def test_clmm_states_the_steering_branch_point():
    t = tex("clmm")
    assert r"\operatorname{atan2}(u_2, u_1)$, is undefined where $u_1 = u_2 = 0$" in t
    assert "lateral (no-slip) reaction" in t  # how the steered wheel produces f_2


def test_a_substitution_for_a_comparison_is_stated():
    row = _section(tex("ddmm"), "001 (17)", r"\\[2pt]")
    assert "compared with $d_{0} = 0$" in row


@pytest.mark.parametrize("model, sentences", [
    ("wmr", ["points along the radius", "heading is normal to the line", "line: $A = B = 0$",
             "axle centre, which cannot move sideways", "in the same proportion"]),
    ("ddmm", ["stretched or folded", "loses a degree of freedom"]),
    ("clmm", ["stretched or folded"]),
    ("tractor_trailer", ["straight driving, the normal operating state"]),
])
def test_every_singular_set_has_its_meaning(model, sentences):
    body = tex(model).split(r"\newpage", 1)[1]
    for s in sentences:
        assert s in body, s


def test_a_declared_meaning_that_is_no_factor_is_an_error(wmr_derivation):
    import dataclasses

    from derive.emit.latex import Report, family_report

    fa = next(f for f in wmr_derivation.families if f.family.name == "line")
    bad = dataclasses.replace(fa.family, singular_meanings=((sp.Symbol("A", real=True) + 1,
                                                             "typo"),))
    with pytest.raises(ValueError, match="no factor of det Phi"):
        family_report(Report(wmr_derivation), dataclasses.replace(fa, family=bad))


def test_line_families_are_factored_in_named_forms():
    """det Phi of line_modified in the line's alpha, beta (issue 21): a1 L beta - a2 (1 - a1)
    b alpha up to the constant in front, not a six-term polynomial."""
    sec = _section(tex("wmr"), r"\label{sec:fam-line_modified}", r"\section")
    det = _section(sec, "Determinant:", r"\end{align*}")
    assert r"\alpha" in det and r"\beta" in det and r"\nu" in det
    assert "c_{\\phi}" not in det and "s_{\\phi}" not in det


def test_a_model_without_a_paper_gets_no_paper_words_and_its_own_heading():
    t = tex("tractor_trailer").split(DOC)[1]
    assert "paper's" not in t and "papers'" not in t and "Agreement" not in t
    assert r"R(\theta_{0})" in t and r"R(\phi)" not in t
    assert "x_{L}" in t
