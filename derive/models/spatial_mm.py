"""Spatial mobile manipulator: a differential-drive platform carrying a three-joint arm
(base yaw, shoulder pitch, elbow pitch) whose links move in three dimensions under gravity.

Coordinates (z up; the platform of paper 001's DDMM, derive/models/parts/differential_drive.py):
    q[0] x_F   arm mount point F on the ground plane, x [m]
    q[1] y_F   arm mount point F, y [m]
    q[2] phi   platform heading [rad]
    q[3] th1   base yaw: the turret about the vertical through F, relative to the platform [rad]
    q[4] th2   shoulder pitch: the upper arm above the horizontal [rad]
    q[5] th3   elbow pitch: the forearm relative to the upper arm (positive raises it) [rad]
Speeds eta = [theta_l', theta_r', th1', th2', th3'], inputs tau = [tau_l, tau_r, tau_1,
tau_2, tau_3]; E' = S^T E = I. Constraint: no side slip at the axle centre G = F - l u.

Geometry: the yaw axis is the vertical through F, a distance l ahead of G; the shoulder S
lies on it at height h. With a = phi + th1 the arm's azimuth and w(a) = (cos a, sin a, 0),
the links point along e_k = cos(beta_k) w(a) + sin(beta_k) z, beta_1 = th2, beta_2 = th2 +
th3, so the elbow is S + l1 e_1 and the tip E = S + l1 e_1 + l2 e_2:

    E = F + (l1 cos th2 + l2 cos(th2 + th3)) w(a) + (h + l1 sin th2 + l2 sin(th2 + th3)) z.

Bodies, each with its centre of mass, its orientation R(q) as a chain of elementary rotations
(body -> world) and its inertia tensor about the centre of mass in the body frame (URDF order
xx, yy, zz, xy, xz, yz): the platform (m0; R = R_z(phi)), its centre of mass at G at height
h0; the turret (mt; R = R_z(a)), on the yaw axis at height ht; the upper arm (m1; R =
R_z(a) R_y(-th2), its body x axis along e_1), its centre of mass lc1 along it from S; the
forearm (m2; R = R_z(a) R_y(-(th2 + th3))), lc2 from the elbow. Wheels and casters are
massless (as in paper 001). The platform and the turret only yaw, so of their tensors only
the zz entries enter T; the links carry full tensors (their products of inertia come from
the offsets of motors and castings from the link axes). Gravity g acts along -z.

Outputs: the task x = [x_F, y_F, x_E, y_E, z_E] (mount point and tip) with its square
Jacobian J = dh/dq S (5 x 5) and the operational-space terms; J is block triangular (F does
not move with the joints), so

    det J = (l r^2 / b) * l1 l2 sin(th3) (l1 cos th2 + l2 cos(th2 + th3)),

singular where l = 0 (the platform's own: F on the axle cannot move sideways), sin th3 = 0
(the arm stretched or folded) and l1 cos th2 + l2 cos(th2 + th3) = 0 (the tip over the
shoulder axis, the vertical through F). The family ``arm`` is the tip's map from the joint
rates alone (the fixed-base arm Jacobian) and ``platform`` F's from the wheel rates.

Parameters: the platform is paper 001's (m0 = 50 kg, J0 = I0_zz = 1.417 kg m^2, l, b, r of its
Fig. 1); the arm is a light industrial 3-DOF arm (0.40 m and 0.35 m links of 4 and 3 kg).
"""

import math

import sympy as sp

from derive.models.parts.differential_drive import (
    DRIVE_PARAMS,
    WHEEL_RATES,
    WHEEL_SPEEDS,
    WHEEL_TORQUES,
    drive_observables,
    null_space,
)
from derive.models.parts.planar_arm import NO_SIDE_SLIP, l, phi, x_F, y_F
from derive.spec import (
    Body,
    Model,
    Observable,
    Output,
    OutputFamily,
    Param,
    Point,
    Polyline,
    Var,
    rate,
)

th1, th2, th3 = sp.symbols("th1 th2 th3", real=True)
m0, mt, m1, m2, g = sp.symbols("m0 mt m1 m2 g", real=True)
h, h0, ht, l1, l2, lc1, lc2 = sp.symbols("h h0 ht l1 l2 lc1 lc2", real=True)


