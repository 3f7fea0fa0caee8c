"""The report's content: every derived quantity as display-math rows, for ``equations.tex``.

Expressions are printed in the model's named sub-expressions (``Model.report_names``, the
papers' abbreviations such as c = r/(2b), d_k, the arm Jacobian J_ij), grouped the way a
paper writes them: velocity terms, drifts and the kinetic energy by speed products (one
coefficient per eta_i eta_j), coefficients by cos/sin of the joint angles (c_1, s_12).
Output drifts of families with named sub-expressions are printed by the chain rule through
those names (d_k'' = ...), which tests check against the engine's drift. The task Jacobian
of paper 001 is shown as R(phi) J with the heading-free J (eq. 4, 7, 13). The template only
lays these rows out.
"""

from __future__ import annotations

import inspect
import random
import re
from functools import cached_property

import numpy as np
import sympy as sp

from derive.derivation import ROOT, Derivation
from derive.emit import comparisons, evidence, paper, robot, statespace, texmath
from derive.emit.forms import (
    _MEMO,
    Names,
    count_ops,
    dotted,
    expand,
    factor_terms,
    pythagoras,
    task_blocks,
    tex_name,
)
from derive.emit.texmath import ReportPrinter, markup, pieces, rows, width
from derive.mechanics import trigform
from derive.spec import POSE, Point, ReportName

MATRIX_WIDTH = 70  # a matrix is shown whole when its estimated width fits this


#: Operations above which an expression is not expanded and grouped by speed products (that
#: costs minutes for a look-ahead drift under a square root); it is shown through sub-expressions.
LARGE = 300

#: Operations above which an entry of a matrix that is also a kernel is not printed: it cannot
#: be grouped (LARGE), and printed through repeated-coefficient names it would take pages that
#: nobody reads. Such an entry (a URDF arm's M_11, every V_i of a six-joint arm) is listed with
#: what it depends on and, where it is free of the speeds, its value at the model's first
#: named configuration; the kernel computes it exactly.
OMIT = LARGE

#: Display lines above which a grouped entry of a kernel's matrix is not printed either.
MAX_LINES = 12


ops = count_ops  # sympy's count_ops of e, memoized per sub-expression (forms.count_ops)


