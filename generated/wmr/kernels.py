# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:10b0d815a6f1a03707f7f7502004edcb8338572fd3ded591c97e2c165b2a01c2
# content:  sha256:1ac571317ff0de903569c2c9ce7559b7885bd151081af96b40bd61263dc19085
"""Differential-drive platform (Sarkar-Yun-Kumar), paper 000: NumPy kernels.

Source: paper 000 (dynamic path following with a temporary path generator), eq. (1)-(31).
Wheels ordered [right, left]; b is half the wheel track, c = r/(2b).
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "wmr"
PARAMS = ("m_c", "m_w", "I_c", "I_w", "I_m", "d", "b", "r", "L", )
DEFAULTS = np.array([9.6, 0.5, 0.08, 0.0016, 0.0008, 0.05, 0.3, 0.08, 0.2, ])
COORDINATES = ("x0", "y0", "theta_r", "theta_l", )
SPEEDS = ("theta_r_dot", "theta_l_dot", )
INPUTS = ("tau_r", "tau_l", )
FAMILIES = {
    "lookahead": {"outputs": ["xL", "yL"], "constants": [], "output_entries": ["xL", "yL", "xL_dot", "yL_dot"]},
    "circle": {"outputs": ["y1", "y2"], "constants": ["xf", "yf", "R"], "output_entries": ["y1", "y2", "y1_dot"]},
    "line": {"outputs": ["y1", "y2"], "constants": ["A", "B", "C"], "output_entries": ["y1", "y2", "y1_dot"]},
    "circle_modified": {"outputs": ["y1", "y2"], "constants": ["xf", "yf", "R", "a1", "a2"], "output_entries": ["y1", "y2", "y1_dot"]},
    "line_modified": {"outputs": ["y1", "y2"], "constants": ["A", "B", "C", "a1", "a2"], "output_entries": ["y1", "y2", "y1_dot"]},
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
    "mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "mass matrix M(q)", "ops": 36},
    "bias": {"args": ["q", "qd", "p"], "shape": [4], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 17},
    "input_matrix": {"args": ["q", "p"], "shape": [4, 2], "meaning": "input matrix E(q)", "ops": 0},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 4], "meaning": "constraint matrix A(q)", "ops": 5},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 13},
    "null_space": {"args": ["q", "p"], "shape": [4, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 5},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 25},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 12},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 38},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [6], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 47},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 36},
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "look-ahead point (xL, yL): outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"], "ops": 19},
    "lookahead_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (lookahead)", "ops": 16},
    "lookahead_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (lookahead)", "ops": 24},
    "lookahead_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (lookahead)", "ops": 5},
    "lookahead_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (lookahead), ordered as the manifest\u0027s singular_set", "ops": 0},
    "lookahead_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 4], "meaning": "Jacobian of the det Phi factors (lookahead) with respect to q", "ops": 0},
    "lookahead_tracking_terms": {"args": ["q", "eta", "p"], "shape": [25], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (lookahead)", "entries": ["xL", "yL", "xL_dot", "yL_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l"], "ops": 50},
    "lookahead_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (lookahead)", "ops": 72},
    "circle_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 88},
    "circle_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle)", "ops": 54},
    "circle_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle)", "ops": 510},
    "circle_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle)", "ops": 45},
    "circle_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (circle), ordered as the manifest\u0027s singular_set", "ops": 36},
    "circle_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (circle) with respect to q", "ops": 40},
    "circle_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [34], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "factor5", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l", "dfactor5_dx0", "dfactor5_dy0", "dfactor5_dtheta_r", "dfactor5_dtheta_l"], "ops": 643},
    "circle_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle)", "ops": 572},
    "line_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a straight line and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 41},
    "line_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line)", "ops": 24},
    "line_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line)", "ops": 48},
    "line_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line)", "ops": 17},
    "line_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (line), ordered as the manifest\u0027s singular_set", "ops": 8},
    "line_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (line) with respect to q", "ops": 9},
    "line_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [34], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "factor5", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l", "dfactor5_dx0", "dfactor5_dy0", "dfactor5_dtheta_r", "dfactor5_dtheta_l"], "ops": 102},
    "line_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line)", "ops": 99},
    "circle_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 95},
    "circle_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle_modified)", "ops": 61},
    "circle_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle_modified)", "ops": 510},
    "circle_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle_modified)", "ops": 68},
    "circle_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (circle_modified), ordered as the manifest\u0027s singular_set", "ops": 62},
    "circle_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (circle_modified) with respect to q", "ops": 84},
    "circle_modified_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [29], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle_modified)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l"], "ops": 721},
    "circle_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle_modified)", "ops": 579},
    "line_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a line and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 48},
    "line_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line_modified)", "ops": 31},
    "line_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line_modified)", "ops": 48},
    "line_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line_modified)", "ops": 36},
    "line_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (line_modified), ordered as the manifest\u0027s singular_set", "ops": 29},
    "line_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (line_modified) with respect to q", "ops": 29},
    "line_modified_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [29], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line_modified)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l"], "ops": 152},
    "line_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line_modified)", "ops": 106},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 2*m_w
    _tmp1 = _tmp0 + m_c
    _tmp2 = (1/2)*d*m_c*r/b
    _tmp3 = _tmp2*math.sin(phi)
    _tmp4 = -_tmp3
    _tmp5 = _tmp2*math.cos(phi)
    _tmp6 = -_tmp5
    _tmp7 = r**2
    _tmp8 = (1/2)*_tmp7
    _tmp9 = 1/b**2
    _tmp10 = I_c*_tmp9
    _tmp11 = (1/4)*_tmp7
    _tmp12 = I_m*_tmp9
    _tmp13 = _tmp9*d**2*m_c
    _tmp14 = I_w + _tmp10*_tmp11 + _tmp11*_tmp13 + _tmp12*_tmp8 + _tmp8*m_w
    _tmp15 = -_tmp11*(_tmp0 + _tmp10 + 2*_tmp12 + _tmp13)
    _out = [[_tmp1, 0, _tmp4, _tmp3, ], [0, _tmp1, _tmp5, _tmp6, ], [_tmp4, _tmp5, _tmp14, _tmp15, ], [_tmp3, _tmp6, _tmp15, _tmp14, ], ]
    return _out


def mass_matrix(q, p):
    """Mass matrix M(q).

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
    _, _, theta_r, theta_l, = _split(_q)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = 2*m_w
    _tmp1 = _tmp0 + m_c
    _tmp2 = (1/2)*d*m_c*r/b
    _tmp3 = _tmp2*np.sin(phi)
    _tmp4 = -_tmp3
    _tmp5 = _tmp2*np.cos(phi)
    _tmp6 = -_tmp5
    _tmp7 = r**2
    _tmp8 = (1/2)*_tmp7
    _tmp9 = 1/b**2
    _tmp10 = I_c*_tmp9
    _tmp11 = (1/4)*_tmp7
    _tmp12 = I_m*_tmp9
    _tmp13 = _tmp9*d**2*m_c
    _tmp14 = I_w + _tmp10*_tmp11 + _tmp11*_tmp13 + _tmp12*_tmp8 + _tmp8*m_w
    _tmp15 = -_tmp11*(_tmp0 + _tmp10 + 2*_tmp12 + _tmp13)
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp1
    _out[..., 0, 2] = _tmp4
    _out[..., 0, 3] = _tmp3
    _out[..., 1, 1] = _tmp1
    _out[..., 1, 2] = _tmp5
    _out[..., 1, 3] = _tmp6
    _out[..., 2, 0] = _tmp4
    _out[..., 2, 1] = _tmp5
    _out[..., 2, 2] = _tmp14
    _out[..., 2, 3] = _tmp15
    _out[..., 3, 0] = _tmp3
    _out[..., 3, 1] = _tmp6
    _out[..., 3, 2] = _tmp15
    _out[..., 3, 3] = _tmp14
    # Total ops: 36
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, theta_r_dot, theta_l_dot, = _qd
    m_c, _, _, _, _, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/4)*d*m_c*r**2*(-theta_l_dot**2 + 2*theta_l_dot*theta_r_dot - theta_r_dot**2)/b**2
    _out = [_tmp0*math.cos(phi), _tmp0*math.sin(phi), 0, 0, ]
    return _out


def bias(q, qd, p):
    """Velocity terms V(q, q') (Christoffel form).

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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, theta_r_dot, theta_l_dot, = _split(_qd)
    m_c, _, _, _, _, d, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (1)
    _tmp0 = (1/4)*d*m_c*r**2*(-theta_l_dot**2 + 2*theta_l_dot*theta_r_dot - theta_r_dot**2)/b**2
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = _tmp0*np.cos(phi)
    _out[..., 1] = _tmp0*np.sin(phi)
    # Total ops: 17
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, ], [0, 0, ], [1, 0, ], [0, 1, ], ]
    return _out


def input_matrix(q, p):
    """Input matrix E(q).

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
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (4, 2))
    _out[..., 2, 0] = 1
    _out[..., 3, 1] = 1
    # Total ops: 0
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = -math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r
    _out = [[_tmp0, _tmp1, 0, 0, ], [-_tmp1, _tmp0, _tmp2, _tmp2, ], ]
    return _out


def constraint_matrix(q, p):
    """Constraint matrix A(q).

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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = -np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    # Outputs
    _out = np.zeros(_batch + (2, 4))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = _tmp1
    _out[..., 1, 0] = -_tmp1
    _out[..., 1, 1] = _tmp0
    _out[..., 1, 2] = _tmp2
    _out[..., 1, 3] = _tmp2
    # Total ops: 5
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _qd
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r
    _out = [-_tmp0*x0_dot + _tmp1*y0_dot, -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*theta_l_dot + _tmp2*theta_r_dot, ]
    return _out


def constraint_residual(q, qd, p):
    """Constraint residual A(q) q'.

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
    _, _, theta_r, theta_l, = _split(_q)
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _split(_qd)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*x0_dot + _tmp1*y0_dot
    _out[..., 1] = -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*theta_l_dot + _tmp2*theta_r_dot
    # Total ops: 13
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _out = [[_tmp1, _tmp1, ], [_tmp2, _tmp2, ], [1, 0, ], [0, 1, ], ]
    return _out


def null_space(q, p):
    """Null-space basis S(q), q' = S eta.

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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (4, 2))
    _out[..., 0, 0] = _tmp1
    _out[..., 0, 1] = _tmp1
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    _out[..., 2, 0] = 1
    _out[..., 3, 1] = 1
    # Total ops: 5
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    _out = [[_tmp7, _tmp8, ], [_tmp8, _tmp7, ], ]
    return _out


def reduced_mass_matrix(q, p):
    """Reduced mass matrix S^T M S.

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
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Intermediate terms (9)
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp7
    _out[..., 0, 1] = _tmp8
    _out[..., 1, 0] = _tmp8
    _out[..., 1, 1] = _tmp7
    # Total ops: 25
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, _, _, _, _, d, b, r, _, = _p
    _tmp0 = theta_l_dot - theta_r_dot
    _tmp1 = (1/4)*d*m_c*r**3/b**2
    _out = [-_tmp0*_tmp1*theta_l_dot, _tmp0*_tmp1*theta_r_dot, ]
    return _out


def reduced_bias(q, eta, p):
    """Reduced velocity terms S^T M S' eta + S^T V.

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
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, _, _, _, _, d, b, r, _, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = theta_l_dot - theta_r_dot
    _tmp1 = (1/4)*d*m_c*r**3/b**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*_tmp1*theta_l_dot
    _out[..., 1] = _tmp0*_tmp1*theta_r_dot
    # Total ops: 12
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = 1/b**2
    _tmp2 = I_c*_tmp1
    _tmp3 = 2*I_m*_tmp1
    _tmp4 = _tmp1*d**2
    _tmp5 = _tmp0*m_c
    _tmp6 = (1/2)*I_w + (1/8)*_tmp0*_tmp2 + (1/8)*_tmp0*_tmp3 + (1/2)*_tmp0*m_w + (1/8)*_tmp4*_tmp5 + (1/8)*_tmp5
    _out = [(1/4)*_tmp0*theta_l_dot*theta_r_dot*(-_tmp2 - _tmp3 - _tmp4*m_c + m_c) + _tmp6*theta_l_dot**2 + _tmp6*theta_r_dot**2, ]
    return _out


def kinetic_energy(q, eta, p):
    """Kinetic energy 1/2 eta^T S^T M S eta.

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
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Intermediate terms (7)
    _tmp0 = r**2
    _tmp1 = 1/b**2
    _tmp2 = I_c*_tmp1
    _tmp3 = 2*I_m*_tmp1
    _tmp4 = _tmp1*d**2
    _tmp5 = _tmp0*m_c
    _tmp6 = (1/2)*I_w + (1/8)*_tmp0*_tmp2 + (1/8)*_tmp0*_tmp3 + (1/2)*_tmp0*m_w + (1/8)*_tmp4*_tmp5 + (1/8)*_tmp5
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/4)*_tmp0*theta_l_dot*theta_r_dot*(-_tmp2 - _tmp3 - _tmp4*m_c + m_c) + _tmp6*theta_l_dot**2 + _tmp6*theta_r_dot**2
    # Total ops: 38
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _tmp3 = r**2
    _tmp4 = (1/4)*_tmp3
    _tmp5 = _tmp4*m_c
    _tmp6 = 1/b**2
    _tmp7 = I_c*_tmp6
    _tmp8 = I_m*_tmp6
    _tmp9 = _tmp6*d**2
    _tmp10 = I_w + (1/2)*_tmp3*_tmp8 + _tmp3*m_w + _tmp4*_tmp7 + _tmp5*_tmp9 + _tmp5
    _tmp11 = _tmp4*(-_tmp7 - 2*_tmp8 - _tmp9*m_c + m_c)
    _tmp12 = theta_l_dot - theta_r_dot
    _tmp13 = (1/4)*_tmp6*d*m_c*r**3
    _qdot = [_tmp1*theta_l_dot + _tmp1*theta_r_dot, _tmp2*theta_l_dot + _tmp2*theta_r_dot, theta_r_dot, theta_l_dot, ]
    _Mr = [[_tmp10, _tmp11, ], [_tmp11, _tmp10, ], ]
    _Vr = [-_tmp12*_tmp13*theta_l_dot, _tmp12*_tmp13*theta_r_dot, ]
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
    """[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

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
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (14)
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = r**2
    _tmp4 = (1/4)*_tmp3
    _tmp5 = _tmp4*m_c
    _tmp6 = 1/b**2
    _tmp7 = I_c*_tmp6
    _tmp8 = I_m*_tmp6
    _tmp9 = _tmp6*d**2
    _tmp10 = I_w + (1/2)*_tmp3*_tmp8 + _tmp3*m_w + _tmp4*_tmp7 + _tmp5*_tmp9 + _tmp5
    _tmp11 = _tmp4*(-_tmp7 - 2*_tmp8 - _tmp9*m_c + m_c)
    _tmp12 = theta_l_dot - theta_r_dot
    _tmp13 = (1/4)*_tmp6*d*m_c*r**3
    # Outputs
    _qdot = np.zeros(_batch + (4,))
    _qdot[..., 0] = _tmp1*theta_l_dot + _tmp1*theta_r_dot
    _qdot[..., 1] = _tmp2*theta_l_dot + _tmp2*theta_r_dot
    _qdot[..., 2] = theta_r_dot
    _qdot[..., 3] = theta_l_dot
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp10
    _Mr[..., 0, 1] = _tmp11
    _Mr[..., 1, 0] = _tmp11
    _Mr[..., 1, 1] = _tmp10
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp12*_tmp13*theta_l_dot
    _Vr[..., 1] = _tmp12*_tmp13*theta_r_dot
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
    # Total ops: 47
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp10 = (1/4)*_tmp3*d*m_c*r**3
    _Mr = [[_tmp7, _tmp8, ], [_tmp8, _tmp7, ], ]
    _Vr = [-_tmp10*_tmp9*theta_l_dot, _tmp10*_tmp9*theta_r_dot, ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    """Tau = S^T M S u + V' (paper 000 eq. 12).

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
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Intermediate terms (11)
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp10 = (1/4)*_tmp3*d*m_c*r**3
    # Outputs
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp7
    _Mr[..., 0, 1] = _tmp8
    _Mr[..., 1, 0] = _tmp8
    _Mr[..., 1, 1] = _tmp7
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp10*_tmp9*theta_l_dot
    _Vr[..., 1] = _tmp10*_tmp9*theta_r_dot
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 36
    return _out


def _lookahead_output_single(_q, _eta, _p):
    """lookahead_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = theta_l_dot - theta_r_dot
    _tmp7 = _tmp4/b
    _out = [_tmp1 + x0, _tmp3 + y0, _tmp0*_tmp5 + _tmp3*_tmp6*_tmp7, -_tmp1*_tmp6*_tmp7 + _tmp2*_tmp5, ]
    return _out


def lookahead_output(q, eta, p):
    """Look-ahead point (xL, yL): outputs and derivatives below r.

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
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = theta_l_dot - theta_r_dot
    _tmp7 = _tmp4/b
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = _tmp1 + x0
    _out[..., 1] = _tmp3 + y0
    _out[..., 2] = _tmp0*_tmp5 + _tmp3*_tmp6*_tmp7
    _out[..., 3] = -_tmp1*_tmp6*_tmp7 + _tmp2*_tmp5
    # Total ops: 19
    return _out


def _lookahead_decoupling_single(_q, _eta, _p):
    """lookahead_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = L/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp0*_tmp2
    _tmp7 = _tmp4*_tmp6
    _out = [[(1/2)*_tmp0*r - _tmp5, _tmp5 + _tmp6, ], [_tmp3 + _tmp7, (1/2)*_tmp1*r - _tmp7, ], ]
    return _out


def lookahead_decoupling(q, eta, p):
    """Decoupling matrix Phi (lookahead).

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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = L/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp0*_tmp2
    _tmp7 = _tmp4*_tmp6
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = (1/2)*_tmp0*r - _tmp5
    _out[..., 0, 1] = _tmp5 + _tmp6
    _out[..., 1, 0] = _tmp3 + _tmp7
    _out[..., 1, 1] = (1/2)*_tmp1*r - _tmp7
    # Total ops: 16
    return _out


def _lookahead_drift_single(_q, _eta, _p):
    """lookahead_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = (1/4)*r**2
    _tmp5 = _tmp4/b
    _tmp6 = math.cos(phi)
    _tmp7 = L*_tmp4*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    _out = [_tmp2*_tmp3*_tmp5 + _tmp6*_tmp7, -_tmp2*_tmp5*_tmp6 + _tmp3*_tmp7, ]
    return _out


def lookahead_drift(q, eta, p):
    """Drift of y^(r) = drift + Phi u (lookahead).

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
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = (1/4)*r**2
    _tmp5 = _tmp4/b
    _tmp6 = np.cos(phi)
    _tmp7 = L*_tmp4*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp2*_tmp3*_tmp5 + _tmp6*_tmp7
    _out[..., 1] = -_tmp2*_tmp5*_tmp6 + _tmp3*_tmp7
    # Total ops: 24
    return _out


def _lookahead_det_decoupling_single(_q, _eta, _p):
    """lookahead_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, L, = _p
    _out = [-1/2*L*r**2/b, ]
    return _out


def lookahead_det_decoupling(q, eta, p):
    """Det Phi (lookahead).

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
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -1/2*L*r**2/b
    # Total ops: 5
    return _out[..., 0]


def _lookahead_det_factors_single(_q, _eta, _p):
    """lookahead_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, L, = _p
    _out = [L, r, b, ]
    return _out


def lookahead_det_factors(q, eta, p):
    """Factors of det Phi (lookahead), ordered as the manifest's singular_set.

    Returns shape (..., 3).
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
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = L
    _out[..., 1] = r
    _out[..., 2] = b
    # Total ops: 0
    return _out


def _lookahead_det_factors_D_q_single(_q, _eta, _p):
    """lookahead_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return _out


def lookahead_det_factors_D_q(q, eta, p):
    """Jacobian of the det Phi factors (lookahead) with respect to q.

    Returns shape (..., 3, 4).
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
    _out = np.zeros(_batch + (3, 4))
    # Total ops: 0
    return _out


def _lookahead_tracking_terms_single(_q, _eta, _p):
    """lookahead_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = theta_l_dot + theta_r_dot
    _tmp5 = (1/2)*r
    _tmp6 = _tmp0*_tmp5
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp8 = 1/b
    _tmp9 = _tmp5*_tmp8
    _tmp10 = _tmp3*_tmp9
    _tmp11 = _tmp2*_tmp5
    _tmp12 = _tmp1*_tmp9
    _tmp13 = theta_l_dot**2
    _tmp14 = theta_r_dot**2
    _tmp15 = _tmp13 - _tmp14
    _tmp16 = (1/4)*r**2
    _tmp17 = _tmp16*_tmp8
    _tmp18 = _tmp16*(-_tmp13 - _tmp14 + 2*theta_l_dot*theta_r_dot)/b**2
    _out = [_tmp1 + x0, _tmp3 + y0, _tmp10*_tmp7 + _tmp4*_tmp6, _tmp11*_tmp4 - _tmp12*_tmp7, (1/2)*_tmp0*r - _tmp10, _tmp10 + _tmp6, _tmp11 + _tmp12, -_tmp12 + (1/2)*_tmp2*r, _tmp1*_tmp18 + _tmp15*_tmp17*_tmp2, -_tmp0*_tmp15*_tmp17 + _tmp18*_tmp3, L, r, b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return _out


def lookahead_tracking_terms(q, eta, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (lookahead).

    Returns shape (..., 25).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_tracking_terms_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (19)
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = theta_l_dot + theta_r_dot
    _tmp5 = (1/2)*r
    _tmp6 = _tmp0*_tmp5
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp8 = 1/b
    _tmp9 = _tmp5*_tmp8
    _tmp10 = _tmp3*_tmp9
    _tmp11 = _tmp2*_tmp5
    _tmp12 = _tmp1*_tmp9
    _tmp13 = theta_l_dot**2
    _tmp14 = theta_r_dot**2
    _tmp15 = _tmp13 - _tmp14
    _tmp16 = (1/4)*r**2
    _tmp17 = _tmp16*_tmp8
    _tmp18 = _tmp16*(-_tmp13 - _tmp14 + 2*theta_l_dot*theta_r_dot)/b**2
    # Outputs
    _out = np.zeros(_batch + (25,))
    _out[..., 0] = _tmp1 + x0
    _out[..., 1] = _tmp3 + y0
    _out[..., 2] = _tmp10*_tmp7 + _tmp4*_tmp6
    _out[..., 3] = _tmp11*_tmp4 - _tmp12*_tmp7
    _out[..., 4] = (1/2)*_tmp0*r - _tmp10
    _out[..., 5] = _tmp10 + _tmp6
    _out[..., 6] = _tmp11 + _tmp12
    _out[..., 7] = -_tmp12 + (1/2)*_tmp2*r
    _out[..., 8] = _tmp1*_tmp18 + _tmp15*_tmp17*_tmp2
    _out[..., 9] = -_tmp0*_tmp15*_tmp17 + _tmp18*_tmp3
    _out[..., 10] = L
    _out[..., 11] = r
    _out[..., 12] = b
    # Total ops: 50
    return _out


def _lookahead_linearizing_torque_single(_q, _eta, _v, _p):
    """lookahead_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp2
    _tmp8 = _tmp5*_tmp7
    _tmp9 = theta_l_dot**2
    _tmp10 = theta_r_dot**2
    _tmp11 = -_tmp10 + _tmp9
    _tmp12 = r**2
    _tmp13 = (1/4)*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = 1/b**2
    _tmp16 = L*_tmp13*_tmp15*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp17 = _tmp13*m_c
    _tmp18 = I_c*_tmp15
    _tmp19 = I_m*_tmp15
    _tmp20 = _tmp15*d**2
    _tmp21 = I_w + (1/2)*_tmp12*_tmp19 + _tmp12*m_w + _tmp13*_tmp18 + _tmp17*_tmp20 + _tmp17
    _tmp22 = _tmp13*(-_tmp18 - 2*_tmp19 - _tmp20*m_c + m_c)
    _tmp23 = theta_l_dot - theta_r_dot
    _tmp24 = (1/4)*_tmp15*d*m_c*r**3
    _Phi = [[(1/2)*_tmp0*r - _tmp6, _tmp6 + _tmp7, ], [_tmp3 + _tmp8, (1/2)*_tmp1*r - _tmp8, ], ]
    _drift = [_tmp0*_tmp16 + _tmp1*_tmp11*_tmp14, -_tmp0*_tmp11*_tmp14 + _tmp1*_tmp16, ]
    _Mr = [[_tmp21, _tmp22, ], [_tmp22, _tmp21, ], ]
    _Vr = [-_tmp23*_tmp24*theta_l_dot, _tmp23*_tmp24*theta_r_dot, ]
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
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead).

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
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (25)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp2
    _tmp8 = _tmp5*_tmp7
    _tmp9 = theta_l_dot**2
    _tmp10 = theta_r_dot**2
    _tmp11 = -_tmp10 + _tmp9
    _tmp12 = r**2
    _tmp13 = (1/4)*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = 1/b**2
    _tmp16 = L*_tmp13*_tmp15*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp17 = _tmp13*m_c
    _tmp18 = I_c*_tmp15
    _tmp19 = I_m*_tmp15
    _tmp20 = _tmp15*d**2
    _tmp21 = I_w + (1/2)*_tmp12*_tmp19 + _tmp12*m_w + _tmp13*_tmp18 + _tmp17*_tmp20 + _tmp17
    _tmp22 = _tmp13*(-_tmp18 - 2*_tmp19 - _tmp20*m_c + m_c)
    _tmp23 = theta_l_dot - theta_r_dot
    _tmp24 = (1/4)*_tmp15*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = (1/2)*_tmp0*r - _tmp6
    _Phi[..., 0, 1] = _tmp6 + _tmp7
    _Phi[..., 1, 0] = _tmp3 + _tmp8
    _Phi[..., 1, 1] = (1/2)*_tmp1*r - _tmp8
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp0*_tmp16 + _tmp1*_tmp11*_tmp14
    _drift[..., 1] = -_tmp0*_tmp11*_tmp14 + _tmp1*_tmp16
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp21
    _Mr[..., 0, 1] = _tmp22
    _Mr[..., 1, 0] = _tmp22
    _Mr[..., 1, 1] = _tmp21
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp23*_tmp24*theta_l_dot
    _Vr[..., 1] = _tmp23*_tmp24*theta_r_dot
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
    # Total ops: 72
    return _out


