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
from sympy import QQ, QQ_I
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


def inverted_symbols(*exprs) -> tuple[sp.Symbol, ...]:
    """The symbols that appear with negative powers (the ring takes them as Laurent
    generators), sorted."""
    found = {p.base for e in exprs for p in sp.sympify(e).atoms(sp.Pow)
             if p.base.is_Symbol and p.exp.is_Integer and p.exp < 0}
    return tuple(sorted(found, key=sp.default_sort_key))


class TrigPolys:
    """The ring of trigonometric polynomials in ``angles`` with the other ``symbols``.

    ``P(expr)`` gives the reduced polynomial of an expression (NotTrigPolynomial if it is
    none), ``P.expr(p)`` the expression, ``P.diff(p, x)`` dp/dx reduced, ``P.mul``
    a reduced product.
    """

    def __init__(self, angles, symbols, inverted=()):
        self.angles = tuple(angles)
        self.symbols = tuple(s for s in dict.fromkeys(symbols))
        self.inverted = tuple(s for s in dict.fromkeys(inverted) if s in self.symbols)
        k = len(self.angles)
        count = 2 * k + len(self.symbols) + len(self.inverted)
        self.ring, *gens = ring([f"_g{i}" for i in range(count)], QQ)
        self.cos = dict(zip(self.angles, gens[:k], strict=True))
        self.sin = dict(zip(self.angles, gens[k:2 * k], strict=True))
        j = 2 * k + len(self.symbols)
        self.sym = dict(zip(self.symbols, gens[2 * k:j], strict=True))
        self.inv = dict(zip(self.inverted, gens[j:], strict=True))  # 1/x: Laurent in x
        self._pairs = tuple((gens.index(self.sym[x]), gens.index(g))
                            for x, g in self.inv.items())
        self._exprs = ([sp.cos(a) for a in self.angles] + [sp.sin(a) for a in self.angles]
                       + list(self.symbols) + [1 / x for x in self.inverted])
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
        if e.is_Pow and e.exp.is_Integer and e.exp < 0 and e.base in self.inv:
            return self.inv[e.base] ** int(-e.exp)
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
        if self._pairs:
            p = self._cancel_inverses(p)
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

    def _cancel_inverses(self, p: PolyElement) -> PolyElement:
        """x^i (1/x)^j -> x^(i-j) or (1/x)^(j-i)."""
        pairs = self._pairs
        if not any(m[i] and m[j] for m in p for i, j in pairs):
            return p
        out: dict = {}
        for m, coeff in p.items():
            m = list(m)
            for i, j in pairs:
                low = min(m[i], m[j])
                m[i] -= low
                m[j] -= low
            key = tuple(m)
            out[key] = out.get(key, 0) + coeff
        return self.ring({m: c for m, c in out.items() if c})

    def mul(self, a: PolyElement, b: PolyElement) -> PolyElement:
        return self.reduce(a * b)

    def diff(self, p: PolyElement, x: sp.Symbol) -> PolyElement:
        """dp/dx: the chain rule through cos x and sin x, reduced."""
        out = self.ring.zero
        if x in self.sym:
            out += p.diff(self.sym[x])
        if x in self.inv:  # d(1/x)/dx = -(1/x)^2
            out -= p.diff(self.inv[x]) * self.inv[x] ** 2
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
    inverted = inverted_symbols(expr)
    key = (tuple(angles), tuple(symbols), inverted)
    P = _RINGS.get(key)
    if P is None:
        P = _RINGS[key] = TrigPolys(angles, symbols, inverted)
    return P.expr(P(expr))


