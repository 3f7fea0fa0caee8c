# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:891f51e2163f51b7b7e78518c18a39e7c0ffeed0b6d2ebb92bd7d2ca02c276cd
# content:  sha256:e8f0d5e3b2442252f4db961c262622fa710b9317df9fee244045adeabd8ef32b
r"""Differential-drive tractor with one on-axle-hitched passive trailer: NumPy kernels.

Source: worked example of docs/adding-a-robot.md (not a paper model).
Speeds $[v, w]$: forward speed and yaw rate of the tractor; the hitch is the tractor axle centre. The trailer follows $\dot\theta_1 = (v/d_1)\sin(\theta_0 - \theta_1)$.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "tractor_trailer"
PARAMS = ("m0", "J0", "d0", "m1", "J1", "d1", "e1", "L", )
DEFAULTS = np.array([10.0, 0.5, 0.1, 5.0, 0.4, 0.8, 0.4, 0.3, ])
COORDINATES = ("x0", "y0", "theta0", "theta1", )
SPEEDS = ("v", "w", )
INPUTS = ("f", "tau", )
FAMILIES = {
    "lookahead": {"outputs": ["xL", "yL"], "constants": [], "output_entries": ["xL", "yL", "xL_dot", "yL_dot"]},
    "headings": {"outputs": ["theta1", "theta0"], "constants": [], "output_entries": ["theta1", "theta0", "theta1_dot", "theta0_dot"]},
}


def _batch_shape(*arrays):
    """Broadcast shape of the leading (batch) axes; the common case of equal shapes is quick."""
    shapes = [a.shape[:-1] for a in arrays]
    if all(s == shapes[0] for s in shapes):
        return shapes[0]
    return np.broadcast_shapes(*shapes)


def _split(a):
    """The entries of the last axis, each with the batch shape (a 1-D array iterates directly)."""
    return a if a.ndim == 1 else np.moveaxis(a, -1, 0)


def _sign(x):
    return float((x > 0) - (x < 0))


def _add(a, b):
    return [x + y for x, y in zip(a, b)]


def _sub(a, b):
    return [x - y for x, y in zip(a, b)]


def _transpose(a):
    return [list(row) for row in zip(*a)]


def _matvec(a, x):
    """a x for a list-of-rows matrix and a vector, or a matrix (a list of rows)."""
    if x and isinstance(x[0], list):
        return [[sum(r * c for r, c in zip(row, col)) for col in zip(*x)] for row in a]
    return [sum(r * c for r, c in zip(row, x)) for row in a]


KERNELS = {
    "mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "mass matrix M(q)", "ops": 28},
    "bias": {"args": ["q", "qd", "p"], "shape": [4], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 19},
    "input_matrix": {"args": ["q", "p"], "shape": [4, 2], "meaning": "input matrix E(q)", "ops": 2},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 4], "meaning": "constraint matrix A(q)", "ops": 7},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 12},
    "null_space": {"args": ["q", "p"], "shape": [4, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 5},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 24},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 35},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 27},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [6], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 57},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 49},
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "point $L$ ahead of the tractor axle: outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"], "ops": 12},
    "lookahead_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (lookahead)", "ops": 5},
    "lookahead_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (lookahead)", "ops": 13},
    "lookahead_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (lookahead)", "ops": 0},
    "lookahead_det_factors": {"args": ["q", "eta", "p"], "shape": [1], "meaning": "factors of det Phi (lookahead), ordered as the manifest\u0027s singular_set", "ops": 0},
    "lookahead_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [1, 4], "meaning": "Jacobian of the det Phi factors (lookahead) with respect to q", "ops": 0},
    "lookahead_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (lookahead)", "ops": 62},
    "headings_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "trailer and tractor headings: outputs and derivatives below r", "entries": ["theta1", "theta0", "theta1_dot", "theta0_dot"], "ops": 4},
    "headings_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (headings)", "ops": 3},
    "headings_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (headings)", "ops": 15},
    "headings_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (headings)", "ops": 3},
    "headings_det_factors": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "factors of det Phi (headings), ordered as the manifest\u0027s singular_set", "ops": 2},
    "headings_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [2, 4], "meaning": "Jacobian of the det Phi factors (headings) with respect to q", "ops": 3},
    "headings_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (headings)", "ops": 57},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = m0 + m1
    _tmp1 = d0*m0
    _tmp2 = -_tmp1*math.sin(theta0)
    _tmp3 = d1 - e1
    _tmp4 = _tmp3*m1*math.sin(theta1)
    _tmp5 = _tmp1*math.cos(theta0)
    _tmp6 = -_tmp3*m1*math.cos(theta1)
    _out = [[_tmp0, 0, _tmp2, _tmp4, ], [0, _tmp0, _tmp5, _tmp6, ], [_tmp2, _tmp5, J0 + d0**2*m0, 0, ], [_tmp4, _tmp6, 0, J1 + d1**2*m1 - 2*d1*e1*m1 + e1**2*m1, ], ]
    return _out


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 4, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _mass_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, theta0, theta1, = _split(_q)
    m0, J0, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (7)
    _tmp0 = m0 + m1
    _tmp1 = d0*m0
    _tmp2 = -_tmp1*np.sin(theta0)
    _tmp3 = d1 - e1
    _tmp4 = _tmp3*m1*np.sin(theta1)
    _tmp5 = _tmp1*np.cos(theta0)
    _tmp6 = -_tmp3*m1*np.cos(theta1)
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 2] = _tmp2
    _out[..., 0, 3] = _tmp4
    _out[..., 1, 1] = _tmp0
    _out[..., 1, 2] = _tmp5
    _out[..., 1, 3] = _tmp6
    _out[..., 2, 0] = _tmp2
    _out[..., 2, 1] = _tmp5
    _out[..., 2, 2] = J0 + d0**2*m0
    _out[..., 3, 0] = _tmp4
    _out[..., 3, 1] = _tmp6
    _out[..., 3, 3] = J1 + d1**2*m1 - 2*d1*e1*m1 + e1**2*m1
    # Total ops: 28
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _, _, theta0_dot, theta1_dot, = _qd
    m0, _, d0, m1, _, d1, e1, _, = _p
    _tmp0 = d0*m0*theta0_dot**2
    _tmp1 = theta1_dot**2
    _tmp2 = d1 - e1
    _out = [-_tmp0*math.cos(theta0) + _tmp1*_tmp2*m1*math.cos(theta1), -_tmp0*math.sin(theta0) + _tmp1*_tmp2*m1*math.sin(theta1), 0, 0, ]
    return _out


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _qd = np.asarray(qd, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _bias_single(_q.tolist(), _qd.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _qd, _p)
    _, _, theta0, theta1, = _split(_q)
    _, _, theta0_dot, theta1_dot, = _split(_qd)
    m0, _, d0, m1, _, d1, e1, _, = _split(_p)
    # Intermediate terms (3)
    _tmp0 = d0*m0*theta0_dot**2
    _tmp1 = theta1_dot**2
    _tmp2 = d1 - e1
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = -_tmp0*np.cos(theta0) + _tmp1*_tmp2*m1*np.cos(theta1)
    _out[..., 1] = -_tmp0*np.sin(theta0) + _tmp1*_tmp2*m1*np.sin(theta1)
    # Total ops: 19
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, _, = _q
    _out = [[math.cos(theta0), 0, ], [math.sin(theta0), 0, ], [0, 1, ], [0, 0, ], ]
    return _out


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 4, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _input_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, theta0, _, = _split(_q)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (4, 2))
    _out[..., 0, 0] = np.cos(theta0)
    _out[..., 1, 0] = np.sin(theta0)
    _out[..., 2, 1] = 1
    # Total ops: 2
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out = [[-math.sin(theta0), math.cos(theta0), 0, 0, ], [-math.sin(theta1), math.cos(theta1), 0, -d1, ], ]
    return _out


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 2, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, theta0, theta1, = _split(_q)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (2, 4))
    _out[..., 0, 0] = -np.sin(theta0)
    _out[..., 0, 1] = np.cos(theta0)
    _out[..., 1, 0] = -np.sin(theta1)
    _out[..., 1, 1] = np.cos(theta1)
    _out[..., 1, 3] = -d1
    # Total ops: 7
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    x0_dot, y0_dot, _, theta1_dot, = _qd
    _, _, _, _, _, d1, _, _, = _p
    _out = [-x0_dot*math.sin(theta0) + y0_dot*math.cos(theta0), -d1*theta1_dot - x0_dot*math.sin(theta1) + y0_dot*math.cos(theta1), ]
    return _out


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _qd = np.asarray(qd, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _qd, _p)
    _, _, theta0, theta1, = _split(_q)
    x0_dot, y0_dot, _, theta1_dot, = _split(_qd)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -x0_dot*np.sin(theta0) + y0_dot*np.cos(theta0)
    _out[..., 1] = -d1*theta1_dot - x0_dot*np.sin(theta1) + y0_dot*np.cos(theta1)
    # Total ops: 12
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out = [[math.cos(theta0), 0, ], [math.sin(theta0), 0, ], [0, 1, ], [math.sin(theta0 - theta1)/d1, 0, ], ]
    return _out


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 4, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _null_space_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, theta0, theta1, = _split(_q)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (4, 2))
    _out[..., 0, 0] = np.cos(theta0)
    _out[..., 1, 0] = np.sin(theta0)
    _out[..., 2, 1] = 1
    _out[..., 3, 0] = np.sin(theta0 - theta1)/d1
    # Total ops: 5
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = (1/2)*m1
    _tmp1 = 1/d1**2
    _tmp2 = J1*_tmp1
    _tmp3 = _tmp1*e1**2
    _out = [[_tmp0*_tmp3 + _tmp0 + (1/2)*_tmp2 + m0 + (1/2)*(-_tmp2 - _tmp3*m1 + m1)*math.cos(2*theta0 - 2*theta1), 0, ], [0, J0 + d0**2*m0, ], ]
    return _out


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_mass_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, theta0, theta1, = _split(_q)
    m0, J0, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = (1/2)*m1
    _tmp1 = 1/d1**2
    _tmp2 = J1*_tmp1
    _tmp3 = _tmp1*e1**2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp0*_tmp3 + _tmp0 + (1/2)*_tmp2 + m0 + (1/2)*(-_tmp2 - _tmp3*m1 + m1)*np.cos(2*theta0 - 2*theta1)
    _out[..., 1, 1] = J0 + d0**2*m0
    # Total ops: 24
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, _, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = d0*m0
    _tmp1 = 1/d1**2
    _tmp2 = J1*_tmp1 + _tmp1*e1**2*m1 - m1
    _tmp3 = v*w
    _out = [-_tmp0*w**2 + (1/2)*_tmp2*_tmp3*math.sin(2*theta0 - 2*theta1) + (1/4)*v**2*(-_tmp2*math.cos(theta0 - theta1) + _tmp2*math.cos(3*theta0 - 3*theta1))/d1, _tmp0*_tmp3, ]
    return _out


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    m0, _, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = d0*m0
    _tmp1 = 1/d1**2
    _tmp2 = J1*_tmp1 + _tmp1*e1**2*m1 - m1
    _tmp3 = v*w
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*w**2 + (1/2)*_tmp2*_tmp3*np.sin(2*theta0 - 2*theta1) + (1/4)*v**2*(-_tmp2*np.cos(theta0 - theta1) + _tmp2*np.cos(3*theta0 - 3*theta1))/d1
    _out[..., 1] = _tmp0*_tmp3
    # Total ops: 35
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1/d1**2
    _tmp1 = J1*_tmp0 + _tmp0*e1**2*m1
    _out = [(1/4)*v**2*(_tmp1 + 2*m0 + m1 + (-_tmp1 + m1)*math.cos(2*theta0 - 2*theta1)) + (1/2)*w**2*(J0 + d0**2*m0), ]
    return _out


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _kinetic_energy_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    m0, J0, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = 1/d1**2
    _tmp1 = J1*_tmp0 + _tmp0*e1**2*m1
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/4)*v**2*(_tmp1 + 2*m0 + m1 + (-_tmp1 + m1)*np.cos(2*theta0 - 2*theta1)) + (1/2)*w**2*(J0 + d0**2*m0)
    # Total ops: 27
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1/d1
    _tmp1 = theta0 - theta1
    _tmp2 = (1/2)*m1
    _tmp3 = 1/d1**2
    _tmp4 = J1*_tmp3
    _tmp5 = _tmp3*e1**2
    _tmp6 = 2*theta0 - 2*theta1
    _tmp7 = _tmp4 + _tmp5*m1 - m1
    _tmp8 = -_tmp7
    _tmp9 = d0*m0
    _tmp10 = v*w
    _qdot = [v*math.cos(theta0), v*math.sin(theta0), w, _tmp0*v*math.sin(_tmp1), ]
    _Mr = [[_tmp2*_tmp5 + _tmp2 + (1/2)*_tmp4 + (1/2)*_tmp8*math.cos(_tmp6) + m0, 0, ], [0, J0 + d0**2*m0, ], ]
    _Vr = [(1/4)*_tmp0*v**2*(_tmp7*math.cos(3*theta0 - 3*theta1) + _tmp8*math.cos(_tmp1)) + (1/2)*_tmp10*_tmp7*math.sin(_tmp6) - _tmp9*w**2, _tmp10*_tmp9, ]
    _rhs = _sub(_tau, _Vr)
    _a0_0 = _Mr[0][0]
    _a0_1 = _Mr[0][1]
    _b0_0 = _rhs[0]
    _a1_0 = _Mr[1][0]
    _a1_1 = _Mr[1][1]
    _b1_0 = _rhs[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _etad = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _out = _qdot + _etad
    return _out


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _tau = np.asarray(tau, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _tau.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _tau, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    m0, J0, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (11)
    _tmp0 = 1/d1
    _tmp1 = theta0 - theta1
    _tmp2 = (1/2)*m1
    _tmp3 = 1/d1**2
    _tmp4 = J1*_tmp3
    _tmp5 = _tmp3*e1**2
    _tmp6 = 2*theta0 - 2*theta1
    _tmp7 = _tmp4 + _tmp5*m1 - m1
    _tmp8 = -_tmp7
    _tmp9 = d0*m0
    _tmp10 = v*w
    # Outputs
    _qdot = np.zeros(_batch + (4,))
    _qdot[..., 0] = v*np.cos(theta0)
    _qdot[..., 1] = v*np.sin(theta0)
    _qdot[..., 2] = w
    _qdot[..., 3] = _tmp0*v*np.sin(_tmp1)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp2*_tmp5 + _tmp2 + (1/2)*_tmp4 + (1/2)*_tmp8*np.cos(_tmp6) + m0
    _Mr[..., 1, 1] = J0 + d0**2*m0
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = (1/4)*_tmp0*v**2*(_tmp7*np.cos(3*theta0 - 3*theta1) + _tmp8*np.cos(_tmp1)) + (1/2)*_tmp10*_tmp7*np.sin(_tmp6) - _tmp9*w**2
    _Vr[..., 1] = _tmp10*_tmp9
    _rhs = _tau - _Vr
    # _etad = _Mr^-1 _rhs (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Mr.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_rhs.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _etad = np.zeros(_batch + (2,))
    _etad[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _etad[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _out = np.concatenate([_qdot, _etad], axis=-1)
    # Total ops: 57
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = (1/2)*m1
    _tmp1 = 1/d1**2
    _tmp2 = J1*_tmp1
    _tmp3 = _tmp1*e1**2
    _tmp4 = 2*theta0 - 2*theta1
    _tmp5 = _tmp2 + _tmp3*m1 - m1
    _tmp6 = -_tmp5
    _tmp7 = d0*m0
    _tmp8 = v*w
    _Mr = [[_tmp0*_tmp3 + _tmp0 + (1/2)*_tmp2 + (1/2)*_tmp6*math.cos(_tmp4) + m0, 0, ], [0, J0 + d0**2*m0, ], ]
    _Vr = [(1/2)*_tmp5*_tmp8*math.sin(_tmp4) - _tmp7*w**2 + (1/4)*v**2*(_tmp5*math.cos(3*theta0 - 3*theta1) + _tmp6*math.cos(theta0 - theta1))/d1, _tmp7*_tmp8, ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _u = np.asarray(u, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _u.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _u, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    m0, J0, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (9)
    _tmp0 = (1/2)*m1
    _tmp1 = 1/d1**2
    _tmp2 = J1*_tmp1
    _tmp3 = _tmp1*e1**2
    _tmp4 = 2*theta0 - 2*theta1
    _tmp5 = _tmp2 + _tmp3*m1 - m1
    _tmp6 = -_tmp5
    _tmp7 = d0*m0
    _tmp8 = v*w
    # Outputs
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp0*_tmp3 + _tmp0 + (1/2)*_tmp2 + (1/2)*_tmp6*np.cos(_tmp4) + m0
    _Mr[..., 1, 1] = J0 + d0**2*m0
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = (1/2)*_tmp5*_tmp8*np.sin(_tmp4) - _tmp7*w**2 + (1/4)*v**2*(_tmp5*np.cos(3*theta0 - 3*theta1) + _tmp6*np.cos(theta0 - theta1))/d1
    _Vr[..., 1] = _tmp7*_tmp8
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 49
    return _out


def _lookahead_output_single(_q, _eta, _p):
    """lookahead_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta0, _, = _q
    v, w, = _eta
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = math.cos(theta0)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(theta0)
    _tmp3 = L*_tmp2
    _out = [_tmp1 + x0, _tmp3 + y0, _tmp0*v - _tmp3*w, _tmp1*w + _tmp2*v, ]
    return _out


