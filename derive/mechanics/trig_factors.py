"""Sine and cosine factors of a trigonometric polynomial, which sympy.factor_list cannot see.

In the canonical form (derive/mechanics/planar.py) a product such as the det J of a
yaw-pitch-pitch arm, 2 sin(th3) (l1 cos th2 + l2 cos(th2 + th3)), reads
-l1 sin(th2 - th3) + l1 sin(th2 + th3) - l2 sin(th2) + l2 sin(th2 + 2 th3): to factor_list,
whose generators are the sines and cosines of the combined angles, it is irreducible, and
the two singular sets (arm stretched, tip over the shoulder axis) would print as one.

For an angle a, every trigonometric polynomial is uniquely f = P(sin a) + cos a Q(sin a)
(reduced with cos^2 a = 1 - sin^2 a). sin a divides f exactly when f vanishes at a = 0 and
a = pi, i.e. P(0) = Q(0) = 0, and then f / sin a = P(s)/s + cos a Q(s)/s. Likewise cos a
divides f = P(cos a) + sin a Q(cos a) exactly when f vanishes at a = +-pi/2.
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.planar import canon

_ZEROS = {sp.sin: (sp.Integer(0), sp.pi), sp.cos: (sp.pi / 2, -sp.pi / 2)}


def _polynomial(f: sp.Expr) -> bool:
    """f is a polynomial in sines and cosines (no radicals, no other functions)."""
    return (all(isinstance(g, sp.sin | sp.cos) for g in f.atoms(sp.Function))
            and all(p.exp.is_Integer and p.exp > 0 for p in f.atoms(sp.Pow)))


def _quotient(f: sp.Expr, a: sp.Symbol, fn) -> sp.Expr | None:
    """f / fn(a) in canonical form when fn(a) divides f, else None."""
    if any(canon(f.subs(a, z)) != 0 for z in _ZEROS[fn]):
        return None
    s, c = sp.Dummy("s"), sp.Dummy("c")
    e = sp.expand(sp.expand_trig(f)).subs({sp.sin(a): s, sp.cos(a): c})
    if e.has(a):
        return None
    divisor, other = (s, c) if fn is sp.sin else (c, s)
    # reduce other^2 = 1 - divisor^2, then e = P(divisor) + other Q(divisor)
    e = sp.expand(sp.Poly(e, other).as_expr().replace(
        lambda x: x.is_Pow and x.base == other,
        lambda x: other ** (x.exp % 2) * (1 - divisor**2) ** (x.exp // 2)))
    P, Q = e.coeff(other, 0), e.coeff(other, 1)
    P0, Q0 = P.subs(divisor, 0), Q.subs(divisor, 0)
    q = sp.expand((P - P0) / divisor) + other * sp.expand((Q - Q0) / divisor)
    return canon(q.subs({s: sp.sin(a), c: sp.cos(a)}))


def _split(f: sp.Expr) -> tuple[sp.Expr, list[sp.Expr]]:
    """(c, pieces) with f = c * prod(pieces) exactly: the factors sin(a), cos(a) of f (one
    per multiplicity, a the angles of f in sorted order) and what remains; (1, [f]) when f
    has none or is one."""
    if not f.has(sp.sin, sp.cos) or not _polynomial(f):
        return sp.Integer(1), [f]
    angles = sorted({s for g in f.atoms(sp.sin, sp.cos) for s in g.args[0].free_symbols},
                    key=sp.default_sort_key)
    found, rest = [], f
    for a in angles:
        for fn in (sp.sin, sp.cos):
            while rest.has(a):
                q = _quotient(rest, a, fn)
                if q is None:
                    break
                found.append(fn(a))
                rest = q
    if not found or (len(found) == 1 and not rest.free_symbols):
        return sp.Integer(1), [f]
    if not rest.free_symbols:
        return rest, found
    coeff, pieces = sp.factor_list(rest)
    return coeff, found + [g**k for g, k in pieces]


def split(f: sp.Expr) -> list[sp.Expr]:
    """The factors of f: its sine and cosine factors and what remains, factored (module
    docstring); [f] itself when it has none or is one."""
    pieces = _split(f)[1]
    if pieces == [f]:
        return pieces
    return [p.base if p.is_Pow and p.exp.is_Integer else p for p in pieces]


def factored(expr: sp.Expr) -> sp.Expr:
    """expr (a factored det Phi) with the sine and cosine factors of its numerator's factors
    written out, so that it prints as the product of its singular sets; expr itself when
    there are none."""
    num, den = sp.fraction(expr)
    coeff, factors = sp.factor_list(num)
    out, changed = coeff, False
    for f, k in factors:
        c, pieces = _split(f)
        changed |= pieces != [f]
        out *= (c * sp.Mul(*pieces)) ** k
    return out / den if changed else expr
