"""The URDF robots of the tests: the published files (example-robot-data) and the assembly.

Each entry: the URDF text, its display name and the import options; ``imported(key)`` reads
it with nhgen (cached), ``reference(key)`` gives Pinocchio's model and the coordinate map.
"""

from __future__ import annotations

import functools
from pathlib import Path

from derive.urdf import packaged, urdf_robot
from derive.urdf.assemble import mount, write

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "derive" / "models" / "urdf" / "diff_drive_base.urdf"
UR5 = "ur_description/urdf/ur5_robot.urdf"
PENDULUM = "double_pendulum_description/urdf/double_pendulum.urdf"
WHEELS = ("left_wheel_joint", "right_wheel_joint")


@functools.cache
def mobile_ur5_text() -> str:
    return mount(BASE, packaged(UR5), at="arm_mount", arm_root="base_link", name="mobile_ur5")


ROBOTS = {
    "ur5": lambda: (packaged(UR5).read_text(), "ur5_robot.urdf", dict(base="fixed")),
    "double_pendulum": lambda: (packaged(PENDULUM).read_text(), "double_pendulum.urdf",
                                dict(base="fixed")),
    # The UR5 sliding freely on the floor (planar root, no wheels).
    "ur5_floor": lambda: (packaged(UR5).read_text(), "ur5_robot.urdf", dict(base="floor")),
    # The assembly: the diff-drive base with the caster left out, the UR5 on its mount.
    "mobile_ur5": lambda: (mobile_ur5_text(), "mobile_ur5.urdf",
                           dict(base="floor", wheels=WHEELS, massless=("caster_swivel_joint",))),
    # The same with the caster locked straight (its mass welded to the chassis).
    "mobile_ur5_locked": lambda: (mobile_ur5_text(), "mobile_ur5.urdf",
                                  dict(base="floor", wheels=WHEELS,
                                       locked={"caster_swivel_joint": 0.0,
                                               "caster_wheel_joint": 0.0})),
}


@functools.cache
def imported(key: str):
    text, name, options = ROBOTS[key]()
    return urdf_robot(name, name=key, text=text, **options)


def reference(key: str):
    """(Pinocchio model, Mapping) of robot ``key``; a locked joint is locked in Pinocchio too
    (pinocchio.buildReducedModel), a massless one cut off the text."""
    import numpy as np
    import pin_reference
    import pinocchio as pin

    text, _, options = ROBOTS[key]()
    robot = imported(key)
    floor = options["base"] == "floor"
    height = float(robot.world[robot.tree.root].p[2]) if floor else 0.0
    for joint in options.get("massless", ()):
        text = without(text, joint)
    pm = pin_reference.model(text, floor, height)
    locked = options.get("locked", {})
    if locked:
        ids = [pm.getJointId(j) for j in locked]
        q0 = pin.neutral(pm)
        for j, value in locked.items():
            jm = pm.joints[pm.getJointId(j)]
            q0[jm.idx_q:jm.idx_q + jm.nq] = ([np.cos(value), np.sin(value)] if jm.nq == 2
                                             else [value])
        pm = pin.buildReducedModel(pm, ids, q0)
    names = [v.name for v in robot.coordinates]
    joints = {j: q.name for j, q in robot.joint_coordinates.items()}
    return pm, pin_reference.Mapping(pm, names, joints, floor)


def without(text: str, joint: str) -> str:
    """The URDF text without ``joint`` and the links below it (yourdfpy writes it)."""
    import io

    import yourdfpy

    load = dict(build_scene_graph=False, load_meshes=False)
    robot = yourdfpy.URDF.load(io.BytesIO(text.encode()), **load).robot
    drop, todo = set(), [next(j.child for j in robot.joints if j.name == joint)]
    while todo:
        link = todo.pop()
        drop.add(link)
        todo += [j.child for j in robot.joints if j.parent == link]
    robot.links = [ln for ln in robot.links if ln.name not in drop]
    robot.joints = [j for j in robot.joints if j.child not in drop]
    return write(yourdfpy.URDF(robot=robot, filename_handler=yourdfpy.filename_handler_null,
                               **load))
