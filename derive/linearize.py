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

A derivation whose results read named definitions (a tree model's recursion; a named S,
the linear solve of constraints.named_null_space: the Whipple bicycle of
tests/fixtures/constrained_models/bicycle_tree.py) cannot be differentiated symbolically
through them: it is linearized by :func:`linearize_numeric`, the same state, the reduced
dynamics evaluated through the definitions in complex numbers and complex-step derivatives
(tests/engine/test_bicycle_linear.py against the Meijaard et al. 2007 benchmark).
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


_CACHE: dict[tuple[str, int], tuple] = {}


def _once(kind: str, dv: Derivation, build):
    """``build(dv)``, kept per derivation object (keyed by its id, checked by identity)."""
    hit = _CACHE.get((kind, id(dv)))
    if hit is None or hit[0] is not dv:
        hit = _CACHE[(kind, id(dv))] = (dv, build(dv))
    return hit[1]


def _force(dv: Derivation) -> tuple[list[sp.Symbol], sp.Matrix]:
    """(tau symbols, S^T E tau - V' - G'): the right-hand side of M' eta' = ..."""
    mdl = dv.model
    tau = [sp.Symbol(f"_tau{i}", real=True) for i in range(len(mdl.inputs))]
    return tau, dv.E_red * sp.Matrix(tau) - dv.V_red - (
        dv.G_red if dv.G_red is not None else sp.zeros(len(mdl.eta), 1))


def _functions(dv: Derivation):
    """The lambdified pieces of one derivation (kept per derivation object)."""
    return _once("lambdified", dv, _lambdified)


def _lambdified(dv: Derivation) -> dict:
    mdl = dv.model
    q, eta = list(mdl.q), list(mdl.eta)
    tau, force = _force(dv)
    qdot = dv.S * mdl.eta
    exprs = {"S": dv.S, "Mr": dv.M_red, "Er": dv.E_red, "force": force,
             "dforce_dq": mdl.jacobian(force), "dforce_deta": force.jacobian(eta),
             "dMr_dq": mdl.jacobian(dv.M_red.reshape(len(eta) ** 2, 1)),
             "dqdot_dq": mdl.jacobian(qdot), "F": dv.constraints.F if dv.constraints
             is not None else sp.zeros(0, len(q))}
    args = [q, eta, tau, list(mdl.p)]
    return {k: sp.lambdify(args, mdl.expand_abbreviations(v), "numpy")
            for k, v in exprs.items()}


def linearize(dv: Derivation, q0, eta0, tau0=None, p=None,
              keep: tuple[str, ...] | None = None) -> Linearization:
    """A, B about (q0, eta0, tau0) at parameters p (defaults: the model's); ``keep`` names
    the independent coordinates to keep in the state (default all). A kept row that depends
    on a left-out coordinate is a ValueError naming it."""
    mdl = dv.model
    if dv.definitions:  # named values (a tree's recursion): no symbolic d/dq through them
        return linearize_numeric(mdl, q0, eta0, tau0, p, keep, assembly=derived(dv))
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


def derived(dv: Derivation) -> _Derived:
    """The numerical reduced dynamics of ``dv`` (:class:`_Derived`), built once per
    derivation object."""
    return _once("derived", dv, _Derived)


class _Derived:
    """The reduced dynamics of a derivation whose results read named definitions (a tree
    model's recursion, a named S), evaluated through them in complex numbers (tree/named.py
    ``numeric``): q' = S eta, M' eta' = S^T E tau - V' - G', and f(q), F(q) for the dependent
    coordinates; analytic in the state, so complex steps differentiate it exactly."""

    def __init__(self, dv: Derivation) -> None:
        from derive.mechanics.tree.named import numeric

        mdl = dv.model
        tau, force = _force(dv)
        self.m = len(mdl.eta)
        self.rows = dv.holonomic.rows
        self.dep = list(dv.constraints.dependent) if dv.constraints is not None else []
        args = [*mdl.q, *mdl.eta, *tau, *mdl.p]
        self.f = numeric((*mdl.abbreviations, *dv.definitions),
                         [*dv.M_red, *force, *(dv.S * mdl.eta)], args, complex_=True)
        F = dv.constraints.F if self.rows else sp.zeros(0, len(mdl.q))
        self.h = numeric((), [*mdl.expand_abbreviations(dv.holonomic),
                              *mdl.expand_abbreviations(F)], [*mdl.q, *mdl.p], complex_=True)

    def on_manifold(self, q, p):
        """q with its dependent coordinates solved from f(q) = 0 (Newton; complex-safe)."""
        q = np.array(q, dtype=complex)
        k = self.rows
        for _ in range(40):
            if not self.dep:
                break
            out = np.array(self.h(*q, *p), dtype=complex)
            if np.abs(out[:k]).max() < 1e-15:
                break
            F = out[k:].reshape(k, len(q))
            q[self.dep] -= np.linalg.solve(F[:, self.dep], out[:k])
        return q

    def rates(self, q, eta, tau, p):
        """(q', eta') at one state."""
        m = self.m
        out = np.array(self.f(*q, *eta, *tau, *p), dtype=complex)
        Mr, force, qd = out[:m * m].reshape(m, m), out[m * m:m * m + m], out[m * m + m:]
        return qd, np.linalg.solve(Mr, force)


def linearize_numeric(model, q0, eta0, tau0, p, keep, assembly: _Derived,
                      step: float = 1e-30) -> Linearization:
    """A, B about (q0, eta0, tau0) from the reduced dynamics evaluated numerically
    (``assembly``, a :class:`_Derived`), derivatives by complex steps (exact to rounding:
    Im F(x + i h e)/h, no subtraction). The state is [q_i; eta], q_i the coordinates other
    than the dependent ones (q_d re-solved from f(q) = 0 at each perturbed point, so
    dq = P dq_i); ``keep`` as in :func:`linearize`."""
    n = len(model.q)
    p = np.array([prm.default for prm in model.params]) if p is None else np.asarray(p, float)
    tau0 = np.zeros(len(model.inputs)) if tau0 is None else np.asarray(tau0, float)
    ind = [i for i in range(n) if i not in assembly.dep]
    q0 = assembly.on_manifold(np.asarray(q0, float), p).real
    x0 = np.concatenate([q0[ind], np.asarray(eta0, float)])

    def F(x, tau):
        q = np.array(q0, dtype=complex)
        q[ind] = x[:len(ind)]
        q = assembly.on_manifold(q, p)
        qd, etad = assembly.rates(q, x[len(ind):], tau, p)
        return np.concatenate([qd[ind], etad])

    etad0 = F(x0.astype(complex), tau0.astype(complex))[len(ind):].real
    cols = [F(x0 + 1j * step * e, tau0.astype(complex)).imag / step for e in np.eye(len(x0))]
    Bcols = [F(x0.astype(complex), tau0 + 1j * step * e).imag / step
             for e in np.eye(len(tau0))]
    A, B = np.array(cols).T, np.array(Bcols).T.reshape(len(x0), len(tau0))
    names = [model.coordinates[i].name for i in ind] + [v.name for v in model.speeds]
    if keep is not None:
        rows = [i for i, nm in enumerate(names) if nm in keep or i >= len(ind)]
        drop = [i for i in range(len(ind)) if i not in rows]
        tied = [names[j] for j in drop if np.abs(A[rows, j]).max() > 1e-12]
        if tied:
            raise ValueError(f"keep: the kept states depend on {tied}; keep them too")
        A, B, names = A[np.ix_(rows, rows)], B[rows], [names[i] for i in rows]
    return Linearization(A, B, tuple(names), etad0)
