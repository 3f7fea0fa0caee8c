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

from derive.spec import (
    Body,
    Model,
    Observable,
    Output,
    OutputFamily,
    PaperStatement,
    Param,
    Point,
    Pose,
    ReportName,
    Var,
    pose_heading,
    pose_speed,
    pose_x,
    pose_y,
    pose_yaw_rate,
    rate,
)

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

CIRCLE = (Var("xf", "m", "circle centre, $x$"), Var("yf", "m", "circle centre, $y$"),
          Var("R", "m", "circle radius"))
LINE = (Var("A", "1", "line coefficient"), Var("B", "1", "line coefficient"),
        Var("C", "m", "line coefficient, the line $A x + B y + C = 0$"))
DIRECTION = (Var("a1", "1", r"alignment weight $a_1 \in [a_{1,\min}, 1]$, eq. (30)"),
             Var("a2", "1", r"turning side $a_2 = \pm 1$, eq. (31)"))

# Report names (paper 000's abbreviations): c = r/(2b); the look-ahead point's offset from the
# circle centre and its distance d_k (eq. 18); alpha, beta of the singularity study (eq. 32-36),
# our reading: beta = d_k (xi . u) with xi the counter-clockwise tangent, alpha = -(e . u).
C_NAME = ReportName("c", "c", r / (2 * b), "wheel radius over the wheel track (eq. 3)", "r")
# The line's names, in the pattern of the circle's: nu = |(A, B)|, e_n = nu times the signed
# distance of the look-ahead point (eliminates C), and the heading's components along the
# normal (A, B) and the direction (B, -A) of the line, times nu (eliminate A and B).
nu, e_n, alpha_l, beta_l = sp.symbols("nu e_n alpha_l beta_l", real=True)
LINE_NAMES = (
    ReportName("nu", r"\nu", sp.sqrt(A**2 + B**2), "length of the line's normal $(A, B)$"),
    ReportName("e_n", "e_n", A * (x0 + L * sp.cos(phi)) + B * (y0 + L * sp.sin(phi)) + C,
               r"$\nu$ times the signed distance of the look-ahead point from the line", "C"),
    ReportName("alpha_l", r"\alpha", A * sp.cos(phi) + B * sp.sin(phi),
               r"$\nu$ times the heading's component along the normal $(A, B)$", "A"),
    ReportName("beta_l", r"\beta", B * sp.cos(phi) - A * sp.sin(phi),
               r"$\nu$ times the heading's component along the line direction $(B, -A)$",
               "B"),
)
ex, ey, dk, alpha, beta = sp.symbols("e_x e_y d_k alpha beta", real=True)
CIRCLE_NAMES = (
    ReportName("e_x", "e_x", x0 + L * sp.cos(phi) - xf,
               "$x$ offset of the look-ahead point from the centre", "x0"),
    ReportName("e_y", "e_y", y0 + L * sp.sin(phi) - yf,
               "$y$ offset of the look-ahead point from the centre", "y0"),
    ReportName("d_k", "d_k", sp.sqrt(ex**2 + ey**2),
               "distance of the look-ahead point from the centre (eq. 18)"),
)
ALPHA_BETA = (
    ReportName("alpha", r"\alpha", -(ex * sp.cos(phi) + ey * sp.sin(phi)),
               "component along the heading of the way to the centre", "e_x"),
    ReportName("beta", r"\beta", ex * sp.sin(phi) - ey * sp.cos(phi),
               "$d_k$ times the cosine between the heading and the counter-clockwise tangent",
               "e_y"),
)

# What the singular sets mean, and the modified families' simplification (issue 21).
AXLE_POINT = (r"the output point is the axle centre, which cannot move sideways: $\Phi$ is "
              "singular for every state (eq. 23-24)")
