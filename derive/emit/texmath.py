"""Display math for the report: SymPy's LaTeX printer with the model's names, and line breaking.

A formula is cut into pieces at the top-level + and - of a sum (and inside the parentheses
of a product with one long sum); pieces are packed into display lines of at most
``WIDTH`` units (about one character of 10 pt math each; a 17 cm line holds ~85), which
the template sets as rows of an ``align*``. Nothing is scaled: a formula that does not fit
on one line goes on more lines.
"""

from __future__ import annotations

import math
import re

import sympy as sp
from sympy.printing.latex import LatexPrinter

WIDTH = 66  # units per display line after the left-hand side


#: Exact rationals with more digits than this (a URDF file's decimals, and what they multiply
#: into) are shown as 6-digit decimals in the report; the kernels keep them exact.
REPORT_DIGITS = 6


def decimals(e, every: bool = False):
    """``e`` with every rational of more than REPORT_DIGITS digits (numerator or denominator)
    as a 6-digit float: 4318113954352434291830391117779/5e32 reads 8.63623e-3; ``every``:
    every non-integer rational (a file's data in one number format: 0.425, not 17/40)."""
    if not isinstance(e, sp.Basic):
        return e
    big = {r: sp.Float(r, REPORT_DIGITS) for r in e.atoms(sp.Rational)
           if max(abs(r.p), r.q) >= 10 ** REPORT_DIGITS or (every and r.q != 1)}
    return e.xreplace(big) if big else e


def scientific(number) -> bool:
    """Does the number print in scientific notation (8.34276 \\cdot 10^{10})? An exact
    rational of up to REPORT_DIGITS digits prints as it is (19371, 3/40), a float of 6 digits
    so when it is below about 10^-4 or above 10^6 in size."""
    if not number.is_Number or number == 0:
        return False
    if number.is_Rational:
        if max(abs(number.p), number.q) < 10 ** REPORT_DIGITS:
            return False
        number = sp.Float(number, REPORT_DIGITS)
    return r"\cdot 10^" in sp.latex(number)


def _scientific_count(terms) -> int:
    return sum(scientific(t.as_coeff_Mul()[0]) for t in terms)


def spread(e):
    """``e`` with a number that multiplies a sum moved into the sum's terms where that prints
    fewer numbers in scientific notation: 2 10^-13 s_1 (8.34276 10^10 c_3^2 + 1.18278 10^12)
    reads s_1 (0.0166855 c_3^2 + 0.236556). factor_terms pulls out the terms' gcd, which for
    a URDF file's decimals is a tiny rational times huge coefficients: equal, but unreadable.
    Printing only; the value is the same."""
    if not isinstance(e, sp.Basic) or e.is_Atom:
        return e
    args = [spread(a) for a in e.args]
    e = e.func(*args) if args != list(e.args) else e
    if not e.is_Mul:
        return e
    c, rest = e.as_coeff_Mul()
    if c in (1, -1) or not c.is_Number:
        return e
    best, gain = None, 0
    for f in sp.Mul.make_args(rest):
        if f.is_Add:
            before = scientific(c) + _scientific_count(f.args)
            after = _scientific_count([c * t for t in f.args])
            if before - after > gain:
                best, gain = f, before - after
    if best is None:
        return e
    others = [f for f in sp.Mul.make_args(rest) if f is not best]
    return sp.Mul(*others, sp.Add(*[c * t for t in best.args]))


