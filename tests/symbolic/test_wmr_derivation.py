"""The wmr derivation as a specification: identities that hold exactly (paper 000 eq. 2-28)."""

import sympy as sp

from derive.models.wmr import A, B, L, b, d, m_c, phi, r, x0, xf, y0, yf


def family(dv, name):
    return next(fa for fa in dv.families if fa.family.name == name)


def test_null_space_is_the_papers(wmr_derivation):
    """eq. (6): S = [[c b cos phi, c b cos phi], [c b sin phi, c b sin phi], [1, 0], [0, 1]]
    with c b = r / 2 (A S = 0 itself is enforced by derive())."""
    cb = r / 2
    expected = sp.Matrix([[cb * sp.cos(phi)] * 2, [cb * sp.sin(phi)] * 2, [1, 0], [0, 1]])
    assert (wmr_derivation.S - expected).applyfunc(sp.simplify) == sp.zeros(4, 2)


def test_null_space_has_full_rank(wmr_derivation):
    assert sp.simplify(wmr_derivation.gram_det) != 0
    assert sp.simplify(wmr_derivation.gram_det - (r**2 + 2) / 2) == 0


def test_constraint_matrix_is_the_papers(wmr_derivation):
    # eq. (4): A = [[-sin phi, cos phi, 0, 0], [-cos phi, -sin phi, c b, c b]], c b = r/2
    expected = sp.Matrix([[-sp.sin(phi), sp.cos(phi), 0, 0],
                          [-sp.cos(phi), -sp.sin(phi), r / 2, r / 2]])
    assert (wmr_derivation.A - expected).applyfunc(sp.simplify) == sp.zeros(2, 4)


def test_mass_matrix_is_the_hessian_of_the_bodies_kinetic_energy(wmr_derivation):
    """M(q) = d^2 T / dq' dq' with T written out by hand for Sarkar et al.'s platform: the
    platform's centre of mass d ahead of the axle, its yaw inertia, two wheels b to either
    side with spin and diameter inertia; phi' = c (theta_r' - theta_l'), c = r / (2 b)."""
    from derive.models.wmr import I_c, I_m, I_w, m_w, th_l, th_r

    xd, yd, trd, tld = sp.symbols("xd yd trd tld", real=True)
    c = r / (2 * b)
    ph = c * (th_r - th_l)
    w = c * (trd - tld)
    vc = (xd - d * w * sp.sin(ph), yd + d * w * sp.cos(ph))       # platform centre of mass
    vr = (xd + b * w * sp.cos(ph), yd + b * w * sp.sin(ph))       # right wheel centre
    vl = (xd - b * w * sp.cos(ph), yd - b * w * sp.sin(ph))       # left wheel centre
    sq = lambda v: v[0] ** 2 + v[1] ** 2  # noqa: E731
    T = (m_c * sq(vc) + I_c * w**2 + m_w * (sq(vr) + sq(vl))
         + I_w * (trd**2 + tld**2) + 2 * I_m * w**2) / 2
    M_hand = sp.hessian(T, (xd, yd, trd, tld))
    M = wmr_derivation.M.applyfunc(wmr_derivation.model.expand_abbreviations)
    assert (M - M_hand).applyfunc(sp.simplify) == sp.zeros(4, 4)


def test_reduced_dynamics_match_the_christoffel_route(wmr_derivation):
    """Second formulation: S^T M S and S^T (M S' eta + V) from the full M and V."""
    from derive.mechanics.reduced import null_space_rate

    dv, mdl = wmr_derivation, wmr_derivation.model
    full = lambda e: mdl.expand_abbreviations(e)  # noqa: E731
    S = dv.S.applyfunc(full)
    M = dv.M.applyfunc(full)
    qdot = S * mdl.eta
    V = dv.V.applyfunc(full).subs(dict(zip(mdl.qd, qdot, strict=True)), simultaneous=True)
    Sdot = null_space_rate(mdl, dv.S).applyfunc(full)
    assert (S.T * M * S - dv.M_red.applyfunc(full)).applyfunc(sp.simplify) == sp.zeros(2, 2)
    V_red = S.T * (M * Sdot * mdl.eta + V)
    assert (V_red - dv.V_red.applyfunc(full)).applyfunc(sp.simplify) == sp.zeros(2, 1)


