"""Spatial rigid bodies: angular velocity from the orientation, potential of gravity.

A body's orientation R(q) maps body-frame vectors to the world frame. Its angular velocity
in the body frame follows from skew(w) = R^T R' (Featherstone, Rigid Body Dynamics
Algorithms, sec. 2.6); R' = sum_k dR/dq_k q'_k makes w linear in the rates,

    w = J_w(q) q',   column k of J_w = vee(R^T dR/dq_k),

and the world-frame angular velocity is Omega = R w = J_W(q) q'. For a chain of elementary
rotations the same Jacobians build up factor by factor without forming R^T dR/dq (whose
products of sines and cosines of every angle are what makes the canonical form expensive):
a body-axis factor R <- R rot_e(a) gives w <- rot_e(a)^T w + e da and Omega <- Omega + R e da;
a space-axis factor R <- rot_E(a) R gives w <- w + R^T e_E da and Omega <- rot_E(a) Omega
+ e_E da (da = (da/dq) q'). tests/engine/test_spatial_api.py checks both routes agree.

Gravity g (a world vector) gives the potential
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
    """J_w (3, n): the body-frame angular velocity w = J_w q' of orientation R(q), from
    vee(R^T dR/dq_k) (module docstring), each entry in canonical trigonometric form."""
    n = len(model.q)
    dR = model.jacobian(R.reshape(9, 1))
    cols = [vee(R.T * dR[:, k].reshape(3, 3)).applyfunc(canon) for k in range(n)]
    return sp.Matrix.hstack(*cols) if cols else sp.zeros(3, 0)


def chain_jacobians(model: Model, chain) -> tuple[sp.Matrix, sp.Matrix]:
    """(J_w body frame, J_W world frame), both (3, n), of a chain of elementary rotations,
    built factor by factor (module docstring)."""
    from derive.spec import ROTATIONS

    n = len(model.q)
    R, w, W = sp.eye(3), sp.zeros(3, n), sp.zeros(3, n)
    for axis, angle in chain:
        e = sp.eye(3)[:, "xyz".index(axis.lower())]
        da = model.jacobian(sp.Matrix([angle]))
        turn = ROTATIONS[axis.lower()](angle)
        if axis in ROTATIONS:  # about the body's current axis
            w = turn.T * w + e * da
            W = W + (R * e) * da
            R = R * turn
        else:  # about the world axis
            w = w + (R.T * e) * da
            W = turn * W + e * da
            R = turn * R
        w, W, R = (X.applyfunc(canon) for X in (w, W, R))
    return w, W


def body_angular_jacobians(model: Model, body: Body) -> tuple[sp.Matrix, sp.Matrix]:
    """(J_w, J_W) of a body with an orientation: by the chain when it is one, else from R."""
    if isinstance(body.orientation, tuple):
        return chain_jacobians(model, body.orientation)
    R = body.rotation
    Jw = angular_jacobian(model, R)
    return Jw, (R * Jw).applyfunc(canon)


def angular_jacobians(model: Model) -> dict[str, sp.Matrix]:
    """{body name: J_w (3, n)} of every spatial body with an orientation, computed once per
    derivation (the mass matrix, the reduced dynamics and the report use them)."""
    return {b.name: body_angular_jacobians(model, b)[0] for b in model.bodies
            if b.spatial and b.orientation is not None}


def body_kinematics(model: Model, body: Body, angular: dict | None = None
                    ) -> tuple[sp.Matrix, sp.Matrix | None]:
    """(J_p (3, n), J_w (3, n) or None): centre-of-mass and body-frame angular velocity
    Jacobians of a spatial body (J_w from ``angular`` when given)."""
    Jp = model.jacobian(body.point).applyfunc(canon)
    if body.orientation is None:
        return Jp, None
    if angular is not None:
        return Jp, angular[body.name]
    return Jp, body_angular_jacobians(model, body)[0]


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