class ReportPrinter(LatexPrinter):
    """LaTeX with the model's symbol names; cos/sin of declared angles as c_{..}, s_{..}."""

    def __init__(self, names: dict[sp.Symbol, str], angles: dict[sp.Symbol, str],
                 every_decimal: bool = False):
        super().__init__({"symbol_names": names, "fold_frac_powers": True})
        self.angles = angles
        self.every_decimal = every_decimal
        self.angle_order = list(angles)
        self._printed: dict = {}  # expression -> its LaTeX (pieces prints sub-sums again)

    def _angle_label(self, arg) -> str | None:
        terms = sp.Add.make_args(arg)
        if not self.angles or any(t not in self.angles for t in terms):
            return None
        return "".join(self.angles[t] for t in sorted(terms, key=self.angle_order.index)
                       ).rstrip(",")

    def _trig(self, letter, expr, exp=None):
        label = self._angle_label(expr.args[0])
        if label is None and expr.args[0].is_Symbol:  # cos phi: no parentheses, no c_phi
            fn = type(expr).__name__
            head = rf"\{fn}" if exp is None else rf"\{fn}^{{{exp}}}"
            return rf"{head} {self._print(expr.args[0])}"
        if label is None:
            fn = type(expr).__name__
            head = rf"\{fn}" if exp is None else rf"\{fn}^{{{exp}}}"
            return rf"{head}{{\left({self._print(expr.args[0])} \right)}}"
        out = f"{letter}_{{{label}}}"
        return out if exp is None else f"{out}^{{{exp}}}"

    def _print_cos(self, expr, exp=None):
        return self._trig("c", expr, exp)

    def _print_sin(self, expr, exp=None):
        return self._trig("s", expr, exp)

    def _print_MatrixBase(self, expr):
        return bmatrix([[self._print(expr[i, j]) for j in range(expr.cols)]
                        for i in range(expr.rows)])

    def doprint(self, expr):
        return super().doprint(self.prepared(expr, self.every_decimal))

    @staticmethod
    def prepared(e, every_decimal: bool = False):
        """e as the report prints it: long rationals as decimals, numbers spread into sums."""
        return spread(decimals(sp.sympify(e), every_decimal))

    def tex(self, e) -> str:
        e = sp.sympify(e)
        if isinstance(e, sp.MatrixBase):
            e = sp.ImmutableMatrix(e)
        if e not in self._printed:
            out = _plain_parentheses(self.doprint(e))
            # a thin space before c_{..}, s_{..} after another factor: b c\,c_{\phi}, not bcc_phi
            self._printed[e] = _TRIG_AFTER_FACTOR.sub(r"\\,", out)
        return self._printed[e]


def _plain_parentheses(tex: str) -> str:
    """\\left( .. \\right) as plain parentheses, except around a fraction (which they must
    enclose at its height)."""
    out, stack, i = [], [], 0
    while i < len(tex):
        if tex.startswith(r"\left(", i):
            stack.append(len(out))
            out.append(r"\left(")
            i += 6
        elif tex.startswith(r"\right)", i) and stack:
            k = stack.pop()
            if r"\frac" not in "".join(out[k + 1:]):
                out[k] = "("
                out.append(")")
            else:
                out.append(r"\right)")
            i += 7
        else:
            out.append(tex[i])
            i += 1
    return "".join(out)


_TRIG_AFTER_FACTOR = re.compile(r"(?<=[\w}]) (?=[cs]_\{)")


_CMD = re.compile(r"\\([a-zA-Z]+)")
_NARROW = {"left", "right", "Bigl", "Bigr", "bigl", "bigr", "quad", "qquad", "mathrm", "text",
           "operatorname", "dot", "ddot", "mathcal", "boldsymbol", "displaystyle", "cdot"}
_WIDE = {"sin": 3, "cos": 3, "tan": 3, "sqrt": 1, "det": 3, "atan": 4, "operatorname": 0}


def width(tex: str) -> float:
    """Estimated printed width of a LaTeX math string, in units of about one character."""
    total, i, n = 0.0, 0, len(tex)
    while i < n:
        ch = tex[i]
        if ch == "\\":
            m = _CMD.match(tex, i)
            if not m:
                total += 1
                i += 2
                continue
            cmd = m.group(1)
            i = m.end()
            if cmd == "frac":
                num, i = _group(tex, i)
                den, i = _group(tex, i)
                total += max(width(num), width(den)) + 0.5
            elif cmd in _NARROW:
                total += 2 if cmd in ("quad",) else 4 if cmd == "qquad" else 0
            else:
                total += _WIDE.get(cmd, 1)
        elif ch in "_^":
            i += 1
            if i < n and tex[i] == "{":
                sub, i = _group(tex, i)
            else:
                sub, i = tex[i:i + 1], i + 1
            total += 0.7 * width(sub)
        elif ch in "{}":
            i += 1
        elif ch in "+-=<>":
            total += 2.2
            i += 1
        elif ch == " ":
            i += 1
        else:
            total += 1
            i += 1
    return total