class Report:
    """Printing context of one derivation."""

    def __init__(self, dv: Derivation):
        self.dv = dv
        mdl = self.model = robot.renamed(dv.model) if robot.imported(dv.model) else dv.model
        syms = set(mdl.q) | set(mdl.qd) | set(mdl.eta) | set(mdl.p)
        syms |= {s for s, _ in mdl.abbreviations}
        for fa in dv.families:
            syms |= set(fa.constants)
        names = {s: tex_name(s.name, mdl) for s in syms}
        self._groups: dict = {}
        self.counting: dict | None = None  # coefficient sum -> occurrences (first pass)
        self.repeated: dict = {}  # coefficient sum -> its name kappa_k
        self.kappa = [sp.Symbol(f"kappa{k}") for k in range(1, 5000)]  # URDF arms need more
        for k, s in enumerate(self.kappa):
            names[s] = rf"\kappa_{{{k + 1}}}"
        for nm in self.all_names:
            names[nm.symbol] = nm.tex
            names[_dot(nm.symbol)] = dotted(nm.tex)
            names[_ddot(nm.symbol)] = dotted(nm.tex, "ddot")
        angles = {sp.Symbol(k, real=True): v for k, v in mdl.angle_labels.items()}
        self.printer = ReportPrinter(names, angles, every_decimal=robot.imported(mdl))
        self.sums = robot.AngleSums(mdl) if robot.imported(mdl) else None
        self.spatial = any(b.spatial for b in mdl.bodies)
        self.names = Names(mdl, mdl.report_names)
        self.state = set(mdl.q) | set(mdl.eta) | {s for s, _ in mdl.abbreviations}

    @cached_property
    def all_names(self) -> list[ReportName]:
        out = list(self.model.report_names)
        for fam in self.model.outputs:
            out.extend(nm for nm in fam.report_names if nm not in out)
        return out

    def tex(self, e) -> str:
        return self.printer.tex(e)

    # -- grouping -------------------------------------------------------------------------

    def coefficient(self, e, names: Names):
        """A coefficient free of speeds: collected by its trig atoms, each factor factored
        and written in the report names."""
        e = pythagoras(expand(e))
        atoms = sorted(e.atoms(sp.sin, sp.cos), key=sp.default_sort_key)
        parts = by_first_atom(e, atoms) if atoms else {sp.Integer(1): e}
        return sp.Add(*(self._param_group(v, names) * k for k, v in parts.items()))

    def _param_group(self, v, names: Names):
        """A coefficient of parameters: factored, each long factor collected in the outer
        parameters and written in the report names."""
        v = factor_terms(v)
        outer = names.outer
        fs = []
        for f in sp.Mul.make_args(v):
            base, ex = f.as_base_exp()
            if base.is_Add:
                base = collected(expand(base), outer) if outer else base
                f = _inner_together(names.rewrite(base)) ** ex
            fs.append(f)
        return _inner_together(names.rewrite(sp.Mul(*fs)))

    def grouped(self, e, names: Names, speeds=None) -> list[str]:
        """Pieces of e: one coefficient per speed product."""
        terms = self._grouped_terms(e, names, tuple(self.model.eta if speeds is None
                                                    else speeds))
        if not isinstance(terms, list):
            return pieces(terms, self.printer) if terms != 0 else ["0"]
        items = []
        for k, (mon, c) in enumerate(terms):
            items.extend(self._term(c, mon, first=k == 0))
        return items

    def _grouped_terms(self, e, names: Names, speeds: tuple):
        """[(speed monomial, coefficient)] of e, or e itself if it is not polynomial in the
        speeds (cached: the repeated-coefficient pass groups every entry twice)."""
        key = (e, names.names, speeds)
        if key in self._groups:
            return self._groups[key]
        e = half_angles(expand(names.rewrite(e, literal=False)))
        present = [s for s in speeds if e.has(s)]
        terms = speed_terms(e, present) if present else None
        if e == 0:
            out = sp.Integer(0)
        elif terms is None:
            out = self.coefficient(self.pairs(e), names)
        else:
            out = [(sp.Mul(*(s**k for s, k in zip(present, monom, strict=True))),
                    self.coefficient(self.pairs(coeff), names)) for monom, coeff in terms]
        self._groups[key] = out
        return out

    def _named(self, coeff):
        """A repeated coefficient sum: counted in the first pass, its name in the second."""
        key, sign = (-coeff, -1) if coeff.could_extract_minus_sign() else (coeff, 1)
        if self.counting is not None:
            self.counting[key] = self.counting.get(key, 0) + 1
        if key in self.repeated:
            return sign * self.repeated[key]
        return None

    def _term(self, coeff, mon, first: bool) -> list[str]:
        """'(coefficient) monomial' as pieces; a long coefficient breaks inside its parentheses."""
        mon_tex = "" if mon == 1 else self.tex(mon)
        if not coeff.is_Add:
            t = self.tex(coeff * mon) if mon != 1 else self.tex(coeff)
            return [texmath.signed(t, first)]
        neg = all(sp.Mul.make_args(t)[0].is_negative for t in sp.Add.make_args(coeff)
                  if sp.Mul.make_args(t)[0].is_Number)
        neg = neg and all(t.as_coeff_Mul()[0] < 0 for t in sp.Add.make_args(coeff))
        if neg:
            coeff = -coeff
        if mon == 1:
            inner = self._inner(-coeff if neg else coeff)
            if not first:
                inner[0] = texmath.signed(inner[0], False)
            return inner
        # A factor common to the coefficient's terms (r^2/b^2, say) goes in front; a number
        # that would print as 10^-16 before terms of 10^13 stays in the terms (texmath.spread).
        pre = ""
        ft = texmath.spread(factor_terms(coeff))
        adds = [f for f in sp.Mul.make_args(ft) if f.is_Add]
        if ft.is_Mul and len(adds) == 1 and count_ops(ft) < count_ops(coeff):
            front = ft / adds[0]
            if front.could_extract_minus_sign():
                front, neg = -front, not neg
            pre = self.tex(front) + " "
            coeff = adds[0]
        named = self._named(coeff)
        if named is not None:
            if named.could_extract_minus_sign():
                named, neg = -named, not neg
            t = pre + self.tex(named) + r"\," + mon_tex
            return [texmath.signed("- " + t if neg else t, first)]
        inner = self._inner(coeff)
        sign = ("- " if neg else ("" if first else "+ ")) + pre
        body = " ".join(inner)
        if width(body) + width(mon_tex) < texmath.WIDTH - 10:
            size = "B" if r"\frac" in body else "b"  # parentheses as tall as a fraction
            return [rf"{sign}\{size}igl({body}\{size}igr)\,{mon_tex}"]
        return [rf"{sign}\Bigl({inner[0]}", *inner[1:-1], rf"{inner[-1]}\Bigr)\,{mon_tex}"]

    def _inner(self, coeff) -> list[str]:
        """Pieces of a sum, each long term broken further (a fraction over a long sum)."""
        out = []
        for k, t in enumerate(self.printer._as_ordered_terms(coeff)):
            sub = pieces(t, self.printer, texmath.WIDTH - 14)
            out.extend([texmath.signed(sub[0], k == 0), *sub[1:]])
        return out

    def pairs(self, e):
        """A 3-D model's Fourier-form sum with pairs folded by sum-to-product where shorter:
        -(l_1 c_2 + l_2 c_23) s_(phi 1), not l_1 sin(phi + th_1 - th_2) + l_1 s_(phi 1 2) + ..
        (derive/mechanics/trigform.py, mixed_form; issue 31). Printing only."""
        if self.dv.trig_form != "fourier" or not self.spatial or ops(e) > LARGE:
            return e
        other = trigform.mixed_form(e)
        return other if other is not e and ops(other) < ops(e) else e

    # -- layouts --------------------------------------------------------------------------

    def equation(self, lhs: str, e, names: Names | None = None, grouped=False,
                 speeds=None) -> list[str]:
        names = names or self.names
        if grouped and ops(e) <= LARGE:
            items = self.grouped(e, names, speeds)
        else:
            e = names.rewrite(e)
            if ops(e) < 400:
                e = factor_terms(self.pairs(pythagoras(expand(e))))
            items = pieces(e, self.printer)
            if max(width(t) for t in items) > texmath.WIDTH:
                return self._with_named_roots(lhs, e)
        return rows(lhs, items)

    def _with_named_roots(self, lhs: str, e) -> list[str]:
        """An equation whose pieces cannot be broken (a fraction over the root of a long sum,
        the distance of a look-ahead point when the model names no e_x, d_k): each such root's
        radicand gets a name kappa_k on a line of its own below."""
        where = []
        for pw in sorted(e.atoms(sp.Pow), key=sp.default_sort_key):
            if not pw.exp.is_Integer and pw.base.is_Add and width(self.tex(pw.base)) > 30:
                z = self.repeated.get(pw.base)
                if z is None:
                    z = self.repeated[pw.base] = self.kappa[len(self.repeated)]
                    where.append(rows(self.tex(z), pieces(pw.base, self.printer)))
                e = e.xreplace({pw: z**pw.exp})
        return rows(lhs, pieces(e, self.printer)) + sum(where, [])

    def matrix(self, X: sp.Matrix, names: Names | None = None, grouped=False) -> str | None:
        """bmatrix of X if it fits the line, else None."""
        names = names or self.names
        if any(ops(e) > MATRIX_WIDTH for e in X):
            return None  # an entry of more operations than the line has units cannot fit
        if grouped:
            cells = [[" ".join(self.grouped(X[i, j], names, [])) for j in range(X.cols)]
                     for i in range(X.rows)]
        else:
            cells = [[self.tex(names.rewrite(X[i, j])) for j in range(X.cols)]
                     for i in range(X.rows)]
        widths = [max(width(cells[i][j]) for i in range(X.rows)) for j in range(X.cols)]
        if sum(widths) + 2 * X.cols > MATRIX_WIDTH:
            return None
        if any(texmath.nested_fraction(cell) for row in cells for cell in row):
            return None  # nested fractions in a matrix cell print too small: entries instead
        return texmath.bmatrix(cells)

    def entries(self, sym: str, X: sp.Matrix, names: Names | None = None, grouped=False,
                symmetric=False, speeds=None, repeated=False, kernel: str | None = None) -> dict:
        """Nonzero entries as equations; zeros (and the lower triangle if symmetric) omitted.

        ``repeated``: coefficient sums of three or more terms that occur twice or more over
        the entries get a name kappa_k and a line of their own (a human-sized CSE).
        ``kernel``: the kernel that returns X; entries too long to read are then listed, not
        printed (``omitted``, see :meth:`_readable` and :meth:`omitted`)."""
        if kernel is not None:
            return self._readable(sym, X, names, grouped, symmetric, speeds, repeated, kernel)
        where = []
        if grouped and any(ops(e) > LARGE for e in X):
            return self._cse_entries(sym, X, names, symmetric)
        if repeated and grouped:
            known = len(self.repeated)
            self.counting = {}
            first = self.entries(sym, X, names, grouped, symmetric, speeds)
            counts, self.counting = self.counting, None
            for key, n in counts.items():
                if n >= 2 and len(key.args) >= 3 and key not in self.repeated:
                    z = self.kappa[len(self.repeated)]
                    self.repeated[key] = z
                    where.append(rows(self.tex(z), self._inner(key)))
            if len(self.repeated) == known:  # nothing newly named: the same entries again
                return first
        eqs, cells, zeros, total = [], [], 0, 0
        for i in range(X.rows):
            for j in range(X.cols):
                if symmetric and j < i:
                    continue
                total += 1
                if X[i, j] == 0:
                    zeros += 1
                    continue
                idx = index(X, i, j)
                eqs.append(self.equation(entry(sym, idx), X[i, j], names, grouped, speeds))
                cells.append((i, j))
        return {"matrix": None, "rows": eqs, "cells": cells, "zeros": zeros, "total": total,
                "symmetric": symmetric, "where": where, "omitted": None}

    def _readable(self, sym: str, X: sp.Matrix, names, grouped, symmetric, speeds, repeated,
                  kernel: str) -> dict:
        """:meth:`entries` of a kernel's matrix: an entry above OMIT operations is not even
        grouped (that would cost minutes), one printed in more than MAX_LINES display lines
        is dropped after printing; both are listed (:meth:`omitted`), not printed."""
        long = [(i, j) for i in range(X.rows) for j in range(X.cols)
                if not (symmetric and j < i) and ops(X[i, j]) > OMIT]
        rest = X.copy()
        for i, j in long:
            rest[i, j] = 0
            if symmetric:
                rest[j, i] = 0
        out = self.entries(sym, rest, names, grouped, symmetric, speeds, repeated)
        out["zeros"] -= len(long)  # zero in rest, not in X
        shown = [(eq, cell) for eq, cell in zip(out["rows"], out["cells"], strict=True)
                 if len(eq) <= MAX_LINES]
        long += [cell for eq, cell in zip(out["rows"], out["cells"], strict=True)
                 if len(eq) > MAX_LINES]
        out["rows"], out["cells"] = [eq for eq, _ in shown], [cell for _, cell in shown]
        if long:
            out["omitted"] = self.omitted(sym, X, sorted(long), kernel)
        return out

    def omitted(self, sym: str, X: sp.Matrix, cells: list[tuple[int, int]], kernel: str) -> dict:
        """The entries of X at ``cells`` that are not printed: per entry its value by the
        kernel that computes it exactly at two named configurations (robot.configurations),
        speeds eta = 1 (q' = 1 for V), parameters at their defaults, each column's round-off
        read 0 (evidence.round_off)."""
        mdl = self.model
        configs = robot.configurations(mdl)
        fn = getattr(self.kernels, kernel)
        p = evidence.defaults(mdl)
        takes_speeds = len(inspect.signature(fn).parameters) == 3
        ones = np.ones(len(mdl.q) if kernel == "bias" else len(mdl.eta))
        columns = []
        for _, q in configs:
            q = np.asarray(q, dtype=float)
            val = np.asarray(fn(q, ones, p) if takes_speeds else fn(q, p), dtype=float)
            val = val.reshape(X.rows, X.cols)
            col = evidence.round_off([val[i, j] for i, j in cells])
            columns.append([number_tex(float(v)) for v in col])
        rows_ = [{"entry": entry(sym, index(X, i, j)), "values": [c[k] for c in columns]}
                 for k, (i, j) in enumerate(cells)]
        return {"kernel": kernel, "configurations": [name for name, _ in configs],
                "rows": rows_, "speeds": takes_speeds,
                "pattern": entry(sym, "i" if X.cols == 1 else "ij"),
                "element": "[i-1]" if X.cols == 1 else "[i-1, j-1]"}

    def _cse_entries(self, sym: str, X: sp.Matrix, names: Names, symmetric: bool) -> dict:
        """Entries too large to expand and group (a model that declares no report names for
        them): shared sub-expressions get a name kappa_k and a line of their own (sympy's CSE,
        no expansion), the entries are written in them."""
        cells = [(i, j) for i in range(X.rows) for j in range(X.cols)
                 if not (symmetric and j < i)]
        nonzero = [(i, j) for i, j in cells if X[i, j] != 0]
        free = iter(self.kappa[len(self.repeated):])
        subs, reduced = sp.cse([names.rewrite(X[i, j], literal=False) for i, j in nonzero],
                               symbols=free, order="none")
        where = []
        for z, expr in subs:
            self.repeated[expr] = z
            where.append(rows(self.tex(z), pieces(expr, self.printer)))
        eqs = [rows(entry(sym, index(X, i, j)),
                    pieces(e, self.printer)) for (i, j), e in zip(nonzero, reduced, strict=True)]
        return {"matrix": None, "rows": eqs, "cells": nonzero, "zeros": len(cells) - len(nonzero),
                "total": len(cells), "symmetric": symmetric, "where": where, "omitted": None,
                "cse": (subs, dict(zip(nonzero, reduced, strict=True)))}

    def shown(self, sym: str, X: sp.Matrix, names: Names | None = None, grouped=False,
              symmetric=False, speeds=None, kernel: str | None = None) -> dict:
        """A matrix whole if it fits, else its entries."""
        mat = None if grouped else self.matrix(X, names)
        if mat is not None:
            return {"matrix": f"{sym} = {mat}", "rows": [], "zeros": 0, "where": [],
                    "omitted": None}
        return self.entries(sym, X, names, grouped, symmetric, speeds, kernel=kernel)


