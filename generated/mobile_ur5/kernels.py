# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7d7ea78f1dc7c5f166622a2406b6bb2d5a4c387c82f9a0dbe94e2560edae63a9
# content:  sha256:019650bd137f174733cc3e3d10d57880662352982038833bc62a158d3ab3d673
r"""UR5 on a differential-drive base (URDF assembly): NumPy kernels.

Source: URDF mobile_ur5.urdf (robot 'mobile_ur5'), imported by derive/urdf.

Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

import numpy as np

MODEL = "mobile_ur5"
PARAMS = ("m_wrist_3_link", "g", )
DEFAULTS = np.array([0.1879, 9.81, ])
COORDINATES = ("x", "y", "yaw", "left_wheel", "right_wheel", "shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3", )
SPEEDS = ("left_wheel_dot", "right_wheel_dot", "shoulder_pan_dot", "shoulder_lift_dot", "elbow_dot", "wrist_1_dot", "wrist_2_dot", "wrist_3_dot", )
INPUTS = ("tau_left_wheel", "tau_right_wheel", "tau_shoulder_pan", "tau_shoulder_lift", "tau_elbow", "tau_wrist_1", "tau_wrist_2", "tau_wrist_3", )
FAMILIES = {
    "task": {"outputs": ["x_arm_mount", "y_arm_mount", "x_tool0", "y_tool0", "z_tool0"], "constants": [], "output_entries": ["x_arm_mount", "y_arm_mount", "x_tool0", "y_tool0", "z_tool0", "x_arm_mount_dot", "y_arm_mount_dot", "x_tool0_dot", "y_tool0_dot", "z_tool0_dot"]},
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
    "mass_matrix": {"args": ["q", "p"], "shape": [11, 11], "meaning": "mass matrix M(q)", "ops": 400},
    "bias": {"args": ["q", "qd", "p"], "shape": [11], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 768},
    "input_matrix": {"args": ["q", "p"], "shape": [11, 8], "meaning": "input matrix E(q)", "ops": 0},
    "constraint_matrix": {"args": ["q", "p"], "shape": [3, 11], "meaning": "constraint matrix A(q)", "ops": 8},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [3], "meaning": "constraint residual A(q) q\u0027", "ops": 17},
    "null_space": {"args": ["q", "p"], "shape": [11, 8], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 7},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [8, 8], "meaning": "reduced mass matrix S^T M S", "ops": 541},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 783},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 486},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [19], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 844},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [8], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 1233},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 37},
    "gravity": {"args": ["q", "p"], "shape": [11], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 54},
    "reduced_gravity": {"args": ["q", "p"], "shape": [8], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 54},
    "observables": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["tool_x", "tool_y", "tool_z"], "blocks": {"tool_x": {"offset": 0, "shape": []}, "tool_y": {"offset": 1, "shape": []}, "tool_z": {"offset": 2, "shape": []}}, "ops": 91},
    "posture_links": {"args": ["q", "p"], "shape": [78], "meaning": "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", "blocks": {"arm_mount_joint": {"offset": 12, "shape": [2, 3]}, "arm_mount_to_base_link": {"offset": 18, "shape": [2, 3]}, "base_link_base_fixed_joint": {"offset": 30, "shape": [2, 3]}, "ee_fixed_joint": {"offset": 66, "shape": [2, 3]}, "elbow_joint": {"offset": 42, "shape": [2, 3]}, "left_wheel_joint": {"offset": 0, "shape": [2, 3]}, "right_wheel_joint": {"offset": 6, "shape": [2, 3]}, "shoulder_lift_joint": {"offset": 36, "shape": [2, 3]}, "shoulder_pan_joint": {"offset": 24, "shape": [2, 3]}, "wrist_1_joint": {"offset": 48, "shape": [2, 3]}, "wrist_2_joint": {"offset": 54, "shape": [2, 3]}, "wrist_3_joint": {"offset": 60, "shape": [2, 3]}, "wrist_3_link_tool0_fixed_joint": {"offset": 72, "shape": [2, 3]}}, "ops": 161},
    "posture_base": {"args": ["q", "p"], "shape": [93], "meaning": "posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks)", "blocks": {"base_outline": {"offset": 0, "shape": [5, 3]}, "wheel_left_wheel_joint": {"offset": 15, "shape": [13, 3]}, "wheel_right_wheel_joint": {"offset": 54, "shape": [13, 3]}}, "ops": 100},
    "task_output": {"args": ["q", "eta", "p"], "shape": [10], "meaning": "task: the base point (link arm_mount), the tool point (link tool0) (declared by link names, derive/mechanics/task.py): outputs and derivatives below r", "entries": ["x_arm_mount", "y_arm_mount", "x_tool0", "y_tool0", "z_tool0", "x_arm_mount_dot", "y_arm_mount_dot", "x_tool0_dot", "y_tool0_dot", "z_tool0_dot"], "ops": 217},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [5, 8], "meaning": "decoupling matrix Phi (task)", "ops": 157},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 268},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m_wrist_3_link, _, = _p
    _tmp0 = m_wrist_3_link + 21403/500
    _tmp227 = (1/20000)*m_wrist_3_link
    _tmp228 = (3/20)*m_wrist_3_link + 21209/10000
    _tmp238 = (3/20000)*m_wrist_3_link
    _tmp240 = 85000.0*m_wrist_3_link + 870613.0
    _tmp248 = (1893/20000)*m_wrist_3_link
    _tmp253 = 185632312500.0*m_wrist_3_link
    _k0 = 44793112500.0 * m_wrist_3_link - 1082472444690.0
    _tmp264 = 814093425000.0*m_wrist_3_link
    _k1 = 92816156250.0 * m_wrist_3_link
    _k2 = _tmp264 + 1730760784965.0
    _k3 = 118312500.0 * m_wrist_3_link
    _k4 = 25000.0 * m_wrist_3_link
    _k5 = 69892963 / 400000000 * m_wrist_3_link + 4991599270617 / 5000000000000
    _k6 = 109150.0 * m_wrist_3_link + 1329671.0
    _k7 = 100.0 * m_wrist_3_link
    _k8 = 1 / 4000000000 * (185555000.0 * m_wrist_3_link + 1599131051.0)
    _tmp278 = (3425127/80000000)*m_wrist_3_link + 2763914083/40000000000
    _tmp279 = 784500.0*m_wrist_3_link + 3050111.0
    _k9 = 3 / 40000000 * _tmp279
    _k10 = 3 / 4000000 * _tmp240
    _k11 = 2970117 / 40000000 * m_wrist_3_link
    _k12 = 32563737 / 200000000 * m_wrist_3_link + 822909156993 / 1000000000000
    _k13 = 32181 / 800000 * m_wrist_3_link
    _k14 = 17 / 80000000 * _tmp279
    _k15 = 5679 / 400000000 * m_wrist_3_link
    _k16 = 78892963 / 400000000 * m_wrist_3_link + 125069409372853 / 50000000000000
    _out_3_3 = 1/200
    _out_4_4 = 1/200
    _k17 = 1 / 200000000 * m_wrist_3_link
    _k18 = 3583449 / 400000000 * m_wrist_3_link + 128083755531 / 500000000000
    _out_10_10 = 85682365727/5000000000000
    return (_tmp0, _tmp227, _tmp228, _tmp238, _tmp240, _tmp248, _tmp253, _k0, _tmp264, _k1, _k2, _k3, _k4, _k5, _k6, _k7, _k8, _tmp278, _tmp279, _k9, _k10, _k11, _k12, _k13, _k14, _k15, _k16, _out_3_3, _out_4_4, _k17, _k18, _out_10_10,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    m_wrist_3_link, _, = _p
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _tmp0, _tmp227, _tmp228, _tmp238, _tmp240, _tmp248, _tmp253, _k0, _tmp264, _k1, _k2, _k3, _k4, _k5, _k6, _k7, _k8, _tmp278, _tmp279, _k9, _k10, _k11, _k12, _k13, _k14, _k15, _k16, _out_3_3, _out_4_4, _k17, _k18, _out_10_10, = _c[1]
    _tmp1 = math.sin(yaw)
    _tmp2 = math.sin(shoulder_pan)
    _tmp3 = math.cos(yaw)
    _tmp4 = math.cos(shoulder_pan)
    _tmp9 = math.cos(shoulder_lift)
    _tmp18 = math.sin(elbow)
    _tmp19 = math.sin(shoulder_lift)
    _tmp21 = math.cos(elbow)
    _tmp34 = math.sin(wrist_1)
    _tmp39 = math.cos(wrist_1)
    _tmp209 = 2659342.0*_tmp2
    _tmp210 = 3050111.0*_tmp18*_tmp19
    _tmp211 = 3050111.0*_tmp21 + 8706130.0
    _tmp289 = _tmp211*_tmp9
    _tmp212 = _tmp210 - _tmp289
    _tmp214 = (1/2000000)*_tmp1
    _tmp215 = 2659342.0 * _tmp4 - _tmp2 * _tmp212
    _tmp216 = (1/2000000)*_tmp3
    _tmp217 = 2183.0*_tmp2
    _tmp218 = 631.0*_tmp21*_tmp39
    _tmp219 = 631.0*_tmp34 - 2615.0
    _tmp220 = 3.0*_tmp19
    _tmp221 = _tmp18*_tmp39
    _tmp222 = 1893.0*_tmp221
    _tmp224 = 3.0*_tmp21
    _tmp290 = _tmp18*_tmp219 - _tmp218
    _tmp291 = _tmp219*_tmp224 + _tmp222 - 8500.0
    _tmp313 = _tmp220*_tmp290 - _tmp291*_tmp9
    _tmp226 = _tmp2*_tmp313 + 2183.0*_tmp4
    _tmp292 = _tmp209 + _tmp212*_tmp4
    _tmp323 = _tmp217 - _tmp313*_tmp4
    _tmp40 = _tmp215 * _tmp216 - _tmp214 * _tmp292 + _tmp227 * (_tmp226 * _tmp3 - _tmp1 * _tmp323)
    _tmp41 = -_tmp1*_tmp228 - _tmp40
    _tmp229 = _tmp1*_tmp2
    _tmp230 = _tmp18*_tmp9
    _tmp231 = _tmp19*_tmp21
    _tmp232 = (3050111/2000000)*_tmp230 + (3050111/2000000)*_tmp231
    _tmp233 = _tmp3*_tmp4
    _tmp234 = _tmp19*_tmp39
    _tmp235 = 631.0*_tmp234
    _tmp293 = _tmp39*_tmp9
    _tmp236 = 631.0*_tmp293
    _tmp294 = _tmp19*_tmp219 - _tmp236
    _tmp295 = _tmp219*_tmp9 + _tmp235
    _tmp314 = _tmp18*_tmp295 + _tmp21*_tmp294
    _tmp324 = _tmp229 - _tmp233
    _tmp62 = _tmp238 * _tmp314 * _tmp324 - _tmp232 * _tmp324
    _tmp241 = (1/200000)*_tmp19
    _tmp298 = _tmp240*_tmp241
    _tmp63 = _tmp298*_tmp324 - _tmp62
    _tmp242 = _tmp234 + _tmp34*_tmp9
    _tmp243 = _tmp18*_tmp242
    _tmp244 = _tmp19*_tmp34 - _tmp293
    _tmp299 = _tmp21*_tmp244 + _tmp243
    _tmp317 = _tmp248*_tmp299
    _tmp65 = -_tmp317*_tmp324
    _tmp70 = _tmp214*_tmp215 + _tmp216*_tmp292 + _tmp227*(_tmp1*_tmp226 + _tmp3*_tmp323)
    _tmp71 = _tmp228*_tmp3 - _tmp70
    _tmp250 = _tmp1*_tmp4
    _tmp251 = _tmp2*_tmp3
    _tmp301 = _tmp250 + _tmp251
    _tmp79 = _tmp301*(_tmp232 - _tmp238*_tmp314)
    _tmp80 = -_tmp298*_tmp301 - _tmp79
    _tmp82 = _tmp301*_tmp317
    _tmp87 = (_tmp21*_tmp21)
    _tmp88 = (_tmp39*_tmp39)
    _tmp89 = (_tmp9*_tmp9)
    _tmp91 = math.cos(wrist_2)
    _tmp92 = (_tmp91*_tmp91)
    _tmp100 = math.cos(wrist_3)
    _tmp101 = (_tmp100*_tmp100)
    _tmp133 = math.sin(wrist_3)
    _tmp252 = (83427634273/5000000000000)*_tmp92
    _tmp327 = 1.0 - _tmp101
    _tmp161 = _tmp252*_tmp327
    _tmp254 = _tmp100*_tmp133
    _tmp302 = _tmp254*_tmp91
    _tmp255 = 83427634273.0*_tmp302
    _tmp256 = _tmp255*_tmp39
    _tmp257 = 83427634273.0*_tmp92
    _tmp258 = 83427634273.0*_tmp101
    _tmp259 = _tmp258*(_tmp92 + 1.0)
    _tmp303 = _tmp257 - _tmp259
    _tmp261 = -_tmp303 - _k0
    _tmp262 = 2.0*_tmp88
    _tmp263 = _tmp262 - 1.0
    _tmp265 = 4.0 * _tmp34 * (_tmp256 + _k1)
    _tmp304 = _tmp261*_tmp262
    _tmp319 = _tmp303 + _tmp304
    _tmp305 = _k2 - _tmp265
    _tmp328 = _tmp305 + _tmp319
    _tmp270 = 2.0*_tmp87
    _tmp271 = -16090500.0*_tmp221
    _tmp306 = _tmp255*_tmp263
    _tmp307 = _tmp261*_tmp34
    _tmp308 = _tmp253 + _tmp307
    _tmp309 = 1.0 - _tmp270
    _tmp310 = _tmp219*m_wrist_3_link
    _tmp320 = _tmp306 + _tmp308*_tmp39
    _tmp329 = _tmp18*_tmp320
    _tmp162 = _tmp161 + 1 / 2500000000000 * _tmp19 * _tmp9 * (_tmp18 * (318750000.0 * _tmp310 - _tmp21 * _tmp328 - 3240742937500.0) + _tmp306 * _tmp309 + _tmp39 * (_tmp307 * _tmp309 + _k3 * (-1700.0 * _tmp21 - 3138.0 * _tmp87 + 1569.0))) + 1 / 2500000000000 * _tmp21 * _tmp329 + 1 / 5000000000000 * _tmp261 * _tmp88 - 1 / 5000000000000 * _tmp328 * _tmp87 - 1 / 2500000000000 * _tmp34 * (_tmp253 + _tmp256) + 1 / 5000000000000 * _tmp89 * (4.0 * _tmp21 * (-159375000.0 * _tmp310 - _tmp329 + 1620371468750.0) + _tmp270 * _tmp328 + 333710537092.0 * _tmp302 * _tmp34 * _tmp39 - _tmp319 + _k4 * (_tmp271 + 14850585.0 * _tmp34 + 3561263.0) + 6874639719585.0)
    _tmp164 = _k5 + _tmp162
    _tmp272 = _tmp2 * _k6
    _tmp273 = _tmp4 * (_tmp289 - _tmp210 + _k7 * _tmp313)
    _tmp165 = _tmp164 - 3/20000000*_tmp272 + (3/40000000)*_tmp273
    _tmp166 = _k8 * _tmp19
    _tmp174 = math.sin(wrist_2)
    _tmp274 = _tmp21*_tmp242
    _tmp311 = _tmp18*_tmp244
    _tmp321 = _tmp274 - _tmp311
    _tmp276 = (83427634273/5000000000000)*_tmp174
    _tmp322 = _tmp299*m_wrist_3_link
    _tmp277 = _tmp276*(_tmp254*_tmp299 + _tmp321*_tmp327*_tmp91) - 4132419/400000000*_tmp322
    _tmp188 = (5679/400000)*_tmp2*_tmp322 + _tmp277
    _tmp312 = _tmp230 + _tmp231
    _tmp189 = _tmp278*_tmp312
    _tmp190 = _tmp188 + _tmp189 - _k9 * _tmp2 * _tmp312
    _tmp191 = _tmp166 - _k10 * _tmp19 * _tmp2 + _tmp190
    _tmp280 = _tmp258 + 1182782365727.0
    _tmp281 = _tmp255*_tmp34 - _tmp280*_tmp39
    _tmp282 = _tmp256 + _tmp280*_tmp34
    _tmp196 = 1 / 5000000000000 * _tmp18 * (_tmp282 * _tmp9 - _tmp19 * _tmp281) + 1 / 5000000000000 * _tmp21 * (_tmp19 * _tmp282 + _tmp281 * _tmp9)
    _tmp197 = -85682365727/5000000000000*_tmp174*_tmp321
    _tmp198 = _tmp189 + _tmp277
    _tmp199 = _tmp166 + _tmp198
    _tmp283 = (83427634273/5000000000000)*_tmp101
    _tmp202 = _tmp161 + _tmp283
    _tmp203 = _tmp202 + _k11 * _tmp34
    _tmp204 = _tmp203 - _k12
    _tmp205 = _k13 * (_tmp21 * _tmp34 + _tmp221)
    _tmp206 = -_tmp204 - _tmp205 + _k14 * _tmp21
    _tmp207 = _tmp202 + _k15 * (2615.0 * _tmp34 - 631.0) - 128083755531 / 500000000000
    _tmp208 = -_tmp205 - _tmp207
    _tmp287 = _tmp254*_tmp276
    _tmp288 = (85682365727/5000000000000)*_tmp91
    _out_0_5 = -_tmp40
    _out_0_7 = -_tmp62
    _out_1_5 = -_tmp70
    _out_1_7 = -_tmp79
    _out_2_2 = _k16 + _tmp162 - 3 / 10000000 * _tmp272 + 3 / 20000000 * _tmp273
    _out_5_0 = -_tmp40
    _out_5_1 = -_tmp70
    _out_6_6 = 51851887 / 40000000 * _tmp21 - _tmp203 + _k17 * (_tmp271 - 25500.0 * _tmp21 * _tmp219 + 68688737.0) + 2559096657903 / 1000000000000
    _out_7_0 = -_tmp62
    _out_7_1 = -_tmp79
    _out_7_7 = -_tmp204
    _out_7_8 = -_tmp207
    _out_8_7 = -_tmp207
    _out_8_8 = _k18 + -_tmp252 + _tmp283 * (_tmp92 - 1.0)
    _out_9_9 = _tmp283 + 1182782365727/5000000000000
    return [_tmp0, 0, _tmp41, 0, 0, _out_0_5, _tmp63, _out_0_7, _tmp65, 0, 0, 0, _tmp0, _tmp71, 0, 0, _out_1_5, _tmp80, _out_1_7, _tmp82, 0, 0, _tmp41, _tmp71, _out_2_2, 0, 0, _tmp165, _tmp191, _tmp190, _tmp188, _tmp196, _tmp197, 0, 0, 0, _out_3_3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_4_4, 0, 0, 0, 0, 0, 0, _out_5_0, _out_5_1, _tmp165, 0, 0, _tmp164, _tmp199, _tmp198, _tmp277, _tmp196, _tmp197, _tmp63, _tmp80, _tmp191, 0, 0, _tmp199, _out_6_6, _tmp206, _tmp208, _tmp287, _tmp288, _out_7_0, _out_7_1, _tmp190, 0, 0, _tmp198, _tmp206, _out_7_7, _out_7_8, _tmp287, _tmp288, _tmp65, _tmp82, _tmp188, 0, 0, _tmp277, _tmp208, _out_8_7, _out_8_8, _tmp287, _tmp288, 0, 0, _tmp196, 0, 0, _tmp196, _tmp287, _tmp287, _tmp287, _out_9_9, 0, 0, 0, _tmp197, 0, 0, _tmp197, _tmp288, _tmp288, _tmp288, 0, _out_10_10]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    m_wrist_3_link, _, = _p
    _tmp0 = m_wrist_3_link + 21403/500
    _tmp1 = np.sin(yaw)
    _tmp2 = np.sin(shoulder_pan)
    _tmp3 = np.cos(yaw)
    _tmp4 = np.cos(shoulder_pan)
    _tmp9 = np.cos(shoulder_lift)
    _tmp18 = np.sin(elbow)
    _tmp19 = np.sin(shoulder_lift)
    _tmp21 = np.cos(elbow)
    _tmp34 = np.sin(wrist_1)
    _tmp39 = np.cos(wrist_1)
    _tmp209 = 2659342*_tmp2
    _tmp210 = 3050111*_tmp18*_tmp19
    _tmp211 = 3050111*_tmp21 + 8706130
    _tmp289 = _tmp211*_tmp9
    _tmp212 = _tmp210 - _tmp289
    _tmp214 = (1/2000000)*_tmp1
    _tmp215 = 2659342 * _tmp4 - _tmp2 * _tmp212
    _tmp216 = (1/2000000)*_tmp3
    _tmp217 = 2183*_tmp2
    _tmp218 = 631*_tmp21*_tmp39
    _tmp219 = 631*_tmp34 - 2615
    _tmp220 = 3*_tmp19
    _tmp221 = _tmp18*_tmp39
    _tmp222 = 1893*_tmp221
    _tmp224 = 3*_tmp21
    _tmp290 = _tmp18*_tmp219 - _tmp218
    _tmp291 = _tmp219*_tmp224 + _tmp222 - 8500
    _tmp313 = _tmp220*_tmp290 - _tmp291*_tmp9
    _tmp226 = _tmp2*_tmp313 + 2183*_tmp4
    _tmp227 = (1/20000)*m_wrist_3_link
    _tmp292 = _tmp209 + _tmp212*_tmp4
    _tmp323 = _tmp217 - _tmp313*_tmp4
    _tmp40 = _tmp215 * _tmp216 - _tmp214 * _tmp292 + _tmp227 * (_tmp226 * _tmp3 - _tmp1 * _tmp323)
    _tmp228 = (3/20)*m_wrist_3_link + 21209/10000
    _tmp41 = -_tmp1*_tmp228 - _tmp40
    _tmp229 = _tmp1*_tmp2
    _tmp230 = _tmp18*_tmp9
    _tmp231 = _tmp19*_tmp21
    _tmp232 = (3050111/2000000)*_tmp230 + (3050111/2000000)*_tmp231
    _tmp233 = _tmp3*_tmp4
    _tmp234 = _tmp19*_tmp39
    _tmp235 = 631*_tmp234
    _tmp293 = _tmp39*_tmp9
    _tmp236 = 631*_tmp293
    _tmp294 = _tmp19*_tmp219 - _tmp236
    _tmp295 = _tmp219*_tmp9 + _tmp235
    _tmp314 = _tmp18*_tmp295 + _tmp21*_tmp294
    _tmp238 = (3/20000)*m_wrist_3_link
    _tmp324 = _tmp229 - _tmp233
    _tmp62 = _tmp238 * _tmp314 * _tmp324 - _tmp232 * _tmp324
    _tmp240 = 85000*m_wrist_3_link + 870613
    _tmp241 = (1/200000)*_tmp19
    _tmp298 = _tmp240*_tmp241
    _tmp63 = _tmp298*_tmp324 - _tmp62
    _tmp242 = _tmp234 + _tmp34*_tmp9
    _tmp243 = _tmp18*_tmp242
    _tmp244 = _tmp19*_tmp34 - _tmp293
    _tmp299 = _tmp21*_tmp244 + _tmp243
    _tmp248 = (1893/20000)*m_wrist_3_link
    _tmp317 = _tmp248*_tmp299
    _tmp65 = -_tmp317*_tmp324
    _tmp70 = _tmp214*_tmp215 + _tmp216*_tmp292 + _tmp227*(_tmp1*_tmp226 + _tmp3*_tmp323)
    _tmp71 = _tmp228*_tmp3 - _tmp70
    _tmp250 = _tmp1*_tmp4
    _tmp251 = _tmp2*_tmp3
    _tmp301 = _tmp250 + _tmp251
    _tmp79 = _tmp301*(_tmp232 - _tmp238*_tmp314)
    _tmp80 = -_tmp298*_tmp301 - _tmp79
    _tmp82 = _tmp301*_tmp317
    _tmp87 = _tmp21**2
    _tmp88 = _tmp39**2
    _tmp89 = _tmp9**2
    _tmp91 = np.cos(wrist_2)
    _tmp92 = _tmp91**2
    _tmp100 = np.cos(wrist_3)
    _tmp101 = _tmp100**2
    _tmp133 = np.sin(wrist_3)
    _tmp252 = (83427634273/5000000000000)*_tmp92
    _tmp327 = 1 - _tmp101
    _tmp161 = _tmp252*_tmp327
    _tmp253 = 185632312500*m_wrist_3_link
    _tmp254 = _tmp100*_tmp133
    _tmp302 = _tmp254*_tmp91
    _tmp255 = 83427634273*_tmp302
    _tmp256 = _tmp255*_tmp39
    _tmp257 = 83427634273*_tmp92
    _tmp258 = 83427634273*_tmp101
    _tmp259 = _tmp258*(_tmp92 + 1)
    _tmp303 = _tmp257 - _tmp259
    _tmp261 = -_tmp303 - (44793112500 * m_wrist_3_link - 1082472444690)
    _tmp262 = 2*_tmp88
    _tmp263 = _tmp262 - 1
    _tmp264 = 814093425000*m_wrist_3_link
    _tmp265 = 4*_tmp34*(_tmp256 + 92816156250*m_wrist_3_link)
    _tmp304 = _tmp261*_tmp262
    _tmp319 = _tmp303 + _tmp304
    _tmp305 = _tmp264 + 1730760784965 - _tmp265
    _tmp328 = _tmp305 + _tmp319
    _tmp270 = 2*_tmp87
    _tmp271 = -16090500*_tmp221
    _tmp306 = _tmp255*_tmp263
    _tmp307 = _tmp261*_tmp34
    _tmp308 = _tmp253 + _tmp307
    _tmp309 = 1 - _tmp270
    _tmp310 = _tmp219*m_wrist_3_link
    _tmp320 = _tmp306 + _tmp308*_tmp39
    _tmp329 = _tmp18*_tmp320
    _tmp162 = _tmp161 + 1 / 2500000000000 * _tmp19 * _tmp9 * (_tmp18 * (318750000 * _tmp310 - _tmp21 * _tmp328 - 3240742937500) + _tmp306 * _tmp309 + _tmp39 * (_tmp307 * _tmp309 + 118312500 * m_wrist_3_link * (-1700 * _tmp21 - 3138 * _tmp87 + 1569))) + 1 / 2500000000000 * _tmp21 * _tmp329 + 1 / 5000000000000 * _tmp261 * _tmp88 - 1 / 5000000000000 * _tmp328 * _tmp87 - 1 / 2500000000000 * _tmp34 * (_tmp253 + _tmp256) + 1 / 5000000000000 * _tmp89 * (4 * _tmp21 * (-159375000 * _tmp310 - _tmp329 + 1620371468750) + _tmp270 * _tmp328 + 333710537092 * _tmp302 * _tmp34 * _tmp39 - _tmp319 + 25000 * m_wrist_3_link * (_tmp271 + 14850585 * _tmp34 + 3561263) + 6874639719585)
    _tmp164 = 69892963 / 400000000 * m_wrist_3_link + 4991599270617 / 5000000000000 + _tmp162
    _tmp272 = _tmp2*(109150*m_wrist_3_link + 1329671)
    _tmp273 = _tmp4 * (_tmp289 - _tmp210 + 100 * m_wrist_3_link * _tmp313)
    _tmp165 = _tmp164 - 3/20000000*_tmp272 + (3/40000000)*_tmp273
    _tmp166 = 1 / 4000000000 * (185555000 * m_wrist_3_link + 1599131051) * _tmp19
    _tmp174 = np.sin(wrist_2)
    _tmp274 = _tmp21*_tmp242
    _tmp311 = _tmp18*_tmp244
    _tmp321 = _tmp274 - _tmp311
    _tmp276 = (83427634273/5000000000000)*_tmp174
    _tmp322 = _tmp299*m_wrist_3_link
    _tmp277 = _tmp276*(_tmp254*_tmp299 + _tmp321*_tmp327*_tmp91) - 4132419/400000000*_tmp322
    _tmp188 = (5679/400000)*_tmp2*_tmp322 + _tmp277
    _tmp278 = (3425127/80000000)*m_wrist_3_link + 2763914083/40000000000
    _tmp312 = _tmp230 + _tmp231
    _tmp189 = _tmp278*_tmp312
    _tmp279 = 784500*m_wrist_3_link + 3050111
    _tmp190 = _tmp188 + _tmp189 - 3 / 40000000 * _tmp279 * _tmp2 * _tmp312
    _tmp191 = _tmp166 - 3 / 4000000 * _tmp240 * _tmp19 * _tmp2 + _tmp190
    _tmp280 = _tmp258 + 1182782365727
    _tmp281 = _tmp255*_tmp34 - _tmp280*_tmp39
    _tmp282 = _tmp256 + _tmp280*_tmp34
    _tmp196 = 1 / 5000000000000 * _tmp18 * (_tmp282 * _tmp9 - _tmp19 * _tmp281) + 1 / 5000000000000 * _tmp21 * (_tmp19 * _tmp282 + _tmp281 * _tmp9)
    _tmp197 = -85682365727/5000000000000*_tmp174*_tmp321
    _tmp198 = _tmp189 + _tmp277
    _tmp199 = _tmp166 + _tmp198
    _tmp283 = (83427634273/5000000000000)*_tmp101
    _tmp202 = _tmp161 + _tmp283
    _tmp203 = _tmp202 + 2970117 / 40000000 * m_wrist_3_link * _tmp34
    _tmp204 = _tmp203 - (32563737 / 200000000 * m_wrist_3_link + 822909156993 / 1000000000000)
    _tmp205 = (32181/800000)*m_wrist_3_link*(_tmp21*_tmp34 + _tmp221)
    _tmp206 = -_tmp204 - _tmp205 + 17 / 80000000 * _tmp279 * _tmp21
    _tmp207 = _tmp202 + (5679/400000000)*m_wrist_3_link*(2615*_tmp34 - 631) - 128083755531/500000000000
    _tmp208 = -_tmp205 - _tmp207
    _tmp287 = _tmp254*_tmp276
    _tmp288 = (85682365727/5000000000000)*_tmp91
    _out_0_5 = -_tmp40
    _out_0_7 = -_tmp62
    _out_1_5 = -_tmp70
    _out_1_7 = -_tmp79
    _out_2_2 = 78892963 / 400000000 * m_wrist_3_link + 125069409372853 / 50000000000000 + _tmp162 - 3 / 10000000 * _tmp272 + 3 / 20000000 * _tmp273
    _out_3_3 = 1/200
    _out_4_4 = 1/200
    _out_5_0 = -_tmp40
    _out_5_1 = -_tmp70
    _out_6_6 = 51851887 / 40000000 * _tmp21 - _tmp203 + 1 / 200000000 * m_wrist_3_link * (_tmp271 - 25500 * _tmp21 * _tmp219 + 68688737) + 2559096657903 / 1000000000000
    _out_7_0 = -_tmp62
    _out_7_1 = -_tmp79
    _out_7_7 = -_tmp204
    _out_7_8 = -_tmp207
    _out_8_7 = -_tmp207
    _out_8_8 = 3583449 / 400000000 * m_wrist_3_link + 128083755531 / 500000000000 + -_tmp252 + _tmp283 * (_tmp92 - 1)
    _out_9_9 = _tmp283 + 1182782365727/5000000000000
    _out_10_10 = 85682365727/5000000000000
    return [_tmp0, 0, _tmp41, 0, 0, _out_0_5, _tmp63, _out_0_7, _tmp65, 0, 0, 0, _tmp0, _tmp71, 0, 0, _out_1_5, _tmp80, _out_1_7, _tmp82, 0, 0, _tmp41, _tmp71, _out_2_2, 0, 0, _tmp165, _tmp191, _tmp190, _tmp188, _tmp196, _tmp197, 0, 0, 0, _out_3_3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_4_4, 0, 0, 0, 0, 0, 0, _out_5_0, _out_5_1, _tmp165, 0, 0, _tmp164, _tmp199, _tmp198, _tmp277, _tmp196, _tmp197, _tmp63, _tmp80, _tmp191, 0, 0, _tmp199, _out_6_6, _tmp206, _tmp208, _tmp287, _tmp288, _out_7_0, _out_7_1, _tmp190, 0, 0, _tmp198, _tmp206, _out_7_7, _out_7_8, _tmp287, _tmp288, _tmp65, _tmp82, _tmp188, 0, 0, _tmp277, _tmp208, _out_8_7, _out_8_8, _tmp287, _tmp288, 0, 0, _tmp196, 0, 0, _tmp196, _tmp287, _tmp287, _tmp287, _out_9_9, 0, 0, 0, _tmp197, 0, 0, _tmp197, _tmp288, _tmp288, _tmp288, 0, _out_10_10]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("121d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 11, 11). Operations after CSE: 400.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_mass_matrix_rows, (_q, _p,), (11, 11))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_mass_matrix_rows, (_q[None, :], _p[None, :], ), (11, 11))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _MASS_MATRIX_CONSTANTS[0]
        _MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((11, 11))
    _MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _bias_constants(_p):
    """The terms of bias that read the parameters alone."""
    m_wrist_3_link, _, = _p
    _tmp772 = 300.0*m_wrist_3_link
    _tmp457 = 85000.0*m_wrist_3_link + 870613.0
    _tmp774 = 10.0*_tmp457
    _tmp459 = 218300.0*m_wrist_3_link + 2659342.0
    _tmp782 = 100.0*m_wrist_3_link
    _tmp482 = 1712563500.0*m_wrist_3_link + 2763914083.0
    _tmp483 = 784500.0*m_wrist_3_link + 3050111.0
    _k0 = 3000.0 * _tmp483
    _k1 = 1250.0 * (185555000.0 * m_wrist_3_link + 1599131051.0)
    _k2 = 225000.0 * m_wrist_3_link
    _k3 = 44793112500.0 * m_wrist_3_link
    _k4 = 185632312500.0 * m_wrist_3_link
    _k5 = 75000.0 * m_wrist_3_link
    _k6 = 25000.0 * m_wrist_3_link
    _tmp814 = 3750000.0*_tmp457
    _k7 = -70987500.0 * m_wrist_3_link
    _k8 = 23662500.0 * m_wrist_3_link
    _k9 = 118312500.0 * m_wrist_3_link
    _tmp573 = 300000.0*m_wrist_3_link + 4241800.0
    _k10 = 1893 / 80000000 * m_wrist_3_link
    return (_tmp772, _tmp457, _tmp774, _tmp459, _tmp782, _tmp482, _tmp483, _k0, _k1, _k2, _k3, _k4, _k5, _k6, _tmp814, _k7, _k8, _k9, _tmp573, _k10,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _, _, yaw_dot, _, _, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    m_wrist_3_link, _, = _p
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _tmp772, _tmp457, _tmp774, _tmp459, _tmp782, _tmp482, _tmp483, _k0, _k1, _k2, _k3, _k4, _k5, _k6, _tmp814, _k7, _k8, _k9, _tmp573, _k10, = _c[1]
    _tmp0 = math.sin(wrist_1)
    _tmp1 = math.sin(elbow)
    _tmp2 = math.sin(shoulder_lift)
    _tmp5 = math.sin(yaw)
    _tmp6 = math.sin(shoulder_pan)
    _tmp9 = math.cos(wrist_1)
    _tmp10 = math.cos(shoulder_lift)
    _tmp13 = math.cos(yaw)
    _tmp14 = math.cos(shoulder_pan)
    _tmp17 = math.cos(elbow)
    _tmp758 = _tmp13*_tmp14
    _tmp759 = _tmp5*_tmp6
    _tmp598 = _tmp758 - _tmp759
    _tmp760 = _tmp1*_tmp10
    _tmp761 = _tmp17*_tmp2
    _tmp601 = _tmp760 + _tmp761
    _tmp762 = _tmp1*_tmp2
    _tmp604 = _tmp762 - _tmp10 * _tmp17
    _tmp689 = _tmp0*_tmp604 - _tmp601*_tmp9
    _tmp33 = (wrist_1_dot*wrist_1_dot)
    _tmp763 = _tmp13*_tmp6
    _tmp764 = _tmp14*_tmp5
    _tmp609 = _tmp763 + _tmp764
    _tmp765 = _tmp0*_tmp601
    _tmp766 = _tmp604*_tmp9
    _tmp695 = _tmp765 + _tmp766
    _tmp767 = 631.0*_tmp0
    _tmp614 = _tmp598*_tmp767 - 2615.0*_tmp758 + 2615.0*_tmp759
    _tmp768 = 631.0*_tmp9
    _tmp769 = _tmp10*_tmp768
    _tmp450 = _tmp598 * _tmp769 - _tmp2 * _tmp614
    _tmp770 = _tmp2*_tmp768
    _tmp702 = _tmp10*_tmp614 + _tmp598*_tmp770
    _tmp771 = 3050111.0*_tmp604
    _tmp70 = _tmp598*_tmp771 + _tmp772*(_tmp1*_tmp450 + _tmp17*_tmp702)
    _tmp455 = 2615.0 * _tmp763 - _tmp609 * _tmp767 + 2615.0 * _tmp764
    _tmp456 = _tmp2*_tmp455 + _tmp609*_tmp769
    _tmp621 = _tmp10*_tmp455 - _tmp609*_tmp770
    _tmp773 = 3050111.0*_tmp601
    _tmp86 = _tmp609*_tmp773 + _tmp772*(_tmp1*_tmp621 + _tmp17*_tmp456)
    _tmp88 = (elbow_dot*elbow_dot)
    _tmp775 = _tmp2*_tmp774
    _tmp95 = shoulder_lift_dot*(_tmp609*_tmp775 + _tmp86)
    _tmp101 = _tmp70 - _tmp10 * _tmp598 * _tmp774
    _tmp102 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp107 = _tmp101 + _tmp459*_tmp609
    _tmp109 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp112 = (yaw_dot*yaw_dot)
    _tmp131 = _tmp609*_tmp771 + _tmp772*(_tmp1*_tmp456 - _tmp17*_tmp621)
    _tmp132 = _tmp598 * _tmp773 + _tmp772 * (_tmp17 * _tmp450 - _tmp1 * _tmp702)
    _tmp134 = shoulder_lift_dot*(-_tmp132 - _tmp598*_tmp775)
    _tmp462 = 3050111.0*_tmp17 + 8706130.0
    _tmp466 = _tmp767 - 2615.0
    _tmp776 = _tmp1*_tmp9
    _tmp777 = _tmp17*_tmp466
    _tmp468 = -1893.0*_tmp776 - 3.0*_tmp777 + 8500.0
    _tmp778 = 3050111.0*_tmp762
    _tmp779 = _tmp10*_tmp468
    _tmp780 = _tmp17*_tmp768
    _tmp781 = 3.0*_tmp2
    _tmp135 = _tmp609*(_tmp10*_tmp462 - _tmp778) + _tmp782*(_tmp609*_tmp779 + _tmp781*(-_tmp1*_tmp455 - _tmp609*_tmp780))
    _tmp136 = _tmp135 + _tmp459*_tmp598
    _tmp143 = math.cos(wrist_2)
    _tmp144 = math.sin(wrist_2)
    _tmp150 = math.cos(wrist_3)
    _tmp151 = math.sin(wrist_3)
    _tmp155 = (_tmp150*_tmp150)
    _tmp477 = _tmp155 - 1.0
    _tmp783 = _tmp689*m_wrist_3_link
    _tmp784 = _tmp143*_tmp477
    _tmp785 = _tmp150*_tmp151
    _tmp786 = _tmp689*_tmp785
    _tmp787 = 83427634273.0*_tmp144
    _tmp159 = 51655237500.0*_tmp783 + _tmp787*(_tmp695*_tmp784 - _tmp786)
    _tmp160 = _tmp159 - 70987500000.0*_tmp6*_tmp783
    _tmp788 = 125.0*_tmp604
    _tmp163 = _tmp160 + _tmp788 * (_k0 * _tmp6 - _tmp482)
    _tmp165 = _k1 * _tmp10
    _tmp635 = _tmp1*_tmp466 - _tmp780
    _tmp168 = _tmp14*_tmp459 + _tmp6*(_tmp10*_tmp462 - _tmp778 + _tmp782*(_tmp635*_tmp781 + _tmp779))
    _tmp172 = (_tmp10*_tmp10)
    _tmp184 = (_tmp17*_tmp17)
    _tmp189 = (_tmp9*_tmp9)
    _tmp194 = (_tmp143*_tmp143)
    _tmp789 = 2.0*_tmp184
    _tmp721 = _tmp789 - 1.0
    _tmp790 = 2.0*_tmp172
    _tmp791 = _tmp790 - 1.0
    _tmp491 = 1650065.0*_tmp0 - 3618193.0
    _tmp792 = 83427634273.0*_tmp155
    _tmp495 = _tmp792*(_tmp194 + 1.0)
    _tmp793 = 83427634273.0*_tmp194
    _tmp643 = _tmp793 - _tmp495
    _tmp794 = _k2 * _tmp491
    _tmp497 = _tmp643 - _tmp794 + 1730760784965.0
    _tmp727 = _tmp643 - 1082472444690.0
    _tmp795 = _tmp727 + _k3
    _tmp796 = -_tmp789*_tmp795
    _tmp509 = _tmp795 + _tmp796
    _tmp797 = _tmp10*_tmp2
    _tmp798 = _tmp143*_tmp785
    _tmp799 = 333710537092.0*_tmp798
    _tmp800 = _tmp797*_tmp799
    _tmp510 = _tmp800 - _tmp795
    _tmp801 = _tmp721*_tmp791
    _tmp734 = 4.0*_tmp760*_tmp761 - _tmp801
    _tmp802 = _tmp1*_tmp17
    _tmp803 = _tmp799*_tmp802
    _tmp515 = _tmp803 - _tmp795
    _tmp654 = _tmp796 - _tmp515
    _tmp804 = 83427634273.0*_tmp143
    _tmp805 = _tmp785*_tmp804
    _tmp659 = _tmp721*_tmp805 - _tmp795*_tmp802
    _tmp807 = _tmp0*m_wrist_3_link
    _tmp808 = 4.0*_tmp659*_tmp797
    _tmp809 = 2.0*_tmp189
    _tmp305 = _tmp797 * (_tmp497 * _tmp789 - _tmp643 + 371264625000.0 * _tmp807) - _tmp801 * _tmp805 + _tmp802 * (_tmp497 * _tmp790 - _tmp643 + _tmp794 + _tmp800 - 1730760784965.0) + _tmp809 * (_tmp509 * _tmp797 + _tmp802 * (-_tmp510 - _tmp790 * _tmp795) + _tmp805 * (_tmp721 * _tmp790 - _tmp789 + 1.0)) + _tmp9 * (_tmp0 * (_tmp654 * _tmp791 - _tmp808) - _k4 * _tmp734)
    _tmp810 = 3240742937500.0*_tmp1
    _tmp811 = 5.0*_tmp797
    _tmp306 = _tmp172 * _tmp810 + _tmp305 + _tmp811 * (648148587500.0 * _tmp17 - 346152156993.0) + _k5 * (_tmp797 * (-2681750.0 * _tmp776 - 4250.0 * _tmp777 - 10854579.0) - 4250.0 * _tmp172 * _tmp635)
    _tmp812 = _tmp10*_tmp466
    _tmp313 = 375000.0 * _tmp14 * (3050111.0 * _tmp760 + 3050111.0 * _tmp761 + _tmp772 * (_tmp1 * (-_tmp770 - _tmp812) + _tmp17 * (_tmp769 - _tmp2 * _tmp466)))
    _tmp314 = _tmp306 + _tmp313
    _tmp813 = 2.0*_tmp2
    _tmp317 = _tmp305 + _tmp791 * _tmp810 + _tmp811 * (1296297175000.0 * _tmp17 + 1374927943917.0) + _k6 * (12750.0 * _tmp1 * (5230.0 * _tmp172 - _tmp767 * _tmp791 - 1262.0 * _tmp797 * _tmp9 - 2615.0) + 12750.0 * _tmp17 * (631.0 * _tmp791 * _tmp9 - _tmp812 * _tmp813) + 3561263.0 * _tmp797)
    _tmp318 = _tmp14*_tmp2*_tmp814 + _tmp313 + _tmp317
    _tmp665 = _tmp809 - 1.0
    _tmp529 = 2615.0*_tmp0 - 631.0
    _tmp815 = _k7 * _tmp529
    _tmp816 = _tmp727 - _tmp795*_tmp809
    _tmp531 = -_tmp815 - _tmp816
    _tmp817 = 1700.0*_tmp17
    _tmp533 = _tmp817 - 1569.0
    _tmp818 = _tmp665*_tmp721
    _tmp323 = _tmp1 * (_tmp17 * (_tmp510 * _tmp809 + _tmp531 * _tmp790 + _tmp727 - _tmp800 + _tmp815) + 201131250000.0 * _tmp172 * _tmp807) - _tmp791 * _tmp805 * _tmp818 + _tmp797 * (_tmp531 * _tmp789 + _tmp816 + _k8 * (5.0 * _tmp0 * _tmp533 + 1893.0)) + _tmp9 * (_tmp0 * (_tmp509 - _tmp654 * _tmp790 - _tmp803 + _tmp808) + _k9 * (_tmp172 * (-3138.0 * _tmp184 - _tmp533) + 1569.0 * _tmp184 + _tmp760 * _tmp813 * (1569.0 * _tmp17 + 850.0) - 1569.0))
    _tmp819 = _tmp695*m_wrist_3_link
    _tmp324 = 70987500000.0*_tmp14*_tmp819 + _tmp323
    _tmp536 = _tmp792 + 549677365727.0
    _tmp820 = _tmp477*_tmp793
    _tmp333 = _tmp689 * wrist_2_dot * (_tmp820 - _tmp536)
    _tmp821 = _tmp0*_tmp9
    _tmp822 = _tmp734 * _tmp821 - _tmp665 * (_tmp721 * _tmp797 + _tmp791 * _tmp802)
    _tmp679 = _tmp665*_tmp802 + _tmp721*_tmp821
    _tmp823 = _tmp0*_tmp17*_tmp776
    _tmp757 = 4.0 * _tmp823 - _tmp818
    _tmp824 = _tmp172*_tmp757 + _tmp184*_tmp665 - _tmp189 + 2.0*_tmp679*_tmp797 - 2.0*_tmp823
    _tmp544 = -_tmp824 - 1.0
    _tmp363 = _tmp143 * (_tmp822 - 2.0 * _tmp155 * _tmp822) + _tmp785 * (_tmp194 * _tmp544 - _tmp824)
    _tmp545 = _tmp10*_tmp798 + _tmp155*_tmp2
    _tmp546 = _tmp10*_tmp155 - _tmp2*_tmp798
    _tmp369 = 83427634273.0*_tmp0*(_tmp1*_tmp546 + _tmp17*_tmp545) + 83427634273.0*_tmp9*(_tmp1*_tmp545 - _tmp17*_tmp546)
    _tmp825 = _tmp144*wrist_3_dot
    _tmp371 = _tmp825*(_tmp369 + 1127365727.0*_tmp765 + 1127365727.0*_tmp766)
    _tmp376 = _tmp143*(_tmp155*_tmp544 + _tmp824 + 1.0) + _tmp785*_tmp822
    _tmp548 = elbow_dot + shoulder_lift_dot
    _tmp549 = _tmp548 + wrist_1_dot
    _tmp683 = shoulder_pan_dot + yaw_dot
    _tmp556 = _tmp792 - 84555000000.0
    _tmp826 = (1/2500000000000)*_tmp549
    _tmp827 = 2.0*_tmp683
    _tmp828 = _tmp143*_tmp689
    _tmp829 = 83427634273.0*_tmp785
    _tmp830 = _tmp695*_tmp829
    _tmp831 = 2.0*wrist_3_dot
    _tmp832 = (1/5000000000000)*wrist_2_dot
    _tmp382 = -83427634273 / 2500000000000 * _tmp363 * _tmp683 * wrist_3_dot + _tmp826 * (_tmp333 + _tmp371) + _tmp832 * (_tmp787 * (_tmp786 * wrist_2_dot - _tmp376 * _tmp827) + _tmp831 * (-_tmp556 * _tmp828 - _tmp830))
    _tmp383 = _tmp159 - _tmp482*_tmp788
    _tmp833 = _tmp9*m_wrist_3_link
    _tmp390 = _tmp1 * (3050111.0 - _tmp466 * _tmp772) + 189300.0 * _tmp17 * _tmp833
    _tmp394 = _tmp9 * (_tmp817 + 1569.0) - 1700.0 * _tmp0 * _tmp1
    _tmp560 = _tmp10*_tmp805 + 633105000000.0*_tmp2
    _tmp561 = 83427634273.0 * _tmp143 * _tmp150 * _tmp151 * _tmp2 - 633105000000.0 * _tmp10
    _tmp397 = _tmp0*(_tmp1*_tmp560 + _tmp17*_tmp561) + _tmp689*_tmp820 + _tmp9*(_tmp1*_tmp561 - _tmp17*_tmp560)
    _tmp401 = _tmp369 - 84555000000.0*_tmp765 - 84555000000.0*_tmp766
    _tmp405 = _tmp194 - 1.0
    _tmp834 = _tmp401*_tmp683
    _tmp835 = (1/2500000000000)*wrist_3_dot
    _tmp408 = _tmp832 * (_tmp397 * _tmp827 + 2.0 * _tmp556 * _tmp825 + _tmp804 * (_tmp150 * _tmp151 * wrist_2_dot - 2.0 * _tmp144 * _tmp477 * _tmp549)) + _tmp835 * (_tmp144 * _tmp834 - _tmp405 * _tmp549 * _tmp829)
    _tmp563 = _tmp792 + 1127365727.0
    _tmp421 = -_tmp563*_tmp828 - _tmp830
    _tmp836 = 189300.0*wrist_1_dot
    _tmp837 = _tmp819*_tmp836
    _tmp567 = _tmp95 - _tmp609 * _tmp837
    _tmp838 = 2.0*shoulder_lift_dot
    _tmp570 = _tmp33 + _tmp838*wrist_1_dot
    _tmp577 = _tmp134 + _tmp598*_tmp837
    _tmp581 = _tmp109 + 2.0*shoulder_pan_dot*yaw_dot
    _tmp590 = _tmp838*elbow_dot + _tmp88
    _tmp592 = _tmp33 + 2.0*_tmp548*wrist_1_dot
    _tmp595 = _tmp112 + _tmp581
    _tmp596 = _tmp102 + _tmp570 + _tmp88 + 2.0*elbow_dot*(shoulder_lift_dot + wrist_1_dot)
    _tmp839 = (1/2000000)*_tmp102
    _tmp840 = (1/2000000)*_tmp109
    _tmp841 = (1/1000000)*yaw_dot
    _tmp842 = (1/2000000)*_tmp88
    _tmp843 = _tmp598*_tmp783
    _tmp844 = (1893/20000)*_tmp570
    _tmp845 = (1/1000000)*shoulder_pan_dot
    _tmp846 = (1/2000000)*_tmp112
    _tmp847 = (1/1000000)*elbow_dot
    _tmp848 = _tmp609*_tmp783
    _tmp849 = (1/5000000000000)*_tmp33
    _tmp850 = (1/5000000000000)*_tmp88
    _tmp851 = (3/40000000)*_tmp168
    _tmp852 = (1/2500000000000)*_tmp683*wrist_1_dot
    _tmp853 = (1/5000000000000)*_tmp102
    _tmp854 = _tmp160*wrist_1_dot
    _tmp855 = (1/2500000000000)*shoulder_lift_dot
    _tmp856 = (1/2500000000000)*elbow_dot
    _tmp857 = _tmp159*wrist_1_dot
    _tmp858 = (1/5000000000000)*_tmp112
    _tmp859 = (1/5000000000000)*_tmp581
    _tmp860 = (17/80000000)*_tmp390
    _out_0_0 = _tmp101*_tmp839 + _tmp107*_tmp840 + _tmp567*_tmp841 + _tmp70*_tmp842 - _tmp843*_tmp844 + _tmp845*(_tmp107*yaw_dot + _tmp567) + _tmp846*(_tmp107 - _tmp13*_tmp573) + _tmp847*(_tmp683*_tmp86 + _tmp70*shoulder_lift_dot - _tmp836*_tmp843)
    _out_1_0 = _tmp131 * _tmp842 - _tmp135 * _tmp839 - _tmp136 * _tmp840 + _tmp577 * _tmp841 - _tmp844 * _tmp848 + _tmp845 * (_tmp577 - _tmp136 * yaw_dot) + _tmp846 * (-_tmp136 - _tmp5 * _tmp573) + _tmp847 * (_tmp131 * shoulder_lift_dot - _tmp132 * _tmp683 - _tmp836 * _tmp848)
    _out_2_0 = _tmp160 * _tmp849 + _tmp163 * _tmp850 + _tmp324 * _tmp852 + _tmp382 - _tmp581 * _tmp851 + _tmp853 * (_tmp163 - _tmp10 * _tmp6 * _tmp814 + _tmp165) + _tmp855 * (_tmp854 - _tmp318 * _tmp683) + _tmp856 * (_tmp163 * shoulder_lift_dot - _tmp314 * _tmp683 + _tmp854)
    _out_5_0 = _tmp112 * _tmp851 + _tmp159 * _tmp849 + _tmp323 * _tmp852 + _tmp382 + _tmp383 * _tmp850 + _tmp853 * (_tmp165 + _tmp383) + _tmp855 * (_tmp857 - _tmp317 * _tmp683) + _tmp856 * (_tmp383 * shoulder_lift_dot - _tmp306 * _tmp683 + _tmp857)
    _out_6_0 = _tmp317 * _tmp859 + _tmp318 * _tmp858 - _k10 * _tmp394 * _tmp592 + _tmp408 - _tmp590 * _tmp860
    _out_7_0 = _tmp102*_tmp860 + _tmp306*_tmp859 + _tmp314*_tmp858 + _tmp408 - 2970117/80000000*_tmp592*_tmp833
    _out_8_0 = -_tmp323 * _tmp859 - _tmp324 * _tmp858 + _tmp408 + _k10 * (_tmp102 * _tmp394 + 1569.0 * _tmp590 * _tmp9)
    _out_9_0 = (1/5000000000000)*_tmp144*(83427634273.0*_tmp376*_tmp595 + _tmp549*_tmp563*_tmp831 + 83427634273.0*_tmp596*_tmp784) - _tmp397*_tmp683*_tmp826 + _tmp835*(_tmp421*_tmp683 - 83427634273.0*_tmp785*wrist_2_dot)
    _out_10_0 = 83427634273 / 5000000000000 * _tmp150 * _tmp151 * (_tmp405 * _tmp596 + wrist_2_dot * wrist_2_dot) - _tmp144 * _tmp826 * (_tmp563 * wrist_2_dot + _tmp834) + 83427634273 / 5000000000000 * _tmp363 * _tmp595 - 1 / 2500000000000 * _tmp421 * _tmp683 * wrist_2_dot
    return [_out_0_0, _out_1_0, _out_2_0, 0, 0, _out_5_0, _out_6_0, _out_7_0, _out_8_0, _out_9_0, _out_10_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    _, _, yaw_dot, _, _, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _qd
    m_wrist_3_link, _, = _p
    _tmp0 = np.sin(wrist_1)
    _tmp1 = np.sin(elbow)
    _tmp2 = np.sin(shoulder_lift)
    _tmp5 = np.sin(yaw)
    _tmp6 = np.sin(shoulder_pan)
    _tmp9 = np.cos(wrist_1)
    _tmp10 = np.cos(shoulder_lift)
    _tmp13 = np.cos(yaw)
    _tmp14 = np.cos(shoulder_pan)
    _tmp17 = np.cos(elbow)
    _tmp758 = _tmp13*_tmp14
    _tmp759 = _tmp5*_tmp6
    _tmp598 = _tmp758 - _tmp759
    _tmp760 = _tmp1*_tmp10
    _tmp761 = _tmp17*_tmp2
    _tmp601 = _tmp760 + _tmp761
    _tmp762 = _tmp1*_tmp2
    _tmp604 = _tmp762 - _tmp10 * _tmp17
    _tmp689 = _tmp0*_tmp604 - _tmp601*_tmp9
    _tmp33 = wrist_1_dot**2
    _tmp763 = _tmp13*_tmp6
    _tmp764 = _tmp14*_tmp5
    _tmp609 = _tmp763 + _tmp764
    _tmp765 = _tmp0*_tmp601
    _tmp766 = _tmp604*_tmp9
    _tmp695 = _tmp765 + _tmp766
    _tmp767 = 631*_tmp0
    _tmp614 = _tmp598*_tmp767 - 2615*_tmp758 + 2615*_tmp759
    _tmp768 = 631*_tmp9
    _tmp769 = _tmp10*_tmp768
    _tmp450 = _tmp598 * _tmp769 - _tmp2 * _tmp614
    _tmp770 = _tmp2*_tmp768
    _tmp702 = _tmp10*_tmp614 + _tmp598*_tmp770
    _tmp771 = 3050111*_tmp604
    _tmp772 = 300*m_wrist_3_link
    _tmp70 = _tmp598*_tmp771 + _tmp772*(_tmp1*_tmp450 + _tmp17*_tmp702)
    _tmp455 = 2615 * _tmp763 - _tmp609 * _tmp767 + 2615 * _tmp764
    _tmp456 = _tmp2*_tmp455 + _tmp609*_tmp769
    _tmp621 = _tmp10*_tmp455 - _tmp609*_tmp770
    _tmp773 = 3050111*_tmp601
    _tmp86 = _tmp609*_tmp773 + _tmp772*(_tmp1*_tmp621 + _tmp17*_tmp456)
    _tmp88 = elbow_dot**2
    _tmp457 = 85000*m_wrist_3_link + 870613
    _tmp774 = 10*_tmp457
    _tmp775 = _tmp2*_tmp774
    _tmp95 = shoulder_lift_dot*(_tmp609*_tmp775 + _tmp86)
    _tmp101 = _tmp70 - _tmp10 * _tmp598 * _tmp774
    _tmp102 = shoulder_lift_dot**2
    _tmp459 = 218300*m_wrist_3_link + 2659342
    _tmp107 = _tmp101 + _tmp459*_tmp609
    _tmp109 = shoulder_pan_dot**2
    _tmp112 = yaw_dot**2
    _tmp131 = _tmp609*_tmp771 + _tmp772*(_tmp1*_tmp456 - _tmp17*_tmp621)
    _tmp132 = _tmp598 * _tmp773 + _tmp772 * (_tmp17 * _tmp450 - _tmp1 * _tmp702)
    _tmp134 = shoulder_lift_dot*(-_tmp132 - _tmp598*_tmp775)
    _tmp462 = 3050111*_tmp17 + 8706130
    _tmp466 = _tmp767 - 2615
    _tmp776 = _tmp1*_tmp9
    _tmp777 = _tmp17*_tmp466
    _tmp468 = -1893*_tmp776 - 3*_tmp777 + 8500
    _tmp778 = 3050111*_tmp762
    _tmp779 = _tmp10*_tmp468
    _tmp780 = _tmp17*_tmp768
    _tmp781 = 3*_tmp2
    _tmp782 = 100*m_wrist_3_link
    _tmp135 = _tmp609*(_tmp10*_tmp462 - _tmp778) + _tmp782*(_tmp609*_tmp779 + _tmp781*(-_tmp1*_tmp455 - _tmp609*_tmp780))
    _tmp136 = _tmp135 + _tmp459*_tmp598
    _tmp143 = np.cos(wrist_2)
    _tmp144 = np.sin(wrist_2)
    _tmp150 = np.cos(wrist_3)
    _tmp151 = np.sin(wrist_3)
    _tmp155 = _tmp150**2
    _tmp477 = _tmp155 - 1
    _tmp783 = _tmp689*m_wrist_3_link
    _tmp784 = _tmp143*_tmp477
    _tmp785 = _tmp150*_tmp151
    _tmp786 = _tmp689*_tmp785
    _tmp787 = 83427634273*_tmp144
    _tmp159 = 51655237500*_tmp783 + _tmp787*(_tmp695*_tmp784 - _tmp786)
    _tmp160 = _tmp159 - 70987500000*_tmp6*_tmp783
    _tmp482 = 1712563500*m_wrist_3_link + 2763914083
    _tmp483 = 784500*m_wrist_3_link + 3050111
    _tmp788 = 125*_tmp604
    _tmp163 = _tmp160 + _tmp788 * (3000 * _tmp483 * _tmp6 - _tmp482)
    _tmp165 = 1250 * (185555000 * m_wrist_3_link + 1599131051) * _tmp10
    _tmp635 = _tmp1*_tmp466 - _tmp780
    _tmp168 = _tmp14*_tmp459 + _tmp6*(_tmp10*_tmp462 - _tmp778 + _tmp782*(_tmp635*_tmp781 + _tmp779))
    _tmp172 = _tmp10**2
    _tmp184 = _tmp17**2
    _tmp189 = _tmp9**2
    _tmp194 = _tmp143**2
    _tmp789 = 2*_tmp184
    _tmp721 = _tmp789 - 1
    _tmp790 = 2*_tmp172
    _tmp791 = _tmp790 - 1
    _tmp491 = 1650065*_tmp0 - 3618193
    _tmp792 = 83427634273*_tmp155
    _tmp495 = _tmp792*(_tmp194 + 1)
    _tmp793 = 83427634273*_tmp194
    _tmp643 = _tmp793 - _tmp495
    _tmp794 = 225000 * m_wrist_3_link * _tmp491
    _tmp497 = _tmp643 - _tmp794 + 1730760784965
    _tmp727 = _tmp643 - 1082472444690
    _tmp795 = _tmp727 + 44793112500*m_wrist_3_link
    _tmp796 = -_tmp789*_tmp795
    _tmp509 = _tmp795 + _tmp796
    _tmp797 = _tmp10*_tmp2
    _tmp798 = _tmp143*_tmp785
    _tmp799 = 333710537092*_tmp798
    _tmp800 = _tmp797*_tmp799
    _tmp510 = _tmp800 - _tmp795
    _tmp801 = _tmp721*_tmp791
    _tmp734 = 4*_tmp760*_tmp761 - _tmp801
    _tmp802 = _tmp1*_tmp17
    _tmp803 = _tmp799*_tmp802
    _tmp515 = _tmp803 - _tmp795
    _tmp654 = _tmp796 - _tmp515
    _tmp804 = 83427634273*_tmp143
    _tmp805 = _tmp785*_tmp804
    _tmp659 = _tmp721*_tmp805 - _tmp795*_tmp802
    _tmp807 = _tmp0*m_wrist_3_link
    _tmp808 = 4*_tmp659*_tmp797
    _tmp809 = 2*_tmp189
    _tmp305 = _tmp797 * (_tmp497 * _tmp789 - _tmp643 + 371264625000 * _tmp807) - _tmp801 * _tmp805 + _tmp802 * (_tmp497 * _tmp790 - _tmp643 + _tmp794 + _tmp800 - 1730760784965) + _tmp809 * (_tmp509 * _tmp797 + _tmp802 * (-_tmp510 - _tmp790 * _tmp795) + _tmp805 * (_tmp721 * _tmp790 - _tmp789 + 1)) + _tmp9 * (_tmp0 * (_tmp654 * _tmp791 - _tmp808) - 185632312500 * m_wrist_3_link * _tmp734)
    _tmp810 = 3240742937500*_tmp1
    _tmp811 = 5*_tmp797
    _tmp306 = _tmp172 * _tmp810 + _tmp305 + _tmp811 * (648148587500 * _tmp17 - 346152156993) + 75000 * m_wrist_3_link * (_tmp797 * (-2681750 * _tmp776 - 4250 * _tmp777 - 10854579) - 4250 * _tmp172 * _tmp635)
    _tmp812 = _tmp10*_tmp466
    _tmp313 = 375000 * _tmp14 * (3050111 * _tmp760 + 3050111 * _tmp761 + _tmp772 * (_tmp1 * (-_tmp770 - _tmp812) + _tmp17 * (_tmp769 - _tmp2 * _tmp466)))
    _tmp314 = _tmp306 + _tmp313
    _tmp813 = 2*_tmp2
    _tmp317 = _tmp305 + _tmp791*_tmp810 + _tmp811*(1296297175000*_tmp17 + 1374927943917) + 25000*m_wrist_3_link*(12750*_tmp1*(5230*_tmp172 - _tmp767*_tmp791 - 1262*_tmp797*_tmp9 - 2615) + 12750*_tmp17*(631*_tmp791*_tmp9 - _tmp812*_tmp813) + 3561263*_tmp797)
    _tmp814 = 3750000*_tmp457
    _tmp318 = _tmp14*_tmp2*_tmp814 + _tmp313 + _tmp317
    _tmp665 = _tmp809 - 1
    _tmp529 = 2615*_tmp0 - 631
    _tmp815 = -70987500 * m_wrist_3_link * _tmp529
    _tmp816 = _tmp727 - _tmp795*_tmp809
    _tmp531 = -_tmp815 - _tmp816
    _tmp817 = 1700*_tmp17
    _tmp533 = _tmp817 - 1569
    _tmp818 = _tmp665*_tmp721
    _tmp323 = _tmp1*(_tmp17*(_tmp510*_tmp809 + _tmp531*_tmp790 + _tmp727 - _tmp800 + _tmp815) + 201131250000*_tmp172*_tmp807) - _tmp791*_tmp805*_tmp818 + _tmp797*(_tmp531*_tmp789 + _tmp816 + 23662500*m_wrist_3_link*(5*_tmp0*_tmp533 + 1893)) + _tmp9*(_tmp0*(_tmp509 - _tmp654*_tmp790 - _tmp803 + _tmp808) + 118312500*m_wrist_3_link*(_tmp172*(-3138*_tmp184 - _tmp533) + 1569*_tmp184 + _tmp760*_tmp813*(1569*_tmp17 + 850) - 1569))
    _tmp819 = _tmp695*m_wrist_3_link
    _tmp324 = 70987500000*_tmp14*_tmp819 + _tmp323
    _tmp536 = _tmp792 + 549677365727
    _tmp820 = _tmp477*_tmp793
    _tmp333 = _tmp689 * wrist_2_dot * (_tmp820 - _tmp536)
    _tmp821 = _tmp0*_tmp9
    _tmp822 = _tmp734 * _tmp821 - _tmp665 * (_tmp721 * _tmp797 + _tmp791 * _tmp802)
    _tmp679 = _tmp665*_tmp802 + _tmp721*_tmp821
    _tmp823 = _tmp0*_tmp17*_tmp776
    _tmp757 = 4 * _tmp823 - _tmp818
    _tmp824 = _tmp172*_tmp757 + _tmp184*_tmp665 - _tmp189 + 2*_tmp679*_tmp797 - 2*_tmp823
    _tmp544 = -_tmp824 - 1
    _tmp363 = _tmp143 * (_tmp822 - 2 * _tmp155 * _tmp822) + _tmp785 * (_tmp194 * _tmp544 - _tmp824)
    _tmp545 = _tmp10*_tmp798 + _tmp155*_tmp2
    _tmp546 = _tmp10*_tmp155 - _tmp2*_tmp798
    _tmp369 = 83427634273*_tmp0*(_tmp1*_tmp546 + _tmp17*_tmp545) + 83427634273*_tmp9*(_tmp1*_tmp545 - _tmp17*_tmp546)
    _tmp825 = _tmp144*wrist_3_dot
    _tmp371 = _tmp825*(_tmp369 + 1127365727*_tmp765 + 1127365727*_tmp766)
    _tmp376 = _tmp143*(_tmp155*_tmp544 + _tmp824 + 1) + _tmp785*_tmp822
    _tmp548 = elbow_dot + shoulder_lift_dot
    _tmp549 = _tmp548 + wrist_1_dot
    _tmp683 = shoulder_pan_dot + yaw_dot
    _tmp556 = _tmp792 - 84555000000
    _tmp826 = (1/2500000000000)*_tmp549
    _tmp827 = 2*_tmp683
    _tmp828 = _tmp143*_tmp689
    _tmp829 = 83427634273*_tmp785
    _tmp830 = _tmp695*_tmp829
    _tmp831 = 2*wrist_3_dot
    _tmp832 = (1/5000000000000)*wrist_2_dot
    _tmp382 = -83427634273 / 2500000000000 * _tmp363 * _tmp683 * wrist_3_dot + _tmp826 * (_tmp333 + _tmp371) + _tmp832 * (_tmp787 * (_tmp786 * wrist_2_dot - _tmp376 * _tmp827) + _tmp831 * (-_tmp556 * _tmp828 - _tmp830))
    _tmp383 = _tmp159 - _tmp482*_tmp788
    _tmp833 = _tmp9*m_wrist_3_link
    _tmp390 = _tmp1 * (3050111 - _tmp466 * _tmp772) + 189300 * _tmp17 * _tmp833
    _tmp394 = _tmp9 * (_tmp817 + 1569) - 1700 * _tmp0 * _tmp1
    _tmp560 = _tmp10*_tmp805 + 633105000000*_tmp2
    _tmp561 = 83427634273 * _tmp143 * _tmp150 * _tmp151 * _tmp2 - 633105000000 * _tmp10
    _tmp397 = _tmp0*(_tmp1*_tmp560 + _tmp17*_tmp561) + _tmp689*_tmp820 + _tmp9*(_tmp1*_tmp561 - _tmp17*_tmp560)
    _tmp401 = _tmp369 - 84555000000*_tmp765 - 84555000000*_tmp766
    _tmp405 = _tmp194 - 1
    _tmp834 = _tmp401*_tmp683
    _tmp835 = (1/2500000000000)*wrist_3_dot
    _tmp408 = _tmp832 * (_tmp397 * _tmp827 + 2 * _tmp556 * _tmp825 + _tmp804 * (_tmp150 * _tmp151 * wrist_2_dot - 2 * _tmp144 * _tmp477 * _tmp549)) + _tmp835 * (_tmp144 * _tmp834 - _tmp405 * _tmp549 * _tmp829)
    _tmp563 = _tmp792 + 1127365727
    _tmp421 = -_tmp563*_tmp828 - _tmp830
    _tmp836 = 189300*wrist_1_dot
    _tmp837 = _tmp819*_tmp836
    _tmp567 = _tmp95 - _tmp609 * _tmp837
    _tmp838 = 2*shoulder_lift_dot
    _tmp570 = _tmp33 + _tmp838*wrist_1_dot
    _tmp573 = 300000*m_wrist_3_link + 4241800
    _tmp577 = _tmp134 + _tmp598*_tmp837
    _tmp581 = _tmp109 + 2*shoulder_pan_dot*yaw_dot
    _tmp590 = _tmp838*elbow_dot + _tmp88
    _tmp592 = _tmp33 + 2*_tmp548*wrist_1_dot
    _tmp595 = _tmp112 + _tmp581
    _tmp596 = _tmp102 + _tmp570 + _tmp88 + 2*elbow_dot*(shoulder_lift_dot + wrist_1_dot)
    _tmp839 = (1/2000000)*_tmp102
    _tmp840 = (1/2000000)*_tmp109
    _tmp841 = (1/1000000)*yaw_dot
    _tmp842 = (1/2000000)*_tmp88
    _tmp843 = _tmp598*_tmp783
    _tmp844 = (1893/20000)*_tmp570
    _tmp845 = (1/1000000)*shoulder_pan_dot
    _tmp846 = (1/2000000)*_tmp112
    _tmp847 = (1/1000000)*elbow_dot
    _tmp848 = _tmp609*_tmp783
    _tmp849 = (1/5000000000000)*_tmp33
    _tmp850 = (1/5000000000000)*_tmp88
    _tmp851 = (3/40000000)*_tmp168
    _tmp852 = (1/2500000000000)*_tmp683*wrist_1_dot
    _tmp853 = (1/5000000000000)*_tmp102
    _tmp854 = _tmp160*wrist_1_dot
    _tmp855 = (1/2500000000000)*shoulder_lift_dot
    _tmp856 = (1/2500000000000)*elbow_dot
    _tmp857 = _tmp159*wrist_1_dot
    _tmp858 = (1/5000000000000)*_tmp112
    _tmp859 = (1/5000000000000)*_tmp581
    _tmp860 = (17/80000000)*_tmp390
    _out_0_0 = _tmp101*_tmp839 + _tmp107*_tmp840 + _tmp567*_tmp841 + _tmp70*_tmp842 - _tmp843*_tmp844 + _tmp845*(_tmp107*yaw_dot + _tmp567) + _tmp846*(_tmp107 - _tmp13*_tmp573) + _tmp847*(_tmp683*_tmp86 + _tmp70*shoulder_lift_dot - _tmp836*_tmp843)
    _out_1_0 = _tmp131 * _tmp842 - _tmp135 * _tmp839 - _tmp136 * _tmp840 + _tmp577 * _tmp841 - _tmp844 * _tmp848 + _tmp845 * (_tmp577 - _tmp136 * yaw_dot) + _tmp846 * (-_tmp136 - _tmp5 * _tmp573) + _tmp847 * (_tmp131 * shoulder_lift_dot - _tmp132 * _tmp683 - _tmp836 * _tmp848)
    _out_2_0 = _tmp160 * _tmp849 + _tmp163 * _tmp850 + _tmp324 * _tmp852 + _tmp382 - _tmp581 * _tmp851 + _tmp853 * (_tmp163 - _tmp10 * _tmp6 * _tmp814 + _tmp165) + _tmp855 * (_tmp854 - _tmp318 * _tmp683) + _tmp856 * (_tmp163 * shoulder_lift_dot - _tmp314 * _tmp683 + _tmp854)
    _out_5_0 = _tmp112 * _tmp851 + _tmp159 * _tmp849 + _tmp323 * _tmp852 + _tmp382 + _tmp383 * _tmp850 + _tmp853 * (_tmp165 + _tmp383) + _tmp855 * (_tmp857 - _tmp317 * _tmp683) + _tmp856 * (_tmp383 * shoulder_lift_dot - _tmp306 * _tmp683 + _tmp857)
    _out_6_0 = _tmp317 * _tmp859 + _tmp318 * _tmp858 - 1893 / 80000000 * m_wrist_3_link * _tmp394 * _tmp592 + _tmp408 - _tmp590 * _tmp860
    _out_7_0 = _tmp102*_tmp860 + _tmp306*_tmp859 + _tmp314*_tmp858 + _tmp408 - 2970117/80000000*_tmp592*_tmp833
    _out_8_0 = -_tmp323*_tmp859 - _tmp324*_tmp858 + _tmp408 + (1893/80000000)*m_wrist_3_link*(_tmp102*_tmp394 + 1569*_tmp590*_tmp9)
    _out_9_0 = (1/5000000000000)*_tmp144*(83427634273*_tmp376*_tmp595 + _tmp549*_tmp563*_tmp831 + 83427634273*_tmp596*_tmp784) - _tmp397*_tmp683*_tmp826 + _tmp835*(_tmp421*_tmp683 - 83427634273*_tmp785*wrist_2_dot)
    _out_10_0 = 83427634273 / 5000000000000 * _tmp150 * _tmp151 * (_tmp405 * _tmp596 + wrist_2_dot ** 2) - _tmp144 * _tmp826 * (_tmp563 * wrist_2_dot + _tmp834) + 83427634273 / 5000000000000 * _tmp363 * _tmp595 - 1 / 2500000000000 * _tmp421 * _tmp683 * wrist_2_dot
    return [_out_0_0, _out_1_0, _out_2_0, 0, 0, _out_5_0, _out_6_0, _out_7_0, _out_8_0, _out_9_0, _out_10_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("11d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 11). Operations after CSE: 768.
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
            return _batched(_bias_rows, (_q, _qd, _p,), (11,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (11,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _BIAS_CONSTANTS[0]
        _BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((11,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_3_0 = 1.0
    _out_4_1 = 1.0
    _out_5_2 = 1.0
    _out_6_3 = 1.0
    _out_7_4 = 1.0
    _out_8_5 = 1.0
    _out_9_6 = 1.0
    _out_10_7 = 1.0
    return (_out_3_0, _out_4_1, _out_5_2, _out_6_3, _out_7_4, _out_8_5, _out_9_6, _out_10_7,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_3_0, _out_4_1, _out_5_2, _out_6_3, _out_7_4, _out_8_5, _out_9_6, _out_10_7, = _c[1]
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_0, 0, 0, 0, 0, 0, 0, 0, 0, _out_4_1, 0, 0, 0, 0, 0, 0, 0, 0, _out_5_2, 0, 0, 0, 0, 0, 0, 0, 0, _out_6_3, 0, 0, 0, 0, 0, 0, 0, 0, _out_7_4, 0, 0, 0, 0, 0, 0, 0, 0, _out_8_5, 0, 0, 0, 0, 0, 0, 0, 0, _out_9_6, 0, 0, 0, 0, 0, 0, 0, 0, _out_10_7]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _out_3_0 = 1
    _out_4_1 = 1
    _out_5_2 = 1
    _out_6_3 = 1
    _out_7_4 = 1
    _out_8_5 = 1
    _out_9_6 = 1
    _out_10_7 = 1
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_0, 0, 0, 0, 0, 0, 0, 0, 0, _out_4_1, 0, 0, 0, 0, 0, 0, 0, 0, _out_5_2, 0, 0, 0, 0, 0, 0, 0, 0, _out_6_3, 0, 0, 0, 0, 0, 0, 0, 0, _out_7_4, 0, 0, 0, 0, 0, 0, 0, 0, _out_8_5, 0, 0, 0, 0, 0, 0, 0, 0, _out_9_6, 0, 0, 0, 0, 0, 0, 0, 0, _out_10_7]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("88d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 11, 8). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (11, 8))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (11, 8))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((11, 8))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_matrix_constants(_p):
    """The terms of constraint_matrix that read the parameters alone."""
    _out_0_2 = -23.0
    _out_0_3 = -10.0
    _out_2_2 = 23.0
    _out_2_4 = -10.0
    return (_out_0_2, _out_0_3, _out_2_2, _out_2_4,)


#: (p, _constraint_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_CONSTRAINT_MATRIX_CONSTANTS = [(None, (), None)]


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, _, _, _, _, _, _, = _q
    _c = _CONSTRAINT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CONSTRAINT_MATRIX_CONSTANTS[0] = (_p[:], _constraint_matrix_constants(_p), None)
    _out_0_2, _out_0_3, _out_2_2, _out_2_4, = _c[1]
    _tmp0 = math.cos(yaw)
    _tmp1 = 100.0*_tmp0
    _tmp2 = math.sin(yaw)
    _tmp3 = 100.0*_tmp2
    _out_1_0 = -_tmp2
    return [_tmp1, _tmp3, _out_0_2, _out_0_3, 0, 0, 0, 0, 0, 0, 0, _out_1_0, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp1, _tmp3, _out_2_2, 0, _out_2_4, 0, 0, 0, 0, 0, 0]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, _, _, _, _, _, _, = _q
    _tmp0 = np.cos(yaw)
    _tmp1 = 100*_tmp0
    _tmp2 = np.sin(yaw)
    _tmp3 = 100*_tmp2
    _out_0_2 = -23
    _out_0_3 = -10
    _out_1_0 = -_tmp2
    _out_2_2 = 23
    _out_2_4 = -10
    return [_tmp1, _tmp3, _out_0_2, _out_0_3, 0, 0, 0, 0, 0, 0, 0, _out_1_0, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp1, _tmp3, _out_2_2, 0, _out_2_4, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_MATRIX_PACK = struct.Struct("33d").pack_into


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 3, 11). Operations after CSE: 8.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_matrix_rows, (_q, _p,), (3, 11))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _constraint_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (3, 11))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
        _CONSTRAINT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3, 11))
    _CONSTRAINT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, _, _, _, _, _, _, = _q
    x_dot, y_dot, yaw_dot, left_wheel_dot, right_wheel_dot, _, _, _, _, _, _, = _qd
    _tmp1 = math.cos(yaw)
    _tmp2 = math.sin(yaw)
    _tmp3 = 23.0*yaw_dot
    _tmp4 = 100.0*_tmp1*x_dot + 100.0*_tmp2*y_dot
    _out_0_0 = _tmp4 - _tmp3 - 10.0 * left_wheel_dot
    _out_1_0 = _tmp1*y_dot - _tmp2*x_dot
    _out_2_0 = _tmp3 + _tmp4 - 10.0*right_wheel_dot
    return [_out_0_0, _out_1_0, _out_2_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, _, _, _, _, _, _, = _q
    x_dot, y_dot, yaw_dot, left_wheel_dot, right_wheel_dot, _, _, _, _, _, _, = _qd
    _tmp1 = np.cos(yaw)
    _tmp2 = np.sin(yaw)
    _tmp3 = 23*yaw_dot
    _tmp4 = 100*_tmp1*x_dot + 100*_tmp2*y_dot
    _out_0_0 = _tmp4 - _tmp3 - 10 * left_wheel_dot
    _out_1_0 = _tmp1*y_dot - _tmp2*x_dot
    _out_2_0 = _tmp3 + _tmp4 - 10*right_wheel_dot
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_RESIDUAL_PACK = struct.Struct("3d").pack_into


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 3). Operations after CSE: 17.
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
            return _batched(_constraint_residual_rows, (_q, _qd, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_residual_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (3,))[0]
    _out = _empty((3,))
    _CONSTRAINT_RESIDUAL_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _out_2_0 = -5/23
    _out_2_1 = 5/23
    _out_3_0 = 1.0
    _out_4_1 = 1.0
    _out_5_2 = 1.0
    _out_6_3 = 1.0
    _out_7_4 = 1.0
    _out_8_5 = 1.0
    _out_9_6 = 1.0
    _out_10_7 = 1.0
    return (_out_2_0, _out_2_1, _out_3_0, _out_4_1, _out_5_2, _out_6_3, _out_7_4, _out_8_5, _out_9_6, _out_10_7,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, _, _, _, _, _, _, = _q
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _out_2_0, _out_2_1, _out_3_0, _out_4_1, _out_5_2, _out_6_3, _out_7_4, _out_8_5, _out_9_6, _out_10_7, = _c[1]
    _tmp0 = (1/20)*math.cos(yaw)
    _tmp1 = (1/20)*math.sin(yaw)
    return [_tmp0, _tmp0, 0, 0, 0, 0, 0, 0, _tmp1, _tmp1, 0, 0, 0, 0, 0, 0, _out_2_0, _out_2_1, 0, 0, 0, 0, 0, 0, _out_3_0, 0, 0, 0, 0, 0, 0, 0, 0, _out_4_1, 0, 0, 0, 0, 0, 0, 0, 0, _out_5_2, 0, 0, 0, 0, 0, 0, 0, 0, _out_6_3, 0, 0, 0, 0, 0, 0, 0, 0, _out_7_4, 0, 0, 0, 0, 0, 0, 0, 0, _out_8_5, 0, 0, 0, 0, 0, 0, 0, 0, _out_9_6, 0, 0, 0, 0, 0, 0, 0, 0, _out_10_7]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, _, _, _, _, _, _, = _q
    _tmp0 = (1/20)*np.cos(yaw)
    _tmp1 = (1/20)*np.sin(yaw)
    _out_2_0 = -5/23
    _out_2_1 = 5/23
    _out_3_0 = 1
    _out_4_1 = 1
    _out_5_2 = 1
    _out_6_3 = 1
    _out_7_4 = 1
    _out_8_5 = 1
    _out_9_6 = 1
    _out_10_7 = 1
    return [_tmp0, _tmp0, 0, 0, 0, 0, 0, 0, _tmp1, _tmp1, 0, 0, 0, 0, 0, 0, _out_2_0, _out_2_1, 0, 0, 0, 0, 0, 0, _out_3_0, 0, 0, 0, 0, 0, 0, 0, 0, _out_4_1, 0, 0, 0, 0, 0, 0, 0, 0, _out_5_2, 0, 0, 0, 0, 0, 0, 0, 0, _out_6_3, 0, 0, 0, 0, 0, 0, 0, 0, _out_7_4, 0, 0, 0, 0, 0, 0, 0, 0, _out_8_5, 0, 0, 0, 0, 0, 0, 0, 0, _out_9_6, 0, 0, 0, 0, 0, 0, 0, 0, _out_10_7]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("88d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 11, 8). Operations after CSE: 7.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (11, 8))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (11, 8))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((11, 8))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m_wrist_3_link, _, = _p
    _tmp746 = 100.0*m_wrist_3_link
    _tmp749 = 44793112500.0*m_wrist_3_link
    _k0 = _tmp749 - 1082472444690.0
    _k1 = 92816156250.0 * m_wrist_3_link
    _k2 = 814093425000.0 * m_wrist_3_link + 1730760784965.0
    _k3 = 118312500.0 * m_wrist_3_link
    _tmp763 = 185632312500.0*m_wrist_3_link
    _k4 = 25000.0 * m_wrist_3_link
    _k5 = 3 / 846400000 * m_wrist_3_link
    _k6 = 109150.0 * m_wrist_3_link + 1329671.0
    _k7 = 57732963 / 8464000000 * m_wrist_3_link + 11847539372853 / 1058000000000000
    _k8 = 1 / 1840000000 * m_wrist_3_link
    _tmp600 = 784500.0*m_wrist_3_link + 3050111.0
    _k9 = 3425127 / 368000000 * m_wrist_3_link + 2763914083 / 184000000000
    _k10 = -3 / 184000000 * _tmp600
    _tmp605 = 85000.0*m_wrist_3_link + 870613.0
    _tmp606 = 185555000.0*m_wrist_3_link + 1599131051.0
    _k11 = 200.0 * _tmp605
    _k12 = 37500.0 * m_wrist_3_link
    _k13 = 23662500.0 * m_wrist_3_link
    _k14 = 10.0 * _tmp605
    _k15 = 231943750000.0 * m_wrist_3_link + 1998913813750.0
    _k16 = 3750000.0 * _tmp605
    _k17 = 6549 / 400000000 * m_wrist_3_link
    _k18 = 1 / 4000000000 * _tmp606
    _k19 = 2970117 / 40000000 * m_wrist_3_link
    _k20 = 32563737 / 200000000 * m_wrist_3_link + 822909156993 / 1000000000000
    _k21 = 32181 / 800000 * m_wrist_3_link
    _k22 = 17 / 80000000 * _tmp600
    _k23 = 5679 / 400000000 * m_wrist_3_link
    _k24 = 100052963 / 8464000000 * m_wrist_3_link + 243581279372853 / 1058000000000000
    _k25 = 1 / 8464000000 * m_wrist_3_link
    _k26 = 69892963 / 400000000 * m_wrist_3_link + 4991599270617 / 5000000000000
    _k27 = 1 / 200000000 * m_wrist_3_link
    _k28 = 3583449 / 400000000 * m_wrist_3_link + 128083755531 / 500000000000
    _out_7_7 = 85682365727/5000000000000
    return (_tmp746, _tmp749, _k0, _k1, _k2, _k3, _tmp763, _k4, _k5, _k6, _k7, _k8, _tmp600, _k9, _k10, _tmp605, _tmp606, _k11, _k12, _k13, _k14, _k15, _k16, _k17, _k18, _k19, _k20, _k21, _k22, _k23, _k24, _k25, _k26, _k27, _k28, _out_7_7,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    m_wrist_3_link, _, = _p
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp746, _tmp749, _k0, _k1, _k2, _k3, _tmp763, _k4, _k5, _k6, _k7, _k8, _tmp600, _k9, _k10, _tmp605, _tmp606, _k11, _k12, _k13, _k14, _k15, _k16, _k17, _k18, _k19, _k20, _k21, _k22, _k23, _k24, _k25, _k26, _k27, _k28, _out_7_7, = _c[1]
    _tmp0 = math.cos(elbow)
    _tmp1 = (_tmp0*_tmp0)
    _tmp3 = math.sin(shoulder_pan)
    _tmp5 = math.cos(wrist_2)
    _tmp6 = (_tmp5*_tmp5)
    _tmp8 = math.cos(wrist_1)
    _tmp9 = (_tmp8*_tmp8)
    _tmp11 = math.cos(shoulder_lift)
    _tmp12 = (_tmp11*_tmp11)
    _tmp20 = math.cos(wrist_3)
    _tmp21 = (_tmp20*_tmp20)
    _tmp27 = math.sin(wrist_1)
    _tmp32 = math.cos(shoulder_pan)
    _tmp50 = math.sin(shoulder_lift)
    _tmp51 = math.sin(elbow)
    _tmp131 = math.sin(wrist_3)
    _tmp743 = 631.0*_tmp27
    _tmp520 = _tmp743 - 2615.0
    _tmp744 = _tmp0*_tmp520
    _tmp745 = _tmp51*_tmp8
    _tmp619 = 3.0*_tmp744 + 1893.0*_tmp745 - 8500.0
    _tmp525 = 3050111.0*_tmp0 + 8706130.0
    _tmp685 = _tmp525 - _tmp619*_tmp746
    _tmp747 = 2.0*_tmp9
    _tmp528 = _tmp747 - 1.0
    _tmp534 = 1700.0*_tmp0 + 3138.0*_tmp1 - 1569.0
    _tmp748 = 83427634273.0*_tmp21
    _tmp539 = _tmp748*(_tmp6 + 1.0)
    _tmp623 = _tmp539 - 83427634273.0*_tmp6
    _tmp541 = _tmp623 - _k0
    _tmp750 = _tmp131*_tmp20
    _tmp751 = _tmp750*_tmp8
    _tmp752 = 83427634273.0*_tmp5
    _tmp753 = _tmp751*_tmp752
    _tmp547 = 4.0 * _tmp27 * (_tmp753 + _k1)
    _tmp694 = _tmp541*_tmp747 - _tmp623
    _tmp755 = _k2 + -_tmp547 + _tmp694
    _tmp756 = 2.0*_tmp1
    _tmp634 = 1.0 - _tmp756
    _tmp757 = _tmp750*_tmp752
    _tmp758 = _tmp528*_tmp757
    _tmp759 = _tmp520*m_wrist_3_link
    _tmp760 = 318750000.0*_tmp759
    _tmp761 = _k3 * _tmp534
    _tmp762 = _tmp27*_tmp541
    _tmp550 = _tmp50 * (_tmp51 * (_tmp760 - _tmp0 * _tmp755 - 3240742937500.0) + _tmp634 * _tmp758 + _tmp8 * (_tmp634 * _tmp762 - _tmp761))
    _tmp639 = 300.0*_tmp759 - 3050111.0
    _tmp641 = _tmp762 + _tmp763
    _tmp704 = _tmp641*_tmp8 + _tmp758
    _tmp764 = 16090500.0*_tmp745
    _tmp564 = 14850585.0*_tmp27 - _tmp764 + 3561263.0
    _tmp765 = _k4 * _tmp564
    _tmp766 = _tmp27*_tmp750
    _tmp767 = _tmp5*_tmp766*_tmp8
    _tmp768 = 333710537092.0*_tmp767
    _tmp769 = _tmp51*_tmp704
    _tmp770 = 159375000.0*_tmp759 + _tmp769 - 1620371468750.0
    _tmp771 = 4.0*_tmp0
    _tmp569 = _tmp12 * (_tmp755 * _tmp756 - _tmp694 + _tmp765 + _tmp768 - _tmp770 * _tmp771 + 6874639719585.0)
    _tmp571 = _tmp21 - 1.0
    _tmp772 = -_tmp1*_tmp755
    _tmp773 = _tmp541*_tmp9
    _tmp774 = _tmp571*_tmp6
    _tmp775 = _tmp32*_tmp685
    _tmp776 = _tmp0*_tmp704
    _tmp777 = _tmp32*_tmp50*_tmp639
    _tmp574 = (1/52900000000000)*_tmp11*(_tmp550 + 375000.0*_tmp775) - 3989013/211600000*_tmp3 + (1/52900000000000)*_tmp51*(_tmp776 + 375000.0*_tmp777) + (1/105800000000000)*_tmp569 - 83427634273/52900000000000*_tmp767 + (1/105800000000000)*_tmp772 + (1/105800000000000)*_tmp773 - 83427634273/105800000000000*_tmp774
    _tmp778 = _tmp50*_tmp8
    _tmp779 = _tmp0*_tmp32*_tmp778
    _tmp215 = _tmp574 - _k5 * (990039.0 * _tmp27 + 436600.0 * _tmp3 + 378600.0 * _tmp779)
    _tmp575 = _tmp32 * _k6
    _tmp576 = _tmp3 * (_tmp11 * _tmp525 - 3050111.0 * _tmp50 * _tmp51 + _tmp746 * (3.0 * _tmp50 * (_tmp51 * _tmp520 - 631.0 * _tmp0 * _tmp8) - _tmp11 * _tmp619))
    _tmp224 = (1/46000000)*_tmp575 + (1/92000000)*_tmp576
    _tmp225 = -_tmp215 - _k7
    _tmp359 = (1/20000000)*_tmp575 + (1/40000000)*_tmp576
    _tmp780 = 29701170.0*_tmp27
    _tmp581 = 6549000.0*_tmp3 + 5679000.0*_tmp779 + _tmp780 - 69892963.0
    _tmp781 = (3989013/92000000)*_tmp3
    _tmp783 = (1/23000000000000)*_tmp773
    _tmp784 = (83427634273/23000000000000)*_tmp774
    _tmp785 = _k8 * _tmp581
    _tmp786 = (83427634273/11500000000000)*_tmp767
    _tmp787 = _tmp776 + 187500.0*_tmp777
    _tmp788 = (1/11500000000000)*_tmp51
    _tmp789 = 187500.0*_tmp775
    _tmp790 = (1/11500000000000)*_tmp11
    _tmp360 = 1 / 23000000000000 * _tmp1 * _tmp755 + 1 / 23000000000000 * _tmp12 * (_tmp694 - _tmp755 * _tmp756 - _tmp765 - _tmp768 + _tmp770 * _tmp771 - 6874639719585.0) - _tmp359 + _tmp781 - _tmp783 + _tmp784 + _tmp785 + _tmp786 - _tmp787 * _tmp788 + _tmp790 * (_tmp50 * (_tmp51 * (_tmp0 * _tmp755 - _tmp760 + 3240742937500.0) + _tmp757 * (_tmp528 * _tmp756 - _tmp747 + 1.0) + _tmp8 * (_tmp27 * (_k0 + _tmp541 * _tmp756 - _tmp623) + _tmp761)) - _tmp789) - 4991599270617 / 23000000000000
    _tmp791 = _tmp11*_tmp8
    _tmp667 = _tmp791 - _tmp27 * _tmp50
    _tmp668 = _tmp11*_tmp27 + _tmp778
    _tmp731 = _tmp0*_tmp667 - _tmp51*_tmp668
    _tmp377 = math.sin(wrist_2)
    _tmp596 = 3000.0*_tmp3 - 2183.0
    _tmp732 = _tmp0*_tmp668 + _tmp51*_tmp667
    _tmp792 = _tmp5*_tmp571
    _tmp599 = _tmp377*(-_tmp731*_tmp750 - _tmp732*_tmp792)
    _tmp793 = _tmp731*m_wrist_3_link
    _tmp406 = -1893/1840000000*_tmp596*_tmp793 + (83427634273/23000000000000)*_tmp599
    _tmp794 = (1893/400000)*_tmp32*_tmp793
    _tmp407 = _tmp406 + _tmp794
    _tmp795 = _tmp0*_tmp50
    _tmp796 = _tmp11*_tmp51
    _tmp676 = _tmp795 + _tmp796
    _tmp604 = _k9 + _k10 * _tmp3
    _tmp797 = _tmp32*_tmp600
    _tmp798 = (1/40000000)*_tmp676
    _tmp427 = _tmp407 + _tmp798*(40000000.0*_tmp604 + _tmp797)
    _tmp429 = 1 / 18400000000 * _tmp50 * (_k11 * (15.0 * _tmp3 - 23.0 * _tmp32) - _tmp606) - _tmp427
    _tmp607 = _tmp748 + 1182782365727.0
    _tmp608 = _tmp27*_tmp607 + _tmp753
    _tmp610 = _tmp752 * _tmp766 - _tmp607 * _tmp8
    _tmp611 = _tmp51*(_tmp11*_tmp608 - _tmp50*_tmp610)
    _tmp612 = _tmp0*(_tmp11*_tmp610 + _tmp50*_tmp608)
    _tmp435 = (1/23000000000000)*_tmp611 + (1/23000000000000)*_tmp612
    _tmp440 = 1 / 23000000000000 * _tmp569 - _tmp359 + 1 / 23000000000000 * _tmp772 - _tmp781 + _tmp783 - _tmp784 - _tmp785 - _tmp786 + _tmp787 * _tmp788 + _tmp790 * (_tmp550 + _tmp789) + 4991599270617 / 23000000000000
    _tmp799 = 83427634273.0*_tmp377
    _tmp615 = _tmp799 * (_tmp766 - _tmp792 * _tmp8) - 1143791625000.0 * _tmp3 + _k12 * (_tmp596 * _tmp743 - 7845000.0 * _tmp3 + 5708545.0) + 345489260375.0
    _tmp680 = _tmp27*_tmp792 + _tmp751
    _tmp742 = _k13 * _tmp596 * _tmp8 + _tmp680 * _tmp799
    _tmp441 = 1 / 23000000000000 * _tmp11 * (_tmp51 * _tmp615 - _tmp0 * _tmp742) - 1 / 40000000 * _tmp32 * (_k14 * _tmp50 + _tmp600 * _tmp676 + 189300.0 * _tmp793) + 1 / 23000000000000 * _tmp50 * (_k15 + _tmp0 * _tmp615 - _k16 * _tmp3 + _tmp51 * _tmp742)
    _tmp442 = _tmp406 - _tmp794
    _tmp443 = _tmp442 + _tmp798*(40000000.0*_tmp604 - _tmp797)
    _tmp800 = (83427634273/5000000000000)*_tmp599
    _tmp499 = 2763914083 / 40000000000 * _tmp795 + 2763914083 / 40000000000 * _tmp796 + _tmp800 + _k17 * (_tmp0 * (631.0 * _tmp791 - _tmp50 * _tmp520) + _tmp51 * (-_tmp11 * _tmp520 - 631.0 * _tmp778))
    _tmp500 = _tmp499 + _k18 * _tmp50
    _tmp501 = (4132419/400000000)*_tmp793 + _tmp800
    _tmp506 = (1/5000000000000)*_tmp611 + (1/5000000000000)*_tmp612
    _tmp801 = (83427634273/5000000000000)*_tmp21
    _tmp802 = (83427634273/5000000000000)*_tmp6
    _tmp803 = -_tmp571*_tmp802
    _tmp508 = _tmp801 + _tmp803
    _tmp509 = _k19 * _tmp27 + _tmp508
    _tmp510 = _tmp509 - _k20
    _tmp511 = _k21 * (_tmp0 * _tmp27 + _tmp745)
    _tmp512 = _k22 * _tmp0 - _tmp510 - _tmp511
    _tmp513 = _tmp508 + _k23 * (2615.0 * _tmp27 - 631.0) - 128083755531 / 500000000000
    _tmp514 = -_tmp511 - _tmp513
    _tmp808 = _tmp377*_tmp732
    _tmp809 = (3725320249/1000000000000)*_tmp808
    _tmp811 = -85682365727/5000000000000*_tmp808
    _tmp812 = (83427634273/5000000000000)*_tmp377*_tmp750
    _tmp813 = (85682365727/5000000000000)*_tmp5
    _out_0_0 = _k24 + _tmp215 + _tmp224
    _out_0_4 = -_tmp427
    _out_0_5 = -_tmp407
    _out_0_6 = -_tmp435
    _out_1_1 = _tmp574 - _tmp224 + _k25 * (-13098000.0 * _tmp3 - 11358000.0 * _tmp779 - _tmp780 + 100052963.0) + 243581279372853 / 1058000000000000
    _out_1_7 = -_tmp809
    _out_2_2 = _k26 + 1 / 2500000000000 * _tmp0 * _tmp769 + 1 / 2500000000000 * _tmp11 * _tmp550 - 1 / 2500000000000 * _tmp27 * (_tmp753 + _tmp763) + 1 / 5000000000000 * _tmp569 + 1 / 5000000000000 * _tmp772 + 1 / 5000000000000 * _tmp773 + _tmp803
    _out_3_3 = 51851887 / 40000000 * _tmp0 - _tmp509 + _k27 * (-25500.0 * _tmp744 - _tmp764 + 68688737.0) + 2559096657903 / 1000000000000
    _out_4_0 = -_tmp427
    _out_4_4 = -_tmp510
    _out_4_5 = -_tmp513
    _out_5_0 = -_tmp407
    _out_5_4 = -_tmp513
    _out_5_5 = _k28 + _tmp801 * (_tmp6 - 1.0) - _tmp802
    _out_6_0 = -_tmp435
    _out_6_6 = _tmp801 + 1182782365727/5000000000000
    _out_7_1 = -_tmp809
    return [_out_0_0, _tmp225, _tmp360, _tmp429, _out_0_4, _out_0_5, _out_0_6, _tmp809, _tmp225, _out_1_1, _tmp440, _tmp441, _tmp443, _tmp442, _tmp435, _out_1_7, _tmp360, _tmp440, _out_2_2, _tmp500, _tmp499, _tmp501, _tmp506, _tmp811, _tmp429, _tmp441, _tmp500, _out_3_3, _tmp512, _tmp514, _tmp812, _tmp813, _out_4_0, _tmp443, _tmp499, _tmp512, _out_4_4, _out_4_5, _tmp812, _tmp813, _out_5_0, _tmp442, _tmp501, _tmp514, _out_5_4, _out_5_5, _tmp812, _tmp813, _out_6_0, _tmp435, _tmp506, _tmp812, _tmp812, _tmp812, _out_6_6, 0, _tmp809, _out_7_1, _tmp811, _tmp813, _tmp813, _tmp813, 0, _out_7_7]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    m_wrist_3_link, _, = _p
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp3 = np.sin(shoulder_pan)
    _tmp5 = np.cos(wrist_2)
    _tmp6 = _tmp5**2
    _tmp8 = np.cos(wrist_1)
    _tmp9 = _tmp8**2
    _tmp11 = np.cos(shoulder_lift)
    _tmp12 = _tmp11**2
    _tmp20 = np.cos(wrist_3)
    _tmp21 = _tmp20**2
    _tmp27 = np.sin(wrist_1)
    _tmp32 = np.cos(shoulder_pan)
    _tmp50 = np.sin(shoulder_lift)
    _tmp51 = np.sin(elbow)
    _tmp131 = np.sin(wrist_3)
    _tmp743 = 631*_tmp27
    _tmp520 = _tmp743 - 2615
    _tmp744 = _tmp0*_tmp520
    _tmp745 = _tmp51*_tmp8
    _tmp619 = 3*_tmp744 + 1893*_tmp745 - 8500
    _tmp525 = 3050111*_tmp0 + 8706130
    _tmp746 = 100*m_wrist_3_link
    _tmp685 = _tmp525 - _tmp619*_tmp746
    _tmp747 = 2*_tmp9
    _tmp528 = _tmp747 - 1
    _tmp534 = 1700*_tmp0 + 3138*_tmp1 - 1569
    _tmp748 = 83427634273*_tmp21
    _tmp539 = _tmp748*(_tmp6 + 1)
    _tmp623 = _tmp539 - 83427634273*_tmp6
    _tmp749 = 44793112500*m_wrist_3_link
    _tmp541 = _tmp623 - (_tmp749 - 1082472444690)
    _tmp750 = _tmp131*_tmp20
    _tmp751 = _tmp750*_tmp8
    _tmp752 = 83427634273*_tmp5
    _tmp753 = _tmp751*_tmp752
    _tmp547 = 4*_tmp27*(_tmp753 + 92816156250*m_wrist_3_link)
    _tmp694 = _tmp541*_tmp747 - _tmp623
    _tmp755 = 814093425000 * m_wrist_3_link + 1730760784965 + -_tmp547 + _tmp694
    _tmp756 = 2*_tmp1
    _tmp634 = 1 - _tmp756
    _tmp757 = _tmp750*_tmp752
    _tmp758 = _tmp528*_tmp757
    _tmp759 = _tmp520*m_wrist_3_link
    _tmp760 = 318750000*_tmp759
    _tmp761 = 118312500 * m_wrist_3_link * _tmp534
    _tmp762 = _tmp27*_tmp541
    _tmp550 = _tmp50 * (_tmp51 * (_tmp760 - _tmp0 * _tmp755 - 3240742937500) + _tmp634 * _tmp758 + _tmp8 * (_tmp634 * _tmp762 - _tmp761))
    _tmp639 = 300*_tmp759 - 3050111
    _tmp763 = 185632312500*m_wrist_3_link
    _tmp641 = _tmp762 + _tmp763
    _tmp704 = _tmp641*_tmp8 + _tmp758
    _tmp764 = 16090500*_tmp745
    _tmp564 = 14850585*_tmp27 - _tmp764 + 3561263
    _tmp765 = 25000 * m_wrist_3_link * _tmp564
    _tmp766 = _tmp27*_tmp750
    _tmp767 = _tmp5*_tmp766*_tmp8
    _tmp768 = 333710537092*_tmp767
    _tmp769 = _tmp51*_tmp704
    _tmp770 = 159375000*_tmp759 + _tmp769 - 1620371468750
    _tmp771 = 4*_tmp0
    _tmp569 = _tmp12 * (_tmp755 * _tmp756 - _tmp694 + _tmp765 + _tmp768 - _tmp770 * _tmp771 + 6874639719585)
    _tmp571 = _tmp21 - 1
    _tmp772 = -_tmp1*_tmp755
    _tmp773 = _tmp541*_tmp9
    _tmp774 = _tmp571*_tmp6
    _tmp775 = _tmp32*_tmp685
    _tmp776 = _tmp0*_tmp704
    _tmp777 = _tmp32*_tmp50*_tmp639
    _tmp574 = (1/52900000000000)*_tmp11*(_tmp550 + 375000*_tmp775) - 3989013/211600000*_tmp3 + (1/52900000000000)*_tmp51*(_tmp776 + 375000*_tmp777) + (1/105800000000000)*_tmp569 - 83427634273/52900000000000*_tmp767 + (1/105800000000000)*_tmp772 + (1/105800000000000)*_tmp773 - 83427634273/105800000000000*_tmp774
    _tmp778 = _tmp50*_tmp8
    _tmp779 = _tmp0*_tmp32*_tmp778
    _tmp215 = _tmp574 - 3/846400000*m_wrist_3_link*(990039*_tmp27 + 436600*_tmp3 + 378600*_tmp779)
    _tmp575 = _tmp32*(109150*m_wrist_3_link + 1329671)
    _tmp576 = _tmp3 * (_tmp11 * _tmp525 - 3050111 * _tmp50 * _tmp51 + _tmp746 * (3 * _tmp50 * (_tmp51 * _tmp520 - 631 * _tmp0 * _tmp8) - _tmp11 * _tmp619))
    _tmp224 = (1/46000000)*_tmp575 + (1/92000000)*_tmp576
    _tmp225 = -_tmp215 - (57732963 / 8464000000 * m_wrist_3_link + 11847539372853 / 1058000000000000)
    _tmp359 = (1/20000000)*_tmp575 + (1/40000000)*_tmp576
    _tmp780 = 29701170*_tmp27
    _tmp581 = 6549000*_tmp3 + 5679000*_tmp779 + _tmp780 - 69892963
    _tmp781 = (3989013/92000000)*_tmp3
    _tmp783 = (1/23000000000000)*_tmp773
    _tmp784 = (83427634273/23000000000000)*_tmp774
    _tmp785 = 1 / 1840000000 * m_wrist_3_link * _tmp581
    _tmp786 = (83427634273/11500000000000)*_tmp767
    _tmp787 = _tmp776 + 187500*_tmp777
    _tmp788 = (1/11500000000000)*_tmp51
    _tmp789 = 187500*_tmp775
    _tmp790 = (1/11500000000000)*_tmp11
    _tmp360 = 1 / 23000000000000 * _tmp1 * _tmp755 + 1 / 23000000000000 * _tmp12 * (_tmp694 - _tmp755 * _tmp756 - _tmp765 - _tmp768 + _tmp770 * _tmp771 - 6874639719585) - _tmp359 + _tmp781 - _tmp783 + _tmp784 + _tmp785 + _tmp786 - _tmp787 * _tmp788 + _tmp790 * (_tmp50 * (_tmp51 * (_tmp0 * _tmp755 - _tmp760 + 3240742937500) + _tmp757 * (_tmp528 * _tmp756 - _tmp747 + 1) + _tmp8 * (_tmp27 * (_tmp749 - 1082472444690 + _tmp541 * _tmp756 - _tmp623) + _tmp761)) - _tmp789) - 4991599270617 / 23000000000000
    _tmp791 = _tmp11*_tmp8
    _tmp667 = _tmp791 - _tmp27 * _tmp50
    _tmp668 = _tmp11*_tmp27 + _tmp778
    _tmp731 = _tmp0*_tmp667 - _tmp51*_tmp668
    _tmp377 = np.sin(wrist_2)
    _tmp596 = 3000*_tmp3 - 2183
    _tmp732 = _tmp0*_tmp668 + _tmp51*_tmp667
    _tmp792 = _tmp5*_tmp571
    _tmp599 = _tmp377*(-_tmp731*_tmp750 - _tmp732*_tmp792)
    _tmp793 = _tmp731*m_wrist_3_link
    _tmp406 = -1893/1840000000*_tmp596*_tmp793 + (83427634273/23000000000000)*_tmp599
    _tmp794 = (1893/400000)*_tmp32*_tmp793
    _tmp407 = _tmp406 + _tmp794
    _tmp600 = 784500*m_wrist_3_link + 3050111
    _tmp795 = _tmp0*_tmp50
    _tmp796 = _tmp11*_tmp51
    _tmp676 = _tmp795 + _tmp796
    _tmp604 = 3425127 / 368000000 * m_wrist_3_link + 2763914083 / 184000000000 + -3 / 184000000 * _tmp600 * _tmp3
    _tmp797 = _tmp32*_tmp600
    _tmp798 = (1/40000000)*_tmp676
    _tmp427 = _tmp407 + _tmp798*(40000000*_tmp604 + _tmp797)
    _tmp605 = 85000*m_wrist_3_link + 870613
    _tmp606 = 185555000*m_wrist_3_link + 1599131051
    _tmp429 = 1 / 18400000000 * _tmp50 * (200 * _tmp605 * (15 * _tmp3 - 23 * _tmp32) - _tmp606) - _tmp427
    _tmp607 = _tmp748 + 1182782365727
    _tmp608 = _tmp27*_tmp607 + _tmp753
    _tmp610 = _tmp752 * _tmp766 - _tmp607 * _tmp8
    _tmp611 = _tmp51*(_tmp11*_tmp608 - _tmp50*_tmp610)
    _tmp612 = _tmp0*(_tmp11*_tmp610 + _tmp50*_tmp608)
    _tmp435 = (1/23000000000000)*_tmp611 + (1/23000000000000)*_tmp612
    _tmp440 = 1 / 23000000000000 * _tmp569 - _tmp359 + 1 / 23000000000000 * _tmp772 - _tmp781 + _tmp783 - _tmp784 - _tmp785 - _tmp786 + _tmp787 * _tmp788 + _tmp790 * (_tmp550 + _tmp789) + 4991599270617 / 23000000000000
    _tmp799 = 83427634273*_tmp377
    _tmp615 = _tmp799 * (_tmp766 - _tmp792 * _tmp8) - 1143791625000 * _tmp3 + 37500 * m_wrist_3_link * (_tmp596 * _tmp743 - 7845000 * _tmp3 + 5708545) + 345489260375
    _tmp680 = _tmp27*_tmp792 + _tmp751
    _tmp742 = 23662500 * m_wrist_3_link * _tmp596 * _tmp8 + _tmp680 * _tmp799
    _tmp441 = 1 / 23000000000000 * _tmp11 * (_tmp51 * _tmp615 - _tmp0 * _tmp742) - 1 / 40000000 * _tmp32 * (10 * _tmp605 * _tmp50 + _tmp600 * _tmp676 + 189300 * _tmp793) + 1 / 23000000000000 * _tmp50 * (231943750000 * m_wrist_3_link + 1998913813750 + _tmp0 * _tmp615 - 3750000 * _tmp605 * _tmp3 + _tmp51 * _tmp742)
    _tmp442 = _tmp406 - _tmp794
    _tmp443 = _tmp442 + _tmp798*(40000000*_tmp604 - _tmp797)
    _tmp800 = (83427634273/5000000000000)*_tmp599
    _tmp499 = 2763914083 / 40000000000 * _tmp795 + 2763914083 / 40000000000 * _tmp796 + _tmp800 + 6549 / 400000000 * m_wrist_3_link * (_tmp0 * (631 * _tmp791 - _tmp50 * _tmp520) + _tmp51 * (-_tmp11 * _tmp520 - 631 * _tmp778))
    _tmp500 = _tmp499 + 1 / 4000000000 * _tmp606 * _tmp50
    _tmp501 = (4132419/400000000)*_tmp793 + _tmp800
    _tmp506 = (1/5000000000000)*_tmp611 + (1/5000000000000)*_tmp612
    _tmp801 = (83427634273/5000000000000)*_tmp21
    _tmp802 = (83427634273/5000000000000)*_tmp6
    _tmp803 = -_tmp571*_tmp802
    _tmp508 = _tmp801 + _tmp803
    _tmp509 = 2970117 / 40000000 * m_wrist_3_link * _tmp27 + _tmp508
    _tmp510 = _tmp509 - (32563737 / 200000000 * m_wrist_3_link + 822909156993 / 1000000000000)
    _tmp511 = (32181/800000)*m_wrist_3_link*(_tmp0*_tmp27 + _tmp745)
    _tmp512 = 17 / 80000000 * _tmp600 * _tmp0 - _tmp510 - _tmp511
    _tmp513 = _tmp508 + (5679/400000000)*m_wrist_3_link*(2615*_tmp27 - 631) - 128083755531/500000000000
    _tmp514 = -_tmp511 - _tmp513
    _tmp808 = _tmp377*_tmp732
    _tmp809 = (3725320249/1000000000000)*_tmp808
    _tmp811 = -85682365727/5000000000000*_tmp808
    _tmp812 = (83427634273/5000000000000)*_tmp377*_tmp750
    _tmp813 = (85682365727/5000000000000)*_tmp5
    _out_0_0 = 100052963 / 8464000000 * m_wrist_3_link + 243581279372853 / 1058000000000000 + _tmp215 + _tmp224
    _out_0_4 = -_tmp427
    _out_0_5 = -_tmp407
    _out_0_6 = -_tmp435
    _out_1_1 = _tmp574 - _tmp224 + 1 / 8464000000 * m_wrist_3_link * (-13098000 * _tmp3 - 11358000 * _tmp779 - _tmp780 + 100052963) + 243581279372853 / 1058000000000000
    _out_1_7 = -_tmp809
    _out_2_2 = 69892963 / 400000000 * m_wrist_3_link + 4991599270617 / 5000000000000 + 1 / 2500000000000 * _tmp0 * _tmp769 + 1 / 2500000000000 * _tmp11 * _tmp550 - 1 / 2500000000000 * _tmp27 * (_tmp753 + _tmp763) + 1 / 5000000000000 * _tmp569 + 1 / 5000000000000 * _tmp772 + 1 / 5000000000000 * _tmp773 + _tmp803
    _out_3_3 = (51851887/40000000)*_tmp0 - _tmp509 + (1/200000000)*m_wrist_3_link*(-25500*_tmp744 - _tmp764 + 68688737) + 2559096657903/1000000000000
    _out_4_0 = -_tmp427
    _out_4_4 = -_tmp510
    _out_4_5 = -_tmp513
    _out_5_0 = -_tmp407
    _out_5_4 = -_tmp513
    _out_5_5 = 3583449 / 400000000 * m_wrist_3_link + 128083755531 / 500000000000 + _tmp801 * (_tmp6 - 1) - _tmp802
    _out_6_0 = -_tmp435
    _out_6_6 = _tmp801 + 1182782365727/5000000000000
    _out_7_1 = -_tmp809
    _out_7_7 = 85682365727/5000000000000
    return [_out_0_0, _tmp225, _tmp360, _tmp429, _out_0_4, _out_0_5, _out_0_6, _tmp809, _tmp225, _out_1_1, _tmp440, _tmp441, _tmp443, _tmp442, _tmp435, _out_1_7, _tmp360, _tmp440, _out_2_2, _tmp500, _tmp499, _tmp501, _tmp506, _tmp811, _tmp429, _tmp441, _tmp500, _out_3_3, _tmp512, _tmp514, _tmp812, _tmp813, _out_4_0, _tmp443, _tmp499, _tmp512, _out_4_4, _out_4_5, _tmp812, _tmp813, _out_5_0, _tmp442, _tmp501, _tmp514, _out_5_4, _out_5_5, _tmp812, _tmp813, _out_6_0, _tmp435, _tmp506, _tmp812, _tmp812, _tmp812, _out_6_6, 0, _tmp809, _out_7_1, _tmp811, _tmp813, _tmp813, _tmp813, 0, _out_7_7]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("64d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 8, 8). Operations after CSE: 541.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (8, 8))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (8, 8))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((8, 8))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    m_wrist_3_link, _, = _p
    _tmp505 = 109150.0*m_wrist_3_link + 1329671.0
    _k0 = 100.0 * m_wrist_3_link
    _k1 = 300000.0 * m_wrist_3_link + 4241800.0
    _tmp550 = 784500.0*m_wrist_3_link + 3050111.0
    _tmp552 = 1712563500.0*m_wrist_3_link + 2763914083.0
    _k2 = 1250.0 * (185555000.0 * m_wrist_3_link + 1599131051.0)
    _tmp556 = 85000.0*m_wrist_3_link + 870613.0
    _tmp909 = 3750000.0*_tmp556
    _tmp923 = 44793112500.0*m_wrist_3_link
    _k3 = 70987500.0 * m_wrist_3_link
    _k4 = 118312500.0 * m_wrist_3_link
    _k5 = 23662500.0 * m_wrist_3_link
    _k6 = 225000.0 * m_wrist_3_link
    _k7 = 185632312500.0 * m_wrist_3_link
    _k8 = 75000.0 * m_wrist_3_link
    _tmp939 = 300.0*m_wrist_3_link
    _k9 = 25000.0 * m_wrist_3_link
    _tmp940 = 5750000.0*_tmp556
    _k10 = 189300.0 * m_wrist_3_link
    _tmp978 = (1893/80000000)*m_wrist_3_link
    return (_tmp505, _k0, _k1, _tmp550, _tmp552, _k2, _tmp556, _tmp909, _tmp923, _k3, _k4, _k5, _k6, _k7, _k8, _tmp939, _k9, _tmp940, _k10, _tmp978,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, _, = _p
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp505, _k0, _k1, _tmp550, _tmp552, _k2, _tmp556, _tmp909, _tmp923, _k3, _k4, _k5, _k6, _k7, _k8, _tmp939, _k9, _tmp940, _k10, _tmp978, = _c[1]
    _tmp0 = math.cos(wrist_1)
    _tmp1 = math.cos(shoulder_lift)
    _tmp2 = math.sin(elbow)
    _tmp5 = math.sin(shoulder_lift)
    _tmp6 = math.cos(elbow)
    _tmp9 = math.sin(wrist_1)
    _tmp877 = _tmp1*_tmp2
    _tmp878 = _tmp5*_tmp6
    _tmp685 = _tmp877 + _tmp878
    _tmp879 = _tmp2*_tmp5
    _tmp687 = _tmp1*_tmp6 - _tmp879
    _tmp783 = _tmp0*_tmp685 + _tmp687*_tmp9
    _tmp15 = math.sin(wrist_2)
    _tmp16 = (wrist_2_dot*wrist_2_dot)
    _tmp17 = math.cos(wrist_3)
    _tmp20 = math.sin(shoulder_pan)
    _tmp21 = math.cos(shoulder_pan)
    _tmp508 = _tmp1*(3050111.0*_tmp6 + 8706130.0)
    _tmp512 = 631.0*_tmp9 - 2615.0
    _tmp880 = 631.0*_tmp0
    _tmp691 = _tmp6 * _tmp880 - _tmp2 * _tmp512
    _tmp881 = _tmp0*_tmp2
    _tmp882 = _tmp512*_tmp6
    _tmp695 = 1893.0*_tmp881 + 3.0*_tmp882 - 8500.0
    _tmp788 = _tmp1*_tmp695 + 3.0*_tmp5*_tmp691
    _tmp883 = _k0 * _tmp788 - _tmp508 + 3050111.0 * _tmp879
    _tmp884 = -_tmp21*_tmp883
    _tmp885 = _tmp20*_tmp505
    _tmp27 = _k1 + _tmp884 - 2.0 * _tmp885
    _tmp30 = (right_wheel_dot*right_wheel_dot)
    _tmp35 = (_tmp17*_tmp17)
    _tmp39 = math.cos(wrist_2)
    _tmp886 = math.sin(wrist_3)
    _tmp887 = _tmp17*_tmp886
    _tmp888 = _tmp39*_tmp887
    _tmp889 = _tmp6*_tmp888
    _tmp523 = _tmp2*_tmp35 + _tmp889
    _tmp890 = _tmp2*_tmp888
    _tmp525 = _tmp890 - _tmp35 * _tmp6
    _tmp42 = 83427634273.0*_tmp0*(_tmp1*_tmp525 + _tmp5*_tmp523) + 83427634273.0*_tmp9*(_tmp1*_tmp523 - _tmp5*_tmp525)
    _tmp891 = _tmp0*_tmp687
    _tmp892 = _tmp685*_tmp9
    _tmp43 = _tmp42 - 1127365727.0*_tmp891 + 1127365727.0*_tmp892
    _tmp798 = _tmp891 - _tmp892
    _tmp893 = 83427634273.0*_tmp35
    _tmp532 = _tmp893 - 84555000000.0
    _tmp894 = _tmp39*_tmp783
    _tmp895 = 83427634273.0*_tmp798*_tmp887
    _tmp63 = -_tmp532*_tmp894 - _tmp895
    _tmp69 = (_tmp39*_tmp39)
    _tmp534 = _tmp35 - 1.0
    _tmp539 = _tmp893 + 549677365727.0
    _tmp896 = 83427634273.0*_tmp69
    _tmp897 = _tmp534*_tmp896
    _tmp72 = _tmp783*(_tmp539 - _tmp897)
    _tmp898 = 15.0*_tmp20
    _tmp899 = _tmp21*_tmp505
    _tmp100 = 30.0 * _tmp899 - _tmp883 * _tmp898
    _tmp900 = 46.0*_tmp885
    _tmp901 = 23.0*_tmp21
    _tmp101 = _tmp100 + _tmp883*_tmp901 + _tmp900
    _tmp105 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp902 = 3000.0*_tmp20
    _tmp545 = _tmp902 - 2183.0
    _tmp903 = 4600.0*_tmp21
    _tmp904 = _tmp783*m_wrist_3_link
    _tmp905 = _tmp783*_tmp887
    _tmp906 = _tmp905 - _tmp39 * _tmp534 * _tmp798
    _tmp907 = 83427634273.0*_tmp15
    _tmp142 = 23662500.0 * _tmp904 * (_tmp903 - _tmp545) - _tmp906 * _tmp907
    _tmp144 = (wrist_1_dot*wrist_1_dot)
    _tmp553 = _tmp552 - _tmp550 * _tmp902
    _tmp908 = 125.0*_tmp687
    _tmp159 = _tmp142 - _tmp908*(_tmp550*_tmp903 + _tmp553)
    _tmp161 = (elbow_dot*elbow_dot)
    _tmp167 = _tmp906 * _tmp907 - 51655237500.0 * _tmp904
    _tmp168 = _tmp167 + _tmp552*_tmp908
    _tmp169 = _k2 * _tmp1 + _tmp168
    _tmp170 = _tmp169 - _tmp1 * _tmp20 * _tmp909
    _tmp171 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp174 = (_tmp6*_tmp6)
    _tmp176 = (_tmp1*_tmp1)
    _tmp178 = (_tmp0*_tmp0)
    _tmp910 = 2.0*_tmp178
    _tmp724 = _tmp910 - 1.0
    _tmp911 = 2.0*_tmp176
    _tmp912 = _tmp911 - 1.0
    _tmp913 = 2.0*_tmp174
    _tmp914 = _tmp913 - 1.0
    _tmp915 = _tmp912*_tmp914
    _tmp823 = 4.0*_tmp877*_tmp878 - _tmp915
    _tmp916 = _tmp0*_tmp9
    _tmp917 = _tmp1*_tmp5
    _tmp918 = _tmp2*_tmp6
    _tmp919 = _tmp823 * _tmp916 - _tmp724 * (_tmp912 * _tmp918 + _tmp914 * _tmp917)
    _tmp738 = _tmp724*_tmp917 + _tmp912*_tmp916
    _tmp920 = _tmp724*_tmp912
    _tmp830 = 4.0*_tmp916*_tmp917 - _tmp920
    _tmp921 = 2.0*_tmp917
    _tmp922 = _tmp174*_tmp830 + _tmp176*_tmp724 - _tmp178 + 2.0*_tmp738*_tmp918 - _tmp916*_tmp921
    _tmp579 = -_tmp922 - 1.0
    _tmp217 = _tmp39*(_tmp35*_tmp579 + _tmp922 + 1.0) + _tmp887*_tmp919
    _tmp236 = _tmp39 * (_tmp919 - 2.0 * _tmp35 * _tmp919) + _tmp887 * (_tmp579 * _tmp69 - _tmp922)
    _tmp586 = _tmp893*(_tmp69 + 1.0)
    _tmp741 = _tmp586 - _tmp896
    _tmp831 = _tmp741 + 1082472444690.0
    _tmp589 = _tmp831 - _tmp923
    _tmp591 = 2615.0*_tmp9 - 631.0
    _tmp924 = _tmp589*_tmp910
    _tmp925 = _k3 * _tmp591
    _tmp593 = _tmp831 - _tmp924 + _tmp925
    _tmp926 = 333710537092.0*_tmp888
    _tmp927 = _tmp918*_tmp926
    _tmp598 = _tmp589 + _tmp927
    _tmp928 = 1700.0*_tmp6
    _tmp600 = _tmp928 - 1569.0
    _tmp929 = _tmp917*_tmp926
    _tmp602 = _tmp589 + _tmp929
    _tmp930 = _tmp589*_tmp911
    _tmp750 = _tmp930 - _tmp602
    _tmp605 = _tmp923 - _tmp831 + _tmp930
    _tmp932 = 83427634273.0*_tmp888
    _tmp753 = _tmp589*_tmp917 + _tmp912*_tmp932
    _tmp933 = _tmp9*m_wrist_3_link
    _tmp934 = 4.0*_tmp753*_tmp918
    _tmp362 = _tmp0 * (_tmp9 * (_tmp605 - _tmp750 * _tmp913 - _tmp929 + _tmp934) + _k4 * (1569.0 * _tmp174 + _tmp176 * (-3138.0 * _tmp174 - _tmp600) + 2.0 * _tmp5 * _tmp877 * (1569.0 * _tmp6 + 850.0) - 1569.0)) + _tmp2 * (201131250000.0 * _tmp176 * _tmp933 + _tmp6 * (_tmp593 * _tmp911 - _tmp831 + _tmp924 - _tmp925)) - _tmp914 * _tmp920 * _tmp932 + _tmp917 * (_tmp593 * _tmp913 + _tmp598 * _tmp910 - _tmp831 - _tmp927 + _k5 * (5.0 * _tmp600 * _tmp9 + 1893.0))
    _tmp935 = _tmp798*m_wrist_3_link
    _tmp363 = _tmp362 - 70987500000.0 * _tmp21 * _tmp935
    _tmp936 = 108847500000.0*_tmp20*_tmp935
    _tmp374 = _tmp363 - _tmp936
    _tmp608 = 1650065.0*_tmp9 - 3618193.0
    _tmp845 = _k6 * _tmp608 + _tmp741 - 1730760784965.0
    _tmp387 = _tmp0 * (_tmp9 * (_tmp750 * _tmp914 - _tmp934) - _k7 * _tmp823) + _tmp910 * (_tmp605 * _tmp918 + _tmp917 * (_tmp589 * _tmp913 - _tmp598) + _tmp932 * (_tmp912 * _tmp913 - _tmp911 + 1.0)) - _tmp915 * _tmp932 + _tmp917 * (_tmp741 - _tmp845 * _tmp913 + 371264625000.0 * _tmp933) + _tmp918 * (_tmp929 - _tmp845 * _tmp912)
    _tmp937 = 3240742937500.0*_tmp2
    _tmp938 = 5.0*_tmp917
    _tmp388 = _tmp176 * _tmp937 + _tmp387 + _tmp938 * (648148587500.0 * _tmp6 - 346152156993.0) + _k8 * (4250.0 * _tmp176 * _tmp691 + _tmp917 * (-2681750.0 * _tmp881 - 4250.0 * _tmp882 - 10854579.0))
    _tmp390 = 375000.0*_tmp21*(3050111.0*_tmp877 + 3050111.0*_tmp878 + _tmp939*(_tmp1*_tmp691 + _tmp5*(-_tmp2*_tmp880 - _tmp882)))
    _tmp391 = _tmp388 + _tmp390
    _tmp849 = 575000.0*_tmp20*(_tmp550*_tmp685 + 189300.0*_tmp935)
    _tmp399 = _tmp391 + _tmp849
    _tmp407 = _tmp387 + _tmp912 * _tmp937 + _tmp938 * (1296297175000.0 * _tmp6 + 1374927943917.0) + _k9 * (12750.0 * _tmp2 * (-1262.0 * _tmp0 * _tmp917 - _tmp512 * _tmp911 + 631.0 * _tmp9 - 2615.0) + 12750.0 * _tmp6 * (_tmp880 * _tmp912 - _tmp512 * _tmp921) + 3561263.0 * _tmp917)
    _tmp408 = _tmp21*_tmp5*_tmp909 + _tmp390 + _tmp407
    _tmp941 = _tmp20*_tmp5*_tmp940 + _tmp849
    _tmp409 = _tmp408 + _tmp941
    _tmp414 = (left_wheel_dot*left_wheel_dot)
    _tmp418 = _tmp100 + 23.0*_tmp884 - _tmp900
    _tmp765 = _tmp898 + _tmp901
    _tmp421 = _tmp167 + 4732500000.0*_tmp765*_tmp904
    _tmp852 = _k10 * _tmp783 - _tmp550 * _tmp687
    _tmp942 = 25000.0*_tmp765*_tmp852
    _tmp424 = _tmp168 + _tmp942
    _tmp425 = _tmp363 + _tmp936
    _tmp428 = _tmp391 - _tmp849
    _tmp430 = _tmp408 - _tmp941
    _tmp943 = _tmp0*m_wrist_3_link
    _tmp457 = _tmp2 * (3050111.0 - _tmp512 * _tmp939) + 189300.0 * _tmp6 * _tmp943
    _tmp464 = _tmp0*(_tmp928 + 1569.0) - 1700.0*_tmp2*_tmp9
    _tmp620 = 83427634273.0 * _tmp890 - 633105000000.0 * _tmp6
    _tmp621 = 633105000000.0*_tmp2 + 83427634273.0*_tmp889
    _tmp470 = _tmp0 * (_tmp5 * _tmp620 - _tmp1 * _tmp621) - _tmp783 * _tmp897 + _tmp9 * (_tmp1 * _tmp620 + _tmp5 * _tmp621)
    _tmp477 = _tmp42 + 84555000000.0*_tmp891 - 84555000000.0*_tmp892
    _tmp483 = _tmp69 - 1.0
    _tmp623 = 5.0*right_wheel_dot + 23.0*shoulder_pan_dot
    _tmp624 = _tmp623 - 5.0*left_wheel_dot
    _tmp768 = elbow_dot + shoulder_lift_dot
    _tmp854 = _tmp768 + wrist_1_dot
    _tmp944 = _tmp624*wrist_2_dot
    _tmp945 = (1/57500000000000)*_tmp470
    _tmp946 = _tmp854*wrist_3_dot
    _tmp947 = _tmp477*_tmp624
    _tmp948 = _tmp39*_tmp534
    _tmp949 = 23.0*wrist_2_dot
    _tmp950 = (1/57500000000000)*_tmp15
    _tmp486 = (83427634273/5000000000000)*_tmp887*(_tmp16*_tmp39 - 2.0*_tmp483*_tmp946) + _tmp944*_tmp945 + _tmp950*(_tmp947*wrist_3_dot + _tmp949*(_tmp532*wrist_3_dot - 83427634273.0*_tmp854*_tmp948))
    _tmp633 = _tmp893 + 1127365727.0
    _tmp496 = _tmp633*_tmp894 + _tmp895
    _tmp638 = _tmp63*wrist_3_dot - _tmp72*wrist_1_dot
    _tmp951 = 83427634273.0*_tmp236
    _tmp952 = _tmp951*wrist_3_dot
    _tmp642 = _tmp952 - _tmp374 * wrist_1_dot
    _tmp953 = 25000.0*shoulder_pan_dot
    _tmp648 = _tmp101*_tmp953 + _tmp409*shoulder_lift_dot + _tmp642
    _tmp660 = _tmp952 - _tmp425 * wrist_1_dot
    _tmp662 = _tmp418*_tmp953 + _tmp430*shoulder_lift_dot + _tmp660
    _tmp779 = 1918835588279.0*_tmp16*_tmp905 + 166855268546.0*_tmp217*_tmp944 - 46.0*_tmp43*_tmp946
    _tmp954 = _tmp72*wrist_2_dot
    _tmp955 = 23.0*_tmp954
    _tmp667 = 23.0*_tmp167*wrist_1_dot + _tmp955
    _tmp956 = 2.0*elbow_dot
    _tmp672 = _tmp161 + _tmp956*shoulder_lift_dot
    _tmp957 = 2.0*wrist_1_dot
    _tmp675 = _tmp144 + _tmp768*_tmp957
    _tmp678 = left_wheel_dot - right_wheel_dot
    _tmp958 = (1/11500000000000)*shoulder_pan_dot
    _tmp679 = (1/5000000000000)*_tmp105 - _tmp678*_tmp958
    _tmp681 = _tmp144 + _tmp161 + _tmp171 + _tmp956*(shoulder_lift_dot + wrist_1_dot) + _tmp957*shoulder_lift_dot
    _tmp682 = 529.0*_tmp105 + 25.0*_tmp30 + 25.0*_tmp414 - 10.0*_tmp623*left_wheel_dot + 230.0*right_wheel_dot*shoulder_pan_dot
    _tmp959 = _tmp15*_tmp779
    _tmp876 = (1/11500000000000)*_tmp638*wrist_2_dot + (1/529000000000000)*_tmp959
    _tmp960 = (1/920000000)*_tmp105
    _tmp961 = (1/23000000000000)*_tmp144
    _tmp962 = (1/23000000000000)*_tmp161
    _tmp963 = (1/423200000)*_tmp27
    _tmp964 = (1/52900000000000)*right_wheel_dot
    _tmp965 = 125000.0*_tmp27*right_wheel_dot
    _tmp966 = (1/52900000000000)*left_wheel_dot
    _tmp967 = _tmp142*wrist_1_dot
    _tmp968 = (1/11500000000000)*shoulder_lift_dot
    _tmp969 = (1/23000000000000)*_tmp171
    _tmp970 = 23.0*shoulder_lift_dot
    _tmp971 = (1/264500000000000)*elbow_dot
    _tmp972 = _tmp421*wrist_1_dot
    _tmp973 = (1/57500000000000)*wrist_3_dot
    _tmp974 = (1/105800000000000)*_tmp30
    _tmp975 = (1/105800000000000)*_tmp414
    _tmp976 = (17/80000000)*_tmp457
    _tmp977 = _tmp964*left_wheel_dot
    _out_0_0 = _tmp101 * _tmp960 + _tmp142 * _tmp961 + _tmp159 * _tmp962 - _tmp30 * _tmp963 + _tmp642 * _tmp958 + _tmp648 * _tmp964 + _tmp876 + _tmp966 * (_tmp965 - _tmp648) + _tmp968 * (_tmp409 * shoulder_pan_dot - _tmp954 + _tmp967) + _tmp969 * (-_tmp170 - 375000.0 * _tmp20 * _tmp852 + 575000.0 * _tmp21 * _tmp883) + _tmp971 * (_tmp159 * _tmp970 + _tmp399 * _tmp624 - _tmp955 + 23.0 * _tmp967)
    _out_1_0 = -_tmp414 * _tmp963 - _tmp418 * _tmp960 + _tmp421 * _tmp961 + _tmp424 * _tmp962 - _tmp660 * _tmp958 - _tmp662 * _tmp964 - _tmp876 + _tmp966 * (_tmp662 + _tmp965) + _tmp968 * (_tmp954 - _tmp430 * shoulder_pan_dot + _tmp972) + _tmp969 * (_tmp170 - _tmp1 * _tmp21 * _tmp940 + _tmp942) + _tmp971 * (_tmp424 * _tmp970 - _tmp428 * _tmp624 + _tmp955 + 23.0 * _tmp972)
    _out_2_0 = 1 / 4232000000 * _tmp101 * _tmp414 + 1 / 5000000000000 * _tmp144 * _tmp167 + 1 / 5000000000000 * _tmp161 * _tmp168 + 1 / 5000000000000 * _tmp169 * _tmp171 + 1 / 4232000000 * _tmp30 * _tmp418 - 1 / 115000000000000 * _tmp959 + _tmp973 * (-_tmp624 * _tmp951 - _tmp63 * _tmp949) + 1 / 57500000000000 * elbow_dot * (_tmp168 * _tmp970 - _tmp388 * _tmp624 + _tmp667) + 3 / 423200000 * left_wheel_dot * right_wheel_dot * (_tmp20 * _tmp883 - 2.0 * _tmp899) + 1 / 57500000000000 * shoulder_lift_dot * (_tmp667 - _tmp407 * _tmp624) + 1 / 57500000000000 * wrist_1_dot * (_tmp362 * _tmp624 + _tmp955)
    _out_3_0 = _tmp407*_tmp679 - _tmp408*_tmp977 + _tmp409*_tmp975 + _tmp430*_tmp974 - _tmp464*_tmp675*_tmp978 + _tmp486 - _tmp672*_tmp976
    _out_4_0 = _tmp171*_tmp976 + _tmp388*_tmp679 - _tmp391*_tmp977 + _tmp399*_tmp975 + _tmp428*_tmp974 + _tmp486 - 2970117/80000000*_tmp675*_tmp943
    _out_5_0 = 1 / 115000000000000 * _tmp362 * (10.0 * _tmp678 * shoulder_pan_dot - 23.0 * _tmp105) + _tmp363 * _tmp977 - _tmp374 * _tmp975 - _tmp425 * _tmp974 + _tmp486 + _tmp978 * (1569.0 * _tmp0 * _tmp672 + _tmp171 * _tmp464)
    _out_6_0 = (1/2645000000000000)*_tmp15*(83427634273.0*_tmp217*_tmp682 + 1058.0*_tmp633*_tmp946 + 44133218530417.0*_tmp681*_tmp948) - _tmp624*_tmp854*_tmp945 + _tmp973*(_tmp496*_tmp624 - 1918835588279.0*_tmp887*wrist_2_dot)
    _out_7_0 = (83427634273/5000000000000)*_tmp17*_tmp886*(_tmp16 + _tmp483*_tmp681) + (83427634273/2645000000000000)*_tmp236*_tmp682 - 1/57500000000000*_tmp496*_tmp624*wrist_2_dot - _tmp854*_tmp950*(_tmp633*_tmp949 + _tmp947)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0, _out_6_0, _out_7_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, _, = _p
    _tmp0 = np.cos(wrist_1)
    _tmp1 = np.cos(shoulder_lift)
    _tmp2 = np.sin(elbow)
    _tmp5 = np.sin(shoulder_lift)
    _tmp6 = np.cos(elbow)
    _tmp9 = np.sin(wrist_1)
    _tmp877 = _tmp1*_tmp2
    _tmp878 = _tmp5*_tmp6
    _tmp685 = _tmp877 + _tmp878
    _tmp879 = _tmp2*_tmp5
    _tmp687 = _tmp1*_tmp6 - _tmp879
    _tmp783 = _tmp0*_tmp685 + _tmp687*_tmp9
    _tmp15 = np.sin(wrist_2)
    _tmp16 = wrist_2_dot**2
    _tmp17 = np.cos(wrist_3)
    _tmp20 = np.sin(shoulder_pan)
    _tmp21 = np.cos(shoulder_pan)
    _tmp505 = 109150*m_wrist_3_link + 1329671
    _tmp508 = _tmp1*(3050111*_tmp6 + 8706130)
    _tmp512 = 631*_tmp9 - 2615
    _tmp880 = 631*_tmp0
    _tmp691 = _tmp6 * _tmp880 - _tmp2 * _tmp512
    _tmp881 = _tmp0*_tmp2
    _tmp882 = _tmp512*_tmp6
    _tmp695 = 1893*_tmp881 + 3*_tmp882 - 8500
    _tmp788 = _tmp1*_tmp695 + 3*_tmp5*_tmp691
    _tmp883 = 100 * m_wrist_3_link * _tmp788 - _tmp508 + 3050111 * _tmp879
    _tmp884 = -_tmp21*_tmp883
    _tmp885 = _tmp20*_tmp505
    _tmp27 = 300000 * m_wrist_3_link + 4241800 + _tmp884 - 2 * _tmp885
    _tmp30 = right_wheel_dot**2
    _tmp35 = _tmp17**2
    _tmp39 = np.cos(wrist_2)
    _tmp886 = np.sin(wrist_3)
    _tmp887 = _tmp17*_tmp886
    _tmp888 = _tmp39*_tmp887
    _tmp889 = _tmp6*_tmp888
    _tmp523 = _tmp2*_tmp35 + _tmp889
    _tmp890 = _tmp2*_tmp888
    _tmp525 = _tmp890 - _tmp35 * _tmp6
    _tmp42 = 83427634273*_tmp0*(_tmp1*_tmp525 + _tmp5*_tmp523) + 83427634273*_tmp9*(_tmp1*_tmp523 - _tmp5*_tmp525)
    _tmp891 = _tmp0*_tmp687
    _tmp892 = _tmp685*_tmp9
    _tmp43 = _tmp42 - 1127365727*_tmp891 + 1127365727*_tmp892
    _tmp798 = _tmp891 - _tmp892
    _tmp893 = 83427634273*_tmp35
    _tmp532 = _tmp893 - 84555000000
    _tmp894 = _tmp39*_tmp783
    _tmp895 = 83427634273*_tmp798*_tmp887
    _tmp63 = -_tmp532*_tmp894 - _tmp895
    _tmp69 = _tmp39**2
    _tmp534 = _tmp35 - 1
    _tmp539 = _tmp893 + 549677365727
    _tmp896 = 83427634273*_tmp69
    _tmp897 = _tmp534*_tmp896
    _tmp72 = _tmp783*(_tmp539 - _tmp897)
    _tmp898 = 15*_tmp20
    _tmp899 = _tmp21*_tmp505
    _tmp100 = 30 * _tmp899 - _tmp883 * _tmp898
    _tmp900 = 46*_tmp885
    _tmp901 = 23*_tmp21
    _tmp101 = _tmp100 + _tmp883*_tmp901 + _tmp900
    _tmp105 = shoulder_pan_dot**2
    _tmp902 = 3000*_tmp20
    _tmp545 = _tmp902 - 2183
    _tmp903 = 4600*_tmp21
    _tmp904 = _tmp783*m_wrist_3_link
    _tmp905 = _tmp783*_tmp887
    _tmp906 = _tmp905 - _tmp39 * _tmp534 * _tmp798
    _tmp907 = 83427634273*_tmp15
    _tmp142 = 23662500 * _tmp904 * (_tmp903 - _tmp545) - _tmp906 * _tmp907
    _tmp144 = wrist_1_dot**2
    _tmp550 = 784500*m_wrist_3_link + 3050111
    _tmp552 = 1712563500*m_wrist_3_link + 2763914083
    _tmp553 = _tmp552 - _tmp550 * _tmp902
    _tmp908 = 125*_tmp687
    _tmp159 = _tmp142 - _tmp908*(_tmp550*_tmp903 + _tmp553)
    _tmp161 = elbow_dot**2
    _tmp167 = _tmp906 * _tmp907 - 51655237500 * _tmp904
    _tmp168 = _tmp167 + _tmp552*_tmp908
    _tmp169 = 1250 * (185555000 * m_wrist_3_link + 1599131051) * _tmp1 + _tmp168
    _tmp556 = 85000*m_wrist_3_link + 870613
    _tmp909 = 3750000*_tmp556
    _tmp170 = _tmp169 - _tmp1 * _tmp20 * _tmp909
    _tmp171 = shoulder_lift_dot**2
    _tmp174 = _tmp6**2
    _tmp176 = _tmp1**2
    _tmp178 = _tmp0**2
    _tmp910 = 2*_tmp178
    _tmp724 = _tmp910 - 1
    _tmp911 = 2*_tmp176
    _tmp912 = _tmp911 - 1
    _tmp913 = 2*_tmp174
    _tmp914 = _tmp913 - 1
    _tmp915 = _tmp912*_tmp914
    _tmp823 = 4*_tmp877*_tmp878 - _tmp915
    _tmp916 = _tmp0*_tmp9
    _tmp917 = _tmp1*_tmp5
    _tmp918 = _tmp2*_tmp6
    _tmp919 = _tmp823 * _tmp916 - _tmp724 * (_tmp912 * _tmp918 + _tmp914 * _tmp917)
    _tmp738 = _tmp724*_tmp917 + _tmp912*_tmp916
    _tmp920 = _tmp724*_tmp912
    _tmp830 = 4*_tmp916*_tmp917 - _tmp920
    _tmp921 = 2*_tmp917
    _tmp922 = _tmp174*_tmp830 + _tmp176*_tmp724 - _tmp178 + 2*_tmp738*_tmp918 - _tmp916*_tmp921
    _tmp579 = -_tmp922 - 1
    _tmp217 = _tmp39*(_tmp35*_tmp579 + _tmp922 + 1) + _tmp887*_tmp919
    _tmp236 = _tmp39 * (_tmp919 - 2 * _tmp35 * _tmp919) + _tmp887 * (_tmp579 * _tmp69 - _tmp922)
    _tmp586 = _tmp893*(_tmp69 + 1)
    _tmp741 = _tmp586 - _tmp896
    _tmp831 = _tmp741 + 1082472444690
    _tmp923 = 44793112500*m_wrist_3_link
    _tmp589 = _tmp831 - _tmp923
    _tmp591 = 2615*_tmp9 - 631
    _tmp924 = _tmp589*_tmp910
    _tmp925 = 70987500 * m_wrist_3_link * _tmp591
    _tmp593 = _tmp831 - _tmp924 + _tmp925
    _tmp926 = 333710537092*_tmp888
    _tmp927 = _tmp918*_tmp926
    _tmp598 = _tmp589 + _tmp927
    _tmp928 = 1700*_tmp6
    _tmp600 = _tmp928 - 1569
    _tmp929 = _tmp917*_tmp926
    _tmp602 = _tmp589 + _tmp929
    _tmp930 = _tmp589*_tmp911
    _tmp750 = _tmp930 - _tmp602
    _tmp605 = _tmp923 - _tmp831 + _tmp930
    _tmp932 = 83427634273*_tmp888
    _tmp753 = _tmp589*_tmp917 + _tmp912*_tmp932
    _tmp933 = _tmp9*m_wrist_3_link
    _tmp934 = 4*_tmp753*_tmp918
    _tmp362 = _tmp0*(_tmp9*(_tmp605 - _tmp750*_tmp913 - _tmp929 + _tmp934) + 118312500*m_wrist_3_link*(1569*_tmp174 + _tmp176*(-3138*_tmp174 - _tmp600) + 2*_tmp5*_tmp877*(1569*_tmp6 + 850) - 1569)) + _tmp2*(201131250000*_tmp176*_tmp933 + _tmp6*(_tmp593*_tmp911 - _tmp831 + _tmp924 - _tmp925)) - _tmp914*_tmp920*_tmp932 + _tmp917*(_tmp593*_tmp913 + _tmp598*_tmp910 - _tmp831 - _tmp927 + 23662500*m_wrist_3_link*(5*_tmp600*_tmp9 + 1893))
    _tmp935 = _tmp798*m_wrist_3_link
    _tmp363 = _tmp362 - 70987500000 * _tmp21 * _tmp935
    _tmp936 = 108847500000*_tmp20*_tmp935
    _tmp374 = _tmp363 - _tmp936
    _tmp608 = 1650065*_tmp9 - 3618193
    _tmp845 = 225000 * m_wrist_3_link * _tmp608 + _tmp741 - 1730760784965
    _tmp387 = _tmp0 * (_tmp9 * (_tmp750 * _tmp914 - _tmp934) - 185632312500 * m_wrist_3_link * _tmp823) + _tmp910 * (_tmp605 * _tmp918 + _tmp917 * (_tmp589 * _tmp913 - _tmp598) + _tmp932 * (_tmp912 * _tmp913 - _tmp911 + 1)) - _tmp915 * _tmp932 + _tmp917 * (_tmp741 - _tmp845 * _tmp913 + 371264625000 * _tmp933) + _tmp918 * (_tmp929 - _tmp845 * _tmp912)
    _tmp937 = 3240742937500*_tmp2
    _tmp938 = 5*_tmp917
    _tmp388 = _tmp176*_tmp937 + _tmp387 + _tmp938*(648148587500*_tmp6 - 346152156993) + 75000*m_wrist_3_link*(4250*_tmp176*_tmp691 + _tmp917*(-2681750*_tmp881 - 4250*_tmp882 - 10854579))
    _tmp939 = 300*m_wrist_3_link
    _tmp390 = 375000*_tmp21*(3050111*_tmp877 + 3050111*_tmp878 + _tmp939*(_tmp1*_tmp691 + _tmp5*(-_tmp2*_tmp880 - _tmp882)))
    _tmp391 = _tmp388 + _tmp390
    _tmp849 = 575000*_tmp20*(_tmp550*_tmp685 + 189300*_tmp935)
    _tmp399 = _tmp391 + _tmp849
    _tmp407 = _tmp387 + _tmp912 * _tmp937 + _tmp938 * (1296297175000 * _tmp6 + 1374927943917) + 25000 * m_wrist_3_link * (12750 * _tmp2 * (-1262 * _tmp0 * _tmp917 - _tmp512 * _tmp911 + 631 * _tmp9 - 2615) + 12750 * _tmp6 * (_tmp880 * _tmp912 - _tmp512 * _tmp921) + 3561263 * _tmp917)
    _tmp408 = _tmp21*_tmp5*_tmp909 + _tmp390 + _tmp407
    _tmp940 = 5750000*_tmp556
    _tmp941 = _tmp20*_tmp5*_tmp940 + _tmp849
    _tmp409 = _tmp408 + _tmp941
    _tmp414 = left_wheel_dot**2
    _tmp418 = _tmp100 + 23*_tmp884 - _tmp900
    _tmp765 = _tmp898 + _tmp901
    _tmp421 = _tmp167 + 4732500000*_tmp765*_tmp904
    _tmp852 = 189300 * m_wrist_3_link * _tmp783 - _tmp550 * _tmp687
    _tmp942 = 25000*_tmp765*_tmp852
    _tmp424 = _tmp168 + _tmp942
    _tmp425 = _tmp363 + _tmp936
    _tmp428 = _tmp391 - _tmp849
    _tmp430 = _tmp408 - _tmp941
    _tmp943 = _tmp0*m_wrist_3_link
    _tmp457 = _tmp2 * (3050111 - _tmp512 * _tmp939) + 189300 * _tmp6 * _tmp943
    _tmp464 = _tmp0*(_tmp928 + 1569) - 1700*_tmp2*_tmp9
    _tmp620 = 83427634273 * _tmp890 - 633105000000 * _tmp6
    _tmp621 = 633105000000*_tmp2 + 83427634273*_tmp889
    _tmp470 = _tmp0 * (_tmp5 * _tmp620 - _tmp1 * _tmp621) - _tmp783 * _tmp897 + _tmp9 * (_tmp1 * _tmp620 + _tmp5 * _tmp621)
    _tmp477 = _tmp42 + 84555000000*_tmp891 - 84555000000*_tmp892
    _tmp483 = _tmp69 - 1
    _tmp623 = 5*right_wheel_dot + 23*shoulder_pan_dot
    _tmp624 = _tmp623 - 5*left_wheel_dot
    _tmp768 = elbow_dot + shoulder_lift_dot
    _tmp854 = _tmp768 + wrist_1_dot
    _tmp944 = _tmp624*wrist_2_dot
    _tmp945 = (1/57500000000000)*_tmp470
    _tmp946 = _tmp854*wrist_3_dot
    _tmp947 = _tmp477*_tmp624
    _tmp948 = _tmp39*_tmp534
    _tmp949 = 23*wrist_2_dot
    _tmp950 = (1/57500000000000)*_tmp15
    _tmp486 = (83427634273/5000000000000)*_tmp887*(_tmp16*_tmp39 - 2*_tmp483*_tmp946) + _tmp944*_tmp945 + _tmp950*(_tmp947*wrist_3_dot + _tmp949*(_tmp532*wrist_3_dot - 83427634273*_tmp854*_tmp948))
    _tmp633 = _tmp893 + 1127365727
    _tmp496 = _tmp633*_tmp894 + _tmp895
    _tmp638 = _tmp63*wrist_3_dot - _tmp72*wrist_1_dot
    _tmp951 = 83427634273*_tmp236
    _tmp952 = _tmp951*wrist_3_dot
    _tmp642 = _tmp952 - _tmp374 * wrist_1_dot
    _tmp953 = 25000*shoulder_pan_dot
    _tmp648 = _tmp101*_tmp953 + _tmp409*shoulder_lift_dot + _tmp642
    _tmp660 = _tmp952 - _tmp425 * wrist_1_dot
    _tmp662 = _tmp418*_tmp953 + _tmp430*shoulder_lift_dot + _tmp660
    _tmp779 = 1918835588279*_tmp16*_tmp905 + 166855268546*_tmp217*_tmp944 - 46*_tmp43*_tmp946
    _tmp954 = _tmp72*wrist_2_dot
    _tmp955 = 23*_tmp954
    _tmp667 = 23*_tmp167*wrist_1_dot + _tmp955
    _tmp956 = 2*elbow_dot
    _tmp672 = _tmp161 + _tmp956*shoulder_lift_dot
    _tmp957 = 2*wrist_1_dot
    _tmp675 = _tmp144 + _tmp768*_tmp957
    _tmp678 = left_wheel_dot - right_wheel_dot
    _tmp958 = (1/11500000000000)*shoulder_pan_dot
    _tmp679 = (1/5000000000000)*_tmp105 - _tmp678*_tmp958
    _tmp681 = _tmp144 + _tmp161 + _tmp171 + _tmp956*(shoulder_lift_dot + wrist_1_dot) + _tmp957*shoulder_lift_dot
    _tmp682 = 529*_tmp105 + 25*_tmp30 + 25*_tmp414 - 10*_tmp623*left_wheel_dot + 230*right_wheel_dot*shoulder_pan_dot
    _tmp959 = _tmp15*_tmp779
    _tmp876 = (1/11500000000000)*_tmp638*wrist_2_dot + (1/529000000000000)*_tmp959
    _tmp960 = (1/920000000)*_tmp105
    _tmp961 = (1/23000000000000)*_tmp144
    _tmp962 = (1/23000000000000)*_tmp161
    _tmp963 = (1/423200000)*_tmp27
    _tmp964 = (1/52900000000000)*right_wheel_dot
    _tmp965 = 125000*_tmp27*right_wheel_dot
    _tmp966 = (1/52900000000000)*left_wheel_dot
    _tmp967 = _tmp142*wrist_1_dot
    _tmp968 = (1/11500000000000)*shoulder_lift_dot
    _tmp969 = (1/23000000000000)*_tmp171
    _tmp970 = 23*shoulder_lift_dot
    _tmp971 = (1/264500000000000)*elbow_dot
    _tmp972 = _tmp421*wrist_1_dot
    _tmp973 = (1/57500000000000)*wrist_3_dot
    _tmp974 = (1/105800000000000)*_tmp30
    _tmp975 = (1/105800000000000)*_tmp414
    _tmp976 = (17/80000000)*_tmp457
    _tmp977 = _tmp964*left_wheel_dot
    _tmp978 = (1893/80000000)*m_wrist_3_link
    _out_0_0 = _tmp101 * _tmp960 + _tmp142 * _tmp961 + _tmp159 * _tmp962 - _tmp30 * _tmp963 + _tmp642 * _tmp958 + _tmp648 * _tmp964 + _tmp876 + _tmp966 * (_tmp965 - _tmp648) + _tmp968 * (_tmp409 * shoulder_pan_dot - _tmp954 + _tmp967) + _tmp969 * (-_tmp170 - 375000 * _tmp20 * _tmp852 + 575000 * _tmp21 * _tmp883) + _tmp971 * (_tmp159 * _tmp970 + _tmp399 * _tmp624 - _tmp955 + 23 * _tmp967)
    _out_1_0 = -_tmp414 * _tmp963 - _tmp418 * _tmp960 + _tmp421 * _tmp961 + _tmp424 * _tmp962 - _tmp660 * _tmp958 - _tmp662 * _tmp964 - _tmp876 + _tmp966 * (_tmp662 + _tmp965) + _tmp968 * (_tmp954 - _tmp430 * shoulder_pan_dot + _tmp972) + _tmp969 * (_tmp170 - _tmp1 * _tmp21 * _tmp940 + _tmp942) + _tmp971 * (_tmp424 * _tmp970 - _tmp428 * _tmp624 + _tmp955 + 23 * _tmp972)
    _out_2_0 = 1 / 4232000000 * _tmp101 * _tmp414 + 1 / 5000000000000 * _tmp144 * _tmp167 + 1 / 5000000000000 * _tmp161 * _tmp168 + 1 / 5000000000000 * _tmp169 * _tmp171 + 1 / 4232000000 * _tmp30 * _tmp418 - 1 / 115000000000000 * _tmp959 + _tmp973 * (-_tmp624 * _tmp951 - _tmp63 * _tmp949) + 1 / 57500000000000 * elbow_dot * (_tmp168 * _tmp970 - _tmp388 * _tmp624 + _tmp667) + 3 / 423200000 * left_wheel_dot * right_wheel_dot * (_tmp20 * _tmp883 - 2 * _tmp899) + 1 / 57500000000000 * shoulder_lift_dot * (_tmp667 - _tmp407 * _tmp624) + 1 / 57500000000000 * wrist_1_dot * (_tmp362 * _tmp624 + _tmp955)
    _out_3_0 = _tmp407*_tmp679 - _tmp408*_tmp977 + _tmp409*_tmp975 + _tmp430*_tmp974 - _tmp464*_tmp675*_tmp978 + _tmp486 - _tmp672*_tmp976
    _out_4_0 = _tmp171*_tmp976 + _tmp388*_tmp679 - _tmp391*_tmp977 + _tmp399*_tmp975 + _tmp428*_tmp974 + _tmp486 - 2970117/80000000*_tmp675*_tmp943
    _out_5_0 = 1 / 115000000000000 * _tmp362 * (10 * _tmp678 * shoulder_pan_dot - 23 * _tmp105) + _tmp363 * _tmp977 - _tmp374 * _tmp975 - _tmp425 * _tmp974 + _tmp486 + _tmp978 * (1569 * _tmp0 * _tmp672 + _tmp171 * _tmp464)
    _out_6_0 = (1/2645000000000000)*_tmp15*(83427634273*_tmp217*_tmp682 + 1058*_tmp633*_tmp946 + 44133218530417*_tmp681*_tmp948) - _tmp624*_tmp854*_tmp945 + _tmp973*(_tmp496*_tmp624 - 1918835588279*_tmp887*wrist_2_dot)
    _out_7_0 = (83427634273/5000000000000)*_tmp17*_tmp886*(_tmp16 + _tmp483*_tmp681) + (83427634273/2645000000000000)*_tmp236*_tmp682 - 1/57500000000000*_tmp496*_tmp624*wrist_2_dot - _tmp854*_tmp950*(_tmp633*_tmp949 + _tmp947)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0, _out_6_0, _out_7_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("8d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 8). Operations after CSE: 783.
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
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (8,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (8,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_BIAS_CONSTANTS[0]
        _REDUCED_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((8,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m_wrist_3_link, _, = _p
    _k0 = 70987500.0 * m_wrist_3_link
    _k1 = 371264625000.0 * m_wrist_3_link
    _tmp576 = 814093425000.0*m_wrist_3_link
    _k2 = _tmp576 + 4114545784965.0
    _k3 = 201131250000.0 * m_wrist_3_link
    _tmp484 = 1712563500.0*m_wrist_3_link + 2763914083.0
    _tmp586 = 125.0*_tmp484
    _k4 = 1250.0 * (185555000.0 * m_wrist_3_link + 1599131051.0)
    _tmp488 = 784500.0*m_wrist_3_link + 3050111.0
    _k5 = 5750000.0 * (85000.0 * m_wrist_3_link + 870613.0)
    _tmp592 = -44793112500.0*m_wrist_3_link
    _k6 = _tmp592 + 1082472444690.0
    _k7 = 92816156250.0 * m_wrist_3_link
    _k8 = _tmp576 + 1730760784965.0
    _k9 = 118312500.0 * m_wrist_3_link
    _tmp599 = 185632312500.0*m_wrist_3_link
    _tmp602 = 25000.0*m_wrist_3_link
    _k10 = 873662037500.0 * m_wrist_3_link
    _tmp607 = 100.0*m_wrist_3_link
    _k11 = 3750000.0 * m_wrist_3_link
    _tmp532 = 109150.0*m_wrist_3_link + 1329671.0
    _k12 = 1062500.0 * _tmp488
    _k13 = 850000.0 * m_wrist_3_link + 8706130.0
    _k14 = 750000.0 * _tmp532
    _k15 = 12506620375000.0 * m_wrist_3_link + 243581279372853.0
    _k16 = 7216620375000.0 * m_wrist_3_link + 11847539372853.0
    _k17 = 1855550000.0 * m_wrist_3_link + 15991310510.0
    _k18 = 100.0 * m_wrist_3_link
    _k19 = 12500.0 * m_wrist_3_link
    _k20 = 125000.0 * m_wrist_3_link
    return (_k0, _k1, _tmp576, _k2, _k3, _tmp484, _tmp586, _k4, _tmp488, _k5, _tmp592, _k6, _k7, _k8, _k9, _tmp599, _tmp602, _k10, _tmp607, _k11, _tmp532, _k12, _k13, _k14, _k15, _k16, _k17, _k18, _k19, _k20,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, _, = _p
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _k0, _k1, _tmp576, _k2, _k3, _tmp484, _tmp586, _k4, _tmp488, _k5, _tmp592, _k6, _k7, _k8, _k9, _tmp599, _tmp602, _k10, _tmp607, _k11, _tmp532, _k12, _k13, _k14, _k15, _k16, _k17, _k18, _k19, _k20, = _c[1]
    _tmp0 = math.cos(wrist_2)
    _tmp3 = math.sin(wrist_2)
    _tmp4 = math.cos(wrist_3)
    _tmp8 = (_tmp4*_tmp4)
    _tmp11 = (_tmp0*_tmp0)
    _tmp458 = _tmp8 - 1.0
    _tmp15 = math.sin(wrist_1)
    _tmp567 = 83427634273.0*_tmp8
    _tmp568 = _tmp11*_tmp458
    _tmp569 = 83427634273.0*_tmp568
    _tmp18 = _tmp567 - _tmp569
    _tmp19 = _tmp18 + _k0 * (2615.0 * _tmp15 - 631.0) - 1280837555310.0
    _tmp21 = math.cos(wrist_1)
    _tmp22 = math.cos(shoulder_lift)
    _tmp23 = math.sin(elbow)
    _tmp26 = math.cos(elbow)
    _tmp27 = math.sin(shoulder_lift)
    _tmp570 = _tmp22*_tmp23
    _tmp571 = _tmp26*_tmp27
    _tmp572 = _tmp570 + _tmp571
    _tmp573 = _tmp23*_tmp27
    _tmp556 = _tmp22*_tmp26 - _tmp573
    _tmp574 = _tmp15*_tmp556 + _tmp21*_tmp572
    _tmp37 = _k1 * _tmp15 + _tmp18
    _tmp38 = _tmp37 - _k2
    _tmp577 = _tmp21*_tmp23
    _tmp43 = _k3 * (_tmp15 * _tmp26 + _tmp577)
    _tmp473 = _tmp567 + 1182782365727.0
    _tmp578 = _tmp4*math.sin(wrist_3)
    _tmp579 = _tmp0*_tmp578
    _tmp580 = 83427634273.0*_tmp579
    _tmp477 = _tmp23*_tmp473 + _tmp26*_tmp580
    _tmp478 = _tmp23*_tmp580 - _tmp26*_tmp473
    _tmp52 = _tmp15*(_tmp22*_tmp477 - _tmp27*_tmp478) + _tmp21*(_tmp22*_tmp478 + _tmp27*_tmp477)
    _tmp558 = _tmp21 * _tmp556 - _tmp15 * _tmp572
    _tmp581 = _tmp558*m_wrist_3_link
    _tmp582 = 51655237500.0*_tmp581
    _tmp583 = _tmp558*_tmp578
    _tmp584 = _tmp0*_tmp458
    _tmp585 = 83427634273.0*_tmp3
    _tmp629 = _tmp574*_tmp584 + _tmp583
    _tmp83 = _tmp585 * _tmp629 - _tmp582
    _tmp89 = _tmp582 - _tmp585*_tmp629
    _tmp90 = _tmp572*_tmp586 + _tmp89
    _tmp93 = _k4 * _tmp27 + _tmp90
    _tmp94 = math.cos(shoulder_pan)
    _tmp100 = math.sin(shoulder_pan)
    _tmp114 = _tmp89 - 70987500000.0 * _tmp100 * _tmp581
    _tmp490 = _tmp488*_tmp572
    _tmp587 = 189300.0*_tmp581
    _tmp588 = _tmp490 + _tmp587
    _tmp589 = 575000.0*_tmp588*_tmp94
    _tmp590 = 375000.0*_tmp100
    _tmp138 = _tmp90 - _tmp588 * _tmp590
    _tmp142 = _k5 * _tmp27 * _tmp94 + _tmp589
    _tmp143 = (_tmp26*_tmp26)
    _tmp146 = (_tmp21*_tmp21)
    _tmp148 = (_tmp22*_tmp22)
    _tmp630 = 2.0*_tmp146
    _tmp496 = _tmp630 - 1.0
    _tmp501 = -_tmp567 - _tmp592
    _tmp502 = _tmp501 - _tmp569 - 1082472444690.0
    _tmp593 = _tmp567 + _tmp569
    _tmp504 = _k6 + _tmp593
    _tmp505 = 631.0*_tmp15 - 2615.0
    _tmp594 = _tmp21*_tmp580
    _tmp507 = 4.0 * _tmp15 * (_tmp594 + _k7)
    _tmp508 = _tmp502*_tmp630 + _tmp593
    _tmp563 = _k8 + -_tmp507
    _tmp509 = _tmp508 - _tmp563
    _tmp596 = _tmp505*m_wrist_3_link
    _tmp597 = 2.0*_tmp143
    _tmp598 = _tmp496*_tmp580
    _tmp510 = _tmp27 * (_tmp21 * (_tmp15 * (_tmp502 * _tmp597 + _tmp504) + _k9 * (-3138.0 * _tmp143 - 1700.0 * _tmp26 + 1569.0)) + _tmp23 * (_tmp26 * _tmp509 + 318750000.0 * _tmp596 - 3240742937500.0) + _tmp598 * (1.0 - _tmp597))
    _tmp512 = _tmp26*(_tmp21*(_tmp15*_tmp504 + _tmp599) + _tmp598)
    _tmp600 = _tmp15*_tmp21*_tmp579
    _tmp601 = 16090500.0*_tmp577
    _tmp520 = _tmp148*(4.0*_tmp26*(_tmp23*(_tmp21*(_tmp15*_tmp502 - _tmp599) - _tmp598) - 159375000.0*_tmp596 + 1620371468750.0) + _tmp508 + _tmp597*(_tmp504*_tmp630 + _tmp563 - _tmp593) + 333710537092.0*_tmp600 + _tmp602*(14850585.0*_tmp15 - _tmp601 + 3561263.0) + 6874639719585.0)
    _tmp603 = _tmp143*_tmp509
    _tmp604 = _tmp146*_tmp504
    _tmp521 = _tmp520 + _tmp603 + _tmp604 + 4991599270617.0
    _tmp302 = 2.0 * _tmp22 * _tmp510 - 2.0 * _tmp15 * (_tmp594 + _tmp599) + 2.0 * _tmp23 * _tmp512 + _tmp521 - _tmp569 + _k10
    _tmp605 = _tmp26*_tmp505
    _tmp606 = 1893.0*_tmp577 + 3.0*_tmp605 - 8500.0
    _tmp527 = 3050111.0*_tmp26 + 8706130.0
    _tmp528 = _tmp527 - _tmp606*_tmp607
    _tmp530 = _tmp27*(300.0*_tmp596 - 3050111.0)
    _tmp608 = 375000.0*_tmp94
    _tmp531 = 20.0 * _tmp22 * (_tmp510 + _tmp528 * _tmp608) - 19945065000000.0 * _tmp100 + 20.0 * _tmp23 * (_tmp512 + _tmp530 * _tmp608) + 10.0 * _tmp520 - 834276342730.0 * _tmp568 - 1668552685460.0 * _tmp600 + 10.0 * _tmp603 + 10.0 * _tmp604
    _tmp609 = _tmp21*_tmp571*_tmp94
    _tmp439 = _tmp531 - _k11 * (436600.0 * _tmp100 + 990039.0 * _tmp15 + 378600.0 * _tmp609)
    _tmp566 = _tmp23 * _tmp505 - 631.0 * _tmp21 * _tmp26
    _tmp610 = _tmp22*_tmp527
    _tmp611 = 3050111.0*_tmp573
    _tmp612 = 3.0*_tmp566
    _tmp613 = _tmp27*_tmp612
    _tmp631 = _tmp22*_tmp606 - _tmp613
    _tmp539 = _tmp100 * (_tmp610 - _tmp607 * _tmp631 - _tmp611)
    _tmp614 = _tmp532*_tmp94
    _tmp456 = 575000.0*_tmp539 + 1150000.0*_tmp614
    _tmp457 = 11500000.0*_tmp539 + 23000000.0*_tmp614
    _tmp615 = _tmp0*wrist_3_dot
    _tmp616 = _tmp3*_tmp578*wrist_2_dot
    _tmp544 = 171364731454.0*_tmp615 + 166855268546.0*_tmp616
    _tmp617 = 2.0*wrist_1_dot
    _tmp618 = _tmp3*_tmp574*wrist_3_dot
    _tmp632 = _tmp52*wrist_2_dot
    _tmp619 = 92.0*_tmp632
    _tmp620 = 7882777646884.0*_tmp618
    _tmp621 = 108847500000.0*_tmp581*_tmp94
    _tmp622 = 92.0*wrist_1_dot
    _tmp623 = 92.0*shoulder_lift_dot
    _tmp624 = 92.0*shoulder_pan_dot
    _tmp625 = 29701170.0*_tmp15
    _tmp626 = 187500.0*_tmp94
    _out_0_0 = 1 / 10000000000000 * _tmp473 * (wrist_2_dot * wrist_2_dot) + 1 / 230000000000000 * elbow_dot * (-46.0 * _tmp19 * wrist_1_dot - 23.0 * _tmp38 * elbow_dot + 3941388823442.0 * _tmp615 + 3837671176558.0 * _tmp616 + 46.0 * _tmp90 * shoulder_pan_dot + 10.0 * left_wheel_dot * (-_tmp138 - _tmp589) + 10.0 * right_wheel_dot * (_tmp138 - _tmp589) + 46.0 * shoulder_lift_dot * (_k12 * _tmp26 - _tmp38 - _tmp43)) + 1 / 2116000000000000 * left_wheel_dot * (_tmp620 - _tmp619 + _tmp622 * (-_tmp114 - _tmp621) + _tmp623 * (375000.0 * _tmp100 * (_tmp27 * (_k13 + _tmp26 * _tmp488) + _tmp488 * _tmp570 + _tmp587) - _tmp142 - _tmp93) + _tmp624 * (_k14 * _tmp100 - _tmp302 - _tmp456 + _tmp608 * (_tmp607 * _tmp631 - _tmp610 + _tmp611)) + left_wheel_dot * (_k15 + _tmp439 + _tmp457) + 2.0 * right_wheel_dot * (-_tmp439 - _k16)) + 1 / 2116000000000000 * right_wheel_dot * (_tmp619 - _tmp620 + _tmp622 * (_tmp114 - _tmp621) + _tmp623 * (125.0 * _tmp27 * (_k17 + _tmp26 * _tmp484) - _tmp142 + _tmp570 * _tmp586 + _tmp590 * (-_tmp27 * _tmp527 - 3050111.0 * _tmp570 + _k18 * (_tmp22 * _tmp612 + _tmp27 * _tmp606)) - _tmp83) + _tmp624 * (2.0 * _tmp22 * (_tmp510 + _tmp528 * _tmp626) - 997253250000.0 * _tmp100 + 2.0 * _tmp23 * (_tmp512 + _tmp530 * _tmp626) - _tmp456 + _tmp521 - _tmp569 - 166855268546.0 * _tmp600 + _k19 * (-6549000.0 * _tmp100 - 5679000.0 * _tmp609 - _tmp625 + 69892963.0)) + right_wheel_dot * (_tmp531 - _tmp457 + _k20 * (-13098000.0 * _tmp100 - 11358000.0 * _tmp609 - _tmp625 + 100052963.0) + 243581279372853.0)) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp544 + _tmp617 * (-_tmp19 - _tmp43) + 2.0 * _tmp93 * shoulder_pan_dot + shoulder_lift_dot * (6481485875000.0 * _tmp26 - _tmp37 + _tmp602 * (-_tmp601 - 25500.0 * _tmp605 + 68688737.0) + 12795483289515.0)) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp302 * shoulder_pan_dot - _tmp617 * _tmp83 - 171364731454.0 * _tmp618 + 2.0 * _tmp632) + 1 / 10000000000000 * wrist_1_dot * (_tmp544 + wrist_1_dot * (_tmp501 + _tmp569 + 1280837555310.0)) + 85682365727 / 10000000000000 * (wrist_3_dot * wrist_3_dot)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, _, = _p
    _tmp0 = np.cos(wrist_2)
    _tmp3 = np.sin(wrist_2)
    _tmp4 = np.cos(wrist_3)
    _tmp8 = _tmp4**2
    _tmp11 = _tmp0**2
    _tmp458 = _tmp8 - 1
    _tmp15 = np.sin(wrist_1)
    _tmp567 = 83427634273*_tmp8
    _tmp568 = _tmp11*_tmp458
    _tmp569 = 83427634273*_tmp568
    _tmp18 = _tmp567 - _tmp569
    _tmp19 = _tmp18 + 70987500*m_wrist_3_link*(2615*_tmp15 - 631) - 1280837555310
    _tmp21 = np.cos(wrist_1)
    _tmp22 = np.cos(shoulder_lift)
    _tmp23 = np.sin(elbow)
    _tmp26 = np.cos(elbow)
    _tmp27 = np.sin(shoulder_lift)
    _tmp570 = _tmp22*_tmp23
    _tmp571 = _tmp26*_tmp27
    _tmp572 = _tmp570 + _tmp571
    _tmp573 = _tmp23*_tmp27
    _tmp556 = _tmp22*_tmp26 - _tmp573
    _tmp574 = _tmp15*_tmp556 + _tmp21*_tmp572
    _tmp37 = 371264625000 * m_wrist_3_link * _tmp15 + _tmp18
    _tmp576 = 814093425000*m_wrist_3_link
    _tmp38 = _tmp37 - (_tmp576 + 4114545784965)
    _tmp577 = _tmp21*_tmp23
    _tmp43 = 201131250000*m_wrist_3_link*(_tmp15*_tmp26 + _tmp577)
    _tmp473 = _tmp567 + 1182782365727
    _tmp578 = _tmp4*np.sin(wrist_3)
    _tmp579 = _tmp0*_tmp578
    _tmp580 = 83427634273*_tmp579
    _tmp477 = _tmp23*_tmp473 + _tmp26*_tmp580
    _tmp478 = _tmp23*_tmp580 - _tmp26*_tmp473
    _tmp52 = _tmp15*(_tmp22*_tmp477 - _tmp27*_tmp478) + _tmp21*(_tmp22*_tmp478 + _tmp27*_tmp477)
    _tmp558 = _tmp21 * _tmp556 - _tmp15 * _tmp572
    _tmp581 = _tmp558*m_wrist_3_link
    _tmp582 = 51655237500*_tmp581
    _tmp583 = _tmp558*_tmp578
    _tmp584 = _tmp0*_tmp458
    _tmp585 = 83427634273*_tmp3
    _tmp629 = _tmp574*_tmp584 + _tmp583
    _tmp83 = _tmp585 * _tmp629 - _tmp582
    _tmp89 = _tmp582 - _tmp585*_tmp629
    _tmp484 = 1712563500*m_wrist_3_link + 2763914083
    _tmp586 = 125*_tmp484
    _tmp90 = _tmp572*_tmp586 + _tmp89
    _tmp93 = 1250 * (185555000 * m_wrist_3_link + 1599131051) * _tmp27 + _tmp90
    _tmp94 = np.cos(shoulder_pan)
    _tmp100 = np.sin(shoulder_pan)
    _tmp114 = _tmp89 - 70987500000 * _tmp100 * _tmp581
    _tmp488 = 784500*m_wrist_3_link + 3050111
    _tmp490 = _tmp488*_tmp572
    _tmp587 = 189300*_tmp581
    _tmp588 = _tmp490 + _tmp587
    _tmp589 = 575000*_tmp588*_tmp94
    _tmp590 = 375000*_tmp100
    _tmp138 = _tmp90 - _tmp588 * _tmp590
    _tmp142 = 5750000 * (85000 * m_wrist_3_link + 870613) * _tmp27 * _tmp94 + _tmp589
    _tmp143 = _tmp26**2
    _tmp146 = _tmp21**2
    _tmp148 = _tmp22**2
    _tmp630 = 2*_tmp146
    _tmp496 = _tmp630 - 1
    _tmp592 = -44793112500*m_wrist_3_link
    _tmp501 = -_tmp567 - _tmp592
    _tmp502 = _tmp501 - _tmp569 - 1082472444690
    _tmp593 = _tmp567 + _tmp569
    _tmp504 = _tmp592 + 1082472444690 + _tmp593
    _tmp505 = 631*_tmp15 - 2615
    _tmp594 = _tmp21*_tmp580
    _tmp507 = 4*_tmp15*(_tmp594 + 92816156250*m_wrist_3_link)
    _tmp508 = _tmp502*_tmp630 + _tmp593
    _tmp563 = _tmp576 + 1730760784965 + -_tmp507
    _tmp509 = _tmp508 - _tmp563
    _tmp596 = _tmp505*m_wrist_3_link
    _tmp597 = 2*_tmp143
    _tmp598 = _tmp496*_tmp580
    _tmp510 = _tmp27*(_tmp21*(_tmp15*(_tmp502*_tmp597 + _tmp504) + 118312500*m_wrist_3_link*(-3138*_tmp143 - 1700*_tmp26 + 1569)) + _tmp23*(_tmp26*_tmp509 + 318750000*_tmp596 - 3240742937500) + _tmp598*(1 - _tmp597))
    _tmp599 = 185632312500*m_wrist_3_link
    _tmp512 = _tmp26*(_tmp21*(_tmp15*_tmp504 + _tmp599) + _tmp598)
    _tmp600 = _tmp15*_tmp21*_tmp579
    _tmp601 = 16090500*_tmp577
    _tmp602 = 25000*m_wrist_3_link
    _tmp520 = _tmp148*(4*_tmp26*(_tmp23*(_tmp21*(_tmp15*_tmp502 - _tmp599) - _tmp598) - 159375000*_tmp596 + 1620371468750) + _tmp508 + _tmp597*(_tmp504*_tmp630 + _tmp563 - _tmp593) + 333710537092*_tmp600 + _tmp602*(14850585*_tmp15 - _tmp601 + 3561263) + 6874639719585)
    _tmp603 = _tmp143*_tmp509
    _tmp604 = _tmp146*_tmp504
    _tmp521 = _tmp520 + _tmp603 + _tmp604 + 4991599270617
    _tmp302 = 2 * _tmp22 * _tmp510 - 2 * _tmp15 * (_tmp594 + _tmp599) + 2 * _tmp23 * _tmp512 + _tmp521 - _tmp569 + 873662037500 * m_wrist_3_link
    _tmp605 = _tmp26*_tmp505
    _tmp606 = 1893*_tmp577 + 3*_tmp605 - 8500
    _tmp527 = 3050111*_tmp26 + 8706130
    _tmp607 = 100*m_wrist_3_link
    _tmp528 = _tmp527 - _tmp606*_tmp607
    _tmp530 = _tmp27*(300*_tmp596 - 3050111)
    _tmp608 = 375000*_tmp94
    _tmp531 = 20 * _tmp22 * (_tmp510 + _tmp528 * _tmp608) - 19945065000000 * _tmp100 + 20 * _tmp23 * (_tmp512 + _tmp530 * _tmp608) + 10 * _tmp520 - 834276342730 * _tmp568 - 1668552685460 * _tmp600 + 10 * _tmp603 + 10 * _tmp604
    _tmp609 = _tmp21*_tmp571*_tmp94
    _tmp439 = _tmp531 - 3750000*m_wrist_3_link*(436600*_tmp100 + 990039*_tmp15 + 378600*_tmp609)
    _tmp532 = 109150*m_wrist_3_link + 1329671
    _tmp566 = _tmp23 * _tmp505 - 631 * _tmp21 * _tmp26
    _tmp610 = _tmp22*_tmp527
    _tmp611 = 3050111*_tmp573
    _tmp612 = 3*_tmp566
    _tmp613 = _tmp27*_tmp612
    _tmp631 = _tmp22*_tmp606 - _tmp613
    _tmp539 = _tmp100 * (_tmp610 - _tmp607 * _tmp631 - _tmp611)
    _tmp614 = _tmp532*_tmp94
    _tmp456 = 575000*_tmp539 + 1150000*_tmp614
    _tmp457 = 11500000*_tmp539 + 23000000*_tmp614
    _tmp615 = _tmp0*wrist_3_dot
    _tmp616 = _tmp3*_tmp578*wrist_2_dot
    _tmp544 = 171364731454*_tmp615 + 166855268546*_tmp616
    _tmp617 = 2*wrist_1_dot
    _tmp618 = _tmp3*_tmp574*wrist_3_dot
    _tmp632 = _tmp52*wrist_2_dot
    _tmp619 = 92*_tmp632
    _tmp620 = 7882777646884*_tmp618
    _tmp621 = 108847500000*_tmp581*_tmp94
    _tmp622 = 92*wrist_1_dot
    _tmp623 = 92*shoulder_lift_dot
    _tmp624 = 92*shoulder_pan_dot
    _tmp625 = 29701170*_tmp15
    _tmp626 = 187500*_tmp94
    _out_0_0 = 1 / 10000000000000 * _tmp473 * wrist_2_dot ** 2 + 1 / 230000000000000 * elbow_dot * (-46 * _tmp19 * wrist_1_dot - 23 * _tmp38 * elbow_dot + 3941388823442 * _tmp615 + 3837671176558 * _tmp616 + 46 * _tmp90 * shoulder_pan_dot + 10 * left_wheel_dot * (-_tmp138 - _tmp589) + 10 * right_wheel_dot * (_tmp138 - _tmp589) + 46 * shoulder_lift_dot * (1062500 * _tmp488 * _tmp26 - _tmp38 - _tmp43)) + 1 / 2116000000000000 * left_wheel_dot * (_tmp620 - _tmp619 + _tmp622 * (-_tmp114 - _tmp621) + _tmp623 * (375000 * _tmp100 * (_tmp27 * (850000 * m_wrist_3_link + 8706130 + _tmp26 * _tmp488) + _tmp488 * _tmp570 + _tmp587) - _tmp142 - _tmp93) + _tmp624 * (750000 * _tmp532 * _tmp100 - _tmp302 - _tmp456 + _tmp608 * (_tmp607 * _tmp631 - _tmp610 + _tmp611)) + left_wheel_dot * (12506620375000 * m_wrist_3_link + 243581279372853 + _tmp439 + _tmp457) + 2 * right_wheel_dot * (-_tmp439 - (7216620375000 * m_wrist_3_link + 11847539372853))) + 1 / 2116000000000000 * right_wheel_dot * (_tmp619 - _tmp620 + _tmp622 * (_tmp114 - _tmp621) + _tmp623 * (125 * _tmp27 * (1855550000 * m_wrist_3_link + 15991310510 + _tmp26 * _tmp484) - _tmp142 + _tmp570 * _tmp586 + _tmp590 * (-_tmp27 * _tmp527 - 3050111 * _tmp570 + 100 * m_wrist_3_link * (_tmp22 * _tmp612 + _tmp27 * _tmp606)) - _tmp83) + _tmp624 * (2 * _tmp22 * (_tmp510 + _tmp528 * _tmp626) - 997253250000 * _tmp100 + 2 * _tmp23 * (_tmp512 + _tmp530 * _tmp626) - _tmp456 + _tmp521 - _tmp569 - 166855268546 * _tmp600 + 12500 * m_wrist_3_link * (-6549000 * _tmp100 - 5679000 * _tmp609 - _tmp625 + 69892963)) + right_wheel_dot * (_tmp531 - _tmp457 + 125000 * m_wrist_3_link * (-13098000 * _tmp100 - 11358000 * _tmp609 - _tmp625 + 100052963) + 243581279372853)) + 1 / 10000000000000 * shoulder_lift_dot * (_tmp544 + _tmp617 * (-_tmp19 - _tmp43) + 2 * _tmp93 * shoulder_pan_dot + shoulder_lift_dot * (6481485875000 * _tmp26 - _tmp37 + _tmp602 * (-_tmp601 - 25500 * _tmp605 + 68688737) + 12795483289515)) + 1 / 10000000000000 * shoulder_pan_dot * (_tmp302 * shoulder_pan_dot - _tmp617 * _tmp83 - 171364731454 * _tmp618 + 2 * _tmp632) + 1 / 10000000000000 * wrist_1_dot * (_tmp544 + wrist_1_dot * (_tmp501 + _tmp569 + 1280837555310)) + 85682365727 / 10000000000000 * wrist_3_dot ** 2
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 486.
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
    m_wrist_3_link, _, = _p
    _tmp60 = m_wrist_3_link + 21403/500
    _k0 = 4707 / 80000000 * m_wrist_3_link
    _tmp234 = (3583449/400000000)*m_wrist_3_link
    _k1 = _tmp234 + 405328071691 / 2500000000000
    _cr3 = _tmp234 + 320773071691/2500000000000
    _cr5 = (93/1000)*m_wrist_3_link + 113367/1000000
    _tmp235 = (8649/1000000)*m_wrist_3_link
    _k2 = _tmp235 + 121715886531 / 1000000000000
    _k3 = 176049 / 20000000 * m_wrist_3_link
    _k4 = _tmp235 + 229963131 / 1000000000
    _k5 = 3 / 20000 * m_wrist_3_link
    _tmp243 = (1893/20000)*m_wrist_3_link
    _k6 = 32181 / 400000 * m_wrist_3_link
    _k7 = 2970117.0 * m_wrist_3_link
    _k8 = -1569 / 4000 * _cr5
    _cr21 = _cr5 - 1197/10000*m_wrist_3_link - 5641461/10000000
    _tmp50 = (2717/10000)*_cr21 + (7382089/400000000)*m_wrist_3_link
    _tmp251 = -1197/5000*_cr5
    _k9 = _tmp251 + 19495309 / 100000000 * m_wrist_3_link + 45092894727 / 25000000000
    _tmp254 = (2265921/200000000)*m_wrist_3_link
    _k10 = 32181.0 * m_wrist_3_link
    _k11 = 289 / 1600 * m_wrist_3_link + 173618750091 / 100000000000
    _k12 = -17 / 40 * _cr5 + 95904837 / 400000000
    _k13 = _tmp251 + 1432809 / 100000000 * m_wrist_3_link + 8263568817 / 100000000000
    _cr30 = _cr21 + (2717/20000)*m_wrist_3_link + 17804501/10000000
    _k14 = _tmp50 + 49706829217 / 200000000000
    _k15 = 2970117 / 80000000 * m_wrist_3_link
    _k16 = 32181 / 800000 * m_wrist_3_link
    _k17 = 9 / 400 * m_wrist_3_link + 1497801666667 / 1000000000000
    _k18 = 1 / 400 * _tmp60 + 1 / 200
    _k19 = 1 / 400 * _tmp60
    _Mr_7_7 = 85682365727/5000000000000
    return (_tmp60, _k0, _tmp234, _k1, _cr3, _cr5, _tmp235, _k2, _k3, _k4, _k5, _tmp243, _k6, _k7, _k8, _cr21, _tmp50, _tmp251, _k9, _tmp254, _k10, _k11, _k12, _k13, _cr30, _k14, _k15, _k16, _k17, _k18, _k19, _Mr_7_7,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, left_wheel, right_wheel, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, g, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp60, _k0, _tmp234, _k1, _cr3, _cr5, _tmp235, _k2, _k3, _k4, _k5, _tmp243, _k6, _k7, _k8, _cr21, _tmp50, _tmp251, _k9, _tmp254, _k10, _k11, _k12, _k13, _cr30, _k14, _k15, _k16, _k17, _k18, _k19, _Mr_7_7, = _c[1]
    _tmp1 = math.sin(wrist_3)
    _tmp3 = math.cos(wrist_3)
    _tmp6 = math.cos(wrist_2)
    _tmp8 = math.sin(wrist_2)
    _tmp12 = math.cos(wrist_1)
    _tmp14 = math.sin(wrist_1)
    _tmp24 = math.cos(elbow)
    _tmp26 = math.sin(elbow)
    _tmp39 = math.sin(shoulder_lift)
    _tmp41 = math.cos(shoulder_lift)
    _tmp54 = math.cos(shoulder_pan)
    _tmp56 = math.sin(shoulder_pan)
    _tmp61 = math.sin(left_wheel)
    _tmp62 = math.sin(right_wheel)
    _tmp63 = math.cos(left_wheel)
    _tmp64 = math.cos(right_wheel)
    _tmp67 = -5/23*left_wheel_dot + (5/23)*right_wheel_dot
    _tmp79 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp113 = math.cos(yaw)
    _tmp114 = math.sin(yaw)
    _tmp21 = _k0 * (2615.0 - 1262.0 * _tmp14) + 566741645931 / 1000000000000
    _tmp140 = (85682365727/5000000000000)*(_tmp1*_tmp1) + (16911/500000)*(_tmp3*_tmp3)
    _cr1 = _k1 + -_tmp140
    _cr4 = _tmp140 + 10971/50000
    _tmp142 = (_tmp6*_tmp6)
    _tmp143 = (_tmp8*_tmp8)
    _cr6 = _k2 + _cr1 * _tmp142 + _cr3 * _tmp143
    _cr7 = _tmp6*_tmp8*(_cr1 - _cr3)
    _tmp236 = (83427634273/5000000000000)*_tmp1*_tmp3
    _tmp237 = _tmp236*_tmp6
    _tmp238 = _tmp12*_tmp237
    _tmp19 = _tmp238 - _cr6 * _tmp14
    _cr9 = _cr1*(1.0 - _tmp142) + _cr3*(1.0 - _tmp143) + 111172755531/1000000000000
    _tmp239 = _tmp236*_tmp8
    _cr10 = _tmp239 - _k3
    _tmp22 = _cr10*_tmp12 - _cr7*_tmp14
    _tmp23 = _cr10*_tmp14 + _cr7*_tmp12
    _cr11 = _k4 + _cr4
    _tmp240 = -_tmp14*_tmp237
    _tmp17 = _cr11*_tmp12 + _tmp240
    _cr13 = _k5 * (2615.0 - 631.0 * _tmp14) + 3050111 / 2000000
    _tmp241 = _cr13*_tmp26
    _tmp242 = _tmp12*_tmp24
    _tmp28 = _tmp241 + _tmp242*_tmp243
    _tmp244 = _cr13*_tmp24
    _tmp245 = _tmp12*_tmp26
    _tmp36 = 17 / 20 * _tmp244 - _k6 * _tmp245
    _tmp246 = _tmp12*_tmp17
    _tmp247 = _tmp14*_tmp19
    _cr14 = _tmp21 + _tmp246 - _tmp247
    _cr16 = -1 / 80000000 * _tmp12 * (80000000.0 * _tmp19 + _k7) - _tmp14 * _tmp17
    _tmp32 = _cr16 * _tmp24 - _cr14 * _tmp26
    _cr17 = _cr9 + _tmp21
    _cr18 = _k8 - _tmp23
    _tmp248 = _tmp22*_tmp24
    _tmp37 = _cr18*_tmp26 + _tmp248
    _tmp249 = _tmp22*_tmp26
    _tmp38 = _cr18*_tmp24 - _tmp249
    _cr19 = _cr11 + _cr6 - _tmp246 + _tmp247 + 819/200000
    _tmp34 = _cr19 * _tmp24 - _cr16 * _tmp26
    _tmp157 = m_wrist_3_link*(8500.0 - 1893.0*_tmp245)
    _cr22 = (1/20000)*_tmp157 + _tmp244 + 870613/200000
    _tmp42 = _tmp28 * _tmp39 - _cr22 * _tmp41
    _tmp250 = _tmp28*_tmp41
    _tmp45 = -_cr22*_tmp39 - _tmp250
    _tmp252 = _tmp26*_tmp32
    _tmp253 = _tmp24*_tmp34
    _cr23 = _k9 + _cr14 + _cr19 + _tmp252 - _tmp253 + _tmp36
    _cr24 = (1197/10000)*_tmp241 + _tmp242*_tmp254 + _tmp37
    _cr25 = 1 / 800000 * _tmp24 * (800000.0 * _tmp32 - _k10 * _tmp12) + 1 / 40 * _tmp26 * (40.0 * _tmp34 - 17.0 * _cr13)
    _tmp48 = _cr25 * _tmp41 - _cr23 * _tmp39
    _cr26 = _k11 + _cr17 + _tmp36
    _cr27 = _k12 + 1197 / 200000000 * _tmp157 + 1197 / 10000 * _tmp244 + _tmp38
    _cr28 = _k13 - _tmp252 + _tmp253
    _tmp46 = _cr28 * _tmp41 - _cr25 * _tmp39
    _tmp255 = _cr30*_tmp56
    _tmp256 = _tmp42*_tmp54
    _tmp58 = -_tmp255 - _tmp256
    _tmp59 = _cr30*_tmp54 - _tmp42*_tmp56
    _cr37 = _k14 + _cr23 + _cr28 + _tmp39 * _tmp48 - _tmp41 * _tmp46
    _cr45 = _cr37 + (3/20)*_tmp58
    _tmp257 = (5/23)*_cr45
    _tmp258 = (1/20)*_tmp59
    _tmp122 = -_tmp257 - _tmp258
    _tmp136 = _tmp257 - _tmp258
    _cr49 = -_cr24*_tmp41 - _cr27*_tmp39 - 2717/20000*_tmp45
    _tmp259 = (3/20)*_tmp56
    _cr54 = _cr49 + _tmp259*_tmp45
    _tmp260 = (5/23)*_cr54
    _tmp125 = 1 / 20 * _tmp45 * _tmp54 - _tmp260
    _tmp261 = (1/20)*_tmp54
    _tmp137 = _tmp260 + _tmp261*_tmp45
    _cr55 = _tmp244 - _tmp243 * _tmp245
    _cr57 = (1197/10000)*_tmp28 + _tmp37
    _cr58 = _cr17 + (17/40)*_cr55
    _cr59 = (1197/10000)*_cr55 + _tmp38
    _cr60 = -_cr55*_tmp39 - _tmp250
    _cr63 = -_cr57*_tmp41 - _cr59*_tmp39 - 2717/20000*_cr60
    _cr68 = _cr60*_tmp259 + _cr63
    _tmp262 = (5/23)*_cr68
    _tmp263 = _cr60*_tmp261
    _tmp128 = _tmp263 - _tmp262
    _tmp138 = _tmp262 + _tmp263
    _cr72 = _cr9 - _k15 * _tmp14
    _tmp171 = _tmp14*_tmp24 + _tmp245
    _tmp172 = _tmp242 - _tmp14 * _tmp26
    _cr76 = _tmp172*_tmp254 - _tmp23*_tmp26 + _tmp248
    _cr77 = _cr72 - _k16 * _tmp171
    _cr78 = -_tmp171*_tmp254 - _tmp23*_tmp24 - _tmp249
    _cr79 = _tmp243*(_tmp171*_tmp39 - _tmp172*_tmp41)
    _cr82 = -_cr76*_tmp41 - _cr78*_tmp39 - 2717/20000*_cr79
    _cr87 = _cr79*_tmp259 + _cr82
    _tmp264 = (5/23)*_cr87
    _tmp265 = _cr79*_tmp261
    _tmp131 = _tmp265 - _tmp264
    _tmp139 = _tmp264 + _tmp265
    _cr90 = _cr4*_tmp12 + _tmp240
    _cr91 = -_cr4*_tmp14 - _tmp238
    _cr92 = _cr90*_tmp24 + _cr91*_tmp26
    _cr93 = _cr91 * _tmp24 - _cr90 * _tmp26
    _cr95 = -_cr92*_tmp41 - _cr93*_tmp39
    _cr105 = -85682365727/5000000000000*_tmp8*(_tmp171*_tmp41 + _tmp172*_tmp39)
    _cr110 = _k17 + _cr37 - 3 / 10 * _tmp255 - 3 / 10 * _tmp256 + 263333333333 / 100000000000000 * (_tmp61 * _tmp61) + 263333333333 / 100000000000000 * (_tmp62 * _tmp62) + 263333333333 / 100000000000000 * (_tmp63 * _tmp63) + 263333333333 / 100000000000000 * (_tmp64 * _tmp64)
    _tmp266 = (25/529)*_cr110
    _tmp118 = _k18 + _tmp266
    _tmp119 = _k19 - _tmp266
    _tmp228 = (1/20)*left_wheel_dot + (1/20)*right_wheel_dot
    _tmp68 = (_tmp67*_tmp67)
    _ne20 = _tmp67 + shoulder_pan_dot
    _tmp267 = _tmp228*_tmp67
    _ne21 = _tmp267*_tmp56 - 3/20*_tmp54*_tmp68
    _ne22 = _tmp259*_tmp68 + _tmp267*_tmp54
    _tmp178 = (_ne20*_ne20)
    _ne25 = _ne22 - 2717/20000*_tmp178
    _tmp179 = _ne20 * (_tmp26 * _tmp39 - _tmp24 * _tmp41)
    _tmp180 = _ne20*(_tmp24*_tmp39 + _tmp26*_tmp41)
    _ne30 = -_ne21*_tmp39 - _tmp41*g
    _ne31 = _ne21*_tmp41 - _tmp39*g
    _tmp181 = (_tmp41*_tmp41)
    _ne36 = -_tmp178*(_tmp181 + (_tmp39*_tmp39))
    _ne40 = -_tmp178*_tmp181 - _tmp79
    _tmp268 = _tmp178*_tmp39*_tmp41
    _ne41 = _ne30 + (17/40)*_tmp268
    _tmp269 = _ne20*shoulder_lift_dot
    _tmp270 = _tmp269*_tmp39
    _ne42 = _ne25 - 1197/10000*_ne36 - 17/20*_tmp270
    _ne43 = _ne31 + (17/40)*_ne40
    _tmp90 = (_tmp179*_tmp179)
    _tmp233 = elbow_dot + shoulder_lift_dot
    _tmp86 = (_tmp233*_tmp233)
    _tmp271 = _tmp12*_tmp180 - _tmp14*_tmp179
    _tmp272 = _tmp12*_tmp179 + _tmp14*_tmp180
    _ne49 = _ne41*_tmp24 - _ne43*_tmp26
    _ne50 = _ne41*_tmp26 + _ne43*_tmp24
    _ne59 = -_tmp86 - _tmp90
    _tmp273 = _tmp179*_tmp180
    _ne60 = _ne49 - 1569/4000*_tmp273
    _tmp274 = _tmp180*_tmp233
    _ne61 = _ne42 - 1569/2000*_tmp274
    _ne62 = _ne50 + (1569/4000)*_ne59
    _tmp98 = (_tmp271*_tmp271)
    _tmp290 = _tmp233 + wrist_1_dot
    _tmp100 = _tmp271*_tmp6 + _tmp290*_tmp8
    _tmp101 = _tmp290 * _tmp6 - _tmp271 * _tmp8
    _tmp95 = (_tmp272*_tmp272)
    _ne66 = -_tmp272*_tmp290
    _ne67 = _tmp271*_tmp290
    _ne68 = -_ne60*_tmp14 - _ne62*_tmp12
    _ne69 = _ne60*_tmp12 - _ne62*_tmp14
    _ne71 = _tmp271 * _tmp290 - _ne67
    _ne74 = -_tmp95 - _tmp98
    _tmp275 = _tmp272*_tmp290
    _ne77 = _ne66 + _tmp275
    _ne79 = _ne68 + (93/1000)*_ne71
    _ne80 = _ne61 + (93/1000)*_ne74
    _ne81 = _ne69 + (93/1000)*_ne77
    _tmp105 = (_tmp100*_tmp100)
    _tmp102 = (_tmp101*_tmp101)
    _ne84 = _tmp272 + wrist_2_dot
    _tmp107 = _tmp100 * _tmp3 - _ne84 * _tmp1
    _tmp108 = _ne84*_tmp3 + _tmp1*_tmp100
    _ne85 = _ne66*_tmp6 + _tmp101*wrist_2_dot
    _ne86 = -_ne66*_tmp8 - _tmp100*wrist_2_dot
    _ne87 = _ne79*_tmp6 + _ne80*_tmp8
    _ne88 = _ne80 * _tmp6 - _ne79 * _tmp8
    _tmp276 = _ne84*_tmp100
    _ne91 = _ne86 + _tmp276
    _tmp277 = _ne84*_tmp101
    _ne94 = _tmp277 - _ne85
    _ne97 = -_tmp102 - _tmp105
    _ne98 = _ne87 + (1893/20000)*_ne91
    _ne99 = _ne88 + (1893/20000)*_ne94
    _ne100 = _ne81 + (1893/20000)*_ne97
    _ne102 = _tmp101 + wrist_3_dot
    _ne104 = _ne85 * _tmp3 - _ne67 * _tmp1 - _tmp108 * wrist_3_dot
    _ne105 = _ne67*_tmp3 + _ne85*_tmp1 + _tmp107*wrist_3_dot
    _ne106 = _ne98 * _tmp3 - _ne100 * _tmp1
    _ne107 = _ne100*_tmp3 + _ne98*_tmp1
    _ne121 = (8393/1000)*_ne30 + (58751/25000)*_tmp268
    _ne122 = (8393/1000)*_ne25 - 58751/12500*_tmp270
    _ne123 = (8393/1000)*_ne31 + (58751/25000)*_ne40
    _ne124 = -7/25*_ne122 + (21933697591/50000000000)*_ne20*_tmp39*shoulder_lift_dot
    _ne125 = (7/25)*_ne121 + (21178327591/100000000000)*_tmp268
    _ne127 = (91/40)*_ne49 - 91/160*_tmp273
    _ne128 = (91/40)*_ne42 - 91/80*_tmp274
    _ne129 = (91/40)*_ne50 + (91/160)*_ne59
    _ne130 = -1/4*_ne128 + (11848953389/125000000000)*_tmp180*_tmp233
    _ne131 = (1/4)*_ne127 - 11337078389/250000000000*_tmp273
    _ne136 = (111172755531/1000000000000)*_ne66 + (108247244469/1000000000000)*_tmp275
    _ne142 = (111172755531/1000000000000)*_ne85 + (108247244469/1000000000000)*_tmp277
    _ne143 = (111172755531/1000000000000)*_ne86 - 108247244469/1000000000000*_tmp276
    _tmp278 = (83427634273/5000000000000)*_tmp108
    _ne148 = _ne102*_tmp278 + (85682365727/5000000000000)*_ne104
    _ne149 = (85682365727/5000000000000)*_ne86 - _tmp107*_tmp278
    _ne151 = m_wrist_3_link*(_ne106*_tmp3 + _ne107*_tmp1)
    _ne152 = m_wrist_3_link * (_ne107 * _tmp3 - _ne106 * _tmp1)
    _ne153 = _ne151 + (1219/1000)*_ne87
    _tmp279 = _ne99*m_wrist_3_link
    _ne154 = (1219/1000)*_ne88 + _tmp279
    _ne155 = _ne152 + (1219/1000)*_ne81
    _tmp280 = (16911/500000)*_ne105
    _ne156 = _ne142 + _ne148*_tmp3 + _tmp1*_tmp280 - 1893/20000*_tmp279
    _ne157 = _ne143 + _ne149 + (1893/20000)*_ne151
    _tmp281 = (10971/50000)*_ne67
    _ne158 = _tmp280 * _tmp3 - _ne148 * _tmp1 + _tmp281
    _ne159 = _ne153*_tmp6 - _ne154*_tmp8
    _ne160 = _ne153*_tmp8 + _ne154*_tmp6
    _ne161 = _ne159 + (1219/1000)*_ne68
    _ne162 = _ne160 + (1219/1000)*_ne61
    _ne163 = _ne155 + (1219/1000)*_ne69
    _ne164 = _ne136 + (93/1000)*_ne155 + _ne156*_tmp6 - _ne157*_tmp8
    _ne165 = _ne156*_tmp8 + _ne157*_tmp6 - 108247244469/1000000000000*_tmp271*_tmp272
    _ne166 = _ne158 - 93/1000*_ne159 + _tmp281
    _ne167 = _ne163 * _tmp12 - _ne161 * _tmp14
    _ne168 = -_ne161*_tmp12 - _ne163*_tmp14
    _ne169 = _ne127 + _ne167
    _ne170 = _ne128 + _ne162
    _ne171 = _ne129 + _ne168
    _ne172 = _ne130 - 1569/4000*_ne162 - _ne164*_tmp14 + _ne166*_tmp12
    _ne173 = _ne131 + _ne165 + (1569/4000)*_ne167
    _ne174 = -_ne164*_tmp12 - _ne166*_tmp14 + (819/200000)*_tmp179*_tmp233
    _ne175 = _ne169*_tmp24 + _ne171*_tmp26
    _ne176 = _ne171 * _tmp24 - _ne169 * _tmp26
    _ne177 = _ne121 + _ne175
    _ne178 = _ne122 + _ne170
    _ne179 = _ne123 + _ne176
    _ne180 = _ne124 - 17/40*_ne170 + _ne172*_tmp24 + _ne174*_tmp26 - 1197/10000*_ne176
    _ne181 = _ne125 + _ne173 + (17/40)*_ne175
    _ne182 = _ne174 * _tmp24 - _ne172 * _tmp26 + 1197 / 10000 * _ne175 - 75537 / 5000000 * _tmp269 * _tmp41
    _ne183 = _ne179 * _tmp41 - _ne177 * _tmp39
    _ne185 = _ne183 + (37/10)*_ne21
    _ne186 = _ne178 + (37/10)*_ne22
    _ne189 = -_ne180*_tmp41 - _ne182*_tmp39 - 2717/20000*_ne183
    _ne190 = _ne185*_tmp54 - _ne186*_tmp56
    _ne191 = _ne185*_tmp56 + _ne186*_tmp54
    _ne192 = _ne190 + (2/5)*_tmp68
    _ne197 = _ne189 + (3/20)*_ne191 - 2/5*_tmp267
    _tmp282 = (1/46)*_tmp59
    _tmp283 = (5/23)*_cr95
    _tmp285 = (5/23)*_cr105
    _tmp287 = (85682365727/5000000000000)*_tmp6
    _tmp288 = (1/20)*_ne192
    _tmp289 = (5/23)*_ne197
    _qdot_0_0 = _tmp113*_tmp228
    _qdot_1_0 = _tmp114*_tmp228
    _Mr_0_0 = _tmp118 + _tmp282
    _Mr_1_1 = _tmp118 - _tmp282
    _Mr_6_0 = -_tmp283
    _Mr_7_0 = -_tmp285
    _Vr_0_0 = _tmp288 - _tmp289
    _Vr_1_0 = _tmp288 + _tmp289
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _ne189
    _rhs_3_0 = _tau[3] - _ne181
    _rhs_4_0 = _tau[4] - _ne173
    _rhs_5_0 = _tau[5] - _ne165
    _rhs_6_0 = _tau[6] - _ne158
    _rhs_7_0 = _tau[7] - _ne149
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp119*_id0
    _l2_0 = _tmp122*_id0
    _l3_0 = _tmp125*_id0
    _l4_0 = _tmp128*_id0
    _l5_0 = _tmp131*_id0
    _l6_0 = _Mr_6_0*_id0
    _l7_0 = _Mr_7_0*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp119
    _id1 = 1.0/_d1
    _w2_1 = _tmp136 - _l2_0*_tmp119
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp137 - _l3_0*_tmp119
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp138 - _l4_0*_tmp119
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp139 - _l5_0*_tmp119
    _l5_1 = _w5_1*_id1
    _w6_1 = _tmp283 - _l6_0*_tmp119
    _l6_1 = _w6_1*_id1
    _w7_1 = _tmp285 - _l7_0*_tmp119
    _l7_1 = _w7_1*_id1
    _d2 = _cr37 - _l2_0*_tmp122 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _cr49 - _l3_0*_tmp122 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _cr63 - _l4_0*_tmp122 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _cr82 - _l5_0*_tmp122 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _w6_2 = _cr95 - _l6_0*_tmp122 - _l6_1*_w2_1
    _l6_2 = _w6_2*_id2
    _w7_2 = _cr105 - _l7_0*_tmp122 - _l7_1*_w2_1
    _l7_2 = _w7_2*_id2
    _d3 = _cr26 - _l3_0*_tmp125 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _cr58 - _l4_0*_tmp125 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _cr77 - _l5_0*_tmp125 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _w6_3 = _tmp239 - _l6_0*_tmp125 - _l6_1*_w3_1 - _l6_2*_w3_2
    _l6_3 = _w6_3*_id3
    _w7_3 = _tmp287 - _l7_0*_tmp125 - _l7_1*_w3_1 - _l7_2*_w3_2
    _l7_3 = _w7_3*_id3
    _d4 = _cr17 - _l4_0*_tmp128 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _w5_4 = _cr72 - _l5_0*_tmp128 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _w6_4 = _tmp239 - _l6_0*_tmp128 - _l6_1*_w4_1 - _l6_2*_w4_2 - _l6_3*_w4_3
    _l6_4 = _w6_4*_id4
    _w7_4 = _tmp287 - _l7_0*_tmp128 - _l7_1*_w4_1 - _l7_2*_w4_2 - _l7_3*_w4_3
    _l7_4 = _w7_4*_id4
    _d5 = _cr9 - _l5_0*_tmp131 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
    _id5 = 1.0/_d5
    _w6_5 = _tmp239 - _l6_0*_tmp131 - _l6_1*_w5_1 - _l6_2*_w5_2 - _l6_3*_w5_3 - _l6_4*_w5_4
    _l6_5 = _w6_5*_id5
    _w7_5 = _tmp287 - _l7_0*_tmp131 - _l7_1*_w5_1 - _l7_2*_w5_2 - _l7_3*_w5_3 - _l7_4*_w5_4
    _l7_5 = _w7_5*_id5
    _d6 = _cr4 - _l6_0*_Mr_6_0 - _l6_1*_w6_1 - _l6_2*_w6_2 - _l6_3*_w6_3 - _l6_4*_w6_4 - _l6_5*_w6_5
    _id6 = 1.0/_d6
    _w7_6 = -_l7_0*_Mr_6_0 - _l7_1*_w6_1 - _l7_2*_w6_2 - _l7_3*_w6_3 - _l7_4*_w6_4 - _l7_5*_w6_5
    _l7_6 = _w7_6*_id6
    _d7 = _Mr_7_7 - _l7_0*_Mr_7_0 - _l7_1*_w7_1 - _l7_2*_w7_2 - _l7_3*_w7_3 - _l7_4*_w7_4 - _l7_5*_w7_5 - _l7_6*_w7_6
    _id7 = 1.0/_d7
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _y4_0 = _rhs_4_0 - _l4_0*_rhs_0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0
    _y5_0 = _rhs_5_0 - _l5_0*_rhs_0_0 - _l5_1*_y1_0 - _l5_2*_y2_0 - _l5_3*_y3_0 - _l5_4*_y4_0
    _y6_0 = _rhs_6_0 - _l6_0*_rhs_0_0 - _l6_1*_y1_0 - _l6_2*_y2_0 - _l6_3*_y3_0 - _l6_4*_y4_0 - _l6_5*_y5_0
    _y7_0 = _rhs_7_0 - _l7_0*_rhs_0_0 - _l7_1*_y1_0 - _l7_2*_y2_0 - _l7_3*_y3_0 - _l7_4*_y4_0 - _l7_5*_y5_0 - _l7_6*_y6_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _z4_0 = _y4_0*_id4
    _z5_0 = _y5_0*_id5
    _z6_0 = _y6_0*_id6
    _z7_0 = _y7_0*_id7
    _etad_6_0 = _z6_0 - _l7_6*_z7_0
    _etad_5_0 = _z5_0 - _l6_5*_etad_6_0 - _l7_5*_z7_0
    _etad_4_0 = _z4_0 - _l5_4*_etad_5_0 - _l6_4*_etad_6_0 - _l7_4*_z7_0
    _etad_3_0 = _z3_0 - _l4_3*_etad_4_0 - _l5_3*_etad_5_0 - _l6_3*_etad_6_0 - _l7_3*_z7_0
    _etad_2_0 = _z2_0 - _l3_2*_etad_3_0 - _l4_2*_etad_4_0 - _l5_2*_etad_5_0 - _l6_2*_etad_6_0 - _l7_2*_z7_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_etad_3_0 - _l4_1*_etad_4_0 - _l5_1*_etad_5_0 - _l6_1*_etad_6_0 - _l7_1*_z7_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_etad_3_0 - _l4_0*_etad_4_0 - _l5_0*_etad_5_0 - _l6_0*_etad_6_0 - _l7_0*_z7_0
    return [_qdot_0_0, _qdot_1_0, _tmp67, left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, _etad_0_0, _etad_1_0, _etad_2_0, _etad_3_0, _etad_4_0, _etad_5_0, _etad_6_0, _z7_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, left_wheel, right_wheel, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, g, = _p
    _tmp1 = np.sin(wrist_3)
    _tmp3 = np.cos(wrist_3)
    _tmp6 = np.cos(wrist_2)
    _tmp8 = np.sin(wrist_2)
    _tmp12 = np.cos(wrist_1)
    _tmp14 = np.sin(wrist_1)
    _tmp24 = np.cos(elbow)
    _tmp26 = np.sin(elbow)
    _tmp39 = np.sin(shoulder_lift)
    _tmp41 = np.cos(shoulder_lift)
    _tmp54 = np.cos(shoulder_pan)
    _tmp56 = np.sin(shoulder_pan)
    _tmp60 = m_wrist_3_link + 21403/500
    _tmp61 = np.sin(left_wheel)
    _tmp62 = np.sin(right_wheel)
    _tmp63 = np.cos(left_wheel)
    _tmp64 = np.cos(right_wheel)
    _tmp67 = -5/23*left_wheel_dot + (5/23)*right_wheel_dot
    _tmp79 = shoulder_lift_dot**2
    _tmp113 = np.cos(yaw)
    _tmp114 = np.sin(yaw)
    _tmp21 = (4707/80000000)*m_wrist_3_link*(2615 - 1262*_tmp14) + 566741645931/1000000000000
    _tmp140 = (85682365727/5000000000000)*_tmp1**2 + (16911/500000)*_tmp3**2
    _tmp234 = (3583449/400000000)*m_wrist_3_link
    _cr1 = _tmp234 + 405328071691 / 2500000000000 + -_tmp140
    _cr3 = _tmp234 + 320773071691/2500000000000
    _cr4 = _tmp140 + 10971/50000
    _cr5 = (93/1000)*m_wrist_3_link + 113367/1000000
    _tmp142 = _tmp6**2
    _tmp143 = _tmp8**2
    _tmp235 = (8649/1000000)*m_wrist_3_link
    _cr6 = _tmp235 + 121715886531 / 1000000000000 + _cr1 * _tmp142 + _cr3 * _tmp143
    _cr7 = _tmp6*_tmp8*(_cr1 - _cr3)
    _tmp236 = (83427634273/5000000000000)*_tmp1*_tmp3
    _tmp237 = _tmp236*_tmp6
    _tmp238 = _tmp12*_tmp237
    _tmp19 = _tmp238 - _cr6 * _tmp14
    _cr9 = _cr1*(1 - _tmp142) + _cr3*(1 - _tmp143) + 111172755531/1000000000000
    _tmp239 = _tmp236*_tmp8
    _cr10 = _tmp239 - 176049/20000000*m_wrist_3_link
    _tmp22 = _cr10*_tmp12 - _cr7*_tmp14
    _tmp23 = _cr10*_tmp14 + _cr7*_tmp12
    _cr11 = _tmp235 + 229963131 / 1000000000 + _cr4
    _tmp240 = -_tmp14*_tmp237
    _tmp17 = _cr11*_tmp12 + _tmp240
    _cr13 = (3/20000)*m_wrist_3_link*(2615 - 631*_tmp14) + 3050111/2000000
    _tmp241 = _cr13*_tmp26
    _tmp242 = _tmp12*_tmp24
    _tmp243 = (1893/20000)*m_wrist_3_link
    _tmp28 = _tmp241 + _tmp242*_tmp243
    _tmp244 = _cr13*_tmp24
    _tmp245 = _tmp12*_tmp26
    _tmp36 = 17 / 20 * _tmp244 - 32181 / 400000 * m_wrist_3_link * _tmp245
    _tmp246 = _tmp12*_tmp17
    _tmp247 = _tmp14*_tmp19
    _cr14 = _tmp21 + _tmp246 - _tmp247
    _cr16 = -1/80000000*_tmp12*(80000000*_tmp19 + 2970117*m_wrist_3_link) - _tmp14*_tmp17
    _tmp32 = _cr16 * _tmp24 - _cr14 * _tmp26
    _cr17 = _cr9 + _tmp21
    _cr18 = -1569/4000*_cr5 - _tmp23
    _tmp248 = _tmp22*_tmp24
    _tmp37 = _cr18*_tmp26 + _tmp248
    _tmp249 = _tmp22*_tmp26
    _tmp38 = _cr18*_tmp24 - _tmp249
    _cr19 = _cr11 + _cr6 - _tmp246 + _tmp247 + 819/200000
    _tmp34 = _cr19 * _tmp24 - _cr16 * _tmp26
    _cr21 = _cr5 - 1197/10000*m_wrist_3_link - 5641461/10000000
    _tmp50 = (2717/10000)*_cr21 + (7382089/400000000)*m_wrist_3_link
    _tmp157 = m_wrist_3_link*(8500 - 1893*_tmp245)
    _cr22 = (1/20000)*_tmp157 + _tmp244 + 870613/200000
    _tmp42 = _tmp28 * _tmp39 - _cr22 * _tmp41
    _tmp250 = _tmp28*_tmp41
    _tmp45 = -_cr22*_tmp39 - _tmp250
    _tmp251 = -1197/5000*_cr5
    _tmp252 = _tmp26*_tmp32
    _tmp253 = _tmp24*_tmp34
    _cr23 = _tmp251 + 19495309 / 100000000 * m_wrist_3_link + 45092894727 / 25000000000 + _cr14 + _cr19 + _tmp252 - _tmp253 + _tmp36
    _tmp254 = (2265921/200000000)*m_wrist_3_link
    _cr24 = (1197/10000)*_tmp241 + _tmp242*_tmp254 + _tmp37
    _cr25 = 1 / 800000 * _tmp24 * (800000 * _tmp32 - 32181 * m_wrist_3_link * _tmp12) + 1 / 40 * _tmp26 * (40 * _tmp34 - 17 * _cr13)
    _tmp48 = _cr25 * _tmp41 - _cr23 * _tmp39
    _cr26 = 289 / 1600 * m_wrist_3_link + 173618750091 / 100000000000 + _cr17 + _tmp36
    _cr27 = -17 / 40 * _cr5 + 95904837 / 400000000 + 1197 / 200000000 * _tmp157 + 1197 / 10000 * _tmp244 + _tmp38
    _cr28 = _tmp251 + 1432809 / 100000000 * m_wrist_3_link + 8263568817 / 100000000000 - _tmp252 + _tmp253
    _tmp46 = _cr28 * _tmp41 - _cr25 * _tmp39
    _cr30 = _cr21 + (2717/20000)*m_wrist_3_link + 17804501/10000000
    _tmp255 = _cr30*_tmp56
    _tmp256 = _tmp42*_tmp54
    _tmp58 = -_tmp255 - _tmp256
    _tmp59 = _cr30*_tmp54 - _tmp42*_tmp56
    _cr37 = _tmp50 + 49706829217 / 200000000000 + _cr23 + _cr28 + _tmp39 * _tmp48 - _tmp41 * _tmp46
    _cr45 = _cr37 + (3/20)*_tmp58
    _tmp257 = (5/23)*_cr45
    _tmp258 = (1/20)*_tmp59
    _tmp122 = -_tmp257 - _tmp258
    _tmp136 = _tmp257 - _tmp258
    _cr49 = -_cr24*_tmp41 - _cr27*_tmp39 - 2717/20000*_tmp45
    _tmp259 = (3/20)*_tmp56
    _cr54 = _cr49 + _tmp259*_tmp45
    _tmp260 = (5/23)*_cr54
    _tmp125 = 1 / 20 * _tmp45 * _tmp54 - _tmp260
    _tmp261 = (1/20)*_tmp54
    _tmp137 = _tmp260 + _tmp261*_tmp45
    _cr55 = _tmp244 - _tmp243 * _tmp245
    _cr57 = (1197/10000)*_tmp28 + _tmp37
    _cr58 = _cr17 + (17/40)*_cr55
    _cr59 = (1197/10000)*_cr55 + _tmp38
    _cr60 = -_cr55*_tmp39 - _tmp250
    _cr63 = -_cr57*_tmp41 - _cr59*_tmp39 - 2717/20000*_cr60
    _cr68 = _cr60*_tmp259 + _cr63
    _tmp262 = (5/23)*_cr68
    _tmp263 = _cr60*_tmp261
    _tmp128 = _tmp263 - _tmp262
    _tmp138 = _tmp262 + _tmp263
    _cr72 = _cr9 - 2970117 / 80000000 * m_wrist_3_link * _tmp14
    _tmp171 = _tmp14*_tmp24 + _tmp245
    _tmp172 = _tmp242 - _tmp14 * _tmp26
    _cr76 = _tmp172*_tmp254 - _tmp23*_tmp26 + _tmp248
    _cr77 = _cr72 - 32181 / 800000 * m_wrist_3_link * _tmp171
    _cr78 = -_tmp171*_tmp254 - _tmp23*_tmp24 - _tmp249
    _cr79 = _tmp243*(_tmp171*_tmp39 - _tmp172*_tmp41)
    _cr82 = -_cr76*_tmp41 - _cr78*_tmp39 - 2717/20000*_cr79
    _cr87 = _cr79*_tmp259 + _cr82
    _tmp264 = (5/23)*_cr87
    _tmp265 = _cr79*_tmp261
    _tmp131 = _tmp265 - _tmp264
    _tmp139 = _tmp264 + _tmp265
    _cr90 = _cr4*_tmp12 + _tmp240
    _cr91 = -_cr4*_tmp14 - _tmp238
    _cr92 = _cr90*_tmp24 + _cr91*_tmp26
    _cr93 = _cr91 * _tmp24 - _cr90 * _tmp26
    _cr95 = -_cr92*_tmp41 - _cr93*_tmp39
    _cr105 = -85682365727/5000000000000*_tmp8*(_tmp171*_tmp41 + _tmp172*_tmp39)
    _cr110 = 9 / 400 * m_wrist_3_link + 1497801666667 / 1000000000000 + _cr37 - 3 / 10 * _tmp255 - 3 / 10 * _tmp256 + 263333333333 / 100000000000000 * _tmp61 ** 2 + 263333333333 / 100000000000000 * _tmp62 ** 2 + 263333333333 / 100000000000000 * _tmp63 ** 2 + 263333333333 / 100000000000000 * _tmp64 ** 2
    _tmp266 = (25/529)*_cr110
    _tmp118 = 1 / 400 * _tmp60 + 1 / 200 + _tmp266
    _tmp119 = 1 / 400 * _tmp60 - _tmp266
    _tmp228 = (1/20)*left_wheel_dot + (1/20)*right_wheel_dot
    _tmp68 = _tmp67**2
    _ne20 = _tmp67 + shoulder_pan_dot
    _tmp267 = _tmp228*_tmp67
    _ne21 = _tmp267*_tmp56 - 3/20*_tmp54*_tmp68
    _ne22 = _tmp259*_tmp68 + _tmp267*_tmp54
    _tmp178 = _ne20**2
    _ne25 = _ne22 - 2717/20000*_tmp178
    _tmp179 = _ne20 * (_tmp26 * _tmp39 - _tmp24 * _tmp41)
    _tmp180 = _ne20*(_tmp24*_tmp39 + _tmp26*_tmp41)
    _ne30 = -_ne21*_tmp39 - _tmp41*g
    _ne31 = _ne21*_tmp41 - _tmp39*g
    _tmp181 = _tmp41**2
    _ne36 = -_tmp178*(_tmp181 + _tmp39**2)
    _ne40 = -_tmp178*_tmp181 - _tmp79
    _tmp268 = _tmp178*_tmp39*_tmp41
    _ne41 = _ne30 + (17/40)*_tmp268
    _tmp269 = _ne20*shoulder_lift_dot
    _tmp270 = _tmp269*_tmp39
    _ne42 = _ne25 - 1197/10000*_ne36 - 17/20*_tmp270
    _ne43 = _ne31 + (17/40)*_ne40
    _tmp90 = _tmp179**2
    _tmp233 = elbow_dot + shoulder_lift_dot
    _tmp86 = _tmp233**2
    _tmp271 = _tmp12*_tmp180 - _tmp14*_tmp179
    _tmp272 = _tmp12*_tmp179 + _tmp14*_tmp180
    _ne49 = _ne41*_tmp24 - _ne43*_tmp26
    _ne50 = _ne41*_tmp26 + _ne43*_tmp24
    _ne59 = -_tmp86 - _tmp90
    _tmp273 = _tmp179*_tmp180
    _ne60 = _ne49 - 1569/4000*_tmp273
    _tmp274 = _tmp180*_tmp233
    _ne61 = _ne42 - 1569/2000*_tmp274
    _ne62 = _ne50 + (1569/4000)*_ne59
    _tmp98 = _tmp271**2
    _tmp290 = _tmp233 + wrist_1_dot
    _tmp100 = _tmp271*_tmp6 + _tmp290*_tmp8
    _tmp101 = _tmp290 * _tmp6 - _tmp271 * _tmp8
    _tmp95 = _tmp272**2
    _ne66 = -_tmp272*_tmp290
    _ne67 = _tmp271*_tmp290
    _ne68 = -_ne60*_tmp14 - _ne62*_tmp12
    _ne69 = _ne60*_tmp12 - _ne62*_tmp14
    _ne71 = _tmp271 * _tmp290 - _ne67
    _ne74 = -_tmp95 - _tmp98
    _tmp275 = _tmp272*_tmp290
    _ne77 = _ne66 + _tmp275
    _ne79 = _ne68 + (93/1000)*_ne71
    _ne80 = _ne61 + (93/1000)*_ne74
    _ne81 = _ne69 + (93/1000)*_ne77
    _tmp105 = _tmp100**2
    _tmp102 = _tmp101**2
    _ne84 = _tmp272 + wrist_2_dot
    _tmp107 = _tmp100 * _tmp3 - _ne84 * _tmp1
    _tmp108 = _ne84*_tmp3 + _tmp1*_tmp100
    _ne85 = _ne66*_tmp6 + _tmp101*wrist_2_dot
    _ne86 = -_ne66*_tmp8 - _tmp100*wrist_2_dot
    _ne87 = _ne79*_tmp6 + _ne80*_tmp8
    _ne88 = _ne80 * _tmp6 - _ne79 * _tmp8
    _tmp276 = _ne84*_tmp100
    _ne91 = _ne86 + _tmp276
    _tmp277 = _ne84*_tmp101
    _ne94 = _tmp277 - _ne85
    _ne97 = -_tmp102 - _tmp105
    _ne98 = _ne87 + (1893/20000)*_ne91
    _ne99 = _ne88 + (1893/20000)*_ne94
    _ne100 = _ne81 + (1893/20000)*_ne97
    _ne102 = _tmp101 + wrist_3_dot
    _ne104 = _ne85 * _tmp3 - _ne67 * _tmp1 - _tmp108 * wrist_3_dot
    _ne105 = _ne67*_tmp3 + _ne85*_tmp1 + _tmp107*wrist_3_dot
    _ne106 = _ne98 * _tmp3 - _ne100 * _tmp1
    _ne107 = _ne100*_tmp3 + _ne98*_tmp1
    _ne121 = (8393/1000)*_ne30 + (58751/25000)*_tmp268
    _ne122 = (8393/1000)*_ne25 - 58751/12500*_tmp270
    _ne123 = (8393/1000)*_ne31 + (58751/25000)*_ne40
    _ne124 = -7/25*_ne122 + (21933697591/50000000000)*_ne20*_tmp39*shoulder_lift_dot
    _ne125 = (7/25)*_ne121 + (21178327591/100000000000)*_tmp268
    _ne127 = (91/40)*_ne49 - 91/160*_tmp273
    _ne128 = (91/40)*_ne42 - 91/80*_tmp274
    _ne129 = (91/40)*_ne50 + (91/160)*_ne59
    _ne130 = -1/4*_ne128 + (11848953389/125000000000)*_tmp180*_tmp233
    _ne131 = (1/4)*_ne127 - 11337078389/250000000000*_tmp273
    _ne136 = (111172755531/1000000000000)*_ne66 + (108247244469/1000000000000)*_tmp275
    _ne142 = (111172755531/1000000000000)*_ne85 + (108247244469/1000000000000)*_tmp277
    _ne143 = (111172755531/1000000000000)*_ne86 - 108247244469/1000000000000*_tmp276
    _tmp278 = (83427634273/5000000000000)*_tmp108
    _ne148 = _ne102*_tmp278 + (85682365727/5000000000000)*_ne104
    _ne149 = (85682365727/5000000000000)*_ne86 - _tmp107*_tmp278
    _ne151 = m_wrist_3_link*(_ne106*_tmp3 + _ne107*_tmp1)
    _ne152 = m_wrist_3_link * (_ne107 * _tmp3 - _ne106 * _tmp1)
    _ne153 = _ne151 + (1219/1000)*_ne87
    _tmp279 = _ne99*m_wrist_3_link
    _ne154 = (1219/1000)*_ne88 + _tmp279
    _ne155 = _ne152 + (1219/1000)*_ne81
    _tmp280 = (16911/500000)*_ne105
    _ne156 = _ne142 + _ne148*_tmp3 + _tmp1*_tmp280 - 1893/20000*_tmp279
    _ne157 = _ne143 + _ne149 + (1893/20000)*_ne151
    _tmp281 = (10971/50000)*_ne67
    _ne158 = _tmp280 * _tmp3 - _ne148 * _tmp1 + _tmp281
    _ne159 = _ne153*_tmp6 - _ne154*_tmp8
    _ne160 = _ne153*_tmp8 + _ne154*_tmp6
    _ne161 = _ne159 + (1219/1000)*_ne68
    _ne162 = _ne160 + (1219/1000)*_ne61
    _ne163 = _ne155 + (1219/1000)*_ne69
    _ne164 = _ne136 + (93/1000)*_ne155 + _ne156*_tmp6 - _ne157*_tmp8
    _ne165 = _ne156*_tmp8 + _ne157*_tmp6 - 108247244469/1000000000000*_tmp271*_tmp272
    _ne166 = _ne158 - 93/1000*_ne159 + _tmp281
    _ne167 = _ne163 * _tmp12 - _ne161 * _tmp14
    _ne168 = -_ne161*_tmp12 - _ne163*_tmp14
    _ne169 = _ne127 + _ne167
    _ne170 = _ne128 + _ne162
    _ne171 = _ne129 + _ne168
    _ne172 = _ne130 - 1569/4000*_ne162 - _ne164*_tmp14 + _ne166*_tmp12
    _ne173 = _ne131 + _ne165 + (1569/4000)*_ne167
    _ne174 = -_ne164*_tmp12 - _ne166*_tmp14 + (819/200000)*_tmp179*_tmp233
    _ne175 = _ne169*_tmp24 + _ne171*_tmp26
    _ne176 = _ne171 * _tmp24 - _ne169 * _tmp26
    _ne177 = _ne121 + _ne175
    _ne178 = _ne122 + _ne170
    _ne179 = _ne123 + _ne176
    _ne180 = _ne124 - 17/40*_ne170 + _ne172*_tmp24 + _ne174*_tmp26 - 1197/10000*_ne176
    _ne181 = _ne125 + _ne173 + (17/40)*_ne175
    _ne182 = _ne174 * _tmp24 - _ne172 * _tmp26 + 1197 / 10000 * _ne175 - 75537 / 5000000 * _tmp269 * _tmp41
    _ne183 = _ne179 * _tmp41 - _ne177 * _tmp39
    _ne185 = _ne183 + (37/10)*_ne21
    _ne186 = _ne178 + (37/10)*_ne22
    _ne189 = -_ne180*_tmp41 - _ne182*_tmp39 - 2717/20000*_ne183
    _ne190 = _ne185*_tmp54 - _ne186*_tmp56
    _ne191 = _ne185*_tmp56 + _ne186*_tmp54
    _ne192 = _ne190 + (2/5)*_tmp68
    _ne197 = _ne189 + (3/20)*_ne191 - 2/5*_tmp267
    _tmp282 = (1/46)*_tmp59
    _tmp283 = (5/23)*_cr95
    _tmp285 = (5/23)*_cr105
    _tmp287 = (85682365727/5000000000000)*_tmp6
    _tmp288 = (1/20)*_ne192
    _tmp289 = (5/23)*_ne197
    _qdot_0_0 = _tmp113*_tmp228
    _qdot_1_0 = _tmp114*_tmp228
    _Mr_0_0 = _tmp118 + _tmp282
    _Mr_1_1 = _tmp118 - _tmp282
    _Mr_6_0 = -_tmp283
    _Mr_7_0 = -_tmp285
    _Mr_7_7 = 85682365727/5000000000000
    _Vr_0_0 = _tmp288 - _tmp289
    _Vr_1_0 = _tmp288 + _tmp289
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _ne189
    _rhs_3_0 = _tau[3] - _ne181
    _rhs_4_0 = _tau[4] - _ne173
    _rhs_5_0 = _tau[5] - _ne165
    _rhs_6_0 = _tau[6] - _ne158
    _rhs_7_0 = _tau[7] - _ne149
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp119*_id0
    _l2_0 = _tmp122*_id0
    _l3_0 = _tmp125*_id0
    _l4_0 = _tmp128*_id0
    _l5_0 = _tmp131*_id0
    _l6_0 = _Mr_6_0*_id0
    _l7_0 = _Mr_7_0*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp119
    _id1 = 1.0/_d1
    _w2_1 = _tmp136 - _l2_0*_tmp119
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp137 - _l3_0*_tmp119
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp138 - _l4_0*_tmp119
    _l4_1 = _w4_1*_id1
    _w5_1 = _tmp139 - _l5_0*_tmp119
    _l5_1 = _w5_1*_id1
    _w6_1 = _tmp283 - _l6_0*_tmp119
    _l6_1 = _w6_1*_id1
    _w7_1 = _tmp285 - _l7_0*_tmp119
    _l7_1 = _w7_1*_id1
    _d2 = _cr37 - _l2_0*_tmp122 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _cr49 - _l3_0*_tmp122 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _cr63 - _l4_0*_tmp122 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _w5_2 = _cr82 - _l5_0*_tmp122 - _l5_1*_w2_1
    _l5_2 = _w5_2*_id2
    _w6_2 = _cr95 - _l6_0*_tmp122 - _l6_1*_w2_1
    _l6_2 = _w6_2*_id2
    _w7_2 = _cr105 - _l7_0*_tmp122 - _l7_1*_w2_1
    _l7_2 = _w7_2*_id2
    _d3 = _cr26 - _l3_0*_tmp125 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _cr58 - _l4_0*_tmp125 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _w5_3 = _cr77 - _l5_0*_tmp125 - _l5_1*_w3_1 - _l5_2*_w3_2
    _l5_3 = _w5_3*_id3
    _w6_3 = _tmp239 - _l6_0*_tmp125 - _l6_1*_w3_1 - _l6_2*_w3_2
    _l6_3 = _w6_3*_id3
    _w7_3 = _tmp287 - _l7_0*_tmp125 - _l7_1*_w3_1 - _l7_2*_w3_2
    _l7_3 = _w7_3*_id3
    _d4 = _cr17 - _l4_0*_tmp128 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _w5_4 = _cr72 - _l5_0*_tmp128 - _l5_1*_w4_1 - _l5_2*_w4_2 - _l5_3*_w4_3
    _l5_4 = _w5_4*_id4
    _w6_4 = _tmp239 - _l6_0*_tmp128 - _l6_1*_w4_1 - _l6_2*_w4_2 - _l6_3*_w4_3
    _l6_4 = _w6_4*_id4
    _w7_4 = _tmp287 - _l7_0*_tmp128 - _l7_1*_w4_1 - _l7_2*_w4_2 - _l7_3*_w4_3
    _l7_4 = _w7_4*_id4
    _d5 = _cr9 - _l5_0*_tmp131 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4
    _id5 = 1.0/_d5
    _w6_5 = _tmp239 - _l6_0*_tmp131 - _l6_1*_w5_1 - _l6_2*_w5_2 - _l6_3*_w5_3 - _l6_4*_w5_4
    _l6_5 = _w6_5*_id5
    _w7_5 = _tmp287 - _l7_0*_tmp131 - _l7_1*_w5_1 - _l7_2*_w5_2 - _l7_3*_w5_3 - _l7_4*_w5_4
    _l7_5 = _w7_5*_id5
    _d6 = _cr4 - _l6_0*_Mr_6_0 - _l6_1*_w6_1 - _l6_2*_w6_2 - _l6_3*_w6_3 - _l6_4*_w6_4 - _l6_5*_w6_5
    _id6 = 1.0/_d6
    _w7_6 = -_l7_0*_Mr_6_0 - _l7_1*_w6_1 - _l7_2*_w6_2 - _l7_3*_w6_3 - _l7_4*_w6_4 - _l7_5*_w6_5
    _l7_6 = _w7_6*_id6
    _d7 = _Mr_7_7 - _l7_0*_Mr_7_0 - _l7_1*_w7_1 - _l7_2*_w7_2 - _l7_3*_w7_3 - _l7_4*_w7_4 - _l7_5*_w7_5 - _l7_6*_w7_6
    _id7 = 1.0/_d7
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _y4_0 = _rhs_4_0 - _l4_0*_rhs_0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0
    _y5_0 = _rhs_5_0 - _l5_0*_rhs_0_0 - _l5_1*_y1_0 - _l5_2*_y2_0 - _l5_3*_y3_0 - _l5_4*_y4_0
    _y6_0 = _rhs_6_0 - _l6_0*_rhs_0_0 - _l6_1*_y1_0 - _l6_2*_y2_0 - _l6_3*_y3_0 - _l6_4*_y4_0 - _l6_5*_y5_0
    _y7_0 = _rhs_7_0 - _l7_0*_rhs_0_0 - _l7_1*_y1_0 - _l7_2*_y2_0 - _l7_3*_y3_0 - _l7_4*_y4_0 - _l7_5*_y5_0 - _l7_6*_y6_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _z4_0 = _y4_0*_id4
    _z5_0 = _y5_0*_id5
    _z6_0 = _y6_0*_id6
    _z7_0 = _y7_0*_id7
    _etad_6_0 = _z6_0 - _l7_6*_z7_0
    _etad_5_0 = _z5_0 - _l6_5*_etad_6_0 - _l7_5*_z7_0
    _etad_4_0 = _z4_0 - _l5_4*_etad_5_0 - _l6_4*_etad_6_0 - _l7_4*_z7_0
    _etad_3_0 = _z3_0 - _l4_3*_etad_4_0 - _l5_3*_etad_5_0 - _l6_3*_etad_6_0 - _l7_3*_z7_0
    _etad_2_0 = _z2_0 - _l3_2*_etad_3_0 - _l4_2*_etad_4_0 - _l5_2*_etad_5_0 - _l6_2*_etad_6_0 - _l7_2*_z7_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_etad_3_0 - _l4_1*_etad_4_0 - _l5_1*_etad_5_0 - _l6_1*_etad_6_0 - _l7_1*_z7_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_etad_3_0 - _l4_0*_etad_4_0 - _l5_0*_etad_5_0 - _l6_0*_etad_6_0 - _l7_0*_z7_0
    return [_qdot_0_0, _qdot_1_0, _tmp67, left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, _etad_0_0, _etad_1_0, _etad_2_0, _etad_3_0, _etad_4_0, _etad_5_0, _etad_6_0, _z7_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("19d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 19). Operations after CSE: 844.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (19,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (19,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((19,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m_wrist_3_link, g, = _p
    _tmp1438 = 100.0*m_wrist_3_link
    _k0 = 44793112500.0 * m_wrist_3_link
    _k1 = 92816156250.0 * m_wrist_3_link
    _k2 = 814093425000.0 * m_wrist_3_link
    _tmp1458 = 118312500.0*m_wrist_3_link
    _tmp1461 = 185632312500.0*m_wrist_3_link
    _tmp1464 = 25000.0*m_wrist_3_link
    _k3 = 3 / 846400000 * m_wrist_3_link
    _tmp1030 = 109150.0*m_wrist_3_link + 1329671.0
    _k4 = 57732963 / 8464000000 * m_wrist_3_link + 11847539372853 / 1058000000000000
    _k5 = 1 / 1840000000 * m_wrist_3_link
    _tmp1077 = 784500.0*m_wrist_3_link + 3050111.0
    _tmp1082 = 1712563500.0*m_wrist_3_link + 2763914083.0
    _k6 = 4600.0 * _tmp1077
    _tmp1085 = 85000.0*m_wrist_3_link + 870613.0
    _tmp1087 = 185555000.0*m_wrist_3_link + 1599131051.0
    _k7 = 200.0 * _tmp1085
    _k8 = 37500.0 * m_wrist_3_link
    _k9 = 3750000.0 * _tmp1085
    _k10 = 231943750000.0 * m_wrist_3_link + 1998913813750.0
    _k11 = 1 / 4000000000 * _tmp1087
    _k12 = 32563737 / 200000000 * m_wrist_3_link + 822909156993 / 1000000000000
    _k13 = 32181 / 800000 * m_wrist_3_link
    _k14 = 17 / 80000000 * _tmp1077
    _k15 = 300000.0 * m_wrist_3_link + 4241800.0
    _k16 = 1250.0 * _tmp1087
    _k17 = 201131250000.0 * m_wrist_3_link
    _k18 = 225000.0 * m_wrist_3_link
    _k19 = 75000.0 * m_wrist_3_link
    _tmp1593 = (1/2000000)*g
    _tmp1597 = (1893/80000000)*m_wrist_3_link
    _k20 = 100052963 / 8464000000 * m_wrist_3_link + 243581279372853 / 1058000000000000
    _k21 = 1 / 8464000000 * m_wrist_3_link
    _k22 = 69892963 / 400000000 * m_wrist_3_link + 4991599270617 / 5000000000000
    _k23 = 1 / 200000000 * m_wrist_3_link
    _k24 = 3583449 / 400000000 * m_wrist_3_link + 128083755531 / 500000000000
    _Mr_7_7 = 85682365727/5000000000000
    _k25 = 5750000.0 * _tmp1085
    _k26 = 300.0 * m_wrist_3_link
    _k27 = 4000.0 * g
    return (_tmp1438, _k0, _k1, _k2, _tmp1458, _tmp1461, _tmp1464, _k3, _tmp1030, _k4, _k5, _tmp1077, _tmp1082, _k6, _tmp1085, _tmp1087, _k7, _k8, _k9, _k10, _k11, _k12, _k13, _k14, _k15, _k16, _k17, _k18, _k19, _tmp1593, _tmp1597, _k20, _k21, _k22, _k23, _k24, _Mr_7_7, _k25, _k26, _k27,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, _, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp1438, _k0, _k1, _k2, _tmp1458, _tmp1461, _tmp1464, _k3, _tmp1030, _k4, _k5, _tmp1077, _tmp1082, _k6, _tmp1085, _tmp1087, _k7, _k8, _k9, _k10, _k11, _k12, _k13, _k14, _k15, _k16, _k17, _k18, _k19, _tmp1593, _tmp1597, _k20, _k21, _k22, _k23, _k24, _Mr_7_7, _k25, _k26, _k27, = _c[1]
    _tmp0 = math.cos(elbow)
    _tmp1 = (_tmp0*_tmp0)
    _tmp3 = math.sin(shoulder_pan)
    _tmp5 = math.cos(wrist_2)
    _tmp6 = (_tmp5*_tmp5)
    _tmp8 = math.cos(wrist_1)
    _tmp9 = (_tmp8*_tmp8)
    _tmp11 = math.cos(shoulder_lift)
    _tmp12 = (_tmp11*_tmp11)
    _tmp20 = math.cos(wrist_3)
    _tmp21 = (_tmp20*_tmp20)
    _tmp27 = math.sin(wrist_1)
    _tmp32 = math.cos(shoulder_pan)
    _tmp50 = math.sin(shoulder_lift)
    _tmp51 = math.sin(elbow)
    _tmp134 = math.sin(wrist_3)
    _tmp1434 = 631.0*_tmp27
    _tmp968 = _tmp1434 - 2615.0
    _tmp1435 = _tmp0*_tmp968
    _tmp1436 = _tmp51*_tmp8
    _tmp1244 = 3.0*_tmp1435 + 1893.0*_tmp1436 - 8500.0
    _tmp1437 = 3050111.0*_tmp0
    _tmp974 = _tmp1437 + 8706130.0
    _tmp1296 = _tmp1244*_tmp1438 - _tmp974
    _tmp1439 = 2.0*_tmp9
    _tmp1246 = _tmp1439 - 1.0
    _tmp1440 = 1700.0*_tmp0
    _tmp984 = 3138.0*_tmp1 + _tmp1440 - 1569.0
    _tmp1441 = 83427634273.0*_tmp21
    _tmp990 = _tmp1441*(_tmp6 + 1.0)
    _tmp1442 = 83427634273.0*_tmp6
    _tmp1248 = _tmp1442 - _tmp990
    _tmp1301 = _tmp1248 - 1082472444690.0
    _tmp1443 = _tmp1301 + _k0
    _tmp1444 = _tmp134*_tmp20
    _tmp1445 = _tmp1444*_tmp8
    _tmp1446 = _tmp1445*_tmp5
    _tmp1447 = 83427634273.0*_tmp1446
    _tmp1001 = 4.0 * _tmp27 * (_tmp1447 + _k1)
    _tmp1307 = _tmp1248 + 1730760784965.0
    _tmp1448 = -_tmp1439*_tmp1443
    _tmp1449 = _tmp1307 - _tmp1001 + _tmp1448 + _k2
    _tmp1450 = 2.0*_tmp1
    _tmp1451 = _tmp1450 - 1.0
    _tmp1452 = _tmp1444*_tmp5
    _tmp1453 = 83427634273.0*_tmp1452
    _tmp1454 = _tmp1246*_tmp1453
    _tmp1455 = _tmp1451*_tmp1454
    _tmp1456 = _tmp968*m_wrist_3_link
    _tmp1457 = 318750000.0*_tmp1456
    _tmp1459 = _tmp1458*_tmp984
    _tmp1460 = -_tmp1443*_tmp27
    _tmp1004 = _tmp50 * (_tmp51 * (_tmp1457 - _tmp0 * _tmp1449 - 3240742937500.0) - _tmp1455 + _tmp8 * (-_tmp1451 * _tmp1460 - _tmp1459))
    _tmp1322 = 300.0*_tmp1456 - 3050111.0
    _tmp1255 = _tmp1460 + _tmp1461
    _tmp1324 = _tmp1255*_tmp8 + _tmp1454
    _tmp1462 = 16090500.0*_tmp1436
    _tmp1019 = 14850585.0 * _tmp27 - _tmp1462 + 3561263.0
    _tmp1465 = _tmp1019*_tmp1464
    _tmp1466 = _tmp1444*_tmp27*_tmp5
    _tmp1467 = _tmp1466*_tmp8
    _tmp1468 = 333710537092.0*_tmp1467
    _tmp1469 = _tmp1324*_tmp51
    _tmp1470 = 159375000.0*_tmp1456 + _tmp1469 - 1620371468750.0
    _tmp1471 = 4.0*_tmp0
    _tmp1024 = _tmp12*(-_tmp1248 - _tmp1448 + _tmp1449*_tmp1450 + _tmp1465 + _tmp1468 - _tmp1470*_tmp1471 + 6874639719585.0)
    _tmp1026 = _tmp21 - 1.0
    _tmp1472 = -_tmp1*_tmp1449
    _tmp1473 = _tmp1026*_tmp6
    _tmp1474 = -_tmp1443*_tmp9
    _tmp1475 = _tmp1296*_tmp32
    _tmp1476 = _tmp0*_tmp1324
    _tmp1477 = 375000.0*_tmp32
    _tmp1478 = _tmp1322*_tmp50
    _tmp1029 = (1/105800000000000)*_tmp1024 + (1/52900000000000)*_tmp11*(_tmp1004 - 375000.0*_tmp1475) - 83427634273/52900000000000*_tmp1467 + (1/105800000000000)*_tmp1472 - 83427634273/105800000000000*_tmp1473 + (1/105800000000000)*_tmp1474 - 3989013/211600000*_tmp3 + (1/52900000000000)*_tmp51*(_tmp1476 + _tmp1477*_tmp1478)
    _tmp1479 = _tmp50*_tmp8
    _tmp1480 = _tmp0*_tmp1479*_tmp32
    _tmp225 = _tmp1029 - _k3 * (378600.0 * _tmp1480 + 990039.0 * _tmp27 + 436600.0 * _tmp3)
    _tmp1260 = 631.0*_tmp0*_tmp8 - _tmp51*_tmp968
    _tmp1344 = _tmp11*_tmp1244 + 3.0*_tmp1260*_tmp50
    _tmp1481 = _tmp50*_tmp51
    _tmp1482 = 3050111.0*_tmp1481
    _tmp1483 = _tmp1344 * _tmp1438 - _tmp11 * _tmp974 + _tmp1482
    _tmp1484 = _tmp1030*_tmp32
    _tmp1485 = -_tmp1483*_tmp3
    _tmp234 = (1/46000000)*_tmp1484 + (1/92000000)*_tmp1485
    _tmp235 = -_tmp225 - _k4
    _tmp370 = (1/20000000)*_tmp1484 + (1/40000000)*_tmp1485
    _tmp1486 = 29701170.0*_tmp27
    _tmp1044 = 5679000.0*_tmp1480 + _tmp1486 + 6549000.0*_tmp3 - 69892963.0
    _tmp1053 = _tmp1443 - _tmp1443 * _tmp1450
    _tmp1487 = (3989013/92000000)*_tmp3
    _tmp1489 = (83427634273/23000000000000)*_tmp1473
    _tmp1490 = _k5 * _tmp1044
    _tmp1491 = (1/23000000000000)*_tmp1474
    _tmp1492 = (83427634273/11500000000000)*_tmp1467
    _tmp1493 = _tmp1476 + 187500.0*_tmp1478*_tmp32
    _tmp1494 = (1/11500000000000)*_tmp51
    _tmp1495 = 187500.0*_tmp1475
    _tmp1496 = (1/11500000000000)*_tmp11
    _tmp371 = (1/23000000000000)*_tmp1*_tmp1449 + (1/23000000000000)*_tmp12*(_tmp1248 + _tmp1448 - _tmp1449*_tmp1450 - _tmp1465 - _tmp1468 + _tmp1470*_tmp1471 - 6874639719585.0) + _tmp1487 + _tmp1489 + _tmp1490 - _tmp1491 + _tmp1492 - _tmp1493*_tmp1494 + _tmp1496*(_tmp1495 + _tmp50*(_tmp1455 + _tmp51*(_tmp0*_tmp1449 - _tmp1457 + 3240742937500.0) + _tmp8*(_tmp1053*_tmp27 + _tmp1459))) - _tmp370 - 4991599270617/23000000000000
    _tmp1497 = _tmp11*_tmp8
    _tmp1498 = _tmp27*_tmp50
    _tmp1263 = _tmp1497 - _tmp1498
    _tmp1265 = _tmp11*_tmp27 + _tmp1479
    _tmp1499 = _tmp0*_tmp1263
    _tmp1500 = _tmp1265*_tmp51
    _tmp1361 = _tmp1499 - _tmp1500
    _tmp391 = math.sin(wrist_2)
    _tmp1501 = 3000.0*_tmp3
    _tmp1066 = _tmp1501 - 2183.0
    _tmp1364 = _tmp0*_tmp1265 + _tmp1263*_tmp51
    _tmp1502 = _tmp1026*_tmp5
    _tmp1503 = _tmp1361*_tmp1444
    _tmp1076 = _tmp391*(-_tmp1364*_tmp1502 - _tmp1503)
    _tmp1504 = _tmp1361*m_wrist_3_link
    _tmp420 = -1893/1840000000*_tmp1066*_tmp1504 + (83427634273/23000000000000)*_tmp1076
    _tmp1505 = _tmp1504*_tmp32
    _tmp1506 = (1893/400000)*_tmp1505
    _tmp421 = _tmp1506 + _tmp420
    _tmp1507 = _tmp0*_tmp50
    _tmp1508 = _tmp11*_tmp51
    _tmp1269 = _tmp1507 + _tmp1508
    _tmp1083 = _tmp1082 - _tmp1077 * _tmp1501
    _tmp1509 = _k6 * _tmp32
    _tmp1510 = (1/184000000000)*_tmp1269
    _tmp441 = _tmp1510*(_tmp1083 + _tmp1509) + _tmp421
    _tmp1511 = 15.0*_tmp3
    _tmp1512 = 23.0*_tmp32
    _tmp444 = 1 / 18400000000 * _tmp50 * (_k7 * (_tmp1511 - _tmp1512) - _tmp1087) - _tmp441
    _tmp1088 = _tmp1441 + 1182782365727.0
    _tmp1089 = _tmp1088*_tmp27 + _tmp1447
    _tmp1093 = 83427634273.0 * _tmp134 * _tmp20 * _tmp27 * _tmp5 - _tmp1088 * _tmp8
    _tmp1094 = _tmp51*(_tmp1089*_tmp11 - _tmp1093*_tmp50)
    _tmp1095 = _tmp0*(_tmp1089*_tmp50 + _tmp1093*_tmp11)
    _tmp452 = (1/23000000000000)*_tmp1094 + (1/23000000000000)*_tmp1095
    _tmp457 = (1/23000000000000)*_tmp1024 + (1/23000000000000)*_tmp1472 - _tmp1487 - _tmp1489 - _tmp1490 + _tmp1491 - _tmp1492 + _tmp1493*_tmp1494 + _tmp1496*(_tmp1004 - _tmp1495) - _tmp370 + 4991599270617/23000000000000
    _tmp1513 = 83427634273.0*_tmp391
    _tmp1101 = _tmp1513 * (_tmp134 * _tmp20 * _tmp27 - _tmp1502 * _tmp8) - 1143791625000.0 * _tmp3 + _k8 * (_tmp1066 * _tmp1434 - 7845000.0 * _tmp3 + 5708545.0) + 345489260375.0
    _tmp1514 = _tmp1077*_tmp1269 + 189300.0*_tmp1504
    _tmp1380 = _tmp1445 + _tmp1502*_tmp27
    _tmp1515 = _tmp1085*_tmp50
    _tmp1516 = _tmp1514 + 10.0*_tmp1515
    _tmp1517 = _tmp8*m_wrist_3_link
    _tmp1518 = 23662500.0*_tmp1066*_tmp1517 + _tmp1380*_tmp1513
    _tmp1519 = _k9 * _tmp3
    _tmp458 = 1 / 23000000000000 * _tmp11 * (_tmp1101 * _tmp51 - _tmp0 * _tmp1518) - 1 / 40000000 * _tmp1516 * _tmp32 + 1 / 23000000000000 * _tmp50 * (_k10 + _tmp0 * _tmp1101 + _tmp1518 * _tmp51 - _tmp1519)
    _tmp459 = _tmp420 - _tmp1506
    _tmp460 = _tmp1510*(_tmp1083 - _tmp1509) + _tmp459
    _tmp1520 = _tmp50*_tmp968
    _tmp1107 = 631.0*_tmp1497 - _tmp1520
    _tmp1273 = _tmp11*_tmp968 + 631.0*_tmp1479
    _tmp1109 = m_wrist_3_link*(_tmp0*_tmp1107 - _tmp1273*_tmp51)
    _tmp1521 = (83427634273/5000000000000)*_tmp1076
    _tmp515 = (6549/400000000)*_tmp1109 + (2763914083/40000000000)*_tmp1507 + (2763914083/40000000000)*_tmp1508 + _tmp1521
    _tmp516 = _k11 * _tmp50 + _tmp515
    _tmp517 = (4132419/400000000)*_tmp1504 + _tmp1521
    _tmp523 = (1/5000000000000)*_tmp1094 + (1/5000000000000)*_tmp1095
    _tmp1522 = (83427634273/5000000000000)*_tmp6
    _tmp1523 = _tmp1026*_tmp1522
    _tmp528 = 83427634273 / 5000000000000 * _tmp21 - _tmp1523
    _tmp1524 = _tmp27*m_wrist_3_link
    _tmp529 = (2970117/40000000)*_tmp1524 + _tmp528
    _tmp530 = _tmp529 - _k12
    _tmp531 = _k13 * (_tmp0 * _tmp27 + _tmp1436)
    _tmp532 = _k14 * _tmp0 - _tmp530 - _tmp531
    _tmp1114 = 2615.0*_tmp27 - 631.0
    _tmp1526 = _tmp1114*m_wrist_3_link
    _tmp533 = (5679/400000000)*_tmp1526 + _tmp528 - 128083755531/500000000000
    _tmp534 = -_tmp531 - _tmp533
    _tmp537 = (wrist_2_dot*wrist_2_dot)
    _tmp1527 = _tmp1030*_tmp3
    _tmp541 = _k15 + -_tmp1483 * _tmp32 - 2.0 * _tmp1527
    _tmp544 = (right_wheel_dot*right_wheel_dot)
    _tmp1118 = _tmp1446 + _tmp21*_tmp27
    _tmp1119 = _tmp1466 - _tmp21*_tmp8
    _tmp553 = 83427634273.0*_tmp0*(_tmp11*_tmp1119 + _tmp1118*_tmp50) + 83427634273.0*_tmp51*(_tmp11*_tmp1118 - _tmp1119*_tmp50)
    _tmp554 = 1127365727.0 * _tmp1500 - 1127365727.0 * _tmp1499 + _tmp553
    _tmp1120 = _tmp1441 - 84555000000.0
    _tmp1528 = _tmp1364*_tmp5
    _tmp1529 = 83427634273.0*_tmp1503
    _tmp571 = -_tmp1120*_tmp1528 - _tmp1529
    _tmp1122 = _tmp1441 + 549677365727.0
    _tmp1530 = _tmp1026*_tmp1442
    _tmp579 = _tmp1364*(_tmp1122 - _tmp1530)
    _tmp599 = 30.0 * _tmp1484 - _tmp1483 * _tmp1511
    _tmp1531 = 46.0*_tmp1527
    _tmp600 = _tmp1483*_tmp1512 + _tmp1531 + _tmp599
    _tmp604 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp1532 = _tmp1364*m_wrist_3_link
    _tmp1533 = _tmp1364*_tmp1444
    _tmp1534 = _tmp1361*_tmp1502 - _tmp1533
    _tmp638 = _tmp1513 * _tmp1534 + 23662500.0 * _tmp1532 * (4600.0 * _tmp32 - _tmp1066)
    _tmp640 = (wrist_1_dot*wrist_1_dot)
    _tmp1535 = _tmp0*_tmp11
    _tmp1128 = _tmp1077 * (_tmp50 * _tmp51 - _tmp1535)
    _tmp1279 = 125.0 * _tmp1535 - 125.0 * _tmp1481
    _tmp656 = 575000.0 * _tmp1128 * _tmp32 - _tmp1083 * _tmp1279 + _tmp638
    _tmp658 = (elbow_dot*elbow_dot)
    _tmp664 = -51655237500.0*_tmp1532 - 83427634273.0*_tmp1534*_tmp391
    _tmp665 = _tmp1082*_tmp1279 + _tmp664
    _tmp666 = _k16 * _tmp11 + _tmp665
    _tmp667 = _tmp666 - _tmp11 * _tmp1519
    _tmp668 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp1536 = 2.0*_tmp12
    _tmp1400 = _tmp1536 - 1.0
    _tmp1537 = _tmp11*_tmp50
    _tmp1281 = _tmp1246*_tmp1537 + _tmp1400*_tmp27*_tmp8
    _tmp1538 = _tmp1246*_tmp1400
    _tmp1539 = _tmp1497*_tmp1498
    _tmp1540 = 4.0 * _tmp1539 - _tmp1538
    _tmp1541 = _tmp1281*_tmp1451
    _tmp1542 = _tmp0*_tmp51
    _tmp1144 = _tmp1540*_tmp1542 - _tmp1541
    _tmp1543 = _tmp12*_tmp1246
    _tmp1544 = 2.0*_tmp1281*_tmp1542
    _tmp1545 = 2.0*_tmp1539
    _tmp1149 = -_tmp1*_tmp1540 - _tmp1543 - _tmp1544 + _tmp1545 + _tmp9
    _tmp1150 = _tmp1149 - 1.0
    _tmp695 = _tmp1144*_tmp1444 + _tmp5*(_tmp1*_tmp1540 + _tmp1150*_tmp21 + _tmp1543 + _tmp1544 - _tmp1545 - _tmp9 + 1.0)
    _tmp714 = _tmp1444 * (_tmp1149 + _tmp1150 * _tmp6) + _tmp5 * (_tmp1144 + 2.0 * _tmp21 * (_tmp1541 - _tmp1540 * _tmp1542))
    _tmp1546 = 70987500.0*_tmp1526
    _tmp1151 = -_tmp1301 - _tmp1448 + _tmp1546
    _tmp1152 = _tmp1301 - _tmp1546
    _tmp1547 = 333710537092.0*_tmp1452*_tmp1537
    _tmp1154 = _tmp1547 - _tmp1443
    _tmp1548 = -_tmp1443*_tmp1536
    _tmp1411 = _tmp1154 - _tmp1548
    _tmp1286 = _tmp1400*_tmp1453 - _tmp1443*_tmp1537
    _tmp1551 = _tmp1286*_tmp1471*_tmp51
    _tmp833 = _tmp0 * (_k17 * _tmp11 * _tmp1498 + _tmp51 * (_tmp1151 * _tmp1536 + _tmp1152 + _tmp1154 * _tmp1439 - _tmp1547)) + 201131250000.0 * _tmp12 * _tmp1524 * _tmp51 - _tmp1451 * _tmp1453 * _tmp1538 + _tmp1537 * (_tmp1151 * _tmp1450 + _tmp1152 + _tmp1448) + _tmp8 * (_tmp1458 * (1569.0 * _tmp1 - _tmp12 * _tmp984 + 2.0 * _tmp1508 * _tmp50 * (1569.0 * _tmp0 + 850.0) - 1569.0) + _tmp27 * (_tmp1411 * _tmp1450 + _tmp1443 - _tmp1547 + _tmp1548 + _tmp1551))
    _tmp834 = _tmp833 - 70987500000.0 * _tmp1505
    _tmp1552 = 108847500000.0*_tmp1504*_tmp3
    _tmp841 = _tmp834 - _tmp1552
    _tmp1160 = 1650065.0*_tmp27 - 3618193.0
    _tmp1553 = _k18 * _tmp1160 - _tmp1307
    _tmp850 = _tmp1439 * (_tmp1053 * _tmp1537 - _tmp1411 * _tmp1542 + _tmp1453 * (_tmp1400 * _tmp1450 - _tmp1536 + 1.0)) - _tmp1400 * _tmp1451 * _tmp1453 + _tmp1537 * (-_tmp1248 - _tmp1450 * _tmp1553 + 371264625000.0 * _tmp1524) + _tmp1542 * (_tmp1547 - _tmp1536 * _tmp1553 + _tmp1553) + _tmp8 * (_tmp1461 * (_tmp1400 * _tmp1451 - 4.0 * _tmp1507 * _tmp1508) + _tmp27 * (-_tmp1411 * _tmp1451 - _tmp1551))
    _tmp1554 = 3240742937500.0*_tmp51
    _tmp1555 = 5.0*_tmp1537
    _tmp851 = _tmp12 * _tmp1554 + _tmp1555 * (648148587500.0 * _tmp0 - 346152156993.0) + _tmp850 + _k19 * (4250.0 * _tmp12 * _tmp1260 + _tmp1537 * (-4250.0 * _tmp1435 - 2681750.0 * _tmp1436 - 10854579.0))
    _tmp853 = _tmp1477*(300.0*_tmp1109 + _tmp1437*_tmp50 + 3050111.0*_tmp1508)
    _tmp854 = _tmp851 + _tmp853
    _tmp1556 = 575000.0*_tmp3
    _tmp862 = _tmp1514*_tmp1556 + _tmp854
    _tmp871 = _tmp1400 * _tmp1554 + _tmp1464 * (12750.0 * _tmp0 * (631.0 * _tmp1400 * _tmp8 - 2.0 * _tmp11 * _tmp1520) + 3561263.0 * _tmp1537 + 12750.0 * _tmp51 * (-1262.0 * _tmp1497 * _tmp50 - _tmp1536 * _tmp968 + 631.0 * _tmp27 - 2615.0)) + _tmp1555 * (1296297175000.0 * _tmp0 + 1374927943917.0) + _tmp850
    _tmp872 = 3750000.0*_tmp1515*_tmp32 + _tmp853 + _tmp871
    _tmp873 = _tmp1516*_tmp1556 + _tmp872
    _tmp877 = (left_wheel_dot*left_wheel_dot)
    _tmp881 = -_tmp1483*_tmp1512 - _tmp1531 + _tmp599
    _tmp1421 = _tmp1511 + _tmp1512
    _tmp884 = 4732500000.0*_tmp1421*_tmp1532 + _tmp664
    _tmp1557 = _tmp1128 + 189300.0*_tmp1532
    _tmp886 = 25000.0*_tmp1421*_tmp1557
    _tmp887 = _tmp665 + _tmp886
    _tmp888 = _tmp1552 + _tmp834
    _tmp890 = -_tmp1514*_tmp1556
    _tmp891 = _tmp854 + _tmp890
    _tmp893 = _tmp872 - 5750000.0 * _tmp1515 * _tmp3 + _tmp890
    _tmp924 = 189300.0*_tmp0*_tmp1517 - _tmp1322*_tmp51
    _tmp931 = _tmp8 * (_tmp1440 + 1569.0) - 1700.0 * _tmp27 * _tmp51
    _tmp1170 = 83427634273.0*_tmp1466 - 633105000000.0*_tmp8
    _tmp1171 = _tmp1447 + 633105000000.0*_tmp27
    _tmp937 = _tmp0 * (_tmp1170 * _tmp50 - _tmp11 * _tmp1171) - _tmp1364 * _tmp1530 + _tmp51 * (_tmp11 * _tmp1170 + _tmp1171 * _tmp50)
    _tmp944 = 84555000000.0*_tmp1499 - 84555000000.0*_tmp1500 + _tmp553
    _tmp1172 = _tmp6 - 1.0
    _tmp1174 = 5.0*right_wheel_dot + 23.0*shoulder_pan_dot
    _tmp1175 = _tmp1174 - 5.0*left_wheel_dot
    _tmp1290 = elbow_dot + shoulder_lift_dot
    _tmp1423 = _tmp1290 + wrist_1_dot
    _tmp1558 = _tmp1175*wrist_2_dot
    _tmp1559 = (1/57500000000000)*_tmp937
    _tmp1560 = _tmp1423*wrist_3_dot
    _tmp1561 = (83427634273/5000000000000)*_tmp1444
    _tmp1562 = _tmp1175*_tmp944
    _tmp1563 = 23.0*wrist_2_dot
    _tmp1564 = (1/57500000000000)*_tmp391
    _tmp953 = _tmp1558 * _tmp1559 + _tmp1561 * (_tmp5 * _tmp537 - 2.0 * _tmp1172 * _tmp1560) + _tmp1564 * (_tmp1562 * wrist_3_dot + _tmp1563 * (_tmp1120 * wrist_3_dot - 83427634273.0 * _tmp1423 * _tmp1502))
    _tmp1184 = _tmp1441 + 1127365727.0
    _tmp962 = _tmp1184*_tmp1528 + _tmp1529
    _tmp1199 = _tmp571*wrist_3_dot - _tmp579*wrist_1_dot
    _tmp1565 = 83427634273.0*_tmp714
    _tmp1566 = _tmp1565*wrist_3_dot
    _tmp1202 = _tmp1566 - _tmp841*wrist_1_dot
    _tmp1567 = 25000.0*shoulder_pan_dot
    _tmp1208 = _tmp1202 + _tmp1567*_tmp600 + _tmp873*shoulder_lift_dot
    _tmp1220 = _tmp1566 - _tmp888*wrist_1_dot
    _tmp1222 = _tmp1220 + _tmp1567*_tmp881 + _tmp893*shoulder_lift_dot
    _tmp1433 = 1918835588279.0*_tmp1533*_tmp537 + 166855268546.0*_tmp1558*_tmp695 - 46.0*_tmp1560*_tmp554
    _tmp1568 = _tmp579*wrist_2_dot
    _tmp1569 = 23.0*_tmp1568
    _tmp1227 = _tmp1569 + 23.0*_tmp664*wrist_1_dot
    _tmp1570 = 2.0*elbow_dot
    _tmp1232 = _tmp1570*shoulder_lift_dot + _tmp658
    _tmp1571 = 2.0*wrist_1_dot
    _tmp1235 = _tmp1290*_tmp1571 + _tmp640
    _tmp1238 = left_wheel_dot - right_wheel_dot
    _tmp1572 = (1/11500000000000)*shoulder_pan_dot
    _tmp1239 = 1 / 5000000000000 * _tmp604 - _tmp1238 * _tmp1572
    _tmp1242 = _tmp1570*(shoulder_lift_dot + wrist_1_dot) + _tmp1571*shoulder_lift_dot + _tmp640 + _tmp658 + _tmp668
    _tmp1243 = 25.0 * _tmp544 - 10.0 * _tmp1174 * left_wheel_dot + 529.0 * _tmp604 + 25.0 * _tmp877 + 230.0 * right_wheel_dot * shoulder_pan_dot
    _tmp1576 = _tmp1364*_tmp391
    _tmp1577 = (3725320249/1000000000000)*_tmp1576
    _tmp1579 = -85682365727/5000000000000*_tmp1576
    _tmp1580 = _tmp1561*_tmp391
    _tmp1581 = (85682365727/5000000000000)*_tmp5
    _tmp1583 = (83427634273/5000000000000)*_tmp21
    _tmp1584 = (1/423200000)*_tmp541
    _tmp1585 = (1/920000000)*_tmp604
    _tmp1586 = _tmp638*wrist_1_dot
    _tmp1587 = (1/52900000000000)*right_wheel_dot
    _tmp1588 = 23.0*shoulder_lift_dot
    _tmp1589 = _tmp1433*_tmp391
    _tmp1590 = (1/11500000000000)*_tmp1199*wrist_2_dot + (1/529000000000000)*_tmp1589
    _tmp1591 = _tmp884*wrist_1_dot
    _tmp1592 = (1/57500000000000)*wrist_3_dot
    _tmp1594 = (17/80000000)*_tmp924
    _tmp1595 = (1/105800000000000)*_tmp544
    _tmp1596 = (1/105800000000000)*_tmp877
    _tmp1598 = _tmp1587*left_wheel_dot
    _tmp1599 = _tmp1175*_tmp962
    _Mr_0_0 = _k20 + _tmp225 + _tmp234
    _Mr_0_4 = -_tmp441
    _Mr_0_5 = -_tmp421
    _Mr_0_6 = -_tmp452
    _Mr_1_1 = _tmp1029 - _tmp234 + _k21 * (-11358000.0 * _tmp1480 - _tmp1486 - 13098000.0 * _tmp3 + 100052963.0) + 243581279372853 / 1058000000000000
    _Mr_1_7 = -_tmp1577
    _Mr_2_2 = _k22 + 1 / 2500000000000 * _tmp0 * _tmp1469 + 1 / 2500000000000 * _tmp1004 * _tmp11 + 1 / 5000000000000 * _tmp1024 + 1 / 5000000000000 * _tmp1472 + 1 / 5000000000000 * _tmp1474 - _tmp1523 - 1 / 2500000000000 * _tmp27 * (_tmp1447 + _tmp1461)
    _Mr_3_3 = 51851887 / 40000000 * _tmp0 - _tmp529 + _k23 * (-25500.0 * _tmp1435 - _tmp1462 + 68688737.0) + 2559096657903 / 1000000000000
    _Mr_4_0 = -_tmp441
    _Mr_4_4 = -_tmp530
    _Mr_4_5 = -_tmp533
    _Mr_5_0 = -_tmp421
    _Mr_5_4 = -_tmp533
    _Mr_5_5 = _k24 + _tmp1172 * _tmp1583 - _tmp1522
    _Mr_6_0 = -_tmp452
    _Mr_6_6 = _tmp1583 + 1182782365727/5000000000000
    _Mr_7_1 = -_tmp1577
    _Vr_0_0 = _tmp1202 * _tmp1572 + _tmp1208 * _tmp1587 - _tmp1584 * _tmp544 + _tmp1585 * _tmp600 + _tmp1590 + 1 / 23000000000000 * _tmp638 * _tmp640 + 1 / 23000000000000 * _tmp656 * _tmp658 + 1 / 23000000000000 * _tmp668 * (575000.0 * _tmp1483 * _tmp32 - 375000.0 * _tmp1557 * _tmp3 - _tmp667) + 1 / 264500000000000 * elbow_dot * (_tmp1175 * _tmp862 - _tmp1569 + 23.0 * _tmp1586 + _tmp1588 * _tmp656) + 1 / 52900000000000 * left_wheel_dot * (125000.0 * _tmp541 * right_wheel_dot - _tmp1208) + 1 / 11500000000000 * shoulder_lift_dot * (_tmp1586 - _tmp1568 + _tmp873 * shoulder_pan_dot)
    _Vr_1_0 = -_tmp1220 * _tmp1572 - _tmp1222 * _tmp1587 - _tmp1584 * _tmp877 - _tmp1585 * _tmp881 - _tmp1590 + 1 / 23000000000000 * _tmp640 * _tmp884 + 1 / 23000000000000 * _tmp658 * _tmp887 + 1 / 23000000000000 * _tmp668 * (_tmp667 - _k25 * _tmp11 * _tmp32 + _tmp886) + 1 / 264500000000000 * elbow_dot * (_tmp1569 - _tmp1175 * _tmp891 + _tmp1588 * _tmp887 + 23.0 * _tmp1591) + 1 / 52900000000000 * left_wheel_dot * (_tmp1222 + 125000.0 * _tmp541 * right_wheel_dot) + 1 / 11500000000000 * shoulder_lift_dot * (_tmp1568 + _tmp1591 - _tmp893 * shoulder_pan_dot)
    _Vr_2_0 = -1 / 115000000000000 * _tmp1589 + _tmp1592 * (-_tmp1175 * _tmp1565 - _tmp1563 * _tmp571) + 1 / 4232000000 * _tmp544 * _tmp881 + 1 / 4232000000 * _tmp600 * _tmp877 + 1 / 5000000000000 * _tmp640 * _tmp664 + 1 / 5000000000000 * _tmp658 * _tmp665 + 1 / 5000000000000 * _tmp666 * _tmp668 + 1 / 57500000000000 * elbow_dot * (_tmp1227 - _tmp1175 * _tmp851 + _tmp1588 * _tmp665) + 3 / 423200000 * left_wheel_dot * right_wheel_dot * (_tmp1483 * _tmp3 - 2.0 * _tmp1484) + 1 / 57500000000000 * shoulder_lift_dot * (_tmp1227 - _tmp1175 * _tmp871) + 1 / 57500000000000 * wrist_1_dot * (_tmp1175 * _tmp833 + _tmp1569)
    _Vr_3_0 = -_tmp1232*_tmp1594 - _tmp1235*_tmp1597*_tmp931 + _tmp1239*_tmp871 + _tmp1483*_tmp1593 + _tmp1595*_tmp893 + _tmp1596*_tmp873 - _tmp1598*_tmp872 + _tmp953
    _Vr_4_0 = -2970117 / 80000000 * _tmp1235 * _tmp1517 + _tmp1239 * _tmp851 + _tmp1593 * (_tmp1482 - _tmp11 * _tmp1437 + _k26 * (_tmp0 * _tmp1273 + _tmp1107 * _tmp51)) + _tmp1594 * _tmp668 + _tmp1595 * _tmp891 + _tmp1596 * _tmp862 - _tmp1598 * _tmp854 + _tmp953
    _Vr_5_0 = -_tmp1595 * _tmp888 - _tmp1596 * _tmp841 + _tmp1597 * (1569.0 * _tmp1232 * _tmp8 + _k27 * _tmp1364 + _tmp668 * _tmp931) + _tmp1598 * _tmp834 + 1 / 115000000000000 * _tmp833 * (10.0 * _tmp1238 * shoulder_pan_dot - 23.0 * _tmp604) + _tmp953
    _Vr_6_0 = _tmp1592 * (_tmp1599 - 1918835588279.0 * _tmp1444 * wrist_2_dot) - _tmp1175 * _tmp1423 * _tmp1559 + 1 / 2645000000000000 * _tmp391 * (1058.0 * _tmp1184 * _tmp1560 + 44133218530417.0 * _tmp1242 * _tmp1502 + 83427634273.0 * _tmp1243 * _tmp695)
    _Vr_7_0 = (83427634273/2645000000000000)*_tmp1243*_tmp714 + (83427634273/5000000000000)*_tmp134*_tmp20*(_tmp1172*_tmp1242 + _tmp537) - _tmp1423*_tmp1564*(_tmp1184*_tmp1563 + _tmp1562) - 1/57500000000000*_tmp1599*wrist_2_dot
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp235*_u[1] + _tmp371*_u[2] + _tmp444*_u[3] + _Mr_0_4*_u[4] + _Mr_0_5*_u[5] + _Mr_0_6*_u[6] + _tmp1577*_u[7]
    _Mu_1_0 = _tmp235*_u[0] + _Mr_1_1*_u[1] + _tmp457*_u[2] + _tmp458*_u[3] + _tmp460*_u[4] + _tmp459*_u[5] + _tmp452*_u[6] + _Mr_1_7*_u[7]
    _Mu_2_0 = _tmp371*_u[0] + _tmp457*_u[1] + _Mr_2_2*_u[2] + _tmp516*_u[3] + _tmp515*_u[4] + _tmp517*_u[5] + _tmp523*_u[6] + _tmp1579*_u[7]
    _Mu_3_0 = _tmp444*_u[0] + _tmp458*_u[1] + _tmp516*_u[2] + _Mr_3_3*_u[3] + _tmp532*_u[4] + _tmp534*_u[5] + _tmp1580*_u[6] + _tmp1581*_u[7]
    _Mu_4_0 = _Mr_4_0*_u[0] + _tmp460*_u[1] + _tmp515*_u[2] + _tmp532*_u[3] + _Mr_4_4*_u[4] + _Mr_4_5*_u[5] + _tmp1580*_u[6] + _tmp1581*_u[7]
    _Mu_5_0 = _Mr_5_0*_u[0] + _tmp459*_u[1] + _tmp517*_u[2] + _tmp534*_u[3] + _Mr_5_4*_u[4] + _Mr_5_5*_u[5] + _tmp1580*_u[6] + _tmp1581*_u[7]
    _Mu_6_0 = _Mr_6_0*_u[0] + _tmp452*_u[1] + _tmp523*_u[2] + _tmp1580*_u[3] + _tmp1580*_u[4] + _tmp1580*_u[5] + _Mr_6_6*_u[6]
    _Mu_7_0 = _tmp1577*_u[0] + _Mr_7_1*_u[1] + _tmp1579*_u[2] + _tmp1581*_u[3] + _tmp1581*_u[4] + _tmp1581*_u[5] + _Mr_7_7*_u[7]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    _out_5_0 = _Mu_5_0 + _Vr_5_0
    _out_6_0 = _Mu_6_0 + _Vr_6_0
    _out_7_0 = _Mu_7_0 + _Vr_7_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0, _out_6_0, _out_7_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, wrist_3_dot, = _eta
    m_wrist_3_link, g, = _p
    _tmp0 = np.cos(elbow)
    _tmp1 = _tmp0**2
    _tmp3 = np.sin(shoulder_pan)
    _tmp5 = np.cos(wrist_2)
    _tmp6 = _tmp5**2
    _tmp8 = np.cos(wrist_1)
    _tmp9 = _tmp8**2
    _tmp11 = np.cos(shoulder_lift)
    _tmp12 = _tmp11**2
    _tmp20 = np.cos(wrist_3)
    _tmp21 = _tmp20**2
    _tmp27 = np.sin(wrist_1)
    _tmp32 = np.cos(shoulder_pan)
    _tmp50 = np.sin(shoulder_lift)
    _tmp51 = np.sin(elbow)
    _tmp134 = np.sin(wrist_3)
    _tmp1434 = 631*_tmp27
    _tmp968 = _tmp1434 - 2615
    _tmp1435 = _tmp0*_tmp968
    _tmp1436 = _tmp51*_tmp8
    _tmp1244 = 3*_tmp1435 + 1893*_tmp1436 - 8500
    _tmp1437 = 3050111*_tmp0
    _tmp974 = _tmp1437 + 8706130
    _tmp1438 = 100*m_wrist_3_link
    _tmp1296 = _tmp1244*_tmp1438 - _tmp974
    _tmp1439 = 2*_tmp9
    _tmp1246 = _tmp1439 - 1
    _tmp1440 = 1700*_tmp0
    _tmp984 = 3138*_tmp1 + _tmp1440 - 1569
    _tmp1441 = 83427634273*_tmp21
    _tmp990 = _tmp1441*(_tmp6 + 1)
    _tmp1442 = 83427634273*_tmp6
    _tmp1248 = _tmp1442 - _tmp990
    _tmp1301 = _tmp1248 - 1082472444690
    _tmp1443 = _tmp1301 + 44793112500*m_wrist_3_link
    _tmp1444 = _tmp134*_tmp20
    _tmp1445 = _tmp1444*_tmp8
    _tmp1446 = _tmp1445*_tmp5
    _tmp1447 = 83427634273*_tmp1446
    _tmp1001 = 4*_tmp27*(_tmp1447 + 92816156250*m_wrist_3_link)
    _tmp1307 = _tmp1248 + 1730760784965
    _tmp1448 = -_tmp1439*_tmp1443
    _tmp1449 = _tmp1307 - _tmp1001 + _tmp1448 + 814093425000 * m_wrist_3_link
    _tmp1450 = 2*_tmp1
    _tmp1451 = _tmp1450 - 1
    _tmp1452 = _tmp1444*_tmp5
    _tmp1453 = 83427634273*_tmp1452
    _tmp1454 = _tmp1246*_tmp1453
    _tmp1455 = _tmp1451*_tmp1454
    _tmp1456 = _tmp968*m_wrist_3_link
    _tmp1457 = 318750000*_tmp1456
    _tmp1458 = 118312500*m_wrist_3_link
    _tmp1459 = _tmp1458*_tmp984
    _tmp1460 = -_tmp1443*_tmp27
    _tmp1004 = _tmp50 * (_tmp51 * (_tmp1457 - _tmp0 * _tmp1449 - 3240742937500) - _tmp1455 + _tmp8 * (-_tmp1451 * _tmp1460 - _tmp1459))
    _tmp1322 = 300*_tmp1456 - 3050111
    _tmp1461 = 185632312500*m_wrist_3_link
    _tmp1255 = _tmp1460 + _tmp1461
    _tmp1324 = _tmp1255*_tmp8 + _tmp1454
    _tmp1462 = 16090500*_tmp1436
    _tmp1019 = 14850585 * _tmp27 - _tmp1462 + 3561263
    _tmp1464 = 25000*m_wrist_3_link
    _tmp1465 = _tmp1019*_tmp1464
    _tmp1466 = _tmp1444*_tmp27*_tmp5
    _tmp1467 = _tmp1466*_tmp8
    _tmp1468 = 333710537092*_tmp1467
    _tmp1469 = _tmp1324*_tmp51
    _tmp1470 = 159375000*_tmp1456 + _tmp1469 - 1620371468750
    _tmp1471 = 4*_tmp0
    _tmp1024 = _tmp12*(-_tmp1248 - _tmp1448 + _tmp1449*_tmp1450 + _tmp1465 + _tmp1468 - _tmp1470*_tmp1471 + 6874639719585)
    _tmp1026 = _tmp21 - 1
    _tmp1472 = -_tmp1*_tmp1449
    _tmp1473 = _tmp1026*_tmp6
    _tmp1474 = -_tmp1443*_tmp9
    _tmp1475 = _tmp1296*_tmp32
    _tmp1476 = _tmp0*_tmp1324
    _tmp1477 = 375000*_tmp32
    _tmp1478 = _tmp1322*_tmp50
    _tmp1029 = (1/105800000000000)*_tmp1024 + (1/52900000000000)*_tmp11*(_tmp1004 - 375000*_tmp1475) - 83427634273/52900000000000*_tmp1467 + (1/105800000000000)*_tmp1472 - 83427634273/105800000000000*_tmp1473 + (1/105800000000000)*_tmp1474 - 3989013/211600000*_tmp3 + (1/52900000000000)*_tmp51*(_tmp1476 + _tmp1477*_tmp1478)
    _tmp1479 = _tmp50*_tmp8
    _tmp1480 = _tmp0*_tmp1479*_tmp32
    _tmp225 = _tmp1029 - 3/846400000*m_wrist_3_link*(378600*_tmp1480 + 990039*_tmp27 + 436600*_tmp3)
    _tmp1030 = 109150*m_wrist_3_link + 1329671
    _tmp1260 = 631*_tmp0*_tmp8 - _tmp51*_tmp968
    _tmp1344 = _tmp11*_tmp1244 + 3*_tmp1260*_tmp50
    _tmp1481 = _tmp50*_tmp51
    _tmp1482 = 3050111*_tmp1481
    _tmp1483 = _tmp1344 * _tmp1438 - _tmp11 * _tmp974 + _tmp1482
    _tmp1484 = _tmp1030*_tmp32
    _tmp1485 = -_tmp1483*_tmp3
    _tmp234 = (1/46000000)*_tmp1484 + (1/92000000)*_tmp1485
    _tmp235 = -_tmp225 - (57732963 / 8464000000 * m_wrist_3_link + 11847539372853 / 1058000000000000)
    _tmp370 = (1/20000000)*_tmp1484 + (1/40000000)*_tmp1485
    _tmp1486 = 29701170*_tmp27
    _tmp1044 = 5679000*_tmp1480 + _tmp1486 + 6549000*_tmp3 - 69892963
    _tmp1053 = _tmp1443 - _tmp1443 * _tmp1450
    _tmp1487 = (3989013/92000000)*_tmp3
    _tmp1489 = (83427634273/23000000000000)*_tmp1473
    _tmp1490 = 1 / 1840000000 * m_wrist_3_link * _tmp1044
    _tmp1491 = (1/23000000000000)*_tmp1474
    _tmp1492 = (83427634273/11500000000000)*_tmp1467
    _tmp1493 = _tmp1476 + 187500*_tmp1478*_tmp32
    _tmp1494 = (1/11500000000000)*_tmp51
    _tmp1495 = 187500*_tmp1475
    _tmp1496 = (1/11500000000000)*_tmp11
    _tmp371 = (1/23000000000000)*_tmp1*_tmp1449 + (1/23000000000000)*_tmp12*(_tmp1248 + _tmp1448 - _tmp1449*_tmp1450 - _tmp1465 - _tmp1468 + _tmp1470*_tmp1471 - 6874639719585) + _tmp1487 + _tmp1489 + _tmp1490 - _tmp1491 + _tmp1492 - _tmp1493*_tmp1494 + _tmp1496*(_tmp1495 + _tmp50*(_tmp1455 + _tmp51*(_tmp0*_tmp1449 - _tmp1457 + 3240742937500) + _tmp8*(_tmp1053*_tmp27 + _tmp1459))) - _tmp370 - 4991599270617/23000000000000
    _tmp1497 = _tmp11*_tmp8
    _tmp1498 = _tmp27*_tmp50
    _tmp1263 = _tmp1497 - _tmp1498
    _tmp1265 = _tmp11*_tmp27 + _tmp1479
    _tmp1499 = _tmp0*_tmp1263
    _tmp1500 = _tmp1265*_tmp51
    _tmp1361 = _tmp1499 - _tmp1500
    _tmp391 = np.sin(wrist_2)
    _tmp1501 = 3000*_tmp3
    _tmp1066 = _tmp1501 - 2183
    _tmp1364 = _tmp0*_tmp1265 + _tmp1263*_tmp51
    _tmp1502 = _tmp1026*_tmp5
    _tmp1503 = _tmp1361*_tmp1444
    _tmp1076 = _tmp391*(-_tmp1364*_tmp1502 - _tmp1503)
    _tmp1504 = _tmp1361*m_wrist_3_link
    _tmp420 = -1893/1840000000*_tmp1066*_tmp1504 + (83427634273/23000000000000)*_tmp1076
    _tmp1505 = _tmp1504*_tmp32
    _tmp1506 = (1893/400000)*_tmp1505
    _tmp421 = _tmp1506 + _tmp420
    _tmp1077 = 784500*m_wrist_3_link + 3050111
    _tmp1507 = _tmp0*_tmp50
    _tmp1508 = _tmp11*_tmp51
    _tmp1269 = _tmp1507 + _tmp1508
    _tmp1082 = 1712563500*m_wrist_3_link + 2763914083
    _tmp1083 = _tmp1082 - _tmp1077 * _tmp1501
    _tmp1509 = 4600*_tmp1077*_tmp32
    _tmp1510 = (1/184000000000)*_tmp1269
    _tmp441 = _tmp1510*(_tmp1083 + _tmp1509) + _tmp421
    _tmp1085 = 85000*m_wrist_3_link + 870613
    _tmp1087 = 185555000*m_wrist_3_link + 1599131051
    _tmp1511 = 15*_tmp3
    _tmp1512 = 23*_tmp32
    _tmp444 = 1 / 18400000000 * _tmp50 * (200 * _tmp1085 * (_tmp1511 - _tmp1512) - _tmp1087) - _tmp441
    _tmp1088 = _tmp1441 + 1182782365727
    _tmp1089 = _tmp1088*_tmp27 + _tmp1447
    _tmp1093 = 83427634273 * _tmp134 * _tmp20 * _tmp27 * _tmp5 - _tmp1088 * _tmp8
    _tmp1094 = _tmp51*(_tmp1089*_tmp11 - _tmp1093*_tmp50)
    _tmp1095 = _tmp0*(_tmp1089*_tmp50 + _tmp1093*_tmp11)
    _tmp452 = (1/23000000000000)*_tmp1094 + (1/23000000000000)*_tmp1095
    _tmp457 = (1/23000000000000)*_tmp1024 + (1/23000000000000)*_tmp1472 - _tmp1487 - _tmp1489 - _tmp1490 + _tmp1491 - _tmp1492 + _tmp1493*_tmp1494 + _tmp1496*(_tmp1004 - _tmp1495) - _tmp370 + 4991599270617/23000000000000
    _tmp1513 = 83427634273*_tmp391
    _tmp1101 = _tmp1513*(_tmp134*_tmp20*_tmp27 - _tmp1502*_tmp8) - 1143791625000*_tmp3 + 37500*m_wrist_3_link*(_tmp1066*_tmp1434 - 7845000*_tmp3 + 5708545) + 345489260375
    _tmp1514 = _tmp1077*_tmp1269 + 189300*_tmp1504
    _tmp1380 = _tmp1445 + _tmp1502*_tmp27
    _tmp1515 = _tmp1085*_tmp50
    _tmp1516 = _tmp1514 + 10*_tmp1515
    _tmp1517 = _tmp8*m_wrist_3_link
    _tmp1518 = 23662500*_tmp1066*_tmp1517 + _tmp1380*_tmp1513
    _tmp1519 = 3750000*_tmp1085*_tmp3
    _tmp458 = 1 / 23000000000000 * _tmp11 * (_tmp1101 * _tmp51 - _tmp0 * _tmp1518) - 1 / 40000000 * _tmp1516 * _tmp32 + 1 / 23000000000000 * _tmp50 * (231943750000 * m_wrist_3_link + 1998913813750 + _tmp0 * _tmp1101 + _tmp1518 * _tmp51 - _tmp1519)
    _tmp459 = _tmp420 - _tmp1506
    _tmp460 = _tmp1510*(_tmp1083 - _tmp1509) + _tmp459
    _tmp1520 = _tmp50*_tmp968
    _tmp1107 = 631*_tmp1497 - _tmp1520
    _tmp1273 = _tmp11*_tmp968 + 631*_tmp1479
    _tmp1109 = m_wrist_3_link*(_tmp0*_tmp1107 - _tmp1273*_tmp51)
    _tmp1521 = (83427634273/5000000000000)*_tmp1076
    _tmp515 = (6549/400000000)*_tmp1109 + (2763914083/40000000000)*_tmp1507 + (2763914083/40000000000)*_tmp1508 + _tmp1521
    _tmp516 = (1/4000000000)*_tmp1087*_tmp50 + _tmp515
    _tmp517 = (4132419/400000000)*_tmp1504 + _tmp1521
    _tmp523 = (1/5000000000000)*_tmp1094 + (1/5000000000000)*_tmp1095
    _tmp1522 = (83427634273/5000000000000)*_tmp6
    _tmp1523 = _tmp1026*_tmp1522
    _tmp528 = 83427634273 / 5000000000000 * _tmp21 - _tmp1523
    _tmp1524 = _tmp27*m_wrist_3_link
    _tmp529 = (2970117/40000000)*_tmp1524 + _tmp528
    _tmp530 = _tmp529 - (32563737 / 200000000 * m_wrist_3_link + 822909156993 / 1000000000000)
    _tmp531 = (32181/800000)*m_wrist_3_link*(_tmp0*_tmp27 + _tmp1436)
    _tmp532 = 17 / 80000000 * _tmp1077 * _tmp0 - _tmp530 - _tmp531
    _tmp1114 = 2615*_tmp27 - 631
    _tmp1526 = _tmp1114*m_wrist_3_link
    _tmp533 = (5679/400000000)*_tmp1526 + _tmp528 - 128083755531/500000000000
    _tmp534 = -_tmp531 - _tmp533
    _tmp537 = wrist_2_dot**2
    _tmp1527 = _tmp1030*_tmp3
    _tmp541 = 300000 * m_wrist_3_link + 4241800 + -_tmp1483 * _tmp32 - 2 * _tmp1527
    _tmp544 = right_wheel_dot**2
    _tmp1118 = _tmp1446 + _tmp21*_tmp27
    _tmp1119 = _tmp1466 - _tmp21*_tmp8
    _tmp553 = 83427634273*_tmp0*(_tmp11*_tmp1119 + _tmp1118*_tmp50) + 83427634273*_tmp51*(_tmp11*_tmp1118 - _tmp1119*_tmp50)
    _tmp554 = 1127365727 * _tmp1500 - 1127365727 * _tmp1499 + _tmp553
    _tmp1120 = _tmp1441 - 84555000000
    _tmp1528 = _tmp1364*_tmp5
    _tmp1529 = 83427634273*_tmp1503
    _tmp571 = -_tmp1120*_tmp1528 - _tmp1529
    _tmp1122 = _tmp1441 + 549677365727
    _tmp1530 = _tmp1026*_tmp1442
    _tmp579 = _tmp1364*(_tmp1122 - _tmp1530)
    _tmp599 = 30 * _tmp1484 - _tmp1483 * _tmp1511
    _tmp1531 = 46*_tmp1527
    _tmp600 = _tmp1483*_tmp1512 + _tmp1531 + _tmp599
    _tmp604 = shoulder_pan_dot**2
    _tmp1532 = _tmp1364*m_wrist_3_link
    _tmp1533 = _tmp1364*_tmp1444
    _tmp1534 = _tmp1361*_tmp1502 - _tmp1533
    _tmp638 = _tmp1513 * _tmp1534 + 23662500 * _tmp1532 * (4600 * _tmp32 - _tmp1066)
    _tmp640 = wrist_1_dot**2
    _tmp1535 = _tmp0*_tmp11
    _tmp1128 = _tmp1077 * (_tmp50 * _tmp51 - _tmp1535)
    _tmp1279 = 125 * _tmp1535 - 125 * _tmp1481
    _tmp656 = 575000 * _tmp1128 * _tmp32 - _tmp1083 * _tmp1279 + _tmp638
    _tmp658 = elbow_dot**2
    _tmp664 = -51655237500*_tmp1532 - 83427634273*_tmp1534*_tmp391
    _tmp665 = _tmp1082*_tmp1279 + _tmp664
    _tmp666 = 1250*_tmp1087*_tmp11 + _tmp665
    _tmp667 = _tmp666 - _tmp11 * _tmp1519
    _tmp668 = shoulder_lift_dot**2
    _tmp1536 = 2*_tmp12
    _tmp1400 = _tmp1536 - 1
    _tmp1537 = _tmp11*_tmp50
    _tmp1281 = _tmp1246*_tmp1537 + _tmp1400*_tmp27*_tmp8
    _tmp1538 = _tmp1246*_tmp1400
    _tmp1539 = _tmp1497*_tmp1498
    _tmp1540 = 4 * _tmp1539 - _tmp1538
    _tmp1541 = _tmp1281*_tmp1451
    _tmp1542 = _tmp0*_tmp51
    _tmp1144 = _tmp1540*_tmp1542 - _tmp1541
    _tmp1543 = _tmp12*_tmp1246
    _tmp1544 = 2*_tmp1281*_tmp1542
    _tmp1545 = 2*_tmp1539
    _tmp1149 = -_tmp1*_tmp1540 - _tmp1543 - _tmp1544 + _tmp1545 + _tmp9
    _tmp1150 = _tmp1149 - 1
    _tmp695 = _tmp1144*_tmp1444 + _tmp5*(_tmp1*_tmp1540 + _tmp1150*_tmp21 + _tmp1543 + _tmp1544 - _tmp1545 - _tmp9 + 1)
    _tmp714 = _tmp1444 * (_tmp1149 + _tmp1150 * _tmp6) + _tmp5 * (_tmp1144 + 2 * _tmp21 * (_tmp1541 - _tmp1540 * _tmp1542))
    _tmp1546 = 70987500*_tmp1526
    _tmp1151 = -_tmp1301 - _tmp1448 + _tmp1546
    _tmp1152 = _tmp1301 - _tmp1546
    _tmp1547 = 333710537092*_tmp1452*_tmp1537
    _tmp1154 = _tmp1547 - _tmp1443
    _tmp1548 = -_tmp1443*_tmp1536
    _tmp1411 = _tmp1154 - _tmp1548
    _tmp1286 = _tmp1400*_tmp1453 - _tmp1443*_tmp1537
    _tmp1551 = _tmp1286*_tmp1471*_tmp51
    _tmp833 = _tmp0 * (201131250000 * m_wrist_3_link * _tmp11 * _tmp1498 + _tmp51 * (_tmp1151 * _tmp1536 + _tmp1152 + _tmp1154 * _tmp1439 - _tmp1547)) + 201131250000 * _tmp12 * _tmp1524 * _tmp51 - _tmp1451 * _tmp1453 * _tmp1538 + _tmp1537 * (_tmp1151 * _tmp1450 + _tmp1152 + _tmp1448) + _tmp8 * (_tmp1458 * (1569 * _tmp1 - _tmp12 * _tmp984 + 2 * _tmp1508 * _tmp50 * (1569 * _tmp0 + 850) - 1569) + _tmp27 * (_tmp1411 * _tmp1450 + _tmp1443 - _tmp1547 + _tmp1548 + _tmp1551))
    _tmp834 = _tmp833 - 70987500000 * _tmp1505
    _tmp1552 = 108847500000*_tmp1504*_tmp3
    _tmp841 = _tmp834 - _tmp1552
    _tmp1160 = 1650065*_tmp27 - 3618193
    _tmp1553 = 225000 * m_wrist_3_link * _tmp1160 - _tmp1307
    _tmp850 = _tmp1439 * (_tmp1053 * _tmp1537 - _tmp1411 * _tmp1542 + _tmp1453 * (_tmp1400 * _tmp1450 - _tmp1536 + 1)) - _tmp1400 * _tmp1451 * _tmp1453 + _tmp1537 * (-_tmp1248 - _tmp1450 * _tmp1553 + 371264625000 * _tmp1524) + _tmp1542 * (_tmp1547 - _tmp1536 * _tmp1553 + _tmp1553) + _tmp8 * (_tmp1461 * (_tmp1400 * _tmp1451 - 4 * _tmp1507 * _tmp1508) + _tmp27 * (-_tmp1411 * _tmp1451 - _tmp1551))
    _tmp1554 = 3240742937500*_tmp51
    _tmp1555 = 5*_tmp1537
    _tmp851 = _tmp12*_tmp1554 + _tmp1555*(648148587500*_tmp0 - 346152156993) + _tmp850 + 75000*m_wrist_3_link*(4250*_tmp12*_tmp1260 + _tmp1537*(-4250*_tmp1435 - 2681750*_tmp1436 - 10854579))
    _tmp853 = _tmp1477*(300*_tmp1109 + _tmp1437*_tmp50 + 3050111*_tmp1508)
    _tmp854 = _tmp851 + _tmp853
    _tmp1556 = 575000*_tmp3
    _tmp862 = _tmp1514*_tmp1556 + _tmp854
    _tmp871 = _tmp1400 * _tmp1554 + _tmp1464 * (12750 * _tmp0 * (631 * _tmp1400 * _tmp8 - 2 * _tmp11 * _tmp1520) + 3561263 * _tmp1537 + 12750 * _tmp51 * (-1262 * _tmp1497 * _tmp50 - _tmp1536 * _tmp968 + 631 * _tmp27 - 2615)) + _tmp1555 * (1296297175000 * _tmp0 + 1374927943917) + _tmp850
    _tmp872 = 3750000*_tmp1515*_tmp32 + _tmp853 + _tmp871
    _tmp873 = _tmp1516*_tmp1556 + _tmp872
    _tmp877 = left_wheel_dot**2
    _tmp881 = -_tmp1483*_tmp1512 - _tmp1531 + _tmp599
    _tmp1421 = _tmp1511 + _tmp1512
    _tmp884 = 4732500000*_tmp1421*_tmp1532 + _tmp664
    _tmp1557 = _tmp1128 + 189300*_tmp1532
    _tmp886 = 25000*_tmp1421*_tmp1557
    _tmp887 = _tmp665 + _tmp886
    _tmp888 = _tmp1552 + _tmp834
    _tmp890 = -_tmp1514*_tmp1556
    _tmp891 = _tmp854 + _tmp890
    _tmp893 = _tmp872 - 5750000 * _tmp1515 * _tmp3 + _tmp890
    _tmp924 = 189300*_tmp0*_tmp1517 - _tmp1322*_tmp51
    _tmp931 = _tmp8 * (_tmp1440 + 1569) - 1700 * _tmp27 * _tmp51
    _tmp1170 = 83427634273*_tmp1466 - 633105000000*_tmp8
    _tmp1171 = _tmp1447 + 633105000000*_tmp27
    _tmp937 = _tmp0 * (_tmp1170 * _tmp50 - _tmp11 * _tmp1171) - _tmp1364 * _tmp1530 + _tmp51 * (_tmp11 * _tmp1170 + _tmp1171 * _tmp50)
    _tmp944 = 84555000000*_tmp1499 - 84555000000*_tmp1500 + _tmp553
    _tmp1172 = _tmp6 - 1
    _tmp1174 = 5*right_wheel_dot + 23*shoulder_pan_dot
    _tmp1175 = _tmp1174 - 5*left_wheel_dot
    _tmp1290 = elbow_dot + shoulder_lift_dot
    _tmp1423 = _tmp1290 + wrist_1_dot
    _tmp1558 = _tmp1175*wrist_2_dot
    _tmp1559 = (1/57500000000000)*_tmp937
    _tmp1560 = _tmp1423*wrist_3_dot
    _tmp1561 = (83427634273/5000000000000)*_tmp1444
    _tmp1562 = _tmp1175*_tmp944
    _tmp1563 = 23*wrist_2_dot
    _tmp1564 = (1/57500000000000)*_tmp391
    _tmp953 = _tmp1558 * _tmp1559 + _tmp1561 * (_tmp5 * _tmp537 - 2 * _tmp1172 * _tmp1560) + _tmp1564 * (_tmp1562 * wrist_3_dot + _tmp1563 * (_tmp1120 * wrist_3_dot - 83427634273 * _tmp1423 * _tmp1502))
    _tmp1184 = _tmp1441 + 1127365727
    _tmp962 = _tmp1184*_tmp1528 + _tmp1529
    _tmp1199 = _tmp571*wrist_3_dot - _tmp579*wrist_1_dot
    _tmp1565 = 83427634273*_tmp714
    _tmp1566 = _tmp1565*wrist_3_dot
    _tmp1202 = _tmp1566 - _tmp841*wrist_1_dot
    _tmp1567 = 25000*shoulder_pan_dot
    _tmp1208 = _tmp1202 + _tmp1567*_tmp600 + _tmp873*shoulder_lift_dot
    _tmp1220 = _tmp1566 - _tmp888*wrist_1_dot
    _tmp1222 = _tmp1220 + _tmp1567*_tmp881 + _tmp893*shoulder_lift_dot
    _tmp1433 = 1918835588279*_tmp1533*_tmp537 + 166855268546*_tmp1558*_tmp695 - 46*_tmp1560*_tmp554
    _tmp1568 = _tmp579*wrist_2_dot
    _tmp1569 = 23*_tmp1568
    _tmp1227 = _tmp1569 + 23*_tmp664*wrist_1_dot
    _tmp1570 = 2*elbow_dot
    _tmp1232 = _tmp1570*shoulder_lift_dot + _tmp658
    _tmp1571 = 2*wrist_1_dot
    _tmp1235 = _tmp1290*_tmp1571 + _tmp640
    _tmp1238 = left_wheel_dot - right_wheel_dot
    _tmp1572 = (1/11500000000000)*shoulder_pan_dot
    _tmp1239 = 1 / 5000000000000 * _tmp604 - _tmp1238 * _tmp1572
    _tmp1242 = _tmp1570*(shoulder_lift_dot + wrist_1_dot) + _tmp1571*shoulder_lift_dot + _tmp640 + _tmp658 + _tmp668
    _tmp1243 = 25 * _tmp544 - 10 * _tmp1174 * left_wheel_dot + 529 * _tmp604 + 25 * _tmp877 + 230 * right_wheel_dot * shoulder_pan_dot
    _tmp1576 = _tmp1364*_tmp391
    _tmp1577 = (3725320249/1000000000000)*_tmp1576
    _tmp1579 = -85682365727/5000000000000*_tmp1576
    _tmp1580 = _tmp1561*_tmp391
    _tmp1581 = (85682365727/5000000000000)*_tmp5
    _tmp1583 = (83427634273/5000000000000)*_tmp21
    _tmp1584 = (1/423200000)*_tmp541
    _tmp1585 = (1/920000000)*_tmp604
    _tmp1586 = _tmp638*wrist_1_dot
    _tmp1587 = (1/52900000000000)*right_wheel_dot
    _tmp1588 = 23*shoulder_lift_dot
    _tmp1589 = _tmp1433*_tmp391
    _tmp1590 = (1/11500000000000)*_tmp1199*wrist_2_dot + (1/529000000000000)*_tmp1589
    _tmp1591 = _tmp884*wrist_1_dot
    _tmp1592 = (1/57500000000000)*wrist_3_dot
    _tmp1593 = (1/2000000)*g
    _tmp1594 = (17/80000000)*_tmp924
    _tmp1595 = (1/105800000000000)*_tmp544
    _tmp1596 = (1/105800000000000)*_tmp877
    _tmp1597 = (1893/80000000)*m_wrist_3_link
    _tmp1598 = _tmp1587*left_wheel_dot
    _tmp1599 = _tmp1175*_tmp962
    _Mr_0_0 = 100052963 / 8464000000 * m_wrist_3_link + 243581279372853 / 1058000000000000 + _tmp225 + _tmp234
    _Mr_0_4 = -_tmp441
    _Mr_0_5 = -_tmp421
    _Mr_0_6 = -_tmp452
    _Mr_1_1 = _tmp1029 - _tmp234 + (1/8464000000)*m_wrist_3_link*(-11358000*_tmp1480 - _tmp1486 - 13098000*_tmp3 + 100052963) + 243581279372853/1058000000000000
    _Mr_1_7 = -_tmp1577
    _Mr_2_2 = 69892963 / 400000000 * m_wrist_3_link + 4991599270617 / 5000000000000 + 1 / 2500000000000 * _tmp0 * _tmp1469 + 1 / 2500000000000 * _tmp1004 * _tmp11 + 1 / 5000000000000 * _tmp1024 + 1 / 5000000000000 * _tmp1472 + 1 / 5000000000000 * _tmp1474 - _tmp1523 - 1 / 2500000000000 * _tmp27 * (_tmp1447 + _tmp1461)
    _Mr_3_3 = (51851887/40000000)*_tmp0 - _tmp529 + (1/200000000)*m_wrist_3_link*(-25500*_tmp1435 - _tmp1462 + 68688737) + 2559096657903/1000000000000
    _Mr_4_0 = -_tmp441
    _Mr_4_4 = -_tmp530
    _Mr_4_5 = -_tmp533
    _Mr_5_0 = -_tmp421
    _Mr_5_4 = -_tmp533
    _Mr_5_5 = 3583449 / 400000000 * m_wrist_3_link + 128083755531 / 500000000000 + _tmp1172 * _tmp1583 - _tmp1522
    _Mr_6_0 = -_tmp452
    _Mr_6_6 = _tmp1583 + 1182782365727/5000000000000
    _Mr_7_1 = -_tmp1577
    _Mr_7_7 = 85682365727/5000000000000
    _Vr_0_0 = _tmp1202 * _tmp1572 + _tmp1208 * _tmp1587 - _tmp1584 * _tmp544 + _tmp1585 * _tmp600 + _tmp1590 + 1 / 23000000000000 * _tmp638 * _tmp640 + 1 / 23000000000000 * _tmp656 * _tmp658 + 1 / 23000000000000 * _tmp668 * (575000 * _tmp1483 * _tmp32 - 375000 * _tmp1557 * _tmp3 - _tmp667) + 1 / 264500000000000 * elbow_dot * (_tmp1175 * _tmp862 - _tmp1569 + 23 * _tmp1586 + _tmp1588 * _tmp656) + 1 / 52900000000000 * left_wheel_dot * (125000 * _tmp541 * right_wheel_dot - _tmp1208) + 1 / 11500000000000 * shoulder_lift_dot * (_tmp1586 - _tmp1568 + _tmp873 * shoulder_pan_dot)
    _Vr_1_0 = -_tmp1220 * _tmp1572 - _tmp1222 * _tmp1587 - _tmp1584 * _tmp877 - _tmp1585 * _tmp881 - _tmp1590 + 1 / 23000000000000 * _tmp640 * _tmp884 + 1 / 23000000000000 * _tmp658 * _tmp887 + 1 / 23000000000000 * _tmp668 * (_tmp667 - 5750000 * _tmp1085 * _tmp11 * _tmp32 + _tmp886) + 1 / 264500000000000 * elbow_dot * (_tmp1569 - _tmp1175 * _tmp891 + _tmp1588 * _tmp887 + 23 * _tmp1591) + 1 / 52900000000000 * left_wheel_dot * (_tmp1222 + 125000 * _tmp541 * right_wheel_dot) + 1 / 11500000000000 * shoulder_lift_dot * (_tmp1568 + _tmp1591 - _tmp893 * shoulder_pan_dot)
    _Vr_2_0 = -1 / 115000000000000 * _tmp1589 + _tmp1592 * (-_tmp1175 * _tmp1565 - _tmp1563 * _tmp571) + 1 / 4232000000 * _tmp544 * _tmp881 + 1 / 4232000000 * _tmp600 * _tmp877 + 1 / 5000000000000 * _tmp640 * _tmp664 + 1 / 5000000000000 * _tmp658 * _tmp665 + 1 / 5000000000000 * _tmp666 * _tmp668 + 1 / 57500000000000 * elbow_dot * (_tmp1227 - _tmp1175 * _tmp851 + _tmp1588 * _tmp665) + 3 / 423200000 * left_wheel_dot * right_wheel_dot * (_tmp1483 * _tmp3 - 2 * _tmp1484) + 1 / 57500000000000 * shoulder_lift_dot * (_tmp1227 - _tmp1175 * _tmp871) + 1 / 57500000000000 * wrist_1_dot * (_tmp1175 * _tmp833 + _tmp1569)
    _Vr_3_0 = -_tmp1232*_tmp1594 - _tmp1235*_tmp1597*_tmp931 + _tmp1239*_tmp871 + _tmp1483*_tmp1593 + _tmp1595*_tmp893 + _tmp1596*_tmp873 - _tmp1598*_tmp872 + _tmp953
    _Vr_4_0 = -2970117 / 80000000 * _tmp1235 * _tmp1517 + _tmp1239 * _tmp851 + _tmp1593 * (_tmp1482 - _tmp11 * _tmp1437 + 300 * m_wrist_3_link * (_tmp0 * _tmp1273 + _tmp1107 * _tmp51)) + _tmp1594 * _tmp668 + _tmp1595 * _tmp891 + _tmp1596 * _tmp862 - _tmp1598 * _tmp854 + _tmp953
    _Vr_5_0 = -_tmp1595 * _tmp888 - _tmp1596 * _tmp841 + _tmp1597 * (1569 * _tmp1232 * _tmp8 + 4000 * g * _tmp1364 + _tmp668 * _tmp931) + _tmp1598 * _tmp834 + 1 / 115000000000000 * _tmp833 * (10 * _tmp1238 * shoulder_pan_dot - 23 * _tmp604) + _tmp953
    _Vr_6_0 = _tmp1592 * (_tmp1599 - 1918835588279 * _tmp1444 * wrist_2_dot) - _tmp1175 * _tmp1423 * _tmp1559 + 1 / 2645000000000000 * _tmp391 * (1058 * _tmp1184 * _tmp1560 + 44133218530417 * _tmp1242 * _tmp1502 + 83427634273 * _tmp1243 * _tmp695)
    _Vr_7_0 = (83427634273/2645000000000000)*_tmp1243*_tmp714 + (83427634273/5000000000000)*_tmp134*_tmp20*(_tmp1172*_tmp1242 + _tmp537) - _tmp1423*_tmp1564*(_tmp1184*_tmp1563 + _tmp1562) - 1/57500000000000*_tmp1599*wrist_2_dot
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp235*_u[1] + _tmp371*_u[2] + _tmp444*_u[3] + _Mr_0_4*_u[4] + _Mr_0_5*_u[5] + _Mr_0_6*_u[6] + _tmp1577*_u[7]
    _Mu_1_0 = _tmp235*_u[0] + _Mr_1_1*_u[1] + _tmp457*_u[2] + _tmp458*_u[3] + _tmp460*_u[4] + _tmp459*_u[5] + _tmp452*_u[6] + _Mr_1_7*_u[7]
    _Mu_2_0 = _tmp371*_u[0] + _tmp457*_u[1] + _Mr_2_2*_u[2] + _tmp516*_u[3] + _tmp515*_u[4] + _tmp517*_u[5] + _tmp523*_u[6] + _tmp1579*_u[7]
    _Mu_3_0 = _tmp444*_u[0] + _tmp458*_u[1] + _tmp516*_u[2] + _Mr_3_3*_u[3] + _tmp532*_u[4] + _tmp534*_u[5] + _tmp1580*_u[6] + _tmp1581*_u[7]
    _Mu_4_0 = _Mr_4_0*_u[0] + _tmp460*_u[1] + _tmp515*_u[2] + _tmp532*_u[3] + _Mr_4_4*_u[4] + _Mr_4_5*_u[5] + _tmp1580*_u[6] + _tmp1581*_u[7]
    _Mu_5_0 = _Mr_5_0*_u[0] + _tmp459*_u[1] + _tmp517*_u[2] + _tmp534*_u[3] + _Mr_5_4*_u[4] + _Mr_5_5*_u[5] + _tmp1580*_u[6] + _tmp1581*_u[7]
    _Mu_6_0 = _Mr_6_0*_u[0] + _tmp452*_u[1] + _tmp523*_u[2] + _tmp1580*_u[3] + _tmp1580*_u[4] + _tmp1580*_u[5] + _Mr_6_6*_u[6]
    _Mu_7_0 = _tmp1577*_u[0] + _Mr_7_1*_u[1] + _tmp1579*_u[2] + _tmp1581*_u[3] + _tmp1581*_u[4] + _tmp1581*_u[5] + _Mr_7_7*_u[7]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    _out_5_0 = _Mu_5_0 + _Vr_5_0
    _out_6_0 = _Mu_6_0 + _Vr_6_0
    _out_7_0 = _Mu_7_0 + _Vr_7_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0, _out_6_0, _out_7_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("8d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 8). Operations after CSE: 1233.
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
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (8,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (8,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((8,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _potential_energy_constants(_p):
    """The terms of potential_energy that read the parameters alone."""
    m_wrist_3_link, g, = _p
    _k0 = 1 / 500000000 * g
    _k1 = 500.0 * m_wrist_3_link
    return (_k0, _k1,)


#: (p, _potential_energy_constants(p), p's bytes or None) of the latest parameter vector.
_POTENTIAL_ENERGY_CONSTANTS = [(None, (), None)]


def _potential_energy_single(_q, _p):
    """potential_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, shoulder_lift, elbow, wrist_1, _, _, = _q
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, _k1, = _c[1]
    _tmp0 = math.sin(shoulder_lift)
    _tmp1 = math.cos(shoulder_lift)
    _tmp2 = math.sin(elbow)
    _tmp4 = math.cos(elbow)
    _tmp7 = math.cos(wrist_1)
    _tmp8 = math.sin(wrist_1)
    _tmp9 = 631.0*_tmp8 - 2615.0
    _out_0_0 = _k0 * (-250.0 * _tmp0 * (3050111.0 * _tmp4 + 8706130.0) - 762527750.0 * _tmp1 * _tmp2 + _k1 * (50.0 * _tmp0 * (1893.0 * _tmp2 * _tmp7 + 3.0 * _tmp4 * _tmp9 - 8500.0) + 150.0 * _tmp1 * (_tmp2 * _tmp9 - 631.0 * _tmp4 * _tmp7) + 314159.0) + 4689878077.0)
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, shoulder_lift, elbow, wrist_1, _, _, = _q
    m_wrist_3_link, g, = _p
    _tmp0 = np.sin(shoulder_lift)
    _tmp1 = np.cos(shoulder_lift)
    _tmp2 = np.sin(elbow)
    _tmp4 = np.cos(elbow)
    _tmp7 = np.cos(wrist_1)
    _tmp8 = np.sin(wrist_1)
    _tmp9 = 631*_tmp8 - 2615
    _out_0_0 = (1/500000000)*g*(-250*_tmp0*(3050111*_tmp4 + 8706130) - 762527750*_tmp1*_tmp2 + 500*m_wrist_3_link*(50*_tmp0*(1893*_tmp2*_tmp7 + 3*_tmp4*_tmp9 - 8500) + 150*_tmp1*(_tmp2*_tmp9 - 631*_tmp4*_tmp7) + 314159) + 4689878077)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 37.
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
    m_wrist_3_link, g, = _p
    _tmp22 = (1/2000000)*g
    _k0 = 100.0 * m_wrist_3_link
    _k1 = 300.0 * m_wrist_3_link
    _k2 = 1893 / 20000 * g * m_wrist_3_link
    return (_tmp22, _k0, _k1, _k2,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, shoulder_lift, elbow, wrist_1, _, _, = _q
    _c = _GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _GRAVITY_CONSTANTS[0] = (_p[:], _gravity_constants(_p), None)
    _tmp22, _k0, _k1, _k2, = _c[1]
    _tmp0 = math.cos(shoulder_lift)
    _tmp2 = math.sin(elbow)
    _tmp3 = math.sin(shoulder_lift)
    _tmp4 = math.cos(elbow)
    _tmp9 = math.sin(wrist_1)
    _tmp14 = math.cos(wrist_1)
    _tmp15 = 3050111.0*_tmp2*_tmp3
    _tmp16 = 3050111.0*_tmp4
    _tmp17 = _tmp14*_tmp4
    _tmp18 = 631.0*_tmp9 - 2615.0
    _tmp19 = _tmp3*(631.0*_tmp17 - _tmp18*_tmp2)
    _tmp20 = _tmp14*_tmp2
    _tmp21 = _tmp18*_tmp4
    _out_6_0 = _tmp22 * (_tmp15 - _tmp0 * (_tmp16 + 8706130.0) + _k0 * (_tmp0 * (1893.0 * _tmp20 + 3.0 * _tmp21 - 8500.0) + 3.0 * _tmp19))
    _out_7_0 = _tmp22 * (_tmp15 - _tmp0 * _tmp16 + _k1 * (_tmp0 * (631.0 * _tmp20 + _tmp21) + _tmp19))
    _out_8_0 = _k2 * (_tmp0 * (_tmp20 + _tmp4 * _tmp9) + _tmp3 * (_tmp17 - _tmp2 * _tmp9))
    return [0, 0, 0, 0, 0, 0, _out_6_0, _out_7_0, _out_8_0, 0, 0]


def _gravity_rows(_q, _p):
    """gravity over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, shoulder_lift, elbow, wrist_1, _, _, = _q
    m_wrist_3_link, g, = _p
    _tmp0 = np.cos(shoulder_lift)
    _tmp2 = np.sin(elbow)
    _tmp3 = np.sin(shoulder_lift)
    _tmp4 = np.cos(elbow)
    _tmp9 = np.sin(wrist_1)
    _tmp14 = np.cos(wrist_1)
    _tmp15 = 3050111*_tmp2*_tmp3
    _tmp16 = 3050111*_tmp4
    _tmp17 = _tmp14*_tmp4
    _tmp18 = 631*_tmp9 - 2615
    _tmp19 = _tmp3*(631*_tmp17 - _tmp18*_tmp2)
    _tmp20 = _tmp14*_tmp2
    _tmp21 = _tmp18*_tmp4
    _tmp22 = (1/2000000)*g
    _out_6_0 = _tmp22 * (_tmp15 - _tmp0 * (_tmp16 + 8706130) + 100 * m_wrist_3_link * (_tmp0 * (1893 * _tmp20 + 3 * _tmp21 - 8500) + 3 * _tmp19))
    _out_7_0 = _tmp22 * (_tmp15 - _tmp0 * _tmp16 + 300 * m_wrist_3_link * (_tmp0 * (631 * _tmp20 + _tmp21) + _tmp19))
    _out_8_0 = (1893/20000)*g*m_wrist_3_link*(_tmp0*(_tmp20 + _tmp4*_tmp9) + _tmp3*(_tmp17 - _tmp2*_tmp9))
    return [0, 0, 0, 0, 0, 0, _out_6_0, _out_7_0, _out_8_0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_GRAVITY_PACK = struct.Struct("11d").pack_into


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 11). Operations after CSE: 54.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_gravity_rows, (_q, _p,), (11,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_gravity_rows, (_q[None, :], _p[None, :], ), (11,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _GRAVITY_CONSTANTS[0]
        _GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((11,))
    _GRAVITY_PACK(_out, 0, *_res)
    return _out


def _reduced_gravity_constants(_p):
    """The terms of reduced_gravity that read the parameters alone."""
    m_wrist_3_link, g, = _p
    _tmp22 = (1/2000000)*g
    _k0 = 100.0 * m_wrist_3_link
    _k1 = 300.0 * m_wrist_3_link
    _k2 = 1893 / 20000 * g * m_wrist_3_link
    return (_tmp22, _k0, _k1, _k2,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, shoulder_lift, elbow, wrist_1, _, _, = _q
    _c = _REDUCED_GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_GRAVITY_CONSTANTS[0] = (_p[:], _reduced_gravity_constants(_p), None)
    _tmp22, _k0, _k1, _k2, = _c[1]
    _tmp0 = math.cos(shoulder_lift)
    _tmp2 = math.sin(elbow)
    _tmp3 = math.sin(shoulder_lift)
    _tmp4 = math.cos(elbow)
    _tmp9 = math.sin(wrist_1)
    _tmp14 = math.cos(wrist_1)
    _tmp15 = 3050111.0*_tmp2*_tmp3
    _tmp16 = 3050111.0*_tmp4
    _tmp17 = _tmp14*_tmp4
    _tmp18 = 631.0*_tmp9 - 2615.0
    _tmp19 = _tmp3*(631.0*_tmp17 - _tmp18*_tmp2)
    _tmp20 = _tmp14*_tmp2
    _tmp21 = _tmp18*_tmp4
    _out_3_0 = _tmp22 * (_tmp15 - _tmp0 * (_tmp16 + 8706130.0) + _k0 * (_tmp0 * (1893.0 * _tmp20 + 3.0 * _tmp21 - 8500.0) + 3.0 * _tmp19))
    _out_4_0 = _tmp22 * (_tmp15 - _tmp0 * _tmp16 + _k1 * (_tmp0 * (631.0 * _tmp20 + _tmp21) + _tmp19))
    _out_5_0 = _k2 * (_tmp0 * (_tmp20 + _tmp4 * _tmp9) + _tmp3 * (_tmp17 - _tmp2 * _tmp9))
    return [0, 0, 0, _out_3_0, _out_4_0, _out_5_0, 0, 0]


def _reduced_gravity_rows(_q, _p):
    """reduced_gravity over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, shoulder_lift, elbow, wrist_1, _, _, = _q
    m_wrist_3_link, g, = _p
    _tmp0 = np.cos(shoulder_lift)
    _tmp2 = np.sin(elbow)
    _tmp3 = np.sin(shoulder_lift)
    _tmp4 = np.cos(elbow)
    _tmp9 = np.sin(wrist_1)
    _tmp14 = np.cos(wrist_1)
    _tmp15 = 3050111*_tmp2*_tmp3
    _tmp16 = 3050111*_tmp4
    _tmp17 = _tmp14*_tmp4
    _tmp18 = 631*_tmp9 - 2615
    _tmp19 = _tmp3*(631*_tmp17 - _tmp18*_tmp2)
    _tmp20 = _tmp14*_tmp2
    _tmp21 = _tmp18*_tmp4
    _tmp22 = (1/2000000)*g
    _out_3_0 = _tmp22 * (_tmp15 - _tmp0 * (_tmp16 + 8706130) + 100 * m_wrist_3_link * (_tmp0 * (1893 * _tmp20 + 3 * _tmp21 - 8500) + 3 * _tmp19))
    _out_4_0 = _tmp22 * (_tmp15 - _tmp0 * _tmp16 + 300 * m_wrist_3_link * (_tmp0 * (631 * _tmp20 + _tmp21) + _tmp19))
    _out_5_0 = (1893/20000)*g*m_wrist_3_link*(_tmp0*(_tmp20 + _tmp4*_tmp9) + _tmp3*(_tmp17 - _tmp2*_tmp9))
    return [0, 0, 0, _out_3_0, _out_4_0, _out_5_0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_GRAVITY_PACK = struct.Struct("8d").pack_into


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 8). Operations after CSE: 54.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_gravity_rows, (_q, _p,), (8,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_gravity_rows, (_q[None, :], _p[None, :], ), (8,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_GRAVITY_CONSTANTS[0]
        _REDUCED_GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((8,))
    _REDUCED_GRAVITY_PACK(_out, 0, *_res)
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state: arguments lists of floats, a list of floats returned."""
    x, y, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _tmp0 = math.cos(yaw)
    _tmp1 = math.sin(shoulder_pan)
    _tmp3 = math.sin(yaw)
    _tmp4 = math.cos(shoulder_pan)
    _tmp47 = _tmp0*_tmp4
    _tmp7 = _tmp47 - _tmp1 * _tmp3
    _tmp8 = math.cos(shoulder_lift)
    _tmp48 = _tmp3*_tmp4
    _tmp10 = _tmp0*_tmp1 + _tmp48
    _tmp12 = math.sin(elbow)
    _tmp13 = math.sin(shoulder_lift)
    _tmp16 = math.cos(elbow)
    _tmp49 = _tmp12*_tmp13
    _tmp37 = _tmp49 - _tmp16 * _tmp8
    _tmp20 = math.sin(wrist_1)
    _tmp50 = _tmp12*_tmp8
    _tmp39 = _tmp13*_tmp16 + _tmp50
    _tmp25 = math.cos(wrist_1)
    _tmp43 = 3/20 - 2183/20000*_tmp1
    _tmp45 = 1569.0*_tmp16 + 1700.0
    _tmp46 = (1/4000)*_tmp45*_tmp8 - 1569/4000*_tmp49
    _tmp51 = (823/10000)*math.cos(wrist_2)
    _tmp52 = _tmp20*_tmp37
    _tmp53 = math.sin(wrist_2)
    _tmp54 = -1893/20000*_tmp25*_tmp39 + _tmp46 + (1893/20000)*_tmp52 - 823/10000*_tmp53*(_tmp20*_tmp39 + _tmp25*_tmp37)
    _out_0_0 = _tmp0*_tmp43 - _tmp10*_tmp51 - 2183/20000*_tmp48 + _tmp54*_tmp7 + x
    _out_1_0 = _tmp10*_tmp54 + _tmp3*_tmp43 + (2183/20000)*_tmp47 + _tmp51*_tmp7 + y
    _out_2_0 = -1/4000*_tmp13*_tmp45 + (1893/20000)*_tmp20*_tmp39 + (1893/20000)*_tmp25*_tmp37 - 1569/4000*_tmp50 - 823/10000*_tmp53*(_tmp25*_tmp39 - _tmp52) + 314159/1000000
    return [_out_0_0, _out_1_0, _out_2_0]


def _observables_rows(_q, _eta, _p):
    """observables over states: each argument a list of one array (or scalar) per entry."""
    x, y, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _tmp0 = np.cos(yaw)
    _tmp1 = np.sin(shoulder_pan)
    _tmp3 = np.sin(yaw)
    _tmp4 = np.cos(shoulder_pan)
    _tmp47 = _tmp0*_tmp4
    _tmp7 = _tmp47 - _tmp1 * _tmp3
    _tmp8 = np.cos(shoulder_lift)
    _tmp48 = _tmp3*_tmp4
    _tmp10 = _tmp0*_tmp1 + _tmp48
    _tmp12 = np.sin(elbow)
    _tmp13 = np.sin(shoulder_lift)
    _tmp16 = np.cos(elbow)
    _tmp49 = _tmp12*_tmp13
    _tmp37 = _tmp49 - _tmp16 * _tmp8
    _tmp20 = np.sin(wrist_1)
    _tmp50 = _tmp12*_tmp8
    _tmp39 = _tmp13*_tmp16 + _tmp50
    _tmp25 = np.cos(wrist_1)
    _tmp43 = 3/20 - 2183/20000*_tmp1
    _tmp45 = 1569*_tmp16 + 1700
    _tmp46 = (1/4000)*_tmp45*_tmp8 - 1569/4000*_tmp49
    _tmp51 = (823/10000)*np.cos(wrist_2)
    _tmp52 = _tmp20*_tmp37
    _tmp53 = np.sin(wrist_2)
    _tmp54 = -1893/20000*_tmp25*_tmp39 + _tmp46 + (1893/20000)*_tmp52 - 823/10000*_tmp53*(_tmp20*_tmp39 + _tmp25*_tmp37)
    _out_0_0 = _tmp0*_tmp43 - _tmp10*_tmp51 - 2183/20000*_tmp48 + _tmp54*_tmp7 + x
    _out_1_0 = _tmp10*_tmp54 + _tmp3*_tmp43 + (2183/20000)*_tmp47 + _tmp51*_tmp7 + y
    _out_2_0 = -1/4000*_tmp13*_tmp45 + (1893/20000)*_tmp20*_tmp39 + (1893/20000)*_tmp25*_tmp37 - 1569/4000*_tmp50 - 823/10000*_tmp53*(_tmp25*_tmp39 - _tmp52) + 314159/1000000
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_OBSERVABLES_PACK = struct.Struct("3d").pack_into


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 3). Operations after CSE: 91.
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
            return _batched(_observables_rows, (_q, _eta, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _observables_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_observables_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
    _out = _empty((3,))
    _OBSERVABLES_PACK(_out, 0, *_res)
    return _out


def _posture_links_constants(_p):
    """The terms of posture_links that read the parameters alone."""
    _out_2_0 = 1/10
    _out_5_0 = 1/10
    _out_8_0 = 1/10
    _out_11_0 = 1/10
    _out_14_0 = 1/10
    _out_17_0 = 9/40
    _out_20_0 = 9/40
    _out_23_0 = 9/40
    _out_26_0 = 9/40
    _out_29_0 = 314159/1000000
    _out_32_0 = 9/40
    _out_35_0 = 9/40
    _out_38_0 = 314159/1000000
    _out_41_0 = 314159/1000000
    _out_44_0 = 314159/1000000
    return (_out_2_0, _out_5_0, _out_8_0, _out_11_0, _out_14_0, _out_17_0, _out_20_0, _out_23_0, _out_26_0, _out_29_0, _out_32_0, _out_35_0, _out_38_0, _out_41_0, _out_44_0,)


#: (p, _posture_links_constants(p), p's bytes or None) of the latest parameter vector.
_POSTURE_LINKS_CONSTANTS = [(None, (), None)]


def _posture_links_single(_q, _p):
    """posture_links for one state: arguments lists of floats, a list of floats returned."""
    x, y, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _c = _POSTURE_LINKS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POSTURE_LINKS_CONSTANTS[0] = (_p[:], _posture_links_constants(_p), None)
    _out_2_0, _out_5_0, _out_8_0, _out_11_0, _out_14_0, _out_17_0, _out_20_0, _out_23_0, _out_26_0, _out_29_0, _out_32_0, _out_35_0, _out_38_0, _out_41_0, _out_44_0, = _c[1]
    _tmp0 = math.sin(yaw)
    _tmp2 = math.cos(yaw)
    _tmp4 = (3/20)*_tmp2 + x
    _tmp5 = (3/20)*_tmp0 + y
    _tmp6 = math.cos(shoulder_pan)
    _tmp8 = math.sin(shoulder_pan)
    _tmp77 = _tmp0*_tmp6
    _tmp78 = _tmp2*_tmp8
    _tmp10 = _tmp4 - 2717/20000*_tmp77 - 2717/20000*_tmp78
    _tmp79 = _tmp0*_tmp8
    _tmp97 = _tmp2*_tmp6
    _tmp13 = _tmp5 - 2717/20000*_tmp79 + (2717/20000)*_tmp97
    _tmp14 = _tmp97 - _tmp79
    _tmp15 = math.cos(shoulder_lift)
    _tmp81 = (17/40)*_tmp15
    _tmp17 = _tmp14*_tmp81 + _tmp4
    _tmp18 = _tmp17 - 323/20000*_tmp77 - 323/20000*_tmp78
    _tmp19 = _tmp77 + _tmp78
    _tmp20 = _tmp19*_tmp81 + _tmp5
    _tmp21 = _tmp20 - 323/20000*_tmp79 + (323/20000)*_tmp97
    _tmp22 = math.sin(shoulder_lift)
    _tmp24 = (17/40)*_tmp22 - 314159/1000000
    _tmp26 = math.sin(elbow)
    _tmp29 = math.cos(elbow)
    _tmp70 = _tmp15*_tmp29 - _tmp22*_tmp26
    _tmp98 = (1569/4000)*_tmp70
    _tmp100 = _tmp14*_tmp98
    _tmp33 = _tmp100 + _tmp18
    _tmp84 = _tmp19*_tmp98
    _tmp37 = _tmp21 + _tmp84
    _tmp85 = _tmp15*_tmp26
    _tmp86 = (1569/4000)*_tmp85
    _tmp87 = _tmp22*_tmp29
    _tmp42 = _tmp24 + _tmp86 + (1569/4000)*_tmp87
    _tmp44 = _tmp100 + _tmp17 - 2183/20000*_tmp77 - 2183/20000*_tmp78
    _tmp45 = _tmp20 - 2183/20000*_tmp79 + _tmp84 + (2183/20000)*_tmp97
    _tmp47 = math.sin(wrist_1)
    _tmp76 = _tmp85 + _tmp87
    _tmp50 = math.cos(wrist_1)
    _tmp88 = _tmp47*_tmp70 + _tmp50*_tmp76
    _tmp89 = (1893/20000)*_tmp88
    _tmp52 = _tmp44 - _tmp14 * _tmp89
    _tmp55 = _tmp45 - _tmp19 * _tmp89
    _tmp90 = _tmp50*_tmp70
    _tmp99 = _tmp47*_tmp76
    _tmp91 = (1893/20000)*_tmp90 - 1893/20000*_tmp99
    _tmp58 = -1/4000*_tmp22*(1569.0*_tmp29 + 1700.0) - _tmp86 - _tmp91 + 314159/1000000
    _tmp92 = (823/10000)*math.cos(wrist_2)
    _tmp93 = (823/10000)*math.sin(wrist_2)
    _tmp94 = _tmp93 * (_tmp99 - _tmp90)
    _tmp61 = -_tmp14*_tmp94 - _tmp19*_tmp92 + _tmp52
    _tmp62 = _tmp14*_tmp92 - _tmp19*_tmp94 + _tmp55
    _tmp63 = -_tmp42 - _tmp88*_tmp93 - _tmp91
    _tmp95 = (23/100)*_tmp0
    _tmp96 = (23/100)*_tmp2
    _out_3_0 = x - _tmp95
    _out_4_0 = _tmp96 + y
    _out_9_0 = _tmp95 + x
    _out_10_0 = y - _tmp96
    _out_47_0 = -_tmp24
    _out_50_0 = -_tmp24
    _out_53_0 = -_tmp42
    _out_56_0 = -_tmp42
    _out_59_0 = -_tmp42
    _out_62_0 = -_tmp42
    return [x, y, _out_2_0, _out_3_0, _out_4_0, _out_5_0, x, y, _out_8_0, _out_9_0, _out_10_0, _out_11_0, x, y, _out_14_0, _tmp4, _tmp5, _out_17_0, _tmp4, _tmp5, _out_20_0, _tmp4, _tmp5, _out_23_0, _tmp4, _tmp5, _out_26_0, _tmp4, _tmp5, _out_29_0, _tmp4, _tmp5, _out_32_0, _tmp4, _tmp5, _out_35_0, _tmp4, _tmp5, _out_38_0, _tmp10, _tmp13, _out_41_0, _tmp10, _tmp13, _out_44_0, _tmp18, _tmp21, _out_47_0, _tmp18, _tmp21, _out_50_0, _tmp33, _tmp37, _out_53_0, _tmp33, _tmp37, _out_56_0, _tmp44, _tmp45, _out_59_0, _tmp44, _tmp45, _out_62_0, _tmp52, _tmp55, _tmp58, _tmp52, _tmp55, _tmp58, _tmp61, _tmp62, _tmp63, _tmp52, _tmp55, _tmp58, _tmp61, _tmp62, _tmp63]


def _posture_links_rows(_q, _p):
    """posture_links over states: each argument a list of one array (or scalar) per entry."""
    x, y, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _tmp0 = np.sin(yaw)
    _tmp2 = np.cos(yaw)
    _tmp4 = (3/20)*_tmp2 + x
    _tmp5 = (3/20)*_tmp0 + y
    _tmp6 = np.cos(shoulder_pan)
    _tmp8 = np.sin(shoulder_pan)
    _tmp77 = _tmp0*_tmp6
    _tmp78 = _tmp2*_tmp8
    _tmp10 = _tmp4 - 2717/20000*_tmp77 - 2717/20000*_tmp78
    _tmp79 = _tmp0*_tmp8
    _tmp97 = _tmp2*_tmp6
    _tmp13 = _tmp5 - 2717/20000*_tmp79 + (2717/20000)*_tmp97
    _tmp14 = _tmp97 - _tmp79
    _tmp15 = np.cos(shoulder_lift)
    _tmp81 = (17/40)*_tmp15
    _tmp17 = _tmp14*_tmp81 + _tmp4
    _tmp18 = _tmp17 - 323/20000*_tmp77 - 323/20000*_tmp78
    _tmp19 = _tmp77 + _tmp78
    _tmp20 = _tmp19*_tmp81 + _tmp5
    _tmp21 = _tmp20 - 323/20000*_tmp79 + (323/20000)*_tmp97
    _tmp22 = np.sin(shoulder_lift)
    _tmp24 = (17/40)*_tmp22 - 314159/1000000
    _tmp26 = np.sin(elbow)
    _tmp29 = np.cos(elbow)
    _tmp70 = _tmp15*_tmp29 - _tmp22*_tmp26
    _tmp98 = (1569/4000)*_tmp70
    _tmp100 = _tmp14*_tmp98
    _tmp33 = _tmp100 + _tmp18
    _tmp84 = _tmp19*_tmp98
    _tmp37 = _tmp21 + _tmp84
    _tmp85 = _tmp15*_tmp26
    _tmp86 = (1569/4000)*_tmp85
    _tmp87 = _tmp22*_tmp29
    _tmp42 = _tmp24 + _tmp86 + (1569/4000)*_tmp87
    _tmp44 = _tmp100 + _tmp17 - 2183/20000*_tmp77 - 2183/20000*_tmp78
    _tmp45 = _tmp20 - 2183/20000*_tmp79 + _tmp84 + (2183/20000)*_tmp97
    _tmp47 = np.sin(wrist_1)
    _tmp76 = _tmp85 + _tmp87
    _tmp50 = np.cos(wrist_1)
    _tmp88 = _tmp47*_tmp70 + _tmp50*_tmp76
    _tmp89 = (1893/20000)*_tmp88
    _tmp52 = _tmp44 - _tmp14 * _tmp89
    _tmp55 = _tmp45 - _tmp19 * _tmp89
    _tmp90 = _tmp50*_tmp70
    _tmp99 = _tmp47*_tmp76
    _tmp91 = (1893/20000)*_tmp90 - 1893/20000*_tmp99
    _tmp58 = -1/4000*_tmp22*(1569*_tmp29 + 1700) - _tmp86 - _tmp91 + 314159/1000000
    _tmp92 = (823/10000)*np.cos(wrist_2)
    _tmp93 = (823/10000)*np.sin(wrist_2)
    _tmp94 = _tmp93 * (_tmp99 - _tmp90)
    _tmp61 = -_tmp14*_tmp94 - _tmp19*_tmp92 + _tmp52
    _tmp62 = _tmp14*_tmp92 - _tmp19*_tmp94 + _tmp55
    _tmp63 = -_tmp42 - _tmp88*_tmp93 - _tmp91
    _tmp95 = (23/100)*_tmp0
    _tmp96 = (23/100)*_tmp2
    _out_2_0 = 1/10
    _out_3_0 = x - _tmp95
    _out_4_0 = _tmp96 + y
    _out_5_0 = 1/10
    _out_8_0 = 1/10
    _out_9_0 = _tmp95 + x
    _out_10_0 = y - _tmp96
    _out_11_0 = 1/10
    _out_14_0 = 1/10
    _out_17_0 = 9/40
    _out_20_0 = 9/40
    _out_23_0 = 9/40
    _out_26_0 = 9/40
    _out_29_0 = 314159/1000000
    _out_32_0 = 9/40
    _out_35_0 = 9/40
    _out_38_0 = 314159/1000000
    _out_41_0 = 314159/1000000
    _out_44_0 = 314159/1000000
    _out_47_0 = -_tmp24
    _out_50_0 = -_tmp24
    _out_53_0 = -_tmp42
    _out_56_0 = -_tmp42
    _out_59_0 = -_tmp42
    _out_62_0 = -_tmp42
    return [x, y, _out_2_0, _out_3_0, _out_4_0, _out_5_0, x, y, _out_8_0, _out_9_0, _out_10_0, _out_11_0, x, y, _out_14_0, _tmp4, _tmp5, _out_17_0, _tmp4, _tmp5, _out_20_0, _tmp4, _tmp5, _out_23_0, _tmp4, _tmp5, _out_26_0, _tmp4, _tmp5, _out_29_0, _tmp4, _tmp5, _out_32_0, _tmp4, _tmp5, _out_35_0, _tmp4, _tmp5, _out_38_0, _tmp10, _tmp13, _out_41_0, _tmp10, _tmp13, _out_44_0, _tmp18, _tmp21, _out_47_0, _tmp18, _tmp21, _out_50_0, _tmp33, _tmp37, _out_53_0, _tmp33, _tmp37, _out_56_0, _tmp44, _tmp45, _out_59_0, _tmp44, _tmp45, _out_62_0, _tmp52, _tmp55, _tmp58, _tmp52, _tmp55, _tmp58, _tmp61, _tmp62, _tmp63, _tmp52, _tmp55, _tmp58, _tmp61, _tmp62, _tmp63]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_POSTURE_LINKS_PACK = struct.Struct("78d").pack_into


def posture_links(q, p):
    r"""Posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks).

    Returns shape (..., 78). Operations after CSE: 161.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_posture_links_rows, (_q, _p,), (78,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _POSTURE_LINKS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _posture_links_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_posture_links_rows, (_q[None, :], _p[None, :], ), (78,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _POSTURE_LINKS_CONSTANTS[0]
        _POSTURE_LINKS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((78,))
    _POSTURE_LINKS_PACK(_out, 0, *_res)
    return _out


def _posture_base_constants(_p):
    """The terms of posture_base that read the parameters alone."""
    _tmp21 = math.sqrt(3.0)
    _tmp30 = (1/20)*_tmp21
    _tmp31 = _tmp30 + 1/10
    _tmp37 = 1/10 - _tmp30
    _out_2_0 = 1/10
    _out_5_0 = 1/10
    _out_8_0 = 1/10
    _out_11_0 = 1/10
    _out_14_0 = 1/10
    _out_17_0 = 1/10
    _out_20_0 = 3/20
    _out_26_0 = 1/5
    _out_32_0 = 3/20
    _out_35_0 = 1/10
    _out_38_0 = 1/20
    _out_50_0 = 1/20
    _out_53_0 = 1/10
    _out_56_0 = 1/10
    _out_59_0 = 3/20
    _out_65_0 = 1/5
    _out_71_0 = 3/20
    _out_74_0 = 1/10
    _out_77_0 = 1/20
    _out_89_0 = 1/20
    _out_92_0 = 1/10
    return (_tmp21, _tmp30, _tmp31, _tmp37, _out_2_0, _out_5_0, _out_8_0, _out_11_0, _out_14_0, _out_17_0, _out_20_0, _out_26_0, _out_32_0, _out_35_0, _out_38_0, _out_50_0, _out_53_0, _out_56_0, _out_59_0, _out_65_0, _out_71_0, _out_74_0, _out_77_0, _out_89_0, _out_92_0,)


#: (p, _posture_base_constants(p), p's bytes or None) of the latest parameter vector.
_POSTURE_BASE_CONSTANTS = [(None, (), None)]


def _posture_base_single(_q, _p):
    """posture_base for one state: arguments lists of floats, a list of floats returned."""
    x, y, yaw, _, _, _, _, _, _, _, _, = _q
    _c = _POSTURE_BASE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POSTURE_BASE_CONSTANTS[0] = (_p[:], _posture_base_constants(_p), None)
    _tmp21, _tmp30, _tmp31, _tmp37, _out_2_0, _out_5_0, _out_8_0, _out_11_0, _out_14_0, _out_17_0, _out_20_0, _out_26_0, _out_32_0, _out_35_0, _out_38_0, _out_50_0, _out_53_0, _out_56_0, _out_59_0, _out_65_0, _out_71_0, _out_74_0, _out_77_0, _out_89_0, _out_92_0, = _c[1]
    _tmp0 = math.cos(yaw)
    _tmp1 = (7/20)*_tmp0
    _tmp2 = math.sin(yaw)
    _tmp3 = (7/25)*_tmp2
    _tmp4 = _tmp3 + x
    _tmp5 = _tmp4 - _tmp1
    _tmp7 = (7/20)*_tmp2
    _tmp8 = (7/25)*_tmp0
    _tmp9 = -_tmp7 - _tmp8 + y
    _tmp10 = (1/5)*_tmp0
    _tmp11 = (1/5)*_tmp2 + y
    _tmp13 = (1/10)*_tmp0
    _tmp14 = (23/100)*_tmp2
    _tmp15 = _tmp14 - x
    _tmp16 = -_tmp13 - _tmp15
    _tmp17 = (1/10)*_tmp2
    _tmp18 = (23/100)*_tmp0
    _tmp19 = _tmp18 + y
    _tmp20 = _tmp19 - _tmp17
    _tmp22 = (1/20)*_tmp0
    _tmp23 = _tmp21*_tmp22
    _tmp24 = -_tmp15 - _tmp23
    _tmp25 = (1/20)*_tmp2
    _tmp26 = _tmp21*_tmp25
    _tmp27 = _tmp19 - _tmp26
    _tmp28 = -_tmp15 - _tmp22
    _tmp29 = _tmp19 - _tmp25
    _tmp32 = x - _tmp14
    _tmp33 = _tmp22 + _tmp32
    _tmp34 = _tmp19 + _tmp25
    _tmp35 = _tmp23 + _tmp32
    _tmp36 = _tmp19 + _tmp26
    _tmp38 = _tmp14 + x
    _tmp39 = _tmp38 - _tmp13
    _tmp40 = _tmp18 - y
    _tmp41 = -_tmp17 - _tmp40
    _tmp42 = _tmp38 - _tmp23
    _tmp43 = -_tmp26 - _tmp40
    _tmp44 = _tmp38 - _tmp22
    _tmp45 = -_tmp25 - _tmp40
    _tmp46 = y - _tmp18
    _tmp47 = _tmp22 + _tmp38
    _tmp48 = _tmp25 + _tmp46
    _tmp49 = _tmp23 + _tmp38
    _tmp50 = _tmp26 + _tmp46
    _out_3_0 = _tmp10 + _tmp4
    _out_4_0 = _tmp11 - _tmp8
    _out_6_0 = _tmp10 - _tmp3 + x
    _out_7_0 = _tmp11 + _tmp8
    _out_9_0 = -_tmp1 - _tmp3 + x
    _out_10_0 = _tmp8 - _tmp7 + y
    _out_33_0 = _tmp13 + _tmp32
    _out_34_0 = _tmp17 + _tmp19
    _out_72_0 = _tmp13 + _tmp38
    _out_73_0 = _tmp17 + _tmp46
    return [_tmp5, _tmp9, _out_2_0, _out_3_0, _out_4_0, _out_5_0, _out_6_0, _out_7_0, _out_8_0, _out_9_0, _out_10_0, _out_11_0, _tmp5, _tmp9, _out_14_0, _tmp16, _tmp20, _out_17_0, _tmp24, _tmp27, _out_20_0, _tmp28, _tmp29, _tmp31, _tmp32, _tmp19, _out_26_0, _tmp33, _tmp34, _tmp31, _tmp35, _tmp36, _out_32_0, _out_33_0, _out_34_0, _out_35_0, _tmp35, _tmp36, _out_38_0, _tmp33, _tmp34, _tmp37, _tmp32, _tmp19, 0, _tmp28, _tmp29, _tmp37, _tmp24, _tmp27, _out_50_0, _tmp16, _tmp20, _out_53_0, _tmp39, _tmp41, _out_56_0, _tmp42, _tmp43, _out_59_0, _tmp44, _tmp45, _tmp31, _tmp38, _tmp46, _out_65_0, _tmp47, _tmp48, _tmp31, _tmp49, _tmp50, _out_71_0, _out_72_0, _out_73_0, _out_74_0, _tmp49, _tmp50, _out_77_0, _tmp47, _tmp48, _tmp37, _tmp38, _tmp46, 0, _tmp44, _tmp45, _tmp37, _tmp42, _tmp43, _out_89_0, _tmp39, _tmp41, _out_92_0]


def _posture_base_rows(_q, _p):
    """posture_base over states: each argument a list of one array (or scalar) per entry."""
    x, y, yaw, _, _, _, _, _, _, _, _, = _q
    _tmp0 = np.cos(yaw)
    _tmp1 = (7/20)*_tmp0
    _tmp2 = np.sin(yaw)
    _tmp3 = (7/25)*_tmp2
    _tmp4 = _tmp3 + x
    _tmp5 = _tmp4 - _tmp1
    _tmp7 = (7/20)*_tmp2
    _tmp8 = (7/25)*_tmp0
    _tmp9 = -_tmp7 - _tmp8 + y
    _tmp10 = (1/5)*_tmp0
    _tmp11 = (1/5)*_tmp2 + y
    _tmp13 = (1/10)*_tmp0
    _tmp14 = (23/100)*_tmp2
    _tmp15 = _tmp14 - x
    _tmp16 = -_tmp13 - _tmp15
    _tmp17 = (1/10)*_tmp2
    _tmp18 = (23/100)*_tmp0
    _tmp19 = _tmp18 + y
    _tmp20 = _tmp19 - _tmp17
    _tmp21 = np.sqrt(3)
    _tmp22 = (1/20)*_tmp0
    _tmp23 = _tmp21*_tmp22
    _tmp24 = -_tmp15 - _tmp23
    _tmp25 = (1/20)*_tmp2
    _tmp26 = _tmp21*_tmp25
    _tmp27 = _tmp19 - _tmp26
    _tmp28 = -_tmp15 - _tmp22
    _tmp29 = _tmp19 - _tmp25
    _tmp30 = (1/20)*_tmp21
    _tmp31 = _tmp30 + 1/10
    _tmp32 = x - _tmp14
    _tmp33 = _tmp22 + _tmp32
    _tmp34 = _tmp19 + _tmp25
    _tmp35 = _tmp23 + _tmp32
    _tmp36 = _tmp19 + _tmp26
    _tmp37 = 1/10 - _tmp30
    _tmp38 = _tmp14 + x
    _tmp39 = _tmp38 - _tmp13
    _tmp40 = _tmp18 - y
    _tmp41 = -_tmp17 - _tmp40
    _tmp42 = _tmp38 - _tmp23
    _tmp43 = -_tmp26 - _tmp40
    _tmp44 = _tmp38 - _tmp22
    _tmp45 = -_tmp25 - _tmp40
    _tmp46 = y - _tmp18
    _tmp47 = _tmp22 + _tmp38
    _tmp48 = _tmp25 + _tmp46
    _tmp49 = _tmp23 + _tmp38
    _tmp50 = _tmp26 + _tmp46
    _out_2_0 = 1/10
    _out_3_0 = _tmp10 + _tmp4
    _out_4_0 = _tmp11 - _tmp8
    _out_5_0 = 1/10
    _out_6_0 = _tmp10 - _tmp3 + x
    _out_7_0 = _tmp11 + _tmp8
    _out_8_0 = 1/10
    _out_9_0 = -_tmp1 - _tmp3 + x
    _out_10_0 = _tmp8 - _tmp7 + y
    _out_11_0 = 1/10
    _out_14_0 = 1/10
    _out_17_0 = 1/10
    _out_20_0 = 3/20
    _out_26_0 = 1/5
    _out_32_0 = 3/20
    _out_33_0 = _tmp13 + _tmp32
    _out_34_0 = _tmp17 + _tmp19
    _out_35_0 = 1/10
    _out_38_0 = 1/20
    _out_50_0 = 1/20
    _out_53_0 = 1/10
    _out_56_0 = 1/10
    _out_59_0 = 3/20
    _out_65_0 = 1/5
    _out_71_0 = 3/20
    _out_72_0 = _tmp13 + _tmp38
    _out_73_0 = _tmp17 + _tmp46
    _out_74_0 = 1/10
    _out_77_0 = 1/20
    _out_89_0 = 1/20
    _out_92_0 = 1/10
    return [_tmp5, _tmp9, _out_2_0, _out_3_0, _out_4_0, _out_5_0, _out_6_0, _out_7_0, _out_8_0, _out_9_0, _out_10_0, _out_11_0, _tmp5, _tmp9, _out_14_0, _tmp16, _tmp20, _out_17_0, _tmp24, _tmp27, _out_20_0, _tmp28, _tmp29, _tmp31, _tmp32, _tmp19, _out_26_0, _tmp33, _tmp34, _tmp31, _tmp35, _tmp36, _out_32_0, _out_33_0, _out_34_0, _out_35_0, _tmp35, _tmp36, _out_38_0, _tmp33, _tmp34, _tmp37, _tmp32, _tmp19, 0, _tmp28, _tmp29, _tmp37, _tmp24, _tmp27, _out_50_0, _tmp16, _tmp20, _out_53_0, _tmp39, _tmp41, _out_56_0, _tmp42, _tmp43, _out_59_0, _tmp44, _tmp45, _tmp31, _tmp38, _tmp46, _out_65_0, _tmp47, _tmp48, _tmp31, _tmp49, _tmp50, _out_71_0, _out_72_0, _out_73_0, _out_74_0, _tmp49, _tmp50, _out_77_0, _tmp47, _tmp48, _tmp37, _tmp38, _tmp46, 0, _tmp44, _tmp45, _tmp37, _tmp42, _tmp43, _out_89_0, _tmp39, _tmp41, _out_92_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_POSTURE_BASE_PACK = struct.Struct("93d").pack_into


def posture_base(q, p):
    r"""Posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks).

    Returns shape (..., 93). Operations after CSE: 100.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_posture_base_rows, (_q, _p,), (93,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _POSTURE_BASE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _posture_base_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_posture_base_rows, (_q[None, :], _p[None, :], ), (93,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _POSTURE_BASE_CONSTANTS[0]
        _POSTURE_BASE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((93,))
    _POSTURE_BASE_PACK(_out, 0, *_res)
    return _out


def _task_output_single(_q, _eta, _p):
    """task_output for one state: arguments lists of floats, a list of floats returned."""
    x, y, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, _, = _eta
    _tmp0 = math.cos(yaw)
    _tmp1 = (3/20)*_tmp0 + x
    _tmp2 = math.sin(yaw)
    _tmp3 = (3/20)*_tmp2 + y
    _tmp4 = math.cos(shoulder_pan)
    _tmp7 = math.sin(shoulder_pan)
    _tmp10 = math.cos(wrist_1)
    _tmp157 = _tmp0*_tmp4
    _tmp158 = _tmp2*_tmp7
    _tmp12 = _tmp157 - _tmp158
    _tmp13 = math.sin(elbow)
    _tmp14 = math.sin(shoulder_lift)
    _tmp17 = math.cos(elbow)
    _tmp18 = math.cos(shoulder_lift)
    _tmp159 = _tmp13*_tmp14
    _tmp52 = _tmp159 - _tmp17*_tmp18
    _tmp22 = math.sin(wrist_1)
    _tmp160 = _tmp13*_tmp18
    _tmp54 = _tmp14*_tmp17 + _tmp160
    _tmp26 = math.sin(wrist_2)
    _tmp161 = _tmp0*_tmp7
    _tmp162 = _tmp2*_tmp4
    _tmp29 = _tmp161 + _tmp162
    _tmp30 = math.cos(wrist_2)
    _tmp57 = (1/20)*left_wheel_dot + (1/20)*right_wheel_dot
    _tmp58 = left_wheel_dot - right_wheel_dot
    _tmp163 = (3/92)*_tmp58
    _tmp48 = _tmp0*_tmp57 + _tmp163*_tmp2
    _tmp61 = 1569.0*_tmp17 + 1700.0
    _tmp62 = _tmp18 * _tmp61 - 1569.0 * _tmp159
    _tmp68 = 5.0 * right_wheel_dot - 5.0 * left_wheel_dot + 23.0 * shoulder_pan_dot
    _tmp164 = 1646.0*_tmp26
    _tmp72 = _tmp164*(elbow_dot + shoulder_lift_dot + wrist_1_dot)
    _tmp165 = 1646.0*_tmp30
    _tmp74 = 1893.0 * elbow_dot - _tmp165 * wrist_2_dot + 1893.0 * shoulder_lift_dot + 1893.0 * wrist_1_dot
    _tmp115 = _tmp10*_tmp74 + _tmp22*_tmp72
    _tmp77 = _tmp10*_tmp72 + 7845.0*elbow_dot + 7845.0*shoulder_lift_dot
    _tmp116 = _tmp22*_tmp74 - _tmp77
    _tmp147 = _tmp115*_tmp13 + _tmp116*_tmp17 - 8500.0*shoulder_lift_dot
    _tmp153 = _tmp115*_tmp17 - _tmp116*_tmp13
    _tmp166 = 23.0 * _tmp153 * _tmp18 - 23.0 * _tmp14 * _tmp147 + _tmp165 * _tmp68 - 10915.0 * left_wheel_dot + 10915.0 * right_wheel_dot + 50209.0 * shoulder_pan_dot
    _tmp167 = 1893.0*_tmp10
    _tmp125 = _tmp68*(_tmp164*_tmp22 + _tmp167)
    _tmp129 = _tmp10*_tmp164 - 1893.0*_tmp22
    _tmp156 = _tmp129*_tmp68 - 39225.0*left_wheel_dot + 39225.0*right_wheel_dot + 180435.0*shoulder_pan_dot
    _tmp168 = 37858.0*_tmp26*wrist_2_dot
    _tmp169 = _tmp125*_tmp17 + _tmp13*_tmp156
    _tmp170 = _tmp156 * _tmp17 - _tmp125 * _tmp13 - 42500.0 * left_wheel_dot + 42500.0 * right_wheel_dot + 195500.0 * shoulder_pan_dot
    _tmp99 = _tmp14*_tmp169 + _tmp168 - _tmp170*_tmp18
    _tmp100 = _tmp7 * _tmp99 - _tmp166 * _tmp4
    _tmp171 = _tmp10*_tmp52
    _tmp172 = _tmp22*_tmp54
    _tmp137 = -_tmp164*(_tmp171 + _tmp172) - _tmp167*_tmp54 + 1893.0*_tmp22*_tmp52 + 5.0*_tmp62
    _tmp173 = (823/10000)*_tmp30
    _tmp174 = (1/460000)*_tmp0
    _tmp175 = (1/460000)*_tmp2
    _out_2_0 = _tmp1 + (1/20000)*_tmp12*_tmp137 - 2183/20000*_tmp161 - 2183/20000*_tmp162 - _tmp173*_tmp29
    _out_3_0 = _tmp12*_tmp173 + (1/20000)*_tmp137*_tmp29 + (2183/20000)*_tmp157 - 2183/20000*_tmp158 + _tmp3
    _out_4_0 = -1/4000*_tmp14*_tmp61 - 1569/4000*_tmp160 + (1893/20000)*_tmp171 + (1893/20000)*_tmp172 - 823/10000*_tmp26*(_tmp10*_tmp54 - _tmp22*_tmp52) + 314159/1000000
    _out_6_0 = _tmp2 * _tmp57 - _tmp0 * _tmp163
    _out_7_0 = _tmp100*_tmp174 + _tmp175*(_tmp166*_tmp7 + _tmp4*_tmp99) + _tmp48
    _out_8_0 = _tmp174 * (_tmp4 * (-_tmp14 * _tmp169 - _tmp168 + _tmp170 * _tmp18) - _tmp166 * _tmp7 - 15000.0 * left_wheel_dot + 15000.0 * right_wheel_dot) + _tmp175 * (_tmp100 + 23000.0 * left_wheel_dot + 23000.0 * right_wheel_dot)
    _out_9_0 = (1/20000)*_tmp14*_tmp153 + (1/20000)*_tmp147*_tmp18
    return [_tmp1, _tmp3, _out_2_0, _out_3_0, _out_4_0, _tmp48, _out_6_0, _out_7_0, _out_8_0, _out_9_0]


def _task_output_rows(_q, _eta, _p):
    """task_output over states: each argument a list of one array (or scalar) per entry."""
    x, y, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, _, = _eta
    _tmp0 = np.cos(yaw)
    _tmp1 = (3/20)*_tmp0 + x
    _tmp2 = np.sin(yaw)
    _tmp3 = (3/20)*_tmp2 + y
    _tmp4 = np.cos(shoulder_pan)
    _tmp7 = np.sin(shoulder_pan)
    _tmp10 = np.cos(wrist_1)
    _tmp157 = _tmp0*_tmp4
    _tmp158 = _tmp2*_tmp7
    _tmp12 = _tmp157 - _tmp158
    _tmp13 = np.sin(elbow)
    _tmp14 = np.sin(shoulder_lift)
    _tmp17 = np.cos(elbow)
    _tmp18 = np.cos(shoulder_lift)
    _tmp159 = _tmp13*_tmp14
    _tmp52 = _tmp159 - _tmp17*_tmp18
    _tmp22 = np.sin(wrist_1)
    _tmp160 = _tmp13*_tmp18
    _tmp54 = _tmp14*_tmp17 + _tmp160
    _tmp26 = np.sin(wrist_2)
    _tmp161 = _tmp0*_tmp7
    _tmp162 = _tmp2*_tmp4
    _tmp29 = _tmp161 + _tmp162
    _tmp30 = np.cos(wrist_2)
    _tmp57 = (1/20)*left_wheel_dot + (1/20)*right_wheel_dot
    _tmp58 = left_wheel_dot - right_wheel_dot
    _tmp163 = (3/92)*_tmp58
    _tmp48 = _tmp0*_tmp57 + _tmp163*_tmp2
    _tmp61 = 1569*_tmp17 + 1700
    _tmp62 = _tmp18 * _tmp61 - 1569 * _tmp159
    _tmp68 = 5 * right_wheel_dot - 5 * left_wheel_dot + 23 * shoulder_pan_dot
    _tmp164 = 1646*_tmp26
    _tmp72 = _tmp164*(elbow_dot + shoulder_lift_dot + wrist_1_dot)
    _tmp165 = 1646*_tmp30
    _tmp74 = 1893 * elbow_dot - _tmp165 * wrist_2_dot + 1893 * shoulder_lift_dot + 1893 * wrist_1_dot
    _tmp115 = _tmp10*_tmp74 + _tmp22*_tmp72
    _tmp77 = _tmp10*_tmp72 + 7845*elbow_dot + 7845*shoulder_lift_dot
    _tmp116 = _tmp22*_tmp74 - _tmp77
    _tmp147 = _tmp115*_tmp13 + _tmp116*_tmp17 - 8500*shoulder_lift_dot
    _tmp153 = _tmp115*_tmp17 - _tmp116*_tmp13
    _tmp166 = 23 * _tmp153 * _tmp18 - 23 * _tmp14 * _tmp147 + _tmp165 * _tmp68 - 10915 * left_wheel_dot + 10915 * right_wheel_dot + 50209 * shoulder_pan_dot
    _tmp167 = 1893*_tmp10
    _tmp125 = _tmp68*(_tmp164*_tmp22 + _tmp167)
    _tmp129 = _tmp10*_tmp164 - 1893*_tmp22
    _tmp156 = _tmp129*_tmp68 - 39225*left_wheel_dot + 39225*right_wheel_dot + 180435*shoulder_pan_dot
    _tmp168 = 37858*_tmp26*wrist_2_dot
    _tmp169 = _tmp125*_tmp17 + _tmp13*_tmp156
    _tmp170 = _tmp156 * _tmp17 - _tmp125 * _tmp13 - 42500 * left_wheel_dot + 42500 * right_wheel_dot + 195500 * shoulder_pan_dot
    _tmp99 = _tmp14*_tmp169 + _tmp168 - _tmp170*_tmp18
    _tmp100 = _tmp7 * _tmp99 - _tmp166 * _tmp4
    _tmp171 = _tmp10*_tmp52
    _tmp172 = _tmp22*_tmp54
    _tmp137 = -_tmp164*(_tmp171 + _tmp172) - _tmp167*_tmp54 + 1893*_tmp22*_tmp52 + 5*_tmp62
    _tmp173 = (823/10000)*_tmp30
    _tmp174 = (1/460000)*_tmp0
    _tmp175 = (1/460000)*_tmp2
    _out_2_0 = _tmp1 + (1/20000)*_tmp12*_tmp137 - 2183/20000*_tmp161 - 2183/20000*_tmp162 - _tmp173*_tmp29
    _out_3_0 = _tmp12*_tmp173 + (1/20000)*_tmp137*_tmp29 + (2183/20000)*_tmp157 - 2183/20000*_tmp158 + _tmp3
    _out_4_0 = -1/4000*_tmp14*_tmp61 - 1569/4000*_tmp160 + (1893/20000)*_tmp171 + (1893/20000)*_tmp172 - 823/10000*_tmp26*(_tmp10*_tmp54 - _tmp22*_tmp52) + 314159/1000000
    _out_6_0 = _tmp2 * _tmp57 - _tmp0 * _tmp163
    _out_7_0 = _tmp100*_tmp174 + _tmp175*(_tmp166*_tmp7 + _tmp4*_tmp99) + _tmp48
    _out_8_0 = _tmp174 * (_tmp4 * (-_tmp14 * _tmp169 - _tmp168 + _tmp170 * _tmp18) - _tmp166 * _tmp7 - 15000 * left_wheel_dot + 15000 * right_wheel_dot) + _tmp175 * (_tmp100 + 23000 * left_wheel_dot + 23000 * right_wheel_dot)
    _out_9_0 = (1/20000)*_tmp14*_tmp153 + (1/20000)*_tmp147*_tmp18
    return [_tmp1, _tmp3, _out_2_0, _out_3_0, _out_4_0, _tmp48, _out_6_0, _out_7_0, _out_8_0, _out_9_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OUTPUT_PACK = struct.Struct("10d").pack_into


def task_output(q, eta, p):
    r"""Task: the base point (link arm_mount), the tool point (link tool0) (declared by link names, derive/mechanics/task.py): outputs and derivatives below r.

    Returns shape (..., 10). Operations after CSE: 217.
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
            return _batched(_task_output_rows, (_q, _eta, _p,), (10,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (10,))[0]
    _out = _empty((10,))
    _TASK_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _tmp0 = math.sin(yaw)
    _tmp2 = math.cos(yaw)
    _tmp94 = (1/20)*_tmp0
    _tmp95 = (3/92)*_tmp2
    _tmp8 = _tmp94 - _tmp95
    _tmp9 = math.cos(shoulder_pan)
    _tmp11 = math.sin(shoulder_pan)
    _tmp13 = math.cos(wrist_2)
    _tmp16 = math.cos(shoulder_lift)
    _tmp19 = math.cos(elbow)
    _tmp22 = math.sin(elbow)
    _tmp23 = math.sin(shoulder_lift)
    _tmp26 = math.sin(wrist_1)
    _tmp31 = math.cos(wrist_1)
    _tmp38 = math.sin(wrist_2)
    _tmp96 = 1646.0*_tmp13 + 2183.0
    _tmp97 = _tmp11*_tmp96
    _tmp98 = 1646.0*_tmp38
    _tmp99 = _tmp26*_tmp98 + 1893.0*_tmp31
    _tmp100 = _tmp19*_tmp99
    _tmp101 = 1893.0*_tmp26
    _tmp102 = _tmp31*_tmp98
    _tmp103 = _tmp102 - _tmp101 + 7845.0
    _tmp143 = _tmp100 + _tmp103*_tmp22
    _tmp105 = _tmp22*_tmp99
    _tmp144 = _tmp103*_tmp19 - _tmp105
    _tmp154 = _tmp143*_tmp23
    _tmp155 = _tmp144 + 8500.0
    _tmp160 = _tmp154 - _tmp155*_tmp16
    _tmp108 = _tmp160*_tmp9 + _tmp97
    _tmp109 = (1/92000)*_tmp0
    _tmp110 = _tmp9*_tmp96
    _tmp111 = _tmp11*_tmp160 - _tmp110
    _tmp112 = (1/92000)*_tmp2
    _tmp46 = _tmp109*(_tmp108 - 3000.0) + _tmp111*_tmp112
    _tmp113 = _tmp0*_tmp11
    _tmp114 = _tmp101 - _tmp102
    _tmp145 = _tmp105 + _tmp114*_tmp19
    _tmp146 = (1/20000)*_tmp23
    _tmp147 = _tmp100 - _tmp114*_tmp22
    _tmp148 = (1/20000)*_tmp16
    _tmp116 = _tmp145*_tmp146 - _tmp147*_tmp148
    _tmp120 = _tmp2*_tmp9
    _tmp69 = _tmp113 * _tmp116 + 1 / 20000 * _tmp120 * (_tmp147 * _tmp16 - _tmp145 * _tmp23)
    _tmp149 = (1569/4000)*_tmp16
    _tmp150 = (1569/4000)*_tmp23
    _tmp121 = _tmp149*_tmp22 + _tmp150*_tmp19
    _tmp156 = _tmp113 - _tmp120
    _tmp70 = _tmp69 - _tmp121 * _tmp156
    _tmp74 = _tmp108 * _tmp112 + _tmp109 * (_tmp110 - _tmp11 * _tmp160)
    _tmp124 = _tmp0*_tmp9
    _tmp125 = _tmp143*_tmp148 + _tmp144*_tmp146
    _tmp126 = _tmp11*_tmp2
    _tmp152 = _tmp124 + _tmp126
    _tmp87 = _tmp125*_tmp152
    _tmp92 = _tmp145*_tmp148 + _tmp146*_tmp147
    _tmp93 = _tmp150 * _tmp22 - _tmp149 * _tmp19 + _tmp92
    _tmp127 = (3/92)*_tmp0
    _tmp128 = (1/20)*_tmp2
    _tmp129 = _tmp94 + _tmp95
    _tmp130 = (1/20000)*_tmp0
    _tmp131 = (1/20000)*_tmp2
    _tmp134 = (17/40)*_tmp23
    _tmp136 = (823/10000)*_tmp38
    _tmp137 = _tmp19*_tmp26 + _tmp22*_tmp31
    _tmp138 = _tmp137*_tmp23
    _tmp139 = _tmp19*_tmp31 - _tmp22*_tmp26
    _tmp153 = _tmp138 - _tmp139*_tmp16
    _tmp142 = (823/10000)*_tmp13
    _tmp159 = _tmp142*_tmp153
    _out_0_0 = _tmp127 + _tmp128
    _out_0_1 = 1 / 20 * _tmp2 - _tmp127
    _out_2_0 = _tmp128 - _tmp46
    _out_2_1 = _tmp128 + _tmp46
    _out_2_2 = _tmp108*_tmp130 + _tmp111*_tmp131
    _out_2_3 = _tmp134*_tmp156 - _tmp70
    _out_2_4 = -_tmp70
    _out_2_5 = -_tmp69
    _out_2_6 = _tmp136*_tmp152 + _tmp156*_tmp159
    _out_3_0 = _tmp74 + _tmp8
    _out_3_1 = _tmp129 - _tmp74
    _out_3_2 = _tmp111*_tmp130 + _tmp131*(-_tmp160*_tmp9 - _tmp97)
    _out_3_3 = -_tmp134*_tmp152 - _tmp87
    _out_3_4 = -_tmp87
    _out_3_5 = _tmp116*_tmp152
    _out_3_6 = _tmp136*_tmp156 - _tmp152*_tmp159
    _out_4_3 = -17/40*_tmp16 + _tmp93
    _out_4_6 = _tmp142*(-_tmp137*_tmp16 - _tmp139*_tmp23)
    return [_out_0_0, _out_0_1, 0, 0, 0, 0, 0, 0, _tmp8, _tmp129, 0, 0, 0, 0, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _out_2_4, _out_2_5, _out_2_6, 0, _out_3_0, _out_3_1, _out_3_2, _out_3_3, _out_3_4, _out_3_5, _out_3_6, 0, 0, 0, 0, _out_4_3, _tmp93, _tmp92, _out_4_6, 0]


def _task_decoupling_rows(_q, _eta, _p):
    """task_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    _tmp0 = np.sin(yaw)
    _tmp2 = np.cos(yaw)
    _tmp94 = (1/20)*_tmp0
    _tmp95 = (3/92)*_tmp2
    _tmp8 = _tmp94 - _tmp95
    _tmp9 = np.cos(shoulder_pan)
    _tmp11 = np.sin(shoulder_pan)
    _tmp13 = np.cos(wrist_2)
    _tmp16 = np.cos(shoulder_lift)
    _tmp19 = np.cos(elbow)
    _tmp22 = np.sin(elbow)
    _tmp23 = np.sin(shoulder_lift)
    _tmp26 = np.sin(wrist_1)
    _tmp31 = np.cos(wrist_1)
    _tmp38 = np.sin(wrist_2)
    _tmp96 = 1646*_tmp13 + 2183
    _tmp97 = _tmp11*_tmp96
    _tmp98 = 1646*_tmp38
    _tmp99 = _tmp26*_tmp98 + 1893*_tmp31
    _tmp100 = _tmp19*_tmp99
    _tmp101 = 1893*_tmp26
    _tmp102 = _tmp31*_tmp98
    _tmp103 = _tmp102 - _tmp101 + 7845
    _tmp143 = _tmp100 + _tmp103*_tmp22
    _tmp105 = _tmp22*_tmp99
    _tmp144 = _tmp103*_tmp19 - _tmp105
    _tmp154 = _tmp143*_tmp23
    _tmp155 = _tmp144 + 8500
    _tmp160 = _tmp154 - _tmp155*_tmp16
    _tmp108 = _tmp160*_tmp9 + _tmp97
    _tmp109 = (1/92000)*_tmp0
    _tmp110 = _tmp9*_tmp96
    _tmp111 = _tmp11*_tmp160 - _tmp110
    _tmp112 = (1/92000)*_tmp2
    _tmp46 = _tmp109*(_tmp108 - 3000) + _tmp111*_tmp112
    _tmp113 = _tmp0*_tmp11
    _tmp114 = _tmp101 - _tmp102
    _tmp145 = _tmp105 + _tmp114*_tmp19
    _tmp146 = (1/20000)*_tmp23
    _tmp147 = _tmp100 - _tmp114*_tmp22
    _tmp148 = (1/20000)*_tmp16
    _tmp116 = _tmp145*_tmp146 - _tmp147*_tmp148
    _tmp120 = _tmp2*_tmp9
    _tmp69 = _tmp113 * _tmp116 + 1 / 20000 * _tmp120 * (_tmp147 * _tmp16 - _tmp145 * _tmp23)
    _tmp149 = (1569/4000)*_tmp16
    _tmp150 = (1569/4000)*_tmp23
    _tmp121 = _tmp149*_tmp22 + _tmp150*_tmp19
    _tmp156 = _tmp113 - _tmp120
    _tmp70 = _tmp69 - _tmp121 * _tmp156
    _tmp74 = _tmp108 * _tmp112 + _tmp109 * (_tmp110 - _tmp11 * _tmp160)
    _tmp124 = _tmp0*_tmp9
    _tmp125 = _tmp143*_tmp148 + _tmp144*_tmp146
    _tmp126 = _tmp11*_tmp2
    _tmp152 = _tmp124 + _tmp126
    _tmp87 = _tmp125*_tmp152
    _tmp92 = _tmp145*_tmp148 + _tmp146*_tmp147
    _tmp93 = _tmp150 * _tmp22 - _tmp149 * _tmp19 + _tmp92
    _tmp127 = (3/92)*_tmp0
    _tmp128 = (1/20)*_tmp2
    _tmp129 = _tmp94 + _tmp95
    _tmp130 = (1/20000)*_tmp0
    _tmp131 = (1/20000)*_tmp2
    _tmp134 = (17/40)*_tmp23
    _tmp136 = (823/10000)*_tmp38
    _tmp137 = _tmp19*_tmp26 + _tmp22*_tmp31
    _tmp138 = _tmp137*_tmp23
    _tmp139 = _tmp19*_tmp31 - _tmp22*_tmp26
    _tmp153 = _tmp138 - _tmp139*_tmp16
    _tmp142 = (823/10000)*_tmp13
    _tmp159 = _tmp142*_tmp153
    _out_0_0 = _tmp127 + _tmp128
    _out_0_1 = 1 / 20 * _tmp2 - _tmp127
    _out_2_0 = _tmp128 - _tmp46
    _out_2_1 = _tmp128 + _tmp46
    _out_2_2 = _tmp108*_tmp130 + _tmp111*_tmp131
    _out_2_3 = _tmp134*_tmp156 - _tmp70
    _out_2_4 = -_tmp70
    _out_2_5 = -_tmp69
    _out_2_6 = _tmp136*_tmp152 + _tmp156*_tmp159
    _out_3_0 = _tmp74 + _tmp8
    _out_3_1 = _tmp129 - _tmp74
    _out_3_2 = _tmp111*_tmp130 + _tmp131*(-_tmp160*_tmp9 - _tmp97)
    _out_3_3 = -_tmp134*_tmp152 - _tmp87
    _out_3_4 = -_tmp87
    _out_3_5 = _tmp116*_tmp152
    _out_3_6 = _tmp136*_tmp156 - _tmp152*_tmp159
    _out_4_3 = -17/40*_tmp16 + _tmp93
    _out_4_6 = _tmp142*(-_tmp137*_tmp16 - _tmp139*_tmp23)
    return [_out_0_0, _out_0_1, 0, 0, 0, 0, 0, 0, _tmp8, _tmp129, 0, 0, 0, 0, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _out_2_4, _out_2_5, _out_2_6, 0, _out_3_0, _out_3_1, _out_3_2, _out_3_3, _out_3_4, _out_3_5, _out_3_6, 0, 0, 0, 0, _out_4_3, _tmp93, _tmp92, _out_4_6, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DECOUPLING_PACK = struct.Struct("40d").pack_into


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 5, 8). Operations after CSE: 157.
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
            return _batched(_task_decoupling_rows, (_q, _eta, _p,), (5, 8))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (5, 8))[0]
    _out = _empty((5, 8))
    _TASK_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, _, = _eta
    _tmp0 = math.cos(yaw)
    _tmp1 = math.sin(yaw)
    _tmp2 = (left_wheel_dot*left_wheel_dot)
    _tmp5 = (right_wheel_dot*right_wheel_dot)
    _tmp16 = math.sin(shoulder_pan)
    _tmp19 = math.cos(shoulder_pan)
    _tmp28 = (shoulder_pan_dot*shoulder_pan_dot)
    _tmp30 = math.cos(shoulder_lift)
    _tmp34 = math.cos(wrist_2)
    _tmp40 = math.sin(shoulder_lift)
    _tmp46 = math.sin(wrist_2)
    _tmp71 = (shoulder_lift_dot*shoulder_lift_dot)
    _tmp77 = (wrist_2_dot*wrist_2_dot)
    _tmp79 = math.sin(elbow)
    _tmp84 = math.cos(elbow)
    _tmp119 = (elbow_dot*elbow_dot)
    _tmp128 = math.cos(wrist_1)
    _tmp133 = math.sin(wrist_1)
    _tmp232 = (wrist_1_dot*wrist_1_dot)
    _tmp233 = _tmp2 - _tmp5
    _tmp234 = -15/2116*_tmp2 - 15/2116*_tmp5 + (15/1058)*left_wheel_dot*right_wheel_dot
    _tmp291 = 5.0*right_wheel_dot + 23.0*shoulder_pan_dot
    _tmp318 = _tmp291 - 5.0*left_wheel_dot
    _tmp293 = elbow_dot + shoulder_lift_dot
    _tmp294 = _tmp318*(_tmp293 + wrist_1_dot)
    _tmp319 = 1646.0*_tmp34
    _tmp247 = 1893.0 * elbow_dot - _tmp319 * wrist_2_dot + 1893.0 * shoulder_lift_dot + 1893.0 * wrist_1_dot
    _tmp320 = _tmp247*_tmp318
    _tmp321 = 1646.0*_tmp46
    _tmp322 = _tmp294*_tmp321
    _tmp323 = _tmp128*_tmp320 + _tmp133*_tmp322
    _tmp324 = _tmp128*_tmp322 - _tmp133*_tmp320 + 7845.0*_tmp293*_tmp318
    _tmp325 = _tmp291*left_wheel_dot
    _tmp326 = right_wheel_dot*shoulder_pan_dot
    _tmp261 = 25.0*_tmp2 + 529.0*_tmp28 - 10.0*_tmp325 + 230.0*_tmp326 + 25.0*_tmp5 + 529.0*_tmp77
    _tmp262 = 54575.0*_tmp2 + 1154807.0*_tmp28 - 21830.0*_tmp325 + 502090.0*_tmp326 + 54575.0*_tmp5
    _tmp303 = _tmp261*_tmp319 + _tmp262
    _tmp327 = 46.0*_tmp30
    _tmp328 = 8500.0*_tmp318*shoulder_lift_dot
    _tmp329 = 46.0*_tmp40
    _tmp344 = _tmp323*_tmp84 + _tmp324*_tmp79
    _tmp345 = _tmp324 * _tmp84 - _tmp323 * _tmp79 + _tmp328
    _tmp263 = _tmp303 + _tmp327*_tmp344 + _tmp329*_tmp345
    _tmp265 = shoulder_lift_dot + wrist_1_dot
    _tmp330 = _tmp265*elbow_dot
    _tmp331 = shoulder_lift_dot*wrist_1_dot
    _tmp268 = 529.0*_tmp119 + 529.0*_tmp232 + _tmp261 + 1058.0*_tmp330 + 1058.0*_tmp331 + 529.0*_tmp71
    _tmp270 = _tmp265 + elbow_dot
    _tmp332 = _tmp270*_tmp34*wrist_2_dot
    _tmp271 = 1001397.0*_tmp119 + 47325.0*_tmp2 + 1001397.0*_tmp232 + 1001397.0*_tmp28 - 18930.0*_tmp325 + 435390.0*_tmp326 + 2002794.0*_tmp330 + 2002794.0*_tmp331 - 1741468.0*_tmp332 + 47325.0*_tmp5 + 1001397.0*_tmp71
    _tmp333 = _tmp268*_tmp321
    _tmp307 = _tmp128*_tmp271 + _tmp133*_tmp333
    _tmp334 = elbow_dot*shoulder_lift_dot
    _tmp275 = 4150005.0*_tmp119 + 196125.0*_tmp2 + 4150005.0*_tmp28 - 78450.0*_tmp325 + 1804350.0*_tmp326 + 8300010.0*_tmp334 + 196125.0*_tmp5 + 4150005.0*_tmp71
    _tmp310 = _tmp128*_tmp333 - _tmp133*_tmp271 + _tmp275
    _tmp279 = 212500.0*_tmp2 + 4496500.0*_tmp28 - 85000.0*_tmp325 + 1955000.0*_tmp326 + 212500.0*_tmp5 + 4496500.0*_tmp71
    _tmp335 = 75716.0*_tmp318*_tmp46*wrist_2_dot
    _tmp336 = _tmp307*_tmp84 + _tmp310*_tmp79
    _tmp337 = _tmp279 - _tmp307*_tmp79 + _tmp310*_tmp84
    _tmp346 = _tmp335 - _tmp30 * _tmp337 + _tmp336 * _tmp40
    _tmp283 = _tmp16*_tmp263 + _tmp19*_tmp346 - 75000.0*_tmp2 - 75000.0*_tmp5 + 150000.0*left_wheel_dot*right_wheel_dot
    _tmp286 = _tmp119 + _tmp232 + 2.0*_tmp330 + 2.0*_tmp331 + _tmp71 + _tmp77
    _tmp288 = 1893.0*_tmp119 + 1893.0*_tmp232 + 3786.0*_tmp330 + 3786.0*_tmp331 - 3292.0*_tmp332 + 1893.0*_tmp71
    _tmp338 = _tmp286*_tmp321
    _tmp290 = 7845.0*_tmp119 + _tmp128*_tmp338 - _tmp133*_tmp288 + 15690.0*_tmp334 + 7845.0*_tmp71
    _tmp317 = _tmp128*_tmp288 + _tmp133*_tmp338
    _tmp339 = (1/92)*_tmp233
    _tmp340 = (1/10580000)*_tmp0
    _tmp341 = 115000.0*_tmp2
    _tmp342 = 115000.0*_tmp5
    _tmp343 = (1/10580000)*_tmp1
    _out_0_0 = _tmp0*_tmp234 + _tmp1*_tmp339
    _out_1_0 = _tmp1 * _tmp234 - _tmp0 * _tmp339
    _out_2_0 = _tmp283 * _tmp340 + _tmp343 * (_tmp19 * _tmp263 - _tmp16 * _tmp346 + _tmp341 - _tmp342)
    _out_3_0 = _tmp283*_tmp343 + _tmp340*(_tmp16*_tmp346 + _tmp19*(-_tmp303 - _tmp327*_tmp344 - _tmp329*_tmp345) - _tmp341 + _tmp342)
    _out_4_0 = (1/20000)*_tmp30*(_tmp290*_tmp79 + _tmp317*_tmp84) + (1/20000)*_tmp40*(_tmp290*_tmp84 - _tmp317*_tmp79 + 8500.0*_tmp71)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _task_drift_rows(_q, _eta, _p):
    """task_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, yaw, _, _, shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, _, = _q
    left_wheel_dot, right_wheel_dot, shoulder_pan_dot, shoulder_lift_dot, elbow_dot, wrist_1_dot, wrist_2_dot, _, = _eta
    _tmp0 = np.cos(yaw)
    _tmp1 = np.sin(yaw)
    _tmp2 = left_wheel_dot**2
    _tmp5 = right_wheel_dot**2
    _tmp16 = np.sin(shoulder_pan)
    _tmp19 = np.cos(shoulder_pan)
    _tmp28 = shoulder_pan_dot**2
    _tmp30 = np.cos(shoulder_lift)
    _tmp34 = np.cos(wrist_2)
    _tmp40 = np.sin(shoulder_lift)
    _tmp46 = np.sin(wrist_2)
    _tmp71 = shoulder_lift_dot**2
    _tmp77 = wrist_2_dot**2
    _tmp79 = np.sin(elbow)
    _tmp84 = np.cos(elbow)
    _tmp119 = elbow_dot**2
    _tmp128 = np.cos(wrist_1)
    _tmp133 = np.sin(wrist_1)
    _tmp232 = wrist_1_dot**2
    _tmp233 = _tmp2 - _tmp5
    _tmp234 = -15/2116*_tmp2 - 15/2116*_tmp5 + (15/1058)*left_wheel_dot*right_wheel_dot
    _tmp291 = 5*right_wheel_dot + 23*shoulder_pan_dot
    _tmp318 = _tmp291 - 5*left_wheel_dot
    _tmp293 = elbow_dot + shoulder_lift_dot
    _tmp294 = _tmp318*(_tmp293 + wrist_1_dot)
    _tmp319 = 1646*_tmp34
    _tmp247 = 1893 * elbow_dot - _tmp319 * wrist_2_dot + 1893 * shoulder_lift_dot + 1893 * wrist_1_dot
    _tmp320 = _tmp247*_tmp318
    _tmp321 = 1646*_tmp46
    _tmp322 = _tmp294*_tmp321
    _tmp323 = _tmp128*_tmp320 + _tmp133*_tmp322
    _tmp324 = _tmp128*_tmp322 - _tmp133*_tmp320 + 7845*_tmp293*_tmp318
    _tmp325 = _tmp291*left_wheel_dot
    _tmp326 = right_wheel_dot*shoulder_pan_dot
    _tmp261 = 25*_tmp2 + 529*_tmp28 - 10*_tmp325 + 230*_tmp326 + 25*_tmp5 + 529*_tmp77
    _tmp262 = 54575*_tmp2 + 1154807*_tmp28 - 21830*_tmp325 + 502090*_tmp326 + 54575*_tmp5
    _tmp303 = _tmp261*_tmp319 + _tmp262
    _tmp327 = 46*_tmp30
    _tmp328 = 8500*_tmp318*shoulder_lift_dot
    _tmp329 = 46*_tmp40
    _tmp344 = _tmp323*_tmp84 + _tmp324*_tmp79
    _tmp345 = _tmp324 * _tmp84 - _tmp323 * _tmp79 + _tmp328
    _tmp263 = _tmp303 + _tmp327*_tmp344 + _tmp329*_tmp345
    _tmp265 = shoulder_lift_dot + wrist_1_dot
    _tmp330 = _tmp265*elbow_dot
    _tmp331 = shoulder_lift_dot*wrist_1_dot
    _tmp268 = 529*_tmp119 + 529*_tmp232 + _tmp261 + 1058*_tmp330 + 1058*_tmp331 + 529*_tmp71
    _tmp270 = _tmp265 + elbow_dot
    _tmp332 = _tmp270*_tmp34*wrist_2_dot
    _tmp271 = 1001397*_tmp119 + 47325*_tmp2 + 1001397*_tmp232 + 1001397*_tmp28 - 18930*_tmp325 + 435390*_tmp326 + 2002794*_tmp330 + 2002794*_tmp331 - 1741468*_tmp332 + 47325*_tmp5 + 1001397*_tmp71
    _tmp333 = _tmp268*_tmp321
    _tmp307 = _tmp128*_tmp271 + _tmp133*_tmp333
    _tmp334 = elbow_dot*shoulder_lift_dot
    _tmp275 = 4150005*_tmp119 + 196125*_tmp2 + 4150005*_tmp28 - 78450*_tmp325 + 1804350*_tmp326 + 8300010*_tmp334 + 196125*_tmp5 + 4150005*_tmp71
    _tmp310 = _tmp128*_tmp333 - _tmp133*_tmp271 + _tmp275
    _tmp279 = 212500*_tmp2 + 4496500*_tmp28 - 85000*_tmp325 + 1955000*_tmp326 + 212500*_tmp5 + 4496500*_tmp71
    _tmp335 = 75716*_tmp318*_tmp46*wrist_2_dot
    _tmp336 = _tmp307*_tmp84 + _tmp310*_tmp79
    _tmp337 = _tmp279 - _tmp307*_tmp79 + _tmp310*_tmp84
    _tmp346 = _tmp335 - _tmp30 * _tmp337 + _tmp336 * _tmp40
    _tmp283 = _tmp16*_tmp263 + _tmp19*_tmp346 - 75000*_tmp2 - 75000*_tmp5 + 150000*left_wheel_dot*right_wheel_dot
    _tmp286 = _tmp119 + _tmp232 + 2*_tmp330 + 2*_tmp331 + _tmp71 + _tmp77
    _tmp288 = 1893*_tmp119 + 1893*_tmp232 + 3786*_tmp330 + 3786*_tmp331 - 3292*_tmp332 + 1893*_tmp71
    _tmp338 = _tmp286*_tmp321
    _tmp290 = 7845*_tmp119 + _tmp128*_tmp338 - _tmp133*_tmp288 + 15690*_tmp334 + 7845*_tmp71
    _tmp317 = _tmp128*_tmp288 + _tmp133*_tmp338
    _tmp339 = (1/92)*_tmp233
    _tmp340 = (1/10580000)*_tmp0
    _tmp341 = 115000*_tmp2
    _tmp342 = 115000*_tmp5
    _tmp343 = (1/10580000)*_tmp1
    _out_0_0 = _tmp0*_tmp234 + _tmp1*_tmp339
    _out_1_0 = _tmp1 * _tmp234 - _tmp0 * _tmp339
    _out_2_0 = _tmp283 * _tmp340 + _tmp343 * (_tmp19 * _tmp263 - _tmp16 * _tmp346 + _tmp341 - _tmp342)
    _out_3_0 = _tmp283*_tmp343 + _tmp340*(_tmp16*_tmp346 + _tmp19*(-_tmp303 - _tmp327*_tmp344 - _tmp329*_tmp345) - _tmp341 + _tmp342)
    _out_4_0 = (1/20000)*_tmp30*(_tmp290*_tmp79 + _tmp317*_tmp84) + (1/20000)*_tmp40*(_tmp290*_tmp84 - _tmp317*_tmp79 + 8500*_tmp71)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DRIFT_PACK = struct.Struct("5d").pack_into


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 5). Operations after CSE: 268.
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
            return _batched(_task_drift_rows, (_q, _eta, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (5,))[0]
    _out = _empty((5,))
    _TASK_DRIFT_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, _x6, _x7, _x8, _x9, _x10, _x11, _x12, _x13, _x14, _x15, _x16, _x17, _x18, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, _a6, _a7, _a8, _a9, _a10, _a11, _a12, _a13, _a14, _a15, _a16, _a17, _a18, = _forward_dynamics_single(_x[:11], _x[11:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, _b6, _b7, _b8, _b9, _b10, _b11, _b12, _b13, _b14, _b15, _b16, _b17, _b18, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, _x4 + _h2 * _a4, _x5 + _h2 * _a5, _x6 + _h2 * _a6, _x7 + _h2 * _a7, _x8 + _h2 * _a8, _x9 + _h2 * _a9, _x10 + _h2 * _a10, ], [_x11 + _h2 * _a11, _x12 + _h2 * _a12, _x13 + _h2 * _a13, _x14 + _h2 * _a14, _x15 + _h2 * _a15, _x16 + _h2 * _a16, _x17 + _h2 * _a17, _x18 + _h2 * _a18, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, _c6, _c7, _c8, _c9, _c10, _c11, _c12, _c13, _c14, _c15, _c16, _c17, _c18, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, _x4 + _h2 * _b4, _x5 + _h2 * _b5, _x6 + _h2 * _b6, _x7 + _h2 * _b7, _x8 + _h2 * _b8, _x9 + _h2 * _b9, _x10 + _h2 * _b10, ], [_x11 + _h2 * _b11, _x12 + _h2 * _b12, _x13 + _h2 * _b13, _x14 + _h2 * _b14, _x15 + _h2 * _b15, _x16 + _h2 * _b16, _x17 + _h2 * _b17, _x18 + _h2 * _b18, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, _d6, _d7, _d8, _d9, _d10, _d11, _d12, _d13, _d14, _d15, _d16, _d17, _d18, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, _x4 + _h * _c4, _x5 + _h * _c5, _x6 + _h * _c6, _x7 + _h * _c7, _x8 + _h * _c8, _x9 + _h * _c9, _x10 + _h * _c10, ], [_x11 + _h * _c11, _x12 + _h * _c12, _x13 + _h * _c13, _x14 + _h * _c14, _x15 + _h * _c15, _x16 + _h * _c16, _x17 + _h * _c17, _x18 + _h * _c18, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), _x6 + _h6 * (_a6 + 2.0 * _b6 + 2.0 * _c6 + _d6), _x7 + _h6 * (_a7 + 2.0 * _b7 + 2.0 * _c7 + _d7), _x8 + _h6 * (_a8 + 2.0 * _b8 + 2.0 * _c8 + _d8), _x9 + _h6 * (_a9 + 2.0 * _b9 + 2.0 * _c9 + _d9), _x10 + _h6 * (_a10 + 2.0 * _b10 + 2.0 * _c10 + _d10), _x11 + _h6 * (_a11 + 2.0 * _b11 + 2.0 * _c11 + _d11), _x12 + _h6 * (_a12 + 2.0 * _b12 + 2.0 * _c12 + _d12), _x13 + _h6 * (_a13 + 2.0 * _b13 + 2.0 * _c13 + _d13), _x14 + _h6 * (_a14 + 2.0 * _b14 + 2.0 * _c14 + _d14), _x15 + _h6 * (_a15 + 2.0 * _b15 + 2.0 * _c15 + _d15), _x16 + _h6 * (_a16 + 2.0 * _b16 + 2.0 * _c16 + _d16), _x17 + _h6 * (_a17 + 2.0 * _b17 + 2.0 * _c17 + _d17), _x18 + _h6 * (_a18 + 2.0 * _b18 + 2.0 * _c18 + _d18), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 19), as the C
    backend's: ``tau`` is (8,) (held over the whole horizon) or (nsteps, 8) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 19))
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
