"""Planar rotation algebra: a canonical form for trigonometric polynomials of the angles.

Every quantity of a planar robot is a polynomial in sin and cos of integer combinations
n . q of angle coordinates, with coefficients in the other symbols. Writing
    cos(n.q) = (z^n + z^-n) / 2,   sin(n.q) = (z^n - z^-n) / (2 i),   z^n = prod_k z_k^n_k
turns it into a Laurent polynomial in the z_k, where expansion is exact arithmetic: equal
exponents collect, and sin^2 + cos^2 = 1, cos 4 phi terms that cancel, etc. cancel by
construction. Pairing z^n with z^-n gives back the unique form
    a_0 + sum_n ( a_n cos(n.q) + b_n sin(n.q) ),   n's first nonzero entry positive,
with each coefficient simplified on its own (it is small). :func:`canon` applies this to
any expression, treating non-polynomial pieces (sqrt, powers, other functions) as opaque
after canonicalizing their arguments; an argument that is not an integer combination of
symbols falls back to sympy's trigsimp for that expression.
"""

from __future__ import annotations

import contextlib
import contextvars
import itertools

import sympy as sp

IMAG = sp.I


class _NotPlanar(Exception):
    pass


def _angle_symbols(expr: sp.Expr) -> list[sp.Symbol]:
    syms = set()
    for f in expr.atoms(sp.sin, sp.cos):
        syms |= f.args[0].free_symbols
    return sorted(syms, key=sp.default_sort_key)


def _split_arg(arg: sp.Expr, angles: list[sp.Symbol]) -> tuple[tuple[int, ...], sp.Expr]:
    """arg = n . angles + rest with integer n and rest free of the angles."""
    arg = sp.expand(arg)
    n = []
    for a in angles:
        c = arg.coeff(a)
        if c.free_symbols & set(angles) or not (c.is_Integer or c == 0):
            raise _NotPlanar(arg)
        n.append(int(c))
    rest = sp.expand(arg - sum(k * a for k, a in zip(n, angles, strict=True)))
    if rest.free_symbols & set(angles):
        raise _NotPlanar(arg)
    return tuple(n), rest


def _opaque(expr: sp.Expr, angles: set, table: dict) -> sp.Expr:
    """Replace non-polynomial sub-expressions that involve the angles by placeholders
    (their arguments canonicalized first); sin and cos stay."""
    if not expr.free_symbols & angles or expr.is_Symbol:
        return expr
    if isinstance(expr, (sp.sin, sp.cos)):
        return expr
    if expr.is_Add or expr.is_Mul:
        return expr.func(*(_opaque(a, angles, table) for a in expr.args))
    if expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
        return _opaque(expr.base, angles, table) ** expr.exp
    if expr.is_Pow and expr.exp.is_Rational:
        # x**(k/2) and 1/x**k: one placeholder per canonical base, raised to a power
        base = canon(expr.base)
        num, den = expr.exp.p, expr.exp.q
        key = sp.Pow(base, sp.Rational(1, den), evaluate=False) if den != 1 else base
        ph = table.setdefault(key, sp.Dummy("ph"))
        return ph ** num
    new = expr.func(*(canon(a) for a in expr.args))
    return table.setdefault(new, sp.Dummy("ph"))


def _coefficient(c: sp.Expr) -> sp.Expr:
    c = sp.expand(c)
    if c == 0:
        return c
    return sp.factor_terms(c)


def canon(expr: sp.Expr) -> sp.Expr:
    """The canonical trigonometric-polynomial form of expr (module docstring); memoized, as
    the same sub-expressions (a distance under a square root, say) recur. Inside
    ``trig_form("product")`` it is the product form of derive/mechanics/trigform.py instead
    (a spatial model with long rotation chains)."""
    expr = sp.sympify(expr)
    if _FORM.get() == "product":
        hit = _PRODUCT_MEMO.get(expr)
        if hit is None:
            from derive.mechanics.trigform import product_form

            hit = _PRODUCT_MEMO[expr] = product_form(expr)
        return hit
    hit = _MEMO.get(expr)
    if hit is None:
        hit = _MEMO[expr] = _canon_any(expr)
    return hit


_MEMO: dict = {}
_PRODUCT_MEMO: dict = {}
_FORM: contextvars.ContextVar[str] = contextvars.ContextVar("trig_form", default="fourier")


def clear_memos() -> None:
    """Forget every memoized canonical form (a cold start, for the bench)."""
    from derive.mechanics import trigpoly

    _MEMO.clear()
    _PRODUCT_MEMO.clear()
    trigpoly._RINGS.clear()