#: Operations above which half_angles is not tried (it expands).
HALF_ANGLE_OPS = 120


def half_angles(e):
    """e with cos 2u = 1 - 2 sin^2 u and sin 2u = 2 sin u cos u where that is shorter:
    m_0 + m_1 + (J_1 + m_1 e_1^2 - m_1 d_1^2) sin^2(theta_0 - theta_1)/d_1^2, not the same
    with cos(2 theta_0 - 2 theta_1) and three halves (issue 31). Printing only."""
    doubles = {}
    for f in e.atoms(sp.sin, sp.cos):
        u = f.args[0]
        half = u / 2
        if all(t.as_coeff_Mul()[0].is_Integer and t.as_coeff_Mul()[0] % 2 == 0
               for t in sp.Add.make_args(u)):
            doubles[f] = (1 - 2 * sp.sin(half) ** 2 if isinstance(f, sp.cos)
                          else 2 * sp.sin(half) * sp.cos(half))
    if not doubles or ops(e) > HALF_ANGLE_OPS:
        return e
    other = pythagoras(expand(e.xreplace(doubles)))
    return other if ops(other) < ops(e) else e


def collected(e, syms):
    """``sp.collect(e, syms)`` of an expanded sum whose terms are products of powers of
    symbols and numbers (by_first_atom's groups, each times its key); sp.collect otherwise
    (it also collects inside the bases of powers and in function arguments)."""
    if not all(f.is_Number or f.is_Symbol or (f.is_Pow and f.base.is_Symbol)
               for t in sp.Add.make_args(e) for f in sp.Mul.make_args(t)):
        return sp.collect(e, syms)
    return sp.Add(*(k * v for k, v in by_first_atom(e, syms).items()))


def by_first_atom(e, atoms) -> dict:
    """The terms of e grouped by the first of ``atoms`` each contains, with its power (the
    rest of the term in the group's coefficient; terms with none under 1): what
    ``sp.collect(e, atoms, evaluate=False)`` returns, without its pattern matching."""
    groups: dict = {}
    for t in sp.Add.make_args(e):
        powers = [f.as_base_exp() for f in sp.Mul.make_args(t)]
        key = sp.Integer(1)
        for a in atoms:
            hit = next((k for k, (b, x) in enumerate(powers) if b == a and x.is_Number), None)
            if hit is not None:
                key = sp.Pow(*powers[hit])
                t = sp.Mul(*(sp.Pow(*bx) for k, bx in enumerate(powers) if k != hit))
                break
        groups.setdefault(key, []).append(t)
    return {k: sp.Add(*v) for k, v in groups.items()}


