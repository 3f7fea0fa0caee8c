"""TIAGo (PAL Robotics) as example-robot-data ships it, unedited: tiago_no_hand.urdf, its
differential-drive base on the floor (wheel_left_joint, wheel_right_joint), the torso lift,
the head and the 7-joint arm; the casters are fixed joints in the file (welded to the base).
The file's two antenna tensors are indefinite by round-off (accepted with one warning each)
and its three wrist links are point masses. Derived by tests/urdf/test_makers_files.py
(slow) and checked against Pinocchio on the same file.
"""

from derive.urdf import from_urdf, packaged

MODEL = from_urdf(packaged("tiago_description/robots/tiago_no_hand.urdf"), name="tiago",
                  wheels=("wheel_left_joint", "wheel_right_joint"))
