"""The Whipple bicycle's linearization by the engine (derive.linearize.linearize on the
derivation of tests/fixtures/constrained_models/bicycle_tree.py) against
sympy.physics.mechanics' KanesMethod on the same bodies, written here from the fixture's
geometry without the engine.

The Kane model (the formulation of sympy's own Whipple test, physics/mechanics/tests/
test_kane3.py, in the fixture's frames): yaw Y = N R_z(psi), lean L = Y R_x(phi), rear frame
B = L R_y(theta_b), front frame H = B turned by delta about (-sin lam, 0, cos lam)_B; the
wheels spin about L.y and H.y. The rear wheel's material contact point is at rest (its
rolling constraint, x and y are ignorable), so its centre moves with omega_R x r_R L.z; the
front wheel's material contact point C_F = F_o + r_F unit((H.y . N.z) H.y - N.z) has zero
velocity along N.x, N.y, N.z (its z row is the time derivative of the pitch's configuration
constraint (C_F - C_R) . N.z = 0). Speeds u = q' for (psi, theta_b, phi, delta) plus the
wheel rates; independent (phi', delta', theta_r'), dependent (psi', theta_b', theta_f').
Gravity -m g N.z at each centre of mass. KanesMethod gives M_full x' = F_full for
x = (q, u); here it is evaluated numerically about upright rolling at v = r_R theta_r', the
pitch re-solved from the contact height and the dependent speeds from the velocity
constraints at each state, and differentiated by complex step in (phi, delta, phi', delta').
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (
    KanesMethod,
    Point,
    ReferenceFrame,
    RigidBody,
    dynamicsymbols,
    inertia,
)

from derive.linearize import derived

from . import test_bicycle_linear as linear
from .test_bicycle_linear import MODEL, lean_steer

pytestmark = pytest.mark.slow
dv = linear.dv  # the engine's derivation of the fixture (a fixture)

SPEEDS = (0.0, 2.0, 4.0, 5.0, 7.5)
P = {prm.name: prm.default for prm in MODEL.params}


def kane_bicycle():
    """The bicycle's frames, points, bodies and KanesMethod (see the module docstring)."""
    psi, theta_b, phi, delta = dynamicsymbols("psi theta_b phi delta")
    u_psi, u_b, u_phi, u_delta, u_r, u_f = dynamicsymbols("u_psi u_b u_phi u_delta u_r u_f")
    (w, c, lam, g, r_r, r_f, m_r, m_b, m_h, m_f, x_b, z_b, x_h, z_h) = sp.symbols(
        "w c lam g r_R r_F m_R m_B m_H m_F x_B z_B x_H z_H")
    I_rxx, I_ryy, I_fxx, I_fyy = sp.symbols("I_Rxx I_Ryy I_Fxx I_Fyy")
    I_bxx, I_byy, I_bzz, I_bxz = sp.symbols("I_Bxx I_Byy I_Bzz I_Bxz")
    I_hxx, I_hyy, I_hzz, I_hxz = sp.symbols("I_Hxx I_Hyy I_Hzz I_Hxz")

    N = ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", [psi, N.z])
    L = Y.orientnew("L", "Axis", [phi, Y.x])
    B = L.orientnew("B", "Axis", [theta_b, L.y])
    H = B.orientnew("H", "Axis", [delta, -sp.sin(lam) * B.x + sp.cos(lam) * B.z])
    Rw, Fw = ReferenceFrame("R"), ReferenceFrame("F")
    Y.set_ang_vel(N, u_psi * N.z)
    L.set_ang_vel(Y, u_phi * Y.x)
    B.set_ang_vel(L, u_b * L.y)
    H.set_ang_vel(B, u_delta * (-sp.sin(lam) * B.x + sp.cos(lam) * B.z))
    Rw.set_ang_vel(L, u_r * L.y)
    Fw.set_ang_vel(H, u_f * H.y)

    C_r = Point("C_R")  # the rear wheel's material contact point, at rest
    C_r.set_vel(N, 0)
    R_o = C_r.locatenew("R_o", r_r * L.z)
    G_b = R_o.locatenew("G_B", x_b * B.x + z_b * B.z)
    S = R_o.locatenew("S", (w + c) * B.x - r_r * B.z)  # the steer axis' ground point
    G_h = S.locatenew("G_H", (x_h - w - c) * H.x + (z_h + r_r) * H.z)
    F_o = S.locatenew("F_o", -c * H.x + r_f * H.z)
    C_f = F_o.locatenew("C_F", r_f * ((H.y & N.z) * H.y - N.z).normalize())
    R_o.v2pt_theory(C_r, N, Rw)
    for pt in (G_b, S):
        pt.v2pt_theory(R_o, N, B)
    for pt in (G_h, F_o):
        pt.v2pt_theory(S, N, H)
    C_f.v2pt_theory(F_o, N, Fw)

    bodies = [RigidBody("rear_wheel", R_o, Rw, m_r, (inertia(L, I_rxx, I_ryy, I_rxx), R_o)),
              RigidBody("rear_frame", G_b, B, m_b,
                        (inertia(B, I_bxx, I_byy, I_bzz, 0, 0, I_bxz), G_b)),
              RigidBody("front_frame", G_h, H, m_h,
                        (inertia(H, I_hxx, I_hyy, I_hzz, 0, 0, I_hxz), G_h)),
              RigidBody("front_wheel", F_o, Fw, m_f, (inertia(H, I_fxx, I_fyy, I_fxx), F_o))]
    loads = [(body.masscenter, -body.mass * g * N.z) for body in bodies]
    q = [psi, theta_b, phi, delta]
    kd = [psi.diff() - u_psi, theta_b.diff() - u_b, phi.diff() - u_phi,
          delta.diff() - u_delta]
    vel = [C_f.vel(N) & N.x, C_f.vel(N) & N.y, C_f.vel(N) & N.z]
    km = KanesMethod(N, q_ind=q, u_ind=[u_phi, u_delta, u_r],
                     u_dependent=[u_psi, u_b, u_f], velocity_constraints=vel, kd_eqs=kd,
                     constraint_solver="CRAMER")
    params = [w, c, lam, g, r_r, r_f, m_r, m_b, m_h, m_f, x_b, z_b, x_h, z_h, I_rxx, I_ryy,
              I_fxx, I_fyy, I_bxx, I_byy, I_bzz, I_bxz, I_hxx, I_hyy, I_hzz, I_hxz]
    return dict(N=N, frames=dict(rear_wheel=L, rear_frame=B, front_frame=H, front_wheel=H),
                points=dict(rear_wheel=R_o, rear_frame=G_b, front_frame=G_h, front_wheel=F_o,
                            contact=C_f, rear_contact=C_r),
                km=km, bodies=bodies, loads=loads, q=q, u=km.u, vel=vel, params=params)


