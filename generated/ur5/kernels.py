# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:39bdfda40a4d81e38d705e2d2d2172972fa96706391921e6a7dd09c7fe3fc89a
# content:  sha256:440b5637bc4218ca0f11253be61c2b06550d755cf00460069b2685bbbf347d08
r"""UR5 arm (example-robot-data URDF): NumPy kernels.

Source: URDF ur5_robot.urdf (robot 'ur5'), imported by derive/urdf.

Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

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
_asarray, _array, _float = np.asarray, np.array, float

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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 446},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 938},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "input matrix E(q)", "ops": 0},
    "null_space": {"args": ["q", "p"], "shape": [6, 6], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 0},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "reduced mass matrix S^T M S", "ops": 446},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 938},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 494},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [12], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 890},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [6], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 1351},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 28},
    "gravity": {"args": ["q", "p"], "shape": [6], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 20},
    "reduced_gravity": {"args": ["q", "p"], "shape": [6], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 20},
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
    _tmp0 = math.sin(wrist_3)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = (83427634273/5000000000000)*_tmp1
    _tmp3 = math.sin(elbow)
    _tmp4 = (_tmp3*_tmp3)
    _tmp5 = math.sin(shoulder_lift)
    _tmp6 = (_tmp5*_tmp5)
    _tmp7 = math.sin(wrist_1)
    _tmp8 = (_tmp7*_tmp7)
    _tmp9 = math.cos(elbow)
    _tmp10 = math.cos(wrist_1)
    _tmp11 = math.cos(shoulder_lift)
    _tmp12 = _tmp11*_tmp5
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp4*_tmp6
    _tmp15 = _tmp14*_tmp7
    _tmp16 = _tmp10*_tmp3
    _tmp17 = _tmp10*_tmp12
    _tmp18 = (83427634273/1250000000000)*_tmp1
    _tmp19 = _tmp18*_tmp8
    _tmp20 = math.sin(wrist_2)
    _tmp21 = (_tmp20*_tmp20)
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp14*_tmp8
    _tmp24 = _tmp13*_tmp9
    _tmp25 = _tmp7*_tmp9
    _tmp26 = _tmp16*_tmp25
    _tmp27 = _tmp17*_tmp7
    _tmp28 = math.cos(wrist_2)
    _tmp29 = math.cos(wrist_3)
    _tmp30 = _tmp0*_tmp28*_tmp29
    _tmp31 = (83427634273/2500000000000)*_tmp30
    _tmp32 = _tmp3*_tmp9
    _tmp33 = (83427634273/625000000000)*_tmp1
    _tmp34 = (83427634273/2500000000000)*_tmp1*_tmp21
    _tmp35 = (83427634273/625000000000)*_tmp30
    _tmp36 = _tmp35*_tmp8
    _tmp37 = (5580849843/400000000000)*_tmp7
    _tmp38 = (60468099/4000000000)*_tmp16 + (60468099/4000000000)*_tmp25 + _tmp37 - 1087156307/800000000*_tmp9
    _tmp39 = elbow + shoulder_lift
    _tmp40 = _tmp39 + wrist_1
    _tmp41 = math.sin(_tmp40)
    _tmp42 = (83427634273/20000000000000)*_tmp41*math.sin(2*wrist_2)
    _tmp43 = 2*wrist_3
    _tmp44 = math.cos(_tmp43)
    _tmp45 = math.cos(_tmp40)
    _tmp46 = math.sin(_tmp43)
    _tmp47 = _tmp20*_tmp46
    _tmp48 = -_tmp42*_tmp44 + _tmp42 + (1/20000000000000)*_tmp45*(38824076505 - 166855268546*_tmp47)
    _tmp49 = _tmp48 + (61714095293/800000000000)*math.sin(_tmp39)
    _tmp50 = _tmp49 + (3267993671/8000000000)*_tmp5
    _tmp51 = (83427634273/10000000000000)*_tmp28*_tmp41*_tmp46 - 1/10000000000000*_tmp45*(83427634273*_tmp44 + 2448992365727)
    _tmp52 = -85682365727/5000000000000*_tmp20*_tmp41
    _tmp53 = -83427634273/5000000000000*_tmp1*_tmp21
    _tmp54 = (60468099/8000000000)*_tmp16 + (60468099/8000000000)*_tmp25 + _tmp53
    _tmp55 = -_tmp37 - _tmp54 + (1087156307/1600000000)*_tmp9 + 8368172610499/10000000000000
    _tmp56 = (5580849843/800000000000)*_tmp7
    _tmp57 = -_tmp54 - _tmp56 + 4823306187503/20000000000000
    _tmp58 = (83427634273/10000000000000)*_tmp47
    _tmp59 = (85682365727/5000000000000)*_tmp28
    _tmp60 = _tmp22 + 4823306187503/20000000000000
    _tmp61 = -_tmp56 + _tmp60
    _out_0_0 = (83427634273/625000000000)*_tmp0*_tmp10*_tmp11*_tmp28*_tmp29*_tmp3*_tmp5*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp4*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp6*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp4*_tmp5 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp5*_tmp8 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp6*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp21*_tmp4*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp21*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp21*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp6*_tmp8 + (83427634273/625000000000)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp4 + (83427634273/2500000000000)*_tmp1*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp8 + (4629933812497/5000000000000)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843/200000000000)*_tmp10*_tmp11*_tmp4*_tmp5 - _tmp10*_tmp15*_tmp35 + (4629933812497/5000000000000)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843/200000000000)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099/4000000000)*_tmp10*_tmp3*_tmp6 - _tmp10*_tmp31*_tmp7 + (5580849843/200000000000)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099/4000000000)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497/5000000000000)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp31 - _tmp12*_tmp36*_tmp4 - 1087156307/800000000*_tmp13 - _tmp14*_tmp18 - 5580849843/200000000000*_tmp15 - 5580849843/400000000000*_tmp16*_tmp9 - 60468099/4000000000*_tmp17*_tmp9 - 5580849843/400000000000*_tmp17 - _tmp18*_tmp21*_tmp23 - _tmp19*_tmp4 - _tmp19*_tmp6 - _tmp2 - _tmp22*_tmp4 - _tmp22*_tmp6 - _tmp22*_tmp8 - 4629933812497/5000000000000*_tmp23 - _tmp24*_tmp33*_tmp8 - _tmp24*_tmp34 - 2057634105749/1250000000000*_tmp24 - _tmp26*_tmp33*_tmp6 - _tmp26*_tmp34 - 4629933812497/10000000000000*_tmp26 - _tmp27*_tmp33*_tmp4 - _tmp27*_tmp34 - 4629933812497/10000000000000*_tmp27 - _tmp31*_tmp32 - _tmp32*_tmp36*_tmp6 - _tmp38 + (2057634105749/1250000000000)*_tmp4*_tmp6 + (5580849843/400000000000)*_tmp4*_tmp7 + (4629933812497/10000000000000)*_tmp4*_tmp8 - 2057634105749/2500000000000*_tmp4 + (60468099/4000000000)*_tmp6*_tmp7*_tmp9 + (5580849843/400000000000)*_tmp6*_tmp7 + (4629933812497/10000000000000)*_tmp6*_tmp8 - 1087156307/800000000*_tmp6*_tmp9 - 3222591475887/1250000000000*_tmp6 - 4629933812497/20000000000000*_tmp8 + 1207067321011/400000000000
    _out_1_1 = -_tmp38 - _tmp53 + 26069441994599/10000000000000
    _out_2_2 = _tmp22 - _tmp37 + 8368172610499/10000000000000
    _out_4_4 = (83427634273/5000000000000)*(_tmp29*_tmp29) + 1182782365727/5000000000000
    return [_out_0_0, _tmp50, _tmp49, _tmp48, _tmp51, _tmp52, _tmp50, _out_1_1, _tmp55, _tmp57, _tmp58, _tmp59, _tmp49, _tmp55, _out_2_2, _tmp61, _tmp58, _tmp59, _tmp48, _tmp57, _tmp61, _tmp60, _tmp58, _tmp59, _tmp51, _tmp58, _tmp58, _tmp58, _out_4_4, 0, _tmp52, _tmp59, _tmp59, _tmp59, 0, _out_5_5]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _tmp0 = np.sin(wrist_3)
    _tmp1 = _tmp0**2
    _tmp2 = (83427634273/5000000000000)*_tmp1
    _tmp3 = np.sin(elbow)
    _tmp4 = _tmp3**2
    _tmp5 = np.sin(shoulder_lift)
    _tmp6 = _tmp5**2
    _tmp7 = np.sin(wrist_1)
    _tmp8 = _tmp7**2
    _tmp9 = np.cos(elbow)
    _tmp10 = np.cos(wrist_1)
    _tmp11 = np.cos(shoulder_lift)
    _tmp12 = _tmp11*_tmp5
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp4*_tmp6
    _tmp15 = _tmp14*_tmp7
    _tmp16 = _tmp10*_tmp3
    _tmp17 = _tmp10*_tmp12
    _tmp18 = (83427634273/1250000000000)*_tmp1
    _tmp19 = _tmp18*_tmp8
    _tmp20 = np.sin(wrist_2)
    _tmp21 = _tmp20**2
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp14*_tmp8
    _tmp24 = _tmp13*_tmp9
    _tmp25 = _tmp7*_tmp9
    _tmp26 = _tmp16*_tmp25
    _tmp27 = _tmp17*_tmp7
    _tmp28 = np.cos(wrist_2)
    _tmp29 = np.cos(wrist_3)
    _tmp30 = _tmp0*_tmp28*_tmp29
    _tmp31 = (83427634273/2500000000000)*_tmp30
    _tmp32 = _tmp3*_tmp9
    _tmp33 = (83427634273/625000000000)*_tmp1
    _tmp34 = (83427634273/2500000000000)*_tmp1*_tmp21
    _tmp35 = (83427634273/625000000000)*_tmp30
    _tmp36 = _tmp35*_tmp8
    _tmp37 = (5580849843/400000000000)*_tmp7
    _tmp38 = (60468099/4000000000)*_tmp16 + (60468099/4000000000)*_tmp25 + _tmp37 - 1087156307/800000000*_tmp9
    _tmp39 = elbow + shoulder_lift
    _tmp40 = _tmp39 + wrist_1
    _tmp41 = np.sin(_tmp40)
    _tmp42 = (83427634273/20000000000000)*_tmp41*np.sin(2*wrist_2)
    _tmp43 = 2*wrist_3
    _tmp44 = np.cos(_tmp43)
    _tmp45 = np.cos(_tmp40)
    _tmp46 = np.sin(_tmp43)
    _tmp47 = _tmp20*_tmp46
    _tmp48 = -_tmp42*_tmp44 + _tmp42 + (1/20000000000000)*_tmp45*(38824076505 - 166855268546*_tmp47)
    _tmp49 = _tmp48 + (61714095293/800000000000)*np.sin(_tmp39)
    _tmp50 = _tmp49 + (3267993671/8000000000)*_tmp5
    _tmp51 = (83427634273/10000000000000)*_tmp28*_tmp41*_tmp46 - 1/10000000000000*_tmp45*(83427634273*_tmp44 + 2448992365727)
    _tmp52 = -85682365727/5000000000000*_tmp20*_tmp41
    _tmp53 = -83427634273/5000000000000*_tmp1*_tmp21
    _tmp54 = (60468099/8000000000)*_tmp16 + (60468099/8000000000)*_tmp25 + _tmp53
    _tmp55 = -_tmp37 - _tmp54 + (1087156307/1600000000)*_tmp9 + 8368172610499/10000000000000
    _tmp56 = (5580849843/800000000000)*_tmp7
    _tmp57 = -_tmp54 - _tmp56 + 4823306187503/20000000000000
    _tmp58 = (83427634273/10000000000000)*_tmp47
    _tmp59 = (85682365727/5000000000000)*_tmp28
    _tmp60 = _tmp22 + 4823306187503/20000000000000
    _tmp61 = -_tmp56 + _tmp60
    _out_0_0 = (83427634273/625000000000)*_tmp0*_tmp10*_tmp11*_tmp28*_tmp29*_tmp3*_tmp5*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp4*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp6*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp4*_tmp5 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp5*_tmp8 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp6*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp21*_tmp4*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp21*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp21*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp6*_tmp8 + (83427634273/625000000000)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp4 + (83427634273/2500000000000)*_tmp1*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp8 + (4629933812497/5000000000000)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843/200000000000)*_tmp10*_tmp11*_tmp4*_tmp5 - _tmp10*_tmp15*_tmp35 + (4629933812497/5000000000000)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843/200000000000)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099/4000000000)*_tmp10*_tmp3*_tmp6 - _tmp10*_tmp31*_tmp7 + (5580849843/200000000000)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099/4000000000)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497/5000000000000)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp31 - _tmp12*_tmp36*_tmp4 - 1087156307/800000000*_tmp13 - _tmp14*_tmp18 - 5580849843/200000000000*_tmp15 - 5580849843/400000000000*_tmp16*_tmp9 - 60468099/4000000000*_tmp17*_tmp9 - 5580849843/400000000000*_tmp17 - _tmp18*_tmp21*_tmp23 - _tmp19*_tmp4 - _tmp19*_tmp6 - _tmp2 - _tmp22*_tmp4 - _tmp22*_tmp6 - _tmp22*_tmp8 - 4629933812497/5000000000000*_tmp23 - _tmp24*_tmp33*_tmp8 - _tmp24*_tmp34 - 2057634105749/1250000000000*_tmp24 - _tmp26*_tmp33*_tmp6 - _tmp26*_tmp34 - 4629933812497/10000000000000*_tmp26 - _tmp27*_tmp33*_tmp4 - _tmp27*_tmp34 - 4629933812497/10000000000000*_tmp27 - _tmp31*_tmp32 - _tmp32*_tmp36*_tmp6 - _tmp38 + (2057634105749/1250000000000)*_tmp4*_tmp6 + (5580849843/400000000000)*_tmp4*_tmp7 + (4629933812497/10000000000000)*_tmp4*_tmp8 - 2057634105749/2500000000000*_tmp4 + (60468099/4000000000)*_tmp6*_tmp7*_tmp9 + (5580849843/400000000000)*_tmp6*_tmp7 + (4629933812497/10000000000000)*_tmp6*_tmp8 - 1087156307/800000000*_tmp6*_tmp9 - 3222591475887/1250000000000*_tmp6 - 4629933812497/20000000000000*_tmp8 + 1207067321011/400000000000
    _out_1_1 = -_tmp38 - _tmp53 + 26069441994599/10000000000000
    _out_2_2 = _tmp22 - _tmp37 + 8368172610499/10000000000000
    _out_4_4 = (83427634273/5000000000000)*_tmp29**2 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp50, _tmp49, _tmp48, _tmp51, _tmp52, _tmp50, _out_1_1, _tmp55, _tmp57, _tmp58, _tmp59, _tmp49, _tmp55, _out_2_2, _tmp61, _tmp58, _tmp59, _tmp48, _tmp57, _tmp61, _tmp60, _tmp58, _tmp59, _tmp51, _tmp58, _tmp58, _tmp58, _out_4_4, 0, _tmp52, _tmp59, _tmp59, _tmp59, 0, _out_5_5]


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6). Operations after CSE: 446.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((6, 6))
    return _batched(_mass_matrix_rows, (_q, _p,), (6, 6))


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    _tmp0 = elbow + wrist_1
    _tmp1 = _tmp0 + shoulder_lift
    _tmp2 = math.sin(_tmp1)
    _tmp3 = math.sin(wrist_2)
    _tmp4 = 2*wrist_3
    _tmp5 = math.sin(_tmp4)
    _tmp6 = (83427634273/10000000000000)*_tmp5*(wrist_2_dot*wrist_2_dot)
    _tmp7 = (1/10000000000000)*elbow_dot
    _tmp8 = 2*wrist_2
    _tmp9 = math.cos(_tmp4)
    _tmp10 = 83427634273*_tmp9
    _tmp11 = _tmp10*math.cos(_tmp8)
    _tmp12 = wrist_2 + wrist_3
    _tmp13 = wrist_2 - wrist_3
    _tmp14 = _tmp2*wrist_2_dot*(-_tmp11 + 166855268546*math.cos(_tmp12)*math.cos(_tmp13) + 2448992365727)
    _tmp15 = (1/10000000000000)*shoulder_lift_dot
    _tmp16 = (1/10000000000000)*wrist_1_dot
    _tmp17 = math.sin(_tmp8)
    _tmp18 = 83427634273*_tmp17*_tmp2*_tmp5
    _tmp19 = -_tmp18
    _tmp20 = math.cos(_tmp1)
    _tmp21 = 2*_tmp20*_tmp3
    _tmp22 = wrist_3_dot*(-_tmp19 - _tmp21*(_tmp10 + 85682365727))
    _tmp23 = math.cos(wrist_2)
    _tmp24 = _tmp2*_tmp23
    _tmp25 = 85682365727*_tmp24
    _tmp26 = 83427634273*_tmp20
    _tmp27 = _tmp10*_tmp24 + _tmp26*_tmp5
    _tmp28 = wrist_2_dot*wrist_3_dot
    _tmp29 = 166855268546*_tmp5
    _tmp30 = _tmp17*_tmp26*(1 - _tmp9) + _tmp2*(_tmp29*_tmp3 - 38824076505)
    _tmp31 = _tmp30*wrist_1_dot
    _tmp32 = (wrist_1_dot*wrist_1_dot)
    _tmp33 = math.cos(elbow)
    _tmp34 = math.cos(shoulder_lift)
    _tmp35 = math.cos(wrist_1)
    _tmp36 = math.sin(wrist_3)
    _tmp37 = (_tmp36*_tmp36)
    _tmp38 = 333710537092*_tmp37
    _tmp39 = _tmp23*_tmp3
    _tmp40 = _tmp38*_tmp39
    _tmp41 = _tmp35*_tmp40
    _tmp42 = math.cos(wrist_3)
    _tmp43 = _tmp36*_tmp42
    _tmp44 = 333710537092*_tmp43
    _tmp45 = _tmp3*_tmp44
    _tmp46 = math.sin(wrist_1)
    _tmp47 = _tmp34*_tmp46
    _tmp48 = math.sin(shoulder_lift)
    _tmp49 = 38824076505*_tmp35
    _tmp50 = math.sin(elbow)
    _tmp51 = _tmp33*(_tmp34*_tmp41 + 1542852382325*_tmp34 + _tmp47*(_tmp45 - 38824076505) + _tmp48*(333710537092*_tmp3*_tmp35*_tmp36*_tmp42 - _tmp40*_tmp46 - _tmp49)) + _tmp50*(333710537092*_tmp3*_tmp34*_tmp35*_tmp36*_tmp42 - _tmp34*_tmp49 - _tmp40*_tmp47 - _tmp41*_tmp48 - _tmp45*_tmp46*_tmp48 + 38824076505*_tmp46*_tmp48 - 1542852382325*_tmp48)
    _tmp52 = (elbow_dot*elbow_dot)
    _tmp53 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp54 = (_tmp50*_tmp50)
    _tmp55 = _tmp23*_tmp36
    _tmp56 = _tmp54*_tmp55
    _tmp57 = (_tmp48*_tmp48)
    _tmp58 = (_tmp46*_tmp46)
    _tmp59 = _tmp33*_tmp50
    _tmp60 = _tmp42*_tmp59
    _tmp61 = 2*_tmp57
    _tmp62 = 2*_tmp58
    _tmp63 = _tmp34*_tmp48
    _tmp64 = _tmp42*_tmp63
    _tmp65 = 2*_tmp54
    _tmp66 = _tmp35*_tmp46
    _tmp67 = _tmp42*_tmp66
    _tmp68 = _tmp23*_tmp59
    _tmp69 = _tmp63*_tmp68
    _tmp70 = 2*_tmp36
    _tmp71 = _tmp66*_tmp68
    _tmp72 = _tmp47*_tmp48
    _tmp73 = _tmp35*_tmp72
    _tmp74 = _tmp57*_tmp58
    _tmp75 = 4*_tmp74
    _tmp76 = -4*_tmp23*_tmp33*_tmp34*_tmp36*_tmp48*_tmp50*_tmp58 - 4*_tmp23*_tmp33*_tmp35*_tmp36*_tmp46*_tmp50*_tmp57 - 4*_tmp23*_tmp34*_tmp35*_tmp36*_tmp46*_tmp48*_tmp54 - 2*_tmp23*_tmp36*_tmp54*_tmp57 - 2*_tmp23*_tmp36*_tmp54*_tmp58 - 2*_tmp23*_tmp36*_tmp57*_tmp58 - 4*_tmp33*_tmp42*_tmp50*_tmp57*_tmp58 - _tmp33*_tmp42*_tmp50 - 4*_tmp34*_tmp42*_tmp48*_tmp54*_tmp58 - _tmp34*_tmp42*_tmp48 - 4*_tmp35*_tmp42*_tmp46*_tmp54*_tmp57 - _tmp35*_tmp42*_tmp46 + _tmp55*_tmp57 + _tmp55*_tmp58 + 2*_tmp55*_tmp73 + _tmp56*_tmp75 + _tmp56 + _tmp60*_tmp61 + _tmp60*_tmp62 + 4*_tmp60*_tmp73 + _tmp61*_tmp67 + _tmp62*_tmp64 + _tmp64*_tmp65 + _tmp65*_tmp67 + _tmp69*_tmp70 + _tmp70*_tmp71
    _tmp77 = shoulder_pan_dot*wrist_2_dot
    _tmp78 = _tmp3*_tmp36
    _tmp79 = _tmp23*_tmp63
    _tmp80 = _tmp23*_tmp66
    _tmp81 = (_tmp3*_tmp3)
    _tmp82 = _tmp43*_tmp81
    _tmp83 = _tmp58*_tmp82
    _tmp84 = _tmp54*_tmp57
    _tmp85 = 4*_tmp43
    _tmp86 = _tmp43*_tmp54
    _tmp87 = _tmp58*_tmp86
    _tmp88 = 4*_tmp37
    _tmp89 = _tmp57*_tmp68
    _tmp90 = 4*_tmp58
    _tmp91 = _tmp37*_tmp90
    _tmp92 = _tmp54*_tmp79
    _tmp93 = 4*_tmp80
    _tmp94 = _tmp37*_tmp93
    _tmp95 = _tmp59*_tmp63
    _tmp96 = 8*_tmp43
    _tmp97 = 2*_tmp43*_tmp81
    _tmp98 = _tmp57*_tmp59
    _tmp99 = _tmp54*_tmp72
    _tmp100 = _tmp35*_tmp99
    _tmp101 = _tmp100*_tmp96 - 4*_tmp23*_tmp33*_tmp34*_tmp35*_tmp46*_tmp48*_tmp50 - 8*_tmp23*_tmp33*_tmp37*_tmp50*_tmp57*_tmp58 - 2*_tmp23*_tmp33*_tmp37*_tmp50 - 2*_tmp23*_tmp33*_tmp50*_tmp57 - 2*_tmp23*_tmp33*_tmp50*_tmp58 - 8*_tmp23*_tmp34*_tmp37*_tmp48*_tmp54*_tmp58 - 2*_tmp23*_tmp34*_tmp37*_tmp48 - 2*_tmp23*_tmp34*_tmp48*_tmp54 - 2*_tmp23*_tmp34*_tmp48*_tmp58 - 8*_tmp23*_tmp35*_tmp37*_tmp46*_tmp54*_tmp57 - 2*_tmp23*_tmp35*_tmp37*_tmp46 - 2*_tmp23*_tmp35*_tmp46*_tmp54 - 2*_tmp23*_tmp35*_tmp46*_tmp57 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50*_tmp58*_tmp81 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50*_tmp57*_tmp81 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48*_tmp54*_tmp81 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48 - 8*_tmp36*_tmp42*_tmp54*_tmp57*_tmp58 - 2*_tmp36*_tmp42*_tmp54*_tmp57*_tmp81 - 2*_tmp36*_tmp42*_tmp54*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp54 - 2*_tmp36*_tmp42*_tmp57*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp57 - 2*_tmp36*_tmp42*_tmp58 + 8*_tmp37*_tmp68*_tmp73 + _tmp43 + _tmp54*_tmp82 + _tmp54*_tmp94 + _tmp57*_tmp82 + _tmp57*_tmp94 + _tmp58*_tmp95*_tmp96 + _tmp59*_tmp66*_tmp97 + _tmp66*_tmp96*_tmp98 + _tmp68*_tmp75 + _tmp68*_tmp91 + _tmp68 + _tmp73*_tmp97 + _tmp74*_tmp85 + _tmp79*_tmp91 + _tmp79 + _tmp80 + 4*_tmp83*_tmp84 + _tmp83 + _tmp84*_tmp85 + _tmp84*_tmp93 + 4*_tmp87 + _tmp88*_tmp89 + _tmp88*_tmp92 + _tmp90*_tmp92 + _tmp95*_tmp97
    _tmp102 = shoulder_pan_dot*wrist_3_dot
    _tmp103 = 139521246075*_tmp35
    _tmp104 = 279042492150*_tmp35
    _tmp105 = _tmp104*_tmp54
    _tmp106 = _tmp46*_tmp59
    _tmp107 = _tmp54*_tmp63
    _tmp108 = 279042492150*_tmp72
    _tmp109 = 279042492150*_tmp106
    _tmp110 = _tmp46*_tmp50
    _tmp111 = 151170247500*_tmp110
    _tmp112 = _tmp33*_tmp35
    _tmp113 = 151170247500*_tmp112
    _tmp114 = _tmp33*_tmp72
    _tmp115 = _tmp35*_tmp50*_tmp63
    _tmp116 = 667421074184*_tmp37
    _tmp117 = _tmp116*_tmp59
    _tmp118 = _tmp116*_tmp63
    _tmp119 = _tmp116*_tmp66
    _tmp120 = 9259867624994*_tmp66
    _tmp121 = 9259867624994*_tmp58
    _tmp122 = _tmp66*_tmp84
    _tmp123 = 18519735249988*_tmp58
    _tmp124 = 1334842148368*_tmp37
    _tmp125 = _tmp107*_tmp124
    _tmp126 = _tmp124*_tmp66
    _tmp127 = _tmp124*_tmp98
    _tmp128 = _tmp124*_tmp58
    _tmp129 = _tmp38*_tmp81
    _tmp130 = 667421074184*_tmp23
    _tmp131 = _tmp130*_tmp43
    _tmp132 = 1334842148368*_tmp23
    _tmp133 = _tmp43*_tmp84
    _tmp134 = _tmp132*_tmp43
    _tmp135 = _tmp54*_tmp81
    _tmp136 = _tmp57*_tmp81
    _tmp137 = _tmp58*_tmp81
    _tmp138 = 2669684296736*_tmp37
    _tmp139 = _tmp138*_tmp58
    _tmp140 = _tmp124*_tmp81
    _tmp141 = 2669684296736*_tmp23
    _tmp142 = _tmp59*_tmp73
    _tmp143 = 1334842148368*_tmp43
    _tmp144 = 2669684296736*_tmp43
    _tmp145 = -_tmp100*_tmp141*_tmp43 - _tmp103 - _tmp107*_tmp123 + _tmp107*_tmp139 + _tmp111 - _tmp113 + _tmp117*_tmp136 + _tmp117*_tmp137 + _tmp117 + _tmp118*_tmp135 + _tmp118*_tmp137 + _tmp118 + _tmp119*_tmp135 + _tmp119*_tmp136 + _tmp119 + _tmp120*_tmp54 + _tmp120*_tmp57 + _tmp121*_tmp59 + _tmp121*_tmp63 + _tmp122*_tmp138 - _tmp122*_tmp140 - 18519735249988*_tmp122 - _tmp123*_tmp98 - _tmp125*_tmp137 - _tmp125 - _tmp126*_tmp54 - _tmp126*_tmp57 - _tmp127*_tmp137 - _tmp127 - _tmp128*_tmp59 - _tmp128*_tmp63 - _tmp129*_tmp59 - _tmp129*_tmp63 - _tmp129*_tmp66 + _tmp130*_tmp86 + _tmp131*_tmp57 + _tmp131*_tmp58 - _tmp132*_tmp133 - _tmp132*_tmp87 + _tmp133*_tmp141*_tmp58 + _tmp134*_tmp73 - _tmp134*_tmp74 - _tmp138*_tmp142 + _tmp139*_tmp98 + _tmp140*_tmp142 + 18519735249988*_tmp142 + _tmp143*_tmp69 + _tmp143*_tmp71 - _tmp144*_tmp58*_tmp69 - _tmp144*_tmp66*_tmp89 - _tmp23*_tmp44 - 4629933812497*_tmp66
    _tmp146 = -_tmp111*_tmp57 + _tmp113*_tmp57 + 151170247500*_tmp114 + 151170247500*_tmp115 + _tmp145
    _tmp147 = _tmp103*_tmp54 + _tmp103*_tmp57 + _tmp104*_tmp95 - _tmp105*_tmp57 + 139521246075*_tmp106 + 9259867624994*_tmp107 - _tmp108*_tmp54 - _tmp109*_tmp57 + _tmp146 - 4629933812497*_tmp59 - 4629933812497*_tmp63 + 139521246075*_tmp72 + 9259867624994*_tmp98
    _tmp148 = _tmp16*shoulder_pan_dot
    _tmp149 = 13589453837500*_tmp50
    _tmp150 = _tmp33*_tmp63
    _tmp151 = 558084984300*_tmp35
    _tmp152 = _tmp104*_tmp57 + _tmp105 - 558084984300*_tmp106*_tmp57 + 32922145691984*_tmp107 + _tmp108 + _tmp109 - _tmp149 - _tmp151*_tmp84 + _tmp151*_tmp95 - 16461072845992*_tmp59 + 32922145691984*_tmp98 - 558084984300*_tmp99
    _tmp153 = _tmp146 + _tmp149*_tmp57 - 13589453837500*_tmp150 + _tmp152 - 16461072845992*_tmp63
    _tmp154 = _tmp7*shoulder_pan_dot
    _tmp155 = 302340495000*_tmp57
    _tmp156 = -_tmp110*_tmp155 + _tmp112*_tmp155 + 302340495000*_tmp114 + 302340495000*_tmp115 + _tmp145 - 27178907675000*_tmp150 + _tmp152 + 27178907675000*_tmp50*_tmp57 - 51561463614192*_tmp63
    _tmp157 = _tmp15*shoulder_pan_dot
    _tmp158 = math.cos(_tmp0)
    _tmp159 = 1700*_tmp158 + 1569*_tmp35
    _tmp160 = (3556947/800000000000)*_tmp159
    _tmp161 = 3556947*_tmp158 + 319751855*_tmp50
    _tmp162 = (17/8000000000)*_tmp161
    _tmp163 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp164 = (1/20000000000000)*_tmp163
    _tmp165 = elbow_dot*wrist_1_dot
    _tmp166 = (3556947/400000000000)*_tmp159
    _tmp167 = shoulder_lift_dot*wrist_1_dot
    _tmp168 = elbow_dot*shoulder_lift_dot
    _tmp169 = _tmp11*_tmp2 + _tmp2*(166855268546*math.sin(_tmp12)*math.sin(_tmp13) + 2448992365727) + _tmp20*_tmp23*_tmp29
    _tmp170 = _tmp10 - 85682365727
    _tmp171 = (_tmp42*_tmp42)
    _tmp172 = 83427634273*_tmp171
    _tmp173 = (1/2500000000000)*_tmp3
    _tmp174 = (83427634273/2500000000000)*elbow_dot
    _tmp175 = _tmp37*_tmp39*wrist_2_dot
    _tmp176 = _tmp82*wrist_3_dot
    _tmp177 = (83427634273/2500000000000)*shoulder_lift_dot
    _tmp178 = (83427634273/2500000000000)*wrist_1_dot
    _tmp179 = (1/10000000000000)*_tmp102*(-_tmp170*_tmp21 + _tmp18) - 1/10000000000000*_tmp169*_tmp77 + _tmp173*_tmp28*(_tmp172 - 84555000000) + _tmp174*_tmp175 + _tmp174*_tmp176 + _tmp175*_tmp177 + _tmp175*_tmp178 + _tmp176*_tmp177 + _tmp176*_tmp178 + _tmp23*_tmp6
    _tmp180 = (5580849843/800000000000)*_tmp35
    _tmp181 = (5580849843/400000000000)*_tmp35
    _tmp182 = _tmp173*elbow_dot
    _tmp183 = wrist_3_dot*(_tmp172 + 1127365727)
    _tmp184 = _tmp173*_tmp183
    _tmp185 = _tmp39*(_tmp171 - 1)
    _tmp186 = (83427634273/2500000000000)*_tmp185
    _tmp187 = (83427634273/5000000000000)*_tmp52
    _tmp188 = (83427634273/5000000000000)*_tmp185
    _tmp189 = (1/5000000000000)*_tmp25 + (1/5000000000000)*_tmp27
    _tmp190 = (83427634273/5000000000000)*_tmp163
    _tmp191 = wrist_2_dot*(83427634273*_tmp37 - 84555000000)
    _tmp192 = _tmp173*_tmp191
    _tmp193 = _tmp43*((_tmp23*_tmp23) - 1)
    _tmp194 = (83427634273/2500000000000)*_tmp193
    _tmp195 = (83427634273/5000000000000)*_tmp193
    _tmp196 = _tmp170*_tmp21 + _tmp19
    _out_0_0 = -83427634273/2500000000000*_tmp101*_tmp102 + _tmp14*_tmp15 + _tmp14*_tmp16 + _tmp14*_tmp7 + _tmp147*_tmp148 + _tmp15*_tmp22 + _tmp15*_tmp31 + _tmp153*_tmp154 + _tmp156*_tmp157 + _tmp16*_tmp22 - _tmp2*_tmp3*_tmp6 + _tmp22*_tmp7 + (1/5000000000000)*_tmp28*(-_tmp25 + _tmp27) + (1/20000000000000)*_tmp30*_tmp32 + _tmp31*_tmp7 + (1/20000000000000)*_tmp51*_tmp52 + _tmp51*_tmp7*shoulder_lift_dot + (1/20000000000000)*_tmp53*(8169984177500*_tmp34 + _tmp51) - 83427634273/2500000000000*_tmp76*_tmp77*_tmp78
    _out_1_0 = -_tmp156*_tmp164 - _tmp160*_tmp32 - 17/4000000000*_tmp161*_tmp168 - _tmp162*_tmp52 - _tmp165*_tmp166 - _tmp166*_tmp167 + _tmp179
    _out_2_0 = -_tmp153*_tmp164 + _tmp162*_tmp53 - _tmp165*_tmp181 - _tmp167*_tmp181 + _tmp179 - _tmp180*_tmp32
    _out_3_0 = -_tmp147*_tmp164 + _tmp160*_tmp53 + _tmp168*_tmp181 + _tmp179 + _tmp180*_tmp52
    _out_4_0 = _tmp102*_tmp189 + _tmp148*_tmp169 + _tmp154*_tmp169 + _tmp157*_tmp169 + _tmp165*_tmp186 + _tmp167*_tmp186 + _tmp168*_tmp186 + _tmp182*_tmp183 + _tmp184*shoulder_lift_dot + _tmp184*wrist_1_dot + _tmp185*_tmp187 + _tmp188*_tmp32 + _tmp188*_tmp53 + _tmp190*_tmp76*_tmp78 - 83427634273/5000000000000*_tmp28*_tmp5
    _out_5_0 = _tmp101*_tmp190 + _tmp148*_tmp196 + _tmp154*_tmp196 + _tmp157*_tmp196 + _tmp165*_tmp194 + _tmp167*_tmp194 + _tmp168*_tmp194 + _tmp182*_tmp191 + _tmp187*_tmp193 - _tmp189*_tmp77 + _tmp192*shoulder_lift_dot + _tmp192*wrist_1_dot + _tmp195*_tmp32 + _tmp195*_tmp53 + _tmp6
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    _tmp0 = elbow + wrist_1
    _tmp1 = _tmp0 + shoulder_lift
    _tmp2 = np.sin(_tmp1)
    _tmp3 = np.sin(wrist_2)
    _tmp4 = 2*wrist_3
    _tmp5 = np.sin(_tmp4)
    _tmp6 = (83427634273/10000000000000)*_tmp5*wrist_2_dot**2
    _tmp7 = (1/10000000000000)*elbow_dot
    _tmp8 = 2*wrist_2
    _tmp9 = np.cos(_tmp4)
    _tmp10 = 83427634273*_tmp9
    _tmp11 = _tmp10*np.cos(_tmp8)
    _tmp12 = wrist_2 + wrist_3
    _tmp13 = wrist_2 - wrist_3
    _tmp14 = _tmp2*wrist_2_dot*(-_tmp11 + 166855268546*np.cos(_tmp12)*np.cos(_tmp13) + 2448992365727)
    _tmp15 = (1/10000000000000)*shoulder_lift_dot
    _tmp16 = (1/10000000000000)*wrist_1_dot
    _tmp17 = np.sin(_tmp8)
    _tmp18 = 83427634273*_tmp17*_tmp2*_tmp5
    _tmp19 = -_tmp18
    _tmp20 = np.cos(_tmp1)
    _tmp21 = 2*_tmp20*_tmp3
    _tmp22 = wrist_3_dot*(-_tmp19 - _tmp21*(_tmp10 + 85682365727))
    _tmp23 = np.cos(wrist_2)
    _tmp24 = _tmp2*_tmp23
    _tmp25 = 85682365727*_tmp24
    _tmp26 = 83427634273*_tmp20
    _tmp27 = _tmp10*_tmp24 + _tmp26*_tmp5
    _tmp28 = wrist_2_dot*wrist_3_dot
    _tmp29 = 166855268546*_tmp5
    _tmp30 = _tmp17*_tmp26*(1 - _tmp9) + _tmp2*(_tmp29*_tmp3 - 38824076505)
    _tmp31 = _tmp30*wrist_1_dot
    _tmp32 = wrist_1_dot**2
    _tmp33 = np.cos(elbow)
    _tmp34 = np.cos(shoulder_lift)
    _tmp35 = np.cos(wrist_1)
    _tmp36 = np.sin(wrist_3)
    _tmp37 = _tmp36**2
    _tmp38 = 333710537092*_tmp37
    _tmp39 = _tmp23*_tmp3
    _tmp40 = _tmp38*_tmp39
    _tmp41 = _tmp35*_tmp40
    _tmp42 = np.cos(wrist_3)
    _tmp43 = _tmp36*_tmp42
    _tmp44 = 333710537092*_tmp43
    _tmp45 = _tmp3*_tmp44
    _tmp46 = np.sin(wrist_1)
    _tmp47 = _tmp34*_tmp46
    _tmp48 = np.sin(shoulder_lift)
    _tmp49 = 38824076505*_tmp35
    _tmp50 = np.sin(elbow)
    _tmp51 = _tmp33*(_tmp34*_tmp41 + 1542852382325*_tmp34 + _tmp47*(_tmp45 - 38824076505) + _tmp48*(333710537092*_tmp3*_tmp35*_tmp36*_tmp42 - _tmp40*_tmp46 - _tmp49)) + _tmp50*(333710537092*_tmp3*_tmp34*_tmp35*_tmp36*_tmp42 - _tmp34*_tmp49 - _tmp40*_tmp47 - _tmp41*_tmp48 - _tmp45*_tmp46*_tmp48 + 38824076505*_tmp46*_tmp48 - 1542852382325*_tmp48)
    _tmp52 = elbow_dot**2
    _tmp53 = shoulder_lift_dot**2
    _tmp54 = _tmp50**2
    _tmp55 = _tmp23*_tmp36
    _tmp56 = _tmp54*_tmp55
    _tmp57 = _tmp48**2
    _tmp58 = _tmp46**2
    _tmp59 = _tmp33*_tmp50
    _tmp60 = _tmp42*_tmp59
    _tmp61 = 2*_tmp57
    _tmp62 = 2*_tmp58
    _tmp63 = _tmp34*_tmp48
    _tmp64 = _tmp42*_tmp63
    _tmp65 = 2*_tmp54
    _tmp66 = _tmp35*_tmp46
    _tmp67 = _tmp42*_tmp66
    _tmp68 = _tmp23*_tmp59
    _tmp69 = _tmp63*_tmp68
    _tmp70 = 2*_tmp36
    _tmp71 = _tmp66*_tmp68
    _tmp72 = _tmp47*_tmp48
    _tmp73 = _tmp35*_tmp72
    _tmp74 = _tmp57*_tmp58
    _tmp75 = 4*_tmp74
    _tmp76 = -4*_tmp23*_tmp33*_tmp34*_tmp36*_tmp48*_tmp50*_tmp58 - 4*_tmp23*_tmp33*_tmp35*_tmp36*_tmp46*_tmp50*_tmp57 - 4*_tmp23*_tmp34*_tmp35*_tmp36*_tmp46*_tmp48*_tmp54 - 2*_tmp23*_tmp36*_tmp54*_tmp57 - 2*_tmp23*_tmp36*_tmp54*_tmp58 - 2*_tmp23*_tmp36*_tmp57*_tmp58 - 4*_tmp33*_tmp42*_tmp50*_tmp57*_tmp58 - _tmp33*_tmp42*_tmp50 - 4*_tmp34*_tmp42*_tmp48*_tmp54*_tmp58 - _tmp34*_tmp42*_tmp48 - 4*_tmp35*_tmp42*_tmp46*_tmp54*_tmp57 - _tmp35*_tmp42*_tmp46 + _tmp55*_tmp57 + _tmp55*_tmp58 + 2*_tmp55*_tmp73 + _tmp56*_tmp75 + _tmp56 + _tmp60*_tmp61 + _tmp60*_tmp62 + 4*_tmp60*_tmp73 + _tmp61*_tmp67 + _tmp62*_tmp64 + _tmp64*_tmp65 + _tmp65*_tmp67 + _tmp69*_tmp70 + _tmp70*_tmp71
    _tmp77 = shoulder_pan_dot*wrist_2_dot
    _tmp78 = _tmp3*_tmp36
    _tmp79 = _tmp23*_tmp63
    _tmp80 = _tmp23*_tmp66
    _tmp81 = _tmp3**2
    _tmp82 = _tmp43*_tmp81
    _tmp83 = _tmp58*_tmp82
    _tmp84 = _tmp54*_tmp57
    _tmp85 = 4*_tmp43
    _tmp86 = _tmp43*_tmp54
    _tmp87 = _tmp58*_tmp86
    _tmp88 = 4*_tmp37
    _tmp89 = _tmp57*_tmp68
    _tmp90 = 4*_tmp58
    _tmp91 = _tmp37*_tmp90
    _tmp92 = _tmp54*_tmp79
    _tmp93 = 4*_tmp80
    _tmp94 = _tmp37*_tmp93
    _tmp95 = _tmp59*_tmp63
    _tmp96 = 8*_tmp43
    _tmp97 = 2*_tmp43*_tmp81
    _tmp98 = _tmp57*_tmp59
    _tmp99 = _tmp54*_tmp72
    _tmp100 = _tmp35*_tmp99
    _tmp101 = _tmp100*_tmp96 - 4*_tmp23*_tmp33*_tmp34*_tmp35*_tmp46*_tmp48*_tmp50 - 8*_tmp23*_tmp33*_tmp37*_tmp50*_tmp57*_tmp58 - 2*_tmp23*_tmp33*_tmp37*_tmp50 - 2*_tmp23*_tmp33*_tmp50*_tmp57 - 2*_tmp23*_tmp33*_tmp50*_tmp58 - 8*_tmp23*_tmp34*_tmp37*_tmp48*_tmp54*_tmp58 - 2*_tmp23*_tmp34*_tmp37*_tmp48 - 2*_tmp23*_tmp34*_tmp48*_tmp54 - 2*_tmp23*_tmp34*_tmp48*_tmp58 - 8*_tmp23*_tmp35*_tmp37*_tmp46*_tmp54*_tmp57 - 2*_tmp23*_tmp35*_tmp37*_tmp46 - 2*_tmp23*_tmp35*_tmp46*_tmp54 - 2*_tmp23*_tmp35*_tmp46*_tmp57 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50*_tmp58*_tmp81 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50*_tmp57*_tmp81 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48*_tmp54*_tmp81 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48 - 8*_tmp36*_tmp42*_tmp54*_tmp57*_tmp58 - 2*_tmp36*_tmp42*_tmp54*_tmp57*_tmp81 - 2*_tmp36*_tmp42*_tmp54*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp54 - 2*_tmp36*_tmp42*_tmp57*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp57 - 2*_tmp36*_tmp42*_tmp58 + 8*_tmp37*_tmp68*_tmp73 + _tmp43 + _tmp54*_tmp82 + _tmp54*_tmp94 + _tmp57*_tmp82 + _tmp57*_tmp94 + _tmp58*_tmp95*_tmp96 + _tmp59*_tmp66*_tmp97 + _tmp66*_tmp96*_tmp98 + _tmp68*_tmp75 + _tmp68*_tmp91 + _tmp68 + _tmp73*_tmp97 + _tmp74*_tmp85 + _tmp79*_tmp91 + _tmp79 + _tmp80 + 4*_tmp83*_tmp84 + _tmp83 + _tmp84*_tmp85 + _tmp84*_tmp93 + 4*_tmp87 + _tmp88*_tmp89 + _tmp88*_tmp92 + _tmp90*_tmp92 + _tmp95*_tmp97
    _tmp102 = shoulder_pan_dot*wrist_3_dot
    _tmp103 = 139521246075*_tmp35
    _tmp104 = 279042492150*_tmp35
    _tmp105 = _tmp104*_tmp54
    _tmp106 = _tmp46*_tmp59
    _tmp107 = _tmp54*_tmp63
    _tmp108 = 279042492150*_tmp72
    _tmp109 = 279042492150*_tmp106
    _tmp110 = _tmp46*_tmp50
    _tmp111 = 151170247500*_tmp110
    _tmp112 = _tmp33*_tmp35
    _tmp113 = 151170247500*_tmp112
    _tmp114 = _tmp33*_tmp72
    _tmp115 = _tmp35*_tmp50*_tmp63
    _tmp116 = 667421074184*_tmp37
    _tmp117 = _tmp116*_tmp59
    _tmp118 = _tmp116*_tmp63
    _tmp119 = _tmp116*_tmp66
    _tmp120 = 9259867624994*_tmp66
    _tmp121 = 9259867624994*_tmp58
    _tmp122 = _tmp66*_tmp84
    _tmp123 = 18519735249988*_tmp58
    _tmp124 = 1334842148368*_tmp37
    _tmp125 = _tmp107*_tmp124
    _tmp126 = _tmp124*_tmp66
    _tmp127 = _tmp124*_tmp98
    _tmp128 = _tmp124*_tmp58
    _tmp129 = _tmp38*_tmp81
    _tmp130 = 667421074184*_tmp23
    _tmp131 = _tmp130*_tmp43
    _tmp132 = 1334842148368*_tmp23
    _tmp133 = _tmp43*_tmp84
    _tmp134 = _tmp132*_tmp43
    _tmp135 = _tmp54*_tmp81
    _tmp136 = _tmp57*_tmp81
    _tmp137 = _tmp58*_tmp81
    _tmp138 = 2669684296736*_tmp37
    _tmp139 = _tmp138*_tmp58
    _tmp140 = _tmp124*_tmp81
    _tmp141 = 2669684296736*_tmp23
    _tmp142 = _tmp59*_tmp73
    _tmp143 = 1334842148368*_tmp43
    _tmp144 = 2669684296736*_tmp43
    _tmp145 = -_tmp100*_tmp141*_tmp43 - _tmp103 - _tmp107*_tmp123 + _tmp107*_tmp139 + _tmp111 - _tmp113 + _tmp117*_tmp136 + _tmp117*_tmp137 + _tmp117 + _tmp118*_tmp135 + _tmp118*_tmp137 + _tmp118 + _tmp119*_tmp135 + _tmp119*_tmp136 + _tmp119 + _tmp120*_tmp54 + _tmp120*_tmp57 + _tmp121*_tmp59 + _tmp121*_tmp63 + _tmp122*_tmp138 - _tmp122*_tmp140 - 18519735249988*_tmp122 - _tmp123*_tmp98 - _tmp125*_tmp137 - _tmp125 - _tmp126*_tmp54 - _tmp126*_tmp57 - _tmp127*_tmp137 - _tmp127 - _tmp128*_tmp59 - _tmp128*_tmp63 - _tmp129*_tmp59 - _tmp129*_tmp63 - _tmp129*_tmp66 + _tmp130*_tmp86 + _tmp131*_tmp57 + _tmp131*_tmp58 - _tmp132*_tmp133 - _tmp132*_tmp87 + _tmp133*_tmp141*_tmp58 + _tmp134*_tmp73 - _tmp134*_tmp74 - _tmp138*_tmp142 + _tmp139*_tmp98 + _tmp140*_tmp142 + 18519735249988*_tmp142 + _tmp143*_tmp69 + _tmp143*_tmp71 - _tmp144*_tmp58*_tmp69 - _tmp144*_tmp66*_tmp89 - _tmp23*_tmp44 - 4629933812497*_tmp66
    _tmp146 = -_tmp111*_tmp57 + _tmp113*_tmp57 + 151170247500*_tmp114 + 151170247500*_tmp115 + _tmp145
    _tmp147 = _tmp103*_tmp54 + _tmp103*_tmp57 + _tmp104*_tmp95 - _tmp105*_tmp57 + 139521246075*_tmp106 + 9259867624994*_tmp107 - _tmp108*_tmp54 - _tmp109*_tmp57 + _tmp146 - 4629933812497*_tmp59 - 4629933812497*_tmp63 + 139521246075*_tmp72 + 9259867624994*_tmp98
    _tmp148 = _tmp16*shoulder_pan_dot
    _tmp149 = 13589453837500*_tmp50
    _tmp150 = _tmp33*_tmp63
    _tmp151 = 558084984300*_tmp35
    _tmp152 = _tmp104*_tmp57 + _tmp105 - 558084984300*_tmp106*_tmp57 + 32922145691984*_tmp107 + _tmp108 + _tmp109 - _tmp149 - _tmp151*_tmp84 + _tmp151*_tmp95 - 16461072845992*_tmp59 + 32922145691984*_tmp98 - 558084984300*_tmp99
    _tmp153 = _tmp146 + _tmp149*_tmp57 - 13589453837500*_tmp150 + _tmp152 - 16461072845992*_tmp63
    _tmp154 = _tmp7*shoulder_pan_dot
    _tmp155 = 302340495000*_tmp57
    _tmp156 = -_tmp110*_tmp155 + _tmp112*_tmp155 + 302340495000*_tmp114 + 302340495000*_tmp115 + _tmp145 - 27178907675000*_tmp150 + _tmp152 + 27178907675000*_tmp50*_tmp57 - 51561463614192*_tmp63
    _tmp157 = _tmp15*shoulder_pan_dot
    _tmp158 = np.cos(_tmp0)
    _tmp159 = 1700*_tmp158 + 1569*_tmp35
    _tmp160 = (3556947/800000000000)*_tmp159
    _tmp161 = 3556947*_tmp158 + 319751855*_tmp50
    _tmp162 = (17/8000000000)*_tmp161
    _tmp163 = shoulder_pan_dot**2
    _tmp164 = (1/20000000000000)*_tmp163
    _tmp165 = elbow_dot*wrist_1_dot
    _tmp166 = (3556947/400000000000)*_tmp159
    _tmp167 = shoulder_lift_dot*wrist_1_dot
    _tmp168 = elbow_dot*shoulder_lift_dot
    _tmp169 = _tmp11*_tmp2 + _tmp2*(166855268546*np.sin(_tmp12)*np.sin(_tmp13) + 2448992365727) + _tmp20*_tmp23*_tmp29
    _tmp170 = _tmp10 - 85682365727
    _tmp171 = _tmp42**2
    _tmp172 = 83427634273*_tmp171
    _tmp173 = (1/2500000000000)*_tmp3
    _tmp174 = (83427634273/2500000000000)*elbow_dot
    _tmp175 = _tmp37*_tmp39*wrist_2_dot
    _tmp176 = _tmp82*wrist_3_dot
    _tmp177 = (83427634273/2500000000000)*shoulder_lift_dot
    _tmp178 = (83427634273/2500000000000)*wrist_1_dot
    _tmp179 = (1/10000000000000)*_tmp102*(-_tmp170*_tmp21 + _tmp18) - 1/10000000000000*_tmp169*_tmp77 + _tmp173*_tmp28*(_tmp172 - 84555000000) + _tmp174*_tmp175 + _tmp174*_tmp176 + _tmp175*_tmp177 + _tmp175*_tmp178 + _tmp176*_tmp177 + _tmp176*_tmp178 + _tmp23*_tmp6
    _tmp180 = (5580849843/800000000000)*_tmp35
    _tmp181 = (5580849843/400000000000)*_tmp35
    _tmp182 = _tmp173*elbow_dot
    _tmp183 = wrist_3_dot*(_tmp172 + 1127365727)
    _tmp184 = _tmp173*_tmp183
    _tmp185 = _tmp39*(_tmp171 - 1)
    _tmp186 = (83427634273/2500000000000)*_tmp185
    _tmp187 = (83427634273/5000000000000)*_tmp52
    _tmp188 = (83427634273/5000000000000)*_tmp185
    _tmp189 = (1/5000000000000)*_tmp25 + (1/5000000000000)*_tmp27
    _tmp190 = (83427634273/5000000000000)*_tmp163
    _tmp191 = wrist_2_dot*(83427634273*_tmp37 - 84555000000)
    _tmp192 = _tmp173*_tmp191
    _tmp193 = _tmp43*(_tmp23**2 - 1)
    _tmp194 = (83427634273/2500000000000)*_tmp193
    _tmp195 = (83427634273/5000000000000)*_tmp193
    _tmp196 = _tmp170*_tmp21 + _tmp19
    _out_0_0 = -83427634273/2500000000000*_tmp101*_tmp102 + _tmp14*_tmp15 + _tmp14*_tmp16 + _tmp14*_tmp7 + _tmp147*_tmp148 + _tmp15*_tmp22 + _tmp15*_tmp31 + _tmp153*_tmp154 + _tmp156*_tmp157 + _tmp16*_tmp22 - _tmp2*_tmp3*_tmp6 + _tmp22*_tmp7 + (1/5000000000000)*_tmp28*(-_tmp25 + _tmp27) + (1/20000000000000)*_tmp30*_tmp32 + _tmp31*_tmp7 + (1/20000000000000)*_tmp51*_tmp52 + _tmp51*_tmp7*shoulder_lift_dot + (1/20000000000000)*_tmp53*(8169984177500*_tmp34 + _tmp51) - 83427634273/2500000000000*_tmp76*_tmp77*_tmp78
    _out_1_0 = -_tmp156*_tmp164 - _tmp160*_tmp32 - 17/4000000000*_tmp161*_tmp168 - _tmp162*_tmp52 - _tmp165*_tmp166 - _tmp166*_tmp167 + _tmp179
    _out_2_0 = -_tmp153*_tmp164 + _tmp162*_tmp53 - _tmp165*_tmp181 - _tmp167*_tmp181 + _tmp179 - _tmp180*_tmp32
    _out_3_0 = -_tmp147*_tmp164 + _tmp160*_tmp53 + _tmp168*_tmp181 + _tmp179 + _tmp180*_tmp52
    _out_4_0 = _tmp102*_tmp189 + _tmp148*_tmp169 + _tmp154*_tmp169 + _tmp157*_tmp169 + _tmp165*_tmp186 + _tmp167*_tmp186 + _tmp168*_tmp186 + _tmp182*_tmp183 + _tmp184*shoulder_lift_dot + _tmp184*wrist_1_dot + _tmp185*_tmp187 + _tmp188*_tmp32 + _tmp188*_tmp53 + _tmp190*_tmp76*_tmp78 - 83427634273/5000000000000*_tmp28*_tmp5
    _out_5_0 = _tmp101*_tmp190 + _tmp148*_tmp196 + _tmp154*_tmp196 + _tmp157*_tmp196 + _tmp165*_tmp194 + _tmp167*_tmp194 + _tmp168*_tmp194 + _tmp182*_tmp191 + _tmp187*_tmp193 - _tmp189*_tmp77 + _tmp192*shoulder_lift_dot + _tmp192*wrist_1_dot + _tmp195*_tmp32 + _tmp195*_tmp53 + _tmp6
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6). Operations after CSE: 938.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _qd = _asarray(qd, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _bias_single(_q.tolist(), _qd.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (6,))[0]
        return _array(_res, _float)
    return _batched(_bias_rows, (_q, _qd, _p,), (6,))


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_0_0 = 1
    _out_1_1 = 1
    _out_2_2 = 1
    _out_3_3 = 1
    _out_4_4 = 1
    _out_5_5 = 1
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


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 6, 6). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((6, 6))
    return _batched(_input_matrix_rows, (_q, _p,), (6, 6))


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _out_0_0 = 1
    _out_1_1 = 1
    _out_2_2 = 1
    _out_3_3 = 1
    _out_4_4 = 1
    _out_5_5 = 1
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


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 6, 6). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((6, 6))
    return _batched(_null_space_rows, (_q, _p,), (6, 6))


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
    _tmp0 = math.sin(wrist_3)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = (83427634273/5000000000000)*_tmp1
    _tmp3 = math.sin(elbow)
    _tmp4 = (_tmp3*_tmp3)
    _tmp5 = math.sin(shoulder_lift)
    _tmp6 = (_tmp5*_tmp5)
    _tmp7 = math.sin(wrist_1)
    _tmp8 = (_tmp7*_tmp7)
    _tmp9 = math.cos(elbow)
    _tmp10 = math.cos(wrist_1)
    _tmp11 = math.cos(shoulder_lift)
    _tmp12 = _tmp11*_tmp5
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp4*_tmp6
    _tmp15 = _tmp14*_tmp7
    _tmp16 = _tmp10*_tmp3
    _tmp17 = _tmp10*_tmp12
    _tmp18 = (83427634273/1250000000000)*_tmp1
    _tmp19 = _tmp18*_tmp8
    _tmp20 = math.sin(wrist_2)
    _tmp21 = (_tmp20*_tmp20)
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp14*_tmp8
    _tmp24 = _tmp13*_tmp9
    _tmp25 = _tmp7*_tmp9
    _tmp26 = _tmp16*_tmp25
    _tmp27 = _tmp17*_tmp7
    _tmp28 = math.cos(wrist_2)
    _tmp29 = math.cos(wrist_3)
    _tmp30 = _tmp0*_tmp28*_tmp29
    _tmp31 = (83427634273/2500000000000)*_tmp30
    _tmp32 = _tmp3*_tmp9
    _tmp33 = (83427634273/625000000000)*_tmp1
    _tmp34 = (83427634273/2500000000000)*_tmp1*_tmp21
    _tmp35 = (83427634273/625000000000)*_tmp30
    _tmp36 = _tmp35*_tmp8
    _tmp37 = (5580849843/400000000000)*_tmp7
    _tmp38 = (60468099/4000000000)*_tmp16 + (60468099/4000000000)*_tmp25 + _tmp37 - 1087156307/800000000*_tmp9
    _tmp39 = elbow + shoulder_lift
    _tmp40 = _tmp39 + wrist_1
    _tmp41 = math.sin(_tmp40)
    _tmp42 = (83427634273/20000000000000)*_tmp41*math.sin(2*wrist_2)
    _tmp43 = 2*wrist_3
    _tmp44 = math.cos(_tmp43)
    _tmp45 = math.cos(_tmp40)
    _tmp46 = math.sin(_tmp43)
    _tmp47 = _tmp20*_tmp46
    _tmp48 = -_tmp42*_tmp44 + _tmp42 + (1/20000000000000)*_tmp45*(38824076505 - 166855268546*_tmp47)
    _tmp49 = _tmp48 + (61714095293/800000000000)*math.sin(_tmp39)
    _tmp50 = _tmp49 + (3267993671/8000000000)*_tmp5
    _tmp51 = (83427634273/10000000000000)*_tmp28*_tmp41*_tmp46 - 1/10000000000000*_tmp45*(83427634273*_tmp44 + 2448992365727)
    _tmp52 = -85682365727/5000000000000*_tmp20*_tmp41
    _tmp53 = -83427634273/5000000000000*_tmp1*_tmp21
    _tmp54 = (60468099/8000000000)*_tmp16 + (60468099/8000000000)*_tmp25 + _tmp53
    _tmp55 = -_tmp37 - _tmp54 + (1087156307/1600000000)*_tmp9 + 8368172610499/10000000000000
    _tmp56 = (5580849843/800000000000)*_tmp7
    _tmp57 = -_tmp54 - _tmp56 + 4823306187503/20000000000000
    _tmp58 = (83427634273/10000000000000)*_tmp47
    _tmp59 = (85682365727/5000000000000)*_tmp28
    _tmp60 = _tmp22 + 4823306187503/20000000000000
    _tmp61 = -_tmp56 + _tmp60
    _out_0_0 = (83427634273/625000000000)*_tmp0*_tmp10*_tmp11*_tmp28*_tmp29*_tmp3*_tmp5*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp4*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp6*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp4*_tmp5 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp5*_tmp8 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp6*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp21*_tmp4*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp21*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp21*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp6*_tmp8 + (83427634273/625000000000)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp4 + (83427634273/2500000000000)*_tmp1*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp8 + (4629933812497/5000000000000)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843/200000000000)*_tmp10*_tmp11*_tmp4*_tmp5 - _tmp10*_tmp15*_tmp35 + (4629933812497/5000000000000)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843/200000000000)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099/4000000000)*_tmp10*_tmp3*_tmp6 - _tmp10*_tmp31*_tmp7 + (5580849843/200000000000)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099/4000000000)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497/5000000000000)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp31 - _tmp12*_tmp36*_tmp4 - 1087156307/800000000*_tmp13 - _tmp14*_tmp18 - 5580849843/200000000000*_tmp15 - 5580849843/400000000000*_tmp16*_tmp9 - 60468099/4000000000*_tmp17*_tmp9 - 5580849843/400000000000*_tmp17 - _tmp18*_tmp21*_tmp23 - _tmp19*_tmp4 - _tmp19*_tmp6 - _tmp2 - _tmp22*_tmp4 - _tmp22*_tmp6 - _tmp22*_tmp8 - 4629933812497/5000000000000*_tmp23 - _tmp24*_tmp33*_tmp8 - _tmp24*_tmp34 - 2057634105749/1250000000000*_tmp24 - _tmp26*_tmp33*_tmp6 - _tmp26*_tmp34 - 4629933812497/10000000000000*_tmp26 - _tmp27*_tmp33*_tmp4 - _tmp27*_tmp34 - 4629933812497/10000000000000*_tmp27 - _tmp31*_tmp32 - _tmp32*_tmp36*_tmp6 - _tmp38 + (2057634105749/1250000000000)*_tmp4*_tmp6 + (5580849843/400000000000)*_tmp4*_tmp7 + (4629933812497/10000000000000)*_tmp4*_tmp8 - 2057634105749/2500000000000*_tmp4 + (60468099/4000000000)*_tmp6*_tmp7*_tmp9 + (5580849843/400000000000)*_tmp6*_tmp7 + (4629933812497/10000000000000)*_tmp6*_tmp8 - 1087156307/800000000*_tmp6*_tmp9 - 3222591475887/1250000000000*_tmp6 - 4629933812497/20000000000000*_tmp8 + 1207067321011/400000000000
    _out_1_1 = -_tmp38 - _tmp53 + 26069441994599/10000000000000
    _out_2_2 = _tmp22 - _tmp37 + 8368172610499/10000000000000
    _out_4_4 = (83427634273/5000000000000)*(_tmp29*_tmp29) + 1182782365727/5000000000000
    return [_out_0_0, _tmp50, _tmp49, _tmp48, _tmp51, _tmp52, _tmp50, _out_1_1, _tmp55, _tmp57, _tmp58, _tmp59, _tmp49, _tmp55, _out_2_2, _tmp61, _tmp58, _tmp59, _tmp48, _tmp57, _tmp61, _tmp60, _tmp58, _tmp59, _tmp51, _tmp58, _tmp58, _tmp58, _out_4_4, 0, _tmp52, _tmp59, _tmp59, _tmp59, 0, _out_5_5]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _tmp0 = np.sin(wrist_3)
    _tmp1 = _tmp0**2
    _tmp2 = (83427634273/5000000000000)*_tmp1
    _tmp3 = np.sin(elbow)
    _tmp4 = _tmp3**2
    _tmp5 = np.sin(shoulder_lift)
    _tmp6 = _tmp5**2
    _tmp7 = np.sin(wrist_1)
    _tmp8 = _tmp7**2
    _tmp9 = np.cos(elbow)
    _tmp10 = np.cos(wrist_1)
    _tmp11 = np.cos(shoulder_lift)
    _tmp12 = _tmp11*_tmp5
    _tmp13 = _tmp12*_tmp3
    _tmp14 = _tmp4*_tmp6
    _tmp15 = _tmp14*_tmp7
    _tmp16 = _tmp10*_tmp3
    _tmp17 = _tmp10*_tmp12
    _tmp18 = (83427634273/1250000000000)*_tmp1
    _tmp19 = _tmp18*_tmp8
    _tmp20 = np.sin(wrist_2)
    _tmp21 = _tmp20**2
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp14*_tmp8
    _tmp24 = _tmp13*_tmp9
    _tmp25 = _tmp7*_tmp9
    _tmp26 = _tmp16*_tmp25
    _tmp27 = _tmp17*_tmp7
    _tmp28 = np.cos(wrist_2)
    _tmp29 = np.cos(wrist_3)
    _tmp30 = _tmp0*_tmp28*_tmp29
    _tmp31 = (83427634273/2500000000000)*_tmp30
    _tmp32 = _tmp3*_tmp9
    _tmp33 = (83427634273/625000000000)*_tmp1
    _tmp34 = (83427634273/2500000000000)*_tmp1*_tmp21
    _tmp35 = (83427634273/625000000000)*_tmp30
    _tmp36 = _tmp35*_tmp8
    _tmp37 = (5580849843/400000000000)*_tmp7
    _tmp38 = (60468099/4000000000)*_tmp16 + (60468099/4000000000)*_tmp25 + _tmp37 - 1087156307/800000000*_tmp9
    _tmp39 = elbow + shoulder_lift
    _tmp40 = _tmp39 + wrist_1
    _tmp41 = np.sin(_tmp40)
    _tmp42 = (83427634273/20000000000000)*_tmp41*np.sin(2*wrist_2)
    _tmp43 = 2*wrist_3
    _tmp44 = np.cos(_tmp43)
    _tmp45 = np.cos(_tmp40)
    _tmp46 = np.sin(_tmp43)
    _tmp47 = _tmp20*_tmp46
    _tmp48 = -_tmp42*_tmp44 + _tmp42 + (1/20000000000000)*_tmp45*(38824076505 - 166855268546*_tmp47)
    _tmp49 = _tmp48 + (61714095293/800000000000)*np.sin(_tmp39)
    _tmp50 = _tmp49 + (3267993671/8000000000)*_tmp5
    _tmp51 = (83427634273/10000000000000)*_tmp28*_tmp41*_tmp46 - 1/10000000000000*_tmp45*(83427634273*_tmp44 + 2448992365727)
    _tmp52 = -85682365727/5000000000000*_tmp20*_tmp41
    _tmp53 = -83427634273/5000000000000*_tmp1*_tmp21
    _tmp54 = (60468099/8000000000)*_tmp16 + (60468099/8000000000)*_tmp25 + _tmp53
    _tmp55 = -_tmp37 - _tmp54 + (1087156307/1600000000)*_tmp9 + 8368172610499/10000000000000
    _tmp56 = (5580849843/800000000000)*_tmp7
    _tmp57 = -_tmp54 - _tmp56 + 4823306187503/20000000000000
    _tmp58 = (83427634273/10000000000000)*_tmp47
    _tmp59 = (85682365727/5000000000000)*_tmp28
    _tmp60 = _tmp22 + 4823306187503/20000000000000
    _tmp61 = -_tmp56 + _tmp60
    _out_0_0 = (83427634273/625000000000)*_tmp0*_tmp10*_tmp11*_tmp28*_tmp29*_tmp3*_tmp5*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp4*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp6*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp4*_tmp5 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp5*_tmp8 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp6*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp21*_tmp4*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp21*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp21*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp4*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp21*_tmp6*_tmp8 + (83427634273/625000000000)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp4 + (83427634273/2500000000000)*_tmp1*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp8 + (4629933812497/5000000000000)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843/200000000000)*_tmp10*_tmp11*_tmp4*_tmp5 - _tmp10*_tmp15*_tmp35 + (4629933812497/5000000000000)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843/200000000000)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099/4000000000)*_tmp10*_tmp3*_tmp6 - _tmp10*_tmp31*_tmp7 + (5580849843/200000000000)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099/4000000000)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497/5000000000000)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp31 - _tmp12*_tmp36*_tmp4 - 1087156307/800000000*_tmp13 - _tmp14*_tmp18 - 5580849843/200000000000*_tmp15 - 5580849843/400000000000*_tmp16*_tmp9 - 60468099/4000000000*_tmp17*_tmp9 - 5580849843/400000000000*_tmp17 - _tmp18*_tmp21*_tmp23 - _tmp19*_tmp4 - _tmp19*_tmp6 - _tmp2 - _tmp22*_tmp4 - _tmp22*_tmp6 - _tmp22*_tmp8 - 4629933812497/5000000000000*_tmp23 - _tmp24*_tmp33*_tmp8 - _tmp24*_tmp34 - 2057634105749/1250000000000*_tmp24 - _tmp26*_tmp33*_tmp6 - _tmp26*_tmp34 - 4629933812497/10000000000000*_tmp26 - _tmp27*_tmp33*_tmp4 - _tmp27*_tmp34 - 4629933812497/10000000000000*_tmp27 - _tmp31*_tmp32 - _tmp32*_tmp36*_tmp6 - _tmp38 + (2057634105749/1250000000000)*_tmp4*_tmp6 + (5580849843/400000000000)*_tmp4*_tmp7 + (4629933812497/10000000000000)*_tmp4*_tmp8 - 2057634105749/2500000000000*_tmp4 + (60468099/4000000000)*_tmp6*_tmp7*_tmp9 + (5580849843/400000000000)*_tmp6*_tmp7 + (4629933812497/10000000000000)*_tmp6*_tmp8 - 1087156307/800000000*_tmp6*_tmp9 - 3222591475887/1250000000000*_tmp6 - 4629933812497/20000000000000*_tmp8 + 1207067321011/400000000000
    _out_1_1 = -_tmp38 - _tmp53 + 26069441994599/10000000000000
    _out_2_2 = _tmp22 - _tmp37 + 8368172610499/10000000000000
    _out_4_4 = (83427634273/5000000000000)*_tmp29**2 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp50, _tmp49, _tmp48, _tmp51, _tmp52, _tmp50, _out_1_1, _tmp55, _tmp57, _tmp58, _tmp59, _tmp49, _tmp55, _out_2_2, _tmp61, _tmp58, _tmp59, _tmp48, _tmp57, _tmp61, _tmp60, _tmp58, _tmp59, _tmp51, _tmp58, _tmp58, _tmp58, _out_4_4, 0, _tmp52, _tmp59, _tmp59, _tmp59, 0, _out_5_5]


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 6, 6). Operations after CSE: 446.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((6, 6))
    return _batched(_reduced_mass_matrix_rows, (_q, _p,), (6, 6))


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = elbow + wrist_1
    _tmp1 = _tmp0 + shoulder_lift
    _tmp2 = math.sin(_tmp1)
    _tmp3 = math.sin(wrist_2)
    _tmp4 = 2*wrist_3
    _tmp5 = math.sin(_tmp4)
    _tmp6 = (83427634273/10000000000000)*_tmp5*(wrist_2_dot*wrist_2_dot)
    _tmp7 = (1/10000000000000)*elbow_dot
    _tmp8 = 2*wrist_2
    _tmp9 = math.cos(_tmp4)
    _tmp10 = 83427634273*_tmp9
    _tmp11 = _tmp10*math.cos(_tmp8)
    _tmp12 = wrist_2 + wrist_3
    _tmp13 = wrist_2 - wrist_3
    _tmp14 = _tmp2*wrist_2_dot*(-_tmp11 + 166855268546*math.cos(_tmp12)*math.cos(_tmp13) + 2448992365727)
    _tmp15 = (1/10000000000000)*shoulder_lift_dot
    _tmp16 = (1/10000000000000)*wrist_1_dot
    _tmp17 = math.sin(_tmp8)
    _tmp18 = 83427634273*_tmp17*_tmp2*_tmp5
    _tmp19 = -_tmp18
    _tmp20 = math.cos(_tmp1)
    _tmp21 = 2*_tmp20*_tmp3
    _tmp22 = wrist_3_dot*(-_tmp19 - _tmp21*(_tmp10 + 85682365727))
    _tmp23 = math.cos(wrist_2)
    _tmp24 = _tmp2*_tmp23
    _tmp25 = 85682365727*_tmp24
    _tmp26 = 83427634273*_tmp20
    _tmp27 = _tmp10*_tmp24 + _tmp26*_tmp5
    _tmp28 = wrist_2_dot*wrist_3_dot
    _tmp29 = 166855268546*_tmp5
    _tmp30 = _tmp17*_tmp26*(1 - _tmp9) + _tmp2*(_tmp29*_tmp3 - 38824076505)
    _tmp31 = _tmp30*wrist_1_dot
    _tmp32 = (wrist_1_dot*wrist_1_dot)
    _tmp33 = math.cos(elbow)
    _tmp34 = math.cos(shoulder_lift)
    _tmp35 = math.cos(wrist_1)
    _tmp36 = math.sin(wrist_3)
    _tmp37 = (_tmp36*_tmp36)
    _tmp38 = 333710537092*_tmp37
    _tmp39 = _tmp23*_tmp3
    _tmp40 = _tmp38*_tmp39
    _tmp41 = _tmp35*_tmp40
    _tmp42 = math.cos(wrist_3)
    _tmp43 = _tmp36*_tmp42
    _tmp44 = 333710537092*_tmp43
    _tmp45 = _tmp3*_tmp44
    _tmp46 = math.sin(wrist_1)
    _tmp47 = _tmp34*_tmp46
    _tmp48 = math.sin(shoulder_lift)
    _tmp49 = 38824076505*_tmp35
    _tmp50 = math.sin(elbow)
    _tmp51 = _tmp33*(_tmp34*_tmp41 + 1542852382325*_tmp34 + _tmp47*(_tmp45 - 38824076505) + _tmp48*(333710537092*_tmp3*_tmp35*_tmp36*_tmp42 - _tmp40*_tmp46 - _tmp49)) + _tmp50*(333710537092*_tmp3*_tmp34*_tmp35*_tmp36*_tmp42 - _tmp34*_tmp49 - _tmp40*_tmp47 - _tmp41*_tmp48 - _tmp45*_tmp46*_tmp48 + 38824076505*_tmp46*_tmp48 - 1542852382325*_tmp48)
    _tmp52 = (elbow_dot*elbow_dot)
    _tmp53 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp54 = (_tmp50*_tmp50)
    _tmp55 = _tmp23*_tmp36
    _tmp56 = _tmp54*_tmp55
    _tmp57 = (_tmp48*_tmp48)
    _tmp58 = (_tmp46*_tmp46)
    _tmp59 = _tmp33*_tmp50
    _tmp60 = _tmp42*_tmp59
    _tmp61 = 2*_tmp57
    _tmp62 = 2*_tmp58
    _tmp63 = _tmp34*_tmp48
    _tmp64 = _tmp42*_tmp63
    _tmp65 = 2*_tmp54
    _tmp66 = _tmp35*_tmp46
    _tmp67 = _tmp42*_tmp66
    _tmp68 = _tmp23*_tmp59
    _tmp69 = _tmp63*_tmp68
    _tmp70 = 2*_tmp36
    _tmp71 = _tmp66*_tmp68
    _tmp72 = _tmp47*_tmp48
    _tmp73 = _tmp35*_tmp72
    _tmp74 = _tmp57*_tmp58
    _tmp75 = 4*_tmp74
    _tmp76 = -4*_tmp23*_tmp33*_tmp34*_tmp36*_tmp48*_tmp50*_tmp58 - 4*_tmp23*_tmp33*_tmp35*_tmp36*_tmp46*_tmp50*_tmp57 - 4*_tmp23*_tmp34*_tmp35*_tmp36*_tmp46*_tmp48*_tmp54 - 2*_tmp23*_tmp36*_tmp54*_tmp57 - 2*_tmp23*_tmp36*_tmp54*_tmp58 - 2*_tmp23*_tmp36*_tmp57*_tmp58 - 4*_tmp33*_tmp42*_tmp50*_tmp57*_tmp58 - _tmp33*_tmp42*_tmp50 - 4*_tmp34*_tmp42*_tmp48*_tmp54*_tmp58 - _tmp34*_tmp42*_tmp48 - 4*_tmp35*_tmp42*_tmp46*_tmp54*_tmp57 - _tmp35*_tmp42*_tmp46 + _tmp55*_tmp57 + _tmp55*_tmp58 + 2*_tmp55*_tmp73 + _tmp56*_tmp75 + _tmp56 + _tmp60*_tmp61 + _tmp60*_tmp62 + 4*_tmp60*_tmp73 + _tmp61*_tmp67 + _tmp62*_tmp64 + _tmp64*_tmp65 + _tmp65*_tmp67 + _tmp69*_tmp70 + _tmp70*_tmp71
    _tmp77 = shoulder_pan_dot*wrist_2_dot
    _tmp78 = _tmp3*_tmp36
    _tmp79 = _tmp23*_tmp63
    _tmp80 = _tmp23*_tmp66
    _tmp81 = (_tmp3*_tmp3)
    _tmp82 = _tmp43*_tmp81
    _tmp83 = _tmp58*_tmp82
    _tmp84 = _tmp54*_tmp57
    _tmp85 = 4*_tmp43
    _tmp86 = _tmp43*_tmp54
    _tmp87 = _tmp58*_tmp86
    _tmp88 = 4*_tmp37
    _tmp89 = _tmp57*_tmp68
    _tmp90 = 4*_tmp58
    _tmp91 = _tmp37*_tmp90
    _tmp92 = _tmp54*_tmp79
    _tmp93 = 4*_tmp80
    _tmp94 = _tmp37*_tmp93
    _tmp95 = _tmp59*_tmp63
    _tmp96 = 8*_tmp43
    _tmp97 = 2*_tmp43*_tmp81
    _tmp98 = _tmp57*_tmp59
    _tmp99 = _tmp54*_tmp72
    _tmp100 = _tmp35*_tmp99
    _tmp101 = _tmp100*_tmp96 - 4*_tmp23*_tmp33*_tmp34*_tmp35*_tmp46*_tmp48*_tmp50 - 8*_tmp23*_tmp33*_tmp37*_tmp50*_tmp57*_tmp58 - 2*_tmp23*_tmp33*_tmp37*_tmp50 - 2*_tmp23*_tmp33*_tmp50*_tmp57 - 2*_tmp23*_tmp33*_tmp50*_tmp58 - 8*_tmp23*_tmp34*_tmp37*_tmp48*_tmp54*_tmp58 - 2*_tmp23*_tmp34*_tmp37*_tmp48 - 2*_tmp23*_tmp34*_tmp48*_tmp54 - 2*_tmp23*_tmp34*_tmp48*_tmp58 - 8*_tmp23*_tmp35*_tmp37*_tmp46*_tmp54*_tmp57 - 2*_tmp23*_tmp35*_tmp37*_tmp46 - 2*_tmp23*_tmp35*_tmp46*_tmp54 - 2*_tmp23*_tmp35*_tmp46*_tmp57 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50*_tmp58*_tmp81 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50*_tmp57*_tmp81 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48*_tmp54*_tmp81 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48 - 8*_tmp36*_tmp42*_tmp54*_tmp57*_tmp58 - 2*_tmp36*_tmp42*_tmp54*_tmp57*_tmp81 - 2*_tmp36*_tmp42*_tmp54*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp54 - 2*_tmp36*_tmp42*_tmp57*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp57 - 2*_tmp36*_tmp42*_tmp58 + 8*_tmp37*_tmp68*_tmp73 + _tmp43 + _tmp54*_tmp82 + _tmp54*_tmp94 + _tmp57*_tmp82 + _tmp57*_tmp94 + _tmp58*_tmp95*_tmp96 + _tmp59*_tmp66*_tmp97 + _tmp66*_tmp96*_tmp98 + _tmp68*_tmp75 + _tmp68*_tmp91 + _tmp68 + _tmp73*_tmp97 + _tmp74*_tmp85 + _tmp79*_tmp91 + _tmp79 + _tmp80 + 4*_tmp83*_tmp84 + _tmp83 + _tmp84*_tmp85 + _tmp84*_tmp93 + 4*_tmp87 + _tmp88*_tmp89 + _tmp88*_tmp92 + _tmp90*_tmp92 + _tmp95*_tmp97
    _tmp102 = shoulder_pan_dot*wrist_3_dot
    _tmp103 = 139521246075*_tmp35
    _tmp104 = 279042492150*_tmp35
    _tmp105 = _tmp104*_tmp54
    _tmp106 = _tmp46*_tmp59
    _tmp107 = _tmp54*_tmp63
    _tmp108 = 279042492150*_tmp72
    _tmp109 = 279042492150*_tmp106
    _tmp110 = _tmp46*_tmp50
    _tmp111 = 151170247500*_tmp110
    _tmp112 = _tmp33*_tmp35
    _tmp113 = 151170247500*_tmp112
    _tmp114 = _tmp33*_tmp72
    _tmp115 = _tmp35*_tmp50*_tmp63
    _tmp116 = 667421074184*_tmp37
    _tmp117 = _tmp116*_tmp59
    _tmp118 = _tmp116*_tmp63
    _tmp119 = _tmp116*_tmp66
    _tmp120 = 9259867624994*_tmp66
    _tmp121 = 9259867624994*_tmp58
    _tmp122 = _tmp66*_tmp84
    _tmp123 = 18519735249988*_tmp58
    _tmp124 = 1334842148368*_tmp37
    _tmp125 = _tmp107*_tmp124
    _tmp126 = _tmp124*_tmp66
    _tmp127 = _tmp124*_tmp98
    _tmp128 = _tmp124*_tmp58
    _tmp129 = _tmp38*_tmp81
    _tmp130 = 667421074184*_tmp23
    _tmp131 = _tmp130*_tmp43
    _tmp132 = 1334842148368*_tmp23
    _tmp133 = _tmp43*_tmp84
    _tmp134 = _tmp132*_tmp43
    _tmp135 = _tmp54*_tmp81
    _tmp136 = _tmp57*_tmp81
    _tmp137 = _tmp58*_tmp81
    _tmp138 = 2669684296736*_tmp37
    _tmp139 = _tmp138*_tmp58
    _tmp140 = _tmp124*_tmp81
    _tmp141 = 2669684296736*_tmp23
    _tmp142 = _tmp59*_tmp73
    _tmp143 = 1334842148368*_tmp43
    _tmp144 = 2669684296736*_tmp43
    _tmp145 = -_tmp100*_tmp141*_tmp43 - _tmp103 - _tmp107*_tmp123 + _tmp107*_tmp139 + _tmp111 - _tmp113 + _tmp117*_tmp136 + _tmp117*_tmp137 + _tmp117 + _tmp118*_tmp135 + _tmp118*_tmp137 + _tmp118 + _tmp119*_tmp135 + _tmp119*_tmp136 + _tmp119 + _tmp120*_tmp54 + _tmp120*_tmp57 + _tmp121*_tmp59 + _tmp121*_tmp63 + _tmp122*_tmp138 - _tmp122*_tmp140 - 18519735249988*_tmp122 - _tmp123*_tmp98 - _tmp125*_tmp137 - _tmp125 - _tmp126*_tmp54 - _tmp126*_tmp57 - _tmp127*_tmp137 - _tmp127 - _tmp128*_tmp59 - _tmp128*_tmp63 - _tmp129*_tmp59 - _tmp129*_tmp63 - _tmp129*_tmp66 + _tmp130*_tmp86 + _tmp131*_tmp57 + _tmp131*_tmp58 - _tmp132*_tmp133 - _tmp132*_tmp87 + _tmp133*_tmp141*_tmp58 + _tmp134*_tmp73 - _tmp134*_tmp74 - _tmp138*_tmp142 + _tmp139*_tmp98 + _tmp140*_tmp142 + 18519735249988*_tmp142 + _tmp143*_tmp69 + _tmp143*_tmp71 - _tmp144*_tmp58*_tmp69 - _tmp144*_tmp66*_tmp89 - _tmp23*_tmp44 - 4629933812497*_tmp66
    _tmp146 = -_tmp111*_tmp57 + _tmp113*_tmp57 + 151170247500*_tmp114 + 151170247500*_tmp115 + _tmp145
    _tmp147 = _tmp103*_tmp54 + _tmp103*_tmp57 + _tmp104*_tmp95 - _tmp105*_tmp57 + 139521246075*_tmp106 + 9259867624994*_tmp107 - _tmp108*_tmp54 - _tmp109*_tmp57 + _tmp146 - 4629933812497*_tmp59 - 4629933812497*_tmp63 + 139521246075*_tmp72 + 9259867624994*_tmp98
    _tmp148 = _tmp16*shoulder_pan_dot
    _tmp149 = 13589453837500*_tmp50
    _tmp150 = _tmp33*_tmp63
    _tmp151 = 558084984300*_tmp35
    _tmp152 = _tmp104*_tmp57 + _tmp105 - 558084984300*_tmp106*_tmp57 + 32922145691984*_tmp107 + _tmp108 + _tmp109 - _tmp149 - _tmp151*_tmp84 + _tmp151*_tmp95 - 16461072845992*_tmp59 + 32922145691984*_tmp98 - 558084984300*_tmp99
    _tmp153 = _tmp146 + _tmp149*_tmp57 - 13589453837500*_tmp150 + _tmp152 - 16461072845992*_tmp63
    _tmp154 = _tmp7*shoulder_pan_dot
    _tmp155 = 302340495000*_tmp57
    _tmp156 = -_tmp110*_tmp155 + _tmp112*_tmp155 + 302340495000*_tmp114 + 302340495000*_tmp115 + _tmp145 - 27178907675000*_tmp150 + _tmp152 + 27178907675000*_tmp50*_tmp57 - 51561463614192*_tmp63
    _tmp157 = _tmp15*shoulder_pan_dot
    _tmp158 = math.cos(_tmp0)
    _tmp159 = 1700*_tmp158 + 1569*_tmp35
    _tmp160 = (3556947/800000000000)*_tmp159
    _tmp161 = 3556947*_tmp158 + 319751855*_tmp50
    _tmp162 = (17/8000000000)*_tmp161
    _tmp163 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp164 = (1/20000000000000)*_tmp163
    _tmp165 = elbow_dot*wrist_1_dot
    _tmp166 = (3556947/400000000000)*_tmp159
    _tmp167 = shoulder_lift_dot*wrist_1_dot
    _tmp168 = elbow_dot*shoulder_lift_dot
    _tmp169 = _tmp11*_tmp2 + _tmp2*(166855268546*math.sin(_tmp12)*math.sin(_tmp13) + 2448992365727) + _tmp20*_tmp23*_tmp29
    _tmp170 = _tmp10 - 85682365727
    _tmp171 = (_tmp42*_tmp42)
    _tmp172 = 83427634273*_tmp171
    _tmp173 = (1/2500000000000)*_tmp3
    _tmp174 = (83427634273/2500000000000)*elbow_dot
    _tmp175 = _tmp37*_tmp39*wrist_2_dot
    _tmp176 = _tmp82*wrist_3_dot
    _tmp177 = (83427634273/2500000000000)*shoulder_lift_dot
    _tmp178 = (83427634273/2500000000000)*wrist_1_dot
    _tmp179 = (1/10000000000000)*_tmp102*(-_tmp170*_tmp21 + _tmp18) - 1/10000000000000*_tmp169*_tmp77 + _tmp173*_tmp28*(_tmp172 - 84555000000) + _tmp174*_tmp175 + _tmp174*_tmp176 + _tmp175*_tmp177 + _tmp175*_tmp178 + _tmp176*_tmp177 + _tmp176*_tmp178 + _tmp23*_tmp6
    _tmp180 = (5580849843/800000000000)*_tmp35
    _tmp181 = (5580849843/400000000000)*_tmp35
    _tmp182 = _tmp173*elbow_dot
    _tmp183 = wrist_3_dot*(_tmp172 + 1127365727)
    _tmp184 = _tmp173*_tmp183
    _tmp185 = _tmp39*(_tmp171 - 1)
    _tmp186 = (83427634273/2500000000000)*_tmp185
    _tmp187 = (83427634273/5000000000000)*_tmp52
    _tmp188 = (83427634273/5000000000000)*_tmp185
    _tmp189 = (1/5000000000000)*_tmp25 + (1/5000000000000)*_tmp27
    _tmp190 = (83427634273/5000000000000)*_tmp163
    _tmp191 = wrist_2_dot*(83427634273*_tmp37 - 84555000000)
    _tmp192 = _tmp173*_tmp191
    _tmp193 = _tmp43*((_tmp23*_tmp23) - 1)
    _tmp194 = (83427634273/2500000000000)*_tmp193
    _tmp195 = (83427634273/5000000000000)*_tmp193
    _tmp196 = _tmp170*_tmp21 + _tmp19
    _out_0_0 = -83427634273/2500000000000*_tmp101*_tmp102 + _tmp14*_tmp15 + _tmp14*_tmp16 + _tmp14*_tmp7 + _tmp147*_tmp148 + _tmp15*_tmp22 + _tmp15*_tmp31 + _tmp153*_tmp154 + _tmp156*_tmp157 + _tmp16*_tmp22 - _tmp2*_tmp3*_tmp6 + _tmp22*_tmp7 + (1/5000000000000)*_tmp28*(-_tmp25 + _tmp27) + (1/20000000000000)*_tmp30*_tmp32 + _tmp31*_tmp7 + (1/20000000000000)*_tmp51*_tmp52 + _tmp51*_tmp7*shoulder_lift_dot + (1/20000000000000)*_tmp53*(8169984177500*_tmp34 + _tmp51) - 83427634273/2500000000000*_tmp76*_tmp77*_tmp78
    _out_1_0 = -_tmp156*_tmp164 - _tmp160*_tmp32 - 17/4000000000*_tmp161*_tmp168 - _tmp162*_tmp52 - _tmp165*_tmp166 - _tmp166*_tmp167 + _tmp179
    _out_2_0 = -_tmp153*_tmp164 + _tmp162*_tmp53 - _tmp165*_tmp181 - _tmp167*_tmp181 + _tmp179 - _tmp180*_tmp32
    _out_3_0 = -_tmp147*_tmp164 + _tmp160*_tmp53 + _tmp168*_tmp181 + _tmp179 + _tmp180*_tmp52
    _out_4_0 = _tmp102*_tmp189 + _tmp148*_tmp169 + _tmp154*_tmp169 + _tmp157*_tmp169 + _tmp165*_tmp186 + _tmp167*_tmp186 + _tmp168*_tmp186 + _tmp182*_tmp183 + _tmp184*shoulder_lift_dot + _tmp184*wrist_1_dot + _tmp185*_tmp187 + _tmp188*_tmp32 + _tmp188*_tmp53 + _tmp190*_tmp76*_tmp78 - 83427634273/5000000000000*_tmp28*_tmp5
    _out_5_0 = _tmp101*_tmp190 + _tmp148*_tmp196 + _tmp154*_tmp196 + _tmp157*_tmp196 + _tmp165*_tmp194 + _tmp167*_tmp194 + _tmp168*_tmp194 + _tmp182*_tmp191 + _tmp187*_tmp193 - _tmp189*_tmp77 + _tmp192*shoulder_lift_dot + _tmp192*wrist_1_dot + _tmp195*_tmp32 + _tmp195*_tmp53 + _tmp6
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = elbow + wrist_1
    _tmp1 = _tmp0 + shoulder_lift
    _tmp2 = np.sin(_tmp1)
    _tmp3 = np.sin(wrist_2)
    _tmp4 = 2*wrist_3
    _tmp5 = np.sin(_tmp4)
    _tmp6 = (83427634273/10000000000000)*_tmp5*wrist_2_dot**2
    _tmp7 = (1/10000000000000)*elbow_dot
    _tmp8 = 2*wrist_2
    _tmp9 = np.cos(_tmp4)
    _tmp10 = 83427634273*_tmp9
    _tmp11 = _tmp10*np.cos(_tmp8)
    _tmp12 = wrist_2 + wrist_3
    _tmp13 = wrist_2 - wrist_3
    _tmp14 = _tmp2*wrist_2_dot*(-_tmp11 + 166855268546*np.cos(_tmp12)*np.cos(_tmp13) + 2448992365727)
    _tmp15 = (1/10000000000000)*shoulder_lift_dot
    _tmp16 = (1/10000000000000)*wrist_1_dot
    _tmp17 = np.sin(_tmp8)
    _tmp18 = 83427634273*_tmp17*_tmp2*_tmp5
    _tmp19 = -_tmp18
    _tmp20 = np.cos(_tmp1)
    _tmp21 = 2*_tmp20*_tmp3
    _tmp22 = wrist_3_dot*(-_tmp19 - _tmp21*(_tmp10 + 85682365727))
    _tmp23 = np.cos(wrist_2)
    _tmp24 = _tmp2*_tmp23
    _tmp25 = 85682365727*_tmp24
    _tmp26 = 83427634273*_tmp20
    _tmp27 = _tmp10*_tmp24 + _tmp26*_tmp5
    _tmp28 = wrist_2_dot*wrist_3_dot
    _tmp29 = 166855268546*_tmp5
    _tmp30 = _tmp17*_tmp26*(1 - _tmp9) + _tmp2*(_tmp29*_tmp3 - 38824076505)
    _tmp31 = _tmp30*wrist_1_dot
    _tmp32 = wrist_1_dot**2
    _tmp33 = np.cos(elbow)
    _tmp34 = np.cos(shoulder_lift)
    _tmp35 = np.cos(wrist_1)
    _tmp36 = np.sin(wrist_3)
    _tmp37 = _tmp36**2
    _tmp38 = 333710537092*_tmp37
    _tmp39 = _tmp23*_tmp3
    _tmp40 = _tmp38*_tmp39
    _tmp41 = _tmp35*_tmp40
    _tmp42 = np.cos(wrist_3)
    _tmp43 = _tmp36*_tmp42
    _tmp44 = 333710537092*_tmp43
    _tmp45 = _tmp3*_tmp44
    _tmp46 = np.sin(wrist_1)
    _tmp47 = _tmp34*_tmp46
    _tmp48 = np.sin(shoulder_lift)
    _tmp49 = 38824076505*_tmp35
    _tmp50 = np.sin(elbow)
    _tmp51 = _tmp33*(_tmp34*_tmp41 + 1542852382325*_tmp34 + _tmp47*(_tmp45 - 38824076505) + _tmp48*(333710537092*_tmp3*_tmp35*_tmp36*_tmp42 - _tmp40*_tmp46 - _tmp49)) + _tmp50*(333710537092*_tmp3*_tmp34*_tmp35*_tmp36*_tmp42 - _tmp34*_tmp49 - _tmp40*_tmp47 - _tmp41*_tmp48 - _tmp45*_tmp46*_tmp48 + 38824076505*_tmp46*_tmp48 - 1542852382325*_tmp48)
    _tmp52 = elbow_dot**2
    _tmp53 = shoulder_lift_dot**2
    _tmp54 = _tmp50**2
    _tmp55 = _tmp23*_tmp36
    _tmp56 = _tmp54*_tmp55
    _tmp57 = _tmp48**2
    _tmp58 = _tmp46**2
    _tmp59 = _tmp33*_tmp50
    _tmp60 = _tmp42*_tmp59
    _tmp61 = 2*_tmp57
    _tmp62 = 2*_tmp58
    _tmp63 = _tmp34*_tmp48
    _tmp64 = _tmp42*_tmp63
    _tmp65 = 2*_tmp54
    _tmp66 = _tmp35*_tmp46
    _tmp67 = _tmp42*_tmp66
    _tmp68 = _tmp23*_tmp59
    _tmp69 = _tmp63*_tmp68
    _tmp70 = 2*_tmp36
    _tmp71 = _tmp66*_tmp68
    _tmp72 = _tmp47*_tmp48
    _tmp73 = _tmp35*_tmp72
    _tmp74 = _tmp57*_tmp58
    _tmp75 = 4*_tmp74
    _tmp76 = -4*_tmp23*_tmp33*_tmp34*_tmp36*_tmp48*_tmp50*_tmp58 - 4*_tmp23*_tmp33*_tmp35*_tmp36*_tmp46*_tmp50*_tmp57 - 4*_tmp23*_tmp34*_tmp35*_tmp36*_tmp46*_tmp48*_tmp54 - 2*_tmp23*_tmp36*_tmp54*_tmp57 - 2*_tmp23*_tmp36*_tmp54*_tmp58 - 2*_tmp23*_tmp36*_tmp57*_tmp58 - 4*_tmp33*_tmp42*_tmp50*_tmp57*_tmp58 - _tmp33*_tmp42*_tmp50 - 4*_tmp34*_tmp42*_tmp48*_tmp54*_tmp58 - _tmp34*_tmp42*_tmp48 - 4*_tmp35*_tmp42*_tmp46*_tmp54*_tmp57 - _tmp35*_tmp42*_tmp46 + _tmp55*_tmp57 + _tmp55*_tmp58 + 2*_tmp55*_tmp73 + _tmp56*_tmp75 + _tmp56 + _tmp60*_tmp61 + _tmp60*_tmp62 + 4*_tmp60*_tmp73 + _tmp61*_tmp67 + _tmp62*_tmp64 + _tmp64*_tmp65 + _tmp65*_tmp67 + _tmp69*_tmp70 + _tmp70*_tmp71
    _tmp77 = shoulder_pan_dot*wrist_2_dot
    _tmp78 = _tmp3*_tmp36
    _tmp79 = _tmp23*_tmp63
    _tmp80 = _tmp23*_tmp66
    _tmp81 = _tmp3**2
    _tmp82 = _tmp43*_tmp81
    _tmp83 = _tmp58*_tmp82
    _tmp84 = _tmp54*_tmp57
    _tmp85 = 4*_tmp43
    _tmp86 = _tmp43*_tmp54
    _tmp87 = _tmp58*_tmp86
    _tmp88 = 4*_tmp37
    _tmp89 = _tmp57*_tmp68
    _tmp90 = 4*_tmp58
    _tmp91 = _tmp37*_tmp90
    _tmp92 = _tmp54*_tmp79
    _tmp93 = 4*_tmp80
    _tmp94 = _tmp37*_tmp93
    _tmp95 = _tmp59*_tmp63
    _tmp96 = 8*_tmp43
    _tmp97 = 2*_tmp43*_tmp81
    _tmp98 = _tmp57*_tmp59
    _tmp99 = _tmp54*_tmp72
    _tmp100 = _tmp35*_tmp99
    _tmp101 = _tmp100*_tmp96 - 4*_tmp23*_tmp33*_tmp34*_tmp35*_tmp46*_tmp48*_tmp50 - 8*_tmp23*_tmp33*_tmp37*_tmp50*_tmp57*_tmp58 - 2*_tmp23*_tmp33*_tmp37*_tmp50 - 2*_tmp23*_tmp33*_tmp50*_tmp57 - 2*_tmp23*_tmp33*_tmp50*_tmp58 - 8*_tmp23*_tmp34*_tmp37*_tmp48*_tmp54*_tmp58 - 2*_tmp23*_tmp34*_tmp37*_tmp48 - 2*_tmp23*_tmp34*_tmp48*_tmp54 - 2*_tmp23*_tmp34*_tmp48*_tmp58 - 8*_tmp23*_tmp35*_tmp37*_tmp46*_tmp54*_tmp57 - 2*_tmp23*_tmp35*_tmp37*_tmp46 - 2*_tmp23*_tmp35*_tmp46*_tmp54 - 2*_tmp23*_tmp35*_tmp46*_tmp57 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50*_tmp58*_tmp81 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50*_tmp57*_tmp81 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48*_tmp54*_tmp81 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48 - 8*_tmp36*_tmp42*_tmp54*_tmp57*_tmp58 - 2*_tmp36*_tmp42*_tmp54*_tmp57*_tmp81 - 2*_tmp36*_tmp42*_tmp54*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp54 - 2*_tmp36*_tmp42*_tmp57*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp57 - 2*_tmp36*_tmp42*_tmp58 + 8*_tmp37*_tmp68*_tmp73 + _tmp43 + _tmp54*_tmp82 + _tmp54*_tmp94 + _tmp57*_tmp82 + _tmp57*_tmp94 + _tmp58*_tmp95*_tmp96 + _tmp59*_tmp66*_tmp97 + _tmp66*_tmp96*_tmp98 + _tmp68*_tmp75 + _tmp68*_tmp91 + _tmp68 + _tmp73*_tmp97 + _tmp74*_tmp85 + _tmp79*_tmp91 + _tmp79 + _tmp80 + 4*_tmp83*_tmp84 + _tmp83 + _tmp84*_tmp85 + _tmp84*_tmp93 + 4*_tmp87 + _tmp88*_tmp89 + _tmp88*_tmp92 + _tmp90*_tmp92 + _tmp95*_tmp97
    _tmp102 = shoulder_pan_dot*wrist_3_dot
    _tmp103 = 139521246075*_tmp35
    _tmp104 = 279042492150*_tmp35
    _tmp105 = _tmp104*_tmp54
    _tmp106 = _tmp46*_tmp59
    _tmp107 = _tmp54*_tmp63
    _tmp108 = 279042492150*_tmp72
    _tmp109 = 279042492150*_tmp106
    _tmp110 = _tmp46*_tmp50
    _tmp111 = 151170247500*_tmp110
    _tmp112 = _tmp33*_tmp35
    _tmp113 = 151170247500*_tmp112
    _tmp114 = _tmp33*_tmp72
    _tmp115 = _tmp35*_tmp50*_tmp63
    _tmp116 = 667421074184*_tmp37
    _tmp117 = _tmp116*_tmp59
    _tmp118 = _tmp116*_tmp63
    _tmp119 = _tmp116*_tmp66
    _tmp120 = 9259867624994*_tmp66
    _tmp121 = 9259867624994*_tmp58
    _tmp122 = _tmp66*_tmp84
    _tmp123 = 18519735249988*_tmp58
    _tmp124 = 1334842148368*_tmp37
    _tmp125 = _tmp107*_tmp124
    _tmp126 = _tmp124*_tmp66
    _tmp127 = _tmp124*_tmp98
    _tmp128 = _tmp124*_tmp58
    _tmp129 = _tmp38*_tmp81
    _tmp130 = 667421074184*_tmp23
    _tmp131 = _tmp130*_tmp43
    _tmp132 = 1334842148368*_tmp23
    _tmp133 = _tmp43*_tmp84
    _tmp134 = _tmp132*_tmp43
    _tmp135 = _tmp54*_tmp81
    _tmp136 = _tmp57*_tmp81
    _tmp137 = _tmp58*_tmp81
    _tmp138 = 2669684296736*_tmp37
    _tmp139 = _tmp138*_tmp58
    _tmp140 = _tmp124*_tmp81
    _tmp141 = 2669684296736*_tmp23
    _tmp142 = _tmp59*_tmp73
    _tmp143 = 1334842148368*_tmp43
    _tmp144 = 2669684296736*_tmp43
    _tmp145 = -_tmp100*_tmp141*_tmp43 - _tmp103 - _tmp107*_tmp123 + _tmp107*_tmp139 + _tmp111 - _tmp113 + _tmp117*_tmp136 + _tmp117*_tmp137 + _tmp117 + _tmp118*_tmp135 + _tmp118*_tmp137 + _tmp118 + _tmp119*_tmp135 + _tmp119*_tmp136 + _tmp119 + _tmp120*_tmp54 + _tmp120*_tmp57 + _tmp121*_tmp59 + _tmp121*_tmp63 + _tmp122*_tmp138 - _tmp122*_tmp140 - 18519735249988*_tmp122 - _tmp123*_tmp98 - _tmp125*_tmp137 - _tmp125 - _tmp126*_tmp54 - _tmp126*_tmp57 - _tmp127*_tmp137 - _tmp127 - _tmp128*_tmp59 - _tmp128*_tmp63 - _tmp129*_tmp59 - _tmp129*_tmp63 - _tmp129*_tmp66 + _tmp130*_tmp86 + _tmp131*_tmp57 + _tmp131*_tmp58 - _tmp132*_tmp133 - _tmp132*_tmp87 + _tmp133*_tmp141*_tmp58 + _tmp134*_tmp73 - _tmp134*_tmp74 - _tmp138*_tmp142 + _tmp139*_tmp98 + _tmp140*_tmp142 + 18519735249988*_tmp142 + _tmp143*_tmp69 + _tmp143*_tmp71 - _tmp144*_tmp58*_tmp69 - _tmp144*_tmp66*_tmp89 - _tmp23*_tmp44 - 4629933812497*_tmp66
    _tmp146 = -_tmp111*_tmp57 + _tmp113*_tmp57 + 151170247500*_tmp114 + 151170247500*_tmp115 + _tmp145
    _tmp147 = _tmp103*_tmp54 + _tmp103*_tmp57 + _tmp104*_tmp95 - _tmp105*_tmp57 + 139521246075*_tmp106 + 9259867624994*_tmp107 - _tmp108*_tmp54 - _tmp109*_tmp57 + _tmp146 - 4629933812497*_tmp59 - 4629933812497*_tmp63 + 139521246075*_tmp72 + 9259867624994*_tmp98
    _tmp148 = _tmp16*shoulder_pan_dot
    _tmp149 = 13589453837500*_tmp50
    _tmp150 = _tmp33*_tmp63
    _tmp151 = 558084984300*_tmp35
    _tmp152 = _tmp104*_tmp57 + _tmp105 - 558084984300*_tmp106*_tmp57 + 32922145691984*_tmp107 + _tmp108 + _tmp109 - _tmp149 - _tmp151*_tmp84 + _tmp151*_tmp95 - 16461072845992*_tmp59 + 32922145691984*_tmp98 - 558084984300*_tmp99
    _tmp153 = _tmp146 + _tmp149*_tmp57 - 13589453837500*_tmp150 + _tmp152 - 16461072845992*_tmp63
    _tmp154 = _tmp7*shoulder_pan_dot
    _tmp155 = 302340495000*_tmp57
    _tmp156 = -_tmp110*_tmp155 + _tmp112*_tmp155 + 302340495000*_tmp114 + 302340495000*_tmp115 + _tmp145 - 27178907675000*_tmp150 + _tmp152 + 27178907675000*_tmp50*_tmp57 - 51561463614192*_tmp63
    _tmp157 = _tmp15*shoulder_pan_dot
    _tmp158 = np.cos(_tmp0)
    _tmp159 = 1700*_tmp158 + 1569*_tmp35
    _tmp160 = (3556947/800000000000)*_tmp159
    _tmp161 = 3556947*_tmp158 + 319751855*_tmp50
    _tmp162 = (17/8000000000)*_tmp161
    _tmp163 = shoulder_pan_dot**2
    _tmp164 = (1/20000000000000)*_tmp163
    _tmp165 = elbow_dot*wrist_1_dot
    _tmp166 = (3556947/400000000000)*_tmp159
    _tmp167 = shoulder_lift_dot*wrist_1_dot
    _tmp168 = elbow_dot*shoulder_lift_dot
    _tmp169 = _tmp11*_tmp2 + _tmp2*(166855268546*np.sin(_tmp12)*np.sin(_tmp13) + 2448992365727) + _tmp20*_tmp23*_tmp29
    _tmp170 = _tmp10 - 85682365727
    _tmp171 = _tmp42**2
    _tmp172 = 83427634273*_tmp171
    _tmp173 = (1/2500000000000)*_tmp3
    _tmp174 = (83427634273/2500000000000)*elbow_dot
    _tmp175 = _tmp37*_tmp39*wrist_2_dot
    _tmp176 = _tmp82*wrist_3_dot
    _tmp177 = (83427634273/2500000000000)*shoulder_lift_dot
    _tmp178 = (83427634273/2500000000000)*wrist_1_dot
    _tmp179 = (1/10000000000000)*_tmp102*(-_tmp170*_tmp21 + _tmp18) - 1/10000000000000*_tmp169*_tmp77 + _tmp173*_tmp28*(_tmp172 - 84555000000) + _tmp174*_tmp175 + _tmp174*_tmp176 + _tmp175*_tmp177 + _tmp175*_tmp178 + _tmp176*_tmp177 + _tmp176*_tmp178 + _tmp23*_tmp6
    _tmp180 = (5580849843/800000000000)*_tmp35
    _tmp181 = (5580849843/400000000000)*_tmp35
    _tmp182 = _tmp173*elbow_dot
    _tmp183 = wrist_3_dot*(_tmp172 + 1127365727)
    _tmp184 = _tmp173*_tmp183
    _tmp185 = _tmp39*(_tmp171 - 1)
    _tmp186 = (83427634273/2500000000000)*_tmp185
    _tmp187 = (83427634273/5000000000000)*_tmp52
    _tmp188 = (83427634273/5000000000000)*_tmp185
    _tmp189 = (1/5000000000000)*_tmp25 + (1/5000000000000)*_tmp27
    _tmp190 = (83427634273/5000000000000)*_tmp163
    _tmp191 = wrist_2_dot*(83427634273*_tmp37 - 84555000000)
    _tmp192 = _tmp173*_tmp191
    _tmp193 = _tmp43*(_tmp23**2 - 1)
    _tmp194 = (83427634273/2500000000000)*_tmp193
    _tmp195 = (83427634273/5000000000000)*_tmp193
    _tmp196 = _tmp170*_tmp21 + _tmp19
    _out_0_0 = -83427634273/2500000000000*_tmp101*_tmp102 + _tmp14*_tmp15 + _tmp14*_tmp16 + _tmp14*_tmp7 + _tmp147*_tmp148 + _tmp15*_tmp22 + _tmp15*_tmp31 + _tmp153*_tmp154 + _tmp156*_tmp157 + _tmp16*_tmp22 - _tmp2*_tmp3*_tmp6 + _tmp22*_tmp7 + (1/5000000000000)*_tmp28*(-_tmp25 + _tmp27) + (1/20000000000000)*_tmp30*_tmp32 + _tmp31*_tmp7 + (1/20000000000000)*_tmp51*_tmp52 + _tmp51*_tmp7*shoulder_lift_dot + (1/20000000000000)*_tmp53*(8169984177500*_tmp34 + _tmp51) - 83427634273/2500000000000*_tmp76*_tmp77*_tmp78
    _out_1_0 = -_tmp156*_tmp164 - _tmp160*_tmp32 - 17/4000000000*_tmp161*_tmp168 - _tmp162*_tmp52 - _tmp165*_tmp166 - _tmp166*_tmp167 + _tmp179
    _out_2_0 = -_tmp153*_tmp164 + _tmp162*_tmp53 - _tmp165*_tmp181 - _tmp167*_tmp181 + _tmp179 - _tmp180*_tmp32
    _out_3_0 = -_tmp147*_tmp164 + _tmp160*_tmp53 + _tmp168*_tmp181 + _tmp179 + _tmp180*_tmp52
    _out_4_0 = _tmp102*_tmp189 + _tmp148*_tmp169 + _tmp154*_tmp169 + _tmp157*_tmp169 + _tmp165*_tmp186 + _tmp167*_tmp186 + _tmp168*_tmp186 + _tmp182*_tmp183 + _tmp184*shoulder_lift_dot + _tmp184*wrist_1_dot + _tmp185*_tmp187 + _tmp188*_tmp32 + _tmp188*_tmp53 + _tmp190*_tmp76*_tmp78 - 83427634273/5000000000000*_tmp28*_tmp5
    _out_5_0 = _tmp101*_tmp190 + _tmp148*_tmp196 + _tmp154*_tmp196 + _tmp157*_tmp196 + _tmp165*_tmp194 + _tmp167*_tmp194 + _tmp168*_tmp194 + _tmp182*_tmp191 + _tmp187*_tmp193 - _tmp189*_tmp77 + _tmp192*shoulder_lift_dot + _tmp192*wrist_1_dot + _tmp195*_tmp32 + _tmp195*_tmp53 + _tmp6
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 6). Operations after CSE: 938.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (6,))[0]
        return _array(_res, _float)
    return _batched(_reduced_bias_rows, (_q, _eta, _p,), (6,))


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = math.cos(wrist_2)
    _tmp1 = (85682365727/5000000000000)*wrist_3_dot
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(wrist_2)
    _tmp4 = 2*wrist_3
    _tmp5 = math.sin(_tmp4)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = (83427634273/10000000000000)*_tmp6*wrist_2_dot
    _tmp8 = elbow + shoulder_lift + wrist_1
    _tmp9 = math.sin(_tmp8)
    _tmp10 = math.sin(wrist_3)
    _tmp11 = (_tmp10*_tmp10)
    _tmp12 = (_tmp3*_tmp3)
    _tmp13 = 333710537092*_tmp11
    _tmp14 = _tmp12*_tmp13
    _tmp15 = _tmp14 + 4823306187503
    _tmp16 = math.sin(wrist_1)
    _tmp17 = 139521246075*_tmp16
    _tmp18 = -_tmp17
    _tmp19 = (1/20000000000000)*elbow_dot
    _tmp20 = _tmp11*_tmp12
    _tmp21 = math.cos(elbow)
    _tmp22 = _tmp16*_tmp21
    _tmp23 = math.cos(wrist_1)
    _tmp24 = math.sin(elbow)
    _tmp25 = _tmp23*_tmp24
    _tmp26 = _tmp17 + 151170247500*_tmp22 + 151170247500*_tmp25
    _tmp27 = (1/20000000000000)*shoulder_lift_dot
    _tmp28 = math.cos(_tmp8)
    _tmp29 = 83427634273*math.cos(_tmp4)
    _tmp30 = -166855268546*_tmp11*_tmp12
    _tmp31 = math.sin(2*wrist_2)
    _tmp32 = math.cos(shoulder_lift)
    _tmp33 = 38824076505*_tmp23
    _tmp34 = math.cos(wrist_3)
    _tmp35 = _tmp23*_tmp34
    _tmp36 = _tmp10*_tmp16
    _tmp37 = _tmp0*_tmp36
    _tmp38 = 333710537092*_tmp3
    _tmp39 = _tmp10*_tmp38
    _tmp40 = _tmp39*(-_tmp35 + _tmp37)
    _tmp41 = math.sin(shoulder_lift)
    _tmp42 = 38824076505*_tmp16
    _tmp43 = _tmp34*_tmp36*_tmp38
    _tmp44 = _tmp0*_tmp13*_tmp3
    _tmp45 = _tmp23*_tmp44
    _tmp46 = _tmp24*(-_tmp16*_tmp41*_tmp44 - _tmp32*_tmp42 + _tmp32*_tmp43 + _tmp32*_tmp45 + 1542852382325*_tmp32 - _tmp33*_tmp41 + _tmp35*_tmp39*_tmp41)
    _tmp47 = _tmp21*_tmp32
    _tmp48 = (_tmp24*_tmp24)
    _tmp49 = (_tmp41*_tmp41)
    _tmp50 = (_tmp16*_tmp16)
    _tmp51 = _tmp32*_tmp41
    _tmp52 = _tmp23*_tmp51
    _tmp53 = _tmp41*_tmp47
    _tmp54 = _tmp24*_tmp53
    _tmp55 = _tmp22*_tmp25
    _tmp56 = _tmp16*_tmp52
    _tmp57 = _tmp48*_tmp49
    _tmp58 = _tmp0*_tmp10*_tmp34
    _tmp59 = 667421074184*_tmp58
    _tmp60 = _tmp21*_tmp24
    _tmp61 = _tmp35*_tmp37
    _tmp62 = _tmp50*_tmp57
    _tmp63 = 1334842148368*_tmp11
    _tmp64 = _tmp50*_tmp63
    _tmp65 = 2669684296736*_tmp11
    _tmp66 = 667421074184*_tmp20
    _tmp67 = 2669684296736*_tmp50
    _out_0_0 = -_tmp1*_tmp3*_tmp9*shoulder_pan_dot + (1/40000000000000)*_tmp15*(wrist_1_dot*wrist_1_dot) + _tmp19*shoulder_pan_dot*(_tmp21*(_tmp32*_tmp33 + _tmp32*_tmp40 + _tmp41*(-_tmp42 + _tmp43 + _tmp45 + 1542852382325)) + _tmp46) + _tmp19*wrist_1_dot*(_tmp15 + _tmp18) + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot + _tmp27*shoulder_pan_dot*(_tmp41*(-_tmp21*_tmp42 + _tmp21*_tmp45 + 1542852382325*_tmp21 + _tmp22*_tmp34*_tmp39 + 8169984177500) + _tmp46 + _tmp47*(_tmp33 + _tmp40)) + _tmp27*wrist_1_dot*(333710537092*_tmp11*_tmp12 - _tmp26 + 4823306187503) + _tmp7*elbow_dot + _tmp7*shoulder_lift_dot + _tmp7*wrist_1_dot + (1/20000000000000)*(elbow_dot*elbow_dot)*(_tmp18 + 166855268546*_tmp20 + 8368172610499) + (1/10000000000000)*elbow_dot*shoulder_lift_dot*(-_tmp17 + 6794726918750*_tmp21 - 75585123750*_tmp22 - 75585123750*_tmp25 - _tmp30 + 8368172610499) + (1/20000000000000)*(shoulder_lift_dot*shoulder_lift_dot)*(13589453837500*_tmp21 - _tmp26 - _tmp30 + 26069441994599) + (1/40000000000000)*(shoulder_pan_dot*shoulder_pan_dot)*(2669684296736*_tmp0*_tmp10*_tmp16*_tmp21*_tmp23*_tmp24*_tmp32*_tmp34*_tmp41 + 1334842148368*_tmp0*_tmp10*_tmp16*_tmp23*_tmp34*_tmp48 + 1334842148368*_tmp0*_tmp10*_tmp16*_tmp23*_tmp34*_tmp49 + 1334842148368*_tmp0*_tmp10*_tmp21*_tmp24*_tmp34*_tmp49 + 1334842148368*_tmp0*_tmp10*_tmp21*_tmp24*_tmp34*_tmp50 + 1334842148368*_tmp0*_tmp10*_tmp32*_tmp34*_tmp41*_tmp48 + 1334842148368*_tmp0*_tmp10*_tmp32*_tmp34*_tmp41*_tmp50 + 1334842148368*_tmp11*_tmp12*_tmp16*_tmp21*_tmp23*_tmp24*_tmp49 + 1334842148368*_tmp11*_tmp12*_tmp16*_tmp23*_tmp32*_tmp41*_tmp48 + 1334842148368*_tmp11*_tmp12*_tmp21*_tmp24*_tmp32*_tmp41*_tmp50 + 667421074184*_tmp11*_tmp12*_tmp48*_tmp49 + 667421074184*_tmp11*_tmp12*_tmp48*_tmp50 + 667421074184*_tmp11*_tmp12*_tmp49*_tmp50 + 1334842148368*_tmp11*_tmp16*_tmp21*_tmp23*_tmp24 + 1334842148368*_tmp11*_tmp16*_tmp23*_tmp32*_tmp41 + 1334842148368*_tmp11*_tmp21*_tmp24*_tmp32*_tmp41 + 2669684296736*_tmp11*_tmp48*_tmp49*_tmp50 + 667421074184*_tmp11*_tmp48 + 667421074184*_tmp11*_tmp49 + 667421074184*_tmp11*_tmp50 - _tmp13 - _tmp14*_tmp48 - _tmp14*_tmp49 - _tmp14*_tmp50 + 18519735249988*_tmp16*_tmp21*_tmp23*_tmp24*_tmp49 + 558084984300*_tmp16*_tmp21*_tmp24*_tmp32*_tmp41 + 302340495000*_tmp16*_tmp21*_tmp49 + 18519735249988*_tmp16*_tmp23*_tmp32*_tmp41*_tmp48 + 302340495000*_tmp16*_tmp24*_tmp32*_tmp41 + 279042492150*_tmp16*_tmp48 + 279042492150*_tmp16*_tmp49 - 558084984300*_tmp16*_tmp57 - 279042492150*_tmp16 - 1334842148368*_tmp20*_tmp62 + 558084984300*_tmp21*_tmp23*_tmp24*_tmp49 + 18519735249988*_tmp21*_tmp24*_tmp32*_tmp41*_tmp50 - 279042492150*_tmp21*_tmp25 - 27178907675000*_tmp21*_tmp49 + 27178907675000*_tmp21 - 302340495000*_tmp22 + 302340495000*_tmp23*_tmp24*_tmp49 + 558084984300*_tmp23*_tmp32*_tmp41*_tmp48 - 302340495000*_tmp23*_tmp53 - 27178907675000*_tmp24*_tmp51 - 302340495000*_tmp25 + 32922145691984*_tmp48*_tmp49 + 9259867624994*_tmp48*_tmp50 - _tmp48*_tmp51*_tmp58*_tmp67 - _tmp48*_tmp56*_tmp65 - _tmp48*_tmp64 - 16461072845992*_tmp48 + 9259867624994*_tmp49*_tmp50 - _tmp49*_tmp55*_tmp65 - _tmp49*_tmp58*_tmp60*_tmp67 - _tmp49*_tmp64 - 51561463614192*_tmp49 - _tmp50*_tmp54*_tmp65 - 4629933812497*_tmp50 - _tmp51*_tmp59 - 279042492150*_tmp52 - _tmp54*_tmp66 - 32922145691984*_tmp54 - _tmp55*_tmp66 - 9259867624994*_tmp55 - _tmp56*_tmp66 - 9259867624994*_tmp56 - 2669684296736*_tmp57*_tmp61 - _tmp57*_tmp63 - _tmp59*_tmp60 - 667421074184*_tmp61 - 18519735249988*_tmp62 + 60353366050550) + (1/20000000000000)*shoulder_pan_dot*wrist_1_dot*(_tmp28*(38824076505 - 166855268546*_tmp6) - _tmp29*_tmp31*_tmp9 + 83427634273*_tmp31*_tmp9) + (1/10000000000000)*shoulder_pan_dot*wrist_2_dot*(83427634273*_tmp0*_tmp5*_tmp9 - _tmp28*(_tmp29 + 2448992365727)) + (1/10000000000000)*(wrist_2_dot*wrist_2_dot)*(1266210000000 - 83427634273*_tmp11) + (85682365727/10000000000000)*(wrist_3_dot*wrist_3_dot)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = np.cos(wrist_2)
    _tmp1 = (85682365727/5000000000000)*wrist_3_dot
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(wrist_2)
    _tmp4 = 2*wrist_3
    _tmp5 = np.sin(_tmp4)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = (83427634273/10000000000000)*_tmp6*wrist_2_dot
    _tmp8 = elbow + shoulder_lift + wrist_1
    _tmp9 = np.sin(_tmp8)
    _tmp10 = np.sin(wrist_3)
    _tmp11 = _tmp10**2
    _tmp12 = _tmp3**2
    _tmp13 = 333710537092*_tmp11
    _tmp14 = _tmp12*_tmp13
    _tmp15 = _tmp14 + 4823306187503
    _tmp16 = np.sin(wrist_1)
    _tmp17 = 139521246075*_tmp16
    _tmp18 = -_tmp17
    _tmp19 = (1/20000000000000)*elbow_dot
    _tmp20 = _tmp11*_tmp12
    _tmp21 = np.cos(elbow)
    _tmp22 = _tmp16*_tmp21
    _tmp23 = np.cos(wrist_1)
    _tmp24 = np.sin(elbow)
    _tmp25 = _tmp23*_tmp24
    _tmp26 = _tmp17 + 151170247500*_tmp22 + 151170247500*_tmp25
    _tmp27 = (1/20000000000000)*shoulder_lift_dot
    _tmp28 = np.cos(_tmp8)
    _tmp29 = 83427634273*np.cos(_tmp4)
    _tmp30 = -166855268546*_tmp11*_tmp12
    _tmp31 = np.sin(2*wrist_2)
    _tmp32 = np.cos(shoulder_lift)
    _tmp33 = 38824076505*_tmp23
    _tmp34 = np.cos(wrist_3)
    _tmp35 = _tmp23*_tmp34
    _tmp36 = _tmp10*_tmp16
    _tmp37 = _tmp0*_tmp36
    _tmp38 = 333710537092*_tmp3
    _tmp39 = _tmp10*_tmp38
    _tmp40 = _tmp39*(-_tmp35 + _tmp37)
    _tmp41 = np.sin(shoulder_lift)
    _tmp42 = 38824076505*_tmp16
    _tmp43 = _tmp34*_tmp36*_tmp38
    _tmp44 = _tmp0*_tmp13*_tmp3
    _tmp45 = _tmp23*_tmp44
    _tmp46 = _tmp24*(-_tmp16*_tmp41*_tmp44 - _tmp32*_tmp42 + _tmp32*_tmp43 + _tmp32*_tmp45 + 1542852382325*_tmp32 - _tmp33*_tmp41 + _tmp35*_tmp39*_tmp41)
    _tmp47 = _tmp21*_tmp32
    _tmp48 = _tmp24**2
    _tmp49 = _tmp41**2
    _tmp50 = _tmp16**2
    _tmp51 = _tmp32*_tmp41
    _tmp52 = _tmp23*_tmp51
    _tmp53 = _tmp41*_tmp47
    _tmp54 = _tmp24*_tmp53
    _tmp55 = _tmp22*_tmp25
    _tmp56 = _tmp16*_tmp52
    _tmp57 = _tmp48*_tmp49
    _tmp58 = _tmp0*_tmp10*_tmp34
    _tmp59 = 667421074184*_tmp58
    _tmp60 = _tmp21*_tmp24
    _tmp61 = _tmp35*_tmp37
    _tmp62 = _tmp50*_tmp57
    _tmp63 = 1334842148368*_tmp11
    _tmp64 = _tmp50*_tmp63
    _tmp65 = 2669684296736*_tmp11
    _tmp66 = 667421074184*_tmp20
    _tmp67 = 2669684296736*_tmp50
    _out_0_0 = -_tmp1*_tmp3*_tmp9*shoulder_pan_dot + (1/40000000000000)*_tmp15*wrist_1_dot**2 + _tmp19*shoulder_pan_dot*(_tmp21*(_tmp32*_tmp33 + _tmp32*_tmp40 + _tmp41*(-_tmp42 + _tmp43 + _tmp45 + 1542852382325)) + _tmp46) + _tmp19*wrist_1_dot*(_tmp15 + _tmp18) + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot + _tmp27*shoulder_pan_dot*(_tmp41*(-_tmp21*_tmp42 + _tmp21*_tmp45 + 1542852382325*_tmp21 + _tmp22*_tmp34*_tmp39 + 8169984177500) + _tmp46 + _tmp47*(_tmp33 + _tmp40)) + _tmp27*wrist_1_dot*(333710537092*_tmp11*_tmp12 - _tmp26 + 4823306187503) + _tmp7*elbow_dot + _tmp7*shoulder_lift_dot + _tmp7*wrist_1_dot + (1/20000000000000)*elbow_dot**2*(_tmp18 + 166855268546*_tmp20 + 8368172610499) + (1/10000000000000)*elbow_dot*shoulder_lift_dot*(-_tmp17 + 6794726918750*_tmp21 - 75585123750*_tmp22 - 75585123750*_tmp25 - _tmp30 + 8368172610499) + (1/20000000000000)*shoulder_lift_dot**2*(13589453837500*_tmp21 - _tmp26 - _tmp30 + 26069441994599) + (1/40000000000000)*shoulder_pan_dot**2*(2669684296736*_tmp0*_tmp10*_tmp16*_tmp21*_tmp23*_tmp24*_tmp32*_tmp34*_tmp41 + 1334842148368*_tmp0*_tmp10*_tmp16*_tmp23*_tmp34*_tmp48 + 1334842148368*_tmp0*_tmp10*_tmp16*_tmp23*_tmp34*_tmp49 + 1334842148368*_tmp0*_tmp10*_tmp21*_tmp24*_tmp34*_tmp49 + 1334842148368*_tmp0*_tmp10*_tmp21*_tmp24*_tmp34*_tmp50 + 1334842148368*_tmp0*_tmp10*_tmp32*_tmp34*_tmp41*_tmp48 + 1334842148368*_tmp0*_tmp10*_tmp32*_tmp34*_tmp41*_tmp50 + 1334842148368*_tmp11*_tmp12*_tmp16*_tmp21*_tmp23*_tmp24*_tmp49 + 1334842148368*_tmp11*_tmp12*_tmp16*_tmp23*_tmp32*_tmp41*_tmp48 + 1334842148368*_tmp11*_tmp12*_tmp21*_tmp24*_tmp32*_tmp41*_tmp50 + 667421074184*_tmp11*_tmp12*_tmp48*_tmp49 + 667421074184*_tmp11*_tmp12*_tmp48*_tmp50 + 667421074184*_tmp11*_tmp12*_tmp49*_tmp50 + 1334842148368*_tmp11*_tmp16*_tmp21*_tmp23*_tmp24 + 1334842148368*_tmp11*_tmp16*_tmp23*_tmp32*_tmp41 + 1334842148368*_tmp11*_tmp21*_tmp24*_tmp32*_tmp41 + 2669684296736*_tmp11*_tmp48*_tmp49*_tmp50 + 667421074184*_tmp11*_tmp48 + 667421074184*_tmp11*_tmp49 + 667421074184*_tmp11*_tmp50 - _tmp13 - _tmp14*_tmp48 - _tmp14*_tmp49 - _tmp14*_tmp50 + 18519735249988*_tmp16*_tmp21*_tmp23*_tmp24*_tmp49 + 558084984300*_tmp16*_tmp21*_tmp24*_tmp32*_tmp41 + 302340495000*_tmp16*_tmp21*_tmp49 + 18519735249988*_tmp16*_tmp23*_tmp32*_tmp41*_tmp48 + 302340495000*_tmp16*_tmp24*_tmp32*_tmp41 + 279042492150*_tmp16*_tmp48 + 279042492150*_tmp16*_tmp49 - 558084984300*_tmp16*_tmp57 - 279042492150*_tmp16 - 1334842148368*_tmp20*_tmp62 + 558084984300*_tmp21*_tmp23*_tmp24*_tmp49 + 18519735249988*_tmp21*_tmp24*_tmp32*_tmp41*_tmp50 - 279042492150*_tmp21*_tmp25 - 27178907675000*_tmp21*_tmp49 + 27178907675000*_tmp21 - 302340495000*_tmp22 + 302340495000*_tmp23*_tmp24*_tmp49 + 558084984300*_tmp23*_tmp32*_tmp41*_tmp48 - 302340495000*_tmp23*_tmp53 - 27178907675000*_tmp24*_tmp51 - 302340495000*_tmp25 + 32922145691984*_tmp48*_tmp49 + 9259867624994*_tmp48*_tmp50 - _tmp48*_tmp51*_tmp58*_tmp67 - _tmp48*_tmp56*_tmp65 - _tmp48*_tmp64 - 16461072845992*_tmp48 + 9259867624994*_tmp49*_tmp50 - _tmp49*_tmp55*_tmp65 - _tmp49*_tmp58*_tmp60*_tmp67 - _tmp49*_tmp64 - 51561463614192*_tmp49 - _tmp50*_tmp54*_tmp65 - 4629933812497*_tmp50 - _tmp51*_tmp59 - 279042492150*_tmp52 - _tmp54*_tmp66 - 32922145691984*_tmp54 - _tmp55*_tmp66 - 9259867624994*_tmp55 - _tmp56*_tmp66 - 9259867624994*_tmp56 - 2669684296736*_tmp57*_tmp61 - _tmp57*_tmp63 - _tmp59*_tmp60 - 667421074184*_tmp61 - 18519735249988*_tmp62 + 60353366050550) + (1/20000000000000)*shoulder_pan_dot*wrist_1_dot*(_tmp28*(38824076505 - 166855268546*_tmp6) - _tmp29*_tmp31*_tmp9 + 83427634273*_tmp31*_tmp9) + (1/10000000000000)*shoulder_pan_dot*wrist_2_dot*(83427634273*_tmp0*_tmp5*_tmp9 - _tmp28*(_tmp29 + 2448992365727)) + (1/10000000000000)*wrist_2_dot**2*(1266210000000 - 83427634273*_tmp11) + (85682365727/10000000000000)*wrist_3_dot**2
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 494.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _kinetic_energy_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_kinetic_energy_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
        return _array(_res[0], _float)
    return _batched(_kinetic_energy_rows, (_q, _eta, _p,), ())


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
    _tmp48 = (_tmp31*_tmp31)
    _tmp49 = (83427634273/5000000000000)*_tmp48
    _tmp50 = (_tmp9*_tmp9)
    _tmp51 = (_tmp2*_tmp2)
    _tmp52 = (_tmp17*_tmp17)
    _tmp53 = _tmp0*_tmp2
    _tmp54 = _tmp53*_tmp9
    _tmp55 = _tmp50*_tmp51
    _tmp56 = _tmp17*_tmp55
    _tmp57 = _tmp18*_tmp9
    _tmp58 = _tmp18*_tmp53
    _tmp59 = (83427634273/1250000000000)*_tmp48
    _tmp60 = _tmp52*_tmp59
    _tmp61 = (_tmp25*_tmp25)
    _tmp62 = _tmp49*_tmp61
    _tmp63 = _tmp52*_tmp55
    _tmp64 = _tmp54*_tmp8
    _tmp65 = _tmp17*_tmp8
    _tmp66 = _tmp57*_tmp65
    _tmp67 = _tmp17*_tmp58
    _tmp68 = _tmp24*_tmp30*_tmp31
    _tmp69 = (83427634273/2500000000000)*_tmp68
    _tmp70 = _tmp8*_tmp9
    _tmp71 = (83427634273/625000000000)*_tmp48
    _tmp72 = (83427634273/2500000000000)*_tmp48*_tmp61
    _tmp73 = (83427634273/625000000000)*_tmp68
    _tmp74 = _tmp52*_tmp73
    _tmp75 = (5580849843/400000000000)*_tmp17
    _tmp76 = (60468099/4000000000)*_tmp57 + (60468099/4000000000)*_tmp65 + _tmp75 - 1087156307/800000000*_tmp8
    _tmp77 = elbow + shoulder_lift
    _tmp78 = _tmp77 + wrist_1
    _tmp79 = math.sin(_tmp78)
    _tmp80 = (83427634273/20000000000000)*_tmp79*math.sin(2*wrist_2)
    _tmp81 = 2*wrist_3
    _tmp82 = math.cos(_tmp81)
    _tmp83 = math.cos(_tmp78)
    _tmp84 = math.sin(_tmp81)
    _tmp85 = _tmp25*_tmp84
    _tmp86 = -_tmp80*_tmp82 + _tmp80 + (1/20000000000000)*_tmp83*(38824076505 - 166855268546*_tmp85)
    _tmp87 = _tmp86 + (61714095293/800000000000)*math.sin(_tmp77)
    _tmp88 = (3267993671/8000000000)*_tmp2 + _tmp87
    _tmp89 = (83427634273/10000000000000)*_tmp24*_tmp79*_tmp84 - 1/10000000000000*_tmp83*(83427634273*_tmp82 + 2448992365727)
    _tmp90 = -85682365727/5000000000000*_tmp25*_tmp79
    _tmp91 = -83427634273/5000000000000*_tmp48*_tmp61
    _tmp92 = (60468099/8000000000)*_tmp57 + (60468099/8000000000)*_tmp65 + _tmp91
    _tmp93 = -_tmp75 + (1087156307/1600000000)*_tmp8 - _tmp92 + 8368172610499/10000000000000
    _tmp94 = (5580849843/800000000000)*_tmp17
    _tmp95 = -_tmp92 - _tmp94 + 4823306187503/20000000000000
    _tmp96 = (83427634273/10000000000000)*_tmp85
    _tmp97 = (85682365727/5000000000000)*_tmp24
    _tmp98 = _tmp62 + 4823306187503/20000000000000
    _tmp99 = -_tmp94 + _tmp98
    _ne1 = -2717/20000*(shoulder_pan_dot*shoulder_pan_dot)
    _ne2 = -_tmp1
    _tmp5 = (_ne2*_ne2)
    _ne3 = -_tmp3
    _tmp4 = (58751/25000)*_ne3
    _tmp6 = (21178327591/100000000000)*_ne3
    _tmp7 = (1197/10000)*_ne3 + (17/40)*shoulder_lift_dot
    _tmp10 = _ne2*_tmp8 - _ne3*_tmp9
    _tmp11 = _ne2*_tmp9 + _ne3*_tmp8
    _ne4 = _tmp3*shoulder_lift_dot
    _ne5 = -_tmp1*shoulder_lift_dot
    _ne6 = -_tmp0*g
    _ne7 = -_tmp2*g
    _ne8 = _ne2*_tmp4 + (8393/1000)*_ne6
    _ne9 = (8393/1000)*_ne1 - 58751/25000*_ne4 + _tmp4*shoulder_lift_dot
    _ne10 = (8393/1000)*_ne7 - 58751/25000*_tmp5 - 58751/25000*(shoulder_lift_dot*shoulder_lift_dot)
    _ne11 = (22689067591/100000000000)*_ne4 - 7/25*_ne9 - _tmp6*shoulder_lift_dot
    _ne12 = _ne2*_tmp6 + (7/25)*_ne8
    _ne13 = (75537/5000000)*_ne5
    _ne14 = (17/40)*_ne2*_ne3 - 1197/10000*_ne2*shoulder_lift_dot + (1197/10000)*_ne5 + _ne6
    _ne15 = _ne1 + _ne3*_tmp7 - 17/40*_ne4 + (1197/10000)*_tmp5
    _ne16 = -1197/10000*_ne4 + _ne7 - 17/40*_tmp5 - _tmp7*shoulder_lift_dot
    _ne17 = _tmp10
    _tmp13 = (_ne17*_ne17)
    _ne18 = elbow_dot + shoulder_lift_dot
    _tmp14 = (_ne18*_ne18)
    _ne19 = _tmp11
    _tmp12 = (91/160)*_ne19
    _tmp15 = (11337078389/250000000000)*_ne19
    _tmp16 = (1569/4000)*_ne19
    _tmp19 = -_ne17*_tmp17 - _ne19*_tmp18
    _tmp20 = _ne17*_tmp18 - _ne19*_tmp17
    _ne20 = _ne4*_tmp8 - _ne5*_tmp9 - _tmp11*elbow_dot
    _ne21 = _ne4*_tmp9 + _ne5*_tmp8 + _tmp10*elbow_dot
    _ne22 = _ne14*_tmp8 - _ne16*_tmp9
    _ne23 = _ne14*_tmp9 + _ne16*_tmp8
    _ne24 = _ne17*_tmp12 + (91/40)*_ne22
    _ne25 = (91/40)*_ne15 + _ne18*_tmp12 - 91/160*_ne20
    _ne26 = (91/40)*_ne23 - 91/160*_tmp13 - 91/160*_tmp14
    _ne27 = -_ne18*_tmp15 + (12360828389/250000000000)*_ne20 - 1/4*_ne25
    _ne28 = _ne17*_tmp15 + (1/4)*_ne24
    _ne29 = (819/200000)*_ne21
    _ne30 = _ne17*_tmp16 + _ne22
    _ne31 = _ne15 + _ne18*_tmp16 - 1569/4000*_ne20
    _ne32 = _ne23 - 1569/4000*_tmp13 - 1569/4000*_tmp14
    _ne33 = _tmp19
    _ne34 = _ne18 + wrist_1_dot
    _tmp23 = (93/1000)*_ne34
    _tmp26 = _ne33*_tmp24 + _ne34*_tmp25
    _tmp27 = -_ne33*_tmp25 + _ne34*_tmp24
    _ne35 = _tmp20
    _tmp21 = (108247244469/1000000000000)*_ne35
    _ne36 = -_ne20*_tmp17 - _ne21*_tmp18 - _tmp20*wrist_1_dot
    _ne37 = _ne20*_tmp18 - _ne21*_tmp17 + _tmp19*wrist_1_dot
    _tmp22 = (10971/50000)*_ne37
    _ne38 = -_ne30*_tmp17 - _ne32*_tmp18
    _ne39 = _ne30*_tmp18 - _ne32*_tmp17
    _ne40 = (1219/1000)*_ne38
    _ne41 = (1219/1000)*_ne31
    _ne42 = (1219/1000)*_ne39
    _ne43 = _ne34*_tmp21 + (111172755531/1000000000000)*_ne36
    _ne44 = -_ne33*_tmp21
    _ne45 = _tmp22
    _ne46 = _ne33*_tmp23 - 93/1000*_ne37 + _ne38
    _ne47 = _ne31 - 93/1000*(_ne33*_ne33) - 93/1000*(_ne35*_ne35)
    _ne48 = _ne35*_tmp23 + (93/1000)*_ne36 + _ne39
    _ne49 = _tmp26
    _ne50 = _tmp27
    _ne51 = _ne35 + wrist_2_dot
    _tmp28 = (108247244469/1000000000000)*_ne51
    _tmp29 = (1893/20000)*_ne51
    _tmp32 = _ne49*_tmp30 - _ne51*_tmp31
    _tmp33 = _ne49*_tmp31 + _ne51*_tmp30
    _ne52 = _ne36*_tmp24 + _tmp27*wrist_2_dot
    _ne53 = -_ne36*_tmp25 - _tmp26*wrist_2_dot
    _ne54 = _ne46*_tmp24 + _ne47*_tmp25
    _ne55 = -_ne46*_tmp25 + _ne47*_tmp24
    _ne56 = (1219/1000)*_ne54
    _ne57 = (1219/1000)*_ne55
    _ne58 = (1219/1000)*_ne48
    _ne59 = _ne50*_tmp28 + (111172755531/1000000000000)*_ne52
    _ne60 = -_ne49*_tmp28 + (111172755531/1000000000000)*_ne53
    _ne61 = _tmp22
    _ne62 = _ne49*_tmp29 + (1893/20000)*_ne53 + _ne54
    _ne63 = _ne50*_tmp29 - 1893/20000*_ne52 + _ne55
    _ne64 = _ne48 - 1893/20000*(_ne49*_ne49) - 1893/20000*(_ne50*_ne50)
    _ne65 = _tmp32
    _ne66 = _ne50 + wrist_3_dot
    _ne67 = _tmp33
    _tmp34 = (83427634273/5000000000000)*_ne67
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
    _ne76 = (85682365727/5000000000000)*_ne53 - _ne65*_tmp34
    _ne77 = (16911/500000)*_ne69
    _ne78 = _ne56 + _tmp35 + _tmp36
    _tmp37 = _ne78*_tmp24
    _ne79 = _ne57 + _ne73
    _tmp38 = _ne79*_tmp25
    _ne80 = _ne58 - _ne72*_tmp31 + _ne74*_tmp30
    _ne81 = _ne59 - 1893/20000*_ne73 + _ne75*_tmp30 + _ne77*_tmp31
    _ne82 = _ne60 + _ne76 + (1893/20000)*_tmp35 + (1893/20000)*_tmp36
    _ne83 = _ne61 - _ne75*_tmp31 + _ne77*_tmp30
    _ne84 = _ne40 + _tmp37 - _tmp38
    _ne85 = _ne41 + _ne78*_tmp25 + _ne79*_tmp24
    _ne86 = _ne42 + _ne80
    _ne87 = _ne43 + (93/1000)*_ne80 + _ne81*_tmp24 - _ne82*_tmp25
    _ne88 = _ne44 + _ne81*_tmp25 + _ne82*_tmp24
    _ne89 = _ne45 + _ne83 - 93/1000*_tmp37 + (93/1000)*_tmp38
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
    _Mr_0_0 = (83427634273/625000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp24*_tmp30*_tmp31*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp48*_tmp50*_tmp61 + (83427634273/1250000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp48 + (4629933812497/5000000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp50 + (5580849843/200000000000)*_tmp0*_tmp17*_tmp2*_tmp8*_tmp9 + (60468099/4000000000)*_tmp0*_tmp17*_tmp2*_tmp9 + (5580849843/200000000000)*_tmp0*_tmp18*_tmp2*_tmp50 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp24*_tmp30*_tmp31*_tmp50 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp24*_tmp30*_tmp31*_tmp52 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp48*_tmp52*_tmp61*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp48*_tmp8*_tmp9 + (4629933812497/5000000000000)*_tmp0*_tmp2*_tmp52*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp24*_tmp30*_tmp31*_tmp50 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp24*_tmp30*_tmp31*_tmp51 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp48*_tmp51*_tmp61*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp48*_tmp8*_tmp9 + (4629933812497/5000000000000)*_tmp17*_tmp18*_tmp51*_tmp8*_tmp9 - _tmp17*_tmp18*_tmp69 + (5580849843/400000000000)*_tmp17*_tmp50 + (60468099/4000000000)*_tmp17*_tmp51*_tmp8 + (5580849843/400000000000)*_tmp17*_tmp51 + (5580849843/200000000000)*_tmp18*_tmp51*_tmp8*_tmp9 + (60468099/4000000000)*_tmp18*_tmp51*_tmp9 - _tmp18*_tmp56*_tmp73 + (83427634273/1250000000000)*_tmp24*_tmp30*_tmp31*_tmp51*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp24*_tmp30*_tmp31*_tmp52*_tmp8*_tmp9 + (83427634273/625000000000)*_tmp48*_tmp50*_tmp51*_tmp52 + (83427634273/2500000000000)*_tmp48*_tmp50*_tmp51*_tmp61 + (83427634273/2500000000000)*_tmp48*_tmp50*_tmp52*_tmp61 + (83427634273/2500000000000)*_tmp48*_tmp50 + (83427634273/2500000000000)*_tmp48*_tmp51*_tmp52*_tmp61 + (83427634273/2500000000000)*_tmp48*_tmp51 + (83427634273/2500000000000)*_tmp48*_tmp52 - _tmp49 + (2057634105749/1250000000000)*_tmp50*_tmp51 + (4629933812497/10000000000000)*_tmp50*_tmp52 - _tmp50*_tmp53*_tmp74 - _tmp50*_tmp60 - _tmp50*_tmp62 - _tmp50*_tmp67*_tmp71 - 2057634105749/2500000000000*_tmp50 + (4629933812497/10000000000000)*_tmp51*_tmp52 - _tmp51*_tmp60 - _tmp51*_tmp62 - _tmp51*_tmp66*_tmp71 - _tmp51*_tmp70*_tmp74 - 1087156307/800000000*_tmp51*_tmp8 - 3222591475887/1250000000000*_tmp51 - _tmp52*_tmp62 - _tmp52*_tmp64*_tmp71 - 4629933812497/20000000000000*_tmp52 - _tmp53*_tmp69 - 1087156307/800000000*_tmp54 - _tmp55*_tmp59 - 5580849843/200000000000*_tmp56 - 5580849843/400000000000*_tmp57*_tmp8 - 60468099/4000000000*_tmp58*_tmp8 - 5580849843/400000000000*_tmp58 - _tmp59*_tmp61*_tmp63 - 4629933812497/5000000000000*_tmp63 - _tmp64*_tmp72 - 2057634105749/1250000000000*_tmp64 - _tmp66*_tmp72 - 4629933812497/10000000000000*_tmp66 - _tmp67*_tmp72 - 4629933812497/10000000000000*_tmp67 - _tmp69*_tmp70 - _tmp76 + 1207067321011/400000000000
    _Mr_1_1 = -_tmp76 - _tmp91 + 26069441994599/10000000000000
    _Mr_2_2 = _tmp62 - _tmp75 + 8368172610499/10000000000000
    _Mr_4_4 = (83427634273/5000000000000)*(_tmp30*_tmp30) + 1182782365727/5000000000000
    _rhs_0_0 = _tau[0] - _ne112
    _rhs_1_0 = _tau[1] - _ne104
    _rhs_2_0 = _tau[2] - _ne98
    _rhs_3_0 = _tau[3] - _ne88
    _rhs_4_0 = _tau[4] - _ne83
    _rhs_5_0 = _tau[5] - _ne76
    _id0 = 1/_Mr_0_0
    _l1_0 = _tmp88*_id0
    _l2_0 = _tmp87*_id0
    _l3_0 = _tmp86*_id0
    _l4_0 = _tmp89*_id0
    _l5_0 = _tmp90*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp88
    _id1 = 1/_d1
    _w2_1 = _tmp93 - _l2_0*_tmp88
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp95 - _l3_0*_tmp88
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp96 - _l4_0*_tmp88
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp97 - _l5_0*_tmp88
    _l5_1 = _w5_1*_id1
    _d2 = _Mr_2_2 - _l2_0*_tmp87 - _l2_1*_w2_1
    _id2 = 1/_d2
    _w3_2 = _tmp99 - _l3_0*_tmp87 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp96 - _l4_0*_tmp87 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _tmp97 - _l5_0*_tmp87 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _tmp98 - _l3_0*_tmp86 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1/_d3
    _w4_3 = _tmp96 - _l4_0*_tmp86 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _tmp97 - _l5_0*_tmp86 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _Mr_4_4 - _l4_0*_tmp89 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1/_d4
    _w5_4 = -_l5_0*_tmp89 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_tmp90 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
    _id5 = 1/_d5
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
    _tmp48 = _tmp31**2
    _tmp49 = (83427634273/5000000000000)*_tmp48
    _tmp50 = _tmp9**2
    _tmp51 = _tmp2**2
    _tmp52 = _tmp17**2
    _tmp53 = _tmp0*_tmp2
    _tmp54 = _tmp53*_tmp9
    _tmp55 = _tmp50*_tmp51
    _tmp56 = _tmp17*_tmp55
    _tmp57 = _tmp18*_tmp9
    _tmp58 = _tmp18*_tmp53
    _tmp59 = (83427634273/1250000000000)*_tmp48
    _tmp60 = _tmp52*_tmp59
    _tmp61 = _tmp25**2
    _tmp62 = _tmp49*_tmp61
    _tmp63 = _tmp52*_tmp55
    _tmp64 = _tmp54*_tmp8
    _tmp65 = _tmp17*_tmp8
    _tmp66 = _tmp57*_tmp65
    _tmp67 = _tmp17*_tmp58
    _tmp68 = _tmp24*_tmp30*_tmp31
    _tmp69 = (83427634273/2500000000000)*_tmp68
    _tmp70 = _tmp8*_tmp9
    _tmp71 = (83427634273/625000000000)*_tmp48
    _tmp72 = (83427634273/2500000000000)*_tmp48*_tmp61
    _tmp73 = (83427634273/625000000000)*_tmp68
    _tmp74 = _tmp52*_tmp73
    _tmp75 = (5580849843/400000000000)*_tmp17
    _tmp76 = (60468099/4000000000)*_tmp57 + (60468099/4000000000)*_tmp65 + _tmp75 - 1087156307/800000000*_tmp8
    _tmp77 = elbow + shoulder_lift
    _tmp78 = _tmp77 + wrist_1
    _tmp79 = np.sin(_tmp78)
    _tmp80 = (83427634273/20000000000000)*_tmp79*np.sin(2*wrist_2)
    _tmp81 = 2*wrist_3
    _tmp82 = np.cos(_tmp81)
    _tmp83 = np.cos(_tmp78)
    _tmp84 = np.sin(_tmp81)
    _tmp85 = _tmp25*_tmp84
    _tmp86 = -_tmp80*_tmp82 + _tmp80 + (1/20000000000000)*_tmp83*(38824076505 - 166855268546*_tmp85)
    _tmp87 = _tmp86 + (61714095293/800000000000)*np.sin(_tmp77)
    _tmp88 = (3267993671/8000000000)*_tmp2 + _tmp87
    _tmp89 = (83427634273/10000000000000)*_tmp24*_tmp79*_tmp84 - 1/10000000000000*_tmp83*(83427634273*_tmp82 + 2448992365727)
    _tmp90 = -85682365727/5000000000000*_tmp25*_tmp79
    _tmp91 = -83427634273/5000000000000*_tmp48*_tmp61
    _tmp92 = (60468099/8000000000)*_tmp57 + (60468099/8000000000)*_tmp65 + _tmp91
    _tmp93 = -_tmp75 + (1087156307/1600000000)*_tmp8 - _tmp92 + 8368172610499/10000000000000
    _tmp94 = (5580849843/800000000000)*_tmp17
    _tmp95 = -_tmp92 - _tmp94 + 4823306187503/20000000000000
    _tmp96 = (83427634273/10000000000000)*_tmp85
    _tmp97 = (85682365727/5000000000000)*_tmp24
    _tmp98 = _tmp62 + 4823306187503/20000000000000
    _tmp99 = -_tmp94 + _tmp98
    _ne1 = -2717/20000*shoulder_pan_dot**2
    _ne2 = -_tmp1
    _tmp5 = _ne2**2
    _ne3 = -_tmp3
    _tmp4 = (58751/25000)*_ne3
    _tmp6 = (21178327591/100000000000)*_ne3
    _tmp7 = (1197/10000)*_ne3 + (17/40)*shoulder_lift_dot
    _tmp10 = _ne2*_tmp8 - _ne3*_tmp9
    _tmp11 = _ne2*_tmp9 + _ne3*_tmp8
    _ne4 = _tmp3*shoulder_lift_dot
    _ne5 = -_tmp1*shoulder_lift_dot
    _ne6 = -_tmp0*g
    _ne7 = -_tmp2*g
    _ne8 = _ne2*_tmp4 + (8393/1000)*_ne6
    _ne9 = (8393/1000)*_ne1 - 58751/25000*_ne4 + _tmp4*shoulder_lift_dot
    _ne10 = (8393/1000)*_ne7 - 58751/25000*_tmp5 - 58751/25000*shoulder_lift_dot**2
    _ne11 = (22689067591/100000000000)*_ne4 - 7/25*_ne9 - _tmp6*shoulder_lift_dot
    _ne12 = _ne2*_tmp6 + (7/25)*_ne8
    _ne13 = (75537/5000000)*_ne5
    _ne14 = (17/40)*_ne2*_ne3 - 1197/10000*_ne2*shoulder_lift_dot + (1197/10000)*_ne5 + _ne6
    _ne15 = _ne1 + _ne3*_tmp7 - 17/40*_ne4 + (1197/10000)*_tmp5
    _ne16 = -1197/10000*_ne4 + _ne7 - 17/40*_tmp5 - _tmp7*shoulder_lift_dot
    _ne17 = _tmp10
    _tmp13 = _ne17**2
    _ne18 = elbow_dot + shoulder_lift_dot
    _tmp14 = _ne18**2
    _ne19 = _tmp11
    _tmp12 = (91/160)*_ne19
    _tmp15 = (11337078389/250000000000)*_ne19
    _tmp16 = (1569/4000)*_ne19
    _tmp19 = -_ne17*_tmp17 - _ne19*_tmp18
    _tmp20 = _ne17*_tmp18 - _ne19*_tmp17
    _ne20 = _ne4*_tmp8 - _ne5*_tmp9 - _tmp11*elbow_dot
    _ne21 = _ne4*_tmp9 + _ne5*_tmp8 + _tmp10*elbow_dot
    _ne22 = _ne14*_tmp8 - _ne16*_tmp9
    _ne23 = _ne14*_tmp9 + _ne16*_tmp8
    _ne24 = _ne17*_tmp12 + (91/40)*_ne22
    _ne25 = (91/40)*_ne15 + _ne18*_tmp12 - 91/160*_ne20
    _ne26 = (91/40)*_ne23 - 91/160*_tmp13 - 91/160*_tmp14
    _ne27 = -_ne18*_tmp15 + (12360828389/250000000000)*_ne20 - 1/4*_ne25
    _ne28 = _ne17*_tmp15 + (1/4)*_ne24
    _ne29 = (819/200000)*_ne21
    _ne30 = _ne17*_tmp16 + _ne22
    _ne31 = _ne15 + _ne18*_tmp16 - 1569/4000*_ne20
    _ne32 = _ne23 - 1569/4000*_tmp13 - 1569/4000*_tmp14
    _ne33 = _tmp19
    _ne34 = _ne18 + wrist_1_dot
    _tmp23 = (93/1000)*_ne34
    _tmp26 = _ne33*_tmp24 + _ne34*_tmp25
    _tmp27 = -_ne33*_tmp25 + _ne34*_tmp24
    _ne35 = _tmp20
    _tmp21 = (108247244469/1000000000000)*_ne35
    _ne36 = -_ne20*_tmp17 - _ne21*_tmp18 - _tmp20*wrist_1_dot
    _ne37 = _ne20*_tmp18 - _ne21*_tmp17 + _tmp19*wrist_1_dot
    _tmp22 = (10971/50000)*_ne37
    _ne38 = -_ne30*_tmp17 - _ne32*_tmp18
    _ne39 = _ne30*_tmp18 - _ne32*_tmp17
    _ne40 = (1219/1000)*_ne38
    _ne41 = (1219/1000)*_ne31
    _ne42 = (1219/1000)*_ne39
    _ne43 = _ne34*_tmp21 + (111172755531/1000000000000)*_ne36
    _ne44 = -_ne33*_tmp21
    _ne45 = _tmp22
    _ne46 = _ne33*_tmp23 - 93/1000*_ne37 + _ne38
    _ne47 = _ne31 - 93/1000*_ne33**2 - 93/1000*_ne35**2
    _ne48 = _ne35*_tmp23 + (93/1000)*_ne36 + _ne39
    _ne49 = _tmp26
    _ne50 = _tmp27
    _ne51 = _ne35 + wrist_2_dot
    _tmp28 = (108247244469/1000000000000)*_ne51
    _tmp29 = (1893/20000)*_ne51
    _tmp32 = _ne49*_tmp30 - _ne51*_tmp31
    _tmp33 = _ne49*_tmp31 + _ne51*_tmp30
    _ne52 = _ne36*_tmp24 + _tmp27*wrist_2_dot
    _ne53 = -_ne36*_tmp25 - _tmp26*wrist_2_dot
    _ne54 = _ne46*_tmp24 + _ne47*_tmp25
    _ne55 = -_ne46*_tmp25 + _ne47*_tmp24
    _ne56 = (1219/1000)*_ne54
    _ne57 = (1219/1000)*_ne55
    _ne58 = (1219/1000)*_ne48
    _ne59 = _ne50*_tmp28 + (111172755531/1000000000000)*_ne52
    _ne60 = -_ne49*_tmp28 + (111172755531/1000000000000)*_ne53
    _ne61 = _tmp22
    _ne62 = _ne49*_tmp29 + (1893/20000)*_ne53 + _ne54
    _ne63 = _ne50*_tmp29 - 1893/20000*_ne52 + _ne55
    _ne64 = _ne48 - 1893/20000*_ne49**2 - 1893/20000*_ne50**2
    _ne65 = _tmp32
    _ne66 = _ne50 + wrist_3_dot
    _ne67 = _tmp33
    _tmp34 = (83427634273/5000000000000)*_ne67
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
    _ne76 = (85682365727/5000000000000)*_ne53 - _ne65*_tmp34
    _ne77 = (16911/500000)*_ne69
    _ne78 = _ne56 + _tmp35 + _tmp36
    _tmp37 = _ne78*_tmp24
    _ne79 = _ne57 + _ne73
    _tmp38 = _ne79*_tmp25
    _ne80 = _ne58 - _ne72*_tmp31 + _ne74*_tmp30
    _ne81 = _ne59 - 1893/20000*_ne73 + _ne75*_tmp30 + _ne77*_tmp31
    _ne82 = _ne60 + _ne76 + (1893/20000)*_tmp35 + (1893/20000)*_tmp36
    _ne83 = _ne61 - _ne75*_tmp31 + _ne77*_tmp30
    _ne84 = _ne40 + _tmp37 - _tmp38
    _ne85 = _ne41 + _ne78*_tmp25 + _ne79*_tmp24
    _ne86 = _ne42 + _ne80
    _ne87 = _ne43 + (93/1000)*_ne80 + _ne81*_tmp24 - _ne82*_tmp25
    _ne88 = _ne44 + _ne81*_tmp25 + _ne82*_tmp24
    _ne89 = _ne45 + _ne83 - 93/1000*_tmp37 + (93/1000)*_tmp38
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
    _Mr_0_0 = (83427634273/625000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp24*_tmp30*_tmp31*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp48*_tmp50*_tmp61 + (83427634273/1250000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp48 + (4629933812497/5000000000000)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp50 + (5580849843/200000000000)*_tmp0*_tmp17*_tmp2*_tmp8*_tmp9 + (60468099/4000000000)*_tmp0*_tmp17*_tmp2*_tmp9 + (5580849843/200000000000)*_tmp0*_tmp18*_tmp2*_tmp50 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp24*_tmp30*_tmp31*_tmp50 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp24*_tmp30*_tmp31*_tmp52 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp48*_tmp52*_tmp61*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp2*_tmp48*_tmp8*_tmp9 + (4629933812497/5000000000000)*_tmp0*_tmp2*_tmp52*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp24*_tmp30*_tmp31*_tmp50 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp24*_tmp30*_tmp31*_tmp51 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp48*_tmp51*_tmp61*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp17*_tmp18*_tmp48*_tmp8*_tmp9 + (4629933812497/5000000000000)*_tmp17*_tmp18*_tmp51*_tmp8*_tmp9 - _tmp17*_tmp18*_tmp69 + (5580849843/400000000000)*_tmp17*_tmp50 + (60468099/4000000000)*_tmp17*_tmp51*_tmp8 + (5580849843/400000000000)*_tmp17*_tmp51 + (5580849843/200000000000)*_tmp18*_tmp51*_tmp8*_tmp9 + (60468099/4000000000)*_tmp18*_tmp51*_tmp9 - _tmp18*_tmp56*_tmp73 + (83427634273/1250000000000)*_tmp24*_tmp30*_tmp31*_tmp51*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp24*_tmp30*_tmp31*_tmp52*_tmp8*_tmp9 + (83427634273/625000000000)*_tmp48*_tmp50*_tmp51*_tmp52 + (83427634273/2500000000000)*_tmp48*_tmp50*_tmp51*_tmp61 + (83427634273/2500000000000)*_tmp48*_tmp50*_tmp52*_tmp61 + (83427634273/2500000000000)*_tmp48*_tmp50 + (83427634273/2500000000000)*_tmp48*_tmp51*_tmp52*_tmp61 + (83427634273/2500000000000)*_tmp48*_tmp51 + (83427634273/2500000000000)*_tmp48*_tmp52 - _tmp49 + (2057634105749/1250000000000)*_tmp50*_tmp51 + (4629933812497/10000000000000)*_tmp50*_tmp52 - _tmp50*_tmp53*_tmp74 - _tmp50*_tmp60 - _tmp50*_tmp62 - _tmp50*_tmp67*_tmp71 - 2057634105749/2500000000000*_tmp50 + (4629933812497/10000000000000)*_tmp51*_tmp52 - _tmp51*_tmp60 - _tmp51*_tmp62 - _tmp51*_tmp66*_tmp71 - _tmp51*_tmp70*_tmp74 - 1087156307/800000000*_tmp51*_tmp8 - 3222591475887/1250000000000*_tmp51 - _tmp52*_tmp62 - _tmp52*_tmp64*_tmp71 - 4629933812497/20000000000000*_tmp52 - _tmp53*_tmp69 - 1087156307/800000000*_tmp54 - _tmp55*_tmp59 - 5580849843/200000000000*_tmp56 - 5580849843/400000000000*_tmp57*_tmp8 - 60468099/4000000000*_tmp58*_tmp8 - 5580849843/400000000000*_tmp58 - _tmp59*_tmp61*_tmp63 - 4629933812497/5000000000000*_tmp63 - _tmp64*_tmp72 - 2057634105749/1250000000000*_tmp64 - _tmp66*_tmp72 - 4629933812497/10000000000000*_tmp66 - _tmp67*_tmp72 - 4629933812497/10000000000000*_tmp67 - _tmp69*_tmp70 - _tmp76 + 1207067321011/400000000000
    _Mr_1_1 = -_tmp76 - _tmp91 + 26069441994599/10000000000000
    _Mr_2_2 = _tmp62 - _tmp75 + 8368172610499/10000000000000
    _Mr_4_4 = (83427634273/5000000000000)*_tmp30**2 + 1182782365727/5000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _rhs_0_0 = _tau[0] - _ne112
    _rhs_1_0 = _tau[1] - _ne104
    _rhs_2_0 = _tau[2] - _ne98
    _rhs_3_0 = _tau[3] - _ne88
    _rhs_4_0 = _tau[4] - _ne83
    _rhs_5_0 = _tau[5] - _ne76
    _id0 = 1/_Mr_0_0
    _l1_0 = _tmp88*_id0
    _l2_0 = _tmp87*_id0
    _l3_0 = _tmp86*_id0
    _l4_0 = _tmp89*_id0
    _l5_0 = _tmp90*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp88
    _id1 = 1/_d1
    _w2_1 = _tmp93 - _l2_0*_tmp88
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp95 - _l3_0*_tmp88
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp96 - _l4_0*_tmp88
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp97 - _l5_0*_tmp88
    _l5_1 = _w5_1*_id1
    _d2 = _Mr_2_2 - _l2_0*_tmp87 - _l2_1*_w2_1
    _id2 = 1/_d2
    _w3_2 = _tmp99 - _l3_0*_tmp87 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp96 - _l4_0*_tmp87 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _tmp97 - _l5_0*_tmp87 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _tmp98 - _l3_0*_tmp86 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1/_d3
    _w4_3 = _tmp96 - _l4_0*_tmp86 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _tmp97 - _l5_0*_tmp86 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _Mr_4_4 - _l4_0*_tmp89 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1/_d4
    _w5_4 = -_l5_0*_tmp89 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_tmp90 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
    _id5 = 1/_d5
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


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 12). Operations after CSE: 890.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _tau = _asarray(tau, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _tau.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (12,))


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    g, = _p
    _k0 = 63950371 / 40000000 * g
    _Mr_5_5 = 85682365727/5000000000000
    return (_k0, _Mr_5_5,)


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
    _k0, _Mr_5_5, = _c[1]
    _tmp0 = math.sin(wrist_3)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = (83427634273/5000000000000)*_tmp1
    _tmp3 = math.sin(elbow)
    _tmp4 = (_tmp3*_tmp3)
    _tmp5 = math.sin(shoulder_lift)
    _tmp6 = (_tmp5*_tmp5)
    _tmp7 = math.sin(wrist_1)
    _tmp8 = (_tmp7*_tmp7)
    _tmp9 = math.cos(elbow)
    _tmp10 = math.cos(wrist_1)
    _tmp11 = math.cos(shoulder_lift)
    _tmp12 = _tmp11*_tmp5
    _tmp13 = _tmp4*_tmp6
    _tmp14 = _tmp10*_tmp3
    _tmp15 = _tmp14*_tmp9
    _tmp16 = (5580849843/400000000000)*_tmp10
    _tmp17 = (83427634273/1250000000000)*_tmp1
    _tmp18 = _tmp17*_tmp8
    _tmp19 = math.sin(wrist_2)
    _tmp20 = (_tmp19*_tmp19)
    _tmp21 = _tmp2*_tmp20
    _tmp22 = _tmp13*_tmp8
    _tmp23 = _tmp10*_tmp9
    _tmp24 = _tmp3*_tmp9
    _tmp25 = _tmp12*_tmp24
    _tmp26 = _tmp7*_tmp9
    _tmp27 = _tmp14*_tmp26
    _tmp28 = _tmp11*_tmp7
    _tmp29 = _tmp28*_tmp5
    _tmp30 = _tmp10*_tmp29
    _tmp31 = math.cos(wrist_2)
    _tmp32 = _tmp24*_tmp31
    _tmp33 = math.cos(wrist_3)
    _tmp34 = _tmp0*_tmp33
    _tmp35 = (83427634273/2500000000000)*_tmp34
    _tmp36 = _tmp12*_tmp31
    _tmp37 = _tmp10*_tmp7
    _tmp38 = _tmp31*_tmp37
    _tmp39 = (83427634273/625000000000)*_tmp1
    _tmp40 = _tmp27*_tmp6
    _tmp41 = _tmp25*_tmp8
    _tmp42 = (83427634273/2500000000000)*_tmp1
    _tmp43 = _tmp20*_tmp42
    _tmp44 = _tmp13*_tmp34
    _tmp45 = _tmp34*_tmp4
    _tmp46 = _tmp45*_tmp8
    _tmp47 = _tmp6*_tmp8
    _tmp48 = _tmp34*_tmp47
    _tmp49 = (5580849843/400000000000)*_tmp7
    _tmp50 = (60468099/4000000000)*_tmp14 + (60468099/4000000000)*_tmp26 + _tmp49 - 1087156307/800000000*_tmp9
    _tmp51 = elbow + shoulder_lift
    _tmp52 = _tmp51 + wrist_1
    _tmp53 = math.sin(_tmp52)
    _tmp54 = 2*wrist_2
    _tmp55 = math.sin(_tmp54)
    _tmp56 = _tmp53*_tmp55
    _tmp57 = (83427634273/20000000000000)*_tmp56
    _tmp58 = 2*wrist_3
    _tmp59 = math.cos(_tmp58)
    _tmp60 = math.cos(_tmp52)
    _tmp61 = math.sin(_tmp58)
    _tmp62 = _tmp19*_tmp61
    _tmp63 = 166855268546*_tmp62 - 38824076505
    _tmp64 = -_tmp57*_tmp59 + _tmp57 - 1/20000000000000*_tmp60*_tmp63
    _tmp65 = _tmp64 + (61714095293/800000000000)*math.sin(_tmp51)
    _tmp66 = (3267993671/8000000000)*_tmp5 + _tmp65
    _tmp67 = 83427634273*_tmp59
    _tmp68 = (83427634273/10000000000000)*_tmp31*_tmp53*_tmp61 - 1/10000000000000*_tmp60*(_tmp67 + 2448992365727)
    _tmp69 = -85682365727/5000000000000*_tmp19*_tmp53
    _tmp70 = -83427634273/5000000000000*_tmp1*_tmp20
    _tmp71 = (60468099/8000000000)*_tmp14 + (60468099/8000000000)*_tmp26 + _tmp70
    _tmp72 = -_tmp49 - _tmp71 + (1087156307/1600000000)*_tmp9 + 8368172610499/10000000000000
    _tmp73 = (5580849843/800000000000)*_tmp7
    _tmp74 = -_tmp71 - _tmp73 + 4823306187503/20000000000000
    _tmp75 = (83427634273/10000000000000)*_tmp62
    _tmp76 = (85682365727/5000000000000)*_tmp31
    _tmp77 = _tmp21 + 4823306187503/20000000000000
    _tmp78 = -_tmp73 + _tmp77
    _tmp79 = (_tmp33*_tmp33)
    _tmp80 = (wrist_2_dot*wrist_2_dot)
    _tmp81 = (1/10000000000000)*elbow_dot
    _tmp82 = _tmp67*math.cos(_tmp54)
    _tmp83 = wrist_2 + wrist_3
    _tmp84 = wrist_2 - wrist_3
    _tmp85 = _tmp53*wrist_2_dot*(-_tmp82 + 166855268546*math.cos(_tmp83)*math.cos(_tmp84) + 2448992365727)
    _tmp86 = (1/10000000000000)*shoulder_lift_dot
    _tmp87 = (1/10000000000000)*wrist_1_dot
    _tmp88 = 83427634273*_tmp56*_tmp61
    _tmp89 = -_tmp88
    _tmp90 = 2*_tmp19*_tmp60
    _tmp91 = wrist_3_dot*(-_tmp89 - _tmp90*(_tmp67 + 85682365727))
    _tmp92 = _tmp31*_tmp53
    _tmp93 = 85682365727*_tmp92
    _tmp94 = 83427634273*_tmp60
    _tmp95 = _tmp61*_tmp94 + _tmp67*_tmp92
    _tmp96 = wrist_2_dot*wrist_3_dot
    _tmp97 = _tmp53*_tmp63 + _tmp55*_tmp94*(1 - _tmp59)
    _tmp98 = _tmp97*wrist_1_dot
    _tmp99 = (wrist_1_dot*wrist_1_dot)
    _tmp100 = 333710537092*_tmp1
    _tmp101 = _tmp19*_tmp31
    _tmp102 = _tmp100*_tmp101
    _tmp103 = _tmp10*_tmp102
    _tmp104 = 333710537092*_tmp34
    _tmp105 = _tmp104*_tmp19
    _tmp106 = 38824076505*_tmp10
    _tmp107 = _tmp3*(333710537092*_tmp0*_tmp10*_tmp11*_tmp19*_tmp33 - _tmp102*_tmp28 - _tmp103*_tmp5 - _tmp105*_tmp5*_tmp7 - _tmp106*_tmp11 + 38824076505*_tmp5*_tmp7 - 1542852382325*_tmp5) + _tmp9*(_tmp103*_tmp11 + 1542852382325*_tmp11 + _tmp28*(_tmp105 - 38824076505) + _tmp5*(333710537092*_tmp0*_tmp10*_tmp19*_tmp33 - _tmp102*_tmp7 - _tmp106))
    _tmp108 = (elbow_dot*elbow_dot)
    _tmp109 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp110 = _tmp0*_tmp31
    _tmp111 = _tmp110*_tmp8
    _tmp112 = _tmp24*_tmp33
    _tmp113 = 2*_tmp6
    _tmp114 = 2*_tmp8
    _tmp115 = _tmp12*_tmp33
    _tmp116 = 2*_tmp4
    _tmp117 = _tmp33*_tmp37
    _tmp118 = _tmp12*_tmp32
    _tmp119 = 2*_tmp110
    _tmp120 = -4*_tmp0*_tmp10*_tmp11*_tmp31*_tmp4*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp3*_tmp31*_tmp6*_tmp7*_tmp9 - 4*_tmp0*_tmp11*_tmp3*_tmp31*_tmp5*_tmp8*_tmp9 + 2*_tmp0*_tmp118 - 2*_tmp0*_tmp31*_tmp4*_tmp6 - 2*_tmp0*_tmp31*_tmp4*_tmp8 - 2*_tmp0*_tmp31*_tmp6*_tmp8 - 4*_tmp10*_tmp33*_tmp4*_tmp6*_tmp7 - _tmp10*_tmp33*_tmp7 - 4*_tmp11*_tmp33*_tmp4*_tmp5*_tmp8 - _tmp11*_tmp33*_tmp5 + _tmp110*_tmp4 + _tmp110*_tmp6 + 4*_tmp111*_tmp13 + _tmp111 + _tmp112*_tmp113 + _tmp112*_tmp114 + _tmp113*_tmp117 + _tmp114*_tmp115 + _tmp115*_tmp116 + 4*_tmp115*_tmp27 + _tmp116*_tmp117 + _tmp119*_tmp27 + _tmp119*_tmp30 - 4*_tmp3*_tmp33*_tmp6*_tmp8*_tmp9 - _tmp3*_tmp33*_tmp9
    _tmp121 = shoulder_pan_dot*wrist_2_dot
    _tmp122 = _tmp0*_tmp19
    _tmp123 = _tmp20*_tmp34
    _tmp124 = 4*_tmp34
    _tmp125 = 4*_tmp1
    _tmp126 = 4*_tmp8
    _tmp127 = _tmp1*_tmp126
    _tmp128 = _tmp36*_tmp4
    _tmp129 = 4*_tmp38
    _tmp130 = _tmp1*_tmp129
    _tmp131 = 8*_tmp34
    _tmp132 = 2*_tmp20*_tmp34
    _tmp133 = _tmp30*_tmp45
    _tmp134 = -4*_tmp0*_tmp10*_tmp11*_tmp20*_tmp33*_tmp4*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp11*_tmp33*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp20*_tmp3*_tmp33*_tmp6*_tmp7*_tmp9 - 4*_tmp0*_tmp10*_tmp3*_tmp33*_tmp7*_tmp9 - 4*_tmp0*_tmp11*_tmp20*_tmp3*_tmp33*_tmp5*_tmp8*_tmp9 - 4*_tmp0*_tmp11*_tmp3*_tmp33*_tmp5*_tmp9 - 2*_tmp0*_tmp20*_tmp33*_tmp4*_tmp6 - 2*_tmp0*_tmp20*_tmp33*_tmp4*_tmp8 - 2*_tmp0*_tmp20*_tmp33*_tmp6*_tmp8 - 8*_tmp0*_tmp33*_tmp4*_tmp6*_tmp8 - 2*_tmp0*_tmp33*_tmp4 - 2*_tmp0*_tmp33*_tmp6 - 2*_tmp0*_tmp33*_tmp8 - 8*_tmp1*_tmp10*_tmp31*_tmp4*_tmp6*_tmp7 - 2*_tmp1*_tmp10*_tmp31*_tmp7 - 8*_tmp1*_tmp11*_tmp31*_tmp4*_tmp5*_tmp8 - 2*_tmp1*_tmp11*_tmp31*_tmp5 + 8*_tmp1*_tmp27*_tmp36 - 8*_tmp1*_tmp3*_tmp31*_tmp6*_tmp8*_tmp9 - 2*_tmp1*_tmp3*_tmp31*_tmp9 - 4*_tmp10*_tmp11*_tmp3*_tmp31*_tmp5*_tmp7*_tmp9 - 2*_tmp10*_tmp31*_tmp4*_tmp7 - 2*_tmp10*_tmp31*_tmp6*_tmp7 - 2*_tmp11*_tmp31*_tmp4*_tmp5 - 2*_tmp11*_tmp31*_tmp5*_tmp8 + 4*_tmp123*_tmp22 + _tmp123*_tmp4 + _tmp123*_tmp6 + _tmp123*_tmp8 + _tmp124*_tmp13 + _tmp124*_tmp47 + _tmp125*_tmp128 + _tmp125*_tmp32*_tmp6 + _tmp126*_tmp128 + _tmp127*_tmp32 + _tmp127*_tmp36 + _tmp129*_tmp13 + _tmp130*_tmp4 + _tmp130*_tmp6 + _tmp131*_tmp40 + _tmp131*_tmp41 + _tmp132*_tmp25 + _tmp132*_tmp27 + _tmp132*_tmp30 + 8*_tmp133 - 2*_tmp3*_tmp31*_tmp6*_tmp9 - 2*_tmp3*_tmp31*_tmp8*_tmp9 + 4*_tmp32*_tmp47 + _tmp32 + _tmp34 + _tmp36 + _tmp38 + 4*_tmp46
    _tmp135 = shoulder_pan_dot*wrist_3_dot
    _tmp136 = 139521246075*_tmp10
    _tmp137 = 279042492150*_tmp10
    _tmp138 = _tmp26*_tmp3
    _tmp139 = _tmp12*_tmp4
    _tmp140 = _tmp24*_tmp6
    _tmp141 = 279042492150*_tmp29
    _tmp142 = _tmp3*_tmp6
    _tmp143 = _tmp142*_tmp26
    _tmp144 = _tmp12*_tmp15
    _tmp145 = _tmp3*_tmp7
    _tmp146 = 151170247500*_tmp145
    _tmp147 = 151170247500*_tmp23
    _tmp148 = 151170247500*_tmp12
    _tmp149 = 667421074184*_tmp1
    _tmp150 = _tmp149*_tmp24
    _tmp151 = _tmp12*_tmp149
    _tmp152 = _tmp149*_tmp37
    _tmp153 = 9259867624994*_tmp37
    _tmp154 = 9259867624994*_tmp8
    _tmp155 = _tmp13*_tmp37
    _tmp156 = 18519735249988*_tmp8
    _tmp157 = 1334842148368*_tmp1
    _tmp158 = _tmp139*_tmp157
    _tmp159 = _tmp157*_tmp37
    _tmp160 = _tmp140*_tmp157
    _tmp161 = _tmp157*_tmp8
    _tmp162 = _tmp100*_tmp20
    _tmp163 = 667421074184*_tmp31
    _tmp164 = _tmp163*_tmp34
    _tmp165 = 1334842148368*_tmp31
    _tmp166 = _tmp20*_tmp4
    _tmp167 = _tmp20*_tmp6
    _tmp168 = _tmp20*_tmp8
    _tmp169 = 2669684296736*_tmp1
    _tmp170 = _tmp169*_tmp8
    _tmp171 = _tmp157*_tmp20
    _tmp172 = 2669684296736*_tmp31
    _tmp173 = _tmp12*_tmp27
    _tmp174 = _tmp118*_tmp34
    _tmp175 = _tmp165*_tmp34
    _tmp176 = -_tmp104*_tmp31 + _tmp12*_tmp154 - _tmp12*_tmp161 - _tmp12*_tmp162 - _tmp133*_tmp172 - _tmp136 - _tmp139*_tmp156 + _tmp139*_tmp170 - _tmp140*_tmp156 + _tmp140*_tmp170 + _tmp146 - _tmp147 + _tmp150*_tmp167 + _tmp150*_tmp168 + _tmp150 + _tmp151*_tmp166 + _tmp151*_tmp168 + _tmp151 + _tmp152*_tmp166 + _tmp152*_tmp167 + _tmp152 + _tmp153*_tmp4 + _tmp153*_tmp6 + _tmp154*_tmp24 + _tmp155*_tmp169 - _tmp155*_tmp171 - 18519735249988*_tmp155 - _tmp158*_tmp168 - _tmp158 - _tmp159*_tmp4 - _tmp159*_tmp6 - _tmp160*_tmp168 - _tmp160 - _tmp161*_tmp24 - _tmp162*_tmp24 - _tmp162*_tmp37 + _tmp163*_tmp45 + _tmp164*_tmp6 + _tmp164*_tmp8 - _tmp165*_tmp44 - _tmp165*_tmp46 - _tmp165*_tmp48 - _tmp169*_tmp173 + _tmp171*_tmp173 + _tmp172*_tmp22*_tmp34 - _tmp172*_tmp34*_tmp40 + 18519735249988*_tmp173 - 2669684296736*_tmp174*_tmp8 + 1334842148368*_tmp174 + _tmp175*_tmp27 + _tmp175*_tmp30 - 4629933812497*_tmp37
    _tmp177 = _tmp14*_tmp148 - _tmp146*_tmp6 + _tmp147*_tmp6 + _tmp148*_tmp26 + _tmp176
    _tmp178 = -4629933812497*_tmp12 - _tmp13*_tmp137 + _tmp136*_tmp4 + _tmp136*_tmp6 + 139521246075*_tmp138 + 9259867624994*_tmp139 + 9259867624994*_tmp140 - _tmp141*_tmp4 - 279042492150*_tmp143 + 279042492150*_tmp144 + _tmp177 - 4629933812497*_tmp24 + 139521246075*_tmp29
    _tmp179 = _tmp87*shoulder_pan_dot
    _tmp180 = 13589453837500*_tmp3
    _tmp181 = _tmp12*_tmp9
    _tmp182 = -558084984300*_tmp10*_tmp13 + _tmp137*_tmp4 + _tmp137*_tmp6 + 279042492150*_tmp138 + 32922145691984*_tmp139 + 32922145691984*_tmp140 + _tmp141 - 558084984300*_tmp143 + 558084984300*_tmp144 - _tmp180 - 16461072845992*_tmp24 - 558084984300*_tmp29*_tmp4
    _tmp183 = -16461072845992*_tmp12 + _tmp177 + _tmp180*_tmp6 - 13589453837500*_tmp181 + _tmp182
    _tmp184 = _tmp81*shoulder_pan_dot
    _tmp185 = 302340495000*_tmp6
    _tmp186 = 302340495000*_tmp12
    _tmp187 = -51561463614192*_tmp12 + _tmp14*_tmp186 + 27178907675000*_tmp142 - _tmp145*_tmp185 + _tmp176 - 27178907675000*_tmp181 + _tmp182 + _tmp185*_tmp23 + _tmp186*_tmp26
    _tmp188 = _tmp86*shoulder_pan_dot
    _tmp189 = math.cos(elbow + wrist_1)
    _tmp190 = 1569*_tmp10 + 1700*_tmp189
    _tmp191 = (3556947/800000000000)*_tmp190
    _tmp192 = 3556947*_tmp189 + 319751855*_tmp3
    _tmp193 = (17/8000000000)*_tmp192
    _tmp194 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp195 = (1/20000000000000)*_tmp194
    _tmp196 = elbow_dot*wrist_1_dot
    _tmp197 = (3556947/400000000000)*_tmp190
    _tmp198 = shoulder_lift_dot*wrist_1_dot
    _tmp199 = elbow_dot*shoulder_lift_dot
    _tmp200 = 166855268546*_tmp31*_tmp60*_tmp61 + _tmp53*_tmp82 + _tmp53*(166855268546*math.sin(_tmp83)*math.sin(_tmp84) + 2448992365727)
    _tmp201 = _tmp67 - 85682365727
    _tmp202 = (83427634273/10000000000000)*_tmp61*_tmp80
    _tmp203 = 83427634273*_tmp79
    _tmp204 = (1/2500000000000)*_tmp19
    _tmp205 = _tmp101*_tmp42*wrist_2_dot
    _tmp206 = (83427634273/2500000000000)*_tmp123*wrist_3_dot
    _tmp207 = -1/10000000000000*_tmp121*_tmp200 + (1/10000000000000)*_tmp135*(-_tmp201*_tmp90 + _tmp88) + _tmp202*_tmp31 + _tmp204*_tmp96*(_tmp203 - 84555000000) + _tmp205*elbow_dot + _tmp205*shoulder_lift_dot + _tmp205*wrist_1_dot + _tmp206*elbow_dot + _tmp206*shoulder_lift_dot + _tmp206*wrist_1_dot + (3556947/200000000)*_tmp53*g
    _tmp208 = _tmp207 - _k0 * math.cos(_tmp51)
    _tmp209 = (5580849843/800000000000)*_tmp10
    _tmp210 = _tmp204*elbow_dot
    _tmp211 = wrist_3_dot*(_tmp203 + 1127365727)
    _tmp212 = _tmp204*_tmp211
    _tmp213 = _tmp101*(_tmp79 - 1)
    _tmp214 = (83427634273/2500000000000)*_tmp213
    _tmp215 = (83427634273/5000000000000)*_tmp108
    _tmp216 = (83427634273/5000000000000)*_tmp213
    _tmp217 = (1/5000000000000)*_tmp93 + (1/5000000000000)*_tmp95
    _tmp218 = (83427634273/5000000000000)*_tmp194
    _tmp219 = wrist_2_dot*(83427634273*_tmp1 - 84555000000)
    _tmp220 = _tmp204*_tmp219
    _tmp221 = _tmp34*((_tmp31*_tmp31) - 1)
    _tmp222 = (83427634273/2500000000000)*_tmp221
    _tmp223 = (83427634273/5000000000000)*_tmp221
    _tmp224 = _tmp201*_tmp90 + _tmp89
    _Mr_0_0 = (83427634273/625000000000)*_tmp0*_tmp10*_tmp11*_tmp3*_tmp31*_tmp33*_tmp5*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp31*_tmp33*_tmp4*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp31*_tmp33*_tmp6*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp31*_tmp33*_tmp4*_tmp5 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp31*_tmp33*_tmp5*_tmp8 + (83427634273/1250000000000)*_tmp0*_tmp3*_tmp31*_tmp33*_tmp6*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp3*_tmp31*_tmp33*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp20*_tmp4*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp20*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp20*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273/2500000000000)*_tmp1*_tmp20*_tmp4*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp20*_tmp4*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp20*_tmp6*_tmp8 + (83427634273/625000000000)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp4 + (83427634273/2500000000000)*_tmp1*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp8 + (4629933812497/5000000000000)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843/200000000000)*_tmp10*_tmp11*_tmp4*_tmp5 + (4629933812497/5000000000000)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843/200000000000)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099/4000000000)*_tmp10*_tmp3*_tmp6 + (5580849843/200000000000)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099/4000000000)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497/5000000000000)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp16 - 60468099/4000000000*_tmp12*_tmp23 - 1087156307/800000000*_tmp12*_tmp3 - _tmp13*_tmp17 - 5580849843/200000000000*_tmp13*_tmp7 - 5580849843/400000000000*_tmp15 - _tmp17*_tmp20*_tmp22 - _tmp18*_tmp4 - _tmp18*_tmp6 - _tmp2 - _tmp21*_tmp4 - _tmp21*_tmp6 - _tmp21*_tmp8 - 4629933812497/5000000000000*_tmp22 - _tmp25*_tmp43 - 2057634105749/1250000000000*_tmp25 - _tmp27*_tmp43 - 4629933812497/10000000000000*_tmp27 - _tmp30*_tmp39*_tmp4 - _tmp30*_tmp43 - 4629933812497/10000000000000*_tmp30 - _tmp32*_tmp35 - 83427634273/625000000000*_tmp32*_tmp48 - _tmp35*_tmp36 - _tmp35*_tmp38 - 83427634273/625000000000*_tmp36*_tmp46 - 83427634273/625000000000*_tmp38*_tmp44 - _tmp39*_tmp40 - _tmp39*_tmp41 + (2057634105749/1250000000000)*_tmp4*_tmp6 + (5580849843/400000000000)*_tmp4*_tmp7 + (4629933812497/10000000000000)*_tmp4*_tmp8 - 2057634105749/2500000000000*_tmp4 - _tmp50 + (60468099/4000000000)*_tmp6*_tmp7*_tmp9 + (5580849843/400000000000)*_tmp6*_tmp7 + (4629933812497/10000000000000)*_tmp6*_tmp8 - 1087156307/800000000*_tmp6*_tmp9 - 3222591475887/1250000000000*_tmp6 - 4629933812497/20000000000000*_tmp8 + 1207067321011/400000000000
    _Mr_1_1 = -_tmp50 - _tmp70 + 26069441994599/10000000000000
    _Mr_2_2 = _tmp21 - _tmp49 + 8368172610499/10000000000000
    _Mr_4_4 = (83427634273/5000000000000)*_tmp79 + 1182782365727/5000000000000
    _Vr_0_0 = (1/20000000000000)*_tmp107*_tmp108 + _tmp107*_tmp81*shoulder_lift_dot + (1/20000000000000)*_tmp109*(_tmp107 + 8169984177500*_tmp11) - 83427634273/2500000000000*_tmp120*_tmp121*_tmp122 - 83427634273/2500000000000*_tmp134*_tmp135 + _tmp178*_tmp179 + _tmp183*_tmp184 + _tmp187*_tmp188 - _tmp53*_tmp75*_tmp80 + _tmp81*_tmp85 + _tmp81*_tmp91 + _tmp81*_tmp98 + _tmp85*_tmp86 + _tmp85*_tmp87 + _tmp86*_tmp91 + _tmp86*_tmp98 + _tmp87*_tmp91 + (1/5000000000000)*_tmp96*(-_tmp93 + _tmp95) + (1/20000000000000)*_tmp97*_tmp99
    _Vr_1_0 = -_tmp108*_tmp193 - 1773169/400000*_tmp11*g - _tmp187*_tmp195 - _tmp191*_tmp99 - 17/4000000000*_tmp192*_tmp199 - _tmp196*_tmp197 - _tmp197*_tmp198 + _tmp208
    _Vr_2_0 = _tmp109*_tmp193 - _tmp16*_tmp196 - _tmp16*_tmp198 - _tmp183*_tmp195 + _tmp208 - _tmp209*_tmp99
    _Vr_3_0 = _tmp108*_tmp209 + _tmp109*_tmp191 + _tmp16*_tmp199 - _tmp178*_tmp195 + _tmp207
    _Vr_4_0 = _tmp109*_tmp216 + _tmp120*_tmp122*_tmp218 + _tmp135*_tmp217 + _tmp179*_tmp200 + _tmp184*_tmp200 + _tmp188*_tmp200 + _tmp196*_tmp214 + _tmp198*_tmp214 + _tmp199*_tmp214 + _tmp210*_tmp211 + _tmp212*shoulder_lift_dot + _tmp212*wrist_1_dot + _tmp213*_tmp215 + _tmp216*_tmp99 - 83427634273/5000000000000*_tmp61*_tmp96
    _Vr_5_0 = _tmp109*_tmp223 - _tmp121*_tmp217 + _tmp134*_tmp218 + _tmp179*_tmp224 + _tmp184*_tmp224 + _tmp188*_tmp224 + _tmp196*_tmp222 + _tmp198*_tmp222 + _tmp199*_tmp222 + _tmp202 + _tmp210*_tmp219 + _tmp215*_tmp221 + _tmp220*shoulder_lift_dot + _tmp220*wrist_1_dot + _tmp223*_tmp99
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp66*_u[1] + _tmp65*_u[2] + _tmp64*_u[3] + _tmp68*_u[4] + _tmp69*_u[5]
    _Mu_1_0 = _tmp66*_u[0] + _Mr_1_1*_u[1] + _tmp72*_u[2] + _tmp74*_u[3] + _tmp75*_u[4] + _tmp76*_u[5]
    _Mu_2_0 = _tmp65*_u[0] + _tmp72*_u[1] + _Mr_2_2*_u[2] + _tmp78*_u[3] + _tmp75*_u[4] + _tmp76*_u[5]
    _Mu_3_0 = _tmp64*_u[0] + _tmp74*_u[1] + _tmp78*_u[2] + _tmp77*_u[3] + _tmp75*_u[4] + _tmp76*_u[5]
    _Mu_4_0 = _tmp68*_u[0] + _tmp75*_u[1] + _tmp75*_u[2] + _tmp75*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp69*_u[0] + _tmp76*_u[1] + _tmp76*_u[2] + _tmp76*_u[3] + _Mr_5_5*_u[5]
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
    _tmp0 = np.sin(wrist_3)
    _tmp1 = _tmp0**2
    _tmp2 = (83427634273/5000000000000)*_tmp1
    _tmp3 = np.sin(elbow)
    _tmp4 = _tmp3**2
    _tmp5 = np.sin(shoulder_lift)
    _tmp6 = _tmp5**2
    _tmp7 = np.sin(wrist_1)
    _tmp8 = _tmp7**2
    _tmp9 = np.cos(elbow)
    _tmp10 = np.cos(wrist_1)
    _tmp11 = np.cos(shoulder_lift)
    _tmp12 = _tmp11*_tmp5
    _tmp13 = _tmp4*_tmp6
    _tmp14 = _tmp10*_tmp3
    _tmp15 = _tmp14*_tmp9
    _tmp16 = (5580849843/400000000000)*_tmp10
    _tmp17 = (83427634273/1250000000000)*_tmp1
    _tmp18 = _tmp17*_tmp8
    _tmp19 = np.sin(wrist_2)
    _tmp20 = _tmp19**2
    _tmp21 = _tmp2*_tmp20
    _tmp22 = _tmp13*_tmp8
    _tmp23 = _tmp10*_tmp9
    _tmp24 = _tmp3*_tmp9
    _tmp25 = _tmp12*_tmp24
    _tmp26 = _tmp7*_tmp9
    _tmp27 = _tmp14*_tmp26
    _tmp28 = _tmp11*_tmp7
    _tmp29 = _tmp28*_tmp5
    _tmp30 = _tmp10*_tmp29
    _tmp31 = np.cos(wrist_2)
    _tmp32 = _tmp24*_tmp31
    _tmp33 = np.cos(wrist_3)
    _tmp34 = _tmp0*_tmp33
    _tmp35 = (83427634273/2500000000000)*_tmp34
    _tmp36 = _tmp12*_tmp31
    _tmp37 = _tmp10*_tmp7
    _tmp38 = _tmp31*_tmp37
    _tmp39 = (83427634273/625000000000)*_tmp1
    _tmp40 = _tmp27*_tmp6
    _tmp41 = _tmp25*_tmp8
    _tmp42 = (83427634273/2500000000000)*_tmp1
    _tmp43 = _tmp20*_tmp42
    _tmp44 = _tmp13*_tmp34
    _tmp45 = _tmp34*_tmp4
    _tmp46 = _tmp45*_tmp8
    _tmp47 = _tmp6*_tmp8
    _tmp48 = _tmp34*_tmp47
    _tmp49 = (5580849843/400000000000)*_tmp7
    _tmp50 = (60468099/4000000000)*_tmp14 + (60468099/4000000000)*_tmp26 + _tmp49 - 1087156307/800000000*_tmp9
    _tmp51 = elbow + shoulder_lift
    _tmp52 = _tmp51 + wrist_1
    _tmp53 = np.sin(_tmp52)
    _tmp54 = 2*wrist_2
    _tmp55 = np.sin(_tmp54)
    _tmp56 = _tmp53*_tmp55
    _tmp57 = (83427634273/20000000000000)*_tmp56
    _tmp58 = 2*wrist_3
    _tmp59 = np.cos(_tmp58)
    _tmp60 = np.cos(_tmp52)
    _tmp61 = np.sin(_tmp58)
    _tmp62 = _tmp19*_tmp61
    _tmp63 = 166855268546*_tmp62 - 38824076505
    _tmp64 = -_tmp57*_tmp59 + _tmp57 - 1/20000000000000*_tmp60*_tmp63
    _tmp65 = _tmp64 + (61714095293/800000000000)*np.sin(_tmp51)
    _tmp66 = (3267993671/8000000000)*_tmp5 + _tmp65
    _tmp67 = 83427634273*_tmp59
    _tmp68 = (83427634273/10000000000000)*_tmp31*_tmp53*_tmp61 - 1/10000000000000*_tmp60*(_tmp67 + 2448992365727)
    _tmp69 = -85682365727/5000000000000*_tmp19*_tmp53
    _tmp70 = -83427634273/5000000000000*_tmp1*_tmp20
    _tmp71 = (60468099/8000000000)*_tmp14 + (60468099/8000000000)*_tmp26 + _tmp70
    _tmp72 = -_tmp49 - _tmp71 + (1087156307/1600000000)*_tmp9 + 8368172610499/10000000000000
    _tmp73 = (5580849843/800000000000)*_tmp7
    _tmp74 = -_tmp71 - _tmp73 + 4823306187503/20000000000000
    _tmp75 = (83427634273/10000000000000)*_tmp62
    _tmp76 = (85682365727/5000000000000)*_tmp31
    _tmp77 = _tmp21 + 4823306187503/20000000000000
    _tmp78 = -_tmp73 + _tmp77
    _tmp79 = _tmp33**2
    _tmp80 = wrist_2_dot**2
    _tmp81 = (1/10000000000000)*elbow_dot
    _tmp82 = _tmp67*np.cos(_tmp54)
    _tmp83 = wrist_2 + wrist_3
    _tmp84 = wrist_2 - wrist_3
    _tmp85 = _tmp53*wrist_2_dot*(-_tmp82 + 166855268546*np.cos(_tmp83)*np.cos(_tmp84) + 2448992365727)
    _tmp86 = (1/10000000000000)*shoulder_lift_dot
    _tmp87 = (1/10000000000000)*wrist_1_dot
    _tmp88 = 83427634273*_tmp56*_tmp61
    _tmp89 = -_tmp88
    _tmp90 = 2*_tmp19*_tmp60
    _tmp91 = wrist_3_dot*(-_tmp89 - _tmp90*(_tmp67 + 85682365727))
    _tmp92 = _tmp31*_tmp53
    _tmp93 = 85682365727*_tmp92
    _tmp94 = 83427634273*_tmp60
    _tmp95 = _tmp61*_tmp94 + _tmp67*_tmp92
    _tmp96 = wrist_2_dot*wrist_3_dot
    _tmp97 = _tmp53*_tmp63 + _tmp55*_tmp94*(1 - _tmp59)
    _tmp98 = _tmp97*wrist_1_dot
    _tmp99 = wrist_1_dot**2
    _tmp100 = 333710537092*_tmp1
    _tmp101 = _tmp19*_tmp31
    _tmp102 = _tmp100*_tmp101
    _tmp103 = _tmp10*_tmp102
    _tmp104 = 333710537092*_tmp34
    _tmp105 = _tmp104*_tmp19
    _tmp106 = 38824076505*_tmp10
    _tmp107 = _tmp3*(333710537092*_tmp0*_tmp10*_tmp11*_tmp19*_tmp33 - _tmp102*_tmp28 - _tmp103*_tmp5 - _tmp105*_tmp5*_tmp7 - _tmp106*_tmp11 + 38824076505*_tmp5*_tmp7 - 1542852382325*_tmp5) + _tmp9*(_tmp103*_tmp11 + 1542852382325*_tmp11 + _tmp28*(_tmp105 - 38824076505) + _tmp5*(333710537092*_tmp0*_tmp10*_tmp19*_tmp33 - _tmp102*_tmp7 - _tmp106))
    _tmp108 = elbow_dot**2
    _tmp109 = shoulder_lift_dot**2
    _tmp110 = _tmp0*_tmp31
    _tmp111 = _tmp110*_tmp8
    _tmp112 = _tmp24*_tmp33
    _tmp113 = 2*_tmp6
    _tmp114 = 2*_tmp8
    _tmp115 = _tmp12*_tmp33
    _tmp116 = 2*_tmp4
    _tmp117 = _tmp33*_tmp37
    _tmp118 = _tmp12*_tmp32
    _tmp119 = 2*_tmp110
    _tmp120 = -4*_tmp0*_tmp10*_tmp11*_tmp31*_tmp4*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp3*_tmp31*_tmp6*_tmp7*_tmp9 - 4*_tmp0*_tmp11*_tmp3*_tmp31*_tmp5*_tmp8*_tmp9 + 2*_tmp0*_tmp118 - 2*_tmp0*_tmp31*_tmp4*_tmp6 - 2*_tmp0*_tmp31*_tmp4*_tmp8 - 2*_tmp0*_tmp31*_tmp6*_tmp8 - 4*_tmp10*_tmp33*_tmp4*_tmp6*_tmp7 - _tmp10*_tmp33*_tmp7 - 4*_tmp11*_tmp33*_tmp4*_tmp5*_tmp8 - _tmp11*_tmp33*_tmp5 + _tmp110*_tmp4 + _tmp110*_tmp6 + 4*_tmp111*_tmp13 + _tmp111 + _tmp112*_tmp113 + _tmp112*_tmp114 + _tmp113*_tmp117 + _tmp114*_tmp115 + _tmp115*_tmp116 + 4*_tmp115*_tmp27 + _tmp116*_tmp117 + _tmp119*_tmp27 + _tmp119*_tmp30 - 4*_tmp3*_tmp33*_tmp6*_tmp8*_tmp9 - _tmp3*_tmp33*_tmp9
    _tmp121 = shoulder_pan_dot*wrist_2_dot
    _tmp122 = _tmp0*_tmp19
    _tmp123 = _tmp20*_tmp34
    _tmp124 = 4*_tmp34
    _tmp125 = 4*_tmp1
    _tmp126 = 4*_tmp8
    _tmp127 = _tmp1*_tmp126
    _tmp128 = _tmp36*_tmp4
    _tmp129 = 4*_tmp38
    _tmp130 = _tmp1*_tmp129
    _tmp131 = 8*_tmp34
    _tmp132 = 2*_tmp20*_tmp34
    _tmp133 = _tmp30*_tmp45
    _tmp134 = -4*_tmp0*_tmp10*_tmp11*_tmp20*_tmp33*_tmp4*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp11*_tmp33*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp20*_tmp3*_tmp33*_tmp6*_tmp7*_tmp9 - 4*_tmp0*_tmp10*_tmp3*_tmp33*_tmp7*_tmp9 - 4*_tmp0*_tmp11*_tmp20*_tmp3*_tmp33*_tmp5*_tmp8*_tmp9 - 4*_tmp0*_tmp11*_tmp3*_tmp33*_tmp5*_tmp9 - 2*_tmp0*_tmp20*_tmp33*_tmp4*_tmp6 - 2*_tmp0*_tmp20*_tmp33*_tmp4*_tmp8 - 2*_tmp0*_tmp20*_tmp33*_tmp6*_tmp8 - 8*_tmp0*_tmp33*_tmp4*_tmp6*_tmp8 - 2*_tmp0*_tmp33*_tmp4 - 2*_tmp0*_tmp33*_tmp6 - 2*_tmp0*_tmp33*_tmp8 - 8*_tmp1*_tmp10*_tmp31*_tmp4*_tmp6*_tmp7 - 2*_tmp1*_tmp10*_tmp31*_tmp7 - 8*_tmp1*_tmp11*_tmp31*_tmp4*_tmp5*_tmp8 - 2*_tmp1*_tmp11*_tmp31*_tmp5 + 8*_tmp1*_tmp27*_tmp36 - 8*_tmp1*_tmp3*_tmp31*_tmp6*_tmp8*_tmp9 - 2*_tmp1*_tmp3*_tmp31*_tmp9 - 4*_tmp10*_tmp11*_tmp3*_tmp31*_tmp5*_tmp7*_tmp9 - 2*_tmp10*_tmp31*_tmp4*_tmp7 - 2*_tmp10*_tmp31*_tmp6*_tmp7 - 2*_tmp11*_tmp31*_tmp4*_tmp5 - 2*_tmp11*_tmp31*_tmp5*_tmp8 + 4*_tmp123*_tmp22 + _tmp123*_tmp4 + _tmp123*_tmp6 + _tmp123*_tmp8 + _tmp124*_tmp13 + _tmp124*_tmp47 + _tmp125*_tmp128 + _tmp125*_tmp32*_tmp6 + _tmp126*_tmp128 + _tmp127*_tmp32 + _tmp127*_tmp36 + _tmp129*_tmp13 + _tmp130*_tmp4 + _tmp130*_tmp6 + _tmp131*_tmp40 + _tmp131*_tmp41 + _tmp132*_tmp25 + _tmp132*_tmp27 + _tmp132*_tmp30 + 8*_tmp133 - 2*_tmp3*_tmp31*_tmp6*_tmp9 - 2*_tmp3*_tmp31*_tmp8*_tmp9 + 4*_tmp32*_tmp47 + _tmp32 + _tmp34 + _tmp36 + _tmp38 + 4*_tmp46
    _tmp135 = shoulder_pan_dot*wrist_3_dot
    _tmp136 = 139521246075*_tmp10
    _tmp137 = 279042492150*_tmp10
    _tmp138 = _tmp26*_tmp3
    _tmp139 = _tmp12*_tmp4
    _tmp140 = _tmp24*_tmp6
    _tmp141 = 279042492150*_tmp29
    _tmp142 = _tmp3*_tmp6
    _tmp143 = _tmp142*_tmp26
    _tmp144 = _tmp12*_tmp15
    _tmp145 = _tmp3*_tmp7
    _tmp146 = 151170247500*_tmp145
    _tmp147 = 151170247500*_tmp23
    _tmp148 = 151170247500*_tmp12
    _tmp149 = 667421074184*_tmp1
    _tmp150 = _tmp149*_tmp24
    _tmp151 = _tmp12*_tmp149
    _tmp152 = _tmp149*_tmp37
    _tmp153 = 9259867624994*_tmp37
    _tmp154 = 9259867624994*_tmp8
    _tmp155 = _tmp13*_tmp37
    _tmp156 = 18519735249988*_tmp8
    _tmp157 = 1334842148368*_tmp1
    _tmp158 = _tmp139*_tmp157
    _tmp159 = _tmp157*_tmp37
    _tmp160 = _tmp140*_tmp157
    _tmp161 = _tmp157*_tmp8
    _tmp162 = _tmp100*_tmp20
    _tmp163 = 667421074184*_tmp31
    _tmp164 = _tmp163*_tmp34
    _tmp165 = 1334842148368*_tmp31
    _tmp166 = _tmp20*_tmp4
    _tmp167 = _tmp20*_tmp6
    _tmp168 = _tmp20*_tmp8
    _tmp169 = 2669684296736*_tmp1
    _tmp170 = _tmp169*_tmp8
    _tmp171 = _tmp157*_tmp20
    _tmp172 = 2669684296736*_tmp31
    _tmp173 = _tmp12*_tmp27
    _tmp174 = _tmp118*_tmp34
    _tmp175 = _tmp165*_tmp34
    _tmp176 = -_tmp104*_tmp31 + _tmp12*_tmp154 - _tmp12*_tmp161 - _tmp12*_tmp162 - _tmp133*_tmp172 - _tmp136 - _tmp139*_tmp156 + _tmp139*_tmp170 - _tmp140*_tmp156 + _tmp140*_tmp170 + _tmp146 - _tmp147 + _tmp150*_tmp167 + _tmp150*_tmp168 + _tmp150 + _tmp151*_tmp166 + _tmp151*_tmp168 + _tmp151 + _tmp152*_tmp166 + _tmp152*_tmp167 + _tmp152 + _tmp153*_tmp4 + _tmp153*_tmp6 + _tmp154*_tmp24 + _tmp155*_tmp169 - _tmp155*_tmp171 - 18519735249988*_tmp155 - _tmp158*_tmp168 - _tmp158 - _tmp159*_tmp4 - _tmp159*_tmp6 - _tmp160*_tmp168 - _tmp160 - _tmp161*_tmp24 - _tmp162*_tmp24 - _tmp162*_tmp37 + _tmp163*_tmp45 + _tmp164*_tmp6 + _tmp164*_tmp8 - _tmp165*_tmp44 - _tmp165*_tmp46 - _tmp165*_tmp48 - _tmp169*_tmp173 + _tmp171*_tmp173 + _tmp172*_tmp22*_tmp34 - _tmp172*_tmp34*_tmp40 + 18519735249988*_tmp173 - 2669684296736*_tmp174*_tmp8 + 1334842148368*_tmp174 + _tmp175*_tmp27 + _tmp175*_tmp30 - 4629933812497*_tmp37
    _tmp177 = _tmp14*_tmp148 - _tmp146*_tmp6 + _tmp147*_tmp6 + _tmp148*_tmp26 + _tmp176
    _tmp178 = -4629933812497*_tmp12 - _tmp13*_tmp137 + _tmp136*_tmp4 + _tmp136*_tmp6 + 139521246075*_tmp138 + 9259867624994*_tmp139 + 9259867624994*_tmp140 - _tmp141*_tmp4 - 279042492150*_tmp143 + 279042492150*_tmp144 + _tmp177 - 4629933812497*_tmp24 + 139521246075*_tmp29
    _tmp179 = _tmp87*shoulder_pan_dot
    _tmp180 = 13589453837500*_tmp3
    _tmp181 = _tmp12*_tmp9
    _tmp182 = -558084984300*_tmp10*_tmp13 + _tmp137*_tmp4 + _tmp137*_tmp6 + 279042492150*_tmp138 + 32922145691984*_tmp139 + 32922145691984*_tmp140 + _tmp141 - 558084984300*_tmp143 + 558084984300*_tmp144 - _tmp180 - 16461072845992*_tmp24 - 558084984300*_tmp29*_tmp4
    _tmp183 = -16461072845992*_tmp12 + _tmp177 + _tmp180*_tmp6 - 13589453837500*_tmp181 + _tmp182
    _tmp184 = _tmp81*shoulder_pan_dot
    _tmp185 = 302340495000*_tmp6
    _tmp186 = 302340495000*_tmp12
    _tmp187 = -51561463614192*_tmp12 + _tmp14*_tmp186 + 27178907675000*_tmp142 - _tmp145*_tmp185 + _tmp176 - 27178907675000*_tmp181 + _tmp182 + _tmp185*_tmp23 + _tmp186*_tmp26
    _tmp188 = _tmp86*shoulder_pan_dot
    _tmp189 = np.cos(elbow + wrist_1)
    _tmp190 = 1569*_tmp10 + 1700*_tmp189
    _tmp191 = (3556947/800000000000)*_tmp190
    _tmp192 = 3556947*_tmp189 + 319751855*_tmp3
    _tmp193 = (17/8000000000)*_tmp192
    _tmp194 = shoulder_pan_dot**2
    _tmp195 = (1/20000000000000)*_tmp194
    _tmp196 = elbow_dot*wrist_1_dot
    _tmp197 = (3556947/400000000000)*_tmp190
    _tmp198 = shoulder_lift_dot*wrist_1_dot
    _tmp199 = elbow_dot*shoulder_lift_dot
    _tmp200 = 166855268546*_tmp31*_tmp60*_tmp61 + _tmp53*_tmp82 + _tmp53*(166855268546*np.sin(_tmp83)*np.sin(_tmp84) + 2448992365727)
    _tmp201 = _tmp67 - 85682365727
    _tmp202 = (83427634273/10000000000000)*_tmp61*_tmp80
    _tmp203 = 83427634273*_tmp79
    _tmp204 = (1/2500000000000)*_tmp19
    _tmp205 = _tmp101*_tmp42*wrist_2_dot
    _tmp206 = (83427634273/2500000000000)*_tmp123*wrist_3_dot
    _tmp207 = -1/10000000000000*_tmp121*_tmp200 + (1/10000000000000)*_tmp135*(-_tmp201*_tmp90 + _tmp88) + _tmp202*_tmp31 + _tmp204*_tmp96*(_tmp203 - 84555000000) + _tmp205*elbow_dot + _tmp205*shoulder_lift_dot + _tmp205*wrist_1_dot + _tmp206*elbow_dot + _tmp206*shoulder_lift_dot + _tmp206*wrist_1_dot + (3556947/200000000)*_tmp53*g
    _tmp208 = _tmp207 - 63950371/40000000*g*np.cos(_tmp51)
    _tmp209 = (5580849843/800000000000)*_tmp10
    _tmp210 = _tmp204*elbow_dot
    _tmp211 = wrist_3_dot*(_tmp203 + 1127365727)
    _tmp212 = _tmp204*_tmp211
    _tmp213 = _tmp101*(_tmp79 - 1)
    _tmp214 = (83427634273/2500000000000)*_tmp213
    _tmp215 = (83427634273/5000000000000)*_tmp108
    _tmp216 = (83427634273/5000000000000)*_tmp213
    _tmp217 = (1/5000000000000)*_tmp93 + (1/5000000000000)*_tmp95
    _tmp218 = (83427634273/5000000000000)*_tmp194
    _tmp219 = wrist_2_dot*(83427634273*_tmp1 - 84555000000)
    _tmp220 = _tmp204*_tmp219
    _tmp221 = _tmp34*(_tmp31**2 - 1)
    _tmp222 = (83427634273/2500000000000)*_tmp221
    _tmp223 = (83427634273/5000000000000)*_tmp221
    _tmp224 = _tmp201*_tmp90 + _tmp89
    _Mr_0_0 = (83427634273/625000000000)*_tmp0*_tmp10*_tmp11*_tmp3*_tmp31*_tmp33*_tmp5*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp31*_tmp33*_tmp4*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp10*_tmp31*_tmp33*_tmp6*_tmp7 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp31*_tmp33*_tmp4*_tmp5 + (83427634273/1250000000000)*_tmp0*_tmp11*_tmp31*_tmp33*_tmp5*_tmp8 + (83427634273/1250000000000)*_tmp0*_tmp3*_tmp31*_tmp33*_tmp6*_tmp9 + (83427634273/1250000000000)*_tmp0*_tmp3*_tmp31*_tmp33*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp20*_tmp4*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp20*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp20*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273/1250000000000)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273/2500000000000)*_tmp1*_tmp20*_tmp4*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp20*_tmp4*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp20*_tmp6*_tmp8 + (83427634273/625000000000)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273/2500000000000)*_tmp1*_tmp4 + (83427634273/2500000000000)*_tmp1*_tmp6 + (83427634273/2500000000000)*_tmp1*_tmp8 + (4629933812497/5000000000000)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843/200000000000)*_tmp10*_tmp11*_tmp4*_tmp5 + (4629933812497/5000000000000)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843/200000000000)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099/4000000000)*_tmp10*_tmp3*_tmp6 + (5580849843/200000000000)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099/4000000000)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497/5000000000000)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp16 - 60468099/4000000000*_tmp12*_tmp23 - 1087156307/800000000*_tmp12*_tmp3 - _tmp13*_tmp17 - 5580849843/200000000000*_tmp13*_tmp7 - 5580849843/400000000000*_tmp15 - _tmp17*_tmp20*_tmp22 - _tmp18*_tmp4 - _tmp18*_tmp6 - _tmp2 - _tmp21*_tmp4 - _tmp21*_tmp6 - _tmp21*_tmp8 - 4629933812497/5000000000000*_tmp22 - _tmp25*_tmp43 - 2057634105749/1250000000000*_tmp25 - _tmp27*_tmp43 - 4629933812497/10000000000000*_tmp27 - _tmp30*_tmp39*_tmp4 - _tmp30*_tmp43 - 4629933812497/10000000000000*_tmp30 - _tmp32*_tmp35 - 83427634273/625000000000*_tmp32*_tmp48 - _tmp35*_tmp36 - _tmp35*_tmp38 - 83427634273/625000000000*_tmp36*_tmp46 - 83427634273/625000000000*_tmp38*_tmp44 - _tmp39*_tmp40 - _tmp39*_tmp41 + (2057634105749/1250000000000)*_tmp4*_tmp6 + (5580849843/400000000000)*_tmp4*_tmp7 + (4629933812497/10000000000000)*_tmp4*_tmp8 - 2057634105749/2500000000000*_tmp4 - _tmp50 + (60468099/4000000000)*_tmp6*_tmp7*_tmp9 + (5580849843/400000000000)*_tmp6*_tmp7 + (4629933812497/10000000000000)*_tmp6*_tmp8 - 1087156307/800000000*_tmp6*_tmp9 - 3222591475887/1250000000000*_tmp6 - 4629933812497/20000000000000*_tmp8 + 1207067321011/400000000000
    _Mr_1_1 = -_tmp50 - _tmp70 + 26069441994599/10000000000000
    _Mr_2_2 = _tmp21 - _tmp49 + 8368172610499/10000000000000
    _Mr_4_4 = (83427634273/5000000000000)*_tmp79 + 1182782365727/5000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _Vr_0_0 = (1/20000000000000)*_tmp107*_tmp108 + _tmp107*_tmp81*shoulder_lift_dot + (1/20000000000000)*_tmp109*(_tmp107 + 8169984177500*_tmp11) - 83427634273/2500000000000*_tmp120*_tmp121*_tmp122 - 83427634273/2500000000000*_tmp134*_tmp135 + _tmp178*_tmp179 + _tmp183*_tmp184 + _tmp187*_tmp188 - _tmp53*_tmp75*_tmp80 + _tmp81*_tmp85 + _tmp81*_tmp91 + _tmp81*_tmp98 + _tmp85*_tmp86 + _tmp85*_tmp87 + _tmp86*_tmp91 + _tmp86*_tmp98 + _tmp87*_tmp91 + (1/5000000000000)*_tmp96*(-_tmp93 + _tmp95) + (1/20000000000000)*_tmp97*_tmp99
    _Vr_1_0 = -_tmp108*_tmp193 - 1773169/400000*_tmp11*g - _tmp187*_tmp195 - _tmp191*_tmp99 - 17/4000000000*_tmp192*_tmp199 - _tmp196*_tmp197 - _tmp197*_tmp198 + _tmp208
    _Vr_2_0 = _tmp109*_tmp193 - _tmp16*_tmp196 - _tmp16*_tmp198 - _tmp183*_tmp195 + _tmp208 - _tmp209*_tmp99
    _Vr_3_0 = _tmp108*_tmp209 + _tmp109*_tmp191 + _tmp16*_tmp199 - _tmp178*_tmp195 + _tmp207
    _Vr_4_0 = _tmp109*_tmp216 + _tmp120*_tmp122*_tmp218 + _tmp135*_tmp217 + _tmp179*_tmp200 + _tmp184*_tmp200 + _tmp188*_tmp200 + _tmp196*_tmp214 + _tmp198*_tmp214 + _tmp199*_tmp214 + _tmp210*_tmp211 + _tmp212*shoulder_lift_dot + _tmp212*wrist_1_dot + _tmp213*_tmp215 + _tmp216*_tmp99 - 83427634273/5000000000000*_tmp61*_tmp96
    _Vr_5_0 = _tmp109*_tmp223 - _tmp121*_tmp217 + _tmp134*_tmp218 + _tmp179*_tmp224 + _tmp184*_tmp224 + _tmp188*_tmp224 + _tmp196*_tmp222 + _tmp198*_tmp222 + _tmp199*_tmp222 + _tmp202 + _tmp210*_tmp219 + _tmp215*_tmp221 + _tmp220*shoulder_lift_dot + _tmp220*wrist_1_dot + _tmp223*_tmp99
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp66*_u[1] + _tmp65*_u[2] + _tmp64*_u[3] + _tmp68*_u[4] + _tmp69*_u[5]
    _Mu_1_0 = _tmp66*_u[0] + _Mr_1_1*_u[1] + _tmp72*_u[2] + _tmp74*_u[3] + _tmp75*_u[4] + _tmp76*_u[5]
    _Mu_2_0 = _tmp65*_u[0] + _tmp72*_u[1] + _Mr_2_2*_u[2] + _tmp78*_u[3] + _tmp75*_u[4] + _tmp76*_u[5]
    _Mu_3_0 = _tmp64*_u[0] + _tmp74*_u[1] + _tmp78*_u[2] + _tmp77*_u[3] + _tmp75*_u[4] + _tmp76*_u[5]
    _Mu_4_0 = _tmp68*_u[0] + _tmp75*_u[1] + _tmp75*_u[2] + _tmp75*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp69*_u[0] + _tmp76*_u[1] + _tmp76*_u[2] + _tmp76*_u[3] + _Mr_5_5*_u[5]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    _out_5_0 = _Mu_5_0 + _Vr_5_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 6). Operations after CSE: 1351.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _u = _asarray(u, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _u.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (6,))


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
    _tmp6 = 177847350*math.cos(wrist_1)
    _tmp7 = 177847350*math.sin(wrist_1)
    _out_0_0 = _k0 * (_tmp0 * _tmp2 * _tmp6 - 44329225000 * _tmp0 - _tmp1 * _tmp4 * _tmp6 + _tmp3 * _tmp7 - 15987592750 * _tmp3 + _tmp5 * _tmp7 - 15987592750 * _tmp5 + 15151591301)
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
    _out_0_0 = (1/10000000000)*g*(_tmp0*_tmp2*_tmp6 - 44329225000*_tmp0 - _tmp1*_tmp4*_tmp6 + _tmp3*_tmp7 - 15987592750*_tmp3 + _tmp5*_tmp7 - 15987592750*_tmp5 + 15151591301)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 28.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
    return _batched(_potential_energy_rows, (_q, _p,), ())


def _gravity_constants(_p):
    """The terms of gravity that read the parameters alone."""
    g, = _p
    _k0 = 63950371 / 40000000 * g
    _k1 = 1773169 / 400000 * g
    return (_k0, _k1,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _c = _GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _GRAVITY_CONSTANTS[0] = (_p[:], _gravity_constants(_p), None)
    _k0, _k1, = _c[1]
    _tmp0 = elbow + shoulder_lift
    _tmp1 = _k0 * math.cos(_tmp0)
    _tmp2 = math.sin(_tmp0 + wrist_1)
    _tmp3 = (3556947/200000000)*_tmp2*g
    _out_1_0 = -_tmp1 + 3556947 / 200000000 * _tmp2 * g - _k1 * math.cos(shoulder_lift)
    _out_2_0 = -_tmp1 + _tmp3
    return [0, _out_1_0, _out_2_0, _tmp3, 0, 0]


def _gravity_rows(_q, _p):
    """gravity over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _tmp0 = elbow + shoulder_lift
    _tmp1 = (63950371/40000000)*g*np.cos(_tmp0)
    _tmp2 = np.sin(_tmp0 + wrist_1)
    _tmp3 = (3556947/200000000)*_tmp2*g
    _out_1_0 = -_tmp1 + (3556947/200000000)*_tmp2*g - 1773169/400000*g*np.cos(shoulder_lift)
    _out_2_0 = -_tmp1 + _tmp3
    return [0, _out_1_0, _out_2_0, _tmp3, 0, 0]


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 6). Operations after CSE: 20.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_gravity_rows, (_q, _p,), (6,))


