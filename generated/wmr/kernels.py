# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4b50cdd61a1654c0a906a74ca87b7e34dc572c052cb86e4f212ceafc87a2697b
# content:  sha256:cffc8f121078024f6e169f3f1da12d8d0b88bd1c7a4e9132524a7753f841efc1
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
    "mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "mass matrix M(q)"},
    "bias": {"args": ["q", "qd", "p"], "shape": [4], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)"},
    "input_matrix": {"args": ["q", "p"], "shape": [4, 2], "meaning": "input matrix E(q)"},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 4], "meaning": "constraint matrix A(q)"},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027"},
    "null_space": {"args": ["q", "p"], "shape": [4, 2], "meaning": "null-space basis S(q), q\u0027 = S eta"},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S"},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V"},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta"},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [6], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]"},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)"},
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "look-ahead point (xL, yL): outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"]},
    "lookahead_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (lookahead)"},
    "lookahead_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (lookahead)"},
    "lookahead_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (lookahead)"},
    "lookahead_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (lookahead), ordered as the manifest\u0027s singular_set"},
    "lookahead_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 4], "meaning": "Jacobian of the det Phi factors (lookahead) with respect to q"},
    "lookahead_tracking_terms": {"args": ["q", "eta", "p"], "shape": [25], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (lookahead)", "entries": ["xL", "yL", "xL_dot", "yL_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l"]},
    "lookahead_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (lookahead)"},
    "circle_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"]},
    "circle_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle)"},
    "circle_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle)"},
    "circle_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle)"},
    "circle_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (circle), ordered as the manifest\u0027s singular_set"},
    "circle_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (circle) with respect to q"},
    "circle_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [34], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "factor5", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l", "dfactor5_dx0", "dfactor5_dy0", "dfactor5_dtheta_r", "dfactor5_dtheta_l"]},
    "circle_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle)"},
    "line_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a straight line and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"]},
    "line_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line)"},
    "line_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line)"},
    "line_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line)"},
    "line_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (line), ordered as the manifest\u0027s singular_set"},
    "line_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (line) with respect to q"},
    "line_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [34], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "factor5", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l", "dfactor5_dx0", "dfactor5_dy0", "dfactor5_dtheta_r", "dfactor5_dtheta_l"]},
    "line_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line)"},
    "circle_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"]},
    "circle_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle_modified)"},
    "circle_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle_modified)"},
    "circle_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle_modified)"},
    "circle_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (circle_modified), ordered as the manifest\u0027s singular_set"},
    "circle_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (circle_modified) with respect to q"},
    "circle_modified_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [29], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle_modified)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l"]},
    "circle_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle_modified)"},
    "line_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a line and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"]},
    "line_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line_modified)"},
    "line_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line_modified)"},
    "line_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line_modified)"},
    "line_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (line_modified), ordered as the manifest\u0027s singular_set"},
    "line_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (line_modified) with respect to q"},
    "line_modified_tracking_terms": {"args": ["q", "eta", "c", "p"], "shape": [29], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line_modified)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l"]},
    "line_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line_modified)"},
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
    _tmp8 = 2*I_m
    _tmp9 = b**2
    _tmp10 = d**2*m_c
    _tmp11 = _tmp0*_tmp9
    _tmp12 = (1/4)/_tmp9
    _tmp13 = _tmp12*(I_c*_tmp7 + 4*I_w*_tmp9 + _tmp10*_tmp7 + _tmp11*_tmp7 + _tmp7*_tmp8)
    _tmp14 = -_tmp12*_tmp7*(I_c + _tmp10 + _tmp11 + _tmp8)
    _out = [[_tmp1, 0, _tmp4, _tmp3, ], [0, _tmp1, _tmp5, _tmp6, ], [_tmp4, _tmp5, _tmp13, _tmp14, ], [_tmp3, _tmp6, _tmp14, _tmp13, ], ]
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
    # Intermediate terms (15)
    _tmp0 = 2*m_w
    _tmp1 = _tmp0 + m_c
    _tmp2 = (1/2)*d*m_c*r/b
    _tmp3 = _tmp2*np.sin(phi)
    _tmp4 = -_tmp3
    _tmp5 = _tmp2*np.cos(phi)
    _tmp6 = -_tmp5
    _tmp7 = r**2
    _tmp8 = 2*I_m
    _tmp9 = b**2
    _tmp10 = d**2*m_c
    _tmp11 = _tmp0*_tmp9
    _tmp12 = (1/4)/_tmp9
    _tmp13 = _tmp12*(I_c*_tmp7 + 4*I_w*_tmp9 + _tmp10*_tmp7 + _tmp11*_tmp7 + _tmp7*_tmp8)
    _tmp14 = -_tmp12*_tmp7*(I_c + _tmp10 + _tmp11 + _tmp8)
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
    _out[..., 2, 2] = _tmp13
    _out[..., 2, 3] = _tmp14
    _out[..., 3, 0] = _tmp3
    _out[..., 3, 1] = _tmp6
    _out[..., 3, 2] = _tmp14
    _out[..., 3, 3] = _tmp13
    # Total ops: 37
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, theta_r_dot, theta_l_dot, = _qd
    m_c, _, _, _, _, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = 1/b**2
    _tmp2 = r**2
    _tmp3 = theta_l_dot**2
    _tmp4 = (1/4)*_tmp1*_tmp2*d*m_c
    _tmp5 = _tmp0*_tmp4
    _tmp6 = theta_r_dot**2
    _tmp7 = math.sin(phi)
    _tmp8 = _tmp4*_tmp7
    _out = [(1/2)*_tmp0*_tmp1*_tmp2*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp5 - _tmp5*_tmp6, (1/2)*_tmp1*_tmp2*_tmp7*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp8 - _tmp6*_tmp8, 0, 0, ]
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
    # Intermediate terms (9)
    _tmp0 = np.cos(phi)
    _tmp1 = 1/b**2
    _tmp2 = r**2
    _tmp3 = theta_l_dot**2
    _tmp4 = (1/4)*_tmp1*_tmp2*d*m_c
    _tmp5 = _tmp0*_tmp4
    _tmp6 = theta_r_dot**2
    _tmp7 = np.sin(phi)
    _tmp8 = _tmp4*_tmp7
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = (1/2)*_tmp0*_tmp1*_tmp2*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp5 - _tmp5*_tmp6
    _out[..., 1] = (1/2)*_tmp1*_tmp2*_tmp7*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp8 - _tmp6*_tmp8
    # Total ops: 35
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
    _tmp1 = 2*I_m
    _tmp2 = b**2
    _tmp3 = 4*_tmp2
    _tmp4 = d**2*m_c
    _tmp5 = (1/4)/_tmp2
    _tmp6 = _tmp5*(I_c*_tmp0 + I_w*_tmp3 + _tmp0*_tmp1 + _tmp0*_tmp2*m_c + _tmp0*_tmp3*m_w + _tmp0*_tmp4)
    _tmp7 = _tmp0*_tmp5*(-I_c - _tmp1 + _tmp2*m_c - _tmp4)
    _out = [[_tmp6, _tmp7, ], [_tmp7, _tmp6, ], ]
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
    # Intermediate terms (8)
    _tmp0 = r**2
    _tmp1 = 2*I_m
    _tmp2 = b**2
    _tmp3 = 4*_tmp2
    _tmp4 = d**2*m_c
    _tmp5 = (1/4)/_tmp2
    _tmp6 = _tmp5*(I_c*_tmp0 + I_w*_tmp3 + _tmp0*_tmp1 + _tmp0*_tmp2*m_c + _tmp0*_tmp3*m_w + _tmp0*_tmp4)
    _tmp7 = _tmp0*_tmp5*(-I_c - _tmp1 + _tmp2*m_c - _tmp4)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp6
    _out[..., 0, 1] = _tmp7
    _out[..., 1, 0] = _tmp7
    _out[..., 1, 1] = _tmp6
    # Total ops: 28
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, _, _, _, _, d, b, r, _, = _p
    _tmp0 = 1/b**2
    _tmp1 = r**3
    _tmp2 = (1/4)*_tmp0*_tmp1*d*m_c
    _out = [(1/4)*_tmp0*_tmp1*d*m_c*theta_l_dot*theta_r_dot - _tmp2*theta_l_dot**2, _tmp2*theta_l_dot*theta_r_dot - _tmp2*theta_r_dot**2, ]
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
    # Intermediate terms (3)
    _tmp0 = 1/b**2
    _tmp1 = r**3
    _tmp2 = (1/4)*_tmp0*_tmp1*d*m_c
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = (1/4)*_tmp0*_tmp1*d*m_c*theta_l_dot*theta_r_dot - _tmp2*theta_l_dot**2
    _out[..., 1] = _tmp2*theta_l_dot*theta_r_dot - _tmp2*theta_r_dot**2
    # Total ops: 21
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = (1/2)*I_w
    _tmp2 = theta_r_dot**2
    _tmp3 = r**2
    _tmp4 = _tmp3*theta_l_dot*theta_r_dot
    _tmp5 = (1/4)*_tmp4
    _tmp6 = _tmp5*m_c
    _tmp7 = _tmp0*_tmp3
    _tmp8 = (1/8)*m_c
    _tmp9 = _tmp7*_tmp8
    _tmp10 = _tmp2*_tmp3
    _tmp11 = _tmp10*_tmp8
    _tmp12 = (1/2)*m_w
    _tmp13 = 1/b**2
    _tmp14 = _tmp13*_tmp7
    _tmp15 = (1/8)*I_c
    _tmp16 = _tmp10*_tmp13
    _tmp17 = (1/4)*I_m
    _tmp18 = _tmp13*d**2
    _out = [-I_c*_tmp13*_tmp5 - 1/2*I_m*_tmp13*_tmp4 + _tmp0*_tmp1 + _tmp1*_tmp2 + _tmp10*_tmp12 + _tmp11*_tmp18 + _tmp11 + _tmp12*_tmp7 + _tmp14*_tmp15 + _tmp14*_tmp17 + _tmp15*_tmp16 + _tmp16*_tmp17 - _tmp18*_tmp6 + _tmp18*_tmp9 + _tmp6 + _tmp9, ]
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
    # Intermediate terms (19)
    _tmp0 = theta_l_dot**2
    _tmp1 = (1/2)*I_w
    _tmp2 = theta_r_dot**2
    _tmp3 = r**2
    _tmp4 = _tmp3*theta_l_dot*theta_r_dot
    _tmp5 = (1/4)*_tmp4
    _tmp6 = _tmp5*m_c
    _tmp7 = _tmp0*_tmp3
    _tmp8 = (1/8)*m_c
    _tmp9 = _tmp7*_tmp8
    _tmp10 = _tmp2*_tmp3
    _tmp11 = _tmp10*_tmp8
    _tmp12 = (1/2)*m_w
    _tmp13 = 1/b**2
    _tmp14 = _tmp13*_tmp7
    _tmp15 = (1/8)*I_c
    _tmp16 = _tmp10*_tmp13
    _tmp17 = (1/4)*I_m
    _tmp18 = _tmp13*d**2
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -I_c*_tmp13*_tmp5 - 1/2*I_m*_tmp13*_tmp4 + _tmp0*_tmp1 + _tmp1*_tmp2 + _tmp10*_tmp12 + _tmp11*_tmp18 + _tmp11 + _tmp12*_tmp7 + _tmp14*_tmp15 + _tmp14*_tmp17 + _tmp15*_tmp16 + _tmp16*_tmp17 - _tmp18*_tmp6 + _tmp18*_tmp9 + _tmp6 + _tmp9
    # Total ops: 53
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
    _tmp4 = 2*I_m
    _tmp5 = b**2
    _tmp6 = 4*_tmp5
    _tmp7 = d**2*m_c
    _tmp8 = 1/_tmp5
    _tmp9 = (1/4)*_tmp8
    _tmp10 = _tmp9*(I_c*_tmp3 + I_w*_tmp6 + _tmp3*_tmp4 + _tmp3*_tmp5*m_c + _tmp3*_tmp6*m_w + _tmp3*_tmp7)
    _tmp11 = _tmp3*_tmp9*(-I_c - _tmp4 + _tmp5*m_c - _tmp7)
    _tmp12 = r**3
    _tmp13 = _tmp12*_tmp9*d*m_c
    _qdot = [_tmp1*theta_l_dot + _tmp1*theta_r_dot, _tmp2*theta_l_dot + _tmp2*theta_r_dot, theta_r_dot, theta_l_dot, ]
    _Mr = [[_tmp10, _tmp11, ], [_tmp11, _tmp10, ], ]
    _Vr = [(1/4)*_tmp12*_tmp8*d*m_c*theta_l_dot*theta_r_dot - _tmp13*theta_l_dot**2, _tmp13*theta_l_dot*theta_r_dot - _tmp13*theta_r_dot**2, ]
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
    _tmp4 = 2*I_m
    _tmp5 = b**2
    _tmp6 = 4*_tmp5
    _tmp7 = d**2*m_c
    _tmp8 = 1/_tmp5
    _tmp9 = (1/4)*_tmp8
    _tmp10 = _tmp9*(I_c*_tmp3 + I_w*_tmp6 + _tmp3*_tmp4 + _tmp3*_tmp5*m_c + _tmp3*_tmp6*m_w + _tmp3*_tmp7)
    _tmp11 = _tmp3*_tmp9*(-I_c - _tmp4 + _tmp5*m_c - _tmp7)
    _tmp12 = r**3
    _tmp13 = _tmp12*_tmp9*d*m_c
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
    _Vr[..., 0] = (1/4)*_tmp12*_tmp8*d*m_c*theta_l_dot*theta_r_dot - _tmp13*theta_l_dot**2
    _Vr[..., 1] = _tmp13*theta_l_dot*theta_r_dot - _tmp13*theta_r_dot**2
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
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = 2*I_m
    _tmp2 = b**2
    _tmp3 = 4*_tmp2
    _tmp4 = d**2*m_c
    _tmp5 = 1/_tmp2
    _tmp6 = (1/4)*_tmp5
    _tmp7 = _tmp6*(I_c*_tmp0 + I_w*_tmp3 + _tmp0*_tmp1 + _tmp0*_tmp2*m_c + _tmp0*_tmp3*m_w + _tmp0*_tmp4)
    _tmp8 = _tmp0*_tmp6*(-I_c - _tmp1 + _tmp2*m_c - _tmp4)
    _tmp9 = r**3
    _tmp10 = _tmp6*_tmp9*d*m_c
    _Mr = [[_tmp7, _tmp8, ], [_tmp8, _tmp7, ], ]
    _Vr = [-_tmp10*theta_l_dot**2 + (1/4)*_tmp5*_tmp9*d*m_c*theta_l_dot*theta_r_dot, _tmp10*theta_l_dot*theta_r_dot - _tmp10*theta_r_dot**2, ]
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
    _tmp1 = 2*I_m
    _tmp2 = b**2
    _tmp3 = 4*_tmp2
    _tmp4 = d**2*m_c
    _tmp5 = 1/_tmp2
    _tmp6 = (1/4)*_tmp5
    _tmp7 = _tmp6*(I_c*_tmp0 + I_w*_tmp3 + _tmp0*_tmp1 + _tmp0*_tmp2*m_c + _tmp0*_tmp3*m_w + _tmp0*_tmp4)
    _tmp8 = _tmp0*_tmp6*(-I_c - _tmp1 + _tmp2*m_c - _tmp4)
    _tmp9 = r**3
    _tmp10 = _tmp6*_tmp9*d*m_c
    # Outputs
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp7
    _Mr[..., 0, 1] = _tmp8
    _Mr[..., 1, 0] = _tmp8
    _Mr[..., 1, 1] = _tmp7
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp10*theta_l_dot**2 + (1/4)*_tmp5*_tmp9*d*m_c*theta_l_dot*theta_r_dot
    _Vr[..., 1] = _tmp10*theta_l_dot*theta_r_dot - _tmp10*theta_r_dot**2
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 46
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
    _tmp13 = (1/4)*_tmp12*_tmp4
    _tmp14 = b**2
    _tmp15 = 1/_tmp14
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp12*_tmp16
    _tmp18 = L*_tmp17*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp19 = 2*I_m
    _tmp20 = 4*_tmp14
    _tmp21 = d**2*m_c
    _tmp22 = _tmp16*(I_c*_tmp12 + I_w*_tmp20 + _tmp12*_tmp14*m_c + _tmp12*_tmp19 + _tmp12*_tmp20*m_w + _tmp12*_tmp21)
    _tmp23 = _tmp17*(-I_c + _tmp14*m_c - _tmp19 - _tmp21)
    _tmp24 = r**3
    _tmp25 = _tmp16*_tmp24*d*m_c
    _Phi = [[(1/2)*_tmp0*r - _tmp6, _tmp6 + _tmp7, ], [_tmp3 + _tmp8, (1/2)*_tmp1*r - _tmp8, ], ]
    _drift = [_tmp0*_tmp18 + _tmp1*_tmp11*_tmp13, -_tmp0*_tmp11*_tmp13 + _tmp1*_tmp18, ]
    _Mr = [[_tmp22, _tmp23, ], [_tmp23, _tmp22, ], ]
    _Vr = [(1/4)*_tmp15*_tmp24*d*m_c*theta_l_dot*theta_r_dot - _tmp25*_tmp9, -_tmp10*_tmp25 + _tmp25*theta_l_dot*theta_r_dot, ]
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
    # Intermediate terms (26)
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
    _tmp13 = (1/4)*_tmp12*_tmp4
    _tmp14 = b**2
    _tmp15 = 1/_tmp14
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp12*_tmp16
    _tmp18 = L*_tmp17*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp19 = 2*I_m
    _tmp20 = 4*_tmp14
    _tmp21 = d**2*m_c
    _tmp22 = _tmp16*(I_c*_tmp12 + I_w*_tmp20 + _tmp12*_tmp14*m_c + _tmp12*_tmp19 + _tmp12*_tmp20*m_w + _tmp12*_tmp21)
    _tmp23 = _tmp17*(-I_c + _tmp14*m_c - _tmp19 - _tmp21)
    _tmp24 = r**3
    _tmp25 = _tmp16*_tmp24*d*m_c
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = (1/2)*_tmp0*r - _tmp6
    _Phi[..., 0, 1] = _tmp6 + _tmp7
    _Phi[..., 1, 0] = _tmp3 + _tmp8
    _Phi[..., 1, 1] = (1/2)*_tmp1*r - _tmp8
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp0*_tmp18 + _tmp1*_tmp11*_tmp13
    _drift[..., 1] = -_tmp0*_tmp11*_tmp13 + _tmp1*_tmp18
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp22
    _Mr[..., 0, 1] = _tmp23
    _Mr[..., 1, 0] = _tmp23
    _Mr[..., 1, 1] = _tmp22
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = (1/4)*_tmp15*_tmp24*d*m_c*theta_l_dot*theta_r_dot - _tmp25*_tmp9
    _Vr[..., 1] = -_tmp10*_tmp25 + _tmp25*theta_l_dot*theta_r_dot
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
    # Total ops: 80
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
    _tmp9 = L*theta_l_dot
    _tmp10 = L*theta_r_dot
    _tmp11 = b*y0
    _tmp12 = b*yf
    _tmp13 = _tmp6*_tmp8/b
    _tmp14 = b*xf
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp7, L*_tmp7*_tmp8 + _tmp0*_tmp13*(-_tmp10*x0 + _tmp10*xf + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp12*theta_l_dot - _tmp12*theta_r_dot + _tmp9*x0 - _tmp9*xf) + _tmp13*_tmp3*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp10*yf - _tmp14*theta_l_dot - _tmp14*theta_r_dot - _tmp9*y0 + b*theta_l_dot*x0 + b*theta_r_dot*x0), ]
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
    # Intermediate terms (15)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/np.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = L*theta_l_dot
    _tmp10 = L*theta_r_dot
    _tmp11 = b*y0
    _tmp12 = b*yf
    _tmp13 = _tmp6*_tmp8/b
    _tmp14 = b*xf
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp7
    _out[..., 2] = L*_tmp7*_tmp8 + _tmp0*_tmp13*(-_tmp10*x0 + _tmp10*xf + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp12*theta_l_dot - _tmp12*theta_r_dot + _tmp9*x0 - _tmp9*xf) + _tmp13*_tmp3*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp10*yf - _tmp14*theta_l_dot - _tmp14*theta_r_dot - _tmp9*y0 + b*theta_l_dot*x0 + b*theta_r_dot*x0)
    # Total ops: 90
    return _out


