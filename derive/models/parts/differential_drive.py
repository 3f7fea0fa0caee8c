"""A differential-drive platform carrying an arm at F: what the DDMM (paper 001) and the
spatial mobile manipulator share.

Two driven wheels [left, right] of radius r on one axle of FULL track b (paper 001's
convention); the arm's mount point F lies a distance l ahead of the axle centre G on the
symmetry axis u = (cos phi, sin phi). Coordinates x_F, y_F, phi (derive/models/parts/
planar_arm.py), speeds the wheel rates [theta_l', theta_r'] followed by the arm's joint rates.

Platform kinematics (paper 001 eq. 3): phi' = (r/b)(theta_r' - theta_l'), G moves along u
with speed (r/2)(theta_l' + theta_r'), so F' = (r/2)(theta_l' + theta_r') u + l phi' n
(n = (-sin phi, cos phi)). Written in q' the wheel rates are

    theta_{l,r}' = (x_F' cos phi + y_F' sin phi)/r -+ b phi' / (2 r),

the actuated rates of the wheel torques, so that E' = S^T E = I. No side slip at G is
NO_SIDE_SLIP of planar_arm.py, x_F' sin phi - y_F' cos phi + l phi' = 0 (eq. 2).
"""

import sympy as sp

from derive.models.parts.planar_arm import l, phi, phid, xFd, yFd
from derive.spec import Observable, Param, Point, Var

b, r = sp.symbols("b r", real=True)

# Wheel rates written in q' (inverse of eq. 3): forward speed of G and the turning rate.
_forward = (xFd * sp.cos(phi) + yFd * sp.sin(phi)) / r
WHEEL_RATES = (_forward - b * phid / (2 * r), _forward + b * phid / (2 * r))
WHEEL_SPEEDS = (Var("theta_l_dot", "rad/s", "left wheel rate"),
                Var("theta_r_dot", "rad/s", "right wheel rate"))
WHEEL_TORQUES = (Var("tau_l", "N m", "left wheel torque"),
                 Var("tau_r", "N m", "right wheel torque"))
#: Geometry of paper 001's platform (its Fig. 1).
DRIVE_PARAMS = (
    Param("l", 0.30, "m", "wheel axle centre $G$ to the mount point $F$ (Fig. 1)", bound="any"),
    Param("b", 0.30, "m", "FULL wheel track (Fig. 1; paper 001 convention)"),
    Param("r", 0.10, "m", "wheel radius (Fig. 1)"),
)
_tl, _tr = (v.symbol for v in WHEEL_SPEEDS)


def null_space(joints: int) -> sp.Matrix:
    """S(q) of paper 001 eq. (21) for a platform with ``joints`` arm joints after [x_F, y_F,
    phi]: q' = S [theta_l', theta_r', joint rates], shape (3 + joints, 2 + joints)."""
    c, s = sp.cos(phi), sp.sin(phi)
    S = sp.zeros(3 + joints, 2 + joints)
    S[0:3, 0:2] = sp.Matrix([[r / 2 * c + l * r / b * s, r / 2 * c - l * r / b * s],
                             [r / 2 * s - l * r / b * c, r / 2 * s + l * r / b * c],
                             [-r / b, r / b]])
    S[3:, 2:] = sp.eye(joints)
    return S


def drive_observables(axle: tuple[sp.Expr, sp.Expr]) -> tuple[Observable | Point, ...]:
    """What the runtime reads of the platform: forward speed of G (r/2)(theta_l' + theta_r'),
    yaw rate (r/b)(theta_r' - theta_l') (eq. 3), the wheel radius, half the track and the
    wheel centres b/2 to either side of the axle centre ``axle`` = G."""
    gx, gy = axle
    return (
        Observable("forward_speed", r / 2 * (_tl + _tr), "m/s", "forward speed of the axle "
                   "centre $G$"),
        Observable("yaw_rate", r / b * (_tr - _tl), "rad/s", r"yaw rate $\dot\phi$"),
        Observable("wheel_radius", r, "m", "wheel radius"),
        Observable("half_track", b / 2, "m", "half the wheel track ($b$ is the full track)"),
        Point("wheel_left", gx - b / 2 * sp.sin(phi), gy + b / 2 * sp.cos(phi),
              "left wheel centre"),
        Point("wheel_right", gx + b / 2 * sp.sin(phi), gy - b / 2 * sp.cos(phi),
              "right wheel centre"),
    )