def _circle_output_single(_q, _eta, _c, _p):
    """circle_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/math.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp7, L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0), ]
    return _out


def circle_output(q, eta, c, p):
    """Distance to a circle and forward speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/np.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp7
    _out[..., 2] = L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0)
    # Total ops: 88
    return _out


def _circle_decoupling_single(_q, _eta, _c, _p):
    """circle_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/math.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    _out = [[_tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7, _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7, ], [_tmp5, _tmp5, ], ]
    return _out


def circle_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (circle).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/np.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7
    _out[..., 0, 1] = _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7
    _out[..., 1, 0] = _tmp5
    _out[..., 1, 1] = _tmp5
    # Total ops: 54
    return _out


def _circle_drift_single(_q, _eta, _c, _p):
    """circle_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_l_dot**2
    _tmp1 = x0*yf
    _tmp2 = _tmp0*_tmp1
    _tmp3 = xf*y0
    _tmp4 = _tmp0*_tmp3
    _tmp5 = theta_r_dot**2
    _tmp6 = _tmp1*_tmp5
    _tmp7 = _tmp3*_tmp5
    _tmp8 = x0*y0
    _tmp9 = theta_l_dot*theta_r_dot
    _tmp10 = 2*_tmp9
    _tmp11 = _tmp10*_tmp8
    _tmp12 = _tmp1*_tmp10
    _tmp13 = _tmp10*_tmp3
    _tmp14 = xf*yf
    _tmp15 = _tmp10*_tmp14
    _tmp16 = _tmp0*_tmp8
    _tmp17 = _tmp0*_tmp14
    _tmp18 = _tmp5*_tmp8
    _tmp19 = _tmp14*_tmp5
    _tmp20 = y0**2
    _tmp21 = _tmp0*_tmp20
    _tmp22 = 1/b
    _tmp23 = L*_tmp22
    _tmp24 = yf**2
    _tmp25 = _tmp0*_tmp24
    _tmp26 = x0**2
    _tmp27 = _tmp26*_tmp5
    _tmp28 = xf**2
    _tmp29 = _tmp28*_tmp5
    _tmp30 = 2*_tmp0
    _tmp31 = x0*xf
    _tmp32 = _tmp30*_tmp31
    _tmp33 = y0*yf
    _tmp34 = _tmp30*_tmp33
    _tmp35 = 2*_tmp5
    _tmp36 = _tmp31*_tmp35
    _tmp37 = _tmp33*_tmp35
    _tmp38 = _tmp0*_tmp26
    _tmp39 = _tmp0*_tmp28
    _tmp40 = _tmp20*_tmp5
    _tmp41 = _tmp24*_tmp5
    _tmp42 = L**2
    _tmp43 = 1/b**2
    _tmp44 = _tmp42*_tmp43
    _tmp45 = 2*phi
    _tmp46 = r**2
    _tmp47 = math.cos(phi)
    _tmp48 = 2*L
    _tmp49 = math.sin(phi)
    _tmp50 = _tmp20 + _tmp24 + _tmp26 + _tmp28 - 2*_tmp31 - 2*_tmp33 + _tmp42 + _tmp47*_tmp48*(x0 - xf) + _tmp48*_tmp49*(y0 - yf)
    _tmp51 = _tmp46/_tmp50**(3/2)
    _tmp52 = 4*_tmp9
    _tmp53 = _tmp31*_tmp52
    _tmp54 = _tmp33*_tmp52
    _tmp55 = _tmp10*_tmp26
    _tmp56 = _tmp10*_tmp28
    _tmp57 = _tmp10*_tmp20
    _tmp58 = _tmp10*_tmp24
    _tmp59 = 4*_tmp23
    _tmp60 = (1/4)*_tmp22
    _tmp61 = _tmp0*_tmp60
    _tmp62 = _tmp5*x0
    _tmp63 = (1/2)*yf
    _tmp64 = L*_tmp9
    _tmp65 = _tmp43*_tmp64
    _tmp66 = L*_tmp0
    _tmp67 = _tmp66*y0
    _tmp68 = (1/4)*_tmp43
    _tmp69 = L*_tmp5
    _tmp70 = _tmp69*y0
    _tmp71 = 1/_tmp50
    _tmp72 = _tmp64*_tmp71
    _tmp73 = (1/2)*_tmp71
    _tmp74 = _tmp42*_tmp71
    _tmp75 = _tmp22*_tmp74
    _tmp76 = (1/2)*_tmp75
    _tmp77 = _tmp46/math.sqrt(_tmp50)
    _tmp78 = _tmp5*_tmp60
    _tmp79 = (1/2)*_tmp65
    _tmp80 = _tmp66*x0
    _tmp81 = _tmp68*xf
    _tmp82 = L*_tmp62
    _tmp83 = _tmp73*xf
    _tmp84 = (1/2)*_tmp75*y0
    _tmp85 = _tmp63*_tmp75
    _tmp86 = _tmp38*_tmp71
    _tmp87 = _tmp39*_tmp71
    _tmp88 = _tmp21*_tmp71
    _tmp89 = _tmp25*_tmp71
    _tmp90 = _tmp27*_tmp71
    _tmp91 = _tmp29*_tmp71
    _tmp92 = _tmp40*_tmp71
    _tmp93 = _tmp41*_tmp71
    _tmp94 = _tmp52*_tmp74
    _out = [_tmp47*_tmp77*(_tmp0*_tmp84 - _tmp0*_tmp85 - _tmp5*_tmp84 + _tmp5*_tmp85 - _tmp61*y0 + _tmp61*yf + _tmp66*_tmp81 + _tmp66*_tmp83 - _tmp68*_tmp80 - _tmp68*_tmp82 + _tmp69*_tmp81 + _tmp69*_tmp83 - _tmp72*x0 + _tmp72*xf - _tmp73*_tmp80 - _tmp73*_tmp82 + _tmp78*y0 - _tmp78*yf + _tmp79*x0 - _tmp79*xf) + _tmp49*_tmp77*((1/4)*L*_tmp0*_tmp43*yf + (1/2)*L*_tmp0*_tmp71*yf + (1/4)*L*_tmp43*_tmp5*yf + (1/2)*L*_tmp43*theta_l_dot*theta_r_dot*y0 + (1/2)*L*_tmp5*_tmp71*yf + L*_tmp71*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp22*_tmp42*_tmp71*xf + (1/4)*_tmp0*_tmp22*x0 - _tmp0*_tmp76*x0 + (1/2)*_tmp22*_tmp42*_tmp5*_tmp71*x0 + (1/4)*_tmp22*_tmp5*xf - _tmp5*_tmp76*xf - _tmp60*_tmp62 - _tmp61*xf - _tmp63*_tmp65 - _tmp67*_tmp68 - _tmp67*_tmp73 - _tmp68*_tmp70 - _tmp70*_tmp73 - _tmp72*y0) + (1/4)*_tmp51*(-_tmp11*_tmp44 - _tmp11 + _tmp12*_tmp44 + _tmp12 + _tmp13*_tmp44 + _tmp13 - _tmp15*_tmp44 - _tmp15 + _tmp16*_tmp44 - _tmp16 + _tmp17*_tmp44 - _tmp17 + _tmp18*_tmp44 - _tmp18 + _tmp19*_tmp44 - _tmp19 - _tmp2*_tmp44 + _tmp2 + _tmp21*_tmp23 + _tmp23*_tmp25 + _tmp23*_tmp27 + _tmp23*_tmp29 + _tmp23*_tmp32 - _tmp23*_tmp34 - _tmp23*_tmp36 + _tmp23*_tmp37 - _tmp23*_tmp38 - _tmp23*_tmp39 - _tmp23*_tmp40 - _tmp23*_tmp41 - _tmp4*_tmp44 + _tmp4 - _tmp44*_tmp6 - _tmp44*_tmp7 + _tmp6 + _tmp7)*math.sin(_tmp45) + (1/8)*_tmp51*(_tmp16*_tmp59 + _tmp17*_tmp59 - _tmp18*_tmp59 - _tmp19*_tmp59 - _tmp2*_tmp59 - _tmp21*_tmp44 + _tmp21 - _tmp25*_tmp44 + _tmp25 + _tmp27*_tmp44 - _tmp27 + _tmp29*_tmp44 - _tmp29 - _tmp32*_tmp44 + _tmp32 + _tmp34*_tmp44 - _tmp34 - _tmp36*_tmp44 + _tmp36 + _tmp37*_tmp44 - _tmp37 + _tmp38*_tmp44 - _tmp38 + _tmp39*_tmp44 - _tmp39 - _tmp4*_tmp59 - _tmp40*_tmp44 + _tmp40 - _tmp41*_tmp44 + _tmp41 + _tmp44*_tmp53 - _tmp44*_tmp54 - _tmp44*_tmp55 - _tmp44*_tmp56 + _tmp44*_tmp57 + _tmp44*_tmp58 + _tmp53 - _tmp54 - _tmp55 - _tmp56 + _tmp57 + _tmp58 + _tmp59*_tmp6 + _tmp59*_tmp7)*math.cos(_tmp45) + (1/8)*_tmp77*(2*_tmp0*_tmp42*_tmp43*_tmp71*x0*xf + 2*_tmp0*_tmp42*_tmp43*_tmp71*y0*yf + 2*_tmp0*_tmp71*x0*xf + 2*_tmp0*_tmp71*y0*yf + 2*_tmp0 + 2*_tmp20*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp24*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp26*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp28*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot - _tmp30*_tmp74 - _tmp31*_tmp43*_tmp94 - _tmp33*_tmp43*_tmp94 - _tmp35*_tmp74 + 2*_tmp42*_tmp43*_tmp5*_tmp71*x0*xf + 2*_tmp42*_tmp43*_tmp5*_tmp71*y0*yf - _tmp44*_tmp86 - _tmp44*_tmp87 - _tmp44*_tmp88 - _tmp44*_tmp89 - _tmp44*_tmp90 - _tmp44*_tmp91 - _tmp44*_tmp92 - _tmp44*_tmp93 + 2*_tmp5*_tmp71*x0*xf + 2*_tmp5*_tmp71*y0*yf + 2*_tmp5 - _tmp55*_tmp71 - _tmp56*_tmp71 - _tmp57*_tmp71 - _tmp58*_tmp71 + 4*_tmp71*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp71*theta_l_dot*theta_r_dot*y0*yf - _tmp86 - _tmp87 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp92 - _tmp93 - _tmp94 + 4*theta_l_dot*theta_r_dot), 0, ]
    return _out


def circle_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (circle).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (95)
    _tmp0 = theta_l_dot**2
    _tmp1 = x0*yf
    _tmp2 = _tmp0*_tmp1
    _tmp3 = xf*y0
    _tmp4 = _tmp0*_tmp3
    _tmp5 = theta_r_dot**2
    _tmp6 = _tmp1*_tmp5
    _tmp7 = _tmp3*_tmp5
    _tmp8 = x0*y0
    _tmp9 = theta_l_dot*theta_r_dot
    _tmp10 = 2*_tmp9
    _tmp11 = _tmp10*_tmp8
    _tmp12 = _tmp1*_tmp10
    _tmp13 = _tmp10*_tmp3
    _tmp14 = xf*yf
    _tmp15 = _tmp10*_tmp14
    _tmp16 = _tmp0*_tmp8
    _tmp17 = _tmp0*_tmp14
    _tmp18 = _tmp5*_tmp8
    _tmp19 = _tmp14*_tmp5
    _tmp20 = y0**2
    _tmp21 = _tmp0*_tmp20
    _tmp22 = 1/b
    _tmp23 = L*_tmp22
    _tmp24 = yf**2
    _tmp25 = _tmp0*_tmp24
    _tmp26 = x0**2
    _tmp27 = _tmp26*_tmp5
    _tmp28 = xf**2
    _tmp29 = _tmp28*_tmp5
    _tmp30 = 2*_tmp0
    _tmp31 = x0*xf
    _tmp32 = _tmp30*_tmp31
    _tmp33 = y0*yf
    _tmp34 = _tmp30*_tmp33
    _tmp35 = 2*_tmp5
    _tmp36 = _tmp31*_tmp35
    _tmp37 = _tmp33*_tmp35
    _tmp38 = _tmp0*_tmp26
    _tmp39 = _tmp0*_tmp28
    _tmp40 = _tmp20*_tmp5
    _tmp41 = _tmp24*_tmp5
    _tmp42 = L**2
    _tmp43 = 1/b**2
    _tmp44 = _tmp42*_tmp43
    _tmp45 = 2*phi
    _tmp46 = r**2
    _tmp47 = np.cos(phi)
    _tmp48 = 2*L
    _tmp49 = np.sin(phi)
    _tmp50 = _tmp20 + _tmp24 + _tmp26 + _tmp28 - 2*_tmp31 - 2*_tmp33 + _tmp42 + _tmp47*_tmp48*(x0 - xf) + _tmp48*_tmp49*(y0 - yf)
    _tmp51 = _tmp46/_tmp50**(3/2)
    _tmp52 = 4*_tmp9
    _tmp53 = _tmp31*_tmp52
    _tmp54 = _tmp33*_tmp52
    _tmp55 = _tmp10*_tmp26
    _tmp56 = _tmp10*_tmp28
    _tmp57 = _tmp10*_tmp20
    _tmp58 = _tmp10*_tmp24
    _tmp59 = 4*_tmp23
    _tmp60 = (1/4)*_tmp22
    _tmp61 = _tmp0*_tmp60
    _tmp62 = _tmp5*x0
    _tmp63 = (1/2)*yf
    _tmp64 = L*_tmp9
    _tmp65 = _tmp43*_tmp64
    _tmp66 = L*_tmp0
    _tmp67 = _tmp66*y0
    _tmp68 = (1/4)*_tmp43
    _tmp69 = L*_tmp5
    _tmp70 = _tmp69*y0
    _tmp71 = 1/_tmp50
    _tmp72 = _tmp64*_tmp71
    _tmp73 = (1/2)*_tmp71
    _tmp74 = _tmp42*_tmp71
    _tmp75 = _tmp22*_tmp74
    _tmp76 = (1/2)*_tmp75
    _tmp77 = _tmp46/np.sqrt(_tmp50)
    _tmp78 = _tmp5*_tmp60
    _tmp79 = (1/2)*_tmp65
    _tmp80 = _tmp66*x0
    _tmp81 = _tmp68*xf
    _tmp82 = L*_tmp62
    _tmp83 = _tmp73*xf
    _tmp84 = (1/2)*_tmp75*y0
    _tmp85 = _tmp63*_tmp75
    _tmp86 = _tmp38*_tmp71
    _tmp87 = _tmp39*_tmp71
    _tmp88 = _tmp21*_tmp71
    _tmp89 = _tmp25*_tmp71
    _tmp90 = _tmp27*_tmp71
    _tmp91 = _tmp29*_tmp71
    _tmp92 = _tmp40*_tmp71
    _tmp93 = _tmp41*_tmp71
    _tmp94 = _tmp52*_tmp74
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp47*_tmp77*(_tmp0*_tmp84 - _tmp0*_tmp85 - _tmp5*_tmp84 + _tmp5*_tmp85 - _tmp61*y0 + _tmp61*yf + _tmp66*_tmp81 + _tmp66*_tmp83 - _tmp68*_tmp80 - _tmp68*_tmp82 + _tmp69*_tmp81 + _tmp69*_tmp83 - _tmp72*x0 + _tmp72*xf - _tmp73*_tmp80 - _tmp73*_tmp82 + _tmp78*y0 - _tmp78*yf + _tmp79*x0 - _tmp79*xf) + _tmp49*_tmp77*((1/4)*L*_tmp0*_tmp43*yf + (1/2)*L*_tmp0*_tmp71*yf + (1/4)*L*_tmp43*_tmp5*yf + (1/2)*L*_tmp43*theta_l_dot*theta_r_dot*y0 + (1/2)*L*_tmp5*_tmp71*yf + L*_tmp71*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp22*_tmp42*_tmp71*xf + (1/4)*_tmp0*_tmp22*x0 - _tmp0*_tmp76*x0 + (1/2)*_tmp22*_tmp42*_tmp5*_tmp71*x0 + (1/4)*_tmp22*_tmp5*xf - _tmp5*_tmp76*xf - _tmp60*_tmp62 - _tmp61*xf - _tmp63*_tmp65 - _tmp67*_tmp68 - _tmp67*_tmp73 - _tmp68*_tmp70 - _tmp70*_tmp73 - _tmp72*y0) + (1/4)*_tmp51*(-_tmp11*_tmp44 - _tmp11 + _tmp12*_tmp44 + _tmp12 + _tmp13*_tmp44 + _tmp13 - _tmp15*_tmp44 - _tmp15 + _tmp16*_tmp44 - _tmp16 + _tmp17*_tmp44 - _tmp17 + _tmp18*_tmp44 - _tmp18 + _tmp19*_tmp44 - _tmp19 - _tmp2*_tmp44 + _tmp2 + _tmp21*_tmp23 + _tmp23*_tmp25 + _tmp23*_tmp27 + _tmp23*_tmp29 + _tmp23*_tmp32 - _tmp23*_tmp34 - _tmp23*_tmp36 + _tmp23*_tmp37 - _tmp23*_tmp38 - _tmp23*_tmp39 - _tmp23*_tmp40 - _tmp23*_tmp41 - _tmp4*_tmp44 + _tmp4 - _tmp44*_tmp6 - _tmp44*_tmp7 + _tmp6 + _tmp7)*np.sin(_tmp45) + (1/8)*_tmp51*(_tmp16*_tmp59 + _tmp17*_tmp59 - _tmp18*_tmp59 - _tmp19*_tmp59 - _tmp2*_tmp59 - _tmp21*_tmp44 + _tmp21 - _tmp25*_tmp44 + _tmp25 + _tmp27*_tmp44 - _tmp27 + _tmp29*_tmp44 - _tmp29 - _tmp32*_tmp44 + _tmp32 + _tmp34*_tmp44 - _tmp34 - _tmp36*_tmp44 + _tmp36 + _tmp37*_tmp44 - _tmp37 + _tmp38*_tmp44 - _tmp38 + _tmp39*_tmp44 - _tmp39 - _tmp4*_tmp59 - _tmp40*_tmp44 + _tmp40 - _tmp41*_tmp44 + _tmp41 + _tmp44*_tmp53 - _tmp44*_tmp54 - _tmp44*_tmp55 - _tmp44*_tmp56 + _tmp44*_tmp57 + _tmp44*_tmp58 + _tmp53 - _tmp54 - _tmp55 - _tmp56 + _tmp57 + _tmp58 + _tmp59*_tmp6 + _tmp59*_tmp7)*np.cos(_tmp45) + (1/8)*_tmp77*(2*_tmp0*_tmp42*_tmp43*_tmp71*x0*xf + 2*_tmp0*_tmp42*_tmp43*_tmp71*y0*yf + 2*_tmp0*_tmp71*x0*xf + 2*_tmp0*_tmp71*y0*yf + 2*_tmp0 + 2*_tmp20*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp24*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp26*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp28*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot - _tmp30*_tmp74 - _tmp31*_tmp43*_tmp94 - _tmp33*_tmp43*_tmp94 - _tmp35*_tmp74 + 2*_tmp42*_tmp43*_tmp5*_tmp71*x0*xf + 2*_tmp42*_tmp43*_tmp5*_tmp71*y0*yf - _tmp44*_tmp86 - _tmp44*_tmp87 - _tmp44*_tmp88 - _tmp44*_tmp89 - _tmp44*_tmp90 - _tmp44*_tmp91 - _tmp44*_tmp92 - _tmp44*_tmp93 + 2*_tmp5*_tmp71*x0*xf + 2*_tmp5*_tmp71*y0*yf + 2*_tmp5 - _tmp55*_tmp71 - _tmp56*_tmp71 - _tmp57*_tmp71 - _tmp58*_tmp71 + 4*_tmp71*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp71*theta_l_dot*theta_r_dot*y0*yf - _tmp86 - _tmp87 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp92 - _tmp93 - _tmp94 + 4*theta_l_dot*theta_r_dot)
    # Total ops: 510
    return _out


def _circle_det_decoupling_single(_q, _eta, _c, _p):
    """circle_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    _out = [-1/2*L*r**2*(_tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf)/(b*math.sqrt(L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2)), ]
    return _out


def circle_det_decoupling(q, eta, c, p):
    """Det Phi (circle).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (6)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -1/2*L*r**2*(_tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf)/(b*np.sqrt(L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2))
    # Total ops: 45
    return _out[..., 0]


def _circle_det_factors_single(_q, _eta, _c, _p):
    """circle_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    _out = [L, r, _tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf, b, L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2, ]
    return _out


def circle_det_factors(q, eta, c, p):
    """Factors of det Phi (circle), ordered as the manifest's singular_set.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (6)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = L
    _out[..., 1] = r
    _out[..., 2] = _tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf
    _out[..., 3] = b
    _out[..., 4] = L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2
    # Total ops: 36
    return _out


