"""A thin rolling disc on a horizontal plane (the classical Chaplygin/Appell example).

Coordinates:
    q[0] x_c    contact point, x [m]
    q[1] y_c    contact point, y [m]
    q[2] psi    heading: the disc's forward direction (cos psi, sin psi, 0) [rad]
    q[3] theta  lean: rotation about the forward direction, 0 upright [rad]
    q[4] phi    spin about the disc's axis [rad]
Orientation R = rot_z(psi) rot_x(theta) rot_y(phi): the disc's axis is its body y axis,
a = R e_y = (-sin psi cos theta, cos psi cos theta, sin theta), and its centre sits r above
the contact point along the disc plane's upward direction,
    c = (x + r sin psi sin theta, y - r cos psi sin theta, r cos theta),
so the contact height c_z - r |cos theta| vanishes identically (no configuration constraint).
The wheel's two rolling rows (derive/mechanics/wheels.py) leave the speeds eta = [psi', theta',
phi']; a uniform thin disc has I = diag(m r^2/4, m r^2/2, m r^2/4) in the body frame. The
inputs are generalized forces on the three angles (S^T E = I); the reference tests run them
at zero.
"""

import sympy as sp

from derive.spec import Body, Model, PaperStatement, Param, Point, Var, Wheel, rate

x, y, psi, theta, phi = sp.symbols("x_c y_c psi theta phi", real=True)
m, r, g = sp.symbols("m r g", real=True)
Omega = sp.Symbol("Omega", real=True)

# The classical results (Routh; Neimark and Fufaev, Dynamics of Nonholonomic Systems): steady
# turning at lean theta and heading rate Omega needs the spin
#     s = -(4 g sin(theta) + 5 Omega^2 r cos(theta) sin(theta)) / (6 Omega r cos(theta))
# (Newton-Euler about the centre, tests/physics/test_rolling_disc.py; for a large circle
# tan(theta) = -(3/2) v^2 / (g R)), and rolling straight upright is stable in the lean above
# the spin sqrt(g / (3 r)), the critical speed v^2 = g r / 3.
STEADY_SPIN = -(4 * g * sp.sin(theta) + 5 * Omega**2 * r * sp.cos(theta) * sp.sin(theta)) / (
    6 * Omega * r * sp.cos(theta))
TEXTBOOK = (
    PaperStatement("textbook", "steady turning", "bias_gravity", sp.zeros(3, 1),
                   r"$V' + G' = 0$ (so $\dot\eta = 0$ with no input) at $\dot\theta = 0$, "
                   r"$\dot\psi = \Omega$, $\dot\phi = -(4 g s_{\theta} + 5\Omega^2 r c_{\theta} "
                   r"s_{\theta})/(6\Omega r c_{\theta})$, Routh's steady motion of a thin disc",
                   subs=(("theta_dot", sp.Integer(0)), ("psi_dot", Omega),
                         ("phi_dot", STEADY_SPIN)),
                   display=r"V' + G' = 0 \text{ at } \dot\theta = 0,\ \dot\psi = \Omega,\ "
                           r"\dot\phi = -\frac{4 g s_{\theta} + 5\Omega^2 r c_{\theta} s_{\theta}}"
                           r"{6\Omega r c_{\theta}}"),
    PaperStatement("textbook", "critical speed", "critical_spin:theta:phi_dot",
                   sp.sqrt(g / (3 * r)),
                   r"upright straight rolling at spin $\dot\phi = s$ is stable in the lean "
                   r"exactly for $s > \sqrt{g/(3r)}$ (critical speed $v^2 = g r/3$): the "
                   r"positive root of the lowest coefficient of the characteristic polynomial "
                   r"of the exact linearization in $(\theta, \eta)$",
                   display=r"s_c = \sqrt{g/(3 r)}"),
)

centre = (x + r * sp.sin(psi) * sp.sin(theta), y - r * sp.cos(psi) * sp.sin(theta),
          r * sp.cos(theta))
axis = (-sp.sin(psi) * sp.cos(theta), sp.cos(psi) * sp.cos(theta), sp.sin(theta))

MODEL = Model(
    name="rolling_disc",
    title="Thin disc rolling without slipping on a plane",
    source="reference robot of issue 18 (checked against sympy.physics.mechanics' KanesMethod)",
    coordinates=(
        Var("x_c", "m", "contact point x"),
        Var("y_c", "m", "contact point y"),
        Var("psi", "rad", "heading"),
        Var("theta", "rad", "lean (0 upright)"),
        Var("phi", "rad", "spin"),
    ),
    speeds=(Var("psi_dot", "rad/s", "heading rate"), Var("theta_dot", "rad/s", "lean rate"),
            Var("phi_dot", "rad/s", "spin rate")),
    inputs=(Var("tau_psi", "N m", "torque on the heading"),
            Var("tau_theta", "N m", "torque on the lean"),
            Var("tau_phi", "N m", "torque on the spin")),
    params=(
        Param("m", 2.0, "kg", "disc mass"),
        Param("r", 0.3, "m", "disc radius"),
        Param("g", 9.81, "m/s^2", "gravitational acceleration"),
    ),
    bodies=(
        Body("disc", m, centre, orientation=(("z", psi), ("x", theta), ("y", phi)),
             inertia=(m * r**2 / 4, m * r**2 / 2, m * r**2 / 4, 0, 0, 0)),
    ),
    wheels=(Wheel("disc", "disc", centre, axis, r),),
    constraints=(),
    gravity=(0, 0, -g),
    actuated_rates=tuple(rate(s) for s in (psi, theta, phi)),
    conventions=r"$R = R_z(\psi)\,R_x(\theta)\,R_y(\phi)$; $(x_c, y_c)$ is the contact point; "
                "the disc's axis is its body $y$ axis.",
    configurations={"upright": (0.0, 0.0, 0.0, 0.0, 0.0)},
    angle_labels={"psi": r"\psi", "theta": r"\theta", "phi": r"\phi"},
    paper=TEXTBOOK,
    observables=(Point("contact", x, y, "contact point"),
                 Point("centre", centre[0], centre[1], "disc centre (ground projection)")),
    summary="A thin uniform disc of mass $m$ and radius $r$ rolling without slipping on a "
            "horizontal plane under gravity: three nonholonomic speeds (heading, lean and spin "
            "rates) from the two rolling rows of its declared wheel.",
)
