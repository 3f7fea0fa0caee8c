# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:584eecbce2c1f7492be92826dc3af1ecbffc2e26720f429d92f7a60f85385615
# content:  sha256:b7607e253615c82cb006593fad5b45b58529120641fbf9a6869ac2f939136499
r"""Car-like (tricycle) mobile manipulator (CLMM), paper 001: NumPy kernels.

Source: paper 001 (planning and model-based control of mobile manipulators), eq. (8)-(15).
Speeds $w$: $u_1$, $u_2$ are the platform-frame velocity of $F$ of eq. (11), then the joint rates; $\omega r = \sqrt{u_1^2 + u_2^2}$ and $\gamma$ is the angle of $(u_1, u_2)$. The inputs $f_1$, $f_2$ are the platform-frame components of the ground force on the front wheel at $F$: its drive force $f_w = \tau_\omega/r$ (wheel torque $\tau_\omega$) along the wheel plane and the lateral (no-slip) reaction $f_n$ across it, $f_1 = f_w\cos\gamma - f_n\sin\gamma$, $f_2 = f_w\sin\gamma + f_n\cos\gamma$; the steering servo, which keeps the wheel plane along $(u_1, u_2)$, is what makes the lateral reaction available as $f_2$ (the steering dynamics are not modelled). Geometry (Fig. 2): $l_1 = 0.30$, $l_{c1} = 0.15$, $l_2 = 0.35$, $l_{c2} = 0.12\,\mathrm{m}$; the platform's centre of mass is the rear axle centre $G$, $d_0 = 0$ by default.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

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
    "input_matrix": {"args": ["q", "p"], "shape": [5, 4], "meaning": "input matrix E(q)", "ops": 3},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 5], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [5, 4], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 4},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "reduced mass matrix S^T M S", "ops": 55},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 70},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 80},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [9], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 112},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [4], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 111},
    "observables": {"args": ["q", "eta", "p"], "shape": [19], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "wheel_base", "axle_x", "axle_y", "platform_com_x", "platform_com_y", "shoulder_x", "shoulder_y", "elbow_x", "elbow_y", "tip_x", "tip_y", "forward_speed", "yaw_rate", "wheel_radius", "front_wheel_rate", "steering_angle", "front_wheel_x", "front_wheel_y"], "blocks": {"axle": {"offset": 2, "shape": [2]}, "elbow": {"offset": 8, "shape": [2]}, "forward_speed": {"offset": 12, "shape": []}, "front_wheel": {"offset": 17, "shape": [2]}, "front_wheel_rate": {"offset": 15, "shape": []}, "heading": {"offset": 0, "shape": []}, "platform_com": {"offset": 4, "shape": [2]}, "shoulder": {"offset": 6, "shape": [2]}, "steering_angle": {"offset": 16, "shape": []}, "tip": {"offset": 10, "shape": [2]}, "wheel_base": {"offset": 1, "shape": []}, "wheel_radius": {"offset": 14, "shape": []}, "yaw_rate": {"offset": 13, "shape": []}}, "ops": 33},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map $[\\dot x_F, \\dot y_F] = R(\\phi)\\,[u_1, u_2]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"], "ops": 8},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)", "ops": 3},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)", "ops": 13},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)", "ops": 0},
    "task_output": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"], "ops": 35},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [4, 4], "meaning": "decoupling matrix Phi (task)", "ops": 23},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 45},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)", "ops": 3},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set", "ops": 1},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 5], "meaning": "Jacobian of the det Phi factors (task) with respect to q", "ops": 1},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [4], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)", "ops": 151},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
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
    _, _, _, _, _, _, l1, _, _, lc2, _, _, _, = _p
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _p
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _p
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
    _out_3_2 = 1.0
    _out_4_3 = 1.0
    return (_out_3_2, _out_4_3,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_3_2, _out_4_3, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out_0_1 = -_tmp1
    return [_tmp0, _out_0_1, 0, 0, _tmp1, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _out_0_1 = -_tmp1
    _out_3_2 = 1
    _out_4_3 = 1
    return [_tmp0, _out_0_1, 0, 0, _tmp1, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("20d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 5, 4). Operations after CSE: 3.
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _out_0_0 = math.sin(phi)
    _out_0_1 = -math.cos(phi)
    return [_out_0_0, _out_0_1, l, 0, 0]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _out_0_0 = l*phi_dot + x_F_dot*math.sin(phi) - y_F_dot*math.cos(phi)
    return [_out_0_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _out_2_1 = 1.0/l
    _out_3_2 = 1.0
    _out_4_3 = 1.0
    return (_out_2_1, _out_3_2, _out_4_3,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _out_2_1, _out_3_2, _out_4_3, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out_0_1 = -_tmp1
    return [_tmp0, _out_0_1, 0, 0, _tmp1, _tmp0, 0, 0, 0, _out_2_1, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _out_0_1 = -_tmp1
    _out_2_1 = 1/l
    _out_3_2 = 1
    _out_4_3 = 1
    return [_tmp0, _out_0_1, 0, 0, _tmp1, _tmp0, 0, 0, 0, _out_2_1, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, _out_4_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("20d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 5, 4). Operations after CSE: 4.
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = 1.0/l
    _tmp30 = l1*m2
    _tmp6 = _tmp30 + lc1*m1
    _tmp31 = lc2*m2
    _tmp11 = 1.0/(l*l)
    _tmp26 = J2 + (lc2*lc2)*m2
    _tmp27 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp33 = _tmp26 + _tmp27
    _k0 = _tmp30 * lc2
    _k1 = -_tmp1
    _out_0_0 = _tmp0 + m0
    _k2 = 2.0 * _tmp1
    _k3 = J0 + d0 * d0 * m0
    return (_tmp0, _tmp1, _tmp30, _tmp6, _tmp31, _tmp11, _tmp26, _tmp27, _tmp33, _k0, _k1, _out_0_0, _k2, _k3,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp0, _tmp1, _tmp30, _tmp6, _tmp31, _tmp11, _tmp26, _tmp27, _tmp33, _k0, _k1, _out_0_0, _k2, _k3, = _c[1]
    _tmp2 = th1 + th2
    _tmp32 = _tmp31*math.sin(_tmp2)
    _tmp25 = _tmp32 + _tmp6*math.sin(th1)
    _tmp34 = _tmp31*math.cos(_tmp2)
    _tmp28 = _tmp34 + _tmp6*math.cos(th1)
    _tmp35 = _k0 * math.cos(th2)
    _tmp36 = 2.0*_tmp35
    _tmp39 = _tmp33 + _tmp36
    _tmp22 = _tmp1*_tmp39 + _tmp28
    _tmp29 = _tmp26 + _tmp35
    _tmp23 = _tmp1*_tmp29 + _tmp34
    _tmp38 = _k1 * _tmp25
    _out_0_2 = -_tmp25
    _out_0_3 = -_tmp32
    _out_1_1 = _tmp0 + _k2 * _tmp28 + _tmp11 * (_k3 + _tmp39)
    _out_2_0 = -_tmp25
    _out_3_0 = -_tmp32
    return [_out_0_0, _tmp38, _out_0_2, _out_0_3, _tmp38, _out_1_1, _tmp22, _tmp23, _out_2_0, _tmp22, _tmp39, _tmp29, _out_3_0, _tmp23, _tmp29, _tmp26]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = th1 + th2
    _tmp30 = l1*m2
    _tmp6 = _tmp30 + lc1*m1
    _tmp31 = lc2*m2
    _tmp32 = _tmp31*np.sin(_tmp2)
    _tmp25 = _tmp32 + _tmp6*np.sin(th1)
    _tmp11 = 1/l**2
    _tmp26 = J2 + lc2**2*m2
    _tmp27 = J1 + l1**2*m2 + lc1**2*m1
    _tmp33 = _tmp26 + _tmp27
    _tmp34 = _tmp31*np.cos(_tmp2)
    _tmp28 = _tmp34 + _tmp6*np.cos(th1)
    _tmp35 = _tmp30*lc2*np.cos(th2)
    _tmp36 = 2*_tmp35
    _tmp39 = _tmp33 + _tmp36
    _tmp22 = _tmp1*_tmp39 + _tmp28
    _tmp29 = _tmp26 + _tmp35
    _tmp23 = _tmp1*_tmp29 + _tmp34
    _tmp38 = -_tmp1*_tmp25
    _out_0_0 = _tmp0 + m0
    _out_0_2 = -_tmp25
    _out_0_3 = -_tmp32
    _out_1_1 = _tmp0 + 2 * _tmp1 * _tmp28 + _tmp11 * (J0 + d0 ** 2 * m0 + _tmp39)
    _out_2_0 = -_tmp25
    _out_3_0 = -_tmp32
    return [_out_0_0, _tmp38, _out_0_2, _out_0_3, _tmp38, _out_1_1, _tmp22, _tmp23, _out_2_0, _tmp22, _tmp39, _tmp29, _out_3_0, _tmp23, _tmp29, _tmp26]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("16d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 4, 4). Operations after CSE: 55.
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp7 = 1.0/l
    _tmp28 = l1*m2
    _tmp12 = _tmp28 + lc1*m1
    _tmp29 = lc2*m2
    _k0 = m1 + m2
    _k1 = d0 * m0
    _k2 = _tmp28 * lc2
    return (_tmp7, _tmp28, _tmp12, _tmp29, _k0, _k1, _k2,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, _, _, _, _, _, _, = _p
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp7, _tmp28, _tmp12, _tmp29, _k0, _k1, _k2, = _c[1]
    _tmp0 = (th2_dot*th2_dot)
    _tmp1 = th1 + th2
    _tmp2 = math.cos(_tmp1)
    _tmp10 = (th1_dot*th1_dot)
    _tmp30 = _tmp2*_tmp29
    _tmp31 = _tmp12*math.cos(th1) + _tmp30
    _tmp17 = _k0 + _tmp7 * (_tmp31 + _k1)
    _tmp18 = (u2*u2)
    _tmp20 = math.sin(_tmp1)
    _tmp21 = math.sin(th2)
    _tmp32 = _tmp21*l1
    _tmp24 = _tmp20 + _tmp32*_tmp7
    _tmp27 = _tmp12*math.sin(th1) + _tmp20*_tmp29
    _tmp33 = _tmp7*u2
    _tmp34 = 2.0*th1_dot
    _tmp35 = _tmp10 + _tmp33*_tmp34
    _tmp36 = _tmp0 + 2.0*th2_dot*(_tmp33 + th1_dot)
    _out_0_0 = -_tmp17*_tmp18*_tmp7 - _tmp30*_tmp36 - _tmp31*_tmp35
    _out_1_0 = _tmp17*_tmp7*u1*u2 - _tmp24*_tmp29*_tmp36 - _tmp27*_tmp35
    _out_2_0 = _k2 * -_tmp21 * _tmp36 + _tmp7 * (_tmp18 * _tmp27 + _tmp31 * u1 * u2)
    _out_3_0 = _tmp29*(_tmp10*_tmp32 + _tmp7*(_tmp18*_tmp24 + u2*(_tmp2*u1 + _tmp32*_tmp34)))
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = th2_dot**2
    _tmp1 = th1 + th2
    _tmp2 = np.cos(_tmp1)
    _tmp7 = 1/l
    _tmp10 = th1_dot**2
    _tmp28 = l1*m2
    _tmp12 = _tmp28 + lc1*m1
    _tmp29 = lc2*m2
    _tmp30 = _tmp2*_tmp29
    _tmp31 = _tmp12*np.cos(th1) + _tmp30
    _tmp17 = m1 + m2 + _tmp7 * (_tmp31 + d0 * m0)
    _tmp18 = u2**2
    _tmp20 = np.sin(_tmp1)
    _tmp21 = np.sin(th2)
    _tmp32 = _tmp21*l1
    _tmp24 = _tmp20 + _tmp32*_tmp7
    _tmp27 = _tmp12*np.sin(th1) + _tmp20*_tmp29
    _tmp33 = _tmp7*u2
    _tmp34 = 2*th1_dot
    _tmp35 = _tmp10 + _tmp33*_tmp34
    _tmp36 = _tmp0 + 2*th2_dot*(_tmp33 + th1_dot)
    _out_0_0 = -_tmp17*_tmp18*_tmp7 - _tmp30*_tmp36 - _tmp31*_tmp35
    _out_1_0 = _tmp17*_tmp7*u1*u2 - _tmp24*_tmp29*_tmp36 - _tmp27*_tmp35
    _out_2_0 = _tmp28 * lc2 * -_tmp21 * _tmp36 + _tmp7 * (_tmp18 * _tmp27 + _tmp31 * u1 * u2)
    _out_3_0 = _tmp29*(_tmp10*_tmp32 + _tmp7*(_tmp18*_tmp24 + u2*(_tmp2*u1 + _tmp32*_tmp34)))
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("4d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 4). Operations after CSE: 70.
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp19 = J2 + (lc2*lc2)*m2
    _tmp25 = l1*m2
    _tmp8 = _tmp25 + lc1*m1
    _tmp26 = lc2*m2
    _tmp10 = 1.0/l
    _tmp20 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp28 = _tmp19 + _tmp20
    _tmp18 = 1.0/(l*l)
    _k0 = _tmp25 * lc2
    _k1 = 1 / 2 * (_tmp0 + m0)
    _k2 = 2.0 * _tmp10
    _k3 = J0 + d0 * d0 * m0
    return (_tmp0, _tmp19, _tmp25, _tmp8, _tmp26, _tmp10, _tmp20, _tmp28, _tmp18, _k0, _k1, _k2, _k3,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _tmp0, _tmp19, _tmp25, _tmp8, _tmp26, _tmp10, _tmp20, _tmp28, _tmp18, _k0, _k1, _k2, _k3, = _c[1]
    _tmp1 = th1 + th2
    _tmp27 = _tmp26*math.sin(_tmp1)
    _tmp9 = u1*(_tmp27 + _tmp8*math.sin(th1))
    _tmp29 = _k0 * math.cos(th2)
    _tmp22 = _tmp19 + _tmp29
    _tmp30 = _tmp26*math.cos(_tmp1)
    _tmp24 = _tmp30 + _tmp8*math.cos(th1)
    _tmp31 = 2.0*u2
    _tmp32 = 2.0*_tmp9
    _tmp33 = 2.0*_tmp29
    _tmp35 = _tmp28 + _tmp33
    _out_0_0 = 1 / 2 * th1_dot * (2.0 * _tmp22 * th2_dot + _tmp31 * (_tmp10 * _tmp35 + _tmp24) - _tmp32 + _tmp35 * th1_dot) + 1 / 2 * th2_dot * (_tmp19 * th2_dot - 2.0 * _tmp27 * u1 + _tmp31 * (_tmp10 * _tmp22 + _tmp30)) + _k1 * (u1 * u1) + 1 / 2 * u2 * (u2 * (_tmp0 + _k2 * _tmp24 + _tmp18 * (_k3 + _tmp35)) - _tmp10 * _tmp32)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = th1 + th2
    _tmp19 = J2 + lc2**2*m2
    _tmp25 = l1*m2
    _tmp8 = _tmp25 + lc1*m1
    _tmp26 = lc2*m2
    _tmp27 = _tmp26*np.sin(_tmp1)
    _tmp9 = u1*(_tmp27 + _tmp8*np.sin(th1))
    _tmp10 = 1/l
    _tmp20 = J1 + l1**2*m2 + lc1**2*m1
    _tmp28 = _tmp19 + _tmp20
    _tmp18 = 1/l**2
    _tmp29 = _tmp25*lc2*np.cos(th2)
    _tmp22 = _tmp19 + _tmp29
    _tmp30 = _tmp26*np.cos(_tmp1)
    _tmp24 = _tmp30 + _tmp8*np.cos(th1)
    _tmp31 = 2*u2
    _tmp32 = 2*_tmp9
    _tmp33 = 2*_tmp29
    _tmp35 = _tmp28 + _tmp33
    _out_0_0 = 1 / 2 * th1_dot * (2 * _tmp22 * th2_dot + _tmp31 * (_tmp10 * _tmp35 + _tmp24) - _tmp32 + _tmp35 * th1_dot) + 1 / 2 * th2_dot * (_tmp19 * th2_dot - 2 * _tmp27 * u1 + _tmp31 * (_tmp10 * _tmp22 + _tmp30)) + 1 / 2 * (_tmp0 + m0) * u1 ** 2 + 1 / 2 * u2 * (u2 * (_tmp0 + 2 * _tmp10 * _tmp24 + _tmp18 * (J0 + d0 ** 2 * m0 + _tmp35)) - _tmp10 * _tmp32)
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 80.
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp2 = 1.0/l
    _tmp4 = m1 + m2
    _tmp54 = l1*m2
    _tmp10 = _tmp54 + lc1*m1
    _tmp55 = lc2*m2
    _tmp16 = 1.0/(l*l)
    _tmp50 = J2 + (lc2*lc2)*m2
    _tmp51 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp57 = _tmp50 + _tmp51
    _tmp60 = _tmp54*lc2
    _k0 = d0 * m0
    _k1 = -_tmp2
    _Mr_0_0 = _tmp4 + m0
    _k2 = J0 + d0 * d0 * m0
    _k3 = 2.0 * _tmp2
    _id0 = 1.0/_Mr_0_0
    return (_tmp2, _tmp4, _tmp54, _tmp10, _tmp55, _tmp16, _tmp50, _tmp51, _tmp57, _tmp60, _k0, _k1, _Mr_0_0, _k2, _k3, _id0,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, _, _, _, _, _, _, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp2, _tmp4, _tmp54, _tmp10, _tmp55, _tmp16, _tmp50, _tmp51, _tmp57, _tmp60, _k0, _k1, _Mr_0_0, _k2, _k3, _id0, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp5 = th1 + th2
    _tmp6 = math.sin(_tmp5)
    _tmp56 = _tmp55*_tmp6
    _tmp49 = _tmp10*math.sin(th1) + _tmp56
    _tmp22 = math.cos(_tmp5)
    _tmp58 = _tmp22*_tmp55
    _tmp59 = _tmp10*math.cos(th1) + _tmp58
    _tmp61 = _tmp60*math.cos(th2)
    _tmp62 = 2.0*_tmp61
    _tmp71 = _tmp57 + _tmp62
    _tmp32 = _tmp2*_tmp71 + _tmp59
    _tmp64 = _tmp50 + _tmp61
    _tmp33 = _tmp2*_tmp64 + _tmp58
    _tmp35 = (th2_dot*th2_dot)
    _tmp39 = (th1_dot*th1_dot)
    _tmp41 = _tmp2 * (_tmp59 + _k0) + _tmp4
    _tmp42 = (u2*u2)
    _tmp44 = math.sin(th2)
    _tmp65 = _tmp44*l1
    _tmp46 = _tmp2*_tmp65 + _tmp6
    _tmp66 = _tmp2*u2
    _tmp52 = _tmp39 + 2.0*_tmp66*th1_dot
    _tmp53 = _tmp35 + 2.0*th2_dot*(_tmp66 + th1_dot)
    _tmp67 = _k1 * _tmp49
    _tmp70 = u1*u2
    _qdot_0_0 = _tmp0*u1 - _tmp1*u2
    _qdot_1_0 = _tmp0*u2 + _tmp1*u1
    _Mr_1_1 = _tmp16 * (_k2 + _tmp71) + _k3 * _tmp59 + _tmp4
    _Mr_2_0 = -_tmp49
    _Mr_3_0 = -_tmp56
    _Vr_0_0 = _k1 * _tmp41 * _tmp42 - _tmp52 * _tmp59 - _tmp53 * _tmp58
    _Vr_1_0 = _tmp2*_tmp41*u1*u2 - _tmp46*_tmp53*_tmp55 - _tmp49*_tmp52
    _Vr_2_0 = _tmp2*(_tmp42*_tmp49 + _tmp59*_tmp70) - _tmp44*_tmp53*_tmp60
    _Vr_3_0 = _tmp55*(_tmp2*(_tmp22*_tmp70 + _tmp42*_tmp46) + _tmp52*_tmp65)
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _Vr_2_0
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _l1_0 = _tmp67*_id0
    _l2_0 = _Mr_2_0*_id0
    _l3_0 = _Mr_3_0*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp67
    _id1 = 1.0/_d1
    _w2_1 = _tmp32 - _l2_0*_tmp67
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp33 - _l3_0*_tmp67
    _l3_1 = _w3_1*_id1
    _d2 = _tmp71 - _l2_0*_Mr_2_0 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _tmp64 - _l3_0*_Mr_2_0 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _d3 = _tmp50 - _l3_0*_Mr_3_0 - _l3_1*_w3_1 - _l3_2*_w3_2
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
    return [_qdot_0_0, _qdot_1_0, _tmp66, th1_dot, th2_dot, _etad_0_0, _etad_1_0, _etad_2_0, _z3_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp4 = m1 + m2
    _tmp5 = th1 + th2
    _tmp6 = np.sin(_tmp5)
    _tmp54 = l1*m2
    _tmp10 = _tmp54 + lc1*m1
    _tmp55 = lc2*m2
    _tmp56 = _tmp55*_tmp6
    _tmp49 = _tmp10*np.sin(th1) + _tmp56
    _tmp16 = 1/l**2
    _tmp22 = np.cos(_tmp5)
    _tmp50 = J2 + lc2**2*m2
    _tmp51 = J1 + l1**2*m2 + lc1**2*m1
    _tmp57 = _tmp50 + _tmp51
    _tmp58 = _tmp22*_tmp55
    _tmp59 = _tmp10*np.cos(th1) + _tmp58
    _tmp60 = _tmp54*lc2
    _tmp61 = _tmp60*np.cos(th2)
    _tmp62 = 2*_tmp61
    _tmp71 = _tmp57 + _tmp62
    _tmp32 = _tmp2*_tmp71 + _tmp59
    _tmp64 = _tmp50 + _tmp61
    _tmp33 = _tmp2*_tmp64 + _tmp58
    _tmp35 = th2_dot**2
    _tmp39 = th1_dot**2
    _tmp41 = _tmp2*(_tmp59 + d0*m0) + _tmp4
    _tmp42 = u2**2
    _tmp44 = np.sin(th2)
    _tmp65 = _tmp44*l1
    _tmp46 = _tmp2*_tmp65 + _tmp6
    _tmp66 = _tmp2*u2
    _tmp52 = _tmp39 + 2*_tmp66*th1_dot
    _tmp53 = _tmp35 + 2*th2_dot*(_tmp66 + th1_dot)
    _tmp67 = -_tmp2*_tmp49
    _tmp70 = u1*u2
    _qdot_0_0 = _tmp0*u1 - _tmp1*u2
    _qdot_1_0 = _tmp0*u2 + _tmp1*u1
    _Mr_0_0 = _tmp4 + m0
    _Mr_1_1 = _tmp16 * (J0 + d0 ** 2 * m0 + _tmp71) + 2 * _tmp2 * _tmp59 + _tmp4
    _Mr_2_0 = -_tmp49
    _Mr_3_0 = -_tmp56
    _Vr_0_0 = -_tmp2*_tmp41*_tmp42 - _tmp52*_tmp59 - _tmp53*_tmp58
    _Vr_1_0 = _tmp2*_tmp41*u1*u2 - _tmp46*_tmp53*_tmp55 - _tmp49*_tmp52
    _Vr_2_0 = _tmp2*(_tmp42*_tmp49 + _tmp59*_tmp70) - _tmp44*_tmp53*_tmp60
    _Vr_3_0 = _tmp55*(_tmp2*(_tmp22*_tmp70 + _tmp42*_tmp46) + _tmp52*_tmp65)
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _Vr_2_0
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp67*_id0
    _l2_0 = _Mr_2_0*_id0
    _l3_0 = _Mr_3_0*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp67
    _id1 = 1.0/_d1
    _w2_1 = _tmp32 - _l2_0*_tmp67
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp33 - _l3_0*_tmp67
    _l3_1 = _w3_1*_id1
    _d2 = _tmp71 - _l2_0*_Mr_2_0 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _tmp64 - _l3_0*_Mr_2_0 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _d3 = _tmp50 - _l3_0*_Mr_3_0 - _l3_1*_w3_1 - _l3_2*_w3_2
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
    return [_qdot_0_0, _qdot_1_0, _tmp66, th1_dot, th2_dot, _etad_0_0, _etad_1_0, _etad_2_0, _z3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("9d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 9). Operations after CSE: 112.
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = 1.0/l
    _tmp55 = l1*m2
    _tmp7 = _tmp55 + lc1*m1
    _tmp56 = lc2*m2
    _tmp13 = 1.0/(l*l)
    _tmp50 = J2 + (lc2*lc2)*m2
    _tmp51 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp58 = _tmp50 + _tmp51
    _tmp61 = _tmp55*lc2
    _k0 = d0 * m0
    _tmp68 = 2.0*_tmp1
    _k1 = -_tmp1
    _Mr_0_0 = _tmp0 + m0
    _k2 = J0 + d0 * d0 * m0
    return (_tmp0, _tmp1, _tmp55, _tmp7, _tmp56, _tmp13, _tmp50, _tmp51, _tmp58, _tmp61, _k0, _tmp68, _k1, _Mr_0_0, _k2,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, _, _, _, _, _, _, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp0, _tmp1, _tmp55, _tmp7, _tmp56, _tmp13, _tmp50, _tmp51, _tmp58, _tmp61, _k0, _tmp68, _k1, _Mr_0_0, _k2, = _c[1]
    _tmp2 = th1 + th2
    _tmp3 = math.sin(_tmp2)
    _tmp57 = _tmp3*_tmp56
    _tmp49 = _tmp57 + _tmp7*math.sin(th1)
    _tmp19 = math.cos(_tmp2)
    _tmp59 = _tmp19*_tmp56
    _tmp60 = _tmp59 + _tmp7*math.cos(th1)
    _tmp62 = _tmp61*math.cos(th2)
    _tmp63 = 2.0*_tmp62
    _tmp71 = _tmp58 + _tmp63
    _tmp30 = _tmp1*_tmp71 + _tmp60
    _tmp65 = _tmp50 + _tmp62
    _tmp31 = _tmp1*_tmp65 + _tmp59
    _tmp33 = (th2_dot*th2_dot)
    _tmp36 = (th1_dot*th1_dot)
    _tmp39 = _tmp0 + _tmp1 * (_tmp60 + _k0)
    _tmp40 = (u2*u2)
    _tmp42 = math.sin(th2)
    _tmp66 = _tmp42*l1
    _tmp45 = _tmp1*_tmp66 + _tmp3
    _tmp67 = 2.0*th1_dot
    _tmp52 = _tmp33 + _tmp67*th2_dot
    _tmp53 = _tmp1*_tmp67*u2 + _tmp36
    _tmp69 = th2_dot*u2
    _tmp54 = _tmp52 + _tmp68*_tmp69
    _tmp70 = _k1 * _tmp49
    _Mr_0_2 = -_tmp49
    _Mr_0_3 = -_tmp57
    _Mr_1_1 = _tmp0 + _tmp13 * (_k2 + _tmp71) + _tmp60 * _tmp68
    _Mr_2_0 = -_tmp49
    _Mr_3_0 = -_tmp57
    _Vr_0_0 = _k1 * (_tmp39 * _tmp40 + 2.0 * _tmp59 * _tmp69) - _tmp52 * _tmp59 - _tmp53 * _tmp60
    _Vr_1_0 = _tmp1*_tmp39*u1*u2 - _tmp45*_tmp54*_tmp56 - _tmp49*_tmp53
    _Vr_2_0 = _tmp1*(_tmp40*_tmp49 + _tmp60*u1*u2) - _tmp42*_tmp54*_tmp61
    _Vr_3_0 = _tmp56*(_tmp1*(_tmp40*_tmp45 + u2*(_tmp19*u1 + _tmp66*_tmp67)) + _tmp36*_tmp66)
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp70*_u[1] + _Mr_0_2*_u[2] + _Mr_0_3*_u[3]
    _Mu_1_0 = _tmp70*_u[0] + _Mr_1_1*_u[1] + _tmp30*_u[2] + _tmp31*_u[3]
    _Mu_2_0 = _Mr_2_0*_u[0] + _tmp30*_u[1] + _tmp71*_u[2] + _tmp65*_u[3]
    _Mu_3_0 = _Mr_3_0*_u[0] + _tmp31*_u[1] + _tmp65*_u[2] + _tmp50*_u[3]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = th1 + th2
    _tmp3 = np.sin(_tmp2)
    _tmp55 = l1*m2
    _tmp7 = _tmp55 + lc1*m1
    _tmp56 = lc2*m2
    _tmp57 = _tmp3*_tmp56
    _tmp49 = _tmp57 + _tmp7*np.sin(th1)
    _tmp13 = 1/l**2
    _tmp19 = np.cos(_tmp2)
    _tmp50 = J2 + lc2**2*m2
    _tmp51 = J1 + l1**2*m2 + lc1**2*m1
    _tmp58 = _tmp50 + _tmp51
    _tmp59 = _tmp19*_tmp56
    _tmp60 = _tmp59 + _tmp7*np.cos(th1)
    _tmp61 = _tmp55*lc2
    _tmp62 = _tmp61*np.cos(th2)
    _tmp63 = 2*_tmp62
    _tmp71 = _tmp58 + _tmp63
    _tmp30 = _tmp1*_tmp71 + _tmp60
    _tmp65 = _tmp50 + _tmp62
    _tmp31 = _tmp1*_tmp65 + _tmp59
    _tmp33 = th2_dot**2
    _tmp36 = th1_dot**2
    _tmp39 = _tmp0 + _tmp1*(_tmp60 + d0*m0)
    _tmp40 = u2**2
    _tmp42 = np.sin(th2)
    _tmp66 = _tmp42*l1
    _tmp45 = _tmp1*_tmp66 + _tmp3
    _tmp67 = 2*th1_dot
    _tmp52 = _tmp33 + _tmp67*th2_dot
    _tmp53 = _tmp1*_tmp67*u2 + _tmp36
    _tmp68 = 2*_tmp1
    _tmp69 = th2_dot*u2
    _tmp54 = _tmp52 + _tmp68*_tmp69
    _tmp70 = -_tmp1*_tmp49
    _Mr_0_0 = _tmp0 + m0
    _Mr_0_2 = -_tmp49
    _Mr_0_3 = -_tmp57
    _Mr_1_1 = _tmp0 + _tmp13 * (J0 + d0 ** 2 * m0 + _tmp71) + _tmp60 * _tmp68
    _Mr_2_0 = -_tmp49
    _Mr_3_0 = -_tmp57
    _Vr_0_0 = -_tmp1*(_tmp39*_tmp40 + 2*_tmp59*_tmp69) - _tmp52*_tmp59 - _tmp53*_tmp60
    _Vr_1_0 = _tmp1*_tmp39*u1*u2 - _tmp45*_tmp54*_tmp56 - _tmp49*_tmp53
    _Vr_2_0 = _tmp1*(_tmp40*_tmp49 + _tmp60*u1*u2) - _tmp42*_tmp54*_tmp61
    _Vr_3_0 = _tmp56*(_tmp1*(_tmp40*_tmp45 + u2*(_tmp19*u1 + _tmp66*_tmp67)) + _tmp36*_tmp66)
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp70*_u[1] + _Mr_0_2*_u[2] + _Mr_0_3*_u[3]
    _Mu_1_0 = _tmp70*_u[0] + _Mr_1_1*_u[1] + _tmp30*_u[2] + _tmp31*_u[3]
    _Mu_2_0 = _Mr_2_0*_u[0] + _tmp30*_u[1] + _tmp71*_u[2] + _tmp65*_u[3]
    _Mu_3_0 = _Mr_3_0*_u[0] + _tmp31*_u[1] + _tmp65*_u[2] + _tmp50*_u[3]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("4d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 4). Operations after CSE: 111.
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
    _, _, _, _, _, _, _, _, _, _, l, _, d0, = _p
    _tmp2 = l - d0
    return (_tmp2,)


#: (p, _observables_constants(p), p's bytes or None) of the latest parameter vector.
_OBSERVABLES_CONSTANTS = [(None, (), None)]


def _observables_single(_q, _eta, _p):
    """observables for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, = _q
    u1, u2, _, _, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, r, _, = _p
    _c = _OBSERVABLES_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _OBSERVABLES_CONSTANTS[0] = (_p[:], _observables_constants(_p), None)
    _tmp2, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp3 = phi + th1
    _tmp4 = l1*math.cos(_tmp3) + x_F
    _tmp5 = l1*math.sin(_tmp3) + y_F
    _tmp6 = _tmp3 + th2
    _out_2_0 = x_F - _tmp0 * l
    _out_3_0 = y_F - _tmp1 * l
    _out_4_0 = x_F - _tmp0 * _tmp2
    _out_5_0 = y_F - _tmp1 * _tmp2
    _out_10_0 = _tmp4 + l2*math.cos(_tmp6)
    _out_11_0 = _tmp5 + l2*math.sin(_tmp6)
    _out_13_0 = u2/l
    _out_15_0 = math.sqrt((u1*u1) + (u2*u2))/r
    _out_16_0 = math.atan2(u2, u1)
    return [phi, l, _out_2_0, _out_3_0, _out_4_0, _out_5_0, x_F, y_F, _tmp4, _tmp5, _out_10_0, _out_11_0, u1, _out_13_0, r, _out_15_0, _out_16_0, x_F, y_F]


