# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d7f5a5568b820d363388dd7663cc5cf369ba3ebb59b0183b632679932c5725aa
# content:  sha256:e19f9078e43779d379accdad2c22e492b42acadbf5423500462a06dab072c9a0
"""Differential-drive mobile manipulator (DDMM), paper 001: NumPy kernels.

Source: paper 001 (planning and model-based control of mobile manipulators), eq. (1)-(27).
Wheels ordered [left, right]; b is the FULL wheel track, phi' = (r/b)(theta_r' - theta_l') (paper 001 eq. 3). Geometry (Fig. 1): l1 = 0.30, l_c1 = 0.15, l2 = 0.35, l_c2 = 0.12 m; the platform's centre of mass is the axle centre G (eq. 17), d0 = 0 by default.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "ddmm"
PARAMS = ("m0", "J0", "m1", "J1", "m2", "J2", "l1", "l2", "lc1", "lc2", "l", "b", "r", "d0", )
DEFAULTS = np.array([50.0, 1.417, 4.0, 0.03, 3.5, 0.036, 0.3, 0.35, 0.15, 0.12, 0.3, 0.3, 0.1, 0.0, ])
COORDINATES = ("x_F", "y_F", "phi", "th1", "th2", )
SPEEDS = ("theta_l_dot", "theta_r_dot", "th1_dot", "th2_dot", )
INPUTS = ("tau_l", "tau_r", "tau_1", "tau_2", )
FAMILIES = {
    "platform": {"outputs": ["x_F", "y_F"], "constants": [], "output_entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"]},
    "task": {"outputs": ["x_F", "y_F", "x_E", "y_E"], "constants": [], "output_entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"]},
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
    "mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "mass matrix M(q)"},
    "bias": {"args": ["q", "qd", "p"], "shape": [5], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)"},
    "input_matrix": {"args": ["q", "p"], "shape": [5, 4], "meaning": "input matrix E(q)"},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 5], "meaning": "constraint matrix A(q)"},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027"},
    "null_space": {"args": ["q", "p"], "shape": [5, 4], "meaning": "null-space basis S(q), q\u0027 = S eta"},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "reduced mass matrix S^T M S"},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V"},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta"},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [9], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]"},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [4], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)"},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map [x_F\u0027, y_F\u0027] from the wheel rates: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"]},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)"},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)"},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)"},
    "platform_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (platform), ordered as the manifest\u0027s singular_set"},
    "platform_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 5], "meaning": "Jacobian of the det Phi factors (platform) with respect to q"},
    "task_output": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "mount point F and end effector E, x = [x_F, y_F, x_E, y_E]: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"]},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [4, 4], "meaning": "decoupling matrix Phi (task)"},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "drift of y^(r) = drift + Phi u (task)"},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)"},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set"},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [6, 5], "meaning": "Jacobian of the det Phi factors (task) with respect to q"},
    "task_tracking_terms": {"args": ["q", "eta", "p"], "shape": [64], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (task)", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot", "Phi11", "Phi12", "Phi13", "Phi14", "Phi21", "Phi22", "Phi23", "Phi24", "Phi31", "Phi32", "Phi33", "Phi34", "Phi41", "Phi42", "Phi43", "Phi44", "drift1", "drift2", "drift3", "drift4", "factor1", "factor2", "factor3", "factor4", "factor5", "factor6", "dfactor1_dx_F", "dfactor1_dy_F", "dfactor1_dphi", "dfactor1_dth1", "dfactor1_dth2", "dfactor2_dx_F", "dfactor2_dy_F", "dfactor2_dphi", "dfactor2_dth1", "dfactor2_dth2", "dfactor3_dx_F", "dfactor3_dy_F", "dfactor3_dphi", "dfactor3_dth1", "dfactor3_dth2", "dfactor4_dx_F", "dfactor4_dy_F", "dfactor4_dphi", "dfactor4_dth1", "dfactor4_dth2", "dfactor5_dx_F", "dfactor5_dy_F", "dfactor5_dphi", "dfactor5_dth1", "dfactor5_dth2", "dfactor6_dx_F", "dfactor6_dy_F", "dfactor6_dphi", "dfactor6_dth1", "dfactor6_dth2"]},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [4], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)"},
    "task_operational_mass": {"args": ["q", "p"], "shape": [4, 4], "meaning": "Mbar = J^-T M\u0027 J^-1 (task, eq. 24)"},
    "task_operational_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "Vbar = J^-T V\u0027 - Mbar J\u0027 eta (task, eq. 24)"},
}


def _mass_matrix_single(q, p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, _, d0, = p
    _tmp0 = m0 + m1 + m2
    _tmp1 = math.sin(phi)
    _tmp2 = phi + th1
    _tmp3 = math.sin(_tmp2)
    _tmp4 = l1*m2
    _tmp5 = lc1*m1
    _tmp6 = _tmp2 + th2
    _tmp7 = lc2*m2
    _tmp8 = _tmp7*math.sin(_tmp6)
    _tmp9 = _tmp3*_tmp4 + _tmp3*_tmp5 + _tmp8
    _tmp10 = -_tmp1*d0*m0 + _tmp1*l*m0 - _tmp9
    _tmp11 = -_tmp9
    _tmp12 = -_tmp8
    _tmp13 = m0*math.cos(phi)
    _tmp14 = math.cos(_tmp2)
    _tmp15 = _tmp7*math.cos(_tmp6)
    _tmp16 = _tmp14*_tmp4 + _tmp14*_tmp5 + _tmp15
    _tmp17 = _tmp13*d0 - _tmp13*l + _tmp16
    _tmp18 = _tmp4*lc2*math.cos(th2)
    _tmp19 = J2 + lc2**2*m2
    _tmp20 = J1 + 2*_tmp18 + _tmp19 + l1**2*m2 + lc1**2*m1
    _tmp21 = _tmp18 + _tmp19
    out = [[_tmp0, 0, _tmp10, _tmp11, _tmp12, ], [0, _tmp0, _tmp17, _tmp16, _tmp15, ], [_tmp10, _tmp17, J0 + _tmp20 + d0**2*m0 - 2*d0*l*m0 + l**2*m0, _tmp20, _tmp21, ], [_tmp11, _tmp16, _tmp20, _tmp20, _tmp21, ], [_tmp12, _tmp15, _tmp21, _tmp21, _tmp19, ], ]
    return out


def mass_matrix(q, p):
    """Mass matrix M(q).

    Returns shape (..., 5, 5).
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
    _, _, phi, th1, th2, = _split(q)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, _, d0, = _split(p)
    # Intermediate terms (22)
    _tmp0 = m0 + m1 + m2
    _tmp1 = np.sin(phi)
    _tmp2 = phi + th1
    _tmp3 = np.sin(_tmp2)
    _tmp4 = l1*m2
    _tmp5 = lc1*m1
    _tmp6 = _tmp2 + th2
    _tmp7 = lc2*m2
    _tmp8 = _tmp7*np.sin(_tmp6)
    _tmp9 = _tmp3*_tmp4 + _tmp3*_tmp5 + _tmp8
    _tmp10 = -_tmp1*d0*m0 + _tmp1*l*m0 - _tmp9
    _tmp11 = -_tmp9
    _tmp12 = -_tmp8
    _tmp13 = m0*np.cos(phi)
    _tmp14 = np.cos(_tmp2)
    _tmp15 = _tmp7*np.cos(_tmp6)
    _tmp16 = _tmp14*_tmp4 + _tmp14*_tmp5 + _tmp15
    _tmp17 = _tmp13*d0 - _tmp13*l + _tmp16
    _tmp18 = _tmp4*lc2*np.cos(th2)
    _tmp19 = J2 + lc2**2*m2
    _tmp20 = J1 + 2*_tmp18 + _tmp19 + l1**2*m2 + lc1**2*m1
    _tmp21 = _tmp18 + _tmp19
    # Outputs
    out = np.zeros(_batch + (5, 5))
    out[..., 0, 0] = _tmp0
    out[..., 0, 2] = _tmp10
    out[..., 0, 3] = _tmp11
    out[..., 0, 4] = _tmp12
    out[..., 1, 1] = _tmp0
    out[..., 1, 2] = _tmp17
    out[..., 1, 3] = _tmp16
    out[..., 1, 4] = _tmp15
    out[..., 2, 0] = _tmp10
    out[..., 2, 1] = _tmp17
    out[..., 2, 2] = J0 + _tmp20 + d0**2*m0 - 2*d0*l*m0 + l**2*m0
    out[..., 2, 3] = _tmp20
    out[..., 2, 4] = _tmp21
    out[..., 3, 0] = _tmp11
    out[..., 3, 1] = _tmp16
    out[..., 3, 2] = _tmp20
    out[..., 3, 3] = _tmp20
    out[..., 3, 4] = _tmp21
    out[..., 4, 0] = _tmp12
    out[..., 4, 1] = _tmp15
    out[..., 4, 2] = _tmp21
    out[..., 4, 3] = _tmp21
    out[..., 4, 4] = _tmp19
    # Total ops: 63
    return out


