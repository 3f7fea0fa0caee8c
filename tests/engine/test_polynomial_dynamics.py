"""The polynomial route (derive/mechanics/polynomial_dynamics.py: M, Christoffel V,
M' = S^T M S, V' = S^T (M S' eta + V(q, S eta))) against the expression route
(lagrangian.py and reduced.py's body-by-body Kane terms) on a small wheeled arm in the
product form: the same expressions entry by entry. (Pinocchio checks both on the UR5 and
the UR5 on wheels, tests/urdf/.)"""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from derive.mechanics import lagrangian, polynomial_dynamics, reduced, spatial, trigform
from derive.mechanics.planar import trig_form
from derive.urdf import packaged, urdf_robot
from derive.urdf.assemble import mount

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wheeled_arm():
    """The diff-drive base with the UR5 on it, shoulder pan, elbow and wrist 1 locked: eight
    coordinates, a yaw-pitch-yaw-pitch chain (the product form), S(q) of the wheels."""
    text = mount(ROOT / "derive" / "models" / "urdf" / "diff_drive_base.urdf",
                 packaged("ur_description/urdf/ur5_robot.urdf"), at="arm_mount",
                 arm_root="base_link", name="wheeled_arm")
    robot = urdf_robot("wheeled_arm.urdf", text=text, name="wheeled_arm", base="floor",
                       wheels=("left_wheel_joint", "right_wheel_joint"),
                       massless=("caster_swivel_joint",),
                       locked={"shoulder_pan_joint": 0.0, "elbow_joint": 0.0,
                               "wrist_1_joint": 0.0})
    return robot.model(), robot.null_space


def test_both_routes_give_the_same_dynamics(wheeled_arm):
    model, S = wheeled_arm
    assert trigform.choose(model) == "product" and S != sp.eye(len(model.q))
    with trig_form("product"):
        angular = spatial.angular_jacobians(model)
        M, V, M_red, V_red = polynomial_dynamics.dynamics(model, S, angular)
        M_expr = lagrangian.mass_matrix(model, angular)
        assert M == M_expr
        assert V == lagrangian.christoffel_bias(model, M_expr)
        M_kane, V_kane = reduced.reduced_mass_and_bias(model, S, angular)
    assert M_red == M_kane
    assert V_red == V_kane
    assert V_red.has(*model.eta) and not V_red.has(*model.qd[:3])  # no base rates


def test_a_parameter_in_a_denominator_leaves_it_to_the_expression_route(wheeled_arm):
    model, S = wheeled_arm
    r = sp.Symbol("r_left_wheel_joint", real=True)
    with trig_form("product"):
        assert polynomial_dynamics.dynamics(model, S / r, {}) is None