def speed_terms(e, speeds):
    """[(exponents, coefficient)] of an expanded e as a polynomial in the speeds, highest
    monomial first (the order of sympy's Poly.terms), or None if e is not one."""
    groups: dict = {}
    for t in sp.Add.make_args(e):
        coeff, dep = t.as_independent(*speeds, as_Add=False)
        exps = [0] * len(speeds)
        for f in sp.Mul.make_args(dep):
            if f == 1:
                continue
            base, ex = f.as_base_exp()
            if base not in speeds or not (ex.is_Integer and ex > 0):
                return None
            exps[speeds.index(base)] += int(ex)
        key = tuple(exps)
        groups[key] = groups.get(key, 0) + coeff
    return sorted(((m, c) for m, c in groups.items() if c != 0), reverse=True)


def _inner_together(e):
    """e with every sum that stands inside a product over one denominator: m_1 (d_1^2 - e_1^2)
    / (2 d_1^2), not m_1 (1 - e_1^2/d_1^2)/2, whose inner fraction prints at script size."""
    def fractional(a):
        return a.is_Add and any(sp.denom(t) != 1 for t in a.args)

    if e.is_Add:
        return sp.Add(*(_inner_together(t) for t in e.args))
    if e.is_Mul:
        return sp.Mul(*(sp.together(a) if fractional(a) else _inner_together(a)
                        for a in e.args))
    if e.is_Pow and fractional(e.base):
        return sp.Pow(sp.together(e.base), e.exp)
    return e


def index(X: sp.Matrix, i: int, j: int) -> str:
    """The subscript of entry (i, j) of X, counted from 1: 3 in a vector, 12 in a matrix, 1,11
    when a row or column number has two digits (M_{111} would not say which)."""
    if X.cols == 1:
        return f"{i + 1}"
    return f"{i + 1}{j + 1}" if max(X.shape) <= 9 else f"{i + 1},{j + 1}"


def entry(sym: str, idx: str) -> str:
    """The name of entry ``idx`` of the matrix ``sym``: M_{12}; {p_{link}}_{1} when the name
    has its own subscript (a double subscript is a LaTeX error)."""
    return f"{{{sym}}}_{{{idx}}}" if "_" in sym else f"{sym}_{{{idx}}}"


def number_tex(x: float) -> str:
    """A value to four significant digits, a power of ten as LaTeX: -1.234, 5.6 \\cdot 10^{-5}."""
    if x == 0:
        return "0"
    mant, _, exp = f"{x:.4g}".partition("e")
    return mant if not exp else rf"{mant} \cdot 10^{{{int(exp)}}}"


def _dot(s: sp.Symbol) -> sp.Symbol:
    return sp.Symbol(f"{s.name}__d", real=True)


def _ddot(s: sp.Symbol) -> sp.Symbol:
    return sp.Symbol(f"{s.name}__dd", real=True)


def chain_drift(rp: Report, fa, names: Names):
    """Drifts of a family by the chain rule through its q-dependent report names.

    D(e) = sum_z (de/dz z' + de/dz' z'') + (de/dq) S eta is the time derivative along
    x' = [S eta; 0]; each name z gets z' = D(def z) and z'' = D(z') as lines of their own.
    Returns (name lines [(symbol, expr)], drift entries) with every entry in q, eta and the
    names; ``names.expand`` of both gives the engine's quantities back.
    """
    mdl, S = rp.model, rp.dv.S
    by_sym = {nm.symbol: nm for nm in names.names}
    need = set().union(*(names.rewrite(o.expr).free_symbols for o in fa.family.outputs))
    need &= set(by_sym)
    grow = need
    while grow:
        grow = set().union(*(by_sym[z].definition.free_symbols for z in grow)) & set(by_sym)
        grow -= need
        need |= grow
    names = Names(mdl, tuple(nm for nm in names.names
                             if nm.symbol in need or nm in mdl.report_names))
    qnames = [nm for nm in names.names if nm.symbol in need and (
        names.expand(nm.definition).has(*mdl.q)
        or names.expand(nm.definition).has(*[s for s, _ in mdl.abbreviations]))]

    def D(e):
        out = (mdl.jacobian(sp.Matrix([e])) * S * mdl.eta)[0]
        for nm in qnames:
            z = nm.symbol
            out += sp.diff(e, z) * _dot(z) + sp.diff(e, _dot(z)) * _ddot(z)
        return out

    lines = []
    for nm in qnames:
        d = D(nm.definition)
        lines.append((_dot(nm.symbol), names.rewrite(d)))
    for nm in qnames:
        lines.append((_ddot(nm.symbol), names.rewrite(D(dict(lines)[_dot(nm.symbol)]))))
    drift = []
    for out, r in zip(fa.family.outputs, fa.relative_degrees, strict=True):
        h = names.rewrite(out.expr)
        for _ in range(r - 1):
            h = D(h)
        drift.append(names.rewrite(D(h)))
    return lines, drift, names


def output_rows(rp: Report, fa, names: Names) -> list[dict]:
    """Each output as 'y_i = name' with its defining equation, which is left out when the
    output is a coordinate itself (no 'x_F = x_F' rows); the shorter of the model's own form
    and the expanded one is printed (a1 c b (eta1 + eta2) + ..., not six products)."""
    mdl, out = rp.model, []
    for k, (o, r) in enumerate(zip(fa.family.outputs, fa.relative_degrees, strict=True)):
        lhs = tex_name(o.name, mdl)
        expr = sp.sympify(o.expr)
        identity = expr == sp.Symbol(o.name, real=True)
        row = None
        if not identity:
            declared = rows(lhs, pieces(pythagoras(names.rewrite(expr)), rp.printer))
            expanded = rp.equation(lhs, expr, names)
            shorter = (len(declared), width(" ".join(declared))) <= (
                len(expanded), 1.25 * width(" ".join(expanded)))
            row = declared if shorter else expanded
        generic = lhs == f"y_{{{k + 1}}}"  # y_1 needs no '= y_1' in the list
        out.append({"index": k + 1, "name": None if generic else lhs, "row": row,
                    "meaning": markup(o.meaning),
                    "paper": markup(o.paper), "degree": r})
    return out


def _collected(f, constants):
    """A sum collected in the family's constants when that is shorter (a_2 (a_1 - 1) b alpha
    + L a_1 beta, not three products); anything else as it is."""
    present = [c for c in constants if f.has(c)]
    if f.is_Add and present:
        col = sp.collect(sp.expand(f), present[::-1], func=sp.factor)
        if count_ops(col) < count_ops(f):
            return col
    return f


