# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f5734392a366b7e05d33175087123fce42452d00b9baf3b07919cf4d8910c573
# content:  sha256:1c068a067d16a214d9d06189038fabed4f824cbe753230358f620b0ee8aee05e
r"""Differential-drive mobile manipulator (DDMM), paper 001: NumPy kernels.

Source: paper 001 (planning and model-based control of mobile manipulators), eq. (1)-(27).
Wheels ordered [left, right]; $b$ is the full wheel track, $\dot\phi = (r/b)(\dot\theta_r - \dot\theta_l)$ (paper 001 eq. 3). Geometry (Fig. 1): $l_1 = 0.30$, $l_{c1} = 0.15$, $l_2 = 0.35$, $l_{c2} = 0.12\,\mathrm{m}$; the platform's centre of mass is the axle centre $G$ (eq. 17), $d_0 = 0$ by default.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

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
    "mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "mass matrix M(q)", "ops": 54},
    "bias": {"args": ["q", "qd", "p"], "shape": [5], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 56},
    "input_matrix": {"args": ["q", "p"], "shape": [5, 4], "meaning": "input matrix E(q)", "ops": 8},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 5], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [5, 4], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 14},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "reduced mass matrix S^T M S", "ops": 87},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 110},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 103},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [9], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 201},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [4], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 180},
    "observables": {"args": ["q", "eta", "p"], "shape": [20], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "wheel_base", "axle_x", "axle_y", "platform_com_x", "platform_com_y", "shoulder_x", "shoulder_y", "elbow_x", "elbow_y", "tip_x", "tip_y", "forward_speed", "yaw_rate", "wheel_radius", "half_track", "wheel_left_x", "wheel_left_y", "wheel_right_x", "wheel_right_y"], "blocks": {"axle": {"offset": 2, "shape": [2]}, "elbow": {"offset": 8, "shape": [2]}, "forward_speed": {"offset": 12, "shape": []}, "half_track": {"offset": 15, "shape": []}, "heading": {"offset": 0, "shape": []}, "platform_com": {"offset": 4, "shape": [2]}, "shoulder": {"offset": 6, "shape": [2]}, "tip": {"offset": 10, "shape": [2]}, "wheel_base": {"offset": 1, "shape": []}, "wheel_left": {"offset": 16, "shape": [2]}, "wheel_radius": {"offset": 14, "shape": []}, "wheel_right": {"offset": 18, "shape": [2]}, "yaw_rate": {"offset": 13, "shape": []}}, "ops": 44},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map $[\\dot x_F, \\dot y_F]$ from the wheel rates: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"], "ops": 16},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)", "ops": 13},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)", "ops": 24},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)", "ops": 3},
    "platform_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (platform), ordered as the manifest\u0027s singular_set", "ops": 0},
    "platform_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 5], "meaning": "Jacobian of the det Phi factors (platform) with respect to q", "ops": 0},
    "task_output": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"], "ops": 40},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [4, 4], "meaning": "decoupling matrix Phi (task)", "ops": 39},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 54},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)", "ops": 7},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set", "ops": 1},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [6, 5], "meaning": "Jacobian of the det Phi factors (task) with respect to q", "ops": 1},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [4], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)", "ops": 244},
    "task_operational_mass": {"args": ["q", "p"], "shape": [4, 4], "meaning": "Mbar = J^-T M\u0027 J^-1 (task, eq. 24)", "ops": 123},
    "task_operational_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "Vbar = J^-T V\u0027 - Mbar J\u0027 eta (task, eq. 24)", "ops": 247},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, _, d0, = _p
    _tmp0 = m0 + m1 + m2
    _tmp1 = d0 - l
    _tmp19 = l1*m2
    _tmp7 = _tmp19 + lc1*m1
    _tmp20 = lc2*m2
    _tmp22 = _tmp1*m0
    _k0 = -_tmp22
    _tmp16 = J2 + (lc2*lc2)*m2
    _k1 = J1 + _tmp16 + lc1 * lc1 * m1
    _k2 = J0 + m0 * (d0 * (d0 - 2.0 * l) + l * l)
    return (_tmp0, _tmp1, _tmp19, _tmp7, _tmp20, _tmp22, _k0, _tmp16, _k1, _k2,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, _, _, lc2, _, _, _, _, = _p
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _tmp0, _tmp1, _tmp19, _tmp7, _tmp20, _tmp22, _k0, _tmp16, _k1, _k2, = _c[1]
    _tmp2 = phi + th1
    _tmp3 = _tmp2 + th2
    _tmp21 = _tmp20*math.sin(_tmp3)
    _tmp8 = _tmp21 + _tmp7*math.sin(_tmp2)
    _tmp9 = _k0 * math.sin(phi) - _tmp8
    _tmp23 = _tmp20*math.cos(_tmp3)
    _tmp13 = _tmp23 + _tmp7*math.cos(_tmp2)
    _tmp14 = _tmp13 + _tmp22*math.cos(phi)
    _tmp24 = lc2*math.cos(th2)
    _tmp17 = _k1 + _tmp19 * (2.0 * _tmp24 + l1)
    _tmp18 = _tmp16 + _tmp19*_tmp24
    _out_0_3 = -_tmp8
    _out_0_4 = -_tmp21
    _out_2_2 = _k2 + _tmp17
    _out_3_0 = -_tmp8
    _out_4_0 = -_tmp21
    return [_tmp0, 0, _tmp9, _out_0_3, _out_0_4, 0, _tmp0, _tmp14, _tmp13, _tmp23, _tmp9, _tmp14, _out_2_2, _tmp17, _tmp18, _out_3_0, _tmp13, _tmp17, _tmp17, _tmp18, _out_4_0, _tmp23, _tmp18, _tmp18, _tmp16]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, _, d0, = _p
    _tmp0 = m0 + m1 + m2
    _tmp1 = d0 - l
    _tmp2 = phi + th1
    _tmp3 = _tmp2 + th2
    _tmp19 = l1*m2
    _tmp7 = _tmp19 + lc1*m1
    _tmp20 = lc2*m2
    _tmp21 = _tmp20*np.sin(_tmp3)
    _tmp8 = _tmp21 + _tmp7*np.sin(_tmp2)
    _tmp22 = _tmp1*m0
    _tmp9 = -_tmp22*np.sin(phi) - _tmp8
    _tmp23 = _tmp20*np.cos(_tmp3)
    _tmp13 = _tmp23 + _tmp7*np.cos(_tmp2)
    _tmp14 = _tmp13 + _tmp22*np.cos(phi)
    _tmp16 = J2 + lc2**2*m2
    _tmp24 = lc2*np.cos(th2)
    _tmp17 = J1 + _tmp16 + lc1 ** 2 * m1 + _tmp19 * (2 * _tmp24 + l1)
    _tmp18 = _tmp16 + _tmp19*_tmp24
    _out_0_3 = -_tmp8
    _out_0_4 = -_tmp21
    _out_2_2 = J0 + m0 * (d0 * (d0 - 2 * l) + l ** 2) + _tmp17
    _out_3_0 = -_tmp8
    _out_4_0 = -_tmp21
    return [_tmp0, 0, _tmp9, _out_0_3, _out_0_4, 0, _tmp0, _tmp14, _tmp13, _tmp23, _tmp9, _tmp14, _out_2_2, _tmp17, _tmp18, _out_3_0, _tmp13, _tmp17, _tmp17, _tmp18, _out_4_0, _tmp23, _tmp18, _tmp18, _tmp16]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("25d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 5, 5). Operations after CSE: 54.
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, _, d0, = _p
    _tmp20 = l1*m2
    _tmp10 = _tmp20 + lc1*m1
    _tmp21 = lc2*m2
    _tmp14 = l - d0
    _k0 = _tmp20 * lc2
    _k1 = _tmp14 * m0
    return (_tmp20, _tmp10, _tmp21, _tmp14, _k0, _k1,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    _, _, phi_dot, th1_dot, th2_dot, = _qd
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _tmp20, _tmp10, _tmp21, _tmp14, _k0, _k1, = _c[1]
    _tmp0 = (th2_dot*th2_dot)
    _tmp1 = phi + th1
    _tmp2 = _tmp1 + th2
    _tmp8 = (th1_dot*th1_dot)
    _tmp22 = _tmp21*math.cos(_tmp2)
    _tmp11 = _tmp10*math.cos(_tmp1) + _tmp22
    _tmp13 = (phi_dot*phi_dot)
    _tmp23 = _tmp21*math.sin(_tmp2)
    _tmp17 = _tmp10*math.sin(_tmp1) + _tmp23
    _tmp24 = 2.0*phi_dot
    _tmp25 = _k0 * math.sin(th2)
    _tmp19 = -_tmp25*th2_dot*(_tmp24 + 2.0*th1_dot + th2_dot)
    _tmp26 = _tmp24*th1_dot + _tmp8
    _tmp27 = _tmp0 + 2.0*th2_dot*(phi_dot + th1_dot)
    _out_0_0 = _tmp13 * (_k1 * math.cos(phi) - _tmp11) - _tmp11 * _tmp26 - _tmp22 * _tmp27
    _out_1_0 = _tmp13 * (_k1 * math.sin(phi) - _tmp17) - _tmp17 * _tmp26 - _tmp23 * _tmp27
    _out_4_0 = _tmp25*(_tmp13 + _tmp26)
    return [_out_0_0, _out_1_0, _tmp19, _tmp19, _out_4_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    _, _, phi_dot, th1_dot, th2_dot, = _qd
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, _, d0, = _p
    _tmp0 = th2_dot**2
    _tmp1 = phi + th1
    _tmp2 = _tmp1 + th2
    _tmp8 = th1_dot**2
    _tmp20 = l1*m2
    _tmp10 = _tmp20 + lc1*m1
    _tmp21 = lc2*m2
    _tmp22 = _tmp21*np.cos(_tmp2)
    _tmp11 = _tmp10*np.cos(_tmp1) + _tmp22
    _tmp13 = phi_dot**2
    _tmp14 = l - d0
    _tmp23 = _tmp21*np.sin(_tmp2)
    _tmp17 = _tmp10*np.sin(_tmp1) + _tmp23
    _tmp24 = 2*phi_dot
    _tmp25 = _tmp20*lc2*np.sin(th2)
    _tmp19 = -_tmp25*th2_dot*(_tmp24 + 2*th1_dot + th2_dot)
    _tmp26 = _tmp24*th1_dot + _tmp8
    _tmp27 = _tmp0 + 2*th2_dot*(phi_dot + th1_dot)
    _out_0_0 = _tmp13 * (_tmp14 * m0 * np.cos(phi) - _tmp11) - _tmp11 * _tmp26 - _tmp22 * _tmp27
    _out_1_0 = _tmp13*(_tmp14*m0*np.sin(phi) - _tmp17) - _tmp17*_tmp26 - _tmp23*_tmp27
    _out_4_0 = _tmp25*(_tmp13 + _tmp26)
    return [_out_0_0, _out_1_0, _tmp19, _tmp19, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("5d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 5). Operations after CSE: 56.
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
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1.0/r
    _tmp3 = (1/2)*_tmp0*b
    _out_2_0 = -_tmp3
    _out_3_2 = 1.0
    _out_4_3 = 1.0
    return (_tmp0, _tmp3, _out_2_0, _out_3_2, _out_4_3,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _tmp0, _tmp3, _out_2_0, _out_3_2, _out_4_3, = _c[1]
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    return [_tmp1, _tmp1, 0, 0, _tmp2, _tmp2, 0, 0, _out_2_0, _tmp3, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    _out_2_0 = -_tmp3
    _out_3_2 = 1
    _out_4_3 = 1
    return [_tmp1, _tmp1, 0, 0, _tmp2, _tmp2, 0, 0, _out_2_0, _tmp3, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("20d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 5, 4). Operations after CSE: 8.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (5, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (5, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 4))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = math.sin(phi)
    _out_0_1 = -math.cos(phi)
    return [_out_0_0, _out_0_1, l, 0, 0]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = np.sin(phi)
    _out_0_1 = -np.cos(phi)
    return [_out_0_0, _out_0_1, l, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_MATRIX_PACK = struct.Struct("5d").pack_into


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 1, 5). Operations after CSE: 3.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_matrix_rows, (_q, _p,), (1, 5))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _constraint_matrix_single(_q.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (1, 5))[0]
    _out = _empty((1, 5))
    _CONSTRAINT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = l*phi_dot + x_F_dot*math.sin(phi) - y_F_dot*math.cos(phi)
    return [_out_0_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = l*phi_dot + x_F_dot*np.sin(phi) - y_F_dot*np.cos(phi)
    return [_out_0_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_RESIDUAL_PACK = struct.Struct("1d").pack_into


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 1). Operations after CSE: 7.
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
            return _batched(_constraint_residual_rows, (_q, _qd, _p,), (1,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_residual_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (1,))[0]
    _out = _empty((1,))
    _CONSTRAINT_RESIDUAL_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _out_2_0 = -_tmp4
    _out_3_2 = 1.0
    _out_4_3 = 1.0
    return (_tmp1, _tmp4, _tmp5, _out_2_0, _out_3_2, _out_4_3,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _out_2_0, _out_3_2, _out_4_3, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    _out_0_0 = _tmp2 + _tmp6
    _out_0_1 = _tmp2 - _tmp6
    _out_1_0 = _tmp7 - _tmp8
    _out_1_1 = _tmp7 + _tmp8
    return [_out_0_0, _out_0_1, 0, 0, _out_1_0, _out_1_1, 0, 0, _out_2_0, _tmp4, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    _out_0_0 = _tmp2 + _tmp6
    _out_0_1 = _tmp2 - _tmp6
    _out_1_0 = _tmp7 - _tmp8
    _out_1_1 = _tmp7 + _tmp8
    _out_2_0 = -_tmp4
    _out_3_2 = 1
    _out_4_3 = 1
    return [_out_0_0, _out_0_1, 0, 0, _out_1_0, _out_1_1, 0, 0, _out_2_0, _tmp4, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("20d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 5, 4). Operations after CSE: 14.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (5, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (5, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 4))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = l1*m2
    _tmp1 = _tmp0 + lc1*m1
    _tmp3 = (r*r)
    _tmp4 = 1.0/b
    _tmp5 = _tmp3*_tmp4
    _tmp8 = lc2*m2
    _tmp11 = 1.0/(b*b)
    _tmp12 = _tmp11*(l*l)
    _tmp13 = (lc1*lc1)*m1
    _tmp14 = (l1*l1)*m2
    _tmp15 = (lc2*lc2)*m2
    _tmp43 = J2 + _tmp15
    _tmp44 = J1 + _tmp13 + _tmp14
    _tmp49 = _tmp43 + _tmp44
    _tmp16 = _tmp11*(J0 + _tmp49 + (d0*d0)*m0) + _tmp12*(m1 + m2)
    _tmp18 = _tmp11*_tmp3
    _tmp19 = 2.0*_tmp18*l
    _k0 = _tmp0 * lc2
    _tmp45 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _k1 = _tmp3 * (_tmp16 + _tmp45)
    _k2 = _tmp3 * (_tmp45 - _tmp16)
    _tmp26 = (1/2)*r
    _tmp29 = _tmp4*r
    _tmp30 = _tmp29*l
    return (_tmp0, _tmp1, _tmp3, _tmp4, _tmp5, _tmp8, _tmp11, _tmp12, _tmp13, _tmp14, _tmp15, _tmp43, _tmp44, _tmp49, _tmp16, _tmp18, _tmp19, _k0, _tmp45, _k1, _k2, _tmp26, _tmp29, _tmp30,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp0, _tmp1, _tmp3, _tmp4, _tmp5, _tmp8, _tmp11, _tmp12, _tmp13, _tmp14, _tmp15, _tmp43, _tmp44, _tmp49, _tmp16, _tmp18, _tmp19, _k0, _tmp45, _k1, _k2, _tmp26, _tmp29, _tmp30, = _c[1]
    _tmp2 = _tmp1*math.sin(th1)
    _tmp6 = _tmp2*_tmp5
    _tmp7 = th1 + th2
    _tmp9 = _tmp8*math.sin(_tmp7)
    _tmp10 = _tmp5*_tmp9
    _tmp17 = _tmp1*math.cos(th1)
    _tmp20 = _tmp8*math.cos(_tmp7)
    _tmp21 = _k0 * math.cos(th2)
    _tmp22 = 2.0*_tmp21
    _tmp23 = _tmp18*_tmp22 + _tmp19*(_tmp17 + _tmp20)
    _tmp24 = _tmp23 + _k1
    _tmp25 = _k2 - _tmp23
    _tmp27 = _tmp2*_tmp26
    _tmp28 = _tmp26*_tmp9
    _tmp31 = _tmp20*_tmp30
    _tmp32 = _tmp28 + _tmp31
    _tmp46 = _tmp22 + _tmp49
    _tmp35 = _tmp17*_tmp30 + _tmp29*_tmp46
    _tmp36 = -_tmp27 - _tmp32 - _tmp35
    _tmp47 = _tmp21 + _tmp43
    _tmp37 = _tmp29*_tmp47
    _tmp38 = -_tmp32 - _tmp37
    _tmp39 = _tmp31 - _tmp28
    _tmp40 = _tmp35 - _tmp27 + _tmp39
    _tmp41 = _tmp37 + _tmp39
    _tmp48 = _tmp10 + _tmp6
    _out_0_0 = _tmp24 + _tmp48
    _out_1_1 = _tmp24 - _tmp48
    return [_out_0_0, _tmp25, _tmp36, _tmp38, _tmp25, _out_1_1, _tmp40, _tmp41, _tmp36, _tmp40, _tmp46, _tmp47, _tmp38, _tmp41, _tmp47, _tmp43]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = l1*m2
    _tmp1 = _tmp0 + lc1*m1
    _tmp2 = _tmp1*np.sin(th1)
    _tmp3 = r**2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp2*_tmp5
    _tmp7 = th1 + th2
    _tmp8 = lc2*m2
    _tmp9 = _tmp8*np.sin(_tmp7)
    _tmp10 = _tmp5*_tmp9
    _tmp11 = 1/b**2
    _tmp12 = _tmp11*l**2
    _tmp13 = lc1**2*m1
    _tmp14 = l1**2*m2
    _tmp15 = lc2**2*m2
    _tmp43 = J2 + _tmp15
    _tmp44 = J1 + _tmp13 + _tmp14
    _tmp49 = _tmp43 + _tmp44
    _tmp16 = _tmp11*(J0 + _tmp49 + d0**2*m0) + _tmp12*(m1 + m2)
    _tmp17 = _tmp1*np.cos(th1)
    _tmp18 = _tmp11*_tmp3
    _tmp19 = 2*_tmp18*l
    _tmp20 = _tmp8*np.cos(_tmp7)
    _tmp21 = _tmp0*lc2*np.cos(th2)
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp18*_tmp22 + _tmp19*(_tmp17 + _tmp20)
    _tmp45 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp24 = _tmp23 + _tmp3*(_tmp16 + _tmp45)
    _tmp25 = _tmp3 * (_tmp45 - _tmp16) - _tmp23
    _tmp26 = (1/2)*r
    _tmp27 = _tmp2*_tmp26
    _tmp28 = _tmp26*_tmp9
    _tmp29 = _tmp4*r
    _tmp30 = _tmp29*l
    _tmp31 = _tmp20*_tmp30
    _tmp32 = _tmp28 + _tmp31
    _tmp46 = _tmp22 + _tmp49
    _tmp35 = _tmp17*_tmp30 + _tmp29*_tmp46
    _tmp36 = -_tmp27 - _tmp32 - _tmp35
    _tmp47 = _tmp21 + _tmp43
    _tmp37 = _tmp29*_tmp47
    _tmp38 = -_tmp32 - _tmp37
    _tmp39 = _tmp31 - _tmp28
    _tmp40 = _tmp35 - _tmp27 + _tmp39
    _tmp41 = _tmp37 + _tmp39
    _tmp48 = _tmp10 + _tmp6
    _out_0_0 = _tmp24 + _tmp48
    _out_1_1 = _tmp24 - _tmp48
    return [_out_0_0, _tmp25, _tmp36, _tmp38, _tmp25, _out_1_1, _tmp40, _tmp41, _tmp36, _tmp40, _tmp46, _tmp47, _tmp38, _tmp41, _tmp47, _tmp43]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("16d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 4, 4). Operations after CSE: 87.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp4 = 1.0/b
    _tmp45 = 2.0*_tmp4
    _tmp19 = (r*r)
    _tmp20 = 1.0/(b*b)
    _tmp23 = l1*m2 + lc1*m1
    _tmp46 = lc2*m2
    _k0 = d0 * m0 + l * (m1 + m2)
    _tmp50 = _tmp19*_tmp20
    _k1 = _tmp4 * r
    _tmp55 = _tmp4*r
    _tmp57 = (1/2)*_tmp46
    _k2 = 2.0 * _tmp50
    _tmp62 = 4.0*r
    _k3 = 1 / 2 * _tmp4
    return (_tmp4, _tmp45, _tmp19, _tmp20, _tmp23, _tmp46, _k0, _tmp50, _k1, _tmp55, _tmp57, _k2, _tmp62, _k3,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, _, _, _, l, _, r, _, = _p
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp4, _tmp45, _tmp19, _tmp20, _tmp23, _tmp46, _k0, _tmp50, _k1, _tmp55, _tmp57, _k2, _tmp62, _k3, = _c[1]
    _tmp0 = th1 + th2
    _tmp1 = math.cos(_tmp0)
    _tmp2 = math.sin(_tmp0)
    _tmp6 = math.sin(th2)
    _tmp43 = _tmp6*l1
    _tmp44 = _tmp2*l + _tmp43
    _tmp9 = _tmp44*_tmp45
    _tmp10 = _tmp9 - _tmp1
    _tmp14 = (th2_dot*th2_dot)
    _tmp24 = _tmp1*_tmp46 + _tmp23*math.cos(th1)
    _tmp25 = _k0 + _tmp24
    _tmp29 = (theta_r_dot*theta_r_dot)
    _tmp31 = math.sin(th1)
    _tmp47 = l*(_tmp2*_tmp46 + _tmp23*_tmp31)
    _tmp48 = _tmp45*_tmp47
    _tmp32 = _tmp24 - _tmp48
    _tmp34 = (th1_dot*th1_dot)
    _tmp38 = _tmp1 + _tmp9
    _tmp40 = (theta_l_dot*theta_l_dot)
    _tmp42 = _tmp24 + _tmp48
    _tmp60 = theta_l_dot*theta_r_dot
    _tmp51 = _tmp25*_tmp50
    _tmp52 = theta_l_dot - theta_r_dot
    _tmp53 = -1 / 2 * _tmp34 + _k1 * _tmp52 * th1_dot
    _tmp56 = 2.0*th2_dot
    _tmp58 = _tmp43*_tmp46
    _tmp59 = _k2 * _tmp60
    _tmp61 = _tmp52*_tmp55 - th1_dot
    _out_0_0 = r * (_tmp10 * _tmp57 * (_tmp14 - _tmp56 * _tmp61) + _tmp32 * _tmp53 + _tmp51 * (_tmp60 - _tmp29))
    _out_1_0 = r * (_tmp38 * _tmp57 * (2.0 * _tmp61 * th2_dot - _tmp14) + _tmp42 * _tmp53 + _tmp51 * (_tmp60 - _tmp40))
    _out_2_0 = _k3 * (_tmp19 * (_tmp29 * _tmp42 - _tmp32 * _tmp40) + _tmp52 * _tmp58 * _tmp62 * th2_dot) - _tmp47 * _tmp59 - _tmp58 * (_tmp14 + _tmp56 * th1_dot)
    _out_3_0 = _tmp46 * (_tmp34 * _tmp43 + _k3 * (_tmp19 * (_tmp10 * _tmp40 + _tmp29 * _tmp38) - _tmp43 * _tmp52 * _tmp62 * th1_dot) - _tmp44 * _tmp59)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = th1 + th2
    _tmp1 = np.cos(_tmp0)
    _tmp2 = np.sin(_tmp0)
    _tmp4 = 1/b
    _tmp6 = np.sin(th2)
    _tmp43 = _tmp6*l1
    _tmp44 = _tmp2*l + _tmp43
    _tmp45 = 2*_tmp4
    _tmp9 = _tmp44*_tmp45
    _tmp10 = _tmp9 - _tmp1
    _tmp14 = th2_dot**2
    _tmp19 = r**2
    _tmp20 = 1/b**2
    _tmp23 = l1*m2 + lc1*m1
    _tmp46 = lc2*m2
    _tmp24 = _tmp1*_tmp46 + _tmp23*np.cos(th1)
    _tmp25 = d0 * m0 + l * (m1 + m2) + _tmp24
    _tmp29 = theta_r_dot**2
    _tmp31 = np.sin(th1)
    _tmp47 = l*(_tmp2*_tmp46 + _tmp23*_tmp31)
    _tmp48 = _tmp45*_tmp47
    _tmp32 = _tmp24 - _tmp48
    _tmp34 = th1_dot**2
    _tmp38 = _tmp1 + _tmp9
    _tmp40 = theta_l_dot**2
    _tmp42 = _tmp24 + _tmp48
    _tmp60 = theta_l_dot*theta_r_dot
    _tmp50 = _tmp19*_tmp20
    _tmp51 = _tmp25*_tmp50
    _tmp52 = theta_l_dot - theta_r_dot
    _tmp53 = -1 / 2 * _tmp34 + _tmp4 * r * _tmp52 * th1_dot
    _tmp55 = _tmp4*r
    _tmp56 = 2*th2_dot
    _tmp57 = (1/2)*_tmp46
    _tmp58 = _tmp43*_tmp46
    _tmp59 = 2*_tmp50*_tmp60
    _tmp61 = _tmp52*_tmp55 - th1_dot
    _tmp62 = 4*r
    _out_0_0 = r * (_tmp10 * _tmp57 * (_tmp14 - _tmp56 * _tmp61) + _tmp32 * _tmp53 + _tmp51 * (_tmp60 - _tmp29))
    _out_1_0 = r * (_tmp38 * _tmp57 * (2 * _tmp61 * th2_dot - _tmp14) + _tmp42 * _tmp53 + _tmp51 * (_tmp60 - _tmp40))
    _out_2_0 = (1/2)*_tmp4*(_tmp19*(_tmp29*_tmp42 - _tmp32*_tmp40) + _tmp52*_tmp58*_tmp62*th2_dot) - _tmp47*_tmp59 - _tmp58*(_tmp14 + _tmp56*th1_dot)
    _out_3_0 = _tmp46*(_tmp34*_tmp43 + (1/2)*_tmp4*(_tmp19*(_tmp10*_tmp40 + _tmp29*_tmp38) - _tmp43*_tmp52*_tmp62*th1_dot) - _tmp44*_tmp59)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("4d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 4). Operations after CSE: 110.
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
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_BIAS_CONSTANTS[0]
        _REDUCED_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp35 = J2 + (lc2*lc2)*m2
    _tmp36 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp43 = _tmp35 + _tmp36
    _tmp7 = 1.0/b
    _tmp44 = l1*m2
    _k0 = _tmp44 * lc2
    _tmp48 = 2.0*_tmp7
    _k1 = _tmp48 * l
    _tmp50 = lc2*m2
    _tmp20 = _tmp44 + lc1*m1
    _tmp25 = (r*r)
    _tmp26 = 1.0/(b*b)
    _tmp38 = m1 + m2
    _k2 = 4.0 * _tmp26
    _k3 = J0 + d0 * d0 * m0
    _k4 = _tmp38 * l
    _k5 = 2.0 * _tmp50
    _tmp39 = _tmp38 + m0
    _k6 = 4.0 * _tmp7
    _k7 = 1 / 8 * _tmp25
    return (_tmp35, _tmp36, _tmp43, _tmp7, _tmp44, _k0, _tmp48, _k1, _tmp50, _tmp20, _tmp25, _tmp26, _tmp38, _k2, _k3, _k4, _k5, _tmp39, _k6, _k7,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, l, _, r, _, = _p
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _tmp35, _tmp36, _tmp43, _tmp7, _tmp44, _k0, _tmp48, _k1, _tmp50, _tmp20, _tmp25, _tmp26, _tmp38, _k2, _k3, _k4, _k5, _tmp39, _k6, _k7, = _c[1]
    _tmp45 = _k0 * math.cos(th2)
    _tmp37 = _tmp35 + _tmp45
    _tmp10 = th1 + th2
    _tmp46 = math.sin(_tmp10)
    _tmp47 = math.cos(_tmp10)
    _tmp49 = _k1 * _tmp47
    _tmp15 = _tmp50*(_tmp46 + _tmp49)
    _tmp18 = _tmp50 * (_tmp49 - _tmp46)
    _tmp51 = _tmp20*math.cos(th1)
    _tmp52 = 2.0*_tmp45
    _tmp56 = _tmp43 + _tmp52
    _tmp24 = _tmp48*(_tmp51*l + _tmp56)
    _tmp30 = _k2 * (_k3 + _tmp56 + l * (_k4 + _k5 * _tmp47 + 2.0 * _tmp51))
    _tmp33 = _tmp30 + _tmp39
    _tmp54 = _tmp20*math.sin(th1)
    _tmp42 = _k6 * (_tmp46 * _tmp50 + _tmp54)
    _tmp55 = _tmp37*_tmp48
    _out_0_0 = _k7 * (theta_l_dot * (theta_l_dot * (_tmp33 + _tmp42) + 2.0 * theta_r_dot * (_tmp39 - _tmp30)) + theta_r_dot * theta_r_dot * (_tmp33 - _tmp42)) + 1 / 2 * th1_dot * (2.0 * _tmp37 * th2_dot + _tmp56 * th1_dot + r * (theta_r_dot * (_tmp18 + _tmp24 - _tmp54) - theta_l_dot * (_tmp15 + _tmp24 + _tmp54))) + 1 / 2 * th2_dot * (_tmp35 * th2_dot + r * (theta_r_dot * (_tmp18 + _tmp55) - theta_l_dot * (_tmp15 + _tmp55)))
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp35 = J2 + lc2**2*m2
    _tmp36 = J1 + l1**2*m2 + lc1**2*m1
    _tmp43 = _tmp35 + _tmp36
    _tmp7 = 1/b
    _tmp44 = l1*m2
    _tmp45 = _tmp44*lc2*np.cos(th2)
    _tmp37 = _tmp35 + _tmp45
    _tmp10 = th1 + th2
    _tmp46 = np.sin(_tmp10)
    _tmp47 = np.cos(_tmp10)
    _tmp48 = 2*_tmp7
    _tmp49 = _tmp48 * l * _tmp47
    _tmp50 = lc2*m2
    _tmp15 = _tmp50*(_tmp46 + _tmp49)
    _tmp18 = _tmp50 * (_tmp49 - _tmp46)
    _tmp20 = _tmp44 + lc1*m1
    _tmp51 = _tmp20*np.cos(th1)
    _tmp52 = 2*_tmp45
    _tmp56 = _tmp43 + _tmp52
    _tmp24 = _tmp48*(_tmp51*l + _tmp56)
    _tmp25 = r**2
    _tmp26 = 1/b**2
    _tmp38 = m1 + m2
    _tmp30 = 4 * _tmp26 * (J0 + d0 ** 2 * m0 + _tmp56 + l * (_tmp38 * l + 2 * _tmp50 * _tmp47 + 2 * _tmp51))
    _tmp39 = _tmp38 + m0
    _tmp33 = _tmp30 + _tmp39
    _tmp54 = _tmp20*np.sin(th1)
    _tmp42 = 4*_tmp7*(_tmp46*_tmp50 + _tmp54)
    _tmp55 = _tmp37*_tmp48
    _out_0_0 = 1 / 8 * _tmp25 * (theta_l_dot * (theta_l_dot * (_tmp33 + _tmp42) + 2 * theta_r_dot * (_tmp39 - _tmp30)) + theta_r_dot ** 2 * (_tmp33 - _tmp42)) + 1 / 2 * th1_dot * (2 * _tmp37 * th2_dot + _tmp56 * th1_dot + r * (theta_r_dot * (_tmp18 + _tmp24 - _tmp54) - theta_l_dot * (_tmp15 + _tmp24 + _tmp54))) + 1 / 2 * th2_dot * (_tmp35 * th2_dot + r * (theta_r_dot * (_tmp18 + _tmp55) - theta_l_dot * (_tmp15 + _tmp55)))
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 103.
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp4 = 1.0/b
    _tmp84 = l1*m2
    _tmp13 = _tmp84 + lc1*m1
    _tmp15 = (r*r)
    _tmp23 = 1.0/(b*b)
    _tmp85 = (l*l)
    _tmp86 = (lc1*lc1)
    _tmp87 = (l1*l1)
    _tmp88 = (lc2*lc2)
    _tmp28 = _tmp23*(J0 + J1 + J2 + (d0*d0)*m0 + m1*(_tmp85 + _tmp86) + m2*(_tmp85 + _tmp87 + _tmp88))
    _tmp89 = _tmp84*lc2
    _tmp92 = lc2*m2
    _tmp94 = _tmp15*_tmp23
    _tmp95 = 2.0*_tmp94
    _tmp96 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _k0 = _tmp15 * (_tmp28 + _tmp96)
    _k1 = _tmp15 * (_tmp96 - _tmp28)
    _tmp97 = 2.0*_tmp4
    _tmp98 = _tmp97*l
    _tmp99 = (1/2)*r
    _tmp100 = _tmp92*_tmp99
    _tmp47 = J2 + _tmp88*m2
    _tmp48 = J1 + _tmp47 + _tmp86*m1 + _tmp87*m2
    _tmp102 = _tmp4*r
    _k2 = 2.0 * _tmp4 * l
    _k3 = d0 * m0 + l * (m1 + m2)
    _tmp127 = 4.0*r
    _k4 = -_tmp102
    _k5 = -2.0 * _tmp23 * l
    _k6 = 1 / 2 * _tmp4
    return (_tmp4, _tmp84, _tmp13, _tmp15, _tmp23, _tmp85, _tmp86, _tmp87, _tmp88, _tmp28, _tmp89, _tmp92, _tmp94, _tmp95, _tmp96, _k0, _k1, _tmp97, _tmp98, _tmp99, _tmp100, _tmp47, _tmp48, _tmp102, _k2, _k3, _tmp127, _k4, _k5, _k6,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, _, _, _, l, _, r, _, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp4, _tmp84, _tmp13, _tmp15, _tmp23, _tmp85, _tmp86, _tmp87, _tmp88, _tmp28, _tmp89, _tmp92, _tmp94, _tmp95, _tmp96, _k0, _k1, _tmp97, _tmp98, _tmp99, _tmp100, _tmp47, _tmp48, _tmp102, _k2, _k3, _tmp127, _k4, _k5, _k6, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp11 = math.sin(th1)
    _tmp18 = th1 + th2
    _tmp19 = math.sin(_tmp18)
    _tmp33 = math.cos(_tmp18)
    _tmp90 = _tmp89*math.cos(th2)
    _tmp91 = _tmp13*math.cos(th1)
    _tmp93 = _tmp33*_tmp92 + _tmp91
    _tmp40 = _tmp95*(_tmp90 + _tmp93*l)
    _tmp41 = _k0 + _tmp40
    _tmp42 = _k1 - _tmp40
    _tmp46 = _tmp100*(_tmp19 + _tmp33*_tmp98)
    _tmp101 = _tmp48 + 2.0*_tmp90
    _tmp49 = _tmp102*(_tmp101 + _tmp91*l)
    _tmp103 = _tmp11*_tmp13
    _tmp104 = _tmp103*_tmp99
    _tmp50 = -_tmp104 - _tmp46 - _tmp49
    _tmp105 = _tmp47 + _tmp90
    _tmp51 = _tmp102*_tmp105
    _tmp52 = -_tmp46 - _tmp51
    _tmp53 = _tmp100 * (_k2 * _tmp33 - _tmp19)
    _tmp54 = _tmp49 - _tmp104 + _tmp53
    _tmp55 = _tmp51 + _tmp53
    _tmp59 = math.sin(th2)
    _tmp106 = _tmp59*l1
    _tmp107 = _tmp106 + _tmp19*l
    _tmp61 = _tmp107*_tmp97
    _tmp62 = _tmp61 - _tmp33
    _tmp65 = (th2_dot*th2_dot)
    _tmp70 = _k3 + _tmp93
    _tmp73 = (theta_r_dot*theta_r_dot)
    _tmp108 = _tmp103 + _tmp19*_tmp92
    _tmp109 = _tmp108*_tmp98
    _tmp74 = _tmp93 - _tmp109
    _tmp76 = (th1_dot*th1_dot)
    _tmp80 = _tmp33 + _tmp61
    _tmp82 = (theta_l_dot*theta_l_dot)
    _tmp83 = _tmp109 + _tmp93
    _tmp110 = _tmp3*_tmp98
    _tmp111 = _tmp0*_tmp98
    _tmp112 = theta_l_dot - theta_r_dot
    _tmp114 = _tmp108*_tmp15
    _tmp115 = _tmp114*_tmp4
    _tmp116 = (1/2)*_tmp76
    _tmp128 = theta_l_dot*theta_r_dot
    _tmp118 = _tmp70*_tmp94
    _tmp119 = _tmp62*_tmp92
    _tmp120 = _tmp65 + 2.0*th1_dot*th2_dot
    _tmp121 = (1/2)*_tmp120
    _tmp129 = _tmp112*th1_dot
    _tmp123 = _tmp80*_tmp92
    _tmp130 = _tmp112*th2_dot
    _tmp125 = _tmp59*_tmp89
    _qdot_0_0 = _tmp99*(theta_l_dot*(_tmp0 + _tmp110) + theta_r_dot*(_tmp0 - _tmp110))
    _qdot_1_0 = _tmp99 * (theta_l_dot * (_tmp3 - _tmp111) + theta_r_dot * (_tmp111 + _tmp3))
    _qdot_2_0 = _k4 * _tmp112
    _Mr_0_0 = _tmp115 + _tmp41
    _Mr_1_1 = _tmp41 - _tmp115
    _Vr_0_0 = r * (_tmp102 * (_tmp129 * _tmp74 - _tmp119 * _tmp130) - _tmp116 * _tmp74 + _tmp118 * (_tmp128 - _tmp73) + _tmp119 * _tmp121)
    _Vr_1_0 = r*(_tmp102*(_tmp123*_tmp130 + _tmp129*_tmp83) - _tmp116*_tmp83 + _tmp118*(_tmp128 - _tmp82) - _tmp121*_tmp123)
    _Vr_2_0 = _k5 * _tmp114 * _tmp128 - _tmp120 * _tmp125 + _k6 * (_tmp125 * _tmp127 * _tmp130 + _tmp15 * (_tmp73 * _tmp83 - _tmp74 * _tmp82))
    _Vr_3_0 = _tmp92 * (_tmp106 * _tmp76 - _tmp107 * _tmp128 * _tmp95 + _k6 * (_tmp15 * (_tmp62 * _tmp82 + _tmp73 * _tmp80) - _tmp106 * _tmp127 * _tmp129))
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _Vr_2_0
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp42*_id0
    _l2_0 = _tmp50*_id0
    _l3_0 = _tmp52*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp42
    _id1 = 1.0/_d1
    _w2_1 = _tmp54 - _l2_0*_tmp42
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp55 - _l3_0*_tmp42
    _l3_1 = _w3_1*_id1
    _d2 = _tmp101 - _l2_0*_tmp50 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _tmp105 - _l3_0*_tmp50 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _d3 = _tmp47 - _l3_0*_tmp52 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _etad_2_0 = _z2_0 - _l3_2*_z3_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_z3_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_z3_0
    return [_qdot_0_0, _qdot_1_0, _qdot_2_0, th1_dot, th2_dot, _etad_0_0, _etad_1_0, _etad_2_0, _z3_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp11 = np.sin(th1)
    _tmp84 = l1*m2
    _tmp13 = _tmp84 + lc1*m1
    _tmp15 = r**2
    _tmp18 = th1 + th2
    _tmp19 = np.sin(_tmp18)
    _tmp23 = 1/b**2
    _tmp85 = l**2
    _tmp86 = lc1**2
    _tmp87 = l1**2
    _tmp88 = lc2**2
    _tmp28 = _tmp23*(J0 + J1 + J2 + d0**2*m0 + m1*(_tmp85 + _tmp86) + m2*(_tmp85 + _tmp87 + _tmp88))
    _tmp33 = np.cos(_tmp18)
    _tmp89 = _tmp84*lc2
    _tmp90 = _tmp89*np.cos(th2)
    _tmp91 = _tmp13*np.cos(th1)
    _tmp92 = lc2*m2
    _tmp93 = _tmp33*_tmp92 + _tmp91
    _tmp94 = _tmp15*_tmp23
    _tmp95 = 2*_tmp94
    _tmp40 = _tmp95*(_tmp90 + _tmp93*l)
    _tmp96 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp41 = _tmp15*(_tmp28 + _tmp96) + _tmp40
    _tmp42 = _tmp15 * (_tmp96 - _tmp28) - _tmp40
    _tmp97 = 2*_tmp4
    _tmp98 = _tmp97*l
    _tmp99 = (1/2)*r
    _tmp100 = _tmp92*_tmp99
    _tmp46 = _tmp100*(_tmp19 + _tmp33*_tmp98)
    _tmp47 = J2 + _tmp88*m2
    _tmp48 = J1 + _tmp47 + _tmp86*m1 + _tmp87*m2
    _tmp101 = _tmp48 + 2*_tmp90
    _tmp102 = _tmp4*r
    _tmp49 = _tmp102*(_tmp101 + _tmp91*l)
    _tmp103 = _tmp11*_tmp13
    _tmp104 = _tmp103*_tmp99
    _tmp50 = -_tmp104 - _tmp46 - _tmp49
    _tmp105 = _tmp47 + _tmp90
    _tmp51 = _tmp102*_tmp105
    _tmp52 = -_tmp46 - _tmp51
    _tmp53 = _tmp100 * (2 * _tmp4 * l * _tmp33 - _tmp19)
    _tmp54 = _tmp49 - _tmp104 + _tmp53
    _tmp55 = _tmp51 + _tmp53
    _tmp59 = np.sin(th2)
    _tmp106 = _tmp59*l1
    _tmp107 = _tmp106 + _tmp19*l
    _tmp61 = _tmp107*_tmp97
    _tmp62 = _tmp61 - _tmp33
    _tmp65 = th2_dot**2
    _tmp70 = d0 * m0 + l * (m1 + m2) + _tmp93
    _tmp73 = theta_r_dot**2
    _tmp108 = _tmp103 + _tmp19*_tmp92
    _tmp109 = _tmp108*_tmp98
    _tmp74 = _tmp93 - _tmp109
    _tmp76 = th1_dot**2
    _tmp80 = _tmp33 + _tmp61
    _tmp82 = theta_l_dot**2
    _tmp83 = _tmp109 + _tmp93
    _tmp110 = _tmp3*_tmp98
    _tmp111 = _tmp0*_tmp98
    _tmp112 = theta_l_dot - theta_r_dot
    _tmp114 = _tmp108*_tmp15
    _tmp115 = _tmp114*_tmp4
    _tmp116 = (1/2)*_tmp76
    _tmp128 = theta_l_dot*theta_r_dot
    _tmp118 = _tmp70*_tmp94
    _tmp119 = _tmp62*_tmp92
    _tmp120 = _tmp65 + 2*th1_dot*th2_dot
    _tmp121 = (1/2)*_tmp120
    _tmp129 = _tmp112*th1_dot
    _tmp123 = _tmp80*_tmp92
    _tmp130 = _tmp112*th2_dot
    _tmp125 = _tmp59*_tmp89
    _tmp127 = 4*r
    _qdot_0_0 = _tmp99*(theta_l_dot*(_tmp0 + _tmp110) + theta_r_dot*(_tmp0 - _tmp110))
    _qdot_1_0 = _tmp99 * (theta_l_dot * (_tmp3 - _tmp111) + theta_r_dot * (_tmp111 + _tmp3))
    _qdot_2_0 = -_tmp102*_tmp112
    _Mr_0_0 = _tmp115 + _tmp41
    _Mr_1_1 = _tmp41 - _tmp115
    _Vr_0_0 = r * (_tmp102 * (_tmp129 * _tmp74 - _tmp119 * _tmp130) - _tmp116 * _tmp74 + _tmp118 * (_tmp128 - _tmp73) + _tmp119 * _tmp121)
    _Vr_1_0 = r*(_tmp102*(_tmp123*_tmp130 + _tmp129*_tmp83) - _tmp116*_tmp83 + _tmp118*(_tmp128 - _tmp82) - _tmp121*_tmp123)
    _Vr_2_0 = -2 * _tmp23 * l * _tmp114 * _tmp128 - _tmp120 * _tmp125 + 1 / 2 * _tmp4 * (_tmp125 * _tmp127 * _tmp130 + _tmp15 * (_tmp73 * _tmp83 - _tmp74 * _tmp82))
    _Vr_3_0 = _tmp92 * (_tmp106 * _tmp76 - _tmp107 * _tmp128 * _tmp95 + 1 / 2 * _tmp4 * (_tmp15 * (_tmp62 * _tmp82 + _tmp73 * _tmp80) - _tmp106 * _tmp127 * _tmp129))
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _Vr_2_0
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp42*_id0
    _l2_0 = _tmp50*_id0
    _l3_0 = _tmp52*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp42
    _id1 = 1.0/_d1
    _w2_1 = _tmp54 - _l2_0*_tmp42
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp55 - _l3_0*_tmp42
    _l3_1 = _w3_1*_id1
    _d2 = _tmp101 - _l2_0*_tmp50 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _tmp105 - _l3_0*_tmp50 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _d3 = _tmp47 - _l3_0*_tmp52 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _etad_2_0 = _z2_0 - _l3_2*_z3_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_z3_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_z3_0
    return [_qdot_0_0, _qdot_1_0, _qdot_2_0, th1_dot, th2_dot, _etad_0_0, _etad_1_0, _etad_2_0, _z3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("9d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 9). Operations after CSE: 201.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (9,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (9,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((9,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp77 = l1*m2
    _tmp2 = _tmp77 + lc1*m1
    _tmp4 = (r*r)
    _tmp5 = 1.0/b
    _tmp13 = 1.0/(b*b)
    _tmp78 = (l*l)
    _tmp79 = (lc1*lc1)
    _tmp80 = (l1*l1)
    _tmp81 = (lc2*lc2)
    _tmp18 = _tmp13*(J0 + J1 + J2 + (d0*d0)*m0 + m1*(_tmp78 + _tmp79) + m2*(_tmp78 + _tmp80 + _tmp81))
    _tmp82 = _tmp77*lc2
    _tmp85 = lc2*m2
    _tmp87 = _tmp13*_tmp4
    _tmp88 = 2.0*_tmp87
    _tmp89 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _k0 = _tmp4 * (_tmp18 + _tmp89)
    _k1 = _tmp4 * (_tmp89 - _tmp18)
    _tmp90 = 2.0*_tmp5
    _tmp91 = _tmp90*l
    _tmp93 = (1/2)*r
    _tmp94 = _tmp85*_tmp93
    _tmp39 = J2 + _tmp81*m2
    _tmp40 = J1 + _tmp39 + _tmp79*m1 + _tmp80*m2
    _tmp96 = _tmp5*r
    _k2 = d0 * m0 + l * (m1 + m2)
    _tmp119 = 4.0*r
    _k3 = -2.0 * _tmp13 * l
    _k4 = 1 / 2 * _tmp5
    return (_tmp77, _tmp2, _tmp4, _tmp5, _tmp13, _tmp78, _tmp79, _tmp80, _tmp81, _tmp18, _tmp82, _tmp85, _tmp87, _tmp88, _tmp89, _k0, _k1, _tmp90, _tmp91, _tmp93, _tmp94, _tmp39, _tmp40, _tmp96, _k2, _tmp119, _k3, _k4,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, _, _, _, l, _, r, _, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp77, _tmp2, _tmp4, _tmp5, _tmp13, _tmp78, _tmp79, _tmp80, _tmp81, _tmp18, _tmp82, _tmp85, _tmp87, _tmp88, _tmp89, _k0, _k1, _tmp90, _tmp91, _tmp93, _tmp94, _tmp39, _tmp40, _tmp96, _k2, _tmp119, _k3, _k4, = _c[1]
    _tmp0 = math.sin(th1)
    _tmp8 = th1 + th2
    _tmp9 = math.sin(_tmp8)
    _tmp23 = math.cos(_tmp8)
    _tmp83 = _tmp82*math.cos(th2)
    _tmp84 = _tmp2*math.cos(th1)
    _tmp86 = _tmp23*_tmp85 + _tmp84
    _tmp30 = _tmp88*(_tmp83 + _tmp86*l)
    _tmp31 = _tmp30 + _k0
    _tmp32 = _k1 - _tmp30
    _tmp92 = _tmp23*_tmp91
    _tmp38 = _tmp94*(_tmp9 + _tmp92)
    _tmp95 = _tmp40 + 2.0*_tmp83
    _tmp41 = _tmp96*(_tmp84*l + _tmp95)
    _tmp97 = _tmp0*_tmp2
    _tmp98 = _tmp93*_tmp97
    _tmp42 = -_tmp38 - _tmp41 - _tmp98
    _tmp99 = _tmp39 + _tmp83
    _tmp43 = _tmp96*_tmp99
    _tmp44 = -_tmp38 - _tmp43
    _tmp45 = _tmp94 * (_tmp92 - _tmp9)
    _tmp46 = _tmp41 + _tmp45 - _tmp98
    _tmp47 = _tmp43 + _tmp45
    _tmp51 = math.sin(th2)
    _tmp100 = _tmp51*l1
    _tmp101 = _tmp100 + _tmp9*l
    _tmp53 = _tmp101*_tmp90
    _tmp54 = _tmp53 - _tmp23
    _tmp57 = (th2_dot*th2_dot)
    _tmp62 = _k2 + _tmp86
    _tmp65 = (theta_r_dot*theta_r_dot)
    _tmp102 = _tmp85*_tmp9 + _tmp97
    _tmp103 = _tmp102*_tmp91
    _tmp66 = _tmp86 - _tmp103
    _tmp68 = (th1_dot*th1_dot)
    _tmp73 = _tmp23 + _tmp53
    _tmp75 = (theta_l_dot*theta_l_dot)
    _tmp76 = _tmp103 + _tmp86
    _tmp104 = _tmp102*_tmp4
    _tmp105 = _tmp104*_tmp5
    _tmp106 = (1/2)*_tmp68
    _tmp120 = theta_l_dot*theta_r_dot
    _tmp108 = _tmp62*_tmp87
    _tmp109 = _tmp54*_tmp85
    _tmp110 = _tmp57 + 2.0*th1_dot*th2_dot
    _tmp111 = (1/2)*_tmp110
    _tmp112 = theta_l_dot - theta_r_dot
    _tmp121 = _tmp112*th1_dot
    _tmp115 = _tmp73*_tmp85
    _tmp122 = _tmp112*th2_dot
    _tmp117 = _tmp51*_tmp82
    _Mr_0_0 = _tmp105 + _tmp31
    _Mr_1_1 = _tmp31 - _tmp105
    _Vr_0_0 = r * (_tmp108 * (_tmp120 - _tmp65) - _tmp106 * _tmp66 + _tmp109 * _tmp111 + _tmp96 * (_tmp121 * _tmp66 - _tmp109 * _tmp122))
    _Vr_1_0 = r * (_tmp108 * (_tmp120 - _tmp75) - _tmp106 * _tmp76 - _tmp111 * _tmp115 + _tmp96 * (_tmp115 * _tmp122 + _tmp121 * _tmp76))
    _Vr_2_0 = _k3 * _tmp104 * _tmp120 - _tmp110 * _tmp117 + _k4 * (_tmp117 * _tmp119 * _tmp122 + _tmp4 * (_tmp65 * _tmp76 - _tmp66 * _tmp75))
    _Vr_3_0 = _tmp85 * (_tmp100 * _tmp68 - _tmp101 * _tmp120 * _tmp88 + _k4 * (_tmp4 * (_tmp54 * _tmp75 + _tmp65 * _tmp73) - _tmp100 * _tmp119 * _tmp121))
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp32*_u[1] + _tmp42*_u[2] + _tmp44*_u[3]
    _Mu_1_0 = _tmp32*_u[0] + _Mr_1_1*_u[1] + _tmp46*_u[2] + _tmp47*_u[3]
    _Mu_2_0 = _tmp42*_u[0] + _tmp46*_u[1] + _tmp95*_u[2] + _tmp99*_u[3]
    _Mu_3_0 = _tmp44*_u[0] + _tmp47*_u[1] + _tmp99*_u[2] + _tmp39*_u[3]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = np.sin(th1)
    _tmp77 = l1*m2
    _tmp2 = _tmp77 + lc1*m1
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp8 = th1 + th2
    _tmp9 = np.sin(_tmp8)
    _tmp13 = 1/b**2
    _tmp78 = l**2
    _tmp79 = lc1**2
    _tmp80 = l1**2
    _tmp81 = lc2**2
    _tmp18 = _tmp13*(J0 + J1 + J2 + d0**2*m0 + m1*(_tmp78 + _tmp79) + m2*(_tmp78 + _tmp80 + _tmp81))
    _tmp23 = np.cos(_tmp8)
    _tmp82 = _tmp77*lc2
    _tmp83 = _tmp82*np.cos(th2)
    _tmp84 = _tmp2*np.cos(th1)
    _tmp85 = lc2*m2
    _tmp86 = _tmp23*_tmp85 + _tmp84
    _tmp87 = _tmp13*_tmp4
    _tmp88 = 2*_tmp87
    _tmp30 = _tmp88*(_tmp83 + _tmp86*l)
    _tmp89 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp31 = _tmp30 + _tmp4*(_tmp18 + _tmp89)
    _tmp32 = _tmp4 * (_tmp89 - _tmp18) - _tmp30
    _tmp90 = 2*_tmp5
    _tmp91 = _tmp90*l
    _tmp92 = _tmp23*_tmp91
    _tmp93 = (1/2)*r
    _tmp94 = _tmp85*_tmp93
    _tmp38 = _tmp94*(_tmp9 + _tmp92)
    _tmp39 = J2 + _tmp81*m2
    _tmp40 = J1 + _tmp39 + _tmp79*m1 + _tmp80*m2
    _tmp95 = _tmp40 + 2*_tmp83
    _tmp96 = _tmp5*r
    _tmp41 = _tmp96*(_tmp84*l + _tmp95)
    _tmp97 = _tmp0*_tmp2
    _tmp98 = _tmp93*_tmp97
    _tmp42 = -_tmp38 - _tmp41 - _tmp98
    _tmp99 = _tmp39 + _tmp83
    _tmp43 = _tmp96*_tmp99
    _tmp44 = -_tmp38 - _tmp43
    _tmp45 = _tmp94 * (_tmp92 - _tmp9)
    _tmp46 = _tmp41 + _tmp45 - _tmp98
    _tmp47 = _tmp43 + _tmp45
    _tmp51 = np.sin(th2)
    _tmp100 = _tmp51*l1
    _tmp101 = _tmp100 + _tmp9*l
    _tmp53 = _tmp101*_tmp90
    _tmp54 = _tmp53 - _tmp23
    _tmp57 = th2_dot**2
    _tmp62 = d0 * m0 + l * (m1 + m2) + _tmp86
    _tmp65 = theta_r_dot**2
    _tmp102 = _tmp85*_tmp9 + _tmp97
    _tmp103 = _tmp102*_tmp91
    _tmp66 = _tmp86 - _tmp103
    _tmp68 = th1_dot**2
    _tmp73 = _tmp23 + _tmp53
    _tmp75 = theta_l_dot**2
    _tmp76 = _tmp103 + _tmp86
    _tmp104 = _tmp102*_tmp4
    _tmp105 = _tmp104*_tmp5
    _tmp106 = (1/2)*_tmp68
    _tmp120 = theta_l_dot*theta_r_dot
    _tmp108 = _tmp62*_tmp87
    _tmp109 = _tmp54*_tmp85
    _tmp110 = _tmp57 + 2*th1_dot*th2_dot
    _tmp111 = (1/2)*_tmp110
    _tmp112 = theta_l_dot - theta_r_dot
    _tmp121 = _tmp112*th1_dot
    _tmp115 = _tmp73*_tmp85
    _tmp122 = _tmp112*th2_dot
    _tmp117 = _tmp51*_tmp82
    _tmp119 = 4*r
    _Mr_0_0 = _tmp105 + _tmp31
    _Mr_1_1 = _tmp31 - _tmp105
    _Vr_0_0 = r * (_tmp108 * (_tmp120 - _tmp65) - _tmp106 * _tmp66 + _tmp109 * _tmp111 + _tmp96 * (_tmp121 * _tmp66 - _tmp109 * _tmp122))
    _Vr_1_0 = r * (_tmp108 * (_tmp120 - _tmp75) - _tmp106 * _tmp76 - _tmp111 * _tmp115 + _tmp96 * (_tmp115 * _tmp122 + _tmp121 * _tmp76))
    _Vr_2_0 = -2 * _tmp13 * l * _tmp104 * _tmp120 - _tmp110 * _tmp117 + 1 / 2 * _tmp5 * (_tmp117 * _tmp119 * _tmp122 + _tmp4 * (_tmp65 * _tmp76 - _tmp66 * _tmp75))
    _Vr_3_0 = _tmp85 * (_tmp100 * _tmp68 - _tmp101 * _tmp120 * _tmp88 + 1 / 2 * _tmp5 * (_tmp4 * (_tmp54 * _tmp75 + _tmp65 * _tmp73) - _tmp100 * _tmp119 * _tmp121))
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp32*_u[1] + _tmp42*_u[2] + _tmp44*_u[3]
    _Mu_1_0 = _tmp32*_u[0] + _Mr_1_1*_u[1] + _tmp46*_u[2] + _tmp47*_u[3]
    _Mu_2_0 = _tmp42*_u[0] + _tmp46*_u[1] + _tmp95*_u[2] + _tmp99*_u[3]
    _Mu_3_0 = _tmp44*_u[0] + _tmp47*_u[1] + _tmp99*_u[2] + _tmp39*_u[3]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("4d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 4). Operations after CSE: 180.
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
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _observables_constants(_p):
    """The terms of observables that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, d0, = _p
    _tmp6 = l - d0
    _tmp11 = (1/2)*b
    _k0 = 1 / 2 * r
    return (_tmp6, _tmp11, _k0,)


