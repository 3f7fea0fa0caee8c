# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a5796e793c6ee051b776586323c2c39c5dfc77deac99f1655147e4a2f329626c
# content:  sha256:552b951d6d68cf8f0f5b2021158bcaf9d6fe339613db5e1f3a7824117027a2db
r"""Thin disc rolling without slipping on a plane: NumPy kernels.

Source: reference robot of issue 18 (checked against sympy.physics.mechanics' KanesMethod).
$R = R_z(\psi)\,R_x(\theta)\,R_y(\phi)$; $(x_c, y_c)$ is the contact point; the disc's axis is its body $y$ axis.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

import numpy as np

MODEL = "rolling_disc"
PARAMS = ("m", "r", "g", )
DEFAULTS = np.array([2.0, 0.3, 9.81, ])
COORDINATES = ("x_c", "y_c", "psi", "theta", "phi", )
SPEEDS = ("psi_dot", "theta_dot", "phi_dot", )
INPUTS = ("tau_psi", "tau_theta", "tau_phi", )
FAMILIES = {
}


#: Bound once for the one-state path of every kernel below (a global name each instead of a
#: module attribute and a keyword argument on every call: about 0.4 us a call).
_asarray, _array, _float, _empty = np.asarray, np.array, float, np.empty
#: What an argument is that the one-state path takes as it is (otherwise np.asarray(x, float)).
_ndarray, _float64 = np.ndarray, np.dtype(float)

#: States per pass of a batched call: one pass's temporaries (a few hundred arrays of this
#: length) stay in the cache.
CHUNK = 2048


def _sign(x):
    return float((x > 0) - (x < 0))


def _batched(rows, args, shape):
    """``rows`` (a kernel body over one array per entry) over the broadcast batch of ``args``,
    CHUNK states per pass; returns shape batch + ``shape``. A 1-D argument is the same for
    every state (its entries enter as NumPy scalars)."""
    batch = np.broadcast_shapes(*(a.shape[:-1] for a in args))
    n = math.prod(batch)
    flat = [list(a) if a.ndim == 1 else
            np.broadcast_to(a, batch + a.shape[-1:]).reshape(n, a.shape[-1]) for a in args]
    width = math.prod(shape)
    out = np.empty((n, width))
    buf = np.empty((width, min(n, CHUNK)))
    for s in range(0, n, CHUNK):
        e = min(n, s + CHUNK)
        res = rows(*(a if isinstance(a, list) else list(a[s:e].T.copy()) for a in flat))
        for i, v in enumerate(res):
            buf[i, :e - s] = v
        out[s:e] = buf[:, :e - s].T
    return out.reshape(batch + shape)


KERNELS = {
    "mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "mass matrix M(q)", "ops": 26},
    "bias": {"args": ["q", "qd", "p"], "shape": [5], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 43},
    "input_matrix": {"args": ["q", "p"], "shape": [5, 3], "meaning": "input matrix E(q)", "ops": 0},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 5], "meaning": "constraint matrix A(q)", "ops": 4},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 10},
    "null_space": {"args": ["q", "p"], "shape": [5, 3], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 4},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [3, 3], "meaning": "reduced mass matrix S^T M S", "ops": 16},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 23},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 20},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [8], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 45},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [3], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 40},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 4},
    "gravity": {"args": ["q", "p"], "shape": [5], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 5},
    "reduced_gravity": {"args": ["q", "p"], "shape": [3], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 5},
    "observables": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["contact_x", "contact_y", "centre_x", "centre_y"], "blocks": {"centre": {"offset": 2, "shape": [2]}, "contact": {"offset": 0, "shape": [2]}}, "ops": 8},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m, r, _, = _p
    _tmp2 = m*r
    _tmp10 = (r*r)
    _tmp14 = _tmp10*m
    _tmp12 = (1/2)*_tmp14
    _k0 = -5 / 8 * _tmp14
    _k1 = 7 / 8 * _tmp14
    _out_3_3 = (5/4)*_tmp14
    return (_tmp2, _tmp10, _tmp14, _tmp12, _k0, _k1, _out_3_3,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, psi, theta, _, = _q
    m, _, _, = _p
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _tmp2, _tmp10, _tmp14, _tmp12, _k0, _k1, _out_3_3, = _c[1]
    _tmp0 = math.cos(psi)
    _tmp1 = math.sin(theta)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = _tmp0*_tmp3
    _tmp5 = math.sin(psi)
    _tmp6 = _tmp2*math.cos(theta)
    _tmp7 = _tmp5*_tmp6
    _tmp8 = _tmp3*_tmp5
    _tmp9 = -_tmp0*_tmp6
    _tmp13 = _tmp1*_tmp12
    _out_2_2 = _k0 * math.cos(2.0 * theta) + _k1
    return [m, 0, _tmp4, _tmp7, 0, 0, m, _tmp8, _tmp9, 0, _tmp4, _tmp8, _out_2_2, 0, _tmp13, _tmp7, _tmp9, 0, _out_3_3, 0, 0, 0, _tmp13, 0, _tmp12]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, psi, theta, _, = _q
    m, r, _, = _p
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
    _tmp14 = _tmp10*m
    _tmp12 = (1/2)*_tmp14
    _tmp13 = _tmp1*_tmp12
    _out_2_2 = -5/8*_tmp14*np.cos(2*theta) + (7/8)*_tmp14
    _out_3_3 = (5/4)*_tmp14
    return [m, 0, _tmp4, _tmp7, 0, 0, m, _tmp8, _tmp9, 0, _tmp4, _tmp8, _out_2_2, 0, _tmp13, _tmp7, _tmp9, 0, _out_3_3, 0, 0, 0, _tmp13, 0, _tmp12]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("25d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 5, 5). Operations after CSE: 26.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_mass_matrix_rows, (_q, _p,), (5, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_mass_matrix_rows, (_q[None, :], _p[None, :], ), (5, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _MASS_MATRIX_CONSTANTS[0]
        _MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 5))
    _MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _bias_constants(_p):
    """The terms of bias that read the parameters alone."""
    m, r, _, = _p
    _tmp8 = m*r
    _tmp12 = m*(r*r)
    _k0 = 1 / 4 * _tmp12
    _k1 = -1 / 8 * _tmp12
    _k2 = 1 / 2 * _tmp12
    return (_tmp8, _tmp12, _k0, _k1, _k2,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, psi, theta, _, = _q
    _, _, psi_dot, theta_dot, phi_dot, = _qd
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _tmp8, _tmp12, _k0, _k1, _k2, = _c[1]
    _tmp0 = (psi_dot*psi_dot)
    _tmp1 = math.sin(psi)
    _tmp2 = math.sin(theta)
    _tmp4 = (theta_dot*theta_dot)
    _tmp5 = math.cos(psi)
    _tmp6 = math.cos(theta)
    _tmp7 = _tmp2*(_tmp0 + _tmp4)
    _tmp9 = _tmp6*psi_dot*theta_dot
    _tmp10 = _tmp6*phi_dot
    _tmp11 = 5.0*psi_dot*math.sin(2.0*theta)
    _out_0_0 = _tmp8 * (2.0 * _tmp5 * _tmp6 * psi_dot * theta_dot - _tmp1 * _tmp7)
    _out_1_0 = _tmp8*(2.0*_tmp1*_tmp9 + _tmp5*_tmp7)
    _out_2_0 = _k0 * theta_dot * (2.0 * _tmp10 + _tmp11)
    _out_3_0 = _k1 * psi_dot * (4.0 * _tmp10 + _tmp11)
    _out_4_0 = _k2 * _tmp9
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, psi, theta, _, = _q
    _, _, psi_dot, theta_dot, phi_dot, = _qd
    m, r, _, = _p
    _tmp0 = psi_dot**2
    _tmp1 = np.sin(psi)
    _tmp2 = np.sin(theta)
    _tmp4 = theta_dot**2
    _tmp5 = np.cos(psi)
    _tmp6 = np.cos(theta)
    _tmp7 = _tmp2*(_tmp0 + _tmp4)
    _tmp8 = m*r
    _tmp9 = _tmp6*psi_dot*theta_dot
    _tmp10 = _tmp6*phi_dot
    _tmp11 = 5*psi_dot*np.sin(2*theta)
    _tmp12 = m*r**2
    _out_0_0 = _tmp8 * (2 * _tmp5 * _tmp6 * psi_dot * theta_dot - _tmp1 * _tmp7)
    _out_1_0 = _tmp8*(2*_tmp1*_tmp9 + _tmp5*_tmp7)
    _out_2_0 = (1/4)*_tmp12*theta_dot*(2*_tmp10 + _tmp11)
    _out_3_0 = -1/8*_tmp12*psi_dot*(4*_tmp10 + _tmp11)
    _out_4_0 = (1/2)*_tmp12*_tmp9
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("5d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 5). Operations after CSE: 43.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _qd = qd
    _p = p
    if not (type(_q) is _ndarray and type(_qd) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _qd.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _qd = _asarray(qd, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1):
            return _batched(_bias_rows, (_q, _qd, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _BIAS_CONSTANTS[0]
        _BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_2_0 = 1.0
    _out_3_1 = 1.0
    _out_4_2 = 1.0
    return (_out_2_0, _out_3_1, _out_4_2,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_2_0, _out_3_1, _out_4_2, = _c[1]
    return [0, 0, 0, 0, 0, 0, _out_2_0, 0, 0, 0, _out_3_1, 0, 0, 0, _out_4_2]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _out_2_0 = 1
    _out_3_1 = 1
    _out_4_2 = 1
    return [0, 0, 0, 0, 0, 0, _out_2_0, 0, 0, 0, _out_3_1, 0, 0, 0, _out_4_2]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("15d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 5, 3). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (5, 3))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (5, 3))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 3))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_matrix_constants(_p):
    """The terms of constraint_matrix that read the parameters alone."""
    _, r, _, = _p
    _out_0_4 = -r
    return (_out_0_4,)


#: (p, _constraint_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_CONSTRAINT_MATRIX_CONSTANTS = [(None, (), None)]


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, psi, _, _, = _q
    _c = _CONSTRAINT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CONSTRAINT_MATRIX_CONSTANTS[0] = (_p[:], _constraint_matrix_constants(_p), None)
    _out_0_4, = _c[1]
    _tmp0 = math.cos(psi)
    _tmp1 = math.sin(psi)
    _out_1_0 = -_tmp1
    return [_tmp0, _tmp1, 0, 0, _out_0_4, _out_1_0, _tmp0, 0, 0, 0]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, psi, _, _, = _q
    _, r, _, = _p
    _tmp0 = np.cos(psi)
    _tmp1 = np.sin(psi)
    _out_0_4 = -r
    _out_1_0 = -_tmp1
    return [_tmp0, _tmp1, 0, 0, _out_0_4, _out_1_0, _tmp0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_MATRIX_PACK = struct.Struct("10d").pack_into


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 2, 5). Operations after CSE: 4.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_matrix_rows, (_q, _p,), (2, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _constraint_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (2, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
        _CONSTRAINT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 5))
    _CONSTRAINT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state: arguments lists of floats, a list of floats returned."""
    _, _, psi, _, _, = _q
    x_c_dot, y_c_dot, _, _, phi_dot, = _qd
    _, r, _, = _p
    _tmp0 = math.cos(psi)
    _tmp1 = math.sin(psi)
    _out_0_0 = _tmp0*x_c_dot + _tmp1*y_c_dot - phi_dot*r
    _out_1_0 = _tmp0*y_c_dot - _tmp1*x_c_dot
    return [_out_0_0, _out_1_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, psi, _, _, = _q
    x_c_dot, y_c_dot, _, _, phi_dot, = _qd
    _, r, _, = _p
    _tmp0 = np.cos(psi)
    _tmp1 = np.sin(psi)
    _out_0_0 = _tmp0*x_c_dot + _tmp1*y_c_dot - phi_dot*r
    _out_1_0 = _tmp0*y_c_dot - _tmp1*x_c_dot
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_RESIDUAL_PACK = struct.Struct("2d").pack_into


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 2). Operations after CSE: 10.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _qd = qd
    _p = p
    if not (type(_q) is _ndarray and type(_qd) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _qd.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _qd = _asarray(qd, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_residual_rows, (_q, _qd, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_residual_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (2,))[0]
    _out = _empty((2,))
    _CONSTRAINT_RESIDUAL_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _out_2_0 = 1.0
    _out_3_1 = 1.0
    _out_4_2 = 1.0
    return (_out_2_0, _out_3_1, _out_4_2,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, psi, _, _, = _q
    _, r, _, = _p
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _out_2_0, _out_3_1, _out_4_2, = _c[1]
    _out_0_2 = r*math.cos(psi)
    _out_1_2 = r*math.sin(psi)
    return [0, 0, _out_0_2, 0, 0, _out_1_2, _out_2_0, 0, 0, 0, _out_3_1, 0, 0, 0, _out_4_2]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, psi, _, _, = _q
    _, r, _, = _p
    _out_0_2 = r*np.cos(psi)
    _out_1_2 = r*np.sin(psi)
    _out_2_0 = 1
    _out_3_1 = 1
    _out_4_2 = 1
    return [0, 0, _out_0_2, 0, 0, _out_1_2, _out_2_0, 0, 0, 0, _out_3_1, 0, 0, 0, _out_4_2]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("15d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 5, 3). Operations after CSE: 4.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (5, 3))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (5, 3))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 3))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m, r, _, = _p
    _tmp0 = (r*r)
    _tmp4 = _tmp0*m
    _tmp2 = (3/2)*_tmp4
    _k0 = -5 / 8 * _tmp4
    _k1 = 7 / 8 * _tmp4
    _out_1_1 = (5/4)*_tmp4
    return (_tmp0, _tmp4, _tmp2, _k0, _k1, _out_1_1,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp0, _tmp4, _tmp2, _k0, _k1, _out_1_1, = _c[1]
    _tmp3 = _tmp2*math.sin(theta)
    _out_0_0 = _k0 * math.cos(2.0 * theta) + _k1
    return [_out_0_0, 0, _tmp3, 0, _out_1_1, 0, _tmp3, 0, _tmp2]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    m, r, _, = _p
    _tmp0 = r**2
    _tmp4 = _tmp0*m
    _tmp2 = (3/2)*_tmp4
    _tmp3 = _tmp2*np.sin(theta)
    _out_0_0 = -5/8*_tmp4*np.cos(2*theta) + (7/8)*_tmp4
    _out_1_1 = (5/4)*_tmp4
    return [_out_0_0, 0, _tmp3, 0, _out_1_1, 0, _tmp3, 0, _tmp2]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("9d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 3, 3). Operations after CSE: 16.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (3, 3))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (3, 3))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3, 3))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    m, r, _, = _p
    _tmp3 = m*(r*r)
    _k0 = -1 / 8 * _tmp3
    return (_tmp3, _k0,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp3, _k0, = _c[1]
    _tmp0 = math.cos(theta)
    _tmp1 = _tmp0*phi_dot
    _tmp2 = 5.0*psi_dot*math.sin(2.0*theta)
    _tmp4 = _tmp3*theta_dot
    _out_0_0 = (1/4)*_tmp4*(2.0*_tmp1 + _tmp2)
    _out_1_0 = _k0 * psi_dot * (12.0 * _tmp1 + _tmp2)
    _out_2_0 = (5/2)*_tmp0*_tmp4*psi_dot
    return [_out_0_0, _out_1_0, _out_2_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, _, = _p
    _tmp0 = np.cos(theta)
    _tmp1 = _tmp0*phi_dot
    _tmp2 = 5*psi_dot*np.sin(2*theta)
    _tmp3 = m*r**2
    _tmp4 = _tmp3*theta_dot
    _out_0_0 = (1/4)*_tmp4*(2*_tmp1 + _tmp2)
    _out_1_0 = -1/8*_tmp3*psi_dot*(12*_tmp1 + _tmp2)
    _out_2_0 = (5/2)*_tmp0*_tmp4*psi_dot
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("3d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 3). Operations after CSE: 23.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_BIAS_CONSTANTS[0]
        _REDUCED_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m, r, _, = _p
    _k0 = 1 / 16 * m * (r * r)
    return (_k0,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = _k0 * (12.0 * phi_dot * (phi_dot + 2.0 * psi_dot * math.sin(theta)) - psi_dot * psi_dot * (5.0 * math.cos(2.0 * theta) - 7.0) + 10.0 * (theta_dot * theta_dot))
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, _, = _p
    _out_0_0 = (1/16)*m*r**2*(12*phi_dot*(phi_dot + 2*psi_dot*np.sin(theta)) - psi_dot**2*(5*np.cos(2*theta) - 7) + 10*theta_dot**2)
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 20.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1):
            return _batched(_kinetic_energy_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _KINETIC_ENERGY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _kinetic_energy_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_kinetic_energy_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _KINETIC_ENERGY_CONSTANTS[0]
        _KINETIC_ENERGY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _forward_dynamics_constants(_p):
    """The terms of forward_dynamics that read the parameters alone."""
    m, r, g, = _p
    _tmp1 = (r*r)
    _tmp11 = _tmp1*m
    _tmp5 = (3/2)*_tmp11
    _k0 = -5 / 8 * _tmp11
    _k1 = 7 / 8 * _tmp11
    _Mr_1_1 = (5/4)*_tmp11
    _k2 = -1 / 8 * _tmp11
    _k3 = g * m * r
    _s0 = _Mr_1_1 * _tmp5
    return (_tmp1, _tmp11, _tmp5, _k0, _k1, _Mr_1_1, _k2, _k3, _s0,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, psi, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    _, r, _, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp1, _tmp11, _tmp5, _k0, _k1, _Mr_1_1, _k2, _k3, _s0, = _c[1]
    _tmp0 = phi_dot*r
    _tmp2 = 2.0*theta
    _tmp4 = math.sin(theta)
    _tmp6 = _tmp4*_tmp5
    _tmp7 = math.cos(theta)
    _tmp8 = _tmp7*phi_dot
    _tmp9 = 5.0*psi_dot*math.sin(_tmp2)
    _tmp10 = _tmp11*theta_dot
    _qdot_0_0 = _tmp0*math.cos(psi)
    _qdot_1_0 = _tmp0*math.sin(psi)
    _Mr_0_0 = _k0 * math.cos(_tmp2) + _k1
    _Vr_0_0 = (1/4)*_tmp10*(2.0*_tmp8 + _tmp9)
    _Vr_1_0 = _k2 * psi_dot * (12.0 * _tmp8 + _tmp9) - _k3 * _tmp4
    _Vr_2_0 = (5/2)*_tmp10*_tmp7*psi_dot
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _Vr_2_0
    _s2 = -(_Mr_1_1 * _tmp6)
    _det = _Mr_0_0 * _s0 + _tmp6 * _s2
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_rhs_0_0 * _s0 - _rhs_2_0 * (_tmp6 * _Mr_1_1))
    _etad_1_0 = _inv * (_rhs_1_0 * (_Mr_0_0 * _tmp5 - _tmp6 * _tmp6))
    _etad_2_0 = _inv * (_rhs_0_0 * _s2 + _rhs_2_0 * (_Mr_0_0 * _Mr_1_1))
    return [_qdot_0_0, _qdot_1_0, psi_dot, theta_dot, phi_dot, _etad_0_0, _etad_1_0, _etad_2_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, psi, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, g, = _p
    _tmp0 = phi_dot*r
    _tmp1 = r**2
    _tmp2 = 2*theta
    _tmp11 = _tmp1*m
    _tmp4 = np.sin(theta)
    _tmp5 = (3/2)*_tmp11
    _tmp6 = _tmp4*_tmp5
    _tmp7 = np.cos(theta)
    _tmp8 = _tmp7*phi_dot
    _tmp9 = 5*psi_dot*np.sin(_tmp2)
    _tmp10 = _tmp11*theta_dot
    _qdot_0_0 = _tmp0*np.cos(psi)
    _qdot_1_0 = _tmp0*np.sin(psi)
    _Mr_0_0 = -5/8*_tmp11*np.cos(_tmp2) + (7/8)*_tmp11
    _Mr_1_1 = (5/4)*_tmp11
    _Vr_0_0 = (1/4)*_tmp10*(2*_tmp8 + _tmp9)
    _Vr_1_0 = -1 / 8 * _tmp11 * psi_dot * (12 * _tmp8 + _tmp9) - g * m * r * _tmp4
    _Vr_2_0 = (5/2)*_tmp10*_tmp7*psi_dot
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _Vr_2_0
    _s0 = _Mr_1_1 * _tmp5
    _s2 = -(_Mr_1_1 * _tmp6)
    _det = _Mr_0_0 * _s0 + _tmp6 * _s2
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_rhs_0_0 * _s0 - _rhs_2_0 * (_tmp6 * _Mr_1_1))
    _etad_1_0 = _inv * (_rhs_1_0 * (_Mr_0_0 * _tmp5 - _tmp6 * _tmp6))
    _etad_2_0 = _inv * (_rhs_0_0 * _s2 + _rhs_2_0 * (_Mr_0_0 * _Mr_1_1))
    return [_qdot_0_0, _qdot_1_0, psi_dot, theta_dot, phi_dot, _etad_0_0, _etad_1_0, _etad_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("8d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 8). Operations after CSE: 45.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _tau = tau
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_tau) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _tau.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _tau.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _tau = _asarray(tau, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _tau.ndim == 1 and _p.ndim == 1):
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (8,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (8,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((8,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m, r, g, = _p
    _tmp0 = (r*r)
    _tmp10 = _tmp0*m
    _tmp4 = (3/2)*_tmp10
    _k0 = -5 / 8 * _tmp10
    _k1 = 7 / 8 * _tmp10
    _Mr_1_1 = (5/4)*_tmp10
    _k2 = -1 / 8 * _tmp10
    _k3 = g * m * r
    return (_tmp0, _tmp10, _tmp4, _k0, _k1, _Mr_1_1, _k2, _k3,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp0, _tmp10, _tmp4, _k0, _k1, _Mr_1_1, _k2, _k3, = _c[1]
    _tmp1 = 2.0*theta
    _tmp3 = math.sin(theta)
    _tmp5 = _tmp3*_tmp4
    _tmp6 = math.cos(theta)
    _tmp7 = _tmp6*phi_dot
    _tmp8 = 5.0*psi_dot*math.sin(_tmp1)
    _tmp9 = _tmp10*theta_dot
    _Mr_0_0 = _k0 * math.cos(_tmp1) + _k1
    _Vr_0_0 = (1/4)*_tmp9*(2.0*_tmp7 + _tmp8)
    _Vr_1_0 = _k2 * psi_dot * (12.0 * _tmp7 + _tmp8) - _k3 * _tmp3
    _Vr_2_0 = (5/2)*_tmp6*_tmp9*psi_dot
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp5*_u[2]
    _Mu_1_0 = _Mr_1_1*_u[1]
    _Mu_2_0 = _tmp5*_u[0] + _tmp4*_u[2]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    return [_out_0_0, _out_1_0, _out_2_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    psi_dot, theta_dot, phi_dot, = _eta
    m, r, g, = _p
    _tmp0 = r**2
    _tmp1 = 2*theta
    _tmp10 = _tmp0*m
    _tmp3 = np.sin(theta)
    _tmp4 = (3/2)*_tmp10
    _tmp5 = _tmp3*_tmp4
    _tmp6 = np.cos(theta)
    _tmp7 = _tmp6*phi_dot
    _tmp8 = 5*psi_dot*np.sin(_tmp1)
    _tmp9 = _tmp10*theta_dot
    _Mr_0_0 = -5/8*_tmp10*np.cos(_tmp1) + (7/8)*_tmp10
    _Mr_1_1 = (5/4)*_tmp10
    _Vr_0_0 = (1/4)*_tmp9*(2*_tmp7 + _tmp8)
    _Vr_1_0 = -1 / 8 * _tmp10 * psi_dot * (12 * _tmp7 + _tmp8) - g * m * r * _tmp3
    _Vr_2_0 = (5/2)*_tmp6*_tmp9*psi_dot
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp5*_u[2]
    _Mu_1_0 = _Mr_1_1*_u[1]
    _Mu_2_0 = _tmp5*_u[0] + _tmp4*_u[2]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("3d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 3). Operations after CSE: 40.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _u = u
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_u) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _u.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _u.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _u = _asarray(u, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _u.ndim == 1 and _p.ndim == 1):
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _potential_energy_constants(_p):
    """The terms of potential_energy that read the parameters alone."""
    m, r, g, = _p
    _k0 = g * m * r
    return (_k0,)


#: (p, _potential_energy_constants(p), p's bytes or None) of the latest parameter vector.
_POTENTIAL_ENERGY_CONSTANTS = [(None, (), None)]


def _potential_energy_single(_q, _p):
    """potential_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = _k0 * math.cos(theta)
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    m, r, g, = _p
    _out_0_0 = g*m*r*np.cos(theta)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 4.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_potential_energy_rows, (_q, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _POTENTIAL_ENERGY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _potential_energy_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_potential_energy_rows, (_q[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _POTENTIAL_ENERGY_CONSTANTS[0]
        _POTENTIAL_ENERGY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _gravity_constants(_p):
    """The terms of gravity that read the parameters alone."""
    m, r, g, = _p
    _k0 = -g * m * r
    return (_k0,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    _c = _GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _GRAVITY_CONSTANTS[0] = (_p[:], _gravity_constants(_p), None)
    _k0, = _c[1]
    _out_3_0 = _k0 * math.sin(theta)
    return [0, 0, 0, _out_3_0, 0]


def _gravity_rows(_q, _p):
    """gravity over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    m, r, g, = _p
    _out_3_0 = -g*m*r*np.sin(theta)
    return [0, 0, 0, _out_3_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_GRAVITY_PACK = struct.Struct("5d").pack_into


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 5). Operations after CSE: 5.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_gravity_rows, (_q, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_gravity_rows, (_q[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _GRAVITY_CONSTANTS[0]
        _GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _GRAVITY_PACK(_out, 0, *_res)
    return _out


def _reduced_gravity_constants(_p):
    """The terms of reduced_gravity that read the parameters alone."""
    m, r, g, = _p
    _k0 = -g * m * r
    return (_k0,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, theta, _, = _q
    _c = _REDUCED_GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_GRAVITY_CONSTANTS[0] = (_p[:], _reduced_gravity_constants(_p), None)
    _k0, = _c[1]
    _out_1_0 = _k0 * math.sin(theta)
    return [0, _out_1_0, 0]


def _reduced_gravity_rows(_q, _p):
    """reduced_gravity over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, theta, _, = _q
    m, r, g, = _p
    _out_1_0 = -g*m*r*np.sin(theta)
    return [0, _out_1_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_GRAVITY_PACK = struct.Struct("3d").pack_into


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 3). Operations after CSE: 5.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_gravity_rows, (_q, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_gravity_rows, (_q[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_GRAVITY_CONSTANTS[0]
        _REDUCED_GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _REDUCED_GRAVITY_PACK(_out, 0, *_res)
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state: arguments lists of floats, a list of floats returned."""
    x_c, y_c, psi, theta, _, = _q
    _, r, _, = _p
    _tmp0 = r*math.sin(theta)
    _out_2_0 = _tmp0*math.sin(psi) + x_c
    _out_3_0 = y_c - _tmp0 * math.cos(psi)
    return [x_c, y_c, _out_2_0, _out_3_0]


def _observables_rows(_q, _eta, _p):
    """observables over states: each argument a list of one array (or scalar) per entry."""
    x_c, y_c, psi, theta, _, = _q
    _, r, _, = _p
    _tmp0 = r*np.sin(theta)
    _out_2_0 = _tmp0*np.sin(psi) + x_c
    _out_3_0 = y_c - _tmp0 * np.cos(psi)
    return [x_c, y_c, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_OBSERVABLES_PACK = struct.Struct("4d").pack_into


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 4). Operations after CSE: 8.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1):
            return _batched(_observables_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _observables_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_observables_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    _out = _empty((4,))
    _OBSERVABLES_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, _x6, _x7, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, _a6, _a7, = _forward_dynamics_single(_x[:5], _x[5:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, _b6, _b7, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, _x4 + _h2 * _a4, ], [_x5 + _h2 * _a5, _x6 + _h2 * _a6, _x7 + _h2 * _a7, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, _c6, _c7, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, _x4 + _h2 * _b4, ], [_x5 + _h2 * _b5, _x6 + _h2 * _b6, _x7 + _h2 * _b7, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, _d6, _d7, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, _x4 + _h * _c4, ], [_x5 + _h * _c5, _x6 + _h * _c6, _x7 + _h * _c7, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), _x6 + _h6 * (_a6 + 2.0 * _b6 + 2.0 * _c6 + _d6), _x7 + _h6 * (_a7 + 2.0 * _b7 + 2.0 * _c7 + _d7), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 8), as the C
    backend's: ``tau`` is (3,) (held over the whole horizon) or (nsteps, 3) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 8))
    for _k in range(nsteps):
        try:
            _x = _rk4_step(_x, _taus[_k], _p, dt)
        except (ZeroDivisionError, ValueError, OverflowError):  # inf or nan on NumPy's path
            return _out[:_k]
        _s = sum(_x)
        if _s - _s != 0.0 and not all(math.isfinite(v) for v in _x):
            return _out[:_k]
        _out[_k] = _x
    return _out