CENTRE = "the look-ahead point at the circle's centre, where the distance has no direction"
NO_LINE = "no line: $A = B = 0$"
MODIFIED = ("driving (weight $a_1$) and turning (weight $a_2(1 - a_1)$) act on the distance's "
            "acceleration in the same proportion as on the modified speed, so the two outputs "
            "cannot be set independently. The paper (eq. 32-36) keeps $a_1$ above "
            r"$a_{1,\min}$ to stay off this set, but that does not suffice: with the runtime's "
            r"$a_1$, $a_2$ this factor changes sign in a thin wedge of headings beside the "
            r"reversed heading (docs/path-following.md), where $\Phi$ is singular")
HELD = (r"$a_1$ and $a_2$ are treated as constants, so the drift has no $\dot a_1$ terms, "
        r"although $a_1 = \frac{1}{2}(1 + \xi\cdot u)$ depends on the state (eq. 30): the "
        "control law is a sampled-data one, with $a_1$, $a_2$ computed from the path direction "
        "at each control instant and held over one control period.")
alpha_c = -((xL - xf) * sp.cos(phi) + (yL - yf) * sp.sin(phi))  # alpha in the model's symbols
beta_c = (xL - xf) * sp.sin(phi) - (yL - yf) * sp.cos(phi)

y_circle = Output("y1", circle_distance, "look-ahead distance to the circle", "eq. (14)")
y_line = Output("y1", line_distance, "signed look-ahead distance to the line", "eq. (25)")
y_speed = Output("y2", forward_speed, "forward speed of the axle centre", "eq. (17)")
y_modified = Output("y2", modified_speed, "direction-aware speed output", "eq. (29)")

# What paper 000 prints (OCR readings in shared/papers/README.md), checked by derive/emit/paper.py.
_cb = c * b
_S = sp.Matrix([[_cb * sp.cos(phi)] * 2, [_cb * sp.sin(phi)] * 2, [1, 0], [0, 1]])
_xL, _yL = x0 + L * sp.cos(phi), y0 + L * sp.sin(phi)
_Jh = sp.Matrix([[(_xL - xf) / dk, (_yL - yf) / dk,
                  (-L * c * (x0 - xf) * sp.sin(phi) + L * c * (y0 - yf) * sp.cos(phi)) / dk,
                  (L * c * (x0 - xf) * sp.sin(phi) - L * c * (y0 - yf) * sp.cos(phi)) / dk]])