#: (p, _observables_constants(p), p's bytes or None) of the latest parameter vector.
_OBSERVABLES_CONSTANTS = [(None, (), None)]


def _observables_single(_q, _eta, _p):
    """observables for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _c = _OBSERVABLES_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _OBSERVABLES_CONSTANTS[0] = (_p[:], _observables_constants(_p), None)
    _tmp6, _tmp11, _k0, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = _tmp0*l
    _tmp2 = _tmp1 - x_F
    _tmp3 = math.sin(phi)
    _tmp4 = _tmp3*l
    _tmp5 = _tmp4 - y_F
    _tmp7 = phi + th1
    _tmp8 = l1*math.cos(_tmp7) + x_F
    _tmp9 = l1*math.sin(_tmp7) + y_F
    _tmp10 = _tmp7 + th2
    _tmp12 = _tmp11*_tmp3
    _tmp13 = _tmp0*_tmp11
    _out_2_0 = -_tmp2
    _out_3_0 = -_tmp5
    _out_4_0 = x_F - _tmp0 * _tmp6
    _out_5_0 = y_F - _tmp3 * _tmp6
    _out_10_0 = _tmp8 + l2*math.cos(_tmp10)
    _out_11_0 = _tmp9 + l2*math.sin(_tmp10)
    _out_12_0 = _k0 * (theta_l_dot + theta_r_dot)
    _out_13_0 = r * (theta_r_dot - theta_l_dot) / b
    _out_16_0 = -_tmp12 - _tmp2
    _out_17_0 = _tmp13 - _tmp4 + y_F
    _out_18_0 = _tmp12 - _tmp1 + x_F
    _out_19_0 = -_tmp13 - _tmp5
    return [phi, l, _out_2_0, _out_3_0, _out_4_0, _out_5_0, x_F, y_F, _tmp8, _tmp9, _out_10_0, _out_11_0, _out_12_0, _out_13_0, r, _tmp11, _out_16_0, _out_17_0, _out_18_0, _out_19_0]


def _observables_rows(_q, _eta, _p):
    """observables over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = _tmp0*l
    _tmp2 = _tmp1 - x_F
    _tmp3 = np.sin(phi)
    _tmp4 = _tmp3*l
    _tmp5 = _tmp4 - y_F
    _tmp6 = l - d0
    _tmp7 = phi + th1
    _tmp8 = l1*np.cos(_tmp7) + x_F
    _tmp9 = l1*np.sin(_tmp7) + y_F
    _tmp10 = _tmp7 + th2
    _tmp11 = (1/2)*b
    _tmp12 = _tmp11*_tmp3
    _tmp13 = _tmp0*_tmp11
    _out_2_0 = -_tmp2
    _out_3_0 = -_tmp5
    _out_4_0 = x_F - _tmp0 * _tmp6
    _out_5_0 = y_F - _tmp3 * _tmp6
    _out_10_0 = _tmp8 + l2*np.cos(_tmp10)
    _out_11_0 = _tmp9 + l2*np.sin(_tmp10)
    _out_12_0 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _out_13_0 = r * (theta_r_dot - theta_l_dot) / b
    _out_16_0 = -_tmp12 - _tmp2
    _out_17_0 = _tmp13 - _tmp4 + y_F
    _out_18_0 = _tmp12 - _tmp1 + x_F
    _out_19_0 = -_tmp13 - _tmp5
    return [phi, l, _out_2_0, _out_3_0, _out_4_0, _out_5_0, x_F, y_F, _tmp8, _tmp9, _out_10_0, _out_11_0, _out_12_0, _out_13_0, r, _tmp11, _out_16_0, _out_17_0, _out_18_0, _out_19_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_OBSERVABLES_PACK = struct.Struct("20d").pack_into


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 20). Operations after CSE: 44.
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
            return _batched(_observables_rows, (_q, _eta, _p,), (20,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _OBSERVABLES_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _observables_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_observables_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (20,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _OBSERVABLES_CONSTANTS[0]
        _OBSERVABLES_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((20,))
    _OBSERVABLES_PACK(_out, 0, *_res)
    return _out


def _platform_output_constants(_p):
    """The terms of platform_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, b, _, _, = _p
    _tmp4 = l/b
    return (_tmp4,)


#: (p, _platform_output_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_OUTPUT_CONSTANTS = [(None, (), None)]


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, r, _, = _p
    _c = _PLATFORM_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_OUTPUT_CONSTANTS[0] = (_p[:], _platform_output_constants(_p), None)
    _tmp4, = _c[1]
    _tmp0 = r*math.cos(phi)
    _tmp1 = (1/2)*theta_l_dot + (1/2)*theta_r_dot
    _tmp2 = theta_l_dot - theta_r_dot
    _tmp3 = r*math.sin(phi)
    _tmp5 = _tmp2*_tmp4
    _out_2_0 = _tmp0*_tmp1 + _tmp3*_tmp5
    _out_3_0 = _tmp1 * _tmp3 - _tmp0 * _tmp5
    return [x_F, y_F, _out_2_0, _out_3_0]


def _platform_output_rows(_q, _eta, _p):
    """platform_output over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = r*np.cos(phi)
    _tmp1 = (1/2)*theta_l_dot + (1/2)*theta_r_dot
    _tmp2 = theta_l_dot - theta_r_dot
    _tmp3 = r*np.sin(phi)
    _tmp4 = l/b
    _tmp5 = _tmp2*_tmp4
    _out_2_0 = _tmp0*_tmp1 + _tmp3*_tmp5
    _out_3_0 = _tmp1 * _tmp3 - _tmp0 * _tmp5
    return [x_F, y_F, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_OUTPUT_PACK = struct.Struct("4d").pack_into


def platform_output(q, eta, p):
    r"""Platform map $[\dot x_F, \dot y_F]$ from the wheel rates: outputs and derivatives below r.

    Returns shape (..., 4). Operations after CSE: 16.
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
            return _batched(_platform_output_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _PLATFORM_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _platform_output_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _PLATFORM_OUTPUT_CONSTANTS[0]
        _PLATFORM_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _PLATFORM_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _platform_decoupling_constants(_p):
    """The terms of platform_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = l*r/b
    return (_tmp1, _tmp4,)


#: (p, _platform_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DECOUPLING_CONSTANTS = [(None, (), None)]


def _platform_decoupling_single(_q, _eta, _p):
    """platform_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _c = _PLATFORM_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_DECOUPLING_CONSTANTS[0] = (_p[:], _platform_decoupling_constants(_p), None)
    _tmp1, _tmp4, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _out_0_0 = _tmp2 + _tmp5
    _out_0_1 = _tmp2 - _tmp5
    _out_1_0 = _tmp6 - _tmp7
    _out_1_1 = _tmp6 + _tmp7
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


def _platform_decoupling_rows(_q, _eta, _p):
    """platform_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = l*r/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _out_0_0 = _tmp2 + _tmp5
    _out_0_1 = _tmp2 - _tmp5
    _out_1_0 = _tmp6 - _tmp7
    _out_1_1 = _tmp6 + _tmp7
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DECOUPLING_PACK = struct.Struct("4d").pack_into


def platform_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (platform).

    Returns shape (..., 2, 2). Operations after CSE: 13.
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
            return _batched(_platform_decoupling_rows, (_q, _eta, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _PLATFORM_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _platform_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _PLATFORM_DECOUPLING_CONSTANTS[0]
        _PLATFORM_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _PLATFORM_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _platform_drift_constants(_p):
    """The terms of platform_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp3 = (r*r)
    _tmp5 = (1/2)/b
    _k0 = b * b
    return (_tmp3, _tmp5, _k0,)


#: (p, _platform_drift_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DRIFT_CONSTANTS = [(None, (), None)]


def _platform_drift_single(_q, _eta, _p):
    """platform_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _c = _PLATFORM_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_DRIFT_CONSTANTS[0] = (_p[:], _platform_drift_constants(_p), None)
    _tmp3, _tmp5, _k0, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp4 = _tmp3*math.sin(phi)
    _tmp6 = _tmp3*math.cos(phi)
    _tmp7 = l * (-_tmp0 - _tmp1 + 2.0 * theta_l_dot * theta_r_dot) / _k0
    _tmp8 = _tmp2*_tmp5
    _out_0_0 = _tmp4*_tmp8 + _tmp6*_tmp7
    _out_1_0 = _tmp4*_tmp7 - _tmp6*_tmp8
    return [_out_0_0, _out_1_0]


def _platform_drift_rows(_q, _eta, _p):
    """platform_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = r**2
    _tmp4 = _tmp3*np.sin(phi)
    _tmp5 = (1/2)/b
    _tmp6 = _tmp3*np.cos(phi)
    _tmp7 = l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    _tmp8 = _tmp2*_tmp5
    _out_0_0 = _tmp4*_tmp8 + _tmp6*_tmp7
    _out_1_0 = _tmp4*_tmp7 - _tmp6*_tmp8
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DRIFT_PACK = struct.Struct("2d").pack_into


def platform_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (platform).

    Returns shape (..., 2). Operations after CSE: 24.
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
            return _batched(_platform_drift_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _PLATFORM_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _platform_drift_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _PLATFORM_DRIFT_CONSTANTS[0]
        _PLATFORM_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _PLATFORM_DRIFT_PACK(_out, 0, *_res)
    return _out


def _platform_det_decoupling_constants(_p):
    """The terms of platform_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _out_0_0 = l*(r*r)/b
    return (_out_0_0,)


#: (p, _platform_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _platform_det_decoupling_single(_q, _eta, _p):
    """platform_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _c = _PLATFORM_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _platform_det_decoupling_constants(_p), None)
    _out_0_0, = _c[1]
    return [_out_0_0]


def _platform_det_decoupling_rows(_q, _eta, _p):
    """platform_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _out_0_0 = l*r**2/b
    return [_out_0_0]


def platform_det_decoupling(q, eta, p):
    r"""Det Phi (platform).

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
            return _batched(_platform_det_decoupling_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _PLATFORM_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _platform_det_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_det_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _PLATFORM_DET_DECOUPLING_CONSTANTS[0]
        _PLATFORM_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _platform_det_factors_single(_q, _eta, _p):
    """platform_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    return [l, r, b]


def _platform_det_factors_rows(_q, _eta, _p):
    """platform_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    return [l, r, b]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DET_FACTORS_PACK = struct.Struct("3d").pack_into


def platform_det_factors(q, eta, p):
    r"""Factors of det Phi (platform), ordered as the manifest's singular_set.

    Returns shape (..., 3). Operations after CSE: 0.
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
            return _batched(_platform_det_factors_rows, (_q, _eta, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _platform_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
    _out = _empty((3,))
    _PLATFORM_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _platform_det_factors_D_q_single(_q, _eta, _p):
    """platform_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def _platform_det_factors_D_q_rows(_q, _eta, _p):
    """platform_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DET_FACTORS_D_Q_PACK = struct.Struct("15d").pack_into


def platform_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (platform) with respect to q.

    Returns shape (..., 3, 5). Operations after CSE: 0.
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
            return _batched(_platform_det_factors_D_q_rows, (_q, _eta, _p,), (3, 5))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _platform_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3, 5))[0]
    _out = _empty((3, 5))
    _PLATFORM_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _task_output_constants(_p):
    """The terms of task_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp10 = 1.0/b
    _tmp18 = _tmp10*r
    return (_k0, _tmp10, _tmp18,)


#: (p, _task_output_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OUTPUT_CONSTANTS = [(None, (), None)]


def _task_output_single(_q, _eta, _p):
    """task_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, _, = _p
    _c = _TASK_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OUTPUT_CONSTANTS[0] = (_p[:], _task_output_constants(_p), None)
    _k0, _tmp10, _tmp18, = _c[1]
    _tmp0 = phi + th1
    _tmp2 = _tmp0 + th2
    _tmp6 = math.cos(phi)
    _tmp7 = _k0 * (theta_l_dot + theta_r_dot)
    _tmp8 = math.sin(phi)
    _tmp17 = theta_l_dot - theta_r_dot
    _tmp24 = _tmp17*_tmp18
    _tmp19 = _tmp24*l
    _tmp13 = _tmp19*_tmp8 + _tmp6*_tmp7
    _tmp14 = _tmp7 * _tmp8 - _tmp19 * _tmp6
    _tmp15 = th1_dot - _tmp24
    _tmp16 = _tmp15 + th2_dot
    _tmp20 = l1*math.cos(_tmp0)
    _tmp21 = l2*math.cos(_tmp2)
    _tmp22 = l1*math.sin(_tmp0)
    _tmp23 = l2*math.sin(_tmp2)
    _out_2_0 = _tmp20 + _tmp21 + x_F
    _out_3_0 = _tmp22 + _tmp23 + y_F
    _out_6_0 = _tmp13 - _tmp15*_tmp22 - _tmp16*_tmp23
    _out_7_0 = _tmp14 + _tmp15*_tmp20 + _tmp16*_tmp21
    return [x_F, y_F, _out_2_0, _out_3_0, _tmp13, _tmp14, _out_6_0, _out_7_0]


def _task_output_rows(_q, _eta, _p):
    """task_output over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _tmp0 = phi + th1
    _tmp2 = _tmp0 + th2
    _tmp6 = np.cos(phi)
    _tmp7 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp8 = np.sin(phi)
    _tmp17 = theta_l_dot - theta_r_dot
    _tmp10 = 1/b
    _tmp18 = _tmp10*r
    _tmp24 = _tmp17*_tmp18
    _tmp19 = _tmp24*l
    _tmp13 = _tmp19*_tmp8 + _tmp6*_tmp7
    _tmp14 = _tmp7 * _tmp8 - _tmp19 * _tmp6
    _tmp15 = th1_dot - _tmp24
    _tmp16 = _tmp15 + th2_dot
    _tmp20 = l1*np.cos(_tmp0)
    _tmp21 = l2*np.cos(_tmp2)
    _tmp22 = l1*np.sin(_tmp0)
    _tmp23 = l2*np.sin(_tmp2)
    _out_2_0 = _tmp20 + _tmp21 + x_F
    _out_3_0 = _tmp22 + _tmp23 + y_F
    _out_6_0 = _tmp13 - _tmp15*_tmp22 - _tmp16*_tmp23
    _out_7_0 = _tmp14 + _tmp15*_tmp20 + _tmp16*_tmp21
    return [x_F, y_F, _out_2_0, _out_3_0, _tmp13, _tmp14, _out_6_0, _out_7_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OUTPUT_PACK = struct.Struct("8d").pack_into


def task_output(q, eta, p):
    r"""Mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r.

    Returns shape (..., 8). Operations after CSE: 40.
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
            return _batched(_task_output_rows, (_q, _eta, _p,), (8,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_output_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (8,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_OUTPUT_CONSTANTS[0]
        _TASK_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((8,))
    _TASK_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _task_decoupling_constants(_p):
    """The terms of task_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _k0 = 1 / 2 * r
    return (_tmp1, _tmp4, _tmp5, _k0,)


#: (p, _task_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, _, = _p
    _c = _TASK_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DECOUPLING_CONSTANTS[0] = (_p[:], _task_decoupling_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _k0, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = phi + th1
    _tmp12 = l1*math.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*math.sin(_tmp13)
    _tmp19 = _tmp12 + _tmp14
    _tmp15 = _tmp19*_tmp4
    _tmp16 = l1*math.cos(_tmp11)
    _tmp17 = l2*math.cos(_tmp13)
    _tmp20 = _tmp16 + _tmp17
    _tmp18 = _tmp20*_tmp4
    _out_0_1 = _tmp2 - _tmp6
    _out_1_0 = _tmp8 - _tmp9
    _out_2_0 = _tmp15 + _tmp7
    _out_2_1 = _k0 * _tmp0 - _tmp15 - _tmp6
    _out_2_2 = -_tmp19
    _out_2_3 = -_tmp14
    _out_3_0 = _k0 * _tmp3 - _tmp18 - _tmp9
    _out_3_1 = _tmp10 + _tmp18
    return [_tmp7, _out_0_1, 0, 0, _out_1_0, _tmp10, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _out_3_0, _out_3_1, _tmp20, _tmp17]


def _task_decoupling_rows(_q, _eta, _p):
    """task_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = phi + th1
    _tmp12 = l1*np.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*np.sin(_tmp13)
    _tmp19 = _tmp12 + _tmp14
    _tmp15 = _tmp19*_tmp4
    _tmp16 = l1*np.cos(_tmp11)
    _tmp17 = l2*np.cos(_tmp13)
    _tmp20 = _tmp16 + _tmp17
    _tmp18 = _tmp20*_tmp4
    _out_0_1 = _tmp2 - _tmp6
    _out_1_0 = _tmp8 - _tmp9
    _out_2_0 = _tmp15 + _tmp7
    _out_2_1 = 1 / 2 * r * _tmp0 - _tmp15 - _tmp6
    _out_2_2 = -_tmp19
    _out_2_3 = -_tmp14
    _out_3_0 = 1 / 2 * r * _tmp3 - _tmp18 - _tmp9
    _out_3_1 = _tmp10 + _tmp18
    return [_tmp7, _out_0_1, 0, 0, _out_1_0, _tmp10, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _out_3_0, _out_3_1, _tmp20, _tmp17]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DECOUPLING_PACK = struct.Struct("16d").pack_into


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 4, 4). Operations after CSE: 39.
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
            return _batched(_task_decoupling_rows, (_q, _eta, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_DECOUPLING_CONSTANTS[0]
        _TASK_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _TASK_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _task_drift_constants(_p):
    """The terms of task_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp4 = (r*r)
    _tmp5 = 1.0/b
    _tmp8 = 1.0/(b*b)
    _tmp20 = _tmp4*_tmp8
    _k0 = 1 / 2 * _tmp4 * _tmp5
    _k1 = 2.0 * _tmp5 * r
    return (_tmp4, _tmp5, _tmp8, _tmp20, _k0, _k1,)


#: (p, _task_drift_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DRIFT_CONSTANTS = [(None, (), None)]


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, _, = _p
    _c = _TASK_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DRIFT_CONSTANTS[0] = (_p[:], _task_drift_constants(_p), None)
    _tmp4, _tmp5, _tmp8, _tmp20, _k0, _k1, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = math.cos(phi)
    _tmp19 = _tmp0 + _tmp1 - 2.0*theta_l_dot*theta_r_dot
    _tmp24 = _tmp19*_tmp20
    _tmp10 = -_tmp24*l
    _tmp21 = _k0 * _tmp2
    _tmp11 = _tmp10*_tmp7 + _tmp21*_tmp3
    _tmp12 = _tmp10*_tmp3 - _tmp21*_tmp7
    _tmp13 = phi + th1
    _tmp22 = theta_l_dot - theta_r_dot
    _tmp25 = _k1 * _tmp22
    _tmp15 = _tmp24 + th1_dot * (th1_dot - _tmp25)
    _tmp17 = _tmp13 + th2
    _tmp18 = l2 * (th2_dot * (_tmp25 - 2.0 * th1_dot - th2_dot) - _tmp15)
    _tmp23 = _tmp15*l1
    _out_2_0 = _tmp11 + _tmp18*math.cos(_tmp17) - _tmp23*math.cos(_tmp13)
    _out_3_0 = _tmp12 + _tmp18*math.sin(_tmp17) - _tmp23*math.sin(_tmp13)
    return [_tmp11, _tmp12, _out_2_0, _out_3_0]


def _task_drift_rows(_q, _eta, _p):
    """task_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp7 = np.cos(phi)
    _tmp8 = 1/b**2
    _tmp19 = _tmp0 + _tmp1 - 2*theta_l_dot*theta_r_dot
    _tmp20 = _tmp4*_tmp8
    _tmp24 = _tmp19*_tmp20
    _tmp10 = -_tmp24*l
    _tmp21 = 1 / 2 * _tmp4 * _tmp5 * _tmp2
    _tmp11 = _tmp10*_tmp7 + _tmp21*_tmp3
    _tmp12 = _tmp10*_tmp3 - _tmp21*_tmp7
    _tmp13 = phi + th1
    _tmp22 = theta_l_dot - theta_r_dot
    _tmp25 = 2 * _tmp5 * r * _tmp22
    _tmp15 = _tmp24 + th1_dot * (th1_dot - _tmp25)
    _tmp17 = _tmp13 + th2
    _tmp18 = l2 * (th2_dot * (_tmp25 - 2 * th1_dot - th2_dot) - _tmp15)
    _tmp23 = _tmp15*l1
    _out_2_0 = _tmp11 + _tmp18*np.cos(_tmp17) - _tmp23*np.cos(_tmp13)
    _out_3_0 = _tmp12 + _tmp18*np.sin(_tmp17) - _tmp23*np.sin(_tmp13)
    return [_tmp11, _tmp12, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DRIFT_PACK = struct.Struct("4d").pack_into


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 4). Operations after CSE: 54.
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
            return _batched(_task_drift_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_drift_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_DRIFT_CONSTANTS[0]
        _TASK_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _TASK_DRIFT_PACK(_out, 0, *_res)
    return _out


def _task_det_decoupling_constants(_p):
    """The terms of task_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, l1, l2, _, _, l, _, r, _, = _p
    _k0 = l * l1 * l2 * (r * r)
    return (_k0,)


#: (p, _task_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, _, _, _, _, _, b, _, _, = _p
    _c = _TASK_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _task_det_decoupling_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = _k0 * math.sin(th2) / b
    return [_out_0_0]


def _task_det_decoupling_rows(_q, _eta, _p):
    """task_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _out_0_0 = l*l1*l2*r**2*np.sin(th2)/b
    return [_out_0_0]


def task_det_decoupling(q, eta, p):
    r"""Det Phi (task).

    Returns shape (...). Operations after CSE: 7.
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
            return _batched(_task_det_decoupling_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_det_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_DET_DECOUPLING_CONSTANTS[0]
        _TASK_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _task_det_factors_single(_q, _eta, _p):
    """task_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _out_3_0 = math.sin(th2)
    return [l, l1, l2, _out_3_0, r, b]


def _task_det_factors_rows(_q, _eta, _p):
    """task_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _out_3_0 = np.sin(th2)
    return [l, l1, l2, _out_3_0, r, b]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DET_FACTORS_PACK = struct.Struct("6d").pack_into


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 6). Operations after CSE: 1.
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
            return _batched(_task_det_factors_rows, (_q, _eta, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (6,))[0]
    _out = _empty((6,))
    _TASK_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _task_det_factors_D_q_single(_q, _eta, _p):
    """task_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, = _q
    _out_3_4 = math.cos(th2)
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def _task_det_factors_D_q_rows(_q, _eta, _p):
    """task_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, = _q
    _out_3_4 = np.cos(th2)
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DET_FACTORS_D_Q_PACK = struct.Struct("30d").pack_into


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 6, 5). Operations after CSE: 1.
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
            return _batched(_task_det_factors_D_q_rows, (_q, _eta, _p,), (6, 5))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (6, 5))[0]
    _out = _empty((6, 5))
    _TASK_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _task_linearizing_torque_constants(_p):
    """The terms of task_linearizing_torque that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp4 = 1.0/b
    _tmp157 = 2.0*_tmp4
    _tmp107 = _tmp157*l
    _tmp158 = (1/2)*r
    _tmp114 = _tmp4*r
    _tmp23 = (r*r)
    _tmp26 = 1.0/(b*b)
    _tmp119 = _tmp23*_tmp26
    _tmp120 = _tmp119*l
    _tmp121 = _tmp23*_tmp4
    _k0 = 1 / 2 * _tmp121
    _tmp126 = l1*m2
    _tmp47 = _tmp126 + lc1*m1
    _tmp127 = (l*l)
    _tmp128 = (lc1*lc1)
    _tmp129 = (l1*l1)
    _tmp130 = (lc2*lc2)
    _tmp59 = _tmp26*(J0 + J1 + J2 + (d0*d0)*m0 + m1*(_tmp127 + _tmp128) + m2*(_tmp127 + _tmp129 + _tmp130))
    _tmp131 = _tmp126*lc2
    _tmp134 = lc2*m2
    _k1 = 2.0 * _tmp119
    _tmp136 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _k2 = _tmp23 * (_tmp136 + _tmp59)
    _k3 = _tmp23 * (_tmp136 - _tmp59)
    _tmp138 = _tmp134*_tmp158
    _tmp75 = J2 + _tmp130*m2
    _tmp76 = J1 + _tmp128*m1 + _tmp129*m2 + _tmp75
    _k4 = d0 * m0 + l * (m1 + m2)
    _tmp156 = 4.0*r
    _k5 = -1 / 2 * _tmp134
    _k6 = _tmp157 * r
    _k7 = -_tmp120
    _k8 = 1 / 2 * _tmp4
    return (_tmp4, _tmp157, _tmp107, _tmp158, _tmp114, _tmp23, _tmp26, _tmp119, _tmp120, _tmp121, _k0, _tmp126, _tmp47, _tmp127, _tmp128, _tmp129, _tmp130, _tmp59, _tmp131, _tmp134, _k1, _tmp136, _k2, _k3, _tmp138, _tmp75, _tmp76, _k4, _tmp156, _k5, _k6, _k7, _k8,)


#: (p, _task_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, r, _, = _p
    _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _task_linearizing_torque_constants(_p), None)
    _tmp4, _tmp157, _tmp107, _tmp158, _tmp114, _tmp23, _tmp26, _tmp119, _tmp120, _tmp121, _k0, _tmp126, _tmp47, _tmp127, _tmp128, _tmp129, _tmp130, _tmp59, _tmp131, _tmp134, _k1, _tmp136, _k2, _k3, _tmp138, _tmp75, _tmp76, _k4, _tmp156, _k5, _k6, _k7, _k8, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp108 = _tmp107*_tmp3
    _tmp8 = _tmp158*(_tmp0 + _tmp108)
    _tmp110 = _tmp0*_tmp107
    _tmp11 = _tmp158*(_tmp110 + _tmp3)
    _tmp12 = phi + th1
    _tmp14 = _tmp12 + th2
    _tmp111 = l1*math.sin(_tmp12)
    _tmp112 = l2*math.sin(_tmp14)
    _tmp113 = _tmp111 + _tmp112
    _tmp16 = _tmp113*_tmp114
    _tmp115 = l1*math.cos(_tmp12)
    _tmp116 = l2*math.cos(_tmp14)
    _tmp117 = _tmp115 + _tmp116
    _tmp19 = _tmp114*_tmp117
    _tmp20 = (theta_l_dot*theta_l_dot)
    _tmp21 = (theta_r_dot*theta_r_dot)
    _tmp22 = _tmp20 - _tmp21
    _tmp159 = theta_l_dot*theta_r_dot
    _tmp160 = 2.0*_tmp159
    _tmp118 = _tmp20 - _tmp160 + _tmp21
    _tmp29 = -_tmp118*_tmp120
    _tmp122 = _k0 * _tmp22
    _tmp30 = _tmp0*_tmp29 + _tmp122*_tmp3
    _tmp31 = _tmp29 * _tmp3 - _tmp0 * _tmp122
    _tmp32 = (th1_dot*th1_dot)
    _tmp123 = theta_l_dot - theta_r_dot
    _tmp161 = _tmp114*_tmp123
    _tmp38 = _tmp118*_tmp119 - 2.0*_tmp161*th1_dot + _tmp32
    _tmp40 = (th2_dot*th2_dot)
    _tmp162 = 2.0*th2_dot
    _tmp125 = _tmp40 - _tmp162 * (_tmp161 - th1_dot)
    _tmp44 = -_tmp125 - _tmp38
    _tmp45 = math.sin(th1)
    _tmp50 = th1 + th2
    _tmp51 = math.sin(_tmp50)
    _tmp61 = math.cos(_tmp50)
    _tmp132 = _tmp131*math.cos(th2)
    _tmp133 = _tmp47*math.cos(th1)
    _tmp135 = _tmp133 + _tmp134*_tmp61
    _tmp68 = _k1 * (_tmp132 + _tmp135 * l)
    _tmp69 = _k2 + _tmp68
    _tmp70 = _k3 - _tmp68
    _tmp137 = _tmp107*_tmp61
    _tmp74 = _tmp138*(_tmp137 + _tmp51)
    _tmp139 = 2.0*_tmp132 + _tmp76
    _tmp77 = _tmp114*(_tmp133*l + _tmp139)
    _tmp140 = _tmp45*_tmp47
    _tmp141 = _tmp140*_tmp158
    _tmp78 = -_tmp141 - _tmp74 - _tmp77
    _tmp142 = _tmp132 + _tmp75
    _tmp79 = _tmp114*_tmp142
    _tmp80 = -_tmp74 - _tmp79
    _tmp81 = _tmp138*(_tmp137 - _tmp51)
    _tmp82 = _tmp77 - _tmp141 + _tmp81
    _tmp83 = _tmp79 + _tmp81
    _tmp87 = math.sin(th2)
    _tmp143 = _tmp87*l1
    _tmp144 = _tmp143 + _tmp51*l
    _tmp89 = _tmp144*_tmp157
    _tmp90 = _tmp89 - _tmp61
    _tmp98 = _k4 + _tmp135
    _tmp145 = _tmp134*_tmp51 + _tmp140
    _tmp146 = _tmp107*_tmp145
    _tmp99 = _tmp135 - _tmp146
    _tmp103 = _tmp61 + _tmp89
    _tmp105 = _tmp135 + _tmp146
    _tmp147 = _tmp0 - _tmp108
    _tmp148 = _tmp3 - _tmp110
    _tmp149 = _tmp121*_tmp145
    _tmp151 = _tmp119*_tmp98
    _tmp152 = _tmp162*th1_dot + _tmp40
    _tmp153 = _tmp134*_tmp90
    _tmp154 = _tmp131*_tmp87
    _tmp163 = _tmp123*_tmp156
    _tmp165 = _tmp147*_tmp158
    _tmp166 = _tmp148*_tmp158
    _Phi_2_0 = _tmp16 + _tmp8
    _Phi_2_1 = _tmp165 - _tmp16
    _Phi_2_2 = -_tmp113
    _Phi_2_3 = -_tmp112
    _Phi_3_0 = _tmp166 - _tmp19
    _Phi_3_1 = _tmp11 + _tmp19
    _drift_2_0 = _tmp116 * _tmp44 - _tmp115 * _tmp38 + _tmp30
    _drift_3_0 = _tmp112 * _tmp44 - _tmp111 * _tmp38 + _tmp31
    _Mr_0_0 = _tmp149 + _tmp69
    _Mr_1_1 = _tmp69 - _tmp149
    _Vr_0_0 = r * (_tmp151 * (_tmp159 - _tmp21) + 1 / 2 * _tmp152 * _tmp153 + _tmp161 * (_tmp99 * th1_dot - _tmp153 * th2_dot) - 1 / 2 * _tmp32 * _tmp99)
    _Vr_1_0 = r * (_k5 * _tmp103 * _tmp125 + 1 / 2 * _tmp105 * (_k6 * _tmp123 * th1_dot - _tmp32) + _tmp151 * (_tmp159 - _tmp20))
    _Vr_2_0 = _k7 * _tmp145 * _tmp160 - _tmp152 * _tmp154 + _k8 * (_tmp154 * _tmp163 * th2_dot + _tmp23 * (_tmp105 * _tmp21 - _tmp20 * _tmp99))
    _Vr_3_0 = _tmp134 * (_tmp143 * _tmp32 - _tmp119 * _tmp144 * _tmp160 + _k8 * (_tmp23 * (_tmp103 * _tmp21 + _tmp20 * _tmp90) - _tmp143 * _tmp163 * th1_dot))
    _e_0_0 = _v[0] - _tmp30
    _e_1_0 = _v[1] - _tmp31
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _s0 = _Phi_2_2*_tmp116
    _s3 = _Phi_2_3*_tmp117
    _s6 = _tmp11 * _s0 - _tmp11 * _s3
    _s7 = _tmp166 * _Phi_2_3 * _tmp117 - _tmp166 * _s0
    _s8 = _tmp166*_Phi_2_1
    _s9 = _tmp11*_Phi_3_0
    _s11 = _tmp166*_Phi_3_1
    _s12 = _tmp11*_Phi_2_0
    _s14 = _Phi_2_3 * _s9 - _Phi_2_3 * _s11 - _tmp116 * _s12 + _tmp116 * _s8
    _s15 = _tmp166 * _Phi_2_2 * _Phi_3_1 + _tmp11 * _Phi_2_0 * _tmp117 - _Phi_2_2 * _s9 - _tmp117 * _s8
    _s22 = _tmp8*_tmp116
    _s23 = _tmp165*_Phi_3_0
    _s24 = _tmp8*_Phi_3_1
    _s25 = _tmp8*_tmp11
    _s26 = _tmp165*_Phi_2_0
    _s27 = _tmp8*_Phi_2_1
    _det = _tmp8 * _s6 + _tmp165 * _s7
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_e_0_0 * _s6 + _e_1_0 * (_tmp165 * _Phi_2_3 * _tmp117 - _tmp165 * _s0))
    _uu_1_0 = _inv * (_e_0_0 * _s7 + _e_1_0 * (_tmp8 * _s0 - _tmp8 * _s3))
    _uu_2_0 = _inv * (_e_0_0 * _s14 + _e_1_0 * (_tmp8 * _Phi_2_3 * _Phi_3_1 + _tmp165 * _Phi_2_0 * _tmp116 - _Phi_2_1 * _s22 - _Phi_2_3 * _s23) + _e_2_0 * (_tmp11 * _s22 - _tmp165 * _tmp166 * _tmp116) + _e_3_0 * (_tmp165 * _tmp166 * _Phi_2_3 - _Phi_2_3 * _s25))
    _uu_3_0 = _inv * (_e_0_0 * _s15 + _e_1_0 * (_Phi_2_2 * _s23 - _Phi_2_2 * _s24 - _tmp117 * _s26 + _tmp117 * _s27) + _e_2_0 * (_tmp165 * _tmp166 * _tmp117 - _tmp117 * _s25) + _e_3_0 * (_Phi_2_2 * _s25 - _tmp165 * _tmp166 * _Phi_2_2))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp70*_uu_1_0 + _tmp78*_uu_2_0 + _tmp80*_uu_3_0
    _Mu_1_0 = _tmp70*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp82*_uu_2_0 + _tmp83*_uu_3_0
    _Mu_2_0 = _tmp78*_uu_0_0 + _tmp82*_uu_1_0 + _tmp139*_uu_2_0 + _tmp142*_uu_3_0
    _Mu_3_0 = _tmp80*_uu_0_0 + _tmp83*_uu_1_0 + _tmp142*_uu_2_0 + _tmp75*_uu_3_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _task_linearizing_torque_rows(_q, _eta, _v, _p):
    """task_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp157 = 2*_tmp4
    _tmp107 = _tmp157*l
    _tmp108 = _tmp107*_tmp3
    _tmp158 = (1/2)*r
    _tmp8 = _tmp158*(_tmp0 + _tmp108)
    _tmp110 = _tmp0*_tmp107
    _tmp11 = _tmp158*(_tmp110 + _tmp3)
    _tmp12 = phi + th1
    _tmp14 = _tmp12 + th2
    _tmp111 = l1*np.sin(_tmp12)
    _tmp112 = l2*np.sin(_tmp14)
    _tmp113 = _tmp111 + _tmp112
    _tmp114 = _tmp4*r
    _tmp16 = _tmp113*_tmp114
    _tmp115 = l1*np.cos(_tmp12)
    _tmp116 = l2*np.cos(_tmp14)
    _tmp117 = _tmp115 + _tmp116
    _tmp19 = _tmp114*_tmp117
    _tmp20 = theta_l_dot**2
    _tmp21 = theta_r_dot**2
    _tmp22 = _tmp20 - _tmp21
    _tmp23 = r**2
    _tmp26 = 1/b**2
    _tmp159 = theta_l_dot*theta_r_dot
    _tmp160 = 2*_tmp159
    _tmp118 = _tmp20 - _tmp160 + _tmp21
    _tmp119 = _tmp23*_tmp26
    _tmp120 = _tmp119*l
    _tmp29 = -_tmp118*_tmp120
    _tmp121 = _tmp23*_tmp4
    _tmp122 = (1/2)*_tmp121*_tmp22
    _tmp30 = _tmp0*_tmp29 + _tmp122*_tmp3
    _tmp31 = _tmp29 * _tmp3 - _tmp0 * _tmp122
    _tmp32 = th1_dot**2
    _tmp123 = theta_l_dot - theta_r_dot
    _tmp161 = _tmp114*_tmp123
    _tmp38 = _tmp118*_tmp119 - 2*_tmp161*th1_dot + _tmp32
    _tmp40 = th2_dot**2
    _tmp162 = 2*th2_dot
    _tmp125 = _tmp40 - _tmp162 * (_tmp161 - th1_dot)
    _tmp44 = -_tmp125 - _tmp38
    _tmp45 = np.sin(th1)
    _tmp126 = l1*m2
    _tmp47 = _tmp126 + lc1*m1
    _tmp50 = th1 + th2
    _tmp51 = np.sin(_tmp50)
    _tmp127 = l**2
    _tmp128 = lc1**2
    _tmp129 = l1**2
    _tmp130 = lc2**2
    _tmp59 = _tmp26*(J0 + J1 + J2 + d0**2*m0 + m1*(_tmp127 + _tmp128) + m2*(_tmp127 + _tmp129 + _tmp130))
    _tmp61 = np.cos(_tmp50)
    _tmp131 = _tmp126*lc2
    _tmp132 = _tmp131*np.cos(th2)
    _tmp133 = _tmp47*np.cos(th1)
    _tmp134 = lc2*m2
    _tmp135 = _tmp133 + _tmp134*_tmp61
    _tmp68 = 2*_tmp119*(_tmp132 + _tmp135*l)
    _tmp136 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp69 = _tmp23*(_tmp136 + _tmp59) + _tmp68
    _tmp70 = _tmp23*(_tmp136 - _tmp59) - _tmp68
    _tmp137 = _tmp107*_tmp61
    _tmp138 = _tmp134*_tmp158
    _tmp74 = _tmp138*(_tmp137 + _tmp51)
    _tmp75 = J2 + _tmp130*m2
    _tmp76 = J1 + _tmp128*m1 + _tmp129*m2 + _tmp75
    _tmp139 = 2*_tmp132 + _tmp76
    _tmp77 = _tmp114*(_tmp133*l + _tmp139)
    _tmp140 = _tmp45*_tmp47
    _tmp141 = _tmp140*_tmp158
    _tmp78 = -_tmp141 - _tmp74 - _tmp77
    _tmp142 = _tmp132 + _tmp75
    _tmp79 = _tmp114*_tmp142
    _tmp80 = -_tmp74 - _tmp79
    _tmp81 = _tmp138*(_tmp137 - _tmp51)
    _tmp82 = _tmp77 - _tmp141 + _tmp81
    _tmp83 = _tmp79 + _tmp81
    _tmp87 = np.sin(th2)
    _tmp143 = _tmp87*l1
    _tmp144 = _tmp143 + _tmp51*l
    _tmp89 = _tmp144*_tmp157
    _tmp90 = _tmp89 - _tmp61
    _tmp98 = d0 * m0 + l * (m1 + m2) + _tmp135
    _tmp145 = _tmp134*_tmp51 + _tmp140
    _tmp146 = _tmp107*_tmp145
    _tmp99 = _tmp135 - _tmp146
    _tmp103 = _tmp61 + _tmp89
    _tmp105 = _tmp135 + _tmp146
    _tmp147 = _tmp0 - _tmp108
    _tmp148 = _tmp3 - _tmp110
    _tmp149 = _tmp121*_tmp145
    _tmp151 = _tmp119*_tmp98
    _tmp152 = _tmp162*th1_dot + _tmp40
    _tmp153 = _tmp134*_tmp90
    _tmp154 = _tmp131*_tmp87
    _tmp156 = 4*r
    _tmp163 = _tmp123*_tmp156
    _tmp165 = _tmp147*_tmp158
    _tmp166 = _tmp148*_tmp158
    _Phi_2_0 = _tmp16 + _tmp8
    _Phi_2_1 = _tmp165 - _tmp16
    _Phi_2_2 = -_tmp113
    _Phi_2_3 = -_tmp112
    _Phi_3_0 = _tmp166 - _tmp19
    _Phi_3_1 = _tmp11 + _tmp19
    _drift_2_0 = _tmp116 * _tmp44 - _tmp115 * _tmp38 + _tmp30
    _drift_3_0 = _tmp112 * _tmp44 - _tmp111 * _tmp38 + _tmp31
    _Mr_0_0 = _tmp149 + _tmp69
    _Mr_1_1 = _tmp69 - _tmp149
    _Vr_0_0 = r * (_tmp151 * (_tmp159 - _tmp21) + 1 / 2 * _tmp152 * _tmp153 + _tmp161 * (_tmp99 * th1_dot - _tmp153 * th2_dot) - 1 / 2 * _tmp32 * _tmp99)
    _Vr_1_0 = r * (-1 / 2 * _tmp134 * _tmp103 * _tmp125 + 1 / 2 * _tmp105 * (_tmp157 * r * _tmp123 * th1_dot - _tmp32) + _tmp151 * (_tmp159 - _tmp20))
    _Vr_2_0 = -_tmp120*_tmp145*_tmp160 - _tmp152*_tmp154 + (1/2)*_tmp4*(_tmp154*_tmp163*th2_dot + _tmp23*(_tmp105*_tmp21 - _tmp20*_tmp99))
    _Vr_3_0 = _tmp134 * (_tmp143 * _tmp32 - _tmp119 * _tmp144 * _tmp160 + 1 / 2 * _tmp4 * (_tmp23 * (_tmp103 * _tmp21 + _tmp20 * _tmp90) - _tmp143 * _tmp163 * th1_dot))
    _e_0_0 = _v[0] - _tmp30
    _e_1_0 = _v[1] - _tmp31
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _s0 = _Phi_2_2*_tmp116
    _s3 = _Phi_2_3*_tmp117
    _s6 = _tmp11 * _s0 - _tmp11 * _s3
    _s7 = _tmp166 * _Phi_2_3 * _tmp117 - _tmp166 * _s0
    _s8 = _tmp166*_Phi_2_1
    _s9 = _tmp11*_Phi_3_0
    _s11 = _tmp166*_Phi_3_1
    _s12 = _tmp11*_Phi_2_0
    _s14 = _Phi_2_3 * _s9 - _Phi_2_3 * _s11 - _tmp116 * _s12 + _tmp116 * _s8
    _s15 = _tmp166 * _Phi_2_2 * _Phi_3_1 + _tmp11 * _Phi_2_0 * _tmp117 - _Phi_2_2 * _s9 - _tmp117 * _s8
    _s22 = _tmp8*_tmp116
    _s23 = _tmp165*_Phi_3_0
    _s24 = _tmp8*_Phi_3_1
    _s25 = _tmp8*_tmp11
    _s26 = _tmp165*_Phi_2_0
    _s27 = _tmp8*_Phi_2_1
    _det = _tmp8 * _s6 + _tmp165 * _s7
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_e_0_0 * _s6 + _e_1_0 * (_tmp165 * _Phi_2_3 * _tmp117 - _tmp165 * _s0))
    _uu_1_0 = _inv * (_e_0_0 * _s7 + _e_1_0 * (_tmp8 * _s0 - _tmp8 * _s3))
    _uu_2_0 = _inv * (_e_0_0 * _s14 + _e_1_0 * (_tmp8 * _Phi_2_3 * _Phi_3_1 + _tmp165 * _Phi_2_0 * _tmp116 - _Phi_2_1 * _s22 - _Phi_2_3 * _s23) + _e_2_0 * (_tmp11 * _s22 - _tmp165 * _tmp166 * _tmp116) + _e_3_0 * (_tmp165 * _tmp166 * _Phi_2_3 - _Phi_2_3 * _s25))
    _uu_3_0 = _inv * (_e_0_0 * _s15 + _e_1_0 * (_Phi_2_2 * _s23 - _Phi_2_2 * _s24 - _tmp117 * _s26 + _tmp117 * _s27) + _e_2_0 * (_tmp165 * _tmp166 * _tmp117 - _tmp117 * _s25) + _e_3_0 * (_Phi_2_2 * _s25 - _tmp165 * _tmp166 * _Phi_2_2))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp70*_uu_1_0 + _tmp78*_uu_2_0 + _tmp80*_uu_3_0
    _Mu_1_0 = _tmp70*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp82*_uu_2_0 + _tmp83*_uu_3_0
    _Mu_2_0 = _tmp78*_uu_0_0 + _tmp82*_uu_1_0 + _tmp139*_uu_2_0 + _tmp142*_uu_3_0
    _Mu_3_0 = _tmp80*_uu_0_0 + _tmp83*_uu_1_0 + _tmp142*_uu_2_0 + _tmp75*_uu_3_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_LINEARIZING_TORQUE_PACK = struct.Struct("4d").pack_into


def task_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task).

    Returns shape (..., 4). Operations after CSE: 244.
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
            return _batched(_task_linearizing_torque_rows, (_q, _eta, _v, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
        _TASK_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _TASK_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _task_operational_mass_constants(_p):
    """The terms of task_operational_mass that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp1 = (1/2)*r
    _tmp4 = 1.0/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp20 = l1*m2
    _tmp21 = _tmp20 + lc1*m1
    _tmp23 = (r*r)
    _tmp24 = _tmp23*_tmp4
    _tmp27 = lc2*m2
    _tmp30 = 1.0/(b*b)
    _tmp31 = _tmp30*(l*l)
    _tmp32 = (lc1*lc1)*m1
    _tmp33 = (l1*l1)*m2
    _tmp34 = (lc2*lc2)*m2
    _tmp61 = J2 + _tmp34
    _tmp62 = J1 + _tmp32 + _tmp33
    _tmp67 = _tmp61 + _tmp62
    _tmp35 = _tmp30*(J0 + _tmp67 + (d0*d0)*m0) + _tmp31*(m1 + m2)
    _tmp37 = _tmp23*_tmp30
    _tmp38 = 2.0*_tmp37*l
    _k0 = _tmp20 * lc2
    _tmp63 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _k1 = _tmp23 * (_tmp35 + _tmp63)
    _k2 = _tmp23 * (_tmp63 - _tmp35)
    _k3 = 1 / 2 * r
    return (_tmp1, _tmp4, _tmp5, _tmp6, _tmp20, _tmp21, _tmp23, _tmp24, _tmp27, _tmp30, _tmp31, _tmp32, _tmp33, _tmp34, _tmp61, _tmp62, _tmp67, _tmp35, _tmp37, _tmp38, _k0, _tmp63, _k1, _k2, _k3,)


#: (p, _task_operational_mass_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OPERATIONAL_MASS_CONSTANTS = [(None, (), None)]


def _task_operational_mass_single(_q, _p):
    """task_operational_mass for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, _, = _p
    _c = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OPERATIONAL_MASS_CONSTANTS[0] = (_p[:], _task_operational_mass_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _tmp6, _tmp20, _tmp21, _tmp23, _tmp24, _tmp27, _tmp30, _tmp31, _tmp32, _tmp33, _tmp34, _tmp61, _tmp62, _tmp67, _tmp35, _tmp37, _tmp38, _k0, _tmp63, _k1, _k2, _k3, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
    _tmp11 = phi + th1
    _tmp12 = l1*math.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*math.sin(_tmp13)
    _tmp59 = _tmp12 + _tmp14
    _tmp15 = _tmp5*_tmp59
    _tmp16 = l1*math.cos(_tmp11)
    _tmp17 = l2*math.cos(_tmp13)
    _tmp60 = _tmp16 + _tmp17
    _tmp18 = _tmp5*_tmp60
    _tmp19 = _tmp10 + _tmp9
    _tmp22 = _tmp21*math.sin(th1)
    _tmp25 = _tmp22*_tmp24
    _tmp26 = th1 + th2
    _tmp28 = _tmp27*math.sin(_tmp26)
    _tmp29 = _tmp24*_tmp28
    _tmp36 = _tmp21*math.cos(th1)
    _tmp39 = _tmp27*math.cos(_tmp26)
    _tmp40 = _k0 * math.cos(th2)
    _tmp41 = 2.0*_tmp40
    _tmp42 = _tmp37*_tmp41 + _tmp38*(_tmp36 + _tmp39)
    _tmp43 = _k1 + _tmp42
    _tmp44 = _k2 - _tmp42
    _tmp45 = _tmp1*_tmp22
    _tmp46 = _tmp1*_tmp28
    _tmp47 = _tmp39*_tmp6
    _tmp48 = _tmp46 + _tmp47
    _tmp64 = _tmp41 + _tmp67
    _tmp51 = _tmp36*_tmp6 + _tmp5*_tmp64
    _tmp52 = -_tmp45 - _tmp48 - _tmp51
    _tmp65 = _tmp40 + _tmp61
    _tmp53 = _tmp5*_tmp65
    _tmp54 = -_tmp48 - _tmp53
    _tmp55 = _tmp47 - _tmp46
    _tmp56 = _tmp51 - _tmp45 + _tmp55
    _tmp57 = _tmp53 + _tmp55
    _tmp66 = _tmp25 + _tmp29
    _JT_0_1 = _tmp9 - _tmp10
    _JT_0_2 = _tmp15 + _tmp8
    _JT_0_3 = -_tmp10 - _tmp18 + _k3 * _tmp3
    _JT_1_0 = _tmp2 - _tmp7
    _JT_1_2 = _k3 * _tmp0 - _tmp15 - _tmp7
    _JT_1_3 = _tmp18 + _tmp19
    _JT_2_2 = -_tmp59
    _JT_3_2 = -_tmp14
    _Mr_0_0 = _tmp43 + _tmp66
    _Mr_1_1 = _tmp43 - _tmp66
    _s0 = _JT_2_2*_tmp17
    _s1 = _JT_1_2*_tmp60
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp60*_JT_3_2
    _s4 = _JT_1_2*_tmp17
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _JT_1_0 * _tmp60 * _JT_3_2 - _JT_1_0 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _JT_0_1 * _tmp60 * _JT_3_2 - _JT_0_1 * _s0
    _s19 = _JT_0_2*_tmp17
    _s20 = _JT_0_1 * _s4 - _JT_0_1 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _JT_0_1 * _JT_1_3 * _JT_2_2 - _JT_0_1 * _s1 + _JT_0_2 * _tmp19 * _tmp60 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp60
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _JT_1_0 * _tmp17 - _JT_1_0 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _JT_1_0 * _s22 - _JT_1_0 * _s24
    _s28 = _tmp8*_tmp17
    _s32 = _tmp19 * _s28 - _JT_0_1 * _JT_1_0 * _tmp17
    _s33 = _tmp8*_tmp19
    _s35 = _JT_0_1 * _JT_1_0 * _tmp60 - _tmp60 * _s33
    _s38 = _JT_0_1 * _JT_1_0 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _JT_0_1 * _JT_1_0 * _JT_2_2
    _det = _tmp8 * _s6 + _JT_0_1 * _s7
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s6 + _tmp44*_s18 + _tmp52*_s20 + _tmp54*_s23)
    _Z_0_1 = _inv*(_tmp44*_s6 + _Mr_1_1*_s18 + _tmp56*_s20 + _tmp57*_s23)
    _Z_0_2 = _inv*(_tmp52*_s6 + _tmp56*_s18 + _tmp64*_s20 + _tmp65*_s23)
    _Z_0_3 = _inv*(_tmp54*_s6 + _tmp57*_s18 + _tmp65*_s20 + _tmp61*_s23)
    _Z_1_0 = _inv*(_Mr_0_0*_s7 + _tmp44*_s25 + _tmp52*_s26 + _tmp54*_s27)
    _Z_1_1 = _inv*(_tmp44*_s7 + _Mr_1_1*_s25 + _tmp56*_s26 + _tmp57*_s27)
    _Z_1_2 = _inv*(_tmp52*_s7 + _tmp56*_s25 + _tmp64*_s26 + _tmp65*_s27)
    _Z_1_3 = _inv*(_tmp54*_s7 + _tmp57*_s25 + _tmp65*_s26 + _tmp61*_s27)
    _Z_2_0 = _inv * (_tmp52 * _s32 + _tmp54 * _s35)
    _Z_2_1 = _inv * (_tmp56 * _s32 + _tmp57 * _s35)
    _Z_2_2 = _inv * (_tmp64 * _s32 + _tmp65 * _s35)
    _Z_2_3 = _inv * (_tmp65 * _s32 + _tmp61 * _s35)
    _Z_3_0 = _inv * (_tmp52 * _s38 + _tmp54 * _s39)
    _Z_3_1 = _inv * (_tmp56 * _s38 + _tmp57 * _s39)
    _Z_3_2 = _inv * (_tmp64 * _s38 + _tmp65 * _s39)
    _Z_3_3 = _inv * (_tmp65 * _s38 + _tmp61 * _s39)
    _s0 = _JT_2_2*_tmp17
    _s1 = _JT_1_2*_tmp60
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp60*_JT_3_2
    _s4 = _JT_1_2*_tmp17
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _JT_1_0 * _tmp60 * _JT_3_2 - _JT_1_0 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _JT_0_1 * _tmp60 * _JT_3_2 - _JT_0_1 * _s0
    _s19 = _JT_0_2*_tmp17
    _s20 = _JT_0_1 * _s4 - _JT_0_1 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _JT_0_1 * _JT_1_3 * _JT_2_2 - _JT_0_1 * _s1 + _JT_0_2 * _tmp19 * _tmp60 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp60
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _JT_1_0 * _tmp17 - _JT_1_0 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _JT_1_0 * _s22 - _JT_1_0 * _s24
    _s28 = _tmp8*_tmp17
    _s32 = _tmp19 * _s28 - _JT_0_1 * _JT_1_0 * _tmp17
    _s33 = _tmp8*_tmp19
    _s35 = _JT_0_1 * _JT_1_0 * _tmp60 - _tmp60 * _s33
    _s38 = _JT_0_1 * _JT_1_0 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _JT_0_1 * _JT_1_0 * _JT_2_2
    _det = _tmp8 * _s6 + _JT_0_1 * _s7
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s6 + _Z_0_1*_s18 + _Z_0_2*_s20 + _Z_0_3*_s23)
    _Mbar_0_1 = _inv*(_Z_1_0*_s6 + _Z_1_1*_s18 + _Z_1_2*_s20 + _Z_1_3*_s23)
    _Mbar_0_2 = _inv*(_Z_2_0*_s6 + _Z_2_1*_s18 + _Z_2_2*_s20 + _Z_2_3*_s23)
    _Mbar_0_3 = _inv*(_Z_3_0*_s6 + _Z_3_1*_s18 + _Z_3_2*_s20 + _Z_3_3*_s23)
    _Mbar_1_0 = _inv*(_Z_0_0*_s7 + _Z_0_1*_s25 + _Z_0_2*_s26 + _Z_0_3*_s27)
    _Mbar_1_1 = _inv*(_Z_1_0*_s7 + _Z_1_1*_s25 + _Z_1_2*_s26 + _Z_1_3*_s27)
    _Mbar_1_2 = _inv*(_Z_2_0*_s7 + _Z_2_1*_s25 + _Z_2_2*_s26 + _Z_2_3*_s27)
    _Mbar_1_3 = _inv*(_Z_3_0*_s7 + _Z_3_1*_s25 + _Z_3_2*_s26 + _Z_3_3*_s27)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s32 + _Z_0_3 * _s35)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s32 + _Z_1_3 * _s35)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s32 + _Z_2_3 * _s35)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s32 + _Z_3_3 * _s35)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s38 + _Z_0_3 * _s39)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s38 + _Z_1_3 * _s39)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s38 + _Z_2_3 * _s39)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s38 + _Z_3_3 * _s39)
    return [_Mbar_0_0, _Mbar_0_1, _Mbar_0_2, _Mbar_0_3, _Mbar_1_0, _Mbar_1_1, _Mbar_1_2, _Mbar_1_3, _Mbar_2_0, _Mbar_2_1, _Mbar_2_2, _Mbar_2_3, _Mbar_3_0, _Mbar_3_1, _Mbar_3_2, _Mbar_3_3]


def _task_operational_mass_rows(_q, _p):
    """task_operational_mass over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
    _tmp11 = phi + th1
    _tmp12 = l1*np.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*np.sin(_tmp13)
    _tmp59 = _tmp12 + _tmp14
    _tmp15 = _tmp5*_tmp59
    _tmp16 = l1*np.cos(_tmp11)
    _tmp17 = l2*np.cos(_tmp13)
    _tmp60 = _tmp16 + _tmp17
    _tmp18 = _tmp5*_tmp60
    _tmp19 = _tmp10 + _tmp9
    _tmp20 = l1*m2
    _tmp21 = _tmp20 + lc1*m1
    _tmp22 = _tmp21*np.sin(th1)
    _tmp23 = r**2
    _tmp24 = _tmp23*_tmp4
    _tmp25 = _tmp22*_tmp24
    _tmp26 = th1 + th2
    _tmp27 = lc2*m2
    _tmp28 = _tmp27*np.sin(_tmp26)
    _tmp29 = _tmp24*_tmp28
    _tmp30 = 1/b**2
    _tmp31 = _tmp30*l**2
    _tmp32 = lc1**2*m1
    _tmp33 = l1**2*m2
    _tmp34 = lc2**2*m2
    _tmp61 = J2 + _tmp34
    _tmp62 = J1 + _tmp32 + _tmp33
    _tmp67 = _tmp61 + _tmp62
    _tmp35 = _tmp30*(J0 + _tmp67 + d0**2*m0) + _tmp31*(m1 + m2)
    _tmp36 = _tmp21*np.cos(th1)
    _tmp37 = _tmp23*_tmp30
    _tmp38 = 2*_tmp37*l
    _tmp39 = _tmp27*np.cos(_tmp26)
    _tmp40 = _tmp20*lc2*np.cos(th2)
    _tmp41 = 2*_tmp40
    _tmp42 = _tmp37*_tmp41 + _tmp38*(_tmp36 + _tmp39)
    _tmp63 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp43 = _tmp23*(_tmp35 + _tmp63) + _tmp42
    _tmp44 = _tmp23 * (_tmp63 - _tmp35) - _tmp42
    _tmp45 = _tmp1*_tmp22
    _tmp46 = _tmp1*_tmp28
    _tmp47 = _tmp39*_tmp6
    _tmp48 = _tmp46 + _tmp47
    _tmp64 = _tmp41 + _tmp67
    _tmp51 = _tmp36*_tmp6 + _tmp5*_tmp64
    _tmp52 = -_tmp45 - _tmp48 - _tmp51
    _tmp65 = _tmp40 + _tmp61
    _tmp53 = _tmp5*_tmp65
    _tmp54 = -_tmp48 - _tmp53
    _tmp55 = _tmp47 - _tmp46
    _tmp56 = _tmp51 - _tmp45 + _tmp55
    _tmp57 = _tmp53 + _tmp55
    _tmp66 = _tmp25 + _tmp29
    _JT_0_1 = _tmp9 - _tmp10
    _JT_0_2 = _tmp15 + _tmp8
    _JT_0_3 = -_tmp10 - _tmp18 + 1 / 2 * r * _tmp3
    _JT_1_0 = _tmp2 - _tmp7
    _JT_1_2 = 1 / 2 * r * _tmp0 - _tmp15 - _tmp7
    _JT_1_3 = _tmp18 + _tmp19
    _JT_2_2 = -_tmp59
    _JT_3_2 = -_tmp14
    _Mr_0_0 = _tmp43 + _tmp66
    _Mr_1_1 = _tmp43 - _tmp66
    _s0 = _JT_2_2*_tmp17
    _s1 = _JT_1_2*_tmp60
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp60*_JT_3_2
    _s4 = _JT_1_2*_tmp17
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _JT_1_0 * _tmp60 * _JT_3_2 - _JT_1_0 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _JT_0_1 * _tmp60 * _JT_3_2 - _JT_0_1 * _s0
    _s19 = _JT_0_2*_tmp17
    _s20 = _JT_0_1 * _s4 - _JT_0_1 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _JT_0_1 * _JT_1_3 * _JT_2_2 - _JT_0_1 * _s1 + _JT_0_2 * _tmp19 * _tmp60 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp60
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _JT_1_0 * _tmp17 - _JT_1_0 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _JT_1_0 * _s22 - _JT_1_0 * _s24
    _s28 = _tmp8*_tmp17
    _s32 = _tmp19 * _s28 - _JT_0_1 * _JT_1_0 * _tmp17
    _s33 = _tmp8*_tmp19
    _s35 = _JT_0_1 * _JT_1_0 * _tmp60 - _tmp60 * _s33
    _s38 = _JT_0_1 * _JT_1_0 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _JT_0_1 * _JT_1_0 * _JT_2_2
    _det = _tmp8 * _s6 + _JT_0_1 * _s7
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s6 + _tmp44*_s18 + _tmp52*_s20 + _tmp54*_s23)
    _Z_0_1 = _inv*(_tmp44*_s6 + _Mr_1_1*_s18 + _tmp56*_s20 + _tmp57*_s23)
    _Z_0_2 = _inv*(_tmp52*_s6 + _tmp56*_s18 + _tmp64*_s20 + _tmp65*_s23)
    _Z_0_3 = _inv*(_tmp54*_s6 + _tmp57*_s18 + _tmp65*_s20 + _tmp61*_s23)
    _Z_1_0 = _inv*(_Mr_0_0*_s7 + _tmp44*_s25 + _tmp52*_s26 + _tmp54*_s27)
    _Z_1_1 = _inv*(_tmp44*_s7 + _Mr_1_1*_s25 + _tmp56*_s26 + _tmp57*_s27)
    _Z_1_2 = _inv*(_tmp52*_s7 + _tmp56*_s25 + _tmp64*_s26 + _tmp65*_s27)
    _Z_1_3 = _inv*(_tmp54*_s7 + _tmp57*_s25 + _tmp65*_s26 + _tmp61*_s27)
    _Z_2_0 = _inv * (_tmp52 * _s32 + _tmp54 * _s35)
    _Z_2_1 = _inv * (_tmp56 * _s32 + _tmp57 * _s35)
    _Z_2_2 = _inv * (_tmp64 * _s32 + _tmp65 * _s35)
    _Z_2_3 = _inv * (_tmp65 * _s32 + _tmp61 * _s35)
    _Z_3_0 = _inv * (_tmp52 * _s38 + _tmp54 * _s39)
    _Z_3_1 = _inv * (_tmp56 * _s38 + _tmp57 * _s39)
    _Z_3_2 = _inv * (_tmp64 * _s38 + _tmp65 * _s39)
    _Z_3_3 = _inv * (_tmp65 * _s38 + _tmp61 * _s39)
    _s0 = _JT_2_2*_tmp17
    _s1 = _JT_1_2*_tmp60
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp60*_JT_3_2
    _s4 = _JT_1_2*_tmp17
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _JT_1_0 * _tmp60 * _JT_3_2 - _JT_1_0 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _JT_0_1 * _tmp60 * _JT_3_2 - _JT_0_1 * _s0
    _s19 = _JT_0_2*_tmp17
    _s20 = _JT_0_1 * _s4 - _JT_0_1 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _JT_0_1 * _JT_1_3 * _JT_2_2 - _JT_0_1 * _s1 + _JT_0_2 * _tmp19 * _tmp60 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp60
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _JT_1_0 * _tmp17 - _JT_1_0 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _JT_1_0 * _s22 - _JT_1_0 * _s24
    _s28 = _tmp8*_tmp17
    _s32 = _tmp19 * _s28 - _JT_0_1 * _JT_1_0 * _tmp17
    _s33 = _tmp8*_tmp19
    _s35 = _JT_0_1 * _JT_1_0 * _tmp60 - _tmp60 * _s33
    _s38 = _JT_0_1 * _JT_1_0 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _JT_0_1 * _JT_1_0 * _JT_2_2
    _det = _tmp8 * _s6 + _JT_0_1 * _s7
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s6 + _Z_0_1*_s18 + _Z_0_2*_s20 + _Z_0_3*_s23)
    _Mbar_0_1 = _inv*(_Z_1_0*_s6 + _Z_1_1*_s18 + _Z_1_2*_s20 + _Z_1_3*_s23)
    _Mbar_0_2 = _inv*(_Z_2_0*_s6 + _Z_2_1*_s18 + _Z_2_2*_s20 + _Z_2_3*_s23)
    _Mbar_0_3 = _inv*(_Z_3_0*_s6 + _Z_3_1*_s18 + _Z_3_2*_s20 + _Z_3_3*_s23)
    _Mbar_1_0 = _inv*(_Z_0_0*_s7 + _Z_0_1*_s25 + _Z_0_2*_s26 + _Z_0_3*_s27)
    _Mbar_1_1 = _inv*(_Z_1_0*_s7 + _Z_1_1*_s25 + _Z_1_2*_s26 + _Z_1_3*_s27)
    _Mbar_1_2 = _inv*(_Z_2_0*_s7 + _Z_2_1*_s25 + _Z_2_2*_s26 + _Z_2_3*_s27)
    _Mbar_1_3 = _inv*(_Z_3_0*_s7 + _Z_3_1*_s25 + _Z_3_2*_s26 + _Z_3_3*_s27)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s32 + _Z_0_3 * _s35)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s32 + _Z_1_3 * _s35)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s32 + _Z_2_3 * _s35)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s32 + _Z_3_3 * _s35)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s38 + _Z_0_3 * _s39)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s38 + _Z_1_3 * _s39)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s38 + _Z_2_3 * _s39)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s38 + _Z_3_3 * _s39)
    return [_Mbar_0_0, _Mbar_0_1, _Mbar_0_2, _Mbar_0_3, _Mbar_1_0, _Mbar_1_1, _Mbar_1_2, _Mbar_1_3, _Mbar_2_0, _Mbar_2_1, _Mbar_2_2, _Mbar_2_3, _Mbar_3_0, _Mbar_3_1, _Mbar_3_2, _Mbar_3_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OPERATIONAL_MASS_PACK = struct.Struct("16d").pack_into


def task_operational_mass(q, p):
    r"""Mbar = J^-T M' J^-1 (task, eq. 24).

    Returns shape (..., 4, 4). Operations after CSE: 123.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_task_operational_mass_rows, (_q, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_operational_mass_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_operational_mass_rows, (_q[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
        _TASK_OPERATIONAL_MASS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _TASK_OPERATIONAL_MASS_PACK(_out, 0, *_res)
    return _out


def _task_operational_bias_constants(_p):
    """The terms of task_operational_bias that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp4 = 1.0/b
    _tmp107 = 2.0*_tmp4
    _tmp108 = _tmp107*l
    _tmp162 = (1/2)*r
    _tmp114 = _tmp4*r
    _tmp119 = l1*m2
    _tmp22 = _tmp119 + lc1*m1
    _tmp24 = (r*r)
    _tmp32 = 1.0/(b*b)
    _tmp120 = (l*l)
    _tmp121 = (lc1*lc1)
    _tmp122 = (l1*l1)
    _tmp123 = (lc2*lc2)
    _tmp37 = _tmp32*(J0 + J1 + J2 + (d0*d0)*m0 + m1*(_tmp120 + _tmp121) + m2*(_tmp120 + _tmp122 + _tmp123))
    _tmp124 = _tmp119*lc2
    _tmp127 = lc2*m2
    _tmp129 = _tmp24*_tmp32
    _k0 = 2.0 * _tmp129
    _tmp130 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _k1 = _tmp24 * (_tmp130 + _tmp37)
    _k2 = _tmp24 * (_tmp130 - _tmp37)
    _tmp131 = _tmp127*_tmp162
    _tmp55 = J2 + _tmp123*m2
    _tmp56 = J1 + _tmp121*m1 + _tmp122*m2 + _tmp55
    _k3 = 2.0 * _tmp4 * l
    _k4 = d0 * m0 + l * (m1 + m2)
    _tmp141 = _tmp129*l
    _tmp142 = _tmp24*_tmp4
    _k5 = 1 / 2 * _tmp142
    _k6 = 2.0 * _tmp114
    _tmp161 = 4.0*r
    _k7 = 1 / 2 * _tmp4
    return (_tmp4, _tmp107, _tmp108, _tmp162, _tmp114, _tmp119, _tmp22, _tmp24, _tmp32, _tmp120, _tmp121, _tmp122, _tmp123, _tmp37, _tmp124, _tmp127, _tmp129, _k0, _tmp130, _k1, _k2, _tmp131, _tmp55, _tmp56, _k3, _k4, _tmp141, _tmp142, _k5, _k6, _tmp161, _k7,)


#: (p, _task_operational_bias_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OPERATIONAL_BIAS_CONSTANTS = [(None, (), None)]


def _task_operational_bias_single(_q, _eta, _p):
    """task_operational_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, r, _, = _p
    _c = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OPERATIONAL_BIAS_CONSTANTS[0] = (_p[:], _task_operational_bias_constants(_p), None)
    _tmp4, _tmp107, _tmp108, _tmp162, _tmp114, _tmp119, _tmp22, _tmp24, _tmp32, _tmp120, _tmp121, _tmp122, _tmp123, _tmp37, _tmp124, _tmp127, _tmp129, _k0, _tmp130, _k1, _k2, _tmp131, _tmp55, _tmp56, _k3, _k4, _tmp141, _tmp142, _k5, _k6, _tmp161, _k7, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp109 = _tmp108*_tmp3
    _tmp8 = _tmp162*(_tmp0 + _tmp109)
    _tmp11 = phi + th1
    _tmp13 = _tmp11 + th2
    _tmp111 = l1*math.sin(_tmp11)
    _tmp112 = l2*math.sin(_tmp13)
    _tmp113 = _tmp111 + _tmp112
    _tmp15 = _tmp113*_tmp114
    _tmp115 = l1*math.cos(_tmp11)
    _tmp116 = l2*math.cos(_tmp13)
    _tmp117 = _tmp115 + _tmp116
    _tmp18 = _tmp114*_tmp117
    _tmp118 = _tmp0*_tmp108
    _tmp19 = _tmp162*(_tmp118 + _tmp3)
    _tmp20 = math.sin(th1)
    _tmp27 = th1 + th2
    _tmp28 = math.sin(_tmp27)
    _tmp41 = math.cos(_tmp27)
    _tmp125 = _tmp124*math.cos(th2)
    _tmp126 = _tmp22*math.cos(th1)
    _tmp128 = _tmp126 + _tmp127*_tmp41
    _tmp48 = _k0 * (_tmp125 + _tmp128 * l)
    _tmp49 = _k1 + _tmp48
    _tmp50 = _k2 - _tmp48
    _tmp54 = _tmp131*(_tmp108*_tmp41 + _tmp28)
    _tmp132 = 2.0*_tmp125 + _tmp56
    _tmp57 = _tmp114*(_tmp126*l + _tmp132)
    _tmp133 = _tmp20*_tmp22
    _tmp134 = _tmp133*_tmp162
    _tmp58 = -_tmp134 - _tmp54 - _tmp57
    _tmp135 = _tmp125 + _tmp55
    _tmp59 = _tmp114*_tmp135
    _tmp60 = -_tmp54 - _tmp59
    _tmp61 = _tmp131 * (_k3 * _tmp41 - _tmp28)
    _tmp62 = _tmp57 - _tmp134 + _tmp61
    _tmp63 = _tmp59 + _tmp61
    _tmp68 = math.sin(th2)
    _tmp136 = _tmp68*l1
    _tmp137 = _tmp136 + _tmp28*l
    _tmp70 = _tmp107*_tmp137
    _tmp71 = _tmp70 - _tmp41
    _tmp73 = (th2_dot*th2_dot)
    _tmp78 = _k4 + _tmp128
    _tmp80 = (theta_r_dot*theta_r_dot)
    _tmp138 = _tmp127*_tmp28 + _tmp133
    _tmp139 = _tmp108*_tmp138
    _tmp82 = _tmp128 - _tmp139
    _tmp84 = (th1_dot*th1_dot)
    _tmp89 = _tmp41 + _tmp70
    _tmp91 = (theta_l_dot*theta_l_dot)
    _tmp93 = _tmp128 + _tmp139
    _tmp100 = _tmp91 - _tmp80
    _tmp163 = theta_l_dot*theta_r_dot
    _tmp164 = 2.0*_tmp163
    _tmp140 = _tmp80 - _tmp164 + _tmp91
    _tmp101 = -_tmp140*_tmp141
    _tmp143 = _k5 * _tmp100
    _tmp102 = _tmp0*_tmp101 + _tmp143*_tmp3
    _tmp103 = _tmp101 * _tmp3 - _tmp0 * _tmp143
    _tmp144 = theta_l_dot - theta_r_dot
    _tmp165 = _tmp144*th1_dot
    _tmp104 = _tmp129 * _tmp140 - _k6 * _tmp165 + _tmp84
    _tmp106 = -_tmp104 - _tmp73 + 2.0*th2_dot*(_tmp114*_tmp144 - th1_dot)
    _tmp147 = _tmp3 - _tmp118
    _tmp148 = _tmp0 - _tmp109
    _tmp149 = _tmp138*_tmp142
    _tmp150 = (1/2)*_tmp84
    _tmp152 = _tmp129*_tmp78
    _tmp153 = _tmp127*_tmp71
    _tmp154 = _tmp73 + 2.0*th1_dot*th2_dot
    _tmp155 = (1/2)*_tmp154
    _tmp157 = _tmp127*_tmp89
    _tmp166 = _tmp144*th2_dot
    _tmp159 = _tmp124*_tmp68
    _tmp168 = _tmp147*_tmp162
    _tmp169 = _tmp148*_tmp162
    _JT_0_2 = _tmp15 + _tmp8
    _JT_0_3 = _tmp168 - _tmp18
    _JT_1_2 = _tmp169 - _tmp15
    _JT_1_3 = _tmp18 + _tmp19
    _JT_2_2 = -_tmp113
    _JT_3_2 = -_tmp112
    _Mr_0_0 = _tmp149 + _tmp49
    _Mr_1_1 = _tmp49 - _tmp149
    _Vr_0_0 = r * (_tmp114 * (_tmp165 * _tmp82 - _tmp153 * _tmp166) - _tmp150 * _tmp82 + _tmp152 * (_tmp163 - _tmp80) + _tmp153 * _tmp155)
    _Vr_1_0 = r*(_tmp114*(_tmp157*_tmp166 + _tmp165*_tmp93) - _tmp150*_tmp93 + _tmp152*(_tmp163 - _tmp91) - _tmp155*_tmp157)
    _Vr_2_0 = -_tmp138 * _tmp141 * _tmp164 - _tmp154 * _tmp159 + _k7 * (_tmp159 * _tmp161 * _tmp166 + _tmp24 * (_tmp80 * _tmp93 - _tmp82 * _tmp91))
    _Vr_3_0 = _tmp127 * (_tmp136 * _tmp84 - _tmp129 * _tmp137 * _tmp164 + _k7 * (_tmp24 * (_tmp71 * _tmp91 + _tmp80 * _tmp89) - _tmp136 * _tmp161 * _tmp165))
    _Jdv_2_0 = _tmp102 - _tmp104*_tmp115 + _tmp106*_tmp116
    _Jdv_3_0 = _tmp103 - _tmp104*_tmp111 + _tmp106*_tmp112
    _s0 = _JT_2_2*_tmp116
    _s1 = _JT_1_2*_tmp117
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp117*_JT_3_2
    _s4 = _JT_1_2*_tmp116
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _tmp169 * _tmp117 * _JT_3_2 - _tmp169 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _tmp168 * _tmp117 * _JT_3_2 - _tmp168 * _s0
    _s19 = _JT_0_2*_tmp116
    _s20 = _tmp168 * _s4 - _tmp168 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s21 = _JT_0_2*_JT_1_3
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _tmp168 * _JT_1_3 * _JT_2_2 - _tmp168 * _s1 + _JT_0_2 * _tmp19 * _tmp117 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp117
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _tmp169 * _tmp116 - _tmp169 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _tmp169 * _s22 - _tmp169 * _s24
    _s28 = _tmp8*_tmp116
    _s32 = _tmp19 * _s28 - _tmp168 * _tmp169 * _tmp116
    _s33 = _tmp8*_tmp19
    _s35 = _tmp168 * _tmp169 * _tmp117 - _tmp117 * _s33
    _s38 = _tmp168 * _tmp169 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _tmp168 * _tmp169 * _JT_2_2
    _det = _tmp8 * _s6 + _tmp168 * _s7
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s6 + _tmp50*_s18 + _tmp58*_s20 + _tmp60*_s23)
    _Z_0_1 = _inv*(_tmp50*_s6 + _Mr_1_1*_s18 + _tmp62*_s20 + _tmp63*_s23)
    _Z_0_2 = _inv*(_tmp58*_s6 + _tmp62*_s18 + _tmp132*_s20 + _tmp135*_s23)
    _Z_0_3 = _inv*(_tmp60*_s6 + _tmp63*_s18 + _tmp135*_s20 + _tmp55*_s23)
    _Z_1_0 = _inv*(_Mr_0_0*_s7 + _tmp50*_s25 + _tmp58*_s26 + _tmp60*_s27)
    _Z_1_1 = _inv*(_tmp50*_s7 + _Mr_1_1*_s25 + _tmp62*_s26 + _tmp63*_s27)
    _Z_1_2 = _inv*(_tmp58*_s7 + _tmp62*_s25 + _tmp132*_s26 + _tmp135*_s27)
    _Z_1_3 = _inv*(_tmp60*_s7 + _tmp63*_s25 + _tmp135*_s26 + _tmp55*_s27)
    _Z_2_0 = _inv * (_tmp58 * _s32 + _tmp60 * _s35)
    _Z_2_1 = _inv * (_tmp62 * _s32 + _tmp63 * _s35)
    _Z_2_2 = _inv * (_tmp132 * _s32 + _tmp135 * _s35)
    _Z_2_3 = _inv * (_tmp135 * _s32 + _tmp55 * _s35)
    _Z_3_0 = _inv * (_tmp58 * _s38 + _tmp60 * _s39)
    _Z_3_1 = _inv * (_tmp62 * _s38 + _tmp63 * _s39)
    _Z_3_2 = _inv * (_tmp132 * _s38 + _tmp135 * _s39)
    _Z_3_3 = _inv * (_tmp135 * _s38 + _tmp55 * _s39)
    _s0 = _JT_2_2*_tmp116
    _s1 = _JT_1_2*_tmp117
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp117*_JT_3_2
    _s4 = _JT_1_2*_tmp116
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _tmp169 * _tmp117 * _JT_3_2 - _tmp169 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _tmp168 * _tmp117 * _JT_3_2 - _tmp168 * _s0
    _s19 = _JT_0_2*_tmp116
    _s20 = _tmp168 * _s4 - _tmp168 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s21 = _JT_0_2*_JT_1_3
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _tmp168 * _JT_1_3 * _JT_2_2 - _tmp168 * _s1 + _JT_0_2 * _tmp19 * _tmp117 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp117
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _tmp169 * _tmp116 - _tmp169 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _tmp169 * _s22 - _tmp169 * _s24
    _s28 = _tmp8*_tmp116
    _s32 = _tmp19 * _s28 - _tmp168 * _tmp169 * _tmp116
    _s33 = _tmp8*_tmp19
    _s35 = _tmp168 * _tmp169 * _tmp117 - _tmp117 * _s33
    _s38 = _tmp168 * _tmp169 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _tmp168 * _tmp169 * _JT_2_2
    _det = _tmp8 * _s6 + _tmp168 * _s7
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s6 + _Z_0_1*_s18 + _Z_0_2*_s20 + _Z_0_3*_s23)
    _Mbar_0_1 = _inv*(_Z_1_0*_s6 + _Z_1_1*_s18 + _Z_1_2*_s20 + _Z_1_3*_s23)
    _Mbar_0_2 = _inv*(_Z_2_0*_s6 + _Z_2_1*_s18 + _Z_2_2*_s20 + _Z_2_3*_s23)
    _Mbar_0_3 = _inv*(_Z_3_0*_s6 + _Z_3_1*_s18 + _Z_3_2*_s20 + _Z_3_3*_s23)
    _Mbar_1_0 = _inv*(_Z_0_0*_s7 + _Z_0_1*_s25 + _Z_0_2*_s26 + _Z_0_3*_s27)
    _Mbar_1_1 = _inv*(_Z_1_0*_s7 + _Z_1_1*_s25 + _Z_1_2*_s26 + _Z_1_3*_s27)
    _Mbar_1_2 = _inv*(_Z_2_0*_s7 + _Z_2_1*_s25 + _Z_2_2*_s26 + _Z_2_3*_s27)
    _Mbar_1_3 = _inv*(_Z_3_0*_s7 + _Z_3_1*_s25 + _Z_3_2*_s26 + _Z_3_3*_s27)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s32 + _Z_0_3 * _s35)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s32 + _Z_1_3 * _s35)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s32 + _Z_2_3 * _s35)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s32 + _Z_3_3 * _s35)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s38 + _Z_0_3 * _s39)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s38 + _Z_1_3 * _s39)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s38 + _Z_2_3 * _s39)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s38 + _Z_3_3 * _s39)
    _s0 = _JT_2_2*_tmp116
    _s1 = _JT_1_2*_tmp117
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp117*_JT_3_2
    _s4 = _JT_1_2*_tmp116
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _tmp169 * _tmp117 * _JT_3_2 - _tmp169 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _JT_0_2*_tmp116
    _s20 = _JT_0_3*_JT_2_2
    _s21 = _JT_0_2*_tmp117
    _s22 = _tmp8*_tmp116
    _s25 = _tmp8*_tmp19
    _det = _tmp8 * _s6 + _tmp168 * _s7
    _inv = 1.0/_det
    _a_0_0 = _inv * (_Vr_0_0 * _s6 + _Vr_1_0 * (_tmp168 * _tmp117 * _JT_3_2 - _tmp168 * _s0) + _Vr_2_0 * (_tmp168 * _s4 - _tmp168 * _s2 + _tmp19 * _s17 - _tmp19 * _s18) + _Vr_3_0 * (_tmp168 * _JT_1_3 * _JT_2_2 - _tmp168 * _s1 + _JT_0_2 * _tmp19 * _tmp117 - _tmp19 * _s20))
    _a_1_0 = _inv * (_Vr_0_0 * _s7 + _Vr_1_0 * (_tmp8 * _s0 - _tmp8 * _s3) + _Vr_2_0 * (_tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _tmp169 * _tmp116 - _tmp169 * _s17) + _Vr_3_0 * (_tmp8 * _s1 - _tmp8 * _s5 + _tmp169 * _s20 - _tmp169 * _s21))
    _a_2_0 = _inv * (_Vr_2_0 * (_tmp19 * _s22 - _tmp168 * _tmp169 * _tmp116) + _Vr_3_0 * (_tmp168 * _tmp169 * _tmp117 - _tmp117 * _s25))
    _a_3_0 = _inv * (_Vr_2_0 * (_tmp168 * _tmp169 * _JT_3_2 - _JT_3_2 * _s25) + _Vr_3_0 * (_JT_2_2 * _s25 - _tmp168 * _tmp169 * _JT_2_2))
    _b_0_0 = _Mbar_0_0*_tmp102 + _Mbar_0_1*_tmp103 + _Mbar_0_2*_Jdv_2_0 + _Mbar_0_3*_Jdv_3_0
    _b_1_0 = _Mbar_1_0*_tmp102 + _Mbar_1_1*_tmp103 + _Mbar_1_2*_Jdv_2_0 + _Mbar_1_3*_Jdv_3_0
    _b_2_0 = _Mbar_2_0*_tmp102 + _Mbar_2_1*_tmp103 + _Mbar_2_2*_Jdv_2_0 + _Mbar_2_3*_Jdv_3_0
    _b_3_0 = _Mbar_3_0*_tmp102 + _Mbar_3_1*_tmp103 + _Mbar_3_2*_Jdv_2_0 + _Mbar_3_3*_Jdv_3_0
    _out_0_0 = _a_0_0 - _b_0_0
    _out_1_0 = _a_1_0 - _b_1_0
    _out_2_0 = _a_2_0 - _b_2_0
    _out_3_0 = _a_3_0 - _b_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _task_operational_bias_rows(_q, _eta, _p):
    """task_operational_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp107 = 2*_tmp4
    _tmp108 = _tmp107*l
    _tmp109 = _tmp108*_tmp3
    _tmp162 = (1/2)*r
    _tmp8 = _tmp162*(_tmp0 + _tmp109)
    _tmp11 = phi + th1
    _tmp13 = _tmp11 + th2
    _tmp111 = l1*np.sin(_tmp11)
    _tmp112 = l2*np.sin(_tmp13)
    _tmp113 = _tmp111 + _tmp112
    _tmp114 = _tmp4*r
    _tmp15 = _tmp113*_tmp114
    _tmp115 = l1*np.cos(_tmp11)
    _tmp116 = l2*np.cos(_tmp13)
    _tmp117 = _tmp115 + _tmp116
    _tmp18 = _tmp114*_tmp117
    _tmp118 = _tmp0*_tmp108
    _tmp19 = _tmp162*(_tmp118 + _tmp3)
    _tmp20 = np.sin(th1)
    _tmp119 = l1*m2
    _tmp22 = _tmp119 + lc1*m1
    _tmp24 = r**2
    _tmp27 = th1 + th2
    _tmp28 = np.sin(_tmp27)
    _tmp32 = 1/b**2
    _tmp120 = l**2
    _tmp121 = lc1**2
    _tmp122 = l1**2
    _tmp123 = lc2**2
    _tmp37 = _tmp32*(J0 + J1 + J2 + d0**2*m0 + m1*(_tmp120 + _tmp121) + m2*(_tmp120 + _tmp122 + _tmp123))
    _tmp41 = np.cos(_tmp27)
    _tmp124 = _tmp119*lc2
    _tmp125 = _tmp124*np.cos(th2)
    _tmp126 = _tmp22*np.cos(th1)
    _tmp127 = lc2*m2
    _tmp128 = _tmp126 + _tmp127*_tmp41
    _tmp129 = _tmp24*_tmp32
    _tmp48 = 2*_tmp129*(_tmp125 + _tmp128*l)
    _tmp130 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2
    _tmp49 = _tmp24*(_tmp130 + _tmp37) + _tmp48
    _tmp50 = _tmp24*(_tmp130 - _tmp37) - _tmp48
    _tmp131 = _tmp127*_tmp162
    _tmp54 = _tmp131*(_tmp108*_tmp41 + _tmp28)
    _tmp55 = J2 + _tmp123*m2
    _tmp56 = J1 + _tmp121*m1 + _tmp122*m2 + _tmp55
    _tmp132 = 2*_tmp125 + _tmp56
    _tmp57 = _tmp114*(_tmp126*l + _tmp132)
    _tmp133 = _tmp20*_tmp22
    _tmp134 = _tmp133*_tmp162
    _tmp58 = -_tmp134 - _tmp54 - _tmp57
    _tmp135 = _tmp125 + _tmp55
    _tmp59 = _tmp114*_tmp135
    _tmp60 = -_tmp54 - _tmp59
    _tmp61 = _tmp131 * (2 * _tmp4 * l * _tmp41 - _tmp28)
    _tmp62 = _tmp57 - _tmp134 + _tmp61
    _tmp63 = _tmp59 + _tmp61
    _tmp68 = np.sin(th2)
    _tmp136 = _tmp68*l1
    _tmp137 = _tmp136 + _tmp28*l
    _tmp70 = _tmp107*_tmp137
    _tmp71 = _tmp70 - _tmp41
    _tmp73 = th2_dot**2
    _tmp78 = d0 * m0 + l * (m1 + m2) + _tmp128
    _tmp80 = theta_r_dot**2
    _tmp138 = _tmp127*_tmp28 + _tmp133
    _tmp139 = _tmp108*_tmp138
    _tmp82 = _tmp128 - _tmp139
    _tmp84 = th1_dot**2
    _tmp89 = _tmp41 + _tmp70
    _tmp91 = theta_l_dot**2
    _tmp93 = _tmp128 + _tmp139
    _tmp100 = _tmp91 - _tmp80
    _tmp163 = theta_l_dot*theta_r_dot
    _tmp164 = 2*_tmp163
    _tmp140 = _tmp80 - _tmp164 + _tmp91
    _tmp141 = _tmp129*l
    _tmp101 = -_tmp140*_tmp141
    _tmp142 = _tmp24*_tmp4
    _tmp143 = 1 / 2 * _tmp142 * _tmp100
    _tmp102 = _tmp0*_tmp101 + _tmp143*_tmp3
    _tmp103 = _tmp101 * _tmp3 - _tmp0 * _tmp143
    _tmp144 = theta_l_dot - theta_r_dot
    _tmp165 = _tmp144*th1_dot
    _tmp104 = _tmp129 * _tmp140 - 2 * _tmp114 * _tmp165 + _tmp84
    _tmp106 = -_tmp104 - _tmp73 + 2*th2_dot*(_tmp114*_tmp144 - th1_dot)
    _tmp147 = _tmp3 - _tmp118
    _tmp148 = _tmp0 - _tmp109
    _tmp149 = _tmp138*_tmp142
    _tmp150 = (1/2)*_tmp84
    _tmp152 = _tmp129*_tmp78
    _tmp153 = _tmp127*_tmp71
    _tmp154 = _tmp73 + 2*th1_dot*th2_dot
    _tmp155 = (1/2)*_tmp154
    _tmp157 = _tmp127*_tmp89
    _tmp166 = _tmp144*th2_dot
    _tmp159 = _tmp124*_tmp68
    _tmp161 = 4*r
    _tmp168 = _tmp147*_tmp162
    _tmp169 = _tmp148*_tmp162
    _JT_0_2 = _tmp15 + _tmp8
    _JT_0_3 = _tmp168 - _tmp18
    _JT_1_2 = _tmp169 - _tmp15
    _JT_1_3 = _tmp18 + _tmp19
    _JT_2_2 = -_tmp113
    _JT_3_2 = -_tmp112
    _Mr_0_0 = _tmp149 + _tmp49
    _Mr_1_1 = _tmp49 - _tmp149
    _Vr_0_0 = r * (_tmp114 * (_tmp165 * _tmp82 - _tmp153 * _tmp166) - _tmp150 * _tmp82 + _tmp152 * (_tmp163 - _tmp80) + _tmp153 * _tmp155)
    _Vr_1_0 = r*(_tmp114*(_tmp157*_tmp166 + _tmp165*_tmp93) - _tmp150*_tmp93 + _tmp152*(_tmp163 - _tmp91) - _tmp155*_tmp157)
    _Vr_2_0 = -_tmp138*_tmp141*_tmp164 - _tmp154*_tmp159 + (1/2)*_tmp4*(_tmp159*_tmp161*_tmp166 + _tmp24*(_tmp80*_tmp93 - _tmp82*_tmp91))
    _Vr_3_0 = _tmp127 * (_tmp136 * _tmp84 - _tmp129 * _tmp137 * _tmp164 + 1 / 2 * _tmp4 * (_tmp24 * (_tmp71 * _tmp91 + _tmp80 * _tmp89) - _tmp136 * _tmp161 * _tmp165))
    _Jdv_2_0 = _tmp102 - _tmp104*_tmp115 + _tmp106*_tmp116
    _Jdv_3_0 = _tmp103 - _tmp104*_tmp111 + _tmp106*_tmp112
    _s0 = _JT_2_2*_tmp116
    _s1 = _JT_1_2*_tmp117
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp117*_JT_3_2
    _s4 = _JT_1_2*_tmp116
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _tmp169 * _tmp117 * _JT_3_2 - _tmp169 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _tmp168 * _tmp117 * _JT_3_2 - _tmp168 * _s0
    _s19 = _JT_0_2*_tmp116
    _s20 = _tmp168 * _s4 - _tmp168 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s21 = _JT_0_2*_JT_1_3
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _tmp168 * _JT_1_3 * _JT_2_2 - _tmp168 * _s1 + _JT_0_2 * _tmp19 * _tmp117 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp117
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _tmp169 * _tmp116 - _tmp169 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _tmp169 * _s22 - _tmp169 * _s24
    _s28 = _tmp8*_tmp116
    _s32 = _tmp19 * _s28 - _tmp168 * _tmp169 * _tmp116
    _s33 = _tmp8*_tmp19
    _s35 = _tmp168 * _tmp169 * _tmp117 - _tmp117 * _s33
    _s38 = _tmp168 * _tmp169 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _tmp168 * _tmp169 * _JT_2_2
    _det = _tmp8 * _s6 + _tmp168 * _s7
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s6 + _tmp50*_s18 + _tmp58*_s20 + _tmp60*_s23)
    _Z_0_1 = _inv*(_tmp50*_s6 + _Mr_1_1*_s18 + _tmp62*_s20 + _tmp63*_s23)
    _Z_0_2 = _inv*(_tmp58*_s6 + _tmp62*_s18 + _tmp132*_s20 + _tmp135*_s23)
    _Z_0_3 = _inv*(_tmp60*_s6 + _tmp63*_s18 + _tmp135*_s20 + _tmp55*_s23)
    _Z_1_0 = _inv*(_Mr_0_0*_s7 + _tmp50*_s25 + _tmp58*_s26 + _tmp60*_s27)
    _Z_1_1 = _inv*(_tmp50*_s7 + _Mr_1_1*_s25 + _tmp62*_s26 + _tmp63*_s27)
    _Z_1_2 = _inv*(_tmp58*_s7 + _tmp62*_s25 + _tmp132*_s26 + _tmp135*_s27)
    _Z_1_3 = _inv*(_tmp60*_s7 + _tmp63*_s25 + _tmp135*_s26 + _tmp55*_s27)
    _Z_2_0 = _inv * (_tmp58 * _s32 + _tmp60 * _s35)
    _Z_2_1 = _inv * (_tmp62 * _s32 + _tmp63 * _s35)
    _Z_2_2 = _inv * (_tmp132 * _s32 + _tmp135 * _s35)
    _Z_2_3 = _inv * (_tmp135 * _s32 + _tmp55 * _s35)
    _Z_3_0 = _inv * (_tmp58 * _s38 + _tmp60 * _s39)
    _Z_3_1 = _inv * (_tmp62 * _s38 + _tmp63 * _s39)
    _Z_3_2 = _inv * (_tmp132 * _s38 + _tmp135 * _s39)
    _Z_3_3 = _inv * (_tmp135 * _s38 + _tmp55 * _s39)
    _s0 = _JT_2_2*_tmp116
    _s1 = _JT_1_2*_tmp117
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp117*_JT_3_2
    _s4 = _JT_1_2*_tmp116
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _tmp169 * _tmp117 * _JT_3_2 - _tmp169 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _tmp168 * _tmp117 * _JT_3_2 - _tmp168 * _s0
    _s19 = _JT_0_2*_tmp116
    _s20 = _tmp168 * _s4 - _tmp168 * _s2 + _tmp19 * _s17 - _tmp19 * _s19
    _s21 = _JT_0_2*_JT_1_3
    _s22 = _JT_0_3*_JT_2_2
    _s23 = _tmp168 * _JT_1_3 * _JT_2_2 - _tmp168 * _s1 + _JT_0_2 * _tmp19 * _tmp117 - _tmp19 * _s22
    _s24 = _JT_0_2*_tmp117
    _s25 = _tmp8 * _s0 - _tmp8 * _s3
    _s26 = _tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _tmp169 * _tmp116 - _tmp169 * _s17
    _s27 = _tmp8 * _s1 - _tmp8 * _s5 + _tmp169 * _s22 - _tmp169 * _s24
    _s28 = _tmp8*_tmp116
    _s32 = _tmp19 * _s28 - _tmp168 * _tmp169 * _tmp116
    _s33 = _tmp8*_tmp19
    _s35 = _tmp168 * _tmp169 * _tmp117 - _tmp117 * _s33
    _s38 = _tmp168 * _tmp169 * _JT_3_2 - _JT_3_2 * _s33
    _s39 = _JT_2_2 * _s33 - _tmp168 * _tmp169 * _JT_2_2
    _det = _tmp8 * _s6 + _tmp168 * _s7
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s6 + _Z_0_1*_s18 + _Z_0_2*_s20 + _Z_0_3*_s23)
    _Mbar_0_1 = _inv*(_Z_1_0*_s6 + _Z_1_1*_s18 + _Z_1_2*_s20 + _Z_1_3*_s23)
    _Mbar_0_2 = _inv*(_Z_2_0*_s6 + _Z_2_1*_s18 + _Z_2_2*_s20 + _Z_2_3*_s23)
    _Mbar_0_3 = _inv*(_Z_3_0*_s6 + _Z_3_1*_s18 + _Z_3_2*_s20 + _Z_3_3*_s23)
    _Mbar_1_0 = _inv*(_Z_0_0*_s7 + _Z_0_1*_s25 + _Z_0_2*_s26 + _Z_0_3*_s27)
    _Mbar_1_1 = _inv*(_Z_1_0*_s7 + _Z_1_1*_s25 + _Z_1_2*_s26 + _Z_1_3*_s27)
    _Mbar_1_2 = _inv*(_Z_2_0*_s7 + _Z_2_1*_s25 + _Z_2_2*_s26 + _Z_2_3*_s27)
    _Mbar_1_3 = _inv*(_Z_3_0*_s7 + _Z_3_1*_s25 + _Z_3_2*_s26 + _Z_3_3*_s27)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s32 + _Z_0_3 * _s35)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s32 + _Z_1_3 * _s35)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s32 + _Z_2_3 * _s35)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s32 + _Z_3_3 * _s35)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s38 + _Z_0_3 * _s39)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s38 + _Z_1_3 * _s39)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s38 + _Z_2_3 * _s39)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s38 + _Z_3_3 * _s39)
    _s0 = _JT_2_2*_tmp116
    _s1 = _JT_1_2*_tmp117
    _s2 = _JT_1_3*_JT_3_2
    _s3 = _tmp117*_JT_3_2
    _s4 = _JT_1_2*_tmp116
    _s5 = _JT_1_3*_JT_2_2
    _s6 = _tmp19 * _s0 - _tmp19 * _s3
    _s7 = _tmp169 * _tmp117 * _JT_3_2 - _tmp169 * _s0
    _s17 = _JT_0_3*_JT_3_2
    _s18 = _JT_0_2*_tmp116
    _s20 = _JT_0_3*_JT_2_2
    _s21 = _JT_0_2*_tmp117
    _s22 = _tmp8*_tmp116
    _s25 = _tmp8*_tmp19
    _det = _tmp8 * _s6 + _tmp168 * _s7
    _inv = 1.0/_det
    _a_0_0 = _inv * (_Vr_0_0 * _s6 + _Vr_1_0 * (_tmp168 * _tmp117 * _JT_3_2 - _tmp168 * _s0) + _Vr_2_0 * (_tmp168 * _s4 - _tmp168 * _s2 + _tmp19 * _s17 - _tmp19 * _s18) + _Vr_3_0 * (_tmp168 * _JT_1_3 * _JT_2_2 - _tmp168 * _s1 + _JT_0_2 * _tmp19 * _tmp117 - _tmp19 * _s20))
    _a_1_0 = _inv * (_Vr_0_0 * _s7 + _Vr_1_0 * (_tmp8 * _s0 - _tmp8 * _s3) + _Vr_2_0 * (_tmp8 * _JT_1_3 * _JT_3_2 - _tmp8 * _s4 + _JT_0_2 * _tmp169 * _tmp116 - _tmp169 * _s17) + _Vr_3_0 * (_tmp8 * _s1 - _tmp8 * _s5 + _tmp169 * _s20 - _tmp169 * _s21))
    _a_2_0 = _inv * (_Vr_2_0 * (_tmp19 * _s22 - _tmp168 * _tmp169 * _tmp116) + _Vr_3_0 * (_tmp168 * _tmp169 * _tmp117 - _tmp117 * _s25))
    _a_3_0 = _inv * (_Vr_2_0 * (_tmp168 * _tmp169 * _JT_3_2 - _JT_3_2 * _s25) + _Vr_3_0 * (_JT_2_2 * _s25 - _tmp168 * _tmp169 * _JT_2_2))
    _b_0_0 = _Mbar_0_0*_tmp102 + _Mbar_0_1*_tmp103 + _Mbar_0_2*_Jdv_2_0 + _Mbar_0_3*_Jdv_3_0
    _b_1_0 = _Mbar_1_0*_tmp102 + _Mbar_1_1*_tmp103 + _Mbar_1_2*_Jdv_2_0 + _Mbar_1_3*_Jdv_3_0
    _b_2_0 = _Mbar_2_0*_tmp102 + _Mbar_2_1*_tmp103 + _Mbar_2_2*_Jdv_2_0 + _Mbar_2_3*_Jdv_3_0
    _b_3_0 = _Mbar_3_0*_tmp102 + _Mbar_3_1*_tmp103 + _Mbar_3_2*_Jdv_2_0 + _Mbar_3_3*_Jdv_3_0
    _out_0_0 = _a_0_0 - _b_0_0
    _out_1_0 = _a_1_0 - _b_1_0
    _out_2_0 = _a_2_0 - _b_2_0
    _out_3_0 = _a_3_0 - _b_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OPERATIONAL_BIAS_PACK = struct.Struct("4d").pack_into


