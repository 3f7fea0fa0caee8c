# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:28c007d147ae4caf9d128be7165a1de508e4c4c60377971b66fd5be2e2b40236
# content:  sha256:f8aaea876a6ae9c50550a4dfc655649b8254cd194fb515251b0372e8977d9d1a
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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 324},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 765},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "input matrix E(q)", "ops": 0},
    "null_space": {"args": ["q", "p"], "shape": [6, 6], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 0},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "reduced mass matrix S^T M S", "ops": 324},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 765},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 325},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [12], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 759},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [6], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 1066},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 24},
    "gravity": {"args": ["q", "p"], "shape": [6], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 36},
    "reduced_gravity": {"args": ["q", "p"], "shape": [6], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 36},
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
    _tmp3 = (5580849843/400000000000)*_tmp2
    _tmp4 = math.cos(wrist_1)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.cos(shoulder_lift)
    _tmp7 = (_tmp6*_tmp6)
    _tmp8 = (859244655081/2000000000000)*_tmp5
    _tmp9 = math.cos(wrist_2)
    _tmp10 = (_tmp9*_tmp9)
    _tmp11 = (83427634273/5000000000000)*_tmp10
    _tmp12 = _tmp1*_tmp11
    _tmp13 = _tmp11*_tmp7
    _tmp14 = _tmp11*_tmp5
    _tmp15 = math.cos(wrist_3)
    _tmp16 = (_tmp15*_tmp15)
    _tmp17 = (83427634273/5000000000000)*_tmp16
    _tmp18 = _tmp1*_tmp7
    _tmp19 = (83427634273/2500000000000)*_tmp16
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp19*_tmp5
    _tmp22 = _tmp1*_tmp21
    _tmp23 = _tmp21*_tmp7
    _tmp24 = (5580849843/200000000000)*_tmp2
    _tmp25 = math.sin(shoulder_lift)
    _tmp26 = math.sin(elbow)
    _tmp27 = _tmp26*_tmp6
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp0*_tmp2
    _tmp30 = (60468099/4000000000)*_tmp29
    _tmp31 = _tmp26*_tmp4
    _tmp32 = (60468099/4000000000)*_tmp31
    _tmp33 = _tmp0*_tmp31
    _tmp34 = _tmp4*_tmp6
    _tmp35 = _tmp25*_tmp34
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp35
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp46 = _tmp2*_tmp35
    _tmp47 = _tmp2*_tmp43
    _tmp48 = _tmp45*_tmp7
    _tmp49 = _tmp40*_tmp5
    _tmp50 = _tmp15*math.sin(wrist_3)
    _tmp51 = _tmp50*_tmp9
    _tmp52 = (83427634273/2500000000000)*_tmp51
    _tmp53 = _tmp0*_tmp26
    _tmp54 = _tmp25*_tmp6
    _tmp55 = _tmp2*_tmp4
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp46
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp47*_tmp59
    _tmp61 = _tmp48*_tmp59
    _tmp62 = _tmp49*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = (83427634273/1250000000000)*_tmp51
    _tmp65 = _tmp1*_tmp64
    _tmp66 = _tmp64*_tmp7
    _tmp67 = _tmp5*_tmp64
    _tmp68 = (83427634273/625000000000)*_tmp51
    _tmp69 = _tmp5*_tmp68
    _tmp70 = _tmp11*_tmp16
    _tmp102 = _tmp11 - _tmp70
    _tmp72 = _tmp25*_tmp26
    _tmp73 = _tmp4*_tmp72
    _tmp74 = (7764815301/4000000000000)*_tmp2
    _tmp75 = _tmp0*_tmp34
    _tmp76 = _tmp2*_tmp72
    _tmp77 = math.sin(wrist_2)
    _tmp78 = (83427634273/5000000000000)*_tmp77
    _tmp79 = _tmp78*_tmp9
    _tmp80 = _tmp27*_tmp4
    _tmp81 = _tmp29*_tmp6
    _tmp82 = _tmp50*_tmp78
    _tmp83 = _tmp2*_tmp82
    _tmp84 = _tmp17*_tmp77*_tmp9
    _tmp103 = _tmp82 - 7764815301/4000000000000
    _tmp104 = -_tmp74 + _tmp83
    _tmp105 = _tmp44 + _tmp80 + _tmp81
    _tmp106 = _tmp105 - _tmp76
    _tmp85 = _tmp103*_tmp73 - _tmp103*_tmp75 + _tmp104*_tmp27 + _tmp104*_tmp39 + _tmp106*_tmp79 - _tmp106*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp107 = _tmp88 + _tmp89
    _tmp91 = _tmp106*_tmp90 + _tmp107*_tmp27 + _tmp107*_tmp39 + _tmp17*(_tmp73 - _tmp75) + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75
    _tmp92 = (85682365727/5000000000000)*_tmp77*(-_tmp105 + _tmp2*_tmp25*_tmp26)
    _tmp93 = _tmp102 + _tmp17
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp108 = _tmp24 - 753491575809/1000000000000
    _tmp109 = _tmp17 + _tmp3 + _tmp37 - _tmp8
    _out_0_0 = _tmp1*(_tmp109 - _tmp54*_tmp69 - 753491575809/2000000000000) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) + _tmp102 + _tmp108*_tmp40 - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) + _tmp18*(-_tmp108 + _tmp36 - _tmp55*_tmp68) + _tmp2*(_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp28) - _tmp20 - _tmp22 - _tmp23 - 1087156307/800000000*_tmp28 - _tmp3 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*(_tmp40 + _tmp45 + _tmp46) + (859244655081/1000000000000)*_tmp38 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 - 859244655081/1000000000000*_tmp47 - 859244655081/1000000000000*_tmp48 - 859244655081/1000000000000*_tmp49 + _tmp5*(_tmp17 + 859244655081/4000000000000) - _tmp52*(_tmp53 + _tmp54 + _tmp55) + _tmp53*(_tmp66 + _tmp67) + _tmp54*(_tmp65 + _tmp67) + _tmp55*(_tmp65 + _tmp66) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp47 + _tmp48 + _tmp49) + _tmp7*((1087156307/800000000)*_tmp0 + _tmp109 - _tmp30 - _tmp32 - 5580849843/200000000000*_tmp33 - _tmp53*_tmp69 + 2756547501011/2000000000000) + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = -_tmp102 - _tmp17 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp82, _tmp100, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp2 = np.sin(wrist_1)
    _tmp3 = (5580849843/400000000000)*_tmp2
    _tmp4 = np.cos(wrist_1)
    _tmp5 = _tmp4**2
    _tmp6 = np.cos(shoulder_lift)
    _tmp7 = _tmp6**2
    _tmp8 = (859244655081/2000000000000)*_tmp5
    _tmp9 = np.cos(wrist_2)
    _tmp10 = _tmp9**2
    _tmp11 = (83427634273/5000000000000)*_tmp10
    _tmp12 = _tmp1*_tmp11
    _tmp13 = _tmp11*_tmp7
    _tmp14 = _tmp11*_tmp5
    _tmp15 = np.cos(wrist_3)
    _tmp16 = _tmp15**2
    _tmp17 = (83427634273/5000000000000)*_tmp16
    _tmp18 = _tmp1*_tmp7
    _tmp19 = (83427634273/2500000000000)*_tmp16
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp19*_tmp5
    _tmp22 = _tmp1*_tmp21
    _tmp23 = _tmp21*_tmp7
    _tmp24 = (5580849843/200000000000)*_tmp2
    _tmp25 = np.sin(shoulder_lift)
    _tmp26 = np.sin(elbow)
    _tmp27 = _tmp26*_tmp6
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp0*_tmp2
    _tmp30 = (60468099/4000000000)*_tmp29
    _tmp31 = _tmp26*_tmp4
    _tmp32 = (60468099/4000000000)*_tmp31
    _tmp33 = _tmp0*_tmp31
    _tmp34 = _tmp4*_tmp6
    _tmp35 = _tmp25*_tmp34
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp35
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp46 = _tmp2*_tmp35
    _tmp47 = _tmp2*_tmp43
    _tmp48 = _tmp45*_tmp7
    _tmp49 = _tmp40*_tmp5
    _tmp50 = _tmp15*np.sin(wrist_3)
    _tmp51 = _tmp50*_tmp9
    _tmp52 = (83427634273/2500000000000)*_tmp51
    _tmp53 = _tmp0*_tmp26
    _tmp54 = _tmp25*_tmp6
    _tmp55 = _tmp2*_tmp4
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp46
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp47*_tmp59
    _tmp61 = _tmp48*_tmp59
    _tmp62 = _tmp49*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = (83427634273/1250000000000)*_tmp51
    _tmp65 = _tmp1*_tmp64
    _tmp66 = _tmp64*_tmp7
    _tmp67 = _tmp5*_tmp64
    _tmp68 = (83427634273/625000000000)*_tmp51
    _tmp69 = _tmp5*_tmp68
    _tmp70 = _tmp11*_tmp16
    _tmp102 = _tmp11 - _tmp70
    _tmp72 = _tmp25*_tmp26
    _tmp73 = _tmp4*_tmp72
    _tmp74 = (7764815301/4000000000000)*_tmp2
    _tmp75 = _tmp0*_tmp34
    _tmp76 = _tmp2*_tmp72
    _tmp77 = np.sin(wrist_2)
    _tmp78 = (83427634273/5000000000000)*_tmp77
    _tmp79 = _tmp78*_tmp9
    _tmp80 = _tmp27*_tmp4
    _tmp81 = _tmp29*_tmp6
    _tmp82 = _tmp50*_tmp78
    _tmp83 = _tmp2*_tmp82
    _tmp84 = _tmp17*_tmp77*_tmp9
    _tmp103 = _tmp82 - 7764815301/4000000000000
    _tmp104 = -_tmp74 + _tmp83
    _tmp105 = _tmp44 + _tmp80 + _tmp81
    _tmp106 = _tmp105 - _tmp76
    _tmp85 = _tmp103*_tmp73 - _tmp103*_tmp75 + _tmp104*_tmp27 + _tmp104*_tmp39 + _tmp106*_tmp79 - _tmp106*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp107 = _tmp88 + _tmp89
    _tmp91 = _tmp106*_tmp90 + _tmp107*_tmp27 + _tmp107*_tmp39 + _tmp17*(_tmp73 - _tmp75) + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75
    _tmp92 = (85682365727/5000000000000)*_tmp77*(-_tmp105 + _tmp2*_tmp25*_tmp26)
    _tmp93 = _tmp102 + _tmp17
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp108 = _tmp24 - 753491575809/1000000000000
    _tmp109 = _tmp17 + _tmp3 + _tmp37 - _tmp8
    _out_0_0 = _tmp1*(_tmp109 - _tmp54*_tmp69 - 753491575809/2000000000000) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) + _tmp102 + _tmp108*_tmp40 - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) + _tmp18*(-_tmp108 + _tmp36 - _tmp55*_tmp68) + _tmp2*(_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp28) - _tmp20 - _tmp22 - _tmp23 - 1087156307/800000000*_tmp28 - _tmp3 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*(_tmp40 + _tmp45 + _tmp46) + (859244655081/1000000000000)*_tmp38 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 - 859244655081/1000000000000*_tmp47 - 859244655081/1000000000000*_tmp48 - 859244655081/1000000000000*_tmp49 + _tmp5*(_tmp17 + 859244655081/4000000000000) - _tmp52*(_tmp53 + _tmp54 + _tmp55) + _tmp53*(_tmp66 + _tmp67) + _tmp54*(_tmp65 + _tmp67) + _tmp55*(_tmp65 + _tmp66) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp47 + _tmp48 + _tmp49) + _tmp7*((1087156307/800000000)*_tmp0 + _tmp109 - _tmp30 - _tmp32 - 5580849843/200000000000*_tmp33 - _tmp53*_tmp69 + 2756547501011/2000000000000) + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = -_tmp102 - _tmp17 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp82, _tmp100, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("36d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6). Operations after CSE: 324.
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
    _tmp226 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp226
    _tmp6 = math.sin(shoulder_lift)
    _tmp7 = math.cos(elbow)
    _tmp227 = _tmp3*_tmp7
    _tmp9 = _tmp227*_tmp6
    _tmp10 = math.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = math.cos(wrist_3)
    _tmp14 = math.sin(wrist_3)
    _tmp228 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*(wrist_2_dot*wrist_2_dot)
    _tmp17 = _tmp16*_tmp228
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727.0*_tmp3
    _tmp229 = _tmp10*_tmp7
    _tmp20 = _tmp229*_tmp6
    _tmp230 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp230
    _tmp23 = _tmp1*_tmp6
    _tmp24 = (_tmp13*_tmp13)
    _tmp25 = 83427634273.0*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = math.cos(wrist_2)
    _tmp29 = _tmp228*_tmp28
    _tmp30 = 83427634273.0*_tmp29
    _tmp231 = _tmp20 + _tmp22
    _tmp232 = _tmp11 - _tmp23
    _tmp234 = _tmp12 + _tmp5 + _tmp9
    _tmp235 = _tmp234 - _tmp27
    _tmp31 = _tmp231*_tmp25 - _tmp232*_tmp26 + _tmp235*_tmp30
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp19*_tmp232 + 1127365727.0*_tmp20 + 1127365727.0*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp236 = 84555000000.0*_tmp28
    _tmp36 = 83427634273.0*_tmp228
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp237 = _tmp24*_tmp28
    _tmp43 = 83427634273.0*_tmp237
    _tmp44 = _tmp27*_tmp43
    _tmp45 = _tmp43*_tmp5
    _tmp46 = _tmp43*_tmp9
    _tmp47 = _tmp12*_tmp43
    _tmp48 = (1/2500000000000)*wrist_2_dot
    _tmp49 = _tmp48*wrist_3_dot
    _tmp50 = _tmp25*_tmp27
    _tmp51 = _tmp12*_tmp25
    _tmp52 = _tmp25*_tmp9
    _tmp53 = _tmp25*_tmp5
    _tmp54 = (_tmp28*_tmp28)
    _tmp55 = 83427634273.0*_tmp54
    _tmp238 = -_tmp50 + _tmp51 + _tmp52 + _tmp53
    _tmp56 = _tmp235*_tmp55 - _tmp238*_tmp54
    _tmp57 = _tmp48*(549677365727.0*_tmp12 + _tmp238 - 549677365727.0*_tmp27 + 549677365727.0*_tmp5 + _tmp56 + 549677365727.0*_tmp9)
    _tmp58 = (1/10000000000000)*elbow_dot
    _tmp59 = 38824076505.0*_tmp5
    _tmp60 = 38824076505.0*_tmp9
    _tmp61 = 38824076505.0*_tmp12
    _tmp62 = _tmp0*_tmp28
    _tmp63 = 333710537092.0*_tmp62
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp23*_tmp64
    _tmp66 = _tmp22*_tmp63
    _tmp67 = _tmp20*_tmp63
    _tmp68 = 333710537092.0*_tmp0
    _tmp69 = _tmp228*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp237*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp239 = 333710537092.0*_tmp3
    _tmp240 = 333710537092.0*_tmp10
    _tmp241 = _tmp230*_tmp6
    _tmp242 = _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp74 = -_tmp0*(_tmp2*(_tmp1*(_tmp228*_tmp239 + _tmp237*_tmp240) + _tmp7*(_tmp228*_tmp240 + _tmp239*_tmp28)) + _tmp6*(333710537092.0*_tmp227*_tmp228 + _tmp237*(_tmp1*_tmp239 + 333710537092.0*_tmp229))) - 38824076505.0*_tmp241 + _tmp242
    _tmp76 = -_tmp74*wrist_1_dot
    _tmp77 = (1/10000000000000)*shoulder_lift_dot
    _tmp78 = (wrist_1_dot*wrist_1_dot)
    _tmp79 = 1542852382325.0*_tmp23
    _tmp80 = 1542852382325.0*_tmp2*_tmp7 - _tmp74 - _tmp79
    _tmp81 = (elbow_dot*elbow_dot)
    _tmp82 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp83 = _tmp23*_tmp3
    _tmp84 = (_tmp7*_tmp7)
    _tmp85 = (_tmp2*_tmp2)
    _tmp86 = (_tmp3*_tmp3)
    _tmp87 = _tmp28*_tmp84
    _tmp88 = _tmp24*_tmp87
    _tmp89 = _tmp28*_tmp85
    _tmp90 = _tmp24*_tmp89
    _tmp91 = _tmp28*_tmp86
    _tmp92 = 2.0*_tmp87
    _tmp93 = 2.0*_tmp89
    _tmp243 = _tmp1*_tmp7
    _tmp95 = _tmp228*_tmp85
    _tmp96 = 2.0*_tmp95
    _tmp97 = _tmp228*_tmp86
    _tmp98 = 2.0*_tmp97
    _tmp244 = _tmp2*_tmp6
    _tmp100 = _tmp228*_tmp84
    _tmp101 = 2.0*_tmp100
    _tmp245 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4.0*_tmp103
    _tmp105 = 2.0*_tmp237
    _tmp106 = 4.0*_tmp245
    _tmp107 = _tmp105*_tmp243
    _tmp108 = _tmp105*_tmp244
    _tmp109 = _tmp228*_tmp245
    _tmp110 = _tmp85*_tmp88
    _tmp246 = 4.0*_tmp86
    _tmp247 = _tmp92 + _tmp93
    _tmp248 = _tmp107 + _tmp108
    _tmp249 = _tmp246*_tmp85 + 1.0
    _tmp250 = _tmp84*_tmp85
    _tmp251 = _tmp243*_tmp249 + _tmp244*(_tmp246*_tmp84 + 1.0) + _tmp245*(4.0*_tmp250 + 1.0)
    _tmp252 = _tmp10*_tmp226*_tmp6
    _tmp253 = 2.0*_tmp85
    _tmp254 = 4.0*_tmp85
    _tmp255 = _tmp243*(_tmp244*_tmp246 + _tmp245*_tmp254) + _tmp253*_tmp86 + _tmp84*(4.0*_tmp252 + _tmp253 + 2.0*_tmp86)
    _tmp256 = _tmp255 + 1.0
    _tmp112 = _tmp103*_tmp105 + _tmp104*(_tmp109 + _tmp91) + _tmp110*_tmp246 - _tmp228*_tmp251 + _tmp24*_tmp91 + _tmp243*(_tmp106*_tmp89 + _tmp96 + _tmp98) + _tmp244*(_tmp101 + _tmp106*_tmp87 + _tmp98) + _tmp245*(_tmp101 + _tmp248 + _tmp96) + _tmp247*_tmp86 + _tmp28*(-_tmp24*_tmp256 - _tmp243*(2.0*_tmp244 + 2.0*_tmp245) - _tmp249*_tmp84 - 2.0*_tmp252 - _tmp85 - _tmp86 + 1.0) + _tmp85*_tmp92 + _tmp88 + _tmp90
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2.0*_tmp91
    _tmp116 = _tmp228*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp228*_tmp243
    _tmp119 = 2.0*_tmp245
    _tmp120 = _tmp228*_tmp244
    _tmp121 = 2.0*_tmp116
    _tmp122 = _tmp121*_tmp245
    _tmp123 = 8.0*_tmp86
    _tmp257 = _tmp84 + _tmp85
    _tmp258 = 4.0*_tmp84
    _tmp259 = _tmp115 + _tmp122
    _tmp260 = _tmp95 + _tmp97
    _tmp125 = _tmp100*(_tmp246*_tmp85 + 1.0) + _tmp103*(_tmp121 + 2.0*_tmp228) + _tmp116*_tmp257 + _tmp117*(4.0*_tmp250 + 1.0) + _tmp119*(_tmp118 + _tmp120) - _tmp228*(_tmp255 + _tmp256*_tmp54) + _tmp243*(_tmp123*_tmp90 + _tmp259 + _tmp93) + _tmp244*(_tmp123*_tmp88 + _tmp259 + _tmp92) + _tmp245*(_tmp105 + 8.0*_tmp110 + _tmp247) + _tmp248 + _tmp260 + _tmp28*(_tmp104*_tmp245 - _tmp24*(_tmp243*(_tmp246 + 8.0*_tmp252 + _tmp254) + _tmp244*(_tmp246 + _tmp258) + _tmp245*(_tmp254 + _tmp258)) - _tmp251)
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075.0*_tmp3
    _tmp128 = 279042492150.0*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075.0*_tmp10
    _tmp131 = _tmp244*_tmp84
    _tmp132 = _tmp243*_tmp85
    _tmp133 = 279042492150.0*_tmp10
    _tmp134 = 151170247500.0*_tmp227
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp226*_tmp23
    _tmp139 = 333710537092.0*_tmp24
    _tmp140 = _tmp139*_tmp243
    _tmp141 = _tmp139*_tmp244
    _tmp142 = _tmp139*_tmp245
    _tmp143 = 333710537092.0*_tmp54
    _tmp144 = 8592446550810.0*_tmp245
    _tmp145 = 8592446550810.0*_tmp86
    _tmp146 = _tmp245*_tmp250
    _tmp147 = 17184893101620.0*_tmp86
    _tmp148 = 667421074184.0*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp148*_tmp245
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184.0*_tmp228
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp243
    _tmp157 = _tmp155*_tmp244
    _tmp158 = 667421074184.0*_tmp24
    _tmp159 = _tmp158*_tmp245
    _tmp160 = _tmp158*_tmp86
    _tmp161 = 1334842148368.0*_tmp24
    _tmp162 = _tmp146*_tmp161
    _tmp163 = _tmp161*_tmp86
    _tmp164 = _tmp131*_tmp163
    _tmp165 = _tmp132*_tmp163
    _tmp166 = 1334842148368.0*_tmp54
    _tmp167 = 1334842148368.0*_tmp87
    _tmp168 = _tmp166*_tmp86
    _tmp169 = 2669684296736.0*_tmp87
    _tmp170 = _tmp103*_tmp245
    _tmp171 = 1334842148368.0*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp261 = _tmp166 - 17184893101620.0
    _tmp262 = -_tmp147 + _tmp158 + _tmp168
    _tmp263 = _tmp143 + _tmp145 + _tmp160 - _tmp171*_tmp28
    _tmp173 = _tmp103*(2669684296736.0*_tmp228*_tmp91 - 1334842148368.0*_tmp29) - _tmp127 + _tmp131*_tmp262 + _tmp132*_tmp262 - _tmp140 - _tmp141 - _tmp142 + _tmp144*_tmp257 + _tmp146*_tmp261 - _tmp149 - _tmp151 - _tmp152*(_tmp87 + _tmp89 + _tmp91) - _tmp153 - _tmp154 - _tmp156 - _tmp157 + _tmp159*_tmp257 - _tmp162 - _tmp164 - _tmp165 + _tmp167*_tmp260 - _tmp169*_tmp86*_tmp95 - _tmp170*_tmp261 + _tmp172 + _tmp24*(_tmp149 + _tmp151 + _tmp153 + _tmp154 + _tmp156 + _tmp157) + _tmp243*_tmp263 + _tmp244*_tmp263 + _tmp245*(2669684296736.0*_tmp118*_tmp89 + _tmp120*_tmp169 + _tmp143 - 4296223275405.0) + 333710537092.0*_tmp29 + _tmp54*(-_tmp140 - _tmp141 - _tmp142 - _tmp162 - _tmp164 - _tmp165 + _tmp172) + 1334842148368.0*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500.0*_tmp136 + 151170247500.0*_tmp137 + 151170247500.0*_tmp138 + _tmp173
    _tmp264 = _tmp133 + 8592446550810.0
    _tmp265 = _tmp243 + _tmp244
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp257 - _tmp129*_tmp85 - _tmp130*_tmp265 + _tmp131*_tmp264 + _tmp132*_tmp264 + _tmp174 - 4296223275405.0*_tmp243 - 4296223275405.0*_tmp244
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500.0*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300.0*_tmp3
    _tmp180 = 558084984300.0*_tmp10
    _tmp266 = _tmp180 - 15069831516180.0
    _tmp181 = _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp266 + _tmp132*_tmp266 - _tmp133*_tmp265 + _tmp179*(_tmp103 - _tmp250) + 7534915758090.0*_tmp243
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500.0*_tmp178 + _tmp181 + 7534915758090.0*_tmp244
    _tmp183 = _tmp134 - 27178907675000.0*_tmp135 + 302340495000.0*_tmp136 + 302340495000.0*_tmp137 + 302340495000.0*_tmp138 + _tmp173 + _tmp177 - 27178907675000.0*_tmp178 + _tmp181 - 302340495000.0*_tmp227*_tmp85 - 151170247500.0*_tmp230 - 27565475010110.0*_tmp244
    _tmp184 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = _tmp1*(319751855.0 - 3556947.0*_tmp10) + 3556947.0*_tmp227
    _tmp188 = 1700.0*_tmp227 - 1700.0*_tmp230 + 1569.0*_tmp3
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = -3556947/400000000000*_tmp188
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp267 = _tmp231 + _tmp83
    _tmp194 = -633105000000.0*_tmp12 + 633105000000.0*_tmp27 + _tmp30*(_tmp267 - _tmp71) - 633105000000.0*_tmp5 + _tmp56 - 633105000000.0*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000.0*_tmp3
    _tmp197 = _tmp196*_tmp232 - 84555000000.0*_tmp20 - 84555000000.0*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1.0
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1.0
    _tmp202 = _tmp228*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp268 = shoulder_lift_dot + wrist_1_dot
    _tmp269 = _tmp268 + elbow_dot
    _tmp205 = _tmp0*(_tmp197*_tmp198 + _tmp49*(_tmp25 - 84555000000.0)) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*_tmp269 + _tmp204*_tmp268
    _tmp206 = (5580849843/800000000000)*_tmp3
    _tmp207 = (5580849843/400000000000)*_tmp3
    _tmp208 = _tmp25 + 1127365727.0
    _tmp209 = _tmp208*_tmp32
    _tmp210 = _tmp0*_tmp209
    _tmp211 = _tmp199*_tmp62
    _tmp212 = (83427634273/2500000000000)*_tmp211
    _tmp213 = (83427634273/5000000000000)*_tmp81
    _tmp214 = (83427634273/5000000000000)*_tmp211
    _tmp215 = 1127365727.0*_tmp28
    _tmp270 = -_tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp216 = _tmp215*_tmp235 + _tmp270
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp201*_tmp228
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _tmp271 = _tmp191 + _tmp193
    _tmp272 = _tmp78 + _tmp82
    _tmp273 = _tmp190 + _tmp271
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp234) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp268*_tmp34 + _tmp269*_tmp57 + _tmp49*(-_tmp234*_tmp236 + _tmp236*_tmp241 + _tmp270) + _tmp58*(_tmp182*shoulder_pan_dot + _tmp76 + _tmp80*shoulder_lift_dot) - 1/20000000000000*_tmp74*_tmp78 + _tmp77*(_tmp183*shoulder_pan_dot + _tmp76) + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*(_tmp64 + 1542852382325.0) + 8169984177500.0*_tmp2 + _tmp234*_tmp69 - _tmp242 + _tmp267*_tmp72 + 38824076505.0*_tmp27 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 - _tmp186*((17/4000000000)*_tmp190 + (17/8000000000)*_tmp81) - 3556947/800000000000*_tmp188*_tmp78 + _tmp192*_tmp271 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 + _tmp205 - _tmp206*_tmp78 - _tmp207*_tmp271
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp198*_tmp216 + _tmp210*_tmp268 + _tmp211*_tmp213 + _tmp212*_tmp273 + _tmp214*_tmp272 + _tmp218*(elbow_dot + shoulder_lift_dot)
    _out_5_0 = _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*_tmp268 + _tmp223*_tmp273 + _tmp224*_tmp272 + _tmp225*(_tmp0*_tmp176 + _tmp114*shoulder_lift_dot + _tmp18*shoulder_pan_dot)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    _tmp0 = np.sin(wrist_2)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.cos(shoulder_lift)
    _tmp3 = np.cos(wrist_1)
    _tmp226 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp226
    _tmp6 = np.sin(shoulder_lift)
    _tmp7 = np.cos(elbow)
    _tmp227 = _tmp3*_tmp7
    _tmp9 = _tmp227*_tmp6
    _tmp10 = np.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = np.cos(wrist_3)
    _tmp14 = np.sin(wrist_3)
    _tmp228 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*wrist_2_dot**2
    _tmp17 = _tmp16*_tmp228
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727*_tmp3
    _tmp229 = _tmp10*_tmp7
    _tmp20 = _tmp229*_tmp6
    _tmp230 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp230
    _tmp23 = _tmp1*_tmp6
    _tmp24 = _tmp13**2
    _tmp25 = 83427634273*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = np.cos(wrist_2)
    _tmp29 = _tmp228*_tmp28
    _tmp30 = 83427634273*_tmp29
    _tmp231 = _tmp20 + _tmp22
    _tmp232 = _tmp11 - _tmp23
    _tmp234 = _tmp12 + _tmp5 + _tmp9
    _tmp235 = _tmp234 - _tmp27
    _tmp31 = _tmp231*_tmp25 - _tmp232*_tmp26 + _tmp235*_tmp30
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp19*_tmp232 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp236 = 84555000000*_tmp28
    _tmp36 = 83427634273*_tmp228
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp237 = _tmp24*_tmp28
    _tmp43 = 83427634273*_tmp237
    _tmp44 = _tmp27*_tmp43
    _tmp45 = _tmp43*_tmp5
    _tmp46 = _tmp43*_tmp9
    _tmp47 = _tmp12*_tmp43
    _tmp48 = (1/2500000000000)*wrist_2_dot
    _tmp49 = _tmp48*wrist_3_dot
    _tmp50 = _tmp25*_tmp27
    _tmp51 = _tmp12*_tmp25
    _tmp52 = _tmp25*_tmp9
    _tmp53 = _tmp25*_tmp5
    _tmp54 = _tmp28**2
    _tmp55 = 83427634273*_tmp54
    _tmp238 = -_tmp50 + _tmp51 + _tmp52 + _tmp53
    _tmp56 = _tmp235*_tmp55 - _tmp238*_tmp54
    _tmp57 = _tmp48*(549677365727*_tmp12 + _tmp238 - 549677365727*_tmp27 + 549677365727*_tmp5 + _tmp56 + 549677365727*_tmp9)
    _tmp58 = (1/10000000000000)*elbow_dot
    _tmp59 = 38824076505*_tmp5
    _tmp60 = 38824076505*_tmp9
    _tmp61 = 38824076505*_tmp12
    _tmp62 = _tmp0*_tmp28
    _tmp63 = 333710537092*_tmp62
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp23*_tmp64
    _tmp66 = _tmp22*_tmp63
    _tmp67 = _tmp20*_tmp63
    _tmp68 = 333710537092*_tmp0
    _tmp69 = _tmp228*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp237*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp239 = 333710537092*_tmp3
    _tmp240 = 333710537092*_tmp10
    _tmp241 = _tmp230*_tmp6
    _tmp242 = _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp74 = -_tmp0*(_tmp2*(_tmp1*(_tmp228*_tmp239 + _tmp237*_tmp240) + _tmp7*(_tmp228*_tmp240 + _tmp239*_tmp28)) + _tmp6*(333710537092*_tmp227*_tmp228 + _tmp237*(_tmp1*_tmp239 + 333710537092*_tmp229))) - 38824076505*_tmp241 + _tmp242
    _tmp76 = -_tmp74*wrist_1_dot
    _tmp77 = (1/10000000000000)*shoulder_lift_dot
    _tmp78 = wrist_1_dot**2
    _tmp79 = 1542852382325*_tmp23
    _tmp80 = 1542852382325*_tmp2*_tmp7 - _tmp74 - _tmp79
    _tmp81 = elbow_dot**2
    _tmp82 = shoulder_lift_dot**2
    _tmp83 = _tmp23*_tmp3
    _tmp84 = _tmp7**2
    _tmp85 = _tmp2**2
    _tmp86 = _tmp3**2
    _tmp87 = _tmp28*_tmp84
    _tmp88 = _tmp24*_tmp87
    _tmp89 = _tmp28*_tmp85
    _tmp90 = _tmp24*_tmp89
    _tmp91 = _tmp28*_tmp86
    _tmp92 = 2*_tmp87
    _tmp93 = 2*_tmp89
    _tmp243 = _tmp1*_tmp7
    _tmp95 = _tmp228*_tmp85
    _tmp96 = 2*_tmp95
    _tmp97 = _tmp228*_tmp86
    _tmp98 = 2*_tmp97
    _tmp244 = _tmp2*_tmp6
    _tmp100 = _tmp228*_tmp84
    _tmp101 = 2*_tmp100
    _tmp245 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4*_tmp103
    _tmp105 = 2*_tmp237
    _tmp106 = 4*_tmp245
    _tmp107 = _tmp105*_tmp243
    _tmp108 = _tmp105*_tmp244
    _tmp109 = _tmp228*_tmp245
    _tmp110 = _tmp85*_tmp88
    _tmp246 = 4*_tmp86
    _tmp247 = _tmp92 + _tmp93
    _tmp248 = _tmp107 + _tmp108
    _tmp249 = _tmp246*_tmp85 + 1
    _tmp250 = _tmp84*_tmp85
    _tmp251 = _tmp243*_tmp249 + _tmp244*(_tmp246*_tmp84 + 1) + _tmp245*(4*_tmp250 + 1)
    _tmp252 = _tmp10*_tmp226*_tmp6
    _tmp253 = 2*_tmp85
    _tmp254 = 4*_tmp85
    _tmp255 = _tmp243*(_tmp244*_tmp246 + _tmp245*_tmp254) + _tmp253*_tmp86 + _tmp84*(4*_tmp252 + _tmp253 + 2*_tmp86)
    _tmp256 = _tmp255 + 1
    _tmp112 = _tmp103*_tmp105 + _tmp104*(_tmp109 + _tmp91) + _tmp110*_tmp246 - _tmp228*_tmp251 + _tmp24*_tmp91 + _tmp243*(_tmp106*_tmp89 + _tmp96 + _tmp98) + _tmp244*(_tmp101 + _tmp106*_tmp87 + _tmp98) + _tmp245*(_tmp101 + _tmp248 + _tmp96) + _tmp247*_tmp86 + _tmp28*(-_tmp24*_tmp256 - _tmp243*(2*_tmp244 + 2*_tmp245) - _tmp249*_tmp84 - 2*_tmp252 - _tmp85 - _tmp86 + 1) + _tmp85*_tmp92 + _tmp88 + _tmp90
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2*_tmp91
    _tmp116 = _tmp228*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp228*_tmp243
    _tmp119 = 2*_tmp245
    _tmp120 = _tmp228*_tmp244
    _tmp121 = 2*_tmp116
    _tmp122 = _tmp121*_tmp245
    _tmp123 = 8*_tmp86
    _tmp257 = _tmp84 + _tmp85
    _tmp258 = 4*_tmp84
    _tmp259 = _tmp115 + _tmp122
    _tmp260 = _tmp95 + _tmp97
    _tmp125 = _tmp100*(_tmp246*_tmp85 + 1) + _tmp103*(_tmp121 + 2*_tmp228) + _tmp116*_tmp257 + _tmp117*(4*_tmp250 + 1) + _tmp119*(_tmp118 + _tmp120) - _tmp228*(_tmp255 + _tmp256*_tmp54) + _tmp243*(_tmp123*_tmp90 + _tmp259 + _tmp93) + _tmp244*(_tmp123*_tmp88 + _tmp259 + _tmp92) + _tmp245*(_tmp105 + 8*_tmp110 + _tmp247) + _tmp248 + _tmp260 + _tmp28*(_tmp104*_tmp245 - _tmp24*(_tmp243*(_tmp246 + 8*_tmp252 + _tmp254) + _tmp244*(_tmp246 + _tmp258) + _tmp245*(_tmp254 + _tmp258)) - _tmp251)
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075*_tmp3
    _tmp128 = 279042492150*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075*_tmp10
    _tmp131 = _tmp244*_tmp84
    _tmp132 = _tmp243*_tmp85
    _tmp133 = 279042492150*_tmp10
    _tmp134 = 151170247500*_tmp227
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp226*_tmp23
    _tmp139 = 333710537092*_tmp24
    _tmp140 = _tmp139*_tmp243
    _tmp141 = _tmp139*_tmp244
    _tmp142 = _tmp139*_tmp245
    _tmp143 = 333710537092*_tmp54
    _tmp144 = 8592446550810*_tmp245
    _tmp145 = 8592446550810*_tmp86
    _tmp146 = _tmp245*_tmp250
    _tmp147 = 17184893101620*_tmp86
    _tmp148 = 667421074184*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp148*_tmp245
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184*_tmp228
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp243
    _tmp157 = _tmp155*_tmp244
    _tmp158 = 667421074184*_tmp24
    _tmp159 = _tmp158*_tmp245
    _tmp160 = _tmp158*_tmp86
    _tmp161 = 1334842148368*_tmp24
    _tmp162 = _tmp146*_tmp161
    _tmp163 = _tmp161*_tmp86
    _tmp164 = _tmp131*_tmp163
    _tmp165 = _tmp132*_tmp163
    _tmp166 = 1334842148368*_tmp54
    _tmp167 = 1334842148368*_tmp87
    _tmp168 = _tmp166*_tmp86
    _tmp169 = 2669684296736*_tmp87
    _tmp170 = _tmp103*_tmp245
    _tmp171 = 1334842148368*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp261 = _tmp166 - 17184893101620
    _tmp262 = -_tmp147 + _tmp158 + _tmp168
    _tmp263 = _tmp143 + _tmp145 + _tmp160 - _tmp171*_tmp28
    _tmp173 = _tmp103*(2669684296736*_tmp228*_tmp91 - 1334842148368*_tmp29) - _tmp127 + _tmp131*_tmp262 + _tmp132*_tmp262 - _tmp140 - _tmp141 - _tmp142 + _tmp144*_tmp257 + _tmp146*_tmp261 - _tmp149 - _tmp151 - _tmp152*(_tmp87 + _tmp89 + _tmp91) - _tmp153 - _tmp154 - _tmp156 - _tmp157 + _tmp159*_tmp257 - _tmp162 - _tmp164 - _tmp165 + _tmp167*_tmp260 - _tmp169*_tmp86*_tmp95 - _tmp170*_tmp261 + _tmp172 + _tmp24*(_tmp149 + _tmp151 + _tmp153 + _tmp154 + _tmp156 + _tmp157) + _tmp243*_tmp263 + _tmp244*_tmp263 + _tmp245*(2669684296736*_tmp118*_tmp89 + _tmp120*_tmp169 + _tmp143 - 4296223275405) + 333710537092*_tmp29 + _tmp54*(-_tmp140 - _tmp141 - _tmp142 - _tmp162 - _tmp164 - _tmp165 + _tmp172) + 1334842148368*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173
    _tmp264 = _tmp133 + 8592446550810
    _tmp265 = _tmp243 + _tmp244
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp257 - _tmp129*_tmp85 - _tmp130*_tmp265 + _tmp131*_tmp264 + _tmp132*_tmp264 + _tmp174 - 4296223275405*_tmp243 - 4296223275405*_tmp244
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300*_tmp3
    _tmp180 = 558084984300*_tmp10
    _tmp266 = _tmp180 - 15069831516180
    _tmp181 = _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp266 + _tmp132*_tmp266 - _tmp133*_tmp265 + _tmp179*(_tmp103 - _tmp250) + 7534915758090*_tmp243
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp244
    _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 302340495000*_tmp227*_tmp85 - 151170247500*_tmp230 - 27565475010110*_tmp244
    _tmp184 = shoulder_pan_dot**2
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = _tmp1*(319751855 - 3556947*_tmp10) + 3556947*_tmp227
    _tmp188 = 1700*_tmp227 - 1700*_tmp230 + 1569*_tmp3
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = -3556947/400000000000*_tmp188
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp267 = _tmp231 + _tmp83
    _tmp194 = -633105000000*_tmp12 + 633105000000*_tmp27 + _tmp30*(_tmp267 - _tmp71) - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000*_tmp3
    _tmp197 = _tmp196*_tmp232 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1
    _tmp202 = _tmp228*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp268 = shoulder_lift_dot + wrist_1_dot
    _tmp269 = _tmp268 + elbow_dot
    _tmp205 = _tmp0*(_tmp197*_tmp198 + _tmp49*(_tmp25 - 84555000000)) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*_tmp269 + _tmp204*_tmp268
    _tmp206 = (5580849843/800000000000)*_tmp3
    _tmp207 = (5580849843/400000000000)*_tmp3
    _tmp208 = _tmp25 + 1127365727
    _tmp209 = _tmp208*_tmp32
    _tmp210 = _tmp0*_tmp209
    _tmp211 = _tmp199*_tmp62
    _tmp212 = (83427634273/2500000000000)*_tmp211
    _tmp213 = (83427634273/5000000000000)*_tmp81
    _tmp214 = (83427634273/5000000000000)*_tmp211
    _tmp215 = 1127365727*_tmp28
    _tmp270 = -_tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp216 = _tmp215*_tmp235 + _tmp270
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp201*_tmp228
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _tmp271 = _tmp191 + _tmp193
    _tmp272 = _tmp78 + _tmp82
    _tmp273 = _tmp190 + _tmp271
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp234) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp268*_tmp34 + _tmp269*_tmp57 + _tmp49*(-_tmp234*_tmp236 + _tmp236*_tmp241 + _tmp270) + _tmp58*(_tmp182*shoulder_pan_dot + _tmp76 + _tmp80*shoulder_lift_dot) - 1/20000000000000*_tmp74*_tmp78 + _tmp77*(_tmp183*shoulder_pan_dot + _tmp76) + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*(_tmp64 + 1542852382325) + 8169984177500*_tmp2 + _tmp234*_tmp69 - _tmp242 + _tmp267*_tmp72 + 38824076505*_tmp27 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 - _tmp186*((17/4000000000)*_tmp190 + (17/8000000000)*_tmp81) - 3556947/800000000000*_tmp188*_tmp78 + _tmp192*_tmp271 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 + _tmp205 - _tmp206*_tmp78 - _tmp207*_tmp271
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp198*_tmp216 + _tmp210*_tmp268 + _tmp211*_tmp213 + _tmp212*_tmp273 + _tmp214*_tmp272 + _tmp218*(elbow_dot + shoulder_lift_dot)
    _out_5_0 = _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*_tmp268 + _tmp223*_tmp273 + _tmp224*_tmp272 + _tmp225*(_tmp0*_tmp176 + _tmp114*shoulder_lift_dot + _tmp18*shoulder_pan_dot)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("6d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6). Operations after CSE: 765.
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
    _tmp3 = (5580849843/400000000000)*_tmp2
    _tmp4 = math.cos(wrist_1)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.cos(shoulder_lift)
    _tmp7 = (_tmp6*_tmp6)
    _tmp8 = (859244655081/2000000000000)*_tmp5
    _tmp9 = math.cos(wrist_2)
    _tmp10 = (_tmp9*_tmp9)
    _tmp11 = (83427634273/5000000000000)*_tmp10
    _tmp12 = _tmp1*_tmp11
    _tmp13 = _tmp11*_tmp7
    _tmp14 = _tmp11*_tmp5
    _tmp15 = math.cos(wrist_3)
    _tmp16 = (_tmp15*_tmp15)
    _tmp17 = (83427634273/5000000000000)*_tmp16
    _tmp18 = _tmp1*_tmp7
    _tmp19 = (83427634273/2500000000000)*_tmp16
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp19*_tmp5
    _tmp22 = _tmp1*_tmp21
    _tmp23 = _tmp21*_tmp7
    _tmp24 = (5580849843/200000000000)*_tmp2
    _tmp25 = math.sin(shoulder_lift)
    _tmp26 = math.sin(elbow)
    _tmp27 = _tmp26*_tmp6
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp0*_tmp2
    _tmp30 = (60468099/4000000000)*_tmp29
    _tmp31 = _tmp26*_tmp4
    _tmp32 = (60468099/4000000000)*_tmp31
    _tmp33 = _tmp0*_tmp31
    _tmp34 = _tmp4*_tmp6
    _tmp35 = _tmp25*_tmp34
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp35
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp46 = _tmp2*_tmp35
    _tmp47 = _tmp2*_tmp43
    _tmp48 = _tmp45*_tmp7
    _tmp49 = _tmp40*_tmp5
    _tmp50 = _tmp15*math.sin(wrist_3)
    _tmp51 = _tmp50*_tmp9
    _tmp52 = (83427634273/2500000000000)*_tmp51
    _tmp53 = _tmp0*_tmp26
    _tmp54 = _tmp25*_tmp6
    _tmp55 = _tmp2*_tmp4
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp46
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp47*_tmp59
    _tmp61 = _tmp48*_tmp59
    _tmp62 = _tmp49*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = (83427634273/1250000000000)*_tmp51
    _tmp65 = _tmp1*_tmp64
    _tmp66 = _tmp64*_tmp7
    _tmp67 = _tmp5*_tmp64
    _tmp68 = (83427634273/625000000000)*_tmp51
    _tmp69 = _tmp5*_tmp68
    _tmp70 = _tmp11*_tmp16
    _tmp102 = _tmp11 - _tmp70
    _tmp72 = _tmp25*_tmp26
    _tmp73 = _tmp4*_tmp72
    _tmp74 = (7764815301/4000000000000)*_tmp2
    _tmp75 = _tmp0*_tmp34
    _tmp76 = _tmp2*_tmp72
    _tmp77 = math.sin(wrist_2)
    _tmp78 = (83427634273/5000000000000)*_tmp77
    _tmp79 = _tmp78*_tmp9
    _tmp80 = _tmp27*_tmp4
    _tmp81 = _tmp29*_tmp6
    _tmp82 = _tmp50*_tmp78
    _tmp83 = _tmp2*_tmp82
    _tmp84 = _tmp17*_tmp77*_tmp9
    _tmp103 = _tmp82 - 7764815301/4000000000000
    _tmp104 = -_tmp74 + _tmp83
    _tmp105 = _tmp44 + _tmp80 + _tmp81
    _tmp106 = _tmp105 - _tmp76
    _tmp85 = _tmp103*_tmp73 - _tmp103*_tmp75 + _tmp104*_tmp27 + _tmp104*_tmp39 + _tmp106*_tmp79 - _tmp106*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp107 = _tmp88 + _tmp89
    _tmp91 = _tmp106*_tmp90 + _tmp107*_tmp27 + _tmp107*_tmp39 + _tmp17*(_tmp73 - _tmp75) + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75
    _tmp92 = (85682365727/5000000000000)*_tmp77*(-_tmp105 + _tmp2*_tmp25*_tmp26)
    _tmp93 = _tmp102 + _tmp17
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp108 = _tmp24 - 753491575809/1000000000000
    _tmp109 = _tmp17 + _tmp3 + _tmp37 - _tmp8
    _out_0_0 = _tmp1*(_tmp109 - _tmp54*_tmp69 - 753491575809/2000000000000) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) + _tmp102 + _tmp108*_tmp40 - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) + _tmp18*(-_tmp108 + _tmp36 - _tmp55*_tmp68) + _tmp2*(_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp28) - _tmp20 - _tmp22 - _tmp23 - 1087156307/800000000*_tmp28 - _tmp3 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*(_tmp40 + _tmp45 + _tmp46) + (859244655081/1000000000000)*_tmp38 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 - 859244655081/1000000000000*_tmp47 - 859244655081/1000000000000*_tmp48 - 859244655081/1000000000000*_tmp49 + _tmp5*(_tmp17 + 859244655081/4000000000000) - _tmp52*(_tmp53 + _tmp54 + _tmp55) + _tmp53*(_tmp66 + _tmp67) + _tmp54*(_tmp65 + _tmp67) + _tmp55*(_tmp65 + _tmp66) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp47 + _tmp48 + _tmp49) + _tmp7*((1087156307/800000000)*_tmp0 + _tmp109 - _tmp30 - _tmp32 - 5580849843/200000000000*_tmp33 - _tmp53*_tmp69 + 2756547501011/2000000000000) + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = -_tmp102 - _tmp17 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp82, _tmp100, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp2 = np.sin(wrist_1)
    _tmp3 = (5580849843/400000000000)*_tmp2
    _tmp4 = np.cos(wrist_1)
    _tmp5 = _tmp4**2
    _tmp6 = np.cos(shoulder_lift)
    _tmp7 = _tmp6**2
    _tmp8 = (859244655081/2000000000000)*_tmp5
    _tmp9 = np.cos(wrist_2)
    _tmp10 = _tmp9**2
    _tmp11 = (83427634273/5000000000000)*_tmp10
    _tmp12 = _tmp1*_tmp11
    _tmp13 = _tmp11*_tmp7
    _tmp14 = _tmp11*_tmp5
    _tmp15 = np.cos(wrist_3)
    _tmp16 = _tmp15**2
    _tmp17 = (83427634273/5000000000000)*_tmp16
    _tmp18 = _tmp1*_tmp7
    _tmp19 = (83427634273/2500000000000)*_tmp16
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp19*_tmp5
    _tmp22 = _tmp1*_tmp21
    _tmp23 = _tmp21*_tmp7
    _tmp24 = (5580849843/200000000000)*_tmp2
    _tmp25 = np.sin(shoulder_lift)
    _tmp26 = np.sin(elbow)
    _tmp27 = _tmp26*_tmp6
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp0*_tmp2
    _tmp30 = (60468099/4000000000)*_tmp29
    _tmp31 = _tmp26*_tmp4
    _tmp32 = (60468099/4000000000)*_tmp31
    _tmp33 = _tmp0*_tmp31
    _tmp34 = _tmp4*_tmp6
    _tmp35 = _tmp25*_tmp34
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp35
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp46 = _tmp2*_tmp35
    _tmp47 = _tmp2*_tmp43
    _tmp48 = _tmp45*_tmp7
    _tmp49 = _tmp40*_tmp5
    _tmp50 = _tmp15*np.sin(wrist_3)
    _tmp51 = _tmp50*_tmp9
    _tmp52 = (83427634273/2500000000000)*_tmp51
    _tmp53 = _tmp0*_tmp26
    _tmp54 = _tmp25*_tmp6
    _tmp55 = _tmp2*_tmp4
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp46
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp47*_tmp59
    _tmp61 = _tmp48*_tmp59
    _tmp62 = _tmp49*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = (83427634273/1250000000000)*_tmp51
    _tmp65 = _tmp1*_tmp64
    _tmp66 = _tmp64*_tmp7
    _tmp67 = _tmp5*_tmp64
    _tmp68 = (83427634273/625000000000)*_tmp51
    _tmp69 = _tmp5*_tmp68
    _tmp70 = _tmp11*_tmp16
    _tmp102 = _tmp11 - _tmp70
    _tmp72 = _tmp25*_tmp26
    _tmp73 = _tmp4*_tmp72
    _tmp74 = (7764815301/4000000000000)*_tmp2
    _tmp75 = _tmp0*_tmp34
    _tmp76 = _tmp2*_tmp72
    _tmp77 = np.sin(wrist_2)
    _tmp78 = (83427634273/5000000000000)*_tmp77
    _tmp79 = _tmp78*_tmp9
    _tmp80 = _tmp27*_tmp4
    _tmp81 = _tmp29*_tmp6
    _tmp82 = _tmp50*_tmp78
    _tmp83 = _tmp2*_tmp82
    _tmp84 = _tmp17*_tmp77*_tmp9
    _tmp103 = _tmp82 - 7764815301/4000000000000
    _tmp104 = -_tmp74 + _tmp83
    _tmp105 = _tmp44 + _tmp80 + _tmp81
    _tmp106 = _tmp105 - _tmp76
    _tmp85 = _tmp103*_tmp73 - _tmp103*_tmp75 + _tmp104*_tmp27 + _tmp104*_tmp39 + _tmp106*_tmp79 - _tmp106*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp107 = _tmp88 + _tmp89
    _tmp91 = _tmp106*_tmp90 + _tmp107*_tmp27 + _tmp107*_tmp39 + _tmp17*(_tmp73 - _tmp75) + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75
    _tmp92 = (85682365727/5000000000000)*_tmp77*(-_tmp105 + _tmp2*_tmp25*_tmp26)
    _tmp93 = _tmp102 + _tmp17
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp108 = _tmp24 - 753491575809/1000000000000
    _tmp109 = _tmp17 + _tmp3 + _tmp37 - _tmp8
    _out_0_0 = _tmp1*(_tmp109 - _tmp54*_tmp69 - 753491575809/2000000000000) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) + _tmp102 + _tmp108*_tmp40 - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) + _tmp18*(-_tmp108 + _tmp36 - _tmp55*_tmp68) + _tmp2*(_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp28) - _tmp20 - _tmp22 - _tmp23 - 1087156307/800000000*_tmp28 - _tmp3 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*(_tmp40 + _tmp45 + _tmp46) + (859244655081/1000000000000)*_tmp38 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 - 859244655081/1000000000000*_tmp47 - 859244655081/1000000000000*_tmp48 - 859244655081/1000000000000*_tmp49 + _tmp5*(_tmp17 + 859244655081/4000000000000) - _tmp52*(_tmp53 + _tmp54 + _tmp55) + _tmp53*(_tmp66 + _tmp67) + _tmp54*(_tmp65 + _tmp67) + _tmp55*(_tmp65 + _tmp66) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp47 + _tmp48 + _tmp49) + _tmp7*((1087156307/800000000)*_tmp0 + _tmp109 - _tmp30 - _tmp32 - 5580849843/200000000000*_tmp33 - _tmp53*_tmp69 + 2756547501011/2000000000000) + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_2_3 = -_tmp98
    _out_3_2 = -_tmp98
    _out_3_3 = -_tmp102 - _tmp17 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _out_2_3, _tmp82, _tmp100, _tmp85, _tmp99, _out_3_2, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("36d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 6, 6). Operations after CSE: 324.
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
    _tmp226 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp226
    _tmp6 = math.sin(shoulder_lift)
    _tmp7 = math.cos(elbow)
    _tmp227 = _tmp3*_tmp7
    _tmp9 = _tmp227*_tmp6
    _tmp10 = math.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = math.cos(wrist_3)
    _tmp14 = math.sin(wrist_3)
    _tmp228 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*(wrist_2_dot*wrist_2_dot)
    _tmp17 = _tmp16*_tmp228
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727.0*_tmp3
    _tmp229 = _tmp10*_tmp7
    _tmp20 = _tmp229*_tmp6
    _tmp230 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp230
    _tmp23 = _tmp1*_tmp6
    _tmp24 = (_tmp13*_tmp13)
    _tmp25 = 83427634273.0*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = math.cos(wrist_2)
    _tmp29 = _tmp228*_tmp28
    _tmp30 = 83427634273.0*_tmp29
    _tmp231 = _tmp20 + _tmp22
    _tmp232 = _tmp11 - _tmp23
    _tmp234 = _tmp12 + _tmp5 + _tmp9
    _tmp235 = _tmp234 - _tmp27
    _tmp31 = _tmp231*_tmp25 - _tmp232*_tmp26 + _tmp235*_tmp30
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp19*_tmp232 + 1127365727.0*_tmp20 + 1127365727.0*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp236 = 84555000000.0*_tmp28
    _tmp36 = 83427634273.0*_tmp228
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp237 = _tmp24*_tmp28
    _tmp43 = 83427634273.0*_tmp237
    _tmp44 = _tmp27*_tmp43
    _tmp45 = _tmp43*_tmp5
    _tmp46 = _tmp43*_tmp9
    _tmp47 = _tmp12*_tmp43
    _tmp48 = (1/2500000000000)*wrist_2_dot
    _tmp49 = _tmp48*wrist_3_dot
    _tmp50 = _tmp25*_tmp27
    _tmp51 = _tmp12*_tmp25
    _tmp52 = _tmp25*_tmp9
    _tmp53 = _tmp25*_tmp5
    _tmp54 = (_tmp28*_tmp28)
    _tmp55 = 83427634273.0*_tmp54
    _tmp238 = -_tmp50 + _tmp51 + _tmp52 + _tmp53
    _tmp56 = _tmp235*_tmp55 - _tmp238*_tmp54
    _tmp57 = _tmp48*(549677365727.0*_tmp12 + _tmp238 - 549677365727.0*_tmp27 + 549677365727.0*_tmp5 + _tmp56 + 549677365727.0*_tmp9)
    _tmp58 = (1/10000000000000)*elbow_dot
    _tmp59 = 38824076505.0*_tmp5
    _tmp60 = 38824076505.0*_tmp9
    _tmp61 = 38824076505.0*_tmp12
    _tmp62 = _tmp0*_tmp28
    _tmp63 = 333710537092.0*_tmp62
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp23*_tmp64
    _tmp66 = _tmp22*_tmp63
    _tmp67 = _tmp20*_tmp63
    _tmp68 = 333710537092.0*_tmp0
    _tmp69 = _tmp228*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp237*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp239 = 333710537092.0*_tmp3
    _tmp240 = 333710537092.0*_tmp10
    _tmp241 = _tmp230*_tmp6
    _tmp242 = _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp74 = -_tmp0*(_tmp2*(_tmp1*(_tmp228*_tmp239 + _tmp237*_tmp240) + _tmp7*(_tmp228*_tmp240 + _tmp239*_tmp28)) + _tmp6*(333710537092.0*_tmp227*_tmp228 + _tmp237*(_tmp1*_tmp239 + 333710537092.0*_tmp229))) - 38824076505.0*_tmp241 + _tmp242
    _tmp76 = -_tmp74*wrist_1_dot
    _tmp77 = (1/10000000000000)*shoulder_lift_dot
    _tmp78 = (wrist_1_dot*wrist_1_dot)
    _tmp79 = 1542852382325.0*_tmp23
    _tmp80 = 1542852382325.0*_tmp2*_tmp7 - _tmp74 - _tmp79
    _tmp81 = (elbow_dot*elbow_dot)
    _tmp82 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp83 = _tmp23*_tmp3
    _tmp84 = (_tmp7*_tmp7)
    _tmp85 = (_tmp2*_tmp2)
    _tmp86 = (_tmp3*_tmp3)
    _tmp87 = _tmp28*_tmp84
    _tmp88 = _tmp24*_tmp87
    _tmp89 = _tmp28*_tmp85
    _tmp90 = _tmp24*_tmp89
    _tmp91 = _tmp28*_tmp86
    _tmp92 = 2.0*_tmp87
    _tmp93 = 2.0*_tmp89
    _tmp243 = _tmp1*_tmp7
    _tmp95 = _tmp228*_tmp85
    _tmp96 = 2.0*_tmp95
    _tmp97 = _tmp228*_tmp86
    _tmp98 = 2.0*_tmp97
    _tmp244 = _tmp2*_tmp6
    _tmp100 = _tmp228*_tmp84
    _tmp101 = 2.0*_tmp100
    _tmp245 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4.0*_tmp103
    _tmp105 = 2.0*_tmp237
    _tmp106 = 4.0*_tmp245
    _tmp107 = _tmp105*_tmp243
    _tmp108 = _tmp105*_tmp244
    _tmp109 = _tmp228*_tmp245
    _tmp110 = _tmp85*_tmp88
    _tmp246 = 4.0*_tmp86
    _tmp247 = _tmp92 + _tmp93
    _tmp248 = _tmp107 + _tmp108
    _tmp249 = _tmp246*_tmp85 + 1.0
    _tmp250 = _tmp84*_tmp85
    _tmp251 = _tmp243*_tmp249 + _tmp244*(_tmp246*_tmp84 + 1.0) + _tmp245*(4.0*_tmp250 + 1.0)
    _tmp252 = _tmp10*_tmp226*_tmp6
    _tmp253 = 2.0*_tmp85
    _tmp254 = 4.0*_tmp85
    _tmp255 = _tmp243*(_tmp244*_tmp246 + _tmp245*_tmp254) + _tmp253*_tmp86 + _tmp84*(4.0*_tmp252 + _tmp253 + 2.0*_tmp86)
    _tmp256 = _tmp255 + 1.0
    _tmp112 = _tmp103*_tmp105 + _tmp104*(_tmp109 + _tmp91) + _tmp110*_tmp246 - _tmp228*_tmp251 + _tmp24*_tmp91 + _tmp243*(_tmp106*_tmp89 + _tmp96 + _tmp98) + _tmp244*(_tmp101 + _tmp106*_tmp87 + _tmp98) + _tmp245*(_tmp101 + _tmp248 + _tmp96) + _tmp247*_tmp86 + _tmp28*(-_tmp24*_tmp256 - _tmp243*(2.0*_tmp244 + 2.0*_tmp245) - _tmp249*_tmp84 - 2.0*_tmp252 - _tmp85 - _tmp86 + 1.0) + _tmp85*_tmp92 + _tmp88 + _tmp90
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2.0*_tmp91
    _tmp116 = _tmp228*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp228*_tmp243
    _tmp119 = 2.0*_tmp245
    _tmp120 = _tmp228*_tmp244
    _tmp121 = 2.0*_tmp116
    _tmp122 = _tmp121*_tmp245
    _tmp123 = 8.0*_tmp86
    _tmp257 = _tmp84 + _tmp85
    _tmp258 = 4.0*_tmp84
    _tmp259 = _tmp115 + _tmp122
    _tmp260 = _tmp95 + _tmp97
    _tmp125 = _tmp100*(_tmp246*_tmp85 + 1.0) + _tmp103*(_tmp121 + 2.0*_tmp228) + _tmp116*_tmp257 + _tmp117*(4.0*_tmp250 + 1.0) + _tmp119*(_tmp118 + _tmp120) - _tmp228*(_tmp255 + _tmp256*_tmp54) + _tmp243*(_tmp123*_tmp90 + _tmp259 + _tmp93) + _tmp244*(_tmp123*_tmp88 + _tmp259 + _tmp92) + _tmp245*(_tmp105 + 8.0*_tmp110 + _tmp247) + _tmp248 + _tmp260 + _tmp28*(_tmp104*_tmp245 - _tmp24*(_tmp243*(_tmp246 + 8.0*_tmp252 + _tmp254) + _tmp244*(_tmp246 + _tmp258) + _tmp245*(_tmp254 + _tmp258)) - _tmp251)
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075.0*_tmp3
    _tmp128 = 279042492150.0*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075.0*_tmp10
    _tmp131 = _tmp244*_tmp84
    _tmp132 = _tmp243*_tmp85
    _tmp133 = 279042492150.0*_tmp10
    _tmp134 = 151170247500.0*_tmp227
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp226*_tmp23
    _tmp139 = 333710537092.0*_tmp24
    _tmp140 = _tmp139*_tmp243
    _tmp141 = _tmp139*_tmp244
    _tmp142 = _tmp139*_tmp245
    _tmp143 = 333710537092.0*_tmp54
    _tmp144 = 8592446550810.0*_tmp245
    _tmp145 = 8592446550810.0*_tmp86
    _tmp146 = _tmp245*_tmp250
    _tmp147 = 17184893101620.0*_tmp86
    _tmp148 = 667421074184.0*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp148*_tmp245
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184.0*_tmp228
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp243
    _tmp157 = _tmp155*_tmp244
    _tmp158 = 667421074184.0*_tmp24
    _tmp159 = _tmp158*_tmp245
    _tmp160 = _tmp158*_tmp86
    _tmp161 = 1334842148368.0*_tmp24
    _tmp162 = _tmp146*_tmp161
    _tmp163 = _tmp161*_tmp86
    _tmp164 = _tmp131*_tmp163
    _tmp165 = _tmp132*_tmp163
    _tmp166 = 1334842148368.0*_tmp54
    _tmp167 = 1334842148368.0*_tmp87
    _tmp168 = _tmp166*_tmp86
    _tmp169 = 2669684296736.0*_tmp87
    _tmp170 = _tmp103*_tmp245
    _tmp171 = 1334842148368.0*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp261 = _tmp166 - 17184893101620.0
    _tmp262 = -_tmp147 + _tmp158 + _tmp168
    _tmp263 = _tmp143 + _tmp145 + _tmp160 - _tmp171*_tmp28
    _tmp173 = _tmp103*(2669684296736.0*_tmp228*_tmp91 - 1334842148368.0*_tmp29) - _tmp127 + _tmp131*_tmp262 + _tmp132*_tmp262 - _tmp140 - _tmp141 - _tmp142 + _tmp144*_tmp257 + _tmp146*_tmp261 - _tmp149 - _tmp151 - _tmp152*(_tmp87 + _tmp89 + _tmp91) - _tmp153 - _tmp154 - _tmp156 - _tmp157 + _tmp159*_tmp257 - _tmp162 - _tmp164 - _tmp165 + _tmp167*_tmp260 - _tmp169*_tmp86*_tmp95 - _tmp170*_tmp261 + _tmp172 + _tmp24*(_tmp149 + _tmp151 + _tmp153 + _tmp154 + _tmp156 + _tmp157) + _tmp243*_tmp263 + _tmp244*_tmp263 + _tmp245*(2669684296736.0*_tmp118*_tmp89 + _tmp120*_tmp169 + _tmp143 - 4296223275405.0) + 333710537092.0*_tmp29 + _tmp54*(-_tmp140 - _tmp141 - _tmp142 - _tmp162 - _tmp164 - _tmp165 + _tmp172) + 1334842148368.0*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500.0*_tmp136 + 151170247500.0*_tmp137 + 151170247500.0*_tmp138 + _tmp173
    _tmp264 = _tmp133 + 8592446550810.0
    _tmp265 = _tmp243 + _tmp244
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp257 - _tmp129*_tmp85 - _tmp130*_tmp265 + _tmp131*_tmp264 + _tmp132*_tmp264 + _tmp174 - 4296223275405.0*_tmp243 - 4296223275405.0*_tmp244
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500.0*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300.0*_tmp3
    _tmp180 = 558084984300.0*_tmp10
    _tmp266 = _tmp180 - 15069831516180.0
    _tmp181 = _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp266 + _tmp132*_tmp266 - _tmp133*_tmp265 + _tmp179*(_tmp103 - _tmp250) + 7534915758090.0*_tmp243
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500.0*_tmp178 + _tmp181 + 7534915758090.0*_tmp244
    _tmp183 = _tmp134 - 27178907675000.0*_tmp135 + 302340495000.0*_tmp136 + 302340495000.0*_tmp137 + 302340495000.0*_tmp138 + _tmp173 + _tmp177 - 27178907675000.0*_tmp178 + _tmp181 - 302340495000.0*_tmp227*_tmp85 - 151170247500.0*_tmp230 - 27565475010110.0*_tmp244
    _tmp184 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = _tmp1*(319751855.0 - 3556947.0*_tmp10) + 3556947.0*_tmp227
    _tmp188 = 1700.0*_tmp227 - 1700.0*_tmp230 + 1569.0*_tmp3
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = -3556947/400000000000*_tmp188
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp267 = _tmp231 + _tmp83
    _tmp194 = -633105000000.0*_tmp12 + 633105000000.0*_tmp27 + _tmp30*(_tmp267 - _tmp71) - 633105000000.0*_tmp5 + _tmp56 - 633105000000.0*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000.0*_tmp3
    _tmp197 = _tmp196*_tmp232 - 84555000000.0*_tmp20 - 84555000000.0*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1.0
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1.0
    _tmp202 = _tmp228*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp268 = shoulder_lift_dot + wrist_1_dot
    _tmp269 = _tmp268 + elbow_dot
    _tmp205 = _tmp0*(_tmp197*_tmp198 + _tmp49*(_tmp25 - 84555000000.0)) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*_tmp269 + _tmp204*_tmp268
    _tmp206 = (5580849843/800000000000)*_tmp3
    _tmp207 = (5580849843/400000000000)*_tmp3
    _tmp208 = _tmp25 + 1127365727.0
    _tmp209 = _tmp208*_tmp32
    _tmp210 = _tmp0*_tmp209
    _tmp211 = _tmp199*_tmp62
    _tmp212 = (83427634273/2500000000000)*_tmp211
    _tmp213 = (83427634273/5000000000000)*_tmp81
    _tmp214 = (83427634273/5000000000000)*_tmp211
    _tmp215 = 1127365727.0*_tmp28
    _tmp270 = -_tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp216 = _tmp215*_tmp235 + _tmp270
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp201*_tmp228
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _tmp271 = _tmp191 + _tmp193
    _tmp272 = _tmp78 + _tmp82
    _tmp273 = _tmp190 + _tmp271
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp234) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp268*_tmp34 + _tmp269*_tmp57 + _tmp49*(-_tmp234*_tmp236 + _tmp236*_tmp241 + _tmp270) + _tmp58*(_tmp182*shoulder_pan_dot + _tmp76 + _tmp80*shoulder_lift_dot) - 1/20000000000000*_tmp74*_tmp78 + _tmp77*(_tmp183*shoulder_pan_dot + _tmp76) + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*(_tmp64 + 1542852382325.0) + 8169984177500.0*_tmp2 + _tmp234*_tmp69 - _tmp242 + _tmp267*_tmp72 + 38824076505.0*_tmp27 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 - _tmp186*((17/4000000000)*_tmp190 + (17/8000000000)*_tmp81) - 3556947/800000000000*_tmp188*_tmp78 + _tmp192*_tmp271 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 + _tmp205 - _tmp206*_tmp78 - _tmp207*_tmp271
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp198*_tmp216 + _tmp210*_tmp268 + _tmp211*_tmp213 + _tmp212*_tmp273 + _tmp214*_tmp272 + _tmp218*(elbow_dot + shoulder_lift_dot)
    _out_5_0 = _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*_tmp268 + _tmp223*_tmp273 + _tmp224*_tmp272 + _tmp225*(_tmp0*_tmp176 + _tmp114*shoulder_lift_dot + _tmp18*shoulder_pan_dot)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = np.sin(wrist_2)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.cos(shoulder_lift)
    _tmp3 = np.cos(wrist_1)
    _tmp226 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp226
    _tmp6 = np.sin(shoulder_lift)
    _tmp7 = np.cos(elbow)
    _tmp227 = _tmp3*_tmp7
    _tmp9 = _tmp227*_tmp6
    _tmp10 = np.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = np.cos(wrist_3)
    _tmp14 = np.sin(wrist_3)
    _tmp228 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*wrist_2_dot**2
    _tmp17 = _tmp16*_tmp228
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727*_tmp3
    _tmp229 = _tmp10*_tmp7
    _tmp20 = _tmp229*_tmp6
    _tmp230 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp230
    _tmp23 = _tmp1*_tmp6
    _tmp24 = _tmp13**2
    _tmp25 = 83427634273*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = np.cos(wrist_2)
    _tmp29 = _tmp228*_tmp28
    _tmp30 = 83427634273*_tmp29
    _tmp231 = _tmp20 + _tmp22
    _tmp232 = _tmp11 - _tmp23
    _tmp234 = _tmp12 + _tmp5 + _tmp9
    _tmp235 = _tmp234 - _tmp27
    _tmp31 = _tmp231*_tmp25 - _tmp232*_tmp26 + _tmp235*_tmp30
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp19*_tmp232 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp236 = 84555000000*_tmp28
    _tmp36 = 83427634273*_tmp228
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp237 = _tmp24*_tmp28
    _tmp43 = 83427634273*_tmp237
    _tmp44 = _tmp27*_tmp43
    _tmp45 = _tmp43*_tmp5
    _tmp46 = _tmp43*_tmp9
    _tmp47 = _tmp12*_tmp43
    _tmp48 = (1/2500000000000)*wrist_2_dot
    _tmp49 = _tmp48*wrist_3_dot
    _tmp50 = _tmp25*_tmp27
    _tmp51 = _tmp12*_tmp25
    _tmp52 = _tmp25*_tmp9
    _tmp53 = _tmp25*_tmp5
    _tmp54 = _tmp28**2
    _tmp55 = 83427634273*_tmp54
    _tmp238 = -_tmp50 + _tmp51 + _tmp52 + _tmp53
    _tmp56 = _tmp235*_tmp55 - _tmp238*_tmp54
    _tmp57 = _tmp48*(549677365727*_tmp12 + _tmp238 - 549677365727*_tmp27 + 549677365727*_tmp5 + _tmp56 + 549677365727*_tmp9)
    _tmp58 = (1/10000000000000)*elbow_dot
    _tmp59 = 38824076505*_tmp5
    _tmp60 = 38824076505*_tmp9
    _tmp61 = 38824076505*_tmp12
    _tmp62 = _tmp0*_tmp28
    _tmp63 = 333710537092*_tmp62
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp23*_tmp64
    _tmp66 = _tmp22*_tmp63
    _tmp67 = _tmp20*_tmp63
    _tmp68 = 333710537092*_tmp0
    _tmp69 = _tmp228*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp237*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp239 = 333710537092*_tmp3
    _tmp240 = 333710537092*_tmp10
    _tmp241 = _tmp230*_tmp6
    _tmp242 = _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp74 = -_tmp0*(_tmp2*(_tmp1*(_tmp228*_tmp239 + _tmp237*_tmp240) + _tmp7*(_tmp228*_tmp240 + _tmp239*_tmp28)) + _tmp6*(333710537092*_tmp227*_tmp228 + _tmp237*(_tmp1*_tmp239 + 333710537092*_tmp229))) - 38824076505*_tmp241 + _tmp242
    _tmp76 = -_tmp74*wrist_1_dot
    _tmp77 = (1/10000000000000)*shoulder_lift_dot
    _tmp78 = wrist_1_dot**2
    _tmp79 = 1542852382325*_tmp23
    _tmp80 = 1542852382325*_tmp2*_tmp7 - _tmp74 - _tmp79
    _tmp81 = elbow_dot**2
    _tmp82 = shoulder_lift_dot**2
    _tmp83 = _tmp23*_tmp3
    _tmp84 = _tmp7**2
    _tmp85 = _tmp2**2
    _tmp86 = _tmp3**2
    _tmp87 = _tmp28*_tmp84
    _tmp88 = _tmp24*_tmp87
    _tmp89 = _tmp28*_tmp85
    _tmp90 = _tmp24*_tmp89
    _tmp91 = _tmp28*_tmp86
    _tmp92 = 2*_tmp87
    _tmp93 = 2*_tmp89
    _tmp243 = _tmp1*_tmp7
    _tmp95 = _tmp228*_tmp85
    _tmp96 = 2*_tmp95
    _tmp97 = _tmp228*_tmp86
    _tmp98 = 2*_tmp97
    _tmp244 = _tmp2*_tmp6
    _tmp100 = _tmp228*_tmp84
    _tmp101 = 2*_tmp100
    _tmp245 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4*_tmp103
    _tmp105 = 2*_tmp237
    _tmp106 = 4*_tmp245
    _tmp107 = _tmp105*_tmp243
    _tmp108 = _tmp105*_tmp244
    _tmp109 = _tmp228*_tmp245
    _tmp110 = _tmp85*_tmp88
    _tmp246 = 4*_tmp86
    _tmp247 = _tmp92 + _tmp93
    _tmp248 = _tmp107 + _tmp108
    _tmp249 = _tmp246*_tmp85 + 1
    _tmp250 = _tmp84*_tmp85
    _tmp251 = _tmp243*_tmp249 + _tmp244*(_tmp246*_tmp84 + 1) + _tmp245*(4*_tmp250 + 1)
    _tmp252 = _tmp10*_tmp226*_tmp6
    _tmp253 = 2*_tmp85
    _tmp254 = 4*_tmp85
    _tmp255 = _tmp243*(_tmp244*_tmp246 + _tmp245*_tmp254) + _tmp253*_tmp86 + _tmp84*(4*_tmp252 + _tmp253 + 2*_tmp86)
    _tmp256 = _tmp255 + 1
    _tmp112 = _tmp103*_tmp105 + _tmp104*(_tmp109 + _tmp91) + _tmp110*_tmp246 - _tmp228*_tmp251 + _tmp24*_tmp91 + _tmp243*(_tmp106*_tmp89 + _tmp96 + _tmp98) + _tmp244*(_tmp101 + _tmp106*_tmp87 + _tmp98) + _tmp245*(_tmp101 + _tmp248 + _tmp96) + _tmp247*_tmp86 + _tmp28*(-_tmp24*_tmp256 - _tmp243*(2*_tmp244 + 2*_tmp245) - _tmp249*_tmp84 - 2*_tmp252 - _tmp85 - _tmp86 + 1) + _tmp85*_tmp92 + _tmp88 + _tmp90
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2*_tmp91
    _tmp116 = _tmp228*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp228*_tmp243
    _tmp119 = 2*_tmp245
    _tmp120 = _tmp228*_tmp244
    _tmp121 = 2*_tmp116
    _tmp122 = _tmp121*_tmp245
    _tmp123 = 8*_tmp86
    _tmp257 = _tmp84 + _tmp85
    _tmp258 = 4*_tmp84
    _tmp259 = _tmp115 + _tmp122
    _tmp260 = _tmp95 + _tmp97
    _tmp125 = _tmp100*(_tmp246*_tmp85 + 1) + _tmp103*(_tmp121 + 2*_tmp228) + _tmp116*_tmp257 + _tmp117*(4*_tmp250 + 1) + _tmp119*(_tmp118 + _tmp120) - _tmp228*(_tmp255 + _tmp256*_tmp54) + _tmp243*(_tmp123*_tmp90 + _tmp259 + _tmp93) + _tmp244*(_tmp123*_tmp88 + _tmp259 + _tmp92) + _tmp245*(_tmp105 + 8*_tmp110 + _tmp247) + _tmp248 + _tmp260 + _tmp28*(_tmp104*_tmp245 - _tmp24*(_tmp243*(_tmp246 + 8*_tmp252 + _tmp254) + _tmp244*(_tmp246 + _tmp258) + _tmp245*(_tmp254 + _tmp258)) - _tmp251)
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075*_tmp3
    _tmp128 = 279042492150*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075*_tmp10
    _tmp131 = _tmp244*_tmp84
    _tmp132 = _tmp243*_tmp85
    _tmp133 = 279042492150*_tmp10
    _tmp134 = 151170247500*_tmp227
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp226*_tmp23
    _tmp139 = 333710537092*_tmp24
    _tmp140 = _tmp139*_tmp243
    _tmp141 = _tmp139*_tmp244
    _tmp142 = _tmp139*_tmp245
    _tmp143 = 333710537092*_tmp54
    _tmp144 = 8592446550810*_tmp245
    _tmp145 = 8592446550810*_tmp86
    _tmp146 = _tmp245*_tmp250
    _tmp147 = 17184893101620*_tmp86
    _tmp148 = 667421074184*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp148*_tmp245
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184*_tmp228
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp243
    _tmp157 = _tmp155*_tmp244
    _tmp158 = 667421074184*_tmp24
    _tmp159 = _tmp158*_tmp245
    _tmp160 = _tmp158*_tmp86
    _tmp161 = 1334842148368*_tmp24
    _tmp162 = _tmp146*_tmp161
    _tmp163 = _tmp161*_tmp86
    _tmp164 = _tmp131*_tmp163
    _tmp165 = _tmp132*_tmp163
    _tmp166 = 1334842148368*_tmp54
    _tmp167 = 1334842148368*_tmp87
    _tmp168 = _tmp166*_tmp86
    _tmp169 = 2669684296736*_tmp87
    _tmp170 = _tmp103*_tmp245
    _tmp171 = 1334842148368*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp261 = _tmp166 - 17184893101620
    _tmp262 = -_tmp147 + _tmp158 + _tmp168
    _tmp263 = _tmp143 + _tmp145 + _tmp160 - _tmp171*_tmp28
    _tmp173 = _tmp103*(2669684296736*_tmp228*_tmp91 - 1334842148368*_tmp29) - _tmp127 + _tmp131*_tmp262 + _tmp132*_tmp262 - _tmp140 - _tmp141 - _tmp142 + _tmp144*_tmp257 + _tmp146*_tmp261 - _tmp149 - _tmp151 - _tmp152*(_tmp87 + _tmp89 + _tmp91) - _tmp153 - _tmp154 - _tmp156 - _tmp157 + _tmp159*_tmp257 - _tmp162 - _tmp164 - _tmp165 + _tmp167*_tmp260 - _tmp169*_tmp86*_tmp95 - _tmp170*_tmp261 + _tmp172 + _tmp24*(_tmp149 + _tmp151 + _tmp153 + _tmp154 + _tmp156 + _tmp157) + _tmp243*_tmp263 + _tmp244*_tmp263 + _tmp245*(2669684296736*_tmp118*_tmp89 + _tmp120*_tmp169 + _tmp143 - 4296223275405) + 333710537092*_tmp29 + _tmp54*(-_tmp140 - _tmp141 - _tmp142 - _tmp162 - _tmp164 - _tmp165 + _tmp172) + 1334842148368*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173
    _tmp264 = _tmp133 + 8592446550810
    _tmp265 = _tmp243 + _tmp244
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp257 - _tmp129*_tmp85 - _tmp130*_tmp265 + _tmp131*_tmp264 + _tmp132*_tmp264 + _tmp174 - 4296223275405*_tmp243 - 4296223275405*_tmp244
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300*_tmp3
    _tmp180 = 558084984300*_tmp10
    _tmp266 = _tmp180 - 15069831516180
    _tmp181 = _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp266 + _tmp132*_tmp266 - _tmp133*_tmp265 + _tmp179*(_tmp103 - _tmp250) + 7534915758090*_tmp243
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp244
    _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 302340495000*_tmp227*_tmp85 - 151170247500*_tmp230 - 27565475010110*_tmp244
    _tmp184 = shoulder_pan_dot**2
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = _tmp1*(319751855 - 3556947*_tmp10) + 3556947*_tmp227
    _tmp188 = 1700*_tmp227 - 1700*_tmp230 + 1569*_tmp3
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = -3556947/400000000000*_tmp188
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp267 = _tmp231 + _tmp83
    _tmp194 = -633105000000*_tmp12 + 633105000000*_tmp27 + _tmp30*(_tmp267 - _tmp71) - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000*_tmp3
    _tmp197 = _tmp196*_tmp232 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1
    _tmp202 = _tmp228*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp268 = shoulder_lift_dot + wrist_1_dot
    _tmp269 = _tmp268 + elbow_dot
    _tmp205 = _tmp0*(_tmp197*_tmp198 + _tmp49*(_tmp25 - 84555000000)) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*_tmp269 + _tmp204*_tmp268
    _tmp206 = (5580849843/800000000000)*_tmp3
    _tmp207 = (5580849843/400000000000)*_tmp3
    _tmp208 = _tmp25 + 1127365727
    _tmp209 = _tmp208*_tmp32
    _tmp210 = _tmp0*_tmp209
    _tmp211 = _tmp199*_tmp62
    _tmp212 = (83427634273/2500000000000)*_tmp211
    _tmp213 = (83427634273/5000000000000)*_tmp81
    _tmp214 = (83427634273/5000000000000)*_tmp211
    _tmp215 = 1127365727*_tmp28
    _tmp270 = -_tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp216 = _tmp215*_tmp235 + _tmp270
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp201*_tmp228
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _tmp271 = _tmp191 + _tmp193
    _tmp272 = _tmp78 + _tmp82
    _tmp273 = _tmp190 + _tmp271
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp234) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp268*_tmp34 + _tmp269*_tmp57 + _tmp49*(-_tmp234*_tmp236 + _tmp236*_tmp241 + _tmp270) + _tmp58*(_tmp182*shoulder_pan_dot + _tmp76 + _tmp80*shoulder_lift_dot) - 1/20000000000000*_tmp74*_tmp78 + _tmp77*(_tmp183*shoulder_pan_dot + _tmp76) + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*(_tmp64 + 1542852382325) + 8169984177500*_tmp2 + _tmp234*_tmp69 - _tmp242 + _tmp267*_tmp72 + 38824076505*_tmp27 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 - _tmp186*((17/4000000000)*_tmp190 + (17/8000000000)*_tmp81) - 3556947/800000000000*_tmp188*_tmp78 + _tmp192*_tmp271 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 + _tmp205 - _tmp206*_tmp78 - _tmp207*_tmp271
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp198*_tmp216 + _tmp210*_tmp268 + _tmp211*_tmp213 + _tmp212*_tmp273 + _tmp214*_tmp272 + _tmp218*(elbow_dot + shoulder_lift_dot)
    _out_5_0 = _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*_tmp268 + _tmp223*_tmp273 + _tmp224*_tmp272 + _tmp225*(_tmp0*_tmp176 + _tmp114*shoulder_lift_dot + _tmp18*shoulder_pan_dot)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("6d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 6). Operations after CSE: 765.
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
    _tmp1 = (85682365727/5000000000000)*wrist_3_dot
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(wrist_2)
    _tmp4 = math.cos(wrist_3)
    _tmp5 = _tmp4*math.sin(wrist_3)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = (83427634273/5000000000000)*_tmp6*wrist_2_dot
    _tmp8 = (_tmp4*_tmp4)
    _tmp9 = 83427634273.0*_tmp8
    _tmp10 = (_tmp0*_tmp0)
    _tmp11 = 333710537092.0*_tmp10
    _tmp12 = 333710537092.0*_tmp8
    _tmp13 = _tmp11*_tmp8
    _tmp14 = math.sin(wrist_1)
    _tmp15 = 139521246075.0*_tmp14
    _tmp100 = _tmp11 - _tmp13
    _tmp101 = _tmp12 - 5157016724595.0
    _tmp17 = _tmp100 + _tmp101 + _tmp15
    _tmp102 = (1/20000000000000)*elbow_dot
    _tmp103 = 166855268546.0*_tmp8
    _tmp19 = _tmp10*(166855268546.0 - _tmp103) + _tmp103 + _tmp15
    _tmp20 = _tmp19 - 8535027879045.0
    _tmp21 = math.cos(shoulder_lift)
    _tmp22 = math.cos(wrist_1)
    _tmp23 = math.sin(elbow)
    _tmp24 = _tmp22*_tmp23
    _tmp25 = _tmp21*_tmp24
    _tmp26 = math.cos(elbow)
    _tmp27 = math.sin(shoulder_lift)
    _tmp28 = _tmp26*_tmp27
    _tmp29 = _tmp22*_tmp28
    _tmp30 = _tmp14*_tmp26
    _tmp31 = _tmp21*_tmp30
    _tmp32 = 151170247500.0*_tmp24 + 151170247500.0*_tmp30
    _tmp104 = (1/20000000000000)*shoulder_lift_dot
    _tmp34 = 1182782365727.0*_tmp27
    _tmp35 = _tmp21*_tmp23
    _tmp36 = _tmp14*_tmp35
    _tmp37 = _tmp21*_tmp22
    _tmp38 = _tmp26*_tmp37
    _tmp39 = _tmp27*_tmp9
    _tmp40 = _tmp14*_tmp27
    _tmp41 = _tmp23*_tmp40
    _tmp42 = _tmp0*_tmp5
    _tmp43 = 83427634273.0*_tmp42
    _tmp44 = 38824076505.0*_tmp27
    _tmp45 = _tmp0*_tmp3
    _tmp46 = 333710537092.0*_tmp45
    _tmp47 = 333710537092.0*_tmp6
    _tmp48 = _tmp27*_tmp47
    _tmp49 = _tmp12*_tmp45
    _tmp105 = _tmp47 - 38824076505.0
    _tmp106 = -_tmp44 + _tmp48
    _tmp107 = _tmp25 + _tmp29 + _tmp31
    _tmp108 = _tmp107 - _tmp41
    _tmp50 = _tmp105*_tmp36 - _tmp105*_tmp38 + _tmp106*_tmp24 + _tmp106*_tmp30 + _tmp108*_tmp46 - _tmp108*_tmp49
    _tmp51 = 1542852382325.0*_tmp28 + 1542852382325.0*_tmp35 + _tmp50
    _tmp52 = (_tmp26*_tmp26)
    _tmp53 = 279042492150.0*_tmp14
    _tmp54 = (_tmp22*_tmp22)
    _tmp55 = (_tmp21*_tmp21)
    _tmp56 = 8592446550810.0*_tmp54
    _tmp57 = _tmp11*_tmp52
    _tmp58 = _tmp11*_tmp55
    _tmp59 = _tmp11*_tmp54
    _tmp60 = _tmp52*_tmp55
    _tmp61 = _tmp26*_tmp55
    _tmp62 = _tmp27*_tmp35
    _tmp63 = 667421074184.0*_tmp8
    _tmp64 = _tmp60*_tmp63
    _tmp65 = _tmp54*_tmp63
    _tmp66 = _tmp52*_tmp65
    _tmp67 = _tmp55*_tmp65
    _tmp68 = _tmp14*_tmp60
    _tmp69 = 302340495000.0*_tmp55
    _tmp70 = _tmp27*_tmp37
    _tmp71 = 667421074184.0*_tmp10
    _tmp72 = _tmp54*_tmp71
    _tmp73 = _tmp54*_tmp60
    _tmp74 = _tmp28*_tmp35
    _tmp75 = 1334842148368.0*_tmp73
    _tmp76 = _tmp10*_tmp75
    _tmp77 = _tmp24*_tmp30
    _tmp78 = _tmp37*_tmp40
    _tmp79 = _tmp52*_tmp78
    _tmp80 = _tmp55*_tmp77
    _tmp81 = _tmp54*_tmp74
    _tmp82 = 667421074184.0*_tmp42
    _tmp83 = _tmp23*_tmp26
    _tmp84 = _tmp21*_tmp27
    _tmp85 = _tmp14*_tmp22
    _tmp86 = _tmp63*_tmp74
    _tmp87 = _tmp63*_tmp77
    _tmp88 = _tmp63*_tmp78
    _tmp89 = 1334842148368.0*_tmp8
    _tmp90 = _tmp79*_tmp89
    _tmp91 = _tmp80*_tmp89
    _tmp92 = _tmp81*_tmp89
    _tmp93 = 1334842148368.0*_tmp10
    _tmp94 = 1334842148368.0*_tmp42
    _tmp95 = _tmp52*_tmp94
    _tmp96 = _tmp23*_tmp61
    _tmp97 = _tmp54*_tmp94
    _tmp98 = 2669684296736.0*_tmp42
    _tmp99 = _tmp54*_tmp98
    _tmp109 = _tmp9 + 1182782365727.0
    _tmp110 = _tmp2 + _tmp7
    _tmp111 = _tmp34 + _tmp39
    _out_0_0 = (1/10000000000000)*_tmp109*(wrist_2_dot*wrist_2_dot) + elbow_dot*(-_tmp102*_tmp20 + _tmp110 + (1/10000000000000)*shoulder_lift_dot*(-_tmp20 - 75585123750.0*_tmp24 + 6794726918750.0*_tmp26 - 75585123750.0*_tmp30)) + shoulder_lift_dot*(_tmp104*(-_tmp19 + 13589453837500.0*_tmp26 - _tmp32 + 26236297263145.0) + _tmp110) + shoulder_pan_dot*(_tmp1*_tmp3*(-_tmp107 + _tmp14*_tmp23*_tmp27) + _tmp102*_tmp51 + _tmp104*(8169984177500.0*_tmp27 + _tmp51) + (1/20000000000000)*_tmp50*wrist_1_dot + (1/40000000000000)*shoulder_pan_dot*(_tmp10*(-_tmp64 - _tmp66 - _tmp67 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92) + _tmp100 - 302340495000.0*_tmp21*_tmp29 + _tmp24*(279042492150.0*_tmp26 + _tmp27*_tmp31*_tmp98 - 558084984300.0*_tmp61 - _tmp69) + _tmp30*(558084984300.0*_tmp62 - _tmp69) + 302340495000.0*_tmp35*_tmp40 + _tmp52*(_tmp12 + _tmp53 - _tmp56 - 558084984300.0*_tmp70 + _tmp72 - _tmp84*_tmp99 - 7534915758090.0) - _tmp53 + _tmp54*(_tmp12 + 4296223275405.0) + _tmp55*(_tmp12 + _tmp53 - _tmp56 + _tmp72 + _tmp85*_tmp94 + 27565475010110.0) - _tmp57 - _tmp58 - _tmp59 + 15069831516180.0*_tmp60 + 27178907675000.0*_tmp61 - 27178907675000.0*_tmp62 - _tmp64 - _tmp66 - _tmp67 - _tmp68*(_tmp22*_tmp98 + 558084984300.0) + 279042492150.0*_tmp70 + _tmp71*(_tmp60 - _tmp74 - _tmp77 - _tmp78) + 17184893101620.0*_tmp73 - 15069831516180.0*_tmp74 - _tmp76 + 8592446550810.0*_tmp77 + 8592446550810.0*_tmp78 - 17184893101620.0*_tmp79 + _tmp8*(_tmp57 + _tmp58 + _tmp59 + _tmp75 + _tmp76) - 17184893101620.0*_tmp80 - 17184893101620.0*_tmp81 - _tmp82*(_tmp83 + _tmp84 + _tmp85) + _tmp83*_tmp97 + _tmp84*(_tmp95 + _tmp97) + _tmp85*_tmp95 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92 + _tmp93*(_tmp79 + _tmp80 + _tmp81) + _tmp96*(_tmp94 - _tmp99) + 20623041469853.0) + (1/5000000000000)*wrist_2_dot*(_tmp108*_tmp43 + _tmp109*_tmp36 - _tmp109*_tmp38 + _tmp111*_tmp24 + _tmp111*_tmp30)) + wrist_1_dot*(-_tmp102*_tmp17 + _tmp104*(-_tmp17 - _tmp32) + _tmp110 + (1/40000000000000)*wrist_1_dot*(-_tmp100 - _tmp101)) + (85682365727/10000000000000)*(wrist_3_dot*wrist_3_dot)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = np.cos(wrist_2)
    _tmp1 = (85682365727/5000000000000)*wrist_3_dot
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(wrist_2)
    _tmp4 = np.cos(wrist_3)
    _tmp5 = _tmp4*np.sin(wrist_3)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = (83427634273/5000000000000)*_tmp6*wrist_2_dot
    _tmp8 = _tmp4**2
    _tmp9 = 83427634273*_tmp8
    _tmp10 = _tmp0**2
    _tmp11 = 333710537092*_tmp10
    _tmp12 = 333710537092*_tmp8
    _tmp13 = _tmp11*_tmp8
    _tmp14 = np.sin(wrist_1)
    _tmp15 = 139521246075*_tmp14
    _tmp100 = _tmp11 - _tmp13
    _tmp101 = _tmp12 - 5157016724595
    _tmp17 = _tmp100 + _tmp101 + _tmp15
    _tmp102 = (1/20000000000000)*elbow_dot
    _tmp103 = 166855268546*_tmp8
    _tmp19 = _tmp10*(166855268546 - _tmp103) + _tmp103 + _tmp15
    _tmp20 = _tmp19 - 8535027879045
    _tmp21 = np.cos(shoulder_lift)
    _tmp22 = np.cos(wrist_1)
    _tmp23 = np.sin(elbow)
    _tmp24 = _tmp22*_tmp23
    _tmp25 = _tmp21*_tmp24
    _tmp26 = np.cos(elbow)
    _tmp27 = np.sin(shoulder_lift)
    _tmp28 = _tmp26*_tmp27
    _tmp29 = _tmp22*_tmp28
    _tmp30 = _tmp14*_tmp26
    _tmp31 = _tmp21*_tmp30
    _tmp32 = 151170247500*_tmp24 + 151170247500*_tmp30
    _tmp104 = (1/20000000000000)*shoulder_lift_dot
    _tmp34 = 1182782365727*_tmp27
    _tmp35 = _tmp21*_tmp23
    _tmp36 = _tmp14*_tmp35
    _tmp37 = _tmp21*_tmp22
    _tmp38 = _tmp26*_tmp37
    _tmp39 = _tmp27*_tmp9
    _tmp40 = _tmp14*_tmp27
    _tmp41 = _tmp23*_tmp40
    _tmp42 = _tmp0*_tmp5
    _tmp43 = 83427634273*_tmp42
    _tmp44 = 38824076505*_tmp27
    _tmp45 = _tmp0*_tmp3
    _tmp46 = 333710537092*_tmp45
    _tmp47 = 333710537092*_tmp6
    _tmp48 = _tmp27*_tmp47
    _tmp49 = _tmp12*_tmp45
    _tmp105 = _tmp47 - 38824076505
    _tmp106 = -_tmp44 + _tmp48
    _tmp107 = _tmp25 + _tmp29 + _tmp31
    _tmp108 = _tmp107 - _tmp41
    _tmp50 = _tmp105*_tmp36 - _tmp105*_tmp38 + _tmp106*_tmp24 + _tmp106*_tmp30 + _tmp108*_tmp46 - _tmp108*_tmp49
    _tmp51 = 1542852382325*_tmp28 + 1542852382325*_tmp35 + _tmp50
    _tmp52 = _tmp26**2
    _tmp53 = 279042492150*_tmp14
    _tmp54 = _tmp22**2
    _tmp55 = _tmp21**2
    _tmp56 = 8592446550810*_tmp54
    _tmp57 = _tmp11*_tmp52
    _tmp58 = _tmp11*_tmp55
    _tmp59 = _tmp11*_tmp54
    _tmp60 = _tmp52*_tmp55
    _tmp61 = _tmp26*_tmp55
    _tmp62 = _tmp27*_tmp35
    _tmp63 = 667421074184*_tmp8
    _tmp64 = _tmp60*_tmp63
    _tmp65 = _tmp54*_tmp63
    _tmp66 = _tmp52*_tmp65
    _tmp67 = _tmp55*_tmp65
    _tmp68 = _tmp14*_tmp60
    _tmp69 = 302340495000*_tmp55
    _tmp70 = _tmp27*_tmp37
    _tmp71 = 667421074184*_tmp10
    _tmp72 = _tmp54*_tmp71
    _tmp73 = _tmp54*_tmp60
    _tmp74 = _tmp28*_tmp35
    _tmp75 = 1334842148368*_tmp73
    _tmp76 = _tmp10*_tmp75
    _tmp77 = _tmp24*_tmp30
    _tmp78 = _tmp37*_tmp40
    _tmp79 = _tmp52*_tmp78
    _tmp80 = _tmp55*_tmp77
    _tmp81 = _tmp54*_tmp74
    _tmp82 = 667421074184*_tmp42
    _tmp83 = _tmp23*_tmp26
    _tmp84 = _tmp21*_tmp27
    _tmp85 = _tmp14*_tmp22
    _tmp86 = _tmp63*_tmp74
    _tmp87 = _tmp63*_tmp77
    _tmp88 = _tmp63*_tmp78
    _tmp89 = 1334842148368*_tmp8
    _tmp90 = _tmp79*_tmp89
    _tmp91 = _tmp80*_tmp89
    _tmp92 = _tmp81*_tmp89
    _tmp93 = 1334842148368*_tmp10
    _tmp94 = 1334842148368*_tmp42
    _tmp95 = _tmp52*_tmp94
    _tmp96 = _tmp23*_tmp61
    _tmp97 = _tmp54*_tmp94
    _tmp98 = 2669684296736*_tmp42
    _tmp99 = _tmp54*_tmp98
    _tmp109 = _tmp9 + 1182782365727
    _tmp110 = _tmp2 + _tmp7
    _tmp111 = _tmp34 + _tmp39
    _out_0_0 = (1/10000000000000)*_tmp109*wrist_2_dot**2 + elbow_dot*(-_tmp102*_tmp20 + _tmp110 + (1/10000000000000)*shoulder_lift_dot*(-_tmp20 - 75585123750*_tmp24 + 6794726918750*_tmp26 - 75585123750*_tmp30)) + shoulder_lift_dot*(_tmp104*(-_tmp19 + 13589453837500*_tmp26 - _tmp32 + 26236297263145) + _tmp110) + shoulder_pan_dot*(_tmp1*_tmp3*(-_tmp107 + _tmp14*_tmp23*_tmp27) + _tmp102*_tmp51 + _tmp104*(8169984177500*_tmp27 + _tmp51) + (1/20000000000000)*_tmp50*wrist_1_dot + (1/40000000000000)*shoulder_pan_dot*(_tmp10*(-_tmp64 - _tmp66 - _tmp67 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92) + _tmp100 - 302340495000*_tmp21*_tmp29 + _tmp24*(279042492150*_tmp26 + _tmp27*_tmp31*_tmp98 - 558084984300*_tmp61 - _tmp69) + _tmp30*(558084984300*_tmp62 - _tmp69) + 302340495000*_tmp35*_tmp40 + _tmp52*(_tmp12 + _tmp53 - _tmp56 - 558084984300*_tmp70 + _tmp72 - _tmp84*_tmp99 - 7534915758090) - _tmp53 + _tmp54*(_tmp12 + 4296223275405) + _tmp55*(_tmp12 + _tmp53 - _tmp56 + _tmp72 + _tmp85*_tmp94 + 27565475010110) - _tmp57 - _tmp58 - _tmp59 + 15069831516180*_tmp60 + 27178907675000*_tmp61 - 27178907675000*_tmp62 - _tmp64 - _tmp66 - _tmp67 - _tmp68*(_tmp22*_tmp98 + 558084984300) + 279042492150*_tmp70 + _tmp71*(_tmp60 - _tmp74 - _tmp77 - _tmp78) + 17184893101620*_tmp73 - 15069831516180*_tmp74 - _tmp76 + 8592446550810*_tmp77 + 8592446550810*_tmp78 - 17184893101620*_tmp79 + _tmp8*(_tmp57 + _tmp58 + _tmp59 + _tmp75 + _tmp76) - 17184893101620*_tmp80 - 17184893101620*_tmp81 - _tmp82*(_tmp83 + _tmp84 + _tmp85) + _tmp83*_tmp97 + _tmp84*(_tmp95 + _tmp97) + _tmp85*_tmp95 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92 + _tmp93*(_tmp79 + _tmp80 + _tmp81) + _tmp96*(_tmp94 - _tmp99) + 20623041469853) + (1/5000000000000)*wrist_2_dot*(_tmp108*_tmp43 + _tmp109*_tmp36 - _tmp109*_tmp38 + _tmp111*_tmp24 + _tmp111*_tmp30)) + wrist_1_dot*(-_tmp102*_tmp17 + _tmp104*(-_tmp17 - _tmp32) + _tmp110 + (1/40000000000000)*wrist_1_dot*(-_tmp100 - _tmp101)) + (85682365727/10000000000000)*wrist_3_dot**2
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 325.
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
    _Mr_5_5 = 85682365727/5000000000000
    return (_Mr_5_5,)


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
    _Mr_5_5, = _c[1]
    _tmp0 = math.cos(shoulder_lift)
    _tmp1 = _tmp0*shoulder_pan_dot
    _tmp2 = math.sin(shoulder_lift)
    _tmp3 = _tmp2*shoulder_pan_dot
    _tmp8 = math.cos(elbow)
    _tmp9 = math.sin(elbow)
    _tmp17 = math.sin(wrist_1)
    _tmp18 = math.cos(wrist_1)
    _tmp24 = math.cos(wrist_2)
    _tmp25 = math.sin(wrist_2)
    _tmp30 = math.cos(wrist_3)
    _tmp31 = math.sin(wrist_3)
    _tmp48 = (_tmp8*_tmp8)
    _tmp49 = (5580849843/400000000000)*_tmp17
    _tmp50 = (_tmp18*_tmp18)
    _tmp51 = (_tmp0*_tmp0)
    _tmp52 = (859244655081/2000000000000)*_tmp50
    _tmp53 = (_tmp24*_tmp24)
    _tmp54 = (83427634273/5000000000000)*_tmp53
    _tmp55 = _tmp48*_tmp54
    _tmp56 = _tmp51*_tmp54
    _tmp57 = _tmp50*_tmp54
    _tmp58 = (_tmp30*_tmp30)
    _tmp59 = (83427634273/5000000000000)*_tmp58
    _tmp60 = _tmp48*_tmp51
    _tmp61 = (83427634273/2500000000000)*_tmp58
    _tmp62 = _tmp60*_tmp61
    _tmp63 = _tmp50*_tmp61
    _tmp64 = _tmp48*_tmp63
    _tmp65 = _tmp51*_tmp63
    _tmp66 = (5580849843/200000000000)*_tmp17
    _tmp67 = _tmp0*_tmp9
    _tmp68 = _tmp2*_tmp67
    _tmp69 = _tmp17*_tmp8
    _tmp70 = (60468099/4000000000)*_tmp69
    _tmp71 = _tmp18*_tmp9
    _tmp72 = (60468099/4000000000)*_tmp71
    _tmp73 = _tmp71*_tmp8
    _tmp74 = _tmp0*_tmp18
    _tmp75 = _tmp2*_tmp74
    _tmp76 = (83427634273/2500000000000)*_tmp53
    _tmp77 = _tmp50*_tmp76
    _tmp78 = _tmp50*_tmp60
    _tmp79 = _tmp2*_tmp8
    _tmp80 = _tmp67*_tmp79
    _tmp81 = (83427634273/1250000000000)*_tmp78
    _tmp82 = _tmp53*_tmp81
    _tmp83 = _tmp48*_tmp75
    _tmp84 = _tmp18*_tmp79
    _tmp85 = _tmp69*_tmp71
    _tmp86 = _tmp17*_tmp75
    _tmp87 = _tmp17*_tmp83
    _tmp88 = _tmp51*_tmp85
    _tmp89 = _tmp50*_tmp80
    _tmp90 = _tmp30*_tmp31
    _tmp91 = _tmp24*_tmp90
    _tmp92 = (83427634273/2500000000000)*_tmp91
    _tmp93 = _tmp8*_tmp9
    _tmp94 = _tmp0*_tmp2
    _tmp95 = _tmp17*_tmp18
    _tmp96 = _tmp61*_tmp80
    _tmp97 = _tmp61*_tmp85
    _tmp98 = _tmp61*_tmp86
    _tmp99 = (83427634273/1250000000000)*_tmp58
    _tmp100 = _tmp87*_tmp99
    _tmp101 = _tmp88*_tmp99
    _tmp102 = _tmp89*_tmp99
    _tmp103 = (83427634273/1250000000000)*_tmp53
    _tmp104 = (83427634273/1250000000000)*_tmp91
    _tmp105 = _tmp104*_tmp48
    _tmp106 = _tmp104*_tmp51
    _tmp107 = _tmp104*_tmp50
    _tmp108 = (83427634273/625000000000)*_tmp91
    _tmp109 = _tmp108*_tmp50
    _tmp110 = _tmp54*_tmp58
    _tmp141 = _tmp110 - _tmp54
    _tmp112 = _tmp2*_tmp9
    _tmp113 = _tmp112*_tmp18
    _tmp114 = (7764815301/4000000000000)*_tmp17
    _tmp115 = _tmp74*_tmp8
    _tmp116 = _tmp112*_tmp17
    _tmp117 = (83427634273/5000000000000)*_tmp25
    _tmp118 = _tmp117*_tmp24
    _tmp119 = _tmp18*_tmp67
    _tmp120 = _tmp0*_tmp69
    _tmp121 = _tmp117*_tmp90
    _tmp122 = _tmp121*_tmp17
    _tmp123 = _tmp24*_tmp25*_tmp59
    _tmp142 = _tmp121 - 7764815301/4000000000000
    _tmp143 = _tmp67 + _tmp79
    _tmp144 = _tmp119 + _tmp120 + _tmp84
    _tmp145 = -_tmp116 + _tmp144
    _tmp124 = _tmp113*_tmp142 - _tmp114*_tmp143 - _tmp115*_tmp142 + _tmp118*_tmp145 + _tmp122*_tmp143 - _tmp123*_tmp145
    _tmp125 = _tmp124 + (61714095293/800000000000)*_tmp67 + (61714095293/800000000000)*_tmp79
    _tmp126 = _tmp125 + (3267993671/8000000000)*_tmp2
    _tmp127 = (1182782365727/5000000000000)*_tmp17
    _tmp128 = _tmp17*_tmp59
    _tmp129 = (83427634273/5000000000000)*_tmp91
    _tmp146 = _tmp59 + 1182782365727/5000000000000
    _tmp130 = _tmp113*_tmp146 - _tmp115*_tmp146 + _tmp127*_tmp143 + _tmp128*_tmp143 + _tmp129*_tmp145
    _tmp131 = (85682365727/5000000000000)*_tmp25*(-_tmp144 + _tmp17*_tmp2*_tmp9)
    _tmp132 = -_tmp141 + _tmp59
    _tmp133 = _tmp132 + _tmp49
    _tmp134 = _tmp133 - 1707005575809/2000000000000
    _tmp135 = (60468099/8000000000)*_tmp69 + (60468099/8000000000)*_tmp71
    _tmp136 = -_tmp134 - _tmp135 + (1087156307/1600000000)*_tmp8
    _tmp137 = _tmp132 + (5580849843/800000000000)*_tmp17 - 1031403344919/4000000000000
    _tmp138 = -_tmp135 - _tmp137
    _tmp139 = (85682365727/5000000000000)*_tmp24
    _ne1 = -2717/20000*(shoulder_pan_dot*shoulder_pan_dot)
    _tmp5 = (_tmp1*_tmp1)
    _tmp4 = -58751/25000*_tmp3
    _tmp6 = -21178327591/100000000000*_tmp3
    _tmp7 = -1197/10000*_tmp3 + (17/40)*shoulder_lift_dot
    _tmp10 = -_tmp1*_tmp8 + _tmp3*_tmp9
    _tmp11 = -_tmp1*_tmp9 - _tmp3*_tmp8
    _ne4 = _tmp3*shoulder_lift_dot
    _ne5 = -_tmp1*shoulder_lift_dot
    _ne6 = -_tmp0*g
    _ne7 = -_tmp2*g
    _ne8 = (8393/1000)*_ne6 - _tmp1*_tmp4
    _ne9 = (8393/1000)*_ne1 - 58751/25000*_ne4 + _tmp4*shoulder_lift_dot
    _ne10 = (8393/1000)*_ne7 - 58751/25000*_tmp5 - 58751/25000*(shoulder_lift_dot*shoulder_lift_dot)
    _ne11 = (22689067591/100000000000)*_ne4 - 7/25*_ne9 - _tmp6*shoulder_lift_dot
    _ne12 = (7/25)*_ne8 - _tmp1*_tmp6
    _ne13 = (75537/5000000)*_ne5
    _ne14 = (1197/10000)*_ne5 + _ne6 - _tmp1*(-17/40*_tmp3 - 1197/10000*shoulder_lift_dot)
    _ne15 = _ne1 - 17/40*_ne4 - _tmp3*_tmp7 + (1197/10000)*_tmp5
    _ne16 = -1197/10000*_ne4 + _ne7 - 17/40*_tmp5 - _tmp7*shoulder_lift_dot
    _tmp13 = (_tmp10*_tmp10)
    _ne18 = elbow_dot + shoulder_lift_dot
    _tmp14 = (_ne18*_ne18)
    _tmp12 = (91/160)*_tmp11
    _tmp15 = (11337078389/250000000000)*_tmp11
    _tmp16 = (1569/4000)*_tmp11
    _tmp19 = -_tmp10*_tmp17 - _tmp11*_tmp18
    _tmp20 = _tmp10*_tmp18 - _tmp11*_tmp17
    _ne20 = _ne4*_tmp8 - _ne5*_tmp9 - _tmp11*elbow_dot
    _ne21 = _ne4*_tmp9 + _ne5*_tmp8 + _tmp10*elbow_dot
    _ne22 = _ne14*_tmp8 - _ne16*_tmp9
    _ne23 = _ne14*_tmp9 + _ne16*_tmp8
    _ne24 = (91/40)*_ne22 + _tmp10*_tmp12
    _ne25 = (91/40)*_ne15 + _ne18*_tmp12 - 91/160*_ne20
    _ne26 = (91/40)*_ne23 - 91/160*_tmp13 - 91/160*_tmp14
    _ne27 = -_ne18*_tmp15 + (12360828389/250000000000)*_ne20 - 1/4*_ne25
    _ne28 = (1/4)*_ne24 + _tmp10*_tmp15
    _ne29 = (819/200000)*_ne21
    _ne30 = _ne22 + _tmp10*_tmp16
    _ne31 = _ne15 + _ne18*_tmp16 - 1569/4000*_ne20
    _ne32 = _ne23 - 1569/4000*_tmp13 - 1569/4000*_tmp14
    _ne34 = _ne18 + wrist_1_dot
    _tmp23 = (93/1000)*_ne34
    _tmp26 = _ne34*_tmp25 + _tmp19*_tmp24
    _tmp27 = _ne34*_tmp24 - _tmp19*_tmp25
    _tmp21 = (108247244469/1000000000000)*_tmp20
    _ne36 = -_ne20*_tmp17 - _ne21*_tmp18 - _tmp20*wrist_1_dot
    _ne37 = _ne20*_tmp18 - _ne21*_tmp17 + _tmp19*wrist_1_dot
    _tmp22 = (10971/50000)*_ne37
    _ne38 = -_ne30*_tmp17 - _ne32*_tmp18
    _ne39 = _ne30*_tmp18 - _ne32*_tmp17
    _ne40 = (1219/1000)*_ne38
    _ne41 = (1219/1000)*_ne31
    _ne42 = (1219/1000)*_ne39
    _ne43 = _ne34*_tmp21 + (111172755531/1000000000000)*_ne36
    _ne44 = -_tmp19*_tmp21
    _ne46 = -93/1000*_ne37 + _ne38 + _tmp19*_tmp23
    _ne47 = _ne31 - 93/1000*(_tmp19*_tmp19) - 93/1000*(_tmp20*_tmp20)
    _ne48 = (93/1000)*_ne36 + _ne39 + _tmp20*_tmp23
    _ne51 = _tmp20 + wrist_2_dot
    _tmp28 = (108247244469/1000000000000)*_ne51
    _tmp29 = (1893/20000)*_ne51
    _tmp32 = -_ne51*_tmp31 + _tmp26*_tmp30
    _tmp33 = _ne51*_tmp30 + _tmp26*_tmp31
    _ne52 = _ne36*_tmp24 + _tmp27*wrist_2_dot
    _ne53 = -_ne36*_tmp25 - _tmp26*wrist_2_dot
    _ne54 = _ne46*_tmp24 + _ne47*_tmp25
    _ne55 = -_ne46*_tmp25 + _ne47*_tmp24
    _ne56 = (1219/1000)*_ne54
    _ne57 = (1219/1000)*_ne55
    _ne58 = (1219/1000)*_ne48
    _ne59 = (111172755531/1000000000000)*_ne52 + _tmp27*_tmp28
    _ne60 = (111172755531/1000000000000)*_ne53 - _tmp26*_tmp28
    _ne62 = (1893/20000)*_ne53 + _ne54 + _tmp26*_tmp29
    _ne63 = -1893/20000*_ne52 + _ne55 + _tmp27*_tmp29
    _ne64 = _ne48 - 1893/20000*(_tmp26*_tmp26) - 1893/20000*(_tmp27*_tmp27)
    _ne66 = _tmp27 + wrist_3_dot
    _tmp34 = (83427634273/5000000000000)*_tmp33
    _ne68 = -_ne37*_tmp31 + _ne52*_tmp30 - _tmp33*wrist_3_dot
    _ne69 = _ne37*_tmp30 + _ne52*_tmp31 + _tmp32*wrist_3_dot
    _ne70 = _ne62*_tmp30 - _ne64*_tmp31
    _ne71 = _ne62*_tmp31 + _ne64*_tmp30
    _ne72 = (1879/10000)*_ne70
    _tmp35 = _ne72*_tmp30
    _ne73 = (1879/10000)*_ne63
    _ne74 = (1879/10000)*_ne71
    _tmp36 = _ne74*_tmp31
    _ne75 = _ne66*_tmp34 + (85682365727/5000000000000)*_ne68
    _ne76 = (85682365727/5000000000000)*_ne53 - _tmp32*_tmp34
    _ne77 = (16911/500000)*_ne69
    _ne78 = _ne56 + _tmp35 + _tmp36
    _tmp37 = _ne78*_tmp24
    _ne79 = _ne57 + _ne73
    _tmp38 = _ne79*_tmp25
    _ne80 = _ne58 - _ne72*_tmp31 + _ne74*_tmp30
    _ne81 = _ne59 - 1893/20000*_ne73 + _ne75*_tmp30 + _ne77*_tmp31
    _ne82 = _ne60 + _ne76 + (1893/20000)*_tmp35 + (1893/20000)*_tmp36
    _ne83 = -_ne75*_tmp31 + _ne77*_tmp30 + _tmp22
    _ne84 = _ne40 + _tmp37 - _tmp38
    _ne85 = _ne41 + _ne78*_tmp25 + _ne79*_tmp24
    _ne86 = _ne42 + _ne80
    _ne87 = _ne43 + (93/1000)*_ne80 + _ne81*_tmp24 - _ne82*_tmp25
    _ne88 = _ne44 + _ne81*_tmp25 + _ne82*_tmp24
    _ne89 = _ne83 + _tmp22 - 93/1000*_tmp37 + (93/1000)*_tmp38
    _ne90 = _ne84*_tmp18 + _ne86*_tmp17
    _ne91 = -_ne84*_tmp17 + _ne86*_tmp18
    _ne92 = _ne87*_tmp18 + _ne89*_tmp17
    _ne93 = -_ne87*_tmp17 + _ne89*_tmp18
    _ne94 = _ne24 + _ne91
    _tmp39 = _ne94*_tmp8
    _tmp42 = _ne94*_tmp9
    _ne95 = _ne25 + _ne85
    _ne96 = _ne26 - _ne90
    _tmp40 = _ne96*_tmp9
    _tmp41 = _ne96*_tmp8
    _ne97 = _ne27 - 1569/4000*_ne85 + _ne93
    _ne98 = _ne28 + _ne88 + (1569/4000)*_ne91
    _ne99 = _ne29 - _ne92
    _ne100 = _ne8 + _tmp39 + _tmp40
    _ne102 = _ne10 + _tmp41 - _tmp42
    _ne103 = _ne11 - 17/40*_ne95 + _ne97*_tmp8 + _ne99*_tmp9 - 1197/10000*_tmp41 + (1197/10000)*_tmp42
    _ne104 = _ne12 + _ne98 + (17/40)*_tmp39 + (17/40)*_tmp40
    _ne105 = _ne13 - _ne97*_tmp9 + _ne99*_tmp8 + (1197/10000)*_tmp39 + (1197/10000)*_tmp40
    _ne107 = -_ne100*_tmp2 + _ne102*_tmp0
    _ne108 = _ne103*_tmp0 + _ne105*_tmp2
    _ne112 = -2717/20000*_ne107 - _ne108
    _tmp148 = _tmp94 + _tmp95
    _tmp149 = _tmp66 - 753491575809/1000000000000
    _tmp151 = -_tmp49 + _tmp52 - _tmp59 - _tmp77
    _tmp152 = _tmp70 + _tmp72 - 1087156307/800000000*_tmp8
    _Mr_0_0 = -60468099/4000000000*_tmp0*_tmp84 - _tmp100 - _tmp101 - _tmp102 + _tmp103*(_tmp87 + _tmp88 + _tmp89) + _tmp105*_tmp148 + _tmp106*(_tmp93 + _tmp95) + _tmp107*(_tmp93 + _tmp94) - _tmp141 + _tmp149*_tmp80 + _tmp17*(_tmp108*_tmp67*_tmp84 + (60468099/4000000000)*_tmp68) + _tmp48*(-_tmp109*_tmp94 - _tmp151 - 753491575809/2000000000000) - _tmp49 + _tmp50*(_tmp59 + 859244655081/4000000000000) + _tmp51*(-_tmp109*_tmp93 - _tmp151 - _tmp152 - 5580849843/200000000000*_tmp73 + 2756547501011/2000000000000) + _tmp53*(-_tmp100 - _tmp101 - _tmp102 - _tmp62 - _tmp64 - _tmp65 + _tmp96 + _tmp97 + _tmp98) - _tmp55 - _tmp56 - _tmp57 + _tmp58*(_tmp55 + _tmp56 + _tmp57 + _tmp81 + _tmp82) + _tmp60*(-_tmp108*_tmp95 - _tmp149 + _tmp76) - _tmp62 - _tmp64 - _tmp65 - 1087156307/800000000*_tmp68 + (5580849843/400000000000)*_tmp73 + (5580849843/400000000000)*_tmp75 - _tmp76*(_tmp80 + _tmp85 + _tmp86) + (859244655081/1000000000000)*_tmp78 - _tmp82 - 5580849843/200000000000*_tmp83 + (859244655081/2000000000000)*_tmp85 + (859244655081/2000000000000)*_tmp86 - 859244655081/1000000000000*_tmp87 - 859244655081/1000000000000*_tmp88 - 859244655081/1000000000000*_tmp89 - _tmp92*(_tmp148 + _tmp93) + _tmp96 + _tmp97 + _tmp98 + 20623041469853/20000000000000
    _Mr_1_1 = -_tmp133 - _tmp152 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp134
    _Mr_3_2 = -_tmp137
    _Mr_3_3 = _tmp141 - _tmp59 + 1031403344919/4000000000000
    _rhs_0_0 = _tau[0] - _ne112
    _rhs_1_0 = _tau[1] - _ne104
    _rhs_2_0 = _tau[2] - _ne98
    _rhs_3_0 = _tau[3] - _ne88
    _rhs_4_0 = _tau[4] - _ne83
    _rhs_5_0 = _tau[5] - _ne76
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp126*_id0
    _l2_0 = _tmp125*_id0
    _l3_0 = _tmp124*_id0
    _l4_0 = _tmp130*_id0
    _l5_0 = _tmp131*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp126
    _id1 = 1.0/_d1
    _w2_1 = _tmp136 - _l2_0*_tmp126
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp138 - _l3_0*_tmp126
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp121 - _l4_0*_tmp126
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp139 - _l5_0*_tmp126
    _l5_1 = _w5_1*_id1
    _d2 = _Mr_2_2 - _l2_0*_tmp125 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp125 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp121 - _l4_0*_tmp125 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _tmp139 - _l5_0*_tmp125 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _Mr_3_3 - _l3_0*_tmp124 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _tmp121 - _l4_0*_tmp124 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _tmp139 - _l5_0*_tmp124 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _tmp146 - _l4_0*_tmp130 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _w5_4 = -_l5_0*_tmp130 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_tmp131 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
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
    _tmp0 = np.cos(shoulder_lift)
    _tmp1 = _tmp0*shoulder_pan_dot
    _tmp2 = np.sin(shoulder_lift)
    _tmp3 = _tmp2*shoulder_pan_dot
    _tmp8 = np.cos(elbow)
    _tmp9 = np.sin(elbow)
    _tmp17 = np.sin(wrist_1)
    _tmp18 = np.cos(wrist_1)
    _tmp24 = np.cos(wrist_2)
    _tmp25 = np.sin(wrist_2)
    _tmp30 = np.cos(wrist_3)
    _tmp31 = np.sin(wrist_3)
    _tmp48 = _tmp8**2
    _tmp49 = (5580849843/400000000000)*_tmp17
    _tmp50 = _tmp18**2
    _tmp51 = _tmp0**2
    _tmp52 = (859244655081/2000000000000)*_tmp50
    _tmp53 = _tmp24**2
    _tmp54 = (83427634273/5000000000000)*_tmp53
    _tmp55 = _tmp48*_tmp54
    _tmp56 = _tmp51*_tmp54
    _tmp57 = _tmp50*_tmp54
    _tmp58 = _tmp30**2
    _tmp59 = (83427634273/5000000000000)*_tmp58
    _tmp60 = _tmp48*_tmp51
    _tmp61 = (83427634273/2500000000000)*_tmp58
    _tmp62 = _tmp60*_tmp61
    _tmp63 = _tmp50*_tmp61
    _tmp64 = _tmp48*_tmp63
    _tmp65 = _tmp51*_tmp63
    _tmp66 = (5580849843/200000000000)*_tmp17
    _tmp67 = _tmp0*_tmp9
    _tmp68 = _tmp2*_tmp67
    _tmp69 = _tmp17*_tmp8
    _tmp70 = (60468099/4000000000)*_tmp69
    _tmp71 = _tmp18*_tmp9
    _tmp72 = (60468099/4000000000)*_tmp71
    _tmp73 = _tmp71*_tmp8
    _tmp74 = _tmp0*_tmp18
    _tmp75 = _tmp2*_tmp74
    _tmp76 = (83427634273/2500000000000)*_tmp53
    _tmp77 = _tmp50*_tmp76
    _tmp78 = _tmp50*_tmp60
    _tmp79 = _tmp2*_tmp8
    _tmp80 = _tmp67*_tmp79
    _tmp81 = (83427634273/1250000000000)*_tmp78
    _tmp82 = _tmp53*_tmp81
    _tmp83 = _tmp48*_tmp75
    _tmp84 = _tmp18*_tmp79
    _tmp85 = _tmp69*_tmp71
    _tmp86 = _tmp17*_tmp75
    _tmp87 = _tmp17*_tmp83
    _tmp88 = _tmp51*_tmp85
    _tmp89 = _tmp50*_tmp80
    _tmp90 = _tmp30*_tmp31
    _tmp91 = _tmp24*_tmp90
    _tmp92 = (83427634273/2500000000000)*_tmp91
    _tmp93 = _tmp8*_tmp9
    _tmp94 = _tmp0*_tmp2
    _tmp95 = _tmp17*_tmp18
    _tmp96 = _tmp61*_tmp80
    _tmp97 = _tmp61*_tmp85
    _tmp98 = _tmp61*_tmp86
    _tmp99 = (83427634273/1250000000000)*_tmp58
    _tmp100 = _tmp87*_tmp99
    _tmp101 = _tmp88*_tmp99
    _tmp102 = _tmp89*_tmp99
    _tmp103 = (83427634273/1250000000000)*_tmp53
    _tmp104 = (83427634273/1250000000000)*_tmp91
    _tmp105 = _tmp104*_tmp48
    _tmp106 = _tmp104*_tmp51
    _tmp107 = _tmp104*_tmp50
    _tmp108 = (83427634273/625000000000)*_tmp91
    _tmp109 = _tmp108*_tmp50
    _tmp110 = _tmp54*_tmp58
    _tmp141 = _tmp110 - _tmp54
    _tmp112 = _tmp2*_tmp9
    _tmp113 = _tmp112*_tmp18
    _tmp114 = (7764815301/4000000000000)*_tmp17
    _tmp115 = _tmp74*_tmp8
    _tmp116 = _tmp112*_tmp17
    _tmp117 = (83427634273/5000000000000)*_tmp25
    _tmp118 = _tmp117*_tmp24
    _tmp119 = _tmp18*_tmp67
    _tmp120 = _tmp0*_tmp69
    _tmp121 = _tmp117*_tmp90
    _tmp122 = _tmp121*_tmp17
    _tmp123 = _tmp24*_tmp25*_tmp59
    _tmp142 = _tmp121 - 7764815301/4000000000000
    _tmp143 = _tmp67 + _tmp79
    _tmp144 = _tmp119 + _tmp120 + _tmp84
    _tmp145 = -_tmp116 + _tmp144
    _tmp124 = _tmp113*_tmp142 - _tmp114*_tmp143 - _tmp115*_tmp142 + _tmp118*_tmp145 + _tmp122*_tmp143 - _tmp123*_tmp145
    _tmp125 = _tmp124 + (61714095293/800000000000)*_tmp67 + (61714095293/800000000000)*_tmp79
    _tmp126 = _tmp125 + (3267993671/8000000000)*_tmp2
    _tmp127 = (1182782365727/5000000000000)*_tmp17
    _tmp128 = _tmp17*_tmp59
    _tmp129 = (83427634273/5000000000000)*_tmp91
    _tmp146 = _tmp59 + 1182782365727/5000000000000
    _tmp130 = _tmp113*_tmp146 - _tmp115*_tmp146 + _tmp127*_tmp143 + _tmp128*_tmp143 + _tmp129*_tmp145
    _tmp131 = (85682365727/5000000000000)*_tmp25*(-_tmp144 + _tmp17*_tmp2*_tmp9)
    _tmp132 = -_tmp141 + _tmp59
    _tmp133 = _tmp132 + _tmp49
    _tmp134 = _tmp133 - 1707005575809/2000000000000
    _tmp135 = (60468099/8000000000)*_tmp69 + (60468099/8000000000)*_tmp71
    _tmp136 = -_tmp134 - _tmp135 + (1087156307/1600000000)*_tmp8
    _tmp137 = _tmp132 + (5580849843/800000000000)*_tmp17 - 1031403344919/4000000000000
    _tmp138 = -_tmp135 - _tmp137
    _tmp139 = (85682365727/5000000000000)*_tmp24
    _ne1 = -2717/20000*shoulder_pan_dot**2
    _tmp5 = _tmp1**2
    _tmp4 = -58751/25000*_tmp3
    _tmp6 = -21178327591/100000000000*_tmp3
    _tmp7 = -1197/10000*_tmp3 + (17/40)*shoulder_lift_dot
    _tmp10 = -_tmp1*_tmp8 + _tmp3*_tmp9
    _tmp11 = -_tmp1*_tmp9 - _tmp3*_tmp8
    _ne4 = _tmp3*shoulder_lift_dot
    _ne5 = -_tmp1*shoulder_lift_dot
    _ne6 = -_tmp0*g
    _ne7 = -_tmp2*g
    _ne8 = (8393/1000)*_ne6 - _tmp1*_tmp4
    _ne9 = (8393/1000)*_ne1 - 58751/25000*_ne4 + _tmp4*shoulder_lift_dot
    _ne10 = (8393/1000)*_ne7 - 58751/25000*_tmp5 - 58751/25000*shoulder_lift_dot**2
    _ne11 = (22689067591/100000000000)*_ne4 - 7/25*_ne9 - _tmp6*shoulder_lift_dot
    _ne12 = (7/25)*_ne8 - _tmp1*_tmp6
    _ne13 = (75537/5000000)*_ne5
    _ne14 = (1197/10000)*_ne5 + _ne6 - _tmp1*(-17/40*_tmp3 - 1197/10000*shoulder_lift_dot)
    _ne15 = _ne1 - 17/40*_ne4 - _tmp3*_tmp7 + (1197/10000)*_tmp5
    _ne16 = -1197/10000*_ne4 + _ne7 - 17/40*_tmp5 - _tmp7*shoulder_lift_dot
    _tmp13 = _tmp10**2
    _ne18 = elbow_dot + shoulder_lift_dot
    _tmp14 = _ne18**2
    _tmp12 = (91/160)*_tmp11
    _tmp15 = (11337078389/250000000000)*_tmp11
    _tmp16 = (1569/4000)*_tmp11
    _tmp19 = -_tmp10*_tmp17 - _tmp11*_tmp18
    _tmp20 = _tmp10*_tmp18 - _tmp11*_tmp17
    _ne20 = _ne4*_tmp8 - _ne5*_tmp9 - _tmp11*elbow_dot
    _ne21 = _ne4*_tmp9 + _ne5*_tmp8 + _tmp10*elbow_dot
    _ne22 = _ne14*_tmp8 - _ne16*_tmp9
    _ne23 = _ne14*_tmp9 + _ne16*_tmp8
    _ne24 = (91/40)*_ne22 + _tmp10*_tmp12
    _ne25 = (91/40)*_ne15 + _ne18*_tmp12 - 91/160*_ne20
    _ne26 = (91/40)*_ne23 - 91/160*_tmp13 - 91/160*_tmp14
    _ne27 = -_ne18*_tmp15 + (12360828389/250000000000)*_ne20 - 1/4*_ne25
    _ne28 = (1/4)*_ne24 + _tmp10*_tmp15
    _ne29 = (819/200000)*_ne21
    _ne30 = _ne22 + _tmp10*_tmp16
    _ne31 = _ne15 + _ne18*_tmp16 - 1569/4000*_ne20
    _ne32 = _ne23 - 1569/4000*_tmp13 - 1569/4000*_tmp14
    _ne34 = _ne18 + wrist_1_dot
    _tmp23 = (93/1000)*_ne34
    _tmp26 = _ne34*_tmp25 + _tmp19*_tmp24
    _tmp27 = _ne34*_tmp24 - _tmp19*_tmp25
    _tmp21 = (108247244469/1000000000000)*_tmp20
    _ne36 = -_ne20*_tmp17 - _ne21*_tmp18 - _tmp20*wrist_1_dot
    _ne37 = _ne20*_tmp18 - _ne21*_tmp17 + _tmp19*wrist_1_dot
    _tmp22 = (10971/50000)*_ne37
    _ne38 = -_ne30*_tmp17 - _ne32*_tmp18
    _ne39 = _ne30*_tmp18 - _ne32*_tmp17
    _ne40 = (1219/1000)*_ne38
    _ne41 = (1219/1000)*_ne31
    _ne42 = (1219/1000)*_ne39
    _ne43 = _ne34*_tmp21 + (111172755531/1000000000000)*_ne36
    _ne44 = -_tmp19*_tmp21
    _ne46 = -93/1000*_ne37 + _ne38 + _tmp19*_tmp23
    _ne47 = _ne31 - 93/1000*_tmp19**2 - 93/1000*_tmp20**2
    _ne48 = (93/1000)*_ne36 + _ne39 + _tmp20*_tmp23
    _ne51 = _tmp20 + wrist_2_dot
    _tmp28 = (108247244469/1000000000000)*_ne51
    _tmp29 = (1893/20000)*_ne51
    _tmp32 = -_ne51*_tmp31 + _tmp26*_tmp30
    _tmp33 = _ne51*_tmp30 + _tmp26*_tmp31
    _ne52 = _ne36*_tmp24 + _tmp27*wrist_2_dot
    _ne53 = -_ne36*_tmp25 - _tmp26*wrist_2_dot
    _ne54 = _ne46*_tmp24 + _ne47*_tmp25
    _ne55 = -_ne46*_tmp25 + _ne47*_tmp24
    _ne56 = (1219/1000)*_ne54
    _ne57 = (1219/1000)*_ne55
    _ne58 = (1219/1000)*_ne48
    _ne59 = (111172755531/1000000000000)*_ne52 + _tmp27*_tmp28
    _ne60 = (111172755531/1000000000000)*_ne53 - _tmp26*_tmp28
    _ne62 = (1893/20000)*_ne53 + _ne54 + _tmp26*_tmp29
    _ne63 = -1893/20000*_ne52 + _ne55 + _tmp27*_tmp29
    _ne64 = _ne48 - 1893/20000*_tmp26**2 - 1893/20000*_tmp27**2
    _ne66 = _tmp27 + wrist_3_dot
    _tmp34 = (83427634273/5000000000000)*_tmp33
    _ne68 = -_ne37*_tmp31 + _ne52*_tmp30 - _tmp33*wrist_3_dot
    _ne69 = _ne37*_tmp30 + _ne52*_tmp31 + _tmp32*wrist_3_dot
    _ne70 = _ne62*_tmp30 - _ne64*_tmp31
    _ne71 = _ne62*_tmp31 + _ne64*_tmp30
    _ne72 = (1879/10000)*_ne70
    _tmp35 = _ne72*_tmp30
    _ne73 = (1879/10000)*_ne63
    _ne74 = (1879/10000)*_ne71
    _tmp36 = _ne74*_tmp31
    _ne75 = _ne66*_tmp34 + (85682365727/5000000000000)*_ne68
    _ne76 = (85682365727/5000000000000)*_ne53 - _tmp32*_tmp34
    _ne77 = (16911/500000)*_ne69
    _ne78 = _ne56 + _tmp35 + _tmp36
    _tmp37 = _ne78*_tmp24
    _ne79 = _ne57 + _ne73
    _tmp38 = _ne79*_tmp25
    _ne80 = _ne58 - _ne72*_tmp31 + _ne74*_tmp30
    _ne81 = _ne59 - 1893/20000*_ne73 + _ne75*_tmp30 + _ne77*_tmp31
    _ne82 = _ne60 + _ne76 + (1893/20000)*_tmp35 + (1893/20000)*_tmp36
    _ne83 = -_ne75*_tmp31 + _ne77*_tmp30 + _tmp22
    _ne84 = _ne40 + _tmp37 - _tmp38
    _ne85 = _ne41 + _ne78*_tmp25 + _ne79*_tmp24
    _ne86 = _ne42 + _ne80
    _ne87 = _ne43 + (93/1000)*_ne80 + _ne81*_tmp24 - _ne82*_tmp25
    _ne88 = _ne44 + _ne81*_tmp25 + _ne82*_tmp24
    _ne89 = _ne83 + _tmp22 - 93/1000*_tmp37 + (93/1000)*_tmp38
    _ne90 = _ne84*_tmp18 + _ne86*_tmp17
    _ne91 = -_ne84*_tmp17 + _ne86*_tmp18
    _ne92 = _ne87*_tmp18 + _ne89*_tmp17
    _ne93 = -_ne87*_tmp17 + _ne89*_tmp18
    _ne94 = _ne24 + _ne91
    _tmp39 = _ne94*_tmp8
    _tmp42 = _ne94*_tmp9
    _ne95 = _ne25 + _ne85
    _ne96 = _ne26 - _ne90
    _tmp40 = _ne96*_tmp9
    _tmp41 = _ne96*_tmp8
    _ne97 = _ne27 - 1569/4000*_ne85 + _ne93
    _ne98 = _ne28 + _ne88 + (1569/4000)*_ne91
    _ne99 = _ne29 - _ne92
    _ne100 = _ne8 + _tmp39 + _tmp40
    _ne102 = _ne10 + _tmp41 - _tmp42
    _ne103 = _ne11 - 17/40*_ne95 + _ne97*_tmp8 + _ne99*_tmp9 - 1197/10000*_tmp41 + (1197/10000)*_tmp42
    _ne104 = _ne12 + _ne98 + (17/40)*_tmp39 + (17/40)*_tmp40
    _ne105 = _ne13 - _ne97*_tmp9 + _ne99*_tmp8 + (1197/10000)*_tmp39 + (1197/10000)*_tmp40
    _ne107 = -_ne100*_tmp2 + _ne102*_tmp0
    _ne108 = _ne103*_tmp0 + _ne105*_tmp2
    _ne112 = -2717/20000*_ne107 - _ne108
    _tmp148 = _tmp94 + _tmp95
    _tmp149 = _tmp66 - 753491575809/1000000000000
    _tmp151 = -_tmp49 + _tmp52 - _tmp59 - _tmp77
    _tmp152 = _tmp70 + _tmp72 - 1087156307/800000000*_tmp8
    _Mr_0_0 = -60468099/4000000000*_tmp0*_tmp84 - _tmp100 - _tmp101 - _tmp102 + _tmp103*(_tmp87 + _tmp88 + _tmp89) + _tmp105*_tmp148 + _tmp106*(_tmp93 + _tmp95) + _tmp107*(_tmp93 + _tmp94) - _tmp141 + _tmp149*_tmp80 + _tmp17*(_tmp108*_tmp67*_tmp84 + (60468099/4000000000)*_tmp68) + _tmp48*(-_tmp109*_tmp94 - _tmp151 - 753491575809/2000000000000) - _tmp49 + _tmp50*(_tmp59 + 859244655081/4000000000000) + _tmp51*(-_tmp109*_tmp93 - _tmp151 - _tmp152 - 5580849843/200000000000*_tmp73 + 2756547501011/2000000000000) + _tmp53*(-_tmp100 - _tmp101 - _tmp102 - _tmp62 - _tmp64 - _tmp65 + _tmp96 + _tmp97 + _tmp98) - _tmp55 - _tmp56 - _tmp57 + _tmp58*(_tmp55 + _tmp56 + _tmp57 + _tmp81 + _tmp82) + _tmp60*(-_tmp108*_tmp95 - _tmp149 + _tmp76) - _tmp62 - _tmp64 - _tmp65 - 1087156307/800000000*_tmp68 + (5580849843/400000000000)*_tmp73 + (5580849843/400000000000)*_tmp75 - _tmp76*(_tmp80 + _tmp85 + _tmp86) + (859244655081/1000000000000)*_tmp78 - _tmp82 - 5580849843/200000000000*_tmp83 + (859244655081/2000000000000)*_tmp85 + (859244655081/2000000000000)*_tmp86 - 859244655081/1000000000000*_tmp87 - 859244655081/1000000000000*_tmp88 - 859244655081/1000000000000*_tmp89 - _tmp92*(_tmp148 + _tmp93) + _tmp96 + _tmp97 + _tmp98 + 20623041469853/20000000000000
    _Mr_1_1 = -_tmp133 - _tmp152 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp134
    _Mr_3_2 = -_tmp137
    _Mr_3_3 = _tmp141 - _tmp59 + 1031403344919/4000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _rhs_0_0 = _tau[0] - _ne112
    _rhs_1_0 = _tau[1] - _ne104
    _rhs_2_0 = _tau[2] - _ne98
    _rhs_3_0 = _tau[3] - _ne88
    _rhs_4_0 = _tau[4] - _ne83
    _rhs_5_0 = _tau[5] - _ne76
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp126*_id0
    _l2_0 = _tmp125*_id0
    _l3_0 = _tmp124*_id0
    _l4_0 = _tmp130*_id0
    _l5_0 = _tmp131*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp126
    _id1 = 1.0/_d1
    _w2_1 = _tmp136 - _l2_0*_tmp126
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp138 - _l3_0*_tmp126
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp121 - _l4_0*_tmp126
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp139 - _l5_0*_tmp126
    _l5_1 = _w5_1*_id1
    _d2 = _Mr_2_2 - _l2_0*_tmp125 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp125 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp121 - _l4_0*_tmp125 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _tmp139 - _l5_0*_tmp125 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _Mr_3_3 - _l3_0*_tmp124 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _tmp121 - _l4_0*_tmp124 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _tmp139 - _l5_0*_tmp124 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _tmp146 - _l4_0*_tmp130 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _w5_4 = -_l5_0*_tmp130 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_tmp131 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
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

    Returns shape (..., 12). Operations after CSE: 759.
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
    _tmp256 = (1/200000000)*g
    _Mr_5_5 = 85682365727/5000000000000
    _k0 = 3556947 / 200000000 * g
    return (_tmp256, _Mr_5_5, _k0,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    g, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp256, _Mr_5_5, _k0, = _c[1]
    _tmp0 = math.cos(elbow)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = math.sin(wrist_1)
    _tmp3 = (5580849843/400000000000)*_tmp2
    _tmp4 = math.cos(wrist_1)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.cos(shoulder_lift)
    _tmp7 = (_tmp6*_tmp6)
    _tmp8 = (859244655081/2000000000000)*_tmp5
    _tmp9 = math.cos(wrist_2)
    _tmp10 = (_tmp9*_tmp9)
    _tmp11 = (83427634273/5000000000000)*_tmp10
    _tmp12 = _tmp1*_tmp11
    _tmp13 = _tmp11*_tmp7
    _tmp14 = _tmp11*_tmp5
    _tmp15 = math.cos(wrist_3)
    _tmp16 = (_tmp15*_tmp15)
    _tmp17 = (83427634273/5000000000000)*_tmp16
    _tmp18 = _tmp1*_tmp7
    _tmp19 = (83427634273/2500000000000)*_tmp16
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp19*_tmp5
    _tmp22 = _tmp1*_tmp21
    _tmp23 = _tmp21*_tmp7
    _tmp24 = (5580849843/200000000000)*_tmp2
    _tmp25 = math.sin(shoulder_lift)
    _tmp26 = math.sin(elbow)
    _tmp27 = _tmp26*_tmp6
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp0*_tmp2
    _tmp30 = (60468099/4000000000)*_tmp29
    _tmp31 = _tmp26*_tmp4
    _tmp32 = (60468099/4000000000)*_tmp31
    _tmp33 = _tmp0*_tmp31
    _tmp296 = _tmp25*_tmp6
    _tmp35 = (5580849843/400000000000)*_tmp4
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp296
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp297 = _tmp2*_tmp4
    _tmp47 = _tmp296*_tmp297
    _tmp48 = _tmp297*_tmp43
    _tmp49 = _tmp45*_tmp7
    _tmp50 = _tmp40*_tmp5
    _tmp298 = _tmp0*_tmp26
    _tmp52 = math.sin(wrist_3)
    _tmp299 = _tmp15*_tmp52
    _tmp54 = (83427634273/2500000000000)*_tmp299
    _tmp55 = _tmp296*_tmp9
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp47
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp48*_tmp59
    _tmp61 = _tmp49*_tmp59
    _tmp62 = _tmp50*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = _tmp296*_tmp299
    _tmp65 = _tmp1*_tmp9
    _tmp66 = (83427634273/1250000000000)*_tmp65
    _tmp67 = _tmp297*_tmp299
    _tmp68 = _tmp298*_tmp299
    _tmp69 = _tmp7*_tmp9
    _tmp70 = (83427634273/1250000000000)*_tmp69
    _tmp71 = _tmp5*_tmp9
    _tmp72 = (83427634273/1250000000000)*_tmp71
    _tmp73 = _tmp299*_tmp7
    _tmp74 = _tmp65*_tmp73
    _tmp75 = _tmp299*_tmp5
    _tmp76 = _tmp69*_tmp75
    _tmp77 = _tmp2*_tmp27
    _tmp78 = _tmp44*_tmp77
    _tmp79 = _tmp11*_tmp16
    _tmp300 = _tmp11 - _tmp79
    _tmp301 = _tmp25*_tmp26
    _tmp82 = (7764815301/4000000000000)*_tmp4
    _tmp83 = (7764815301/4000000000000)*_tmp2
    _tmp84 = _tmp0*_tmp6
    _tmp85 = _tmp2*_tmp301
    _tmp86 = math.sin(wrist_2)
    _tmp87 = _tmp86*_tmp9
    _tmp88 = (83427634273/5000000000000)*_tmp87
    _tmp89 = _tmp27*_tmp4
    _tmp90 = _tmp29*_tmp6
    _tmp91 = (83427634273/5000000000000)*_tmp299
    _tmp92 = _tmp86*_tmp91
    _tmp93 = _tmp4*_tmp92
    _tmp94 = _tmp2*_tmp39
    _tmp95 = _tmp17*_tmp87
    _tmp302 = _tmp77 + _tmp94
    _tmp303 = _tmp27 + _tmp39
    _tmp304 = _tmp82 - _tmp93
    _tmp305 = _tmp44 + _tmp89 + _tmp90
    _tmp306 = _tmp305 - _tmp85
    _tmp96 = -_tmp301*_tmp304 + _tmp302*_tmp92 - _tmp303*_tmp83 + _tmp304*_tmp84 + _tmp306*_tmp88 - _tmp306*_tmp95
    _tmp97 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp96
    _tmp98 = (3267993671/8000000000)*_tmp25 + _tmp97
    _tmp99 = (1182782365727/5000000000000)*_tmp4
    _tmp100 = (1182782365727/5000000000000)*_tmp2
    _tmp101 = _tmp17*_tmp4
    _tmp102 = _tmp17*_tmp2
    _tmp103 = _tmp9*_tmp91
    _tmp307 = _tmp301 - _tmp84
    _tmp104 = _tmp100*_tmp303 + _tmp101*_tmp307 + _tmp102*_tmp303 + _tmp103*_tmp306 + _tmp307*_tmp99
    _tmp308 = _tmp2*_tmp301
    _tmp105 = _tmp305 - _tmp308
    _tmp106 = -_tmp105*_tmp86
    _tmp107 = (85682365727/5000000000000)*_tmp106
    _tmp108 = _tmp17 + _tmp300
    _tmp109 = _tmp108 + _tmp3
    _tmp110 = _tmp109 - 1707005575809/2000000000000
    _tmp111 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp112 = (1087156307/1600000000)*_tmp0 - _tmp110 - _tmp111
    _tmp113 = _tmp108 + (5580849843/800000000000)*_tmp2 - 1031403344919/4000000000000
    _tmp114 = -_tmp111 - _tmp113
    _tmp115 = (85682365727/5000000000000)*_tmp9
    _tmp117 = _tmp91*(wrist_2_dot*wrist_2_dot)
    _tmp118 = _tmp86*elbow_dot
    _tmp119 = 1127365727.0*_tmp4
    _tmp120 = 1127365727.0*_tmp2
    _tmp121 = 83427634273.0*_tmp16
    _tmp122 = _tmp121*_tmp4
    _tmp123 = _tmp121*_tmp2
    _tmp124 = 83427634273.0*_tmp299
    _tmp125 = _tmp124*_tmp9
    _tmp126 = _tmp122*_tmp307 + _tmp123*_tmp303 + _tmp125*_tmp306
    _tmp127 = (1/2500000000000)*wrist_3_dot
    _tmp128 = _tmp127*(_tmp119*_tmp307 + _tmp120*_tmp303 + _tmp126)
    _tmp129 = _tmp128*_tmp86
    _tmp130 = 84555000000.0*_tmp9
    _tmp131 = _tmp124*_tmp4
    _tmp132 = _tmp131*_tmp301
    _tmp133 = _tmp124*_tmp77
    _tmp134 = _tmp124*_tmp94
    _tmp135 = _tmp131*_tmp84
    _tmp309 = _tmp16*_tmp9
    _tmp137 = 83427634273.0*_tmp309
    _tmp138 = _tmp137*_tmp85
    _tmp139 = _tmp137*_tmp89
    _tmp140 = _tmp137*_tmp44
    _tmp141 = _tmp137*_tmp90
    _tmp142 = (1/2500000000000)*wrist_2_dot
    _tmp143 = _tmp142*wrist_3_dot
    _tmp144 = _tmp121*_tmp85
    _tmp145 = _tmp121*_tmp90
    _tmp146 = _tmp121*_tmp44
    _tmp147 = _tmp121*_tmp89
    _tmp148 = 83427634273.0*_tmp10
    _tmp310 = -_tmp144 + _tmp145 + _tmp146 + _tmp147
    _tmp149 = -_tmp10*_tmp310 + _tmp148*_tmp306
    _tmp150 = _tmp142*(_tmp149 + _tmp310 + 549677365727.0*_tmp44 - 549677365727.0*_tmp85 + 549677365727.0*_tmp89 + 549677365727.0*_tmp90)
    _tmp151 = (1/10000000000000)*elbow_dot
    _tmp152 = 38824076505.0*_tmp89
    _tmp153 = 38824076505.0*_tmp44
    _tmp154 = 38824076505.0*_tmp90
    _tmp155 = 333710537092.0*_tmp9
    _tmp156 = _tmp155*_tmp86
    _tmp157 = _tmp156*_tmp4
    _tmp158 = _tmp157*_tmp301
    _tmp159 = _tmp156*_tmp77
    _tmp160 = _tmp156*_tmp94
    _tmp161 = 333710537092.0*_tmp86
    _tmp162 = _tmp161*_tmp299
    _tmp163 = _tmp162*_tmp85
    _tmp164 = _tmp161*_tmp309
    _tmp165 = _tmp164*_tmp4
    _tmp166 = _tmp165*_tmp84
    _tmp311 = 333710537092.0*_tmp6
    _tmp312 = _tmp311*_tmp4
    _tmp313 = _tmp2*_tmp311 + 333710537092.0*_tmp25*_tmp4
    _tmp314 = 333710537092.0*_tmp16
    _tmp315 = _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 + _tmp160 + _tmp163 + _tmp166
    _tmp167 = -38824076505.0*_tmp308 + _tmp315 - _tmp86*(_tmp0*(_tmp299*_tmp313 + _tmp9*(_tmp2*_tmp25*_tmp314 + _tmp312)) + _tmp26*(_tmp299*_tmp312 + _tmp309*_tmp313))
    _tmp169 = -_tmp167*wrist_1_dot
    _tmp170 = (1/10000000000000)*shoulder_lift_dot
    _tmp171 = (wrist_1_dot*wrist_1_dot)
    _tmp172 = 1542852382325.0*_tmp301
    _tmp173 = 1542852382325.0*_tmp0*_tmp6 - _tmp167 - _tmp172
    _tmp174 = (elbow_dot*elbow_dot)
    _tmp175 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp176 = _tmp16*_tmp65
    _tmp177 = _tmp16*_tmp69
    _tmp178 = 2.0*_tmp65
    _tmp179 = 2.0*_tmp69
    _tmp180 = 2.0*_tmp73
    _tmp181 = 2.0*_tmp75
    _tmp182 = _tmp1*_tmp299
    _tmp183 = 2.0*_tmp182
    _tmp184 = 2.0*_tmp309
    _tmp185 = 4.0*_tmp78
    _tmp186 = _tmp176*_tmp7
    _tmp316 = _tmp297 + _tmp298
    _tmp317 = _tmp296 + _tmp298
    _tmp318 = _tmp40 + _tmp45
    _tmp319 = _tmp318 + _tmp47
    _tmp320 = _tmp178 + _tmp179
    _tmp321 = 4.0*_tmp5
    _tmp322 = _tmp321*_tmp7 + 1.0
    _tmp323 = 4.0*_tmp7
    _tmp324 = _tmp296*_tmp321 + _tmp297*_tmp323
    _tmp325 = _tmp1*_tmp324 + _tmp296 + _tmp297 + _tmp298*_tmp322
    _tmp326 = 2.0*_tmp297
    _tmp327 = 2.0*_tmp5
    _tmp328 = 4.0*_tmp297
    _tmp329 = _tmp1*(_tmp296*_tmp328 + _tmp327 + 2.0*_tmp7) + _tmp298*_tmp324 + _tmp327*_tmp7
    _tmp330 = _tmp329 + 1.0
    _tmp187 = _tmp176 + _tmp177 + _tmp178*_tmp7 + _tmp180*_tmp316 + _tmp181*_tmp317 + _tmp183*(_tmp296 + _tmp297) + _tmp184*_tmp319 + _tmp185*_tmp299 - _tmp299*_tmp325 + 4.0*_tmp45*_tmp69 + 4.0*_tmp47*_tmp65 + _tmp5*(4.0*_tmp186 + _tmp320) + _tmp71*(_tmp16 + 4.0*_tmp40) + _tmp9*(-_tmp1*_tmp322 - _tmp16*_tmp330 - _tmp296*_tmp326 - _tmp298*(2.0*_tmp296 + _tmp326) - _tmp5 - _tmp7 + 1.0)
    _tmp188 = (83427634273/2500000000000)*wrist_2_dot
    _tmp189 = _tmp86*shoulder_pan_dot
    _tmp190 = 2.0*_tmp71
    _tmp191 = _tmp10*_tmp299
    _tmp192 = 2.0*_tmp299
    _tmp193 = 2.0*_tmp191
    _tmp194 = 8.0*_tmp5
    _tmp331 = _tmp1 + _tmp7
    _tmp332 = _tmp184 + _tmp190
    _tmp195 = _tmp182 + _tmp191*(_tmp331 + 4.0*_tmp38 + _tmp5) + _tmp192*_tmp318 + _tmp193*_tmp319 + _tmp296*(_tmp176*_tmp194 + _tmp178 + _tmp332) + _tmp297*(_tmp184 + 8.0*_tmp186 + _tmp320 + 2.0*_tmp64) + _tmp298*(_tmp177*_tmp194 + _tmp179 + _tmp332) - _tmp299*(_tmp10*_tmp330 + _tmp329) + _tmp73 + _tmp75*(4.0*_tmp18 + 1.0) + _tmp9*(-_tmp16*(_tmp1*(4.0*_tmp296 + _tmp328) + _tmp298*(8.0*_tmp296*_tmp297 + _tmp321 + _tmp323) + _tmp324) + _tmp185 - _tmp325)
    _tmp196 = shoulder_pan_dot*wrist_3_dot
    _tmp197 = 139521246075.0*_tmp4
    _tmp198 = 279042492150.0*_tmp4
    _tmp199 = _tmp26*_tmp29
    _tmp200 = _tmp2*_tmp296
    _tmp201 = _tmp298*_tmp7
    _tmp202 = _tmp2*_tmp43
    _tmp203 = _tmp26*_tmp7
    _tmp204 = _tmp203*_tmp29
    _tmp205 = _tmp27*_tmp44
    _tmp206 = _tmp0*_tmp4
    _tmp207 = 151170247500.0*_tmp206
    _tmp208 = _tmp2*_tmp203
    _tmp209 = _tmp39*_tmp6
    _tmp210 = _tmp2*_tmp209
    _tmp211 = _tmp25*_tmp89
    _tmp213 = _tmp298*_tmp314
    _tmp214 = _tmp296*_tmp314
    _tmp215 = _tmp297*_tmp314
    _tmp216 = 333710537092.0*_tmp10
    _tmp217 = 8592446550810.0*_tmp297
    _tmp218 = 8592446550810.0*_tmp5
    _tmp219 = _tmp18*_tmp297
    _tmp220 = 17184893101620.0*_tmp5
    _tmp221 = 667421074184.0*_tmp10
    _tmp222 = _tmp221*_tmp43
    _tmp223 = _tmp221*_tmp297
    _tmp224 = _tmp1*_tmp223
    _tmp225 = 667421074184.0*_tmp299
    _tmp226 = _tmp201*_tmp221
    _tmp227 = _tmp223*_tmp7
    _tmp228 = _tmp221*_tmp5
    _tmp229 = _tmp228*_tmp298
    _tmp230 = _tmp228*_tmp296
    _tmp231 = 667421074184.0*_tmp16
    _tmp232 = _tmp231*_tmp297
    _tmp233 = _tmp231*_tmp5
    _tmp234 = 1334842148368.0*_tmp16
    _tmp235 = _tmp219*_tmp234
    _tmp236 = _tmp234*_tmp5
    _tmp237 = _tmp236*_tmp43
    _tmp238 = _tmp201*_tmp236
    _tmp239 = 1334842148368.0*_tmp10
    _tmp240 = 1334842148368.0*_tmp65
    _tmp241 = _tmp239*_tmp5
    _tmp242 = _tmp299*_tmp40
    _tmp243 = 1334842148368.0*_tmp9
    _tmp244 = _tmp299*_tmp45
    _tmp245 = _tmp234*_tmp78
    _tmp333 = _tmp217 + _tmp232
    _tmp334 = _tmp239 - 17184893101620.0
    _tmp335 = -_tmp220 + _tmp231 + _tmp241
    _tmp246 = _tmp1*_tmp333 + _tmp10*(-_tmp213 - _tmp214 - _tmp215 - _tmp235 - _tmp237 - _tmp238 + _tmp245) + _tmp155*_tmp299 + _tmp16*(_tmp222 + _tmp224 + _tmp226 + _tmp227 + _tmp229 + _tmp230) - _tmp197 + _tmp201*_tmp335 - _tmp213 - _tmp214 - _tmp215 + _tmp216*(_tmp296 + _tmp316) + _tmp218*_tmp317 + _tmp219*_tmp334 - _tmp222 - _tmp224 - _tmp225*(_tmp65 + _tmp69 + _tmp71) - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp233*_tmp317 - _tmp235 - _tmp237 - _tmp238 + _tmp240*(_tmp73 + _tmp75) + _tmp242*(-_tmp243 + 2669684296736.0*_tmp71) + _tmp244*(-_tmp243 + 2669684296736.0*_tmp69) + _tmp245 + _tmp297*(2669684296736.0*_tmp64*_tmp65 - 4296223275405.0) + _tmp333*_tmp7 - _tmp334*_tmp78 + _tmp335*_tmp43 - 2669684296736.0*_tmp5*_tmp74 - 1334842148368.0*_tmp55*_tmp67 + 1334842148368.0*_tmp76
    _tmp247 = -_tmp207*_tmp7 + 151170247500.0*_tmp208 + 151170247500.0*_tmp210 + 151170247500.0*_tmp211 + _tmp246
    _tmp248 = -_tmp18*_tmp198 + _tmp197*_tmp331 - 139521246075.0*_tmp199 - 139521246075.0*_tmp200 + 8592446550810.0*_tmp201 + 279042492150.0*_tmp202 + 279042492150.0*_tmp204 + 279042492150.0*_tmp205 + _tmp247 - 4296223275405.0*_tmp296 - 4296223275405.0*_tmp298 + 8592446550810.0*_tmp43
    _tmp249 = shoulder_pan_dot*wrist_1_dot
    _tmp250 = 13589453837500.0*_tmp26
    _tmp251 = -558084984300.0*_tmp18*_tmp4 + _tmp198*_tmp331 - 279042492150.0*_tmp199 - 279042492150.0*_tmp200 - 15069831516180.0*_tmp201 + 558084984300.0*_tmp202 + 558084984300.0*_tmp204 + 558084984300.0*_tmp205 + 7534915758090.0*_tmp298 - 15069831516180.0*_tmp43
    _tmp252 = -13589453837500.0*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090.0*_tmp296
    _tmp336 = _tmp2*_tmp26
    _tmp253 = -27178907675000.0*_tmp203 - 302340495000.0*_tmp206*_tmp7 + _tmp207 + 302340495000.0*_tmp208 - 27178907675000.0*_tmp209 + 302340495000.0*_tmp210 + 302340495000.0*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110.0*_tmp296 - 151170247500.0*_tmp336
    _tmp254 = 319751855.0*_tmp26
    _tmp255 = _tmp25*_tmp254 + 3556947.0*_tmp44 - 319751855.0*_tmp84 - 3556947.0*_tmp85 + 3556947.0*_tmp89 + 3556947.0*_tmp90
    _tmp257 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp258 = (1/20000000000000)*_tmp257
    _tmp259 = 3556947.0*_tmp206 + _tmp254 - 3556947.0*_tmp336
    _tmp261 = 1700.0*_tmp206 - 1700.0*_tmp336 + 1569.0*_tmp4
    _tmp263 = elbow_dot*shoulder_lift_dot
    _tmp264 = elbow_dot*wrist_1_dot
    _tmp265 = -3556947/400000000000*_tmp261
    _tmp266 = shoulder_lift_dot*wrist_1_dot
    _tmp337 = _tmp132 + _tmp133 + _tmp134 - _tmp135
    _tmp267 = _tmp149 + _tmp337*_tmp9 - 633105000000.0*_tmp44 + 633105000000.0*_tmp85 - 633105000000.0*_tmp89 - 633105000000.0*_tmp90
    _tmp268 = _tmp142*shoulder_pan_dot
    _tmp269 = 84555000000.0*_tmp2
    _tmp270 = 84555000000.0*_tmp4
    _tmp271 = _tmp126 - _tmp269*_tmp303 - _tmp270*_tmp307
    _tmp272 = (1/2500000000000)*_tmp196
    _tmp273 = _tmp16 - 1.0
    _tmp274 = -_tmp188*_tmp273
    _tmp275 = _tmp10 - 1.0
    _tmp276 = _tmp299*wrist_3_dot
    _tmp277 = -83427634273/2500000000000*_tmp275*_tmp276
    _tmp278 = _tmp274*_tmp87
    _tmp338 = shoulder_lift_dot + wrist_1_dot
    _tmp339 = _tmp338 + elbow_dot
    _tmp279 = _tmp267*_tmp268 + _tmp277*_tmp339 + _tmp278*_tmp338 + _tmp86*(_tmp143*(_tmp121 - 84555000000.0) + _tmp271*_tmp272) + _tmp9*(_tmp117 + _tmp118*_tmp274)
    _tmp280 = (5580849843/800000000000)*_tmp4
    _tmp281 = _tmp121 + 1127365727.0
    _tmp282 = _tmp127*_tmp281
    _tmp283 = _tmp282*_tmp86
    _tmp284 = (83427634273/2500000000000)*_tmp273*_tmp87
    _tmp285 = _tmp273*_tmp88
    _tmp286 = 1127365727.0*_tmp9
    _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp306
    _tmp288 = -1/2500000000000*_tmp267
    _tmp289 = _tmp288*shoulder_pan_dot
    _tmp290 = (83427634273/5000000000000)*_tmp257
    _tmp291 = _tmp142*_tmp281
    _tmp292 = _tmp291*_tmp86
    _tmp293 = _tmp275*_tmp54
    _tmp294 = _tmp275*_tmp91
    _tmp295 = -1/2500000000000*_tmp271
    _tmp340 = _tmp24 - 753491575809/1000000000000
    _tmp341 = _tmp17 + _tmp3 + _tmp37 - _tmp8
    _tmp342 = _tmp264 + _tmp266
    _tmp343 = _tmp263 + _tmp342
    _tmp344 = _tmp171 + _tmp174 + _tmp175
    _Mr_0_0 = _tmp1*(_tmp341 - 753491575809/2000000000000) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) - _tmp18*_tmp340 - _tmp20 - _tmp22 - _tmp23 + _tmp28*((60468099/4000000000)*_tmp2 - 1087156307/800000000) + _tmp296*(_tmp35 - 83427634273/625000000000*_tmp65*_tmp75) - 83427634273/625000000000*_tmp297*_tmp74 - 83427634273/625000000000*_tmp298*_tmp76 + (83427634273/625000000000)*_tmp299*_tmp78*_tmp9 - _tmp3 + _tmp300 + (5580849843/400000000000)*_tmp33 + _tmp340*_tmp40 + _tmp36*(_tmp18 - _tmp319) + (859244655081/1000000000000)*_tmp38 - 5580849843/200000000000*_tmp4*_tmp43 - _tmp42 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp47 - 859244655081/1000000000000*_tmp48 - 859244655081/1000000000000*_tmp49 + _tmp5*(_tmp17 + 859244655081/4000000000000) - 859244655081/1000000000000*_tmp50 - _tmp54*(_tmp316*_tmp9 + _tmp55) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp48 + _tmp49 + _tmp50) + _tmp64*(_tmp66 + _tmp72) + _tmp67*(_tmp66 + _tmp70) + _tmp68*(_tmp70 + _tmp72) + _tmp7*((1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - 5580849843/200000000000*_tmp33 + _tmp341 + 2756547501011/2000000000000) + 20623041469853/20000000000000
    _Mr_1_1 = (1087156307/800000000)*_tmp0 - _tmp109 - _tmp30 - _tmp32 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp110
    _Mr_2_3 = -_tmp113
    _Mr_3_2 = -_tmp113
    _Mr_3_3 = -_tmp17 - _tmp300 + 1031403344919/4000000000000
    _Mr_4_4 = _tmp17 + 1182782365727/5000000000000
    _Vr_0_0 = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*_tmp338 + _tmp143*(-_tmp130*_tmp305 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000.0*_tmp2*_tmp25*_tmp26*_tmp9 - _tmp337) + _tmp150*_tmp339 + _tmp151*(_tmp169 + _tmp173*shoulder_lift_dot + _tmp252*shoulder_pan_dot) - 1/20000000000000*_tmp167*_tmp171 + _tmp170*(_tmp169 + _tmp253*shoulder_pan_dot) + (1/20000000000000)*_tmp173*_tmp174 + (1/20000000000000)*_tmp175*(_tmp162*_tmp305 + _tmp164*_tmp302 + _tmp165*_tmp301 - _tmp172 - _tmp315 + 8169984177500.0*_tmp6 + _tmp84*(_tmp157 + 1542852382325.0) + 38824076505.0*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273/2500000000000*_tmp195*_tmp196 + (1/10000000000000)*_tmp248*_tmp249
    _Vr_1_0 = -3556947/800000000000*_tmp171*_tmp261 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500.0*_tmp6) - _tmp259*((17/8000000000)*_tmp174 + (17/4000000000)*_tmp263) + _tmp265*_tmp342 + _tmp279
    _Vr_2_0 = -_tmp171*_tmp280 + (17/8000000000)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 + _tmp279 - _tmp342*_tmp35
    _Vr_3_0 = _k0 * _tmp105 + _tmp174 * _tmp280 + 3556947 / 800000000000 * _tmp175 * _tmp261 - _tmp248 * _tmp258 + _tmp263 * _tmp35 + _tmp279
    _Vr_4_0 = _tmp118*_tmp282 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp272*_tmp287 + _tmp283*_tmp338 + _tmp284*_tmp343 + _tmp285*_tmp344 + _tmp289*(elbow_dot + shoulder_lift_dot)
    _Vr_5_0 = _tmp117 - _tmp118*_tmp291 + _tmp195*_tmp290 - _tmp268*_tmp287 - _tmp292*_tmp338 + _tmp293*_tmp343 + _tmp294*_tmp344 + _tmp295*(_tmp118*shoulder_pan_dot + _tmp189*shoulder_lift_dot + _tmp249*_tmp86)
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp98*_u[1] + _tmp97*_u[2] + _tmp96*_u[3] + _tmp104*_u[4] + _tmp107*_u[5]
    _Mu_1_0 = _tmp98*_u[0] + _Mr_1_1*_u[1] + _tmp112*_u[2] + _tmp114*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_2_0 = _tmp97*_u[0] + _tmp112*_u[1] + _Mr_2_2*_u[2] + _Mr_2_3*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_3_0 = _tmp96*_u[0] + _tmp114*_u[1] + _Mr_3_2*_u[2] + _Mr_3_3*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_4_0 = _tmp104*_u[0] + _tmp92*_u[1] + _tmp92*_u[2] + _tmp92*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp107*_u[0] + _tmp115*_u[1] + _tmp115*_u[2] + _tmp115*_u[3] + _Mr_5_5*_u[5]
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
    _tmp3 = (5580849843/400000000000)*_tmp2
    _tmp4 = np.cos(wrist_1)
    _tmp5 = _tmp4**2
    _tmp6 = np.cos(shoulder_lift)
    _tmp7 = _tmp6**2
    _tmp8 = (859244655081/2000000000000)*_tmp5
    _tmp9 = np.cos(wrist_2)
    _tmp10 = _tmp9**2
    _tmp11 = (83427634273/5000000000000)*_tmp10
    _tmp12 = _tmp1*_tmp11
    _tmp13 = _tmp11*_tmp7
    _tmp14 = _tmp11*_tmp5
    _tmp15 = np.cos(wrist_3)
    _tmp16 = _tmp15**2
    _tmp17 = (83427634273/5000000000000)*_tmp16
    _tmp18 = _tmp1*_tmp7
    _tmp19 = (83427634273/2500000000000)*_tmp16
    _tmp20 = _tmp18*_tmp19
    _tmp21 = _tmp19*_tmp5
    _tmp22 = _tmp1*_tmp21
    _tmp23 = _tmp21*_tmp7
    _tmp24 = (5580849843/200000000000)*_tmp2
    _tmp25 = np.sin(shoulder_lift)
    _tmp26 = np.sin(elbow)
    _tmp27 = _tmp26*_tmp6
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp0*_tmp2
    _tmp30 = (60468099/4000000000)*_tmp29
    _tmp31 = _tmp26*_tmp4
    _tmp32 = (60468099/4000000000)*_tmp31
    _tmp33 = _tmp0*_tmp31
    _tmp296 = _tmp25*_tmp6
    _tmp35 = (5580849843/400000000000)*_tmp4
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp296
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp297 = _tmp2*_tmp4
    _tmp47 = _tmp296*_tmp297
    _tmp48 = _tmp297*_tmp43
    _tmp49 = _tmp45*_tmp7
    _tmp50 = _tmp40*_tmp5
    _tmp298 = _tmp0*_tmp26
    _tmp52 = np.sin(wrist_3)
    _tmp299 = _tmp15*_tmp52
    _tmp54 = (83427634273/2500000000000)*_tmp299
    _tmp55 = _tmp296*_tmp9
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp47
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp48*_tmp59
    _tmp61 = _tmp49*_tmp59
    _tmp62 = _tmp50*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = _tmp296*_tmp299
    _tmp65 = _tmp1*_tmp9
    _tmp66 = (83427634273/1250000000000)*_tmp65
    _tmp67 = _tmp297*_tmp299
    _tmp68 = _tmp298*_tmp299
    _tmp69 = _tmp7*_tmp9
    _tmp70 = (83427634273/1250000000000)*_tmp69
    _tmp71 = _tmp5*_tmp9
    _tmp72 = (83427634273/1250000000000)*_tmp71
    _tmp73 = _tmp299*_tmp7
    _tmp74 = _tmp65*_tmp73
    _tmp75 = _tmp299*_tmp5
    _tmp76 = _tmp69*_tmp75
    _tmp77 = _tmp2*_tmp27
    _tmp78 = _tmp44*_tmp77
    _tmp79 = _tmp11*_tmp16
    _tmp300 = _tmp11 - _tmp79
    _tmp301 = _tmp25*_tmp26
    _tmp82 = (7764815301/4000000000000)*_tmp4
    _tmp83 = (7764815301/4000000000000)*_tmp2
    _tmp84 = _tmp0*_tmp6
    _tmp85 = _tmp2*_tmp301
    _tmp86 = np.sin(wrist_2)
    _tmp87 = _tmp86*_tmp9
    _tmp88 = (83427634273/5000000000000)*_tmp87
    _tmp89 = _tmp27*_tmp4
    _tmp90 = _tmp29*_tmp6
    _tmp91 = (83427634273/5000000000000)*_tmp299
    _tmp92 = _tmp86*_tmp91
    _tmp93 = _tmp4*_tmp92
    _tmp94 = _tmp2*_tmp39
    _tmp95 = _tmp17*_tmp87
    _tmp302 = _tmp77 + _tmp94
    _tmp303 = _tmp27 + _tmp39
    _tmp304 = _tmp82 - _tmp93
    _tmp305 = _tmp44 + _tmp89 + _tmp90
    _tmp306 = _tmp305 - _tmp85
    _tmp96 = -_tmp301*_tmp304 + _tmp302*_tmp92 - _tmp303*_tmp83 + _tmp304*_tmp84 + _tmp306*_tmp88 - _tmp306*_tmp95
    _tmp97 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp96
    _tmp98 = (3267993671/8000000000)*_tmp25 + _tmp97
    _tmp99 = (1182782365727/5000000000000)*_tmp4
    _tmp100 = (1182782365727/5000000000000)*_tmp2
    _tmp101 = _tmp17*_tmp4
    _tmp102 = _tmp17*_tmp2
    _tmp103 = _tmp9*_tmp91
    _tmp307 = _tmp301 - _tmp84
    _tmp104 = _tmp100*_tmp303 + _tmp101*_tmp307 + _tmp102*_tmp303 + _tmp103*_tmp306 + _tmp307*_tmp99
    _tmp308 = _tmp2*_tmp301
    _tmp105 = _tmp305 - _tmp308
    _tmp106 = -_tmp105*_tmp86
    _tmp107 = (85682365727/5000000000000)*_tmp106
    _tmp108 = _tmp17 + _tmp300
    _tmp109 = _tmp108 + _tmp3
    _tmp110 = _tmp109 - 1707005575809/2000000000000
    _tmp111 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp112 = (1087156307/1600000000)*_tmp0 - _tmp110 - _tmp111
    _tmp113 = _tmp108 + (5580849843/800000000000)*_tmp2 - 1031403344919/4000000000000
    _tmp114 = -_tmp111 - _tmp113
    _tmp115 = (85682365727/5000000000000)*_tmp9
    _tmp117 = _tmp91*wrist_2_dot**2
    _tmp118 = _tmp86*elbow_dot
    _tmp119 = 1127365727*_tmp4
    _tmp120 = 1127365727*_tmp2
    _tmp121 = 83427634273*_tmp16
    _tmp122 = _tmp121*_tmp4
    _tmp123 = _tmp121*_tmp2
    _tmp124 = 83427634273*_tmp299
    _tmp125 = _tmp124*_tmp9
    _tmp126 = _tmp122*_tmp307 + _tmp123*_tmp303 + _tmp125*_tmp306
    _tmp127 = (1/2500000000000)*wrist_3_dot
    _tmp128 = _tmp127*(_tmp119*_tmp307 + _tmp120*_tmp303 + _tmp126)
    _tmp129 = _tmp128*_tmp86
    _tmp130 = 84555000000*_tmp9
    _tmp131 = _tmp124*_tmp4
    _tmp132 = _tmp131*_tmp301
    _tmp133 = _tmp124*_tmp77
    _tmp134 = _tmp124*_tmp94
    _tmp135 = _tmp131*_tmp84
    _tmp309 = _tmp16*_tmp9
    _tmp137 = 83427634273*_tmp309
    _tmp138 = _tmp137*_tmp85
    _tmp139 = _tmp137*_tmp89
    _tmp140 = _tmp137*_tmp44
    _tmp141 = _tmp137*_tmp90
    _tmp142 = (1/2500000000000)*wrist_2_dot
    _tmp143 = _tmp142*wrist_3_dot
    _tmp144 = _tmp121*_tmp85
    _tmp145 = _tmp121*_tmp90
    _tmp146 = _tmp121*_tmp44
    _tmp147 = _tmp121*_tmp89
    _tmp148 = 83427634273*_tmp10
    _tmp310 = -_tmp144 + _tmp145 + _tmp146 + _tmp147
    _tmp149 = -_tmp10*_tmp310 + _tmp148*_tmp306
    _tmp150 = _tmp142*(_tmp149 + _tmp310 + 549677365727*_tmp44 - 549677365727*_tmp85 + 549677365727*_tmp89 + 549677365727*_tmp90)
    _tmp151 = (1/10000000000000)*elbow_dot
    _tmp152 = 38824076505*_tmp89
    _tmp153 = 38824076505*_tmp44
    _tmp154 = 38824076505*_tmp90
    _tmp155 = 333710537092*_tmp9
    _tmp156 = _tmp155*_tmp86
    _tmp157 = _tmp156*_tmp4
    _tmp158 = _tmp157*_tmp301
    _tmp159 = _tmp156*_tmp77
    _tmp160 = _tmp156*_tmp94
    _tmp161 = 333710537092*_tmp86
    _tmp162 = _tmp161*_tmp299
    _tmp163 = _tmp162*_tmp85
    _tmp164 = _tmp161*_tmp309
    _tmp165 = _tmp164*_tmp4
    _tmp166 = _tmp165*_tmp84
    _tmp311 = 333710537092*_tmp6
    _tmp312 = _tmp311*_tmp4
    _tmp313 = _tmp2*_tmp311 + 333710537092*_tmp25*_tmp4
    _tmp314 = 333710537092*_tmp16
    _tmp315 = _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 + _tmp160 + _tmp163 + _tmp166
    _tmp167 = -38824076505*_tmp308 + _tmp315 - _tmp86*(_tmp0*(_tmp299*_tmp313 + _tmp9*(_tmp2*_tmp25*_tmp314 + _tmp312)) + _tmp26*(_tmp299*_tmp312 + _tmp309*_tmp313))
    _tmp169 = -_tmp167*wrist_1_dot
    _tmp170 = (1/10000000000000)*shoulder_lift_dot
    _tmp171 = wrist_1_dot**2
    _tmp172 = 1542852382325*_tmp301
    _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - _tmp172
    _tmp174 = elbow_dot**2
    _tmp175 = shoulder_lift_dot**2
    _tmp176 = _tmp16*_tmp65
    _tmp177 = _tmp16*_tmp69
    _tmp178 = 2*_tmp65
    _tmp179 = 2*_tmp69
    _tmp180 = 2*_tmp73
    _tmp181 = 2*_tmp75
    _tmp182 = _tmp1*_tmp299
    _tmp183 = 2*_tmp182
    _tmp184 = 2*_tmp309
    _tmp185 = 4*_tmp78
    _tmp186 = _tmp176*_tmp7
    _tmp316 = _tmp297 + _tmp298
    _tmp317 = _tmp296 + _tmp298
    _tmp318 = _tmp40 + _tmp45
    _tmp319 = _tmp318 + _tmp47
    _tmp320 = _tmp178 + _tmp179
    _tmp321 = 4*_tmp5
    _tmp322 = _tmp321*_tmp7 + 1
    _tmp323 = 4*_tmp7
    _tmp324 = _tmp296*_tmp321 + _tmp297*_tmp323
    _tmp325 = _tmp1*_tmp324 + _tmp296 + _tmp297 + _tmp298*_tmp322
    _tmp326 = 2*_tmp297
    _tmp327 = 2*_tmp5
    _tmp328 = 4*_tmp297
    _tmp329 = _tmp1*(_tmp296*_tmp328 + _tmp327 + 2*_tmp7) + _tmp298*_tmp324 + _tmp327*_tmp7
    _tmp330 = _tmp329 + 1
    _tmp187 = _tmp176 + _tmp177 + _tmp178*_tmp7 + _tmp180*_tmp316 + _tmp181*_tmp317 + _tmp183*(_tmp296 + _tmp297) + _tmp184*_tmp319 + _tmp185*_tmp299 - _tmp299*_tmp325 + 4*_tmp45*_tmp69 + 4*_tmp47*_tmp65 + _tmp5*(4*_tmp186 + _tmp320) + _tmp71*(_tmp16 + 4*_tmp40) + _tmp9*(-_tmp1*_tmp322 - _tmp16*_tmp330 - _tmp296*_tmp326 - _tmp298*(2*_tmp296 + _tmp326) - _tmp5 - _tmp7 + 1)
    _tmp188 = (83427634273/2500000000000)*wrist_2_dot
    _tmp189 = _tmp86*shoulder_pan_dot
    _tmp190 = 2*_tmp71
    _tmp191 = _tmp10*_tmp299
    _tmp192 = 2*_tmp299
    _tmp193 = 2*_tmp191
    _tmp194 = 8*_tmp5
    _tmp331 = _tmp1 + _tmp7
    _tmp332 = _tmp184 + _tmp190
    _tmp195 = _tmp182 + _tmp191*(_tmp331 + 4*_tmp38 + _tmp5) + _tmp192*_tmp318 + _tmp193*_tmp319 + _tmp296*(_tmp176*_tmp194 + _tmp178 + _tmp332) + _tmp297*(_tmp184 + 8*_tmp186 + _tmp320 + 2*_tmp64) + _tmp298*(_tmp177*_tmp194 + _tmp179 + _tmp332) - _tmp299*(_tmp10*_tmp330 + _tmp329) + _tmp73 + _tmp75*(4*_tmp18 + 1) + _tmp9*(-_tmp16*(_tmp1*(4*_tmp296 + _tmp328) + _tmp298*(8*_tmp296*_tmp297 + _tmp321 + _tmp323) + _tmp324) + _tmp185 - _tmp325)
    _tmp196 = shoulder_pan_dot*wrist_3_dot
    _tmp197 = 139521246075*_tmp4
    _tmp198 = 279042492150*_tmp4
    _tmp199 = _tmp26*_tmp29
    _tmp200 = _tmp2*_tmp296
    _tmp201 = _tmp298*_tmp7
    _tmp202 = _tmp2*_tmp43
    _tmp203 = _tmp26*_tmp7
    _tmp204 = _tmp203*_tmp29
    _tmp205 = _tmp27*_tmp44
    _tmp206 = _tmp0*_tmp4
    _tmp207 = 151170247500*_tmp206
    _tmp208 = _tmp2*_tmp203
    _tmp209 = _tmp39*_tmp6
    _tmp210 = _tmp2*_tmp209
    _tmp211 = _tmp25*_tmp89
    _tmp213 = _tmp298*_tmp314
    _tmp214 = _tmp296*_tmp314
    _tmp215 = _tmp297*_tmp314
    _tmp216 = 333710537092*_tmp10
    _tmp217 = 8592446550810*_tmp297
    _tmp218 = 8592446550810*_tmp5
    _tmp219 = _tmp18*_tmp297
    _tmp220 = 17184893101620*_tmp5
    _tmp221 = 667421074184*_tmp10
    _tmp222 = _tmp221*_tmp43
    _tmp223 = _tmp221*_tmp297
    _tmp224 = _tmp1*_tmp223
    _tmp225 = 667421074184*_tmp299
    _tmp226 = _tmp201*_tmp221
    _tmp227 = _tmp223*_tmp7
    _tmp228 = _tmp221*_tmp5
    _tmp229 = _tmp228*_tmp298
    _tmp230 = _tmp228*_tmp296
    _tmp231 = 667421074184*_tmp16
    _tmp232 = _tmp231*_tmp297
    _tmp233 = _tmp231*_tmp5
    _tmp234 = 1334842148368*_tmp16
    _tmp235 = _tmp219*_tmp234
    _tmp236 = _tmp234*_tmp5
    _tmp237 = _tmp236*_tmp43
    _tmp238 = _tmp201*_tmp236
    _tmp239 = 1334842148368*_tmp10
    _tmp240 = 1334842148368*_tmp65
    _tmp241 = _tmp239*_tmp5
    _tmp242 = _tmp299*_tmp40
    _tmp243 = 1334842148368*_tmp9
    _tmp244 = _tmp299*_tmp45
    _tmp245 = _tmp234*_tmp78
    _tmp333 = _tmp217 + _tmp232
    _tmp334 = _tmp239 - 17184893101620
    _tmp335 = -_tmp220 + _tmp231 + _tmp241
    _tmp246 = _tmp1*_tmp333 + _tmp10*(-_tmp213 - _tmp214 - _tmp215 - _tmp235 - _tmp237 - _tmp238 + _tmp245) + _tmp155*_tmp299 + _tmp16*(_tmp222 + _tmp224 + _tmp226 + _tmp227 + _tmp229 + _tmp230) - _tmp197 + _tmp201*_tmp335 - _tmp213 - _tmp214 - _tmp215 + _tmp216*(_tmp296 + _tmp316) + _tmp218*_tmp317 + _tmp219*_tmp334 - _tmp222 - _tmp224 - _tmp225*(_tmp65 + _tmp69 + _tmp71) - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp233*_tmp317 - _tmp235 - _tmp237 - _tmp238 + _tmp240*(_tmp73 + _tmp75) + _tmp242*(-_tmp243 + 2669684296736*_tmp71) + _tmp244*(-_tmp243 + 2669684296736*_tmp69) + _tmp245 + _tmp297*(2669684296736*_tmp64*_tmp65 - 4296223275405) + _tmp333*_tmp7 - _tmp334*_tmp78 + _tmp335*_tmp43 - 2669684296736*_tmp5*_tmp74 - 1334842148368*_tmp55*_tmp67 + 1334842148368*_tmp76
    _tmp247 = -_tmp207*_tmp7 + 151170247500*_tmp208 + 151170247500*_tmp210 + 151170247500*_tmp211 + _tmp246
    _tmp248 = -_tmp18*_tmp198 + _tmp197*_tmp331 - 139521246075*_tmp199 - 139521246075*_tmp200 + 8592446550810*_tmp201 + 279042492150*_tmp202 + 279042492150*_tmp204 + 279042492150*_tmp205 + _tmp247 - 4296223275405*_tmp296 - 4296223275405*_tmp298 + 8592446550810*_tmp43
    _tmp249 = shoulder_pan_dot*wrist_1_dot
    _tmp250 = 13589453837500*_tmp26
    _tmp251 = -558084984300*_tmp18*_tmp4 + _tmp198*_tmp331 - 279042492150*_tmp199 - 279042492150*_tmp200 - 15069831516180*_tmp201 + 558084984300*_tmp202 + 558084984300*_tmp204 + 558084984300*_tmp205 + 7534915758090*_tmp298 - 15069831516180*_tmp43
    _tmp252 = -13589453837500*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090*_tmp296
    _tmp336 = _tmp2*_tmp26
    _tmp253 = -27178907675000*_tmp203 - 302340495000*_tmp206*_tmp7 + _tmp207 + 302340495000*_tmp208 - 27178907675000*_tmp209 + 302340495000*_tmp210 + 302340495000*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110*_tmp296 - 151170247500*_tmp336
    _tmp254 = 319751855*_tmp26
    _tmp255 = _tmp25*_tmp254 + 3556947*_tmp44 - 319751855*_tmp84 - 3556947*_tmp85 + 3556947*_tmp89 + 3556947*_tmp90
    _tmp256 = (1/200000000)*g
    _tmp257 = shoulder_pan_dot**2
    _tmp258 = (1/20000000000000)*_tmp257
    _tmp259 = 3556947*_tmp206 + _tmp254 - 3556947*_tmp336
    _tmp261 = 1700*_tmp206 - 1700*_tmp336 + 1569*_tmp4
    _tmp263 = elbow_dot*shoulder_lift_dot
    _tmp264 = elbow_dot*wrist_1_dot
    _tmp265 = -3556947/400000000000*_tmp261
    _tmp266 = shoulder_lift_dot*wrist_1_dot
    _tmp337 = _tmp132 + _tmp133 + _tmp134 - _tmp135
    _tmp267 = _tmp149 + _tmp337*_tmp9 - 633105000000*_tmp44 + 633105000000*_tmp85 - 633105000000*_tmp89 - 633105000000*_tmp90
    _tmp268 = _tmp142*shoulder_pan_dot
    _tmp269 = 84555000000*_tmp2
    _tmp270 = 84555000000*_tmp4
    _tmp271 = _tmp126 - _tmp269*_tmp303 - _tmp270*_tmp307
    _tmp272 = (1/2500000000000)*_tmp196
    _tmp273 = _tmp16 - 1
    _tmp274 = -_tmp188*_tmp273
    _tmp275 = _tmp10 - 1
    _tmp276 = _tmp299*wrist_3_dot
    _tmp277 = -83427634273/2500000000000*_tmp275*_tmp276
    _tmp278 = _tmp274*_tmp87
    _tmp338 = shoulder_lift_dot + wrist_1_dot
    _tmp339 = _tmp338 + elbow_dot
    _tmp279 = _tmp267*_tmp268 + _tmp277*_tmp339 + _tmp278*_tmp338 + _tmp86*(_tmp143*(_tmp121 - 84555000000) + _tmp271*_tmp272) + _tmp9*(_tmp117 + _tmp118*_tmp274)
    _tmp280 = (5580849843/800000000000)*_tmp4
    _tmp281 = _tmp121 + 1127365727
    _tmp282 = _tmp127*_tmp281
    _tmp283 = _tmp282*_tmp86
    _tmp284 = (83427634273/2500000000000)*_tmp273*_tmp87
    _tmp285 = _tmp273*_tmp88
    _tmp286 = 1127365727*_tmp9
    _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp306
    _tmp288 = -1/2500000000000*_tmp267
    _tmp289 = _tmp288*shoulder_pan_dot
    _tmp290 = (83427634273/5000000000000)*_tmp257
    _tmp291 = _tmp142*_tmp281
    _tmp292 = _tmp291*_tmp86
    _tmp293 = _tmp275*_tmp54
    _tmp294 = _tmp275*_tmp91
    _tmp295 = -1/2500000000000*_tmp271
    _tmp340 = _tmp24 - 753491575809/1000000000000
    _tmp341 = _tmp17 + _tmp3 + _tmp37 - _tmp8
    _tmp342 = _tmp264 + _tmp266
    _tmp343 = _tmp263 + _tmp342
    _tmp344 = _tmp171 + _tmp174 + _tmp175
    _Mr_0_0 = _tmp1*(_tmp341 - 753491575809/2000000000000) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) - _tmp18*_tmp340 - _tmp20 - _tmp22 - _tmp23 + _tmp28*((60468099/4000000000)*_tmp2 - 1087156307/800000000) + _tmp296*(_tmp35 - 83427634273/625000000000*_tmp65*_tmp75) - 83427634273/625000000000*_tmp297*_tmp74 - 83427634273/625000000000*_tmp298*_tmp76 + (83427634273/625000000000)*_tmp299*_tmp78*_tmp9 - _tmp3 + _tmp300 + (5580849843/400000000000)*_tmp33 + _tmp340*_tmp40 + _tmp36*(_tmp18 - _tmp319) + (859244655081/1000000000000)*_tmp38 - 5580849843/200000000000*_tmp4*_tmp43 - _tmp42 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp47 - 859244655081/1000000000000*_tmp48 - 859244655081/1000000000000*_tmp49 + _tmp5*(_tmp17 + 859244655081/4000000000000) - 859244655081/1000000000000*_tmp50 - _tmp54*(_tmp316*_tmp9 + _tmp55) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp48 + _tmp49 + _tmp50) + _tmp64*(_tmp66 + _tmp72) + _tmp67*(_tmp66 + _tmp70) + _tmp68*(_tmp70 + _tmp72) + _tmp7*((1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - 5580849843/200000000000*_tmp33 + _tmp341 + 2756547501011/2000000000000) + 20623041469853/20000000000000
    _Mr_1_1 = (1087156307/800000000)*_tmp0 - _tmp109 - _tmp30 - _tmp32 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp110
    _Mr_2_3 = -_tmp113
    _Mr_3_2 = -_tmp113
    _Mr_3_3 = -_tmp17 - _tmp300 + 1031403344919/4000000000000
    _Mr_4_4 = _tmp17 + 1182782365727/5000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _Vr_0_0 = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*_tmp338 + _tmp143*(-_tmp130*_tmp305 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000*_tmp2*_tmp25*_tmp26*_tmp9 - _tmp337) + _tmp150*_tmp339 + _tmp151*(_tmp169 + _tmp173*shoulder_lift_dot + _tmp252*shoulder_pan_dot) - 1/20000000000000*_tmp167*_tmp171 + _tmp170*(_tmp169 + _tmp253*shoulder_pan_dot) + (1/20000000000000)*_tmp173*_tmp174 + (1/20000000000000)*_tmp175*(_tmp162*_tmp305 + _tmp164*_tmp302 + _tmp165*_tmp301 - _tmp172 - _tmp315 + 8169984177500*_tmp6 + _tmp84*(_tmp157 + 1542852382325) + 38824076505*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273/2500000000000*_tmp195*_tmp196 + (1/10000000000000)*_tmp248*_tmp249
    _Vr_1_0 = -3556947/800000000000*_tmp171*_tmp261 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500*_tmp6) - _tmp259*((17/8000000000)*_tmp174 + (17/4000000000)*_tmp263) + _tmp265*_tmp342 + _tmp279
    _Vr_2_0 = -_tmp171*_tmp280 + (17/8000000000)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 + _tmp279 - _tmp342*_tmp35
    _Vr_3_0 = 3556947 / 200000000 * g * _tmp105 + _tmp174 * _tmp280 + 3556947 / 800000000000 * _tmp175 * _tmp261 - _tmp248 * _tmp258 + _tmp263 * _tmp35 + _tmp279
    _Vr_4_0 = _tmp118*_tmp282 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp272*_tmp287 + _tmp283*_tmp338 + _tmp284*_tmp343 + _tmp285*_tmp344 + _tmp289*(elbow_dot + shoulder_lift_dot)
    _Vr_5_0 = _tmp117 - _tmp118*_tmp291 + _tmp195*_tmp290 - _tmp268*_tmp287 - _tmp292*_tmp338 + _tmp293*_tmp343 + _tmp294*_tmp344 + _tmp295*(_tmp118*shoulder_pan_dot + _tmp189*shoulder_lift_dot + _tmp249*_tmp86)
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp98*_u[1] + _tmp97*_u[2] + _tmp96*_u[3] + _tmp104*_u[4] + _tmp107*_u[5]
    _Mu_1_0 = _tmp98*_u[0] + _Mr_1_1*_u[1] + _tmp112*_u[2] + _tmp114*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_2_0 = _tmp97*_u[0] + _tmp112*_u[1] + _Mr_2_2*_u[2] + _Mr_2_3*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_3_0 = _tmp96*_u[0] + _tmp114*_u[1] + _Mr_3_2*_u[2] + _Mr_3_3*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_4_0 = _tmp104*_u[0] + _tmp92*_u[1] + _tmp92*_u[2] + _tmp92*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp107*_u[0] + _tmp115*_u[1] + _tmp115*_u[2] + _tmp115*_u[3] + _Mr_5_5*_u[5]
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

    Returns shape (..., 6). Operations after CSE: 1066.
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
    g, = _p
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, = _c[1]
    _tmp0 = math.sin(shoulder_lift)
    _tmp1 = math.cos(shoulder_lift)
    _tmp2 = math.sin(elbow)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = math.cos(elbow)
    _tmp5 = _tmp0*_tmp4
    _tmp6 = 177847350.0*math.cos(wrist_1)
    _tmp7 = 177847350.0*math.sin(wrist_1)
    _tmp8 = _tmp7 - 15987592750.0
    _out_0_0 = _k0 * (_tmp0 * (_tmp2 * _tmp6 - 44329225000.0) - _tmp1 * _tmp4 * _tmp6 + _tmp3 * _tmp8 + _tmp5 * _tmp8 + 15151591301.0)
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _tmp0 = np.sin(shoulder_lift)
    _tmp1 = np.cos(shoulder_lift)
    _tmp2 = np.sin(elbow)
    _tmp3 = _tmp1*_tmp2
    _tmp4 = np.cos(elbow)
    _tmp5 = _tmp0*_tmp4
    _tmp6 = 177847350*np.cos(wrist_1)
    _tmp7 = 177847350*np.sin(wrist_1)
    _tmp8 = _tmp7 - 15987592750
    _out_0_0 = (1/10000000000)*g*(_tmp0*(_tmp2*_tmp6 - 44329225000) - _tmp1*_tmp4*_tmp6 + _tmp3*_tmp8 + _tmp5*_tmp8 + 15151591301)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 24.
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
    g, = _p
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
    _out_1_0 = _tmp13*(-886584500.0*_tmp0 + _tmp12)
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
    _out_1_0 = _tmp13*(-886584500*_tmp0 + _tmp12)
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
    g, = _p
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
    _out_1_0 = _tmp13*(-886584500.0*_tmp0 + _tmp12)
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
    _out_1_0 = _tmp13*(-886584500*_tmp0 + _tmp12)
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