_NOT_DERIVED = "the controller is the runtime's; the report derives no control law"
PAPER = (
    PaperStatement("000", "1", "coordinates", sp.Matrix([x0, y0, th_r, th_l])),
    PaperStatement("000", "2", "constraints[0:1,0:1]",
                   sp.Matrix([xd * sp.sin(phi) - yd * sp.cos(phi)]),
                   "the paper's sign; the first row of $A$ (eq. 4) is its negative",
                   relation="proportional", scale=sp.Integer(-1)),
    PaperStatement("000", "3", "constraints[1:2,0:1]",
                   sp.Matrix([xd * sp.cos(phi) + yd * sp.sin(phi) - _cb * (thrd + thld)]),
                   "written as left minus right side; the second row of $A$ is its negative",
                   relation="proportional", scale=sp.Integer(-1)),
    PaperStatement("000", "4", "A", sp.Matrix([[-sp.sin(phi), sp.cos(phi), 0, 0],
                                               [-sp.cos(phi), -sp.sin(phi), _cb, _cb]])),
    PaperStatement("000", "5", "M", (4, 4),
                   r"$M\ddot q + V = E\tau - A^{T}\lambda$; the paper prints no entries of $M$, "
                   "$V$, $E$: the shape is compared", relation="shape"),
    PaperStatement("000", "6", "S", _S),
    PaperStatement("000", "7", "speeds", sp.Matrix([thrd, thld]),
                   r"$\eta = [\dot\theta_r, \dot\theta_l]$"),
    PaperStatement("000", "8", "qdot", None,
                   r"$\ddot q = \dot S\eta + S\dot\eta$ is used inside $V'$ (eq. 9); $\dot S$ is "
                   "not printed"),
    PaperStatement("000", "9", "E_red", sp.eye(2), "$S^{T}E = I$: the torques act on the wheels"),
    PaperStatement("000", "9", "V_red", "V_red_christoffel",
                   r"$V' = S^{T}M\dot S\eta + S^{T}V$ against the Christoffel route"),
    PaperStatement("000", "10", "qdot", None, r"state $x = [q;\ \eta]$: a definition"),
    PaperStatement("000", "11", "qdot", None,
                   r"$\dot x = f(x) + g(x)\tau$: printed in section 4 from $S$, $M'$, $V'$, no "
                   "new expression"),
    PaperStatement("000", "12", "feedback", "feedback_paper",
                   r"the feedback of section 4, $\tau = (S^{T}E)^{-1}(M'u + V')$, against the "
                   r"paper's form, which takes $S^{T}E = I$"),
    PaperStatement("000", "13", "qdot", None, r"$\dot x = [S\eta;\ u]$: the linearized system "
                   "of section 4, a definition"),
    PaperStatement("000", "14", "family:circle:outputs[0:1,0:1]",
                   sp.Matrix([sp.sqrt((_xL - xf) ** 2 + (_yL - yf) ** 2) - R])),
    PaperStatement("000", "15", "family:lookahead:outputs[0:1,0:1]", sp.Matrix([_xL])),
    PaperStatement("000", "16", "family:lookahead:outputs[1:2,0:1]", sp.Matrix([_yL])),
    PaperStatement("000", "17", "family:circle:outputs[1:2,0:1]",
                   sp.Matrix([_cb * (thrd + thld)]),
                   r"$y_2 = \dot x_0 \cos\phi + \dot y_0 \sin\phi = c b(\eta_1 + \eta_2)$"),
    PaperStatement("000", "18", "family:circle:jacobian[0:1,0:4]", _Jh,
                   r"$J_h = \partial h_1/\partial q$; the OCR writes $x_0 - x_f$ where "
                   "$x_L - x_f$ would be expected in the last two entries, which is the same "
                   "expression"),
    PaperStatement("000", "19", "qdot", None, r"$v_1 = -k_1\dot y_1 - k_2 y_1$: " + _NOT_DERIVED),
    PaperStatement("000", "20", "qdot", None,
                   r"$v_2 = \dot y_{2d} - k_3(y_2 - y_{2d})$: " + _NOT_DERIVED),
    PaperStatement("000", "21", "family:circle:decoupling",
                   sp.Matrix.vstack(_Jh * _S, sp.Matrix([[_cb, _cb]])),
                   r"$\Phi = [J_h S;\ c b,\ c b]$: the printed matrix is illegible; compared "
                   "with our reading of it from eq. 17-18", relation="reading"),
    PaperStatement("000", "22", "family:circle:det",
                   (y0 - yf) * sp.cos(phi) - (x0 - xf) * sp.sin(phi),
                   "the factor in front is illegible in the OCR; the derived one is "
                   "$2 L b c^2/d_k$",
                   relation="proportional", scale=2 * L * b * c**2 / dk),
    PaperStatement("000", "23-24", "family:circle:special:0", sp.Integer(0),
                   r"$L = 0$ (axle centre as output point): $\Phi$ singular for every state"),
    PaperStatement("000", "25", "family:line:outputs[0:1,0:1]",
                   sp.Matrix([(A * _xL + B * _yL + C) / sp.sqrt(A**2 + B**2)])),
    PaperStatement("000", "26", "family:line:outputs[1:2,0:1]", sp.Matrix([_cb * (thrd + thld)])),
    PaperStatement("000", "27", "family:circle:det",
                   (x0 - xf) * sp.sin(phi) - (y0 - yf) * sp.cos(phi),
                   "singular set of the circle output", relation="factor"),
    PaperStatement("000", "28", "family:line:det", B * sp.cos(phi) - A * sp.sin(phi),
                   "singular set of the line output", relation="factor"),
    PaperStatement("000", "29", "family:circle_modified:outputs[1:2,0:1]",
                   sp.Matrix([a1 * _cb * (thrd + thld) + a2 * (1 - a1) * _cb * (thrd - thld)]),
                   r"our reading: the last factor $(\eta_1 - \eta_2)$ is uncertain in the OCR",
                   relation="reading"),
    PaperStatement("000", "30", "qdot", None,
                   r"$a_1 = \frac{1}{2}(1 + \xi\cdot u)$: computed by the runtime from the path "
                   "direction at each control instant and held over the control period (the "
                   "modified families' simplification)"),
    PaperStatement("000", "31", "qdot", None,
                   r"the paper prints $a_2 = \operatorname{sign}((\xi\times u)\cdot k)$; the "
                   r"runtime uses the opposite sign, $\operatorname{sign}((u\times\xi)\cdot k)$: "
                   "with the paper's sign the nearly reversed robot turns away from the path "
                   "direction and chatters about the reversed heading (docs/path-following.md)",
                   relation="differs"),
    *(PaperStatement("000", k, "qdot", None,
                     "illegible in the OCR (the singularity study of the modified output); "
                     r"its $\det\Phi$ is derived in the section of the family circle_modified")
      for k in ("32", "33", "34", "35", "36a")),
    PaperStatement("000", "36b", "family:circle_modified:det",
                   beta**2 + (dk + alpha) * beta - dk * alpha,
                   "singular condition for $a_2 = 1$ with $a_1 = (1 + \\beta/d_k)/2$ (eq. 30): "
                   r"the derived factor is $L\beta^2 + (L d_k + b\alpha)\beta - b d_k\alpha$, "
                   "which is $b$ times the printed one only when $L = b$",
                   relation="factor", scale=b,
                   subs=(("a2", sp.Integer(1)), ("a1", (1 + beta / dk) / 2))),
    PaperStatement("000", "37", "family:circle:zero_dimension", sp.Integer(3),
                   "$z = T(x)$, a diffeomorphism: the OCR shows $y_1$, $y_2$, $\\dot y_1$ and "
                   "three more coordinates; the derived zero-output manifold has dimension "
                   "$6 - 3 = 3$; the paper prints no dimension: compared is our count",
                   relation="reading"),
    PaperStatement("000", "38", "family:circle:zero_qdot", sp.zeros(4, 1),
                   r"$\dot z_4 = \dot z_5 = \dot z_6 = 0$: on the zero-output manifold "
                   r"$\dot q = S\eta^* = 0$, Lagrange stable but not asymptotically stable; "
                   "compared is our reading of that statement, not a printed equation",
                   relation="reading"),
)

