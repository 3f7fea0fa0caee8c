# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1de92a8929a2b257a75147f1fbe5aff9008559a9df9886c8462319a8fb6a4685
# content:  sha256:32d1e3c0cf1b48182fed66f801384b29b477af2492a93bea5a2c691a3056205d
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
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "the look-ahead point, L ahead of the axle centre: outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"]},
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


def _mass_matrix_single(q, p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = m_c + 2*m_w
    _tmp1 = (1/2)*d*m_c*r/b
    _tmp2 = _tmp1*math.sin(phi)
    _tmp3 = -_tmp2
    _tmp4 = _tmp1*math.cos(phi)
    _tmp5 = -_tmp4
    _tmp6 = r**2
    _tmp7 = (1/2)*_tmp6
    _tmp8 = 1/b**2
    _tmp9 = (1/4)*_tmp6*_tmp8
    _tmp10 = I_c*_tmp9 + I_m*_tmp7*_tmp8 + _tmp7*m_w + _tmp9*d**2*m_c
    _tmp11 = I_w + _tmp10
    _tmp12 = -_tmp10
    out = [[_tmp0, 0, _tmp3, _tmp2, ], [0, _tmp0, _tmp4, _tmp5, ], [_tmp3, _tmp4, _tmp11, _tmp12, ], [_tmp2, _tmp5, _tmp12, _tmp11, ], ]
    return out


def mass_matrix(q, p):
    """Mass matrix M(q).

    Returns shape (..., 4, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _mass_matrix_single(q.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, p)
    _, _, theta_r, theta_l, = _split(q)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = m_c + 2*m_w
    _tmp1 = (1/2)*d*m_c*r/b
    _tmp2 = _tmp1*np.sin(phi)
    _tmp3 = -_tmp2
    _tmp4 = _tmp1*np.cos(phi)
    _tmp5 = -_tmp4
    _tmp6 = r**2
    _tmp7 = (1/2)*_tmp6
    _tmp8 = 1/b**2
    _tmp9 = (1/4)*_tmp6*_tmp8
    _tmp10 = I_c*_tmp9 + I_m*_tmp7*_tmp8 + _tmp7*m_w + _tmp9*d**2*m_c
    _tmp11 = I_w + _tmp10
    _tmp12 = -_tmp10
    # Outputs
    out = np.zeros(_batch + (4, 4))
    out[..., 0, 0] = _tmp0
    out[..., 0, 2] = _tmp3
    out[..., 0, 3] = _tmp2
    out[..., 1, 1] = _tmp0
    out[..., 1, 2] = _tmp4
    out[..., 1, 3] = _tmp5
    out[..., 2, 0] = _tmp3
    out[..., 2, 1] = _tmp4
    out[..., 2, 2] = _tmp11
    out[..., 2, 3] = _tmp12
    out[..., 3, 0] = _tmp2
    out[..., 3, 1] = _tmp5
    out[..., 3, 2] = _tmp12
    out[..., 3, 3] = _tmp11
    # Total ops: 30
    return out


def _bias_single(q, qd, p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    _, _, theta_r_dot, theta_l_dot, = qd
    m_c, _, _, _, _, d, b, r, _, = p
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
    out = [(1/2)*_tmp0*_tmp1*_tmp2*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp5 - _tmp5*_tmp6, (1/2)*_tmp1*_tmp2*_tmp7*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp8 - _tmp6*_tmp8, 0, 0, ]
    return out


def bias(q, qd, p):
    """Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and qd.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _bias_single(q.tolist(), qd.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, qd, p)
    _, _, theta_r, theta_l, = _split(q)
    _, _, theta_r_dot, theta_l_dot, = _split(qd)
    m_c, _, _, _, _, d, b, r, _, = _split(p)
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
    out = np.zeros(_batch + (4,))
    out[..., 0] = (1/2)*_tmp0*_tmp1*_tmp2*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp5 - _tmp5*_tmp6
    out[..., 1] = (1/2)*_tmp1*_tmp2*_tmp7*d*m_c*theta_l_dot*theta_r_dot - _tmp3*_tmp8 - _tmp6*_tmp8
    # Total ops: 35
    return out


def _input_matrix_single(q, p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    out = [[0, 0, ], [0, 0, ], [1, 0, ], [0, 1, ], ]
    return out


def input_matrix(q, p):
    """Input matrix E(q).

    Returns shape (..., 4, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _input_matrix_single(q.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (4, 2))
    out[..., 2, 0] = 1
    out[..., 3, 1] = 1
    # Total ops: 0
    return out


def _constraint_matrix_single(q, p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    _, _, _, _, _, _, b, r, _, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = -math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r
    out = [[_tmp0, _tmp1, 0, 0, ], [-_tmp1, _tmp0, _tmp2, _tmp2, ], ]
    return out


def constraint_matrix(q, p):
    """Constraint matrix A(q).

    Returns shape (..., 2, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_matrix_single(q.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, p)
    _, _, theta_r, theta_l, = _split(q)
    _, _, _, _, _, _, b, r, _, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = -np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    # Outputs
    out = np.zeros(_batch + (2, 4))
    out[..., 0, 0] = _tmp0
    out[..., 0, 1] = _tmp1
    out[..., 1, 0] = -_tmp1
    out[..., 1, 1] = _tmp0
    out[..., 1, 2] = _tmp2
    out[..., 1, 3] = _tmp2
    # Total ops: 5
    return out


def _constraint_residual_single(q, qd, p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = qd
    _, _, _, _, _, _, b, r, _, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r
    out = [-_tmp0*x0_dot + _tmp1*y0_dot, -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*theta_l_dot + _tmp2*theta_r_dot, ]
    return out


def constraint_residual(q, qd, p):
    """Constraint residual A(q) q'.

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and qd.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_residual_single(q.tolist(), qd.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, qd, p)
    _, _, theta_r, theta_l, = _split(q)
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _split(qd)
    _, _, _, _, _, _, b, r, _, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = -_tmp0*x0_dot + _tmp1*y0_dot
    out[..., 1] = -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*theta_l_dot + _tmp2*theta_r_dot
    # Total ops: 13
    return out


def _null_space_single(q, p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    _, _, _, _, _, _, b, r, _, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    out = [[_tmp1, _tmp1, ], [_tmp2, _tmp2, ], [1, 0, ], [0, 1, ], ]
    return out


def null_space(q, p):
    """Null-space basis S(q), q' = S eta.

    Returns shape (..., 4, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _null_space_single(q.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, p)
    _, _, theta_r, theta_l, = _split(q)
    _, _, _, _, _, _, b, r, _, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    # Outputs
    out = np.zeros(_batch + (4, 2))
    out[..., 0, 0] = _tmp1
    out[..., 0, 1] = _tmp1
    out[..., 1, 0] = _tmp2
    out[..., 1, 1] = _tmp2
    out[..., 2, 0] = 1
    out[..., 3, 1] = 1
    # Total ops: 5
    return out


def _reduced_mass_matrix_single(q, p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = p
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp1*_tmp3 + (1/2)*I_m*_tmp0*_tmp3 + _tmp2*_tmp3*d**2
    _tmp5 = I_w + _tmp0*m_w + _tmp2 + _tmp4
    _tmp6 = (1/4)*_tmp0*m_c - _tmp4
    out = [[_tmp5, _tmp6, ], [_tmp6, _tmp5, ], ]
    return out


def reduced_mass_matrix(q, p):
    """Reduced mass matrix S^T M S.

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_mass_matrix_single(q.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, p)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(p)
    # Intermediate terms (7)
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp1*_tmp3 + (1/2)*I_m*_tmp0*_tmp3 + _tmp2*_tmp3*d**2
    _tmp5 = I_w + _tmp0*m_w + _tmp2 + _tmp4
    _tmp6 = (1/4)*_tmp0*m_c - _tmp4
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp5
    out[..., 0, 1] = _tmp6
    out[..., 1, 0] = _tmp6
    out[..., 1, 1] = _tmp5
    # Total ops: 22
    return out


def _reduced_bias_single(q, eta, p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = eta
    m_c, _, _, _, _, d, b, r, _, = p
    _tmp0 = 1/b**2
    _tmp1 = r**3
    _tmp2 = (1/4)*_tmp0*_tmp1*d*m_c
    out = [(1/4)*_tmp0*_tmp1*d*m_c*theta_l_dot*theta_r_dot - _tmp2*theta_l_dot**2, _tmp2*theta_l_dot*theta_r_dot - _tmp2*theta_r_dot**2, ]
    return out


def reduced_bias(q, eta, p):
    """Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_bias_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    theta_r_dot, theta_l_dot, = _split(eta)
    m_c, _, _, _, _, d, b, r, _, = _split(p)
    # Intermediate terms (3)
    _tmp0 = 1/b**2
    _tmp1 = r**3
    _tmp2 = (1/4)*_tmp0*_tmp1*d*m_c
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = (1/4)*_tmp0*_tmp1*d*m_c*theta_l_dot*theta_r_dot - _tmp2*theta_l_dot**2
    out[..., 1] = _tmp2*theta_l_dot*theta_r_dot - _tmp2*theta_r_dot**2
    # Total ops: 21
    return out


def _kinetic_energy_single(q, eta, p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = p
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
    out = [-I_c*_tmp13*_tmp5 - 1/2*I_m*_tmp13*_tmp4 + _tmp0*_tmp1 + _tmp1*_tmp2 + _tmp10*_tmp12 + _tmp11*_tmp18 + _tmp11 + _tmp12*_tmp7 + _tmp14*_tmp15 + _tmp14*_tmp17 + _tmp15*_tmp16 + _tmp16*_tmp17 - _tmp18*_tmp6 + _tmp18*_tmp9 + _tmp6 + _tmp9, ]
    return out


def kinetic_energy(q, eta, p):
    """Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _kinetic_energy_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    theta_r_dot, theta_l_dot, = _split(eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(p)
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
    out = np.zeros(_batch + (1,))
    out[..., 0] = -I_c*_tmp13*_tmp5 - 1/2*I_m*_tmp13*_tmp4 + _tmp0*_tmp1 + _tmp1*_tmp2 + _tmp10*_tmp12 + _tmp11*_tmp18 + _tmp11 + _tmp12*_tmp7 + _tmp14*_tmp15 + _tmp14*_tmp17 + _tmp15*_tmp16 + _tmp16*_tmp17 - _tmp18*_tmp6 + _tmp18*_tmp9 + _tmp6 + _tmp9
    # Total ops: 53
    return out[..., 0]


def _forward_dynamics_single(q, eta, tau, p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _tmp3 = r**2
    _tmp4 = (1/4)*_tmp3
    _tmp5 = _tmp4*m_c
    _tmp6 = 1/b**2
    _tmp7 = I_c*_tmp4*_tmp6 + (1/2)*I_m*_tmp3*_tmp6 + _tmp5*_tmp6*d**2
    _tmp8 = I_w + _tmp3*m_w + _tmp5 + _tmp7
    _tmp9 = (1/4)*_tmp3*m_c - _tmp7
    _tmp10 = r**3
    _tmp11 = (1/4)*_tmp10*_tmp6*d*m_c
    qdot = [_tmp1*theta_l_dot + _tmp1*theta_r_dot, _tmp2*theta_l_dot + _tmp2*theta_r_dot, theta_r_dot, theta_l_dot, ]
    Mr = [[_tmp8, _tmp9, ], [_tmp9, _tmp8, ], ]
    Vr = [(1/4)*_tmp10*_tmp6*d*m_c*theta_l_dot*theta_r_dot - _tmp11*theta_l_dot**2, _tmp11*theta_l_dot*theta_r_dot - _tmp11*theta_r_dot**2, ]
    rhs = _sub(tau, Vr)
    _a0_0 = Mr[0][0]
    _a0_1 = Mr[0][1]
    _b0_0 = rhs[0]
    _a1_0 = Mr[1][0]
    _a1_1 = Mr[1][1]
    _b1_0 = rhs[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    etad = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    out = qdot + etad
    return out


def forward_dynamics(q, eta, tau, p):
    """[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 6).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    tau = np.asarray(tau, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and tau.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _forward_dynamics_single(q.tolist(), eta.tolist(), tau.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, tau, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (12)
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = r**2
    _tmp4 = (1/4)*_tmp3
    _tmp5 = _tmp4*m_c
    _tmp6 = 1/b**2
    _tmp7 = I_c*_tmp4*_tmp6 + (1/2)*I_m*_tmp3*_tmp6 + _tmp5*_tmp6*d**2
    _tmp8 = I_w + _tmp3*m_w + _tmp5 + _tmp7
    _tmp9 = (1/4)*_tmp3*m_c - _tmp7
    _tmp10 = r**3
    _tmp11 = (1/4)*_tmp10*_tmp6*d*m_c
    # Outputs
    qdot = np.zeros(_batch + (4,))
    qdot[..., 0] = _tmp1*theta_l_dot + _tmp1*theta_r_dot
    qdot[..., 1] = _tmp2*theta_l_dot + _tmp2*theta_r_dot
    qdot[..., 2] = theta_r_dot
    qdot[..., 3] = theta_l_dot
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp8
    Mr[..., 0, 1] = _tmp9
    Mr[..., 1, 0] = _tmp9
    Mr[..., 1, 1] = _tmp8
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp10*_tmp6*d*m_c*theta_l_dot*theta_r_dot - _tmp11*theta_l_dot**2
    Vr[..., 1] = _tmp11*theta_l_dot*theta_r_dot - _tmp11*theta_r_dot**2
    rhs = tau - Vr
    # etad = Mr^-1 rhs (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(Mr.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(rhs.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    etad = np.zeros(_batch + (2,))
    etad[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    etad[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    out = np.concatenate([qdot, etad], axis=-1)
    # Total ops: 52
    return out


def _linearizing_torque_single(q, eta, u, p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = p
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp1*_tmp3 + (1/2)*I_m*_tmp0*_tmp3 + _tmp2*_tmp3*d**2
    _tmp5 = I_w + _tmp0*m_w + _tmp2 + _tmp4
    _tmp6 = (1/4)*_tmp0*m_c - _tmp4
    _tmp7 = r**3
    _tmp8 = (1/4)*_tmp3*_tmp7*d*m_c
    Mr = [[_tmp5, _tmp6, ], [_tmp6, _tmp5, ], ]
    Vr = [(1/4)*_tmp3*_tmp7*d*m_c*theta_l_dot*theta_r_dot - _tmp8*theta_l_dot**2, _tmp8*theta_l_dot*theta_r_dot - _tmp8*theta_r_dot**2, ]
    Mu = _matvec(Mr, u)
    out = _add(Mu, Vr)
    return out


def linearizing_torque(q, eta, u, p):
    """Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    u = np.asarray(u, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and u.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _linearizing_torque_single(q.tolist(), eta.tolist(), u.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, u, p)
    theta_r_dot, theta_l_dot, = _split(eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(p)
    # Intermediate terms (9)
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp1*_tmp3 + (1/2)*I_m*_tmp0*_tmp3 + _tmp2*_tmp3*d**2
    _tmp5 = I_w + _tmp0*m_w + _tmp2 + _tmp4
    _tmp6 = (1/4)*_tmp0*m_c - _tmp4
    _tmp7 = r**3
    _tmp8 = (1/4)*_tmp3*_tmp7*d*m_c
    # Outputs
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp5
    Mr[..., 0, 1] = _tmp6
    Mr[..., 1, 0] = _tmp6
    Mr[..., 1, 1] = _tmp5
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp3*_tmp7*d*m_c*theta_l_dot*theta_r_dot - _tmp8*theta_l_dot**2
    Vr[..., 1] = _tmp8*theta_l_dot*theta_r_dot - _tmp8*theta_r_dot**2
    Mu = np.matmul(Mr, u[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 41
    return out


def _lookahead_output_single(q, eta, p):
    """lookahead_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = _tmp1*_tmp4
    out = [_tmp1 + x0, _tmp3 + y0, _tmp6*(_tmp0*theta_l_dot + _tmp0*theta_r_dot + _tmp5*theta_l_dot - _tmp5*theta_r_dot), _tmp6*(_tmp2*theta_l_dot + _tmp2*theta_r_dot - _tmp7*theta_l_dot + _tmp7*theta_r_dot), ]
    return out


def lookahead_output(q, eta, p):
    """The look-ahead point, L ahead of the axle centre: outputs and derivatives below r.

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_output_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = _tmp1*_tmp4
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = _tmp1 + x0
    out[..., 1] = _tmp3 + y0
    out[..., 2] = _tmp6*(_tmp0*theta_l_dot + _tmp0*theta_r_dot + _tmp5*theta_l_dot - _tmp5*theta_r_dot)
    out[..., 3] = _tmp6*(_tmp2*theta_l_dot + _tmp2*theta_r_dot - _tmp7*theta_l_dot + _tmp7*theta_r_dot)
    # Total ops: 26
    return out


def _lookahead_decoupling_single(q, eta, p):
    """lookahead_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = L/b
    _tmp3 = _tmp1*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp0*_tmp2
    out = [[_tmp4*(_tmp0 - _tmp3), _tmp4*(_tmp0 + _tmp3), ], [_tmp4*(_tmp1 + _tmp5), _tmp4*(_tmp1 - _tmp5), ], ]
    return out


def lookahead_decoupling(q, eta, p):
    """Decoupling matrix Phi (lookahead).

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_decoupling_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, theta_r, theta_l, = _split(q)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (6)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = L/b
    _tmp3 = _tmp1*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp0*_tmp2
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp4*(_tmp0 - _tmp3)
    out[..., 0, 1] = _tmp4*(_tmp0 + _tmp3)
    out[..., 1, 0] = _tmp4*(_tmp1 + _tmp5)
    out[..., 1, 1] = _tmp4*(_tmp1 - _tmp5)
    # Total ops: 14
    return out


def _lookahead_drift_single(q, eta, p):
    """lookahead_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = _tmp0*theta_l_dot
    _tmp2 = _tmp0*theta_r_dot
    _tmp3 = math.cos(phi)
    _tmp4 = _tmp3*theta_r_dot
    _tmp5 = 1/b
    _tmp6 = L*_tmp5
    _tmp7 = L*_tmp3*_tmp5*theta_l_dot - _tmp1 - _tmp2 - _tmp4*_tmp6
    _tmp8 = r**2
    _tmp9 = (1/4)*_tmp5*_tmp8
    _tmp10 = _tmp1*_tmp6 - _tmp2*_tmp6 + _tmp3*theta_l_dot + _tmp4
    out = [(1/4)*_tmp5*_tmp7*_tmp8*theta_r_dot - _tmp7*_tmp9*theta_l_dot, (1/4)*_tmp10*_tmp5*_tmp8*theta_r_dot - _tmp10*_tmp9*theta_l_dot, ]
    return out


def lookahead_drift(q, eta, p):
    """Drift of y^(r) = drift + Phi u (lookahead).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_drift_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (11)
    _tmp0 = np.sin(phi)
    _tmp1 = _tmp0*theta_l_dot
    _tmp2 = _tmp0*theta_r_dot
    _tmp3 = np.cos(phi)
    _tmp4 = _tmp3*theta_r_dot
    _tmp5 = 1/b
    _tmp6 = L*_tmp5
    _tmp7 = L*_tmp3*_tmp5*theta_l_dot - _tmp1 - _tmp2 - _tmp4*_tmp6
    _tmp8 = r**2
    _tmp9 = (1/4)*_tmp5*_tmp8
    _tmp10 = _tmp1*_tmp6 - _tmp2*_tmp6 + _tmp3*theta_l_dot + _tmp4
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = (1/4)*_tmp5*_tmp7*_tmp8*theta_r_dot - _tmp7*_tmp9*theta_l_dot
    out[..., 1] = (1/4)*_tmp10*_tmp5*_tmp8*theta_r_dot - _tmp10*_tmp9*theta_l_dot
    # Total ops: 37
    return out


def _lookahead_det_decoupling_single(q, eta, p):
    """lookahead_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, L, = p
    out = [-1/2*L*r**2/b, ]
    return out


def lookahead_det_decoupling(q, eta, p):
    """Det Phi (lookahead).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_decoupling_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = -1/2*L*r**2/b
    # Total ops: 5
    return out[..., 0]


def _lookahead_det_factors_single(q, eta, p):
    """lookahead_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, L, = p
    out = [L, r, b, ]
    return out


def lookahead_det_factors(q, eta, p):
    """Factors of det Phi (lookahead), ordered as the manifest's singular_set.

    Returns shape (..., 3).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_factors_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = L
    out[..., 1] = r
    out[..., 2] = b
    # Total ops: 0
    return out


def _lookahead_det_factors_D_q_single(q, eta, p):
    """lookahead_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return out


def lookahead_det_factors_D_q(q, eta, p):
    """Jacobian of the det Phi factors (lookahead) with respect to q.

    Returns shape (..., 3, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_factors_D_q_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (3, 4))
    # Total ops: 0
    return out


def _lookahead_tracking_terms_single(q, eta, p):
    """lookahead_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp0*theta_l_dot + _tmp0*theta_r_dot + _tmp5*theta_l_dot - _tmp5*theta_r_dot
    _tmp7 = (1/2)*r
    _tmp8 = _tmp1*_tmp4
    _tmp9 = _tmp2*theta_l_dot + _tmp2*theta_r_dot - _tmp8*theta_l_dot + _tmp8*theta_r_dot
    _tmp10 = -_tmp9
    _tmp11 = r**2
    _tmp12 = (1/4)*_tmp11*_tmp4
    out = [_tmp1 + x0, _tmp3 + y0, _tmp6*_tmp7, _tmp7*_tmp9, _tmp7*(_tmp0 - _tmp5), _tmp7*(_tmp0 + _tmp5), _tmp7*(_tmp2 + _tmp8), _tmp7*(_tmp2 - _tmp8), (1/4)*_tmp10*_tmp11*_tmp4*theta_r_dot - _tmp10*_tmp12*theta_l_dot, (1/4)*_tmp11*_tmp4*_tmp6*theta_r_dot - _tmp12*_tmp6*theta_l_dot, L, r, b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return out


def lookahead_tracking_terms(q, eta, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (lookahead).

    Returns shape (..., 25).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_tracking_terms_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp0*theta_l_dot + _tmp0*theta_r_dot + _tmp5*theta_l_dot - _tmp5*theta_r_dot
    _tmp7 = (1/2)*r
    _tmp8 = _tmp1*_tmp4
    _tmp9 = _tmp2*theta_l_dot + _tmp2*theta_r_dot - _tmp8*theta_l_dot + _tmp8*theta_r_dot
    _tmp10 = -_tmp9
    _tmp11 = r**2
    _tmp12 = (1/4)*_tmp11*_tmp4
    # Outputs
    out = np.zeros(_batch + (25,))
    out[..., 0] = _tmp1 + x0
    out[..., 1] = _tmp3 + y0
    out[..., 2] = _tmp6*_tmp7
    out[..., 3] = _tmp7*_tmp9
    out[..., 4] = _tmp7*(_tmp0 - _tmp5)
    out[..., 5] = _tmp7*(_tmp0 + _tmp5)
    out[..., 6] = _tmp7*(_tmp2 + _tmp8)
    out[..., 7] = _tmp7*(_tmp2 - _tmp8)
    out[..., 8] = (1/4)*_tmp10*_tmp11*_tmp4*theta_r_dot - _tmp10*_tmp12*theta_l_dot
    out[..., 9] = (1/4)*_tmp11*_tmp4*_tmp6*theta_r_dot - _tmp12*_tmp6*theta_l_dot
    out[..., 10] = L
    out[..., 11] = r
    out[..., 12] = b
    # Total ops: 52
    return out


def _lookahead_linearizing_torque_single(q, eta, v, p):
    """lookahead_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/b
    _tmp3 = L*_tmp2
    _tmp4 = _tmp1*_tmp3
    _tmp5 = (1/2)*r
    _tmp6 = _tmp0*_tmp3
    _tmp7 = _tmp1*theta_l_dot
    _tmp8 = _tmp1*theta_r_dot
    _tmp9 = _tmp0*theta_r_dot
    _tmp10 = L*_tmp0*_tmp2*theta_l_dot - _tmp3*_tmp9 - _tmp7 - _tmp8
    _tmp11 = r**2
    _tmp12 = (1/4)*_tmp11
    _tmp13 = _tmp12*_tmp2
    _tmp14 = _tmp0*theta_l_dot + _tmp3*_tmp7 - _tmp3*_tmp8 + _tmp9
    _tmp15 = _tmp12*m_c
    _tmp16 = 1/b**2
    _tmp17 = I_c*_tmp12*_tmp16 + (1/2)*I_m*_tmp11*_tmp16 + _tmp15*_tmp16*d**2
    _tmp18 = I_w + _tmp11*m_w + _tmp15 + _tmp17
    _tmp19 = (1/4)*_tmp11*m_c - _tmp17
    _tmp20 = r**3
    _tmp21 = (1/4)*_tmp16*_tmp20*d*m_c
    Phi = [[_tmp5*(_tmp0 - _tmp4), _tmp5*(_tmp0 + _tmp4), ], [_tmp5*(_tmp1 + _tmp6), _tmp5*(_tmp1 - _tmp6), ], ]
    drift = [(1/4)*_tmp10*_tmp11*_tmp2*theta_r_dot - _tmp10*_tmp13*theta_l_dot, (1/4)*_tmp11*_tmp14*_tmp2*theta_r_dot - _tmp13*_tmp14*theta_l_dot, ]
    Mr = [[_tmp18, _tmp19, ], [_tmp19, _tmp18, ], ]
    Vr = [(1/4)*_tmp16*_tmp20*d*m_c*theta_l_dot*theta_r_dot - _tmp21*theta_l_dot**2, _tmp21*theta_l_dot*theta_r_dot - _tmp21*theta_r_dot**2, ]
    e = _sub(v, drift)
    _a0_0 = Phi[0][0]
    _a0_1 = Phi[0][1]
    _b0_0 = e[0]
    _a1_0 = Phi[1][0]
    _a1_1 = Phi[1][1]
    _b1_0 = e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    Mu = _matvec(Mr, uu)
    out = _add(Mu, Vr)
    return out


def lookahead_linearizing_torque(q, eta, v, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    v = np.asarray(v, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and v.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_linearizing_torque_single(q.tolist(), eta.tolist(), v.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, v, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (22)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/b
    _tmp3 = L*_tmp2
    _tmp4 = _tmp1*_tmp3
    _tmp5 = (1/2)*r
    _tmp6 = _tmp0*_tmp3
    _tmp7 = _tmp1*theta_l_dot
    _tmp8 = _tmp1*theta_r_dot
    _tmp9 = _tmp0*theta_r_dot
    _tmp10 = L*_tmp0*_tmp2*theta_l_dot - _tmp3*_tmp9 - _tmp7 - _tmp8
    _tmp11 = r**2
    _tmp12 = (1/4)*_tmp11
    _tmp13 = _tmp12*_tmp2
    _tmp14 = _tmp0*theta_l_dot + _tmp3*_tmp7 - _tmp3*_tmp8 + _tmp9
    _tmp15 = _tmp12*m_c
    _tmp16 = 1/b**2
    _tmp17 = I_c*_tmp12*_tmp16 + (1/2)*I_m*_tmp11*_tmp16 + _tmp15*_tmp16*d**2
    _tmp18 = I_w + _tmp11*m_w + _tmp15 + _tmp17
    _tmp19 = (1/4)*_tmp11*m_c - _tmp17
    _tmp20 = r**3
    _tmp21 = (1/4)*_tmp16*_tmp20*d*m_c
    # Outputs
    Phi = np.zeros(_batch + (2, 2))
    Phi[..., 0, 0] = _tmp5*(_tmp0 - _tmp4)
    Phi[..., 0, 1] = _tmp5*(_tmp0 + _tmp4)
    Phi[..., 1, 0] = _tmp5*(_tmp1 + _tmp6)
    Phi[..., 1, 1] = _tmp5*(_tmp1 - _tmp6)
    drift = np.zeros(_batch + (2,))
    drift[..., 0] = (1/4)*_tmp10*_tmp11*_tmp2*theta_r_dot - _tmp10*_tmp13*theta_l_dot
    drift[..., 1] = (1/4)*_tmp11*_tmp14*_tmp2*theta_r_dot - _tmp13*_tmp14*theta_l_dot
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp18
    Mr[..., 0, 1] = _tmp19
    Mr[..., 1, 0] = _tmp19
    Mr[..., 1, 1] = _tmp18
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp16*_tmp20*d*m_c*theta_l_dot*theta_r_dot - _tmp21*theta_l_dot**2
    Vr[..., 1] = _tmp21*theta_l_dot*theta_r_dot - _tmp21*theta_r_dot**2
    e = v - drift
    # uu = Phi^-1 e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = np.zeros(_batch + (2,))
    uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    Mu = np.matmul(Mr, uu[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 87
    return out


def _circle_output_single(q, eta, c, p):
    """circle_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, R, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = 2*xf
    _tmp6 = 2*yf
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp2*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp11*theta_l_dot
    _tmp13 = _tmp1*_tmp12
    _tmp14 = _tmp12*_tmp3
    _tmp15 = _tmp11*theta_r_dot
    _tmp16 = _tmp1*_tmp15
    _tmp17 = _tmp15*_tmp3
    out = [-R + math.sqrt((_tmp1 + y0 - yf)**2 + (_tmp3 + x0 - xf)**2), _tmp4*(theta_l_dot + theta_r_dot), _tmp4*(L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*x0 - _tmp13*xf - _tmp14*y0 + _tmp14*yf - _tmp16*x0 + _tmp16*xf + _tmp17*y0 - _tmp17*yf + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot)/math.sqrt(L**2 - _tmp1*_tmp6 + 2*_tmp1*y0 - _tmp3*_tmp5 + 2*_tmp3*x0 - _tmp5*x0 - _tmp6*y0 + x0**2 + xf**2 + y0**2 + yf**2), ]
    return out


def circle_output(q, eta, c, p):
    """Distance to a circle and forward speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_output_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, R, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (18)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = 2*xf
    _tmp6 = 2*yf
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp2*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp11*theta_l_dot
    _tmp13 = _tmp1*_tmp12
    _tmp14 = _tmp12*_tmp3
    _tmp15 = _tmp11*theta_r_dot
    _tmp16 = _tmp1*_tmp15
    _tmp17 = _tmp15*_tmp3
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = -R + np.sqrt((_tmp1 + y0 - yf)**2 + (_tmp3 + x0 - xf)**2)
    out[..., 1] = _tmp4*(theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp4*(L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*x0 - _tmp13*xf - _tmp14*y0 + _tmp14*yf - _tmp16*x0 + _tmp16*xf + _tmp17*y0 - _tmp17*yf + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot)/np.sqrt(L**2 - _tmp1*_tmp6 + 2*_tmp1*y0 - _tmp3*_tmp5 + 2*_tmp3*x0 - _tmp5*x0 - _tmp6*y0 + x0**2 + xf**2 + y0**2 + yf**2)
    # Total ops: 92
    return out


def _circle_decoupling_single(q, eta, c, p):
    """circle_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L/b
    _tmp2 = _tmp0*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = math.cos(phi)
    _tmp5 = _tmp1*_tmp4
    _tmp6 = _tmp5*y0
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp5*yf
    _tmp9 = _tmp4*x0
    _tmp10 = _tmp0*y0
    _tmp11 = _tmp4*xf
    _tmp12 = _tmp0*yf
    _tmp13 = L + _tmp10 - _tmp11 - _tmp12 + _tmp9
    _tmp14 = 2*L
    _tmp15 = (1/2)*r
    _tmp16 = _tmp15/math.sqrt(L**2 + _tmp10*_tmp14 - _tmp11*_tmp14 - _tmp12*_tmp14 + _tmp14*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    out = [[_tmp16*(_tmp13 + _tmp3 + _tmp6 - _tmp7 - _tmp8), _tmp16*(_tmp13 - _tmp3 - _tmp6 + _tmp7 + _tmp8), ], [_tmp15, _tmp15, ], ]
    return out


def circle_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (circle).

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (17)
    _tmp0 = np.sin(phi)
    _tmp1 = L/b
    _tmp2 = _tmp0*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = np.cos(phi)
    _tmp5 = _tmp1*_tmp4
    _tmp6 = _tmp5*y0
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp5*yf
    _tmp9 = _tmp4*x0
    _tmp10 = _tmp0*y0
    _tmp11 = _tmp4*xf
    _tmp12 = _tmp0*yf
    _tmp13 = L + _tmp10 - _tmp11 - _tmp12 + _tmp9
    _tmp14 = 2*L
    _tmp15 = (1/2)*r
    _tmp16 = _tmp15/np.sqrt(L**2 + _tmp10*_tmp14 - _tmp11*_tmp14 - _tmp12*_tmp14 + _tmp14*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp16*(_tmp13 + _tmp3 + _tmp6 - _tmp7 - _tmp8)
    out[..., 0, 1] = _tmp16*(_tmp13 - _tmp3 - _tmp6 + _tmp7 + _tmp8)
    out[..., 1, 0] = _tmp15
    out[..., 1, 1] = _tmp15
    # Total ops: 55
    return out


def _circle_drift_single(q, eta, c, p):
    """circle_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = math.sin(phi)
    _tmp2 = _tmp1*theta_l_dot
    _tmp3 = math.cos(phi)
    _tmp4 = _tmp3*theta_l_dot
    _tmp5 = _tmp4*y0
    _tmp6 = _tmp1*theta_r_dot
    _tmp7 = _tmp3*theta_r_dot
    _tmp8 = _tmp7*y0
    _tmp9 = _tmp4*yf
    _tmp10 = _tmp7*yf
    _tmp11 = _tmp4*x0
    _tmp12 = L*_tmp0
    _tmp13 = L*theta_l_dot
    _tmp14 = _tmp0*_tmp1
    _tmp15 = _tmp13*_tmp14
    _tmp16 = _tmp7*xf
    _tmp17 = L*theta_r_dot
    _tmp18 = _tmp14*_tmp17
    _tmp19 = _tmp4*xf
    _tmp20 = _tmp7*x0
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = L*_tmp3
    _tmp24 = L*_tmp1
    _tmp25 = L**2 - _tmp21*_tmp23 - _tmp21*x0 - _tmp22*_tmp24 - _tmp22*y0 + 2*_tmp23*x0 + 2*_tmp24*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = (1/2)*r
    _tmp27 = _tmp26/math.sqrt(_tmp25)
    _tmp28 = _tmp26*(-_tmp10*_tmp12 + _tmp11 - _tmp12*_tmp5 + _tmp12*_tmp8 + _tmp12*_tmp9 + _tmp13 + _tmp15*x0 - _tmp15*xf - _tmp16 + _tmp17 - _tmp18*x0 + _tmp18*xf - _tmp19 + _tmp2*y0 - _tmp2*yf + _tmp20 + _tmp6*y0 - _tmp6*yf)/_tmp25**(3/2)
    _tmp29 = _tmp0*_tmp26*(_tmp27*(-_tmp10 + _tmp11*_tmp12 + _tmp12*_tmp16 - _tmp12*_tmp19 - _tmp12*_tmp20 + _tmp15*y0 - _tmp15*yf - _tmp18*y0 + _tmp18*yf - _tmp2*x0 + _tmp2*xf + _tmp5 - _tmp6*x0 + _tmp6*xf + _tmp8 - _tmp9) + _tmp28*(-_tmp23*y0 + _tmp23*yf + _tmp24*x0 - _tmp24*xf))
    _tmp30 = _tmp1*_tmp26*(_tmp27*(-_tmp12*_tmp4 + _tmp12*_tmp7 + _tmp2 + _tmp6) + _tmp28*(-_tmp24 - y0 + yf)) + _tmp26*_tmp3*(_tmp27*(_tmp15 - _tmp18 + _tmp4 + _tmp7) + _tmp28*(-_tmp23 - x0 + xf))
    out = [theta_l_dot*(-_tmp29 + _tmp30) + theta_r_dot*(_tmp29 + _tmp30), 0, ]
    return out


def circle_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (circle).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_drift_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (31)
    _tmp0 = 1/b
    _tmp1 = np.sin(phi)
    _tmp2 = _tmp1*theta_l_dot
    _tmp3 = np.cos(phi)
    _tmp4 = _tmp3*theta_l_dot
    _tmp5 = _tmp4*y0
    _tmp6 = _tmp1*theta_r_dot
    _tmp7 = _tmp3*theta_r_dot
    _tmp8 = _tmp7*y0
    _tmp9 = _tmp4*yf
    _tmp10 = _tmp7*yf
    _tmp11 = _tmp4*x0
    _tmp12 = L*_tmp0
    _tmp13 = L*theta_l_dot
    _tmp14 = _tmp0*_tmp1
    _tmp15 = _tmp13*_tmp14
    _tmp16 = _tmp7*xf
    _tmp17 = L*theta_r_dot
    _tmp18 = _tmp14*_tmp17
    _tmp19 = _tmp4*xf
    _tmp20 = _tmp7*x0
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = L*_tmp3
    _tmp24 = L*_tmp1
    _tmp25 = L**2 - _tmp21*_tmp23 - _tmp21*x0 - _tmp22*_tmp24 - _tmp22*y0 + 2*_tmp23*x0 + 2*_tmp24*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = (1/2)*r
    _tmp27 = _tmp26/np.sqrt(_tmp25)
    _tmp28 = _tmp26*(-_tmp10*_tmp12 + _tmp11 - _tmp12*_tmp5 + _tmp12*_tmp8 + _tmp12*_tmp9 + _tmp13 + _tmp15*x0 - _tmp15*xf - _tmp16 + _tmp17 - _tmp18*x0 + _tmp18*xf - _tmp19 + _tmp2*y0 - _tmp2*yf + _tmp20 + _tmp6*y0 - _tmp6*yf)/_tmp25**(3/2)
    _tmp29 = _tmp0*_tmp26*(_tmp27*(-_tmp10 + _tmp11*_tmp12 + _tmp12*_tmp16 - _tmp12*_tmp19 - _tmp12*_tmp20 + _tmp15*y0 - _tmp15*yf - _tmp18*y0 + _tmp18*yf - _tmp2*x0 + _tmp2*xf + _tmp5 - _tmp6*x0 + _tmp6*xf + _tmp8 - _tmp9) + _tmp28*(-_tmp23*y0 + _tmp23*yf + _tmp24*x0 - _tmp24*xf))
    _tmp30 = _tmp1*_tmp26*(_tmp27*(-_tmp12*_tmp4 + _tmp12*_tmp7 + _tmp2 + _tmp6) + _tmp28*(-_tmp24 - y0 + yf)) + _tmp26*_tmp3*(_tmp27*(_tmp15 - _tmp18 + _tmp4 + _tmp7) + _tmp28*(-_tmp23 - x0 + xf))
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = theta_l_dot*(-_tmp29 + _tmp30) + theta_r_dot*(_tmp29 + _tmp30)
    # Total ops: 152
    return out


def _circle_det_decoupling_single(q, eta, c, p):
    """circle_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    out = [-1/2*L*r**2*(_tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf)/(b*math.sqrt(L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2)), ]
    return out


def circle_det_decoupling(q, eta, c, p):
    """Det Phi (circle).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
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
    out = np.zeros(_batch + (1,))
    out[..., 0] = -1/2*L*r**2*(_tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf)/(b*np.sqrt(L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2))
    # Total ops: 45
    return out[..., 0]


def _circle_det_factors_single(q, eta, c, p):
    """circle_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    out = [L, r, _tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf, b, L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2, ]
    return out


def circle_det_factors(q, eta, c, p):
    """Factors of det Phi (circle), ordered as the manifest's singular_set.

    Returns shape (..., 5).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_factors_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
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
    out = np.zeros(_batch + (5,))
    out[..., 0] = L
    out[..., 1] = r
    out[..., 2] = _tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf
    out[..., 3] = b
    out[..., 4] = L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2
    # Total ops: 36
    return out


def _circle_det_factors_D_q_single(q, eta, c, p):
    """circle_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r/b
    _tmp3 = _tmp2*(_tmp0*y0 - _tmp0*yf + _tmp1*x0 - _tmp1*xf)
    _tmp4 = 2*x0
    _tmp5 = 2*L
    _tmp6 = 2*yf
    _tmp7 = _tmp2*(-L*_tmp0*_tmp4 + 2*L*_tmp0*xf - L*_tmp1*_tmp6 + 2*L*_tmp1*y0)
    out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [_tmp0, -_tmp1, _tmp3, -_tmp3, ], [0, 0, 0, 0, ], [_tmp1*_tmp5 + _tmp4 - 2*xf, _tmp0*_tmp5 - _tmp6 + 2*y0, _tmp7, -_tmp7, ], ]
    return out


def circle_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (circle) with respect to q.

    Returns shape (..., 5, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_factors_D_q_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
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
    out = np.zeros(_batch + (5, 4))
    out[..., 2, 0] = _tmp0
    out[..., 2, 1] = -_tmp1
    out[..., 2, 2] = _tmp3
    out[..., 2, 3] = -_tmp3
    out[..., 4, 0] = _tmp1*_tmp5 + _tmp4 - 2*xf
    out[..., 4, 1] = _tmp0*_tmp5 - _tmp6 + 2*y0
    out[..., 4, 2] = _tmp7
    out[..., 4, 3] = -_tmp7
    # Total ops: 40
    return out


def _circle_tracking_terms_single(q, eta, c, p):
    """circle_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, R, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = _tmp1 + y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = _tmp4 + x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp3*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp3*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp1*x0
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp4*yf
    _tmp15 = _tmp11*_tmp14
    _tmp16 = _tmp1*xf
    _tmp17 = _tmp11*_tmp16
    _tmp18 = _tmp4*y0
    _tmp19 = _tmp11*_tmp18
    _tmp20 = L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*theta_l_dot - _tmp13*theta_r_dot + _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp17*theta_l_dot + _tmp17*theta_r_dot - _tmp19*theta_l_dot + _tmp19*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = 2*x0
    _tmp24 = 2*y0
    _tmp25 = L**2 - _tmp1*_tmp22 + _tmp1*_tmp24 - _tmp21*_tmp4 - _tmp21*x0 - _tmp22*y0 + _tmp23*_tmp4 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = _tmp6/math.sqrt(_tmp25)
    _tmp27 = -_tmp10 + _tmp7 + _tmp8 - _tmp9
    _tmp28 = L + _tmp27
    _tmp29 = _tmp0*theta_l_dot
    _tmp30 = _tmp3*theta_l_dot
    _tmp31 = _tmp0*theta_r_dot
    _tmp32 = _tmp3*theta_r_dot
    _tmp33 = _tmp11*_tmp4
    _tmp34 = _tmp33*theta_l_dot
    _tmp35 = _tmp1*_tmp11
    _tmp36 = _tmp35*theta_l_dot
    _tmp37 = _tmp33*theta_r_dot
    _tmp38 = _tmp35*theta_r_dot
    _tmp39 = _tmp20*_tmp6/_tmp25**(3/2)
    _tmp40 = _tmp11*_tmp6
    _tmp41 = _tmp40*(_tmp26*(-_tmp29*x0 + _tmp29*xf + _tmp30*y0 - _tmp30*yf - _tmp31*x0 + _tmp31*xf + _tmp32*y0 - _tmp32*yf + _tmp34*x0 - _tmp34*xf + _tmp36*y0 - _tmp36*yf - _tmp37*x0 + _tmp37*xf - _tmp38*y0 + _tmp38*yf) + _tmp39*(_tmp12 + _tmp14 - _tmp16 - _tmp18))
    _tmp42 = _tmp0*_tmp6*(-_tmp2*_tmp39 + _tmp26*(_tmp29 + _tmp31 - _tmp34 + _tmp37)) + _tmp3*_tmp6*(_tmp26*(_tmp30 + _tmp32 + _tmp36 - _tmp38) - _tmp39*_tmp5)
    _tmp43 = _tmp27*_tmp40
    _tmp44 = _tmp40*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp23 - _tmp22*_tmp4)
    out = [-R + math.sqrt(_tmp2**2 + _tmp5**2), _tmp6*(theta_l_dot + theta_r_dot), _tmp20*_tmp26, _tmp26*(-_tmp13 - _tmp15 + _tmp17 + _tmp19 + _tmp28), _tmp26*(_tmp13 + _tmp15 - _tmp17 - _tmp19 + _tmp28), _tmp6, _tmp6, theta_l_dot*(-_tmp41 + _tmp42) + theta_r_dot*(_tmp41 + _tmp42), 0, L, r, _tmp0*x0 - _tmp0*xf - _tmp3*y0 + _tmp3*yf, b, _tmp25, 0, 0, 0, 0, 0, 0, 0, 0, _tmp0, -_tmp3, _tmp43, -_tmp43, 0, 0, 0, 0, -_tmp21 + _tmp23 + 2*_tmp4, 2*_tmp1 - _tmp22 + _tmp24, _tmp44, -_tmp44, ]
    return out


def circle_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle).

    Returns shape (..., 34).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_tracking_terms_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, R, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (45)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = _tmp1 + y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = _tmp4 + x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp3*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp3*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp1*x0
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp4*yf
    _tmp15 = _tmp11*_tmp14
    _tmp16 = _tmp1*xf
    _tmp17 = _tmp11*_tmp16
    _tmp18 = _tmp4*y0
    _tmp19 = _tmp11*_tmp18
    _tmp20 = L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*theta_l_dot - _tmp13*theta_r_dot + _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp17*theta_l_dot + _tmp17*theta_r_dot - _tmp19*theta_l_dot + _tmp19*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = 2*x0
    _tmp24 = 2*y0
    _tmp25 = L**2 - _tmp1*_tmp22 + _tmp1*_tmp24 - _tmp21*_tmp4 - _tmp21*x0 - _tmp22*y0 + _tmp23*_tmp4 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = _tmp6/np.sqrt(_tmp25)
    _tmp27 = -_tmp10 + _tmp7 + _tmp8 - _tmp9
    _tmp28 = L + _tmp27
    _tmp29 = _tmp0*theta_l_dot
    _tmp30 = _tmp3*theta_l_dot
    _tmp31 = _tmp0*theta_r_dot
    _tmp32 = _tmp3*theta_r_dot
    _tmp33 = _tmp11*_tmp4
    _tmp34 = _tmp33*theta_l_dot
    _tmp35 = _tmp1*_tmp11
    _tmp36 = _tmp35*theta_l_dot
    _tmp37 = _tmp33*theta_r_dot
    _tmp38 = _tmp35*theta_r_dot
    _tmp39 = _tmp20*_tmp6/_tmp25**(3/2)
    _tmp40 = _tmp11*_tmp6
    _tmp41 = _tmp40*(_tmp26*(-_tmp29*x0 + _tmp29*xf + _tmp30*y0 - _tmp30*yf - _tmp31*x0 + _tmp31*xf + _tmp32*y0 - _tmp32*yf + _tmp34*x0 - _tmp34*xf + _tmp36*y0 - _tmp36*yf - _tmp37*x0 + _tmp37*xf - _tmp38*y0 + _tmp38*yf) + _tmp39*(_tmp12 + _tmp14 - _tmp16 - _tmp18))
    _tmp42 = _tmp0*_tmp6*(-_tmp2*_tmp39 + _tmp26*(_tmp29 + _tmp31 - _tmp34 + _tmp37)) + _tmp3*_tmp6*(_tmp26*(_tmp30 + _tmp32 + _tmp36 - _tmp38) - _tmp39*_tmp5)
    _tmp43 = _tmp27*_tmp40
    _tmp44 = _tmp40*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp23 - _tmp22*_tmp4)
    # Outputs
    out = np.zeros(_batch + (34,))
    out[..., 0] = -R + np.sqrt(_tmp2**2 + _tmp5**2)
    out[..., 1] = _tmp6*(theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp20*_tmp26
    out[..., 3] = _tmp26*(-_tmp13 - _tmp15 + _tmp17 + _tmp19 + _tmp28)
    out[..., 4] = _tmp26*(_tmp13 + _tmp15 - _tmp17 - _tmp19 + _tmp28)
    out[..., 5] = _tmp6
    out[..., 6] = _tmp6
    out[..., 7] = theta_l_dot*(-_tmp41 + _tmp42) + theta_r_dot*(_tmp41 + _tmp42)
    out[..., 9] = L
    out[..., 10] = r
    out[..., 11] = _tmp0*x0 - _tmp0*xf - _tmp3*y0 + _tmp3*yf
    out[..., 12] = b
    out[..., 13] = _tmp25
    out[..., 22] = _tmp0
    out[..., 23] = -_tmp3
    out[..., 24] = _tmp43
    out[..., 25] = -_tmp43
    out[..., 30] = -_tmp21 + _tmp23 + 2*_tmp4
    out[..., 31] = 2*_tmp1 - _tmp22 + _tmp24
    out[..., 32] = _tmp44
    out[..., 33] = -_tmp44
    # Total ops: 212
    return out


def _circle_linearizing_torque_single(q, eta, v, c, p):
    """circle_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, _, = c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = math.sin(phi)
    _tmp2 = L*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = _tmp0*_tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = _tmp6*y0
    _tmp8 = _tmp0*_tmp7
    _tmp9 = _tmp2*x0
    _tmp10 = _tmp0*_tmp9
    _tmp11 = _tmp6*yf
    _tmp12 = _tmp0*_tmp11
    _tmp13 = _tmp5*x0
    _tmp14 = _tmp1*y0
    _tmp15 = _tmp5*xf
    _tmp16 = _tmp1*yf
    _tmp17 = L + _tmp13 + _tmp14 - _tmp15 - _tmp16
    _tmp18 = 2*L
    _tmp19 = L**2 + _tmp13*_tmp18 + _tmp14*_tmp18 - _tmp15*_tmp18 - _tmp16*_tmp18 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp20 = (1/2)*r
    _tmp21 = _tmp20/math.sqrt(_tmp19)
    _tmp22 = _tmp1*theta_l_dot
    _tmp23 = _tmp5*theta_l_dot
    _tmp24 = _tmp23*y0
    _tmp25 = _tmp1*theta_r_dot
    _tmp26 = _tmp5*theta_r_dot
    _tmp27 = _tmp26*y0
    _tmp28 = _tmp23*yf
    _tmp29 = _tmp26*yf
    _tmp30 = L*theta_l_dot
    _tmp31 = _tmp0*_tmp30
    _tmp32 = L*theta_r_dot
    _tmp33 = _tmp0*_tmp32
    _tmp34 = _tmp0*_tmp1
    _tmp35 = _tmp30*_tmp34
    _tmp36 = L*_tmp0
    _tmp37 = _tmp32*_tmp34
    _tmp38 = _tmp20*(_tmp13*theta_l_dot + _tmp13*theta_r_dot + _tmp14*theta_l_dot + _tmp14*theta_r_dot - _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp16*theta_l_dot - _tmp16*theta_r_dot - _tmp24*_tmp36 + _tmp27*_tmp36 + _tmp28*_tmp36 - _tmp29*_tmp36 + _tmp30 + _tmp32 + _tmp35*x0 - _tmp35*xf - _tmp37*x0 + _tmp37*xf)/_tmp19**(3/2)
    _tmp39 = _tmp0*_tmp20*(_tmp21*(_tmp13*_tmp31 - _tmp13*_tmp33 + _tmp14*_tmp31 - _tmp14*_tmp33 - _tmp15*_tmp31 + _tmp15*_tmp33 - _tmp16*_tmp31 + _tmp16*_tmp33 - _tmp22*x0 + _tmp22*xf + _tmp24 - _tmp25*x0 + _tmp25*xf + _tmp27 - _tmp28 - _tmp29) + _tmp38*(_tmp11 - _tmp3 - _tmp7 + _tmp9))
    _tmp40 = _tmp1*_tmp20*(_tmp21*(_tmp22 - _tmp23*_tmp36 + _tmp25 + _tmp26*_tmp36) + _tmp38*(-_tmp2 - y0 + yf)) + _tmp20*_tmp5*(_tmp21*(_tmp23 + _tmp26 + _tmp35 - _tmp37) + _tmp38*(-_tmp6 - x0 + xf))
    _tmp41 = r**2
    _tmp42 = (1/4)*_tmp41
    _tmp43 = _tmp42*m_c
    _tmp44 = 1/b**2
    _tmp45 = I_c*_tmp42*_tmp44 + (1/2)*I_m*_tmp41*_tmp44 + _tmp43*_tmp44*d**2
    _tmp46 = I_w + _tmp41*m_w + _tmp43 + _tmp45
    _tmp47 = (1/4)*_tmp41*m_c - _tmp45
    _tmp48 = r**3
    _tmp49 = (1/4)*_tmp44*_tmp48*d*m_c
    Phi = [[_tmp21*(-_tmp10 - _tmp12 + _tmp17 + _tmp4 + _tmp8), _tmp21*(_tmp10 + _tmp12 + _tmp17 - _tmp4 - _tmp8), ], [_tmp20, _tmp20, ], ]
    drift = [theta_l_dot*(-_tmp39 + _tmp40) + theta_r_dot*(_tmp39 + _tmp40), 0, ]
    Mr = [[_tmp46, _tmp47, ], [_tmp47, _tmp46, ], ]
    Vr = [(1/4)*_tmp44*_tmp48*d*m_c*theta_l_dot*theta_r_dot - _tmp49*theta_l_dot**2, _tmp49*theta_l_dot*theta_r_dot - _tmp49*theta_r_dot**2, ]
    e = _sub(v, drift)
    _a0_0 = Phi[0][0]
    _a0_1 = Phi[0][1]
    _b0_0 = e[0]
    _a1_0 = Phi[1][0]
    _a1_1 = Phi[1][1]
    _b1_0 = e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    Mu = _matvec(Mr, uu)
    out = _add(Mu, Vr)
    return out


def circle_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    v = np.asarray(v, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and v.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_linearizing_torque_single(q.tolist(), eta.tolist(), v.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, v, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, _, = _split(c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (50)
    _tmp0 = 1/b
    _tmp1 = np.sin(phi)
    _tmp2 = L*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = _tmp0*_tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = _tmp6*y0
    _tmp8 = _tmp0*_tmp7
    _tmp9 = _tmp2*x0
    _tmp10 = _tmp0*_tmp9
    _tmp11 = _tmp6*yf
    _tmp12 = _tmp0*_tmp11
    _tmp13 = _tmp5*x0
    _tmp14 = _tmp1*y0
    _tmp15 = _tmp5*xf
    _tmp16 = _tmp1*yf
    _tmp17 = L + _tmp13 + _tmp14 - _tmp15 - _tmp16
    _tmp18 = 2*L
    _tmp19 = L**2 + _tmp13*_tmp18 + _tmp14*_tmp18 - _tmp15*_tmp18 - _tmp16*_tmp18 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp20 = (1/2)*r
    _tmp21 = _tmp20/np.sqrt(_tmp19)
    _tmp22 = _tmp1*theta_l_dot
    _tmp23 = _tmp5*theta_l_dot
    _tmp24 = _tmp23*y0
    _tmp25 = _tmp1*theta_r_dot
    _tmp26 = _tmp5*theta_r_dot
    _tmp27 = _tmp26*y0
    _tmp28 = _tmp23*yf
    _tmp29 = _tmp26*yf
    _tmp30 = L*theta_l_dot
    _tmp31 = _tmp0*_tmp30
    _tmp32 = L*theta_r_dot
    _tmp33 = _tmp0*_tmp32
    _tmp34 = _tmp0*_tmp1
    _tmp35 = _tmp30*_tmp34
    _tmp36 = L*_tmp0
    _tmp37 = _tmp32*_tmp34
    _tmp38 = _tmp20*(_tmp13*theta_l_dot + _tmp13*theta_r_dot + _tmp14*theta_l_dot + _tmp14*theta_r_dot - _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp16*theta_l_dot - _tmp16*theta_r_dot - _tmp24*_tmp36 + _tmp27*_tmp36 + _tmp28*_tmp36 - _tmp29*_tmp36 + _tmp30 + _tmp32 + _tmp35*x0 - _tmp35*xf - _tmp37*x0 + _tmp37*xf)/_tmp19**(3/2)
    _tmp39 = _tmp0*_tmp20*(_tmp21*(_tmp13*_tmp31 - _tmp13*_tmp33 + _tmp14*_tmp31 - _tmp14*_tmp33 - _tmp15*_tmp31 + _tmp15*_tmp33 - _tmp16*_tmp31 + _tmp16*_tmp33 - _tmp22*x0 + _tmp22*xf + _tmp24 - _tmp25*x0 + _tmp25*xf + _tmp27 - _tmp28 - _tmp29) + _tmp38*(_tmp11 - _tmp3 - _tmp7 + _tmp9))
    _tmp40 = _tmp1*_tmp20*(_tmp21*(_tmp22 - _tmp23*_tmp36 + _tmp25 + _tmp26*_tmp36) + _tmp38*(-_tmp2 - y0 + yf)) + _tmp20*_tmp5*(_tmp21*(_tmp23 + _tmp26 + _tmp35 - _tmp37) + _tmp38*(-_tmp6 - x0 + xf))
    _tmp41 = r**2
    _tmp42 = (1/4)*_tmp41
    _tmp43 = _tmp42*m_c
    _tmp44 = 1/b**2
    _tmp45 = I_c*_tmp42*_tmp44 + (1/2)*I_m*_tmp41*_tmp44 + _tmp43*_tmp44*d**2
    _tmp46 = I_w + _tmp41*m_w + _tmp43 + _tmp45
    _tmp47 = (1/4)*_tmp41*m_c - _tmp45
    _tmp48 = r**3
    _tmp49 = (1/4)*_tmp44*_tmp48*d*m_c
    # Outputs
    Phi = np.zeros(_batch + (2, 2))
    Phi[..., 0, 0] = _tmp21*(-_tmp10 - _tmp12 + _tmp17 + _tmp4 + _tmp8)
    Phi[..., 0, 1] = _tmp21*(_tmp10 + _tmp12 + _tmp17 - _tmp4 - _tmp8)
    Phi[..., 1, 0] = _tmp20
    Phi[..., 1, 1] = _tmp20
    drift = np.zeros(_batch + (2,))
    drift[..., 0] = theta_l_dot*(-_tmp39 + _tmp40) + theta_r_dot*(_tmp39 + _tmp40)
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp46
    Mr[..., 0, 1] = _tmp47
    Mr[..., 1, 0] = _tmp47
    Mr[..., 1, 1] = _tmp46
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp44*_tmp48*d*m_c*theta_l_dot*theta_r_dot - _tmp49*theta_l_dot**2
    Vr[..., 1] = _tmp49*theta_l_dot*theta_r_dot - _tmp49*theta_r_dot**2
    e = v - drift
    # uu = Phi^-1 e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = np.zeros(_batch + (2,))
    uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    Mu = np.matmul(Mr, uu[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 216
    return out


def _line_output_single(q, eta, c, p):
    """line_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, C, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = L*_tmp3
    _tmp5 = (1/2)*r
    _tmp6 = A*_tmp1
    _tmp7 = B*_tmp3
    _tmp8 = 1/b
    _tmp9 = _tmp8*theta_l_dot
    _tmp10 = A*_tmp4
    _tmp11 = _tmp8*theta_r_dot
    _tmp12 = B*_tmp2
    out = [_tmp0*(A*(_tmp2 + x0) + B*(_tmp4 + y0) + C), _tmp5*(theta_l_dot + theta_r_dot), _tmp0*_tmp5*(-_tmp10*_tmp11 + _tmp10*_tmp9 + _tmp11*_tmp12 - _tmp12*_tmp9 + _tmp6*theta_l_dot + _tmp6*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot), ]
    return out


def line_output(q, eta, c, p):
    """Distance to a straight line and forward speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_output_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, C, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = L*_tmp3
    _tmp5 = (1/2)*r
    _tmp6 = A*_tmp1
    _tmp7 = B*_tmp3
    _tmp8 = 1/b
    _tmp9 = _tmp8*theta_l_dot
    _tmp10 = A*_tmp4
    _tmp11 = _tmp8*theta_r_dot
    _tmp12 = B*_tmp2
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = _tmp0*(A*(_tmp2 + x0) + B*(_tmp4 + y0) + C)
    out[..., 1] = _tmp5*(theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp0*_tmp5*(-_tmp10*_tmp11 + _tmp10*_tmp9 + _tmp11*_tmp12 - _tmp12*_tmp9 + _tmp6*theta_l_dot + _tmp6*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot)
    # Total ops: 44
    return out


def _line_decoupling_single(q, eta, c, p):
    """line_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L/b
    _tmp2 = B*_tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = A*_tmp1*_tmp3
    _tmp5 = A*_tmp0 + B*_tmp3
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6/math.sqrt(A**2 + B**2)
    out = [[_tmp7*(_tmp2 - _tmp4 + _tmp5), _tmp7*(-_tmp2 + _tmp4 + _tmp5), ], [_tmp6, _tmp6, ], ]
    return out


def line_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (line).

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = L/b
    _tmp2 = B*_tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = A*_tmp1*_tmp3
    _tmp5 = A*_tmp0 + B*_tmp3
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6/np.sqrt(A**2 + B**2)
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp7*(_tmp2 - _tmp4 + _tmp5)
    out[..., 0, 1] = _tmp7*(-_tmp2 + _tmp4 + _tmp5)
    out[..., 1, 0] = _tmp6
    out[..., 1, 1] = _tmp6
    # Total ops: 23
    return out


def _line_drift_single(q, eta, c, p):
    """line_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = r**2
    _tmp2 = 1/math.sqrt(A**2 + B**2)
    _tmp3 = math.cos(phi)
    _tmp4 = B*_tmp3
    _tmp5 = math.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = L*_tmp0
    _tmp8 = _tmp7*theta_l_dot
    _tmp9 = A*_tmp3
    _tmp10 = B*_tmp5
    _tmp11 = _tmp7*theta_r_dot
    _tmp12 = -_tmp10*_tmp11 + _tmp10*_tmp8 - _tmp11*_tmp9 + _tmp4*theta_l_dot + _tmp4*theta_r_dot - _tmp6*theta_l_dot - _tmp6*theta_r_dot + _tmp8*_tmp9
    out = [-1/4*_tmp0*_tmp1*_tmp12*_tmp2*theta_l_dot + (1/4)*_tmp0*_tmp1*_tmp12*_tmp2*theta_r_dot, 0, ]
    return out


def line_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (line).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_drift_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = 1/b
    _tmp1 = r**2
    _tmp2 = 1/np.sqrt(A**2 + B**2)
    _tmp3 = np.cos(phi)
    _tmp4 = B*_tmp3
    _tmp5 = np.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = L*_tmp0
    _tmp8 = _tmp7*theta_l_dot
    _tmp9 = A*_tmp3
    _tmp10 = B*_tmp5
    _tmp11 = _tmp7*theta_r_dot
    _tmp12 = -_tmp10*_tmp11 + _tmp10*_tmp8 - _tmp11*_tmp9 + _tmp4*theta_l_dot + _tmp4*theta_r_dot - _tmp6*theta_l_dot - _tmp6*theta_r_dot + _tmp8*_tmp9
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = -1/4*_tmp0*_tmp1*_tmp12*_tmp2*theta_l_dot + (1/4)*_tmp0*_tmp1*_tmp12*_tmp2*theta_r_dot
    # Total ops: 43
    return out


def _line_det_decoupling_single(q, eta, c, p):
    """line_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    out = [-1/2*L*r**2*(A*math.sin(phi) - B*math.cos(phi))/(b*math.sqrt(A**2 + B**2)), ]
    return out


def line_det_decoupling(q, eta, c, p):
    """Det Phi (line).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = -1/2*L*r**2*(A*np.sin(phi) - B*np.cos(phi))/(b*np.sqrt(A**2 + B**2))
    # Total ops: 17
    return out[..., 0]


def _line_det_factors_single(q, eta, c, p):
    """line_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    out = [L, r, A*math.sin(phi) - B*math.cos(phi), b, A**2 + B**2, ]
    return out


def line_det_factors(q, eta, c, p):
    """Factors of det Phi (line), ordered as the manifest's singular_set.

    Returns shape (..., 5).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_factors_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (5,))
    out[..., 0] = L
    out[..., 1] = r
    out[..., 2] = A*np.sin(phi) - B*np.cos(phi)
    out[..., 3] = b
    out[..., 4] = A**2 + B**2
    # Total ops: 8
    return out


def _line_det_factors_D_q_single(q, eta, c, p):
    """line_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, = c
    _, _, _, _, _, _, b, r, _, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r*(A*math.cos(phi) + B*math.sin(phi))/b
    out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, _tmp0, -_tmp0, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return out


def line_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (line) with respect to q.

    Returns shape (..., 5, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_factors_D_q_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, = _split(c)
    _, _, _, _, _, _, b, r, _, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (1)
    _tmp0 = (1/2)*r*(A*np.cos(phi) + B*np.sin(phi))/b
    # Outputs
    out = np.zeros(_batch + (5, 4))
    out[..., 2, 2] = _tmp0
    out[..., 2, 3] = -_tmp0
    # Total ops: 9
    return out


def _line_tracking_terms_single(q, eta, c, p):
    """line_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, C, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A**2 + B**2
    _tmp1 = 1/math.sqrt(_tmp0)
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*_tmp2
    _tmp8 = B*_tmp4
    _tmp9 = 1/b
    _tmp10 = _tmp5*_tmp9
    _tmp11 = A*_tmp10
    _tmp12 = _tmp3*_tmp9
    _tmp13 = B*_tmp12
    _tmp14 = _tmp1*_tmp6
    _tmp15 = _tmp7 + _tmp8
    _tmp16 = r**2
    _tmp17 = B*_tmp2
    _tmp18 = A*_tmp4
    _tmp19 = A*_tmp12
    _tmp20 = B*_tmp10
    _tmp21 = _tmp17*theta_l_dot + _tmp17*theta_r_dot - _tmp18*theta_l_dot - _tmp18*theta_r_dot + _tmp19*theta_l_dot - _tmp19*theta_r_dot + _tmp20*theta_l_dot - _tmp20*theta_r_dot
    _tmp22 = _tmp15*_tmp6*_tmp9
    out = [_tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C), _tmp6*(theta_l_dot + theta_r_dot), _tmp14*(_tmp11*theta_l_dot - _tmp11*theta_r_dot - _tmp13*theta_l_dot + _tmp13*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot), _tmp14*(-_tmp11 + _tmp13 + _tmp15), _tmp14*(_tmp11 - _tmp13 + _tmp15), _tmp6, _tmp6, -1/4*_tmp1*_tmp16*_tmp21*_tmp9*theta_l_dot + (1/4)*_tmp1*_tmp16*_tmp21*_tmp9*theta_r_dot, 0, L, r, -_tmp17 + _tmp18, b, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp22, -_tmp22, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return out


def line_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line).

    Returns shape (..., 34).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_tracking_terms_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, C, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (23)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*_tmp2
    _tmp8 = B*_tmp4
    _tmp9 = 1/b
    _tmp10 = _tmp5*_tmp9
    _tmp11 = A*_tmp10
    _tmp12 = _tmp3*_tmp9
    _tmp13 = B*_tmp12
    _tmp14 = _tmp1*_tmp6
    _tmp15 = _tmp7 + _tmp8
    _tmp16 = r**2
    _tmp17 = B*_tmp2
    _tmp18 = A*_tmp4
    _tmp19 = A*_tmp12
    _tmp20 = B*_tmp10
    _tmp21 = _tmp17*theta_l_dot + _tmp17*theta_r_dot - _tmp18*theta_l_dot - _tmp18*theta_r_dot + _tmp19*theta_l_dot - _tmp19*theta_r_dot + _tmp20*theta_l_dot - _tmp20*theta_r_dot
    _tmp22 = _tmp15*_tmp6*_tmp9
    # Outputs
    out = np.zeros(_batch + (34,))
    out[..., 0] = _tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C)
    out[..., 1] = _tmp6*(theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp14*(_tmp11*theta_l_dot - _tmp11*theta_r_dot - _tmp13*theta_l_dot + _tmp13*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot)
    out[..., 3] = _tmp14*(-_tmp11 + _tmp13 + _tmp15)
    out[..., 4] = _tmp14*(_tmp11 - _tmp13 + _tmp15)
    out[..., 5] = _tmp6
    out[..., 6] = _tmp6
    out[..., 7] = -1/4*_tmp1*_tmp16*_tmp21*_tmp9*theta_l_dot + (1/4)*_tmp1*_tmp16*_tmp21*_tmp9*theta_r_dot
    out[..., 9] = L
    out[..., 10] = r
    out[..., 11] = -_tmp17 + _tmp18
    out[..., 12] = b
    out[..., 13] = _tmp0
    out[..., 24] = _tmp22
    out[..., 25] = -_tmp22
    # Total ops: 86
    return out


def _line_linearizing_torque_single(q, eta, v, c, p):
    """line_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, _, = c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = B*_tmp0
    _tmp2 = 1/b
    _tmp3 = L*_tmp2
    _tmp4 = _tmp1*_tmp3
    _tmp5 = math.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp0
    _tmp9 = B*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = 1/math.sqrt(A**2 + B**2)
    _tmp12 = (1/2)*r
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp3*theta_l_dot
    _tmp15 = _tmp3*theta_r_dot
    _tmp16 = _tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp14*_tmp8 + _tmp14*_tmp9 - _tmp15*_tmp8 - _tmp15*_tmp9 - _tmp6*theta_l_dot - _tmp6*theta_r_dot
    _tmp17 = r**2
    _tmp18 = (1/4)*_tmp17
    _tmp19 = _tmp18*m_c
    _tmp20 = 1/b**2
    _tmp21 = I_c*_tmp18*_tmp20 + (1/2)*I_m*_tmp17*_tmp20 + _tmp19*_tmp20*d**2
    _tmp22 = I_w + _tmp17*m_w + _tmp19 + _tmp21
    _tmp23 = (1/4)*_tmp17*m_c - _tmp21
    _tmp24 = r**3
    _tmp25 = (1/4)*_tmp20*_tmp24*d*m_c
    Phi = [[_tmp13*(_tmp10 + _tmp4 - _tmp7), _tmp13*(_tmp10 - _tmp4 + _tmp7), ], [_tmp12, _tmp12, ], ]
    drift = [(1/4)*_tmp11*_tmp16*_tmp17*_tmp2*theta_r_dot - _tmp11*_tmp16*_tmp18*_tmp2*theta_l_dot, 0, ]
    Mr = [[_tmp22, _tmp23, ], [_tmp23, _tmp22, ], ]
    Vr = [(1/4)*_tmp20*_tmp24*d*m_c*theta_l_dot*theta_r_dot - _tmp25*theta_l_dot**2, _tmp25*theta_l_dot*theta_r_dot - _tmp25*theta_r_dot**2, ]
    e = _sub(v, drift)
    _a0_0 = Phi[0][0]
    _a0_1 = Phi[0][1]
    _b0_0 = e[0]
    _a1_0 = Phi[1][0]
    _a1_1 = Phi[1][1]
    _b1_0 = e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    Mu = _matvec(Mr, uu)
    out = _add(Mu, Vr)
    return out


def line_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    v = np.asarray(v, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and v.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_linearizing_torque_single(q.tolist(), eta.tolist(), v.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, v, c, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, _, = _split(c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (26)
    _tmp0 = np.cos(phi)
    _tmp1 = B*_tmp0
    _tmp2 = 1/b
    _tmp3 = L*_tmp2
    _tmp4 = _tmp1*_tmp3
    _tmp5 = np.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp0
    _tmp9 = B*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = 1/np.sqrt(A**2 + B**2)
    _tmp12 = (1/2)*r
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp3*theta_l_dot
    _tmp15 = _tmp3*theta_r_dot
    _tmp16 = _tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp14*_tmp8 + _tmp14*_tmp9 - _tmp15*_tmp8 - _tmp15*_tmp9 - _tmp6*theta_l_dot - _tmp6*theta_r_dot
    _tmp17 = r**2
    _tmp18 = (1/4)*_tmp17
    _tmp19 = _tmp18*m_c
    _tmp20 = 1/b**2
    _tmp21 = I_c*_tmp18*_tmp20 + (1/2)*I_m*_tmp17*_tmp20 + _tmp19*_tmp20*d**2
    _tmp22 = I_w + _tmp17*m_w + _tmp19 + _tmp21
    _tmp23 = (1/4)*_tmp17*m_c - _tmp21
    _tmp24 = r**3
    _tmp25 = (1/4)*_tmp20*_tmp24*d*m_c
    # Outputs
    Phi = np.zeros(_batch + (2, 2))
    Phi[..., 0, 0] = _tmp13*(_tmp10 + _tmp4 - _tmp7)
    Phi[..., 0, 1] = _tmp13*(_tmp10 - _tmp4 + _tmp7)
    Phi[..., 1, 0] = _tmp12
    Phi[..., 1, 1] = _tmp12
    drift = np.zeros(_batch + (2,))
    drift[..., 0] = (1/4)*_tmp11*_tmp16*_tmp17*_tmp2*theta_r_dot - _tmp11*_tmp16*_tmp18*_tmp2*theta_l_dot
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp22
    Mr[..., 0, 1] = _tmp23
    Mr[..., 1, 0] = _tmp23
    Mr[..., 1, 1] = _tmp22
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp20*_tmp24*d*m_c*theta_l_dot*theta_r_dot - _tmp25*theta_l_dot**2
    Vr[..., 1] = _tmp25*theta_l_dot*theta_r_dot - _tmp25*theta_r_dot**2
    e = v - drift
    # uu = Phi^-1 e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = np.zeros(_batch + (2,))
    uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    Mu = np.matmul(Mr, uu[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 93
    return out


def _circle_modified_output_single(q, eta, c, p):
    """circle_modified_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, R, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = 2*xf
    _tmp6 = 2*yf
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp2*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp11*theta_l_dot
    _tmp13 = _tmp1*_tmp12
    _tmp14 = _tmp12*_tmp3
    _tmp15 = _tmp11*theta_r_dot
    _tmp16 = _tmp1*_tmp15
    _tmp17 = _tmp15*_tmp3
    out = [-R + math.sqrt((_tmp1 + y0 - yf)**2 + (_tmp3 + x0 - xf)**2), _tmp4*a1*(theta_l_dot + theta_r_dot) + _tmp4*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp4*(L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*x0 - _tmp13*xf - _tmp14*y0 + _tmp14*yf - _tmp16*x0 + _tmp16*xf + _tmp17*y0 - _tmp17*yf + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot)/math.sqrt(L**2 - _tmp1*_tmp6 + 2*_tmp1*y0 - _tmp3*_tmp5 + 2*_tmp3*x0 - _tmp5*x0 - _tmp6*y0 + x0**2 + xf**2 + y0**2 + yf**2), ]
    return out


def circle_modified_output(q, eta, c, p):
    """Distance to a circle and modified speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_output_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, R, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (18)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = 2*xf
    _tmp6 = 2*yf
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp2*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp11*theta_l_dot
    _tmp13 = _tmp1*_tmp12
    _tmp14 = _tmp12*_tmp3
    _tmp15 = _tmp11*theta_r_dot
    _tmp16 = _tmp1*_tmp15
    _tmp17 = _tmp15*_tmp3
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = -R + np.sqrt((_tmp1 + y0 - yf)**2 + (_tmp3 + x0 - xf)**2)
    out[..., 1] = _tmp4*a1*(theta_l_dot + theta_r_dot) + _tmp4*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp4*(L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*x0 - _tmp13*xf - _tmp14*y0 + _tmp14*yf - _tmp16*x0 + _tmp16*xf + _tmp17*y0 - _tmp17*yf + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot)/np.sqrt(L**2 - _tmp1*_tmp6 + 2*_tmp1*y0 - _tmp3*_tmp5 + 2*_tmp3*x0 - _tmp5*x0 - _tmp6*y0 + x0**2 + xf**2 + y0**2 + yf**2)
    # Total ops: 99
    return out


def _circle_modified_decoupling_single(q, eta, c, p):
    """circle_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L/b
    _tmp2 = _tmp0*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = math.cos(phi)
    _tmp5 = _tmp1*_tmp4
    _tmp6 = _tmp5*y0
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp5*yf
    _tmp9 = _tmp4*x0
    _tmp10 = _tmp0*y0
    _tmp11 = _tmp4*xf
    _tmp12 = _tmp0*yf
    _tmp13 = L + _tmp10 - _tmp11 - _tmp12 + _tmp9
    _tmp14 = 2*L
    _tmp15 = (1/2)*r
    _tmp16 = _tmp15/math.sqrt(L**2 + _tmp10*_tmp14 - _tmp11*_tmp14 - _tmp12*_tmp14 + _tmp14*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp17 = a1*a2
    out = [[_tmp16*(_tmp13 + _tmp3 + _tmp6 - _tmp7 - _tmp8), _tmp16*(_tmp13 - _tmp3 - _tmp6 + _tmp7 + _tmp8), ], [_tmp15*(-_tmp17 + a1 + a2), _tmp15*(_tmp17 + a1 - a2), ], ]
    return out


def circle_modified_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (circle_modified).

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (18)
    _tmp0 = np.sin(phi)
    _tmp1 = L/b
    _tmp2 = _tmp0*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = np.cos(phi)
    _tmp5 = _tmp1*_tmp4
    _tmp6 = _tmp5*y0
    _tmp7 = _tmp2*x0
    _tmp8 = _tmp5*yf
    _tmp9 = _tmp4*x0
    _tmp10 = _tmp0*y0
    _tmp11 = _tmp4*xf
    _tmp12 = _tmp0*yf
    _tmp13 = L + _tmp10 - _tmp11 - _tmp12 + _tmp9
    _tmp14 = 2*L
    _tmp15 = (1/2)*r
    _tmp16 = _tmp15/np.sqrt(L**2 + _tmp10*_tmp14 - _tmp11*_tmp14 - _tmp12*_tmp14 + _tmp14*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp17 = a1*a2
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp16*(_tmp13 + _tmp3 + _tmp6 - _tmp7 - _tmp8)
    out[..., 0, 1] = _tmp16*(_tmp13 - _tmp3 - _tmp6 + _tmp7 + _tmp8)
    out[..., 1, 0] = _tmp15*(-_tmp17 + a1 + a2)
    out[..., 1, 1] = _tmp15*(_tmp17 + a1 - a2)
    # Total ops: 62
    return out


def _circle_modified_drift_single(q, eta, c, p):
    """circle_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, _, _, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = math.sin(phi)
    _tmp2 = _tmp1*theta_l_dot
    _tmp3 = math.cos(phi)
    _tmp4 = _tmp3*theta_l_dot
    _tmp5 = _tmp4*y0
    _tmp6 = _tmp1*theta_r_dot
    _tmp7 = _tmp3*theta_r_dot
    _tmp8 = _tmp7*y0
    _tmp9 = _tmp4*yf
    _tmp10 = _tmp7*yf
    _tmp11 = _tmp4*x0
    _tmp12 = L*_tmp0
    _tmp13 = L*theta_l_dot
    _tmp14 = _tmp0*_tmp1
    _tmp15 = _tmp13*_tmp14
    _tmp16 = _tmp7*xf
    _tmp17 = L*theta_r_dot
    _tmp18 = _tmp14*_tmp17
    _tmp19 = _tmp4*xf
    _tmp20 = _tmp7*x0
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = L*_tmp3
    _tmp24 = L*_tmp1
    _tmp25 = L**2 - _tmp21*_tmp23 - _tmp21*x0 - _tmp22*_tmp24 - _tmp22*y0 + 2*_tmp23*x0 + 2*_tmp24*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = (1/2)*r
    _tmp27 = _tmp26/math.sqrt(_tmp25)
    _tmp28 = _tmp26*(-_tmp10*_tmp12 + _tmp11 - _tmp12*_tmp5 + _tmp12*_tmp8 + _tmp12*_tmp9 + _tmp13 + _tmp15*x0 - _tmp15*xf - _tmp16 + _tmp17 - _tmp18*x0 + _tmp18*xf - _tmp19 + _tmp2*y0 - _tmp2*yf + _tmp20 + _tmp6*y0 - _tmp6*yf)/_tmp25**(3/2)
    _tmp29 = _tmp0*_tmp26*(_tmp27*(-_tmp10 + _tmp11*_tmp12 + _tmp12*_tmp16 - _tmp12*_tmp19 - _tmp12*_tmp20 + _tmp15*y0 - _tmp15*yf - _tmp18*y0 + _tmp18*yf - _tmp2*x0 + _tmp2*xf + _tmp5 - _tmp6*x0 + _tmp6*xf + _tmp8 - _tmp9) + _tmp28*(-_tmp23*y0 + _tmp23*yf + _tmp24*x0 - _tmp24*xf))
    _tmp30 = _tmp1*_tmp26*(_tmp27*(-_tmp12*_tmp4 + _tmp12*_tmp7 + _tmp2 + _tmp6) + _tmp28*(-_tmp24 - y0 + yf)) + _tmp26*_tmp3*(_tmp27*(_tmp15 - _tmp18 + _tmp4 + _tmp7) + _tmp28*(-_tmp23 - x0 + xf))
    out = [theta_l_dot*(-_tmp29 + _tmp30) + theta_r_dot*(_tmp29 + _tmp30), 0, ]
    return out


def circle_modified_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (circle_modified).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_drift_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, _, _, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (31)
    _tmp0 = 1/b
    _tmp1 = np.sin(phi)
    _tmp2 = _tmp1*theta_l_dot
    _tmp3 = np.cos(phi)
    _tmp4 = _tmp3*theta_l_dot
    _tmp5 = _tmp4*y0
    _tmp6 = _tmp1*theta_r_dot
    _tmp7 = _tmp3*theta_r_dot
    _tmp8 = _tmp7*y0
    _tmp9 = _tmp4*yf
    _tmp10 = _tmp7*yf
    _tmp11 = _tmp4*x0
    _tmp12 = L*_tmp0
    _tmp13 = L*theta_l_dot
    _tmp14 = _tmp0*_tmp1
    _tmp15 = _tmp13*_tmp14
    _tmp16 = _tmp7*xf
    _tmp17 = L*theta_r_dot
    _tmp18 = _tmp14*_tmp17
    _tmp19 = _tmp4*xf
    _tmp20 = _tmp7*x0
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = L*_tmp3
    _tmp24 = L*_tmp1
    _tmp25 = L**2 - _tmp21*_tmp23 - _tmp21*x0 - _tmp22*_tmp24 - _tmp22*y0 + 2*_tmp23*x0 + 2*_tmp24*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = (1/2)*r
    _tmp27 = _tmp26/np.sqrt(_tmp25)
    _tmp28 = _tmp26*(-_tmp10*_tmp12 + _tmp11 - _tmp12*_tmp5 + _tmp12*_tmp8 + _tmp12*_tmp9 + _tmp13 + _tmp15*x0 - _tmp15*xf - _tmp16 + _tmp17 - _tmp18*x0 + _tmp18*xf - _tmp19 + _tmp2*y0 - _tmp2*yf + _tmp20 + _tmp6*y0 - _tmp6*yf)/_tmp25**(3/2)
    _tmp29 = _tmp0*_tmp26*(_tmp27*(-_tmp10 + _tmp11*_tmp12 + _tmp12*_tmp16 - _tmp12*_tmp19 - _tmp12*_tmp20 + _tmp15*y0 - _tmp15*yf - _tmp18*y0 + _tmp18*yf - _tmp2*x0 + _tmp2*xf + _tmp5 - _tmp6*x0 + _tmp6*xf + _tmp8 - _tmp9) + _tmp28*(-_tmp23*y0 + _tmp23*yf + _tmp24*x0 - _tmp24*xf))
    _tmp30 = _tmp1*_tmp26*(_tmp27*(-_tmp12*_tmp4 + _tmp12*_tmp7 + _tmp2 + _tmp6) + _tmp28*(-_tmp24 - y0 + yf)) + _tmp26*_tmp3*(_tmp27*(_tmp15 - _tmp18 + _tmp4 + _tmp7) + _tmp28*(-_tmp23 - x0 + xf))
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = theta_l_dot*(-_tmp29 + _tmp30) + theta_r_dot*(_tmp29 + _tmp30)
    # Total ops: 152
    return out


def _circle_modified_det_decoupling_single(q, eta, c, p):
    """circle_modified_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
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
    out = [(1/2)*r**2*(-_tmp11*a1 + _tmp11 - _tmp13*a1 + _tmp13 + _tmp14*a1 - _tmp14 + _tmp15*a1 - _tmp15 + _tmp7*a1 - _tmp7 - _tmp8*x0 + _tmp8*xf + _tmp9*y0 - _tmp9*yf)/(b*math.sqrt(L**2 - _tmp0*_tmp3 - _tmp0*x0 - _tmp1*_tmp5 - _tmp1*y0 + 2*_tmp3*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2)), ]
    return out


def circle_modified_det_decoupling(q, eta, c, p):
    """Det Phi (circle_modified).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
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
    out = np.zeros(_batch + (1,))
    out[..., 0] = (1/2)*r**2*(-_tmp11*a1 + _tmp11 - _tmp13*a1 + _tmp13 + _tmp14*a1 - _tmp14 + _tmp15*a1 - _tmp15 + _tmp7*a1 - _tmp7 - _tmp8*x0 + _tmp8*xf + _tmp9*y0 - _tmp9*yf)/(b*np.sqrt(L**2 - _tmp0*_tmp3 - _tmp0*x0 - _tmp1*_tmp5 - _tmp1*y0 + 2*_tmp3*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2))
    # Total ops: 68
    return out[..., 0]


def _circle_modified_det_factors_single(q, eta, c, p):
    """circle_modified_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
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
    out = [r, _tmp1*a1 - _tmp1 - _tmp10*a1 + _tmp10 + _tmp11*a1 - _tmp11 + _tmp12*a1 - _tmp12 - _tmp4*x0 + _tmp4*xf + _tmp6*y0 - _tmp6*yf - _tmp8*a1 + _tmp8, b, L**2 - _tmp13*_tmp15 - _tmp13*x0 - _tmp14*_tmp16 - _tmp14*y0 + 2*_tmp15*x0 + 2*_tmp16*y0 + x0**2 + xf**2 + y0**2 + yf**2, ]
    return out


def circle_modified_det_factors(q, eta, c, p):
    """Factors of det Phi (circle_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_factors_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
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
    out = np.zeros(_batch + (4,))
    out[..., 0] = r
    out[..., 1] = _tmp1*a1 - _tmp1 - _tmp10*a1 + _tmp10 + _tmp11*a1 - _tmp11 + _tmp12*a1 - _tmp12 - _tmp4*x0 + _tmp4*xf + _tmp6*y0 - _tmp6*yf - _tmp8*a1 + _tmp8
    out[..., 2] = b
    out[..., 3] = L**2 - _tmp13*_tmp15 - _tmp13*x0 - _tmp14*_tmp16 - _tmp14*y0 + 2*_tmp15*x0 + 2*_tmp16*y0 + x0**2 + xf**2 + y0**2 + yf**2
    # Total ops: 62
    return out


def _circle_modified_det_factors_D_q_single(q, eta, c, p):
    """circle_modified_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    xf, yf, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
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
    out = [[0, 0, 0, 0, ], [-_tmp2 + _tmp3*a1*a2*b - _tmp5, _tmp6 - _tmp7 + _tmp8, _tmp10, -_tmp10, ], [0, 0, 0, 0, ], [_tmp11 + _tmp12*_tmp3 - 2*xf, _tmp0*_tmp12 - _tmp13 + 2*y0, _tmp14, -_tmp14, ], ]
    return out


def circle_modified_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (circle_modified) with respect to q.

    Returns shape (..., 4, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_factors_D_q_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    xf, yf, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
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
    out = np.zeros(_batch + (4, 4))
    out[..., 1, 0] = -_tmp2 + _tmp3*a1*a2*b - _tmp5
    out[..., 1, 1] = _tmp6 - _tmp7 + _tmp8
    out[..., 1, 2] = _tmp10
    out[..., 1, 3] = -_tmp10
    out[..., 3, 0] = _tmp11 + _tmp12*_tmp3 - 2*xf
    out[..., 3, 1] = _tmp0*_tmp12 - _tmp13 + 2*y0
    out[..., 3, 2] = _tmp14
    out[..., 3, 3] = -_tmp14
    # Total ops: 84
    return out


def _circle_modified_tracking_terms_single(q, eta, c, p):
    """circle_modified_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, R, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = _tmp1 + y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = _tmp4 + x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp3*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp3*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp1*x0
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp4*yf
    _tmp15 = _tmp11*_tmp14
    _tmp16 = _tmp1*xf
    _tmp17 = _tmp11*_tmp16
    _tmp18 = _tmp4*y0
    _tmp19 = _tmp11*_tmp18
    _tmp20 = L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*theta_l_dot - _tmp13*theta_r_dot + _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp17*theta_l_dot + _tmp17*theta_r_dot - _tmp19*theta_l_dot + _tmp19*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = 2*x0
    _tmp24 = 2*y0
    _tmp25 = L**2 - _tmp1*_tmp22 + _tmp1*_tmp24 - _tmp21*_tmp4 - _tmp21*x0 - _tmp22*y0 + _tmp23*_tmp4 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = _tmp6/math.sqrt(_tmp25)
    _tmp27 = L - _tmp10 + _tmp7 + _tmp8 - _tmp9
    _tmp28 = a1*a2
    _tmp29 = _tmp0*theta_l_dot
    _tmp30 = _tmp3*theta_l_dot
    _tmp31 = _tmp0*theta_r_dot
    _tmp32 = _tmp3*theta_r_dot
    _tmp33 = _tmp11*_tmp4
    _tmp34 = _tmp33*theta_l_dot
    _tmp35 = _tmp1*_tmp11
    _tmp36 = _tmp35*theta_l_dot
    _tmp37 = _tmp33*theta_r_dot
    _tmp38 = _tmp35*theta_r_dot
    _tmp39 = _tmp20*_tmp6/_tmp25**(3/2)
    _tmp40 = _tmp11*_tmp6
    _tmp41 = _tmp40*(_tmp26*(-_tmp29*x0 + _tmp29*xf + _tmp30*y0 - _tmp30*yf - _tmp31*x0 + _tmp31*xf + _tmp32*y0 - _tmp32*yf + _tmp34*x0 - _tmp34*xf + _tmp36*y0 - _tmp36*yf - _tmp37*x0 + _tmp37*xf - _tmp38*y0 + _tmp38*yf) + _tmp39*(_tmp12 + _tmp14 - _tmp16 - _tmp18))
    _tmp42 = _tmp0*_tmp6*(-_tmp2*_tmp39 + _tmp26*(_tmp29 + _tmp31 - _tmp34 + _tmp37)) + _tmp3*_tmp6*(_tmp26*(_tmp30 + _tmp32 + _tmp36 - _tmp38) - _tmp39*_tmp5)
    _tmp43 = a2*b
    _tmp44 = _tmp28*b
    _tmp45 = _tmp1*a1
    _tmp46 = _tmp3*_tmp43
    _tmp47 = _tmp4*a1
    _tmp48 = _tmp0*_tmp43
    _tmp49 = _tmp0*_tmp44
    _tmp50 = _tmp40*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp3*_tmp44*yf + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf - _tmp45*y0 - _tmp46*y0 - _tmp47*x0 - _tmp48*xf - _tmp49*x0)
    _tmp51 = _tmp40*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp23 - _tmp22*_tmp4)
    out = [-R + math.sqrt(_tmp2**2 + _tmp5**2), _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp20*_tmp26, _tmp26*(-_tmp13 - _tmp15 + _tmp17 + _tmp19 + _tmp27), _tmp26*(_tmp13 + _tmp15 - _tmp17 - _tmp19 + _tmp27), _tmp6*(-_tmp28 + a1 + a2), _tmp6*(_tmp28 + a1 - a2), theta_l_dot*(-_tmp41 + _tmp42) + theta_r_dot*(_tmp41 + _tmp42), 0, r, -L*_tmp43 + L*_tmp44 + _tmp10*_tmp43 - _tmp10*_tmp44 - _tmp12*a1 - _tmp14*a1 + _tmp16*a1 + _tmp18*a1 - _tmp43*_tmp7 - _tmp43*_tmp8 + _tmp43*_tmp9 + _tmp44*_tmp7 + _tmp44*_tmp8 - _tmp44*_tmp9, b, _tmp25, 0, 0, 0, 0, _tmp3*a1*a2*b - _tmp45 - _tmp46, _tmp47 - _tmp48 + _tmp49, _tmp50, -_tmp50, 0, 0, 0, 0, -_tmp21 + _tmp23 + 2*_tmp4, 2*_tmp1 - _tmp22 + _tmp24, _tmp51, -_tmp51, ]
    return out


def circle_modified_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (circle_modified).

    Returns shape (..., 29).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_tracking_terms_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, R, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (52)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = _tmp1 + y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = _tmp4 + x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp3*x0
    _tmp8 = _tmp0*y0
    _tmp9 = _tmp3*xf
    _tmp10 = _tmp0*yf
    _tmp11 = 1/b
    _tmp12 = _tmp1*x0
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp4*yf
    _tmp15 = _tmp11*_tmp14
    _tmp16 = _tmp1*xf
    _tmp17 = _tmp11*_tmp16
    _tmp18 = _tmp4*y0
    _tmp19 = _tmp11*_tmp18
    _tmp20 = L*theta_l_dot + L*theta_r_dot - _tmp10*theta_l_dot - _tmp10*theta_r_dot + _tmp13*theta_l_dot - _tmp13*theta_r_dot + _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp17*theta_l_dot + _tmp17*theta_r_dot - _tmp19*theta_l_dot + _tmp19*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot - _tmp9*theta_l_dot - _tmp9*theta_r_dot
    _tmp21 = 2*xf
    _tmp22 = 2*yf
    _tmp23 = 2*x0
    _tmp24 = 2*y0
    _tmp25 = L**2 - _tmp1*_tmp22 + _tmp1*_tmp24 - _tmp21*_tmp4 - _tmp21*x0 - _tmp22*y0 + _tmp23*_tmp4 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp26 = _tmp6/np.sqrt(_tmp25)
    _tmp27 = L - _tmp10 + _tmp7 + _tmp8 - _tmp9
    _tmp28 = a1*a2
    _tmp29 = _tmp0*theta_l_dot
    _tmp30 = _tmp3*theta_l_dot
    _tmp31 = _tmp0*theta_r_dot
    _tmp32 = _tmp3*theta_r_dot
    _tmp33 = _tmp11*_tmp4
    _tmp34 = _tmp33*theta_l_dot
    _tmp35 = _tmp1*_tmp11
    _tmp36 = _tmp35*theta_l_dot
    _tmp37 = _tmp33*theta_r_dot
    _tmp38 = _tmp35*theta_r_dot
    _tmp39 = _tmp20*_tmp6/_tmp25**(3/2)
    _tmp40 = _tmp11*_tmp6
    _tmp41 = _tmp40*(_tmp26*(-_tmp29*x0 + _tmp29*xf + _tmp30*y0 - _tmp30*yf - _tmp31*x0 + _tmp31*xf + _tmp32*y0 - _tmp32*yf + _tmp34*x0 - _tmp34*xf + _tmp36*y0 - _tmp36*yf - _tmp37*x0 + _tmp37*xf - _tmp38*y0 + _tmp38*yf) + _tmp39*(_tmp12 + _tmp14 - _tmp16 - _tmp18))
    _tmp42 = _tmp0*_tmp6*(-_tmp2*_tmp39 + _tmp26*(_tmp29 + _tmp31 - _tmp34 + _tmp37)) + _tmp3*_tmp6*(_tmp26*(_tmp30 + _tmp32 + _tmp36 - _tmp38) - _tmp39*_tmp5)
    _tmp43 = a2*b
    _tmp44 = _tmp28*b
    _tmp45 = _tmp1*a1
    _tmp46 = _tmp3*_tmp43
    _tmp47 = _tmp4*a1
    _tmp48 = _tmp0*_tmp43
    _tmp49 = _tmp0*_tmp44
    _tmp50 = _tmp40*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp3*_tmp44*yf + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf - _tmp45*y0 - _tmp46*y0 - _tmp47*x0 - _tmp48*xf - _tmp49*x0)
    _tmp51 = _tmp40*(2*L*_tmp0*xf + 2*L*_tmp3*y0 - _tmp1*_tmp23 - _tmp22*_tmp4)
    # Outputs
    out = np.zeros(_batch + (29,))
    out[..., 0] = -R + np.sqrt(_tmp2**2 + _tmp5**2)
    out[..., 1] = _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp20*_tmp26
    out[..., 3] = _tmp26*(-_tmp13 - _tmp15 + _tmp17 + _tmp19 + _tmp27)
    out[..., 4] = _tmp26*(_tmp13 + _tmp15 - _tmp17 - _tmp19 + _tmp27)
    out[..., 5] = _tmp6*(-_tmp28 + a1 + a2)
    out[..., 6] = _tmp6*(_tmp28 + a1 - a2)
    out[..., 7] = theta_l_dot*(-_tmp41 + _tmp42) + theta_r_dot*(_tmp41 + _tmp42)
    out[..., 9] = r
    out[..., 10] = -L*_tmp43 + L*_tmp44 + _tmp10*_tmp43 - _tmp10*_tmp44 - _tmp12*a1 - _tmp14*a1 + _tmp16*a1 + _tmp18*a1 - _tmp43*_tmp7 - _tmp43*_tmp8 + _tmp43*_tmp9 + _tmp44*_tmp7 + _tmp44*_tmp8 - _tmp44*_tmp9
    out[..., 11] = b
    out[..., 12] = _tmp25
    out[..., 17] = _tmp3*a1*a2*b - _tmp45 - _tmp46
    out[..., 18] = _tmp47 - _tmp48 + _tmp49
    out[..., 19] = _tmp50
    out[..., 20] = -_tmp50
    out[..., 25] = -_tmp21 + _tmp23 + 2*_tmp4
    out[..., 26] = 2*_tmp1 - _tmp22 + _tmp24
    out[..., 27] = _tmp51
    out[..., 28] = -_tmp51
    # Total ops: 297
    return out


def _circle_modified_linearizing_torque_single(q, eta, v, c, p):
    """circle_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    xf, yf, _, a1, a2, = c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = math.sin(phi)
    _tmp2 = L*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = _tmp0*_tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = _tmp6*y0
    _tmp8 = _tmp0*_tmp7
    _tmp9 = _tmp2*x0
    _tmp10 = _tmp0*_tmp9
    _tmp11 = _tmp6*yf
    _tmp12 = _tmp0*_tmp11
    _tmp13 = _tmp5*x0
    _tmp14 = _tmp1*y0
    _tmp15 = _tmp5*xf
    _tmp16 = _tmp1*yf
    _tmp17 = L + _tmp13 + _tmp14 - _tmp15 - _tmp16
    _tmp18 = 2*L
    _tmp19 = L**2 + _tmp13*_tmp18 + _tmp14*_tmp18 - _tmp15*_tmp18 - _tmp16*_tmp18 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp20 = (1/2)*r
    _tmp21 = _tmp20/math.sqrt(_tmp19)
    _tmp22 = a1*a2
    _tmp23 = _tmp1*theta_l_dot
    _tmp24 = _tmp5*theta_l_dot
    _tmp25 = _tmp24*y0
    _tmp26 = _tmp1*theta_r_dot
    _tmp27 = _tmp5*theta_r_dot
    _tmp28 = _tmp27*y0
    _tmp29 = _tmp24*yf
    _tmp30 = _tmp27*yf
    _tmp31 = L*theta_l_dot
    _tmp32 = _tmp0*_tmp31
    _tmp33 = L*theta_r_dot
    _tmp34 = _tmp0*_tmp33
    _tmp35 = _tmp0*_tmp1
    _tmp36 = _tmp31*_tmp35
    _tmp37 = L*_tmp0
    _tmp38 = _tmp33*_tmp35
    _tmp39 = _tmp20*(_tmp13*theta_l_dot + _tmp13*theta_r_dot + _tmp14*theta_l_dot + _tmp14*theta_r_dot - _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp16*theta_l_dot - _tmp16*theta_r_dot - _tmp25*_tmp37 + _tmp28*_tmp37 + _tmp29*_tmp37 - _tmp30*_tmp37 + _tmp31 + _tmp33 + _tmp36*x0 - _tmp36*xf - _tmp38*x0 + _tmp38*xf)/_tmp19**(3/2)
    _tmp40 = _tmp0*_tmp20*(_tmp21*(_tmp13*_tmp32 - _tmp13*_tmp34 + _tmp14*_tmp32 - _tmp14*_tmp34 - _tmp15*_tmp32 + _tmp15*_tmp34 - _tmp16*_tmp32 + _tmp16*_tmp34 - _tmp23*x0 + _tmp23*xf + _tmp25 - _tmp26*x0 + _tmp26*xf + _tmp28 - _tmp29 - _tmp30) + _tmp39*(_tmp11 - _tmp3 - _tmp7 + _tmp9))
    _tmp41 = _tmp1*_tmp20*(_tmp21*(_tmp23 - _tmp24*_tmp37 + _tmp26 + _tmp27*_tmp37) + _tmp39*(-_tmp2 - y0 + yf)) + _tmp20*_tmp5*(_tmp21*(_tmp24 + _tmp27 + _tmp36 - _tmp38) + _tmp39*(-_tmp6 - x0 + xf))
    _tmp42 = r**2
    _tmp43 = (1/4)*_tmp42
    _tmp44 = _tmp43*m_c
    _tmp45 = 1/b**2
    _tmp46 = I_c*_tmp43*_tmp45 + (1/2)*I_m*_tmp42*_tmp45 + _tmp44*_tmp45*d**2
    _tmp47 = I_w + _tmp42*m_w + _tmp44 + _tmp46
    _tmp48 = (1/4)*_tmp42*m_c - _tmp46
    _tmp49 = r**3
    _tmp50 = (1/4)*_tmp45*_tmp49*d*m_c
    Phi = [[_tmp21*(-_tmp10 - _tmp12 + _tmp17 + _tmp4 + _tmp8), _tmp21*(_tmp10 + _tmp12 + _tmp17 - _tmp4 - _tmp8), ], [_tmp20*(-_tmp22 + a1 + a2), _tmp20*(_tmp22 + a1 - a2), ], ]
    drift = [theta_l_dot*(-_tmp40 + _tmp41) + theta_r_dot*(_tmp40 + _tmp41), 0, ]
    Mr = [[_tmp47, _tmp48, ], [_tmp48, _tmp47, ], ]
    Vr = [(1/4)*_tmp45*_tmp49*d*m_c*theta_l_dot*theta_r_dot - _tmp50*theta_l_dot**2, _tmp50*theta_l_dot*theta_r_dot - _tmp50*theta_r_dot**2, ]
    e = _sub(v, drift)
    _a0_0 = Phi[0][0]
    _a0_1 = Phi[0][1]
    _b0_0 = e[0]
    _a1_0 = Phi[1][0]
    _a1_1 = Phi[1][1]
    _b1_0 = e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    Mu = _matvec(Mr, uu)
    out = _add(Mu, Vr)
    return out


def circle_modified_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    v = np.asarray(v, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and v.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_linearizing_torque_single(q.tolist(), eta.tolist(), v.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, v, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    xf, yf, _, a1, a2, = _split(c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (51)
    _tmp0 = 1/b
    _tmp1 = np.sin(phi)
    _tmp2 = L*_tmp1
    _tmp3 = _tmp2*xf
    _tmp4 = _tmp0*_tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = _tmp6*y0
    _tmp8 = _tmp0*_tmp7
    _tmp9 = _tmp2*x0
    _tmp10 = _tmp0*_tmp9
    _tmp11 = _tmp6*yf
    _tmp12 = _tmp0*_tmp11
    _tmp13 = _tmp5*x0
    _tmp14 = _tmp1*y0
    _tmp15 = _tmp5*xf
    _tmp16 = _tmp1*yf
    _tmp17 = L + _tmp13 + _tmp14 - _tmp15 - _tmp16
    _tmp18 = 2*L
    _tmp19 = L**2 + _tmp13*_tmp18 + _tmp14*_tmp18 - _tmp15*_tmp18 - _tmp16*_tmp18 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp20 = (1/2)*r
    _tmp21 = _tmp20/np.sqrt(_tmp19)
    _tmp22 = a1*a2
    _tmp23 = _tmp1*theta_l_dot
    _tmp24 = _tmp5*theta_l_dot
    _tmp25 = _tmp24*y0
    _tmp26 = _tmp1*theta_r_dot
    _tmp27 = _tmp5*theta_r_dot
    _tmp28 = _tmp27*y0
    _tmp29 = _tmp24*yf
    _tmp30 = _tmp27*yf
    _tmp31 = L*theta_l_dot
    _tmp32 = _tmp0*_tmp31
    _tmp33 = L*theta_r_dot
    _tmp34 = _tmp0*_tmp33
    _tmp35 = _tmp0*_tmp1
    _tmp36 = _tmp31*_tmp35
    _tmp37 = L*_tmp0
    _tmp38 = _tmp33*_tmp35
    _tmp39 = _tmp20*(_tmp13*theta_l_dot + _tmp13*theta_r_dot + _tmp14*theta_l_dot + _tmp14*theta_r_dot - _tmp15*theta_l_dot - _tmp15*theta_r_dot - _tmp16*theta_l_dot - _tmp16*theta_r_dot - _tmp25*_tmp37 + _tmp28*_tmp37 + _tmp29*_tmp37 - _tmp30*_tmp37 + _tmp31 + _tmp33 + _tmp36*x0 - _tmp36*xf - _tmp38*x0 + _tmp38*xf)/_tmp19**(3/2)
    _tmp40 = _tmp0*_tmp20*(_tmp21*(_tmp13*_tmp32 - _tmp13*_tmp34 + _tmp14*_tmp32 - _tmp14*_tmp34 - _tmp15*_tmp32 + _tmp15*_tmp34 - _tmp16*_tmp32 + _tmp16*_tmp34 - _tmp23*x0 + _tmp23*xf + _tmp25 - _tmp26*x0 + _tmp26*xf + _tmp28 - _tmp29 - _tmp30) + _tmp39*(_tmp11 - _tmp3 - _tmp7 + _tmp9))
    _tmp41 = _tmp1*_tmp20*(_tmp21*(_tmp23 - _tmp24*_tmp37 + _tmp26 + _tmp27*_tmp37) + _tmp39*(-_tmp2 - y0 + yf)) + _tmp20*_tmp5*(_tmp21*(_tmp24 + _tmp27 + _tmp36 - _tmp38) + _tmp39*(-_tmp6 - x0 + xf))
    _tmp42 = r**2
    _tmp43 = (1/4)*_tmp42
    _tmp44 = _tmp43*m_c
    _tmp45 = 1/b**2
    _tmp46 = I_c*_tmp43*_tmp45 + (1/2)*I_m*_tmp42*_tmp45 + _tmp44*_tmp45*d**2
    _tmp47 = I_w + _tmp42*m_w + _tmp44 + _tmp46
    _tmp48 = (1/4)*_tmp42*m_c - _tmp46
    _tmp49 = r**3
    _tmp50 = (1/4)*_tmp45*_tmp49*d*m_c
    # Outputs
    Phi = np.zeros(_batch + (2, 2))
    Phi[..., 0, 0] = _tmp21*(-_tmp10 - _tmp12 + _tmp17 + _tmp4 + _tmp8)
    Phi[..., 0, 1] = _tmp21*(_tmp10 + _tmp12 + _tmp17 - _tmp4 - _tmp8)
    Phi[..., 1, 0] = _tmp20*(-_tmp22 + a1 + a2)
    Phi[..., 1, 1] = _tmp20*(_tmp22 + a1 - a2)
    drift = np.zeros(_batch + (2,))
    drift[..., 0] = theta_l_dot*(-_tmp40 + _tmp41) + theta_r_dot*(_tmp40 + _tmp41)
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp47
    Mr[..., 0, 1] = _tmp48
    Mr[..., 1, 0] = _tmp48
    Mr[..., 1, 1] = _tmp47
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp45*_tmp49*d*m_c*theta_l_dot*theta_r_dot - _tmp50*theta_l_dot**2
    Vr[..., 1] = _tmp50*theta_l_dot*theta_r_dot - _tmp50*theta_r_dot**2
    e = v - drift
    # uu = Phi^-1 e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = np.zeros(_batch + (2,))
    uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    Mu = np.matmul(Mr, uu[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 223
    return out


def _line_modified_output_single(q, eta, c, p):
    """line_modified_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, C, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = L*_tmp3
    _tmp5 = (1/2)*r
    _tmp6 = A*_tmp1
    _tmp7 = B*_tmp3
    _tmp8 = 1/b
    _tmp9 = _tmp8*theta_l_dot
    _tmp10 = A*_tmp4
    _tmp11 = _tmp8*theta_r_dot
    _tmp12 = B*_tmp2
    out = [_tmp0*(A*(_tmp2 + x0) + B*(_tmp4 + y0) + C), _tmp5*a1*(theta_l_dot + theta_r_dot) + _tmp5*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp0*_tmp5*(-_tmp10*_tmp11 + _tmp10*_tmp9 + _tmp11*_tmp12 - _tmp12*_tmp9 + _tmp6*theta_l_dot + _tmp6*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot), ]
    return out


def line_modified_output(q, eta, c, p):
    """Distance to a line and modified speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_output_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, C, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = L*_tmp3
    _tmp5 = (1/2)*r
    _tmp6 = A*_tmp1
    _tmp7 = B*_tmp3
    _tmp8 = 1/b
    _tmp9 = _tmp8*theta_l_dot
    _tmp10 = A*_tmp4
    _tmp11 = _tmp8*theta_r_dot
    _tmp12 = B*_tmp2
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = _tmp0*(A*(_tmp2 + x0) + B*(_tmp4 + y0) + C)
    out[..., 1] = _tmp5*a1*(theta_l_dot + theta_r_dot) + _tmp5*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp0*_tmp5*(-_tmp10*_tmp11 + _tmp10*_tmp9 + _tmp11*_tmp12 - _tmp12*_tmp9 + _tmp6*theta_l_dot + _tmp6*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot)
    # Total ops: 51
    return out


def _line_modified_decoupling_single(q, eta, c, p):
    """line_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L/b
    _tmp2 = B*_tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = A*_tmp1*_tmp3
    _tmp5 = A*_tmp0 + B*_tmp3
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6/math.sqrt(A**2 + B**2)
    _tmp8 = a1*a2
    out = [[_tmp7*(_tmp2 - _tmp4 + _tmp5), _tmp7*(-_tmp2 + _tmp4 + _tmp5), ], [_tmp6*(-_tmp8 + a1 + a2), _tmp6*(_tmp8 + a1 - a2), ], ]
    return out


def line_modified_decoupling(q, eta, c, p):
    """Decoupling matrix Phi (line_modified).

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (9)
    _tmp0 = np.cos(phi)
    _tmp1 = L/b
    _tmp2 = B*_tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = A*_tmp1*_tmp3
    _tmp5 = A*_tmp0 + B*_tmp3
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6/np.sqrt(A**2 + B**2)
    _tmp8 = a1*a2
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp7*(_tmp2 - _tmp4 + _tmp5)
    out[..., 0, 1] = _tmp7*(-_tmp2 + _tmp4 + _tmp5)
    out[..., 1, 0] = _tmp6*(-_tmp8 + a1 + a2)
    out[..., 1, 1] = _tmp6*(_tmp8 + a1 - a2)
    # Total ops: 30
    return out


def _line_modified_drift_single(q, eta, c, p):
    """line_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, _, _, _, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = r**2
    _tmp2 = 1/math.sqrt(A**2 + B**2)
    _tmp3 = math.cos(phi)
    _tmp4 = B*_tmp3
    _tmp5 = math.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = L*_tmp0
    _tmp8 = _tmp7*theta_l_dot
    _tmp9 = A*_tmp3
    _tmp10 = B*_tmp5
    _tmp11 = _tmp7*theta_r_dot
    _tmp12 = -_tmp10*_tmp11 + _tmp10*_tmp8 - _tmp11*_tmp9 + _tmp4*theta_l_dot + _tmp4*theta_r_dot - _tmp6*theta_l_dot - _tmp6*theta_r_dot + _tmp8*_tmp9
    out = [-1/4*_tmp0*_tmp1*_tmp12*_tmp2*theta_l_dot + (1/4)*_tmp0*_tmp1*_tmp12*_tmp2*theta_r_dot, 0, ]
    return out


def line_modified_drift(q, eta, c, p):
    """Drift of y^(r) = drift + Phi u (line_modified).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_drift_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, _, _, _, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = 1/b
    _tmp1 = r**2
    _tmp2 = 1/np.sqrt(A**2 + B**2)
    _tmp3 = np.cos(phi)
    _tmp4 = B*_tmp3
    _tmp5 = np.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = L*_tmp0
    _tmp8 = _tmp7*theta_l_dot
    _tmp9 = A*_tmp3
    _tmp10 = B*_tmp5
    _tmp11 = _tmp7*theta_r_dot
    _tmp12 = -_tmp10*_tmp11 + _tmp10*_tmp8 - _tmp11*_tmp9 + _tmp4*theta_l_dot + _tmp4*theta_r_dot - _tmp6*theta_l_dot - _tmp6*theta_r_dot + _tmp8*_tmp9
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = -1/4*_tmp0*_tmp1*_tmp12*_tmp2*theta_l_dot + (1/4)*_tmp0*_tmp1*_tmp12*_tmp2*theta_r_dot
    # Total ops: 43
    return out


def _line_modified_det_decoupling_single(q, eta, c, p):
    """line_modified_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = a2*b
    out = [(1/2)*r**2*(-A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b)/(b*math.sqrt(A**2 + B**2)), ]
    return out


def line_modified_det_decoupling(q, eta, c, p):
    """Det Phi (line_modified).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_decoupling_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = a2*b
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = (1/2)*r**2*(-A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b)/(b*np.sqrt(A**2 + B**2))
    # Total ops: 36
    return out[..., 0]


def _line_modified_det_factors_single(q, eta, c, p):
    """line_modified_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = a2*b
    out = [r, -A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b, b, A**2 + B**2, ]
    return out


def line_modified_det_factors(q, eta, c, p):
    """Factors of det Phi (line_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_factors_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = a2*b
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = r
    out[..., 1] = -A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b
    out[..., 2] = b
    out[..., 3] = A**2 + B**2
    # Total ops: 29
    return out


def _line_modified_det_factors_D_q_single(q, eta, c, p):
    """line_modified_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    A, B, _, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*a1
    _tmp2 = math.sin(phi)
    _tmp3 = a2*b
    _tmp4 = (1/2)*r*(-A*_tmp0*_tmp1 - A*_tmp2*_tmp3*a1 + A*_tmp2*a2*b - B*_tmp0*_tmp3 + B*_tmp0*a1*a2*b - B*_tmp1*_tmp2)/b
    out = [[0, 0, 0, 0, ], [0, 0, _tmp4, -_tmp4, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return out


def line_modified_det_factors_D_q(q, eta, c, p):
    """Jacobian of the det Phi factors (line_modified) with respect to q.

    Returns shape (..., 4, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_factors_D_q_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    _, _, theta_r, theta_l, = _split(q)
    A, B, _, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (5)
    _tmp0 = np.cos(phi)
    _tmp1 = L*a1
    _tmp2 = np.sin(phi)
    _tmp3 = a2*b
    _tmp4 = (1/2)*r*(-A*_tmp0*_tmp1 - A*_tmp2*_tmp3*a1 + A*_tmp2*a2*b - B*_tmp0*_tmp3 + B*_tmp0*a1*a2*b - B*_tmp1*_tmp2)/b
    # Outputs
    out = np.zeros(_batch + (4, 4))
    out[..., 1, 2] = _tmp4
    out[..., 1, 3] = -_tmp4
    # Total ops: 29
    return out


def _line_modified_tracking_terms_single(q, eta, c, p):
    """line_modified_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, C, a1, a2, = c
    _, _, _, _, _, _, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A**2 + B**2
    _tmp1 = 1/math.sqrt(_tmp0)
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*_tmp2
    _tmp8 = B*_tmp4
    _tmp9 = 1/b
    _tmp10 = A*_tmp5
    _tmp11 = _tmp10*_tmp9
    _tmp12 = B*_tmp3*_tmp9
    _tmp13 = _tmp1*_tmp6
    _tmp14 = _tmp7 + _tmp8
    _tmp15 = a1*a2
    _tmp16 = _tmp9*theta_l_dot
    _tmp17 = r**2
    _tmp18 = B*_tmp2
    _tmp19 = A*_tmp4
    _tmp20 = A*_tmp3
    _tmp21 = B*_tmp5
    _tmp22 = _tmp9*theta_r_dot
    _tmp23 = _tmp16*_tmp20 + _tmp16*_tmp21 + _tmp18*theta_l_dot + _tmp18*theta_r_dot - _tmp19*theta_l_dot - _tmp19*theta_r_dot - _tmp20*_tmp22 - _tmp21*_tmp22
    _tmp24 = a2*b
    _tmp25 = _tmp6*_tmp9*(A*_tmp4*a2*b + B*_tmp2*a1*a2*b - _tmp15*_tmp19*b - _tmp18*_tmp24 - _tmp20*a1 - _tmp21*a1)
    out = [_tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C), _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp13*(_tmp11*theta_l_dot - _tmp11*theta_r_dot - _tmp12*theta_l_dot + _tmp12*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot), _tmp13*(-_tmp11 + _tmp12 + _tmp14), _tmp13*(_tmp11 - _tmp12 + _tmp14), _tmp6*(-_tmp15 + a1 + a2), _tmp6*(_tmp15 + a1 - a2), -1/4*_tmp1*_tmp16*_tmp17*_tmp23 + (1/4)*_tmp1*_tmp17*_tmp23*_tmp9*theta_r_dot, 0, r, A*_tmp2*a1*a2*b + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp10*a1 - _tmp24*_tmp7 - _tmp24*_tmp8, b, _tmp0, 0, 0, 0, 0, 0, 0, _tmp25, -_tmp25, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return out


def line_modified_tracking_terms(q, eta, c, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (line_modified).

    Returns shape (..., 29).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_tracking_terms_single(q.tolist(), eta.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, c, p)
    x0, y0, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, C, a1, a2, = _split(c)
    _, _, _, _, _, _, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (26)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*_tmp2
    _tmp8 = B*_tmp4
    _tmp9 = 1/b
    _tmp10 = A*_tmp5
    _tmp11 = _tmp10*_tmp9
    _tmp12 = B*_tmp3*_tmp9
    _tmp13 = _tmp1*_tmp6
    _tmp14 = _tmp7 + _tmp8
    _tmp15 = a1*a2
    _tmp16 = _tmp9*theta_l_dot
    _tmp17 = r**2
    _tmp18 = B*_tmp2
    _tmp19 = A*_tmp4
    _tmp20 = A*_tmp3
    _tmp21 = B*_tmp5
    _tmp22 = _tmp9*theta_r_dot
    _tmp23 = _tmp16*_tmp20 + _tmp16*_tmp21 + _tmp18*theta_l_dot + _tmp18*theta_r_dot - _tmp19*theta_l_dot - _tmp19*theta_r_dot - _tmp20*_tmp22 - _tmp21*_tmp22
    _tmp24 = a2*b
    _tmp25 = _tmp6*_tmp9*(A*_tmp4*a2*b + B*_tmp2*a1*a2*b - _tmp15*_tmp19*b - _tmp18*_tmp24 - _tmp20*a1 - _tmp21*a1)
    # Outputs
    out = np.zeros(_batch + (29,))
    out[..., 0] = _tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C)
    out[..., 1] = _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    out[..., 2] = _tmp13*(_tmp11*theta_l_dot - _tmp11*theta_r_dot - _tmp12*theta_l_dot + _tmp12*theta_r_dot + _tmp7*theta_l_dot + _tmp7*theta_r_dot + _tmp8*theta_l_dot + _tmp8*theta_r_dot)
    out[..., 3] = _tmp13*(-_tmp11 + _tmp12 + _tmp14)
    out[..., 4] = _tmp13*(_tmp11 - _tmp12 + _tmp14)
    out[..., 5] = _tmp6*(-_tmp15 + a1 + a2)
    out[..., 6] = _tmp6*(_tmp15 + a1 - a2)
    out[..., 7] = -1/4*_tmp1*_tmp16*_tmp17*_tmp23 + (1/4)*_tmp1*_tmp17*_tmp23*_tmp9*theta_r_dot
    out[..., 9] = r
    out[..., 10] = A*_tmp2*a1*a2*b + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp10*a1 - _tmp24*_tmp7 - _tmp24*_tmp8
    out[..., 11] = b
    out[..., 12] = _tmp0
    out[..., 19] = _tmp25
    out[..., 20] = -_tmp25
    # Total ops: 137
    return out


def _line_modified_linearizing_torque_single(q, eta, v, c, p):
    """line_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = q
    theta_r_dot, theta_l_dot, = eta
    A, B, _, a1, a2, = c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = B*_tmp0
    _tmp2 = 1/b
    _tmp3 = L*_tmp2
    _tmp4 = _tmp1*_tmp3
    _tmp5 = math.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp0
    _tmp9 = B*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = 1/math.sqrt(A**2 + B**2)
    _tmp12 = (1/2)*r
    _tmp13 = _tmp11*_tmp12
    _tmp14 = a1*a2
    _tmp15 = _tmp3*theta_l_dot
    _tmp16 = _tmp3*theta_r_dot
    _tmp17 = _tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp15*_tmp8 + _tmp15*_tmp9 - _tmp16*_tmp8 - _tmp16*_tmp9 - _tmp6*theta_l_dot - _tmp6*theta_r_dot
    _tmp18 = r**2
    _tmp19 = (1/4)*_tmp18
    _tmp20 = _tmp19*m_c
    _tmp21 = 1/b**2
    _tmp22 = I_c*_tmp19*_tmp21 + (1/2)*I_m*_tmp18*_tmp21 + _tmp20*_tmp21*d**2
    _tmp23 = I_w + _tmp18*m_w + _tmp20 + _tmp22
    _tmp24 = (1/4)*_tmp18*m_c - _tmp22
    _tmp25 = r**3
    _tmp26 = (1/4)*_tmp21*_tmp25*d*m_c
    Phi = [[_tmp13*(_tmp10 + _tmp4 - _tmp7), _tmp13*(_tmp10 - _tmp4 + _tmp7), ], [_tmp12*(-_tmp14 + a1 + a2), _tmp12*(_tmp14 + a1 - a2), ], ]
    drift = [(1/4)*_tmp11*_tmp17*_tmp18*_tmp2*theta_r_dot - _tmp11*_tmp17*_tmp19*_tmp2*theta_l_dot, 0, ]
    Mr = [[_tmp23, _tmp24, ], [_tmp24, _tmp23, ], ]
    Vr = [(1/4)*_tmp21*_tmp25*d*m_c*theta_l_dot*theta_r_dot - _tmp26*theta_l_dot**2, _tmp26*theta_l_dot*theta_r_dot - _tmp26*theta_r_dot**2, ]
    e = _sub(v, drift)
    _a0_0 = Phi[0][0]
    _a0_1 = Phi[0][1]
    _b0_0 = e[0]
    _a1_0 = Phi[1][0]
    _a1_1 = Phi[1][1]
    _b1_0 = e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    Mu = _matvec(Mr, uu)
    out = _add(Mu, Vr)
    return out


def line_modified_linearizing_torque(q, eta, v, c, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    v = np.asarray(v, dtype=float)
    c = np.asarray(c, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and v.ndim == 1 and c.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_linearizing_torque_single(q.tolist(), eta.tolist(), v.tolist(), c.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, v, c, p)
    _, _, theta_r, theta_l, = _split(q)
    theta_r_dot, theta_l_dot, = _split(eta)
    A, B, _, a1, a2, = _split(c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (27)
    _tmp0 = np.cos(phi)
    _tmp1 = B*_tmp0
    _tmp2 = 1/b
    _tmp3 = L*_tmp2
    _tmp4 = _tmp1*_tmp3
    _tmp5 = np.sin(phi)
    _tmp6 = A*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp0
    _tmp9 = B*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = 1/np.sqrt(A**2 + B**2)
    _tmp12 = (1/2)*r
    _tmp13 = _tmp11*_tmp12
    _tmp14 = a1*a2
    _tmp15 = _tmp3*theta_l_dot
    _tmp16 = _tmp3*theta_r_dot
    _tmp17 = _tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp15*_tmp8 + _tmp15*_tmp9 - _tmp16*_tmp8 - _tmp16*_tmp9 - _tmp6*theta_l_dot - _tmp6*theta_r_dot
    _tmp18 = r**2
    _tmp19 = (1/4)*_tmp18
    _tmp20 = _tmp19*m_c
    _tmp21 = 1/b**2
    _tmp22 = I_c*_tmp19*_tmp21 + (1/2)*I_m*_tmp18*_tmp21 + _tmp20*_tmp21*d**2
    _tmp23 = I_w + _tmp18*m_w + _tmp20 + _tmp22
    _tmp24 = (1/4)*_tmp18*m_c - _tmp22
    _tmp25 = r**3
    _tmp26 = (1/4)*_tmp21*_tmp25*d*m_c
    # Outputs
    Phi = np.zeros(_batch + (2, 2))
    Phi[..., 0, 0] = _tmp13*(_tmp10 + _tmp4 - _tmp7)
    Phi[..., 0, 1] = _tmp13*(_tmp10 - _tmp4 + _tmp7)
    Phi[..., 1, 0] = _tmp12*(-_tmp14 + a1 + a2)
    Phi[..., 1, 1] = _tmp12*(_tmp14 + a1 - a2)
    drift = np.zeros(_batch + (2,))
    drift[..., 0] = (1/4)*_tmp11*_tmp17*_tmp18*_tmp2*theta_r_dot - _tmp11*_tmp17*_tmp19*_tmp2*theta_l_dot
    Mr = np.zeros(_batch + (2, 2))
    Mr[..., 0, 0] = _tmp23
    Mr[..., 0, 1] = _tmp24
    Mr[..., 1, 0] = _tmp24
    Mr[..., 1, 1] = _tmp23
    Vr = np.zeros(_batch + (2,))
    Vr[..., 0] = (1/4)*_tmp21*_tmp25*d*m_c*theta_l_dot*theta_r_dot - _tmp26*theta_l_dot**2
    Vr[..., 1] = _tmp26*theta_l_dot*theta_r_dot - _tmp26*theta_r_dot**2
    e = v - drift
    # uu = Phi^-1 e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    uu = np.zeros(_batch + (2,))
    uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    Mu = np.matmul(Mr, uu[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 100
    return out
