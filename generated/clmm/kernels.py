# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e6798b9216904f814ecde721d41a9712a5ad639513bc5360a0b28c444c7551c6
# content:  sha256:e8eb807bcd346deb51ecb295cd7dd8f72b1a533a1d45516ddb7448903ebe26f2
"""Car-like (tricycle) mobile manipulator (CLMM), paper 001: NumPy kernels.

Source: paper 001 (planning and model-based control of mobile manipulators), eq. (8)-(15).
Speeds w: u1, u2 are eq. (11)'s platform-frame velocity of F, then the joint rates; omega r = hypot(u1, u2), gamma = atan2(u2, u1). Geometry (Fig. 2): l1 = 0.30, l_c1 = 0.15, l2 = 0.35, l_c2 = 0.12 m; the platform's centre of mass is the rear axle centre G, d0 = 0 by default.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "clmm"
PARAMS = ("m0", "J0", "m1", "J1", "m2", "J2", "l1", "l2", "lc1", "lc2", "l", "r", "d0", )
DEFAULTS = np.array([50.0, 1.417, 4.0, 0.03, 3.5, 0.036, 0.3, 0.35, 0.15, 0.12, 0.3, 0.1, 0.0, ])
COORDINATES = ("x_F", "y_F", "phi", "th1", "th2", )
SPEEDS = ("u1", "u2", "th1_dot", "th2_dot", )
INPUTS = ("f_1", "f_2", "tau_1", "tau_2", )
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
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map [x_F\u0027, y_F\u0027] = R(phi) [u1, u2]: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"]},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)"},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)"},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)"},
    "task_output": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "mount point F and end effector E, x = [x_F, y_F, x_E, y_E]: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"]},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [4, 4], "meaning": "decoupling matrix Phi (task)"},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "drift of y^(r) = drift + Phi u (task)"},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)"},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set"},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 5], "meaning": "Jacobian of the det Phi factors (task) with respect to q"},
    "task_tracking_terms": {"args": ["q", "eta", "p"], "shape": [46], "meaning": "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (task)", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot", "Phi11", "Phi12", "Phi13", "Phi14", "Phi21", "Phi22", "Phi23", "Phi24", "Phi31", "Phi32", "Phi33", "Phi34", "Phi41", "Phi42", "Phi43", "Phi44", "drift1", "drift2", "drift3", "drift4", "factor1", "factor2", "factor3", "dfactor1_dx_F", "dfactor1_dy_F", "dfactor1_dphi", "dfactor1_dth1", "dfactor1_dth2", "dfactor2_dx_F", "dfactor2_dy_F", "dfactor2_dphi", "dfactor2_dth1", "dfactor2_dth2", "dfactor3_dx_F", "dfactor3_dy_F", "dfactor3_dphi", "dfactor3_dth1", "dfactor3_dth2"]},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [4], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)"},
}


def _mass_matrix_single(q, p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = p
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(p)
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = p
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _split(p)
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
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    out = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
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
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    out = np.zeros(_batch + (5, 4))
    out[..., 0, 0] = _tmp0
    out[..., 0, 1] = -_tmp1
    out[..., 1, 0] = _tmp1
    out[..., 1, 1] = _tmp0
    out[..., 3, 2] = 1
    out[..., 4, 3] = 1
    # Total ops: 3
    return out


def _constraint_matrix_single(q, p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _, _, _, _, _, _, _, _, _, _, l, _, _, = p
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(p)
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = p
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = l*phi_dot + x_F_dot*np.sin(phi) - y_F_dot*np.cos(phi)
    # Total ops: 7
    return out


def _null_space_single(q, p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _, _, _, _, _, _, _, _, _, _, l, _, _, = p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    out = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [0, 1/l, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(p)
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    out = np.zeros(_batch + (5, 4))
    out[..., 0, 0] = _tmp0
    out[..., 0, 1] = -_tmp1
    out[..., 1, 0] = _tmp1
    out[..., 1, 1] = _tmp0
    out[..., 2, 1] = 1/l
    out[..., 3, 2] = 1
    out[..., 4, 3] = 1
    # Total ops: 4
    return out


def _reduced_mass_matrix_single(q, p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = p
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = math.sin(th1)
    _tmp3 = l1*m2
    _tmp4 = lc1*m1
    _tmp5 = th1 + th2
    _tmp6 = lc2*m2
    _tmp7 = _tmp6*math.sin(_tmp5)
    _tmp8 = _tmp2*_tmp3 + _tmp2*_tmp4 + _tmp7
    _tmp9 = -_tmp1*_tmp8
    _tmp10 = -_tmp8
    _tmp11 = -_tmp7
    _tmp12 = 1/l**2
    _tmp13 = lc1**2*m1
    _tmp14 = l1**2*m2
    _tmp15 = lc2**2*m2
    _tmp16 = math.cos(th1)
    _tmp17 = _tmp16*_tmp3
    _tmp18 = 2*_tmp1
    _tmp19 = _tmp16*_tmp4
    _tmp20 = _tmp6*math.cos(_tmp5)
    _tmp21 = _tmp3*lc2*math.cos(th2)
    _tmp22 = 2*_tmp21
    _tmp23 = J2*_tmp1 + _tmp1*_tmp15 + _tmp20
    _tmp24 = J1*_tmp1 + _tmp1*_tmp13 + _tmp1*_tmp14 + _tmp17 + _tmp18*_tmp21 + _tmp19 + _tmp23
    _tmp25 = _tmp1*_tmp21 + _tmp23
    _tmp26 = J2 + _tmp15
    _tmp27 = _tmp21 + _tmp26
    out = [[_tmp0 + m0, _tmp9, _tmp10, _tmp11, ], [_tmp9, J0*_tmp12 + J1*_tmp12 + J2*_tmp12 + _tmp0 + _tmp12*_tmp13 + _tmp12*_tmp14 + _tmp12*_tmp15 + _tmp12*_tmp22 + _tmp12*d0**2*m0 + _tmp17*_tmp18 + _tmp18*_tmp19 + _tmp18*_tmp20, _tmp24, _tmp25, ], [_tmp10, _tmp24, J1 + _tmp13 + _tmp14 + _tmp22 + _tmp26, _tmp27, ], [_tmp11, _tmp25, _tmp27, _tmp26, ], ]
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(p)
    # Intermediate terms (28)
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = np.sin(th1)
    _tmp3 = l1*m2
    _tmp4 = lc1*m1
    _tmp5 = th1 + th2
    _tmp6 = lc2*m2
    _tmp7 = _tmp6*np.sin(_tmp5)
    _tmp8 = _tmp2*_tmp3 + _tmp2*_tmp4 + _tmp7
    _tmp9 = -_tmp1*_tmp8
    _tmp10 = -_tmp8
    _tmp11 = -_tmp7
    _tmp12 = 1/l**2
    _tmp13 = lc1**2*m1
    _tmp14 = l1**2*m2
    _tmp15 = lc2**2*m2
    _tmp16 = np.cos(th1)
    _tmp17 = _tmp16*_tmp3
    _tmp18 = 2*_tmp1
    _tmp19 = _tmp16*_tmp4
    _tmp20 = _tmp6*np.cos(_tmp5)
    _tmp21 = _tmp3*lc2*np.cos(th2)
    _tmp22 = 2*_tmp21
    _tmp23 = J2*_tmp1 + _tmp1*_tmp15 + _tmp20
    _tmp24 = J1*_tmp1 + _tmp1*_tmp13 + _tmp1*_tmp14 + _tmp17 + _tmp18*_tmp21 + _tmp19 + _tmp23
    _tmp25 = _tmp1*_tmp21 + _tmp23
    _tmp26 = J2 + _tmp15
    _tmp27 = _tmp21 + _tmp26
    # Outputs
    out = np.zeros(_batch + (4, 4))
    out[..., 0, 0] = _tmp0 + m0
    out[..., 0, 1] = _tmp9
    out[..., 0, 2] = _tmp10
    out[..., 0, 3] = _tmp11
    out[..., 1, 0] = _tmp9
    out[..., 1, 1] = J0*_tmp12 + J1*_tmp12 + J2*_tmp12 + _tmp0 + _tmp12*_tmp13 + _tmp12*_tmp14 + _tmp12*_tmp15 + _tmp12*_tmp22 + _tmp12*d0**2*m0 + _tmp17*_tmp18 + _tmp18*_tmp19 + _tmp18*_tmp20
    out[..., 1, 2] = _tmp24
    out[..., 1, 3] = _tmp25
    out[..., 2, 0] = _tmp10
    out[..., 2, 1] = _tmp24
    out[..., 2, 2] = J1 + _tmp13 + _tmp14 + _tmp22 + _tmp26
    out[..., 2, 3] = _tmp27
    out[..., 3, 0] = _tmp11
    out[..., 3, 1] = _tmp25
    out[..., 3, 2] = _tmp27
    out[..., 3, 3] = _tmp26
    # Total ops: 82
    return out


def _reduced_bias_single(q, eta, p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = p
    _tmp0 = th1 + th2
    _tmp1 = math.cos(_tmp0)
    _tmp2 = lc2*m2
    _tmp3 = _tmp1*_tmp2
    _tmp4 = 2*th2_dot
    _tmp5 = _tmp4*th1_dot
    _tmp6 = th2_dot**2
    _tmp7 = th1_dot**2
    _tmp8 = math.cos(th1)
    _tmp9 = l1*m2
    _tmp10 = _tmp8*_tmp9
    _tmp11 = lc1*m1
    _tmp12 = _tmp11*_tmp8
    _tmp13 = 1/l
    _tmp14 = _tmp13*m2
    _tmp15 = _tmp14*l1
    _tmp16 = 2*th1_dot
    _tmp17 = _tmp16*_tmp8
    _tmp18 = _tmp13*m1
    _tmp19 = _tmp18*lc1
    _tmp20 = _tmp14*lc2
    _tmp21 = _tmp1*_tmp20
    _tmp22 = u2**2
    _tmp23 = 1/l**2
    _tmp24 = _tmp23*d0*m0
    _tmp25 = _tmp10*_tmp23
    _tmp26 = _tmp12*_tmp23
    _tmp27 = _tmp23*_tmp3
    _tmp28 = math.sin(_tmp0)
    _tmp29 = _tmp2*_tmp28
    _tmp30 = math.sin(th2)
    _tmp31 = _tmp30*l1
    _tmp32 = _tmp20*_tmp31
    _tmp33 = math.sin(th1)
    _tmp34 = _tmp18*u2
    _tmp35 = _tmp14*u2
    _tmp36 = _tmp15*_tmp33
    _tmp37 = _tmp19*_tmp33
    _tmp38 = _tmp30*_tmp9*lc2
    _tmp39 = _tmp20*_tmp28
    _tmp40 = _tmp35*lc2
    _tmp41 = _tmp13*u2
    out = [_tmp22*(-_tmp14 - _tmp18 - _tmp24 - _tmp25 - _tmp26 - _tmp27) - _tmp3*_tmp5 - _tmp3*_tmp6 + _tmp7*(-_tmp10 - _tmp12 - _tmp3) + u2*(-_tmp15*_tmp17 - _tmp16*_tmp21 - _tmp17*_tmp19 - _tmp21*_tmp4), _tmp6*(-_tmp29 - _tmp32) + _tmp7*(-_tmp11*_tmp33 - _tmp29 - _tmp33*_tmp9) + th1_dot*(-_tmp29*_tmp4 - _tmp32*_tmp4) + u1*(_tmp24*u2 + _tmp25*u2 + _tmp26*u2 + _tmp27*u2 + _tmp34 + _tmp35) + u2*(-_tmp16*_tmp36 - _tmp16*_tmp37 - _tmp16*_tmp39 - _tmp23*_tmp38*_tmp4 - _tmp39*_tmp4), _tmp22*(_tmp36 + _tmp37 + _tmp39) - _tmp31*_tmp4*_tmp40 - _tmp38*_tmp5 - _tmp38*_tmp6 + u1*(_tmp1*_tmp40 + _tmp34*_tmp8*lc1 + _tmp35*_tmp8*l1), _tmp2*(_tmp1*_tmp41*u1 + _tmp16*_tmp31*_tmp41 + _tmp22*(_tmp13*_tmp28 + _tmp23*_tmp31) + _tmp31*_tmp7), ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _split(p)
    # Intermediate terms (42)
    _tmp0 = th1 + th2
    _tmp1 = np.cos(_tmp0)
    _tmp2 = lc2*m2
    _tmp3 = _tmp1*_tmp2
    _tmp4 = 2*th2_dot
    _tmp5 = _tmp4*th1_dot
    _tmp6 = th2_dot**2
    _tmp7 = th1_dot**2
    _tmp8 = np.cos(th1)
    _tmp9 = l1*m2
    _tmp10 = _tmp8*_tmp9
    _tmp11 = lc1*m1
    _tmp12 = _tmp11*_tmp8
    _tmp13 = 1/l
    _tmp14 = _tmp13*m2
    _tmp15 = _tmp14*l1
    _tmp16 = 2*th1_dot
    _tmp17 = _tmp16*_tmp8
    _tmp18 = _tmp13*m1
    _tmp19 = _tmp18*lc1
    _tmp20 = _tmp14*lc2
    _tmp21 = _tmp1*_tmp20
    _tmp22 = u2**2
    _tmp23 = 1/l**2
    _tmp24 = _tmp23*d0*m0
    _tmp25 = _tmp10*_tmp23
    _tmp26 = _tmp12*_tmp23
    _tmp27 = _tmp23*_tmp3
    _tmp28 = np.sin(_tmp0)
    _tmp29 = _tmp2*_tmp28
    _tmp30 = np.sin(th2)
    _tmp31 = _tmp30*l1
    _tmp32 = _tmp20*_tmp31
    _tmp33 = np.sin(th1)
    _tmp34 = _tmp18*u2
    _tmp35 = _tmp14*u2
    _tmp36 = _tmp15*_tmp33
    _tmp37 = _tmp19*_tmp33
    _tmp38 = _tmp30*_tmp9*lc2
    _tmp39 = _tmp20*_tmp28
    _tmp40 = _tmp35*lc2
    _tmp41 = _tmp13*u2
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = _tmp22*(-_tmp14 - _tmp18 - _tmp24 - _tmp25 - _tmp26 - _tmp27) - _tmp3*_tmp5 - _tmp3*_tmp6 + _tmp7*(-_tmp10 - _tmp12 - _tmp3) + u2*(-_tmp15*_tmp17 - _tmp16*_tmp21 - _tmp17*_tmp19 - _tmp21*_tmp4)
    out[..., 1] = _tmp6*(-_tmp29 - _tmp32) + _tmp7*(-_tmp11*_tmp33 - _tmp29 - _tmp33*_tmp9) + th1_dot*(-_tmp29*_tmp4 - _tmp32*_tmp4) + u1*(_tmp24*u2 + _tmp25*u2 + _tmp26*u2 + _tmp27*u2 + _tmp34 + _tmp35) + u2*(-_tmp16*_tmp36 - _tmp16*_tmp37 - _tmp16*_tmp39 - _tmp23*_tmp38*_tmp4 - _tmp39*_tmp4)
    out[..., 2] = _tmp22*(_tmp36 + _tmp37 + _tmp39) - _tmp31*_tmp4*_tmp40 - _tmp38*_tmp5 - _tmp38*_tmp6 + u1*(_tmp1*_tmp40 + _tmp34*_tmp8*lc1 + _tmp35*_tmp8*l1)
    out[..., 3] = _tmp2*(_tmp1*_tmp41*u1 + _tmp16*_tmp31*_tmp41 + _tmp22*(_tmp13*_tmp28 + _tmp23*_tmp31) + _tmp31*_tmp7)
    # Total ops: 143
    return out


def _kinetic_energy_single(q, eta, p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = p
    _tmp0 = J2*th1_dot
    _tmp1 = th1_dot**2
    _tmp2 = (1/2)*_tmp1
    _tmp3 = th2_dot**2
    _tmp4 = (1/2)*J2
    _tmp5 = (1/2)*u1**2
    _tmp6 = u2**2
    _tmp7 = (1/2)*_tmp6
    _tmp8 = _tmp7*m1
    _tmp9 = _tmp7*m2
    _tmp10 = 1/l
    _tmp11 = _tmp10*u2
    _tmp12 = _tmp11*th1_dot
    _tmp13 = _tmp11*th2_dot
    _tmp14 = lc2**2
    _tmp15 = _tmp14*m2
    _tmp16 = th1_dot*th2_dot
    _tmp17 = math.cos(th1)
    _tmp18 = l1*m2
    _tmp19 = _tmp17*_tmp18
    _tmp20 = th1_dot*u2
    _tmp21 = lc1*m1
    _tmp22 = _tmp17*_tmp21
    _tmp23 = math.sin(th1)
    _tmp24 = th1_dot*u1
    _tmp25 = _tmp23*_tmp24
    _tmp26 = _tmp18*lc2*math.cos(th2)
    _tmp27 = 1/l**2
    _tmp28 = _tmp27*_tmp7
    _tmp29 = _tmp27*_tmp6
    _tmp30 = l1**2
    _tmp31 = _tmp2*m2
    _tmp32 = lc1**2
    _tmp33 = _tmp32*m1
    _tmp34 = th1 + th2
    _tmp35 = lc2*m2
    _tmp36 = _tmp35*math.cos(_tmp34)
    _tmp37 = _tmp35*math.sin(_tmp34)
    _tmp38 = _tmp37*u1
    _tmp39 = _tmp10*_tmp6
    _tmp40 = _tmp11*_tmp23*u1
    _tmp41 = _tmp27*_tmp9
    out = [J0*_tmp28 + J1*_tmp12 + J1*_tmp2 + J1*_tmp28 + J2*_tmp13 + J2*_tmp2 + _tmp0*_tmp11 + _tmp0*th2_dot + _tmp1*_tmp26 - _tmp11*_tmp38 + _tmp12*_tmp15 + 2*_tmp12*_tmp26 + _tmp12*_tmp30*m2 + _tmp12*_tmp33 + _tmp13*_tmp15 + _tmp13*_tmp26 + _tmp14*_tmp31 + _tmp14*_tmp41 + _tmp15*_tmp16 + (1/2)*_tmp15*_tmp3 + _tmp16*_tmp26 - _tmp18*_tmp25 - _tmp18*_tmp40 + _tmp19*_tmp20 + _tmp19*_tmp39 + _tmp2*_tmp33 + _tmp20*_tmp22 + _tmp20*_tmp36 - _tmp21*_tmp25 - _tmp21*_tmp40 + _tmp22*_tmp39 - _tmp24*_tmp37 + _tmp26*_tmp29 + _tmp27*_tmp32*_tmp8 + _tmp28*d0**2*m0 + _tmp29*_tmp4 + _tmp3*_tmp4 + _tmp30*_tmp31 + _tmp30*_tmp41 + _tmp36*_tmp39 + _tmp36*th2_dot*u2 - _tmp38*th2_dot + _tmp5*m0 + _tmp5*m1 + _tmp5*m2 + _tmp8 + _tmp9, ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(p)
    # Intermediate terms (42)
    _tmp0 = J2*th1_dot
    _tmp1 = th1_dot**2
    _tmp2 = (1/2)*_tmp1
    _tmp3 = th2_dot**2
    _tmp4 = (1/2)*J2
    _tmp5 = (1/2)*u1**2
    _tmp6 = u2**2
    _tmp7 = (1/2)*_tmp6
    _tmp8 = _tmp7*m1
    _tmp9 = _tmp7*m2
    _tmp10 = 1/l
    _tmp11 = _tmp10*u2
    _tmp12 = _tmp11*th1_dot
    _tmp13 = _tmp11*th2_dot
    _tmp14 = lc2**2
    _tmp15 = _tmp14*m2
    _tmp16 = th1_dot*th2_dot
    _tmp17 = np.cos(th1)
    _tmp18 = l1*m2
    _tmp19 = _tmp17*_tmp18
    _tmp20 = th1_dot*u2
    _tmp21 = lc1*m1
    _tmp22 = _tmp17*_tmp21
    _tmp23 = np.sin(th1)
    _tmp24 = th1_dot*u1
    _tmp25 = _tmp23*_tmp24
    _tmp26 = _tmp18*lc2*np.cos(th2)
    _tmp27 = 1/l**2
    _tmp28 = _tmp27*_tmp7
    _tmp29 = _tmp27*_tmp6
    _tmp30 = l1**2
    _tmp31 = _tmp2*m2
    _tmp32 = lc1**2
    _tmp33 = _tmp32*m1
    _tmp34 = th1 + th2
    _tmp35 = lc2*m2
    _tmp36 = _tmp35*np.cos(_tmp34)
    _tmp37 = _tmp35*np.sin(_tmp34)
    _tmp38 = _tmp37*u1
    _tmp39 = _tmp10*_tmp6
    _tmp40 = _tmp11*_tmp23*u1
    _tmp41 = _tmp27*_tmp9
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = J0*_tmp28 + J1*_tmp12 + J1*_tmp2 + J1*_tmp28 + J2*_tmp13 + J2*_tmp2 + _tmp0*_tmp11 + _tmp0*th2_dot + _tmp1*_tmp26 - _tmp11*_tmp38 + _tmp12*_tmp15 + 2*_tmp12*_tmp26 + _tmp12*_tmp30*m2 + _tmp12*_tmp33 + _tmp13*_tmp15 + _tmp13*_tmp26 + _tmp14*_tmp31 + _tmp14*_tmp41 + _tmp15*_tmp16 + (1/2)*_tmp15*_tmp3 + _tmp16*_tmp26 - _tmp18*_tmp25 - _tmp18*_tmp40 + _tmp19*_tmp20 + _tmp19*_tmp39 + _tmp2*_tmp33 + _tmp20*_tmp22 + _tmp20*_tmp36 - _tmp21*_tmp25 - _tmp21*_tmp40 + _tmp22*_tmp39 - _tmp24*_tmp37 + _tmp26*_tmp29 + _tmp27*_tmp32*_tmp8 + _tmp28*d0**2*m0 + _tmp29*_tmp4 + _tmp3*_tmp4 + _tmp30*_tmp31 + _tmp30*_tmp41 + _tmp36*_tmp39 + _tmp36*th2_dot*u2 - _tmp38*th2_dot + _tmp5*m0 + _tmp5*m1 + _tmp5*m2 + _tmp8 + _tmp9
    # Total ops: 147
    return out[..., 0]


def _forward_dynamics_single(q, eta, tau, p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/l
    _tmp3 = _tmp2*u2
    _tmp4 = m1 + m2
    _tmp5 = math.sin(th1)
    _tmp6 = l1*m2
    _tmp7 = lc1*m1
    _tmp8 = th1 + th2
    _tmp9 = math.sin(_tmp8)
    _tmp10 = lc2*m2
    _tmp11 = _tmp10*_tmp9
    _tmp12 = _tmp11 + _tmp5*_tmp6 + _tmp5*_tmp7
    _tmp13 = -_tmp12*_tmp2
    _tmp14 = -_tmp12
    _tmp15 = -_tmp11
    _tmp16 = 1/l**2
    _tmp17 = _tmp16*m0
    _tmp18 = lc1**2*m1
    _tmp19 = l1**2*m2
    _tmp20 = lc2**2*m2
    _tmp21 = _tmp2*m2
    _tmp22 = _tmp21*l1
    _tmp23 = math.cos(th1)
    _tmp24 = 2*_tmp23
    _tmp25 = _tmp22*_tmp24
    _tmp26 = _tmp2*m1
    _tmp27 = _tmp26*lc1
    _tmp28 = _tmp24*_tmp27
    _tmp29 = math.cos(_tmp8)
    _tmp30 = _tmp21*lc2
    _tmp31 = 2*_tmp30
    _tmp32 = _tmp29*_tmp31
    _tmp33 = lc2*math.cos(th2)
    _tmp34 = _tmp33*_tmp6
    _tmp35 = 2*_tmp34
    _tmp36 = _tmp22*_tmp33
    _tmp37 = _tmp23*_tmp6
    _tmp38 = _tmp23*_tmp7
    _tmp39 = _tmp10*_tmp29
    _tmp40 = _tmp37 + _tmp38 + _tmp39
    _tmp41 = J2*_tmp2 + _tmp2*_tmp20
    _tmp42 = J1*_tmp2 + _tmp18*_tmp2 + _tmp19*_tmp2 + 2*_tmp36 + _tmp40 + _tmp41
    _tmp43 = _tmp36 + _tmp39 + _tmp41
    _tmp44 = J2 + _tmp20
    _tmp45 = _tmp34 + _tmp44
    _tmp46 = 2*th2_dot
    _tmp47 = _tmp46*th1_dot
    _tmp48 = th2_dot**2
    _tmp49 = th1_dot**2
    _tmp50 = u2**2
    _tmp51 = _tmp17*d0
    _tmp52 = _tmp16*_tmp37
    _tmp53 = _tmp16*_tmp38
    _tmp54 = _tmp16*_tmp39
    _tmp55 = math.sin(th2)
    _tmp56 = _tmp55*l1
    _tmp57 = _tmp22*_tmp5
    _tmp58 = 2*th1_dot
    _tmp59 = _tmp27*_tmp5
    _tmp60 = _tmp55*_tmp6*lc2
    _tmp61 = _tmp46*_tmp60
    _tmp62 = _tmp30*_tmp9
    qdot = [_tmp0*u1 - _tmp1*u2, _tmp0*u2 + _tmp1*u1, _tmp3, th1_dot, th2_dot, ]
    Mr = [[_tmp4 + m0, _tmp13, _tmp14, _tmp15, ], [_tmp13, J0*_tmp16 + J1*_tmp16 + J2*_tmp16 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp20 + _tmp16*_tmp35 + _tmp17*d0**2 + _tmp25 + _tmp28 + _tmp32 + _tmp4, _tmp42, _tmp43, ], [_tmp14, _tmp42, J1 + _tmp18 + _tmp19 + _tmp35 + _tmp44, _tmp45, ], [_tmp15, _tmp43, _tmp45, _tmp44, ], ]
    Vr = [-_tmp39*_tmp47 - _tmp39*_tmp48 - _tmp40*_tmp49 + _tmp50*(-_tmp21 - _tmp26 - _tmp51 - _tmp52 - _tmp53 - _tmp54) + u2*(-_tmp25*th1_dot - _tmp28*th1_dot - _tmp32*th1_dot - _tmp32*th2_dot), _tmp14*_tmp49 + _tmp48*(-_tmp11 - _tmp30*_tmp56) + th1_dot*(-_tmp11*_tmp46 - _tmp31*_tmp56*th2_dot) + u1*(_tmp3*m1 + _tmp3*m2 + _tmp51*u2 + _tmp52*u2 + _tmp53*u2 + _tmp54*u2) + u2*(-_tmp16*_tmp61 - _tmp46*_tmp62 - _tmp57*_tmp58 - _tmp58*_tmp59 - _tmp58*_tmp62), -_tmp3*_tmp61 - _tmp47*_tmp60 - _tmp48*_tmp60 + _tmp50*(_tmp57 + _tmp59 + _tmp62) + u1*(_tmp3*_tmp37 + _tmp3*_tmp38 + _tmp3*_tmp39), _tmp10*(_tmp29*_tmp3*u1 + _tmp3*_tmp56*_tmp58 + _tmp49*_tmp56 + _tmp50*(_tmp16*_tmp56 + _tmp2*_tmp9)), ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(p)
    # Intermediate terms (63)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = _tmp2*u2
    _tmp4 = m1 + m2
    _tmp5 = np.sin(th1)
    _tmp6 = l1*m2
    _tmp7 = lc1*m1
    _tmp8 = th1 + th2
    _tmp9 = np.sin(_tmp8)
    _tmp10 = lc2*m2
    _tmp11 = _tmp10*_tmp9
    _tmp12 = _tmp11 + _tmp5*_tmp6 + _tmp5*_tmp7
    _tmp13 = -_tmp12*_tmp2
    _tmp14 = -_tmp12
    _tmp15 = -_tmp11
    _tmp16 = 1/l**2
    _tmp17 = _tmp16*m0
    _tmp18 = lc1**2*m1
    _tmp19 = l1**2*m2
    _tmp20 = lc2**2*m2
    _tmp21 = _tmp2*m2
    _tmp22 = _tmp21*l1
    _tmp23 = np.cos(th1)
    _tmp24 = 2*_tmp23
    _tmp25 = _tmp22*_tmp24
    _tmp26 = _tmp2*m1
    _tmp27 = _tmp26*lc1
    _tmp28 = _tmp24*_tmp27
    _tmp29 = np.cos(_tmp8)
    _tmp30 = _tmp21*lc2
    _tmp31 = 2*_tmp30
    _tmp32 = _tmp29*_tmp31
    _tmp33 = lc2*np.cos(th2)
    _tmp34 = _tmp33*_tmp6
    _tmp35 = 2*_tmp34
    _tmp36 = _tmp22*_tmp33
    _tmp37 = _tmp23*_tmp6
    _tmp38 = _tmp23*_tmp7
    _tmp39 = _tmp10*_tmp29
    _tmp40 = _tmp37 + _tmp38 + _tmp39
    _tmp41 = J2*_tmp2 + _tmp2*_tmp20
    _tmp42 = J1*_tmp2 + _tmp18*_tmp2 + _tmp19*_tmp2 + 2*_tmp36 + _tmp40 + _tmp41
    _tmp43 = _tmp36 + _tmp39 + _tmp41
    _tmp44 = J2 + _tmp20
    _tmp45 = _tmp34 + _tmp44
    _tmp46 = 2*th2_dot
    _tmp47 = _tmp46*th1_dot
    _tmp48 = th2_dot**2
    _tmp49 = th1_dot**2
    _tmp50 = u2**2
    _tmp51 = _tmp17*d0
    _tmp52 = _tmp16*_tmp37
    _tmp53 = _tmp16*_tmp38
    _tmp54 = _tmp16*_tmp39
    _tmp55 = np.sin(th2)
    _tmp56 = _tmp55*l1
    _tmp57 = _tmp22*_tmp5
    _tmp58 = 2*th1_dot
    _tmp59 = _tmp27*_tmp5
    _tmp60 = _tmp55*_tmp6*lc2
    _tmp61 = _tmp46*_tmp60
    _tmp62 = _tmp30*_tmp9
    # Outputs
    qdot = np.zeros(_batch + (5,))
    qdot[..., 0] = _tmp0*u1 - _tmp1*u2
    qdot[..., 1] = _tmp0*u2 + _tmp1*u1
    qdot[..., 2] = _tmp3
    qdot[..., 3] = th1_dot
    qdot[..., 4] = th2_dot
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp4 + m0
    Mr[..., 0, 1] = _tmp13
    Mr[..., 0, 2] = _tmp14
    Mr[..., 0, 3] = _tmp15
    Mr[..., 1, 0] = _tmp13
    Mr[..., 1, 1] = J0*_tmp16 + J1*_tmp16 + J2*_tmp16 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp20 + _tmp16*_tmp35 + _tmp17*d0**2 + _tmp25 + _tmp28 + _tmp32 + _tmp4
    Mr[..., 1, 2] = _tmp42
    Mr[..., 1, 3] = _tmp43
    Mr[..., 2, 0] = _tmp14
    Mr[..., 2, 1] = _tmp42
    Mr[..., 2, 2] = J1 + _tmp18 + _tmp19 + _tmp35 + _tmp44
    Mr[..., 2, 3] = _tmp45
    Mr[..., 3, 0] = _tmp15
    Mr[..., 3, 1] = _tmp43
    Mr[..., 3, 2] = _tmp45
    Mr[..., 3, 3] = _tmp44
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = -_tmp39*_tmp47 - _tmp39*_tmp48 - _tmp40*_tmp49 + _tmp50*(-_tmp21 - _tmp26 - _tmp51 - _tmp52 - _tmp53 - _tmp54) + u2*(-_tmp25*th1_dot - _tmp28*th1_dot - _tmp32*th1_dot - _tmp32*th2_dot)
    Vr[..., 1] = _tmp14*_tmp49 + _tmp48*(-_tmp11 - _tmp30*_tmp56) + th1_dot*(-_tmp11*_tmp46 - _tmp31*_tmp56*th2_dot) + u1*(_tmp3*m1 + _tmp3*m2 + _tmp51*u2 + _tmp52*u2 + _tmp53*u2 + _tmp54*u2) + u2*(-_tmp16*_tmp61 - _tmp46*_tmp62 - _tmp57*_tmp58 - _tmp58*_tmp59 - _tmp58*_tmp62)
    Vr[..., 2] = -_tmp3*_tmp61 - _tmp47*_tmp60 - _tmp48*_tmp60 + _tmp50*(_tmp57 + _tmp59 + _tmp62) + u1*(_tmp3*_tmp37 + _tmp3*_tmp38 + _tmp3*_tmp39)
    Vr[..., 3] = _tmp10*(_tmp29*_tmp3*u1 + _tmp3*_tmp56*_tmp58 + _tmp49*_tmp56 + _tmp50*(_tmp16*_tmp56 + _tmp2*_tmp9))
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
    # Total ops: 206
    return out


def _linearizing_torque_single(q, eta, u, p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = p
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = math.sin(th1)
    _tmp3 = l1*m2
    _tmp4 = lc1*m1
    _tmp5 = th1 + th2
    _tmp6 = math.sin(_tmp5)
    _tmp7 = lc2*m2
    _tmp8 = _tmp6*_tmp7
    _tmp9 = _tmp2*_tmp3 + _tmp2*_tmp4 + _tmp8
    _tmp10 = -_tmp1*_tmp9
    _tmp11 = -_tmp9
    _tmp12 = -_tmp8
    _tmp13 = 1/l**2
    _tmp14 = _tmp13*m0
    _tmp15 = lc1**2*m1
    _tmp16 = l1**2*m2
    _tmp17 = lc2**2*m2
    _tmp18 = _tmp1*m2
    _tmp19 = _tmp18*l1
    _tmp20 = math.cos(th1)
    _tmp21 = 2*_tmp20
    _tmp22 = _tmp19*_tmp21
    _tmp23 = _tmp1*m1
    _tmp24 = _tmp23*lc1
    _tmp25 = _tmp21*_tmp24
    _tmp26 = math.cos(_tmp5)
    _tmp27 = _tmp18*lc2
    _tmp28 = 2*_tmp27
    _tmp29 = _tmp26*_tmp28
    _tmp30 = lc2*math.cos(th2)
    _tmp31 = _tmp3*_tmp30
    _tmp32 = 2*_tmp31
    _tmp33 = _tmp19*_tmp30
    _tmp34 = _tmp20*_tmp3
    _tmp35 = _tmp20*_tmp4
    _tmp36 = _tmp26*_tmp7
    _tmp37 = _tmp34 + _tmp35 + _tmp36
    _tmp38 = J2*_tmp1 + _tmp1*_tmp17
    _tmp39 = J1*_tmp1 + _tmp1*_tmp15 + _tmp1*_tmp16 + 2*_tmp33 + _tmp37 + _tmp38
    _tmp40 = _tmp33 + _tmp36 + _tmp38
    _tmp41 = J2 + _tmp17
    _tmp42 = _tmp31 + _tmp41
    _tmp43 = 2*th2_dot
    _tmp44 = _tmp43*th1_dot
    _tmp45 = th2_dot**2
    _tmp46 = th1_dot**2
    _tmp47 = u2**2
    _tmp48 = _tmp14*d0
    _tmp49 = _tmp13*_tmp34
    _tmp50 = _tmp13*_tmp35
    _tmp51 = _tmp13*_tmp36
    _tmp52 = math.sin(th2)
    _tmp53 = _tmp52*l1
    _tmp54 = _tmp23*u2
    _tmp55 = _tmp18*u2
    _tmp56 = _tmp19*_tmp2
    _tmp57 = 2*th1_dot
    _tmp58 = _tmp2*_tmp24
    _tmp59 = _tmp3*_tmp52*lc2
    _tmp60 = _tmp27*_tmp6
    _tmp61 = _tmp55*lc2
    _tmp62 = _tmp1*u2
    Mr = [[_tmp0 + m0, _tmp10, _tmp11, _tmp12, ], [_tmp10, J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp0 + _tmp13*_tmp15 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*_tmp32 + _tmp14*d0**2 + _tmp22 + _tmp25 + _tmp29, _tmp39, _tmp40, ], [_tmp11, _tmp39, J1 + _tmp15 + _tmp16 + _tmp32 + _tmp41, _tmp42, ], [_tmp12, _tmp40, _tmp42, _tmp41, ], ]
    Vr = [-_tmp36*_tmp44 - _tmp36*_tmp45 - _tmp37*_tmp46 + _tmp47*(-_tmp18 - _tmp23 - _tmp48 - _tmp49 - _tmp50 - _tmp51) + u2*(-_tmp22*th1_dot - _tmp25*th1_dot - _tmp29*th1_dot - _tmp29*th2_dot), _tmp11*_tmp46 + _tmp45*(-_tmp27*_tmp53 - _tmp8) + th1_dot*(-_tmp28*_tmp53*th2_dot - _tmp43*_tmp8) + u1*(_tmp48*u2 + _tmp49*u2 + _tmp50*u2 + _tmp51*u2 + _tmp54 + _tmp55) + u2*(-_tmp13*_tmp43*_tmp59 - _tmp43*_tmp60 - _tmp56*_tmp57 - _tmp57*_tmp58 - _tmp57*_tmp60), -_tmp43*_tmp53*_tmp61 - _tmp44*_tmp59 - _tmp45*_tmp59 + _tmp47*(_tmp56 + _tmp58 + _tmp60) + u1*(_tmp20*_tmp54*lc1 + _tmp20*_tmp55*l1 + _tmp26*_tmp61), _tmp7*(_tmp26*_tmp62*u1 + _tmp46*_tmp53 + _tmp47*(_tmp1*_tmp6 + _tmp13*_tmp53) + _tmp53*_tmp57*_tmp62), ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(p)
    # Intermediate terms (63)
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = np.sin(th1)
    _tmp3 = l1*m2
    _tmp4 = lc1*m1
    _tmp5 = th1 + th2
    _tmp6 = np.sin(_tmp5)
    _tmp7 = lc2*m2
    _tmp8 = _tmp6*_tmp7
    _tmp9 = _tmp2*_tmp3 + _tmp2*_tmp4 + _tmp8
    _tmp10 = -_tmp1*_tmp9
    _tmp11 = -_tmp9
    _tmp12 = -_tmp8
    _tmp13 = 1/l**2
    _tmp14 = _tmp13*m0
    _tmp15 = lc1**2*m1
    _tmp16 = l1**2*m2
    _tmp17 = lc2**2*m2
    _tmp18 = _tmp1*m2
    _tmp19 = _tmp18*l1
    _tmp20 = np.cos(th1)
    _tmp21 = 2*_tmp20
    _tmp22 = _tmp19*_tmp21
    _tmp23 = _tmp1*m1
    _tmp24 = _tmp23*lc1
    _tmp25 = _tmp21*_tmp24
    _tmp26 = np.cos(_tmp5)
    _tmp27 = _tmp18*lc2
    _tmp28 = 2*_tmp27
    _tmp29 = _tmp26*_tmp28
    _tmp30 = lc2*np.cos(th2)
    _tmp31 = _tmp3*_tmp30
    _tmp32 = 2*_tmp31
    _tmp33 = _tmp19*_tmp30
    _tmp34 = _tmp20*_tmp3
    _tmp35 = _tmp20*_tmp4
    _tmp36 = _tmp26*_tmp7
    _tmp37 = _tmp34 + _tmp35 + _tmp36
    _tmp38 = J2*_tmp1 + _tmp1*_tmp17
    _tmp39 = J1*_tmp1 + _tmp1*_tmp15 + _tmp1*_tmp16 + 2*_tmp33 + _tmp37 + _tmp38
    _tmp40 = _tmp33 + _tmp36 + _tmp38
    _tmp41 = J2 + _tmp17
    _tmp42 = _tmp31 + _tmp41
    _tmp43 = 2*th2_dot
    _tmp44 = _tmp43*th1_dot
    _tmp45 = th2_dot**2
    _tmp46 = th1_dot**2
    _tmp47 = u2**2
    _tmp48 = _tmp14*d0
    _tmp49 = _tmp13*_tmp34
    _tmp50 = _tmp13*_tmp35
    _tmp51 = _tmp13*_tmp36
    _tmp52 = np.sin(th2)
    _tmp53 = _tmp52*l1
    _tmp54 = _tmp23*u2
    _tmp55 = _tmp18*u2
    _tmp56 = _tmp19*_tmp2
    _tmp57 = 2*th1_dot
    _tmp58 = _tmp2*_tmp24
    _tmp59 = _tmp3*_tmp52*lc2
    _tmp60 = _tmp27*_tmp6
    _tmp61 = _tmp55*lc2
    _tmp62 = _tmp1*u2
    # Outputs
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp0 + m0
    Mr[..., 0, 1] = _tmp10
    Mr[..., 0, 2] = _tmp11
    Mr[..., 0, 3] = _tmp12
    Mr[..., 1, 0] = _tmp10
    Mr[..., 1, 1] = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp0 + _tmp13*_tmp15 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*_tmp32 + _tmp14*d0**2 + _tmp22 + _tmp25 + _tmp29
    Mr[..., 1, 2] = _tmp39
    Mr[..., 1, 3] = _tmp40
    Mr[..., 2, 0] = _tmp11
    Mr[..., 2, 1] = _tmp39
    Mr[..., 2, 2] = J1 + _tmp15 + _tmp16 + _tmp32 + _tmp41
    Mr[..., 2, 3] = _tmp42
    Mr[..., 3, 0] = _tmp12
    Mr[..., 3, 1] = _tmp40
    Mr[..., 3, 2] = _tmp42
    Mr[..., 3, 3] = _tmp41
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = -_tmp36*_tmp44 - _tmp36*_tmp45 - _tmp37*_tmp46 + _tmp47*(-_tmp18 - _tmp23 - _tmp48 - _tmp49 - _tmp50 - _tmp51) + u2*(-_tmp22*th1_dot - _tmp25*th1_dot - _tmp29*th1_dot - _tmp29*th2_dot)
    Vr[..., 1] = _tmp11*_tmp46 + _tmp45*(-_tmp27*_tmp53 - _tmp8) + th1_dot*(-_tmp28*_tmp53*th2_dot - _tmp43*_tmp8) + u1*(_tmp48*u2 + _tmp49*u2 + _tmp50*u2 + _tmp51*u2 + _tmp54 + _tmp55) + u2*(-_tmp13*_tmp43*_tmp59 - _tmp43*_tmp60 - _tmp56*_tmp57 - _tmp57*_tmp58 - _tmp57*_tmp60)
    Vr[..., 2] = -_tmp43*_tmp53*_tmp61 - _tmp44*_tmp59 - _tmp45*_tmp59 + _tmp47*(_tmp56 + _tmp58 + _tmp60) + u1*(_tmp20*_tmp54*lc1 + _tmp20*_tmp55*l1 + _tmp26*_tmp61)
    Vr[..., 3] = _tmp7*(_tmp26*_tmp62*u1 + _tmp46*_tmp53 + _tmp47*(_tmp1*_tmp6 + _tmp13*_tmp53) + _tmp53*_tmp57*_tmp62)
    Mu = np.matmul(Mr, u[..., None])[..., 0]
    out = Mu + Vr
    # Total ops: 202
    return out


def _platform_output_single(q, eta, p):
    """platform_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, _, _, = q
    u1, u2, _, _, = eta
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    out = [x_F, y_F, _tmp0*u1 - _tmp1*u2, _tmp0*u2 + _tmp1*u1, ]
    return out


