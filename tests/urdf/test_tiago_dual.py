"""TIAGo with two arms as example-robot-data ships it: tiago_dual.urdf, unedited, imported by
the model file tests/fixtures/tiago_dual/tiago_dual.py on its differential-drive base
(wheel_left_joint, wheel_right_joint), the torso lift and the two seven-joint arms free, every
other moving joint of the file locked at 0 by four patterns (locked={"head_*": 0.0,
"hand_*": 0.0, "caster_*": 0.0, "suspension_*": 0.0}: the head, the hands' 72 joints, the
casters' 8, the wheels' suspensions): 20 coordinates, 17 speeds.

As in tiago_no_hand.urdf, the two antenna tensors are indefinite by round-off and corrected
with one warning line each; the file's largest principal moment, the correction's scale, is
here the suspension links' 1 kg m^2. Pinocchio reads the same text on its planar root with
the same joints locked (pin.buildReducedModel); its bodies are nhgen's. The reduced dynamics
against Pinocchio's projected through S, at 20 random states: test_real_robots.py
(``tiago_dual``, slow: the derivation and the kernels' evaluation take ~8 s).
"""

from __future__ import annotations

import functools
import importlib.util
from pathlib import Path

import pytest

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402
from urdf_text import (  # noqa: E402
    assert_antenna_warnings,
    file_scale,
    moving_joints,
    with_warnings,
)

from derive.errors import ModelError  # noqa: E402
from derive.urdf import urdf_robot  # noqa: E402
from runtime import physical  # noqa: E402

MODEL_FILE = Path(__file__).resolve().parents[1] / "fixtures" / "tiago_dual" / "tiago_dual.py"
ARMS = tuple(f"arm_{side}_{k}" for side in ("left", "right") for k in range(1, 8))


@functools.cache
def imported():
    """(file text, the model file's module, the import's stderr lines)."""
    spec = importlib.util.spec_from_file_location("tiago_dual_model", MODEL_FILE)
    module = importlib.util.module_from_spec(spec)
    _, err = with_warnings(spec.loader.exec_module, module)
    return module.ROBOT.tree.urdf.path.read_text(), module, err


def test_the_file_imports_as_shipped_with_one_warning_per_antenna():
    """Nothing is reported but the two antenna tensors, each on one line: file:line of its
    <link>, the problem, the scale (the suspension links' 1 kg m^2), the correction."""
    text, _, err = imported()
    assert file_scale(text) == 1.0
    assert_antenna_warnings(err, text, "tiago_dual", "tiago_dual.urdf", "1")


def test_the_torso_and_two_arms_move_on_the_wheels_and_every_other_joint_is_locked():
    """The patterns lock exactly the file's moving joints other than the wheels, the torso
    and the arms (84 of 101, each at 0); the coordinates are the base's, the wheels', the
    torso's and the arms', the speeds the 17 rates of all but the base."""
    text, module, _ = imported()
    robot, model = module.ROBOT, module.MODEL
    free = {"wheel_left_joint", "wheel_right_joint", "torso_lift_joint",
            *(f"{a}_joint" for a in ARMS)}
    moving = moving_joints(text)
    assert len(moving) == 101
    assert robot.locked == {j: 0.0 for j in moving if j not in free}
    assert sorted({j.split("_")[0] for j in robot.locked}) == ["caster", "hand", "head",
                                                                "suspension"]
    assert [v.name for v in robot.coordinates] == [
        "x", "y", "yaw", "wheel_right", "wheel_left", "torso_lift", *ARMS]
    assert len(model.speeds) == 17 and model.tree_dynamics
    assert robot.wheel_joints == ("wheel_left_joint", "wheel_right_joint")


def test_tiago_dual_bodies_are_pinocchios():
    """Each rigid body (the base with its suspensions, casters and antennas welded on; each
    hand welded to its arm's last link) and each joint's placement are Pinocchio's on the same
    text with the same joints locked; the base's inertia within the antennas' correction."""
    text, module, _ = imported()
    robot = module.ROBOT
    pm = pin.buildModelFromXML(text, pin.JointModelPlanar())
    pm = pin.buildReducedModel(pm, [pm.getJointId(j) for j in robot.locked], pin.neutral(pm))
    assert pm.njoints - 1 == 1 + len(robot.tree.joints) == 1 + 2 + 1 + 14
    pin_reference.assert_same_bodies(robot.tree, pm, physical.TOLERANCE * file_scale(text))


CHAIN = """<robot name="two"><link name="a"/>
<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0"
iyz="0"/></inertial></link>
<joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/>
<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<link name="c"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0"
iyz="0"/></inertial></link>
<joint name="tool" type="fixed"><parent link="c"/><child link="t"/></joint><link name="t"/>
</robot>"""


@pytest.mark.parametrize("locked, problem", [
    ({"hand_*": 0.0}, "two.urdf: locked: the pattern 'hand_*' matches no moving joint of the "
                      "file (its moving joints: j1, j2); fix the pattern or remove it"),
    ({"t*": 0.0}, "two.urdf: locked: the pattern 't*' matches no moving joint of the file "
                  "(its moving joints: j1, j2); fix the pattern or remove it"),  # 'tool' fixed
    ({"j*": 0.0, "j[2]": 0.5}, "two.urdf: locked: joint 'j2' matches the patterns 'j*' (value "
                               "0.0) and 'j[2]' (value 0.5); name the joint with its value, "
                               "locked={'j2': 0.5}, or narrow a pattern"),
])
def test_a_locked_pattern_that_matches_no_moving_joint_or_two_values_is_one_line(locked,
                                                                                 problem):
    with pytest.raises(ModelError) as caught:
        urdf_robot("two.urdf", name="two", base="fixed", text=CHAIN, locked=locked)
    assert str(caught.value).splitlines() == [f"model 'two': {problem}"]


def test_a_joint_named_beside_a_pattern_keeps_its_own_value():
    robot = urdf_robot("two.urdf", name="two", base="fixed", text=CHAIN,
                       locked={"j*": 0.0, "j2": 0.5})
    assert robot.locked == {"j1": 0.0, "j2": 0.5} and robot.tree.joints == ()
