"""Reduced dynamics on the constraint manifold, q' = S(q) eta, formed body by body (Kane).

Paper 000 eq. 9-13, paper 001 eq. 22-23:

    M' eta' + V' = S^T E tau,   M' = S^T M S,   V' = S^T M S' eta + S^T V.

Each body's centre-of-mass velocity is written in a frame turning with the body (angle psi:
the body's own heading where its position turns with it, else the model's frame angle):
    u_b = R(-psi) (dp_b/dq) S eta = G_b eta,   psi' = (dpsi/dq) S eta,
and its acceleration in that frame at eta' = 0 is a_b = G_b' eta + psi' [-u_y, u_x]. Then
    M' = sum m_b G_b^T G_b + I_k g_k^T g_k,   V' = sum m_b G_b^T a_b + I_k g_k^T (g_k' eta),
with g_k = (d angle_k/dq) S. A spatial body adds its centre of mass the same way (3 rows,
the x, y pair turned to the frame angle) and its rotation by Euler's equations in the body
frame: with w = G_w eta, G_w = J_w S (derive/mechanics/spatial.py),
    M' += G_w^T I G_w,   V' += G_w^T (I (G_w' eta) + w x I w),
both quadratic forms in the speeds (Kane's generalized inertia forces of a rigid body).
Every entry of G_b, and every coefficient of the speed products
eta_j eta_k in V', is simplified on its own (small pieces, never a large sum); the tests check
M' and V' against the Christoffel route S^T M S, S^T (M S' eta + V) and against
sympy.physics.mechanics' KanesMethod.
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.planar import canon
from derive.mechanics.spatial import body_angular_jacobians
from derive.spec import Model


def tidy(e: sp.Expr) -> sp.Expr:
    """The canonical planar form of a small piece (derive/mechanics/planar.py)."""
    return canon(e)


def _frame_velocity(model: Model, S: sp.Matrix, position, psi) -> sp.Matrix:
    """G (2 or 3, m): the centre-of-mass velocity rows of a body in the frame at angle psi
    (turned about the vertical; a spatial body's z row stays)."""
    J = model.jacobian(sp.Matrix(position)) * S
    if psi is None:
        return J.applyfunc(tidy)
    c, s = sp.cos(psi), sp.sin(psi)
    return sp.Matrix.vstack(c * J[0, :] + s * J[1, :], -s * J[0, :] + c * J[1, :],
                            J[2:, :]).applyfunc(tidy)


def _body_frame(model: Model, S: sp.Matrix, body) -> tuple[sp.Expr | None, sp.Matrix]:
    """(psi, G): the body's own heading if one of its rotation angles turns its position
    vector (the argument of a sin or cos in it: a link's absolute angle, the trailer's
    heading), else the model's frame angle, else the inertial frame."""
    args = {f.args[0] for c in body.position for f in sp.sympify(c).atoms(sp.sin, sp.cos)}
    own = [angle for _, angle in body.rotations if sp.sympify(angle) in args]
    psi = own[-1] if own else model.frame_angle
    return psi, _frame_velocity(model, S, body.position, psi)


def reduced_mass_and_bias(model: Model, S: sp.Matrix, angular: dict | None = None
                          ) -> tuple[sp.Matrix, sp.Matrix]:
    """M' (m, m) and V' (m,) from the bodies' frame velocities (module docstring); the
    spatial bodies' J_w from ``angular`` (spatial.angular_jacobians) when given.

    V' is assembled by speed products: with a_b = sum_jl a_b^(jl) eta_j eta_l,
    a^(jl) = (dG[:, j]/dq) S[:, l] + psi_l [-G[1, j], G[0, j]], the coefficient of
    eta_j eta_l in V'_i is sum_b m_b G_b[:, i] . a_b^(jl) (plus I g_i (dg_j/dq) S[:, l] per
    rotation), each put in canonical form on its own.
    """
    m = len(model.speeds)
    Mr = sp.zeros(m, m)
    C = [[[sp.S.Zero] * m for _ in range(m)] for _ in range(m)]  # C[i][j][l]

    def add_rows(weight, G, psi):
        rates = (model.jacobian(sp.Matrix([psi])) * S if psi is not None else sp.zeros(1, m))
        for j in range(m):
            dG = model.jacobian(G[:, j]) * S  # column l: (dG[:, j]/dq) S[:, l]
            for l_ in range(m):
                a = dG[:, l_]
                if G.rows == 2:
                    a = a + rates[l_] * sp.Matrix([-G[1, j], G[0, j]])
                elif G.rows == 3 and psi is not None:
                    a = a + rates[l_] * sp.Matrix([-G[1, j], G[0, j], 0])
                for i in range(m):
                    C[i][j][l_] += weight * (G[:, i].T * a)[0]

    def add_rotation(inertia, Gw):
        for j in range(m):
            dG = model.jacobian(Gw[:, j]) * S
            for l_ in range(m):
                a = inertia * dG[:, l_] + Gw[:, j].cross(inertia * Gw[:, l_])
                for i in range(m):
                    C[i][j][l_] += (Gw[:, i].T * a)[0]

    for body in model.bodies:
        weight = sp.sympify(body.mass)
        if body.spatial:
            if weight != 0:
                psi = model.frame_angle
                G = _frame_velocity(model, S, body.point, psi)
                Mr += weight * (G.T * G)
                add_rows(weight, G, psi)
            R, inertia = body.rotation, body.inertia_tensor
            if R is not None and inertia is not None:
                Jw = (angular[body.name] if angular is not None
                      else body_angular_jacobians(model, body)[0])
                Gw = (Jw * S).applyfunc(tidy)
                Mr += Gw.T * inertia * Gw
                add_rotation(inertia, Gw)
            continue
        if weight != 0:
            psi, G = _body_frame(model, S, body)
            Mr += weight * (G.T * G)
            add_rows(weight, G, psi)
        for inertia, angle in body.rotations:
            g = (model.jacobian(sp.Matrix([angle])) * S).applyfunc(tidy)
            Mr += sp.sympify(inertia) * (g.T * g)
            add_rows(sp.sympify(inertia), g, None)
    eta = list(model.eta)
    Vr = sp.zeros(m, 1)
    for i in range(m):
        terms = []
        for j in range(m):
            for l_ in range(j, m):
                coeff = tidy(C[i][j][l_] + (C[i][l_][j] if l_ != j else 0))
                if coeff != 0:
                    terms.append(coeff * eta[j] * eta[l_])
        Vr[i] = sp.factor_terms(sp.Add(*terms))
    return Mr.applyfunc(tidy), Vr


def null_space_rate(model: Model, S: sp.Matrix) -> sp.Matrix:
    """S'(q, eta) = sum_k dS/dq_k q'_k with q' = S eta, shape (n, m)."""
    n, m = S.shape
    dS = model.jacobian(S.reshape(n * m, 1))  # column k: dS/dq_k, flattened
    return (dS * S * model.eta).reshape(n, m)
