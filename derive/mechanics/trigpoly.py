"""Trigonometric polynomials as sparse polynomials: exact and fast arithmetic in the product form.

A polynomial in the sines and cosines of angles a_1 .. a_k (and in other symbols, rational
coefficients) is a polynomial in the generators c_i = cos a_i, s_i = sin a_i modulo the
ideal of the s_i^2 + c_i^2 - 1. Those generators have pairwise coprime leading monomials
s_i^2, so they are a Groebner basis and the remainder of the division by them, every s_i
of degree at most one (s_i^2 -> 1 - c_i^2), is a normal form: equal expressions have equal
remainders and zero is recognized. It is the product form of derive/mechanics/trigform.py
(expand_trig, expand, sin^2 -> 1 - cos^2), computed in sympy's sparse polynomial rings
(dictionaries of exponent tuples, GMP rationals) instead of on expression trees, where the
expansions of products of long sums are what makes large derivations slow.

Derivatives follow the chain rule d/da P(c, s) = -s dP/dc + c dP/ds (plus dP/da where a
also appears outside a sine or cosine), again reduced. ``TrigPolys.expr`` turns a
polynomial back into an expression, factor_terms applied as the product form does, so that
both give the same expression for the same polynomial (tests/engine/test_trigpoly.py).
"""

from __future__ import annotations

import functools
import math

import sympy as sp
from sympy import QQ
from sympy.core.mul import _keep_coeff
from sympy.polys.rings import PolyElement, ring


class NotTrigPolynomial(ValueError):
    """The expression is not a polynomial in sines, cosines and symbols with rational
    coefficients (a denominator, a root, a float, an angle with a constant offset)."""


def angles_of(*exprs) -> list[sp.Symbol]:
    """The symbols inside the arguments of sines and cosines, sorted."""
    found = set()
    for e in exprs:
        for f in sp.sympify(e).atoms(sp.sin, sp.cos):
            found |= f.args[0].free_symbols
    return sorted(found, key=sp.default_sort_key)


