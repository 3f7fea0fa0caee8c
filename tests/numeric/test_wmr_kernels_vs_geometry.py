"""The wmr output kernels the path-following runtime uses, against plain geometry.

Independent of the derivation: y1 is a distance computed with ``math.hypot``, y2 the forward
speed c b (eta1 + eta2), det Phi from the closed forms of paper 000 eq. 22, 27, 28 and the
modified output (eq. 29), typed in here (and only here) as the independent reference for the
generated ``<fam>_det_factors`` kernels the singularity monitor uses.
"""

import math

import numpy as np
import pytest

from runtime.package import kernels as kernel_loader
from runtime.singularity import DetFactors, solve_rows

K = kernel_loader.load("wmr")
P = np.array(K.DEFAULTS, dtype=float)
PN = dict(zip(K.PARAMS, P, strict=True))
C_GAIN = PN["r"] / (2 * PN["b"])


def _states(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        q = np.r_[rng.uniform(-3, 3, 2), rng.uniform(-20, 20, 2)]
        eta = rng.uniform(-15, 15, 2)
        yield q, eta, rng


def _lookahead(q):
    phi = C_GAIN * (q[2] - q[3])
    return q[0] + PN["L"] * math.cos(phi), q[1] + PN["L"] * math.sin(phi), phi


@pytest.mark.parametrize("fam", ["circle", "circle_modified"])
def test_circle_output_is_the_lookahead_distance(fam):
    for q, eta, rng in _states(25, 1):
        c = np.r_[rng.uniform(-1, 1, 2), rng.uniform(0.5, 2.0)]
        if fam.endswith("modified"):
            c = np.r_[c, rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])]
        xl, yl, _ = _lookahead(q)
        y = K.__dict__[f"{fam}_output"](q, eta, c, P)
        expected = math.hypot(xl - c[0], yl - c[1]) - c[2]
        assert y[0] == pytest.approx(expected, abs=1e-12), "y1 (eq. 14) wrong"


@pytest.mark.parametrize("fam", ["line", "line_modified"])
def test_line_output_is_the_signed_lookahead_distance(fam):
    for q, eta, rng in _states(25, 2):
        c = rng.uniform(-1, 1, 3)
        if fam.endswith("modified"):
            c = np.r_[c, rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])]
        xl, yl, _ = _lookahead(q)
        y = K.__dict__[f"{fam}_output"](q, eta, c, P)
        expected = (c[0] * xl + c[1] * yl + c[2]) / math.hypot(c[0], c[1])
        assert y[0] == pytest.approx(expected, abs=1e-12)


def test_speed_outputs():
    cb = C_GAIN * PN["b"]
    for q, eta, rng in _states(10, 3):
        c = np.r_[0.0, 0.0, 1.0]
        assert K.circle_output(q, eta, c, P)[1] == pytest.approx(cb * (eta[0] + eta[1]), rel=1e-13)
        a1, a2 = rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])
        cm = np.r_[c, a1, a2]
        expected = a1 * cb * (eta[0] + eta[1]) + a2 * (1 - a1) * cb * (eta[0] - eta[1])
        assert K.circle_modified_output(q, eta, cm, P)[1] == pytest.approx(expected, rel=1e-13,
                                                                         abs=1e-15)


def _geometric_det(fam, q, c):
    """det Phi and the heading term (beta, or L a1 beta - b a2 (1 - a1) alpha) by hand."""
    L, r, b = PN["L"], PN["r"], PN["b"]
    x0, y0 = float(q[0]), float(q[1])
    phi = C_GAIN * (float(q[2]) - float(q[3]))
    cp, sp = math.cos(phi), math.sin(phi)
    if fam.startswith("circle"):
        xf, yf = float(c[0]), float(c[1])
        xl, yl = x0 + L * cp - xf, y0 + L * sp - yf
        scale = math.hypot(xl, yl)  # d_k
        alpha = xl * cp + yl * sp
        beta = (y0 - yf) * cp - (x0 - xf) * sp
        size = math.hypot(x0 - xf, y0 - yf)
    else:
        A, B = float(c[0]), float(c[1])
        scale = size = math.hypot(A, B)
        alpha = A * cp + B * sp
        beta = B * cp - A * sp
    if fam.endswith("modified"):
        a1, a2 = float(c[3]), float(c[4])
        term = L * a1 * beta - b * a2 * (1.0 - a1) * alpha
        return r * r / (2 * b * scale) * term, term, None
    return L * r * r / (2 * b * scale) * beta, beta, abs(beta) / size


def _constants(fam, rng):
    c = np.r_[rng.uniform(-1, 1, 2), rng.uniform(0.5, 2.0)] if fam.startswith("circle") \
        else rng.uniform(-1, 1, 3)
    if fam.endswith("modified"):
        c = np.r_[c, rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])]
    return c


