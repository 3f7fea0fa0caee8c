"""Wheels rolling without slipping on the ground plane z = 0: their rows of A(q).

A wheel (derive/spec.py, Wheel) has centre c(q), spin-axis direction a(q) (world frame, any
length), radius r and the world angular velocity Omega = R J_w q' of its body. The contact
point is the rim's lowest point P = c + r d, with d the unit downward direction in the wheel
plane,

    d = (a_z a - |a|^2 e_z) / (|a| h),   h = sqrt(a_x^2 + a_y^2)  (h = 0: a vertical axis).

Rolling without slipping: the wheel's material point at P is at rest,
    v_P = c' + Omega x (r d) = (J_c - r skew(d) R J_w) q' = 0,
read along the wheel (longitudinal, (a_y, -a_x, 0)) and across it (lateral, (a_x, a_y, 0)):
two rows of A per wheel. The vertical component is the rate of the contact height
    P_z = c_z - r h / |a|,
a configuration constraint P_z = 0 (derive/mechanics/holonomic.py) unless it holds
identically (a wheel that cannot lean, or one whose centre is written from its contact
point). The square roots |a| and h are taken on the side of their value at the reference
configuration (the wheel keeps the side of the upright it starts on).
"""

from __future__ import annotations

import functools

import sympy as sp

from derive.errors import ModelError
from derive.mechanics import checks
from derive.mechanics.planar import canon
from derive.mechanics.spatial import body_angular_jacobians, skew
from derive.spec import Model, Wheel

#: Terms of a square's canonical form above which it is not simplified in search of a
#: perfect square (trigsimp and factor grow with it): its root stays sqrt(square).
ROOT_BUDGET = 200


def _root(model: Model, square: sp.Expr) -> sp.Expr:
    """sqrt of a sum of squares (products of sines and cosines, simplified with trigsimp,
    which writes sin^2 psi cos^2 theta + cos^2 psi cos^2 theta as cos^2 theta; the canonical
    Fourier form would hide the square), with |x| resolved to the sign x has at the
    reference configuration. A square of more than ROOT_BUDGET terms keeps its root
    unsimplified (a contact that needs a genuine square root, as a steered wheel's)."""
    square = canon(square)  # the Fourier form first: the heading cancels out of h^2
    if checks.terms(square) > ROOT_BUDGET:
        return sp.sqrt(square)
    if square.free_symbols & set(model.q):
        square = sp.trigsimp(square)
    root = sp.sqrt(sp.factor(square))
    ref = checks.reference_point(model)

    def unabs(x):
        return x if float(model.expand_abbreviations(x).xreplace(ref)) >= 0 else -x

    return root.replace(sp.Abs, unabs)