def _reduced_gravity_constants(_p):
    """The terms of reduced_gravity that read the parameters alone."""
    g, = _p
    _k0 = 63950371 / 40000000 * g
    _k1 = 1773169 / 400000 * g
    return (_k0, _k1,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _c = _REDUCED_GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_GRAVITY_CONSTANTS[0] = (_p[:], _reduced_gravity_constants(_p), None)
    _k0, _k1, = _c[1]
    _tmp0 = elbow + shoulder_lift
    _tmp1 = _k0 * math.cos(_tmp0)
    _tmp2 = math.sin(_tmp0 + wrist_1)
    _tmp3 = (3556947/200000000)*_tmp2*g
    _out_1_0 = -_tmp1 + 3556947 / 200000000 * _tmp2 * g - _k1 * math.cos(shoulder_lift)
    _out_2_0 = -_tmp1 + _tmp3
    return [0, _out_1_0, _out_2_0, _tmp3, 0, 0]


def _reduced_gravity_rows(_q, _p):
    """reduced_gravity over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, _, _, = _q
    g, = _p
    _tmp0 = elbow + shoulder_lift
    _tmp1 = (63950371/40000000)*g*np.cos(_tmp0)
    _tmp2 = np.sin(_tmp0 + wrist_1)
    _tmp3 = (3556947/200000000)*_tmp2*g
    _out_1_0 = -_tmp1 + (3556947/200000000)*_tmp2*g - 1773169/400000*g*np.cos(shoulder_lift)
    _out_2_0 = -_tmp1 + _tmp3
    return [0, _out_1_0, _out_2_0, _tmp3, 0, 0]


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 6). Operations after CSE: 20.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_reduced_gravity_rows, (_q, _p,), (6,))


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