def _group(tex: str, i: int) -> tuple[str, int]:
    """The brace group starting at tex[i] (or one character) and the index after it."""
    while i < len(tex) and tex[i] == " ":
        i += 1
    if i >= len(tex) or tex[i] != "{":
        return tex[i:i + 1], i + 1
    depth, j = 0, i
    while j < len(tex):
        if tex[j] == "{":
            depth += 1
        elif tex[j] == "}":
            depth -= 1
            if depth == 0:
                return tex[i + 1:j], j + 1
        j += 1
    return tex[i + 1:], len(tex)


def nested_fraction(tex: str) -> bool:
    """Does a \\frac hold another \\frac in its numerator or denominator?"""
    i = tex.find(r"\frac")
    while i >= 0:
        num, j = _group(tex, i + 5)
        den, _ = _group(tex, j)
        if r"\frac" in num or r"\frac" in den:
            return True
        i = tex.find(r"\frac", i + 5)
    return False


def signed(tex: str, first: bool) -> str:
    """A term with its sign as a piece of a sum: '+ t' / '- t' (the first keeps only a minus)."""
    if tex.startswith("-"):
        return "- " + tex[1:].lstrip()
    return tex if first else "+ " + tex


def sum_pieces(terms: list[str]) -> list[str]:
    return [signed(t, k == 0) for k, t in enumerate(terms)]


def pieces(e, pr: ReportPrinter, limit: float = WIDTH) -> list[str]:
    """Breakable pieces of e: its terms if a sum; a long product c (t1 + t2 + ...) as
    'c \\Bigl(', terms, '\\Bigr)'; one piece otherwise."""
    e = pr.prepared(e, pr.every_decimal)
    whole = pr.tex(e)
    if width(whole) <= limit:
        return [whole]
    if e.is_Add:
        out = []
        for k, t in enumerate(pr._as_ordered_terms(e)):
            sub = pieces(t, pr, limit)
            if len(sub) == 1:
                out.append(signed(sub[0], k == 0))
            else:
                out.extend([signed(sub[0], k == 0), *sub[1:]])
        return out
    if e.is_Mul:
        coeff, rest = e.as_coeff_Mul()
        num, den = sp.fraction(rest)
        sums = [f for f in sp.Mul.make_args(num) if f.is_Add]
        if sums:
            big = max(sums, key=sp.count_ops)
            pre = sp.Mul(coeff, num / big, evaluate=True) / den
            pre_tex = pr.tex(pre)
            pre_tex = {"1": "", "-1": "-"}.get(pre_tex, pre_tex)
            inner = pieces(big, pr, limit)
            if len(inner) == 1:
                inner = sum_pieces([pr.tex(t) for t in pr._as_ordered_terms(big)])
            return [f"{pre_tex} \\Bigl( {inner[0]}", *inner[1:-1],
                    f"{inner[-1]} \\Bigr)"] if len(inner) > 1 else [whole]
    return [whole]


def pack(items: list[str], first_limit: float = WIDTH, limit: float = WIDTH) -> list[str]:
    """Greedy line filling: pieces joined by spaces into lines of at most ``limit`` units."""
    lines, cur, cur_w, lim = [], [], 0.0, first_limit
    for it in items:
        w = width(it)
        if cur and cur_w + w > lim:
            lines.append(" ".join(cur))
            cur, cur_w, lim = [], 0.0, limit
        cur.append(it)
        cur_w += w
    if cur:
        lines.append(" ".join(cur))
    return lines


def rows(lhs: str, items: list[str], rel: str = "=") -> list[str]:
    """align* rows 'lhs &= line1', '&\\quad line2', ... for one equation."""
    lines = pack(items, WIDTH - max(0.0, width(lhs) - 8), WIDTH - 4)
    out = [f"{lhs} &{rel} {lines[0]}"]
    out.extend(rf"&\quad {{}}{ln}" if ln[:1] in "+-" else rf"&\quad {ln}" for ln in lines[1:])
    return out


def zero_rows(items: list[str]) -> list[str]:
    """align* rows of 'items = 0' (a singular-set condition), broken like :func:`rows`."""
    lines = pack(items, WIDTH, WIDTH - 4)
    out = [f"& {lines[0]}"] + [rf"&\quad {ln}" for ln in lines[1:]]
    out[-1] += " = 0"
    return out


# -- text of the model files ----------------------------------------------------------------

_TEXT_SPECIAL = {"\\": r"\textbackslash{}", "_": r"\_", "^": r"\^{}", "&": r"\&", "%": r"\%",
                 "#": r"\#", "{": r"\{", "}": r"\}", "~": r"\~{}"}


