"""Checks of an emitted report (``generated/<model>/equations.tex``) that pdflatex cannot make:
``make report`` fails on any of them.

1. A matrix sets its cells in text style, where a fraction's numerator prints at 7 pt (5 pt
   for a fraction inside one): every matrix cell with a fraction must be ``\\displaystyle``,
   and no ``\\tfrac`` may stand in a matrix.
2. No ASCII formula in the prose: a prime as a derivative (q', theta_r'), ``^``, ``*``, a
   function call such as cos( or atan2(, a model symbol's code name (th1, x_F, lc2), a Greek
   letter or lambda spelled as a word. The prose is the text outside math and inside
   ``\\text{..}``; function calls and ``**`` are also caught inside math.
3. No multi-letter symbol set as a product: a model name SymPy would print as letters side by
   side (xL, lc1 -> lc_{1}) must not appear so in the math.
4. No number in scientific notation multiplying a bracket whose terms hold such numbers too,
   2.0 \\cdot 10^{-13} s_1 \\Bigl( 8.34276 \\cdot 10^{10} c_3 + .. \\Bigr): the report spreads
   the factor into the terms (texmath.spread), 0.0166855 c_3 + ...

5. No word-length symbol in math: a code name such as \\mathrm{shoulder\\_lift} set as a
   symbol (a subscript naming a link or joint is fine: m_{\\texttt{wrist\\_3\\_link}}), no dot
   over a word.
6. No scaled rows: a row of A(q) starts with a plain number factor (100 c_psi, -23, -10 is
   c_psi, -0.23, -0.1 scaled by 100; the report prints each row at unit leading factor).
7. One number format: no fraction of numbers with several digits (17/40, 1/20000) in math
   beside decimals (0.425): a file's data reads as decimals throughout (1/2, 3/2 are fine).
8. Page budgets (``--pages LOG``): the page count pdflatex logged is at most the model's
   budget (PAGES; an imported robot not listed: IMPORTED_PAGES).

    python -m derive.emit.texlint generated/wmr/equations.tex [...]
    python -m derive.emit.texlint --pages out/report/wmr.log generated/wmr/equations.tex

The model's names come from the manifest.json beside the report.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import sympy as sp

from derive.emit.texmath import GREEK

_ENVS = ("align*", "equation*")
_PRIME = re.compile(r"(?<![A-Za-z\\])(?:[A-Za-z]|[A-Za-z]+(?:\\_|\d)[\w\\]*|\))'(?!s\b)")
_CALL = re.compile(r"(?<![\\A-Za-z])(cos|sin|tan|hypot|atan2|atan|sqrt|sign|exp|log)\(")
_SCIENTIFIC = re.compile(r"(?<![\w.])\d+(?:\.\d+)? \\cdot 10\^\{-?\d+\}")
_GREEK_WORD = re.compile(r"(?<![\\A-Za-z])(" + "|".join(GREEK) + r")(?![A-Za-z])", re.I)


def split(tex: str) -> tuple[list[str], list[str]]:
    """(text pieces, math pieces) of a LaTeX body: math is $..$ and the display environments;
    ``\\text{..}`` inside math is text again (and may hold $..$)."""
    text, math = [], []
    i, n, start = 0, len(tex), 0
    while i < n:
        if tex.startswith("\\$", i):
            i += 2
            continue
        env = next((e for e in _ENVS if tex.startswith(rf"\begin{{{e}}}", i)), None)
        if env or tex[i] == "$":
            text.append(tex[start:i])
            if env:
                end = tex.find(rf"\end{{{env}}}", i)
                end = n if end < 0 else end
                body, i = tex[i + len(env) + 8:end], end + len(env) + 6
            else:
                end = _closing_dollar(tex, i + 1)
                body, i = tex[i + 1:end], end + 1
            t, m = _math(body)
            text.extend(t)
            math.extend(m)
            start = i
            continue
        i += 1
    text.append(tex[start:])
    return text, math


def _closing_dollar(tex: str, i: int) -> int:
    while i < len(tex):
        if tex.startswith("\\$", i):
            i += 2
            continue
        if tex[i] == "$":
            return i
        i += 1
    return len(tex)


def _math(body: str) -> tuple[list[str], list[str]]:
    """A math piece split at its \\text{..} groups (text, which may hold math again)."""
    text, math = [], []
    pos = 0
    for m in re.finditer(r"\\text\{", body):
        if m.start() < pos:
            continue
        depth, j = 1, m.end()
        while j < len(body) and depth:
            depth += {"{": 1, "}": -1}.get(body[j], 0)
            j += 1
        math.append(body[pos:m.start()])
        t, mm = split(body[m.end():j - 1])
        text.extend(t)
        math.extend(mm)
        pos = j
    math.append(body[pos:])
    return text, math


def matrix_cells(math: str) -> list[str]:
    """The cells of every bmatrix/matrix in a math piece."""
    cells = []
    for m in re.finditer(r"\\begin\{(b?matrix)\}(.*?)\\end\{\1\}", math, re.S):
        for row in re.split(r"\\\\(?:\[[^\]]*\])?", m.group(2)):
            cells.extend(c.strip() for c in row.split("&"))
    return cells


def product_forms(names) -> dict[str, str]:
    """Model names SymPy prints as letters side by side, and that printed form."""
    out = {}
    for name in names:
        tex = sp.latex(sp.Symbol(name))
        head = re.match(r"[A-Za-z]+", tex)
        if head and len(head.group()) >= 2 and not tex.startswith("\\"):
            out[name] = tex
    return out


def code_names(names) -> list[str]:
    """Names that read as code in prose: longer than one letter (a Greek name is caught as a
    word anyway)."""
    return [n for n in names if len(n) > 1 and n.lower() not in GREEK]


def problems(tex: str, names) -> list[str]:
    """Every violation of the checks above, one line each."""
    body = tex.split(r"\begin{document}", 1)[-1]
    text, math = split(body)
    out = []
    for m in math:
        for cell in matrix_cells(m):
            if r"\tfrac" in cell or (r"\frac" in cell and not cell.startswith(r"\displaystyle")):
                out.append(f"text-style fraction in a matrix cell: {cell[:60]}")
        for pat in (_CALL, re.compile(r"\*\*"), re.compile(r"(?<!\\)\blambda\b")):
            for hit in pat.finditer(m):
                out.append(f"ASCII formula in math: {m[max(0, hit.start() - 20):hit.end() + 20]}")
        for name, form in product_forms(names).items():
            if re.search(rf"(?<![\\A-Za-z{{]){re.escape(form)}(?![A-Za-z])", m):
                out.append(f"multi-letter symbol {name} set as a product ({form}) in: "
                           f"{m.strip()[:60]}")
        for hit in scientific_factors(m):
            out.append(f"a factor in scientific notation before a bracket of such numbers: "
                       f"{' '.join(hit.split())[:80]}")
        for hit in word_symbols(m):
            out.append(f"a word-length symbol in math: {hit}")
    for row in scaled_rows(body):
        out.append(f"a scaled row of A(q): {row}")
    for frac in sorted(set(mixed_numbers(math))):
        out.append(f"two number formats: {frac} beside decimals")
    words = [re.compile(r"(?<![\w\\])" + re.escape(n).replace("_", r"\\_") + r"(?!\w)")
             for n in code_names(names)]
    for t in text:
        t = re.sub(r"\\(label|ref|texttt|url)\{[^}]*\}", "", t)
        t = re.sub(r"\\[A-Za-z]+\*?", " ", t)  # commands are not prose
        checks = [("a prime as a derivative", _PRIME), ("a power", re.compile(r"\^")),
                  ("a product", re.compile(r"\*")), ("a function call", _CALL),
                  ("a Greek letter spelled out", _GREEK_WORD), *(("a code name", w) for w in words)]
        for what, pat in checks:
            for hit in pat.finditer(t):
                ctx = " ".join(t[max(0, hit.start() - 30):hit.end() + 30].split())
                out.append(f"ASCII formula in text ({what}): ...{ctx}...")
    return out


def scientific_factors(math: str) -> list[str]:
    """The brackets of a math piece multiplied by a number in scientific notation and holding
    such numbers themselves (from the factor to the bracket's end)."""
    out = []
    for hit in _SCIENTIFIC.finditer(math):
        bracket = _multiplied_bracket(math, hit.end())
        if bracket is not None and _SCIENTIFIC.search(math[bracket[0]:bracket[1]]):
            out.append(math[hit.start():bracket[1]])
    return out


def _multiplied_bracket(math: str, i: int) -> tuple[int, int] | None:
    """(start, end) of the first bracket at the top level of the product that starts at i
    (a function's argument is inside braces, sin{(x)}, and is not one), or None when the
    product ends (+, -, =, &, a line break) first."""
    braces = 0
    while i < len(math):
        ch = math[i]
        if ch == "{":
            braces += 1
        elif ch == "}":
            braces -= 1
            if braces < 0:
                return None
        elif braces == 0 and (ch in "+-=&" or math.startswith("\\\\", i)):
            return None
        elif braces == 0 and ch == "(":
            depth, j = 0, i
            while j < len(math):
                depth += {"(": 1, ")": -1}.get(math[j], 0)
                j += 1
                if depth == 0:
                    break
            return i, j
        i += 1
    return None


_WORD_SYMBOL = re.compile(r"\\mathrm\{[A-Za-z]+\\_[^}]*\}")
_NUMBER_FRACTION = re.compile(r"\\frac\{(\d+)\}\{(\d+)\}")
_DECIMAL = re.compile(r"(?<![\w.{])\d+\.\d+")
_A_MATRIX = re.compile(r"A\(q\) = \\begin\{bmatrix\}(.*?)\\end\{bmatrix\}", re.S)
_LEADING_NUMBER = re.compile(r"^-?\s*(\d+(?:\.\d+)?)\s*\\?,?\s*[A-Za-z\\]")

#: Page budgets (issue 31): the paper models no longer than before it, the UR5 six pages,
#: the UR5 on wheels ten; an imported robot not listed (a TIAGo-class one) IMPORTED_PAGES.
PAGES = {"wmr": 13, "ddmm": 10, "clmm": 7, "tractor_trailer": 5, "spatial_mm": 14,
         "rolling_disc": 5, "double_pendulum": 4, "ur5": 6, "mobile_ur5": 10}
IMPORTED_PAGES = 14


def word_symbols(math: str) -> list[str]:
    r"""Code names set as math symbols: \mathrm{a\_b} outside a subscript, a dotted word."""
    out = []
    for hit in _WORD_SYMBOL.finditer(math):
        before = math[:hit.start()].rstrip()
        if not before.endswith("_{"):
            out.append(hit.group(0))
    out += re.findall(r"\\(?:dot|ddot)\{\\mathrm\{[^}]*\}", math)
    return out


def scaled_rows(tex: str) -> list[str]:
    """Rows of A(q) whose first nonzero entry has a number factor other than 1."""
    out = []
    for m in _A_MATRIX.finditer(tex):
        for row in m.group(1).split(r"\\"):
            cells = [c.strip() for c in row.split("&") if c.strip() not in ("", "0")]
            if cells and (hit := _LEADING_NUMBER.match(cells[0])) and float(hit.group(1)) != 1:
                out.append(row.strip()[:60])
    return out


def mixed_numbers(math: list[str]) -> list[str]:
    """Fractions of multi-digit numbers in a report that also prints decimals."""
    if not any(_DECIMAL.search(m) for m in math):
        return []
    return [f"\\frac{{{a}}}{{{b}}}" for m in math for a, b in _NUMBER_FRACTION.findall(m)
            if max(len(a), len(b)) > 1]


def page_problems(log: str, model: str, imported: bool) -> list[str]:
    """The page budget against the page count of a pdflatex log."""
    hit = re.search(r"Output written on .*?\((\d+) pages?", log, re.S)
    budget = PAGES.get(model, IMPORTED_PAGES if imported else None)
    if hit is None or budget is None or int(hit.group(1)) <= budget:
        return []
    return [f"{hit.group(1)} pages, over the budget of {budget} (texlint.PAGES)"]


def model_names(manifest: dict) -> list[str]:
    """The symbol names a model declares (manifest.json)."""
    names = [v["name"] for key in ("params", "coordinates", "speeds", "inputs")
             for v in manifest[key]]
    for fam in manifest["families"].values():
        names += [c["name"] for c in fam["constants"]] + list(fam["outputs"])
    return sorted(set(names))


def main(argv: list[str]) -> int:
    bad, log = 0, None
    if argv[:1] == ["--pages"]:
        log, argv = Path(argv[1]), argv[2:]
    for path in map(Path, argv):
        manifest = json.loads((path.parent / "manifest.json").read_text())
        text = path.read_text()
        found = problems(text, model_names(manifest))
        if log is not None:
            found += page_problems(log.read_text(errors="replace"), manifest["model"],
                                   r"\section{Joints and bodies}" in text)
        for line in found:
            print(f"{path}: {line}")
            bad = 1
    return bad


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
