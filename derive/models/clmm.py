"""Car-like (tricycle) mobile manipulator (CLMM) of paper 001, section 2.2.

Coordinates, as for the DDMM (paper 001 eq. 16):
    q[0] x_F   arm mount point F = front (drive and steering) wheel, x [m]
    q[1] y_F   arm mount point F, y [m]
    q[2] phi   platform heading [rad]
    q[3] th1   joint 1, upper arm relative to the platform axis [rad]
    q[4] th2   joint 2, forearm relative to the upper arm [rad]
The rear axle centre G lies a distance l behind F on the symmetry axis.

Front wheel (eq. 9): F' = omega r (cos(phi + gamma), sin(phi + gamma)), phi' = (omega r / l)
sin(gamma), with gamma the steering angle and omega the wheel rate. In (omega, gamma') the map
of eq. (10) has a zero gamma' column: the platform cannot turn while standing. Eq. (11) changes
the inputs to the platform-frame velocity of F,
    u1 = omega r cos(gamma),  u2 = omega r sin(gamma),  [x_F', y_F'] = R(phi) [u1, u2],
so that phi' = u2 / l and the Jacobian J_c of eq. (13) is invertible away from the arm's
singularities. The runtime recovers omega r = hypot(u1, u2) and gamma = atan2(u2, u1) (the
steering angle is undefined at omega = 0: the zero column of eq. 10).
Speeds w = [u1, u2, th1_dot, th2_dot]; the actuated rates are u1, u2 written in q' (so the
first two inputs are the forces at F along and across the platform axis) and the joint rates.

Constraint (eq. 8): x_F' sin phi - y_F' cos phi + l phi' = 0 (no side slip of the rear axle).

Bodies (eq. 17 as for the DDMM, wheels massless): platform (m0, J0) with its centre of mass at
G (optional offset d0), upper arm (m1, J1) and forearm (m2, J2) with centres lc1, lc2 along
the links.

Outputs: the task x = [x_F, y_F, x_E, y_E] (eq. 13), whose decoupling matrix is J_c and
det J_c (eq. 15) vanishes when the arm is stretched or folded.

Geometry reading: the arm and platform are those of the DDMM (derive/models/ddmm.py): Fig. 2
lists l1 = 0.30, l_c1 = 0.15, l2 = 0.35, l_c2 = 0.12 m; the platform's centre of mass is the
rear axle centre G (d0 = 0 by default, as eq. 17 for the DDMM). Fig. 2 shows no legible
distance from F to the rear axle, so l = 0.30 m as on the DDMM; front wheel radius r = 0.10 m.
"""

import sympy as sp

from derive.models.parts.planar_arm import (
    ANGLE_LABELS,
    ARM_JACOBIAN,
    ARM_OBSERVABLES,
    ARM_PARAMS,
    BODIES,
    CONFIGURATIONS,
    COORDINATES,
    J11,
    J12,
    J21,
    J22,
    JOINT_RATES,
    JOINT_SPEEDS,
    JOINT_TORQUES,
    NO_SIDE_SLIP,
    PLATFORM_COM,
    REPORT_NAMES,
    TEX_NAMES,
    c,
    l,
    l1,
    l2,
    phi,
    phid,
    s,
    task,
    th2,
    x_F,
    xFd,
    y_F,
    yFd,
)
from derive.spec import Model, Observable, Output, OutputFamily, PaperStatement, Param, Point, Var

