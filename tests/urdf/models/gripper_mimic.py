"""A mimic pair and a mimic joint: gripper_mimic.urdf (next to this file). The right finger
follows the left, q_finger_right = -q_finger_left + 0.02 m, and the knuckle the arm joint,
q_knuckle = 0.5 q_arm + 0.3 rad: two coordinates (arm, finger_left), four moving bodies, the
followers' inertia kept. tests/urdf/test_mimic.py checks the kernels against Pinocchio's
model of the file with the same coupling (its four joints projected through the mimic map).
"""

from derive.urdf import from_urdf

MODEL = from_urdf("gripper_mimic.urdf", name="gripper_mimic", base="fixed")