def lookahead_output(q, eta, p):
    r"""Point $L$ ahead of the tractor axle: outputs and derivatives below r.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x0, y0, theta0, _, = _split(_q)
    v, w, = _split(_eta)
    _, _, _, _, _, _, _, L, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = np.cos(theta0)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(theta0)
    _tmp3 = L*_tmp2
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = _tmp1 + x0
    _out[..., 1] = _tmp3 + y0
    _out[..., 2] = _tmp0*v - _tmp3*w
    _out[..., 3] = _tmp1*w + _tmp2*v
    # Total ops: 12
    return _out


def _lookahead_decoupling_single(_q, _eta, _p):
    """lookahead_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, _, = _q
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = math.cos(theta0)
    _tmp1 = math.sin(theta0)
    _out = [[_tmp0, -L*_tmp1, ], [_tmp1, L*_tmp0, ], ]
    return _out


def lookahead_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (lookahead).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, _, = _split(_q)
    _, _, _, _, _, _, _, L, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = np.cos(theta0)
    _tmp1 = np.sin(theta0)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = -L*_tmp1
    _out[..., 1, 0] = _tmp1
    _out[..., 1, 1] = L*_tmp0
    # Total ops: 5
    return _out


def _lookahead_drift_single(_q, _eta, _p):
    """lookahead_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, _, = _q
    v, w, = _eta
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = math.sin(theta0)
    _tmp1 = math.cos(theta0)
    _tmp2 = L*w**2
    _out = [-_tmp0*v*w - _tmp1*_tmp2, -_tmp0*_tmp2 + _tmp1*v*w, ]
    return _out


def lookahead_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (lookahead).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, _, = _split(_q)
    v, w, = _split(_eta)
    _, _, _, _, _, _, _, L, = _split(_p)
    # Intermediate terms (3)
    _tmp0 = np.sin(theta0)
    _tmp1 = np.cos(theta0)
    _tmp2 = L*w**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*v*w - _tmp1*_tmp2
    _out[..., 1] = -_tmp0*_tmp2 + _tmp1*v*w
    # Total ops: 13
    return _out


def _lookahead_det_decoupling_single(_q, _eta, _p):
    """lookahead_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, L, = _p
    _out = [L, ]
    return _out


