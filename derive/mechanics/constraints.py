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


def dependent_speeds(model: Model, A: sp.Matrix, dependent: tuple[int, ...] = ()
                     ) -> list[int]:
    """The coordinates whose rates the constraints determine, A = [A_d A_i] with A_d
    invertible (KanesMethod's partition): the dependent coordinates first, then the others
    in declaration order, each kept when it raises the generic rank of the chosen columns
    (numerically at random points: the pivots rref would take, without deciding any
    symbolic pivot)."""
    import numpy as np

    order = [*dependent, *(i for i in range(len(model.q)) if i not in dependent)]
    values = checks.values_at(model, A, checks.probe_points(model))
    chosen: list[int] = []
    for i in order:
        if len(chosen) == A.rows:
            break
        cols = [*chosen, i]
        if max(np.linalg.matrix_rank(v[:, cols] / max(np.abs(v).max(), 1e-300), tol=1e-10)
               for v in values) > len(chosen):
            chosen.append(i)
    return chosen


def null_space(model: Model, A: sp.Matrix, dependent: tuple[int, ...] = ()) -> sp.Matrix:
    """S(q), shape (n, m): the model's choice if it gives one, else computed from the
    partition A = [A_d A_i] (:func:`dependent_speeds`): A_d q'_d = -A_i q'_i, so the column
    of S for the independent rate j is e_j on the independent rows and the solution of
    A_d x = -A_i[:, j] on the dependent ones.

    Each column is then simplified (trigsimp: r/cos psi - r sin^2 psi/cos psi is
    r cos psi) and multiplied by its remaining denominators (tan, cot, sec, csc written with
    sin and cos first), so it has no poles: ker A of [cos t, -sin t ...] gives
    [cos t, sin t], not [1/tan t, 1].
    """
    if model.null_space is not None:
        return sp.Matrix(model.null_space)
    n = len(model.q)
    if A.rows == 0:
        return sp.eye(n)  # nothing constrains the robot: eta = q'
    dep, ind, cost = _partition(model, A, dependent)
    if cost > NAMED_SOLVE_TERMS:  # a tree model's S is a named solve (named_null_space)
        names = ", ".join(model.coordinates[i].name for i in dep)
        raise ModelError(model.name, "null space S",
                         f"A_d (the columns of {names}) would expand to about {cost} terms "
                         f"inverted (budget {NAMED_SOLVE_TERMS}); declare the bodies as a "
                         "kinematic tree (Model.tree, docs/adding-a-robot.md), whose S the "
                         "engine keeps as a named solve, or give null_space")
    simplify = canon if model.wheels or dependent else sp.simplify
    solved = _solve(model, A[:, dep], -A[:, ind], simplify)
    cols = []
    for j in range(len(ind)):
        col = sp.zeros(n, 1)
        col[ind[j]] = 1
        for row, d in enumerate(dep):
            col[d] = solved[row, j]
        col = col.applyfunc(lambda e: sp.together(checks.as_sin_cos(
            sp.trigsimp(checks.as_sin_cos(e)))))
        den = sp.lcm([sp.fraction(e)[1] for e in col])
        cols.append(col.applyfunc(lambda e, den=den: sp.simplify(sp.cancel(e * den))))
    return sp.Matrix.hstack(*cols)


def _partition(model: Model, A: sp.Matrix, dependent: tuple[int, ...]
               ) -> tuple[list[int], list[int], int]:
    """(dependent rates, independent rates, the terms det A_d would expand to) of the
    partition A = [A_d A_i] (:func:`dependent_speeds`); a ModelError when the independent
    rates are not as many as the declared speeds."""
    dep = dependent_speeds(model, A, dependent)
    ind = [i for i in range(len(model.q)) if i not in dep]
    if len(ind) != len(model.speeds):
        raise ModelError(model.name, "null space S",
                         f"ker A has dimension {len(ind)} but {len(model.speeds)} speeds are "
                         "declared")
    return dep, ind, checks.determinant_terms(model, A[:, dep])


@dataclass(frozen=True)
class NamedNullSpace:
    """S(q) and S'(q) eta with the dependent rows in named definitions (a tree model whose
    A_d is too large to invert in print, :func:`named_null_space`)."""

    A: sp.Matrix  # (k, n): A with its entries' common subexpressions named
    S: sp.Matrix  # (n, m): e_j on the independent rows, a named value on the dependent ones
    rate: sp.Matrix  # (n,) S' eta at eta' = 0: zero on the independent rows
    definitions: tuple[tuple[sp.Symbol, sp.Expr], ...]  # (symbol, value), in order


#: A_d whose determinant would expand to more terms than this (checks.determinant_terms) is
#: not inverted in print: a tree model's S is then :func:`named_null_space`
NAMED_SOLVE_TERMS = 4000


