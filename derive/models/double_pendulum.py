"""The double pendulum of example-robot-data, imported from its maker's URDF file.

    q[0] joint1   link 1 about the base's x axis [rad]
    q[1] joint2   link 2 about link 1's x axis [rad]

A fixed base (the file's base_link), two revolute joints about parallel x axes, the links'
centres of mass slightly off their axes (the file's SolidWorks export), gravity along -z.
The file's joint damping (0.05) is not part of the rigid-body model; the joints' zero limits
are ignored. tests/urdf/ compares the derivation with Pinocchio (CRBA, RNEA) and with the
same pendulum written by hand (tests/urdf/models/double_pendulum_by_hand.py).
"""

from derive.urdf import from_urdf, packaged

MODEL = from_urdf(
    packaged("double_pendulum_description/urdf/double_pendulum.urdf"),
    name="double_pendulum",
    base="fixed",
    title="Double pendulum (example-robot-data URDF)",
    configurations={"hanging_up": (0.0, 0.0), "bent": (0.5, -1.0)},
)