def _circle_decoupling_single(_q, _eta, _c, _p):
    """circle_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = 2*L
    _tmp2 = math.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = _tmp3/math.sqrt(L**2 + _tmp0*_tmp1*(x0 - xf) + _tmp1*_tmp2*(y0 - yf) + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp5 = L*_tmp4
    _tmp6 = b*yf
    _tmp7 = L*x0 - L*xf
    _tmp8 = _tmp4/b
    _tmp9 = _tmp2*_tmp8
    _tmp10 = b*xf
    _tmp11 = L*y0 - L*yf
    _tmp12 = _tmp0*_tmp8
    _out = [[_tmp12*(-_tmp10 + _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 - _tmp7 + b*y0), _tmp12*(-_tmp10 - _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 + _tmp7 + b*y0), ], [_tmp3, _tmp3, ], ]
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
    _tmp0 = np.cos(phi)
    _tmp1 = 2*L
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = _tmp3/np.sqrt(L**2 + _tmp0*_tmp1*(x0 - xf) + _tmp1*_tmp2*(y0 - yf) + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp5 = L*_tmp4
    _tmp6 = b*yf
    _tmp7 = L*x0 - L*xf
    _tmp8 = _tmp4/b
    _tmp9 = _tmp2*_tmp8
    _tmp10 = b*xf
    _tmp11 = L*y0 - L*yf
    _tmp12 = _tmp0*_tmp8
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp12*(-_tmp10 + _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 - _tmp7 + b*y0)
    _out[..., 0, 1] = _tmp12*(-_tmp10 - _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 + _tmp7 + b*y0)
    _out[..., 1, 0] = _tmp3
    _out[..., 1, 1] = _tmp3
    # Total ops: 62
    return _out


def _circle_drift_single(_q, _eta, _c, _p):
    """circle_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = y0**2
    _tmp1 = theta_l_dot**2
    _tmp2 = L*b
    _tmp3 = _tmp1*_tmp2
    _tmp4 = yf**2
    _tmp5 = x0**2
    _tmp6 = theta_r_dot**2
    _tmp7 = _tmp2*_tmp6
    _tmp8 = xf**2
    _tmp9 = L**2
    _tmp10 = _tmp1*_tmp9
    _tmp11 = x0*y0
    _tmp12 = xf*yf
    _tmp13 = _tmp6*_tmp9
    _tmp14 = b**2
    _tmp15 = _tmp1*_tmp14
    _tmp16 = x0*yf
    _tmp17 = xf*y0
    _tmp18 = _tmp14*_tmp6
    _tmp19 = 2*x0
    _tmp20 = _tmp19*xf
    _tmp21 = 2*y0
    _tmp22 = _tmp21*yf
    _tmp23 = theta_l_dot*theta_r_dot
    _tmp24 = _tmp23*_tmp9
    _tmp25 = _tmp19*y0
    _tmp26 = _tmp19*yf
    _tmp27 = _tmp21*xf
    _tmp28 = 2*_tmp24
    _tmp29 = _tmp14*_tmp23
    _tmp30 = 2*_tmp14
    _tmp31 = _tmp23*_tmp30
    _tmp32 = 2*phi
    _tmp33 = math.cos(phi)
    _tmp34 = 2*L
    _tmp35 = math.sin(phi)
    _tmp36 = _tmp0 - _tmp20 - _tmp22 + _tmp33*_tmp34*(x0 - xf) + _tmp34*_tmp35*(y0 - yf) + _tmp4 + _tmp5 + _tmp8 + _tmp9
    _tmp37 = r**2/(_tmp14*_tmp36**(3/2))
    _tmp38 = (1/4)*_tmp37
    _tmp39 = _tmp0*_tmp10
    _tmp40 = _tmp10*_tmp4
    _tmp41 = _tmp0*_tmp13
    _tmp42 = _tmp13*_tmp4
    _tmp43 = _tmp15*_tmp5
    _tmp44 = _tmp15*_tmp8
    _tmp45 = _tmp18*_tmp5
    _tmp46 = _tmp18*_tmp8
    _tmp47 = _tmp31*_tmp5
    _tmp48 = _tmp31*_tmp8
    _tmp49 = b*y0
    _tmp50 = L*x0
    _tmp51 = 4*_tmp50
    _tmp52 = _tmp49*_tmp51
    _tmp53 = b*yf
    _tmp54 = _tmp51*_tmp53
    _tmp55 = L*xf
    _tmp56 = 4*_tmp55
    _tmp57 = _tmp49*_tmp56
    _tmp58 = _tmp53*_tmp56
    _tmp59 = 4*_tmp24
    _tmp60 = y0*yf
    _tmp61 = _tmp59*_tmp60
    _tmp62 = 4*_tmp14
    _tmp63 = _tmp23*_tmp62
    _tmp64 = x0*xf
    _tmp65 = _tmp0*_tmp15 + _tmp0*_tmp18 + _tmp0*_tmp31 - _tmp10*_tmp20 + _tmp10*_tmp5 + _tmp10*_tmp8 - _tmp13*_tmp20 + _tmp13*_tmp5 + _tmp13*_tmp8 - _tmp15*_tmp22 + _tmp15*_tmp4 - _tmp18*_tmp22 + _tmp18*_tmp4 - _tmp28*_tmp5 - _tmp28*_tmp8 + _tmp31*_tmp4 + _tmp59*_tmp64 - _tmp60*_tmp63
    _tmp66 = (1/8)*_tmp37
    _tmp67 = L*y0
    _tmp68 = L*_tmp21
    _tmp69 = b*xf
    _tmp70 = _tmp1*_tmp36
    _tmp71 = _tmp36*_tmp6
    _tmp72 = _tmp23*_tmp36
    _tmp73 = L*_tmp19
    _tmp74 = _tmp34*xf
    _tmp75 = _tmp21*b
    _tmp76 = 2*_tmp53
    _out = [_tmp33*_tmp38*(_tmp10*_tmp75 - _tmp10*_tmp76 - _tmp13*_tmp75 + _tmp13*_tmp76 - _tmp15*_tmp73 + _tmp15*_tmp74 - _tmp18*_tmp73 + _tmp18*_tmp74 - _tmp49*_tmp70 + _tmp49*_tmp71 - _tmp50*_tmp63 - _tmp50*_tmp70 - _tmp50*_tmp71 + _tmp53*_tmp70 - _tmp53*_tmp71 + _tmp55*_tmp63 + _tmp55*_tmp70 + _tmp55*_tmp71 + _tmp72*_tmp73 - _tmp72*_tmp74) + _tmp35*_tmp38*(2*L*_tmp1*_tmp14*yf + L*_tmp1*_tmp36*yf + 2*L*_tmp14*_tmp6*yf + 4*L*_tmp14*theta_l_dot*theta_r_dot*yf + L*_tmp36*_tmp6*yf + 2*L*_tmp36*theta_l_dot*theta_r_dot*y0 + _tmp1*_tmp36*b*x0 + 2*_tmp1*_tmp9*b*xf - _tmp10*_tmp19*b - 2*_tmp13*_tmp69 - _tmp15*_tmp68 - _tmp18*_tmp68 - _tmp34*_tmp72*yf + _tmp36*_tmp6*b*xf + 2*_tmp6*_tmp9*b*x0 - _tmp63*_tmp67 - _tmp67*_tmp70 - _tmp67*_tmp71 - _tmp69*_tmp70 - _tmp71*b*x0) + _tmp38*(_tmp0*_tmp3 - _tmp0*_tmp7 + _tmp10*_tmp11 + _tmp10*_tmp12 - _tmp10*_tmp16 - _tmp10*_tmp17 + _tmp11*_tmp13 - _tmp11*_tmp15 - _tmp11*_tmp18 + _tmp12*_tmp13 - _tmp12*_tmp15 - _tmp12*_tmp18 - _tmp12*_tmp28 - _tmp12*_tmp31 - _tmp13*_tmp16 - _tmp13*_tmp17 + _tmp15*_tmp16 + _tmp15*_tmp17 + _tmp16*_tmp18 + _tmp17*_tmp18 + _tmp20*_tmp3 - _tmp20*_tmp7 - _tmp22*_tmp3 + _tmp22*_tmp7 - _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp27 - _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp27*_tmp29 + _tmp3*_tmp4 - _tmp3*_tmp5 - _tmp3*_tmp8 - _tmp4*_tmp7 + _tmp5*_tmp7 + _tmp7*_tmp8)*math.sin(_tmp32) + _tmp66*(2*_tmp0*_tmp9*theta_l_dot*theta_r_dot + 2*_tmp1*_tmp14*_tmp36 + 2*_tmp1*_tmp14*x0*xf + 2*_tmp1*_tmp9*y0*yf - _tmp10*_tmp30 - _tmp13*_tmp30 + 2*_tmp14*_tmp36*_tmp6 + 4*_tmp14*_tmp36*theta_l_dot*theta_r_dot + 2*_tmp14*_tmp6*x0*xf + 4*_tmp14*theta_l_dot*theta_r_dot*x0*xf - _tmp24*_tmp62 - _tmp39 + 2*_tmp4*_tmp9*theta_l_dot*theta_r_dot - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 + 2*_tmp6*_tmp9*y0*yf - _tmp61 - _tmp65) + _tmp66*(_tmp0*_tmp28 + _tmp1*_tmp52 - _tmp1*_tmp54 - _tmp1*_tmp57 + _tmp1*_tmp58 + _tmp10*_tmp22 + _tmp13*_tmp22 + _tmp15*_tmp20 + _tmp18*_tmp20 + _tmp28*_tmp4 - _tmp39 - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 - _tmp52*_tmp6 + _tmp54*_tmp6 + _tmp57*_tmp6 - _tmp58*_tmp6 - _tmp61 + _tmp63*_tmp64 + _tmp65)*math.cos(_tmp32), 0, ]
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
    # Intermediate terms (77)
    _tmp0 = y0**2
    _tmp1 = theta_l_dot**2
    _tmp2 = L*b
    _tmp3 = _tmp1*_tmp2
    _tmp4 = yf**2
    _tmp5 = x0**2
    _tmp6 = theta_r_dot**2
    _tmp7 = _tmp2*_tmp6
    _tmp8 = xf**2
    _tmp9 = L**2
    _tmp10 = _tmp1*_tmp9
    _tmp11 = x0*y0
    _tmp12 = xf*yf
    _tmp13 = _tmp6*_tmp9
    _tmp14 = b**2
    _tmp15 = _tmp1*_tmp14
    _tmp16 = x0*yf
    _tmp17 = xf*y0
    _tmp18 = _tmp14*_tmp6
    _tmp19 = 2*x0
    _tmp20 = _tmp19*xf
    _tmp21 = 2*y0
    _tmp22 = _tmp21*yf
    _tmp23 = theta_l_dot*theta_r_dot
    _tmp24 = _tmp23*_tmp9
    _tmp25 = _tmp19*y0
    _tmp26 = _tmp19*yf
    _tmp27 = _tmp21*xf
    _tmp28 = 2*_tmp24
    _tmp29 = _tmp14*_tmp23
    _tmp30 = 2*_tmp14
    _tmp31 = _tmp23*_tmp30
    _tmp32 = 2*phi
    _tmp33 = np.cos(phi)
    _tmp34 = 2*L
    _tmp35 = np.sin(phi)
    _tmp36 = _tmp0 - _tmp20 - _tmp22 + _tmp33*_tmp34*(x0 - xf) + _tmp34*_tmp35*(y0 - yf) + _tmp4 + _tmp5 + _tmp8 + _tmp9
    _tmp37 = r**2/(_tmp14*_tmp36**(3/2))
    _tmp38 = (1/4)*_tmp37
    _tmp39 = _tmp0*_tmp10
    _tmp40 = _tmp10*_tmp4
    _tmp41 = _tmp0*_tmp13
    _tmp42 = _tmp13*_tmp4
    _tmp43 = _tmp15*_tmp5
    _tmp44 = _tmp15*_tmp8
    _tmp45 = _tmp18*_tmp5
    _tmp46 = _tmp18*_tmp8
    _tmp47 = _tmp31*_tmp5
    _tmp48 = _tmp31*_tmp8
    _tmp49 = b*y0
    _tmp50 = L*x0
    _tmp51 = 4*_tmp50
    _tmp52 = _tmp49*_tmp51
    _tmp53 = b*yf
    _tmp54 = _tmp51*_tmp53
    _tmp55 = L*xf
    _tmp56 = 4*_tmp55
    _tmp57 = _tmp49*_tmp56
    _tmp58 = _tmp53*_tmp56
    _tmp59 = 4*_tmp24
    _tmp60 = y0*yf
    _tmp61 = _tmp59*_tmp60
    _tmp62 = 4*_tmp14
    _tmp63 = _tmp23*_tmp62
    _tmp64 = x0*xf
    _tmp65 = _tmp0*_tmp15 + _tmp0*_tmp18 + _tmp0*_tmp31 - _tmp10*_tmp20 + _tmp10*_tmp5 + _tmp10*_tmp8 - _tmp13*_tmp20 + _tmp13*_tmp5 + _tmp13*_tmp8 - _tmp15*_tmp22 + _tmp15*_tmp4 - _tmp18*_tmp22 + _tmp18*_tmp4 - _tmp28*_tmp5 - _tmp28*_tmp8 + _tmp31*_tmp4 + _tmp59*_tmp64 - _tmp60*_tmp63
    _tmp66 = (1/8)*_tmp37
    _tmp67 = L*y0
    _tmp68 = L*_tmp21
    _tmp69 = b*xf
    _tmp70 = _tmp1*_tmp36
    _tmp71 = _tmp36*_tmp6
    _tmp72 = _tmp23*_tmp36
    _tmp73 = L*_tmp19
    _tmp74 = _tmp34*xf
    _tmp75 = _tmp21*b
    _tmp76 = 2*_tmp53
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp33*_tmp38*(_tmp10*_tmp75 - _tmp10*_tmp76 - _tmp13*_tmp75 + _tmp13*_tmp76 - _tmp15*_tmp73 + _tmp15*_tmp74 - _tmp18*_tmp73 + _tmp18*_tmp74 - _tmp49*_tmp70 + _tmp49*_tmp71 - _tmp50*_tmp63 - _tmp50*_tmp70 - _tmp50*_tmp71 + _tmp53*_tmp70 - _tmp53*_tmp71 + _tmp55*_tmp63 + _tmp55*_tmp70 + _tmp55*_tmp71 + _tmp72*_tmp73 - _tmp72*_tmp74) + _tmp35*_tmp38*(2*L*_tmp1*_tmp14*yf + L*_tmp1*_tmp36*yf + 2*L*_tmp14*_tmp6*yf + 4*L*_tmp14*theta_l_dot*theta_r_dot*yf + L*_tmp36*_tmp6*yf + 2*L*_tmp36*theta_l_dot*theta_r_dot*y0 + _tmp1*_tmp36*b*x0 + 2*_tmp1*_tmp9*b*xf - _tmp10*_tmp19*b - 2*_tmp13*_tmp69 - _tmp15*_tmp68 - _tmp18*_tmp68 - _tmp34*_tmp72*yf + _tmp36*_tmp6*b*xf + 2*_tmp6*_tmp9*b*x0 - _tmp63*_tmp67 - _tmp67*_tmp70 - _tmp67*_tmp71 - _tmp69*_tmp70 - _tmp71*b*x0) + _tmp38*(_tmp0*_tmp3 - _tmp0*_tmp7 + _tmp10*_tmp11 + _tmp10*_tmp12 - _tmp10*_tmp16 - _tmp10*_tmp17 + _tmp11*_tmp13 - _tmp11*_tmp15 - _tmp11*_tmp18 + _tmp12*_tmp13 - _tmp12*_tmp15 - _tmp12*_tmp18 - _tmp12*_tmp28 - _tmp12*_tmp31 - _tmp13*_tmp16 - _tmp13*_tmp17 + _tmp15*_tmp16 + _tmp15*_tmp17 + _tmp16*_tmp18 + _tmp17*_tmp18 + _tmp20*_tmp3 - _tmp20*_tmp7 - _tmp22*_tmp3 + _tmp22*_tmp7 - _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp27 - _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp27*_tmp29 + _tmp3*_tmp4 - _tmp3*_tmp5 - _tmp3*_tmp8 - _tmp4*_tmp7 + _tmp5*_tmp7 + _tmp7*_tmp8)*np.sin(_tmp32) + _tmp66*(2*_tmp0*_tmp9*theta_l_dot*theta_r_dot + 2*_tmp1*_tmp14*_tmp36 + 2*_tmp1*_tmp14*x0*xf + 2*_tmp1*_tmp9*y0*yf - _tmp10*_tmp30 - _tmp13*_tmp30 + 2*_tmp14*_tmp36*_tmp6 + 4*_tmp14*_tmp36*theta_l_dot*theta_r_dot + 2*_tmp14*_tmp6*x0*xf + 4*_tmp14*theta_l_dot*theta_r_dot*x0*xf - _tmp24*_tmp62 - _tmp39 + 2*_tmp4*_tmp9*theta_l_dot*theta_r_dot - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 + 2*_tmp6*_tmp9*y0*yf - _tmp61 - _tmp65) + _tmp66*(_tmp0*_tmp28 + _tmp1*_tmp52 - _tmp1*_tmp54 - _tmp1*_tmp57 + _tmp1*_tmp58 + _tmp10*_tmp22 + _tmp13*_tmp22 + _tmp15*_tmp20 + _tmp18*_tmp20 + _tmp28*_tmp4 - _tmp39 - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 - _tmp52*_tmp6 + _tmp54*_tmp6 + _tmp57*_tmp6 - _tmp58*_tmp6 - _tmp61 + _tmp63*_tmp64 + _tmp65)*np.cos(_tmp32)
    # Total ops: 431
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
    _tmp16 = _tmp15*x0
    _tmp17 = 2*yf
    _tmp18 = _tmp17*y0
    _tmp19 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp16 - _tmp18
    _tmp20 = _tmp19 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp21 = 1/math.sqrt(_tmp20)
    _tmp22 = L*_tmp21
    _tmp23 = L*x0
    _tmp24 = _tmp23*theta_l_dot
    _tmp25 = L*xf
    _tmp26 = _tmp25*theta_r_dot
    _tmp27 = b*y0
    _tmp28 = b*yf
    _tmp29 = _tmp6/b
    _tmp30 = _tmp21*_tmp29
    _tmp31 = _tmp0*_tmp30
    _tmp32 = L*y0
    _tmp33 = L*yf
    _tmp34 = b*xf
    _tmp35 = _tmp3*_tmp30
    _tmp36 = _tmp22*_tmp6
    _tmp37 = _tmp23 - _tmp25
    _tmp38 = b*x0
    _tmp39 = _tmp32 - _tmp33
    _tmp40 = theta_l_dot**2
    _tmp41 = L*b
    _tmp42 = _tmp40*_tmp41
    _tmp43 = theta_r_dot**2
    _tmp44 = _tmp41*_tmp43
    _tmp45 = _tmp10*_tmp40
    _tmp46 = x0*y0
    _tmp47 = xf*yf
    _tmp48 = _tmp10*_tmp43
    _tmp49 = b**2
    _tmp50 = _tmp40*_tmp49
    _tmp51 = x0*yf
    _tmp52 = xf*y0
    _tmp53 = _tmp43*_tmp49
    _tmp54 = 2*_tmp25
    _tmp55 = _tmp38*_tmp54
    _tmp56 = 2*_tmp27
    _tmp57 = _tmp33*_tmp56
    _tmp58 = theta_l_dot*theta_r_dot
    _tmp59 = _tmp10*_tmp58
    _tmp60 = 2*x0
    _tmp61 = _tmp60*y0
    _tmp62 = _tmp60*yf
    _tmp63 = _tmp15*y0
    _tmp64 = _tmp15*yf
    _tmp65 = _tmp49*_tmp58
    _tmp66 = 2*phi
    _tmp67 = r**2/(_tmp20**(3/2)*_tmp49)
    _tmp68 = (1/4)*_tmp67
    _tmp69 = _tmp13*_tmp45
    _tmp70 = _tmp14*_tmp45
    _tmp71 = _tmp13*_tmp48
    _tmp72 = _tmp14*_tmp48
    _tmp73 = _tmp11*_tmp50
    _tmp74 = _tmp12*_tmp50
    _tmp75 = _tmp11*_tmp53
    _tmp76 = _tmp12*_tmp53
    _tmp77 = 2*_tmp49
    _tmp78 = _tmp58*_tmp77
    _tmp79 = _tmp11*_tmp78
    _tmp80 = _tmp12*_tmp78
    _tmp81 = 2*_tmp59
    _tmp82 = 4*_tmp23
    _tmp83 = _tmp27*_tmp82
    _tmp84 = _tmp28*_tmp82
    _tmp85 = 4*_tmp25
    _tmp86 = _tmp27*_tmp85
    _tmp87 = _tmp28*_tmp85
    _tmp88 = 4*_tmp59
    _tmp89 = y0*yf
    _tmp90 = _tmp88*_tmp89
    _tmp91 = 4*_tmp49
    _tmp92 = _tmp58*_tmp91
    _tmp93 = x0*xf
    _tmp94 = _tmp11*_tmp45 + _tmp11*_tmp48 - _tmp11*_tmp81 + _tmp12*_tmp45 + _tmp12*_tmp48 - _tmp12*_tmp81 + _tmp13*_tmp50 + _tmp13*_tmp53 + _tmp13*_tmp78 + _tmp14*_tmp50 + _tmp14*_tmp53 + _tmp14*_tmp78 - _tmp16*_tmp45 - _tmp16*_tmp48 - _tmp18*_tmp50 - _tmp18*_tmp53 + _tmp88*_tmp93 - _tmp89*_tmp92
    _tmp95 = (1/8)*_tmp67
    _tmp96 = 2*_tmp32
    _tmp97 = _tmp20*_tmp40
    _tmp98 = _tmp20*_tmp43
    _tmp99 = 2*_tmp20
    _tmp100 = _tmp24*theta_r_dot
    _tmp101 = _tmp26*theta_l_dot
    _tmp102 = 2*_tmp23
    _tmp103 = 2*_tmp28
    _tmp104 = _tmp20*_tmp25
    _tmp105 = 2*y0
    _tmp106 = _tmp29*(_tmp0*y0 - _tmp0*yf + _tmp3*x0 - _tmp3*xf)
    _tmp107 = _tmp29*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp60 - _tmp17*_tmp4)
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp7, _tmp22*_tmp7 + _tmp31*(-_tmp23*theta_r_dot + _tmp24 - _tmp25*theta_l_dot + _tmp26 + _tmp27*theta_l_dot + _tmp27*theta_r_dot - _tmp28*theta_l_dot - _tmp28*theta_r_dot) + _tmp35*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp32*theta_l_dot - _tmp33*theta_r_dot - _tmp34*theta_l_dot - _tmp34*theta_r_dot + b*theta_l_dot*x0 + b*theta_r_dot*x0), _tmp31*(-_tmp28 - _tmp37 + b*y0) + _tmp35*(-_tmp34 + _tmp38 + _tmp39) + _tmp36, _tmp31*(_tmp27 - _tmp28 + _tmp37) + _tmp35*(-_tmp34 - _tmp39 + b*x0) + _tmp36, _tmp6, _tmp6, _tmp0*_tmp68*(L*_tmp20*_tmp40*yf + L*_tmp20*_tmp43*yf + 2*L*_tmp20*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp40*_tmp49*yf + 2*L*_tmp43*_tmp49*yf + 4*L*_tmp49*theta_l_dot*theta_r_dot*yf + 2*_tmp10*_tmp40*b*xf + 2*_tmp10*_tmp43*b*x0 + _tmp20*_tmp40*b*x0 + _tmp20*_tmp43*b*xf - _tmp32*_tmp91*theta_l_dot*theta_r_dot - _tmp32*_tmp97 - _tmp32*_tmp98 - _tmp33*_tmp99*theta_l_dot*theta_r_dot - 2*_tmp34*_tmp48 - _tmp34*_tmp97 - 2*_tmp38*_tmp45 - _tmp38*_tmp98 - _tmp50*_tmp96 - _tmp53*_tmp96) + _tmp3*_tmp68*(-_tmp100*_tmp91 + _tmp100*_tmp99 + _tmp101*_tmp91 - _tmp101*_tmp99 - _tmp102*_tmp50 - _tmp102*_tmp53 - _tmp103*_tmp45 + _tmp103*_tmp48 + _tmp104*_tmp40 + _tmp104*_tmp43 - _tmp23*_tmp97 - _tmp23*_tmp98 - _tmp27*_tmp97 + _tmp27*_tmp98 + _tmp28*_tmp97 - _tmp28*_tmp98 + _tmp45*_tmp56 - _tmp48*_tmp56 + _tmp50*_tmp54 + _tmp53*_tmp54) + _tmp68*(-_tmp11*_tmp42 + _tmp11*_tmp44 - _tmp12*_tmp42 + _tmp12*_tmp44 + _tmp13*_tmp42 - _tmp13*_tmp44 + _tmp14*_tmp42 - _tmp14*_tmp44 + _tmp40*_tmp55 - _tmp40*_tmp57 - _tmp43*_tmp55 + _tmp43*_tmp57 + _tmp45*_tmp46 + _tmp45*_tmp47 - _tmp45*_tmp51 - _tmp45*_tmp52 + _tmp46*_tmp48 - _tmp46*_tmp50 - _tmp46*_tmp53 + _tmp47*_tmp48 - _tmp47*_tmp50 - _tmp47*_tmp53 - _tmp48*_tmp51 - _tmp48*_tmp52 + _tmp50*_tmp51 + _tmp50*_tmp52 + _tmp51*_tmp53 + _tmp52*_tmp53 - _tmp59*_tmp61 + _tmp59*_tmp62 + _tmp59*_tmp63 - _tmp59*_tmp64 - _tmp61*_tmp65 + _tmp62*_tmp65 + _tmp63*_tmp65 - _tmp64*_tmp65)*math.sin(_tmp66) + _tmp95*(2*_tmp10*_tmp13*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp14*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp40*y0*yf + 2*_tmp10*_tmp43*y0*yf + 2*_tmp20*_tmp40*_tmp49 + 2*_tmp20*_tmp43*_tmp49 + 4*_tmp20*_tmp49*theta_l_dot*theta_r_dot + 2*_tmp40*_tmp49*x0*xf + 2*_tmp43*_tmp49*x0*xf - _tmp45*_tmp77 - _tmp48*_tmp77 + 4*_tmp49*theta_l_dot*theta_r_dot*x0*xf - _tmp59*_tmp91 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp79 - _tmp80 - _tmp90 - _tmp94) + _tmp95*(_tmp13*_tmp81 + _tmp14*_tmp81 + _tmp16*_tmp50 + _tmp16*_tmp53 + _tmp18*_tmp45 + _tmp18*_tmp48 + _tmp40*_tmp83 - _tmp40*_tmp84 - _tmp40*_tmp86 + _tmp40*_tmp87 - _tmp43*_tmp83 + _tmp43*_tmp84 + _tmp43*_tmp86 - _tmp43*_tmp87 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp79 - _tmp80 - _tmp90 + _tmp92*_tmp93 + _tmp94)*math.cos(_tmp66), 0, L, r, _tmp0*x0 - _tmp0*xf - _tmp3*y0 + _tmp3*yf, b, _tmp1*_tmp105 - _tmp1*_tmp17 - _tmp15*_tmp4 + _tmp19 + _tmp4*_tmp60, 0, 0, 0, 0, 0, 0, 0, 0, _tmp0, -_tmp3, _tmp106, -_tmp106, 0, 0, 0, 0, -_tmp15 + _tmp60 + _tmp8, _tmp105 - _tmp17 + _tmp9, _tmp107, -_tmp107, ]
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
    # Intermediate terms (108)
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
    _tmp16 = _tmp15*x0
    _tmp17 = 2*yf
    _tmp18 = _tmp17*y0
    _tmp19 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp16 - _tmp18
    _tmp20 = _tmp19 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp21 = 1/np.sqrt(_tmp20)
    _tmp22 = L*_tmp21
    _tmp23 = L*x0
    _tmp24 = _tmp23*theta_l_dot
    _tmp25 = L*xf
    _tmp26 = _tmp25*theta_r_dot
    _tmp27 = b*y0
    _tmp28 = b*yf
    _tmp29 = _tmp6/b
    _tmp30 = _tmp21*_tmp29
    _tmp31 = _tmp0*_tmp30
    _tmp32 = L*y0
    _tmp33 = L*yf
    _tmp34 = b*xf
    _tmp35 = _tmp3*_tmp30
    _tmp36 = _tmp22*_tmp6
    _tmp37 = _tmp23 - _tmp25
    _tmp38 = b*x0
    _tmp39 = _tmp32 - _tmp33
    _tmp40 = theta_l_dot**2
    _tmp41 = L*b
    _tmp42 = _tmp40*_tmp41
    _tmp43 = theta_r_dot**2
    _tmp44 = _tmp41*_tmp43
    _tmp45 = _tmp10*_tmp40
    _tmp46 = x0*y0
    _tmp47 = xf*yf
    _tmp48 = _tmp10*_tmp43
    _tmp49 = b**2
    _tmp50 = _tmp40*_tmp49
    _tmp51 = x0*yf
    _tmp52 = xf*y0
    _tmp53 = _tmp43*_tmp49
    _tmp54 = 2*_tmp25
    _tmp55 = _tmp38*_tmp54
    _tmp56 = 2*_tmp27
    _tmp57 = _tmp33*_tmp56
    _tmp58 = theta_l_dot*theta_r_dot
    _tmp59 = _tmp10*_tmp58
    _tmp60 = 2*x0
    _tmp61 = _tmp60*y0
    _tmp62 = _tmp60*yf
    _tmp63 = _tmp15*y0
    _tmp64 = _tmp15*yf
    _tmp65 = _tmp49*_tmp58
    _tmp66 = 2*phi
    _tmp67 = r**2/(_tmp20**(3/2)*_tmp49)
    _tmp68 = (1/4)*_tmp67
    _tmp69 = _tmp13*_tmp45
    _tmp70 = _tmp14*_tmp45
    _tmp71 = _tmp13*_tmp48
    _tmp72 = _tmp14*_tmp48
    _tmp73 = _tmp11*_tmp50
    _tmp74 = _tmp12*_tmp50
    _tmp75 = _tmp11*_tmp53
    _tmp76 = _tmp12*_tmp53
    _tmp77 = 2*_tmp49
    _tmp78 = _tmp58*_tmp77
    _tmp79 = _tmp11*_tmp78
    _tmp80 = _tmp12*_tmp78
    _tmp81 = 2*_tmp59
    _tmp82 = 4*_tmp23
    _tmp83 = _tmp27*_tmp82
    _tmp84 = _tmp28*_tmp82
    _tmp85 = 4*_tmp25
    _tmp86 = _tmp27*_tmp85
    _tmp87 = _tmp28*_tmp85
    _tmp88 = 4*_tmp59
    _tmp89 = y0*yf
    _tmp90 = _tmp88*_tmp89
    _tmp91 = 4*_tmp49
    _tmp92 = _tmp58*_tmp91
    _tmp93 = x0*xf
    _tmp94 = _tmp11*_tmp45 + _tmp11*_tmp48 - _tmp11*_tmp81 + _tmp12*_tmp45 + _tmp12*_tmp48 - _tmp12*_tmp81 + _tmp13*_tmp50 + _tmp13*_tmp53 + _tmp13*_tmp78 + _tmp14*_tmp50 + _tmp14*_tmp53 + _tmp14*_tmp78 - _tmp16*_tmp45 - _tmp16*_tmp48 - _tmp18*_tmp50 - _tmp18*_tmp53 + _tmp88*_tmp93 - _tmp89*_tmp92
    _tmp95 = (1/8)*_tmp67
    _tmp96 = 2*_tmp32
    _tmp97 = _tmp20*_tmp40
    _tmp98 = _tmp20*_tmp43
    _tmp99 = 2*_tmp20
    _tmp100 = _tmp24*theta_r_dot
    _tmp101 = _tmp26*theta_l_dot
    _tmp102 = 2*_tmp23
    _tmp103 = 2*_tmp28
    _tmp104 = _tmp20*_tmp25
    _tmp105 = 2*y0
    _tmp106 = _tmp29*(_tmp0*y0 - _tmp0*yf + _tmp3*x0 - _tmp3*xf)
    _tmp107 = _tmp29*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp60 - _tmp17*_tmp4)
    # Outputs
    _out = np.zeros(_batch + (34,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp7
    _out[..., 2] = _tmp22*_tmp7 + _tmp31*(-_tmp23*theta_r_dot + _tmp24 - _tmp25*theta_l_dot + _tmp26 + _tmp27*theta_l_dot + _tmp27*theta_r_dot - _tmp28*theta_l_dot - _tmp28*theta_r_dot) + _tmp35*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp32*theta_l_dot - _tmp33*theta_r_dot - _tmp34*theta_l_dot - _tmp34*theta_r_dot + b*theta_l_dot*x0 + b*theta_r_dot*x0)
    _out[..., 3] = _tmp31*(-_tmp28 - _tmp37 + b*y0) + _tmp35*(-_tmp34 + _tmp38 + _tmp39) + _tmp36
    _out[..., 4] = _tmp31*(_tmp27 - _tmp28 + _tmp37) + _tmp35*(-_tmp34 - _tmp39 + b*x0) + _tmp36
    _out[..., 5] = _tmp6
    _out[..., 6] = _tmp6
    _out[..., 7] = _tmp0*_tmp68*(L*_tmp20*_tmp40*yf + L*_tmp20*_tmp43*yf + 2*L*_tmp20*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp40*_tmp49*yf + 2*L*_tmp43*_tmp49*yf + 4*L*_tmp49*theta_l_dot*theta_r_dot*yf + 2*_tmp10*_tmp40*b*xf + 2*_tmp10*_tmp43*b*x0 + _tmp20*_tmp40*b*x0 + _tmp20*_tmp43*b*xf - _tmp32*_tmp91*theta_l_dot*theta_r_dot - _tmp32*_tmp97 - _tmp32*_tmp98 - _tmp33*_tmp99*theta_l_dot*theta_r_dot - 2*_tmp34*_tmp48 - _tmp34*_tmp97 - 2*_tmp38*_tmp45 - _tmp38*_tmp98 - _tmp50*_tmp96 - _tmp53*_tmp96) + _tmp3*_tmp68*(-_tmp100*_tmp91 + _tmp100*_tmp99 + _tmp101*_tmp91 - _tmp101*_tmp99 - _tmp102*_tmp50 - _tmp102*_tmp53 - _tmp103*_tmp45 + _tmp103*_tmp48 + _tmp104*_tmp40 + _tmp104*_tmp43 - _tmp23*_tmp97 - _tmp23*_tmp98 - _tmp27*_tmp97 + _tmp27*_tmp98 + _tmp28*_tmp97 - _tmp28*_tmp98 + _tmp45*_tmp56 - _tmp48*_tmp56 + _tmp50*_tmp54 + _tmp53*_tmp54) + _tmp68*(-_tmp11*_tmp42 + _tmp11*_tmp44 - _tmp12*_tmp42 + _tmp12*_tmp44 + _tmp13*_tmp42 - _tmp13*_tmp44 + _tmp14*_tmp42 - _tmp14*_tmp44 + _tmp40*_tmp55 - _tmp40*_tmp57 - _tmp43*_tmp55 + _tmp43*_tmp57 + _tmp45*_tmp46 + _tmp45*_tmp47 - _tmp45*_tmp51 - _tmp45*_tmp52 + _tmp46*_tmp48 - _tmp46*_tmp50 - _tmp46*_tmp53 + _tmp47*_tmp48 - _tmp47*_tmp50 - _tmp47*_tmp53 - _tmp48*_tmp51 - _tmp48*_tmp52 + _tmp50*_tmp51 + _tmp50*_tmp52 + _tmp51*_tmp53 + _tmp52*_tmp53 - _tmp59*_tmp61 + _tmp59*_tmp62 + _tmp59*_tmp63 - _tmp59*_tmp64 - _tmp61*_tmp65 + _tmp62*_tmp65 + _tmp63*_tmp65 - _tmp64*_tmp65)*np.sin(_tmp66) + _tmp95*(2*_tmp10*_tmp13*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp14*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp40*y0*yf + 2*_tmp10*_tmp43*y0*yf + 2*_tmp20*_tmp40*_tmp49 + 2*_tmp20*_tmp43*_tmp49 + 4*_tmp20*_tmp49*theta_l_dot*theta_r_dot + 2*_tmp40*_tmp49*x0*xf + 2*_tmp43*_tmp49*x0*xf - _tmp45*_tmp77 - _tmp48*_tmp77 + 4*_tmp49*theta_l_dot*theta_r_dot*x0*xf - _tmp59*_tmp91 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp79 - _tmp80 - _tmp90 - _tmp94) + _tmp95*(_tmp13*_tmp81 + _tmp14*_tmp81 + _tmp16*_tmp50 + _tmp16*_tmp53 + _tmp18*_tmp45 + _tmp18*_tmp48 + _tmp40*_tmp83 - _tmp40*_tmp84 - _tmp40*_tmp86 + _tmp40*_tmp87 - _tmp43*_tmp83 + _tmp43*_tmp84 + _tmp43*_tmp86 - _tmp43*_tmp87 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp79 - _tmp80 - _tmp90 + _tmp92*_tmp93 + _tmp94)*np.cos(_tmp66)
    _out[..., 9] = L
    _out[..., 10] = r
    _out[..., 11] = _tmp0*x0 - _tmp0*xf - _tmp3*y0 + _tmp3*yf
    _out[..., 12] = b
    _out[..., 13] = _tmp1*_tmp105 - _tmp1*_tmp17 - _tmp15*_tmp4 + _tmp19 + _tmp4*_tmp60
    _out[..., 22] = _tmp0
    _out[..., 23] = -_tmp3
    _out[..., 24] = _tmp106
    _out[..., 25] = -_tmp106
    _out[..., 30] = -_tmp15 + _tmp60 + _tmp8
    _out[..., 31] = _tmp105 - _tmp17 + _tmp9
    _out[..., 32] = _tmp107
    _out[..., 33] = -_tmp107
    # Total ops: 565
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
    _tmp6 = 2*_tmp5
    _tmp7 = y0*yf
    _tmp8 = 2*_tmp7
    _tmp9 = math.cos(phi)
    _tmp10 = 2*L
    _tmp11 = math.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*(y0 - yf) + _tmp10*_tmp9*(x0 - xf) + _tmp2 + _tmp3 + _tmp4 - _tmp6 - _tmp8
    _tmp13 = (1/2)*r
    _tmp14 = _tmp13/math.sqrt(_tmp12)
    _tmp15 = L*_tmp14
    _tmp16 = b*yf
    _tmp17 = L*x0
    _tmp18 = L*xf
    _tmp19 = _tmp17 - _tmp18
    _tmp20 = _tmp14/b
    _tmp21 = _tmp11*_tmp20
    _tmp22 = b*x0
    _tmp23 = b*xf
    _tmp24 = L*y0
    _tmp25 = L*yf
    _tmp26 = _tmp24 - _tmp25
    _tmp27 = _tmp20*_tmp9
    _tmp28 = b*y0
    _tmp29 = theta_l_dot**2
    _tmp30 = L*b
    _tmp31 = _tmp29*_tmp30
    _tmp32 = theta_r_dot**2
    _tmp33 = _tmp30*_tmp32
    _tmp34 = _tmp0*_tmp29
    _tmp35 = x0*y0
    _tmp36 = xf*yf
    _tmp37 = _tmp0*_tmp32
    _tmp38 = b**2
    _tmp39 = _tmp29*_tmp38
    _tmp40 = x0*yf
    _tmp41 = xf*y0
    _tmp42 = _tmp32*_tmp38
    _tmp43 = 2*_tmp18
    _tmp44 = _tmp22*_tmp43
    _tmp45 = 2*_tmp28
    _tmp46 = _tmp25*_tmp45
    _tmp47 = theta_l_dot*theta_r_dot
    _tmp48 = _tmp0*_tmp47
    _tmp49 = 2*_tmp48
    _tmp50 = 2*_tmp38
    _tmp51 = _tmp47*_tmp50
    _tmp52 = 2*phi
    _tmp53 = _tmp12**(-3/2)
    _tmp54 = r**2
    _tmp55 = 1/_tmp38
    _tmp56 = (1/4)*_tmp55
    _tmp57 = _tmp54*_tmp56
    _tmp58 = _tmp53*_tmp57
    _tmp59 = _tmp3*_tmp34
    _tmp60 = _tmp34*_tmp4
    _tmp61 = _tmp3*_tmp37
    _tmp62 = _tmp37*_tmp4
    _tmp63 = _tmp1*_tmp39
    _tmp64 = _tmp2*_tmp39
    _tmp65 = _tmp1*_tmp42
    _tmp66 = _tmp2*_tmp42
    _tmp67 = _tmp1*_tmp51
    _tmp68 = _tmp2*_tmp51
    _tmp69 = 4*_tmp17
    _tmp70 = _tmp28*_tmp69
    _tmp71 = _tmp16*_tmp69
    _tmp72 = 4*_tmp18
    _tmp73 = _tmp28*_tmp72
    _tmp74 = _tmp16*_tmp72
    _tmp75 = 4*_tmp48
    _tmp76 = _tmp7*_tmp75
    _tmp77 = 4*_tmp38
    _tmp78 = _tmp47*_tmp77
    _tmp79 = _tmp1*_tmp34 + _tmp1*_tmp37 - _tmp1*_tmp49 + _tmp2*_tmp34 + _tmp2*_tmp37 - _tmp2*_tmp49 + _tmp3*_tmp39 + _tmp3*_tmp42 + _tmp3*_tmp51 - _tmp34*_tmp6 - _tmp37*_tmp6 + _tmp39*_tmp4 - _tmp39*_tmp8 + _tmp4*_tmp42 + _tmp4*_tmp51 - _tmp42*_tmp8 + _tmp5*_tmp75 - _tmp7*_tmp78
    _tmp80 = (1/8)*_tmp53*_tmp54*_tmp55
    _tmp81 = 2*_tmp24
    _tmp82 = _tmp12*_tmp29
    _tmp83 = _tmp12*_tmp32
    _tmp84 = 2*_tmp12*_tmp47
    _tmp85 = 2*_tmp17
    _tmp86 = 2*_tmp16
    _tmp87 = _tmp12*_tmp18
    _tmp88 = 2*I_m
    _tmp89 = d**2*m_c
    _tmp90 = _tmp56*(I_c*_tmp54 + I_w*_tmp77 + _tmp38*_tmp54*m_c + _tmp54*_tmp77*m_w + _tmp54*_tmp88 + _tmp54*_tmp89)
    _tmp91 = _tmp57*(-I_c + _tmp38*m_c - _tmp88 - _tmp89)
    _tmp92 = r**3
    _tmp93 = _tmp56*_tmp92*d*m_c
    _Phi = [[_tmp15 + _tmp21*(-_tmp16 - _tmp19 + b*y0) + _tmp27*(_tmp22 - _tmp23 + _tmp26), _tmp15 + _tmp21*(-_tmp16 + _tmp19 + _tmp28) + _tmp27*(-_tmp23 - _tmp26 + b*x0), ], [_tmp13, _tmp13, ], ]
    _drift = [_tmp11*_tmp58*(L*_tmp12*_tmp29*yf + L*_tmp12*_tmp32*yf + 2*L*_tmp12*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp29*_tmp38*yf + 2*L*_tmp32*_tmp38*yf + 4*L*_tmp38*theta_l_dot*theta_r_dot*yf + 2*_tmp0*_tmp29*b*xf + 2*_tmp0*_tmp32*b*x0 + _tmp12*_tmp29*b*x0 + _tmp12*_tmp32*b*xf - 2*_tmp22*_tmp34 - _tmp22*_tmp83 - 2*_tmp23*_tmp37 - _tmp23*_tmp82 - _tmp24*_tmp78 - _tmp24*_tmp82 - _tmp24*_tmp83 - _tmp25*_tmp84 - _tmp39*_tmp81 - _tmp42*_tmp81) + _tmp58*_tmp9*(_tmp16*_tmp82 - _tmp16*_tmp83 - _tmp17*_tmp78 - _tmp17*_tmp82 - _tmp17*_tmp83 + _tmp17*_tmp84 + _tmp18*_tmp78 - _tmp18*_tmp84 - _tmp28*_tmp82 + _tmp28*_tmp83 + _tmp29*_tmp87 + _tmp32*_tmp87 + _tmp34*_tmp45 - _tmp34*_tmp86 - _tmp37*_tmp45 + _tmp37*_tmp86 + _tmp39*_tmp43 - _tmp39*_tmp85 + _tmp42*_tmp43 - _tmp42*_tmp85) + _tmp58*(-_tmp1*_tmp31 + _tmp1*_tmp33 - _tmp2*_tmp31 + _tmp2*_tmp33 + _tmp29*_tmp44 - _tmp29*_tmp46 + _tmp3*_tmp31 - _tmp3*_tmp33 + _tmp31*_tmp4 - _tmp32*_tmp44 + _tmp32*_tmp46 - _tmp33*_tmp4 + _tmp34*_tmp35 + _tmp34*_tmp36 - _tmp34*_tmp40 - _tmp34*_tmp41 + _tmp35*_tmp37 - _tmp35*_tmp39 - _tmp35*_tmp42 - _tmp35*_tmp49 - _tmp35*_tmp51 + _tmp36*_tmp37 - _tmp36*_tmp39 - _tmp36*_tmp42 - _tmp36*_tmp49 - _tmp36*_tmp51 - _tmp37*_tmp40 - _tmp37*_tmp41 + _tmp39*_tmp40 + _tmp39*_tmp41 + _tmp40*_tmp42 + _tmp40*_tmp49 + _tmp40*_tmp51 + _tmp41*_tmp42 + _tmp41*_tmp49 + _tmp41*_tmp51)*math.sin(_tmp52) + _tmp80*(2*_tmp0*_tmp29*y0*yf + 2*_tmp0*_tmp3*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp32*y0*yf + 2*_tmp0*_tmp4*theta_l_dot*theta_r_dot + 2*_tmp12*_tmp29*_tmp38 + 2*_tmp12*_tmp32*_tmp38 + 4*_tmp12*_tmp38*theta_l_dot*theta_r_dot + 2*_tmp29*_tmp38*x0*xf + 2*_tmp32*_tmp38*x0*xf - _tmp34*_tmp50 - _tmp37*_tmp50 + 4*_tmp38*theta_l_dot*theta_r_dot*x0*xf - _tmp48*_tmp77 - _tmp59 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp76 - _tmp79) + _tmp80*(_tmp29*_tmp70 - _tmp29*_tmp71 - _tmp29*_tmp73 + _tmp29*_tmp74 + _tmp3*_tmp49 - _tmp32*_tmp70 + _tmp32*_tmp71 + _tmp32*_tmp73 - _tmp32*_tmp74 + _tmp34*_tmp8 + _tmp37*_tmp8 + _tmp39*_tmp6 + _tmp4*_tmp49 + _tmp42*_tmp6 + _tmp5*_tmp78 - _tmp59 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp76 + _tmp79)*math.cos(_tmp52), 0, ]
    _Mr = [[_tmp90, _tmp91, ], [_tmp91, _tmp90, ], ]
    _Vr = [-_tmp29*_tmp93 + (1/4)*_tmp55*_tmp92*d*m_c*theta_l_dot*theta_r_dot, -_tmp32*_tmp93 + _tmp47*_tmp93, ]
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
    # Intermediate terms (94)
    _tmp0 = L**2
    _tmp1 = x0**2
    _tmp2 = xf**2
    _tmp3 = y0**2
    _tmp4 = yf**2
    _tmp5 = x0*xf
    _tmp6 = 2*_tmp5
    _tmp7 = y0*yf
    _tmp8 = 2*_tmp7
    _tmp9 = np.cos(phi)
    _tmp10 = 2*L
    _tmp11 = np.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*(y0 - yf) + _tmp10*_tmp9*(x0 - xf) + _tmp2 + _tmp3 + _tmp4 - _tmp6 - _tmp8
    _tmp13 = (1/2)*r
    _tmp14 = _tmp13/np.sqrt(_tmp12)
    _tmp15 = L*_tmp14
    _tmp16 = b*yf
    _tmp17 = L*x0
    _tmp18 = L*xf
    _tmp19 = _tmp17 - _tmp18
    _tmp20 = _tmp14/b
    _tmp21 = _tmp11*_tmp20
    _tmp22 = b*x0
    _tmp23 = b*xf
    _tmp24 = L*y0
    _tmp25 = L*yf
    _tmp26 = _tmp24 - _tmp25
    _tmp27 = _tmp20*_tmp9
    _tmp28 = b*y0
    _tmp29 = theta_l_dot**2
    _tmp30 = L*b
    _tmp31 = _tmp29*_tmp30
    _tmp32 = theta_r_dot**2
    _tmp33 = _tmp30*_tmp32
    _tmp34 = _tmp0*_tmp29
    _tmp35 = x0*y0
    _tmp36 = xf*yf
    _tmp37 = _tmp0*_tmp32
    _tmp38 = b**2
    _tmp39 = _tmp29*_tmp38
    _tmp40 = x0*yf
    _tmp41 = xf*y0
    _tmp42 = _tmp32*_tmp38
    _tmp43 = 2*_tmp18
    _tmp44 = _tmp22*_tmp43
    _tmp45 = 2*_tmp28
    _tmp46 = _tmp25*_tmp45
    _tmp47 = theta_l_dot*theta_r_dot
    _tmp48 = _tmp0*_tmp47
    _tmp49 = 2*_tmp48
    _tmp50 = 2*_tmp38
    _tmp51 = _tmp47*_tmp50
    _tmp52 = 2*phi
    _tmp53 = _tmp12**(-3/2)
    _tmp54 = r**2
    _tmp55 = 1/_tmp38
    _tmp56 = (1/4)*_tmp55
    _tmp57 = _tmp54*_tmp56
    _tmp58 = _tmp53*_tmp57
    _tmp59 = _tmp3*_tmp34
    _tmp60 = _tmp34*_tmp4
    _tmp61 = _tmp3*_tmp37
    _tmp62 = _tmp37*_tmp4
    _tmp63 = _tmp1*_tmp39
    _tmp64 = _tmp2*_tmp39
    _tmp65 = _tmp1*_tmp42
    _tmp66 = _tmp2*_tmp42
    _tmp67 = _tmp1*_tmp51
    _tmp68 = _tmp2*_tmp51
    _tmp69 = 4*_tmp17
    _tmp70 = _tmp28*_tmp69
    _tmp71 = _tmp16*_tmp69
    _tmp72 = 4*_tmp18
    _tmp73 = _tmp28*_tmp72
    _tmp74 = _tmp16*_tmp72
    _tmp75 = 4*_tmp48
    _tmp76 = _tmp7*_tmp75
    _tmp77 = 4*_tmp38
    _tmp78 = _tmp47*_tmp77
    _tmp79 = _tmp1*_tmp34 + _tmp1*_tmp37 - _tmp1*_tmp49 + _tmp2*_tmp34 + _tmp2*_tmp37 - _tmp2*_tmp49 + _tmp3*_tmp39 + _tmp3*_tmp42 + _tmp3*_tmp51 - _tmp34*_tmp6 - _tmp37*_tmp6 + _tmp39*_tmp4 - _tmp39*_tmp8 + _tmp4*_tmp42 + _tmp4*_tmp51 - _tmp42*_tmp8 + _tmp5*_tmp75 - _tmp7*_tmp78
    _tmp80 = (1/8)*_tmp53*_tmp54*_tmp55
    _tmp81 = 2*_tmp24
    _tmp82 = _tmp12*_tmp29
    _tmp83 = _tmp12*_tmp32
    _tmp84 = 2*_tmp12*_tmp47
    _tmp85 = 2*_tmp17
    _tmp86 = 2*_tmp16
    _tmp87 = _tmp12*_tmp18
    _tmp88 = 2*I_m
    _tmp89 = d**2*m_c
    _tmp90 = _tmp56*(I_c*_tmp54 + I_w*_tmp77 + _tmp38*_tmp54*m_c + _tmp54*_tmp77*m_w + _tmp54*_tmp88 + _tmp54*_tmp89)
    _tmp91 = _tmp57*(-I_c + _tmp38*m_c - _tmp88 - _tmp89)
    _tmp92 = r**3
    _tmp93 = _tmp56*_tmp92*d*m_c
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp15 + _tmp21*(-_tmp16 - _tmp19 + b*y0) + _tmp27*(_tmp22 - _tmp23 + _tmp26)
    _Phi[..., 0, 1] = _tmp15 + _tmp21*(-_tmp16 + _tmp19 + _tmp28) + _tmp27*(-_tmp23 - _tmp26 + b*x0)
    _Phi[..., 1, 0] = _tmp13
    _Phi[..., 1, 1] = _tmp13
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp11*_tmp58*(L*_tmp12*_tmp29*yf + L*_tmp12*_tmp32*yf + 2*L*_tmp12*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp29*_tmp38*yf + 2*L*_tmp32*_tmp38*yf + 4*L*_tmp38*theta_l_dot*theta_r_dot*yf + 2*_tmp0*_tmp29*b*xf + 2*_tmp0*_tmp32*b*x0 + _tmp12*_tmp29*b*x0 + _tmp12*_tmp32*b*xf - 2*_tmp22*_tmp34 - _tmp22*_tmp83 - 2*_tmp23*_tmp37 - _tmp23*_tmp82 - _tmp24*_tmp78 - _tmp24*_tmp82 - _tmp24*_tmp83 - _tmp25*_tmp84 - _tmp39*_tmp81 - _tmp42*_tmp81) + _tmp58*_tmp9*(_tmp16*_tmp82 - _tmp16*_tmp83 - _tmp17*_tmp78 - _tmp17*_tmp82 - _tmp17*_tmp83 + _tmp17*_tmp84 + _tmp18*_tmp78 - _tmp18*_tmp84 - _tmp28*_tmp82 + _tmp28*_tmp83 + _tmp29*_tmp87 + _tmp32*_tmp87 + _tmp34*_tmp45 - _tmp34*_tmp86 - _tmp37*_tmp45 + _tmp37*_tmp86 + _tmp39*_tmp43 - _tmp39*_tmp85 + _tmp42*_tmp43 - _tmp42*_tmp85) + _tmp58*(-_tmp1*_tmp31 + _tmp1*_tmp33 - _tmp2*_tmp31 + _tmp2*_tmp33 + _tmp29*_tmp44 - _tmp29*_tmp46 + _tmp3*_tmp31 - _tmp3*_tmp33 + _tmp31*_tmp4 - _tmp32*_tmp44 + _tmp32*_tmp46 - _tmp33*_tmp4 + _tmp34*_tmp35 + _tmp34*_tmp36 - _tmp34*_tmp40 - _tmp34*_tmp41 + _tmp35*_tmp37 - _tmp35*_tmp39 - _tmp35*_tmp42 - _tmp35*_tmp49 - _tmp35*_tmp51 + _tmp36*_tmp37 - _tmp36*_tmp39 - _tmp36*_tmp42 - _tmp36*_tmp49 - _tmp36*_tmp51 - _tmp37*_tmp40 - _tmp37*_tmp41 + _tmp39*_tmp40 + _tmp39*_tmp41 + _tmp40*_tmp42 + _tmp40*_tmp49 + _tmp40*_tmp51 + _tmp41*_tmp42 + _tmp41*_tmp49 + _tmp41*_tmp51)*np.sin(_tmp52) + _tmp80*(2*_tmp0*_tmp29*y0*yf + 2*_tmp0*_tmp3*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp32*y0*yf + 2*_tmp0*_tmp4*theta_l_dot*theta_r_dot + 2*_tmp12*_tmp29*_tmp38 + 2*_tmp12*_tmp32*_tmp38 + 4*_tmp12*_tmp38*theta_l_dot*theta_r_dot + 2*_tmp29*_tmp38*x0*xf + 2*_tmp32*_tmp38*x0*xf - _tmp34*_tmp50 - _tmp37*_tmp50 + 4*_tmp38*theta_l_dot*theta_r_dot*x0*xf - _tmp48*_tmp77 - _tmp59 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp76 - _tmp79) + _tmp80*(_tmp29*_tmp70 - _tmp29*_tmp71 - _tmp29*_tmp73 + _tmp29*_tmp74 + _tmp3*_tmp49 - _tmp32*_tmp70 + _tmp32*_tmp71 + _tmp32*_tmp73 - _tmp32*_tmp74 + _tmp34*_tmp8 + _tmp37*_tmp8 + _tmp39*_tmp6 + _tmp4*_tmp49 + _tmp42*_tmp6 + _tmp5*_tmp78 - _tmp59 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp76 + _tmp79)*np.cos(_tmp52)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp90
    _Mr[..., 0, 1] = _tmp91
    _Mr[..., 1, 0] = _tmp91
    _Mr[..., 1, 1] = _tmp90
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp29*_tmp93 + (1/4)*_tmp55*_tmp92*d*m_c*theta_l_dot*theta_r_dot
    _Vr[..., 1] = -_tmp32*_tmp93 + _tmp47*_tmp93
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
    # Total ops: 498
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
    _tmp4 = A*L
    _tmp5 = B*b
    _tmp6 = _tmp0*_tmp3/b
    _tmp7 = A*b
    _tmp8 = B*L
    _out = [_tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C), _tmp3*(theta_l_dot + theta_r_dot), _tmp1*_tmp6*(_tmp7*theta_l_dot + _tmp7*theta_r_dot - _tmp8*theta_l_dot + _tmp8*theta_r_dot) + _tmp2*_tmp6*(_tmp4*theta_l_dot - _tmp4*theta_r_dot + _tmp5*theta_l_dot + _tmp5*theta_r_dot), ]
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
    # Intermediate terms (9)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*L
    _tmp5 = B*b
    _tmp6 = _tmp0*_tmp3/b
    _tmp7 = A*b
    _tmp8 = B*L
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out[..., 1] = _tmp3*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp1*_tmp6*(_tmp7*theta_l_dot + _tmp7*theta_r_dot - _tmp8*theta_l_dot + _tmp8*theta_r_dot) + _tmp2*_tmp6*(_tmp4*theta_l_dot - _tmp4*theta_r_dot + _tmp5*theta_l_dot + _tmp5*theta_r_dot)
    # Total ops: 45
    return _out


