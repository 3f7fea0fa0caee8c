"""Robots from their URDF files: ``from_urdf(path, name=..., ...)`` returns a Model.

    from derive.urdf import from_urdf, packaged
    MODEL = from_urdf(packaged("ur_description/urdf/ur5_robot.urdf"), name="ur5",
                      base="fixed")

``path`` relative: relative to the folder of the model file that calls from_urdf. Every
problem of the file and the options is reported in one run, one line each (file:line, link or
joint, problem, fix); the numbers obey runtime/physical.py (a point mass is fine; a tensor
indefinite only by round-off, within 1e-6 of the file's largest principal moment, is replaced
by the nearest positive semi-definite one with a warning line).

Options (every joint named must be a joint of the file; each mistake is one error line):
    base       "floor" (default): the root link moves on the floor, coordinates x, y, yaw;
               "fixed": the root link is the world frame.
    wheels     joints that roll without slipping on the floor: names (the radius is the
               child link's cylinder or sphere radius) or {joint: radius_m}. Continuous or
               revolute, on the root link, spin axis horizontal; the base frame then sits at
               the height that puts the wheels on the floor.
    massless   joints whose child link and everything below are left out (passive casters).
    locked     {joint: value} (rad or m): the joint is held at the value, its child welded on;
               a key with *, ? or [ is an fnmatch pattern over the moving joints of the file
               ({"hand_*": 0.0}: every hand joint), each pattern matching at least one.
    actuated   joints with an input (default: every moving joint); torque tau_<q> for a
               revolute joint, force f_<q> for a prismatic one.
    symbolic   parameters kept symbolic (names or fnmatch patterns, e.g. ("m_wrist_3_link",
               "x_elbow_joint")); every other number of the file is an exact rational.
               Names: m_<link>, cx_/cy_/cz_<link>, Ixx_ ... Iyz_<link>, x_/y_/z_<joint>,
               r_<wheel joint> (derive/urdf/read.py, Values); g (9.81 m/s^2) always is one.
    names      {joint: coordinate name}; by default the joint's name without "_joint" (as a
               symbol: accents dropped, other characters _); each must be a valid, unique
               name, else the error names the joint and this fix.
    text       the URDF itself as a string (``path`` then only names it in messages), e.g.
               what derive.urdf.assemble.mount returns.
    task       TaskDeclaration(tool="<link>", base="<link>", axis=None): the output family
               "task" of the tool link's origin (and, with axis, that axis' direction) and,
               for a floor base, a base link's origin on the ground (derive/mechanics/task.py);
               J is derived, and det J where it is square.
    dynamics   "auto" (default), "tree" or "expressions": M, V, G by the recursions over the
               kinematic tree (named definitions, derive/mechanics/tree/) or as expressions
               of the bodies; "auto" takes expressions for at most six right-angle,
               non-prismatic arm joints (derive/urdf/model.py, EXPRESSION_JOINTS).
and any other Model field (title, outputs, observables, configurations, summary, ...).
Fixed joints weld their links to the parent with the parallel-axis theorem; a mimic joint
moves its body by its leader's coordinate, q = multiplier * q_leader + offset (no coordinate
or input of its own; welded at that value when the leader is locked). ``urdf_robot(...)``
gives the same import before the Model is made, with ``point(link, xyz)``, the world
position of a point of a link, for outputs.
"""

from __future__ import annotations

from pathlib import Path

from derive.mechanics.task import TaskDeclaration
from derive.urdf.model import UrdfRobot, urdf_robot

IMPORT_OPTIONS = ("base", "wheels", "massless", "locked", "actuated", "symbolic", "names",
                  "text", "dynamics")


def from_urdf(path: Path | str, *, name: str, **options):
    """The Model of the URDF file ``path`` (module docstring for the options)."""
    imported = {k: options.pop(k) for k in IMPORT_OPTIONS if k in options}
    return urdf_robot(path, name=name, **imported).model(**options)


def packaged(relative: str) -> Path:
    """A URDF file shipped by the ``example-robot-data`` package (PyPI), by its path under
    ``robots/``, e.g. ``"ur_description/urdf/ur5_robot.urdf"``."""
    import importlib.metadata

    dist = importlib.metadata.distribution("example-robot-data")
    for f in dist.files or ():
        if str(f).endswith(f"share/example-robot-data/robots/{relative}"):
            return Path(dist.locate_file(f))
    raise FileNotFoundError(f"example-robot-data has no robots/{relative}")


__all__ = ["TaskDeclaration", "UrdfRobot", "from_urdf", "packaged", "urdf_robot"]
