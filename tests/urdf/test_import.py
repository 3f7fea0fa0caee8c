"""What the importer makes of a URDF, checked by hand and by physics (no engine involved):
fixed joints welded by the parallel-axis theorem, locked and massless joints, exact numbers
and symbolic parameters, the base height and the wheels' speeds S."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from urdf_robots import imported, mobile_ur5_text, without

from derive.errors import ModelError
from derive.urdf import urdf_robot

TWO_LINKS = """<robot name="two">
  <link name="a">
    <inertial><origin xyz="0.1 0 0"/><mass value="2"/>
      <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="weld" type="{kind}">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 0.3 0" rpy="0 0 1.5707963267948966"/><axis xyz="0 0 1"/>
  </joint>
  <link name="b">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/>
      <inertia ixx="0.004" iyy="0.005" izz="0.006" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>"""


def test_fixed_joint_welds_by_parallel_axis_theorem():
    """b's centre of mass is at (0, 0.3) + rot_z(90 deg) (0.2, 0) = (0, 0.5); with a's at
    (0.1, 0): m = 3, c = (2 (0.1, 0) + (0, 0.5)) / 3, and about c each part adds
    m_i (|d|^2 1 - d d^T); b's axes are turned by 90 deg (its ixx and iyy swap)."""
    robot = urdf_robot("two.urdf", name="two", base="fixed", text=TWO_LINKS.format(kind="fixed"))
    (body,) = robot.tree.bodies.values()
    assert body.links == ("a", "b")
    assert body.mass == 3
    c = np.array([0.2, 0.5, 0.0]) / 3
    assert np.allclose(np.array(body.com, float).ravel(), c, atol=0, rtol=1e-15)
    d_a, d_b = np.array([0.1, 0, 0]) - c, np.array([0, 0.5, 0]) - c
    expected = (np.diag([0.01, 0.02, 0.03]) + np.diag([0.005, 0.004, 0.006])
         + 2 * (d_a @ d_a * np.eye(3) - np.outer(d_a, d_a))
         + 1 * (d_b @ d_b * np.eye(3) - np.outer(d_b, d_b)))
    np.testing.assert_allclose(np.array(body.inertia, float), expected, rtol=1e-14, atol=1e-16)
    assert all(isinstance(v, sp.Rational) for v in body.inertia), "exact arithmetic"


def test_locked_joint_is_welded_at_its_value():
    """A revolute joint locked at -90 deg turns b back: its centre of mass at (0.2, 0.3)."""
    robot = urdf_robot("two.urdf", name="two", base="fixed",
                       text=TWO_LINKS.format(kind="revolute"), locked={"weld": -sp.pi / 2})
    (body,) = robot.tree.bodies.values()
    c = (2 * np.array([0.1, 0, 0]) + np.array([0.2, 0.3, 0])) / 3
    np.testing.assert_allclose(np.array(body.com, float).ravel(), c, rtol=1e-15)
    free = urdf_robot("two.urdf", name="two", base="fixed",
                      text=TWO_LINKS.format(kind="revolute"))
    assert [v.name for v in free.coordinates] == ["weld"]


def test_massless_caster_is_the_file_without_it():
    """Declaring the caster massless gives the bodies of the file with the caster cut out."""
    declared = imported("mobile_ur5").model()
    cut = urdf_robot("mobile_ur5.urdf", name="mobile_ur5",
                     text=without(mobile_ur5_text(), "caster_swivel_joint"),
                     wheels=("left_wheel_joint", "right_wheel_joint")).model()
    assert declared.bodies == cut.bodies
    assert declared.coordinates == cut.coordinates


