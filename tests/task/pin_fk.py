"""Pinocchio's forward kinematics of the imported robots, on the same URDF text (its own
parser): the independent reference of tests/task/. A floor base is Pinocchio's planar root
joint at the height its wheels put the base frame; coordinates map to joints by name (the
importer's default: the joint's name without "_joint")."""

from __future__ import annotations

import io
import math

import numpy as np
import pinocchio as pin
import yourdfpy

#: repository model -> (floor base, base frame height [m], joints left out as massless)
CASES = {"ur5": (False, 0.0, ()),
         "mobile_ur5": (True, 0.1, ("caster_swivel_joint", "caster_wheel_joint"))}
#: models derived by the tests into a folder of their own (tests/fixtures/tiago/): TIAGo's
#: root link base_footprint is on the floor (its wheels touch it there)
OUTSIDE = {"tiago": (True, 0.0, ())}
PACKAGED = {"ur5": "ur_description/urdf/ur5_robot.urdf",
            "tiago": "tiago_description/robots/tiago_no_hand.urdf"}


def urdf_text(model: str) -> str:
    """The URDF text the model was imported from."""
    if model == "mobile_ur5":
        from derive.models.mobile_ur5 import URDF

        return URDF
    from derive.urdf import packaged

    return packaged(PACKAGED[model]).read_text()


def parsed(model: str) -> yourdfpy.URDF:
    return yourdfpy.URDF.load(io.BytesIO(urdf_text(model).encode()), load_meshes=False,
                              build_scene_graph=False)


class Kinematics:
    """``Kinematics(model, names)(q)`` -> {link: world position (3,)} at nhgen's q."""

    def __init__(self, model: str, names: tuple[str, ...]):
        floor, height, _ = {**CASES, **OUTSIDE}[model]
        text = urdf_text(model)
        self.floor, self.names = floor, names
        self.pm = (pin.buildModelFromXML(text, pin.JointModelPlanar()) if floor
                   else pin.buildModelFromXML(text))
        if floor:
            self.pm.jointPlacements[1] = pin.SE3(np.eye(3), np.array([0.0, 0.0, height]))
        self.data = self.pm.createData()

    def pin_q(self, q: np.ndarray) -> np.ndarray:
        qp = pin.neutral(self.pm)
        if self.floor:
            qp[:4] = [q[0], q[1], math.cos(q[2]), math.sin(q[2])]
        for jid in range(2 if self.floor else 1, self.pm.njoints):  # a locked joint: neutral, 0
            jn = self.pm.joints[jid]
            name = self.pm.names[jid].removesuffix("_joint")
            if name not in self.names:
                continue
            v = q[self.names.index(name)]
            if jn.nq == 2:
                qp[jn.idx_q:jn.idx_q + 2] = [math.cos(v), math.sin(v)]
            else:
                qp[jn.idx_q] = v
        return qp

    def __call__(self, q: np.ndarray, links=None) -> dict[str, np.ndarray]:
        pin.framesForwardKinematics(self.pm, self.data, self.pin_q(np.asarray(q, float)))
        links = links or [f.name for f in self.pm.frames]
        return {ln: self.data.oMf[self.pm.getFrameId(ln)].translation.copy() for ln in links}


def J_by_hand(task, S, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """J = d task / d q S(q), by central differences of ``task`` along each column of S."""
    Sq = S(q)
    return np.column_stack([(task(q + h * Sq[:, j]) - task(q - h * Sq[:, j])) / (2 * h)
                            for j in range(Sq.shape[1])])


def posture_gradient(task, S, q: np.ndarray, target: dict[int, float]) -> float:
    """|Z^T S_P^T (q_P^d - q_P)|, Z an orthonormal basis of null J (W = I)."""
    J = J_by_hand(task, S, q)
    Z = np.linalg.svd(J)[2][J.shape[0]:].T
    rows = sorted(target)
    S_P = S(q)[rows]
    return float(np.linalg.norm(Z.T @ (S_P.T @ (np.array([target[i] for i in rows])
                                                 - q[rows]))))
