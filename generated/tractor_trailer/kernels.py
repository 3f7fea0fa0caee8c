# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b40d3215336e681928fea31be6833b89677bc34bba17f902033741697ec04b75
# content:  sha256:689cd184e9fdc1140a51f8851b9a15fb90e989c117a2bffd4d1364fb6ddb776d
r"""Differential-drive tractor with one on-axle-hitched passive trailer: NumPy kernels.

Source: worked example of docs/adding-a-robot.md (not a paper model).
Speeds $[v, w]$: forward speed and yaw rate of the tractor; the hitch is the tractor axle centre. The trailer follows $\dot\theta_1 = (v/d_1)\sin(\theta_0 - \theta_1)$.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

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
    "mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "mass matrix M(q)", "ops": 24},
    "bias": {"args": ["q", "qd", "p"], "shape": [4], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 17},
    "input_matrix": {"args": ["q", "p"], "shape": [4, 2], "meaning": "input matrix E(q)", "ops": 2},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 4], "meaning": "constraint matrix A(q)", "ops": 7},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 12},
    "null_space": {"args": ["q", "p"], "shape": [4, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 5},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 21},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 32},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 26},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [6], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 50},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 43},
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "point $L$ ahead of the tractor axle: outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"], "ops": 12},
    "lookahead_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (lookahead)", "ops": 5},
    "lookahead_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (lookahead)", "ops": 12},
    "lookahead_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (lookahead)", "ops": 0},
    "lookahead_det_factors": {"args": ["q", "eta", "p"], "shape": [1], "meaning": "factors of det Phi (lookahead), ordered as the manifest\u0027s singular_set", "ops": 0},
    "lookahead_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [1, 4], "meaning": "Jacobian of the det Phi factors (lookahead) with respect to q", "ops": 0},
    "lookahead_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (lookahead)", "ops": 55},
    "headings_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "trailer and tractor headings: outputs and derivatives below r", "entries": ["theta1", "theta0", "theta1_dot", "theta0_dot"], "ops": 4},
    "headings_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (headings)", "ops": 3},
    "headings_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (headings)", "ops": 15},
    "headings_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (headings)", "ops": 3},
    "headings_det_factors": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "factors of det Phi (headings), ordered as the manifest\u0027s singular_set", "ops": 2},
    "headings_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [2, 4], "meaning": "Jacobian of the det Phi factors (headings) with respect to q", "ops": 3},
    "headings_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (headings)", "ops": 52},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = m0 + m1
    _tmp1 = d0*m0
    _k0 = -_tmp1
    _tmp3 = d1 - e1
    _tmp7 = _tmp3*m1
    _k1 = -_tmp7
    _out_2_2 = J0 + (d0*d0)*m0
    _out_3_3 = J1 + m1*(d1*(d1 - 2.0*e1) + (e1*e1))
    return (_tmp0, _tmp1, _k0, _tmp3, _tmp7, _k1, _out_2_2, _out_3_3,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _tmp0, _tmp1, _k0, _tmp3, _tmp7, _k1, _out_2_2, _out_3_3, = _c[1]
    _tmp2 = _k0 * math.sin(theta0)
    _tmp4 = _tmp7*math.sin(theta1)
    _tmp5 = _tmp1*math.cos(theta0)
    _tmp6 = _k1 * math.cos(theta1)
    return [_tmp0, 0, _tmp2, _tmp4, 0, _tmp0, _tmp5, _tmp6, _tmp2, _tmp5, _out_2_2, 0, _tmp4, _tmp6, 0, _out_3_3]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = m0 + m1
    _tmp1 = d0*m0
    _tmp2 = -_tmp1*np.sin(theta0)
    _tmp3 = d1 - e1
    _tmp7 = _tmp3*m1
    _tmp4 = _tmp7*np.sin(theta1)
    _tmp5 = _tmp1*np.cos(theta0)
    _tmp6 = -_tmp7*np.cos(theta1)
    _out_2_2 = J0 + d0**2*m0
    _out_3_3 = J1 + m1*(d1*(d1 - 2*e1) + e1**2)
    return [_tmp0, 0, _tmp2, _tmp4, 0, _tmp0, _tmp5, _tmp6, _tmp2, _tmp5, _out_2_2, 0, _tmp4, _tmp6, 0, _out_3_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("16d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 4, 4). Operations after CSE: 24.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_mass_matrix_rows, (_q, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_mass_matrix_rows, (_q[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _MASS_MATRIX_CONSTANTS[0]
        _MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _bias_constants(_p):
    """The terms of bias that read the parameters alone."""
    m0, _, d0, m1, _, d1, e1, _, = _p
    _tmp2 = d1 - e1
    _k0 = _tmp2 * m1
    _k1 = d0 * m0
    return (_tmp2, _k0, _k1,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _, _, theta0_dot, theta1_dot, = _qd
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _tmp2, _k0, _k1, = _c[1]
    _tmp1 = (theta1_dot*theta1_dot)
    _tmp3 = _k0 * _tmp1
    _tmp4 = _k1 * (theta0_dot * theta0_dot)
    _out_0_0 = _tmp3*math.cos(theta1) - _tmp4*math.cos(theta0)
    _out_1_0 = _tmp3*math.sin(theta1) - _tmp4*math.sin(theta0)
    return [_out_0_0, _out_1_0, 0, 0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _, _, theta0_dot, theta1_dot, = _qd
    m0, _, d0, m1, _, d1, e1, _, = _p
    _tmp1 = theta1_dot**2
    _tmp2 = d1 - e1
    _tmp3 = _tmp2 * m1 * _tmp1
    _tmp4 = d0*m0*theta0_dot**2
    _out_0_0 = _tmp3*np.cos(theta1) - _tmp4*np.cos(theta0)
    _out_1_0 = _tmp3*np.sin(theta1) - _tmp4*np.sin(theta0)
    return [_out_0_0, _out_1_0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("4d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 4). Operations after CSE: 17.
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
            return _batched(_bias_rows, (_q, _qd, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _BIAS_CONSTANTS[0]
        _BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_2_1 = 1.0
    return (_out_2_1,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, _, = _q
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_2_1, = _c[1]
    _out_0_0 = math.cos(theta0)
    _out_1_0 = math.sin(theta0)
    return [_out_0_0, 0, _out_1_0, 0, 0, _out_2_1, 0, 0]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, _, = _q
    _out_0_0 = np.cos(theta0)
    _out_1_0 = np.sin(theta0)
    _out_2_1 = 1
    return [_out_0_0, 0, _out_1_0, 0, 0, _out_2_1, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("8d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 4, 2). Operations after CSE: 2.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (4, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (4, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 2))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_matrix_constants(_p):
    """The terms of constraint_matrix that read the parameters alone."""
    _, _, _, _, _, d1, _, _, = _p
    _out_1_3 = -d1
    return (_out_1_3,)


#: (p, _constraint_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_CONSTRAINT_MATRIX_CONSTANTS = [(None, (), None)]


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _c = _CONSTRAINT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CONSTRAINT_MATRIX_CONSTANTS[0] = (_p[:], _constraint_matrix_constants(_p), None)
    _out_1_3, = _c[1]
    _out_0_0 = -math.sin(theta0)
    _out_0_1 = math.cos(theta0)
    _out_1_0 = -math.sin(theta1)
    _out_1_1 = math.cos(theta1)
    return [_out_0_0, _out_0_1, 0, 0, _out_1_0, _out_1_1, 0, _out_1_3]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = -np.sin(theta0)
    _out_0_1 = np.cos(theta0)
    _out_1_0 = -np.sin(theta1)
    _out_1_1 = np.cos(theta1)
    _out_1_3 = -d1
    return [_out_0_0, _out_0_1, 0, 0, _out_1_0, _out_1_1, 0, _out_1_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_MATRIX_PACK = struct.Struct("8d").pack_into


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 2, 4). Operations after CSE: 7.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_matrix_rows, (_q, _p,), (2, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _constraint_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (2, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
        _CONSTRAINT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 4))
    _CONSTRAINT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_residual_constants(_p):
    """The terms of constraint_residual that read the parameters alone."""
    _, _, _, _, _, d1, _, _, = _p
    _k0 = -d1
    return (_k0,)


#: (p, _constraint_residual_constants(p), p's bytes or None) of the latest parameter vector.
_CONSTRAINT_RESIDUAL_CONSTANTS = [(None, (), None)]


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    x0_dot, y0_dot, _, theta1_dot, = _qd
    _c = _CONSTRAINT_RESIDUAL_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CONSTRAINT_RESIDUAL_CONSTANTS[0] = (_p[:], _constraint_residual_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = y0_dot * math.cos(theta0) - x0_dot * math.sin(theta0)
    _out_1_0 = _k0 * theta1_dot - x0_dot * math.sin(theta1) + y0_dot * math.cos(theta1)
    return [_out_0_0, _out_1_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    x0_dot, y0_dot, _, theta1_dot, = _qd
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = y0_dot * np.cos(theta0) - x0_dot * np.sin(theta0)
    _out_1_0 = -d1*theta1_dot - x0_dot*np.sin(theta1) + y0_dot*np.cos(theta1)
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_RESIDUAL_PACK = struct.Struct("2d").pack_into


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 2). Operations after CSE: 12.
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
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CONSTRAINT_RESIDUAL_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_residual_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CONSTRAINT_RESIDUAL_CONSTANTS[0]
        _CONSTRAINT_RESIDUAL_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _CONSTRAINT_RESIDUAL_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _out_2_1 = 1.0
    return (_out_2_1,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _out_2_1, = _c[1]
    _out_0_0 = math.cos(theta0)
    _out_1_0 = math.sin(theta0)
    _out_3_0 = math.sin(theta0 - theta1)/d1
    return [_out_0_0, 0, _out_1_0, 0, 0, _out_2_1, _out_3_0, 0]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = np.cos(theta0)
    _out_1_0 = np.sin(theta0)
    _out_2_1 = 1
    _out_3_0 = np.sin(theta0 - theta1)/d1
    return [_out_0_0, 0, _out_1_0, 0, 0, _out_2_1, _out_3_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("8d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 4, 2). Operations after CSE: 5.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (4, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (4, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 2))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp1 = 1.0/(d1*d1)
    _tmp2 = _tmp1*(J1 + (e1*e1)*m1)
    _k0 = 1 / 2 * _tmp2 + m0 + 1 / 2 * m1
    _k1 = 1 / 2 * (m1 - _tmp2)
    _out_1_1 = J0 + (d0*d0)*m0
    return (_tmp1, _tmp2, _k0, _k1, _out_1_1,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp1, _tmp2, _k0, _k1, _out_1_1, = _c[1]
    _out_0_0 = _k0 + _k1 * math.cos(2.0 * theta0 - 2.0 * theta1)
    return [_out_0_0, 0, 0, _out_1_1]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp1 = 1/d1**2
    _tmp2 = _tmp1*(J1 + e1**2*m1)
    _out_0_0 = 1 / 2 * _tmp2 + m0 + 1 / 2 * m1 + 1 / 2 * (m1 - _tmp2) * np.cos(2 * theta0 - 2 * theta1)
    _out_1_1 = J0 + d0**2*m0
    return [_out_0_0, 0, 0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("4d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 2, 2). Operations after CSE: 21.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    m0, _, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = d0*m0
    _tmp1 = 1.0/(d1*d1)
    _tmp2 = _tmp1*(J1 + (e1*e1)*m1) - m1
    _k0 = 1 / 4 * _tmp2
    return (_tmp0, _tmp1, _tmp2, _k0,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp0, _tmp1, _tmp2, _k0, = _c[1]
    _tmp3 = v*w
    _out_0_0 = _k0 * (2.0 * _tmp3 * math.sin(2.0 * theta0 - 2.0 * theta1) + v * v * (math.cos(3.0 * theta0 - 3.0 * theta1) - math.cos(theta0 - theta1)) / d1) - _tmp0 * (w * w)
    _out_1_0 = _tmp0*_tmp3
    return [_out_0_0, _out_1_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, _, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = d0*m0
    _tmp1 = 1/d1**2
    _tmp2 = _tmp1*(J1 + e1**2*m1) - m1
    _tmp3 = v*w
    _out_0_0 = 1 / 4 * _tmp2 * (2 * _tmp3 * np.sin(2 * theta0 - 2 * theta1) + v ** 2 * (np.cos(3 * theta0 - 3 * theta1) - np.cos(theta0 - theta1)) / d1) - _tmp0 * w ** 2
    _out_1_0 = _tmp0*_tmp3
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("2d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 2). Operations after CSE: 32.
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
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_BIAS_CONSTANTS[0]
        _REDUCED_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1.0/(d1*d1)
    _tmp1 = _tmp0*(J1 + (e1*e1)*m1)
    _k0 = _tmp1 + 2.0 * m0 + m1
    _k1 = m1 - _tmp1
    _k2 = 1 / 2 * (J0 + d0 * d0 * m0)
    return (_tmp0, _tmp1, _k0, _k1, _k2,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _tmp0, _tmp1, _k0, _k1, _k2, = _c[1]
    _out_0_0 = 1 / 4 * (v * v) * (_k0 + _k1 * math.cos(2.0 * theta0 - 2.0 * theta1)) + _k2 * (w * w)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1/d1**2
    _tmp1 = _tmp0*(J1 + e1**2*m1)
    _out_0_0 = 1 / 4 * v ** 2 * (_tmp1 + 2 * m0 + m1 + (m1 - _tmp1) * np.cos(2 * theta0 - 2 * theta1)) + 1 / 2 * (J0 + d0 ** 2 * m0) * w ** 2
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 26.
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
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1.0/d1
    _tmp3 = 1.0/(d1*d1)
    _tmp8 = _tmp3*(J1 + (e1*e1)*m1)
    _tmp7 = _tmp8 - m1
    _tmp10 = d0*m0
    _k0 = 1 / 2 * _tmp8 + m0 + 1 / 2 * m1
    _k1 = -1 / 2 * _tmp7
    _Mr_1_1 = J0 + (d0*d0)*m0
    _k2 = 1 / 4 * _tmp7
    return (_tmp0, _tmp3, _tmp8, _tmp7, _tmp10, _k0, _k1, _Mr_1_1, _k2,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp0, _tmp3, _tmp8, _tmp7, _tmp10, _k0, _k1, _Mr_1_1, _k2, = _c[1]
    _tmp1 = theta0 - theta1
    _tmp6 = 2.0*theta0 - 2.0*theta1
    _tmp9 = _tmp0*v
    _qdot_0_0 = v*math.cos(theta0)
    _qdot_1_0 = v*math.sin(theta0)
    _qdot_3_0 = _tmp9*math.sin(_tmp1)
    _Mr_0_0 = _k0 + _k1 * math.cos(_tmp6)
    _Vr_0_0 = _k2 * v * (_tmp9 * (math.cos(3.0 * theta0 - 3.0 * theta1) - math.cos(_tmp1)) + 2.0 * w * math.sin(_tmp6)) - _tmp10 * (w * w)
    _Vr_1_0 = _tmp10*v*w
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _det = _Mr_0_0 * _Mr_1_1
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_Mr_1_1 * _rhs_0_0)
    _etad_1_0 = _inv * (_Mr_0_0 * _rhs_1_0)
    return [_qdot_0_0, _qdot_1_0, w, _qdot_3_0, _etad_0_0, _etad_1_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1/d1
    _tmp1 = theta0 - theta1
    _tmp3 = 1/d1**2
    _tmp6 = 2*theta0 - 2*theta1
    _tmp8 = _tmp3*(J1 + e1**2*m1)
    _tmp7 = _tmp8 - m1
    _tmp9 = _tmp0*v
    _tmp10 = d0*m0
    _qdot_0_0 = v*np.cos(theta0)
    _qdot_1_0 = v*np.sin(theta0)
    _qdot_3_0 = _tmp9*np.sin(_tmp1)
    _Mr_0_0 = 1 / 2 * _tmp8 + m0 + 1 / 2 * m1 + -1 / 2 * _tmp7 * np.cos(_tmp6)
    _Mr_1_1 = J0 + d0**2*m0
    _Vr_0_0 = 1 / 4 * _tmp7 * v * (_tmp9 * (np.cos(3 * theta0 - 3 * theta1) - np.cos(_tmp1)) + 2 * w * np.sin(_tmp6)) - _tmp10 * w ** 2
    _Vr_1_0 = _tmp10*v*w
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _det = _Mr_0_0 * _Mr_1_1
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_Mr_1_1 * _rhs_0_0)
    _etad_1_0 = _inv * (_Mr_0_0 * _rhs_1_0)
    return [_qdot_0_0, _qdot_1_0, w, _qdot_3_0, _etad_0_0, _etad_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("6d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 6). Operations after CSE: 50.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp1 = 1.0/(d1*d1)
    _tmp6 = _tmp1*(J1 + (e1*e1)*m1)
    _tmp5 = _tmp6 - m1
    _tmp7 = d0*m0
    _k0 = 1 / 2 * _tmp6 + m0 + 1 / 2 * m1
    _k1 = -1 / 2 * _tmp5
    _Mr_1_1 = J0 + (d0*d0)*m0
    _k2 = 1 / 4 * _tmp5
    return (_tmp1, _tmp6, _tmp5, _tmp7, _k0, _k1, _Mr_1_1, _k2,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp1, _tmp6, _tmp5, _tmp7, _k0, _k1, _Mr_1_1, _k2, = _c[1]
    _tmp4 = 2.0*theta0 - 2.0*theta1
    _Mr_0_0 = _k0 + _k1 * math.cos(_tmp4)
    _Vr_0_0 = _k2 * v * (2.0 * w * math.sin(_tmp4) + v * (math.cos(3.0 * theta0 - 3.0 * theta1) - math.cos(theta0 - theta1)) / d1) - _tmp7 * (w * w)
    _Vr_1_0 = _tmp7*v*w
    _Mu_0_0 = _Mr_0_0*_u[0]
    _Mu_1_0 = _Mr_1_1*_u[1]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp1 = 1/d1**2
    _tmp4 = 2*theta0 - 2*theta1
    _tmp6 = _tmp1*(J1 + e1**2*m1)
    _tmp5 = _tmp6 - m1
    _tmp7 = d0*m0
    _Mr_0_0 = 1 / 2 * _tmp6 + m0 + 1 / 2 * m1 + -1 / 2 * _tmp5 * np.cos(_tmp4)
    _Mr_1_1 = J0 + d0**2*m0
    _Vr_0_0 = 1 / 4 * _tmp5 * v * (2 * w * np.sin(_tmp4) + v * (np.cos(3 * theta0 - 3 * theta1) - np.cos(theta0 - theta1)) / d1) - _tmp7 * w ** 2
    _Vr_1_0 = _tmp7*v*w
    _Mu_0_0 = _Mr_0_0*_u[0]
    _Mu_1_0 = _Mr_1_1*_u[1]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 2). Operations after CSE: 43.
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
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _lookahead_output_single(_q, _eta, _p):
    """lookahead_output for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta0, _, = _q
    v, w, = _eta
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = math.cos(theta0)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(theta0)
    _tmp3 = L*_tmp2
    _out_0_0 = _tmp1 + x0
    _out_1_0 = _tmp3 + y0
    _out_2_0 = _tmp0*v - _tmp3*w
    _out_3_0 = _tmp1*w + _tmp2*v
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _lookahead_output_rows(_q, _eta, _p):
    """lookahead_output over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta0, _, = _q
    v, w, = _eta
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = np.cos(theta0)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(theta0)
    _tmp3 = L*_tmp2
    _out_0_0 = _tmp1 + x0
    _out_1_0 = _tmp3 + y0
    _out_2_0 = _tmp0*v - _tmp3*w
    _out_3_0 = _tmp1*w + _tmp2*v
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_OUTPUT_PACK = struct.Struct("4d").pack_into


def lookahead_output(q, eta, p):
    r"""Point $L$ ahead of the tractor axle: outputs and derivatives below r.

    Returns shape (..., 4). Operations after CSE: 12.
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
            return _batched(_lookahead_output_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    _out = _empty((4,))
    _LOOKAHEAD_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _lookahead_decoupling_constants(_p):
    """The terms of lookahead_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, L, = _p
    _k0 = -L
    return (_k0,)


#: (p, _lookahead_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_DECOUPLING_CONSTANTS = [(None, (), None)]


def _lookahead_decoupling_single(_q, _eta, _p):
    """lookahead_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, _, = _q
    _, _, _, _, _, _, _, L, = _p
    _c = _LOOKAHEAD_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_DECOUPLING_CONSTANTS[0] = (_p[:], _lookahead_decoupling_constants(_p), None)
    _k0, = _c[1]
    _tmp0 = math.cos(theta0)
    _tmp1 = math.sin(theta0)
    _out_0_1 = _k0 * _tmp1
    _out_1_1 = L*_tmp0
    return [_tmp0, _out_0_1, _tmp1, _out_1_1]


def _lookahead_decoupling_rows(_q, _eta, _p):
    """lookahead_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, _, = _q
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = np.cos(theta0)
    _tmp1 = np.sin(theta0)
    _out_0_1 = -L*_tmp1
    _out_1_1 = L*_tmp0
    return [_tmp0, _out_0_1, _tmp1, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DECOUPLING_PACK = struct.Struct("4d").pack_into


def lookahead_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (lookahead).

    Returns shape (..., 2, 2). Operations after CSE: 5.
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
            return _batched(_lookahead_decoupling_rows, (_q, _eta, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_DECOUPLING_CONSTANTS[0]
        _LOOKAHEAD_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _LOOKAHEAD_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _lookahead_drift_single(_q, _eta, _p):
    """lookahead_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, _, = _q
    v, w, = _eta
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = math.sin(theta0)
    _tmp1 = math.cos(theta0)
    _tmp2 = L*w
    _out_0_0 = -w*(_tmp0*v + _tmp1*_tmp2)
    _out_1_0 = w * (_tmp1 * v - _tmp0 * _tmp2)
    return [_out_0_0, _out_1_0]


def _lookahead_drift_rows(_q, _eta, _p):
    """lookahead_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, _, = _q
    v, w, = _eta
    _, _, _, _, _, _, _, L, = _p
    _tmp0 = np.sin(theta0)
    _tmp1 = np.cos(theta0)
    _tmp2 = L*w
    _out_0_0 = -w*(_tmp0*v + _tmp1*_tmp2)
    _out_1_0 = w * (_tmp1 * v - _tmp0 * _tmp2)
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DRIFT_PACK = struct.Struct("2d").pack_into


def lookahead_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (lookahead).

    Returns shape (..., 2). Operations after CSE: 12.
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
            return _batched(_lookahead_drift_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    _out = _empty((2,))
    _LOOKAHEAD_DRIFT_PACK(_out, 0, *_res)
    return _out


def _lookahead_det_decoupling_single(_q, _eta, _p):
    """lookahead_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, _, L, = _p
    return [L]


def _lookahead_det_decoupling_rows(_q, _eta, _p):
    """lookahead_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, _, L, = _p
    return [L]


def lookahead_det_decoupling(q, eta, p):
    r"""Det Phi (lookahead).

    Returns shape (...). Operations after CSE: 0.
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
            return _batched(_lookahead_det_decoupling_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_det_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    return _array(_res[0], _float)


def _lookahead_det_factors_single(_q, _eta, _p):
    """lookahead_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, _, L, = _p
    return [L]


def _lookahead_det_factors_rows(_q, _eta, _p):
    """lookahead_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, _, L, = _p
    return [L]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DET_FACTORS_PACK = struct.Struct("1d").pack_into


def lookahead_det_factors(q, eta, p):
    r"""Factors of det Phi (lookahead), ordered as the manifest's singular_set.

    Returns shape (..., 1). Operations after CSE: 0.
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
            return _batched(_lookahead_det_factors_rows, (_q, _eta, _p,), (1,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (1,))[0]
    _out = _empty((1,))
    _LOOKAHEAD_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _lookahead_det_factors_D_q_single(_q, _eta, _p):
    """lookahead_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    return [0, 0, 0, 0]


def _lookahead_det_factors_D_q_rows(_q, _eta, _p):
    """lookahead_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    return [0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DET_FACTORS_D_Q_PACK = struct.Struct("4d").pack_into


def lookahead_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (lookahead) with respect to q.

    Returns shape (..., 1, 4). Operations after CSE: 0.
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
            return _batched(_lookahead_det_factors_D_q_rows, (_q, _eta, _p,), (1, 4))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (1, 4))[0]
    _out = _empty((1, 4))
    _LOOKAHEAD_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _lookahead_linearizing_torque_constants(_p):
    """The terms of lookahead_linearizing_torque that read the parameters alone."""
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp7 = 1.0/(d1*d1)
    _tmp12 = _tmp7*(J1 + (e1*e1)*m1)
    _tmp11 = _tmp12 - m1
    _tmp16 = d0*m0
    _k0 = 1 / 2 * _tmp12 + m0 + 1 / 2 * m1
    _k1 = -1 / 2 * _tmp11
    _Mr_1_1 = J0 + (d0*d0)*m0
    _k2 = 1 / 4 * _tmp11
    return (_tmp7, _tmp12, _tmp11, _tmp16, _k0, _k1, _Mr_1_1, _k2,)


#: (p, _lookahead_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _lookahead_linearizing_torque_single(_q, _eta, _v, _p):
    """lookahead_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, L, = _p
    _c = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _lookahead_linearizing_torque_constants(_p), None)
    _tmp7, _tmp12, _tmp11, _tmp16, _k0, _k1, _Mr_1_1, _k2, = _c[1]
    _tmp0 = math.cos(theta0)
    _tmp1 = math.sin(theta0)
    _tmp5 = (w*w)
    _tmp10 = 2.0*theta0 - 2.0*theta1
    _tmp13 = L*_tmp1
    _tmp14 = L*_tmp0
    _tmp17 = v*w
    _Phi_0_1 = -_tmp13
    _drift_0_0 = -_tmp1*_tmp17 - _tmp14*_tmp5
    _drift_1_0 = _tmp0*_tmp17 - _tmp13*_tmp5
    _Mr_0_0 = _k0 + _k1 * math.cos(_tmp10)
    _Vr_0_0 = _k2 * v * (2.0 * w * math.sin(_tmp10) + v * (math.cos(3.0 * theta0 - 3.0 * theta1) - math.cos(theta0 - theta1)) / d1) - _tmp16 * _tmp5
    _Vr_1_0 = _tmp16*_tmp17
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1] - _drift_1_0
    _det = _tmp0*_tmp14 - _Phi_0_1*_tmp1
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_tmp14 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_tmp0*_e_1_0 - _tmp1*_e_0_0)
    _Mu_0_0 = _Mr_0_0*_uu_0_0
    _Mu_1_0 = _Mr_1_1*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _lookahead_linearizing_torque_rows(_q, _eta, _v, _p):
    """lookahead_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, L, = _p
    _tmp0 = np.cos(theta0)
    _tmp1 = np.sin(theta0)
    _tmp5 = w**2
    _tmp7 = 1/d1**2
    _tmp10 = 2*theta0 - 2*theta1
    _tmp12 = _tmp7*(J1 + e1**2*m1)
    _tmp11 = _tmp12 - m1
    _tmp13 = L*_tmp1
    _tmp14 = L*_tmp0
    _tmp17 = v*w
    _tmp16 = d0*m0
    _Phi_0_1 = -_tmp13
    _drift_0_0 = -_tmp1*_tmp17 - _tmp14*_tmp5
    _drift_1_0 = _tmp0*_tmp17 - _tmp13*_tmp5
    _Mr_0_0 = 1 / 2 * _tmp12 + m0 + 1 / 2 * m1 + -1 / 2 * _tmp11 * np.cos(_tmp10)
    _Mr_1_1 = J0 + d0**2*m0
    _Vr_0_0 = 1 / 4 * _tmp11 * v * (2 * w * np.sin(_tmp10) + v * (np.cos(3 * theta0 - 3 * theta1) - np.cos(theta0 - theta1)) / d1) - _tmp16 * _tmp5
    _Vr_1_0 = _tmp16*_tmp17
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1] - _drift_1_0
    _det = _tmp0*_tmp14 - _Phi_0_1*_tmp1
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_tmp14 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_tmp0*_e_1_0 - _tmp1*_e_0_0)
    _Mu_0_0 = _Mr_0_0*_uu_0_0
    _Mu_1_0 = _Mr_1_1*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def lookahead_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead).

    Returns shape (..., 2). Operations after CSE: 55.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _v = v
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_v) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _v.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _v = _asarray(v, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1):
            return _batched(_lookahead_linearizing_torque_rows, (_q, _eta, _v, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0]
        _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LOOKAHEAD_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _headings_output_single(_q, _eta, _p):
    """headings_output for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _out_2_0 = v*math.sin(theta0 - theta1)/d1
    return [theta1, theta0, _out_2_0, w]


