"""Mimic joints: a follower's coordinate is multiplier * its leader's + offset, eliminated like
a locked joint, its body's inertia kept (tests/urdf/models/gripper_mimic.py: the right finger
follows the left, q_r = -q_l + 0.02 m; the knuckle follows the arm, q_k = 0.5 q_a + 0.3 rad).

Reference: Pinocchio's model of the same file with every joint free (mimic=False), projected
through the mimic map q_pin = P q + o (P constant, so v_pin = P q'):

    M' = P^T M_pin P,   V' = P^T (nle(q_pin, P q') - g_pin),   G' = P^T g_pin,

and the forward dynamics eta' = M'^-1 (tau - V' - G'), to 1e-9 relative at 20 random
states; and Pinocchio's own mimic model (mimic=True), whose
coordinates are ours, gives the same M and g.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from urdf_kernels import kernels

from derive.urdf import urdf_robot

pin = pytest.importorskip("pinocchio")

FILE = Path(__file__).resolve().parent / "models" / "gripper_mimic.urdf"
TOL = 1e-9
#: follower -> (leader, multiplier, offset), as the file says
COUPLING = {"finger_right_joint": ("finger_left_joint", -1.0, 0.02),
            "knuckle_joint": ("arm_joint", 0.5, 0.3)}


def close(a, b, what):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.linalg.norm(a - b) <= TOL * max(np.linalg.norm(b), 1e-300), (
        f"{what}: |nhgen - pinocchio| = {np.linalg.norm(a - b):.3g}, |pinocchio| = "
        f"{np.linalg.norm(b):.3g}")


def test_followers_have_no_coordinate_and_keep_their_bodies():
    robot = urdf_robot(FILE, name="gripper_mimic", base="fixed")
    assert [v.name for v in robot.coordinates] == ["arm", "finger_left"]
    assert [v.name for v in robot.inputs] == ["tau_arm", "f_finger_left"]
    mimic = {j.name: j.mimic for j in robot.tree.joints}
    assert mimic == {"arm_joint": None, "finger_left_joint": None, **COUPLING}
    model = robot.model()  # a mimic joint takes the tree route: the bodies are the tree's
    bodies = model.bodies or model.tree.bodies
    assert {b.name for b in bodies} == {"arm", "finger_left", "finger_right", "knuckle"}


def mimic_map(pm):
    """(P, o): q_pin = P q + o for nhgen's q = (arm, finger_left)."""
    ours = ["arm_joint", "finger_left_joint"]
    P, o = np.zeros((pm.nq, 2)), np.zeros(pm.nq)
    for jid in range(1, pm.njoints):
        name, k = pm.names[jid], pm.joints[jid].idx_q
        if name in ours:
            P[k, ours.index(name)] = 1.0
        else:
            leader, multiplier, offset = COUPLING[name]
            P[k, ours.index(leader)], o[k] = multiplier, offset
    return P, o


def test_mimic_pair_agrees_with_pinocchio_through_the_mimic_map():
    k, p = kernels("gripper_mimic")
    text = FILE.read_text()
    pm = pin.buildModelFromXML(text)  # every joint free: 4 coordinates
    pm.gravity = pin.Motion(np.array([0, 0, -9.81, 0, 0, 0.0]))
    coupled = pin.buildModelFromXML(text, mimic=True)  # Pinocchio's own coupling
    coupled.gravity = pm.gravity
    assert (pm.nq, coupled.nq) == (4, 2)
    P, o = mimic_map(pm)
    data, cdata = pm.createData(), coupled.createData()
    rng = np.random.default_rng(2900)
    for _ in range(20):
        q, qd = rng.uniform([-np.pi, 0], [np.pi, 0.04]), rng.uniform(-2, 2, 2)
        qp, v = P @ q + o, P @ qd
        M = pin.crba(pm, data, qp)
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(pm, data, qp)
        b = pin.nonLinearEffects(pm, data, qp, v) - g
        close(k.reduced_mass_matrix(q, p), P.T @ M @ P, "M' = P^T M P")
        close(k.reduced_gravity(q, p), P.T @ g, "G' = P^T g")
        close(k.reduced_bias(q, qd, p), P.T @ b, "V' = P^T (C v)")
        tau = rng.uniform(-3, 3, 2)  # the forward-dynamics kernel (its own V' + G' form)
        close(k.forward_dynamics(q, qd, tau, p)[2:],
              np.linalg.solve(P.T @ M @ P, tau - P.T @ (b + g)), "eta' = M'^-1 (tau - V' - G')")
        Mc = pin.crba(coupled, cdata, q)
        close(k.reduced_mass_matrix(q, p), np.triu(Mc) + np.triu(Mc, 1).T,
              "M' = Pinocchio's mimic model")
        close(k.reduced_gravity(q, p), pin.computeGeneralizedGravity(coupled, cdata, q),
              "G' = Pinocchio's mimic model")