@pytest.fixture(scope="module")
def kane():
    return kane_bicycle()


def _values(bk):
    return [P[str(s)] for s in bk["params"]]


def _position(bk, name):
    """A point's N coordinates from the rear contact, as a function of (q, params)."""
    vec = bk["points"][name].pos_from(bk["points"]["rear_contact"])
    return sp.lambdify([bk["q"], bk["params"]], vec.to_matrix(bk["N"]), cse=True)


def _pitch(height, dheight, phi, delta, p):
    """theta_b with the front contact on the ground (Newton from 0; complex-safe)."""
    tb = 0.0 * phi
    for _ in range(50):
        step = height([0.0, tb, phi, delta], p) / dheight([0.0, tb, phi, delta], p)
        tb = tb - step
        if abs(step) < 1e-17:
            return tb
    raise AssertionError(f"pitch Newton did not converge at phi={phi}, delta={delta}")


def _contact_height(bk):
    z = (bk["points"]["contact"].pos_from(bk["points"]["rear_contact"]) & bk["N"].z)
    tb = bk["q"][1]
    return (sp.lambdify([bk["q"], bk["params"]], z, cse=True),
            sp.lambdify([bk["q"], bk["params"]], z.diff(tb), cse=True))


def test_kane_geometry_is_the_fixtures(kane, dv):
    """Cheap, before the Kane run: every centre of mass and body orientation of the Kane model
    equals the fixture's (its Body positions less the rear contact (x, y, 0), its rotation
    matrices) at random configurations, and the pitch that puts the Kane model's front
    contact on the ground is the engine's dependent coordinate at several leans and steers."""
    p = _values(kane)
    fix_q = sp.symbols("x y psi theta_b theta_f phi delta theta_r", real=True)
    fix_p = [sp.Symbol(prm.name, real=True) for prm in MODEL.params]
    pvals = [prm.default for prm in MODEL.params]
    rng = np.random.default_rng(28)
    names = [v.name for v in MODEL.coordinates]
    for body in MODEL.bodies:
        pos = _position(kane, body.name)
        rot = sp.lambdify([kane["q"], kane["params"]],
                          kane["frames"][body.name].dcm(kane["N"]).T)
        fpos = sp.lambdify([fix_q, fix_p], body.point - sp.Matrix([fix_q[0], fix_q[1], 0]))
        frot = sp.lambdify([fix_q, fix_p], body.rotation)
        for _ in range(5):
            qk = rng.uniform(-1, 1, 4)  # psi, theta_b, phi, delta
            qf = np.zeros(8)
            qf[[0, 1, 4, 7]] = rng.uniform(-1, 1, 4)
            for k, n in enumerate(("psi", "theta_b", "phi", "delta")):
                qf[names.index(n)] = qk[k]
            if body.name == "rear_wheel" or body.name == "front_wheel":
                # the fixture's wheel frames spin by theta_r, theta_f; the Kane model's
                # inertia is written in the non-spinning L and H (the wheels are symmetric)
                qf[names.index("theta_r")] = qf[names.index("theta_f")] = 0.0
            np.testing.assert_allclose(np.ravel(pos(qk, p)), np.ravel(fpos(qf, pvals)),
                                       atol=1e-14)
            np.testing.assert_allclose(rot(qk, p), frot(qf, pvals), atol=1e-14)
    height, dheight = _contact_height(kane)
    assert abs(height([0.0, 0.0, 0.0, 0.0], p)) < 1e-15  # upright: theta_b = 0
    for phi, delta in ((0.1, 0.0), (0.0, 0.3), (-0.2, 0.5), (0.4, -0.7)):
        qf = np.zeros(8)
        qf[names.index("phi")], qf[names.index("delta")] = phi, delta
        engine = derived(dv).on_manifold(qf, np.array(pvals)).real[names.index("theta_b")]
        ours = _pitch(height, dheight, phi, delta, p)
        assert ours == pytest.approx(engine, abs=1e-13)
        assert (abs(ours) > 1e-4) == (delta != 0)  # only a steer pitches the frame