def condition_form(f, constants):
    """A factor as the condition 'f = 0' reads best: collected (``_collected``), with the
    sign that makes its first term positive."""
    f = _collected(f, constants)
    return -f if f.could_extract_minus_sign() else f


def _proportional(a, b) -> bool:
    """a = k b for a nonzero constant k: the ratio is the same finite nonzero number at three
    random points (a declared factor names an engine factor; no proof is needed to attach a
    sentence to it). Factors of different symbols never are."""
    if a.free_symbols != b.free_symbols:
        return False
    key = ("proportional", a, b)
    if key not in _MEMO:
        _MEMO[key] = _same_ratio(a, b)
    return _MEMO[key]


def _same_ratio(a, b) -> bool:
    syms = sorted(a.free_symbols, key=sp.default_sort_key)
    rng = random.Random(13)
    ratios = []
    for _ in range(3):
        pt = {x: sp.Float(rng.uniform(0.3, 1.7)) for x in syms}
        den = complex(b.xreplace(pt).evalf())
        if abs(den) < 1e-12:
            return False
        ratios.append(complex(a.xreplace(pt).evalf()) / den)
    return abs(ratios[0]) > 1e-12 and all(abs(r - ratios[0]) < 1e-9 * abs(ratios[0])
                                          for r in ratios)


def singular_meaning(fam, factor) -> str:
    """The model's sentence for a factor of det Phi (declared up to a nonzero constant), or ''."""
    for declared, sentence in fam.singular_meanings:
        if _proportional(factor, declared):
            return markup(sentence)
    return ""


def check_singular_meanings(fam, factors) -> None:
    """Every declared singular meaning names a factor of det Phi (a misspelt one would
    silently not print)."""
    for declared, _ in fam.singular_meanings:
        if not any(_proportional(f.factor, declared) for f in factors):
            raise ValueError(f"output family {fam.name}: singular_meanings names "
                             f"{sp.sstr(declared)}, which is no factor of det Phi")


def family_report(rp: Report, fa) -> dict:
    mdl, fam = rp.model, fa.family
    names = Names(mdl, mdl.report_names + fam.report_names)
    tex = rp.tex
    check_singular_meanings(fam, fa.factors)
    out = {"name": fam.name, "meaning": markup(fam.meaning), "paper": markup(fam.paper),
           "constants": [(tex_name(v.name, mdl), texmath.unit_tex(v.unit), markup(v.meaning))
                         for v in fam.constants],
           "names": named_rows(fam.report_names, rp),
           "outputs": output_rows(rp, fa, names),
           "simplifications": [markup(x) for x in fam.simplifications]}
    out["redundant"], out["omitted"] = fa.det is None, None
    if fa.det is None:  # a redundant task (derive/mechanics/task.py): J wide, no det
        # J, the lower derivatives and the drift of a declared tool chain run to pages: they
        # are named by the kernels that compute them instead (the page budget, texlint.PAGES),
        # and not formatted at all (half of mobile_ur5's report time went to them)
        out["omitted"] = {"kernels": [f"{fam.name}_decoupling", f"{fam.name}_drift"]}
        out.update(lower=[], drift=[], chain=[], block=None, phi=None)
        r, c = fa.decoupling.shape
        out["det"] = [rf"\Phi \in \mathbb{{R}}^{{{r} \times {c}}}"]
        out.update(factors=[], never=[], special=[], zero=None)
        return out
    out["lower"] = [rp.equation(tex_name(n, mdl), e, names, grouped=True)
                    for n, e in fa.lower_derivatives if n.endswith("_dot")]
    Phi = fa.decoupling
    block = task_blocks(mdl, Phi)
    out["block"] = None
    if block is not None:
        R, J = block
        out["block"] = {"R": rp.matrix(R), "J": rp.shown("J", J, names)}
    out["phi"] = rp.shown(r"\Phi", Phi, names)
    chain = chain_drift(rp, fa, names) if fam.report_names else None
    if chain is not None:
        lines, drift, cnames = chain
        out["chain"] = [rp.equation(tex(s), e, cnames, grouped=True) for s, e in lines]
        out["drift"] = rp.entries(r"\delta", sp.Matrix(drift), cnames, grouped=True)
    else:
        out["chain"] = []
        out["drift"] = rp.entries(r"\delta", fa.drift, names, grouped=True, repeated=True)
    det = sp.factor(pythagoras(sp.expand(names.rewrite(fa.det))))
    consts = [v.symbol for v in fam.constants]
    if det.is_Mul:
        det = det.func(*(_collected(a, consts) for a in det.args))
        out["det"] = rows(r"\det\Phi", pieces(det, rp.printer))
    else:
        out["det"] = rp.equation(r"\det\Phi", det, names)
    out["factors"] = []
    out["never"] = []
    for f in fa.factors:
        if f.kind == "never":
            out["never"].append(tex(f.factor))
            continue
        fr = names.rewrite(f.factor)
        cond = {"state": "singular on the states where it vanishes",
                "parameter": "singular for this parameter value",
                "pole": r"$\Phi$ is undefined where it vanishes"}[f.kind]
        if f.kind == "parameter":
            sols = [f"{tex(s)} = {tex(v)}" for s in sorted(f.factor.free_symbols,
                                                           key=sp.default_sort_key)
                    for v in sp.solve(f.factor, s)]
            lhs = r" \ \text{or}\ ".join(sols)
            out["factors"].append({"rows": [lhs], "kind": f.kind, "what": cond,
                                   "meaning": singular_meaning(fam, f.factor)})
        else:
            fr = condition_form(sp.factor(pythagoras(sp.expand(fr))),
                                [v.symbol for v in fam.constants])
            short = tex(fr) + " = 0"
            out["factors"].append({"rows": texmath.zero_rows(pieces(fr, rp.printer)),
                                   "kind": f.kind, "what": cond,
                                   "short": short if width(short) < 40 else None,
                                   "meaning": singular_meaning(fam, f.factor)})
    out["special"] = [(markup(label), tex(names.rewrite(d))) for label, d in fa.special_cases]
    zd = fa.zero_dynamics
    out["zero"] = None if zd is None else {
        "dim": zd["dimension"], "static": zd["qdot"] is not None and not any(zd["qdot"]),
        "eta": None if zd["eta"] is None else tex(zd["eta"].T),
        "singular": zero_output_singular(mdl, fa)}
    return out


def zero_output_singular(mdl, fa) -> bool:
    """Do outputs that are coordinates themselves (headings), held at zero, put det Phi at
    zero? Then the zero-output set lies in the singular set and the zero dynamics computed
    at a generic state do not apply there (tractor_trailer's headings: theta_0 = theta_1)."""
    zero = {}
    for o in fa.family.outputs:
        expr = sp.sympify(o.expr)
        if expr.is_Symbol and expr in set(mdl.q):
            zero[expr] = 0
        else:
            return False
    return sp.simplify(fa.det.xreplace(zero)) == 0