def _observables_rows(_q, _eta, _p):
    """observables over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, = _q
    u1, u2, _, _, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, r, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = l - d0
    _tmp3 = phi + th1
    _tmp4 = l1*np.cos(_tmp3) + x_F
    _tmp5 = l1*np.sin(_tmp3) + y_F
    _tmp6 = _tmp3 + th2
    _out_2_0 = x_F - _tmp0 * l
    _out_3_0 = y_F - _tmp1 * l
    _out_4_0 = x_F - _tmp0 * _tmp2
    _out_5_0 = y_F - _tmp1 * _tmp2
    _out_10_0 = _tmp4 + l2*np.cos(_tmp6)
    _out_11_0 = _tmp5 + l2*np.sin(_tmp6)
    _out_13_0 = u2/l
    _out_15_0 = np.sqrt(u1**2 + u2**2)/r
    _out_16_0 = np.arctan2(u2, u1)
    return [phi, l, _out_2_0, _out_3_0, _out_4_0, _out_5_0, x_F, y_F, _tmp4, _tmp5, _out_10_0, _out_11_0, u1, _out_13_0, r, _out_15_0, _out_16_0, x_F, y_F]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_OBSERVABLES_PACK = struct.Struct("19d").pack_into


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 19). Operations after CSE: 33.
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
            return _batched(_observables_rows, (_q, _eta, _p,), (19,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _OBSERVABLES_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _observables_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_observables_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (19,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _OBSERVABLES_CONSTANTS[0]
        _OBSERVABLES_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((19,))
    _OBSERVABLES_PACK(_out, 0, *_res)
    return _out


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, _, _, = _q
    u1, u2, _, _, = _eta
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out_2_0 = _tmp0*u1 - _tmp1*u2
    _out_3_0 = _tmp0*u2 + _tmp1*u1
    return [x_F, y_F, _out_2_0, _out_3_0]


def _platform_output_rows(_q, _eta, _p):
    """platform_output over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, _, _, = _q
    u1, u2, _, _, = _eta
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _out_2_0 = _tmp0*u1 - _tmp1*u2
    _out_3_0 = _tmp0*u2 + _tmp1*u1
    return [x_F, y_F, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_OUTPUT_PACK = struct.Struct("4d").pack_into


def platform_output(q, eta, p):
    r"""Platform map $[\dot x_F, \dot y_F] = R(\phi)\,[u_1, u_2]$: outputs and derivatives below r.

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
            return _batched(_platform_output_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _platform_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    _out = _empty((4,))
    _PLATFORM_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _platform_decoupling_single(_q, _eta, _p):
    """platform_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out_0_1 = -_tmp1
    return [_tmp0, _out_0_1, _tmp1, _tmp0]


def _platform_decoupling_rows(_q, _eta, _p):
    """platform_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _out_0_1 = -_tmp1
    return [_tmp0, _out_0_1, _tmp1, _tmp0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DECOUPLING_PACK = struct.Struct("4d").pack_into


def platform_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (platform).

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
            return _batched(_platform_decoupling_rows, (_q, _eta, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _platform_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2, 2))[0]
    _out = _empty((2, 2))
    _PLATFORM_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _platform_drift_constants(_p):
    """The terms of platform_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp1 = 1.0/l
    return (_tmp1,)


#: (p, _platform_drift_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DRIFT_CONSTANTS = [(None, (), None)]


def _platform_drift_single(_q, _eta, _p):
    """platform_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, = _q
    u1, u2, _, _, = _eta
    _c = _PLATFORM_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_DRIFT_CONSTANTS[0] = (_p[:], _platform_drift_constants(_p), None)
    _tmp1, = _c[1]
    _tmp0 = math.sin(phi)
    _tmp3 = math.cos(phi)
    _tmp4 = _tmp1*u2
    _out_0_0 = -_tmp4*(_tmp0*u1 + _tmp3*u2)
    _out_1_0 = _tmp4 * (_tmp3 * u1 - _tmp0 * u2)
    return [_out_0_0, _out_1_0]


def _platform_drift_rows(_q, _eta, _p):
    """platform_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, = _q
    u1, u2, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp0 = np.sin(phi)
    _tmp1 = 1/l
    _tmp3 = np.cos(phi)
    _tmp4 = _tmp1*u2
    _out_0_0 = -_tmp4*(_tmp0*u1 + _tmp3*u2)
    _out_1_0 = _tmp4 * (_tmp3 * u1 - _tmp0 * u2)
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DRIFT_PACK = struct.Struct("2d").pack_into


def platform_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (platform).

    Returns shape (..., 2). Operations after CSE: 13.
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
    _out_0_0 = 1.0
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
    _out_0_0 = 1
    return [_out_0_0]


def platform_det_decoupling(q, eta, p):
    r"""Det Phi (platform).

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


def _task_output_single(_q, _eta, _p):
    """task_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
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
    _tmp10 = th1_dot + u2/l
    _tmp11 = _tmp10 + th2_dot
    _out_2_0 = _tmp1 + _tmp3 + x_F
    _out_3_0 = _tmp4 + _tmp5 + y_F
    _out_4_0 = _tmp6*u1 - _tmp8
    _out_6_0 = -_tmp10*_tmp4 - _tmp11*_tmp5 + _tmp6*u1 - _tmp8
    _out_7_0 = _tmp1*_tmp10 + _tmp11*_tmp3 + _tmp9
    return [x_F, y_F, _out_2_0, _out_3_0, _out_4_0, _tmp9, _out_6_0, _out_7_0]


def _task_output_rows(_q, _eta, _p):
    """task_output over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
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
    _tmp10 = th1_dot + u2/l
    _tmp11 = _tmp10 + th2_dot
    _out_2_0 = _tmp1 + _tmp3 + x_F
    _out_3_0 = _tmp4 + _tmp5 + y_F
    _out_4_0 = _tmp6*u1 - _tmp8
    _out_6_0 = -_tmp10*_tmp4 - _tmp11*_tmp5 + _tmp6*u1 - _tmp8
    _out_7_0 = _tmp1*_tmp10 + _tmp11*_tmp3 + _tmp9
    return [x_F, y_F, _out_2_0, _out_3_0, _out_4_0, _tmp9, _out_6_0, _out_7_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OUTPUT_PACK = struct.Struct("8d").pack_into


def task_output(q, eta, p):
    r"""Mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r.

    Returns shape (..., 8). Operations after CSE: 35.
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
    try:
        _res = _task_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (8,))[0]
    _out = _empty((8,))
    _TASK_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _task_decoupling_constants(_p):
    """The terms of task_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp2 = 1.0/l
    return (_tmp2,)


#: (p, _task_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _c = _TASK_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DECOUPLING_CONSTANTS[0] = (_p[:], _task_decoupling_constants(_p), None)
    _tmp2, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp3 = phi + th1
    _tmp4 = l1*math.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*math.sin(_tmp5)
    _tmp7 = l1*math.cos(_tmp3)
    _tmp8 = l2*math.cos(_tmp5)
    _tmp9 = _tmp4 + _tmp6
    _tmp10 = _tmp7 + _tmp8
    _out_0_1 = -_tmp1
    _out_2_1 = -_tmp1 - _tmp2*_tmp9
    _out_2_2 = -_tmp9
    _out_2_3 = -_tmp6
    _out_3_1 = _tmp0 + _tmp10*_tmp2
    return [_tmp0, _out_0_1, 0, 0, _tmp1, _tmp0, 0, 0, _tmp0, _out_2_1, _out_2_2, _out_2_3, _tmp1, _out_3_1, _tmp10, _tmp8]


def _task_decoupling_rows(_q, _eta, _p):
    """task_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*np.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*np.sin(_tmp5)
    _tmp7 = l1*np.cos(_tmp3)
    _tmp8 = l2*np.cos(_tmp5)
    _tmp9 = _tmp4 + _tmp6
    _tmp10 = _tmp7 + _tmp8
    _out_0_1 = -_tmp1
    _out_2_1 = -_tmp1 - _tmp2*_tmp9
    _out_2_2 = -_tmp9
    _out_2_3 = -_tmp6
    _out_3_1 = _tmp0 + _tmp10*_tmp2
    return [_tmp0, _out_0_1, 0, 0, _tmp1, _tmp0, 0, 0, _tmp0, _out_2_1, _out_2_2, _out_2_3, _tmp1, _out_3_1, _tmp10, _tmp8]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DECOUPLING_PACK = struct.Struct("16d").pack_into


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 4, 4). Operations after CSE: 23.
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp1 = 1.0/l
    _k0 = 2.0 * _tmp1
    _k1 = l * l
    return (_tmp1, _k0, _k1,)


