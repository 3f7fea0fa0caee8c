"""The posture figure's lines of an imported robot, from its tree (issue 29, item 5).

Every joint of the file whose child link is kept (moving, fixed or locked; a massless
subtree is left out) is a segment from its parent link's frame origin to its child link's
frame origin, both in the world (:meth:`UrdfRobot.point`):

    o_L(q) = p_body(q) + R_body(q) p_L,   segment(joint) = (o_parent, o_child),

so a chain of links is drawn as the chain of joint origins it is (the UR5: shoulder,
upper arm, forearm, three wrist links, tool flange). For a floor base also the base's
footprint, the rectangle in the base frame (at the base frame's height) around the origins
of the joints on the base link and its wheels' discs, and each wheel as a circle of its
radius about its centre in the plane normal to its axis (12 points).
"""

from __future__ import annotations

import sympy as sp

from derive.spec import Polyline
from derive.urdf.read import identifier

#: Points of a wheel's circle; margin of the footprint around the joint origins [m].
WHEEL_POINTS = 12
MARGIN = sp.Rational(1, 20)


def drawing(robot) -> tuple[Polyline, ...]:
    """Segments of every kept joint, and for a floor base its outline and wheels."""
    urdf, tree = robot.tree.urdf, robot.tree
    kept = tree.frames
    lines = [Polyline(identifier(j.name), (robot.point(j.parent), robot.point(j.child)))
             for j in urdf.joints.values() if j.child in kept and j.parent in kept]
    if robot.base != "floor":
        return tuple(lines)
    root = tree.root
    W = robot.world[root]
    wheel_joints = {j.name: j for j in tree.joints if j.name in robot.wheel_joints}
    radius = {w.name: w.radius for w in robot.wheels}
    xs, ys = [], []
    for j in urdf.joints.values():  # in the base frame: origins of the joints on the base
        if j.parent not in kept or kept[j.parent][0] != root:
            continue
        _, frame = kept[j.parent]
        o = frame.p + frame.R * j.offset
        r = radius.get(identifier(j.name), 0) if j.name in wheel_joints else 0
        if o[0].is_number and o[1].is_number and sp.sympify(r).is_number:
            xs += [o[0] - r, o[0] + r]
            ys += [o[1]]
    xs, ys = xs or [sp.Integer(0)], ys or [sp.Integer(0)]
    x0, x1 = min(xs) - MARGIN, max(xs) + MARGIN
    y0, y1 = min(ys) - MARGIN, max(ys) + MARGIN
    rect = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]
    outline = tuple(tuple(W.p + W.R * sp.Matrix([x, y, 0])) for x, y in rect)
    lines.append(Polyline("base_outline", outline, "base"))
    up = sp.Matrix([0, 0, 1])
    for name, jt in wheel_joints.items():
        a = jt.origin.R * jt.axis  # spin axis in the base frame (horizontal)
        d = sp.Matrix([-a[1], a[0], 0]) / sp.sqrt(a[0] ** 2 + a[1] ** 2)  # rolling direction
        r = radius[identifier(name)]
        pts = []
        for k in range(WHEEL_POINTS + 1):
            th = 2 * sp.pi * k / WHEEL_POINTS
            local = jt.origin.p + r * (sp.cos(th) * d + sp.sin(th) * up)
            pts.append(tuple(W.p + W.R * local))
        lines.append(Polyline(f"wheel_{identifier(name)}", tuple(pts), "base"))
    return tuple(lines)
