"""Joint transforms and joint rates of a kinematic tree (derive/spec.py, KinematicTree).

A joint places its child's frame in its parent's frame (URDF's convention: the child's frame
is the joint frame after the motion), with (R_o, p_o) the joint's origin, e its unit axis and
theta its displacement:

    revolute, continuous:  R = R_o Rot(e, theta),  d = p_o;
    prismatic:             R = R_o,                d = p_o + R_o e theta;
    fixed:                 R = R_o,                d = p_o,

(R maps child-frame vectors to the parent frame, d is the child's origin in the parent).
theta is the joint's coordinate, or m theta_leader + c for a joint that mimics another.
Rot(e, a) is an elementary rotation for e = +-x, +-y, +-z, else Rodrigues' formula
1 + sin(a) K + (1 - cos(a)) K^2 with K = [e]x.
"""

from __future__ import annotations

import sympy as sp

from derive.errors import ModelError
from derive.spec import ROTATIONS, Model, TreeJoint


def axis_rotation(axis: sp.Matrix, angle: sp.Expr) -> sp.Matrix:
    """Rot(axis, angle) for a unit ``axis`` (module docstring)."""
    for k, name in enumerate("xyz"):
        unit = sp.eye(3)[:, k]
        if axis == unit:
            return ROTATIONS[name](angle)
        if axis == -unit:
            return ROTATIONS[name](-angle)
    x, y, z = axis
    K = sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return sp.eye(3) + sp.sin(angle) * K + (1 - sp.cos(angle)) * K * K


def displacements(model: Model) -> dict[str, sp.Expr]:
    """{moving joint: theta(q)}: its coordinate, or m theta_leader + c (a mimic joint)."""
    tree = model.tree
    coordinates = {v.name: v.symbol for v in model.coordinates}
    joints = {j.name: j for j in tree.joints}
    out: dict[str, sp.Expr] = {}

    def theta(j: TreeJoint, seen: tuple[str, ...]) -> sp.Expr:
        if j.name in out:
            return out[j.name]
        if j.mimic is None:
            if j.coordinate not in coordinates:
                raise ModelError(model.name, f"tree joint {j.name!r} coordinate",
                                 f"{j.coordinate!r} is not a coordinate of the model; "
                                 "declare it in coordinates or fix the name")
            out[j.name] = coordinates[j.coordinate]
            return out[j.name]
        leader, multiplier, offset = j.mimic
        if leader not in joints or joints[leader].kind == "fixed" or leader in seen:
            why = ("is not a moving joint of the tree" if leader not in joints
                   or joints[leader].kind == "fixed" else "mimics it back (a cycle)")
            raise ModelError(model.name, f"tree joint {j.name!r} mimic",
                             f"its leader {leader!r} {why}; name a moving joint")
        value = (sp.nsimplify(multiplier) * theta(joints[leader], (*seen, j.name))
                 + sp.nsimplify(offset))
        out[j.name] = value
        return value

    for j in tree.joints:
        if j.kind != "fixed":
            theta(j, ())
    return out


def transform(joint: TreeJoint, theta: sp.Expr | None) -> tuple[sp.Matrix, sp.Matrix]:
    """(R, d) of the child's frame in the parent's (module docstring)."""
    R_o, p_o = joint.origin
    e = joint.unit_axis
    if joint.kind in ("revolute", "continuous"):
        return R_o * axis_rotation(e, theta), p_o
    if joint.kind == "prismatic":
        return R_o, p_o + R_o * e * theta
    return R_o, p_o


def check_tree(model: Model) -> None:
    """The first three coordinates are the floor base's, every joint's coordinate or leader
    exists, every axis is a unit vector (at the defaults)."""
    tree = model.tree
    names = [v.name for v in model.coordinates]
    if tree.base == "floor" and tuple(names[:3]) != tuple(tree.base_coordinates):
        raise ModelError(model.name, "tree base", f"a floor base moves by the first three "
                         f"coordinates {tree.base_coordinates}; the model's are "
                         f"{tuple(names[:3])}: put x, y, yaw first")
    defaults = {prm.symbol: prm.default for prm in model.params}
    for j in tree.joints:
        if j.kind == "fixed":
            continue
        length = float(sp.sqrt(sum(sp.sympify(a) ** 2 for a in j.axis)).xreplace(defaults))
        if abs(length - 1) > 1e-9:
            raise ModelError(model.name, f"tree joint {j.name!r} axis",
                             f"{tuple(j.axis)} has length {length:.6g}; give a unit vector")
    displacements(model)
