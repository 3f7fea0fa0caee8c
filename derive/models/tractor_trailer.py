"""Differential-drive tractor with one passive trailer hitched on its axle (not a paper model).

The worked example of docs/adding-a-robot.md. Coordinates:
    q[0] x0      tractor axle centre (= the hitch), x [m]
    q[1] y0      tractor axle centre, y [m]
    q[2] theta0  tractor heading [rad]
    q[3] theta1  trailer heading [rad]
Speeds eta = [v, w]: forward speed of the axle centre and yaw rate of the tractor. The trailer
axle lies d1 behind the hitch, (x1, y1) = (x0 - d1 cos theta1, y0 - d1 sin theta1).

Constraints (no side slip of either axle):
    -x0' sin theta0 + y0' cos theta0 = 0,
    -x0' sin theta1 + y0' cos theta1 - d1 theta1' = 0,
so with x0' = v cos theta0, y0' = v sin theta0 the trailer follows theta1' = (v / d1) sin(theta0
- theta1). Bodies: the tractor (m0, J0) with its centre of mass d0 ahead of the axle; the trailer
(m1, J1) with its centre of mass e1 ahead of its own axle. The inputs are the force along the
tractor axis and the yaw torque (power f v + tau w), so S^T E = I.

Hand form of the reduced mass matrix (the tests' reference), delta = theta0 - theta1:
    M' = diag(m0 + m1 cos^2 delta + (m1 e1^2 + J1) sin^2 delta / d1^2,  J0 + m0 d0^2).
Outputs: a point L ahead of the tractor axle (det Phi = L), and the two headings (det Phi =
sin(delta) / d1: the trailer cannot be steered by accelerating while it is aligned).
"""

import sympy as sp

from derive.spec import Body, Model, Output, OutputFamily, Param, Var, rate

x0, y0, th0, th1 = sp.symbols("x0 y0 theta0 theta1", real=True)
m0, J0, d0, m1, J1, d1, e1, L = sp.symbols("m0 J0 d0 m1 J1 d1 e1 L", real=True)
xd, yd, th0d, th1d = (rate(s) for s in (x0, y0, th0, th1))
v, w = sp.symbols("v w", real=True)

# What the headings family's singular set means.
ALIGNED = (r"tractor and trailer aligned ($\theta_0 = \theta_1$: straight driving, the normal "
           r"operating state) or folded back ($\theta_0 - \theta_1 = \pi$): accelerating then "
           "does not turn the trailer, so its heading cannot be steered through this family "
           "where the vehicle usually drives; steer it through a look-ahead point instead")

MODEL = Model(
    name="tractor_trailer",
    title="Differential-drive tractor with one on-axle-hitched passive trailer",
    source="worked example of docs/adding-a-robot.md (not a paper model)",
    coordinates=(
        Var("x0", "m", "tractor axle centre (hitch), $x$"),
        Var("y0", "m", "tractor axle centre (hitch), $y$"),
        Var("theta0", "rad", "tractor heading"),
        Var("theta1", "rad", "trailer heading"),
    ),
    speeds=(Var("v", "m/s", "forward speed of the tractor axle centre"),
            Var("w", "rad/s", "tractor yaw rate")),
    inputs=(Var("f", "N", "force along the tractor axis"), Var("tau", "N m", "yaw torque")),
    params=(
        Param("m0", 10.0, "kg", "tractor mass"),
        Param("J0", 0.5, "kg m^2", "tractor yaw inertia about its centre of mass"),
        Param("d0", 0.1, "m", "tractor centre of mass ahead of its axle", bound="any"),
        Param("m1", 5.0, "kg", "trailer mass"),
        Param("J1", 0.4, "kg m^2", "trailer yaw inertia about its centre of mass"),
        Param("d1", 0.8, "m", "hitch to the trailer axle"),
        Param("e1", 0.4, "m", "trailer centre of mass ahead of the trailer axle", bound="any"),
        Param("L", 0.3, "m", "look-ahead distance of the tractor output", bound="any"),
    ),
    bodies=(
        Body("tractor", m0, (x0 + d0 * sp.cos(th0), y0 + d0 * sp.sin(th0)), ((J0, th0),)),
        Body("trailer", m1, (x0 - (d1 - e1) * sp.cos(th1), y0 - (d1 - e1) * sp.sin(th1)),
             ((J1, th1),)),
    ),
    constraints=(
        -xd * sp.sin(th0) + yd * sp.cos(th0),  # tractor axle: no side slip
        -xd * sp.sin(th1) + yd * sp.cos(th1) - d1 * th1d,  # trailer axle: no side slip
    ),
    actuated_rates=(xd * sp.cos(th0) + yd * sp.sin(th0), th0d),
    null_space=sp.Matrix([
        [sp.cos(th0), 0],
        [sp.sin(th0), 0],
        [0, 1],
        [sp.sin(th0 - th1) / d1, 0],
    ]),
    frame_angle=th0,
    outputs=(
        OutputFamily("lookahead", "point $L$ ahead of the tractor axle",
                     (Output("xL", x0 + L * sp.cos(th0), "look-ahead point, $x$"),
                      Output("yL", y0 + L * sp.sin(th0), "look-ahead point, $y$")),
                     singular_meanings=((L, "the output point is the tractor's axle centre, "
                                            "which cannot move sideways"),)),
        OutputFamily("headings", "trailer and tractor headings",
                     (Output("theta1", th1, "trailer heading"),
                      Output("theta0", th0, "tractor heading")),
                     singular_meanings=((sp.sin(th0 - th1), ALIGNED),)),
    ),
    conventions="Speeds $[v, w]$: forward speed and yaw rate of the tractor; the hitch is the "
                "tractor axle centre. The trailer follows "
                r"$\dot\theta_1 = (v/d_1)\sin(\theta_0 - \theta_1)$.",
    summary="A differential-drive tractor pulling one passive trailer hitched at the tractor's "
            "axle centre (a worked example, not a paper model). Two nonholonomic constraints "
            "(no side slip of either axle) leave two speeds, the tractor's forward speed $v$ "
            "and yaw rate $w$; the inputs are the force along the tractor axis and the yaw "
            "torque. Outputs: a point $L$ ahead of the tractor axle, and the two headings. "
            r"The hitch angle $\gamma = \theta_0 - \theta_1$ obeys "
            r"$\dot\gamma = w - (v/d_1)\sin\gamma$: driving forward ($v > 0$, $w = 0$) it "
            "decays, reversing ($v < 0$) it grows: the trailer jackknifes unless the tractor "
            "steers against it.",
    configurations={"aligned": (0.0, 0.0, 0.0, 0.0), "bent": (0.0, 0.0, 0.6, 0.0)},
)