def platform_output(q, eta, p):
    """Platform map [x_F', y_F'] = R(phi) [u1, u2]: outputs and derivatives below r.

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
    u1, u2, _, _, = _split(eta)
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = x_F
    out[..., 1] = y_F
    out[..., 2] = _tmp0*u1 - _tmp1*u2
    out[..., 3] = _tmp0*u2 + _tmp1*u1
    # Total ops: 8
    return out


def _platform_decoupling_single(q, eta, p):
    """platform_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    out = [[_tmp0, -_tmp1, ], [_tmp1, _tmp0, ], ]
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
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    out = np.zeros(_batch + (2, 2))
    out[..., 0, 0] = _tmp0
    out[..., 0, 1] = -_tmp1
    out[..., 1, 0] = _tmp1
    out[..., 1, 1] = _tmp0
    # Total ops: 3
    return out


def _platform_drift_single(q, eta, p):
    """platform_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = q
    u1, u2, _, _, = eta
    _, _, _, _, _, _, _, _, _, _, l, _, _, = p
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = u2/l
    out = [_tmp2*(-_tmp0*u1 - _tmp1*u2), _tmp2*(-_tmp0*u2 + _tmp1*u1), ]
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
    u1, u2, _, _, = _split(eta)
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(p)
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = u2/l
    # Outputs
    out = np.zeros(_batch + (2,))
    out[..., 0] = _tmp2*(-_tmp0*u1 - _tmp1*u2)
    out[..., 1] = _tmp2*(-_tmp0*u2 + _tmp1*u1)
    # Total ops: 12
    return out


def _platform_det_decoupling_single(q, eta, p):
    """platform_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    out = [1, ]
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
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = 1
    # Total ops: 0
    return out[..., 0]