class FourierPolys:
    """The Fourier form in the same arithmetic: cos(n.a) = (z^n + z^-n)/2, sin(n.a) =
    (z^n - z^-n)/(2i) make a trigonometric polynomial a Laurent polynomial in the z_i with
    Gaussian rational coefficients (planar.py's construction, on dictionaries): z_i and
    1/z_i are generators whose products cancel."""

    def __init__(self, angles, symbols, inverted=()):
        self.angles = tuple(angles)
        self.symbols = tuple(dict.fromkeys(symbols))
        self.inverted = tuple(s for s in dict.fromkeys(inverted) if s in self.symbols)
        k, ns = len(self.angles), len(self.symbols)
        self.ring, *gens = ring([f"_g{i}" for i in range(2 * k + ns + len(self.inverted))],
                                QQ_I)
        self.z, self.w = gens[:k], gens[k:2 * k]
        self.sym = dict(zip(self.symbols, gens[2 * k:2 * k + ns], strict=True))
        self.inv = dict(zip(self.inverted, gens[2 * k + ns:], strict=True))
        self._pairs = [(i, k + i) for i in range(k)] + [
            (gens.index(self.sym[x]), gens.index(g)) for x, g in self.inv.items()]
        self._exprs = list(self.symbols) + [1 / x for x in self.inverted]
        self._half = QQ_I(QQ(1, 2), 0)
        self._half_i = QQ_I(0, QQ(-1, 2))  # 1/(2i)

    def _cancel(self, p: PolyElement) -> PolyElement:
        if not any(m[i] and m[j] for m in p for i, j in self._pairs):
            return p
        out: dict = {}
        for m, coeff in p.items():
            m = list(m)
            for i, j in self._pairs:
                low = min(m[i], m[j])
                m[i] -= low
                m[j] -= low
            key = tuple(m)
            out[key] = out.get(key, 0) + coeff
        return self.ring({m: c for m, c in out.items() if c})

    def __call__(self, e: sp.Expr) -> PolyElement:
        R = self.ring
        if e.is_Rational:
            return R(QQ_I(QQ(int(e.p), int(e.q)), 0))
        if e.is_Symbol:
            if e not in self.sym:
                raise NotTrigPolynomial(f"symbol {e} is not a generator")
            return self.sym[e]
        if e.is_Add:
            out = R.zero
            for a in e.args:
                out += self(a)
            return out
        if e.is_Mul:
            out = R.one
            for a in e.args:
                out = self._cancel(out * self(a))
            return out
        if e.is_Pow and e.exp.is_Integer and e.exp < 0 and e.base in self.inv:
            return self.inv[e.base] ** int(-e.exp)
        if e.is_Pow and e.exp.is_Integer and e.exp >= 0:
            return self._cancel(self(e.base) ** int(e.exp))
        if isinstance(e, sp.sin | sp.cos):
            up, down = R.one, R.one
            for sym, k in sp.expand(e.args[0]).as_coefficients_dict().items():
                if sym not in self.angles or not k.is_Integer:
                    raise NotTrigPolynomial(f"angle {e.args[0]}")
                i = self.angles.index(sym)
                zi, wi = (self.z[i], self.w[i]) if k > 0 else (self.w[i], self.z[i])
                up, down = up * zi ** abs(int(k)), down * wi ** abs(int(k))
            if isinstance(e, sp.cos):
                return (up + down) * self._half
            return (up - down) * self._half_i
        raise NotTrigPolynomial(f"{type(e).__name__} {e}")

    def _real_expr(self, p: PolyElement) -> sp.Expr:
        """The expression of a polynomial in the symbols with real coefficients."""
        k = 2 * len(self.angles)
        terms = []
        for m, c in p.items():
            if c.y:
                raise NotTrigPolynomial("complex coefficient")
            terms.append(sp.Rational(int(c.x.numerator), int(c.x.denominator)) * sp.Mul(
                *(x**e for x, e in zip(self._exprs, m[k:], strict=True) if e)))
        return sp.Add(*terms)

    def expr(self, p: PolyElement, coefficient) -> sp.Expr:
        """a_0 + sum_n (a_n cos(n.a) + b_n sin(n.a)), n's first nonzero entry positive,
        each coefficient written by ``coefficient`` (planar._coefficient)."""
        k = len(self.angles)
        groups: dict[tuple, dict] = {}
        for m, c in self._cancel(p).items():
            n = tuple(m[i] - m[k + i] for i in range(k))
            rest = (0,) * (2 * k) + m[2 * k:]
            groups.setdefault(n, {})[rest] = c
        out, done = [], set()
        for n in sorted(groups, key=lambda n: (sum(map(abs, n)), n)):
            if n in done:
                continue
            neg = tuple(-x for x in n)
            done |= {n, neg}
            c = self.ring(groups[n])
            if not any(n):
                out.append(coefficient(self._real_expr(c)))
                continue
            d = self.ring(groups.get(neg, {}))
            if next(x for x in n if x) < 0:
                n, c, d = neg, d, c
            a = coefficient(self._real_expr(c + d))
            b = coefficient(self._real_expr((c - d) * QQ_I(0, 1)))
            arg = sum(x * s for x, s in zip(n, self.angles, strict=True))
            out += [a * sp.cos(arg), b * sp.sin(arg)]
        return sp.Add(*out)


def fourier_normal_form(expr: sp.Expr, coefficient) -> sp.Expr:
    """planar.canon's Fourier form of a trigonometric polynomial by the ring;
    NotTrigPolynomial when expr is none."""
    angles = angles_of(expr)
    symbols = sorted(expr.free_symbols, key=sp.default_sort_key)
    inverted = inverted_symbols(expr)
    key = ("fourier", tuple(angles), tuple(symbols), inverted)
    F = _RINGS.get(key)
    if F is None:
        F = _RINGS[key] = FourierPolys(angles, symbols, inverted)
    return F.expr(F(expr), coefficient)