def report(dv: Derivation, agreement: list[dict], kernels_text: str | None = None) -> dict:
    """Flat data for equations.tex, grouped by section; ``agreement`` from paper.check,
    ``kernels_text`` the model's generated kernels.py (default the emitted
    generated/<model>/kernels.py) for the numbers the report computes."""
    if kernels_text is None:
        text = (ROOT / "generated" / dv.model.name / "kernels.py").read_text()
        kernels_text = text.split("\n", 6)[6]  # the body render.py emits under its header
    rp = Report(dv)
    rp.kernels = evidence.kernels_from_text(kernels_text, dv.model.name)
    rp.kernels_text = kernels_text
    mdl, names = rp.model, rp.names
    var = lambda vs: [(tex_name(v.name, mdl), texmath.unit_tex(v.unit), markup(v.meaning))  # noqa: E731
                      for v in vs]
    fams = [family_report(rp, fa) for fa in dv.families]
    qd = sp.Matrix(mdl.qd)
    if robot.imported(mdl):
        return {**_common(dv, rp, agreement, fams), **robot_report(dv, rp),
                "checks": checks_rows(dv, rp, agreement)}
    Mq = rp.shown("M", dv.M, names, grouped=True, symmetric=True, speeds=[],
                  kernel="mass_matrix")
    data = {
        "coordinates": var(mdl.coordinates), "speeds": var(mdl.speeds),
        "inputs": var(mdl.inputs),
        "params": [(tex_name(p.name, mdl), p.default, texmath.unit_tex(p.unit),
                    markup(p.meaning)) for p in mdl.params],
        "abbreviations": [rows(tex_name(s.name, mdl), pieces(v, rp.printer))
                          for s, v in mdl.abbreviations],
        "names": named_rows(mdl.report_names, rp),
        "A": rp.shown("A(q)", unit_rows(dv.A)) if dv.A.rows else None,
        **_null_space_rows(dv, rp),
        "robot": None,
        "checks": checks_rows(dv, rp, agreement),
        "M": Mq,
        "V": rp.entries("V", dv.V, names, grouped=True, speeds=list(qd), repeated=True,
                        kernel="bias"),
        "E": rp.shown("E(q)", dv.E),
        "M_red": rp.shown("M'", dv.M_red, names, grouped=True, symmetric=True, speeds=[],
                          kernel="reduced_mass_matrix"),
        "M_red_matrix": rp.matrix(dv.M_red, grouped=True),
        "V_red": rp.entries("V'", dv.V_red, names, grouped=True, repeated=True,
                            kernel="reduced_bias"),
        "E_red": rp.shown("S^{T} E", dv.E_red),
        "E_red_identity": False,
        "energy": energy_rows(dv.M_red, rp),
        "dynamics": statespace.dynamics(dv),
        "families": fams,
        "runtime": runtime_rows(rp),
        "agreement": [paper.tex_row(row, rp) for row in agreement],
        "agreement_counts": paper.counts(agreement),
        "summary": markup(mdl.summary),
        "conventions": markup(mdl.conventions),
        "title": markup(mdl.title),
        "has_paper": bool(mdl.paper),
        "frame": None if mdl.frame_angle is None else rp.tex(mdl.frame_angle),
        "spatial": spatial_rows(dv, rp),
    }
    rest = "\n".join(_strings({k: v for k, v in data.items() if k != "names"}))
    data["names"] = named_rows(used_names(mdl.report_names, rest), rp)
    return data


def _common(dv: Derivation, rp: Report, agreement: list[dict], fams: list) -> dict:
    """What every report prints the same way (the summary, tables, families, runtime)."""
    mdl = rp.model
    var = lambda vs: [(tex_name(v.name, mdl), texmath.unit_tex(v.unit), markup(v.meaning))  # noqa: E731
                      for v in vs]
    return {
        "coordinates": var(mdl.coordinates), "speeds": var(mdl.speeds),
        "inputs": var(mdl.inputs),
        "params": [(tex_name(p.name, mdl), p.default, texmath.unit_tex(p.unit),
                    markup(p.meaning)) for p in mdl.params],
        "abbreviations": [rows(tex_name(s.name, mdl), pieces(v, rp.printer))
                          for s, v in mdl.abbreviations],
        "names": named_rows(mdl.report_names, rp),
        "A": rp.shown("A(q)", unit_rows(dv.A)) if dv.A.rows else None,
        **_null_space_rows(dv, rp),
        "E": rp.shown("E(q)", dv.E),
        "E_red": rp.shown("S^{T} E", dv.E_red),
        "E_red_identity": dv.E_red == sp.eye(*dv.E_red.shape),
        "dynamics": statespace.dynamics(dv),
        "families": fams,
        "runtime": runtime_rows(rp),
        "agreement": [paper.tex_row(row, rp) for row in agreement],
        "agreement_counts": paper.counts(agreement),
        "summary": markup(mdl.summary),
        "conventions": markup(mdl.conventions),
        "title": markup(mdl.title),
        "has_paper": bool(mdl.paper),
        "frame": None if mdl.frame_angle is None else rp.tex(mdl.frame_angle),
    }


#: Display lines above which an entry of an imported robot's M' or G' is given by its values
#: at the named configurations only (the kernels compute it exactly).
ROBOT_LINES = 4
#: Expression-tree nodes above which an entry is not rewritten in the angle sums (first) or
#: not printed after it (second): both would exceed ROBOT_LINES, and cost emission time;
#: below the third, sin^2 + cos^2 = 1 is tried too (forms.pythagoras).
ROBOT_NODES = (2500, 400, 160)
#: Terms of an entry's expansion before cancellation (robot.terms_bound) above which it is
#: not expanded: more than ROBOT_NODES[1] nodes, each term having at least four (a product,
#: a number, a sine or cosine and its angle). TIAGo-class M' entries: seconds each.
ROBOT_TERMS = ROBOT_NODES[1] // 4