#: (p, _task_drift_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DRIFT_CONSTANTS = [(None, (), None)]


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _c = _TASK_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DRIFT_CONSTANTS[0] = (_p[:], _task_drift_constants(_p), None)
    _tmp1, _k0, _k1, = _c[1]
    _tmp0 = math.sin(phi)
    _tmp4 = math.cos(phi)
    _tmp5 = (u2*u2)
    _tmp7 = _tmp1*(_tmp0*u1*u2 + _tmp4*_tmp5)
    _tmp9 = phi + th1
    _tmp15 = _k0 * u2
    _tmp11 = _tmp5 / _k1 + th1_dot * (_tmp15 + th1_dot)
    _tmp13 = _tmp9 + th2
    _tmp14 = l2*(_tmp11 + th2_dot*(_tmp15 + 2.0*th1_dot + th2_dot))
    _tmp16 = _tmp4 * u1 * u2 - _tmp0 * _tmp5
    _tmp17 = _tmp11*l1
    _out_0_0 = -_tmp7
    _out_1_0 = _tmp1*_tmp16
    _out_2_0 = -_tmp14*math.cos(_tmp13) - _tmp17*math.cos(_tmp9) - _tmp7
    _out_3_0 = _tmp1*_tmp16 - _tmp14*math.sin(_tmp13) - _tmp17*math.sin(_tmp9)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _task_drift_rows(_q, _eta, _p):
    """task_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
    _tmp0 = np.sin(phi)
    _tmp1 = 1/l
    _tmp4 = np.cos(phi)
    _tmp5 = u2**2
    _tmp7 = _tmp1*(_tmp0*u1*u2 + _tmp4*_tmp5)
    _tmp9 = phi + th1
    _tmp15 = 2*_tmp1*u2
    _tmp11 = _tmp5/l**2 + th1_dot*(_tmp15 + th1_dot)
    _tmp13 = _tmp9 + th2
    _tmp14 = l2*(_tmp11 + th2_dot*(_tmp15 + 2*th1_dot + th2_dot))
    _tmp16 = _tmp4 * u1 * u2 - _tmp0 * _tmp5
    _tmp17 = _tmp11*l1
    _out_0_0 = -_tmp7
    _out_1_0 = _tmp1*_tmp16
    _out_2_0 = -_tmp14*np.cos(_tmp13) - _tmp17*np.cos(_tmp9) - _tmp7
    _out_3_0 = _tmp1*_tmp16 - _tmp14*np.sin(_tmp13) - _tmp17*np.sin(_tmp9)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DRIFT_PACK = struct.Struct("4d").pack_into


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 4). Operations after CSE: 45.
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
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _k0 = l1 * l2
    return (_k0,)


#: (p, _task_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, = _q
    _c = _TASK_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _task_det_decoupling_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = _k0 * math.sin(th2)
    return [_out_0_0]


def _task_det_decoupling_rows(_q, _eta, _p):
    """task_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _out_0_0 = l1*l2*np.sin(th2)
    return [_out_0_0]