def _task_output_single(q, eta, p):
    """task_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = l1*math.sin(_tmp0)
    _tmp5 = l2*math.sin(_tmp2)
    _tmp6 = math.cos(phi)
    _tmp7 = math.sin(phi)
    _tmp8 = _tmp7*u2
    _tmp9 = _tmp6*u2 + _tmp7*u1
    _tmp10 = u2/l
    out = [x_F, y_F, _tmp1 + _tmp3 + x_F, _tmp4 + _tmp5 + y_F, _tmp6*u1 - _tmp8, _tmp9, -_tmp10*_tmp4 - _tmp10*_tmp5 - _tmp4*th1_dot - _tmp5*th1_dot - _tmp5*th2_dot + _tmp6*u1 - _tmp8, _tmp1*_tmp10 + _tmp1*th1_dot + _tmp10*_tmp3 + _tmp3*th1_dot + _tmp3*th2_dot + _tmp9, ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(p)
    # Intermediate terms (11)
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = l1*np.sin(_tmp0)
    _tmp5 = l2*np.sin(_tmp2)
    _tmp6 = np.cos(phi)
    _tmp7 = np.sin(phi)
    _tmp8 = _tmp7*u2
    _tmp9 = _tmp6*u2 + _tmp7*u1
    _tmp10 = u2/l
    # Outputs
    out = np.zeros(_batch + (8,))
    out[..., 0] = x_F
    out[..., 1] = y_F
    out[..., 2] = _tmp1 + _tmp3 + x_F
    out[..., 3] = _tmp4 + _tmp5 + y_F
    out[..., 4] = _tmp6*u1 - _tmp8
    out[..., 5] = _tmp9
    out[..., 6] = -_tmp10*_tmp4 - _tmp10*_tmp5 - _tmp4*th1_dot - _tmp5*th1_dot - _tmp5*th2_dot + _tmp6*u1 - _tmp8
    out[..., 7] = _tmp1*_tmp10 + _tmp1*th1_dot + _tmp10*_tmp3 + _tmp3*th1_dot + _tmp3*th2_dot + _tmp9
    # Total ops: 45
    return out


def _task_decoupling_single(q, eta, p):
    """task_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*math.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*math.sin(_tmp5)
    _tmp7 = l1*math.cos(_tmp3)
    _tmp8 = l2*math.cos(_tmp5)
    out = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [_tmp0, -_tmp1 - _tmp2*_tmp4 - _tmp2*_tmp6, -_tmp4 - _tmp6, -_tmp6, ], [_tmp1, _tmp0 + _tmp2*_tmp7 + _tmp2*_tmp8, _tmp7 + _tmp8, _tmp8, ], ]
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
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(p)
    # Intermediate terms (9)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*np.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*np.sin(_tmp5)
    _tmp7 = l1*np.cos(_tmp3)
    _tmp8 = l2*np.cos(_tmp5)
    # Outputs
    out = np.zeros(_batch + (4, 4))
    out[..., 0, 0] = _tmp0
    out[..., 0, 1] = -_tmp1
    out[..., 1, 0] = _tmp1
    out[..., 1, 1] = _tmp0
    out[..., 2, 0] = _tmp0
    out[..., 2, 1] = -_tmp1 - _tmp2*_tmp4 - _tmp2*_tmp6
    out[..., 2, 2] = -_tmp4 - _tmp6
    out[..., 2, 3] = -_tmp6
    out[..., 3, 0] = _tmp1
    out[..., 3, 1] = _tmp0 + _tmp2*_tmp7 + _tmp2*_tmp8
    out[..., 3, 2] = _tmp7 + _tmp8
    out[..., 3, 3] = _tmp8
    # Total ops: 27
    return out