# What the runtime reads of the state (kernel observables), and the state of a planar pose:
# heading phi, forward speed v = c b (eta1 + eta2), yaw rate w = c (eta1 - eta2), so
# theta_r = phi/(2c), theta_l = -phi/(2c), eta1 = (v/(c b) + w/c)/2, eta2 = (v/(c b) - w/c)/2.
OBSERVABLES = (
    Observable("heading", phi, "rad", r"platform heading $\phi = c(\theta_r - \theta_l)$"),
    Observable("forward_speed", forward_speed, "m/s", "forward speed of the axle centre"),
    Observable("yaw_rate", c * (eta1 - eta2), "rad/s", r"yaw rate $\dot\phi$"),
    Observable("wheel_radius", r, "m", "wheel radius"),
    Observable("half_track", b, "m", "half the wheel track"),
    Observable("lookahead_distance", L, "m", "look-ahead distance"),
    Point("axle", x0, y0, "wheel-axis centre"),
    Point("lookahead", xL, yL, "look-ahead point, $L$ ahead of the axle centre"),
    Point("wheel_right", x0 + b * sp.sin(phi), y0 - b * sp.cos(phi), "right wheel centre"),
    Point("wheel_left", x0 - b * sp.sin(phi), y0 + b * sp.cos(phi), "left wheel centre"),
)
POSE = Pose(q=(pose_x, pose_y, pose_heading / (2 * c), -pose_heading / (2 * c)),
            eta=((pose_speed / (c * b) + pose_yaw_rate / c) / 2,
                 (pose_speed / (c * b) - pose_yaw_rate / c) / 2))

