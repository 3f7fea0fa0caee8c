"""What the DDMM and the CLMM of paper 001 share: a platform carrying a planar 2R arm at F.

Coordinates (paper 001 eq. 16):
    q[0] x_F   arm mount point F, x [m]
    q[1] y_F   arm mount point F, y [m]
    q[2] phi   platform heading [rad]
    q[3] th1   joint 1, upper arm relative to the platform axis [rad]
    q[4] th2   joint 2, forearm relative to the upper arm [rad]
Bodies (eq. 17, wheels and casters massless): the platform (m0, J0) with its centre of mass d0
ahead of the axle centre G = F - l (cos phi, sin phi), the upper arm (m1, J1) and the forearm
(m2, J2) with centres of mass lc1, lc2 along the links. End effector (eq. 5-6 integrated):
E = F + l1 (cos(phi + th1), sin(phi + th1)) + l2 (cos(phi + th1 + th2), sin(phi + th1 + th2)).

Geometry reading (Table 1, Fig. 1-2): Fig. 2 lists its four arm labels in the order l1, l_c1,
l2, l_c2 (OCR `1,`, `1,,`, `I,`, `l,,`: one subscript letter for a length, two for a centre
of mass) with the values 0.30, 0.15, 0.35, 0.12 m, and Fig. 1 prints the same four values next
to l = 0.30 m, b and r: so l1 = 0.30 m, l_c1 = 0.15 m, l2 = 0.35 m, l_c2 = 0.12 m. The text
makes the axle centre G the platform's centre of mass (eq. 17 writes the platform's kinetic
energy with v_G, "the velocity of the platform center of mass, v_G"), so d0 = 0 by default;
d0 stays a parameter for platforms whose centre of mass lies off the axle. J1 and J2 equal
m l^2/12 of uniform rods of lengths l1, l2, but the paper gives J directly, so that fixes
nothing about l_c2. The arm reaches |l1 - l2| = 0.05 m to l1 + l2 = 0.65 m, which holds the
paper's initial (0.640 m) and final (0.141 m) F-to-E offsets.
"""

import sympy as sp

from derive.spec import Body, Observable, Output, Param, Point, ReportName, Var, rate

x_F, y_F, phi, th1, th2 = sp.symbols("x_F y_F phi th1 th2", real=True)
m0, J0, m1, J1, m2, J2 = sp.symbols("m0 J0 m1 J1 m2 J2", real=True)
l1, l2, lc1, lc2, l, d0 = sp.symbols("l1 l2 lc1 lc2 l d0", real=True)  # noqa: E741
xFd, yFd, phid, th1d, th2d = (rate(s) for s in (x_F, y_F, phi, th1, th2))

a1 = phi + th1  # absolute angle of the upper arm
a12 = phi + th1 + th2  # absolute angle of the forearm
c, s = sp.cos(phi), sp.sin(phi)  # platform axis
x_E = x_F + l1 * sp.cos(a1) + l2 * sp.cos(a12)
y_E = y_F + l1 * sp.sin(a1) + l2 * sp.sin(a12)

COORDINATES = (
    Var("x_F", "m", "arm mount point $F$, $x$"),
    Var("y_F", "m", "arm mount point $F$, $y$"),
    Var("phi", "rad", "platform heading"),
    Var("th1", "rad", "joint 1 (upper arm relative to the platform axis)"),
    Var("th2", "rad", "joint 2 (forearm relative to the upper arm)"),
)
ARM_PARAMS = (
    Param("m0", 50.0, "kg", "platform mass (Table 1)"),
    Param("J0", 1.417, "kg m^2", "platform yaw inertia about its centre of mass (Table 1)"),
    Param("m1", 4.0, "kg", "upper arm mass (Table 1)"),
    Param("J1", 0.030, "kg m^2", "upper arm inertia about its centre of mass (Table 1)"),
    Param("m2", 3.5, "kg", "forearm mass (Table 1)"),
    Param("J2", 0.036, "kg m^2", "forearm inertia about its centre of mass (Table 1)"),
    Param("l1", 0.30, "m", "upper arm length ($J_1 = m_1 l_1^2/12$)"),
    Param("l2", 0.35, "m", "forearm length ($J_2 = m_2 l_2^2/12$)"),
    Param("lc1", 0.15, "m", "joint 1 to the upper arm's centre of mass ($l_{c1}$, Fig. 1-2)"),
    Param("lc2", 0.12, "m", "joint 2 to the forearm's centre of mass ($l_{c2}$, Fig. 1-2)"),
)
PLATFORM_COM = Param("d0", 0.0, "m", "platform centre of mass ahead of the axle centre $G$ "
                     "(0: $G$ is the centre of mass, paper 001 eq. 17)", bound="any")