r = sp.Symbol("r", real=True)
omega, gamma = sp.symbols("omega gamma", real=True)
# Observables (the arm's, then the platform's): G's forward speed u1 and the yaw rate u2 / l
# (eq. 9c); the front wheel at F, its rate omega = hypot(u1, u2) / r (omega >= 0) and steering
# angle gamma = atan2(u2, u1) in (-pi, pi] (eq. 11; undefined where the wheel stands); the
# curvature of F's path in a steady turn is sin(gamma) / l.
_u1, _u2 = sp.symbols("u1 u2", real=True)
OBSERVABLES = (
    *ARM_OBSERVABLES,
    Observable("forward_speed", _u1, "m/s", "forward speed of the rear axle centre $G$"),
    Observable("yaw_rate", _u2 / l, "rad/s", r"yaw rate $\dot\phi = u_2/l$"),
    Observable("wheel_radius", r, "m", "front wheel radius"),
    Observable("front_wheel_rate", sp.sqrt(_u1**2 + _u2**2) / r, "rad/s",
               r"front wheel rate $\omega = \sqrt{u_1^2 + u_2^2}/r$ (rolling forwards)"),
    Observable("steering_angle", sp.atan2(_u2, _u1), "rad",
               r"steering angle $\gamma$, the angle of $(u_1, u_2)$ in $(-\pi, \pi]$"),
    Point("front_wheel", x_F, y_F, "front (drive and steering) wheel centre $F$"),
)

# The speeds (u1, u2) hide the steering angle's branch point.
STANDSTILL = (r"$\Phi$ is regular at standstill because the speeds $u_1$, $u_2$ of eq. (11) "
              r"replace $(\omega, \gamma)$; the steering angle the runtime recovers, "
              r"$\gamma = \operatorname{atan2}(u_2, u_1)$, is undefined where $u_1 = u_2 = 0$ "
              r"(the zero $\dot\gamma$ column of eq. 10): there the wheel must first be "
              "steered, which the model does not resolve.")

# What paper 001 prints for the CLMM, checked by derive/emit/paper.py.
_Jc = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [1, J11 / l, J11, J12],
                 [0, 1 + J21 / l, J21, J22]]).subs(ARM_JACOBIAN)
PAPER = (
    PaperStatement("001", "8", "constraints",
                   sp.Matrix([xFd * s - yFd * c + l * phid])),
    PaperStatement("001", "9", "qdot[0:3,0:1]",
                   sp.Matrix([omega * r * sp.cos(phi + gamma), omega * r * sp.sin(phi + gamma),
                              omega * r / l * sp.sin(gamma)]),
                   "written in the speeds of eq. (11)",
                   subs=(("u1", omega * r * sp.cos(gamma)), ("u2", omega * r * sp.sin(gamma)))),
    PaperStatement("001", "10", "qdot", None,
                   r"the map from $(\omega, \dot\gamma)$ has a zero $\dot\gamma$ column; the "
                   "model uses the speeds of eq. (11), so (10) is (9) in matrix form and not a "
                   "separate result"),
    PaperStatement("001", "11", "family:platform:decoupling",
                   sp.Matrix([[c, -s], [s, c]]),
                   r"$[\dot x_F, \dot y_F] = R(\phi)\,[u_1, u_2]$: our reading of the garbled "
                   "equation", relation="reading"),
    PaperStatement("001", "12", "family:task:J[2:4,0:4]", _Jc[2:4, :],
                   r"$\dot E$ in the platform frame with $\dot\phi = u_2/l$ (eq. 9c); our "
                   "reading of the garbled matrix", relation="reading"),
    PaperStatement("001", "13", "family:task:J", _Jc,
                   r"$\dot x = R J_c w$, $J_c$ as we read the garbled eq. (12)",
                   relation="reading"),
    PaperStatement("001", "15", "family:task:det", l1 * l2 * r**2 * sp.sin(th2),
                   r"the OCR reads $\det J_c = l_1 l_2 r^2\sin\theta_2$: the paper's speeds "
                   "carry the wheel radius; the model's $u_1$, $u_2$ are velocities of $F$, so "
                   "no $r^2$"),
)