def _line_decoupling_single(_q, _eta, _c, _p):
    """line_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/(b*math.sqrt(A**2 + B**2))
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*L
    _tmp6 = _tmp3*math.sin(phi)
    _out = [[_tmp4*(_tmp0 + _tmp1) + _tmp6*(B*b - _tmp5), _tmp4*(_tmp0 - _tmp1) + _tmp6*(B*b + _tmp5), ], [_tmp2, _tmp2, ], ]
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
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/(b*np.sqrt(A**2 + B**2))
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*L
    _tmp6 = _tmp3*np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp4*(_tmp0 + _tmp1) + _tmp6*(B*b - _tmp5)
    _out[..., 0, 1] = _tmp4*(_tmp0 - _tmp1) + _tmp6*(B*b + _tmp5)
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    # Total ops: 27
    return _out


def _line_drift_single(_q, _eta, _c, _p):
    """line_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_l_dot**2
    _tmp1 = A*L
    _tmp2 = theta_r_dot**2
    _tmp3 = (1/4)*r**2/(b**2*math.sqrt(A**2 + B**2))
    _tmp4 = B*L
    _out = [_tmp3*(A*_tmp0*b - A*_tmp2*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp4 - _tmp2*_tmp4)*math.sin(phi) + _tmp3*(2*A*L*theta_l_dot*theta_r_dot - B*_tmp0*b + B*_tmp2*b - _tmp0*_tmp1 - _tmp1*_tmp2)*math.cos(phi), 0, ]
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
    # Intermediate terms (5)
    _tmp0 = theta_l_dot**2
    _tmp1 = A*L
    _tmp2 = theta_r_dot**2
    _tmp3 = (1/4)*r**2/(b**2*np.sqrt(A**2 + B**2))
    _tmp4 = B*L
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp3*(A*_tmp0*b - A*_tmp2*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp4 - _tmp2*_tmp4)*np.sin(phi) + _tmp3*(2*A*L*theta_l_dot*theta_r_dot - B*_tmp0*b + B*_tmp2*b - _tmp0*_tmp1 - _tmp1*_tmp2)*np.cos(phi)
    # Total ops: 49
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
    _tmp5 = A*L
    _tmp6 = B*b
    _tmp7 = _tmp4/b
    _tmp8 = _tmp1*_tmp7
    _tmp9 = _tmp3*_tmp8
    _tmp10 = A*b
    _tmp11 = B*L
    _tmp12 = _tmp2*_tmp8
    _tmp13 = theta_l_dot**2
    _tmp14 = theta_r_dot**2
    _tmp15 = (1/4)*_tmp1*r**2/b**2
    _tmp16 = _tmp7*(A*_tmp2 + B*_tmp3)
    _out = [_tmp1*(A*(L*_tmp2 + x0) + B*(L*_tmp3 + y0) + C), _tmp4*(theta_l_dot + theta_r_dot), _tmp12*(_tmp10*theta_l_dot + _tmp10*theta_r_dot - _tmp11*theta_l_dot + _tmp11*theta_r_dot) + _tmp9*(_tmp5*theta_l_dot - _tmp5*theta_r_dot + _tmp6*theta_l_dot + _tmp6*theta_r_dot), _tmp12*(_tmp10 + _tmp11) + _tmp9*(B*b - _tmp5), _tmp12*(_tmp10 - _tmp11) + _tmp9*(_tmp5 + _tmp6), _tmp4, _tmp4, _tmp15*_tmp2*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp14*b - _tmp13*_tmp5 - _tmp13*_tmp6 - _tmp14*_tmp5) + _tmp15*_tmp3*(A*_tmp13*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp10*_tmp14 - _tmp11*_tmp13 - _tmp11*_tmp14), 0, L, r, A*_tmp3 - B*_tmp2, b, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp16, -_tmp16, 0, 0, 0, 0, 0, 0, 0, 0, ]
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
    # Intermediate terms (17)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = (1/2)*r
    _tmp5 = A*L
    _tmp6 = B*b
    _tmp7 = _tmp4/b
    _tmp8 = _tmp1*_tmp7
    _tmp9 = _tmp3*_tmp8
    _tmp10 = A*b
    _tmp11 = B*L
    _tmp12 = _tmp2*_tmp8
    _tmp13 = theta_l_dot**2
    _tmp14 = theta_r_dot**2
    _tmp15 = (1/4)*_tmp1*r**2/b**2
    _tmp16 = _tmp7*(A*_tmp2 + B*_tmp3)
    # Outputs
    _out = np.zeros(_batch + (34,))
    _out[..., 0] = _tmp1*(A*(L*_tmp2 + x0) + B*(L*_tmp3 + y0) + C)
    _out[..., 1] = _tmp4*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp12*(_tmp10*theta_l_dot + _tmp10*theta_r_dot - _tmp11*theta_l_dot + _tmp11*theta_r_dot) + _tmp9*(_tmp5*theta_l_dot - _tmp5*theta_r_dot + _tmp6*theta_l_dot + _tmp6*theta_r_dot)
    _out[..., 3] = _tmp12*(_tmp10 + _tmp11) + _tmp9*(B*b - _tmp5)
    _out[..., 4] = _tmp12*(_tmp10 - _tmp11) + _tmp9*(_tmp5 + _tmp6)
    _out[..., 5] = _tmp4
    _out[..., 6] = _tmp4
    _out[..., 7] = _tmp15*_tmp2*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp14*b - _tmp13*_tmp5 - _tmp13*_tmp6 - _tmp14*_tmp5) + _tmp15*_tmp3*(A*_tmp13*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp10*_tmp14 - _tmp11*_tmp13 - _tmp11*_tmp14)
    _out[..., 9] = L
    _out[..., 10] = r
    _out[..., 11] = A*_tmp3 - B*_tmp2
    _out[..., 12] = b
    _out[..., 13] = _tmp0
    _out[..., 24] = _tmp16
    _out[..., 25] = -_tmp16
    # Total ops: 102
    return _out


