"""Differential-drive platform of Sarkar, Yun & Kumar (IJRR 1994), as used by paper 000.

Coordinates (paper 000 eq. 1), wheels ordered [right, left], b is HALF the wheel track:
    q[0] x0       wheel-axis centre, x [m]
    q[1] y0       wheel-axis centre, y [m]
    q[2] theta_r  right wheel angle [rad]
    q[3] theta_l  left wheel angle [rad]
The heading is phi = c (theta_r - theta_l) with c = r / (2 b) (the constant offset is folded
into the wheel angles). Speeds eta = [theta_r_dot, theta_l_dot] (eq. 7), inputs tau = [tau_r,
tau_l] act on the wheel angles.

Bodies: the platform (mass m_c, yaw inertia I_c about its centre of mass, which lies d ahead
of the axle on the symmetry axis) and two wheels (mass m_w each, spin inertia I_w about the
axle, I_m about a diameter, centred b to either side of the axle centre).

Constraints (eq. 2-4): no side slip and rolling of the axle centre,
    -x0' sin phi + y0' cos phi = 0,   -x0' cos phi - y0' sin phi + c b (theta_r' + theta_l') = 0.

Outputs (eq. 14-17, 25-26, 29): look-ahead point (xL, yL) = (x0 + L cos phi, y0 + L sin phi);
distance to a circle (xf, yf, R) or a line A x + B y + C = 0; forward speed c b (eta1 + eta2);
the direction-aware modified speed a1 c b (eta1 + eta2) + a2 (1 - a1) c b (eta1 - eta2), with
a1, a2 computed by the runtime from the path direction and held constant over a step
(paper 000 eq. 30-31). Table 1 values are the defaults where legible; L (illegible) = 0.2 m.
"""

import sympy as sp

from derive.spec import Body, Model, Output, OutputFamily, Param, Var, rate

x0, y0, th_r, th_l = sp.symbols("x0 y0 theta_r theta_l", real=True)
m_c, m_w, I_c, I_w, I_m, d, b, r, L = sp.symbols("m_c m_w I_c I_w I_m d b r L", real=True)
xf, yf, R, A, B, C, a1, a2 = sp.symbols("xf yf R A B C a1 a2", real=True)
eta1, eta2 = sp.symbols("theta_r_dot theta_l_dot", real=True)

c = r / (2 * b)
phi = sp.Symbol("phi", real=True)  # heading, eq. (1): phi = c (theta_r - theta_l)
xd, yd, thrd, thld = (rate(s) for s in (x0, y0, th_r, th_l))

# Look-ahead point, eq. (15)-(16), and the outputs built on it.
xL = x0 + L * sp.cos(phi)
yL = y0 + L * sp.sin(phi)
circle_distance = sp.sqrt((xL - xf) ** 2 + (yL - yf) ** 2) - R  # eq. (14)
line_distance = (A * xL + B * yL + C) / sp.sqrt(A**2 + B**2)  # eq. (25)
forward_speed = c * b * (eta1 + eta2)  # eq. (17)
modified_speed = a1 * c * b * (eta1 + eta2) + a2 * (1 - a1) * c * b * (eta1 - eta2)  # eq. (29)

CIRCLE = (Var("xf", "m", "circle centre x"), Var("yf", "m", "circle centre y"),
          Var("R", "m", "circle radius"))
LINE = (Var("A", "1", "line coefficient A"), Var("B", "1", "line coefficient B"),
        Var("C", "m", "line coefficient C"))
DIRECTION = (Var("a1", "1", "alignment weight a1 in [a1_min, 1], eq. (30)"),
             Var("a2", "1", "turning side a2 = +-1, eq. (31)"))

y_circle = Output("y1", circle_distance, "look-ahead distance to the circle", "eq. (14)")
y_line = Output("y1", line_distance, "signed look-ahead distance to the line", "eq. (25)")
y_speed = Output("y2", forward_speed, "forward speed of the axle centre", "eq. (17)")
y_modified = Output("y2", modified_speed, "direction-aware speed output", "eq. (29)")

