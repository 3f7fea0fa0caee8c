"""The emitted reports (generated/<model>/equations.tex) read like a paper (issue 11): no scaled
formulas, no operation counts, no code strings; the papers' notation; a summary first; the
longest equation of M', V', T and the drifts at most a few display lines.
"""

import re
from pathlib import Path

import pytest

GENERATED = Path(__file__).resolve().parents[2] / "generated"
MODELS = ("wmr", "ddmm", "clmm")
MAX_ROWS = 9  # display lines of the longest single equation (ddmm V'_1: 9 today)


def tex(model: str) -> str:
    return (GENERATED / model / "equations.tex").read_text()


def equations(text: str, lhs: str) -> list[int]:
    """Display lines of every equation whose left-hand side starts with ``lhs``."""
    out, cur = [], None
    for line in text.splitlines():
        if line.startswith(lhs) and "&=" in line:
            cur = 1
            out.append(cur)
        elif cur is not None and line.startswith(r"&\quad"):
            out[-1] += 1
        else:
            cur = None
    return out


@pytest.mark.parametrize("model", MODELS)
def test_no_scaled_formula_no_operation_count_no_code(model):
    t = tex(model)
    assert not re.search(r"\\(resizebox|scalebox|fitline)", t)
    assert "operations" not in t
    # the checks section names the kernels and tests that check (issue 31), the runtime's
    # section the identifiers the runtime reads: code by design
    body = re.sub(r"\\section\{(Checks|What the runtime reads)\}.*?(?=\\section|\\end\{document)",
                  "", t.split(r"\begin{document}")[1], flags=re.S)
    assert r"\texttt{" not in body.replace(
        r"\texttt{derive/emit/paper.py}", "").replace(f"\\texttt{{derive/models/{model}.py}}", "")
    assert "never" not in t


@pytest.mark.parametrize("model", MODELS)
def test_display_math_only_and_short_equations(model):
    t = tex(model)
    for lhs in ("M'_{", "V'_{", r"\delta_{", "T &"):
        rows = equations(t, lhs.split(" ")[0])
        assert max(rows, default=0) <= MAX_ROWS, (lhs, rows)
    assert r"\begin{align*}" in t


@pytest.mark.parametrize("model, symbols", [
    # wmr: cos phi, not c_phi beside the paper's c = r/(2b) (issue 31)
    ("wmr", [r"x_f", r"x_L", r"\dot{\theta}_{r}", r"\cos \phi", r"d_k", r"\alpha", r"\beta"]),
    ("ddmm", [r"\theta_1", r"l_{c1}", r"l_{c2}", r"\mu_1", r"s_{12}", r"R(\phi)"]),
    ("clmm", [r"\theta_2", r"l_{c1}", r"c_{\phi}", r"R(\phi)"]),
])
def test_the_papers_notation(model, symbols):
    t = tex(model)
    assert model != "wmr" or r"c_{\phi}" not in t
    for s in symbols:
        assert s in t, s
    # distinct symbols: drift delta, relative degree rho, Lagrangian \mathcal{L}
    assert r"\delta" in t and r"\rho" in t and r"\mathcal{L}" in t
    for code in ("th1", "lc1", "xL", "**"):
        assert code not in t.split(r"\begin{document}")[1].split(r"\section{Agreement")[0] \
            .replace("derive/models", ""), code


@pytest.mark.parametrize("model", MODELS)
def test_summary_page_comes_first(model):
    body = tex(model).split(r"\begin{document}")[1]
    summary, rest = body.split(r"\newpage", 1)
    assert r"\section*{Summary}" in summary
    assert r"\det\Phi" in summary and "Agreement with the papers" in summary
    assert r"\section{Conventions" in rest