def _line_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = 1/math.sqrt(A**2 + B**2)
    _tmp3 = _tmp2*math.cos(phi)
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4/b
    _tmp6 = _tmp3*_tmp5
    _tmp7 = A*L
    _tmp8 = _tmp2*math.sin(phi)
    _tmp9 = _tmp5*_tmp8
    _tmp10 = B*b
    _tmp11 = theta_l_dot**2
    _tmp12 = theta_r_dot**2
    _tmp13 = r**2
    _tmp14 = b**2
    _tmp15 = 1/_tmp14
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp13*_tmp16
    _tmp18 = 2*I_m
    _tmp19 = 4*_tmp14
    _tmp20 = d**2*m_c
    _tmp21 = _tmp16*(I_c*_tmp13 + I_w*_tmp19 + _tmp13*_tmp14*m_c + _tmp13*_tmp18 + _tmp13*_tmp19*m_w + _tmp13*_tmp20)
    _tmp22 = _tmp17*(-I_c + _tmp14*m_c - _tmp18 - _tmp20)
    _tmp23 = r**3
    _tmp24 = _tmp16*_tmp23*d*m_c
    _Phi = [[_tmp6*(_tmp0 + _tmp1) + _tmp9*(B*b - _tmp7), _tmp6*(_tmp0 - _tmp1) + _tmp9*(_tmp10 + _tmp7), ], [_tmp4, _tmp4, ], ]
    _drift = [_tmp17*_tmp3*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp12*b - _tmp10*_tmp11 - _tmp11*_tmp7 - _tmp12*_tmp7) + _tmp17*_tmp8*(A*_tmp11*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp12 - _tmp1*_tmp11 - _tmp1*_tmp12), 0, ]
    _Mr = [[_tmp21, _tmp22, ], [_tmp22, _tmp21, ], ]
    _Vr = [-_tmp11*_tmp24 + (1/4)*_tmp15*_tmp23*d*m_c*theta_l_dot*theta_r_dot, -_tmp12*_tmp24 + _tmp24*theta_l_dot*theta_r_dot, ]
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
    # Intermediate terms (25)
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = 1/np.sqrt(A**2 + B**2)
    _tmp3 = _tmp2*np.cos(phi)
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4/b
    _tmp6 = _tmp3*_tmp5
    _tmp7 = A*L
    _tmp8 = _tmp2*np.sin(phi)
    _tmp9 = _tmp5*_tmp8
    _tmp10 = B*b
    _tmp11 = theta_l_dot**2
    _tmp12 = theta_r_dot**2
    _tmp13 = r**2
    _tmp14 = b**2
    _tmp15 = 1/_tmp14
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp13*_tmp16
    _tmp18 = 2*I_m
    _tmp19 = 4*_tmp14
    _tmp20 = d**2*m_c
    _tmp21 = _tmp16*(I_c*_tmp13 + I_w*_tmp19 + _tmp13*_tmp14*m_c + _tmp13*_tmp18 + _tmp13*_tmp19*m_w + _tmp13*_tmp20)
    _tmp22 = _tmp17*(-I_c + _tmp14*m_c - _tmp18 - _tmp20)
    _tmp23 = r**3
    _tmp24 = _tmp16*_tmp23*d*m_c
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp6*(_tmp0 + _tmp1) + _tmp9*(B*b - _tmp7)
    _Phi[..., 0, 1] = _tmp6*(_tmp0 - _tmp1) + _tmp9*(_tmp10 + _tmp7)
    _Phi[..., 1, 0] = _tmp4
    _Phi[..., 1, 1] = _tmp4
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp17*_tmp3*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp12*b - _tmp10*_tmp11 - _tmp11*_tmp7 - _tmp12*_tmp7) + _tmp17*_tmp8*(A*_tmp11*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp12 - _tmp1*_tmp11 - _tmp1*_tmp12)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp21
    _Mr[..., 0, 1] = _tmp22
    _Mr[..., 1, 0] = _tmp22
    _Mr[..., 1, 1] = _tmp21
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp11*_tmp24 + (1/4)*_tmp15*_tmp23*d*m_c*theta_l_dot*theta_r_dot
    _Vr[..., 1] = -_tmp12*_tmp24 + _tmp24*theta_l_dot*theta_r_dot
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
    _tmp9 = L*theta_l_dot
    _tmp10 = L*theta_r_dot
    _tmp11 = b*y0
    _tmp12 = b*yf
    _tmp13 = _tmp6*_tmp8/b
    _tmp14 = b*xf
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1, L*_tmp7*_tmp8 + _tmp0*_tmp13*(-_tmp10*x0 + _tmp10*xf + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp12*theta_l_dot - _tmp12*theta_r_dot + _tmp9*x0 - _tmp9*xf) + _tmp13*_tmp3*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp10*yf - _tmp14*theta_l_dot - _tmp14*theta_r_dot - _tmp9*y0 + b*theta_l_dot*x0 + b*theta_r_dot*x0), ]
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
    # Intermediate terms (15)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/np.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = L*theta_l_dot
    _tmp10 = L*theta_r_dot
    _tmp11 = b*y0
    _tmp12 = b*yf
    _tmp13 = _tmp6*_tmp8/b
    _tmp14 = b*xf
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1
    _out[..., 2] = L*_tmp7*_tmp8 + _tmp0*_tmp13*(-_tmp10*x0 + _tmp10*xf + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp12*theta_l_dot - _tmp12*theta_r_dot + _tmp9*x0 - _tmp9*xf) + _tmp13*_tmp3*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp10*yf - _tmp14*theta_l_dot - _tmp14*theta_r_dot - _tmp9*y0 + b*theta_l_dot*x0 + b*theta_r_dot*x0)
    # Total ops: 97
    return _out


