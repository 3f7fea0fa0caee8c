"""The wmr output kernels the path-following runtime uses, against plain geometry.

Independent of the derivation: y1 is a distance computed with ``math.hypot``, y2 the forward
speed c b (eta1 + eta2), det Phi the product of the factors in ``runtime.singularity``
(paper 000 eq. 22, 27, 28 and the modified output, eq. 29).
"""

import math

import numpy as np
import pytest

from runtime import kernels as kernel_loader
from runtime.singularity import cond2, det_factors, solve2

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
        assert K.circle_output(q, eta, c, P)[1] == pytest.approx(cb * (eta[0] + eta[1]))
        a1, a2 = rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])
        cm = np.r_[c, a1, a2]
        expected = a1 * cb * (eta[0] + eta[1]) + a2 * (1 - a1) * cb * (eta[0] - eta[1])
        assert K.circle_modified_output(q, eta, cm, P)[1] == pytest.approx(expected)


@pytest.mark.parametrize("fam", ["circle", "line", "circle_modified", "line_modified"])
def test_det_factors_multiply_to_the_det_kernel(fam):
    for q, eta, rng in _states(40, 4):
        if fam.startswith("circle"):
            c = np.r_[rng.uniform(-1, 1, 2), rng.uniform(0.5, 2.0)]
        else:
            c = rng.uniform(-1, 1, 3)
        if fam.endswith("modified"):
            c = np.r_[c, rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])]
        factors = det_factors(fam, q, c, PN)
        det = float(K.__dict__[f"{fam}_det_decoupling"](q, eta, c, P))
        assert math.prod(factors.values()) == pytest.approx(det, rel=1e-9, abs=1e-15)
        Phi = K.__dict__[f"{fam}_decoupling"](q, eta, c, P)
        assert np.linalg.det(Phi) == pytest.approx(det, rel=1e-9, abs=1e-15)


def test_det_vanishes_when_heading_is_normal_to_the_circle():
    # eq. (27): heading pointing at the centre -> beta = 0 -> det Phi = 0
    c = np.array([0.0, 0.0, 1.0])
    phi = math.pi / 2  # at (0, -2) heading +y points at the centre
    q = np.array([0.0, -2.0, phi / (2 * C_GAIN), -phi / (2 * C_GAIN)])
    det = float(K.circle_det_decoupling(q, np.array([1.0, 1.0]), c, P))
    assert abs(det) < 1e-15
    assert cond2(K.circle_decoupling(q, np.array([1.0, 1.0]), c, P)) == math.inf or \
        cond2(K.circle_decoupling(q, np.array([1.0, 1.0]), c, P)) > 1e12


def test_cond2_and_solve2_match_numpy():
    rng = np.random.default_rng(5)
    for _ in range(50):
        A = rng.normal(size=(2, 2))
        rhs = rng.normal(size=2)
        assert cond2(A) == pytest.approx(np.linalg.cond(A), rel=1e-9)
        u, det = solve2(A, rhs)
        assert det == pytest.approx(np.linalg.det(A))
        np.testing.assert_allclose(A @ u, rhs, atol=1e-9)
    u, det = solve2(np.zeros((2, 2)), np.ones(2))
    assert det == 0.0 and np.all(u == 0.0)
