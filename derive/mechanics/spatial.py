"""Spatial rigid bodies: angular velocity from the orientation, potential of gravity.

A body's orientation R(q) maps body-frame vectors to the world frame. Its angular velocity
in the body frame follows from skew(w) = R^T R' (Featherstone, Rigid Body Dynamics
Algorithms, sec. 2.6); R' = sum_k dR/dq_k q'_k makes w linear in the rates,

    w = J_w(q) q',   column k of J_w = vee(R^T dR/dq_k),

and the world-frame angular velocity is R w. Gravity g (a world vector) gives the potential
U = -sum_b m_b g . p_b and the generalized gravity forces G = dU/dq (Lagrange's equations
M q'' + V + G = E tau - A^T lambda).
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.planar import canon
from derive.spec import Body, Model


def vee(W: sp.Matrix) -> sp.Matrix:
    """The vector w of a skew matrix W = skew(w): (W[2,1], W[0,2], W[1,0])."""
    return sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])


def skew(w) -> sp.Matrix:
    """skew(w) v = w x v."""
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def angular_jacobian(model: Model, R: sp.Matrix) -> sp.Matrix:
    """J_w (3, n): the body-frame angular velocity w = J_w q' of orientation R(q).

    Each column vee(R^T dR/dq_k) is put in canonical trigonometric form; for a chain of
    elementary rotations it is the familiar sum of the rotation axes seen from the body.
    """
    n = len(model.q)
    dR = model.jacobian(R.reshape(9, 1))
    cols = [vee(R.T * dR[:, k].reshape(3, 3)).applyfunc(canon) for k in range(n)]
    return sp.Matrix.hstack(*cols) if cols else sp.zeros(3, 0)


def body_kinematics(model: Model, body: Body) -> tuple[sp.Matrix, sp.Matrix | None]:
    """(J_p (3, n), J_w (3, n) or None): centre-of-mass and body-frame angular velocity
    Jacobians of a spatial body."""
    Jp = model.jacobian(body.point).applyfunc(canon)
    R = body.rotation
    return Jp, (None if R is None else angular_jacobian(model, R))


def potential_energy(model: Model) -> sp.Expr:
    """U(q) = -sum_b m_b g . p_b (0 without a declared gravity vector)."""
    if model.gravity is None:
        return sp.S.Zero
    g = sp.Matrix([sp.sympify(e) for e in model.gravity])
    return canon(-sum((sp.sympify(b.mass) * (g.T * b.point)[0] for b in model.bodies),
                      sp.S.Zero))


def gravity_forces(model: Model, U: sp.Expr) -> sp.Matrix:
    """G(q) = dU/dq, shape (n,)."""
    return model.jacobian(sp.Matrix([U])).T.applyfunc(canon)
