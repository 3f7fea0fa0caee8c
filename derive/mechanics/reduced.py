"""Reduced dynamics on the constraint manifold, q' = S(q) eta.

Paper 000 eq. 9-13, paper 001 eq. 22-23.

    M' eta' + V' = S^T E tau,   M' = S^T M S,   V' = S^T M S' eta + S^T V.

Both M' and V' are formed body by body from the platform-frame velocity rows, which keeps the
platform heading out of them; tests check them against S^T M S and S^T (M S' eta + V) formed
from the Christoffel route (a second formulation).
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.lagrangian import body_rows
from derive.spec import Model


def _tidy(e: sp.Expr) -> sp.Expr:
    return sp.trigsimp(sp.expand(e))


def _rate(X: sp.Matrix, model: Model, S: sp.Matrix) -> sp.Matrix:
    """d/dt X(q) eta at fixed eta, along q' = S eta: (d(X eta)/dq) S eta."""
    Xe = X * model.eta
    return (model.jacobian(Xe) * S * model.eta).applyfunc(_tidy)


def reduced_mass_and_bias(model: Model, S: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """M' (m, m) and V' (m,), with the body accelerations written in the platform frame.

    For a body with frame velocity rows (vx, vy) and frame rate psi' = (dpsi/dq) S eta:
        a_x = d/dt(vx S eta) - psi' vy S eta,   a_y = d/dt(vy S eta) + psi' vx S eta,
        M' += m [(vx S)^T vx S + (vy S)^T vy S],   V' += m [(vx S)^T a_x0 + (vy S)^T a_y0]
    where a_0 is the acceleration at eta' = 0; a rotation (I, j) adds I (j S)^T d/dt(j S) eta.
    """
    m = len(model.speeds)
    Mr, Vr = sp.zeros(m, m), sp.zeros(m, 1)
    psi = model.frame_angle
    psi_rate = 0 if psi is None else (model.jacobian(sp.Matrix([psi])) * S * model.eta)[0]
    for weight, row_x, row_y in body_rows(model):
        gx = (row_x * S).applyfunc(_tidy)
        if row_y is None:
            Mr += weight * gx.T * gx
            Vr += weight * gx.T * _rate(gx, model, S)
            continue
        gy = (row_y * S).applyfunc(_tidy)
        ax = _rate(gx, model, S) - psi_rate * gy * model.eta
        ay = _rate(gy, model, S) + psi_rate * gx * model.eta
        Mr += weight * (gx.T * gx + gy.T * gy)
        Vr += weight * (gx.T * ax + gy.T * ay)
    return Mr.applyfunc(_tidy), Vr.applyfunc(lambda e: sp.collect(_tidy(e), list(model.eta)))


def null_space_rate(model: Model, S: sp.Matrix) -> sp.Matrix:
    """S'(q, eta) = sum_k dS/dq_k q'_k with q' = S eta, shape (n, m)."""
    n, m = S.shape
    dS = model.jacobian(S.reshape(n * m, 1))  # column k: dS/dq_k, flattened
    return (dS * S * model.eta).reshape(n, m)
