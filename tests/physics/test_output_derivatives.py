"""Decoupling matrices and drift terms of every wmr output family against finite
differences of the output kernels, and the look-ahead point and S(q) against paper 000.

For outputs Y = (y1', y2) (or (xL', yL') for the look-ahead point), the highest derivatives
below the inputs: [y1'', y2'] = drift + Phi u with u = eta' (eq. 18-21), so

    Phi = dY/d eta,    drift = (dY/dq) S(q) eta,

taken here by central differences of the ``<fam>_output`` kernel (itself checked against
plain geometry in tests/numeric/test_wmr_kernels_vs_geometry.py) along the paper's S (eq. 6),
not from the derivation's own differentiation.
"""

from __future__ import annotations

import numpy as np
import pytest

from runtime.package import kernels as kernel_loader

K = kernel_loader.load("wmr")
P = np.asarray(K.DEFAULTS, dtype=float)
PN = dict(zip(K.PARAMS, P, strict=True))
C_GAIN = PN["r"] / (2 * PN["b"])
H = 1e-6  # difference step: error ~ H^2 |Y'''| + eps |Y| / H, measured <= 1.3e-10
TOL = 2.6e-10  # 2x the measured difference-quotient error (Phi entries are >= 0.02)


def paper_S(q):
    """eq. (6), c b = r / 2."""
    phi = C_GAIN * (q[2] - q[3])
    cb = PN["r"] / 2
    return np.array([[cb * np.cos(phi)] * 2, [cb * np.sin(phi)] * 2, [1.0, 0.0], [0.0, 1.0]])


def _constants(fam, rng):
    if fam == "lookahead":
        return None
    c = np.r_[rng.uniform(-1, 1, 2), rng.uniform(0.5, 2.0)] if fam.startswith("circle") \
        else np.r_[rng.choice([-1.0, 1.0]) * rng.uniform(0.3, 1.0), rng.uniform(-1, 1, 2)]
    if fam.endswith("modified"):
        c = np.r_[c, rng.uniform(0.1, 1.0), rng.choice([-1.0, 1.0])]
    return c


def _call(kernel, q, eta, c):
    return np.asarray(kernel(q, eta, P) if c is None else kernel(q, eta, c, P), dtype=float)


def _Y(fam, q, eta, c):
    out = _call(getattr(K, f"{fam}_output"), q, eta, c)
    entries = K.FAMILIES[fam]["output_entries"]
    names = ("xL_dot", "yL_dot") if fam == "lookahead" else ("y1_dot", "y2")
    return np.array([out[entries.index(n)] for n in names])


@pytest.mark.parametrize("fam", ["lookahead", "circle", "line", "circle_modified",
                                 "line_modified"])
def test_decoupling_and_drift_are_the_derivatives_of_the_outputs(fam):
    rng = np.random.default_rng([20241215, len(fam)])
    for _ in range(20):
        q = np.r_[rng.uniform(-2, 2, 2), rng.uniform(-10, 10, 2)]
        eta = rng.uniform(-10, 10, 2)
        c = _constants(fam, rng)
        Phi_fd = np.column_stack([(_Y(fam, q, eta + H * e, c) - _Y(fam, q, eta - H * e, c))
                                  / (2 * H) for e in np.eye(2)])
        qd = paper_S(q) @ eta
        drift_fd = (_Y(fam, q + H * qd, eta, c) - _Y(fam, q - H * qd, eta, c)) / (2 * H)
        Phi = _call(getattr(K, f"{fam}_decoupling"), q, eta, c)
        drift = _call(getattr(K, f"{fam}_drift"), q, eta, c)
        scale = max(1.0, np.abs(drift_fd).max())
        np.testing.assert_allclose(Phi, Phi_fd, rtol=0, atol=TOL, err_msg=fam)
        np.testing.assert_allclose(drift, drift_fd, rtol=0, atol=TOL * scale, err_msg=fam)


def test_lookahead_point_and_null_space_are_the_papers():
    """eq. (15)-(16): (xL, yL) = (x0 + L cos phi, y0 + L sin phi); eq. (6): S(q)."""
    rng = np.random.default_rng(20241216)
    for _ in range(20):
        q = np.r_[rng.uniform(-2, 2, 2), rng.uniform(-10, 10, 2)]
        eta = rng.uniform(-10, 10, 2)
        phi = C_GAIN * (q[2] - q[3])
        out = K.lookahead_output(q, eta, P)
        np.testing.assert_allclose(out[:2], [q[0] + PN["L"] * np.cos(phi),
                                             q[1] + PN["L"] * np.sin(phi)], rtol=0, atol=1e-14)
        np.testing.assert_allclose(K.null_space(q, P), paper_S(q), rtol=0, atol=1e-15)