def tensor(body: str, entries: str = "xx yy zz xy xz yz") -> tuple[sp.Symbol, ...]:
    """Inertia tensor symbols I<body>_xx ... in URDF order; entries not named are 0."""
    named = entries.split()
    return tuple(sp.Symbol(f"I{body}_{e}", real=True) if e in named else sp.Integer(0)
                 for e in ("xx", "yy", "zz", "xy", "xz", "yz"))


def tensor_params(body: str, meaning: str, values: dict[str, float]) -> tuple[Param, ...]:
    """The parameters of :func:`tensor` (diagonal entries positive, products any sign)."""
    return tuple(Param(f"I{body}_{e}", v, "kg m^2", f"{meaning} inertia, $I_{{{e}}}$ entry "
                       "(body frame, about the centre of mass)",
                       bound="positive" if e[0] == e[1] else "any")
                 for e, v in values.items())


a = phi + th1  # azimuth of the arm's vertical plane
b1, b2 = th2, th2 + th3  # elevations of the upper arm and the forearm
reach = l1 * sp.cos(b1) + l2 * sp.cos(b2)  # horizontal distance of the tip from the yaw axis
height = h + l1 * sp.sin(b1) + l2 * sp.sin(b2)  # tip height
x_E, y_E, z_E = x_F + reach * sp.cos(a), y_F + reach * sp.sin(a), height
elbow = (x_F + l1 * sp.cos(b1) * sp.cos(a), y_F + l1 * sp.cos(b1) * sp.sin(a),
         h + l1 * sp.sin(b1))
_G = (x_F - l * sp.cos(phi), y_F - l * sp.sin(phi))  # axle centre


def along(origin: tuple, length: sp.Expr, elevation: sp.Expr) -> tuple[sp.Expr, ...]:
    """The point ``length`` from ``origin`` along the link at ``elevation`` in the arm's plane."""
    return (origin[0] + length * sp.cos(elevation) * sp.cos(a),
            origin[1] + length * sp.cos(elevation) * sp.sin(a),
            origin[2] + length * sp.sin(elevation))


BODIES = (
    Body("platform", m0, (*_G, h0), orientation=(("z", phi),), inertia=tensor("0", "xx yy zz")),
    Body("turret", mt, (x_F, y_F, ht), orientation=(("z", a),), inertia=tensor("t", "xx yy zz")),
    Body("upper arm", m1, along((x_F, y_F, h), lc1, b1), orientation=(("z", a), ("y", -b1)),
         inertia=tensor("1")),
    Body("forearm", m2, along(elbow, lc2, b2), orientation=(("z", a), ("y", -b2)),
         inertia=tensor("2")),
)
ARM_SPEEDS = (Var("th1_dot", "rad/s", "base yaw rate"),
              Var("th2_dot", "rad/s", "shoulder pitch rate"),
              Var("th3_dot", "rad/s", "elbow pitch rate"))
TASK = (Output("x_F", x_F, "mount point $F$, $x$"), Output("y_F", y_F, "mount point $F$, $y$"),
        Output("x_E", x_E, "tip $E$, $x$"), Output("y_E", y_E, "tip $E$, $y$"),
        Output("z_E", z_E, "tip $E$, height"))
OBSERVABLES = (
    Observable("heading", phi, "rad", r"platform heading $\phi$"),
    Observable("wheel_base", l, "m", "axle centre $G$ to the mount point $F$"),
    Point("axle", *_G, r"axle centre $G = F - l\,(\cos\phi, \sin\phi)$"),
    Point("platform_com", *_G, "platform centre of mass (above $G$)"),
    Point("shoulder", x_F, y_F, "mount point $F$, below the shoulder on the yaw axis"),
    Point("elbow", *elbow[:2], "elbow, ground projection"),
    Point("tip", x_E, y_E, "tip $E$, ground projection"),
    Observable("shoulder_height", h, "m", "shoulder height above the ground"),
    Observable("elbow_height", elbow[2], "m", "elbow height above the ground"),
    Observable("tip_height", z_E, "m", "tip height above the ground"),
    *drive_observables(_G),
)
# The posture figure (runtime/posture.py): the turret, the two links, the platform's plate
# (a drawing: 0.25 m behind G to 0.1 m ahead of F, the track plus 2 cm wide, at h0) and the
# wheels (circles of radius r about their centres b/2 beside G).
_r, _b = sp.symbols("r b", real=True)
_u = (sp.cos(phi), sp.sin(phi))  # platform forward
_v = (-sp.sin(phi), sp.cos(phi))  # platform left