def test_numbers_are_exact_and_right_angles_snap():
    """UR5's rpy 1.57079632679 is pi/2 to 5e-12: read as exactly pi/2 (an exact signed
    permutation), and 0.089159 m as 89159/1000000."""
    robot = imported("ur5")
    lift = next(j for j in robot.tree.joints if j.name == "shoulder_lift_joint")
    assert lift.origin.R == sp.Matrix([[0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    pan = next(j for j in robot.tree.joints if j.name == "shoulder_pan_joint")
    assert pan.origin.p[2] == sp.Rational(89159, 1000000)


def test_symbolic_parameters_keep_the_file_values_as_defaults():
    robot = urdf_robot("mobile_ur5.urdf", name="m", text=mobile_ur5_text(),
                       wheels={"left_wheel_joint": "r", "right_wheel_joint": "r"},
                       massless=("caster_swivel_joint",),
                       symbolic=("m_wrist_3_link", "z_elbow_joint"))
    params = {p.name: p for p in robot.params}
    assert list(params) == ["m_wrist_3_link", "z_elbow_joint", "r", "g"]  # file order
    assert (params["m_wrist_3_link"].default, params["m_wrist_3_link"].unit) == (0.1879, "kg")
    assert (params["z_elbow_joint"].default, params["z_elbow_joint"].unit) == (0.425, "m")
    assert params["r"].default == 0.1  # the wheels' cylinder radius
    m = sp.Symbol("m_wrist_3_link", real=True)
    assert robot.tree.bodies["wrist_3_link"].mass == m
    # the base frame's height follows the (symbolic) wheel radius
    assert robot.world["chassis"].p[2] == sp.Symbol("r", real=True)
    with pytest.raises(ModelError, match="'m_gripper' matches no value"):
        urdf_robot("mobile_ur5.urdf", name="m", text=mobile_ur5_text(), symbolic=("m_gripper",))


def test_wheels_put_the_base_on_the_floor_and_roll():
    """The chassis frame is on the axle, one wheel radius (0.1 m) up; along q' = S eta
    every wheel's contact point is at rest: v_centre + omega x (-r e_z) = 0, with omega the
    wheel body's angular velocity from skew(omega) = R' R^T (computed here, not by S)."""
    robot = imported("mobile_ur5")
    assert robot.world["chassis"].p[2] == sp.Rational(1, 10)
    model = robot.model()
    q = [v.symbol for v in model.coordinates]
    eta = sp.symbols(f"e0:{model.null_space.shape[1]}", real=True)
    qd = model.null_space * sp.Matrix(eta)
    rng = np.random.default_rng(7)
    for wheel in model.wheels:
        body = next(b for b in model.bodies if b.name == wheel.body)
        R = body.rotation
        Rdot = sum((R.diff(qi) * qdi for qi, qdi in zip(q, qd, strict=True)), sp.zeros(3, 3))
        W = Rdot * R.T
        omega = sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
        v = sp.Matrix(wheel.centre).jacobian(q) * qd
        contact = v + omega.cross(sp.Matrix([0, 0, -wheel.radius]))
        f = sp.lambdify([q, eta], contact)
        for _ in range(5):
            val = np.asarray(f(rng.uniform(-3, 3, len(q)), rng.uniform(-2, 2, len(eta))), float)
            assert np.abs(val).max() < 1e-13
    assert model.null_space.shape == (11, 8)
    assert [v.name for v in model.speeds][:2] == ["left_wheel_dot", "right_wheel_dot"]



def test_physical_rules_tolerance_and_nearest_tensor():
    """runtime/physical.py: the tolerance is relative to the given scale (the file's largest
    principal moment), the triangle inequality is checked with it, and nearest_psd is the
    nearest positive semi-definite tensor (no random PSD tensor is closer)."""
    from runtime import physical

    antenna = np.array([[2.371e-08, 6.119e-08, 1.179e-08], [6.119e-08, 2.833e-08, 7.74e-09],
                        [1.179e-08, 7.74e-09, 3.849e-08]])
    assert physical.inertia_problems(1e-6, antenna) != []  # alone: far from PSD
    assert physical.inertia_problems(1e-6, antenna, scale=0.551) == []  # in TIAGo: round-off
    assert "triangle" in physical.inertia_problems(1.0, np.diag([1e-3, 1e-3, 1.0]))[0]
    assert physical.inertia_problems(1.0, np.diag([0.5, 0.5, 1.0])) == []  # a thin disc
    assert physical.inertia_problems(0.1, np.zeros((3, 3))) == []  # a point mass
    assert physical.mass_problems(1e15) and physical.mass_problems(float("inf"))
    assert physical.radius_problems(0.0) and physical.gravity_problems((0, 0, float("-inf")))
    fixed, change = physical.nearest_psd(antenna)
    assert np.linalg.eigvalsh(fixed).min() >= -1e-22
    assert change == pytest.approx(-np.linalg.eigvalsh(antenna).min(), rel=1e-9)
    rng = np.random.default_rng(5)
    for _ in range(200):
        A = rng.normal(size=(3, 3)) * 1e-8
        candidate = fixed + A @ A.T * rng.uniform(0, 1)
        assert np.linalg.norm(candidate - antenna) >= change * (1 - 1e-12)