def _norms(model: Model, a: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """(|a|, h = |(a_x, a_y)|). When |a|^2 is a number (a column of a rotation matrix, or
    a multiple of one; decided by exact evaluation, checks.vanishes_by_evaluation, so the
    sum of squares is never expanded), h^2 = |a|^2 - a_z^2."""
    square = a.dot(a)
    q = set(model.q) | {sym for sym, _ in model.abbreviations}
    if square.free_symbols & q:
        ref = checks.reference_point(model)
        number = sp.nsimplify(float(model.expand_abbreviations(square).xreplace(ref)),
                              rational=True)
        if checks.vanishes_by_evaluation(model, sp.Matrix([square - number]))[0]:
            return sp.sqrt(number), _root(model, number - a[2] ** 2)
    return _root(model, square), _root(model, a[0] ** 2 + a[1] ** 2)


def wheel_geometry(model: Model, wheel: Wheel) -> tuple[sp.Matrix, sp.Expr, sp.Expr]:
    """(r d, |a|, h) of a wheel: the contact point's offset from the centre and the norms."""
    a = sp.Matrix([sp.sympify(e) for e in wheel.axis])
    r = sp.sympify(wheel.radius)
    norm, h = _norms(model, a)
    rd = (r * (a[2] * a - norm**2 * sp.Matrix([0, 0, 1])) / (norm * h)).applyfunc(canon)
    return rd, norm, h


def contact_height(model: Model, wheel: Wheel) -> sp.Expr:
    """P_z(q) = c_z - r h / |a|: zero when the wheel touches the ground."""
    _, norm, h = wheel_geometry(model, wheel)
    return canon(sp.sympify(wheel.centre[2]) - sp.sympify(wheel.radius) * h / norm)


def wheel_rows(model: Model, wheel: Wheel) -> sp.Matrix:
    """(2, n): the longitudinal and lateral rows of the contact point's velocity (module
    docstring) times |a| h (so that d's denominator never appears), each divided by the
    common factor of its entries."""
    body = next(b for b in model.bodies if b.name == wheel.body)
    a = sp.Matrix([sp.sympify(e) for e in wheel.axis])
    r = sp.sympify(wheel.radius)
    _, norm, h = wheel_geometry(model, wheel)
    rd_scaled = (r * (a[2] * a - norm**2 * sp.Matrix([0, 0, 1]))).applyfunc(canon)
    Jc = model.jacobian(sp.Matrix([sp.sympify(e) for e in wheel.centre]))
    Jp = canon(norm * h) * Jc - skew(rd_scaled) * body_angular_jacobians(model, body)[1]
    rows = []
    for e in (sp.Matrix([[a[1], -a[0], 0]]), sp.Matrix([[a[0], a[1], 0]])):
        row = (e * Jp).applyfunc(canon)
        den = sp.lcm([sp.fraction(sp.together(x))[1] for x in row])
        if den.free_symbols & set(model.q):
            row = row.applyfunc(lambda x, den=den: canon(sp.cancel(sp.together(x * den))))
        rows.append(_without_common_factor(model, row))
    return sp.Matrix.vstack(*rows)


def _without_common_factor(model: Model, row: sp.Matrix) -> sp.Matrix:
    """The row divided by the common factor of its entries that depends on q (2 cos psi cos
    theta, -2 r cos theta -> cos psi, -r): a factor such as cos(lean) only scales the row.
    A row of more than ROOT_BUDGET terms is kept as it is (factoring it would cost more
    than the factor saves)."""
    q = set(model.q)
    if sum(checks.terms(x) for x in row) > ROOT_BUDGET:  # factoring would grow with it
        return row
    prod = [sp.factor(sp.expand_trig(x)) for x in row]
    common = functools.reduce(sp.gcd, [x for x in prod if x != 0], sp.S.Zero)
    content, factors = sp.factor_list(common)
    scale = sp.Mul(*(f**k for f, k in factors if f.free_symbols & q))
    scale *= abs(content) if content.is_Rational and content != 0 else 1
    if scale == 1:
        return row
    return sp.Matrix([[canon(sp.cancel(x / scale)) for x in prod]])


def check_wheels(model: Model) -> None:
    """Each wheel names a spatial body with an orientation, and its axis is not vertical at
    the reference configuration."""
    names = [b.name for b in model.bodies]
    ref = checks.reference_point(model)
    for w in model.wheels:
        body = next((b for b in model.bodies if b.name == w.body), None)
        if body is None:
            raise ModelError(model.name, f"wheel {w.name!r} body",
                             f"{w.body!r} is not a body of the model ({', '.join(names)})")
        if body.rotation is None:
            raise ModelError(model.name, f"wheel {w.name!r} body",
                             f"body {w.body!r} has no orientation; a wheel's body needs one "
                             "(its angular velocity moves the contact point)")
        a = [float(model.expand_abbreviations(sp.sympify(e)).xreplace(ref)) for e in w.axis]
        norm = sum(x * x for x in a) ** 0.5
        if norm == 0 or (a[0] ** 2 + a[1] ** 2) ** 0.5 <= 1e-9 * norm:
            raise ModelError(model.name, f"wheel {w.name!r} axis",
                             f"the spin axis {tuple(a)} is vertical at the reference "
                             "configuration; a wheel rolling on the ground spins about a "
                             "horizontal (or leaning) axis")