class TrigPolys:
    """The ring of trigonometric polynomials in ``angles`` with the other ``symbols``.

    ``P(expr)`` gives the reduced polynomial of an expression (NotTrigPolynomial if it is
    none), ``P.expr(p)`` the expression, ``P.diff(p, x)`` dp/dx reduced, ``P.mul``
    a reduced product.
    """

    def __init__(self, angles, symbols):
        self.angles = tuple(angles)
        self.symbols = tuple(s for s in dict.fromkeys(symbols))
        k = len(self.angles)
        self.ring, *gens = ring([f"_g{i}" for i in range(2 * k + len(self.symbols))], QQ)
        self.cos = dict(zip(self.angles, gens[:k], strict=True))
        self.sin = dict(zip(self.angles, gens[k:2 * k], strict=True))
        self.sym = dict(zip(self.symbols, gens[2 * k:], strict=True))
        self._exprs = ([sp.cos(a) for a in self.angles] + [sp.sin(a) for a in self.angles]
                       + list(self.symbols))
        self._sin_index = tuple(range(k, 2 * k))
        self._cos_squared = [1 - c**2 for c in gens[:k]]  # 1 - c_i^2 = s_i^2
        self._memo: dict = {}
        self._turns: dict = {}

    # -- expressions to polynomials and back ------------------------------------------
    def __call__(self, expr) -> PolyElement:
        expr = sp.sympify(expr)
        hit = self._memo.get(expr)
        if hit is None:
            hit = self._memo[expr] = self.reduce(self._convert(expr))
        return hit

    def _convert(self, e: sp.Expr) -> PolyElement:
        R = self.ring
        if e.is_Rational:
            return R(QQ(int(e.p), int(e.q)))
        if e.is_Symbol:
            if e not in self.sym:
                raise NotTrigPolynomial(f"symbol {e} is not a generator")
            return self.sym[e]
        if e.is_Add:
            out = R.zero
            for a in e.args:
                out += self._convert(a)
            return out
        if e.is_Mul:
            out = R.one
            for a in e.args:
                out = self.reduce(out * self._convert(a))
            return out
        if e.is_Pow and e.exp.is_Integer and e.exp >= 0:
            base, out = self.reduce(self._convert(e.base)), R.one
            for _ in range(int(e.exp)):
                out = self.reduce(out * base)
            return out
        if isinstance(e, sp.sin | sp.cos):
            cos, sin = self._turn(e.args[0])
            return cos if isinstance(e, sp.cos) else sin
        raise NotTrigPolynomial(f"{type(e).__name__} {e}")

    def _turn(self, arg: sp.Expr) -> tuple[PolyElement, PolyElement]:
        """(cos arg, sin arg) for an integer combination of the angles."""
        hit = self._turns.get(arg)
        if hit is not None:
            return hit
        c, s = self.ring.one, self.ring.zero
        for sym, k in sp.expand(arg).as_coefficients_dict().items():
            if sym not in self.cos or not k.is_Integer:
                raise NotTrigPolynomial(f"angle {arg}")
            ca, sa = self.cos[sym], (self.sin[sym] if k > 0 else -self.sin[sym])
            for _ in range(abs(int(k))):
                c, s = self.reduce(c * ca - s * sa), self.reduce(c * sa + s * ca)
        self._turns[arg] = (c, s)
        return c, s

    def expr(self, p: PolyElement) -> sp.Expr:
        """The expression of p as factor_terms writes an expanded polynomial (the product
        form's last step), read off the polynomial: the rational content (negative when
        every coefficient is) and the common monomial times the rest."""
        if not p:
            return sp.S.Zero
        if len(p) == 1:
            return p.as_expr(*self._exprs)
        content, common, rest = self._primitive(p)
        return _keep_coeff(content, common * rest.as_expr(*self._exprs), sign=True)

    def _primitive(self, p: PolyElement) -> tuple[sp.Rational, sp.Expr, PolyElement]:
        """(content, common monomial, rest) with p = content * common * rest, the content
        as as_content_primitive(clear=False) and factor_terms take it."""
        coeffs = list(p.values())
        num = functools.reduce(math.gcd, (int(c.numerator) for c in coeffs))
        den = functools.reduce(math.lcm, (int(c.denominator) for c in coeffs))
        if den != 1 and any((c / num).denominator == 1 for c in coeffs):
            den = 1  # as_content_primitive(clear=False): keep a fraction leaving an integer
        content = QQ(-num if all(c < 0 for c in coeffs) else num, den)
        low = tuple(min(e) for e in zip(*p.keys(), strict=True))
        rest = self.ring({tuple(a - b for a, b in zip(m, low, strict=True)): c / content
                          for m, c in p.items()})
        common = sp.Mul(*(x**k for x, k in zip(self._exprs, low, strict=True) if k))
        return (sp.Rational(int(content.numerator), int(content.denominator)), common, rest)

    # -- arithmetic ---------------------------------------------------------------------
    def reduce(self, p: PolyElement) -> PolyElement:
        """The normal form of p: each s_i^e, e >= 2, written s_i^(e mod 2) (1 - c_i^2)^(e//2)."""
        idx = self._sin_index
        if not any(m[i] > 1 for m in p for i in idx):
            return p
        out = self.ring.zero
        for m, coeff in p.items():
            high = [i for i in idx if m[i] > 1]
            if not high:
                out += self.ring({m: coeff})
                continue
            base, factor = list(m), self.ring({(0,) * len(m): coeff})
            for i in high:
                base[i] = m[i] % 2
                factor = factor * self._cos_squared[i - len(self.angles)] ** (m[i] // 2)
            out += factor.mul_monom(tuple(base))
        return out

    def mul(self, a: PolyElement, b: PolyElement) -> PolyElement:
        return self.reduce(a * b)

    def diff(self, p: PolyElement, x: sp.Symbol) -> PolyElement:
        """dp/dx: the chain rule through cos x and sin x, reduced."""
        out = self.ring.zero
        if x in self.sym:
            out += p.diff(self.sym[x])
        if x in self.cos:
            c, s = self.cos[x], self.sin[x]
            out += c * p.diff(s) - s * p.diff(c)
        return self.reduce(out)

    def along(self, p: PolyElement, coordinates, rates) -> PolyElement:
        """sum_k dp/dq_k rate_k, the rate of p(q) along q' = rates."""
        out = self.ring.zero
        for qk, rk in zip(coordinates, rates, strict=True):
            if rk:
                d = self.diff(p, qk)
                if d:
                    out += d * rk
        return self.reduce(out)

    def quadratic_expr(self, p: PolyElement, speeds) -> sp.Expr:
        """p, a quadratic form in the speeds, as sum_{j <= k} c_jk speeds_j speeds_k with
        each coefficient c_jk written by :meth:`expr`, the rational content and common
        factor of all terms taken out: what planar.quadratic_form's factor_terms of the
        sum gives, read off the polynomial."""
        if not p:
            return sp.S.Zero
        content, common, rest = self._primitive(p)
        cols = [self.ring.gens.index(self.sym[v]) for v in speeds]
        groups: dict[tuple, dict] = {}
        for m, coeff in rest.items():
            key = tuple(m[c] for c in cols)
            other = list(m)
            for c in cols:
                other[c] = 0
            groups.setdefault(key, {})[tuple(other)] = coeff
        terms = [self.expr(self.ring(d)) * sp.Mul(*(v**k for v, k in zip(speeds, key,
                                                                        strict=True)))
                 for key, d in groups.items()]
        return _keep_coeff(content, common * sp.Add(*terms), sign=True)


_RINGS: dict = {}


def product_normal_form(expr: sp.Expr) -> sp.Expr:
    """The product form of a trigonometric polynomial by the ring (module docstring);
    NotTrigPolynomial when expr is none."""
    angles = angles_of(expr)
    symbols = sorted(expr.free_symbols, key=sp.default_sort_key)
    key = (tuple(angles), tuple(symbols))
    P = _RINGS.get(key)
    if P is None:
        P = _RINGS[key] = TrigPolys(angles, symbols)
    return P.expr(P(expr))