def _headings_output_rows(_q, _eta, _p):
    """headings_output over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _out_2_0 = v*np.sin(theta0 - theta1)/d1
    return [theta1, theta0, _out_2_0, w]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADINGS_OUTPUT_PACK = struct.Struct("4d").pack_into


def headings_output(q, eta, p):
    r"""Trailer and tractor headings: outputs and derivatives below r.

    Returns shape (..., 4). Operations after CSE: 4.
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
            return _batched(_headings_output_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _headings_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    _out = _empty((4,))
    _HEADINGS_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _headings_decoupling_constants(_p):
    """The terms of headings_decoupling that read the parameters alone."""
    _out_1_1 = 1.0
    return (_out_1_1,)


#: (p, _headings_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_HEADINGS_DECOUPLING_CONSTANTS = [(None, (), None)]


def _headings_decoupling_single(_q, _eta, _p):
    """headings_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _c = _HEADINGS_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _HEADINGS_DECOUPLING_CONSTANTS[0] = (_p[:], _headings_decoupling_constants(_p), None)
    _out_1_1, = _c[1]
    _out_0_0 = math.sin(theta0 - theta1)/d1
    return [_out_0_0, 0, 0, _out_1_1]


def _headings_decoupling_rows(_q, _eta, _p):
    """headings_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = np.sin(theta0 - theta1)/d1
    _out_1_1 = 1
    return [_out_0_0, 0, 0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADINGS_DECOUPLING_PACK = struct.Struct("4d").pack_into


def headings_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (headings).

    Returns shape (..., 2, 2). Operations after CSE: 3.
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
            return _batched(_headings_decoupling_rows, (_q, _eta, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _HEADINGS_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _headings_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _HEADINGS_DECOUPLING_CONSTANTS[0]
        _HEADINGS_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _HEADINGS_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _headings_drift_constants(_p):
    """The terms of headings_drift that read the parameters alone."""
    _, _, _, _, _, d1, _, _, = _p
    _k0 = d1 * d1
    return (_k0,)


#: (p, _headings_drift_constants(p), p's bytes or None) of the latest parameter vector.
_HEADINGS_DRIFT_CONSTANTS = [(None, (), None)]


def _headings_drift_single(_q, _eta, _p):
    """headings_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _c = _HEADINGS_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _HEADINGS_DRIFT_CONSTANTS[0] = (_p[:], _headings_drift_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = v * w * math.cos(theta0 - theta1) / d1 - 1 / 2 * (v * v) * math.sin(2.0 * theta0 - 2.0 * theta1) / _k0
    return [_out_0_0, 0]


def _headings_drift_rows(_q, _eta, _p):
    """headings_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = v*w*np.cos(theta0 - theta1)/d1 - 1/2*v**2*np.sin(2*theta0 - 2*theta1)/d1**2
    return [_out_0_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADINGS_DRIFT_PACK = struct.Struct("2d").pack_into


def headings_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (headings).

    Returns shape (..., 2). Operations after CSE: 15.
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
            return _batched(_headings_drift_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _HEADINGS_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _headings_drift_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _HEADINGS_DRIFT_CONSTANTS[0]
        _HEADINGS_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _HEADINGS_DRIFT_PACK(_out, 0, *_res)
    return _out


def _headings_det_decoupling_single(_q, _eta, _p):
    """headings_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = math.sin(theta0 - theta1)/d1
    return [_out_0_0]


def _headings_det_decoupling_rows(_q, _eta, _p):
    """headings_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = np.sin(theta0 - theta1)/d1
    return [_out_0_0]


def headings_det_decoupling(q, eta, p):
    r"""Det Phi (headings).

    Returns shape (...). Operations after CSE: 3.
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
            return _batched(_headings_det_decoupling_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _headings_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_det_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    return _array(_res[0], _float)


def _headings_det_factors_single(_q, _eta, _p):
    """headings_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = math.sin(theta0 - theta1)
    return [_out_0_0, d1]


def _headings_det_factors_rows(_q, _eta, _p):
    """headings_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _, _, _, _, _, d1, _, _, = _p
    _out_0_0 = np.sin(theta0 - theta1)
    return [_out_0_0, d1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADINGS_DET_FACTORS_PACK = struct.Struct("2d").pack_into


def headings_det_factors(q, eta, p):
    r"""Factors of det Phi (headings), ordered as the manifest's singular_set.

    Returns shape (..., 2). Operations after CSE: 2.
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
            return _batched(_headings_det_factors_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _headings_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    _out = _empty((2,))
    _HEADINGS_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _headings_det_factors_D_q_single(_q, _eta, _p):
    """headings_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    _tmp0 = math.cos(theta0 - theta1)
    _out_0_3 = -_tmp0
    return [0, 0, _tmp0, _out_0_3, 0, 0, 0, 0]


def _headings_det_factors_D_q_rows(_q, _eta, _p):
    """headings_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    _tmp0 = np.cos(theta0 - theta1)
    _out_0_3 = -_tmp0
    return [0, 0, _tmp0, _out_0_3, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADINGS_DET_FACTORS_D_Q_PACK = struct.Struct("8d").pack_into


def headings_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (headings) with respect to q.

    Returns shape (..., 2, 4). Operations after CSE: 3.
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
            return _batched(_headings_det_factors_D_q_rows, (_q, _eta, _p,), (2, 4))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _headings_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2, 4))[0]
    _out = _empty((2, 4))
    _HEADINGS_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _headings_linearizing_torque_constants(_p):
    """The terms of headings_linearizing_torque that read the parameters alone."""
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1.0/d1
    _tmp4 = 1.0/(d1*d1)
    _tmp12 = _tmp4*(J1 + (e1*e1)*m1)
    _tmp11 = _tmp12 - m1
    _tmp15 = d0*m0
    _Phi_1_1 = 1.0
    _k0 = 1 / 2 * _tmp4
    _k1 = 1 / 2 * _tmp12 + m0 + 1 / 2 * m1
    _k2 = -1 / 2 * _tmp11
    _Mr_1_1 = J0 + (d0*d0)*m0
    _k3 = 1 / 4 * _tmp11
    return (_tmp0, _tmp4, _tmp12, _tmp11, _tmp15, _Phi_1_1, _k0, _k1, _k2, _Mr_1_1, _k3,)


#: (p, _headings_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_HEADINGS_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _headings_linearizing_torque_single(_q, _eta, _v, _p):
    """headings_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    _c = _HEADINGS_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _HEADINGS_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _headings_linearizing_torque_constants(_p), None)
    _tmp0, _tmp4, _tmp12, _tmp11, _tmp15, _Phi_1_1, _k0, _k1, _k2, _Mr_1_1, _k3, = _c[1]
    _tmp1 = theta0 - theta1
    _tmp2 = math.cos(_tmp1)
    _tmp5 = (v*v)
    _tmp6 = 2.0*theta0 - 2.0*theta1
    _tmp13 = v*w
    _tmp14 = math.sin(_tmp6)
    _Phi_0_0 = _tmp0*math.sin(_tmp1)
    _drift_0_0 = _tmp0 * _tmp13 * _tmp2 - _k0 * _tmp14 * _tmp5
    _Mr_0_0 = _k1 + _k2 * math.cos(_tmp6)
    _Vr_0_0 = _k3 * (_tmp0 * _tmp5 * (math.cos(3.0 * theta0 - 3.0 * theta1) - _tmp2) + 2.0 * _tmp13 * _tmp14) - _tmp15 * (w * w)
    _Vr_1_0 = _tmp13*_tmp15
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0 * _Phi_1_1
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0)
    _uu_1_0 = _inv * (_Phi_0_0 * _e_1_0)
    _Mu_0_0 = _Mr_0_0*_uu_0_0
    _Mu_1_0 = _Mr_1_1*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _headings_linearizing_torque_rows(_q, _eta, _v, _p):
    """headings_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta0, theta1, = _q
    v, w, = _eta
    m0, J0, d0, m1, J1, d1, e1, _, = _p
    _tmp0 = 1/d1
    _tmp1 = theta0 - theta1
    _tmp2 = np.cos(_tmp1)
    _tmp4 = 1/d1**2
    _tmp5 = v**2
    _tmp6 = 2*theta0 - 2*theta1
    _tmp12 = _tmp4*(J1 + e1**2*m1)
    _tmp11 = _tmp12 - m1
    _tmp13 = v*w
    _tmp14 = np.sin(_tmp6)
    _tmp15 = d0*m0
    _Phi_0_0 = _tmp0*np.sin(_tmp1)
    _Phi_1_1 = 1
    _drift_0_0 = _tmp0 * _tmp13 * _tmp2 - 1 / 2 * _tmp4 * _tmp14 * _tmp5
    _Mr_0_0 = 1 / 2 * _tmp12 + m0 + 1 / 2 * m1 + -1 / 2 * _tmp11 * np.cos(_tmp6)
    _Mr_1_1 = J0 + d0**2*m0
    _Vr_0_0 = 1 / 4 * _tmp11 * (_tmp0 * _tmp5 * (np.cos(3 * theta0 - 3 * theta1) - _tmp2) + 2 * _tmp13 * _tmp14) - _tmp15 * w ** 2
    _Vr_1_0 = _tmp13*_tmp15
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0 * _Phi_1_1
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0)
    _uu_1_0 = _inv * (_Phi_0_0 * _e_1_0)
    _Mu_0_0 = _Mr_0_0*_uu_0_0
    _Mu_1_0 = _Mr_1_1*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADINGS_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def headings_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (headings).

    Returns shape (..., 2). Operations after CSE: 52.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _v = v
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_v) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _v.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _v = _asarray(v, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1):
            return _batched(_headings_linearizing_torque_rows, (_q, _eta, _v, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _HEADINGS_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _headings_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_headings_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _HEADINGS_LINEARIZING_TORQUE_CONSTANTS[0]
        _HEADINGS_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _HEADINGS_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, = _forward_dynamics_single(_x[:4], _x[4:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, ], [_x4 + _h2 * _a4, _x5 + _h2 * _a5, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, ], [_x4 + _h2 * _b4, _x5 + _h2 * _b5, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, ], [_x4 + _h * _c4, _x5 + _h * _c5, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 6), as the C
    backend's: ``tau`` is (2,) (held over the whole horizon) or (nsteps, 2) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 6))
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
