"""One URDF from two: an arm mounted on a base through a fixed joint (yourdfpy writes it).

    text = mount(base="diff_drive_base.urdf", arm=packaged("ur_description/urdf/ur5_robot.urdf"),
                 at="arm_mount", arm_root="base_link", name="mobile_ur5")

The arm's links from ``arm_root`` down (its links above, such as a "world" frame, are left
out) are joined to the base's link ``at`` by a fixed joint ``<at>_to_<arm_root>`` at ``xyz``
(m) and ``rpy`` (rad) in ``at``'s frame. Both files are read (and checked) first, so that a
bad part is reported in its own file's lines; the result is URDF text that nhgen
(``from_urdf(..., text=...)``) and any other URDF tool read alike.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from derive.errors import ModelError, Problems
from derive.urdf.read import Values, read, resolve


def mount(base: Path | str, arm: Path | str, *, at: str, name: str,
          arm_root: str | None = None, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> str:
    """URDF text of ``arm`` (from its link ``arm_root``, default its root) mounted on the
    link ``at`` of ``base`` (module docstring)."""
    import trimesh.transformations as tra
    import yourdfpy

    base, arm = resolve(base), resolve(arm)  # relative to the model file's folder
    for path in (base, arm):  # every check, with the file's own line numbers (the warnings
        problems = Problems(name, quiet=True)  # come when the mounted text is read)
        read(path, name, Values(), problems=problems)
        problems.check()
    load = dict(build_scene_graph=False, load_meshes=False, build_collision_scene_graph=False)
    b = yourdfpy.URDF.load(str(base), **load).robot
    a = yourdfpy.URDF.load(str(arm), **load).robot
    if at not in {ln.name for ln in b.links}:
        raise ModelError(name, f"{Path(base).name}: link '{at}'",
                         f"no such link to mount the arm on (links: "
                         f"{', '.join(ln.name for ln in b.links)})")
    children = {}
    for jt in a.joints:
        children.setdefault(jt.parent, []).append(jt)
    roots = {ln.name for ln in a.links} - {jt.child for jt in a.joints}
    root = arm_root or sorted(roots)[0]
    if root not in {ln.name for ln in a.links}:
        raise ModelError(name, f"{Path(arm).name}: link '{root}'", "no such link to mount by")
    keep, joints, todo = {root}, [], [root]
    while todo:
        for jt in children.get(todo.pop(), ()):
            keep.add(jt.child)
            joints.append(jt)
            todo.append(jt.child)
    links = [ln for ln in a.links if ln.name in keep]
    if not any(ln.inertial is not None and ln.inertial.mass for ln in links):
        heavy = [ln.name for ln in a.links if ln.inertial is not None and ln.inertial.mass]
        raise ModelError(name, f"{Path(arm).name}: arm_root '{root}'",
                         "carries no mass and nothing below it does: the mounted arm would be "
                         "empty; mount by a link at or above its links with mass ("
                         f"{', '.join(heavy) or 'none'}), e.g. arm_root="
                         f"{(heavy or sorted(roots))[0]!r}")
    clash = sorted(keep & {ln.name for ln in b.links}) or sorted(
        {jt.name for jt in joints} & {jt.name for jt in b.joints})
    if clash:
        raise ModelError(name, f"{Path(arm).name}: '{clash[0]}'",
                         f"named in both {Path(base).name} and {Path(arm).name}; rename one")
    origin = tra.compose_matrix(translate=np.asarray(xyz, float), angles=np.asarray(rpy, float))
    joint = yourdfpy.Joint(name=f"{at}_to_{root}", type="fixed", parent=at, child=root,
                           origin=origin)
    robot = yourdfpy.Robot(name=name, links=[*b.links, *links],
                           joints=[*b.joints, joint, *joints], materials=[*b.materials])
    return write(yourdfpy.URDF(robot=robot, filename_handler=yourdfpy.filename_handler_null,
                               **load))


def write(urdf) -> str:
    """A yourdfpy URDF as text, one element per line (mesh file names as they are)."""
    from lxml import etree

    return etree.tostring(urdf.write_xml(), pretty_print=True, xml_declaration=True,
                          encoding="utf-8").decode()
