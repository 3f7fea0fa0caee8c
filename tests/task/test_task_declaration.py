"""A task in one declaration (issue 29, item 3): ``task=TaskDeclaration(tool=..., base=...,
axis=...)`` on an imported robot gives the output family "task", J and J' eta derived, and
where J is square det J factored into its singular set as for any family.

The arm below (yaw at the base, two pitch joints, links 0.4 m and 0.35 m, shoulder 0.3 m up)
has its tool point by hand,

    T = (rho cos q1, rho sin q1, 0.3 - 0.4 sin q2 - 0.35 sin(q2 + q3)),
    rho = 0.4 cos q2 + 0.35 cos(q2 + q3)

(URDF's rotation about +y turns the link's +x down for q > 0), so det J = +-l1 l2 sin(q3) rho:
the derived det J is compared with the determinant of the hand formula's Jacobian by
central differences, and its state factors with sin(q3) and rho.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from derive.errors import ModelError
from derive.mechanics import outputs
from derive.urdf import TaskDeclaration, urdf_robot

ARM = """<?xml version="1.0"?>
<robot name="arm3">
  <link name="base_link"/>
  <joint name="turn_joint" type="revolute">
    <parent link="base_link"/><child link="turret"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="turret"><inertial><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder_joint" type="revolute">
    <parent link="turret"/><child link="upper"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="upper"><inertial><origin xyz="0.2 0 0"/><mass value="2"/>
    <inertia ixx="0.01" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="fore"><inertial><origin xyz="0.17 0 0"/><mass value="1.5"/>
    <inertia ixx="0.01" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tool_joint" type="fixed">
    <parent link="fore"/><child link="tool"/><origin xyz="0.35 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
"""


def _robot(base: str = "fixed"):
    return urdf_robot("arm3.urdf", name="arm3", base=base, text=ARM)


def tool_by_hand(q: np.ndarray) -> np.ndarray:
    q1, q2, q3 = q
    rho = 0.4 * math.cos(q2) + 0.35 * math.cos(q2 + q3)
    return np.array([rho * math.cos(q1), rho * math.sin(q1),
                     0.3 - 0.4 * math.sin(q2) - 0.35 * math.sin(q2 + q3)])


def test_a_square_task_gets_det_J_and_its_singular_set():
    model = _robot().model(task=TaskDeclaration(tool="tool"))
    (fam,) = model.outputs
    assert fam.name == "task" and [o.name for o in fam.outputs] == ["x_tool", "y_tool",
                                                                    "z_tool"]
    fa = outputs.analyse_family(model, fam, sp.eye(3))
    assert fa.decoupling.shape == (3, 3) and fa.det is not None
    det = sp.lambdify(list(model.q), fa.det, "numpy")
    rng = np.random.default_rng(3)
    h = 1e-6
    for _ in range(6):
        q = rng.uniform(-2.5, 2.5, 3)
        J = np.column_stack([(tool_by_hand(q + h * e) - tool_by_hand(q - h * e)) / (2 * h)
                             for e in np.eye(3)])
        assert float(det(*q)) == pytest.approx(np.linalg.det(J), rel=1e-6, abs=1e-9)
    q1, q2, q3 = model.q
    states = [f.factor for f in fa.factors if f.kind == "state"]
    rho = sp.Rational(2, 5) * sp.cos(q2) + sp.Rational(7, 20) * sp.cos(q2 + q3)
    for expected in (sp.sin(q3), rho):
        assert any(sp.simplify(sp.expand_trig(f / expected)).is_number for f in states), \
            (expected, states)


def test_fewer_outputs_than_speeds_is_a_redundant_task_without_det():
    """On a floor base (pushed by forces, q' = eta: six speeds) the tool and base points are
    5 outputs: J is 5 x 6, its rows dh/dq, and no det J is formed."""
    model = _robot("floor").model(task=TaskDeclaration(tool="tool", base="turret"))
    fam = model.outputs[0]
    assert [o.name for o in fam.outputs] == ["x_turret", "y_turret", "x_tool", "y_tool",
                                             "z_tool"]
    fa = outputs.analyse_family(model, fam, sp.eye(6))
    assert fa.det is None and fa.factors == () and fa.decoupling.shape == (5, 6)
    h = sp.Matrix([o.expr for o in fam.outputs])
    assert sp.simplify(fa.decoupling - h.jacobian(model.q)) == sp.zeros(5, 6)
    assert fa.relative_degrees == (2,) * 5


def test_a_tool_axis_adds_its_world_x_and_y_components():
    model = _robot().model(task=TaskDeclaration(tool="tool", axis="z"))
    names = [o.name for o in model.outputs[0].outputs]
    assert names == ["x_tool", "y_tool", "z_tool", "tool_z_x", "tool_z_y"]
    # the tool's z axis R_z(q1) R_y(q2 + q3) e_z = (sin(q2 + q3) cos q1, sin(q2 + q3) sin q1, .)
    axis = sp.lambdify(list(model.q), [o.expr for o in model.outputs[0].outputs[3:]], "numpy")
    for q1, q2, q3 in np.random.default_rng(5).uniform(-3, 3, (5, 3)):
        assert np.allclose(axis(q1, q2, q3), [math.sin(q2 + q3) * math.cos(q1),
                                              math.sin(q2 + q3) * math.sin(q1)], atol=1e-12)
    with pytest.raises(ModelError, match="5 outputs for 3 inputs: Phi is not square"):
        outputs.analyse_family(model, model.outputs[0], sp.eye(3))


@pytest.mark.parametrize("decl, match", [
    (TaskDeclaration(tool="hand"), r"'hand' is not a link of the model \(links: "),
    (TaskDeclaration(tool="tool", base="base_link"), r"task.base.*needs base='floor'"),
    (TaskDeclaration(tool="tool", axis="w"), r"task.axis.*'w' is not one of x, y, z"),
])
def test_a_bad_declaration_is_one_model_error(decl, match):
    with pytest.raises(ModelError, match=match):
        _robot().model(task=decl)