def lookahead_det_decoupling(q, eta, p):
    r"""Det Phi (lookahead).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, _, _, _, L, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = L
    # Total ops: 0
    return _out[..., 0]


def _lookahead_det_factors_single(_q, _eta, _p):
    """lookahead_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, L, = _p
    _out = [L, ]
    return _out


def lookahead_det_factors(q, eta, p):
    r"""Factors of det Phi (lookahead), ordered as the manifest's singular_set.

    Returns shape (..., 1).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, _, _, _, L, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = L
    # Total ops: 0
    return _out


def _lookahead_det_factors_D_q_single(_q, _eta, _p):
    """lookahead_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, 0, 0, ], ]
    return _out


def lookahead_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (lookahead) with respect to q.

    Returns shape (..., 1, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1, 4))
    # Total ops: 0
    return _out


def _lookahead_linearizing_torque_single(_q, _eta, _v, _p):
    """lookahead_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, L, = _p
    _tmp0 = math.cos(theta0)
    _tmp1 = math.sin(theta0)
    _tmp2 = L*_tmp1
    _tmp3 = L*_tmp0
    _tmp4 = v*w
    _tmp5 = w**2
    _tmp6 = (1/2)*m1
    _tmp7 = 1/d1**2
    _tmp8 = J1*_tmp7
    _tmp9 = _tmp7*e1**2
    _tmp10 = 2*theta0 - 2*theta1
    _tmp11 = _tmp8 + _tmp9*m1 - m1
    _tmp12 = -_tmp11
    _tmp13 = d0*m0
    _Phi = [[_tmp0, -_tmp2, ], [_tmp1, _tmp3, ], ]
    _drift = [-_tmp1*_tmp4 - _tmp3*_tmp5, _tmp0*v*w - _tmp2*_tmp5, ]
    _Mr = [[(1/2)*_tmp12*math.cos(_tmp10) + _tmp6*_tmp9 + _tmp6 + (1/2)*_tmp8 + m0, 0, ], [0, J0 + d0**2*m0, ], ]
    _Vr = [(1/2)*_tmp11*_tmp4*math.sin(_tmp10) - _tmp13*_tmp5 + (1/4)*v**2*(_tmp11*math.cos(3*theta0 - 3*theta1) + _tmp12*math.cos(theta0 - theta1))/d1, _tmp13*_tmp4, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def lookahead_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    m0, J0, d0, m1, J1, d1, e1, L, = _split(_p)
    # Intermediate terms (14)
    _tmp0 = np.cos(theta0)
    _tmp1 = np.sin(theta0)
    _tmp2 = L*_tmp1
    _tmp3 = L*_tmp0
    _tmp4 = v*w
    _tmp5 = w**2
    _tmp6 = (1/2)*m1
    _tmp7 = 1/d1**2
    _tmp8 = J1*_tmp7
    _tmp9 = _tmp7*e1**2
    _tmp10 = 2*theta0 - 2*theta1
    _tmp11 = _tmp8 + _tmp9*m1 - m1
    _tmp12 = -_tmp11
    _tmp13 = d0*m0
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp0
    _Phi[..., 0, 1] = -_tmp2
    _Phi[..., 1, 0] = _tmp1
    _Phi[..., 1, 1] = _tmp3
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = -_tmp1*_tmp4 - _tmp3*_tmp5
    _drift[..., 1] = _tmp0*v*w - _tmp2*_tmp5
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = (1/2)*_tmp12*np.cos(_tmp10) + _tmp6*_tmp9 + _tmp6 + (1/2)*_tmp8 + m0
    _Mr[..., 1, 1] = J0 + d0**2*m0
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = (1/2)*_tmp11*_tmp4*np.sin(_tmp10) - _tmp13*_tmp5 + (1/4)*v**2*(_tmp11*np.cos(3*theta0 - 3*theta1) + _tmp12*np.cos(theta0 - theta1))/d1
    _Vr[..., 1] = _tmp13*_tmp4
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 62
    return _out


def _headings_output_single(_q, _eta, _p):
    """headings_output for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _out = [theta1, theta0, v*math.sin(theta0 - theta1)/d1, w, ]
    return _out