def _circle_modified_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = 2*L
    _tmp2 = math.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = _tmp3/math.sqrt(L**2 + _tmp0*_tmp1*(x0 - xf) + _tmp1*_tmp2*(y0 - yf) + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp5 = L*_tmp4
    _tmp6 = b*yf
    _tmp7 = L*x0 - L*xf
    _tmp8 = _tmp4/b
    _tmp9 = _tmp2*_tmp8
    _tmp10 = b*xf
    _tmp11 = L*y0 - L*yf
    _tmp12 = _tmp0*_tmp8
    _tmp13 = a1*a2
    _out = [[_tmp12*(-_tmp10 + _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 - _tmp7 + b*y0), _tmp12*(-_tmp10 - _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 + _tmp7 + b*y0), ], [_tmp3*(-_tmp13 + a1 + a2), _tmp3*(_tmp13 + a1 - a2), ], ]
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
    _tmp0 = np.cos(phi)
    _tmp1 = 2*L
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = _tmp3/np.sqrt(L**2 + _tmp0*_tmp1*(x0 - xf) + _tmp1*_tmp2*(y0 - yf) + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp5 = L*_tmp4
    _tmp6 = b*yf
    _tmp7 = L*x0 - L*xf
    _tmp8 = _tmp4/b
    _tmp9 = _tmp2*_tmp8
    _tmp10 = b*xf
    _tmp11 = L*y0 - L*yf
    _tmp12 = _tmp0*_tmp8
    _tmp13 = a1*a2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp12*(-_tmp10 + _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 - _tmp7 + b*y0)
    _out[..., 0, 1] = _tmp12*(-_tmp10 - _tmp11 + b*x0) + _tmp5 + _tmp9*(-_tmp6 + _tmp7 + b*y0)
    _out[..., 1, 0] = _tmp3*(-_tmp13 + a1 + a2)
    _out[..., 1, 1] = _tmp3*(_tmp13 + a1 - a2)
    # Total ops: 69
    return _out


def _circle_modified_drift_single(_q, _eta, _c, _p):
    """circle_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = y0**2
    _tmp1 = theta_l_dot**2
    _tmp2 = L*b
    _tmp3 = _tmp1*_tmp2
    _tmp4 = yf**2
    _tmp5 = x0**2
    _tmp6 = theta_r_dot**2
    _tmp7 = _tmp2*_tmp6
    _tmp8 = xf**2
    _tmp9 = L**2
    _tmp10 = _tmp1*_tmp9
    _tmp11 = x0*y0
    _tmp12 = xf*yf
    _tmp13 = _tmp6*_tmp9
    _tmp14 = b**2
    _tmp15 = _tmp1*_tmp14
    _tmp16 = x0*yf
    _tmp17 = xf*y0
    _tmp18 = _tmp14*_tmp6
    _tmp19 = 2*x0
    _tmp20 = _tmp19*xf
    _tmp21 = 2*y0
    _tmp22 = _tmp21*yf
    _tmp23 = theta_l_dot*theta_r_dot
    _tmp24 = _tmp23*_tmp9
    _tmp25 = _tmp19*y0
    _tmp26 = _tmp19*yf
    _tmp27 = _tmp21*xf
    _tmp28 = 2*_tmp24
    _tmp29 = _tmp14*_tmp23
    _tmp30 = 2*_tmp14
    _tmp31 = _tmp23*_tmp30
    _tmp32 = 2*phi
    _tmp33 = math.cos(phi)
    _tmp34 = 2*L
    _tmp35 = math.sin(phi)
    _tmp36 = _tmp0 - _tmp20 - _tmp22 + _tmp33*_tmp34*(x0 - xf) + _tmp34*_tmp35*(y0 - yf) + _tmp4 + _tmp5 + _tmp8 + _tmp9
    _tmp37 = r**2/(_tmp14*_tmp36**(3/2))
    _tmp38 = (1/4)*_tmp37
    _tmp39 = _tmp0*_tmp10
    _tmp40 = _tmp10*_tmp4
    _tmp41 = _tmp0*_tmp13
    _tmp42 = _tmp13*_tmp4
    _tmp43 = _tmp15*_tmp5
    _tmp44 = _tmp15*_tmp8
    _tmp45 = _tmp18*_tmp5
    _tmp46 = _tmp18*_tmp8
    _tmp47 = _tmp31*_tmp5
    _tmp48 = _tmp31*_tmp8
    _tmp49 = b*y0
    _tmp50 = L*x0
    _tmp51 = 4*_tmp50
    _tmp52 = _tmp49*_tmp51
    _tmp53 = b*yf
    _tmp54 = _tmp51*_tmp53
    _tmp55 = L*xf
    _tmp56 = 4*_tmp55
    _tmp57 = _tmp49*_tmp56
    _tmp58 = _tmp53*_tmp56
    _tmp59 = 4*_tmp24
    _tmp60 = y0*yf
    _tmp61 = _tmp59*_tmp60
    _tmp62 = 4*_tmp14
    _tmp63 = _tmp23*_tmp62
    _tmp64 = x0*xf
    _tmp65 = _tmp0*_tmp15 + _tmp0*_tmp18 + _tmp0*_tmp31 - _tmp10*_tmp20 + _tmp10*_tmp5 + _tmp10*_tmp8 - _tmp13*_tmp20 + _tmp13*_tmp5 + _tmp13*_tmp8 - _tmp15*_tmp22 + _tmp15*_tmp4 - _tmp18*_tmp22 + _tmp18*_tmp4 - _tmp28*_tmp5 - _tmp28*_tmp8 + _tmp31*_tmp4 + _tmp59*_tmp64 - _tmp60*_tmp63
    _tmp66 = (1/8)*_tmp37
    _tmp67 = L*y0
    _tmp68 = L*_tmp21
    _tmp69 = b*xf
    _tmp70 = _tmp1*_tmp36
    _tmp71 = _tmp36*_tmp6
    _tmp72 = _tmp23*_tmp36
    _tmp73 = L*_tmp19
    _tmp74 = _tmp34*xf
    _tmp75 = _tmp21*b
    _tmp76 = 2*_tmp53
    _out = [_tmp33*_tmp38*(_tmp10*_tmp75 - _tmp10*_tmp76 - _tmp13*_tmp75 + _tmp13*_tmp76 - _tmp15*_tmp73 + _tmp15*_tmp74 - _tmp18*_tmp73 + _tmp18*_tmp74 - _tmp49*_tmp70 + _tmp49*_tmp71 - _tmp50*_tmp63 - _tmp50*_tmp70 - _tmp50*_tmp71 + _tmp53*_tmp70 - _tmp53*_tmp71 + _tmp55*_tmp63 + _tmp55*_tmp70 + _tmp55*_tmp71 + _tmp72*_tmp73 - _tmp72*_tmp74) + _tmp35*_tmp38*(2*L*_tmp1*_tmp14*yf + L*_tmp1*_tmp36*yf + 2*L*_tmp14*_tmp6*yf + 4*L*_tmp14*theta_l_dot*theta_r_dot*yf + L*_tmp36*_tmp6*yf + 2*L*_tmp36*theta_l_dot*theta_r_dot*y0 + _tmp1*_tmp36*b*x0 + 2*_tmp1*_tmp9*b*xf - _tmp10*_tmp19*b - 2*_tmp13*_tmp69 - _tmp15*_tmp68 - _tmp18*_tmp68 - _tmp34*_tmp72*yf + _tmp36*_tmp6*b*xf + 2*_tmp6*_tmp9*b*x0 - _tmp63*_tmp67 - _tmp67*_tmp70 - _tmp67*_tmp71 - _tmp69*_tmp70 - _tmp71*b*x0) + _tmp38*(_tmp0*_tmp3 - _tmp0*_tmp7 + _tmp10*_tmp11 + _tmp10*_tmp12 - _tmp10*_tmp16 - _tmp10*_tmp17 + _tmp11*_tmp13 - _tmp11*_tmp15 - _tmp11*_tmp18 + _tmp12*_tmp13 - _tmp12*_tmp15 - _tmp12*_tmp18 - _tmp12*_tmp28 - _tmp12*_tmp31 - _tmp13*_tmp16 - _tmp13*_tmp17 + _tmp15*_tmp16 + _tmp15*_tmp17 + _tmp16*_tmp18 + _tmp17*_tmp18 + _tmp20*_tmp3 - _tmp20*_tmp7 - _tmp22*_tmp3 + _tmp22*_tmp7 - _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp27 - _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp27*_tmp29 + _tmp3*_tmp4 - _tmp3*_tmp5 - _tmp3*_tmp8 - _tmp4*_tmp7 + _tmp5*_tmp7 + _tmp7*_tmp8)*math.sin(_tmp32) + _tmp66*(2*_tmp0*_tmp9*theta_l_dot*theta_r_dot + 2*_tmp1*_tmp14*_tmp36 + 2*_tmp1*_tmp14*x0*xf + 2*_tmp1*_tmp9*y0*yf - _tmp10*_tmp30 - _tmp13*_tmp30 + 2*_tmp14*_tmp36*_tmp6 + 4*_tmp14*_tmp36*theta_l_dot*theta_r_dot + 2*_tmp14*_tmp6*x0*xf + 4*_tmp14*theta_l_dot*theta_r_dot*x0*xf - _tmp24*_tmp62 - _tmp39 + 2*_tmp4*_tmp9*theta_l_dot*theta_r_dot - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 + 2*_tmp6*_tmp9*y0*yf - _tmp61 - _tmp65) + _tmp66*(_tmp0*_tmp28 + _tmp1*_tmp52 - _tmp1*_tmp54 - _tmp1*_tmp57 + _tmp1*_tmp58 + _tmp10*_tmp22 + _tmp13*_tmp22 + _tmp15*_tmp20 + _tmp18*_tmp20 + _tmp28*_tmp4 - _tmp39 - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 - _tmp52*_tmp6 + _tmp54*_tmp6 + _tmp57*_tmp6 - _tmp58*_tmp6 - _tmp61 + _tmp63*_tmp64 + _tmp65)*math.cos(_tmp32), 0, ]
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
    # Intermediate terms (77)
    _tmp0 = y0**2
    _tmp1 = theta_l_dot**2
    _tmp2 = L*b
    _tmp3 = _tmp1*_tmp2
    _tmp4 = yf**2
    _tmp5 = x0**2
    _tmp6 = theta_r_dot**2
    _tmp7 = _tmp2*_tmp6
    _tmp8 = xf**2
    _tmp9 = L**2
    _tmp10 = _tmp1*_tmp9
    _tmp11 = x0*y0
    _tmp12 = xf*yf
    _tmp13 = _tmp6*_tmp9
    _tmp14 = b**2
    _tmp15 = _tmp1*_tmp14
    _tmp16 = x0*yf
    _tmp17 = xf*y0
    _tmp18 = _tmp14*_tmp6
    _tmp19 = 2*x0
    _tmp20 = _tmp19*xf
    _tmp21 = 2*y0
    _tmp22 = _tmp21*yf
    _tmp23 = theta_l_dot*theta_r_dot
    _tmp24 = _tmp23*_tmp9
    _tmp25 = _tmp19*y0
    _tmp26 = _tmp19*yf
    _tmp27 = _tmp21*xf
    _tmp28 = 2*_tmp24
    _tmp29 = _tmp14*_tmp23
    _tmp30 = 2*_tmp14
    _tmp31 = _tmp23*_tmp30
    _tmp32 = 2*phi
    _tmp33 = np.cos(phi)
    _tmp34 = 2*L
    _tmp35 = np.sin(phi)
    _tmp36 = _tmp0 - _tmp20 - _tmp22 + _tmp33*_tmp34*(x0 - xf) + _tmp34*_tmp35*(y0 - yf) + _tmp4 + _tmp5 + _tmp8 + _tmp9
    _tmp37 = r**2/(_tmp14*_tmp36**(3/2))
    _tmp38 = (1/4)*_tmp37
    _tmp39 = _tmp0*_tmp10
    _tmp40 = _tmp10*_tmp4
    _tmp41 = _tmp0*_tmp13
    _tmp42 = _tmp13*_tmp4
    _tmp43 = _tmp15*_tmp5
    _tmp44 = _tmp15*_tmp8
    _tmp45 = _tmp18*_tmp5
    _tmp46 = _tmp18*_tmp8
    _tmp47 = _tmp31*_tmp5
    _tmp48 = _tmp31*_tmp8
    _tmp49 = b*y0
    _tmp50 = L*x0
    _tmp51 = 4*_tmp50
    _tmp52 = _tmp49*_tmp51
    _tmp53 = b*yf
    _tmp54 = _tmp51*_tmp53
    _tmp55 = L*xf
    _tmp56 = 4*_tmp55
    _tmp57 = _tmp49*_tmp56
    _tmp58 = _tmp53*_tmp56
    _tmp59 = 4*_tmp24
    _tmp60 = y0*yf
    _tmp61 = _tmp59*_tmp60
    _tmp62 = 4*_tmp14
    _tmp63 = _tmp23*_tmp62
    _tmp64 = x0*xf
    _tmp65 = _tmp0*_tmp15 + _tmp0*_tmp18 + _tmp0*_tmp31 - _tmp10*_tmp20 + _tmp10*_tmp5 + _tmp10*_tmp8 - _tmp13*_tmp20 + _tmp13*_tmp5 + _tmp13*_tmp8 - _tmp15*_tmp22 + _tmp15*_tmp4 - _tmp18*_tmp22 + _tmp18*_tmp4 - _tmp28*_tmp5 - _tmp28*_tmp8 + _tmp31*_tmp4 + _tmp59*_tmp64 - _tmp60*_tmp63
    _tmp66 = (1/8)*_tmp37
    _tmp67 = L*y0
    _tmp68 = L*_tmp21
    _tmp69 = b*xf
    _tmp70 = _tmp1*_tmp36
    _tmp71 = _tmp36*_tmp6
    _tmp72 = _tmp23*_tmp36
    _tmp73 = L*_tmp19
    _tmp74 = _tmp34*xf
    _tmp75 = _tmp21*b
    _tmp76 = 2*_tmp53
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp33*_tmp38*(_tmp10*_tmp75 - _tmp10*_tmp76 - _tmp13*_tmp75 + _tmp13*_tmp76 - _tmp15*_tmp73 + _tmp15*_tmp74 - _tmp18*_tmp73 + _tmp18*_tmp74 - _tmp49*_tmp70 + _tmp49*_tmp71 - _tmp50*_tmp63 - _tmp50*_tmp70 - _tmp50*_tmp71 + _tmp53*_tmp70 - _tmp53*_tmp71 + _tmp55*_tmp63 + _tmp55*_tmp70 + _tmp55*_tmp71 + _tmp72*_tmp73 - _tmp72*_tmp74) + _tmp35*_tmp38*(2*L*_tmp1*_tmp14*yf + L*_tmp1*_tmp36*yf + 2*L*_tmp14*_tmp6*yf + 4*L*_tmp14*theta_l_dot*theta_r_dot*yf + L*_tmp36*_tmp6*yf + 2*L*_tmp36*theta_l_dot*theta_r_dot*y0 + _tmp1*_tmp36*b*x0 + 2*_tmp1*_tmp9*b*xf - _tmp10*_tmp19*b - 2*_tmp13*_tmp69 - _tmp15*_tmp68 - _tmp18*_tmp68 - _tmp34*_tmp72*yf + _tmp36*_tmp6*b*xf + 2*_tmp6*_tmp9*b*x0 - _tmp63*_tmp67 - _tmp67*_tmp70 - _tmp67*_tmp71 - _tmp69*_tmp70 - _tmp71*b*x0) + _tmp38*(_tmp0*_tmp3 - _tmp0*_tmp7 + _tmp10*_tmp11 + _tmp10*_tmp12 - _tmp10*_tmp16 - _tmp10*_tmp17 + _tmp11*_tmp13 - _tmp11*_tmp15 - _tmp11*_tmp18 + _tmp12*_tmp13 - _tmp12*_tmp15 - _tmp12*_tmp18 - _tmp12*_tmp28 - _tmp12*_tmp31 - _tmp13*_tmp16 - _tmp13*_tmp17 + _tmp15*_tmp16 + _tmp15*_tmp17 + _tmp16*_tmp18 + _tmp17*_tmp18 + _tmp20*_tmp3 - _tmp20*_tmp7 - _tmp22*_tmp3 + _tmp22*_tmp7 - _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp27 - _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp27*_tmp29 + _tmp3*_tmp4 - _tmp3*_tmp5 - _tmp3*_tmp8 - _tmp4*_tmp7 + _tmp5*_tmp7 + _tmp7*_tmp8)*np.sin(_tmp32) + _tmp66*(2*_tmp0*_tmp9*theta_l_dot*theta_r_dot + 2*_tmp1*_tmp14*_tmp36 + 2*_tmp1*_tmp14*x0*xf + 2*_tmp1*_tmp9*y0*yf - _tmp10*_tmp30 - _tmp13*_tmp30 + 2*_tmp14*_tmp36*_tmp6 + 4*_tmp14*_tmp36*theta_l_dot*theta_r_dot + 2*_tmp14*_tmp6*x0*xf + 4*_tmp14*theta_l_dot*theta_r_dot*x0*xf - _tmp24*_tmp62 - _tmp39 + 2*_tmp4*_tmp9*theta_l_dot*theta_r_dot - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 + 2*_tmp6*_tmp9*y0*yf - _tmp61 - _tmp65) + _tmp66*(_tmp0*_tmp28 + _tmp1*_tmp52 - _tmp1*_tmp54 - _tmp1*_tmp57 + _tmp1*_tmp58 + _tmp10*_tmp22 + _tmp13*_tmp22 + _tmp15*_tmp20 + _tmp18*_tmp20 + _tmp28*_tmp4 - _tmp39 - _tmp40 - _tmp41 - _tmp42 - _tmp43 - _tmp44 - _tmp45 - _tmp46 - _tmp47 - _tmp48 - _tmp52*_tmp6 + _tmp54*_tmp6 + _tmp57*_tmp6 - _tmp58*_tmp6 - _tmp61 + _tmp63*_tmp64 + _tmp65)*np.cos(_tmp32)
    # Total ops: 431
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
    _tmp16 = _tmp15*x0
    _tmp17 = 2*yf
    _tmp18 = _tmp17*y0
    _tmp19 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp16 - _tmp18
    _tmp20 = _tmp19 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp21 = 1/math.sqrt(_tmp20)
    _tmp22 = L*_tmp21
    _tmp23 = L*x0
    _tmp24 = _tmp23*theta_l_dot
    _tmp25 = L*xf
    _tmp26 = _tmp25*theta_r_dot
    _tmp27 = b*y0
    _tmp28 = b*yf
    _tmp29 = _tmp6/b
    _tmp30 = _tmp21*_tmp29
    _tmp31 = _tmp0*_tmp30
    _tmp32 = L*y0
    _tmp33 = L*yf
    _tmp34 = b*xf
    _tmp35 = _tmp3*_tmp30
    _tmp36 = _tmp22*_tmp6
    _tmp37 = _tmp23 - _tmp25
    _tmp38 = b*x0
    _tmp39 = _tmp32 - _tmp33
    _tmp40 = a1*a2
    _tmp41 = theta_l_dot**2
    _tmp42 = L*b
    _tmp43 = _tmp41*_tmp42
    _tmp44 = theta_r_dot**2
    _tmp45 = _tmp42*_tmp44
    _tmp46 = _tmp10*_tmp41
    _tmp47 = x0*y0
    _tmp48 = xf*yf
    _tmp49 = _tmp10*_tmp44
    _tmp50 = b**2
    _tmp51 = _tmp41*_tmp50
    _tmp52 = x0*yf
    _tmp53 = xf*y0
    _tmp54 = _tmp44*_tmp50
    _tmp55 = 2*_tmp25
    _tmp56 = _tmp38*_tmp55
    _tmp57 = 2*_tmp27
    _tmp58 = _tmp33*_tmp57
    _tmp59 = theta_l_dot*theta_r_dot
    _tmp60 = _tmp10*_tmp59
    _tmp61 = 2*x0
    _tmp62 = _tmp61*y0
    _tmp63 = _tmp61*yf
    _tmp64 = _tmp15*y0
    _tmp65 = _tmp15*yf
    _tmp66 = _tmp50*_tmp59
    _tmp67 = 2*phi
    _tmp68 = r**2/(_tmp20**(3/2)*_tmp50)
    _tmp69 = (1/4)*_tmp68
    _tmp70 = _tmp13*_tmp46
    _tmp71 = _tmp14*_tmp46
    _tmp72 = _tmp13*_tmp49
    _tmp73 = _tmp14*_tmp49
    _tmp74 = _tmp11*_tmp51
    _tmp75 = _tmp12*_tmp51
    _tmp76 = _tmp11*_tmp54
    _tmp77 = _tmp12*_tmp54
    _tmp78 = 2*_tmp50
    _tmp79 = _tmp59*_tmp78
    _tmp80 = _tmp11*_tmp79
    _tmp81 = _tmp12*_tmp79
    _tmp82 = 2*_tmp60
    _tmp83 = 4*_tmp23
    _tmp84 = _tmp27*_tmp83
    _tmp85 = _tmp28*_tmp83
    _tmp86 = 4*_tmp25
    _tmp87 = _tmp27*_tmp86
    _tmp88 = _tmp28*_tmp86
    _tmp89 = 4*_tmp60
    _tmp90 = y0*yf
    _tmp91 = _tmp89*_tmp90
    _tmp92 = 4*_tmp50
    _tmp93 = _tmp59*_tmp92
    _tmp94 = x0*xf
    _tmp95 = _tmp11*_tmp46 + _tmp11*_tmp49 - _tmp11*_tmp82 + _tmp12*_tmp46 + _tmp12*_tmp49 - _tmp12*_tmp82 + _tmp13*_tmp51 + _tmp13*_tmp54 + _tmp13*_tmp79 + _tmp14*_tmp51 + _tmp14*_tmp54 + _tmp14*_tmp79 - _tmp16*_tmp46 - _tmp16*_tmp49 - _tmp18*_tmp51 - _tmp18*_tmp54 + _tmp89*_tmp94 - _tmp90*_tmp93
    _tmp96 = (1/8)*_tmp68
    _tmp97 = 2*_tmp32
    _tmp98 = _tmp20*_tmp41
    _tmp99 = _tmp20*_tmp44
    _tmp100 = 2*_tmp20
    _tmp101 = _tmp24*theta_r_dot
    _tmp102 = _tmp26*theta_l_dot
    _tmp103 = 2*_tmp23
    _tmp104 = 2*_tmp28
    _tmp105 = _tmp20*_tmp25
    _tmp106 = a2*b
    _tmp107 = _tmp1*a1
    _tmp108 = _tmp4*a1
    _tmp109 = _tmp3*a2
    _tmp110 = _tmp0*a2
    _tmp111 = _tmp3*_tmp40
    _tmp112 = _tmp0*_tmp40
    _tmp113 = 2*y0
    _tmp114 = _tmp29*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp107*y0 - _tmp108*x0 - _tmp109*_tmp27 - _tmp110*_tmp34 - _tmp111*_tmp28 - _tmp112*_tmp38 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf)
    _tmp115 = _tmp29*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp61 - _tmp17*_tmp4)
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1, _tmp22*_tmp7 + _tmp31*(-_tmp23*theta_r_dot + _tmp24 - _tmp25*theta_l_dot + _tmp26 + _tmp27*theta_l_dot + _tmp27*theta_r_dot - _tmp28*theta_l_dot - _tmp28*theta_r_dot) + _tmp35*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp32*theta_l_dot - _tmp33*theta_r_dot - _tmp34*theta_l_dot - _tmp34*theta_r_dot + b*theta_l_dot*x0 + b*theta_r_dot*x0), _tmp31*(-_tmp28 - _tmp37 + b*y0) + _tmp35*(-_tmp34 + _tmp38 + _tmp39) + _tmp36, _tmp31*(_tmp27 - _tmp28 + _tmp37) + _tmp35*(-_tmp34 - _tmp39 + b*x0) + _tmp36, _tmp6*(-_tmp40 + a1 + a2), _tmp6*(_tmp40 + a1 - a2), _tmp0*_tmp69*(L*_tmp20*_tmp41*yf + L*_tmp20*_tmp44*yf + 2*L*_tmp20*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp41*_tmp50*yf + 2*L*_tmp44*_tmp50*yf + 4*L*_tmp50*theta_l_dot*theta_r_dot*yf + 2*_tmp10*_tmp41*b*xf + 2*_tmp10*_tmp44*b*x0 - _tmp100*_tmp33*theta_l_dot*theta_r_dot + _tmp20*_tmp41*b*x0 + _tmp20*_tmp44*b*xf - _tmp32*_tmp92*theta_l_dot*theta_r_dot - _tmp32*_tmp98 - _tmp32*_tmp99 - 2*_tmp34*_tmp49 - _tmp34*_tmp98 - 2*_tmp38*_tmp46 - _tmp38*_tmp99 - _tmp51*_tmp97 - _tmp54*_tmp97) + _tmp3*_tmp69*(_tmp100*_tmp101 - _tmp100*_tmp102 - _tmp101*_tmp92 + _tmp102*_tmp92 - _tmp103*_tmp51 - _tmp103*_tmp54 - _tmp104*_tmp46 + _tmp104*_tmp49 + _tmp105*_tmp41 + _tmp105*_tmp44 - _tmp23*_tmp98 - _tmp23*_tmp99 - _tmp27*_tmp98 + _tmp27*_tmp99 + _tmp28*_tmp98 - _tmp28*_tmp99 + _tmp46*_tmp57 - _tmp49*_tmp57 + _tmp51*_tmp55 + _tmp54*_tmp55) + _tmp69*(-_tmp11*_tmp43 + _tmp11*_tmp45 - _tmp12*_tmp43 + _tmp12*_tmp45 + _tmp13*_tmp43 - _tmp13*_tmp45 + _tmp14*_tmp43 - _tmp14*_tmp45 + _tmp41*_tmp56 - _tmp41*_tmp58 - _tmp44*_tmp56 + _tmp44*_tmp58 + _tmp46*_tmp47 + _tmp46*_tmp48 - _tmp46*_tmp52 - _tmp46*_tmp53 + _tmp47*_tmp49 - _tmp47*_tmp51 - _tmp47*_tmp54 + _tmp48*_tmp49 - _tmp48*_tmp51 - _tmp48*_tmp54 - _tmp49*_tmp52 - _tmp49*_tmp53 + _tmp51*_tmp52 + _tmp51*_tmp53 + _tmp52*_tmp54 + _tmp53*_tmp54 - _tmp60*_tmp62 + _tmp60*_tmp63 + _tmp60*_tmp64 - _tmp60*_tmp65 - _tmp62*_tmp66 + _tmp63*_tmp66 + _tmp64*_tmp66 - _tmp65*_tmp66)*math.sin(_tmp67) + _tmp96*(2*_tmp10*_tmp13*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp14*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp41*y0*yf + 2*_tmp10*_tmp44*y0*yf + 2*_tmp20*_tmp41*_tmp50 + 2*_tmp20*_tmp44*_tmp50 + 4*_tmp20*_tmp50*theta_l_dot*theta_r_dot + 2*_tmp41*_tmp50*x0*xf + 2*_tmp44*_tmp50*x0*xf - _tmp46*_tmp78 - _tmp49*_tmp78 + 4*_tmp50*theta_l_dot*theta_r_dot*x0*xf - _tmp60*_tmp92 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp77 - _tmp80 - _tmp81 - _tmp91 - _tmp95) + _tmp96*(_tmp13*_tmp82 + _tmp14*_tmp82 + _tmp16*_tmp51 + _tmp16*_tmp54 + _tmp18*_tmp46 + _tmp18*_tmp49 + _tmp41*_tmp84 - _tmp41*_tmp85 - _tmp41*_tmp87 + _tmp41*_tmp88 - _tmp44*_tmp84 + _tmp44*_tmp85 + _tmp44*_tmp87 - _tmp44*_tmp88 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp77 - _tmp80 - _tmp81 - _tmp91 + _tmp93*_tmp94 + _tmp95)*math.cos(_tmp67), 0, r, -L*_tmp106 - _tmp107*x0 + _tmp107*xf + _tmp108*y0 - _tmp108*yf + _tmp109*_tmp34 - _tmp109*_tmp38 - _tmp110*_tmp27 + _tmp110*_tmp28 - _tmp111*_tmp34 + _tmp111*_tmp38 + _tmp112*_tmp27 - _tmp112*_tmp28 + _tmp40*_tmp42, b, _tmp1*_tmp113 - _tmp1*_tmp17 - _tmp15*_tmp4 + _tmp19 + _tmp4*_tmp61, 0, 0, 0, 0, -_tmp106*_tmp3 - _tmp107 + _tmp3*a1*a2*b, -_tmp0*_tmp106 + _tmp0*_tmp40*b + _tmp108, _tmp114, -_tmp114, 0, 0, 0, 0, -_tmp15 + _tmp61 + _tmp8, _tmp113 - _tmp17 + _tmp9, _tmp115, -_tmp115, ]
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
    # Intermediate terms (116)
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
    _tmp16 = _tmp15*x0
    _tmp17 = 2*yf
    _tmp18 = _tmp17*y0
    _tmp19 = _tmp10 + _tmp11 + _tmp12 + _tmp13 + _tmp14 - _tmp16 - _tmp18
    _tmp20 = _tmp19 + _tmp2*_tmp9 + _tmp5*_tmp8
    _tmp21 = 1/np.sqrt(_tmp20)
    _tmp22 = L*_tmp21
    _tmp23 = L*x0
    _tmp24 = _tmp23*theta_l_dot
    _tmp25 = L*xf
    _tmp26 = _tmp25*theta_r_dot
    _tmp27 = b*y0
    _tmp28 = b*yf
    _tmp29 = _tmp6/b
    _tmp30 = _tmp21*_tmp29
    _tmp31 = _tmp0*_tmp30
    _tmp32 = L*y0
    _tmp33 = L*yf
    _tmp34 = b*xf
    _tmp35 = _tmp3*_tmp30
    _tmp36 = _tmp22*_tmp6
    _tmp37 = _tmp23 - _tmp25
    _tmp38 = b*x0
    _tmp39 = _tmp32 - _tmp33
    _tmp40 = a1*a2
    _tmp41 = theta_l_dot**2
    _tmp42 = L*b
    _tmp43 = _tmp41*_tmp42
    _tmp44 = theta_r_dot**2
    _tmp45 = _tmp42*_tmp44
    _tmp46 = _tmp10*_tmp41
    _tmp47 = x0*y0
    _tmp48 = xf*yf
    _tmp49 = _tmp10*_tmp44
    _tmp50 = b**2
    _tmp51 = _tmp41*_tmp50
    _tmp52 = x0*yf
    _tmp53 = xf*y0
    _tmp54 = _tmp44*_tmp50
    _tmp55 = 2*_tmp25
    _tmp56 = _tmp38*_tmp55
    _tmp57 = 2*_tmp27
    _tmp58 = _tmp33*_tmp57
    _tmp59 = theta_l_dot*theta_r_dot
    _tmp60 = _tmp10*_tmp59
    _tmp61 = 2*x0
    _tmp62 = _tmp61*y0
    _tmp63 = _tmp61*yf
    _tmp64 = _tmp15*y0
    _tmp65 = _tmp15*yf
    _tmp66 = _tmp50*_tmp59
    _tmp67 = 2*phi
    _tmp68 = r**2/(_tmp20**(3/2)*_tmp50)
    _tmp69 = (1/4)*_tmp68
    _tmp70 = _tmp13*_tmp46
    _tmp71 = _tmp14*_tmp46
    _tmp72 = _tmp13*_tmp49
    _tmp73 = _tmp14*_tmp49
    _tmp74 = _tmp11*_tmp51
    _tmp75 = _tmp12*_tmp51
    _tmp76 = _tmp11*_tmp54
    _tmp77 = _tmp12*_tmp54
    _tmp78 = 2*_tmp50
    _tmp79 = _tmp59*_tmp78
    _tmp80 = _tmp11*_tmp79
    _tmp81 = _tmp12*_tmp79
    _tmp82 = 2*_tmp60
    _tmp83 = 4*_tmp23
    _tmp84 = _tmp27*_tmp83
    _tmp85 = _tmp28*_tmp83
    _tmp86 = 4*_tmp25
    _tmp87 = _tmp27*_tmp86
    _tmp88 = _tmp28*_tmp86
    _tmp89 = 4*_tmp60
    _tmp90 = y0*yf
    _tmp91 = _tmp89*_tmp90
    _tmp92 = 4*_tmp50
    _tmp93 = _tmp59*_tmp92
    _tmp94 = x0*xf
    _tmp95 = _tmp11*_tmp46 + _tmp11*_tmp49 - _tmp11*_tmp82 + _tmp12*_tmp46 + _tmp12*_tmp49 - _tmp12*_tmp82 + _tmp13*_tmp51 + _tmp13*_tmp54 + _tmp13*_tmp79 + _tmp14*_tmp51 + _tmp14*_tmp54 + _tmp14*_tmp79 - _tmp16*_tmp46 - _tmp16*_tmp49 - _tmp18*_tmp51 - _tmp18*_tmp54 + _tmp89*_tmp94 - _tmp90*_tmp93
    _tmp96 = (1/8)*_tmp68
    _tmp97 = 2*_tmp32
    _tmp98 = _tmp20*_tmp41
    _tmp99 = _tmp20*_tmp44
    _tmp100 = 2*_tmp20
    _tmp101 = _tmp24*theta_r_dot
    _tmp102 = _tmp26*theta_l_dot
    _tmp103 = 2*_tmp23
    _tmp104 = 2*_tmp28
    _tmp105 = _tmp20*_tmp25
    _tmp106 = a2*b
    _tmp107 = _tmp1*a1
    _tmp108 = _tmp4*a1
    _tmp109 = _tmp3*a2
    _tmp110 = _tmp0*a2
    _tmp111 = _tmp3*_tmp40
    _tmp112 = _tmp0*_tmp40
    _tmp113 = 2*y0
    _tmp114 = _tmp29*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp107*y0 - _tmp108*x0 - _tmp109*_tmp27 - _tmp110*_tmp34 - _tmp111*_tmp28 - _tmp112*_tmp38 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf)
    _tmp115 = _tmp29*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp61 - _tmp17*_tmp4)
    # Outputs
    _out = np.zeros(_batch + (29,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1
    _out[..., 2] = _tmp22*_tmp7 + _tmp31*(-_tmp23*theta_r_dot + _tmp24 - _tmp25*theta_l_dot + _tmp26 + _tmp27*theta_l_dot + _tmp27*theta_r_dot - _tmp28*theta_l_dot - _tmp28*theta_r_dot) + _tmp35*(L*theta_l_dot*yf + L*theta_r_dot*y0 - _tmp32*theta_l_dot - _tmp33*theta_r_dot - _tmp34*theta_l_dot - _tmp34*theta_r_dot + b*theta_l_dot*x0 + b*theta_r_dot*x0)
    _out[..., 3] = _tmp31*(-_tmp28 - _tmp37 + b*y0) + _tmp35*(-_tmp34 + _tmp38 + _tmp39) + _tmp36
    _out[..., 4] = _tmp31*(_tmp27 - _tmp28 + _tmp37) + _tmp35*(-_tmp34 - _tmp39 + b*x0) + _tmp36
    _out[..., 5] = _tmp6*(-_tmp40 + a1 + a2)
    _out[..., 6] = _tmp6*(_tmp40 + a1 - a2)
    _out[..., 7] = _tmp0*_tmp69*(L*_tmp20*_tmp41*yf + L*_tmp20*_tmp44*yf + 2*L*_tmp20*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp41*_tmp50*yf + 2*L*_tmp44*_tmp50*yf + 4*L*_tmp50*theta_l_dot*theta_r_dot*yf + 2*_tmp10*_tmp41*b*xf + 2*_tmp10*_tmp44*b*x0 - _tmp100*_tmp33*theta_l_dot*theta_r_dot + _tmp20*_tmp41*b*x0 + _tmp20*_tmp44*b*xf - _tmp32*_tmp92*theta_l_dot*theta_r_dot - _tmp32*_tmp98 - _tmp32*_tmp99 - 2*_tmp34*_tmp49 - _tmp34*_tmp98 - 2*_tmp38*_tmp46 - _tmp38*_tmp99 - _tmp51*_tmp97 - _tmp54*_tmp97) + _tmp3*_tmp69*(_tmp100*_tmp101 - _tmp100*_tmp102 - _tmp101*_tmp92 + _tmp102*_tmp92 - _tmp103*_tmp51 - _tmp103*_tmp54 - _tmp104*_tmp46 + _tmp104*_tmp49 + _tmp105*_tmp41 + _tmp105*_tmp44 - _tmp23*_tmp98 - _tmp23*_tmp99 - _tmp27*_tmp98 + _tmp27*_tmp99 + _tmp28*_tmp98 - _tmp28*_tmp99 + _tmp46*_tmp57 - _tmp49*_tmp57 + _tmp51*_tmp55 + _tmp54*_tmp55) + _tmp69*(-_tmp11*_tmp43 + _tmp11*_tmp45 - _tmp12*_tmp43 + _tmp12*_tmp45 + _tmp13*_tmp43 - _tmp13*_tmp45 + _tmp14*_tmp43 - _tmp14*_tmp45 + _tmp41*_tmp56 - _tmp41*_tmp58 - _tmp44*_tmp56 + _tmp44*_tmp58 + _tmp46*_tmp47 + _tmp46*_tmp48 - _tmp46*_tmp52 - _tmp46*_tmp53 + _tmp47*_tmp49 - _tmp47*_tmp51 - _tmp47*_tmp54 + _tmp48*_tmp49 - _tmp48*_tmp51 - _tmp48*_tmp54 - _tmp49*_tmp52 - _tmp49*_tmp53 + _tmp51*_tmp52 + _tmp51*_tmp53 + _tmp52*_tmp54 + _tmp53*_tmp54 - _tmp60*_tmp62 + _tmp60*_tmp63 + _tmp60*_tmp64 - _tmp60*_tmp65 - _tmp62*_tmp66 + _tmp63*_tmp66 + _tmp64*_tmp66 - _tmp65*_tmp66)*np.sin(_tmp67) + _tmp96*(2*_tmp10*_tmp13*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp14*theta_l_dot*theta_r_dot + 2*_tmp10*_tmp41*y0*yf + 2*_tmp10*_tmp44*y0*yf + 2*_tmp20*_tmp41*_tmp50 + 2*_tmp20*_tmp44*_tmp50 + 4*_tmp20*_tmp50*theta_l_dot*theta_r_dot + 2*_tmp41*_tmp50*x0*xf + 2*_tmp44*_tmp50*x0*xf - _tmp46*_tmp78 - _tmp49*_tmp78 + 4*_tmp50*theta_l_dot*theta_r_dot*x0*xf - _tmp60*_tmp92 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp77 - _tmp80 - _tmp81 - _tmp91 - _tmp95) + _tmp96*(_tmp13*_tmp82 + _tmp14*_tmp82 + _tmp16*_tmp51 + _tmp16*_tmp54 + _tmp18*_tmp46 + _tmp18*_tmp49 + _tmp41*_tmp84 - _tmp41*_tmp85 - _tmp41*_tmp87 + _tmp41*_tmp88 - _tmp44*_tmp84 + _tmp44*_tmp85 + _tmp44*_tmp87 - _tmp44*_tmp88 - _tmp70 - _tmp71 - _tmp72 - _tmp73 - _tmp74 - _tmp75 - _tmp76 - _tmp77 - _tmp80 - _tmp81 - _tmp91 + _tmp93*_tmp94 + _tmp95)*np.cos(_tmp67)
    _out[..., 9] = r
    _out[..., 10] = -L*_tmp106 - _tmp107*x0 + _tmp107*xf + _tmp108*y0 - _tmp108*yf + _tmp109*_tmp34 - _tmp109*_tmp38 - _tmp110*_tmp27 + _tmp110*_tmp28 - _tmp111*_tmp34 + _tmp111*_tmp38 + _tmp112*_tmp27 - _tmp112*_tmp28 + _tmp40*_tmp42
    _out[..., 11] = b
    _out[..., 12] = _tmp1*_tmp113 - _tmp1*_tmp17 - _tmp15*_tmp4 + _tmp19 + _tmp4*_tmp61
    _out[..., 17] = -_tmp106*_tmp3 - _tmp107 + _tmp3*a1*a2*b
    _out[..., 18] = -_tmp0*_tmp106 + _tmp0*_tmp40*b + _tmp108
    _out[..., 19] = _tmp114
    _out[..., 20] = -_tmp114
    _out[..., 25] = -_tmp15 + _tmp61 + _tmp8
    _out[..., 26] = _tmp113 - _tmp17 + _tmp9
    _out[..., 27] = _tmp115
    _out[..., 28] = -_tmp115
    # Total ops: 646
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
    _tmp6 = 2*_tmp5
    _tmp7 = y0*yf
    _tmp8 = 2*_tmp7
    _tmp9 = math.cos(phi)
    _tmp10 = 2*L
    _tmp11 = math.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*(y0 - yf) + _tmp10*_tmp9*(x0 - xf) + _tmp2 + _tmp3 + _tmp4 - _tmp6 - _tmp8
    _tmp13 = (1/2)*r
    _tmp14 = _tmp13/math.sqrt(_tmp12)
    _tmp15 = L*_tmp14
    _tmp16 = b*yf
    _tmp17 = L*x0
    _tmp18 = L*xf
    _tmp19 = _tmp17 - _tmp18
    _tmp20 = _tmp14/b
    _tmp21 = _tmp11*_tmp20
    _tmp22 = b*x0
    _tmp23 = b*xf
    _tmp24 = L*y0
    _tmp25 = L*yf
    _tmp26 = _tmp24 - _tmp25
    _tmp27 = _tmp20*_tmp9
    _tmp28 = b*y0
    _tmp29 = a1*a2
    _tmp30 = theta_l_dot**2
    _tmp31 = L*b
    _tmp32 = _tmp30*_tmp31
    _tmp33 = theta_r_dot**2
    _tmp34 = _tmp31*_tmp33
    _tmp35 = _tmp0*_tmp30
    _tmp36 = x0*y0
    _tmp37 = xf*yf
    _tmp38 = _tmp0*_tmp33
    _tmp39 = b**2
    _tmp40 = _tmp30*_tmp39
    _tmp41 = x0*yf
    _tmp42 = xf*y0
    _tmp43 = _tmp33*_tmp39
    _tmp44 = 2*_tmp18
    _tmp45 = _tmp22*_tmp44
    _tmp46 = 2*_tmp28
    _tmp47 = _tmp25*_tmp46
    _tmp48 = theta_l_dot*theta_r_dot
    _tmp49 = _tmp0*_tmp48
    _tmp50 = 2*_tmp49
    _tmp51 = 2*_tmp39
    _tmp52 = _tmp48*_tmp51
    _tmp53 = 2*phi
    _tmp54 = _tmp12**(-3/2)
    _tmp55 = r**2
    _tmp56 = 1/_tmp39
    _tmp57 = (1/4)*_tmp56
    _tmp58 = _tmp55*_tmp57
    _tmp59 = _tmp54*_tmp58
    _tmp60 = _tmp3*_tmp35
    _tmp61 = _tmp35*_tmp4
    _tmp62 = _tmp3*_tmp38
    _tmp63 = _tmp38*_tmp4
    _tmp64 = _tmp1*_tmp40
    _tmp65 = _tmp2*_tmp40
    _tmp66 = _tmp1*_tmp43
    _tmp67 = _tmp2*_tmp43
    _tmp68 = _tmp1*_tmp52
    _tmp69 = _tmp2*_tmp52
    _tmp70 = 4*_tmp17
    _tmp71 = _tmp28*_tmp70
    _tmp72 = _tmp16*_tmp70
    _tmp73 = 4*_tmp18
    _tmp74 = _tmp28*_tmp73
    _tmp75 = _tmp16*_tmp73
    _tmp76 = 4*_tmp49
    _tmp77 = _tmp7*_tmp76
    _tmp78 = 4*_tmp39
    _tmp79 = _tmp48*_tmp78
    _tmp80 = _tmp1*_tmp35 + _tmp1*_tmp38 - _tmp1*_tmp50 + _tmp2*_tmp35 + _tmp2*_tmp38 - _tmp2*_tmp50 + _tmp3*_tmp40 + _tmp3*_tmp43 + _tmp3*_tmp52 - _tmp35*_tmp6 - _tmp38*_tmp6 + _tmp4*_tmp40 + _tmp4*_tmp43 + _tmp4*_tmp52 - _tmp40*_tmp8 - _tmp43*_tmp8 + _tmp5*_tmp76 - _tmp7*_tmp79
    _tmp81 = (1/8)*_tmp54*_tmp55*_tmp56
    _tmp82 = 2*_tmp24
    _tmp83 = _tmp12*_tmp30
    _tmp84 = _tmp12*_tmp33
    _tmp85 = 2*_tmp12*_tmp48
    _tmp86 = 2*_tmp17
    _tmp87 = 2*_tmp16
    _tmp88 = _tmp12*_tmp18
    _tmp89 = 2*I_m
    _tmp90 = d**2*m_c
    _tmp91 = _tmp57*(I_c*_tmp55 + I_w*_tmp78 + _tmp39*_tmp55*m_c + _tmp55*_tmp78*m_w + _tmp55*_tmp89 + _tmp55*_tmp90)
    _tmp92 = _tmp58*(-I_c + _tmp39*m_c - _tmp89 - _tmp90)
    _tmp93 = r**3
    _tmp94 = _tmp57*_tmp93*d*m_c
    _Phi = [[_tmp15 + _tmp21*(-_tmp16 - _tmp19 + b*y0) + _tmp27*(_tmp22 - _tmp23 + _tmp26), _tmp15 + _tmp21*(-_tmp16 + _tmp19 + _tmp28) + _tmp27*(-_tmp23 - _tmp26 + b*x0), ], [_tmp13*(-_tmp29 + a1 + a2), _tmp13*(_tmp29 + a1 - a2), ], ]
    _drift = [_tmp11*_tmp59*(L*_tmp12*_tmp30*yf + L*_tmp12*_tmp33*yf + 2*L*_tmp12*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp30*_tmp39*yf + 2*L*_tmp33*_tmp39*yf + 4*L*_tmp39*theta_l_dot*theta_r_dot*yf + 2*_tmp0*_tmp30*b*xf + 2*_tmp0*_tmp33*b*x0 + _tmp12*_tmp30*b*x0 + _tmp12*_tmp33*b*xf - 2*_tmp22*_tmp35 - _tmp22*_tmp84 - 2*_tmp23*_tmp38 - _tmp23*_tmp83 - _tmp24*_tmp79 - _tmp24*_tmp83 - _tmp24*_tmp84 - _tmp25*_tmp85 - _tmp40*_tmp82 - _tmp43*_tmp82) + _tmp59*_tmp9*(_tmp16*_tmp83 - _tmp16*_tmp84 - _tmp17*_tmp79 - _tmp17*_tmp83 - _tmp17*_tmp84 + _tmp17*_tmp85 + _tmp18*_tmp79 - _tmp18*_tmp85 - _tmp28*_tmp83 + _tmp28*_tmp84 + _tmp30*_tmp88 + _tmp33*_tmp88 + _tmp35*_tmp46 - _tmp35*_tmp87 - _tmp38*_tmp46 + _tmp38*_tmp87 + _tmp40*_tmp44 - _tmp40*_tmp86 + _tmp43*_tmp44 - _tmp43*_tmp86) + _tmp59*(-_tmp1*_tmp32 + _tmp1*_tmp34 - _tmp2*_tmp32 + _tmp2*_tmp34 + _tmp3*_tmp32 - _tmp3*_tmp34 + _tmp30*_tmp45 - _tmp30*_tmp47 + _tmp32*_tmp4 - _tmp33*_tmp45 + _tmp33*_tmp47 - _tmp34*_tmp4 + _tmp35*_tmp36 + _tmp35*_tmp37 - _tmp35*_tmp41 - _tmp35*_tmp42 + _tmp36*_tmp38 - _tmp36*_tmp40 - _tmp36*_tmp43 - _tmp36*_tmp50 - _tmp36*_tmp52 + _tmp37*_tmp38 - _tmp37*_tmp40 - _tmp37*_tmp43 - _tmp37*_tmp50 - _tmp37*_tmp52 - _tmp38*_tmp41 - _tmp38*_tmp42 + _tmp40*_tmp41 + _tmp40*_tmp42 + _tmp41*_tmp43 + _tmp41*_tmp50 + _tmp41*_tmp52 + _tmp42*_tmp43 + _tmp42*_tmp50 + _tmp42*_tmp52)*math.sin(_tmp53) + _tmp81*(2*_tmp0*_tmp3*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp30*y0*yf + 2*_tmp0*_tmp33*y0*yf + 2*_tmp0*_tmp4*theta_l_dot*theta_r_dot + 2*_tmp12*_tmp30*_tmp39 + 2*_tmp12*_tmp33*_tmp39 + 4*_tmp12*_tmp39*theta_l_dot*theta_r_dot + 2*_tmp30*_tmp39*x0*xf + 2*_tmp33*_tmp39*x0*xf - _tmp35*_tmp51 - _tmp38*_tmp51 + 4*_tmp39*theta_l_dot*theta_r_dot*x0*xf - _tmp49*_tmp78 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp69 - _tmp77 - _tmp80) + _tmp81*(_tmp3*_tmp50 + _tmp30*_tmp71 - _tmp30*_tmp72 - _tmp30*_tmp74 + _tmp30*_tmp75 - _tmp33*_tmp71 + _tmp33*_tmp72 + _tmp33*_tmp74 - _tmp33*_tmp75 + _tmp35*_tmp8 + _tmp38*_tmp8 + _tmp4*_tmp50 + _tmp40*_tmp6 + _tmp43*_tmp6 + _tmp5*_tmp79 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp69 - _tmp77 + _tmp80)*math.cos(_tmp53), 0, ]
    _Mr = [[_tmp91, _tmp92, ], [_tmp92, _tmp91, ], ]
    _Vr = [-_tmp30*_tmp94 + (1/4)*_tmp56*_tmp93*d*m_c*theta_l_dot*theta_r_dot, -_tmp33*_tmp94 + _tmp48*_tmp94, ]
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
    # Intermediate terms (95)
    _tmp0 = L**2
    _tmp1 = x0**2
    _tmp2 = xf**2
    _tmp3 = y0**2
    _tmp4 = yf**2
    _tmp5 = x0*xf
    _tmp6 = 2*_tmp5
    _tmp7 = y0*yf
    _tmp8 = 2*_tmp7
    _tmp9 = np.cos(phi)
    _tmp10 = 2*L
    _tmp11 = np.sin(phi)
    _tmp12 = _tmp0 + _tmp1 + _tmp10*_tmp11*(y0 - yf) + _tmp10*_tmp9*(x0 - xf) + _tmp2 + _tmp3 + _tmp4 - _tmp6 - _tmp8
    _tmp13 = (1/2)*r
    _tmp14 = _tmp13/np.sqrt(_tmp12)
    _tmp15 = L*_tmp14
    _tmp16 = b*yf
    _tmp17 = L*x0
    _tmp18 = L*xf
    _tmp19 = _tmp17 - _tmp18
    _tmp20 = _tmp14/b
    _tmp21 = _tmp11*_tmp20
    _tmp22 = b*x0
    _tmp23 = b*xf
    _tmp24 = L*y0
    _tmp25 = L*yf
    _tmp26 = _tmp24 - _tmp25
    _tmp27 = _tmp20*_tmp9
    _tmp28 = b*y0
    _tmp29 = a1*a2
    _tmp30 = theta_l_dot**2
    _tmp31 = L*b
    _tmp32 = _tmp30*_tmp31
    _tmp33 = theta_r_dot**2
    _tmp34 = _tmp31*_tmp33
    _tmp35 = _tmp0*_tmp30
    _tmp36 = x0*y0
    _tmp37 = xf*yf
    _tmp38 = _tmp0*_tmp33
    _tmp39 = b**2
    _tmp40 = _tmp30*_tmp39
    _tmp41 = x0*yf
    _tmp42 = xf*y0
    _tmp43 = _tmp33*_tmp39
    _tmp44 = 2*_tmp18
    _tmp45 = _tmp22*_tmp44
    _tmp46 = 2*_tmp28
    _tmp47 = _tmp25*_tmp46
    _tmp48 = theta_l_dot*theta_r_dot
    _tmp49 = _tmp0*_tmp48
    _tmp50 = 2*_tmp49
    _tmp51 = 2*_tmp39
    _tmp52 = _tmp48*_tmp51
    _tmp53 = 2*phi
    _tmp54 = _tmp12**(-3/2)
    _tmp55 = r**2
    _tmp56 = 1/_tmp39
    _tmp57 = (1/4)*_tmp56
    _tmp58 = _tmp55*_tmp57
    _tmp59 = _tmp54*_tmp58
    _tmp60 = _tmp3*_tmp35
    _tmp61 = _tmp35*_tmp4
    _tmp62 = _tmp3*_tmp38
    _tmp63 = _tmp38*_tmp4
    _tmp64 = _tmp1*_tmp40
    _tmp65 = _tmp2*_tmp40
    _tmp66 = _tmp1*_tmp43
    _tmp67 = _tmp2*_tmp43
    _tmp68 = _tmp1*_tmp52
    _tmp69 = _tmp2*_tmp52
    _tmp70 = 4*_tmp17
    _tmp71 = _tmp28*_tmp70
    _tmp72 = _tmp16*_tmp70
    _tmp73 = 4*_tmp18
    _tmp74 = _tmp28*_tmp73
    _tmp75 = _tmp16*_tmp73
    _tmp76 = 4*_tmp49
    _tmp77 = _tmp7*_tmp76
    _tmp78 = 4*_tmp39
    _tmp79 = _tmp48*_tmp78
    _tmp80 = _tmp1*_tmp35 + _tmp1*_tmp38 - _tmp1*_tmp50 + _tmp2*_tmp35 + _tmp2*_tmp38 - _tmp2*_tmp50 + _tmp3*_tmp40 + _tmp3*_tmp43 + _tmp3*_tmp52 - _tmp35*_tmp6 - _tmp38*_tmp6 + _tmp4*_tmp40 + _tmp4*_tmp43 + _tmp4*_tmp52 - _tmp40*_tmp8 - _tmp43*_tmp8 + _tmp5*_tmp76 - _tmp7*_tmp79
    _tmp81 = (1/8)*_tmp54*_tmp55*_tmp56
    _tmp82 = 2*_tmp24
    _tmp83 = _tmp12*_tmp30
    _tmp84 = _tmp12*_tmp33
    _tmp85 = 2*_tmp12*_tmp48
    _tmp86 = 2*_tmp17
    _tmp87 = 2*_tmp16
    _tmp88 = _tmp12*_tmp18
    _tmp89 = 2*I_m
    _tmp90 = d**2*m_c
    _tmp91 = _tmp57*(I_c*_tmp55 + I_w*_tmp78 + _tmp39*_tmp55*m_c + _tmp55*_tmp78*m_w + _tmp55*_tmp89 + _tmp55*_tmp90)
    _tmp92 = _tmp58*(-I_c + _tmp39*m_c - _tmp89 - _tmp90)
    _tmp93 = r**3
    _tmp94 = _tmp57*_tmp93*d*m_c
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp15 + _tmp21*(-_tmp16 - _tmp19 + b*y0) + _tmp27*(_tmp22 - _tmp23 + _tmp26)
    _Phi[..., 0, 1] = _tmp15 + _tmp21*(-_tmp16 + _tmp19 + _tmp28) + _tmp27*(-_tmp23 - _tmp26 + b*x0)
    _Phi[..., 1, 0] = _tmp13*(-_tmp29 + a1 + a2)
    _Phi[..., 1, 1] = _tmp13*(_tmp29 + a1 - a2)
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp11*_tmp59*(L*_tmp12*_tmp30*yf + L*_tmp12*_tmp33*yf + 2*L*_tmp12*theta_l_dot*theta_r_dot*y0 + 2*L*_tmp30*_tmp39*yf + 2*L*_tmp33*_tmp39*yf + 4*L*_tmp39*theta_l_dot*theta_r_dot*yf + 2*_tmp0*_tmp30*b*xf + 2*_tmp0*_tmp33*b*x0 + _tmp12*_tmp30*b*x0 + _tmp12*_tmp33*b*xf - 2*_tmp22*_tmp35 - _tmp22*_tmp84 - 2*_tmp23*_tmp38 - _tmp23*_tmp83 - _tmp24*_tmp79 - _tmp24*_tmp83 - _tmp24*_tmp84 - _tmp25*_tmp85 - _tmp40*_tmp82 - _tmp43*_tmp82) + _tmp59*_tmp9*(_tmp16*_tmp83 - _tmp16*_tmp84 - _tmp17*_tmp79 - _tmp17*_tmp83 - _tmp17*_tmp84 + _tmp17*_tmp85 + _tmp18*_tmp79 - _tmp18*_tmp85 - _tmp28*_tmp83 + _tmp28*_tmp84 + _tmp30*_tmp88 + _tmp33*_tmp88 + _tmp35*_tmp46 - _tmp35*_tmp87 - _tmp38*_tmp46 + _tmp38*_tmp87 + _tmp40*_tmp44 - _tmp40*_tmp86 + _tmp43*_tmp44 - _tmp43*_tmp86) + _tmp59*(-_tmp1*_tmp32 + _tmp1*_tmp34 - _tmp2*_tmp32 + _tmp2*_tmp34 + _tmp3*_tmp32 - _tmp3*_tmp34 + _tmp30*_tmp45 - _tmp30*_tmp47 + _tmp32*_tmp4 - _tmp33*_tmp45 + _tmp33*_tmp47 - _tmp34*_tmp4 + _tmp35*_tmp36 + _tmp35*_tmp37 - _tmp35*_tmp41 - _tmp35*_tmp42 + _tmp36*_tmp38 - _tmp36*_tmp40 - _tmp36*_tmp43 - _tmp36*_tmp50 - _tmp36*_tmp52 + _tmp37*_tmp38 - _tmp37*_tmp40 - _tmp37*_tmp43 - _tmp37*_tmp50 - _tmp37*_tmp52 - _tmp38*_tmp41 - _tmp38*_tmp42 + _tmp40*_tmp41 + _tmp40*_tmp42 + _tmp41*_tmp43 + _tmp41*_tmp50 + _tmp41*_tmp52 + _tmp42*_tmp43 + _tmp42*_tmp50 + _tmp42*_tmp52)*np.sin(_tmp53) + _tmp81*(2*_tmp0*_tmp3*theta_l_dot*theta_r_dot + 2*_tmp0*_tmp30*y0*yf + 2*_tmp0*_tmp33*y0*yf + 2*_tmp0*_tmp4*theta_l_dot*theta_r_dot + 2*_tmp12*_tmp30*_tmp39 + 2*_tmp12*_tmp33*_tmp39 + 4*_tmp12*_tmp39*theta_l_dot*theta_r_dot + 2*_tmp30*_tmp39*x0*xf + 2*_tmp33*_tmp39*x0*xf - _tmp35*_tmp51 - _tmp38*_tmp51 + 4*_tmp39*theta_l_dot*theta_r_dot*x0*xf - _tmp49*_tmp78 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp69 - _tmp77 - _tmp80) + _tmp81*(_tmp3*_tmp50 + _tmp30*_tmp71 - _tmp30*_tmp72 - _tmp30*_tmp74 + _tmp30*_tmp75 - _tmp33*_tmp71 + _tmp33*_tmp72 + _tmp33*_tmp74 - _tmp33*_tmp75 + _tmp35*_tmp8 + _tmp38*_tmp8 + _tmp4*_tmp50 + _tmp40*_tmp6 + _tmp43*_tmp6 + _tmp5*_tmp79 - _tmp60 - _tmp61 - _tmp62 - _tmp63 - _tmp64 - _tmp65 - _tmp66 - _tmp67 - _tmp68 - _tmp69 - _tmp77 + _tmp80)*np.cos(_tmp53)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp91
    _Mr[..., 0, 1] = _tmp92
    _Mr[..., 1, 0] = _tmp92
    _Mr[..., 1, 1] = _tmp91
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp30*_tmp94 + (1/4)*_tmp56*_tmp93*d*m_c*theta_l_dot*theta_r_dot
    _Vr[..., 1] = -_tmp33*_tmp94 + _tmp48*_tmp94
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
    # Total ops: 505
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
    _tmp4 = A*L
    _tmp5 = B*b
    _tmp6 = _tmp0*_tmp3/b
    _tmp7 = A*b
    _tmp8 = B*L
    _out = [_tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C), _tmp3*a1*(theta_l_dot + theta_r_dot) + _tmp3*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp1*_tmp6*(_tmp7*theta_l_dot + _tmp7*theta_r_dot - _tmp8*theta_l_dot + _tmp8*theta_r_dot) + _tmp2*_tmp6*(_tmp4*theta_l_dot - _tmp4*theta_r_dot + _tmp5*theta_l_dot + _tmp5*theta_r_dot), ]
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
    # Intermediate terms (9)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*L
    _tmp5 = B*b
    _tmp6 = _tmp0*_tmp3/b
    _tmp7 = A*b
    _tmp8 = B*L
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out[..., 1] = _tmp3*a1*(theta_l_dot + theta_r_dot) + _tmp3*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp1*_tmp6*(_tmp7*theta_l_dot + _tmp7*theta_r_dot - _tmp8*theta_l_dot + _tmp8*theta_r_dot) + _tmp2*_tmp6*(_tmp4*theta_l_dot - _tmp4*theta_r_dot + _tmp5*theta_l_dot + _tmp5*theta_r_dot)
    # Total ops: 52
    return _out


def _line_modified_decoupling_single(_q, _eta, _c, _p):
    """line_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/(b*math.sqrt(A**2 + B**2))
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*L
    _tmp6 = _tmp3*math.sin(phi)
    _tmp7 = a1*a2
    _out = [[_tmp4*(_tmp0 + _tmp1) + _tmp6*(B*b - _tmp5), _tmp4*(_tmp0 - _tmp1) + _tmp6*(B*b + _tmp5), ], [_tmp2*(-_tmp7 + a1 + a2), _tmp2*(_tmp7 + a1 - a2), ], ]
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
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/(b*np.sqrt(A**2 + B**2))
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*L
    _tmp6 = _tmp3*np.sin(phi)
    _tmp7 = a1*a2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp4*(_tmp0 + _tmp1) + _tmp6*(B*b - _tmp5)
    _out[..., 0, 1] = _tmp4*(_tmp0 - _tmp1) + _tmp6*(B*b + _tmp5)
    _out[..., 1, 0] = _tmp2*(-_tmp7 + a1 + a2)
    _out[..., 1, 1] = _tmp2*(_tmp7 + a1 - a2)
    # Total ops: 34
    return _out


def _line_modified_drift_single(_q, _eta, _c, _p):
    """line_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_l_dot**2
    _tmp1 = A*L
    _tmp2 = theta_r_dot**2
    _tmp3 = (1/4)*r**2/(b**2*math.sqrt(A**2 + B**2))
    _tmp4 = B*L
    _out = [_tmp3*(A*_tmp0*b - A*_tmp2*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp4 - _tmp2*_tmp4)*math.sin(phi) + _tmp3*(2*A*L*theta_l_dot*theta_r_dot - B*_tmp0*b + B*_tmp2*b - _tmp0*_tmp1 - _tmp1*_tmp2)*math.cos(phi), 0, ]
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
    # Intermediate terms (5)
    _tmp0 = theta_l_dot**2
    _tmp1 = A*L
    _tmp2 = theta_r_dot**2
    _tmp3 = (1/4)*r**2/(b**2*np.sqrt(A**2 + B**2))
    _tmp4 = B*L
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp3*(A*_tmp0*b - A*_tmp2*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp4 - _tmp2*_tmp4)*np.sin(phi) + _tmp3*(2*A*L*theta_l_dot*theta_r_dot - B*_tmp0*b + B*_tmp2*b - _tmp0*_tmp1 - _tmp1*_tmp2)*np.cos(phi)
    # Total ops: 49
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
    _tmp7 = A*L
    _tmp8 = B*b
    _tmp9 = _tmp6/b
    _tmp10 = _tmp1*_tmp9
    _tmp11 = _tmp10*_tmp4
    _tmp12 = A*b
    _tmp13 = B*L
    _tmp14 = _tmp10*_tmp2
    _tmp15 = a1*a2
    _tmp16 = theta_l_dot**2
    _tmp17 = theta_r_dot**2
    _tmp18 = (1/4)*_tmp1*r**2/b**2
    _tmp19 = _tmp5*a1
    _tmp20 = _tmp8*a2
    _tmp21 = _tmp9*(-A*_tmp3*a1 + A*_tmp4*a2*b - B*_tmp19 + B*_tmp2*a1*a2*b - _tmp12*_tmp15*_tmp4 - _tmp2*_tmp20)
    _out = [_tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C), _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp11*(_tmp7*theta_l_dot - _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot) + _tmp14*(_tmp12*theta_l_dot + _tmp12*theta_r_dot - _tmp13*theta_l_dot + _tmp13*theta_r_dot), _tmp11*(B*b - _tmp7) + _tmp14*(_tmp12 + _tmp13), _tmp11*(_tmp7 + _tmp8) + _tmp14*(_tmp12 - _tmp13), _tmp6*(-_tmp15 + a1 + a2), _tmp6*(_tmp15 + a1 - a2), _tmp18*_tmp2*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp17*b - _tmp16*_tmp7 - _tmp16*_tmp8 - _tmp17*_tmp7) + _tmp18*_tmp4*(A*_tmp16*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp12*_tmp17 - _tmp13*_tmp16 - _tmp13*_tmp17), 0, r, -A*_tmp19 + A*_tmp2*a1*a2*b + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp12*_tmp2*a2 - _tmp20*_tmp4, b, _tmp0, 0, 0, 0, 0, 0, 0, _tmp21, -_tmp21, 0, 0, 0, 0, 0, 0, 0, 0, ]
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
    # Intermediate terms (22)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*L
    _tmp8 = B*b
    _tmp9 = _tmp6/b
    _tmp10 = _tmp1*_tmp9
    _tmp11 = _tmp10*_tmp4
    _tmp12 = A*b
    _tmp13 = B*L
    _tmp14 = _tmp10*_tmp2
    _tmp15 = a1*a2
    _tmp16 = theta_l_dot**2
    _tmp17 = theta_r_dot**2
    _tmp18 = (1/4)*_tmp1*r**2/b**2
    _tmp19 = _tmp5*a1
    _tmp20 = _tmp8*a2
    _tmp21 = _tmp9*(-A*_tmp3*a1 + A*_tmp4*a2*b - B*_tmp19 + B*_tmp2*a1*a2*b - _tmp12*_tmp15*_tmp4 - _tmp2*_tmp20)
    # Outputs
    _out = np.zeros(_batch + (29,))
    _out[..., 0] = _tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C)
    _out[..., 1] = _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp11*(_tmp7*theta_l_dot - _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot) + _tmp14*(_tmp12*theta_l_dot + _tmp12*theta_r_dot - _tmp13*theta_l_dot + _tmp13*theta_r_dot)
    _out[..., 3] = _tmp11*(B*b - _tmp7) + _tmp14*(_tmp12 + _tmp13)
    _out[..., 4] = _tmp11*(_tmp7 + _tmp8) + _tmp14*(_tmp12 - _tmp13)
    _out[..., 5] = _tmp6*(-_tmp15 + a1 + a2)
    _out[..., 6] = _tmp6*(_tmp15 + a1 - a2)
    _out[..., 7] = _tmp18*_tmp2*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp17*b - _tmp16*_tmp7 - _tmp16*_tmp8 - _tmp17*_tmp7) + _tmp18*_tmp4*(A*_tmp16*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp12*_tmp17 - _tmp13*_tmp16 - _tmp13*_tmp17)
    _out[..., 9] = r
    _out[..., 10] = -A*_tmp19 + A*_tmp2*a1*a2*b + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp12*_tmp2*a2 - _tmp20*_tmp4
    _out[..., 11] = b
    _out[..., 12] = _tmp0
    _out[..., 19] = _tmp21
    _out[..., 20] = -_tmp21
    # Total ops: 150
    return _out


def _line_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = 1/math.sqrt(A**2 + B**2)
    _tmp3 = _tmp2*math.cos(phi)
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4/b
    _tmp6 = _tmp3*_tmp5
    _tmp7 = A*L
    _tmp8 = _tmp2*math.sin(phi)
    _tmp9 = _tmp5*_tmp8
    _tmp10 = B*b
    _tmp11 = a1*a2
    _tmp12 = theta_l_dot**2
    _tmp13 = theta_r_dot**2
    _tmp14 = r**2
    _tmp15 = b**2
    _tmp16 = 1/_tmp15
    _tmp17 = (1/4)*_tmp16
    _tmp18 = _tmp14*_tmp17
    _tmp19 = 2*I_m
    _tmp20 = 4*_tmp15
    _tmp21 = d**2*m_c
    _tmp22 = _tmp17*(I_c*_tmp14 + I_w*_tmp20 + _tmp14*_tmp15*m_c + _tmp14*_tmp19 + _tmp14*_tmp20*m_w + _tmp14*_tmp21)
    _tmp23 = _tmp18*(-I_c + _tmp15*m_c - _tmp19 - _tmp21)
    _tmp24 = r**3
    _tmp25 = _tmp17*_tmp24*d*m_c
    _Phi = [[_tmp6*(_tmp0 + _tmp1) + _tmp9*(B*b - _tmp7), _tmp6*(_tmp0 - _tmp1) + _tmp9*(_tmp10 + _tmp7), ], [_tmp4*(-_tmp11 + a1 + a2), _tmp4*(_tmp11 + a1 - a2), ], ]
    _drift = [_tmp18*_tmp3*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp13*b - _tmp10*_tmp12 - _tmp12*_tmp7 - _tmp13*_tmp7) + _tmp18*_tmp8*(A*_tmp12*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp13 - _tmp1*_tmp12 - _tmp1*_tmp13), 0, ]
    _Mr = [[_tmp22, _tmp23, ], [_tmp23, _tmp22, ], ]
    _Vr = [-_tmp12*_tmp25 + (1/4)*_tmp16*_tmp24*d*m_c*theta_l_dot*theta_r_dot, -_tmp13*_tmp25 + _tmp25*theta_l_dot*theta_r_dot, ]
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
    # Intermediate terms (26)
    _tmp0 = A*b
    _tmp1 = B*L
    _tmp2 = 1/np.sqrt(A**2 + B**2)
    _tmp3 = _tmp2*np.cos(phi)
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4/b
    _tmp6 = _tmp3*_tmp5
    _tmp7 = A*L
    _tmp8 = _tmp2*np.sin(phi)
    _tmp9 = _tmp5*_tmp8
    _tmp10 = B*b
    _tmp11 = a1*a2
    _tmp12 = theta_l_dot**2
    _tmp13 = theta_r_dot**2
    _tmp14 = r**2
    _tmp15 = b**2
    _tmp16 = 1/_tmp15
    _tmp17 = (1/4)*_tmp16
    _tmp18 = _tmp14*_tmp17
    _tmp19 = 2*I_m
    _tmp20 = 4*_tmp15
    _tmp21 = d**2*m_c
    _tmp22 = _tmp17*(I_c*_tmp14 + I_w*_tmp20 + _tmp14*_tmp15*m_c + _tmp14*_tmp19 + _tmp14*_tmp20*m_w + _tmp14*_tmp21)
    _tmp23 = _tmp18*(-I_c + _tmp15*m_c - _tmp19 - _tmp21)
    _tmp24 = r**3
    _tmp25 = _tmp17*_tmp24*d*m_c
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp6*(_tmp0 + _tmp1) + _tmp9*(B*b - _tmp7)
    _Phi[..., 0, 1] = _tmp6*(_tmp0 - _tmp1) + _tmp9*(_tmp10 + _tmp7)
    _Phi[..., 1, 0] = _tmp4*(-_tmp11 + a1 + a2)
    _Phi[..., 1, 1] = _tmp4*(_tmp11 + a1 - a2)
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp18*_tmp3*(2*A*L*theta_l_dot*theta_r_dot + B*_tmp13*b - _tmp10*_tmp12 - _tmp12*_tmp7 - _tmp13*_tmp7) + _tmp18*_tmp8*(A*_tmp12*b + 2*B*L*theta_l_dot*theta_r_dot - _tmp0*_tmp13 - _tmp1*_tmp12 - _tmp1*_tmp13)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp22
    _Mr[..., 0, 1] = _tmp23
    _Mr[..., 1, 0] = _tmp23
    _Mr[..., 1, 1] = _tmp22
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp12*_tmp25 + (1/4)*_tmp16*_tmp24*d*m_c*theta_l_dot*theta_r_dot
    _Vr[..., 1] = -_tmp13*_tmp25 + _tmp25*theta_l_dot*theta_r_dot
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
    # Total ops: 113
    return _out