def _circle_det_factors_D_q_single(_q, _eta, _c, _p):
    """circle_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r/b
    _tmp3 = _tmp2*(_tmp0*y0 - _tmp0*yf + _tmp1*x0 - _tmp1*xf)
    _tmp4 = 2*x0
    _tmp5 = 2*L
    _tmp6 = 2*yf
    _tmp7 = _tmp2*(-L*_tmp0*_tmp4 + 2*L*_tmp0*xf - L*_tmp1*_tmp6 + 2*L*_tmp1*y0)
    _out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [_tmp0, -_tmp1, _tmp3, -_tmp3, ], [0, 0, 0, 0, ], [_tmp1*_tmp5 + _tmp4 - 2*xf, _tmp0*_tmp5 - _tmp6 + 2*y0, _tmp7, -_tmp7, ], ]
    return _out


def circle_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (circle) with respect to q.

    Returns shape (..., 5, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r/b
    _tmp3 = _tmp2*(_tmp0*y0 - _tmp0*yf + _tmp1*x0 - _tmp1*xf)
    _tmp4 = 2*x0
    _tmp5 = 2*L
    _tmp6 = 2*yf
    _tmp7 = _tmp2*(-L*_tmp0*_tmp4 + 2*L*_tmp0*xf - L*_tmp1*_tmp6 + 2*L*_tmp1*y0)
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 2, 0] = _tmp0
    _out[..., 2, 1] = -_tmp1
    _out[..., 2, 2] = _tmp3
    _out[..., 2, 3] = -_tmp3
    _out[..., 4, 0] = _tmp1*_tmp5 + _tmp4 - 2*xf
    _out[..., 4, 1] = _tmp0*_tmp5 - _tmp6 + 2*y0
    _out[..., 4, 2] = _tmp7
    _out[..., 4, 3] = -_tmp7
    # Total ops: 40
    return _out


def _circle_tracking_terms_single(_q, _eta, _c, _p):
    """circle_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 2*_tmp4
    _tmp9 = 2*_tmp1
    _tmp10 = L**2
    _tmp11 = x0**2
    _tmp12 = xf**2
    _tmp13 = y0**2
    _tmp14 = yf**2
    _tmp15 = 2*xf
    _tmp16 = 2*yf
    _tmp17 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp15*x0 - _tmp16*y0
    _tmp18 = _tmp17 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp19 = 1/math.sqrt(_tmp18)
    _tmp20 = L*_tmp19
    _tmp21 = theta_l_dot*y0
    _tmp22 = theta_r_dot*y0
    _tmp23 = theta_l_dot*yf
    _tmp24 = theta_r_dot*yf
    _tmp25 = theta_l_dot*x0
    _tmp26 = 1/b
    _tmp27 = L*_tmp26
    _tmp28 = theta_r_dot*xf
    _tmp29 = theta_l_dot*xf
    _tmp30 = _tmp19*_tmp6
    _tmp31 = _tmp0*_tmp30
    _tmp32 = _tmp3*_tmp30
    _tmp33 = _tmp20*_tmp6
    _tmp34 = _tmp27*xf
    _tmp35 = _tmp27*x0 - _tmp34
    _tmp36 = _tmp27*y0
    _tmp37 = _tmp27*yf
    _tmp38 = _tmp36 - _tmp37
    _tmp39 = theta_l_dot**2
    _tmp40 = x0*yf
    _tmp41 = _tmp39*_tmp40
    _tmp42 = xf*y0
    _tmp43 = _tmp39*_tmp42
    _tmp44 = theta_r_dot**2
    _tmp45 = _tmp40*_tmp44
    _tmp46 = _tmp42*_tmp44
    _tmp47 = 2*_tmp25
    _tmp48 = _tmp22*_tmp47
    _tmp49 = _tmp24*_tmp47
    _tmp50 = 2*_tmp29
    _tmp51 = _tmp22*_tmp50
    _tmp52 = _tmp24*_tmp50
    _tmp53 = x0*y0
    _tmp54 = _tmp39*_tmp53
    _tmp55 = xf*yf
    _tmp56 = _tmp39*_tmp55
    _tmp57 = _tmp44*_tmp53
    _tmp58 = _tmp44*_tmp55
    _tmp59 = _tmp13*_tmp39
    _tmp60 = _tmp14*_tmp39
    _tmp61 = _tmp11*_tmp44
    _tmp62 = _tmp12*_tmp44
    _tmp63 = 2*_tmp39
    _tmp64 = _tmp34*x0
    _tmp65 = _tmp36*yf
    _tmp66 = 2*_tmp44
    _tmp67 = _tmp11*_tmp39
    _tmp68 = _tmp12*_tmp39
    _tmp69 = _tmp13*_tmp44
    _tmp70 = _tmp14*_tmp44
    _tmp71 = 1/b**2
    _tmp72 = _tmp10*_tmp71
    _tmp73 = 2*phi
    _tmp74 = r**2
    _tmp75 = _tmp74/_tmp18**(3/2)
    _tmp76 = 4*_tmp25*_tmp28
    _tmp77 = 4*_tmp21*_tmp24
    _tmp78 = theta_l_dot*theta_r_dot
    _tmp79 = 2*_tmp78
    _tmp80 = _tmp11*_tmp79
    _tmp81 = _tmp12*_tmp79
    _tmp82 = _tmp13*_tmp79
    _tmp83 = _tmp14*_tmp79
    _tmp84 = x0*xf
    _tmp85 = _tmp63*_tmp84
    _tmp86 = y0*yf
    _tmp87 = _tmp63*_tmp86
    _tmp88 = _tmp66*_tmp84
    _tmp89 = _tmp66*_tmp86
    _tmp90 = 4*_tmp36
    _tmp91 = _tmp39*x0
    _tmp92 = 4*_tmp37
    _tmp93 = _tmp90*xf
    _tmp94 = _tmp92*xf
    _tmp95 = _tmp44*x0
    _tmp96 = (1/4)*_tmp26
    _tmp97 = _tmp39*_tmp96
    _tmp98 = L*theta_r_dot
    _tmp99 = (1/2)*_tmp71*_tmp98
    _tmp100 = L*_tmp39
    _tmp101 = _tmp100*y0
    _tmp102 = (1/4)*_tmp71
    _tmp103 = L*_tmp44
    _tmp104 = _tmp103*y0
    _tmp105 = 1/_tmp18
    _tmp106 = _tmp105*_tmp98
    _tmp107 = (1/2)*_tmp105
    _tmp108 = _tmp10*_tmp105
    _tmp109 = _tmp108*_tmp26
    _tmp110 = (1/2)*_tmp109
    _tmp111 = _tmp110*_tmp39
    _tmp112 = _tmp110*_tmp44
    _tmp113 = _tmp19*_tmp74
    _tmp114 = _tmp44*_tmp96
    _tmp115 = _tmp100*x0
    _tmp116 = _tmp102*xf
    _tmp117 = L*_tmp95
    _tmp118 = _tmp107*xf
    _tmp119 = (1/2)*_tmp109*yf
    _tmp120 = _tmp105*_tmp67
    _tmp121 = _tmp105*_tmp68
    _tmp122 = _tmp105*_tmp59
    _tmp123 = _tmp105*_tmp60
    _tmp124 = _tmp105*_tmp61
    _tmp125 = _tmp105*_tmp62
    _tmp126 = _tmp105*_tmp69
    _tmp127 = _tmp105*_tmp70
    _tmp128 = _tmp108*_tmp71
    _tmp129 = 2*x0
    _tmp130 = 2*y0
    _tmp131 = _tmp26*_tmp6
    _tmp132 = _tmp131*(_tmp0*y0 - _tmp0*yf + _tmp3*x0 - _tmp3*xf)
    _tmp133 = _tmp131*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp129 - _tmp16*_tmp4)
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp7, _tmp20*_tmp7 + _tmp31*(_tmp21 + _tmp22 - _tmp23 - _tmp24 + _tmp25*_tmp27 + _tmp27*_tmp28 - _tmp27*_tmp29 - _tmp27*theta_r_dot*x0) + _tmp32*(L*_tmp26*theta_l_dot*yf + L*_tmp26*theta_r_dot*y0 - _tmp21*_tmp27 - _tmp24*_tmp27 - _tmp28 - _tmp29 + theta_l_dot*x0 + theta_r_dot*x0), _tmp31*(-_tmp35 + y0 - yf) + _tmp32*(_tmp38 + _tmp5) + _tmp33, _tmp31*(_tmp2 + _tmp35) + _tmp32*(-_tmp38 + x0 - xf) + _tmp33, _tmp6, _tmp6, _tmp0*_tmp113*((1/2)*L*_tmp105*_tmp39*yf + (1/2)*L*_tmp105*_tmp44*yf + L*_tmp105*theta_l_dot*theta_r_dot*yf + (1/4)*L*_tmp39*_tmp71*yf + (1/4)*L*_tmp44*_tmp71*yf + (1/2)*L*_tmp71*theta_l_dot*theta_r_dot*y0 + (1/2)*_tmp10*_tmp105*_tmp26*_tmp39*xf + (1/2)*_tmp10*_tmp105*_tmp26*_tmp44*x0 - _tmp101*_tmp102 - _tmp101*_tmp107 - _tmp102*_tmp104 - _tmp104*_tmp107 - _tmp106*_tmp21 - _tmp111*x0 - _tmp112*xf - _tmp23*_tmp99 + (1/4)*_tmp26*_tmp39*x0 + (1/4)*_tmp26*_tmp44*xf - _tmp95*_tmp96 - _tmp97*xf) + _tmp113*_tmp3*(_tmp100*_tmp116 + _tmp100*_tmp118 - _tmp102*_tmp115 - _tmp102*_tmp117 + _tmp103*_tmp116 + _tmp103*_tmp118 - _tmp106*_tmp25 + _tmp106*_tmp29 - _tmp107*_tmp115 - _tmp107*_tmp117 + _tmp111*y0 - _tmp112*y0 + _tmp114*y0 - _tmp114*yf - _tmp119*_tmp39 + _tmp119*_tmp44 + _tmp25*_tmp99 - _tmp29*_tmp99 - _tmp97*y0 + _tmp97*yf) + (1/8)*_tmp113*(2*_tmp10*_tmp105*_tmp11*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp12*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp13*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp14*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp39*_tmp71*x0*xf + 2*_tmp10*_tmp105*_tmp39*_tmp71*y0*yf + 2*_tmp10*_tmp105*_tmp44*_tmp71*x0*xf + 2*_tmp10*_tmp105*_tmp44*_tmp71*y0*yf + 2*_tmp105*_tmp39*x0*xf + 2*_tmp105*_tmp39*y0*yf + 2*_tmp105*_tmp44*x0*xf + 2*_tmp105*_tmp44*y0*yf - _tmp105*_tmp80 - _tmp105*_tmp81 - _tmp105*_tmp82 - _tmp105*_tmp83 + 4*_tmp105*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp105*theta_l_dot*theta_r_dot*y0*yf - _tmp108*_tmp63 - _tmp108*_tmp66 - 4*_tmp108*_tmp78 - _tmp120*_tmp72 - _tmp120 - _tmp121*_tmp72 - _tmp121 - _tmp122*_tmp72 - _tmp122 - _tmp123*_tmp72 - _tmp123 - _tmp124*_tmp72 - _tmp124 - _tmp125*_tmp72 - _tmp125 - _tmp126*_tmp72 - _tmp126 - _tmp127*_tmp72 - _tmp127 - _tmp128*_tmp76 - _tmp128*_tmp77 + 2*_tmp39 + 2*_tmp44 + 4*theta_l_dot*theta_r_dot) + (1/4)*_tmp75*(_tmp27*_tmp59 + _tmp27*_tmp60 + _tmp27*_tmp61 + _tmp27*_tmp62 - _tmp27*_tmp67 - _tmp27*_tmp68 - _tmp27*_tmp69 - _tmp27*_tmp70 - _tmp41*_tmp72 + _tmp41 - _tmp43*_tmp72 + _tmp43 - _tmp45*_tmp72 + _tmp45 - _tmp46*_tmp72 + _tmp46 - _tmp48*_tmp72 - _tmp48 + _tmp49*_tmp72 + _tmp49 + _tmp51*_tmp72 + _tmp51 - _tmp52*_tmp72 - _tmp52 + _tmp54*_tmp72 - _tmp54 + _tmp56*_tmp72 - _tmp56 + _tmp57*_tmp72 - _tmp57 + _tmp58*_tmp72 - _tmp58 + _tmp63*_tmp64 - _tmp63*_tmp65 - _tmp64*_tmp66 + _tmp65*_tmp66)*math.sin(_tmp73) + (1/8)*_tmp75*(-_tmp39*_tmp93 + _tmp39*_tmp94 + _tmp44*_tmp93 - _tmp44*_tmp94 - _tmp59*_tmp72 + _tmp59 - _tmp60*_tmp72 + _tmp60 + _tmp61*_tmp72 - _tmp61 + _tmp62*_tmp72 - _tmp62 + _tmp67*_tmp72 - _tmp67 + _tmp68*_tmp72 - _tmp68 - _tmp69*_tmp72 + _tmp69 - _tmp70*_tmp72 + _tmp70 + _tmp72*_tmp76 - _tmp72*_tmp77 - _tmp72*_tmp80 - _tmp72*_tmp81 + _tmp72*_tmp82 + _tmp72*_tmp83 - _tmp72*_tmp85 + _tmp72*_tmp87 - _tmp72*_tmp88 + _tmp72*_tmp89 + _tmp76 - _tmp77 - _tmp80 - _tmp81 + _tmp82 + _tmp83 + _tmp85 - _tmp87 + _tmp88 - _tmp89 + _tmp90*_tmp91 - _tmp90*_tmp95 - _tmp91*_tmp92 + _tmp92*_tmp95)*math.cos(_tmp73), 0, L, r, _tmp0*x0 - _tmp0*xf - _tmp3*y0 + _tmp3*yf, b, _tmp1*_tmp130 - _tmp1*_tmp16 + _tmp129*_tmp4 - _tmp15*_tmp4 + _tmp17, 0, 0, 0, 0, 0, 0, 0, 0, _tmp0, -_tmp3, _tmp132, -_tmp132, 0, 0, 0, 0, _tmp129 - _tmp15 + _tmp8, _tmp130 - _tmp16 + _tmp9, _tmp133, -_tmp133, ]
    return _out


