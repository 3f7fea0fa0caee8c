"""A UR5 arm on a differential-drive base, assembled in URDF and imported.

Its dynamics are derived by polynomial arithmetic in the product trigonometric form
(derive/mechanics/polynomial_dynamics.py): ~5 s of CPU for 11 coordinates and 8 speeds
(bench/urdf.py measures import, derivation and emission).

The base is derive/models/urdf/diff_drive_base.urdf (a 20 kg box chassis, two 0.1 m driven
wheels on one axle 0.46 m apart, a passive caster behind); the arm is example-robot-data's
ur5_robot.urdf from its base_link down, bolted to the chassis' arm_mount frame by a fixed
joint (derive/urdf/assemble.py writes the combined URDF text).

    q[0]  x, q[1] y    chassis frame (on the axle centre) on the floor [m]
    q[2]  yaw          chassis heading [rad]
    q[3]  left_wheel, q[4] right_wheel     wheel angles about the axle (+y) [rad]
    q[5..10] shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3   UR5 joints [rad]

Speeds eta = [left_wheel', right_wheel', the six joint rates]; the wheels roll without
slipping (the engine's rolling contacts), so q' = S(q) eta with x' = (r/2)(wl' + wr') cos yaw,
yaw' = (r/b)(wr' - wl'), r = 0.1 m, b = 0.46 m. The caster is declared massless (it carries
weight only, which the planar base's dynamics never sees). The UR5's payload mass (its last
link, m_wrist_3_link) stays a parameter; every other number is the files'.

Task (one declaration, derive/mechanics/task.py): the arm mount's ground point B (0.15 m
ahead of the axle, so it can move sideways) and the tool flange T, x = [x_B, y_B, x_T, y_T,
z_T]: 5 outputs for 8 speeds, a redundant task (J is 5 x 8, no det J).
"""

from pathlib import Path

from derive.spec import Observable
from derive.urdf import TaskDeclaration, packaged, urdf_robot
from derive.urdf.assemble import mount

URDF = mount(Path(__file__).parent / "urdf" / "diff_drive_base.urdf",
             packaged("ur_description/urdf/ur5_robot.urdf"),
             at="arm_mount", arm_root="base_link", name="mobile_ur5")
ROBOT = urdf_robot("mobile_ur5.urdf", text=URDF, name="mobile_ur5", base="floor",
                   wheels=("left_wheel_joint", "right_wheel_joint"),
                   massless=("caster_swivel_joint",), symbolic=("m_wrist_3_link",))
TOOL = ROBOT.point("tool0")

MODEL = ROBOT.model(
    task=TaskDeclaration(tool="tool0", base="arm_mount"),
    title="UR5 on a differential-drive base (URDF assembly)",
    observables=tuple(Observable(f"tool_{ax}", TOOL[k], "m", f"UR5 tool flange {ax}")
                      for k, ax in enumerate("xyz")),
    configurations={"home": (0.0,) * 5 + (0.0, -1.5707963267948966, 1.5707963267948966,
                                          -1.5707963267948966, -1.5707963267948966, 0.0)},
)
