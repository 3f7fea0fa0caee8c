"""The double pendulum of example-robot-data's double_pendulum.urdf, written by hand from the
numbers of the file (no URDF reader): the reference for the imported model.

    q[0] joint1   link 1 about the base's x axis [rad]
    q[1] joint2   link 2 about link 1's x axis [rad]

Joint 1 sits at o1 = (0.0060872, 0, 0.035) m in the fixed base, joint 2 at o2 = (0.023, 0,
0.1) m in link 1; both turn about x. Link i has mass m_i, centre of mass c_i in its frame
and inertia I_i about it (the file's <inertial> blocks, their rpy all zero):

    R1 = rot_x(q1),  p1 = o1 + R1 c1,   R2 = rot_x(q1) rot_x(q2),  p2 = o1 + R1 (o2 + rot_x(q2) c2).
"""

import sympy as sp

from derive.spec import Body, Model, Param, Var, rate, rot_x

N = sp.Rational
q1, q2 = sp.symbols("joint1 joint2", real=True)
g = sp.Symbol("g", real=True)
o1 = sp.Matrix([N("0.0060872"), 0, N("0.035")])
o2 = sp.Matrix([N("0.023"), 0, N("0.1")])
c1 = sp.Matrix([N("0.0086107"), N("2.1727E-06"), N("0.036012")])
c2 = sp.Matrix([N("-0.0050107"), N("1.9371E-10"), N("0.10088")])
# (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) about the centre of mass, link axes
I1 = (N("0.00040827"), N("0.00038791"), N("3.6421E-05"), N("1.2675E-09"), N("1.8738E-05"),
      N("3.5443E-08"))
I2 = (N("0.0011753"), N("0.0011666"), N("1.4553E-05"), N("-3.854E-13"), N("-2.9304E-08"),
      N("-5.2365E-12"))

MODEL = Model(
    name="double_pendulum_by_hand",
    title="Double pendulum written by hand",
    source="example-robot-data double_pendulum.urdf, typed in",
    coordinates=(Var("joint1", "rad", "link 1 angle"), Var("joint2", "rad", "link 2 angle")),
    speeds=(Var("joint1_dot", "rad/s", "link 1 rate"), Var("joint2_dot", "rad/s", "link 2 rate")),
    inputs=(Var("tau_joint1", "N m", "joint 1 torque"), Var("tau_joint2", "N m", "joint 2 torque")),
    params=(Param("g", 9.81, "m/s^2", "gravity along -z"),),
    bodies=(
        Body("link1", N("0.26703"), tuple(o1 + rot_x(q1) * c1), orientation=(("x", q1),),
             inertia=I1),
        Body("link2", N("0.33238"), tuple(o1 + rot_x(q1) * (o2 + rot_x(q2) * c2)),
             orientation=(("x", q1), ("x", q2)), inertia=I2),
    ),
    constraints=(),
    actuated_rates=(rate(q1), rate(q2)),
    gravity=(0, 0, -g),
)