def _on_plate(ahead: sp.Expr, left: sp.Expr, up: sp.Expr) -> tuple[sp.Expr, ...]:
    """The point ``ahead`` of G along the platform axis, ``left`` of it, at height ``up``."""
    return (_G[0] + ahead * _u[0] + left * _v[0], _G[1] + ahead * _u[1] + left * _v[1], up)


_plate = [(-sp.Rational(1, 4), -1), (l + sp.Rational(1, 10), -1), (l + sp.Rational(1, 10), 1),
          (-sp.Rational(1, 4), 1), (-sp.Rational(1, 4), -1)]
_half = _b / 2 + sp.Rational(1, 50)
DRAWING = (
    Polyline("turret", ((x_F, y_F, h0), (x_F, y_F, h))),
    Polyline("upper_arm", ((x_F, y_F, h), elbow)),
    Polyline("forearm", (elbow, (x_E, y_E, z_E))),
    Polyline("plate", tuple(_on_plate(a, side * _half, h0) for a, side in _plate), "base"),
    *(Polyline(f"wheel_{side}", tuple(_on_plate(_r * sp.cos(2 * sp.pi * k / 12), sign * _b / 2,
                                                _r + _r * sp.sin(2 * sp.pi * k / 12))
                                      for k in range(13)), "base")
      for side, sign in (("left", 1), ("right", -1))),
)
# What the singular sets mean (the report prints them beside det J).
MOUNT_ON_AXLE = ("the mount point $F$ is the axle centre, which cannot move sideways: the "
                 "platform loses a degree of freedom")
ARM_STRETCHED = (r"the arm is stretched or folded ($\theta_3 = 0$ or $\pi$): the tip cannot "
                 "move along the arm")
OVER_SHOULDER = ("the tip is on the vertical through the shoulder: turning the base yaw does "
                 "not move it")
_over = 1.2  # shoulder pitch of the configuration "over_shoulder" [rad]
_L1, _L2 = 0.40, 0.35