def circle_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle).

    Returns shape (..., 34).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_tracking_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (134)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 2*_tmp4
    _tmp9 = 2*_tmp1
    _tmp10 = L**2
    _tmp11 = x0**2
    _tmp12 = xf**2
    _tmp13 = y0**2
    _tmp14 = yf**2
    _tmp15 = 2*xf
    _tmp16 = 2*yf
    _tmp17 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp15*x0 - _tmp16*y0
    _tmp18 = _tmp17 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp19 = 1/np.sqrt(_tmp18)
    _tmp20 = L*_tmp19
    _tmp21 = theta_l_dot*y0
    _tmp22 = theta_r_dot*y0
    _tmp23 = theta_l_dot*yf
    _tmp24 = theta_r_dot*yf
    _tmp25 = theta_l_dot*x0
    _tmp26 = 1/b
    _tmp27 = L*_tmp26
    _tmp28 = theta_r_dot*xf
    _tmp29 = theta_l_dot*xf
    _tmp30 = _tmp19*_tmp6
    _tmp31 = _tmp0*_tmp30
    _tmp32 = _tmp3*_tmp30
    _tmp33 = _tmp20*_tmp6
    _tmp34 = _tmp27*xf
    _tmp35 = _tmp27*x0 - _tmp34
    _tmp36 = _tmp27*y0
    _tmp37 = _tmp27*yf
    _tmp38 = _tmp36 - _tmp37
    _tmp39 = theta_l_dot**2
    _tmp40 = x0*yf
    _tmp41 = _tmp39*_tmp40
    _tmp42 = xf*y0
    _tmp43 = _tmp39*_tmp42
    _tmp44 = theta_r_dot**2
    _tmp45 = _tmp40*_tmp44
    _tmp46 = _tmp42*_tmp44
    _tmp47 = 2*_tmp25
    _tmp48 = _tmp22*_tmp47
    _tmp49 = _tmp24*_tmp47
    _tmp50 = 2*_tmp29
    _tmp51 = _tmp22*_tmp50
    _tmp52 = _tmp24*_tmp50
    _tmp53 = x0*y0
    _tmp54 = _tmp39*_tmp53
    _tmp55 = xf*yf
    _tmp56 = _tmp39*_tmp55
    _tmp57 = _tmp44*_tmp53
    _tmp58 = _tmp44*_tmp55
    _tmp59 = _tmp13*_tmp39
    _tmp60 = _tmp14*_tmp39
    _tmp61 = _tmp11*_tmp44
    _tmp62 = _tmp12*_tmp44
    _tmp63 = 2*_tmp39
    _tmp64 = _tmp34*x0
    _tmp65 = _tmp36*yf
    _tmp66 = 2*_tmp44
    _tmp67 = _tmp11*_tmp39
    _tmp68 = _tmp12*_tmp39
    _tmp69 = _tmp13*_tmp44
    _tmp70 = _tmp14*_tmp44
    _tmp71 = 1/b**2
    _tmp72 = _tmp10*_tmp71
    _tmp73 = 2*phi
    _tmp74 = r**2
    _tmp75 = _tmp74/_tmp18**(3/2)
    _tmp76 = 4*_tmp25*_tmp28
    _tmp77 = 4*_tmp21*_tmp24
    _tmp78 = theta_l_dot*theta_r_dot
    _tmp79 = 2*_tmp78
    _tmp80 = _tmp11*_tmp79
    _tmp81 = _tmp12*_tmp79
    _tmp82 = _tmp13*_tmp79
    _tmp83 = _tmp14*_tmp79
    _tmp84 = x0*xf
    _tmp85 = _tmp63*_tmp84
    _tmp86 = y0*yf
    _tmp87 = _tmp63*_tmp86
    _tmp88 = _tmp66*_tmp84
    _tmp89 = _tmp66*_tmp86
    _tmp90 = 4*_tmp36
    _tmp91 = _tmp39*x0
    _tmp92 = 4*_tmp37
    _tmp93 = _tmp90*xf
    _tmp94 = _tmp92*xf
    _tmp95 = _tmp44*x0
    _tmp96 = (1/4)*_tmp26
    _tmp97 = _tmp39*_tmp96
    _tmp98 = L*theta_r_dot
    _tmp99 = (1/2)*_tmp71*_tmp98
    _tmp100 = L*_tmp39
    _tmp101 = _tmp100*y0
    _tmp102 = (1/4)*_tmp71
    _tmp103 = L*_tmp44
    _tmp104 = _tmp103*y0
    _tmp105 = 1/_tmp18
    _tmp106 = _tmp105*_tmp98
    _tmp107 = (1/2)*_tmp105
    _tmp108 = _tmp10*_tmp105
    _tmp109 = _tmp108*_tmp26
    _tmp110 = (1/2)*_tmp109
    _tmp111 = _tmp110*_tmp39
    _tmp112 = _tmp110*_tmp44
    _tmp113 = _tmp19*_tmp74
    _tmp114 = _tmp44*_tmp96
    _tmp115 = _tmp100*x0
    _tmp116 = _tmp102*xf
    _tmp117 = L*_tmp95
    _tmp118 = _tmp107*xf
    _tmp119 = (1/2)*_tmp109*yf
    _tmp120 = _tmp105*_tmp67
    _tmp121 = _tmp105*_tmp68
    _tmp122 = _tmp105*_tmp59
    _tmp123 = _tmp105*_tmp60
    _tmp124 = _tmp105*_tmp61
    _tmp125 = _tmp105*_tmp62
    _tmp126 = _tmp105*_tmp69
    _tmp127 = _tmp105*_tmp70
    _tmp128 = _tmp108*_tmp71
    _tmp129 = 2*x0
    _tmp130 = 2*y0
    _tmp131 = _tmp26*_tmp6
    _tmp132 = _tmp131*(_tmp0*y0 - _tmp0*yf + _tmp3*x0 - _tmp3*xf)
    _tmp133 = _tmp131*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp129 - _tmp16*_tmp4)
    # Outputs
    _out = np.zeros(_batch + (34,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp7
    _out[..., 2] = _tmp20*_tmp7 + _tmp31*(_tmp21 + _tmp22 - _tmp23 - _tmp24 + _tmp25*_tmp27 + _tmp27*_tmp28 - _tmp27*_tmp29 - _tmp27*theta_r_dot*x0) + _tmp32*(L*_tmp26*theta_l_dot*yf + L*_tmp26*theta_r_dot*y0 - _tmp21*_tmp27 - _tmp24*_tmp27 - _tmp28 - _tmp29 + theta_l_dot*x0 + theta_r_dot*x0)
    _out[..., 3] = _tmp31*(-_tmp35 + y0 - yf) + _tmp32*(_tmp38 + _tmp5) + _tmp33
    _out[..., 4] = _tmp31*(_tmp2 + _tmp35) + _tmp32*(-_tmp38 + x0 - xf) + _tmp33
    _out[..., 5] = _tmp6
    _out[..., 6] = _tmp6
    _out[..., 7] = _tmp0*_tmp113*((1/2)*L*_tmp105*_tmp39*yf + (1/2)*L*_tmp105*_tmp44*yf + L*_tmp105*theta_l_dot*theta_r_dot*yf + (1/4)*L*_tmp39*_tmp71*yf + (1/4)*L*_tmp44*_tmp71*yf + (1/2)*L*_tmp71*theta_l_dot*theta_r_dot*y0 + (1/2)*_tmp10*_tmp105*_tmp26*_tmp39*xf + (1/2)*_tmp10*_tmp105*_tmp26*_tmp44*x0 - _tmp101*_tmp102 - _tmp101*_tmp107 - _tmp102*_tmp104 - _tmp104*_tmp107 - _tmp106*_tmp21 - _tmp111*x0 - _tmp112*xf - _tmp23*_tmp99 + (1/4)*_tmp26*_tmp39*x0 + (1/4)*_tmp26*_tmp44*xf - _tmp95*_tmp96 - _tmp97*xf) + _tmp113*_tmp3*(_tmp100*_tmp116 + _tmp100*_tmp118 - _tmp102*_tmp115 - _tmp102*_tmp117 + _tmp103*_tmp116 + _tmp103*_tmp118 - _tmp106*_tmp25 + _tmp106*_tmp29 - _tmp107*_tmp115 - _tmp107*_tmp117 + _tmp111*y0 - _tmp112*y0 + _tmp114*y0 - _tmp114*yf - _tmp119*_tmp39 + _tmp119*_tmp44 + _tmp25*_tmp99 - _tmp29*_tmp99 - _tmp97*y0 + _tmp97*yf) + (1/8)*_tmp113*(2*_tmp10*_tmp105*_tmp11*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp12*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp13*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp14*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp105*_tmp39*_tmp71*x0*xf + 2*_tmp10*_tmp105*_tmp39*_tmp71*y0*yf + 2*_tmp10*_tmp105*_tmp44*_tmp71*x0*xf + 2*_tmp10*_tmp105*_tmp44*_tmp71*y0*yf + 2*_tmp105*_tmp39*x0*xf + 2*_tmp105*_tmp39*y0*yf + 2*_tmp105*_tmp44*x0*xf + 2*_tmp105*_tmp44*y0*yf - _tmp105*_tmp80 - _tmp105*_tmp81 - _tmp105*_tmp82 - _tmp105*_tmp83 + 4*_tmp105*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp105*theta_l_dot*theta_r_dot*y0*yf - _tmp108*_tmp63 - _tmp108*_tmp66 - 4*_tmp108*_tmp78 - _tmp120*_tmp72 - _tmp120 - _tmp121*_tmp72 - _tmp121 - _tmp122*_tmp72 - _tmp122 - _tmp123*_tmp72 - _tmp123 - _tmp124*_tmp72 - _tmp124 - _tmp125*_tmp72 - _tmp125 - _tmp126*_tmp72 - _tmp126 - _tmp127*_tmp72 - _tmp127 - _tmp128*_tmp76 - _tmp128*_tmp77 + 2*_tmp39 + 2*_tmp44 + 4*theta_l_dot*theta_r_dot) + (1/4)*_tmp75*(_tmp27*_tmp59 + _tmp27*_tmp60 + _tmp27*_tmp61 + _tmp27*_tmp62 - _tmp27*_tmp67 - _tmp27*_tmp68 - _tmp27*_tmp69 - _tmp27*_tmp70 - _tmp41*_tmp72 + _tmp41 - _tmp43*_tmp72 + _tmp43 - _tmp45*_tmp72 + _tmp45 - _tmp46*_tmp72 + _tmp46 - _tmp48*_tmp72 - _tmp48 + _tmp49*_tmp72 + _tmp49 + _tmp51*_tmp72 + _tmp51 - _tmp52*_tmp72 - _tmp52 + _tmp54*_tmp72 - _tmp54 + _tmp56*_tmp72 - _tmp56 + _tmp57*_tmp72 - _tmp57 + _tmp58*_tmp72 - _tmp58 + _tmp63*_tmp64 - _tmp63*_tmp65 - _tmp64*_tmp66 + _tmp65*_tmp66)*np.sin(_tmp73) + (1/8)*_tmp75*(-_tmp39*_tmp93 + _tmp39*_tmp94 + _tmp44*_tmp93 - _tmp44*_tmp94 - _tmp59*_tmp72 + _tmp59 - _tmp60*_tmp72 + _tmp60 + _tmp61*_tmp72 - _tmp61 + _tmp62*_tmp72 - _tmp62 + _tmp67*_tmp72 - _tmp67 + _tmp68*_tmp72 - _tmp68 - _tmp69*_tmp72 + _tmp69 - _tmp70*_tmp72 + _tmp70 + _tmp72*_tmp76 - _tmp72*_tmp77 - _tmp72*_tmp80 - _tmp72*_tmp81 + _tmp72*_tmp82 + _tmp72*_tmp83 - _tmp72*_tmp85 + _tmp72*_tmp87 - _tmp72*_tmp88 + _tmp72*_tmp89 + _tmp76 - _tmp77 - _tmp80 - _tmp81 + _tmp82 + _tmp83 + _tmp85 - _tmp87 + _tmp88 - _tmp89 + _tmp90*_tmp91 - _tmp90*_tmp95 - _tmp91*_tmp92 + _tmp92*_tmp95)*np.cos(_tmp73)
    _out[..., 9] = L
    _out[..., 10] = r
    _out[..., 11] = _tmp0*x0 - _tmp0*xf - _tmp3*y0 + _tmp3*yf
    _out[..., 12] = b
    _out[..., 13] = _tmp1*_tmp130 - _tmp1*_tmp16 + _tmp129*_tmp4 - _tmp15*_tmp4 + _tmp17
    _out[..., 22] = _tmp0
    _out[..., 23] = -_tmp3
    _out[..., 24] = _tmp132
    _out[..., 25] = -_tmp132
    _out[..., 30] = _tmp129 - _tmp15 + _tmp8
    _out[..., 31] = _tmp130 - _tmp16 + _tmp9
    _out[..., 32] = _tmp133
    _out[..., 33] = -_tmp133
    # Total ops: 643
    return _out


def _circle_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """circle_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = L**2
    _tmp1 = x0**2
    _tmp2 = xf**2
    _tmp3 = y0**2
    _tmp4 = yf**2
    _tmp5 = x0*xf
    _tmp6 = y0*yf
    _tmp7 = x0 - xf
    _tmp8 = math.cos(phi)
    _tmp9 = 2*L
    _tmp10 = y0 - yf
    _tmp11 = math.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*_tmp9 + _tmp2 + _tmp3 + _tmp4 - 2*_tmp5 - 2*_tmp6 + _tmp7*_tmp8*_tmp9
    _tmp13 = 1/math.sqrt(_tmp12)
    _tmp14 = (1/2)*r
    _tmp15 = _tmp13*_tmp14
    _tmp16 = L*_tmp15
    _tmp17 = 1/b
    _tmp18 = L*_tmp17
    _tmp19 = _tmp18*x0 - _tmp18*xf
    _tmp20 = _tmp11*_tmp15
    _tmp21 = _tmp18*y0
    _tmp22 = _tmp18*yf
    _tmp23 = _tmp21 - _tmp22
    _tmp24 = _tmp15*_tmp8
    _tmp25 = _tmp12**(-3/2)
    _tmp26 = theta_l_dot**2
    _tmp27 = x0*yf
    _tmp28 = _tmp26*_tmp27
    _tmp29 = xf*y0
    _tmp30 = _tmp26*_tmp29
    _tmp31 = theta_r_dot**2
    _tmp32 = _tmp27*_tmp31
    _tmp33 = _tmp29*_tmp31
    _tmp34 = x0*y0
    _tmp35 = theta_l_dot*theta_r_dot
    _tmp36 = 2*_tmp35
    _tmp37 = _tmp34*_tmp36
    _tmp38 = _tmp27*_tmp36
    _tmp39 = _tmp29*_tmp36
    _tmp40 = xf*yf
    _tmp41 = _tmp36*_tmp40
    _tmp42 = _tmp26*_tmp34
    _tmp43 = _tmp26*_tmp40
    _tmp44 = _tmp31*_tmp34
    _tmp45 = _tmp31*_tmp40
    _tmp46 = _tmp26*_tmp3
    _tmp47 = _tmp26*_tmp4
    _tmp48 = _tmp1*_tmp31
    _tmp49 = _tmp2*_tmp31
    _tmp50 = 2*_tmp26
    _tmp51 = _tmp5*_tmp50
    _tmp52 = _tmp50*_tmp6
    _tmp53 = 2*_tmp31
    _tmp54 = _tmp5*_tmp53
    _tmp55 = _tmp53*_tmp6
    _tmp56 = _tmp1*_tmp26
    _tmp57 = _tmp2*_tmp26
    _tmp58 = _tmp3*_tmp31
    _tmp59 = _tmp31*_tmp4
    _tmp60 = 1/b**2
    _tmp61 = _tmp0*_tmp60
    _tmp62 = 2*phi
    _tmp63 = r**2
    _tmp64 = (1/4)*_tmp63
    _tmp65 = 4*_tmp35
    _tmp66 = _tmp5*_tmp65
    _tmp67 = _tmp6*_tmp65
    _tmp68 = _tmp1*_tmp36
    _tmp69 = _tmp2*_tmp36
    _tmp70 = _tmp3*_tmp36
    _tmp71 = _tmp36*_tmp4
    _tmp72 = 4*_tmp21
    _tmp73 = _tmp26*x0
    _tmp74 = 4*_tmp22
    _tmp75 = _tmp26*xf
    _tmp76 = _tmp31*x0
    _tmp77 = _tmp31*xf
    _tmp78 = (1/4)*_tmp17
    _tmp79 = _tmp26*_tmp78
    _tmp80 = (1/2)*yf
    _tmp81 = L*_tmp35
    _tmp82 = _tmp60*_tmp81
    _tmp83 = L*_tmp26
    _tmp84 = _tmp83*y0
    _tmp85 = (1/4)*_tmp60
    _tmp86 = L*_tmp31
    _tmp87 = _tmp86*y0
    _tmp88 = 1/_tmp12
    _tmp89 = _tmp81*_tmp88
    _tmp90 = (1/2)*_tmp88
    _tmp91 = _tmp0*_tmp88
    _tmp92 = _tmp17*_tmp91
    _tmp93 = (1/2)*_tmp92
    _tmp94 = _tmp13*_tmp63
    _tmp95 = _tmp31*_tmp78
    _tmp96 = (1/2)*_tmp82
    _tmp97 = _tmp83*x0
    _tmp98 = _tmp85*xf
    _tmp99 = L*_tmp76
    _tmp100 = _tmp90*xf
    _tmp101 = (1/2)*_tmp92*y0
    _tmp102 = _tmp80*_tmp92
    _tmp103 = _tmp56*_tmp88
    _tmp104 = _tmp57*_tmp88
    _tmp105 = _tmp46*_tmp88
    _tmp106 = _tmp47*_tmp88
    _tmp107 = _tmp48*_tmp88
    _tmp108 = _tmp49*_tmp88
    _tmp109 = _tmp58*_tmp88
    _tmp110 = _tmp59*_tmp88
    _tmp111 = _tmp65*_tmp91
    _tmp112 = _tmp64*m_c
    _tmp113 = I_c*_tmp60
    _tmp114 = I_m*_tmp60
    _tmp115 = _tmp60*d**2
    _tmp116 = I_w + _tmp112*_tmp115 + _tmp112 + _tmp113*_tmp64 + (1/2)*_tmp114*_tmp63 + _tmp63*m_w
    _tmp117 = _tmp64*(-_tmp113 - 2*_tmp114 - _tmp115*m_c + m_c)
    _tmp118 = theta_l_dot - theta_r_dot
    _tmp119 = _tmp85*d*m_c*r**3
    _Phi = [[_tmp16 + _tmp20*(-_tmp19 + y0 - yf) + _tmp24*(_tmp23 + _tmp7), _tmp16 + _tmp20*(_tmp10 + _tmp19) + _tmp24*(-_tmp23 + x0 - xf), ], [_tmp14, _tmp14, ], ]
    _drift = [_tmp11*_tmp94*((1/4)*L*_tmp26*_tmp60*yf + (1/2)*L*_tmp26*_tmp88*yf + (1/4)*L*_tmp31*_tmp60*yf + (1/2)*L*_tmp31*_tmp88*yf + (1/2)*L*_tmp60*theta_l_dot*theta_r_dot*y0 + L*_tmp88*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp17*_tmp26*_tmp88*xf + (1/2)*_tmp0*_tmp17*_tmp31*_tmp88*x0 + (1/4)*_tmp17*_tmp26*x0 + (1/4)*_tmp17*_tmp31*xf - _tmp26*_tmp93*x0 - _tmp76*_tmp78 - _tmp77*_tmp93 - _tmp79*xf - _tmp80*_tmp82 - _tmp84*_tmp85 - _tmp84*_tmp90 - _tmp85*_tmp87 - _tmp87*_tmp90 - _tmp89*y0) + (1/8)*_tmp25*_tmp63*(-_tmp46*_tmp61 + _tmp46 - _tmp47*_tmp61 + _tmp47 + _tmp48*_tmp61 - _tmp48 + _tmp49*_tmp61 - _tmp49 - _tmp51*_tmp61 + _tmp51 + _tmp52*_tmp61 - _tmp52 - _tmp54*_tmp61 + _tmp54 + _tmp55*_tmp61 - _tmp55 + _tmp56*_tmp61 - _tmp56 + _tmp57*_tmp61 - _tmp57 - _tmp58*_tmp61 + _tmp58 - _tmp59*_tmp61 + _tmp59 + _tmp61*_tmp66 - _tmp61*_tmp67 - _tmp61*_tmp68 - _tmp61*_tmp69 + _tmp61*_tmp70 + _tmp61*_tmp71 + _tmp66 - _tmp67 - _tmp68 - _tmp69 + _tmp70 + _tmp71 + _tmp72*_tmp73 - _tmp72*_tmp75 - _tmp72*_tmp76 + _tmp72*_tmp77 - _tmp73*_tmp74 + _tmp74*_tmp75 + _tmp74*_tmp76 - _tmp74*_tmp77)*math.cos(_tmp62) + _tmp25*_tmp64*(_tmp18*_tmp46 + _tmp18*_tmp47 + _tmp18*_tmp48 + _tmp18*_tmp49 + _tmp18*_tmp51 - _tmp18*_tmp52 - _tmp18*_tmp54 + _tmp18*_tmp55 - _tmp18*_tmp56 - _tmp18*_tmp57 - _tmp18*_tmp58 - _tmp18*_tmp59 - _tmp28*_tmp61 + _tmp28 - _tmp30*_tmp61 + _tmp30 - _tmp32*_tmp61 + _tmp32 - _tmp33*_tmp61 + _tmp33 - _tmp37*_tmp61 - _tmp37 + _tmp38*_tmp61 + _tmp38 + _tmp39*_tmp61 + _tmp39 - _tmp41*_tmp61 - _tmp41 + _tmp42*_tmp61 - _tmp42 + _tmp43*_tmp61 - _tmp43 + _tmp44*_tmp61 - _tmp44 + _tmp45*_tmp61 - _tmp45)*math.sin(_tmp62) + _tmp8*_tmp94*(_tmp100*_tmp83 + _tmp100*_tmp86 + _tmp101*_tmp26 - _tmp101*_tmp31 - _tmp102*_tmp26 + _tmp102*_tmp31 - _tmp79*y0 + _tmp79*yf + _tmp83*_tmp98 - _tmp85*_tmp97 - _tmp85*_tmp99 + _tmp86*_tmp98 - _tmp89*x0 + _tmp89*xf - _tmp90*_tmp97 - _tmp90*_tmp99 + _tmp95*y0 - _tmp95*yf + _tmp96*x0 - _tmp96*xf) + (1/8)*_tmp94*(2*_tmp0*_tmp1*_tmp60*_tmp88*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp2*_tmp60*_tmp88*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp26*_tmp60*_tmp88*x0*xf + 2*_tmp0*_tmp26*_tmp60*_tmp88*y0*yf + 2*_tmp0*_tmp3*_tmp60*_tmp88*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp31*_tmp60*_tmp88*x0*xf + 2*_tmp0*_tmp31*_tmp60*_tmp88*y0*yf + 2*_tmp0*_tmp4*_tmp60*_tmp88*theta_l_dot*theta_r_dot - _tmp103*_tmp61 - _tmp103 - _tmp104*_tmp61 - _tmp104 - _tmp105*_tmp61 - _tmp105 - _tmp106*_tmp61 - _tmp106 - _tmp107*_tmp61 - _tmp107 - _tmp108*_tmp61 - _tmp108 - _tmp109*_tmp61 - _tmp109 - _tmp110*_tmp61 - _tmp110 - _tmp111*_tmp5*_tmp60 - _tmp111*_tmp6*_tmp60 - _tmp111 + 2*_tmp26*_tmp88*x0*xf + 2*_tmp26*_tmp88*y0*yf + 2*_tmp26 + 2*_tmp31*_tmp88*x0*xf + 2*_tmp31*_tmp88*y0*yf + 2*_tmp31 - _tmp50*_tmp91 - _tmp53*_tmp91 - _tmp68*_tmp88 - _tmp69*_tmp88 - _tmp70*_tmp88 - _tmp71*_tmp88 + 4*_tmp88*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp88*theta_l_dot*theta_r_dot*y0*yf + 4*theta_l_dot*theta_r_dot), 0, ]
    _Mr = [[_tmp116, _tmp117, ], [_tmp117, _tmp116, ], ]
    _Vr = [-_tmp118*_tmp119*theta_l_dot, _tmp118*_tmp119*theta_r_dot, ]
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


def circle_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (120)
    _tmp0 = L**2
    _tmp1 = x0**2
    _tmp2 = xf**2
    _tmp3 = y0**2
    _tmp4 = yf**2
    _tmp5 = x0*xf
    _tmp6 = y0*yf
    _tmp7 = x0 - xf
    _tmp8 = np.cos(phi)
    _tmp9 = 2*L
    _tmp10 = y0 - yf
    _tmp11 = np.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*_tmp9 + _tmp2 + _tmp3 + _tmp4 - 2*_tmp5 - 2*_tmp6 + _tmp7*_tmp8*_tmp9
    _tmp13 = 1/np.sqrt(_tmp12)
    _tmp14 = (1/2)*r
    _tmp15 = _tmp13*_tmp14
    _tmp16 = L*_tmp15
    _tmp17 = 1/b
    _tmp18 = L*_tmp17
    _tmp19 = _tmp18*x0 - _tmp18*xf
    _tmp20 = _tmp11*_tmp15
    _tmp21 = _tmp18*y0
    _tmp22 = _tmp18*yf
    _tmp23 = _tmp21 - _tmp22
    _tmp24 = _tmp15*_tmp8
    _tmp25 = _tmp12**(-3/2)
    _tmp26 = theta_l_dot**2
    _tmp27 = x0*yf
    _tmp28 = _tmp26*_tmp27
    _tmp29 = xf*y0
    _tmp30 = _tmp26*_tmp29
    _tmp31 = theta_r_dot**2
    _tmp32 = _tmp27*_tmp31
    _tmp33 = _tmp29*_tmp31
    _tmp34 = x0*y0
    _tmp35 = theta_l_dot*theta_r_dot
    _tmp36 = 2*_tmp35
    _tmp37 = _tmp34*_tmp36
    _tmp38 = _tmp27*_tmp36
    _tmp39 = _tmp29*_tmp36
    _tmp40 = xf*yf
    _tmp41 = _tmp36*_tmp40
    _tmp42 = _tmp26*_tmp34
    _tmp43 = _tmp26*_tmp40
    _tmp44 = _tmp31*_tmp34
    _tmp45 = _tmp31*_tmp40
    _tmp46 = _tmp26*_tmp3
    _tmp47 = _tmp26*_tmp4
    _tmp48 = _tmp1*_tmp31
    _tmp49 = _tmp2*_tmp31
    _tmp50 = 2*_tmp26
    _tmp51 = _tmp5*_tmp50
    _tmp52 = _tmp50*_tmp6
    _tmp53 = 2*_tmp31
    _tmp54 = _tmp5*_tmp53
    _tmp55 = _tmp53*_tmp6
    _tmp56 = _tmp1*_tmp26
    _tmp57 = _tmp2*_tmp26
    _tmp58 = _tmp3*_tmp31
    _tmp59 = _tmp31*_tmp4
    _tmp60 = 1/b**2
    _tmp61 = _tmp0*_tmp60
    _tmp62 = 2*phi
    _tmp63 = r**2
    _tmp64 = (1/4)*_tmp63
    _tmp65 = 4*_tmp35
    _tmp66 = _tmp5*_tmp65
    _tmp67 = _tmp6*_tmp65
    _tmp68 = _tmp1*_tmp36
    _tmp69 = _tmp2*_tmp36
    _tmp70 = _tmp3*_tmp36
    _tmp71 = _tmp36*_tmp4
    _tmp72 = 4*_tmp21
    _tmp73 = _tmp26*x0
    _tmp74 = 4*_tmp22
    _tmp75 = _tmp26*xf
    _tmp76 = _tmp31*x0
    _tmp77 = _tmp31*xf
    _tmp78 = (1/4)*_tmp17
    _tmp79 = _tmp26*_tmp78
    _tmp80 = (1/2)*yf
    _tmp81 = L*_tmp35
    _tmp82 = _tmp60*_tmp81
    _tmp83 = L*_tmp26
    _tmp84 = _tmp83*y0
    _tmp85 = (1/4)*_tmp60
    _tmp86 = L*_tmp31
    _tmp87 = _tmp86*y0
    _tmp88 = 1/_tmp12
    _tmp89 = _tmp81*_tmp88
    _tmp90 = (1/2)*_tmp88
    _tmp91 = _tmp0*_tmp88
    _tmp92 = _tmp17*_tmp91
    _tmp93 = (1/2)*_tmp92
    _tmp94 = _tmp13*_tmp63
    _tmp95 = _tmp31*_tmp78
    _tmp96 = (1/2)*_tmp82
    _tmp97 = _tmp83*x0
    _tmp98 = _tmp85*xf
    _tmp99 = L*_tmp76
    _tmp100 = _tmp90*xf
    _tmp101 = (1/2)*_tmp92*y0
    _tmp102 = _tmp80*_tmp92
    _tmp103 = _tmp56*_tmp88
    _tmp104 = _tmp57*_tmp88
    _tmp105 = _tmp46*_tmp88
    _tmp106 = _tmp47*_tmp88
    _tmp107 = _tmp48*_tmp88
    _tmp108 = _tmp49*_tmp88
    _tmp109 = _tmp58*_tmp88
    _tmp110 = _tmp59*_tmp88
    _tmp111 = _tmp65*_tmp91
    _tmp112 = _tmp64*m_c
    _tmp113 = I_c*_tmp60
    _tmp114 = I_m*_tmp60
    _tmp115 = _tmp60*d**2
    _tmp116 = I_w + _tmp112*_tmp115 + _tmp112 + _tmp113*_tmp64 + (1/2)*_tmp114*_tmp63 + _tmp63*m_w
    _tmp117 = _tmp64*(-_tmp113 - 2*_tmp114 - _tmp115*m_c + m_c)
    _tmp118 = theta_l_dot - theta_r_dot
    _tmp119 = _tmp85*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp16 + _tmp20*(-_tmp19 + y0 - yf) + _tmp24*(_tmp23 + _tmp7)
    _Phi[..., 0, 1] = _tmp16 + _tmp20*(_tmp10 + _tmp19) + _tmp24*(-_tmp23 + x0 - xf)
    _Phi[..., 1, 0] = _tmp14
    _Phi[..., 1, 1] = _tmp14
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp11*_tmp94*((1/4)*L*_tmp26*_tmp60*yf + (1/2)*L*_tmp26*_tmp88*yf + (1/4)*L*_tmp31*_tmp60*yf + (1/2)*L*_tmp31*_tmp88*yf + (1/2)*L*_tmp60*theta_l_dot*theta_r_dot*y0 + L*_tmp88*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp17*_tmp26*_tmp88*xf + (1/2)*_tmp0*_tmp17*_tmp31*_tmp88*x0 + (1/4)*_tmp17*_tmp26*x0 + (1/4)*_tmp17*_tmp31*xf - _tmp26*_tmp93*x0 - _tmp76*_tmp78 - _tmp77*_tmp93 - _tmp79*xf - _tmp80*_tmp82 - _tmp84*_tmp85 - _tmp84*_tmp90 - _tmp85*_tmp87 - _tmp87*_tmp90 - _tmp89*y0) + (1/8)*_tmp25*_tmp63*(-_tmp46*_tmp61 + _tmp46 - _tmp47*_tmp61 + _tmp47 + _tmp48*_tmp61 - _tmp48 + _tmp49*_tmp61 - _tmp49 - _tmp51*_tmp61 + _tmp51 + _tmp52*_tmp61 - _tmp52 - _tmp54*_tmp61 + _tmp54 + _tmp55*_tmp61 - _tmp55 + _tmp56*_tmp61 - _tmp56 + _tmp57*_tmp61 - _tmp57 - _tmp58*_tmp61 + _tmp58 - _tmp59*_tmp61 + _tmp59 + _tmp61*_tmp66 - _tmp61*_tmp67 - _tmp61*_tmp68 - _tmp61*_tmp69 + _tmp61*_tmp70 + _tmp61*_tmp71 + _tmp66 - _tmp67 - _tmp68 - _tmp69 + _tmp70 + _tmp71 + _tmp72*_tmp73 - _tmp72*_tmp75 - _tmp72*_tmp76 + _tmp72*_tmp77 - _tmp73*_tmp74 + _tmp74*_tmp75 + _tmp74*_tmp76 - _tmp74*_tmp77)*np.cos(_tmp62) + _tmp25*_tmp64*(_tmp18*_tmp46 + _tmp18*_tmp47 + _tmp18*_tmp48 + _tmp18*_tmp49 + _tmp18*_tmp51 - _tmp18*_tmp52 - _tmp18*_tmp54 + _tmp18*_tmp55 - _tmp18*_tmp56 - _tmp18*_tmp57 - _tmp18*_tmp58 - _tmp18*_tmp59 - _tmp28*_tmp61 + _tmp28 - _tmp30*_tmp61 + _tmp30 - _tmp32*_tmp61 + _tmp32 - _tmp33*_tmp61 + _tmp33 - _tmp37*_tmp61 - _tmp37 + _tmp38*_tmp61 + _tmp38 + _tmp39*_tmp61 + _tmp39 - _tmp41*_tmp61 - _tmp41 + _tmp42*_tmp61 - _tmp42 + _tmp43*_tmp61 - _tmp43 + _tmp44*_tmp61 - _tmp44 + _tmp45*_tmp61 - _tmp45)*np.sin(_tmp62) + _tmp8*_tmp94*(_tmp100*_tmp83 + _tmp100*_tmp86 + _tmp101*_tmp26 - _tmp101*_tmp31 - _tmp102*_tmp26 + _tmp102*_tmp31 - _tmp79*y0 + _tmp79*yf + _tmp83*_tmp98 - _tmp85*_tmp97 - _tmp85*_tmp99 + _tmp86*_tmp98 - _tmp89*x0 + _tmp89*xf - _tmp90*_tmp97 - _tmp90*_tmp99 + _tmp95*y0 - _tmp95*yf + _tmp96*x0 - _tmp96*xf) + (1/8)*_tmp94*(2*_tmp0*_tmp1*_tmp60*_tmp88*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp2*_tmp60*_tmp88*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp26*_tmp60*_tmp88*x0*xf + 2*_tmp0*_tmp26*_tmp60*_tmp88*y0*yf + 2*_tmp0*_tmp3*_tmp60*_tmp88*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp31*_tmp60*_tmp88*x0*xf + 2*_tmp0*_tmp31*_tmp60*_tmp88*y0*yf + 2*_tmp0*_tmp4*_tmp60*_tmp88*theta_l_dot*theta_r_dot - _tmp103*_tmp61 - _tmp103 - _tmp104*_tmp61 - _tmp104 - _tmp105*_tmp61 - _tmp105 - _tmp106*_tmp61 - _tmp106 - _tmp107*_tmp61 - _tmp107 - _tmp108*_tmp61 - _tmp108 - _tmp109*_tmp61 - _tmp109 - _tmp110*_tmp61 - _tmp110 - _tmp111*_tmp5*_tmp60 - _tmp111*_tmp6*_tmp60 - _tmp111 + 2*_tmp26*_tmp88*x0*xf + 2*_tmp26*_tmp88*y0*yf + 2*_tmp26 + 2*_tmp31*_tmp88*x0*xf + 2*_tmp31*_tmp88*y0*yf + 2*_tmp31 - _tmp50*_tmp91 - _tmp53*_tmp91 - _tmp68*_tmp88 - _tmp69*_tmp88 - _tmp70*_tmp88 - _tmp71*_tmp88 + 4*_tmp88*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp88*theta_l_dot*theta_r_dot*y0*yf + 4*theta_l_dot*theta_r_dot)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp116
    _Mr[..., 0, 1] = _tmp117
    _Mr[..., 1, 0] = _tmp117
    _Mr[..., 1, 1] = _tmp116
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp118*_tmp119*theta_l_dot
    _Vr[..., 1] = _tmp118*_tmp119*theta_r_dot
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
    # Total ops: 572
    return _out


def _line_output_single(_q, _eta, _c, _p):
    """line_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    _out = [_tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C), _tmp3*(theta_l_dot + theta_r_dot), _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8), ]
    return _out


def line_output(q, eta, c, p):
    """Distance to a straight line and forward speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (10)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out[..., 1] = _tmp3*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8)
    # Total ops: 41
    return _out


def _line_decoupling_single(_q, _eta, _c, _p):
    """line_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/math.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*math.sin(phi)
    _out = [[_tmp4*(A + _tmp1) + _tmp6*(B - _tmp5), _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5), ], [_tmp2, _tmp2, ], ]
    return _out


def line_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (line).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (7)
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/np.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out[..., 0, 1] = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    # Total ops: 24
    return _out


def _line_drift_single(_q, _eta, _c, _p):
    """line_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_r_dot**2
    _tmp1 = A*_tmp0
    _tmp2 = theta_l_dot**2
    _tmp3 = B*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = (1/4)*_tmp4*r**2/math.sqrt(A**2 + B**2)
    _out = [_tmp6*(A*_tmp2 + 2*B*L*_tmp4*theta_l_dot*theta_r_dot - B*_tmp0*_tmp5 - _tmp1 - _tmp3*_tmp5)*math.sin(phi) + _tmp6*(2*A*L*_tmp4*theta_l_dot*theta_r_dot - A*_tmp2*_tmp5 + B*_tmp0 - _tmp1*_tmp5 - _tmp3)*math.cos(phi), 0, ]
    return _out


def line_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (line).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (7)
    _tmp0 = theta_r_dot**2
    _tmp1 = A*_tmp0
    _tmp2 = theta_l_dot**2
    _tmp3 = B*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = (1/4)*_tmp4*r**2/np.sqrt(A**2 + B**2)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp6*(A*_tmp2 + 2*B*L*_tmp4*theta_l_dot*theta_r_dot - B*_tmp0*_tmp5 - _tmp1 - _tmp3*_tmp5)*np.sin(phi) + _tmp6*(2*A*L*_tmp4*theta_l_dot*theta_r_dot - A*_tmp2*_tmp5 + B*_tmp0 - _tmp1*_tmp5 - _tmp3)*np.cos(phi)
    # Total ops: 48
    return _out


def _line_det_decoupling_single(_q, _eta, _c, _p):
    """line_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _out = [-1/2*L*r**2*(A*math.sin(phi) - B*math.cos(phi))/(b*math.sqrt(A**2 + B**2)), ]
    return _out


def line_det_decoupling(q, eta, c, p):
    """Det Phi (line).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -1/2*L*r**2*(A*np.sin(phi) - B*np.cos(phi))/(b*np.sqrt(A**2 + B**2))
    # Total ops: 17
    return _out[..., 0]


def _line_det_factors_single(_q, _eta, _c, _p):
    """line_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _out = [L, r, A*math.sin(phi) - B*math.cos(phi), b, A**2 + B**2, ]
    return _out


def line_det_factors(q, eta, c, p):
    """Factors of det Phi (line), ordered as the manifest's singular_set.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = L
    _out[..., 1] = r
    _out[..., 2] = A*np.sin(phi) - B*np.cos(phi)
    _out[..., 3] = b
    _out[..., 4] = A**2 + B**2
    # Total ops: 8
    return _out


def _line_det_factors_D_q_single(_q, _eta, _c, _p):
    """line_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r*(A*math.cos(phi) + B*math.sin(phi))/b
    _out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, _tmp0, -_tmp0, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return _out