@pytest.mark.parametrize("fam", ["circle", "line", "circle_modified", "line_modified"])
def test_det_kernel_matches_the_closed_form(fam):
    for q, eta, rng in _states(40, 4):
        c = _constants(fam, rng)
        det = float(K.__dict__[f"{fam}_det_decoupling"](q, eta, c, P))
        assert _geometric_det(fam, q, c)[0] == pytest.approx(det, rel=1e-9, abs=1e-15)
        Phi = K.__dict__[f"{fam}_decoupling"](q, eta, c, P)
        assert np.linalg.det(Phi) == pytest.approx(det, rel=1e-9, abs=1e-15)


@pytest.mark.parametrize("fam", ["circle", "line", "circle_modified", "line_modified"])
def test_det_factor_kernel_has_the_heading_term_as_its_state_factor(fam):
    fac = DetFactors(K, fam, P)
    kinds = [f.kind for f in fac.factors]
    assert kinds.count("state") == 1
    i = kinds.index("state")
    assert ("parameter" in kinds) == (not fam.endswith("modified"))  # L = 0, eq. (23)-(24)
    turn = np.array([0.0, 0.0, 0.5 / C_GAIN, -0.5 / C_GAIN])
    for q, eta, rng in _states(40, 6):
        c = _constants(fam, rng)
        vals = fac.values(q, eta, c)
        assert vals.shape == (len(fac.factors),)
        _, term, old_norm = _geometric_det(fam, q, c)
        # the state factor is the heading term up to sign
        assert abs(vals[i]) == pytest.approx(abs(term), rel=1e-9, abs=1e-12)
        norm = fac.normalised(q, eta, c, turn, vals)
        assert 0.0 <= norm[i] <= 1.0
        if old_norm is not None:  # standard outputs: beta over |P_0 - P_f| or |(A, B)|
            assert norm[i] == pytest.approx(old_norm, rel=1e-6, abs=1e-9)
        for f, v, n in zip(fac.factors, vals, norm, strict=True):
            if f.kind == "never":
                assert v > 0 and n == math.inf
            elif f.kind == "parameter":
                assert n == pytest.approx(1.0)  # default parameters


def test_normalised_state_factor_is_zero_on_the_singular_set():
    fac = DetFactors(K, "circle", P)
    turn = np.array([0.0, 0.0, 0.5 / C_GAIN, -0.5 / C_GAIN])
    phi = math.pi / 2  # at (0, -2) heading +y points at the centre: beta = 0
    q = np.array([0.0, -2.0, phi / (2 * C_GAIN), -phi / (2 * C_GAIN)])
    norm = fac.normalised(q, np.ones(2), np.array([0.0, 0.0, 1.0]), turn)
    assert fac.state_min(norm) < 1e-12
    assert fac.factors[fac.vanished(norm)].kind == "state"
    p0 = P.copy()
    p0[list(K.PARAMS).index("L")] = 0.0
    fac0 = DetFactors(K, "circle", p0)
    q[2] += 0.3  # heading no longer normal: only L vanishes
    norm = fac0.normalised(q, np.ones(2), np.zeros(3), turn)
    assert fac0.factors[fac0.vanished(norm)].expr == "L"


def test_det_vanishes_when_heading_is_normal_to_the_circle():
    # eq. (27): heading pointing at the centre -> beta = 0 -> det Phi = 0
    c = np.array([0.0, 0.0, 1.0])
    phi = math.pi / 2  # at (0, -2) heading +y points at the centre
    q = np.array([0.0, -2.0, phi / (2 * C_GAIN), -phi / (2 * C_GAIN)])
    det = float(K.circle_det_decoupling(q, np.array([1.0, 1.0]), c, P))
    assert abs(det) < 1e-15
    Phi = K.circle_decoupling(q, np.array([1.0, 1.0]), c, P).reshape(1, 4)
    cond = solve_rows(Phi, np.zeros((1, 2)))[2][0]
    assert cond == math.inf or cond > 1e12


def test_solve_rows_matches_numpy():
    rng = np.random.default_rng(5)
    A = rng.normal(size=(50, 2, 2))
    rhs = rng.normal(size=(50, 2))
    u, det, cond = solve_rows(A.reshape(50, 4), rhs)
    np.testing.assert_allclose(cond, np.linalg.cond(A), rtol=1e-9)
    np.testing.assert_allclose(det, np.linalg.det(A), rtol=1e-12)
    for i in range(50):
        np.testing.assert_allclose(A[i] @ u[i], rhs[i], rtol=0,
                                   atol=1e-14 * np.linalg.cond(A[i]))
    u, det, cond = solve_rows(np.zeros((1, 4)), np.ones((1, 2)))
    assert det[0] == 0.0 and np.all(u == 0.0) and cond[0] == math.inf


def test_solve_rows_of_a_diverged_states_infinite_phi_is_zero_without_a_warning():
    # a diverged run's stop event solves the Phi of its last state: entries of inf give
    # inf - inf in det Phi, which is not finite (u = 0, cond = inf), not a RuntimeWarning
    u, det, cond = solve_rows(np.array([[-np.inf, -np.inf, 0.04, 0.04], [1e200, 0, 0, 1e200]]),
                              np.ones((2, 2)))
    assert not np.isfinite(det).any() and np.all(u == 0.0) and np.all(cond == math.inf)
