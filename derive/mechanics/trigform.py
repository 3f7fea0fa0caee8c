"""The product trigonometric form, for spatial models whose rotation chains would make the
Fourier form of derive/mechanics/planar.py explode, the choice between the two, and the
mixed form between them that :func:`compact` also weighs.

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
cos(q2 + q3) as cos q2 cos q3 - sin q2 sin q3. Between them is the mixed form
(:func:`mixed_form`): the Fourier form with pairs of its terms folded by the sum-to-product
identities, sin(x + y) + sin(x - y) = 2 sin x cos y and its three siblings, which keeps
the sums of angles the Fourier form has merged (spatial_mm's M: -m2 lc2 sin(phi + th1)
cos(th2 + th3), 8 operations, where the Fourier form has 15 and the product form more). So
the results of a spatial model in the Fourier form are finally written entry by entry (for
V, V' coefficient by coefficient of the speed products) in whichever of the three forms
counts fewer operations (:func:`compact`); all are exact, and every check (A S = 0, ranks,
zero entries) has run before.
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


def _angle(arg: sp.Expr) -> dict[sp.Symbol, int] | None:
    """The integer coefficients of an argument that is a whole combination of angle symbols
    (a1 + 2 a2 - a3), else None."""
    d = arg.as_coefficients_dict()
    if all(k.is_Symbol and v.is_Integer for k, v in d.items()):
        return {k: int(v) for k, v in d.items()}
    return None


def _half(u: dict[sp.Symbol, int], v: dict[sp.Symbol, int], sign: int) -> sp.Expr | None:
    """(u + sign v)/2 as an expression, or None if a coefficient is odd (a half angle)."""
    out = []
    for k in sorted(u.keys() | v.keys(), key=sp.default_sort_key):
        n = u.get(k, 0) + sign * v.get(k, 0)
        if n % 2:
            return None
        out.append(n // 2 * k)
    return sp.Add(*out)


def _sum_to_product(f: type, sign: int, x: sp.Expr, y: sp.Expr) -> sp.Expr:
    """f(x + y) + sign f(x - y), halved: sin x cos y, cos x sin y, cos x cos y, -sin x sin y."""
    if f is sp.sin:
        return sp.sin(x) * sp.cos(y) if sign > 0 else sp.cos(x) * sp.sin(y)
    return sp.cos(x) * sp.cos(y) if sign > 0 else -sp.sin(x) * sp.sin(y)


def mixed_form(expr: sp.Expr) -> sp.Expr:
    """The Fourier form ``expr`` with pairs of terms folded by sum-to-product (module
    docstring). With x = (u + v)/2 and y = (u - v)/2 both whole combinations of the angles
    (never a half angle):

        c sin u + c sin v = 2c sin x cos y,    c sin u - c sin v = 2c cos x sin y,
        c cos u + c cos v = 2c cos x cos y,    c cos u - c cos v = -2c sin x sin y.

    Each sine or cosine, in SymPy's sort order (so the result is deterministic), takes the
    first partner that qualifies; the rest stay as they are. ``expr`` itself if no pair
    qualifies."""
    coeffs: dict[sp.Expr, sp.Expr] = {}
    rest = []
    todo = list(sp.Add.make_args(expr))
    while todo:
        term = todo.pop()
        c, f = term.as_independent(sp.sin, sp.cos, as_Add=False)
        if isinstance(f, sp.sin | sp.cos):
            coeffs[f] = coeffs.get(f, sp.S.Zero) + c
        elif f.has(sp.sin, sp.cos) and (parts := sp.Add.make_args(sp.expand(term)))[1:]:
            todo += parts  # a nested sum: its terms
        else:
            rest.append(term)
    atoms = sorted(coeffs, key=sp.default_sort_key)
    angles = {a: _angle(a.args[0]) for a in atoms}
    expanded: dict[sp.Expr, sp.Expr] = {}

    def coeff(a: sp.Expr) -> sp.Expr:  # expanded, so that equal coefficients are identical
        if a not in expanded:
            expanded[a] = sp.expand(coeffs[a])
        return expanded[a]

    used: set[sp.Expr] = set()
    out = []
    for i, a in enumerate(atoms):
        if a in used:
            continue
        for b in atoms[i + 1:]:
            if b in used or b.func is not a.func or angles[a] is None or angles[b] is None:
                continue
            x, y = _half(angles[a], angles[b], 1), _half(angles[a], angles[b], -1)
            if x is None or y is None:
                continue
            sign = 1 if coeff(a) == coeff(b) else -1 if coeff(a) == sp.expand(-coeffs[b]) else 0
            if sign:
                out.append(sp.factor_terms(2 * coeffs[a] * _sum_to_product(a.func, sign, x, y)))
                used |= {a, b}
                break
        else:
            out.append(coeffs[a] * a)
    return sp.Add(*out, *rest) if used else expr


def compact(expr: sp.Expr) -> sp.Expr:
    """The Fourier, the mixed or the product form of an expression in the Fourier form,
    whichever counts fewest operations (module docstring); ties keep the first in that
    order."""
    if not any(len(f.args[0].free_symbols) > 1 for f in expr.atoms(sp.sin, sp.cos)):
        return expr  # no argument combines angles: the Fourier form has no product to undo
    best, ops = expr, sp.count_ops(expr)
    for form in (mixed_form, product_form):
        other = form(expr)
        if (n := sp.count_ops(other)) < ops:
            best, ops = other, n
    return best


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