@contextlib.contextmanager
def trig_form(form: str):
    """Within the block, :func:`canon` gives ``form`` ("fourier" or "product")."""
    token = _FORM.set(form)
    try:
        yield
    finally:
        _FORM.reset(token)


def _canon_any(expr: sp.Expr) -> sp.Expr:
    if not expr.has(sp.sin, sp.cos):
        return _coefficient(expr) if expr.free_symbols else expr
    try:
        if any(p.exp.is_negative and p.base.has(sp.sin, sp.cos) for p in expr.atoms(sp.Pow)
               if not p.exp.is_Rational or p.exp.q == 1):
            # a trigonometric denominator: numerator and denominator each in canonical form
            num, den = sp.fraction(sp.together(expr))
            num = _canon(num) if num.has(sp.sin, sp.cos) else _coefficient(num)
            return 0 if num == 0 else num / canon(den)
        return _canon(expr)
    except (_NotPlanar, sp.PolynomialError):
        return sp.factor_terms(sp.trigsimp(sp.expand(expr)))


def _canon(expr: sp.Expr) -> sp.Expr:
    """The Fourier form: by the polynomial ring where expr is a trigonometric polynomial
    (derive/mechanics/trigpoly.py, the same result faster), else by expansion in the z."""
    from derive.mechanics import trigpoly

    try:
        return trigpoly.fourier_normal_form(expr, _coefficient)
    except trigpoly.NotTrigPolynomial:
        return _canon_by_expansion(expr)


def _canon_by_expansion(expr: sp.Expr) -> sp.Expr:
    expr = expr.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    angles = _angle_symbols(expr)
    table: dict = {}
    body = sp.expand(_opaque(expr, set(angles), table))
    zs = [sp.Dummy(f"z_{a.name}") for a in angles]

    def power(n):
        return sp.Mul(*(z**k for z, k in zip(zs, n, strict=True)))

    def trig(f):
        n, rest = _split_arg(f.args[0], angles)
        e = power(n) * (sp.cos(rest) + IMAG * sp.sin(rest)) if rest != 0 else power(n)
        inv = 1 / e
        return (e + inv) / 2 if isinstance(f, sp.cos) else (e - inv) / (2 * IMAG)

    lin = body.replace(lambda x: isinstance(x, (sp.sin, sp.cos)) and
                       bool(x.args[0].free_symbols & set(angles)), trig)
    lin = sp.expand(lin)
    if any(z in a.free_symbols for a in lin.atoms(sp.Function, sp.Pow)
           if not (a.is_Pow and a.base in zs) for z in zs):
        raise _NotPlanar(expr)
    terms: dict[tuple[int, ...], sp.Expr] = {}
    for term in sp.Add.make_args(lin):
        powers = term.as_powers_dict()
        n = tuple(int(powers.get(z, 0)) for z in zs)
        coeff = term / power(n)
        terms[n] = terms.get(n, 0) + coeff
    out = []
    done = set()
    for n in sorted(terms, key=lambda n: (sum(map(abs, n)), n)):
        if n in done:
            continue
        neg = tuple(-k for k in n)
        done |= {n, neg}
        c = sp.expand(terms[n])
        if not any(n):
            out.append(_coefficient(c))
            continue
        d = sp.expand(terms.get(neg, 0))
        if next(k for k in n if k) < 0:
            n, c, d = neg, d, c
        # c z^n + d z^-n = (c + d) cos(n.q) + i (c - d) sin(n.q)
        a = _coefficient(c + d)
        b = _coefficient(IMAG * (c - d))
        arg = sum(k * s for k, s in zip(n, angles, strict=True))
        out += [a * sp.cos(arg), b * sp.sin(arg)]
    result = sp.Add(*out)
    if result.has(IMAG):
        raise _NotPlanar(expr)
    return result.xreplace({ph: key for key, ph in table.items()})


def quadratic_form(rows: sp.Matrix, speeds: list[sp.Symbol]) -> sp.Matrix:
    """Each entry, a quadratic form in the speeds, rebuilt from the canonical forms of its
    coefficients of the speed products s_j s_k (collecting by speed products keeps V, V' and
    T compact). The coefficients are second derivatives (the entries are homogeneous
    quadratics), which avoids expanding the whole entry."""
    out = sp.zeros(rows.rows, 1)
    for i, e in enumerate(rows):
        terms = []
        for j, k in itertools.combinations_with_replacement(range(len(speeds)), 2):
            coeff = sp.diff(e, speeds[j], speeds[k])
            if j == k:
                coeff = coeff / 2
            coeff = canon(coeff)
            if coeff != 0:
                terms.append(coeff * speeds[j] * speeds[k])
        out[i] = sp.factor_terms(sp.Add(*terms))
    return out
