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

Geometry reading (Table 1, Fig. 1-2): J1 = 0.030 = m1 l1^2/12 and J2 = 0.036 = m2 l2^2/12 pin
the links to l1 = 0.30 m, l2 = 0.35 m as uniform rods with their centres at the midpoints;
J0 = 1.417 matches a uniform 0.5 m x 0.3 m plate; its centre d0 = 0.12 m ahead of G. The arm
reaches |l1 - l2| = 0.05 m to l1 + l2 = 0.65 m, which holds the paper's initial (0.640 m) and
final (0.141 m) F-to-E offsets.
"""

import sympy as sp

from derive.spec import Body, Output, Param, Var, rate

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
    Var("x_F", "m", "arm mount point F, x"),
    Var("y_F", "m", "arm mount point F, y"),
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
    Param("l1", 0.30, "m", "upper arm length (J1 = m1 l1^2 / 12)"),
    Param("l2", 0.35, "m", "forearm length (J2 = m2 l2^2 / 12)"),
    Param("lc1", 0.15, "m", "joint 1 to the upper arm's centre of mass (midpoint)"),
    Param("lc2", 0.175, "m", "joint 2 to the forearm's centre of mass (midpoint)"),
)
PLATFORM_COM = Param("d0", 0.12, "m", "platform centre of mass ahead of the axle centre G",
                     bound="any")
BODIES = (
    Body("platform", m0, (x_F - (l - d0) * c, y_F - (l - d0) * s), ((J0, phi),)),
    Body("upper arm", m1, (x_F + lc1 * sp.cos(a1), y_F + lc1 * sp.sin(a1)), ((J1, a1),)),
    Body("forearm", m2,
         (x_F + l1 * sp.cos(a1) + lc2 * sp.cos(a12), y_F + l1 * sp.sin(a1) + lc2 * sp.sin(a12)),
         ((J2, a12),)),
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


def task(eq: str) -> tuple[Output, ...]:
    """The task x = [x_F, y_F, x_E, y_E] (eq. 7 / 13), labelled with the paper's equation."""
    return (Output("x_F", x_F, "mount point F, x", eq),
            Output("y_F", y_F, "mount point F, y", eq),
            Output("x_E", x_E, "end effector E, x", eq),
            Output("y_E", y_E, "end effector E, y", eq))
