"""Unconstrained Lagrangian mechanics: M(q), V(q, q') in Christoffel form, E(q).

    L = T - U,  T = 1/2 q'^T M(q) q',   M(q) q'' + V(q, q') + G(q) = E(q) tau - A^T(q) lambda
(paper 000 eq. 5, paper 001 eq. 17-19). Planar bodies add m J^T J per centre of mass and
I j^T j per rotation; a spatial body adds m J_p^T J_p + J_w^T I J_w with J_w its body-frame
angular velocity Jacobian (derive/mechanics/spatial.py); G = dU/dq comes from gravity.
"""

from __future__ import annotations

import sympy as sp

from derive.errors import ModelError
from derive.mechanics import checks
from derive.mechanics.planar import canon, quadratic_form
from derive.mechanics.spatial import body_kinematics
from derive.spec import Model


def body_rows(model: Model) -> list[tuple[sp.Expr, sp.Matrix, sp.Matrix | None]]:
    """Kinetic-energy rows: T = 1/2 sum weight ((row_x q')^2 + (row_y q')^2).

    Per body (mass, vx, vy): the centre-of-mass velocity Jacobian rows expressed in the platform
    frame at ``model.frame_angle`` (same norm as the inertial rows, smaller terms); per rotation
    (inertia, j, None) with j the gradient of the angle.
    """
    tidy = canon
    rows = []
    for body in model.bodies:
        if body.spatial:
            continue  # mass_matrix adds spatial bodies
        px, py = (model.jacobian(sp.Matrix([c])) for c in body.position)
        if model.frame_angle is not None:
            c, s = sp.cos(model.frame_angle), sp.sin(model.frame_angle)
            px, py = (c * px + s * py).applyfunc(tidy), (-s * px + c * py).applyfunc(tidy)
        rows.append((sp.sympify(body.mass), px, py))
        rows.extend((sp.sympify(inertia), model.jacobian(sp.Matrix([angle])), None)
                    for inertia, angle in body.rotations)
    return rows


def mass_matrix(model: Model, angular: dict | None = None) -> sp.Matrix:
    """M(q), shape (n, n): sum_b m_b J_b^T J_b + sum_k I_bk j_bk^T j_bk (planar bodies)
    + sum_b m_b J_pb^T J_pb + J_wb^T I_b J_wb (spatial bodies).

    J_b is the Jacobian of the body's centre of mass and j_bk the gradient of a rotation angle;
    J_wb is the body-frame angular velocity Jacobian and I_b the inertia tensor.
    ``angular`` holds the J_wb already computed (spatial.angular_jacobians). Raises
    ModelError when M is singular (det M identically zero).
    """
    n = len(model.q)
    M = sp.zeros(n, n)
    for weight, row_x, row_y in body_rows(model):
        M += weight * (row_x.T * row_x)
        if row_y is not None:
            M += weight * (row_y.T * row_y)
    for body in model.bodies:
        if body.spatial:
            Jp, Jw = body_kinematics(model, body, angular)
            M += sp.sympify(body.mass) * (Jp.T * Jp)
            if Jw is not None and body.inertia_tensor is not None:
                M += Jw.T * body.inertia_tensor * Jw
    M = M.applyfunc(canon)
    check_regular(model, M)
    return M


def check_regular(model: Model, M: sp.Matrix) -> None:
    """A ModelError when M is singular for every state (its generic rank below n)."""
    if checks.rank_everywhere(model, M) < M.rows:
        raise ModelError(model.name, "mass matrix M", "singular for every state (det M = 0); "
                         "does every coordinate carry mass or inertia?")


def christoffel_bias(model: Model, M: sp.Matrix) -> sp.Matrix:
    """V(q, q'), shape (n,): V_i = sum_jk Gamma_ijk q'_j q'_k, with

    Gamma_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i).
    """
    q, qd = model.q, model.qd
    n = len(q)
    dMdq = model.jacobian(M.reshape(n * n, 1))
    dM = [dMdq[:, k].reshape(n, n) for k in range(n)]
    V = sp.zeros(n, 1)
    for i in range(n):
        V[i] = sp.Rational(1, 2) * sum(
            (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) * qd[j] * qd[k]
            for j in range(n) for k in range(n))
    return quadratic_form(V, list(qd))


def input_matrix(model: Model) -> sp.Matrix:
    """E(q), shape (n, m): power tau^T w(q, q') with w linear in q' gives E = (dw/dq')^T."""
    W = sp.Matrix([sp.sympify(w) for w in model.actuated_rates]).jacobian(model.qd)
    if W.has(*model.qd):
        raise ModelError(model.name, "actuated rates", "not linear in the velocities")
    if W.shape[0] != len(model.inputs):
        raise ModelError(model.name, "actuated rates",
                         f"{W.shape[0]} rates for {len(model.inputs)} inputs")
    return W.T