def line_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (line) with respect to q.

    Returns shape (..., 5, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (1)
    _tmp0 = (1/2)*r*(A*np.cos(phi) + B*np.sin(phi))/b
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 2, 2] = _tmp0
    _out[..., 2, 3] = -_tmp0
    # Total ops: 9
    return _out


def _line_tracking_terms_single(_q, _eta, _c, _p):
    """line_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A**2 + B**2
    _tmp1 = 1/math.sqrt(_tmp0)
    _tmp2 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp4 = (1/2)*r
    _tmp5 = A*theta_l_dot
    _tmp6 = A*theta_r_dot
    _tmp7 = B*theta_r_dot
    _tmp8 = 1/b
    _tmp9 = L*_tmp8
    _tmp10 = B*theta_l_dot
    _tmp11 = _tmp1*_tmp4
    _tmp12 = _tmp11*_tmp2
    _tmp13 = _tmp11*_tmp3
    _tmp14 = B*_tmp9
    _tmp15 = A*_tmp9
    _tmp16 = theta_r_dot**2
    _tmp17 = A*_tmp16
    _tmp18 = theta_l_dot**2
    _tmp19 = B*_tmp18
    _tmp20 = (1/4)*_tmp1*_tmp8*r**2
    _tmp21 = _tmp4*_tmp8*(A*_tmp2 + B*_tmp3)
    _out = [_tmp1*(A*(L*_tmp2 + x0) + B*(L*_tmp3 + y0) + C), _tmp4*(theta_l_dot + theta_r_dot), _tmp12*(-_tmp10*_tmp9 + _tmp5 + _tmp6 + _tmp7*_tmp9) + _tmp13*(_tmp10 + _tmp5*_tmp9 - _tmp6*_tmp9 + _tmp7), _tmp12*(A + _tmp14) + _tmp13*(B - _tmp15), _tmp12*(A - _tmp14) + _tmp13*(B + _tmp15), _tmp4, _tmp4, _tmp2*_tmp20*(2*A*L*_tmp8*theta_l_dot*theta_r_dot - A*_tmp18*_tmp9 + B*_tmp16 - _tmp17*_tmp9 - _tmp19) + _tmp20*_tmp3*(A*_tmp18 + 2*B*L*_tmp8*theta_l_dot*theta_r_dot - B*_tmp16*_tmp9 - _tmp17 - _tmp19*_tmp9), 0, L, r, A*_tmp3 - B*_tmp2, b, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp21, -_tmp21, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return _out


def line_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line).

    Returns shape (..., 34).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_tracking_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (22)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = (1/2)*r
    _tmp5 = A*theta_l_dot
    _tmp6 = A*theta_r_dot
    _tmp7 = B*theta_r_dot
    _tmp8 = 1/b
    _tmp9 = L*_tmp8
    _tmp10 = B*theta_l_dot
    _tmp11 = _tmp1*_tmp4
    _tmp12 = _tmp11*_tmp2
    _tmp13 = _tmp11*_tmp3
    _tmp14 = B*_tmp9
    _tmp15 = A*_tmp9
    _tmp16 = theta_r_dot**2
    _tmp17 = A*_tmp16
    _tmp18 = theta_l_dot**2
    _tmp19 = B*_tmp18
    _tmp20 = (1/4)*_tmp1*_tmp8*r**2
    _tmp21 = _tmp4*_tmp8*(A*_tmp2 + B*_tmp3)
    # Outputs
    _out = np.zeros(_batch + (34,))
    _out[..., 0] = _tmp1*(A*(L*_tmp2 + x0) + B*(L*_tmp3 + y0) + C)
    _out[..., 1] = _tmp4*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp12*(-_tmp10*_tmp9 + _tmp5 + _tmp6 + _tmp7*_tmp9) + _tmp13*(_tmp10 + _tmp5*_tmp9 - _tmp6*_tmp9 + _tmp7)
    _out[..., 3] = _tmp12*(A + _tmp14) + _tmp13*(B - _tmp15)
    _out[..., 4] = _tmp12*(A - _tmp14) + _tmp13*(B + _tmp15)
    _out[..., 5] = _tmp4
    _out[..., 6] = _tmp4
    _out[..., 7] = _tmp2*_tmp20*(2*A*L*_tmp8*theta_l_dot*theta_r_dot - A*_tmp18*_tmp9 + B*_tmp16 - _tmp17*_tmp9 - _tmp19) + _tmp20*_tmp3*(A*_tmp18 + 2*B*L*_tmp8*theta_l_dot*theta_r_dot - B*_tmp16*_tmp9 - _tmp17 - _tmp19*_tmp9)
    _out[..., 9] = L
    _out[..., 10] = r
    _out[..., 11] = A*_tmp3 - B*_tmp2
    _out[..., 12] = b
    _out[..., 13] = _tmp0
    _out[..., 24] = _tmp21
    _out[..., 25] = -_tmp21
    # Total ops: 102
    return _out


def _line_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = math.cos(phi)
    _tmp4 = 1/math.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = math.sin(phi)
    _tmp10 = _tmp6*_tmp9
    _tmp11 = theta_r_dot**2
    _tmp12 = A*_tmp11
    _tmp13 = theta_l_dot**2
    _tmp14 = B*_tmp13
    _tmp15 = r**2
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp0*_tmp16*_tmp4
    _tmp18 = _tmp16*m_c
    _tmp19 = 1/b**2
    _tmp20 = I_c*_tmp19
    _tmp21 = I_m*_tmp19
    _tmp22 = _tmp19*d**2
    _tmp23 = I_w + (1/2)*_tmp15*_tmp21 + _tmp15*m_w + _tmp16*_tmp20 + _tmp18*_tmp22 + _tmp18
    _tmp24 = _tmp16*(-_tmp20 - 2*_tmp21 - _tmp22*m_c + m_c)
    _tmp25 = theta_l_dot - theta_r_dot
    _tmp26 = (1/4)*_tmp19*d*m_c*r**3
    _Phi = [[_tmp10*(B - _tmp8) + _tmp7*(A + _tmp2), _tmp10*(B + _tmp8) + _tmp7*(A - _tmp2), ], [_tmp5, _tmp5, ], ]
    _drift = [_tmp17*_tmp3*(2*A*L*_tmp0*theta_l_dot*theta_r_dot - A*_tmp1*_tmp13 + B*_tmp11 - _tmp1*_tmp12 - _tmp14) + _tmp17*_tmp9*(A*_tmp13 + 2*B*L*_tmp0*theta_l_dot*theta_r_dot - B*_tmp1*_tmp11 - _tmp1*_tmp14 - _tmp12), 0, ]
    _Mr = [[_tmp23, _tmp24, ], [_tmp24, _tmp23, ], ]
    _Vr = [-_tmp25*_tmp26*theta_l_dot, _tmp25*_tmp26*theta_r_dot, ]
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


def line_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (27)
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = np.cos(phi)
    _tmp4 = 1/np.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = np.sin(phi)
    _tmp10 = _tmp6*_tmp9
    _tmp11 = theta_r_dot**2
    _tmp12 = A*_tmp11
    _tmp13 = theta_l_dot**2
    _tmp14 = B*_tmp13
    _tmp15 = r**2
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp0*_tmp16*_tmp4
    _tmp18 = _tmp16*m_c
    _tmp19 = 1/b**2
    _tmp20 = I_c*_tmp19
    _tmp21 = I_m*_tmp19
    _tmp22 = _tmp19*d**2
    _tmp23 = I_w + (1/2)*_tmp15*_tmp21 + _tmp15*m_w + _tmp16*_tmp20 + _tmp18*_tmp22 + _tmp18
    _tmp24 = _tmp16*(-_tmp20 - 2*_tmp21 - _tmp22*m_c + m_c)
    _tmp25 = theta_l_dot - theta_r_dot
    _tmp26 = (1/4)*_tmp19*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp10*(B - _tmp8) + _tmp7*(A + _tmp2)
    _Phi[..., 0, 1] = _tmp10*(B + _tmp8) + _tmp7*(A - _tmp2)
    _Phi[..., 1, 0] = _tmp5
    _Phi[..., 1, 1] = _tmp5
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp17*_tmp3*(2*A*L*_tmp0*theta_l_dot*theta_r_dot - A*_tmp1*_tmp13 + B*_tmp11 - _tmp1*_tmp12 - _tmp14) + _tmp17*_tmp9*(A*_tmp13 + 2*B*L*_tmp0*theta_l_dot*theta_r_dot - B*_tmp1*_tmp11 - _tmp1*_tmp14 - _tmp12)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp23
    _Mr[..., 0, 1] = _tmp24
    _Mr[..., 1, 0] = _tmp24
    _Mr[..., 1, 1] = _tmp23
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp25*_tmp26*theta_l_dot
    _Vr[..., 1] = _tmp25*_tmp26*theta_r_dot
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
    # Total ops: 99
    return _out


def _circle_modified_output_single(_q, _eta, _c, _p):
    """circle_modified_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/math.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1, L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0), ]
    return _out


def circle_modified_output(q, eta, c, p):
    """Distance to a circle and modified speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/np.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1
    _out[..., 2] = L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0)
    # Total ops: 95
    return _out


def _circle_modified_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/math.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    _tmp13 = a1*a2
    _out = [[_tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7, _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7, ], [_tmp5*(-_tmp13 + a1 + a2), _tmp5*(_tmp13 + a1 - a2), ], ]
    return _out


def circle_modified_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (circle_modified).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (14)
    _tmp0 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/np.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    _tmp13 = a1*a2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7
    _out[..., 0, 1] = _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7
    _out[..., 1, 0] = _tmp5*(-_tmp13 + a1 + a2)
    _out[..., 1, 1] = _tmp5*(_tmp13 + a1 - a2)
    # Total ops: 61
    return _out


def _circle_modified_drift_single(_q, _eta, _c, _p):
    """circle_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_l_dot**2
    _tmp1 = x0*yf
    _tmp2 = _tmp0*_tmp1
    _tmp3 = xf*y0
    _tmp4 = _tmp0*_tmp3
    _tmp5 = theta_r_dot**2
    _tmp6 = _tmp1*_tmp5
    _tmp7 = _tmp3*_tmp5
    _tmp8 = x0*y0
    _tmp9 = theta_l_dot*theta_r_dot
    _tmp10 = 2*_tmp9
    _tmp11 = _tmp10*_tmp8
    _tmp12 = _tmp1*_tmp10
    _tmp13 = _tmp10*_tmp3
    _tmp14 = xf*yf
    _tmp15 = _tmp10*_tmp14
    _tmp16 = _tmp0*_tmp8
    _tmp17 = _tmp0*_tmp14
    _tmp18 = _tmp5*_tmp8
    _tmp19 = _tmp14*_tmp5
    _tmp20 = y0**2
    _tmp21 = _tmp0*_tmp20
    _tmp22 = 1/b
    _tmp23 = L*_tmp22
    _tmp24 = yf**2
    _tmp25 = _tmp0*_tmp24
    _tmp26 = x0**2
    _tmp27 = _tmp26*_tmp5
    _tmp28 = xf**2
    _tmp29 = _tmp28*_tmp5
    _tmp30 = 2*_tmp0
    _tmp31 = x0*xf
    _tmp32 = _tmp30*_tmp31
    _tmp33 = y0*yf
    _tmp34 = _tmp30*_tmp33
    _tmp35 = 2*_tmp5
    _tmp36 = _tmp31*_tmp35
    _tmp37 = _tmp33*_tmp35
    _tmp38 = _tmp0*_tmp26
    _tmp39 = _tmp0*_tmp28
    _tmp40 = _tmp20*_tmp5
    _tmp41 = _tmp24*_tmp5
    _tmp42 = L**2
    _tmp43 = 1/b**2
    _tmp44 = _tmp42*_tmp43
    _tmp45 = 2*phi
    _tmp46 = r**2
    _tmp47 = math.cos(phi)
    _tmp48 = 2*L
    _tmp49 = math.sin(phi)
    _tmp50 = _tmp20 + _tmp24 + _tmp26 + _tmp28 - 2*_tmp31 - 2*_tmp33 + _tmp42 + _tmp47*_tmp48*(x0 - xf) + _tmp48*_tmp49*(y0 - yf)
    _tmp51 = _tmp46/_tmp50**(3/2)
    _tmp52 = 4*_tmp9
    _tmp53 = _tmp31*_tmp52
    _tmp54 = _tmp33*_tmp52
    _tmp55 = _tmp10*_tmp26
    _tmp56 = _tmp10*_tmp28
    _tmp57 = _tmp10*_tmp20
    _tmp58 = _tmp10*_tmp24
    _tmp59 = 4*_tmp23
    _tmp60 = (1/4)*_tmp22
    _tmp61 = _tmp0*_tmp60
    _tmp62 = _tmp5*x0
    _tmp63 = (1/2)*yf
    _tmp64 = L*_tmp9
    _tmp65 = _tmp43*_tmp64
    _tmp66 = L*_tmp0
    _tmp67 = _tmp66*y0
    _tmp68 = (1/4)*_tmp43
    _tmp69 = L*_tmp5
    _tmp70 = _tmp69*y0
    _tmp71 = 1/_tmp50
    _tmp72 = _tmp64*_tmp71
    _tmp73 = (1/2)*_tmp71
    _tmp74 = _tmp42*_tmp71
    _tmp75 = _tmp22*_tmp74
    _tmp76 = (1/2)*_tmp75
    _tmp77 = _tmp46/math.sqrt(_tmp50)
    _tmp78 = _tmp5*_tmp60
    _tmp79 = (1/2)*_tmp65
    _tmp80 = _tmp66*x0
    _tmp81 = _tmp68*xf
    _tmp82 = L*_tmp62
    _tmp83 = _tmp73*xf
    _tmp84 = (1/2)*_tmp75*y0
    _tmp85 = _tmp63*_tmp75
    _tmp86 = _tmp38*_tmp71
    _tmp87 = _tmp39*_tmp71
    _tmp88 = _tmp21*_tmp71
    _tmp89 = _tmp25*_tmp71
    _tmp90 = _tmp27*_tmp71
    _tmp91 = _tmp29*_tmp71
    _tmp92 = _tmp40*_tmp71
    _tmp93 = _tmp41*_tmp71
    _tmp94 = _tmp52*_tmp74
    _out = [_tmp47*_tmp77*(_tmp0*_tmp84 - _tmp0*_tmp85 - _tmp5*_tmp84 + _tmp5*_tmp85 - _tmp61*y0 + _tmp61*yf + _tmp66*_tmp81 + _tmp66*_tmp83 - _tmp68*_tmp80 - _tmp68*_tmp82 + _tmp69*_tmp81 + _tmp69*_tmp83 - _tmp72*x0 + _tmp72*xf - _tmp73*_tmp80 - _tmp73*_tmp82 + _tmp78*y0 - _tmp78*yf + _tmp79*x0 - _tmp79*xf) + _tmp49*_tmp77*((1/4)*L*_tmp0*_tmp43*yf + (1/2)*L*_tmp0*_tmp71*yf + (1/4)*L*_tmp43*_tmp5*yf + (1/2)*L*_tmp43*theta_l_dot*theta_r_dot*y0 + (1/2)*L*_tmp5*_tmp71*yf + L*_tmp71*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp22*_tmp42*_tmp71*xf + (1/4)*_tmp0*_tmp22*x0 - _tmp0*_tmp76*x0 + (1/2)*_tmp22*_tmp42*_tmp5*_tmp71*x0 + (1/4)*_tmp22*_tmp5*xf - _tmp5*_tmp76*xf - _tmp60*_tmp62 - _tmp61*xf - _tmp63*_tmp65 - _tmp67*_tmp68 - _tmp67*_tmp73 - _tmp68*_tmp70 - _tmp70*_tmp73 - _tmp72*y0) + (1/4)*_tmp51*(-_tmp11*_tmp44 - _tmp11 + _tmp12*_tmp44 + _tmp12 + _tmp13*_tmp44 + _tmp13 - _tmp15*_tmp44 - _tmp15 + _tmp16*_tmp44 - _tmp16 + _tmp17*_tmp44 - _tmp17 + _tmp18*_tmp44 - _tmp18 + _tmp19*_tmp44 - _tmp19 - _tmp2*_tmp44 + _tmp2 + _tmp21*_tmp23 + _tmp23*_tmp25 + _tmp23*_tmp27 + _tmp23*_tmp29 + _tmp23*_tmp32 - _tmp23*_tmp34 - _tmp23*_tmp36 + _tmp23*_tmp37 - _tmp23*_tmp38 - _tmp23*_tmp39 - _tmp23*_tmp40 - _tmp23*_tmp41 - _tmp4*_tmp44 + _tmp4 - _tmp44*_tmp6 - _tmp44*_tmp7 + _tmp6 + _tmp7)*math.sin(_tmp45) + (1/8)*_tmp51*(_tmp16*_tmp59 + _tmp17*_tmp59 - _tmp18*_tmp59 - _tmp19*_tmp59 - _tmp2*_tmp59 - _tmp21*_tmp44 + _tmp21 - _tmp25*_tmp44 + _tmp25 + _tmp27*_tmp44 - _tmp27 + _tmp29*_tmp44 - _tmp29 - _tmp32*_tmp44 + _tmp32 + _tmp34*_tmp44 - _tmp34 - _tmp36*_tmp44 + _tmp36 + _tmp37*_tmp44 - _tmp37 + _tmp38*_tmp44 - _tmp38 + _tmp39*_tmp44 - _tmp39 - _tmp4*_tmp59 - _tmp40*_tmp44 + _tmp40 - _tmp41*_tmp44 + _tmp41 + _tmp44*_tmp53 - _tmp44*_tmp54 - _tmp44*_tmp55 - _tmp44*_tmp56 + _tmp44*_tmp57 + _tmp44*_tmp58 + _tmp53 - _tmp54 - _tmp55 - _tmp56 + _tmp57 + _tmp58 + _tmp59*_tmp6 + _tmp59*_tmp7)*math.cos(_tmp45) + (1/8)*_tmp77*(2*_tmp0*_tmp42*_tmp43*_tmp71*x0*xf + 2*_tmp0*_tmp42*_tmp43*_tmp71*y0*yf + 2*_tmp0*_tmp71*x0*xf + 2*_tmp0*_tmp71*y0*yf + 2*_tmp0 + 2*_tmp20*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp24*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp26*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp28*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot - _tmp30*_tmp74 - _tmp31*_tmp43*_tmp94 - _tmp33*_tmp43*_tmp94 - _tmp35*_tmp74 + 2*_tmp42*_tmp43*_tmp5*_tmp71*x0*xf + 2*_tmp42*_tmp43*_tmp5*_tmp71*y0*yf - _tmp44*_tmp86 - _tmp44*_tmp87 - _tmp44*_tmp88 - _tmp44*_tmp89 - _tmp44*_tmp90 - _tmp44*_tmp91 - _tmp44*_tmp92 - _tmp44*_tmp93 + 2*_tmp5*_tmp71*x0*xf + 2*_tmp5*_tmp71*y0*yf + 2*_tmp5 - _tmp55*_tmp71 - _tmp56*_tmp71 - _tmp57*_tmp71 - _tmp58*_tmp71 + 4*_tmp71*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp71*theta_l_dot*theta_r_dot*y0*yf - _tmp86 - _tmp87 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp92 - _tmp93 - _tmp94 + 4*theta_l_dot*theta_r_dot), 0, ]
    return _out