def _task_drift_single(q, eta, p):
    """task_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = p
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = _tmp0*u1 + _tmp1*u2
    _tmp3 = u2/l
    _tmp4 = _tmp0*u2
    _tmp5 = phi + th1
    _tmp6 = _tmp5 + th2
    _tmp7 = l2*math.cos(_tmp6)
    _tmp8 = _tmp3*_tmp7 + _tmp7*th1_dot + _tmp7*th2_dot
    _tmp9 = math.cos(_tmp5)
    _tmp10 = l1*th1_dot
    _tmp11 = _tmp3*l1
    _tmp12 = _tmp10*_tmp9 + _tmp11*_tmp9 + _tmp8
    _tmp13 = l2*math.sin(_tmp6)
    _tmp14 = _tmp13*_tmp3 + _tmp13*th1_dot + _tmp13*th2_dot
    _tmp15 = math.sin(_tmp5)
    _tmp16 = _tmp10*_tmp15 + _tmp11*_tmp15 + _tmp14
    out = [-_tmp2*_tmp3, _tmp3*(_tmp1*u1 - _tmp4), -_tmp12*th1_dot + _tmp3*(-_tmp12 - _tmp2) - _tmp8*th2_dot, -_tmp14*th2_dot - _tmp16*th1_dot + _tmp3*(_tmp1*u1 - _tmp16 - _tmp4), ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(p)
    # Intermediate terms (17)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = _tmp0*u1 + _tmp1*u2
    _tmp3 = u2/l
    _tmp4 = _tmp0*u2
    _tmp5 = phi + th1
    _tmp6 = _tmp5 + th2
    _tmp7 = l2*np.cos(_tmp6)
    _tmp8 = _tmp3*_tmp7 + _tmp7*th1_dot + _tmp7*th2_dot
    _tmp9 = np.cos(_tmp5)
    _tmp10 = l1*th1_dot
    _tmp11 = _tmp3*l1
    _tmp12 = _tmp10*_tmp9 + _tmp11*_tmp9 + _tmp8
    _tmp13 = l2*np.sin(_tmp6)
    _tmp14 = _tmp13*_tmp3 + _tmp13*th1_dot + _tmp13*th2_dot
    _tmp15 = np.sin(_tmp5)
    _tmp16 = _tmp10*_tmp15 + _tmp11*_tmp15 + _tmp14
    # Outputs
    out = np.zeros(_batch + (4,))
    out[..., 0] = -_tmp2*_tmp3
    out[..., 1] = _tmp3*(_tmp1*u1 - _tmp4)
    out[..., 2] = -_tmp12*th1_dot + _tmp3*(-_tmp12 - _tmp2) - _tmp8*th2_dot
    out[..., 3] = -_tmp14*th2_dot - _tmp16*th1_dot + _tmp3*(_tmp1*u1 - _tmp16 - _tmp4)
    # Total ops: 55
    return out


def _task_det_decoupling_single(q, eta, p):
    """task_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = p
    out = [l1*l2*math.sin(th2), ]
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
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (1,))
    out[..., 0] = l1*l2*np.sin(th2)
    # Total ops: 3
    return out[..., 0]


