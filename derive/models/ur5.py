"""The UR5 arm of Universal Robots, imported from its URDF (example-robot-data's ur5_robot.urdf).

    q[0] shoulder_pan     about the base's vertical axis [rad]
    q[1] shoulder_lift    q[2] elbow    q[3] wrist_1   (parallel horizontal axes) [rad]
    q[4] wrist_2          q[5] wrist_3                                          [rad]

A fixed base (the file's world and base_link frames), six revolute joints, the links' masses
and inertias as the file gives them (ee_link and tool0 are massless frames welded to
wrist_3_link), gravity along -z. The file's limits, damping and transmissions are not part
of the rigid-body model. tests/urdf/ compares it with Pinocchio (CRBA, RNEA).
"""

from derive.urdf import from_urdf, packaged

MODEL = from_urdf(
    packaged("ur_description/urdf/ur5_robot.urdf"),
    name="ur5",
    base="fixed",
    title="UR5 arm (example-robot-data URDF)",
    configurations={"home": (0.0, -1.5707963267948966, 1.5707963267948966,
                             -1.5707963267948966, -1.5707963267948966, 0.0)},
)
