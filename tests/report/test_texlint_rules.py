"""texlint's rules of issue 31 (derive/emit/texlint.py 5-8), each shown to catch its case and
to pass the report's own form."""

from derive.emit import texlint

DOC = "\\begin{document}\n%s\n\\end{document}\n"


def problems(body: str) -> list[str]:
    return texlint.problems(DOC % body, [])


def test_a_code_name_set_as_a_symbol_is_caught_a_subscript_is_not():
    assert problems(r"\begin{align*} \dot{\mathrm{shoulder\_lift}} &= 1 \end{align*}")
    assert problems(r"\begin{equation*} x = \mathrm{shoulder\_lift} \end{equation*}")
    assert not problems(r"\begin{equation*} m_{\mathrm{wrist\_3\_link}} = \dot q_{2}"
                        r"\end{equation*}")


def test_a_scaled_row_of_A_is_caught_a_unit_row_is_not():
    scaled = r"\begin{equation*} A(q) = \begin{bmatrix} 100 c_{\psi} & -23 \\ - s_{\psi} & 0" \
             r"\end{bmatrix} \end{equation*}"
    unit = scaled.replace("100 c_{\\psi} & -23", "c_{\\psi} & -0.23")
    assert any("scaled row" in p for p in problems(scaled))
    assert not any("scaled row" in p for p in problems(unit))


def test_fractions_of_data_beside_decimals_are_two_formats():
    mixed = r"\begin{align*} p &= \frac{17}{40} + 0.089159 \end{align*}"
    assert any("two number formats" in p for p in problems(mixed))
    assert not problems(r"\begin{align*} T &= \frac{1}{2} M'_{11} + 0.5 \end{align*}")
    assert not problems(r"\begin{align*} M &= \frac{17}{40} m \end{align*}")


def test_page_budgets():
    log = "Output written on out/report/ur5.pdf (7 pages, 1234 bytes)."
    assert texlint.page_problems(log, "ur5", True)
    assert not texlint.page_problems(log.replace("7 pages", "6 pages"), "ur5", True)
    assert texlint.page_problems(log.replace("7", "15"), "tiago", True)  # TIAGo-class: 14
    assert not texlint.page_problems(log.replace("7", "15"), "my_planar", False)
