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
centre of mass at G (d0 = 0; d0 is an optional offset ahead of G); link 1 (m1, J1) and link 2
(m2, J2), their centres of mass lc1, lc2 along the links from their joints. Body velocities
are taken in the platform frame.

Outputs: the task x = [x_F, y_F, x_E, y_E] (eq. 7), with the operational-space terms of
eq. (24); the engine's Phi is J = dh/dq S, eq. (7), and det J (eq. 14) with its singular set
(arm stretched or folded, and l = 0, the special case of eq. 4).

Geometry reading (paper 001 Fig. 1 and the notes in shared/papers/README.md): Fig. 1 prints
l1 = 0.30, l = 0.30, l_c1 = 0.15, b = 0.30, l2 = 0.35, r = 0.10, l_c2 = 0.12 m (the OCR
`l,,=0.12m` has the two-letter subscript of a centre of mass, as Fig. 2's list l1, l_c1, l2,
l_c2 = 0.30, 0.15, 0.35, 0.12 m shows). The platform's centre of mass is the axle centre G
(eq. 17 uses v_G): d0 = 0 by default, an optional parameter otherwise. (Before issue 11 the
model read 0.12 m as d0 and took l_c2 = 0.175 m from a uniform-rod reading of J2; the
paper's text supports the reading above.) Reach: |l1 - l2| = 0.05 m <= |E - F| <= l1 + l2 =
0.65 m; the paper's initial posture puts E at 0.640 m from F and its final E - F = (-0.1,
0.1) m at 0.141 m (tests/manipulators).
"""

import sympy as sp

from derive.models.parts.differential_drive import (
    DRIVE_PARAMS,
    WHEEL_RATES,
    WHEEL_SPEEDS,
    WHEEL_TORQUES,
    b,
    drive_observables,
    null_space,
    r,
)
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
    l,
    l1,
    l2,
    phi,
    phid,
    platform_energy,
    task,
    th2,
    xFd,
    yFd,
)
from derive.spec import Model, OutputFamily, PaperStatement

TASK = task("eq. (5)-(7)")
# Observables: the arm's, then the platform's (parts/differential_drive.py).
OBSERVABLES = (*ARM_OBSERVABLES,
               *drive_observables((ARM_OBSERVABLES[2].x, ARM_OBSERVABLES[2].y)))

# What the singular sets mean.
MOUNT_ON_AXLE = ("the mount point $F$ is the axle centre, which cannot move sideways: the "
                 "platform loses a degree of freedom (eq. 4)")
ARM_STRETCHED = (r"the arm is stretched or folded ($\theta_2 = 0$ or $\pi$): the end effector "
                 "cannot move along the arm")

# What paper 001 prints for the DDMM, checked by derive/emit/paper.py.
_c, _s = sp.cos(phi), sp.sin(phi)
_P = sp.Matrix([[r / 2, r / 2], [-l * r / b, l * r / b]])  # eq. (4), platform frame
_J = sp.Matrix([[r / 2, r / 2, 0, 0], [-l * r / b, l * r / b, 0, 0],
                [r / 2 - J11 * r / b, r / 2 + J11 * r / b, J11, J12],
                [-(l + J21) * r / b, (l + J21) * r / b, J21, J22]]).subs(ARM_JACOBIAN)
_S = sp.Matrix([[r / 2 * _c + l * r / b * _s, r / 2 * _c - l * r / b * _s, 0, 0],
                [r / 2 * _s - l * r / b * _c, r / 2 * _s + l * r / b * _c, 0, 0],
                [-r / b, r / b, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
_vG = (xFd + l * _s * phid, yFd - l * _c * phid)  # G = F - l (cos phi, sin phi)
_tl, _tr = sp.symbols("theta_l_dot theta_r_dot", real=True)
PAPER = (
    PaperStatement("001", "1", "constraints", sp.Matrix([_vG[0] * _s - _vG[1] * _c]),
                   r"no side slip at $G$, $\dot x_G\sin\phi - \dot y_G\cos\phi = 0$, with "
                   r"$G = F - l(\cos\phi, \sin\phi)$"),
    PaperStatement("001", "2", "constraints", sp.Matrix([xFd * _s - yFd * _c + l * phid])),
    PaperStatement("001", "3", "S[0:3,0:2]", _S[0:3, 0:2],
                   r"$[\dot x_F, \dot y_F, \dot\phi]$ from the wheel rates "
                   r"$[\dot\theta_l, \dot\theta_r]$"),
    PaperStatement("001", "4", "family:platform:decoupling",
                   sp.Matrix([[_c, -_s], [_s, _c]]) * _P, r"$R(\phi)$ times the platform matrix"),
    PaperStatement("001", "5", "family:task:J[2:4,2:4]",
                   sp.Matrix([[J11, J12], [J21, J22]]).subs(ARM_JACOBIAN),
                   r"the joint-rate block of $\dot E$ in the platform frame; the $\dot\phi$ term "
                   "of (5) enters the wheel columns of (7)"),
    PaperStatement("001", "6", "family:task:J[2:4,2:4]",
                   sp.Matrix([[J11, J12], [J21, J22]]).subs(ARM_JACOBIAN),
                   r"$J_{11} = -l_1 s_1 - l_2 s_{12}$, $J_{12} = -l_2 s_{12}$, "
                   r"$J_{21} = l_1 c_1 + l_2 c_{12}$, $J_{22} = l_2 c_{12}$"),
    PaperStatement("001", "7", "family:task:J", _J,
                   r"$\dot x = R J v$; rows in the model's order $[x_F, y_F, x_E, y_E]$ (the OCR "
                   "prints the $E$ rows first)"),
    PaperStatement("001", "14", "family:task:det", l1 * l2 * l * r**2 * sp.sin(th2),
                   r"the OCR reads $\det J = l l_1 l_2 r^2\sin\theta_2$; the wheel columns of $J$ "
                   r"carry $r/b$ twice and $r/2$ twice, so $\det J$ has a $1/b$ the OCR omits"),
    PaperStatement("001", "16", "A", sp.Matrix([[_s, -_c, l, 0, 0]])),
    PaperStatement("001", "17", "energy_q", platform_energy(_vG),
                   "$T$ with $v_G$ (the platform's centre of mass at $G$) and the links' "
                   "centre-of-mass velocities $v_1$, $v_2$",
                   subs=(("d0", sp.Integer(0)),),
                   display=r"T = \frac{1}{2}\bigl(m_0 |v_G|^2 + J_0 \dot\phi^2 + m_1 |v_1|^2 "
                           r"+ J_1 (\dot\phi + \dot\theta_1)^2 + m_2 |v_2|^2 "
                           r"+ J_2 (\dot\phi + \dot\theta_1 + \dot\theta_2)^2\bigr)"),
    PaperStatement("001", "18", "qdot", None,
                   "Lagrange's equations with multipliers: the engine forms $M$ and $V$ of (19) "
                   "directly (Christoffel form), with no intermediate to compare"),
    PaperStatement("001", "19", "E", (5, 4),
                   r"$M\ddot q + V = E\tau - A^{T}\lambda$ with $M$ of shape $5\times 5$ and $E$ "
                   r"of shape $5\times 4$; no entries printed",
                   relation="shape"),
    PaperStatement("001", "20", "speeds", sp.Matrix([_tl, _tr, sp.Symbol("th1_dot", real=True),
                                                     sp.Symbol("th2_dot", real=True)]),
                   r"$v = [\dot\theta_l, \dot\theta_r, \dot\theta_1, \dot\theta_2]$"),
    PaperStatement("001", "21", "S", _S),
    PaperStatement("001", "21", "gram_det", (1 + l**2) * r**2 / b**2,
                   r"$\det(S^{T}S)$ as printed; the derived one is $r^4(1 + l^2)/b^2$ (every "
                   "entry of the wheel columns carries $r$, so the Gram determinant of the "
                   r"$2\times 2$ wheel block has $r^4$)"),
    PaperStatement("001", "22", "V_red", "V_red_christoffel",
                   r"$S^{T}(MS\dot v + M\dot S v + V) = S^{T}E\tau$: $V'$ against "
                   r"$S^{T}(M\dot S v + V)$"),
    PaperStatement("001", "23", "E_red", sp.eye(4), "$E' = S^{T}E = I$"),
    PaperStatement("001", "24", "qdot", None,
                   r"operational space $\bar M = J^{-T}M'J^{-1}$ and $\bar V$: emitted as "
                   r"kernels only (their closed forms carry $1/\det J$ and are not printed)"),
    PaperStatement("001", "25", "qdot", None,
                   r"$\tau = J^{T}(\bar M\ddot x^* + \bar V)$: the runtime's computed-torque "
                   r"controller, through the emitted $\bar M$, $\bar V$ kernels; no closed "
                   "form to compare"),
    PaperStatement("001", "26", "qdot", None,
                   r"$\ddot x^* = \ddot x_d + K_v(\dot x_d - \dot x) + K_p(x_d - x)$: the "
                   "runtime's controller"),
    PaperStatement("001", "27", "family:task:relative_degrees", sp.Matrix([2, 2, 2, 2]),
                   display=r"\rho_1 = \rho_2 = \rho_3 = \rho_4 = 2", note=
                   r"$\ddot e_i + k_v\dot e_i + k_p e_i = 0$, $i = 1, \dots, 4$: uncoupled "
                   "second-order error equations need relative degree 2 for each of the four "
                   r"outputs and an invertible $\Phi = J$ (eq. 14); (25)-(26) then give "
                   r"$\ddot x = \ddot x^*$"),
    PaperStatement("001", "27b", "damping_ratio:12,36", sp.Integer(1), relation="reading",
                   display=r"\zeta = \frac{k_v}{2\sqrt{k_p}} = 1", note=
                   r"(27) again, for its gains $K_v = \operatorname{diag}(12)$, "
                   r"$K_p = \operatorname{diag}(36)$: "
                   r"damping ratio $k_v/(2\sqrt{k_p}) = 1$ (critical), a double pole at $-6$ "
                   "and a 2% settling time of 0.97 s, the paper's 1 s; the paper prints the "
                   "gains, not the ratio: compared is our reading"),
)

MODEL = Model(
    name="ddmm",
    title="Differential-drive mobile manipulator (DDMM), paper 001",
    source="paper 001 (planning and model-based control of mobile manipulators), eq. (1)-(27)",
    coordinates=COORDINATES,
    speeds=(
        *WHEEL_SPEEDS,
        *JOINT_SPEEDS,
    ),
    inputs=(
        *WHEEL_TORQUES,
        *JOINT_TORQUES,
    ),
    params=(
        *ARM_PARAMS,
        *DRIVE_PARAMS,
        PLATFORM_COM,
    ),
    bodies=BODIES,
    constraints=(NO_SIDE_SLIP,),  # eq. (2), (16)
    actuated_rates=(*WHEEL_RATES, *JOINT_RATES),
    null_space=null_space(joints=2),  # eq. (21)
    frame_angle=phi,
    outputs=(
        OutputFamily("platform", r"platform map $[\dot x_F, \dot y_F]$ from the wheel rates",
                     TASK[:2], paper="eq. (3)-(4)", speeds=("theta_l_dot", "theta_r_dot"),
                     special_cases=(("$l = 0$ (eq. 4)", {"l": 0.0}),),
                     singular_meanings=((l, MOUNT_ON_AXLE),)),
        OutputFamily("task", "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$",
                     TASK, paper="eq. (7), (14); (24) as kernels", operational_space=True,
                     special_cases=(("$l = 0$ (eq. 4)", {"l": 0.0}),),
                     singular_meanings=((l, MOUNT_ON_AXLE), (sp.sin(th2), ARM_STRETCHED))),
    ),
    conventions=r"Wheels ordered [left, right]; $b$ is the full wheel track, "
                r"$\dot\phi = (r/b)(\dot\theta_r - \dot\theta_l)$ (paper 001 eq. 3). "
                r"Geometry (Fig. 1): $l_1 = 0.30$, $l_{c1} = 0.15$, $l_2 = 0.35$, "
                r"$l_{c2} = 0.12\,\mathrm{m}$; the platform's centre of mass is the axle centre "
                "$G$ (eq. 17), $d_0 = 0$ by default.",
    configurations=CONFIGURATIONS,
    tex_names=TEX_NAMES,
    angle_labels=ANGLE_LABELS,
    report_names=REPORT_NAMES,
    paper=PAPER,
    summary="A differential-drive platform (two driven wheels on one axle, casters ignored) "
            "carrying a planar two-link arm mounted at $F$, a distance $l$ ahead of the axle "
            "centre $G$ (paper 001, section 2.1 and 4). One nonholonomic constraint (no side "
            "slip at $G$) leaves four speeds: the two wheel rates and the two joint rates. "
            "Output: the task $x = [x_F, y_F, x_E, y_E]$ of the mount point and the end "
            "effector, whose decoupling matrix is the system Jacobian $J$ of eq. (7).",
    observables=OBSERVABLES,
)