BODIES = (
    Body("platform", m0, (x_F - (l - d0) * c, y_F - (l - d0) * s), ((J0, phi),)),
    Body("upper arm", m1, (x_F + lc1 * sp.cos(a1), y_F + lc1 * sp.sin(a1)), ((J1, a1),)),
    Body("forearm", m2,
         (x_F + l1 * sp.cos(a1) + lc2 * sp.cos(a12), y_F + l1 * sp.sin(a1) + lc2 * sp.sin(a12)),
         ((J2, a12),)),
)
#: What the runtime and figures read of a posture (kernel observables): heading, the axle
#: centre G = F - l u, the platform's centre of mass, the mount (shoulder) F, elbow and tip E.
_elbow = (x_F + l1 * sp.cos(a1), y_F + l1 * sp.sin(a1))
ARM_OBSERVABLES = (
    Observable("heading", phi, "rad", r"platform heading $\phi$"),
    Observable("wheel_base", l, "m", "axle centre $G$ to the mount point $F$"),
    Point("axle", x_F - l * c, y_F - l * s, r"axle centre $G = F - l(\cos\phi, \sin\phi)$"),
    Point("platform_com", x_F - (l - d0) * c, y_F - (l - d0) * s,
          "platform centre of mass, $d_0$ ahead of $G$"),
    Point("shoulder", x_F, y_F, "arm mount point $F$ (joint 1)"),
    Point("elbow", *_elbow, "joint 2"),
    Point("tip", x_E, y_E, "end effector $E$"),
)
#: No side slip of the axle centre G, written at F (eq. 2, 8, 16).
NO_SIDE_SLIP = xFd * s - yFd * c + l * phid
JOINT_RATES = (th1d, th2d)
JOINT_SPEEDS = (Var("th1_dot", "rad/s", "joint 1 rate"), Var("th2_dot", "rad/s", "joint 2 rate"))
JOINT_TORQUES = (Var("tau_1", "N m", "joint 1 torque"), Var("tau_2", "N m", "joint 2 torque"))
CONFIGURATIONS = {
    # Section 6.1 initial posture (x_F, y_F, phi, th1, th2) = (0.5 m, 0.5 m, 120, -30, -20 deg).
    "initial": (0.5, 0.5, 2.0943951023931953, -0.5235987755982988, -0.3490658503988659),
    "stretched": (0.0, 0.0, 0.0, 0.0, 0.0),
}


#: LaTeX names and the angles printed as c_1, s_12, c_phi1 ... in the report.
TEX_NAMES = {"th1": r"\theta_1", "th2": r"\theta_2", "lc1": "l_{c1}", "lc2": "l_{c2}"}
ANGLE_LABELS = {"phi": r"\phi", "th1": "1", "th2": "2"}
J11, J12, J21, J22 = sp.symbols("J11 J12 J21 J22", real=True)
#: Paper 001's abbreviations: the fixed-base arm Jacobian (eq. 6) and the mass groups of M'.
REPORT_NAMES = (
    ReportName("m", "m", m0 + m1 + m2, "total mass"),
    ReportName("mu1", r"\mu_1", m1 * lc1 + m2 * l1, "first moment of the arm about joint 1"),
    ReportName("mu2", r"\mu_2", m2 * lc2, "first moment of the forearm about joint 2"),
    ReportName("I_a", "I_a", J1 + J2 + m1 * lc1**2 + m2 * (l1**2 + lc2**2),
               r"arm inertia about joint 1 without the $l_1 l_{c2}\cos\theta_2$ term"),
    ReportName("I_2", "I_2", J2 + m2 * lc2**2, "forearm inertia about joint 2"),
)
#: Eq. (6a-d), used by the paper statements (printed forms in J_ij).
ARM_JACOBIAN = {
    J11: -l1 * sp.sin(th1) - l2 * sp.sin(th1 + th2), J12: -l2 * sp.sin(th1 + th2),
    J21: l1 * sp.cos(th1) + l2 * sp.cos(th1 + th2), J22: l2 * sp.cos(th1 + th2)}


def platform_energy(vG: tuple[sp.Expr, sp.Expr]) -> sp.Expr:
    """Eq. (17) as printed: T = 1/2 m0 |v_G|^2 + 1/2 J0 phi'^2 + the two links, with v_G the
    velocity of the axle centre (the platform's centre of mass) and the links' centres of
    mass l_c1, l_c2 along them; in the rates q' of eq. (16)."""
    qd = (xFd, yFd, phid, th1d, th2d)
    q = (x_F, y_F, phi, th1, th2)

    def vel(p):
        return sum(sp.diff(p, qi) * qdi for qi, qdi in zip(q, qd, strict=True))
    c1 = (x_F + lc1 * sp.cos(a1), y_F + lc1 * sp.sin(a1))
    c2 = (x_F + l1 * sp.cos(a1) + lc2 * sp.cos(a12), y_F + l1 * sp.sin(a1) + lc2 * sp.sin(a12))
    v1, v2 = (vel(c1[0]), vel(c1[1])), (vel(c2[0]), vel(c2[1]))
    return sp.expand(m0 * (vG[0] ** 2 + vG[1] ** 2) / 2 + J0 * phid**2 / 2
                     + m1 * (v1[0] ** 2 + v1[1] ** 2) / 2 + J1 * (phid + th1d) ** 2 / 2
                     + m2 * (v2[0] ** 2 + v2[1] ** 2) / 2
                     + J2 * (phid + th1d + th2d) ** 2 / 2)


def task(eq: str) -> tuple[Output, ...]:
    """The task x = [x_F, y_F, x_E, y_E] (eq. 7 / 13), labelled with the paper's equation."""
    return (Output("x_F", x_F, "mount point $F$, $x$", eq),
            Output("y_F", y_F, "mount point $F$, $y$", eq),
            Output("x_E", x_E, "end effector $E$, $x$", eq),
            Output("y_E", y_E, "end effector $E$, $y$", eq))
