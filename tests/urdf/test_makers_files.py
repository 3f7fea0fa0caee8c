"""URDF files as their makers ship them: a small robot with TIAGo's two defects (an antenna
tensor indefinite by round-off, a point mass) against Pinocchio on the same file (Pinocchio
loads it as it is). TIAGo's own unedited file: test_tiago_unedited.py.

Also against Pinocchio, each failing on the bug it names: an <inertial> with a rotated origin
(R I R^T, not R^T I R) and mount(rpy=...) (R = rot_z(yaw) rot_y(pitch) rot_x(roll), URDF's
order, not the reverse).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402
from urdf_kernels import kernels  # noqa: E402
from urdf_robots import BASE, UR5, without  # noqa: E402

from derive.urdf import packaged, urdf_robot  # noqa: E402
from derive.urdf.assemble import mount  # noqa: E402

HERE = Path(__file__).resolve().parent
DEFECTS = HERE / "models" / "tiago_defects.urdf"
TOL = 1e-9


def close(a, b, what):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.linalg.norm(a - b) <= TOL * max(np.linalg.norm(b), 1e-300), (
        f"{what}: |nhgen - pinocchio| = {np.linalg.norm(a - b):.3g}, |pinocchio| = "
        f"{np.linalg.norm(b):.3g}")


def compare_wheeled(k, p, robot, pm, mp, states=20, seed=2901):
    """M', V', G' of the kernels against Pinocchio projected through S (pin_reference)."""
    q_sym = [v.symbol for v in robot.coordinates]
    S_sym = robot.null_space
    n, m = S_sym.shape
    qd_sym = sp.symbols(f"_qd0:{n}", real=True)
    S_dot = sp.lambdify([q_sym, qd_sym], sum(
        (S_sym.diff(qi) * qdi for qi, qdi in zip(q_sym, qd_sym, strict=True)), sp.zeros(n, m)))
    rng = np.random.default_rng(seed)
    for _ in range(states):
        q, eta = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, m)
        S = np.asarray(k.null_space(q, p), float)
        Sd = np.asarray(S_dot(q, S @ eta), float)
        M_red, V_red, G_red = pin_reference.reduced(pm, mp, q, eta, S, Sd)
        close(k.reduced_mass_matrix(q, p), M_red, "S^T M S")
        close(k.reduced_bias(q, eta, p), V_red, "S^T (M S' eta + V)")
        close(k.reduced_gravity(q, p), G_red, "S^T G")


def reference(robot, text: str):
    height = float(robot.world[robot.tree.root].p[2])
    pm = pin_reference.model(text, True, height)
    joints = {j: q.name for j, q in robot.joint_coordinates.items()}
    return pm, pin_reference.Mapping(pm, [v.name for v in robot.coordinates], joints, True)


def test_tiago_defects_agree_with_pinocchio_on_the_same_file():
    """The small robot of tests/urdf/models/tiago_defects.py (derived by the CLI): the antenna
    corrected, the point mass kept, the rotated inertial turned R I R^T; Pinocchio reads the
    file as it is (the caster cut off, as massless= does)."""
    k, p = kernels("tiago_defects")
    text = DEFECTS.read_text()
    robot = urdf_robot(DEFECTS, name="tiago_defects",
                       wheels=("left_wheel_joint", "right_wheel_joint"),
                       massless=("caster_swivel_joint",))
    pm, mp = reference(robot, without(text, "caster_swivel_joint"))
    compare_wheeled(k, p, robot, pm, mp)


def test_rotated_inertial_origin_is_R_I_R_transposed():
    """The arm link's <inertial> origin has rpy (0.4, -0.7, 1.1): its tensor about the centre
    of mass in the link frame is R I R^T, which is Pinocchio's inertia of that body (the tool's
    point mass welded on, as in both)."""
    robot = urdf_robot(DEFECTS, name="d", wheels=("left_wheel_joint", "right_wheel_joint"),
                       massless=("caster_swivel_joint",))
    body = robot.tree.bodies["upper_arm"]
    pm = pin.buildModelFromXML(without(DEFECTS.read_text(), "caster_swivel_joint"))
    inertia = pm.inertias[pm.getJointId("shoulder_joint")]
    assert float(body.mass) == pytest.approx(inertia.mass, rel=1e-15)
    np.testing.assert_allclose(np.array(body.com, float).ravel(), inertia.lever, rtol=1e-13)
    np.testing.assert_allclose(np.array(body.inertia, float), inertia.inertia, rtol=1e-12,
                               atol=1e-15)


def test_mount_rpy_is_urdf_order_against_pinocchio():
    """The UR5 mounted with xyz, rpy on the base: its tool0 frame in the base frame is
    Pinocchio's, which appends the UR5's own model at arm_mount with the placement
    SE3(rpyToMatrix(rpy), xyz) (URDF's rpy: rot_z(yaw) rot_y(pitch) rot_x(roll))."""
    xyz, rpy = (0.05, -0.02, 0.01), (0.3, -0.5, 0.9)
    text = mount(BASE, packaged(UR5), at="arm_mount", arm_root="base_link", name="m",
                 xyz=xyz, rpy=rpy)
    robot = urdf_robot("m.urdf", name="m", text=text, base="fixed",
                       massless=("caster_swivel_joint",))
    base = pin.buildModelFromXML(without(BASE.read_text(), "caster_swivel_joint"))
    arm = pin.buildModelFromXML(packaged(UR5).read_text())
    placement = pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.array(xyz))
    pm = pin.appendModel(base, arm, base.getFrameId("arm_mount"), placement)
    data = pm.createData()
    names = [v.name for v in robot.coordinates]
    point = sp.lambdify([robot.coordinates[i].symbol for i in range(len(names))],
                        sp.Matrix(robot.point("tool0")))
    rotation = sp.lambdify([v.symbol for v in robot.coordinates], robot.rotation("tool0"))
    mp = pin_reference.Mapping(pm, names, {j: q.name for j, q in
                                           robot.joint_coordinates.items()}, False)
    rng = np.random.default_rng(2902)
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, len(names))
        pin.framesForwardKinematics(pm, data, mp.q(q))
        tool = data.oMf[pm.getFrameId("tool0")]
        np.testing.assert_allclose(np.ravel(point(*q)), tool.translation, atol=1e-12)
        np.testing.assert_allclose(rotation(*q), tool.rotation, atol=1e-12)
