# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f59e3d6814c2c89f1b2813060f24b891dfe9f7fd5e83f0fa62890fe2c94d9c76
# content:  sha256:7d89db1b88351926c4e3831c63c4f49dc1954cfebf018f00ed81671bc6757c5c
r"""Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm: NumPy kernels.

Source: derive/models/spatial_mm.py (issue 18); the platform of paper 001's DDMM.
$z$ up, gravity along $-z$; wheels ordered [left, right], $b$ is the full wheel track, $\dot\phi = (r/b)(\dot\theta_r - \dot\theta_l)$ (paper 001 eq. 3); $R = R_z(a)\,R_y(-\beta)$ turns a link's body $x$ axis to its direction at azimuth $a = \phi + \theta_1$ and elevation $\beta$; inertia tensors in URDF order ($I_{xx}, I_{yy}, I_{zz}, I_{xy}, I_{xz}, I_{yz}$), about the centre of mass in the body frame.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

import numpy as np

MODEL = "spatial_mm"
PARAMS = ("m0", "I0_xx", "I0_yy", "I0_zz", "h0", "mt", "It_xx", "It_yy", "It_zz", "ht", "h", "m1", "I1_xx", "I1_yy", "I1_zz", "I1_xy", "I1_xz", "I1_yz", "l1", "lc1", "m2", "I2_xx", "I2_yy", "I2_zz", "I2_xy", "I2_xz", "I2_yz", "l2", "lc2", "l", "b", "r", "g", )
DEFAULTS = np.array([50.0, 0.54, 1.208, 1.417, 0.2, 3.0, 0.0083, 0.0083, 0.0054, 0.4, 0.5, 4.0, 0.004, 0.0533, 0.0533, 0.0004, 0.002, -0.0003, 0.4, 0.2, 3.0, 0.003, 0.0306, 0.0306, -0.0002, 0.001, 0.0002, 0.35, 0.15, 0.3, 0.3, 0.1, 9.81, ])
COORDINATES = ("x_F", "y_F", "phi", "th1", "th2", "th3", )
SPEEDS = ("theta_l_dot", "theta_r_dot", "th1_dot", "th2_dot", "th3_dot", )
INPUTS = ("tau_l", "tau_r", "tau_1", "tau_2", "tau_3", )
FAMILIES = {
    "platform": {"outputs": ["x_F", "y_F"], "constants": [], "output_entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"]},
    "arm": {"outputs": ["x_E", "y_E", "z_E"], "constants": [], "output_entries": ["x_E", "y_E", "z_E", "x_E_dot", "y_E_dot", "z_E_dot"]},
    "task": {"outputs": ["x_F", "y_F", "x_E", "y_E", "z_E"], "constants": [], "output_entries": ["x_F", "y_F", "x_E", "y_E", "z_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot", "z_E_dot"]},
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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 113},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 124},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 5], "meaning": "input matrix E(q)", "ops": 8},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 6], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [6, 5], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 14},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "reduced mass matrix S^T M S", "ops": 162},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 280},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 200},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [11], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 391},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [5], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 418},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 18},
    "gravity": {"args": ["q", "p"], "shape": [6], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 12},
    "reduced_gravity": {"args": ["q", "p"], "shape": [5], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 12},
    "observables": {"args": ["q", "eta", "p"], "shape": [23], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "wheel_base", "axle_x", "axle_y", "platform_com_x", "platform_com_y", "shoulder_x", "shoulder_y", "elbow_x", "elbow_y", "tip_x", "tip_y", "shoulder_height", "elbow_height", "tip_height", "forward_speed", "yaw_rate", "wheel_radius", "half_track", "wheel_left_x", "wheel_left_y", "wheel_right_x", "wheel_right_y"], "blocks": {"axle": {"offset": 2, "shape": [2]}, "elbow": {"offset": 8, "shape": [2]}, "elbow_height": {"offset": 13, "shape": []}, "forward_speed": {"offset": 15, "shape": []}, "half_track": {"offset": 18, "shape": []}, "heading": {"offset": 0, "shape": []}, "platform_com": {"offset": 4, "shape": [2]}, "shoulder": {"offset": 6, "shape": [2]}, "shoulder_height": {"offset": 12, "shape": []}, "tip": {"offset": 10, "shape": [2]}, "tip_height": {"offset": 14, "shape": []}, "wheel_base": {"offset": 1, "shape": []}, "wheel_left": {"offset": 19, "shape": [2]}, "wheel_radius": {"offset": 17, "shape": []}, "wheel_right": {"offset": 21, "shape": [2]}, "yaw_rate": {"offset": 16, "shape": []}}, "ops": 48},
    "posture_links": {"args": ["q", "p"], "shape": [18], "meaning": "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", "blocks": {"forearm": {"offset": 12, "shape": [2, 3]}, "turret": {"offset": 0, "shape": [2, 3]}, "upper_arm": {"offset": 6, "shape": [2, 3]}}, "ops": 23},
    "posture_base": {"args": ["q", "p"], "shape": [93], "meaning": "posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks)", "blocks": {"plate": {"offset": 0, "shape": [5, 3]}, "wheel_left": {"offset": 15, "shape": [13, 3]}, "wheel_right": {"offset": 54, "shape": [13, 3]}}, "ops": 89},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map $[\\dot x_F, \\dot y_F]$ from the wheel rates: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"], "ops": 16},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)", "ops": 13},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)", "ops": 24},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)", "ops": 3},
    "platform_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (platform), ordered as the manifest\u0027s singular_set", "ops": 0},
    "platform_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 6], "meaning": "Jacobian of the det Phi factors (platform) with respect to q", "ops": 0},
    "arm_output": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r", "entries": ["x_E", "y_E", "z_E", "x_E_dot", "y_E_dot", "z_E_dot"], "ops": 80},
    "arm_decoupling": {"args": ["q", "eta", "p"], "shape": [3, 3], "meaning": "decoupling matrix Phi (arm)", "ops": 44},
    "arm_drift": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "drift of y^(r) = drift + Phi u (arm)", "ops": 99},
    "arm_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (arm)", "ops": 11},
    "arm_det_factors": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "factors of det Phi (arm), ordered as the manifest\u0027s singular_set", "ops": 7},
    "arm_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [4, 6], "meaning": "Jacobian of the det Phi factors (arm) with respect to q", "ops": 9},
    "task_output": {"args": ["q", "eta", "p"], "shape": [10], "meaning": "mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "z_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot", "z_E_dot"], "ops": 80},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [5, 5], "meaning": "decoupling matrix Phi (task)", "ops": 77},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 99},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)", "ops": 15},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [7], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set", "ops": 7},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [7, 6], "meaning": "Jacobian of the det Phi factors (task) with respect to q", "ops": 9},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [5], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 + G\u0027 (task)", "ops": 543},
    "task_operational_mass": {"args": ["q", "p"], "shape": [5, 5], "meaning": "Mbar = J^-T M\u0027 J^-1 (task, eq. 24)", "ops": 242},
    "task_operational_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "Vbar = J^-T V\u0027 - Mbar J\u0027 eta (task, eq. 24)", "ops": 536},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, _, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, _, _, _, lc2, l, _, _, _, = _p
    _tmp0 = m0 + m1 + m2 + mt
    _tmp5 = lc2*m2
    _tmp8 = l1*m2
    _tmp9 = _tmp8 + lc1*m1
    _k0 = l * m0
    _tmp28 = (l1*l1)*m2
    _tmp29 = (lc1*lc1)*m1
    _tmp30 = (lc2*lc2)*m2
    _tmp31 = _tmp8*lc2
    _tmp34 = _tmp28 + _tmp29
    _k1 = 1 / 2 * I1_xx + 1 / 2 * I1_zz + 1 / 2 * I2_xx + 1 / 2 * I2_zz + It_zz + 1 / 2 * _tmp28 + 1 / 2 * _tmp29 + 1 / 2 * _tmp30
    _k2 = 1 / 2 * (I1_zz - I1_xx + _tmp34)
    _k3 = 1 / 2 * (I2_zz - I2_xx + _tmp30)
    _k4 = -I1_xy
    _tmp39 = I2_yy + _tmp30
    _k5 = I0_zz + l * l * m0
    _k6 = I1_yy + _tmp34 + _tmp39
    return (_tmp0, _tmp5, _tmp8, _tmp9, _k0, _tmp28, _tmp29, _tmp30, _tmp31, _tmp34, _k1, _k2, _k3, _k4, _tmp39, _k5, _k6,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xz, I1_yz, _, _, _, _, _, _, I2_xy, I2_xz, I2_yz, _, _, _, _, _, _, = _p
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _tmp0, _tmp5, _tmp8, _tmp9, _k0, _tmp28, _tmp29, _tmp30, _tmp31, _tmp34, _k1, _k2, _k3, _k4, _tmp39, _k5, _k6, = _c[1]
    _tmp1 = phi + th1
    _tmp2 = math.sin(_tmp1)
    _tmp3 = th2 + th3
    _tmp4 = math.cos(_tmp3)
    _tmp6 = _tmp4*_tmp5
    _tmp7 = math.cos(th2)
    _tmp10 = _tmp7*_tmp9
    _tmp11 = _tmp10*_tmp2 + _tmp2*_tmp6
    _tmp12 = _k0 * math.sin(phi) - _tmp11
    _tmp13 = -_tmp11
    _tmp14 = math.cos(_tmp1)
    _tmp15 = math.sin(_tmp3)
    _tmp16 = _tmp15*_tmp5
    _tmp17 = _tmp14*_tmp16
    _tmp18 = math.sin(th2)
    _tmp19 = _tmp18*_tmp9
    _tmp20 = -_tmp14*_tmp19 - _tmp17
    _tmp21 = -_tmp17
    _tmp22 = _tmp10*_tmp14 + _tmp14*_tmp6
    _tmp23 = _tmp22 - _k0 * math.cos(phi)
    _tmp24 = _tmp16*_tmp2
    _tmp25 = -_tmp19*_tmp2 - _tmp24
    _tmp26 = -_tmp24
    _tmp27 = 2.0*th2
    _tmp32 = _tmp31*math.cos(th3)
    _tmp33 = _tmp27 + 2.0*th3
    _tmp35 = _k1 + I1_xz * math.sin(_tmp27) + I2_xz * math.sin(_tmp33) + _tmp31 * math.cos(_tmp27 + th3) + _tmp32 + _k2 * math.cos(_tmp27) + _k3 * math.cos(_tmp33)
    _tmp36 = I2_xy*_tmp15 + I2_yz*_tmp4
    _tmp37 = _k4 * _tmp18 - I1_yz * _tmp7 - _tmp36
    _tmp38 = -_tmp36
    _tmp40 = _tmp32 + _tmp39
    _out_2_2 = _k5 + _tmp35
    _out_4_4 = _k6 + 2.0 * _tmp32
    return [_tmp0, 0, _tmp12, _tmp13, _tmp20, _tmp21, 0, _tmp0, _tmp23, _tmp22, _tmp25, _tmp26, _tmp12, _tmp23, _out_2_2, _tmp35, _tmp37, _tmp38, _tmp13, _tmp22, _tmp35, _tmp35, _tmp37, _tmp38, _tmp20, _tmp25, _tmp37, _tmp37, _out_4_4, _tmp40, _tmp21, _tmp26, _tmp38, _tmp38, _tmp40, _tmp39]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = m0 + m1 + m2 + mt
    _tmp1 = phi + th1
    _tmp2 = np.sin(_tmp1)
    _tmp3 = th2 + th3
    _tmp4 = np.cos(_tmp3)
    _tmp5 = lc2*m2
    _tmp6 = _tmp4*_tmp5
    _tmp7 = np.cos(th2)
    _tmp8 = l1*m2
    _tmp9 = _tmp8 + lc1*m1
    _tmp10 = _tmp7*_tmp9
    _tmp11 = _tmp10*_tmp2 + _tmp2*_tmp6
    _tmp12 = l * m0 * np.sin(phi) - _tmp11
    _tmp13 = -_tmp11
    _tmp14 = np.cos(_tmp1)
    _tmp15 = np.sin(_tmp3)
    _tmp16 = _tmp15*_tmp5
    _tmp17 = _tmp14*_tmp16
    _tmp18 = np.sin(th2)
    _tmp19 = _tmp18*_tmp9
    _tmp20 = -_tmp14*_tmp19 - _tmp17
    _tmp21 = -_tmp17
    _tmp22 = _tmp10*_tmp14 + _tmp14*_tmp6
    _tmp23 = _tmp22 - l*m0*np.cos(phi)
    _tmp24 = _tmp16*_tmp2
    _tmp25 = -_tmp19*_tmp2 - _tmp24
    _tmp26 = -_tmp24
    _tmp27 = 2*th2
    _tmp28 = l1**2*m2
    _tmp29 = lc1**2*m1
    _tmp30 = lc2**2*m2
    _tmp31 = _tmp8*lc2
    _tmp32 = _tmp31*np.cos(th3)
    _tmp33 = _tmp27 + 2*th3
    _tmp34 = _tmp28 + _tmp29
    _tmp35 = 1 / 2 * I1_xx + 1 / 2 * I1_zz + 1 / 2 * I2_xx + 1 / 2 * I2_zz + It_zz + 1 / 2 * _tmp28 + 1 / 2 * _tmp29 + 1 / 2 * _tmp30 + I1_xz * np.sin(_tmp27) + I2_xz * np.sin(_tmp33) + _tmp31 * np.cos(_tmp27 + th3) + _tmp32 + 1 / 2 * (I1_zz - I1_xx + _tmp34) * np.cos(_tmp27) + 1 / 2 * (I2_zz - I2_xx + _tmp30) * np.cos(_tmp33)
    _tmp36 = I2_xy*_tmp15 + I2_yz*_tmp4
    _tmp37 = -I1_xy*_tmp18 - I1_yz*_tmp7 - _tmp36
    _tmp38 = -_tmp36
    _tmp39 = I2_yy + _tmp30
    _tmp40 = _tmp32 + _tmp39
    _out_2_2 = I0_zz + l ** 2 * m0 + _tmp35
    _out_4_4 = I1_yy + _tmp34 + _tmp39 + 2 * _tmp32
    return [_tmp0, 0, _tmp12, _tmp13, _tmp20, _tmp21, 0, _tmp0, _tmp23, _tmp22, _tmp25, _tmp26, _tmp12, _tmp23, _out_2_2, _tmp35, _tmp37, _tmp38, _tmp13, _tmp22, _tmp35, _tmp35, _tmp37, _tmp38, _tmp20, _tmp25, _tmp37, _tmp37, _out_4_4, _tmp40, _tmp21, _tmp26, _tmp38, _tmp38, _tmp40, _tmp39]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("36d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6). Operations after CSE: 113.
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


def _bias_constants(_p):
    """The terms of bias that read the parameters alone."""
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, _, I1_xz, _, l1, lc1, m2, I2_xx, _, I2_zz, _, I2_xz, _, _, lc2, l, _, _, _, = _p
    _tmp72 = l1*m2
    _tmp18 = _tmp72 + lc1*m1
    _tmp73 = lc2*m2
    _tmp42 = I2_zz - I2_xx + lc2 * lc2 * m2
    _k0 = 2.0 * I2_xz
    _tmp78 = _tmp72*lc2
    _tmp79 = 2.0*_tmp78
    _k1 = 2.0 * I1_xz
    _k2 = I1_zz - I1_xx + l1 * l1 * m2 + lc1 * lc1 * m1
    _k3 = l * m0
    return (_tmp72, _tmp18, _tmp73, _tmp42, _k0, _tmp78, _tmp79, _k1, _k2, _k3,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _qd
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, _, I1_yz, _, _, _, _, _, _, I2_xy, _, I2_yz, _, _, _, _, _, _, = _p
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _tmp72, _tmp18, _tmp73, _tmp42, _k0, _tmp78, _tmp79, _k1, _k2, _k3, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = math.sin(_tmp0)
    _tmp3 = th2 + th3
    _tmp4 = math.sin(_tmp3)
    _tmp9 = math.cos(_tmp0)
    _tmp10 = math.cos(_tmp3)
    _tmp15 = (th3_dot*th3_dot)
    _tmp16 = math.cos(th2)
    _tmp74 = _tmp10*_tmp73
    _tmp54 = _tmp16*_tmp18 + _tmp74
    _tmp24 = math.sin(th2)
    _tmp75 = _tmp4*_tmp73
    _tmp76 = 2.0*th2_dot
    _tmp25 = _tmp76*(_tmp18*_tmp24 + _tmp75)
    _tmp27 = (th1_dot*th1_dot)
    _tmp28 = (th2_dot*th2_dot)
    _tmp29 = (phi_dot*phi_dot)
    _tmp33 = I2_xy*_tmp10 - I2_yz*_tmp4
    _tmp77 = 2.0*th2
    _tmp36 = _tmp77 + 2.0*th3
    _tmp41 = math.sin(_tmp36)
    _tmp71 = _tmp41 * _tmp42 - _k0 * math.cos(_tmp36)
    _tmp80 = _tmp16*_tmp4*_tmp79 + _tmp71
    _tmp43 = -_tmp80*th3_dot
    _tmp45 = _tmp71 - _k1 * math.cos(_tmp77) + _tmp79 * math.sin(_tmp77 + th3) + _k2 * math.sin(_tmp77)
    _tmp63 = phi_dot + th1_dot
    _tmp81 = 2.0*th3_dot
    _tmp47 = _tmp28 * (I1_yz * _tmp24 - I1_xy * _tmp16 - _tmp33) - _tmp15 * _tmp33 + _tmp43 * _tmp63 - th2_dot * (_tmp33 * _tmp81 + _tmp45 * _tmp63)
    _tmp65 = _tmp63*(_tmp25 + _tmp75*_tmp81)
    _tmp66 = _tmp27 + 2.0*phi_dot*th1_dot
    _tmp67 = _tmp15 + _tmp76*th3_dot
    _tmp68 = _tmp54*(_tmp28 + _tmp66) + _tmp67*_tmp74
    _tmp69 = (1/2)*_tmp29 + (1/2)*_tmp66
    _tmp82 = _tmp78*math.sin(th3)
    _out_0_0 = _tmp1 * _tmp65 + _tmp29 * (_k3 * math.cos(phi) - _tmp54 * _tmp9) - _tmp68 * _tmp9
    _out_1_0 = _tmp29 * (_k3 * math.sin(phi) - _tmp1 * _tmp54) - _tmp1 * _tmp68 - _tmp65 * _tmp9
    _out_4_0 = _tmp45*_tmp69 - _tmp67*_tmp82
    _out_5_0 = _tmp28*_tmp82 + _tmp69*_tmp80
    return [_out_0_0, _out_1_0, _tmp47, _tmp47, _out_4_0, _out_5_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _qd
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = np.sin(_tmp0)
    _tmp3 = th2 + th3
    _tmp4 = np.sin(_tmp3)
    _tmp9 = np.cos(_tmp0)
    _tmp10 = np.cos(_tmp3)
    _tmp15 = th3_dot**2
    _tmp16 = np.cos(th2)
    _tmp72 = l1*m2
    _tmp18 = _tmp72 + lc1*m1
    _tmp73 = lc2*m2
    _tmp74 = _tmp10*_tmp73
    _tmp54 = _tmp16*_tmp18 + _tmp74
    _tmp24 = np.sin(th2)
    _tmp75 = _tmp4*_tmp73
    _tmp76 = 2*th2_dot
    _tmp25 = _tmp76*(_tmp18*_tmp24 + _tmp75)
    _tmp27 = th1_dot**2
    _tmp28 = th2_dot**2
    _tmp29 = phi_dot**2
    _tmp33 = I2_xy*_tmp10 - I2_yz*_tmp4
    _tmp77 = 2*th2
    _tmp36 = _tmp77 + 2*th3
    _tmp41 = np.sin(_tmp36)
    _tmp42 = I2_zz - I2_xx + lc2 ** 2 * m2
    _tmp71 = _tmp41 * _tmp42 - 2 * I2_xz * np.cos(_tmp36)
    _tmp78 = _tmp72*lc2
    _tmp79 = 2*_tmp78
    _tmp80 = _tmp16*_tmp4*_tmp79 + _tmp71
    _tmp43 = -_tmp80*th3_dot
    _tmp45 = _tmp71 - 2 * I1_xz * np.cos(_tmp77) + _tmp79 * np.sin(_tmp77 + th3) + (I1_zz - I1_xx + l1 ** 2 * m2 + lc1 ** 2 * m1) * np.sin(_tmp77)
    _tmp63 = phi_dot + th1_dot
    _tmp81 = 2*th3_dot
    _tmp47 = _tmp28 * (I1_yz * _tmp24 - I1_xy * _tmp16 - _tmp33) - _tmp15 * _tmp33 + _tmp43 * _tmp63 - th2_dot * (_tmp33 * _tmp81 + _tmp45 * _tmp63)
    _tmp65 = _tmp63*(_tmp25 + _tmp75*_tmp81)
    _tmp66 = _tmp27 + 2*phi_dot*th1_dot
    _tmp67 = _tmp15 + _tmp76*th3_dot
    _tmp68 = _tmp54*(_tmp28 + _tmp66) + _tmp67*_tmp74
    _tmp69 = (1/2)*_tmp29 + (1/2)*_tmp66
    _tmp82 = _tmp78*np.sin(th3)
    _out_0_0 = _tmp1 * _tmp65 + _tmp29 * (l * m0 * np.cos(phi) - _tmp54 * _tmp9) - _tmp68 * _tmp9
    _out_1_0 = _tmp29 * (l * m0 * np.sin(phi) - _tmp1 * _tmp54) - _tmp1 * _tmp68 - _tmp65 * _tmp9
    _out_4_0 = _tmp45*_tmp69 - _tmp67*_tmp82
    _out_5_0 = _tmp28*_tmp82 + _tmp69*_tmp80
    return [_out_0_0, _out_1_0, _tmp47, _tmp47, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("6d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6). Operations after CSE: 124.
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
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _BIAS_CONSTANTS[0]
        _BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1.0/r
    _tmp3 = (1/2)*_tmp0*b
    _out_2_0 = -_tmp3
    _out_3_2 = 1.0
    _out_4_3 = 1.0
    _out_5_4 = 1.0
    return (_tmp0, _tmp3, _out_2_0, _out_3_2, _out_4_3, _out_5_4,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _tmp0, _tmp3, _out_2_0, _out_3_2, _out_4_3, _out_5_4, = _c[1]
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    return [_tmp1, _tmp1, 0, 0, 0, _tmp2, _tmp2, 0, 0, 0, _out_2_0, _tmp3, 0, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, 0, _out_4_3, 0, 0, 0, 0, 0, _out_5_4]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    _out_2_0 = -_tmp3
    _out_3_2 = 1
    _out_4_3 = 1
    _out_5_4 = 1
    return [_tmp1, _tmp1, 0, 0, 0, _tmp2, _tmp2, 0, 0, 0, _out_2_0, _tmp3, 0, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, 0, _out_4_3, 0, 0, 0, 0, 0, _out_5_4]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("30d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 6, 5). Operations after CSE: 8.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (6, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (6, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6, 5))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = math.sin(phi)
    _out_0_1 = -math.cos(phi)
    return [_out_0_0, _out_0_1, l, 0, 0, 0]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = np.sin(phi)
    _out_0_1 = -np.cos(phi)
    return [_out_0_0, _out_0_1, l, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_MATRIX_PACK = struct.Struct("6d").pack_into


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 1, 6). Operations after CSE: 3.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_matrix_rows, (_q, _p,), (1, 6))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _constraint_matrix_single(_q.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (1, 6))[0]
    _out = _empty((1, 6))
    _CONSTRAINT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out_0_0 = l*phi_dot + x_F_dot*math.sin(phi) - y_F_dot*math.cos(phi)
    return [_out_0_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _out_2_0 = -_tmp4
    _out_3_2 = 1.0
    _out_4_3 = 1.0
    _out_5_4 = 1.0
    return (_tmp1, _tmp4, _tmp5, _out_2_0, _out_3_2, _out_4_3, _out_5_4,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _out_2_0, _out_3_2, _out_4_3, _out_5_4, = _c[1]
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
    return [_out_0_0, _out_0_1, 0, 0, 0, _out_1_0, _out_1_1, 0, 0, 0, _out_2_0, _tmp4, 0, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, 0, _out_4_3, 0, 0, 0, 0, 0, _out_5_4]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _out_5_4 = 1
    return [_out_0_0, _out_0_1, 0, 0, 0, _out_1_0, _out_1_1, 0, 0, 0, _out_2_0, _tmp4, 0, 0, 0, 0, 0, _out_3_2, 0, 0, 0, 0, 0, _out_4_3, 0, 0, 0, 0, 0, _out_5_4]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("30d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 6, 5). Operations after CSE: 14.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (6, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (6, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6, 5))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, _, _, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, _, _, _, lc2, l, b, r, _, = _p
    _tmp98 = l1*m2
    _tmp3 = _tmp98 + lc1*m1
    _tmp6 = (r*r)
    _tmp7 = 1.0/b
    _tmp16 = 1.0/(b*b)
    _tmp99 = m1 + m2 + mt
    _tmp100 = (lc1*lc1)*m1
    _tmp101 = (l1*l1)
    _tmp102 = (lc2*lc2)
    _tmp103 = (1/2)*m2
    _tmp88 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp100 + _tmp103*(_tmp101 + _tmp102)
    _tmp28 = _tmp16*(I0_zz + _tmp88 + _tmp99*(l*l))
    _tmp104 = _tmp102*m2
    _tmp29 = I2_zz - I2_xx + _tmp104
    _tmp35 = _tmp100 + _tmp101*m2
    _tmp36 = I1_zz - I1_xx + _tmp35
    _tmp106 = lc2*m2
    _tmp109 = _tmp98*lc2
    _k0 = 2.0 * _tmp109
    _k1 = _tmp16 * _tmp6
    _tmp113 = 4.0*_tmp28
    _tmp123 = _tmp99 + m0
    _k2 = 1 / 4 * _tmp6
    _k3 = _tmp113 + _tmp123
    _k4 = 4.0 * _tmp16
    _k5 = _tmp123 - _tmp113
    _k6 = 2.0 * _tmp16
    _tmp114 = _tmp7*r
    _tmp116 = (1/2)*r
    _k7 = 1 / 2 * _tmp7 * r
    _k8 = _tmp103 * lc2 * r
    _tmp85 = I2_yy + _tmp104
    _k9 = _tmp6 * _tmp7
    _k10 = I1_yy + _tmp35 + _tmp85
    return (_tmp98, _tmp3, _tmp6, _tmp7, _tmp16, _tmp99, _tmp100, _tmp101, _tmp102, _tmp103, _tmp88, _tmp28, _tmp104, _tmp29, _tmp35, _tmp36, _tmp106, _tmp109, _k0, _k1, _tmp113, _tmp123, _k2, _k3, _k4, _k5, _k6, _tmp114, _tmp116, _k7, _k8, _tmp85, _k9, _k10,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, I1_xz, I1_yz, _, _, _, _, _, _, I2_xy, I2_xz, I2_yz, _, _, l, _, _, _, = _p
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp98, _tmp3, _tmp6, _tmp7, _tmp16, _tmp99, _tmp100, _tmp101, _tmp102, _tmp103, _tmp88, _tmp28, _tmp104, _tmp29, _tmp35, _tmp36, _tmp106, _tmp109, _k0, _k1, _tmp113, _tmp123, _k2, _k3, _k4, _k5, _k6, _tmp114, _tmp116, _k7, _k8, _tmp85, _k9, _k10, = _c[1]
    _tmp0 = math.sin(th1)
    _tmp1 = math.cos(th2)
    _tmp10 = th2 + th3
    _tmp11 = math.cos(_tmp10)
    _tmp105 = 2.0*th2
    _tmp31 = _tmp105 + 2.0*th3
    _tmp32 = math.cos(_tmp31)
    _tmp37 = math.cos(_tmp105)
    _tmp41 = math.cos(th1)
    _tmp89 = I1_xz*math.sin(_tmp105) + I2_xz*math.sin(_tmp31)
    _tmp107 = _tmp1*_tmp3 + _tmp106*_tmp11
    _tmp90 = _tmp107*_tmp41
    _tmp108 = _tmp90*l
    _tmp110 = _k0 * _tmp1 * _tmp11
    _tmp48 = _k1 * (2.0 * _tmp108 + _tmp110 + _tmp89)
    _tmp111 = _tmp29*_tmp32
    _tmp112 = _tmp36*_tmp37
    _tmp91 = (1/2)*_tmp111 + (1/2)*_tmp112
    _tmp49 = _tmp48 + _k2 * (_k3 + _k4 * _tmp91)
    _tmp92 = -_tmp111 - _tmp112
    _tmp52 = _k2 * (_k5 + _k6 * _tmp92) - _tmp48
    _tmp93 = _tmp88 + _tmp89
    _tmp59 = _tmp114*(_tmp108 + _tmp110 + _tmp93)
    _tmp115 = _tmp0*_tmp107
    _tmp94 = _tmp115*_tmp116
    _tmp60 = _k7 * _tmp92 - _tmp59 - _tmp94
    _tmp62 = math.sin(th2)
    _tmp65 = math.sin(_tmp10)
    _tmp95 = I2_xy*_tmp65 + I2_yz*_tmp11
    _tmp117 = _tmp0*l
    _tmp71 = _tmp114*(_tmp106*_tmp117*_tmp65 + _tmp95)
    _tmp118 = _k8 * _tmp41 * _tmp65
    _tmp72 = _tmp71 - _tmp118
    _tmp96 = I1_xy*_tmp62 + I1_yz*_tmp1
    _tmp119 = _tmp3*_tmp62
    _tmp75 = _tmp114*(_tmp117*_tmp119 + _tmp96)
    _tmp120 = _tmp116*_tmp119*_tmp41
    _tmp76 = _tmp72 - _tmp120 + _tmp75
    _tmp77 = _tmp114*_tmp91 + _tmp59 - _tmp94
    _tmp78 = _tmp118 + _tmp71
    _tmp79 = -_tmp120 - _tmp75 - _tmp78
    _tmp83 = -_tmp95 - _tmp96
    _tmp121 = math.cos(th3)
    _tmp122 = _tmp109*_tmp121
    _tmp86 = _tmp122 + _tmp85
    _tmp97 = _k9 * _tmp115
    _out_0_0 = _tmp49 + _tmp97
    _out_1_1 = _tmp49 - _tmp97
    _out_1_4 = -_tmp78
    _out_2_2 = _tmp109*(_tmp121 + math.cos(_tmp105 + th3)) + _tmp91 + _tmp93
    _out_2_4 = -_tmp95
    _out_3_3 = _k10 + 2.0 * _tmp122
    _out_4_1 = -_tmp78
    _out_4_2 = -_tmp95
    return [_out_0_0, _tmp52, _tmp60, _tmp76, _tmp72, _tmp52, _out_1_1, _tmp77, _tmp79, _out_1_4, _tmp60, _tmp77, _out_2_2, _tmp83, _out_2_4, _tmp76, _tmp79, _tmp83, _out_3_3, _tmp86, _tmp72, _out_4_1, _out_4_2, _tmp86, _tmp85]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = np.sin(th1)
    _tmp1 = np.cos(th2)
    _tmp98 = l1*m2
    _tmp3 = _tmp98 + lc1*m1
    _tmp6 = r**2
    _tmp7 = 1/b
    _tmp10 = th2 + th3
    _tmp11 = np.cos(_tmp10)
    _tmp16 = 1/b**2
    _tmp99 = m1 + m2 + mt
    _tmp100 = lc1**2*m1
    _tmp101 = l1**2
    _tmp102 = lc2**2
    _tmp103 = (1/2)*m2
    _tmp88 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp100 + _tmp103*(_tmp101 + _tmp102)
    _tmp28 = _tmp16*(I0_zz + _tmp88 + _tmp99*l**2)
    _tmp104 = _tmp102*m2
    _tmp29 = I2_zz - I2_xx + _tmp104
    _tmp105 = 2*th2
    _tmp31 = _tmp105 + 2*th3
    _tmp32 = np.cos(_tmp31)
    _tmp35 = _tmp100 + _tmp101*m2
    _tmp36 = I1_zz - I1_xx + _tmp35
    _tmp37 = np.cos(_tmp105)
    _tmp41 = np.cos(th1)
    _tmp89 = I1_xz*np.sin(_tmp105) + I2_xz*np.sin(_tmp31)
    _tmp106 = lc2*m2
    _tmp107 = _tmp1*_tmp3 + _tmp106*_tmp11
    _tmp90 = _tmp107*_tmp41
    _tmp108 = _tmp90*l
    _tmp109 = _tmp98*lc2
    _tmp110 = 2 * _tmp109 * _tmp1 * _tmp11
    _tmp48 = _tmp16*_tmp6*(2*_tmp108 + _tmp110 + _tmp89)
    _tmp111 = _tmp29*_tmp32
    _tmp112 = _tmp36*_tmp37
    _tmp91 = (1/2)*_tmp111 + (1/2)*_tmp112
    _tmp113 = 4*_tmp28
    _tmp123 = _tmp99 + m0
    _tmp49 = _tmp48 + (1/4)*_tmp6*(_tmp113 + _tmp123 + 4*_tmp16*_tmp91)
    _tmp92 = -_tmp111 - _tmp112
    _tmp52 = 1 / 4 * _tmp6 * (_tmp123 - _tmp113 + 2 * _tmp16 * _tmp92) - _tmp48
    _tmp93 = _tmp88 + _tmp89
    _tmp114 = _tmp7*r
    _tmp59 = _tmp114*(_tmp108 + _tmp110 + _tmp93)
    _tmp115 = _tmp0*_tmp107
    _tmp116 = (1/2)*r
    _tmp94 = _tmp115*_tmp116
    _tmp60 = 1 / 2 * _tmp7 * r * _tmp92 - _tmp59 - _tmp94
    _tmp62 = np.sin(th2)
    _tmp65 = np.sin(_tmp10)
    _tmp95 = I2_xy*_tmp65 + I2_yz*_tmp11
    _tmp117 = _tmp0*l
    _tmp71 = _tmp114*(_tmp106*_tmp117*_tmp65 + _tmp95)
    _tmp118 = _tmp103 * lc2 * r * _tmp41 * _tmp65
    _tmp72 = _tmp71 - _tmp118
    _tmp96 = I1_xy*_tmp62 + I1_yz*_tmp1
    _tmp119 = _tmp3*_tmp62
    _tmp75 = _tmp114*(_tmp117*_tmp119 + _tmp96)
    _tmp120 = _tmp116*_tmp119*_tmp41
    _tmp76 = _tmp72 - _tmp120 + _tmp75
    _tmp77 = _tmp114*_tmp91 + _tmp59 - _tmp94
    _tmp78 = _tmp118 + _tmp71
    _tmp79 = -_tmp120 - _tmp75 - _tmp78
    _tmp83 = -_tmp95 - _tmp96
    _tmp85 = I2_yy + _tmp104
    _tmp121 = np.cos(th3)
    _tmp122 = _tmp109*_tmp121
    _tmp86 = _tmp122 + _tmp85
    _tmp97 = _tmp6 * _tmp7 * _tmp115
    _out_0_0 = _tmp49 + _tmp97
    _out_1_1 = _tmp49 - _tmp97
    _out_1_4 = -_tmp78
    _out_2_2 = _tmp109*(_tmp121 + np.cos(_tmp105 + th3)) + _tmp91 + _tmp93
    _out_2_4 = -_tmp95
    _out_3_3 = I1_yy + _tmp35 + _tmp85 + 2 * _tmp122
    _out_4_1 = -_tmp78
    _out_4_2 = -_tmp95
    return [_out_0_0, _tmp52, _tmp60, _tmp76, _tmp72, _tmp52, _out_1_1, _tmp77, _tmp79, _out_1_4, _tmp60, _tmp77, _out_2_2, _tmp83, _out_2_4, _tmp76, _tmp79, _tmp83, _out_3_3, _tmp86, _tmp72, _out_4_1, _out_4_2, _tmp86, _tmp85]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("25d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 5, 5). Operations after CSE: 162.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (5, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (5, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 5))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, _, I1_xz, _, l1, lc1, m2, I2_xx, _, I2_zz, _, I2_xz, _, _, lc2, l, b, r, _, = _p
    _tmp7 = 1.0/b
    _tmp191 = lc2*m2
    _tmp193 = 2.0*_tmp7
    _tmp196 = l1*m2
    _tmp22 = _tmp196 + lc1*m1
    _tmp34 = (r*r)
    _tmp36 = 1.0/(b*b)
    _tmp204 = 2.0*l
    _k0 = _tmp204 * (m1 + m2 + mt)
    _tmp59 = I2_zz - I2_xx + lc2 * lc2 * m2
    _k1 = 2.0 * I2_xz
    _k2 = _tmp191 * l
    _tmp210 = _tmp196*lc2
    _tmp93 = I1_zz - I1_xx + l1 * l1 * m2 + lc1 * lc1 * m1
    _k3 = _tmp22 * l
    _k4 = 2.0 * I1_xz
    _tmp217 = (1/2)*_tmp7
    _k5 = 1 / 2 * _tmp34
    _k6 = _tmp34 * _tmp36
    _tmp232 = (1/4)*_tmp7
    return (_tmp7, _tmp191, _tmp193, _tmp196, _tmp22, _tmp34, _tmp36, _tmp204, _k0, _tmp59, _k1, _k2, _tmp210, _tmp93, _k3, _k4, _tmp217, _k5, _k6, _tmp232,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, _, I1_yz, _, _, _, _, _, _, I2_xy, _, I2_yz, _, _, l, _, r, _, = _p
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp7, _tmp191, _tmp193, _tmp196, _tmp22, _tmp34, _tmp36, _tmp204, _k0, _tmp59, _k1, _k2, _tmp210, _tmp93, _k3, _k4, _tmp217, _k5, _k6, _tmp232, = _c[1]
    _tmp0 = math.cos(th1)
    _tmp1 = th2 + th3
    _tmp2 = math.cos(_tmp1)
    _tmp6 = math.sin(_tmp1)
    _tmp10 = math.sin(th1)
    _tmp190 = I2_yz*_tmp6
    _tmp192 = _tmp10*l
    _tmp15 = _tmp193 * (_tmp2 * (I2_xy + _tmp191 * _tmp192) - _tmp190)
    _tmp194 = _tmp191*_tmp2
    _tmp195 = _tmp0*_tmp194
    _tmp16 = _tmp15 - _tmp195
    _tmp18 = (th3_dot*th3_dot)
    _tmp20 = math.cos(th2)
    _tmp197 = _tmp20*_tmp22
    _tmp142 = _tmp194 + _tmp197
    _tmp198 = _tmp192*_tmp193
    _tmp199 = _tmp0 - _tmp198
    _tmp27 = _tmp142*_tmp199
    _tmp29 = (th1_dot*th1_dot)
    _tmp37 = th1 - th2
    _tmp39 = _tmp1 - th1
    _tmp200 = _tmp22*math.cos(_tmp37)
    _tmp201 = _tmp191*math.cos(_tmp39)
    _tmp41 = _tmp200 + _tmp201
    _tmp42 = th1 + th2
    _tmp44 = _tmp1 + th1
    _tmp202 = _tmp22*math.cos(_tmp42)
    _tmp203 = _tmp191*math.cos(_tmp44)
    _tmp46 = _tmp202 + _tmp203
    _tmp47 = _tmp36 * (_k0 + _tmp41 + _tmp46)
    _tmp51 = (theta_r_dot*theta_r_dot)
    _tmp205 = 2.0*th2
    _tmp57 = _tmp205 + 2.0*th3
    _tmp58 = math.sin(_tmp57)
    _tmp184 = _tmp58 * _tmp59 - _k1 * math.cos(_tmp57)
    _tmp206 = _tmp191*_tmp6
    _tmp207 = _tmp0*_tmp204
    _tmp155 = _tmp184 + _tmp206*_tmp207
    _tmp208 = _tmp155*_tmp7
    _tmp209 = _tmp10*_tmp206
    _tmp69 = _tmp208 + _tmp209
    _tmp71 = math.sin(th2)
    _tmp156 = I1_xy*_tmp20 - I1_yz*_tmp71
    _tmp74 = (th2_dot*th2_dot)
    _tmp77 = math.sin(_tmp44)
    _tmp79 = math.sin(_tmp39)
    _tmp157 = _k2 * (_tmp77 + _tmp79)
    _tmp80 = _tmp193*(_tmp157 + _tmp184)
    _tmp81 = _tmp80 - _tmp203
    _tmp83 = _tmp210*math.sin(_tmp205 + th3)
    _tmp211 = _tmp210*math.sin(th3)
    _tmp160 = _tmp211 + _tmp83
    _tmp212 = _tmp160*_tmp193
    _tmp86 = _tmp201 + _tmp212 + _tmp81
    _tmp92 = math.sin(_tmp205)
    _tmp103 = math.sin(_tmp37)
    _tmp105 = math.sin(_tmp42)
    _tmp161 = _k3 * (_tmp105 - _tmp103)
    _tmp162 = 2.0 * _tmp83 - _k4 * math.cos(_tmp205) + _tmp92 * _tmp93
    _tmp106 = _tmp193*(_tmp161 + _tmp162)
    _tmp107 = _tmp106 - _tmp202 + _tmp41 + _tmp81
    _tmp109 = -_tmp15 - _tmp195
    _tmp110 = _tmp0*_tmp142 + _tmp197*_tmp198
    _tmp111 = _tmp110 + _tmp194*_tmp198
    _tmp112 = (theta_l_dot*theta_l_dot)
    _tmp115 = _tmp209 - _tmp208
    _tmp116 = _tmp80 - _tmp201
    _tmp117 = _tmp116 + _tmp203 + _tmp212
    _tmp119 = _tmp106 + _tmp116 - _tmp200 + _tmp46
    _tmp121 = I2_xy*_tmp2 - _tmp190
    _tmp127 = _tmp160 + _tmp184
    _tmp129 = _tmp162 + _tmp184
    _tmp164 = _tmp18 + 2.0*th2_dot*th3_dot
    _tmp213 = 2.0*th1_dot
    _tmp169 = _tmp107*th2_dot - _tmp213*_tmp27 + _tmp86*th3_dot
    _tmp214 = _tmp22*_tmp71
    _tmp176 = _tmp162 + _tmp207*_tmp214
    _tmp177 = _tmp111*_tmp213 + _tmp117*th3_dot + _tmp119*th2_dot
    _tmp189 = theta_l_dot - theta_r_dot
    _tmp215 = (1/2)*_tmp164
    _tmp216 = (1/2)*_tmp29
    _tmp218 = _tmp189*r
    _tmp219 = _tmp217*_tmp218
    _tmp234 = theta_l_dot*theta_r_dot
    _tmp221 = _k5 * _tmp47
    _tmp222 = _tmp156*_tmp193
    _tmp223 = (1/2)*_tmp74
    _tmp224 = _tmp176*_tmp7
    _tmp225 = _tmp10*_tmp214
    _tmp226 = _tmp20*_tmp210*_tmp6
    _tmp227 = _tmp193*_tmp226
    _tmp228 = _k6 * _tmp234
    _tmp229 = _tmp129*th2_dot
    _tmp230 = _tmp184 + 2.0*_tmp226
    _tmp231 = 4.0*_tmp218*th1_dot
    _out_0_0 = r*(_tmp16*_tmp215 - _tmp169*_tmp219 - _tmp216*_tmp27 + _tmp221*(_tmp234 - _tmp51) + _tmp223*(_tmp16 - _tmp197*_tmp199 + _tmp222) + th1_dot*(th2_dot*(_tmp224 + _tmp225 + _tmp69) + th3_dot*(_tmp227 + _tmp69)))
    _out_1_0 = r * (_tmp109 * _tmp215 - _tmp111 * _tmp216 + _tmp177 * _tmp219 + _tmp221 * (_tmp234 - _tmp112) + _tmp223 * (-_tmp110 - _tmp15 - _tmp222) + th1_dot * (th2_dot * (_tmp115 - _tmp224 + _tmp225) + th3_dot * (_tmp115 - _tmp227)))
    _out_2_0 = -_tmp10*_tmp142*_tmp204*_tmp228 - _tmp121*_tmp164 + _tmp217*(2.0*_tmp218*(_tmp127*th3_dot + _tmp229) + _tmp34*(_tmp111*_tmp51 - _tmp112*_tmp27)) + _tmp74*(-_tmp121 - _tmp156) + th1_dot*(-_tmp229 - _tmp230*th3_dot)
    _out_3_0 = _tmp129 * _tmp216 - _tmp164 * _tmp211 - _tmp228 * (_tmp129 + _tmp157 + _tmp161) + _tmp232 * (_tmp34 * (_tmp107 * _tmp112 + _tmp119 * _tmp51) - _tmp129 * _tmp231)
    _out_4_0 = _tmp211 * _tmp74 + _tmp216 * _tmp230 - _tmp228 * (_tmp127 + _tmp157) + _tmp232 * (_tmp34 * (_tmp112 * _tmp86 + _tmp117 * _tmp51) - _tmp127 * _tmp231)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = np.cos(th1)
    _tmp1 = th2 + th3
    _tmp2 = np.cos(_tmp1)
    _tmp6 = np.sin(_tmp1)
    _tmp7 = 1/b
    _tmp10 = np.sin(th1)
    _tmp190 = I2_yz*_tmp6
    _tmp191 = lc2*m2
    _tmp192 = _tmp10*l
    _tmp193 = 2*_tmp7
    _tmp15 = _tmp193 * (_tmp2 * (I2_xy + _tmp191 * _tmp192) - _tmp190)
    _tmp194 = _tmp191*_tmp2
    _tmp195 = _tmp0*_tmp194
    _tmp16 = _tmp15 - _tmp195
    _tmp18 = th3_dot**2
    _tmp20 = np.cos(th2)
    _tmp196 = l1*m2
    _tmp22 = _tmp196 + lc1*m1
    _tmp197 = _tmp20*_tmp22
    _tmp142 = _tmp194 + _tmp197
    _tmp198 = _tmp192*_tmp193
    _tmp199 = _tmp0 - _tmp198
    _tmp27 = _tmp142*_tmp199
    _tmp29 = th1_dot**2
    _tmp34 = r**2
    _tmp36 = 1/b**2
    _tmp37 = th1 - th2
    _tmp39 = _tmp1 - th1
    _tmp200 = _tmp22*np.cos(_tmp37)
    _tmp201 = _tmp191*np.cos(_tmp39)
    _tmp41 = _tmp200 + _tmp201
    _tmp42 = th1 + th2
    _tmp44 = _tmp1 + th1
    _tmp202 = _tmp22*np.cos(_tmp42)
    _tmp203 = _tmp191*np.cos(_tmp44)
    _tmp46 = _tmp202 + _tmp203
    _tmp204 = 2*l
    _tmp47 = _tmp36*(_tmp204*(m1 + m2 + mt) + _tmp41 + _tmp46)
    _tmp51 = theta_r_dot**2
    _tmp205 = 2*th2
    _tmp57 = _tmp205 + 2*th3
    _tmp58 = np.sin(_tmp57)
    _tmp59 = I2_zz - I2_xx + lc2 ** 2 * m2
    _tmp184 = _tmp58 * _tmp59 - 2 * I2_xz * np.cos(_tmp57)
    _tmp206 = _tmp191*_tmp6
    _tmp207 = _tmp0*_tmp204
    _tmp155 = _tmp184 + _tmp206*_tmp207
    _tmp208 = _tmp155*_tmp7
    _tmp209 = _tmp10*_tmp206
    _tmp69 = _tmp208 + _tmp209
    _tmp71 = np.sin(th2)
    _tmp156 = I1_xy*_tmp20 - I1_yz*_tmp71
    _tmp74 = th2_dot**2
    _tmp77 = np.sin(_tmp44)
    _tmp79 = np.sin(_tmp39)
    _tmp157 = _tmp191*l*(_tmp77 + _tmp79)
    _tmp80 = _tmp193*(_tmp157 + _tmp184)
    _tmp81 = _tmp80 - _tmp203
    _tmp210 = _tmp196*lc2
    _tmp83 = _tmp210*np.sin(_tmp205 + th3)
    _tmp211 = _tmp210*np.sin(th3)
    _tmp160 = _tmp211 + _tmp83
    _tmp212 = _tmp160*_tmp193
    _tmp86 = _tmp201 + _tmp212 + _tmp81
    _tmp92 = np.sin(_tmp205)
    _tmp93 = I1_zz - I1_xx + l1 ** 2 * m2 + lc1 ** 2 * m1
    _tmp103 = np.sin(_tmp37)
    _tmp105 = np.sin(_tmp42)
    _tmp161 = _tmp22 * l * (_tmp105 - _tmp103)
    _tmp162 = 2 * _tmp83 - 2 * I1_xz * np.cos(_tmp205) + _tmp92 * _tmp93
    _tmp106 = _tmp193*(_tmp161 + _tmp162)
    _tmp107 = _tmp106 - _tmp202 + _tmp41 + _tmp81
    _tmp109 = -_tmp15 - _tmp195
    _tmp110 = _tmp0*_tmp142 + _tmp197*_tmp198
    _tmp111 = _tmp110 + _tmp194*_tmp198
    _tmp112 = theta_l_dot**2
    _tmp115 = _tmp209 - _tmp208
    _tmp116 = _tmp80 - _tmp201
    _tmp117 = _tmp116 + _tmp203 + _tmp212
    _tmp119 = _tmp106 + _tmp116 - _tmp200 + _tmp46
    _tmp121 = I2_xy*_tmp2 - _tmp190
    _tmp127 = _tmp160 + _tmp184
    _tmp129 = _tmp162 + _tmp184
    _tmp164 = _tmp18 + 2*th2_dot*th3_dot
    _tmp213 = 2*th1_dot
    _tmp169 = _tmp107*th2_dot - _tmp213*_tmp27 + _tmp86*th3_dot
    _tmp214 = _tmp22*_tmp71
    _tmp176 = _tmp162 + _tmp207*_tmp214
    _tmp177 = _tmp111*_tmp213 + _tmp117*th3_dot + _tmp119*th2_dot
    _tmp189 = theta_l_dot - theta_r_dot
    _tmp215 = (1/2)*_tmp164
    _tmp216 = (1/2)*_tmp29
    _tmp217 = (1/2)*_tmp7
    _tmp218 = _tmp189*r
    _tmp219 = _tmp217*_tmp218
    _tmp234 = theta_l_dot*theta_r_dot
    _tmp221 = (1/2)*_tmp34*_tmp47
    _tmp222 = _tmp156*_tmp193
    _tmp223 = (1/2)*_tmp74
    _tmp224 = _tmp176*_tmp7
    _tmp225 = _tmp10*_tmp214
    _tmp226 = _tmp20*_tmp210*_tmp6
    _tmp227 = _tmp193*_tmp226
    _tmp228 = _tmp34 * _tmp36 * _tmp234
    _tmp229 = _tmp129*th2_dot
    _tmp230 = _tmp184 + 2*_tmp226
    _tmp231 = 4*_tmp218*th1_dot
    _tmp232 = (1/4)*_tmp7
    _out_0_0 = r*(_tmp16*_tmp215 - _tmp169*_tmp219 - _tmp216*_tmp27 + _tmp221*(_tmp234 - _tmp51) + _tmp223*(_tmp16 - _tmp197*_tmp199 + _tmp222) + th1_dot*(th2_dot*(_tmp224 + _tmp225 + _tmp69) + th3_dot*(_tmp227 + _tmp69)))
    _out_1_0 = r * (_tmp109 * _tmp215 - _tmp111 * _tmp216 + _tmp177 * _tmp219 + _tmp221 * (_tmp234 - _tmp112) + _tmp223 * (-_tmp110 - _tmp15 - _tmp222) + th1_dot * (th2_dot * (_tmp115 - _tmp224 + _tmp225) + th3_dot * (_tmp115 - _tmp227)))
    _out_2_0 = -_tmp10*_tmp142*_tmp204*_tmp228 - _tmp121*_tmp164 + _tmp217*(2*_tmp218*(_tmp127*th3_dot + _tmp229) + _tmp34*(_tmp111*_tmp51 - _tmp112*_tmp27)) + _tmp74*(-_tmp121 - _tmp156) + th1_dot*(-_tmp229 - _tmp230*th3_dot)
    _out_3_0 = _tmp129 * _tmp216 - _tmp164 * _tmp211 - _tmp228 * (_tmp129 + _tmp157 + _tmp161) + _tmp232 * (_tmp34 * (_tmp107 * _tmp112 + _tmp119 * _tmp51) - _tmp129 * _tmp231)
    _out_4_0 = _tmp211 * _tmp74 + _tmp216 * _tmp230 - _tmp228 * (_tmp127 + _tmp157) + _tmp232 * (_tmp34 * (_tmp112 * _tmp86 + _tmp117 * _tmp51) - _tmp127 * _tmp231)
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("5d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 5). Operations after CSE: 280.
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
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_BIAS_CONSTANTS[0]
        _REDUCED_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, _, I1_xz, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, I2_xz, _, _, lc2, l, b, r, _, = _p
    _tmp78 = (lc2*lc2)
    _tmp105 = _tmp78*m2
    _tmp1 = I2_yy + _tmp105
    _tmp107 = (lc1*lc1)*m1
    _tmp17 = _tmp107 + (l1*l1)*m2
    _tmp22 = 1.0/b
    _tmp109 = lc2*m2
    _tmp110 = 2.0*_tmp22
    _tmp112 = l1*m2
    _tmp31 = _tmp112 + lc1*m1
    _tmp37 = I2_zz + _tmp105
    _k0 = _tmp37 - I2_xx
    _tmp39 = I1_zz + _tmp17
    _k1 = _tmp39 - I1_xx
    _tmp89 = I1_xx + I2_xx + 2.0*It_zz
    _tmp43 = _tmp37 + _tmp39 + _tmp89
    _tmp115 = _tmp112*lc2
    _k2 = 2.0 * I1_xz
    _k3 = 2.0 * I2_xz
    _tmp65 = (r*r)
    _tmp66 = 1.0/(b*b)
    _tmp98 = m1 + m2 + mt
    _k4 = 2.0 * _tmp66
    _k5 = 2.0 * I0_zz + I1_zz + I2_zz + _tmp107 + _tmp89
    _k6 = 2.0 * l
    _k7 = _tmp98 * l
    _tmp99 = _tmp98 + m0
    _k8 = 1 / 2 * _tmp1
    _k9 = 1 / 8 * _tmp65
    _k10 = 1 / 4 * r
    _k11 = 4.0 * _tmp115
    _k12 = I1_yy + _tmp1 + _tmp17
    return (_tmp78, _tmp105, _tmp1, _tmp107, _tmp17, _tmp22, _tmp109, _tmp110, _tmp112, _tmp31, _tmp37, _k0, _tmp39, _k1, _tmp89, _tmp43, _tmp115, _k2, _k3, _tmp65, _tmp66, _tmp98, _k4, _k5, _k6, _k7, _tmp99, _k8, _k9, _k10, _k11, _k12,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, _, I1_yz, l1, _, m2, _, _, _, I2_xy, _, I2_yz, _, lc2, l, _, _, _, = _p
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _tmp78, _tmp105, _tmp1, _tmp107, _tmp17, _tmp22, _tmp109, _tmp110, _tmp112, _tmp31, _tmp37, _k0, _tmp39, _k1, _tmp89, _tmp43, _tmp115, _k2, _k3, _tmp65, _tmp66, _tmp98, _k4, _k5, _k6, _k7, _tmp99, _k8, _k9, _k10, _k11, _k12, = _c[1]
    _tmp5 = th2 + th3
    _tmp6 = math.sin(_tmp5)
    _tmp8 = math.cos(_tmp5)
    _tmp106 = I2_yz*_tmp8
    _tmp10 = I2_xy*_tmp6 + _tmp106
    _tmp11 = math.sin(th2)
    _tmp13 = math.cos(th2)
    _tmp18 = math.cos(th1)
    _tmp108 = l*math.sin(th1)
    _tmp25 = _tmp110*(_tmp106 + _tmp6*(I2_xy + _tmp108*_tmp109))
    _tmp111 = _tmp109*_tmp18*_tmp6
    _tmp26 = _tmp111 + _tmp25
    _tmp29 = _tmp25 - _tmp111
    _tmp113 = I1_yz*_tmp13
    _tmp34 = _tmp110*(_tmp11*(I1_xy + _tmp108*_tmp31) + _tmp113)
    _tmp114 = 2.0*th2
    _tmp36 = _tmp114 + 2.0*th3
    _tmp38 = _k0 * math.cos(_tmp36)
    _tmp40 = _k1 * math.cos(_tmp114)
    _tmp44 = th1 + th2
    _tmp46 = th1 - th2
    _tmp48 = _tmp5 + th1
    _tmp50 = _tmp5 - th1
    _tmp53 = math.cos(_tmp44)
    _tmp56 = math.cos(_tmp46)
    _tmp57 = math.cos(_tmp48)
    _tmp60 = math.cos(_tmp50)
    _tmp61 = _tmp115*math.cos(_tmp114 + th3)
    _tmp95 = _tmp109*(_tmp57 + _tmp60) + _tmp31*(_tmp53 + _tmp56)
    _tmp96 = _k2 * math.sin(_tmp114) + _k3 * math.sin(_tmp36) + _tmp38 + _tmp40
    _tmp97 = _tmp43 + _tmp96
    _tmp116 = 2.0*_tmp61
    _tmp117 = lc2*math.cos(th3)
    _tmp118 = 2.0*_tmp117
    _tmp119 = _tmp112*_tmp118
    _tmp62 = _tmp110*(_tmp116 + _tmp119 + _tmp95*l + _tmp97)
    _tmp72 = _k4 * (_k5 + _tmp116 + _tmp96 + _k6 * (_tmp95 + _k7) + m2 * (_tmp78 + l1 * (_tmp118 + l1)))
    _tmp77 = _tmp72 + _tmp99
    _tmp101 = _tmp31*(math.sin(_tmp44) + math.sin(_tmp46))
    _tmp102 = math.sin(_tmp48) - math.sin(_tmp50)
    _tmp120 = _tmp101 + _tmp102*_tmp109
    _tmp121 = 2.0*th3_dot
    _tmp122 = _tmp11*_tmp18*_tmp31
    _tmp123 = 2.0*th2_dot
    _tmp124 = _tmp110*_tmp120
    _out_0_0 = _k8 * (th3_dot * th3_dot) + _k9 * (theta_l_dot * (theta_l_dot * (_tmp124 + _tmp77) - 2.0 * theta_r_dot * (_tmp72 - _tmp99)) + theta_r_dot * theta_r_dot * (_tmp77 - _tmp124)) + _k10 * (theta_l_dot * (_tmp121 * _tmp29 + _tmp123 * (_tmp29 - _tmp122 + _tmp34) - th1_dot * (_tmp120 + _tmp62)) + theta_r_dot * (-_tmp121 * _tmp26 - _tmp123 * (_tmp122 + _tmp26 + _tmp34) + th1_dot * (_tmp62 - _tmp120))) + 1 / 4 * th1_dot * (th1_dot * (_k11 * _tmp13 * _tmp8 + _tmp97) - 4.0 * _tmp10 * th3_dot - 4.0 * th2_dot * (I1_xy * _tmp11 + _tmp10 + _tmp113)) + 1 / 2 * th2_dot * (_tmp121 * (_tmp1 + _tmp112 * _tmp117) + th2_dot * (_k12 + _tmp119))
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp78 = lc2**2
    _tmp105 = _tmp78*m2
    _tmp1 = I2_yy + _tmp105
    _tmp5 = th2 + th3
    _tmp6 = np.sin(_tmp5)
    _tmp8 = np.cos(_tmp5)
    _tmp106 = I2_yz*_tmp8
    _tmp10 = I2_xy*_tmp6 + _tmp106
    _tmp11 = np.sin(th2)
    _tmp13 = np.cos(th2)
    _tmp107 = lc1**2*m1
    _tmp17 = _tmp107 + l1**2*m2
    _tmp18 = np.cos(th1)
    _tmp22 = 1/b
    _tmp108 = l*np.sin(th1)
    _tmp109 = lc2*m2
    _tmp110 = 2*_tmp22
    _tmp25 = _tmp110*(_tmp106 + _tmp6*(I2_xy + _tmp108*_tmp109))
    _tmp111 = _tmp109*_tmp18*_tmp6
    _tmp26 = _tmp111 + _tmp25
    _tmp29 = _tmp25 - _tmp111
    _tmp112 = l1*m2
    _tmp31 = _tmp112 + lc1*m1
    _tmp113 = I1_yz*_tmp13
    _tmp34 = _tmp110*(_tmp11*(I1_xy + _tmp108*_tmp31) + _tmp113)
    _tmp114 = 2*th2
    _tmp36 = _tmp114 + 2*th3
    _tmp37 = I2_zz + _tmp105
    _tmp38 = (_tmp37 - I2_xx) * np.cos(_tmp36)
    _tmp39 = I1_zz + _tmp17
    _tmp40 = (_tmp39 - I1_xx) * np.cos(_tmp114)
    _tmp89 = I1_xx + I2_xx + 2*It_zz
    _tmp43 = _tmp37 + _tmp39 + _tmp89
    _tmp44 = th1 + th2
    _tmp46 = th1 - th2
    _tmp48 = _tmp5 + th1
    _tmp50 = _tmp5 - th1
    _tmp53 = np.cos(_tmp44)
    _tmp56 = np.cos(_tmp46)
    _tmp57 = np.cos(_tmp48)
    _tmp60 = np.cos(_tmp50)
    _tmp115 = _tmp112*lc2
    _tmp61 = _tmp115*np.cos(_tmp114 + th3)
    _tmp95 = _tmp109*(_tmp57 + _tmp60) + _tmp31*(_tmp53 + _tmp56)
    _tmp96 = 2*I1_xz*np.sin(_tmp114) + 2*I2_xz*np.sin(_tmp36) + _tmp38 + _tmp40
    _tmp97 = _tmp43 + _tmp96
    _tmp116 = 2*_tmp61
    _tmp117 = lc2*np.cos(th3)
    _tmp118 = 2*_tmp117
    _tmp119 = _tmp112*_tmp118
    _tmp62 = _tmp110*(_tmp116 + _tmp119 + _tmp95*l + _tmp97)
    _tmp65 = r**2
    _tmp66 = 1/b**2
    _tmp98 = m1 + m2 + mt
    _tmp72 = 2 * _tmp66 * (2 * I0_zz + I1_zz + I2_zz + _tmp107 + _tmp89 + _tmp116 + _tmp96 + 2 * l * (_tmp95 + _tmp98 * l) + m2 * (_tmp78 + l1 * (_tmp118 + l1)))
    _tmp99 = _tmp98 + m0
    _tmp77 = _tmp72 + _tmp99
    _tmp101 = _tmp31*(np.sin(_tmp44) + np.sin(_tmp46))
    _tmp102 = np.sin(_tmp48) - np.sin(_tmp50)
    _tmp120 = _tmp101 + _tmp102*_tmp109
    _tmp121 = 2*th3_dot
    _tmp122 = _tmp11*_tmp18*_tmp31
    _tmp123 = 2*th2_dot
    _tmp124 = _tmp110*_tmp120
    _out_0_0 = 1 / 2 * _tmp1 * th3_dot ** 2 + 1 / 8 * _tmp65 * (theta_l_dot * (theta_l_dot * (_tmp124 + _tmp77) - 2 * theta_r_dot * (_tmp72 - _tmp99)) + theta_r_dot ** 2 * (_tmp77 - _tmp124)) + 1 / 4 * r * (theta_l_dot * (_tmp121 * _tmp29 + _tmp123 * (_tmp29 - _tmp122 + _tmp34) - th1_dot * (_tmp120 + _tmp62)) + theta_r_dot * (-_tmp121 * _tmp26 - _tmp123 * (_tmp122 + _tmp26 + _tmp34) + th1_dot * (_tmp62 - _tmp120))) + 1 / 4 * th1_dot * (th1_dot * (4 * _tmp115 * _tmp13 * _tmp8 + _tmp97) - 4 * _tmp10 * th3_dot - 4 * th2_dot * (I1_xy * _tmp11 + _tmp10 + _tmp113)) + 1 / 2 * th2_dot * (_tmp121 * (_tmp1 + _tmp112 * _tmp117) + th2_dot * (I1_yy + _tmp1 + _tmp17 + _tmp119))
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 200.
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
    m0, _, _, I0_zz, _, mt, _, _, _, _, _, m1, _, I1_yy, _, _, _, _, l1, lc1, m2, _, I2_yy, I2_zz, _, _, _, _, lc2, l, b, r, _, = _p
    _tmp37 = (l*l)
    _tmp50 = 1.0/b
    _tmp157 = _tmp50*r
    _tmp113 = (r*r)
    _tmp56 = 1.0/(b*b)
    _tmp92 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt
    _tmp159 = l1*m2
    _k0 = lc1 * lc1 * m1
    _tmp160 = (lc2*lc2)*m2
    _cr1 = I2_yy + _tmp160
    _cr2 = I2_zz + _tmp160
    _k1 = lc1 * m1
    _tmp163 = lc2*m2
    _k2 = _tmp159 * lc2
    _k3 = I1_yy + _cr1
    _tmp166 = l*m0
    _tmp168 = 2.0*_tmp50*l
    _tmp170 = (1/2)*r
    _k4 = -_tmp170
    _tmp171 = (1/2)*_tmp113*_tmp50
    _k5 = I0_zz + _tmp37 * m0
    _k6 = _tmp37 * (m0 + m1 + m2 + mt)
    _k7 = _tmp50 * r
    _k8 = _tmp113 * _tmp56 * l
    _k9 = 2.0 * _tmp157
    return (_tmp37, _tmp50, _tmp157, _tmp113, _tmp56, _tmp92, _tmp159, _k0, _tmp160, _cr1, _cr2, _k1, _tmp163, _k2, _k3, _tmp166, _tmp168, _tmp170, _k4, _tmp171, _k5, _k6, _k7, _k8, _k9,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, _, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, g, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp37, _tmp50, _tmp157, _tmp113, _tmp56, _tmp92, _tmp159, _k0, _tmp160, _cr1, _cr2, _k1, _tmp163, _k2, _k3, _tmp166, _tmp168, _tmp170, _k4, _tmp171, _k5, _k6, _k7, _k8, _k9, = _c[1]
    _tmp1 = math.cos(th3)
    _tmp3 = math.sin(th3)
    _tmp156 = I2_xz*_tmp3
    _tmp6 = I2_xx*_tmp1 - _tmp156
    _tmp9 = I2_xy*_tmp1 - I2_yz*_tmp3
    _tmp11 = I2_xy*_tmp3 + I2_yz*_tmp1
    _tmp12 = math.cos(th2)
    _tmp13 = math.sin(th2)
    _tmp25 = math.cos(th1)
    _tmp27 = math.sin(th1)
    _tmp40 = math.cos(phi)
    _tmp41 = math.sin(phi)
    _tmp52 = _tmp157 * (theta_r_dot - theta_l_dot)
    _tmp53 = (theta_l_dot*theta_l_dot)
    _tmp54 = (theta_r_dot*theta_r_dot)
    _tmp62 = (th2_dot*th2_dot)
    _tmp158 = _tmp1*lc2
    _tmp10 = _tmp159 * (2.0 * _tmp158 + l1) + _k0
    _tmp161 = I2_xz*_tmp1
    _tmp8 = _tmp161 - _cr2 * _tmp3
    _cr3 = _k1 + m2 * (_tmp158 + l1)
    _tmp162 = _tmp13*_tmp3
    _tmp14 = _cr3*_tmp12 - _tmp162*_tmp163
    _tmp164 = _tmp12*_tmp3
    _tmp18 = _cr3*_tmp13 + _tmp163*_tmp164
    _cr5 = I1_xx + _tmp1*_tmp6 - _tmp3*_tmp8
    _cr6 = I1_xy + _tmp9
    _cr7 = I1_xz + _tmp1 * _tmp8 + _tmp3 * (_tmp6 - _k2)
    _cr8 = _k3 + _tmp10
    _cr9 = I1_yz + _tmp11
    _tmp24 = _cr6*_tmp13 + _cr9*_tmp12
    _cr10 = I1_zz + _tmp1*(_cr2*_tmp1 + _tmp156) + _tmp10 + _tmp3*(I2_xx*_tmp3 + _tmp161)
    _cr18 = It_zz + _tmp12*(_cr10*_tmp12 + _cr7*_tmp13) + _tmp13*(_cr5*_tmp13 + _cr7*_tmp12)
    _tmp165 = _tmp14*_tmp25
    _cr19 = _tmp165 - _tmp166
    _tmp167 = _tmp14*_tmp27
    _tmp169 = _cr19*_tmp168
    _tmp86 = _k4 * (_tmp167 + _tmp169)
    _tmp95 = _tmp171 * (_tmp169 - _tmp167)
    _cr27 = _k5 + _cr18
    _tmp128 = _tmp56 * (_cr27 + _k6)
    _tmp94 = _tmp113*(_tmp128 + _tmp92)
    _tmp96 = _k7 * _tmp86 - _tmp113 * (_tmp128 - _tmp92) - _tmp95
    _cr39 = _cr1 + _tmp158*_tmp159
    _tmp129 = _tmp1*_tmp13 + _tmp164
    _cr45 = _tmp11*_tmp12 + _tmp13*_tmp9
    _tmp172 = _tmp27*l
    _tmp173 = _tmp129*_tmp163
    _tmp103 = _tmp157*(_cr45 + _tmp172*_tmp173)
    _tmp174 = _tmp170*_tmp25
    _tmp175 = _tmp173*_tmp174
    _tmp104 = _tmp103 - _tmp175
    _tmp107 = -_tmp103 - _tmp175
    _tmp100 = _tmp157*(_tmp172*_tmp18 + _tmp24)
    _tmp176 = _tmp174*_tmp18
    _tmp101 = _tmp100 - _tmp176
    _tmp106 = -_tmp100 - _tmp176
    _tmp97 = _tmp157*(_cr18 + _tmp165*l)
    _tmp177 = _tmp167*_tmp170
    _tmp98 = -_tmp177 - _tmp97
    _tmp105 = _tmp97 - _tmp177
    _ne1 = _k8 * (-_tmp53 - _tmp54 + 2.0 * theta_l_dot * theta_r_dot)
    _ne2 = _tmp171 * (_tmp54 - _tmp53)
    _ne3 = m0*(_ne1 + (_tmp52*_tmp52)*l)
    _ne8 = _tmp52 + th1_dot
    _ne9 = _ne1*_tmp25 + _ne2*_tmp27
    _ne10 = _ne2 * _tmp25 - _ne1 * _tmp27
    _tmp64 = _ne8 * (I1_xy * _tmp13 + I1_yz * _tmp12) - I1_yy * th2_dot
    _tmp178 = I1_yz*th2_dot
    _tmp179 = I1_xz*_tmp13
    _tmp65 = _ne8*(I1_zz*_tmp12 + _tmp179) - _tmp178
    _tmp180 = I1_xy*th2_dot
    _tmp181 = I1_xz*_tmp12
    _tmp66 = _ne8*(I1_xx*_tmp13 + _tmp181) - _tmp180
    _tmp140 = _ne8*(_tmp1*_tmp12 - _tmp162)
    _ne18 = _ne9*_tmp12 + _tmp13*g
    _ne19 = _tmp12 * g - _ne9 * _tmp13
    _tmp141 = (_ne8*_ne8)
    _tmp142 = (_tmp12*_tmp12)*_tmp141 + _tmp62
    _ne20 = m1*(_ne18 - _tmp142*lc1)
    _tmp182 = _tmp13*lc1
    _tmp183 = 2.0*_ne8*th2_dot
    _ne21 = m1*(_ne10 - _tmp182*_tmp183)
    _tmp184 = _tmp12*_tmp141
    _ne22 = m1*(_ne19 + _tmp182*_tmp184)
    _ne23 = _ne8*(_tmp12*(I1_xx*th2_dot - _tmp64) - _tmp179*th2_dot) - _tmp65*th2_dot
    _ne24 = _ne8 * (_tmp12 * (_tmp180 + _tmp66) - _tmp13 * (_tmp178 + _tmp65)) - _ne22 * lc1
    _ne25 = _ne21 * lc1 + _ne8 * (_tmp13 * (_tmp64 - I1_zz * th2_dot) + _tmp181 * th2_dot) + _tmp66 * th2_dot
    _ne26 = _ne18 - _tmp142*l1
    _tmp186 = _tmp13*l1
    _ne27 = _ne10 - _tmp183*_tmp186
    _ne28 = _ne19 + _tmp184*_tmp186
    _tmp155 = th2_dot + th3_dot
    _tmp187 = I2_yz*_tmp155
    _tmp188 = _ne8*_tmp129
    _tmp189 = I2_xz*_tmp188
    _tmp71 = I2_zz*_tmp140 - _tmp187 + _tmp189
    _tmp72 = I2_xy*_tmp188 - I2_yy*_tmp155 + I2_yz*_tmp140
    _tmp190 = I2_xz*_tmp140
    _tmp191 = I2_xy*_tmp155
    _tmp73 = I2_xx*_tmp188 + _tmp190 - _tmp191
    _ne34 = _ne26*_tmp1 + _ne28*_tmp3
    _ne35 = _ne28 * _tmp1 - _ne26 * _tmp3
    _ne36 = m2*(_ne34 - lc2*((_tmp140*_tmp140) + (_tmp155*_tmp155)))
    _tmp192 = _tmp188*lc2
    _ne37 = m2*(_ne27 - 2.0*_tmp155*_tmp192)
    _ne38 = m2*(_ne35 + _tmp140*_tmp192)
    _tmp74 = _ne36*_tmp3 + _ne38*_tmp1
    _ne39 = _tmp155 * (I2_xx * _tmp140 - _tmp189 - _tmp71) - _tmp140 * _tmp72
    _ne40 = _tmp140 * (_tmp191 + _tmp73) - _ne38 * lc2 - _tmp188 * (_tmp187 + _tmp71)
    _ne41 = _ne37 * lc2 + _tmp155 * (_tmp190 - I2_zz * _tmp188 + _tmp73) + _tmp188 * _tmp72
    _ne42 = _ne20 + _ne36*_tmp1 - _ne38*_tmp3
    _ne43 = _ne21 + _ne37
    _ne44 = _ne22 + _tmp74
    _tmp75 = _ne42*_tmp12 - _ne44*_tmp13
    _ne45 = _ne23 + _ne39*_tmp1 - _ne41*_tmp3
    _ne46 = _ne24 + _ne40 - _tmp74*l1
    _ne47 = _ne25 + _ne37*l1 + _ne39*_tmp3 + _ne41*_tmp1
    _ne48 = _ne9*mt + _tmp75
    _ne49 = _ne10*mt + _ne43
    _tmp76 = _ne48*_tmp25 - _ne49*_tmp27
    _tmp77 = _ne48*_tmp27 + _ne49*_tmp25
    _ne53 = _ne45*_tmp13 + _ne47*_tmp12
    _ne54 = _ne3 + _tmp76
    _ne55 = _ne2*m0 + _tmp77
    _ne59 = _ne53 - _ne2 * _tmp166
    _tmp110 = _tmp157*(_ne55*l + _ne59)
    _tmp193 = _tmp168*_tmp41
    _tmp194 = _tmp168*_tmp40
    _tmp197 = _ne54*_tmp170
    _qdot_0_0 = _tmp170 * (theta_l_dot * (_tmp193 + _tmp40) + theta_r_dot * (_tmp40 - _tmp193))
    _qdot_1_0 = _tmp170 * (theta_l_dot * (_tmp41 - _tmp194) + theta_r_dot * (_tmp194 + _tmp41))
    _Mr_0_0 = _tmp94 - _k9 * _tmp86
    _Mr_1_1 = _tmp94 + 2.0*_tmp95
    _Mr_3_2 = -_tmp24
    _Mr_4_2 = -_cr45
    _Vr_0_0 = _tmp197 - _tmp110
    _Vr_1_0 = _tmp110 + _tmp197
    _Vr_3_0 = -_ne46
    _Vr_4_0 = -_ne40
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _ne53
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _rhs_4_0 = _tau[4] - _Vr_4_0
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp96*_id0
    _l2_0 = _tmp98*_id0
    _l3_0 = _tmp101*_id0
    _l4_0 = _tmp104*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp96
    _id1 = 1.0/_d1
    _w2_1 = _tmp105 - _l2_0*_tmp96
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp106 - _l3_0*_tmp96
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp107 - _l4_0*_tmp96
    _l4_1 = _w4_1*_id1
    _d2 = _cr18 - _l2_0*_tmp98 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp98 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _Mr_4_2 - _l4_0*_tmp98 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _d3 = _cr8 - _l3_0*_tmp101 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _cr39 - _l4_0*_tmp101 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _d4 = _cr1 - _l4_0*_tmp104 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _y4_0 = _rhs_4_0 - _l4_0*_rhs_0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _z4_0 = _y4_0*_id4
    _etad_3_0 = _z3_0 - _l4_3*_z4_0
    _etad_2_0 = _z2_0 - _l3_2*_etad_3_0 - _l4_2*_z4_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_etad_3_0 - _l4_1*_z4_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_etad_3_0 - _l4_0*_z4_0
    return [_qdot_0_0, _qdot_1_0, _tmp52, th1_dot, th2_dot, th3_dot, _etad_0_0, _etad_1_0, _etad_2_0, _etad_3_0, _z4_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp1 = np.cos(th3)
    _tmp3 = np.sin(th3)
    _tmp156 = I2_xz*_tmp3
    _tmp6 = I2_xx*_tmp1 - _tmp156
    _tmp9 = I2_xy*_tmp1 - I2_yz*_tmp3
    _tmp11 = I2_xy*_tmp3 + I2_yz*_tmp1
    _tmp12 = np.cos(th2)
    _tmp13 = np.sin(th2)
    _tmp25 = np.cos(th1)
    _tmp27 = np.sin(th1)
    _tmp37 = l**2
    _tmp40 = np.cos(phi)
    _tmp41 = np.sin(phi)
    _tmp50 = 1/b
    _tmp157 = _tmp50*r
    _tmp52 = _tmp157 * (theta_r_dot - theta_l_dot)
    _tmp53 = theta_l_dot**2
    _tmp54 = theta_r_dot**2
    _tmp113 = r**2
    _tmp56 = 1/b**2
    _tmp62 = th2_dot**2
    _tmp92 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt
    _tmp158 = _tmp1*lc2
    _tmp159 = l1*m2
    _tmp10 = _tmp159*(2*_tmp158 + l1) + lc1**2*m1
    _tmp160 = lc2**2*m2
    _cr1 = I2_yy + _tmp160
    _cr2 = I2_zz + _tmp160
    _tmp161 = I2_xz*_tmp1
    _tmp8 = _tmp161 - _cr2 * _tmp3
    _cr3 = lc1*m1 + m2*(_tmp158 + l1)
    _tmp162 = _tmp13*_tmp3
    _tmp163 = lc2*m2
    _tmp14 = _cr3*_tmp12 - _tmp162*_tmp163
    _tmp164 = _tmp12*_tmp3
    _tmp18 = _cr3*_tmp13 + _tmp163*_tmp164
    _cr5 = I1_xx + _tmp1*_tmp6 - _tmp3*_tmp8
    _cr6 = I1_xy + _tmp9
    _cr7 = I1_xz + _tmp1 * _tmp8 + _tmp3 * (_tmp6 - _tmp159 * lc2)
    _cr8 = I1_yy + _cr1 + _tmp10
    _cr9 = I1_yz + _tmp11
    _tmp24 = _cr6*_tmp13 + _cr9*_tmp12
    _cr10 = I1_zz + _tmp1*(_cr2*_tmp1 + _tmp156) + _tmp10 + _tmp3*(I2_xx*_tmp3 + _tmp161)
    _cr18 = It_zz + _tmp12*(_cr10*_tmp12 + _cr7*_tmp13) + _tmp13*(_cr5*_tmp13 + _cr7*_tmp12)
    _tmp165 = _tmp14*_tmp25
    _tmp166 = l*m0
    _cr19 = _tmp165 - _tmp166
    _tmp167 = _tmp14*_tmp27
    _tmp168 = 2*_tmp50*l
    _tmp169 = _cr19*_tmp168
    _tmp170 = (1/2)*r
    _tmp86 = -_tmp170*(_tmp167 + _tmp169)
    _tmp171 = (1/2)*_tmp113*_tmp50
    _tmp95 = _tmp171 * (_tmp169 - _tmp167)
    _cr27 = I0_zz + _tmp37 * m0 + _cr18
    _tmp128 = _tmp56*(_cr27 + _tmp37*(m0 + m1 + m2 + mt))
    _tmp94 = _tmp113*(_tmp128 + _tmp92)
    _tmp96 = _tmp50 * r * _tmp86 - _tmp113 * (_tmp128 - _tmp92) - _tmp95
    _cr39 = _cr1 + _tmp158*_tmp159
    _tmp129 = _tmp1*_tmp13 + _tmp164
    _cr45 = _tmp11*_tmp12 + _tmp13*_tmp9
    _tmp172 = _tmp27*l
    _tmp173 = _tmp129*_tmp163
    _tmp103 = _tmp157*(_cr45 + _tmp172*_tmp173)
    _tmp174 = _tmp170*_tmp25
    _tmp175 = _tmp173*_tmp174
    _tmp104 = _tmp103 - _tmp175
    _tmp107 = -_tmp103 - _tmp175
    _tmp100 = _tmp157*(_tmp172*_tmp18 + _tmp24)
    _tmp176 = _tmp174*_tmp18
    _tmp101 = _tmp100 - _tmp176
    _tmp106 = -_tmp100 - _tmp176
    _tmp97 = _tmp157*(_cr18 + _tmp165*l)
    _tmp177 = _tmp167*_tmp170
    _tmp98 = -_tmp177 - _tmp97
    _tmp105 = _tmp97 - _tmp177
    _ne1 = _tmp113*_tmp56*l*(-_tmp53 - _tmp54 + 2*theta_l_dot*theta_r_dot)
    _ne2 = _tmp171 * (_tmp54 - _tmp53)
    _ne3 = m0*(_ne1 + _tmp52**2*l)
    _ne8 = _tmp52 + th1_dot
    _ne9 = _ne1*_tmp25 + _ne2*_tmp27
    _ne10 = _ne2 * _tmp25 - _ne1 * _tmp27
    _tmp64 = _ne8 * (I1_xy * _tmp13 + I1_yz * _tmp12) - I1_yy * th2_dot
    _tmp178 = I1_yz*th2_dot
    _tmp179 = I1_xz*_tmp13
    _tmp65 = _ne8*(I1_zz*_tmp12 + _tmp179) - _tmp178
    _tmp180 = I1_xy*th2_dot
    _tmp181 = I1_xz*_tmp12
    _tmp66 = _ne8*(I1_xx*_tmp13 + _tmp181) - _tmp180
    _tmp140 = _ne8*(_tmp1*_tmp12 - _tmp162)
    _ne18 = _ne9*_tmp12 + _tmp13*g
    _ne19 = _tmp12 * g - _ne9 * _tmp13
    _tmp141 = _ne8**2
    _tmp142 = _tmp12**2*_tmp141 + _tmp62
    _ne20 = m1*(_ne18 - _tmp142*lc1)
    _tmp182 = _tmp13*lc1
    _tmp183 = 2*_ne8*th2_dot
    _ne21 = m1*(_ne10 - _tmp182*_tmp183)
    _tmp184 = _tmp12*_tmp141
    _ne22 = m1*(_ne19 + _tmp182*_tmp184)
    _ne23 = _ne8*(_tmp12*(I1_xx*th2_dot - _tmp64) - _tmp179*th2_dot) - _tmp65*th2_dot
    _ne24 = _ne8 * (_tmp12 * (_tmp180 + _tmp66) - _tmp13 * (_tmp178 + _tmp65)) - _ne22 * lc1
    _ne25 = _ne21 * lc1 + _ne8 * (_tmp13 * (_tmp64 - I1_zz * th2_dot) + _tmp181 * th2_dot) + _tmp66 * th2_dot
    _ne26 = _ne18 - _tmp142*l1
    _tmp186 = _tmp13*l1
    _ne27 = _ne10 - _tmp183*_tmp186
    _ne28 = _ne19 + _tmp184*_tmp186
    _tmp155 = th2_dot + th3_dot
    _tmp187 = I2_yz*_tmp155
    _tmp188 = _ne8*_tmp129
    _tmp189 = I2_xz*_tmp188
    _tmp71 = I2_zz*_tmp140 - _tmp187 + _tmp189
    _tmp72 = I2_xy*_tmp188 - I2_yy*_tmp155 + I2_yz*_tmp140
    _tmp190 = I2_xz*_tmp140
    _tmp191 = I2_xy*_tmp155
    _tmp73 = I2_xx*_tmp188 + _tmp190 - _tmp191
    _ne34 = _ne26*_tmp1 + _ne28*_tmp3
    _ne35 = _ne28 * _tmp1 - _ne26 * _tmp3
    _ne36 = m2*(_ne34 - lc2*(_tmp140**2 + _tmp155**2))
    _tmp192 = _tmp188*lc2
    _ne37 = m2*(_ne27 - 2*_tmp155*_tmp192)
    _ne38 = m2*(_ne35 + _tmp140*_tmp192)
    _tmp74 = _ne36*_tmp3 + _ne38*_tmp1
    _ne39 = _tmp155 * (I2_xx * _tmp140 - _tmp189 - _tmp71) - _tmp140 * _tmp72
    _ne40 = _tmp140 * (_tmp191 + _tmp73) - _ne38 * lc2 - _tmp188 * (_tmp187 + _tmp71)
    _ne41 = _ne37 * lc2 + _tmp155 * (_tmp190 - I2_zz * _tmp188 + _tmp73) + _tmp188 * _tmp72
    _ne42 = _ne20 + _ne36*_tmp1 - _ne38*_tmp3
    _ne43 = _ne21 + _ne37
    _ne44 = _ne22 + _tmp74
    _tmp75 = _ne42*_tmp12 - _ne44*_tmp13
    _ne45 = _ne23 + _ne39*_tmp1 - _ne41*_tmp3
    _ne46 = _ne24 + _ne40 - _tmp74*l1
    _ne47 = _ne25 + _ne37*l1 + _ne39*_tmp3 + _ne41*_tmp1
    _ne48 = _ne9*mt + _tmp75
    _ne49 = _ne10*mt + _ne43
    _tmp76 = _ne48*_tmp25 - _ne49*_tmp27
    _tmp77 = _ne48*_tmp27 + _ne49*_tmp25
    _ne53 = _ne45*_tmp13 + _ne47*_tmp12
    _ne54 = _ne3 + _tmp76
    _ne55 = _ne2*m0 + _tmp77
    _ne59 = _ne53 - _ne2 * _tmp166
    _tmp110 = _tmp157*(_ne55*l + _ne59)
    _tmp193 = _tmp168*_tmp41
    _tmp194 = _tmp168*_tmp40
    _tmp197 = _ne54*_tmp170
    _qdot_0_0 = _tmp170 * (theta_l_dot * (_tmp193 + _tmp40) + theta_r_dot * (_tmp40 - _tmp193))
    _qdot_1_0 = _tmp170 * (theta_l_dot * (_tmp41 - _tmp194) + theta_r_dot * (_tmp194 + _tmp41))
    _Mr_0_0 = _tmp94 - 2 * _tmp157 * _tmp86
    _Mr_1_1 = _tmp94 + 2*_tmp95
    _Mr_3_2 = -_tmp24
    _Mr_4_2 = -_cr45
    _Vr_0_0 = _tmp197 - _tmp110
    _Vr_1_0 = _tmp110 + _tmp197
    _Vr_3_0 = -_ne46
    _Vr_4_0 = -_ne40
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _ne53
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _rhs_4_0 = _tau[4] - _Vr_4_0
    _id0 = 1.0/_Mr_0_0
    _l1_0 = _tmp96*_id0
    _l2_0 = _tmp98*_id0
    _l3_0 = _tmp101*_id0
    _l4_0 = _tmp104*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp96
    _id1 = 1.0/_d1
    _w2_1 = _tmp105 - _l2_0*_tmp96
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp106 - _l3_0*_tmp96
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp107 - _l4_0*_tmp96
    _l4_1 = _w4_1*_id1
    _d2 = _cr18 - _l2_0*_tmp98 - _l2_1*_w2_1
    _id2 = 1.0/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp98 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _Mr_4_2 - _l4_0*_tmp98 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _d3 = _cr8 - _l3_0*_tmp101 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1.0/_d3
    _w4_3 = _cr39 - _l4_0*_tmp101 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _d4 = _cr1 - _l4_0*_tmp104 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1.0/_d4
    _y1_0 = _rhs_1_0 - _l1_0*_rhs_0_0
    _y2_0 = _rhs_2_0 - _l2_0*_rhs_0_0 - _l2_1*_y1_0
    _y3_0 = _rhs_3_0 - _l3_0*_rhs_0_0 - _l3_1*_y1_0 - _l3_2*_y2_0
    _y4_0 = _rhs_4_0 - _l4_0*_rhs_0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0
    _z0_0 = _rhs_0_0*_id0
    _z1_0 = _y1_0*_id1
    _z2_0 = _y2_0*_id2
    _z3_0 = _y3_0*_id3
    _z4_0 = _y4_0*_id4
    _etad_3_0 = _z3_0 - _l4_3*_z4_0
    _etad_2_0 = _z2_0 - _l3_2*_etad_3_0 - _l4_2*_z4_0
    _etad_1_0 = _z1_0 - _l2_1*_etad_2_0 - _l3_1*_etad_3_0 - _l4_1*_z4_0
    _etad_0_0 = _z0_0 - _l1_0*_etad_1_0 - _l2_0*_etad_2_0 - _l3_0*_etad_3_0 - _l4_0*_z4_0
    return [_qdot_0_0, _qdot_1_0, _tmp52, th1_dot, th2_dot, th3_dot, _etad_0_0, _etad_1_0, _etad_2_0, _etad_3_0, _z4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("11d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 11). Operations after CSE: 391.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (11,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (11,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((11,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, I2_xz, _, _, lc2, l, b, r, _, = _p
    _tmp193 = l1*m2
    _tmp3 = _tmp193 + lc1*m1
    _tmp6 = (r*r)
    _tmp7 = 1.0/b
    _tmp16 = 1.0/(b*b)
    _tmp194 = (lc1*lc1)*m1
    _tmp195 = m1 + m2 + mt
    _tmp196 = 2.0*_tmp195
    _tmp197 = (l1*l1)
    _tmp198 = (lc2*lc2)
    _tmp199 = m2*(_tmp197 + _tmp198)
    _tmp28 = (1/2)*_tmp16*(2.0*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2.0*It_zz + _tmp194 + _tmp196*(l*l) + _tmp199)
    _tmp200 = _tmp198*m2
    _tmp29 = I2_zz - I2_xx + _tmp200
    _tmp35 = _tmp194 + _tmp197*m2
    _tmp36 = I1_zz - I1_xx + _tmp35
    _tmp202 = _tmp3*l
    _tmp204 = _tmp193*lc2
    _tmp207 = lc2*m2
    _tmp212 = _tmp16*_tmp6
    _tmp213 = 4.0*_tmp28
    _k0 = 2.0 * _tmp16
    _tmp218 = _tmp195 + m0
    _k1 = 1 / 4 * _tmp6
    _tmp58 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp194 + (1/2)*_tmp199
    _tmp220 = _tmp7*r
    _tmp224 = (1/2)*r
    _k2 = -_tmp224
    _k3 = -I1_xy
    _tmp89 = I2_yy + _tmp200
    _tmp236 = 2.0*_tmp7
    _tmp237 = _tmp236*l
    _k4 = _tmp196 * l
    _tmp243 = _tmp207*l
    _k5 = 2.0 * I2_xz
    _k6 = 2.0 * _tmp243
    _k7 = 2.0 * _tmp204
    _k8 = 2.0 * I1_xz
    _k9 = _tmp6 * _tmp7
    _tmp266 = (1/2)*_tmp220
    _tmp282 = (1/4)*_tmp7
    _k10 = I1_yy + _tmp35 + _tmp89
    _k11 = 2.0 * l
    _k12 = 1 / 2 * _tmp7
    return (_tmp193, _tmp3, _tmp6, _tmp7, _tmp16, _tmp194, _tmp195, _tmp196, _tmp197, _tmp198, _tmp199, _tmp28, _tmp200, _tmp29, _tmp35, _tmp36, _tmp202, _tmp204, _tmp207, _tmp212, _tmp213, _k0, _tmp218, _k1, _tmp58, _tmp220, _tmp224, _k2, _k3, _tmp89, _tmp236, _tmp237, _k4, _tmp243, _k5, _k6, _k7, _k8, _k9, _tmp266, _tmp282, _k10, _k11, _k12,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, I1_xz, I1_yz, l1, _, _, _, _, _, I2_xy, I2_xz, I2_yz, _, _, l, _, r, g, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp193, _tmp3, _tmp6, _tmp7, _tmp16, _tmp194, _tmp195, _tmp196, _tmp197, _tmp198, _tmp199, _tmp28, _tmp200, _tmp29, _tmp35, _tmp36, _tmp202, _tmp204, _tmp207, _tmp212, _tmp213, _k0, _tmp218, _k1, _tmp58, _tmp220, _tmp224, _k2, _k3, _tmp89, _tmp236, _tmp237, _k4, _tmp243, _k5, _k6, _k7, _k8, _k9, _tmp266, _tmp282, _k10, _k11, _k12, = _c[1]
    _tmp0 = math.sin(th1)
    _tmp1 = math.cos(th2)
    _tmp10 = th2 + th3
    _tmp11 = math.cos(_tmp10)
    _tmp201 = 2.0*th2
    _tmp31 = _tmp201 + 2.0*th3
    _tmp32 = math.cos(_tmp31)
    _tmp37 = math.cos(_tmp201)
    _tmp39 = math.sin(_tmp201)
    _tmp41 = math.sin(_tmp31)
    _tmp43 = math.cos(th1)
    _tmp203 = _tmp202*_tmp43
    _tmp205 = _tmp11*_tmp204
    _tmp206 = 2.0*_tmp1
    _tmp208 = _tmp11*_tmp207
    _tmp209 = _tmp208*_tmp43
    _tmp210 = _tmp209*l
    _tmp211 = I1_xz*_tmp39 + I2_xz*_tmp41
    _tmp50 = _tmp212*(_tmp206*(_tmp203 + _tmp205) + 2.0*_tmp210 + _tmp211)
    _tmp214 = _tmp29*_tmp32
    _tmp215 = _tmp36*_tmp37
    _tmp216 = _tmp214 + _tmp215
    _tmp217 = _k0 * _tmp216
    _tmp283 = _tmp213 + _tmp217
    _tmp51 = _tmp50 + _k1 * (_tmp218 + _tmp283)
    _tmp54 = _k1 * (_tmp218 - _tmp283) - _tmp50
    _tmp219 = _tmp211 + _tmp58
    _tmp61 = _tmp220*(_tmp1*(_tmp203 + 2.0*_tmp205) + _tmp210 + _tmp219)
    _tmp221 = _tmp1*_tmp3
    _tmp222 = _tmp208 + _tmp221
    _tmp223 = _tmp0*_tmp222
    _tmp284 = _tmp216*_tmp7
    _tmp62 = _k2 * (_tmp223 + _tmp284) - _tmp61
    _tmp63 = math.sin(th2)
    _tmp67 = math.sin(_tmp10)
    _tmp225 = I2_yz*_tmp11
    _tmp226 = _tmp0*_tmp207
    _tmp227 = I2_xy + _tmp226*l
    _tmp73 = _tmp220*(_tmp225 + _tmp227*_tmp67)
    _tmp228 = _tmp224*_tmp43
    _tmp229 = _tmp207*_tmp228*_tmp67
    _tmp74 = _tmp73 - _tmp229
    _tmp230 = I1_yz*_tmp1
    _tmp78 = _tmp220*(_tmp230 + _tmp63*(I1_xy + _tmp0*_tmp202))
    _tmp231 = _tmp3*_tmp63
    _tmp232 = _tmp228*_tmp231
    _tmp79 = _tmp74 - _tmp232 + _tmp78
    _tmp80 = _tmp224 * (_tmp284 - _tmp223) + _tmp61
    _tmp81 = _tmp229 + _tmp73
    _tmp82 = -_tmp232 - _tmp78 - _tmp81
    _tmp85 = _tmp201 + th3
    _tmp86 = I2_xy*_tmp67 + _tmp225
    _tmp87 = _k3 * _tmp63 - _tmp230 - _tmp86
    _tmp233 = math.cos(th3)
    _tmp234 = _tmp204*_tmp233
    _tmp90 = _tmp234 + _tmp89
    _tmp235 = I2_yz*_tmp67
    _tmp95 = _tmp236*(_tmp11*_tmp227 - _tmp235)
    _tmp96 = _tmp95 - _tmp209
    _tmp98 = (th3_dot*th3_dot)
    _tmp101 = _tmp222*_tmp43
    _tmp102 = _tmp101 - _tmp223*_tmp237
    _tmp107 = th1 - th2
    _tmp109 = _tmp10 - th1
    _tmp238 = _tmp3*math.cos(_tmp107)
    _tmp239 = _tmp207*math.cos(_tmp109)
    _tmp111 = _tmp238 + _tmp239
    _tmp112 = th1 + th2
    _tmp114 = _tmp10 + th1
    _tmp240 = _tmp3*math.cos(_tmp112)
    _tmp241 = _tmp207*math.cos(_tmp114)
    _tmp116 = _tmp240 + _tmp241
    _tmp117 = _tmp212 * (_tmp111 + _tmp116 + _k4)
    _tmp121 = (theta_r_dot*theta_r_dot)
    _tmp242 = _tmp226*_tmp67
    _tmp244 = _tmp29*_tmp41
    _tmp245 = _k5 * _tmp32
    _tmp286 = _tmp244 - _tmp245
    _tmp247 = _k6 * _tmp43 * _tmp67 + _tmp286
    _tmp287 = _tmp247*_tmp7
    _tmp132 = _tmp242 + _tmp287
    _tmp248 = I1_xy*_tmp1 - I1_yz*_tmp63
    _tmp135 = _tmp236*_tmp248
    _tmp136 = (th2_dot*th2_dot)
    _tmp139 = math.sin(_tmp114)
    _tmp141 = math.sin(_tmp109)
    _tmp249 = _tmp243*(_tmp139 + _tmp141)
    _tmp142 = _tmp236*(_tmp249 + _tmp286)
    _tmp143 = _tmp142 - _tmp241
    _tmp250 = math.sin(_tmp85)
    _tmp251 = math.sin(th3)
    _tmp252 = _tmp204*(_tmp250 + _tmp251)
    _tmp147 = _tmp236*_tmp252
    _tmp148 = _tmp143 + _tmp147 + _tmp239
    _tmp161 = math.sin(_tmp107)
    _tmp163 = math.sin(_tmp112)
    _tmp253 = _tmp202 * (_tmp163 - _tmp161)
    _tmp254 = _k7 * _tmp250 - _k8 * _tmp37 + _tmp36 * _tmp39
    _tmp164 = _tmp236*(_tmp253 + _tmp254)
    _tmp165 = _tmp111 + _tmp143 + _tmp164 - _tmp240
    _tmp167 = -_tmp209 - _tmp95
    _tmp255 = _tmp0*_tmp237
    _tmp168 = _tmp101 + _tmp221*_tmp255
    _tmp169 = _tmp168 + _tmp208*_tmp255
    _tmp170 = (theta_l_dot*theta_l_dot)
    _tmp173 = _tmp242 - _tmp287
    _tmp174 = _tmp142 - _tmp239
    _tmp175 = _tmp147 + _tmp174 + _tmp241
    _tmp177 = _tmp116 + _tmp164 + _tmp174 - _tmp238
    _tmp179 = I2_xy*_tmp11 - _tmp235
    _tmp185 = _tmp252 + _tmp286
    _tmp187 = _tmp254 + _tmp286
    _tmp256 = _k9 * _tmp223
    _tmp259 = 2.0*th2_dot
    _tmp260 = _tmp259*th3_dot + _tmp98
    _tmp261 = (1/2)*_tmp260
    _tmp288 = theta_l_dot*theta_r_dot
    _tmp263 = (1/2)*_tmp117
    _tmp264 = (1/2)*_tmp136
    _tmp289 = _tmp102*th1_dot
    _tmp265 = _tmp148*th3_dot + _tmp165*th2_dot - 2.0*_tmp289
    _tmp267 = _tmp204*_tmp206*_tmp67
    _tmp268 = _tmp267*_tmp7
    _tmp269 = 2.0*th3_dot
    _tmp270 = _tmp0*_tmp231
    _tmp271 = 2.0*_tmp203*_tmp63 + _tmp254
    _tmp272 = (1/2)*th1_dot
    _tmp273 = _tmp169*th1_dot
    _tmp274 = _tmp175*th3_dot + _tmp177*th2_dot + 2.0*_tmp273
    _tmp275 = _tmp212*_tmp288
    _tmp276 = _tmp187*th2_dot
    _tmp290 = theta_l_dot - theta_r_dot
    _tmp278 = (1/2)*(th1_dot*th1_dot)
    _tmp279 = _tmp11*g
    _tmp280 = _tmp251*l1
    _tmp291 = _tmp290*r
    _tmp281 = -4.0*_tmp291*th1_dot
    _tmp294 = _tmp271*_tmp7
    _tmp298 = _tmp266*_tmp290
    _tmp300 = _tmp267 + _tmp286
    _Mr_0_0 = _tmp256 + _tmp51
    _Mr_1_1 = _tmp51 - _tmp256
    _Mr_1_4 = -_tmp81
    _Mr_2_2 = _tmp204*(_tmp233 + math.cos(_tmp85)) + (1/2)*_tmp214 + (1/2)*_tmp215 + _tmp219
    _Mr_2_4 = -_tmp86
    _Mr_3_3 = _k10 + 2.0 * _tmp234
    _Mr_4_1 = -_tmp81
    _Mr_4_2 = -_tmp86
    _Vr_0_0 = r * (_tmp261 * _tmp96 + _tmp263 * (_tmp288 - _tmp121) + _tmp264 * (_tmp135 + _tmp221 * (_tmp255 - _tmp43) + _tmp96) - _tmp265 * _tmp298 + _tmp272 * (_tmp259 * (_tmp132 + _tmp270 + _tmp294) + _tmp269 * (_tmp132 + _tmp268) - _tmp289))
    _Vr_1_0 = r * (_tmp167 * _tmp261 + _tmp263 * (_tmp288 - _tmp170) + _tmp264 * (-_tmp135 - _tmp168 - _tmp95) + _tmp272 * (_tmp259 * (_tmp173 + _tmp270 - _tmp294) + _tmp269 * (_tmp173 - _tmp268) - _tmp273) + _tmp274 * _tmp298)
    _Vr_2_0 = _tmp136 * (-_tmp179 - _tmp248) - _tmp179 * _tmp260 - _k11 * _tmp223 * _tmp275 + _k12 * (2.0 * _tmp291 * (_tmp185 * th3_dot + _tmp276) + _tmp6 * (_tmp121 * _tmp169 - _tmp102 * _tmp170)) + th1_dot * (-_tmp276 - _tmp300 * th3_dot)
    _Vr_3_0 = _tmp187 * _tmp278 + _tmp207 * (_tmp279 - _tmp260 * _tmp280) + _tmp221 * g - _tmp275 * (_tmp187 + _tmp249 + _tmp253) + _tmp282 * (_tmp187 * _tmp281 + _tmp6 * (_tmp121 * _tmp177 + _tmp165 * _tmp170))
    _Vr_4_0 = _tmp207*(_tmp136*_tmp280 + _tmp279) - _tmp275*(_tmp185 + _tmp249) + _tmp278*_tmp300 + _tmp282*(_tmp185*_tmp281 + _tmp6*(_tmp121*_tmp175 + _tmp148*_tmp170))
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp54*_u[1] + _tmp62*_u[2] + _tmp79*_u[3] + _tmp74*_u[4]
    _Mu_1_0 = _tmp54*_u[0] + _Mr_1_1*_u[1] + _tmp80*_u[2] + _tmp82*_u[3] + _Mr_1_4*_u[4]
    _Mu_2_0 = _tmp62*_u[0] + _tmp80*_u[1] + _Mr_2_2*_u[2] + _tmp87*_u[3] + _Mr_2_4*_u[4]
    _Mu_3_0 = _tmp79*_u[0] + _tmp82*_u[1] + _tmp87*_u[2] + _Mr_3_3*_u[3] + _tmp90*_u[4]
    _Mu_4_0 = _tmp74*_u[0] + _Mr_4_1*_u[1] + _Mr_4_2*_u[2] + _tmp90*_u[3] + _tmp89*_u[4]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp0 = np.sin(th1)
    _tmp1 = np.cos(th2)
    _tmp193 = l1*m2
    _tmp3 = _tmp193 + lc1*m1
    _tmp6 = r**2
    _tmp7 = 1/b
    _tmp10 = th2 + th3
    _tmp11 = np.cos(_tmp10)
    _tmp16 = 1/b**2
    _tmp194 = lc1**2*m1
    _tmp195 = m1 + m2 + mt
    _tmp196 = 2*_tmp195
    _tmp197 = l1**2
    _tmp198 = lc2**2
    _tmp199 = m2*(_tmp197 + _tmp198)
    _tmp28 = (1/2)*_tmp16*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + _tmp194 + _tmp196*l**2 + _tmp199)
    _tmp200 = _tmp198*m2
    _tmp29 = I2_zz - I2_xx + _tmp200
    _tmp201 = 2*th2
    _tmp31 = _tmp201 + 2*th3
    _tmp32 = np.cos(_tmp31)
    _tmp35 = _tmp194 + _tmp197*m2
    _tmp36 = I1_zz - I1_xx + _tmp35
    _tmp37 = np.cos(_tmp201)
    _tmp39 = np.sin(_tmp201)
    _tmp41 = np.sin(_tmp31)
    _tmp43 = np.cos(th1)
    _tmp202 = _tmp3*l
    _tmp203 = _tmp202*_tmp43
    _tmp204 = _tmp193*lc2
    _tmp205 = _tmp11*_tmp204
    _tmp206 = 2*_tmp1
    _tmp207 = lc2*m2
    _tmp208 = _tmp11*_tmp207
    _tmp209 = _tmp208*_tmp43
    _tmp210 = _tmp209*l
    _tmp211 = I1_xz*_tmp39 + I2_xz*_tmp41
    _tmp212 = _tmp16*_tmp6
    _tmp50 = _tmp212*(_tmp206*(_tmp203 + _tmp205) + 2*_tmp210 + _tmp211)
    _tmp213 = 4*_tmp28
    _tmp214 = _tmp29*_tmp32
    _tmp215 = _tmp36*_tmp37
    _tmp216 = _tmp214 + _tmp215
    _tmp217 = 2*_tmp16*_tmp216
    _tmp218 = _tmp195 + m0
    _tmp283 = _tmp213 + _tmp217
    _tmp51 = _tmp50 + (1/4)*_tmp6*(_tmp218 + _tmp283)
    _tmp54 = 1 / 4 * _tmp6 * (_tmp218 - _tmp283) - _tmp50
    _tmp58 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp194 + (1/2)*_tmp199
    _tmp219 = _tmp211 + _tmp58
    _tmp220 = _tmp7*r
    _tmp61 = _tmp220*(_tmp1*(_tmp203 + 2*_tmp205) + _tmp210 + _tmp219)
    _tmp221 = _tmp1*_tmp3
    _tmp222 = _tmp208 + _tmp221
    _tmp223 = _tmp0*_tmp222
    _tmp224 = (1/2)*r
    _tmp284 = _tmp216*_tmp7
    _tmp62 = -_tmp224*(_tmp223 + _tmp284) - _tmp61
    _tmp63 = np.sin(th2)
    _tmp67 = np.sin(_tmp10)
    _tmp225 = I2_yz*_tmp11
    _tmp226 = _tmp0*_tmp207
    _tmp227 = I2_xy + _tmp226*l
    _tmp73 = _tmp220*(_tmp225 + _tmp227*_tmp67)
    _tmp228 = _tmp224*_tmp43
    _tmp229 = _tmp207*_tmp228*_tmp67
    _tmp74 = _tmp73 - _tmp229
    _tmp230 = I1_yz*_tmp1
    _tmp78 = _tmp220*(_tmp230 + _tmp63*(I1_xy + _tmp0*_tmp202))
    _tmp231 = _tmp3*_tmp63
    _tmp232 = _tmp228*_tmp231
    _tmp79 = _tmp74 - _tmp232 + _tmp78
    _tmp80 = _tmp224 * (_tmp284 - _tmp223) + _tmp61
    _tmp81 = _tmp229 + _tmp73
    _tmp82 = -_tmp232 - _tmp78 - _tmp81
    _tmp85 = _tmp201 + th3
    _tmp86 = I2_xy*_tmp67 + _tmp225
    _tmp87 = -I1_xy*_tmp63 - _tmp230 - _tmp86
    _tmp89 = I2_yy + _tmp200
    _tmp233 = np.cos(th3)
    _tmp234 = _tmp204*_tmp233
    _tmp90 = _tmp234 + _tmp89
    _tmp235 = I2_yz*_tmp67
    _tmp236 = 2*_tmp7
    _tmp95 = _tmp236*(_tmp11*_tmp227 - _tmp235)
    _tmp96 = _tmp95 - _tmp209
    _tmp98 = th3_dot**2
    _tmp101 = _tmp222*_tmp43
    _tmp237 = _tmp236*l
    _tmp102 = _tmp101 - _tmp223*_tmp237
    _tmp107 = th1 - th2
    _tmp109 = _tmp10 - th1
    _tmp238 = _tmp3*np.cos(_tmp107)
    _tmp239 = _tmp207*np.cos(_tmp109)
    _tmp111 = _tmp238 + _tmp239
    _tmp112 = th1 + th2
    _tmp114 = _tmp10 + th1
    _tmp240 = _tmp3*np.cos(_tmp112)
    _tmp241 = _tmp207*np.cos(_tmp114)
    _tmp116 = _tmp240 + _tmp241
    _tmp117 = _tmp212*(_tmp111 + _tmp116 + _tmp196*l)
    _tmp121 = theta_r_dot**2
    _tmp242 = _tmp226*_tmp67
    _tmp243 = _tmp207*l
    _tmp244 = _tmp29*_tmp41
    _tmp245 = 2*I2_xz*_tmp32
    _tmp286 = _tmp244 - _tmp245
    _tmp247 = 2*_tmp243*_tmp43*_tmp67 + _tmp286
    _tmp287 = _tmp247*_tmp7
    _tmp132 = _tmp242 + _tmp287
    _tmp248 = I1_xy*_tmp1 - I1_yz*_tmp63
    _tmp135 = _tmp236*_tmp248
    _tmp136 = th2_dot**2
    _tmp139 = np.sin(_tmp114)
    _tmp141 = np.sin(_tmp109)
    _tmp249 = _tmp243*(_tmp139 + _tmp141)
    _tmp142 = _tmp236*(_tmp249 + _tmp286)
    _tmp143 = _tmp142 - _tmp241
    _tmp250 = np.sin(_tmp85)
    _tmp251 = np.sin(th3)
    _tmp252 = _tmp204*(_tmp250 + _tmp251)
    _tmp147 = _tmp236*_tmp252
    _tmp148 = _tmp143 + _tmp147 + _tmp239
    _tmp161 = np.sin(_tmp107)
    _tmp163 = np.sin(_tmp112)
    _tmp253 = _tmp202 * (_tmp163 - _tmp161)
    _tmp254 = 2 * _tmp204 * _tmp250 - 2 * I1_xz * _tmp37 + _tmp36 * _tmp39
    _tmp164 = _tmp236*(_tmp253 + _tmp254)
    _tmp165 = _tmp111 + _tmp143 + _tmp164 - _tmp240
    _tmp167 = -_tmp209 - _tmp95
    _tmp255 = _tmp0*_tmp237
    _tmp168 = _tmp101 + _tmp221*_tmp255
    _tmp169 = _tmp168 + _tmp208*_tmp255
    _tmp170 = theta_l_dot**2
    _tmp173 = _tmp242 - _tmp287
    _tmp174 = _tmp142 - _tmp239
    _tmp175 = _tmp147 + _tmp174 + _tmp241
    _tmp177 = _tmp116 + _tmp164 + _tmp174 - _tmp238
    _tmp179 = I2_xy*_tmp11 - _tmp235
    _tmp185 = _tmp252 + _tmp286
    _tmp187 = _tmp254 + _tmp286
    _tmp256 = _tmp6 * _tmp7 * _tmp223
    _tmp259 = 2*th2_dot
    _tmp260 = _tmp259*th3_dot + _tmp98
    _tmp261 = (1/2)*_tmp260
    _tmp288 = theta_l_dot*theta_r_dot
    _tmp263 = (1/2)*_tmp117
    _tmp264 = (1/2)*_tmp136
    _tmp289 = _tmp102*th1_dot
    _tmp265 = _tmp148*th3_dot + _tmp165*th2_dot - 2*_tmp289
    _tmp266 = (1/2)*_tmp220
    _tmp267 = _tmp204*_tmp206*_tmp67
    _tmp268 = _tmp267*_tmp7
    _tmp269 = 2*th3_dot
    _tmp270 = _tmp0*_tmp231
    _tmp271 = 2*_tmp203*_tmp63 + _tmp254
    _tmp272 = (1/2)*th1_dot
    _tmp273 = _tmp169*th1_dot
    _tmp274 = _tmp175*th3_dot + _tmp177*th2_dot + 2*_tmp273
    _tmp275 = _tmp212*_tmp288
    _tmp276 = _tmp187*th2_dot
    _tmp290 = theta_l_dot - theta_r_dot
    _tmp278 = (1/2)*th1_dot**2
    _tmp279 = _tmp11*g
    _tmp280 = _tmp251*l1
    _tmp291 = _tmp290*r
    _tmp281 = -4*_tmp291*th1_dot
    _tmp282 = (1/4)*_tmp7
    _tmp294 = _tmp271*_tmp7
    _tmp298 = _tmp266*_tmp290
    _tmp300 = _tmp267 + _tmp286
    _Mr_0_0 = _tmp256 + _tmp51
    _Mr_1_1 = _tmp51 - _tmp256
    _Mr_1_4 = -_tmp81
    _Mr_2_2 = _tmp204*(_tmp233 + np.cos(_tmp85)) + (1/2)*_tmp214 + (1/2)*_tmp215 + _tmp219
    _Mr_2_4 = -_tmp86
    _Mr_3_3 = I1_yy + _tmp35 + _tmp89 + 2 * _tmp234
    _Mr_4_1 = -_tmp81
    _Mr_4_2 = -_tmp86
    _Vr_0_0 = r * (_tmp261 * _tmp96 + _tmp263 * (_tmp288 - _tmp121) + _tmp264 * (_tmp135 + _tmp221 * (_tmp255 - _tmp43) + _tmp96) - _tmp265 * _tmp298 + _tmp272 * (_tmp259 * (_tmp132 + _tmp270 + _tmp294) + _tmp269 * (_tmp132 + _tmp268) - _tmp289))
    _Vr_1_0 = r * (_tmp167 * _tmp261 + _tmp263 * (_tmp288 - _tmp170) + _tmp264 * (-_tmp135 - _tmp168 - _tmp95) + _tmp272 * (_tmp259 * (_tmp173 + _tmp270 - _tmp294) + _tmp269 * (_tmp173 - _tmp268) - _tmp273) + _tmp274 * _tmp298)
    _Vr_2_0 = _tmp136 * (-_tmp179 - _tmp248) - _tmp179 * _tmp260 - 2 * l * _tmp223 * _tmp275 + 1 / 2 * _tmp7 * (2 * _tmp291 * (_tmp185 * th3_dot + _tmp276) + _tmp6 * (_tmp121 * _tmp169 - _tmp102 * _tmp170)) + th1_dot * (-_tmp276 - _tmp300 * th3_dot)
    _Vr_3_0 = _tmp187 * _tmp278 + _tmp207 * (_tmp279 - _tmp260 * _tmp280) + _tmp221 * g - _tmp275 * (_tmp187 + _tmp249 + _tmp253) + _tmp282 * (_tmp187 * _tmp281 + _tmp6 * (_tmp121 * _tmp177 + _tmp165 * _tmp170))
    _Vr_4_0 = _tmp207*(_tmp136*_tmp280 + _tmp279) - _tmp275*(_tmp185 + _tmp249) + _tmp278*_tmp300 + _tmp282*(_tmp185*_tmp281 + _tmp6*(_tmp121*_tmp175 + _tmp148*_tmp170))
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp54*_u[1] + _tmp62*_u[2] + _tmp79*_u[3] + _tmp74*_u[4]
    _Mu_1_0 = _tmp54*_u[0] + _Mr_1_1*_u[1] + _tmp80*_u[2] + _tmp82*_u[3] + _Mr_1_4*_u[4]
    _Mu_2_0 = _tmp62*_u[0] + _tmp80*_u[1] + _Mr_2_2*_u[2] + _tmp87*_u[3] + _Mr_2_4*_u[4]
    _Mu_3_0 = _tmp79*_u[0] + _tmp82*_u[1] + _tmp87*_u[2] + _Mr_3_3*_u[3] + _tmp90*_u[4]
    _Mu_4_0 = _tmp74*_u[0] + _Mr_4_1*_u[1] + _Mr_4_2*_u[2] + _tmp90*_u[3] + _tmp89*_u[4]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("5d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 5). Operations after CSE: 418.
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
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _potential_energy_constants(_p):
    """The terms of potential_energy that read the parameters alone."""
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, _, = _p
    _k0 = h * (m1 + m2) + h0 * m0 + ht * mt
    _k1 = lc2 * m2
    _k2 = l1 * m2 + lc1 * m1
    return (_k0, _k1, _k2,)


#: (p, _potential_energy_constants(p), p's bytes or None) of the latest parameter vector.
_POTENTIAL_ENERGY_CONSTANTS = [(None, (), None)]


def _potential_energy_single(_q, _p):
    """potential_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, g, = _p
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, _k1, _k2, = _c[1]
    _out_0_0 = g * (_k0 + _k1 * math.sin(th2 + th3) + _k2 * math.sin(th2))
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _out_0_0 = g*(h*(m1 + m2) + h0*m0 + ht*mt + lc2*m2*np.sin(th2 + th3) + (l1*m2 + lc1*m1)*np.sin(th2))
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 18.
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
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _k0 = g * lc2 * m2
    _k1 = g * (l1 * m2 + lc1 * m1)
    return (_k0, _k1,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _c = _GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _GRAVITY_CONSTANTS[0] = (_p[:], _gravity_constants(_p), None)
    _k0, _k1, = _c[1]
    _tmp0 = _k0 * math.cos(th2 + th3)
    _out_4_0 = _tmp0 + _k1 * math.cos(th2)
    return [0, 0, 0, 0, _out_4_0, _tmp0]


def _gravity_rows(_q, _p):
    """gravity over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _tmp0 = g*lc2*m2*np.cos(th2 + th3)
    _out_4_0 = _tmp0 + g*(l1*m2 + lc1*m1)*np.cos(th2)
    return [0, 0, 0, 0, _out_4_0, _tmp0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_GRAVITY_PACK = struct.Struct("6d").pack_into


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 6). Operations after CSE: 12.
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
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _k0 = g * lc2 * m2
    _k1 = g * (l1 * m2 + lc1 * m1)
    return (_k0, _k1,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _c = _REDUCED_GRAVITY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_GRAVITY_CONSTANTS[0] = (_p[:], _reduced_gravity_constants(_p), None)
    _k0, _k1, = _c[1]
    _tmp0 = _k0 * math.cos(th2 + th3)
    _out_3_0 = _tmp0 + _k1 * math.cos(th2)
    return [0, 0, 0, _out_3_0, _tmp0]


def _reduced_gravity_rows(_q, _p):
    """reduced_gravity over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _tmp0 = g*lc2*m2*np.cos(th2 + th3)
    _out_3_0 = _tmp0 + g*(l1*m2 + lc1*m1)*np.cos(th2)
    return [0, 0, 0, _out_3_0, _tmp0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_GRAVITY_PACK = struct.Struct("5d").pack_into


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 5). Operations after CSE: 12.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_gravity_rows, (_q, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_GRAVITY_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_gravity_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_gravity_rows, (_q[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_GRAVITY_CONSTANTS[0]
        _REDUCED_GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _REDUCED_GRAVITY_PACK(_out, 0, *_res)
    return _out


def _observables_constants(_p):
    """The terms of observables that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp15 = (1/2)*b
    _k0 = 1 / 2 * r
    return (_tmp15, _k0,)


#: (p, _observables_constants(p), p's bytes or None) of the latest parameter vector.
_OBSERVABLES_CONSTANTS = [(None, (), None)]


def _observables_single(_q, _eta, _p):
    """observables for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _c = _OBSERVABLES_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _OBSERVABLES_CONSTANTS[0] = (_p[:], _observables_constants(_p), None)
    _tmp15, _k0, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp1 = _tmp0*l
    _tmp2 = _tmp1 - x_F
    _tmp3 = -_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = _tmp4*l
    _tmp6 = _tmp5 - y_F
    _tmp7 = -_tmp6
    _tmp8 = phi + th1
    _tmp9 = math.cos(_tmp8)
    _tmp10 = l1*math.cos(th2)
    _tmp11 = math.sin(_tmp8)
    _tmp12 = th2 + th3
    _tmp13 = _tmp10 + l2*math.cos(_tmp12)
    _tmp14 = h + l1*math.sin(th2)
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp0*_tmp15
    _out_8_0 = _tmp10*_tmp9 + x_F
    _out_9_0 = _tmp10*_tmp11 + y_F
    _out_10_0 = _tmp13*_tmp9 + x_F
    _out_11_0 = _tmp11*_tmp13 + y_F
    _out_14_0 = _tmp14 + l2*math.sin(_tmp12)
    _out_15_0 = _k0 * (theta_l_dot + theta_r_dot)
    _out_16_0 = r * (theta_r_dot - theta_l_dot) / b
    _out_19_0 = -_tmp16 - _tmp2
    _out_20_0 = _tmp17 - _tmp5 + y_F
    _out_21_0 = _tmp16 - _tmp1 + x_F
    _out_22_0 = -_tmp17 - _tmp6
    return [phi, l, _tmp3, _tmp7, _tmp3, _tmp7, x_F, y_F, _out_8_0, _out_9_0, _out_10_0, _out_11_0, h, _tmp14, _out_14_0, _out_15_0, _out_16_0, r, _tmp15, _out_19_0, _out_20_0, _out_21_0, _out_22_0]


def _observables_rows(_q, _eta, _p):
    """observables over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = _tmp0*l
    _tmp2 = _tmp1 - x_F
    _tmp3 = -_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = _tmp4*l
    _tmp6 = _tmp5 - y_F
    _tmp7 = -_tmp6
    _tmp8 = phi + th1
    _tmp9 = np.cos(_tmp8)
    _tmp10 = l1*np.cos(th2)
    _tmp11 = np.sin(_tmp8)
    _tmp12 = th2 + th3
    _tmp13 = _tmp10 + l2*np.cos(_tmp12)
    _tmp14 = h + l1*np.sin(th2)
    _tmp15 = (1/2)*b
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp0*_tmp15
    _out_8_0 = _tmp10*_tmp9 + x_F
    _out_9_0 = _tmp10*_tmp11 + y_F
    _out_10_0 = _tmp13*_tmp9 + x_F
    _out_11_0 = _tmp11*_tmp13 + y_F
    _out_14_0 = _tmp14 + l2*np.sin(_tmp12)
    _out_15_0 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _out_16_0 = r * (theta_r_dot - theta_l_dot) / b
    _out_19_0 = -_tmp16 - _tmp2
    _out_20_0 = _tmp17 - _tmp5 + y_F
    _out_21_0 = _tmp16 - _tmp1 + x_F
    _out_22_0 = -_tmp17 - _tmp6
    return [phi, l, _tmp3, _tmp7, _tmp3, _tmp7, x_F, y_F, _out_8_0, _out_9_0, _out_10_0, _out_11_0, h, _tmp14, _out_14_0, _out_15_0, _out_16_0, r, _tmp15, _out_19_0, _out_20_0, _out_21_0, _out_22_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_OBSERVABLES_PACK = struct.Struct("23d").pack_into


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 23). Operations after CSE: 48.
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
            return _batched(_observables_rows, (_q, _eta, _p,), (23,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _OBSERVABLES_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _observables_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_observables_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (23,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _OBSERVABLES_CONSTANTS[0]
        _OBSERVABLES_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((23,))
    _OBSERVABLES_PACK(_out, 0, *_res)
    return _out


def _posture_links_single(_q, _p):
    """posture_links for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, th3, = _q
    _, _, _, _, h0, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = math.cos(_tmp0)
    _tmp2 = l1*math.cos(th2)
    _tmp3 = _tmp1*_tmp2 + x_F
    _tmp4 = math.sin(_tmp0)
    _tmp5 = _tmp2*_tmp4 + y_F
    _tmp6 = h + l1*math.sin(th2)
    _tmp7 = th2 + th3
    _tmp8 = _tmp2 + l2*math.cos(_tmp7)
    _out_15_0 = _tmp1*_tmp8 + x_F
    _out_16_0 = _tmp4*_tmp8 + y_F
    _out_17_0 = _tmp6 + l2*math.sin(_tmp7)
    return [x_F, y_F, h0, x_F, y_F, h, x_F, y_F, h, _tmp3, _tmp5, _tmp6, _tmp3, _tmp5, _tmp6, _out_15_0, _out_16_0, _out_17_0]


def _posture_links_rows(_q, _p):
    """posture_links over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, th3, = _q
    _, _, _, _, h0, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = np.cos(_tmp0)
    _tmp2 = l1*np.cos(th2)
    _tmp3 = _tmp1*_tmp2 + x_F
    _tmp4 = np.sin(_tmp0)
    _tmp5 = _tmp2*_tmp4 + y_F
    _tmp6 = h + l1*np.sin(th2)
    _tmp7 = th2 + th3
    _tmp8 = _tmp2 + l2*np.cos(_tmp7)
    _out_15_0 = _tmp1*_tmp8 + x_F
    _out_16_0 = _tmp4*_tmp8 + y_F
    _out_17_0 = _tmp6 + l2*np.sin(_tmp7)
    return [x_F, y_F, h0, x_F, y_F, h, x_F, y_F, h, _tmp3, _tmp5, _tmp6, _tmp3, _tmp5, _tmp6, _out_15_0, _out_16_0, _out_17_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_POSTURE_LINKS_PACK = struct.Struct("18d").pack_into


def posture_links(q, p):
    r"""Posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks).

    Returns shape (..., 18). Operations after CSE: 23.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_posture_links_rows, (_q, _p,), (18,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _posture_links_single(_q.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_posture_links_rows, (_q[None, :], _p[None, :], ), (18,))[0]
    _out = _empty((18,))
    _POSTURE_LINKS_PACK(_out, 0, *_res)
    return _out


def _posture_base_constants(_p):
    """The terms of posture_base that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp66 = (1/2)*b
    _tmp4 = _tmp66 + 1/50
    _tmp14 = l + 1/10
    _tmp28 = math.sqrt(3.0)
    _tmp81 = (1/2)*r
    _tmp42 = _tmp81*(_tmp28 + 2.0)
    _tmp52 = _tmp81*(2.0 - _tmp28)
    _tmp86 = (3/2)*r
    _tmp87 = 2.0*r
    return (_tmp66, _tmp4, _tmp14, _tmp28, _tmp81, _tmp42, _tmp52, _tmp86, _tmp87,)


#: (p, _posture_base_constants(p), p's bytes or None) of the latest parameter vector.
_POSTURE_BASE_CONSTANTS = [(None, (), None)]


def _posture_base_single(_q, _p):
    """posture_base for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, _, _, _, = _q
    _, _, _, _, h0, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, r, _, = _p
    _c = _POSTURE_BASE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POSTURE_BASE_CONSTANTS[0] = (_p[:], _posture_base_constants(_p), None)
    _tmp66, _tmp4, _tmp14, _tmp28, _tmp81, _tmp42, _tmp52, _tmp86, _tmp87, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp67 = _tmp0*l
    _tmp7 = _tmp67 - x_F
    _tmp68 = _tmp2*_tmp4
    _tmp8 = _tmp7 - _tmp68
    _tmp69 = (1/4)*_tmp0
    _tmp9 = -_tmp69 - _tmp8
    _tmp70 = _tmp2*l - y_F
    _tmp12 = (1/4)*_tmp2 + _tmp70
    _tmp71 = _tmp0*_tmp4
    _tmp13 = -_tmp12 - _tmp71
    _tmp17 = _tmp14*_tmp2 - _tmp70
    _tmp18 = _tmp68 + _tmp7
    _tmp72 = _tmp2*_tmp66
    _tmp22 = _tmp7 + _tmp72
    _tmp74 = _tmp0*r
    _tmp23 = _tmp74 - _tmp22
    _tmp75 = _tmp0*_tmp66
    _tmp26 = _tmp75 - _tmp70
    _tmp76 = _tmp2*r
    _tmp27 = _tmp26 + _tmp76
    _tmp77 = (1/2)*_tmp74
    _tmp78 = _tmp28*_tmp77
    _tmp32 = _tmp78 - _tmp22
    _tmp79 = (1/2)*_tmp76
    _tmp80 = _tmp28*_tmp79
    _tmp35 = _tmp26 + _tmp80
    _tmp38 = _tmp77 - _tmp22
    _tmp39 = _tmp26 + _tmp79
    _tmp45 = -_tmp22 - _tmp77
    _tmp47 = _tmp26 - _tmp79
    _tmp48 = -_tmp22 - _tmp78
    _tmp50 = _tmp26 - _tmp80
    _tmp53 = _tmp72 - _tmp67 + x_F
    _tmp54 = _tmp53 + _tmp74
    _tmp55 = _tmp70 + _tmp75
    _tmp56 = _tmp76 - _tmp55
    _tmp57 = _tmp53 + _tmp78
    _tmp58 = _tmp80 - _tmp55
    _tmp59 = _tmp53 + _tmp77
    _tmp60 = _tmp79 - _tmp55
    _tmp62 = _tmp53 - _tmp77
    _tmp63 = -_tmp55 - _tmp79
    _tmp64 = _tmp53 - _tmp78
    _tmp65 = -_tmp55 - _tmp80
    _tmp85 = _tmp0*_tmp14
    _out_3_0 = _tmp85 - _tmp8
    _out_4_0 = _tmp17 - _tmp71
    _out_6_0 = _tmp85 - _tmp18
    _out_7_0 = _tmp17 + _tmp71
    _out_9_0 = -_tmp18 - _tmp69
    _out_10_0 = _tmp71 - _tmp12
    _out_24_0 = -_tmp22
    _out_33_0 = -_tmp22 - _tmp74
    _out_34_0 = _tmp26 - _tmp76
    _out_42_0 = -_tmp22
    _out_64_0 = -_tmp55
    _out_72_0 = _tmp53 - _tmp74
    _out_73_0 = -_tmp55 - _tmp76
    _out_82_0 = -_tmp55
    return [_tmp9, _tmp13, h0, _out_3_0, _out_4_0, h0, _out_6_0, _out_7_0, h0, _out_9_0, _out_10_0, h0, _tmp9, _tmp13, h0, _tmp23, _tmp27, r, _tmp32, _tmp35, _tmp86, _tmp38, _tmp39, _tmp42, _out_24_0, _tmp26, _tmp87, _tmp45, _tmp47, _tmp42, _tmp48, _tmp50, _tmp86, _out_33_0, _out_34_0, r, _tmp48, _tmp50, _tmp81, _tmp45, _tmp47, _tmp52, _out_42_0, _tmp26, 0, _tmp38, _tmp39, _tmp52, _tmp32, _tmp35, _tmp81, _tmp23, _tmp27, r, _tmp54, _tmp56, r, _tmp57, _tmp58, _tmp86, _tmp59, _tmp60, _tmp42, _tmp53, _out_64_0, _tmp87, _tmp62, _tmp63, _tmp42, _tmp64, _tmp65, _tmp86, _out_72_0, _out_73_0, r, _tmp64, _tmp65, _tmp81, _tmp62, _tmp63, _tmp52, _tmp53, _out_82_0, 0, _tmp59, _tmp60, _tmp52, _tmp57, _tmp58, _tmp81, _tmp54, _tmp56, r]


def _posture_base_rows(_q, _p):
    """posture_base over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, _, _, _, = _q
    _, _, _, _, h0, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp66 = (1/2)*b
    _tmp4 = _tmp66 + 1/50
    _tmp67 = _tmp0*l
    _tmp7 = _tmp67 - x_F
    _tmp68 = _tmp2*_tmp4
    _tmp8 = _tmp7 - _tmp68
    _tmp69 = (1/4)*_tmp0
    _tmp9 = -_tmp69 - _tmp8
    _tmp70 = _tmp2*l - y_F
    _tmp12 = (1/4)*_tmp2 + _tmp70
    _tmp71 = _tmp0*_tmp4
    _tmp13 = -_tmp12 - _tmp71
    _tmp14 = l + 1/10
    _tmp17 = _tmp14*_tmp2 - _tmp70
    _tmp18 = _tmp68 + _tmp7
    _tmp72 = _tmp2*_tmp66
    _tmp22 = _tmp7 + _tmp72
    _tmp74 = _tmp0*r
    _tmp23 = _tmp74 - _tmp22
    _tmp75 = _tmp0*_tmp66
    _tmp26 = _tmp75 - _tmp70
    _tmp76 = _tmp2*r
    _tmp27 = _tmp26 + _tmp76
    _tmp28 = np.sqrt(3)
    _tmp77 = (1/2)*_tmp74
    _tmp78 = _tmp28*_tmp77
    _tmp32 = _tmp78 - _tmp22
    _tmp79 = (1/2)*_tmp76
    _tmp80 = _tmp28*_tmp79
    _tmp35 = _tmp26 + _tmp80
    _tmp38 = _tmp77 - _tmp22
    _tmp39 = _tmp26 + _tmp79
    _tmp81 = (1/2)*r
    _tmp42 = _tmp81*(_tmp28 + 2)
    _tmp45 = -_tmp22 - _tmp77
    _tmp47 = _tmp26 - _tmp79
    _tmp48 = -_tmp22 - _tmp78
    _tmp50 = _tmp26 - _tmp80
    _tmp52 = _tmp81*(2 - _tmp28)
    _tmp53 = _tmp72 - _tmp67 + x_F
    _tmp54 = _tmp53 + _tmp74
    _tmp55 = _tmp70 + _tmp75
    _tmp56 = _tmp76 - _tmp55
    _tmp57 = _tmp53 + _tmp78
    _tmp58 = _tmp80 - _tmp55
    _tmp59 = _tmp53 + _tmp77
    _tmp60 = _tmp79 - _tmp55
    _tmp62 = _tmp53 - _tmp77
    _tmp63 = -_tmp55 - _tmp79
    _tmp64 = _tmp53 - _tmp78
    _tmp65 = -_tmp55 - _tmp80
    _tmp85 = _tmp0*_tmp14
    _tmp86 = (3/2)*r
    _tmp87 = 2*r
    _out_3_0 = _tmp85 - _tmp8
    _out_4_0 = _tmp17 - _tmp71
    _out_6_0 = _tmp85 - _tmp18
    _out_7_0 = _tmp17 + _tmp71
    _out_9_0 = -_tmp18 - _tmp69
    _out_10_0 = _tmp71 - _tmp12
    _out_24_0 = -_tmp22
    _out_33_0 = -_tmp22 - _tmp74
    _out_34_0 = _tmp26 - _tmp76
    _out_42_0 = -_tmp22
    _out_64_0 = -_tmp55
    _out_72_0 = _tmp53 - _tmp74
    _out_73_0 = -_tmp55 - _tmp76
    _out_82_0 = -_tmp55
    return [_tmp9, _tmp13, h0, _out_3_0, _out_4_0, h0, _out_6_0, _out_7_0, h0, _out_9_0, _out_10_0, h0, _tmp9, _tmp13, h0, _tmp23, _tmp27, r, _tmp32, _tmp35, _tmp86, _tmp38, _tmp39, _tmp42, _out_24_0, _tmp26, _tmp87, _tmp45, _tmp47, _tmp42, _tmp48, _tmp50, _tmp86, _out_33_0, _out_34_0, r, _tmp48, _tmp50, _tmp81, _tmp45, _tmp47, _tmp52, _out_42_0, _tmp26, 0, _tmp38, _tmp39, _tmp52, _tmp32, _tmp35, _tmp81, _tmp23, _tmp27, r, _tmp54, _tmp56, r, _tmp57, _tmp58, _tmp86, _tmp59, _tmp60, _tmp42, _tmp53, _out_64_0, _tmp87, _tmp62, _tmp63, _tmp42, _tmp64, _tmp65, _tmp86, _out_72_0, _out_73_0, r, _tmp64, _tmp65, _tmp81, _tmp62, _tmp63, _tmp52, _tmp53, _out_82_0, 0, _tmp59, _tmp60, _tmp52, _tmp57, _tmp58, _tmp81, _tmp54, _tmp56, r]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_POSTURE_BASE_PACK = struct.Struct("93d").pack_into


def posture_base(q, p):
    r"""Posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks).

    Returns shape (..., 93). Operations after CSE: 89.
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


def _platform_output_constants(_p):
    """The terms of platform_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, _, _, = _p
    _tmp4 = l/b
    return (_tmp4,)


#: (p, _platform_output_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_OUTPUT_CONSTANTS = [(None, (), None)]


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, r, _, = _p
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
    x_F, y_F, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = l*r/b
    return (_tmp1, _tmp4,)


#: (p, _platform_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DECOUPLING_CONSTANTS = [(None, (), None)]


def _platform_decoupling_single(_q, _eta, _p):
    """platform_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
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
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp3 = (r*r)
    _tmp5 = (1/2)/b
    _k0 = b * b
    return (_tmp3, _tmp5, _k0,)


#: (p, _platform_drift_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DRIFT_CONSTANTS = [(None, (), None)]


def _platform_drift_single(_q, _eta, _p):
    """platform_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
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
    _, _, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    return [l, r, b]


def _platform_det_factors_rows(_q, _eta, _p):
    """platform_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def _platform_det_factors_D_q_rows(_q, _eta, _p):
    """platform_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_PLATFORM_DET_FACTORS_D_Q_PACK = struct.Struct("18d").pack_into


def platform_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (platform) with respect to q.

    Returns shape (..., 3, 6). Operations after CSE: 0.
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
            return _batched(_platform_det_factors_D_q_rows, (_q, _eta, _p,), (3, 6))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _platform_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_platform_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3, 6))[0]
    _out = _empty((3, 6))
    _PLATFORM_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _arm_output_constants(_p):
    """The terms of arm_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp9 = r/b
    _tmp10 = _tmp9*l
    _tmp16 = (1/2)*l1
    _tmp22 = (1/2)*l2
    return (_k0, _tmp9, _tmp10, _tmp16, _tmp22,)


#: (p, _arm_output_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_OUTPUT_CONSTANTS = [(None, (), None)]


def _arm_output_single(_q, _eta, _p):
    """arm_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _c = _ARM_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_OUTPUT_CONSTANTS[0] = (_p[:], _arm_output_constants(_p), None)
    _k0, _tmp9, _tmp10, _tmp16, _tmp22, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = _k0 * (theta_l_dot + theta_r_dot)
    _tmp7 = math.sin(phi)
    _tmp8 = theta_l_dot - theta_r_dot
    _tmp11 = _tmp9*theta_r_dot
    _tmp12 = _tmp9*theta_l_dot
    _tmp25 = _tmp11 - _tmp12 + th1_dot
    _tmp14 = _tmp25 + th2_dot
    _tmp15 = _tmp0 + th2
    _tmp17 = _tmp25 - th2_dot
    _tmp18 = _tmp0 - th2
    _tmp19 = th2_dot + th3_dot
    _tmp20 = _tmp19 + _tmp25
    _tmp21 = _tmp0 + _tmp2
    _tmp23 = _tmp19 - _tmp25
    _tmp24 = _tmp18 - th3
    _tmp26 = _tmp10*_tmp8
    _out_0_0 = _tmp4*math.cos(_tmp0) + x_F
    _out_1_0 = _tmp4*math.sin(_tmp0) + y_F
    _out_2_0 = h + l1*math.sin(th2) + l2*math.sin(_tmp2)
    _out_3_0 = _tmp22 * (_tmp23 * math.sin(_tmp24) - _tmp20 * math.sin(_tmp21)) - _tmp16 * (_tmp14 * math.sin(_tmp15) + _tmp17 * math.sin(_tmp18)) + _tmp26 * _tmp7 + _tmp5 * _tmp6
    _out_4_0 = _tmp16*(_tmp14*math.cos(_tmp15) + _tmp17*math.cos(_tmp18)) + _tmp22*(_tmp20*math.cos(_tmp21) - _tmp23*math.cos(_tmp24)) - _tmp26*_tmp5 + _tmp6*_tmp7
    _out_5_0 = _tmp1*th2_dot + _tmp19*_tmp3
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def _arm_output_rows(_q, _eta, _p):
    """arm_output over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp7 = np.sin(phi)
    _tmp8 = theta_l_dot - theta_r_dot
    _tmp9 = r/b
    _tmp10 = _tmp9*l
    _tmp11 = _tmp9*theta_r_dot
    _tmp12 = _tmp9*theta_l_dot
    _tmp25 = _tmp11 - _tmp12 + th1_dot
    _tmp14 = _tmp25 + th2_dot
    _tmp15 = _tmp0 + th2
    _tmp16 = (1/2)*l1
    _tmp17 = _tmp25 - th2_dot
    _tmp18 = _tmp0 - th2
    _tmp19 = th2_dot + th3_dot
    _tmp20 = _tmp19 + _tmp25
    _tmp21 = _tmp0 + _tmp2
    _tmp22 = (1/2)*l2
    _tmp23 = _tmp19 - _tmp25
    _tmp24 = _tmp18 - th3
    _tmp26 = _tmp10*_tmp8
    _out_0_0 = _tmp4*np.cos(_tmp0) + x_F
    _out_1_0 = _tmp4*np.sin(_tmp0) + y_F
    _out_2_0 = h + l1*np.sin(th2) + l2*np.sin(_tmp2)
    _out_3_0 = _tmp22 * (_tmp23 * np.sin(_tmp24) - _tmp20 * np.sin(_tmp21)) - _tmp16 * (_tmp14 * np.sin(_tmp15) + _tmp17 * np.sin(_tmp18)) + _tmp26 * _tmp7 + _tmp5 * _tmp6
    _out_4_0 = _tmp16*(_tmp14*np.cos(_tmp15) + _tmp17*np.cos(_tmp18)) + _tmp22*(_tmp20*np.cos(_tmp21) - _tmp23*np.cos(_tmp24)) - _tmp26*_tmp5 + _tmp6*_tmp7
    _out_5_0 = _tmp1*th2_dot + _tmp19*_tmp3
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_ARM_OUTPUT_PACK = struct.Struct("6d").pack_into


def arm_output(q, eta, p):
    r"""Tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r.

    Returns shape (..., 6). Operations after CSE: 80.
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
            return _batched(_arm_output_rows, (_q, _eta, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _ARM_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _arm_output_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_arm_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _ARM_OUTPUT_CONSTANTS[0]
        _ARM_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _ARM_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _arm_decoupling_constants(_p):
    """The terms of arm_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp20 = (1/2)*l2
    _tmp24 = (1/2)*l1
    _k0 = -_tmp20
    _k1 = 1 / 2 * l1
    return (_tmp20, _tmp24, _k0, _k1,)


#: (p, _arm_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_DECOUPLING_CONSTANTS = [(None, (), None)]


def _arm_decoupling_single(_q, _eta, _p):
    """arm_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _c = _ARM_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_DECOUPLING_CONSTANTS[0] = (_p[:], _arm_decoupling_constants(_p), None)
    _tmp20, _tmp24, _k0, _k1, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = _tmp0 + th2
    _tmp4 = th2 + th3
    _tmp5 = _tmp0 + _tmp4
    _tmp8 = _tmp0 - th2
    _tmp10 = _tmp8 - th3
    _tmp18 = math.sin(_tmp10)
    _tmp19 = math.sin(_tmp5)
    _tmp12 = _tmp20*(_tmp18 - _tmp19)
    _tmp13 = math.cos(_tmp1)
    _tmp14 = math.cos(_tmp5)
    _tmp21 = math.cos(_tmp10)
    _tmp17 = _tmp20 * (_tmp21 - _tmp14)
    _tmp22 = math.sin(_tmp1)
    _tmp23 = math.sin(_tmp8)
    _tmp25 = math.cos(_tmp8)
    _tmp26 = l2*math.cos(_tmp4)
    _out_0_0 = _k0 * (_tmp18 + _tmp19) - _tmp24 * (_tmp22 + _tmp23)
    _out_0_1 = _tmp12 + _tmp24 * (_tmp23 - _tmp22)
    _out_1_0 = _tmp20*(_tmp14 + _tmp21) + _tmp24*(_tmp13 + _tmp25)
    _out_1_1 = _k1 * (_tmp13 - _tmp25) - _tmp17
    _out_1_2 = -_tmp17
    _out_2_1 = _tmp26 + l1*math.cos(th2)
    return [_out_0_0, _out_0_1, _tmp12, _out_1_0, _out_1_1, _out_1_2, 0, _out_2_1, _tmp26]


def _arm_decoupling_rows(_q, _eta, _p):
    """arm_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = _tmp0 + th2
    _tmp4 = th2 + th3
    _tmp5 = _tmp0 + _tmp4
    _tmp8 = _tmp0 - th2
    _tmp10 = _tmp8 - th3
    _tmp18 = np.sin(_tmp10)
    _tmp19 = np.sin(_tmp5)
    _tmp20 = (1/2)*l2
    _tmp12 = _tmp20*(_tmp18 - _tmp19)
    _tmp13 = np.cos(_tmp1)
    _tmp14 = np.cos(_tmp5)
    _tmp21 = np.cos(_tmp10)
    _tmp17 = _tmp20 * (_tmp21 - _tmp14)
    _tmp22 = np.sin(_tmp1)
    _tmp23 = np.sin(_tmp8)
    _tmp24 = (1/2)*l1
    _tmp25 = np.cos(_tmp8)
    _tmp26 = l2*np.cos(_tmp4)
    _out_0_0 = -_tmp20*(_tmp18 + _tmp19) - _tmp24*(_tmp22 + _tmp23)
    _out_0_1 = _tmp12 + _tmp24 * (_tmp23 - _tmp22)
    _out_1_0 = _tmp20*(_tmp14 + _tmp21) + _tmp24*(_tmp13 + _tmp25)
    _out_1_1 = 1 / 2 * l1 * (_tmp13 - _tmp25) - _tmp17
    _out_1_2 = -_tmp17
    _out_2_1 = _tmp26 + l1*np.cos(th2)
    return [_out_0_0, _out_0_1, _tmp12, _out_1_0, _out_1_1, _out_1_2, 0, _out_2_1, _tmp26]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_ARM_DECOUPLING_PACK = struct.Struct("9d").pack_into


def arm_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (arm).

    Returns shape (..., 3, 3). Operations after CSE: 44.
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
            return _batched(_arm_decoupling_rows, (_q, _eta, _p,), (3, 3))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _ARM_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _arm_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_arm_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3, 3))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _ARM_DECOUPLING_CONSTANTS[0]
        _ARM_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3, 3))
    _ARM_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _arm_drift_constants(_p):
    """The terms of arm_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp4 = (r*r)
    _tmp5 = 1.0/b
    _tmp8 = 1.0/(b*b)
    _tmp39 = _tmp4*_tmp8
    _tmp41 = _tmp5*r
    _k0 = 1 / 2 * _tmp4 * _tmp5
    return (_tmp4, _tmp5, _tmp8, _tmp39, _tmp41, _k0,)


#: (p, _arm_drift_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_DRIFT_CONSTANTS = [(None, (), None)]


def _arm_drift_single(_q, _eta, _p):
    """arm_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, _, _, _, = _p
    _c = _ARM_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_DRIFT_CONSTANTS[0] = (_p[:], _arm_drift_constants(_p), None)
    _tmp4, _tmp5, _tmp8, _tmp39, _tmp41, _k0, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = math.cos(phi)
    _tmp38 = _tmp0 + _tmp1 - 2.0*theta_l_dot*theta_r_dot
    _tmp47 = _tmp38*_tmp39
    _tmp10 = -_tmp47*l
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp18 = (th2_dot*th2_dot)
    _tmp40 = theta_l_dot - theta_r_dot
    _tmp48 = _tmp40*_tmp41
    _tmp20 = 1 / 2 * _tmp18 + 1 / 2 * _tmp47 + 1 / 2 * th1_dot * (th1_dot - 2.0 * _tmp48)
    _tmp43 = th1_dot - _tmp48
    _tmp21 = _tmp20 + _tmp43*th2_dot
    _tmp23 = _tmp11 - th2
    _tmp44 = _tmp48 - th1_dot
    _tmp24 = _tmp20 + _tmp44*th2_dot
    _tmp26 = th2 + th3
    _tmp27 = _tmp11 + _tmp26
    _tmp32 = (th3_dot*th3_dot)
    _tmp45 = th2_dot*th3_dot
    _tmp34 = (1/2)*_tmp32 + _tmp45
    _tmp35 = l2*(-_tmp21 - _tmp34 + _tmp44*th3_dot)
    _tmp36 = _tmp23 - th3
    _tmp37 = l2*(-_tmp24 - _tmp34 + _tmp43*th3_dot)
    _tmp46 = _k0 * _tmp2
    _out_0_0 = _tmp10*_tmp7 + _tmp3*_tmp46 + _tmp35*math.cos(_tmp27) + _tmp37*math.cos(_tmp36) - l1*(_tmp21*math.cos(_tmp12) + _tmp24*math.cos(_tmp23))
    _out_1_0 = _tmp10*_tmp3 + _tmp35*math.sin(_tmp27) + _tmp37*math.sin(_tmp36) - _tmp46*_tmp7 - l1*(_tmp21*math.sin(_tmp12) + _tmp24*math.sin(_tmp23))
    _out_2_0 = -_tmp18*l1*math.sin(th2) - l2*(_tmp18 + _tmp32 + 2.0*_tmp45)*math.sin(_tmp26)
    return [_out_0_0, _out_1_0, _out_2_0]


def _arm_drift_rows(_q, _eta, _p):
    """arm_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp7 = np.cos(phi)
    _tmp8 = 1/b**2
    _tmp38 = _tmp0 + _tmp1 - 2*theta_l_dot*theta_r_dot
    _tmp39 = _tmp4*_tmp8
    _tmp47 = _tmp38*_tmp39
    _tmp10 = -_tmp47*l
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp18 = th2_dot**2
    _tmp40 = theta_l_dot - theta_r_dot
    _tmp41 = _tmp5*r
    _tmp48 = _tmp40*_tmp41
    _tmp20 = 1 / 2 * _tmp18 + 1 / 2 * _tmp47 + 1 / 2 * th1_dot * (th1_dot - 2 * _tmp48)
    _tmp43 = th1_dot - _tmp48
    _tmp21 = _tmp20 + _tmp43*th2_dot
    _tmp23 = _tmp11 - th2
    _tmp44 = _tmp48 - th1_dot
    _tmp24 = _tmp20 + _tmp44*th2_dot
    _tmp26 = th2 + th3
    _tmp27 = _tmp11 + _tmp26
    _tmp32 = th3_dot**2
    _tmp45 = th2_dot*th3_dot
    _tmp34 = (1/2)*_tmp32 + _tmp45
    _tmp35 = l2*(-_tmp21 - _tmp34 + _tmp44*th3_dot)
    _tmp36 = _tmp23 - th3
    _tmp37 = l2*(-_tmp24 - _tmp34 + _tmp43*th3_dot)
    _tmp46 = 1 / 2 * _tmp4 * _tmp5 * _tmp2
    _out_0_0 = _tmp10*_tmp7 + _tmp3*_tmp46 + _tmp35*np.cos(_tmp27) + _tmp37*np.cos(_tmp36) - l1*(_tmp21*np.cos(_tmp12) + _tmp24*np.cos(_tmp23))
    _out_1_0 = _tmp10*_tmp3 + _tmp35*np.sin(_tmp27) + _tmp37*np.sin(_tmp36) - _tmp46*_tmp7 - l1*(_tmp21*np.sin(_tmp12) + _tmp24*np.sin(_tmp23))
    _out_2_0 = -_tmp18*l1*np.sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp45)*np.sin(_tmp26)
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_ARM_DRIFT_PACK = struct.Struct("3d").pack_into


def arm_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (arm).

    Returns shape (..., 3). Operations after CSE: 99.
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
            return _batched(_arm_drift_rows, (_q, _eta, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _ARM_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _arm_drift_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_arm_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _ARM_DRIFT_CONSTANTS[0]
        _ARM_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _ARM_DRIFT_PACK(_out, 0, *_res)
    return _out


def _arm_det_decoupling_constants(_p):
    """The terms of arm_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _k0 = -l1 * l2
    return (_k0,)


#: (p, _arm_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _arm_det_decoupling_single(_q, _eta, _p):
    """arm_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _c = _ARM_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _arm_det_decoupling_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = _k0 * (l1 * math.cos(th2) + l2 * math.cos(th2 + th3)) * math.sin(th3)
    return [_out_0_0]


def _arm_det_decoupling_rows(_q, _eta, _p):
    """arm_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _out_0_0 = -l1*l2*(l1*np.cos(th2) + l2*np.cos(th2 + th3))*np.sin(th3)
    return [_out_0_0]


def arm_det_decoupling(q, eta, p):
    r"""Det Phi (arm).

    Returns shape (...). Operations after CSE: 11.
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
            return _batched(_arm_det_decoupling_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _ARM_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _arm_det_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_arm_det_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _ARM_DET_DECOUPLING_CONSTANTS[0]
        _ARM_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _arm_det_factors_single(_q, _eta, _p):
    """arm_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _out_2_0 = math.sin(th3)
    _out_3_0 = l1*math.cos(th2) + l2*math.cos(th2 + th3)
    return [l1, l2, _out_2_0, _out_3_0]


def _arm_det_factors_rows(_q, _eta, _p):
    """arm_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _out_2_0 = np.sin(th3)
    _out_3_0 = l1*np.cos(th2) + l2*np.cos(th2 + th3)
    return [l1, l2, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_ARM_DET_FACTORS_PACK = struct.Struct("4d").pack_into


def arm_det_factors(q, eta, p):
    r"""Factors of det Phi (arm), ordered as the manifest's singular_set.

    Returns shape (..., 4). Operations after CSE: 7.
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
            return _batched(_arm_det_factors_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _arm_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_arm_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    _out = _empty((4,))
    _ARM_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _arm_det_factors_D_q_single(_q, _eta, _p):
    """arm_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = l2*math.sin(th2 + th3)
    _out_2_5 = math.cos(th3)
    _out_3_4 = -_tmp0 - l1*math.sin(th2)
    _out_3_5 = -_tmp0
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_2_5, 0, 0, 0, 0, _out_3_4, _out_3_5]


def _arm_det_factors_D_q_rows(_q, _eta, _p):
    """arm_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = l2*np.sin(th2 + th3)
    _out_2_5 = np.cos(th3)
    _out_3_4 = -_tmp0 - l1*np.sin(th2)
    _out_3_5 = -_tmp0
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_2_5, 0, 0, 0, 0, _out_3_4, _out_3_5]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_ARM_DET_FACTORS_D_Q_PACK = struct.Struct("24d").pack_into


def arm_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (arm) with respect to q.

    Returns shape (..., 4, 6). Operations after CSE: 9.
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
            return _batched(_arm_det_factors_D_q_rows, (_q, _eta, _p,), (4, 6))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _arm_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_arm_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4, 6))[0]
    _out = _empty((4, 6))
    _ARM_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _task_output_constants(_p):
    """The terms of task_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp9 = r/b
    _tmp10 = _tmp9*l
    _tmp18 = (1/2)*l1
    _tmp24 = (1/2)*l2
    return (_k0, _tmp9, _tmp10, _tmp18, _tmp24,)


#: (p, _task_output_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OUTPUT_CONSTANTS = [(None, (), None)]


def _task_output_single(_q, _eta, _p):
    """task_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _c = _TASK_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OUTPUT_CONSTANTS[0] = (_p[:], _task_output_constants(_p), None)
    _k0, _tmp9, _tmp10, _tmp18, _tmp24, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = _k0 * (theta_l_dot + theta_r_dot)
    _tmp7 = math.sin(phi)
    _tmp8 = theta_l_dot - theta_r_dot
    _tmp27 = _tmp10*_tmp8
    _tmp11 = _tmp27*_tmp7 + _tmp5*_tmp6
    _tmp12 = _tmp6 * _tmp7 - _tmp27 * _tmp5
    _tmp13 = _tmp9*theta_r_dot
    _tmp14 = _tmp9*theta_l_dot
    _tmp28 = _tmp13 - _tmp14 + th1_dot
    _tmp16 = _tmp28 - th2_dot
    _tmp17 = _tmp0 - th2
    _tmp19 = _tmp28 + th2_dot
    _tmp20 = _tmp0 + th2
    _tmp21 = th2_dot + th3_dot
    _tmp22 = _tmp21 - _tmp28
    _tmp23 = _tmp17 - th3
    _tmp25 = _tmp21 + _tmp28
    _tmp26 = _tmp0 + _tmp2
    _out_2_0 = _tmp4*math.cos(_tmp0) + x_F
    _out_3_0 = _tmp4*math.sin(_tmp0) + y_F
    _out_4_0 = h + l1*math.sin(th2) + l2*math.sin(_tmp2)
    _out_7_0 = _tmp11 - _tmp18*(_tmp16*math.sin(_tmp17) + _tmp19*math.sin(_tmp20)) + _tmp24*(_tmp22*math.sin(_tmp23) - _tmp25*math.sin(_tmp26))
    _out_8_0 = _tmp12 + _tmp18 * (_tmp16 * math.cos(_tmp17) + _tmp19 * math.cos(_tmp20)) + _tmp24 * (_tmp25 * math.cos(_tmp26) - _tmp22 * math.cos(_tmp23))
    _out_9_0 = _tmp1*th2_dot + _tmp21*_tmp3
    return [x_F, y_F, _out_2_0, _out_3_0, _out_4_0, _tmp11, _tmp12, _out_7_0, _out_8_0, _out_9_0]


def _task_output_rows(_q, _eta, _p):
    """task_output over states: each argument a list of one array (or scalar) per entry."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp7 = np.sin(phi)
    _tmp8 = theta_l_dot - theta_r_dot
    _tmp9 = r/b
    _tmp10 = _tmp9*l
    _tmp27 = _tmp10*_tmp8
    _tmp11 = _tmp27*_tmp7 + _tmp5*_tmp6
    _tmp12 = _tmp6 * _tmp7 - _tmp27 * _tmp5
    _tmp13 = _tmp9*theta_r_dot
    _tmp14 = _tmp9*theta_l_dot
    _tmp28 = _tmp13 - _tmp14 + th1_dot
    _tmp16 = _tmp28 - th2_dot
    _tmp17 = _tmp0 - th2
    _tmp18 = (1/2)*l1
    _tmp19 = _tmp28 + th2_dot
    _tmp20 = _tmp0 + th2
    _tmp21 = th2_dot + th3_dot
    _tmp22 = _tmp21 - _tmp28
    _tmp23 = _tmp17 - th3
    _tmp24 = (1/2)*l2
    _tmp25 = _tmp21 + _tmp28
    _tmp26 = _tmp0 + _tmp2
    _out_2_0 = _tmp4*np.cos(_tmp0) + x_F
    _out_3_0 = _tmp4*np.sin(_tmp0) + y_F
    _out_4_0 = h + l1*np.sin(th2) + l2*np.sin(_tmp2)
    _out_7_0 = _tmp11 - _tmp18*(_tmp16*np.sin(_tmp17) + _tmp19*np.sin(_tmp20)) + _tmp24*(_tmp22*np.sin(_tmp23) - _tmp25*np.sin(_tmp26))
    _out_8_0 = _tmp12 + _tmp18 * (_tmp16 * np.cos(_tmp17) + _tmp19 * np.cos(_tmp20)) + _tmp24 * (_tmp25 * np.cos(_tmp26) - _tmp22 * np.cos(_tmp23))
    _out_9_0 = _tmp1*th2_dot + _tmp21*_tmp3
    return [x_F, y_F, _out_2_0, _out_3_0, _out_4_0, _tmp11, _tmp12, _out_7_0, _out_8_0, _out_9_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OUTPUT_PACK = struct.Struct("10d").pack_into


def task_output(q, eta, p):
    r"""Mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r.

    Returns shape (..., 10). Operations after CSE: 80.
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
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_output_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (10,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_OUTPUT_CONSTANTS[0]
        _TASK_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((10,))
    _TASK_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _task_decoupling_constants(_p):
    """The terms of task_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp4 = 1.0/b
    _tmp40 = 2.0*_tmp4*l
    _tmp42 = (1/2)*r
    _tmp46 = _tmp4*_tmp42
    _tmp47 = (1/2)*l2
    _k0 = 1 / 2 * r
    _k1 = 1 / 2 * l1
    return (_tmp4, _tmp40, _tmp42, _tmp46, _tmp47, _k0, _k1,)


#: (p, _task_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _c = _TASK_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DECOUPLING_CONSTANTS[0] = (_p[:], _task_decoupling_constants(_p), None)
    _tmp4, _tmp40, _tmp42, _tmp46, _tmp47, _k0, _k1, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp41 = _tmp3*_tmp40
    _tmp7 = _tmp42*(_tmp0 + _tmp41)
    _tmp43 = _tmp0*_tmp40
    _tmp10 = _tmp42*(_tmp3 + _tmp43)
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = math.sin(_tmp12)
    _tmp16 = _tmp11 - th2
    _tmp17 = math.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = math.sin(_tmp19)
    _tmp22 = _tmp16 - th3
    _tmp23 = math.sin(_tmp22)
    _tmp44 = l1*(_tmp13 + _tmp17)
    _tmp45 = l2*(_tmp20 + _tmp23)
    _tmp24 = _tmp46*(_tmp44 + _tmp45)
    _tmp31 = _tmp47 * (_tmp23 - _tmp20)
    _tmp32 = math.cos(_tmp12)
    _tmp33 = math.cos(_tmp16)
    _tmp34 = math.cos(_tmp19)
    _tmp35 = math.cos(_tmp22)
    _tmp48 = l1*(_tmp32 + _tmp33)
    _tmp49 = l2*(_tmp34 + _tmp35)
    _tmp36 = _tmp46*(_tmp48 + _tmp49)
    _tmp39 = _tmp47 * (_tmp35 - _tmp34)
    _tmp50 = _tmp0 - _tmp41
    _tmp51 = _tmp3 - _tmp43
    _tmp52 = l2*math.cos(_tmp18)
    _out_0_1 = _tmp42*_tmp50
    _out_1_0 = _tmp42*_tmp51
    _out_2_0 = _tmp24 + _tmp7
    _out_2_1 = _k0 * _tmp50 - _tmp24
    _out_2_2 = -1/2*_tmp44 - 1/2*_tmp45
    _out_2_3 = _tmp31 + _k1 * (_tmp17 - _tmp13)
    _out_3_0 = _k0 * _tmp51 - _tmp36
    _out_3_1 = _tmp10 + _tmp36
    _out_3_2 = (1/2)*_tmp48 + (1/2)*_tmp49
    _out_3_3 = _k1 * (_tmp32 - _tmp33) - _tmp39
    _out_3_4 = -_tmp39
    _out_4_3 = _tmp52 + l1*math.cos(th2)
    return [_tmp7, _out_0_1, 0, 0, 0, _out_1_0, _tmp10, 0, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _tmp31, _out_3_0, _out_3_1, _out_3_2, _out_3_3, _out_3_4, 0, 0, 0, _out_4_3, _tmp52]


def _task_decoupling_rows(_q, _eta, _p):
    """task_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp40 = 2*_tmp4*l
    _tmp41 = _tmp3*_tmp40
    _tmp42 = (1/2)*r
    _tmp7 = _tmp42*(_tmp0 + _tmp41)
    _tmp43 = _tmp0*_tmp40
    _tmp10 = _tmp42*(_tmp3 + _tmp43)
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = np.sin(_tmp12)
    _tmp16 = _tmp11 - th2
    _tmp17 = np.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = np.sin(_tmp19)
    _tmp22 = _tmp16 - th3
    _tmp23 = np.sin(_tmp22)
    _tmp44 = l1*(_tmp13 + _tmp17)
    _tmp45 = l2*(_tmp20 + _tmp23)
    _tmp46 = _tmp4*_tmp42
    _tmp24 = _tmp46*(_tmp44 + _tmp45)
    _tmp47 = (1/2)*l2
    _tmp31 = _tmp47 * (_tmp23 - _tmp20)
    _tmp32 = np.cos(_tmp12)
    _tmp33 = np.cos(_tmp16)
    _tmp34 = np.cos(_tmp19)
    _tmp35 = np.cos(_tmp22)
    _tmp48 = l1*(_tmp32 + _tmp33)
    _tmp49 = l2*(_tmp34 + _tmp35)
    _tmp36 = _tmp46*(_tmp48 + _tmp49)
    _tmp39 = _tmp47 * (_tmp35 - _tmp34)
    _tmp50 = _tmp0 - _tmp41
    _tmp51 = _tmp3 - _tmp43
    _tmp52 = l2*np.cos(_tmp18)
    _out_0_1 = _tmp42*_tmp50
    _out_1_0 = _tmp42*_tmp51
    _out_2_0 = _tmp24 + _tmp7
    _out_2_1 = 1 / 2 * r * _tmp50 - _tmp24
    _out_2_2 = -1/2*_tmp44 - 1/2*_tmp45
    _out_2_3 = _tmp31 + 1 / 2 * l1 * (_tmp17 - _tmp13)
    _out_3_0 = 1 / 2 * r * _tmp51 - _tmp36
    _out_3_1 = _tmp10 + _tmp36
    _out_3_2 = (1/2)*_tmp48 + (1/2)*_tmp49
    _out_3_3 = 1 / 2 * l1 * (_tmp32 - _tmp33) - _tmp39
    _out_3_4 = -_tmp39
    _out_4_3 = _tmp52 + l1*np.cos(th2)
    return [_tmp7, _out_0_1, 0, 0, 0, _out_1_0, _tmp10, 0, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _tmp31, _out_3_0, _out_3_1, _out_3_2, _out_3_3, _out_3_4, 0, 0, 0, _out_4_3, _tmp52]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DECOUPLING_PACK = struct.Struct("25d").pack_into


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 5, 5). Operations after CSE: 77.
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
            return _batched(_task_decoupling_rows, (_q, _eta, _p,), (5, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (5, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_DECOUPLING_CONSTANTS[0]
        _TASK_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 5))
    _TASK_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _task_drift_constants(_p):
    """The terms of task_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp4 = (r*r)
    _tmp5 = 1.0/b
    _tmp8 = 1.0/(b*b)
    _tmp41 = _tmp4*_tmp8
    _k0 = 1 / 2 * _tmp4 * _tmp5
    _tmp44 = _tmp5*r
    return (_tmp4, _tmp5, _tmp8, _tmp41, _k0, _tmp44,)


#: (p, _task_drift_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DRIFT_CONSTANTS = [(None, (), None)]


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, _, _, _, = _p
    _c = _TASK_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DRIFT_CONSTANTS[0] = (_p[:], _task_drift_constants(_p), None)
    _tmp4, _tmp5, _tmp8, _tmp41, _k0, _tmp44, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = math.cos(phi)
    _tmp40 = _tmp0 + _tmp1 - 2.0*theta_l_dot*theta_r_dot
    _tmp49 = _tmp40*_tmp41
    _tmp10 = -_tmp49*l
    _tmp42 = _k0 * _tmp2
    _tmp11 = _tmp10*_tmp7 + _tmp3*_tmp42
    _tmp12 = _tmp10*_tmp3 - _tmp42*_tmp7
    _tmp13 = phi + th1
    _tmp14 = _tmp13 - th2
    _tmp20 = (th2_dot*th2_dot)
    _tmp43 = theta_l_dot - theta_r_dot
    _tmp50 = _tmp43*_tmp44
    _tmp22 = 1 / 2 * _tmp20 + 1 / 2 * _tmp49 + 1 / 2 * th1_dot * (th1_dot - 2.0 * _tmp50)
    _tmp46 = _tmp50 - th1_dot
    _tmp23 = _tmp22 + _tmp46*th2_dot
    _tmp25 = _tmp13 + th2
    _tmp47 = th1_dot - _tmp50
    _tmp26 = _tmp22 + _tmp47*th2_dot
    _tmp28 = _tmp14 - th3
    _tmp33 = (th3_dot*th3_dot)
    _tmp48 = th2_dot*th3_dot
    _tmp35 = (1/2)*_tmp33 + _tmp48
    _tmp36 = l2*(-_tmp23 - _tmp35 + _tmp47*th3_dot)
    _tmp37 = th2 + th3
    _tmp38 = _tmp13 + _tmp37
    _tmp39 = l2*(-_tmp26 - _tmp35 + _tmp46*th3_dot)
    _out_2_0 = _tmp11 + _tmp36*math.cos(_tmp28) + _tmp39*math.cos(_tmp38) - l1*(_tmp23*math.cos(_tmp14) + _tmp26*math.cos(_tmp25))
    _out_3_0 = _tmp12 + _tmp36*math.sin(_tmp28) + _tmp39*math.sin(_tmp38) - l1*(_tmp23*math.sin(_tmp14) + _tmp26*math.sin(_tmp25))
    _out_4_0 = -_tmp20*l1*math.sin(th2) - l2*(_tmp20 + _tmp33 + 2.0*_tmp48)*math.sin(_tmp37)
    return [_tmp11, _tmp12, _out_2_0, _out_3_0, _out_4_0]


def _task_drift_rows(_q, _eta, _p):
    """task_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp7 = np.cos(phi)
    _tmp8 = 1/b**2
    _tmp40 = _tmp0 + _tmp1 - 2*theta_l_dot*theta_r_dot
    _tmp41 = _tmp4*_tmp8
    _tmp49 = _tmp40*_tmp41
    _tmp10 = -_tmp49*l
    _tmp42 = 1 / 2 * _tmp4 * _tmp5 * _tmp2
    _tmp11 = _tmp10*_tmp7 + _tmp3*_tmp42
    _tmp12 = _tmp10*_tmp3 - _tmp42*_tmp7
    _tmp13 = phi + th1
    _tmp14 = _tmp13 - th2
    _tmp20 = th2_dot**2
    _tmp43 = theta_l_dot - theta_r_dot
    _tmp44 = _tmp5*r
    _tmp50 = _tmp43*_tmp44
    _tmp22 = 1 / 2 * _tmp20 + 1 / 2 * _tmp49 + 1 / 2 * th1_dot * (th1_dot - 2 * _tmp50)
    _tmp46 = _tmp50 - th1_dot
    _tmp23 = _tmp22 + _tmp46*th2_dot
    _tmp25 = _tmp13 + th2
    _tmp47 = th1_dot - _tmp50
    _tmp26 = _tmp22 + _tmp47*th2_dot
    _tmp28 = _tmp14 - th3
    _tmp33 = th3_dot**2
    _tmp48 = th2_dot*th3_dot
    _tmp35 = (1/2)*_tmp33 + _tmp48
    _tmp36 = l2*(-_tmp23 - _tmp35 + _tmp47*th3_dot)
    _tmp37 = th2 + th3
    _tmp38 = _tmp13 + _tmp37
    _tmp39 = l2*(-_tmp26 - _tmp35 + _tmp46*th3_dot)
    _out_2_0 = _tmp11 + _tmp36*np.cos(_tmp28) + _tmp39*np.cos(_tmp38) - l1*(_tmp23*np.cos(_tmp14) + _tmp26*np.cos(_tmp25))
    _out_3_0 = _tmp12 + _tmp36*np.sin(_tmp28) + _tmp39*np.sin(_tmp38) - l1*(_tmp23*np.sin(_tmp14) + _tmp26*np.sin(_tmp25))
    _out_4_0 = -_tmp20*l1*np.sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp48)*np.sin(_tmp37)
    return [_tmp11, _tmp12, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DRIFT_PACK = struct.Struct("5d").pack_into


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 5). Operations after CSE: 99.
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
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_drift_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_DRIFT_CONSTANTS[0]
        _TASK_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _TASK_DRIFT_PACK(_out, 0, *_res)
    return _out


def _task_det_decoupling_constants(_p):
    """The terms of task_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, _, r, _, = _p
    _k0 = -l * l1 * l2 * (r * r)
    return (_k0,)


#: (p, _task_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, b, _, _, = _p
    _c = _TASK_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _task_det_decoupling_constants(_p), None)
    _k0, = _c[1]
    _out_0_0 = _k0 * (l1 * math.cos(th2) + l2 * math.cos(th2 + th3)) * math.sin(th3) / b
    return [_out_0_0]


def _task_det_decoupling_rows(_q, _eta, _p):
    """task_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _out_0_0 = -l*l1*l2*r**2*(l1*np.cos(th2) + l2*np.cos(th2 + th3))*np.sin(th3)/b
    return [_out_0_0]


def task_det_decoupling(q, eta, p):
    r"""Det Phi (task).

    Returns shape (...). Operations after CSE: 15.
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
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _out_3_0 = math.sin(th3)
    _out_5_0 = l1*math.cos(th2) + l2*math.cos(th2 + th3)
    return [l, l1, l2, _out_3_0, r, _out_5_0, b]


def _task_det_factors_rows(_q, _eta, _p):
    """task_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _out_3_0 = np.sin(th3)
    _out_5_0 = l1*np.cos(th2) + l2*np.cos(th2 + th3)
    return [l, l1, l2, _out_3_0, r, _out_5_0, b]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DET_FACTORS_PACK = struct.Struct("7d").pack_into


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 7). Operations after CSE: 7.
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
            return _batched(_task_det_factors_rows, (_q, _eta, _p,), (7,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (7,))[0]
    _out = _empty((7,))
    _TASK_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _task_det_factors_D_q_single(_q, _eta, _p):
    """task_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = l2*math.sin(th2 + th3)
    _out_3_5 = math.cos(th3)
    _out_5_4 = -_tmp0 - l1*math.sin(th2)
    _out_5_5 = -_tmp0
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_5_4, _out_5_5, 0, 0, 0, 0, 0, 0]


def _task_det_factors_D_q_rows(_q, _eta, _p):
    """task_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = l2*np.sin(th2 + th3)
    _out_3_5 = np.cos(th3)
    _out_5_4 = -_tmp0 - l1*np.sin(th2)
    _out_5_5 = -_tmp0
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_3_5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _out_5_4, _out_5_5, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_DET_FACTORS_D_Q_PACK = struct.Struct("42d").pack_into


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 7, 6). Operations after CSE: 9.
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
            return _batched(_task_det_factors_D_q_rows, (_q, _eta, _p,), (7, 6))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _task_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (7, 6))[0]
    _out = _empty((7, 6))
    _TASK_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _task_linearizing_torque_constants(_p):
    """The terms of task_linearizing_torque that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, I2_xz, _, l2, lc2, l, b, r, _, = _p
    _tmp4 = 1.0/b
    _tmp246 = 2.0*_tmp4
    _tmp247 = _tmp246*l
    _tmp360 = (1/2)*r
    _tmp253 = _tmp360*_tmp4
    _tmp254 = (1/2)*l2
    _tmp50 = (r*r)
    _tmp53 = 1.0/(b*b)
    _tmp258 = _tmp50*_tmp53
    _tmp259 = _tmp258*l
    _tmp260 = (1/2)*_tmp4
    _k0 = _tmp260 * _tmp50
    _tmp263 = (1/2)*_tmp53
    _tmp264 = _tmp263*_tmp50
    _tmp267 = _tmp4*r
    _tmp273 = l1*m2
    _tmp91 = _tmp273 + lc1*m1
    _tmp274 = (lc1*lc1)*m1
    _tmp275 = m1 + m2 + mt
    _tmp276 = 2.0*_tmp275
    _tmp277 = (l1*l1)
    _tmp278 = (lc2*lc2)
    _tmp279 = m2*(_tmp277 + _tmp278)
    _tmp110 = _tmp263*(2.0*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2.0*It_zz + _tmp274 + _tmp276*(l*l) + _tmp279)
    _tmp280 = _tmp278*m2
    _tmp111 = I2_zz - I2_xx + _tmp280
    _tmp116 = _tmp274 + _tmp277*m2
    _tmp117 = I1_zz - I1_xx + _tmp116
    _tmp283 = lc2*m2
    _tmp288 = _tmp273*lc2
    _tmp289 = 2.0*_tmp288
    _tmp293 = 4.0*_tmp110
    _k1 = 2.0 * _tmp53
    _tmp298 = _tmp275 + m0
    _k2 = 1 / 4 * _tmp50
    _tmp137 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp274 + (1/2)*_tmp279
    _tmp307 = _tmp91*l
    _k3 = -I1_xy
    _tmp165 = I2_yy + _tmp280
    _k4 = _tmp276 * l
    _tmp319 = _tmp283*l
    _k5 = 2.0 * I2_xz
    _k6 = 2.0 * I1_xz
    _k7 = _tmp4 * _tmp50
    _k8 = _tmp246 * _tmp288
    _tmp359 = (1/4)*_tmp4
    _k9 = 1 / 2 * r
    _k10 = 1 / 2 * l1
    _k11 = I1_yy + _tmp116 + _tmp165
    _k12 = 2.0 * _tmp4 * l
    return (_tmp4, _tmp246, _tmp247, _tmp360, _tmp253, _tmp254, _tmp50, _tmp53, _tmp258, _tmp259, _tmp260, _k0, _tmp263, _tmp264, _tmp267, _tmp273, _tmp91, _tmp274, _tmp275, _tmp276, _tmp277, _tmp278, _tmp279, _tmp110, _tmp280, _tmp111, _tmp116, _tmp117, _tmp283, _tmp288, _tmp289, _tmp293, _k1, _tmp298, _k2, _tmp137, _tmp307, _k3, _tmp165, _k4, _tmp319, _k5, _k6, _k7, _k8, _tmp359, _k9, _k10, _k11, _k12,)


#: (p, _task_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, I1_xz, I1_yz, l1, _, _, _, _, _, I2_xy, I2_xz, I2_yz, l2, _, l, _, r, g, = _p
    _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _task_linearizing_torque_constants(_p), None)
    _tmp4, _tmp246, _tmp247, _tmp360, _tmp253, _tmp254, _tmp50, _tmp53, _tmp258, _tmp259, _tmp260, _k0, _tmp263, _tmp264, _tmp267, _tmp273, _tmp91, _tmp274, _tmp275, _tmp276, _tmp277, _tmp278, _tmp279, _tmp110, _tmp280, _tmp111, _tmp116, _tmp117, _tmp283, _tmp288, _tmp289, _tmp293, _k1, _tmp298, _k2, _tmp137, _tmp307, _k3, _tmp165, _k4, _tmp319, _k5, _k6, _k7, _k8, _tmp359, _k9, _k10, _k11, _k12, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp248 = _tmp247*_tmp3
    _tmp8 = _tmp360*(_tmp0 + _tmp248)
    _tmp250 = _tmp0*_tmp247
    _tmp11 = _tmp360*(_tmp250 + _tmp3)
    _tmp12 = th1 + th2
    _tmp13 = _tmp12 + phi
    _tmp14 = math.sin(_tmp13)
    _tmp17 = th1 - th2
    _tmp18 = _tmp17 + phi
    _tmp19 = math.sin(_tmp18)
    _tmp20 = th2 + th3
    _tmp21 = _tmp20 + th1
    _tmp22 = _tmp21 + phi
    _tmp23 = math.sin(_tmp22)
    _tmp25 = _tmp18 - th3
    _tmp26 = math.sin(_tmp25)
    _tmp251 = l1*(_tmp14 + _tmp19)
    _tmp252 = l2*(_tmp23 + _tmp26)
    _tmp27 = _tmp253*(_tmp251 + _tmp252)
    _tmp34 = _tmp254 * (_tmp26 - _tmp23)
    _tmp35 = math.cos(_tmp13)
    _tmp36 = math.cos(_tmp18)
    _tmp37 = math.cos(_tmp22)
    _tmp38 = math.cos(_tmp25)
    _tmp255 = l1*(_tmp35 + _tmp36)
    _tmp256 = l2*(_tmp37 + _tmp38)
    _tmp39 = _tmp253*(_tmp255 + _tmp256)
    _tmp42 = _tmp254 * (_tmp38 - _tmp37)
    _tmp43 = math.cos(th2)
    _tmp45 = math.cos(_tmp20)
    _tmp47 = (theta_l_dot*theta_l_dot)
    _tmp48 = (theta_r_dot*theta_r_dot)
    _tmp49 = _tmp47 - _tmp48
    _tmp361 = theta_l_dot*theta_r_dot
    _tmp374 = 2.0*_tmp361
    _tmp257 = _tmp47 - _tmp374 + _tmp48
    _tmp56 = -_tmp257*_tmp259
    _tmp261 = _k0 * _tmp49
    _tmp57 = _tmp0*_tmp56 + _tmp261*_tmp3
    _tmp58 = _tmp3 * _tmp56 - _tmp0 * _tmp261
    _tmp64 = (th2_dot*th2_dot)
    _tmp262 = (1/2)*_tmp64
    _tmp362 = theta_l_dot - theta_r_dot
    _tmp363 = _tmp267*_tmp362
    _tmp269 = (1/2)*th1_dot
    _tmp71 = _tmp257 * _tmp264 + _tmp262 + _tmp269 * (th1_dot - 2.0 * _tmp363)
    _tmp376 = _tmp363 - th1_dot
    _tmp385 = _tmp376*th2_dot
    _tmp72 = _tmp385 + _tmp71
    _tmp74 = _tmp71 - _tmp385
    _tmp80 = (th3_dot*th3_dot)
    _tmp272 = th2_dot*th3_dot
    _tmp83 = _tmp272 + (1/2)*_tmp80
    _tmp386 = _tmp376*th3_dot
    _tmp84 = l2*(-_tmp386 - _tmp72 - _tmp83)
    _tmp85 = l2*(_tmp386 - _tmp74 - _tmp83)
    _tmp86 = math.sin(th2)
    _tmp87 = math.sin(_tmp20)
    _tmp89 = math.sin(th1)
    _tmp281 = 2.0*th2
    _tmp113 = _tmp281 + 2.0*th3
    _tmp114 = math.cos(_tmp113)
    _tmp118 = math.cos(_tmp281)
    _tmp120 = math.sin(_tmp281)
    _tmp122 = math.sin(_tmp113)
    _tmp124 = math.cos(th1)
    _tmp282 = _tmp43*_tmp91
    _tmp284 = _tmp283*_tmp45
    _tmp285 = _tmp282 + _tmp284
    _tmp286 = _tmp124*_tmp285
    _tmp287 = _tmp286*l
    _tmp290 = _tmp289*_tmp43
    _tmp291 = I1_xz*_tmp120 + I2_xz*_tmp122
    _tmp292 = _tmp290*_tmp45 + _tmp291
    _tmp130 = _tmp258*(2.0*_tmp287 + _tmp292)
    _tmp294 = _tmp111*_tmp114
    _tmp295 = _tmp117*_tmp118
    _tmp296 = _tmp294 + _tmp295
    _tmp297 = _k1 * _tmp296
    _tmp364 = _tmp293 + _tmp297
    _tmp131 = _tmp130 + _k2 * (_tmp298 + _tmp364)
    _tmp134 = _k2 * (_tmp298 - _tmp364) - _tmp130
    _tmp138 = _tmp267*(_tmp137 + _tmp287 + _tmp292)
    _tmp299 = _tmp296*_tmp4
    _tmp300 = _tmp285*_tmp89
    _tmp139 = -_tmp138 - _tmp360*(_tmp299 + _tmp300)
    _tmp301 = I2_yz*_tmp45
    _tmp302 = _tmp283*_tmp89
    _tmp303 = I2_xy + _tmp302*l
    _tmp148 = _tmp267*(_tmp301 + _tmp303*_tmp87)
    _tmp304 = _tmp124*_tmp360
    _tmp305 = _tmp283*_tmp304*_tmp87
    _tmp149 = _tmp148 - _tmp305
    _tmp306 = I1_yz*_tmp43
    _tmp153 = _tmp267*(_tmp306 + _tmp86*(I1_xy + _tmp307*_tmp89))
    _tmp308 = _tmp86*_tmp91
    _tmp309 = _tmp304*_tmp308
    _tmp154 = _tmp149 + _tmp153 - _tmp309
    _tmp155 = _tmp138 + _tmp360*(_tmp299 - _tmp300)
    _tmp156 = _tmp148 + _tmp305
    _tmp157 = -_tmp153 - _tmp156 - _tmp309
    _tmp161 = _tmp281 + th3
    _tmp162 = I2_xy*_tmp87 + _tmp301
    _tmp163 = _k3 * _tmp86 - _tmp162 - _tmp306
    _tmp310 = math.cos(th3)
    _tmp311 = _tmp288*_tmp310
    _tmp166 = _tmp165 + _tmp311
    _tmp312 = I2_yz*_tmp87
    _tmp171 = _tmp246*(_tmp303*_tmp45 - _tmp312)
    _tmp313 = _tmp124*_tmp284
    _tmp172 = _tmp171 - _tmp313
    _tmp175 = _tmp286 - _tmp247 * _tmp300
    _tmp179 = _tmp20 - th1
    _tmp314 = _tmp91*math.cos(_tmp17)
    _tmp315 = _tmp283*math.cos(_tmp179)
    _tmp181 = _tmp314 + _tmp315
    _tmp316 = _tmp91*math.cos(_tmp12)
    _tmp317 = _tmp283*math.cos(_tmp21)
    _tmp184 = _tmp316 + _tmp317
    _tmp185 = _tmp181 + _tmp184 + _k4
    _tmp318 = _tmp302*_tmp87
    _tmp320 = 2.0*_tmp124
    _tmp321 = _tmp111*_tmp122
    _tmp322 = _k5 * _tmp114
    _tmp366 = _tmp321 - _tmp322
    _tmp324 = _tmp319*_tmp320*_tmp87 + _tmp366
    _tmp367 = _tmp324*_tmp4
    _tmp197 = _tmp318 + _tmp367
    _tmp325 = I1_xy*_tmp43 - I1_yz*_tmp86
    _tmp199 = _tmp246*_tmp325
    _tmp201 = math.sin(_tmp21)
    _tmp203 = math.sin(_tmp179)
    _tmp326 = _tmp319*(_tmp201 + _tmp203)
    _tmp204 = _tmp246*(_tmp326 + _tmp366)
    _tmp205 = _tmp204 - _tmp317
    _tmp327 = math.sin(_tmp161)
    _tmp328 = math.sin(th3)
    _tmp329 = _tmp288*(_tmp327 + _tmp328)
    _tmp209 = _tmp246*_tmp329
    _tmp210 = _tmp205 + _tmp209 + _tmp315
    _tmp220 = math.sin(_tmp17)
    _tmp222 = math.sin(_tmp12)
    _tmp330 = _tmp307 * (_tmp222 - _tmp220)
    _tmp331 = _tmp117 * _tmp120 - _k6 * _tmp118 + _tmp289 * _tmp327
    _tmp223 = _tmp246*(_tmp330 + _tmp331)
    _tmp224 = _tmp181 + _tmp205 + _tmp223 - _tmp316
    _tmp226 = -_tmp171 - _tmp313
    _tmp332 = _tmp247*_tmp89
    _tmp227 = _tmp282*_tmp332 + _tmp286
    _tmp228 = _tmp227 + _tmp284*_tmp332
    _tmp230 = _tmp318 - _tmp367
    _tmp231 = _tmp204 - _tmp315
    _tmp232 = _tmp209 + _tmp231 + _tmp317
    _tmp234 = _tmp184 + _tmp223 + _tmp231 - _tmp314
    _tmp236 = I2_xy*_tmp45 - _tmp312
    _tmp240 = _tmp329 + _tmp366
    _tmp241 = _tmp331 + _tmp366
    _tmp333 = _tmp0 - _tmp248
    _tmp334 = _tmp3 - _tmp250
    _tmp335 = _tmp45*l2
    _tmp336 = _tmp64*l1
    _tmp337 = 2.0*_tmp272 + _tmp80
    _tmp338 = _k7 * _tmp300
    _tmp341 = (1/2)*_tmp337
    _tmp343 = _tmp185*_tmp264
    _tmp368 = _tmp175*th1_dot
    _tmp344 = _tmp210*th3_dot + _tmp224*th2_dot - 2.0*_tmp368
    _tmp345 = _k8 * _tmp43 * _tmp87
    _tmp346 = 2.0*th3_dot
    _tmp347 = _tmp308*_tmp89
    _tmp348 = _tmp307*_tmp320*_tmp86 + _tmp331
    _tmp349 = 2.0*th2_dot
    _tmp350 = _tmp228*th1_dot
    _tmp351 = _tmp232*th3_dot + _tmp234*th2_dot + 2.0*_tmp350
    _tmp353 = _tmp241*th2_dot
    _tmp354 = _tmp290*_tmp87
    _tmp355 = (1/2)*(th1_dot*th1_dot)
    _tmp356 = _tmp258*_tmp361
    _tmp357 = _tmp45*g
    _tmp369 = _tmp362*r
    _tmp358 = -4.0*_tmp369*th1_dot
    _tmp372 = _tmp348*_tmp4
    _tmp378 = _tmp334*_tmp360
    _tmp381 = _tmp253*_tmp362
    _tmp382 = _tmp354 + _tmp366
    _Phi_0_1 = _tmp333*_tmp360
    _Phi_2_0 = _tmp27 + _tmp8
    _Phi_2_1 = _k9 * _tmp333 - _tmp27
    _Phi_2_2 = -1/2*_tmp251 - 1/2*_tmp252
    _Phi_2_3 = _tmp34 + _k10 * (_tmp19 - _tmp14)
    _Phi_3_0 = _tmp378 - _tmp39
    _Phi_3_1 = _tmp11 + _tmp39
    _Phi_3_2 = (1/2)*_tmp255 + (1/2)*_tmp256
    _Phi_3_3 = _k10 * (_tmp35 - _tmp36) - _tmp42
    _Phi_3_4 = -_tmp42
    _Phi_4_3 = _tmp335 + _tmp43*l1
    _drift_2_0 = _tmp37*_tmp85 + _tmp38*_tmp84 + _tmp57 - l1*(_tmp35*_tmp74 + _tmp36*_tmp72)
    _drift_3_0 = _tmp23*_tmp85 + _tmp26*_tmp84 + _tmp58 - l1*(_tmp14*_tmp74 + _tmp19*_tmp72)
    _drift_4_0 = -_tmp336*_tmp86 - _tmp87*l2*(_tmp337 + _tmp64)
    _Mr_0_0 = _tmp131 + _tmp338
    _Mr_1_1 = _tmp131 - _tmp338
    _Mr_1_4 = -_tmp156
    _Mr_2_2 = _tmp137 + _tmp288*(_tmp310 + math.cos(_tmp161)) + _tmp291 + (1/2)*_tmp294 + (1/2)*_tmp295
    _Mr_2_4 = -_tmp162
    _Mr_3_3 = _k11 + 2.0 * _tmp311
    _Mr_4_1 = -_tmp156
    _Mr_4_2 = -_tmp162
    _Vr_0_0 = r * (_tmp172 * _tmp341 + _tmp262 * (_tmp172 + _tmp199 + _tmp282 * (_k12 * _tmp89 - _tmp124)) + _tmp269 * (_tmp346 * (_tmp197 + _tmp345) + _tmp349 * (_tmp197 + _tmp347 + _tmp372) - _tmp368) + _tmp343 * (_tmp361 - _tmp48) - _tmp344 * _tmp381)
    _Vr_1_0 = r*(_tmp226*_tmp341 + _tmp262*(-_tmp171 - _tmp199 - _tmp227) + _tmp269*(_tmp346*(_tmp230 - _tmp345) + _tmp349*(_tmp230 + _tmp347 - _tmp372) - _tmp350) + _tmp343*(_tmp361 - _tmp47) + _tmp351*_tmp381)
    _Vr_2_0 = -_tmp236 * _tmp337 - _tmp259 * _tmp300 * _tmp374 + _tmp260 * (2.0 * _tmp369 * (_tmp240 * th3_dot + _tmp353) + _tmp50 * (_tmp228 * _tmp48 - _tmp175 * _tmp47)) + _tmp64 * (-_tmp236 - _tmp325) + th1_dot * (-_tmp353 - _tmp382 * th3_dot)
    _Vr_3_0 = _tmp241 * _tmp355 + _tmp282 * g + _tmp283 * (_tmp357 - _tmp328 * _tmp337 * l1) - _tmp356 * (_tmp241 + _tmp326 + _tmp330) + _tmp359 * (_tmp241 * _tmp358 + _tmp50 * (_tmp224 * _tmp47 + _tmp234 * _tmp48))
    _Vr_4_0 = _tmp283*(_tmp328*_tmp336 + _tmp357) + _tmp355*_tmp382 - _tmp356*(_tmp240 + _tmp326) + _tmp359*(_tmp240*_tmp358 + _tmp50*(_tmp210*_tmp47 + _tmp232*_tmp48))
    _e_0_0 = _v[0] - _tmp57
    _e_1_0 = _v[1] - _tmp58
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _e_4_0 = _v[4] - _drift_4_0
    _s1 = _Phi_2_3*_Phi_3_0
    _s6 = _Phi_3_0*_Phi_3_3
    _s12 = _Phi_3_0 * _Phi_4_3
    _s21 = _Phi_3_3 + _tmp335
    _s22 = -_s21
    _s23 = _Phi_2_3*_Phi_3_2
    _s26 = _Phi_3_4*_Phi_4_3
    _s27 = _s26 - _Phi_3_3 * _tmp335
    _s30 = _Phi_3_2 * _Phi_3_3
    _s31 = _Phi_3_2*_Phi_4_3
    _s34 = _Phi_3_3*_tmp335 - _s26
    _s35 = -_Phi_2_2*_s34 - _Phi_2_3*_s30 - _tmp34*_s31 - _s22*_s23
    _s37 = _tmp378 * _s35
    _s38 = _Phi_2_0*_Phi_2_1
    _s39 = _Phi_2_2*_Phi_3_0 + _s38
    _s41 = _Phi_2_0*_Phi_3_1
    _s42 = _Phi_3_0*_Phi_3_2
    _s43 = _s41 + _s42
    _s49 = _Phi_2_1 * _s39 + _Phi_2_2 * _s43
    _s52 = _tmp11*_Phi_2_0
    _s55 = _Phi_3_2 + _tmp335
    _s56 = -_s55
    _s57 = _Phi_2_2*_Phi_3_1
    _s60 = -_Phi_3_2 * _tmp335
    _s61 = -_Phi_2_1*_s56 - _s57 - _s60
    _s62 = _Phi_3_1*_Phi_3_2
    _s68 = _Phi_3_2 * _tmp335
    _s69 = -_Phi_2_1 * _s68 - _Phi_2_2 * _s62 - _s56 * _s57
    _s70 = -_Phi_2_1 - _s55
    _s71 = _tmp378 * _s69 + _tmp11 * _s49 + _s61 * _s52 - _s70 * (-_tmp11 * _s39)
    _s73 = _Phi_2_3*_Phi_3_1
    _s77 = _Phi_3_1*_Phi_3_3
    _s81 = _Phi_3_1 * _Phi_4_3
    _s90 = -_tmp11 * _s35
    _s91 = _s1 + _s38
    _s92 = _s41 + _s6
    _s94 = _Phi_2_1*_s91 + _Phi_2_3*_s92 + _tmp34*_s12
    _s97 = -_Phi_2_1*_s22 - _s27 - _s73
    _s98 = -_Phi_2_1*_s34 - _Phi_2_3*_s77 - _tmp34*_s81 - _s22*_s73
    _s99 = -_Phi_2_1 - _s21
    _s100 = -_tmp378 * _s98 - _tmp11 * _s94 - _s97 * _s52 + _s99 * (-_tmp11 * _s91)
    _s107 = _Phi_2_1 * _s39 + _Phi_2_2 * _s43
    _s111 = _Phi_3_2 + _Phi_4_3
    _s112 = -_s111
    _s116 = -_Phi_3_2 * _Phi_4_3
    _s117 = -_Phi_2_1*_s112 - _s57 - _s116
    _s122 = -_Phi_2_1 * _s31 - _Phi_2_2 * _s62 - _s112 * _s57
    _s123 = -_Phi_2_1 - _s111
    _s124 = -_tmp378 * _s122 - _tmp11 * _s107 - _s117 * _s52 + _s123 * (-_tmp11 * _s39)
    _s140 = _Phi_2_3 + _tmp335
    _s141 = -_s140
    _s145 = _tmp34*_Phi_4_3
    _s146 = _s145 - _Phi_2_3 * _tmp335
    _s149 = _Phi_2_2*_Phi_4_3
    _s150 = _Phi_2_3*_tmp335 - _s145
    _s170 = _Phi_2_3 + _Phi_3_4
    _s171 = -_s170
    _s173 = _tmp34*_Phi_3_3
    _s174 = _s173 - _Phi_2_3 * _Phi_3_4
    _s176 = _tmp34*_Phi_3_2
    _s177 = _Phi_2_2*_Phi_3_3
    _s178 = _Phi_2_3*_Phi_3_4 - _s173
    _s210 = _Phi_0_1*_Phi_2_0
    _s211 = _tmp378*_tmp11
    _s219 = _Phi_0_1*_tmp378
    _s245 = _Phi_2_2 + _Phi_3_4
    _s246 = -_s245
    _s251 = _Phi_2_2 + _tmp335
    _s252 = -_s251
    _s260 = _Phi_2_2 + _Phi_4_3
    _s261 = -_s260
    _s272 = _Phi_2_2 + _Phi_3_3
    _s273 = -_s272
    _det = _tmp8 * _s90 + _Phi_0_1 * _s37
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_e_0_0 * _s90 + _e_1_0 * (_Phi_0_1 * _s35))
    _uu_1_0 = _inv * (_e_0_0 * _s37 + _e_1_0 * (-_tmp8 * _s35))
    _uu_2_0 = _inv * (_e_0_0 * _s100 + _e_1_0 * (_tmp8 * _s98 + _Phi_0_1 * _s94 + _s97 * _s210 - _s99 * (-_Phi_0_1 * _s91)) + _e_2_0 * (-_tmp8 * (-_tmp11 * _s34) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s21) * (-_Phi_0_1 * _s211) + -_s219 * (-_tmp11 * _s22 - _s27)) + _e_3_0 * (_tmp8 * (-_tmp11 * _s150) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s140) * (-_Phi_0_1 * _s211) - -_s219 * (-_tmp11 * _s141 - _s146)) + _e_4_0 * (-_tmp8 * (-_tmp11 * _s178) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s170) * (-_Phi_0_1 * _s211) + -_s219 * (-_tmp11 * _s171 - _s174)))
    _uu_3_0 = _inv * (_e_0_0 * _s71 + _e_1_0 * (-_tmp8 * _s69 - _Phi_0_1 * _s49 - _s61 * _s210 + _s70 * (-_Phi_0_1 * _s39)) + _e_2_0 * (_tmp8 * (-_tmp11 * _s68) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s55) * (-_Phi_0_1 * _s211) - -_s219 * (-_tmp11 * _s56 - _s60)) + _e_3_0 * (-_tmp8 * (-_tmp11 * (_Phi_2_2 * _tmp335)) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s251) * (-_Phi_0_1 * _s211) + -_s219 * (_Phi_2_2 * _tmp335 - _tmp11 * _s252)) + _e_4_0 * (_tmp8 * (-_tmp11 * (_Phi_2_2 * _Phi_3_4 - _s176)) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s245) * (-_Phi_0_1 * _s211) - -_s219 * (_Phi_2_2 * _Phi_3_4 - _tmp11 * _s246 - _s176)))
    _uu_4_0 = _inv * (_e_0_0 * _s124 + _e_1_0 * (_tmp8 * _s122 + _Phi_0_1 * _s107 + _s117 * _s210 - _s123 * (-_Phi_0_1 * _s39)) + _e_2_0 * (-_tmp8 * (-_tmp11 * _s31) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s111) * (-_Phi_0_1 * _s211) + -_s219 * (-_tmp11 * _s112 - _s116)) + _e_3_0 * (_tmp8 * (-_tmp11 * _s149) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s260) * (-_Phi_0_1 * _s211) - -_s219 * (_Phi_2_2 * _Phi_4_3 - _tmp11 * _s261)) + _e_4_0 * (-_tmp8 * (-_tmp11 * (_s177 - _s23)) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s272) * (-_Phi_0_1 * _s211) + -_s219 * (_Phi_2_2 * _Phi_3_3 - _tmp11 * _s273 - _s23)))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp134*_uu_1_0 + _tmp139*_uu_2_0 + _tmp154*_uu_3_0 + _tmp149*_uu_4_0
    _Mu_1_0 = _tmp134*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp155*_uu_2_0 + _tmp157*_uu_3_0 + _Mr_1_4*_uu_4_0
    _Mu_2_0 = _tmp139*_uu_0_0 + _tmp155*_uu_1_0 + _Mr_2_2*_uu_2_0 + _tmp163*_uu_3_0 + _Mr_2_4*_uu_4_0
    _Mu_3_0 = _tmp154*_uu_0_0 + _tmp157*_uu_1_0 + _tmp163*_uu_2_0 + _Mr_3_3*_uu_3_0 + _tmp166*_uu_4_0
    _Mu_4_0 = _tmp149*_uu_0_0 + _Mr_4_1*_uu_1_0 + _Mr_4_2*_uu_2_0 + _tmp166*_uu_3_0 + _tmp165*_uu_4_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _task_linearizing_torque_rows(_q, _eta, _v, _p):
    """task_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, g, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp246 = 2*_tmp4
    _tmp247 = _tmp246*l
    _tmp248 = _tmp247*_tmp3
    _tmp360 = (1/2)*r
    _tmp8 = _tmp360*(_tmp0 + _tmp248)
    _tmp250 = _tmp0*_tmp247
    _tmp11 = _tmp360*(_tmp250 + _tmp3)
    _tmp12 = th1 + th2
    _tmp13 = _tmp12 + phi
    _tmp14 = np.sin(_tmp13)
    _tmp17 = th1 - th2
    _tmp18 = _tmp17 + phi
    _tmp19 = np.sin(_tmp18)
    _tmp20 = th2 + th3
    _tmp21 = _tmp20 + th1
    _tmp22 = _tmp21 + phi
    _tmp23 = np.sin(_tmp22)
    _tmp25 = _tmp18 - th3
    _tmp26 = np.sin(_tmp25)
    _tmp251 = l1*(_tmp14 + _tmp19)
    _tmp252 = l2*(_tmp23 + _tmp26)
    _tmp253 = _tmp360*_tmp4
    _tmp27 = _tmp253*(_tmp251 + _tmp252)
    _tmp254 = (1/2)*l2
    _tmp34 = _tmp254 * (_tmp26 - _tmp23)
    _tmp35 = np.cos(_tmp13)
    _tmp36 = np.cos(_tmp18)
    _tmp37 = np.cos(_tmp22)
    _tmp38 = np.cos(_tmp25)
    _tmp255 = l1*(_tmp35 + _tmp36)
    _tmp256 = l2*(_tmp37 + _tmp38)
    _tmp39 = _tmp253*(_tmp255 + _tmp256)
    _tmp42 = _tmp254 * (_tmp38 - _tmp37)
    _tmp43 = np.cos(th2)
    _tmp45 = np.cos(_tmp20)
    _tmp47 = theta_l_dot**2
    _tmp48 = theta_r_dot**2
    _tmp49 = _tmp47 - _tmp48
    _tmp50 = r**2
    _tmp53 = 1/b**2
    _tmp361 = theta_l_dot*theta_r_dot
    _tmp374 = 2*_tmp361
    _tmp257 = _tmp47 - _tmp374 + _tmp48
    _tmp258 = _tmp50*_tmp53
    _tmp259 = _tmp258*l
    _tmp56 = -_tmp257*_tmp259
    _tmp260 = (1/2)*_tmp4
    _tmp261 = _tmp260 * _tmp50 * _tmp49
    _tmp57 = _tmp0*_tmp56 + _tmp261*_tmp3
    _tmp58 = _tmp3 * _tmp56 - _tmp0 * _tmp261
    _tmp64 = th2_dot**2
    _tmp262 = (1/2)*_tmp64
    _tmp263 = (1/2)*_tmp53
    _tmp264 = _tmp263*_tmp50
    _tmp362 = theta_l_dot - theta_r_dot
    _tmp267 = _tmp4*r
    _tmp363 = _tmp267*_tmp362
    _tmp269 = (1/2)*th1_dot
    _tmp71 = _tmp257 * _tmp264 + _tmp262 + _tmp269 * (th1_dot - 2 * _tmp363)
    _tmp376 = _tmp363 - th1_dot
    _tmp385 = _tmp376*th2_dot
    _tmp72 = _tmp385 + _tmp71
    _tmp74 = _tmp71 - _tmp385
    _tmp80 = th3_dot**2
    _tmp272 = th2_dot*th3_dot
    _tmp83 = _tmp272 + (1/2)*_tmp80
    _tmp386 = _tmp376*th3_dot
    _tmp84 = l2*(-_tmp386 - _tmp72 - _tmp83)
    _tmp85 = l2*(_tmp386 - _tmp74 - _tmp83)
    _tmp86 = np.sin(th2)
    _tmp87 = np.sin(_tmp20)
    _tmp89 = np.sin(th1)
    _tmp273 = l1*m2
    _tmp91 = _tmp273 + lc1*m1
    _tmp274 = lc1**2*m1
    _tmp275 = m1 + m2 + mt
    _tmp276 = 2*_tmp275
    _tmp277 = l1**2
    _tmp278 = lc2**2
    _tmp279 = m2*(_tmp277 + _tmp278)
    _tmp110 = _tmp263*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + _tmp274 + _tmp276*l**2 + _tmp279)
    _tmp280 = _tmp278*m2
    _tmp111 = I2_zz - I2_xx + _tmp280
    _tmp281 = 2*th2
    _tmp113 = _tmp281 + 2*th3
    _tmp114 = np.cos(_tmp113)
    _tmp116 = _tmp274 + _tmp277*m2
    _tmp117 = I1_zz - I1_xx + _tmp116
    _tmp118 = np.cos(_tmp281)
    _tmp120 = np.sin(_tmp281)
    _tmp122 = np.sin(_tmp113)
    _tmp124 = np.cos(th1)
    _tmp282 = _tmp43*_tmp91
    _tmp283 = lc2*m2
    _tmp284 = _tmp283*_tmp45
    _tmp285 = _tmp282 + _tmp284
    _tmp286 = _tmp124*_tmp285
    _tmp287 = _tmp286*l
    _tmp288 = _tmp273*lc2
    _tmp289 = 2*_tmp288
    _tmp290 = _tmp289*_tmp43
    _tmp291 = I1_xz*_tmp120 + I2_xz*_tmp122
    _tmp292 = _tmp290*_tmp45 + _tmp291
    _tmp130 = _tmp258*(2*_tmp287 + _tmp292)
    _tmp293 = 4*_tmp110
    _tmp294 = _tmp111*_tmp114
    _tmp295 = _tmp117*_tmp118
    _tmp296 = _tmp294 + _tmp295
    _tmp297 = 2 * _tmp53 * _tmp296
    _tmp298 = _tmp275 + m0
    _tmp364 = _tmp293 + _tmp297
    _tmp131 = _tmp130 + (1/4)*_tmp50*(_tmp298 + _tmp364)
    _tmp134 = 1 / 4 * _tmp50 * (_tmp298 - _tmp364) - _tmp130
    _tmp137 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp274 + (1/2)*_tmp279
    _tmp138 = _tmp267*(_tmp137 + _tmp287 + _tmp292)
    _tmp299 = _tmp296*_tmp4
    _tmp300 = _tmp285*_tmp89
    _tmp139 = -_tmp138 - _tmp360*(_tmp299 + _tmp300)
    _tmp301 = I2_yz*_tmp45
    _tmp302 = _tmp283*_tmp89
    _tmp303 = I2_xy + _tmp302*l
    _tmp148 = _tmp267*(_tmp301 + _tmp303*_tmp87)
    _tmp304 = _tmp124*_tmp360
    _tmp305 = _tmp283*_tmp304*_tmp87
    _tmp149 = _tmp148 - _tmp305
    _tmp306 = I1_yz*_tmp43
    _tmp307 = _tmp91*l
    _tmp153 = _tmp267*(_tmp306 + _tmp86*(I1_xy + _tmp307*_tmp89))
    _tmp308 = _tmp86*_tmp91
    _tmp309 = _tmp304*_tmp308
    _tmp154 = _tmp149 + _tmp153 - _tmp309
    _tmp155 = _tmp138 + _tmp360*(_tmp299 - _tmp300)
    _tmp156 = _tmp148 + _tmp305
    _tmp157 = -_tmp153 - _tmp156 - _tmp309
    _tmp161 = _tmp281 + th3
    _tmp162 = I2_xy*_tmp87 + _tmp301
    _tmp163 = -I1_xy*_tmp86 - _tmp162 - _tmp306
    _tmp165 = I2_yy + _tmp280
    _tmp310 = np.cos(th3)
    _tmp311 = _tmp288*_tmp310
    _tmp166 = _tmp165 + _tmp311
    _tmp312 = I2_yz*_tmp87
    _tmp171 = _tmp246*(_tmp303*_tmp45 - _tmp312)
    _tmp313 = _tmp124*_tmp284
    _tmp172 = _tmp171 - _tmp313
    _tmp175 = _tmp286 - _tmp247 * _tmp300
    _tmp179 = _tmp20 - th1
    _tmp314 = _tmp91*np.cos(_tmp17)
    _tmp315 = _tmp283*np.cos(_tmp179)
    _tmp181 = _tmp314 + _tmp315
    _tmp316 = _tmp91*np.cos(_tmp12)
    _tmp317 = _tmp283*np.cos(_tmp21)
    _tmp184 = _tmp316 + _tmp317
    _tmp185 = _tmp181 + _tmp184 + _tmp276*l
    _tmp318 = _tmp302*_tmp87
    _tmp319 = _tmp283*l
    _tmp320 = 2*_tmp124
    _tmp321 = _tmp111*_tmp122
    _tmp322 = 2*I2_xz*_tmp114
    _tmp366 = _tmp321 - _tmp322
    _tmp324 = _tmp319*_tmp320*_tmp87 + _tmp366
    _tmp367 = _tmp324*_tmp4
    _tmp197 = _tmp318 + _tmp367
    _tmp325 = I1_xy*_tmp43 - I1_yz*_tmp86
    _tmp199 = _tmp246*_tmp325
    _tmp201 = np.sin(_tmp21)
    _tmp203 = np.sin(_tmp179)
    _tmp326 = _tmp319*(_tmp201 + _tmp203)
    _tmp204 = _tmp246*(_tmp326 + _tmp366)
    _tmp205 = _tmp204 - _tmp317
    _tmp327 = np.sin(_tmp161)
    _tmp328 = np.sin(th3)
    _tmp329 = _tmp288*(_tmp327 + _tmp328)
    _tmp209 = _tmp246*_tmp329
    _tmp210 = _tmp205 + _tmp209 + _tmp315
    _tmp220 = np.sin(_tmp17)
    _tmp222 = np.sin(_tmp12)
    _tmp330 = _tmp307 * (_tmp222 - _tmp220)
    _tmp331 = _tmp117 * _tmp120 - 2 * I1_xz * _tmp118 + _tmp289 * _tmp327
    _tmp223 = _tmp246*(_tmp330 + _tmp331)
    _tmp224 = _tmp181 + _tmp205 + _tmp223 - _tmp316
    _tmp226 = -_tmp171 - _tmp313
    _tmp332 = _tmp247*_tmp89
    _tmp227 = _tmp282*_tmp332 + _tmp286
    _tmp228 = _tmp227 + _tmp284*_tmp332
    _tmp230 = _tmp318 - _tmp367
    _tmp231 = _tmp204 - _tmp315
    _tmp232 = _tmp209 + _tmp231 + _tmp317
    _tmp234 = _tmp184 + _tmp223 + _tmp231 - _tmp314
    _tmp236 = I2_xy*_tmp45 - _tmp312
    _tmp240 = _tmp329 + _tmp366
    _tmp241 = _tmp331 + _tmp366
    _tmp333 = _tmp0 - _tmp248
    _tmp334 = _tmp3 - _tmp250
    _tmp335 = _tmp45*l2
    _tmp336 = _tmp64*l1
    _tmp337 = 2*_tmp272 + _tmp80
    _tmp338 = _tmp4 * _tmp50 * _tmp300
    _tmp341 = (1/2)*_tmp337
    _tmp343 = _tmp185*_tmp264
    _tmp368 = _tmp175*th1_dot
    _tmp344 = _tmp210*th3_dot + _tmp224*th2_dot - 2*_tmp368
    _tmp345 = _tmp246*_tmp288*_tmp43*_tmp87
    _tmp346 = 2*th3_dot
    _tmp347 = _tmp308*_tmp89
    _tmp348 = _tmp307*_tmp320*_tmp86 + _tmp331
    _tmp349 = 2*th2_dot
    _tmp350 = _tmp228*th1_dot
    _tmp351 = _tmp232*th3_dot + _tmp234*th2_dot + 2*_tmp350
    _tmp353 = _tmp241*th2_dot
    _tmp354 = _tmp290*_tmp87
    _tmp355 = (1/2)*th1_dot**2
    _tmp356 = _tmp258*_tmp361
    _tmp357 = _tmp45*g
    _tmp369 = _tmp362*r
    _tmp358 = -4*_tmp369*th1_dot
    _tmp359 = (1/4)*_tmp4
    _tmp372 = _tmp348*_tmp4
    _tmp378 = _tmp334*_tmp360
    _tmp381 = _tmp253*_tmp362
    _tmp382 = _tmp354 + _tmp366
    _Phi_0_1 = _tmp333*_tmp360
    _Phi_2_0 = _tmp27 + _tmp8
    _Phi_2_1 = 1 / 2 * r * _tmp333 - _tmp27
    _Phi_2_2 = -1/2*_tmp251 - 1/2*_tmp252
    _Phi_2_3 = _tmp34 + 1 / 2 * l1 * (_tmp19 - _tmp14)
    _Phi_3_0 = _tmp378 - _tmp39
    _Phi_3_1 = _tmp11 + _tmp39
    _Phi_3_2 = (1/2)*_tmp255 + (1/2)*_tmp256
    _Phi_3_3 = 1 / 2 * l1 * (_tmp35 - _tmp36) - _tmp42
    _Phi_3_4 = -_tmp42
    _Phi_4_3 = _tmp335 + _tmp43*l1
    _drift_2_0 = _tmp37*_tmp85 + _tmp38*_tmp84 + _tmp57 - l1*(_tmp35*_tmp74 + _tmp36*_tmp72)
    _drift_3_0 = _tmp23*_tmp85 + _tmp26*_tmp84 + _tmp58 - l1*(_tmp14*_tmp74 + _tmp19*_tmp72)
    _drift_4_0 = -_tmp336*_tmp86 - _tmp87*l2*(_tmp337 + _tmp64)
    _Mr_0_0 = _tmp131 + _tmp338
    _Mr_1_1 = _tmp131 - _tmp338
    _Mr_1_4 = -_tmp156
    _Mr_2_2 = _tmp137 + _tmp288*(_tmp310 + np.cos(_tmp161)) + _tmp291 + (1/2)*_tmp294 + (1/2)*_tmp295
    _Mr_2_4 = -_tmp162
    _Mr_3_3 = I1_yy + _tmp116 + _tmp165 + 2*_tmp311
    _Mr_4_1 = -_tmp156
    _Mr_4_2 = -_tmp162
    _Vr_0_0 = r * (_tmp172 * _tmp341 + _tmp262 * (_tmp172 + _tmp199 + _tmp282 * (2 * _tmp4 * l * _tmp89 - _tmp124)) + _tmp269 * (_tmp346 * (_tmp197 + _tmp345) + _tmp349 * (_tmp197 + _tmp347 + _tmp372) - _tmp368) + _tmp343 * (_tmp361 - _tmp48) - _tmp344 * _tmp381)
    _Vr_1_0 = r*(_tmp226*_tmp341 + _tmp262*(-_tmp171 - _tmp199 - _tmp227) + _tmp269*(_tmp346*(_tmp230 - _tmp345) + _tmp349*(_tmp230 + _tmp347 - _tmp372) - _tmp350) + _tmp343*(_tmp361 - _tmp47) + _tmp351*_tmp381)
    _Vr_2_0 = -_tmp236 * _tmp337 - _tmp259 * _tmp300 * _tmp374 + _tmp260 * (2 * _tmp369 * (_tmp240 * th3_dot + _tmp353) + _tmp50 * (_tmp228 * _tmp48 - _tmp175 * _tmp47)) + _tmp64 * (-_tmp236 - _tmp325) + th1_dot * (-_tmp353 - _tmp382 * th3_dot)
    _Vr_3_0 = _tmp241 * _tmp355 + _tmp282 * g + _tmp283 * (_tmp357 - _tmp328 * _tmp337 * l1) - _tmp356 * (_tmp241 + _tmp326 + _tmp330) + _tmp359 * (_tmp241 * _tmp358 + _tmp50 * (_tmp224 * _tmp47 + _tmp234 * _tmp48))
    _Vr_4_0 = _tmp283*(_tmp328*_tmp336 + _tmp357) + _tmp355*_tmp382 - _tmp356*(_tmp240 + _tmp326) + _tmp359*(_tmp240*_tmp358 + _tmp50*(_tmp210*_tmp47 + _tmp232*_tmp48))
    _e_0_0 = _v[0] - _tmp57
    _e_1_0 = _v[1] - _tmp58
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _e_4_0 = _v[4] - _drift_4_0
    _s1 = _Phi_2_3*_Phi_3_0
    _s6 = _Phi_3_0*_Phi_3_3
    _s12 = _Phi_3_0 * _Phi_4_3
    _s21 = _Phi_3_3 + _tmp335
    _s22 = -_s21
    _s23 = _Phi_2_3*_Phi_3_2
    _s26 = _Phi_3_4*_Phi_4_3
    _s27 = _s26 - _Phi_3_3 * _tmp335
    _s30 = _Phi_3_2 * _Phi_3_3
    _s31 = _Phi_3_2*_Phi_4_3
    _s34 = _Phi_3_3*_tmp335 - _s26
    _s35 = -_Phi_2_2*_s34 - _Phi_2_3*_s30 - _tmp34*_s31 - _s22*_s23
    _s37 = _tmp378 * _s35
    _s38 = _Phi_2_0*_Phi_2_1
    _s39 = _Phi_2_2*_Phi_3_0 + _s38
    _s41 = _Phi_2_0*_Phi_3_1
    _s42 = _Phi_3_0*_Phi_3_2
    _s43 = _s41 + _s42
    _s49 = _Phi_2_1 * _s39 + _Phi_2_2 * _s43
    _s52 = _tmp11*_Phi_2_0
    _s55 = _Phi_3_2 + _tmp335
    _s56 = -_s55
    _s57 = _Phi_2_2*_Phi_3_1
    _s60 = -_Phi_3_2 * _tmp335
    _s61 = -_Phi_2_1*_s56 - _s57 - _s60
    _s62 = _Phi_3_1*_Phi_3_2
    _s68 = _Phi_3_2 * _tmp335
    _s69 = -_Phi_2_1 * _s68 - _Phi_2_2 * _s62 - _s56 * _s57
    _s70 = -_Phi_2_1 - _s55
    _s71 = _tmp378 * _s69 + _tmp11 * _s49 + _s61 * _s52 - _s70 * (-_tmp11 * _s39)
    _s73 = _Phi_2_3*_Phi_3_1
    _s77 = _Phi_3_1*_Phi_3_3
    _s81 = _Phi_3_1 * _Phi_4_3
    _s90 = -_tmp11 * _s35
    _s91 = _s1 + _s38
    _s92 = _s41 + _s6
    _s94 = _Phi_2_1*_s91 + _Phi_2_3*_s92 + _tmp34*_s12
    _s97 = -_Phi_2_1*_s22 - _s27 - _s73
    _s98 = -_Phi_2_1*_s34 - _Phi_2_3*_s77 - _tmp34*_s81 - _s22*_s73
    _s99 = -_Phi_2_1 - _s21
    _s100 = -_tmp378 * _s98 - _tmp11 * _s94 - _s97 * _s52 + _s99 * (-_tmp11 * _s91)
    _s107 = _Phi_2_1 * _s39 + _Phi_2_2 * _s43
    _s111 = _Phi_3_2 + _Phi_4_3
    _s112 = -_s111
    _s116 = -_Phi_3_2 * _Phi_4_3
    _s117 = -_Phi_2_1*_s112 - _s57 - _s116
    _s122 = -_Phi_2_1 * _s31 - _Phi_2_2 * _s62 - _s112 * _s57
    _s123 = -_Phi_2_1 - _s111
    _s124 = -_tmp378 * _s122 - _tmp11 * _s107 - _s117 * _s52 + _s123 * (-_tmp11 * _s39)
    _s140 = _Phi_2_3 + _tmp335
    _s141 = -_s140
    _s145 = _tmp34*_Phi_4_3
    _s146 = _s145 - _Phi_2_3 * _tmp335
    _s149 = _Phi_2_2*_Phi_4_3
    _s150 = _Phi_2_3*_tmp335 - _s145
    _s170 = _Phi_2_3 + _Phi_3_4
    _s171 = -_s170
    _s173 = _tmp34*_Phi_3_3
    _s174 = _s173 - _Phi_2_3 * _Phi_3_4
    _s176 = _tmp34*_Phi_3_2
    _s177 = _Phi_2_2*_Phi_3_3
    _s178 = _Phi_2_3*_Phi_3_4 - _s173
    _s210 = _Phi_0_1*_Phi_2_0
    _s211 = _tmp378*_tmp11
    _s219 = _Phi_0_1*_tmp378
    _s245 = _Phi_2_2 + _Phi_3_4
    _s246 = -_s245
    _s251 = _Phi_2_2 + _tmp335
    _s252 = -_s251
    _s260 = _Phi_2_2 + _Phi_4_3
    _s261 = -_s260
    _s272 = _Phi_2_2 + _Phi_3_3
    _s273 = -_s272
    _det = _tmp8 * _s90 + _Phi_0_1 * _s37
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_e_0_0 * _s90 + _e_1_0 * (_Phi_0_1 * _s35))
    _uu_1_0 = _inv * (_e_0_0 * _s37 + _e_1_0 * (-_tmp8 * _s35))
    _uu_2_0 = _inv * (_e_0_0 * _s100 + _e_1_0 * (_tmp8 * _s98 + _Phi_0_1 * _s94 + _s97 * _s210 - _s99 * (-_Phi_0_1 * _s91)) + _e_2_0 * (-_tmp8 * (-_tmp11 * _s34) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s21) * (-_Phi_0_1 * _s211) + -_s219 * (-_tmp11 * _s22 - _s27)) + _e_3_0 * (_tmp8 * (-_tmp11 * _s150) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s140) * (-_Phi_0_1 * _s211) - -_s219 * (-_tmp11 * _s141 - _s146)) + _e_4_0 * (-_tmp8 * (-_tmp11 * _s178) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s170) * (-_Phi_0_1 * _s211) + -_s219 * (-_tmp11 * _s171 - _s174)))
    _uu_3_0 = _inv * (_e_0_0 * _s71 + _e_1_0 * (-_tmp8 * _s69 - _Phi_0_1 * _s49 - _s61 * _s210 + _s70 * (-_Phi_0_1 * _s39)) + _e_2_0 * (_tmp8 * (-_tmp11 * _s68) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s55) * (-_Phi_0_1 * _s211) - -_s219 * (-_tmp11 * _s56 - _s60)) + _e_3_0 * (-_tmp8 * (-_tmp11 * (_Phi_2_2 * _tmp335)) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s251) * (-_Phi_0_1 * _s211) + -_s219 * (_Phi_2_2 * _tmp335 - _tmp11 * _s252)) + _e_4_0 * (_tmp8 * (-_tmp11 * (_Phi_2_2 * _Phi_3_4 - _s176)) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s245) * (-_Phi_0_1 * _s211) - -_s219 * (_Phi_2_2 * _Phi_3_4 - _tmp11 * _s246 - _s176)))
    _uu_4_0 = _inv * (_e_0_0 * _s124 + _e_1_0 * (_tmp8 * _s122 + _Phi_0_1 * _s107 + _s117 * _s210 - _s123 * (-_Phi_0_1 * _s39)) + _e_2_0 * (-_tmp8 * (-_tmp11 * _s31) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s111) * (-_Phi_0_1 * _s211) + -_s219 * (-_tmp11 * _s112 - _s116)) + _e_3_0 * (_tmp8 * (-_tmp11 * _s149) + _Phi_0_1 * (_tmp11 * _s211) - (-_tmp11 - _s260) * (-_Phi_0_1 * _s211) - -_s219 * (_Phi_2_2 * _Phi_4_3 - _tmp11 * _s261)) + _e_4_0 * (-_tmp8 * (-_tmp11 * (_s177 - _s23)) - _Phi_0_1 * (_tmp11 * _s211) + (-_tmp11 - _s272) * (-_Phi_0_1 * _s211) + -_s219 * (_Phi_2_2 * _Phi_3_3 - _tmp11 * _s273 - _s23)))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp134*_uu_1_0 + _tmp139*_uu_2_0 + _tmp154*_uu_3_0 + _tmp149*_uu_4_0
    _Mu_1_0 = _tmp134*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp155*_uu_2_0 + _tmp157*_uu_3_0 + _Mr_1_4*_uu_4_0
    _Mu_2_0 = _tmp139*_uu_0_0 + _tmp155*_uu_1_0 + _Mr_2_2*_uu_2_0 + _tmp163*_uu_3_0 + _Mr_2_4*_uu_4_0
    _Mu_3_0 = _tmp154*_uu_0_0 + _tmp157*_uu_1_0 + _tmp163*_uu_2_0 + _Mr_3_3*_uu_3_0 + _tmp166*_uu_4_0
    _Mu_4_0 = _tmp149*_uu_0_0 + _Mr_4_1*_uu_1_0 + _Mr_4_2*_uu_2_0 + _tmp166*_uu_3_0 + _tmp165*_uu_4_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_LINEARIZING_TORQUE_PACK = struct.Struct("5d").pack_into


def task_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' + G' (task).

    Returns shape (..., 5). Operations after CSE: 543.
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
            return _batched(_task_linearizing_torque_rows, (_q, _eta, _v, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
        _TASK_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _TASK_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _task_operational_mass_constants(_p):
    """The terms of task_operational_mass that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, _, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, _, _, l2, lc2, l, b, r, _, = _p
    _tmp4 = 1.0/b
    _tmp173 = 2.0*l
    _tmp174 = _tmp173*_tmp4
    _tmp176 = (1/2)*r
    _tmp177 = _tmp176*_tmp4
    _tmp179 = (1/2)*l2
    _tmp180 = l1*m2
    _tmp47 = _tmp180 + lc1*m1
    _tmp50 = (r*r)
    _tmp57 = 1.0/(b*b)
    _tmp138 = m1 + m2 + mt
    _tmp139 = (l1*l1)
    _tmp140 = (lc2*lc2)
    _tmp141 = m2*(_tmp139 + _tmp140)
    _tmp181 = (lc1*lc1)*m1
    _tmp69 = (1/2)*_tmp57*(2.0*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2.0*It_zz + 2.0*_tmp138*(l*l) + _tmp141 + _tmp181)
    _tmp182 = _tmp140*m2
    _tmp70 = I2_zz - I2_xx + _tmp182
    _tmp76 = _tmp139*m2 + _tmp181
    _tmp77 = I1_zz - I1_xx + _tmp76
    _tmp187 = _tmp47*l
    _k0 = _tmp50 * _tmp57
    _tmp156 = _tmp138 + m0
    _k1 = 2.0 * _tmp57
    _k2 = 4.0 * _tmp69
    _tmp193 = (1/4)*_tmp50
    _tmp95 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp141 + (1/2)*_tmp181
    _tmp194 = _tmp4*r
    _k3 = -_tmp176
    _tmp197 = lc2*m2
    _k4 = _tmp197 * l
    _k5 = -I1_xy
    _tmp123 = I2_yy + _tmp182
    _tmp202 = _tmp180*lc2
    _k6 = _tmp4 * _tmp50
    _k7 = 1 / 2 * l1
    _k8 = I1_yy + _tmp123 + _tmp76
    return (_tmp4, _tmp173, _tmp174, _tmp176, _tmp177, _tmp179, _tmp180, _tmp47, _tmp50, _tmp57, _tmp138, _tmp139, _tmp140, _tmp141, _tmp181, _tmp69, _tmp182, _tmp70, _tmp76, _tmp77, _tmp187, _k0, _tmp156, _k1, _k2, _tmp193, _tmp95, _tmp194, _k3, _tmp197, _k4, _k5, _tmp123, _tmp202, _k6, _k7, _k8,)


#: (p, _task_operational_mass_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OPERATIONAL_MASS_CONSTANTS = [(None, (), None)]


def _task_operational_mass_single(_q, _p):
    """task_operational_mass for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, I1_xz, I1_yz, l1, _, m2, _, _, _, I2_xy, I2_xz, I2_yz, l2, lc2, l, _, _, _, = _p
    _c = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OPERATIONAL_MASS_CONSTANTS[0] = (_p[:], _task_operational_mass_constants(_p), None)
    _tmp4, _tmp173, _tmp174, _tmp176, _tmp177, _tmp179, _tmp180, _tmp47, _tmp50, _tmp57, _tmp138, _tmp139, _tmp140, _tmp141, _tmp181, _tmp69, _tmp182, _tmp70, _tmp76, _tmp77, _tmp187, _k0, _tmp156, _k1, _k2, _tmp193, _tmp95, _tmp194, _k3, _tmp197, _k4, _k5, _tmp123, _tmp202, _k6, _k7, _k8, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp175 = _tmp174*_tmp3
    _tmp8 = _tmp176*(_tmp0 + _tmp175)
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = math.sin(_tmp12)
    _tmp16 = _tmp11 - th2
    _tmp17 = math.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = math.sin(_tmp19)
    _tmp22 = _tmp16 - th3
    _tmp23 = math.sin(_tmp22)
    _tmp129 = l1*(_tmp13 + _tmp17)
    _tmp130 = l2*(_tmp20 + _tmp23)
    _tmp24 = _tmp177*(_tmp129 + _tmp130)
    _tmp25 = math.cos(_tmp12)
    _tmp26 = math.cos(_tmp16)
    _tmp27 = math.cos(_tmp19)
    _tmp28 = math.cos(_tmp22)
    _tmp132 = l1*(_tmp25 + _tmp26)
    _tmp133 = l2*(_tmp27 + _tmp28)
    _tmp29 = _tmp177*(_tmp132 + _tmp133)
    _tmp178 = _tmp0*_tmp174
    _tmp30 = _tmp176*(_tmp178 + _tmp3)
    _tmp39 = _tmp179 * (_tmp23 - _tmp20)
    _tmp40 = _tmp179 * (_tmp28 - _tmp27)
    _tmp41 = math.cos(th2)
    _tmp43 = math.cos(_tmp18)
    _tmp45 = math.sin(th1)
    _tmp183 = 2.0*th2
    _tmp72 = _tmp183 + 2.0*th3
    _tmp73 = math.cos(_tmp72)
    _tmp78 = math.cos(_tmp183)
    _tmp82 = math.cos(th1)
    _tmp150 = I1_xz*math.sin(_tmp183) + I2_xz*math.sin(_tmp72)
    _tmp184 = _tmp43*lc2
    _tmp185 = _tmp184*m2
    _tmp186 = _tmp185*_tmp82
    _tmp188 = _tmp187*_tmp82
    _tmp189 = _tmp180*_tmp184
    _tmp88 = _k0 * (_tmp150 + _tmp173 * _tmp186 + 2.0 * _tmp41 * (_tmp188 + _tmp189))
    _tmp190 = _tmp70*_tmp73
    _tmp191 = _tmp77*_tmp78
    _tmp154 = _tmp190 + _tmp191
    _tmp192 = _k1 * _tmp154 + _k2
    _tmp89 = _tmp193*(_tmp156 + _tmp192) + _tmp88
    _tmp92 = _tmp193*(_tmp156 - _tmp192) - _tmp88
    _tmp158 = _tmp150 + _tmp95
    _tmp96 = _tmp194*(_tmp158 + _tmp186*l + _tmp41*(_tmp188 + 2.0*_tmp189))
    _tmp161 = _tmp45*(_tmp185 + _tmp41*_tmp47)
    _tmp195 = _tmp154*_tmp4
    _tmp97 = _k3 * (_tmp161 + _tmp195) - _tmp96
    _tmp99 = math.sin(th2)
    _tmp102 = math.sin(_tmp18)
    _tmp196 = I2_yz*_tmp43
    _tmp108 = _tmp194 * (_tmp102 * (I2_xy + _k4 * _tmp45) + _tmp196)
    _tmp198 = _tmp176*_tmp82
    _tmp199 = _tmp102*_tmp197*_tmp198
    _tmp109 = _tmp108 - _tmp199
    _tmp200 = I1_yz*_tmp41
    _tmp112 = _tmp194*(_tmp200 + _tmp99*(I1_xy + _tmp187*_tmp45))
    _tmp201 = _tmp198*_tmp47*_tmp99
    _tmp113 = _tmp109 + _tmp112 - _tmp201
    _tmp114 = _tmp176 * (_tmp195 - _tmp161) + _tmp96
    _tmp115 = _tmp108 + _tmp199
    _tmp116 = -_tmp112 - _tmp115 - _tmp201
    _tmp120 = I2_xy*_tmp102 + _tmp196
    _tmp121 = _k5 * _tmp99 - _tmp120 - _tmp200
    _tmp168 = math.cos(th3)
    _tmp203 = _tmp168*_tmp202
    _tmp124 = _tmp123 + _tmp203
    _tmp171 = _tmp3 - _tmp178
    _tmp172 = _tmp0 - _tmp175
    _tmp204 = _tmp171*_tmp176
    _tmp205 = _tmp172*_tmp176
    _tmp206 = _tmp43*l2
    _tmp207 = _k6 * _tmp161
    _JT_0_2 = _tmp24 + _tmp8
    _JT_0_3 = _tmp204 - _tmp29
    _JT_1_2 = _tmp205 - _tmp24
    _JT_1_3 = _tmp29 + _tmp30
    _JT_2_2 = -1/2*_tmp129 - 1/2*_tmp130
    _JT_2_3 = (1/2)*_tmp132 + (1/2)*_tmp133
    _JT_3_2 = _tmp39 + _k7 * (_tmp17 - _tmp13)
    _JT_3_3 = _k7 * (_tmp25 - _tmp26) - _tmp40
    _JT_3_4 = _tmp206 + _tmp41*l1
    _JT_4_3 = -_tmp40
    _Mr_0_0 = _tmp207 + _tmp89
    _Mr_1_1 = _tmp89 - _tmp207
    _Mr_1_4 = -_tmp115
    _Mr_2_2 = _tmp158 + (1/2)*_tmp190 + (1/2)*_tmp191 + _tmp202*(_tmp168 + math.cos(_tmp183 + th3))
    _Mr_2_4 = -_tmp120
    _Mr_3_3 = _k8 + 2.0 * _tmp203
    _Mr_4_1 = -_tmp115
    _Mr_4_2 = -_tmp120
    _s21 = _JT_3_3 + _tmp206
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp206
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp206 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _tmp205 * _s35
    _s55 = _JT_3_2 + _tmp206
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp206
    _s68 = _JT_3_2*_tmp206 - _s29
    _s90 = -_tmp30 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp39
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _tmp204 * _s35
    _s128 = _tmp30*_JT_1_2
    _s132 = _tmp30*_JT_2_2
    _s136 = _tmp30*_tmp39
    _s139 = _JT_0_2*_tmp30
    _s141 = _JT_2_3 + _tmp206
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp206
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp206
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _tmp204 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp30*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_tmp204 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_tmp204 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _tmp205*_JT_1_2
    _s187 = _tmp205*_JT_3_2
    _s189 = _tmp205*_tmp39
    _s191 = _JT_0_2*_tmp205
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _tmp205 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _tmp205*_tmp30
    _s228 = _tmp204*_tmp205
    _s230 = _tmp8 * (-_tmp30 * _s151) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s141) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp30 * _s34) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s21) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp30 * _s181) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s173) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp30 * _s68) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s55) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp30 * (_JT_2_2 * _JT_3_4)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s258) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp30 * _s259)
    _s266 = _JT_2_2 + _tmp206
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp30 * (_JT_2_2 * _tmp206)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s266) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _tmp206 - _tmp30 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s282 = _tmp8 * (-_tmp30 * (_s150 - _s279)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s277) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp30 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp30 * _s121) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s111) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp30 * (_s180 - _s23)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s291) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp30 * _s292 - _s23)
    _det = _tmp8 * _s90 + _tmp204 * _s37
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp92*_s127 + _tmp97*_s163 + _tmp113*_s154 + _tmp109*_s184)
    _Z_0_1 = _inv*(_tmp92*_s90 + _Mr_1_1*_s127 + _tmp114*_s163 + _tmp116*_s154 + _Mr_4_1*_s184)
    _Z_0_2 = _inv*(_tmp97*_s90 + _tmp114*_s127 + _Mr_2_2*_s163 + _tmp121*_s154 + _Mr_4_2*_s184)
    _Z_0_3 = _inv*(_tmp113*_s90 + _tmp116*_s127 + _tmp121*_s163 + _Mr_3_3*_s154 + _tmp124*_s184)
    _Z_0_4 = _inv*(_tmp109*_s90 + _Mr_1_4*_s127 + _Mr_2_4*_s163 + _tmp124*_s154 + _tmp123*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp92*_s212 + _tmp97*_s195 + _tmp113*_s217 + _tmp109*_s210)
    _Z_1_1 = _inv*(_tmp92*_s37 + _Mr_1_1*_s212 + _tmp114*_s195 + _tmp116*_s217 + _Mr_4_1*_s210)
    _Z_1_2 = _inv*(_tmp97*_s37 + _tmp114*_s212 + _Mr_2_2*_s195 + _tmp121*_s217 + _Mr_4_2*_s210)
    _Z_1_3 = _inv*(_tmp113*_s37 + _tmp116*_s212 + _tmp121*_s195 + _Mr_3_3*_s217 + _tmp124*_s210)
    _Z_1_4 = _inv*(_tmp109*_s37 + _Mr_1_4*_s212 + _Mr_2_4*_s195 + _tmp124*_s217 + _tmp123*_s210)
    _Z_2_0 = _inv * (_tmp97 * _s235 + _tmp113 * _s230 + _tmp109 * _s239)
    _Z_2_1 = _inv * (_tmp114 * _s235 + _tmp116 * _s230 + _Mr_4_1 * _s239)
    _Z_2_2 = _inv * (_Mr_2_2 * _s235 + _tmp121 * _s230 + _Mr_4_2 * _s239)
    _Z_2_3 = _inv * (_tmp121 * _s235 + _Mr_3_3 * _s230 + _tmp124 * _s239)
    _Z_2_4 = _inv * (_Mr_2_4 * _s235 + _tmp124 * _s230 + _tmp123 * _s239)
    _Z_3_0 = _inv * (_tmp97 * _s250 + _tmp113 * _s269 + _tmp109 * _s261)
    _Z_3_1 = _inv * (_tmp114 * _s250 + _tmp116 * _s269 + _Mr_4_1 * _s261)
    _Z_3_2 = _inv * (_Mr_2_2 * _s250 + _tmp121 * _s269 + _Mr_4_2 * _s261)
    _Z_3_3 = _inv * (_tmp121 * _s250 + _Mr_3_3 * _s269 + _tmp124 * _s261)
    _Z_3_4 = _inv * (_Mr_2_4 * _s250 + _tmp124 * _s269 + _tmp123 * _s261)
    _Z_4_0 = _inv * (_tmp97 * _s287 + _tmp113 * _s282 + _tmp109 * _s294)
    _Z_4_1 = _inv * (_tmp114 * _s287 + _tmp116 * _s282 + _Mr_4_1 * _s294)
    _Z_4_2 = _inv * (_Mr_2_2 * _s287 + _tmp121 * _s282 + _Mr_4_2 * _s294)
    _Z_4_3 = _inv * (_tmp121 * _s287 + _Mr_3_3 * _s282 + _tmp124 * _s294)
    _Z_4_4 = _inv * (_Mr_2_4 * _s287 + _tmp124 * _s282 + _tmp123 * _s294)
    _s21 = _JT_3_3 + _tmp206
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp206
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp206 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _tmp205 * _s35
    _s55 = _JT_3_2 + _tmp206
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp206
    _s68 = _JT_3_2*_tmp206 - _s29
    _s90 = -_tmp30 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp39
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _tmp204 * _s35
    _s128 = _tmp30*_JT_1_2
    _s132 = _tmp30*_JT_2_2
    _s136 = _tmp30*_tmp39
    _s139 = _JT_0_2*_tmp30
    _s141 = _JT_2_3 + _tmp206
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp206
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp206
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _tmp204 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp30*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_tmp204 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_tmp204 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _tmp205*_JT_1_2
    _s187 = _tmp205*_JT_3_2
    _s189 = _tmp205*_tmp39
    _s191 = _JT_0_2*_tmp205
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _tmp205 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _tmp205*_tmp30
    _s228 = _tmp204*_tmp205
    _s230 = _tmp8 * (-_tmp30 * _s151) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s141) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp30 * _s34) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s21) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp30 * _s181) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s173) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp30 * _s68) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s55) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp30 * (_JT_2_2 * _JT_3_4)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s258) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp30 * _s259)
    _s266 = _JT_2_2 + _tmp206
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp30 * (_JT_2_2 * _tmp206)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s266) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _tmp206 - _tmp30 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s282 = _tmp8 * (-_tmp30 * (_s150 - _s279)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s277) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp30 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp30 * _s121) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s111) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp30 * (_s180 - _s23)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s291) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp30 * _s292 - _s23)
    _det = _tmp8 * _s90 + _tmp204 * _s37
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s90 + _Z_0_1*_s127 + _Z_0_2*_s163 + _Z_0_3*_s154 + _Z_0_4*_s184)
    _Mbar_0_1 = _inv*(_Z_1_0*_s90 + _Z_1_1*_s127 + _Z_1_2*_s163 + _Z_1_3*_s154 + _Z_1_4*_s184)
    _Mbar_0_2 = _inv*(_Z_2_0*_s90 + _Z_2_1*_s127 + _Z_2_2*_s163 + _Z_2_3*_s154 + _Z_2_4*_s184)
    _Mbar_0_3 = _inv*(_Z_3_0*_s90 + _Z_3_1*_s127 + _Z_3_2*_s163 + _Z_3_3*_s154 + _Z_3_4*_s184)
    _Mbar_0_4 = _inv*(_Z_4_0*_s90 + _Z_4_1*_s127 + _Z_4_2*_s163 + _Z_4_3*_s154 + _Z_4_4*_s184)
    _Mbar_1_0 = _inv*(_Z_0_0*_s37 + _Z_0_1*_s212 + _Z_0_2*_s195 + _Z_0_3*_s217 + _Z_0_4*_s210)
    _Mbar_1_1 = _inv*(_Z_1_0*_s37 + _Z_1_1*_s212 + _Z_1_2*_s195 + _Z_1_3*_s217 + _Z_1_4*_s210)
    _Mbar_1_2 = _inv*(_Z_2_0*_s37 + _Z_2_1*_s212 + _Z_2_2*_s195 + _Z_2_3*_s217 + _Z_2_4*_s210)
    _Mbar_1_3 = _inv*(_Z_3_0*_s37 + _Z_3_1*_s212 + _Z_3_2*_s195 + _Z_3_3*_s217 + _Z_3_4*_s210)
    _Mbar_1_4 = _inv*(_Z_4_0*_s37 + _Z_4_1*_s212 + _Z_4_2*_s195 + _Z_4_3*_s217 + _Z_4_4*_s210)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s235 + _Z_0_3 * _s230 + _Z_0_4 * _s239)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s235 + _Z_1_3 * _s230 + _Z_1_4 * _s239)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s235 + _Z_2_3 * _s230 + _Z_2_4 * _s239)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s235 + _Z_3_3 * _s230 + _Z_3_4 * _s239)
    _Mbar_2_4 = _inv * (_Z_4_2 * _s235 + _Z_4_3 * _s230 + _Z_4_4 * _s239)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s250 + _Z_0_3 * _s269 + _Z_0_4 * _s261)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s250 + _Z_1_3 * _s269 + _Z_1_4 * _s261)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s250 + _Z_2_3 * _s269 + _Z_2_4 * _s261)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s250 + _Z_3_3 * _s269 + _Z_3_4 * _s261)
    _Mbar_3_4 = _inv * (_Z_4_2 * _s250 + _Z_4_3 * _s269 + _Z_4_4 * _s261)
    _Mbar_4_0 = _inv * (_Z_0_2 * _s287 + _Z_0_3 * _s282 + _Z_0_4 * _s294)
    _Mbar_4_1 = _inv * (_Z_1_2 * _s287 + _Z_1_3 * _s282 + _Z_1_4 * _s294)
    _Mbar_4_2 = _inv * (_Z_2_2 * _s287 + _Z_2_3 * _s282 + _Z_2_4 * _s294)
    _Mbar_4_3 = _inv * (_Z_3_2 * _s287 + _Z_3_3 * _s282 + _Z_3_4 * _s294)
    _Mbar_4_4 = _inv * (_Z_4_2 * _s287 + _Z_4_3 * _s282 + _Z_4_4 * _s294)
    return [_Mbar_0_0, _Mbar_0_1, _Mbar_0_2, _Mbar_0_3, _Mbar_0_4, _Mbar_1_0, _Mbar_1_1, _Mbar_1_2, _Mbar_1_3, _Mbar_1_4, _Mbar_2_0, _Mbar_2_1, _Mbar_2_2, _Mbar_2_3, _Mbar_2_4, _Mbar_3_0, _Mbar_3_1, _Mbar_3_2, _Mbar_3_3, _Mbar_3_4, _Mbar_4_0, _Mbar_4_1, _Mbar_4_2, _Mbar_4_3, _Mbar_4_4]


def _task_operational_mass_rows(_q, _p):
    """task_operational_mass over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp173 = 2*l
    _tmp174 = _tmp173*_tmp4
    _tmp175 = _tmp174*_tmp3
    _tmp176 = (1/2)*r
    _tmp8 = _tmp176*(_tmp0 + _tmp175)
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = np.sin(_tmp12)
    _tmp16 = _tmp11 - th2
    _tmp17 = np.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = np.sin(_tmp19)
    _tmp22 = _tmp16 - th3
    _tmp23 = np.sin(_tmp22)
    _tmp129 = l1*(_tmp13 + _tmp17)
    _tmp130 = l2*(_tmp20 + _tmp23)
    _tmp177 = _tmp176*_tmp4
    _tmp24 = _tmp177*(_tmp129 + _tmp130)
    _tmp25 = np.cos(_tmp12)
    _tmp26 = np.cos(_tmp16)
    _tmp27 = np.cos(_tmp19)
    _tmp28 = np.cos(_tmp22)
    _tmp132 = l1*(_tmp25 + _tmp26)
    _tmp133 = l2*(_tmp27 + _tmp28)
    _tmp29 = _tmp177*(_tmp132 + _tmp133)
    _tmp178 = _tmp0*_tmp174
    _tmp30 = _tmp176*(_tmp178 + _tmp3)
    _tmp179 = (1/2)*l2
    _tmp39 = _tmp179 * (_tmp23 - _tmp20)
    _tmp40 = _tmp179 * (_tmp28 - _tmp27)
    _tmp41 = np.cos(th2)
    _tmp43 = np.cos(_tmp18)
    _tmp45 = np.sin(th1)
    _tmp180 = l1*m2
    _tmp47 = _tmp180 + lc1*m1
    _tmp50 = r**2
    _tmp57 = 1/b**2
    _tmp138 = m1 + m2 + mt
    _tmp139 = l1**2
    _tmp140 = lc2**2
    _tmp141 = m2*(_tmp139 + _tmp140)
    _tmp181 = lc1**2*m1
    _tmp69 = (1/2)*_tmp57*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + 2*_tmp138*l**2 + _tmp141 + _tmp181)
    _tmp182 = _tmp140*m2
    _tmp70 = I2_zz - I2_xx + _tmp182
    _tmp183 = 2*th2
    _tmp72 = _tmp183 + 2*th3
    _tmp73 = np.cos(_tmp72)
    _tmp76 = _tmp139*m2 + _tmp181
    _tmp77 = I1_zz - I1_xx + _tmp76
    _tmp78 = np.cos(_tmp183)
    _tmp82 = np.cos(th1)
    _tmp150 = I1_xz*np.sin(_tmp183) + I2_xz*np.sin(_tmp72)
    _tmp184 = _tmp43*lc2
    _tmp185 = _tmp184*m2
    _tmp186 = _tmp185*_tmp82
    _tmp187 = _tmp47*l
    _tmp188 = _tmp187*_tmp82
    _tmp189 = _tmp180*_tmp184
    _tmp88 = _tmp50*_tmp57*(_tmp150 + _tmp173*_tmp186 + 2*_tmp41*(_tmp188 + _tmp189))
    _tmp190 = _tmp70*_tmp73
    _tmp191 = _tmp77*_tmp78
    _tmp154 = _tmp190 + _tmp191
    _tmp156 = _tmp138 + m0
    _tmp192 = 2 * _tmp57 * _tmp154 + 4 * _tmp69
    _tmp193 = (1/4)*_tmp50
    _tmp89 = _tmp193*(_tmp156 + _tmp192) + _tmp88
    _tmp92 = _tmp193*(_tmp156 - _tmp192) - _tmp88
    _tmp95 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp141 + (1/2)*_tmp181
    _tmp158 = _tmp150 + _tmp95
    _tmp194 = _tmp4*r
    _tmp96 = _tmp194*(_tmp158 + _tmp186*l + _tmp41*(_tmp188 + 2*_tmp189))
    _tmp161 = _tmp45*(_tmp185 + _tmp41*_tmp47)
    _tmp195 = _tmp154*_tmp4
    _tmp97 = -_tmp176*(_tmp161 + _tmp195) - _tmp96
    _tmp99 = np.sin(th2)
    _tmp102 = np.sin(_tmp18)
    _tmp196 = I2_yz*_tmp43
    _tmp197 = lc2*m2
    _tmp108 = _tmp194 * (_tmp102 * (I2_xy + _tmp197 * l * _tmp45) + _tmp196)
    _tmp198 = _tmp176*_tmp82
    _tmp199 = _tmp102*_tmp197*_tmp198
    _tmp109 = _tmp108 - _tmp199
    _tmp200 = I1_yz*_tmp41
    _tmp112 = _tmp194*(_tmp200 + _tmp99*(I1_xy + _tmp187*_tmp45))
    _tmp201 = _tmp198*_tmp47*_tmp99
    _tmp113 = _tmp109 + _tmp112 - _tmp201
    _tmp114 = _tmp176 * (_tmp195 - _tmp161) + _tmp96
    _tmp115 = _tmp108 + _tmp199
    _tmp116 = -_tmp112 - _tmp115 - _tmp201
    _tmp120 = I2_xy*_tmp102 + _tmp196
    _tmp121 = -I1_xy*_tmp99 - _tmp120 - _tmp200
    _tmp123 = I2_yy + _tmp182
    _tmp168 = np.cos(th3)
    _tmp202 = _tmp180*lc2
    _tmp203 = _tmp168*_tmp202
    _tmp124 = _tmp123 + _tmp203
    _tmp171 = _tmp3 - _tmp178
    _tmp172 = _tmp0 - _tmp175
    _tmp204 = _tmp171*_tmp176
    _tmp205 = _tmp172*_tmp176
    _tmp206 = _tmp43*l2
    _tmp207 = _tmp4 * _tmp50 * _tmp161
    _JT_0_2 = _tmp24 + _tmp8
    _JT_0_3 = _tmp204 - _tmp29
    _JT_1_2 = _tmp205 - _tmp24
    _JT_1_3 = _tmp29 + _tmp30
    _JT_2_2 = -1/2*_tmp129 - 1/2*_tmp130
    _JT_2_3 = (1/2)*_tmp132 + (1/2)*_tmp133
    _JT_3_2 = _tmp39 + 1 / 2 * l1 * (_tmp17 - _tmp13)
    _JT_3_3 = 1 / 2 * l1 * (_tmp25 - _tmp26) - _tmp40
    _JT_3_4 = _tmp206 + _tmp41*l1
    _JT_4_3 = -_tmp40
    _Mr_0_0 = _tmp207 + _tmp89
    _Mr_1_1 = _tmp89 - _tmp207
    _Mr_1_4 = -_tmp115
    _Mr_2_2 = _tmp158 + (1/2)*_tmp190 + (1/2)*_tmp191 + _tmp202*(_tmp168 + np.cos(_tmp183 + th3))
    _Mr_2_4 = -_tmp120
    _Mr_3_3 = I1_yy + _tmp123 + _tmp76 + 2 * _tmp203
    _Mr_4_1 = -_tmp115
    _Mr_4_2 = -_tmp120
    _s21 = _JT_3_3 + _tmp206
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp206
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp206 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _tmp205 * _s35
    _s55 = _JT_3_2 + _tmp206
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp206
    _s68 = _JT_3_2*_tmp206 - _s29
    _s90 = -_tmp30 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp39
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _tmp204 * _s35
    _s128 = _tmp30*_JT_1_2
    _s132 = _tmp30*_JT_2_2
    _s136 = _tmp30*_tmp39
    _s139 = _JT_0_2*_tmp30
    _s141 = _JT_2_3 + _tmp206
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp206
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp206
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _tmp204 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp30*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_tmp204 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_tmp204 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _tmp205*_JT_1_2
    _s187 = _tmp205*_JT_3_2
    _s189 = _tmp205*_tmp39
    _s191 = _JT_0_2*_tmp205
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _tmp205 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _tmp205*_tmp30
    _s228 = _tmp204*_tmp205
    _s230 = _tmp8 * (-_tmp30 * _s151) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s141) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp30 * _s34) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s21) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp30 * _s181) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s173) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp30 * _s68) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s55) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp30 * (_JT_2_2 * _JT_3_4)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s258) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp30 * _s259)
    _s266 = _JT_2_2 + _tmp206
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp30 * (_JT_2_2 * _tmp206)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s266) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _tmp206 - _tmp30 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s282 = _tmp8 * (-_tmp30 * (_s150 - _s279)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s277) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp30 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp30 * _s121) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s111) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp30 * (_s180 - _s23)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s291) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp30 * _s292 - _s23)
    _det = _tmp8 * _s90 + _tmp204 * _s37
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp92*_s127 + _tmp97*_s163 + _tmp113*_s154 + _tmp109*_s184)
    _Z_0_1 = _inv*(_tmp92*_s90 + _Mr_1_1*_s127 + _tmp114*_s163 + _tmp116*_s154 + _Mr_4_1*_s184)
    _Z_0_2 = _inv*(_tmp97*_s90 + _tmp114*_s127 + _Mr_2_2*_s163 + _tmp121*_s154 + _Mr_4_2*_s184)
    _Z_0_3 = _inv*(_tmp113*_s90 + _tmp116*_s127 + _tmp121*_s163 + _Mr_3_3*_s154 + _tmp124*_s184)
    _Z_0_4 = _inv*(_tmp109*_s90 + _Mr_1_4*_s127 + _Mr_2_4*_s163 + _tmp124*_s154 + _tmp123*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp92*_s212 + _tmp97*_s195 + _tmp113*_s217 + _tmp109*_s210)
    _Z_1_1 = _inv*(_tmp92*_s37 + _Mr_1_1*_s212 + _tmp114*_s195 + _tmp116*_s217 + _Mr_4_1*_s210)
    _Z_1_2 = _inv*(_tmp97*_s37 + _tmp114*_s212 + _Mr_2_2*_s195 + _tmp121*_s217 + _Mr_4_2*_s210)
    _Z_1_3 = _inv*(_tmp113*_s37 + _tmp116*_s212 + _tmp121*_s195 + _Mr_3_3*_s217 + _tmp124*_s210)
    _Z_1_4 = _inv*(_tmp109*_s37 + _Mr_1_4*_s212 + _Mr_2_4*_s195 + _tmp124*_s217 + _tmp123*_s210)
    _Z_2_0 = _inv * (_tmp97 * _s235 + _tmp113 * _s230 + _tmp109 * _s239)
    _Z_2_1 = _inv * (_tmp114 * _s235 + _tmp116 * _s230 + _Mr_4_1 * _s239)
    _Z_2_2 = _inv * (_Mr_2_2 * _s235 + _tmp121 * _s230 + _Mr_4_2 * _s239)
    _Z_2_3 = _inv * (_tmp121 * _s235 + _Mr_3_3 * _s230 + _tmp124 * _s239)
    _Z_2_4 = _inv * (_Mr_2_4 * _s235 + _tmp124 * _s230 + _tmp123 * _s239)
    _Z_3_0 = _inv * (_tmp97 * _s250 + _tmp113 * _s269 + _tmp109 * _s261)
    _Z_3_1 = _inv * (_tmp114 * _s250 + _tmp116 * _s269 + _Mr_4_1 * _s261)
    _Z_3_2 = _inv * (_Mr_2_2 * _s250 + _tmp121 * _s269 + _Mr_4_2 * _s261)
    _Z_3_3 = _inv * (_tmp121 * _s250 + _Mr_3_3 * _s269 + _tmp124 * _s261)
    _Z_3_4 = _inv * (_Mr_2_4 * _s250 + _tmp124 * _s269 + _tmp123 * _s261)
    _Z_4_0 = _inv * (_tmp97 * _s287 + _tmp113 * _s282 + _tmp109 * _s294)
    _Z_4_1 = _inv * (_tmp114 * _s287 + _tmp116 * _s282 + _Mr_4_1 * _s294)
    _Z_4_2 = _inv * (_Mr_2_2 * _s287 + _tmp121 * _s282 + _Mr_4_2 * _s294)
    _Z_4_3 = _inv * (_tmp121 * _s287 + _Mr_3_3 * _s282 + _tmp124 * _s294)
    _Z_4_4 = _inv * (_Mr_2_4 * _s287 + _tmp124 * _s282 + _tmp123 * _s294)
    _s21 = _JT_3_3 + _tmp206
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp206
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp206 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _tmp205 * _s35
    _s55 = _JT_3_2 + _tmp206
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp206
    _s68 = _JT_3_2*_tmp206 - _s29
    _s90 = -_tmp30 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp39
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _tmp204 * _s35
    _s128 = _tmp30*_JT_1_2
    _s132 = _tmp30*_JT_2_2
    _s136 = _tmp30*_tmp39
    _s139 = _JT_0_2*_tmp30
    _s141 = _JT_2_3 + _tmp206
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp206
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp206
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _tmp204 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp30*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_tmp204 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_tmp204 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _tmp205*_JT_1_2
    _s187 = _tmp205*_JT_3_2
    _s189 = _tmp205*_tmp39
    _s191 = _JT_0_2*_tmp205
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _tmp205 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _tmp205*_tmp30
    _s228 = _tmp204*_tmp205
    _s230 = _tmp8 * (-_tmp30 * _s151) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s141) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp30 * _s34) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s21) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp30 * _s181) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s173) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp30 * _s68) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s55) * (-_tmp204 * _s220) - -_s228 * (-_tmp30 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp30 * (_JT_2_2 * _JT_3_4)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s258) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp30 * _s259)
    _s266 = _JT_2_2 + _tmp206
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp30 * (_JT_2_2 * _tmp206)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s266) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _tmp206 - _tmp30 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s282 = _tmp8 * (-_tmp30 * (_s150 - _s279)) + _tmp204 * (_tmp30 * _s220) - (-_tmp30 - _s277) * (-_tmp204 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp30 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp30 * _s121) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s111) * (-_tmp204 * _s220) + -_s228 * (-_tmp30 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp30 * (_s180 - _s23)) - _tmp204 * (_tmp30 * _s220) + (-_tmp30 - _s291) * (-_tmp204 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp30 * _s292 - _s23)
    _det = _tmp8 * _s90 + _tmp204 * _s37
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s90 + _Z_0_1*_s127 + _Z_0_2*_s163 + _Z_0_3*_s154 + _Z_0_4*_s184)
    _Mbar_0_1 = _inv*(_Z_1_0*_s90 + _Z_1_1*_s127 + _Z_1_2*_s163 + _Z_1_3*_s154 + _Z_1_4*_s184)
    _Mbar_0_2 = _inv*(_Z_2_0*_s90 + _Z_2_1*_s127 + _Z_2_2*_s163 + _Z_2_3*_s154 + _Z_2_4*_s184)
    _Mbar_0_3 = _inv*(_Z_3_0*_s90 + _Z_3_1*_s127 + _Z_3_2*_s163 + _Z_3_3*_s154 + _Z_3_4*_s184)
    _Mbar_0_4 = _inv*(_Z_4_0*_s90 + _Z_4_1*_s127 + _Z_4_2*_s163 + _Z_4_3*_s154 + _Z_4_4*_s184)
    _Mbar_1_0 = _inv*(_Z_0_0*_s37 + _Z_0_1*_s212 + _Z_0_2*_s195 + _Z_0_3*_s217 + _Z_0_4*_s210)
    _Mbar_1_1 = _inv*(_Z_1_0*_s37 + _Z_1_1*_s212 + _Z_1_2*_s195 + _Z_1_3*_s217 + _Z_1_4*_s210)
    _Mbar_1_2 = _inv*(_Z_2_0*_s37 + _Z_2_1*_s212 + _Z_2_2*_s195 + _Z_2_3*_s217 + _Z_2_4*_s210)
    _Mbar_1_3 = _inv*(_Z_3_0*_s37 + _Z_3_1*_s212 + _Z_3_2*_s195 + _Z_3_3*_s217 + _Z_3_4*_s210)
    _Mbar_1_4 = _inv*(_Z_4_0*_s37 + _Z_4_1*_s212 + _Z_4_2*_s195 + _Z_4_3*_s217 + _Z_4_4*_s210)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s235 + _Z_0_3 * _s230 + _Z_0_4 * _s239)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s235 + _Z_1_3 * _s230 + _Z_1_4 * _s239)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s235 + _Z_2_3 * _s230 + _Z_2_4 * _s239)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s235 + _Z_3_3 * _s230 + _Z_3_4 * _s239)
    _Mbar_2_4 = _inv * (_Z_4_2 * _s235 + _Z_4_3 * _s230 + _Z_4_4 * _s239)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s250 + _Z_0_3 * _s269 + _Z_0_4 * _s261)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s250 + _Z_1_3 * _s269 + _Z_1_4 * _s261)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s250 + _Z_2_3 * _s269 + _Z_2_4 * _s261)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s250 + _Z_3_3 * _s269 + _Z_3_4 * _s261)
    _Mbar_3_4 = _inv * (_Z_4_2 * _s250 + _Z_4_3 * _s269 + _Z_4_4 * _s261)
    _Mbar_4_0 = _inv * (_Z_0_2 * _s287 + _Z_0_3 * _s282 + _Z_0_4 * _s294)
    _Mbar_4_1 = _inv * (_Z_1_2 * _s287 + _Z_1_3 * _s282 + _Z_1_4 * _s294)
    _Mbar_4_2 = _inv * (_Z_2_2 * _s287 + _Z_2_3 * _s282 + _Z_2_4 * _s294)
    _Mbar_4_3 = _inv * (_Z_3_2 * _s287 + _Z_3_3 * _s282 + _Z_3_4 * _s294)
    _Mbar_4_4 = _inv * (_Z_4_2 * _s287 + _Z_4_3 * _s282 + _Z_4_4 * _s294)
    return [_Mbar_0_0, _Mbar_0_1, _Mbar_0_2, _Mbar_0_3, _Mbar_0_4, _Mbar_1_0, _Mbar_1_1, _Mbar_1_2, _Mbar_1_3, _Mbar_1_4, _Mbar_2_0, _Mbar_2_1, _Mbar_2_2, _Mbar_2_3, _Mbar_2_4, _Mbar_3_0, _Mbar_3_1, _Mbar_3_2, _Mbar_3_3, _Mbar_3_4, _Mbar_4_0, _Mbar_4_1, _Mbar_4_2, _Mbar_4_3, _Mbar_4_4]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OPERATIONAL_MASS_PACK = struct.Struct("25d").pack_into


def task_operational_mass(q, p):
    r"""Mbar = J^-T M' J^-1 (task, eq. 24).

    Returns shape (..., 5, 5). Operations after CSE: 242.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_task_operational_mass_rows, (_q, _p,), (5, 5))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_operational_mass_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_operational_mass_rows, (_q[None, :], _p[None, :], ), (5, 5))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
        _TASK_OPERATIONAL_MASS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 5))
    _TASK_OPERATIONAL_MASS_PACK(_out, 0, *_res)
    return _out


def _task_operational_bias_constants(_p):
    """The terms of task_operational_bias that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, _, l1, lc1, m2, I2_xx, I2_yy, I2_zz, _, I2_xz, _, l2, lc2, l, b, r, _, = _p
    _tmp4 = 1.0/b
    _tmp247 = 2.0*_tmp4
    _tmp248 = _tmp247*l
    _tmp250 = (1/2)*r
    _tmp253 = _tmp250*_tmp4
    _tmp257 = (1/2)*l2
    _tmp258 = l1*m2
    _tmp49 = _tmp258 + lc1*m1
    _tmp52 = (r*r)
    _tmp59 = 1.0/(b*b)
    _tmp259 = (lc1*lc1)*m1
    _tmp260 = m1 + m2 + mt
    _tmp261 = 2.0*_tmp260
    _tmp262 = (l1*l1)
    _tmp263 = (lc2*lc2)
    _tmp264 = m2*(_tmp262 + _tmp263)
    _tmp265 = (1/2)*_tmp59
    _tmp71 = _tmp265*(2.0*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2.0*It_zz + _tmp259 + _tmp261*(l*l) + _tmp264)
    _tmp266 = _tmp263*m2
    _tmp72 = I2_zz - I2_xx + _tmp266
    _tmp78 = _tmp259 + _tmp262*m2
    _tmp79 = I1_zz - I1_xx + _tmp78
    _tmp268 = _tmp49*l
    _tmp270 = _tmp258*lc2
    _tmp273 = lc2*m2
    _tmp278 = _tmp52*_tmp59
    _tmp279 = 4.0*_tmp71
    _k0 = 2.0 * _tmp59
    _tmp284 = _tmp260 + m0
    _tmp285 = (1/4)*_tmp52
    _tmp99 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp259 + (1/2)*_tmp264
    _tmp287 = _tmp4*r
    _k1 = -I1_xy
    _tmp129 = I2_yy + _tmp266
    _k2 = _tmp261 * l
    _tmp308 = _tmp273*l
    _k3 = 2.0 * I2_xz
    _k4 = 2.0 * _tmp308
    _k5 = 2.0 * _tmp270
    _k6 = 2.0 * I1_xz
    _tmp322 = _tmp278*l
    _tmp323 = (1/2)*_tmp4
    _k7 = _tmp323 * _tmp52
    _tmp330 = _tmp265*_tmp52
    _k8 = _tmp4 * _tmp52
    _tmp355 = (1/4)*_tmp4
    _k9 = 1 / 2 * r
    _k10 = 1 / 2 * l1
    _k11 = I1_yy + _tmp129 + _tmp78
    return (_tmp4, _tmp247, _tmp248, _tmp250, _tmp253, _tmp257, _tmp258, _tmp49, _tmp52, _tmp59, _tmp259, _tmp260, _tmp261, _tmp262, _tmp263, _tmp264, _tmp265, _tmp71, _tmp266, _tmp72, _tmp78, _tmp79, _tmp268, _tmp270, _tmp273, _tmp278, _tmp279, _k0, _tmp284, _tmp285, _tmp99, _tmp287, _k1, _tmp129, _k2, _tmp308, _k3, _k4, _k5, _k6, _tmp322, _tmp323, _k7, _tmp330, _k8, _tmp355, _k9, _k10, _k11,)


#: (p, _task_operational_bias_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OPERATIONAL_BIAS_CONSTANTS = [(None, (), None)]


def _task_operational_bias_single(_q, _eta, _p):
    """task_operational_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, I1_xy, I1_xz, I1_yz, l1, _, _, _, _, _, I2_xy, I2_xz, I2_yz, l2, _, l, _, r, _, = _p
    _c = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OPERATIONAL_BIAS_CONSTANTS[0] = (_p[:], _task_operational_bias_constants(_p), None)
    _tmp4, _tmp247, _tmp248, _tmp250, _tmp253, _tmp257, _tmp258, _tmp49, _tmp52, _tmp59, _tmp259, _tmp260, _tmp261, _tmp262, _tmp263, _tmp264, _tmp265, _tmp71, _tmp266, _tmp72, _tmp78, _tmp79, _tmp268, _tmp270, _tmp273, _tmp278, _tmp279, _k0, _tmp284, _tmp285, _tmp99, _tmp287, _k1, _tmp129, _k2, _tmp308, _k3, _k4, _k5, _k6, _tmp322, _tmp323, _k7, _tmp330, _k8, _tmp355, _k9, _k10, _k11, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp249 = _tmp248*_tmp3
    _tmp8 = _tmp250*(_tmp0 + _tmp249)
    _tmp11 = th1 + th2
    _tmp12 = _tmp11 + phi
    _tmp13 = math.sin(_tmp12)
    _tmp16 = th1 - th2
    _tmp17 = _tmp16 + phi
    _tmp18 = math.sin(_tmp17)
    _tmp19 = th2 + th3
    _tmp20 = _tmp19 + th1
    _tmp21 = _tmp20 + phi
    _tmp22 = math.sin(_tmp21)
    _tmp24 = _tmp17 - th3
    _tmp25 = math.sin(_tmp24)
    _tmp251 = l1*(_tmp13 + _tmp18)
    _tmp252 = l2*(_tmp22 + _tmp25)
    _tmp26 = _tmp253*(_tmp251 + _tmp252)
    _tmp27 = math.cos(_tmp12)
    _tmp28 = math.cos(_tmp17)
    _tmp29 = math.cos(_tmp21)
    _tmp30 = math.cos(_tmp24)
    _tmp254 = l1*(_tmp27 + _tmp28)
    _tmp255 = l2*(_tmp29 + _tmp30)
    _tmp31 = _tmp253*(_tmp254 + _tmp255)
    _tmp256 = _tmp0*_tmp248
    _tmp32 = _tmp250*(_tmp256 + _tmp3)
    _tmp41 = _tmp257 * (_tmp25 - _tmp22)
    _tmp42 = _tmp257 * (_tmp30 - _tmp29)
    _tmp43 = math.cos(th2)
    _tmp45 = math.cos(_tmp19)
    _tmp47 = math.sin(th1)
    _tmp267 = 2.0*th2
    _tmp74 = _tmp267 + 2.0*th3
    _tmp75 = math.cos(_tmp74)
    _tmp80 = math.cos(_tmp267)
    _tmp82 = math.sin(_tmp267)
    _tmp84 = math.sin(_tmp74)
    _tmp86 = math.cos(th1)
    _tmp269 = _tmp268*_tmp86
    _tmp271 = _tmp270*_tmp45
    _tmp272 = 2.0*_tmp43
    _tmp274 = _tmp273*_tmp45
    _tmp275 = _tmp274*_tmp86
    _tmp276 = _tmp275*l
    _tmp277 = I1_xz*_tmp82 + I2_xz*_tmp84
    _tmp92 = _tmp278*(_tmp272*(_tmp269 + _tmp271) + 2.0*_tmp276 + _tmp277)
    _tmp280 = _tmp72*_tmp75
    _tmp281 = _tmp79*_tmp80
    _tmp282 = _tmp280 + _tmp281
    _tmp283 = _k0 * _tmp282
    _tmp356 = _tmp279 + _tmp283
    _tmp93 = _tmp285*(_tmp284 + _tmp356) + _tmp92
    _tmp96 = _tmp285*(_tmp284 - _tmp356) - _tmp92
    _tmp286 = _tmp277 + _tmp99
    _tmp100 = _tmp287*(_tmp276 + _tmp286 + _tmp43*(_tmp269 + 2.0*_tmp271))
    _tmp288 = _tmp282*_tmp4
    _tmp289 = _tmp43*_tmp49
    _tmp290 = _tmp274 + _tmp289
    _tmp291 = _tmp290*_tmp47
    _tmp101 = -_tmp100 - _tmp250*(_tmp288 + _tmp291)
    _tmp102 = math.sin(th2)
    _tmp106 = math.sin(_tmp19)
    _tmp292 = I2_yz*_tmp45
    _tmp293 = _tmp273*_tmp47
    _tmp294 = I2_xy + _tmp293*l
    _tmp112 = _tmp287*(_tmp106*_tmp294 + _tmp292)
    _tmp295 = _tmp250*_tmp86
    _tmp296 = _tmp106*_tmp273*_tmp295
    _tmp113 = _tmp112 - _tmp296
    _tmp297 = I1_yz*_tmp43
    _tmp117 = _tmp287*(_tmp102*(I1_xy + _tmp268*_tmp47) + _tmp297)
    _tmp298 = _tmp102*_tmp49
    _tmp299 = _tmp295*_tmp298
    _tmp118 = _tmp113 + _tmp117 - _tmp299
    _tmp119 = _tmp100 + _tmp250*(_tmp288 - _tmp291)
    _tmp120 = _tmp112 + _tmp296
    _tmp121 = -_tmp117 - _tmp120 - _tmp299
    _tmp125 = _tmp267 + th3
    _tmp126 = I2_xy*_tmp106 + _tmp292
    _tmp127 = _k1 * _tmp102 - _tmp126 - _tmp297
    _tmp300 = math.cos(th3)
    _tmp301 = _tmp270*_tmp300
    _tmp130 = _tmp129 + _tmp301
    _tmp302 = I2_yz*_tmp106
    _tmp135 = _tmp247*(_tmp294*_tmp45 - _tmp302)
    _tmp136 = _tmp135 - _tmp275
    _tmp138 = (th3_dot*th3_dot)
    _tmp141 = _tmp290*_tmp86
    _tmp142 = _tmp141 - _tmp248*_tmp291
    _tmp144 = (th1_dot*th1_dot)
    _tmp149 = _tmp19 - th1
    _tmp303 = _tmp49*math.cos(_tmp16)
    _tmp304 = _tmp273*math.cos(_tmp149)
    _tmp151 = _tmp303 + _tmp304
    _tmp305 = _tmp49*math.cos(_tmp11)
    _tmp306 = _tmp273*math.cos(_tmp20)
    _tmp154 = _tmp305 + _tmp306
    _tmp155 = _tmp151 + _tmp154 + _k2
    _tmp160 = (theta_r_dot*theta_r_dot)
    _tmp307 = _tmp106*_tmp293
    _tmp309 = _tmp72*_tmp84
    _tmp310 = _k3 * _tmp75
    _tmp358 = _tmp309 - _tmp310
    _tmp312 = _k4 * _tmp106 * _tmp86 + _tmp358
    _tmp359 = _tmp312*_tmp4
    _tmp171 = _tmp307 + _tmp359
    _tmp313 = I1_xy*_tmp43 - I1_yz*_tmp102
    _tmp174 = _tmp247*_tmp313
    _tmp175 = (th2_dot*th2_dot)
    _tmp178 = math.sin(_tmp20)
    _tmp180 = math.sin(_tmp149)
    _tmp314 = _tmp308*(_tmp178 + _tmp180)
    _tmp181 = _tmp247*(_tmp314 + _tmp358)
    _tmp182 = _tmp181 - _tmp306
    _tmp315 = math.sin(_tmp125)
    _tmp316 = math.sin(th3)
    _tmp317 = _tmp270*(_tmp315 + _tmp316)
    _tmp186 = _tmp247*_tmp317
    _tmp187 = _tmp182 + _tmp186 + _tmp304
    _tmp198 = math.sin(_tmp16)
    _tmp200 = math.sin(_tmp11)
    _tmp318 = _tmp268 * (_tmp200 - _tmp198)
    _tmp319 = _k5 * _tmp315 - _k6 * _tmp80 + _tmp79 * _tmp82
    _tmp201 = _tmp247*(_tmp318 + _tmp319)
    _tmp202 = _tmp151 + _tmp182 + _tmp201 - _tmp305
    _tmp204 = -_tmp135 - _tmp275
    _tmp320 = _tmp248*_tmp47
    _tmp205 = _tmp141 + _tmp289*_tmp320
    _tmp206 = _tmp205 + _tmp274*_tmp320
    _tmp207 = (theta_l_dot*theta_l_dot)
    _tmp210 = _tmp307 - _tmp359
    _tmp211 = _tmp181 - _tmp304
    _tmp212 = _tmp186 + _tmp211 + _tmp306
    _tmp214 = _tmp154 + _tmp201 + _tmp211 - _tmp303
    _tmp216 = I2_xy*_tmp45 - _tmp302
    _tmp222 = _tmp317 + _tmp358
    _tmp227 = _tmp319 + _tmp358
    _tmp235 = _tmp207 - _tmp160
    _tmp360 = theta_l_dot*theta_r_dot
    _tmp369 = 2.0*_tmp360
    _tmp321 = _tmp160 + _tmp207 - _tmp369
    _tmp236 = -_tmp321*_tmp322
    _tmp324 = _k7 * _tmp235
    _tmp237 = _tmp0*_tmp236 + _tmp3*_tmp324
    _tmp238 = _tmp236 * _tmp3 - _tmp0 * _tmp324
    _tmp325 = (1/2)*_tmp144
    _tmp326 = (1/2)*_tmp175
    _tmp361 = theta_l_dot - theta_r_dot
    _tmp362 = _tmp287*_tmp361
    _tmp239 = _tmp321*_tmp330 + _tmp325 + _tmp326 - _tmp362*th1_dot
    _tmp370 = _tmp362 - th1_dot
    _tmp377 = _tmp370*th2_dot
    _tmp240 = _tmp239 + _tmp377
    _tmp242 = _tmp239 - _tmp377
    _tmp333 = th2_dot*th3_dot
    _tmp244 = (1/2)*_tmp138 + _tmp333
    _tmp378 = _tmp370*th3_dot
    _tmp245 = l2*(-_tmp240 - _tmp244 - _tmp378)
    _tmp246 = l2*(-_tmp242 - _tmp244 + _tmp378)
    _tmp334 = _tmp3 - _tmp256
    _tmp335 = _tmp0 - _tmp249
    _tmp336 = _tmp45*l2
    _tmp337 = _k8 * _tmp291
    _tmp340 = _tmp138 + 2.0*_tmp333
    _tmp341 = (1/2)*_tmp340
    _tmp343 = _tmp155*_tmp330
    _tmp363 = 2.0*th1_dot
    _tmp344 = _tmp187 * th3_dot - _tmp142 * _tmp363 + _tmp202 * th2_dot
    _tmp345 = _tmp106*_tmp270*_tmp272
    _tmp346 = _tmp345*_tmp4
    _tmp347 = _tmp298*_tmp47
    _tmp348 = 2.0*_tmp102*_tmp269 + _tmp319
    _tmp349 = _tmp206*_tmp363 + _tmp212*th3_dot + _tmp214*th2_dot
    _tmp351 = _tmp227*th2_dot
    _tmp352 = _tmp270*_tmp316
    _tmp353 = _tmp278*_tmp360
    _tmp364 = _tmp361*r
    _tmp354 = -4.0*_tmp364*th1_dot
    _tmp367 = _tmp348*_tmp4
    _tmp373 = _tmp253*_tmp361
    _tmp375 = _tmp345 + _tmp358
    _JT_0_1 = _tmp250*_tmp334
    _JT_0_2 = _tmp26 + _tmp8
    _JT_0_3 = _k9 * _tmp334 - _tmp31
    _JT_1_0 = _tmp250*_tmp335
    _JT_1_2 = _k9 * _tmp335 - _tmp26
    _JT_1_3 = _tmp31 + _tmp32
    _JT_2_2 = -1/2*_tmp251 - 1/2*_tmp252
    _JT_2_3 = (1/2)*_tmp254 + (1/2)*_tmp255
    _JT_3_2 = _tmp41 + _k10 * (_tmp18 - _tmp13)
    _JT_3_3 = _k10 * (_tmp27 - _tmp28) - _tmp42
    _JT_3_4 = _tmp336 + _tmp43*l1
    _JT_4_3 = -_tmp42
    _Mr_0_0 = _tmp337 + _tmp93
    _Mr_1_1 = _tmp93 - _tmp337
    _Mr_1_4 = -_tmp120
    _Mr_2_2 = _tmp270*(_tmp300 + math.cos(_tmp125)) + (1/2)*_tmp280 + (1/2)*_tmp281 + _tmp286
    _Mr_2_4 = -_tmp126
    _Mr_3_3 = _k11 + 2.0 * _tmp301
    _Mr_4_1 = -_tmp120
    _Mr_4_2 = -_tmp126
    _Vr_0_0 = r * (_tmp136 * _tmp341 - _tmp142 * _tmp325 + _tmp326 * (_tmp136 + _tmp174 + _tmp289 * (_tmp320 - _tmp86)) + _tmp343 * (_tmp360 - _tmp160) - _tmp344 * _tmp373 + th1_dot * (th2_dot * (_tmp171 + _tmp347 + _tmp367) + th3_dot * (_tmp171 + _tmp346)))
    _Vr_1_0 = r * (_tmp204 * _tmp341 - _tmp206 * _tmp325 + _tmp326 * (-_tmp135 - _tmp174 - _tmp205) + _tmp343 * (_tmp360 - _tmp207) + _tmp349 * _tmp373 + th1_dot * (th2_dot * (_tmp210 + _tmp347 - _tmp367) + th3_dot * (_tmp210 - _tmp346)))
    _Vr_2_0 = _tmp175 * (-_tmp216 - _tmp313) - _tmp216 * _tmp340 - _tmp291 * _tmp322 * _tmp369 + _tmp323 * (2.0 * _tmp364 * (_tmp222 * th3_dot + _tmp351) + _tmp52 * (_tmp160 * _tmp206 - _tmp142 * _tmp207)) + th1_dot * (-_tmp351 - _tmp375 * th3_dot)
    _Vr_3_0 = _tmp227*_tmp325 - _tmp340*_tmp352 - _tmp353*(_tmp227 + _tmp314 + _tmp318) + _tmp355*(_tmp227*_tmp354 + _tmp52*(_tmp160*_tmp214 + _tmp202*_tmp207))
    _Vr_4_0 = _tmp175*_tmp352 + _tmp325*_tmp375 - _tmp353*(_tmp222 + _tmp314) + _tmp355*(_tmp222*_tmp354 + _tmp52*(_tmp160*_tmp212 + _tmp187*_tmp207))
    _Jdv_2_0 = _tmp237 + _tmp245*_tmp30 + _tmp246*_tmp29 - l1*(_tmp240*_tmp28 + _tmp242*_tmp27)
    _Jdv_3_0 = _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25 - l1*(_tmp13*_tmp242 + _tmp18*_tmp240)
    _Jdv_4_0 = -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp175 + _tmp340)
    _s21 = _JT_3_3 + _tmp336
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp336
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp336 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _JT_1_0 * _s35
    _s55 = _JT_3_2 + _tmp336
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp336
    _s68 = _JT_3_2*_tmp336 - _s29
    _s90 = -_tmp32 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp41
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _JT_0_1 * _s35
    _s128 = _tmp32*_JT_1_2
    _s132 = _tmp32*_JT_2_2
    _s136 = _tmp32*_tmp41
    _s139 = _JT_0_2*_tmp32
    _s141 = _JT_2_3 + _tmp336
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp336
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp336
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp32*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _JT_1_0*_JT_1_2
    _s187 = _JT_1_0*_JT_3_2
    _s189 = _JT_1_0*_tmp41
    _s191 = _JT_0_2*_JT_1_0
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _JT_1_0 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _JT_1_0*_tmp32
    _s228 = _JT_0_1*_JT_1_0
    _s230 = _tmp8 * (-_tmp32 * _s151) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s141) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp32 * _s34) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s21) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp32 * _s181) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s173) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp32 * _s68) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s55) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp32 * (_JT_2_2 * _JT_3_4)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s258) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp32 * _s259)
    _s266 = _JT_2_2 + _tmp336
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp32 * (_JT_2_2 * _tmp336)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s266) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _tmp336 - _tmp32 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s282 = _tmp8 * (-_tmp32 * (_s150 - _s279)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s277) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp32 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp32 * _s121) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s111) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp32 * (_s180 - _s23)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s291) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp32 * _s292 - _s23)
    _det = _tmp8 * _s90 + _JT_0_1 * _s37
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp96*_s127 + _tmp101*_s163 + _tmp118*_s154 + _tmp113*_s184)
    _Z_0_1 = _inv*(_tmp96*_s90 + _Mr_1_1*_s127 + _tmp119*_s163 + _tmp121*_s154 + _Mr_4_1*_s184)
    _Z_0_2 = _inv*(_tmp101*_s90 + _tmp119*_s127 + _Mr_2_2*_s163 + _tmp127*_s154 + _Mr_4_2*_s184)
    _Z_0_3 = _inv*(_tmp118*_s90 + _tmp121*_s127 + _tmp127*_s163 + _Mr_3_3*_s154 + _tmp130*_s184)
    _Z_0_4 = _inv*(_tmp113*_s90 + _Mr_1_4*_s127 + _Mr_2_4*_s163 + _tmp130*_s154 + _tmp129*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp96*_s212 + _tmp101*_s195 + _tmp118*_s217 + _tmp113*_s210)
    _Z_1_1 = _inv*(_tmp96*_s37 + _Mr_1_1*_s212 + _tmp119*_s195 + _tmp121*_s217 + _Mr_4_1*_s210)
    _Z_1_2 = _inv*(_tmp101*_s37 + _tmp119*_s212 + _Mr_2_2*_s195 + _tmp127*_s217 + _Mr_4_2*_s210)
    _Z_1_3 = _inv*(_tmp118*_s37 + _tmp121*_s212 + _tmp127*_s195 + _Mr_3_3*_s217 + _tmp130*_s210)
    _Z_1_4 = _inv*(_tmp113*_s37 + _Mr_1_4*_s212 + _Mr_2_4*_s195 + _tmp130*_s217 + _tmp129*_s210)
    _Z_2_0 = _inv * (_tmp101 * _s235 + _tmp118 * _s230 + _tmp113 * _s239)
    _Z_2_1 = _inv * (_tmp119 * _s235 + _tmp121 * _s230 + _Mr_4_1 * _s239)
    _Z_2_2 = _inv * (_Mr_2_2 * _s235 + _tmp127 * _s230 + _Mr_4_2 * _s239)
    _Z_2_3 = _inv * (_tmp127 * _s235 + _Mr_3_3 * _s230 + _tmp130 * _s239)
    _Z_2_4 = _inv * (_Mr_2_4 * _s235 + _tmp130 * _s230 + _tmp129 * _s239)
    _Z_3_0 = _inv * (_tmp101 * _s250 + _tmp118 * _s269 + _tmp113 * _s261)
    _Z_3_1 = _inv * (_tmp119 * _s250 + _tmp121 * _s269 + _Mr_4_1 * _s261)
    _Z_3_2 = _inv * (_Mr_2_2 * _s250 + _tmp127 * _s269 + _Mr_4_2 * _s261)
    _Z_3_3 = _inv * (_tmp127 * _s250 + _Mr_3_3 * _s269 + _tmp130 * _s261)
    _Z_3_4 = _inv * (_Mr_2_4 * _s250 + _tmp130 * _s269 + _tmp129 * _s261)
    _Z_4_0 = _inv * (_tmp101 * _s287 + _tmp118 * _s282 + _tmp113 * _s294)
    _Z_4_1 = _inv * (_tmp119 * _s287 + _tmp121 * _s282 + _Mr_4_1 * _s294)
    _Z_4_2 = _inv * (_Mr_2_2 * _s287 + _tmp127 * _s282 + _Mr_4_2 * _s294)
    _Z_4_3 = _inv * (_tmp127 * _s287 + _Mr_3_3 * _s282 + _tmp130 * _s294)
    _Z_4_4 = _inv * (_Mr_2_4 * _s287 + _tmp130 * _s282 + _tmp129 * _s294)
    _s21 = _JT_3_3 + _tmp336
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp336
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp336 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _JT_1_0 * _s35
    _s55 = _JT_3_2 + _tmp336
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp336
    _s68 = _JT_3_2*_tmp336 - _s29
    _s90 = -_tmp32 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp41
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _JT_0_1 * _s35
    _s128 = _tmp32*_JT_1_2
    _s132 = _tmp32*_JT_2_2
    _s136 = _tmp32*_tmp41
    _s139 = _JT_0_2*_tmp32
    _s141 = _JT_2_3 + _tmp336
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp336
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp336
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp32*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _JT_1_0*_JT_1_2
    _s187 = _JT_1_0*_JT_3_2
    _s189 = _JT_1_0*_tmp41
    _s191 = _JT_0_2*_JT_1_0
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _JT_1_0 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _JT_1_0*_tmp32
    _s228 = _JT_0_1*_JT_1_0
    _s230 = _tmp8 * (-_tmp32 * _s151) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s141) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp32 * _s34) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s21) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp32 * _s181) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s173) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp32 * _s68) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s55) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp32 * (_JT_2_2 * _JT_3_4)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s258) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp32 * _s259)
    _s266 = _JT_2_2 + _tmp336
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp32 * (_JT_2_2 * _tmp336)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s266) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _tmp336 - _tmp32 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s282 = _tmp8 * (-_tmp32 * (_s150 - _s279)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s277) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp32 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp32 * _s121) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s111) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp32 * (_s180 - _s23)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s291) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp32 * _s292 - _s23)
    _det = _tmp8 * _s90 + _JT_0_1 * _s37
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s90 + _Z_0_1*_s127 + _Z_0_2*_s163 + _Z_0_3*_s154 + _Z_0_4*_s184)
    _Mbar_0_1 = _inv*(_Z_1_0*_s90 + _Z_1_1*_s127 + _Z_1_2*_s163 + _Z_1_3*_s154 + _Z_1_4*_s184)
    _Mbar_0_2 = _inv*(_Z_2_0*_s90 + _Z_2_1*_s127 + _Z_2_2*_s163 + _Z_2_3*_s154 + _Z_2_4*_s184)
    _Mbar_0_3 = _inv*(_Z_3_0*_s90 + _Z_3_1*_s127 + _Z_3_2*_s163 + _Z_3_3*_s154 + _Z_3_4*_s184)
    _Mbar_0_4 = _inv*(_Z_4_0*_s90 + _Z_4_1*_s127 + _Z_4_2*_s163 + _Z_4_3*_s154 + _Z_4_4*_s184)
    _Mbar_1_0 = _inv*(_Z_0_0*_s37 + _Z_0_1*_s212 + _Z_0_2*_s195 + _Z_0_3*_s217 + _Z_0_4*_s210)
    _Mbar_1_1 = _inv*(_Z_1_0*_s37 + _Z_1_1*_s212 + _Z_1_2*_s195 + _Z_1_3*_s217 + _Z_1_4*_s210)
    _Mbar_1_2 = _inv*(_Z_2_0*_s37 + _Z_2_1*_s212 + _Z_2_2*_s195 + _Z_2_3*_s217 + _Z_2_4*_s210)
    _Mbar_1_3 = _inv*(_Z_3_0*_s37 + _Z_3_1*_s212 + _Z_3_2*_s195 + _Z_3_3*_s217 + _Z_3_4*_s210)
    _Mbar_1_4 = _inv*(_Z_4_0*_s37 + _Z_4_1*_s212 + _Z_4_2*_s195 + _Z_4_3*_s217 + _Z_4_4*_s210)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s235 + _Z_0_3 * _s230 + _Z_0_4 * _s239)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s235 + _Z_1_3 * _s230 + _Z_1_4 * _s239)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s235 + _Z_2_3 * _s230 + _Z_2_4 * _s239)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s235 + _Z_3_3 * _s230 + _Z_3_4 * _s239)
    _Mbar_2_4 = _inv * (_Z_4_2 * _s235 + _Z_4_3 * _s230 + _Z_4_4 * _s239)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s250 + _Z_0_3 * _s269 + _Z_0_4 * _s261)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s250 + _Z_1_3 * _s269 + _Z_1_4 * _s261)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s250 + _Z_2_3 * _s269 + _Z_2_4 * _s261)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s250 + _Z_3_3 * _s269 + _Z_3_4 * _s261)
    _Mbar_3_4 = _inv * (_Z_4_2 * _s250 + _Z_4_3 * _s269 + _Z_4_4 * _s261)
    _Mbar_4_0 = _inv * (_Z_0_2 * _s287 + _Z_0_3 * _s282 + _Z_0_4 * _s294)
    _Mbar_4_1 = _inv * (_Z_1_2 * _s287 + _Z_1_3 * _s282 + _Z_1_4 * _s294)
    _Mbar_4_2 = _inv * (_Z_2_2 * _s287 + _Z_2_3 * _s282 + _Z_2_4 * _s294)
    _Mbar_4_3 = _inv * (_Z_3_2 * _s287 + _Z_3_3 * _s282 + _Z_3_4 * _s294)
    _Mbar_4_4 = _inv * (_Z_4_2 * _s287 + _Z_4_3 * _s282 + _Z_4_4 * _s294)
    _s21 = _JT_3_3 + _tmp336
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp336
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp336 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _JT_1_0 * _s35
    _s55 = _JT_3_2 + _tmp336
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp336
    _s68 = _JT_3_2*_tmp336 - _s29
    _s90 = -_tmp32 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp41
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _tmp32*_JT_1_2
    _s131 = _tmp32*_JT_2_2
    _s135 = _tmp32*_tmp41
    _s138 = _JT_0_2*_tmp32
    _s140 = _JT_2_3 + _tmp336
    _s141 = -_s140
    _s142 = _JT_1_3*_JT_2_2
    _s146 = -_JT_2_3 * _tmp336
    _s147 = -_JT_1_2*_s141 - _s142 - _s146
    _s148 = _JT_2_2*_JT_2_3
    _s149 = _JT_2_2*_JT_4_3
    _s150 = _JT_2_3 * _tmp336
    _s151 = -_JT_1_2 * _s150 - _JT_1_3 * _s148 - _s141 * _s142
    _s152 = -_JT_1_2 - _s140
    _s154 = _tmp32*_JT_3_2
    _s157 = _JT_1_3 * _JT_3_2
    _s158 = -_JT_1_2*_s22 - _s157 - _s27
    _s159 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s157 * _s22
    _s160 = -_JT_1_2 - _s21
    _s170 = _JT_2_3 + _JT_3_4
    _s171 = -_s170
    _s174 = -_JT_2_3 * _JT_3_4
    _s175 = -_JT_1_2*_s171 - _s142 - _s174
    _s177 = _JT_2_2*_JT_3_3
    _s178 = _JT_2_3 * _JT_3_4
    _s179 = -_JT_1_2 * _s178 - _JT_1_3 * _s148 - _s171 * _s142
    _s180 = -_JT_1_2 - _s170
    _s181 = _JT_1_0*_JT_1_2
    _s183 = _JT_1_0*_JT_3_2
    _s185 = _JT_1_0*_tmp41
    _s187 = _JT_0_2*_JT_1_0
    _s197 = _JT_1_0 * _JT_2_2
    _s211 = _JT_1_0*_tmp32
    _s219 = _JT_0_1*_JT_1_0
    _s245 = _JT_2_2 + _JT_3_4
    _s246 = -_s245
    _s251 = _JT_2_2 + _tmp336
    _s252 = -_s251
    _s260 = _JT_2_2 + _JT_4_3
    _s261 = -_s260
    _s262 = _JT_2_3*_tmp41
    _s272 = _JT_2_2 + _JT_3_3
    _s273 = -_s272
    _det = _tmp8 * _s90 + _JT_0_1 * _s37
    _inv = 1.0/_det
    _a_0_0 = _inv * (_Vr_0_0 * _s90 + _Vr_1_0 * (_JT_0_1 * _s35) + _Vr_2_0 * (-_JT_0_1 * _s159 - _JT_0_2 * (_JT_1_2 * _s127 + _JT_1_3 * _s154) - _JT_0_3 * (_JT_3_2 * _s127 + _JT_3_3 * _s154 + _JT_3_4 * _s135) - _s158 * _s138 + _s160 * (-_JT_0_2 * _s127 - _JT_0_3 * _s154)) + _Vr_3_0 * (_JT_0_1 * _s151 + _JT_0_2 * (_JT_1_2 * _s127 + _JT_1_3 * _s131) + _JT_0_3 * (_JT_2_2 * _s127 + _JT_2_3 * _s131) + _s147 * _s138 - _s152 * (-_JT_0_2 * _s127 - _JT_0_3 * _s131)) + _Vr_4_0 * (-_JT_0_1 * _s179 - _JT_0_2 * (_JT_1_2 * _s127 + _JT_1_3 * _s131) - _JT_0_3 * (_JT_2_2 * _s127 + _JT_2_3 * _s131) - _s175 * _s138 + _s180 * (-_JT_0_2 * _s127 - _JT_0_3 * _s131)))
    _a_1_0 = _inv * (_Vr_0_0 * _s37 + _Vr_1_0 * (-_tmp8 * _s35) + _Vr_2_0 * (_tmp8 * _s159 + _JT_0_2 * (_JT_1_2 * _s181 + _JT_1_3 * _s183) + _JT_0_3 * (_JT_3_2 * _s181 + _JT_3_3 * _s183 + _JT_3_4 * _s185) + _s158 * _s187 - _s160 * (-_JT_0_2 * _s181 - _JT_0_3 * _s183)) + _Vr_3_0 * (-_tmp8 * _s151 - _JT_0_2 * (_JT_1_2 * _s181 + _JT_1_3 * _s197) - _JT_0_3 * (_JT_2_2 * _s181 + _JT_2_3 * _s197) - _s147 * _s187 + _s152 * (-_JT_0_2 * _s181 - _JT_0_3 * _s197)) + _Vr_4_0 * (_tmp8 * _s179 + _JT_0_2 * (_JT_1_2 * _s181 + _JT_1_3 * _s197) + _JT_0_3 * (_JT_2_2 * _s181 + _JT_2_3 * _s197) + _s175 * _s187 - _s180 * (-_JT_0_2 * _s181 - _JT_0_3 * _s197)))
    _a_2_0 = _inv * (_Vr_2_0 * (-_tmp8 * (-_tmp32 * _s34) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s21) * (-_JT_0_1 * _s211) + -_s219 * (-_tmp32 * _s22 - _s27)) + _Vr_3_0 * (_tmp8 * (-_tmp32 * _s150) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s140) * (-_JT_0_1 * _s211) - -_s219 * (-_tmp32 * _s141 - _s146)) + _Vr_4_0 * (-_tmp8 * (-_tmp32 * _s178) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s170) * (-_JT_0_1 * _s211) + -_s219 * (-_tmp32 * _s171 - _s174)))
    _a_3_0 = _inv * (_Vr_2_0 * (_tmp8 * (-_tmp32 * _s68) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s55) * (-_JT_0_1 * _s211) - -_s219 * (-_tmp32 * _s56 - _s60)) + _Vr_3_0 * (-_tmp8 * (-_tmp32 * (_JT_2_2 * _tmp336)) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s251) * (-_JT_0_1 * _s211) + -_s219 * (_JT_2_2 * _tmp336 - _tmp32 * _s252)) + _Vr_4_0 * (_tmp8 * (-_tmp32 * (_JT_2_2 * _JT_3_4)) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s245) * (-_JT_0_1 * _s211) - -_s219 * (_JT_2_2 * _JT_3_4 - _tmp32 * _s246)))
    _a_4_0 = _inv * (_Vr_2_0 * (-_tmp8 * (-_tmp32 * _s121) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s111) * (-_JT_0_1 * _s211) + -_s219 * (-_tmp32 * _s112 - _s116)) + _Vr_3_0 * (_tmp8 * (-_tmp32 * (_s149 - _s262)) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s260) * (-_JT_0_1 * _s211) - -_s219 * (_JT_2_2 * _JT_4_3 - _tmp32 * _s261 - _s262)) + _Vr_4_0 * (-_tmp8 * (-_tmp32 * (_s177 - _s23)) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s272) * (-_JT_0_1 * _s211) + -_s219 * (_JT_2_2 * _JT_3_3 - _tmp32 * _s273 - _s23)))
    _b_0_0 = _Mbar_0_0*_tmp237 + _Mbar_0_1*_tmp238 + _Mbar_0_2*_Jdv_2_0 + _Mbar_0_3*_Jdv_3_0 + _Mbar_0_4*_Jdv_4_0
    _b_1_0 = _Mbar_1_0*_tmp237 + _Mbar_1_1*_tmp238 + _Mbar_1_2*_Jdv_2_0 + _Mbar_1_3*_Jdv_3_0 + _Mbar_1_4*_Jdv_4_0
    _b_2_0 = _Mbar_2_0*_tmp237 + _Mbar_2_1*_tmp238 + _Mbar_2_2*_Jdv_2_0 + _Mbar_2_3*_Jdv_3_0 + _Mbar_2_4*_Jdv_4_0
    _b_3_0 = _Mbar_3_0*_tmp237 + _Mbar_3_1*_tmp238 + _Mbar_3_2*_Jdv_2_0 + _Mbar_3_3*_Jdv_3_0 + _Mbar_3_4*_Jdv_4_0
    _b_4_0 = _Mbar_4_0*_tmp237 + _Mbar_4_1*_tmp238 + _Mbar_4_2*_Jdv_2_0 + _Mbar_4_3*_Jdv_3_0 + _Mbar_4_4*_Jdv_4_0
    _out_0_0 = _a_0_0 - _b_0_0
    _out_1_0 = _a_1_0 - _b_1_0
    _out_2_0 = _a_2_0 - _b_2_0
    _out_3_0 = _a_3_0 - _b_3_0
    _out_4_0 = _a_4_0 - _b_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _task_operational_bias_rows(_q, _eta, _p):
    """task_operational_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp247 = 2*_tmp4
    _tmp248 = _tmp247*l
    _tmp249 = _tmp248*_tmp3
    _tmp250 = (1/2)*r
    _tmp8 = _tmp250*(_tmp0 + _tmp249)
    _tmp11 = th1 + th2
    _tmp12 = _tmp11 + phi
    _tmp13 = np.sin(_tmp12)
    _tmp16 = th1 - th2
    _tmp17 = _tmp16 + phi
    _tmp18 = np.sin(_tmp17)
    _tmp19 = th2 + th3
    _tmp20 = _tmp19 + th1
    _tmp21 = _tmp20 + phi
    _tmp22 = np.sin(_tmp21)
    _tmp24 = _tmp17 - th3
    _tmp25 = np.sin(_tmp24)
    _tmp251 = l1*(_tmp13 + _tmp18)
    _tmp252 = l2*(_tmp22 + _tmp25)
    _tmp253 = _tmp250*_tmp4
    _tmp26 = _tmp253*(_tmp251 + _tmp252)
    _tmp27 = np.cos(_tmp12)
    _tmp28 = np.cos(_tmp17)
    _tmp29 = np.cos(_tmp21)
    _tmp30 = np.cos(_tmp24)
    _tmp254 = l1*(_tmp27 + _tmp28)
    _tmp255 = l2*(_tmp29 + _tmp30)
    _tmp31 = _tmp253*(_tmp254 + _tmp255)
    _tmp256 = _tmp0*_tmp248
    _tmp32 = _tmp250*(_tmp256 + _tmp3)
    _tmp257 = (1/2)*l2
    _tmp41 = _tmp257 * (_tmp25 - _tmp22)
    _tmp42 = _tmp257 * (_tmp30 - _tmp29)
    _tmp43 = np.cos(th2)
    _tmp45 = np.cos(_tmp19)
    _tmp47 = np.sin(th1)
    _tmp258 = l1*m2
    _tmp49 = _tmp258 + lc1*m1
    _tmp52 = r**2
    _tmp59 = 1/b**2
    _tmp259 = lc1**2*m1
    _tmp260 = m1 + m2 + mt
    _tmp261 = 2*_tmp260
    _tmp262 = l1**2
    _tmp263 = lc2**2
    _tmp264 = m2*(_tmp262 + _tmp263)
    _tmp265 = (1/2)*_tmp59
    _tmp71 = _tmp265*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + _tmp259 + _tmp261*l**2 + _tmp264)
    _tmp266 = _tmp263*m2
    _tmp72 = I2_zz - I2_xx + _tmp266
    _tmp267 = 2*th2
    _tmp74 = _tmp267 + 2*th3
    _tmp75 = np.cos(_tmp74)
    _tmp78 = _tmp259 + _tmp262*m2
    _tmp79 = I1_zz - I1_xx + _tmp78
    _tmp80 = np.cos(_tmp267)
    _tmp82 = np.sin(_tmp267)
    _tmp84 = np.sin(_tmp74)
    _tmp86 = np.cos(th1)
    _tmp268 = _tmp49*l
    _tmp269 = _tmp268*_tmp86
    _tmp270 = _tmp258*lc2
    _tmp271 = _tmp270*_tmp45
    _tmp272 = 2*_tmp43
    _tmp273 = lc2*m2
    _tmp274 = _tmp273*_tmp45
    _tmp275 = _tmp274*_tmp86
    _tmp276 = _tmp275*l
    _tmp277 = I1_xz*_tmp82 + I2_xz*_tmp84
    _tmp278 = _tmp52*_tmp59
    _tmp92 = _tmp278*(_tmp272*(_tmp269 + _tmp271) + 2*_tmp276 + _tmp277)
    _tmp279 = 4*_tmp71
    _tmp280 = _tmp72*_tmp75
    _tmp281 = _tmp79*_tmp80
    _tmp282 = _tmp280 + _tmp281
    _tmp283 = 2 * _tmp59 * _tmp282
    _tmp284 = _tmp260 + m0
    _tmp285 = (1/4)*_tmp52
    _tmp356 = _tmp279 + _tmp283
    _tmp93 = _tmp285*(_tmp284 + _tmp356) + _tmp92
    _tmp96 = _tmp285*(_tmp284 - _tmp356) - _tmp92
    _tmp99 = (1/2)*I1_xx + (1/2)*I1_zz + (1/2)*I2_xx + (1/2)*I2_zz + It_zz + (1/2)*_tmp259 + (1/2)*_tmp264
    _tmp286 = _tmp277 + _tmp99
    _tmp287 = _tmp4*r
    _tmp100 = _tmp287*(_tmp276 + _tmp286 + _tmp43*(_tmp269 + 2*_tmp271))
    _tmp288 = _tmp282*_tmp4
    _tmp289 = _tmp43*_tmp49
    _tmp290 = _tmp274 + _tmp289
    _tmp291 = _tmp290*_tmp47
    _tmp101 = -_tmp100 - _tmp250*(_tmp288 + _tmp291)
    _tmp102 = np.sin(th2)
    _tmp106 = np.sin(_tmp19)
    _tmp292 = I2_yz*_tmp45
    _tmp293 = _tmp273*_tmp47
    _tmp294 = I2_xy + _tmp293*l
    _tmp112 = _tmp287*(_tmp106*_tmp294 + _tmp292)
    _tmp295 = _tmp250*_tmp86
    _tmp296 = _tmp106*_tmp273*_tmp295
    _tmp113 = _tmp112 - _tmp296
    _tmp297 = I1_yz*_tmp43
    _tmp117 = _tmp287*(_tmp102*(I1_xy + _tmp268*_tmp47) + _tmp297)
    _tmp298 = _tmp102*_tmp49
    _tmp299 = _tmp295*_tmp298
    _tmp118 = _tmp113 + _tmp117 - _tmp299
    _tmp119 = _tmp100 + _tmp250*(_tmp288 - _tmp291)
    _tmp120 = _tmp112 + _tmp296
    _tmp121 = -_tmp117 - _tmp120 - _tmp299
    _tmp125 = _tmp267 + th3
    _tmp126 = I2_xy*_tmp106 + _tmp292
    _tmp127 = -I1_xy*_tmp102 - _tmp126 - _tmp297
    _tmp129 = I2_yy + _tmp266
    _tmp300 = np.cos(th3)
    _tmp301 = _tmp270*_tmp300
    _tmp130 = _tmp129 + _tmp301
    _tmp302 = I2_yz*_tmp106
    _tmp135 = _tmp247*(_tmp294*_tmp45 - _tmp302)
    _tmp136 = _tmp135 - _tmp275
    _tmp138 = th3_dot**2
    _tmp141 = _tmp290*_tmp86
    _tmp142 = _tmp141 - _tmp248*_tmp291
    _tmp144 = th1_dot**2
    _tmp149 = _tmp19 - th1
    _tmp303 = _tmp49*np.cos(_tmp16)
    _tmp304 = _tmp273*np.cos(_tmp149)
    _tmp151 = _tmp303 + _tmp304
    _tmp305 = _tmp49*np.cos(_tmp11)
    _tmp306 = _tmp273*np.cos(_tmp20)
    _tmp154 = _tmp305 + _tmp306
    _tmp155 = _tmp151 + _tmp154 + _tmp261*l
    _tmp160 = theta_r_dot**2
    _tmp307 = _tmp106*_tmp293
    _tmp308 = _tmp273*l
    _tmp309 = _tmp72*_tmp84
    _tmp310 = 2*I2_xz*_tmp75
    _tmp358 = _tmp309 - _tmp310
    _tmp312 = 2 * _tmp308 * _tmp106 * _tmp86 + _tmp358
    _tmp359 = _tmp312*_tmp4
    _tmp171 = _tmp307 + _tmp359
    _tmp313 = I1_xy*_tmp43 - I1_yz*_tmp102
    _tmp174 = _tmp247*_tmp313
    _tmp175 = th2_dot**2
    _tmp178 = np.sin(_tmp20)
    _tmp180 = np.sin(_tmp149)
    _tmp314 = _tmp308*(_tmp178 + _tmp180)
    _tmp181 = _tmp247*(_tmp314 + _tmp358)
    _tmp182 = _tmp181 - _tmp306
    _tmp315 = np.sin(_tmp125)
    _tmp316 = np.sin(th3)
    _tmp317 = _tmp270*(_tmp315 + _tmp316)
    _tmp186 = _tmp247*_tmp317
    _tmp187 = _tmp182 + _tmp186 + _tmp304
    _tmp198 = np.sin(_tmp16)
    _tmp200 = np.sin(_tmp11)
    _tmp318 = _tmp268 * (_tmp200 - _tmp198)
    _tmp319 = 2 * _tmp270 * _tmp315 - 2 * I1_xz * _tmp80 + _tmp79 * _tmp82
    _tmp201 = _tmp247*(_tmp318 + _tmp319)
    _tmp202 = _tmp151 + _tmp182 + _tmp201 - _tmp305
    _tmp204 = -_tmp135 - _tmp275
    _tmp320 = _tmp248*_tmp47
    _tmp205 = _tmp141 + _tmp289*_tmp320
    _tmp206 = _tmp205 + _tmp274*_tmp320
    _tmp207 = theta_l_dot**2
    _tmp210 = _tmp307 - _tmp359
    _tmp211 = _tmp181 - _tmp304
    _tmp212 = _tmp186 + _tmp211 + _tmp306
    _tmp214 = _tmp154 + _tmp201 + _tmp211 - _tmp303
    _tmp216 = I2_xy*_tmp45 - _tmp302
    _tmp222 = _tmp317 + _tmp358
    _tmp227 = _tmp319 + _tmp358
    _tmp235 = _tmp207 - _tmp160
    _tmp360 = theta_l_dot*theta_r_dot
    _tmp369 = 2*_tmp360
    _tmp321 = _tmp160 + _tmp207 - _tmp369
    _tmp322 = _tmp278*l
    _tmp236 = -_tmp321*_tmp322
    _tmp323 = (1/2)*_tmp4
    _tmp324 = _tmp323 * _tmp52 * _tmp235
    _tmp237 = _tmp0*_tmp236 + _tmp3*_tmp324
    _tmp238 = _tmp236 * _tmp3 - _tmp0 * _tmp324
    _tmp325 = (1/2)*_tmp144
    _tmp326 = (1/2)*_tmp175
    _tmp361 = theta_l_dot - theta_r_dot
    _tmp362 = _tmp287*_tmp361
    _tmp330 = _tmp265*_tmp52
    _tmp239 = _tmp321*_tmp330 + _tmp325 + _tmp326 - _tmp362*th1_dot
    _tmp370 = _tmp362 - th1_dot
    _tmp377 = _tmp370*th2_dot
    _tmp240 = _tmp239 + _tmp377
    _tmp242 = _tmp239 - _tmp377
    _tmp333 = th2_dot*th3_dot
    _tmp244 = (1/2)*_tmp138 + _tmp333
    _tmp378 = _tmp370*th3_dot
    _tmp245 = l2*(-_tmp240 - _tmp244 - _tmp378)
    _tmp246 = l2*(-_tmp242 - _tmp244 + _tmp378)
    _tmp334 = _tmp3 - _tmp256
    _tmp335 = _tmp0 - _tmp249
    _tmp336 = _tmp45*l2
    _tmp337 = _tmp4 * _tmp52 * _tmp291
    _tmp340 = _tmp138 + 2*_tmp333
    _tmp341 = (1/2)*_tmp340
    _tmp343 = _tmp155*_tmp330
    _tmp363 = 2*th1_dot
    _tmp344 = _tmp187 * th3_dot - _tmp142 * _tmp363 + _tmp202 * th2_dot
    _tmp345 = _tmp106*_tmp270*_tmp272
    _tmp346 = _tmp345*_tmp4
    _tmp347 = _tmp298*_tmp47
    _tmp348 = 2*_tmp102*_tmp269 + _tmp319
    _tmp349 = _tmp206*_tmp363 + _tmp212*th3_dot + _tmp214*th2_dot
    _tmp351 = _tmp227*th2_dot
    _tmp352 = _tmp270*_tmp316
    _tmp353 = _tmp278*_tmp360
    _tmp364 = _tmp361*r
    _tmp354 = -4*_tmp364*th1_dot
    _tmp355 = (1/4)*_tmp4
    _tmp367 = _tmp348*_tmp4
    _tmp373 = _tmp253*_tmp361
    _tmp375 = _tmp345 + _tmp358
    _JT_0_1 = _tmp250*_tmp334
    _JT_0_2 = _tmp26 + _tmp8
    _JT_0_3 = 1 / 2 * r * _tmp334 - _tmp31
    _JT_1_0 = _tmp250*_tmp335
    _JT_1_2 = 1 / 2 * r * _tmp335 - _tmp26
    _JT_1_3 = _tmp31 + _tmp32
    _JT_2_2 = -1/2*_tmp251 - 1/2*_tmp252
    _JT_2_3 = (1/2)*_tmp254 + (1/2)*_tmp255
    _JT_3_2 = _tmp41 + 1 / 2 * l1 * (_tmp18 - _tmp13)
    _JT_3_3 = 1 / 2 * l1 * (_tmp27 - _tmp28) - _tmp42
    _JT_3_4 = _tmp336 + _tmp43*l1
    _JT_4_3 = -_tmp42
    _Mr_0_0 = _tmp337 + _tmp93
    _Mr_1_1 = _tmp93 - _tmp337
    _Mr_1_4 = -_tmp120
    _Mr_2_2 = _tmp270*(_tmp300 + np.cos(_tmp125)) + (1/2)*_tmp280 + (1/2)*_tmp281 + _tmp286
    _Mr_2_4 = -_tmp126
    _Mr_3_3 = I1_yy + _tmp129 + _tmp78 + 2 * _tmp301
    _Mr_4_1 = -_tmp120
    _Mr_4_2 = -_tmp126
    _Vr_0_0 = r * (_tmp136 * _tmp341 - _tmp142 * _tmp325 + _tmp326 * (_tmp136 + _tmp174 + _tmp289 * (_tmp320 - _tmp86)) + _tmp343 * (_tmp360 - _tmp160) - _tmp344 * _tmp373 + th1_dot * (th2_dot * (_tmp171 + _tmp347 + _tmp367) + th3_dot * (_tmp171 + _tmp346)))
    _Vr_1_0 = r * (_tmp204 * _tmp341 - _tmp206 * _tmp325 + _tmp326 * (-_tmp135 - _tmp174 - _tmp205) + _tmp343 * (_tmp360 - _tmp207) + _tmp349 * _tmp373 + th1_dot * (th2_dot * (_tmp210 + _tmp347 - _tmp367) + th3_dot * (_tmp210 - _tmp346)))
    _Vr_2_0 = _tmp175 * (-_tmp216 - _tmp313) - _tmp216 * _tmp340 - _tmp291 * _tmp322 * _tmp369 + _tmp323 * (2 * _tmp364 * (_tmp222 * th3_dot + _tmp351) + _tmp52 * (_tmp160 * _tmp206 - _tmp142 * _tmp207)) + th1_dot * (-_tmp351 - _tmp375 * th3_dot)
    _Vr_3_0 = _tmp227*_tmp325 - _tmp340*_tmp352 - _tmp353*(_tmp227 + _tmp314 + _tmp318) + _tmp355*(_tmp227*_tmp354 + _tmp52*(_tmp160*_tmp214 + _tmp202*_tmp207))
    _Vr_4_0 = _tmp175*_tmp352 + _tmp325*_tmp375 - _tmp353*(_tmp222 + _tmp314) + _tmp355*(_tmp222*_tmp354 + _tmp52*(_tmp160*_tmp212 + _tmp187*_tmp207))
    _Jdv_2_0 = _tmp237 + _tmp245*_tmp30 + _tmp246*_tmp29 - l1*(_tmp240*_tmp28 + _tmp242*_tmp27)
    _Jdv_3_0 = _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25 - l1*(_tmp13*_tmp242 + _tmp18*_tmp240)
    _Jdv_4_0 = -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp175 + _tmp340)
    _s21 = _JT_3_3 + _tmp336
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp336
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp336 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _JT_1_0 * _s35
    _s55 = _JT_3_2 + _tmp336
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp336
    _s68 = _JT_3_2*_tmp336 - _s29
    _s90 = -_tmp32 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp41
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _JT_0_1 * _s35
    _s128 = _tmp32*_JT_1_2
    _s132 = _tmp32*_JT_2_2
    _s136 = _tmp32*_tmp41
    _s139 = _JT_0_2*_tmp32
    _s141 = _JT_2_3 + _tmp336
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp336
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp336
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp32*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _JT_1_0*_JT_1_2
    _s187 = _JT_1_0*_JT_3_2
    _s189 = _JT_1_0*_tmp41
    _s191 = _JT_0_2*_JT_1_0
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _JT_1_0 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _JT_1_0*_tmp32
    _s228 = _JT_0_1*_JT_1_0
    _s230 = _tmp8 * (-_tmp32 * _s151) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s141) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp32 * _s34) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s21) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp32 * _s181) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s173) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp32 * _s68) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s55) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp32 * (_JT_2_2 * _JT_3_4)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s258) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp32 * _s259)
    _s266 = _JT_2_2 + _tmp336
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp32 * (_JT_2_2 * _tmp336)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s266) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _tmp336 - _tmp32 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s282 = _tmp8 * (-_tmp32 * (_s150 - _s279)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s277) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp32 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp32 * _s121) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s111) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp32 * (_s180 - _s23)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s291) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp32 * _s292 - _s23)
    _det = _tmp8 * _s90 + _JT_0_1 * _s37
    _inv = 1.0/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp96*_s127 + _tmp101*_s163 + _tmp118*_s154 + _tmp113*_s184)
    _Z_0_1 = _inv*(_tmp96*_s90 + _Mr_1_1*_s127 + _tmp119*_s163 + _tmp121*_s154 + _Mr_4_1*_s184)
    _Z_0_2 = _inv*(_tmp101*_s90 + _tmp119*_s127 + _Mr_2_2*_s163 + _tmp127*_s154 + _Mr_4_2*_s184)
    _Z_0_3 = _inv*(_tmp118*_s90 + _tmp121*_s127 + _tmp127*_s163 + _Mr_3_3*_s154 + _tmp130*_s184)
    _Z_0_4 = _inv*(_tmp113*_s90 + _Mr_1_4*_s127 + _Mr_2_4*_s163 + _tmp130*_s154 + _tmp129*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp96*_s212 + _tmp101*_s195 + _tmp118*_s217 + _tmp113*_s210)
    _Z_1_1 = _inv*(_tmp96*_s37 + _Mr_1_1*_s212 + _tmp119*_s195 + _tmp121*_s217 + _Mr_4_1*_s210)
    _Z_1_2 = _inv*(_tmp101*_s37 + _tmp119*_s212 + _Mr_2_2*_s195 + _tmp127*_s217 + _Mr_4_2*_s210)
    _Z_1_3 = _inv*(_tmp118*_s37 + _tmp121*_s212 + _tmp127*_s195 + _Mr_3_3*_s217 + _tmp130*_s210)
    _Z_1_4 = _inv*(_tmp113*_s37 + _Mr_1_4*_s212 + _Mr_2_4*_s195 + _tmp130*_s217 + _tmp129*_s210)
    _Z_2_0 = _inv * (_tmp101 * _s235 + _tmp118 * _s230 + _tmp113 * _s239)
    _Z_2_1 = _inv * (_tmp119 * _s235 + _tmp121 * _s230 + _Mr_4_1 * _s239)
    _Z_2_2 = _inv * (_Mr_2_2 * _s235 + _tmp127 * _s230 + _Mr_4_2 * _s239)
    _Z_2_3 = _inv * (_tmp127 * _s235 + _Mr_3_3 * _s230 + _tmp130 * _s239)
    _Z_2_4 = _inv * (_Mr_2_4 * _s235 + _tmp130 * _s230 + _tmp129 * _s239)
    _Z_3_0 = _inv * (_tmp101 * _s250 + _tmp118 * _s269 + _tmp113 * _s261)
    _Z_3_1 = _inv * (_tmp119 * _s250 + _tmp121 * _s269 + _Mr_4_1 * _s261)
    _Z_3_2 = _inv * (_Mr_2_2 * _s250 + _tmp127 * _s269 + _Mr_4_2 * _s261)
    _Z_3_3 = _inv * (_tmp127 * _s250 + _Mr_3_3 * _s269 + _tmp130 * _s261)
    _Z_3_4 = _inv * (_Mr_2_4 * _s250 + _tmp130 * _s269 + _tmp129 * _s261)
    _Z_4_0 = _inv * (_tmp101 * _s287 + _tmp118 * _s282 + _tmp113 * _s294)
    _Z_4_1 = _inv * (_tmp119 * _s287 + _tmp121 * _s282 + _Mr_4_1 * _s294)
    _Z_4_2 = _inv * (_Mr_2_2 * _s287 + _tmp127 * _s282 + _Mr_4_2 * _s294)
    _Z_4_3 = _inv * (_tmp127 * _s287 + _Mr_3_3 * _s282 + _tmp130 * _s294)
    _Z_4_4 = _inv * (_Mr_2_4 * _s287 + _tmp130 * _s282 + _tmp129 * _s294)
    _s21 = _JT_3_3 + _tmp336
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp336
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp336 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _JT_1_0 * _s35
    _s55 = _JT_3_2 + _tmp336
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp336
    _s68 = _JT_3_2*_tmp336 - _s29
    _s90 = -_tmp32 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp41
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _JT_0_1 * _s35
    _s128 = _tmp32*_JT_1_2
    _s132 = _tmp32*_JT_2_2
    _s136 = _tmp32*_tmp41
    _s139 = _JT_0_2*_tmp32
    _s141 = _JT_2_3 + _tmp336
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s147 = -_JT_2_3 * _tmp336
    _s148 = -_JT_1_2*_s142 - _s143 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3 * _tmp336
    _s152 = -_JT_1_2 * _s151 - _JT_1_3 * _s149 - _s142 * _s143
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1 * _s152 + _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) + _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) + _s148 * _s139 - _s153 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s156 = _tmp32*_JT_3_2
    _s159 = _JT_1_3 * _JT_3_2
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s159 * _s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1 * _s161 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s156) - _JT_0_3 * (_JT_3_2 * _s128 + _JT_3_3 * _s156 + _JT_3_4 * _s136) - _s160 * _s139 + _s162 * (-_JT_0_2 * _s128 - _JT_0_3 * _s156)
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s177 = -_JT_2_3 * _JT_3_4
    _s178 = -_JT_1_2*_s174 - _s143 - _s177
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3 * _JT_3_4
    _s182 = -_JT_1_2 * _s181 - _JT_1_3 * _s149 - _s174 * _s143
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1 * _s182 - _JT_0_2 * (_JT_1_2 * _s128 + _JT_1_3 * _s132) - _JT_0_3 * (_JT_2_2 * _s128 + _JT_2_3 * _s132) - _s178 * _s139 + _s183 * (-_JT_0_2 * _s128 - _JT_0_3 * _s132)
    _s185 = _JT_1_0*_JT_1_2
    _s187 = _JT_1_0*_JT_3_2
    _s189 = _JT_1_0*_tmp41
    _s191 = _JT_0_2*_JT_1_0
    _s195 = _tmp8 * _s161 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s187) + _JT_0_3 * (_JT_3_2 * _s185 + _JT_3_3 * _s187 + _JT_3_4 * _s189) + _s160 * _s191 - _s162 * (-_JT_0_2 * _s185 - _JT_0_3 * _s187)
    _s202 = _JT_1_0 * _JT_2_2
    _s210 = _tmp8 * _s182 + _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) + _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) + _s178 * _s191 - _s183 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s212 = -_tmp8 * _s35
    _s217 = -_tmp8 * _s152 - _JT_0_2 * (_JT_1_2 * _s185 + _JT_1_3 * _s202) - _JT_0_3 * (_JT_2_2 * _s185 + _JT_2_3 * _s202) - _s148 * _s191 + _s153 * (-_JT_0_2 * _s185 - _JT_0_3 * _s202)
    _s220 = _JT_1_0*_tmp32
    _s228 = _JT_0_1*_JT_1_0
    _s230 = _tmp8 * (-_tmp32 * _s151) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s141) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s142 - _s147)
    _s235 = -_tmp8 * (-_tmp32 * _s34) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s21) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s22 - _s27)
    _s239 = -_tmp8 * (-_tmp32 * _s181) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s173) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s174 - _s177)
    _s250 = _tmp8 * (-_tmp32 * _s68) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s55) * (-_JT_0_1 * _s220) - -_s228 * (-_tmp32 * _s56 - _s60)
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s261 = _tmp8 * (-_tmp32 * (_JT_2_2 * _JT_3_4)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s258) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_3_4 - _tmp32 * _s259)
    _s266 = _JT_2_2 + _tmp336
    _s267 = -_s266
    _s269 = -_tmp8 * (-_tmp32 * (_JT_2_2 * _tmp336)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s266) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _tmp336 - _tmp32 * _s267)
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s282 = _tmp8 * (-_tmp32 * (_s150 - _s279)) + _JT_0_1 * (_tmp32 * _s220) - (-_tmp32 - _s277) * (-_JT_0_1 * _s220) - -_s228 * (_JT_2_2 * _JT_4_3 - _tmp32 * _s278 - _s279)
    _s287 = -_tmp8 * (-_tmp32 * _s121) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s111) * (-_JT_0_1 * _s220) + -_s228 * (-_tmp32 * _s112 - _s116)
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s294 = -_tmp8 * (-_tmp32 * (_s180 - _s23)) - _JT_0_1 * (_tmp32 * _s220) + (-_tmp32 - _s291) * (-_JT_0_1 * _s220) + -_s228 * (_JT_2_2 * _JT_3_3 - _tmp32 * _s292 - _s23)
    _det = _tmp8 * _s90 + _JT_0_1 * _s37
    _inv = 1.0/_det
    _Mbar_0_0 = _inv*(_Z_0_0*_s90 + _Z_0_1*_s127 + _Z_0_2*_s163 + _Z_0_3*_s154 + _Z_0_4*_s184)
    _Mbar_0_1 = _inv*(_Z_1_0*_s90 + _Z_1_1*_s127 + _Z_1_2*_s163 + _Z_1_3*_s154 + _Z_1_4*_s184)
    _Mbar_0_2 = _inv*(_Z_2_0*_s90 + _Z_2_1*_s127 + _Z_2_2*_s163 + _Z_2_3*_s154 + _Z_2_4*_s184)
    _Mbar_0_3 = _inv*(_Z_3_0*_s90 + _Z_3_1*_s127 + _Z_3_2*_s163 + _Z_3_3*_s154 + _Z_3_4*_s184)
    _Mbar_0_4 = _inv*(_Z_4_0*_s90 + _Z_4_1*_s127 + _Z_4_2*_s163 + _Z_4_3*_s154 + _Z_4_4*_s184)
    _Mbar_1_0 = _inv*(_Z_0_0*_s37 + _Z_0_1*_s212 + _Z_0_2*_s195 + _Z_0_3*_s217 + _Z_0_4*_s210)
    _Mbar_1_1 = _inv*(_Z_1_0*_s37 + _Z_1_1*_s212 + _Z_1_2*_s195 + _Z_1_3*_s217 + _Z_1_4*_s210)
    _Mbar_1_2 = _inv*(_Z_2_0*_s37 + _Z_2_1*_s212 + _Z_2_2*_s195 + _Z_2_3*_s217 + _Z_2_4*_s210)
    _Mbar_1_3 = _inv*(_Z_3_0*_s37 + _Z_3_1*_s212 + _Z_3_2*_s195 + _Z_3_3*_s217 + _Z_3_4*_s210)
    _Mbar_1_4 = _inv*(_Z_4_0*_s37 + _Z_4_1*_s212 + _Z_4_2*_s195 + _Z_4_3*_s217 + _Z_4_4*_s210)
    _Mbar_2_0 = _inv * (_Z_0_2 * _s235 + _Z_0_3 * _s230 + _Z_0_4 * _s239)
    _Mbar_2_1 = _inv * (_Z_1_2 * _s235 + _Z_1_3 * _s230 + _Z_1_4 * _s239)
    _Mbar_2_2 = _inv * (_Z_2_2 * _s235 + _Z_2_3 * _s230 + _Z_2_4 * _s239)
    _Mbar_2_3 = _inv * (_Z_3_2 * _s235 + _Z_3_3 * _s230 + _Z_3_4 * _s239)
    _Mbar_2_4 = _inv * (_Z_4_2 * _s235 + _Z_4_3 * _s230 + _Z_4_4 * _s239)
    _Mbar_3_0 = _inv * (_Z_0_2 * _s250 + _Z_0_3 * _s269 + _Z_0_4 * _s261)
    _Mbar_3_1 = _inv * (_Z_1_2 * _s250 + _Z_1_3 * _s269 + _Z_1_4 * _s261)
    _Mbar_3_2 = _inv * (_Z_2_2 * _s250 + _Z_2_3 * _s269 + _Z_2_4 * _s261)
    _Mbar_3_3 = _inv * (_Z_3_2 * _s250 + _Z_3_3 * _s269 + _Z_3_4 * _s261)
    _Mbar_3_4 = _inv * (_Z_4_2 * _s250 + _Z_4_3 * _s269 + _Z_4_4 * _s261)
    _Mbar_4_0 = _inv * (_Z_0_2 * _s287 + _Z_0_3 * _s282 + _Z_0_4 * _s294)
    _Mbar_4_1 = _inv * (_Z_1_2 * _s287 + _Z_1_3 * _s282 + _Z_1_4 * _s294)
    _Mbar_4_2 = _inv * (_Z_2_2 * _s287 + _Z_2_3 * _s282 + _Z_2_4 * _s294)
    _Mbar_4_3 = _inv * (_Z_3_2 * _s287 + _Z_3_3 * _s282 + _Z_3_4 * _s294)
    _Mbar_4_4 = _inv * (_Z_4_2 * _s287 + _Z_4_3 * _s282 + _Z_4_4 * _s294)
    _s21 = _JT_3_3 + _tmp336
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s26 = _JT_3_4*_JT_4_3
    _s27 = _s26 - _JT_3_3 * _tmp336
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s34 = _JT_3_3*_tmp336 - _s26
    _s35 = -_JT_2_2 * _s34 - _JT_2_3 * _s30 - _s22 * _s23
    _s37 = _JT_1_0 * _s35
    _s55 = _JT_3_2 + _tmp336
    _s56 = -_s55
    _s60 = _s29 - _JT_3_2 * _tmp336
    _s68 = _JT_3_2*_tmp336 - _s29
    _s90 = -_tmp32 * _s35
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s115 = _JT_3_3*_tmp41
    _s116 = _s115 - _JT_3_2 * _JT_4_3
    _s121 = _s31 - _s115
    _s127 = _tmp32*_JT_1_2
    _s131 = _tmp32*_JT_2_2
    _s135 = _tmp32*_tmp41
    _s138 = _JT_0_2*_tmp32
    _s140 = _JT_2_3 + _tmp336
    _s141 = -_s140
    _s142 = _JT_1_3*_JT_2_2
    _s146 = -_JT_2_3 * _tmp336
    _s147 = -_JT_1_2*_s141 - _s142 - _s146
    _s148 = _JT_2_2*_JT_2_3
    _s149 = _JT_2_2*_JT_4_3
    _s150 = _JT_2_3 * _tmp336
    _s151 = -_JT_1_2 * _s150 - _JT_1_3 * _s148 - _s141 * _s142
    _s152 = -_JT_1_2 - _s140
    _s154 = _tmp32*_JT_3_2
    _s157 = _JT_1_3 * _JT_3_2
    _s158 = -_JT_1_2*_s22 - _s157 - _s27
    _s159 = -_JT_1_2 * _s34 - _JT_1_3 * _s30 - _s157 * _s22
    _s160 = -_JT_1_2 - _s21
    _s170 = _JT_2_3 + _JT_3_4
    _s171 = -_s170
    _s174 = -_JT_2_3 * _JT_3_4
    _s175 = -_JT_1_2*_s171 - _s142 - _s174
    _s177 = _JT_2_2*_JT_3_3
    _s178 = _JT_2_3 * _JT_3_4
    _s179 = -_JT_1_2 * _s178 - _JT_1_3 * _s148 - _s171 * _s142
    _s180 = -_JT_1_2 - _s170
    _s181 = _JT_1_0*_JT_1_2
    _s183 = _JT_1_0*_JT_3_2
    _s185 = _JT_1_0*_tmp41
    _s187 = _JT_0_2*_JT_1_0
    _s197 = _JT_1_0 * _JT_2_2
    _s211 = _JT_1_0*_tmp32
    _s219 = _JT_0_1*_JT_1_0
    _s245 = _JT_2_2 + _JT_3_4
    _s246 = -_s245
    _s251 = _JT_2_2 + _tmp336
    _s252 = -_s251
    _s260 = _JT_2_2 + _JT_4_3
    _s261 = -_s260
    _s262 = _JT_2_3*_tmp41
    _s272 = _JT_2_2 + _JT_3_3
    _s273 = -_s272
    _det = _tmp8 * _s90 + _JT_0_1 * _s37
    _inv = 1.0/_det
    _a_0_0 = _inv * (_Vr_0_0 * _s90 + _Vr_1_0 * (_JT_0_1 * _s35) + _Vr_2_0 * (-_JT_0_1 * _s159 - _JT_0_2 * (_JT_1_2 * _s127 + _JT_1_3 * _s154) - _JT_0_3 * (_JT_3_2 * _s127 + _JT_3_3 * _s154 + _JT_3_4 * _s135) - _s158 * _s138 + _s160 * (-_JT_0_2 * _s127 - _JT_0_3 * _s154)) + _Vr_3_0 * (_JT_0_1 * _s151 + _JT_0_2 * (_JT_1_2 * _s127 + _JT_1_3 * _s131) + _JT_0_3 * (_JT_2_2 * _s127 + _JT_2_3 * _s131) + _s147 * _s138 - _s152 * (-_JT_0_2 * _s127 - _JT_0_3 * _s131)) + _Vr_4_0 * (-_JT_0_1 * _s179 - _JT_0_2 * (_JT_1_2 * _s127 + _JT_1_3 * _s131) - _JT_0_3 * (_JT_2_2 * _s127 + _JT_2_3 * _s131) - _s175 * _s138 + _s180 * (-_JT_0_2 * _s127 - _JT_0_3 * _s131)))
    _a_1_0 = _inv * (_Vr_0_0 * _s37 + _Vr_1_0 * (-_tmp8 * _s35) + _Vr_2_0 * (_tmp8 * _s159 + _JT_0_2 * (_JT_1_2 * _s181 + _JT_1_3 * _s183) + _JT_0_3 * (_JT_3_2 * _s181 + _JT_3_3 * _s183 + _JT_3_4 * _s185) + _s158 * _s187 - _s160 * (-_JT_0_2 * _s181 - _JT_0_3 * _s183)) + _Vr_3_0 * (-_tmp8 * _s151 - _JT_0_2 * (_JT_1_2 * _s181 + _JT_1_3 * _s197) - _JT_0_3 * (_JT_2_2 * _s181 + _JT_2_3 * _s197) - _s147 * _s187 + _s152 * (-_JT_0_2 * _s181 - _JT_0_3 * _s197)) + _Vr_4_0 * (_tmp8 * _s179 + _JT_0_2 * (_JT_1_2 * _s181 + _JT_1_3 * _s197) + _JT_0_3 * (_JT_2_2 * _s181 + _JT_2_3 * _s197) + _s175 * _s187 - _s180 * (-_JT_0_2 * _s181 - _JT_0_3 * _s197)))
    _a_2_0 = _inv * (_Vr_2_0 * (-_tmp8 * (-_tmp32 * _s34) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s21) * (-_JT_0_1 * _s211) + -_s219 * (-_tmp32 * _s22 - _s27)) + _Vr_3_0 * (_tmp8 * (-_tmp32 * _s150) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s140) * (-_JT_0_1 * _s211) - -_s219 * (-_tmp32 * _s141 - _s146)) + _Vr_4_0 * (-_tmp8 * (-_tmp32 * _s178) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s170) * (-_JT_0_1 * _s211) + -_s219 * (-_tmp32 * _s171 - _s174)))
    _a_3_0 = _inv * (_Vr_2_0 * (_tmp8 * (-_tmp32 * _s68) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s55) * (-_JT_0_1 * _s211) - -_s219 * (-_tmp32 * _s56 - _s60)) + _Vr_3_0 * (-_tmp8 * (-_tmp32 * (_JT_2_2 * _tmp336)) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s251) * (-_JT_0_1 * _s211) + -_s219 * (_JT_2_2 * _tmp336 - _tmp32 * _s252)) + _Vr_4_0 * (_tmp8 * (-_tmp32 * (_JT_2_2 * _JT_3_4)) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s245) * (-_JT_0_1 * _s211) - -_s219 * (_JT_2_2 * _JT_3_4 - _tmp32 * _s246)))
    _a_4_0 = _inv * (_Vr_2_0 * (-_tmp8 * (-_tmp32 * _s121) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s111) * (-_JT_0_1 * _s211) + -_s219 * (-_tmp32 * _s112 - _s116)) + _Vr_3_0 * (_tmp8 * (-_tmp32 * (_s149 - _s262)) + _JT_0_1 * (_tmp32 * _s211) - (-_tmp32 - _s260) * (-_JT_0_1 * _s211) - -_s219 * (_JT_2_2 * _JT_4_3 - _tmp32 * _s261 - _s262)) + _Vr_4_0 * (-_tmp8 * (-_tmp32 * (_s177 - _s23)) - _JT_0_1 * (_tmp32 * _s211) + (-_tmp32 - _s272) * (-_JT_0_1 * _s211) + -_s219 * (_JT_2_2 * _JT_3_3 - _tmp32 * _s273 - _s23)))
    _b_0_0 = _Mbar_0_0*_tmp237 + _Mbar_0_1*_tmp238 + _Mbar_0_2*_Jdv_2_0 + _Mbar_0_3*_Jdv_3_0 + _Mbar_0_4*_Jdv_4_0
    _b_1_0 = _Mbar_1_0*_tmp237 + _Mbar_1_1*_tmp238 + _Mbar_1_2*_Jdv_2_0 + _Mbar_1_3*_Jdv_3_0 + _Mbar_1_4*_Jdv_4_0
    _b_2_0 = _Mbar_2_0*_tmp237 + _Mbar_2_1*_tmp238 + _Mbar_2_2*_Jdv_2_0 + _Mbar_2_3*_Jdv_3_0 + _Mbar_2_4*_Jdv_4_0
    _b_3_0 = _Mbar_3_0*_tmp237 + _Mbar_3_1*_tmp238 + _Mbar_3_2*_Jdv_2_0 + _Mbar_3_3*_Jdv_3_0 + _Mbar_3_4*_Jdv_4_0
    _b_4_0 = _Mbar_4_0*_tmp237 + _Mbar_4_1*_tmp238 + _Mbar_4_2*_Jdv_2_0 + _Mbar_4_3*_Jdv_3_0 + _Mbar_4_4*_Jdv_4_0
    _out_0_0 = _a_0_0 - _b_0_0
    _out_1_0 = _a_1_0 - _b_1_0
    _out_2_0 = _a_2_0 - _b_2_0
    _out_3_0 = _a_3_0 - _b_3_0
    _out_4_0 = _a_4_0 - _b_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_TASK_OPERATIONAL_BIAS_PACK = struct.Struct("5d").pack_into


def task_operational_bias(q, eta, p):
    r"""Vbar = J^-T V' - Mbar J' eta (task, eq. 24).

    Returns shape (..., 5). Operations after CSE: 536.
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
            return _batched(_task_operational_bias_rows, (_q, _eta, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _task_operational_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_task_operational_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
        _TASK_OPERATIONAL_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _TASK_OPERATIONAL_BIAS_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, _x6, _x7, _x8, _x9, _x10, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, _a6, _a7, _a8, _a9, _a10, = _forward_dynamics_single(_x[:6], _x[6:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, _b6, _b7, _b8, _b9, _b10, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, _x4 + _h2 * _a4, _x5 + _h2 * _a5, ], [_x6 + _h2 * _a6, _x7 + _h2 * _a7, _x8 + _h2 * _a8, _x9 + _h2 * _a9, _x10 + _h2 * _a10, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, _c6, _c7, _c8, _c9, _c10, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, _x4 + _h2 * _b4, _x5 + _h2 * _b5, ], [_x6 + _h2 * _b6, _x7 + _h2 * _b7, _x8 + _h2 * _b8, _x9 + _h2 * _b9, _x10 + _h2 * _b10, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, _d6, _d7, _d8, _d9, _d10, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, _x4 + _h * _c4, _x5 + _h * _c5, ], [_x6 + _h * _c6, _x7 + _h * _c7, _x8 + _h * _c8, _x9 + _h * _c9, _x10 + _h * _c10, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), _x6 + _h6 * (_a6 + 2.0 * _b6 + 2.0 * _c6 + _d6), _x7 + _h6 * (_a7 + 2.0 * _b7 + 2.0 * _c7 + _d7), _x8 + _h6 * (_a8 + 2.0 * _b8 + 2.0 * _c8 + _d8), _x9 + _h6 * (_a9 + 2.0 * _b9 + 2.0 * _c9 + _d9), _x10 + _h6 * (_a10 + 2.0 * _b10 + 2.0 * _c10 + _d10), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 11), as the C
    backend's: ``tau`` is (5,) (held over the whole horizon) or (nsteps, 5) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 11))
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
