"""Velocity constraints A(q) q' = 0 and the null-space basis S(q) with q' = S(q) eta.

Paper 000 eq. (4)-(7), paper 001 eq. (16), (20)-(21). The rows of A are, in order: the
model's hand-written constraints, the rolling rows of its wheels (derive/mechanics/wheels.py;
a row that the earlier ones already span is dropped: two wheels on one axle repeat the
platform's lateral row) and the velocity rows df/dq of its configuration constraints
(derive/mechanics/holonomic.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.errors import ModelError
from derive.mechanics import checks, holonomic, wheels
from derive.mechanics.planar import canon
from derive.spec import Model


def constraint_matrix(model: Model) -> sp.Matrix:
    """A(q), shape (k, n): the coefficients of q' in the constraints, which must be linear.

    A constraint is linear in the velocities when its second derivatives in q' vanish and it has
    no part free of q' (a_i(q) q' = 0, not a_i(q) q' + b_i(q) = 0).
    """
    qd = list(model.qd)
    rows = []
    for i, expr in enumerate(model.constraints):
        expr = sp.sympify(expr)
        grad = [sp.diff(expr, v) for v in qd]
        if any(canon(sp.diff(g, v)) != 0 for g in grad for v in qd):
            raise ModelError(model.name, f"constraint {i}",
                             f"not linear in the velocities: {expr}")
        rest = canon(expr - sum(g * v for g, v in zip(grad, qd, strict=True)))
        if rest != 0:
            raise ModelError(model.name, f"constraint {i}",
                             f"has a velocity-free term {rest}; constraints must read A(q) q' = 0")
        rows.append(grad)
    A = sp.Matrix(rows) if rows else sp.zeros(0, len(qd))
    rank = checks.rank_everywhere(model, A) if A.rows else 0
    if rank < A.rows:
        raise ModelError(model.name, "constraints",
                         f"rank deficient: {A.rows} constraints but A(q) has rank {rank} (one "
                         "is a combination of the others); remove the redundant one")
    return A


@dataclass(frozen=True)
class Constraints:
    """All rows of A and what they come from."""

    A: sp.Matrix  # (k, n): hand-written rows, kept wheel rows, configuration rows
    labels: tuple[str, ...]  # one per row of A
    dropped: tuple[str, ...]  # wheel rows spanned by the earlier ones
    f: sp.Matrix  # (h,) configuration constraints f(q) = 0
    F: sp.Matrix  # (h, n) df/dq
    dependent: tuple[int, ...]  # indices of the dependent coordinates
    q_reference: tuple[float, ...]  # the reference configuration with f(q) = 0 solved


def all_constraints(model: Model) -> Constraints:
    """A(q) from every source (module docstring), checked: a configuration constraint that
    the others already imply is an error naming it, as is a dependent coordinate it does not
    determine and a constraint without a solution near the reference configuration."""
    A = constraint_matrix(model)
    if not model.wheels and not model.holonomic and not model.dependent:
        n = len(model.q)
        return Constraints(A, tuple(f"constraint {i}" for i in range(A.rows)), (),
                           sp.zeros(0, 1), sp.zeros(0, n), (),
                           tuple(checks.reference_point(model)[s] for s in model.q))
    wheels.check_wheels(model)
    labels = [f"constraint {i}" for i in range(A.rows)]
    dropped = []
    rank = A.rows
    for w in model.wheels:
        for side, row in zip(("longitudinal", "lateral"), wheels.wheel_rows(model, w).tolist(),
                             strict=True):
            trial = sp.Matrix.vstack(A, sp.Matrix([row]))
            if checks.rank_everywhere(model, trial) > rank:
                A, rank = trial, rank + 1
                labels.append(f"wheel {w.name!r} {side}")
            else:
                dropped.append(f"wheel {w.name!r} {side}")
    f, flabels = holonomic.configuration_constraints(model)
    F = model.jacobian(f).applyfunc(canon) if f.rows else sp.zeros(0, len(model.q))
    for i in range(F.rows):
        trial = sp.Matrix.vstack(A, F[i, :])
        if checks.rank_everywhere(model, trial) <= rank:
            raise ModelError(model.name, flabels[i], "not independent of the other "
                             "constraints (its velocity row df/dq is a combination of theirs); "
                             "remove it")
        A, rank = trial, rank + 1
        labels.append(flabels[i])
    dep = holonomic.dependent_indices(model, f, flabels)
    q_ref = holonomic.check_solvable(model, f, F, dep, flabels)
    return Constraints(A, tuple(labels), tuple(dropped), f, F, tuple(dep),
                       tuple(float(x) for x in q_ref))


def null_space(model: Model, A: sp.Matrix, dependent: tuple[int, ...] = ()) -> sp.Matrix:
    """S(q), shape (n, m): the model's choice if it gives one, else a computed basis of ker A.

    A computed basis has its entries simplified (trigsimp: r/cos psi - r sin^2 psi/cos psi
    is r cos psi) and then its columns multiplied by their remaining denominators (tan, cot,
    sec, csc written with sin and cos first), so it has no poles: ker A of [cos t, -sin t ...] gives
    [cos t, sin t], not [1/tan t, 1].
    """
    if model.null_space is not None:
        return sp.Matrix(model.null_space)
    n = len(model.q)
    if A.rows == 0:
        return sp.eye(n)  # nothing constrains the robot: eta = q'
    # dependent coordinates first, so that they are pivots and the speeds are the others'
    order = [*dependent, *(i for i in range(n) if i not in dependent)]
    basis = [sp.Matrix([col[order.index(i)] for i in range(n)])
             for col in A[:, order].nullspace(simplify=canon if model.wheels or dependent
                                               else True)]
    if len(basis) != len(model.speeds):
        raise ModelError(model.name, "null space S",
                         f"ker A has dimension {len(basis)} but {len(model.speeds)} speeds are "
                         "declared")
    cols = []
    for col in basis:
        col = col.applyfunc(lambda e: sp.together(checks.as_sin_cos(
            sp.trigsimp(checks.as_sin_cos(e)))))
        den = sp.lcm([sp.fraction(e)[1] for e in col])
        cols.append(col.applyfunc(lambda e, den=den: sp.simplify(sp.cancel(e * den))))
    return sp.Matrix.hstack(*cols)


def check_null_space(model: Model, A: sp.Matrix, S: sp.Matrix) -> sp.Expr:
    """Prove A S = 0 and rank S = m symbolically; return det(S^T S) (nonzero: full rank).

    Raises ModelError naming S when A S does not simplify to zero or det(S^T S) is identically
    zero.
    """
    n, m = len(model.coordinates), len(model.speeds)
    if S.shape != (n, m):
        raise ModelError(model.name, "null space S", f"shape {S.shape}, expected {(n, m)}")
    for e in S:
        poles = checks.state_poles(model, e)
        if poles:
            where = " or ".join(f"{sp.sstr(f)} = 0" for f in poles)
            raise ModelError(model.name, "null space S",
                             f"entry {sp.sstr(e)} has a pole where {where}; give a basis "
                             "without it (multiply that column by the denominator)")
    residual = (A * S).applyfunc(canon)
    if residual != sp.zeros(*residual.shape):
        raise ModelError(model.name, "null space S",
                         f"not in the null space of A: A S = {residual.tolist()}")
    if checks.rank_everywhere(model, S) < m:
        raise ModelError(model.name, "null space S", "rank deficient: det(S^T S) = 0")
    gram_det = sp.factor(canon((S.T * S).applyfunc(canon).det(method="berkowitz")))
    if gram_det == 0:
        raise ModelError(model.name, "null space S", "rank deficient: det(S^T S) = 0")
    return gram_det
