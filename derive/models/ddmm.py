"""Differential-drive mobile manipulator (DDMM) of paper 001, section 2.1 and 4.

Coordinates (paper 001 eq. 16), wheels ordered [left, right], b is the FULL wheel track:
    q[0] x_F   arm mount point F, x [m]
    q[1] y_F   arm mount point F, y [m]
    q[2] phi   platform heading [rad]
    q[3] th1   joint 1, upper arm relative to the platform axis [rad]
    q[4] th2   joint 2, forearm relative to the upper arm [rad]
Speeds v = [theta_l_dot, theta_r_dot, th1_dot, th2_dot] (eq. 21), inputs tau = [tau_l, tau_r,
tau_1, tau_2] (eq. 19). F lies a distance l ahead of the axle centre G on the symmetry axis.

Platform kinematics (eq. 3): phi' = (r/b)(theta_r' - theta_l'), G moves along the axis with
speed (r/2)(theta_l' + theta_r'), so F' = (r/2)(theta_l' + theta_r') u + l phi' n (u, n the
axis and its normal). The wheel rates are the actuated rates: written in q' they are
theta_{r,l}' = (x_F' cos phi + y_F' sin phi)/r +- b phi' / (2 r), which gives E = S^T E = I.

Constraint (eq. 2, 16): x_F' sin phi - y_F' cos phi + l phi' = 0 (no side slip at G).

Bodies (eq. 17; wheels and casters massless as in the paper): the platform (m0, J0) with its
centre of mass d0 ahead of G; link 1 (m1, J1) and link 2 (m2, J2), their centres of mass lc1,
lc2 along the links from their joints. Body velocities are taken in the platform frame.

Outputs: the task x = [x_F, y_F, x_E, y_E] (eq. 7), with the operational-space terms of
eq. (24); the engine's Phi is J = dh/dq S, eq. (7), and det J (eq. 14) with its singular set
(arm stretched or folded, and l = 0, the special case of eq. 4).

Geometry reading (the figure labels of Fig. 1 are illegible; paper notes in
shared/papers/README.md): J1 = 0.030 = m1 l1^2/12 and J2 = 0.036 = m2 l2^2/12 pin the links
as uniform rods l1 = 0.30 m, l2 = 0.35 m (0.3513), centres at the midpoints lc1 = 0.15 m (also
a legible label), lc2 = 0.175 m. The platform column of Fig. 1 reads 0.30 m next to b = 0.30 m
and r = 0.10 m: that is l (axle to F). J0 = 1.417 = m0 (0.5^2 + 0.3^2)/12 is a uniform
0.5 m x 0.3 m plate; the remaining legible 0.12 m is read as its centre d0 ahead of the axle
(so the plate spans -0.13 m .. 0.37 m along the axis and F at 0.30 m lies on it). Reach:
|l1 - l2| = 0.05 m <= |E - F| <= l1 + l2 = 0.65 m; the paper's initial posture puts E at
0.640 m from F and its final E - F = (-0.1, 0.1) m at 0.141 m (tests/manipulators).
"""

import sympy as sp

from derive.models.parts.planar_arm import (
    ARM_PARAMS,
    BODIES,
    CONFIGURATIONS,
    COORDINATES,
    JOINT_RATES,
    JOINT_SPEEDS,
    JOINT_TORQUES,
    NO_SIDE_SLIP,
    PLATFORM_COM,
    l,
    phi,
    phid,
    task,
    xFd,
    yFd,
)
from derive.spec import Model, OutputFamily, Param, Var

b, r = sp.symbols("b r", real=True)

# Wheel rates written in q' (inverse of eq. 3): forward speed of G and the turning rate.
forward = (xFd * sp.cos(phi) + yFd * sp.sin(phi)) / r
theta_l_rate = forward - b * phid / (2 * r)
theta_r_rate = forward + b * phid / (2 * r)
TASK = task("eq. (5)-(7)")

MODEL = Model(
    name="ddmm",
    title="Differential-drive mobile manipulator (DDMM), paper 001",
    source="paper 001 (planning and model-based control of mobile manipulators), eq. (1)-(27)",
    coordinates=COORDINATES,
    speeds=(
        Var("theta_l_dot", "rad/s", "left wheel rate"),
        Var("theta_r_dot", "rad/s", "right wheel rate"),
        *JOINT_SPEEDS,
    ),
    inputs=(
        Var("tau_l", "N m", "left wheel torque"),
        Var("tau_r", "N m", "right wheel torque"),
        *JOINT_TORQUES,
    ),
    params=(
        *ARM_PARAMS,
        Param("l", 0.30, "m", "wheel axle centre G to the mount point F (Fig. 1)", bound="any"),
        Param("b", 0.30, "m", "FULL wheel track (Fig. 1; paper 001 convention)"),
        Param("r", 0.10, "m", "wheel radius (Fig. 1)"),
        PLATFORM_COM,
    ),
    bodies=BODIES,
    constraints=(NO_SIDE_SLIP,),  # eq. (2), (16)
    actuated_rates=(theta_l_rate, theta_r_rate, *JOINT_RATES),
    null_space=sp.Matrix([  # eq. (21)
        [r / 2 * sp.cos(phi) + l * r / b * sp.sin(phi),
         r / 2 * sp.cos(phi) - l * r / b * sp.sin(phi), 0, 0],
        [r / 2 * sp.sin(phi) - l * r / b * sp.cos(phi),
         r / 2 * sp.sin(phi) + l * r / b * sp.cos(phi), 0, 0],
        [-r / b, r / b, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
    ]),
    frame_angle=phi,
    outputs=(
        OutputFamily("platform", "platform map [x_F', y_F'] from the wheel rates", TASK[:2],
                     paper="eq. (3)-(4)", speeds=("theta_l_dot", "theta_r_dot"),
                     special_cases=(("l = 0 (eq. 4)", {"l": 0.0}),)),
        OutputFamily("task", "mount point F and end effector E, x = [x_F, y_F, x_E, y_E]",
                     TASK, paper="eq. (7), (14), (24)-(27)", operational_space=True,
                     special_cases=(("l = 0 (eq. 4)", {"l": 0.0}),)),
    ),
    conventions="Wheels ordered [left, right]; b is the FULL wheel track, "
                "phi' = (r/b)(theta_r' - theta_l') (paper 001 eq. 3).",
    configurations=CONFIGURATIONS,
)