MODEL = Model(
    name="wmr",
    title="Differential-drive platform (Sarkar-Yun-Kumar), paper 000",
    source="paper 000 (dynamic path following with a temporary path generator), eq. (1)-(31)",
    coordinates=(
        Var("x0", "m", "wheel-axis centre x"),
        Var("y0", "m", "wheel-axis centre y"),
        Var("theta_r", "rad", "right wheel angle"),
        Var("theta_l", "rad", "left wheel angle"),
    ),
    speeds=(Var("theta_r_dot", "rad/s", "right wheel rate"),
            Var("theta_l_dot", "rad/s", "left wheel rate")),
    inputs=(Var("tau_r", "N m", "right wheel torque"), Var("tau_l", "N m", "left wheel torque")),
    params=(
        Param("m_c", 9.6, "kg", "platform mass (Table 1 total 10.6 kg less two wheels)"),
        Param("m_w", 0.5, "kg", "mass of one wheel"),
        Param("I_c", 0.08, "kg m^2", "platform yaw inertia about its centre of mass (Table 1)"),
        Param("I_w", 0.0016, "kg m^2", "wheel spin inertia about the axle (m_w r^2 / 2)"),
        Param("I_m", 0.0008, "kg m^2", "wheel inertia about a diameter (m_w r^2 / 4)"),
        Param("d", 0.05, "m", "centre of mass ahead of the wheel axle", bound="any"),
        Param("b", 0.3, "m", "half the wheel track (Table 1)"),
        Param("r", 0.08, "m", "wheel radius (Table 1)"),
        Param("L", 0.2, "m", "look-ahead distance (illegible in Table 1)", bound="any"),
    ),
    bodies=(
        Body("platform", m_c, (x0 + d * sp.cos(phi), y0 + d * sp.sin(phi)), ((I_c, phi),)),
        Body("right wheel", m_w, (x0 + b * sp.sin(phi), y0 - b * sp.cos(phi)),
             ((I_w, th_r), (I_m, phi))),
        Body("left wheel", m_w, (x0 - b * sp.sin(phi), y0 + b * sp.cos(phi)),
             ((I_w, th_l), (I_m, phi))),
    ),
    constraints=(
        -xd * sp.sin(phi) + yd * sp.cos(phi),  # eq. (2): no side slip
        -xd * sp.cos(phi) - yd * sp.sin(phi) + c * b * (thrd + thld),  # eq. (3): rolling
    ),
    actuated_rates=(thrd, thld),
    null_space=sp.Matrix([  # eq. (6)
        [c * b * sp.cos(phi), c * b * sp.cos(phi)],
        [c * b * sp.sin(phi), c * b * sp.sin(phi)],
        [1, 0],
        [0, 1],
    ]),
    frame_angle=phi,
    abbreviations=((phi, c * (th_r - th_l)),),
    outputs=(
        OutputFamily("lookahead", "look-ahead point (xL, yL)",
                     (Output("xL", xL, "look-ahead point x", "eq. (15)"),
                      Output("yL", yL, "look-ahead point y", "eq. (16)")),
                     paper="eq. (15)-(16)", special_cases=(("L = 0", {"L": 0.0}),)),
        OutputFamily("circle", "distance to a circle and forward speed", (y_circle, y_speed),
                     CIRCLE, paper="eq. (14), (17)-(22), (27)",
                     special_cases=(("L = 0 (eq. 23-24)", {"L": 0.0}),)),
        OutputFamily("line", "distance to a straight line and forward speed", (y_line, y_speed),
                     LINE, paper="eq. (25)-(26), (28)",
                     special_cases=(("L = 0", {"L": 0.0}),)),
        OutputFamily("circle_modified", "distance to a circle and modified speed",
                     (y_circle, y_modified), CIRCLE + DIRECTION, paper="eq. (14), (29)-(36)"),
        OutputFamily("line_modified", "distance to a line and modified speed",
                     (y_line, y_modified), LINE + DIRECTION, paper="eq. (25), (29)-(36)"),
    ),
    conventions="Wheels ordered [right, left]; b is half the wheel track, c = r/(2b).",
    configurations={"origin": (0.0, 0.0, 0.0, 0.0)},
)