def circle_modified_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (circle_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, _, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (95)
    _tmp0 = theta_l_dot**2
    _tmp1 = x0*yf
    _tmp2 = _tmp0*_tmp1
    _tmp3 = xf*y0
    _tmp4 = _tmp0*_tmp3
    _tmp5 = theta_r_dot**2
    _tmp6 = _tmp1*_tmp5
    _tmp7 = _tmp3*_tmp5
    _tmp8 = x0*y0
    _tmp9 = theta_l_dot*theta_r_dot
    _tmp10 = 2*_tmp9
    _tmp11 = _tmp10*_tmp8
    _tmp12 = _tmp1*_tmp10
    _tmp13 = _tmp10*_tmp3
    _tmp14 = xf*yf
    _tmp15 = _tmp10*_tmp14
    _tmp16 = _tmp0*_tmp8
    _tmp17 = _tmp0*_tmp14
    _tmp18 = _tmp5*_tmp8
    _tmp19 = _tmp14*_tmp5
    _tmp20 = y0**2
    _tmp21 = _tmp0*_tmp20
    _tmp22 = 1/b
    _tmp23 = L*_tmp22
    _tmp24 = yf**2
    _tmp25 = _tmp0*_tmp24
    _tmp26 = x0**2
    _tmp27 = _tmp26*_tmp5
    _tmp28 = xf**2
    _tmp29 = _tmp28*_tmp5
    _tmp30 = 2*_tmp0
    _tmp31 = x0*xf
    _tmp32 = _tmp30*_tmp31
    _tmp33 = y0*yf
    _tmp34 = _tmp30*_tmp33
    _tmp35 = 2*_tmp5
    _tmp36 = _tmp31*_tmp35
    _tmp37 = _tmp33*_tmp35
    _tmp38 = _tmp0*_tmp26
    _tmp39 = _tmp0*_tmp28
    _tmp40 = _tmp20*_tmp5
    _tmp41 = _tmp24*_tmp5
    _tmp42 = L**2
    _tmp43 = 1/b**2
    _tmp44 = _tmp42*_tmp43
    _tmp45 = 2*phi
    _tmp46 = r**2
    _tmp47 = np.cos(phi)
    _tmp48 = 2*L
    _tmp49 = np.sin(phi)
    _tmp50 = _tmp20 + _tmp24 + _tmp26 + _tmp28 - 2*_tmp31 - 2*_tmp33 + _tmp42 + _tmp47*_tmp48*(x0 - xf) + _tmp48*_tmp49*(y0 - yf)
    _tmp51 = _tmp46/_tmp50**(3/2)
    _tmp52 = 4*_tmp9
    _tmp53 = _tmp31*_tmp52
    _tmp54 = _tmp33*_tmp52
    _tmp55 = _tmp10*_tmp26
    _tmp56 = _tmp10*_tmp28
    _tmp57 = _tmp10*_tmp20
    _tmp58 = _tmp10*_tmp24
    _tmp59 = 4*_tmp23
    _tmp60 = (1/4)*_tmp22
    _tmp61 = _tmp0*_tmp60
    _tmp62 = _tmp5*x0
    _tmp63 = (1/2)*yf
    _tmp64 = L*_tmp9
    _tmp65 = _tmp43*_tmp64
    _tmp66 = L*_tmp0
    _tmp67 = _tmp66*y0
    _tmp68 = (1/4)*_tmp43
    _tmp69 = L*_tmp5
    _tmp70 = _tmp69*y0
    _tmp71 = 1/_tmp50
    _tmp72 = _tmp64*_tmp71
    _tmp73 = (1/2)*_tmp71
    _tmp74 = _tmp42*_tmp71
    _tmp75 = _tmp22*_tmp74
    _tmp76 = (1/2)*_tmp75
    _tmp77 = _tmp46/np.sqrt(_tmp50)
    _tmp78 = _tmp5*_tmp60
    _tmp79 = (1/2)*_tmp65
    _tmp80 = _tmp66*x0
    _tmp81 = _tmp68*xf
    _tmp82 = L*_tmp62
    _tmp83 = _tmp73*xf
    _tmp84 = (1/2)*_tmp75*y0
    _tmp85 = _tmp63*_tmp75
    _tmp86 = _tmp38*_tmp71
    _tmp87 = _tmp39*_tmp71
    _tmp88 = _tmp21*_tmp71
    _tmp89 = _tmp25*_tmp71
    _tmp90 = _tmp27*_tmp71
    _tmp91 = _tmp29*_tmp71
    _tmp92 = _tmp40*_tmp71
    _tmp93 = _tmp41*_tmp71
    _tmp94 = _tmp52*_tmp74
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp47*_tmp77*(_tmp0*_tmp84 - _tmp0*_tmp85 - _tmp5*_tmp84 + _tmp5*_tmp85 - _tmp61*y0 + _tmp61*yf + _tmp66*_tmp81 + _tmp66*_tmp83 - _tmp68*_tmp80 - _tmp68*_tmp82 + _tmp69*_tmp81 + _tmp69*_tmp83 - _tmp72*x0 + _tmp72*xf - _tmp73*_tmp80 - _tmp73*_tmp82 + _tmp78*y0 - _tmp78*yf + _tmp79*x0 - _tmp79*xf) + _tmp49*_tmp77*((1/4)*L*_tmp0*_tmp43*yf + (1/2)*L*_tmp0*_tmp71*yf + (1/4)*L*_tmp43*_tmp5*yf + (1/2)*L*_tmp43*theta_l_dot*theta_r_dot*y0 + (1/2)*L*_tmp5*_tmp71*yf + L*_tmp71*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp22*_tmp42*_tmp71*xf + (1/4)*_tmp0*_tmp22*x0 - _tmp0*_tmp76*x0 + (1/2)*_tmp22*_tmp42*_tmp5*_tmp71*x0 + (1/4)*_tmp22*_tmp5*xf - _tmp5*_tmp76*xf - _tmp60*_tmp62 - _tmp61*xf - _tmp63*_tmp65 - _tmp67*_tmp68 - _tmp67*_tmp73 - _tmp68*_tmp70 - _tmp70*_tmp73 - _tmp72*y0) + (1/4)*_tmp51*(-_tmp11*_tmp44 - _tmp11 + _tmp12*_tmp44 + _tmp12 + _tmp13*_tmp44 + _tmp13 - _tmp15*_tmp44 - _tmp15 + _tmp16*_tmp44 - _tmp16 + _tmp17*_tmp44 - _tmp17 + _tmp18*_tmp44 - _tmp18 + _tmp19*_tmp44 - _tmp19 - _tmp2*_tmp44 + _tmp2 + _tmp21*_tmp23 + _tmp23*_tmp25 + _tmp23*_tmp27 + _tmp23*_tmp29 + _tmp23*_tmp32 - _tmp23*_tmp34 - _tmp23*_tmp36 + _tmp23*_tmp37 - _tmp23*_tmp38 - _tmp23*_tmp39 - _tmp23*_tmp40 - _tmp23*_tmp41 - _tmp4*_tmp44 + _tmp4 - _tmp44*_tmp6 - _tmp44*_tmp7 + _tmp6 + _tmp7)*np.sin(_tmp45) + (1/8)*_tmp51*(_tmp16*_tmp59 + _tmp17*_tmp59 - _tmp18*_tmp59 - _tmp19*_tmp59 - _tmp2*_tmp59 - _tmp21*_tmp44 + _tmp21 - _tmp25*_tmp44 + _tmp25 + _tmp27*_tmp44 - _tmp27 + _tmp29*_tmp44 - _tmp29 - _tmp32*_tmp44 + _tmp32 + _tmp34*_tmp44 - _tmp34 - _tmp36*_tmp44 + _tmp36 + _tmp37*_tmp44 - _tmp37 + _tmp38*_tmp44 - _tmp38 + _tmp39*_tmp44 - _tmp39 - _tmp4*_tmp59 - _tmp40*_tmp44 + _tmp40 - _tmp41*_tmp44 + _tmp41 + _tmp44*_tmp53 - _tmp44*_tmp54 - _tmp44*_tmp55 - _tmp44*_tmp56 + _tmp44*_tmp57 + _tmp44*_tmp58 + _tmp53 - _tmp54 - _tmp55 - _tmp56 + _tmp57 + _tmp58 + _tmp59*_tmp6 + _tmp59*_tmp7)*np.cos(_tmp45) + (1/8)*_tmp77*(2*_tmp0*_tmp42*_tmp43*_tmp71*x0*xf + 2*_tmp0*_tmp42*_tmp43*_tmp71*y0*yf + 2*_tmp0*_tmp71*x0*xf + 2*_tmp0*_tmp71*y0*yf + 2*_tmp0 + 2*_tmp20*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp24*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp26*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot + 2*_tmp28*_tmp42*_tmp43*_tmp71*theta_l_dot*theta_r_dot - _tmp30*_tmp74 - _tmp31*_tmp43*_tmp94 - _tmp33*_tmp43*_tmp94 - _tmp35*_tmp74 + 2*_tmp42*_tmp43*_tmp5*_tmp71*x0*xf + 2*_tmp42*_tmp43*_tmp5*_tmp71*y0*yf - _tmp44*_tmp86 - _tmp44*_tmp87 - _tmp44*_tmp88 - _tmp44*_tmp89 - _tmp44*_tmp90 - _tmp44*_tmp91 - _tmp44*_tmp92 - _tmp44*_tmp93 + 2*_tmp5*_tmp71*x0*xf + 2*_tmp5*_tmp71*y0*yf + 2*_tmp5 - _tmp55*_tmp71 - _tmp56*_tmp71 - _tmp57*_tmp71 - _tmp58*_tmp71 + 4*_tmp71*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp71*theta_l_dot*theta_r_dot*y0*yf - _tmp86 - _tmp87 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp92 - _tmp93 - _tmp94 + 4*theta_l_dot*theta_r_dot)
    # Total ops: 510
    return _out


def _circle_modified_det_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 2*xf
    _tmp1 = 2*yf
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = a2*b
    _tmp7 = L*_tmp6
    _tmp8 = _tmp5*a1
    _tmp9 = _tmp3*a1
    _tmp10 = _tmp2*_tmp6
    _tmp11 = _tmp10*xf
    _tmp12 = _tmp4*_tmp6
    _tmp13 = _tmp12*yf
    _tmp14 = _tmp10*x0
    _tmp15 = _tmp12*y0
    _out = [(1/2)*r**2*(-_tmp11*a1 + _tmp11 - _tmp13*a1 + _tmp13 + _tmp14*a1 - _tmp14 + _tmp15*a1 - _tmp15 + _tmp7*a1 - _tmp7 - _tmp8*x0 + _tmp8*xf + _tmp9*y0 - _tmp9*yf)/(b*math.sqrt(L**2 - _tmp0*_tmp3 - _tmp0*x0 - _tmp1*_tmp5 - _tmp1*y0 + 2*_tmp3*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2)), ]
    return _out


def circle_modified_det_decoupling(q, eta, c, p):
    """Det Phi (circle_modified).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = 2*xf
    _tmp1 = 2*yf
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = a2*b
    _tmp7 = L*_tmp6
    _tmp8 = _tmp5*a1
    _tmp9 = _tmp3*a1
    _tmp10 = _tmp2*_tmp6
    _tmp11 = _tmp10*xf
    _tmp12 = _tmp4*_tmp6
    _tmp13 = _tmp12*yf
    _tmp14 = _tmp10*x0
    _tmp15 = _tmp12*y0
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*r**2*(-_tmp11*a1 + _tmp11 - _tmp13*a1 + _tmp13 + _tmp14*a1 - _tmp14 + _tmp15*a1 - _tmp15 + _tmp7*a1 - _tmp7 - _tmp8*x0 + _tmp8*xf + _tmp9*y0 - _tmp9*yf)/(b*np.sqrt(L**2 - _tmp0*_tmp3 - _tmp0*x0 - _tmp1*_tmp5 - _tmp1*y0 + 2*_tmp3*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2))
    # Total ops: 68
    return _out[..., 0]


def _circle_modified_det_factors_single(_q, _eta, _c, _p):
    """circle_modified_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = a2*b
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*a1
    _tmp4 = _tmp2*_tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp5
    _tmp8 = _tmp7*xf
    _tmp9 = _tmp0*_tmp2
    _tmp10 = _tmp9*yf
    _tmp11 = _tmp7*x0
    _tmp12 = _tmp9*y0
    _tmp13 = 2*xf
    _tmp14 = 2*yf
    _tmp15 = L*_tmp5
    _tmp16 = L*_tmp2
    _out = [r, _tmp1*a1 - _tmp1 - _tmp10*a1 + _tmp10 + _tmp11*a1 - _tmp11 + _tmp12*a1 - _tmp12 - _tmp4*x0 + _tmp4*xf + _tmp6*y0 - _tmp6*yf - _tmp8*a1 + _tmp8, b, L**2 - _tmp13*_tmp15 - _tmp13*x0 - _tmp14*_tmp16 - _tmp14*y0 + 2*_tmp15*x0 + 2*_tmp16*y0 + x0**2 + xf**2 + y0**2 + yf**2, ]
    return _out


def circle_modified_det_factors(q, eta, c, p):
    """Factors of det Phi (circle_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (17)
    _tmp0 = a2*b
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*a1
    _tmp4 = _tmp2*_tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp5
    _tmp8 = _tmp7*xf
    _tmp9 = _tmp0*_tmp2
    _tmp10 = _tmp9*yf
    _tmp11 = _tmp7*x0
    _tmp12 = _tmp9*y0
    _tmp13 = 2*xf
    _tmp14 = 2*yf
    _tmp15 = L*_tmp5
    _tmp16 = L*_tmp2
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = r
    _out[..., 1] = _tmp1*a1 - _tmp1 - _tmp10*a1 + _tmp10 + _tmp11*a1 - _tmp11 + _tmp12*a1 - _tmp12 - _tmp4*x0 + _tmp4*xf + _tmp6*y0 - _tmp6*yf - _tmp8*a1 + _tmp8
    _out[..., 2] = b
    _out[..., 3] = L**2 - _tmp13*_tmp15 - _tmp13*x0 - _tmp14*_tmp16 - _tmp14*y0 + 2*_tmp15*x0 + 2*_tmp16*y0 + x0**2 + xf**2 + y0**2 + yf**2
    # Total ops: 62
    return _out


def _circle_modified_det_factors_D_q_single(_q, _eta, _c, _p):
    """circle_modified_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*a1
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.cos(phi)
    _tmp4 = a2*b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _tmp8 = _tmp7*a1
    _tmp9 = (1/2)*r/b
    _tmp10 = _tmp9*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp2*y0 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf - _tmp5*a1*yf - _tmp5*y0 - _tmp6*x0 - _tmp7*xf - _tmp8*x0)
    _tmp11 = 2*x0
    _tmp12 = 2*L
    _tmp13 = 2*yf
    _tmp14 = _tmp9*(-L*_tmp0*_tmp11 + 2*L*_tmp0*xf - L*_tmp13*_tmp3 + 2*L*_tmp3*y0)
    _out = [[0, 0, 0, 0, ], [-_tmp2 + _tmp3*a1*a2*b - _tmp5, _tmp6 - _tmp7 + _tmp8, _tmp10, -_tmp10, ], [0, 0, 0, 0, ], [_tmp11 + _tmp12*_tmp3 - 2*xf, _tmp0*_tmp12 - _tmp13 + 2*y0, _tmp14, -_tmp14, ], ]
    return _out


def circle_modified_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (circle_modified) with respect to q.

    Returns shape (..., 4, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (15)
    _tmp0 = np.sin(phi)
    _tmp1 = L*a1
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.cos(phi)
    _tmp4 = a2*b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _tmp8 = _tmp7*a1
    _tmp9 = (1/2)*r/b
    _tmp10 = _tmp9*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp2*y0 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf - _tmp5*a1*yf - _tmp5*y0 - _tmp6*x0 - _tmp7*xf - _tmp8*x0)
    _tmp11 = 2*x0
    _tmp12 = 2*L
    _tmp13 = 2*yf
    _tmp14 = _tmp9*(-L*_tmp0*_tmp11 + 2*L*_tmp0*xf - L*_tmp13*_tmp3 + 2*L*_tmp3*y0)
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 1, 0] = -_tmp2 + _tmp3*a1*a2*b - _tmp5
    _out[..., 1, 1] = _tmp6 - _tmp7 + _tmp8
    _out[..., 1, 2] = _tmp10
    _out[..., 1, 3] = -_tmp10
    _out[..., 3, 0] = _tmp11 + _tmp12*_tmp3 - 2*xf
    _out[..., 3, 1] = _tmp0*_tmp12 - _tmp13 + 2*y0
    _out[..., 3, 2] = _tmp14
    _out[..., 3, 3] = -_tmp14
    # Total ops: 84
    return _out