MODEL = Model(
    name="wmr",
    title="Differential-drive platform (Sarkar-Yun-Kumar), paper 000",
    source="paper 000 (dynamic path following with a temporary path generator), eq. (1)-(31)",
    coordinates=(
        Var("x0", "m", "wheel-axis centre, $x$"),
        Var("y0", "m", "wheel-axis centre, $y$"),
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
        Param("I_w", 0.0016, "kg m^2", "wheel spin inertia about the axle ($m_w r^2/2$)"),
        Param("I_m", 0.0008, "kg m^2", "wheel inertia about a diameter ($m_w r^2/4$)"),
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
        OutputFamily("lookahead", "the look-ahead point, $L$ ahead of the axle centre",
                     (Output("xL", xL, "look-ahead point, $x$", "eq. (15)"),
                      Output("yL", yL, "look-ahead point, $y$", "eq. (16)")),
                     paper="eq. (15)-(16)", special_cases=(("$L = 0$", {"L": 0.0}),),
                     singular_meanings=((L, AXLE_POINT),)),
        OutputFamily("circle", "distance to a circle and forward speed", (y_circle, y_speed),
                     CIRCLE, paper="eq. (14), (17)-(22), (27)",
                     special_cases=(("$L = 0$ (eq. 23-24)", {"L": 0.0}),),
                     report_names=CIRCLE_NAMES,
                     singular_meanings=(
                         (L, AXLE_POINT),
                         ((x0 - xf) * sp.sin(phi) - (y0 - yf) * sp.cos(phi),
                          "the heading points along the radius, at or away from the centre: "
                          "the wheels can then change the distance only through the forward "
                          "speed, which $y_2$ already fixes (eq. 27)"),
                         ((xL - xf) ** 2 + (yL - yf) ** 2, CENTRE))),
        OutputFamily("line", "distance to a straight line and forward speed", (y_line, y_speed),
                     LINE, paper="eq. (25)-(26), (28)",
                     special_cases=(("$L = 0$", {"L": 0.0}),), report_names=LINE_NAMES,
                     singular_meanings=(
                         (L, AXLE_POINT),
                         (B * sp.cos(phi) - A * sp.sin(phi),
                          "the heading is normal to the line: the wheels can then change the "
                          "distance only through the forward speed, which $y_2$ already fixes "
                          "(eq. 28)"),
                         (A**2 + B**2, NO_LINE))),
        OutputFamily("circle_modified", "distance to a circle and modified speed",
                     (y_circle, y_modified), CIRCLE + DIRECTION, paper="eq. (14), (29), (36b)",
                     report_names=CIRCLE_NAMES + ALPHA_BETA, simplifications=(HELD,),
                     singular_meanings=(
                         (a2 * b * (1 - a1) * alpha_c - L * a1 * beta_c, MODIFIED),
                         ((xL - xf) ** 2 + (yL - yf) ** 2, CENTRE))),
        OutputFamily("line_modified", "distance to a line and modified speed",
                     (y_line, y_modified), LINE + DIRECTION, paper="eq. (25), (29)",
                     report_names=LINE_NAMES, simplifications=(HELD,),
                     singular_meanings=(
                         (a1 * L * (B * sp.cos(phi) - A * sp.sin(phi))
                          - a2 * (1 - a1) * b * (A * sp.cos(phi) + B * sp.sin(phi)), MODIFIED),
                         (A**2 + B**2, NO_LINE))),
    ),
    conventions="Wheels ordered [right, left]; $b$ is half the wheel track, $c = r/(2b)$.",
    configurations={"origin": (0.0, 0.0, 0.0, 0.0)},
    tex_names={"xf": "x_f", "yf": "y_f", "xL": "x_L", "yL": "y_L"},
    report_names=(C_NAME,),
    paper=PAPER,
    summary="A differential-drive platform (paper 000, after Sarkar, Yun and Kumar): two driven "
            "wheels on one axle, the platform's centre of mass a distance $d$ ahead of the axle, "
            "two nonholonomic constraints (no side slip, rolling). Outputs: a look-ahead point "
            "$L$ ahead of the axle, its distance to a circle or a line, and the forward speed or "
            "the direction-aware modified speed.",
    observables=OBSERVABLES,
    pose=POSE,
)
