# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f50bf74df959a40a0516d8d1fc307bee2851244a4e20b5244cea007b06749712
# content:  sha256:f88f20223f3f4c552076e7b9fb7e42d0f98149be5aaff7957cc566ba9208ebac
r"""UR5 arm (example-robot-data URDF): NumPy kernels.

Source: URDF ur5_robot.urdf (robot 'ur5'), imported by derive/urdf.

Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

import numpy as np

MODEL = "ur5"
PARAMS = ("g", )
DEFAULTS = np.array([9.81, ])
COORDINATES = ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3", )
SPEEDS = ("shoulder_pan_dot", "shoulder_lift_dot", "elbow_dot", "wrist_1_dot", "wrist_2_dot", "wrist_3_dot", )
INPUTS = ("tau_shoulder_pan", "tau_shoulder_lift", "tau_elbow", "tau_wrist_1", "tau_wrist_2", "tau_wrist_3", )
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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 222},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 484},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "input matrix E(q)", "ops": 0},
    "null_space": {"args": ["q", "p"], "shape": [6, 6], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 0},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "reduced mass matrix S^T M S", "ops": 222},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 484},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 254},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [12], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 579},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [6], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 703},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 22},
    "gravity": {"args": ["q", "p"], "shape": [6], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 36},
    "reduced_gravity": {"args": ["q", "p"], "shape": [6], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 36},
    "posture_links": {"args": ["q", "p"], "shape": [60], "meaning": "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", "blocks": {"base_link_base_fixed_joint": {"offset": 42, "shape": [2, 3]}, "ee_fixed_joint": {"offset": 36, "shape": [2, 3]}, "elbow_joint": {"offset": 12, "shape": [2, 3]}, "shoulder_lift_joint": {"offset": 6, "shape": [2, 3]}, "shoulder_pan_joint": {"offset": 0, "shape": [2, 3]}, "world_joint": {"offset": 54, "shape": [2, 3]}, "wrist_1_joint": {"offset": 18, "shape": [2, 3]}, "wrist_2_joint": {"offset": 24, "shape": [2, 3]}, "wrist_3_joint": {"offset": 30, "shape": [2, 3]}, "wrist_3_link_tool0_fixed_joint": {"offset": 48, "shape": [2, 3]}}, "ops": 130},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    _out_5_5 = 85682365727/5000000000000
    return (_out_5_5,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _out_5_5, = _c[1]
    _tmp0 = math.cos(elbow)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = math.sin(wrist_1)
    _tmp4 = math.cos(wrist_1)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.cos(shoulder_lift)
    _tmp7 = (_tmp6*_tmp6)
    _tmp9 = math.cos(wrist_2)
    _tmp10 = (_tmp9*_tmp9)
    _tmp15 = math.cos(wrist_3)
    _tmp16 = (_tmp15*_tmp15)
    _tmp25 = math.sin(shoulder_lift)
    _tmp26 = math.sin(elbow)
    _tmp135 = _tmp16 - 1.0
    _tmp136 = _tmp10*_tmp135
    _tmp142 = (83427634273/5000000000000)*_tmp136
    _tmp77 = math.sin(wrist_2)
    _tmp102 = _tmp2*_tmp6 + _tmp25*_tmp4
    _tmp103 = _tmp102*_tmp26
    _tmp104 = _tmp2*_tmp25
    _tmp137 = _tmp4*_tmp6
    _tmp105 = _tmp104 - _tmp137
    _tmp106 = _tmp15*math.sin(wrist_3)
    _tmp107 = (83427634273/5000000000000)*_tmp77
    _tmp138 = _tmp0*_tmp105
    _tmp139 = _tmp0*_tmp102
    _tmp85 = -7764815301 / 4000000000000 * _tmp103 + _tmp107 * (_tmp106 * (_tmp103 + _tmp138) + _tmp9 * (_tmp26 * (_tmp105 * _tmp16 - _tmp104 + _tmp137) - _tmp135 * _tmp139)) - 7764815301 / 4000000000000 * _tmp138
    _tmp86 = (61714095293/800000000000)*_tmp0*_tmp25 + (61714095293/800000000000)*_tmp26*_tmp6 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp108 = _tmp106*_tmp9
    _tmp109 = 83427634273.0*_tmp108
    _tmp110 = 83427634273.0*_tmp16 + 1182782365727.0
    _tmp111 = _tmp109*_tmp25 - _tmp110*_tmp6
    _tmp112 = _tmp109*_tmp6 + _tmp110*_tmp25
    _tmp91 = 1 / 5000000000000 * _tmp0 * (_tmp111 * _tmp4 + _tmp112 * _tmp2) + 1 / 5000000000000 * _tmp26 * (_tmp112 * _tmp4 - _tmp111 * _tmp2)
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp105*_tmp26 - _tmp139)
    _tmp113 = (83427634273/5000000000000)*_tmp16
    _tmp93 = _tmp113 - _tmp142
    _tmp94 = (5580849843/400000000000)*_tmp2 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp114 = _tmp26*_tmp4
    _tmp96 = (60468099/8000000000)*_tmp0*_tmp2 + (60468099/8000000000)*_tmp114
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp115 = _tmp108*_tmp4
    _tmp117 = 333710537092.0*_tmp16 + 4296223275405.0
    _tmp143 = _tmp117 + 333710537092.0*_tmp136
    _tmp119 = 2.0*_tmp5
    _tmp120 = _tmp119 - 1.0
    _tmp121 = 333710537092.0*_tmp108
    _tmp122 = 4296223275405.0*_tmp5
    _tmp123 = _tmp2*(667421074184.0*_tmp115 + 139521246075.0)
    _tmp140 = _tmp120*_tmp16
    _tmp126 = 166855268546.0*_tmp10
    _tmp144 = _tmp122 - _tmp123 + 166855268546.0*_tmp140
    _tmp127 = _tmp126*(_tmp120 - _tmp140) - _tmp144
    _tmp128 = _tmp127 - 3767457879045.0
    _tmp129 = 2.0*_tmp1
    _tmp131 = 75585123750.0*_tmp2
    _tmp133 = _tmp106*_tmp107
    _tmp134 = (85682365727/5000000000000)*_tmp9
    _tmp141 = _tmp120*_tmp121
    _tmp146 = _tmp143*_tmp2 + 139521246075.0
    _tmp147 = 1.0 - _tmp129
    _out_0_0 = 1 / 10000000000000 * _tmp0 * _tmp26 * (_tmp141 + _tmp146 * _tmp4) + 1 / 10000000000000 * _tmp1 * _tmp128 - _tmp142 + 1 / 20000000000000 * _tmp143 * _tmp5 - 1 / 10000000000000 * _tmp2 * (333710537092.0 * _tmp115 + 139521246075.0) + 1 / 10000000000000 * _tmp25 * _tmp6 * (_tmp141 * _tmp147 + 2.0 * _tmp26 * (_tmp0 * _tmp128 + _tmp131 - 6794726918750.0) + _tmp4 * (-151170247500.0 * _tmp0 - 279042492150.0 * _tmp1 + _tmp143 * _tmp147 * _tmp2 + 139521246075.0)) + 1 / 10000000000000 * _tmp7 * (2.0 * _tmp0 * (_tmp26 * (-_tmp141 - _tmp146 * _tmp4) - _tmp131 + 6794726918750.0) - 151170247500.0 * _tmp114 + _tmp127 + _tmp129 * (_tmp126 * (_tmp140 - _tmp119 + 1.0) + _tmp144 + 3767457879045.0) + 13782737505055.0) + 20623041469853 / 20000000000000
    _out_1_1 = (17/4000000000)*_tmp0*(319751855.0 - 3556947.0*_tmp2) - 60468099/4000000000*_tmp114 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = _tmp142 - _tmp113 + 1031403344919 / 4000000000000
    _out_4_4 = _tmp113 + 1182782365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp133, _tmp134, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp133, _tmp134, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp133, _tmp134, _tmp91, _tmp133, _tmp133, _tmp133, _out_4_4, 0, _tmp92, _tmp134, _tmp134, _tmp134, 0, _out_5_5]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp2 = np.sin(wrist_1)
    _tmp4 = np.cos(wrist_1)
    _tmp5 = _tmp4**2
    _tmp6 = np.cos(shoulder_lift)
    _tmp7 = _tmp6**2
    _tmp9 = np.cos(wrist_2)
    _tmp10 = _tmp9**2
    _tmp15 = np.cos(wrist_3)
    _tmp16 = _tmp15**2
    _tmp25 = np.sin(shoulder_lift)
    _tmp26 = np.sin(elbow)
    _tmp135 = _tmp16 - 1
    _tmp136 = _tmp10*_tmp135
    _tmp142 = (83427634273/5000000000000)*_tmp136
    _tmp77 = np.sin(wrist_2)
    _tmp102 = _tmp2*_tmp6 + _tmp25*_tmp4
    _tmp103 = _tmp102*_tmp26
    _tmp104 = _tmp2*_tmp25
    _tmp137 = _tmp4*_tmp6
    _tmp105 = _tmp104 - _tmp137
    _tmp106 = _tmp15*np.sin(wrist_3)
    _tmp107 = (83427634273/5000000000000)*_tmp77
    _tmp138 = _tmp0*_tmp105
    _tmp139 = _tmp0*_tmp102
    _tmp85 = -7764815301 / 4000000000000 * _tmp103 + _tmp107 * (_tmp106 * (_tmp103 + _tmp138) + _tmp9 * (_tmp26 * (_tmp105 * _tmp16 - _tmp104 + _tmp137) - _tmp135 * _tmp139)) - 7764815301 / 4000000000000 * _tmp138
    _tmp86 = (61714095293/800000000000)*_tmp0*_tmp25 + (61714095293/800000000000)*_tmp26*_tmp6 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp108 = _tmp106*_tmp9
    _tmp109 = 83427634273*_tmp108
    _tmp110 = 83427634273*_tmp16 + 1182782365727
    _tmp111 = _tmp109*_tmp25 - _tmp110*_tmp6
    _tmp112 = _tmp109*_tmp6 + _tmp110*_tmp25
    _tmp91 = 1 / 5000000000000 * _tmp0 * (_tmp111 * _tmp4 + _tmp112 * _tmp2) + 1 / 5000000000000 * _tmp26 * (_tmp112 * _tmp4 - _tmp111 * _tmp2)
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp105*_tmp26 - _tmp139)
    _tmp113 = (83427634273/5000000000000)*_tmp16
    _tmp93 = _tmp113 - _tmp142
    _tmp94 = (5580849843/400000000000)*_tmp2 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp114 = _tmp26*_tmp4
    _tmp96 = (60468099/8000000000)*_tmp0*_tmp2 + (60468099/8000000000)*_tmp114
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp115 = _tmp108*_tmp4
    _tmp117 = 333710537092*_tmp16 + 4296223275405
    _tmp143 = _tmp117 + 333710537092*_tmp136
    _tmp119 = 2*_tmp5
    _tmp120 = _tmp119 - 1
    _tmp121 = 333710537092*_tmp108
    _tmp122 = 4296223275405*_tmp5
    _tmp123 = _tmp2*(667421074184*_tmp115 + 139521246075)
    _tmp140 = _tmp120*_tmp16
    _tmp126 = 166855268546*_tmp10
    _tmp144 = _tmp122 - _tmp123 + 166855268546*_tmp140
    _tmp127 = _tmp126*(_tmp120 - _tmp140) - _tmp144
    _tmp128 = _tmp127 - 3767457879045
    _tmp129 = 2*_tmp1
    _tmp131 = 75585123750*_tmp2
    _tmp133 = _tmp106*_tmp107
    _tmp134 = (85682365727/5000000000000)*_tmp9
    _tmp141 = _tmp120*_tmp121
    _tmp146 = _tmp143*_tmp2 + 139521246075
    _tmp147 = 1 - _tmp129
    _out_0_0 = 1 / 10000000000000 * _tmp0 * _tmp26 * (_tmp141 + _tmp146 * _tmp4) + 1 / 10000000000000 * _tmp1 * _tmp128 - _tmp142 + 1 / 20000000000000 * _tmp143 * _tmp5 - 1 / 10000000000000 * _tmp2 * (333710537092 * _tmp115 + 139521246075) + 1 / 10000000000000 * _tmp25 * _tmp6 * (_tmp141 * _tmp147 + 2 * _tmp26 * (_tmp0 * _tmp128 + _tmp131 - 6794726918750) + _tmp4 * (-151170247500 * _tmp0 - 279042492150 * _tmp1 + _tmp143 * _tmp147 * _tmp2 + 139521246075)) + 1 / 10000000000000 * _tmp7 * (2 * _tmp0 * (_tmp26 * (-_tmp141 - _tmp146 * _tmp4) - _tmp131 + 6794726918750) - 151170247500 * _tmp114 + _tmp127 + _tmp129 * (_tmp126 * (_tmp140 - _tmp119 + 1) + _tmp144 + 3767457879045) + 13782737505055) + 20623041469853 / 20000000000000
    _out_1_1 = (17/4000000000)*_tmp0*(319751855 - 3556947*_tmp2) - 60468099/4000000000*_tmp114 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = _tmp142 - _tmp113 + 1031403344919 / 4000000000000
    _out_4_4 = _tmp113 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp133, _tmp134, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp133, _tmp134, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp133, _tmp134, _tmp91, _tmp133, _tmp133, _tmp133, _out_4_4, 0, _tmp92, _tmp134, _tmp134, _tmp134, 0, _out_5_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("36d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6). Operations after CSE: 222.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_mass_matrix_rows, (_q, _p,), (6, 6))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_mass_matrix_rows, (_q[None, :], _p[None, :], ), (6, 6))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _MASS_MATRIX_CONSTANTS[0]
        _MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6, 6))
    _MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    _tmp0 = math.sin(wrist_2)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.cos(shoulder_lift)
    _tmp3 = math.cos(wrist_1)
    _tmp6 = math.sin(shoulder_lift)
    _tmp7 = math.cos(elbow)
    _tmp10 = math.sin(wrist_1)
    _tmp13 = math.cos(wrist_3)
    _tmp14 = math.sin(wrist_3)
    _tmp24 = (_tmp13*_tmp13)
    _tmp28 = math.cos(wrist_2)
    _tmp347 = _tmp13*_tmp14
    _tmp348 = _tmp28*_tmp347
    _tmp349 = _tmp2*_tmp348
    _tmp220 = _tmp24*_tmp6 + _tmp349
    _tmp350 = _tmp348*_tmp6
    _tmp222 = _tmp350 - _tmp2 * _tmp24
    _tmp31 = 83427634273.0 * _tmp1 * (_tmp220 * _tmp3 - _tmp10 * _tmp222) + 83427634273.0 * _tmp7 * (_tmp10 * _tmp220 + _tmp222 * _tmp3)
    _tmp351 = _tmp10*_tmp2
    _tmp352 = _tmp3*_tmp6
    _tmp314 = _tmp351 + _tmp352
    _tmp315 = _tmp10*_tmp6 - _tmp2*_tmp3
    _tmp353 = _tmp1*_tmp314
    _tmp354 = _tmp315*_tmp7
    _tmp355 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp355*(_tmp31 + 1127365727.0*_tmp353 + 1127365727.0*_tmp354)
    _tmp54 = (_tmp28*_tmp28)
    _tmp231 = _tmp24 - 1.0
    _tmp356 = _tmp1*_tmp315
    _tmp357 = _tmp314*_tmp7
    _tmp358 = _tmp356 - _tmp357
    _tmp56 = 83427634273.0*_tmp231*_tmp358*_tmp54
    _tmp359 = 83427634273.0*_tmp24
    _tmp236 = _tmp359 + 549677365727.0
    _tmp360 = (1/2500000000000)*wrist_2_dot
    _tmp57 = _tmp360 * (_tmp56 - _tmp236 * _tmp358)
    _tmp361 = _tmp353 + _tmp354
    _tmp362 = _tmp231*_tmp28
    _tmp363 = _tmp347*_tmp358 - _tmp361*_tmp362
    _tmp364 = 333710537092.0*_tmp0
    _tmp406 = _tmp363*_tmp364
    _tmp74 = 38824076505.0 * _tmp357 - 38824076505.0 * _tmp356 + _tmp406
    _tmp78 = (wrist_1_dot*wrist_1_dot)
    _tmp365 = _tmp1*_tmp6
    _tmp80 = 1542852382325.0*_tmp2*_tmp7 - 1542852382325.0*_tmp365 - _tmp74
    _tmp81 = (elbow_dot*elbow_dot)
    _tmp82 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp84 = (_tmp7*_tmp7)
    _tmp85 = (_tmp2*_tmp2)
    _tmp86 = (_tmp3*_tmp3)
    _tmp366 = 2.0*_tmp85
    _tmp245 = _tmp366 - 1.0
    _tmp367 = 2.0*_tmp84
    _tmp331 = _tmp367 - 1.0
    _tmp368 = 2.0*_tmp86
    _tmp251 = _tmp368 - 1.0
    _tmp369 = _tmp351*_tmp352
    _tmp256 = _tmp251 + 4.0*_tmp369
    _tmp335 = _tmp251*_tmp366 - _tmp256
    _tmp370 = _tmp1*_tmp7
    _tmp371 = _tmp335*_tmp370
    _tmp372 = _tmp10*_tmp3
    _tmp373 = _tmp2*_tmp6
    _tmp374 = _tmp245*_tmp372 + _tmp251*_tmp373
    _tmp259 = -_tmp331*_tmp374 - _tmp371
    _tmp375 = _tmp335*_tmp84
    _tmp376 = _tmp251*_tmp85
    _tmp377 = 2.0*_tmp370*_tmp374
    _tmp378 = 2.0*_tmp369
    _tmp263 = _tmp375 - _tmp376 - _tmp377 + _tmp378 + _tmp86
    _tmp264 = _tmp263 - 1.0
    _tmp112 = _tmp259*_tmp347 + _tmp28*(_tmp24*_tmp264 - _tmp375 + _tmp376 + _tmp377 - _tmp378 - _tmp86 + 1.0)
    _tmp125 = _tmp28*(2.0*_tmp24*(_tmp371 + _tmp372*(_tmp245*_tmp367 - _tmp366 + 1.0) + _tmp373*(_tmp251*_tmp367 - _tmp368 + 1.0)) + _tmp259) + _tmp347*(_tmp263 + _tmp264*_tmp54)
    _tmp379 = _tmp2*_tmp365*_tmp7
    _tmp407 = _tmp245*_tmp331
    _tmp268 = _tmp407 - 4.0 * _tmp379
    _tmp346 = _tmp245*_tmp370 + _tmp331*_tmp373
    _tmp380 = 333710537092.0*_tmp54
    _tmp381 = 333710537092.0*_tmp348
    _tmp382 = 8592446550810.0*_tmp85
    _tmp383 = 8592446550810.0*_tmp84
    _tmp384 = 1334842148368.0*_tmp348
    _tmp173 = 333710537092.0 * _tmp24 * _tmp259 * (_tmp54 + 1.0) + _tmp268 * _tmp381 + _tmp3 * (_tmp10 * (_tmp268 * _tmp380 - _tmp245 * _tmp383 + _tmp346 * _tmp384 + 17184893101620.0 * _tmp379 + _tmp382 - 4296223275405.0) - 139521246075.0) - _tmp346 * _tmp380 + _tmp368 * (_tmp370 * (_tmp245 * _tmp380 + _tmp373 * _tmp384 - _tmp382 + 4296223275405.0) + _tmp373 * (_tmp331 * _tmp380 - _tmp383 + 4296223275405.0) - _tmp381 * _tmp407)
    _tmp385 = _tmp2*_tmp352
    _tmp386 = _tmp3*_tmp85
    _tmp387 = _tmp351*_tmp6
    _tmp174 = 151170247500.0 * _tmp1 * (_tmp10 * _tmp85 + _tmp385) + _tmp173 + 151170247500.0 * _tmp7 * (_tmp387 - _tmp386)
    _tmp388 = 9301416405.0*_tmp10
    _tmp175 = _tmp174 + 139521246075.0 * _tmp3 * (_tmp85 - _tmp245 * _tmp84) + 15.0 * _tmp370 * (_tmp245 * _tmp388 + 18602832810.0 * _tmp385 + 572829770054.0 * _tmp85 - 286414885027.0) + 15.0 * _tmp373 * (_tmp331 * _tmp388 + 572829770054.0 * _tmp84 - 286414885027.0)
    _tmp389 = _tmp245*_tmp3
    _tmp390 = 3100472135.0*_tmp10
    _tmp391 = 2.0*_tmp373
    _tmp181 = 90.0 * _tmp370 * (_tmp245 * _tmp390 + 6200944270.0 * _tmp385 - 167442572402.0 * _tmp85 + 83721286201.0) + 279042492150.0 * _tmp386 - 279042492150.0 * _tmp387 + 90.0 * _tmp84 * (_tmp391 * (_tmp390 - 83721286201.0) - 3100472135.0 * _tmp389)
    _tmp182 = _tmp174 - 13589453837500.0 * _tmp1 * _tmp85 + _tmp181 + 10.0 * _tmp373 * (753491575809.0 - 1358945383750.0 * _tmp7)
    _tmp392 = 3556947.0*_tmp10
    _tmp281 = _tmp392 - 319751855.0
    _tmp183 = 42500.0*_tmp1*(_tmp245*_tmp392 + 7113894.0*_tmp385 - 639503710.0*_tmp85 + 319751855.0) + _tmp173 + _tmp181 - 27565475010110.0*_tmp373 + 42500.0*_tmp7*(_tmp281*_tmp391 - 3556947.0*_tmp389)
    _tmp184 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp186 = 3556947.0 * _tmp3 * _tmp7 - _tmp1 * _tmp281
    _tmp188 = _tmp3 * (1700.0 * _tmp7 + 1569.0) - 1700.0 * _tmp1 * _tmp10
    _tmp283 = 83427634273.0*_tmp349 + 633105000000.0*_tmp6
    _tmp284 = 83427634273.0 * _tmp350 - 633105000000.0 * _tmp2
    _tmp194 = _tmp1*(_tmp10*_tmp283 + _tmp284*_tmp3) + _tmp56 + _tmp7*(_tmp10*_tmp284 - _tmp283*_tmp3)
    _tmp197 = _tmp31 - 84555000000.0*_tmp353 - 84555000000.0*_tmp354
    _tmp201 = _tmp54 - 1.0
    _tmp286 = elbow_dot + shoulder_lift_dot
    _tmp287 = _tmp286 + wrist_1_dot
    _tmp291 = _tmp359 - 84555000000.0
    _tmp393 = _tmp197*shoulder_pan_dot
    _tmp394 = 83427634273.0*_tmp347
    _tmp395 = 2.0*shoulder_pan_dot
    _tmp396 = 83427634273.0*wrist_2_dot
    _tmp397 = 83427634273.0*_tmp362
    _tmp205 = _tmp355 * (_tmp0 * _tmp393 - _tmp201 * _tmp287 * _tmp394) + 1 / 5000000000000 * wrist_2_dot * (2.0 * _tmp0 * (_tmp291 * wrist_3_dot - _tmp287 * _tmp397) + _tmp194 * _tmp395 + _tmp348 * _tmp396)
    _tmp293 = _tmp359 + 1127365727.0
    _tmp294 = -_tmp361*_tmp394
    _tmp398 = -_tmp28*_tmp358
    _tmp216 = _tmp293*_tmp398 + _tmp294
    _tmp295 = 10000000000000.0*_tmp57 - _tmp74*wrist_1_dot
    _tmp297 = 7764815301.0*_tmp10 - 308570476465.0
    _tmp399 = 2.0*elbow_dot
    _tmp301 = _tmp399*shoulder_lift_dot + _tmp81
    _tmp400 = 2.0*wrist_1_dot
    _tmp303 = _tmp286*_tmp400 + _tmp78
    _tmp307 = _tmp399*(shoulder_lift_dot + wrist_1_dot) + _tmp400*shoulder_lift_dot + _tmp78 + _tmp81 + _tmp82
    _tmp401 = (1/5000000000000)*_tmp0
    _tmp403 = (1/20000000000000)*_tmp184
    _tmp404 = (3556947/800000000000)*_tmp188
    _tmp405 = (5580849843/800000000000)*_tmp3
    _out_0_0 = _tmp355 * wrist_2_dot * (_tmp291 * _tmp398 + _tmp294) + _tmp401 * (5000000000000.0 * _tmp287 * _tmp33 + _tmp396 * (_tmp13 * _tmp14 * _tmp358 * wrist_2_dot - _tmp112 * _tmp395)) + _tmp57 * wrist_1_dot - 1 / 20000000000000 * _tmp74 * _tmp78 + 1 / 20000000000000 * _tmp80 * _tmp81 + 1 / 20000000000000 * _tmp82 * (5.0 * _tmp2 * (-7764815301.0 * _tmp1 * _tmp3 - _tmp297 * _tmp7 + 1633996835500.0) - _tmp406 + 5.0 * _tmp6 * (_tmp1 * _tmp297 - 7764815301.0 * _tmp3 * _tmp7)) + 1 / 10000000000000 * elbow_dot * (_tmp182 * shoulder_pan_dot + _tmp295 + _tmp80 * shoulder_lift_dot) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp183 * shoulder_pan_dot + _tmp295) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp175 * wrist_1_dot - 333710537092.0 * _tmp125 * wrist_3_dot)
    _out_1_0 = -_tmp183*_tmp403 - 17/8000000000*_tmp186*_tmp301 + _tmp205 - _tmp303*_tmp404
    _out_2_0 = 17 / 8000000000 * _tmp186 * _tmp82 - _tmp182 * _tmp403 + _tmp205 - _tmp303 * _tmp405
    _out_3_0 = _tmp205 - _tmp175 * _tmp403 + _tmp301 * _tmp405 + _tmp404 * _tmp82
    _out_4_0 = -83427634273 / 2500000000000 * _tmp347 * wrist_2_dot * wrist_3_dot + _tmp401 * (83427634273.0 * _tmp112 * _tmp184 + 2.0 * _tmp287 * _tmp293 * wrist_3_dot + _tmp307 * _tmp397) + 1 / 2500000000000 * shoulder_pan_dot * (_tmp216 * wrist_3_dot - _tmp194 * _tmp287)
    _out_5_0 = -1/2500000000000*_tmp0*_tmp287*(_tmp293*wrist_2_dot + _tmp393) + (83427634273/5000000000000)*_tmp125*_tmp184 + (83427634273/5000000000000)*_tmp13*_tmp14*(_tmp201*_tmp307 + (wrist_2_dot*wrist_2_dot)) - _tmp216*_tmp360*shoulder_pan_dot
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    _tmp0 = np.sin(wrist_2)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.cos(shoulder_lift)
    _tmp3 = np.cos(wrist_1)
    _tmp6 = np.sin(shoulder_lift)
    _tmp7 = np.cos(elbow)
    _tmp10 = np.sin(wrist_1)
    _tmp13 = np.cos(wrist_3)
    _tmp14 = np.sin(wrist_3)
    _tmp24 = _tmp13**2
    _tmp28 = np.cos(wrist_2)
    _tmp347 = _tmp13*_tmp14
    _tmp348 = _tmp28*_tmp347
    _tmp349 = _tmp2*_tmp348
    _tmp220 = _tmp24*_tmp6 + _tmp349
    _tmp350 = _tmp348*_tmp6
    _tmp222 = _tmp350 - _tmp2 * _tmp24
    _tmp31 = 83427634273 * _tmp1 * (_tmp220 * _tmp3 - _tmp10 * _tmp222) + 83427634273 * _tmp7 * (_tmp10 * _tmp220 + _tmp222 * _tmp3)
    _tmp351 = _tmp10*_tmp2
    _tmp352 = _tmp3*_tmp6
    _tmp314 = _tmp351 + _tmp352
    _tmp315 = _tmp10*_tmp6 - _tmp2*_tmp3
    _tmp353 = _tmp1*_tmp314
    _tmp354 = _tmp315*_tmp7
    _tmp355 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp355*(_tmp31 + 1127365727*_tmp353 + 1127365727*_tmp354)
    _tmp54 = _tmp28**2
    _tmp231 = _tmp24 - 1
    _tmp356 = _tmp1*_tmp315
    _tmp357 = _tmp314*_tmp7
    _tmp358 = _tmp356 - _tmp357
    _tmp56 = 83427634273*_tmp231*_tmp358*_tmp54
    _tmp359 = 83427634273*_tmp24
    _tmp236 = _tmp359 + 549677365727
    _tmp360 = (1/2500000000000)*wrist_2_dot
    _tmp57 = _tmp360 * (_tmp56 - _tmp236 * _tmp358)
    _tmp361 = _tmp353 + _tmp354
    _tmp362 = _tmp231*_tmp28
    _tmp363 = _tmp347*_tmp358 - _tmp361*_tmp362
    _tmp364 = 333710537092*_tmp0
    _tmp406 = _tmp363*_tmp364
    _tmp74 = 38824076505 * _tmp357 - 38824076505 * _tmp356 + _tmp406
    _tmp78 = wrist_1_dot**2
    _tmp365 = _tmp1*_tmp6
    _tmp80 = 1542852382325*_tmp2*_tmp7 - 1542852382325*_tmp365 - _tmp74
    _tmp81 = elbow_dot**2
    _tmp82 = shoulder_lift_dot**2
    _tmp84 = _tmp7**2
    _tmp85 = _tmp2**2
    _tmp86 = _tmp3**2
    _tmp366 = 2*_tmp85
    _tmp245 = _tmp366 - 1
    _tmp367 = 2*_tmp84
    _tmp331 = _tmp367 - 1
    _tmp368 = 2*_tmp86
    _tmp251 = _tmp368 - 1
    _tmp369 = _tmp351*_tmp352
    _tmp256 = _tmp251 + 4*_tmp369
    _tmp335 = _tmp251*_tmp366 - _tmp256
    _tmp370 = _tmp1*_tmp7
    _tmp371 = _tmp335*_tmp370
    _tmp372 = _tmp10*_tmp3
    _tmp373 = _tmp2*_tmp6
    _tmp374 = _tmp245*_tmp372 + _tmp251*_tmp373
    _tmp259 = -_tmp331*_tmp374 - _tmp371
    _tmp375 = _tmp335*_tmp84
    _tmp376 = _tmp251*_tmp85
    _tmp377 = 2*_tmp370*_tmp374
    _tmp378 = 2*_tmp369
    _tmp263 = _tmp375 - _tmp376 - _tmp377 + _tmp378 + _tmp86
    _tmp264 = _tmp263 - 1
    _tmp112 = _tmp259*_tmp347 + _tmp28*(_tmp24*_tmp264 - _tmp375 + _tmp376 + _tmp377 - _tmp378 - _tmp86 + 1)
    _tmp125 = _tmp28*(2*_tmp24*(_tmp371 + _tmp372*(_tmp245*_tmp367 - _tmp366 + 1) + _tmp373*(_tmp251*_tmp367 - _tmp368 + 1)) + _tmp259) + _tmp347*(_tmp263 + _tmp264*_tmp54)
    _tmp379 = _tmp2*_tmp365*_tmp7
    _tmp407 = _tmp245*_tmp331
    _tmp268 = _tmp407 - 4 * _tmp379
    _tmp346 = _tmp245*_tmp370 + _tmp331*_tmp373
    _tmp380 = 333710537092*_tmp54
    _tmp381 = 333710537092*_tmp348
    _tmp382 = 8592446550810*_tmp85
    _tmp383 = 8592446550810*_tmp84
    _tmp384 = 1334842148368*_tmp348
    _tmp173 = 333710537092 * _tmp24 * _tmp259 * (_tmp54 + 1) + _tmp268 * _tmp381 + _tmp3 * (_tmp10 * (_tmp268 * _tmp380 - _tmp245 * _tmp383 + _tmp346 * _tmp384 + 17184893101620 * _tmp379 + _tmp382 - 4296223275405) - 139521246075) - _tmp346 * _tmp380 + _tmp368 * (_tmp370 * (_tmp245 * _tmp380 + _tmp373 * _tmp384 - _tmp382 + 4296223275405) + _tmp373 * (_tmp331 * _tmp380 - _tmp383 + 4296223275405) - _tmp381 * _tmp407)
    _tmp385 = _tmp2*_tmp352
    _tmp386 = _tmp3*_tmp85
    _tmp387 = _tmp351*_tmp6
    _tmp174 = 151170247500 * _tmp1 * (_tmp10 * _tmp85 + _tmp385) + _tmp173 + 151170247500 * _tmp7 * (_tmp387 - _tmp386)
    _tmp388 = 9301416405*_tmp10
    _tmp175 = _tmp174 + 139521246075 * _tmp3 * (_tmp85 - _tmp245 * _tmp84) + 15 * _tmp370 * (_tmp245 * _tmp388 + 18602832810 * _tmp385 + 572829770054 * _tmp85 - 286414885027) + 15 * _tmp373 * (_tmp331 * _tmp388 + 572829770054 * _tmp84 - 286414885027)
    _tmp389 = _tmp245*_tmp3
    _tmp390 = 3100472135*_tmp10
    _tmp391 = 2*_tmp373
    _tmp181 = 90 * _tmp370 * (_tmp245 * _tmp390 + 6200944270 * _tmp385 - 167442572402 * _tmp85 + 83721286201) + 279042492150 * _tmp386 - 279042492150 * _tmp387 + 90 * _tmp84 * (_tmp391 * (_tmp390 - 83721286201) - 3100472135 * _tmp389)
    _tmp182 = _tmp174 - 13589453837500 * _tmp1 * _tmp85 + _tmp181 + 10 * _tmp373 * (753491575809 - 1358945383750 * _tmp7)
    _tmp392 = 3556947*_tmp10
    _tmp281 = _tmp392 - 319751855
    _tmp183 = 42500*_tmp1*(_tmp245*_tmp392 + 7113894*_tmp385 - 639503710*_tmp85 + 319751855) + _tmp173 + _tmp181 - 27565475010110*_tmp373 + 42500*_tmp7*(_tmp281*_tmp391 - 3556947*_tmp389)
    _tmp184 = shoulder_pan_dot**2
    _tmp186 = 3556947 * _tmp3 * _tmp7 - _tmp1 * _tmp281
    _tmp188 = _tmp3 * (1700 * _tmp7 + 1569) - 1700 * _tmp1 * _tmp10
    _tmp283 = 83427634273*_tmp349 + 633105000000*_tmp6
    _tmp284 = 83427634273 * _tmp350 - 633105000000 * _tmp2
    _tmp194 = _tmp1*(_tmp10*_tmp283 + _tmp284*_tmp3) + _tmp56 + _tmp7*(_tmp10*_tmp284 - _tmp283*_tmp3)
    _tmp197 = _tmp31 - 84555000000*_tmp353 - 84555000000*_tmp354
    _tmp201 = _tmp54 - 1
    _tmp286 = elbow_dot + shoulder_lift_dot
    _tmp287 = _tmp286 + wrist_1_dot
    _tmp291 = _tmp359 - 84555000000
    _tmp393 = _tmp197*shoulder_pan_dot
    _tmp394 = 83427634273*_tmp347
    _tmp395 = 2*shoulder_pan_dot
    _tmp396 = 83427634273*wrist_2_dot
    _tmp397 = 83427634273*_tmp362
    _tmp205 = _tmp355 * (_tmp0 * _tmp393 - _tmp201 * _tmp287 * _tmp394) + 1 / 5000000000000 * wrist_2_dot * (2 * _tmp0 * (_tmp291 * wrist_3_dot - _tmp287 * _tmp397) + _tmp194 * _tmp395 + _tmp348 * _tmp396)
    _tmp293 = _tmp359 + 1127365727
    _tmp294 = -_tmp361*_tmp394
    _tmp398 = -_tmp28*_tmp358
    _tmp216 = _tmp293*_tmp398 + _tmp294
    _tmp295 = 10000000000000*_tmp57 - _tmp74*wrist_1_dot
    _tmp297 = 7764815301*_tmp10 - 308570476465
    _tmp399 = 2*elbow_dot
    _tmp301 = _tmp399*shoulder_lift_dot + _tmp81
    _tmp400 = 2*wrist_1_dot
    _tmp303 = _tmp286*_tmp400 + _tmp78
    _tmp307 = _tmp399*(shoulder_lift_dot + wrist_1_dot) + _tmp400*shoulder_lift_dot + _tmp78 + _tmp81 + _tmp82
    _tmp401 = (1/5000000000000)*_tmp0
    _tmp403 = (1/20000000000000)*_tmp184
    _tmp404 = (3556947/800000000000)*_tmp188
    _tmp405 = (5580849843/800000000000)*_tmp3
    _out_0_0 = _tmp355 * wrist_2_dot * (_tmp291 * _tmp398 + _tmp294) + _tmp401 * (5000000000000 * _tmp287 * _tmp33 + _tmp396 * (_tmp13 * _tmp14 * _tmp358 * wrist_2_dot - _tmp112 * _tmp395)) + _tmp57 * wrist_1_dot - 1 / 20000000000000 * _tmp74 * _tmp78 + 1 / 20000000000000 * _tmp80 * _tmp81 + 1 / 20000000000000 * _tmp82 * (5 * _tmp2 * (-7764815301 * _tmp1 * _tmp3 - _tmp297 * _tmp7 + 1633996835500) - _tmp406 + 5 * _tmp6 * (_tmp1 * _tmp297 - 7764815301 * _tmp3 * _tmp7)) + 1 / 10000000000000 * elbow_dot * (_tmp182 * shoulder_pan_dot + _tmp295 + _tmp80 * shoulder_lift_dot) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp183 * shoulder_pan_dot + _tmp295) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp175 * wrist_1_dot - 333710537092 * _tmp125 * wrist_3_dot)
    _out_1_0 = -_tmp183*_tmp403 - 17/8000000000*_tmp186*_tmp301 + _tmp205 - _tmp303*_tmp404
    _out_2_0 = 17 / 8000000000 * _tmp186 * _tmp82 - _tmp182 * _tmp403 + _tmp205 - _tmp303 * _tmp405
    _out_3_0 = _tmp205 - _tmp175 * _tmp403 + _tmp301 * _tmp405 + _tmp404 * _tmp82
    _out_4_0 = -83427634273 / 2500000000000 * _tmp347 * wrist_2_dot * wrist_3_dot + _tmp401 * (83427634273 * _tmp112 * _tmp184 + 2 * _tmp287 * _tmp293 * wrist_3_dot + _tmp307 * _tmp397) + 1 / 2500000000000 * shoulder_pan_dot * (_tmp216 * wrist_3_dot - _tmp194 * _tmp287)
    _out_5_0 = -1/2500000000000*_tmp0*_tmp287*(_tmp293*wrist_2_dot + _tmp393) + (83427634273/5000000000000)*_tmp125*_tmp184 + (83427634273/5000000000000)*_tmp13*_tmp14*(_tmp201*_tmp307 + wrist_2_dot**2) - _tmp216*_tmp360*shoulder_pan_dot
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("6d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6). Operations after CSE: 484.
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
            return _batched(_bias_rows, (_q, _qd, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (6,))[0]
    _out = _empty((6,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_0_0 = 1.0
    _out_1_1 = 1.0
    _out_2_2 = 1.0
    _out_3_3 = 1.0
    _out_4_4 = 1.0
    _out_5_5 = 1.0
    return (_out_0_0, _out_1_1, _out_2_2, _out_3_3, _out_4_4, _out_5_5,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_0_0, _out_1_1, _out_2_2, _out_3_3, _out_4_4, _out_5_5, = _c[1]
    return [_out_0_0, 0, 0, 0, 0, 0, 0, _out_1_1, 0, 0, 0, 0, 0, 0, _out_2_2, 0, 0, 0, 0, 0, 0, _out_3_3, 0, 0, 0, 0, 0, 0, _out_4_4, 0, 0, 0, 0, 0, 0, _out_5_5]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _out_0_0 = 1
    _out_1_1 = 1
    _out_2_2 = 1
    _out_3_3 = 1
    _out_4_4 = 1
    _out_5_5 = 1
    return [_out_0_0, 0, 0, 0, 0, 0, 0, _out_1_1, 0, 0, 0, 0, 0, 0, _out_2_2, 0, 0, 0, 0, 0, 0, _out_3_3, 0, 0, 0, 0, 0, 0, _out_4_4, 0, 0, 0, 0, 0, 0, _out_5_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("36d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 6, 6). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (6, 6))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (6, 6))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6, 6))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _out_0_0 = 1.0
    _out_1_1 = 1.0
    _out_2_2 = 1.0
    _out_3_3 = 1.0
    _out_4_4 = 1.0
    _out_5_5 = 1.0
    return (_out_0_0, _out_1_1, _out_2_2, _out_3_3, _out_4_4, _out_5_5,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _out_0_0, _out_1_1, _out_2_2, _out_3_3, _out_4_4, _out_5_5, = _c[1]
    return [_out_0_0, 0, 0, 0, 0, 0, 0, _out_1_1, 0, 0, 0, 0, 0, 0, _out_2_2, 0, 0, 0, 0, 0, 0, _out_3_3, 0, 0, 0, 0, 0, 0, _out_4_4, 0, 0, 0, 0, 0, 0, _out_5_5]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _out_0_0 = 1
    _out_1_1 = 1
    _out_2_2 = 1
    _out_3_3 = 1
    _out_4_4 = 1
    _out_5_5 = 1
    return [_out_0_0, 0, 0, 0, 0, 0, 0, _out_1_1, 0, 0, 0, 0, 0, 0, _out_2_2, 0, 0, 0, 0, 0, 0, _out_3_3, 0, 0, 0, 0, 0, 0, _out_4_4, 0, 0, 0, 0, 0, 0, _out_5_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("36d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 6, 6). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (6, 6))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (6, 6))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6, 6))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    _out_5_5 = 85682365727/5000000000000
    return (_out_5_5,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _out_5_5, = _c[1]
    _tmp0 = math.cos(elbow)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = math.sin(wrist_1)
    _tmp4 = math.cos(wrist_1)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.cos(shoulder_lift)
    _tmp7 = (_tmp6*_tmp6)
    _tmp9 = math.cos(wrist_2)
    _tmp10 = (_tmp9*_tmp9)
    _tmp15 = math.cos(wrist_3)
    _tmp16 = (_tmp15*_tmp15)
    _tmp25 = math.sin(shoulder_lift)
    _tmp26 = math.sin(elbow)
    _tmp135 = _tmp16 - 1.0
    _tmp136 = _tmp10*_tmp135
    _tmp142 = (83427634273/5000000000000)*_tmp136
    _tmp77 = math.sin(wrist_2)
    _tmp102 = _tmp2*_tmp6 + _tmp25*_tmp4
    _tmp103 = _tmp102*_tmp26
    _tmp104 = _tmp2*_tmp25
    _tmp137 = _tmp4*_tmp6
    _tmp105 = _tmp104 - _tmp137
    _tmp106 = _tmp15*math.sin(wrist_3)
    _tmp107 = (83427634273/5000000000000)*_tmp77
    _tmp138 = _tmp0*_tmp105
    _tmp139 = _tmp0*_tmp102
    _tmp85 = -7764815301 / 4000000000000 * _tmp103 + _tmp107 * (_tmp106 * (_tmp103 + _tmp138) + _tmp9 * (_tmp26 * (_tmp105 * _tmp16 - _tmp104 + _tmp137) - _tmp135 * _tmp139)) - 7764815301 / 4000000000000 * _tmp138
    _tmp86 = (61714095293/800000000000)*_tmp0*_tmp25 + (61714095293/800000000000)*_tmp26*_tmp6 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp108 = _tmp106*_tmp9
    _tmp109 = 83427634273.0*_tmp108
    _tmp110 = 83427634273.0*_tmp16 + 1182782365727.0
    _tmp111 = _tmp109*_tmp25 - _tmp110*_tmp6
    _tmp112 = _tmp109*_tmp6 + _tmp110*_tmp25
    _tmp91 = 1 / 5000000000000 * _tmp0 * (_tmp111 * _tmp4 + _tmp112 * _tmp2) + 1 / 5000000000000 * _tmp26 * (_tmp112 * _tmp4 - _tmp111 * _tmp2)
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp105*_tmp26 - _tmp139)
    _tmp113 = (83427634273/5000000000000)*_tmp16
    _tmp93 = _tmp113 - _tmp142
    _tmp94 = (5580849843/400000000000)*_tmp2 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp114 = _tmp26*_tmp4
    _tmp96 = (60468099/8000000000)*_tmp0*_tmp2 + (60468099/8000000000)*_tmp114
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp115 = _tmp108*_tmp4
    _tmp117 = 333710537092.0*_tmp16 + 4296223275405.0
    _tmp143 = _tmp117 + 333710537092.0*_tmp136
    _tmp119 = 2.0*_tmp5
    _tmp120 = _tmp119 - 1.0
    _tmp121 = 333710537092.0*_tmp108
    _tmp122 = 4296223275405.0*_tmp5
    _tmp123 = _tmp2*(667421074184.0*_tmp115 + 139521246075.0)
    _tmp140 = _tmp120*_tmp16
    _tmp126 = 166855268546.0*_tmp10
    _tmp144 = _tmp122 - _tmp123 + 166855268546.0*_tmp140
    _tmp127 = _tmp126*(_tmp120 - _tmp140) - _tmp144
    _tmp128 = _tmp127 - 3767457879045.0
    _tmp129 = 2.0*_tmp1
    _tmp131 = 75585123750.0*_tmp2
    _tmp133 = _tmp106*_tmp107
    _tmp134 = (85682365727/5000000000000)*_tmp9
    _tmp141 = _tmp120*_tmp121
    _tmp146 = _tmp143*_tmp2 + 139521246075.0
    _tmp147 = 1.0 - _tmp129
    _out_0_0 = 1 / 10000000000000 * _tmp0 * _tmp26 * (_tmp141 + _tmp146 * _tmp4) + 1 / 10000000000000 * _tmp1 * _tmp128 - _tmp142 + 1 / 20000000000000 * _tmp143 * _tmp5 - 1 / 10000000000000 * _tmp2 * (333710537092.0 * _tmp115 + 139521246075.0) + 1 / 10000000000000 * _tmp25 * _tmp6 * (_tmp141 * _tmp147 + 2.0 * _tmp26 * (_tmp0 * _tmp128 + _tmp131 - 6794726918750.0) + _tmp4 * (-151170247500.0 * _tmp0 - 279042492150.0 * _tmp1 + _tmp143 * _tmp147 * _tmp2 + 139521246075.0)) + 1 / 10000000000000 * _tmp7 * (2.0 * _tmp0 * (_tmp26 * (-_tmp141 - _tmp146 * _tmp4) - _tmp131 + 6794726918750.0) - 151170247500.0 * _tmp114 + _tmp127 + _tmp129 * (_tmp126 * (_tmp140 - _tmp119 + 1.0) + _tmp144 + 3767457879045.0) + 13782737505055.0) + 20623041469853 / 20000000000000
    _out_1_1 = (17/4000000000)*_tmp0*(319751855.0 - 3556947.0*_tmp2) - 60468099/4000000000*_tmp114 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = _tmp142 - _tmp113 + 1031403344919 / 4000000000000
    _out_4_4 = _tmp113 + 1182782365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp133, _tmp134, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp133, _tmp134, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp133, _tmp134, _tmp91, _tmp133, _tmp133, _tmp133, _out_4_4, 0, _tmp92, _tmp134, _tmp134, _tmp134, 0, _out_5_5]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp2 = np.sin(wrist_1)
    _tmp4 = np.cos(wrist_1)
    _tmp5 = _tmp4**2
    _tmp6 = np.cos(shoulder_lift)
    _tmp7 = _tmp6**2
    _tmp9 = np.cos(wrist_2)
    _tmp10 = _tmp9**2
    _tmp15 = np.cos(wrist_3)
    _tmp16 = _tmp15**2
    _tmp25 = np.sin(shoulder_lift)
    _tmp26 = np.sin(elbow)
    _tmp135 = _tmp16 - 1
    _tmp136 = _tmp10*_tmp135
    _tmp142 = (83427634273/5000000000000)*_tmp136
    _tmp77 = np.sin(wrist_2)
    _tmp102 = _tmp2*_tmp6 + _tmp25*_tmp4
    _tmp103 = _tmp102*_tmp26
    _tmp104 = _tmp2*_tmp25
    _tmp137 = _tmp4*_tmp6
    _tmp105 = _tmp104 - _tmp137
    _tmp106 = _tmp15*np.sin(wrist_3)
    _tmp107 = (83427634273/5000000000000)*_tmp77
    _tmp138 = _tmp0*_tmp105
    _tmp139 = _tmp0*_tmp102
    _tmp85 = -7764815301 / 4000000000000 * _tmp103 + _tmp107 * (_tmp106 * (_tmp103 + _tmp138) + _tmp9 * (_tmp26 * (_tmp105 * _tmp16 - _tmp104 + _tmp137) - _tmp135 * _tmp139)) - 7764815301 / 4000000000000 * _tmp138
    _tmp86 = (61714095293/800000000000)*_tmp0*_tmp25 + (61714095293/800000000000)*_tmp26*_tmp6 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp108 = _tmp106*_tmp9
    _tmp109 = 83427634273*_tmp108
    _tmp110 = 83427634273*_tmp16 + 1182782365727
    _tmp111 = _tmp109*_tmp25 - _tmp110*_tmp6
    _tmp112 = _tmp109*_tmp6 + _tmp110*_tmp25
    _tmp91 = 1 / 5000000000000 * _tmp0 * (_tmp111 * _tmp4 + _tmp112 * _tmp2) + 1 / 5000000000000 * _tmp26 * (_tmp112 * _tmp4 - _tmp111 * _tmp2)
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp105*_tmp26 - _tmp139)
    _tmp113 = (83427634273/5000000000000)*_tmp16
    _tmp93 = _tmp113 - _tmp142
    _tmp94 = (5580849843/400000000000)*_tmp2 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp114 = _tmp26*_tmp4
    _tmp96 = (60468099/8000000000)*_tmp0*_tmp2 + (60468099/8000000000)*_tmp114
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp115 = _tmp108*_tmp4
    _tmp117 = 333710537092*_tmp16 + 4296223275405
    _tmp143 = _tmp117 + 333710537092*_tmp136
    _tmp119 = 2*_tmp5
    _tmp120 = _tmp119 - 1
    _tmp121 = 333710537092*_tmp108
    _tmp122 = 4296223275405*_tmp5
    _tmp123 = _tmp2*(667421074184*_tmp115 + 139521246075)
    _tmp140 = _tmp120*_tmp16
    _tmp126 = 166855268546*_tmp10
    _tmp144 = _tmp122 - _tmp123 + 166855268546*_tmp140
    _tmp127 = _tmp126*(_tmp120 - _tmp140) - _tmp144
    _tmp128 = _tmp127 - 3767457879045
    _tmp129 = 2*_tmp1
    _tmp131 = 75585123750*_tmp2
    _tmp133 = _tmp106*_tmp107
    _tmp134 = (85682365727/5000000000000)*_tmp9
    _tmp141 = _tmp120*_tmp121
    _tmp146 = _tmp143*_tmp2 + 139521246075
    _tmp147 = 1 - _tmp129
    _out_0_0 = 1 / 10000000000000 * _tmp0 * _tmp26 * (_tmp141 + _tmp146 * _tmp4) + 1 / 10000000000000 * _tmp1 * _tmp128 - _tmp142 + 1 / 20000000000000 * _tmp143 * _tmp5 - 1 / 10000000000000 * _tmp2 * (333710537092 * _tmp115 + 139521246075) + 1 / 10000000000000 * _tmp25 * _tmp6 * (_tmp141 * _tmp147 + 2 * _tmp26 * (_tmp0 * _tmp128 + _tmp131 - 6794726918750) + _tmp4 * (-151170247500 * _tmp0 - 279042492150 * _tmp1 + _tmp143 * _tmp147 * _tmp2 + 139521246075)) + 1 / 10000000000000 * _tmp7 * (2 * _tmp0 * (_tmp26 * (-_tmp141 - _tmp146 * _tmp4) - _tmp131 + 6794726918750) - 151170247500 * _tmp114 + _tmp127 + _tmp129 * (_tmp126 * (_tmp140 - _tmp119 + 1) + _tmp144 + 3767457879045) + 13782737505055) + 20623041469853 / 20000000000000
    _out_1_1 = (17/4000000000)*_tmp0*(319751855 - 3556947*_tmp2) - 60468099/4000000000*_tmp114 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = _tmp142 - _tmp113 + 1031403344919 / 4000000000000
    _out_4_4 = _tmp113 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp133, _tmp134, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp133, _tmp134, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp133, _tmp134, _tmp91, _tmp133, _tmp133, _tmp133, _out_4_4, 0, _tmp92, _tmp134, _tmp134, _tmp134, 0, _out_5_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("36d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 6, 6). Operations after CSE: 222.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (6, 6))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (6, 6))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6, 6))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = math.sin(wrist_2)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.cos(shoulder_lift)
    _tmp3 = math.cos(wrist_1)
    _tmp6 = math.sin(shoulder_lift)
    _tmp7 = math.cos(elbow)
    _tmp10 = math.sin(wrist_1)
    _tmp13 = math.cos(wrist_3)
    _tmp14 = math.sin(wrist_3)
    _tmp24 = (_tmp13*_tmp13)
    _tmp28 = math.cos(wrist_2)
    _tmp347 = _tmp13*_tmp14
    _tmp348 = _tmp28*_tmp347
    _tmp349 = _tmp2*_tmp348
    _tmp220 = _tmp24*_tmp6 + _tmp349
    _tmp350 = _tmp348*_tmp6
    _tmp222 = _tmp350 - _tmp2 * _tmp24
    _tmp31 = 83427634273.0 * _tmp1 * (_tmp220 * _tmp3 - _tmp10 * _tmp222) + 83427634273.0 * _tmp7 * (_tmp10 * _tmp220 + _tmp222 * _tmp3)
    _tmp351 = _tmp10*_tmp2
    _tmp352 = _tmp3*_tmp6
    _tmp314 = _tmp351 + _tmp352
    _tmp315 = _tmp10*_tmp6 - _tmp2*_tmp3
    _tmp353 = _tmp1*_tmp314
    _tmp354 = _tmp315*_tmp7
    _tmp355 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp355*(_tmp31 + 1127365727.0*_tmp353 + 1127365727.0*_tmp354)
    _tmp54 = (_tmp28*_tmp28)
    _tmp231 = _tmp24 - 1.0
    _tmp356 = _tmp1*_tmp315
    _tmp357 = _tmp314*_tmp7
    _tmp358 = _tmp356 - _tmp357
    _tmp56 = 83427634273.0*_tmp231*_tmp358*_tmp54
    _tmp359 = 83427634273.0*_tmp24
    _tmp236 = _tmp359 + 549677365727.0
    _tmp360 = (1/2500000000000)*wrist_2_dot
    _tmp57 = _tmp360 * (_tmp56 - _tmp236 * _tmp358)
    _tmp361 = _tmp353 + _tmp354
    _tmp362 = _tmp231*_tmp28
    _tmp363 = _tmp347*_tmp358 - _tmp361*_tmp362
    _tmp364 = 333710537092.0*_tmp0
    _tmp406 = _tmp363*_tmp364
    _tmp74 = 38824076505.0 * _tmp357 - 38824076505.0 * _tmp356 + _tmp406
    _tmp78 = (wrist_1_dot*wrist_1_dot)
    _tmp365 = _tmp1*_tmp6
    _tmp80 = 1542852382325.0*_tmp2*_tmp7 - 1542852382325.0*_tmp365 - _tmp74
    _tmp81 = (elbow_dot*elbow_dot)
    _tmp82 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp84 = (_tmp7*_tmp7)
    _tmp85 = (_tmp2*_tmp2)
    _tmp86 = (_tmp3*_tmp3)
    _tmp366 = 2.0*_tmp85
    _tmp245 = _tmp366 - 1.0
    _tmp367 = 2.0*_tmp84
    _tmp331 = _tmp367 - 1.0
    _tmp368 = 2.0*_tmp86
    _tmp251 = _tmp368 - 1.0
    _tmp369 = _tmp351*_tmp352
    _tmp256 = _tmp251 + 4.0*_tmp369
    _tmp335 = _tmp251*_tmp366 - _tmp256
    _tmp370 = _tmp1*_tmp7
    _tmp371 = _tmp335*_tmp370
    _tmp372 = _tmp10*_tmp3
    _tmp373 = _tmp2*_tmp6
    _tmp374 = _tmp245*_tmp372 + _tmp251*_tmp373
    _tmp259 = -_tmp331*_tmp374 - _tmp371
    _tmp375 = _tmp335*_tmp84
    _tmp376 = _tmp251*_tmp85
    _tmp377 = 2.0*_tmp370*_tmp374
    _tmp378 = 2.0*_tmp369
    _tmp263 = _tmp375 - _tmp376 - _tmp377 + _tmp378 + _tmp86
    _tmp264 = _tmp263 - 1.0
    _tmp112 = _tmp259*_tmp347 + _tmp28*(_tmp24*_tmp264 - _tmp375 + _tmp376 + _tmp377 - _tmp378 - _tmp86 + 1.0)
    _tmp125 = _tmp28*(2.0*_tmp24*(_tmp371 + _tmp372*(_tmp245*_tmp367 - _tmp366 + 1.0) + _tmp373*(_tmp251*_tmp367 - _tmp368 + 1.0)) + _tmp259) + _tmp347*(_tmp263 + _tmp264*_tmp54)
    _tmp379 = _tmp2*_tmp365*_tmp7
    _tmp407 = _tmp245*_tmp331
    _tmp268 = _tmp407 - 4.0 * _tmp379
    _tmp346 = _tmp245*_tmp370 + _tmp331*_tmp373
    _tmp380 = 333710537092.0*_tmp54
    _tmp381 = 333710537092.0*_tmp348
    _tmp382 = 8592446550810.0*_tmp85
    _tmp383 = 8592446550810.0*_tmp84
    _tmp384 = 1334842148368.0*_tmp348
    _tmp173 = 333710537092.0 * _tmp24 * _tmp259 * (_tmp54 + 1.0) + _tmp268 * _tmp381 + _tmp3 * (_tmp10 * (_tmp268 * _tmp380 - _tmp245 * _tmp383 + _tmp346 * _tmp384 + 17184893101620.0 * _tmp379 + _tmp382 - 4296223275405.0) - 139521246075.0) - _tmp346 * _tmp380 + _tmp368 * (_tmp370 * (_tmp245 * _tmp380 + _tmp373 * _tmp384 - _tmp382 + 4296223275405.0) + _tmp373 * (_tmp331 * _tmp380 - _tmp383 + 4296223275405.0) - _tmp381 * _tmp407)
    _tmp385 = _tmp2*_tmp352
    _tmp386 = _tmp3*_tmp85
    _tmp387 = _tmp351*_tmp6
    _tmp174 = 151170247500.0 * _tmp1 * (_tmp10 * _tmp85 + _tmp385) + _tmp173 + 151170247500.0 * _tmp7 * (_tmp387 - _tmp386)
    _tmp388 = 9301416405.0*_tmp10
    _tmp175 = _tmp174 + 139521246075.0 * _tmp3 * (_tmp85 - _tmp245 * _tmp84) + 15.0 * _tmp370 * (_tmp245 * _tmp388 + 18602832810.0 * _tmp385 + 572829770054.0 * _tmp85 - 286414885027.0) + 15.0 * _tmp373 * (_tmp331 * _tmp388 + 572829770054.0 * _tmp84 - 286414885027.0)
    _tmp389 = _tmp245*_tmp3
    _tmp390 = 3100472135.0*_tmp10
    _tmp391 = 2.0*_tmp373
    _tmp181 = 90.0 * _tmp370 * (_tmp245 * _tmp390 + 6200944270.0 * _tmp385 - 167442572402.0 * _tmp85 + 83721286201.0) + 279042492150.0 * _tmp386 - 279042492150.0 * _tmp387 + 90.0 * _tmp84 * (_tmp391 * (_tmp390 - 83721286201.0) - 3100472135.0 * _tmp389)
    _tmp182 = _tmp174 - 13589453837500.0 * _tmp1 * _tmp85 + _tmp181 + 10.0 * _tmp373 * (753491575809.0 - 1358945383750.0 * _tmp7)
    _tmp392 = 3556947.0*_tmp10
    _tmp281 = _tmp392 - 319751855.0
    _tmp183 = 42500.0*_tmp1*(_tmp245*_tmp392 + 7113894.0*_tmp385 - 639503710.0*_tmp85 + 319751855.0) + _tmp173 + _tmp181 - 27565475010110.0*_tmp373 + 42500.0*_tmp7*(_tmp281*_tmp391 - 3556947.0*_tmp389)
    _tmp184 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp186 = 3556947.0 * _tmp3 * _tmp7 - _tmp1 * _tmp281
    _tmp188 = _tmp3 * (1700.0 * _tmp7 + 1569.0) - 1700.0 * _tmp1 * _tmp10
    _tmp283 = 83427634273.0*_tmp349 + 633105000000.0*_tmp6
    _tmp284 = 83427634273.0 * _tmp350 - 633105000000.0 * _tmp2
    _tmp194 = _tmp1*(_tmp10*_tmp283 + _tmp284*_tmp3) + _tmp56 + _tmp7*(_tmp10*_tmp284 - _tmp283*_tmp3)
    _tmp197 = _tmp31 - 84555000000.0*_tmp353 - 84555000000.0*_tmp354
    _tmp201 = _tmp54 - 1.0
    _tmp286 = elbow_dot + shoulder_lift_dot
    _tmp287 = _tmp286 + wrist_1_dot
    _tmp291 = _tmp359 - 84555000000.0
    _tmp393 = _tmp197*shoulder_pan_dot
    _tmp394 = 83427634273.0*_tmp347
    _tmp395 = 2.0*shoulder_pan_dot
    _tmp396 = 83427634273.0*wrist_2_dot
    _tmp397 = 83427634273.0*_tmp362
    _tmp205 = _tmp355 * (_tmp0 * _tmp393 - _tmp201 * _tmp287 * _tmp394) + 1 / 5000000000000 * wrist_2_dot * (2.0 * _tmp0 * (_tmp291 * wrist_3_dot - _tmp287 * _tmp397) + _tmp194 * _tmp395 + _tmp348 * _tmp396)
    _tmp293 = _tmp359 + 1127365727.0
    _tmp294 = -_tmp361*_tmp394
    _tmp398 = -_tmp28*_tmp358
    _tmp216 = _tmp293*_tmp398 + _tmp294
    _tmp295 = 10000000000000.0*_tmp57 - _tmp74*wrist_1_dot
    _tmp297 = 7764815301.0*_tmp10 - 308570476465.0
    _tmp399 = 2.0*elbow_dot
    _tmp301 = _tmp399*shoulder_lift_dot + _tmp81
    _tmp400 = 2.0*wrist_1_dot
    _tmp303 = _tmp286*_tmp400 + _tmp78
    _tmp307 = _tmp399*(shoulder_lift_dot + wrist_1_dot) + _tmp400*shoulder_lift_dot + _tmp78 + _tmp81 + _tmp82
    _tmp401 = (1/5000000000000)*_tmp0
    _tmp403 = (1/20000000000000)*_tmp184
    _tmp404 = (3556947/800000000000)*_tmp188
    _tmp405 = (5580849843/800000000000)*_tmp3
    _out_0_0 = _tmp355 * wrist_2_dot * (_tmp291 * _tmp398 + _tmp294) + _tmp401 * (5000000000000.0 * _tmp287 * _tmp33 + _tmp396 * (_tmp13 * _tmp14 * _tmp358 * wrist_2_dot - _tmp112 * _tmp395)) + _tmp57 * wrist_1_dot - 1 / 20000000000000 * _tmp74 * _tmp78 + 1 / 20000000000000 * _tmp80 * _tmp81 + 1 / 20000000000000 * _tmp82 * (5.0 * _tmp2 * (-7764815301.0 * _tmp1 * _tmp3 - _tmp297 * _tmp7 + 1633996835500.0) - _tmp406 + 5.0 * _tmp6 * (_tmp1 * _tmp297 - 7764815301.0 * _tmp3 * _tmp7)) + 1 / 10000000000000 * elbow_dot * (_tmp182 * shoulder_pan_dot + _tmp295 + _tmp80 * shoulder_lift_dot) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp183 * shoulder_pan_dot + _tmp295) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp175 * wrist_1_dot - 333710537092.0 * _tmp125 * wrist_3_dot)
    _out_1_0 = -_tmp183*_tmp403 - 17/8000000000*_tmp186*_tmp301 + _tmp205 - _tmp303*_tmp404
    _out_2_0 = 17 / 8000000000 * _tmp186 * _tmp82 - _tmp182 * _tmp403 + _tmp205 - _tmp303 * _tmp405
    _out_3_0 = _tmp205 - _tmp175 * _tmp403 + _tmp301 * _tmp405 + _tmp404 * _tmp82
    _out_4_0 = -83427634273 / 2500000000000 * _tmp347 * wrist_2_dot * wrist_3_dot + _tmp401 * (83427634273.0 * _tmp112 * _tmp184 + 2.0 * _tmp287 * _tmp293 * wrist_3_dot + _tmp307 * _tmp397) + 1 / 2500000000000 * shoulder_pan_dot * (_tmp216 * wrist_3_dot - _tmp194 * _tmp287)
    _out_5_0 = -1/2500000000000*_tmp0*_tmp287*(_tmp293*wrist_2_dot + _tmp393) + (83427634273/5000000000000)*_tmp125*_tmp184 + (83427634273/5000000000000)*_tmp13*_tmp14*(_tmp201*_tmp307 + (wrist_2_dot*wrist_2_dot)) - _tmp216*_tmp360*shoulder_pan_dot
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = np.sin(wrist_2)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.cos(shoulder_lift)
    _tmp3 = np.cos(wrist_1)
    _tmp6 = np.sin(shoulder_lift)
    _tmp7 = np.cos(elbow)
    _tmp10 = np.sin(wrist_1)
    _tmp13 = np.cos(wrist_3)
    _tmp14 = np.sin(wrist_3)
    _tmp24 = _tmp13**2
    _tmp28 = np.cos(wrist_2)
    _tmp347 = _tmp13*_tmp14
    _tmp348 = _tmp28*_tmp347
    _tmp349 = _tmp2*_tmp348
    _tmp220 = _tmp24*_tmp6 + _tmp349
    _tmp350 = _tmp348*_tmp6
    _tmp222 = _tmp350 - _tmp2 * _tmp24
    _tmp31 = 83427634273 * _tmp1 * (_tmp220 * _tmp3 - _tmp10 * _tmp222) + 83427634273 * _tmp7 * (_tmp10 * _tmp220 + _tmp222 * _tmp3)
    _tmp351 = _tmp10*_tmp2
    _tmp352 = _tmp3*_tmp6
    _tmp314 = _tmp351 + _tmp352
    _tmp315 = _tmp10*_tmp6 - _tmp2*_tmp3
    _tmp353 = _tmp1*_tmp314
    _tmp354 = _tmp315*_tmp7
    _tmp355 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp355*(_tmp31 + 1127365727*_tmp353 + 1127365727*_tmp354)
    _tmp54 = _tmp28**2
    _tmp231 = _tmp24 - 1
    _tmp356 = _tmp1*_tmp315
    _tmp357 = _tmp314*_tmp7
    _tmp358 = _tmp356 - _tmp357
    _tmp56 = 83427634273*_tmp231*_tmp358*_tmp54
    _tmp359 = 83427634273*_tmp24
    _tmp236 = _tmp359 + 549677365727
    _tmp360 = (1/2500000000000)*wrist_2_dot
    _tmp57 = _tmp360 * (_tmp56 - _tmp236 * _tmp358)
    _tmp361 = _tmp353 + _tmp354
    _tmp362 = _tmp231*_tmp28
    _tmp363 = _tmp347*_tmp358 - _tmp361*_tmp362
    _tmp364 = 333710537092*_tmp0
    _tmp406 = _tmp363*_tmp364
    _tmp74 = 38824076505 * _tmp357 - 38824076505 * _tmp356 + _tmp406
    _tmp78 = wrist_1_dot**2
    _tmp365 = _tmp1*_tmp6
    _tmp80 = 1542852382325*_tmp2*_tmp7 - 1542852382325*_tmp365 - _tmp74
    _tmp81 = elbow_dot**2
    _tmp82 = shoulder_lift_dot**2
    _tmp84 = _tmp7**2
    _tmp85 = _tmp2**2
    _tmp86 = _tmp3**2
    _tmp366 = 2*_tmp85
    _tmp245 = _tmp366 - 1
    _tmp367 = 2*_tmp84
    _tmp331 = _tmp367 - 1
    _tmp368 = 2*_tmp86
    _tmp251 = _tmp368 - 1
    _tmp369 = _tmp351*_tmp352
    _tmp256 = _tmp251 + 4*_tmp369
    _tmp335 = _tmp251*_tmp366 - _tmp256
    _tmp370 = _tmp1*_tmp7
    _tmp371 = _tmp335*_tmp370
    _tmp372 = _tmp10*_tmp3
    _tmp373 = _tmp2*_tmp6
    _tmp374 = _tmp245*_tmp372 + _tmp251*_tmp373
    _tmp259 = -_tmp331*_tmp374 - _tmp371
    _tmp375 = _tmp335*_tmp84
    _tmp376 = _tmp251*_tmp85
    _tmp377 = 2*_tmp370*_tmp374
    _tmp378 = 2*_tmp369
    _tmp263 = _tmp375 - _tmp376 - _tmp377 + _tmp378 + _tmp86
    _tmp264 = _tmp263 - 1
    _tmp112 = _tmp259*_tmp347 + _tmp28*(_tmp24*_tmp264 - _tmp375 + _tmp376 + _tmp377 - _tmp378 - _tmp86 + 1)
    _tmp125 = _tmp28*(2*_tmp24*(_tmp371 + _tmp372*(_tmp245*_tmp367 - _tmp366 + 1) + _tmp373*(_tmp251*_tmp367 - _tmp368 + 1)) + _tmp259) + _tmp347*(_tmp263 + _tmp264*_tmp54)
    _tmp379 = _tmp2*_tmp365*_tmp7
    _tmp407 = _tmp245*_tmp331
    _tmp268 = _tmp407 - 4 * _tmp379
    _tmp346 = _tmp245*_tmp370 + _tmp331*_tmp373
    _tmp380 = 333710537092*_tmp54
    _tmp381 = 333710537092*_tmp348
    _tmp382 = 8592446550810*_tmp85
    _tmp383 = 8592446550810*_tmp84
    _tmp384 = 1334842148368*_tmp348
    _tmp173 = 333710537092 * _tmp24 * _tmp259 * (_tmp54 + 1) + _tmp268 * _tmp381 + _tmp3 * (_tmp10 * (_tmp268 * _tmp380 - _tmp245 * _tmp383 + _tmp346 * _tmp384 + 17184893101620 * _tmp379 + _tmp382 - 4296223275405) - 139521246075) - _tmp346 * _tmp380 + _tmp368 * (_tmp370 * (_tmp245 * _tmp380 + _tmp373 * _tmp384 - _tmp382 + 4296223275405) + _tmp373 * (_tmp331 * _tmp380 - _tmp383 + 4296223275405) - _tmp381 * _tmp407)
    _tmp385 = _tmp2*_tmp352
    _tmp386 = _tmp3*_tmp85
    _tmp387 = _tmp351*_tmp6
    _tmp174 = 151170247500 * _tmp1 * (_tmp10 * _tmp85 + _tmp385) + _tmp173 + 151170247500 * _tmp7 * (_tmp387 - _tmp386)
    _tmp388 = 9301416405*_tmp10
    _tmp175 = _tmp174 + 139521246075 * _tmp3 * (_tmp85 - _tmp245 * _tmp84) + 15 * _tmp370 * (_tmp245 * _tmp388 + 18602832810 * _tmp385 + 572829770054 * _tmp85 - 286414885027) + 15 * _tmp373 * (_tmp331 * _tmp388 + 572829770054 * _tmp84 - 286414885027)
    _tmp389 = _tmp245*_tmp3
    _tmp390 = 3100472135*_tmp10
    _tmp391 = 2*_tmp373
    _tmp181 = 90 * _tmp370 * (_tmp245 * _tmp390 + 6200944270 * _tmp385 - 167442572402 * _tmp85 + 83721286201) + 279042492150 * _tmp386 - 279042492150 * _tmp387 + 90 * _tmp84 * (_tmp391 * (_tmp390 - 83721286201) - 3100472135 * _tmp389)
    _tmp182 = _tmp174 - 13589453837500 * _tmp1 * _tmp85 + _tmp181 + 10 * _tmp373 * (753491575809 - 1358945383750 * _tmp7)
    _tmp392 = 3556947*_tmp10
    _tmp281 = _tmp392 - 319751855
    _tmp183 = 42500*_tmp1*(_tmp245*_tmp392 + 7113894*_tmp385 - 639503710*_tmp85 + 319751855) + _tmp173 + _tmp181 - 27565475010110*_tmp373 + 42500*_tmp7*(_tmp281*_tmp391 - 3556947*_tmp389)
    _tmp184 = shoulder_pan_dot**2
    _tmp186 = 3556947 * _tmp3 * _tmp7 - _tmp1 * _tmp281
    _tmp188 = _tmp3 * (1700 * _tmp7 + 1569) - 1700 * _tmp1 * _tmp10
    _tmp283 = 83427634273*_tmp349 + 633105000000*_tmp6
    _tmp284 = 83427634273 * _tmp350 - 633105000000 * _tmp2
    _tmp194 = _tmp1*(_tmp10*_tmp283 + _tmp284*_tmp3) + _tmp56 + _tmp7*(_tmp10*_tmp284 - _tmp283*_tmp3)
    _tmp197 = _tmp31 - 84555000000*_tmp353 - 84555000000*_tmp354
    _tmp201 = _tmp54 - 1
    _tmp286 = elbow_dot + shoulder_lift_dot
    _tmp287 = _tmp286 + wrist_1_dot
    _tmp291 = _tmp359 - 84555000000
    _tmp393 = _tmp197*shoulder_pan_dot
    _tmp394 = 83427634273*_tmp347
    _tmp395 = 2*shoulder_pan_dot
    _tmp396 = 83427634273*wrist_2_dot
    _tmp397 = 83427634273*_tmp362
    _tmp205 = _tmp355 * (_tmp0 * _tmp393 - _tmp201 * _tmp287 * _tmp394) + 1 / 5000000000000 * wrist_2_dot * (2 * _tmp0 * (_tmp291 * wrist_3_dot - _tmp287 * _tmp397) + _tmp194 * _tmp395 + _tmp348 * _tmp396)
    _tmp293 = _tmp359 + 1127365727
    _tmp294 = -_tmp361*_tmp394
    _tmp398 = -_tmp28*_tmp358
    _tmp216 = _tmp293*_tmp398 + _tmp294
    _tmp295 = 10000000000000*_tmp57 - _tmp74*wrist_1_dot
    _tmp297 = 7764815301*_tmp10 - 308570476465
    _tmp399 = 2*elbow_dot
    _tmp301 = _tmp399*shoulder_lift_dot + _tmp81
    _tmp400 = 2*wrist_1_dot
    _tmp303 = _tmp286*_tmp400 + _tmp78
    _tmp307 = _tmp399*(shoulder_lift_dot + wrist_1_dot) + _tmp400*shoulder_lift_dot + _tmp78 + _tmp81 + _tmp82
    _tmp401 = (1/5000000000000)*_tmp0
    _tmp403 = (1/20000000000000)*_tmp184
    _tmp404 = (3556947/800000000000)*_tmp188
    _tmp405 = (5580849843/800000000000)*_tmp3
    _out_0_0 = _tmp355 * wrist_2_dot * (_tmp291 * _tmp398 + _tmp294) + _tmp401 * (5000000000000 * _tmp287 * _tmp33 + _tmp396 * (_tmp13 * _tmp14 * _tmp358 * wrist_2_dot - _tmp112 * _tmp395)) + _tmp57 * wrist_1_dot - 1 / 20000000000000 * _tmp74 * _tmp78 + 1 / 20000000000000 * _tmp80 * _tmp81 + 1 / 20000000000000 * _tmp82 * (5 * _tmp2 * (-7764815301 * _tmp1 * _tmp3 - _tmp297 * _tmp7 + 1633996835500) - _tmp406 + 5 * _tmp6 * (_tmp1 * _tmp297 - 7764815301 * _tmp3 * _tmp7)) + 1 / 10000000000000 * elbow_dot * (_tmp182 * shoulder_pan_dot + _tmp295 + _tmp80 * shoulder_lift_dot) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp183 * shoulder_pan_dot + _tmp295) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp175 * wrist_1_dot - 333710537092 * _tmp125 * wrist_3_dot)
    _out_1_0 = -_tmp183*_tmp403 - 17/8000000000*_tmp186*_tmp301 + _tmp205 - _tmp303*_tmp404
    _out_2_0 = 17 / 8000000000 * _tmp186 * _tmp82 - _tmp182 * _tmp403 + _tmp205 - _tmp303 * _tmp405
    _out_3_0 = _tmp205 - _tmp175 * _tmp403 + _tmp301 * _tmp405 + _tmp404 * _tmp82
    _out_4_0 = -83427634273 / 2500000000000 * _tmp347 * wrist_2_dot * wrist_3_dot + _tmp401 * (83427634273 * _tmp112 * _tmp184 + 2 * _tmp287 * _tmp293 * wrist_3_dot + _tmp307 * _tmp397) + 1 / 2500000000000 * shoulder_pan_dot * (_tmp216 * wrist_3_dot - _tmp194 * _tmp287)
    _out_5_0 = -1/2500000000000*_tmp0*_tmp287*(_tmp293*wrist_2_dot + _tmp393) + (83427634273/5000000000000)*_tmp125*_tmp184 + (83427634273/5000000000000)*_tmp13*_tmp14*(_tmp201*_tmp307 + wrist_2_dot**2) - _tmp216*_tmp360*shoulder_pan_dot
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("6d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 6). Operations after CSE: 484.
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
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (6,))[0]
    _out = _empty((6,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = math.cos(wrist_2)
    _tmp3 = math.sin(wrist_2)
    _tmp4 = math.cos(wrist_3)
    _tmp8 = (_tmp4*_tmp4)
    _tmp10 = (_tmp0*_tmp0)
    _tmp14 = math.sin(wrist_1)
    _tmp56 = _tmp8 - 1.0
    _tmp107 = 333710537092.0*_tmp8
    _tmp108 = _tmp10*_tmp56
    _tmp109 = 333710537092.0*_tmp108
    _tmp110 = _tmp109 - _tmp107 + 5157016724595.0
    _tmp17 = 139521246075.0 * _tmp14 - _tmp110
    _tmp111 = 139521246075.0*_tmp14
    _tmp112 = 166855268546.0*_tmp8
    _tmp113 = 166855268546.0*_tmp108
    _tmp19 = _tmp111 + _tmp112 - _tmp113
    _tmp20 = _tmp19 - 8535027879045.0
    _tmp21 = math.cos(shoulder_lift)
    _tmp22 = math.cos(wrist_1)
    _tmp23 = math.sin(elbow)
    _tmp26 = math.cos(elbow)
    _tmp27 = math.sin(shoulder_lift)
    _tmp114 = 151170247500.0*_tmp26
    _tmp115 = _tmp22*_tmp23
    _tmp32 = _tmp114*_tmp14 + 151170247500.0*_tmp115
    _tmp116 = _tmp21*_tmp23
    _tmp117 = _tmp26*_tmp27
    _tmp100 = _tmp116 + _tmp117
    _tmp101 = _tmp21*_tmp26 - _tmp23*_tmp27
    _tmp118 = _tmp100*_tmp14
    _tmp119 = _tmp101*_tmp22
    _tmp120 = -_tmp100*_tmp22 - _tmp101*_tmp14
    _tmp121 = _tmp4*math.sin(wrist_3)
    _tmp122 = 333710537092.0*_tmp3
    _tmp50 = 38824076505.0 * _tmp119 - 38824076505.0 * _tmp118 + _tmp122 * (_tmp0 * _tmp120 * _tmp56 + _tmp121 * (_tmp118 - _tmp119))
    _tmp51 = 1542852382325.0*_tmp116 + 1542852382325.0*_tmp117 + _tmp50
    _tmp52 = (_tmp26*_tmp26)
    _tmp54 = (_tmp22*_tmp22)
    _tmp55 = (_tmp21*_tmp21)
    _tmp74 = 83427634273.0*_tmp8 + 1182782365727.0
    _tmp123 = _tmp0*wrist_3_dot
    _tmp124 = _tmp121*wrist_2_dot
    _tmp79 = _tmp122*_tmp124 + 342729462908.0*_tmp123
    _tmp125 = _tmp0*_tmp121
    _tmp126 = 83427634273.0*_tmp125
    _tmp82 = _tmp126*_tmp26 + _tmp23*_tmp74
    _tmp83 = _tmp126*_tmp23 - _tmp26*_tmp74
    _tmp85 = _tmp107 + 4296223275405.0
    _tmp86 = _tmp109 + _tmp85
    _tmp104 = 2.0*_tmp54 - 1.0
    _tmp92 = _tmp112 - 3767457879045.0
    _tmp93 = -_tmp104*_tmp113 - _tmp54*_tmp85 + _tmp92
    _tmp127 = 2.0*_tmp52
    _tmp128 = _tmp127 - 1.0
    _tmp129 = _tmp23*_tmp26
    _tmp97 = 1334842148368.0*_tmp125*_tmp129 - _tmp128*_tmp85
    _tmp98 = -_tmp114 - 279042492150.0*_tmp52 + 139521246075.0
    _tmp130 = _tmp125*_tmp22
    _tmp131 = 333710537092.0*_tmp125
    _tmp132 = -_tmp104*_tmp128
    _tmp133 = 2.0*_tmp23
    _tmp134 = 4.0*_tmp115*_tmp14*_tmp26
    _out_0_0 = 1 / 10000000000000 * _tmp74 * (wrist_2_dot * wrist_2_dot) + 1 / 20000000000000 * elbow_dot * (-_tmp17 * wrist_1_dot - _tmp20 * elbow_dot + _tmp51 * shoulder_pan_dot + _tmp79 + 2.0 * shoulder_lift_dot * (-75585123750.0 * _tmp115 - _tmp20 + 21250.0 * _tmp26 * (319751855.0 - 3556947.0 * _tmp14))) + 1 / 20000000000000 * shoulder_lift_dot * (_tmp79 + shoulder_lift_dot * (13589453837500.0 * _tmp26 - _tmp19 - _tmp32 + 26236297263145.0) + shoulder_pan_dot * (8169984177500.0 * _tmp27 + _tmp51) + wrist_1_dot * (-_tmp17 - _tmp32)) + 1 / 40000000000000 * shoulder_pan_dot * (685458925816.0 * _tmp120 * _tmp3 * wrist_3_dot + 2.0 * _tmp50 * wrist_1_dot + shoulder_pan_dot * (_tmp127 * (_tmp14 * (667421074184.0 * _tmp130 + 139521246075.0) + _tmp93) - _tmp109 + 2.0 * _tmp129 * (_tmp104 * _tmp131 + _tmp22 * (_tmp14 * _tmp86 + 139521246075.0)) - 2.0 * _tmp14 * (333710537092.0 * _tmp130 + 139521246075.0) + 2.0 * _tmp21 * _tmp27 * (_tmp131 * _tmp132 + _tmp133 * (75585123750.0 * _tmp14 + _tmp26 * (_tmp111 + _tmp93) - 6794726918750.0) + _tmp22 * (_tmp14 * (_tmp97 - _tmp109 * _tmp128) + _tmp98)) + _tmp54 * _tmp86 + 2.0 * _tmp55 * (166855268546.0 * _tmp10 * (_tmp132 + _tmp134 + _tmp8 * (_tmp104 * _tmp128 - _tmp134)) + _tmp112 - _tmp127 * _tmp92 + _tmp133 * (_tmp131 * _tmp26 - 88923675.0 * _tmp22 * (1569.0 * _tmp26 + 850.0)) + _tmp14 * (2.0 * _tmp22 * (-_tmp128 * _tmp131 - _tmp129 * _tmp85) + _tmp98) + 13589453837500.0 * _tmp26 - _tmp54 * _tmp97 + 13782737505055.0) + 20623041469853.0) + 8.0 * wrist_2_dot * (_tmp14 * (_tmp21 * _tmp82 - _tmp27 * _tmp83) + _tmp22 * (_tmp21 * _tmp83 + _tmp27 * _tmp82))) + 1 / 40000000000000 * wrist_1_dot * (_tmp110 * wrist_1_dot + 685458925816.0 * _tmp123 + 667421074184.0 * _tmp124 * _tmp3) + 85682365727 / 10000000000000 * (wrist_3_dot * wrist_3_dot)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = np.cos(wrist_2)
    _tmp3 = np.sin(wrist_2)
    _tmp4 = np.cos(wrist_3)
    _tmp8 = _tmp4**2
    _tmp10 = _tmp0**2
    _tmp14 = np.sin(wrist_1)
    _tmp56 = _tmp8 - 1
    _tmp107 = 333710537092*_tmp8
    _tmp108 = _tmp10*_tmp56
    _tmp109 = 333710537092*_tmp108
    _tmp110 = _tmp109 - _tmp107 + 5157016724595
    _tmp17 = 139521246075 * _tmp14 - _tmp110
    _tmp111 = 139521246075*_tmp14
    _tmp112 = 166855268546*_tmp8
    _tmp113 = 166855268546*_tmp108
    _tmp19 = _tmp111 + _tmp112 - _tmp113
    _tmp20 = _tmp19 - 8535027879045
    _tmp21 = np.cos(shoulder_lift)
    _tmp22 = np.cos(wrist_1)
    _tmp23 = np.sin(elbow)
    _tmp26 = np.cos(elbow)
    _tmp27 = np.sin(shoulder_lift)
    _tmp114 = 151170247500*_tmp26
    _tmp115 = _tmp22*_tmp23
    _tmp32 = _tmp114*_tmp14 + 151170247500*_tmp115
    _tmp116 = _tmp21*_tmp23
    _tmp117 = _tmp26*_tmp27
    _tmp100 = _tmp116 + _tmp117
    _tmp101 = _tmp21*_tmp26 - _tmp23*_tmp27
    _tmp118 = _tmp100*_tmp14
    _tmp119 = _tmp101*_tmp22
    _tmp120 = -_tmp100*_tmp22 - _tmp101*_tmp14
    _tmp121 = _tmp4*np.sin(wrist_3)
    _tmp122 = 333710537092*_tmp3
    _tmp50 = 38824076505 * _tmp119 - 38824076505 * _tmp118 + _tmp122 * (_tmp0 * _tmp120 * _tmp56 + _tmp121 * (_tmp118 - _tmp119))
    _tmp51 = 1542852382325*_tmp116 + 1542852382325*_tmp117 + _tmp50
    _tmp52 = _tmp26**2
    _tmp54 = _tmp22**2
    _tmp55 = _tmp21**2
    _tmp74 = 83427634273*_tmp8 + 1182782365727
    _tmp123 = _tmp0*wrist_3_dot
    _tmp124 = _tmp121*wrist_2_dot
    _tmp79 = _tmp122*_tmp124 + 342729462908*_tmp123
    _tmp125 = _tmp0*_tmp121
    _tmp126 = 83427634273*_tmp125
    _tmp82 = _tmp126*_tmp26 + _tmp23*_tmp74
    _tmp83 = _tmp126*_tmp23 - _tmp26*_tmp74
    _tmp85 = _tmp107 + 4296223275405
    _tmp86 = _tmp109 + _tmp85
    _tmp104 = 2*_tmp54 - 1
    _tmp92 = _tmp112 - 3767457879045
    _tmp93 = -_tmp104*_tmp113 - _tmp54*_tmp85 + _tmp92
    _tmp127 = 2*_tmp52
    _tmp128 = _tmp127 - 1
    _tmp129 = _tmp23*_tmp26
    _tmp97 = 1334842148368*_tmp125*_tmp129 - _tmp128*_tmp85
    _tmp98 = -_tmp114 - 279042492150*_tmp52 + 139521246075
    _tmp130 = _tmp125*_tmp22
    _tmp131 = 333710537092*_tmp125
    _tmp132 = -_tmp104*_tmp128
    _tmp133 = 2*_tmp23
    _tmp134 = 4*_tmp115*_tmp14*_tmp26
    _out_0_0 = 1 / 10000000000000 * _tmp74 * wrist_2_dot ** 2 + 1 / 20000000000000 * elbow_dot * (-_tmp17 * wrist_1_dot - _tmp20 * elbow_dot + _tmp51 * shoulder_pan_dot + _tmp79 + 2 * shoulder_lift_dot * (-75585123750 * _tmp115 - _tmp20 + 21250 * _tmp26 * (319751855 - 3556947 * _tmp14))) + 1 / 20000000000000 * shoulder_lift_dot * (_tmp79 + shoulder_lift_dot * (13589453837500 * _tmp26 - _tmp19 - _tmp32 + 26236297263145) + shoulder_pan_dot * (8169984177500 * _tmp27 + _tmp51) + wrist_1_dot * (-_tmp17 - _tmp32)) + 1 / 40000000000000 * shoulder_pan_dot * (685458925816 * _tmp120 * _tmp3 * wrist_3_dot + 2 * _tmp50 * wrist_1_dot + shoulder_pan_dot * (_tmp127 * (_tmp14 * (667421074184 * _tmp130 + 139521246075) + _tmp93) - _tmp109 + 2 * _tmp129 * (_tmp104 * _tmp131 + _tmp22 * (_tmp14 * _tmp86 + 139521246075)) - 2 * _tmp14 * (333710537092 * _tmp130 + 139521246075) + 2 * _tmp21 * _tmp27 * (_tmp131 * _tmp132 + _tmp133 * (75585123750 * _tmp14 + _tmp26 * (_tmp111 + _tmp93) - 6794726918750) + _tmp22 * (_tmp14 * (_tmp97 - _tmp109 * _tmp128) + _tmp98)) + _tmp54 * _tmp86 + 2 * _tmp55 * (166855268546 * _tmp10 * (_tmp132 + _tmp134 + _tmp8 * (_tmp104 * _tmp128 - _tmp134)) + _tmp112 - _tmp127 * _tmp92 + _tmp133 * (_tmp131 * _tmp26 - 88923675 * _tmp22 * (1569 * _tmp26 + 850)) + _tmp14 * (2 * _tmp22 * (-_tmp128 * _tmp131 - _tmp129 * _tmp85) + _tmp98) + 13589453837500 * _tmp26 - _tmp54 * _tmp97 + 13782737505055) + 20623041469853) + 8 * wrist_2_dot * (_tmp14 * (_tmp21 * _tmp82 - _tmp27 * _tmp83) + _tmp22 * (_tmp21 * _tmp83 + _tmp27 * _tmp82))) + 1 / 40000000000000 * wrist_1_dot * (_tmp110 * wrist_1_dot + 685458925816 * _tmp123 + 667421074184 * _tmp124 * _tmp3) + 85682365727 / 10000000000000 * wrist_3_dot ** 2
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 254.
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
    _k0 = 40.0 * g
    _k1 = 25.0 * g
    _Mr_5_5 = 85682365727/5000000000000
    return (_k0, _k1, _Mr_5_5,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    g, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _k0, _k1, _Mr_5_5, = _c[1]
    _tmp1 = math.cos(shoulder_lift)
    _tmp3 = math.sin(shoulder_lift)
    _tmp6 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp11 = math.cos(elbow)
    _tmp12 = math.sin(elbow)
    _tmp21 = math.sin(wrist_1)
    _tmp22 = math.cos(wrist_1)
    _tmp31 = math.cos(wrist_2)
    _tmp32 = math.sin(wrist_2)
    _tmp40 = math.cos(wrist_3)
    _tmp41 = math.sin(wrist_3)
    _tmp46 = (_tmp11*_tmp11)
    _tmp48 = (_tmp22*_tmp22)
    _tmp137 = (_tmp1*_tmp1)
    _tmp51 = (_tmp31*_tmp31)
    _tmp56 = (_tmp40*_tmp40)
    _tmp138 = _tmp56 - 1.0
    _tmp219 = _tmp11*_tmp21
    _tmp220 = _tmp12*_tmp22
    _tmp189 = _tmp219 + _tmp220
    _tmp190 = _tmp11*_tmp22 - _tmp12*_tmp21
    _tmp221 = _tmp1*_tmp190
    _tmp222 = _tmp40*_tmp41
    _tmp223 = -_tmp1*_tmp189 - _tmp190*_tmp3
    _tmp224 = (83427634273/5000000000000)*_tmp32
    _tmp258 = _tmp189*_tmp3
    _tmp122 = 7764815301 / 4000000000000 * _tmp221 + _tmp224 * (_tmp138 * _tmp223 * _tmp31 + _tmp222 * (_tmp258 - _tmp221)) - 7764815301 / 4000000000000 * _tmp258
    _tmp225 = _tmp1*_tmp12
    _tmp226 = _tmp11*_tmp3
    _tmp123 = _tmp122 + (61714095293/800000000000)*_tmp225 + (61714095293/800000000000)*_tmp226
    _tmp124 = _tmp123 + (3267993671/8000000000)*_tmp3
    _tmp155 = 83427634273.0*_tmp56 + 1182782365727.0
    _tmp227 = _tmp222*_tmp31
    _tmp259 = _tmp22*_tmp227
    _tmp156 = _tmp155*_tmp21 + 83427634273.0*_tmp259
    _tmp157 = 83427634273.0 * _tmp21 * _tmp31 * _tmp40 * _tmp41 - _tmp155 * _tmp22
    _tmp128 = (1/5000000000000)*_tmp1*(_tmp11*_tmp157 + _tmp12*_tmp156) + (1/5000000000000)*_tmp3*(_tmp11*_tmp156 - _tmp12*_tmp157)
    _tmp129 = (85682365727/5000000000000)*_tmp223*_tmp32
    _tmp228 = (83427634273/5000000000000)*_tmp56
    _tmp229 = _tmp138*_tmp51
    _tmp230 = (83427634273/5000000000000)*_tmp229
    _tmp200 = _tmp230 - _tmp228
    _tmp131 = 5580849843 / 400000000000 * _tmp21 - _tmp200
    _tmp132 = _tmp131 - 1707005575809/2000000000000
    _tmp133 = (60468099/8000000000)*_tmp219 + (60468099/8000000000)*_tmp220
    _tmp134 = (1087156307/1600000000)*_tmp11 - _tmp132 - _tmp133
    _tmp231 = _tmp200 + 1031403344919/4000000000000
    _tmp135 = (5580849843/800000000000)*_tmp21 - _tmp231
    _tmp136 = -_tmp133 - _tmp135
    _tmp159 = shoulder_pan_dot * (_tmp12 * _tmp3 - _tmp1 * _tmp11)
    _tmp160 = _tmp225 + _tmp226
    _tmp161 = (shoulder_pan_dot*shoulder_pan_dot)
    _ne13 = -_tmp161*(_tmp137 + (_tmp3*_tmp3))
    _ne17 = -_tmp137*_tmp161 - _tmp6
    _tmp232 = _tmp161*_tmp3
    _ne18 = 1 / 40 * _tmp1 * (17.0 * _tmp232 - _k0)
    _tmp233 = 2717.0*shoulder_pan_dot
    _tmp234 = _tmp3*shoulder_lift_dot
    _ne19 = -1197/10000*_ne13 - 1/20000*shoulder_pan_dot*(_tmp233 + 17000.0*_tmp234)
    _tmp235 = _tmp3*g
    _ne20 = (17/40)*_ne17 - _tmp235
    _tmp19 = (_tmp159*_tmp159)
    _tmp205 = elbow_dot + shoulder_lift_dot
    _tmp15 = (_tmp205*_tmp205)
    _tmp236 = _tmp160 * _tmp22 * shoulder_pan_dot - _tmp159 * _tmp21
    _tmp237 = _tmp160*shoulder_pan_dot
    _tmp238 = _tmp159*_tmp22 + _tmp21*_tmp237
    _ne26 = _ne18*_tmp11 - _ne20*_tmp12
    _ne27 = _ne18*_tmp12 + _ne20*_tmp11
    _ne36 = -_tmp15 - _tmp19
    _tmp239 = _tmp159*_tmp237
    _ne37 = _ne26 - 1569/4000*_tmp239
    _tmp240 = _tmp205*_tmp237
    _ne38 = _ne19 - 1569/2000*_tmp240
    _ne39 = _ne27 + (1569/4000)*_ne36
    _tmp29 = (_tmp236*_tmp236)
    _tmp261 = _tmp205 + wrist_1_dot
    _tmp33 = _tmp236*_tmp31 + _tmp261*_tmp32
    _tmp34 = _tmp261 * _tmp31 - _tmp236 * _tmp32
    _tmp26 = (_tmp238*_tmp238)
    _ne43 = -_tmp238*_tmp261
    _ne44 = _tmp236*_tmp261
    _ne45 = -_ne37*_tmp21 - _ne39*_tmp22
    _ne46 = _ne37*_tmp22 - _ne39*_tmp21
    _ne48 = _tmp236 * _tmp261 - _ne44
    _ne51 = -_tmp26 - _tmp29
    _tmp241 = _tmp238*_tmp261
    _ne54 = _ne43 + _tmp241
    _ne56 = _ne45 + (93/1000)*_ne48
    _ne57 = _ne38 + (93/1000)*_ne51
    _ne58 = _ne46 + (93/1000)*_ne54
    _tmp38 = (_tmp33*_tmp33)
    _tmp35 = (_tmp34*_tmp34)
    _ne61 = _tmp238 + wrist_2_dot
    _tmp42 = _tmp33 * _tmp40 - _ne61 * _tmp41
    _tmp43 = _ne61*_tmp40 + _tmp33*_tmp41
    _ne62 = _ne43*_tmp31 + _tmp34*wrist_2_dot
    _ne63 = -_ne43*_tmp32 - _tmp33*wrist_2_dot
    _ne64 = _ne56*_tmp31 + _ne57*_tmp32
    _ne65 = _ne57 * _tmp31 - _ne56 * _tmp32
    _tmp242 = _ne61*_tmp33
    _ne68 = _ne63 + _tmp242
    _tmp243 = _ne61*_tmp34
    _ne71 = _tmp243 - _ne62
    _ne74 = -_tmp35 - _tmp38
    _ne75 = _ne64 + (1893/20000)*_ne68
    _ne76 = _ne65 + (1893/20000)*_ne71
    _ne77 = _ne58 + (1893/20000)*_ne74
    _ne79 = _tmp34 + wrist_3_dot
    _ne81 = _ne62 * _tmp40 - _ne44 * _tmp41 - _tmp43 * wrist_3_dot
    _ne82 = _ne44*_tmp40 + _ne62*_tmp41 + _tmp42*wrist_3_dot
    _ne83 = _ne75*_tmp40 - _ne77*_tmp41
    _ne84 = _ne75*_tmp41 + _ne77*_tmp40
    _ne86 = 8393 / 25000 * _tmp1 * (7.0 * _tmp232 - _k1)
    _ne87 = -8393/20000000*shoulder_pan_dot*(_tmp233 + 11200.0*_tmp234)
    _ne88 = (58751/25000)*_ne17 - 8393/1000*_tmp235
    _ne89 = -7/25*_ne87 + (21933697591/50000000000)*_tmp3*shoulder_lift_dot*shoulder_pan_dot
    _ne90 = (7/25)*_ne86 + (21178327591/100000000000)*_tmp1*_tmp232
    _ne92 = (91/40)*_ne26 - 91/160*_tmp239
    _ne93 = (91/40)*_ne19 - 91/80*_tmp240
    _ne94 = (91/40)*_ne27 + (91/160)*_ne36
    _ne95 = -1/4*_ne93 + (11848953389/125000000000)*_tmp160*_tmp205*shoulder_pan_dot
    _ne96 = (1/4)*_ne92 - 11337078389/250000000000*_tmp239
    _ne101 = (111172755531/1000000000000)*_ne43 + (108247244469/1000000000000)*_tmp241
    _ne107 = (111172755531/1000000000000)*_ne62 + (108247244469/1000000000000)*_tmp243
    _ne108 = (111172755531/1000000000000)*_ne63 - 108247244469/1000000000000*_tmp242
    _tmp244 = (83427634273/5000000000000)*_tmp43
    _ne113 = _ne79*_tmp244 + (85682365727/5000000000000)*_ne81
    _ne114 = (85682365727/5000000000000)*_ne63 - _tmp244*_tmp42
    _tmp245 = (1879/10000)*_ne83
    _tmp262 = (1879/10000)*_ne84
    _ne116 = _tmp245*_tmp40 + _tmp262*_tmp41
    _ne117 = _tmp262 * _tmp40 - _tmp245 * _tmp41
    _ne118 = _ne116 + (1219/1000)*_ne64
    _ne119 = (1219/1000)*_ne65 + (1879/10000)*_ne76
    _ne120 = _ne117 + (1219/1000)*_ne58
    _tmp246 = (16911/500000)*_ne82
    _ne121 = _ne107 + _ne113*_tmp40 - 3556947/200000000*_ne76 + _tmp246*_tmp41
    _ne122 = _ne108 + _ne114 + (1893/20000)*_ne116
    _tmp247 = (10971/50000)*_ne44
    _ne123 = _tmp246 * _tmp40 - _ne113 * _tmp41 + _tmp247
    _ne124 = _ne118*_tmp31 - _ne119*_tmp32
    _ne125 = _ne118*_tmp32 + _ne119*_tmp31
    _ne126 = _ne124 + (1219/1000)*_ne45
    _ne127 = _ne125 + (1219/1000)*_ne38
    _ne128 = _ne120 + (1219/1000)*_ne46
    _ne129 = _ne101 + (93/1000)*_ne120 + _ne121*_tmp31 - _ne122*_tmp32
    _ne130 = _ne121*_tmp32 + _ne122*_tmp31 - 108247244469/1000000000000*_tmp236*_tmp238
    _ne131 = _ne123 - 93/1000*_ne124 + _tmp247
    _ne132 = _ne128 * _tmp22 - _ne126 * _tmp21
    _ne133 = -_ne126*_tmp22 - _ne128*_tmp21
    _ne134 = _ne132 + _ne92
    _ne135 = _ne127 + _ne93
    _ne136 = _ne133 + _ne94
    _ne137 = -1569/4000*_ne127 - _ne129*_tmp21 + _ne131*_tmp22 + _ne95
    _ne138 = _ne130 + (1569/4000)*_ne132 + _ne96
    _ne139 = -_ne129*_tmp22 - _ne131*_tmp21 + (819/200000)*_tmp159*_tmp205
    _ne140 = _ne134*_tmp11 + _ne136*_tmp12
    _ne141 = _ne136 * _tmp11 - _ne134 * _tmp12
    _ne142 = _ne140 + _ne86
    _ne144 = _ne141 + _ne88
    _ne145 = -17/40*_ne135 + _ne137*_tmp11 + _ne139*_tmp12 - 1197/10000*_ne141 + _ne89
    _ne146 = _ne138 + (17/40)*_ne140 + _ne90
    _ne147 = _ne139 * _tmp11 - _ne137 * _tmp12 + 1197 / 10000 * _ne140 - 75537 / 5000000 * _tmp1 * shoulder_lift_dot * shoulder_pan_dot
    _ne148 = _ne144 * _tmp1 - _ne142 * _tmp3
    _ne152 = -_ne145*_tmp1 - _ne147*_tmp3 - 2717/20000*_ne148
    _tmp177 = 333710537092.0*_tmp56 + 4296223275405.0
    _tmp216 = _tmp177 + 333710537092.0*_tmp229
    _tmp180 = 2.0*_tmp48 - 1.0
    _tmp183 = _tmp21*(667421074184.0*_tmp259 + 139521246075.0)
    _tmp218 = _tmp183 + 166855268546.0*_tmp229 + 166855268546.0*_tmp56
    _tmp249 = _tmp216*_tmp48
    _tmp250 = _tmp249 - _tmp218
    _tmp263 = _tmp250 + 3767457879045.0
    _tmp251 = 333710537092.0*_tmp180*_tmp227
    _tmp252 = _tmp21*_tmp216 + 139521246075.0
    _tmp253 = 75585123750.0*_tmp21
    _tmp254 = 2.0*_tmp46
    _tmp255 = 1.0 - _tmp254
    _tmp256 = _tmp222*_tmp224
    _tmp257 = (85682365727/5000000000000)*_tmp31
    _tmp264 = _tmp22*_tmp252 + _tmp251
    _Mr_0_0 = 1 / 10000000000000 * _tmp1 * _tmp3 * (2.0 * _tmp12 * (_tmp253 - _tmp11 * _tmp263 - 6794726918750.0) + _tmp22 * (_tmp21 * _tmp216 * _tmp255 - 151170247500.0 * _tmp11 - 279042492150.0 * _tmp46 + 139521246075.0) + _tmp251 * _tmp255) + 1 / 10000000000000 * _tmp11 * _tmp12 * _tmp264 + 1 / 10000000000000 * _tmp137 * (2.0 * _tmp11 * (-_tmp12 * _tmp264 - _tmp253 + 6794726918750.0) - 151170247500.0 * _tmp220 - _tmp250 + _tmp254 * _tmp263 + 13782737505055.0) - 1 / 10000000000000 * _tmp21 * (333710537092.0 * _tmp259 + 139521246075.0) - _tmp230 + 1 / 20000000000000 * _tmp249 - 1 / 10000000000000 * _tmp263 * _tmp46 + 20623041469853 / 20000000000000
    _Mr_1_1 = (17/4000000000)*_tmp11*(319751855.0 - 3556947.0*_tmp21) - _tmp131 - 60468099/4000000000*_tmp220 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp132
    _Mr_3_2 = -_tmp135
    _Mr_4_4 = _tmp228 + 1182782365727/5000000000000
    _rhs_0_0 = _tau[0] - _ne152
    _rhs_1_0 = _tau[1] - _ne146
    _rhs_2_0 = _tau[2] - _ne138
    _rhs_3_0 = _tau[3] - _ne130
    _rhs_4_0 = _tau[4] - _ne123
    _rhs_5_0 = _tau[5] - _ne114
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp124*_id0
    _l2_0 = _tmp123*_id0
    _l3_0 = _tmp122*_id0
    _l4_0 = _tmp128*_id0
    _l5_0 = _tmp129*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp124
    _id1 = 1.0/_d1
    _w2_1 = _tmp134 - _l2_0*_tmp124
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp136 - _l3_0*_tmp124
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp256 - _l4_0*_tmp124
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp257 - _l5_0*_tmp124
    _l5_1 = _w5_1*_id1
    _d2 = _Mr_2_2 - _l2_0*_tmp123 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp123 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp256 - _l4_0*_tmp123 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _tmp257 - _l5_0*_tmp123 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _tmp231 - _l3_0*_tmp122 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _tmp256 - _l4_0*_tmp122 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _tmp257 - _l5_0*_tmp122 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _Mr_4_4 - _l4_0*_tmp128 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _w5_4 = -_l5_0*_tmp128 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_tmp129 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
    _id5 = 1.0/_d5
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _y4_0 = _rhs_4_0 - _l4_0*_rhs_0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0
    _y5_0 = _rhs_5_0 - _l5_0*_rhs_0_0 - _l5_1*_y1_0 - _l5_2*_y2_0 - _l5_3*_y3_0 - _l5_4*_y4_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _z4_0 = _y4_0*_id4
    _z5_0 = _y5_0*_id5
    _etad_4_0 = _z4_0 - _l5_4*_z5_0
    _etad_3_0 = _z3_0 - _l4_3*_etad_4_0 - _l5_3*_z5_0
    _etad_2_0 = _z2_0 - _l3_2*_etad_3_0 - _l4_2*_etad_4_0 - _l5_2*_z5_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_etad_3_0 - _l4_1*_etad_4_0 - _l5_1*_z5_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_etad_3_0 - _l4_0*_etad_4_0 - _l5_0*_z5_0
    return [shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, _etad_0_0, _etad_1_0, _etad_2_0, _etad_3_0, _etad_4_0, _z5_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    g, = _p
    _tmp1 = np.cos(shoulder_lift)
    _tmp3 = np.sin(shoulder_lift)
    _tmp6 = shoulder_lift_dot**2
    _tmp11 = np.cos(elbow)
    _tmp12 = np.sin(elbow)
    _tmp21 = np.sin(wrist_1)
    _tmp22 = np.cos(wrist_1)
    _tmp31 = np.cos(wrist_2)
    _tmp32 = np.sin(wrist_2)
    _tmp40 = np.cos(wrist_3)
    _tmp41 = np.sin(wrist_3)
    _tmp46 = _tmp11**2
    _tmp48 = _tmp22**2
    _tmp137 = _tmp1**2
    _tmp51 = _tmp31**2
    _tmp56 = _tmp40**2
    _tmp138 = _tmp56 - 1
    _tmp219 = _tmp11*_tmp21
    _tmp220 = _tmp12*_tmp22
    _tmp189 = _tmp219 + _tmp220
    _tmp190 = _tmp11*_tmp22 - _tmp12*_tmp21
    _tmp221 = _tmp1*_tmp190
    _tmp222 = _tmp40*_tmp41
    _tmp223 = -_tmp1*_tmp189 - _tmp190*_tmp3
    _tmp224 = (83427634273/5000000000000)*_tmp32
    _tmp258 = _tmp189*_tmp3
    _tmp122 = 7764815301 / 4000000000000 * _tmp221 + _tmp224 * (_tmp138 * _tmp223 * _tmp31 + _tmp222 * (_tmp258 - _tmp221)) - 7764815301 / 4000000000000 * _tmp258
    _tmp225 = _tmp1*_tmp12
    _tmp226 = _tmp11*_tmp3
    _tmp123 = _tmp122 + (61714095293/800000000000)*_tmp225 + (61714095293/800000000000)*_tmp226
    _tmp124 = _tmp123 + (3267993671/8000000000)*_tmp3
    _tmp155 = 83427634273*_tmp56 + 1182782365727
    _tmp227 = _tmp222*_tmp31
    _tmp259 = _tmp22*_tmp227
    _tmp156 = _tmp155*_tmp21 + 83427634273*_tmp259
    _tmp157 = 83427634273 * _tmp21 * _tmp31 * _tmp40 * _tmp41 - _tmp155 * _tmp22
    _tmp128 = (1/5000000000000)*_tmp1*(_tmp11*_tmp157 + _tmp12*_tmp156) + (1/5000000000000)*_tmp3*(_tmp11*_tmp156 - _tmp12*_tmp157)
    _tmp129 = (85682365727/5000000000000)*_tmp223*_tmp32
    _tmp228 = (83427634273/5000000000000)*_tmp56
    _tmp229 = _tmp138*_tmp51
    _tmp230 = (83427634273/5000000000000)*_tmp229
    _tmp200 = _tmp230 - _tmp228
    _tmp131 = 5580849843 / 400000000000 * _tmp21 - _tmp200
    _tmp132 = _tmp131 - 1707005575809/2000000000000
    _tmp133 = (60468099/8000000000)*_tmp219 + (60468099/8000000000)*_tmp220
    _tmp134 = (1087156307/1600000000)*_tmp11 - _tmp132 - _tmp133
    _tmp231 = _tmp200 + 1031403344919/4000000000000
    _tmp135 = (5580849843/800000000000)*_tmp21 - _tmp231
    _tmp136 = -_tmp133 - _tmp135
    _tmp159 = shoulder_pan_dot * (_tmp12 * _tmp3 - _tmp1 * _tmp11)
    _tmp160 = _tmp225 + _tmp226
    _tmp161 = shoulder_pan_dot**2
    _ne13 = -_tmp161*(_tmp137 + _tmp3**2)
    _ne17 = -_tmp137*_tmp161 - _tmp6
    _tmp232 = _tmp161*_tmp3
    _ne18 = (1/40)*_tmp1*(17*_tmp232 - 40*g)
    _tmp233 = 2717*shoulder_pan_dot
    _tmp234 = _tmp3*shoulder_lift_dot
    _ne19 = -1197/10000*_ne13 - 1/20000*shoulder_pan_dot*(_tmp233 + 17000*_tmp234)
    _tmp235 = _tmp3*g
    _ne20 = (17/40)*_ne17 - _tmp235
    _tmp19 = _tmp159**2
    _tmp205 = elbow_dot + shoulder_lift_dot
    _tmp15 = _tmp205**2
    _tmp236 = _tmp160 * _tmp22 * shoulder_pan_dot - _tmp159 * _tmp21
    _tmp237 = _tmp160*shoulder_pan_dot
    _tmp238 = _tmp159*_tmp22 + _tmp21*_tmp237
    _ne26 = _ne18*_tmp11 - _ne20*_tmp12
    _ne27 = _ne18*_tmp12 + _ne20*_tmp11
    _ne36 = -_tmp15 - _tmp19
    _tmp239 = _tmp159*_tmp237
    _ne37 = _ne26 - 1569/4000*_tmp239
    _tmp240 = _tmp205*_tmp237
    _ne38 = _ne19 - 1569/2000*_tmp240
    _ne39 = _ne27 + (1569/4000)*_ne36
    _tmp29 = _tmp236**2
    _tmp261 = _tmp205 + wrist_1_dot
    _tmp33 = _tmp236*_tmp31 + _tmp261*_tmp32
    _tmp34 = _tmp261 * _tmp31 - _tmp236 * _tmp32
    _tmp26 = _tmp238**2
    _ne43 = -_tmp238*_tmp261
    _ne44 = _tmp236*_tmp261
    _ne45 = -_ne37*_tmp21 - _ne39*_tmp22
    _ne46 = _ne37*_tmp22 - _ne39*_tmp21
    _ne48 = _tmp236 * _tmp261 - _ne44
    _ne51 = -_tmp26 - _tmp29
    _tmp241 = _tmp238*_tmp261
    _ne54 = _ne43 + _tmp241
    _ne56 = _ne45 + (93/1000)*_ne48
    _ne57 = _ne38 + (93/1000)*_ne51
    _ne58 = _ne46 + (93/1000)*_ne54
    _tmp38 = _tmp33**2
    _tmp35 = _tmp34**2
    _ne61 = _tmp238 + wrist_2_dot
    _tmp42 = _tmp33 * _tmp40 - _ne61 * _tmp41
    _tmp43 = _ne61*_tmp40 + _tmp33*_tmp41
    _ne62 = _ne43*_tmp31 + _tmp34*wrist_2_dot
    _ne63 = -_ne43*_tmp32 - _tmp33*wrist_2_dot
    _ne64 = _ne56*_tmp31 + _ne57*_tmp32
    _ne65 = _ne57 * _tmp31 - _ne56 * _tmp32
    _tmp242 = _ne61*_tmp33
    _ne68 = _ne63 + _tmp242
    _tmp243 = _ne61*_tmp34
    _ne71 = _tmp243 - _ne62
    _ne74 = -_tmp35 - _tmp38
    _ne75 = _ne64 + (1893/20000)*_ne68
    _ne76 = _ne65 + (1893/20000)*_ne71
    _ne77 = _ne58 + (1893/20000)*_ne74
    _ne79 = _tmp34 + wrist_3_dot
    _ne81 = _ne62 * _tmp40 - _ne44 * _tmp41 - _tmp43 * wrist_3_dot
    _ne82 = _ne44*_tmp40 + _ne62*_tmp41 + _tmp42*wrist_3_dot
    _ne83 = _ne75*_tmp40 - _ne77*_tmp41
    _ne84 = _ne75*_tmp41 + _ne77*_tmp40
    _ne86 = (8393/25000)*_tmp1*(7*_tmp232 - 25*g)
    _ne87 = -8393/20000000*shoulder_pan_dot*(_tmp233 + 11200*_tmp234)
    _ne88 = (58751/25000)*_ne17 - 8393/1000*_tmp235
    _ne89 = -7/25*_ne87 + (21933697591/50000000000)*_tmp3*shoulder_lift_dot*shoulder_pan_dot
    _ne90 = (7/25)*_ne86 + (21178327591/100000000000)*_tmp1*_tmp232
    _ne92 = (91/40)*_ne26 - 91/160*_tmp239
    _ne93 = (91/40)*_ne19 - 91/80*_tmp240
    _ne94 = (91/40)*_ne27 + (91/160)*_ne36
    _ne95 = -1/4*_ne93 + (11848953389/125000000000)*_tmp160*_tmp205*shoulder_pan_dot
    _ne96 = (1/4)*_ne92 - 11337078389/250000000000*_tmp239
    _ne101 = (111172755531/1000000000000)*_ne43 + (108247244469/1000000000000)*_tmp241
    _ne107 = (111172755531/1000000000000)*_ne62 + (108247244469/1000000000000)*_tmp243
    _ne108 = (111172755531/1000000000000)*_ne63 - 108247244469/1000000000000*_tmp242
    _tmp244 = (83427634273/5000000000000)*_tmp43
    _ne113 = _ne79*_tmp244 + (85682365727/5000000000000)*_ne81
    _ne114 = (85682365727/5000000000000)*_ne63 - _tmp244*_tmp42
    _tmp245 = (1879/10000)*_ne83
    _tmp262 = (1879/10000)*_ne84
    _ne116 = _tmp245*_tmp40 + _tmp262*_tmp41
    _ne117 = _tmp262 * _tmp40 - _tmp245 * _tmp41
    _ne118 = _ne116 + (1219/1000)*_ne64
    _ne119 = (1219/1000)*_ne65 + (1879/10000)*_ne76
    _ne120 = _ne117 + (1219/1000)*_ne58
    _tmp246 = (16911/500000)*_ne82
    _ne121 = _ne107 + _ne113*_tmp40 - 3556947/200000000*_ne76 + _tmp246*_tmp41
    _ne122 = _ne108 + _ne114 + (1893/20000)*_ne116
    _tmp247 = (10971/50000)*_ne44
    _ne123 = _tmp246 * _tmp40 - _ne113 * _tmp41 + _tmp247
    _ne124 = _ne118*_tmp31 - _ne119*_tmp32
    _ne125 = _ne118*_tmp32 + _ne119*_tmp31
    _ne126 = _ne124 + (1219/1000)*_ne45
    _ne127 = _ne125 + (1219/1000)*_ne38
    _ne128 = _ne120 + (1219/1000)*_ne46
    _ne129 = _ne101 + (93/1000)*_ne120 + _ne121*_tmp31 - _ne122*_tmp32
    _ne130 = _ne121*_tmp32 + _ne122*_tmp31 - 108247244469/1000000000000*_tmp236*_tmp238
    _ne131 = _ne123 - 93/1000*_ne124 + _tmp247
    _ne132 = _ne128 * _tmp22 - _ne126 * _tmp21
    _ne133 = -_ne126*_tmp22 - _ne128*_tmp21
    _ne134 = _ne132 + _ne92
    _ne135 = _ne127 + _ne93
    _ne136 = _ne133 + _ne94
    _ne137 = -1569/4000*_ne127 - _ne129*_tmp21 + _ne131*_tmp22 + _ne95
    _ne138 = _ne130 + (1569/4000)*_ne132 + _ne96
    _ne139 = -_ne129*_tmp22 - _ne131*_tmp21 + (819/200000)*_tmp159*_tmp205
    _ne140 = _ne134*_tmp11 + _ne136*_tmp12
    _ne141 = _ne136 * _tmp11 - _ne134 * _tmp12
    _ne142 = _ne140 + _ne86
    _ne144 = _ne141 + _ne88
    _ne145 = -17/40*_ne135 + _ne137*_tmp11 + _ne139*_tmp12 - 1197/10000*_ne141 + _ne89
    _ne146 = _ne138 + (17/40)*_ne140 + _ne90
    _ne147 = _ne139 * _tmp11 - _ne137 * _tmp12 + 1197 / 10000 * _ne140 - 75537 / 5000000 * _tmp1 * shoulder_lift_dot * shoulder_pan_dot
    _ne148 = _ne144 * _tmp1 - _ne142 * _tmp3
    _ne152 = -_ne145*_tmp1 - _ne147*_tmp3 - 2717/20000*_ne148
    _tmp177 = 333710537092*_tmp56 + 4296223275405
    _tmp216 = _tmp177 + 333710537092*_tmp229
    _tmp180 = 2*_tmp48 - 1
    _tmp183 = _tmp21*(667421074184*_tmp259 + 139521246075)
    _tmp218 = _tmp183 + 166855268546*_tmp229 + 166855268546*_tmp56
    _tmp249 = _tmp216*_tmp48
    _tmp250 = _tmp249 - _tmp218
    _tmp263 = _tmp250 + 3767457879045
    _tmp251 = 333710537092*_tmp180*_tmp227
    _tmp252 = _tmp21*_tmp216 + 139521246075
    _tmp253 = 75585123750*_tmp21
    _tmp254 = 2*_tmp46
    _tmp255 = 1 - _tmp254
    _tmp256 = _tmp222*_tmp224
    _tmp257 = (85682365727/5000000000000)*_tmp31
    _tmp264 = _tmp22*_tmp252 + _tmp251
    _Mr_0_0 = 1 / 10000000000000 * _tmp1 * _tmp3 * (2 * _tmp12 * (_tmp253 - _tmp11 * _tmp263 - 6794726918750) + _tmp22 * (_tmp21 * _tmp216 * _tmp255 - 151170247500 * _tmp11 - 279042492150 * _tmp46 + 139521246075) + _tmp251 * _tmp255) + 1 / 10000000000000 * _tmp11 * _tmp12 * _tmp264 + 1 / 10000000000000 * _tmp137 * (2 * _tmp11 * (-_tmp12 * _tmp264 - _tmp253 + 6794726918750) - 151170247500 * _tmp220 - _tmp250 + _tmp254 * _tmp263 + 13782737505055) - 1 / 10000000000000 * _tmp21 * (333710537092 * _tmp259 + 139521246075) - _tmp230 + 1 / 20000000000000 * _tmp249 - 1 / 10000000000000 * _tmp263 * _tmp46 + 20623041469853 / 20000000000000
    _Mr_1_1 = (17/4000000000)*_tmp11*(319751855 - 3556947*_tmp21) - _tmp131 - 60468099/4000000000*_tmp220 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp132
    _Mr_3_2 = -_tmp135
    _Mr_4_4 = _tmp228 + 1182782365727/5000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _rhs_0_0 = _tau[0] - _ne152
    _rhs_1_0 = _tau[1] - _ne146
    _rhs_2_0 = _tau[2] - _ne138
    _rhs_3_0 = _tau[3] - _ne130
    _rhs_4_0 = _tau[4] - _ne123
    _rhs_5_0 = _tau[5] - _ne114
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp124*_id0
    _l2_0 = _tmp123*_id0
    _l3_0 = _tmp122*_id0
    _l4_0 = _tmp128*_id0
    _l5_0 = _tmp129*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp124
    _id1 = 1.0/_d1
    _w2_1 = _tmp134 - _l2_0*_tmp124
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp136 - _l3_0*_tmp124
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp256 - _l4_0*_tmp124
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp257 - _l5_0*_tmp124
    _l5_1 = _w5_1*_id1
    _d2 = _Mr_2_2 - _l2_0*_tmp123 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp123 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp256 - _l4_0*_tmp123 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _tmp257 - _l5_0*_tmp123 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _tmp231 - _l3_0*_tmp122 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _tmp256 - _l4_0*_tmp122 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _tmp257 - _l5_0*_tmp122 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _Mr_4_4 - _l4_0*_tmp128 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _w5_4 = -_l5_0*_tmp128 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_tmp129 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
    _id5 = 1.0/_d5
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _y4_0 = _rhs_4_0 - _l4_0*_rhs_0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0
    _y5_0 = _rhs_5_0 - _l5_0*_rhs_0_0 - _l5_1*_y1_0 - _l5_2*_y2_0 - _l5_3*_y3_0 - _l5_4*_y4_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _z4_0 = _y4_0*_id4
    _z5_0 = _y5_0*_id5
    _etad_4_0 = _z4_0 - _l5_4*_z5_0
    _etad_3_0 = _z3_0 - _l4_3*_etad_4_0 - _l5_3*_z5_0
    _etad_2_0 = _z2_0 - _l3_2*_etad_3_0 - _l4_2*_etad_4_0 - _l5_2*_z5_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_etad_3_0 - _l4_1*_etad_4_0 - _l5_1*_z5_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_etad_3_0 - _l4_0*_etad_4_0 - _l5_0*_z5_0
    return [shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, _etad_0_0, _etad_1_0, _etad_2_0, _etad_3_0, _etad_4_0, _z5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("12d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 12). Operations after CSE: 579.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (12,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (12,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((12,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    g, = _p
    _Mr_5_5 = 85682365727/5000000000000
    _k0 = 1 / 200000000 * g
    _k1 = 3556947 / 200000000 * g
    return (_Mr_5_5, _k0, _k1,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _Mr_5_5, _k0, _k1, = _c[1]
    _tmp0 = math.cos(elbow)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = math.sin(wrist_1)
    _tmp4 = math.cos(wrist_1)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.cos(shoulder_lift)
    _tmp7 = (_tmp6*_tmp6)
    _tmp9 = math.cos(wrist_2)
    _tmp10 = (_tmp9*_tmp9)
    _tmp15 = math.cos(wrist_3)
    _tmp16 = (_tmp15*_tmp15)
    _tmp25 = math.sin(shoulder_lift)
    _tmp26 = math.sin(elbow)
    _tmp52 = math.sin(wrist_3)
    _tmp405 = _tmp16 - 1.0
    _tmp406 = (83427634273/5000000000000)*_tmp10*_tmp405
    _tmp86 = math.sin(wrist_2)
    _tmp290 = _tmp2*_tmp6
    _tmp291 = _tmp25*_tmp4
    _tmp292 = _tmp290 + _tmp291
    _tmp293 = _tmp26*_tmp292
    _tmp294 = _tmp2*_tmp25
    _tmp295 = _tmp4*_tmp6
    _tmp296 = _tmp294 - _tmp295
    _tmp407 = _tmp0*_tmp296
    _tmp300 = _tmp15*_tmp52
    _tmp301 = _tmp16*_tmp292
    _tmp302 = _tmp292 - _tmp301
    _tmp303 = _tmp16*_tmp296
    _tmp304 = _tmp295 - _tmp294 + _tmp303
    _tmp305 = _tmp0*_tmp302 + _tmp26*_tmp304
    _tmp306 = (83427634273/5000000000000)*_tmp86
    _tmp423 = _tmp293 + _tmp407
    _tmp433 = _tmp300*_tmp423
    _tmp96 = -7764815301/4000000000000*_tmp293 + _tmp306*(_tmp305*_tmp9 + _tmp433) - 7764815301/4000000000000*_tmp407
    _tmp307 = _tmp0*_tmp25
    _tmp308 = _tmp26*_tmp6
    _tmp97 = (61714095293/800000000000)*_tmp307 + (61714095293/800000000000)*_tmp308 + _tmp96
    _tmp98 = (3267993671/8000000000)*_tmp25 + _tmp97
    _tmp309 = _tmp300*_tmp9
    _tmp310 = 83427634273.0*_tmp309
    _tmp311 = 83427634273.0*_tmp16
    _tmp312 = _tmp311 + 1182782365727.0
    _tmp313 = _tmp25*_tmp310 - _tmp312*_tmp6
    _tmp314 = _tmp25*_tmp312 + _tmp310*_tmp6
    _tmp104 = 1 / 5000000000000 * _tmp0 * (_tmp2 * _tmp314 + _tmp313 * _tmp4) + 1 / 5000000000000 * _tmp26 * (_tmp314 * _tmp4 - _tmp2 * _tmp313)
    _tmp315 = _tmp0*_tmp292
    _tmp409 = _tmp26*_tmp296
    _tmp424 = _tmp315 - _tmp409
    _tmp318 = (83427634273/5000000000000)*_tmp16
    _tmp108 = _tmp318 - _tmp406
    _tmp109 = _tmp108 + (5580849843/400000000000)*_tmp2
    _tmp110 = _tmp109 - 1707005575809/2000000000000
    _tmp319 = _tmp26*_tmp4
    _tmp111 = (60468099/8000000000)*_tmp0*_tmp2 + (60468099/8000000000)*_tmp319
    _tmp112 = (1087156307/1600000000)*_tmp0 - _tmp110 - _tmp111
    _tmp113 = _tmp108 + (5580849843/800000000000)*_tmp2 - 1031403344919/4000000000000
    _tmp114 = -_tmp111 - _tmp113
    _tmp320 = _tmp292*_tmp309
    _tmp126 = 83427634273.0 * _tmp0 * (_tmp303 + _tmp320) + 83427634273.0 * _tmp26 * (_tmp301 - _tmp296 * _tmp309)
    _tmp321 = (1/2500000000000)*wrist_3_dot
    _tmp128 = _tmp321*(_tmp126 + 1127365727.0*_tmp293 + 1127365727.0*_tmp407)
    _tmp149 = 83427634273.0*_tmp10*_tmp305
    _tmp322 = 83427634273.0*_tmp301
    _tmp323 = -_tmp296*_tmp311
    _tmp324 = (1/2500000000000)*wrist_2_dot
    _tmp150 = _tmp324 * (_tmp0 * (549677365727.0 * _tmp290 + 549677365727.0 * _tmp291 + _tmp322) + _tmp149 + _tmp26 * (549677365727.0 * _tmp295 - 549677365727.0 * _tmp294 + _tmp323))
    _tmp325 = 333710537092.0*_tmp86
    _tmp410 = _tmp26*_tmp302
    _tmp435 = _tmp300*_tmp424
    _tmp167 = 38824076505.0 * _tmp315 + _tmp325 * (_tmp9 * (_tmp410 - _tmp405 * _tmp407) - _tmp435) - 38824076505.0 * _tmp409
    _tmp171 = (wrist_1_dot*wrist_1_dot)
    _tmp173 = 1542852382325.0*_tmp0*_tmp6 - _tmp167 - 1542852382325.0*_tmp25*_tmp26
    _tmp174 = (elbow_dot*elbow_dot)
    _tmp175 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp326 = 2.0*_tmp7 - 1.0
    _tmp328 = _tmp2*_tmp4
    _tmp411 = 2.0*_tmp5
    _tmp330 = _tmp411 - 1.0
    _tmp332 = _tmp25*_tmp6
    _tmp412 = _tmp326*_tmp328 + _tmp330*_tmp332
    _tmp413 = 2.0*_tmp1
    _tmp414 = _tmp326*_tmp5
    _tmp336 = _tmp290*_tmp291
    _tmp337 = _tmp326 + 4.0*_tmp336
    _tmp338 = _tmp337 - 2.0*_tmp414
    _tmp339 = _tmp0*_tmp26
    _tmp437 = _tmp413 - 1.0
    _tmp438 = _tmp412*_tmp437
    _tmp341 = _tmp338*_tmp339 - _tmp438
    _tmp342 = 2.0*_tmp336
    _tmp343 = 2.0*_tmp339
    _tmp344 = _tmp326*_tmp411 - _tmp337
    _tmp429 = _tmp343*_tmp412
    _tmp345 = _tmp1*_tmp344 + _tmp342 - _tmp414 - _tmp429 + _tmp7
    _tmp346 = _tmp345 - 1.0
    _tmp187 = _tmp300*_tmp341 + _tmp9*(_tmp1*_tmp338 + _tmp16*_tmp346 - _tmp342 + _tmp414 + _tmp429 - _tmp7 + 1.0)
    _tmp347 = _tmp339*_tmp344 + _tmp438
    _tmp195 = _tmp300*(_tmp10*_tmp346 + _tmp345) + _tmp9*(2.0*_tmp16*_tmp347 + _tmp341)
    _tmp348 = 333710537092.0*_tmp16
    _tmp349 = 333710537092.0*_tmp309
    _tmp350 = _tmp348 + 4296223275405.0
    _tmp351 = _tmp332*_tmp350
    _tmp352 = 8592446550810.0*_tmp7
    _tmp353 = 1334842148368.0*_tmp309*_tmp332
    _tmp415 = _tmp326*_tmp348 + _tmp352 - _tmp353 - 4296223275405.0
    _tmp416 = _tmp326*_tmp349 + _tmp351
    _tmp417 = 333710537092.0*_tmp10
    _tmp246 = _tmp348 * (_tmp326 * _tmp339 + _tmp332 * _tmp437) + _tmp349 * (_tmp326 * _tmp437 - 4.0 * _tmp307 * _tmp308) + _tmp4 * (_tmp2 * (4.0 * _tmp339 * _tmp416 - _tmp415 * _tmp437) - 139521246075.0) + _tmp411 * (-_tmp339 * _tmp415 - _tmp416 * _tmp437) + _tmp417 * (_tmp16 * _tmp341 + _tmp347)
    _tmp357 = _tmp291*_tmp6
    _tmp358 = _tmp4*_tmp7
    _tmp359 = _tmp25*_tmp290
    _tmp360 = 151170247500.0*_tmp0
    _tmp247 = _tmp246 + 151170247500.0 * _tmp26 * (_tmp2 * _tmp7 + _tmp357) + _tmp360 * (_tmp359 - _tmp358)
    _tmp361 = 9301416405.0*_tmp2
    _tmp362 = _tmp332*(_tmp361 + 286414885027.0)
    _tmp363 = -_tmp326*_tmp4
    _tmp248 = 15.0*_tmp1*(2.0*_tmp362 + 9301416405.0*_tmp363) + _tmp247 + 15.0*_tmp339*(_tmp326*_tmp361 + 18602832810.0*_tmp357 + 572829770054.0*_tmp7 - 286414885027.0) + 139521246075.0*_tmp358 - 15.0*_tmp362
    _tmp364 = 3100472135.0*_tmp2
    _tmp251 = 90.0*_tmp1*(2.0*_tmp332*(_tmp364 - 83721286201.0) + 3100472135.0*_tmp363) + 90.0*_tmp339*(_tmp326*_tmp364 + 6200944270.0*_tmp357 - 167442572402.0*_tmp7 + 83721286201.0) + 279042492150.0*_tmp358 - 279042492150.0*_tmp359
    _tmp252 = _tmp247 + _tmp251 - 13589453837500.0*_tmp26*_tmp7 + 10.0*_tmp332*(753491575809.0 - 1358945383750.0*_tmp0)
    _tmp365 = 3556947.0*_tmp2
    _tmp366 = _tmp365 - 319751855.0
    _tmp367 = _tmp366*_tmp6
    _tmp253 = 42500.0*_tmp0*(2.0*_tmp25*_tmp367 + 3556947.0*_tmp363) + _tmp246 + _tmp251 + 42500.0*_tmp26*(_tmp326*_tmp365 + 7113894.0*_tmp357 - 639503710.0*_tmp7 + 319751855.0) - 27565475010110.0*_tmp332
    _tmp255 = _tmp0 * (3556947.0 * _tmp291 + _tmp367) + _tmp26 * (3556947.0 * _tmp295 - _tmp25 * _tmp366)
    _tmp257 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp369 = _tmp0*_tmp4
    _tmp259 = 3556947.0 * _tmp369 - _tmp26 * _tmp366
    _tmp261 = _tmp4 * (1700.0 * _tmp0 + 1569.0) - 1700.0 * _tmp2 * _tmp26
    _tmp267 = _tmp0*(83427634273.0*_tmp15*_tmp296*_tmp52*_tmp9 - 633105000000.0*_tmp290 - 633105000000.0*_tmp291) + _tmp149 + _tmp26*(633105000000.0*_tmp294 - 633105000000.0*_tmp295 + 83427634273.0*_tmp320)
    _tmp271 = _tmp126 - 84555000000.0*_tmp293 - 84555000000.0*_tmp407
    _tmp275 = _tmp10 - 1.0
    _tmp370 = elbow_dot + shoulder_lift_dot
    _tmp371 = _tmp370 + wrist_1_dot
    _tmp372 = 83427634273.0*_tmp371
    _tmp373 = 2.0*shoulder_pan_dot
    _tmp374 = 83427634273.0*wrist_2_dot
    _tmp375 = _tmp405*_tmp9
    _tmp419 = _tmp271*shoulder_pan_dot
    _tmp279 = _tmp321 * (_tmp419 * _tmp86 - _tmp275 * _tmp300 * _tmp372) + 1 / 5000000000000 * wrist_2_dot * (_tmp267 * _tmp373 + _tmp309 * _tmp374 + 2.0 * _tmp86 * (wrist_3_dot * (_tmp311 - 84555000000.0) - _tmp372 * _tmp375))
    _tmp281 = _tmp311 + 1127365727.0
    _tmp376 = -83427634273.0*_tmp433
    _tmp287 = _tmp376 + _tmp9 * (_tmp0 * (1127365727.0 * _tmp290 + 1127365727.0 * _tmp291 + _tmp322) + _tmp26 * (1127365727.0 * _tmp295 - 1127365727.0 * _tmp294 + _tmp323))
    _tmp430 = _tmp350 + _tmp405*_tmp417
    _tmp378 = 4296223275405.0*_tmp5
    _tmp379 = _tmp2*(667421074184.0*_tmp309*_tmp4 + 139521246075.0)
    _tmp420 = _tmp16*_tmp330
    _tmp381 = 166855268546.0*_tmp10
    _tmp431 = _tmp378 - _tmp379 + 166855268546.0*_tmp420
    _tmp382 = _tmp381*(_tmp330 - _tmp420) - _tmp431
    _tmp383 = _tmp382 - 3767457879045.0
    _tmp385 = 75585123750.0*_tmp2
    _tmp387 = -85682365727/5000000000000*_tmp424*_tmp86
    _tmp388 = _tmp300*_tmp306
    _tmp389 = (85682365727/5000000000000)*_tmp9
    _tmp391 = 10000000000000.0*_tmp150 - _tmp167*wrist_1_dot
    _tmp392 = _tmp300*wrist_2_dot
    _tmp393 = (1/5000000000000)*_tmp86
    _tmp394 = 7764815301.0*_tmp2 - 308570476465.0
    _tmp395 = (1/20000000000000)*_tmp257
    _tmp396 = 2.0*elbow_dot
    _tmp397 = _tmp174 + _tmp396*shoulder_lift_dot
    _tmp398 = (17/8000000000)*_tmp259
    _tmp399 = 2.0*wrist_1_dot
    _tmp400 = _tmp171 + _tmp370*_tmp399
    _tmp401 = (3556947/800000000000)*_tmp261
    _tmp402 = (5580849843/800000000000)*_tmp4
    _tmp403 = _tmp281*_tmp371
    _tmp404 = _tmp171 + _tmp174 + _tmp175 + _tmp396*(shoulder_lift_dot + wrist_1_dot) + _tmp399*shoulder_lift_dot
    _tmp421 = _tmp330*_tmp349
    _tmp439 = _tmp2*_tmp430 + 139521246075.0
    _Mr_0_0 = 1 / 10000000000000 * _tmp1 * _tmp383 - 1 / 10000000000000 * _tmp2 * (_tmp349 * _tmp4 + 139521246075.0) + 1 / 10000000000000 * _tmp332 * (2.0 * _tmp26 * (_tmp0 * _tmp383 + _tmp385 - 6794726918750.0) + _tmp4 * (-279042492150.0 * _tmp1 - _tmp2 * _tmp430 * _tmp437 - _tmp360 + 139521246075.0) - _tmp421 * _tmp437) + 1 / 10000000000000 * _tmp339 * (_tmp4 * _tmp439 + _tmp421) - _tmp406 + 1 / 20000000000000 * _tmp430 * _tmp5 + 1 / 10000000000000 * _tmp7 * (2.0 * _tmp0 * (_tmp26 * (-_tmp4 * _tmp439 - _tmp421) - _tmp385 + 6794726918750.0) - 151170247500.0 * _tmp319 + _tmp382 + _tmp413 * (_tmp381 * (_tmp420 - _tmp411 + 1.0) + _tmp431 + 3767457879045.0) + 13782737505055.0) + 20623041469853 / 20000000000000
    _Mr_1_1 = -17/4000000000*_tmp0*_tmp366 - _tmp109 - 60468099/4000000000*_tmp319 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp110
    _Mr_2_3 = -_tmp113
    _Mr_3_2 = -_tmp113
    _Mr_3_3 = _tmp406 - _tmp318 + 1031403344919 / 4000000000000
    _Mr_4_4 = _tmp318 + 1182782365727/5000000000000
    _Vr_0_0 = _tmp150 * wrist_1_dot - 1 / 20000000000000 * _tmp167 * _tmp171 + 1 / 20000000000000 * _tmp173 * _tmp174 + 1 / 20000000000000 * _tmp175 * (5.0 * _tmp25 * (_tmp26 * _tmp394 - 7764815301.0 * _tmp369) + _tmp325 * (_tmp435 + _tmp9 * (_tmp0 * _tmp304 - _tmp410)) + 5.0 * _tmp6 * (-_tmp0 * _tmp394 - 7764815301.0 * _tmp319 + 1633996835500.0)) + _tmp321 * wrist_2_dot * (_tmp376 + _tmp9 * (_tmp0 * (83427634273.0 * _tmp16 * _tmp292 - 84555000000.0 * _tmp290 - 84555000000.0 * _tmp291) + _tmp26 * (84555000000.0 * _tmp294 - 84555000000.0 * _tmp295 + _tmp323))) + _tmp393 * (5000000000000.0 * _tmp128 * _tmp371 - _tmp374 * (_tmp187 * _tmp373 + _tmp392 * _tmp424)) + 1 / 10000000000000 * elbow_dot * (_tmp173 * shoulder_lift_dot + _tmp252 * shoulder_pan_dot + _tmp391) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp253 * shoulder_pan_dot + _tmp391) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp248 * wrist_1_dot - 333710537092.0 * _tmp195 * wrist_3_dot)
    _Vr_1_0 = _tmp279 - _tmp253 * _tmp395 - _tmp397 * _tmp398 - _tmp400 * _tmp401 + _k0 * (_tmp255 - 886584500.0 * _tmp6)
    _Vr_2_0 = _tmp175 * _tmp398 - _tmp252 * _tmp395 + _k0 * _tmp255 + _tmp279 - _tmp400 * _tmp402
    _Vr_3_0 = _tmp175 * _tmp401 - _tmp248 * _tmp395 + _tmp279 + _tmp397 * _tmp402 + _k1 * _tmp424
    _Vr_4_0 = -83427634273 / 2500000000000 * _tmp392 * wrist_3_dot + _tmp393 * (83427634273.0 * _tmp187 * _tmp257 + 83427634273.0 * _tmp375 * _tmp404 + 2.0 * _tmp403 * wrist_3_dot) + 1 / 2500000000000 * shoulder_pan_dot * (_tmp287 * wrist_3_dot - _tmp267 * _tmp371)
    _Vr_5_0 = (83427634273/5000000000000)*_tmp195*_tmp257 - _tmp287*_tmp324*shoulder_pan_dot + (83427634273/5000000000000)*_tmp300*(_tmp275*_tmp404 + (wrist_2_dot*wrist_2_dot)) - 1/2500000000000*_tmp86*(_tmp371*_tmp419 + _tmp403*wrist_2_dot)
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp98*_u[1] + _tmp97*_u[2] + _tmp96*_u[3] + _tmp104*_u[4] + _tmp387*_u[5]
    _Mu_1_0 = _tmp98*_u[0] + _Mr_1_1*_u[1] + _tmp112*_u[2] + _tmp114*_u[3] + _tmp388*_u[4] + _tmp389*_u[5]
    _Mu_2_0 = _tmp97*_u[0] + _tmp112*_u[1] + _Mr_2_2*_u[2] + _Mr_2_3*_u[3] + _tmp388*_u[4] + _tmp389*_u[5]
    _Mu_3_0 = _tmp96*_u[0] + _tmp114*_u[1] + _Mr_3_2*_u[2] + _Mr_3_3*_u[3] + _tmp388*_u[4] + _tmp389*_u[5]
    _Mu_4_0 = _tmp104*_u[0] + _tmp388*_u[1] + _tmp388*_u[2] + _tmp388*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp387*_u[0] + _tmp389*_u[1] + _tmp389*_u[2] + _tmp389*_u[3] + _Mr_5_5*_u[5]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    _out_5_0 = _Mu_5_0 + _Vr_5_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    g, = _p
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp2 = np.sin(wrist_1)
    _tmp4 = np.cos(wrist_1)
    _tmp5 = _tmp4**2
    _tmp6 = np.cos(shoulder_lift)
    _tmp7 = _tmp6**2
    _tmp9 = np.cos(wrist_2)
    _tmp10 = _tmp9**2
    _tmp15 = np.cos(wrist_3)
    _tmp16 = _tmp15**2
    _tmp25 = np.sin(shoulder_lift)
    _tmp26 = np.sin(elbow)
    _tmp52 = np.sin(wrist_3)
    _tmp405 = _tmp16 - 1
    _tmp406 = (83427634273/5000000000000)*_tmp10*_tmp405
    _tmp86 = np.sin(wrist_2)
    _tmp290 = _tmp2*_tmp6
    _tmp291 = _tmp25*_tmp4
    _tmp292 = _tmp290 + _tmp291
    _tmp293 = _tmp26*_tmp292
    _tmp294 = _tmp2*_tmp25
    _tmp295 = _tmp4*_tmp6
    _tmp296 = _tmp294 - _tmp295
    _tmp407 = _tmp0*_tmp296
    _tmp300 = _tmp15*_tmp52
    _tmp301 = _tmp16*_tmp292
    _tmp302 = _tmp292 - _tmp301
    _tmp303 = _tmp16*_tmp296
    _tmp304 = _tmp295 - _tmp294 + _tmp303
    _tmp305 = _tmp0*_tmp302 + _tmp26*_tmp304
    _tmp306 = (83427634273/5000000000000)*_tmp86
    _tmp423 = _tmp293 + _tmp407
    _tmp433 = _tmp300*_tmp423
    _tmp96 = -7764815301/4000000000000*_tmp293 + _tmp306*(_tmp305*_tmp9 + _tmp433) - 7764815301/4000000000000*_tmp407
    _tmp307 = _tmp0*_tmp25
    _tmp308 = _tmp26*_tmp6
    _tmp97 = (61714095293/800000000000)*_tmp307 + (61714095293/800000000000)*_tmp308 + _tmp96
    _tmp98 = (3267993671/8000000000)*_tmp25 + _tmp97
    _tmp309 = _tmp300*_tmp9
    _tmp310 = 83427634273*_tmp309
    _tmp311 = 83427634273*_tmp16
    _tmp312 = _tmp311 + 1182782365727
    _tmp313 = _tmp25*_tmp310 - _tmp312*_tmp6
    _tmp314 = _tmp25*_tmp312 + _tmp310*_tmp6
    _tmp104 = 1 / 5000000000000 * _tmp0 * (_tmp2 * _tmp314 + _tmp313 * _tmp4) + 1 / 5000000000000 * _tmp26 * (_tmp314 * _tmp4 - _tmp2 * _tmp313)
    _tmp315 = _tmp0*_tmp292
    _tmp409 = _tmp26*_tmp296
    _tmp424 = _tmp315 - _tmp409
    _tmp318 = (83427634273/5000000000000)*_tmp16
    _tmp108 = _tmp318 - _tmp406
    _tmp109 = _tmp108 + (5580849843/400000000000)*_tmp2
    _tmp110 = _tmp109 - 1707005575809/2000000000000
    _tmp319 = _tmp26*_tmp4
    _tmp111 = (60468099/8000000000)*_tmp0*_tmp2 + (60468099/8000000000)*_tmp319
    _tmp112 = (1087156307/1600000000)*_tmp0 - _tmp110 - _tmp111
    _tmp113 = _tmp108 + (5580849843/800000000000)*_tmp2 - 1031403344919/4000000000000
    _tmp114 = -_tmp111 - _tmp113
    _tmp320 = _tmp292*_tmp309
    _tmp126 = 83427634273 * _tmp0 * (_tmp303 + _tmp320) + 83427634273 * _tmp26 * (_tmp301 - _tmp296 * _tmp309)
    _tmp321 = (1/2500000000000)*wrist_3_dot
    _tmp128 = _tmp321*(_tmp126 + 1127365727*_tmp293 + 1127365727*_tmp407)
    _tmp149 = 83427634273*_tmp10*_tmp305
    _tmp322 = 83427634273*_tmp301
    _tmp323 = -_tmp296*_tmp311
    _tmp324 = (1/2500000000000)*wrist_2_dot
    _tmp150 = _tmp324 * (_tmp0 * (549677365727 * _tmp290 + 549677365727 * _tmp291 + _tmp322) + _tmp149 + _tmp26 * (549677365727 * _tmp295 - 549677365727 * _tmp294 + _tmp323))
    _tmp325 = 333710537092*_tmp86
    _tmp410 = _tmp26*_tmp302
    _tmp435 = _tmp300*_tmp424
    _tmp167 = 38824076505 * _tmp315 + _tmp325 * (_tmp9 * (_tmp410 - _tmp405 * _tmp407) - _tmp435) - 38824076505 * _tmp409
    _tmp171 = wrist_1_dot**2
    _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - 1542852382325*_tmp25*_tmp26
    _tmp174 = elbow_dot**2
    _tmp175 = shoulder_lift_dot**2
    _tmp326 = 2*_tmp7 - 1
    _tmp328 = _tmp2*_tmp4
    _tmp411 = 2*_tmp5
    _tmp330 = _tmp411 - 1
    _tmp332 = _tmp25*_tmp6
    _tmp412 = _tmp326*_tmp328 + _tmp330*_tmp332
    _tmp413 = 2*_tmp1
    _tmp414 = _tmp326*_tmp5
    _tmp336 = _tmp290*_tmp291
    _tmp337 = _tmp326 + 4*_tmp336
    _tmp338 = _tmp337 - 2*_tmp414
    _tmp339 = _tmp0*_tmp26
    _tmp437 = _tmp413 - 1
    _tmp438 = _tmp412*_tmp437
    _tmp341 = _tmp338*_tmp339 - _tmp438
    _tmp342 = 2*_tmp336
    _tmp343 = 2*_tmp339
    _tmp344 = _tmp326*_tmp411 - _tmp337
    _tmp429 = _tmp343*_tmp412
    _tmp345 = _tmp1*_tmp344 + _tmp342 - _tmp414 - _tmp429 + _tmp7
    _tmp346 = _tmp345 - 1
    _tmp187 = _tmp300*_tmp341 + _tmp9*(_tmp1*_tmp338 + _tmp16*_tmp346 - _tmp342 + _tmp414 + _tmp429 - _tmp7 + 1)
    _tmp347 = _tmp339*_tmp344 + _tmp438
    _tmp195 = _tmp300*(_tmp10*_tmp346 + _tmp345) + _tmp9*(2*_tmp16*_tmp347 + _tmp341)
    _tmp348 = 333710537092*_tmp16
    _tmp349 = 333710537092*_tmp309
    _tmp350 = _tmp348 + 4296223275405
    _tmp351 = _tmp332*_tmp350
    _tmp352 = 8592446550810*_tmp7
    _tmp353 = 1334842148368*_tmp309*_tmp332
    _tmp415 = _tmp326*_tmp348 + _tmp352 - _tmp353 - 4296223275405
    _tmp416 = _tmp326*_tmp349 + _tmp351
    _tmp417 = 333710537092*_tmp10
    _tmp246 = _tmp348 * (_tmp326 * _tmp339 + _tmp332 * _tmp437) + _tmp349 * (_tmp326 * _tmp437 - 4 * _tmp307 * _tmp308) + _tmp4 * (_tmp2 * (4 * _tmp339 * _tmp416 - _tmp415 * _tmp437) - 139521246075) + _tmp411 * (-_tmp339 * _tmp415 - _tmp416 * _tmp437) + _tmp417 * (_tmp16 * _tmp341 + _tmp347)
    _tmp357 = _tmp291*_tmp6
    _tmp358 = _tmp4*_tmp7
    _tmp359 = _tmp25*_tmp290
    _tmp360 = 151170247500*_tmp0
    _tmp247 = _tmp246 + 151170247500 * _tmp26 * (_tmp2 * _tmp7 + _tmp357) + _tmp360 * (_tmp359 - _tmp358)
    _tmp361 = 9301416405*_tmp2
    _tmp362 = _tmp332*(_tmp361 + 286414885027)
    _tmp363 = -_tmp326*_tmp4
    _tmp248 = 15*_tmp1*(2*_tmp362 + 9301416405*_tmp363) + _tmp247 + 15*_tmp339*(_tmp326*_tmp361 + 18602832810*_tmp357 + 572829770054*_tmp7 - 286414885027) + 139521246075*_tmp358 - 15*_tmp362
    _tmp364 = 3100472135*_tmp2
    _tmp251 = 90*_tmp1*(2*_tmp332*(_tmp364 - 83721286201) + 3100472135*_tmp363) + 90*_tmp339*(_tmp326*_tmp364 + 6200944270*_tmp357 - 167442572402*_tmp7 + 83721286201) + 279042492150*_tmp358 - 279042492150*_tmp359
    _tmp252 = _tmp247 + _tmp251 - 13589453837500*_tmp26*_tmp7 + 10*_tmp332*(753491575809 - 1358945383750*_tmp0)
    _tmp365 = 3556947*_tmp2
    _tmp366 = _tmp365 - 319751855
    _tmp367 = _tmp366*_tmp6
    _tmp253 = 42500*_tmp0*(2*_tmp25*_tmp367 + 3556947*_tmp363) + _tmp246 + _tmp251 + 42500*_tmp26*(_tmp326*_tmp365 + 7113894*_tmp357 - 639503710*_tmp7 + 319751855) - 27565475010110*_tmp332
    _tmp255 = _tmp0 * (3556947 * _tmp291 + _tmp367) + _tmp26 * (3556947 * _tmp295 - _tmp25 * _tmp366)
    _tmp257 = shoulder_pan_dot**2
    _tmp369 = _tmp0*_tmp4
    _tmp259 = 3556947 * _tmp369 - _tmp26 * _tmp366
    _tmp261 = _tmp4 * (1700 * _tmp0 + 1569) - 1700 * _tmp2 * _tmp26
    _tmp267 = _tmp0*(83427634273*_tmp15*_tmp296*_tmp52*_tmp9 - 633105000000*_tmp290 - 633105000000*_tmp291) + _tmp149 + _tmp26*(633105000000*_tmp294 - 633105000000*_tmp295 + 83427634273*_tmp320)
    _tmp271 = _tmp126 - 84555000000*_tmp293 - 84555000000*_tmp407
    _tmp275 = _tmp10 - 1
    _tmp370 = elbow_dot + shoulder_lift_dot
    _tmp371 = _tmp370 + wrist_1_dot
    _tmp372 = 83427634273*_tmp371
    _tmp373 = 2*shoulder_pan_dot
    _tmp374 = 83427634273*wrist_2_dot
    _tmp375 = _tmp405*_tmp9
    _tmp419 = _tmp271*shoulder_pan_dot
    _tmp279 = _tmp321 * (_tmp419 * _tmp86 - _tmp275 * _tmp300 * _tmp372) + 1 / 5000000000000 * wrist_2_dot * (_tmp267 * _tmp373 + _tmp309 * _tmp374 + 2 * _tmp86 * (wrist_3_dot * (_tmp311 - 84555000000) - _tmp372 * _tmp375))
    _tmp281 = _tmp311 + 1127365727
    _tmp376 = -83427634273*_tmp433
    _tmp287 = _tmp376 + _tmp9 * (_tmp0 * (1127365727 * _tmp290 + 1127365727 * _tmp291 + _tmp322) + _tmp26 * (1127365727 * _tmp295 - 1127365727 * _tmp294 + _tmp323))
    _tmp430 = _tmp350 + _tmp405*_tmp417
    _tmp378 = 4296223275405*_tmp5
    _tmp379 = _tmp2*(667421074184*_tmp309*_tmp4 + 139521246075)
    _tmp420 = _tmp16*_tmp330
    _tmp381 = 166855268546*_tmp10
    _tmp431 = _tmp378 - _tmp379 + 166855268546*_tmp420
    _tmp382 = _tmp381*(_tmp330 - _tmp420) - _tmp431
    _tmp383 = _tmp382 - 3767457879045
    _tmp385 = 75585123750*_tmp2
    _tmp387 = -85682365727/5000000000000*_tmp424*_tmp86
    _tmp388 = _tmp300*_tmp306
    _tmp389 = (85682365727/5000000000000)*_tmp9
    _tmp391 = 10000000000000*_tmp150 - _tmp167*wrist_1_dot
    _tmp392 = _tmp300*wrist_2_dot
    _tmp393 = (1/5000000000000)*_tmp86
    _tmp394 = 7764815301*_tmp2 - 308570476465
    _tmp395 = (1/20000000000000)*_tmp257
    _tmp396 = 2*elbow_dot
    _tmp397 = _tmp174 + _tmp396*shoulder_lift_dot
    _tmp398 = (17/8000000000)*_tmp259
    _tmp399 = 2*wrist_1_dot
    _tmp400 = _tmp171 + _tmp370*_tmp399
    _tmp401 = (3556947/800000000000)*_tmp261
    _tmp402 = (5580849843/800000000000)*_tmp4
    _tmp403 = _tmp281*_tmp371
    _tmp404 = _tmp171 + _tmp174 + _tmp175 + _tmp396*(shoulder_lift_dot + wrist_1_dot) + _tmp399*shoulder_lift_dot
    _tmp421 = _tmp330*_tmp349
    _tmp439 = _tmp2*_tmp430 + 139521246075
    _Mr_0_0 = 1 / 10000000000000 * _tmp1 * _tmp383 - 1 / 10000000000000 * _tmp2 * (_tmp349 * _tmp4 + 139521246075) + 1 / 10000000000000 * _tmp332 * (2 * _tmp26 * (_tmp0 * _tmp383 + _tmp385 - 6794726918750) + _tmp4 * (-279042492150 * _tmp1 - _tmp2 * _tmp430 * _tmp437 - _tmp360 + 139521246075) - _tmp421 * _tmp437) + 1 / 10000000000000 * _tmp339 * (_tmp4 * _tmp439 + _tmp421) - _tmp406 + 1 / 20000000000000 * _tmp430 * _tmp5 + 1 / 10000000000000 * _tmp7 * (2 * _tmp0 * (_tmp26 * (-_tmp4 * _tmp439 - _tmp421) - _tmp385 + 6794726918750) - 151170247500 * _tmp319 + _tmp382 + _tmp413 * (_tmp381 * (_tmp420 - _tmp411 + 1) + _tmp431 + 3767457879045) + 13782737505055) + 20623041469853 / 20000000000000
    _Mr_1_1 = -17/4000000000*_tmp0*_tmp366 - _tmp109 - 60468099/4000000000*_tmp319 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp110
    _Mr_2_3 = -_tmp113
    _Mr_3_2 = -_tmp113
    _Mr_3_3 = _tmp406 - _tmp318 + 1031403344919 / 4000000000000
    _Mr_4_4 = _tmp318 + 1182782365727/5000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _Vr_0_0 = _tmp150 * wrist_1_dot - 1 / 20000000000000 * _tmp167 * _tmp171 + 1 / 20000000000000 * _tmp173 * _tmp174 + 1 / 20000000000000 * _tmp175 * (5 * _tmp25 * (_tmp26 * _tmp394 - 7764815301 * _tmp369) + _tmp325 * (_tmp435 + _tmp9 * (_tmp0 * _tmp304 - _tmp410)) + 5 * _tmp6 * (-_tmp0 * _tmp394 - 7764815301 * _tmp319 + 1633996835500)) + _tmp321 * wrist_2_dot * (_tmp376 + _tmp9 * (_tmp0 * (83427634273 * _tmp16 * _tmp292 - 84555000000 * _tmp290 - 84555000000 * _tmp291) + _tmp26 * (84555000000 * _tmp294 - 84555000000 * _tmp295 + _tmp323))) + _tmp393 * (5000000000000 * _tmp128 * _tmp371 - _tmp374 * (_tmp187 * _tmp373 + _tmp392 * _tmp424)) + 1 / 10000000000000 * elbow_dot * (_tmp173 * shoulder_lift_dot + _tmp252 * shoulder_pan_dot + _tmp391) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp253 * shoulder_pan_dot + _tmp391) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp248 * wrist_1_dot - 333710537092 * _tmp195 * wrist_3_dot)
    _Vr_1_0 = _tmp279 - _tmp253 * _tmp395 - _tmp397 * _tmp398 - _tmp400 * _tmp401 + 1 / 200000000 * g * (_tmp255 - 886584500 * _tmp6)
    _Vr_2_0 = _tmp175 * _tmp398 - _tmp252 * _tmp395 + 1 / 200000000 * g * _tmp255 + _tmp279 - _tmp400 * _tmp402
    _Vr_3_0 = _tmp175 * _tmp401 - _tmp248 * _tmp395 + _tmp279 + _tmp397 * _tmp402 + 3556947 / 200000000 * g * _tmp424
    _Vr_4_0 = -83427634273 / 2500000000000 * _tmp392 * wrist_3_dot + _tmp393 * (83427634273 * _tmp187 * _tmp257 + 83427634273 * _tmp375 * _tmp404 + 2 * _tmp403 * wrist_3_dot) + 1 / 2500000000000 * shoulder_pan_dot * (_tmp287 * wrist_3_dot - _tmp267 * _tmp371)
    _Vr_5_0 = (83427634273/5000000000000)*_tmp195*_tmp257 - _tmp287*_tmp324*shoulder_pan_dot + (83427634273/5000000000000)*_tmp300*(_tmp275*_tmp404 + wrist_2_dot**2) - 1/2500000000000*_tmp86*(_tmp371*_tmp419 + _tmp403*wrist_2_dot)
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp98*_u[1] + _tmp97*_u[2] + _tmp96*_u[3] + _tmp104*_u[4] + _tmp387*_u[5]
    _Mu_1_0 = _tmp98*_u[0] + _Mr_1_1*_u[1] + _tmp112*_u[2] + _tmp114*_u[3] + _tmp388*_u[4] + _tmp389*_u[5]
    _Mu_2_0 = _tmp97*_u[0] + _tmp112*_u[1] + _Mr_2_2*_u[2] + _Mr_2_3*_u[3] + _tmp388*_u[4] + _tmp389*_u[5]
    _Mu_3_0 = _tmp96*_u[0] + _tmp114*_u[1] + _Mr_3_2*_u[2] + _Mr_3_3*_u[3] + _tmp388*_u[4] + _tmp389*_u[5]
    _Mu_4_0 = _tmp104*_u[0] + _tmp388*_u[1] + _tmp388*_u[2] + _tmp388*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp387*_u[0] + _tmp389*_u[1] + _tmp389*_u[2] + _tmp389*_u[3] + _Mr_5_5*_u[5]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    _out_5_0 = _Mu_5_0 + _Vr_5_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("6d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 6). Operations after CSE: 703.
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
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _potential_energy_constants(_p):
    """The terms of potential_energy that read the parameters alone."""
    g, = _p
    _k0 = 1 / 10000000000 * g
    return (_k0,)


#: (p, _potential_energy_constants(p), p's bytes or None) of the latest parameter vector.
_POTENTIAL_ENERGY_CONSTANTS = [(None, (), None)]


def _potential_energy_single(_q, _p):
    """potential_energy for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, = _c[1]
    _tmp0 = math.sin(shoulder_lift)
    _tmp1 = math.cos(shoulder_lift)
    _tmp2 = math.sin(elbow)
    _tmp4 = math.cos(elbow)
    _tmp8 = 177847350.0*math.sin(wrist_1) - 15987592750.0
    _tmp9 = 177847350.0*math.cos(wrist_1)
    _out_0_0 = _k0 * (_tmp0 * (_tmp2 * _tmp9 + _tmp4 * _tmp8 - 44329225000.0) + _tmp1 * (_tmp2 * _tmp8 - _tmp4 * _tmp9) + 15151591301.0)
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _tmp0 = np.sin(shoulder_lift)
    _tmp1 = np.cos(shoulder_lift)
    _tmp2 = np.sin(elbow)
    _tmp4 = np.cos(elbow)
    _tmp8 = 177847350*np.sin(wrist_1) - 15987592750
    _tmp9 = 177847350*np.cos(wrist_1)
    _out_0_0 = (1/10000000000)*g*(_tmp0*(_tmp2*_tmp9 + _tmp4*_tmp8 - 44329225000) + _tmp1*(_tmp2*_tmp8 - _tmp4*_tmp9) + 15151591301)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 22.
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
    _tmp13 = (1/200000000)*g
    _k0 = 3556947 / 200000000 * g
    return (_tmp13, _k0,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    _c = _GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _GRAVITY_CONSTANTS[0] = (_p[:], _gravity_constants(_p), None)
    _tmp13, _k0, = _c[1]
    _tmp0 = math.cos(shoulder_lift)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.sin(shoulder_lift)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = math.cos(elbow)
    _tmp5 = _tmp0*_tmp4
    _tmp6 = math.sin(wrist_1)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = math.cos(wrist_1)
    _tmp9 = _tmp0*_tmp1*_tmp8
    _tmp10 = _tmp2*_tmp4*_tmp8
    _tmp11 = _tmp5*_tmp6
    _tmp12 = 3556947.0*_tmp10 + 3556947.0*_tmp11 + 319751855.0*_tmp3 - 319751855.0*_tmp5 - 3556947.0*_tmp7 + 3556947.0*_tmp9
    _out_1_0 = _tmp13 * (_tmp12 - 886584500.0 * _tmp0)
    _out_2_0 = _tmp12*_tmp13
    _out_3_0 = _k0 * (_tmp10 + _tmp11 - _tmp7 + _tmp9)
    return [0, _out_1_0, _out_2_0, _out_3_0, 0, 0]


def _gravity_rows(_q, _p):
    """gravity over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _tmp0 = np.cos(shoulder_lift)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.sin(shoulder_lift)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = np.cos(elbow)
    _tmp5 = _tmp0*_tmp4
    _tmp6 = np.sin(wrist_1)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = np.cos(wrist_1)
    _tmp9 = _tmp0*_tmp1*_tmp8
    _tmp10 = _tmp2*_tmp4*_tmp8
    _tmp11 = _tmp5*_tmp6
    _tmp12 = 3556947*_tmp10 + 3556947*_tmp11 + 319751855*_tmp3 - 319751855*_tmp5 - 3556947*_tmp7 + 3556947*_tmp9
    _tmp13 = (1/200000000)*g
    _out_1_0 = _tmp13 * (_tmp12 - 886584500 * _tmp0)
    _out_2_0 = _tmp12*_tmp13
    _out_3_0 = (3556947/200000000)*g*(_tmp10 + _tmp11 - _tmp7 + _tmp9)
    return [0, _out_1_0, _out_2_0, _out_3_0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_GRAVITY_PACK = struct.Struct("6d").pack_into


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 6). Operations after CSE: 36.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_gravity_rows, (_q, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_gravity_rows, (_q[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _GRAVITY_CONSTANTS[0]
        _GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _GRAVITY_PACK(_out, 0, *_res)
    return _out


def _reduced_gravity_constants(_p):
    """The terms of reduced_gravity that read the parameters alone."""
    g, = _p
    _tmp13 = (1/200000000)*g
    _k0 = 3556947 / 200000000 * g
    return (_tmp13, _k0,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    _c = _REDUCED_GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_GRAVITY_CONSTANTS[0] = (_p[:], _reduced_gravity_constants(_p), None)
    _tmp13, _k0, = _c[1]
    _tmp0 = math.cos(shoulder_lift)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.sin(shoulder_lift)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = math.cos(elbow)
    _tmp5 = _tmp0*_tmp4
    _tmp6 = math.sin(wrist_1)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = math.cos(wrist_1)
    _tmp9 = _tmp0*_tmp1*_tmp8
    _tmp10 = _tmp2*_tmp4*_tmp8
    _tmp11 = _tmp5*_tmp6
    _tmp12 = 3556947.0*_tmp10 + 3556947.0*_tmp11 + 319751855.0*_tmp3 - 319751855.0*_tmp5 - 3556947.0*_tmp7 + 3556947.0*_tmp9
    _out_1_0 = _tmp13 * (_tmp12 - 886584500.0 * _tmp0)
    _out_2_0 = _tmp12*_tmp13
    _out_3_0 = _k0 * (_tmp10 + _tmp11 - _tmp7 + _tmp9)
    return [0, _out_1_0, _out_2_0, _out_3_0, 0, 0]


def _reduced_gravity_rows(_q, _p):
    """reduced_gravity over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _tmp0 = np.cos(shoulder_lift)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.sin(shoulder_lift)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = np.cos(elbow)
    _tmp5 = _tmp0*_tmp4
    _tmp6 = np.sin(wrist_1)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = np.cos(wrist_1)
    _tmp9 = _tmp0*_tmp1*_tmp8
    _tmp10 = _tmp2*_tmp4*_tmp8
    _tmp11 = _tmp5*_tmp6
    _tmp12 = 3556947*_tmp10 + 3556947*_tmp11 + 319751855*_tmp3 - 319751855*_tmp5 - 3556947*_tmp7 + 3556947*_tmp9
    _tmp13 = (1/200000000)*g
    _out_1_0 = _tmp13 * (_tmp12 - 886584500 * _tmp0)
    _out_2_0 = _tmp12*_tmp13
    _out_3_0 = (3556947/200000000)*g*(_tmp10 + _tmp11 - _tmp7 + _tmp9)
    return [0, _out_1_0, _out_2_0, _out_3_0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_GRAVITY_PACK = struct.Struct("6d").pack_into


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 6). Operations after CSE: 36.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_gravity_rows, (_q, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_gravity_rows, (_q[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_GRAVITY_CONSTANTS[0]
        _REDUCED_GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _REDUCED_GRAVITY_PACK(_out, 0, *_res)
    return _out


def _posture_links_constants(_p):
    """The terms of posture_links that read the parameters alone."""
    _out_5_0 = 89159/1000000
    _out_8_0 = 89159/1000000
    _out_11_0 = 89159/1000000
    _out_14_0 = 89159/1000000
    return (_out_5_0, _out_8_0, _out_11_0, _out_14_0,)


#: (p, _posture_links_constants(p), p's bytes or None) of the latest parameter vector.
_POSTURE_LINKS_CONSTANTS = [(None, (), None)]


def _posture_links_single(_q, _p):
    """posture_links for one state: arguments lists of floats, a list of floats returned."""
    shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _c = _POSTURE_LINKS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POSTURE_LINKS_CONSTANTS[0] = (_p[:], _posture_links_constants(_p), None)
    _out_5_0, _out_8_0, _out_11_0, _out_14_0, = _c[1]
    _tmp0 = math.sin(shoulder_pan)
    _tmp2 = math.cos(shoulder_pan)
    _tmp4 = math.cos(shoulder_lift)
    _tmp86 = (17/40)*_tmp4
    _tmp6 = (323/20000)*_tmp0 - _tmp2*_tmp86
    _tmp10 = _tmp0*_tmp86 + (323/20000)*_tmp2
    _tmp11 = math.sin(shoulder_lift)
    _tmp13 = (17/40)*_tmp11 - 89159/1000000
    _tmp15 = math.cos(elbow)
    _tmp16 = math.sin(elbow)
    _tmp87 = _tmp11*_tmp16
    _tmp60 = _tmp87 - _tmp15 * _tmp4
    _tmp88 = (1569/4000)*_tmp60
    _tmp21 = -_tmp2*_tmp88 - _tmp6
    _tmp26 = _tmp10 - _tmp0 * _tmp88
    _tmp89 = _tmp11*_tmp15
    _tmp90 = _tmp16*_tmp4
    _tmp91 = (1569/4000)*_tmp90
    _tmp31 = _tmp13 + (1569/4000)*_tmp89 + _tmp91
    _tmp77 = 1700.0*_tmp4 - 1569.0*_tmp60
    _tmp92 = (2183/20000)*_tmp0
    _tmp93 = (1/4000)*_tmp77
    _tmp34 = _tmp92 - _tmp2 * _tmp93
    _tmp36 = _tmp0*_tmp93 + (2183/20000)*_tmp2
    _tmp39 = math.sin(wrist_1)
    _tmp66 = _tmp89 + _tmp90
    _tmp42 = math.cos(wrist_1)
    _tmp69 = 1569.0*_tmp15 + 1700.0
    _tmp94 = _tmp39*_tmp60
    _tmp104 = _tmp42*_tmp66
    _tmp79 = 1893.0*_tmp104 - 1893.0*_tmp94
    _tmp44 = (1/20000)*_tmp2*(5.0*_tmp4*_tmp69 - _tmp79 - 7845.0*_tmp87) - _tmp92
    _tmp80 = _tmp94 - _tmp104
    _tmp47 = (1893/20000)*_tmp0*_tmp80 + _tmp36
    _tmp95 = _tmp39*_tmp66
    _tmp96 = _tmp42*_tmp60
    _tmp97 = (1893/20000)*_tmp95 + (1893/20000)*_tmp96
    _tmp50 = -1/4000*_tmp11*_tmp69 - _tmp91 + _tmp97 + 89159/1000000
    _tmp84 = math.sin(wrist_2)
    _tmp85 = _tmp84*(_tmp95 + _tmp96)
    _tmp98 = math.cos(wrist_2)
    _tmp99 = (823/10000)*_tmp0
    _tmp53 = (1/20000)*_tmp2*(-_tmp79 - 1646.0*_tmp85) - _tmp34 - _tmp98*_tmp99
    _tmp54 = (823/10000)*_tmp2*_tmp98 + _tmp47 - _tmp85*_tmp99
    _tmp55 = 823 / 10000 * _tmp80 * _tmp84 - _tmp31 + _tmp97
    _tmp101 = -2717/20000*_tmp0
    _tmp102 = (2717/20000)*_tmp2
    _out_15_0 = -_tmp6
    _out_17_0 = -_tmp13
    _out_18_0 = -_tmp6
    _out_20_0 = -_tmp13
    _out_23_0 = -_tmp31
    _out_26_0 = -_tmp31
    _out_27_0 = -_tmp34
    _out_29_0 = -_tmp31
    _out_30_0 = -_tmp34
    _out_32_0 = -_tmp31
    return [0, 0, 0, 0, 0, _out_5_0, 0, 0, _out_8_0, _tmp101, _tmp102, _out_11_0, _tmp101, _tmp102, _out_14_0, _out_15_0, _tmp10, _out_17_0, _out_18_0, _tmp10, _out_20_0, _tmp21, _tmp26, _out_23_0, _tmp21, _tmp26, _out_26_0, _out_27_0, _tmp36, _out_29_0, _out_30_0, _tmp36, _out_32_0, _tmp44, _tmp47, _tmp50, _tmp44, _tmp47, _tmp50, _tmp53, _tmp54, _tmp55, 0, 0, 0, 0, 0, 0, _tmp44, _tmp47, _tmp50, _tmp53, _tmp54, _tmp55, 0, 0, 0, 0, 0, 0]


def _posture_links_rows(_q, _p):
    """posture_links over states: each argument a list of one array (or scalar) per entry."""
    shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _tmp0 = np.sin(shoulder_pan)
    _tmp2 = np.cos(shoulder_pan)
    _tmp4 = np.cos(shoulder_lift)
    _tmp86 = (17/40)*_tmp4
    _tmp6 = (323/20000)*_tmp0 - _tmp2*_tmp86
    _tmp10 = _tmp0*_tmp86 + (323/20000)*_tmp2
    _tmp11 = np.sin(shoulder_lift)
    _tmp13 = (17/40)*_tmp11 - 89159/1000000
    _tmp15 = np.cos(elbow)
    _tmp16 = np.sin(elbow)
    _tmp87 = _tmp11*_tmp16
    _tmp60 = _tmp87 - _tmp15 * _tmp4
    _tmp88 = (1569/4000)*_tmp60
    _tmp21 = -_tmp2*_tmp88 - _tmp6
    _tmp26 = _tmp10 - _tmp0 * _tmp88
    _tmp89 = _tmp11*_tmp15
    _tmp90 = _tmp16*_tmp4
    _tmp91 = (1569/4000)*_tmp90
    _tmp31 = _tmp13 + (1569/4000)*_tmp89 + _tmp91
    _tmp77 = 1700*_tmp4 - 1569*_tmp60
    _tmp92 = (2183/20000)*_tmp0
    _tmp93 = (1/4000)*_tmp77
    _tmp34 = _tmp92 - _tmp2 * _tmp93
    _tmp36 = _tmp0*_tmp93 + (2183/20000)*_tmp2
    _tmp39 = np.sin(wrist_1)
    _tmp66 = _tmp89 + _tmp90
    _tmp42 = np.cos(wrist_1)
    _tmp69 = 1569*_tmp15 + 1700
    _tmp94 = _tmp39*_tmp60
    _tmp104 = _tmp42*_tmp66
    _tmp79 = 1893*_tmp104 - 1893*_tmp94
    _tmp44 = (1/20000)*_tmp2*(5*_tmp4*_tmp69 - _tmp79 - 7845*_tmp87) - _tmp92
    _tmp80 = _tmp94 - _tmp104
    _tmp47 = (1893/20000)*_tmp0*_tmp80 + _tmp36
    _tmp95 = _tmp39*_tmp66
    _tmp96 = _tmp42*_tmp60
    _tmp97 = (1893/20000)*_tmp95 + (1893/20000)*_tmp96
    _tmp50 = -1/4000*_tmp11*_tmp69 - _tmp91 + _tmp97 + 89159/1000000
    _tmp84 = np.sin(wrist_2)
    _tmp85 = _tmp84*(_tmp95 + _tmp96)
    _tmp98 = np.cos(wrist_2)
    _tmp99 = (823/10000)*_tmp0
    _tmp53 = (1/20000)*_tmp2*(-_tmp79 - 1646*_tmp85) - _tmp34 - _tmp98*_tmp99
    _tmp54 = (823/10000)*_tmp2*_tmp98 + _tmp47 - _tmp85*_tmp99
    _tmp55 = 823 / 10000 * _tmp80 * _tmp84 - _tmp31 + _tmp97
    _tmp101 = -2717/20000*_tmp0
    _tmp102 = (2717/20000)*_tmp2
    _out_5_0 = 89159/1000000
    _out_8_0 = 89159/1000000
    _out_11_0 = 89159/1000000
    _out_14_0 = 89159/1000000
    _out_15_0 = -_tmp6
    _out_17_0 = -_tmp13
    _out_18_0 = -_tmp6
    _out_20_0 = -_tmp13
    _out_23_0 = -_tmp31
    _out_26_0 = -_tmp31
    _out_27_0 = -_tmp34
    _out_29_0 = -_tmp31
    _out_30_0 = -_tmp34
    _out_32_0 = -_tmp31
    return [0, 0, 0, 0, 0, _out_5_0, 0, 0, _out_8_0, _tmp101, _tmp102, _out_11_0, _tmp101, _tmp102, _out_14_0, _out_15_0, _tmp10, _out_17_0, _out_18_0, _tmp10, _out_20_0, _tmp21, _tmp26, _out_23_0, _tmp21, _tmp26, _out_26_0, _out_27_0, _tmp36, _out_29_0, _out_30_0, _tmp36, _out_32_0, _tmp44, _tmp47, _tmp50, _tmp44, _tmp47, _tmp50, _tmp53, _tmp54, _tmp55, 0, 0, 0, 0, 0, 0, _tmp44, _tmp47, _tmp50, _tmp53, _tmp54, _tmp55, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_POSTURE_LINKS_PACK = struct.Struct("60d").pack_into


def posture_links(q, p):
    r"""Posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks).

    Returns shape (..., 60). Operations after CSE: 130.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_posture_links_rows, (_q, _p,), (60,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _POSTURE_LINKS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _posture_links_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_posture_links_rows, (_q[None, :], _p[None, :], ), (60,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _POSTURE_LINKS_CONSTANTS[0]
        _POSTURE_LINKS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((60,))
    _POSTURE_LINKS_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, _x6, _x7, _x8, _x9, _x10, _x11, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, _a6, _a7, _a8, _a9, _a10, _a11, = _forward_dynamics_single(_x[:6], _x[6:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, _b6, _b7, _b8, _b9, _b10, _b11, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, _x4 + _h2 * _a4, _x5 + _h2 * _a5, ], [_x6 + _h2 * _a6, _x7 + _h2 * _a7, _x8 + _h2 * _a8, _x9 + _h2 * _a9, _x10 + _h2 * _a10, _x11 + _h2 * _a11, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, _c6, _c7, _c8, _c9, _c10, _c11, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, _x4 + _h2 * _b4, _x5 + _h2 * _b5, ], [_x6 + _h2 * _b6, _x7 + _h2 * _b7, _x8 + _h2 * _b8, _x9 + _h2 * _b9, _x10 + _h2 * _b10, _x11 + _h2 * _b11, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, _d6, _d7, _d8, _d9, _d10, _d11, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, _x4 + _h * _c4, _x5 + _h * _c5, ], [_x6 + _h * _c6, _x7 + _h * _c7, _x8 + _h * _c8, _x9 + _h * _c9, _x10 + _h * _c10, _x11 + _h * _c11, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), _x6 + _h6 * (_a6 + 2.0 * _b6 + 2.0 * _c6 + _d6), _x7 + _h6 * (_a7 + 2.0 * _b7 + 2.0 * _c7 + _d7), _x8 + _h6 * (_a8 + 2.0 * _b8 + 2.0 * _c8 + _d8), _x9 + _h6 * (_a9 + 2.0 * _b9 + 2.0 * _c9 + _d9), _x10 + _h6 * (_a10 + 2.0 * _b10 + 2.0 * _c10 + _d10), _x11 + _h6 * (_a11 + 2.0 * _b11 + 2.0 * _c11 + _d11), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 12), as the C
    backend's: ``tau`` is (6,) (held over the whole horizon) or (nsteps, 6) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 12))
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