MODEL = Model(
    name="clmm",
    title="Car-like (tricycle) mobile manipulator (CLMM), paper 001",
    source="paper 001 (planning and model-based control of mobile manipulators), eq. (8)-(15)",
    coordinates=COORDINATES,
    speeds=(
        Var("u1", "m/s", r"velocity of $F$ along the platform axis, $\omega r\cos\gamma$"),
        Var("u2", "m/s", r"velocity of $F$ across the platform axis, $\omega r\sin\gamma$"),
        *JOINT_SPEEDS,
    ),
    inputs=(
        Var("f_1", "N", "force at $F$ along the platform axis"),
        Var("f_2", "N", "force at $F$ across the platform axis"),
        *JOINT_TORQUES,
    ),
    params=(
        *ARM_PARAMS,
        Param("l", 0.30, "m", "front wheel $F$ to the rear axle centre $G$ (read as on the "
              "DDMM)"),
        Param("r", 0.10, "m", r"front wheel radius: $\omega = \sqrt{u_1^2 + u_2^2}/r$ "
              "(runtime)"),
        PLATFORM_COM,
    ),
    bodies=BODIES,
    constraints=(NO_SIDE_SLIP,),  # eq. (8)
    # Platform-frame velocity of F (eq. 11) and the joint rates.
    actuated_rates=(xFd * c + yFd * s, -xFd * s + yFd * c, *JOINT_RATES),
    null_space=sp.Matrix([  # q' = S w: eq. (11) with phi' = u2 / l (eq. 9c)
        [c, -s, 0, 0],
        [s, c, 0, 0],
        [0, 1 / l, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
    ]),
    frame_angle=phi,
    outputs=(
        OutputFamily("platform", r"platform map $[\dot x_F, \dot y_F] = R(\phi)\,[u_1, u_2]$",
                     (Output("x_F", x_F, "mount point $F$, $x$", "eq. (11)"),
                      Output("y_F", y_F, "mount point $F$, $y$", "eq. (11)")),
                     paper="eq. (11)", speeds=("u1", "u2"), simplifications=(STANDSTILL,)),
        OutputFamily("task", "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$",
                     task("eq. (12)-(13)"), paper="eq. (13), (15)",
                     simplifications=(STANDSTILL,),
                     singular_meanings=((sp.sin(th2), r"the arm is stretched or folded "
                                         r"($\theta_2 = 0$ or $\pi$): the end effector cannot "
                                         "move along the arm"),)),
    ),
    conventions=r"Speeds $w$: $u_1$, $u_2$ are the platform-frame velocity of $F$ of eq. (11), "
                r"then the joint rates; $\omega r = \sqrt{u_1^2 + u_2^2}$ and $\gamma$ is the "
                r"angle of $(u_1, u_2)$. The inputs $f_1$, $f_2$ are the platform-frame "
                r"components of the ground force on the front wheel at $F$: its drive force "
                r"$f_w = \tau_\omega/r$ (wheel torque $\tau_\omega$) along the wheel plane and "
                r"the lateral (no-slip) reaction $f_n$ across it, "
                r"$f_1 = f_w\cos\gamma - f_n\sin\gamma$, "
                r"$f_2 = f_w\sin\gamma + f_n\cos\gamma$; the steering servo, which keeps the "
                r"wheel plane along $(u_1, u_2)$, is what makes the lateral reaction available "
                "as $f_2$ (the steering dynamics are not modelled). Geometry (Fig. 2): "
                r"$l_1 = 0.30$, $l_{c1} = 0.15$, $l_2 = 0.35$, $l_{c2} = 0.12\,\mathrm{m}$; the "
                "platform's centre of mass is the rear axle centre $G$, $d_0 = 0$ by default.",
    configurations=CONFIGURATIONS,
    tex_names=TEX_NAMES,
    angle_labels=ANGLE_LABELS,
    report_names=REPORT_NAMES,
    paper=PAPER,
    summary="A car-like (tricycle) platform whose front wheel at $F$ drives and steers, with a "
            "planar two-link arm mounted at $F$, a distance $l$ ahead of the rear axle centre "
            "$G$ (paper 001, section 2.2). One nonholonomic constraint (no side slip of the rear "
            "axle); the speeds are the platform-frame velocity of $F$ of eq. (11) and the joint "
            "rates. Output: the task $x = [x_F, y_F, x_E, y_E]$, decoupling matrix $J_c$ "
            "(eq. 13).",
    observables=OBSERVABLES,
)
