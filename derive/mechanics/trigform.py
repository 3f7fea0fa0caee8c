"""The product trigonometric form, for spatial models whose rotation chains would make the
Fourier form of derive/mechanics/planar.py explode, and the choice between the two.

Product form: sines and cosines of sums are expanded into products of sines and cosines of
single angles (expand_trig), the polynomial is expanded, and every sin(a)^k with k >= 2 is
rewritten with sin(a)^2 = 1 - cos(a)^2. Modulo sin^2 + cos^2 = 1 this is the unique normal
form with each sin(a) of degree at most one, so equal expressions get equal forms and zero
is recognized, as in the Fourier form; but a product of k factors stays one monomial where
the Fourier form has up to 2^(k-1) terms cos(+-a1 +- a2 ...).

Measured (bench/trig_form.py, `make bench`): for a chain of k rotations about alternating
axes, the body angular-velocity Jacobian after CSE has 17/8, 66/19, 202/39, 578/76
operations (Fourier/product) for k = 3..6, and J^T I J 43/25, 188/70, 777/217, 3331/507, at
20 s against 0.1 s of CPU for k = 6. Where consecutive factors turn about the same axis (a
planar arm, a base heading followed by a yaw joint) the Fourier form merges their angles and
is the more compact one. So the engine keeps the Fourier form while every chain has at most
3 factors once consecutive same-axis factors are merged (the rolling disc, a base with a
yaw-pitch-pitch arm), and switches the whole model to the product form beyond
(:func:`choose`); planar models always use the Fourier form.

Neither form is the more compact one everywhere: the Fourier form writes cos psi sin theta
(5 operations) as (sin(psi + theta) - sin(psi - theta))/2 (11), the product form writes
cos(q2 + q3) as cos q2 cos q3 - sin q2 sin q3. So the results of a spatial model in the
Fourier form are finally written entry by entry (for V, V' coefficient by coefficient of the
speed products) in whichever of the two forms counts fewer operations (:func:`compact`);
both are exact, and every check (A S = 0, ranks, zero entries) has run before.
"""

from __future__ import annotations

import sympy as sp

#: Merged chain factors up to which the Fourier form is kept (bench/trig_form.py).
FOURIER_FACTORS = 3


def merged_factors(chain) -> int:
    """Factors of a rotation chain once consecutive factors about the same axis merge."""
    count, last = 0, None
    for axis, _ in chain:
        if axis != last:
            count += 1
        last = axis
    return count


def choose(model) -> str:
    """"fourier" or "product" for a model (module docstring): the product form when a body's
    chain has more than FOURIER_FACTORS merged factors, or a rotation matrix turns by more
    than FOURIER_FACTORS angle symbols."""
    q = set(model.q) | {s for s, _ in model.abbreviations}
    for b in model.bodies:
        if b.orientation is None:
            continue
        if isinstance(b.orientation, tuple):
            n = merged_factors(b.orientation)
        else:
            n = len({s for f in b.rotation.atoms(sp.sin, sp.cos) for s in f.free_symbols} & q)
        if n > FOURIER_FACTORS:
            return "product"
    return "fourier"


def _reduce_sines(e: sp.Expr) -> sp.Expr:
    def rule(x):
        n = int(x.exp)
        return sp.sin(x.base.args[0]) ** (n % 2) * (1 - sp.cos(x.base.args[0]) ** 2) ** (n // 2)

    return e.replace(lambda x: x.is_Pow and isinstance(x.base, sp.sin) and x.exp.is_Integer
                     and x.exp >= 2, rule)


def product_form(expr: sp.Expr) -> sp.Expr:
    """The product normal form of expr (module docstring); a trigonometric denominator is
    kept as numerator over denominator, each in product form."""
    expr = sp.sympify(expr)
    if not expr.has(sp.sin, sp.cos, sp.tan):
        return sp.factor_terms(sp.expand(expr)) if expr.free_symbols else expr
    from derive.mechanics import trigpoly

    try:  # the same result by polynomial arithmetic, where expr is a polynomial
        return trigpoly.product_normal_form(expr)
    except trigpoly.NotTrigPolynomial:
        pass
    expr = expr.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    num, den = sp.fraction(sp.together(expr))
    if den.has(sp.sin, sp.cos):
        top = product_form(num)
        return 0 if top == 0 else top / product_form(den)
    e = sp.expand(_reduce_sines(sp.expand(sp.expand_trig(expr))))
    return sp.factor_terms(sp.expand(_reduce_sines(e)))


def compact(expr: sp.Expr) -> sp.Expr:
    """The Fourier or the product form of an expression in the Fourier form, whichever
    counts fewer operations (module docstring); ties keep the Fourier form."""
    if not any(len(f.args[0].free_symbols) > 1 for f in expr.atoms(sp.sin, sp.cos)):
        return expr  # no argument combines angles: the Fourier form has no product to undo
    other = product_form(expr)
    return other if sp.count_ops(other) < sp.count_ops(expr) else expr


def compact_quadratic(rows: sp.Matrix, speeds: list) -> sp.Matrix:
    """Entries that are quadratic forms in the speeds, compacted coefficient by coefficient
    of the speed products (the grouping the report prints)."""
    import itertools

    out = sp.zeros(rows.rows, 1)
    for i, e in enumerate(rows):
        terms = []
        for j, k in itertools.combinations_with_replacement(range(len(speeds)), 2):
            coeff = sp.diff(e, speeds[j], speeds[k]) / (2 if j == k else 1)
            if coeff != 0:
                terms.append(compact(coeff) * speeds[j] * speeds[k])
        out[i] = sp.factor_terms(sp.Add(*terms))
    return out