def _circle_modified_tracking_terms_single(_q, _eta, _c, _p):
    """circle_modified_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 2*_tmp4
    _tmp9 = 2*_tmp1
    _tmp10 = L**2
    _tmp11 = x0**2
    _tmp12 = xf**2
    _tmp13 = y0**2
    _tmp14 = yf**2
    _tmp15 = 2*xf
    _tmp16 = 2*yf
    _tmp17 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp15*x0 - _tmp16*y0
    _tmp18 = _tmp17 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp19 = 1/math.sqrt(_tmp18)
    _tmp20 = L*_tmp19
    _tmp21 = theta_l_dot*y0
    _tmp22 = theta_r_dot*y0
    _tmp23 = theta_l_dot*yf
    _tmp24 = theta_r_dot*yf
    _tmp25 = theta_l_dot*x0
    _tmp26 = 1/b
    _tmp27 = L*_tmp26
    _tmp28 = theta_r_dot*xf
    _tmp29 = theta_l_dot*xf
    _tmp30 = _tmp19*_tmp6
    _tmp31 = _tmp0*_tmp30
    _tmp32 = _tmp3*_tmp30
    _tmp33 = _tmp20*_tmp6
    _tmp34 = _tmp27*xf
    _tmp35 = _tmp27*x0 - _tmp34
    _tmp36 = _tmp27*y0
    _tmp37 = _tmp27*yf
    _tmp38 = _tmp36 - _tmp37
    _tmp39 = a1*a2
    _tmp40 = theta_l_dot**2
    _tmp41 = x0*yf
    _tmp42 = _tmp40*_tmp41
    _tmp43 = xf*y0
    _tmp44 = _tmp40*_tmp43
    _tmp45 = theta_r_dot**2
    _tmp46 = _tmp41*_tmp45
    _tmp47 = _tmp43*_tmp45
    _tmp48 = 2*_tmp25
    _tmp49 = _tmp22*_tmp48
    _tmp50 = _tmp24*_tmp48
    _tmp51 = 2*_tmp29
    _tmp52 = _tmp22*_tmp51
    _tmp53 = _tmp24*_tmp51
    _tmp54 = x0*y0
    _tmp55 = _tmp40*_tmp54
    _tmp56 = xf*yf
    _tmp57 = _tmp40*_tmp56
    _tmp58 = _tmp45*_tmp54
    _tmp59 = _tmp45*_tmp56
    _tmp60 = _tmp13*_tmp40
    _tmp61 = _tmp14*_tmp40
    _tmp62 = _tmp11*_tmp45
    _tmp63 = _tmp12*_tmp45
    _tmp64 = 2*_tmp40
    _tmp65 = _tmp34*x0
    _tmp66 = _tmp36*yf
    _tmp67 = 2*_tmp45
    _tmp68 = _tmp11*_tmp40
    _tmp69 = _tmp12*_tmp40
    _tmp70 = _tmp13*_tmp45
    _tmp71 = _tmp14*_tmp45
    _tmp72 = 1/b**2
    _tmp73 = _tmp10*_tmp72
    _tmp74 = 2*phi
    _tmp75 = r**2
    _tmp76 = _tmp75/_tmp18**(3/2)
    _tmp77 = 4*_tmp25*_tmp28
    _tmp78 = 4*_tmp21*_tmp24
    _tmp79 = theta_l_dot*theta_r_dot
    _tmp80 = 2*_tmp79
    _tmp81 = _tmp11*_tmp80
    _tmp82 = _tmp12*_tmp80
    _tmp83 = _tmp13*_tmp80
    _tmp84 = _tmp14*_tmp80
    _tmp85 = x0*xf
    _tmp86 = _tmp64*_tmp85
    _tmp87 = y0*yf
    _tmp88 = _tmp64*_tmp87
    _tmp89 = _tmp67*_tmp85
    _tmp90 = _tmp67*_tmp87
    _tmp91 = 4*_tmp36
    _tmp92 = _tmp40*x0
    _tmp93 = 4*_tmp37
    _tmp94 = _tmp91*xf
    _tmp95 = _tmp93*xf
    _tmp96 = _tmp45*x0
    _tmp97 = (1/4)*_tmp26
    _tmp98 = _tmp40*_tmp97
    _tmp99 = L*theta_r_dot
    _tmp100 = (1/2)*_tmp72*_tmp99
    _tmp101 = L*_tmp40
    _tmp102 = _tmp101*y0
    _tmp103 = (1/4)*_tmp72
    _tmp104 = L*_tmp45
    _tmp105 = _tmp104*y0
    _tmp106 = 1/_tmp18
    _tmp107 = _tmp106*_tmp99
    _tmp108 = (1/2)*_tmp106
    _tmp109 = _tmp10*_tmp106
    _tmp110 = _tmp109*_tmp26
    _tmp111 = (1/2)*_tmp110
    _tmp112 = _tmp111*_tmp40
    _tmp113 = _tmp111*_tmp45
    _tmp114 = _tmp19*_tmp75
    _tmp115 = _tmp45*_tmp97
    _tmp116 = _tmp101*x0
    _tmp117 = _tmp103*xf
    _tmp118 = L*_tmp96
    _tmp119 = _tmp108*xf
    _tmp120 = (1/2)*_tmp110*yf
    _tmp121 = _tmp106*_tmp68
    _tmp122 = _tmp106*_tmp69
    _tmp123 = _tmp106*_tmp60
    _tmp124 = _tmp106*_tmp61
    _tmp125 = _tmp106*_tmp62
    _tmp126 = _tmp106*_tmp63
    _tmp127 = _tmp106*_tmp70
    _tmp128 = _tmp106*_tmp71
    _tmp129 = _tmp109*_tmp72
    _tmp130 = a2*b
    _tmp131 = _tmp39*b
    _tmp132 = _tmp1*a1
    _tmp133 = _tmp4*a1
    _tmp134 = _tmp130*_tmp3
    _tmp135 = _tmp0*_tmp130
    _tmp136 = _tmp131*_tmp3
    _tmp137 = _tmp0*_tmp131
    _tmp138 = 2*x0
    _tmp139 = 2*y0
    _tmp140 = _tmp26*_tmp6
    _tmp141 = _tmp140*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp132*y0 - _tmp133*x0 - _tmp134*y0 - _tmp135*xf - _tmp136*yf - _tmp137*x0 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf)
    _tmp142 = _tmp140*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp138 - _tmp16*_tmp4)
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1, _tmp20*_tmp7 + _tmp31*(_tmp21 + _tmp22 - _tmp23 - _tmp24 + _tmp25*_tmp27 + _tmp27*_tmp28 - _tmp27*_tmp29 - _tmp27*theta_r_dot*x0) + _tmp32*(L*_tmp26*theta_l_dot*yf + L*_tmp26*theta_r_dot*y0 - _tmp21*_tmp27 - _tmp24*_tmp27 - _tmp28 - _tmp29 + theta_l_dot*x0 + theta_r_dot*x0), _tmp31*(-_tmp35 + y0 - yf) + _tmp32*(_tmp38 + _tmp5) + _tmp33, _tmp31*(_tmp2 + _tmp35) + _tmp32*(-_tmp38 + x0 - xf) + _tmp33, _tmp6*(-_tmp39 + a1 + a2), _tmp6*(_tmp39 + a1 - a2), _tmp0*_tmp114*((1/2)*L*_tmp106*_tmp40*yf + (1/2)*L*_tmp106*_tmp45*yf + L*_tmp106*theta_l_dot*theta_r_dot*yf + (1/4)*L*_tmp40*_tmp72*yf + (1/4)*L*_tmp45*_tmp72*yf + (1/2)*L*_tmp72*theta_l_dot*theta_r_dot*y0 + (1/2)*_tmp10*_tmp106*_tmp26*_tmp40*xf + (1/2)*_tmp10*_tmp106*_tmp26*_tmp45*x0 - _tmp100*_tmp23 - _tmp102*_tmp103 - _tmp102*_tmp108 - _tmp103*_tmp105 - _tmp105*_tmp108 - _tmp107*_tmp21 - _tmp112*x0 - _tmp113*xf + (1/4)*_tmp26*_tmp40*x0 + (1/4)*_tmp26*_tmp45*xf - _tmp96*_tmp97 - _tmp98*xf) + _tmp114*_tmp3*(_tmp100*_tmp25 - _tmp100*_tmp29 + _tmp101*_tmp117 + _tmp101*_tmp119 - _tmp103*_tmp116 - _tmp103*_tmp118 + _tmp104*_tmp117 + _tmp104*_tmp119 - _tmp107*_tmp25 + _tmp107*_tmp29 - _tmp108*_tmp116 - _tmp108*_tmp118 + _tmp112*y0 - _tmp113*y0 + _tmp115*y0 - _tmp115*yf - _tmp120*_tmp40 + _tmp120*_tmp45 - _tmp98*y0 + _tmp98*yf) + (1/8)*_tmp114*(2*_tmp10*_tmp106*_tmp11*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp12*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp13*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp14*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp40*_tmp72*x0*xf + 2*_tmp10*_tmp106*_tmp40*_tmp72*y0*yf + 2*_tmp10*_tmp106*_tmp45*_tmp72*x0*xf + 2*_tmp10*_tmp106*_tmp45*_tmp72*y0*yf + 2*_tmp106*_tmp40*x0*xf + 2*_tmp106*_tmp40*y0*yf + 2*_tmp106*_tmp45*x0*xf + 2*_tmp106*_tmp45*y0*yf - _tmp106*_tmp81 - _tmp106*_tmp82 - _tmp106*_tmp83 - _tmp106*_tmp84 + 4*_tmp106*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp106*theta_l_dot*theta_r_dot*y0*yf - _tmp109*_tmp64 - _tmp109*_tmp67 - 4*_tmp109*_tmp79 - _tmp121*_tmp73 - _tmp121 - _tmp122*_tmp73 - _tmp122 - _tmp123*_tmp73 - _tmp123 - _tmp124*_tmp73 - _tmp124 - _tmp125*_tmp73 - _tmp125 - _tmp126*_tmp73 - _tmp126 - _tmp127*_tmp73 - _tmp127 - _tmp128*_tmp73 - _tmp128 - _tmp129*_tmp77 - _tmp129*_tmp78 + 2*_tmp40 + 2*_tmp45 + 4*theta_l_dot*theta_r_dot) + (1/4)*_tmp76*(_tmp27*_tmp60 + _tmp27*_tmp61 + _tmp27*_tmp62 + _tmp27*_tmp63 - _tmp27*_tmp68 - _tmp27*_tmp69 - _tmp27*_tmp70 - _tmp27*_tmp71 - _tmp42*_tmp73 + _tmp42 - _tmp44*_tmp73 + _tmp44 - _tmp46*_tmp73 + _tmp46 - _tmp47*_tmp73 + _tmp47 - _tmp49*_tmp73 - _tmp49 + _tmp50*_tmp73 + _tmp50 + _tmp52*_tmp73 + _tmp52 - _tmp53*_tmp73 - _tmp53 + _tmp55*_tmp73 - _tmp55 + _tmp57*_tmp73 - _tmp57 + _tmp58*_tmp73 - _tmp58 + _tmp59*_tmp73 - _tmp59 + _tmp64*_tmp65 - _tmp64*_tmp66 - _tmp65*_tmp67 + _tmp66*_tmp67)*math.sin(_tmp74) + (1/8)*_tmp76*(-_tmp40*_tmp94 + _tmp40*_tmp95 + _tmp45*_tmp94 - _tmp45*_tmp95 - _tmp60*_tmp73 + _tmp60 - _tmp61*_tmp73 + _tmp61 + _tmp62*_tmp73 - _tmp62 + _tmp63*_tmp73 - _tmp63 + _tmp68*_tmp73 - _tmp68 + _tmp69*_tmp73 - _tmp69 - _tmp70*_tmp73 + _tmp70 - _tmp71*_tmp73 + _tmp71 + _tmp73*_tmp77 - _tmp73*_tmp78 - _tmp73*_tmp81 - _tmp73*_tmp82 + _tmp73*_tmp83 + _tmp73*_tmp84 - _tmp73*_tmp86 + _tmp73*_tmp88 - _tmp73*_tmp89 + _tmp73*_tmp90 + _tmp77 - _tmp78 - _tmp81 - _tmp82 + _tmp83 + _tmp84 + _tmp86 - _tmp88 + _tmp89 - _tmp90 + _tmp91*_tmp92 - _tmp91*_tmp96 - _tmp92*_tmp93 + _tmp93*_tmp96)*math.cos(_tmp74), 0, r, -L*_tmp130 + L*_tmp131 - _tmp132*x0 + _tmp132*xf + _tmp133*y0 - _tmp133*yf - _tmp134*x0 + _tmp134*xf - _tmp135*y0 + _tmp135*yf + _tmp136*x0 - _tmp136*xf + _tmp137*y0 - _tmp137*yf, b, _tmp1*_tmp139 - _tmp1*_tmp16 + _tmp138*_tmp4 - _tmp15*_tmp4 + _tmp17, 0, 0, 0, 0, -_tmp132 - _tmp134 + _tmp3*a1*a2*b, _tmp133 - _tmp135 + _tmp137, _tmp141, -_tmp141, 0, 0, 0, 0, _tmp138 - _tmp15 + _tmp8, _tmp139 - _tmp16 + _tmp9, _tmp142, -_tmp142, ]
    return _out


def circle_modified_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle_modified).

    Returns shape (..., 29).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_tracking_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (143)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 2*_tmp4
    _tmp9 = 2*_tmp1
    _tmp10 = L**2
    _tmp11 = x0**2
    _tmp12 = xf**2
    _tmp13 = y0**2
    _tmp14 = yf**2
    _tmp15 = 2*xf
    _tmp16 = 2*yf
    _tmp17 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp15*x0 - _tmp16*y0
    _tmp18 = _tmp17 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp19 = 1/np.sqrt(_tmp18)
    _tmp20 = L*_tmp19
    _tmp21 = theta_l_dot*y0
    _tmp22 = theta_r_dot*y0
    _tmp23 = theta_l_dot*yf
    _tmp24 = theta_r_dot*yf
    _tmp25 = theta_l_dot*x0
    _tmp26 = 1/b
    _tmp27 = L*_tmp26
    _tmp28 = theta_r_dot*xf
    _tmp29 = theta_l_dot*xf
    _tmp30 = _tmp19*_tmp6
    _tmp31 = _tmp0*_tmp30
    _tmp32 = _tmp3*_tmp30
    _tmp33 = _tmp20*_tmp6
    _tmp34 = _tmp27*xf
    _tmp35 = _tmp27*x0 - _tmp34
    _tmp36 = _tmp27*y0
    _tmp37 = _tmp27*yf
    _tmp38 = _tmp36 - _tmp37
    _tmp39 = a1*a2
    _tmp40 = theta_l_dot**2
    _tmp41 = x0*yf
    _tmp42 = _tmp40*_tmp41
    _tmp43 = xf*y0
    _tmp44 = _tmp40*_tmp43
    _tmp45 = theta_r_dot**2
    _tmp46 = _tmp41*_tmp45
    _tmp47 = _tmp43*_tmp45
    _tmp48 = 2*_tmp25
    _tmp49 = _tmp22*_tmp48
    _tmp50 = _tmp24*_tmp48
    _tmp51 = 2*_tmp29
    _tmp52 = _tmp22*_tmp51
    _tmp53 = _tmp24*_tmp51
    _tmp54 = x0*y0
    _tmp55 = _tmp40*_tmp54
    _tmp56 = xf*yf
    _tmp57 = _tmp40*_tmp56
    _tmp58 = _tmp45*_tmp54
    _tmp59 = _tmp45*_tmp56
    _tmp60 = _tmp13*_tmp40
    _tmp61 = _tmp14*_tmp40
    _tmp62 = _tmp11*_tmp45
    _tmp63 = _tmp12*_tmp45
    _tmp64 = 2*_tmp40
    _tmp65 = _tmp34*x0
    _tmp66 = _tmp36*yf
    _tmp67 = 2*_tmp45
    _tmp68 = _tmp11*_tmp40
    _tmp69 = _tmp12*_tmp40
    _tmp70 = _tmp13*_tmp45
    _tmp71 = _tmp14*_tmp45
    _tmp72 = 1/b**2
    _tmp73 = _tmp10*_tmp72
    _tmp74 = 2*phi
    _tmp75 = r**2
    _tmp76 = _tmp75/_tmp18**(3/2)
    _tmp77 = 4*_tmp25*_tmp28
    _tmp78 = 4*_tmp21*_tmp24
    _tmp79 = theta_l_dot*theta_r_dot
    _tmp80 = 2*_tmp79
    _tmp81 = _tmp11*_tmp80
    _tmp82 = _tmp12*_tmp80
    _tmp83 = _tmp13*_tmp80
    _tmp84 = _tmp14*_tmp80
    _tmp85 = x0*xf
    _tmp86 = _tmp64*_tmp85
    _tmp87 = y0*yf
    _tmp88 = _tmp64*_tmp87
    _tmp89 = _tmp67*_tmp85
    _tmp90 = _tmp67*_tmp87
    _tmp91 = 4*_tmp36
    _tmp92 = _tmp40*x0
    _tmp93 = 4*_tmp37
    _tmp94 = _tmp91*xf
    _tmp95 = _tmp93*xf
    _tmp96 = _tmp45*x0
    _tmp97 = (1/4)*_tmp26
    _tmp98 = _tmp40*_tmp97
    _tmp99 = L*theta_r_dot
    _tmp100 = (1/2)*_tmp72*_tmp99
    _tmp101 = L*_tmp40
    _tmp102 = _tmp101*y0
    _tmp103 = (1/4)*_tmp72
    _tmp104 = L*_tmp45
    _tmp105 = _tmp104*y0
    _tmp106 = 1/_tmp18
    _tmp107 = _tmp106*_tmp99
    _tmp108 = (1/2)*_tmp106
    _tmp109 = _tmp10*_tmp106
    _tmp110 = _tmp109*_tmp26
    _tmp111 = (1/2)*_tmp110
    _tmp112 = _tmp111*_tmp40
    _tmp113 = _tmp111*_tmp45
    _tmp114 = _tmp19*_tmp75
    _tmp115 = _tmp45*_tmp97
    _tmp116 = _tmp101*x0
    _tmp117 = _tmp103*xf
    _tmp118 = L*_tmp96
    _tmp119 = _tmp108*xf
    _tmp120 = (1/2)*_tmp110*yf
    _tmp121 = _tmp106*_tmp68
    _tmp122 = _tmp106*_tmp69
    _tmp123 = _tmp106*_tmp60
    _tmp124 = _tmp106*_tmp61
    _tmp125 = _tmp106*_tmp62
    _tmp126 = _tmp106*_tmp63
    _tmp127 = _tmp106*_tmp70
    _tmp128 = _tmp106*_tmp71
    _tmp129 = _tmp109*_tmp72
    _tmp130 = a2*b
    _tmp131 = _tmp39*b
    _tmp132 = _tmp1*a1
    _tmp133 = _tmp4*a1
    _tmp134 = _tmp130*_tmp3
    _tmp135 = _tmp0*_tmp130
    _tmp136 = _tmp131*_tmp3
    _tmp137 = _tmp0*_tmp131
    _tmp138 = 2*x0
    _tmp139 = 2*y0
    _tmp140 = _tmp26*_tmp6
    _tmp141 = _tmp140*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp132*y0 - _tmp133*x0 - _tmp134*y0 - _tmp135*xf - _tmp136*yf - _tmp137*x0 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf)
    _tmp142 = _tmp140*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp138 - _tmp16*_tmp4)
    # Outputs
    _out = np.zeros(_batch + (29,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1
    _out[..., 2] = _tmp20*_tmp7 + _tmp31*(_tmp21 + _tmp22 - _tmp23 - _tmp24 + _tmp25*_tmp27 + _tmp27*_tmp28 - _tmp27*_tmp29 - _tmp27*theta_r_dot*x0) + _tmp32*(L*_tmp26*theta_l_dot*yf + L*_tmp26*theta_r_dot*y0 - _tmp21*_tmp27 - _tmp24*_tmp27 - _tmp28 - _tmp29 + theta_l_dot*x0 + theta_r_dot*x0)
    _out[..., 3] = _tmp31*(-_tmp35 + y0 - yf) + _tmp32*(_tmp38 + _tmp5) + _tmp33
    _out[..., 4] = _tmp31*(_tmp2 + _tmp35) + _tmp32*(-_tmp38 + x0 - xf) + _tmp33
    _out[..., 5] = _tmp6*(-_tmp39 + a1 + a2)
    _out[..., 6] = _tmp6*(_tmp39 + a1 - a2)
    _out[..., 7] = _tmp0*_tmp114*((1/2)*L*_tmp106*_tmp40*yf + (1/2)*L*_tmp106*_tmp45*yf + L*_tmp106*theta_l_dot*theta_r_dot*yf + (1/4)*L*_tmp40*_tmp72*yf + (1/4)*L*_tmp45*_tmp72*yf + (1/2)*L*_tmp72*theta_l_dot*theta_r_dot*y0 + (1/2)*_tmp10*_tmp106*_tmp26*_tmp40*xf + (1/2)*_tmp10*_tmp106*_tmp26*_tmp45*x0 - _tmp100*_tmp23 - _tmp102*_tmp103 - _tmp102*_tmp108 - _tmp103*_tmp105 - _tmp105*_tmp108 - _tmp107*_tmp21 - _tmp112*x0 - _tmp113*xf + (1/4)*_tmp26*_tmp40*x0 + (1/4)*_tmp26*_tmp45*xf - _tmp96*_tmp97 - _tmp98*xf) + _tmp114*_tmp3*(_tmp100*_tmp25 - _tmp100*_tmp29 + _tmp101*_tmp117 + _tmp101*_tmp119 - _tmp103*_tmp116 - _tmp103*_tmp118 + _tmp104*_tmp117 + _tmp104*_tmp119 - _tmp107*_tmp25 + _tmp107*_tmp29 - _tmp108*_tmp116 - _tmp108*_tmp118 + _tmp112*y0 - _tmp113*y0 + _tmp115*y0 - _tmp115*yf - _tmp120*_tmp40 + _tmp120*_tmp45 - _tmp98*y0 + _tmp98*yf) + (1/8)*_tmp114*(2*_tmp10*_tmp106*_tmp11*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp12*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp13*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp14*_tmp72*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp106*_tmp40*_tmp72*x0*xf + 2*_tmp10*_tmp106*_tmp40*_tmp72*y0*yf + 2*_tmp10*_tmp106*_tmp45*_tmp72*x0*xf + 2*_tmp10*_tmp106*_tmp45*_tmp72*y0*yf + 2*_tmp106*_tmp40*x0*xf + 2*_tmp106*_tmp40*y0*yf + 2*_tmp106*_tmp45*x0*xf + 2*_tmp106*_tmp45*y0*yf - _tmp106*_tmp81 - _tmp106*_tmp82 - _tmp106*_tmp83 - _tmp106*_tmp84 + 4*_tmp106*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp106*theta_l_dot*theta_r_dot*y0*yf - _tmp109*_tmp64 - _tmp109*_tmp67 - 4*_tmp109*_tmp79 - _tmp121*_tmp73 - _tmp121 - _tmp122*_tmp73 - _tmp122 - _tmp123*_tmp73 - _tmp123 - _tmp124*_tmp73 - _tmp124 - _tmp125*_tmp73 - _tmp125 - _tmp126*_tmp73 - _tmp126 - _tmp127*_tmp73 - _tmp127 - _tmp128*_tmp73 - _tmp128 - _tmp129*_tmp77 - _tmp129*_tmp78 + 2*_tmp40 + 2*_tmp45 + 4*theta_l_dot*theta_r_dot) + (1/4)*_tmp76*(_tmp27*_tmp60 + _tmp27*_tmp61 + _tmp27*_tmp62 + _tmp27*_tmp63 - _tmp27*_tmp68 - _tmp27*_tmp69 - _tmp27*_tmp70 - _tmp27*_tmp71 - _tmp42*_tmp73 + _tmp42 - _tmp44*_tmp73 + _tmp44 - _tmp46*_tmp73 + _tmp46 - _tmp47*_tmp73 + _tmp47 - _tmp49*_tmp73 - _tmp49 + _tmp50*_tmp73 + _tmp50 + _tmp52*_tmp73 + _tmp52 - _tmp53*_tmp73 - _tmp53 + _tmp55*_tmp73 - _tmp55 + _tmp57*_tmp73 - _tmp57 + _tmp58*_tmp73 - _tmp58 + _tmp59*_tmp73 - _tmp59 + _tmp64*_tmp65 - _tmp64*_tmp66 - _tmp65*_tmp67 + _tmp66*_tmp67)*np.sin(_tmp74) + (1/8)*_tmp76*(-_tmp40*_tmp94 + _tmp40*_tmp95 + _tmp45*_tmp94 - _tmp45*_tmp95 - _tmp60*_tmp73 + _tmp60 - _tmp61*_tmp73 + _tmp61 + _tmp62*_tmp73 - _tmp62 + _tmp63*_tmp73 - _tmp63 + _tmp68*_tmp73 - _tmp68 + _tmp69*_tmp73 - _tmp69 - _tmp70*_tmp73 + _tmp70 - _tmp71*_tmp73 + _tmp71 + _tmp73*_tmp77 - _tmp73*_tmp78 - _tmp73*_tmp81 - _tmp73*_tmp82 + _tmp73*_tmp83 + _tmp73*_tmp84 - _tmp73*_tmp86 + _tmp73*_tmp88 - _tmp73*_tmp89 + _tmp73*_tmp90 + _tmp77 - _tmp78 - _tmp81 - _tmp82 + _tmp83 + _tmp84 + _tmp86 - _tmp88 + _tmp89 - _tmp90 + _tmp91*_tmp92 - _tmp91*_tmp96 - _tmp92*_tmp93 + _tmp93*_tmp96)*np.cos(_tmp74)
    _out[..., 9] = r
    _out[..., 10] = -L*_tmp130 + L*_tmp131 - _tmp132*x0 + _tmp132*xf + _tmp133*y0 - _tmp133*yf - _tmp134*x0 + _tmp134*xf - _tmp135*y0 + _tmp135*yf + _tmp136*x0 - _tmp136*xf + _tmp137*y0 - _tmp137*yf
    _out[..., 11] = b
    _out[..., 12] = _tmp1*_tmp139 - _tmp1*_tmp16 + _tmp138*_tmp4 - _tmp15*_tmp4 + _tmp17
    _out[..., 17] = -_tmp132 - _tmp134 + _tmp3*a1*a2*b
    _out[..., 18] = _tmp133 - _tmp135 + _tmp137
    _out[..., 19] = _tmp141
    _out[..., 20] = -_tmp141
    _out[..., 25] = _tmp138 - _tmp15 + _tmp8
    _out[..., 26] = _tmp139 - _tmp16 + _tmp9
    _out[..., 27] = _tmp142
    _out[..., 28] = -_tmp142
    # Total ops: 721
    return _out


def _circle_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """circle_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = L**2
    _tmp1 = x0**2
    _tmp2 = xf**2
    _tmp3 = y0**2
    _tmp4 = yf**2
    _tmp5 = x0*xf
    _tmp6 = y0*yf
    _tmp7 = x0 - xf
    _tmp8 = math.cos(phi)
    _tmp9 = 2*L
    _tmp10 = y0 - yf
    _tmp11 = math.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*_tmp9 + _tmp2 + _tmp3 + _tmp4 - 2*_tmp5 - 2*_tmp6 + _tmp7*_tmp8*_tmp9
    _tmp13 = 1/math.sqrt(_tmp12)
    _tmp14 = (1/2)*r
    _tmp15 = _tmp13*_tmp14
    _tmp16 = L*_tmp15
    _tmp17 = 1/b
    _tmp18 = L*_tmp17
    _tmp19 = _tmp18*x0 - _tmp18*xf
    _tmp20 = _tmp11*_tmp15
    _tmp21 = _tmp18*y0
    _tmp22 = _tmp18*yf
    _tmp23 = _tmp21 - _tmp22
    _tmp24 = _tmp15*_tmp8
    _tmp25 = a1*a2
    _tmp26 = _tmp12**(-3/2)
    _tmp27 = theta_l_dot**2
    _tmp28 = x0*yf
    _tmp29 = _tmp27*_tmp28
    _tmp30 = xf*y0
    _tmp31 = _tmp27*_tmp30
    _tmp32 = theta_r_dot**2
    _tmp33 = _tmp28*_tmp32
    _tmp34 = _tmp30*_tmp32
    _tmp35 = x0*y0
    _tmp36 = theta_l_dot*theta_r_dot
    _tmp37 = 2*_tmp36
    _tmp38 = _tmp35*_tmp37
    _tmp39 = _tmp28*_tmp37
    _tmp40 = _tmp30*_tmp37
    _tmp41 = xf*yf
    _tmp42 = _tmp37*_tmp41
    _tmp43 = _tmp27*_tmp35
    _tmp44 = _tmp27*_tmp41
    _tmp45 = _tmp32*_tmp35
    _tmp46 = _tmp32*_tmp41
    _tmp47 = _tmp27*_tmp3
    _tmp48 = _tmp27*_tmp4
    _tmp49 = _tmp1*_tmp32
    _tmp50 = _tmp2*_tmp32
    _tmp51 = 2*_tmp27
    _tmp52 = _tmp5*_tmp51
    _tmp53 = _tmp51*_tmp6
    _tmp54 = 2*_tmp32
    _tmp55 = _tmp5*_tmp54
    _tmp56 = _tmp54*_tmp6
    _tmp57 = _tmp1*_tmp27
    _tmp58 = _tmp2*_tmp27
    _tmp59 = _tmp3*_tmp32
    _tmp60 = _tmp32*_tmp4
    _tmp61 = 1/b**2
    _tmp62 = _tmp0*_tmp61
    _tmp63 = 2*phi
    _tmp64 = r**2
    _tmp65 = (1/4)*_tmp64
    _tmp66 = 4*_tmp36
    _tmp67 = _tmp5*_tmp66
    _tmp68 = _tmp6*_tmp66
    _tmp69 = _tmp1*_tmp37
    _tmp70 = _tmp2*_tmp37
    _tmp71 = _tmp3*_tmp37
    _tmp72 = _tmp37*_tmp4
    _tmp73 = 4*_tmp21
    _tmp74 = _tmp27*x0
    _tmp75 = 4*_tmp22
    _tmp76 = _tmp27*xf
    _tmp77 = _tmp32*x0
    _tmp78 = _tmp32*xf
    _tmp79 = (1/4)*_tmp17
    _tmp80 = _tmp27*_tmp79
    _tmp81 = (1/2)*yf
    _tmp82 = L*_tmp36
    _tmp83 = _tmp61*_tmp82
    _tmp84 = L*_tmp27
    _tmp85 = _tmp84*y0
    _tmp86 = (1/4)*_tmp61
    _tmp87 = L*_tmp32
    _tmp88 = _tmp87*y0
    _tmp89 = 1/_tmp12
    _tmp90 = _tmp82*_tmp89
    _tmp91 = (1/2)*_tmp89
    _tmp92 = _tmp0*_tmp89
    _tmp93 = _tmp17*_tmp92
    _tmp94 = (1/2)*_tmp93
    _tmp95 = _tmp13*_tmp64
    _tmp96 = _tmp32*_tmp79
    _tmp97 = (1/2)*_tmp83
    _tmp98 = _tmp84*x0
    _tmp99 = _tmp86*xf
    _tmp100 = L*_tmp77
    _tmp101 = _tmp91*xf
    _tmp102 = (1/2)*_tmp93*y0
    _tmp103 = _tmp81*_tmp93
    _tmp104 = _tmp57*_tmp89
    _tmp105 = _tmp58*_tmp89
    _tmp106 = _tmp47*_tmp89
    _tmp107 = _tmp48*_tmp89
    _tmp108 = _tmp49*_tmp89
    _tmp109 = _tmp50*_tmp89
    _tmp110 = _tmp59*_tmp89
    _tmp111 = _tmp60*_tmp89
    _tmp112 = _tmp66*_tmp92
    _tmp113 = _tmp65*m_c
    _tmp114 = I_c*_tmp61
    _tmp115 = I_m*_tmp61
    _tmp116 = _tmp61*d**2
    _tmp117 = I_w + _tmp113*_tmp116 + _tmp113 + _tmp114*_tmp65 + (1/2)*_tmp115*_tmp64 + _tmp64*m_w
    _tmp118 = _tmp65*(-_tmp114 - 2*_tmp115 - _tmp116*m_c + m_c)
    _tmp119 = theta_l_dot - theta_r_dot
    _tmp120 = _tmp86*d*m_c*r**3
    _Phi = [[_tmp16 + _tmp20*(-_tmp19 + y0 - yf) + _tmp24*(_tmp23 + _tmp7), _tmp16 + _tmp20*(_tmp10 + _tmp19) + _tmp24*(-_tmp23 + x0 - xf), ], [_tmp14*(-_tmp25 + a1 + a2), _tmp14*(_tmp25 + a1 - a2), ], ]
    _drift = [_tmp11*_tmp95*((1/4)*L*_tmp27*_tmp61*yf + (1/2)*L*_tmp27*_tmp89*yf + (1/4)*L*_tmp32*_tmp61*yf + (1/2)*L*_tmp32*_tmp89*yf + (1/2)*L*_tmp61*theta_l_dot*theta_r_dot*y0 + L*_tmp89*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp17*_tmp27*_tmp89*xf + (1/2)*_tmp0*_tmp17*_tmp32*_tmp89*x0 + (1/4)*_tmp17*_tmp27*x0 + (1/4)*_tmp17*_tmp32*xf - _tmp27*_tmp94*x0 - _tmp77*_tmp79 - _tmp78*_tmp94 - _tmp80*xf - _tmp81*_tmp83 - _tmp85*_tmp86 - _tmp85*_tmp91 - _tmp86*_tmp88 - _tmp88*_tmp91 - _tmp90*y0) + (1/8)*_tmp26*_tmp64*(-_tmp47*_tmp62 + _tmp47 - _tmp48*_tmp62 + _tmp48 + _tmp49*_tmp62 - _tmp49 + _tmp50*_tmp62 - _tmp50 - _tmp52*_tmp62 + _tmp52 + _tmp53*_tmp62 - _tmp53 - _tmp55*_tmp62 + _tmp55 + _tmp56*_tmp62 - _tmp56 + _tmp57*_tmp62 - _tmp57 + _tmp58*_tmp62 - _tmp58 - _tmp59*_tmp62 + _tmp59 - _tmp60*_tmp62 + _tmp60 + _tmp62*_tmp67 - _tmp62*_tmp68 - _tmp62*_tmp69 - _tmp62*_tmp70 + _tmp62*_tmp71 + _tmp62*_tmp72 + _tmp67 - _tmp68 - _tmp69 - _tmp70 + _tmp71 + _tmp72 + _tmp73*_tmp74 - _tmp73*_tmp76 - _tmp73*_tmp77 + _tmp73*_tmp78 - _tmp74*_tmp75 + _tmp75*_tmp76 + _tmp75*_tmp77 - _tmp75*_tmp78)*math.cos(_tmp63) + _tmp26*_tmp65*(_tmp18*_tmp47 + _tmp18*_tmp48 + _tmp18*_tmp49 + _tmp18*_tmp50 + _tmp18*_tmp52 - _tmp18*_tmp53 - _tmp18*_tmp55 + _tmp18*_tmp56 - _tmp18*_tmp57 - _tmp18*_tmp58 - _tmp18*_tmp59 - _tmp18*_tmp60 - _tmp29*_tmp62 + _tmp29 - _tmp31*_tmp62 + _tmp31 - _tmp33*_tmp62 + _tmp33 - _tmp34*_tmp62 + _tmp34 - _tmp38*_tmp62 - _tmp38 + _tmp39*_tmp62 + _tmp39 + _tmp40*_tmp62 + _tmp40 - _tmp42*_tmp62 - _tmp42 + _tmp43*_tmp62 - _tmp43 + _tmp44*_tmp62 - _tmp44 + _tmp45*_tmp62 - _tmp45 + _tmp46*_tmp62 - _tmp46)*math.sin(_tmp63) + _tmp8*_tmp95*(-_tmp100*_tmp86 - _tmp100*_tmp91 + _tmp101*_tmp84 + _tmp101*_tmp87 + _tmp102*_tmp27 - _tmp102*_tmp32 - _tmp103*_tmp27 + _tmp103*_tmp32 - _tmp80*y0 + _tmp80*yf + _tmp84*_tmp99 - _tmp86*_tmp98 + _tmp87*_tmp99 - _tmp90*x0 + _tmp90*xf - _tmp91*_tmp98 + _tmp96*y0 - _tmp96*yf + _tmp97*x0 - _tmp97*xf) + (1/8)*_tmp95*(2*_tmp0*_tmp1*_tmp61*_tmp89*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp2*_tmp61*_tmp89*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp27*_tmp61*_tmp89*x0*xf + 2*_tmp0*_tmp27*_tmp61*_tmp89*y0*yf + 2*_tmp0*_tmp3*_tmp61*_tmp89*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp32*_tmp61*_tmp89*x0*xf + 2*_tmp0*_tmp32*_tmp61*_tmp89*y0*yf + 2*_tmp0*_tmp4*_tmp61*_tmp89*theta_l_dot*theta_r_dot - _tmp104*_tmp62 - _tmp104 - _tmp105*_tmp62 - _tmp105 - _tmp106*_tmp62 - _tmp106 - _tmp107*_tmp62 - _tmp107 - _tmp108*_tmp62 - _tmp108 - _tmp109*_tmp62 - _tmp109 - _tmp110*_tmp62 - _tmp110 - _tmp111*_tmp62 - _tmp111 - _tmp112*_tmp5*_tmp61 - _tmp112*_tmp6*_tmp61 - _tmp112 + 2*_tmp27*_tmp89*x0*xf + 2*_tmp27*_tmp89*y0*yf + 2*_tmp27 + 2*_tmp32*_tmp89*x0*xf + 2*_tmp32*_tmp89*y0*yf + 2*_tmp32 - _tmp51*_tmp92 - _tmp54*_tmp92 - _tmp69*_tmp89 - _tmp70*_tmp89 - _tmp71*_tmp89 - _tmp72*_tmp89 + 4*_tmp89*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp89*theta_l_dot*theta_r_dot*y0*yf + 4*theta_l_dot*theta_r_dot), 0, ]
    _Mr = [[_tmp117, _tmp118, ], [_tmp118, _tmp117, ], ]
    _Vr = [-_tmp119*_tmp120*theta_l_dot, _tmp119*_tmp120*theta_r_dot, ]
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


