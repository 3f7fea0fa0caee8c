"""URDF files as their makers ship them: TIAGo unedited, and a small robot with TIAGo's two
defects, each against Pinocchio on the same file (Pinocchio loads them as they are).

TIAGo's antenna tensors are indefinite (principal moments -3.5e-8, 3.5e-8, 9.1e-8 kg m^2):
the smallest is within 1e-6 of the file's largest principal moment (0.551 kg m^2, the base),
so the import warns and uses the nearest positive semi-definite tensor (runtime/physical.py);
its effect on TIAGo's M is 1.4e-12 relative, so the imported kernels still agree with
Pinocchio on the unedited file to 1e-9. Point masses (0.1 kg, zero tensor) are accepted.

Also against Pinocchio, each failing on the bug it names: an <inertial> with a rotated origin
(R I R^T, not R^T I R) and mount(rpy=...) (R = rot_z(yaw) rot_y(pitch) rot_x(roll), URDF's
order, not the reverse).
"""

from __future__ import annotations

import functools
import re
import subprocess
import sys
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
from runtime import physical  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
TIAGO = "tiago_description/robots/tiago_no_hand.urdf"
TIAGO_WHEELS = ("wheel_left_joint", "wheel_right_joint")
DEFECTS = HERE / "models" / "tiago_defects.urdf"
TOL = 1e-9


def close(a, b, what):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.linalg.norm(a - b) <= TOL * max(np.linalg.norm(b), 1e-300), (
        f"{what}: |nhgen - pinocchio| = {np.linalg.norm(a - b):.3g}, |pinocchio| = "
        f"{np.linalg.norm(b):.3g}")


def file_tensor(text: str, link: str) -> np.ndarray:
    """The <inertia> of ``link`` as the file writes it (its own parse, not the importer's)."""
    block = re.search(rf'<link name="{link}">.*?<inertia ([^>]*)/>', text, re.S).group(1)
    v = {k: float(x) for k, x in re.findall(r'(\w+)="([^"]*)"', block)}
    return np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]],
                     [v["ixz"], v["iyz"], v["izz"]]])


def test_tiago_imports_unedited(capfd):
    """Two warning lines, naming the antenna links (file, line, link, the correction); the
    corrected tensors are within the tolerance of the file's; the wrist's point masses are
    bodies' parts with zero own inertia."""
    path = packaged(TIAGO)
    text = path.read_text()
    robot = urdf_robot(path, name="tiago", wheels=TIAGO_WHEELS)
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 2, err
    for line, link in zip(err, ("base_antenna_left_link", "base_antenna_right_link"),
                          strict=True):
        at = text[:text.index(f'<link name="{link}"')].count("\n") + 1
        assert line.startswith(f"warning: model 'tiago': tiago_no_hand.urdf:{at}: link "
                               f"'{link}': inertia tensor indefinite by round-off"), line
        assert "nearest positive semi-definite tensor" in line
    scale = max(physical.principal_moments(file_tensor(text, ln))[-1]
                for ln in ("base_link", "torso_fixed_link"))
    assert scale == pytest.approx(0.551, abs=1e-3)
    for link in ("base_antenna_left_link", "base_antenna_right_link"):
        used = np.array(robot.tree.urdf.links[link].inertia, float)
        given = file_tensor(text, link)
        assert np.linalg.eigvalsh(given).min() < -3e-8  # the file's: indefinite
        assert np.linalg.eigvalsh(used).min() >= -1e-20  # ours: positive semi-definite
        assert 0 < np.linalg.norm(used - given) <= physical.TOLERANCE * scale
    for link in ("arm_tool_link", "wrist_ft_link", "wrist_ft_tool_link"):
        ln = robot.tree.urdf.links[link]
        assert (ln.mass, ln.inertia) == (sp.Rational(1, 10), sp.zeros(3, 3))
    assert [v.name for v in robot.coordinates] == [
        "x", "y", "yaw", "wheel_right", "wheel_left", "torso_lift", "head_1", "head_2",
        *(f"arm_{k}" for k in range(1, 8))]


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


@functools.cache
def tiago_kernels():
    """TIAGo derived by the CLI from tests/urdf/makers/tiago.py (slow: minutes today)."""
    out = ROOT / ".cache" / "urdf" / "makers"
    subprocess.run([sys.executable, "-m", "derive", "--models", str(HERE / "makers"), "--out",
                    str(out)], cwd=ROOT, check=True, capture_output=True, timeout=3600)
    import generated
    from runtime import kernels as rk

    if str(out) not in generated.__path__:
        generated.__path__.append(str(out))
    k = rk.load("tiago")
    return k, np.array([prm["default"] for prm in rk.manifest("tiago")["params"]], float)


@pytest.mark.slow
def test_tiago_unedited_agrees_with_pinocchio():
    """M', V', G' of TIAGo imported from the unedited file agree with Pinocchio on the same
    unedited file (its indefinite antenna tensors as they are) to 1e-9."""
    k, p = tiago_kernels()
    path = packaged(TIAGO)
    robot = urdf_robot(path, name="tiago", wheels=TIAGO_WHEELS)
    pm, mp = reference(robot, path.read_text())
    compare_wheeled(k, p, robot, pm, mp, states=10)


def test_tiago_bodies_are_pinocchios():
    """Fast, in the default suite: TIAGo's rigid bodies as imported from the unedited file
    (fixed links welded, casters included, point masses kept, antennas corrected) are
    Pinocchio's bodies of the same file: mass, centre of mass and inertia about it in the
    joint frame, and every joint's placement in its parent body. The inertia of the base
    (which carries the antennas) within the correction, TOLERANCE x the file's scale."""
    path = packaged(TIAGO)
    robot = urdf_robot(path, name="tiago", wheels=TIAGO_WHEELS)
    pm = pin.buildModelFromXML(path.read_text(), pin.JointModelPlanar())
    bound = physical.TOLERANCE * 0.551
    for jid in range(1, pm.njoints):
        name = pm.names[jid]
        joint = None if jid == 1 else next(j for j in robot.tree.joints if j.name == name)
        body = robot.tree.bodies[robot.tree.root if joint is None else joint.child]
        inertia = pm.inertias[jid]
        assert float(body.mass) == pytest.approx(inertia.mass, rel=1e-14), name
        np.testing.assert_allclose(np.array(body.com, float).ravel(), inertia.lever,
                                   rtol=0, atol=1e-12, err_msg=name)  # Pinocchio's sums
        np.testing.assert_allclose(np.array(body.inertia, float), inertia.inertia, rtol=0,
                                   atol=bound if joint is None else 1e-12, err_msg=name)
        if joint is not None:
            placement = pm.jointPlacements[jid]
            np.testing.assert_allclose(np.array(joint.origin.p, float).ravel(),
                                       placement.translation, atol=1e-12, err_msg=name)
            np.testing.assert_allclose(np.array(joint.origin.R, float), placement.rotation,
                                       atol=1e-9, err_msg=name)