def headings_output(q, eta, p):
    r"""Trailer and tractor headings: outputs and derivatives below r.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = theta1
    _out[..., 1] = theta0
    _out[..., 2] = v*np.sin(theta0 - theta1)/d1
    _out[..., 3] = w
    # Total ops: 4
    return _out


def _headings_decoupling_single(_q, _eta, _p):
    """headings_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out = [[math.sin(theta0 - theta1)/d1, 0, ], [0, 1, ], ]
    return _out


def headings_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (headings).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = np.sin(theta0 - theta1)/d1
    _out[..., 1, 1] = 1
    # Total ops: 3
    return _out


def _headings_drift_single(_q, _eta, _p):
    """headings_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _out = [v*w*math.cos(theta0 - theta1)/d1 - 1/2*v**2*math.sin(2*theta0 - 2*theta1)/d1**2, 0, ]
    return _out


def headings_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (headings).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = v*w*np.cos(theta0 - theta1)/d1 - 1/2*v**2*np.sin(2*theta0 - 2*theta1)/d1**2
    # Total ops: 15
    return _out


def _headings_det_decoupling_single(_q, _eta, _p):
    """headings_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out = [math.sin(theta0 - theta1)/d1, ]
    return _out


def headings_det_decoupling(q, eta, p):
    r"""Det Phi (headings).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = np.sin(theta0 - theta1)/d1
    # Total ops: 3
    return _out[..., 0]


def _headings_det_factors_single(_q, _eta, _p):
    """headings_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out = [math.sin(theta0 - theta1), d1, ]
    return _out