def test_reduced_inertia_coupling_vanishes_with_the_com_offset(wmr_derivation):
    """Velocity terms come only from d != 0 (Sarkar et al.): V' = 0 when d = 0."""
    assert wmr_derivation.V_red.subs(d, 0).applyfunc(sp.simplify) == sp.zeros(2, 1)
    assert wmr_derivation.V_red.has(m_c)


def test_inputs_act_directly_on_the_speeds(wmr_derivation):
    assert wmr_derivation.E_red == sp.eye(2)


def test_circle_det_phi_is_the_papers_up_to_a_nonzero_factor(wmr_derivation):
    """eq. (22): det Phi ~ (y0 - yf) cos phi - (x0 - xf) sin phi."""
    fa = family(wmr_derivation, "circle")
    paper = (y0 - yf) * sp.cos(phi) - (x0 - xf) * sp.sin(phi)
    factor = sp.simplify(fa.det / paper)
    dk = sp.sqrt((x0 + L * sp.cos(phi) - xf) ** 2 + (y0 + L * sp.sin(phi) - yf) ** 2)
    # the factor is L r^2 / (2 b d_k): nonzero for L, r, b > 0 away from the centre (d_k > 0)
    assert sp.simplify(factor - L * r**2 / (2 * b * dk)) == 0


def test_line_det_phi_is_the_papers_up_to_a_nonzero_factor(wmr_derivation):
    """eq. (28): det Phi ~ B cos phi - A sin phi."""
    fa = family(wmr_derivation, "line")
    factor = sp.simplify(fa.det / (B * sp.cos(phi) - A * sp.sin(phi)))
    assert sp.simplify(factor - L * r**2 / (2 * b * sp.sqrt(A**2 + B**2))) == 0


def test_axle_centre_output_is_singular_everywhere(wmr_derivation):
    """eq. (23)-(24): with L = 0 det Phi vanishes identically."""
    for name in ("circle", "line", "lookahead"):
        fa = family(wmr_derivation, name)
        assert sp.simplify(fa.det.subs(L, 0)) == 0
        assert dict(fa.special_cases)  # reported in the analysis
        assert all(sp.simplify(v) == 0 for v in dict(fa.special_cases).values())


def test_singular_sets_are_reported_readably(wmr_derivation):
    fa = family(wmr_derivation, "circle")
    kinds = {f.kind: f for f in fa.factors}
    assert kinds["parameter"].condition == "L = 0"
    state = kinds["state"].factor
    paper = (y0 - yf) * sp.cos(phi) - (x0 - xf) * sp.sin(phi)
    assert sp.simplify(state - paper) == 0 or sp.simplify(state + paper) == 0


def test_relative_degrees_and_zero_dynamics(wmr_derivation):
    """Distance output r = 2, speed output r = 1; zero dynamics of dimension 6 - 3 = 3 with
    eta* = 0, i.e. q' = 0 (eq. 37-38: Lagrange stable, not asymptotically)."""
    for name in ("circle", "line", "circle_modified", "line_modified"):
        fa = family(wmr_derivation, name)
        assert fa.relative_degrees == (2, 1)
        assert fa.zero_dynamics["dimension"] == 3
    zd = family(wmr_derivation, "circle").zero_dynamics
    assert zd["eta"] == sp.zeros(2, 1) and zd["qdot"] == sp.zeros(4, 1)


def test_modified_output_reduces_to_forward_speed_when_aligned(wmr_derivation):
    plain, modified = family(wmr_derivation, "circle"), family(wmr_derivation, "circle_modified")
    a1, a2 = modified.constants[-2:]
    assert sp.simplify(modified.decoupling.subs(a1, 1) - plain.decoupling) == sp.zeros(2, 2)
