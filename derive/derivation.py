"""The whole derivation of one model: spec in, every symbolic result out (no file I/O)."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.mechanics import constraints, lagrangian, outputs, reduced
from derive.spec import Model


@dataclass(frozen=True)
class Derivation:
    """Symbolic results for one model; shapes for n coordinates, m speeds, k constraints."""

    model: Model
    M: sp.Matrix  # (n, n) mass matrix, eq. (5)
    V: sp.Matrix  # (n,) Christoffel velocity terms
    E: sp.Matrix  # (n, m) input matrix
    A: sp.Matrix  # (k, n) constraint matrix, eq. (4)
    S: sp.Matrix  # (n, m) null-space basis, eq. (6)
    gram_det: sp.Expr  # det(S^T S), nonzero
    M_red: sp.Matrix  # (m, m) S^T M S, eq. (9)
    V_red: sp.Matrix  # (m,) S^T M S' eta + S^T V, eq. (9)
    E_red: sp.Matrix  # (m, m) S^T E
    kinetic_energy: sp.Expr  # 1/2 eta^T M' eta
    families: tuple[outputs.FamilyAnalysis, ...]


def derive(model: Model) -> Derivation:
    """Derive everything the kernels and the report need, checking the model on the way."""
    A = constraints.constraint_matrix(model)
    S = constraints.null_space(model, A)
    gram_det = constraints.check_null_space(model, A, S)
    M = lagrangian.mass_matrix(model)
    V = lagrangian.christoffel_bias(model, M)
    E = lagrangian.input_matrix(model)
    M_red, V_red = reduced.reduced_mass_and_bias(model, S)
    E_red = (S.T * E).applyfunc(lambda e: sp.simplify(sp.trigsimp(e)))
    T = sp.expand((model.eta.T * M_red * model.eta)[0] / 2)
    families = tuple(outputs.analyse_family(model, fam, S) for fam in model.outputs)
    return Derivation(model, M, V, E, A, S, gram_det, M_red, V_red, E_red, T, families)