def _bias_single(q, qd, p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    _, _, phi_dot, th1_dot, th2_dot, = qd
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, _, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = phi_dot**2
    _tmp2 = _tmp1*m0
    _tmp3 = phi + th1
    _tmp4 = math.cos(_tmp3)
    _tmp5 = _tmp1*_tmp4
    _tmp6 = l1*m2
    _tmp7 = th1_dot**2
    _tmp8 = _tmp4*_tmp7
    _tmp9 = lc1*m1
    _tmp10 = 2*phi_dot
    _tmp11 = _tmp10*th1_dot
    _tmp12 = _tmp11*_tmp4
    _tmp13 = _tmp3 + th2
    _tmp14 = lc2*m2
    _tmp15 = _tmp14*math.cos(_tmp13)
    _tmp16 = th2_dot**2
    _tmp17 = _tmp15*th2_dot
    _tmp18 = 2*th1_dot
    _tmp19 = math.sin(phi)
    _tmp20 = math.sin(_tmp3)
    _tmp21 = _tmp20*_tmp6
    _tmp22 = _tmp20*_tmp9
    _tmp23 = _tmp14*math.sin(_tmp13)
    _tmp24 = _tmp23*th2_dot
    _tmp25 = _tmp6*lc2*math.sin(th2)
    _tmp26 = _tmp25*th2_dot
    _tmp27 = -_tmp10*_tmp26 - _tmp16*_tmp25 - _tmp18*_tmp26
    out = [_tmp0*_tmp1*l*m0 - _tmp0*_tmp2*d0 - _tmp1*_tmp15 - _tmp10*_tmp17 - _tmp11*_tmp15 - _tmp12*_tmp6 - _tmp12*_tmp9 - _tmp15*_tmp16 - _tmp15*_tmp7 - _tmp17*_tmp18 - _tmp5*_tmp6 - _tmp5*_tmp9 - _tmp6*_tmp8 - _tmp8*_tmp9, _tmp1*_tmp19*l*m0 - _tmp1*_tmp21 - _tmp1*_tmp22 - _tmp1*_tmp23 - _tmp10*_tmp24 - _tmp11*_tmp21 - _tmp11*_tmp22 - _tmp11*_tmp23 - _tmp16*_tmp23 - _tmp18*_tmp24 - _tmp19*_tmp2*d0 - _tmp21*_tmp7 - _tmp22*_tmp7 - _tmp23*_tmp7, _tmp27, _tmp27, _tmp1*_tmp25 + _tmp11*_tmp25 + _tmp25*_tmp7, ]
    return out


def bias(q, qd, p):
    """Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 5).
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
    _, _, phi, th1, th2, = _split(q)
    _, _, phi_dot, th1_dot, th2_dot, = _split(qd)
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, _, d0, = _split(p)
    # Intermediate terms (28)
    _tmp0 = np.cos(phi)
    _tmp1 = phi_dot**2
    _tmp2 = _tmp1*m0
    _tmp3 = phi + th1
    _tmp4 = np.cos(_tmp3)
    _tmp5 = _tmp1*_tmp4
    _tmp6 = l1*m2
    _tmp7 = th1_dot**2
    _tmp8 = _tmp4*_tmp7
    _tmp9 = lc1*m1
    _tmp10 = 2*phi_dot
    _tmp11 = _tmp10*th1_dot
    _tmp12 = _tmp11*_tmp4
    _tmp13 = _tmp3 + th2
    _tmp14 = lc2*m2
    _tmp15 = _tmp14*np.cos(_tmp13)
    _tmp16 = th2_dot**2
    _tmp17 = _tmp15*th2_dot
    _tmp18 = 2*th1_dot
    _tmp19 = np.sin(phi)
    _tmp20 = np.sin(_tmp3)
    _tmp21 = _tmp20*_tmp6
    _tmp22 = _tmp20*_tmp9
    _tmp23 = _tmp14*np.sin(_tmp13)
    _tmp24 = _tmp23*th2_dot
    _tmp25 = _tmp6*lc2*np.sin(th2)
    _tmp26 = _tmp25*th2_dot
    _tmp27 = -_tmp10*_tmp26 - _tmp16*_tmp25 - _tmp18*_tmp26
    # Outputs
    out = np.zeros(_batch + (5,))
    out[..., 0] = _tmp0*_tmp1*l*m0 - _tmp0*_tmp2*d0 - _tmp1*_tmp15 - _tmp10*_tmp17 - _tmp11*_tmp15 - _tmp12*_tmp6 - _tmp12*_tmp9 - _tmp15*_tmp16 - _tmp15*_tmp7 - _tmp17*_tmp18 - _tmp5*_tmp6 - _tmp5*_tmp9 - _tmp6*_tmp8 - _tmp8*_tmp9
    out[..., 1] = _tmp1*_tmp19*l*m0 - _tmp1*_tmp21 - _tmp1*_tmp22 - _tmp1*_tmp23 - _tmp10*_tmp24 - _tmp11*_tmp21 - _tmp11*_tmp22 - _tmp11*_tmp23 - _tmp16*_tmp23 - _tmp18*_tmp24 - _tmp19*_tmp2*d0 - _tmp21*_tmp7 - _tmp22*_tmp7 - _tmp23*_tmp7
    out[..., 2] = _tmp27
    out[..., 3] = _tmp27
    out[..., 4] = _tmp1*_tmp25 + _tmp11*_tmp25 + _tmp25*_tmp7
    # Total ops: 102
    return out


def _input_matrix_single(q, p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = p
    _tmp0 = 1/r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    out = [[_tmp1, _tmp1, 0, 0, ], [_tmp2, _tmp2, 0, 0, ], [-_tmp3, _tmp3, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
    return out


def input_matrix(q, p):
    """Input matrix E(q).

    Returns shape (..., 5, 4).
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
    _, _, phi, _, _, = _split(q)
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _split(p)
    # Intermediate terms (4)
    _tmp0 = 1/r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    # Outputs
    out = np.zeros(_batch + (5, 4))
    out[..., 0, 0] = _tmp1
    out[..., 0, 1] = _tmp1
    out[..., 1, 0] = _tmp2
    out[..., 1, 1] = _tmp2
    out[..., 2, 0] = -_tmp3
    out[..., 2, 1] = _tmp3
    out[..., 3, 2] = 1
    out[..., 4, 3] = 1
    # Total ops: 8
    return out


def _constraint_matrix_single(q, p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = p
    out = [[math.sin(phi), -math.cos(phi), l, 0, 0, ], ]
    return out


def constraint_matrix(q, p):
    """Constraint matrix A(q).

    Returns shape (..., 1, 5).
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
    _, _, phi, _, _, = _split(q)
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1, 5))
    out[..., 0, 0] = np.sin(phi)
    out[..., 0, 1] = -np.cos(phi)
    out[..., 0, 2] = l
    # Total ops: 3
    return out


def _constraint_residual_single(q, qd, p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    x_F_dot, y_F_dot, phi_dot, _, _, = qd
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = p
    out = [l*phi_dot + x_F_dot*math.sin(phi) - y_F_dot*math.cos(phi), ]
    return out


def constraint_residual(q, qd, p):
    """Constraint residual A(q) q'.

    Returns shape (..., 1).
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
    _, _, phi, _, _, = _split(q)
    x_F_dot, y_F_dot, phi_dot, _, _, = _split(qd)
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = l*phi_dot + x_F_dot*np.sin(phi) - y_F_dot*np.cos(phi)
    # Total ops: 7
    return out


def _null_space_single(q, p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    out = [[_tmp2 + _tmp6, _tmp2 - _tmp6, 0, 0, ], [_tmp7 - _tmp8, _tmp7 + _tmp8, 0, 0, ], [-_tmp4, _tmp4, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
    return out


def null_space(q, p):
    """Null-space basis S(q), q' = S eta.

    Returns shape (..., 5, 4).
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
    _, _, phi, _, _, = _split(q)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (9)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    # Outputs
    out = np.zeros(_batch + (5, 4))
    out[..., 0, 0] = _tmp2 + _tmp6
    out[..., 0, 1] = _tmp2 - _tmp6
    out[..., 1, 0] = _tmp7 - _tmp8
    out[..., 1, 1] = _tmp7 + _tmp8
    out[..., 2, 0] = -_tmp4
    out[..., 2, 1] = _tmp4
    out[..., 3, 2] = 1
    out[..., 4, 3] = 1
    # Total ops: 14
    return out


def _reduced_mass_matrix_single(q, p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = p
    _tmp0 = r**2
    _tmp1 = 1/b
    _tmp2 = math.sin(th1)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = l1*m2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = lc1*m1
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp1*lc2
    _tmp9 = th1 + th2
    _tmp10 = m2*math.sin(_tmp9)
    _tmp11 = _tmp10*_tmp8
    _tmp12 = 1/b**2
    _tmp13 = _tmp12*l**2
    _tmp14 = lc1**2*m1
    _tmp15 = l1**2*m2
    _tmp16 = lc2**2*m2
    _tmp17 = l*math.cos(th1)
    _tmp18 = 2*_tmp12
    _tmp19 = _tmp17*_tmp18
    _tmp20 = l*m2*math.cos(_tmp9)
    _tmp21 = _tmp4*math.cos(th2)
    _tmp22 = _tmp21*lc2
    _tmp23 = 2*_tmp22
    _tmp24 = J0*_tmp12 + J1*_tmp12 + J2*_tmp12 + _tmp12*_tmp14 + _tmp12*_tmp15 + _tmp12*_tmp16 + _tmp12*_tmp23 + _tmp12*d0**2*m0 + _tmp13*m1 + _tmp13*m2 + _tmp18*_tmp20*lc2 + _tmp19*_tmp4 + _tmp19*_tmp6
    _tmp25 = _tmp24 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp26 = _tmp0*(-_tmp24 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp27 = (1/2)*_tmp10*lc2
    _tmp28 = (1/2)*_tmp2
    _tmp29 = _tmp28*_tmp4
    _tmp30 = _tmp28*_tmp6
    _tmp31 = _tmp1*_tmp17
    _tmp32 = _tmp21*_tmp8
    _tmp33 = J2*_tmp1 + _tmp1*_tmp16 + _tmp20*_tmp8
    _tmp34 = J1*_tmp1 + _tmp1*_tmp14 + _tmp1*_tmp15 + _tmp31*_tmp4 + _tmp31*_tmp6 + 2*_tmp32 + _tmp33
    _tmp35 = -r*(_tmp27 + _tmp29 + _tmp30 + _tmp34)
    _tmp36 = _tmp32 + _tmp33
    _tmp37 = -r*(_tmp27 + _tmp36)
    _tmp38 = -_tmp27
    _tmp39 = r*(-_tmp29 - _tmp30 + _tmp34 + _tmp38)
    _tmp40 = r*(_tmp36 + _tmp38)
    _tmp41 = J2 + _tmp16
    _tmp42 = _tmp22 + _tmp41
    out = [[_tmp0*(_tmp11 + _tmp25 + _tmp5 + _tmp7), _tmp26, _tmp35, _tmp37, ], [_tmp26, _tmp0*(-_tmp11 + _tmp25 - _tmp5 - _tmp7), _tmp39, _tmp40, ], [_tmp35, _tmp39, J1 + _tmp14 + _tmp15 + _tmp23 + _tmp41, _tmp42, ], [_tmp37, _tmp40, _tmp42, _tmp41, ], ]
    return out


def reduced_mass_matrix(q, p):
    """Reduced mass matrix S^T M S.

    Returns shape (..., 4, 4).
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
    _, _, _, th1, th2, = _split(q)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (43)
    _tmp0 = r**2
    _tmp1 = 1/b
    _tmp2 = np.sin(th1)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = l1*m2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = lc1*m1
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp1*lc2
    _tmp9 = th1 + th2
    _tmp10 = m2*np.sin(_tmp9)
    _tmp11 = _tmp10*_tmp8
    _tmp12 = 1/b**2
    _tmp13 = _tmp12*l**2
    _tmp14 = lc1**2*m1
    _tmp15 = l1**2*m2
    _tmp16 = lc2**2*m2
    _tmp17 = l*np.cos(th1)
    _tmp18 = 2*_tmp12
    _tmp19 = _tmp17*_tmp18
    _tmp20 = l*m2*np.cos(_tmp9)
    _tmp21 = _tmp4*np.cos(th2)
    _tmp22 = _tmp21*lc2
    _tmp23 = 2*_tmp22
    _tmp24 = J0*_tmp12 + J1*_tmp12 + J2*_tmp12 + _tmp12*_tmp14 + _tmp12*_tmp15 + _tmp12*_tmp16 + _tmp12*_tmp23 + _tmp12*d0**2*m0 + _tmp13*m1 + _tmp13*m2 + _tmp18*_tmp20*lc2 + _tmp19*_tmp4 + _tmp19*_tmp6
    _tmp25 = _tmp24 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp26 = _tmp0*(-_tmp24 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp27 = (1/2)*_tmp10*lc2
    _tmp28 = (1/2)*_tmp2
    _tmp29 = _tmp28*_tmp4
    _tmp30 = _tmp28*_tmp6
    _tmp31 = _tmp1*_tmp17
    _tmp32 = _tmp21*_tmp8
    _tmp33 = J2*_tmp1 + _tmp1*_tmp16 + _tmp20*_tmp8
    _tmp34 = J1*_tmp1 + _tmp1*_tmp14 + _tmp1*_tmp15 + _tmp31*_tmp4 + _tmp31*_tmp6 + 2*_tmp32 + _tmp33
    _tmp35 = -r*(_tmp27 + _tmp29 + _tmp30 + _tmp34)
    _tmp36 = _tmp32 + _tmp33
    _tmp37 = -r*(_tmp27 + _tmp36)
    _tmp38 = -_tmp27
    _tmp39 = r*(-_tmp29 - _tmp30 + _tmp34 + _tmp38)
    _tmp40 = r*(_tmp36 + _tmp38)
    _tmp41 = J2 + _tmp16
    _tmp42 = _tmp22 + _tmp41
    # Outputs
    out = np.zeros(_batch + (4, 4))
    out[..., 0, 0] = _tmp0*(_tmp11 + _tmp25 + _tmp5 + _tmp7)
    out[..., 0, 1] = _tmp26
    out[..., 0, 2] = _tmp35
    out[..., 0, 3] = _tmp37
    out[..., 1, 0] = _tmp26
    out[..., 1, 1] = _tmp0*(-_tmp11 + _tmp25 - _tmp5 - _tmp7)
    out[..., 1, 2] = _tmp39
    out[..., 1, 3] = _tmp40
    out[..., 2, 0] = _tmp35
    out[..., 2, 1] = _tmp39
    out[..., 2, 2] = J1 + _tmp14 + _tmp15 + _tmp23 + _tmp41
    out[..., 2, 3] = _tmp42
    out[..., 3, 0] = _tmp37
    out[..., 3, 1] = _tmp40
    out[..., 3, 2] = _tmp42
    out[..., 3, 3] = _tmp41
    # Total ops: 129
    return out


def _reduced_bias_single(q, eta, p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, b, r, d0, = p
    _tmp0 = th2_dot**2
    _tmp1 = th1 + th2
    _tmp2 = math.cos(_tmp1)
    _tmp3 = lc2*m2
    _tmp4 = _tmp2*_tmp3
    _tmp5 = (1/2)*_tmp4
    _tmp6 = 1/b
    _tmp7 = _tmp6*l
    _tmp8 = math.sin(_tmp1)
    _tmp9 = _tmp3*_tmp8
    _tmp10 = _tmp7*_tmp9
    _tmp11 = math.sin(th2)
    _tmp12 = _tmp11*l1
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp13*_tmp6
    _tmp15 = _tmp10 + _tmp14
    _tmp16 = _tmp4*th2_dot
    _tmp17 = 2*th2_dot
    _tmp18 = _tmp10*_tmp17 + _tmp14*_tmp17
    _tmp19 = th1_dot**2
    _tmp20 = math.sin(th1)
    _tmp21 = l1*m2
    _tmp22 = _tmp20*_tmp21
    _tmp23 = _tmp22*_tmp7
    _tmp24 = lc1*m1
    _tmp25 = _tmp20*_tmp24
    _tmp26 = _tmp25*_tmp7
    _tmp27 = math.cos(th1)
    _tmp28 = (1/2)*_tmp27
    _tmp29 = _tmp21*_tmp28
    _tmp30 = _tmp24*_tmp28
    _tmp31 = _tmp29 + _tmp30 + _tmp5
    _tmp32 = theta_r_dot**2
    _tmp33 = 1/b**2
    _tmp34 = r**2
    _tmp35 = _tmp33*_tmp34
    _tmp36 = _tmp35*d0*m0
    _tmp37 = _tmp35*l
    _tmp38 = _tmp37*m1
    _tmp39 = _tmp37*m2
    _tmp40 = _tmp27*_tmp35
    _tmp41 = _tmp21*_tmp40
    _tmp42 = _tmp24*_tmp40
    _tmp43 = _tmp35*_tmp4
    _tmp44 = -_tmp36 - _tmp38 - _tmp39 - _tmp41 - _tmp42 - _tmp43
    _tmp45 = _tmp6*r
    _tmp46 = _tmp45*th1_dot
    _tmp47 = _tmp27*_tmp46
    _tmp48 = _tmp21*_tmp47
    _tmp49 = _tmp24*_tmp47
    _tmp50 = _tmp4*_tmp46
    _tmp51 = _tmp16*_tmp45
    _tmp52 = _tmp33*r
    _tmp53 = _tmp52*l
    _tmp54 = 2*_tmp53*th1_dot
    _tmp55 = _tmp22*_tmp54
    _tmp56 = _tmp25*_tmp54
    _tmp57 = _tmp54*_tmp9
    _tmp58 = _tmp17*_tmp53*_tmp9
    _tmp59 = _tmp13*_tmp17
    _tmp60 = _tmp52*_tmp59
    _tmp61 = _tmp55 + _tmp56 + _tmp57 + _tmp58 + _tmp60
    _tmp62 = _tmp48 + _tmp49 + _tmp50 + _tmp51
    _tmp63 = _tmp36*theta_r_dot + _tmp38*theta_r_dot + _tmp39*theta_r_dot + _tmp41*theta_r_dot + _tmp42*theta_r_dot + _tmp43*theta_r_dot
    _tmp64 = theta_l_dot**2
    _tmp65 = _tmp61 + _tmp62
    _tmp66 = 2*theta_r_dot
    _tmp67 = _tmp22*_tmp37
    _tmp68 = _tmp25*_tmp37
    _tmp69 = _tmp37*_tmp8
    _tmp70 = _tmp3*_tmp69
    _tmp71 = _tmp34*_tmp6
    _tmp72 = _tmp29*_tmp71 + _tmp30*_tmp71 + _tmp5*_tmp71
    _tmp73 = _tmp12*_tmp46
    _tmp74 = _tmp12*_tmp35
    _tmp75 = (1/2)*_tmp2*_tmp71
    _tmp76 = _tmp69 + _tmp74
    out = [r*(_tmp0*(_tmp15 - _tmp5) + _tmp19*(_tmp10 + _tmp23 + _tmp26 - _tmp31) + _tmp32*_tmp44 + th1_dot*(-_tmp16 + _tmp18) + theta_l_dot*(-_tmp55 - _tmp56 - _tmp57 - _tmp58 - _tmp60 + _tmp62 + _tmp63) + theta_r_dot*(-_tmp48 - _tmp49 - _tmp50 - _tmp51 + _tmp61)), r*(_tmp0*(-_tmp15 - _tmp5) + _tmp19*(-_tmp10 - _tmp23 - _tmp26 - _tmp31) + _tmp44*_tmp64 - _tmp65*theta_r_dot + th1_dot*(-_tmp16 - _tmp18) + theta_l_dot*(_tmp63 + _tmp65)), -_tmp0*_tmp13 - _tmp14*_tmp66*r*th2_dot + _tmp32*(_tmp67 + _tmp68 + _tmp70 + _tmp72) - _tmp59*th1_dot + _tmp64*(_tmp20*_tmp33*_tmp34*l*l1*m2 + _tmp20*_tmp33*_tmp34*l*lc1*m1 + _tmp33*_tmp34*_tmp8*l*lc2*m2 - _tmp72) + theta_l_dot*(2*_tmp11*_tmp6*l1*lc2*m2*r*th2_dot - _tmp66*_tmp67 - _tmp66*_tmp68 - _tmp66*_tmp70), _tmp3*(_tmp12*_tmp19 + _tmp32*(_tmp75 + _tmp76) + _tmp64*(-_tmp75 + _tmp76) + _tmp66*_tmp73 + theta_l_dot*(-_tmp66*_tmp69 - _tmp66*_tmp74 - 2*_tmp73)), ]
    return out


def reduced_bias(q, eta, p):
    """Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 4).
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
    _, _, _, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (77)
    _tmp0 = th2_dot**2
    _tmp1 = th1 + th2
    _tmp2 = np.cos(_tmp1)
    _tmp3 = lc2*m2
    _tmp4 = _tmp2*_tmp3
    _tmp5 = (1/2)*_tmp4
    _tmp6 = 1/b
    _tmp7 = _tmp6*l
    _tmp8 = np.sin(_tmp1)
    _tmp9 = _tmp3*_tmp8
    _tmp10 = _tmp7*_tmp9
    _tmp11 = np.sin(th2)
    _tmp12 = _tmp11*l1
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp13*_tmp6
    _tmp15 = _tmp10 + _tmp14
    _tmp16 = _tmp4*th2_dot
    _tmp17 = 2*th2_dot
    _tmp18 = _tmp10*_tmp17 + _tmp14*_tmp17
    _tmp19 = th1_dot**2
    _tmp20 = np.sin(th1)
    _tmp21 = l1*m2
    _tmp22 = _tmp20*_tmp21
    _tmp23 = _tmp22*_tmp7
    _tmp24 = lc1*m1
    _tmp25 = _tmp20*_tmp24
    _tmp26 = _tmp25*_tmp7
    _tmp27 = np.cos(th1)
    _tmp28 = (1/2)*_tmp27
    _tmp29 = _tmp21*_tmp28
    _tmp30 = _tmp24*_tmp28
    _tmp31 = _tmp29 + _tmp30 + _tmp5
    _tmp32 = theta_r_dot**2
    _tmp33 = 1/b**2
    _tmp34 = r**2
    _tmp35 = _tmp33*_tmp34
    _tmp36 = _tmp35*d0*m0
    _tmp37 = _tmp35*l
    _tmp38 = _tmp37*m1
    _tmp39 = _tmp37*m2
    _tmp40 = _tmp27*_tmp35
    _tmp41 = _tmp21*_tmp40
    _tmp42 = _tmp24*_tmp40
    _tmp43 = _tmp35*_tmp4
    _tmp44 = -_tmp36 - _tmp38 - _tmp39 - _tmp41 - _tmp42 - _tmp43
    _tmp45 = _tmp6*r
    _tmp46 = _tmp45*th1_dot
    _tmp47 = _tmp27*_tmp46
    _tmp48 = _tmp21*_tmp47
    _tmp49 = _tmp24*_tmp47
    _tmp50 = _tmp4*_tmp46
    _tmp51 = _tmp16*_tmp45
    _tmp52 = _tmp33*r
    _tmp53 = _tmp52*l
    _tmp54 = 2*_tmp53*th1_dot
    _tmp55 = _tmp22*_tmp54
    _tmp56 = _tmp25*_tmp54
    _tmp57 = _tmp54*_tmp9
    _tmp58 = _tmp17*_tmp53*_tmp9
    _tmp59 = _tmp13*_tmp17
    _tmp60 = _tmp52*_tmp59
    _tmp61 = _tmp55 + _tmp56 + _tmp57 + _tmp58 + _tmp60
    _tmp62 = _tmp48 + _tmp49 + _tmp50 + _tmp51
    _tmp63 = _tmp36*theta_r_dot + _tmp38*theta_r_dot + _tmp39*theta_r_dot + _tmp41*theta_r_dot + _tmp42*theta_r_dot + _tmp43*theta_r_dot
    _tmp64 = theta_l_dot**2
    _tmp65 = _tmp61 + _tmp62
    _tmp66 = 2*theta_r_dot
    _tmp67 = _tmp22*_tmp37
    _tmp68 = _tmp25*_tmp37
    _tmp69 = _tmp37*_tmp8
    _tmp70 = _tmp3*_tmp69
    _tmp71 = _tmp34*_tmp6
    _tmp72 = _tmp29*_tmp71 + _tmp30*_tmp71 + _tmp5*_tmp71
    _tmp73 = _tmp12*_tmp46
    _tmp74 = _tmp12*_tmp35
    _tmp75 = (1/2)*_tmp2*_tmp71
    _tmp76 = _tmp69 + _tmp74
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = r*(_tmp0*(_tmp15 - _tmp5) + _tmp19*(_tmp10 + _tmp23 + _tmp26 - _tmp31) + _tmp32*_tmp44 + th1_dot*(-_tmp16 + _tmp18) + theta_l_dot*(-_tmp55 - _tmp56 - _tmp57 - _tmp58 - _tmp60 + _tmp62 + _tmp63) + theta_r_dot*(-_tmp48 - _tmp49 - _tmp50 - _tmp51 + _tmp61))
    out[..., 1] = r*(_tmp0*(-_tmp15 - _tmp5) + _tmp19*(-_tmp10 - _tmp23 - _tmp26 - _tmp31) + _tmp44*_tmp64 - _tmp65*theta_r_dot + th1_dot*(-_tmp16 - _tmp18) + theta_l_dot*(_tmp63 + _tmp65))
    out[..., 2] = -_tmp0*_tmp13 - _tmp14*_tmp66*r*th2_dot + _tmp32*(_tmp67 + _tmp68 + _tmp70 + _tmp72) - _tmp59*th1_dot + _tmp64*(_tmp20*_tmp33*_tmp34*l*l1*m2 + _tmp20*_tmp33*_tmp34*l*lc1*m1 + _tmp33*_tmp34*_tmp8*l*lc2*m2 - _tmp72) + theta_l_dot*(2*_tmp11*_tmp6*l1*lc2*m2*r*th2_dot - _tmp66*_tmp67 - _tmp66*_tmp68 - _tmp66*_tmp70)
    out[..., 3] = _tmp3*(_tmp12*_tmp19 + _tmp32*(_tmp75 + _tmp76) + _tmp64*(-_tmp75 + _tmp76) + _tmp66*_tmp73 + theta_l_dot*(-_tmp66*_tmp69 - _tmp66*_tmp74 - 2*_tmp73))
    # Total ops: 222
    return out


def _kinetic_energy_single(q, eta, p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = p
    _tmp0 = th1_dot*th2_dot
    _tmp1 = th1_dot**2
    _tmp2 = (1/2)*_tmp1
    _tmp3 = (1/2)*th2_dot**2
    _tmp4 = lc2**2
    _tmp5 = _tmp4*m2
    _tmp6 = theta_l_dot*theta_r_dot
    _tmp7 = _tmp6*m0
    _tmp8 = r**2
    _tmp9 = (1/4)*_tmp8
    _tmp10 = _tmp6*_tmp9
    _tmp11 = 1/b
    _tmp12 = _tmp11*r
    _tmp13 = _tmp12*theta_r_dot
    _tmp14 = _tmp13*th1_dot
    _tmp15 = J2*th2_dot
    _tmp16 = l1*m2
    _tmp17 = _tmp16*lc2*math.cos(th2)
    _tmp18 = l1**2
    _tmp19 = _tmp2*m2
    _tmp20 = lc1**2*m1
    _tmp21 = theta_l_dot**2
    _tmp22 = (1/8)*_tmp8
    _tmp23 = _tmp22*m0
    _tmp24 = theta_r_dot**2
    _tmp25 = _tmp22*m1
    _tmp26 = _tmp22*m2
    _tmp27 = _tmp12*theta_l_dot
    _tmp28 = _tmp27*th1_dot
    _tmp29 = (1/2)*math.sin(th1)
    _tmp30 = r*th1_dot
    _tmp31 = _tmp29*_tmp30
    _tmp32 = _tmp16*_tmp31
    _tmp33 = lc1*m1
    _tmp34 = _tmp31*_tmp33
    _tmp35 = _tmp8/b**2
    _tmp36 = _tmp35*_tmp6
    _tmp37 = _tmp18*m2
    _tmp38 = _tmp5*th2_dot
    _tmp39 = lc2*m2
    _tmp40 = th1 + th2
    _tmp41 = (1/2)*math.sin(_tmp40)
    _tmp42 = _tmp39*_tmp41
    _tmp43 = _tmp30*_tmp42
    _tmp44 = _tmp42*r*th2_dot
    _tmp45 = (1/2)*_tmp35
    _tmp46 = J0*_tmp45
    _tmp47 = J1*_tmp45
    _tmp48 = J2*_tmp45
    _tmp49 = math.cos(th1)
    _tmp50 = _tmp14*l
    _tmp51 = _tmp49*_tmp50
    _tmp52 = _tmp13*th2_dot
    _tmp53 = _tmp49*l
    _tmp54 = _tmp28*_tmp53
    _tmp55 = 2*_tmp17
    _tmp56 = _tmp27*th2_dot
    _tmp57 = d0**2
    _tmp58 = l**2
    _tmp59 = _tmp58*m1
    _tmp60 = _tmp58*m2
    _tmp61 = math.cos(_tmp40)
    _tmp62 = _tmp39*_tmp61
    _tmp63 = _tmp62*l
    _tmp64 = _tmp21*_tmp45
    _tmp65 = _tmp57*m0
    _tmp66 = _tmp24*_tmp45
    _tmp67 = _tmp16*_tmp21
    _tmp68 = _tmp11*_tmp8
    _tmp69 = _tmp29*_tmp68
    _tmp70 = _tmp16*_tmp24
    _tmp71 = _tmp33*_tmp69
    _tmp72 = _tmp35*l
    _tmp73 = _tmp49*_tmp72
    _tmp74 = _tmp33*_tmp73
    _tmp75 = _tmp17*_tmp35
    _tmp76 = 2*_tmp36
    _tmp77 = _tmp53*_tmp76
    _tmp78 = _tmp21*_tmp39
    _tmp79 = _tmp41*_tmp68
    _tmp80 = _tmp24*_tmp39
    _tmp81 = _tmp61*_tmp72
    out = [-J0*_tmp36 + J1*_tmp14 + J1*_tmp2 - J1*_tmp28 - J1*_tmp36 + J2*_tmp0 + J2*_tmp14 + J2*_tmp2 - J2*_tmp28 + J2*_tmp3 - J2*_tmp36 + _tmp0*_tmp17 + _tmp0*_tmp5 + _tmp1*_tmp17 + _tmp10*m1 + _tmp10*m2 + _tmp13*_tmp15 + _tmp13*_tmp38 + _tmp14*_tmp20 + _tmp14*_tmp37 + _tmp14*_tmp5 + _tmp14*_tmp55 - _tmp15*_tmp27 + _tmp16*_tmp51 - _tmp16*_tmp54 - _tmp16*_tmp77 + _tmp17*_tmp52 - _tmp17*_tmp56 - _tmp17*_tmp76 + _tmp18*_tmp19 + _tmp19*_tmp4 + _tmp2*_tmp20 - _tmp20*_tmp28 - _tmp20*_tmp36 + _tmp20*_tmp64 + _tmp20*_tmp66 + _tmp21*_tmp23 + _tmp21*_tmp25 + _tmp21*_tmp26 + _tmp21*_tmp46 + _tmp21*_tmp47 + _tmp21*_tmp48 + _tmp21*_tmp71 + _tmp21*_tmp74 + _tmp21*_tmp75 + _tmp23*_tmp24 + _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp46 + _tmp24*_tmp47 + _tmp24*_tmp48 - _tmp24*_tmp71 + _tmp24*_tmp74 + _tmp24*_tmp75 - _tmp27*_tmp38 - _tmp28*_tmp37 - _tmp28*_tmp5 - _tmp28*_tmp55 - _tmp28*_tmp63 + _tmp3*_tmp5 - _tmp32*theta_l_dot - _tmp32*theta_r_dot + _tmp33*_tmp51 - _tmp33*_tmp54 - _tmp33*_tmp77 - _tmp34*theta_l_dot - _tmp34*theta_r_dot - _tmp35*_tmp57*_tmp7 - _tmp36*_tmp37 - _tmp36*_tmp5 - _tmp36*_tmp59 - _tmp36*_tmp60 + _tmp37*_tmp64 + _tmp37*_tmp66 - _tmp43*theta_l_dot - _tmp43*theta_r_dot - _tmp44*theta_l_dot - _tmp44*theta_r_dot + _tmp5*_tmp64 + _tmp5*_tmp66 + _tmp50*_tmp62 + _tmp52*_tmp63 - _tmp56*_tmp63 + _tmp59*_tmp64 + _tmp59*_tmp66 + _tmp60*_tmp64 + _tmp60*_tmp66 - _tmp63*_tmp76 + _tmp64*_tmp65 + _tmp65*_tmp66 + _tmp67*_tmp69 + _tmp67*_tmp73 - _tmp69*_tmp70 + _tmp7*_tmp9 + _tmp70*_tmp73 + _tmp78*_tmp79 + _tmp78*_tmp81 - _tmp79*_tmp80 + _tmp80*_tmp81, ]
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
    _, _, _, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (82)
    _tmp0 = th1_dot*th2_dot
    _tmp1 = th1_dot**2
    _tmp2 = (1/2)*_tmp1
    _tmp3 = (1/2)*th2_dot**2
    _tmp4 = lc2**2
    _tmp5 = _tmp4*m2
    _tmp6 = theta_l_dot*theta_r_dot
    _tmp7 = _tmp6*m0
    _tmp8 = r**2
    _tmp9 = (1/4)*_tmp8
    _tmp10 = _tmp6*_tmp9
    _tmp11 = 1/b
    _tmp12 = _tmp11*r
    _tmp13 = _tmp12*theta_r_dot
    _tmp14 = _tmp13*th1_dot
    _tmp15 = J2*th2_dot
    _tmp16 = l1*m2
    _tmp17 = _tmp16*lc2*np.cos(th2)
    _tmp18 = l1**2
    _tmp19 = _tmp2*m2
    _tmp20 = lc1**2*m1
    _tmp21 = theta_l_dot**2
    _tmp22 = (1/8)*_tmp8
    _tmp23 = _tmp22*m0
    _tmp24 = theta_r_dot**2
    _tmp25 = _tmp22*m1
    _tmp26 = _tmp22*m2
    _tmp27 = _tmp12*theta_l_dot
    _tmp28 = _tmp27*th1_dot
    _tmp29 = (1/2)*np.sin(th1)
    _tmp30 = r*th1_dot
    _tmp31 = _tmp29*_tmp30
    _tmp32 = _tmp16*_tmp31
    _tmp33 = lc1*m1
    _tmp34 = _tmp31*_tmp33
    _tmp35 = _tmp8/b**2
    _tmp36 = _tmp35*_tmp6
    _tmp37 = _tmp18*m2
    _tmp38 = _tmp5*th2_dot
    _tmp39 = lc2*m2
    _tmp40 = th1 + th2
    _tmp41 = (1/2)*np.sin(_tmp40)
    _tmp42 = _tmp39*_tmp41
    _tmp43 = _tmp30*_tmp42
    _tmp44 = _tmp42*r*th2_dot
    _tmp45 = (1/2)*_tmp35
    _tmp46 = J0*_tmp45
    _tmp47 = J1*_tmp45
    _tmp48 = J2*_tmp45
    _tmp49 = np.cos(th1)
    _tmp50 = _tmp14*l
    _tmp51 = _tmp49*_tmp50
    _tmp52 = _tmp13*th2_dot
    _tmp53 = _tmp49*l
    _tmp54 = _tmp28*_tmp53
    _tmp55 = 2*_tmp17
    _tmp56 = _tmp27*th2_dot
    _tmp57 = d0**2
    _tmp58 = l**2
    _tmp59 = _tmp58*m1
    _tmp60 = _tmp58*m2
    _tmp61 = np.cos(_tmp40)
    _tmp62 = _tmp39*_tmp61
    _tmp63 = _tmp62*l
    _tmp64 = _tmp21*_tmp45
    _tmp65 = _tmp57*m0
    _tmp66 = _tmp24*_tmp45
    _tmp67 = _tmp16*_tmp21
    _tmp68 = _tmp11*_tmp8
    _tmp69 = _tmp29*_tmp68
    _tmp70 = _tmp16*_tmp24
    _tmp71 = _tmp33*_tmp69
    _tmp72 = _tmp35*l
    _tmp73 = _tmp49*_tmp72
    _tmp74 = _tmp33*_tmp73
    _tmp75 = _tmp17*_tmp35
    _tmp76 = 2*_tmp36
    _tmp77 = _tmp53*_tmp76
    _tmp78 = _tmp21*_tmp39
    _tmp79 = _tmp41*_tmp68
    _tmp80 = _tmp24*_tmp39
    _tmp81 = _tmp61*_tmp72
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = -J0*_tmp36 + J1*_tmp14 + J1*_tmp2 - J1*_tmp28 - J1*_tmp36 + J2*_tmp0 + J2*_tmp14 + J2*_tmp2 - J2*_tmp28 + J2*_tmp3 - J2*_tmp36 + _tmp0*_tmp17 + _tmp0*_tmp5 + _tmp1*_tmp17 + _tmp10*m1 + _tmp10*m2 + _tmp13*_tmp15 + _tmp13*_tmp38 + _tmp14*_tmp20 + _tmp14*_tmp37 + _tmp14*_tmp5 + _tmp14*_tmp55 - _tmp15*_tmp27 + _tmp16*_tmp51 - _tmp16*_tmp54 - _tmp16*_tmp77 + _tmp17*_tmp52 - _tmp17*_tmp56 - _tmp17*_tmp76 + _tmp18*_tmp19 + _tmp19*_tmp4 + _tmp2*_tmp20 - _tmp20*_tmp28 - _tmp20*_tmp36 + _tmp20*_tmp64 + _tmp20*_tmp66 + _tmp21*_tmp23 + _tmp21*_tmp25 + _tmp21*_tmp26 + _tmp21*_tmp46 + _tmp21*_tmp47 + _tmp21*_tmp48 + _tmp21*_tmp71 + _tmp21*_tmp74 + _tmp21*_tmp75 + _tmp23*_tmp24 + _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp46 + _tmp24*_tmp47 + _tmp24*_tmp48 - _tmp24*_tmp71 + _tmp24*_tmp74 + _tmp24*_tmp75 - _tmp27*_tmp38 - _tmp28*_tmp37 - _tmp28*_tmp5 - _tmp28*_tmp55 - _tmp28*_tmp63 + _tmp3*_tmp5 - _tmp32*theta_l_dot - _tmp32*theta_r_dot + _tmp33*_tmp51 - _tmp33*_tmp54 - _tmp33*_tmp77 - _tmp34*theta_l_dot - _tmp34*theta_r_dot - _tmp35*_tmp57*_tmp7 - _tmp36*_tmp37 - _tmp36*_tmp5 - _tmp36*_tmp59 - _tmp36*_tmp60 + _tmp37*_tmp64 + _tmp37*_tmp66 - _tmp43*theta_l_dot - _tmp43*theta_r_dot - _tmp44*theta_l_dot - _tmp44*theta_r_dot + _tmp5*_tmp64 + _tmp5*_tmp66 + _tmp50*_tmp62 + _tmp52*_tmp63 - _tmp56*_tmp63 + _tmp59*_tmp64 + _tmp59*_tmp66 + _tmp60*_tmp64 + _tmp60*_tmp66 - _tmp63*_tmp76 + _tmp64*_tmp65 + _tmp65*_tmp66 + _tmp67*_tmp69 + _tmp67*_tmp73 - _tmp69*_tmp70 + _tmp7*_tmp9 + _tmp70*_tmp73 + _tmp78*_tmp79 + _tmp78*_tmp81 - _tmp79*_tmp80 + _tmp80*_tmp81
    # Total ops: 288
    return out[..., 0]


def _forward_dynamics_single(q, eta, tau, p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp6
    _tmp10 = r**2
    _tmp11 = math.sin(th1)
    _tmp12 = _tmp11*_tmp4
    _tmp13 = l1*m2
    _tmp14 = _tmp12*_tmp13
    _tmp15 = lc1*m1
    _tmp16 = _tmp12*_tmp15
    _tmp17 = th1 + th2
    _tmp18 = math.sin(_tmp17)
    _tmp19 = lc2*m2
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp20*_tmp4
    _tmp22 = 1/b**2
    _tmp23 = _tmp22*m0
    _tmp24 = _tmp22*l**2
    _tmp25 = lc1**2*m1
    _tmp26 = l1**2*m2
    _tmp27 = lc2**2*m2
    _tmp28 = math.cos(th1)
    _tmp29 = _tmp13*_tmp28
    _tmp30 = 2*_tmp22
    _tmp31 = _tmp30*l
    _tmp32 = _tmp15*_tmp28
    _tmp33 = math.cos(_tmp17)
    _tmp34 = _tmp19*_tmp33
    _tmp35 = _tmp19*l1*math.cos(th2)
    _tmp36 = 2*_tmp35
    _tmp37 = J0*_tmp22 + J1*_tmp22 + J2*_tmp22 + _tmp22*_tmp25 + _tmp22*_tmp26 + _tmp22*_tmp27 + _tmp22*_tmp36 + _tmp23*d0**2 + _tmp24*m1 + _tmp24*m2 + _tmp29*_tmp31 + _tmp31*_tmp32 + _tmp31*_tmp34
    _tmp38 = _tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp39 = _tmp10*(-_tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp40 = (1/2)*_tmp20
    _tmp41 = (1/2)*_tmp11
    _tmp42 = _tmp13*_tmp41
    _tmp43 = _tmp15*_tmp41
    _tmp44 = _tmp4*l
    _tmp45 = _tmp35*_tmp4
    _tmp46 = J2*_tmp4 + _tmp27*_tmp4 + _tmp34*_tmp44
    _tmp47 = J1*_tmp4 + _tmp25*_tmp4 + _tmp26*_tmp4 + _tmp29*_tmp44 + _tmp32*_tmp44 + 2*_tmp45 + _tmp46
    _tmp48 = -r*(_tmp40 + _tmp42 + _tmp43 + _tmp47)
    _tmp49 = _tmp45 + _tmp46
    _tmp50 = -r*(_tmp40 + _tmp49)
    _tmp51 = -_tmp40
    _tmp52 = r*(-_tmp42 - _tmp43 + _tmp47 + _tmp51)
    _tmp53 = r*(_tmp49 + _tmp51)
    _tmp54 = J2 + _tmp27
    _tmp55 = _tmp35 + _tmp54
    _tmp56 = th2_dot**2
    _tmp57 = (1/2)*_tmp34
    _tmp58 = _tmp21*l
    _tmp59 = math.sin(th2)
    _tmp60 = _tmp59*l1
    _tmp61 = _tmp19*_tmp60
    _tmp62 = _tmp4*_tmp61
    _tmp63 = _tmp58 + _tmp62
    _tmp64 = _tmp34*th2_dot
    _tmp65 = 2*th2_dot
    _tmp66 = _tmp58*_tmp65 + _tmp62*_tmp65
    _tmp67 = th1_dot**2
    _tmp68 = _tmp14*l
    _tmp69 = _tmp16*l
    _tmp70 = (1/2)*_tmp28
    _tmp71 = _tmp13*_tmp70
    _tmp72 = _tmp15*_tmp70
    _tmp73 = _tmp57 + _tmp71 + _tmp72
    _tmp74 = theta_r_dot**2
    _tmp75 = _tmp10*_tmp23*d0
    _tmp76 = _tmp10*_tmp22
    _tmp77 = _tmp76*l
    _tmp78 = _tmp77*m1
    _tmp79 = _tmp77*m2
    _tmp80 = _tmp29*_tmp76
    _tmp81 = _tmp32*_tmp76
    _tmp82 = _tmp34*_tmp76
    _tmp83 = -_tmp75 - _tmp78 - _tmp79 - _tmp80 - _tmp81 - _tmp82
    _tmp84 = _tmp5*th1_dot
    _tmp85 = _tmp29*_tmp84
    _tmp86 = _tmp32*_tmp84
    _tmp87 = _tmp34*_tmp84
    _tmp88 = _tmp5*_tmp64
    _tmp89 = _tmp31*r
    _tmp90 = _tmp89*th1_dot
    _tmp91 = _tmp11*_tmp90
    _tmp92 = _tmp13*_tmp91
    _tmp93 = _tmp15*_tmp91
    _tmp94 = _tmp20*_tmp90
    _tmp95 = _tmp20*_tmp89*th2_dot
    _tmp96 = _tmp30*_tmp61*r*th2_dot
    _tmp97 = _tmp92 + _tmp93 + _tmp94 + _tmp95 + _tmp96
    _tmp98 = _tmp85 + _tmp86 + _tmp87 + _tmp88
    _tmp99 = _tmp75*theta_r_dot + _tmp78*theta_r_dot + _tmp79*theta_r_dot + _tmp80*theta_r_dot + _tmp81*theta_r_dot + _tmp82*theta_r_dot
    _tmp100 = theta_l_dot**2
    _tmp101 = _tmp97 + _tmp98
    _tmp102 = _tmp61*_tmp65
    _tmp103 = _tmp5*theta_r_dot
    _tmp104 = _tmp11*_tmp77
    _tmp105 = _tmp104*_tmp13
    _tmp106 = 2*theta_r_dot
    _tmp107 = _tmp104*_tmp15
    _tmp108 = _tmp20*_tmp77
    _tmp109 = _tmp10*_tmp4
    _tmp110 = _tmp109*_tmp57 + _tmp109*_tmp71 + _tmp109*_tmp72
    _tmp111 = 2*_tmp60
    _tmp112 = _tmp60*_tmp76
    _tmp113 = _tmp18*_tmp77
    _tmp114 = (1/2)*_tmp109*_tmp33
    _tmp115 = _tmp112 + _tmp113
    qdot = [theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7), theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9), _tmp4*r*theta_r_dot - _tmp5*theta_l_dot, th1_dot, th2_dot, ]
    Mr = [[_tmp10*(_tmp14 + _tmp16 + _tmp21 + _tmp38), _tmp39, _tmp48, _tmp50, ], [_tmp39, _tmp10*(-_tmp14 - _tmp16 - _tmp21 + _tmp38), _tmp52, _tmp53, ], [_tmp48, _tmp52, J1 + _tmp25 + _tmp26 + _tmp36 + _tmp54, _tmp55, ], [_tmp50, _tmp53, _tmp55, _tmp54, ], ]
    Vr = [r*(_tmp56*(-_tmp57 + _tmp63) + _tmp67*(_tmp58 + _tmp68 + _tmp69 - _tmp73) + _tmp74*_tmp83 + th1_dot*(-_tmp64 + _tmp66) + theta_l_dot*(-_tmp92 - _tmp93 - _tmp94 - _tmp95 - _tmp96 + _tmp98 + _tmp99) + theta_r_dot*(-_tmp85 - _tmp86 - _tmp87 - _tmp88 + _tmp97)), r*(_tmp100*_tmp83 - _tmp101*theta_r_dot + _tmp56*(-_tmp57 - _tmp63) + _tmp67*(-_tmp58 - _tmp68 - _tmp69 - _tmp73) + th1_dot*(-_tmp64 - _tmp66) + theta_l_dot*(_tmp101 + _tmp99)), _tmp100*(_tmp10*_tmp11*_tmp22*l*l1*m2 + _tmp10*_tmp11*_tmp22*l*lc1*m1 + _tmp10*_tmp18*_tmp22*l*lc2*m2 - _tmp110) - _tmp102*_tmp103 - _tmp102*th1_dot - _tmp56*_tmp61 + _tmp74*(_tmp105 + _tmp107 + _tmp108 + _tmp110) + theta_l_dot*(-_tmp105*_tmp106 - _tmp106*_tmp107 - _tmp106*_tmp108 + 2*_tmp4*_tmp59*l1*lc2*m2*r*th2_dot), _tmp19*(_tmp100*(-_tmp114 + _tmp115) + _tmp103*_tmp111*th1_dot + _tmp60*_tmp67 + _tmp74*(_tmp114 + _tmp115) + theta_l_dot*(-_tmp106*_tmp112 - _tmp106*_tmp113 - _tmp111*_tmp84)), ]
    rhs = _sub(tau, Vr)
    _a0_0 = Mr[0][0]
    _a0_1 = Mr[0][1]
    _a0_2 = Mr[0][2]
    _a0_3 = Mr[0][3]
    _b0_0 = rhs[0]
    _a1_0 = Mr[1][0]
    _a1_1 = Mr[1][1]
    _a1_2 = Mr[1][2]
    _a1_3 = Mr[1][3]
    _b1_0 = rhs[1]
    _a2_0 = Mr[2][0]
    _a2_1 = Mr[2][1]
    _a2_2 = Mr[2][2]
    _a2_3 = Mr[2][3]
    _b2_0 = rhs[2]
    _a3_0 = Mr[3][0]
    _a3_1 = Mr[3][1]
    _a3_2 = Mr[3][2]
    _a3_3 = Mr[3][3]
    _b3_0 = rhs[3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    etad = [_inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19)), _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19)), _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25)), _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25)), ]
    out = qdot + etad
    return out


def forward_dynamics(q, eta, tau, p):
    """[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 9).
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
    _, _, phi, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (116)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp6
    _tmp10 = r**2
    _tmp11 = np.sin(th1)
    _tmp12 = _tmp11*_tmp4
    _tmp13 = l1*m2
    _tmp14 = _tmp12*_tmp13
    _tmp15 = lc1*m1
    _tmp16 = _tmp12*_tmp15
    _tmp17 = th1 + th2
    _tmp18 = np.sin(_tmp17)
    _tmp19 = lc2*m2
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp20*_tmp4
    _tmp22 = 1/b**2
    _tmp23 = _tmp22*m0
    _tmp24 = _tmp22*l**2
    _tmp25 = lc1**2*m1
    _tmp26 = l1**2*m2
    _tmp27 = lc2**2*m2
    _tmp28 = np.cos(th1)
    _tmp29 = _tmp13*_tmp28
    _tmp30 = 2*_tmp22
    _tmp31 = _tmp30*l
    _tmp32 = _tmp15*_tmp28
    _tmp33 = np.cos(_tmp17)
    _tmp34 = _tmp19*_tmp33
    _tmp35 = _tmp19*l1*np.cos(th2)
    _tmp36 = 2*_tmp35
    _tmp37 = J0*_tmp22 + J1*_tmp22 + J2*_tmp22 + _tmp22*_tmp25 + _tmp22*_tmp26 + _tmp22*_tmp27 + _tmp22*_tmp36 + _tmp23*d0**2 + _tmp24*m1 + _tmp24*m2 + _tmp29*_tmp31 + _tmp31*_tmp32 + _tmp31*_tmp34
    _tmp38 = _tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp39 = _tmp10*(-_tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp40 = (1/2)*_tmp20
    _tmp41 = (1/2)*_tmp11
    _tmp42 = _tmp13*_tmp41
    _tmp43 = _tmp15*_tmp41
    _tmp44 = _tmp4*l
    _tmp45 = _tmp35*_tmp4
    _tmp46 = J2*_tmp4 + _tmp27*_tmp4 + _tmp34*_tmp44
    _tmp47 = J1*_tmp4 + _tmp25*_tmp4 + _tmp26*_tmp4 + _tmp29*_tmp44 + _tmp32*_tmp44 + 2*_tmp45 + _tmp46
    _tmp48 = -r*(_tmp40 + _tmp42 + _tmp43 + _tmp47)
    _tmp49 = _tmp45 + _tmp46
    _tmp50 = -r*(_tmp40 + _tmp49)
    _tmp51 = -_tmp40
    _tmp52 = r*(-_tmp42 - _tmp43 + _tmp47 + _tmp51)
    _tmp53 = r*(_tmp49 + _tmp51)
    _tmp54 = J2 + _tmp27
    _tmp55 = _tmp35 + _tmp54
    _tmp56 = th2_dot**2
    _tmp57 = (1/2)*_tmp34
    _tmp58 = _tmp21*l
    _tmp59 = np.sin(th2)
    _tmp60 = _tmp59*l1
    _tmp61 = _tmp19*_tmp60
    _tmp62 = _tmp4*_tmp61
    _tmp63 = _tmp58 + _tmp62
    _tmp64 = _tmp34*th2_dot
    _tmp65 = 2*th2_dot
    _tmp66 = _tmp58*_tmp65 + _tmp62*_tmp65
    _tmp67 = th1_dot**2
    _tmp68 = _tmp14*l
    _tmp69 = _tmp16*l
    _tmp70 = (1/2)*_tmp28
    _tmp71 = _tmp13*_tmp70
    _tmp72 = _tmp15*_tmp70
    _tmp73 = _tmp57 + _tmp71 + _tmp72
    _tmp74 = theta_r_dot**2
    _tmp75 = _tmp10*_tmp23*d0
    _tmp76 = _tmp10*_tmp22
    _tmp77 = _tmp76*l
    _tmp78 = _tmp77*m1
    _tmp79 = _tmp77*m2
    _tmp80 = _tmp29*_tmp76
    _tmp81 = _tmp32*_tmp76
    _tmp82 = _tmp34*_tmp76
    _tmp83 = -_tmp75 - _tmp78 - _tmp79 - _tmp80 - _tmp81 - _tmp82
    _tmp84 = _tmp5*th1_dot
    _tmp85 = _tmp29*_tmp84
    _tmp86 = _tmp32*_tmp84
    _tmp87 = _tmp34*_tmp84
    _tmp88 = _tmp5*_tmp64
    _tmp89 = _tmp31*r
    _tmp90 = _tmp89*th1_dot
    _tmp91 = _tmp11*_tmp90
    _tmp92 = _tmp13*_tmp91
    _tmp93 = _tmp15*_tmp91
    _tmp94 = _tmp20*_tmp90
    _tmp95 = _tmp20*_tmp89*th2_dot
    _tmp96 = _tmp30*_tmp61*r*th2_dot
    _tmp97 = _tmp92 + _tmp93 + _tmp94 + _tmp95 + _tmp96
    _tmp98 = _tmp85 + _tmp86 + _tmp87 + _tmp88
    _tmp99 = _tmp75*theta_r_dot + _tmp78*theta_r_dot + _tmp79*theta_r_dot + _tmp80*theta_r_dot + _tmp81*theta_r_dot + _tmp82*theta_r_dot
    _tmp100 = theta_l_dot**2
    _tmp101 = _tmp97 + _tmp98
    _tmp102 = _tmp61*_tmp65
    _tmp103 = _tmp5*theta_r_dot
    _tmp104 = _tmp11*_tmp77
    _tmp105 = _tmp104*_tmp13
    _tmp106 = 2*theta_r_dot
    _tmp107 = _tmp104*_tmp15
    _tmp108 = _tmp20*_tmp77
    _tmp109 = _tmp10*_tmp4
    _tmp110 = _tmp109*_tmp57 + _tmp109*_tmp71 + _tmp109*_tmp72
    _tmp111 = 2*_tmp60
    _tmp112 = _tmp60*_tmp76
    _tmp113 = _tmp18*_tmp77
    _tmp114 = (1/2)*_tmp109*_tmp33
    _tmp115 = _tmp112 + _tmp113
    # Outputs
    qdot = np.zeros(_batch + (5,))
    qdot[..., 0] = theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7)
    qdot[..., 1] = theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9)
    qdot[..., 2] = _tmp4*r*theta_r_dot - _tmp5*theta_l_dot
    qdot[..., 3] = th1_dot
    qdot[..., 4] = th2_dot
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp10*(_tmp14 + _tmp16 + _tmp21 + _tmp38)
    Mr[..., 0, 1] = _tmp39
    Mr[..., 0, 2] = _tmp48
    Mr[..., 0, 3] = _tmp50
    Mr[..., 1, 0] = _tmp39
    Mr[..., 1, 1] = _tmp10*(-_tmp14 - _tmp16 - _tmp21 + _tmp38)
    Mr[..., 1, 2] = _tmp52
    Mr[..., 1, 3] = _tmp53
    Mr[..., 2, 0] = _tmp48
    Mr[..., 2, 1] = _tmp52
    Mr[..., 2, 2] = J1 + _tmp25 + _tmp26 + _tmp36 + _tmp54
    Mr[..., 2, 3] = _tmp55
    Mr[..., 3, 0] = _tmp50
    Mr[..., 3, 1] = _tmp53
    Mr[..., 3, 2] = _tmp55
    Mr[..., 3, 3] = _tmp54
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = r*(_tmp56*(-_tmp57 + _tmp63) + _tmp67*(_tmp58 + _tmp68 + _tmp69 - _tmp73) + _tmp74*_tmp83 + th1_dot*(-_tmp64 + _tmp66) + theta_l_dot*(-_tmp92 - _tmp93 - _tmp94 - _tmp95 - _tmp96 + _tmp98 + _tmp99) + theta_r_dot*(-_tmp85 - _tmp86 - _tmp87 - _tmp88 + _tmp97))
    Vr[..., 1] = r*(_tmp100*_tmp83 - _tmp101*theta_r_dot + _tmp56*(-_tmp57 - _tmp63) + _tmp67*(-_tmp58 - _tmp68 - _tmp69 - _tmp73) + th1_dot*(-_tmp64 - _tmp66) + theta_l_dot*(_tmp101 + _tmp99))
    Vr[..., 2] = _tmp100*(_tmp10*_tmp11*_tmp22*l*l1*m2 + _tmp10*_tmp11*_tmp22*l*lc1*m1 + _tmp10*_tmp18*_tmp22*l*lc2*m2 - _tmp110) - _tmp102*_tmp103 - _tmp102*th1_dot - _tmp56*_tmp61 + _tmp74*(_tmp105 + _tmp107 + _tmp108 + _tmp110) + theta_l_dot*(-_tmp105*_tmp106 - _tmp106*_tmp107 - _tmp106*_tmp108 + 2*_tmp4*_tmp59*l1*lc2*m2*r*th2_dot)
    Vr[..., 3] = _tmp19*(_tmp100*(-_tmp114 + _tmp115) + _tmp103*_tmp111*th1_dot + _tmp60*_tmp67 + _tmp74*(_tmp114 + _tmp115) + theta_l_dot*(-_tmp106*_tmp112 - _tmp106*_tmp113 - _tmp111*_tmp84))
    rhs = tau - Vr
    # etad = Mr^-1 rhs (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(Mr.reshape(_batch + (16,)))
    _b0_0, _b1_0, _b2_0, _b3_0, = _split(rhs.reshape(_batch + (4,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    etad = np.zeros(_batch + (4,))
    etad[..., 0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19))
    etad[..., 1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19))
    etad[..., 2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25))
    etad[..., 3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25))
    out = np.concatenate([qdot, etad], axis=-1)
    # Total ops: 354
    return out


def _linearizing_torque_single(q, eta, u, p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = p
    _tmp0 = r**2
    _tmp1 = 1/b
    _tmp2 = math.sin(th1)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = l1*m2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = lc1*m1
    _tmp7 = _tmp3*_tmp6
    _tmp8 = th1 + th2
    _tmp9 = math.sin(_tmp8)
    _tmp10 = lc2*m2
    _tmp11 = _tmp10*_tmp9
    _tmp12 = _tmp1*_tmp11
    _tmp13 = 1/b**2
    _tmp14 = _tmp13*m0
    _tmp15 = _tmp13*l**2
    _tmp16 = lc1**2*m1
    _tmp17 = l1**2*m2
    _tmp18 = lc2**2*m2
    _tmp19 = math.cos(th1)
    _tmp20 = _tmp19*_tmp4
    _tmp21 = 2*_tmp13
    _tmp22 = _tmp21*l
    _tmp23 = _tmp19*_tmp6
    _tmp24 = math.cos(_tmp8)
    _tmp25 = _tmp10*_tmp24
    _tmp26 = _tmp10*l1*math.cos(th2)
    _tmp27 = 2*_tmp26
    _tmp28 = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*_tmp18 + _tmp13*_tmp27 + _tmp14*d0**2 + _tmp15*m1 + _tmp15*m2 + _tmp20*_tmp22 + _tmp22*_tmp23 + _tmp22*_tmp25
    _tmp29 = _tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp30 = _tmp0*(-_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp31 = (1/2)*_tmp11
    _tmp32 = (1/2)*_tmp2
    _tmp33 = _tmp32*_tmp4
    _tmp34 = _tmp32*_tmp6
    _tmp35 = _tmp1*l
    _tmp36 = _tmp1*_tmp26
    _tmp37 = J2*_tmp1 + _tmp1*_tmp18 + _tmp25*_tmp35
    _tmp38 = J1*_tmp1 + _tmp1*_tmp16 + _tmp1*_tmp17 + _tmp20*_tmp35 + _tmp23*_tmp35 + 2*_tmp36 + _tmp37
    _tmp39 = -r*(_tmp31 + _tmp33 + _tmp34 + _tmp38)
    _tmp40 = _tmp36 + _tmp37
    _tmp41 = -r*(_tmp31 + _tmp40)
    _tmp42 = -_tmp31
    _tmp43 = r*(-_tmp33 - _tmp34 + _tmp38 + _tmp42)
    _tmp44 = r*(_tmp40 + _tmp42)
    _tmp45 = J2 + _tmp18
    _tmp46 = _tmp26 + _tmp45
    _tmp47 = th2_dot**2
    _tmp48 = (1/2)*_tmp25
    _tmp49 = _tmp12*l
    _tmp50 = math.sin(th2)
    _tmp51 = _tmp50*l1
    _tmp52 = _tmp10*_tmp51
    _tmp53 = _tmp1*_tmp52
    _tmp54 = _tmp49 + _tmp53
    _tmp55 = _tmp25*th2_dot
    _tmp56 = 2*th2_dot
    _tmp57 = _tmp49*_tmp56 + _tmp53*_tmp56
    _tmp58 = th1_dot**2
    _tmp59 = _tmp5*l
    _tmp60 = _tmp7*l
    _tmp61 = (1/2)*_tmp19
    _tmp62 = _tmp4*_tmp61
    _tmp63 = _tmp6*_tmp61
    _tmp64 = _tmp48 + _tmp62 + _tmp63
    _tmp65 = theta_r_dot**2
    _tmp66 = _tmp0*_tmp14*d0
    _tmp67 = _tmp0*_tmp13
    _tmp68 = _tmp67*l
    _tmp69 = _tmp68*m1
    _tmp70 = _tmp68*m2
    _tmp71 = _tmp20*_tmp67
    _tmp72 = _tmp23*_tmp67
    _tmp73 = _tmp25*_tmp67
    _tmp74 = -_tmp66 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73
    _tmp75 = _tmp1*r
    _tmp76 = _tmp75*th1_dot
    _tmp77 = _tmp20*_tmp76
    _tmp78 = _tmp23*_tmp76
    _tmp79 = _tmp25*_tmp76
    _tmp80 = _tmp55*_tmp75
    _tmp81 = _tmp22*r
    _tmp82 = _tmp81*th1_dot
    _tmp83 = _tmp2*_tmp82
    _tmp84 = _tmp4*_tmp83
    _tmp85 = _tmp6*_tmp83
    _tmp86 = _tmp11*_tmp82
    _tmp87 = _tmp11*_tmp81*th2_dot
    _tmp88 = r*th2_dot
    _tmp89 = _tmp21*_tmp52*_tmp88
    _tmp90 = _tmp84 + _tmp85 + _tmp86 + _tmp87 + _tmp89
    _tmp91 = _tmp77 + _tmp78 + _tmp79 + _tmp80
    _tmp92 = _tmp66*theta_r_dot + _tmp69*theta_r_dot + _tmp70*theta_r_dot + _tmp71*theta_r_dot + _tmp72*theta_r_dot + _tmp73*theta_r_dot
    _tmp93 = theta_l_dot**2
    _tmp94 = _tmp90 + _tmp91
    _tmp95 = 2*theta_r_dot
    _tmp96 = _tmp2*_tmp68
    _tmp97 = _tmp4*_tmp96
    _tmp98 = _tmp6*_tmp96
    _tmp99 = _tmp11*_tmp68
    _tmp100 = _tmp0*_tmp1
    _tmp101 = _tmp100*_tmp48 + _tmp100*_tmp62 + _tmp100*_tmp63
    _tmp102 = _tmp51*_tmp76
    _tmp103 = _tmp51*_tmp67
    _tmp104 = _tmp68*_tmp9
    _tmp105 = (1/2)*_tmp100*_tmp24
    _tmp106 = _tmp103 + _tmp104
    Mr = [[_tmp0*(_tmp12 + _tmp29 + _tmp5 + _tmp7), _tmp30, _tmp39, _tmp41, ], [_tmp30, _tmp0*(-_tmp12 + _tmp29 - _tmp5 - _tmp7), _tmp43, _tmp44, ], [_tmp39, _tmp43, J1 + _tmp16 + _tmp17 + _tmp27 + _tmp45, _tmp46, ], [_tmp41, _tmp44, _tmp46, _tmp45, ], ]
    Vr = [r*(_tmp47*(-_tmp48 + _tmp54) + _tmp58*(_tmp49 + _tmp59 + _tmp60 - _tmp64) + _tmp65*_tmp74 + th1_dot*(-_tmp55 + _tmp57) + theta_l_dot*(-_tmp84 - _tmp85 - _tmp86 - _tmp87 - _tmp89 + _tmp91 + _tmp92) + theta_r_dot*(-_tmp77 - _tmp78 - _tmp79 - _tmp80 + _tmp90)), r*(_tmp47*(-_tmp48 - _tmp54) + _tmp58*(-_tmp49 - _tmp59 - _tmp60 - _tmp64) + _tmp74*_tmp93 - _tmp94*theta_r_dot + th1_dot*(-_tmp55 - _tmp57) + theta_l_dot*(_tmp92 + _tmp94)), -_tmp47*_tmp52 - _tmp52*_tmp56*th1_dot - _tmp53*_tmp88*_tmp95 + _tmp65*(_tmp101 + _tmp97 + _tmp98 + _tmp99) + _tmp93*(_tmp0*_tmp13*_tmp2*l*l1*m2 + _tmp0*_tmp13*_tmp2*l*lc1*m1 + _tmp0*_tmp13*_tmp9*l*lc2*m2 - _tmp101) + theta_l_dot*(2*_tmp1*_tmp50*l1*lc2*m2*r*th2_dot - _tmp95*_tmp97 - _tmp95*_tmp98 - _tmp95*_tmp99), _tmp10*(_tmp102*_tmp95 + _tmp51*_tmp58 + _tmp65*(_tmp105 + _tmp106) + _tmp93*(-_tmp105 + _tmp106) + theta_l_dot*(-2*_tmp102 - _tmp103*_tmp95 - _tmp104*_tmp95)), ]
    Mu = _matvec(Mr, u)
    out = _add(Mu, Vr)
    return out


def linearizing_torque(q, eta, u, p):
    """Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 4).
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
    _, _, _, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (107)
    _tmp0 = r**2
    _tmp1 = 1/b
    _tmp2 = np.sin(th1)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = l1*m2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = lc1*m1
    _tmp7 = _tmp3*_tmp6
    _tmp8 = th1 + th2
    _tmp9 = np.sin(_tmp8)
    _tmp10 = lc2*m2
    _tmp11 = _tmp10*_tmp9
    _tmp12 = _tmp1*_tmp11
    _tmp13 = 1/b**2
    _tmp14 = _tmp13*m0
    _tmp15 = _tmp13*l**2
    _tmp16 = lc1**2*m1
    _tmp17 = l1**2*m2
    _tmp18 = lc2**2*m2
    _tmp19 = np.cos(th1)
    _tmp20 = _tmp19*_tmp4
    _tmp21 = 2*_tmp13
    _tmp22 = _tmp21*l
    _tmp23 = _tmp19*_tmp6
    _tmp24 = np.cos(_tmp8)
    _tmp25 = _tmp10*_tmp24
    _tmp26 = _tmp10*l1*np.cos(th2)
    _tmp27 = 2*_tmp26
    _tmp28 = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*_tmp18 + _tmp13*_tmp27 + _tmp14*d0**2 + _tmp15*m1 + _tmp15*m2 + _tmp20*_tmp22 + _tmp22*_tmp23 + _tmp22*_tmp25
    _tmp29 = _tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp30 = _tmp0*(-_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp31 = (1/2)*_tmp11
    _tmp32 = (1/2)*_tmp2
    _tmp33 = _tmp32*_tmp4
    _tmp34 = _tmp32*_tmp6
    _tmp35 = _tmp1*l
    _tmp36 = _tmp1*_tmp26
    _tmp37 = J2*_tmp1 + _tmp1*_tmp18 + _tmp25*_tmp35
    _tmp38 = J1*_tmp1 + _tmp1*_tmp16 + _tmp1*_tmp17 + _tmp20*_tmp35 + _tmp23*_tmp35 + 2*_tmp36 + _tmp37
    _tmp39 = -r*(_tmp31 + _tmp33 + _tmp34 + _tmp38)
    _tmp40 = _tmp36 + _tmp37
    _tmp41 = -r*(_tmp31 + _tmp40)
    _tmp42 = -_tmp31
    _tmp43 = r*(-_tmp33 - _tmp34 + _tmp38 + _tmp42)
    _tmp44 = r*(_tmp40 + _tmp42)
    _tmp45 = J2 + _tmp18
    _tmp46 = _tmp26 + _tmp45
    _tmp47 = th2_dot**2
    _tmp48 = (1/2)*_tmp25
    _tmp49 = _tmp12*l
    _tmp50 = np.sin(th2)
    _tmp51 = _tmp50*l1
    _tmp52 = _tmp10*_tmp51
    _tmp53 = _tmp1*_tmp52
    _tmp54 = _tmp49 + _tmp53
    _tmp55 = _tmp25*th2_dot
    _tmp56 = 2*th2_dot
    _tmp57 = _tmp49*_tmp56 + _tmp53*_tmp56
    _tmp58 = th1_dot**2
    _tmp59 = _tmp5*l
    _tmp60 = _tmp7*l
    _tmp61 = (1/2)*_tmp19
    _tmp62 = _tmp4*_tmp61
    _tmp63 = _tmp6*_tmp61
    _tmp64 = _tmp48 + _tmp62 + _tmp63
    _tmp65 = theta_r_dot**2
    _tmp66 = _tmp0*_tmp14*d0
    _tmp67 = _tmp0*_tmp13
    _tmp68 = _tmp67*l
    _tmp69 = _tmp68*m1
    _tmp70 = _tmp68*m2
    _tmp71 = _tmp20*_tmp67
    _tmp72 = _tmp23*_tmp67
    _tmp73 = _tmp25*_tmp67
    _tmp74 = -_tmp66 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73
    _tmp75 = _tmp1*r
    _tmp76 = _tmp75*th1_dot
    _tmp77 = _tmp20*_tmp76
    _tmp78 = _tmp23*_tmp76
    _tmp79 = _tmp25*_tmp76
    _tmp80 = _tmp55*_tmp75
    _tmp81 = _tmp22*r
    _tmp82 = _tmp81*th1_dot
    _tmp83 = _tmp2*_tmp82
    _tmp84 = _tmp4*_tmp83
    _tmp85 = _tmp6*_tmp83
    _tmp86 = _tmp11*_tmp82
    _tmp87 = _tmp11*_tmp81*th2_dot
    _tmp88 = r*th2_dot
    _tmp89 = _tmp21*_tmp52*_tmp88
    _tmp90 = _tmp84 + _tmp85 + _tmp86 + _tmp87 + _tmp89
    _tmp91 = _tmp77 + _tmp78 + _tmp79 + _tmp80
    _tmp92 = _tmp66*theta_r_dot + _tmp69*theta_r_dot + _tmp70*theta_r_dot + _tmp71*theta_r_dot + _tmp72*theta_r_dot + _tmp73*theta_r_dot
    _tmp93 = theta_l_dot**2
    _tmp94 = _tmp90 + _tmp91
    _tmp95 = 2*theta_r_dot
    _tmp96 = _tmp2*_tmp68
    _tmp97 = _tmp4*_tmp96
    _tmp98 = _tmp6*_tmp96
    _tmp99 = _tmp11*_tmp68
    _tmp100 = _tmp0*_tmp1
    _tmp101 = _tmp100*_tmp48 + _tmp100*_tmp62 + _tmp100*_tmp63
    _tmp102 = _tmp51*_tmp76
    _tmp103 = _tmp51*_tmp67
    _tmp104 = _tmp68*_tmp9
    _tmp105 = (1/2)*_tmp100*_tmp24
    _tmp106 = _tmp103 + _tmp104
    # Outputs
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp0*(_tmp12 + _tmp29 + _tmp5 + _tmp7)
    Mr[..., 0, 1] = _tmp30
    Mr[..., 0, 2] = _tmp39
    Mr[..., 0, 3] = _tmp41
    Mr[..., 1, 0] = _tmp30
    Mr[..., 1, 1] = _tmp0*(-_tmp12 + _tmp29 - _tmp5 - _tmp7)
    Mr[..., 1, 2] = _tmp43
    Mr[..., 1, 3] = _tmp44
    Mr[..., 2, 0] = _tmp39
    Mr[..., 2, 1] = _tmp43
    Mr[..., 2, 2] = J1 + _tmp16 + _tmp17 + _tmp27 + _tmp45
    Mr[..., 2, 3] = _tmp46
    Mr[..., 3, 0] = _tmp41
    Mr[..., 3, 1] = _tmp44
    Mr[..., 3, 2] = _tmp46
    Mr[..., 3, 3] = _tmp45
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = r*(_tmp47*(-_tmp48 + _tmp54) + _tmp58*(_tmp49 + _tmp59 + _tmp60 - _tmp64) + _tmp65*_tmp74 + th1_dot*(-_tmp55 + _tmp57) + theta_l_dot*(-_tmp84 - _tmp85 - _tmp86 - _tmp87 - _tmp89 + _tmp91 + _tmp92) + theta_r_dot*(-_tmp77 - _tmp78 - _tmp79 - _tmp80 + _tmp90))
    Vr[..., 1] = r*(_tmp47*(-_tmp48 - _tmp54) + _tmp58*(-_tmp49 - _tmp59 - _tmp60 - _tmp64) + _tmp74*_tmp93 - _tmp94*theta_r_dot + th1_dot*(-_tmp55 - _tmp57) + theta_l_dot*(_tmp92 + _tmp94))
    Vr[..., 2] = -_tmp47*_tmp52 - _tmp52*_tmp56*th1_dot - _tmp53*_tmp88*_tmp95 + _tmp65*(_tmp101 + _tmp97 + _tmp98 + _tmp99) + _tmp93*(_tmp0*_tmp13*_tmp2*l*l1*m2 + _tmp0*_tmp13*_tmp2*l*lc1*m1 + _tmp0*_tmp13*_tmp9*l*lc2*m2 - _tmp101) + theta_l_dot*(2*_tmp1*_tmp50*l1*lc2*m2*r*th2_dot - _tmp95*_tmp97 - _tmp95*_tmp98 - _tmp95*_tmp99)
    Vr[..., 3] = _tmp10*(_tmp102*_tmp95 + _tmp51*_tmp58 + _tmp65*(_tmp105 + _tmp106) + _tmp93*(-_tmp105 + _tmp106) + theta_l_dot*(-2*_tmp102 - _tmp103*_tmp95 - _tmp104*_tmp95))
    Mu = np.matmul(Mr, u[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 331
    return out


def _platform_output_single(q, eta, p):
    """platform_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, _, _, = q
    theta_l_dot, theta_r_dot, _, _, = eta
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = l/b
    _tmp4 = _tmp2*_tmp3
    _tmp5 = (1/2)*_tmp2
    _tmp6 = _tmp0*_tmp3
    out = [x_F, y_F, r*(_tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp4*theta_l_dot - _tmp4*theta_r_dot), r*(_tmp5*theta_l_dot + _tmp5*theta_r_dot - _tmp6*theta_l_dot + _tmp6*theta_r_dot), ]
    return out


def platform_output(q, eta, p):
    """Platform map [x_F', y_F'] from the wheel rates: outputs and derivatives below r.

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_output_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    x_F, y_F, phi, _, _, = _split(q)
    theta_l_dot, theta_r_dot, _, _, = _split(eta)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (7)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = l/b
    _tmp4 = _tmp2*_tmp3
    _tmp5 = (1/2)*_tmp2
    _tmp6 = _tmp0*_tmp3
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = x_F
    out[..., 1] = y_F
    out[..., 2] = r*(_tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp4*theta_l_dot - _tmp4*theta_r_dot)
    out[..., 3] = r*(_tmp5*theta_l_dot + _tmp5*theta_r_dot - _tmp6*theta_l_dot + _tmp6*theta_r_dot)
    # Total ops: 23
    return out


def _platform_decoupling_single(q, eta, p):
    """platform_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = l/b
    _tmp4 = _tmp2*_tmp3
    _tmp5 = (1/2)*_tmp2
    _tmp6 = _tmp0*_tmp3
    out = [[r*(_tmp1 + _tmp4), r*(_tmp1 - _tmp4), ], [r*(_tmp5 - _tmp6), r*(_tmp5 + _tmp6), ], ]
    return out


def platform_decoupling(q, eta, p):
    """Decoupling matrix Phi (platform).

    Returns shape (..., 2, 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_decoupling_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, phi, _, _, = _split(q)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (7)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = l/b
    _tmp4 = _tmp2*_tmp3
    _tmp5 = (1/2)*_tmp2
    _tmp6 = _tmp0*_tmp3
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = r*(_tmp1 + _tmp4)
    out[..., 0, 1] = r*(_tmp1 - _tmp4)
    out[..., 1, 0] = r*(_tmp5 - _tmp6)
    out[..., 1, 1] = r*(_tmp5 + _tmp6)
    # Total ops: 15
    return out


def _platform_drift_single(q, eta, p):
    """platform_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    theta_l_dot, theta_r_dot, _, _, = eta
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = p
    _tmp0 = 1/b
    _tmp1 = _tmp0*theta_l_dot
    _tmp2 = r**2
    _tmp3 = math.sin(phi)
    _tmp4 = (1/2)*_tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = _tmp0*theta_r_dot
    _tmp7 = _tmp0*_tmp5*l*theta_l_dot - _tmp4*theta_l_dot - _tmp4*theta_r_dot - _tmp5*_tmp6*l
    _tmp8 = (1/2)*_tmp5
    _tmp9 = _tmp3*l
    _tmp10 = _tmp1*_tmp9 - _tmp6*_tmp9 + _tmp8*theta_l_dot + _tmp8*theta_r_dot
    out = [_tmp0*_tmp2*_tmp7*theta_r_dot - _tmp1*_tmp2*_tmp7, _tmp0*_tmp10*_tmp2*theta_r_dot - _tmp1*_tmp10*_tmp2, ]
    return out


def platform_drift(q, eta, p):
    """Drift of y^(r) = drift + Phi u (platform).

    Returns shape (..., 2).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_drift_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, phi, _, _, = _split(q)
    theta_l_dot, theta_r_dot, _, _, = _split(eta)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (11)
    _tmp0 = 1/b
    _tmp1 = _tmp0*theta_l_dot
    _tmp2 = r**2
    _tmp3 = np.sin(phi)
    _tmp4 = (1/2)*_tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = _tmp0*theta_r_dot
    _tmp7 = _tmp0*_tmp5*l*theta_l_dot - _tmp4*theta_l_dot - _tmp4*theta_r_dot - _tmp5*_tmp6*l
    _tmp8 = (1/2)*_tmp5
    _tmp9 = _tmp3*l
    _tmp10 = _tmp1*_tmp9 - _tmp6*_tmp9 + _tmp8*theta_l_dot + _tmp8*theta_r_dot
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = _tmp0*_tmp2*_tmp7*theta_r_dot - _tmp1*_tmp2*_tmp7
    out[..., 1] = _tmp0*_tmp10*_tmp2*theta_r_dot - _tmp1*_tmp10*_tmp2
    # Total ops: 38
    return out


def _platform_det_decoupling_single(q, eta, p):
    """platform_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = p
    out = [l*r**2/b, ]
    return out


def platform_det_decoupling(q, eta, p):
    """Det Phi (platform).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_decoupling_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = l*r**2/b
    # Total ops: 3
    return out[..., 0]


def _platform_det_factors_single(q, eta, p):
    """platform_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = p
    out = [l, r, b, ]
    return out


def platform_det_factors(q, eta, p):
    """Factors of det Phi (platform), ordered as the manifest's singular_set.

    Returns shape (..., 3).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_factors_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = l
    out[..., 1] = r
    out[..., 2] = b
    # Total ops: 0
    return out


def _platform_det_factors_D_q_single(q, eta, p):
    """platform_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    out = [[0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], ]
    return out


def platform_det_factors_D_q(q, eta, p):
    """Jacobian of the det Phi factors (platform) with respect to q.

    Returns shape (..., 3, 5).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_factors_D_q_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (3, 5))
    # Total ops: 0
    return out


def _task_output_single(q, eta, p):
    """task_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = math.sin(_tmp0)
    _tmp5 = _tmp4*l1
    _tmp6 = math.sin(_tmp2)
    _tmp7 = _tmp6*l2
    _tmp8 = math.cos(phi)
    _tmp9 = (1/2)*_tmp8
    _tmp10 = math.sin(phi)
    _tmp11 = 1/b
    _tmp12 = _tmp11*l
    _tmp13 = _tmp10*_tmp12
    _tmp14 = _tmp13*theta_r_dot
    _tmp15 = (1/2)*_tmp10
    _tmp16 = _tmp15*theta_l_dot
    _tmp17 = _tmp15*theta_r_dot
    _tmp18 = _tmp12*_tmp8
    _tmp19 = _tmp18*theta_r_dot
    _tmp20 = _tmp18*theta_l_dot
    _tmp21 = _tmp11*r
    _tmp22 = _tmp21*theta_r_dot
    _tmp23 = _tmp21*theta_l_dot
    out = [x_F, y_F, _tmp1 + _tmp3 + x_F, _tmp5 + _tmp7 + y_F, r*(_tmp13*theta_l_dot - _tmp14 + _tmp9*theta_l_dot + _tmp9*theta_r_dot), r*(_tmp16 + _tmp17 + _tmp19 - _tmp20), _tmp10*_tmp11*l*r*theta_l_dot + _tmp11*_tmp4*l1*r*theta_l_dot + _tmp11*_tmp6*l2*r*theta_l_dot - _tmp14*r - _tmp22*_tmp5 - _tmp22*_tmp7 - _tmp5*th1_dot - _tmp7*th1_dot - _tmp7*th2_dot + (1/2)*_tmp8*r*theta_l_dot + (1/2)*_tmp8*r*theta_r_dot, _tmp1*_tmp22 - _tmp1*_tmp23 + _tmp1*th1_dot + _tmp16*r + _tmp17*r + _tmp19*r - _tmp20*r + _tmp22*_tmp3 - _tmp23*_tmp3 + _tmp3*th1_dot + _tmp3*th2_dot, ]
    return out


def task_output(q, eta, p):
    """Mount point F and end effector E, x = [x_F, y_F, x_E, y_E]: outputs and derivatives below r.

    Returns shape (..., 8).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_output_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    x_F, y_F, phi, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (24)
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = np.sin(_tmp0)
    _tmp5 = _tmp4*l1
    _tmp6 = np.sin(_tmp2)
    _tmp7 = _tmp6*l2
    _tmp8 = np.cos(phi)
    _tmp9 = (1/2)*_tmp8
    _tmp10 = np.sin(phi)
    _tmp11 = 1/b
    _tmp12 = _tmp11*l
    _tmp13 = _tmp10*_tmp12
    _tmp14 = _tmp13*theta_r_dot
    _tmp15 = (1/2)*_tmp10
    _tmp16 = _tmp15*theta_l_dot
    _tmp17 = _tmp15*theta_r_dot
    _tmp18 = _tmp12*_tmp8
    _tmp19 = _tmp18*theta_r_dot
    _tmp20 = _tmp18*theta_l_dot
    _tmp21 = _tmp11*r
    _tmp22 = _tmp21*theta_r_dot
    _tmp23 = _tmp21*theta_l_dot
    # Outputs
    out = np.zeros(_batch + (8,))
    out[..., 0] = x_F
    out[..., 1] = y_F
    out[..., 2] = _tmp1 + _tmp3 + x_F
    out[..., 3] = _tmp5 + _tmp7 + y_F
    out[..., 4] = r*(_tmp13*theta_l_dot - _tmp14 + _tmp9*theta_l_dot + _tmp9*theta_r_dot)
    out[..., 5] = r*(_tmp16 + _tmp17 + _tmp19 - _tmp20)
    out[..., 6] = _tmp10*_tmp11*l*r*theta_l_dot + _tmp11*_tmp4*l1*r*theta_l_dot + _tmp11*_tmp6*l2*r*theta_l_dot - _tmp14*r - _tmp22*_tmp5 - _tmp22*_tmp7 - _tmp5*th1_dot - _tmp7*th1_dot - _tmp7*th2_dot + (1/2)*_tmp8*r*theta_l_dot + (1/2)*_tmp8*r*theta_r_dot
    out[..., 7] = _tmp1*_tmp22 - _tmp1*_tmp23 + _tmp1*th1_dot + _tmp16*r + _tmp17*r + _tmp19*r - _tmp20*r + _tmp22*_tmp3 - _tmp23*_tmp3 + _tmp3*th1_dot + _tmp3*th2_dot
    # Total ops: 96
    return out


def _task_decoupling_single(q, eta, p):
    """task_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = _tmp7 + _tmp8
    _tmp10 = phi + th1
    _tmp11 = l1*math.sin(_tmp10)
    _tmp12 = _tmp10 + th2
    _tmp13 = l2*math.sin(_tmp12)
    _tmp14 = _tmp11*_tmp3 + _tmp13*_tmp3
    _tmp15 = l1*math.cos(_tmp10)
    _tmp16 = l2*math.cos(_tmp12)
    _tmp17 = _tmp15*_tmp3 + _tmp16*_tmp3
    out = [[_tmp6*r, r*(_tmp1 - _tmp5), 0, 0, ], [r*(_tmp7 - _tmp8), _tmp9*r, 0, 0, ], [r*(_tmp14 + _tmp6), r*((1/2)*_tmp0 - _tmp14 - _tmp5), -_tmp11 - _tmp13, -_tmp13, ], [r*(-_tmp17 + (1/2)*_tmp2 - _tmp8), r*(_tmp17 + _tmp9), _tmp15 + _tmp16, _tmp16, ], ]
    return out


def task_decoupling(q, eta, p):
    """Decoupling matrix Phi (task).

    Returns shape (..., 4, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_decoupling_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, phi, th1, th2, = _split(q)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (18)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = _tmp7 + _tmp8
    _tmp10 = phi + th1
    _tmp11 = l1*np.sin(_tmp10)
    _tmp12 = _tmp10 + th2
    _tmp13 = l2*np.sin(_tmp12)
    _tmp14 = _tmp11*_tmp3 + _tmp13*_tmp3
    _tmp15 = l1*np.cos(_tmp10)
    _tmp16 = l2*np.cos(_tmp12)
    _tmp17 = _tmp15*_tmp3 + _tmp16*_tmp3
    # Outputs
    out = np.zeros(_batch + (4, 4))
    out[..., 0, 0] = _tmp6*r
    out[..., 0, 1] = r*(_tmp1 - _tmp5)
    out[..., 1, 0] = r*(_tmp7 - _tmp8)
    out[..., 1, 1] = _tmp9*r
    out[..., 2, 0] = r*(_tmp14 + _tmp6)
    out[..., 2, 1] = r*((1/2)*_tmp0 - _tmp14 - _tmp5)
    out[..., 2, 2] = -_tmp11 - _tmp13
    out[..., 2, 3] = -_tmp13
    out[..., 3, 0] = r*(-_tmp17 + (1/2)*_tmp2 - _tmp8)
    out[..., 3, 1] = r*(_tmp17 + _tmp9)
    out[..., 3, 2] = _tmp15 + _tmp16
    out[..., 3, 3] = _tmp16
    # Total ops: 48
    return out


def _task_drift_single(q, eta, p):
    """task_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = p
    _tmp0 = 1/b
    _tmp1 = _tmp0*theta_l_dot
    _tmp2 = r**2
    _tmp3 = math.sin(phi)
    _tmp4 = (1/2)*_tmp3
    _tmp5 = _tmp4*theta_l_dot
    _tmp6 = _tmp4*theta_r_dot
    _tmp7 = math.cos(phi)
    _tmp8 = _tmp0*theta_r_dot
    _tmp9 = _tmp7*_tmp8*l
    _tmp10 = _tmp0*_tmp7*l*theta_l_dot - _tmp5 - _tmp6 - _tmp9
    _tmp11 = (1/2)*_tmp7
    _tmp12 = _tmp3*l
    _tmp13 = _tmp12*_tmp8
    _tmp14 = _tmp1*_tmp12 + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp13
    _tmp15 = phi + th1
    _tmp16 = _tmp15 + th2
    _tmp17 = math.cos(_tmp16)
    _tmp18 = _tmp17*l2
    _tmp19 = _tmp8*r
    _tmp20 = -_tmp0*_tmp17*l2*r*theta_l_dot + _tmp18*_tmp19 + _tmp18*th1_dot + _tmp18*th2_dot
    _tmp21 = math.cos(_tmp15)
    _tmp22 = l1*th1_dot
    _tmp23 = -_tmp0*_tmp21*l1*r*theta_l_dot + _tmp19*_tmp21*l1 + _tmp20 + _tmp21*_tmp22
    _tmp24 = r*(_tmp0*_tmp7*l*r*theta_l_dot - _tmp23 - _tmp5*r - _tmp6*r - _tmp9*r)
    _tmp25 = math.sin(_tmp16)
    _tmp26 = _tmp25*l2
    _tmp27 = -_tmp0*_tmp25*l2*r*theta_l_dot + _tmp19*_tmp26 + _tmp26*th1_dot + _tmp26*th2_dot
    _tmp28 = math.sin(_tmp15)
    _tmp29 = -_tmp0*_tmp28*l1*r*theta_l_dot + _tmp19*_tmp28*l1 + _tmp22*_tmp28 + _tmp27
    _tmp30 = r*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp13*r - _tmp29 + (1/2)*_tmp7*r*theta_l_dot + (1/2)*_tmp7*r*theta_r_dot)
    out = [_tmp0*_tmp10*_tmp2*theta_r_dot - _tmp1*_tmp10*_tmp2, _tmp0*_tmp14*_tmp2*theta_r_dot - _tmp1*_tmp14*_tmp2, -_tmp1*_tmp24 - _tmp20*th2_dot - _tmp23*th1_dot + _tmp24*_tmp8, -_tmp1*_tmp30 - _tmp27*th2_dot - _tmp29*th1_dot + _tmp30*_tmp8, ]
    return out


def task_drift(q, eta, p):
    """Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_drift_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, phi, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (31)
    _tmp0 = 1/b
    _tmp1 = _tmp0*theta_l_dot
    _tmp2 = r**2
    _tmp3 = np.sin(phi)
    _tmp4 = (1/2)*_tmp3
    _tmp5 = _tmp4*theta_l_dot
    _tmp6 = _tmp4*theta_r_dot
    _tmp7 = np.cos(phi)
    _tmp8 = _tmp0*theta_r_dot
    _tmp9 = _tmp7*_tmp8*l
    _tmp10 = _tmp0*_tmp7*l*theta_l_dot - _tmp5 - _tmp6 - _tmp9
    _tmp11 = (1/2)*_tmp7
    _tmp12 = _tmp3*l
    _tmp13 = _tmp12*_tmp8
    _tmp14 = _tmp1*_tmp12 + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp13
    _tmp15 = phi + th1
    _tmp16 = _tmp15 + th2
    _tmp17 = np.cos(_tmp16)
    _tmp18 = _tmp17*l2
    _tmp19 = _tmp8*r
    _tmp20 = -_tmp0*_tmp17*l2*r*theta_l_dot + _tmp18*_tmp19 + _tmp18*th1_dot + _tmp18*th2_dot
    _tmp21 = np.cos(_tmp15)
    _tmp22 = l1*th1_dot
    _tmp23 = -_tmp0*_tmp21*l1*r*theta_l_dot + _tmp19*_tmp21*l1 + _tmp20 + _tmp21*_tmp22
    _tmp24 = r*(_tmp0*_tmp7*l*r*theta_l_dot - _tmp23 - _tmp5*r - _tmp6*r - _tmp9*r)
    _tmp25 = np.sin(_tmp16)
    _tmp26 = _tmp25*l2
    _tmp27 = -_tmp0*_tmp25*l2*r*theta_l_dot + _tmp19*_tmp26 + _tmp26*th1_dot + _tmp26*th2_dot
    _tmp28 = np.sin(_tmp15)
    _tmp29 = -_tmp0*_tmp28*l1*r*theta_l_dot + _tmp19*_tmp28*l1 + _tmp22*_tmp28 + _tmp27
    _tmp30 = r*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp13*r - _tmp29 + (1/2)*_tmp7*r*theta_l_dot + (1/2)*_tmp7*r*theta_r_dot)
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = _tmp0*_tmp10*_tmp2*theta_r_dot - _tmp1*_tmp10*_tmp2
    out[..., 1] = _tmp0*_tmp14*_tmp2*theta_r_dot - _tmp1*_tmp14*_tmp2
    out[..., 2] = -_tmp1*_tmp24 - _tmp20*th2_dot - _tmp23*th1_dot + _tmp24*_tmp8
    out[..., 3] = -_tmp1*_tmp30 - _tmp27*th2_dot - _tmp29*th1_dot + _tmp30*_tmp8
    # Total ops: 130
    return out


def _task_det_decoupling_single(q, eta, p):
    """task_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = p
    out = [l*l1*l2*r**2*math.sin(th2)/b, ]
    return out


def task_det_decoupling(q, eta, p):
    """Det Phi (task).

    Returns shape (...).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_decoupling_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, th2, = _split(q)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = l*l1*l2*r**2*np.sin(th2)/b
    # Total ops: 7
    return out[..., 0]


def _task_det_factors_single(q, eta, p):
    """task_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = p
    out = [l, l1, l2, math.sin(th2), r, b, ]
    return out


def task_det_factors(q, eta, p):
    """Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 6).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_factors_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, th2, = _split(q)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (6,))
    out[..., 0] = l
    out[..., 1] = l1
    out[..., 2] = l2
    out[..., 3] = np.sin(th2)
    out[..., 4] = r
    out[..., 5] = b
    # Total ops: 1
    return out


def _task_det_factors_D_q_single(q, eta, p):
    """task_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = q
    out = [[0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, math.cos(th2), ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], ]
    return out


def task_det_factors_D_q(q, eta, p):
    """Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 6, 5).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_factors_D_q_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, _, _, th2, = _split(q)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (6, 5))
    out[..., 3, 4] = np.cos(th2)
    # Total ops: 1
    return out


def _task_tracking_terms_single(q, eta, p):
    """task_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = math.sin(_tmp0)
    _tmp6 = _tmp5*l1
    _tmp7 = math.sin(_tmp2)
    _tmp8 = _tmp7*l2
    _tmp9 = _tmp6 + _tmp8
    _tmp10 = math.cos(phi)
    _tmp11 = (1/2)*_tmp10
    _tmp12 = math.sin(phi)
    _tmp13 = 1/b
    _tmp14 = _tmp13*l
    _tmp15 = _tmp12*_tmp14
    _tmp16 = _tmp15*theta_r_dot
    _tmp17 = _tmp11*theta_l_dot + _tmp11*theta_r_dot + _tmp15*theta_l_dot - _tmp16
    _tmp18 = (1/2)*_tmp12
    _tmp19 = _tmp18*theta_l_dot
    _tmp20 = _tmp18*theta_r_dot
    _tmp21 = _tmp10*_tmp14
    _tmp22 = _tmp21*theta_r_dot
    _tmp23 = _tmp21*theta_l_dot
    _tmp24 = _tmp19 + _tmp20 + _tmp22 - _tmp23
    _tmp25 = _tmp13*_tmp6
    _tmp26 = r*theta_r_dot
    _tmp27 = _tmp13*_tmp8
    _tmp28 = -_tmp13*_tmp7*l2*r*theta_l_dot + _tmp26*_tmp27 + _tmp8*th1_dot + _tmp8*th2_dot
    _tmp29 = -_tmp13*_tmp5*l1*r*theta_l_dot + _tmp25*_tmp26 + _tmp28 + _tmp6*th1_dot
    _tmp30 = (1/2)*_tmp10*r*theta_l_dot + (1/2)*_tmp10*r*theta_r_dot + _tmp12*_tmp13*l*r*theta_l_dot - _tmp16*r - _tmp29
    _tmp31 = _tmp1*_tmp13
    _tmp32 = r*theta_l_dot
    _tmp33 = _tmp13*_tmp3
    _tmp34 = _tmp26*_tmp33 + _tmp3*th1_dot + _tmp3*th2_dot - _tmp32*_tmp33
    _tmp35 = _tmp1*th1_dot + _tmp26*_tmp31 - _tmp31*_tmp32 + _tmp34
    _tmp36 = _tmp19*r + _tmp20*r + _tmp22*r - _tmp23*r + _tmp35
    _tmp37 = _tmp11 + _tmp15
    _tmp38 = _tmp18 + _tmp21
    _tmp39 = _tmp25 + _tmp27
    _tmp40 = _tmp31 + _tmp33
    _tmp41 = -_tmp24
    _tmp42 = r**2
    _tmp43 = _tmp13*_tmp42
    _tmp44 = _tmp13*r
    _tmp45 = -_tmp36*_tmp44
    _tmp46 = _tmp30*_tmp44
    out = [x_F, y_F, _tmp4 + x_F, _tmp9 + y_F, _tmp17*r, _tmp24*r, _tmp30, _tmp36, _tmp37*r, r*(_tmp11 - _tmp15), 0, 0, r*(_tmp18 - _tmp21), _tmp38*r, 0, 0, r*(_tmp37 + _tmp39), r*((1/2)*_tmp10 - _tmp15 - _tmp39), -_tmp9, -_tmp8, r*((1/2)*_tmp12 - _tmp21 - _tmp40), r*(_tmp38 + _tmp40), _tmp4, _tmp3, _tmp13*_tmp41*_tmp42*theta_r_dot - _tmp41*_tmp43*theta_l_dot, _tmp13*_tmp17*_tmp42*theta_r_dot - _tmp17*_tmp43*theta_l_dot, -_tmp34*th2_dot - _tmp35*th1_dot - _tmp45*theta_l_dot + _tmp45*theta_r_dot, -_tmp28*th2_dot - _tmp29*th1_dot - _tmp46*theta_l_dot + _tmp46*theta_r_dot, l, l1, l2, math.sin(th2), r, b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, math.cos(th2), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return out


def task_tracking_terms(q, eta, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (task).

    Returns shape (..., 64).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_tracking_terms_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    x_F, y_F, phi, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(p)
    # Intermediate terms (47)
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = np.sin(_tmp0)
    _tmp6 = _tmp5*l1
    _tmp7 = np.sin(_tmp2)
    _tmp8 = _tmp7*l2
    _tmp9 = _tmp6 + _tmp8
    _tmp10 = np.cos(phi)
    _tmp11 = (1/2)*_tmp10
    _tmp12 = np.sin(phi)
    _tmp13 = 1/b
    _tmp14 = _tmp13*l
    _tmp15 = _tmp12*_tmp14
    _tmp16 = _tmp15*theta_r_dot
    _tmp17 = _tmp11*theta_l_dot + _tmp11*theta_r_dot + _tmp15*theta_l_dot - _tmp16
    _tmp18 = (1/2)*_tmp12
    _tmp19 = _tmp18*theta_l_dot
    _tmp20 = _tmp18*theta_r_dot
    _tmp21 = _tmp10*_tmp14
    _tmp22 = _tmp21*theta_r_dot
    _tmp23 = _tmp21*theta_l_dot
    _tmp24 = _tmp19 + _tmp20 + _tmp22 - _tmp23
    _tmp25 = _tmp13*_tmp6
    _tmp26 = r*theta_r_dot
    _tmp27 = _tmp13*_tmp8
    _tmp28 = -_tmp13*_tmp7*l2*r*theta_l_dot + _tmp26*_tmp27 + _tmp8*th1_dot + _tmp8*th2_dot
    _tmp29 = -_tmp13*_tmp5*l1*r*theta_l_dot + _tmp25*_tmp26 + _tmp28 + _tmp6*th1_dot
    _tmp30 = (1/2)*_tmp10*r*theta_l_dot + (1/2)*_tmp10*r*theta_r_dot + _tmp12*_tmp13*l*r*theta_l_dot - _tmp16*r - _tmp29
    _tmp31 = _tmp1*_tmp13
    _tmp32 = r*theta_l_dot
    _tmp33 = _tmp13*_tmp3
    _tmp34 = _tmp26*_tmp33 + _tmp3*th1_dot + _tmp3*th2_dot - _tmp32*_tmp33
    _tmp35 = _tmp1*th1_dot + _tmp26*_tmp31 - _tmp31*_tmp32 + _tmp34
    _tmp36 = _tmp19*r + _tmp20*r + _tmp22*r - _tmp23*r + _tmp35
    _tmp37 = _tmp11 + _tmp15
    _tmp38 = _tmp18 + _tmp21
    _tmp39 = _tmp25 + _tmp27
    _tmp40 = _tmp31 + _tmp33
    _tmp41 = -_tmp24
    _tmp42 = r**2
    _tmp43 = _tmp13*_tmp42
    _tmp44 = _tmp13*r
    _tmp45 = -_tmp36*_tmp44
    _tmp46 = _tmp30*_tmp44
    # Outputs
    out = np.zeros(_batch + (64,))
    out[..., 0] = x_F
    out[..., 1] = y_F
    out[..., 2] = _tmp4 + x_F
    out[..., 3] = _tmp9 + y_F
    out[..., 4] = _tmp17*r
    out[..., 5] = _tmp24*r
    out[..., 6] = _tmp30
    out[..., 7] = _tmp36
    out[..., 8] = _tmp37*r
    out[..., 9] = r*(_tmp11 - _tmp15)
    out[..., 12] = r*(_tmp18 - _tmp21)
    out[..., 13] = _tmp38*r
    out[..., 16] = r*(_tmp37 + _tmp39)
    out[..., 17] = r*((1/2)*_tmp10 - _tmp15 - _tmp39)
    out[..., 18] = -_tmp9
    out[..., 19] = -_tmp8
    out[..., 20] = r*((1/2)*_tmp12 - _tmp21 - _tmp40)
    out[..., 21] = r*(_tmp38 + _tmp40)
    out[..., 22] = _tmp4
    out[..., 23] = _tmp3
    out[..., 24] = _tmp13*_tmp41*_tmp42*theta_r_dot - _tmp41*_tmp43*theta_l_dot
    out[..., 25] = _tmp13*_tmp17*_tmp42*theta_r_dot - _tmp17*_tmp43*theta_l_dot
    out[..., 26] = -_tmp34*th2_dot - _tmp35*th1_dot - _tmp45*theta_l_dot + _tmp45*theta_r_dot
    out[..., 27] = -_tmp28*th2_dot - _tmp29*th1_dot - _tmp46*theta_l_dot + _tmp46*theta_r_dot
    out[..., 28] = l
    out[..., 29] = l1
    out[..., 30] = l2
    out[..., 31] = np.sin(th2)
    out[..., 32] = r
    out[..., 33] = b
    out[..., 53] = np.cos(th2)
    # Total ops: 158
    return out


def _task_linearizing_torque_single(q, eta, v, p):
    """task_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = _tmp7 + _tmp8
    _tmp10 = phi + th1
    _tmp11 = math.sin(_tmp10)
    _tmp12 = _tmp11*l1
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp10 + th2
    _tmp15 = math.sin(_tmp14)
    _tmp16 = _tmp15*l2
    _tmp17 = _tmp16*_tmp3
    _tmp18 = _tmp13 + _tmp17
    _tmp19 = math.cos(_tmp10)
    _tmp20 = _tmp19*l1
    _tmp21 = _tmp20*_tmp3
    _tmp22 = math.cos(_tmp14)
    _tmp23 = _tmp22*l2
    _tmp24 = _tmp23*_tmp3
    _tmp25 = _tmp21 + _tmp24
    _tmp26 = _tmp7*theta_l_dot
    _tmp27 = _tmp7*theta_r_dot
    _tmp28 = _tmp8*theta_r_dot
    _tmp29 = _tmp0*_tmp3*l*theta_l_dot - _tmp26 - _tmp27 - _tmp28
    _tmp30 = r**2
    _tmp31 = _tmp3*_tmp30
    _tmp32 = _tmp5*theta_r_dot
    _tmp33 = _tmp1*theta_l_dot + _tmp1*theta_r_dot - _tmp32 + _tmp5*theta_l_dot
    _tmp34 = r*theta_r_dot
    _tmp35 = -_tmp22*_tmp3*l2*r*theta_l_dot + _tmp23*th1_dot + _tmp23*th2_dot + _tmp24*_tmp34
    _tmp36 = -_tmp19*_tmp3*l1*r*theta_l_dot + _tmp20*th1_dot + _tmp21*_tmp34 + _tmp35
    _tmp37 = _tmp3*r
    _tmp38 = _tmp37*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp26*r - _tmp27*r - _tmp28*r - _tmp36)
    _tmp39 = -_tmp15*_tmp3*l2*r*theta_l_dot + _tmp16*th1_dot + _tmp16*th2_dot + _tmp17*_tmp34
    _tmp40 = -_tmp11*_tmp3*l1*r*theta_l_dot + _tmp12*th1_dot + _tmp13*_tmp34 + _tmp39
    _tmp41 = _tmp37*((1/2)*_tmp0*r*theta_l_dot + (1/2)*_tmp0*r*theta_r_dot + _tmp2*_tmp3*l*r*theta_l_dot - _tmp32*r - _tmp40)
    _tmp42 = math.sin(th1)
    _tmp43 = _tmp3*_tmp42
    _tmp44 = l1*m2
    _tmp45 = _tmp43*_tmp44
    _tmp46 = lc1*m1
    _tmp47 = _tmp43*_tmp46
    _tmp48 = th1 + th2
    _tmp49 = math.sin(_tmp48)
    _tmp50 = lc2*m2
    _tmp51 = _tmp49*_tmp50
    _tmp52 = _tmp3*_tmp51
    _tmp53 = 1/b**2
    _tmp54 = _tmp53*m0
    _tmp55 = _tmp53*l**2
    _tmp56 = lc1**2*m1
    _tmp57 = l1**2*m2
    _tmp58 = lc2**2*m2
    _tmp59 = math.cos(th1)
    _tmp60 = _tmp44*_tmp59
    _tmp61 = 2*_tmp53
    _tmp62 = _tmp61*l
    _tmp63 = _tmp46*_tmp59
    _tmp64 = math.cos(_tmp48)
    _tmp65 = _tmp50*_tmp64
    _tmp66 = _tmp50*l1*math.cos(th2)
    _tmp67 = 2*_tmp66
    _tmp68 = J0*_tmp53 + J1*_tmp53 + J2*_tmp53 + _tmp53*_tmp56 + _tmp53*_tmp57 + _tmp53*_tmp58 + _tmp53*_tmp67 + _tmp54*d0**2 + _tmp55*m1 + _tmp55*m2 + _tmp60*_tmp62 + _tmp62*_tmp63 + _tmp62*_tmp65
    _tmp69 = _tmp68 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp70 = _tmp30*(-_tmp68 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp71 = (1/2)*_tmp51
    _tmp72 = (1/2)*_tmp42
    _tmp73 = _tmp44*_tmp72
    _tmp74 = _tmp46*_tmp72
    _tmp75 = _tmp4*_tmp59
    _tmp76 = _tmp3*_tmp66
    _tmp77 = J2*_tmp3 + _tmp3*_tmp58 + _tmp4*_tmp65
    _tmp78 = J1*_tmp3 + _tmp3*_tmp56 + _tmp3*_tmp57 + _tmp44*_tmp75 + _tmp46*_tmp75 + 2*_tmp76 + _tmp77
    _tmp79 = -r*(_tmp71 + _tmp73 + _tmp74 + _tmp78)
    _tmp80 = _tmp76 + _tmp77
    _tmp81 = -r*(_tmp71 + _tmp80)
    _tmp82 = -_tmp71
    _tmp83 = r*(-_tmp73 - _tmp74 + _tmp78 + _tmp82)
    _tmp84 = r*(_tmp80 + _tmp82)
    _tmp85 = J2 + _tmp58
    _tmp86 = _tmp66 + _tmp85
    _tmp87 = th2_dot**2
    _tmp88 = (1/2)*_tmp65
    _tmp89 = _tmp4*_tmp51
    _tmp90 = math.sin(th2)
    _tmp91 = _tmp90*l1
    _tmp92 = _tmp50*_tmp91
    _tmp93 = _tmp3*_tmp92
    _tmp94 = _tmp89 + _tmp93
    _tmp95 = _tmp65*th2_dot
    _tmp96 = 2*th2_dot
    _tmp97 = _tmp89*_tmp96 + _tmp93*_tmp96
    _tmp98 = th1_dot**2
    _tmp99 = _tmp4*_tmp42
    _tmp100 = _tmp44*_tmp99
    _tmp101 = _tmp46*_tmp99
    _tmp102 = (1/2)*_tmp59
    _tmp103 = _tmp102*_tmp44
    _tmp104 = _tmp102*_tmp46
    _tmp105 = _tmp103 + _tmp104 + _tmp88
    _tmp106 = theta_r_dot**2
    _tmp107 = _tmp30*_tmp54*d0
    _tmp108 = _tmp30*_tmp53
    _tmp109 = _tmp108*l
    _tmp110 = _tmp109*m1
    _tmp111 = _tmp109*m2
    _tmp112 = _tmp108*_tmp59
    _tmp113 = _tmp112*_tmp44
    _tmp114 = _tmp112*_tmp46
    _tmp115 = _tmp108*_tmp65
    _tmp116 = -_tmp107 - _tmp110 - _tmp111 - _tmp113 - _tmp114 - _tmp115
    _tmp117 = _tmp37*th1_dot
    _tmp118 = _tmp117*_tmp60
    _tmp119 = _tmp117*_tmp63
    _tmp120 = _tmp117*_tmp65
    _tmp121 = _tmp37*_tmp95
    _tmp122 = _tmp62*r
    _tmp123 = _tmp122*th1_dot
    _tmp124 = _tmp123*_tmp42
    _tmp125 = _tmp124*_tmp44
    _tmp126 = _tmp124*_tmp46
    _tmp127 = _tmp123*_tmp51
    _tmp128 = _tmp122*_tmp51*th2_dot
    _tmp129 = _tmp92*th2_dot
    _tmp130 = _tmp129*_tmp61*r
    _tmp131 = _tmp125 + _tmp126 + _tmp127 + _tmp128 + _tmp130
    _tmp132 = _tmp118 + _tmp119 + _tmp120 + _tmp121
    _tmp133 = _tmp107*theta_r_dot + _tmp110*theta_r_dot + _tmp111*theta_r_dot + _tmp113*theta_r_dot + _tmp114*theta_r_dot + _tmp115*theta_r_dot
    _tmp134 = theta_l_dot**2
    _tmp135 = _tmp131 + _tmp132
    _tmp136 = 2*theta_r_dot
    _tmp137 = _tmp109*_tmp42
    _tmp138 = _tmp137*_tmp44
    _tmp139 = _tmp137*_tmp46
    _tmp140 = _tmp109*_tmp51
    _tmp141 = _tmp103*_tmp31 + _tmp104*_tmp31 + _tmp31*_tmp88
    _tmp142 = _tmp117*_tmp91
    _tmp143 = _tmp108*_tmp91
    _tmp144 = _tmp109*_tmp49
    _tmp145 = (1/2)*_tmp31*_tmp64
    _tmp146 = _tmp143 + _tmp144
    Phi = [[_tmp6*r, r*(_tmp1 - _tmp5), 0, 0, ], [r*(_tmp7 - _tmp8), _tmp9*r, 0, 0, ], [r*(_tmp18 + _tmp6), r*((1/2)*_tmp0 - _tmp18 - _tmp5), -_tmp12 - _tmp16, -_tmp16, ], [r*((1/2)*_tmp2 - _tmp25 - _tmp8), r*(_tmp25 + _tmp9), _tmp20 + _tmp23, _tmp23, ], ]
    drift = [_tmp29*_tmp3*_tmp30*theta_r_dot - _tmp29*_tmp31*theta_l_dot, _tmp3*_tmp30*_tmp33*theta_r_dot - _tmp31*_tmp33*theta_l_dot, -_tmp35*th2_dot - _tmp36*th1_dot - _tmp38*theta_l_dot + _tmp38*theta_r_dot, -_tmp39*th2_dot - _tmp40*th1_dot - _tmp41*theta_l_dot + _tmp41*theta_r_dot, ]
    Mr = [[_tmp30*(_tmp45 + _tmp47 + _tmp52 + _tmp69), _tmp70, _tmp79, _tmp81, ], [_tmp70, _tmp30*(-_tmp45 - _tmp47 - _tmp52 + _tmp69), _tmp83, _tmp84, ], [_tmp79, _tmp83, J1 + _tmp56 + _tmp57 + _tmp67 + _tmp85, _tmp86, ], [_tmp81, _tmp84, _tmp86, _tmp85, ], ]
    Vr = [r*(_tmp106*_tmp116 + _tmp87*(-_tmp88 + _tmp94) + _tmp98*(_tmp100 + _tmp101 - _tmp105 + _tmp89) + th1_dot*(-_tmp95 + _tmp97) + theta_l_dot*(-_tmp125 - _tmp126 - _tmp127 - _tmp128 - _tmp130 + _tmp132 + _tmp133) + theta_r_dot*(-_tmp118 - _tmp119 - _tmp120 - _tmp121 + _tmp131)), r*(_tmp116*_tmp134 - _tmp135*theta_r_dot + _tmp87*(-_tmp88 - _tmp94) + _tmp98*(-_tmp100 - _tmp101 - _tmp105 - _tmp89) + th1_dot*(-_tmp95 - _tmp97) + theta_l_dot*(_tmp133 + _tmp135)), _tmp106*(_tmp138 + _tmp139 + _tmp140 + _tmp141) - _tmp129*_tmp136*_tmp37 + _tmp134*(-_tmp141 + _tmp30*_tmp42*_tmp53*l*l1*m2 + _tmp30*_tmp42*_tmp53*l*lc1*m1 + _tmp30*_tmp49*_tmp53*l*lc2*m2) - _tmp87*_tmp92 - _tmp92*_tmp96*th1_dot + theta_l_dot*(-_tmp136*_tmp138 - _tmp136*_tmp139 - _tmp136*_tmp140 + 2*_tmp3*_tmp90*l1*lc2*m2*r*th2_dot), _tmp50*(_tmp106*(_tmp145 + _tmp146) + _tmp134*(-_tmp145 + _tmp146) + _tmp136*_tmp142 + _tmp91*_tmp98 + theta_l_dot*(-_tmp136*_tmp143 - _tmp136*_tmp144 - 2*_tmp142)), ]
    e = _sub(v, drift)
    _a0_0 = Phi[0][0]
    _a0_1 = Phi[0][1]
    _a0_2 = Phi[0][2]
    _a0_3 = Phi[0][3]
    _b0_0 = e[0]
    _a1_0 = Phi[1][0]
    _a1_1 = Phi[1][1]
    _a1_2 = Phi[1][2]
    _a1_3 = Phi[1][3]
    _b1_0 = e[1]
    _a2_0 = Phi[2][0]
    _a2_1 = Phi[2][1]
    _a2_2 = Phi[2][2]
    _a2_3 = Phi[2][3]
    _b2_0 = e[2]
    _a3_0 = Phi[3][0]
    _a3_1 = Phi[3][1]
    _a3_2 = Phi[3][2]
    _a3_3 = Phi[3][3]
    _b3_0 = e[3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    uu = [_inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19)), _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19)), _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25)), _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25)), ]
    Mu = _matvec(Mr, uu)
    out = _add(Mu, Vr)
    return out


def task_linearizing_torque(q, eta, v, p):
    """Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task).

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    v = np.asarray(v, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and v.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_linearizing_torque_single(q.tolist(), eta.tolist(), v.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, v, p)
    _, _, phi, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (147)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = _tmp7 + _tmp8
    _tmp10 = phi + th1
    _tmp11 = np.sin(_tmp10)
    _tmp12 = _tmp11*l1
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp10 + th2
    _tmp15 = np.sin(_tmp14)
    _tmp16 = _tmp15*l2
    _tmp17 = _tmp16*_tmp3
    _tmp18 = _tmp13 + _tmp17
    _tmp19 = np.cos(_tmp10)
    _tmp20 = _tmp19*l1
    _tmp21 = _tmp20*_tmp3
    _tmp22 = np.cos(_tmp14)
    _tmp23 = _tmp22*l2
    _tmp24 = _tmp23*_tmp3
    _tmp25 = _tmp21 + _tmp24
    _tmp26 = _tmp7*theta_l_dot
    _tmp27 = _tmp7*theta_r_dot
    _tmp28 = _tmp8*theta_r_dot
    _tmp29 = _tmp0*_tmp3*l*theta_l_dot - _tmp26 - _tmp27 - _tmp28
    _tmp30 = r**2
    _tmp31 = _tmp3*_tmp30
    _tmp32 = _tmp5*theta_r_dot
    _tmp33 = _tmp1*theta_l_dot + _tmp1*theta_r_dot - _tmp32 + _tmp5*theta_l_dot
    _tmp34 = r*theta_r_dot
    _tmp35 = -_tmp22*_tmp3*l2*r*theta_l_dot + _tmp23*th1_dot + _tmp23*th2_dot + _tmp24*_tmp34
    _tmp36 = -_tmp19*_tmp3*l1*r*theta_l_dot + _tmp20*th1_dot + _tmp21*_tmp34 + _tmp35
    _tmp37 = _tmp3*r
    _tmp38 = _tmp37*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp26*r - _tmp27*r - _tmp28*r - _tmp36)
    _tmp39 = -_tmp15*_tmp3*l2*r*theta_l_dot + _tmp16*th1_dot + _tmp16*th2_dot + _tmp17*_tmp34
    _tmp40 = -_tmp11*_tmp3*l1*r*theta_l_dot + _tmp12*th1_dot + _tmp13*_tmp34 + _tmp39
    _tmp41 = _tmp37*((1/2)*_tmp0*r*theta_l_dot + (1/2)*_tmp0*r*theta_r_dot + _tmp2*_tmp3*l*r*theta_l_dot - _tmp32*r - _tmp40)
    _tmp42 = np.sin(th1)
    _tmp43 = _tmp3*_tmp42
    _tmp44 = l1*m2
    _tmp45 = _tmp43*_tmp44
    _tmp46 = lc1*m1
    _tmp47 = _tmp43*_tmp46
    _tmp48 = th1 + th2
    _tmp49 = np.sin(_tmp48)
    _tmp50 = lc2*m2
    _tmp51 = _tmp49*_tmp50
    _tmp52 = _tmp3*_tmp51
    _tmp53 = 1/b**2
    _tmp54 = _tmp53*m0
    _tmp55 = _tmp53*l**2
    _tmp56 = lc1**2*m1
    _tmp57 = l1**2*m2
    _tmp58 = lc2**2*m2
    _tmp59 = np.cos(th1)
    _tmp60 = _tmp44*_tmp59
    _tmp61 = 2*_tmp53
    _tmp62 = _tmp61*l
    _tmp63 = _tmp46*_tmp59
    _tmp64 = np.cos(_tmp48)
    _tmp65 = _tmp50*_tmp64
    _tmp66 = _tmp50*l1*np.cos(th2)
    _tmp67 = 2*_tmp66
    _tmp68 = J0*_tmp53 + J1*_tmp53 + J2*_tmp53 + _tmp53*_tmp56 + _tmp53*_tmp57 + _tmp53*_tmp58 + _tmp53*_tmp67 + _tmp54*d0**2 + _tmp55*m1 + _tmp55*m2 + _tmp60*_tmp62 + _tmp62*_tmp63 + _tmp62*_tmp65
    _tmp69 = _tmp68 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp70 = _tmp30*(-_tmp68 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp71 = (1/2)*_tmp51
    _tmp72 = (1/2)*_tmp42
    _tmp73 = _tmp44*_tmp72
    _tmp74 = _tmp46*_tmp72
    _tmp75 = _tmp4*_tmp59
    _tmp76 = _tmp3*_tmp66
    _tmp77 = J2*_tmp3 + _tmp3*_tmp58 + _tmp4*_tmp65
    _tmp78 = J1*_tmp3 + _tmp3*_tmp56 + _tmp3*_tmp57 + _tmp44*_tmp75 + _tmp46*_tmp75 + 2*_tmp76 + _tmp77
    _tmp79 = -r*(_tmp71 + _tmp73 + _tmp74 + _tmp78)
    _tmp80 = _tmp76 + _tmp77
    _tmp81 = -r*(_tmp71 + _tmp80)
    _tmp82 = -_tmp71
    _tmp83 = r*(-_tmp73 - _tmp74 + _tmp78 + _tmp82)
    _tmp84 = r*(_tmp80 + _tmp82)
    _tmp85 = J2 + _tmp58
    _tmp86 = _tmp66 + _tmp85
    _tmp87 = th2_dot**2
    _tmp88 = (1/2)*_tmp65
    _tmp89 = _tmp4*_tmp51
    _tmp90 = np.sin(th2)
    _tmp91 = _tmp90*l1
    _tmp92 = _tmp50*_tmp91
    _tmp93 = _tmp3*_tmp92
    _tmp94 = _tmp89 + _tmp93
    _tmp95 = _tmp65*th2_dot
    _tmp96 = 2*th2_dot
    _tmp97 = _tmp89*_tmp96 + _tmp93*_tmp96
    _tmp98 = th1_dot**2
    _tmp99 = _tmp4*_tmp42
    _tmp100 = _tmp44*_tmp99
    _tmp101 = _tmp46*_tmp99
    _tmp102 = (1/2)*_tmp59
    _tmp103 = _tmp102*_tmp44
    _tmp104 = _tmp102*_tmp46
    _tmp105 = _tmp103 + _tmp104 + _tmp88
    _tmp106 = theta_r_dot**2
    _tmp107 = _tmp30*_tmp54*d0
    _tmp108 = _tmp30*_tmp53
    _tmp109 = _tmp108*l
    _tmp110 = _tmp109*m1
    _tmp111 = _tmp109*m2
    _tmp112 = _tmp108*_tmp59
    _tmp113 = _tmp112*_tmp44
    _tmp114 = _tmp112*_tmp46
    _tmp115 = _tmp108*_tmp65
    _tmp116 = -_tmp107 - _tmp110 - _tmp111 - _tmp113 - _tmp114 - _tmp115
    _tmp117 = _tmp37*th1_dot
    _tmp118 = _tmp117*_tmp60
    _tmp119 = _tmp117*_tmp63
    _tmp120 = _tmp117*_tmp65
    _tmp121 = _tmp37*_tmp95
    _tmp122 = _tmp62*r
    _tmp123 = _tmp122*th1_dot
    _tmp124 = _tmp123*_tmp42
    _tmp125 = _tmp124*_tmp44
    _tmp126 = _tmp124*_tmp46
    _tmp127 = _tmp123*_tmp51
    _tmp128 = _tmp122*_tmp51*th2_dot
    _tmp129 = _tmp92*th2_dot
    _tmp130 = _tmp129*_tmp61*r
    _tmp131 = _tmp125 + _tmp126 + _tmp127 + _tmp128 + _tmp130
    _tmp132 = _tmp118 + _tmp119 + _tmp120 + _tmp121
    _tmp133 = _tmp107*theta_r_dot + _tmp110*theta_r_dot + _tmp111*theta_r_dot + _tmp113*theta_r_dot + _tmp114*theta_r_dot + _tmp115*theta_r_dot
    _tmp134 = theta_l_dot**2
    _tmp135 = _tmp131 + _tmp132
    _tmp136 = 2*theta_r_dot
    _tmp137 = _tmp109*_tmp42
    _tmp138 = _tmp137*_tmp44
    _tmp139 = _tmp137*_tmp46
    _tmp140 = _tmp109*_tmp51
    _tmp141 = _tmp103*_tmp31 + _tmp104*_tmp31 + _tmp31*_tmp88
    _tmp142 = _tmp117*_tmp91
    _tmp143 = _tmp108*_tmp91
    _tmp144 = _tmp109*_tmp49
    _tmp145 = (1/2)*_tmp31*_tmp64
    _tmp146 = _tmp143 + _tmp144
    # Outputs
    Phi = np.zeros(_batch + (4, 4))
    Phi[..., 0, 0] = _tmp6*r
    Phi[..., 0, 1] = r*(_tmp1 - _tmp5)
    Phi[..., 1, 0] = r*(_tmp7 - _tmp8)
    Phi[..., 1, 1] = _tmp9*r
    Phi[..., 2, 0] = r*(_tmp18 + _tmp6)
    Phi[..., 2, 1] = r*((1/2)*_tmp0 - _tmp18 - _tmp5)
    Phi[..., 2, 2] = -_tmp12 - _tmp16
    Phi[..., 2, 3] = -_tmp16
    Phi[..., 3, 0] = r*((1/2)*_tmp2 - _tmp25 - _tmp8)
    Phi[..., 3, 1] = r*(_tmp25 + _tmp9)
    Phi[..., 3, 2] = _tmp20 + _tmp23
    Phi[..., 3, 3] = _tmp23
    drift = np.zeros(_batch + (4,))
    drift[..., 0] = _tmp29*_tmp3*_tmp30*theta_r_dot - _tmp29*_tmp31*theta_l_dot
    drift[..., 1] = _tmp3*_tmp30*_tmp33*theta_r_dot - _tmp31*_tmp33*theta_l_dot
    drift[..., 2] = -_tmp35*th2_dot - _tmp36*th1_dot - _tmp38*theta_l_dot + _tmp38*theta_r_dot
    drift[..., 3] = -_tmp39*th2_dot - _tmp40*th1_dot - _tmp41*theta_l_dot + _tmp41*theta_r_dot
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp30*(_tmp45 + _tmp47 + _tmp52 + _tmp69)
    Mr[..., 0, 1] = _tmp70
    Mr[..., 0, 2] = _tmp79
    Mr[..., 0, 3] = _tmp81
    Mr[..., 1, 0] = _tmp70
    Mr[..., 1, 1] = _tmp30*(-_tmp45 - _tmp47 - _tmp52 + _tmp69)
    Mr[..., 1, 2] = _tmp83
    Mr[..., 1, 3] = _tmp84
    Mr[..., 2, 0] = _tmp79
    Mr[..., 2, 1] = _tmp83
    Mr[..., 2, 2] = J1 + _tmp56 + _tmp57 + _tmp67 + _tmp85
    Mr[..., 2, 3] = _tmp86
    Mr[..., 3, 0] = _tmp81
    Mr[..., 3, 1] = _tmp84
    Mr[..., 3, 2] = _tmp86
    Mr[..., 3, 3] = _tmp85
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = r*(_tmp106*_tmp116 + _tmp87*(-_tmp88 + _tmp94) + _tmp98*(_tmp100 + _tmp101 - _tmp105 + _tmp89) + th1_dot*(-_tmp95 + _tmp97) + theta_l_dot*(-_tmp125 - _tmp126 - _tmp127 - _tmp128 - _tmp130 + _tmp132 + _tmp133) + theta_r_dot*(-_tmp118 - _tmp119 - _tmp120 - _tmp121 + _tmp131))
    Vr[..., 1] = r*(_tmp116*_tmp134 - _tmp135*theta_r_dot + _tmp87*(-_tmp88 - _tmp94) + _tmp98*(-_tmp100 - _tmp101 - _tmp105 - _tmp89) + th1_dot*(-_tmp95 - _tmp97) + theta_l_dot*(_tmp133 + _tmp135))
    Vr[..., 2] = _tmp106*(_tmp138 + _tmp139 + _tmp140 + _tmp141) - _tmp129*_tmp136*_tmp37 + _tmp134*(-_tmp141 + _tmp30*_tmp42*_tmp53*l*l1*m2 + _tmp30*_tmp42*_tmp53*l*lc1*m1 + _tmp30*_tmp49*_tmp53*l*lc2*m2) - _tmp87*_tmp92 - _tmp92*_tmp96*th1_dot + theta_l_dot*(-_tmp136*_tmp138 - _tmp136*_tmp139 - _tmp136*_tmp140 + 2*_tmp3*_tmp90*l1*lc2*m2*r*th2_dot)
    Vr[..., 3] = _tmp50*(_tmp106*(_tmp145 + _tmp146) + _tmp134*(-_tmp145 + _tmp146) + _tmp136*_tmp142 + _tmp91*_tmp98 + theta_l_dot*(-_tmp136*_tmp143 - _tmp136*_tmp144 - 2*_tmp142))
    e = v - drift
    # uu = Phi^-1 e (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(Phi.reshape(_batch + (16,)))
    _b0_0, _b1_0, _b2_0, _b3_0, = _split(e.reshape(_batch + (4,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    uu = np.zeros(_batch + (4,))
    uu[..., 0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19))
    uu[..., 1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19))
    uu[..., 2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25))
    uu[..., 3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25))
    Mu = np.matmul(Mr, uu[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 489
    return out


def _task_operational_mass_single(q, p):
    """task_operational_mass for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = phi + th1
    _tmp10 = l1*math.sin(_tmp9)
    _tmp11 = _tmp9 + th2
    _tmp12 = l2*math.sin(_tmp11)
    _tmp13 = _tmp10*_tmp3 + _tmp12*_tmp3
    _tmp14 = l1*math.cos(_tmp9)
    _tmp15 = l2*math.cos(_tmp11)
    _tmp16 = _tmp14*_tmp3 + _tmp15*_tmp3
    _tmp17 = _tmp7 + _tmp8
    _tmp18 = r**2
    _tmp19 = math.sin(th1)
    _tmp20 = _tmp19*_tmp3
    _tmp21 = l1*m2
    _tmp22 = _tmp20*_tmp21
    _tmp23 = lc1*m1
    _tmp24 = _tmp20*_tmp23
    _tmp25 = th1 + th2
    _tmp26 = lc2*m2
    _tmp27 = _tmp26*math.sin(_tmp25)
    _tmp28 = _tmp27*_tmp3
    _tmp29 = 1/b**2
    _tmp30 = _tmp29*l**2
    _tmp31 = lc1**2*m1
    _tmp32 = l1**2*m2
    _tmp33 = lc2**2*m2
    _tmp34 = math.cos(th1)
    _tmp35 = 2*_tmp29*l
    _tmp36 = _tmp34*_tmp35
    _tmp37 = _tmp26*math.cos(_tmp25)
    _tmp38 = _tmp21*lc2*math.cos(th2)
    _tmp39 = 2*_tmp38
    _tmp40 = J0*_tmp29 + J1*_tmp29 + J2*_tmp29 + _tmp21*_tmp36 + _tmp23*_tmp36 + _tmp29*_tmp31 + _tmp29*_tmp32 + _tmp29*_tmp33 + _tmp29*_tmp39 + _tmp29*d0**2*m0 + _tmp30*m1 + _tmp30*m2 + _tmp35*_tmp37
    _tmp41 = _tmp40 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp42 = _tmp18*(-_tmp40 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp43 = (1/2)*_tmp27
    _tmp44 = (1/2)*_tmp19
    _tmp45 = _tmp21*_tmp44
    _tmp46 = _tmp23*_tmp44
    _tmp47 = _tmp34*_tmp4
    _tmp48 = _tmp3*_tmp38
    _tmp49 = J2*_tmp3 + _tmp3*_tmp33 + _tmp37*_tmp4
    _tmp50 = J1*_tmp3 + _tmp21*_tmp47 + _tmp23*_tmp47 + _tmp3*_tmp31 + _tmp3*_tmp32 + 2*_tmp48 + _tmp49
    _tmp51 = -r*(_tmp43 + _tmp45 + _tmp46 + _tmp50)
    _tmp52 = _tmp48 + _tmp49
    _tmp53 = -r*(_tmp43 + _tmp52)
    _tmp54 = -_tmp43
    _tmp55 = r*(-_tmp45 - _tmp46 + _tmp50 + _tmp54)
    _tmp56 = r*(_tmp52 + _tmp54)
    _tmp57 = J2 + _tmp33
    _tmp58 = _tmp38 + _tmp57
    JT = [[_tmp6*r, r*(_tmp7 - _tmp8), r*(_tmp13 + _tmp6), r*(-_tmp16 + (1/2)*_tmp2 - _tmp8), ], [r*(_tmp1 - _tmp5), _tmp17*r, r*((1/2)*_tmp0 - _tmp13 - _tmp5), r*(_tmp16 + _tmp17), ], [0, 0, -_tmp10 - _tmp12, _tmp14 + _tmp15, ], [0, 0, -_tmp12, _tmp15, ], ]
    Mr = [[_tmp18*(_tmp22 + _tmp24 + _tmp28 + _tmp41), _tmp42, _tmp51, _tmp53, ], [_tmp42, _tmp18*(-_tmp22 - _tmp24 - _tmp28 + _tmp41), _tmp55, _tmp56, ], [_tmp51, _tmp55, J1 + _tmp31 + _tmp32 + _tmp39 + _tmp57, _tmp58, ], [_tmp53, _tmp56, _tmp58, _tmp57, ], ]
    _a0_0 = JT[0][0]
    _a0_1 = JT[0][1]
    _a0_2 = JT[0][2]
    _a0_3 = JT[0][3]
    _b0_0 = Mr[0][0]
    _b0_1 = Mr[0][1]
    _b0_2 = Mr[0][2]
    _b0_3 = Mr[0][3]
    _a1_0 = JT[1][0]
    _a1_1 = JT[1][1]
    _a1_2 = JT[1][2]
    _a1_3 = JT[1][3]
    _b1_0 = Mr[1][0]
    _b1_1 = Mr[1][1]
    _b1_2 = Mr[1][2]
    _b1_3 = Mr[1][3]
    _a2_0 = JT[2][0]
    _a2_1 = JT[2][1]
    _a2_2 = JT[2][2]
    _a2_3 = JT[2][3]
    _b2_0 = Mr[2][0]
    _b2_1 = Mr[2][1]
    _b2_2 = Mr[2][2]
    _b2_3 = Mr[2][3]
    _a3_0 = JT[3][0]
    _a3_1 = JT[3][1]
    _a3_2 = JT[3][2]
    _a3_3 = JT[3][3]
    _b3_0 = Mr[3][0]
    _b3_1 = Mr[3][1]
    _b3_2 = Mr[3][2]
    _b3_3 = Mr[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Z = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    ZT = _transpose(Z)
    _a0_0 = JT[0][0]
    _a0_1 = JT[0][1]
    _a0_2 = JT[0][2]
    _a0_3 = JT[0][3]
    _b0_0 = ZT[0][0]
    _b0_1 = ZT[0][1]
    _b0_2 = ZT[0][2]
    _b0_3 = ZT[0][3]
    _a1_0 = JT[1][0]
    _a1_1 = JT[1][1]
    _a1_2 = JT[1][2]
    _a1_3 = JT[1][3]
    _b1_0 = ZT[1][0]
    _b1_1 = ZT[1][1]
    _b1_2 = ZT[1][2]
    _b1_3 = ZT[1][3]
    _a2_0 = JT[2][0]
    _a2_1 = JT[2][1]
    _a2_2 = JT[2][2]
    _a2_3 = JT[2][3]
    _b2_0 = ZT[2][0]
    _b2_1 = ZT[2][1]
    _b2_2 = ZT[2][2]
    _b2_3 = ZT[2][3]
    _a3_0 = JT[3][0]
    _a3_1 = JT[3][1]
    _a3_2 = JT[3][2]
    _a3_3 = JT[3][3]
    _b3_0 = ZT[3][0]
    _b3_1 = ZT[3][1]
    _b3_2 = ZT[3][2]
    _b3_3 = ZT[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Mbar = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    return Mbar


def task_operational_mass(q, p):
    """Mbar = J^-T M' J^-1 (task, eq. 24).

    Returns shape (..., 4, 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_operational_mass_single(q.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, p)
    _, _, phi, th1, th2, = _split(q)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (59)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = phi + th1
    _tmp10 = l1*np.sin(_tmp9)
    _tmp11 = _tmp9 + th2
    _tmp12 = l2*np.sin(_tmp11)
    _tmp13 = _tmp10*_tmp3 + _tmp12*_tmp3
    _tmp14 = l1*np.cos(_tmp9)
    _tmp15 = l2*np.cos(_tmp11)
    _tmp16 = _tmp14*_tmp3 + _tmp15*_tmp3
    _tmp17 = _tmp7 + _tmp8
    _tmp18 = r**2
    _tmp19 = np.sin(th1)
    _tmp20 = _tmp19*_tmp3
    _tmp21 = l1*m2
    _tmp22 = _tmp20*_tmp21
    _tmp23 = lc1*m1
    _tmp24 = _tmp20*_tmp23
    _tmp25 = th1 + th2
    _tmp26 = lc2*m2
    _tmp27 = _tmp26*np.sin(_tmp25)
    _tmp28 = _tmp27*_tmp3
    _tmp29 = 1/b**2
    _tmp30 = _tmp29*l**2
    _tmp31 = lc1**2*m1
    _tmp32 = l1**2*m2
    _tmp33 = lc2**2*m2
    _tmp34 = np.cos(th1)
    _tmp35 = 2*_tmp29*l
    _tmp36 = _tmp34*_tmp35
    _tmp37 = _tmp26*np.cos(_tmp25)
    _tmp38 = _tmp21*lc2*np.cos(th2)
    _tmp39 = 2*_tmp38
    _tmp40 = J0*_tmp29 + J1*_tmp29 + J2*_tmp29 + _tmp21*_tmp36 + _tmp23*_tmp36 + _tmp29*_tmp31 + _tmp29*_tmp32 + _tmp29*_tmp33 + _tmp29*_tmp39 + _tmp29*d0**2*m0 + _tmp30*m1 + _tmp30*m2 + _tmp35*_tmp37
    _tmp41 = _tmp40 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp42 = _tmp18*(-_tmp40 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp43 = (1/2)*_tmp27
    _tmp44 = (1/2)*_tmp19
    _tmp45 = _tmp21*_tmp44
    _tmp46 = _tmp23*_tmp44
    _tmp47 = _tmp34*_tmp4
    _tmp48 = _tmp3*_tmp38
    _tmp49 = J2*_tmp3 + _tmp3*_tmp33 + _tmp37*_tmp4
    _tmp50 = J1*_tmp3 + _tmp21*_tmp47 + _tmp23*_tmp47 + _tmp3*_tmp31 + _tmp3*_tmp32 + 2*_tmp48 + _tmp49
    _tmp51 = -r*(_tmp43 + _tmp45 + _tmp46 + _tmp50)
    _tmp52 = _tmp48 + _tmp49
    _tmp53 = -r*(_tmp43 + _tmp52)
    _tmp54 = -_tmp43
    _tmp55 = r*(-_tmp45 - _tmp46 + _tmp50 + _tmp54)
    _tmp56 = r*(_tmp52 + _tmp54)
    _tmp57 = J2 + _tmp33
    _tmp58 = _tmp38 + _tmp57
    # Outputs
    JT = np.zeros(_batch + (4, 4))
    JT[..., 0, 0] = _tmp6*r
    JT[..., 0, 1] = r*(_tmp7 - _tmp8)
    JT[..., 0, 2] = r*(_tmp13 + _tmp6)
    JT[..., 0, 3] = r*(-_tmp16 + (1/2)*_tmp2 - _tmp8)
    JT[..., 1, 0] = r*(_tmp1 - _tmp5)
    JT[..., 1, 1] = _tmp17*r
    JT[..., 1, 2] = r*((1/2)*_tmp0 - _tmp13 - _tmp5)
    JT[..., 1, 3] = r*(_tmp16 + _tmp17)
    JT[..., 2, 2] = -_tmp10 - _tmp12
    JT[..., 2, 3] = _tmp14 + _tmp15
    JT[..., 3, 2] = -_tmp12
    JT[..., 3, 3] = _tmp15
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp18*(_tmp22 + _tmp24 + _tmp28 + _tmp41)
    Mr[..., 0, 1] = _tmp42
    Mr[..., 0, 2] = _tmp51
    Mr[..., 0, 3] = _tmp53
    Mr[..., 1, 0] = _tmp42
    Mr[..., 1, 1] = _tmp18*(-_tmp22 - _tmp24 - _tmp28 + _tmp41)
    Mr[..., 1, 2] = _tmp55
    Mr[..., 1, 3] = _tmp56
    Mr[..., 2, 0] = _tmp51
    Mr[..., 2, 1] = _tmp55
    Mr[..., 2, 2] = J1 + _tmp31 + _tmp32 + _tmp39 + _tmp57
    Mr[..., 2, 3] = _tmp58
    Mr[..., 3, 0] = _tmp53
    Mr[..., 3, 1] = _tmp56
    Mr[..., 3, 2] = _tmp58
    Mr[..., 3, 3] = _tmp57
    # Z = JT^-1 Mr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(Mr.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Z = np.zeros(_batch + (4, 4))
    Z[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    Z[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    Z[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    Z[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    Z[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    Z[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    Z[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    Z[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    Z[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    Z[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    Z[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    Z[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    Z[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    Z[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    Z[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    Z[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    ZT = np.swapaxes(Z, -1, -2)
    # Mbar = JT^-1 ZT (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(ZT.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Mbar = np.zeros(_batch + (4, 4))
    Mbar[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    Mbar[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    Mbar[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    Mbar[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    Mbar[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    Mbar[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    Mbar[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    Mbar[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    Mbar[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    Mbar[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    Mbar[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    Mbar[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    Mbar[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    Mbar[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    Mbar[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    Mbar[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    # Total ops: 173
    return Mbar


def _task_operational_bias_single(q, eta, p):
    """task_operational_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = phi + th1
    _tmp10 = math.sin(_tmp9)
    _tmp11 = _tmp10*l1
    _tmp12 = _tmp11*_tmp3
    _tmp13 = _tmp9 + th2
    _tmp14 = math.sin(_tmp13)
    _tmp15 = _tmp14*l2
    _tmp16 = _tmp15*_tmp3
    _tmp17 = _tmp12 + _tmp16
    _tmp18 = math.cos(_tmp9)
    _tmp19 = _tmp18*l1
    _tmp20 = _tmp19*_tmp3
    _tmp21 = math.cos(_tmp13)
    _tmp22 = _tmp21*l2
    _tmp23 = _tmp22*_tmp3
    _tmp24 = _tmp20 + _tmp23
    _tmp25 = _tmp7 + _tmp8
    _tmp26 = r**2
    _tmp27 = math.sin(th1)
    _tmp28 = _tmp27*_tmp3
    _tmp29 = l1*m2
    _tmp30 = _tmp28*_tmp29
    _tmp31 = lc1*m1
    _tmp32 = _tmp28*_tmp31
    _tmp33 = th1 + th2
    _tmp34 = math.sin(_tmp33)
    _tmp35 = lc2*m2
    _tmp36 = _tmp34*_tmp35
    _tmp37 = _tmp3*_tmp36
    _tmp38 = 1/b**2
    _tmp39 = _tmp38*m0
    _tmp40 = _tmp38*l**2
    _tmp41 = lc1**2*m1
    _tmp42 = l1**2*m2
    _tmp43 = lc2**2*m2
    _tmp44 = math.cos(th1)
    _tmp45 = _tmp29*_tmp44
    _tmp46 = 2*_tmp38
    _tmp47 = _tmp46*l
    _tmp48 = _tmp31*_tmp44
    _tmp49 = math.cos(_tmp33)
    _tmp50 = _tmp35*_tmp49
    _tmp51 = _tmp35*l1*math.cos(th2)
    _tmp52 = 2*_tmp51
    _tmp53 = J0*_tmp38 + J1*_tmp38 + J2*_tmp38 + _tmp38*_tmp41 + _tmp38*_tmp42 + _tmp38*_tmp43 + _tmp38*_tmp52 + _tmp39*d0**2 + _tmp40*m1 + _tmp40*m2 + _tmp45*_tmp47 + _tmp47*_tmp48 + _tmp47*_tmp50
    _tmp54 = _tmp53 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp55 = _tmp26*(-_tmp53 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp56 = (1/2)*_tmp36
    _tmp57 = (1/2)*_tmp27
    _tmp58 = _tmp29*_tmp57
    _tmp59 = _tmp31*_tmp57
    _tmp60 = _tmp4*_tmp44
    _tmp61 = _tmp3*_tmp51
    _tmp62 = J2*_tmp3 + _tmp3*_tmp43 + _tmp4*_tmp50
    _tmp63 = J1*_tmp3 + _tmp29*_tmp60 + _tmp3*_tmp41 + _tmp3*_tmp42 + _tmp31*_tmp60 + 2*_tmp61 + _tmp62
    _tmp64 = -r*(_tmp56 + _tmp58 + _tmp59 + _tmp63)
    _tmp65 = _tmp61 + _tmp62
    _tmp66 = -r*(_tmp56 + _tmp65)
    _tmp67 = -_tmp56
    _tmp68 = r*(-_tmp58 - _tmp59 + _tmp63 + _tmp67)
    _tmp69 = r*(_tmp65 + _tmp67)
    _tmp70 = J2 + _tmp43
    _tmp71 = _tmp51 + _tmp70
    _tmp72 = th2_dot**2
    _tmp73 = (1/2)*_tmp50
    _tmp74 = _tmp36*_tmp4
    _tmp75 = math.sin(th2)
    _tmp76 = _tmp75*l1
    _tmp77 = _tmp35*_tmp76
    _tmp78 = _tmp3*_tmp77
    _tmp79 = _tmp74 + _tmp78
    _tmp80 = _tmp50*th2_dot
    _tmp81 = 2*th2_dot
    _tmp82 = _tmp74*_tmp81 + _tmp78*_tmp81
    _tmp83 = th1_dot**2
    _tmp84 = _tmp27*_tmp4
    _tmp85 = _tmp29*_tmp84
    _tmp86 = _tmp31*_tmp84
    _tmp87 = (1/2)*_tmp44
    _tmp88 = _tmp29*_tmp87
    _tmp89 = _tmp31*_tmp87
    _tmp90 = _tmp73 + _tmp88 + _tmp89
    _tmp91 = theta_r_dot**2
    _tmp92 = _tmp26*_tmp39*d0
    _tmp93 = _tmp26*_tmp38
    _tmp94 = _tmp93*l
    _tmp95 = _tmp94*m1
    _tmp96 = _tmp94*m2
    _tmp97 = _tmp44*_tmp93
    _tmp98 = _tmp29*_tmp97
    _tmp99 = _tmp31*_tmp97
    _tmp100 = _tmp50*_tmp93
    _tmp101 = -_tmp100 - _tmp92 - _tmp95 - _tmp96 - _tmp98 - _tmp99
    _tmp102 = _tmp3*r
    _tmp103 = _tmp102*th1_dot
    _tmp104 = _tmp103*_tmp45
    _tmp105 = _tmp103*_tmp48
    _tmp106 = _tmp103*_tmp50
    _tmp107 = _tmp102*_tmp80
    _tmp108 = _tmp47*r
    _tmp109 = _tmp108*th1_dot
    _tmp110 = _tmp109*_tmp27
    _tmp111 = _tmp110*_tmp29
    _tmp112 = _tmp110*_tmp31
    _tmp113 = _tmp109*_tmp36
    _tmp114 = _tmp108*_tmp36*th2_dot
    _tmp115 = _tmp77*th2_dot
    _tmp116 = _tmp115*_tmp46*r
    _tmp117 = _tmp111 + _tmp112 + _tmp113 + _tmp114 + _tmp116
    _tmp118 = _tmp104 + _tmp105 + _tmp106 + _tmp107
    _tmp119 = _tmp100*theta_r_dot + _tmp92*theta_r_dot + _tmp95*theta_r_dot + _tmp96*theta_r_dot + _tmp98*theta_r_dot + _tmp99*theta_r_dot
    _tmp120 = theta_l_dot**2
    _tmp121 = _tmp117 + _tmp118
    _tmp122 = 2*theta_r_dot
    _tmp123 = _tmp27*_tmp94
    _tmp124 = _tmp123*_tmp29
    _tmp125 = _tmp123*_tmp31
    _tmp126 = _tmp36*_tmp94
    _tmp127 = _tmp26*_tmp3
    _tmp128 = _tmp127*_tmp73 + _tmp127*_tmp88 + _tmp127*_tmp89
    _tmp129 = _tmp103*_tmp76
    _tmp130 = _tmp76*_tmp93
    _tmp131 = _tmp34*_tmp94
    _tmp132 = (1/2)*_tmp127*_tmp49
    _tmp133 = _tmp130 + _tmp131
    _tmp134 = _tmp7*theta_l_dot
    _tmp135 = _tmp7*theta_r_dot
    _tmp136 = _tmp8*theta_r_dot
    _tmp137 = _tmp0*_tmp3*l*theta_l_dot - _tmp134 - _tmp135 - _tmp136
    _tmp138 = _tmp5*theta_r_dot
    _tmp139 = _tmp1*theta_l_dot + _tmp1*theta_r_dot - _tmp138 + _tmp5*theta_l_dot
    _tmp140 = r*theta_r_dot
    _tmp141 = _tmp140*_tmp23 - _tmp21*_tmp3*l2*r*theta_l_dot + _tmp22*th1_dot + _tmp22*th2_dot
    _tmp142 = _tmp140*_tmp20 + _tmp141 - _tmp18*_tmp3*l1*r*theta_l_dot + _tmp19*th1_dot
    _tmp143 = _tmp102*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp134*r - _tmp135*r - _tmp136*r - _tmp142)
    _tmp144 = -_tmp14*_tmp3*l2*r*theta_l_dot + _tmp140*_tmp16 + _tmp15*th1_dot + _tmp15*th2_dot
    _tmp145 = -_tmp10*_tmp3*l1*r*theta_l_dot + _tmp11*th1_dot + _tmp12*_tmp140 + _tmp144
    _tmp146 = _tmp102*((1/2)*_tmp0*r*theta_l_dot + (1/2)*_tmp0*r*theta_r_dot - _tmp138*r - _tmp145 + _tmp2*_tmp3*l*r*theta_l_dot)
    JT = [[_tmp6*r, r*(_tmp7 - _tmp8), r*(_tmp17 + _tmp6), r*((1/2)*_tmp2 - _tmp24 - _tmp8), ], [r*(_tmp1 - _tmp5), _tmp25*r, r*((1/2)*_tmp0 - _tmp17 - _tmp5), r*(_tmp24 + _tmp25), ], [0, 0, -_tmp11 - _tmp15, _tmp19 + _tmp22, ], [0, 0, -_tmp15, _tmp22, ], ]
    Mr = [[_tmp26*(_tmp30 + _tmp32 + _tmp37 + _tmp54), _tmp55, _tmp64, _tmp66, ], [_tmp55, _tmp26*(-_tmp30 - _tmp32 - _tmp37 + _tmp54), _tmp68, _tmp69, ], [_tmp64, _tmp68, J1 + _tmp41 + _tmp42 + _tmp52 + _tmp70, _tmp71, ], [_tmp66, _tmp69, _tmp71, _tmp70, ], ]
    Vr = [r*(_tmp101*_tmp91 + _tmp72*(-_tmp73 + _tmp79) + _tmp83*(_tmp74 + _tmp85 + _tmp86 - _tmp90) + th1_dot*(-_tmp80 + _tmp82) + theta_l_dot*(-_tmp111 - _tmp112 - _tmp113 - _tmp114 - _tmp116 + _tmp118 + _tmp119) + theta_r_dot*(-_tmp104 - _tmp105 - _tmp106 - _tmp107 + _tmp117)), r*(_tmp101*_tmp120 - _tmp121*theta_r_dot + _tmp72*(-_tmp73 - _tmp79) + _tmp83*(-_tmp74 - _tmp85 - _tmp86 - _tmp90) + th1_dot*(-_tmp80 - _tmp82) + theta_l_dot*(_tmp119 + _tmp121)), -_tmp102*_tmp115*_tmp122 + _tmp120*(-_tmp128 + _tmp26*_tmp27*_tmp38*l*l1*m2 + _tmp26*_tmp27*_tmp38*l*lc1*m1 + _tmp26*_tmp34*_tmp38*l*lc2*m2) - _tmp72*_tmp77 - _tmp77*_tmp81*th1_dot + _tmp91*(_tmp124 + _tmp125 + _tmp126 + _tmp128) + theta_l_dot*(-_tmp122*_tmp124 - _tmp122*_tmp125 - _tmp122*_tmp126 + 2*_tmp3*_tmp75*l1*lc2*m2*r*th2_dot), _tmp35*(_tmp120*(-_tmp132 + _tmp133) + _tmp122*_tmp129 + _tmp76*_tmp83 + _tmp91*(_tmp132 + _tmp133) + theta_l_dot*(-_tmp122*_tmp130 - _tmp122*_tmp131 - 2*_tmp129)), ]
    Jdv = [-_tmp127*_tmp137*theta_l_dot + _tmp137*_tmp26*_tmp3*theta_r_dot, -_tmp127*_tmp139*theta_l_dot + _tmp139*_tmp26*_tmp3*theta_r_dot, -_tmp141*th2_dot - _tmp142*th1_dot - _tmp143*theta_l_dot + _tmp143*theta_r_dot, -_tmp144*th2_dot - _tmp145*th1_dot - _tmp146*theta_l_dot + _tmp146*theta_r_dot, ]
    _a0_0 = JT[0][0]
    _a0_1 = JT[0][1]
    _a0_2 = JT[0][2]
    _a0_3 = JT[0][3]
    _b0_0 = Mr[0][0]
    _b0_1 = Mr[0][1]
    _b0_2 = Mr[0][2]
    _b0_3 = Mr[0][3]
    _a1_0 = JT[1][0]
    _a1_1 = JT[1][1]
    _a1_2 = JT[1][2]
    _a1_3 = JT[1][3]
    _b1_0 = Mr[1][0]
    _b1_1 = Mr[1][1]
    _b1_2 = Mr[1][2]
    _b1_3 = Mr[1][3]
    _a2_0 = JT[2][0]
    _a2_1 = JT[2][1]
    _a2_2 = JT[2][2]
    _a2_3 = JT[2][3]
    _b2_0 = Mr[2][0]
    _b2_1 = Mr[2][1]
    _b2_2 = Mr[2][2]
    _b2_3 = Mr[2][3]
    _a3_0 = JT[3][0]
    _a3_1 = JT[3][1]
    _a3_2 = JT[3][2]
    _a3_3 = JT[3][3]
    _b3_0 = Mr[3][0]
    _b3_1 = Mr[3][1]
    _b3_2 = Mr[3][2]
    _b3_3 = Mr[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Z = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    ZT = _transpose(Z)
    _a0_0 = JT[0][0]
    _a0_1 = JT[0][1]
    _a0_2 = JT[0][2]
    _a0_3 = JT[0][3]
    _b0_0 = ZT[0][0]
    _b0_1 = ZT[0][1]
    _b0_2 = ZT[0][2]
    _b0_3 = ZT[0][3]
    _a1_0 = JT[1][0]
    _a1_1 = JT[1][1]
    _a1_2 = JT[1][2]
    _a1_3 = JT[1][3]
    _b1_0 = ZT[1][0]
    _b1_1 = ZT[1][1]
    _b1_2 = ZT[1][2]
    _b1_3 = ZT[1][3]
    _a2_0 = JT[2][0]
    _a2_1 = JT[2][1]
    _a2_2 = JT[2][2]
    _a2_3 = JT[2][3]
    _b2_0 = ZT[2][0]
    _b2_1 = ZT[2][1]
    _b2_2 = ZT[2][2]
    _b2_3 = ZT[2][3]
    _a3_0 = JT[3][0]
    _a3_1 = JT[3][1]
    _a3_2 = JT[3][2]
    _a3_3 = JT[3][3]
    _b3_0 = ZT[3][0]
    _b3_1 = ZT[3][1]
    _b3_2 = ZT[3][2]
    _b3_3 = ZT[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Mbar = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    _a0_0 = JT[0][0]
    _a0_1 = JT[0][1]
    _a0_2 = JT[0][2]
    _a0_3 = JT[0][3]
    _b0_0 = Vr[0]
    _a1_0 = JT[1][0]
    _a1_1 = JT[1][1]
    _a1_2 = JT[1][2]
    _a1_3 = JT[1][3]
    _b1_0 = Vr[1]
    _a2_0 = JT[2][0]
    _a2_1 = JT[2][1]
    _a2_2 = JT[2][2]
    _a2_3 = JT[2][3]
    _b2_0 = Vr[2]
    _a3_0 = JT[3][0]
    _a3_1 = JT[3][1]
    _a3_2 = JT[3][2]
    _a3_3 = JT[3][3]
    _b3_0 = Vr[3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    a = [_inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19)), _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19)), _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25)), _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25)), ]
    b = _matvec(Mbar, Jdv)
    out = _sub(a, b)
    return out


def task_operational_bias(q, eta, p):
    """Vbar = J^-T V' - Mbar J' eta (task, eq. 24).

    Returns shape (..., 4).
    """
    # Inputs
    q = np.asarray(q, dtype=float)
    eta = np.asarray(eta, dtype=float)
    p = np.asarray(p, dtype=float)
    if q.ndim == 1 and eta.ndim == 1 and p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_operational_bias_single(q.tolist(), eta.tolist(), p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(q, eta, p)
    _, _, phi, th1, th2, = _split(q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _split(p)
    # Intermediate terms (147)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = 1/b
    _tmp4 = _tmp3*l
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp1 + _tmp5
    _tmp7 = (1/2)*_tmp2
    _tmp8 = _tmp0*_tmp4
    _tmp9 = phi + th1
    _tmp10 = np.sin(_tmp9)
    _tmp11 = _tmp10*l1
    _tmp12 = _tmp11*_tmp3
    _tmp13 = _tmp9 + th2
    _tmp14 = np.sin(_tmp13)
    _tmp15 = _tmp14*l2
    _tmp16 = _tmp15*_tmp3
    _tmp17 = _tmp12 + _tmp16
    _tmp18 = np.cos(_tmp9)
    _tmp19 = _tmp18*l1
    _tmp20 = _tmp19*_tmp3
    _tmp21 = np.cos(_tmp13)
    _tmp22 = _tmp21*l2
    _tmp23 = _tmp22*_tmp3
    _tmp24 = _tmp20 + _tmp23
    _tmp25 = _tmp7 + _tmp8
    _tmp26 = r**2
    _tmp27 = np.sin(th1)
    _tmp28 = _tmp27*_tmp3
    _tmp29 = l1*m2
    _tmp30 = _tmp28*_tmp29
    _tmp31 = lc1*m1
    _tmp32 = _tmp28*_tmp31
    _tmp33 = th1 + th2
    _tmp34 = np.sin(_tmp33)
    _tmp35 = lc2*m2
    _tmp36 = _tmp34*_tmp35
    _tmp37 = _tmp3*_tmp36
    _tmp38 = 1/b**2
    _tmp39 = _tmp38*m0
    _tmp40 = _tmp38*l**2
    _tmp41 = lc1**2*m1
    _tmp42 = l1**2*m2
    _tmp43 = lc2**2*m2
    _tmp44 = np.cos(th1)
    _tmp45 = _tmp29*_tmp44
    _tmp46 = 2*_tmp38
    _tmp47 = _tmp46*l
    _tmp48 = _tmp31*_tmp44
    _tmp49 = np.cos(_tmp33)
    _tmp50 = _tmp35*_tmp49
    _tmp51 = _tmp35*l1*np.cos(th2)
    _tmp52 = 2*_tmp51
    _tmp53 = J0*_tmp38 + J1*_tmp38 + J2*_tmp38 + _tmp38*_tmp41 + _tmp38*_tmp42 + _tmp38*_tmp43 + _tmp38*_tmp52 + _tmp39*d0**2 + _tmp40*m1 + _tmp40*m2 + _tmp45*_tmp47 + _tmp47*_tmp48 + _tmp47*_tmp50
    _tmp54 = _tmp53 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp55 = _tmp26*(-_tmp53 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp56 = (1/2)*_tmp36
    _tmp57 = (1/2)*_tmp27
    _tmp58 = _tmp29*_tmp57
    _tmp59 = _tmp31*_tmp57
    _tmp60 = _tmp4*_tmp44
    _tmp61 = _tmp3*_tmp51
    _tmp62 = J2*_tmp3 + _tmp3*_tmp43 + _tmp4*_tmp50
    _tmp63 = J1*_tmp3 + _tmp29*_tmp60 + _tmp3*_tmp41 + _tmp3*_tmp42 + _tmp31*_tmp60 + 2*_tmp61 + _tmp62
    _tmp64 = -r*(_tmp56 + _tmp58 + _tmp59 + _tmp63)
    _tmp65 = _tmp61 + _tmp62
    _tmp66 = -r*(_tmp56 + _tmp65)
    _tmp67 = -_tmp56
    _tmp68 = r*(-_tmp58 - _tmp59 + _tmp63 + _tmp67)
    _tmp69 = r*(_tmp65 + _tmp67)
    _tmp70 = J2 + _tmp43
    _tmp71 = _tmp51 + _tmp70
    _tmp72 = th2_dot**2
    _tmp73 = (1/2)*_tmp50
    _tmp74 = _tmp36*_tmp4
    _tmp75 = np.sin(th2)
    _tmp76 = _tmp75*l1
    _tmp77 = _tmp35*_tmp76
    _tmp78 = _tmp3*_tmp77
    _tmp79 = _tmp74 + _tmp78
    _tmp80 = _tmp50*th2_dot
    _tmp81 = 2*th2_dot
    _tmp82 = _tmp74*_tmp81 + _tmp78*_tmp81
    _tmp83 = th1_dot**2
    _tmp84 = _tmp27*_tmp4
    _tmp85 = _tmp29*_tmp84
    _tmp86 = _tmp31*_tmp84
    _tmp87 = (1/2)*_tmp44
    _tmp88 = _tmp29*_tmp87
    _tmp89 = _tmp31*_tmp87
    _tmp90 = _tmp73 + _tmp88 + _tmp89
    _tmp91 = theta_r_dot**2
    _tmp92 = _tmp26*_tmp39*d0
    _tmp93 = _tmp26*_tmp38
    _tmp94 = _tmp93*l
    _tmp95 = _tmp94*m1
    _tmp96 = _tmp94*m2
    _tmp97 = _tmp44*_tmp93
    _tmp98 = _tmp29*_tmp97
    _tmp99 = _tmp31*_tmp97
    _tmp100 = _tmp50*_tmp93
    _tmp101 = -_tmp100 - _tmp92 - _tmp95 - _tmp96 - _tmp98 - _tmp99
    _tmp102 = _tmp3*r
    _tmp103 = _tmp102*th1_dot
    _tmp104 = _tmp103*_tmp45
    _tmp105 = _tmp103*_tmp48
    _tmp106 = _tmp103*_tmp50
    _tmp107 = _tmp102*_tmp80
    _tmp108 = _tmp47*r
    _tmp109 = _tmp108*th1_dot
    _tmp110 = _tmp109*_tmp27
    _tmp111 = _tmp110*_tmp29
    _tmp112 = _tmp110*_tmp31
    _tmp113 = _tmp109*_tmp36
    _tmp114 = _tmp108*_tmp36*th2_dot
    _tmp115 = _tmp77*th2_dot
    _tmp116 = _tmp115*_tmp46*r
    _tmp117 = _tmp111 + _tmp112 + _tmp113 + _tmp114 + _tmp116
    _tmp118 = _tmp104 + _tmp105 + _tmp106 + _tmp107
    _tmp119 = _tmp100*theta_r_dot + _tmp92*theta_r_dot + _tmp95*theta_r_dot + _tmp96*theta_r_dot + _tmp98*theta_r_dot + _tmp99*theta_r_dot
    _tmp120 = theta_l_dot**2
    _tmp121 = _tmp117 + _tmp118
    _tmp122 = 2*theta_r_dot
    _tmp123 = _tmp27*_tmp94
    _tmp124 = _tmp123*_tmp29
    _tmp125 = _tmp123*_tmp31
    _tmp126 = _tmp36*_tmp94
    _tmp127 = _tmp26*_tmp3
    _tmp128 = _tmp127*_tmp73 + _tmp127*_tmp88 + _tmp127*_tmp89
    _tmp129 = _tmp103*_tmp76
    _tmp130 = _tmp76*_tmp93
    _tmp131 = _tmp34*_tmp94
    _tmp132 = (1/2)*_tmp127*_tmp49
    _tmp133 = _tmp130 + _tmp131
    _tmp134 = _tmp7*theta_l_dot
    _tmp135 = _tmp7*theta_r_dot
    _tmp136 = _tmp8*theta_r_dot
    _tmp137 = _tmp0*_tmp3*l*theta_l_dot - _tmp134 - _tmp135 - _tmp136
    _tmp138 = _tmp5*theta_r_dot
    _tmp139 = _tmp1*theta_l_dot + _tmp1*theta_r_dot - _tmp138 + _tmp5*theta_l_dot
    _tmp140 = r*theta_r_dot
    _tmp141 = _tmp140*_tmp23 - _tmp21*_tmp3*l2*r*theta_l_dot + _tmp22*th1_dot + _tmp22*th2_dot
    _tmp142 = _tmp140*_tmp20 + _tmp141 - _tmp18*_tmp3*l1*r*theta_l_dot + _tmp19*th1_dot
    _tmp143 = _tmp102*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp134*r - _tmp135*r - _tmp136*r - _tmp142)
    _tmp144 = -_tmp14*_tmp3*l2*r*theta_l_dot + _tmp140*_tmp16 + _tmp15*th1_dot + _tmp15*th2_dot
    _tmp145 = -_tmp10*_tmp3*l1*r*theta_l_dot + _tmp11*th1_dot + _tmp12*_tmp140 + _tmp144
    _tmp146 = _tmp102*((1/2)*_tmp0*r*theta_l_dot + (1/2)*_tmp0*r*theta_r_dot - _tmp138*r - _tmp145 + _tmp2*_tmp3*l*r*theta_l_dot)
    # Outputs
    JT = np.zeros(_batch + (4, 4))
    JT[..., 0, 0] = _tmp6*r
    JT[..., 0, 1] = r*(_tmp7 - _tmp8)
    JT[..., 0, 2] = r*(_tmp17 + _tmp6)
    JT[..., 0, 3] = r*((1/2)*_tmp2 - _tmp24 - _tmp8)
    JT[..., 1, 0] = r*(_tmp1 - _tmp5)
    JT[..., 1, 1] = _tmp25*r
    JT[..., 1, 2] = r*((1/2)*_tmp0 - _tmp17 - _tmp5)
    JT[..., 1, 3] = r*(_tmp24 + _tmp25)
    JT[..., 2, 2] = -_tmp11 - _tmp15
    JT[..., 2, 3] = _tmp19 + _tmp22
    JT[..., 3, 2] = -_tmp15
    JT[..., 3, 3] = _tmp22
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp26*(_tmp30 + _tmp32 + _tmp37 + _tmp54)
    Mr[..., 0, 1] = _tmp55
    Mr[..., 0, 2] = _tmp64
    Mr[..., 0, 3] = _tmp66
    Mr[..., 1, 0] = _tmp55
    Mr[..., 1, 1] = _tmp26*(-_tmp30 - _tmp32 - _tmp37 + _tmp54)
    Mr[..., 1, 2] = _tmp68
    Mr[..., 1, 3] = _tmp69
    Mr[..., 2, 0] = _tmp64
    Mr[..., 2, 1] = _tmp68
    Mr[..., 2, 2] = J1 + _tmp41 + _tmp42 + _tmp52 + _tmp70
    Mr[..., 2, 3] = _tmp71
    Mr[..., 3, 0] = _tmp66
    Mr[..., 3, 1] = _tmp69
    Mr[..., 3, 2] = _tmp71
    Mr[..., 3, 3] = _tmp70
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = r*(_tmp101*_tmp91 + _tmp72*(-_tmp73 + _tmp79) + _tmp83*(_tmp74 + _tmp85 + _tmp86 - _tmp90) + th1_dot*(-_tmp80 + _tmp82) + theta_l_dot*(-_tmp111 - _tmp112 - _tmp113 - _tmp114 - _tmp116 + _tmp118 + _tmp119) + theta_r_dot*(-_tmp104 - _tmp105 - _tmp106 - _tmp107 + _tmp117))
    Vr[..., 1] = r*(_tmp101*_tmp120 - _tmp121*theta_r_dot + _tmp72*(-_tmp73 - _tmp79) + _tmp83*(-_tmp74 - _tmp85 - _tmp86 - _tmp90) + th1_dot*(-_tmp80 - _tmp82) + theta_l_dot*(_tmp119 + _tmp121))
    Vr[..., 2] = -_tmp102*_tmp115*_tmp122 + _tmp120*(-_tmp128 + _tmp26*_tmp27*_tmp38*l*l1*m2 + _tmp26*_tmp27*_tmp38*l*lc1*m1 + _tmp26*_tmp34*_tmp38*l*lc2*m2) - _tmp72*_tmp77 - _tmp77*_tmp81*th1_dot + _tmp91*(_tmp124 + _tmp125 + _tmp126 + _tmp128) + theta_l_dot*(-_tmp122*_tmp124 - _tmp122*_tmp125 - _tmp122*_tmp126 + 2*_tmp3*_tmp75*l1*lc2*m2*r*th2_dot)
    Vr[..., 3] = _tmp35*(_tmp120*(-_tmp132 + _tmp133) + _tmp122*_tmp129 + _tmp76*_tmp83 + _tmp91*(_tmp132 + _tmp133) + theta_l_dot*(-_tmp122*_tmp130 - _tmp122*_tmp131 - 2*_tmp129))
    Jdv = np.zeros(_batch + (4,))
    Jdv[..., 0] = -_tmp127*_tmp137*theta_l_dot + _tmp137*_tmp26*_tmp3*theta_r_dot
    Jdv[..., 1] = -_tmp127*_tmp139*theta_l_dot + _tmp139*_tmp26*_tmp3*theta_r_dot
    Jdv[..., 2] = -_tmp141*th2_dot - _tmp142*th1_dot - _tmp143*theta_l_dot + _tmp143*theta_r_dot
    Jdv[..., 3] = -_tmp144*th2_dot - _tmp145*th1_dot - _tmp146*theta_l_dot + _tmp146*theta_r_dot
    # Z = JT^-1 Mr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(Mr.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Z = np.zeros(_batch + (4, 4))
    Z[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    Z[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    Z[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    Z[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    Z[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    Z[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    Z[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    Z[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    Z[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    Z[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    Z[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    Z[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    Z[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    Z[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    Z[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    Z[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    ZT = np.swapaxes(Z, -1, -2)
    # Mbar = JT^-1 ZT (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(ZT.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    Mbar = np.zeros(_batch + (4, 4))
    Mbar[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    Mbar[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    Mbar[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    Mbar[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    Mbar[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    Mbar[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    Mbar[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    Mbar[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    Mbar[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    Mbar[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    Mbar[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    Mbar[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    Mbar[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    Mbar[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    Mbar[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    Mbar[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    # a = JT^-1 Vr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(JT.reshape(_batch + (16,)))
    _b0_0, _b1_0, _b2_0, _b3_0, = _split(Vr.reshape(_batch + (4,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    a = np.zeros(_batch + (4,))
    a[..., 0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19))
    a[..., 1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19))
    a[..., 2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25))
    a[..., 3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25))
    b = np.matmul(Mbar, Jdv[..., None])[..., 0]
    out = a - b
    # Total ops: 489
    return out
