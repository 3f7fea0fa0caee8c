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
