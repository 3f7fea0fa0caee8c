# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:454b3e5b87829c2a4d638ebecf5c1db323d838da7266c2557bdee74c7daf8705
# content:  sha256:a4f46f2cc0ac93cbf5d75d6cb9b1df154ef36c16d7cd95fdf09f3994ad985c6a
r"""Double pendulum (example-robot-data URDF): NumPy kernels.

Source: URDF double_pendulum.urdf (robot '2dof_planar'), imported by derive/urdf.

Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

import numpy as np

MODEL = "double_pendulum"
PARAMS = ("g", )
DEFAULTS = np.array([9.81, ])
COORDINATES = ("joint1", "joint2", )
SPEEDS = ("joint1_dot", "joint2_dot", )
INPUTS = ("tau_joint1", "tau_joint2", )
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
    "mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "mass matrix M(q)", "ops": 17},
    "bias": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 16},
    "input_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "input matrix E(q)", "ops": 0},
    "null_space": {"args": ["q", "p"], "shape": [2, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 0},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 17},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 16},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 20},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [4], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 52},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 52},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 15},
    "gravity": {"args": ["q", "p"], "shape": [2], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 21},
    "reduced_gravity": {"args": ["q", "p"], "shape": [2], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 21},
    "posture_links": {"args": ["q", "p"], "shape": [12], "meaning": "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", "blocks": {"joint1": {"offset": 0, "shape": [2, 3]}, "joint2": {"offset": 6, "shape": [2, 3]}}, "ops": 12},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    _out_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    return (_out_1_1,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, joint2, = _q
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _out_1_1, = _c[1]
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _out_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    return [_out_0_0, _tmp2, _tmp2, _out_1_1]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, joint2, = _q
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _out_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _out_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    return [_out_0_0, _tmp2, _tmp2, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("4d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 2, 2). Operations after CSE: 17.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_mass_matrix_rows, (_q, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_mass_matrix_rows, (_q[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _MASS_MATRIX_CONSTANTS[0]
        _MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _qd
    _tmp0 = 10088000000000.0*math.sin(joint2) - 19371.0*math.cos(joint2)
    _out_0_0 = -16619/50000000000000000000*_tmp0*joint2_dot*(2.0*joint1_dot + joint2_dot)
    _out_1_0 = (16619/50000000000000000000)*_tmp0*(joint1_dot*joint1_dot)
    return [_out_0_0, _out_1_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _qd
    _tmp0 = 10088000000000*np.sin(joint2) - 19371*np.cos(joint2)
    _out_0_0 = -16619/50000000000000000000*_tmp0*joint2_dot*(2*joint1_dot + joint2_dot)
    _out_1_0 = (16619/50000000000000000000)*_tmp0*joint1_dot**2
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("2d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 2). Operations after CSE: 16.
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
            return _batched(_bias_rows, (_q, _qd, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (2,))[0]
    _out = _empty((2,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_0_0 = 1.0
    _out_1_1 = 1.0
    return (_out_0_0, _out_1_1,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_0_0, _out_1_1, = _c[1]
    return [_out_0_0, 0, 0, _out_1_1]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _out_0_0 = 1
    _out_1_1 = 1
    return [_out_0_0, 0, 0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("4d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 2, 2). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _out_0_0 = 1.0
    _out_1_1 = 1.0
    return (_out_0_0, _out_1_1,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _out_0_0, _out_1_1, = _c[1]
    return [_out_0_0, 0, 0, _out_1_1]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _out_0_0 = 1
    _out_1_1 = 1
    return [_out_0_0, 0, 0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("4d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 2, 2). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    _out_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    return (_out_1_1,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, joint2, = _q
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _out_1_1, = _c[1]
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _out_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    return [_out_0_0, _tmp2, _tmp2, _out_1_1]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, joint2, = _q
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _out_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _out_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    return [_out_0_0, _tmp2, _tmp2, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("4d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 2, 2). Operations after CSE: 17.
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


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _tmp0 = 10088000000000.0*math.sin(joint2) - 19371.0*math.cos(joint2)
    _out_0_0 = -16619/50000000000000000000*_tmp0*joint2_dot*(2.0*joint1_dot + joint2_dot)
    _out_1_0 = (16619/50000000000000000000)*_tmp0*(joint1_dot*joint1_dot)
    return [_out_0_0, _out_1_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _tmp0 = 10088000000000*np.sin(joint2) - 19371*np.cos(joint2)
    _out_0_0 = -16619/50000000000000000000*_tmp0*joint2_dot*(2*joint1_dot + joint2_dot)
    _out_1_0 = (16619/50000000000000000000)*_tmp0*joint1_dot**2
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("2d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 2). Operations after CSE: 16.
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
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    _out = _empty((2,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _out_0_0 = (1/1000000000000000000000000000000000)*joint1_dot*(joint1_dot*(6.43853298e+21*_tmp0 + 3.35304944e+30*_tmp1 + 4.3181139543524345e+30) + 2.0*joint2_dot*(3.21926649e+21*_tmp0 + 1.67652472e+30*_tmp1 + 2.278928137536e+30)) + (2278928137536000006236041117779/1000000000000000000000000000000000)*(joint2_dot*joint2_dot)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _out_0_0 = (1/1000000000000000000000000000000000)*joint1_dot*(joint1_dot*(6438532980000000000000*_tmp0 + 3353049440000000000000000000000*_tmp1 + 4318113954352434291830391117779) + 2*joint2_dot*(3219266490000000000000*_tmp0 + 1676524720000000000000000000000*_tmp1 + 2278928137536000006236041117779)) + (2278928137536000006236041117779/1000000000000000000000000000000000)*joint2_dot**2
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
    try:
        _res = _kinetic_energy_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_kinetic_energy_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    return _array(_res[0], _float)


def _forward_dynamics_constants(_p):
    """The terms of forward_dynamics that read the parameters alone."""
    g, = _p
    _k0 = -20956559 / 625000000 * g
    _k1 = 321926649 / 5000000000000000000 * g
    _Mr_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    _k2 = 1071357109 / 25000000000 * g
    _k3 = 580176081 / 1000000000000000 * g
    return (_k0, _k1, _Mr_1_1, _k2, _k3,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    joint1, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _k0, _k1, _Mr_1_1, _k2, _k3, = _c[1]
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000.0*_tmp0 - 19371.0*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = _k0 * math.sin(_tmp4) + _k1 * math.cos(_tmp4)
    _Mr_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _Vr_0_0 = -16619 / 50000000000000000000 * _tmp3 * joint2_dot * (2.0 * joint1_dot + joint2_dot) + _tmp5 - _k2 * math.sin(joint1) + _k3 * math.cos(joint1)
    _Vr_1_0 = (16619/50000000000000000000)*_tmp3*(joint1_dot*joint1_dot) + _tmp5
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _det = _Mr_0_0*_Mr_1_1 - _tmp2*_tmp2
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_Mr_1_1 * _rhs_0_0 - _tmp2 * _rhs_1_0)
    _etad_1_0 = _inv*(_Mr_0_0*_rhs_1_0 - _tmp2*_rhs_0_0)
    return [joint1_dot, joint2_dot, _etad_0_0, _etad_1_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    joint1, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    g, = _p
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000*_tmp0 - 19371*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = -20956559/625000000*g*np.sin(_tmp4) + (321926649/5000000000000000000)*g*np.cos(_tmp4)
    _Mr_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _Mr_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    _Vr_0_0 = -16619/50000000000000000000*_tmp3*joint2_dot*(2*joint1_dot + joint2_dot) + _tmp5 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _Vr_1_0 = (16619/50000000000000000000)*_tmp3*joint1_dot**2 + _tmp5
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _det = _Mr_0_0*_Mr_1_1 - _tmp2*_tmp2
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_Mr_1_1 * _rhs_0_0 - _tmp2 * _rhs_1_0)
    _etad_1_0 = _inv*(_Mr_0_0*_rhs_1_0 - _tmp2*_rhs_0_0)
    return [joint1_dot, joint2_dot, _etad_0_0, _etad_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("4d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 4). Operations after CSE: 52.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    g, = _p
    _k0 = -20956559 / 625000000 * g
    _k1 = 321926649 / 5000000000000000000 * g
    _Mr_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    _k2 = 1071357109 / 25000000000 * g
    _k3 = 580176081 / 1000000000000000 * g
    return (_k0, _k1, _Mr_1_1, _k2, _k3,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    joint1, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _k0, _k1, _Mr_1_1, _k2, _k3, = _c[1]
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000.0*_tmp0 - 19371.0*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = _k0 * math.sin(_tmp4) + _k1 * math.cos(_tmp4)
    _Mr_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _Vr_0_0 = -16619 / 50000000000000000000 * _tmp3 * joint2_dot * (2.0 * joint1_dot + joint2_dot) + _tmp5 - _k2 * math.sin(joint1) + _k3 * math.cos(joint1)
    _Vr_1_0 = (16619/50000000000000000000)*_tmp3*(joint1_dot*joint1_dot) + _tmp5
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp2*_u[1]
    _Mu_1_0 = _tmp2*_u[0] + _Mr_1_1*_u[1]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    joint1, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    g, = _p
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000*_tmp0 - 19371*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = -20956559/625000000*g*np.sin(_tmp4) + (321926649/5000000000000000000)*g*np.cos(_tmp4)
    _Mr_0_0 = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _Mr_1_1 = 2278928137536000006236041117779/500000000000000000000000000000000
    _Vr_0_0 = -16619/50000000000000000000*_tmp3*joint2_dot*(2*joint1_dot + joint2_dot) + _tmp5 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _Vr_1_0 = (16619/50000000000000000000)*_tmp3*joint1_dot**2 + _tmp5
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp2*_u[1]
    _Mu_1_0 = _tmp2*_u[0] + _Mr_1_1*_u[1]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 2). Operations after CSE: 52.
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


def _potential_energy_constants(_p):
    """The terms of potential_energy that read the parameters alone."""
    g, = _p
    _k0 = 1 / 5000000000000000000 * g
    return (_k0,)


#: (p, _potential_energy_constants(p), p's bytes or None) of the latest parameter vector.
_POTENTIAL_ENERGY_CONSTANTS = [(None, (), None)]


def _potential_energy_single(_q, _p):
    """potential_energy for one state: arguments lists of floats, a list of floats returned."""
    joint1, joint2, = _q
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, = _c[1]
    _tmp0 = joint1 + joint2
    _out_0_0 = _k0 * (321926649.0 * math.sin(_tmp0) + 2900880405000.0 * math.sin(joint1) + 1.67652472e+17 * math.cos(_tmp0) + 2.142714218e+17 * math.cos(joint1) + 1.0489675e+17)
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    joint1, joint2, = _q
    g, = _p
    _tmp0 = joint1 + joint2
    _out_0_0 = (1/5000000000000000000)*g*(321926649*np.sin(_tmp0) + 2900880405000*np.sin(joint1) + 167652472000000000*np.cos(_tmp0) + 214271421800000000*np.cos(joint1) + 104896750000000000)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 15.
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
    g, = _p
    _k0 = 20956559 / 625000000 * g
    _k1 = 321926649 / 5000000000000000000 * g
    _k2 = 1071357109 / 25000000000 * g
    _k3 = 580176081 / 1000000000000000 * g
    return (_k0, _k1, _k2, _k3,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    joint1, joint2, = _q
    _c = _GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _GRAVITY_CONSTANTS[0] = (_p[:], _gravity_constants(_p), None)
    _k0, _k1, _k2, _k3, = _c[1]
    _tmp0 = joint1 + joint2
    _tmp1 = _k0 * math.sin(_tmp0) - _k1 * math.cos(_tmp0)
    _out_0_0 = -_tmp1 - _k2 * math.sin(joint1) + _k3 * math.cos(joint1)
    _out_1_0 = -_tmp1
    return [_out_0_0, _out_1_0]


def _gravity_rows(_q, _p):
    """gravity over states: each argument a list of one array (or scalar) per entry."""
    joint1, joint2, = _q
    g, = _p
    _tmp0 = joint1 + joint2
    _tmp1 = (20956559/625000000)*g*np.sin(_tmp0) - 321926649/5000000000000000000*g*np.cos(_tmp0)
    _out_0_0 = -_tmp1 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _out_1_0 = -_tmp1
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_GRAVITY_PACK = struct.Struct("2d").pack_into


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 2). Operations after CSE: 21.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_gravity_rows, (_q, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_gravity_rows, (_q[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _GRAVITY_CONSTANTS[0]
        _GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _GRAVITY_PACK(_out, 0, *_res)
    return _out


def _reduced_gravity_constants(_p):
    """The terms of reduced_gravity that read the parameters alone."""
    g, = _p
    _k0 = 20956559 / 625000000 * g
    _k1 = 321926649 / 5000000000000000000 * g
    _k2 = 1071357109 / 25000000000 * g
    _k3 = 580176081 / 1000000000000000 * g
    return (_k0, _k1, _k2, _k3,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    joint1, joint2, = _q
    _c = _REDUCED_GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_GRAVITY_CONSTANTS[0] = (_p[:], _reduced_gravity_constants(_p), None)
    _k0, _k1, _k2, _k3, = _c[1]
    _tmp0 = joint1 + joint2
    _tmp1 = _k0 * math.sin(_tmp0) - _k1 * math.cos(_tmp0)
    _out_0_0 = -_tmp1 - _k2 * math.sin(joint1) + _k3 * math.cos(joint1)
    _out_1_0 = -_tmp1
    return [_out_0_0, _out_1_0]


def _reduced_gravity_rows(_q, _p):
    """reduced_gravity over states: each argument a list of one array (or scalar) per entry."""
    joint1, joint2, = _q
    g, = _p
    _tmp0 = joint1 + joint2
    _tmp1 = (20956559/625000000)*g*np.sin(_tmp0) - 321926649/5000000000000000000*g*np.cos(_tmp0)
    _out_0_0 = -_tmp1 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _out_1_0 = -_tmp1
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_GRAVITY_PACK = struct.Struct("2d").pack_into


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 2). Operations after CSE: 21.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_gravity_rows, (_q, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_gravity_rows, (_q[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_GRAVITY_CONSTANTS[0]
        _REDUCED_GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _REDUCED_GRAVITY_PACK(_out, 0, *_res)
    return _out


def _posture_links_constants(_p):
    """The terms of posture_links that read the parameters alone."""
    _out_3_0 = 7609/1250000
    _out_5_0 = 7/200
    _out_6_0 = 7609/1250000
    _out_8_0 = 7/200
    _out_9_0 = 36359/1250000
    return (_out_3_0, _out_5_0, _out_6_0, _out_8_0, _out_9_0,)


#: (p, _posture_links_constants(p), p's bytes or None) of the latest parameter vector.
_POSTURE_LINKS_CONSTANTS = [(None, (), None)]


def _posture_links_single(_q, _p):
    """posture_links for one state: arguments lists of floats, a list of floats returned."""
    joint1, _, = _q
    _c = _POSTURE_LINKS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POSTURE_LINKS_CONSTANTS[0] = (_p[:], _posture_links_constants(_p), None)
    _out_3_0, _out_5_0, _out_6_0, _out_8_0, _out_9_0, = _c[1]
    _out_10_0 = -1/10*math.sin(joint1)
    _out_11_0 = (1/10)*math.cos(joint1) + 7/200
    return [0, 0, 0, _out_3_0, 0, _out_5_0, _out_6_0, 0, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


def _posture_links_rows(_q, _p):
    """posture_links over states: each argument a list of one array (or scalar) per entry."""
    joint1, _, = _q
    _out_3_0 = 7609/1250000
    _out_5_0 = 7/200
    _out_6_0 = 7609/1250000
    _out_8_0 = 7/200
    _out_9_0 = 36359/1250000
    _out_10_0 = -1/10*np.sin(joint1)
    _out_11_0 = (1/10)*np.cos(joint1) + 7/200
    return [0, 0, 0, _out_3_0, 0, _out_5_0, _out_6_0, 0, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_POSTURE_LINKS_PACK = struct.Struct("12d").pack_into


def posture_links(q, p):
    r"""Posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks).

    Returns shape (..., 12). Operations after CSE: 12.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_posture_links_rows, (_q, _p,), (12,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _POSTURE_LINKS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _posture_links_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_posture_links_rows, (_q[None, :], _p[None, :], ), (12,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _POSTURE_LINKS_CONSTANTS[0]
        _POSTURE_LINKS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((12,))
    _POSTURE_LINKS_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, = _forward_dynamics_single(_x[:2], _x[2:], _tau, _p)
    _b0, _b1, _b2, _b3, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, ], [_x2 + _h2 * _a2, _x3 + _h2 * _a3, ], _tau, _p)
    _c0, _c1, _c2, _c3, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, ], [_x2 + _h2 * _b2, _x3 + _h2 * _b3, ], _tau, _p)
    _d0, _d1, _d2, _d3, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, ], [_x2 + _h * _c2, _x3 + _h * _c3, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 4), as the C
    backend's: ``tau`` is (2,) (held over the whole horizon) or (nsteps, 2) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 4))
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