def robot_report(dv: Derivation, rp: Report) -> dict:
    """An imported robot in the engineer's form (derive/emit/robot.py): the joint and inertia
    tables, M' and G' entries in the angle sums where they take at most ROBOT_LINES display
    lines, V' by its values, and M', G', V'(eta = 1) at two named configurations."""
    mdl = rp.model
    sums = rp.sums
    dropped = 0
    printed: dict = {}  # entry -> (its pieces or None, terms dropped): equal entries once
    named = dict(dv.definitions)  # a tree model's entries are names of its recursion's values
    put_in = robot.Inliner(named)

    def inline(e):
        """The entry with the recursion's named values put in (None: beyond ROBOT_NODES[0])."""
        e = put_in(e)
        return None if robot.size(e) > ROBOT_NODES[0] else e

    def form(e):
        """The entry's display pieces in the angle sums (None: too long), terms dropped."""
        if e not in printed and robot.terms_bound(e) > ROBOT_TERMS:
            printed[e] = (None, 0)
        if e not in printed:
            f, n = robot.drop_tiny(sp.expand(sums(e)))
            if robot.size(f) < ROBOT_NODES[2]:  # c_5^2 (c_6^2 - 1) reads -s_5^2 s_6^2
                f = min(f, pythagoras(f), key=robot.size)
            printed[e] = (None if robot.size(f) > ROBOT_NODES[1]
                          else pieces(robot.grouped(f), rp.printer), n)
        return printed[e]

    def entries(sym: str, X: sp.Matrix, symmetric: bool) -> dict:
        nonlocal dropped
        shown, long, zeros, total = [], [], 0, 0
        for i in range(X.rows):
            for j in range(X.cols):
                if symmetric and j < i:
                    continue
                total += 1
                e = X[i, j]
                if e == 0:
                    zeros += 1
                    continue
                lhs = entry(sym, index(X, i, j))
                e = inline(e) if named else e
                if e is None or robot.size(e) > ROBOT_NODES[0]:  # values only
                    long.append(f"${lhs}$")
                    continue
                body, n = form(e)
                eq = [] if body is None else rows(lhs, body)
                if not eq or len(eq) > ROBOT_LINES:
                    long.append(f"${lhs}$")
                    continue
                dropped += n
                shown.append(eq)
        return {"matrix": None, "rows": shown, "zeros": zeros, "total": total,
                "symmetric": symmetric, "where": [], "omitted": None, "long": long}

    configs = robot.configurations(mdl)
    vals = evidence.values(rp.kernels, mdl, configs)
    out = {
        "robot": {
            "joints": robot.joint_rows(mdl, rp.tex),
            "inertias": robot.inertia_rows(mdl, rp.tex),
            "chains": [", ".join(f"${rp.tex(q)}$" for q, _ in c) for c in sums.chains],
            "sum_example": _sum_example(sums.chains, rp.tex),
            "values": [{"name": v["name"],
                        "q": ", ".join(robot.number(x) for x in v["q"]),
                        "M": texmath.column_blocks("M'", [[robot.number(x) for x in r]
                                                          for r in v["M"]]),
                        "G": None if v["G"] is None else
                        texmath.bmatrix([[robot.number(x)] for x in v["G"]]),
                        "V": texmath.bmatrix([[robot.number(x)] for x in v["V"]])}
                       for v in vals],
            "identity": dv.S == sp.eye(dv.S.rows),
        },
        "M_red": entries("M'", dv.M_red, True),
        "G_red": None if dv.G_red is None else entries("G'", dv.G_red, False),
        "energy": energy_rows(dv.M_red, rp),
        "spatial": spatial_rows(dv, rp),
        "M": None, "V": None, "V_red": None, "M_red_matrix": None, "gram_det": None,
    }
    out["robot"]["dropped"] = dropped
    return out


def unit_rows(A: sp.Matrix) -> sp.Matrix:
    """A with each row divided by the size of its first entry's number (100 c_psi, -23, -10
    reads c_psi, -0.23, -0.1): a row of A q' = 0 holds at any scale, and the engine's rows
    carry the common denominator of a file's decimals. Printing only."""
    out = A.copy()
    for i in range(A.rows):
        first = next((e for e in A.row(i) if e != 0), None)
        if first is None:
            continue
        k = abs(sp.Mul.make_args(sp.factor_terms(first))[0]) if first.is_Mul else abs(
            first.as_coeff_Mul()[0])
        if k.is_Number and k not in (0, 1):
            out[i, :] = (A.row(i) / k).applyfunc(sp.expand)
    return out


def _null_space_rows(dv: Derivation, rp: Report) -> dict:
    """S whole, or S = diag(S_b, I_k) and S_b where the last k speeds are joint rates; for
    a named S (constraints.named_null_space) the partition it solves instead."""
    proof = next((p for p in dv.proofs if p["identity"] == "A S = 0"), None)
    how = ("proved symbolically" if proof is None or proof["method"] == "symbolic" else
           f"checked by evaluation at {proof['points']} random points")
    if dv.null_space_rate is not None:
        names = [v.name for v in rp.model.coordinates]
        dep = [i for i in range(dv.S.rows) if any(dv.S[i, j] not in (0, 1)
                                                   for j in range(dv.S.cols))]
        return {"S": None, "S_block": 0, "S_how": how, "S_solve": {
            "dependent": ", ".join(f"${rp.tex(sp.Symbol(names[i], real=True))}$" for i in dep),
            "count": len(dep)}}
    k = robot.identity_block(dv.S) if robot.imported(rp.model) else 0
    S = dv.S[:-k, :-k] if k else dv.S
    return {"S": rp.shown("S_b" if k else "S(q)", S), "S_block": k, "S_how": how,
            "S_solve": None}


def _sum_example(chains, tex) -> str | None:
    """'c_{23} = cos(q_2 + q_3)' (and s_{234}) for the first chain of parallel joints."""
    if not chains:
        return None
    qs = [q for q, sign in chains[0] if sign > 0]
    two, three = sp.Add(*qs[:2]), sp.Add(*qs[:3])
    out = rf"${tex(sp.cos(two))} = \cos({' + '.join(tex(q) for q in qs[:2])})$"
    if len(qs) > 2:
        out += rf", ${tex(sp.sin(three))} = \sin({' + '.join(tex(q) for q in qs[:3])})$"
    return out


def checks_rows(dv: Derivation, rp: Report, agreement: list[dict]) -> dict:
    """The checks section: what the engine proved and how, a free run's energy by the
    kernels, the independent comparisons (derive/emit/comparisons.py, stored), the textbook
    rows (derive/emit/evidence.py)."""
    mdl = rp.model
    q0 = robot.configurations(mdl)[0][1] if mdl.configurations else [0.0] * len(mdl.q)
    run = evidence.free_run(rp.kernels, mdl, q0)
    name = robot.configurations(mdl)[0][0]
    return {"proven": [{**p, "how": ("symbolically" if p["method"] == "symbolic"
                                     else f"by evaluation at {p['points']} points")}
                       for p in evidence.proven(dv)],
            "run": {"drift": evidence.bound(run["drift"]),
                    "residual": None if run["residual"] is None
                    else evidence.bound(run["residual"]),
                    "time": f"{run['time']:g}", "steps": run["steps"], "start": name,
                    "gravity": dv.G is not None},
            "comparisons": evidence.comparisons(mdl, comparisons.computed(
                dv, rp.kernels, rp.kernels_text)),
            "textbook": [r for r in agreement if r["paper"] == "textbook"]}


