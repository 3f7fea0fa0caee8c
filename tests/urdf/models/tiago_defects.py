"""A small robot with the two defects of TIAGo's URDF as PAL ships it (tiago_no_hand.urdf):
a link whose inertia tensor is indefinite by round-off (its antenna's numbers: principal
moments -3.5e-8, 3.5e-8, 9.1e-8 kg m^2, accepted with a warning and replaced by the nearest
positive semi-definite tensor) and a point mass (0.1 kg, zero tensor, TIAGo's tool links).
The differential-drive base of derive/models/urdf/ with a one-joint arm whose link has a
rotated <inertial> origin (R I R^T); tests/urdf/test_tiago_defects.py checks its kernels
against Pinocchio on the same file.

The file is named relative to this model file's folder (derive/urdf/read.py, resolve).
"""

from derive.urdf import from_urdf

MODEL = from_urdf("tiago_defects.urdf", name="tiago_defects",
                  wheels=("left_wheel_joint", "right_wheel_joint"),
                  massless=("caster_swivel_joint",))
