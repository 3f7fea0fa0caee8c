"""Output analysis on the linearized system x' = [S(q) eta; u] (paper 000 eq. 13, 18-24, 37-38).

For an output y(q, eta; c) the Lie derivatives along f = [S eta; 0] and g = [0; I] are
    L_f h = (dh/dq) S eta,   L_g h = dh/deta.
The relative degree r is the first k with L_g L_f^(k-1) y != 0; then
    y^(r) = L_f^r y + (L_g L_f^(r-1) y) u,
and stacking the outputs gives y^(r) = drift + Phi u with the decoupling matrix Phi. For a task
output h(q) of relative degree 2, Phi is the task Jacobian J = (dh/dq) S and drift = J' eta
(paper 001 eq. 7, 13).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.errors import ModelError
from derive.mechanics import checks, trig_factors
from derive.mechanics.planar import canon
from derive.spec import Model, OutputFamily, symbols

MAX_RELATIVE_DEGREE = 3


@dataclass(frozen=True)
class SingularFactor:
    """One factor of det Phi and what makes it vanish.

    kind: "state" (vanishes on a set of states), "parameter" (vanishes for parameter values
    given by ``condition``), "never" (cannot vanish for admissible parameters) or "pole"
    (a denominator: Phi is undefined where it vanishes).
    """

    factor: sp.Expr
    kind: str
    condition: str


@dataclass(frozen=True)
class FamilyAnalysis:
    """Everything derived for one output family."""

    family: OutputFamily
    constants: tuple[sp.Symbol, ...]
    relative_degrees: tuple[int, ...]
    lower_derivatives: tuple[tuple[str, sp.Expr], ...]  # (name, expr) ordered by derivative order
    decoupling: sp.Matrix
    drift: sp.Matrix
    det: sp.Expr | None  # None for a redundant task (fewer outputs than speeds)
    factors: tuple[SingularFactor, ...]
    special_cases: tuple[tuple[str, sp.Expr], ...]  # (label, det Phi under the substitution)
    zero_dynamics: dict | None  # None for a velocity map over a subset of the speeds


def _lie_f(h: sp.Expr, model: Model, S: sp.Matrix) -> sp.Expr:
    return (model.jacobian(sp.Matrix([h])) * S * model.eta)[0]


def _lie_g(h: sp.Expr, model: Model, speeds: tuple[str, ...] = ()) -> sp.Matrix:
    eta = [e for e in model.eta if not speeds or e.name in speeds]
    return sp.Matrix([h]).jacobian(eta)


def _simplify(e: sp.Expr) -> sp.Expr:
    return canon(e)


def _drift_form(e: sp.Expr) -> sp.Expr:
    """The drift in canonical form, except under a radical (a distance output): expanding
    through sqrt triples the terms there (152 -> 510 operations for wmr's circle), and CSE
    does better on the Lie derivative as formed."""
    if any(p.exp.is_Rational and p.exp.q != 1 for p in e.atoms(sp.Pow)):
        return e
    return _simplify(e)


def check_symbols(model: Model, family: OutputFamily) -> tuple[sp.Symbol, ...]:
    """The family's constant symbols; an output using an undeclared symbol is a ModelError."""
    consts = symbols(family.constants)
    allowed = (set(model.q) | set(model.eta) | set(model.p) | set(consts)
               | {sym for sym, _ in model.abbreviations})
    for out in family.outputs:
        stray = sp.sympify(out.expr).free_symbols - allowed
        if stray:
            names = ", ".join(sorted(s.name for s in stray))
            raise ModelError(model.name, f"output {family.name}.{out.name}",
                             f"uses undeclared symbol(s) {names}")
    return consts


def classify_factors(model: Model, det: sp.Expr) -> tuple[SingularFactor, ...]:
    """Factor det Phi and say, for each factor, what makes it vanish."""
    positive = {prm.symbol: sp.Symbol(prm.name, positive=True)
                for prm in model.params if prm.bound == "positive"}
    params = set(model.p)
    num, den = sp.fraction(sp.together(det))
    out = []
    for part, kind_if_state in ((num, "state"), (den, "pole")):
        _, factors = sp.factor_list(part)
        # the sin/cos factors factor_list cannot see (trig_factors.py), each listed once
        for f in dict.fromkeys(g for h, _mult in factors for g in trig_factors.split(h)):
            if f.xreplace(positive).is_zero is False and f.xreplace(positive).is_positive:
                out.append(SingularFactor(f, "never", "cannot vanish for positive parameters"))
            elif f.free_symbols <= params:
                syms = sorted(f.free_symbols, key=sp.default_sort_key)
                sols = [f"{s} = {sp.sstr(v)}" for s in syms
                        for v in sp.solve(f, s)]
                kind = "parameter" if kind_if_state == "state" else "pole"
                out.append(SingularFactor(f, kind, " or ".join(sols) or f"{f} = 0"))
            else:
                out.append(SingularFactor(f, kind_if_state, f"{sp.sstr(f)} = 0"))
    return tuple(out)


def _solve_speeds(eqs: list[sp.Expr], eta: list[sp.Symbol]) -> list[sp.Expr] | None:
    """The unique eta with eqs = 0, for eqs linear in eta (a square regular system); else
    sympy's solve; None when eta is not fixed."""
    if not eqs:
        return None
    try:
        Ae, be = sp.linear_eq_to_matrix(eqs, eta)
    except sp.solvers.solveset.NonlinearError:
        sol = sp.solve(eqs, eta, dict=True)
        return [sol[0][e] for e in eta] if len(sol) == 1 and len(sol[0]) == len(eta) else None
    if Ae.shape != (len(eta), len(eta)):
        return None
    det = canon(Ae.det(method="berkowitz"))
    if det == 0:
        return None
    return list(Ae.adjugate() * be / det)


def zero_dynamics(model: Model, lower: list[tuple[str, sp.Expr]], S: sp.Matrix) -> dict:
    """Zero dynamics (paper 000 eq. 37-38): hold every output derivative below r at zero.

    The conditions linear in eta fix eta* on the zero-output manifold; the internal dynamics
    are q' = S eta*. Returns dimension, eta* and q' on the manifold.
    """
    n, m = len(model.q), len(model.speeds)
    eqs = [e for _, e in lower if e.has(*model.eta)]
    dim = n + m - len(lower)
    sol = _solve_speeds(eqs, list(model.eta))
    if sol is None:
        return {"dimension": dim, "eta": None, "qdot": None,
                "form": "eta not fixed by the outputs on the zero-output manifold"}
    eta_star = sp.Matrix([canon(e) for e in sol])
    qdot = (S * eta_star).applyfunc(canon)
    static = qdot == sp.zeros(n, 1)
    form = ("q' = 0: every point of the zero-output manifold is an equilibrium; the zero "
            "dynamics are Lagrange stable but not asymptotically stable" if static
            else "q' = S(q) eta* on the zero-output manifold")
    return {"dimension": dim, "eta": eta_star, "qdot": qdot, "form": form}


def analyse_family(model: Model, family: OutputFamily, S: sp.Matrix) -> FamilyAnalysis:
    """Relative degrees, Phi, drift, det Phi factored, special cases and zero dynamics."""
    consts = check_symbols(model, family)
    unknown = set(family.speeds) - {v.name for v in model.speeds}
    if unknown:
        raise ModelError(model.name, f"output family {family.name}",
                         f"unknown speed(s) {', '.join(sorted(unknown))}")
    rows, drift, degrees = [], [], []
    derivs: list[list[tuple[str, sp.Expr]]] = []
    for out in family.outputs:
        h, chain = sp.sympify(out.expr), []
        for k in range(MAX_RELATIVE_DEGREE):
            chain.append((out.name + "_dot" * k, h))
            gain = _lie_g(h, model, family.speeds).applyfunc(_simplify)
            if gain != sp.zeros(*gain.shape):
                rows.append(gain)
                drift.append(_drift_form(_lie_f(h, model, S)))
                degrees.append(k + 1)
                break
            h = _simplify(_lie_f(h, model, S))
        else:
            raise ModelError(model.name, f"output {family.name}.{out.name}",
                             f"relative degree above {MAX_RELATIVE_DEGREE}: u never reaches it")
        derivs.append(chain)
    lower = [entry for k in range(MAX_RELATIVE_DEGREE) for chain in derivs
             if k < len(chain) for entry in [chain[k]]]
    Phi = sp.Matrix.vstack(*rows)
    redundant = Phi.rows < Phi.cols and not family.speeds and set(degrees) == {2}
    if Phi.shape[0] != Phi.shape[1] and not redundant:
        raise ModelError(model.name, f"output family {family.name}",
                         f"{Phi.shape[0]} outputs for {Phi.shape[1]} inputs: Phi is not square "
                         "(fewer outputs than speeds is a redundant task: outputs of q alone, "
                         "over all the speeds)")
    rank = checks.rank_everywhere(model, Phi)
    if rank < Phi.rows:
        raise ModelError(model.name, f"output family {family.name}",
                         f"Phi is singular at every state (rank {rank} < {Phi.rows}): the outputs "
                         "are not independent; drop or change one of them")
    if redundant:  # a redundant task (derive/mechanics/task.py): J wide, no det J
        return FamilyAnalysis(family, consts, tuple(degrees), tuple(lower), Phi,
                              sp.Matrix(drift), None, (), (), None)
    det = trig_factors.factored(sp.factor(_simplify(Phi.det())))  # singular sets apart
    special = tuple((label, sp.simplify(det.subs({sp.Symbol(k, real=True): v
                                                  for k, v in subs.items()})))
                    for label, subs in family.special_cases)
    return FamilyAnalysis(family, consts, tuple(degrees), tuple(lower), Phi,
                          sp.Matrix(drift), det, classify_factors(model, det), special,
                          None if family.speeds else zero_dynamics(model, lower, S))