def named_null_space(model: Model, A: sp.Matrix, dependent: tuple[int, ...] = ()
                     ) -> NamedNullSpace | None:
    """S of a tree model as KanesMethod keeps it, a linear solve, when A_d's determinant
    would expand beyond NAMED_SOLVE_TERMS (else None: :func:`null_space` prints S). With the
    partition A = [A_d A_i] of :func:`dependent_speeds` and Cramer's rule in named cofactors,

        A_d^-1 = C^T / D,  C_ij = (-1)^(i+j) det A_d[without row i, column j],  D = det A_d,
        S_d = -C^T A_i / D,   (S' eta)_d = -C^T w / D,  w = (d(A v)/dq)|_{v = q'} q',

    (A q' = 0 along the motion: A_d q''_d + A_i q''_i + w = 0, q''_i = eta' = 0.) Every minor
    is a sum over its first column of named entries times smaller minors, each minor named
    once (2^k minors for a k x k A_d, not the k! terms of its expansion); the pole of S is
    where D = 0, where the partition itself is singular."""
    from derive.mechanics.tree.named import Definitions, rates, shared

    n = len(model.q)
    if model.null_space is not None or A.rows == 0:
        return None
    dep, ind, cost = _partition(model, A, dependent)
    if cost <= NAMED_SOLVE_TERMS:
        return None
    named = Definitions("_ns")
    An = sp.Matrix(A.rows, n, shared(named, list(model.expand_abbreviations(A))))
    Ad, Ai = An[:, dep], An[:, ind]
    k = len(dep)
    minors: dict[tuple, sp.Expr] = {}

    def minor(rows: tuple[int, ...], cols: tuple[int, ...]) -> sp.Expr:
        if not rows:
            return sp.S.One
        if (rows, cols) not in minors:
            total = sp.Add(*((-1) ** pos * Ad[r, cols[0]] * minor((*rows[:pos], *rows[pos + 1:]),
                                                                   cols[1:])
                             for pos, r in enumerate(rows) if Ad[r, cols[0]] != 0))
            minors[(rows, cols)] = named(sp.Matrix([total]))[0]
        return minors[(rows, cols)]

    everything = tuple(range(k))
    D = minor(everything, everything)
    if D == 0:
        raise ModelError(model.name, "null space S", "the partition's A_d is singular")
    C = sp.Matrix(k, k, lambda i, j: (-1) ** (i + j) * minor(
        tuple(r for r in everything if r != i), tuple(c for c in everything if c != j)))
    inverse_det = named(sp.Matrix([1 / D]))[0]
    Sd = named(-(C.T * Ai) * inverse_det)
    S = sp.zeros(n, len(ind))
    for j, i in enumerate(ind):
        S[i, j] = 1
    for r, d in enumerate(dep):
        S[d, :] = Sd[r, :]
    qdot = named(S * model.eta)
    A_rate = sp.Matrix(A.rows, n, rates(named, list(An), model.q, qdot))
    w = named(A_rate * qdot)
    rate = sp.zeros(n, 1)
    rate_d = named(-(C.T * w) * inverse_det)
    for r, d in enumerate(dep):
        rate[d] = rate_d[r]
    return NamedNullSpace(An, S, rate, tuple(named.items))


def _solve(model: Model, Ad: sp.Matrix, B: sp.Matrix, simplify) -> sp.Matrix:
    """X with Ad X = B by Gauss-Jordan elimination on [Ad B] (Ad invertible generically by
    :func:`dependent_speeds`): each pivot is an entry that is nonzero at a random point,
    never decided symbolically, and each entry is simplified after its step so that it
    stays compact."""
    M = sp.Matrix.hstack(Ad, B)
    k = Ad.rows
    probe = checks.probe_points(model, 1)[0]
    for c in range(k):
        # the shortest entry of the column that is nonzero at a random point (never zero
        # identically: the remaining block stays invertible generically)
        live = [r for r in range(c, k) if M[r, c] != 0 and abs(complex(
            model.expand_abbreviations(M[r, c]).xreplace(probe).evalf(30))) > 1e-20]
        r = min(live, key=lambda r: sp.count_ops(M[r, c]))
        if r != c:
            M.row_swap(c, r)
        pivot = M[c, c]
        M[c, :] = (M[c, :] / pivot).applyfunc(simplify)
        for r in range(k):
            if r != c and M[r, c] != 0:
                M[r, :] = (M[r, :] - M[r, c] * M[c, :]).applyfunc(simplify)
    return M[:, k:]