def task_operational_bias(q, eta, p):
    r"""Vbar = J^-T V' - Mbar J' eta (task, eq. 24).

    Returns shape (..., 4). Operations after CSE: 247.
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
            return _batched(_task_operational_bias_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_operational_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_operational_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
        _TASK_OPERATIONAL_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _TASK_OPERATIONAL_BIAS_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, _x6, _x7, _x8, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, _a6, _a7, _a8, = _forward_dynamics_single(_x[:5], _x[5:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, _b6, _b7, _b8, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, _x4 + _h2 * _a4, ], [_x5 + _h2 * _a5, _x6 + _h2 * _a6, _x7 + _h2 * _a7, _x8 + _h2 * _a8, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, _c6, _c7, _c8, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, _x4 + _h2 * _b4, ], [_x5 + _h2 * _b5, _x6 + _h2 * _b6, _x7 + _h2 * _b7, _x8 + _h2 * _b8, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, _d6, _d7, _d8, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, _x4 + _h * _c4, ], [_x5 + _h * _c5, _x6 + _h * _c6, _x7 + _h * _c7, _x8 + _h * _c8, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), _x6 + _h6 * (_a6 + 2.0 * _b6 + 2.0 * _c6 + _d6), _x7 + _h6 * (_a7 + 2.0 * _b7 + 2.0 * _c7 + _d7), _x8 + _h6 * (_a8 + 2.0 * _b8 + 2.0 * _c8 + _d8), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 9), as the C
    backend's: ``tau`` is (4,) (held over the whole horizon) or (nsteps, 4) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 9))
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