def markup(text: str) -> str:
    """A model file's prose (meanings, notes, conventions) as LaTeX: ``$...$`` is inline math
    and is kept as written, everything else is text with LaTeX's special characters escaped.

    Raises ValueError on an unbalanced ``$`` (the text names itself in the message)."""
    parts = str(text).split("$")
    if len(parts) % 2 == 0:
        raise ValueError(f"unbalanced $ in report text: {text!r}")
    out = []
    for k, part in enumerate(parts):
        out.append(f"${part}$" if k % 2 else "".join(_TEXT_SPECIAL.get(ch, ch) for ch in part))
    return "".join(out)


_UNIT_POWER = re.compile(r"^([A-Za-z]+)\^?(-?\d+)?$")


def unit_tex(unit: str) -> str:
    """A unit as the model file writes it ('kg m^2', 'N m', 'rad/s', '1') in upright LaTeX math:
    '\\mathrm{kg}\\,\\mathrm{m}^{2}'; '1' (dimensionless) becomes '1'."""
    out = []
    for frac in str(unit).split("/"):
        words = []
        for tok in frac.split():
            m = _UNIT_POWER.match(tok)
            if not m:
                words.append(tok)
                continue
            base, power = m.groups()
            words.append(rf"\mathrm{{{base}}}" + (f"^{{{power}}}" if power else ""))
        out.append(r"\,".join(words))
    return "/".join(out)


#: Greek letters SymPy prints as commands (a name made of one of them is one symbol).
GREEK = ("alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
         "lambda", "mu", "nu", "xi", "omicron", "pi", "rho", "sigma", "tau", "upsilon", "phi",
         "chi", "psi", "omega")
_NAME = re.compile(r"^([A-Za-z]+)(\d*)$")


def symbol_tex(name: str) -> str:
    """One symbol for a model name that SymPy would print as a product of letters: the first
    letter with the rest as its subscript ('xL' -> 'x_{L}', 'lc1' -> 'l_{c1}'); a Greek name
    with an index ('theta0' -> '\\theta_{0}'); a word of four or more letters, or of three
    lower-case ones, upright ('elbow' -> '\\mathrm{elbow}', 'yaw' -> '\\mathrm{yaw}');
    anything else as SymPy prints it."""
    m = _NAME.match(name)
    if m:
        head, digits = m.groups()
        if head == "th" and digits:  # the usual abbreviation of theta
            return rf"\theta_{{{digits}}}"
        if head.lower() in GREEK or len(head) == 1:
            return sp.latex(sp.Symbol(name))
        if len(head) > 3 or (len(head) == 3 and not digits and head.islower()):
            # a word such as elbow or yaw: upright, not e_{lbow}, y_{aw}
            return rf"\mathrm{{{head}}}" + (f"_{{{digits}}}" if digits else "")
        return f"{head[0]}_{{{head[1:]}{digits}}}"
    return sp.latex(sp.Symbol(name))


#: A numeric matrix wider than this many columns is printed in column blocks (TIAGo's ten
#: six-digit columns ran 200 pt past the page).
WIDE = 8


def column_blocks(name: str, cells: list[list[str]]) -> list[str]:
    """``name = [cells]`` as one display, or, wider than :data:`WIDE` columns, as equal
    column blocks of at most six, one display each: ``M'_{\bullet, 1..5} = [...]``."""
    n = len(cells[0]) if cells else 0
    if n <= WIDE:
        return [f"{name} = {bmatrix(cells)}"]
    parts = math.ceil(n / 6)
    width = math.ceil(n / parts)
    return [rf"{name}_{{\bullet,\,{a + 1}\ldots {min(a + width, n)}}} = "
            + bmatrix([r[a:a + width] for r in cells]) for a in range(0, n, width)]


def bmatrix(cells: list[list[str]]) -> str:
    """A bmatrix whose entries are set in display style (a matrix sets its cells in text
    style, where a fraction's numerator drops to 7 pt); rows with a fraction get more room."""
    rows_tex = []
    for row in cells:
        rows_tex.append(" & ".join(rf"\displaystyle {c}" if r"\frac" in c else c for c in row))
    tall = any(r"\frac" in c for row in cells for c in row)
    body = (r" \\[1ex] " if tall else r" \\ ").join(rows_tex)
    return rf"\begin{{bmatrix}} {body} \end{{bmatrix}}"