def headings_det_factors(q, eta, p):
    r"""Factors of det Phi (headings), ordered as the manifest's singular_set.

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    _, _, _, _, _, d1, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = np.sin(theta0 - theta1)
    _out[..., 1] = d1
    # Total ops: 2
    return _out


def _headings_det_factors_D_q_single(_q, _eta, _p):
    """headings_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    _tmp0 = math.cos(theta0 - theta1)
    _out = [[0, 0, _tmp0, -_tmp0, ], [0, 0, 0, 0, ], ]
    return _out


def headings_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (headings) with respect to q.

    Returns shape (..., 2, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta0, theta1, = _split(_q)
    # Intermediate terms (1)
    _tmp0 = np.cos(theta0 - theta1)
    # Outputs
    _out = np.zeros(_batch + (2, 4))
    _out[..., 0, 2] = _tmp0
    _out[..., 0, 3] = -_tmp0
    # Total ops: 3
    return _out


def _headings_linearizing_torque_single(_q, _eta, _v, _p):
    """headings_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1/d1
    _tmp1 = theta0 - theta1
    _tmp2 = math.cos(_tmp1)
    _tmp3 = v*w
    _tmp4 = 1/d1**2
    _tmp5 = v**2
    _tmp6 = 2*theta0 - 2*theta1
    _tmp7 = (1/2)*math.sin(_tmp6)
    _tmp8 = (1/2)*m1
    _tmp9 = J1*_tmp4
    _tmp10 = _tmp4*e1**2
    _tmp11 = _tmp10*m1 + _tmp9 - m1
    _tmp12 = -_tmp11
    _tmp13 = d0*m0
    _Phi = [[_tmp0*math.sin(_tmp1), 0, ], [0, 1, ], ]
    _drift = [_tmp0*_tmp2*_tmp3 - _tmp4*_tmp5*_tmp7, 0, ]
    _Mr = [[_tmp10*_tmp8 + (1/2)*_tmp12*math.cos(_tmp6) + _tmp8 + (1/2)*_tmp9 + m0, 0, ], [0, J0 + d0**2*m0, ], ]
    _Vr = [(1/4)*_tmp0*_tmp5*(_tmp11*math.cos(3*theta0 - 3*theta1) + _tmp12*_tmp2) + _tmp11*_tmp3*_tmp7 - _tmp13*w**2, _tmp13*_tmp3, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def headings_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (headings).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _headings_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _p)
    _, _, theta0, theta1, = _split(_q)
    v, w, = _split(_eta)
    m0, J0, d0, m1, J1, d1, e1, _, = _split(_p)
    # Intermediate terms (14)
    _tmp0 = 1/d1
    _tmp1 = theta0 - theta1
    _tmp2 = np.cos(_tmp1)
    _tmp3 = v*w
    _tmp4 = 1/d1**2
    _tmp5 = v**2
    _tmp6 = 2*theta0 - 2*theta1
    _tmp7 = (1/2)*np.sin(_tmp6)
    _tmp8 = (1/2)*m1
    _tmp9 = J1*_tmp4
    _tmp10 = _tmp4*e1**2
    _tmp11 = _tmp10*m1 + _tmp9 - m1
    _tmp12 = -_tmp11
    _tmp13 = d0*m0
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp0*np.sin(_tmp1)
    _Phi[..., 1, 1] = 1
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp0*_tmp2*_tmp3 - _tmp4*_tmp5*_tmp7
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp10*_tmp8 + (1/2)*_tmp12*np.cos(_tmp6) + _tmp8 + (1/2)*_tmp9 + m0
    _Mr[..., 1, 1] = J0 + d0**2*m0
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = (1/4)*_tmp0*_tmp5*(_tmp11*np.cos(3*theta0 - 3*theta1) + _tmp12*_tmp2) + _tmp11*_tmp3*_tmp7 - _tmp13*w**2
    _Vr[..., 1] = _tmp13*_tmp3
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 57
    return _out