def spatial_rows(dv: Derivation, rp: Report) -> dict | None:
    """The 3-D part of the report (None for a planar model): per spatial body its centre of
    mass, its orientation as its chain of elementary rotations (a matrix R(q) and the
    body-frame angular velocity Jacobian J_w, w = J_w q', where it is not a chain) and its
    inertia tensor; per wheel the contact
    offset r d; the configuration constraints f(q) = 0 with the dependent coordinates; the
    gravity vector, U, G and G' = S^T G."""
    from derive.mechanics.wheels import wheel_geometry

    mdl = dv.model
    if not (any(b.spatial for b in mdl.bodies) or mdl.wheels or dv.holonomic.rows):
        return None
    bodies = []
    for b in mdl.bodies:
        if not b.spatial or robot.imported(mdl):  # an imported robot: its tables instead
            continue
        R, inertia = b.rotation, b.inertia_tensor
        chain = b.orientation if isinstance(b.orientation, tuple) else None
        bodies.append({
            "name": b.name,
            "p": rp.shown(r"p_{\mathrm{" + markup(b.name).replace(" ", "~") + "}}", b.point),
            "chain": None if chain is None else chain_tex(chain, rp.tex),
            "R": None if R is None or chain else rp.shown("R", R),
            "w": None if R is None or chain else rp.shown(r"J_{\omega}",
                                                          dv.angular_jacobians[b.name]),
            "I": None if inertia is None else rp.matrix(inertia),
        })
    wheels = [{"name": w.name, "body": w.body, "radius": rp.tex(sp.sympify(w.radius)),
               "offset": None if robot.imported(mdl) else
               rp.shown(r"r\,d", wheel_geometry(mdl, w)[0].applyfunc(shortest))}
              for w in mdl.wheels]
    rows_of = dv.constraints.labels if dv.constraints is not None else ()
    gravity = None
    if dv.G is not None:
        gravity = {"vector": rp.matrix(sp.Matrix([sp.sympify(e) for e in mdl.gravity])),
                   "U": None if robot.imported(mdl) else rp.equation("U", dv.potential_energy),
                   "G": None if robot.imported(mdl) else rp.shown("G(q)", dv.G, kernel="gravity"),
                   "G_red": None if robot.imported(mdl) else
                   rp.shown("G'", dv.G_red, kernel="reduced_gravity")}
    return {
        "bodies": bodies, "wheels": wheels,
        "rows": [label_tex(lbl) for lbl in rows_of],
        "dropped": [label_tex(lbl) for lbl in (dv.constraints.dropped if dv.constraints else ())],
        "holonomic": [rp.equation(f"f_{{{i + 1}}}", e) for i, e in enumerate(dv.holonomic)],
        "dependent": [tex_name(d, mdl) for d in mdl.dependent],
        "gravity": gravity,
    }


#: Operations below which a printed entry is also tried through sympy's trigsimp.
TRIGSIMP_OPS = 40


def shortest(e):
    """e or its trigsimp, whichever has fewer operations (-r (cos 2 theta + 1)/(2 c_theta)
    reads -r c_theta); a short entry only (trigsimp's cost grows fast). Printing only."""
    e = sp.sympify(e)
    if count_ops(e) > TRIGSIMP_OPS:
        return e
    return min((e, sp.trigsimp(e)), key=count_ops)


def chain_tex(chain, tex) -> str:
    """R = R_z(phi + th1) R_y(-th2): a body's orientation as its chain of elementary
    rotations (body frame to world), each an axis and an angle."""
    return r"R = " + r"\,".join(rf"R_{{{ax}}}({tex(sp.sympify(angle))})" for ax, angle in chain)


def label_tex(label: str) -> str:
    """An engine's row label (``wheel 'left_wheel_joint' lateral``) as text, the quoted name
    in typewriter: a model's own name is code, not prose."""
    parts = re.split(r"'([^'$]*)'", label)
    return "".join(rf"$\texttt{{{markup(p)}}}$" if k % 2 else markup(p)
                   for k, p in enumerate(parts))


#: How the report prints the pose map's symbols (derive.spec.POSE): X_p, Y_p, Theta_p, v_p,
#: omega_p.
_POSE_TEX = dict(zip(POSE, sp.symbols("X_p Y_p Theta_p v_p omega_p", real=True), strict=True))


def runtime_rows(rp: Report) -> dict[str, list[str]]:
    """align* rows of what the runtime reads: every observable and point ('name = expr &&
    (meaning)', the meaning above a formula of several lines), and the pose map [q; eta](pose)
    with the pose symbols of _POSE_TEX."""
    mdl = rp.model
    obs: list[str] = []
    for ob in mdl.observables:
        items = ([(f"{ob.name}_x", ob.x), (f"{ob.name}_y", ob.y)] if isinstance(ob, Point)
                 else [(ob.name, ob.expr)])
        for name, expr in items:
            label = r"\texttt{" + name.replace("_", r"\_") + "}"  # a code name, as code
            expr = sp.sympify(expr)
            if rp.sums is not None:  # an imported robot's point: in its angle sums
                expr = robot.grouped(robot.drop_tiny(sp.expand(rp.sums(expr)))[0])
            eq = rows(label, pieces(expr, rp.printer))
            if len(eq) == 1:
                eq[-1] += rf" && \text{{{markup(ob.meaning)}}}"
            else:  # a column of text beside a formula of several full lines would overflow
                eq[0] = rf"\intertext{{{markup(ob.meaning)}:}}" + "\n" + eq[0]
            obs.extend(eq)
    pose: list[str] = []
    if mdl.pose is not None:
        names = [*mdl.coordinates, *mdl.speeds]
        for v, expr in zip(names, [*mdl.pose.q, *mdl.pose.eta], strict=True):
            pose.extend(rows(tex_name(v.name, mdl),
                             pieces(sp.sympify(expr).subs(_POSE_TEX), rp.printer)))
    return {"observables": obs, "pose": pose}


def _strings(x):
    """Every string inside nested dicts, lists and tuples (the report's printed text)."""
    if isinstance(x, str):
        yield x
    elif isinstance(x, dict):
        for v in x.values():
            yield from _strings(v)
    elif isinstance(x, (list, tuple)):
        for v in x:
            yield from _strings(v)


def used_names(names, printed: str) -> list:
    """The names whose LaTeX occurs in ``printed`` (the rest of the report), or in the
    definition of a name that does: a name defined and never used is not listed (issue 31)."""
    names = list(names)
    used = {nm.name for nm in names
            if re.search(re.escape(nm.tex) + r"(?![A-Za-z0-9{])", printed)}
    while True:
        needed = set().union(*(nm.definition.free_symbols for nm in names if nm.name in used))
        more = {nm.name for nm in names if nm.name not in used and nm.symbol in needed}
        if not more:
            return [nm for nm in names if nm.name in used]
        used |= more


def named_rows(names, rp: Report) -> list[str]:
    """One align* block of 'name = definition && (meaning)' rows."""
    out = []
    for nm in names:
        eq = rows(nm.tex, pieces(nm.definition, rp.printer))
        eq[-1] += rf" && \text{{{markup(nm.meaning)}}}"
        out.extend(eq)
    return out


def energy_rows(Mr: sp.Matrix, rp: Report) -> list[str]:
    """T = 1/2 eta^T M' eta written with the entries M'_ij printed above (one term per
    speed product), which is the kinetic energy exactly and stays a line or two."""
    eta = rp.model.eta
    items = []
    for i in range(Mr.rows):
        for j in range(i, Mr.cols):
            if Mr[i, j] == 0:
                continue
            k = r"\frac{1}{2} " if i == j else ""
            mon = rp.tex(eta[i] ** 2 if i == j else eta[i] * eta[j])
            items.append(texmath.signed(rf"{k}M'_{{{index(Mr, i, j)}}}\, {mon}", not items))
    return rows("T", items)
