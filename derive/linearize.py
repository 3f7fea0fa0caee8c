"""State matrices about an equilibrium or a steady motion, in the independent coordinates.

The reduced dynamics of a stored derivation (derive/derivation.py),

    q' = S(q) eta,   M'(q) eta' = S^T E tau - V'(q, eta) - G'(q),

hold on the constraint manifold f(q) = 0, where the dependent coordinates are functions of
the others: dq = P dq_i with P = [I; -F_d^-1 F_i] (rows ordered as q). With the state
x = [q_i; eta] the linearization x' ~ A dx + B dtau about (q0, eta0, tau0) is

    A = [[ (d(S eta)_i/dq) P,  S_i ],            B = [[ 0 ],
         [ (d eta'/dq) P,      d eta'/d eta ]],        [ M'^-1 S^T E ]],
    d eta'/dq_k = M'^-1 (d(S^T E tau - V' - G')/dq_k - (dM'/dq_k) eta'),

exact derivatives of the symbolic results (no finite differences), evaluated at the point.
At a steady motion (eta' = 0 with some coordinates moving: the rolling disc turning) the
coordinates the dynamics do not depend on (positions, headings, spins) can be left out with
``keep``; the matrices are then those of the remaining state.

    from derive.derivation import stored
    from derive.linearize import linearize
    lin = linearize(stored("rolling_disc"), q0, eta0)
    np.linalg.eigvals(lin.A)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from derive.derivation import Derivation


@dataclass(frozen=True)
class Linearization:
    """x' ~ A (x - x0) + B (tau - tau0), x = [kept independent coordinates; speeds]."""

    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...]  # names of the state entries
    etad: np.ndarray  # eta' at the point (zero at an equilibrium or a steady motion)


_FUNCTIONS: dict[int, tuple] = {}


def _functions(dv: Derivation):
    """The lambdified pieces of one derivation (kept per derivation object)."""
    hit = _FUNCTIONS.get(id(dv))
    if hit is not None and hit[0] is dv:
        return hit[1]
    mdl = dv.model
    q, eta = list(mdl.q), list(mdl.eta)
    tau = [sp.Symbol(f"_tau{i}", real=True) for i in range(len(mdl.inputs))]
    force = dv.E_red * sp.Matrix(tau) - dv.V_red - (dv.G_red if dv.G_red is not None
                                                     else sp.zeros(len(eta), 1))
    qdot = dv.S * mdl.eta
    exprs = {"S": dv.S, "Mr": dv.M_red, "Er": dv.E_red, "force": force,
             "dforce_dq": mdl.jacobian(force), "dforce_deta": force.jacobian(eta),
             "dMr_dq": mdl.jacobian(dv.M_red.reshape(len(eta) ** 2, 1)),
             "dqdot_dq": mdl.jacobian(qdot), "F": dv.constraints.F if dv.constraints
             is not None else sp.zeros(0, len(q))}
    args = [q, eta, tau, list(mdl.p)]
    fns = {k: sp.lambdify(args, mdl.expand_abbreviations(v), "numpy")
           for k, v in exprs.items()}
    _FUNCTIONS[id(dv)] = (dv, fns)
    return fns


def linearize(dv: Derivation, q0, eta0, tau0=None, p=None,
              keep: tuple[str, ...] | None = None) -> Linearization:
    """A, B about (q0, eta0, tau0) at parameters p (defaults: the model's); ``keep`` names
    the independent coordinates to keep in the state (default all). A kept row that depends
    on a left-out coordinate is a ValueError naming it."""
    mdl = dv.model
    n, m = len(mdl.q), len(mdl.eta)
    q0 = np.asarray(q0, dtype=float)
    eta0 = np.asarray(eta0, dtype=float)
    tau0 = np.zeros(len(mdl.inputs)) if tau0 is None else np.asarray(tau0, dtype=float)
    p = np.array([prm.default for prm in mdl.params]) if p is None else np.asarray(p, float)
    fn = _functions(dv)
    args = (q0, eta0, tau0, p)

    def ev(name):
        return np.atleast_2d(np.array(fn[name](*args), dtype=float))

    dep = list(dv.constraints.dependent) if dv.constraints is not None else []
    ind = [i for i in range(n) if i not in dep]
    P = np.zeros((n, len(ind)))
    P[ind, range(len(ind))] = 1.0
    if dep:
        F = ev("F")
        P[dep] = -np.linalg.solve(F[:, dep], F[:, ind])
    Mr, force = ev("Mr"), ev("force").ravel()
    etad = np.linalg.solve(Mr, force)
    dMr = ev("dMr_dq").reshape(m, m, n)
    detad_dq = np.linalg.solve(Mr, ev("dforce_dq") - np.einsum("ijk,j->ik", dMr, etad))
    A = np.block([[ev("dqdot_dq")[ind] @ P, ev("S")[ind]],
                  [detad_dq @ P, np.linalg.solve(Mr, ev("dforce_deta"))]])
    B = np.vstack([np.zeros((len(ind), len(tau0))), np.linalg.solve(Mr, ev("Er"))])
    names = [mdl.coordinates[i].name for i in ind] + [v.name for v in mdl.speeds]
    if keep is not None:
        unknown = sorted(set(keep) - set(names[:len(ind)]))
        if unknown:
            raise ValueError(f"keep: {unknown} are not independent coordinates "
                             f"({names[:len(ind)]})")
        rows = [i for i, nm in enumerate(names) if nm in keep or i >= len(ind)]
        drop = [i for i in range(len(ind)) if i not in rows]
        tied = [names[j] for j in drop if np.abs(A[rows, j]).max() > 1e-12]
        if tied:
            raise ValueError(f"keep: the kept states depend on {tied}; keep them too")
        A, B, names = A[np.ix_(rows, rows)], B[rows], [names[i] for i in rows]
    return Linearization(A, B, tuple(names), etad)