def check_named_null_space(model: Model, ns: NamedNullSpace, proofs: list) -> sp.Expr:
    """Prove A S = 0 for a :func:`named_null_space` by evaluation through its definitions
    (checks.DIGITS digits, tree/named.py ``numeric``, at checks.EVALUATION_POINTS random
    points: the construction solves it, the evaluation checks the solve) and rank S = m by
    its identity rows; return det(S^T S) unevaluated (S^T S = 1 + S_d^T S_d >= 1)."""
    from derive.mechanics.tree.named import numeric

    m = len(model.speeds)
    args = [*model.q, *model.p]
    AS, k = ns.A * ns.S, ns.A.rows * m  # A's entries as named (shared subexpressions once)
    f = numeric(ns.definitions, [*AS, *ns.A, *ns.S], args, digits=checks.DIGITS)
    for pt in checks.exact_points(model, checks.EVALUATION_POINTS):
        values = f(*(pt[s][0] for s in args))
        scale = max([1.0, *(abs(v) for v in values[k:])])
        if max(abs(v) for v in values[:k]) > scale * 10.0 ** (15 - checks.DIGITS):
            raise ModelError(model.name, "null space S", "not in the null space of A: A S "
                             "is not zero at a random point (the partition's solve failed)")
    proofs.append(checks.proof("A S = 0", r"A S = 0", "evaluation", checks.EVALUATION_POINTS,
                               f"{checks.DIGITS}-digit evaluation through the named solve "
                               f"S_d = -A_d^-1 A_i at {checks.EVALUATION_POINTS} random points"))
    proofs.append(checks.proof("rank S = m", r"\operatorname{rank} S = m", "symbolic", 0,
                               f"the {m} independent rows of S are the identity"))
    return sp.Determinant(sp.ImmutableMatrix(ns.S.T * ns.S))


def check_null_space(model: Model, A: sp.Matrix, S: sp.Matrix, proofs: list | None = None,
                     budget: int | None = None) -> sp.Expr:
    """Prove A S = 0 and rank S = m; return det(S^T S) (nonzero: full rank).

    Each identity is proven symbolically (canonical expansion) when its expansion stays
    within ``budget`` terms (default checks.EXPANSION_BUDGET; :func:`checks.product_terms`),
    else by exact evaluation at random rational points (checks.vanishes_by_evaluation; the
    rank by the exact rank at a rational point, and det(S^T S) is then kept as the
    unevaluated determinant). ``proofs``, if given, receives one record per identity
    (checks.proof: which, how, at how many points). Raises ModelError naming S when A S is
    not zero or S is rank deficient.
    """
    budget = checks.EXPANSION_BUDGET if budget is None else budget
    n, m = len(model.coordinates), len(model.speeds)
    record = proofs.append if proofs is not None else (lambda _: None)
    if S.shape != (n, m):
        raise ModelError(model.name, "null space S", f"shape {S.shape}, expected {(n, m)}")
    if m != n - A.rows:  # q' = S eta must be every motion A q' = 0 allows, no fewer
        raise ModelError(model.name, "null space S",
                         f"{m} columns, but {n} coordinates less {A.rows} independent "
                         f"constraint row(s) leave {n - A.rows} free rates; give S with "
                         f"{n - A.rows} columns (and as many speeds) or declare the missing "
                         "constraints")
    for e in S:
        poles = checks.state_poles(model, e)
        if poles:
            where = " or ".join(f"{sp.sstr(f)} = 0" for f in poles)
            raise ModelError(model.name, "null space S",
                             f"entry {sp.sstr(e)} has a pole where {where}; give a basis "
                             "without it (multiply that column by the denominator)")
    if A.rows and checks.product_terms(A, S) <= budget:
        residual = (A * S).applyfunc(canon)
        if residual != sp.zeros(*residual.shape):
            raise ModelError(model.name, "null space S",
                             f"not in the null space of A: A S = {residual.tolist()}")
        record(checks.proof("A S = 0", r"A S = 0", "symbolic", 0,
                            "every entry expanded to its canonical form"))
    elif A.rows:
        ok, how = checks.vanishes_by_evaluation(model, A * S, sp.Matrix.hstack(A.T, S))
        if not ok:
            raise ModelError(model.name, "null space S", "not in the null space of A: A S "
                             "is not zero at a random point")
        record(checks.proof("A S = 0", r"A S = 0", "evaluation", checks.EVALUATION_POINTS,
                            f"{how} (expansion would reach {checks.product_terms(A, S)} "
                            f"terms, budget {budget})"))
    if checks.rank_everywhere(model, S) < m:
        raise ModelError(model.name, "null space S", "rank deficient: det(S^T S) = 0")
    gram = S.T * S
    cost = checks.product_terms(S.T, S)
    if cost <= budget:
        gram = gram.applyfunc(canon)
        cost = checks.determinant_terms(model, gram)
    if cost <= budget:
        gram_det = sp.factor(canon(gram.det(method="berkowitz")))
        if gram_det == 0:
            raise ModelError(model.name, "null space S", "rank deficient: det(S^T S) = 0")
        record(checks.proof("rank S = m", r"\operatorname{rank} S = m", "symbolic", 0,
                            "det(S^T S) expanded and factored: not identically zero"))
        return gram_det
    ok, how = checks.full_rank_by_evaluation(model, S)
    if not ok:
        raise ModelError(model.name, "null space S", "rank deficient: det(S^T S) = 0")
    record(checks.proof("rank S = m", r"\operatorname{rank} S = m", "evaluation", 1,
                        f"{how}: a nonzero m x m minor, so det(S^T S) is not identically "
                        "zero (det(S^T S) kept unexpanded)"))
    return sp.Determinant(sp.ImmutableMatrix(gram))
