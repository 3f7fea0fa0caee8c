# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1fc9550fc2bdb2cf445dd3075dd50edcb273bfb89b0f046417ff697ff0fee79e
# content:  sha256:811628ecdbca45d75257c01ea7ad3b6774e9bdcc75903bb09b21c4c998113ee1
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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 398},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 1170},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "input matrix E(q)", "ops": 0},
    "null_space": {"args": ["q", "p"], "shape": [6, 6], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 0},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "reduced mass matrix S^T M S", "ops": 398},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 1170},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 414},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [12], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 729},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [6], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 1550},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 28},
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
    _tmp71 = _tmp11 - _tmp70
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
    _tmp85 = -_tmp27*_tmp74 + _tmp27*_tmp83 - _tmp39*_tmp74 + _tmp39*_tmp83 + _tmp44*_tmp79 - _tmp44*_tmp84 + _tmp73*_tmp82 - 7764815301/4000000000000*_tmp73 - _tmp75*_tmp82 + (7764815301/4000000000000)*_tmp75 - _tmp76*_tmp79 + _tmp76*_tmp84 + _tmp79*_tmp80 + _tmp79*_tmp81 - _tmp80*_tmp84 - _tmp81*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp91 = _tmp17*_tmp73 - _tmp17*_tmp75 + _tmp27*_tmp88 + _tmp27*_tmp89 + _tmp39*_tmp88 + _tmp39*_tmp89 + _tmp44*_tmp90 + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75 - _tmp76*_tmp90 + _tmp80*_tmp90 + _tmp81*_tmp90
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp2*_tmp25*_tmp26 - _tmp44 - _tmp80 - _tmp81)
    _tmp93 = _tmp17 + _tmp71
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp101 = -_tmp98
    _out_0_0 = (1087156307/800000000)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp54*_tmp69 - _tmp1*_tmp8 - 753491575809/2000000000000*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 - _tmp18*_tmp55*_tmp68 + (753491575809/1000000000000)*_tmp18 + _tmp2*_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307/800000000*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843/200000000000*_tmp33*_tmp7 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp46 + _tmp37*_tmp7 + (859244655081/1000000000000)*_tmp38 - 753491575809/1000000000000*_tmp40 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 + _tmp47*_tmp63 - 859244655081/1000000000000*_tmp47 + _tmp48*_tmp63 - 859244655081/1000000000000*_tmp48 + _tmp49*_tmp63 - 859244655081/1000000000000*_tmp49 + (859244655081/4000000000000)*_tmp5 - _tmp52*_tmp53 - _tmp52*_tmp54 - _tmp52*_tmp55 + _tmp53*_tmp66 + _tmp53*_tmp67 - _tmp53*_tmp69*_tmp7 + _tmp54*_tmp65 + _tmp54*_tmp67 + _tmp55*_tmp65 + _tmp55*_tmp66 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 - _tmp7*_tmp8 + (2756547501011/2000000000000)*_tmp7 + _tmp71 + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_3_3 = -_tmp11 - _tmp17 + _tmp70 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _tmp101, _tmp82, _tmp100, _tmp85, _tmp99, _tmp101, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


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
    _tmp71 = _tmp11 - _tmp70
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
    _tmp85 = -_tmp27*_tmp74 + _tmp27*_tmp83 - _tmp39*_tmp74 + _tmp39*_tmp83 + _tmp44*_tmp79 - _tmp44*_tmp84 + _tmp73*_tmp82 - 7764815301/4000000000000*_tmp73 - _tmp75*_tmp82 + (7764815301/4000000000000)*_tmp75 - _tmp76*_tmp79 + _tmp76*_tmp84 + _tmp79*_tmp80 + _tmp79*_tmp81 - _tmp80*_tmp84 - _tmp81*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp91 = _tmp17*_tmp73 - _tmp17*_tmp75 + _tmp27*_tmp88 + _tmp27*_tmp89 + _tmp39*_tmp88 + _tmp39*_tmp89 + _tmp44*_tmp90 + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75 - _tmp76*_tmp90 + _tmp80*_tmp90 + _tmp81*_tmp90
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp2*_tmp25*_tmp26 - _tmp44 - _tmp80 - _tmp81)
    _tmp93 = _tmp17 + _tmp71
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp101 = -_tmp98
    _out_0_0 = (1087156307/800000000)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp54*_tmp69 - _tmp1*_tmp8 - 753491575809/2000000000000*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 - _tmp18*_tmp55*_tmp68 + (753491575809/1000000000000)*_tmp18 + _tmp2*_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307/800000000*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843/200000000000*_tmp33*_tmp7 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp46 + _tmp37*_tmp7 + (859244655081/1000000000000)*_tmp38 - 753491575809/1000000000000*_tmp40 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 + _tmp47*_tmp63 - 859244655081/1000000000000*_tmp47 + _tmp48*_tmp63 - 859244655081/1000000000000*_tmp48 + _tmp49*_tmp63 - 859244655081/1000000000000*_tmp49 + (859244655081/4000000000000)*_tmp5 - _tmp52*_tmp53 - _tmp52*_tmp54 - _tmp52*_tmp55 + _tmp53*_tmp66 + _tmp53*_tmp67 - _tmp53*_tmp69*_tmp7 + _tmp54*_tmp65 + _tmp54*_tmp67 + _tmp55*_tmp65 + _tmp55*_tmp66 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 - _tmp7*_tmp8 + (2756547501011/2000000000000)*_tmp7 + _tmp71 + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_3_3 = -_tmp11 - _tmp17 + _tmp70 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _tmp101, _tmp82, _tmp100, _tmp85, _tmp99, _tmp101, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6). Operations after CSE: 398.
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
    _tmp0 = math.sin(wrist_2)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.cos(shoulder_lift)
    _tmp3 = math.cos(wrist_1)
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp4
    _tmp6 = math.sin(shoulder_lift)
    _tmp7 = math.cos(elbow)
    _tmp8 = _tmp3*_tmp7
    _tmp9 = _tmp6*_tmp8
    _tmp10 = math.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = math.cos(wrist_3)
    _tmp14 = math.sin(wrist_3)
    _tmp15 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*(wrist_2_dot*wrist_2_dot)
    _tmp17 = _tmp15*_tmp16
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727*_tmp3
    _tmp20 = _tmp10*_tmp6*_tmp7
    _tmp21 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp1*_tmp6
    _tmp24 = (_tmp13*_tmp13)
    _tmp25 = 83427634273*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = math.cos(wrist_2)
    _tmp29 = _tmp15*_tmp28
    _tmp30 = 83427634273*_tmp29
    _tmp31 = -_tmp11*_tmp26 + _tmp12*_tmp30 + _tmp20*_tmp25 + _tmp22*_tmp25 + _tmp23*_tmp26 - _tmp27*_tmp30 + _tmp30*_tmp5 + _tmp30*_tmp9
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp11*_tmp19 + _tmp19*_tmp23 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp35 = 84555000000*_tmp28
    _tmp36 = 83427634273*_tmp15
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp42 = _tmp24*_tmp28
    _tmp43 = 83427634273*_tmp42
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
    _tmp55 = 83427634273*_tmp54
    _tmp56 = _tmp12*_tmp55 - _tmp27*_tmp55 + _tmp5*_tmp55 + _tmp50*_tmp54 - _tmp51*_tmp54 - _tmp52*_tmp54 - _tmp53*_tmp54 + _tmp55*_tmp9
    _tmp57 = _tmp48*(549677365727*_tmp12 - 549677365727*_tmp27 + 549677365727*_tmp5 - _tmp50 + _tmp51 + _tmp52 + _tmp53 + _tmp56 + 549677365727*_tmp9)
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
    _tmp69 = _tmp15*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp42*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp74 = -333710537092*_tmp0*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28 - 333710537092*_tmp0*_tmp1*_tmp13*_tmp14*_tmp2*_tmp3 - 333710537092*_tmp0*_tmp1*_tmp24*_tmp28*_tmp3*_tmp6 - 333710537092*_tmp0*_tmp10*_tmp13*_tmp14*_tmp2*_tmp7 - 333710537092*_tmp0*_tmp10*_tmp24*_tmp28*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp13*_tmp14*_tmp3*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp2*_tmp28*_tmp3*_tmp7 - 38824076505*_tmp1*_tmp10*_tmp6 + _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp75 = -_tmp74
    _tmp76 = _tmp75*wrist_1_dot
    _tmp77 = (1/10000000000000)*shoulder_lift_dot
    _tmp78 = (wrist_1_dot*wrist_1_dot)
    _tmp79 = 1542852382325*_tmp23
    _tmp80 = 1542852382325*_tmp2*_tmp7 - _tmp74 - _tmp79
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
    _tmp92 = 2*_tmp87
    _tmp93 = 2*_tmp89
    _tmp94 = _tmp1*_tmp7
    _tmp95 = _tmp15*_tmp85
    _tmp96 = 2*_tmp95
    _tmp97 = _tmp15*_tmp86
    _tmp98 = 2*_tmp97
    _tmp99 = _tmp2*_tmp6
    _tmp100 = _tmp15*_tmp84
    _tmp101 = 2*_tmp100
    _tmp102 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4*_tmp103
    _tmp105 = 2*_tmp42
    _tmp106 = 4*_tmp102
    _tmp107 = _tmp105*_tmp94
    _tmp108 = _tmp105*_tmp99
    _tmp109 = _tmp102*_tmp15
    _tmp110 = _tmp85*_tmp88
    _tmp111 = 4*_tmp86
    _tmp112 = -4*_tmp1*_tmp10*_tmp24*_tmp28*_tmp3*_tmp7*_tmp85 - 2*_tmp1*_tmp10*_tmp28*_tmp3*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp13*_tmp14*_tmp7 - 4*_tmp1*_tmp2*_tmp24*_tmp28*_tmp6*_tmp7*_tmp86 - 2*_tmp1*_tmp2*_tmp28*_tmp6*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp13*_tmp14*_tmp3 - 4*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp84 - 2*_tmp10*_tmp2*_tmp28*_tmp3*_tmp6 + _tmp101*_tmp102 + _tmp101*_tmp99 + _tmp102*_tmp107 + _tmp102*_tmp108 + _tmp102*_tmp96 + _tmp103*_tmp105 + _tmp104*_tmp109 + _tmp104*_tmp91 + _tmp106*_tmp87*_tmp99 + _tmp106*_tmp89*_tmp94 + _tmp110*_tmp111 - 4*_tmp13*_tmp14*_tmp2*_tmp6*_tmp84*_tmp86 - _tmp13*_tmp14*_tmp2*_tmp6 - 2*_tmp24*_tmp28*_tmp84*_tmp85 - 2*_tmp24*_tmp28*_tmp84*_tmp86 - 2*_tmp24*_tmp28*_tmp85*_tmp86 - _tmp24*_tmp28 + _tmp24*_tmp91 - 4*_tmp28*_tmp84*_tmp85*_tmp86 - _tmp28*_tmp84 - _tmp28*_tmp85 - _tmp28*_tmp86 + _tmp28 + _tmp85*_tmp92 + _tmp86*_tmp92 + _tmp86*_tmp93 + _tmp88 + _tmp90 + _tmp94*_tmp96 + _tmp94*_tmp98 + _tmp98*_tmp99
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2*_tmp91
    _tmp116 = _tmp15*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp15*_tmp94
    _tmp119 = 2*_tmp102
    _tmp120 = _tmp15*_tmp99
    _tmp121 = 2*_tmp116
    _tmp122 = _tmp102*_tmp121
    _tmp123 = 8*_tmp86
    _tmp124 = _tmp84*_tmp85
    _tmp125 = -4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp54*_tmp7*_tmp85 - 4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp7*_tmp85 - 8*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp54*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp85 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp86 - 4*_tmp1*_tmp28*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp28*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp54*_tmp6*_tmp84 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp6*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp85 - 4*_tmp10*_tmp28*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp28*_tmp3 + _tmp100*_tmp111*_tmp85 + _tmp100 + _tmp102*_tmp104*_tmp28 + _tmp102*_tmp105 + 8*_tmp102*_tmp110 + _tmp102*_tmp92 + _tmp102*_tmp93 + _tmp103*_tmp121 + 2*_tmp103*_tmp15 + _tmp107 + _tmp108 + _tmp115*_tmp94 + _tmp115*_tmp99 + _tmp116*_tmp84 + _tmp116*_tmp85 + 4*_tmp117*_tmp124 + _tmp117 + _tmp118*_tmp119 + _tmp119*_tmp120 + _tmp122*_tmp94 + _tmp122*_tmp99 + _tmp123*_tmp88*_tmp99 + _tmp123*_tmp90*_tmp94 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp54*_tmp85*_tmp86 - _tmp13*_tmp14*_tmp54 - 2*_tmp13*_tmp14*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp85*_tmp86 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp84 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp86 - 4*_tmp2*_tmp28*_tmp6*_tmp84*_tmp86 - _tmp2*_tmp28*_tmp6 + _tmp92*_tmp99 + _tmp93*_tmp94 + _tmp95 + _tmp97
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075*_tmp3
    _tmp128 = 279042492150*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075*_tmp10
    _tmp131 = _tmp84*_tmp99
    _tmp132 = _tmp85*_tmp94
    _tmp133 = 279042492150*_tmp10
    _tmp134 = 151170247500*_tmp8
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp23*_tmp4
    _tmp139 = 333710537092*_tmp24
    _tmp140 = _tmp139*_tmp94
    _tmp141 = _tmp139*_tmp99
    _tmp142 = _tmp102*_tmp139
    _tmp143 = 333710537092*_tmp54
    _tmp144 = 8592446550810*_tmp102
    _tmp145 = 8592446550810*_tmp86
    _tmp146 = _tmp102*_tmp124
    _tmp147 = 17184893101620*_tmp86
    _tmp148 = 667421074184*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp102*_tmp148
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184*_tmp15
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp94
    _tmp157 = _tmp155*_tmp99
    _tmp158 = 667421074184*_tmp24
    _tmp159 = _tmp102*_tmp158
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
    _tmp170 = _tmp102*_tmp103
    _tmp171 = 1334842148368*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp173 = 2669684296736*_tmp102*_tmp118*_tmp89 + _tmp102*_tmp120*_tmp169 + _tmp102*_tmp143 - 4296223275405*_tmp102 + 2669684296736*_tmp103*_tmp15*_tmp91 - 1334842148368*_tmp103*_tmp29 - _tmp127 - _tmp131*_tmp147 + _tmp131*_tmp158 + _tmp131*_tmp168 - _tmp132*_tmp147 + _tmp132*_tmp158 + _tmp132*_tmp168 - _tmp140*_tmp54 - _tmp140 - _tmp141*_tmp54 - _tmp141 - _tmp142*_tmp54 - _tmp142 + _tmp143*_tmp94 + _tmp143*_tmp99 + _tmp144*_tmp84 + _tmp144*_tmp85 + _tmp145*_tmp94 + _tmp145*_tmp99 + _tmp146*_tmp166 - 17184893101620*_tmp146 + _tmp149*_tmp24 - _tmp149 + _tmp151*_tmp24 - _tmp151 - _tmp152*_tmp87 - _tmp152*_tmp89 - _tmp152*_tmp91 + _tmp153*_tmp24 - _tmp153 + _tmp154*_tmp24 - _tmp154 + _tmp156*_tmp24 - _tmp156 + _tmp157*_tmp24 - _tmp157 + _tmp159*_tmp84 + _tmp159*_tmp85 + _tmp160*_tmp94 + _tmp160*_tmp99 - _tmp162*_tmp54 - _tmp162 - _tmp164*_tmp54 - _tmp164 - _tmp165*_tmp54 - _tmp165 - _tmp166*_tmp170 + _tmp167*_tmp95 + _tmp167*_tmp97 - _tmp169*_tmp86*_tmp95 + 17184893101620*_tmp170 - _tmp171*_tmp28*_tmp94 - _tmp171*_tmp28*_tmp99 + _tmp172*_tmp54 + _tmp172 + 333710537092*_tmp29 + 1334842148368*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp84 + _tmp127*_tmp85 - _tmp129*_tmp85 - _tmp130*_tmp94 - _tmp130*_tmp99 + _tmp131*_tmp133 + 8592446550810*_tmp131 + _tmp132*_tmp133 + 8592446550810*_tmp132 + _tmp174 - 4296223275405*_tmp94 - 4296223275405*_tmp99
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300*_tmp3
    _tmp180 = 558084984300*_tmp10
    _tmp181 = _tmp103*_tmp179 - _tmp124*_tmp179 + _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp180 - 15069831516180*_tmp131 + _tmp132*_tmp180 - 15069831516180*_tmp132 - _tmp133*_tmp94 - _tmp133*_tmp99 + 7534915758090*_tmp94
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp99
    _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 151170247500*_tmp21 - 302340495000*_tmp8*_tmp85 - 27565475010110*_tmp99
    _tmp184 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = -3556947*_tmp1*_tmp10 + 319751855*_tmp1 + 3556947*_tmp8
    _tmp187 = -_tmp186
    _tmp188 = -1700*_tmp1*_tmp10 + 1569*_tmp3 + 1700*_tmp8
    _tmp189 = -_tmp188
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = (3556947/400000000000)*_tmp189
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp194 = -633105000000*_tmp12 + _tmp20*_tmp30 + _tmp22*_tmp30 + 633105000000*_tmp27 - _tmp30*_tmp71 + _tmp30*_tmp83 - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000*_tmp3
    _tmp197 = _tmp11*_tmp196 - _tmp196*_tmp23 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1
    _tmp202 = _tmp15*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp205 = _tmp0*_tmp197*_tmp198 + _tmp0*_tmp49*(_tmp25 - 84555000000) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*elbow_dot + _tmp203*shoulder_lift_dot + _tmp203*wrist_1_dot + _tmp204*shoulder_lift_dot + _tmp204*wrist_1_dot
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
    _tmp216 = _tmp12*_tmp215 - _tmp215*_tmp27 + _tmp215*_tmp5 + _tmp215*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp15*_tmp201
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp12 - _tmp5 - _tmp9) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp182*_tmp58*shoulder_pan_dot + _tmp183*_tmp77*shoulder_pan_dot + _tmp34*shoulder_lift_dot + _tmp34*wrist_1_dot + _tmp49*(84555000000*_tmp1*_tmp10*_tmp28*_tmp6 - _tmp12*_tmp35 - _tmp35*_tmp5 - _tmp35*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47) + _tmp57*elbow_dot + _tmp57*shoulder_lift_dot + _tmp57*wrist_1_dot + _tmp58*_tmp76 + _tmp58*_tmp80*shoulder_lift_dot + (1/20000000000000)*_tmp75*_tmp78 + _tmp76*_tmp77 + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*_tmp64 + 1542852382325*_tmp11 + _tmp12*_tmp69 + 8169984177500*_tmp2 + _tmp20*_tmp72 + _tmp22*_tmp72 + 38824076505*_tmp27 + _tmp5*_tmp69 - _tmp59 - _tmp60 - _tmp61 - _tmp65 - _tmp66 - _tmp67 + _tmp69*_tmp9 - _tmp70 + _tmp72*_tmp83 - _tmp73 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 + (17/4000000000)*_tmp187*_tmp190 + (17/8000000000)*_tmp187*_tmp81 + (3556947/800000000000)*_tmp189*_tmp78 + _tmp191*_tmp192 + _tmp192*_tmp193 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 - _tmp191*_tmp207 - _tmp193*_tmp207 + _tmp205 - _tmp206*_tmp78
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp190*_tmp212 + _tmp191*_tmp212 + _tmp193*_tmp212 + _tmp198*_tmp216 + _tmp210*shoulder_lift_dot + _tmp210*wrist_1_dot + _tmp211*_tmp213 + _tmp214*_tmp78 + _tmp214*_tmp82 + _tmp218*elbow_dot + _tmp218*shoulder_lift_dot
    _out_5_0 = _tmp0*_tmp176*_tmp225 + _tmp114*_tmp225*shoulder_lift_dot + _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 + _tmp18*_tmp225*shoulder_pan_dot + _tmp190*_tmp223 + _tmp191*_tmp223 + _tmp193*_tmp223 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*shoulder_lift_dot - _tmp221*wrist_1_dot + _tmp224*_tmp78 + _tmp224*_tmp82
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    _tmp0 = np.sin(wrist_2)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.cos(shoulder_lift)
    _tmp3 = np.cos(wrist_1)
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp4
    _tmp6 = np.sin(shoulder_lift)
    _tmp7 = np.cos(elbow)
    _tmp8 = _tmp3*_tmp7
    _tmp9 = _tmp6*_tmp8
    _tmp10 = np.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = np.cos(wrist_3)
    _tmp14 = np.sin(wrist_3)
    _tmp15 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*wrist_2_dot**2
    _tmp17 = _tmp15*_tmp16
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727*_tmp3
    _tmp20 = _tmp10*_tmp6*_tmp7
    _tmp21 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp1*_tmp6
    _tmp24 = _tmp13**2
    _tmp25 = 83427634273*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = np.cos(wrist_2)
    _tmp29 = _tmp15*_tmp28
    _tmp30 = 83427634273*_tmp29
    _tmp31 = -_tmp11*_tmp26 + _tmp12*_tmp30 + _tmp20*_tmp25 + _tmp22*_tmp25 + _tmp23*_tmp26 - _tmp27*_tmp30 + _tmp30*_tmp5 + _tmp30*_tmp9
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp11*_tmp19 + _tmp19*_tmp23 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp35 = 84555000000*_tmp28
    _tmp36 = 83427634273*_tmp15
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp42 = _tmp24*_tmp28
    _tmp43 = 83427634273*_tmp42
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
    _tmp56 = _tmp12*_tmp55 - _tmp27*_tmp55 + _tmp5*_tmp55 + _tmp50*_tmp54 - _tmp51*_tmp54 - _tmp52*_tmp54 - _tmp53*_tmp54 + _tmp55*_tmp9
    _tmp57 = _tmp48*(549677365727*_tmp12 - 549677365727*_tmp27 + 549677365727*_tmp5 - _tmp50 + _tmp51 + _tmp52 + _tmp53 + _tmp56 + 549677365727*_tmp9)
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
    _tmp69 = _tmp15*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp42*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp74 = -333710537092*_tmp0*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28 - 333710537092*_tmp0*_tmp1*_tmp13*_tmp14*_tmp2*_tmp3 - 333710537092*_tmp0*_tmp1*_tmp24*_tmp28*_tmp3*_tmp6 - 333710537092*_tmp0*_tmp10*_tmp13*_tmp14*_tmp2*_tmp7 - 333710537092*_tmp0*_tmp10*_tmp24*_tmp28*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp13*_tmp14*_tmp3*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp2*_tmp28*_tmp3*_tmp7 - 38824076505*_tmp1*_tmp10*_tmp6 + _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp75 = -_tmp74
    _tmp76 = _tmp75*wrist_1_dot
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
    _tmp94 = _tmp1*_tmp7
    _tmp95 = _tmp15*_tmp85
    _tmp96 = 2*_tmp95
    _tmp97 = _tmp15*_tmp86
    _tmp98 = 2*_tmp97
    _tmp99 = _tmp2*_tmp6
    _tmp100 = _tmp15*_tmp84
    _tmp101 = 2*_tmp100
    _tmp102 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4*_tmp103
    _tmp105 = 2*_tmp42
    _tmp106 = 4*_tmp102
    _tmp107 = _tmp105*_tmp94
    _tmp108 = _tmp105*_tmp99
    _tmp109 = _tmp102*_tmp15
    _tmp110 = _tmp85*_tmp88
    _tmp111 = 4*_tmp86
    _tmp112 = -4*_tmp1*_tmp10*_tmp24*_tmp28*_tmp3*_tmp7*_tmp85 - 2*_tmp1*_tmp10*_tmp28*_tmp3*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp13*_tmp14*_tmp7 - 4*_tmp1*_tmp2*_tmp24*_tmp28*_tmp6*_tmp7*_tmp86 - 2*_tmp1*_tmp2*_tmp28*_tmp6*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp13*_tmp14*_tmp3 - 4*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp84 - 2*_tmp10*_tmp2*_tmp28*_tmp3*_tmp6 + _tmp101*_tmp102 + _tmp101*_tmp99 + _tmp102*_tmp107 + _tmp102*_tmp108 + _tmp102*_tmp96 + _tmp103*_tmp105 + _tmp104*_tmp109 + _tmp104*_tmp91 + _tmp106*_tmp87*_tmp99 + _tmp106*_tmp89*_tmp94 + _tmp110*_tmp111 - 4*_tmp13*_tmp14*_tmp2*_tmp6*_tmp84*_tmp86 - _tmp13*_tmp14*_tmp2*_tmp6 - 2*_tmp24*_tmp28*_tmp84*_tmp85 - 2*_tmp24*_tmp28*_tmp84*_tmp86 - 2*_tmp24*_tmp28*_tmp85*_tmp86 - _tmp24*_tmp28 + _tmp24*_tmp91 - 4*_tmp28*_tmp84*_tmp85*_tmp86 - _tmp28*_tmp84 - _tmp28*_tmp85 - _tmp28*_tmp86 + _tmp28 + _tmp85*_tmp92 + _tmp86*_tmp92 + _tmp86*_tmp93 + _tmp88 + _tmp90 + _tmp94*_tmp96 + _tmp94*_tmp98 + _tmp98*_tmp99
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2*_tmp91
    _tmp116 = _tmp15*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp15*_tmp94
    _tmp119 = 2*_tmp102
    _tmp120 = _tmp15*_tmp99
    _tmp121 = 2*_tmp116
    _tmp122 = _tmp102*_tmp121
    _tmp123 = 8*_tmp86
    _tmp124 = _tmp84*_tmp85
    _tmp125 = -4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp54*_tmp7*_tmp85 - 4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp7*_tmp85 - 8*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp54*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp85 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp86 - 4*_tmp1*_tmp28*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp28*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp54*_tmp6*_tmp84 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp6*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp85 - 4*_tmp10*_tmp28*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp28*_tmp3 + _tmp100*_tmp111*_tmp85 + _tmp100 + _tmp102*_tmp104*_tmp28 + _tmp102*_tmp105 + 8*_tmp102*_tmp110 + _tmp102*_tmp92 + _tmp102*_tmp93 + _tmp103*_tmp121 + 2*_tmp103*_tmp15 + _tmp107 + _tmp108 + _tmp115*_tmp94 + _tmp115*_tmp99 + _tmp116*_tmp84 + _tmp116*_tmp85 + 4*_tmp117*_tmp124 + _tmp117 + _tmp118*_tmp119 + _tmp119*_tmp120 + _tmp122*_tmp94 + _tmp122*_tmp99 + _tmp123*_tmp88*_tmp99 + _tmp123*_tmp90*_tmp94 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp54*_tmp85*_tmp86 - _tmp13*_tmp14*_tmp54 - 2*_tmp13*_tmp14*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp85*_tmp86 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp84 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp86 - 4*_tmp2*_tmp28*_tmp6*_tmp84*_tmp86 - _tmp2*_tmp28*_tmp6 + _tmp92*_tmp99 + _tmp93*_tmp94 + _tmp95 + _tmp97
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075*_tmp3
    _tmp128 = 279042492150*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075*_tmp10
    _tmp131 = _tmp84*_tmp99
    _tmp132 = _tmp85*_tmp94
    _tmp133 = 279042492150*_tmp10
    _tmp134 = 151170247500*_tmp8
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp23*_tmp4
    _tmp139 = 333710537092*_tmp24
    _tmp140 = _tmp139*_tmp94
    _tmp141 = _tmp139*_tmp99
    _tmp142 = _tmp102*_tmp139
    _tmp143 = 333710537092*_tmp54
    _tmp144 = 8592446550810*_tmp102
    _tmp145 = 8592446550810*_tmp86
    _tmp146 = _tmp102*_tmp124
    _tmp147 = 17184893101620*_tmp86
    _tmp148 = 667421074184*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp102*_tmp148
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184*_tmp15
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp94
    _tmp157 = _tmp155*_tmp99
    _tmp158 = 667421074184*_tmp24
    _tmp159 = _tmp102*_tmp158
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
    _tmp170 = _tmp102*_tmp103
    _tmp171 = 1334842148368*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp173 = 2669684296736*_tmp102*_tmp118*_tmp89 + _tmp102*_tmp120*_tmp169 + _tmp102*_tmp143 - 4296223275405*_tmp102 + 2669684296736*_tmp103*_tmp15*_tmp91 - 1334842148368*_tmp103*_tmp29 - _tmp127 - _tmp131*_tmp147 + _tmp131*_tmp158 + _tmp131*_tmp168 - _tmp132*_tmp147 + _tmp132*_tmp158 + _tmp132*_tmp168 - _tmp140*_tmp54 - _tmp140 - _tmp141*_tmp54 - _tmp141 - _tmp142*_tmp54 - _tmp142 + _tmp143*_tmp94 + _tmp143*_tmp99 + _tmp144*_tmp84 + _tmp144*_tmp85 + _tmp145*_tmp94 + _tmp145*_tmp99 + _tmp146*_tmp166 - 17184893101620*_tmp146 + _tmp149*_tmp24 - _tmp149 + _tmp151*_tmp24 - _tmp151 - _tmp152*_tmp87 - _tmp152*_tmp89 - _tmp152*_tmp91 + _tmp153*_tmp24 - _tmp153 + _tmp154*_tmp24 - _tmp154 + _tmp156*_tmp24 - _tmp156 + _tmp157*_tmp24 - _tmp157 + _tmp159*_tmp84 + _tmp159*_tmp85 + _tmp160*_tmp94 + _tmp160*_tmp99 - _tmp162*_tmp54 - _tmp162 - _tmp164*_tmp54 - _tmp164 - _tmp165*_tmp54 - _tmp165 - _tmp166*_tmp170 + _tmp167*_tmp95 + _tmp167*_tmp97 - _tmp169*_tmp86*_tmp95 + 17184893101620*_tmp170 - _tmp171*_tmp28*_tmp94 - _tmp171*_tmp28*_tmp99 + _tmp172*_tmp54 + _tmp172 + 333710537092*_tmp29 + 1334842148368*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp84 + _tmp127*_tmp85 - _tmp129*_tmp85 - _tmp130*_tmp94 - _tmp130*_tmp99 + _tmp131*_tmp133 + 8592446550810*_tmp131 + _tmp132*_tmp133 + 8592446550810*_tmp132 + _tmp174 - 4296223275405*_tmp94 - 4296223275405*_tmp99
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300*_tmp3
    _tmp180 = 558084984300*_tmp10
    _tmp181 = _tmp103*_tmp179 - _tmp124*_tmp179 + _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp180 - 15069831516180*_tmp131 + _tmp132*_tmp180 - 15069831516180*_tmp132 - _tmp133*_tmp94 - _tmp133*_tmp99 + 7534915758090*_tmp94
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp99
    _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 151170247500*_tmp21 - 302340495000*_tmp8*_tmp85 - 27565475010110*_tmp99
    _tmp184 = shoulder_pan_dot**2
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = -3556947*_tmp1*_tmp10 + 319751855*_tmp1 + 3556947*_tmp8
    _tmp187 = -_tmp186
    _tmp188 = -1700*_tmp1*_tmp10 + 1569*_tmp3 + 1700*_tmp8
    _tmp189 = -_tmp188
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = (3556947/400000000000)*_tmp189
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp194 = -633105000000*_tmp12 + _tmp20*_tmp30 + _tmp22*_tmp30 + 633105000000*_tmp27 - _tmp30*_tmp71 + _tmp30*_tmp83 - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000*_tmp3
    _tmp197 = _tmp11*_tmp196 - _tmp196*_tmp23 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1
    _tmp202 = _tmp15*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp205 = _tmp0*_tmp197*_tmp198 + _tmp0*_tmp49*(_tmp25 - 84555000000) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*elbow_dot + _tmp203*shoulder_lift_dot + _tmp203*wrist_1_dot + _tmp204*shoulder_lift_dot + _tmp204*wrist_1_dot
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
    _tmp216 = _tmp12*_tmp215 - _tmp215*_tmp27 + _tmp215*_tmp5 + _tmp215*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp15*_tmp201
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp12 - _tmp5 - _tmp9) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp182*_tmp58*shoulder_pan_dot + _tmp183*_tmp77*shoulder_pan_dot + _tmp34*shoulder_lift_dot + _tmp34*wrist_1_dot + _tmp49*(84555000000*_tmp1*_tmp10*_tmp28*_tmp6 - _tmp12*_tmp35 - _tmp35*_tmp5 - _tmp35*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47) + _tmp57*elbow_dot + _tmp57*shoulder_lift_dot + _tmp57*wrist_1_dot + _tmp58*_tmp76 + _tmp58*_tmp80*shoulder_lift_dot + (1/20000000000000)*_tmp75*_tmp78 + _tmp76*_tmp77 + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*_tmp64 + 1542852382325*_tmp11 + _tmp12*_tmp69 + 8169984177500*_tmp2 + _tmp20*_tmp72 + _tmp22*_tmp72 + 38824076505*_tmp27 + _tmp5*_tmp69 - _tmp59 - _tmp60 - _tmp61 - _tmp65 - _tmp66 - _tmp67 + _tmp69*_tmp9 - _tmp70 + _tmp72*_tmp83 - _tmp73 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 + (17/4000000000)*_tmp187*_tmp190 + (17/8000000000)*_tmp187*_tmp81 + (3556947/800000000000)*_tmp189*_tmp78 + _tmp191*_tmp192 + _tmp192*_tmp193 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 - _tmp191*_tmp207 - _tmp193*_tmp207 + _tmp205 - _tmp206*_tmp78
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp190*_tmp212 + _tmp191*_tmp212 + _tmp193*_tmp212 + _tmp198*_tmp216 + _tmp210*shoulder_lift_dot + _tmp210*wrist_1_dot + _tmp211*_tmp213 + _tmp214*_tmp78 + _tmp214*_tmp82 + _tmp218*elbow_dot + _tmp218*shoulder_lift_dot
    _out_5_0 = _tmp0*_tmp176*_tmp225 + _tmp114*_tmp225*shoulder_lift_dot + _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 + _tmp18*_tmp225*shoulder_pan_dot + _tmp190*_tmp223 + _tmp191*_tmp223 + _tmp193*_tmp223 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*shoulder_lift_dot - _tmp221*wrist_1_dot + _tmp224*_tmp78 + _tmp224*_tmp82
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6). Operations after CSE: 1170.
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
    _tmp71 = _tmp11 - _tmp70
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
    _tmp85 = -_tmp27*_tmp74 + _tmp27*_tmp83 - _tmp39*_tmp74 + _tmp39*_tmp83 + _tmp44*_tmp79 - _tmp44*_tmp84 + _tmp73*_tmp82 - 7764815301/4000000000000*_tmp73 - _tmp75*_tmp82 + (7764815301/4000000000000)*_tmp75 - _tmp76*_tmp79 + _tmp76*_tmp84 + _tmp79*_tmp80 + _tmp79*_tmp81 - _tmp80*_tmp84 - _tmp81*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp91 = _tmp17*_tmp73 - _tmp17*_tmp75 + _tmp27*_tmp88 + _tmp27*_tmp89 + _tmp39*_tmp88 + _tmp39*_tmp89 + _tmp44*_tmp90 + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75 - _tmp76*_tmp90 + _tmp80*_tmp90 + _tmp81*_tmp90
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp2*_tmp25*_tmp26 - _tmp44 - _tmp80 - _tmp81)
    _tmp93 = _tmp17 + _tmp71
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp101 = -_tmp98
    _out_0_0 = (1087156307/800000000)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp54*_tmp69 - _tmp1*_tmp8 - 753491575809/2000000000000*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 - _tmp18*_tmp55*_tmp68 + (753491575809/1000000000000)*_tmp18 + _tmp2*_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307/800000000*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843/200000000000*_tmp33*_tmp7 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp46 + _tmp37*_tmp7 + (859244655081/1000000000000)*_tmp38 - 753491575809/1000000000000*_tmp40 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 + _tmp47*_tmp63 - 859244655081/1000000000000*_tmp47 + _tmp48*_tmp63 - 859244655081/1000000000000*_tmp48 + _tmp49*_tmp63 - 859244655081/1000000000000*_tmp49 + (859244655081/4000000000000)*_tmp5 - _tmp52*_tmp53 - _tmp52*_tmp54 - _tmp52*_tmp55 + _tmp53*_tmp66 + _tmp53*_tmp67 - _tmp53*_tmp69*_tmp7 + _tmp54*_tmp65 + _tmp54*_tmp67 + _tmp55*_tmp65 + _tmp55*_tmp66 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 - _tmp7*_tmp8 + (2756547501011/2000000000000)*_tmp7 + _tmp71 + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_3_3 = -_tmp11 - _tmp17 + _tmp70 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _tmp101, _tmp82, _tmp100, _tmp85, _tmp99, _tmp101, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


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
    _tmp71 = _tmp11 - _tmp70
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
    _tmp85 = -_tmp27*_tmp74 + _tmp27*_tmp83 - _tmp39*_tmp74 + _tmp39*_tmp83 + _tmp44*_tmp79 - _tmp44*_tmp84 + _tmp73*_tmp82 - 7764815301/4000000000000*_tmp73 - _tmp75*_tmp82 + (7764815301/4000000000000)*_tmp75 - _tmp76*_tmp79 + _tmp76*_tmp84 + _tmp79*_tmp80 + _tmp79*_tmp81 - _tmp80*_tmp84 - _tmp81*_tmp84
    _tmp86 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp85
    _tmp87 = (3267993671/8000000000)*_tmp25 + _tmp86
    _tmp88 = (1182782365727/5000000000000)*_tmp2
    _tmp89 = _tmp17*_tmp2
    _tmp90 = (83427634273/5000000000000)*_tmp51
    _tmp91 = _tmp17*_tmp73 - _tmp17*_tmp75 + _tmp27*_tmp88 + _tmp27*_tmp89 + _tmp39*_tmp88 + _tmp39*_tmp89 + _tmp44*_tmp90 + (1182782365727/5000000000000)*_tmp73 - 1182782365727/5000000000000*_tmp75 - _tmp76*_tmp90 + _tmp80*_tmp90 + _tmp81*_tmp90
    _tmp92 = (85682365727/5000000000000)*_tmp77*(_tmp2*_tmp25*_tmp26 - _tmp44 - _tmp80 - _tmp81)
    _tmp93 = _tmp17 + _tmp71
    _tmp94 = _tmp3 + _tmp93
    _tmp95 = _tmp94 - 1707005575809/2000000000000
    _tmp96 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp97 = (1087156307/1600000000)*_tmp0 - _tmp95 - _tmp96
    _tmp98 = (5580849843/800000000000)*_tmp2 + _tmp93 - 1031403344919/4000000000000
    _tmp99 = -_tmp96 - _tmp98
    _tmp100 = (85682365727/5000000000000)*_tmp9
    _tmp101 = -_tmp98
    _out_0_0 = (1087156307/800000000)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp54*_tmp69 - _tmp1*_tmp8 - 753491575809/2000000000000*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 - _tmp18*_tmp55*_tmp68 + (753491575809/1000000000000)*_tmp18 + _tmp2*_tmp27*_tmp44*_tmp68 + (60468099/4000000000)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307/800000000*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843/200000000000*_tmp33*_tmp7 + (5580849843/400000000000)*_tmp33 + (5580849843/400000000000)*_tmp35 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp46 + _tmp37*_tmp7 + (859244655081/1000000000000)*_tmp38 - 753491575809/1000000000000*_tmp40 - _tmp42 - 5580849843/200000000000*_tmp43 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 + (859244655081/2000000000000)*_tmp46 + _tmp47*_tmp63 - 859244655081/1000000000000*_tmp47 + _tmp48*_tmp63 - 859244655081/1000000000000*_tmp48 + _tmp49*_tmp63 - 859244655081/1000000000000*_tmp49 + (859244655081/4000000000000)*_tmp5 - _tmp52*_tmp53 - _tmp52*_tmp54 - _tmp52*_tmp55 + _tmp53*_tmp66 + _tmp53*_tmp67 - _tmp53*_tmp69*_tmp7 + _tmp54*_tmp65 + _tmp54*_tmp67 + _tmp55*_tmp65 + _tmp55*_tmp66 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 - _tmp7*_tmp8 + (2756547501011/2000000000000)*_tmp7 + _tmp71 + 20623041469853/20000000000000
    _out_1_1 = (1087156307/800000000)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629/2000000000000
    _out_2_2 = -_tmp95
    _out_3_3 = -_tmp11 - _tmp17 + _tmp70 + 1031403344919/4000000000000
    _out_4_4 = _tmp17 + 1182782365727/5000000000000
    _out_5_5 = 85682365727/5000000000000
    return [_out_0_0, _tmp87, _tmp86, _tmp85, _tmp91, _tmp92, _tmp87, _out_1_1, _tmp97, _tmp99, _tmp82, _tmp100, _tmp86, _tmp97, _out_2_2, _tmp101, _tmp82, _tmp100, _tmp85, _tmp99, _tmp101, _out_3_3, _tmp82, _tmp100, _tmp91, _tmp82, _tmp82, _tmp82, _out_4_4, 0, _tmp92, _tmp100, _tmp100, _tmp100, 0, _out_5_5]


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 6, 6). Operations after CSE: 398.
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
    _tmp0 = math.sin(wrist_2)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.cos(shoulder_lift)
    _tmp3 = math.cos(wrist_1)
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp4
    _tmp6 = math.sin(shoulder_lift)
    _tmp7 = math.cos(elbow)
    _tmp8 = _tmp3*_tmp7
    _tmp9 = _tmp6*_tmp8
    _tmp10 = math.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = math.cos(wrist_3)
    _tmp14 = math.sin(wrist_3)
    _tmp15 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*(wrist_2_dot*wrist_2_dot)
    _tmp17 = _tmp15*_tmp16
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727*_tmp3
    _tmp20 = _tmp10*_tmp6*_tmp7
    _tmp21 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp1*_tmp6
    _tmp24 = (_tmp13*_tmp13)
    _tmp25 = 83427634273*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = math.cos(wrist_2)
    _tmp29 = _tmp15*_tmp28
    _tmp30 = 83427634273*_tmp29
    _tmp31 = -_tmp11*_tmp26 + _tmp12*_tmp30 + _tmp20*_tmp25 + _tmp22*_tmp25 + _tmp23*_tmp26 - _tmp27*_tmp30 + _tmp30*_tmp5 + _tmp30*_tmp9
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp11*_tmp19 + _tmp19*_tmp23 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp35 = 84555000000*_tmp28
    _tmp36 = 83427634273*_tmp15
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp42 = _tmp24*_tmp28
    _tmp43 = 83427634273*_tmp42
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
    _tmp55 = 83427634273*_tmp54
    _tmp56 = _tmp12*_tmp55 - _tmp27*_tmp55 + _tmp5*_tmp55 + _tmp50*_tmp54 - _tmp51*_tmp54 - _tmp52*_tmp54 - _tmp53*_tmp54 + _tmp55*_tmp9
    _tmp57 = _tmp48*(549677365727*_tmp12 - 549677365727*_tmp27 + 549677365727*_tmp5 - _tmp50 + _tmp51 + _tmp52 + _tmp53 + _tmp56 + 549677365727*_tmp9)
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
    _tmp69 = _tmp15*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp42*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp74 = -333710537092*_tmp0*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28 - 333710537092*_tmp0*_tmp1*_tmp13*_tmp14*_tmp2*_tmp3 - 333710537092*_tmp0*_tmp1*_tmp24*_tmp28*_tmp3*_tmp6 - 333710537092*_tmp0*_tmp10*_tmp13*_tmp14*_tmp2*_tmp7 - 333710537092*_tmp0*_tmp10*_tmp24*_tmp28*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp13*_tmp14*_tmp3*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp2*_tmp28*_tmp3*_tmp7 - 38824076505*_tmp1*_tmp10*_tmp6 + _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp75 = -_tmp74
    _tmp76 = _tmp75*wrist_1_dot
    _tmp77 = (1/10000000000000)*shoulder_lift_dot
    _tmp78 = (wrist_1_dot*wrist_1_dot)
    _tmp79 = 1542852382325*_tmp23
    _tmp80 = 1542852382325*_tmp2*_tmp7 - _tmp74 - _tmp79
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
    _tmp92 = 2*_tmp87
    _tmp93 = 2*_tmp89
    _tmp94 = _tmp1*_tmp7
    _tmp95 = _tmp15*_tmp85
    _tmp96 = 2*_tmp95
    _tmp97 = _tmp15*_tmp86
    _tmp98 = 2*_tmp97
    _tmp99 = _tmp2*_tmp6
    _tmp100 = _tmp15*_tmp84
    _tmp101 = 2*_tmp100
    _tmp102 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4*_tmp103
    _tmp105 = 2*_tmp42
    _tmp106 = 4*_tmp102
    _tmp107 = _tmp105*_tmp94
    _tmp108 = _tmp105*_tmp99
    _tmp109 = _tmp102*_tmp15
    _tmp110 = _tmp85*_tmp88
    _tmp111 = 4*_tmp86
    _tmp112 = -4*_tmp1*_tmp10*_tmp24*_tmp28*_tmp3*_tmp7*_tmp85 - 2*_tmp1*_tmp10*_tmp28*_tmp3*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp13*_tmp14*_tmp7 - 4*_tmp1*_tmp2*_tmp24*_tmp28*_tmp6*_tmp7*_tmp86 - 2*_tmp1*_tmp2*_tmp28*_tmp6*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp13*_tmp14*_tmp3 - 4*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp84 - 2*_tmp10*_tmp2*_tmp28*_tmp3*_tmp6 + _tmp101*_tmp102 + _tmp101*_tmp99 + _tmp102*_tmp107 + _tmp102*_tmp108 + _tmp102*_tmp96 + _tmp103*_tmp105 + _tmp104*_tmp109 + _tmp104*_tmp91 + _tmp106*_tmp87*_tmp99 + _tmp106*_tmp89*_tmp94 + _tmp110*_tmp111 - 4*_tmp13*_tmp14*_tmp2*_tmp6*_tmp84*_tmp86 - _tmp13*_tmp14*_tmp2*_tmp6 - 2*_tmp24*_tmp28*_tmp84*_tmp85 - 2*_tmp24*_tmp28*_tmp84*_tmp86 - 2*_tmp24*_tmp28*_tmp85*_tmp86 - _tmp24*_tmp28 + _tmp24*_tmp91 - 4*_tmp28*_tmp84*_tmp85*_tmp86 - _tmp28*_tmp84 - _tmp28*_tmp85 - _tmp28*_tmp86 + _tmp28 + _tmp85*_tmp92 + _tmp86*_tmp92 + _tmp86*_tmp93 + _tmp88 + _tmp90 + _tmp94*_tmp96 + _tmp94*_tmp98 + _tmp98*_tmp99
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2*_tmp91
    _tmp116 = _tmp15*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp15*_tmp94
    _tmp119 = 2*_tmp102
    _tmp120 = _tmp15*_tmp99
    _tmp121 = 2*_tmp116
    _tmp122 = _tmp102*_tmp121
    _tmp123 = 8*_tmp86
    _tmp124 = _tmp84*_tmp85
    _tmp125 = -4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp54*_tmp7*_tmp85 - 4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp7*_tmp85 - 8*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp54*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp85 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp86 - 4*_tmp1*_tmp28*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp28*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp54*_tmp6*_tmp84 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp6*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp85 - 4*_tmp10*_tmp28*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp28*_tmp3 + _tmp100*_tmp111*_tmp85 + _tmp100 + _tmp102*_tmp104*_tmp28 + _tmp102*_tmp105 + 8*_tmp102*_tmp110 + _tmp102*_tmp92 + _tmp102*_tmp93 + _tmp103*_tmp121 + 2*_tmp103*_tmp15 + _tmp107 + _tmp108 + _tmp115*_tmp94 + _tmp115*_tmp99 + _tmp116*_tmp84 + _tmp116*_tmp85 + 4*_tmp117*_tmp124 + _tmp117 + _tmp118*_tmp119 + _tmp119*_tmp120 + _tmp122*_tmp94 + _tmp122*_tmp99 + _tmp123*_tmp88*_tmp99 + _tmp123*_tmp90*_tmp94 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp54*_tmp85*_tmp86 - _tmp13*_tmp14*_tmp54 - 2*_tmp13*_tmp14*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp85*_tmp86 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp84 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp86 - 4*_tmp2*_tmp28*_tmp6*_tmp84*_tmp86 - _tmp2*_tmp28*_tmp6 + _tmp92*_tmp99 + _tmp93*_tmp94 + _tmp95 + _tmp97
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075*_tmp3
    _tmp128 = 279042492150*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075*_tmp10
    _tmp131 = _tmp84*_tmp99
    _tmp132 = _tmp85*_tmp94
    _tmp133 = 279042492150*_tmp10
    _tmp134 = 151170247500*_tmp8
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp23*_tmp4
    _tmp139 = 333710537092*_tmp24
    _tmp140 = _tmp139*_tmp94
    _tmp141 = _tmp139*_tmp99
    _tmp142 = _tmp102*_tmp139
    _tmp143 = 333710537092*_tmp54
    _tmp144 = 8592446550810*_tmp102
    _tmp145 = 8592446550810*_tmp86
    _tmp146 = _tmp102*_tmp124
    _tmp147 = 17184893101620*_tmp86
    _tmp148 = 667421074184*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp102*_tmp148
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184*_tmp15
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp94
    _tmp157 = _tmp155*_tmp99
    _tmp158 = 667421074184*_tmp24
    _tmp159 = _tmp102*_tmp158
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
    _tmp170 = _tmp102*_tmp103
    _tmp171 = 1334842148368*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp173 = 2669684296736*_tmp102*_tmp118*_tmp89 + _tmp102*_tmp120*_tmp169 + _tmp102*_tmp143 - 4296223275405*_tmp102 + 2669684296736*_tmp103*_tmp15*_tmp91 - 1334842148368*_tmp103*_tmp29 - _tmp127 - _tmp131*_tmp147 + _tmp131*_tmp158 + _tmp131*_tmp168 - _tmp132*_tmp147 + _tmp132*_tmp158 + _tmp132*_tmp168 - _tmp140*_tmp54 - _tmp140 - _tmp141*_tmp54 - _tmp141 - _tmp142*_tmp54 - _tmp142 + _tmp143*_tmp94 + _tmp143*_tmp99 + _tmp144*_tmp84 + _tmp144*_tmp85 + _tmp145*_tmp94 + _tmp145*_tmp99 + _tmp146*_tmp166 - 17184893101620*_tmp146 + _tmp149*_tmp24 - _tmp149 + _tmp151*_tmp24 - _tmp151 - _tmp152*_tmp87 - _tmp152*_tmp89 - _tmp152*_tmp91 + _tmp153*_tmp24 - _tmp153 + _tmp154*_tmp24 - _tmp154 + _tmp156*_tmp24 - _tmp156 + _tmp157*_tmp24 - _tmp157 + _tmp159*_tmp84 + _tmp159*_tmp85 + _tmp160*_tmp94 + _tmp160*_tmp99 - _tmp162*_tmp54 - _tmp162 - _tmp164*_tmp54 - _tmp164 - _tmp165*_tmp54 - _tmp165 - _tmp166*_tmp170 + _tmp167*_tmp95 + _tmp167*_tmp97 - _tmp169*_tmp86*_tmp95 + 17184893101620*_tmp170 - _tmp171*_tmp28*_tmp94 - _tmp171*_tmp28*_tmp99 + _tmp172*_tmp54 + _tmp172 + 333710537092*_tmp29 + 1334842148368*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp84 + _tmp127*_tmp85 - _tmp129*_tmp85 - _tmp130*_tmp94 - _tmp130*_tmp99 + _tmp131*_tmp133 + 8592446550810*_tmp131 + _tmp132*_tmp133 + 8592446550810*_tmp132 + _tmp174 - 4296223275405*_tmp94 - 4296223275405*_tmp99
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300*_tmp3
    _tmp180 = 558084984300*_tmp10
    _tmp181 = _tmp103*_tmp179 - _tmp124*_tmp179 + _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp180 - 15069831516180*_tmp131 + _tmp132*_tmp180 - 15069831516180*_tmp132 - _tmp133*_tmp94 - _tmp133*_tmp99 + 7534915758090*_tmp94
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp99
    _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 151170247500*_tmp21 - 302340495000*_tmp8*_tmp85 - 27565475010110*_tmp99
    _tmp184 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = -3556947*_tmp1*_tmp10 + 319751855*_tmp1 + 3556947*_tmp8
    _tmp187 = -_tmp186
    _tmp188 = -1700*_tmp1*_tmp10 + 1569*_tmp3 + 1700*_tmp8
    _tmp189 = -_tmp188
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = (3556947/400000000000)*_tmp189
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp194 = -633105000000*_tmp12 + _tmp20*_tmp30 + _tmp22*_tmp30 + 633105000000*_tmp27 - _tmp30*_tmp71 + _tmp30*_tmp83 - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000*_tmp3
    _tmp197 = _tmp11*_tmp196 - _tmp196*_tmp23 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1
    _tmp202 = _tmp15*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp205 = _tmp0*_tmp197*_tmp198 + _tmp0*_tmp49*(_tmp25 - 84555000000) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*elbow_dot + _tmp203*shoulder_lift_dot + _tmp203*wrist_1_dot + _tmp204*shoulder_lift_dot + _tmp204*wrist_1_dot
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
    _tmp216 = _tmp12*_tmp215 - _tmp215*_tmp27 + _tmp215*_tmp5 + _tmp215*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp15*_tmp201
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp12 - _tmp5 - _tmp9) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp182*_tmp58*shoulder_pan_dot + _tmp183*_tmp77*shoulder_pan_dot + _tmp34*shoulder_lift_dot + _tmp34*wrist_1_dot + _tmp49*(84555000000*_tmp1*_tmp10*_tmp28*_tmp6 - _tmp12*_tmp35 - _tmp35*_tmp5 - _tmp35*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47) + _tmp57*elbow_dot + _tmp57*shoulder_lift_dot + _tmp57*wrist_1_dot + _tmp58*_tmp76 + _tmp58*_tmp80*shoulder_lift_dot + (1/20000000000000)*_tmp75*_tmp78 + _tmp76*_tmp77 + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*_tmp64 + 1542852382325*_tmp11 + _tmp12*_tmp69 + 8169984177500*_tmp2 + _tmp20*_tmp72 + _tmp22*_tmp72 + 38824076505*_tmp27 + _tmp5*_tmp69 - _tmp59 - _tmp60 - _tmp61 - _tmp65 - _tmp66 - _tmp67 + _tmp69*_tmp9 - _tmp70 + _tmp72*_tmp83 - _tmp73 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 + (17/4000000000)*_tmp187*_tmp190 + (17/8000000000)*_tmp187*_tmp81 + (3556947/800000000000)*_tmp189*_tmp78 + _tmp191*_tmp192 + _tmp192*_tmp193 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 - _tmp191*_tmp207 - _tmp193*_tmp207 + _tmp205 - _tmp206*_tmp78
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp190*_tmp212 + _tmp191*_tmp212 + _tmp193*_tmp212 + _tmp198*_tmp216 + _tmp210*shoulder_lift_dot + _tmp210*wrist_1_dot + _tmp211*_tmp213 + _tmp214*_tmp78 + _tmp214*_tmp82 + _tmp218*elbow_dot + _tmp218*shoulder_lift_dot
    _out_5_0 = _tmp0*_tmp176*_tmp225 + _tmp114*_tmp225*shoulder_lift_dot + _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 + _tmp18*_tmp225*shoulder_pan_dot + _tmp190*_tmp223 + _tmp191*_tmp223 + _tmp193*_tmp223 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*shoulder_lift_dot - _tmp221*wrist_1_dot + _tmp224*_tmp78 + _tmp224*_tmp82
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    _tmp0 = np.sin(wrist_2)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.cos(shoulder_lift)
    _tmp3 = np.cos(wrist_1)
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp1*_tmp4
    _tmp6 = np.sin(shoulder_lift)
    _tmp7 = np.cos(elbow)
    _tmp8 = _tmp3*_tmp7
    _tmp9 = _tmp6*_tmp8
    _tmp10 = np.sin(wrist_1)
    _tmp11 = _tmp2*_tmp7
    _tmp12 = _tmp10*_tmp11
    _tmp13 = np.cos(wrist_3)
    _tmp14 = np.sin(wrist_3)
    _tmp15 = _tmp13*_tmp14
    _tmp16 = (83427634273/5000000000000)*wrist_2_dot**2
    _tmp17 = _tmp15*_tmp16
    _tmp18 = _tmp0*elbow_dot
    _tmp19 = 1127365727*_tmp3
    _tmp20 = _tmp10*_tmp6*_tmp7
    _tmp21 = _tmp1*_tmp10
    _tmp22 = _tmp2*_tmp21
    _tmp23 = _tmp1*_tmp6
    _tmp24 = _tmp13**2
    _tmp25 = 83427634273*_tmp24
    _tmp26 = _tmp25*_tmp3
    _tmp27 = _tmp10*_tmp23
    _tmp28 = np.cos(wrist_2)
    _tmp29 = _tmp15*_tmp28
    _tmp30 = 83427634273*_tmp29
    _tmp31 = -_tmp11*_tmp26 + _tmp12*_tmp30 + _tmp20*_tmp25 + _tmp22*_tmp25 + _tmp23*_tmp26 - _tmp27*_tmp30 + _tmp30*_tmp5 + _tmp30*_tmp9
    _tmp32 = (1/2500000000000)*wrist_3_dot
    _tmp33 = _tmp32*(-_tmp11*_tmp19 + _tmp19*_tmp23 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31)
    _tmp34 = _tmp0*_tmp33
    _tmp35 = 84555000000*_tmp28
    _tmp36 = 83427634273*_tmp15
    _tmp37 = _tmp3*_tmp36
    _tmp38 = _tmp23*_tmp37
    _tmp39 = _tmp22*_tmp36
    _tmp40 = _tmp20*_tmp36
    _tmp41 = _tmp11*_tmp37
    _tmp42 = _tmp24*_tmp28
    _tmp43 = 83427634273*_tmp42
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
    _tmp56 = _tmp12*_tmp55 - _tmp27*_tmp55 + _tmp5*_tmp55 + _tmp50*_tmp54 - _tmp51*_tmp54 - _tmp52*_tmp54 - _tmp53*_tmp54 + _tmp55*_tmp9
    _tmp57 = _tmp48*(549677365727*_tmp12 - 549677365727*_tmp27 + 549677365727*_tmp5 - _tmp50 + _tmp51 + _tmp52 + _tmp53 + _tmp56 + 549677365727*_tmp9)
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
    _tmp69 = _tmp15*_tmp68
    _tmp70 = _tmp27*_tmp69
    _tmp71 = _tmp11*_tmp3
    _tmp72 = _tmp42*_tmp68
    _tmp73 = _tmp71*_tmp72
    _tmp74 = -333710537092*_tmp0*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28 - 333710537092*_tmp0*_tmp1*_tmp13*_tmp14*_tmp2*_tmp3 - 333710537092*_tmp0*_tmp1*_tmp24*_tmp28*_tmp3*_tmp6 - 333710537092*_tmp0*_tmp10*_tmp13*_tmp14*_tmp2*_tmp7 - 333710537092*_tmp0*_tmp10*_tmp24*_tmp28*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp13*_tmp14*_tmp3*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp2*_tmp28*_tmp3*_tmp7 - 38824076505*_tmp1*_tmp10*_tmp6 + _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73
    _tmp75 = -_tmp74
    _tmp76 = _tmp75*wrist_1_dot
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
    _tmp94 = _tmp1*_tmp7
    _tmp95 = _tmp15*_tmp85
    _tmp96 = 2*_tmp95
    _tmp97 = _tmp15*_tmp86
    _tmp98 = 2*_tmp97
    _tmp99 = _tmp2*_tmp6
    _tmp100 = _tmp15*_tmp84
    _tmp101 = 2*_tmp100
    _tmp102 = _tmp10*_tmp3
    _tmp103 = _tmp11*_tmp23
    _tmp104 = 4*_tmp103
    _tmp105 = 2*_tmp42
    _tmp106 = 4*_tmp102
    _tmp107 = _tmp105*_tmp94
    _tmp108 = _tmp105*_tmp99
    _tmp109 = _tmp102*_tmp15
    _tmp110 = _tmp85*_tmp88
    _tmp111 = 4*_tmp86
    _tmp112 = -4*_tmp1*_tmp10*_tmp24*_tmp28*_tmp3*_tmp7*_tmp85 - 2*_tmp1*_tmp10*_tmp28*_tmp3*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp13*_tmp14*_tmp7 - 4*_tmp1*_tmp2*_tmp24*_tmp28*_tmp6*_tmp7*_tmp86 - 2*_tmp1*_tmp2*_tmp28*_tmp6*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp13*_tmp14*_tmp3 - 4*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp84 - 2*_tmp10*_tmp2*_tmp28*_tmp3*_tmp6 + _tmp101*_tmp102 + _tmp101*_tmp99 + _tmp102*_tmp107 + _tmp102*_tmp108 + _tmp102*_tmp96 + _tmp103*_tmp105 + _tmp104*_tmp109 + _tmp104*_tmp91 + _tmp106*_tmp87*_tmp99 + _tmp106*_tmp89*_tmp94 + _tmp110*_tmp111 - 4*_tmp13*_tmp14*_tmp2*_tmp6*_tmp84*_tmp86 - _tmp13*_tmp14*_tmp2*_tmp6 - 2*_tmp24*_tmp28*_tmp84*_tmp85 - 2*_tmp24*_tmp28*_tmp84*_tmp86 - 2*_tmp24*_tmp28*_tmp85*_tmp86 - _tmp24*_tmp28 + _tmp24*_tmp91 - 4*_tmp28*_tmp84*_tmp85*_tmp86 - _tmp28*_tmp84 - _tmp28*_tmp85 - _tmp28*_tmp86 + _tmp28 + _tmp85*_tmp92 + _tmp86*_tmp92 + _tmp86*_tmp93 + _tmp88 + _tmp90 + _tmp94*_tmp96 + _tmp94*_tmp98 + _tmp98*_tmp99
    _tmp113 = (83427634273/2500000000000)*wrist_2_dot
    _tmp114 = _tmp0*shoulder_pan_dot
    _tmp115 = 2*_tmp91
    _tmp116 = _tmp15*_tmp54
    _tmp117 = _tmp116*_tmp86
    _tmp118 = _tmp15*_tmp94
    _tmp119 = 2*_tmp102
    _tmp120 = _tmp15*_tmp99
    _tmp121 = 2*_tmp116
    _tmp122 = _tmp102*_tmp121
    _tmp123 = 8*_tmp86
    _tmp124 = _tmp84*_tmp85
    _tmp125 = -4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp54*_tmp7*_tmp85 - 4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp7*_tmp85 - 8*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp54*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp85 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp86 - 4*_tmp1*_tmp28*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp28*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp54*_tmp6*_tmp84 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp6*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp85 - 4*_tmp10*_tmp28*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp28*_tmp3 + _tmp100*_tmp111*_tmp85 + _tmp100 + _tmp102*_tmp104*_tmp28 + _tmp102*_tmp105 + 8*_tmp102*_tmp110 + _tmp102*_tmp92 + _tmp102*_tmp93 + _tmp103*_tmp121 + 2*_tmp103*_tmp15 + _tmp107 + _tmp108 + _tmp115*_tmp94 + _tmp115*_tmp99 + _tmp116*_tmp84 + _tmp116*_tmp85 + 4*_tmp117*_tmp124 + _tmp117 + _tmp118*_tmp119 + _tmp119*_tmp120 + _tmp122*_tmp94 + _tmp122*_tmp99 + _tmp123*_tmp88*_tmp99 + _tmp123*_tmp90*_tmp94 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp54*_tmp85*_tmp86 - _tmp13*_tmp14*_tmp54 - 2*_tmp13*_tmp14*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp85*_tmp86 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp84 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp86 - 4*_tmp2*_tmp28*_tmp6*_tmp84*_tmp86 - _tmp2*_tmp28*_tmp6 + _tmp92*_tmp99 + _tmp93*_tmp94 + _tmp95 + _tmp97
    _tmp126 = shoulder_pan_dot*wrist_3_dot
    _tmp127 = 139521246075*_tmp3
    _tmp128 = 279042492150*_tmp3
    _tmp129 = _tmp128*_tmp84
    _tmp130 = 139521246075*_tmp10
    _tmp131 = _tmp84*_tmp99
    _tmp132 = _tmp85*_tmp94
    _tmp133 = 279042492150*_tmp10
    _tmp134 = 151170247500*_tmp8
    _tmp135 = _tmp1*_tmp85
    _tmp136 = _tmp10*_tmp135
    _tmp137 = _tmp12*_tmp6
    _tmp138 = _tmp23*_tmp4
    _tmp139 = 333710537092*_tmp24
    _tmp140 = _tmp139*_tmp94
    _tmp141 = _tmp139*_tmp99
    _tmp142 = _tmp102*_tmp139
    _tmp143 = 333710537092*_tmp54
    _tmp144 = 8592446550810*_tmp102
    _tmp145 = 8592446550810*_tmp86
    _tmp146 = _tmp102*_tmp124
    _tmp147 = 17184893101620*_tmp86
    _tmp148 = 667421074184*_tmp54
    _tmp149 = _tmp131*_tmp148
    _tmp150 = _tmp102*_tmp148
    _tmp151 = _tmp150*_tmp84
    _tmp152 = 667421074184*_tmp15
    _tmp153 = _tmp132*_tmp148
    _tmp154 = _tmp150*_tmp85
    _tmp155 = _tmp148*_tmp86
    _tmp156 = _tmp155*_tmp94
    _tmp157 = _tmp155*_tmp99
    _tmp158 = 667421074184*_tmp24
    _tmp159 = _tmp102*_tmp158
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
    _tmp170 = _tmp102*_tmp103
    _tmp171 = 1334842148368*_tmp109
    _tmp172 = _tmp161*_tmp170
    _tmp173 = 2669684296736*_tmp102*_tmp118*_tmp89 + _tmp102*_tmp120*_tmp169 + _tmp102*_tmp143 - 4296223275405*_tmp102 + 2669684296736*_tmp103*_tmp15*_tmp91 - 1334842148368*_tmp103*_tmp29 - _tmp127 - _tmp131*_tmp147 + _tmp131*_tmp158 + _tmp131*_tmp168 - _tmp132*_tmp147 + _tmp132*_tmp158 + _tmp132*_tmp168 - _tmp140*_tmp54 - _tmp140 - _tmp141*_tmp54 - _tmp141 - _tmp142*_tmp54 - _tmp142 + _tmp143*_tmp94 + _tmp143*_tmp99 + _tmp144*_tmp84 + _tmp144*_tmp85 + _tmp145*_tmp94 + _tmp145*_tmp99 + _tmp146*_tmp166 - 17184893101620*_tmp146 + _tmp149*_tmp24 - _tmp149 + _tmp151*_tmp24 - _tmp151 - _tmp152*_tmp87 - _tmp152*_tmp89 - _tmp152*_tmp91 + _tmp153*_tmp24 - _tmp153 + _tmp154*_tmp24 - _tmp154 + _tmp156*_tmp24 - _tmp156 + _tmp157*_tmp24 - _tmp157 + _tmp159*_tmp84 + _tmp159*_tmp85 + _tmp160*_tmp94 + _tmp160*_tmp99 - _tmp162*_tmp54 - _tmp162 - _tmp164*_tmp54 - _tmp164 - _tmp165*_tmp54 - _tmp165 - _tmp166*_tmp170 + _tmp167*_tmp95 + _tmp167*_tmp97 - _tmp169*_tmp86*_tmp95 + 17184893101620*_tmp170 - _tmp171*_tmp28*_tmp94 - _tmp171*_tmp28*_tmp99 + _tmp172*_tmp54 + _tmp172 + 333710537092*_tmp29 + 1334842148368*_tmp89*_tmp97
    _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173
    _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp84 + _tmp127*_tmp85 - _tmp129*_tmp85 - _tmp130*_tmp94 - _tmp130*_tmp99 + _tmp131*_tmp133 + 8592446550810*_tmp131 + _tmp132*_tmp133 + 8592446550810*_tmp132 + _tmp174 - 4296223275405*_tmp94 - 4296223275405*_tmp99
    _tmp176 = shoulder_pan_dot*wrist_1_dot
    _tmp177 = 13589453837500*_tmp1
    _tmp178 = _tmp11*_tmp6
    _tmp179 = 558084984300*_tmp3
    _tmp180 = 558084984300*_tmp10
    _tmp181 = _tmp103*_tmp179 - _tmp124*_tmp179 + _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp180 - 15069831516180*_tmp131 + _tmp132*_tmp180 - 15069831516180*_tmp132 - _tmp133*_tmp94 - _tmp133*_tmp99 + 7534915758090*_tmp94
    _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp99
    _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 151170247500*_tmp21 - 302340495000*_tmp8*_tmp85 - 27565475010110*_tmp99
    _tmp184 = shoulder_pan_dot**2
    _tmp185 = (1/20000000000000)*_tmp184
    _tmp186 = -3556947*_tmp1*_tmp10 + 319751855*_tmp1 + 3556947*_tmp8
    _tmp187 = -_tmp186
    _tmp188 = -1700*_tmp1*_tmp10 + 1569*_tmp3 + 1700*_tmp8
    _tmp189 = -_tmp188
    _tmp190 = elbow_dot*shoulder_lift_dot
    _tmp191 = elbow_dot*wrist_1_dot
    _tmp192 = (3556947/400000000000)*_tmp189
    _tmp193 = shoulder_lift_dot*wrist_1_dot
    _tmp194 = -633105000000*_tmp12 + _tmp20*_tmp30 + _tmp22*_tmp30 + 633105000000*_tmp27 - _tmp30*_tmp71 + _tmp30*_tmp83 - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9
    _tmp195 = _tmp48*shoulder_pan_dot
    _tmp196 = 84555000000*_tmp3
    _tmp197 = _tmp11*_tmp196 - _tmp196*_tmp23 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31
    _tmp198 = (1/2500000000000)*_tmp126
    _tmp199 = _tmp24 - 1
    _tmp200 = -_tmp113*_tmp199
    _tmp201 = _tmp54 - 1
    _tmp202 = _tmp15*wrist_3_dot
    _tmp203 = -83427634273/2500000000000*_tmp201*_tmp202
    _tmp204 = _tmp200*_tmp62
    _tmp205 = _tmp0*_tmp197*_tmp198 + _tmp0*_tmp49*(_tmp25 - 84555000000) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*elbow_dot + _tmp203*shoulder_lift_dot + _tmp203*wrist_1_dot + _tmp204*shoulder_lift_dot + _tmp204*wrist_1_dot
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
    _tmp216 = _tmp12*_tmp215 - _tmp215*_tmp27 + _tmp215*_tmp5 + _tmp215*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47
    _tmp217 = -1/2500000000000*_tmp194
    _tmp218 = _tmp217*shoulder_pan_dot
    _tmp219 = (83427634273/5000000000000)*_tmp184
    _tmp220 = _tmp208*_tmp48
    _tmp221 = _tmp0*_tmp220
    _tmp222 = _tmp15*_tmp201
    _tmp223 = (83427634273/2500000000000)*_tmp222
    _tmp224 = (83427634273/5000000000000)*_tmp222
    _tmp225 = -1/2500000000000*_tmp197
    _out_0_0 = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp12 - _tmp5 - _tmp9) - _tmp112*_tmp113*_tmp114 - 83427634273/2500000000000*_tmp125*_tmp126 + (1/10000000000000)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp182*_tmp58*shoulder_pan_dot + _tmp183*_tmp77*shoulder_pan_dot + _tmp34*shoulder_lift_dot + _tmp34*wrist_1_dot + _tmp49*(84555000000*_tmp1*_tmp10*_tmp28*_tmp6 - _tmp12*_tmp35 - _tmp35*_tmp5 - _tmp35*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47) + _tmp57*elbow_dot + _tmp57*shoulder_lift_dot + _tmp57*wrist_1_dot + _tmp58*_tmp76 + _tmp58*_tmp80*shoulder_lift_dot + (1/20000000000000)*_tmp75*_tmp78 + _tmp76*_tmp77 + (1/20000000000000)*_tmp80*_tmp81 + (1/20000000000000)*_tmp82*(_tmp11*_tmp64 + 1542852382325*_tmp11 + _tmp12*_tmp69 + 8169984177500*_tmp2 + _tmp20*_tmp72 + _tmp22*_tmp72 + 38824076505*_tmp27 + _tmp5*_tmp69 - _tmp59 - _tmp60 - _tmp61 - _tmp65 - _tmp66 - _tmp67 + _tmp69*_tmp9 - _tmp70 + _tmp72*_tmp83 - _tmp73 - _tmp79)
    _out_1_0 = -_tmp183*_tmp185 + (17/4000000000)*_tmp187*_tmp190 + (17/8000000000)*_tmp187*_tmp81 + (3556947/800000000000)*_tmp189*_tmp78 + _tmp191*_tmp192 + _tmp192*_tmp193 + _tmp205
    _out_2_0 = -_tmp182*_tmp185 + (17/8000000000)*_tmp186*_tmp82 - _tmp191*_tmp207 - _tmp193*_tmp207 + _tmp205 - _tmp206*_tmp78
    _out_3_0 = -_tmp175*_tmp185 + (3556947/800000000000)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81
    _out_4_0 = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp190*_tmp212 + _tmp191*_tmp212 + _tmp193*_tmp212 + _tmp198*_tmp216 + _tmp210*shoulder_lift_dot + _tmp210*wrist_1_dot + _tmp211*_tmp213 + _tmp214*_tmp78 + _tmp214*_tmp82 + _tmp218*elbow_dot + _tmp218*shoulder_lift_dot
    _out_5_0 = _tmp0*_tmp176*_tmp225 + _tmp114*_tmp225*shoulder_lift_dot + _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 + _tmp18*_tmp225*shoulder_pan_dot + _tmp190*_tmp223 + _tmp191*_tmp223 + _tmp193*_tmp223 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*shoulder_lift_dot - _tmp221*wrist_1_dot + _tmp224*_tmp78 + _tmp224*_tmp82
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 6). Operations after CSE: 1170.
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
    _tmp4 = math.cos(wrist_3)
    _tmp5 = _tmp4*math.sin(wrist_3)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = (83427634273/5000000000000)*_tmp6*wrist_2_dot
    _tmp8 = (_tmp4*_tmp4)
    _tmp9 = 83427634273*_tmp8
    _tmp10 = (_tmp0*_tmp0)
    _tmp11 = 333710537092*_tmp10
    _tmp12 = 333710537092*_tmp8
    _tmp13 = _tmp11*_tmp8
    _tmp14 = math.sin(wrist_1)
    _tmp15 = 139521246075*_tmp14
    _tmp16 = _tmp11 - _tmp13
    _tmp17 = _tmp12 + _tmp15 + _tmp16 - 5157016724595
    _tmp18 = (1/20000000000000)*elbow_dot
    _tmp19 = -166855268546*_tmp10*_tmp8 + 166855268546*_tmp10 + _tmp15 + 166855268546*_tmp8
    _tmp20 = _tmp19 - 8535027879045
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
    _tmp32 = 151170247500*_tmp24 + 151170247500*_tmp30
    _tmp33 = (1/20000000000000)*shoulder_lift_dot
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
    _tmp50 = -_tmp24*_tmp44 + _tmp24*_tmp48 + _tmp25*_tmp46 - _tmp25*_tmp49 + _tmp29*_tmp46 - _tmp29*_tmp49 - _tmp30*_tmp44 + _tmp30*_tmp48 + _tmp31*_tmp46 - _tmp31*_tmp49 + _tmp36*_tmp47 - 38824076505*_tmp36 - _tmp38*_tmp47 + 38824076505*_tmp38 - _tmp41*_tmp46 + _tmp41*_tmp49
    _tmp51 = 1542852382325*_tmp28 + 1542852382325*_tmp35 + _tmp50
    _tmp52 = (_tmp26*_tmp26)
    _tmp53 = 279042492150*_tmp14
    _tmp54 = (_tmp22*_tmp22)
    _tmp55 = (_tmp21*_tmp21)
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
    _out_0_0 = _tmp1*_tmp3*shoulder_pan_dot*(_tmp14*_tmp23*_tmp27 - _tmp25 - _tmp29 - _tmp31) - _tmp17*_tmp18*wrist_1_dot + _tmp18*_tmp51*shoulder_pan_dot + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot - 1/20000000000000*_tmp20*(elbow_dot*elbow_dot) + _tmp33*shoulder_pan_dot*(8169984177500*_tmp27 + _tmp51) + _tmp33*wrist_1_dot*(-_tmp17 - _tmp32) + (1/20000000000000)*_tmp50*shoulder_pan_dot*wrist_1_dot + _tmp7*elbow_dot + _tmp7*shoulder_lift_dot + _tmp7*wrist_1_dot + (1/10000000000000)*elbow_dot*shoulder_lift_dot*(-_tmp20 - 75585123750*_tmp24 + 6794726918750*_tmp26 - 75585123750*_tmp30) + (1/20000000000000)*(shoulder_lift_dot*shoulder_lift_dot)*(-_tmp19 + 13589453837500*_tmp26 - _tmp32 + 26236297263145) + (1/40000000000000)*(shoulder_pan_dot*shoulder_pan_dot)*(-_tmp10*_tmp64 - _tmp10*_tmp66 - _tmp10*_tmp67 + _tmp10*_tmp86 + _tmp10*_tmp87 + _tmp10*_tmp88 - _tmp10*_tmp90 - _tmp10*_tmp91 - _tmp10*_tmp92 + _tmp12*_tmp52 + _tmp12*_tmp54 + _tmp12*_tmp55 + _tmp16 - 302340495000*_tmp21*_tmp29 - _tmp22*_tmp68*_tmp98 + 279042492150*_tmp24*_tmp26 + _tmp24*_tmp27*_tmp31*_tmp98 - 558084984300*_tmp24*_tmp61 - _tmp24*_tmp69 + 558084984300*_tmp30*_tmp62 - _tmp30*_tmp69 + 302340495000*_tmp35*_tmp40 + _tmp52*_tmp53 - _tmp52*_tmp56 - 558084984300*_tmp52*_tmp70 + _tmp52*_tmp72 - _tmp52*_tmp84*_tmp99 - 7534915758090*_tmp52 + _tmp53*_tmp55 - _tmp53 + 4296223275405*_tmp54 - _tmp55*_tmp56 + _tmp55*_tmp72 + _tmp55*_tmp85*_tmp94 + 27565475010110*_tmp55 + _tmp57*_tmp8 - _tmp57 + _tmp58*_tmp8 - _tmp58 + _tmp59*_tmp8 - _tmp59 + _tmp60*_tmp71 + 15069831516180*_tmp60 + 27178907675000*_tmp61 - 27178907675000*_tmp62 - _tmp64 - _tmp66 - _tmp67 - 558084984300*_tmp68 + 279042492150*_tmp70 - _tmp71*_tmp74 - _tmp71*_tmp77 - _tmp71*_tmp78 + 17184893101620*_tmp73 - 15069831516180*_tmp74 + _tmp75*_tmp8 + _tmp76*_tmp8 - _tmp76 + 8592446550810*_tmp77 + 8592446550810*_tmp78 + _tmp79*_tmp93 - 17184893101620*_tmp79 + _tmp80*_tmp93 - 17184893101620*_tmp80 + _tmp81*_tmp93 - 17184893101620*_tmp81 - _tmp82*_tmp83 - _tmp82*_tmp84 - _tmp82*_tmp85 + _tmp83*_tmp97 + _tmp84*_tmp95 + _tmp84*_tmp97 + _tmp85*_tmp95 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92 + _tmp94*_tmp96 - _tmp96*_tmp99 + 20623041469853) + (1/5000000000000)*shoulder_pan_dot*wrist_2_dot*(_tmp24*_tmp34 + _tmp24*_tmp39 + _tmp25*_tmp43 + _tmp29*_tmp43 + _tmp30*_tmp34 + _tmp30*_tmp39 + _tmp31*_tmp43 + _tmp36*_tmp9 + 1182782365727*_tmp36 - _tmp38*_tmp9 - 1182782365727*_tmp38 - _tmp41*_tmp43) + (1/40000000000000)*(wrist_1_dot*wrist_1_dot)*(-_tmp11 - _tmp12 + _tmp13 + 5157016724595) + (1/10000000000000)*(wrist_2_dot*wrist_2_dot)*(_tmp9 + 1182782365727) + (85682365727/10000000000000)*(wrist_3_dot*wrist_3_dot)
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
    _tmp16 = _tmp11 - _tmp13
    _tmp17 = _tmp12 + _tmp15 + _tmp16 - 5157016724595
    _tmp18 = (1/20000000000000)*elbow_dot
    _tmp19 = -166855268546*_tmp10*_tmp8 + 166855268546*_tmp10 + _tmp15 + 166855268546*_tmp8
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
    _tmp33 = (1/20000000000000)*shoulder_lift_dot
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
    _tmp50 = -_tmp24*_tmp44 + _tmp24*_tmp48 + _tmp25*_tmp46 - _tmp25*_tmp49 + _tmp29*_tmp46 - _tmp29*_tmp49 - _tmp30*_tmp44 + _tmp30*_tmp48 + _tmp31*_tmp46 - _tmp31*_tmp49 + _tmp36*_tmp47 - 38824076505*_tmp36 - _tmp38*_tmp47 + 38824076505*_tmp38 - _tmp41*_tmp46 + _tmp41*_tmp49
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
    _out_0_0 = _tmp1*_tmp3*shoulder_pan_dot*(_tmp14*_tmp23*_tmp27 - _tmp25 - _tmp29 - _tmp31) - _tmp17*_tmp18*wrist_1_dot + _tmp18*_tmp51*shoulder_pan_dot + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot - 1/20000000000000*_tmp20*elbow_dot**2 + _tmp33*shoulder_pan_dot*(8169984177500*_tmp27 + _tmp51) + _tmp33*wrist_1_dot*(-_tmp17 - _tmp32) + (1/20000000000000)*_tmp50*shoulder_pan_dot*wrist_1_dot + _tmp7*elbow_dot + _tmp7*shoulder_lift_dot + _tmp7*wrist_1_dot + (1/10000000000000)*elbow_dot*shoulder_lift_dot*(-_tmp20 - 75585123750*_tmp24 + 6794726918750*_tmp26 - 75585123750*_tmp30) + (1/20000000000000)*shoulder_lift_dot**2*(-_tmp19 + 13589453837500*_tmp26 - _tmp32 + 26236297263145) + (1/40000000000000)*shoulder_pan_dot**2*(-_tmp10*_tmp64 - _tmp10*_tmp66 - _tmp10*_tmp67 + _tmp10*_tmp86 + _tmp10*_tmp87 + _tmp10*_tmp88 - _tmp10*_tmp90 - _tmp10*_tmp91 - _tmp10*_tmp92 + _tmp12*_tmp52 + _tmp12*_tmp54 + _tmp12*_tmp55 + _tmp16 - 302340495000*_tmp21*_tmp29 - _tmp22*_tmp68*_tmp98 + 279042492150*_tmp24*_tmp26 + _tmp24*_tmp27*_tmp31*_tmp98 - 558084984300*_tmp24*_tmp61 - _tmp24*_tmp69 + 558084984300*_tmp30*_tmp62 - _tmp30*_tmp69 + 302340495000*_tmp35*_tmp40 + _tmp52*_tmp53 - _tmp52*_tmp56 - 558084984300*_tmp52*_tmp70 + _tmp52*_tmp72 - _tmp52*_tmp84*_tmp99 - 7534915758090*_tmp52 + _tmp53*_tmp55 - _tmp53 + 4296223275405*_tmp54 - _tmp55*_tmp56 + _tmp55*_tmp72 + _tmp55*_tmp85*_tmp94 + 27565475010110*_tmp55 + _tmp57*_tmp8 - _tmp57 + _tmp58*_tmp8 - _tmp58 + _tmp59*_tmp8 - _tmp59 + _tmp60*_tmp71 + 15069831516180*_tmp60 + 27178907675000*_tmp61 - 27178907675000*_tmp62 - _tmp64 - _tmp66 - _tmp67 - 558084984300*_tmp68 + 279042492150*_tmp70 - _tmp71*_tmp74 - _tmp71*_tmp77 - _tmp71*_tmp78 + 17184893101620*_tmp73 - 15069831516180*_tmp74 + _tmp75*_tmp8 + _tmp76*_tmp8 - _tmp76 + 8592446550810*_tmp77 + 8592446550810*_tmp78 + _tmp79*_tmp93 - 17184893101620*_tmp79 + _tmp80*_tmp93 - 17184893101620*_tmp80 + _tmp81*_tmp93 - 17184893101620*_tmp81 - _tmp82*_tmp83 - _tmp82*_tmp84 - _tmp82*_tmp85 + _tmp83*_tmp97 + _tmp84*_tmp95 + _tmp84*_tmp97 + _tmp85*_tmp95 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92 + _tmp94*_tmp96 - _tmp96*_tmp99 + 20623041469853) + (1/5000000000000)*shoulder_pan_dot*wrist_2_dot*(_tmp24*_tmp34 + _tmp24*_tmp39 + _tmp25*_tmp43 + _tmp29*_tmp43 + _tmp30*_tmp34 + _tmp30*_tmp39 + _tmp31*_tmp43 + _tmp36*_tmp9 + 1182782365727*_tmp36 - _tmp38*_tmp9 - 1182782365727*_tmp38 - _tmp41*_tmp43) + (1/40000000000000)*wrist_1_dot**2*(-_tmp11 - _tmp12 + _tmp13 + 5157016724595) + (1/10000000000000)*wrist_2_dot**2*(_tmp9 + 1182782365727) + (85682365727/10000000000000)*wrist_3_dot**2
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 414.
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
    _tmp0 = math.sin(wrist_3)
    _tmp1 = (_tmp0*_tmp0)
    _tmp2 = math.cos(wrist_3)
    _tmp3 = (_tmp2*_tmp2)
    _tmp4 = math.cos(wrist_2)
    _tmp5 = (_tmp4*_tmp4)
    _tmp6 = math.sin(wrist_2)
    _tmp7 = (_tmp6*_tmp6)
    _tmp8 = _tmp4*_tmp6
    _tmp11 = math.sin(wrist_1)
    _tmp12 = (3556947/200000000)*_tmp11
    _tmp13 = math.cos(wrist_1)
    _tmp14 = (3556947/200000000)*_tmp13
    _tmp21 = math.cos(elbow)
    _tmp23 = math.sin(elbow)
    _tmp34 = math.cos(shoulder_lift)
    _tmp35 = math.sin(shoulder_lift)
    _tmp52 = _tmp34*shoulder_pan_dot
    _tmp53 = _tmp35*shoulder_pan_dot
    _cr0 = (16911/500000)*_tmp1 + (85682365727/5000000000000)*_tmp3 + 90284864559/800000000000
    _cr1 = (83427634273/5000000000000)*_tmp0*_tmp2
    _tmp9 = _cr1*_tmp4
    _tmp10 = _cr1*_tmp6
    _cr2 = (85682365727/5000000000000)*_tmp1 + (16911/500000)*_tmp3 + 10971/50000
    _cr3 = _cr0*_tmp5 + (2599851076883/20000000000000)*_tmp7 + 123341033631/1000000000000
    _cr4 = _cr0*_tmp8 - 2599851076883/20000000000000*_tmp8
    _tmp15 = _tmp11*_tmp9
    _tmp16 = _cr3*_tmp13 + _tmp15
    _cr6 = _cr0*_tmp7 + (2599851076883/20000000000000)*_tmp5 + 111172755531/1000000000000
    _cr7 = _tmp10 - 330796071/200000000000
    _tmp18 = _cr4*_tmp13 + _cr7*_tmp11
    _tmp19 = -_cr4*_tmp11 + _cr7*_tmp13
    _cr8 = _cr2 + 2315882781/10000000000
    _tmp17 = _cr8*_tmp11 + _tmp13*_tmp9
    _tmp20 = 2382607806699/4000000000000 - 1569/2000*_tmp12
    _tmp22 = _tmp14*_tmp21
    _tmp27 = _tmp14*_tmp23
    _cr11 = _tmp11*_tmp17 + _tmp13*_tmp16
    _cr13 = -_tmp11*_tmp16 + _tmp13*_tmp17
    _cr15 = -_tmp11*(-_cr3*_tmp11 + _tmp13*_tmp9) + _tmp13*(_cr8*_tmp13 - _tmp15)
    _cr16 = 63950371/40000000 - _tmp12
    _tmp24 = _cr16*_tmp23
    _tmp25 = _tmp22 + _tmp24
    _tmp26 = _cr16*_tmp21
    _tmp31 = (17/20)*_tmp26 - 17/20*_tmp27
    _cr17 = _cr15 + _tmp20
    _cr18 = -_cr13 - 1569/4000*_tmp14
    _tmp28 = _cr18*_tmp23
    _tmp29 = _cr17*_tmp21 + _tmp28
    _cr19 = _cr6 + _tmp20
    _cr20 = -_tmp18 - 2052906273/40000000000
    _tmp32 = _cr20*_tmp23 + _tmp19*_tmp21
    _tmp33 = _cr20*_tmp21 - _tmp19*_tmp23
    _cr21 = _cr11 + 819/200000
    _tmp30 = _cr18*_tmp21 + _cr21*_tmp23
    _cr23 = _tmp26 - _tmp27 + 1773169/400000
    _tmp36 = _cr23*_tmp35 + _tmp25*_tmp34
    _cr24 = _tmp21*_tmp29 + _tmp23*_tmp30 + _tmp31 + 1809023971711/1000000000000
    _cr25 = (1197/10000)*_tmp22 + (1197/10000)*_tmp24 + _tmp32
    _cr26 = _tmp21*_tmp30 - 17/40*_tmp22 - _tmp23*_tmp29 - 17/40*_tmp24
    _tmp38 = _cr26*_tmp35
    _tmp39 = _cr24*_tmp34 + _tmp38
    _cr27 = _cr19 + _tmp31 + 177012693841/100000000000
    _cr28 = (1197/10000)*_tmp26 - 1197/10000*_tmp27 + _tmp33 + 774853251/4000000000
    _tmp41 = _cr25*_tmp34 + _cr28*_tmp35
    _cr29 = _tmp21*(_cr21*_tmp21 - _tmp28) - _tmp23*(-_cr17*_tmp23 + _cr18*_tmp21) + 54004433301/1000000000000
    _tmp40 = _cr26*_tmp34 + _cr29*_tmp35
    _cr32 = _tmp34*_tmp39 + _tmp35*_tmp40
    _cr41 = _cr32 + 512648404167/4000000000000
    _cr50 = -85682365727/5000000000000*_tmp6
    _cr51 = (85682365727/5000000000000)*_tmp4
    _cr52 = _cr50*_tmp13
    _cr53 = -_cr50*_tmp11
    _cr54 = -_cr52*_tmp23 + _cr53*_tmp21
    _cr55 = -_cr52*_tmp21 - _cr53*_tmp23
    _cr56 = _cr54*_tmp34 + _cr55*_tmp35
    _cr60 = _cr2*_tmp11 + _tmp13*_tmp9
    _cr61 = _cr2*_tmp13 - _tmp11*_tmp9
    _cr62 = -_cr60*_tmp23 + _cr61*_tmp21
    _cr63 = -_cr60*_tmp21 - _cr61*_tmp23
    _cr64 = _cr62*_tmp34 + _cr63*_tmp35
    _cr70 = _cr6 - 1569/4000*_tmp12
    _cr71 = -_tmp12*_tmp21 - _tmp14*_tmp23
    _cr72 = _tmp12*_tmp23 - _tmp14*_tmp21
    _cr73 = -1197/10000*_cr72 - _tmp18*_tmp23 + _tmp19*_tmp21
    _cr74 = _cr70 + (17/40)*_cr71
    _cr75 = (1197/10000)*_cr71 - _tmp18*_tmp21 - _tmp19*_tmp23
    _cr77 = -_cr71*_tmp35 + _cr72*_tmp34
    _cr78 = _cr73*_tmp34 + _cr75*_tmp35
    _cr81 = -2717/20000*_cr77 - _cr78
    _cr82 = _cr16*_tmp21 - _tmp27
    _cr84 = (1197/10000)*_tmp25 + _tmp32
    _cr85 = _cr19 + (17/40)*_cr82
    _cr86 = (1197/10000)*_cr82 + _tmp33
    _cr88 = -_cr82*_tmp35 - _tmp25*_tmp34
    _cr89 = _cr84*_tmp34 + _cr86*_tmp35
    _cr92 = -2717/20000*_cr88 - _cr89
    _cr98 = (2717/20000)*_tmp36 - _tmp41
    _ne1 = -2717/20000*(shoulder_pan_dot*shoulder_pan_dot)
    _tmp55 = (_tmp52*_tmp52)
    _tmp54 = -58751/25000*_tmp53
    _tmp56 = -21178327591/100000000000*_tmp53
    _tmp57 = -1197/10000*_tmp53 + (17/40)*shoulder_lift_dot
    _tmp58 = -_tmp21*_tmp52 + _tmp23*_tmp53
    _tmp59 = -_tmp21*_tmp53 - _tmp23*_tmp52
    _ne4 = _tmp53*shoulder_lift_dot
    _ne5 = -_tmp52*shoulder_lift_dot
    _ne6 = -_tmp34*g
    _ne7 = -_tmp35*g
    _ne8 = (8393/1000)*_ne6 - _tmp52*_tmp54
    _ne9 = (8393/1000)*_ne1 - 58751/25000*_ne4 + _tmp54*shoulder_lift_dot
    _ne10 = (8393/1000)*_ne7 - 58751/25000*_tmp55 - 58751/25000*(shoulder_lift_dot*shoulder_lift_dot)
    _ne11 = (22689067591/100000000000)*_ne4 - 7/25*_ne9 - _tmp56*shoulder_lift_dot
    _ne12 = (7/25)*_ne8 - _tmp52*_tmp56
    _ne13 = (75537/5000000)*_ne5
    _ne14 = (1197/10000)*_ne5 + _ne6 + (17/40)*_tmp52*_tmp53 + (1197/10000)*_tmp52*shoulder_lift_dot
    _ne15 = _ne1 - 17/40*_ne4 - _tmp53*_tmp57 + (1197/10000)*_tmp55
    _ne16 = -1197/10000*_ne4 + _ne7 - 17/40*_tmp55 - _tmp57*shoulder_lift_dot
    _tmp61 = (_tmp58*_tmp58)
    _ne18 = elbow_dot + shoulder_lift_dot
    _tmp62 = (_ne18*_ne18)
    _tmp60 = (91/160)*_tmp59
    _tmp63 = (11337078389/250000000000)*_tmp59
    _tmp64 = (1569/4000)*_tmp59
    _tmp65 = -_tmp11*_tmp58 - _tmp13*_tmp59
    _tmp66 = -_tmp11*_tmp59 + _tmp13*_tmp58
    _ne20 = _ne4*_tmp21 - _ne5*_tmp23 - _tmp59*elbow_dot
    _ne21 = _ne4*_tmp23 + _ne5*_tmp21 + _tmp58*elbow_dot
    _ne22 = _ne14*_tmp21 - _ne16*_tmp23
    _ne23 = _ne14*_tmp23 + _ne16*_tmp21
    _ne24 = (91/40)*_ne22 + _tmp58*_tmp60
    _ne25 = (91/40)*_ne15 + _ne18*_tmp60 - 91/160*_ne20
    _ne26 = (91/40)*_ne23 - 91/160*_tmp61 - 91/160*_tmp62
    _ne27 = -_ne18*_tmp63 + (12360828389/250000000000)*_ne20 - 1/4*_ne25
    _ne28 = (1/4)*_ne24 + _tmp58*_tmp63
    _ne29 = (819/200000)*_ne21
    _ne30 = _ne22 + _tmp58*_tmp64
    _ne31 = _ne15 + _ne18*_tmp64 - 1569/4000*_ne20
    _ne32 = _ne23 - 1569/4000*_tmp61 - 1569/4000*_tmp62
    _ne34 = _ne18 + wrist_1_dot
    _tmp69 = (93/1000)*_ne34
    _tmp70 = _ne34*_tmp6 + _tmp4*_tmp65
    _tmp71 = _ne34*_tmp4 - _tmp6*_tmp65
    _tmp67 = (108247244469/1000000000000)*_tmp66
    _ne36 = -_ne20*_tmp11 - _ne21*_tmp13 - _tmp66*wrist_1_dot
    _ne37 = _ne20*_tmp13 - _ne21*_tmp11 + _tmp65*wrist_1_dot
    _tmp68 = (10971/50000)*_ne37
    _ne38 = -_ne30*_tmp11 - _ne32*_tmp13
    _ne39 = _ne30*_tmp13 - _ne32*_tmp11
    _ne40 = (1219/1000)*_ne38
    _ne41 = (1219/1000)*_ne31
    _ne42 = (1219/1000)*_ne39
    _ne43 = _ne34*_tmp67 + (111172755531/1000000000000)*_ne36
    _ne44 = -_tmp65*_tmp67
    _ne46 = -93/1000*_ne37 + _ne38 + _tmp65*_tmp69
    _ne47 = _ne31 - 93/1000*(_tmp65*_tmp65) - 93/1000*(_tmp66*_tmp66)
    _ne48 = (93/1000)*_ne36 + _ne39 + _tmp66*_tmp69
    _ne51 = _tmp66 + wrist_2_dot
    _tmp72 = (108247244469/1000000000000)*_ne51
    _tmp73 = (1893/20000)*_ne51
    _tmp74 = -_ne51*_tmp0 + _tmp2*_tmp70
    _tmp75 = _ne51*_tmp2 + _tmp0*_tmp70
    _ne52 = _ne36*_tmp4 + _tmp71*wrist_2_dot
    _ne53 = -_ne36*_tmp6 - _tmp70*wrist_2_dot
    _ne54 = _ne46*_tmp4 + _ne47*_tmp6
    _ne55 = -_ne46*_tmp6 + _ne47*_tmp4
    _ne56 = (1219/1000)*_ne54
    _ne57 = (1219/1000)*_ne55
    _ne58 = (1219/1000)*_ne48
    _ne59 = (111172755531/1000000000000)*_ne52 + _tmp71*_tmp72
    _ne60 = (111172755531/1000000000000)*_ne53 - _tmp70*_tmp72
    _ne62 = (1893/20000)*_ne53 + _ne54 + _tmp70*_tmp73
    _ne63 = -1893/20000*_ne52 + _ne55 + _tmp71*_tmp73
    _ne64 = _ne48 - 1893/20000*(_tmp70*_tmp70) - 1893/20000*(_tmp71*_tmp71)
    _ne66 = _tmp71 + wrist_3_dot
    _tmp76 = (83427634273/5000000000000)*_tmp75
    _ne68 = -_ne37*_tmp0 + _ne52*_tmp2 - _tmp75*wrist_3_dot
    _ne69 = _ne37*_tmp2 + _ne52*_tmp0 + _tmp74*wrist_3_dot
    _ne70 = _ne62*_tmp2 - _ne64*_tmp0
    _ne71 = _ne62*_tmp0 + _ne64*_tmp2
    _ne72 = (1879/10000)*_ne70
    _tmp77 = _ne72*_tmp2
    _ne73 = (1879/10000)*_ne63
    _ne74 = (1879/10000)*_ne71
    _tmp78 = _ne74*_tmp0
    _ne75 = _ne66*_tmp76 + (85682365727/5000000000000)*_ne68
    _ne76 = (85682365727/5000000000000)*_ne53 - _tmp74*_tmp76
    _ne77 = (16911/500000)*_ne69
    _ne78 = _ne56 + _tmp77 + _tmp78
    _tmp79 = _ne78*_tmp4
    _ne79 = _ne57 + _ne73
    _tmp80 = _ne79*_tmp6
    _ne80 = _ne58 - _ne72*_tmp0 + _ne74*_tmp2
    _ne81 = _ne59 - 1893/20000*_ne73 + _ne75*_tmp2 + _ne77*_tmp0
    _ne82 = _ne60 + _ne76 + (1893/20000)*_tmp77 + (1893/20000)*_tmp78
    _ne83 = -_ne75*_tmp0 + _ne77*_tmp2 + _tmp68
    _ne84 = _ne40 + _tmp79 - _tmp80
    _ne85 = _ne41 + _ne78*_tmp6 + _ne79*_tmp4
    _ne86 = _ne42 + _ne80
    _ne87 = _ne43 + (93/1000)*_ne80 + _ne81*_tmp4 - _ne82*_tmp6
    _ne88 = _ne44 + _ne81*_tmp6 + _ne82*_tmp4
    _ne89 = _ne83 + _tmp68 - 93/1000*_tmp79 + (93/1000)*_tmp80
    _ne90 = _ne84*_tmp13 + _ne86*_tmp11
    _ne91 = -_ne84*_tmp11 + _ne86*_tmp13
    _ne92 = _ne87*_tmp13 + _ne89*_tmp11
    _ne93 = -_ne87*_tmp11 + _ne89*_tmp13
    _ne94 = _ne24 + _ne91
    _tmp81 = _ne94*_tmp21
    _tmp84 = _ne94*_tmp23
    _ne95 = _ne25 + _ne85
    _ne96 = _ne26 - _ne90
    _tmp82 = _ne96*_tmp23
    _tmp83 = _ne96*_tmp21
    _ne97 = _ne27 - 1569/4000*_ne85 + _ne93
    _ne98 = _ne28 + _ne88 + (1569/4000)*_ne91
    _ne99 = _ne29 - _ne92
    _ne100 = _ne8 + _tmp81 + _tmp82
    _ne102 = _ne10 + _tmp83 - _tmp84
    _ne103 = _ne11 - 17/40*_ne95 + _ne97*_tmp21 + _ne99*_tmp23 - 1197/10000*_tmp83 + (1197/10000)*_tmp84
    _ne104 = _ne12 + _ne98 + (17/40)*_tmp81 + (17/40)*_tmp82
    _ne105 = _ne13 - _ne97*_tmp23 + _ne99*_tmp21 + (1197/10000)*_tmp81 + (1197/10000)*_tmp82
    _ne107 = -_ne100*_tmp35 + _ne102*_tmp34
    _ne108 = _ne103*_tmp34 + _ne105*_tmp35
    _ne112 = -2717/20000*_ne107 - _ne108
    _Mr_0_4 = -_cr64
    _Mr_0_5 = -_cr56
    _Mr_4_0 = -_cr64
    _Mr_5_0 = -_cr56
    _rhs_0_0 = _tau[0] - _ne112
    _rhs_1_0 = _tau[1] - _ne104
    _rhs_2_0 = _tau[2] - _ne98
    _rhs_3_0 = _tau[3] - _ne88
    _rhs_4_0 = _tau[4] - _ne83
    _rhs_5_0 = _tau[5] - _ne76
    _id0 = 1/_cr41
    _l1_0 = _cr98*_id0
    _l2_0 = _cr92*_id0
    _l3_0 = _cr81*_id0
    _l4_0 = _Mr_4_0*_id0
    _l5_0 = _Mr_5_0*_id0
    _d1 = _cr27 - _l1_0*_cr98
    _id1 = 1/_d1
    _w2_1 = _cr85 - _l2_0*_cr98
    _l2_1 = _w2_1*_id1
    _w3_1 = _cr74 - _l3_0*_cr98
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp10 - _l4_0*_cr98
    _l4_1 = _w4_1*_id1
    _w5_1 = _cr51 - _l5_0*_cr98
    _l5_1 = _w5_1*_id1
    _d2 = _cr19 - _l2_0*_cr92 - _l2_1*_w2_1
    _id2 = 1/_d2
    _w3_2 = _cr70 - _l3_0*_cr92 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp10 - _l4_0*_cr92 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _cr51 - _l5_0*_cr92 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _cr6 - _l3_0*_cr81 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1/_d3
    _w4_3 = _tmp10 - _l4_0*_cr81 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _cr51 - _l5_0*_cr81 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _cr2 - _l4_0*_Mr_4_0 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1/_d4
    _w5_4 = -_l5_0*_Mr_4_0 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_Mr_5_0 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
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
    _tmp0 = np.sin(wrist_3)
    _tmp1 = _tmp0**2
    _tmp2 = np.cos(wrist_3)
    _tmp3 = _tmp2**2
    _tmp4 = np.cos(wrist_2)
    _tmp5 = _tmp4**2
    _tmp6 = np.sin(wrist_2)
    _tmp7 = _tmp6**2
    _tmp8 = _tmp4*_tmp6
    _tmp11 = np.sin(wrist_1)
    _tmp12 = (3556947/200000000)*_tmp11
    _tmp13 = np.cos(wrist_1)
    _tmp14 = (3556947/200000000)*_tmp13
    _tmp21 = np.cos(elbow)
    _tmp23 = np.sin(elbow)
    _tmp34 = np.cos(shoulder_lift)
    _tmp35 = np.sin(shoulder_lift)
    _tmp52 = _tmp34*shoulder_pan_dot
    _tmp53 = _tmp35*shoulder_pan_dot
    _cr0 = (16911/500000)*_tmp1 + (85682365727/5000000000000)*_tmp3 + 90284864559/800000000000
    _cr1 = (83427634273/5000000000000)*_tmp0*_tmp2
    _tmp9 = _cr1*_tmp4
    _tmp10 = _cr1*_tmp6
    _cr2 = (85682365727/5000000000000)*_tmp1 + (16911/500000)*_tmp3 + 10971/50000
    _cr3 = _cr0*_tmp5 + (2599851076883/20000000000000)*_tmp7 + 123341033631/1000000000000
    _cr4 = _cr0*_tmp8 - 2599851076883/20000000000000*_tmp8
    _tmp15 = _tmp11*_tmp9
    _tmp16 = _cr3*_tmp13 + _tmp15
    _cr6 = _cr0*_tmp7 + (2599851076883/20000000000000)*_tmp5 + 111172755531/1000000000000
    _cr7 = _tmp10 - 330796071/200000000000
    _tmp18 = _cr4*_tmp13 + _cr7*_tmp11
    _tmp19 = -_cr4*_tmp11 + _cr7*_tmp13
    _cr8 = _cr2 + 2315882781/10000000000
    _tmp17 = _cr8*_tmp11 + _tmp13*_tmp9
    _tmp20 = 2382607806699/4000000000000 - 1569/2000*_tmp12
    _tmp22 = _tmp14*_tmp21
    _tmp27 = _tmp14*_tmp23
    _cr11 = _tmp11*_tmp17 + _tmp13*_tmp16
    _cr13 = -_tmp11*_tmp16 + _tmp13*_tmp17
    _cr15 = -_tmp11*(-_cr3*_tmp11 + _tmp13*_tmp9) + _tmp13*(_cr8*_tmp13 - _tmp15)
    _cr16 = 63950371/40000000 - _tmp12
    _tmp24 = _cr16*_tmp23
    _tmp25 = _tmp22 + _tmp24
    _tmp26 = _cr16*_tmp21
    _tmp31 = (17/20)*_tmp26 - 17/20*_tmp27
    _cr17 = _cr15 + _tmp20
    _cr18 = -_cr13 - 1569/4000*_tmp14
    _tmp28 = _cr18*_tmp23
    _tmp29 = _cr17*_tmp21 + _tmp28
    _cr19 = _cr6 + _tmp20
    _cr20 = -_tmp18 - 2052906273/40000000000
    _tmp32 = _cr20*_tmp23 + _tmp19*_tmp21
    _tmp33 = _cr20*_tmp21 - _tmp19*_tmp23
    _cr21 = _cr11 + 819/200000
    _tmp30 = _cr18*_tmp21 + _cr21*_tmp23
    _cr23 = _tmp26 - _tmp27 + 1773169/400000
    _tmp36 = _cr23*_tmp35 + _tmp25*_tmp34
    _cr24 = _tmp21*_tmp29 + _tmp23*_tmp30 + _tmp31 + 1809023971711/1000000000000
    _cr25 = (1197/10000)*_tmp22 + (1197/10000)*_tmp24 + _tmp32
    _cr26 = _tmp21*_tmp30 - 17/40*_tmp22 - _tmp23*_tmp29 - 17/40*_tmp24
    _tmp38 = _cr26*_tmp35
    _tmp39 = _cr24*_tmp34 + _tmp38
    _cr27 = _cr19 + _tmp31 + 177012693841/100000000000
    _cr28 = (1197/10000)*_tmp26 - 1197/10000*_tmp27 + _tmp33 + 774853251/4000000000
    _tmp41 = _cr25*_tmp34 + _cr28*_tmp35
    _cr29 = _tmp21*(_cr21*_tmp21 - _tmp28) - _tmp23*(-_cr17*_tmp23 + _cr18*_tmp21) + 54004433301/1000000000000
    _tmp40 = _cr26*_tmp34 + _cr29*_tmp35
    _cr32 = _tmp34*_tmp39 + _tmp35*_tmp40
    _cr41 = _cr32 + 512648404167/4000000000000
    _cr50 = -85682365727/5000000000000*_tmp6
    _cr51 = (85682365727/5000000000000)*_tmp4
    _cr52 = _cr50*_tmp13
    _cr53 = -_cr50*_tmp11
    _cr54 = -_cr52*_tmp23 + _cr53*_tmp21
    _cr55 = -_cr52*_tmp21 - _cr53*_tmp23
    _cr56 = _cr54*_tmp34 + _cr55*_tmp35
    _cr60 = _cr2*_tmp11 + _tmp13*_tmp9
    _cr61 = _cr2*_tmp13 - _tmp11*_tmp9
    _cr62 = -_cr60*_tmp23 + _cr61*_tmp21
    _cr63 = -_cr60*_tmp21 - _cr61*_tmp23
    _cr64 = _cr62*_tmp34 + _cr63*_tmp35
    _cr70 = _cr6 - 1569/4000*_tmp12
    _cr71 = -_tmp12*_tmp21 - _tmp14*_tmp23
    _cr72 = _tmp12*_tmp23 - _tmp14*_tmp21
    _cr73 = -1197/10000*_cr72 - _tmp18*_tmp23 + _tmp19*_tmp21
    _cr74 = _cr70 + (17/40)*_cr71
    _cr75 = (1197/10000)*_cr71 - _tmp18*_tmp21 - _tmp19*_tmp23
    _cr77 = -_cr71*_tmp35 + _cr72*_tmp34
    _cr78 = _cr73*_tmp34 + _cr75*_tmp35
    _cr81 = -2717/20000*_cr77 - _cr78
    _cr82 = _cr16*_tmp21 - _tmp27
    _cr84 = (1197/10000)*_tmp25 + _tmp32
    _cr85 = _cr19 + (17/40)*_cr82
    _cr86 = (1197/10000)*_cr82 + _tmp33
    _cr88 = -_cr82*_tmp35 - _tmp25*_tmp34
    _cr89 = _cr84*_tmp34 + _cr86*_tmp35
    _cr92 = -2717/20000*_cr88 - _cr89
    _cr98 = (2717/20000)*_tmp36 - _tmp41
    _ne1 = -2717/20000*shoulder_pan_dot**2
    _tmp55 = _tmp52**2
    _tmp54 = -58751/25000*_tmp53
    _tmp56 = -21178327591/100000000000*_tmp53
    _tmp57 = -1197/10000*_tmp53 + (17/40)*shoulder_lift_dot
    _tmp58 = -_tmp21*_tmp52 + _tmp23*_tmp53
    _tmp59 = -_tmp21*_tmp53 - _tmp23*_tmp52
    _ne4 = _tmp53*shoulder_lift_dot
    _ne5 = -_tmp52*shoulder_lift_dot
    _ne6 = -_tmp34*g
    _ne7 = -_tmp35*g
    _ne8 = (8393/1000)*_ne6 - _tmp52*_tmp54
    _ne9 = (8393/1000)*_ne1 - 58751/25000*_ne4 + _tmp54*shoulder_lift_dot
    _ne10 = (8393/1000)*_ne7 - 58751/25000*_tmp55 - 58751/25000*shoulder_lift_dot**2
    _ne11 = (22689067591/100000000000)*_ne4 - 7/25*_ne9 - _tmp56*shoulder_lift_dot
    _ne12 = (7/25)*_ne8 - _tmp52*_tmp56
    _ne13 = (75537/5000000)*_ne5
    _ne14 = (1197/10000)*_ne5 + _ne6 + (17/40)*_tmp52*_tmp53 + (1197/10000)*_tmp52*shoulder_lift_dot
    _ne15 = _ne1 - 17/40*_ne4 - _tmp53*_tmp57 + (1197/10000)*_tmp55
    _ne16 = -1197/10000*_ne4 + _ne7 - 17/40*_tmp55 - _tmp57*shoulder_lift_dot
    _tmp61 = _tmp58**2
    _ne18 = elbow_dot + shoulder_lift_dot
    _tmp62 = _ne18**2
    _tmp60 = (91/160)*_tmp59
    _tmp63 = (11337078389/250000000000)*_tmp59
    _tmp64 = (1569/4000)*_tmp59
    _tmp65 = -_tmp11*_tmp58 - _tmp13*_tmp59
    _tmp66 = -_tmp11*_tmp59 + _tmp13*_tmp58
    _ne20 = _ne4*_tmp21 - _ne5*_tmp23 - _tmp59*elbow_dot
    _ne21 = _ne4*_tmp23 + _ne5*_tmp21 + _tmp58*elbow_dot
    _ne22 = _ne14*_tmp21 - _ne16*_tmp23
    _ne23 = _ne14*_tmp23 + _ne16*_tmp21
    _ne24 = (91/40)*_ne22 + _tmp58*_tmp60
    _ne25 = (91/40)*_ne15 + _ne18*_tmp60 - 91/160*_ne20
    _ne26 = (91/40)*_ne23 - 91/160*_tmp61 - 91/160*_tmp62
    _ne27 = -_ne18*_tmp63 + (12360828389/250000000000)*_ne20 - 1/4*_ne25
    _ne28 = (1/4)*_ne24 + _tmp58*_tmp63
    _ne29 = (819/200000)*_ne21
    _ne30 = _ne22 + _tmp58*_tmp64
    _ne31 = _ne15 + _ne18*_tmp64 - 1569/4000*_ne20
    _ne32 = _ne23 - 1569/4000*_tmp61 - 1569/4000*_tmp62
    _ne34 = _ne18 + wrist_1_dot
    _tmp69 = (93/1000)*_ne34
    _tmp70 = _ne34*_tmp6 + _tmp4*_tmp65
    _tmp71 = _ne34*_tmp4 - _tmp6*_tmp65
    _tmp67 = (108247244469/1000000000000)*_tmp66
    _ne36 = -_ne20*_tmp11 - _ne21*_tmp13 - _tmp66*wrist_1_dot
    _ne37 = _ne20*_tmp13 - _ne21*_tmp11 + _tmp65*wrist_1_dot
    _tmp68 = (10971/50000)*_ne37
    _ne38 = -_ne30*_tmp11 - _ne32*_tmp13
    _ne39 = _ne30*_tmp13 - _ne32*_tmp11
    _ne40 = (1219/1000)*_ne38
    _ne41 = (1219/1000)*_ne31
    _ne42 = (1219/1000)*_ne39
    _ne43 = _ne34*_tmp67 + (111172755531/1000000000000)*_ne36
    _ne44 = -_tmp65*_tmp67
    _ne46 = -93/1000*_ne37 + _ne38 + _tmp65*_tmp69
    _ne47 = _ne31 - 93/1000*_tmp65**2 - 93/1000*_tmp66**2
    _ne48 = (93/1000)*_ne36 + _ne39 + _tmp66*_tmp69
    _ne51 = _tmp66 + wrist_2_dot
    _tmp72 = (108247244469/1000000000000)*_ne51
    _tmp73 = (1893/20000)*_ne51
    _tmp74 = -_ne51*_tmp0 + _tmp2*_tmp70
    _tmp75 = _ne51*_tmp2 + _tmp0*_tmp70
    _ne52 = _ne36*_tmp4 + _tmp71*wrist_2_dot
    _ne53 = -_ne36*_tmp6 - _tmp70*wrist_2_dot
    _ne54 = _ne46*_tmp4 + _ne47*_tmp6
    _ne55 = -_ne46*_tmp6 + _ne47*_tmp4
    _ne56 = (1219/1000)*_ne54
    _ne57 = (1219/1000)*_ne55
    _ne58 = (1219/1000)*_ne48
    _ne59 = (111172755531/1000000000000)*_ne52 + _tmp71*_tmp72
    _ne60 = (111172755531/1000000000000)*_ne53 - _tmp70*_tmp72
    _ne62 = (1893/20000)*_ne53 + _ne54 + _tmp70*_tmp73
    _ne63 = -1893/20000*_ne52 + _ne55 + _tmp71*_tmp73
    _ne64 = _ne48 - 1893/20000*_tmp70**2 - 1893/20000*_tmp71**2
    _ne66 = _tmp71 + wrist_3_dot
    _tmp76 = (83427634273/5000000000000)*_tmp75
    _ne68 = -_ne37*_tmp0 + _ne52*_tmp2 - _tmp75*wrist_3_dot
    _ne69 = _ne37*_tmp2 + _ne52*_tmp0 + _tmp74*wrist_3_dot
    _ne70 = _ne62*_tmp2 - _ne64*_tmp0
    _ne71 = _ne62*_tmp0 + _ne64*_tmp2
    _ne72 = (1879/10000)*_ne70
    _tmp77 = _ne72*_tmp2
    _ne73 = (1879/10000)*_ne63
    _ne74 = (1879/10000)*_ne71
    _tmp78 = _ne74*_tmp0
    _ne75 = _ne66*_tmp76 + (85682365727/5000000000000)*_ne68
    _ne76 = (85682365727/5000000000000)*_ne53 - _tmp74*_tmp76
    _ne77 = (16911/500000)*_ne69
    _ne78 = _ne56 + _tmp77 + _tmp78
    _tmp79 = _ne78*_tmp4
    _ne79 = _ne57 + _ne73
    _tmp80 = _ne79*_tmp6
    _ne80 = _ne58 - _ne72*_tmp0 + _ne74*_tmp2
    _ne81 = _ne59 - 1893/20000*_ne73 + _ne75*_tmp2 + _ne77*_tmp0
    _ne82 = _ne60 + _ne76 + (1893/20000)*_tmp77 + (1893/20000)*_tmp78
    _ne83 = -_ne75*_tmp0 + _ne77*_tmp2 + _tmp68
    _ne84 = _ne40 + _tmp79 - _tmp80
    _ne85 = _ne41 + _ne78*_tmp6 + _ne79*_tmp4
    _ne86 = _ne42 + _ne80
    _ne87 = _ne43 + (93/1000)*_ne80 + _ne81*_tmp4 - _ne82*_tmp6
    _ne88 = _ne44 + _ne81*_tmp6 + _ne82*_tmp4
    _ne89 = _ne83 + _tmp68 - 93/1000*_tmp79 + (93/1000)*_tmp80
    _ne90 = _ne84*_tmp13 + _ne86*_tmp11
    _ne91 = -_ne84*_tmp11 + _ne86*_tmp13
    _ne92 = _ne87*_tmp13 + _ne89*_tmp11
    _ne93 = -_ne87*_tmp11 + _ne89*_tmp13
    _ne94 = _ne24 + _ne91
    _tmp81 = _ne94*_tmp21
    _tmp84 = _ne94*_tmp23
    _ne95 = _ne25 + _ne85
    _ne96 = _ne26 - _ne90
    _tmp82 = _ne96*_tmp23
    _tmp83 = _ne96*_tmp21
    _ne97 = _ne27 - 1569/4000*_ne85 + _ne93
    _ne98 = _ne28 + _ne88 + (1569/4000)*_ne91
    _ne99 = _ne29 - _ne92
    _ne100 = _ne8 + _tmp81 + _tmp82
    _ne102 = _ne10 + _tmp83 - _tmp84
    _ne103 = _ne11 - 17/40*_ne95 + _ne97*_tmp21 + _ne99*_tmp23 - 1197/10000*_tmp83 + (1197/10000)*_tmp84
    _ne104 = _ne12 + _ne98 + (17/40)*_tmp81 + (17/40)*_tmp82
    _ne105 = _ne13 - _ne97*_tmp23 + _ne99*_tmp21 + (1197/10000)*_tmp81 + (1197/10000)*_tmp82
    _ne107 = -_ne100*_tmp35 + _ne102*_tmp34
    _ne108 = _ne103*_tmp34 + _ne105*_tmp35
    _ne112 = -2717/20000*_ne107 - _ne108
    _Mr_0_4 = -_cr64
    _Mr_0_5 = -_cr56
    _Mr_4_0 = -_cr64
    _Mr_5_0 = -_cr56
    _Mr_5_5 = 85682365727/5000000000000
    _rhs_0_0 = _tau[0] - _ne112
    _rhs_1_0 = _tau[1] - _ne104
    _rhs_2_0 = _tau[2] - _ne98
    _rhs_3_0 = _tau[3] - _ne88
    _rhs_4_0 = _tau[4] - _ne83
    _rhs_5_0 = _tau[5] - _ne76
    _id0 = 1/_cr41
    _l1_0 = _cr98*_id0
    _l2_0 = _cr92*_id0
    _l3_0 = _cr81*_id0
    _l4_0 = _Mr_4_0*_id0
    _l5_0 = _Mr_5_0*_id0
    _d1 = _cr27 - _l1_0*_cr98
    _id1 = 1/_d1
    _w2_1 = _cr85 - _l2_0*_cr98
    _l2_1 = _w2_1*_id1
    _w3_1 = _cr74 - _l3_0*_cr98
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp10 - _l4_0*_cr98
    _l4_1 = _w4_1*_id1
    _w5_1 = _cr51 - _l5_0*_cr98
    _l5_1 = _w5_1*_id1
    _d2 = _cr19 - _l2_0*_cr92 - _l2_1*_w2_1
    _id2 = 1/_d2
    _w3_2 = _cr70 - _l3_0*_cr92 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _tmp10 - _l4_0*_cr92 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _cr51 - _l5_0*_cr92 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _d3 = _cr6 - _l3_0*_cr81 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1/_d3
    _w4_3 = _tmp10 - _l4_0*_cr81 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _cr51 - _l5_0*_cr81 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _d4 = _cr2 - _l4_0*_Mr_4_0 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1/_d4
    _w5_4 = -_l5_0*_Mr_4_0 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _d5 = _Mr_5_5 - _l5_0*_Mr_5_0 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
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

    Returns shape (..., 12). Operations after CSE: 729.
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
    _tmp256 = (1/200000000)*g
    _Mr_5_5 = 85682365727/5000000000000
    return (_tmp256, _Mr_5_5,)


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
    _tmp256, _Mr_5_5, = _c[1]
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
    _tmp34 = _tmp25*_tmp6
    _tmp35 = (5580849843/400000000000)*_tmp4
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp34
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp46 = _tmp2*_tmp4
    _tmp47 = _tmp34*_tmp46
    _tmp48 = _tmp43*_tmp46
    _tmp49 = _tmp45*_tmp7
    _tmp50 = _tmp40*_tmp5
    _tmp51 = _tmp0*_tmp26
    _tmp52 = math.sin(wrist_3)
    _tmp53 = _tmp15*_tmp52
    _tmp54 = (83427634273/2500000000000)*_tmp53
    _tmp55 = _tmp34*_tmp9
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp47
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp48*_tmp59
    _tmp61 = _tmp49*_tmp59
    _tmp62 = _tmp50*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = _tmp34*_tmp53
    _tmp65 = _tmp1*_tmp9
    _tmp66 = (83427634273/1250000000000)*_tmp65
    _tmp67 = _tmp46*_tmp53
    _tmp68 = _tmp51*_tmp53
    _tmp69 = _tmp7*_tmp9
    _tmp70 = (83427634273/1250000000000)*_tmp69
    _tmp71 = _tmp5*_tmp9
    _tmp72 = (83427634273/1250000000000)*_tmp71
    _tmp73 = _tmp53*_tmp7
    _tmp74 = _tmp65*_tmp73
    _tmp75 = _tmp5*_tmp53
    _tmp76 = _tmp69*_tmp75
    _tmp77 = _tmp2*_tmp27
    _tmp78 = _tmp44*_tmp77
    _tmp79 = _tmp11*_tmp16
    _tmp80 = _tmp11 - _tmp79
    _tmp81 = _tmp25*_tmp26
    _tmp82 = (7764815301/4000000000000)*_tmp4
    _tmp83 = (7764815301/4000000000000)*_tmp2
    _tmp84 = _tmp0*_tmp6
    _tmp85 = _tmp2*_tmp81
    _tmp86 = math.sin(wrist_2)
    _tmp87 = _tmp86*_tmp9
    _tmp88 = (83427634273/5000000000000)*_tmp87
    _tmp89 = _tmp27*_tmp4
    _tmp90 = _tmp29*_tmp6
    _tmp91 = (83427634273/5000000000000)*_tmp53
    _tmp92 = _tmp86*_tmp91
    _tmp93 = _tmp4*_tmp92
    _tmp94 = _tmp2*_tmp39
    _tmp95 = _tmp17*_tmp87
    _tmp96 = -_tmp27*_tmp83 - _tmp39*_tmp83 + _tmp44*_tmp88 - _tmp44*_tmp95 + _tmp77*_tmp92 - _tmp81*_tmp82 + _tmp81*_tmp93 + _tmp82*_tmp84 - _tmp84*_tmp93 - _tmp85*_tmp88 + _tmp85*_tmp95 + _tmp88*_tmp89 + _tmp88*_tmp90 - _tmp89*_tmp95 - _tmp90*_tmp95 + _tmp92*_tmp94
    _tmp97 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp96
    _tmp98 = (3267993671/8000000000)*_tmp25 + _tmp97
    _tmp99 = (1182782365727/5000000000000)*_tmp4
    _tmp100 = (1182782365727/5000000000000)*_tmp2
    _tmp101 = _tmp17*_tmp4
    _tmp102 = _tmp17*_tmp2
    _tmp103 = _tmp9*_tmp91
    _tmp104 = _tmp100*_tmp27 + _tmp100*_tmp39 + _tmp101*_tmp81 - _tmp101*_tmp84 + _tmp102*_tmp27 + _tmp102*_tmp39 + _tmp103*_tmp44 - _tmp103*_tmp85 + _tmp103*_tmp89 + _tmp103*_tmp90 + _tmp81*_tmp99 - _tmp84*_tmp99
    _tmp105 = -_tmp2*_tmp25*_tmp26 + _tmp44 + _tmp89 + _tmp90
    _tmp106 = -_tmp105*_tmp86
    _tmp107 = (85682365727/5000000000000)*_tmp106
    _tmp108 = _tmp17 + _tmp80
    _tmp109 = _tmp108 + _tmp3
    _tmp110 = _tmp109 - 1707005575809/2000000000000
    _tmp111 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp112 = (1087156307/1600000000)*_tmp0 - _tmp110 - _tmp111
    _tmp113 = _tmp108 + (5580849843/800000000000)*_tmp2 - 1031403344919/4000000000000
    _tmp114 = -_tmp111 - _tmp113
    _tmp115 = (85682365727/5000000000000)*_tmp9
    _tmp116 = -_tmp113
    _tmp117 = _tmp91*(wrist_2_dot*wrist_2_dot)
    _tmp118 = _tmp86*elbow_dot
    _tmp119 = 1127365727*_tmp4
    _tmp120 = 1127365727*_tmp2
    _tmp121 = 83427634273*_tmp16
    _tmp122 = _tmp121*_tmp4
    _tmp123 = _tmp121*_tmp2
    _tmp124 = 83427634273*_tmp53
    _tmp125 = _tmp124*_tmp9
    _tmp126 = _tmp122*_tmp81 - _tmp122*_tmp84 + _tmp123*_tmp27 + _tmp123*_tmp39 + _tmp125*_tmp44 - _tmp125*_tmp85 + _tmp125*_tmp89 + _tmp125*_tmp90
    _tmp127 = (1/2500000000000)*wrist_3_dot
    _tmp128 = _tmp127*(_tmp119*_tmp81 - _tmp119*_tmp84 + _tmp120*_tmp27 + _tmp120*_tmp39 + _tmp126)
    _tmp129 = _tmp128*_tmp86
    _tmp130 = 84555000000*_tmp9
    _tmp131 = _tmp124*_tmp4
    _tmp132 = _tmp131*_tmp81
    _tmp133 = _tmp124*_tmp77
    _tmp134 = _tmp124*_tmp94
    _tmp135 = _tmp131*_tmp84
    _tmp136 = _tmp16*_tmp9
    _tmp137 = 83427634273*_tmp136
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
    _tmp149 = _tmp10*_tmp144 - _tmp10*_tmp145 - _tmp10*_tmp146 - _tmp10*_tmp147 + _tmp148*_tmp44 - _tmp148*_tmp85 + _tmp148*_tmp89 + _tmp148*_tmp90
    _tmp150 = _tmp142*(-_tmp144 + _tmp145 + _tmp146 + _tmp147 + _tmp149 + 549677365727*_tmp44 - 549677365727*_tmp85 + 549677365727*_tmp89 + 549677365727*_tmp90)
    _tmp151 = (1/10000000000000)*elbow_dot
    _tmp152 = 38824076505*_tmp89
    _tmp153 = 38824076505*_tmp44
    _tmp154 = 38824076505*_tmp90
    _tmp155 = 333710537092*_tmp9
    _tmp156 = _tmp155*_tmp86
    _tmp157 = _tmp156*_tmp4
    _tmp158 = _tmp157*_tmp81
    _tmp159 = _tmp156*_tmp77
    _tmp160 = _tmp156*_tmp94
    _tmp161 = 333710537092*_tmp86
    _tmp162 = _tmp161*_tmp53
    _tmp163 = _tmp162*_tmp85
    _tmp164 = _tmp136*_tmp161
    _tmp165 = _tmp164*_tmp4
    _tmp166 = _tmp165*_tmp84
    _tmp167 = -333710537092*_tmp0*_tmp15*_tmp2*_tmp52*_tmp6*_tmp86 - 333710537092*_tmp0*_tmp15*_tmp25*_tmp4*_tmp52*_tmp86 - 333710537092*_tmp0*_tmp16*_tmp2*_tmp25*_tmp86*_tmp9 - 333710537092*_tmp0*_tmp4*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp15*_tmp26*_tmp4*_tmp52*_tmp6*_tmp86 + _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 - 333710537092*_tmp16*_tmp2*_tmp26*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp16*_tmp25*_tmp26*_tmp4*_tmp86*_tmp9 + _tmp160 + _tmp163 + _tmp166 - 38824076505*_tmp2*_tmp25*_tmp26
    _tmp168 = -_tmp167
    _tmp169 = _tmp168*wrist_1_dot
    _tmp170 = (1/10000000000000)*shoulder_lift_dot
    _tmp171 = (wrist_1_dot*wrist_1_dot)
    _tmp172 = 1542852382325*_tmp81
    _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - _tmp172
    _tmp174 = (elbow_dot*elbow_dot)
    _tmp175 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp176 = _tmp16*_tmp65
    _tmp177 = _tmp16*_tmp69
    _tmp178 = 2*_tmp65
    _tmp179 = 2*_tmp69
    _tmp180 = 2*_tmp73
    _tmp181 = 2*_tmp75
    _tmp182 = _tmp1*_tmp53
    _tmp183 = 2*_tmp182
    _tmp184 = 2*_tmp136
    _tmp185 = 4*_tmp78
    _tmp186 = _tmp176*_tmp7
    _tmp187 = -4*_tmp0*_tmp15*_tmp26*_tmp5*_tmp52*_tmp7 - _tmp0*_tmp15*_tmp26*_tmp52 - 4*_tmp0*_tmp16*_tmp2*_tmp26*_tmp4*_tmp7*_tmp9 - 4*_tmp0*_tmp16*_tmp25*_tmp26*_tmp5*_tmp6*_tmp9 - 2*_tmp0*_tmp2*_tmp26*_tmp4*_tmp9 - 2*_tmp0*_tmp25*_tmp26*_tmp6*_tmp9 - 4*_tmp1*_tmp15*_tmp2*_tmp4*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp25*_tmp5*_tmp52*_tmp6 - 4*_tmp1*_tmp16*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 - 2*_tmp1*_tmp16*_tmp5*_tmp9 - 2*_tmp1*_tmp16*_tmp7*_tmp9 - 4*_tmp1*_tmp5*_tmp7*_tmp9 - _tmp1*_tmp9 - _tmp15*_tmp2*_tmp4*_tmp52 - _tmp15*_tmp25*_tmp52*_tmp6 - 2*_tmp16*_tmp5*_tmp7*_tmp9 + _tmp16*_tmp71 - _tmp16*_tmp9 + _tmp176 + _tmp177 + _tmp178*_tmp5 + _tmp178*_tmp7 + _tmp179*_tmp5 + _tmp180*_tmp46 + _tmp180*_tmp51 + _tmp181*_tmp34 + _tmp181*_tmp51 + _tmp183*_tmp34 + _tmp183*_tmp46 + _tmp184*_tmp40 + _tmp184*_tmp45 + _tmp184*_tmp47 + _tmp185*_tmp53 + 4*_tmp186*_tmp5 - 2*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 + 4*_tmp40*_tmp71 + 4*_tmp45*_tmp69 + 4*_tmp47*_tmp65 - _tmp5*_tmp9 - _tmp7*_tmp9 + _tmp9
    _tmp188 = (83427634273/2500000000000)*wrist_2_dot
    _tmp189 = _tmp86*shoulder_pan_dot
    _tmp190 = 2*_tmp71
    _tmp191 = _tmp10*_tmp53
    _tmp192 = 2*_tmp53
    _tmp193 = 2*_tmp191
    _tmp194 = 8*_tmp5
    _tmp195 = -4*_tmp0*_tmp10*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp10*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 4*_tmp0*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 8*_tmp0*_tmp16*_tmp2*_tmp25*_tmp26*_tmp4*_tmp6*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp5*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp7*_tmp9 - 4*_tmp0*_tmp26*_tmp5*_tmp7*_tmp9 - _tmp0*_tmp26*_tmp9 - 4*_tmp1*_tmp10*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp10*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp10*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp16*_tmp2*_tmp4*_tmp9 - 4*_tmp1*_tmp16*_tmp25*_tmp6*_tmp9 + _tmp1*_tmp191 - 4*_tmp1*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp1*_tmp25*_tmp5*_tmp6*_tmp9 - 2*_tmp10*_tmp15*_tmp5*_tmp52*_tmp7 - _tmp10*_tmp15*_tmp52 - 2*_tmp15*_tmp5*_tmp52*_tmp7 - 4*_tmp16*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp16*_tmp25*_tmp5*_tmp6*_tmp9 + _tmp176*_tmp194*_tmp34 + _tmp177*_tmp194*_tmp51 + _tmp178*_tmp34 + _tmp178*_tmp46 + _tmp179*_tmp46 + _tmp179*_tmp51 + 4*_tmp18*_tmp75 + _tmp182 + _tmp184*_tmp34 + _tmp184*_tmp46 + _tmp184*_tmp51 + _tmp185*_tmp9 + 8*_tmp186*_tmp46 + _tmp190*_tmp34 + _tmp190*_tmp51 + 4*_tmp191*_tmp38 + _tmp191*_tmp5 + _tmp191*_tmp7 + _tmp192*_tmp40 + _tmp192*_tmp45 + _tmp193*_tmp40 + _tmp193*_tmp45 + _tmp193*_tmp47 - _tmp2*_tmp4*_tmp9 - _tmp25*_tmp6*_tmp9 + 2*_tmp46*_tmp64 + _tmp73 + _tmp75
    _tmp196 = shoulder_pan_dot*wrist_3_dot
    _tmp197 = 139521246075*_tmp4
    _tmp198 = 279042492150*_tmp4
    _tmp199 = _tmp26*_tmp29
    _tmp200 = _tmp2*_tmp34
    _tmp201 = _tmp51*_tmp7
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
    _tmp212 = 333710537092*_tmp16
    _tmp213 = _tmp212*_tmp51
    _tmp214 = _tmp212*_tmp34
    _tmp215 = _tmp212*_tmp46
    _tmp216 = 333710537092*_tmp10
    _tmp217 = 8592446550810*_tmp46
    _tmp218 = 8592446550810*_tmp5
    _tmp219 = _tmp18*_tmp46
    _tmp220 = 17184893101620*_tmp5
    _tmp221 = 667421074184*_tmp10
    _tmp222 = _tmp221*_tmp43
    _tmp223 = _tmp221*_tmp46
    _tmp224 = _tmp1*_tmp223
    _tmp225 = 667421074184*_tmp53
    _tmp226 = _tmp201*_tmp221
    _tmp227 = _tmp223*_tmp7
    _tmp228 = _tmp221*_tmp5
    _tmp229 = _tmp228*_tmp51
    _tmp230 = _tmp228*_tmp34
    _tmp231 = 667421074184*_tmp16
    _tmp232 = _tmp231*_tmp46
    _tmp233 = _tmp231*_tmp5
    _tmp234 = 1334842148368*_tmp16
    _tmp235 = _tmp219*_tmp234
    _tmp236 = _tmp234*_tmp5
    _tmp237 = _tmp236*_tmp43
    _tmp238 = _tmp201*_tmp236
    _tmp239 = 1334842148368*_tmp10
    _tmp240 = 1334842148368*_tmp65
    _tmp241 = _tmp239*_tmp5
    _tmp242 = _tmp40*_tmp53
    _tmp243 = 1334842148368*_tmp9
    _tmp244 = _tmp45*_tmp53
    _tmp245 = _tmp234*_tmp78
    _tmp246 = _tmp1*_tmp217 + _tmp1*_tmp232 - _tmp10*_tmp213 - _tmp10*_tmp214 - _tmp10*_tmp215 - _tmp10*_tmp235 - _tmp10*_tmp237 - _tmp10*_tmp238 + _tmp10*_tmp245 + _tmp155*_tmp53 + _tmp16*_tmp222 + _tmp16*_tmp224 + _tmp16*_tmp226 + _tmp16*_tmp227 + _tmp16*_tmp229 + _tmp16*_tmp230 - _tmp197 - _tmp201*_tmp220 + _tmp201*_tmp231 + _tmp201*_tmp241 - _tmp213 - _tmp214 - _tmp215 + _tmp216*_tmp34 + _tmp216*_tmp46 + _tmp216*_tmp51 + _tmp217*_tmp7 + _tmp218*_tmp34 + _tmp218*_tmp51 + _tmp219*_tmp239 - 17184893101620*_tmp219 - _tmp220*_tmp43 - _tmp222 - _tmp224 - _tmp225*_tmp65 - _tmp225*_tmp69 - _tmp225*_tmp71 - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp231*_tmp43 + _tmp232*_tmp7 + _tmp233*_tmp34 + _tmp233*_tmp51 - _tmp235 - _tmp237 - _tmp238 - _tmp239*_tmp78 + _tmp240*_tmp73 + _tmp240*_tmp75 + _tmp241*_tmp43 - _tmp242*_tmp243 + 2669684296736*_tmp242*_tmp71 - _tmp243*_tmp244 + 2669684296736*_tmp244*_tmp69 + _tmp245 + 2669684296736*_tmp46*_tmp64*_tmp65 - 4296223275405*_tmp46 - 2669684296736*_tmp5*_tmp74 - 1334842148368*_tmp55*_tmp67 + 1334842148368*_tmp76 + 17184893101620*_tmp78
    _tmp247 = -_tmp207*_tmp7 + 151170247500*_tmp208 + 151170247500*_tmp210 + 151170247500*_tmp211 + _tmp246
    _tmp248 = _tmp1*_tmp197 - _tmp18*_tmp198 + _tmp197*_tmp7 - 139521246075*_tmp199 - 139521246075*_tmp200 + 8592446550810*_tmp201 + 279042492150*_tmp202 + 279042492150*_tmp204 + 279042492150*_tmp205 + _tmp247 - 4296223275405*_tmp34 + 8592446550810*_tmp43 - 4296223275405*_tmp51
    _tmp249 = shoulder_pan_dot*wrist_1_dot
    _tmp250 = 13589453837500*_tmp26
    _tmp251 = _tmp1*_tmp198 - 558084984300*_tmp18*_tmp4 + _tmp198*_tmp7 - 279042492150*_tmp199 - 279042492150*_tmp200 - 15069831516180*_tmp201 + 558084984300*_tmp202 + 558084984300*_tmp204 + 558084984300*_tmp205 - 15069831516180*_tmp43 + 7534915758090*_tmp51
    _tmp252 = -13589453837500*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090*_tmp34
    _tmp253 = -151170247500*_tmp2*_tmp26 - 27178907675000*_tmp203 - 302340495000*_tmp206*_tmp7 + _tmp207 + 302340495000*_tmp208 - 27178907675000*_tmp209 + 302340495000*_tmp210 + 302340495000*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110*_tmp34
    _tmp254 = 319751855*_tmp26
    _tmp255 = _tmp25*_tmp254 + 3556947*_tmp44 - 319751855*_tmp84 - 3556947*_tmp85 + 3556947*_tmp89 + 3556947*_tmp90
    _tmp257 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp258 = (1/20000000000000)*_tmp257
    _tmp259 = -3556947*_tmp2*_tmp26 + 3556947*_tmp206 + _tmp254
    _tmp260 = -_tmp259
    _tmp261 = -1700*_tmp2*_tmp26 + 1700*_tmp206 + 1569*_tmp4
    _tmp262 = -_tmp261
    _tmp263 = elbow_dot*shoulder_lift_dot
    _tmp264 = elbow_dot*wrist_1_dot
    _tmp265 = (3556947/400000000000)*_tmp262
    _tmp266 = shoulder_lift_dot*wrist_1_dot
    _tmp267 = _tmp132*_tmp9 + _tmp133*_tmp9 + _tmp134*_tmp9 - _tmp135*_tmp9 + _tmp149 - 633105000000*_tmp44 + 633105000000*_tmp85 - 633105000000*_tmp89 - 633105000000*_tmp90
    _tmp268 = _tmp142*shoulder_pan_dot
    _tmp269 = 84555000000*_tmp2
    _tmp270 = 84555000000*_tmp4
    _tmp271 = _tmp126 - _tmp269*_tmp27 - _tmp269*_tmp39 - _tmp270*_tmp81 + _tmp270*_tmp84
    _tmp272 = (1/2500000000000)*_tmp196
    _tmp273 = _tmp16 - 1
    _tmp274 = -_tmp188*_tmp273
    _tmp275 = _tmp10 - 1
    _tmp276 = _tmp53*wrist_3_dot
    _tmp277 = -83427634273/2500000000000*_tmp275*_tmp276
    _tmp278 = _tmp274*_tmp87
    _tmp279 = _tmp117*_tmp9 + _tmp118*_tmp274*_tmp9 + _tmp143*_tmp86*(_tmp121 - 84555000000) + _tmp267*_tmp268 + _tmp271*_tmp272*_tmp86 + _tmp277*elbow_dot + _tmp277*shoulder_lift_dot + _tmp277*wrist_1_dot + _tmp278*shoulder_lift_dot + _tmp278*wrist_1_dot
    _tmp280 = (5580849843/800000000000)*_tmp4
    _tmp281 = _tmp121 + 1127365727
    _tmp282 = _tmp127*_tmp281
    _tmp283 = _tmp282*_tmp86
    _tmp284 = (83427634273/2500000000000)*_tmp273*_tmp87
    _tmp285 = _tmp273*_tmp88
    _tmp286 = 1127365727*_tmp9
    _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp44 - _tmp286*_tmp85 + _tmp286*_tmp89 + _tmp286*_tmp90
    _tmp288 = -1/2500000000000*_tmp267
    _tmp289 = _tmp288*shoulder_pan_dot
    _tmp290 = (83427634273/5000000000000)*_tmp257
    _tmp291 = _tmp142*_tmp281
    _tmp292 = _tmp291*_tmp86
    _tmp293 = _tmp275*_tmp54
    _tmp294 = _tmp275*_tmp91
    _tmp295 = -1/2500000000000*_tmp271
    _Mr_0_0 = (1087156307/800000000)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp8 - 753491575809/2000000000000*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 + (753491575809/1000000000000)*_tmp18 + (60468099/4000000000)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307/800000000*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843/200000000000*_tmp33*_tmp7 + (5580849843/400000000000)*_tmp33 + _tmp34*_tmp35 - 83427634273/625000000000*_tmp34*_tmp65*_tmp75 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp47 + _tmp37*_tmp7 + (859244655081/1000000000000)*_tmp38 - 5580849843/200000000000*_tmp4*_tmp43 - 753491575809/1000000000000*_tmp40 - _tmp42 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 - _tmp46*_tmp54*_tmp9 - 83427634273/625000000000*_tmp46*_tmp74 + (859244655081/2000000000000)*_tmp47 + _tmp48*_tmp63 - 859244655081/1000000000000*_tmp48 + _tmp49*_tmp63 - 859244655081/1000000000000*_tmp49 + (859244655081/4000000000000)*_tmp5 + _tmp50*_tmp63 - 859244655081/1000000000000*_tmp50 - _tmp51*_tmp54*_tmp9 - 83427634273/625000000000*_tmp51*_tmp76 + (83427634273/625000000000)*_tmp53*_tmp78*_tmp9 - _tmp54*_tmp55 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp64*_tmp66 + _tmp64*_tmp72 + _tmp66*_tmp67 + _tmp67*_tmp70 + _tmp68*_tmp70 + _tmp68*_tmp72 - _tmp7*_tmp8 + (2756547501011/2000000000000)*_tmp7 + _tmp80 + 20623041469853/20000000000000
    _Mr_1_1 = (1087156307/800000000)*_tmp0 - _tmp109 - _tmp30 - _tmp32 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp110
    _Mr_3_3 = -_tmp11 - _tmp17 + _tmp79 + 1031403344919/4000000000000
    _Mr_4_4 = _tmp17 + 1182782365727/5000000000000
    _Vr_0_0 = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*shoulder_lift_dot + _tmp129*wrist_1_dot + _tmp143*(-_tmp130*_tmp44 - _tmp130*_tmp89 - _tmp130*_tmp90 - _tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000*_tmp2*_tmp25*_tmp26*_tmp9) + _tmp150*elbow_dot + _tmp150*shoulder_lift_dot + _tmp150*wrist_1_dot + _tmp151*_tmp169 + _tmp151*_tmp173*shoulder_lift_dot + _tmp151*_tmp252*shoulder_pan_dot + (1/20000000000000)*_tmp168*_tmp171 + _tmp169*_tmp170 + _tmp170*_tmp253*shoulder_pan_dot + (1/20000000000000)*_tmp173*_tmp174 + (1/20000000000000)*_tmp175*(-_tmp152 - _tmp153 - _tmp154 + _tmp157*_tmp84 - _tmp158 - _tmp159 - _tmp160 + _tmp162*_tmp44 + _tmp162*_tmp89 + _tmp162*_tmp90 - _tmp163 + _tmp164*_tmp77 + _tmp164*_tmp94 + _tmp165*_tmp81 - _tmp166 - _tmp172 + 8169984177500*_tmp6 + 1542852382325*_tmp84 + 38824076505*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273/2500000000000*_tmp195*_tmp196 + (1/10000000000000)*_tmp248*_tmp249
    _Vr_1_0 = (3556947/800000000000)*_tmp171*_tmp262 + (17/8000000000)*_tmp174*_tmp260 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500*_tmp6) + (17/4000000000)*_tmp260*_tmp263 + _tmp264*_tmp265 + _tmp265*_tmp266 + _tmp279
    _Vr_2_0 = -_tmp171*_tmp280 + (17/8000000000)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 - _tmp264*_tmp35 - _tmp266*_tmp35 + _tmp279
    _Vr_3_0 = (3556947/200000000)*_tmp105*g + _tmp174*_tmp280 + (3556947/800000000000)*_tmp175*_tmp261 - _tmp248*_tmp258 + _tmp263*_tmp35 + _tmp279
    _Vr_4_0 = _tmp118*_tmp282 + _tmp171*_tmp285 + _tmp174*_tmp285 + _tmp175*_tmp285 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp263*_tmp284 + _tmp264*_tmp284 + _tmp266*_tmp284 + _tmp272*_tmp287 + _tmp283*shoulder_lift_dot + _tmp283*wrist_1_dot + _tmp289*elbow_dot + _tmp289*shoulder_lift_dot
    _Vr_5_0 = _tmp117 - _tmp118*_tmp291 + _tmp118*_tmp295*shoulder_pan_dot + _tmp171*_tmp294 + _tmp174*_tmp294 + _tmp175*_tmp294 + _tmp189*_tmp295*shoulder_lift_dot + _tmp195*_tmp290 + _tmp249*_tmp295*_tmp86 + _tmp263*_tmp293 + _tmp264*_tmp293 + _tmp266*_tmp293 - _tmp268*_tmp287 - _tmp292*shoulder_lift_dot - _tmp292*wrist_1_dot
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp98*_u[1] + _tmp97*_u[2] + _tmp96*_u[3] + _tmp104*_u[4] + _tmp107*_u[5]
    _Mu_1_0 = _tmp98*_u[0] + _Mr_1_1*_u[1] + _tmp112*_u[2] + _tmp114*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_2_0 = _tmp97*_u[0] + _tmp112*_u[1] + _Mr_2_2*_u[2] + _tmp116*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_3_0 = _tmp96*_u[0] + _tmp114*_u[1] + _tmp116*_u[2] + _Mr_3_3*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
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
    _tmp34 = _tmp25*_tmp6
    _tmp35 = (5580849843/400000000000)*_tmp4
    _tmp36 = (83427634273/2500000000000)*_tmp10
    _tmp37 = _tmp36*_tmp5
    _tmp38 = _tmp18*_tmp5
    _tmp39 = _tmp0*_tmp25
    _tmp40 = _tmp27*_tmp39
    _tmp41 = (83427634273/1250000000000)*_tmp38
    _tmp42 = _tmp10*_tmp41
    _tmp43 = _tmp1*_tmp34
    _tmp44 = _tmp39*_tmp4
    _tmp45 = _tmp29*_tmp31
    _tmp46 = _tmp2*_tmp4
    _tmp47 = _tmp34*_tmp46
    _tmp48 = _tmp43*_tmp46
    _tmp49 = _tmp45*_tmp7
    _tmp50 = _tmp40*_tmp5
    _tmp51 = _tmp0*_tmp26
    _tmp52 = np.sin(wrist_3)
    _tmp53 = _tmp15*_tmp52
    _tmp54 = (83427634273/2500000000000)*_tmp53
    _tmp55 = _tmp34*_tmp9
    _tmp56 = _tmp19*_tmp40
    _tmp57 = _tmp19*_tmp45
    _tmp58 = _tmp19*_tmp47
    _tmp59 = (83427634273/1250000000000)*_tmp16
    _tmp60 = _tmp48*_tmp59
    _tmp61 = _tmp49*_tmp59
    _tmp62 = _tmp50*_tmp59
    _tmp63 = (83427634273/1250000000000)*_tmp10
    _tmp64 = _tmp34*_tmp53
    _tmp65 = _tmp1*_tmp9
    _tmp66 = (83427634273/1250000000000)*_tmp65
    _tmp67 = _tmp46*_tmp53
    _tmp68 = _tmp51*_tmp53
    _tmp69 = _tmp7*_tmp9
    _tmp70 = (83427634273/1250000000000)*_tmp69
    _tmp71 = _tmp5*_tmp9
    _tmp72 = (83427634273/1250000000000)*_tmp71
    _tmp73 = _tmp53*_tmp7
    _tmp74 = _tmp65*_tmp73
    _tmp75 = _tmp5*_tmp53
    _tmp76 = _tmp69*_tmp75
    _tmp77 = _tmp2*_tmp27
    _tmp78 = _tmp44*_tmp77
    _tmp79 = _tmp11*_tmp16
    _tmp80 = _tmp11 - _tmp79
    _tmp81 = _tmp25*_tmp26
    _tmp82 = (7764815301/4000000000000)*_tmp4
    _tmp83 = (7764815301/4000000000000)*_tmp2
    _tmp84 = _tmp0*_tmp6
    _tmp85 = _tmp2*_tmp81
    _tmp86 = np.sin(wrist_2)
    _tmp87 = _tmp86*_tmp9
    _tmp88 = (83427634273/5000000000000)*_tmp87
    _tmp89 = _tmp27*_tmp4
    _tmp90 = _tmp29*_tmp6
    _tmp91 = (83427634273/5000000000000)*_tmp53
    _tmp92 = _tmp86*_tmp91
    _tmp93 = _tmp4*_tmp92
    _tmp94 = _tmp2*_tmp39
    _tmp95 = _tmp17*_tmp87
    _tmp96 = -_tmp27*_tmp83 - _tmp39*_tmp83 + _tmp44*_tmp88 - _tmp44*_tmp95 + _tmp77*_tmp92 - _tmp81*_tmp82 + _tmp81*_tmp93 + _tmp82*_tmp84 - _tmp84*_tmp93 - _tmp85*_tmp88 + _tmp85*_tmp95 + _tmp88*_tmp89 + _tmp88*_tmp90 - _tmp89*_tmp95 - _tmp90*_tmp95 + _tmp92*_tmp94
    _tmp97 = (61714095293/800000000000)*_tmp27 + (61714095293/800000000000)*_tmp39 + _tmp96
    _tmp98 = (3267993671/8000000000)*_tmp25 + _tmp97
    _tmp99 = (1182782365727/5000000000000)*_tmp4
    _tmp100 = (1182782365727/5000000000000)*_tmp2
    _tmp101 = _tmp17*_tmp4
    _tmp102 = _tmp17*_tmp2
    _tmp103 = _tmp9*_tmp91
    _tmp104 = _tmp100*_tmp27 + _tmp100*_tmp39 + _tmp101*_tmp81 - _tmp101*_tmp84 + _tmp102*_tmp27 + _tmp102*_tmp39 + _tmp103*_tmp44 - _tmp103*_tmp85 + _tmp103*_tmp89 + _tmp103*_tmp90 + _tmp81*_tmp99 - _tmp84*_tmp99
    _tmp105 = -_tmp2*_tmp25*_tmp26 + _tmp44 + _tmp89 + _tmp90
    _tmp106 = -_tmp105*_tmp86
    _tmp107 = (85682365727/5000000000000)*_tmp106
    _tmp108 = _tmp17 + _tmp80
    _tmp109 = _tmp108 + _tmp3
    _tmp110 = _tmp109 - 1707005575809/2000000000000
    _tmp111 = (60468099/8000000000)*_tmp29 + (60468099/8000000000)*_tmp31
    _tmp112 = (1087156307/1600000000)*_tmp0 - _tmp110 - _tmp111
    _tmp113 = _tmp108 + (5580849843/800000000000)*_tmp2 - 1031403344919/4000000000000
    _tmp114 = -_tmp111 - _tmp113
    _tmp115 = (85682365727/5000000000000)*_tmp9
    _tmp116 = -_tmp113
    _tmp117 = _tmp91*wrist_2_dot**2
    _tmp118 = _tmp86*elbow_dot
    _tmp119 = 1127365727*_tmp4
    _tmp120 = 1127365727*_tmp2
    _tmp121 = 83427634273*_tmp16
    _tmp122 = _tmp121*_tmp4
    _tmp123 = _tmp121*_tmp2
    _tmp124 = 83427634273*_tmp53
    _tmp125 = _tmp124*_tmp9
    _tmp126 = _tmp122*_tmp81 - _tmp122*_tmp84 + _tmp123*_tmp27 + _tmp123*_tmp39 + _tmp125*_tmp44 - _tmp125*_tmp85 + _tmp125*_tmp89 + _tmp125*_tmp90
    _tmp127 = (1/2500000000000)*wrist_3_dot
    _tmp128 = _tmp127*(_tmp119*_tmp81 - _tmp119*_tmp84 + _tmp120*_tmp27 + _tmp120*_tmp39 + _tmp126)
    _tmp129 = _tmp128*_tmp86
    _tmp130 = 84555000000*_tmp9
    _tmp131 = _tmp124*_tmp4
    _tmp132 = _tmp131*_tmp81
    _tmp133 = _tmp124*_tmp77
    _tmp134 = _tmp124*_tmp94
    _tmp135 = _tmp131*_tmp84
    _tmp136 = _tmp16*_tmp9
    _tmp137 = 83427634273*_tmp136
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
    _tmp149 = _tmp10*_tmp144 - _tmp10*_tmp145 - _tmp10*_tmp146 - _tmp10*_tmp147 + _tmp148*_tmp44 - _tmp148*_tmp85 + _tmp148*_tmp89 + _tmp148*_tmp90
    _tmp150 = _tmp142*(-_tmp144 + _tmp145 + _tmp146 + _tmp147 + _tmp149 + 549677365727*_tmp44 - 549677365727*_tmp85 + 549677365727*_tmp89 + 549677365727*_tmp90)
    _tmp151 = (1/10000000000000)*elbow_dot
    _tmp152 = 38824076505*_tmp89
    _tmp153 = 38824076505*_tmp44
    _tmp154 = 38824076505*_tmp90
    _tmp155 = 333710537092*_tmp9
    _tmp156 = _tmp155*_tmp86
    _tmp157 = _tmp156*_tmp4
    _tmp158 = _tmp157*_tmp81
    _tmp159 = _tmp156*_tmp77
    _tmp160 = _tmp156*_tmp94
    _tmp161 = 333710537092*_tmp86
    _tmp162 = _tmp161*_tmp53
    _tmp163 = _tmp162*_tmp85
    _tmp164 = _tmp136*_tmp161
    _tmp165 = _tmp164*_tmp4
    _tmp166 = _tmp165*_tmp84
    _tmp167 = -333710537092*_tmp0*_tmp15*_tmp2*_tmp52*_tmp6*_tmp86 - 333710537092*_tmp0*_tmp15*_tmp25*_tmp4*_tmp52*_tmp86 - 333710537092*_tmp0*_tmp16*_tmp2*_tmp25*_tmp86*_tmp9 - 333710537092*_tmp0*_tmp4*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp15*_tmp26*_tmp4*_tmp52*_tmp6*_tmp86 + _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 - 333710537092*_tmp16*_tmp2*_tmp26*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp16*_tmp25*_tmp26*_tmp4*_tmp86*_tmp9 + _tmp160 + _tmp163 + _tmp166 - 38824076505*_tmp2*_tmp25*_tmp26
    _tmp168 = -_tmp167
    _tmp169 = _tmp168*wrist_1_dot
    _tmp170 = (1/10000000000000)*shoulder_lift_dot
    _tmp171 = wrist_1_dot**2
    _tmp172 = 1542852382325*_tmp81
    _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - _tmp172
    _tmp174 = elbow_dot**2
    _tmp175 = shoulder_lift_dot**2
    _tmp176 = _tmp16*_tmp65
    _tmp177 = _tmp16*_tmp69
    _tmp178 = 2*_tmp65
    _tmp179 = 2*_tmp69
    _tmp180 = 2*_tmp73
    _tmp181 = 2*_tmp75
    _tmp182 = _tmp1*_tmp53
    _tmp183 = 2*_tmp182
    _tmp184 = 2*_tmp136
    _tmp185 = 4*_tmp78
    _tmp186 = _tmp176*_tmp7
    _tmp187 = -4*_tmp0*_tmp15*_tmp26*_tmp5*_tmp52*_tmp7 - _tmp0*_tmp15*_tmp26*_tmp52 - 4*_tmp0*_tmp16*_tmp2*_tmp26*_tmp4*_tmp7*_tmp9 - 4*_tmp0*_tmp16*_tmp25*_tmp26*_tmp5*_tmp6*_tmp9 - 2*_tmp0*_tmp2*_tmp26*_tmp4*_tmp9 - 2*_tmp0*_tmp25*_tmp26*_tmp6*_tmp9 - 4*_tmp1*_tmp15*_tmp2*_tmp4*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp25*_tmp5*_tmp52*_tmp6 - 4*_tmp1*_tmp16*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 - 2*_tmp1*_tmp16*_tmp5*_tmp9 - 2*_tmp1*_tmp16*_tmp7*_tmp9 - 4*_tmp1*_tmp5*_tmp7*_tmp9 - _tmp1*_tmp9 - _tmp15*_tmp2*_tmp4*_tmp52 - _tmp15*_tmp25*_tmp52*_tmp6 - 2*_tmp16*_tmp5*_tmp7*_tmp9 + _tmp16*_tmp71 - _tmp16*_tmp9 + _tmp176 + _tmp177 + _tmp178*_tmp5 + _tmp178*_tmp7 + _tmp179*_tmp5 + _tmp180*_tmp46 + _tmp180*_tmp51 + _tmp181*_tmp34 + _tmp181*_tmp51 + _tmp183*_tmp34 + _tmp183*_tmp46 + _tmp184*_tmp40 + _tmp184*_tmp45 + _tmp184*_tmp47 + _tmp185*_tmp53 + 4*_tmp186*_tmp5 - 2*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 + 4*_tmp40*_tmp71 + 4*_tmp45*_tmp69 + 4*_tmp47*_tmp65 - _tmp5*_tmp9 - _tmp7*_tmp9 + _tmp9
    _tmp188 = (83427634273/2500000000000)*wrist_2_dot
    _tmp189 = _tmp86*shoulder_pan_dot
    _tmp190 = 2*_tmp71
    _tmp191 = _tmp10*_tmp53
    _tmp192 = 2*_tmp53
    _tmp193 = 2*_tmp191
    _tmp194 = 8*_tmp5
    _tmp195 = -4*_tmp0*_tmp10*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp10*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 4*_tmp0*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 8*_tmp0*_tmp16*_tmp2*_tmp25*_tmp26*_tmp4*_tmp6*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp5*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp7*_tmp9 - 4*_tmp0*_tmp26*_tmp5*_tmp7*_tmp9 - _tmp0*_tmp26*_tmp9 - 4*_tmp1*_tmp10*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp10*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp10*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp16*_tmp2*_tmp4*_tmp9 - 4*_tmp1*_tmp16*_tmp25*_tmp6*_tmp9 + _tmp1*_tmp191 - 4*_tmp1*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp1*_tmp25*_tmp5*_tmp6*_tmp9 - 2*_tmp10*_tmp15*_tmp5*_tmp52*_tmp7 - _tmp10*_tmp15*_tmp52 - 2*_tmp15*_tmp5*_tmp52*_tmp7 - 4*_tmp16*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp16*_tmp25*_tmp5*_tmp6*_tmp9 + _tmp176*_tmp194*_tmp34 + _tmp177*_tmp194*_tmp51 + _tmp178*_tmp34 + _tmp178*_tmp46 + _tmp179*_tmp46 + _tmp179*_tmp51 + 4*_tmp18*_tmp75 + _tmp182 + _tmp184*_tmp34 + _tmp184*_tmp46 + _tmp184*_tmp51 + _tmp185*_tmp9 + 8*_tmp186*_tmp46 + _tmp190*_tmp34 + _tmp190*_tmp51 + 4*_tmp191*_tmp38 + _tmp191*_tmp5 + _tmp191*_tmp7 + _tmp192*_tmp40 + _tmp192*_tmp45 + _tmp193*_tmp40 + _tmp193*_tmp45 + _tmp193*_tmp47 - _tmp2*_tmp4*_tmp9 - _tmp25*_tmp6*_tmp9 + 2*_tmp46*_tmp64 + _tmp73 + _tmp75
    _tmp196 = shoulder_pan_dot*wrist_3_dot
    _tmp197 = 139521246075*_tmp4
    _tmp198 = 279042492150*_tmp4
    _tmp199 = _tmp26*_tmp29
    _tmp200 = _tmp2*_tmp34
    _tmp201 = _tmp51*_tmp7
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
    _tmp212 = 333710537092*_tmp16
    _tmp213 = _tmp212*_tmp51
    _tmp214 = _tmp212*_tmp34
    _tmp215 = _tmp212*_tmp46
    _tmp216 = 333710537092*_tmp10
    _tmp217 = 8592446550810*_tmp46
    _tmp218 = 8592446550810*_tmp5
    _tmp219 = _tmp18*_tmp46
    _tmp220 = 17184893101620*_tmp5
    _tmp221 = 667421074184*_tmp10
    _tmp222 = _tmp221*_tmp43
    _tmp223 = _tmp221*_tmp46
    _tmp224 = _tmp1*_tmp223
    _tmp225 = 667421074184*_tmp53
    _tmp226 = _tmp201*_tmp221
    _tmp227 = _tmp223*_tmp7
    _tmp228 = _tmp221*_tmp5
    _tmp229 = _tmp228*_tmp51
    _tmp230 = _tmp228*_tmp34
    _tmp231 = 667421074184*_tmp16
    _tmp232 = _tmp231*_tmp46
    _tmp233 = _tmp231*_tmp5
    _tmp234 = 1334842148368*_tmp16
    _tmp235 = _tmp219*_tmp234
    _tmp236 = _tmp234*_tmp5
    _tmp237 = _tmp236*_tmp43
    _tmp238 = _tmp201*_tmp236
    _tmp239 = 1334842148368*_tmp10
    _tmp240 = 1334842148368*_tmp65
    _tmp241 = _tmp239*_tmp5
    _tmp242 = _tmp40*_tmp53
    _tmp243 = 1334842148368*_tmp9
    _tmp244 = _tmp45*_tmp53
    _tmp245 = _tmp234*_tmp78
    _tmp246 = _tmp1*_tmp217 + _tmp1*_tmp232 - _tmp10*_tmp213 - _tmp10*_tmp214 - _tmp10*_tmp215 - _tmp10*_tmp235 - _tmp10*_tmp237 - _tmp10*_tmp238 + _tmp10*_tmp245 + _tmp155*_tmp53 + _tmp16*_tmp222 + _tmp16*_tmp224 + _tmp16*_tmp226 + _tmp16*_tmp227 + _tmp16*_tmp229 + _tmp16*_tmp230 - _tmp197 - _tmp201*_tmp220 + _tmp201*_tmp231 + _tmp201*_tmp241 - _tmp213 - _tmp214 - _tmp215 + _tmp216*_tmp34 + _tmp216*_tmp46 + _tmp216*_tmp51 + _tmp217*_tmp7 + _tmp218*_tmp34 + _tmp218*_tmp51 + _tmp219*_tmp239 - 17184893101620*_tmp219 - _tmp220*_tmp43 - _tmp222 - _tmp224 - _tmp225*_tmp65 - _tmp225*_tmp69 - _tmp225*_tmp71 - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp231*_tmp43 + _tmp232*_tmp7 + _tmp233*_tmp34 + _tmp233*_tmp51 - _tmp235 - _tmp237 - _tmp238 - _tmp239*_tmp78 + _tmp240*_tmp73 + _tmp240*_tmp75 + _tmp241*_tmp43 - _tmp242*_tmp243 + 2669684296736*_tmp242*_tmp71 - _tmp243*_tmp244 + 2669684296736*_tmp244*_tmp69 + _tmp245 + 2669684296736*_tmp46*_tmp64*_tmp65 - 4296223275405*_tmp46 - 2669684296736*_tmp5*_tmp74 - 1334842148368*_tmp55*_tmp67 + 1334842148368*_tmp76 + 17184893101620*_tmp78
    _tmp247 = -_tmp207*_tmp7 + 151170247500*_tmp208 + 151170247500*_tmp210 + 151170247500*_tmp211 + _tmp246
    _tmp248 = _tmp1*_tmp197 - _tmp18*_tmp198 + _tmp197*_tmp7 - 139521246075*_tmp199 - 139521246075*_tmp200 + 8592446550810*_tmp201 + 279042492150*_tmp202 + 279042492150*_tmp204 + 279042492150*_tmp205 + _tmp247 - 4296223275405*_tmp34 + 8592446550810*_tmp43 - 4296223275405*_tmp51
    _tmp249 = shoulder_pan_dot*wrist_1_dot
    _tmp250 = 13589453837500*_tmp26
    _tmp251 = _tmp1*_tmp198 - 558084984300*_tmp18*_tmp4 + _tmp198*_tmp7 - 279042492150*_tmp199 - 279042492150*_tmp200 - 15069831516180*_tmp201 + 558084984300*_tmp202 + 558084984300*_tmp204 + 558084984300*_tmp205 - 15069831516180*_tmp43 + 7534915758090*_tmp51
    _tmp252 = -13589453837500*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090*_tmp34
    _tmp253 = -151170247500*_tmp2*_tmp26 - 27178907675000*_tmp203 - 302340495000*_tmp206*_tmp7 + _tmp207 + 302340495000*_tmp208 - 27178907675000*_tmp209 + 302340495000*_tmp210 + 302340495000*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110*_tmp34
    _tmp254 = 319751855*_tmp26
    _tmp255 = _tmp25*_tmp254 + 3556947*_tmp44 - 319751855*_tmp84 - 3556947*_tmp85 + 3556947*_tmp89 + 3556947*_tmp90
    _tmp256 = (1/200000000)*g
    _tmp257 = shoulder_pan_dot**2
    _tmp258 = (1/20000000000000)*_tmp257
    _tmp259 = -3556947*_tmp2*_tmp26 + 3556947*_tmp206 + _tmp254
    _tmp260 = -_tmp259
    _tmp261 = -1700*_tmp2*_tmp26 + 1700*_tmp206 + 1569*_tmp4
    _tmp262 = -_tmp261
    _tmp263 = elbow_dot*shoulder_lift_dot
    _tmp264 = elbow_dot*wrist_1_dot
    _tmp265 = (3556947/400000000000)*_tmp262
    _tmp266 = shoulder_lift_dot*wrist_1_dot
    _tmp267 = _tmp132*_tmp9 + _tmp133*_tmp9 + _tmp134*_tmp9 - _tmp135*_tmp9 + _tmp149 - 633105000000*_tmp44 + 633105000000*_tmp85 - 633105000000*_tmp89 - 633105000000*_tmp90
    _tmp268 = _tmp142*shoulder_pan_dot
    _tmp269 = 84555000000*_tmp2
    _tmp270 = 84555000000*_tmp4
    _tmp271 = _tmp126 - _tmp269*_tmp27 - _tmp269*_tmp39 - _tmp270*_tmp81 + _tmp270*_tmp84
    _tmp272 = (1/2500000000000)*_tmp196
    _tmp273 = _tmp16 - 1
    _tmp274 = -_tmp188*_tmp273
    _tmp275 = _tmp10 - 1
    _tmp276 = _tmp53*wrist_3_dot
    _tmp277 = -83427634273/2500000000000*_tmp275*_tmp276
    _tmp278 = _tmp274*_tmp87
    _tmp279 = _tmp117*_tmp9 + _tmp118*_tmp274*_tmp9 + _tmp143*_tmp86*(_tmp121 - 84555000000) + _tmp267*_tmp268 + _tmp271*_tmp272*_tmp86 + _tmp277*elbow_dot + _tmp277*shoulder_lift_dot + _tmp277*wrist_1_dot + _tmp278*shoulder_lift_dot + _tmp278*wrist_1_dot
    _tmp280 = (5580849843/800000000000)*_tmp4
    _tmp281 = _tmp121 + 1127365727
    _tmp282 = _tmp127*_tmp281
    _tmp283 = _tmp282*_tmp86
    _tmp284 = (83427634273/2500000000000)*_tmp273*_tmp87
    _tmp285 = _tmp273*_tmp88
    _tmp286 = 1127365727*_tmp9
    _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp44 - _tmp286*_tmp85 + _tmp286*_tmp89 + _tmp286*_tmp90
    _tmp288 = -1/2500000000000*_tmp267
    _tmp289 = _tmp288*shoulder_pan_dot
    _tmp290 = (83427634273/5000000000000)*_tmp257
    _tmp291 = _tmp142*_tmp281
    _tmp292 = _tmp291*_tmp86
    _tmp293 = _tmp275*_tmp54
    _tmp294 = _tmp275*_tmp91
    _tmp295 = -1/2500000000000*_tmp271
    _Mr_0_0 = (1087156307/800000000)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp8 - 753491575809/2000000000000*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 + (753491575809/1000000000000)*_tmp18 + (60468099/4000000000)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307/800000000*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843/200000000000*_tmp33*_tmp7 + (5580849843/400000000000)*_tmp33 + _tmp34*_tmp35 - 83427634273/625000000000*_tmp34*_tmp65*_tmp75 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp47 + _tmp37*_tmp7 + (859244655081/1000000000000)*_tmp38 - 5580849843/200000000000*_tmp4*_tmp43 - 753491575809/1000000000000*_tmp40 - _tmp42 - 60468099/4000000000*_tmp44*_tmp6 + (859244655081/2000000000000)*_tmp45 - _tmp46*_tmp54*_tmp9 - 83427634273/625000000000*_tmp46*_tmp74 + (859244655081/2000000000000)*_tmp47 + _tmp48*_tmp63 - 859244655081/1000000000000*_tmp48 + _tmp49*_tmp63 - 859244655081/1000000000000*_tmp49 + (859244655081/4000000000000)*_tmp5 + _tmp50*_tmp63 - 859244655081/1000000000000*_tmp50 - _tmp51*_tmp54*_tmp9 - 83427634273/625000000000*_tmp51*_tmp76 + (83427634273/625000000000)*_tmp53*_tmp78*_tmp9 - _tmp54*_tmp55 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp64*_tmp66 + _tmp64*_tmp72 + _tmp66*_tmp67 + _tmp67*_tmp70 + _tmp68*_tmp70 + _tmp68*_tmp72 - _tmp7*_tmp8 + (2756547501011/2000000000000)*_tmp7 + _tmp80 + 20623041469853/20000000000000
    _Mr_1_1 = (1087156307/800000000)*_tmp0 - _tmp109 - _tmp30 - _tmp32 + 5247259452629/2000000000000
    _Mr_2_2 = -_tmp110
    _Mr_3_3 = -_tmp11 - _tmp17 + _tmp79 + 1031403344919/4000000000000
    _Mr_4_4 = _tmp17 + 1182782365727/5000000000000
    _Mr_5_5 = 85682365727/5000000000000
    _Vr_0_0 = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*shoulder_lift_dot + _tmp129*wrist_1_dot + _tmp143*(-_tmp130*_tmp44 - _tmp130*_tmp89 - _tmp130*_tmp90 - _tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000*_tmp2*_tmp25*_tmp26*_tmp9) + _tmp150*elbow_dot + _tmp150*shoulder_lift_dot + _tmp150*wrist_1_dot + _tmp151*_tmp169 + _tmp151*_tmp173*shoulder_lift_dot + _tmp151*_tmp252*shoulder_pan_dot + (1/20000000000000)*_tmp168*_tmp171 + _tmp169*_tmp170 + _tmp170*_tmp253*shoulder_pan_dot + (1/20000000000000)*_tmp173*_tmp174 + (1/20000000000000)*_tmp175*(-_tmp152 - _tmp153 - _tmp154 + _tmp157*_tmp84 - _tmp158 - _tmp159 - _tmp160 + _tmp162*_tmp44 + _tmp162*_tmp89 + _tmp162*_tmp90 - _tmp163 + _tmp164*_tmp77 + _tmp164*_tmp94 + _tmp165*_tmp81 - _tmp166 - _tmp172 + 8169984177500*_tmp6 + 1542852382325*_tmp84 + 38824076505*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273/2500000000000*_tmp195*_tmp196 + (1/10000000000000)*_tmp248*_tmp249
    _Vr_1_0 = (3556947/800000000000)*_tmp171*_tmp262 + (17/8000000000)*_tmp174*_tmp260 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500*_tmp6) + (17/4000000000)*_tmp260*_tmp263 + _tmp264*_tmp265 + _tmp265*_tmp266 + _tmp279
    _Vr_2_0 = -_tmp171*_tmp280 + (17/8000000000)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 - _tmp264*_tmp35 - _tmp266*_tmp35 + _tmp279
    _Vr_3_0 = (3556947/200000000)*_tmp105*g + _tmp174*_tmp280 + (3556947/800000000000)*_tmp175*_tmp261 - _tmp248*_tmp258 + _tmp263*_tmp35 + _tmp279
    _Vr_4_0 = _tmp118*_tmp282 + _tmp171*_tmp285 + _tmp174*_tmp285 + _tmp175*_tmp285 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp263*_tmp284 + _tmp264*_tmp284 + _tmp266*_tmp284 + _tmp272*_tmp287 + _tmp283*shoulder_lift_dot + _tmp283*wrist_1_dot + _tmp289*elbow_dot + _tmp289*shoulder_lift_dot
    _Vr_5_0 = _tmp117 - _tmp118*_tmp291 + _tmp118*_tmp295*shoulder_pan_dot + _tmp171*_tmp294 + _tmp174*_tmp294 + _tmp175*_tmp294 + _tmp189*_tmp295*shoulder_lift_dot + _tmp195*_tmp290 + _tmp249*_tmp295*_tmp86 + _tmp263*_tmp293 + _tmp264*_tmp293 + _tmp266*_tmp293 - _tmp268*_tmp287 - _tmp292*shoulder_lift_dot - _tmp292*wrist_1_dot
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp98*_u[1] + _tmp97*_u[2] + _tmp96*_u[3] + _tmp104*_u[4] + _tmp107*_u[5]
    _Mu_1_0 = _tmp98*_u[0] + _Mr_1_1*_u[1] + _tmp112*_u[2] + _tmp114*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_2_0 = _tmp97*_u[0] + _tmp112*_u[1] + _Mr_2_2*_u[2] + _tmp116*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_3_0 = _tmp96*_u[0] + _tmp114*_u[1] + _tmp116*_u[2] + _Mr_3_3*_u[3] + _tmp92*_u[4] + _tmp115*_u[5]
    _Mu_4_0 = _tmp104*_u[0] + _tmp92*_u[1] + _tmp92*_u[2] + _tmp92*_u[3] + _Mr_4_4*_u[4]
    _Mu_5_0 = _tmp107*_u[0] + _tmp115*_u[1] + _tmp115*_u[2] + _tmp115*_u[3] + _Mr_5_5*_u[5]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    _out_5_0 = _Mu_5_0 + _Vr_5_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 6). Operations after CSE: 1550.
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
    _tmp12 = 3556947*_tmp10 + 3556947*_tmp11 + 319751855*_tmp3 - 319751855*_tmp5 - 3556947*_tmp7 + 3556947*_tmp9
    _out_1_0 = _tmp13*(-886584500*_tmp0 + _tmp12)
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


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 6). Operations after CSE: 36.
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
    _tmp12 = 3556947*_tmp10 + 3556947*_tmp11 + 319751855*_tmp3 - 319751855*_tmp5 - 3556947*_tmp7 + 3556947*_tmp9
    _out_1_0 = _tmp13*(-886584500*_tmp0 + _tmp12)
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


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 6). Operations after CSE: 36.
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
