"""The double pendulum of example-robot-data, imported from its maker's URDF file.

    q[0] joint1   link 1 about the base's x axis [rad]
    q[1] joint2   link 2 about link 1's x axis [rad]

A fixed base (the file's base_link), two revolute joints about parallel x axes, the links'
centres of mass slightly off their axes (the file's SolidWorks export), gravity along -z.
The file's joint damping (0.05) is not part of the rigid-body model; the joints' zero limits
are ignored. tests/urdf/ compares the derivation with Pinocchio (CRBA, RNEA) and with the
same pendulum written by hand (tests/urdf/models/double_pendulum_by_hand.py).
"""

from derive.urdf import from_urdf, packaged

MODEL = from_urdf(
    packaged("double_pendulum_description/urdf/double_pendulum.urdf"),
    name="double_pendulum",
    base="fixed",
    title="Double pendulum (example-robot-data URDF)",
    configurations={"hanging_up": (0.0, 0.0), "bent": (0.5, -1.0)},
)


def _spong(model):
    """Spong, Hutchinson and Vidyasagar's mass matrix of the planar two-link arm (Robot
    Modeling and Control, the planar elbow manipulator), with the file's numbers:

        M11 = I1 + I2 + m1 |c1|^2 + m2 (l^2 + |c2|^2 + 2 p . R(q2) c2),
        M12 = I2 + m2 (|c2|^2 + p . R(q2) c2),   M22 = I2 + m2 |c2|^2,

    in the plane normal to the joint axes (x): c_i the centre of mass of link i in its frame,
    p the origin of joint 2 in link 1's frame (l = |p|), I_i the inertia about the axis
    through c_i, R(q2) the rotation by q2 about x. The textbook puts c2 on the link line
    (p . R(q2) c2 = l lc2 cos q2); the file's c2 lies 1.9e-10 m off it, a sin q2 term."""
    import sympy as sp

    j1, j2 = model.joints
    b1, b2 = model.bodies
    q2 = sp.Symbol(j2.coordinate, real=True)
    p = sp.Matrix(j2.xyz[1:])
    c1, c2 = sp.Matrix(j1.com[1:]), sp.Matrix(j2.com[1:])
    R = sp.Matrix([[sp.cos(q2), -sp.sin(q2)], [sp.sin(q2), sp.cos(q2)]])
    m1, m2, i1, i2 = b1.mass, b2.mass, b1.inertia[0], b2.inertia[0]
    pc = (p.T * R * c2)[0]
    d22 = i2 + m2 * (c2.T * c2)[0]
    d12 = d22 + m2 * pc
    d11 = i1 + m1 * (c1.T * c1)[0] + d22 + m2 * ((p.T * p)[0] + 2 * pc)
    return sp.Matrix([[d11, d12], [d12, d22]])


def _with_textbook(model):
    from dataclasses import replace

    from derive.spec import PaperStatement

    return replace(model, paper=(PaperStatement(
        "textbook", "Spong", "M_red", _spong(model),
        r"the planar two-link arm's $M$ of Spong, Hutchinson and Vidyasagar (Robot Modeling "
        r"and Control, planar elbow manipulator) with the file's masses, centres of mass, "
        r"inertias about $x$ and joint offset, the centre of mass of link 2 taken where the "
        r"file puts it (off the link line by $1.9\cdot 10^{-10}$ m, a $\sin q_2$ term)",
        display=r"M = \begin{bmatrix} I_1 + I_2 + m_1 l_{c1}^2 + m_2(l_1^2 + l_{c2}^2 + 2 l_1 "
                r"l_{c2} c_2) & \text{sym.} \\ I_2 + m_2(l_{c2}^2 + l_1 l_{c2} c_2) & I_2 + m_2 "
                r"l_{c2}^2\end{bmatrix}"),))


MODEL = _with_textbook(MODEL)
