"""Reduced dynamics on the constraint manifold, q' = S(q) eta, formed body by body (Kane).

Paper 000 eq. 9-13, paper 001 eq. 22-23:

    M' eta' + V' = S^T E tau,   M' = S^T M S,   V' = S^T M S' eta + S^T V.

Each body's centre-of-mass velocity is written in a frame turning with the body (angle psi,
chosen per body as the candidate angle giving the smallest velocity terms):
    u_b = R(-psi) (dp_b/dq) S eta = G_b eta,   psi' = (dpsi/dq) S eta,
and its acceleration in that frame at eta' = 0 is a_b = G_b' eta + psi' [-u_y, u_x]. Then
    M' = sum m_b G_b^T G_b + I_k g_k^T g_k,   V' = sum m_b G_b^T a_b + I_k g_k^T (g_k' eta),
with g_k = (d angle_k/dq) S. Every entry of G_b, and every coefficient of the speed products
eta_j eta_k in V', is simplified on its own (small pieces, never a large sum); the tests check
M' and V' against the Christoffel route S^T M S, S^T (M S' eta + V) and against
sympy.physics.mechanics' KanesMethod.
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.planar import canon, quadratic_form
from derive.spec import Model


def tidy(e: sp.Expr) -> sp.Expr:
    """The canonical planar form of a small piece (derive/mechanics/planar.py)."""
    return canon(e)


def _rate(model: Model, S: sp.Matrix, X: sp.Matrix) -> sp.Matrix:
    """d/dt X(q) eta at fixed eta along q' = S eta: (d(X eta)/dq) S eta."""
    return model.jacobian(X * model.eta) * (S * model.eta)


def _frame_velocity(model: Model, S: sp.Matrix, position, psi) -> sp.Matrix:
    """G (2, m): the centre-of-mass velocity rows of a body in the frame at angle psi."""
    J = model.jacobian(sp.Matrix(position)) * S
    if psi is None:
        return J.applyfunc(tidy)
    c, s = sp.cos(psi), sp.sin(psi)
    return sp.Matrix.vstack(c * J[0, :] + s * J[1, :], -s * J[0, :] + c * J[1, :]).applyfunc(tidy)


def _body_frame(model: Model, S: sp.Matrix, body) -> tuple[sp.Expr | None, sp.Matrix]:
    """(psi, G): the candidate frame (inertial, the model's frame angle or one of the body's
    rotation angles) in which the body's velocity rows count the fewest operations."""
    candidates = [None, model.frame_angle, *(angle for _, angle in body.rotations)]
    best = None
    for psi in dict.fromkeys(candidates):
        G = _frame_velocity(model, S, body.position, psi)
        ops = sp.count_ops(G)
        if best is None or ops < best[0]:
            best = (ops, psi, G)
    return best[1], best[2]


def reduced_mass_and_bias(model: Model, S: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """M' (m, m) and V' (m,) from the bodies' frame velocities (module docstring)."""
    m = len(model.speeds)
    eta = model.eta
    Mr, Vr = sp.zeros(m, m), sp.zeros(m, 1)
    for body in model.bodies:
        weight = sp.sympify(body.mass)
        psi, G = _body_frame(model, S, body)
        if weight != 0:
            u = G * eta
            a = _rate(model, S, G)
            if psi is not None:
                psi_rate = (model.jacobian(sp.Matrix([psi])) * S * eta)[0]
                a += psi_rate * sp.Matrix([-u[1], u[0]])
            Mr += weight * (G.T * G)
            Vr += weight * (G.T * a)
        for inertia, angle in body.rotations:
            g = (model.jacobian(sp.Matrix([angle])) * S).applyfunc(tidy)
            Mr += sp.sympify(inertia) * (g.T * g)
            Vr += sp.sympify(inertia) * g.T * _rate(model, S, g)
    return Mr.applyfunc(tidy), quadratic_form(Vr, list(eta))


def null_space_rate(model: Model, S: sp.Matrix) -> sp.Matrix:
    """S'(q, eta) = sum_k dS/dq_k q'_k with q' = S eta, shape (n, m)."""
    n, m = S.shape
    dS = model.jacobian(S.reshape(n * m, 1))  # column k: dS/dq_k, flattened
    return (dS * S * model.eta).reshape(n, m)