def task_det_decoupling(q, eta, p):
    r"""Det Phi (task).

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
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _out_2_0 = math.sin(th2)
    return [l1, l2, _out_2_0]


def _task_det_factors_rows(_q, _eta, _p):
    """task_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _out_2_0 = np.sin(th2)
    return [l1, l2, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DET_FACTORS_PACK = struct.Struct("3d").pack_into


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 3). Operations after CSE: 1.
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
            return _batched(_task_det_factors_rows, (_q, _eta, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
    _out = _empty((3,))
    _TASK_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _task_det_factors_D_q_single(_q, _eta, _p):
    """task_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, = _q
    _out_2_4 = math.cos(th2)
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_2_4]


def _task_det_factors_D_q_rows(_q, _eta, _p):
    """task_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, = _q
    _out_2_4 = np.cos(th2)
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_2_4]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DET_FACTORS_D_Q_PACK = struct.Struct("15d").pack_into


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 3, 5). Operations after CSE: 1.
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
            return _batched(_task_det_factors_D_q_rows, (_q, _eta, _p,), (3, 5))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3, 5))[0]
    _out = _empty((3, 5))
    _TASK_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _task_linearizing_torque_constants(_p):
    """The terms of task_linearizing_torque that read the parameters alone."""
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp2 = 1.0/l
    _tmp16 = 1.0/(l*l)
    _tmp24 = m1 + m2
    _tmp71 = l1*m2
    _tmp30 = _tmp71 + lc1*m1
    _tmp72 = lc2*m2
    _tmp64 = J2 + (lc2*lc2)*m2
    _tmp65 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp74 = _tmp64 + _tmp65
    _tmp77 = _tmp71*lc2
    _k0 = d0 * m0
    _k1 = -_tmp2
    _Mr_0_0 = _tmp24 + m0
    _k2 = J0 + d0 * d0 * m0
    _k3 = 2.0 * _tmp2
    return (_tmp2, _tmp16, _tmp24, _tmp71, _tmp30, _tmp72, _tmp64, _tmp65, _tmp74, _tmp77, _k0, _k1, _Mr_0_0, _k2, _k3,)