MODEL = Model(
    name="spatial_mm",
    title="Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm",
    source="derive/models/spatial_mm.py (issue 18); the platform of paper 001's DDMM",
    coordinates=(
        Var("x_F", "m", "arm mount point $F$, $x$"),
        Var("y_F", "m", "arm mount point $F$, $y$"),
        Var("phi", "rad", "platform heading"),
        Var("th1", "rad", "base yaw (turret relative to the platform)"),
        Var("th2", "rad", "shoulder pitch (upper arm above the horizontal)"),
        Var("th3", "rad", "elbow pitch (forearm relative to the upper arm)"),
    ),
    speeds=(*WHEEL_SPEEDS, *ARM_SPEEDS),
    inputs=(*WHEEL_TORQUES, Var("tau_1", "N m", "base yaw torque"),
            Var("tau_2", "N m", "shoulder torque"), Var("tau_3", "N m", "elbow torque")),
    params=(
        Param("m0", 50.0, "kg", "platform mass (paper 001 Table 1)"),
        *tensor_params("0", "platform", {"xx": 0.54, "yy": 1.208, "zz": 1.417}),
        Param("h0", 0.20, "m", "platform centre-of-mass height (above G)"),
        Param("mt", 3.0, "kg", "turret mass"),
        *tensor_params("t", "turret", {"xx": 0.0083, "yy": 0.0083, "zz": 0.0054}),
        Param("ht", 0.40, "m", "turret centre-of-mass height on the yaw axis"),
        Param("h", 0.50, "m", "shoulder height above the ground, on the yaw axis"),
        Param("m1", 4.0, "kg", "upper arm mass"),
        *tensor_params("1", "upper arm", {"xx": 0.004, "yy": 0.0533, "zz": 0.0533,
                                          "xy": 0.0004, "xz": 0.002, "yz": -0.0003}),
        Param("l1", _L1, "m", "upper arm length, shoulder to elbow"),
        Param("lc1", 0.20, "m", "shoulder to the upper arm's centre of mass", bound="any"),
        Param("m2", 3.0, "kg", "forearm mass"),
        *tensor_params("2", "forearm", {"xx": 0.003, "yy": 0.0306, "zz": 0.0306,
                                        "xy": -0.0002, "xz": 0.001, "yz": 0.0002}),
        Param("l2", _L2, "m", "forearm length, elbow to tip"),
        Param("lc2", 0.15, "m", "elbow to the forearm's centre of mass", bound="any"),
        *DRIVE_PARAMS,
        Param("g", 9.81, "m/s^2", "gravitational acceleration (along $-z$)"),
    ),
    bodies=BODIES,
    constraints=(NO_SIDE_SLIP,),  # no side slip at G
    actuated_rates=(*WHEEL_RATES, *(rate(s) for s in (th1, th2, th3))),
    null_space=null_space(joints=3),
    frame_angle=phi,
    gravity=(0, 0, -g),
    outputs=(
        OutputFamily("platform", r"platform map $[\dot x_F, \dot y_F]$ from the wheel rates",
                     TASK[:2],
                     speeds=("theta_l_dot", "theta_r_dot"),
                     special_cases=(("$l = 0$", {"l": 0.0}),),
                     singular_meanings=((l, MOUNT_ON_AXLE),)),
        OutputFamily("arm", "tip $E$ from the joint rates (the fixed-base arm Jacobian)",
                     TASK[2:], speeds=("th1_dot", "th2_dot", "th3_dot"),
                     singular_meanings=((sp.sin(th3), ARM_STRETCHED), (reach, OVER_SHOULDER))),
        OutputFamily("task", "mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$", TASK,
                     operational_space=True, special_cases=(("$l = 0$", {"l": 0.0}),),
                     singular_meanings=((l, MOUNT_ON_AXLE), (sp.sin(th3), ARM_STRETCHED),
                                        (reach, OVER_SHOULDER))),
    ),
    conventions=r"$z$ up, gravity along $-z$; wheels ordered [left, right], $b$ is the full "
                r"wheel track, $\dot\phi = (r/b)(\dot\theta_r - \dot\theta_l)$ (paper 001 eq. 3); "
                r"$R = R_z(a)\,R_y(-\beta)$ turns a link's body $x$ axis to its direction at "
                r"azimuth $a = \phi + \theta_1$ and elevation $\beta$; inertia tensors in URDF "
                r"order ($I_{xx}, I_{yy}, I_{zz}, I_{xy}, I_{xz}, I_{yz}$), about the centre of "
                "mass in the body frame.",
    configurations={
        "home": (0.0, 0.0, 0.0, 0.0, 0.6, -1.2),
        "stretched": (0.0, 0.0, 0.0, 0.0, 0.5, 0.0),
        # l1 cos th2 + l2 cos(th2 + th3) = 0: the tip on the vertical through F.
        "over_shoulder": (0.0, 0.0, 0.0, 0.0, _over,
                          math.acos(-_L1 * math.cos(_over) / _L2) - _over),
    },
    tex_names={"th1": r"\theta_1", "th2": r"\theta_2", "th3": r"\theta_3", "lc1": "l_{c1}",
               "lc2": "l_{c2}", "mt": "m_t", "ht": "h_t", "h0": "h_0",
               **{f"I{k}_{e}": f"I^{{{k}}}_{{{e}}}" for k in "0t12"
                  for e in ("xx", "yy", "zz", "xy", "xz", "yz")}},
    angle_labels={"phi": r"\phi", "th1": "1", "th2": "2", "th3": "3"},
    summary="A differential-drive platform (paper 001's DDMM platform: two driven wheels on "
            "one axle, no side slip at the axle centre $G$) carrying a three-joint arm at $F$, "
            "a distance $l$ ahead of $G$: a turret yawing about the vertical through $F$, an "
            "upper arm pitching at the shoulder (height $h$) and a forearm pitching at the "
            "elbow, each link a rigid body with a full inertia tensor, under gravity. Six "
            "coordinates, one constraint, five speeds (two wheel rates, three joint rates). "
            "Output: the task $[x_F, y_F, x_E, y_E, z_E]$ of the mount point and the tip, with "
            "its square Jacobian $J$ and $\\det J$, singular where the arm is stretched or "
            "folded, where the tip is over the shoulder axis, and for $l = 0$.",
    observables=OBSERVABLES,
    drawing=DRAWING,
)