@pytest.fixture(scope="module")
def kane_state_matrix(kane):
    """v -> KanesMethod's state matrix of (phi, delta, phi', delta') about upright rolling
    at forward speed v (theta_r' = v / r_R), in the fixture's signs."""
    km = kane["km"]
    km.kanes_equations(kane["bodies"], kane["loads"])
    args = [kane["q"], kane["u"], kane["params"]]
    full = sp.lambdify(args, [km.mass_matrix_full, km.forcing_full], cse=True)
    # u = (phi', delta', theta_r', psi', theta_b', theta_f'): the velocity constraints V u = 0
    constraint = sp.lambdify([kane["q"], kane["params"]],
                             sp.Matrix(kane["vel"]).jacobian(kane["u"]), cse=True)
    height, dheight = _contact_height(kane)
    p = _values(kane)

    def rates(x, v):
        """(phi', delta', phi'', delta'') at x = (phi, delta, phi', delta')."""
        phi, delta, phid, deltad = x
        q = [0.0, _pitch(height, dheight, phi, delta, p), phi, delta]
        V = np.asarray(constraint(q, p), dtype=complex)
        u_ind = np.array([phid, deltad, v / P["r_R"]], dtype=complex)
        u = np.concatenate([u_ind, np.linalg.solve(V[:, 3:], -V[:, :3] @ u_ind)])
        M, F = (np.asarray(a, dtype=complex) for a in full(q, u, p))
        xd = np.linalg.solve(M, F.ravel())  # (psi', theta_b', phi', delta', u')
        return np.array([xd[2], xd[3], xd[4], xd[5]])

    def matrix(v):
        steady = rates(np.zeros(4), v)
        assert np.abs(steady).max() < 1e-12  # upright straight-ahead rolling is steady
        h = 1e-30
        return np.column_stack([rates(1j * h * e, v).imag / h for e in np.eye(4)])

    return matrix


@pytest.mark.parametrize("v", SPEEDS)
def test_lean_and_steer_match_kanes_method(kane_state_matrix, dv, v):
    """The engine's lean/steer state matrix equals KanesMethod's to 1e-9 of its largest
    entry (lean_steer gives (phi, -delta, ...): D turns it back to the fixture's signs)."""
    D = np.diag([1.0, -1.0, 1.0, -1.0])
    engine, ours = D @ lean_steer(dv, v) @ D, kane_state_matrix(v)
    scale = np.abs(ours).max()
    print(f"v = {v}: max |engine - Kane| = {np.abs(engine - ours).max():.3e}, "
          f"relative {np.abs(engine - ours).max() / scale:.3e}")
    np.testing.assert_allclose(engine, ours, rtol=0, atol=1e-9 * scale)