#: (p, _task_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _task_linearizing_torque_constants(_p), None)
    _tmp2, _tmp16, _tmp24, _tmp71, _tmp30, _tmp72, _tmp64, _tmp65, _tmp74, _tmp77, _k0, _k1, _Mr_0_0, _k2, _k3, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp3 = phi + th1
    _tmp5 = _tmp3 + th2
    _tmp11 = (u2*u2)
    _tmp68 = u1*u2
    _tmp13 = _tmp2*(_tmp0*_tmp11 + _tmp1*_tmp68)
    _tmp15 = (th1_dot*th1_dot)
    _tmp69 = _tmp2*u2
    _tmp70 = 2.0*th1_dot
    _tmp61 = _tmp15 + _tmp69*_tmp70
    _tmp19 = _tmp11*_tmp16 + _tmp61
    _tmp20 = (th2_dot*th2_dot)
    _tmp62 = _tmp20 + 2.0*th2_dot*(_tmp69 + th1_dot)
    _tmp23 = _tmp19 + _tmp62
    _tmp25 = th1 + th2
    _tmp26 = math.sin(_tmp25)
    _tmp73 = _tmp26*_tmp72
    _tmp63 = _tmp30*math.sin(th1) + _tmp73
    _tmp41 = math.cos(_tmp25)
    _tmp75 = _tmp41*_tmp72
    _tmp76 = _tmp30*math.cos(th1) + _tmp75
    _tmp78 = _tmp77*math.cos(th2)
    _tmp79 = 2.0*_tmp78
    _tmp89 = _tmp74 + _tmp79
    _tmp51 = _tmp2*_tmp89 + _tmp76
    _tmp81 = _tmp64 + _tmp78
    _tmp52 = _tmp2*_tmp81 + _tmp75
    _tmp54 = _tmp2 * (_tmp76 + _k0) + _tmp24
    _tmp55 = math.sin(th2)
    _tmp82 = _tmp55*l1
    _tmp58 = _tmp2*_tmp82 + _tmp26
    _tmp83 = l1*math.sin(_tmp3)
    _tmp84 = l2*math.sin(_tmp5)
    _tmp66 = _tmp83 + _tmp84
    _tmp85 = l1*math.cos(_tmp3)
    _tmp86 = l2*math.cos(_tmp5)
    _tmp67 = _tmp85 + _tmp86
    _tmp87 = _tmp0*_tmp68 - _tmp1*_tmp11
    _tmp88 = _k1 * _tmp63
    _Phi_0_1 = -_tmp1
    _Phi_2_1 = -_tmp1 - _tmp2*_tmp66
    _Phi_2_2 = -_tmp66
    _Phi_2_3 = -_tmp84
    _Phi_3_1 = _tmp0 + _tmp2*_tmp67
    _drift_0_0 = -_tmp13
    _drift_1_0 = _tmp2*_tmp87
    _drift_2_0 = -_tmp13 - _tmp19*_tmp85 - _tmp23*_tmp86
    _drift_3_0 = _tmp2 * _tmp87 - _tmp19 * _tmp83 - _tmp23 * _tmp84
    _Mr_0_2 = -_tmp63
    _Mr_0_3 = -_tmp73
    _Mr_1_1 = _tmp16 * (_k2 + _tmp89) + _k3 * _tmp76 + _tmp24
    _Mr_2_0 = -_tmp63
    _Mr_3_0 = -_tmp73
    _Vr_0_0 = -_tmp11*_tmp2*_tmp54 - _tmp61*_tmp76 - _tmp62*_tmp75
    _Vr_1_0 = _tmp2*_tmp54*u1*u2 - _tmp58*_tmp62*_tmp72 - _tmp61*_tmp63
    _Vr_2_0 = _tmp2*(_tmp11*_tmp63 + _tmp68*_tmp76) - _tmp55*_tmp62*_tmp77
    _Vr_3_0 = _tmp72*(_tmp15*_tmp82 + _tmp2*(_tmp11*_tmp58 + u2*(_tmp41*u1 + _tmp70*_tmp82)))
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1] - _drift_1_0
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _s0 = _Phi_2_2*_tmp86
    _s3 = _Phi_2_3*_tmp67
    _s6 = _tmp0 * _s0 - _tmp0 * _s3
    _s7 = _tmp1 * _Phi_2_3 * _tmp67 - _tmp1 * _s0
    _s8 = _tmp1*_Phi_2_1
    _s9 = _tmp0*_tmp1
    _s11 = _tmp1*_Phi_3_1
    _s12 = _tmp0*_tmp0
    _s14 = _Phi_2_3 * _s9 - _Phi_2_3 * _s11 - _tmp86 * _s12 + _tmp86 * _s8
    _s15 = _tmp1 * _Phi_2_2 * _Phi_3_1 + _tmp0 * _tmp0 * _tmp67 - _Phi_2_2 * _s9 - _tmp67 * _s8
    _s22 = _tmp0*_tmp86
    _s23 = _Phi_0_1*_tmp1
    _s24 = _tmp0*_Phi_3_1
    _s25 = _tmp0*_tmp0
    _s26 = _Phi_0_1*_tmp0
    _s27 = _tmp0*_Phi_2_1
    _det = _tmp0 * _s6 + _Phi_0_1 * _s7
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_e_0_0 * _s6 + _e_1_0 * (_Phi_0_1 * _Phi_2_3 * _tmp67 - _Phi_0_1 * _s0))
    _uu_1_0 = _inv * (_e_0_0 * _s7 + _e_1_0 * (_tmp0 * _s0 - _tmp0 * _s3))
    _uu_2_0 = _inv * (_e_0_0 * _s14 + _e_1_0 * (_tmp0 * _Phi_2_3 * _Phi_3_1 + _Phi_0_1 * _tmp0 * _tmp86 - _Phi_2_1 * _s22 - _Phi_2_3 * _s23) + _e_2_0 * (_tmp0 * _s22 - _Phi_0_1 * _tmp1 * _tmp86) + _e_3_0 * (_Phi_0_1 * _tmp1 * _Phi_2_3 - _Phi_2_3 * _s25))
    _uu_3_0 = _inv * (_e_0_0 * _s15 + _e_1_0 * (_Phi_2_2 * _s23 - _Phi_2_2 * _s24 - _tmp67 * _s26 + _tmp67 * _s27) + _e_2_0 * (_Phi_0_1 * _tmp1 * _tmp67 - _tmp67 * _s25) + _e_3_0 * (_Phi_2_2 * _s25 - _Phi_0_1 * _tmp1 * _Phi_2_2))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp88*_uu_1_0 + _Mr_0_2*_uu_2_0 + _Mr_0_3*_uu_3_0
    _Mu_1_0 = _tmp88*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp51*_uu_2_0 + _tmp52*_uu_3_0
    _Mu_2_0 = _Mr_2_0*_uu_0_0 + _tmp51*_uu_1_0 + _tmp89*_uu_2_0 + _tmp81*_uu_3_0
    _Mu_3_0 = _Mr_3_0*_uu_0_0 + _tmp52*_uu_1_0 + _tmp81*_uu_2_0 + _tmp64*_uu_3_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _task_linearizing_torque_rows(_q, _eta, _v, _p):
    """task_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, _, d0, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp5 = _tmp3 + th2
    _tmp11 = u2**2
    _tmp68 = u1*u2
    _tmp13 = _tmp2*(_tmp0*_tmp11 + _tmp1*_tmp68)
    _tmp15 = th1_dot**2
    _tmp16 = 1/l**2
    _tmp69 = _tmp2*u2
    _tmp70 = 2*th1_dot
    _tmp61 = _tmp15 + _tmp69*_tmp70
    _tmp19 = _tmp11*_tmp16 + _tmp61
    _tmp20 = th2_dot**2
    _tmp62 = _tmp20 + 2*th2_dot*(_tmp69 + th1_dot)
    _tmp23 = _tmp19 + _tmp62
    _tmp24 = m1 + m2
    _tmp25 = th1 + th2
    _tmp26 = np.sin(_tmp25)
    _tmp71 = l1*m2
    _tmp30 = _tmp71 + lc1*m1
    _tmp72 = lc2*m2
    _tmp73 = _tmp26*_tmp72
    _tmp63 = _tmp30*np.sin(th1) + _tmp73
    _tmp41 = np.cos(_tmp25)
    _tmp64 = J2 + lc2**2*m2
    _tmp65 = J1 + l1**2*m2 + lc1**2*m1
    _tmp74 = _tmp64 + _tmp65
    _tmp75 = _tmp41*_tmp72
    _tmp76 = _tmp30*np.cos(th1) + _tmp75
    _tmp77 = _tmp71*lc2
    _tmp78 = _tmp77*np.cos(th2)
    _tmp79 = 2*_tmp78
    _tmp89 = _tmp74 + _tmp79
    _tmp51 = _tmp2*_tmp89 + _tmp76
    _tmp81 = _tmp64 + _tmp78
    _tmp52 = _tmp2*_tmp81 + _tmp75
    _tmp54 = _tmp2*(_tmp76 + d0*m0) + _tmp24
    _tmp55 = np.sin(th2)
    _tmp82 = _tmp55*l1
    _tmp58 = _tmp2*_tmp82 + _tmp26
    _tmp83 = l1*np.sin(_tmp3)
    _tmp84 = l2*np.sin(_tmp5)
    _tmp66 = _tmp83 + _tmp84
    _tmp85 = l1*np.cos(_tmp3)
    _tmp86 = l2*np.cos(_tmp5)
    _tmp67 = _tmp85 + _tmp86
    _tmp87 = _tmp0*_tmp68 - _tmp1*_tmp11
    _tmp88 = -_tmp2*_tmp63
    _Phi_0_1 = -_tmp1
    _Phi_2_1 = -_tmp1 - _tmp2*_tmp66
    _Phi_2_2 = -_tmp66
    _Phi_2_3 = -_tmp84
    _Phi_3_1 = _tmp0 + _tmp2*_tmp67
    _drift_0_0 = -_tmp13
    _drift_1_0 = _tmp2*_tmp87
    _drift_2_0 = -_tmp13 - _tmp19*_tmp85 - _tmp23*_tmp86
    _drift_3_0 = _tmp2 * _tmp87 - _tmp19 * _tmp83 - _tmp23 * _tmp84
    _Mr_0_0 = _tmp24 + m0
    _Mr_0_2 = -_tmp63
    _Mr_0_3 = -_tmp73
    _Mr_1_1 = _tmp16 * (J0 + d0 ** 2 * m0 + _tmp89) + 2 * _tmp2 * _tmp76 + _tmp24
    _Mr_2_0 = -_tmp63
    _Mr_3_0 = -_tmp73
    _Vr_0_0 = -_tmp11*_tmp2*_tmp54 - _tmp61*_tmp76 - _tmp62*_tmp75
    _Vr_1_0 = _tmp2*_tmp54*u1*u2 - _tmp58*_tmp62*_tmp72 - _tmp61*_tmp63
    _Vr_2_0 = _tmp2*(_tmp11*_tmp63 + _tmp68*_tmp76) - _tmp55*_tmp62*_tmp77
    _Vr_3_0 = _tmp72*(_tmp15*_tmp82 + _tmp2*(_tmp11*_tmp58 + u2*(_tmp41*u1 + _tmp70*_tmp82)))
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1] - _drift_1_0
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _s0 = _Phi_2_2*_tmp86
    _s3 = _Phi_2_3*_tmp67
    _s6 = _tmp0 * _s0 - _tmp0 * _s3
    _s7 = _tmp1 * _Phi_2_3 * _tmp67 - _tmp1 * _s0
    _s8 = _tmp1*_Phi_2_1
    _s9 = _tmp0*_tmp1
    _s11 = _tmp1*_Phi_3_1
    _s12 = _tmp0*_tmp0
    _s14 = _Phi_2_3 * _s9 - _Phi_2_3 * _s11 - _tmp86 * _s12 + _tmp86 * _s8
    _s15 = _tmp1 * _Phi_2_2 * _Phi_3_1 + _tmp0 * _tmp0 * _tmp67 - _Phi_2_2 * _s9 - _tmp67 * _s8
    _s22 = _tmp0*_tmp86
    _s23 = _Phi_0_1*_tmp1
    _s24 = _tmp0*_Phi_3_1
    _s25 = _tmp0*_tmp0
    _s26 = _Phi_0_1*_tmp0
    _s27 = _tmp0*_Phi_2_1
    _det = _tmp0 * _s6 + _Phi_0_1 * _s7
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_e_0_0 * _s6 + _e_1_0 * (_Phi_0_1 * _Phi_2_3 * _tmp67 - _Phi_0_1 * _s0))
    _uu_1_0 = _inv * (_e_0_0 * _s7 + _e_1_0 * (_tmp0 * _s0 - _tmp0 * _s3))
    _uu_2_0 = _inv * (_e_0_0 * _s14 + _e_1_0 * (_tmp0 * _Phi_2_3 * _Phi_3_1 + _Phi_0_1 * _tmp0 * _tmp86 - _Phi_2_1 * _s22 - _Phi_2_3 * _s23) + _e_2_0 * (_tmp0 * _s22 - _Phi_0_1 * _tmp1 * _tmp86) + _e_3_0 * (_Phi_0_1 * _tmp1 * _Phi_2_3 - _Phi_2_3 * _s25))
    _uu_3_0 = _inv * (_e_0_0 * _s15 + _e_1_0 * (_Phi_2_2 * _s23 - _Phi_2_2 * _s24 - _tmp67 * _s26 + _tmp67 * _s27) + _e_2_0 * (_Phi_0_1 * _tmp1 * _tmp67 - _tmp67 * _s25) + _e_3_0 * (_Phi_2_2 * _s25 - _Phi_0_1 * _tmp1 * _Phi_2_2))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp88*_uu_1_0 + _Mr_0_2*_uu_2_0 + _Mr_0_3*_uu_3_0
    _Mu_1_0 = _tmp88*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp51*_uu_2_0 + _tmp52*_uu_3_0
    _Mu_2_0 = _Mr_2_0*_uu_0_0 + _tmp51*_uu_1_0 + _tmp89*_uu_2_0 + _tmp81*_uu_3_0
    _Mu_3_0 = _Mr_3_0*_uu_0_0 + _tmp52*_uu_1_0 + _tmp81*_uu_2_0 + _tmp64*_uu_3_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_LINEARIZING_TORQUE_PACK = struct.Struct("4d").pack_into


def task_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task).

    Returns shape (..., 4). Operations after CSE: 151.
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