def _task_det_factors_single(q, eta, p):
    """task_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = p
    out = [l1, l2, math.sin(th2), ]
    return out


def task_det_factors(q, eta, p):
    """Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 3).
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
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _split(p)
    # Intermediate terms (0)
    # Outputs
    out = np.zeros(_batch + (3,))
    out[..., 0] = l1
    out[..., 1] = l2
    out[..., 2] = np.sin(th2)
    # Total ops: 1
    return out


def _task_det_factors_D_q_single(q, eta, p):
    """task_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = q
    out = [[0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, math.cos(th2), ], ]
    return out


def task_det_factors_D_q(q, eta, p):
    """Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 3, 5).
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
    out = np.zeros(_batch + (3, 5))
    out[..., 2, 4] = np.cos(th2)
    # Total ops: 1
    return out


def _task_tracking_terms_single(q, eta, p):
    """task_tracking_terms for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = l1*math.sin(_tmp0)
    _tmp6 = l2*math.sin(_tmp2)
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = math.cos(phi)
    _tmp9 = math.sin(phi)
    _tmp10 = _tmp9*u2
    _tmp11 = -_tmp10 + _tmp8*u1
    _tmp12 = _tmp8*u2 + _tmp9*u1
    _tmp13 = 1/l
    _tmp14 = _tmp13*_tmp5
    _tmp15 = _tmp13*_tmp6
    _tmp16 = _tmp15*u2 + _tmp6*th1_dot + _tmp6*th2_dot
    _tmp17 = _tmp14*u2 + _tmp16 + _tmp5*th1_dot
    _tmp18 = -_tmp10 - _tmp17 + _tmp8*u1
    _tmp19 = _tmp1*_tmp13
    _tmp20 = _tmp13*_tmp3
    _tmp21 = _tmp20*u2 + _tmp3*th1_dot + _tmp3*th2_dot
    _tmp22 = _tmp1*th1_dot + _tmp19*u2 + _tmp21
    _tmp23 = _tmp12 + _tmp22
    _tmp24 = _tmp13*u2
    out = [x_F, y_F, _tmp4 + x_F, _tmp7 + y_F, _tmp11, _tmp12, _tmp18, _tmp23, _tmp8, -_tmp9, 0, 0, _tmp9, _tmp8, 0, 0, _tmp8, -_tmp14 - _tmp15 - _tmp9, -_tmp7, -_tmp6, _tmp9, _tmp19 + _tmp20 + _tmp8, _tmp4, _tmp3, -_tmp12*_tmp24, _tmp11*_tmp24, -_tmp21*th2_dot - _tmp22*th1_dot - _tmp23*_tmp24, -_tmp16*th2_dot - _tmp17*th1_dot + _tmp18*_tmp24, l1, l2, math.sin(th2), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, math.cos(th2), ]
    return out


def task_tracking_terms(q, eta, p):
    """[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (task).

    Returns shape (..., 46).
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(p)
    # Intermediate terms (25)
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = l1*np.sin(_tmp0)
    _tmp6 = l2*np.sin(_tmp2)
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = np.cos(phi)
    _tmp9 = np.sin(phi)
    _tmp10 = _tmp9*u2
    _tmp11 = -_tmp10 + _tmp8*u1
    _tmp12 = _tmp8*u2 + _tmp9*u1
    _tmp13 = 1/l
    _tmp14 = _tmp13*_tmp5
    _tmp15 = _tmp13*_tmp6
    _tmp16 = _tmp15*u2 + _tmp6*th1_dot + _tmp6*th2_dot
    _tmp17 = _tmp14*u2 + _tmp16 + _tmp5*th1_dot
    _tmp18 = -_tmp10 - _tmp17 + _tmp8*u1
    _tmp19 = _tmp1*_tmp13
    _tmp20 = _tmp13*_tmp3
    _tmp21 = _tmp20*u2 + _tmp3*th1_dot + _tmp3*th2_dot
    _tmp22 = _tmp1*th1_dot + _tmp19*u2 + _tmp21
    _tmp23 = _tmp12 + _tmp22
    _tmp24 = _tmp13*u2
    # Outputs
    out = np.zeros(_batch + (46,))
    out[..., 0] = x_F
    out[..., 1] = y_F
    out[..., 2] = _tmp4 + x_F
    out[..., 3] = _tmp7 + y_F
    out[..., 4] = _tmp11
    out[..., 5] = _tmp12
    out[..., 6] = _tmp18
    out[..., 7] = _tmp23
    out[..., 8] = _tmp8
    out[..., 9] = -_tmp9
    out[..., 12] = _tmp9
    out[..., 13] = _tmp8
    out[..., 16] = _tmp8
    out[..., 17] = -_tmp14 - _tmp15 - _tmp9
    out[..., 18] = -_tmp7
    out[..., 19] = -_tmp6
    out[..., 20] = _tmp9
    out[..., 21] = _tmp19 + _tmp20 + _tmp8
    out[..., 22] = _tmp4
    out[..., 23] = _tmp3
    out[..., 24] = -_tmp12*_tmp24
    out[..., 25] = _tmp11*_tmp24
    out[..., 26] = -_tmp21*th2_dot - _tmp22*th1_dot - _tmp23*_tmp24
    out[..., 27] = -_tmp16*th2_dot - _tmp17*th1_dot + _tmp18*_tmp24
    out[..., 28] = l1
    out[..., 29] = l2
    out[..., 30] = np.sin(th2)
    out[..., 45] = np.cos(th2)
    # Total ops: 74
    return out


def _task_linearizing_torque_single(q, eta, v, p):
    """task_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = q
    u1, u2, th1_dot, th2_dot, = eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, _, d0, = p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*math.sin(_tmp3)
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp3 + th2
    _tmp7 = l2*math.sin(_tmp6)
    _tmp8 = _tmp2*_tmp7
    _tmp9 = l1*math.cos(_tmp3)
    _tmp10 = _tmp2*_tmp9
    _tmp11 = l2*math.cos(_tmp6)
    _tmp12 = _tmp11*_tmp2
    _tmp13 = _tmp0*u2 + _tmp1*u1
    _tmp14 = _tmp2*u2
    _tmp15 = _tmp1*u2
    _tmp16 = _tmp11*th1_dot + _tmp11*th2_dot + _tmp12*u2
    _tmp17 = _tmp10*u2 + _tmp16 + _tmp9*th1_dot
    _tmp18 = _tmp7*th1_dot + _tmp7*th2_dot + _tmp8*u2
    _tmp19 = _tmp18 + _tmp4*th1_dot + _tmp5*u2
    _tmp20 = m1 + m2
    _tmp21 = math.sin(th1)
    _tmp22 = l1*m2
    _tmp23 = lc1*m1
    _tmp24 = th1 + th2
    _tmp25 = math.sin(_tmp24)
    _tmp26 = lc2*m2
    _tmp27 = _tmp25*_tmp26
    _tmp28 = _tmp21*_tmp22 + _tmp21*_tmp23 + _tmp27
    _tmp29 = -_tmp2*_tmp28
    _tmp30 = -_tmp28
    _tmp31 = -_tmp27
    _tmp32 = 1/l**2
    _tmp33 = _tmp32*m0
    _tmp34 = lc1**2*m1
    _tmp35 = l1**2*m2
    _tmp36 = lc2**2*m2
    _tmp37 = _tmp2*m2
    _tmp38 = _tmp37*l1
    _tmp39 = math.cos(th1)
    _tmp40 = 2*_tmp39
    _tmp41 = _tmp38*_tmp40
    _tmp42 = _tmp2*m1
    _tmp43 = _tmp42*lc1
    _tmp44 = _tmp40*_tmp43
    _tmp45 = math.cos(_tmp24)
    _tmp46 = _tmp37*lc2
    _tmp47 = 2*_tmp46
    _tmp48 = _tmp45*_tmp47
    _tmp49 = lc2*math.cos(th2)
    _tmp50 = _tmp22*_tmp49
    _tmp51 = 2*_tmp50
    _tmp52 = _tmp38*_tmp49
    _tmp53 = _tmp22*_tmp39
    _tmp54 = _tmp23*_tmp39
    _tmp55 = _tmp26*_tmp45
    _tmp56 = _tmp53 + _tmp54 + _tmp55
    _tmp57 = J2*_tmp2 + _tmp2*_tmp36
    _tmp58 = J1*_tmp2 + _tmp2*_tmp34 + _tmp2*_tmp35 + 2*_tmp52 + _tmp56 + _tmp57
    _tmp59 = _tmp52 + _tmp55 + _tmp57
    _tmp60 = J2 + _tmp36
    _tmp61 = _tmp50 + _tmp60
    _tmp62 = 2*th2_dot
    _tmp63 = _tmp62*th1_dot
    _tmp64 = th2_dot**2
    _tmp65 = th1_dot**2
    _tmp66 = u2**2
    _tmp67 = _tmp33*d0
    _tmp68 = _tmp32*_tmp53
    _tmp69 = _tmp32*_tmp54
    _tmp70 = _tmp32*_tmp55
    _tmp71 = math.sin(th2)
    _tmp72 = _tmp71*l1
    _tmp73 = _tmp42*u2
    _tmp74 = _tmp37*u2
    _tmp75 = _tmp21*_tmp38
    _tmp76 = 2*th1_dot
    _tmp77 = _tmp21*_tmp43
    _tmp78 = _tmp22*_tmp71*lc2
    _tmp79 = _tmp25*_tmp46
    _tmp80 = _tmp74*lc2
    Phi = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [_tmp0, -_tmp1 - _tmp5 - _tmp8, -_tmp4 - _tmp7, -_tmp7, ], [_tmp1, _tmp0 + _tmp10 + _tmp12, _tmp11 + _tmp9, _tmp11, ], ]
    drift = [-_tmp13*_tmp14, _tmp14*(_tmp0*u1 - _tmp15), _tmp14*(-_tmp13 - _tmp17) - _tmp16*th2_dot - _tmp17*th1_dot, _tmp14*(_tmp0*u1 - _tmp15 - _tmp19) - _tmp18*th2_dot - _tmp19*th1_dot, ]
    Mr = [[_tmp20 + m0, _tmp29, _tmp30, _tmp31, ], [_tmp29, J0*_tmp32 + J1*_tmp32 + J2*_tmp32 + _tmp20 + _tmp32*_tmp34 + _tmp32*_tmp35 + _tmp32*_tmp36 + _tmp32*_tmp51 + _tmp33*d0**2 + _tmp41 + _tmp44 + _tmp48, _tmp58, _tmp59, ], [_tmp30, _tmp58, J1 + _tmp34 + _tmp35 + _tmp51 + _tmp60, _tmp61, ], [_tmp31, _tmp59, _tmp61, _tmp60, ], ]
    Vr = [-_tmp55*_tmp63 - _tmp55*_tmp64 - _tmp56*_tmp65 + _tmp66*(-_tmp37 - _tmp42 - _tmp67 - _tmp68 - _tmp69 - _tmp70) + u2*(-_tmp41*th1_dot - _tmp44*th1_dot - _tmp48*th1_dot - _tmp48*th2_dot), _tmp30*_tmp65 + _tmp64*(-_tmp27 - _tmp46*_tmp72) + th1_dot*(-_tmp27*_tmp62 - _tmp47*_tmp72*th2_dot) + u1*(_tmp67*u2 + _tmp68*u2 + _tmp69*u2 + _tmp70*u2 + _tmp73 + _tmp74) + u2*(-_tmp32*_tmp62*_tmp78 - _tmp62*_tmp79 - _tmp75*_tmp76 - _tmp76*_tmp77 - _tmp76*_tmp79), -_tmp62*_tmp72*_tmp80 - _tmp63*_tmp78 - _tmp64*_tmp78 + _tmp66*(_tmp75 + _tmp77 + _tmp79) + u1*(_tmp39*_tmp73*lc1 + _tmp39*_tmp74*l1 + _tmp45*_tmp80), _tmp26*(_tmp14*_tmp45*u1 + _tmp14*_tmp72*_tmp76 + _tmp65*_tmp72 + _tmp66*(_tmp2*_tmp25 + _tmp32*_tmp72)), ]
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
    u1, u2, th1_dot, th2_dot, = _split(eta)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, _, d0, = _split(p)
    # Intermediate terms (81)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*np.sin(_tmp3)
    _tmp5 = _tmp2*_tmp4
    _tmp6 = _tmp3 + th2
    _tmp7 = l2*np.sin(_tmp6)
    _tmp8 = _tmp2*_tmp7
    _tmp9 = l1*np.cos(_tmp3)
    _tmp10 = _tmp2*_tmp9
    _tmp11 = l2*np.cos(_tmp6)
    _tmp12 = _tmp11*_tmp2
    _tmp13 = _tmp0*u2 + _tmp1*u1
    _tmp14 = _tmp2*u2
    _tmp15 = _tmp1*u2
    _tmp16 = _tmp11*th1_dot + _tmp11*th2_dot + _tmp12*u2
    _tmp17 = _tmp10*u2 + _tmp16 + _tmp9*th1_dot
    _tmp18 = _tmp7*th1_dot + _tmp7*th2_dot + _tmp8*u2
    _tmp19 = _tmp18 + _tmp4*th1_dot + _tmp5*u2
    _tmp20 = m1 + m2
    _tmp21 = np.sin(th1)
    _tmp22 = l1*m2
    _tmp23 = lc1*m1
    _tmp24 = th1 + th2
    _tmp25 = np.sin(_tmp24)
    _tmp26 = lc2*m2
    _tmp27 = _tmp25*_tmp26
    _tmp28 = _tmp21*_tmp22 + _tmp21*_tmp23 + _tmp27
    _tmp29 = -_tmp2*_tmp28
    _tmp30 = -_tmp28
    _tmp31 = -_tmp27
    _tmp32 = 1/l**2
    _tmp33 = _tmp32*m0
    _tmp34 = lc1**2*m1
    _tmp35 = l1**2*m2
    _tmp36 = lc2**2*m2
    _tmp37 = _tmp2*m2
    _tmp38 = _tmp37*l1
    _tmp39 = np.cos(th1)
    _tmp40 = 2*_tmp39
    _tmp41 = _tmp38*_tmp40
    _tmp42 = _tmp2*m1
    _tmp43 = _tmp42*lc1
    _tmp44 = _tmp40*_tmp43
    _tmp45 = np.cos(_tmp24)
    _tmp46 = _tmp37*lc2
    _tmp47 = 2*_tmp46
    _tmp48 = _tmp45*_tmp47
    _tmp49 = lc2*np.cos(th2)
    _tmp50 = _tmp22*_tmp49
    _tmp51 = 2*_tmp50
    _tmp52 = _tmp38*_tmp49
    _tmp53 = _tmp22*_tmp39
    _tmp54 = _tmp23*_tmp39
    _tmp55 = _tmp26*_tmp45
    _tmp56 = _tmp53 + _tmp54 + _tmp55
    _tmp57 = J2*_tmp2 + _tmp2*_tmp36
    _tmp58 = J1*_tmp2 + _tmp2*_tmp34 + _tmp2*_tmp35 + 2*_tmp52 + _tmp56 + _tmp57
    _tmp59 = _tmp52 + _tmp55 + _tmp57
    _tmp60 = J2 + _tmp36
    _tmp61 = _tmp50 + _tmp60
    _tmp62 = 2*th2_dot
    _tmp63 = _tmp62*th1_dot
    _tmp64 = th2_dot**2
    _tmp65 = th1_dot**2
    _tmp66 = u2**2
    _tmp67 = _tmp33*d0
    _tmp68 = _tmp32*_tmp53
    _tmp69 = _tmp32*_tmp54
    _tmp70 = _tmp32*_tmp55
    _tmp71 = np.sin(th2)
    _tmp72 = _tmp71*l1
    _tmp73 = _tmp42*u2
    _tmp74 = _tmp37*u2
    _tmp75 = _tmp21*_tmp38
    _tmp76 = 2*th1_dot
    _tmp77 = _tmp21*_tmp43
    _tmp78 = _tmp22*_tmp71*lc2
    _tmp79 = _tmp25*_tmp46
    _tmp80 = _tmp74*lc2
    # Outputs
    Phi = np.zeros(_batch + (4, 4))
    Phi[..., 0, 0] = _tmp0
    Phi[..., 0, 1] = -_tmp1
    Phi[..., 1, 0] = _tmp1
    Phi[..., 1, 1] = _tmp0
    Phi[..., 2, 0] = _tmp0
    Phi[..., 2, 1] = -_tmp1 - _tmp5 - _tmp8
    Phi[..., 2, 2] = -_tmp4 - _tmp7
    Phi[..., 2, 3] = -_tmp7
    Phi[..., 3, 0] = _tmp1
    Phi[..., 3, 1] = _tmp0 + _tmp10 + _tmp12
    Phi[..., 3, 2] = _tmp11 + _tmp9
    Phi[..., 3, 3] = _tmp11
    drift = np.zeros(_batch + (4,))
    drift[..., 0] = -_tmp13*_tmp14
    drift[..., 1] = _tmp14*(_tmp0*u1 - _tmp15)
    drift[..., 2] = _tmp14*(-_tmp13 - _tmp17) - _tmp16*th2_dot - _tmp17*th1_dot
    drift[..., 3] = _tmp14*(_tmp0*u1 - _tmp15 - _tmp19) - _tmp18*th2_dot - _tmp19*th1_dot
    Mr = np.zeros(_batch + (4, 4))
    Mr[..., 0, 0] = _tmp20 + m0
    Mr[..., 0, 1] = _tmp29
    Mr[..., 0, 2] = _tmp30
    Mr[..., 0, 3] = _tmp31
    Mr[..., 1, 0] = _tmp29
    Mr[..., 1, 1] = J0*_tmp32 + J1*_tmp32 + J2*_tmp32 + _tmp20 + _tmp32*_tmp34 + _tmp32*_tmp35 + _tmp32*_tmp36 + _tmp32*_tmp51 + _tmp33*d0**2 + _tmp41 + _tmp44 + _tmp48
    Mr[..., 1, 2] = _tmp58
    Mr[..., 1, 3] = _tmp59
    Mr[..., 2, 0] = _tmp30
    Mr[..., 2, 1] = _tmp58
    Mr[..., 2, 2] = J1 + _tmp34 + _tmp35 + _tmp51 + _tmp60
    Mr[..., 2, 3] = _tmp61
    Mr[..., 3, 0] = _tmp31
    Mr[..., 3, 1] = _tmp59
    Mr[..., 3, 2] = _tmp61
    Mr[..., 3, 3] = _tmp60
    Vr = np.zeros(_batch + (4,))
    Vr[..., 0] = -_tmp55*_tmp63 - _tmp55*_tmp64 - _tmp56*_tmp65 + _tmp66*(-_tmp37 - _tmp42 - _tmp67 - _tmp68 - _tmp69 - _tmp70) + u2*(-_tmp41*th1_dot - _tmp44*th1_dot - _tmp48*th1_dot - _tmp48*th2_dot)
    Vr[..., 1] = _tmp30*_tmp65 + _tmp64*(-_tmp27 - _tmp46*_tmp72) + th1_dot*(-_tmp27*_tmp62 - _tmp47*_tmp72*th2_dot) + u1*(_tmp67*u2 + _tmp68*u2 + _tmp69*u2 + _tmp70*u2 + _tmp73 + _tmp74) + u2*(-_tmp32*_tmp62*_tmp78 - _tmp62*_tmp79 - _tmp75*_tmp76 - _tmp76*_tmp77 - _tmp76*_tmp79)
    Vr[..., 2] = -_tmp62*_tmp72*_tmp80 - _tmp63*_tmp78 - _tmp64*_tmp78 + _tmp66*(_tmp75 + _tmp77 + _tmp79) + u1*(_tmp39*_tmp73*lc1 + _tmp39*_tmp74*l1 + _tmp45*_tmp80)
    Vr[..., 3] = _tmp26*(_tmp14*_tmp45*u1 + _tmp14*_tmp72*_tmp76 + _tmp65*_tmp72 + _tmp66*(_tmp2*_tmp25 + _tmp32*_tmp72))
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
    # Total ops: 270
    return out
