"""Pinocchio as the independent reference for imported URDF robots (a test dependency only).

Pinocchio reads the same URDF text with its own parser (urdfdom). A base on the floor is
its planar root joint, placed at the height nhgen's wheels put the base frame (nhgen's
x, y, yaw; Pinocchio's q = [x, y, cos yaw, sin yaw] and v = [R(yaw)^T (x', y'), yaw'], the
velocity in the base frame). A continuous joint is q = [cos, sin] in Pinocchio.

With v = T(q) q' (T = diag(R(yaw)^T, 1, 1, ...)), Lagrange's equations in nhgen's q are
T^T (M_pin T q'' + M_pin T' q' + b_pin) = T^T tau_pin, so M = T^T M_pin T, and projecting on
the speeds eta (q' = S eta) with S_pin = T S:

    M' = S_pin^T M_pin S_pin,  V' = S_pin^T (M_pin S_pin' eta + C_pin(q, v) v),  G' = S_pin^T g_pin.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest


def model(text: str, floor: bool, height: float = 0.0) -> pin.Model:
    """Pinocchio's model of the URDF text: a planar root joint at ``height`` on the floor,
    else the root link fixed in the world; gravity 9.81 m/s^2 along -z."""
    m = (pin.buildModelFromXML(text, pin.JointModelPlanar()) if floor
         else pin.buildModelFromXML(text))
    if floor:
        m.jointPlacements[1] = pin.SE3(np.eye(3), np.array([0.0, 0.0, height]))
    m.gravity = pin.Motion(np.array([0, 0, -9.81, 0, 0, 0.0]))
    return m


class Mapping:
    """nhgen's coordinates <-> Pinocchio's q and v, joint by joint (by name)."""

    def __init__(self, pm: pin.Model, coordinates: list[str], joint_coordinates: dict[str, str],
                 floor: bool):
        self.pm, self.floor = pm, floor
        self.n = len(coordinates)
        self.index = {}  # pin joint id -> nhgen coordinate index
        for jid in range(1, pm.njoints):
            name = pm.names[jid]
            if floor and jid == 1:
                continue
            if name in joint_coordinates:
                self.index[jid] = coordinates.index(joint_coordinates[name])

    def q(self, q: np.ndarray) -> np.ndarray:
        out = pin.neutral(self.pm)
        if self.floor:
            out[:4] = [q[0], q[1], np.cos(q[2]), np.sin(q[2])]
        for jid, k in self.index.items():
            j = self.pm.joints[jid]
            if j.nq == 2:
                out[j.idx_q:j.idx_q + 2] = [np.cos(q[k]), np.sin(q[k])]
            else:
                out[j.idx_q] = q[k]
        return out

    def T(self, q: np.ndarray) -> np.ndarray:
        """v_pin = T(q) q' (nv x n)."""
        T = np.zeros((self.pm.nv, self.n))
        if self.floor:
            c, s = np.cos(q[2]), np.sin(q[2])
            T[0:2, 0:2] = [[c, s], [-s, c]]
            T[2, 2] = 1.0
        for jid, k in self.index.items():
            T[self.pm.joints[jid].idx_v, k] = 1.0
        return T

    def T_dot(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        Td = np.zeros((self.pm.nv, self.n))
        if self.floor:
            c, s = np.cos(q[2]), np.sin(q[2])
            Td[0:2, 0:2] = qd[2] * np.array([[-s, c], [-c, -s]])
        return Td


def reduced(pm: pin.Model, mp: Mapping, q, eta, S, S_dot):
    """(M', V', G') of Pinocchio's dynamics projected through nhgen's S (module docstring);
    ``S_dot`` is dS/dt at (q, q' = S eta)."""
    data = pm.createData()
    qd = S @ eta
    qp = mp.q(q)
    T = mp.T(q)
    S_pin = T @ S
    S_pin_dot = mp.T_dot(q, qd) @ S + T @ S_dot
    v = S_pin @ eta
    M = pin.crba(pm, data, qp)
    M = np.triu(M) + np.triu(M, 1).T
    g = pin.computeGeneralizedGravity(pm, data, qp)
    b = pin.nonLinearEffects(pm, data, qp, v) - g
    return S_pin.T @ M @ S_pin, S_pin.T @ (M @ S_pin_dot @ eta + b), S_pin.T @ g


TOL = 1e-9


def close(a, b, what: str, tol: float = TOL) -> None:
    """|nhgen - pinocchio| <= tol |pinocchio| (Euclidean or Frobenius norms)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.linalg.norm(a - b) <= tol * max(np.linalg.norm(b), 1e-300), (
        f"{what}: |nhgen - pinocchio| = {np.linalg.norm(a - b):.3g}, |pinocchio| = "
        f"{np.linalg.norm(b):.3g}")


def assert_same_bodies(tree, pm: pin.Model, root_atol: float) -> None:
    """nhgen's rigid bodies (``tree``: derive/urdf/tree.py, welded links combined) are
    Pinocchio's of the same file on its planar root (joint 1; locked joints reduced away):
    per joint, mass, centre of mass and inertia about it in the joint frame, and the joint's
    placement in its parent body. The root's inertia to ``root_atol`` (a corrected tensor's
    bound), every other to 1e-12."""
    for jid in range(1, pm.njoints):
        name = pm.names[jid]
        joint = None if jid == 1 else next(j for j in tree.joints if j.name == name)
        body = tree.bodies[tree.root if joint is None else joint.child]
        inertia = pm.inertias[jid]
        assert float(body.mass) == pytest.approx(inertia.mass, rel=1e-14), name
        np.testing.assert_allclose(np.array(body.com, float).ravel(), inertia.lever,
                                   rtol=0, atol=1e-12, err_msg=name)  # Pinocchio's sums
        np.testing.assert_allclose(np.array(body.inertia, float), inertia.inertia, rtol=0,
                                   atol=root_atol if joint is None else 1e-12, err_msg=name)
        if joint is not None:
            placement = pm.jointPlacements[jid]
            np.testing.assert_allclose(np.array(joint.origin.p, float).ravel(),
                                       placement.translation, atol=1e-12, err_msg=name)
            np.testing.assert_allclose(np.array(joint.origin.R, float), placement.rotation,
                                       atol=1e-9, err_msg=name)
