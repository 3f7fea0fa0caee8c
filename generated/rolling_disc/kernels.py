# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b10506bdf341da4ac116fed0abe1a5834128d6440cdb2f3e2fd3232d85731c69
# content:  sha256:63b40f6598fcbb4a6dff7f4dc0a49439692ffed1d4652fc7beadc4d77b007907
r"""Thin disc rolling without slipping on a plane: NumPy kernels.

Source: reference robot of issue 18 (checked against sympy.physics.mechanics' KanesMethod).
$R = R_z(\psi)\,R_x(\theta)\,R_y(\phi)$; $(x_c, y_c)$ is the contact point; the disc's axis is its body $y$ axis.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "rolling_disc"
PARAMS = ("m", "r", "g", )
DEFAULTS = np.array([2.0, 0.3, 9.81, ])
COORDINATES = ("x_c", "y_c", "psi", "theta", "phi", )
SPEEDS = ("psi_dot", "theta_dot", "phi_dot", )
INPUTS = ("tau_psi", "tau_theta", "tau_phi", )
FAMILIES = {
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
    "mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "mass matrix M(q)", "ops": 27},
    "bias": {"args": ["q", "qd", "p"], "shape": [5], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 47},
    "input_matrix": {"args": ["q", "p"], "shape": [5, 3], "meaning": "input matrix E(q)", "ops": 0},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 5], "meaning": "constraint matrix A(q)", "ops": 4},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 10},
    "null_space": {"args": ["q", "p"], "shape": [5, 3], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 4},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [3, 3], "meaning": "reduced mass matrix S^T M S", "ops": 17},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 23},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 21},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [8], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 46},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [3], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 41},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 4},
    "gravity": {"args": ["q", "p"], "shape": [5], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 5},
    "reduced_gravity": {"args": ["q", "p"], "shape": [3], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 5},
    "observables": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["contact_x", "contact_y", "centre_x", "centre_y"], "blocks": {"centre": {"offset": 2, "shape": [2]}, "contact": {"offset": 0, "shape": [2]}}, "ops": 8},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, psi, theta, _, = _q
    m, r, _, = _p
    _tmp0 = math.cos(psi)
    _tmp1 = math.sin(theta)
    _tmp2 = m*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = _tmp0*_tmp3
    _tmp5 = math.sin(psi)
    _tmp6 = _tmp2*math.cos(theta)
    _tmp7 = _tmp5*_tmp6
    _tmp8 = _tmp3*_tmp5
    _tmp9 = -_tmp0*_tmp6
    _tmp10 = r**2
    _tmp11 = _tmp10*m
    _tmp12 = (1/2)*_tmp11
    _tmp13 = _tmp1*_tmp12
    _out = [[m, 0, _tmp4, _tmp7, 0, ], [0, m, _tmp8, _tmp9, 0, ], [_tmp4, _tmp8, (7/8)*_tmp10*m - 5/8*_tmp11*math.cos(2*theta), 0, _tmp13, ], [_tmp7, _tmp9, 0, (5/4)*_tmp11, 0, ], [0, 0, _tmp13, 0, _tmp12, ], ]
    return _out


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 5, 5).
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
    _, _, psi, theta, _, = _split(_q)
    m, r, _, = _split(_p)
    # Intermediate terms (14)
    _tmp0 = np.cos(psi)
    _tmp1 = np.sin(theta)
    _tmp2 = m*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = _tmp0*_tmp3
    _tmp5 = np.sin(psi)
    _tmp6 = _tmp2*np.cos(theta)
    _tmp7 = _tmp5*_tmp6
    _tmp8 = _tmp3*_tmp5
    _tmp9 = -_tmp0*_tmp6
    _tmp10 = r**2
    _tmp11 = _tmp10*m
    _tmp12 = (1/2)*_tmp11
    _tmp13 = _tmp1*_tmp12
    # Outputs
    _out = np.zeros(_batch + (5, 5))
    _out[..., 0, 0] = m
    _out[..., 0, 2] = _tmp4
    _out[..., 0, 3] = _tmp7
    _out[..., 1, 1] = m
    _out[..., 1, 2] = _tmp8
    _out[..., 1, 3] = _tmp9
    _out[..., 2, 0] = _tmp4
    _out[..., 2, 1] = _tmp8
    _out[..., 2, 2] = (7/8)*_tmp10*m - 5/8*_tmp11*np.cos(2*theta)
    _out[..., 2, 4] = _tmp13
    _out[..., 3, 0] = _tmp7
    _out[..., 3, 1] = _tmp9
    _out[..., 3, 3] = (5/4)*_tmp11
    _out[..., 4, 2] = _tmp13
    _out[..., 4, 4] = _tmp12
    # Total ops: 27
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, psi, theta, _, = _q
    _, _, psi_dot, theta_dot, phi_dot, = _qd
    m, r, _, = _p
    _tmp0 = psi_dot**2
    _tmp1 = math.sin(psi)
    _tmp2 = math.sin(theta)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = theta_dot**2
    _tmp5 = math.cos(psi)
    _tmp6 = math.cos(theta)
    _tmp7 = m*r
    _tmp8 = _tmp2*_tmp5
    _tmp9 = _tmp6*psi_dot*theta_dot
    _tmp10 = _tmp6*phi_dot
    _tmp11 = 5*psi_dot*math.sin(2*theta)
    _tmp12 = m*r**2
    _out = [_tmp7*(-_tmp0*_tmp3 - _tmp3*_tmp4 + 2*_tmp5*_tmp6*psi_dot*theta_dot), _tmp7*(_tmp0*_tmp8 + 2*_tmp1*_tmp9 + _tmp4*_tmp8), (1/4)*_tmp12*theta_dot*(2*_tmp10 + _tmp11), -1/8*_tmp12*psi_dot*(4*_tmp10 + _tmp11), (1/2)*_tmp12*_tmp9, ]
    return _out


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 5).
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
    _, _, psi, theta, _, = _split(_q)
    _, _, psi_dot, theta_dot, phi_dot, = _split(_qd)
    m, r, _, = _split(_p)
    # Intermediate terms (13)
    _tmp0 = psi_dot**2
    _tmp1 = np.sin(psi)
    _tmp2 = np.sin(theta)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = theta_dot**2
    _tmp5 = np.cos(psi)
    _tmp6 = np.cos(theta)
    _tmp7 = m*r
    _tmp8 = _tmp2*_tmp5
    _tmp9 = _tmp6*psi_dot*theta_dot
    _tmp10 = _tmp6*phi_dot
    _tmp11 = 5*psi_dot*np.sin(2*theta)
    _tmp12 = m*r**2
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = _tmp7*(-_tmp0*_tmp3 - _tmp3*_tmp4 + 2*_tmp5*_tmp6*psi_dot*theta_dot)
    _out[..., 1] = _tmp7*(_tmp0*_tmp8 + 2*_tmp1*_tmp9 + _tmp4*_tmp8)
    _out[..., 2] = (1/4)*_tmp12*theta_dot*(2*_tmp10 + _tmp11)
    _out[..., 3] = -1/8*_tmp12*psi_dot*(4*_tmp10 + _tmp11)
    _out[..., 4] = (1/2)*_tmp12*_tmp9
    # Total ops: 47
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, 0, ], [0, 0, 0, ], [1, 0, 0, ], [0, 1, 0, ], [0, 0, 1, ], ]
    return _out


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 5, 3).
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
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (5, 3))
    _out[..., 2, 0] = 1
    _out[..., 3, 1] = 1
    _out[..., 4, 2] = 1
    # Total ops: 0
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, psi, _, _, = _q
    _, r, _, = _p
    _tmp0 = math.cos(psi)
    _tmp1 = math.sin(psi)
    _out = [[_tmp0, _tmp1, 0, 0, -r, ], [-_tmp1, _tmp0, 0, 0, 0, ], ]
    return _out


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 2, 5).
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
    _, _, psi, _, _, = _split(_q)
    _, r, _, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = np.cos(psi)
    _tmp1 = np.sin(psi)
    # Outputs
    _out = np.zeros(_batch + (2, 5))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = _tmp1
    _out[..., 0, 4] = -r
    _out[..., 1, 0] = -_tmp1
    _out[..., 1, 1] = _tmp0
    # Total ops: 4
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, psi, _, _, = _q
    x_c_dot, y_c_dot, _, _, phi_dot, = _qd
    _, r, _, = _p
    _tmp0 = math.cos(psi)
    _tmp1 = math.sin(psi)
    _out = [_tmp0*x_c_dot + _tmp1*y_c_dot - phi_dot*r, _tmp0*y_c_dot - _tmp1*x_c_dot, ]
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
    _, _, psi, _, _, = _split(_q)
    x_c_dot, y_c_dot, _, _, phi_dot, = _split(_qd)
    _, r, _, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = np.cos(psi)
    _tmp1 = np.sin(psi)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp0*x_c_dot + _tmp1*y_c_dot - phi_dot*r
    _out[..., 1] = _tmp0*y_c_dot - _tmp1*x_c_dot
    # Total ops: 10
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, psi, _, _, = _q
    _, r, _, = _p
    _out = [[0, 0, r*math.cos(psi), ], [0, 0, r*math.sin(psi), ], [1, 0, 0, ], [0, 1, 0, ], [0, 0, 1, ], ]
    return _out


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 5, 3).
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
    _, _, psi, _, _, = _split(_q)
    _, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (5, 3))
    _out[..., 0, 2] = r*np.cos(psi)
    _out[..., 1, 2] = r*np.sin(psi)
    _out[..., 2, 0] = 1
    _out[..., 3, 1] = 1
    _out[..., 4, 2] = 1
    # Total ops: 4
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    m, r, _, = _p
    _tmp0 = r**2
    _tmp1 = _tmp0*m
    _tmp2 = (3/2)*_tmp1
    _tmp3 = _tmp2*math.sin(theta)
    _out = [[(7/8)*_tmp0*m - 5/8*_tmp1*math.cos(2*theta), 0, _tmp3, ], [0, (5/4)*_tmp1, 0, ], [_tmp3, 0, _tmp2, ], ]
    return _out


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 3, 3).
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
    _, _, _, theta, _, = _split(_q)
    m, r, _, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = r**2
    _tmp1 = _tmp0*m
    _tmp2 = (3/2)*_tmp1
    _tmp3 = _tmp2*np.sin(theta)
    # Outputs
    _out = np.zeros(_batch + (3, 3))
    _out[..., 0, 0] = (7/8)*_tmp0*m - 5/8*_tmp1*np.cos(2*theta)
    _out[..., 0, 2] = _tmp3
    _out[..., 1, 1] = (5/4)*_tmp1
    _out[..., 2, 0] = _tmp3
    _out[..., 2, 2] = _tmp2
    # Total ops: 17
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, _, = _p
    _tmp0 = math.cos(theta)
    _tmp1 = _tmp0*phi_dot
    _tmp2 = 5*psi_dot*math.sin(2*theta)
    _tmp3 = m*r**2
    _tmp4 = _tmp3*theta_dot
    _out = [(1/4)*_tmp4*(2*_tmp1 + _tmp2), -1/8*_tmp3*psi_dot*(12*_tmp1 + _tmp2), (5/2)*_tmp0*_tmp4*psi_dot, ]
    return _out


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 3).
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
    _, _, _, theta, _, = _split(_q)
    psi_dot, theta_dot, phi_dot, = _split(_eta)
    m, r, _, = _split(_p)
    # Intermediate terms (5)
    _tmp0 = np.cos(theta)
    _tmp1 = _tmp0*phi_dot
    _tmp2 = 5*psi_dot*np.sin(2*theta)
    _tmp3 = m*r**2
    _tmp4 = _tmp3*theta_dot
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = (1/4)*_tmp4*(2*_tmp1 + _tmp2)
    _out[..., 1] = -1/8*_tmp3*psi_dot*(12*_tmp1 + _tmp2)
    _out[..., 2] = (5/2)*_tmp0*_tmp4*psi_dot
    # Total ops: 23
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, _, = _p
    _out = [(1/16)*m*r**2*(12*phi_dot**2 + 24*phi_dot*psi_dot*math.sin(theta) - psi_dot**2*(5*math.cos(2*theta) - 7) + 10*theta_dot**2), ]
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
    _, _, _, theta, _, = _split(_q)
    psi_dot, theta_dot, phi_dot, = _split(_eta)
    m, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/16)*m*r**2*(12*phi_dot**2 + 24*phi_dot*psi_dot*np.sin(theta) - psi_dot**2*(5*np.cos(2*theta) - 7) + 10*theta_dot**2)
    # Total ops: 21
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, psi, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, g, = _p
    _tmp0 = phi_dot*r
    _tmp1 = r**2
    _tmp2 = 2*theta
    _tmp3 = _tmp1*m
    _tmp4 = math.sin(theta)
    _tmp5 = (3/2)*_tmp3
    _tmp6 = _tmp4*_tmp5
    _tmp7 = math.cos(theta)
    _tmp8 = _tmp7*phi_dot
    _tmp9 = 5*psi_dot*math.sin(_tmp2)
    _tmp10 = _tmp3*theta_dot
    _qdot = [_tmp0*math.cos(psi), _tmp0*math.sin(psi), psi_dot, theta_dot, phi_dot, ]
    _Mr = [[(7/8)*_tmp1*m - 5/8*_tmp3*math.cos(_tmp2), 0, _tmp6, ], [0, (5/4)*_tmp3, 0, ], [_tmp6, 0, _tmp5, ], ]
    _Vr = [(1/4)*_tmp10*(2*_tmp8 + _tmp9), -1/8*_tmp3*psi_dot*(12*_tmp8 + _tmp9) - _tmp4*g*m*r, (5/2)*_tmp10*_tmp7*psi_dot, ]
    _rhs = _sub(_tau, _Vr)
    _a0_0 = _Mr[0][0]
    _a0_1 = _Mr[0][1]
    _a0_2 = _Mr[0][2]
    _b0_0 = _rhs[0]
    _a1_0 = _Mr[1][0]
    _a1_1 = _Mr[1][1]
    _a1_2 = _Mr[1][2]
    _b1_0 = _rhs[1]
    _a2_0 = _Mr[2][0]
    _a2_1 = _Mr[2][1]
    _a2_2 = _Mr[2][2]
    _b2_0 = _rhs[2]
    _s0 = _a1_1*_a2_2 - _a1_2*_a2_1
    _s1 = -_a1_0*_a2_2 + _a1_2*_a2_0
    _s2 = _a1_0*_a2_1 - _a1_1*_a2_0
    _det = _a0_0*_s0 + _a0_1*_s1 + _a0_2*_s2
    _inv = 1/_det
    _etad = [_inv*(_b0_0*_s0 + _b1_0*(-_a0_1*_a2_2 + _a0_2*_a2_1) + _b2_0*(_a0_1*_a1_2 - _a0_2*_a1_1)), _inv*(_b0_0*_s1 + _b1_0*(_a0_0*_a2_2 - _a0_2*_a2_0) + _b2_0*(-_a0_0*_a1_2 + _a0_2*_a1_0)), _inv*(_b0_0*_s2 + _b1_0*(-_a0_0*_a2_1 + _a0_1*_a2_0) + _b2_0*(_a0_0*_a1_1 - _a0_1*_a1_0)), ]
    _out = _qdot + _etad
    return _out


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 8).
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
    _, _, psi, theta, _, = _split(_q)
    psi_dot, theta_dot, phi_dot, = _split(_eta)
    m, r, g, = _split(_p)
    # Intermediate terms (11)
    _tmp0 = phi_dot*r
    _tmp1 = r**2
    _tmp2 = 2*theta
    _tmp3 = _tmp1*m
    _tmp4 = np.sin(theta)
    _tmp5 = (3/2)*_tmp3
    _tmp6 = _tmp4*_tmp5
    _tmp7 = np.cos(theta)
    _tmp8 = _tmp7*phi_dot
    _tmp9 = 5*psi_dot*np.sin(_tmp2)
    _tmp10 = _tmp3*theta_dot
    # Outputs
    _qdot = np.zeros(_batch + (5,))
    _qdot[..., 0] = _tmp0*np.cos(psi)
    _qdot[..., 1] = _tmp0*np.sin(psi)
    _qdot[..., 2] = psi_dot
    _qdot[..., 3] = theta_dot
    _qdot[..., 4] = phi_dot
    _Mr = np.zeros(_batch + (3, 3))
    _Mr[..., 0, 0] = (7/8)*_tmp1*m - 5/8*_tmp3*np.cos(_tmp2)
    _Mr[..., 0, 2] = _tmp6
    _Mr[..., 1, 1] = (5/4)*_tmp3
    _Mr[..., 2, 0] = _tmp6
    _Mr[..., 2, 2] = _tmp5
    _Vr = np.zeros(_batch + (3,))
    _Vr[..., 0] = (1/4)*_tmp10*(2*_tmp8 + _tmp9)
    _Vr[..., 1] = -1/8*_tmp3*psi_dot*(12*_tmp8 + _tmp9) - _tmp4*g*m*r
    _Vr[..., 2] = (5/2)*_tmp10*_tmp7*psi_dot
    _rhs = _tau - _Vr
    # _etad = _Mr^-1 _rhs (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a1_0, _a1_1, _a1_2, _a2_0, _a2_1, _a2_2, = _split(_Mr.reshape(_batch + (9,)))
    _b0_0, _b1_0, _b2_0, = _split(_rhs.reshape(_batch + (3,)))
    _s0 = _a1_1*_a2_2 - _a1_2*_a2_1
    _s1 = -_a1_0*_a2_2 + _a1_2*_a2_0
    _s2 = _a1_0*_a2_1 - _a1_1*_a2_0
    _det = _a0_0*_s0 + _a0_1*_s1 + _a0_2*_s2
    _inv = 1/_det
    _etad = np.zeros(_batch + (3,))
    _etad[..., 0] = _inv*(_b0_0*_s0 + _b1_0*(-_a0_1*_a2_2 + _a0_2*_a2_1) + _b2_0*(_a0_1*_a1_2 - _a0_2*_a1_1))
    _etad[..., 1] = _inv*(_b0_0*_s1 + _b1_0*(_a0_0*_a2_2 - _a0_2*_a2_0) + _b2_0*(-_a0_0*_a1_2 + _a0_2*_a1_0))
    _etad[..., 2] = _inv*(_b0_0*_s2 + _b1_0*(-_a0_0*_a2_1 + _a0_1*_a2_0) + _b2_0*(_a0_0*_a1_1 - _a0_1*_a1_0))
    _out = np.concatenate([_qdot, _etad], axis=-1)
    # Total ops: 46
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, g, = _p
    _tmp0 = r**2
    _tmp1 = 2*theta
    _tmp2 = _tmp0*m
    _tmp3 = math.sin(theta)
    _tmp4 = (3/2)*_tmp2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = math.cos(theta)
    _tmp7 = _tmp6*phi_dot
    _tmp8 = 5*psi_dot*math.sin(_tmp1)
    _tmp9 = _tmp2*theta_dot
    _Mr = [[(7/8)*_tmp0*m - 5/8*_tmp2*math.cos(_tmp1), 0, _tmp5, ], [0, (5/4)*_tmp2, 0, ], [_tmp5, 0, _tmp4, ], ]
    _Vr = [(1/4)*_tmp9*(2*_tmp7 + _tmp8), -1/8*_tmp2*psi_dot*(12*_tmp7 + _tmp8) - _tmp3*g*m*r, (5/2)*_tmp6*_tmp9*psi_dot, ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 3).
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
    _, _, _, theta, _, = _split(_q)
    psi_dot, theta_dot, phi_dot, = _split(_eta)
    m, r, g, = _split(_p)
    # Intermediate terms (10)
    _tmp0 = r**2
    _tmp1 = 2*theta
    _tmp2 = _tmp0*m
    _tmp3 = np.sin(theta)
    _tmp4 = (3/2)*_tmp2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = np.cos(theta)
    _tmp7 = _tmp6*phi_dot
    _tmp8 = 5*psi_dot*np.sin(_tmp1)
    _tmp9 = _tmp2*theta_dot
    # Outputs
    _Mr = np.zeros(_batch + (3, 3))
    _Mr[..., 0, 0] = (7/8)*_tmp0*m - 5/8*_tmp2*np.cos(_tmp1)
    _Mr[..., 0, 2] = _tmp5
    _Mr[..., 1, 1] = (5/4)*_tmp2
    _Mr[..., 2, 0] = _tmp5
    _Mr[..., 2, 2] = _tmp4
    _Vr = np.zeros(_batch + (3,))
    _Vr[..., 0] = (1/4)*_tmp9*(2*_tmp7 + _tmp8)
    _Vr[..., 1] = -1/8*_tmp2*psi_dot*(12*_tmp7 + _tmp8) - _tmp3*g*m*r
    _Vr[..., 2] = (5/2)*_tmp6*_tmp9*psi_dot
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 41
    return _out


def _potential_energy_single(_q, _p):
    """potential_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    m, r, g, = _p
    _out = [g*m*r*math.cos(theta), ]
    return _out


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _potential_energy_single(_q.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, theta, _, = _split(_q)
    m, r, g, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = g*m*r*np.cos(theta)
    # Total ops: 4
    return _out[..., 0]


def _gravity_single(_q, _p):
    """gravity for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    m, r, g, = _p
    _out = [0, 0, 0, -g*m*r*math.sin(theta), 0, ]
    return _out


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _gravity_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, theta, _, = _split(_q)
    m, r, g, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 3] = -g*m*r*np.sin(theta)
    # Total ops: 5
    return _out


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, theta, _, = _q
    m, r, g, = _p
    _out = [0, -g*m*r*math.sin(theta), 0, ]
    return _out


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_gravity_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, theta, _, = _split(_q)
    m, r, g, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 1] = -g*m*r*np.sin(theta)
    # Total ops: 5
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state, arguments as lists of floats (same CSE as below)."""
    x_c, y_c, psi, theta, _, = _q
    _, r, _, = _p
    _tmp0 = r*math.sin(theta)
    _out = [x_c, y_c, _tmp0*math.sin(psi) + x_c, -_tmp0*math.cos(psi) + y_c, ]
    return _out


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _observables_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x_c, y_c, psi, theta, _, = _split(_q)
    _, r, _, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = r*np.sin(theta)
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = x_c
    _out[..., 1] = y_c
    _out[..., 2] = _tmp0*np.sin(psi) + x_c
    _out[..., 3] = -_tmp0*np.cos(psi) + y_c
    # Total ops: 8
    return _out