def circle_modified_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, a1, a2, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (121)
    _tmp0 = L**2
    _tmp1 = x0**2
    _tmp2 = xf**2
    _tmp3 = y0**2
    _tmp4 = yf**2
    _tmp5 = x0*xf
    _tmp6 = y0*yf
    _tmp7 = x0 - xf
    _tmp8 = np.cos(phi)
    _tmp9 = 2*L
    _tmp10 = y0 - yf
    _tmp11 = np.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*_tmp9 + _tmp2 + _tmp3 + _tmp4 - 2*_tmp5 - 2*_tmp6 + _tmp7*_tmp8*_tmp9
    _tmp13 = 1/np.sqrt(_tmp12)
    _tmp14 = (1/2)*r
    _tmp15 = _tmp13*_tmp14
    _tmp16 = L*_tmp15
    _tmp17 = 1/b
    _tmp18 = L*_tmp17
    _tmp19 = _tmp18*x0 - _tmp18*xf
    _tmp20 = _tmp11*_tmp15
    _tmp21 = _tmp18*y0
    _tmp22 = _tmp18*yf
    _tmp23 = _tmp21 - _tmp22
    _tmp24 = _tmp15*_tmp8
    _tmp25 = a1*a2
    _tmp26 = _tmp12**(-3/2)
    _tmp27 = theta_l_dot**2
    _tmp28 = x0*yf
    _tmp29 = _tmp27*_tmp28
    _tmp30 = xf*y0
    _tmp31 = _tmp27*_tmp30
    _tmp32 = theta_r_dot**2
    _tmp33 = _tmp28*_tmp32
    _tmp34 = _tmp30*_tmp32
    _tmp35 = x0*y0
    _tmp36 = theta_l_dot*theta_r_dot
    _tmp37 = 2*_tmp36
    _tmp38 = _tmp35*_tmp37
    _tmp39 = _tmp28*_tmp37
    _tmp40 = _tmp30*_tmp37
    _tmp41 = xf*yf
    _tmp42 = _tmp37*_tmp41
    _tmp43 = _tmp27*_tmp35
    _tmp44 = _tmp27*_tmp41
    _tmp45 = _tmp32*_tmp35
    _tmp46 = _tmp32*_tmp41
    _tmp47 = _tmp27*_tmp3
    _tmp48 = _tmp27*_tmp4
    _tmp49 = _tmp1*_tmp32
    _tmp50 = _tmp2*_tmp32
    _tmp51 = 2*_tmp27
    _tmp52 = _tmp5*_tmp51
    _tmp53 = _tmp51*_tmp6
    _tmp54 = 2*_tmp32
    _tmp55 = _tmp5*_tmp54
    _tmp56 = _tmp54*_tmp6
    _tmp57 = _tmp1*_tmp27
    _tmp58 = _tmp2*_tmp27
    _tmp59 = _tmp3*_tmp32
    _tmp60 = _tmp32*_tmp4
    _tmp61 = 1/b**2
    _tmp62 = _tmp0*_tmp61
    _tmp63 = 2*phi
    _tmp64 = r**2
    _tmp65 = (1/4)*_tmp64
    _tmp66 = 4*_tmp36
    _tmp67 = _tmp5*_tmp66
    _tmp68 = _tmp6*_tmp66
    _tmp69 = _tmp1*_tmp37
    _tmp70 = _tmp2*_tmp37
    _tmp71 = _tmp3*_tmp37
    _tmp72 = _tmp37*_tmp4
    _tmp73 = 4*_tmp21
    _tmp74 = _tmp27*x0
    _tmp75 = 4*_tmp22
    _tmp76 = _tmp27*xf
    _tmp77 = _tmp32*x0
    _tmp78 = _tmp32*xf
    _tmp79 = (1/4)*_tmp17
    _tmp80 = _tmp27*_tmp79
    _tmp81 = (1/2)*yf
    _tmp82 = L*_tmp36
    _tmp83 = _tmp61*_tmp82
    _tmp84 = L*_tmp27
    _tmp85 = _tmp84*y0
    _tmp86 = (1/4)*_tmp61
    _tmp87 = L*_tmp32
    _tmp88 = _tmp87*y0
    _tmp89 = 1/_tmp12
    _tmp90 = _tmp82*_tmp89
    _tmp91 = (1/2)*_tmp89
    _tmp92 = _tmp0*_tmp89
    _tmp93 = _tmp17*_tmp92
    _tmp94 = (1/2)*_tmp93
    _tmp95 = _tmp13*_tmp64
    _tmp96 = _tmp32*_tmp79
    _tmp97 = (1/2)*_tmp83
    _tmp98 = _tmp84*x0
    _tmp99 = _tmp86*xf
    _tmp100 = L*_tmp77
    _tmp101 = _tmp91*xf
    _tmp102 = (1/2)*_tmp93*y0
    _tmp103 = _tmp81*_tmp93
    _tmp104 = _tmp57*_tmp89
    _tmp105 = _tmp58*_tmp89
    _tmp106 = _tmp47*_tmp89
    _tmp107 = _tmp48*_tmp89
    _tmp108 = _tmp49*_tmp89
    _tmp109 = _tmp50*_tmp89
    _tmp110 = _tmp59*_tmp89
    _tmp111 = _tmp60*_tmp89
    _tmp112 = _tmp66*_tmp92
    _tmp113 = _tmp65*m_c
    _tmp114 = I_c*_tmp61
    _tmp115 = I_m*_tmp61
    _tmp116 = _tmp61*d**2
    _tmp117 = I_w + _tmp113*_tmp116 + _tmp113 + _tmp114*_tmp65 + (1/2)*_tmp115*_tmp64 + _tmp64*m_w
    _tmp118 = _tmp65*(-_tmp114 - 2*_tmp115 - _tmp116*m_c + m_c)
    _tmp119 = theta_l_dot - theta_r_dot
    _tmp120 = _tmp86*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp16 + _tmp20*(-_tmp19 + y0 - yf) + _tmp24*(_tmp23 + _tmp7)
    _Phi[..., 0, 1] = _tmp16 + _tmp20*(_tmp10 + _tmp19) + _tmp24*(-_tmp23 + x0 - xf)
    _Phi[..., 1, 0] = _tmp14*(-_tmp25 + a1 + a2)
    _Phi[..., 1, 1] = _tmp14*(_tmp25 + a1 - a2)
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp11*_tmp95*((1/4)*L*_tmp27*_tmp61*yf + (1/2)*L*_tmp27*_tmp89*yf + (1/4)*L*_tmp32*_tmp61*yf + (1/2)*L*_tmp32*_tmp89*yf + (1/2)*L*_tmp61*theta_l_dot*theta_r_dot*y0 + L*_tmp89*theta_l_dot*theta_r_dot*yf + (1/2)*_tmp0*_tmp17*_tmp27*_tmp89*xf + (1/2)*_tmp0*_tmp17*_tmp32*_tmp89*x0 + (1/4)*_tmp17*_tmp27*x0 + (1/4)*_tmp17*_tmp32*xf - _tmp27*_tmp94*x0 - _tmp77*_tmp79 - _tmp78*_tmp94 - _tmp80*xf - _tmp81*_tmp83 - _tmp85*_tmp86 - _tmp85*_tmp91 - _tmp86*_tmp88 - _tmp88*_tmp91 - _tmp90*y0) + (1/8)*_tmp26*_tmp64*(-_tmp47*_tmp62 + _tmp47 - _tmp48*_tmp62 + _tmp48 + _tmp49*_tmp62 - _tmp49 + _tmp50*_tmp62 - _tmp50 - _tmp52*_tmp62 + _tmp52 + _tmp53*_tmp62 - _tmp53 - _tmp55*_tmp62 + _tmp55 + _tmp56*_tmp62 - _tmp56 + _tmp57*_tmp62 - _tmp57 + _tmp58*_tmp62 - _tmp58 - _tmp59*_tmp62 + _tmp59 - _tmp60*_tmp62 + _tmp60 + _tmp62*_tmp67 - _tmp62*_tmp68 - _tmp62*_tmp69 - _tmp62*_tmp70 + _tmp62*_tmp71 + _tmp62*_tmp72 + _tmp67 - _tmp68 - _tmp69 - _tmp70 + _tmp71 + _tmp72 + _tmp73*_tmp74 - _tmp73*_tmp76 - _tmp73*_tmp77 + _tmp73*_tmp78 - _tmp74*_tmp75 + _tmp75*_tmp76 + _tmp75*_tmp77 - _tmp75*_tmp78)*np.cos(_tmp63) + _tmp26*_tmp65*(_tmp18*_tmp47 + _tmp18*_tmp48 + _tmp18*_tmp49 + _tmp18*_tmp50 + _tmp18*_tmp52 - _tmp18*_tmp53 - _tmp18*_tmp55 + _tmp18*_tmp56 - _tmp18*_tmp57 - _tmp18*_tmp58 - _tmp18*_tmp59 - _tmp18*_tmp60 - _tmp29*_tmp62 + _tmp29 - _tmp31*_tmp62 + _tmp31 - _tmp33*_tmp62 + _tmp33 - _tmp34*_tmp62 + _tmp34 - _tmp38*_tmp62 - _tmp38 + _tmp39*_tmp62 + _tmp39 + _tmp40*_tmp62 + _tmp40 - _tmp42*_tmp62 - _tmp42 + _tmp43*_tmp62 - _tmp43 + _tmp44*_tmp62 - _tmp44 + _tmp45*_tmp62 - _tmp45 + _tmp46*_tmp62 - _tmp46)*np.sin(_tmp63) + _tmp8*_tmp95*(-_tmp100*_tmp86 - _tmp100*_tmp91 + _tmp101*_tmp84 + _tmp101*_tmp87 + _tmp102*_tmp27 - _tmp102*_tmp32 - _tmp103*_tmp27 + _tmp103*_tmp32 - _tmp80*y0 + _tmp80*yf + _tmp84*_tmp99 - _tmp86*_tmp98 + _tmp87*_tmp99 - _tmp90*x0 + _tmp90*xf - _tmp91*_tmp98 + _tmp96*y0 - _tmp96*yf + _tmp97*x0 - _tmp97*xf) + (1/8)*_tmp95*(2*_tmp0*_tmp1*_tmp61*_tmp89*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp2*_tmp61*_tmp89*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp27*_tmp61*_tmp89*x0*xf + 2*_tmp0*_tmp27*_tmp61*_tmp89*y0*yf + 2*_tmp0*_tmp3*_tmp61*_tmp89*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp32*_tmp61*_tmp89*x0*xf + 2*_tmp0*_tmp32*_tmp61*_tmp89*y0*yf + 2*_tmp0*_tmp4*_tmp61*_tmp89*theta_l_dot*theta_r_dot - _tmp104*_tmp62 - _tmp104 - _tmp105*_tmp62 - _tmp105 - _tmp106*_tmp62 - _tmp106 - _tmp107*_tmp62 - _tmp107 - _tmp108*_tmp62 - _tmp108 - _tmp109*_tmp62 - _tmp109 - _tmp110*_tmp62 - _tmp110 - _tmp111*_tmp62 - _tmp111 - _tmp112*_tmp5*_tmp61 - _tmp112*_tmp6*_tmp61 - _tmp112 + 2*_tmp27*_tmp89*x0*xf + 2*_tmp27*_tmp89*y0*yf + 2*_tmp27 + 2*_tmp32*_tmp89*x0*xf + 2*_tmp32*_tmp89*y0*yf + 2*_tmp32 - _tmp51*_tmp92 - _tmp54*_tmp92 - _tmp69*_tmp89 - _tmp70*_tmp89 - _tmp71*_tmp89 - _tmp72*_tmp89 + 4*_tmp89*theta_l_dot*theta_r_dot*x0*xf + 4*_tmp89*theta_l_dot*theta_r_dot*y0*yf + 4*theta_l_dot*theta_r_dot)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp117
    _Mr[..., 0, 1] = _tmp118
    _Mr[..., 1, 0] = _tmp118
    _Mr[..., 1, 1] = _tmp117
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp119*_tmp120*theta_l_dot
    _Vr[..., 1] = _tmp119*_tmp120*theta_r_dot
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
    # Total ops: 579
    return _out


def _line_modified_output_single(_q, _eta, _c, _p):
    """line_modified_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    _out = [_tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C), _tmp3*a1*(theta_l_dot + theta_r_dot) + _tmp3*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8), ]
    return _out


def line_modified_output(q, eta, c, p):
    """Distance to a line and modified speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (10)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out[..., 1] = _tmp3*a1*(theta_l_dot + theta_r_dot) + _tmp3*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8)
    # Total ops: 48
    return _out


def _line_modified_decoupling_single(_q, _eta, _c, _p):
    """line_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/math.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*math.sin(phi)
    _tmp7 = a1*a2
    _out = [[_tmp4*(A + _tmp1) + _tmp6*(B - _tmp5), _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5), ], [_tmp2*(-_tmp7 + a1 + a2), _tmp2*(_tmp7 + a1 - a2), ], ]
    return _out


def line_modified_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (line_modified).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/np.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*np.sin(phi)
    _tmp7 = a1*a2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out[..., 0, 1] = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    _out[..., 1, 0] = _tmp2*(-_tmp7 + a1 + a2)
    _out[..., 1, 1] = _tmp2*(_tmp7 + a1 - a2)
    # Total ops: 31
    return _out


def _line_modified_drift_single(_q, _eta, _c, _p):
    """line_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_r_dot**2
    _tmp1 = A*_tmp0
    _tmp2 = theta_l_dot**2
    _tmp3 = B*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = (1/4)*_tmp4*r**2/math.sqrt(A**2 + B**2)
    _out = [_tmp6*(A*_tmp2 + 2*B*L*_tmp4*theta_l_dot*theta_r_dot - B*_tmp0*_tmp5 - _tmp1 - _tmp3*_tmp5)*math.sin(phi) + _tmp6*(2*A*L*_tmp4*theta_l_dot*theta_r_dot - A*_tmp2*_tmp5 + B*_tmp0 - _tmp1*_tmp5 - _tmp3)*math.cos(phi), 0, ]
    return _out


def line_modified_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (line_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, _, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (7)
    _tmp0 = theta_r_dot**2
    _tmp1 = A*_tmp0
    _tmp2 = theta_l_dot**2
    _tmp3 = B*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = (1/4)*_tmp4*r**2/np.sqrt(A**2 + B**2)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp6*(A*_tmp2 + 2*B*L*_tmp4*theta_l_dot*theta_r_dot - B*_tmp0*_tmp5 - _tmp1 - _tmp3*_tmp5)*np.sin(phi) + _tmp6*(2*A*L*_tmp4*theta_l_dot*theta_r_dot - A*_tmp2*_tmp5 + B*_tmp0 - _tmp1*_tmp5 - _tmp3)*np.cos(phi)
    # Total ops: 48
    return _out


def _line_modified_det_decoupling_single(_q, _eta, _c, _p):
    """line_modified_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = a2*b
    _out = [(1/2)*r**2*(-A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b)/(b*math.sqrt(A**2 + B**2)), ]
    return _out


def line_modified_det_decoupling(q, eta, c, p):
    """Det Phi (line_modified).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = a2*b
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*r**2*(-A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b)/(b*np.sqrt(A**2 + B**2))
    # Total ops: 36
    return _out[..., 0]


def _line_modified_det_factors_single(_q, _eta, _c, _p):
    """line_modified_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = a2*b
    _out = [r, -A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b, b, A**2 + B**2, ]
    return _out


def line_modified_det_factors(q, eta, c, p):
    """Factors of det Phi (line_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = a2*b
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = r
    _out[..., 1] = -A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b
    _out[..., 2] = b
    _out[..., 3] = A**2 + B**2
    # Total ops: 29
    return _out


def _line_modified_det_factors_D_q_single(_q, _eta, _c, _p):
    """line_modified_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*a1
    _tmp2 = math.sin(phi)
    _tmp3 = a2*b
    _tmp4 = (1/2)*r*(-A*_tmp0*_tmp1 - A*_tmp2*_tmp3*a1 + A*_tmp2*a2*b - B*_tmp0*_tmp3 + B*_tmp0*a1*a2*b - B*_tmp1*_tmp2)/b
    _out = [[0, 0, 0, 0, ], [0, 0, _tmp4, -_tmp4, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return _out


def line_modified_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (line_modified) with respect to q.

    Returns shape (..., 4, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (5)
    _tmp0 = np.cos(phi)
    _tmp1 = L*a1
    _tmp2 = np.sin(phi)
    _tmp3 = a2*b
    _tmp4 = (1/2)*r*(-A*_tmp0*_tmp1 - A*_tmp2*_tmp3*a1 + A*_tmp2*a2*b - B*_tmp0*_tmp3 + B*_tmp0*a1*a2*b - B*_tmp1*_tmp2)/b
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 1, 2] = _tmp4
    _out[..., 1, 3] = -_tmp4
    # Total ops: 29
    return _out


def _line_modified_tracking_terms_single(_q, _eta, _c, _p):
    """line_modified_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A**2 + B**2
    _tmp1 = 1/math.sqrt(_tmp0)
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*theta_l_dot
    _tmp8 = A*theta_r_dot
    _tmp9 = B*theta_r_dot
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = B*theta_l_dot
    _tmp13 = _tmp1*_tmp6
    _tmp14 = _tmp13*_tmp2
    _tmp15 = _tmp13*_tmp4
    _tmp16 = B*_tmp11
    _tmp17 = A*_tmp11
    _tmp18 = a1*a2
    _tmp19 = theta_r_dot**2
    _tmp20 = A*_tmp19
    _tmp21 = theta_l_dot**2
    _tmp22 = B*_tmp21
    _tmp23 = (1/4)*_tmp1*_tmp10*r**2
    _tmp24 = _tmp5*a1
    _tmp25 = a2*b
    _tmp26 = B*_tmp25
    _tmp27 = _tmp10*_tmp6*(-A*_tmp18*_tmp4*b - A*_tmp3*a1 + A*_tmp4*a2*b + B*_tmp2*a1*a2*b - B*_tmp24 - _tmp2*_tmp26)
    _out = [_tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C), _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp14*(-_tmp11*_tmp12 + _tmp11*_tmp9 + _tmp7 + _tmp8) + _tmp15*(_tmp11*_tmp7 - _tmp11*_tmp8 + _tmp12 + _tmp9), _tmp14*(A + _tmp16) + _tmp15*(B - _tmp17), _tmp14*(A - _tmp16) + _tmp15*(B + _tmp17), _tmp6*(-_tmp18 + a1 + a2), _tmp6*(_tmp18 + a1 - a2), _tmp2*_tmp23*(2*A*L*_tmp10*theta_l_dot*theta_r_dot - A*_tmp11*_tmp21 + B*_tmp19 - _tmp11*_tmp20 - _tmp22) + _tmp23*_tmp4*(A*_tmp21 + 2*B*L*_tmp10*theta_l_dot*theta_r_dot - B*_tmp11*_tmp19 - _tmp11*_tmp22 - _tmp20), 0, r, -A*_tmp2*_tmp25 + A*_tmp2*a1*a2*b - A*_tmp24 + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp26*_tmp4, b, _tmp0, 0, 0, 0, 0, 0, 0, _tmp27, -_tmp27, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return _out


def line_modified_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line_modified).

    Returns shape (..., 29).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_tracking_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (28)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*theta_l_dot
    _tmp8 = A*theta_r_dot
    _tmp9 = B*theta_r_dot
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = B*theta_l_dot
    _tmp13 = _tmp1*_tmp6
    _tmp14 = _tmp13*_tmp2
    _tmp15 = _tmp13*_tmp4
    _tmp16 = B*_tmp11
    _tmp17 = A*_tmp11
    _tmp18 = a1*a2
    _tmp19 = theta_r_dot**2
    _tmp20 = A*_tmp19
    _tmp21 = theta_l_dot**2
    _tmp22 = B*_tmp21
    _tmp23 = (1/4)*_tmp1*_tmp10*r**2
    _tmp24 = _tmp5*a1
    _tmp25 = a2*b
    _tmp26 = B*_tmp25
    _tmp27 = _tmp10*_tmp6*(-A*_tmp18*_tmp4*b - A*_tmp3*a1 + A*_tmp4*a2*b + B*_tmp2*a1*a2*b - B*_tmp24 - _tmp2*_tmp26)
    # Outputs
    _out = np.zeros(_batch + (29,))
    _out[..., 0] = _tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C)
    _out[..., 1] = _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp14*(-_tmp11*_tmp12 + _tmp11*_tmp9 + _tmp7 + _tmp8) + _tmp15*(_tmp11*_tmp7 - _tmp11*_tmp8 + _tmp12 + _tmp9)
    _out[..., 3] = _tmp14*(A + _tmp16) + _tmp15*(B - _tmp17)
    _out[..., 4] = _tmp14*(A - _tmp16) + _tmp15*(B + _tmp17)
    _out[..., 5] = _tmp6*(-_tmp18 + a1 + a2)
    _out[..., 6] = _tmp6*(_tmp18 + a1 - a2)
    _out[..., 7] = _tmp2*_tmp23*(2*A*L*_tmp10*theta_l_dot*theta_r_dot - A*_tmp11*_tmp21 + B*_tmp19 - _tmp11*_tmp20 - _tmp22) + _tmp23*_tmp4*(A*_tmp21 + 2*B*L*_tmp10*theta_l_dot*theta_r_dot - B*_tmp11*_tmp19 - _tmp11*_tmp22 - _tmp20)
    _out[..., 9] = r
    _out[..., 10] = -A*_tmp2*_tmp25 + A*_tmp2*a1*a2*b - A*_tmp24 + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp26*_tmp4
    _out[..., 11] = b
    _out[..., 12] = _tmp0
    _out[..., 19] = _tmp27
    _out[..., 20] = -_tmp27
    # Total ops: 152
    return _out


def _line_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = math.cos(phi)
    _tmp4 = 1/math.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = math.sin(phi)
    _tmp10 = _tmp6*_tmp9
    _tmp11 = a1*a2
    _tmp12 = theta_r_dot**2
    _tmp13 = A*_tmp12
    _tmp14 = theta_l_dot**2
    _tmp15 = B*_tmp14
    _tmp16 = r**2
    _tmp17 = (1/4)*_tmp16
    _tmp18 = _tmp0*_tmp17*_tmp4
    _tmp19 = _tmp17*m_c
    _tmp20 = 1/b**2
    _tmp21 = I_c*_tmp20
    _tmp22 = I_m*_tmp20
    _tmp23 = _tmp20*d**2
    _tmp24 = I_w + (1/2)*_tmp16*_tmp22 + _tmp16*m_w + _tmp17*_tmp21 + _tmp19*_tmp23 + _tmp19
    _tmp25 = _tmp17*(-_tmp21 - 2*_tmp22 - _tmp23*m_c + m_c)
    _tmp26 = theta_l_dot - theta_r_dot
    _tmp27 = (1/4)*_tmp20*d*m_c*r**3
    _Phi = [[_tmp10*(B - _tmp8) + _tmp7*(A + _tmp2), _tmp10*(B + _tmp8) + _tmp7*(A - _tmp2), ], [_tmp5*(-_tmp11 + a1 + a2), _tmp5*(_tmp11 + a1 - a2), ], ]
    _drift = [_tmp18*_tmp3*(2*A*L*_tmp0*theta_l_dot*theta_r_dot - A*_tmp1*_tmp14 + B*_tmp12 - _tmp1*_tmp13 - _tmp15) + _tmp18*_tmp9*(A*_tmp14 + 2*B*L*_tmp0*theta_l_dot*theta_r_dot - B*_tmp1*_tmp12 - _tmp1*_tmp15 - _tmp13), 0, ]
    _Mr = [[_tmp24, _tmp25, ], [_tmp25, _tmp24, ], ]
    _Vr = [-_tmp26*_tmp27*theta_l_dot, _tmp26*_tmp27*theta_r_dot, ]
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


def line_modified_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, a1, a2, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (28)
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = np.cos(phi)
    _tmp4 = 1/np.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = np.sin(phi)
    _tmp10 = _tmp6*_tmp9
    _tmp11 = a1*a2
    _tmp12 = theta_r_dot**2
    _tmp13 = A*_tmp12
    _tmp14 = theta_l_dot**2
    _tmp15 = B*_tmp14
    _tmp16 = r**2
    _tmp17 = (1/4)*_tmp16
    _tmp18 = _tmp0*_tmp17*_tmp4
    _tmp19 = _tmp17*m_c
    _tmp20 = 1/b**2
    _tmp21 = I_c*_tmp20
    _tmp22 = I_m*_tmp20
    _tmp23 = _tmp20*d**2
    _tmp24 = I_w + (1/2)*_tmp16*_tmp22 + _tmp16*m_w + _tmp17*_tmp21 + _tmp19*_tmp23 + _tmp19
    _tmp25 = _tmp17*(-_tmp21 - 2*_tmp22 - _tmp23*m_c + m_c)
    _tmp26 = theta_l_dot - theta_r_dot
    _tmp27 = (1/4)*_tmp20*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp10*(B - _tmp8) + _tmp7*(A + _tmp2)
    _Phi[..., 0, 1] = _tmp10*(B + _tmp8) + _tmp7*(A - _tmp2)
    _Phi[..., 1, 0] = _tmp5*(-_tmp11 + a1 + a2)
    _Phi[..., 1, 1] = _tmp5*(_tmp11 + a1 - a2)
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp18*_tmp3*(2*A*L*_tmp0*theta_l_dot*theta_r_dot - A*_tmp1*_tmp14 + B*_tmp12 - _tmp1*_tmp13 - _tmp15) + _tmp18*_tmp9*(A*_tmp14 + 2*B*L*_tmp0*theta_l_dot*theta_r_dot - B*_tmp1*_tmp12 - _tmp1*_tmp15 - _tmp13)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp24
    _Mr[..., 0, 1] = _tmp25
    _Mr[..., 1, 0] = _tmp25
    _Mr[..., 1, 1] = _tmp24
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp26*_tmp27*theta_l_dot
    _Vr[..., 1] = _tmp26*_tmp27*theta_r_dot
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
    # Total ops: 106
    return _out
