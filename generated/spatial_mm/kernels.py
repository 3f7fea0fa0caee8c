# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ea84de9a2b67e8c78ee98fe67cb696b0494b03201fcd9f52d3f716e7706d3831
# content:  sha256:c098c1ae5d3ccd615d8d06e8c4645b8d160ac0ec7339845b3d8dfa5e342621cb
r"""Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm: NumPy kernels.

Source: derive/models/spatial_mm.py (issue 18); the platform of paper 001's DDMM.
$z$ up, gravity along $-z$; wheels ordered [left, right], $b$ is the full wheel track, $\dot\phi = (r/b)(\dot\theta_r - \dot\theta_l)$ (paper 001 eq. 3); $R = R_z(a)\,R_y(-\beta)$ turns a link's body $x$ axis to its direction at azimuth $a = \phi + \theta_1$ and elevation $\beta$; inertia tensors in URDF order ($I_{xx}, I_{yy}, I_{zz}, I_{xy}, I_{xz}, I_{yz}$), about the centre of mass in the body frame.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 113},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 170},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 5], "meaning": "input matrix E(q)", "ops": 8},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 6], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [6, 5], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 14},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "reduced mass matrix S^T M S", "ops": 227},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 362},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 270},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [11], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 429},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [5], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 535},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 21},
    "gravity": {"args": ["q", "p"], "shape": [6], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 12},
    "reduced_gravity": {"args": ["q", "p"], "shape": [5], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 12},
    "observables": {"args": ["q", "eta", "p"], "shape": [23], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "wheel_base", "axle_x", "axle_y", "platform_com_x", "platform_com_y", "shoulder_x", "shoulder_y", "elbow_x", "elbow_y", "tip_x", "tip_y", "shoulder_height", "elbow_height", "tip_height", "forward_speed", "yaw_rate", "wheel_radius", "half_track", "wheel_left_x", "wheel_left_y", "wheel_right_x", "wheel_right_y"], "blocks": {"axle": {"offset": 2, "shape": [2]}, "elbow": {"offset": 8, "shape": [2]}, "elbow_height": {"offset": 13, "shape": []}, "forward_speed": {"offset": 15, "shape": []}, "half_track": {"offset": 18, "shape": []}, "heading": {"offset": 0, "shape": []}, "platform_com": {"offset": 4, "shape": [2]}, "shoulder": {"offset": 6, "shape": [2]}, "shoulder_height": {"offset": 12, "shape": []}, "tip": {"offset": 10, "shape": [2]}, "tip_height": {"offset": 14, "shape": []}, "wheel_base": {"offset": 1, "shape": []}, "wheel_left": {"offset": 19, "shape": [2]}, "wheel_radius": {"offset": 17, "shape": []}, "wheel_right": {"offset": 21, "shape": [2]}, "yaw_rate": {"offset": 16, "shape": []}}, "ops": 48},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map $[\\dot x_F, \\dot y_F]$ from the wheel rates: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"], "ops": 17},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)", "ops": 13},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)", "ops": 25},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)", "ops": 3},
    "platform_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (platform), ordered as the manifest\u0027s singular_set", "ops": 0},
    "platform_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 6], "meaning": "Jacobian of the det Phi factors (platform) with respect to q", "ops": 0},
    "arm_output": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r", "entries": ["x_E", "y_E", "z_E", "x_E_dot", "y_E_dot", "z_E_dot"], "ops": 87},
    "arm_decoupling": {"args": ["q", "eta", "p"], "shape": [3, 3], "meaning": "decoupling matrix Phi (arm)", "ops": 47},
    "arm_drift": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "drift of y^(r) = drift + Phi u (arm)", "ops": 121},
    "arm_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (arm)", "ops": 11},
    "arm_det_factors": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "factors of det Phi (arm), ordered as the manifest\u0027s singular_set", "ops": 7},
    "arm_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [4, 6], "meaning": "Jacobian of the det Phi factors (arm) with respect to q", "ops": 9},
    "task_output": {"args": ["q", "eta", "p"], "shape": [10], "meaning": "mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "z_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot", "z_E_dot"], "ops": 87},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [5, 5], "meaning": "decoupling matrix Phi (task)", "ops": 88},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 121},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)", "ops": 15},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [7], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set", "ops": 7},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [7, 6], "meaning": "Jacobian of the det Phi factors (task) with respect to q", "ops": 9},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [5], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)", "ops": 696},
    "task_operational_mass": {"args": ["q", "p"], "shape": [5, 5], "meaning": "Mbar = J^-T M\u0027 J^-1 (task, eq. 24)", "ops": 309},
    "task_operational_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "Vbar = J^-T V\u0027 - Mbar J\u0027 eta (task, eq. 24)", "ops": 695},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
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
    _k1 = 1 / 2 * I1_xx
    _k2 = 1 / 2 * I1_zz
    _k3 = 1 / 2 * I2_xx
    _k4 = 1 / 2 * I2_zz
    _k5 = 1 / 2 * _tmp28
    _k6 = 1 / 2 * _tmp29
    _k7 = 1 / 2 * _tmp30
    _k8 = 1 / 2 * (-I1_xx + I1_zz + _tmp34)
    _k9 = 1 / 2 * (-I2_xx + I2_zz + _tmp30)
    _k10 = -I1_xy
    _tmp39 = I2_yy + _tmp30
    _k11 = l * l * m0
    return (_tmp0, _tmp5, _tmp8, _tmp9, _k0, _tmp28, _tmp29, _tmp30, _tmp31, _tmp34, _k1, _k2, _k3, _k4, _k5, _k6, _k7, _k8, _k9, _k10, _tmp39, _k11,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _tmp0, _tmp5, _tmp8, _tmp9, _k0, _tmp28, _tmp29, _tmp30, _tmp31, _tmp34, _k1, _k2, _k3, _k4, _k5, _k6, _k7, _k8, _k9, _k10, _tmp39, _k11, = _c[1]
    _tmp1 = phi + th1
    _tmp2 = math.sin(_tmp1)
    _tmp3 = th2 + th3
    _tmp4 = math.cos(_tmp3)
    _tmp6 = _tmp4*_tmp5
    _tmp7 = math.cos(th2)
    _tmp10 = _tmp7*_tmp9
    _tmp11 = _tmp10*_tmp2 + _tmp2*_tmp6
    _tmp12 = -_tmp11 + _k0 * math.sin(phi)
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
    _tmp27 = 2*th2
    _tmp32 = _tmp31*math.cos(th3)
    _tmp33 = _tmp27 + 2*th3
    _tmp35 = _k1 + I1_xz * math.sin(_tmp27) + _k2 + _k3 + I2_xz * math.sin(_tmp33) + _k4 + It_zz + _k5 + _k6 + _k7 + _tmp31 * math.cos(_tmp27 + th3) + _tmp32 + _k8 * math.cos(_tmp27) + _k9 * math.cos(_tmp33)
    _tmp36 = I2_xy*_tmp15 + I2_yz*_tmp4
    _tmp37 = _k10 * _tmp18 - I1_yz * _tmp7 - _tmp36
    _tmp38 = -_tmp36
    _tmp40 = _tmp32 + _tmp39
    _out_2_2 = I0_zz + _tmp35 + _k11
    _out_4_4 = I1_yy + 2*_tmp32 + _tmp34 + _tmp39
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
    _tmp12 = -_tmp11 + l*m0*np.sin(phi)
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
    _tmp35 = (1/2)*I1_xx + I1_xz*np.sin(_tmp27) + (1/2)*I1_zz + (1/2)*I2_xx + I2_xz*np.sin(_tmp33) + (1/2)*I2_zz + It_zz + (1/2)*_tmp28 + (1/2)*_tmp29 + (1/2)*_tmp30 + _tmp31*np.cos(_tmp27 + th3) + _tmp32 + (1/2)*(-I1_xx + I1_zz + _tmp34)*np.cos(_tmp27) + (1/2)*(-I2_xx + I2_zz + _tmp30)*np.cos(_tmp33)
    _tmp36 = I2_xy*_tmp15 + I2_yz*_tmp4
    _tmp37 = -I1_xy*_tmp18 - I1_yz*_tmp7 - _tmp36
    _tmp38 = -_tmp36
    _tmp39 = I2_yy + _tmp30
    _tmp40 = _tmp32 + _tmp39
    _out_2_2 = I0_zz + _tmp35 + l**2*m0
    _out_4_4 = I1_yy + 2*_tmp32 + _tmp34 + _tmp39
    return [_tmp0, 0, _tmp12, _tmp13, _tmp20, _tmp21, 0, _tmp0, _tmp23, _tmp22, _tmp25, _tmp26, _tmp12, _tmp23, _out_2_2, _tmp35, _tmp37, _tmp38, _tmp13, _tmp22, _tmp35, _tmp35, _tmp37, _tmp38, _tmp20, _tmp25, _tmp37, _tmp37, _out_4_4, _tmp40, _tmp21, _tmp26, _tmp38, _tmp38, _tmp40, _tmp39]


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6). Operations after CSE: 113.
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


def _bias_constants(_p):
    """The terms of bias that read the parameters alone."""
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp5 = lc2*m2
    _tmp17 = l1*m2
    _tmp18 = _tmp17 + lc1*m1
    _k0 = 2 * I2_xz
    _tmp38 = _tmp17*lc2
    _tmp39 = 2*_tmp38
    _tmp42 = -I2_xx + I2_zz + (lc2*lc2)*m2
    _k1 = -2 * I1_xz
    _k2 = -I1_xx + I1_zz + l1 * l1 * m2 + lc1 * lc1 * m1
    _k3 = -I1_xy
    _k4 = l * m0
    return (_tmp5, _tmp17, _tmp18, _k0, _tmp38, _tmp39, _tmp42, _k1, _k2, _k3, _k4,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _qd
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _tmp5, _tmp17, _tmp18, _k0, _tmp38, _tmp39, _tmp42, _k1, _k2, _k3, _k4, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = math.sin(_tmp0)
    _tmp2 = _tmp1*phi_dot
    _tmp3 = th2 + th3
    _tmp4 = math.sin(_tmp3)
    _tmp6 = _tmp4*_tmp5
    _tmp7 = 2*_tmp6*th3_dot
    _tmp8 = _tmp7*th1_dot
    _tmp9 = math.cos(_tmp0)
    _tmp10 = math.cos(_tmp3)
    _tmp11 = _tmp10*_tmp5
    _tmp12 = _tmp11*_tmp9
    _tmp13 = 2*th2_dot
    _tmp14 = _tmp13*th3_dot
    _tmp15 = (th3_dot*th3_dot)
    _tmp16 = math.cos(th2)
    _tmp19 = _tmp16*_tmp18
    _tmp20 = _tmp11 + _tmp19
    _tmp21 = _tmp20*_tmp9
    _tmp22 = phi_dot*th1_dot
    _tmp23 = 2*_tmp22
    _tmp24 = math.sin(th2)
    _tmp25 = _tmp13*(_tmp18*_tmp24 + _tmp6)
    _tmp26 = _tmp25*th1_dot
    _tmp27 = (th1_dot*th1_dot)
    _tmp28 = (th2_dot*th2_dot)
    _tmp29 = (phi_dot*phi_dot)
    _tmp30 = _tmp1*_tmp11
    _tmp31 = _tmp9*phi_dot
    _tmp32 = _tmp1*_tmp20
    _tmp33 = I2_xy*_tmp10 - I2_yz*_tmp4
    _tmp34 = -_tmp33
    _tmp35 = 2*th2
    _tmp36 = _tmp35 + 2*th3
    _tmp37 = _k0 * math.cos(_tmp36)
    _tmp40 = _tmp16*_tmp39*_tmp4
    _tmp41 = math.sin(_tmp36)
    _tmp43 = th3_dot*(_tmp37 - _tmp40 - _tmp41*_tmp42)
    _tmp44 = -_tmp37 + _tmp41*_tmp42
    _tmp45 = _k1 * math.cos(_tmp35) + _tmp39 * math.sin(_tmp35 + th3) + _tmp44 + _k2 * math.sin(_tmp35)
    _tmp46 = -_tmp45*th2_dot
    _tmp47 = _tmp14 * _tmp34 + _tmp15 * _tmp34 + _tmp28 * (_k3 * _tmp16 + I1_yz * _tmp24 - _tmp33) + _tmp43 * phi_dot + _tmp43 * th1_dot + _tmp46 * phi_dot + _tmp46 * th1_dot
    _tmp48 = _tmp38*math.sin(th3)
    _tmp49 = (1/2)*_tmp45
    _tmp50 = _tmp40 + _tmp44
    _tmp51 = (1/2)*_tmp50
    _out_0_0 = _tmp1 * _tmp26 + _tmp1 * _tmp8 - _tmp12 * _tmp14 - _tmp12 * _tmp15 + _tmp2 * _tmp25 + _tmp2 * _tmp7 - _tmp21 * _tmp23 - _tmp21 * _tmp27 - _tmp21 * _tmp28 + _tmp29 * (-_tmp12 - _tmp19 * _tmp9 + _k4 * math.cos(phi))
    _out_1_0 = -_tmp14 * _tmp30 - _tmp15 * _tmp30 - _tmp23 * _tmp32 - _tmp25 * _tmp31 - _tmp26 * _tmp9 - _tmp27 * _tmp32 - _tmp28 * _tmp32 + _tmp29 * (-_tmp1 * _tmp19 - _tmp30 + _k4 * math.sin(phi)) - _tmp31 * _tmp7 - _tmp8 * _tmp9
    _out_4_0 = -_tmp14*_tmp48 - _tmp15*_tmp48 + _tmp22*_tmp45 + _tmp27*_tmp49 + _tmp29*_tmp49
    _out_5_0 = _tmp22*_tmp50 + _tmp27*_tmp51 + _tmp28*_tmp48 + _tmp29*_tmp51
    return [_out_0_0, _out_1_0, _tmp47, _tmp47, _out_4_0, _out_5_0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _qd
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = np.sin(_tmp0)
    _tmp2 = _tmp1*phi_dot
    _tmp3 = th2 + th3
    _tmp4 = np.sin(_tmp3)
    _tmp5 = lc2*m2
    _tmp6 = _tmp4*_tmp5
    _tmp7 = 2*_tmp6*th3_dot
    _tmp8 = _tmp7*th1_dot
    _tmp9 = np.cos(_tmp0)
    _tmp10 = np.cos(_tmp3)
    _tmp11 = _tmp10*_tmp5
    _tmp12 = _tmp11*_tmp9
    _tmp13 = 2*th2_dot
    _tmp14 = _tmp13*th3_dot
    _tmp15 = th3_dot**2
    _tmp16 = np.cos(th2)
    _tmp17 = l1*m2
    _tmp18 = _tmp17 + lc1*m1
    _tmp19 = _tmp16*_tmp18
    _tmp20 = _tmp11 + _tmp19
    _tmp21 = _tmp20*_tmp9
    _tmp22 = phi_dot*th1_dot
    _tmp23 = 2*_tmp22
    _tmp24 = np.sin(th2)
    _tmp25 = _tmp13*(_tmp18*_tmp24 + _tmp6)
    _tmp26 = _tmp25*th1_dot
    _tmp27 = th1_dot**2
    _tmp28 = th2_dot**2
    _tmp29 = phi_dot**2
    _tmp30 = _tmp1*_tmp11
    _tmp31 = _tmp9*phi_dot
    _tmp32 = _tmp1*_tmp20
    _tmp33 = I2_xy*_tmp10 - I2_yz*_tmp4
    _tmp34 = -_tmp33
    _tmp35 = 2*th2
    _tmp36 = _tmp35 + 2*th3
    _tmp37 = 2*I2_xz*np.cos(_tmp36)
    _tmp38 = _tmp17*lc2
    _tmp39 = 2*_tmp38
    _tmp40 = _tmp16*_tmp39*_tmp4
    _tmp41 = np.sin(_tmp36)
    _tmp42 = -I2_xx + I2_zz + lc2**2*m2
    _tmp43 = th3_dot*(_tmp37 - _tmp40 - _tmp41*_tmp42)
    _tmp44 = -_tmp37 + _tmp41*_tmp42
    _tmp45 = -2*I1_xz*np.cos(_tmp35) + _tmp39*np.sin(_tmp35 + th3) + _tmp44 + (-I1_xx + I1_zz + l1**2*m2 + lc1**2*m1)*np.sin(_tmp35)
    _tmp46 = -_tmp45*th2_dot
    _tmp47 = _tmp14*_tmp34 + _tmp15*_tmp34 + _tmp28*(-I1_xy*_tmp16 + I1_yz*_tmp24 - _tmp33) + _tmp43*phi_dot + _tmp43*th1_dot + _tmp46*phi_dot + _tmp46*th1_dot
    _tmp48 = _tmp38*np.sin(th3)
    _tmp49 = (1/2)*_tmp45
    _tmp50 = _tmp40 + _tmp44
    _tmp51 = (1/2)*_tmp50
    _out_0_0 = _tmp1*_tmp26 + _tmp1*_tmp8 - _tmp12*_tmp14 - _tmp12*_tmp15 + _tmp2*_tmp25 + _tmp2*_tmp7 - _tmp21*_tmp23 - _tmp21*_tmp27 - _tmp21*_tmp28 + _tmp29*(-_tmp12 - _tmp19*_tmp9 + l*m0*np.cos(phi))
    _out_1_0 = -_tmp14*_tmp30 - _tmp15*_tmp30 - _tmp23*_tmp32 - _tmp25*_tmp31 - _tmp26*_tmp9 - _tmp27*_tmp32 - _tmp28*_tmp32 + _tmp29*(-_tmp1*_tmp19 - _tmp30 + l*m0*np.sin(phi)) - _tmp31*_tmp7 - _tmp8*_tmp9
    _out_4_0 = -_tmp14*_tmp48 - _tmp15*_tmp48 + _tmp22*_tmp45 + _tmp27*_tmp49 + _tmp29*_tmp49
    _out_5_0 = _tmp22*_tmp50 + _tmp27*_tmp51 + _tmp28*_tmp48 + _tmp29*_tmp51
    return [_out_0_0, _out_1_0, _tmp47, _tmp47, _out_4_0, _out_5_0]


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6). Operations after CSE: 170.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _qd = _asarray(qd, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_bias_rows, (_q, _qd, _p,), (6,))


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp3 = (1/2)*_tmp0*b
    _out_2_0 = -_tmp3
    _out_3_2 = 1
    _out_4_3 = 1
    _out_5_4 = 1
    return (_tmp0, _tmp3, _out_2_0, _out_3_2, _out_4_3, _out_5_4,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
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


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 6, 5). Operations after CSE: 8.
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
            return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (6, 5))[0]
        if _pb != _pk[2]:  # the constants now hold this parameter vector
            _pk = _INPUT_MATRIX_CONSTANTS[0]
            _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
        return _array(_res, _float).reshape((6, 5))
    return _batched(_input_matrix_rows, (_q, _p,), (6, 5))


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


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 1, 6). Operations after CSE: 3.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_matrix_single(_q.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (1, 6))[0]
        return _array(_res, _float).reshape((1, 6))
    return _batched(_constraint_matrix_rows, (_q, _p,), (1, 6))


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


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 1). Operations after CSE: 7.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _qd = _asarray(qd, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_constraint_residual_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (1,))[0]
        return _array(_res, _float)
    return _batched(_constraint_residual_rows, (_q, _qd, _p,), (1,))


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _out_2_0 = -_tmp4
    _out_3_2 = 1
    _out_4_3 = 1
    _out_5_4 = 1
    return (_tmp1, _tmp4, _tmp5, _out_2_0, _out_3_2, _out_4_3, _out_5_4,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 6, 5). Operations after CSE: 14.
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
            return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (6, 5))[0]
        if _pb != _pk[2]:  # the constants now hold this parameter vector
            _pk = _NULL_SPACE_CONSTANTS[0]
            _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
        return _array(_res, _float).reshape((6, 5))
    return _batched(_null_space_rows, (_q, _p,), (6, 5))


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp2 = l1*m2
    _tmp3 = _tmp2 + lc1*m1
    _tmp6 = (r*r)
    _tmp7 = 1/b
    _tmp8 = _tmp6*_tmp7
    _tmp12 = lc2*m2
    _tmp16 = 1/(b*b)
    _tmp17 = (1/2)*I1_xx
    _tmp18 = (1/2)*I1_zz
    _tmp19 = (1/2)*I2_xx
    _tmp20 = (1/2)*I2_zz
    _tmp21 = _tmp16*(l*l)
    _tmp22 = (lc1*lc1)*m1
    _tmp23 = (1/2)*_tmp22
    _tmp24 = (l1*l1)*m2
    _tmp25 = (1/2)*_tmp24
    _tmp26 = (lc2*lc2)*m2
    _tmp27 = (1/2)*_tmp26
    _tmp28 = I0_zz*_tmp16 + It_zz*_tmp16 + _tmp16*_tmp17 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp20 + _tmp16*_tmp23 + _tmp16*_tmp25 + _tmp16*_tmp27 + _tmp21*m1 + _tmp21*m2 + _tmp21*mt
    _tmp29 = -I2_xx + I2_zz + _tmp26
    _k0 = 1 / 2 * _tmp29
    _tmp34 = _tmp16*_tmp6
    _tmp35 = _tmp22 + _tmp24
    _tmp36 = -I1_xx + I1_zz + _tmp35
    _k1 = 1 / 2 * _tmp36
    _tmp43 = 2*_tmp34
    _tmp44 = _tmp43*l
    _tmp46 = _tmp2*lc2
    _k2 = _tmp6 * (_tmp28 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp50 = -_tmp29
    _tmp51 = -_tmp36
    _k3 = 1 / 2 * _tmp16
    _k4 = _tmp6 * (-_tmp28 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp53 = (1/2)*r
    _tmp56 = It_zz + _tmp17 + _tmp18 + _tmp19 + _tmp20 + _tmp23 + _tmp25 + _tmp27
    _tmp57 = _tmp7*r
    _tmp58 = _tmp57*l
    _k5 = _tmp56 * _tmp57
    _tmp85 = I2_yy + _tmp26
    _k6 = I1_yy + _tmp35
    return (_tmp2, _tmp3, _tmp6, _tmp7, _tmp8, _tmp12, _tmp16, _tmp17, _tmp18, _tmp19, _tmp20, _tmp21, _tmp22, _tmp23, _tmp24, _tmp25, _tmp26, _tmp27, _tmp28, _tmp29, _k0, _tmp34, _tmp35, _tmp36, _k1, _tmp43, _tmp44, _tmp46, _k2, _tmp50, _tmp51, _k3, _k4, _tmp53, _tmp56, _tmp57, _tmp58, _k5, _tmp85, _k6,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp2, _tmp3, _tmp6, _tmp7, _tmp8, _tmp12, _tmp16, _tmp17, _tmp18, _tmp19, _tmp20, _tmp21, _tmp22, _tmp23, _tmp24, _tmp25, _tmp26, _tmp27, _tmp28, _tmp29, _k0, _tmp34, _tmp35, _tmp36, _k1, _tmp43, _tmp44, _tmp46, _k2, _tmp50, _tmp51, _k3, _k4, _tmp53, _tmp56, _tmp57, _tmp58, _k5, _tmp85, _k6, = _c[1]
    _tmp0 = math.sin(th1)
    _tmp1 = math.cos(th2)
    _tmp4 = _tmp1*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp9 = _tmp5*_tmp8
    _tmp10 = th2 + th3
    _tmp11 = math.cos(_tmp10)
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp0*_tmp13
    _tmp15 = _tmp14*_tmp8
    _tmp30 = 2*th2
    _tmp31 = _tmp30 + 2*th3
    _tmp32 = math.cos(_tmp31)
    _tmp33 = _k0 * _tmp32
    _tmp37 = math.cos(_tmp30)
    _tmp38 = _k1 * _tmp37
    _tmp39 = I1_xz*math.sin(_tmp30)
    _tmp40 = I2_xz*math.sin(_tmp31)
    _tmp41 = math.cos(th1)
    _tmp42 = _tmp4*_tmp41
    _tmp45 = _tmp13*_tmp41
    _tmp47 = _tmp1*_tmp11*_tmp46
    _tmp48 = _tmp34*_tmp39 + _tmp34*_tmp40 + _tmp42*_tmp44 + _tmp43*_tmp47 + _tmp44*_tmp45
    _tmp49 = _tmp33 * _tmp34 + _tmp34 * _tmp38 + _tmp48 + _k2
    _tmp52 = _k3 * _tmp32 * _tmp50 * _tmp6 + _k3 * _tmp37 * _tmp51 * _tmp6 - _tmp48 + _k4
    _tmp54 = _tmp5*_tmp53
    _tmp55 = _tmp14*_tmp53
    _tmp59 = _tmp39 * _tmp57 + _tmp40 * _tmp57 + _tmp42 * _tmp58 + _tmp45 * _tmp58 + 2 * _tmp47 * _tmp57 + _k5
    _tmp60 = (1/2)*_tmp32*_tmp50*_tmp7*r + (1/2)*_tmp37*_tmp51*_tmp7*r - _tmp54 - _tmp55 - _tmp59
    _tmp61 = _tmp41*_tmp53
    _tmp62 = math.sin(th2)
    _tmp63 = _tmp3*_tmp62
    _tmp64 = _tmp61*_tmp63
    _tmp65 = math.sin(_tmp10)
    _tmp66 = _tmp12*_tmp65
    _tmp67 = _tmp61*_tmp66
    _tmp68 = I2_xy*_tmp65
    _tmp69 = I2_yz*_tmp11
    _tmp70 = _tmp0*_tmp58
    _tmp71 = _tmp57*_tmp68 + _tmp57*_tmp69 + _tmp66*_tmp70
    _tmp72 = -_tmp67 + _tmp71
    _tmp73 = I1_xy*_tmp62
    _tmp74 = I1_yz*_tmp1
    _tmp75 = _tmp57*_tmp73 + _tmp57*_tmp74 + _tmp63*_tmp70
    _tmp76 = -_tmp64 + _tmp72 + _tmp75
    _tmp77 = _tmp33*_tmp57 + _tmp38*_tmp57 - _tmp54 - _tmp55 + _tmp59
    _tmp78 = _tmp67 + _tmp71
    _tmp79 = -_tmp64 - _tmp75 - _tmp78
    _tmp80 = -_tmp78
    _tmp81 = _tmp46*math.cos(th3)
    _tmp82 = _tmp68 + _tmp69
    _tmp83 = -_tmp73 - _tmp74 - _tmp82
    _tmp84 = -_tmp82
    _tmp86 = _tmp81 + _tmp85
    _out_0_0 = _tmp15 + _tmp49 + _tmp9
    _out_1_1 = -_tmp15 + _tmp49 - _tmp9
    _out_2_2 = _tmp33 + _tmp38 + _tmp39 + _tmp40 + _tmp46*math.cos(_tmp30 + th3) + _tmp56 + _tmp81
    _out_3_3 = _k6 + 2 * _tmp81 + _tmp85
    return [_out_0_0, _tmp52, _tmp60, _tmp76, _tmp72, _tmp52, _out_1_1, _tmp77, _tmp79, _tmp80, _tmp60, _tmp77, _out_2_2, _tmp83, _tmp84, _tmp76, _tmp79, _tmp83, _out_3_3, _tmp86, _tmp72, _tmp80, _tmp84, _tmp86, _tmp85]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = np.sin(th1)
    _tmp1 = np.cos(th2)
    _tmp2 = l1*m2
    _tmp3 = _tmp2 + lc1*m1
    _tmp4 = _tmp1*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = r**2
    _tmp7 = 1/b
    _tmp8 = _tmp6*_tmp7
    _tmp9 = _tmp5*_tmp8
    _tmp10 = th2 + th3
    _tmp11 = np.cos(_tmp10)
    _tmp12 = lc2*m2
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp0*_tmp13
    _tmp15 = _tmp14*_tmp8
    _tmp16 = 1/b**2
    _tmp17 = (1/2)*I1_xx
    _tmp18 = (1/2)*I1_zz
    _tmp19 = (1/2)*I2_xx
    _tmp20 = (1/2)*I2_zz
    _tmp21 = _tmp16*l**2
    _tmp22 = lc1**2*m1
    _tmp23 = (1/2)*_tmp22
    _tmp24 = l1**2*m2
    _tmp25 = (1/2)*_tmp24
    _tmp26 = lc2**2*m2
    _tmp27 = (1/2)*_tmp26
    _tmp28 = I0_zz*_tmp16 + It_zz*_tmp16 + _tmp16*_tmp17 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp20 + _tmp16*_tmp23 + _tmp16*_tmp25 + _tmp16*_tmp27 + _tmp21*m1 + _tmp21*m2 + _tmp21*mt
    _tmp29 = -I2_xx + I2_zz + _tmp26
    _tmp30 = 2*th2
    _tmp31 = _tmp30 + 2*th3
    _tmp32 = np.cos(_tmp31)
    _tmp33 = (1/2)*_tmp29*_tmp32
    _tmp34 = _tmp16*_tmp6
    _tmp35 = _tmp22 + _tmp24
    _tmp36 = -I1_xx + I1_zz + _tmp35
    _tmp37 = np.cos(_tmp30)
    _tmp38 = (1/2)*_tmp36*_tmp37
    _tmp39 = I1_xz*np.sin(_tmp30)
    _tmp40 = I2_xz*np.sin(_tmp31)
    _tmp41 = np.cos(th1)
    _tmp42 = _tmp4*_tmp41
    _tmp43 = 2*_tmp34
    _tmp44 = _tmp43*l
    _tmp45 = _tmp13*_tmp41
    _tmp46 = _tmp2*lc2
    _tmp47 = _tmp1*_tmp11*_tmp46
    _tmp48 = _tmp34*_tmp39 + _tmp34*_tmp40 + _tmp42*_tmp44 + _tmp43*_tmp47 + _tmp44*_tmp45
    _tmp49 = _tmp33*_tmp34 + _tmp34*_tmp38 + _tmp48 + _tmp6*(_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp50 = -_tmp29
    _tmp51 = -_tmp36
    _tmp52 = (1/2)*_tmp16*_tmp32*_tmp50*_tmp6 + (1/2)*_tmp16*_tmp37*_tmp51*_tmp6 - _tmp48 + _tmp6*(-_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp53 = (1/2)*r
    _tmp54 = _tmp5*_tmp53
    _tmp55 = _tmp14*_tmp53
    _tmp56 = It_zz + _tmp17 + _tmp18 + _tmp19 + _tmp20 + _tmp23 + _tmp25 + _tmp27
    _tmp57 = _tmp7*r
    _tmp58 = _tmp57*l
    _tmp59 = _tmp39*_tmp57 + _tmp40*_tmp57 + _tmp42*_tmp58 + _tmp45*_tmp58 + 2*_tmp47*_tmp57 + _tmp56*_tmp57
    _tmp60 = (1/2)*_tmp32*_tmp50*_tmp7*r + (1/2)*_tmp37*_tmp51*_tmp7*r - _tmp54 - _tmp55 - _tmp59
    _tmp61 = _tmp41*_tmp53
    _tmp62 = np.sin(th2)
    _tmp63 = _tmp3*_tmp62
    _tmp64 = _tmp61*_tmp63
    _tmp65 = np.sin(_tmp10)
    _tmp66 = _tmp12*_tmp65
    _tmp67 = _tmp61*_tmp66
    _tmp68 = I2_xy*_tmp65
    _tmp69 = I2_yz*_tmp11
    _tmp70 = _tmp0*_tmp58
    _tmp71 = _tmp57*_tmp68 + _tmp57*_tmp69 + _tmp66*_tmp70
    _tmp72 = -_tmp67 + _tmp71
    _tmp73 = I1_xy*_tmp62
    _tmp74 = I1_yz*_tmp1
    _tmp75 = _tmp57*_tmp73 + _tmp57*_tmp74 + _tmp63*_tmp70
    _tmp76 = -_tmp64 + _tmp72 + _tmp75
    _tmp77 = _tmp33*_tmp57 + _tmp38*_tmp57 - _tmp54 - _tmp55 + _tmp59
    _tmp78 = _tmp67 + _tmp71
    _tmp79 = -_tmp64 - _tmp75 - _tmp78
    _tmp80 = -_tmp78
    _tmp81 = _tmp46*np.cos(th3)
    _tmp82 = _tmp68 + _tmp69
    _tmp83 = -_tmp73 - _tmp74 - _tmp82
    _tmp84 = -_tmp82
    _tmp85 = I2_yy + _tmp26
    _tmp86 = _tmp81 + _tmp85
    _out_0_0 = _tmp15 + _tmp49 + _tmp9
    _out_1_1 = -_tmp15 + _tmp49 - _tmp9
    _out_2_2 = _tmp33 + _tmp38 + _tmp39 + _tmp40 + _tmp46*np.cos(_tmp30 + th3) + _tmp56 + _tmp81
    _out_3_3 = I1_yy + _tmp35 + 2*_tmp81 + _tmp85
    return [_out_0_0, _tmp52, _tmp60, _tmp76, _tmp72, _tmp52, _out_1_1, _tmp77, _tmp79, _tmp80, _tmp60, _tmp77, _out_2_2, _tmp83, _tmp84, _tmp76, _tmp79, _tmp83, _out_3_3, _tmp86, _tmp72, _tmp80, _tmp84, _tmp86, _tmp85]


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 5, 5). Operations after CSE: 227.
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
            return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (5, 5))[0]
        if _pb != _pk[2]:  # the constants now hold this parameter vector
            _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
            _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
        return _array(_res, _float).reshape((5, 5))
    return _batched(_reduced_mass_matrix_rows, (_q, _p,), (5, 5))


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp3 = lc2*m2
    _tmp7 = 1/b
    _tmp8 = 2*_tmp7
    _tmp11 = 2*l
    _tmp12 = _tmp11*_tmp7
    _k0 = -I2_yz
    _tmp21 = l1*m2
    _tmp22 = _tmp21 + lc1*m1
    _tmp31 = _tmp7*r
    _tmp34 = (r*r)
    _tmp35 = (1/2)*_tmp34
    _tmp36 = 1/(b*b)
    _k1 = _tmp11 * (m1 + m2 + mt)
    _tmp53 = _tmp21*lc2
    _tmp59 = -I2_xx + I2_zz + (lc2*lc2)*m2
    _k2 = -I1_yz
    _tmp76 = 4*_tmp7
    _tmp78 = _tmp12*_tmp3
    _tmp93 = -I1_xx + I1_zz + (l1*l1)*m2 + (lc1*lc1)*m1
    _tmp104 = _tmp12*_tmp22
    _k3 = _tmp34 * _tmp36
    _tmp131 = _tmp22*l
    _tmp132 = _tmp3*l
    _tmp134 = (1/4)*_tmp34*_tmp7
    return (_tmp3, _tmp7, _tmp8, _tmp11, _tmp12, _k0, _tmp21, _tmp22, _tmp31, _tmp34, _tmp35, _tmp36, _k1, _tmp53, _tmp59, _k2, _tmp76, _tmp78, _tmp93, _tmp104, _k3, _tmp131, _tmp132, _tmp134,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp3, _tmp7, _tmp8, _tmp11, _tmp12, _k0, _tmp21, _tmp22, _tmp31, _tmp34, _tmp35, _tmp36, _k1, _tmp53, _tmp59, _k2, _tmp76, _tmp78, _tmp93, _tmp104, _k3, _tmp131, _tmp132, _tmp134, = _c[1]
    _tmp0 = math.cos(th1)
    _tmp1 = th2 + th3
    _tmp2 = math.cos(_tmp1)
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = math.sin(_tmp1)
    _tmp9 = I2_xy*_tmp2
    _tmp10 = math.sin(th1)
    _tmp13 = _tmp10*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = _k0 * _tmp6 * _tmp8 + _tmp14 + _tmp8 * _tmp9
    _tmp16 = _tmp15 - _tmp5
    _tmp17 = th2_dot*th3_dot
    _tmp18 = (th3_dot*th3_dot)
    _tmp19 = (1/2)*_tmp18
    _tmp20 = math.cos(th2)
    _tmp23 = _tmp20*_tmp22
    _tmp24 = _tmp13*_tmp23
    _tmp25 = _tmp0*_tmp23
    _tmp26 = _tmp25 + _tmp5
    _tmp27 = -_tmp14 - _tmp24 + _tmp26
    _tmp28 = -_tmp27
    _tmp29 = (th1_dot*th1_dot)
    _tmp30 = (1/2)*_tmp29
    _tmp32 = _tmp31*th1_dot
    _tmp33 = _tmp32*theta_l_dot
    _tmp37 = th1 - th2
    _tmp38 = _tmp22*math.cos(_tmp37)
    _tmp39 = _tmp1 - th1
    _tmp40 = _tmp3*math.cos(_tmp39)
    _tmp41 = _tmp38 + _tmp40
    _tmp42 = th1 + th2
    _tmp43 = _tmp22*math.cos(_tmp42)
    _tmp44 = _tmp1 + th1
    _tmp45 = _tmp3*math.cos(_tmp44)
    _tmp46 = _tmp43 + _tmp45
    _tmp47 = _tmp36 * (_k1 + _tmp41 + _tmp46)
    _tmp48 = theta_l_dot*theta_r_dot
    _tmp49 = _tmp35*_tmp47*_tmp48
    _tmp50 = _tmp32*theta_r_dot
    _tmp51 = (theta_r_dot*theta_r_dot)
    _tmp52 = _tmp35*_tmp51
    _tmp54 = _tmp20*_tmp53*_tmp6
    _tmp55 = _tmp54*_tmp8
    _tmp56 = 2*th2
    _tmp57 = _tmp56 + 2*th3
    _tmp58 = math.sin(_tmp57)
    _tmp60 = _tmp58*_tmp59
    _tmp61 = _tmp60*_tmp7
    _tmp62 = I2_xz*math.cos(_tmp57)
    _tmp63 = 2*_tmp62
    _tmp64 = _tmp63*_tmp7
    _tmp65 = _tmp3*_tmp6
    _tmp66 = _tmp10*_tmp65
    _tmp67 = _tmp0*_tmp12
    _tmp68 = _tmp65*_tmp67
    _tmp69 = _tmp61 - _tmp64 + _tmp66 + _tmp68
    _tmp70 = th1_dot*th3_dot
    _tmp71 = math.sin(th2)
    _tmp72 = I1_xy*_tmp20
    _tmp73 = _k2 * _tmp71 * _tmp8 + _tmp72 * _tmp8
    _tmp74 = (th2_dot*th2_dot)
    _tmp75 = (1/2)*_tmp74
    _tmp77 = math.sin(_tmp44)
    _tmp79 = math.sin(_tmp39)
    _tmp80 = 2*_tmp61 - _tmp62*_tmp76 + _tmp77*_tmp78 + _tmp78*_tmp79
    _tmp81 = -_tmp45 + _tmp80
    _tmp82 = _tmp53*math.sin(th3)
    _tmp83 = _tmp53*math.sin(_tmp56 + th3)
    _tmp84 = _tmp8*_tmp83
    _tmp85 = _tmp8*_tmp82 + _tmp84
    _tmp86 = _tmp40 + _tmp81 + _tmp85
    _tmp87 = _tmp86*th3_dot
    _tmp88 = _tmp31*theta_l_dot
    _tmp89 = (1/2)*_tmp88
    _tmp90 = _tmp31*theta_r_dot
    _tmp91 = (1/2)*_tmp90
    _tmp92 = math.sin(_tmp56)
    _tmp94 = _tmp92*_tmp93
    _tmp95 = _tmp7*_tmp94
    _tmp96 = _tmp22*_tmp71
    _tmp97 = _tmp10*_tmp96
    _tmp98 = I1_xz*math.cos(_tmp56)
    _tmp99 = 2*_tmp98
    _tmp100 = _tmp7*_tmp99
    _tmp101 = _tmp67*_tmp96
    _tmp102 = th1_dot*th2_dot
    _tmp103 = math.sin(_tmp37)
    _tmp105 = math.sin(_tmp42)
    _tmp106 = -_tmp103*_tmp104 + _tmp104*_tmp105 + _tmp76*_tmp83 - _tmp76*_tmp98 + 2*_tmp95
    _tmp107 = _tmp106 + _tmp41 - _tmp43 + _tmp81
    _tmp108 = _tmp107*th2_dot
    _tmp109 = -_tmp15 - _tmp5
    _tmp110 = _tmp24 + _tmp26
    _tmp111 = _tmp110 + _tmp14
    _tmp112 = (theta_l_dot*theta_l_dot)
    _tmp113 = _tmp112*_tmp35
    _tmp114 = -_tmp58*_tmp59
    _tmp115 = _tmp114*_tmp7 + _tmp64 + _tmp66 - _tmp68
    _tmp116 = -_tmp40 + _tmp80
    _tmp117 = _tmp116 + _tmp45 + _tmp85
    _tmp118 = _tmp117*th3_dot
    _tmp119 = _tmp106 + _tmp116 - _tmp38 + _tmp46
    _tmp120 = _tmp119*th2_dot
    _tmp121 = _k0 * _tmp6 + _tmp9
    _tmp122 = -_tmp121
    _tmp123 = 2*_tmp17
    _tmp124 = _k3 * _tmp48
    _tmp125 = 2*_tmp54
    _tmp126 = _tmp60 - _tmp63
    _tmp127 = _tmp126 + _tmp82 + _tmp83
    _tmp128 = _tmp127*th3_dot
    _tmp129 = _tmp126 + 2*_tmp83 + _tmp94 - _tmp99
    _tmp130 = _tmp129*th2_dot
    _tmp133 = _tmp132*_tmp77 + _tmp132*_tmp79
    _out_0_0 = r*(_tmp102*(-_tmp100 + _tmp101 + _tmp69 + _tmp84 + _tmp95 + _tmp97) - _tmp108*_tmp89 + _tmp108*_tmp91 + _tmp16*_tmp17 + _tmp16*_tmp19 + _tmp27*_tmp33 + _tmp28*_tmp30 + _tmp28*_tmp50 - _tmp47*_tmp52 + _tmp49 + _tmp70*(_tmp55 + _tmp69) + _tmp75*(_tmp16 + _tmp24 - _tmp25 + _tmp73) - _tmp87*_tmp89 + _tmp87*_tmp91)
    _out_1_0 = r*(_tmp102*(_tmp100 - _tmp101 + _tmp115 - _tmp7*_tmp92*_tmp93 - _tmp84 + _tmp97) + _tmp109*_tmp17 + _tmp109*_tmp19 - _tmp111*_tmp30 + _tmp111*_tmp33 - _tmp111*_tmp50 - _tmp113*_tmp47 + _tmp118*_tmp89 - _tmp118*_tmp91 + _tmp120*_tmp89 - _tmp120*_tmp91 + _tmp49 + _tmp70*(_tmp115 - _tmp55) + _tmp75*(-_tmp110 - _tmp15 - _tmp73))
    _out_2_0 = -_tmp10*_tmp11*_tmp124*(_tmp23 + _tmp4) - _tmp102*_tmp129 + _tmp111*_tmp52*_tmp7 + _tmp113*_tmp28*_tmp7 + _tmp122*_tmp123 + _tmp122*_tmp18 + _tmp128*_tmp88 - _tmp128*_tmp90 + _tmp130*_tmp88 - _tmp130*_tmp90 + _tmp70*(_tmp114 - _tmp125 + _tmp63) + _tmp74*(I1_yz*_tmp71 - _tmp121 - _tmp72)
    _out_3_0 = (1/4)*_tmp107*_tmp112*_tmp34*_tmp7 + (1/4)*_tmp119*_tmp34*_tmp51*_tmp7 - _tmp123*_tmp82 - _tmp124*(-_tmp103*_tmp131 + _tmp105*_tmp131 + _tmp129 + _tmp133) + (1/2)*_tmp129*_tmp29 - _tmp129*_tmp33 + _tmp129*_tmp7*r*th1_dot*theta_r_dot - _tmp18*_tmp82
    _out_4_0 = _tmp112*_tmp134*_tmp86 + _tmp117*_tmp134*_tmp51 - _tmp124*(_tmp127 + _tmp133) - _tmp127*_tmp33 + _tmp127*_tmp50 + _tmp30*(_tmp125 + _tmp126) + _tmp74*_tmp82
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = np.cos(th1)
    _tmp1 = th2 + th3
    _tmp2 = np.cos(_tmp1)
    _tmp3 = lc2*m2
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = np.sin(_tmp1)
    _tmp7 = 1/b
    _tmp8 = 2*_tmp7
    _tmp9 = I2_xy*_tmp2
    _tmp10 = np.sin(th1)
    _tmp11 = 2*l
    _tmp12 = _tmp11*_tmp7
    _tmp13 = _tmp10*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = -I2_yz*_tmp6*_tmp8 + _tmp14 + _tmp8*_tmp9
    _tmp16 = _tmp15 - _tmp5
    _tmp17 = th2_dot*th3_dot
    _tmp18 = th3_dot**2
    _tmp19 = (1/2)*_tmp18
    _tmp20 = np.cos(th2)
    _tmp21 = l1*m2
    _tmp22 = _tmp21 + lc1*m1
    _tmp23 = _tmp20*_tmp22
    _tmp24 = _tmp13*_tmp23
    _tmp25 = _tmp0*_tmp23
    _tmp26 = _tmp25 + _tmp5
    _tmp27 = -_tmp14 - _tmp24 + _tmp26
    _tmp28 = -_tmp27
    _tmp29 = th1_dot**2
    _tmp30 = (1/2)*_tmp29
    _tmp31 = _tmp7*r
    _tmp32 = _tmp31*th1_dot
    _tmp33 = _tmp32*theta_l_dot
    _tmp34 = r**2
    _tmp35 = (1/2)*_tmp34
    _tmp36 = 1/b**2
    _tmp37 = th1 - th2
    _tmp38 = _tmp22*np.cos(_tmp37)
    _tmp39 = _tmp1 - th1
    _tmp40 = _tmp3*np.cos(_tmp39)
    _tmp41 = _tmp38 + _tmp40
    _tmp42 = th1 + th2
    _tmp43 = _tmp22*np.cos(_tmp42)
    _tmp44 = _tmp1 + th1
    _tmp45 = _tmp3*np.cos(_tmp44)
    _tmp46 = _tmp43 + _tmp45
    _tmp47 = _tmp36*(_tmp11*(m1 + m2 + mt) + _tmp41 + _tmp46)
    _tmp48 = theta_l_dot*theta_r_dot
    _tmp49 = _tmp35*_tmp47*_tmp48
    _tmp50 = _tmp32*theta_r_dot
    _tmp51 = theta_r_dot**2
    _tmp52 = _tmp35*_tmp51
    _tmp53 = _tmp21*lc2
    _tmp54 = _tmp20*_tmp53*_tmp6
    _tmp55 = _tmp54*_tmp8
    _tmp56 = 2*th2
    _tmp57 = _tmp56 + 2*th3
    _tmp58 = np.sin(_tmp57)
    _tmp59 = -I2_xx + I2_zz + lc2**2*m2
    _tmp60 = _tmp58*_tmp59
    _tmp61 = _tmp60*_tmp7
    _tmp62 = I2_xz*np.cos(_tmp57)
    _tmp63 = 2*_tmp62
    _tmp64 = _tmp63*_tmp7
    _tmp65 = _tmp3*_tmp6
    _tmp66 = _tmp10*_tmp65
    _tmp67 = _tmp0*_tmp12
    _tmp68 = _tmp65*_tmp67
    _tmp69 = _tmp61 - _tmp64 + _tmp66 + _tmp68
    _tmp70 = th1_dot*th3_dot
    _tmp71 = np.sin(th2)
    _tmp72 = I1_xy*_tmp20
    _tmp73 = -I1_yz*_tmp71*_tmp8 + _tmp72*_tmp8
    _tmp74 = th2_dot**2
    _tmp75 = (1/2)*_tmp74
    _tmp76 = 4*_tmp7
    _tmp77 = np.sin(_tmp44)
    _tmp78 = _tmp12*_tmp3
    _tmp79 = np.sin(_tmp39)
    _tmp80 = 2*_tmp61 - _tmp62*_tmp76 + _tmp77*_tmp78 + _tmp78*_tmp79
    _tmp81 = -_tmp45 + _tmp80
    _tmp82 = _tmp53*np.sin(th3)
    _tmp83 = _tmp53*np.sin(_tmp56 + th3)
    _tmp84 = _tmp8*_tmp83
    _tmp85 = _tmp8*_tmp82 + _tmp84
    _tmp86 = _tmp40 + _tmp81 + _tmp85
    _tmp87 = _tmp86*th3_dot
    _tmp88 = _tmp31*theta_l_dot
    _tmp89 = (1/2)*_tmp88
    _tmp90 = _tmp31*theta_r_dot
    _tmp91 = (1/2)*_tmp90
    _tmp92 = np.sin(_tmp56)
    _tmp93 = -I1_xx + I1_zz + l1**2*m2 + lc1**2*m1
    _tmp94 = _tmp92*_tmp93
    _tmp95 = _tmp7*_tmp94
    _tmp96 = _tmp22*_tmp71
    _tmp97 = _tmp10*_tmp96
    _tmp98 = I1_xz*np.cos(_tmp56)
    _tmp99 = 2*_tmp98
    _tmp100 = _tmp7*_tmp99
    _tmp101 = _tmp67*_tmp96
    _tmp102 = th1_dot*th2_dot
    _tmp103 = np.sin(_tmp37)
    _tmp104 = _tmp12*_tmp22
    _tmp105 = np.sin(_tmp42)
    _tmp106 = -_tmp103*_tmp104 + _tmp104*_tmp105 + _tmp76*_tmp83 - _tmp76*_tmp98 + 2*_tmp95
    _tmp107 = _tmp106 + _tmp41 - _tmp43 + _tmp81
    _tmp108 = _tmp107*th2_dot
    _tmp109 = -_tmp15 - _tmp5
    _tmp110 = _tmp24 + _tmp26
    _tmp111 = _tmp110 + _tmp14
    _tmp112 = theta_l_dot**2
    _tmp113 = _tmp112*_tmp35
    _tmp114 = -_tmp58*_tmp59
    _tmp115 = _tmp114*_tmp7 + _tmp64 + _tmp66 - _tmp68
    _tmp116 = -_tmp40 + _tmp80
    _tmp117 = _tmp116 + _tmp45 + _tmp85
    _tmp118 = _tmp117*th3_dot
    _tmp119 = _tmp106 + _tmp116 - _tmp38 + _tmp46
    _tmp120 = _tmp119*th2_dot
    _tmp121 = -I2_yz*_tmp6 + _tmp9
    _tmp122 = -_tmp121
    _tmp123 = 2*_tmp17
    _tmp124 = _tmp34*_tmp36*_tmp48
    _tmp125 = 2*_tmp54
    _tmp126 = _tmp60 - _tmp63
    _tmp127 = _tmp126 + _tmp82 + _tmp83
    _tmp128 = _tmp127*th3_dot
    _tmp129 = _tmp126 + 2*_tmp83 + _tmp94 - _tmp99
    _tmp130 = _tmp129*th2_dot
    _tmp131 = _tmp22*l
    _tmp132 = _tmp3*l
    _tmp133 = _tmp132*_tmp77 + _tmp132*_tmp79
    _tmp134 = (1/4)*_tmp34*_tmp7
    _out_0_0 = r*(_tmp102*(-_tmp100 + _tmp101 + _tmp69 + _tmp84 + _tmp95 + _tmp97) - _tmp108*_tmp89 + _tmp108*_tmp91 + _tmp16*_tmp17 + _tmp16*_tmp19 + _tmp27*_tmp33 + _tmp28*_tmp30 + _tmp28*_tmp50 - _tmp47*_tmp52 + _tmp49 + _tmp70*(_tmp55 + _tmp69) + _tmp75*(_tmp16 + _tmp24 - _tmp25 + _tmp73) - _tmp87*_tmp89 + _tmp87*_tmp91)
    _out_1_0 = r*(_tmp102*(_tmp100 - _tmp101 + _tmp115 - _tmp7*_tmp92*_tmp93 - _tmp84 + _tmp97) + _tmp109*_tmp17 + _tmp109*_tmp19 - _tmp111*_tmp30 + _tmp111*_tmp33 - _tmp111*_tmp50 - _tmp113*_tmp47 + _tmp118*_tmp89 - _tmp118*_tmp91 + _tmp120*_tmp89 - _tmp120*_tmp91 + _tmp49 + _tmp70*(_tmp115 - _tmp55) + _tmp75*(-_tmp110 - _tmp15 - _tmp73))
    _out_2_0 = -_tmp10*_tmp11*_tmp124*(_tmp23 + _tmp4) - _tmp102*_tmp129 + _tmp111*_tmp52*_tmp7 + _tmp113*_tmp28*_tmp7 + _tmp122*_tmp123 + _tmp122*_tmp18 + _tmp128*_tmp88 - _tmp128*_tmp90 + _tmp130*_tmp88 - _tmp130*_tmp90 + _tmp70*(_tmp114 - _tmp125 + _tmp63) + _tmp74*(I1_yz*_tmp71 - _tmp121 - _tmp72)
    _out_3_0 = (1/4)*_tmp107*_tmp112*_tmp34*_tmp7 + (1/4)*_tmp119*_tmp34*_tmp51*_tmp7 - _tmp123*_tmp82 - _tmp124*(-_tmp103*_tmp131 + _tmp105*_tmp131 + _tmp129 + _tmp133) + (1/2)*_tmp129*_tmp29 - _tmp129*_tmp33 + _tmp129*_tmp7*r*th1_dot*theta_r_dot - _tmp18*_tmp82
    _out_4_0 = _tmp112*_tmp134*_tmp86 + _tmp117*_tmp134*_tmp51 - _tmp124*(_tmp127 + _tmp133) - _tmp127*_tmp33 + _tmp127*_tmp50 + _tmp30*(_tmp125 + _tmp126) + _tmp74*_tmp82
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 5). Operations after CSE: 362.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_reduced_bias_rows, (_q, _eta, _p,), (5,))


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = (lc2*lc2)*m2
    _tmp1 = I2_yy + _tmp0
    _tmp2 = l1*m2
    _tmp3 = _tmp2*lc2
    _tmp15 = (lc1*lc1)*m1
    _tmp16 = (l1*l1)*m2
    _tmp17 = _tmp15 + _tmp16
    _tmp19 = lc2*m2
    _tmp22 = 1/b
    _tmp23 = 2*_tmp22
    _k0 = _tmp23 * l
    _tmp27 = (1/2)*r
    _tmp31 = _tmp2 + lc1*m1
    _tmp37 = I2_zz + _tmp0
    _k1 = -I2_xx + _tmp37
    _tmp39 = I1_zz + _tmp17
    _k2 = -I1_xx + _tmp39
    _tmp43 = I1_xx + I2_xx + 2*It_zz + _tmp37 + _tmp39
    _tmp52 = 4*_tmp22
    _tmp54 = _tmp31*l
    _tmp55 = _tmp23*_tmp54
    _tmp58 = _tmp19*l
    _tmp59 = _tmp23*_tmp58
    _k3 = _tmp23 * _tmp43
    _tmp65 = (r*r)
    _tmp66 = 1/(b*b)
    _tmp67 = 2*_tmp66
    _tmp68 = 4*_tmp66
    _tmp69 = _tmp68*(l*l)
    _tmp70 = _tmp54*_tmp68
    _tmp71 = _tmp58*_tmp68
    _k4 = I0_zz * _tmp68 + I1_xx * _tmp67 + I1_zz * _tmp67 + I2_xx * _tmp67 + I2_zz * _tmp67 + It_zz * _tmp68 + _tmp0 * _tmp67 + _tmp15 * _tmp67 + _tmp16 * _tmp67
    _k5 = _tmp69 * m1
    _k6 = _tmp69 * m2
    _k7 = _tmp69 * mt
    _tmp78 = (1/8)*_tmp65
    _k8 = 1 / 2 * _tmp1
    _k9 = I1_yy + _tmp1 + _tmp17
    return (_tmp0, _tmp1, _tmp2, _tmp3, _tmp15, _tmp16, _tmp17, _tmp19, _tmp22, _tmp23, _k0, _tmp27, _tmp31, _tmp37, _k1, _tmp39, _k2, _tmp43, _tmp52, _tmp54, _tmp55, _tmp58, _tmp59, _k3, _tmp65, _tmp66, _tmp67, _tmp68, _tmp69, _tmp70, _tmp71, _k4, _k5, _k6, _k7, _tmp78, _k8, _k9,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _tmp0, _tmp1, _tmp2, _tmp3, _tmp15, _tmp16, _tmp17, _tmp19, _tmp22, _tmp23, _k0, _tmp27, _tmp31, _tmp37, _k1, _tmp39, _k2, _tmp43, _tmp52, _tmp54, _tmp55, _tmp58, _tmp59, _k3, _tmp65, _tmp66, _tmp67, _tmp68, _tmp69, _tmp70, _tmp71, _k4, _k5, _k6, _k7, _tmp78, _k8, _k9, = _c[1]
    _tmp4 = _tmp3*math.cos(th3)
    _tmp5 = th2 + th3
    _tmp6 = math.sin(_tmp5)
    _tmp7 = I2_xy*_tmp6
    _tmp8 = math.cos(_tmp5)
    _tmp9 = I2_yz*_tmp8
    _tmp10 = _tmp7 + _tmp9
    _tmp11 = math.sin(th2)
    _tmp12 = I1_xy*_tmp11
    _tmp13 = math.cos(th2)
    _tmp14 = I1_yz*_tmp13
    _tmp18 = math.cos(th1)
    _tmp20 = _tmp19*_tmp6
    _tmp21 = _tmp18*_tmp20
    _tmp24 = _k0 * math.sin(th1)
    _tmp25 = _tmp20*_tmp24 + _tmp23*_tmp7 + _tmp23*_tmp9
    _tmp26 = _tmp21 + _tmp25
    _tmp28 = _tmp27*theta_r_dot
    _tmp29 = -_tmp21 + _tmp25
    _tmp30 = _tmp27*theta_l_dot
    _tmp32 = _tmp11*_tmp31
    _tmp33 = _tmp18*_tmp32
    _tmp34 = _tmp12*_tmp23 + _tmp14*_tmp23 + _tmp24*_tmp32
    _tmp35 = 2*th2
    _tmp36 = _tmp35 + 2*th3
    _tmp38 = _k1 * math.cos(_tmp36)
    _tmp40 = _k2 * math.cos(_tmp35)
    _tmp41 = I1_xz*math.sin(_tmp35)
    _tmp42 = I2_xz*math.sin(_tmp36)
    _tmp44 = th1 + th2
    _tmp45 = _tmp31*math.sin(_tmp44)
    _tmp46 = th1 - th2
    _tmp47 = _tmp31*math.sin(_tmp46)
    _tmp48 = _tmp5 + th1
    _tmp49 = _tmp19*math.sin(_tmp48)
    _tmp50 = _tmp5 - th1
    _tmp51 = _tmp19*math.sin(_tmp50)
    _tmp53 = math.cos(_tmp44)
    _tmp56 = math.cos(_tmp46)
    _tmp57 = math.cos(_tmp48)
    _tmp60 = math.cos(_tmp50)
    _tmp61 = _tmp3*math.cos(_tmp35 + th3)
    _tmp62 = _tmp23 * _tmp38 + _tmp23 * _tmp40 + _k3 + _tmp4 * _tmp52 + _tmp41 * _tmp52 + _tmp42 * _tmp52 + _tmp52 * _tmp61 + _tmp53 * _tmp55 + _tmp55 * _tmp56 + _tmp57 * _tmp59 + _tmp59 * _tmp60
    _tmp63 = (1/4)*theta_l_dot
    _tmp64 = r*th1_dot
    _tmp72 = _k4 + _tmp38 * _tmp67 + _tmp4 * _tmp68 + _tmp40 * _tmp67 + _tmp41 * _tmp68 + _tmp42 * _tmp68 + _tmp53 * _tmp70 + _tmp56 * _tmp70 + _tmp57 * _tmp71 + _tmp60 * _tmp71 + _tmp61 * _tmp68 + _k5 + _k6 + _k7
    _tmp73 = _tmp23*_tmp45
    _tmp74 = _tmp23*_tmp47
    _tmp75 = _tmp23*_tmp51
    _tmp76 = _tmp23*_tmp49
    _tmp77 = _tmp72 + m0 + m1 + m2 + mt
    _out_0_0 = _k8 * (th3_dot * th3_dot) - _tmp10 * th1_dot * th3_dot - _tmp26 * _tmp28 * th3_dot - _tmp28 * th2_dot * (_tmp26 + _tmp33 + _tmp34) + _tmp29 * _tmp30 * th3_dot + _tmp30 * th2_dot * (_tmp29 - _tmp33 + _tmp34) - _tmp63 * _tmp64 * (_tmp45 + _tmp47 + _tmp49 - _tmp51 + _tmp62) - _tmp63 * _tmp65 * theta_r_dot * (_tmp72 - m0 - m1 - m2 - mt) + 1 / 4 * _tmp64 * theta_r_dot * (-_tmp45 - _tmp47 - _tmp49 + _tmp51 + _tmp62) + _tmp78 * (theta_l_dot * theta_l_dot) * (_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78 * (theta_r_dot * theta_r_dot) * (-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) + 1 / 4 * (th1_dot * th1_dot) * (4 * _tmp13 * _tmp3 * _tmp8 + _tmp38 + _tmp40 + 2 * _tmp41 + 2 * _tmp42 + _tmp43) - th1_dot * th2_dot * (_tmp10 + _tmp12 + _tmp14) + 1 / 2 * (th2_dot * th2_dot) * (_k9 + 2 * _tmp4) + th2_dot * th3_dot * (_tmp1 + _tmp4)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = lc2**2*m2
    _tmp1 = I2_yy + _tmp0
    _tmp2 = l1*m2
    _tmp3 = _tmp2*lc2
    _tmp4 = _tmp3*np.cos(th3)
    _tmp5 = th2 + th3
    _tmp6 = np.sin(_tmp5)
    _tmp7 = I2_xy*_tmp6
    _tmp8 = np.cos(_tmp5)
    _tmp9 = I2_yz*_tmp8
    _tmp10 = _tmp7 + _tmp9
    _tmp11 = np.sin(th2)
    _tmp12 = I1_xy*_tmp11
    _tmp13 = np.cos(th2)
    _tmp14 = I1_yz*_tmp13
    _tmp15 = lc1**2*m1
    _tmp16 = l1**2*m2
    _tmp17 = _tmp15 + _tmp16
    _tmp18 = np.cos(th1)
    _tmp19 = lc2*m2
    _tmp20 = _tmp19*_tmp6
    _tmp21 = _tmp18*_tmp20
    _tmp22 = 1/b
    _tmp23 = 2*_tmp22
    _tmp24 = _tmp23*l*np.sin(th1)
    _tmp25 = _tmp20*_tmp24 + _tmp23*_tmp7 + _tmp23*_tmp9
    _tmp26 = _tmp21 + _tmp25
    _tmp27 = (1/2)*r
    _tmp28 = _tmp27*theta_r_dot
    _tmp29 = -_tmp21 + _tmp25
    _tmp30 = _tmp27*theta_l_dot
    _tmp31 = _tmp2 + lc1*m1
    _tmp32 = _tmp11*_tmp31
    _tmp33 = _tmp18*_tmp32
    _tmp34 = _tmp12*_tmp23 + _tmp14*_tmp23 + _tmp24*_tmp32
    _tmp35 = 2*th2
    _tmp36 = _tmp35 + 2*th3
    _tmp37 = I2_zz + _tmp0
    _tmp38 = (-I2_xx + _tmp37)*np.cos(_tmp36)
    _tmp39 = I1_zz + _tmp17
    _tmp40 = (-I1_xx + _tmp39)*np.cos(_tmp35)
    _tmp41 = I1_xz*np.sin(_tmp35)
    _tmp42 = I2_xz*np.sin(_tmp36)
    _tmp43 = I1_xx + I2_xx + 2*It_zz + _tmp37 + _tmp39
    _tmp44 = th1 + th2
    _tmp45 = _tmp31*np.sin(_tmp44)
    _tmp46 = th1 - th2
    _tmp47 = _tmp31*np.sin(_tmp46)
    _tmp48 = _tmp5 + th1
    _tmp49 = _tmp19*np.sin(_tmp48)
    _tmp50 = _tmp5 - th1
    _tmp51 = _tmp19*np.sin(_tmp50)
    _tmp52 = 4*_tmp22
    _tmp53 = np.cos(_tmp44)
    _tmp54 = _tmp31*l
    _tmp55 = _tmp23*_tmp54
    _tmp56 = np.cos(_tmp46)
    _tmp57 = np.cos(_tmp48)
    _tmp58 = _tmp19*l
    _tmp59 = _tmp23*_tmp58
    _tmp60 = np.cos(_tmp50)
    _tmp61 = _tmp3*np.cos(_tmp35 + th3)
    _tmp62 = _tmp23*_tmp38 + _tmp23*_tmp40 + _tmp23*_tmp43 + _tmp4*_tmp52 + _tmp41*_tmp52 + _tmp42*_tmp52 + _tmp52*_tmp61 + _tmp53*_tmp55 + _tmp55*_tmp56 + _tmp57*_tmp59 + _tmp59*_tmp60
    _tmp63 = (1/4)*theta_l_dot
    _tmp64 = r*th1_dot
    _tmp65 = r**2
    _tmp66 = 1/b**2
    _tmp67 = 2*_tmp66
    _tmp68 = 4*_tmp66
    _tmp69 = _tmp68*l**2
    _tmp70 = _tmp54*_tmp68
    _tmp71 = _tmp58*_tmp68
    _tmp72 = I0_zz*_tmp68 + I1_xx*_tmp67 + I1_zz*_tmp67 + I2_xx*_tmp67 + I2_zz*_tmp67 + It_zz*_tmp68 + _tmp0*_tmp67 + _tmp15*_tmp67 + _tmp16*_tmp67 + _tmp38*_tmp67 + _tmp4*_tmp68 + _tmp40*_tmp67 + _tmp41*_tmp68 + _tmp42*_tmp68 + _tmp53*_tmp70 + _tmp56*_tmp70 + _tmp57*_tmp71 + _tmp60*_tmp71 + _tmp61*_tmp68 + _tmp69*m1 + _tmp69*m2 + _tmp69*mt
    _tmp73 = _tmp23*_tmp45
    _tmp74 = _tmp23*_tmp47
    _tmp75 = _tmp23*_tmp51
    _tmp76 = _tmp23*_tmp49
    _tmp77 = _tmp72 + m0 + m1 + m2 + mt
    _tmp78 = (1/8)*_tmp65
    _out_0_0 = (1/2)*_tmp1*th3_dot**2 - _tmp10*th1_dot*th3_dot - _tmp26*_tmp28*th3_dot - _tmp28*th2_dot*(_tmp26 + _tmp33 + _tmp34) + _tmp29*_tmp30*th3_dot + _tmp30*th2_dot*(_tmp29 - _tmp33 + _tmp34) - _tmp63*_tmp64*(_tmp45 + _tmp47 + _tmp49 - _tmp51 + _tmp62) - _tmp63*_tmp65*theta_r_dot*(_tmp72 - m0 - m1 - m2 - mt) + (1/4)*_tmp64*theta_r_dot*(-_tmp45 - _tmp47 - _tmp49 + _tmp51 + _tmp62) + _tmp78*theta_l_dot**2*(_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78*theta_r_dot**2*(-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) + (1/4)*th1_dot**2*(4*_tmp13*_tmp3*_tmp8 + _tmp38 + _tmp40 + 2*_tmp41 + 2*_tmp42 + _tmp43) - th1_dot*th2_dot*(_tmp10 + _tmp12 + _tmp14) + (1/2)*th2_dot**2*(I1_yy + _tmp1 + _tmp17 + 2*_tmp4) + th2_dot*th3_dot*(_tmp1 + _tmp4)
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 270.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
    return _batched(_kinetic_energy_rows, (_q, _eta, _p,), ())


def _forward_dynamics_constants(_p):
    """The terms of forward_dynamics that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp0 = (lc2*lc2)*m2
    _tmp37 = (l*l)
    _tmp38 = _tmp37*m0
    _tmp50 = 1/b
    _tmp51 = _tmp50*r
    _k0 = _tmp50 * r
    _tmp55 = (r*r)
    _tmp56 = 1/(b*b)
    _tmp57 = _tmp55*_tmp56
    _tmp78 = (1/2)*r
    _tmp80 = _tmp51*l
    _tmp87 = _tmp38*_tmp56
    _tmp88 = _tmp37*_tmp56
    _tmp89 = _tmp88*m1
    _tmp90 = _tmp88*m2
    _tmp91 = _tmp88*mt
    _tmp92 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt
    _cr0 = lc2*m2
    _k1 = l1 * l1 * m2
    _k2 = lc1 * lc1 * m1
    _cr1 = I2_yy + _tmp0
    _cr2 = I2_zz + _tmp0
    _k3 = -_cr2
    _k4 = l1 * m2
    _k5 = lc1 * m1
    _k6 = I1_yy + _cr1
    _k7 = l * m0
    _k8 = _tmp55 * (_tmp87 + _tmp89 + _tmp90 + _tmp91 + _tmp92)
    _k9 = _tmp55 * (-_tmp87 - _tmp89 - _tmp90 - _tmp91 + _tmp92)
    _k10 = _tmp57 * l
    _k11 = 1 / 2 * _tmp50 * _tmp55
    _k12 = -2 * _tmp51
    return (_tmp0, _tmp37, _tmp38, _tmp50, _tmp51, _k0, _tmp55, _tmp56, _tmp57, _tmp78, _tmp80, _tmp87, _tmp88, _tmp89, _tmp90, _tmp91, _tmp92, _cr0, _k1, _k2, _cr1, _cr2, _k3, _k4, _k5, _k6, _k7, _k8, _k9, _k10, _k11, _k12,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _tmp0, _tmp37, _tmp38, _tmp50, _tmp51, _k0, _tmp55, _tmp56, _tmp57, _tmp78, _tmp80, _tmp87, _tmp88, _tmp89, _tmp90, _tmp91, _tmp92, _cr0, _k1, _k2, _cr1, _cr2, _k3, _k4, _k5, _k6, _k7, _k8, _k9, _k10, _k11, _k12, = _c[1]
    _tmp1 = math.cos(th3)
    _tmp3 = math.sin(th3)
    _tmp5 = I2_xz*_tmp3
    _tmp6 = I2_xx*_tmp1 - _tmp5
    _tmp7 = I2_xz*_tmp1
    _tmp9 = I2_xy*_tmp1 - I2_yz*_tmp3
    _tmp11 = I2_xy*_tmp3 + I2_yz*_tmp1
    _tmp12 = math.cos(th2)
    _tmp13 = math.sin(th2)
    _tmp25 = math.cos(th1)
    _tmp27 = math.sin(th1)
    _tmp40 = math.cos(phi)
    _tmp41 = math.sin(phi)
    _tmp52 = _k0 * theta_r_dot - _tmp51 * theta_l_dot
    _tmp53 = (theta_l_dot*theta_l_dot)
    _tmp54 = (theta_r_dot*theta_r_dot)
    _tmp62 = (th2_dot*th2_dot)
    _tmp79 = _tmp40*_tmp78
    _tmp81 = _tmp41*_tmp80
    _tmp82 = _tmp41*_tmp78
    _tmp83 = _tmp40*_tmp80
    _tmp2 = _cr0*_tmp1
    _tmp4 = _cr0*_tmp3
    _tmp10 = 2 * _tmp2 * l1 + _k1 + _k2
    _tmp8 = _k3 * _tmp3 + _tmp7
    _cr3 = _tmp2 + _k4 + _k5
    _tmp14 = _cr3*_tmp12 - _tmp13*_tmp4
    _tmp18 = _cr3*_tmp13 + _tmp12*_tmp4
    _cr5 = I1_xx + _tmp1*_tmp6 - _tmp3*_tmp8
    _cr6 = I1_xy + _tmp9
    _cr7 = I1_xz + _tmp1*_tmp8 + _tmp3*_tmp6 - _tmp4*l1
    _tmp19 = _cr7*_tmp13
    _cr8 = _k6 + _tmp10
    _cr9 = I1_yz + _tmp11
    _tmp24 = _cr6*_tmp13 + _cr9*_tmp12
    _cr10 = I1_zz + _tmp1*(_cr2*_tmp1 + _tmp5) + _tmp10 + _tmp3*(I2_xx*_tmp3 + _tmp7)
    _tmp26 = _tmp14*_tmp25
    _tmp28 = _tmp14*_tmp27
    _cr18 = It_zz + _tmp12*(_cr10*_tmp12 + _tmp19) + _tmp13*(_cr5*_tmp13 + _cr7*_tmp12)
    _cr19 = _tmp26 - _k7
    _tmp85 = _cr19*_tmp80
    _tmp84 = _tmp28*_tmp78
    _tmp86 = -_tmp84 - _tmp85
    _tmp95 = _tmp51*(-_tmp84 + _tmp85)
    _cr27 = I0_zz + _cr18 + _tmp38
    _tmp93 = _cr27*_tmp57
    _tmp94 = _k8 + _tmp93
    _tmp96 = _tmp50 * _tmp86 * r + _k9 - _tmp93 - _tmp95
    _cr39 = _cr1 + _tmp2*l1
    _cr41 = _tmp12*_tmp4 + _tmp13*_tmp2
    _cr45 = _tmp11*_tmp12 + _tmp13*_tmp9
    _cr46 = _cr41*_tmp25
    _tmp102 = _cr46*_tmp78
    _cr47 = _cr41*_tmp27
    _tmp103 = _cr45*_tmp51 + _cr47*_tmp80
    _tmp104 = -_tmp102 + _tmp103
    _tmp107 = -_tmp102 - _tmp103
    _cr55 = _tmp18*_tmp25
    _tmp99 = _cr55*_tmp78
    _cr56 = _tmp18*_tmp27
    _tmp100 = _cr56*_tmp80 + _tmp24*_tmp51
    _tmp101 = _tmp100 - _tmp99
    _tmp106 = -_tmp100 - _tmp99
    _tmp97 = _cr18*_tmp51 + _tmp26*_tmp80
    _tmp98 = -1/2*_tmp28*r - _tmp97
    _tmp105 = -_tmp28*_tmp78 + _tmp97
    _ne1 = _k10 * (-_tmp53 - _tmp54 + 2 * theta_l_dot * theta_r_dot)
    _ne2 = _k11 * (-_tmp53 + _tmp54)
    _ne3 = m0*(_ne1 + (_tmp52*_tmp52)*l)
    _ne4 = _ne2*m0
    _ne7 = -_ne4*l
    _ne8 = _tmp52 + th1_dot
    _tmp58 = _ne8*_tmp13
    _tmp59 = _ne8*_tmp12
    _ne9 = _ne1*_tmp25 + _ne2*_tmp27
    _ne10 = -_ne1*_tmp27 + _ne2*_tmp25
    _ne11 = _ne9*mt
    _ne12 = _ne10*mt
    _tmp63 = _tmp58*lc1
    _tmp67 = _tmp58*l1
    _tmp61 = (_tmp59*_tmp59)
    _tmp64 = I1_xy*_tmp58 - I1_yy*th2_dot + I1_yz*_tmp59
    _tmp65 = I1_xz*_tmp58 - I1_yz*th2_dot + I1_zz*_tmp59
    _tmp66 = I1_xx*_tmp58 - I1_xy*th2_dot + I1_xz*_tmp59
    _tmp68 = _tmp1*_tmp58 + _tmp3*_tmp59
    _tmp69 = _tmp1*_tmp59 - _tmp3*_tmp58
    _ne16 = _tmp59*th2_dot
    _ne17 = -_tmp58*th2_dot
    _ne18 = _ne9*_tmp12 + _tmp13*g
    _ne19 = -_ne9*_tmp13 + _tmp12*g
    _ne20 = m1*(_ne18 - _tmp61*lc1 - _tmp62*lc1)
    _ne21 = m1*(_ne10 + _ne17*lc1 - _tmp63*th2_dot)
    _ne22 = m1*(_ne19 + _tmp59*_tmp63)
    _ne23 = I1_xx*_ne16 + I1_xz*_ne17 - _tmp59*_tmp64 - _tmp65*th2_dot
    _ne24 = I1_xy*_ne16 + I1_yz*_ne17 - _ne22*lc1 - _tmp58*_tmp65 + _tmp59*_tmp66
    _ne25 = I1_xz*_ne16 + I1_zz*_ne17 + _ne21*lc1 + _tmp58*_tmp64 + _tmp66*th2_dot
    _ne26 = _ne18 - _tmp61*l1 - _tmp62*l1
    _ne27 = _ne10 + _ne17*l1 - _tmp67*th2_dot
    _ne28 = _ne19 + _tmp59*_tmp67
    _tmp70 = _tmp68*lc2
    _ne30 = -th2_dot - th3_dot
    _tmp71 = I2_xz*_tmp68 + I2_yz*_ne30 + I2_zz*_tmp69
    _tmp72 = I2_xy*_tmp68 + I2_yy*_ne30 + I2_yz*_tmp69
    _tmp73 = I2_xx*_tmp68 + I2_xy*_ne30 + I2_xz*_tmp69
    _ne32 = _ne16*_tmp1 + _ne17*_tmp3 + _tmp69*th3_dot
    _ne33 = -_ne16*_tmp3 + _ne17*_tmp1 - _tmp68*th3_dot
    _ne34 = _ne26*_tmp1 + _ne28*_tmp3
    _ne35 = -_ne26*_tmp3 + _ne28*_tmp1
    _ne36 = m2*(-(_ne30*_ne30)*lc2 + _ne34 - (_tmp69*_tmp69)*lc2)
    _ne37 = m2*(_ne27 + _ne30*_tmp70 + _ne33*lc2)
    _ne38 = m2*(_ne35 + _tmp69*_tmp70)
    _tmp74 = _ne36*_tmp3 + _ne38*_tmp1
    _ne39 = I2_xx*_ne32 + I2_xz*_ne33 + _ne30*_tmp71 - _tmp69*_tmp72
    _ne40 = I2_xy*_ne32 + I2_yz*_ne33 - _ne38*lc2 - _tmp68*_tmp71 + _tmp69*_tmp73
    _ne41 = I2_xz*_ne32 + I2_zz*_ne33 - _ne30*_tmp73 + _ne37*lc2 + _tmp68*_tmp72
    _ne42 = _ne20 + _ne36*_tmp1 - _ne38*_tmp3
    _ne43 = _ne21 + _ne37
    _ne44 = _ne22 + _tmp74
    _tmp75 = _ne42*_tmp12 - _ne44*_tmp13
    _ne45 = _ne23 + _ne39*_tmp1 - _ne41*_tmp3
    _ne46 = _ne24 + _ne40 - _tmp74*l1
    _ne47 = _ne25 + _ne37*l1 + _ne39*_tmp3 + _ne41*_tmp1
    _ne48 = _ne11 + _tmp75
    _ne49 = _ne12 + _ne43
    _tmp76 = _ne48*_tmp25 - _ne49*_tmp27
    _tmp77 = _ne48*_tmp27 + _ne49*_tmp25
    _ne53 = _ne45*_tmp13 + _ne47*_tmp12
    _ne54 = _ne3 + _tmp76
    _ne55 = _ne4 + _tmp77
    _ne59 = _ne53 + _ne7
    _tmp110 = _ne55*_tmp80 + _ne59*_tmp51
    _qdot_0_0 = theta_l_dot*(_tmp79 + _tmp81) + theta_r_dot*(_tmp79 - _tmp81)
    _qdot_1_0 = theta_l_dot*(_tmp82 - _tmp83) + theta_r_dot*(_tmp82 + _tmp83)
    _Mr_0_0 = _k12 * _tmp86 + _tmp94
    _Mr_1_1 = _tmp94 + 2*_tmp95
    _Mr_2_3 = -_tmp24
    _Mr_2_4 = -_cr45
    _Mr_3_2 = -_tmp24
    _Mr_4_2 = -_cr45
    _Vr_0_0 = (1/2)*_ne54*r - _tmp110
    _Vr_1_0 = _ne54*_tmp78 + _tmp110
    _Vr_3_0 = -_ne46
    _Vr_4_0 = -_ne40
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _ne53
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _rhs_4_0 = _tau[4] - _Vr_4_0
    _id0 = 1/_Mr_0_0
    _l1_0 = _tmp96*_id0
    _l2_0 = _tmp98*_id0
    _l3_0 = _tmp101*_id0
    _l4_0 = _tmp104*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp96
    _id1 = 1/_d1
    _w2_1 = _tmp105 - _l2_0*_tmp96
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp106 - _l3_0*_tmp96
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp107 - _l4_0*_tmp96
    _l4_1 = _w4_1*_id1
    _d2 = _cr18 - _l2_0*_tmp98 - _l2_1*_w2_1
    _id2 = 1/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp98 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _Mr_4_2 - _l4_0*_tmp98 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _d3 = _cr8 - _l3_0*_tmp101 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1/_d3
    _w4_3 = _cr39 - _l4_0*_tmp101 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _d4 = _cr1 - _l4_0*_tmp104 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1/_d4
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
    _tmp0 = lc2**2*m2
    _tmp1 = np.cos(th3)
    _tmp3 = np.sin(th3)
    _tmp5 = I2_xz*_tmp3
    _tmp6 = I2_xx*_tmp1 - _tmp5
    _tmp7 = I2_xz*_tmp1
    _tmp9 = I2_xy*_tmp1 - I2_yz*_tmp3
    _tmp11 = I2_xy*_tmp3 + I2_yz*_tmp1
    _tmp12 = np.cos(th2)
    _tmp13 = np.sin(th2)
    _tmp25 = np.cos(th1)
    _tmp27 = np.sin(th1)
    _tmp37 = l**2
    _tmp38 = _tmp37*m0
    _tmp40 = np.cos(phi)
    _tmp41 = np.sin(phi)
    _tmp50 = 1/b
    _tmp51 = _tmp50*r
    _tmp52 = _tmp50*r*theta_r_dot - _tmp51*theta_l_dot
    _tmp53 = theta_l_dot**2
    _tmp54 = theta_r_dot**2
    _tmp55 = r**2
    _tmp56 = 1/b**2
    _tmp57 = _tmp55*_tmp56
    _tmp62 = th2_dot**2
    _tmp78 = (1/2)*r
    _tmp79 = _tmp40*_tmp78
    _tmp80 = _tmp51*l
    _tmp81 = _tmp41*_tmp80
    _tmp82 = _tmp41*_tmp78
    _tmp83 = _tmp40*_tmp80
    _tmp87 = _tmp38*_tmp56
    _tmp88 = _tmp37*_tmp56
    _tmp89 = _tmp88*m1
    _tmp90 = _tmp88*m2
    _tmp91 = _tmp88*mt
    _tmp92 = (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt
    _cr0 = lc2*m2
    _tmp2 = _cr0*_tmp1
    _tmp4 = _cr0*_tmp3
    _tmp10 = 2*_tmp2*l1 + l1**2*m2 + lc1**2*m1
    _cr1 = I2_yy + _tmp0
    _cr2 = I2_zz + _tmp0
    _tmp8 = -_cr2*_tmp3 + _tmp7
    _cr3 = _tmp2 + l1*m2 + lc1*m1
    _tmp14 = _cr3*_tmp12 - _tmp13*_tmp4
    _tmp18 = _cr3*_tmp13 + _tmp12*_tmp4
    _cr5 = I1_xx + _tmp1*_tmp6 - _tmp3*_tmp8
    _cr6 = I1_xy + _tmp9
    _cr7 = I1_xz + _tmp1*_tmp8 + _tmp3*_tmp6 - _tmp4*l1
    _tmp19 = _cr7*_tmp13
    _cr8 = I1_yy + _cr1 + _tmp10
    _cr9 = I1_yz + _tmp11
    _tmp24 = _cr6*_tmp13 + _cr9*_tmp12
    _cr10 = I1_zz + _tmp1*(_cr2*_tmp1 + _tmp5) + _tmp10 + _tmp3*(I2_xx*_tmp3 + _tmp7)
    _tmp26 = _tmp14*_tmp25
    _tmp28 = _tmp14*_tmp27
    _cr18 = It_zz + _tmp12*(_cr10*_tmp12 + _tmp19) + _tmp13*(_cr5*_tmp13 + _cr7*_tmp12)
    _cr19 = _tmp26 - l*m0
    _tmp85 = _cr19*_tmp80
    _tmp84 = _tmp28*_tmp78
    _tmp86 = -_tmp84 - _tmp85
    _tmp95 = _tmp51*(-_tmp84 + _tmp85)
    _cr27 = I0_zz + _cr18 + _tmp38
    _tmp93 = _cr27*_tmp57
    _tmp94 = _tmp55*(_tmp87 + _tmp89 + _tmp90 + _tmp91 + _tmp92) + _tmp93
    _tmp96 = _tmp50*_tmp86*r + _tmp55*(-_tmp87 - _tmp89 - _tmp90 - _tmp91 + _tmp92) - _tmp93 - _tmp95
    _cr39 = _cr1 + _tmp2*l1
    _cr41 = _tmp12*_tmp4 + _tmp13*_tmp2
    _cr45 = _tmp11*_tmp12 + _tmp13*_tmp9
    _cr46 = _cr41*_tmp25
    _tmp102 = _cr46*_tmp78
    _cr47 = _cr41*_tmp27
    _tmp103 = _cr45*_tmp51 + _cr47*_tmp80
    _tmp104 = -_tmp102 + _tmp103
    _tmp107 = -_tmp102 - _tmp103
    _cr55 = _tmp18*_tmp25
    _tmp99 = _cr55*_tmp78
    _cr56 = _tmp18*_tmp27
    _tmp100 = _cr56*_tmp80 + _tmp24*_tmp51
    _tmp101 = _tmp100 - _tmp99
    _tmp106 = -_tmp100 - _tmp99
    _tmp97 = _cr18*_tmp51 + _tmp26*_tmp80
    _tmp98 = -1/2*_tmp28*r - _tmp97
    _tmp105 = -_tmp28*_tmp78 + _tmp97
    _ne1 = _tmp57*l*(-_tmp53 - _tmp54 + 2*theta_l_dot*theta_r_dot)
    _ne2 = (1/2)*_tmp50*_tmp55*(-_tmp53 + _tmp54)
    _ne3 = m0*(_ne1 + _tmp52**2*l)
    _ne4 = _ne2*m0
    _ne7 = -_ne4*l
    _ne8 = _tmp52 + th1_dot
    _tmp58 = _ne8*_tmp13
    _tmp59 = _ne8*_tmp12
    _ne9 = _ne1*_tmp25 + _ne2*_tmp27
    _ne10 = -_ne1*_tmp27 + _ne2*_tmp25
    _ne11 = _ne9*mt
    _ne12 = _ne10*mt
    _tmp63 = _tmp58*lc1
    _tmp67 = _tmp58*l1
    _tmp61 = _tmp59**2
    _tmp64 = I1_xy*_tmp58 - I1_yy*th2_dot + I1_yz*_tmp59
    _tmp65 = I1_xz*_tmp58 - I1_yz*th2_dot + I1_zz*_tmp59
    _tmp66 = I1_xx*_tmp58 - I1_xy*th2_dot + I1_xz*_tmp59
    _tmp68 = _tmp1*_tmp58 + _tmp3*_tmp59
    _tmp69 = _tmp1*_tmp59 - _tmp3*_tmp58
    _ne16 = _tmp59*th2_dot
    _ne17 = -_tmp58*th2_dot
    _ne18 = _ne9*_tmp12 + _tmp13*g
    _ne19 = -_ne9*_tmp13 + _tmp12*g
    _ne20 = m1*(_ne18 - _tmp61*lc1 - _tmp62*lc1)
    _ne21 = m1*(_ne10 + _ne17*lc1 - _tmp63*th2_dot)
    _ne22 = m1*(_ne19 + _tmp59*_tmp63)
    _ne23 = I1_xx*_ne16 + I1_xz*_ne17 - _tmp59*_tmp64 - _tmp65*th2_dot
    _ne24 = I1_xy*_ne16 + I1_yz*_ne17 - _ne22*lc1 - _tmp58*_tmp65 + _tmp59*_tmp66
    _ne25 = I1_xz*_ne16 + I1_zz*_ne17 + _ne21*lc1 + _tmp58*_tmp64 + _tmp66*th2_dot
    _ne26 = _ne18 - _tmp61*l1 - _tmp62*l1
    _ne27 = _ne10 + _ne17*l1 - _tmp67*th2_dot
    _ne28 = _ne19 + _tmp59*_tmp67
    _tmp70 = _tmp68*lc2
    _ne30 = -th2_dot - th3_dot
    _tmp71 = I2_xz*_tmp68 + I2_yz*_ne30 + I2_zz*_tmp69
    _tmp72 = I2_xy*_tmp68 + I2_yy*_ne30 + I2_yz*_tmp69
    _tmp73 = I2_xx*_tmp68 + I2_xy*_ne30 + I2_xz*_tmp69
    _ne32 = _ne16*_tmp1 + _ne17*_tmp3 + _tmp69*th3_dot
    _ne33 = -_ne16*_tmp3 + _ne17*_tmp1 - _tmp68*th3_dot
    _ne34 = _ne26*_tmp1 + _ne28*_tmp3
    _ne35 = -_ne26*_tmp3 + _ne28*_tmp1
    _ne36 = m2*(-_ne30**2*lc2 + _ne34 - _tmp69**2*lc2)
    _ne37 = m2*(_ne27 + _ne30*_tmp70 + _ne33*lc2)
    _ne38 = m2*(_ne35 + _tmp69*_tmp70)
    _tmp74 = _ne36*_tmp3 + _ne38*_tmp1
    _ne39 = I2_xx*_ne32 + I2_xz*_ne33 + _ne30*_tmp71 - _tmp69*_tmp72
    _ne40 = I2_xy*_ne32 + I2_yz*_ne33 - _ne38*lc2 - _tmp68*_tmp71 + _tmp69*_tmp73
    _ne41 = I2_xz*_ne32 + I2_zz*_ne33 - _ne30*_tmp73 + _ne37*lc2 + _tmp68*_tmp72
    _ne42 = _ne20 + _ne36*_tmp1 - _ne38*_tmp3
    _ne43 = _ne21 + _ne37
    _ne44 = _ne22 + _tmp74
    _tmp75 = _ne42*_tmp12 - _ne44*_tmp13
    _ne45 = _ne23 + _ne39*_tmp1 - _ne41*_tmp3
    _ne46 = _ne24 + _ne40 - _tmp74*l1
    _ne47 = _ne25 + _ne37*l1 + _ne39*_tmp3 + _ne41*_tmp1
    _ne48 = _ne11 + _tmp75
    _ne49 = _ne12 + _ne43
    _tmp76 = _ne48*_tmp25 - _ne49*_tmp27
    _tmp77 = _ne48*_tmp27 + _ne49*_tmp25
    _ne53 = _ne45*_tmp13 + _ne47*_tmp12
    _ne54 = _ne3 + _tmp76
    _ne55 = _ne4 + _tmp77
    _ne59 = _ne53 + _ne7
    _tmp110 = _ne55*_tmp80 + _ne59*_tmp51
    _qdot_0_0 = theta_l_dot*(_tmp79 + _tmp81) + theta_r_dot*(_tmp79 - _tmp81)
    _qdot_1_0 = theta_l_dot*(_tmp82 - _tmp83) + theta_r_dot*(_tmp82 + _tmp83)
    _Mr_0_0 = -2*_tmp51*_tmp86 + _tmp94
    _Mr_1_1 = _tmp94 + 2*_tmp95
    _Mr_2_3 = -_tmp24
    _Mr_2_4 = -_cr45
    _Mr_3_2 = -_tmp24
    _Mr_4_2 = -_cr45
    _Vr_0_0 = (1/2)*_ne54*r - _tmp110
    _Vr_1_0 = _ne54*_tmp78 + _tmp110
    _Vr_3_0 = -_ne46
    _Vr_4_0 = -_ne40
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _rhs_2_0 = _tau[2] - _ne53
    _rhs_3_0 = _tau[3] - _Vr_3_0
    _rhs_4_0 = _tau[4] - _Vr_4_0
    _id0 = 1/_Mr_0_0
    _l1_0 = _tmp96*_id0
    _l2_0 = _tmp98*_id0
    _l3_0 = _tmp101*_id0
    _l4_0 = _tmp104*_id0
    _d1 = _Mr_1_1 - _l1_0*_tmp96
    _id1 = 1/_d1
    _w2_1 = _tmp105 - _l2_0*_tmp96
    _l2_1 = _w2_1*_id1
    _w3_1 = _tmp106 - _l3_0*_tmp96
    _l3_1 = _w3_1*_id1
    _w4_1 = _tmp107 - _l4_0*_tmp96
    _l4_1 = _w4_1*_id1
    _d2 = _cr18 - _l2_0*_tmp98 - _l2_1*_w2_1
    _id2 = 1/_d2
    _w3_2 = _Mr_3_2 - _l3_0*_tmp98 - _l3_1*_w2_1
    _l3_2 = _w3_2*_id2
    _w4_2 = _Mr_4_2 - _l4_0*_tmp98 - _l4_1*_w2_1
    _l4_2 = _w4_2*_id2
    _d3 = _cr8 - _l3_0*_tmp101 - _l3_1*_w3_1 - _l3_2*_w3_2
    _id3 = 1/_d3
    _w4_3 = _cr39 - _l4_0*_tmp101 - _l4_1*_w3_1 - _l4_2*_w3_2
    _l4_3 = _w4_3*_id3
    _d4 = _cr1 - _l4_0*_tmp104 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3
    _id4 = 1/_d4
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


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 11). Operations after CSE: 429.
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
            return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (11,))[0]
        if _pb != _pk[2]:  # the constants now hold this parameter vector
            _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
            _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
        return _array(_res, _float)
    return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (11,))


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp2 = l1*m2
    _tmp3 = _tmp2 + lc1*m1
    _tmp6 = (r*r)
    _tmp7 = 1/b
    _tmp8 = _tmp6*_tmp7
    _tmp12 = lc2*m2
    _tmp16 = 1/(b*b)
    _tmp17 = (1/2)*I1_xx
    _tmp18 = (1/2)*I1_zz
    _tmp19 = (1/2)*I2_xx
    _tmp20 = (1/2)*I2_zz
    _tmp21 = _tmp16*(l*l)
    _tmp22 = (lc1*lc1)*m1
    _tmp23 = (1/2)*_tmp22
    _tmp24 = (l1*l1)*m2
    _tmp25 = (1/2)*_tmp24
    _tmp26 = (lc2*lc2)*m2
    _tmp27 = (1/2)*_tmp26
    _tmp28 = I0_zz*_tmp16 + It_zz*_tmp16 + _tmp16*_tmp17 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp20 + _tmp16*_tmp23 + _tmp16*_tmp25 + _tmp16*_tmp27 + _tmp21*m1 + _tmp21*m2 + _tmp21*mt
    _tmp29 = -I2_xx + I2_zz + _tmp26
    _k0 = 1 / 2 * _tmp29
    _tmp34 = _tmp16*_tmp6
    _tmp35 = _tmp22 + _tmp24
    _tmp36 = -I1_xx + I1_zz + _tmp35
    _k1 = 1 / 2 * _tmp36
    _tmp45 = 2*l
    _tmp46 = _tmp34*_tmp45
    _tmp48 = _tmp2*lc2
    _k2 = _tmp6 * (_tmp28 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp52 = -_tmp29
    _tmp53 = -_tmp36
    _k3 = 1 / 2 * _tmp16
    _k4 = _tmp6 * (-_tmp28 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp55 = (1/2)*r
    _tmp58 = It_zz + _tmp17 + _tmp18 + _tmp19 + _tmp20 + _tmp23 + _tmp25 + _tmp27
    _tmp59 = _tmp7*r
    _tmp60 = _tmp59*l
    _k5 = _tmp58 * _tmp59
    _tmp89 = I2_yy + _tmp26
    _tmp91 = 2*_tmp7
    _tmp93 = _tmp45*_tmp7
    _k6 = -I2_yz
    _k7 = _tmp45 * (m1 + m2 + mt)
    _k8 = -I1_yz
    _tmp138 = 4*_tmp7
    _tmp140 = _tmp12*_tmp93
    _tmp162 = _tmp3*_tmp93
    _tmp190 = _tmp3*l
    _tmp191 = _tmp12*l
    _tmp193 = (1/4)*_tmp8
    _k9 = I1_yy + _tmp35
    return (_tmp2, _tmp3, _tmp6, _tmp7, _tmp8, _tmp12, _tmp16, _tmp17, _tmp18, _tmp19, _tmp20, _tmp21, _tmp22, _tmp23, _tmp24, _tmp25, _tmp26, _tmp27, _tmp28, _tmp29, _k0, _tmp34, _tmp35, _tmp36, _k1, _tmp45, _tmp46, _tmp48, _k2, _tmp52, _tmp53, _k3, _k4, _tmp55, _tmp58, _tmp59, _tmp60, _k5, _tmp89, _tmp91, _tmp93, _k6, _k7, _k8, _tmp138, _tmp140, _tmp162, _tmp190, _tmp191, _tmp193, _k9,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp2, _tmp3, _tmp6, _tmp7, _tmp8, _tmp12, _tmp16, _tmp17, _tmp18, _tmp19, _tmp20, _tmp21, _tmp22, _tmp23, _tmp24, _tmp25, _tmp26, _tmp27, _tmp28, _tmp29, _k0, _tmp34, _tmp35, _tmp36, _k1, _tmp45, _tmp46, _tmp48, _k2, _tmp52, _tmp53, _k3, _k4, _tmp55, _tmp58, _tmp59, _tmp60, _k5, _tmp89, _tmp91, _tmp93, _k6, _k7, _k8, _tmp138, _tmp140, _tmp162, _tmp190, _tmp191, _tmp193, _k9, = _c[1]
    _tmp0 = math.sin(th1)
    _tmp1 = math.cos(th2)
    _tmp4 = _tmp1*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp9 = _tmp5*_tmp8
    _tmp10 = th2 + th3
    _tmp11 = math.cos(_tmp10)
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp0*_tmp13
    _tmp15 = _tmp14*_tmp8
    _tmp30 = 2*th2
    _tmp31 = _tmp30 + 2*th3
    _tmp32 = math.cos(_tmp31)
    _tmp33 = _k0 * _tmp32
    _tmp37 = math.cos(_tmp30)
    _tmp38 = _k1 * _tmp37
    _tmp39 = math.sin(_tmp30)
    _tmp40 = I1_xz*_tmp39
    _tmp41 = math.sin(_tmp31)
    _tmp42 = I2_xz*_tmp41
    _tmp43 = math.cos(th1)
    _tmp44 = _tmp4*_tmp43
    _tmp47 = _tmp13*_tmp43
    _tmp49 = 2*_tmp1*_tmp11*_tmp48
    _tmp50 = _tmp34*_tmp40 + _tmp34*_tmp42 + _tmp34*_tmp49 + _tmp44*_tmp46 + _tmp46*_tmp47
    _tmp51 = _tmp33 * _tmp34 + _tmp34 * _tmp38 + _tmp50 + _k2
    _tmp54 = _k3 * _tmp32 * _tmp52 * _tmp6 + _k3 * _tmp37 * _tmp53 * _tmp6 - _tmp50 + _k4
    _tmp56 = _tmp5*_tmp55
    _tmp57 = _tmp14*_tmp55
    _tmp61 = _tmp40 * _tmp59 + _tmp42 * _tmp59 + _tmp44 * _tmp60 + _tmp47 * _tmp60 + _tmp49 * _tmp59 + _k5
    _tmp62 = (1/2)*_tmp32*_tmp52*_tmp7*r + (1/2)*_tmp37*_tmp53*_tmp7*r - _tmp56 - _tmp57 - _tmp61
    _tmp63 = math.sin(th2)
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp43*_tmp55
    _tmp66 = _tmp64*_tmp65
    _tmp67 = math.sin(_tmp10)
    _tmp68 = _tmp12*_tmp67
    _tmp69 = _tmp65*_tmp68
    _tmp70 = I2_xy*_tmp67
    _tmp71 = I2_yz*_tmp11
    _tmp72 = _tmp0*_tmp68
    _tmp73 = _tmp59*_tmp70 + _tmp59*_tmp71 + _tmp60*_tmp72
    _tmp74 = -_tmp69 + _tmp73
    _tmp75 = I1_xy*_tmp63
    _tmp76 = I1_yz*_tmp1
    _tmp77 = _tmp0*_tmp64
    _tmp78 = _tmp59*_tmp75 + _tmp59*_tmp76 + _tmp60*_tmp77
    _tmp79 = -_tmp66 + _tmp74 + _tmp78
    _tmp80 = _tmp33*_tmp59 + _tmp38*_tmp59 - _tmp56 - _tmp57 + _tmp61
    _tmp81 = _tmp69 + _tmp73
    _tmp82 = -_tmp66 - _tmp78 - _tmp81
    _tmp83 = -_tmp81
    _tmp84 = _tmp48*math.cos(th3)
    _tmp85 = _tmp30 + th3
    _tmp86 = _tmp70 + _tmp71
    _tmp87 = -_tmp75 - _tmp76 - _tmp86
    _tmp88 = -_tmp86
    _tmp90 = _tmp84 + _tmp89
    _tmp92 = I2_xy*_tmp11
    _tmp94 = _tmp14*_tmp93
    _tmp95 = _k6 * _tmp67 * _tmp91 + _tmp91 * _tmp92 + _tmp94
    _tmp96 = -_tmp47 + _tmp95
    _tmp97 = th2_dot*th3_dot
    _tmp98 = (th3_dot*th3_dot)
    _tmp99 = (1/2)*_tmp98
    _tmp100 = _tmp5*_tmp93
    _tmp101 = _tmp44 + _tmp47
    _tmp102 = -_tmp100 + _tmp101 - _tmp94
    _tmp103 = -_tmp102
    _tmp104 = (1/2)*(th1_dot*th1_dot)
    _tmp105 = _tmp59*th1_dot
    _tmp106 = _tmp105*theta_l_dot
    _tmp107 = th1 - th2
    _tmp108 = _tmp3*math.cos(_tmp107)
    _tmp109 = _tmp10 - th1
    _tmp110 = _tmp12*math.cos(_tmp109)
    _tmp111 = _tmp108 + _tmp110
    _tmp112 = th1 + th2
    _tmp113 = _tmp3*math.cos(_tmp112)
    _tmp114 = _tmp10 + th1
    _tmp115 = _tmp12*math.cos(_tmp114)
    _tmp116 = _tmp113 + _tmp115
    _tmp117 = _tmp34 * (_tmp111 + _tmp116 + _k7)
    _tmp118 = theta_l_dot*theta_r_dot
    _tmp119 = (1/2)*_tmp117*_tmp118
    _tmp120 = _tmp105*theta_r_dot
    _tmp121 = (theta_r_dot*theta_r_dot)
    _tmp122 = (1/2)*_tmp121
    _tmp123 = _tmp1*_tmp48*_tmp67
    _tmp124 = _tmp123*_tmp91
    _tmp125 = _tmp29*_tmp41
    _tmp126 = _tmp125*_tmp7
    _tmp127 = I2_xz*_tmp32
    _tmp128 = 2*_tmp127
    _tmp129 = _tmp128*_tmp7
    _tmp130 = _tmp43*_tmp93
    _tmp131 = _tmp130*_tmp68
    _tmp132 = _tmp126 - _tmp129 + _tmp131 + _tmp72
    _tmp133 = th1_dot*th3_dot
    _tmp134 = I1_xy*_tmp1
    _tmp135 = _k8 * _tmp63 * _tmp91 + _tmp134 * _tmp91
    _tmp136 = (th2_dot*th2_dot)
    _tmp137 = (1/2)*_tmp136
    _tmp139 = math.sin(_tmp114)
    _tmp141 = math.sin(_tmp109)
    _tmp142 = 2*_tmp126 - _tmp127*_tmp138 + _tmp139*_tmp140 + _tmp140*_tmp141
    _tmp143 = -_tmp115 + _tmp142
    _tmp144 = _tmp48*math.sin(th3)
    _tmp145 = _tmp48*math.sin(_tmp85)
    _tmp146 = _tmp145*_tmp91
    _tmp147 = _tmp144*_tmp91 + _tmp146
    _tmp148 = _tmp110 + _tmp143 + _tmp147
    _tmp149 = _tmp148*th3_dot
    _tmp150 = _tmp59*theta_l_dot
    _tmp151 = (1/2)*_tmp150
    _tmp152 = _tmp59*theta_r_dot
    _tmp153 = (1/2)*_tmp152
    _tmp154 = _tmp36*_tmp39
    _tmp155 = _tmp154*_tmp7
    _tmp156 = I1_xz*_tmp37
    _tmp157 = 2*_tmp156
    _tmp158 = _tmp157*_tmp7
    _tmp159 = _tmp130*_tmp64
    _tmp160 = th1_dot*th2_dot
    _tmp161 = math.sin(_tmp107)
    _tmp163 = math.sin(_tmp112)
    _tmp164 = _tmp138*_tmp145 - _tmp138*_tmp156 + 2*_tmp155 - _tmp161*_tmp162 + _tmp162*_tmp163
    _tmp165 = _tmp111 - _tmp113 + _tmp143 + _tmp164
    _tmp166 = _tmp165*th2_dot
    _tmp167 = -_tmp47 - _tmp95
    _tmp168 = _tmp100 + _tmp101
    _tmp169 = _tmp168 + _tmp94
    _tmp170 = (theta_l_dot*theta_l_dot)
    _tmp171 = (1/2)*_tmp170
    _tmp172 = _tmp41*_tmp52
    _tmp173 = _tmp129 - _tmp131 + _tmp172*_tmp7 + _tmp72
    _tmp174 = -_tmp110 + _tmp142
    _tmp175 = _tmp115 + _tmp147 + _tmp174
    _tmp176 = _tmp175*th3_dot
    _tmp177 = -_tmp108 + _tmp116 + _tmp164 + _tmp174
    _tmp178 = _tmp177*th2_dot
    _tmp179 = _k6 * _tmp67 + _tmp92
    _tmp180 = -_tmp179
    _tmp181 = 2*_tmp97
    _tmp182 = _tmp118*_tmp34
    _tmp183 = 2*_tmp123
    _tmp184 = _tmp125 - _tmp128
    _tmp185 = _tmp144 + _tmp145 + _tmp184
    _tmp186 = _tmp185*th3_dot
    _tmp187 = 2*_tmp145 + _tmp154 - _tmp157 + _tmp184
    _tmp188 = _tmp187*th2_dot
    _tmp189 = _tmp13*g
    _tmp192 = _tmp139*_tmp191 + _tmp141*_tmp191
    _tmp194 = _tmp170*_tmp193
    _tmp195 = _tmp121*_tmp193
    _Mr_0_0 = _tmp15 + _tmp51 + _tmp9
    _Mr_1_1 = -_tmp15 + _tmp51 - _tmp9
    _Mr_2_2 = _tmp33 + _tmp38 + _tmp40 + _tmp42 + _tmp48*math.cos(_tmp85) + _tmp58 + _tmp84
    _Mr_3_3 = _k9 + 2 * _tmp84 + _tmp89
    _Vr_0_0 = r*(_tmp102*_tmp106 + _tmp103*_tmp104 + _tmp103*_tmp120 - _tmp117*_tmp122 + _tmp119 + _tmp133*(_tmp124 + _tmp132) + _tmp137*(_tmp100 + _tmp135 - _tmp44 + _tmp96) - _tmp149*_tmp151 + _tmp149*_tmp153 - _tmp151*_tmp166 + _tmp153*_tmp166 + _tmp160*(_tmp132 + _tmp146 + _tmp155 - _tmp158 + _tmp159 + _tmp77) + _tmp96*_tmp97 + _tmp96*_tmp99)
    _Vr_1_0 = r*(-_tmp104*_tmp169 + _tmp106*_tmp169 - _tmp117*_tmp171 + _tmp119 - _tmp120*_tmp169 + _tmp133*(-_tmp124 + _tmp173) + _tmp137*(-_tmp135 - _tmp168 - _tmp95) + _tmp151*_tmp176 + _tmp151*_tmp178 - _tmp153*_tmp176 - _tmp153*_tmp178 + _tmp160*(-_tmp146 + _tmp158 - _tmp159 + _tmp173 + _tmp39*_tmp53*_tmp7 + _tmp77) + _tmp167*_tmp97 + _tmp167*_tmp99)
    _Vr_2_0 = -_tmp0*_tmp182*_tmp45*(_tmp13 + _tmp4) + _tmp103*_tmp171*_tmp8 + _tmp122*_tmp169*_tmp8 + _tmp133*(_tmp128 + _tmp172 - _tmp183) + _tmp136*(I1_yz*_tmp63 - _tmp134 - _tmp179) + _tmp150*_tmp186 + _tmp150*_tmp188 - _tmp152*_tmp186 - _tmp152*_tmp188 - _tmp160*_tmp187 + _tmp180*_tmp181 + _tmp180*_tmp98
    _Vr_3_0 = _tmp104*_tmp187 - _tmp106*_tmp187 + _tmp120*_tmp187 - _tmp144*_tmp181 - _tmp144*_tmp98 + _tmp165*_tmp194 + _tmp177*_tmp195 - _tmp182*(-_tmp161*_tmp190 + _tmp163*_tmp190 + _tmp187 + _tmp192) + _tmp189 + _tmp4*g
    _Vr_4_0 = _tmp104*(_tmp183 + _tmp184) - _tmp106*_tmp185 + _tmp120*_tmp185 + _tmp136*_tmp144 + _tmp148*_tmp194 + _tmp175*_tmp195 - _tmp182*(_tmp185 + _tmp192) + _tmp189
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp54*_u[1] + _tmp62*_u[2] + _tmp79*_u[3] + _tmp74*_u[4]
    _Mu_1_0 = _tmp54*_u[0] + _Mr_1_1*_u[1] + _tmp80*_u[2] + _tmp82*_u[3] + _tmp83*_u[4]
    _Mu_2_0 = _tmp62*_u[0] + _tmp80*_u[1] + _Mr_2_2*_u[2] + _tmp87*_u[3] + _tmp88*_u[4]
    _Mu_3_0 = _tmp79*_u[0] + _tmp82*_u[1] + _tmp87*_u[2] + _Mr_3_3*_u[3] + _tmp90*_u[4]
    _Mu_4_0 = _tmp74*_u[0] + _tmp83*_u[1] + _tmp88*_u[2] + _tmp90*_u[3] + _tmp89*_u[4]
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
    _tmp2 = l1*m2
    _tmp3 = _tmp2 + lc1*m1
    _tmp4 = _tmp1*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = r**2
    _tmp7 = 1/b
    _tmp8 = _tmp6*_tmp7
    _tmp9 = _tmp5*_tmp8
    _tmp10 = th2 + th3
    _tmp11 = np.cos(_tmp10)
    _tmp12 = lc2*m2
    _tmp13 = _tmp11*_tmp12
    _tmp14 = _tmp0*_tmp13
    _tmp15 = _tmp14*_tmp8
    _tmp16 = 1/b**2
    _tmp17 = (1/2)*I1_xx
    _tmp18 = (1/2)*I1_zz
    _tmp19 = (1/2)*I2_xx
    _tmp20 = (1/2)*I2_zz
    _tmp21 = _tmp16*l**2
    _tmp22 = lc1**2*m1
    _tmp23 = (1/2)*_tmp22
    _tmp24 = l1**2*m2
    _tmp25 = (1/2)*_tmp24
    _tmp26 = lc2**2*m2
    _tmp27 = (1/2)*_tmp26
    _tmp28 = I0_zz*_tmp16 + It_zz*_tmp16 + _tmp16*_tmp17 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp20 + _tmp16*_tmp23 + _tmp16*_tmp25 + _tmp16*_tmp27 + _tmp21*m1 + _tmp21*m2 + _tmp21*mt
    _tmp29 = -I2_xx + I2_zz + _tmp26
    _tmp30 = 2*th2
    _tmp31 = _tmp30 + 2*th3
    _tmp32 = np.cos(_tmp31)
    _tmp33 = (1/2)*_tmp29*_tmp32
    _tmp34 = _tmp16*_tmp6
    _tmp35 = _tmp22 + _tmp24
    _tmp36 = -I1_xx + I1_zz + _tmp35
    _tmp37 = np.cos(_tmp30)
    _tmp38 = (1/2)*_tmp36*_tmp37
    _tmp39 = np.sin(_tmp30)
    _tmp40 = I1_xz*_tmp39
    _tmp41 = np.sin(_tmp31)
    _tmp42 = I2_xz*_tmp41
    _tmp43 = np.cos(th1)
    _tmp44 = _tmp4*_tmp43
    _tmp45 = 2*l
    _tmp46 = _tmp34*_tmp45
    _tmp47 = _tmp13*_tmp43
    _tmp48 = _tmp2*lc2
    _tmp49 = 2*_tmp1*_tmp11*_tmp48
    _tmp50 = _tmp34*_tmp40 + _tmp34*_tmp42 + _tmp34*_tmp49 + _tmp44*_tmp46 + _tmp46*_tmp47
    _tmp51 = _tmp33*_tmp34 + _tmp34*_tmp38 + _tmp50 + _tmp6*(_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp52 = -_tmp29
    _tmp53 = -_tmp36
    _tmp54 = (1/2)*_tmp16*_tmp32*_tmp52*_tmp6 + (1/2)*_tmp16*_tmp37*_tmp53*_tmp6 - _tmp50 + _tmp6*(-_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp55 = (1/2)*r
    _tmp56 = _tmp5*_tmp55
    _tmp57 = _tmp14*_tmp55
    _tmp58 = It_zz + _tmp17 + _tmp18 + _tmp19 + _tmp20 + _tmp23 + _tmp25 + _tmp27
    _tmp59 = _tmp7*r
    _tmp60 = _tmp59*l
    _tmp61 = _tmp40*_tmp59 + _tmp42*_tmp59 + _tmp44*_tmp60 + _tmp47*_tmp60 + _tmp49*_tmp59 + _tmp58*_tmp59
    _tmp62 = (1/2)*_tmp32*_tmp52*_tmp7*r + (1/2)*_tmp37*_tmp53*_tmp7*r - _tmp56 - _tmp57 - _tmp61
    _tmp63 = np.sin(th2)
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp43*_tmp55
    _tmp66 = _tmp64*_tmp65
    _tmp67 = np.sin(_tmp10)
    _tmp68 = _tmp12*_tmp67
    _tmp69 = _tmp65*_tmp68
    _tmp70 = I2_xy*_tmp67
    _tmp71 = I2_yz*_tmp11
    _tmp72 = _tmp0*_tmp68
    _tmp73 = _tmp59*_tmp70 + _tmp59*_tmp71 + _tmp60*_tmp72
    _tmp74 = -_tmp69 + _tmp73
    _tmp75 = I1_xy*_tmp63
    _tmp76 = I1_yz*_tmp1
    _tmp77 = _tmp0*_tmp64
    _tmp78 = _tmp59*_tmp75 + _tmp59*_tmp76 + _tmp60*_tmp77
    _tmp79 = -_tmp66 + _tmp74 + _tmp78
    _tmp80 = _tmp33*_tmp59 + _tmp38*_tmp59 - _tmp56 - _tmp57 + _tmp61
    _tmp81 = _tmp69 + _tmp73
    _tmp82 = -_tmp66 - _tmp78 - _tmp81
    _tmp83 = -_tmp81
    _tmp84 = _tmp48*np.cos(th3)
    _tmp85 = _tmp30 + th3
    _tmp86 = _tmp70 + _tmp71
    _tmp87 = -_tmp75 - _tmp76 - _tmp86
    _tmp88 = -_tmp86
    _tmp89 = I2_yy + _tmp26
    _tmp90 = _tmp84 + _tmp89
    _tmp91 = 2*_tmp7
    _tmp92 = I2_xy*_tmp11
    _tmp93 = _tmp45*_tmp7
    _tmp94 = _tmp14*_tmp93
    _tmp95 = -I2_yz*_tmp67*_tmp91 + _tmp91*_tmp92 + _tmp94
    _tmp96 = -_tmp47 + _tmp95
    _tmp97 = th2_dot*th3_dot
    _tmp98 = th3_dot**2
    _tmp99 = (1/2)*_tmp98
    _tmp100 = _tmp5*_tmp93
    _tmp101 = _tmp44 + _tmp47
    _tmp102 = -_tmp100 + _tmp101 - _tmp94
    _tmp103 = -_tmp102
    _tmp104 = (1/2)*th1_dot**2
    _tmp105 = _tmp59*th1_dot
    _tmp106 = _tmp105*theta_l_dot
    _tmp107 = th1 - th2
    _tmp108 = _tmp3*np.cos(_tmp107)
    _tmp109 = _tmp10 - th1
    _tmp110 = _tmp12*np.cos(_tmp109)
    _tmp111 = _tmp108 + _tmp110
    _tmp112 = th1 + th2
    _tmp113 = _tmp3*np.cos(_tmp112)
    _tmp114 = _tmp10 + th1
    _tmp115 = _tmp12*np.cos(_tmp114)
    _tmp116 = _tmp113 + _tmp115
    _tmp117 = _tmp34*(_tmp111 + _tmp116 + _tmp45*(m1 + m2 + mt))
    _tmp118 = theta_l_dot*theta_r_dot
    _tmp119 = (1/2)*_tmp117*_tmp118
    _tmp120 = _tmp105*theta_r_dot
    _tmp121 = theta_r_dot**2
    _tmp122 = (1/2)*_tmp121
    _tmp123 = _tmp1*_tmp48*_tmp67
    _tmp124 = _tmp123*_tmp91
    _tmp125 = _tmp29*_tmp41
    _tmp126 = _tmp125*_tmp7
    _tmp127 = I2_xz*_tmp32
    _tmp128 = 2*_tmp127
    _tmp129 = _tmp128*_tmp7
    _tmp130 = _tmp43*_tmp93
    _tmp131 = _tmp130*_tmp68
    _tmp132 = _tmp126 - _tmp129 + _tmp131 + _tmp72
    _tmp133 = th1_dot*th3_dot
    _tmp134 = I1_xy*_tmp1
    _tmp135 = -I1_yz*_tmp63*_tmp91 + _tmp134*_tmp91
    _tmp136 = th2_dot**2
    _tmp137 = (1/2)*_tmp136
    _tmp138 = 4*_tmp7
    _tmp139 = np.sin(_tmp114)
    _tmp140 = _tmp12*_tmp93
    _tmp141 = np.sin(_tmp109)
    _tmp142 = 2*_tmp126 - _tmp127*_tmp138 + _tmp139*_tmp140 + _tmp140*_tmp141
    _tmp143 = -_tmp115 + _tmp142
    _tmp144 = _tmp48*np.sin(th3)
    _tmp145 = _tmp48*np.sin(_tmp85)
    _tmp146 = _tmp145*_tmp91
    _tmp147 = _tmp144*_tmp91 + _tmp146
    _tmp148 = _tmp110 + _tmp143 + _tmp147
    _tmp149 = _tmp148*th3_dot
    _tmp150 = _tmp59*theta_l_dot
    _tmp151 = (1/2)*_tmp150
    _tmp152 = _tmp59*theta_r_dot
    _tmp153 = (1/2)*_tmp152
    _tmp154 = _tmp36*_tmp39
    _tmp155 = _tmp154*_tmp7
    _tmp156 = I1_xz*_tmp37
    _tmp157 = 2*_tmp156
    _tmp158 = _tmp157*_tmp7
    _tmp159 = _tmp130*_tmp64
    _tmp160 = th1_dot*th2_dot
    _tmp161 = np.sin(_tmp107)
    _tmp162 = _tmp3*_tmp93
    _tmp163 = np.sin(_tmp112)
    _tmp164 = _tmp138*_tmp145 - _tmp138*_tmp156 + 2*_tmp155 - _tmp161*_tmp162 + _tmp162*_tmp163
    _tmp165 = _tmp111 - _tmp113 + _tmp143 + _tmp164
    _tmp166 = _tmp165*th2_dot
    _tmp167 = -_tmp47 - _tmp95
    _tmp168 = _tmp100 + _tmp101
    _tmp169 = _tmp168 + _tmp94
    _tmp170 = theta_l_dot**2
    _tmp171 = (1/2)*_tmp170
    _tmp172 = _tmp41*_tmp52
    _tmp173 = _tmp129 - _tmp131 + _tmp172*_tmp7 + _tmp72
    _tmp174 = -_tmp110 + _tmp142
    _tmp175 = _tmp115 + _tmp147 + _tmp174
    _tmp176 = _tmp175*th3_dot
    _tmp177 = -_tmp108 + _tmp116 + _tmp164 + _tmp174
    _tmp178 = _tmp177*th2_dot
    _tmp179 = -I2_yz*_tmp67 + _tmp92
    _tmp180 = -_tmp179
    _tmp181 = 2*_tmp97
    _tmp182 = _tmp118*_tmp34
    _tmp183 = 2*_tmp123
    _tmp184 = _tmp125 - _tmp128
    _tmp185 = _tmp144 + _tmp145 + _tmp184
    _tmp186 = _tmp185*th3_dot
    _tmp187 = 2*_tmp145 + _tmp154 - _tmp157 + _tmp184
    _tmp188 = _tmp187*th2_dot
    _tmp189 = _tmp13*g
    _tmp190 = _tmp3*l
    _tmp191 = _tmp12*l
    _tmp192 = _tmp139*_tmp191 + _tmp141*_tmp191
    _tmp193 = (1/4)*_tmp8
    _tmp194 = _tmp170*_tmp193
    _tmp195 = _tmp121*_tmp193
    _Mr_0_0 = _tmp15 + _tmp51 + _tmp9
    _Mr_1_1 = -_tmp15 + _tmp51 - _tmp9
    _Mr_2_2 = _tmp33 + _tmp38 + _tmp40 + _tmp42 + _tmp48*np.cos(_tmp85) + _tmp58 + _tmp84
    _Mr_3_3 = I1_yy + _tmp35 + 2*_tmp84 + _tmp89
    _Vr_0_0 = r*(_tmp102*_tmp106 + _tmp103*_tmp104 + _tmp103*_tmp120 - _tmp117*_tmp122 + _tmp119 + _tmp133*(_tmp124 + _tmp132) + _tmp137*(_tmp100 + _tmp135 - _tmp44 + _tmp96) - _tmp149*_tmp151 + _tmp149*_tmp153 - _tmp151*_tmp166 + _tmp153*_tmp166 + _tmp160*(_tmp132 + _tmp146 + _tmp155 - _tmp158 + _tmp159 + _tmp77) + _tmp96*_tmp97 + _tmp96*_tmp99)
    _Vr_1_0 = r*(-_tmp104*_tmp169 + _tmp106*_tmp169 - _tmp117*_tmp171 + _tmp119 - _tmp120*_tmp169 + _tmp133*(-_tmp124 + _tmp173) + _tmp137*(-_tmp135 - _tmp168 - _tmp95) + _tmp151*_tmp176 + _tmp151*_tmp178 - _tmp153*_tmp176 - _tmp153*_tmp178 + _tmp160*(-_tmp146 + _tmp158 - _tmp159 + _tmp173 + _tmp39*_tmp53*_tmp7 + _tmp77) + _tmp167*_tmp97 + _tmp167*_tmp99)
    _Vr_2_0 = -_tmp0*_tmp182*_tmp45*(_tmp13 + _tmp4) + _tmp103*_tmp171*_tmp8 + _tmp122*_tmp169*_tmp8 + _tmp133*(_tmp128 + _tmp172 - _tmp183) + _tmp136*(I1_yz*_tmp63 - _tmp134 - _tmp179) + _tmp150*_tmp186 + _tmp150*_tmp188 - _tmp152*_tmp186 - _tmp152*_tmp188 - _tmp160*_tmp187 + _tmp180*_tmp181 + _tmp180*_tmp98
    _Vr_3_0 = _tmp104*_tmp187 - _tmp106*_tmp187 + _tmp120*_tmp187 - _tmp144*_tmp181 - _tmp144*_tmp98 + _tmp165*_tmp194 + _tmp177*_tmp195 - _tmp182*(-_tmp161*_tmp190 + _tmp163*_tmp190 + _tmp187 + _tmp192) + _tmp189 + _tmp4*g
    _Vr_4_0 = _tmp104*(_tmp183 + _tmp184) - _tmp106*_tmp185 + _tmp120*_tmp185 + _tmp136*_tmp144 + _tmp148*_tmp194 + _tmp175*_tmp195 - _tmp182*(_tmp185 + _tmp192) + _tmp189
    _Mu_0_0 = _Mr_0_0*_u[0] + _tmp54*_u[1] + _tmp62*_u[2] + _tmp79*_u[3] + _tmp74*_u[4]
    _Mu_1_0 = _tmp54*_u[0] + _Mr_1_1*_u[1] + _tmp80*_u[2] + _tmp82*_u[3] + _tmp83*_u[4]
    _Mu_2_0 = _tmp62*_u[0] + _tmp80*_u[1] + _Mr_2_2*_u[2] + _tmp87*_u[3] + _tmp88*_u[4]
    _Mu_3_0 = _tmp79*_u[0] + _tmp82*_u[1] + _tmp87*_u[2] + _Mr_3_3*_u[3] + _tmp90*_u[4]
    _Mu_4_0 = _tmp74*_u[0] + _tmp83*_u[1] + _tmp88*_u[2] + _tmp90*_u[3] + _tmp89*_u[4]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 5). Operations after CSE: 535.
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
            return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (5,))[0]
        if _pb != _pk[2]:  # the constants now hold this parameter vector
            _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
            _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
        return _array(_res, _float)
    return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (5,))


def _potential_energy_constants(_p):
    """The terms of potential_energy that read the parameters alone."""
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _k0 = g * lc2 * m2
    _k1 = g * (l1 * m2 + lc1 * m1)
    _k2 = g * (h * m1 + h * m2 + h0 * m0 + ht * mt)
    return (_k0, _k1, _k2,)


#: (p, _potential_energy_constants(p), p's bytes or None) of the latest parameter vector.
_POTENTIAL_ENERGY_CONSTANTS = [(None, (), None)]


def _potential_energy_single(_q, _p):
    """potential_energy for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _c = _POTENTIAL_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _POTENTIAL_ENERGY_CONSTANTS[0] = (_p[:], _potential_energy_constants(_p), None)
    _k0, _k1, _k2, = _c[1]
    _out_0_0 = _k0 * math.sin(th2 + th3) + _k1 * math.sin(th2) + _k2
    return [_out_0_0]


def _potential_energy_rows(_q, _p):
    """potential_energy over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, th2, th3, = _q
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _out_0_0 = g*lc2*m2*np.sin(th2 + th3) + g*(l1*m2 + lc1*m1)*np.sin(th2) + g*(h*m1 + h*m2 + h0*m0 + ht*mt)
    return [_out_0_0]


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...). Operations after CSE: 21.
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
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _k0 = g * lc2 * m2
    _k1 = g * (l1 * m2 + lc1 * m1)
    return (_k0, _k1,)


#: (p, _gravity_constants(p), p's bytes or None) of the latest parameter vector.
_GRAVITY_CONSTANTS = [(None, (), None)]


def _gravity_single(_q, _p):
    """gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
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


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 6). Operations after CSE: 12.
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
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _k0 = g * lc2 * m2
    _k1 = g * (l1 * m2 + lc1 * m1)
    return (_k0, _k1,)


#: (p, _reduced_gravity_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_GRAVITY_CONSTANTS = [(None, (), None)]


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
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


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 5). Operations after CSE: 12.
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
            return _batched(_reduced_gravity_rows, (_q[None, :], _p[None, :], ), (5,))[0]
        if _pb != _pk[2]:  # the constants now hold this parameter vector
            _pk = _REDUCED_GRAVITY_CONSTANTS[0]
            _REDUCED_GRAVITY_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
        return _array(_res, _float)
    return _batched(_reduced_gravity_rows, (_q, _p,), (5,))


def _observables_constants(_p):
    """The terms of observables that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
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
    _out_16_0 = r*(-theta_l_dot + theta_r_dot)/b
    _out_19_0 = -_tmp16 - _tmp2
    _out_20_0 = _tmp17 - _tmp5 + y_F
    _out_21_0 = -_tmp1 + _tmp16 + x_F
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
    _out_16_0 = r*(-theta_l_dot + theta_r_dot)/b
    _out_19_0 = -_tmp16 - _tmp2
    _out_20_0 = _tmp17 - _tmp5 + y_F
    _out_21_0 = -_tmp1 + _tmp16 + x_F
    _out_22_0 = -_tmp17 - _tmp6
    return [phi, l, _tmp3, _tmp7, _tmp3, _tmp7, x_F, y_F, _out_8_0, _out_9_0, _out_10_0, _out_11_0, h, _tmp14, _out_14_0, _out_15_0, _out_16_0, r, _tmp15, _out_19_0, _out_20_0, _out_21_0, _out_22_0]


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 23). Operations after CSE: 48.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_observables_rows, (_q, _eta, _p,), (23,))


def _platform_output_constants(_p):
    """The terms of platform_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp4 = l/b
    return (_tmp4,)


#: (p, _platform_output_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_OUTPUT_CONSTANTS = [(None, (), None)]


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _c = _PLATFORM_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_OUTPUT_CONSTANTS[0] = (_p[:], _platform_output_constants(_p), None)
    _tmp4, = _c[1]
    _tmp0 = r*math.cos(phi)
    _tmp1 = (1/2)*theta_l_dot + (1/2)*theta_r_dot
    _tmp2 = theta_l_dot - theta_r_dot
    _tmp3 = r*math.sin(phi)
    _out_2_0 = _tmp0*_tmp1 + _tmp2*_tmp3*_tmp4
    _out_3_0 = -_tmp0*_tmp2*_tmp4 + _tmp1*_tmp3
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
    _out_2_0 = _tmp0*_tmp1 + _tmp2*_tmp3*_tmp4
    _out_3_0 = -_tmp0*_tmp2*_tmp4 + _tmp1*_tmp3
    return [x_F, y_F, _out_2_0, _out_3_0]


def platform_output(q, eta, p):
    r"""Platform map $[\dot x_F, \dot y_F]$ from the wheel rates: outputs and derivatives below r.

    Returns shape (..., 4). Operations after CSE: 17.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_platform_output_rows, (_q, _eta, _p,), (4,))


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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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


def platform_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (platform).

    Returns shape (..., 2, 2). Operations after CSE: 13.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((2, 2))
    return _batched(_platform_decoupling_rows, (_q, _eta, _p,), (2, 2))


def _platform_drift_constants(_p):
    """The terms of platform_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _c = _PLATFORM_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _PLATFORM_DRIFT_CONSTANTS[0] = (_p[:], _platform_drift_constants(_p), None)
    _tmp3, _tmp5, _k0, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp4 = _tmp3*math.sin(phi)
    _tmp6 = _tmp3*math.cos(phi)
    _tmp7 = l * (-_tmp0 - _tmp1 + 2 * theta_l_dot * theta_r_dot) / _k0
    _out_0_0 = _tmp2*_tmp4*_tmp5 + _tmp6*_tmp7
    _out_1_0 = -_tmp2*_tmp5*_tmp6 + _tmp4*_tmp7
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
    _out_0_0 = _tmp2*_tmp4*_tmp5 + _tmp6*_tmp7
    _out_1_0 = -_tmp2*_tmp5*_tmp6 + _tmp4*_tmp7
    return [_out_0_0, _out_1_0]


def platform_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (platform).

    Returns shape (..., 2). Operations after CSE: 25.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_platform_drift_rows, (_q, _eta, _p,), (2,))


def _platform_det_decoupling_constants(_p):
    """The terms of platform_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _out_0_0 = l*(r*r)/b
    return (_out_0_0,)


#: (p, _platform_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_PLATFORM_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _platform_det_decoupling_single(_q, _eta, _p):
    """platform_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
    return _batched(_platform_det_decoupling_rows, (_q, _eta, _p,), ())


def _platform_det_factors_single(_q, _eta, _p):
    """platform_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    return [l, r, b]


def _platform_det_factors_rows(_q, _eta, _p):
    """platform_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    return [l, r, b]


def platform_det_factors(q, eta, p):
    r"""Factors of det Phi (platform), ordered as the manifest's singular_set.

    Returns shape (..., 3). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_platform_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
        return _array(_res, _float)
    return _batched(_platform_det_factors_rows, (_q, _eta, _p,), (3,))


def _platform_det_factors_D_q_single(_q, _eta, _p):
    """platform_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def _platform_det_factors_D_q_rows(_q, _eta, _p):
    """platform_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def platform_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (platform) with respect to q.

    Returns shape (..., 3, 6). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_platform_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3, 6))[0]
        return _array(_res, _float).reshape((3, 6))
    return _batched(_platform_det_factors_D_q_rows, (_q, _eta, _p,), (3, 6))


def _arm_output_constants(_p):
    """The terms of arm_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp9 = r/b
    _tmp10 = _tmp9*l
    _tmp16 = (1/2)*l1
    _tmp22 = (1/2)*l2
    _k1 = -_tmp10
    return (_k0, _tmp9, _tmp10, _tmp16, _tmp22, _k1,)


#: (p, _arm_output_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_OUTPUT_CONSTANTS = [(None, (), None)]


def _arm_output_single(_q, _eta, _p):
    """arm_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _c = _ARM_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_OUTPUT_CONSTANTS[0] = (_p[:], _arm_output_constants(_p), None)
    _k0, _tmp9, _tmp10, _tmp16, _tmp22, _k1, = _c[1]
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
    _tmp13 = _tmp11 - _tmp12 + th1_dot
    _tmp14 = _tmp13 + th2_dot
    _tmp15 = _tmp0 + th2
    _tmp17 = _tmp13 - th2_dot
    _tmp18 = _tmp0 - th2
    _tmp19 = th2_dot + th3_dot
    _tmp20 = _tmp13 + _tmp19
    _tmp21 = _tmp0 + _tmp2
    _tmp23 = -_tmp11 + _tmp12 + _tmp19 - th1_dot
    _tmp24 = _tmp18 - th3
    _out_0_0 = _tmp4*math.cos(_tmp0) + x_F
    _out_1_0 = _tmp4*math.sin(_tmp0) + y_F
    _out_2_0 = h + l1*math.sin(th2) + l2*math.sin(_tmp2)
    _out_3_0 = _tmp10*_tmp7*_tmp8 - _tmp14*_tmp16*math.sin(_tmp15) - _tmp16*_tmp17*math.sin(_tmp18) - _tmp20*_tmp22*math.sin(_tmp21) + _tmp22*_tmp23*math.sin(_tmp24) + _tmp5*_tmp6
    _out_4_0 = _k1 * _tmp5 * _tmp8 + _tmp14 * _tmp16 * math.cos(_tmp15) + _tmp16 * _tmp17 * math.cos(_tmp18) + _tmp20 * _tmp22 * math.cos(_tmp21) - _tmp22 * _tmp23 * math.cos(_tmp24) + _tmp6 * _tmp7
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
    _tmp13 = _tmp11 - _tmp12 + th1_dot
    _tmp14 = _tmp13 + th2_dot
    _tmp15 = _tmp0 + th2
    _tmp16 = (1/2)*l1
    _tmp17 = _tmp13 - th2_dot
    _tmp18 = _tmp0 - th2
    _tmp19 = th2_dot + th3_dot
    _tmp20 = _tmp13 + _tmp19
    _tmp21 = _tmp0 + _tmp2
    _tmp22 = (1/2)*l2
    _tmp23 = -_tmp11 + _tmp12 + _tmp19 - th1_dot
    _tmp24 = _tmp18 - th3
    _out_0_0 = _tmp4*np.cos(_tmp0) + x_F
    _out_1_0 = _tmp4*np.sin(_tmp0) + y_F
    _out_2_0 = h + l1*np.sin(th2) + l2*np.sin(_tmp2)
    _out_3_0 = _tmp10*_tmp7*_tmp8 - _tmp14*_tmp16*np.sin(_tmp15) - _tmp16*_tmp17*np.sin(_tmp18) - _tmp20*_tmp22*np.sin(_tmp21) + _tmp22*_tmp23*np.sin(_tmp24) + _tmp5*_tmp6
    _out_4_0 = -_tmp10*_tmp5*_tmp8 + _tmp14*_tmp16*np.cos(_tmp15) + _tmp16*_tmp17*np.cos(_tmp18) + _tmp20*_tmp22*np.cos(_tmp21) - _tmp22*_tmp23*np.cos(_tmp24) + _tmp6*_tmp7
    _out_5_0 = _tmp1*th2_dot + _tmp19*_tmp3
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0, _out_5_0]


def arm_output(q, eta, p):
    r"""Tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r.

    Returns shape (..., 6). Operations after CSE: 87.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_arm_output_rows, (_q, _eta, _p,), (6,))


def _arm_decoupling_constants(_p):
    """The terms of arm_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp2 = (1/2)*l1
    _tmp6 = (1/2)*l2
    return (_tmp2, _tmp6,)


#: (p, _arm_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_DECOUPLING_CONSTANTS = [(None, (), None)]


def _arm_decoupling_single(_q, _eta, _p):
    """arm_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _c = _ARM_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_DECOUPLING_CONSTANTS[0] = (_p[:], _arm_decoupling_constants(_p), None)
    _tmp2, _tmp6, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = _tmp0 + th2
    _tmp3 = _tmp2*math.sin(_tmp1)
    _tmp4 = th2 + th3
    _tmp5 = _tmp0 + _tmp4
    _tmp7 = _tmp6*math.sin(_tmp5)
    _tmp8 = _tmp0 - th2
    _tmp9 = _tmp2*math.sin(_tmp8)
    _tmp10 = _tmp8 - th3
    _tmp11 = _tmp6*math.sin(_tmp10)
    _tmp12 = _tmp11 - _tmp7
    _tmp13 = math.cos(_tmp1)
    _tmp14 = math.cos(_tmp5)
    _tmp15 = _tmp2*math.cos(_tmp8)
    _tmp16 = _tmp6*math.cos(_tmp10)
    _tmp17 = -1/2*_tmp14*l2 + _tmp16
    _tmp18 = l2*math.cos(_tmp4)
    _out_0_0 = -_tmp11 - _tmp3 - _tmp7 - _tmp9
    _out_0_1 = _tmp12 - _tmp3 + _tmp9
    _out_1_0 = _tmp13*_tmp2 + _tmp14*_tmp6 + _tmp15 + _tmp16
    _out_1_1 = (1/2)*_tmp13*l1 - _tmp15 - _tmp17
    _out_1_2 = -_tmp17
    _out_2_1 = _tmp18 + l1*math.cos(th2)
    return [_out_0_0, _out_0_1, _tmp12, _out_1_0, _out_1_1, _out_1_2, 0, _out_2_1, _tmp18]


def _arm_decoupling_rows(_q, _eta, _p):
    """arm_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = _tmp0 + th2
    _tmp2 = (1/2)*l1
    _tmp3 = _tmp2*np.sin(_tmp1)
    _tmp4 = th2 + th3
    _tmp5 = _tmp0 + _tmp4
    _tmp6 = (1/2)*l2
    _tmp7 = _tmp6*np.sin(_tmp5)
    _tmp8 = _tmp0 - th2
    _tmp9 = _tmp2*np.sin(_tmp8)
    _tmp10 = _tmp8 - th3
    _tmp11 = _tmp6*np.sin(_tmp10)
    _tmp12 = _tmp11 - _tmp7
    _tmp13 = np.cos(_tmp1)
    _tmp14 = np.cos(_tmp5)
    _tmp15 = _tmp2*np.cos(_tmp8)
    _tmp16 = _tmp6*np.cos(_tmp10)
    _tmp17 = -1/2*_tmp14*l2 + _tmp16
    _tmp18 = l2*np.cos(_tmp4)
    _out_0_0 = -_tmp11 - _tmp3 - _tmp7 - _tmp9
    _out_0_1 = _tmp12 - _tmp3 + _tmp9
    _out_1_0 = _tmp13*_tmp2 + _tmp14*_tmp6 + _tmp15 + _tmp16
    _out_1_1 = (1/2)*_tmp13*l1 - _tmp15 - _tmp17
    _out_1_2 = -_tmp17
    _out_2_1 = _tmp18 + l1*np.cos(th2)
    return [_out_0_0, _out_0_1, _tmp12, _out_1_0, _out_1_1, _out_1_2, 0, _out_2_1, _tmp18]


def arm_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (arm).

    Returns shape (..., 3, 3). Operations after CSE: 47.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((3, 3))
    return _batched(_arm_decoupling_rows, (_q, _eta, _p,), (3, 3))


def _arm_drift_constants(_p):
    """The terms of arm_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp4 = (r*r)
    _tmp5 = 1/b
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp8 = 1/(b*b)
    _tmp9 = _tmp4*_tmp8
    _k0 = _tmp9 * l
    _tmp14 = _tmp5*r
    _tmp19 = (1/2)*_tmp9
    _k1 = _tmp4 * _tmp8
    _k2 = _tmp5 * r
    return (_tmp4, _tmp5, _tmp6, _tmp8, _tmp9, _k0, _tmp14, _tmp19, _k1, _k2,)


#: (p, _arm_drift_constants(p), p's bytes or None) of the latest parameter vector.
_ARM_DRIFT_CONSTANTS = [(None, (), None)]


def _arm_drift_single(_q, _eta, _p):
    """arm_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _c = _ARM_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _ARM_DRIFT_CONSTANTS[0] = (_p[:], _arm_drift_constants(_p), None)
    _tmp4, _tmp5, _tmp6, _tmp8, _tmp9, _k0, _tmp14, _tmp19, _k1, _k2, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = math.cos(phi)
    _tmp10 = _k0 * (-_tmp0 - _tmp1 + 2 * theta_l_dot * theta_r_dot)
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = th1_dot*th2_dot
    _tmp15 = _tmp14*th2_dot
    _tmp16 = _tmp15*theta_r_dot
    _tmp17 = _tmp15*theta_l_dot
    _tmp18 = (th2_dot*th2_dot)
    _tmp20 = _tmp0 * _tmp19 + _tmp1 * _tmp19 + _tmp14 * th1_dot * theta_r_dot + 1 / 2 * _tmp18 - _k1 * theta_l_dot * theta_r_dot - _k2 * th1_dot * theta_l_dot + 1 / 2 * (th1_dot * th1_dot)
    _tmp21 = _tmp13 + _tmp16 - _tmp17 + _tmp20
    _tmp22 = -_tmp21*l1
    _tmp23 = _tmp11 - th2
    _tmp24 = -_tmp13 - _tmp16 + _tmp17 + _tmp20
    _tmp25 = -_tmp24*l1
    _tmp26 = th2 + th3
    _tmp27 = _tmp11 + _tmp26
    _tmp28 = th1_dot*th3_dot
    _tmp29 = _tmp14*th3_dot
    _tmp30 = _tmp29*theta_r_dot
    _tmp31 = _tmp29*theta_l_dot
    _tmp32 = (th3_dot*th3_dot)
    _tmp33 = th2_dot*th3_dot
    _tmp34 = (1/2)*_tmp32 + _tmp33
    _tmp35 = l2*(-_tmp21 - _tmp28 - _tmp30 + _tmp31 - _tmp34)
    _tmp36 = _tmp23 - th3
    _tmp37 = l2*(-_tmp24 + _tmp28 + _tmp30 - _tmp31 - _tmp34)
    _out_0_0 = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6 + _tmp22*math.cos(_tmp12) + _tmp25*math.cos(_tmp23) + _tmp35*math.cos(_tmp27) + _tmp37*math.cos(_tmp36)
    _out_1_0 = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7 + _tmp22*math.sin(_tmp12) + _tmp25*math.sin(_tmp23) + _tmp35*math.sin(_tmp27) + _tmp37*math.sin(_tmp36)
    _out_2_0 = -_tmp18*l1*math.sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp33)*math.sin(_tmp26)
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
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp7 = np.cos(phi)
    _tmp8 = 1/b**2
    _tmp9 = _tmp4*_tmp8
    _tmp10 = _tmp9*l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = th1_dot*th2_dot
    _tmp14 = _tmp5*r
    _tmp15 = _tmp14*th2_dot
    _tmp16 = _tmp15*theta_r_dot
    _tmp17 = _tmp15*theta_l_dot
    _tmp18 = th2_dot**2
    _tmp19 = (1/2)*_tmp9
    _tmp20 = _tmp0*_tmp19 + _tmp1*_tmp19 + _tmp14*th1_dot*theta_r_dot + (1/2)*_tmp18 - _tmp4*_tmp8*theta_l_dot*theta_r_dot - _tmp5*r*th1_dot*theta_l_dot + (1/2)*th1_dot**2
    _tmp21 = _tmp13 + _tmp16 - _tmp17 + _tmp20
    _tmp22 = -_tmp21*l1
    _tmp23 = _tmp11 - th2
    _tmp24 = -_tmp13 - _tmp16 + _tmp17 + _tmp20
    _tmp25 = -_tmp24*l1
    _tmp26 = th2 + th3
    _tmp27 = _tmp11 + _tmp26
    _tmp28 = th1_dot*th3_dot
    _tmp29 = _tmp14*th3_dot
    _tmp30 = _tmp29*theta_r_dot
    _tmp31 = _tmp29*theta_l_dot
    _tmp32 = th3_dot**2
    _tmp33 = th2_dot*th3_dot
    _tmp34 = (1/2)*_tmp32 + _tmp33
    _tmp35 = l2*(-_tmp21 - _tmp28 - _tmp30 + _tmp31 - _tmp34)
    _tmp36 = _tmp23 - th3
    _tmp37 = l2*(-_tmp24 + _tmp28 + _tmp30 - _tmp31 - _tmp34)
    _out_0_0 = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6 + _tmp22*np.cos(_tmp12) + _tmp25*np.cos(_tmp23) + _tmp35*np.cos(_tmp27) + _tmp37*np.cos(_tmp36)
    _out_1_0 = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7 + _tmp22*np.sin(_tmp12) + _tmp25*np.sin(_tmp23) + _tmp35*np.sin(_tmp27) + _tmp37*np.sin(_tmp36)
    _out_2_0 = -_tmp18*l1*np.sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp33)*np.sin(_tmp26)
    return [_out_0_0, _out_1_0, _out_2_0]


def arm_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (arm).

    Returns shape (..., 3). Operations after CSE: 121.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_arm_drift_rows, (_q, _eta, _p,), (3,))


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
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
    return _batched(_arm_det_decoupling_rows, (_q, _eta, _p,), ())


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


def arm_det_factors(q, eta, p):
    r"""Factors of det Phi (arm), ordered as the manifest's singular_set.

    Returns shape (..., 4). Operations after CSE: 7.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_arm_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
        return _array(_res, _float)
    return _batched(_arm_det_factors_rows, (_q, _eta, _p,), (4,))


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


def arm_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (arm) with respect to q.

    Returns shape (..., 4, 6). Operations after CSE: 9.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_arm_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4, 6))[0]
        return _array(_res, _float).reshape((4, 6))
    return _batched(_arm_det_factors_D_q_rows, (_q, _eta, _p,), (4, 6))


def _task_output_constants(_p):
    """The terms of task_output that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp9 = r/b
    _tmp10 = _tmp9*l
    _k1 = -_tmp10
    _tmp18 = (1/2)*l1
    _tmp24 = (1/2)*l2
    return (_k0, _tmp9, _tmp10, _k1, _tmp18, _tmp24,)


#: (p, _task_output_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OUTPUT_CONSTANTS = [(None, (), None)]


def _task_output_single(_q, _eta, _p):
    """task_output for one state: arguments lists of floats, a list of floats returned."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _c = _TASK_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OUTPUT_CONSTANTS[0] = (_p[:], _task_output_constants(_p), None)
    _k0, _tmp9, _tmp10, _k1, _tmp18, _tmp24, = _c[1]
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = _k0 * (theta_l_dot + theta_r_dot)
    _tmp7 = math.sin(phi)
    _tmp8 = theta_l_dot - theta_r_dot
    _tmp11 = _tmp10*_tmp7*_tmp8 + _tmp5*_tmp6
    _tmp12 = _k1 * _tmp5 * _tmp8 + _tmp6 * _tmp7
    _tmp13 = _tmp9*theta_r_dot
    _tmp14 = _tmp9*theta_l_dot
    _tmp15 = _tmp13 - _tmp14 + th1_dot
    _tmp16 = _tmp15 - th2_dot
    _tmp17 = _tmp0 - th2
    _tmp19 = _tmp15 + th2_dot
    _tmp20 = _tmp0 + th2
    _tmp21 = th2_dot + th3_dot
    _tmp22 = -_tmp13 + _tmp14 + _tmp21 - th1_dot
    _tmp23 = _tmp17 - th3
    _tmp25 = _tmp15 + _tmp21
    _tmp26 = _tmp0 + _tmp2
    _out_2_0 = _tmp4*math.cos(_tmp0) + x_F
    _out_3_0 = _tmp4*math.sin(_tmp0) + y_F
    _out_4_0 = h + l1*math.sin(th2) + l2*math.sin(_tmp2)
    _out_7_0 = _tmp11 - _tmp16*_tmp18*math.sin(_tmp17) - _tmp18*_tmp19*math.sin(_tmp20) + _tmp22*_tmp24*math.sin(_tmp23) - _tmp24*_tmp25*math.sin(_tmp26)
    _out_8_0 = _tmp12 + _tmp16*_tmp18*math.cos(_tmp17) + _tmp18*_tmp19*math.cos(_tmp20) - _tmp22*_tmp24*math.cos(_tmp23) + _tmp24*_tmp25*math.cos(_tmp26)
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
    _tmp11 = _tmp10*_tmp7*_tmp8 + _tmp5*_tmp6
    _tmp12 = -_tmp10*_tmp5*_tmp8 + _tmp6*_tmp7
    _tmp13 = _tmp9*theta_r_dot
    _tmp14 = _tmp9*theta_l_dot
    _tmp15 = _tmp13 - _tmp14 + th1_dot
    _tmp16 = _tmp15 - th2_dot
    _tmp17 = _tmp0 - th2
    _tmp18 = (1/2)*l1
    _tmp19 = _tmp15 + th2_dot
    _tmp20 = _tmp0 + th2
    _tmp21 = th2_dot + th3_dot
    _tmp22 = -_tmp13 + _tmp14 + _tmp21 - th1_dot
    _tmp23 = _tmp17 - th3
    _tmp24 = (1/2)*l2
    _tmp25 = _tmp15 + _tmp21
    _tmp26 = _tmp0 + _tmp2
    _out_2_0 = _tmp4*np.cos(_tmp0) + x_F
    _out_3_0 = _tmp4*np.sin(_tmp0) + y_F
    _out_4_0 = h + l1*np.sin(th2) + l2*np.sin(_tmp2)
    _out_7_0 = _tmp11 - _tmp16*_tmp18*np.sin(_tmp17) - _tmp18*_tmp19*np.sin(_tmp20) + _tmp22*_tmp24*np.sin(_tmp23) - _tmp24*_tmp25*np.sin(_tmp26)
    _out_8_0 = _tmp12 + _tmp16*_tmp18*np.cos(_tmp17) + _tmp18*_tmp19*np.cos(_tmp20) - _tmp22*_tmp24*np.cos(_tmp23) + _tmp24*_tmp25*np.cos(_tmp26)
    _out_9_0 = _tmp1*th2_dot + _tmp21*_tmp3
    return [x_F, y_F, _out_2_0, _out_3_0, _out_4_0, _tmp11, _tmp12, _out_7_0, _out_8_0, _out_9_0]


def task_output(q, eta, p):
    r"""Mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r.

    Returns shape (..., 10). Operations after CSE: 87.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_task_output_rows, (_q, _eta, _p,), (10,))


def _task_decoupling_constants(_p):
    """The terms of task_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = 1/b
    _tmp5 = _tmp4*l*r
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp21 = _tmp14*l2
    _tmp25 = (1/2)*l1
    _tmp27 = (1/2)*l2
    return (_tmp1, _tmp4, _tmp5, _tmp14, _tmp15, _tmp21, _tmp25, _tmp27,)


#: (p, _task_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _c = _TASK_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DECOUPLING_CONSTANTS[0] = (_p[:], _task_decoupling_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _tmp14, _tmp15, _tmp21, _tmp25, _tmp27, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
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
    _tmp24 = _tmp13*_tmp15 + _tmp15*_tmp17 + _tmp20*_tmp21 + _tmp21*_tmp23
    _tmp26 = _tmp13*_tmp25
    _tmp28 = _tmp20*_tmp27
    _tmp29 = _tmp17*_tmp25
    _tmp30 = _tmp23*_tmp27
    _tmp31 = -_tmp28 + _tmp30
    _tmp32 = math.cos(_tmp12)
    _tmp33 = math.cos(_tmp16)
    _tmp34 = math.cos(_tmp19)
    _tmp35 = math.cos(_tmp22)
    _tmp36 = _tmp15*_tmp32 + _tmp15*_tmp33 + _tmp21*_tmp34 + _tmp21*_tmp35
    _tmp37 = _tmp25*_tmp33
    _tmp38 = _tmp27*_tmp35
    _tmp39 = -1/2*_tmp34*l2 + _tmp38
    _tmp40 = l2*math.cos(_tmp18)
    _out_0_1 = _tmp2 - _tmp6
    _out_1_0 = _tmp8 - _tmp9
    _out_2_0 = _tmp24 + _tmp7
    _out_2_1 = (1/2)*_tmp0*r - _tmp24 - _tmp6
    _out_2_2 = -_tmp26 - _tmp28 - _tmp29 - _tmp30
    _out_2_3 = -_tmp26 + _tmp29 + _tmp31
    _out_3_0 = (1/2)*_tmp3*r - _tmp36 - _tmp9
    _out_3_1 = _tmp10 + _tmp36
    _out_3_2 = _tmp25*_tmp32 + _tmp27*_tmp34 + _tmp37 + _tmp38
    _out_3_3 = (1/2)*_tmp32*l1 - _tmp37 - _tmp39
    _out_3_4 = -_tmp39
    _out_4_3 = _tmp40 + l1*math.cos(th2)
    return [_tmp7, _out_0_1, 0, 0, 0, _out_1_0, _tmp10, 0, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _tmp31, _out_3_0, _out_3_1, _out_3_2, _out_3_3, _out_3_4, 0, 0, 0, _out_4_3, _tmp40]


def _task_decoupling_rows(_q, _eta, _p):
    """task_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*l*r
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = np.sin(_tmp12)
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp16 = _tmp11 - th2
    _tmp17 = np.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = np.sin(_tmp19)
    _tmp21 = _tmp14*l2
    _tmp22 = _tmp16 - th3
    _tmp23 = np.sin(_tmp22)
    _tmp24 = _tmp13*_tmp15 + _tmp15*_tmp17 + _tmp20*_tmp21 + _tmp21*_tmp23
    _tmp25 = (1/2)*l1
    _tmp26 = _tmp13*_tmp25
    _tmp27 = (1/2)*l2
    _tmp28 = _tmp20*_tmp27
    _tmp29 = _tmp17*_tmp25
    _tmp30 = _tmp23*_tmp27
    _tmp31 = -_tmp28 + _tmp30
    _tmp32 = np.cos(_tmp12)
    _tmp33 = np.cos(_tmp16)
    _tmp34 = np.cos(_tmp19)
    _tmp35 = np.cos(_tmp22)
    _tmp36 = _tmp15*_tmp32 + _tmp15*_tmp33 + _tmp21*_tmp34 + _tmp21*_tmp35
    _tmp37 = _tmp25*_tmp33
    _tmp38 = _tmp27*_tmp35
    _tmp39 = -1/2*_tmp34*l2 + _tmp38
    _tmp40 = l2*np.cos(_tmp18)
    _out_0_1 = _tmp2 - _tmp6
    _out_1_0 = _tmp8 - _tmp9
    _out_2_0 = _tmp24 + _tmp7
    _out_2_1 = (1/2)*_tmp0*r - _tmp24 - _tmp6
    _out_2_2 = -_tmp26 - _tmp28 - _tmp29 - _tmp30
    _out_2_3 = -_tmp26 + _tmp29 + _tmp31
    _out_3_0 = (1/2)*_tmp3*r - _tmp36 - _tmp9
    _out_3_1 = _tmp10 + _tmp36
    _out_3_2 = _tmp25*_tmp32 + _tmp27*_tmp34 + _tmp37 + _tmp38
    _out_3_3 = (1/2)*_tmp32*l1 - _tmp37 - _tmp39
    _out_3_4 = -_tmp39
    _out_4_3 = _tmp40 + l1*np.cos(th2)
    return [_tmp7, _out_0_1, 0, 0, 0, _out_1_0, _tmp10, 0, 0, 0, _out_2_0, _out_2_1, _out_2_2, _out_2_3, _tmp31, _out_3_0, _out_3_1, _out_3_2, _out_3_3, _out_3_4, 0, 0, 0, _out_4_3, _tmp40]


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 5, 5). Operations after CSE: 88.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((5, 5))
    return _batched(_task_decoupling_rows, (_q, _eta, _p,), (5, 5))


def _task_drift_constants(_p):
    """The terms of task_drift that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp4 = (r*r)
    _tmp5 = 1/b
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp8 = 1/(b*b)
    _tmp9 = _tmp4*_tmp8
    _k0 = _tmp9 * l
    _tmp16 = _tmp5*r
    _tmp21 = (1/2)*_tmp9
    _k1 = _tmp4 * _tmp8
    _k2 = _tmp5 * r
    return (_tmp4, _tmp5, _tmp6, _tmp8, _tmp9, _k0, _tmp16, _tmp21, _k1, _k2,)


#: (p, _task_drift_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DRIFT_CONSTANTS = [(None, (), None)]


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _c = _TASK_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_DRIFT_CONSTANTS[0] = (_p[:], _task_drift_constants(_p), None)
    _tmp4, _tmp5, _tmp6, _tmp8, _tmp9, _k0, _tmp16, _tmp21, _k1, _k2, = _c[1]
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = math.cos(phi)
    _tmp10 = _k0 * (-_tmp0 - _tmp1 + 2 * theta_l_dot * theta_r_dot)
    _tmp11 = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6
    _tmp12 = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7
    _tmp13 = phi + th1
    _tmp14 = _tmp13 - th2
    _tmp15 = th1_dot*th2_dot
    _tmp17 = _tmp16*th2_dot
    _tmp18 = _tmp17*theta_l_dot
    _tmp19 = _tmp17*theta_r_dot
    _tmp20 = (th2_dot*th2_dot)
    _tmp22 = _tmp0 * _tmp21 + _tmp1 * _tmp21 + _tmp16 * th1_dot * theta_r_dot + 1 / 2 * _tmp20 - _k1 * theta_l_dot * theta_r_dot - _k2 * th1_dot * theta_l_dot + 1 / 2 * (th1_dot * th1_dot)
    _tmp23 = -_tmp15 + _tmp18 - _tmp19 + _tmp22
    _tmp24 = -_tmp23*l1
    _tmp25 = _tmp13 + th2
    _tmp26 = _tmp15 - _tmp18 + _tmp19 + _tmp22
    _tmp27 = -_tmp26*l1
    _tmp28 = _tmp14 - th3
    _tmp29 = th1_dot*th3_dot
    _tmp30 = _tmp16*th3_dot
    _tmp31 = _tmp30*theta_l_dot
    _tmp32 = _tmp30*theta_r_dot
    _tmp33 = (th3_dot*th3_dot)
    _tmp34 = th2_dot*th3_dot
    _tmp35 = (1/2)*_tmp33 + _tmp34
    _tmp36 = l2*(-_tmp23 + _tmp29 - _tmp31 + _tmp32 - _tmp35)
    _tmp37 = th2 + th3
    _tmp38 = _tmp13 + _tmp37
    _tmp39 = l2*(-_tmp26 - _tmp29 + _tmp31 - _tmp32 - _tmp35)
    _out_2_0 = _tmp11 + _tmp24*math.cos(_tmp14) + _tmp27*math.cos(_tmp25) + _tmp36*math.cos(_tmp28) + _tmp39*math.cos(_tmp38)
    _out_3_0 = _tmp12 + _tmp24*math.sin(_tmp14) + _tmp27*math.sin(_tmp25) + _tmp36*math.sin(_tmp28) + _tmp39*math.sin(_tmp38)
    _out_4_0 = -_tmp20*l1*math.sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp34)*math.sin(_tmp37)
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
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp7 = np.cos(phi)
    _tmp8 = 1/b**2
    _tmp9 = _tmp4*_tmp8
    _tmp10 = _tmp9*l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)
    _tmp11 = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6
    _tmp12 = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7
    _tmp13 = phi + th1
    _tmp14 = _tmp13 - th2
    _tmp15 = th1_dot*th2_dot
    _tmp16 = _tmp5*r
    _tmp17 = _tmp16*th2_dot
    _tmp18 = _tmp17*theta_l_dot
    _tmp19 = _tmp17*theta_r_dot
    _tmp20 = th2_dot**2
    _tmp21 = (1/2)*_tmp9
    _tmp22 = _tmp0*_tmp21 + _tmp1*_tmp21 + _tmp16*th1_dot*theta_r_dot + (1/2)*_tmp20 - _tmp4*_tmp8*theta_l_dot*theta_r_dot - _tmp5*r*th1_dot*theta_l_dot + (1/2)*th1_dot**2
    _tmp23 = -_tmp15 + _tmp18 - _tmp19 + _tmp22
    _tmp24 = -_tmp23*l1
    _tmp25 = _tmp13 + th2
    _tmp26 = _tmp15 - _tmp18 + _tmp19 + _tmp22
    _tmp27 = -_tmp26*l1
    _tmp28 = _tmp14 - th3
    _tmp29 = th1_dot*th3_dot
    _tmp30 = _tmp16*th3_dot
    _tmp31 = _tmp30*theta_l_dot
    _tmp32 = _tmp30*theta_r_dot
    _tmp33 = th3_dot**2
    _tmp34 = th2_dot*th3_dot
    _tmp35 = (1/2)*_tmp33 + _tmp34
    _tmp36 = l2*(-_tmp23 + _tmp29 - _tmp31 + _tmp32 - _tmp35)
    _tmp37 = th2 + th3
    _tmp38 = _tmp13 + _tmp37
    _tmp39 = l2*(-_tmp26 - _tmp29 + _tmp31 - _tmp32 - _tmp35)
    _out_2_0 = _tmp11 + _tmp24*np.cos(_tmp14) + _tmp27*np.cos(_tmp25) + _tmp36*np.cos(_tmp28) + _tmp39*np.cos(_tmp38)
    _out_3_0 = _tmp12 + _tmp24*np.sin(_tmp14) + _tmp27*np.sin(_tmp25) + _tmp36*np.sin(_tmp28) + _tmp39*np.sin(_tmp38)
    _out_4_0 = -_tmp20*l1*np.sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp34)*np.sin(_tmp37)
    return [_tmp11, _tmp12, _out_2_0, _out_3_0, _out_4_0]


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 5). Operations after CSE: 121.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_task_drift_rows, (_q, _eta, _p,), (5,))


def _task_det_decoupling_constants(_p):
    """The terms of task_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _k0 = -l * l1 * l2 * (r * r)
    return (_k0,)


#: (p, _task_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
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
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
    return _batched(_task_det_decoupling_rows, (_q, _eta, _p,), ())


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


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 7). Operations after CSE: 7.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_task_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (7,))[0]
        return _array(_res, _float)
    return _batched(_task_det_factors_rows, (_q, _eta, _p,), (7,))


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


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 7, 6). Operations after CSE: 9.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
        except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
            return _batched(_task_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (7, 6))[0]
        return _array(_res, _float).reshape((7, 6))
    return _batched(_task_det_factors_D_q_rows, (_q, _eta, _p,), (7, 6))


def _task_linearizing_torque_constants(_p):
    """The terms of task_linearizing_torque that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp15 = _tmp1*_tmp4
    _tmp16 = _tmp15*l1
    _tmp24 = _tmp15*l2
    _tmp28 = (1/2)*l1
    _tmp30 = (1/2)*l2
    _tmp50 = (r*r)
    _tmp51 = _tmp4*_tmp50
    _tmp52 = (1/2)*_tmp51
    _tmp53 = 1/(b*b)
    _tmp54 = _tmp50*_tmp53
    _tmp55 = _tmp54*l
    _tmp67 = (1/2)*_tmp54
    _k0 = -_tmp4 * r
    _k1 = _tmp50 * _tmp53
    _tmp91 = l1*m2
    _tmp92 = _tmp91 + lc1*m1
    _tmp96 = lc2*m2
    _tmp100 = (1/2)*I1_xx
    _tmp101 = (1/2)*I1_zz
    _tmp102 = (1/2)*I2_xx
    _tmp103 = (1/2)*I2_zz
    _tmp104 = _tmp53*(l*l)
    _tmp105 = (lc1*lc1)*m1
    _tmp106 = (1/2)*_tmp105
    _tmp107 = (l1*l1)*m2
    _tmp108 = (1/2)*_tmp107
    _tmp109 = (lc2*lc2)*m2
    _tmp110 = (1/2)*_tmp109
    _tmp111 = I0_zz*_tmp53 + It_zz*_tmp53 + _tmp100*_tmp53 + _tmp101*_tmp53 + _tmp102*_tmp53 + _tmp103*_tmp53 + _tmp104*m1 + _tmp104*m2 + _tmp104*mt + _tmp106*_tmp53 + _tmp108*_tmp53 + _tmp110*_tmp53
    _tmp112 = -I2_xx + I2_zz + _tmp109
    _k2 = 1 / 2 * _tmp112
    _tmp117 = _tmp105 + _tmp107
    _tmp118 = -I1_xx + I1_zz + _tmp117
    _k3 = 1 / 2 * _tmp118
    _tmp127 = 2*l
    _tmp128 = _tmp127*_tmp54
    _k4 = _tmp50 * (_tmp111 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp133 = -_tmp112
    _tmp134 = -_tmp118
    _k5 = _tmp50 * (-_tmp111 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp138 = It_zz + _tmp100 + _tmp101 + _tmp102 + _tmp103 + _tmp106 + _tmp108 + _tmp110
    _k6 = _tmp138 * _tmp5
    _tmp160 = _tmp91*lc2
    _tmp166 = I2_yy + _tmp109
    _tmp168 = 2*_tmp4
    _tmp170 = _tmp127*_tmp4
    _k7 = -I2_yz * _tmp168
    _k8 = _tmp127 * (m1 + m2 + mt)
    _k9 = -I1_yz * _tmp168
    _tmp201 = 4*_tmp4
    _tmp203 = _tmp170*_tmp96
    _tmp222 = _tmp170*_tmp92
    _k10 = -I2_yz
    _tmp243 = _tmp92*l
    _tmp244 = _tmp96*l
    _tmp247 = (1/4)*_tmp51
    _k11 = I1_yy + _tmp117
    _s19 = 0*0
    _k12 = -_s19
    _s88 = 0*0
    _s110 = 0*0
    _k13 = -_s110
    _s125 = 0*0
    _s143 = 0*0
    _s189 = 0*0
    _s254 = 0*0
    _s263 = 0*0
    _k14 = -_s125
    _k15 = -_s189
    return (_tmp1, _tmp4, _tmp5, _tmp6, _tmp15, _tmp16, _tmp24, _tmp28, _tmp30, _tmp50, _tmp51, _tmp52, _tmp53, _tmp54, _tmp55, _tmp67, _k0, _k1, _tmp91, _tmp92, _tmp96, _tmp100, _tmp101, _tmp102, _tmp103, _tmp104, _tmp105, _tmp106, _tmp107, _tmp108, _tmp109, _tmp110, _tmp111, _tmp112, _k2, _tmp117, _tmp118, _k3, _tmp127, _tmp128, _k4, _tmp133, _tmp134, _k5, _tmp138, _k6, _tmp160, _tmp166, _tmp168, _tmp170, _k7, _k8, _k9, _tmp201, _tmp203, _tmp222, _k10, _tmp243, _tmp244, _tmp247, _k11, _s19, _k12, _s88, _s110, _k13, _s125, _s143, _s189, _s254, _s263, _k14, _k15,)


#: (p, _task_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _task_linearizing_torque_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _tmp6, _tmp15, _tmp16, _tmp24, _tmp28, _tmp30, _tmp50, _tmp51, _tmp52, _tmp53, _tmp54, _tmp55, _tmp67, _k0, _k1, _tmp91, _tmp92, _tmp96, _tmp100, _tmp101, _tmp102, _tmp103, _tmp104, _tmp105, _tmp106, _tmp107, _tmp108, _tmp109, _tmp110, _tmp111, _tmp112, _k2, _tmp117, _tmp118, _k3, _tmp127, _tmp128, _k4, _tmp133, _tmp134, _k5, _tmp138, _k6, _tmp160, _tmp166, _tmp168, _tmp170, _k7, _k8, _k9, _tmp201, _tmp203, _tmp222, _k10, _tmp243, _tmp244, _tmp247, _k11, _s19, _k12, _s88, _s110, _k13, _s125, _s143, _s189, _s254, _s263, _k14, _k15, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
    _tmp11 = _tmp10 + _tmp9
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
    _tmp27 = _tmp14*_tmp16 + _tmp16*_tmp19 + _tmp23*_tmp24 + _tmp24*_tmp26
    _tmp29 = _tmp14*_tmp28
    _tmp31 = _tmp23*_tmp30
    _tmp32 = _tmp19*_tmp28
    _tmp33 = _tmp26*_tmp30
    _tmp34 = -_tmp31 + _tmp33
    _tmp35 = math.cos(_tmp13)
    _tmp36 = math.cos(_tmp18)
    _tmp37 = math.cos(_tmp22)
    _tmp38 = math.cos(_tmp25)
    _tmp39 = _tmp16*_tmp35 + _tmp16*_tmp36 + _tmp24*_tmp37 + _tmp24*_tmp38
    _tmp40 = _tmp28*_tmp36
    _tmp41 = _tmp30*_tmp38
    _tmp42 = -1/2*_tmp37*l2 + _tmp41
    _tmp43 = math.cos(th2)
    _tmp44 = _tmp43*l1
    _tmp45 = math.cos(_tmp20)
    _tmp46 = _tmp45*l2
    _tmp47 = (theta_l_dot*theta_l_dot)
    _tmp48 = (theta_r_dot*theta_r_dot)
    _tmp49 = _tmp47 - _tmp48
    _tmp56 = _tmp55*(-_tmp47 - _tmp48 + 2*theta_l_dot*theta_r_dot)
    _tmp57 = _tmp0*_tmp56 + _tmp3*_tmp49*_tmp52
    _tmp58 = -_tmp0*_tmp49*_tmp52 + _tmp3*_tmp56
    _tmp59 = th1_dot*th2_dot
    _tmp60 = _tmp5*th2_dot
    _tmp61 = _tmp60*theta_l_dot
    _tmp62 = _tmp60*theta_r_dot
    _tmp63 = (th1_dot*th1_dot)
    _tmp64 = (1/2)*_tmp63
    _tmp65 = (th2_dot*th2_dot)
    _tmp66 = (1/2)*_tmp65
    _tmp68 = _tmp47*_tmp67
    _tmp69 = _tmp48*_tmp67
    _tmp70 = _tmp5*th1_dot
    _tmp71 = _tmp70*theta_r_dot
    _tmp72 = _k0 * th1_dot * theta_l_dot - _k1 * theta_l_dot * theta_r_dot + _tmp64 + _tmp66 + _tmp68 + _tmp69 + _tmp71
    _tmp73 = -_tmp59 + _tmp61 - _tmp62 + _tmp72
    _tmp74 = -_tmp73*l1
    _tmp75 = _tmp59 - _tmp61 + _tmp62 + _tmp72
    _tmp76 = -_tmp75*l1
    _tmp77 = th1_dot*th3_dot
    _tmp78 = _tmp5*th3_dot
    _tmp79 = _tmp78*theta_l_dot
    _tmp80 = _tmp78*theta_r_dot
    _tmp81 = (th3_dot*th3_dot)
    _tmp82 = (1/2)*_tmp81
    _tmp83 = th2_dot*th3_dot
    _tmp84 = _tmp82 + _tmp83
    _tmp85 = l2*(-_tmp73 + _tmp77 - _tmp79 + _tmp80 - _tmp84)
    _tmp86 = l2*(-_tmp75 - _tmp77 + _tmp79 - _tmp80 - _tmp84)
    _tmp87 = math.sin(th2)
    _tmp88 = math.sin(_tmp20)
    _tmp89 = 2*_tmp83
    _tmp90 = math.sin(th1)
    _tmp93 = _tmp43*_tmp92
    _tmp94 = _tmp90*_tmp93
    _tmp95 = _tmp51*_tmp94
    _tmp97 = _tmp45*_tmp96
    _tmp98 = _tmp90*_tmp97
    _tmp99 = _tmp51*_tmp98
    _tmp113 = 2*th2
    _tmp114 = _tmp113 + 2*th3
    _tmp115 = math.cos(_tmp114)
    _tmp116 = _k2 * _tmp115
    _tmp119 = math.cos(_tmp113)
    _tmp120 = _k3 * _tmp119
    _tmp121 = math.sin(_tmp113)
    _tmp122 = I1_xz*_tmp121
    _tmp123 = math.sin(_tmp114)
    _tmp124 = I2_xz*_tmp123
    _tmp125 = math.cos(th1)
    _tmp126 = _tmp125*_tmp93
    _tmp129 = _tmp125*_tmp97
    _tmp130 = 2*_tmp44*_tmp97
    _tmp131 = _tmp122*_tmp54 + _tmp124*_tmp54 + _tmp126*_tmp128 + _tmp128*_tmp129 + _tmp130*_tmp54
    _tmp132 = _tmp116 * _tmp54 + _tmp120 * _tmp54 + _tmp131 + _k4
    _tmp135 = 1 / 2 * _tmp115 * _tmp133 * _tmp50 * _tmp53 + 1 / 2 * _tmp119 * _tmp134 * _tmp50 * _tmp53 - _tmp131 + _k5
    _tmp136 = _tmp1*_tmp94
    _tmp137 = _tmp1*_tmp98
    _tmp139 = _tmp122 * _tmp5 + _tmp124 * _tmp5 + _tmp126 * _tmp6 + _tmp129 * _tmp6 + _tmp130 * _tmp5 + _k6
    _tmp140 = (1/2)*_tmp115*_tmp133*_tmp4*r + (1/2)*_tmp119*_tmp134*_tmp4*r - _tmp136 - _tmp137 - _tmp139
    _tmp141 = _tmp87*_tmp92
    _tmp142 = _tmp1*_tmp125
    _tmp143 = _tmp141*_tmp142
    _tmp144 = _tmp88*_tmp96
    _tmp145 = _tmp142*_tmp144
    _tmp146 = I2_xy*_tmp88
    _tmp147 = I2_yz*_tmp45
    _tmp148 = _tmp144*_tmp90
    _tmp149 = _tmp146*_tmp5 + _tmp147*_tmp5 + _tmp148*_tmp6
    _tmp150 = -_tmp145 + _tmp149
    _tmp151 = I1_xy*_tmp87
    _tmp152 = I1_yz*_tmp43
    _tmp153 = _tmp141*_tmp90
    _tmp154 = _tmp151*_tmp5 + _tmp152*_tmp5 + _tmp153*_tmp6
    _tmp155 = -_tmp143 + _tmp150 + _tmp154
    _tmp156 = _tmp112*_tmp115*_tmp15 + _tmp118*_tmp119*_tmp15 - _tmp136 - _tmp137 + _tmp139
    _tmp157 = _tmp145 + _tmp149
    _tmp158 = -_tmp143 - _tmp154 - _tmp157
    _tmp159 = -_tmp157
    _tmp161 = _tmp160*math.cos(th3)
    _tmp162 = _tmp113 + th3
    _tmp163 = _tmp146 + _tmp147
    _tmp164 = -_tmp151 - _tmp152 - _tmp163
    _tmp165 = -_tmp163
    _tmp167 = _tmp161 + _tmp166
    _tmp169 = I2_xy*_tmp45
    _tmp171 = _tmp170*_tmp98
    _tmp172 = _k7 * _tmp88 + _tmp168 * _tmp169 + _tmp171
    _tmp173 = -_tmp129 + _tmp172
    _tmp174 = _tmp170*_tmp94
    _tmp175 = _tmp126 + _tmp129
    _tmp176 = -_tmp171 - _tmp174 + _tmp175
    _tmp177 = -_tmp176
    _tmp178 = _tmp70*theta_l_dot
    _tmp179 = _tmp92*math.cos(_tmp17)
    _tmp180 = _tmp20 - th1
    _tmp181 = _tmp96*math.cos(_tmp180)
    _tmp182 = _tmp179 + _tmp181
    _tmp183 = _tmp92*math.cos(_tmp12)
    _tmp184 = _tmp96*math.cos(_tmp21)
    _tmp185 = _tmp183 + _tmp184
    _tmp186 = _k8 + _tmp182 + _tmp185
    _tmp187 = theta_l_dot*theta_r_dot
    _tmp188 = _tmp186*_tmp187*_tmp67
    _tmp189 = _tmp144*_tmp44
    _tmp190 = _tmp168*_tmp189
    _tmp191 = _tmp112*_tmp123
    _tmp192 = _tmp191*_tmp4
    _tmp193 = I2_xz*_tmp115
    _tmp194 = 2*_tmp193
    _tmp195 = _tmp194*_tmp4
    _tmp196 = _tmp125*_tmp170
    _tmp197 = _tmp144*_tmp196
    _tmp198 = _tmp148 + _tmp192 - _tmp195 + _tmp197
    _tmp199 = I1_xy*_tmp43
    _tmp200 = _k9 * _tmp87 + _tmp168 * _tmp199
    _tmp202 = math.sin(_tmp21)
    _tmp204 = math.sin(_tmp180)
    _tmp205 = 2*_tmp192 - _tmp193*_tmp201 + _tmp202*_tmp203 + _tmp203*_tmp204
    _tmp206 = -_tmp184 + _tmp205
    _tmp207 = _tmp160*math.sin(th3)
    _tmp208 = _tmp160*math.sin(_tmp162)
    _tmp209 = _tmp168*_tmp208
    _tmp210 = _tmp168*_tmp207 + _tmp209
    _tmp211 = _tmp181 + _tmp206 + _tmp210
    _tmp212 = _tmp211*th3_dot
    _tmp213 = _tmp15*theta_l_dot
    _tmp214 = _tmp15*theta_r_dot
    _tmp215 = _tmp118*_tmp121
    _tmp216 = _tmp215*_tmp4
    _tmp217 = I1_xz*_tmp119
    _tmp218 = 2*_tmp217
    _tmp219 = _tmp218*_tmp4
    _tmp220 = _tmp141*_tmp196
    _tmp221 = math.sin(_tmp17)
    _tmp223 = math.sin(_tmp12)
    _tmp224 = _tmp201*_tmp208 - _tmp201*_tmp217 + 2*_tmp216 - _tmp221*_tmp222 + _tmp222*_tmp223
    _tmp225 = _tmp182 - _tmp183 + _tmp206 + _tmp224
    _tmp226 = _tmp225*th2_dot
    _tmp227 = -_tmp129 - _tmp172
    _tmp228 = _tmp174 + _tmp175
    _tmp229 = _tmp171 + _tmp228
    _tmp230 = _tmp123*_tmp133
    _tmp231 = _tmp148 + _tmp195 - _tmp197 + _tmp230*_tmp4
    _tmp232 = -_tmp181 + _tmp205
    _tmp233 = _tmp184 + _tmp210 + _tmp232
    _tmp234 = _tmp233*th3_dot
    _tmp235 = -_tmp179 + _tmp185 + _tmp224 + _tmp232
    _tmp236 = _tmp235*th2_dot
    _tmp237 = _k10 * _tmp88 + _tmp169
    _tmp238 = -_tmp237
    _tmp239 = 2*_tmp189
    _tmp240 = _tmp191 - _tmp194
    _tmp241 = _tmp207 + _tmp208 + _tmp240
    _tmp242 = 2*_tmp208 + _tmp215 - _tmp218 + _tmp240
    _tmp245 = _tmp202*_tmp244 + _tmp204*_tmp244
    _tmp246 = _tmp187*_tmp54
    _Phi_0_1 = _tmp2 - _tmp7
    _Phi_1_0 = -_tmp10 + _tmp9
    _Phi_2_0 = _tmp27 + _tmp8
    _Phi_2_1 = (1/2)*_tmp0*r - _tmp27 - _tmp7
    _Phi_2_2 = -_tmp29 - _tmp31 - _tmp32 - _tmp33
    _Phi_2_3 = -_tmp29 + _tmp32 + _tmp34
    _Phi_3_0 = -_tmp10 + (1/2)*_tmp3*r - _tmp39
    _Phi_3_1 = _tmp11 + _tmp39
    _Phi_3_2 = _tmp28*_tmp35 + _tmp30*_tmp37 + _tmp40 + _tmp41
    _Phi_3_3 = (1/2)*_tmp35*l1 - _tmp40 - _tmp42
    _Phi_3_4 = -_tmp42
    _Phi_4_3 = _tmp44 + _tmp46
    _drift_2_0 = _tmp35*_tmp76 + _tmp36*_tmp74 + _tmp37*_tmp86 + _tmp38*_tmp85 + _tmp57
    _drift_3_0 = _tmp14*_tmp76 + _tmp19*_tmp74 + _tmp23*_tmp86 + _tmp26*_tmp85 + _tmp58
    _drift_4_0 = -_tmp65*_tmp87*l1 - _tmp88*l2*(_tmp65 + _tmp81 + _tmp89)
    _Mr_0_0 = _tmp132 + _tmp95 + _tmp99
    _Mr_1_1 = _tmp132 - _tmp95 - _tmp99
    _Mr_2_2 = _tmp116 + _tmp120 + _tmp122 + _tmp124 + _tmp138 + _tmp160*math.cos(_tmp162) + _tmp161
    _Mr_3_3 = _k11 + 2 * _tmp161 + _tmp166
    _Vr_0_0 = r*(_tmp173*_tmp82 + _tmp173*_tmp83 + _tmp176*_tmp178 + _tmp177*_tmp64 + _tmp177*_tmp71 - _tmp186*_tmp69 + _tmp188 - _tmp212*_tmp213 + _tmp212*_tmp214 - _tmp213*_tmp226 + _tmp214*_tmp226 + _tmp59*(_tmp153 + _tmp198 + _tmp209 + _tmp216 - _tmp219 + _tmp220) + _tmp66*(-_tmp126 + _tmp173 + _tmp174 + _tmp200) + _tmp77*(_tmp190 + _tmp198))
    _Vr_1_0 = r*(_tmp178*_tmp229 - _tmp186*_tmp68 + _tmp188 + _tmp213*_tmp234 + _tmp213*_tmp236 - _tmp214*_tmp234 - _tmp214*_tmp236 + _tmp227*_tmp82 + _tmp227*_tmp83 - _tmp229*_tmp64 - _tmp229*_tmp71 + _tmp59*(_tmp121*_tmp134*_tmp4 + _tmp153 - _tmp209 + _tmp219 - _tmp220 + _tmp231) + _tmp66*(-_tmp172 - _tmp200 - _tmp228) + _tmp77*(-_tmp190 + _tmp231))
    _Vr_2_0 = _tmp177*_tmp47*_tmp52 - 2*_tmp187*_tmp55*_tmp90*(_tmp93 + _tmp97) + _tmp229*_tmp48*_tmp52 + _tmp238*_tmp81 + _tmp238*_tmp89 + _tmp241*_tmp79 - _tmp241*_tmp80 - _tmp242*_tmp59 + _tmp242*_tmp61 - _tmp242*_tmp62 + _tmp65*(I1_yz*_tmp87 - _tmp199 - _tmp237) + _tmp77*(_tmp194 + _tmp230 - _tmp239)
    _Vr_3_0 = -_tmp178*_tmp242 - _tmp207*_tmp81 - _tmp207*_tmp89 + (1/4)*_tmp225*_tmp4*_tmp47*_tmp50 + (1/4)*_tmp235*_tmp4*_tmp48*_tmp50 + _tmp242*_tmp4*r*th1_dot*theta_r_dot + (1/2)*_tmp242*_tmp63 - _tmp246*(-_tmp221*_tmp243 + _tmp223*_tmp243 + _tmp242 + _tmp245)
    _Vr_4_0 = -_tmp178*_tmp241 + _tmp207*_tmp65 + _tmp211*_tmp247*_tmp47 + _tmp233*_tmp247*_tmp48 + _tmp241*_tmp71 - _tmp246*(_tmp241 + _tmp245) + _tmp64*(_tmp239 + _tmp240)
    _e_0_0 = _v[0] - _tmp57
    _e_1_0 = _v[1] - _tmp58
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _e_4_0 = _v[4] - _drift_4_0
    _s0 = _Phi_2_0*_Phi_2_2
    _s1 = _Phi_2_3*_Phi_3_0
    _s2 = _tmp34*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _Phi_2_0*_Phi_3_2
    _s6 = _Phi_3_0*_Phi_3_3
    _s7 = _Phi_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _Phi_2_0*0
    _s11 = 0*_tmp46
    _s12 = _Phi_3_0*_Phi_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _Phi_2_2*_s4 + _Phi_2_3*_s9 + _tmp34*_s13
    _s15 = _Phi_3_2*_s4 + _Phi_3_3*_s9 + _Phi_3_4*_s13
    _s16 = 0*_s4 + _Phi_4_3*_s9 + _tmp46*_s13
    _s17 = 0*_Phi_2_0
    _s18 = 0*_Phi_3_0
    _s20 = _s18 + _s19
    _s21 = _Phi_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _Phi_2_3*_Phi_3_2
    _s24 = _tmp34*0
    _s25 = _s23 + _s24
    _s26 = _Phi_3_4*_Phi_4_3
    _s27 = -_Phi_3_3*_tmp46 + _s26
    _s28 = -_Phi_2_2*_s22 - _s25 - _s27
    _s29 = _Phi_3_4*0
    _s30 = _Phi_3_2*_Phi_3_3 + _s29
    _s31 = _Phi_3_2*_Phi_4_3
    _s32 = 0*_tmp46
    _s33 = _s31 + _s32
    _s34 = _Phi_3_3*_tmp46 - _s26
    _s35 = -_Phi_2_2*_s34 - _Phi_2_3*_s30 - _tmp34*_s33 - _s22*_s25
    _s36 = -_Phi_2_2 - _s21
    _s37 = _Phi_1_0*_s35 + 0*_s14 + 0*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-0*_s4 - 0*_s9 - 0*_s13)
    _s38 = _Phi_2_0*_Phi_2_1
    _s39 = _Phi_2_2*_Phi_3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _Phi_2_0*_Phi_3_1
    _s42 = _Phi_3_0*_Phi_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _Phi_2_0*0
    _s46 = _Phi_3_0*0
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _Phi_2_1*_s40 + _Phi_2_2*_s44 + _tmp34*_s48
    _s50 = _Phi_3_1*_s40 + _Phi_3_2*_s44 + _Phi_3_4*_s48
    _s51 = 0*_s40 + 0*_s44 + _tmp46*_s48
    _s52 = _tmp11*_Phi_2_0
    _s53 = 0*_Phi_3_0
    _s54 = _s52 + _s53
    _s55 = _Phi_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _Phi_2_2*_Phi_3_1
    _s58 = _tmp34*0
    _s59 = _s57 + _s58
    _s60 = -_Phi_3_2*_tmp46 + _s29
    _s61 = -_Phi_2_1*_s56 - _s59 - _s60
    _s62 = _Phi_3_1*_Phi_3_2
    _s63 = _Phi_3_4*0
    _s64 = _s62 + _s63
    _s65 = _Phi_3_1*0
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _Phi_3_2*_tmp46 - _s29
    _s69 = -_Phi_2_1*_s68 - _Phi_2_2*_s64 - _tmp34*_s67 - _s56*_s59
    _s70 = -_Phi_2_1 - _s55
    _s71 = _Phi_1_0 * _s69 + _tmp11 * _s49 + 0 * _s50 + 0 * _s51 - _s61 * (_k12 - _s54) - _s70 * (-_tmp11 * _s40 - 0 * _s44 - 0 * _s48)
    _s72 = _Phi_2_1*_Phi_2_2
    _s73 = _Phi_2_3*_Phi_3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _Phi_2_1*_Phi_3_2
    _s77 = _Phi_3_1*_Phi_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _Phi_2_1*0
    _s81 = _Phi_3_1*_Phi_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _Phi_2_2*_s75 + _Phi_2_3*_s79 + _tmp34*_s82
    _s84 = _Phi_3_2*_s75 + _Phi_3_3*_s79 + _Phi_3_4*_s82
    _s85 = 0*_s75 + _Phi_4_3*_s79 + _tmp46*_s82
    _s86 = 0*_Phi_2_1
    _s87 = 0*_Phi_3_1
    _s89 = _s87 + _s88
    _s90 = -_tmp11*_s35 - 0*_s83 - 0*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-0*_s75 - 0*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _Phi_2_1*_s91 + _Phi_2_3*_s92 + _tmp34*_s93
    _s95 = _Phi_3_1*_s91 + _Phi_3_3*_s92 + _Phi_3_4*_s93
    _s96 = 0*_s91 + _Phi_4_3*_s92 + _tmp46*_s93
    _s97 = -_Phi_2_1*_s22 - _s27 - _s74
    _s98 = -_Phi_2_1*_s34 - _Phi_2_3*_s78 - _tmp34*_s81 - _s22*_s74
    _s99 = -_Phi_2_1 - _s21
    _s100 = -_Phi_1_0*_s98 - _tmp11*_s94 - 0*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp11*_s91 - 0*_s92 - 0*_s93)
    _s101 = _Phi_2_3*0
    _s102 = _s101 + _s39
    _s103 = _Phi_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_Phi_4_3
    _s106 = _s105 + _s47
    _s107 = _Phi_2_1*_s102 + _Phi_2_2*_s104 + _Phi_2_3*_s106
    _s108 = _Phi_3_1*_s102 + _Phi_3_2*_s104 + _Phi_3_3*_s106
    _s109 = 0*_s102 + 0*_s104 + _Phi_4_3*_s106
    _s111 = _Phi_3_2 + _Phi_4_3
    _s112 = -_s111
    _s113 = _Phi_2_3*0
    _s114 = _s113 + _s57
    _s115 = _Phi_3_3*0
    _s116 = -_Phi_3_2*_Phi_4_3 + _s115
    _s117 = -_Phi_2_1*_s112 - _s114 - _s116
    _s118 = _Phi_3_3*0 + _s62
    _s119 = 0*_Phi_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_Phi_2_1*_s121 - _Phi_2_2*_s118 - _Phi_2_3*_s120 - _s112*_s114
    _s123 = -_Phi_2_1 - _s111
    _s124 = -_Phi_1_0 * _s122 - _tmp11 * _s107 - 0 * _s108 - 0 * _s109 + _s117 * (_k13 - _s54) + _s123 * (-_tmp11 * _s102 - 0 * _s104 - 0 * _s106)
    _s126 = 0*_Phi_3_1 + _s125
    _s127 = _tmp11*0
    _s128 = 0*_Phi_2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _tmp11*_Phi_2_2
    _s132 = _Phi_2_1*_Phi_2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _tmp11*0
    _s136 = _Phi_2_1*_Phi_4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = 0*_tmp11
    _s139 = 0*_Phi_2_1 + _s138
    _s140 = _Phi_2_3 + _tmp46
    _s141 = -_s140
    _s142 = 0*_Phi_2_2
    _s144 = _s142 + _s143
    _s145 = _tmp34*_Phi_4_3
    _s146 = -_Phi_2_3*_tmp46 + _s145
    _s147 = -0*_s141 - _s144 - _s146
    _s148 = _Phi_2_2*_Phi_2_3
    _s149 = _Phi_2_2*_Phi_4_3
    _s150 = _Phi_2_3*_tmp46 - _s145
    _s151 = -0*_s150 - 0*(_s148 + _s24) - 0*(_s149 + _s32) - _s141*_s144
    _s152 = -0 - _s140
    _s153 = _s127 + _s89
    _s154 = _tmp11*_Phi_3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = 0*_Phi_3_2 + _s143
    _s158 = -0*_s22 - _s157 - _s27
    _s159 = -0*_s34 - 0*_s30 - 0*_s33 - _s157*_s22
    _s160 = -0 - _s21
    _s161 = 0*_Phi_3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _tmp34*_Phi_3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _Phi_3_1*_Phi_3_4
    _s168 = _Phi_2_1*_Phi_3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _Phi_2_3 + _Phi_3_4
    _s171 = -_s170
    _s172 = 0*_Phi_3_2 + _s142
    _s173 = _tmp34*_Phi_3_3
    _s174 = -_Phi_2_3*_Phi_3_4 + _s173
    _s175 = -0*_s171 - _s172 - _s174
    _s176 = _tmp34*_Phi_3_2
    _s177 = _Phi_2_2*_Phi_3_3
    _s178 = _Phi_2_3*_Phi_3_4 - _s173
    _s179 = -0*_s178 - 0*(_s148 + _s176) - 0*(_Phi_3_2*_Phi_3_4 + _s177) - _s171*_s172
    _s180 = -0 - _s170
    _s181 = _Phi_1_0*0
    _s182 = _s181 + _s20
    _s183 = _Phi_1_0*_Phi_3_2
    _s184 = _s183 + _s8
    _s185 = _Phi_1_0*0
    _s186 = _s12 + _s185
    _s187 = 0*_Phi_1_0
    _s188 = 0*_Phi_3_0
    _s190 = _s188 + _s189
    _s191 = 0*_Phi_3_0
    _s192 = 0*_Phi_2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _tmp34*_Phi_3_0
    _s196 = _Phi_2_0*_Phi_2_3
    _s197 = _Phi_1_0*_Phi_2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _Phi_3_0*_Phi_3_4
    _s200 = _Phi_2_0*_Phi_3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = 0*_Phi_3_0
    _s203 = 0*_Phi_2_0
    _s204 = _s187 + _s203
    _s205 = 0*_Phi_2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _Phi_2_0*_Phi_4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _Phi_0_1*_Phi_2_0
    _s211 = _Phi_1_0*_tmp11
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _Phi_1_0*_Phi_2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _Phi_1_0*0
    _s218 = _s208 + _s217
    _s219 = _Phi_0_1*_Phi_1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _Phi_1_0*_Phi_3_1
    _s223 = _s222 + _s8
    _s224 = _s12 + _s217
    _s225 = _s191 + _s212
    _s226 = _s195 + _s215
    _s227 = _s200 + _s222
    _s228 = _s19 + _s211
    _s229 = _s228 + _s53
    _s230 = _s222 + _s42
    _s231 = _s230 + _s7
    _s232 = _s11 + _s217
    _s233 = _s232 + _s46
    _s234 = 0*_Phi_3_0
    _s235 = _s189 + _s234
    _s236 = 0*_Phi_3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _Phi_2_2 + _Phi_3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _Phi_2_2 + _tmp46
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _Phi_2_2 + _Phi_4_3
    _s261 = -_s260
    _s262 = _Phi_2_3*0
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _Phi_2_2 + _Phi_3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _tmp8*_s90 + _Phi_0_1*_s37 + 0*_s100 + 0*_s71 + 0*_s124
    _inv = 1/_det
    _uu_0_0 = _inv * (_e_0_0 * _s90 + _e_1_0 * (_Phi_0_1 * _s35 + 0 * _s83 + 0 * _s84 + 0 * _s85 - _s28 * (-0 * _Phi_2_1 - _s126) - _s36 * (-0 * _s75 - 0 * _s79 - 0 * _s82)) + _e_2_0 * (-_Phi_0_1 * _s159 - 0 * (0 * _s153 + 0 * _s155 + 0 * _s156) - 0 * (_Phi_3_2 * _s153 + _Phi_3_3 * _s155 + _Phi_3_4 * _s156) - 0 * (0 * _s153 + _Phi_4_3 * _s155 + _tmp46 * _s156) + _s158 * (-_s126 - _s138) + _s160 * (-0 * _s153 - 0 * _s155 - 0 * _s156)) + _e_3_0 * (_Phi_0_1 * _s151 + 0 * (0 * _s130 + 0 * _s134 + 0 * _s137) + 0 * (_Phi_2_2 * _s130 + _Phi_2_3 * _s134 + _tmp34 * _s137) + 0 * (0 * _s130 + _Phi_4_3 * _s134 + _tmp46 * _s137) - _s147 * (_k14 - _s139) - _s152 * (-0 * _s130 - 0 * _s134 - 0 * _s137)) + _e_4_0 * (-_Phi_0_1 * _s179 - 0 * (0 * _s163 + 0 * _s166 + 0 * _s169) - 0 * (_Phi_2_2 * _s163 + _Phi_2_3 * _s166 + _tmp34 * _s169) - 0 * (_Phi_3_2 * _s163 + _Phi_3_3 * _s166 + _Phi_3_4 * _s169) + _s175 * (-0 * _Phi_3_1 - _s139) + _s180 * (-0 * _s163 - 0 * _s166 - 0 * _s169)))
    _uu_1_0 = _inv * (_e_0_0 * _s37 + _e_1_0 * (-_tmp8 * _s35 - 0 * _s14 - 0 * _s15 - 0 * _s16 + _s28 * (-_s190 - _s205) + _s36 * (-0 * _s4 - 0 * _s9 - 0 * _s13)) + _e_2_0 * (_tmp8 * _s159 + 0 * (0 * _s182 + 0 * _s184 + 0 * _s186) + 0 * (_Phi_3_2 * _s182 + _Phi_3_3 * _s184 + _Phi_3_4 * _s186) + 0 * (0 * _s182 + _Phi_4_3 * _s184 + _tmp46 * _s186) - _s158 * (-_s187 - _s190) - _s160 * (-0 * _s182 - 0 * _s184 - 0 * _s186)) + _e_3_0 * (-_tmp8 * _s151 - 0 * (0 * _s206 + 0 * _s207 + 0 * _s209) - 0 * (_Phi_2_2 * _s206 + _Phi_2_3 * _s207 + _tmp34 * _s209) - 0 * (0 * _s206 + _Phi_4_3 * _s207 + _tmp46 * _s209) + _s147 * (_k15 - _s204) + _s152 * (-0 * _s206 - 0 * _s207 - 0 * _s209)) + _e_4_0 * (_tmp8 * _s179 + 0 * (0 * _s194 + 0 * _s198 + 0 * _s201) + 0 * (_Phi_2_2 * _s194 + _Phi_2_3 * _s198 + _tmp34 * _s201) + 0 * (_Phi_3_2 * _s194 + _Phi_3_3 * _s198 + _Phi_3_4 * _s201) - _s175 * (-_s202 - _s204) - _s180 * (-0 * _s194 - 0 * _s198 - 0 * _s201)))
    _uu_2_0 = _inv * (_e_0_0 * _s100 + _e_1_0 * (_tmp8 * _s98 + _Phi_0_1 * _s94 + 0 * _s95 + 0 * _s96 - _s97 * (-_s190 - _s210) - _s99 * (-_Phi_0_1 * _s91 - 0 * _s92 - 0 * _s93)) + _e_2_0 * (-_tmp8 * (-_tmp11 * _s34 - 0 * _s78 - 0 * _s81 - _s22 * _s89) - _Phi_0_1 * (_tmp11 * _s221 + 0 * _s223 + 0 * _s224) - 0 * (_Phi_3_1 * _s221 + _Phi_3_3 * _s223 + _Phi_3_4 * _s224) - 0 * (0 * _s221 + _Phi_4_3 * _s223 + _tmp46 * _s224) + (-_tmp11 - _s21) * (-_Phi_0_1 * _s221 - 0 * _s223 - 0 * _s224) + (-_s190 - _s219) * (-_tmp11 * _s22 - _s27 - _s89)) + _e_3_0 * (_tmp8 * (-_tmp11 * _s150 - 0 * _s133 - 0 * _s136 - _s129 * _s141) + _Phi_0_1 * (_tmp11 * _s213 + 0 * _s216 + 0 * _s218) + 0 * (_Phi_2_1 * _s213 + _Phi_2_3 * _s216 + _tmp34 * _s218) + 0 * (0 * _s213 + _Phi_4_3 * _s216 + _tmp46 * _s218) - (-_tmp11 - _s140) * (-_Phi_0_1 * _s213 - 0 * _s216 - 0 * _s218) - (_k15 - _s220) * (-_tmp11 * _s141 - _s129 - _s146)) + _e_4_0 * (-_tmp8 * (-_tmp11 * _s178 - 0 * _s165 - 0 * _s168 - _s162 * _s171) - _Phi_0_1 * (_tmp11 * _s225 + 0 * _s226 + 0 * _s227) - 0 * (_Phi_2_1 * _s225 + _Phi_2_3 * _s226 + _tmp34 * _s227) - 0 * (_Phi_3_1 * _s225 + _Phi_3_3 * _s226 + _Phi_3_4 * _s227) + (-_tmp11 - _s170) * (-_Phi_0_1 * _s225 - 0 * _s226 - 0 * _s227) + (-_s202 - _s220) * (-_tmp11 * _s171 - _s162 - _s174)))
    _uu_3_0 = _inv * (_e_0_0 * _s71 + _e_1_0 * (-_tmp8 * _s69 - _Phi_0_1 * _s49 - 0 * _s50 - 0 * _s51 + _s61 * (-_s210 - _s235) + _s70 * (-_Phi_0_1 * _s40 - 0 * _s44 - 0 * _s48)) + _e_2_0 * (_tmp8 * (-_tmp11 * _s68 - 0 * _s64 - 0 * _s67 - _s237 * _s56) + _Phi_0_1 * (_tmp11 * _s229 + 0 * _s231 + 0 * _s233) + 0 * (_Phi_3_1 * _s229 + _Phi_3_2 * _s231 + _Phi_3_4 * _s233) + 0 * (0 * _s229 + 0 * _s231 + _tmp46 * _s233) - (-_tmp11 - _s55) * (-_Phi_0_1 * _s229 - 0 * _s231 - 0 * _s233) - (-_s219 - _s235) * (-_tmp11 * _s56 - _s237 - _s60)) + _e_3_0 * (-_tmp8 * (-_tmp11 * (_Phi_2_2 * _tmp46 - _s24) - 0 * (_s58 + _s72) - 0 * (_s66 + _s80) - _s252 * _s253) - _Phi_0_1 * (_tmp11 * _s248 + 0 * _s249 + 0 * _s250) - 0 * (_Phi_2_1 * _s248 + _Phi_2_2 * _s249 + _tmp34 * _s250) - 0 * (0 * _s248 + 0 * _s249 + _tmp46 * _s250) + (-_tmp11 - _s251) * (-_Phi_0_1 * _s248 - 0 * _s249 - 0 * _s250) + (_k15 - _s244) * (-_tmp11 * _s252 + _Phi_2_2 * _tmp46 - _s24 - _s253)) + _e_4_0 * (_tmp8 * (-_tmp11 * (_Phi_2_2 * _Phi_3_4 - _s176) - 0 * (_s164 + _s72) - 0 * (_s167 + _s76) - _s246 * _s247) + _Phi_0_1 * (_tmp11 * _s239 + 0 * _s241 + 0 * _s243) + 0 * (_Phi_2_1 * _s239 + _Phi_2_2 * _s241 + _tmp34 * _s243) + 0 * (_Phi_3_1 * _s239 + _Phi_3_2 * _s241 + _Phi_3_4 * _s243) - (-_tmp11 - _s245) * (-_Phi_0_1 * _s239 - 0 * _s241 - 0 * _s243) - (-_s202 - _s244) * (-_tmp11 * _s246 + _Phi_2_2 * _Phi_3_4 - _s176 - _s247)))
    _uu_4_0 = _inv*(_e_0_0*_s124 + _e_1_0*(_tmp8*_s122 + _Phi_0_1*_s107 + 0*_s108 + 0*_s109 - _s117*(-_s210 - _s255) - _s123*(-_Phi_0_1*_s102 - 0*_s104 - 0*_s106)) + _e_2_0*(-_tmp8*(-_tmp11*_s121 - 0*_s118 - 0*_s120 - _s112*_s268) - _Phi_0_1*(_tmp11*_s265 + 0*_s266 + 0*_s267) - 0*(_Phi_3_1*_s265 + _Phi_3_2*_s266 + _Phi_3_3*_s267) - 0*(0*_s265 + 0*_s266 + _Phi_4_3*_s267) + (-_tmp11 - _s111)*(-_Phi_0_1*_s265 - 0*_s266 - 0*_s267) + (-_s219 - _s255)*(-_tmp11*_s112 - _s116 - _s268)) + _e_3_0*(_tmp8*(-_tmp11*(_s149 - _s262) - 0*(_s113 + _s72) - 0*(_s119 + _s80) - _s261*_s264) + _Phi_0_1*(_tmp11*_s256 + 0*_s257 + 0*_s259) + 0*(_Phi_2_1*_s256 + _Phi_2_2*_s257 + _Phi_2_3*_s259) + 0*(0*_s256 + 0*_s257 + _Phi_4_3*_s259) - (-_tmp11 - _s260)*(-_Phi_0_1*_s256 - 0*_s257 - 0*_s259) - (-_s244 - _s254)*(-_tmp11*_s261 + _Phi_2_2*_Phi_4_3 - _s262 - _s264)) + _e_4_0*(-_tmp8*(-_tmp11*(_s177 - _s23) - 0*(_s72 + _s73) - 0*(_s76 + _s77) - _s273*_s274) - _Phi_0_1*(_tmp11*_s269 + 0*_s270 + 0*_s271) - 0*(_Phi_2_1*_s269 + _Phi_2_2*_s270 + _Phi_2_3*_s271) - 0*(_Phi_3_1*_s269 + _Phi_3_2*_s270 + _Phi_3_3*_s271) + (-_tmp11 - _s272)*(-_Phi_0_1*_s269 - 0*_s270 - 0*_s271) + (-_s188 - _s244)*(-_tmp11*_s273 + _Phi_2_2*_Phi_3_3 - _s23 - _s274)))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp135*_uu_1_0 + _tmp140*_uu_2_0 + _tmp155*_uu_3_0 + _tmp150*_uu_4_0
    _Mu_1_0 = _tmp135*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp156*_uu_2_0 + _tmp158*_uu_3_0 + _tmp159*_uu_4_0
    _Mu_2_0 = _tmp140*_uu_0_0 + _tmp156*_uu_1_0 + _Mr_2_2*_uu_2_0 + _tmp164*_uu_3_0 + _tmp165*_uu_4_0
    _Mu_3_0 = _tmp155*_uu_0_0 + _tmp158*_uu_1_0 + _tmp164*_uu_2_0 + _Mr_3_3*_uu_3_0 + _tmp167*_uu_4_0
    _Mu_4_0 = _tmp150*_uu_0_0 + _tmp159*_uu_1_0 + _tmp165*_uu_2_0 + _tmp167*_uu_3_0 + _tmp166*_uu_4_0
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
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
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
    _tmp11 = _tmp10 + _tmp9
    _tmp12 = th1 + th2
    _tmp13 = _tmp12 + phi
    _tmp14 = np.sin(_tmp13)
    _tmp15 = _tmp1*_tmp4
    _tmp16 = _tmp15*l1
    _tmp17 = th1 - th2
    _tmp18 = _tmp17 + phi
    _tmp19 = np.sin(_tmp18)
    _tmp20 = th2 + th3
    _tmp21 = _tmp20 + th1
    _tmp22 = _tmp21 + phi
    _tmp23 = np.sin(_tmp22)
    _tmp24 = _tmp15*l2
    _tmp25 = _tmp18 - th3
    _tmp26 = np.sin(_tmp25)
    _tmp27 = _tmp14*_tmp16 + _tmp16*_tmp19 + _tmp23*_tmp24 + _tmp24*_tmp26
    _tmp28 = (1/2)*l1
    _tmp29 = _tmp14*_tmp28
    _tmp30 = (1/2)*l2
    _tmp31 = _tmp23*_tmp30
    _tmp32 = _tmp19*_tmp28
    _tmp33 = _tmp26*_tmp30
    _tmp34 = -_tmp31 + _tmp33
    _tmp35 = np.cos(_tmp13)
    _tmp36 = np.cos(_tmp18)
    _tmp37 = np.cos(_tmp22)
    _tmp38 = np.cos(_tmp25)
    _tmp39 = _tmp16*_tmp35 + _tmp16*_tmp36 + _tmp24*_tmp37 + _tmp24*_tmp38
    _tmp40 = _tmp28*_tmp36
    _tmp41 = _tmp30*_tmp38
    _tmp42 = -1/2*_tmp37*l2 + _tmp41
    _tmp43 = np.cos(th2)
    _tmp44 = _tmp43*l1
    _tmp45 = np.cos(_tmp20)
    _tmp46 = _tmp45*l2
    _tmp47 = theta_l_dot**2
    _tmp48 = theta_r_dot**2
    _tmp49 = _tmp47 - _tmp48
    _tmp50 = r**2
    _tmp51 = _tmp4*_tmp50
    _tmp52 = (1/2)*_tmp51
    _tmp53 = 1/b**2
    _tmp54 = _tmp50*_tmp53
    _tmp55 = _tmp54*l
    _tmp56 = _tmp55*(-_tmp47 - _tmp48 + 2*theta_l_dot*theta_r_dot)
    _tmp57 = _tmp0*_tmp56 + _tmp3*_tmp49*_tmp52
    _tmp58 = -_tmp0*_tmp49*_tmp52 + _tmp3*_tmp56
    _tmp59 = th1_dot*th2_dot
    _tmp60 = _tmp5*th2_dot
    _tmp61 = _tmp60*theta_l_dot
    _tmp62 = _tmp60*theta_r_dot
    _tmp63 = th1_dot**2
    _tmp64 = (1/2)*_tmp63
    _tmp65 = th2_dot**2
    _tmp66 = (1/2)*_tmp65
    _tmp67 = (1/2)*_tmp54
    _tmp68 = _tmp47*_tmp67
    _tmp69 = _tmp48*_tmp67
    _tmp70 = _tmp5*th1_dot
    _tmp71 = _tmp70*theta_r_dot
    _tmp72 = -_tmp4*r*th1_dot*theta_l_dot - _tmp50*_tmp53*theta_l_dot*theta_r_dot + _tmp64 + _tmp66 + _tmp68 + _tmp69 + _tmp71
    _tmp73 = -_tmp59 + _tmp61 - _tmp62 + _tmp72
    _tmp74 = -_tmp73*l1
    _tmp75 = _tmp59 - _tmp61 + _tmp62 + _tmp72
    _tmp76 = -_tmp75*l1
    _tmp77 = th1_dot*th3_dot
    _tmp78 = _tmp5*th3_dot
    _tmp79 = _tmp78*theta_l_dot
    _tmp80 = _tmp78*theta_r_dot
    _tmp81 = th3_dot**2
    _tmp82 = (1/2)*_tmp81
    _tmp83 = th2_dot*th3_dot
    _tmp84 = _tmp82 + _tmp83
    _tmp85 = l2*(-_tmp73 + _tmp77 - _tmp79 + _tmp80 - _tmp84)
    _tmp86 = l2*(-_tmp75 - _tmp77 + _tmp79 - _tmp80 - _tmp84)
    _tmp87 = np.sin(th2)
    _tmp88 = np.sin(_tmp20)
    _tmp89 = 2*_tmp83
    _tmp90 = np.sin(th1)
    _tmp91 = l1*m2
    _tmp92 = _tmp91 + lc1*m1
    _tmp93 = _tmp43*_tmp92
    _tmp94 = _tmp90*_tmp93
    _tmp95 = _tmp51*_tmp94
    _tmp96 = lc2*m2
    _tmp97 = _tmp45*_tmp96
    _tmp98 = _tmp90*_tmp97
    _tmp99 = _tmp51*_tmp98
    _tmp100 = (1/2)*I1_xx
    _tmp101 = (1/2)*I1_zz
    _tmp102 = (1/2)*I2_xx
    _tmp103 = (1/2)*I2_zz
    _tmp104 = _tmp53*l**2
    _tmp105 = lc1**2*m1
    _tmp106 = (1/2)*_tmp105
    _tmp107 = l1**2*m2
    _tmp108 = (1/2)*_tmp107
    _tmp109 = lc2**2*m2
    _tmp110 = (1/2)*_tmp109
    _tmp111 = I0_zz*_tmp53 + It_zz*_tmp53 + _tmp100*_tmp53 + _tmp101*_tmp53 + _tmp102*_tmp53 + _tmp103*_tmp53 + _tmp104*m1 + _tmp104*m2 + _tmp104*mt + _tmp106*_tmp53 + _tmp108*_tmp53 + _tmp110*_tmp53
    _tmp112 = -I2_xx + I2_zz + _tmp109
    _tmp113 = 2*th2
    _tmp114 = _tmp113 + 2*th3
    _tmp115 = np.cos(_tmp114)
    _tmp116 = (1/2)*_tmp112*_tmp115
    _tmp117 = _tmp105 + _tmp107
    _tmp118 = -I1_xx + I1_zz + _tmp117
    _tmp119 = np.cos(_tmp113)
    _tmp120 = (1/2)*_tmp118*_tmp119
    _tmp121 = np.sin(_tmp113)
    _tmp122 = I1_xz*_tmp121
    _tmp123 = np.sin(_tmp114)
    _tmp124 = I2_xz*_tmp123
    _tmp125 = np.cos(th1)
    _tmp126 = _tmp125*_tmp93
    _tmp127 = 2*l
    _tmp128 = _tmp127*_tmp54
    _tmp129 = _tmp125*_tmp97
    _tmp130 = 2*_tmp44*_tmp97
    _tmp131 = _tmp122*_tmp54 + _tmp124*_tmp54 + _tmp126*_tmp128 + _tmp128*_tmp129 + _tmp130*_tmp54
    _tmp132 = _tmp116*_tmp54 + _tmp120*_tmp54 + _tmp131 + _tmp50*(_tmp111 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp133 = -_tmp112
    _tmp134 = -_tmp118
    _tmp135 = (1/2)*_tmp115*_tmp133*_tmp50*_tmp53 + (1/2)*_tmp119*_tmp134*_tmp50*_tmp53 - _tmp131 + _tmp50*(-_tmp111 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp136 = _tmp1*_tmp94
    _tmp137 = _tmp1*_tmp98
    _tmp138 = It_zz + _tmp100 + _tmp101 + _tmp102 + _tmp103 + _tmp106 + _tmp108 + _tmp110
    _tmp139 = _tmp122*_tmp5 + _tmp124*_tmp5 + _tmp126*_tmp6 + _tmp129*_tmp6 + _tmp130*_tmp5 + _tmp138*_tmp5
    _tmp140 = (1/2)*_tmp115*_tmp133*_tmp4*r + (1/2)*_tmp119*_tmp134*_tmp4*r - _tmp136 - _tmp137 - _tmp139
    _tmp141 = _tmp87*_tmp92
    _tmp142 = _tmp1*_tmp125
    _tmp143 = _tmp141*_tmp142
    _tmp144 = _tmp88*_tmp96
    _tmp145 = _tmp142*_tmp144
    _tmp146 = I2_xy*_tmp88
    _tmp147 = I2_yz*_tmp45
    _tmp148 = _tmp144*_tmp90
    _tmp149 = _tmp146*_tmp5 + _tmp147*_tmp5 + _tmp148*_tmp6
    _tmp150 = -_tmp145 + _tmp149
    _tmp151 = I1_xy*_tmp87
    _tmp152 = I1_yz*_tmp43
    _tmp153 = _tmp141*_tmp90
    _tmp154 = _tmp151*_tmp5 + _tmp152*_tmp5 + _tmp153*_tmp6
    _tmp155 = -_tmp143 + _tmp150 + _tmp154
    _tmp156 = _tmp112*_tmp115*_tmp15 + _tmp118*_tmp119*_tmp15 - _tmp136 - _tmp137 + _tmp139
    _tmp157 = _tmp145 + _tmp149
    _tmp158 = -_tmp143 - _tmp154 - _tmp157
    _tmp159 = -_tmp157
    _tmp160 = _tmp91*lc2
    _tmp161 = _tmp160*np.cos(th3)
    _tmp162 = _tmp113 + th3
    _tmp163 = _tmp146 + _tmp147
    _tmp164 = -_tmp151 - _tmp152 - _tmp163
    _tmp165 = -_tmp163
    _tmp166 = I2_yy + _tmp109
    _tmp167 = _tmp161 + _tmp166
    _tmp168 = 2*_tmp4
    _tmp169 = I2_xy*_tmp45
    _tmp170 = _tmp127*_tmp4
    _tmp171 = _tmp170*_tmp98
    _tmp172 = -I2_yz*_tmp168*_tmp88 + _tmp168*_tmp169 + _tmp171
    _tmp173 = -_tmp129 + _tmp172
    _tmp174 = _tmp170*_tmp94
    _tmp175 = _tmp126 + _tmp129
    _tmp176 = -_tmp171 - _tmp174 + _tmp175
    _tmp177 = -_tmp176
    _tmp178 = _tmp70*theta_l_dot
    _tmp179 = _tmp92*np.cos(_tmp17)
    _tmp180 = _tmp20 - th1
    _tmp181 = _tmp96*np.cos(_tmp180)
    _tmp182 = _tmp179 + _tmp181
    _tmp183 = _tmp92*np.cos(_tmp12)
    _tmp184 = _tmp96*np.cos(_tmp21)
    _tmp185 = _tmp183 + _tmp184
    _tmp186 = _tmp127*(m1 + m2 + mt) + _tmp182 + _tmp185
    _tmp187 = theta_l_dot*theta_r_dot
    _tmp188 = _tmp186*_tmp187*_tmp67
    _tmp189 = _tmp144*_tmp44
    _tmp190 = _tmp168*_tmp189
    _tmp191 = _tmp112*_tmp123
    _tmp192 = _tmp191*_tmp4
    _tmp193 = I2_xz*_tmp115
    _tmp194 = 2*_tmp193
    _tmp195 = _tmp194*_tmp4
    _tmp196 = _tmp125*_tmp170
    _tmp197 = _tmp144*_tmp196
    _tmp198 = _tmp148 + _tmp192 - _tmp195 + _tmp197
    _tmp199 = I1_xy*_tmp43
    _tmp200 = -I1_yz*_tmp168*_tmp87 + _tmp168*_tmp199
    _tmp201 = 4*_tmp4
    _tmp202 = np.sin(_tmp21)
    _tmp203 = _tmp170*_tmp96
    _tmp204 = np.sin(_tmp180)
    _tmp205 = 2*_tmp192 - _tmp193*_tmp201 + _tmp202*_tmp203 + _tmp203*_tmp204
    _tmp206 = -_tmp184 + _tmp205
    _tmp207 = _tmp160*np.sin(th3)
    _tmp208 = _tmp160*np.sin(_tmp162)
    _tmp209 = _tmp168*_tmp208
    _tmp210 = _tmp168*_tmp207 + _tmp209
    _tmp211 = _tmp181 + _tmp206 + _tmp210
    _tmp212 = _tmp211*th3_dot
    _tmp213 = _tmp15*theta_l_dot
    _tmp214 = _tmp15*theta_r_dot
    _tmp215 = _tmp118*_tmp121
    _tmp216 = _tmp215*_tmp4
    _tmp217 = I1_xz*_tmp119
    _tmp218 = 2*_tmp217
    _tmp219 = _tmp218*_tmp4
    _tmp220 = _tmp141*_tmp196
    _tmp221 = np.sin(_tmp17)
    _tmp222 = _tmp170*_tmp92
    _tmp223 = np.sin(_tmp12)
    _tmp224 = _tmp201*_tmp208 - _tmp201*_tmp217 + 2*_tmp216 - _tmp221*_tmp222 + _tmp222*_tmp223
    _tmp225 = _tmp182 - _tmp183 + _tmp206 + _tmp224
    _tmp226 = _tmp225*th2_dot
    _tmp227 = -_tmp129 - _tmp172
    _tmp228 = _tmp174 + _tmp175
    _tmp229 = _tmp171 + _tmp228
    _tmp230 = _tmp123*_tmp133
    _tmp231 = _tmp148 + _tmp195 - _tmp197 + _tmp230*_tmp4
    _tmp232 = -_tmp181 + _tmp205
    _tmp233 = _tmp184 + _tmp210 + _tmp232
    _tmp234 = _tmp233*th3_dot
    _tmp235 = -_tmp179 + _tmp185 + _tmp224 + _tmp232
    _tmp236 = _tmp235*th2_dot
    _tmp237 = -I2_yz*_tmp88 + _tmp169
    _tmp238 = -_tmp237
    _tmp239 = 2*_tmp189
    _tmp240 = _tmp191 - _tmp194
    _tmp241 = _tmp207 + _tmp208 + _tmp240
    _tmp242 = 2*_tmp208 + _tmp215 - _tmp218 + _tmp240
    _tmp243 = _tmp92*l
    _tmp244 = _tmp96*l
    _tmp245 = _tmp202*_tmp244 + _tmp204*_tmp244
    _tmp246 = _tmp187*_tmp54
    _tmp247 = (1/4)*_tmp51
    _Phi_0_1 = _tmp2 - _tmp7
    _Phi_1_0 = -_tmp10 + _tmp9
    _Phi_2_0 = _tmp27 + _tmp8
    _Phi_2_1 = (1/2)*_tmp0*r - _tmp27 - _tmp7
    _Phi_2_2 = -_tmp29 - _tmp31 - _tmp32 - _tmp33
    _Phi_2_3 = -_tmp29 + _tmp32 + _tmp34
    _Phi_3_0 = -_tmp10 + (1/2)*_tmp3*r - _tmp39
    _Phi_3_1 = _tmp11 + _tmp39
    _Phi_3_2 = _tmp28*_tmp35 + _tmp30*_tmp37 + _tmp40 + _tmp41
    _Phi_3_3 = (1/2)*_tmp35*l1 - _tmp40 - _tmp42
    _Phi_3_4 = -_tmp42
    _Phi_4_3 = _tmp44 + _tmp46
    _drift_2_0 = _tmp35*_tmp76 + _tmp36*_tmp74 + _tmp37*_tmp86 + _tmp38*_tmp85 + _tmp57
    _drift_3_0 = _tmp14*_tmp76 + _tmp19*_tmp74 + _tmp23*_tmp86 + _tmp26*_tmp85 + _tmp58
    _drift_4_0 = -_tmp65*_tmp87*l1 - _tmp88*l2*(_tmp65 + _tmp81 + _tmp89)
    _Mr_0_0 = _tmp132 + _tmp95 + _tmp99
    _Mr_1_1 = _tmp132 - _tmp95 - _tmp99
    _Mr_2_2 = _tmp116 + _tmp120 + _tmp122 + _tmp124 + _tmp138 + _tmp160*np.cos(_tmp162) + _tmp161
    _Mr_3_3 = I1_yy + _tmp117 + 2*_tmp161 + _tmp166
    _Vr_0_0 = r*(_tmp173*_tmp82 + _tmp173*_tmp83 + _tmp176*_tmp178 + _tmp177*_tmp64 + _tmp177*_tmp71 - _tmp186*_tmp69 + _tmp188 - _tmp212*_tmp213 + _tmp212*_tmp214 - _tmp213*_tmp226 + _tmp214*_tmp226 + _tmp59*(_tmp153 + _tmp198 + _tmp209 + _tmp216 - _tmp219 + _tmp220) + _tmp66*(-_tmp126 + _tmp173 + _tmp174 + _tmp200) + _tmp77*(_tmp190 + _tmp198))
    _Vr_1_0 = r*(_tmp178*_tmp229 - _tmp186*_tmp68 + _tmp188 + _tmp213*_tmp234 + _tmp213*_tmp236 - _tmp214*_tmp234 - _tmp214*_tmp236 + _tmp227*_tmp82 + _tmp227*_tmp83 - _tmp229*_tmp64 - _tmp229*_tmp71 + _tmp59*(_tmp121*_tmp134*_tmp4 + _tmp153 - _tmp209 + _tmp219 - _tmp220 + _tmp231) + _tmp66*(-_tmp172 - _tmp200 - _tmp228) + _tmp77*(-_tmp190 + _tmp231))
    _Vr_2_0 = _tmp177*_tmp47*_tmp52 - 2*_tmp187*_tmp55*_tmp90*(_tmp93 + _tmp97) + _tmp229*_tmp48*_tmp52 + _tmp238*_tmp81 + _tmp238*_tmp89 + _tmp241*_tmp79 - _tmp241*_tmp80 - _tmp242*_tmp59 + _tmp242*_tmp61 - _tmp242*_tmp62 + _tmp65*(I1_yz*_tmp87 - _tmp199 - _tmp237) + _tmp77*(_tmp194 + _tmp230 - _tmp239)
    _Vr_3_0 = -_tmp178*_tmp242 - _tmp207*_tmp81 - _tmp207*_tmp89 + (1/4)*_tmp225*_tmp4*_tmp47*_tmp50 + (1/4)*_tmp235*_tmp4*_tmp48*_tmp50 + _tmp242*_tmp4*r*th1_dot*theta_r_dot + (1/2)*_tmp242*_tmp63 - _tmp246*(-_tmp221*_tmp243 + _tmp223*_tmp243 + _tmp242 + _tmp245)
    _Vr_4_0 = -_tmp178*_tmp241 + _tmp207*_tmp65 + _tmp211*_tmp247*_tmp47 + _tmp233*_tmp247*_tmp48 + _tmp241*_tmp71 - _tmp246*(_tmp241 + _tmp245) + _tmp64*(_tmp239 + _tmp240)
    _e_0_0 = _v[0] - _tmp57
    _e_1_0 = _v[1] - _tmp58
    _e_2_0 = _v[2] - _drift_2_0
    _e_3_0 = _v[3] - _drift_3_0
    _e_4_0 = _v[4] - _drift_4_0
    _s0 = _Phi_2_0*_Phi_2_2
    _s1 = _Phi_2_3*_Phi_3_0
    _s2 = _tmp34*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _Phi_2_0*_Phi_3_2
    _s6 = _Phi_3_0*_Phi_3_3
    _s7 = _Phi_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _Phi_2_0*0
    _s11 = 0*_tmp46
    _s12 = _Phi_3_0*_Phi_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _Phi_2_2*_s4 + _Phi_2_3*_s9 + _tmp34*_s13
    _s15 = _Phi_3_2*_s4 + _Phi_3_3*_s9 + _Phi_3_4*_s13
    _s16 = 0*_s4 + _Phi_4_3*_s9 + _tmp46*_s13
    _s17 = 0*_Phi_2_0
    _s18 = 0*_Phi_3_0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _Phi_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _Phi_2_3*_Phi_3_2
    _s24 = _tmp34*0
    _s25 = _s23 + _s24
    _s26 = _Phi_3_4*_Phi_4_3
    _s27 = -_Phi_3_3*_tmp46 + _s26
    _s28 = -_Phi_2_2*_s22 - _s25 - _s27
    _s29 = _Phi_3_4*0
    _s30 = _Phi_3_2*_Phi_3_3 + _s29
    _s31 = _Phi_3_2*_Phi_4_3
    _s32 = 0*_tmp46
    _s33 = _s31 + _s32
    _s34 = _Phi_3_3*_tmp46 - _s26
    _s35 = -_Phi_2_2*_s34 - _Phi_2_3*_s30 - _tmp34*_s33 - _s22*_s25
    _s36 = -_Phi_2_2 - _s21
    _s37 = _Phi_1_0*_s35 + 0*_s14 + 0*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-0*_s4 - 0*_s9 - 0*_s13)
    _s38 = _Phi_2_0*_Phi_2_1
    _s39 = _Phi_2_2*_Phi_3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _Phi_2_0*_Phi_3_1
    _s42 = _Phi_3_0*_Phi_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _Phi_2_0*0
    _s46 = _Phi_3_0*0
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _Phi_2_1*_s40 + _Phi_2_2*_s44 + _tmp34*_s48
    _s50 = _Phi_3_1*_s40 + _Phi_3_2*_s44 + _Phi_3_4*_s48
    _s51 = 0*_s40 + 0*_s44 + _tmp46*_s48
    _s52 = _tmp11*_Phi_2_0
    _s53 = 0*_Phi_3_0
    _s54 = _s52 + _s53
    _s55 = _Phi_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _Phi_2_2*_Phi_3_1
    _s58 = _tmp34*0
    _s59 = _s57 + _s58
    _s60 = -_Phi_3_2*_tmp46 + _s29
    _s61 = -_Phi_2_1*_s56 - _s59 - _s60
    _s62 = _Phi_3_1*_Phi_3_2
    _s63 = _Phi_3_4*0
    _s64 = _s62 + _s63
    _s65 = _Phi_3_1*0
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _Phi_3_2*_tmp46 - _s29
    _s69 = -_Phi_2_1*_s68 - _Phi_2_2*_s64 - _tmp34*_s67 - _s56*_s59
    _s70 = -_Phi_2_1 - _s55
    _s71 = _Phi_1_0*_s69 + _tmp11*_s49 + 0*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp11*_s40 - 0*_s44 - 0*_s48)
    _s72 = _Phi_2_1*_Phi_2_2
    _s73 = _Phi_2_3*_Phi_3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _Phi_2_1*_Phi_3_2
    _s77 = _Phi_3_1*_Phi_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _Phi_2_1*0
    _s81 = _Phi_3_1*_Phi_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _Phi_2_2*_s75 + _Phi_2_3*_s79 + _tmp34*_s82
    _s84 = _Phi_3_2*_s75 + _Phi_3_3*_s79 + _Phi_3_4*_s82
    _s85 = 0*_s75 + _Phi_4_3*_s79 + _tmp46*_s82
    _s86 = 0*_Phi_2_1
    _s87 = 0*_Phi_3_1
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp11*_s35 - 0*_s83 - 0*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-0*_s75 - 0*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _Phi_2_1*_s91 + _Phi_2_3*_s92 + _tmp34*_s93
    _s95 = _Phi_3_1*_s91 + _Phi_3_3*_s92 + _Phi_3_4*_s93
    _s96 = 0*_s91 + _Phi_4_3*_s92 + _tmp46*_s93
    _s97 = -_Phi_2_1*_s22 - _s27 - _s74
    _s98 = -_Phi_2_1*_s34 - _Phi_2_3*_s78 - _tmp34*_s81 - _s22*_s74
    _s99 = -_Phi_2_1 - _s21
    _s100 = -_Phi_1_0*_s98 - _tmp11*_s94 - 0*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp11*_s91 - 0*_s92 - 0*_s93)
    _s101 = _Phi_2_3*0
    _s102 = _s101 + _s39
    _s103 = _Phi_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_Phi_4_3
    _s106 = _s105 + _s47
    _s107 = _Phi_2_1*_s102 + _Phi_2_2*_s104 + _Phi_2_3*_s106
    _s108 = _Phi_3_1*_s102 + _Phi_3_2*_s104 + _Phi_3_3*_s106
    _s109 = 0*_s102 + 0*_s104 + _Phi_4_3*_s106
    _s110 = 0*0
    _s111 = _Phi_3_2 + _Phi_4_3
    _s112 = -_s111
    _s113 = _Phi_2_3*0
    _s114 = _s113 + _s57
    _s115 = _Phi_3_3*0
    _s116 = -_Phi_3_2*_Phi_4_3 + _s115
    _s117 = -_Phi_2_1*_s112 - _s114 - _s116
    _s118 = _Phi_3_3*0 + _s62
    _s119 = 0*_Phi_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_Phi_2_1*_s121 - _Phi_2_2*_s118 - _Phi_2_3*_s120 - _s112*_s114
    _s123 = -_Phi_2_1 - _s111
    _s124 = -_Phi_1_0*_s122 - _tmp11*_s107 - 0*_s108 - 0*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp11*_s102 - 0*_s104 - 0*_s106)
    _s125 = 0*0
    _s126 = 0*_Phi_3_1 + _s125
    _s127 = _tmp11*0
    _s128 = 0*_Phi_2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _tmp11*_Phi_2_2
    _s132 = _Phi_2_1*_Phi_2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _tmp11*0
    _s136 = _Phi_2_1*_Phi_4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = 0*_tmp11
    _s139 = 0*_Phi_2_1 + _s138
    _s140 = _Phi_2_3 + _tmp46
    _s141 = -_s140
    _s142 = 0*_Phi_2_2
    _s143 = 0*0
    _s144 = _s142 + _s143
    _s145 = _tmp34*_Phi_4_3
    _s146 = -_Phi_2_3*_tmp46 + _s145
    _s147 = -0*_s141 - _s144 - _s146
    _s148 = _Phi_2_2*_Phi_2_3
    _s149 = _Phi_2_2*_Phi_4_3
    _s150 = _Phi_2_3*_tmp46 - _s145
    _s151 = -0*_s150 - 0*(_s148 + _s24) - 0*(_s149 + _s32) - _s141*_s144
    _s152 = -0 - _s140
    _s153 = _s127 + _s89
    _s154 = _tmp11*_Phi_3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = 0*_Phi_3_2 + _s143
    _s158 = -0*_s22 - _s157 - _s27
    _s159 = -0*_s34 - 0*_s30 - 0*_s33 - _s157*_s22
    _s160 = -0 - _s21
    _s161 = 0*_Phi_3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _tmp34*_Phi_3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _Phi_3_1*_Phi_3_4
    _s168 = _Phi_2_1*_Phi_3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _Phi_2_3 + _Phi_3_4
    _s171 = -_s170
    _s172 = 0*_Phi_3_2 + _s142
    _s173 = _tmp34*_Phi_3_3
    _s174 = -_Phi_2_3*_Phi_3_4 + _s173
    _s175 = -0*_s171 - _s172 - _s174
    _s176 = _tmp34*_Phi_3_2
    _s177 = _Phi_2_2*_Phi_3_3
    _s178 = _Phi_2_3*_Phi_3_4 - _s173
    _s179 = -0*_s178 - 0*(_s148 + _s176) - 0*(_Phi_3_2*_Phi_3_4 + _s177) - _s171*_s172
    _s180 = -0 - _s170
    _s181 = _Phi_1_0*0
    _s182 = _s181 + _s20
    _s183 = _Phi_1_0*_Phi_3_2
    _s184 = _s183 + _s8
    _s185 = _Phi_1_0*0
    _s186 = _s12 + _s185
    _s187 = 0*_Phi_1_0
    _s188 = 0*_Phi_3_0
    _s189 = 0*0
    _s190 = _s188 + _s189
    _s191 = 0*_Phi_3_0
    _s192 = 0*_Phi_2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _tmp34*_Phi_3_0
    _s196 = _Phi_2_0*_Phi_2_3
    _s197 = _Phi_1_0*_Phi_2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _Phi_3_0*_Phi_3_4
    _s200 = _Phi_2_0*_Phi_3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = 0*_Phi_3_0
    _s203 = 0*_Phi_2_0
    _s204 = _s187 + _s203
    _s205 = 0*_Phi_2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _Phi_2_0*_Phi_4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _Phi_0_1*_Phi_2_0
    _s211 = _Phi_1_0*_tmp11
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _Phi_1_0*_Phi_2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _Phi_1_0*0
    _s218 = _s208 + _s217
    _s219 = _Phi_0_1*_Phi_1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _Phi_1_0*_Phi_3_1
    _s223 = _s222 + _s8
    _s224 = _s12 + _s217
    _s225 = _s191 + _s212
    _s226 = _s195 + _s215
    _s227 = _s200 + _s222
    _s228 = _s19 + _s211
    _s229 = _s228 + _s53
    _s230 = _s222 + _s42
    _s231 = _s230 + _s7
    _s232 = _s11 + _s217
    _s233 = _s232 + _s46
    _s234 = 0*_Phi_3_0
    _s235 = _s189 + _s234
    _s236 = 0*_Phi_3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _Phi_2_2 + _Phi_3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _Phi_2_2 + _tmp46
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = 0*0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _Phi_2_2 + _Phi_4_3
    _s261 = -_s260
    _s262 = _Phi_2_3*0
    _s263 = 0*0
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _Phi_2_2 + _Phi_3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _tmp8*_s90 + _Phi_0_1*_s37 + 0*_s100 + 0*_s71 + 0*_s124
    _inv = 1/_det
    _uu_0_0 = _inv*(_e_0_0*_s90 + _e_1_0*(_Phi_0_1*_s35 + 0*_s83 + 0*_s84 + 0*_s85 - _s28*(-0*_Phi_2_1 - _s126) - _s36*(-0*_s75 - 0*_s79 - 0*_s82)) + _e_2_0*(-_Phi_0_1*_s159 - 0*(0*_s153 + 0*_s155 + 0*_s156) - 0*(_Phi_3_2*_s153 + _Phi_3_3*_s155 + _Phi_3_4*_s156) - 0*(0*_s153 + _Phi_4_3*_s155 + _tmp46*_s156) + _s158*(-_s126 - _s138) + _s160*(-0*_s153 - 0*_s155 - 0*_s156)) + _e_3_0*(_Phi_0_1*_s151 + 0*(0*_s130 + 0*_s134 + 0*_s137) + 0*(_Phi_2_2*_s130 + _Phi_2_3*_s134 + _tmp34*_s137) + 0*(0*_s130 + _Phi_4_3*_s134 + _tmp46*_s137) - _s147*(-_s125 - _s139) - _s152*(-0*_s130 - 0*_s134 - 0*_s137)) + _e_4_0*(-_Phi_0_1*_s179 - 0*(0*_s163 + 0*_s166 + 0*_s169) - 0*(_Phi_2_2*_s163 + _Phi_2_3*_s166 + _tmp34*_s169) - 0*(_Phi_3_2*_s163 + _Phi_3_3*_s166 + _Phi_3_4*_s169) + _s175*(-0*_Phi_3_1 - _s139) + _s180*(-0*_s163 - 0*_s166 - 0*_s169)))
    _uu_1_0 = _inv*(_e_0_0*_s37 + _e_1_0*(-_tmp8*_s35 - 0*_s14 - 0*_s15 - 0*_s16 + _s28*(-_s190 - _s205) + _s36*(-0*_s4 - 0*_s9 - 0*_s13)) + _e_2_0*(_tmp8*_s159 + 0*(0*_s182 + 0*_s184 + 0*_s186) + 0*(_Phi_3_2*_s182 + _Phi_3_3*_s184 + _Phi_3_4*_s186) + 0*(0*_s182 + _Phi_4_3*_s184 + _tmp46*_s186) - _s158*(-_s187 - _s190) - _s160*(-0*_s182 - 0*_s184 - 0*_s186)) + _e_3_0*(-_tmp8*_s151 - 0*(0*_s206 + 0*_s207 + 0*_s209) - 0*(_Phi_2_2*_s206 + _Phi_2_3*_s207 + _tmp34*_s209) - 0*(0*_s206 + _Phi_4_3*_s207 + _tmp46*_s209) + _s147*(-_s189 - _s204) + _s152*(-0*_s206 - 0*_s207 - 0*_s209)) + _e_4_0*(_tmp8*_s179 + 0*(0*_s194 + 0*_s198 + 0*_s201) + 0*(_Phi_2_2*_s194 + _Phi_2_3*_s198 + _tmp34*_s201) + 0*(_Phi_3_2*_s194 + _Phi_3_3*_s198 + _Phi_3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-0*_s194 - 0*_s198 - 0*_s201)))
    _uu_2_0 = _inv*(_e_0_0*_s100 + _e_1_0*(_tmp8*_s98 + _Phi_0_1*_s94 + 0*_s95 + 0*_s96 - _s97*(-_s190 - _s210) - _s99*(-_Phi_0_1*_s91 - 0*_s92 - 0*_s93)) + _e_2_0*(-_tmp8*(-_tmp11*_s34 - 0*_s78 - 0*_s81 - _s22*_s89) - _Phi_0_1*(_tmp11*_s221 + 0*_s223 + 0*_s224) - 0*(_Phi_3_1*_s221 + _Phi_3_3*_s223 + _Phi_3_4*_s224) - 0*(0*_s221 + _Phi_4_3*_s223 + _tmp46*_s224) + (-_tmp11 - _s21)*(-_Phi_0_1*_s221 - 0*_s223 - 0*_s224) + (-_s190 - _s219)*(-_tmp11*_s22 - _s27 - _s89)) + _e_3_0*(_tmp8*(-_tmp11*_s150 - 0*_s133 - 0*_s136 - _s129*_s141) + _Phi_0_1*(_tmp11*_s213 + 0*_s216 + 0*_s218) + 0*(_Phi_2_1*_s213 + _Phi_2_3*_s216 + _tmp34*_s218) + 0*(0*_s213 + _Phi_4_3*_s216 + _tmp46*_s218) - (-_tmp11 - _s140)*(-_Phi_0_1*_s213 - 0*_s216 - 0*_s218) - (-_s189 - _s220)*(-_tmp11*_s141 - _s129 - _s146)) + _e_4_0*(-_tmp8*(-_tmp11*_s178 - 0*_s165 - 0*_s168 - _s162*_s171) - _Phi_0_1*(_tmp11*_s225 + 0*_s226 + 0*_s227) - 0*(_Phi_2_1*_s225 + _Phi_2_3*_s226 + _tmp34*_s227) - 0*(_Phi_3_1*_s225 + _Phi_3_3*_s226 + _Phi_3_4*_s227) + (-_tmp11 - _s170)*(-_Phi_0_1*_s225 - 0*_s226 - 0*_s227) + (-_s202 - _s220)*(-_tmp11*_s171 - _s162 - _s174)))
    _uu_3_0 = _inv*(_e_0_0*_s71 + _e_1_0*(-_tmp8*_s69 - _Phi_0_1*_s49 - 0*_s50 - 0*_s51 + _s61*(-_s210 - _s235) + _s70*(-_Phi_0_1*_s40 - 0*_s44 - 0*_s48)) + _e_2_0*(_tmp8*(-_tmp11*_s68 - 0*_s64 - 0*_s67 - _s237*_s56) + _Phi_0_1*(_tmp11*_s229 + 0*_s231 + 0*_s233) + 0*(_Phi_3_1*_s229 + _Phi_3_2*_s231 + _Phi_3_4*_s233) + 0*(0*_s229 + 0*_s231 + _tmp46*_s233) - (-_tmp11 - _s55)*(-_Phi_0_1*_s229 - 0*_s231 - 0*_s233) - (-_s219 - _s235)*(-_tmp11*_s56 - _s237 - _s60)) + _e_3_0*(-_tmp8*(-_tmp11*(_Phi_2_2*_tmp46 - _s24) - 0*(_s58 + _s72) - 0*(_s66 + _s80) - _s252*_s253) - _Phi_0_1*(_tmp11*_s248 + 0*_s249 + 0*_s250) - 0*(_Phi_2_1*_s248 + _Phi_2_2*_s249 + _tmp34*_s250) - 0*(0*_s248 + 0*_s249 + _tmp46*_s250) + (-_tmp11 - _s251)*(-_Phi_0_1*_s248 - 0*_s249 - 0*_s250) + (-_s189 - _s244)*(-_tmp11*_s252 + _Phi_2_2*_tmp46 - _s24 - _s253)) + _e_4_0*(_tmp8*(-_tmp11*(_Phi_2_2*_Phi_3_4 - _s176) - 0*(_s164 + _s72) - 0*(_s167 + _s76) - _s246*_s247) + _Phi_0_1*(_tmp11*_s239 + 0*_s241 + 0*_s243) + 0*(_Phi_2_1*_s239 + _Phi_2_2*_s241 + _tmp34*_s243) + 0*(_Phi_3_1*_s239 + _Phi_3_2*_s241 + _Phi_3_4*_s243) - (-_tmp11 - _s245)*(-_Phi_0_1*_s239 - 0*_s241 - 0*_s243) - (-_s202 - _s244)*(-_tmp11*_s246 + _Phi_2_2*_Phi_3_4 - _s176 - _s247)))
    _uu_4_0 = _inv*(_e_0_0*_s124 + _e_1_0*(_tmp8*_s122 + _Phi_0_1*_s107 + 0*_s108 + 0*_s109 - _s117*(-_s210 - _s255) - _s123*(-_Phi_0_1*_s102 - 0*_s104 - 0*_s106)) + _e_2_0*(-_tmp8*(-_tmp11*_s121 - 0*_s118 - 0*_s120 - _s112*_s268) - _Phi_0_1*(_tmp11*_s265 + 0*_s266 + 0*_s267) - 0*(_Phi_3_1*_s265 + _Phi_3_2*_s266 + _Phi_3_3*_s267) - 0*(0*_s265 + 0*_s266 + _Phi_4_3*_s267) + (-_tmp11 - _s111)*(-_Phi_0_1*_s265 - 0*_s266 - 0*_s267) + (-_s219 - _s255)*(-_tmp11*_s112 - _s116 - _s268)) + _e_3_0*(_tmp8*(-_tmp11*(_s149 - _s262) - 0*(_s113 + _s72) - 0*(_s119 + _s80) - _s261*_s264) + _Phi_0_1*(_tmp11*_s256 + 0*_s257 + 0*_s259) + 0*(_Phi_2_1*_s256 + _Phi_2_2*_s257 + _Phi_2_3*_s259) + 0*(0*_s256 + 0*_s257 + _Phi_4_3*_s259) - (-_tmp11 - _s260)*(-_Phi_0_1*_s256 - 0*_s257 - 0*_s259) - (-_s244 - _s254)*(-_tmp11*_s261 + _Phi_2_2*_Phi_4_3 - _s262 - _s264)) + _e_4_0*(-_tmp8*(-_tmp11*(_s177 - _s23) - 0*(_s72 + _s73) - 0*(_s76 + _s77) - _s273*_s274) - _Phi_0_1*(_tmp11*_s269 + 0*_s270 + 0*_s271) - 0*(_Phi_2_1*_s269 + _Phi_2_2*_s270 + _Phi_2_3*_s271) - 0*(_Phi_3_1*_s269 + _Phi_3_2*_s270 + _Phi_3_3*_s271) + (-_tmp11 - _s272)*(-_Phi_0_1*_s269 - 0*_s270 - 0*_s271) + (-_s188 - _s244)*(-_tmp11*_s273 + _Phi_2_2*_Phi_3_3 - _s23 - _s274)))
    _Mu_0_0 = _Mr_0_0*_uu_0_0 + _tmp135*_uu_1_0 + _tmp140*_uu_2_0 + _tmp155*_uu_3_0 + _tmp150*_uu_4_0
    _Mu_1_0 = _tmp135*_uu_0_0 + _Mr_1_1*_uu_1_0 + _tmp156*_uu_2_0 + _tmp158*_uu_3_0 + _tmp159*_uu_4_0
    _Mu_2_0 = _tmp140*_uu_0_0 + _tmp156*_uu_1_0 + _Mr_2_2*_uu_2_0 + _tmp164*_uu_3_0 + _tmp165*_uu_4_0
    _Mu_3_0 = _tmp155*_uu_0_0 + _tmp158*_uu_1_0 + _tmp164*_uu_2_0 + _Mr_3_3*_uu_3_0 + _tmp167*_uu_4_0
    _Mu_4_0 = _tmp150*_uu_0_0 + _tmp159*_uu_1_0 + _tmp165*_uu_2_0 + _tmp167*_uu_3_0 + _tmp166*_uu_4_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    _out_2_0 = _Mu_2_0 + _Vr_2_0
    _out_3_0 = _Mu_3_0 + _Vr_3_0
    _out_4_0 = _Mu_4_0 + _Vr_4_0
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0, _out_4_0]


def task_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task).

    Returns shape (..., 5). Operations after CSE: 696.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _v = _asarray(v, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_task_linearizing_torque_rows, (_q, _eta, _v, _p,), (5,))


def _task_operational_mass_constants(_p):
    """The terms of task_operational_mass that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp21 = _tmp14*l2
    _tmp31 = (1/2)*l1
    _tmp33 = (1/2)*l2
    _tmp46 = l1*m2
    _tmp47 = _tmp46 + lc1*m1
    _tmp50 = (r*r)
    _tmp51 = _tmp4*_tmp50
    _tmp53 = lc2*m2
    _tmp57 = 1/(b*b)
    _tmp58 = (1/2)*I1_xx
    _tmp59 = (1/2)*I1_zz
    _tmp60 = (1/2)*I2_xx
    _tmp61 = (1/2)*I2_zz
    _tmp62 = _tmp57*(l*l)
    _tmp63 = (lc1*lc1)*m1
    _tmp64 = (1/2)*_tmp63
    _tmp65 = (l1*l1)*m2
    _tmp66 = (1/2)*_tmp65
    _tmp67 = (lc2*lc2)*m2
    _tmp68 = (1/2)*_tmp67
    _tmp69 = I0_zz*_tmp57 + It_zz*_tmp57 + _tmp57*_tmp58 + _tmp57*_tmp59 + _tmp57*_tmp60 + _tmp57*_tmp61 + _tmp57*_tmp64 + _tmp57*_tmp66 + _tmp57*_tmp68 + _tmp62*m1 + _tmp62*m2 + _tmp62*mt
    _tmp70 = -I2_xx + I2_zz + _tmp67
    _k0 = 1 / 2 * _tmp70
    _tmp75 = _tmp50*_tmp57
    _tmp76 = _tmp63 + _tmp65
    _tmp77 = -I1_xx + I1_zz + _tmp76
    _k1 = 1 / 2 * _tmp77
    _tmp84 = 2*_tmp75
    _tmp85 = _tmp84*l
    _k2 = _tmp50 * (_tmp69 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp90 = -_tmp70
    _tmp91 = -_tmp77
    _k3 = 1 / 2 * _tmp50 * _tmp57
    _k4 = _tmp50 * (-_tmp69 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp95 = It_zz + _tmp58 + _tmp59 + _tmp60 + _tmp61 + _tmp64 + _tmp66 + _tmp68
    _k5 = 2 * _tmp5
    _k6 = _tmp5 * _tmp95
    _k7 = 1 / 2 * _tmp4
    _k8 = _tmp14 * _tmp70
    _k9 = _tmp14 * _tmp77
    _tmp118 = _tmp46*lc2
    _tmp123 = I2_yy + _tmp67
    return (_tmp1, _tmp4, _tmp5, _tmp6, _tmp14, _tmp15, _tmp21, _tmp31, _tmp33, _tmp46, _tmp47, _tmp50, _tmp51, _tmp53, _tmp57, _tmp58, _tmp59, _tmp60, _tmp61, _tmp62, _tmp63, _tmp64, _tmp65, _tmp66, _tmp67, _tmp68, _tmp69, _tmp70, _k0, _tmp75, _tmp76, _tmp77, _k1, _tmp84, _tmp85, _k2, _tmp90, _tmp91, _k3, _k4, _tmp95, _k5, _k6, _k7, _k8, _k9, _tmp118, _tmp123,)


#: (p, _task_operational_mass_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OPERATIONAL_MASS_CONSTANTS = [(None, (), None)]


def _task_operational_mass_single(_q, _p):
    """task_operational_mass for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _c = _TASK_OPERATIONAL_MASS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OPERATIONAL_MASS_CONSTANTS[0] = (_p[:], _task_operational_mass_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _tmp6, _tmp14, _tmp15, _tmp21, _tmp31, _tmp33, _tmp46, _tmp47, _tmp50, _tmp51, _tmp53, _tmp57, _tmp58, _tmp59, _tmp60, _tmp61, _tmp62, _tmp63, _tmp64, _tmp65, _tmp66, _tmp67, _tmp68, _tmp69, _tmp70, _k0, _tmp75, _tmp76, _tmp77, _k1, _tmp84, _tmp85, _k2, _tmp90, _tmp91, _k3, _k4, _tmp95, _k5, _k6, _k7, _k8, _k9, _tmp118, _tmp123, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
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
    _tmp24 = _tmp13*_tmp15 + _tmp15*_tmp17 + _tmp20*_tmp21 + _tmp21*_tmp23
    _tmp25 = math.cos(_tmp12)
    _tmp26 = math.cos(_tmp16)
    _tmp27 = math.cos(_tmp19)
    _tmp28 = math.cos(_tmp22)
    _tmp29 = _tmp15*_tmp25 + _tmp15*_tmp26 + _tmp21*_tmp27 + _tmp21*_tmp28
    _tmp30 = _tmp10 + _tmp9
    _tmp32 = _tmp13*_tmp31
    _tmp34 = _tmp20*_tmp33
    _tmp35 = _tmp17*_tmp31
    _tmp36 = _tmp23*_tmp33
    _tmp37 = _tmp26*_tmp31
    _tmp38 = _tmp28*_tmp33
    _tmp39 = -_tmp34 + _tmp36
    _tmp40 = -1/2*_tmp27*l2 + _tmp38
    _tmp41 = math.cos(th2)
    _tmp42 = _tmp41*l1
    _tmp43 = math.cos(_tmp18)
    _tmp44 = _tmp43*l2
    _tmp45 = math.sin(th1)
    _tmp48 = _tmp41*_tmp47
    _tmp49 = _tmp45*_tmp48
    _tmp52 = _tmp49*_tmp51
    _tmp54 = _tmp43*_tmp53
    _tmp55 = _tmp45*_tmp54
    _tmp56 = _tmp51*_tmp55
    _tmp71 = 2*th2
    _tmp72 = _tmp71 + 2*th3
    _tmp73 = math.cos(_tmp72)
    _tmp74 = _k0 * _tmp73
    _tmp78 = math.cos(_tmp71)
    _tmp79 = _k1 * _tmp78
    _tmp80 = I1_xz*math.sin(_tmp71)
    _tmp81 = I2_xz*math.sin(_tmp72)
    _tmp82 = math.cos(th1)
    _tmp83 = _tmp48*_tmp82
    _tmp86 = _tmp54*_tmp82
    _tmp87 = _tmp42*_tmp54
    _tmp88 = _tmp75*_tmp80 + _tmp75*_tmp81 + _tmp83*_tmp85 + _tmp84*_tmp87 + _tmp85*_tmp86
    _tmp89 = _k2 + _tmp74 * _tmp75 + _tmp75 * _tmp79 + _tmp88
    _tmp92 = _k3 * _tmp73 * _tmp90 + _k3 * _tmp78 * _tmp91 + _k4 - _tmp88
    _tmp93 = _tmp1*_tmp49
    _tmp94 = _tmp1*_tmp55
    _tmp96 = _tmp5 * _tmp80 + _tmp5 * _tmp81 + _k5 * _tmp87 + _k6 + _tmp6 * _tmp83 + _tmp6 * _tmp86
    _tmp97 = _k7 * _tmp73 * _tmp90 * r + _k7 * _tmp78 * _tmp91 * r - _tmp93 - _tmp94 - _tmp96
    _tmp98 = _tmp1*_tmp82
    _tmp99 = math.sin(th2)
    _tmp100 = _tmp47*_tmp99
    _tmp101 = _tmp100*_tmp98
    _tmp102 = math.sin(_tmp18)
    _tmp103 = _tmp102*_tmp53
    _tmp104 = _tmp103*_tmp98
    _tmp105 = I2_xy*_tmp102
    _tmp106 = I2_yz*_tmp43
    _tmp107 = _tmp45*_tmp6
    _tmp108 = _tmp103*_tmp107 + _tmp105*_tmp5 + _tmp106*_tmp5
    _tmp109 = -_tmp104 + _tmp108
    _tmp110 = I1_xy*_tmp99
    _tmp111 = I1_yz*_tmp41
    _tmp112 = _tmp100*_tmp107 + _tmp110*_tmp5 + _tmp111*_tmp5
    _tmp113 = -_tmp101 + _tmp109 + _tmp112
    _tmp114 = _k8 * _tmp73 + _k9 * _tmp78 - _tmp93 - _tmp94 + _tmp96
    _tmp115 = _tmp104 + _tmp108
    _tmp116 = -_tmp101 - _tmp112 - _tmp115
    _tmp117 = -_tmp115
    _tmp119 = _tmp118*math.cos(th3)
    _tmp120 = _tmp105 + _tmp106
    _tmp121 = -_tmp110 - _tmp111 - _tmp120
    _tmp122 = -_tmp120
    _tmp124 = _tmp119 + _tmp123
    _JT_0_1 = -_tmp10 + _tmp9
    _JT_0_2 = _tmp24 + _tmp8
    _JT_0_3 = -_tmp10 - _tmp29 + (1/2)*_tmp3*r
    _JT_1_0 = _tmp2 - _tmp7
    _JT_1_2 = (1/2)*_tmp0*r - _tmp24 - _tmp7
    _JT_1_3 = _tmp29 + _tmp30
    _JT_2_2 = -_tmp32 - _tmp34 - _tmp35 - _tmp36
    _JT_2_3 = _tmp25*_tmp31 + _tmp27*_tmp33 + _tmp37 + _tmp38
    _JT_3_2 = -_tmp32 + _tmp35 + _tmp39
    _JT_3_3 = (1/2)*_tmp25*l1 - _tmp37 - _tmp40
    _JT_3_4 = _tmp42 + _tmp44
    _JT_4_3 = -_tmp40
    _Mr_0_0 = _tmp52 + _tmp56 + _tmp89
    _Mr_1_1 = -_tmp52 - _tmp56 + _tmp89
    _Mr_2_2 = _tmp118*math.cos(_tmp71 + th3) + _tmp119 + _tmp74 + _tmp79 + _tmp80 + _tmp81 + _tmp95
    _Mr_3_3 = I1_yy + 2*_tmp119 + _tmp123 + _tmp76
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp39
    _s11 = 0*_tmp44
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp39*_s4 + _JT_4_3*_s9 + _tmp44*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp44
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp39
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp44 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp39*_tmp44
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp44 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp39
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp39*_s44 + _tmp44*_s48
    _s52 = _tmp30*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp44
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp44 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp39
    _s66 = 0*_tmp44
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp44 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp30*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp30*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp39
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp39*_s75 + _JT_4_3*_s79 + _tmp44*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp30*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp44*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp30*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp30*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp39*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp39
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp30*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp30*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp30*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp30*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp30*_tmp39
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp30
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp44
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp39
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp44 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp44 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp39*_s131 + _JT_4_3*_s135 + _tmp44*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp30*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp39*_s155 + _JT_4_3*_s157 + _tmp44*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp39
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp39*_s186 + _JT_4_3*_s188 + _tmp44*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp39*_s213 + _JT_4_3*_s214 + _tmp44*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp30
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp30*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp30*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp44*_s227) - (-_tmp30 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp30*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp30*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp30*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp44*_s234) + (-_tmp30 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp30*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp30*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp30*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp30 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp30*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp30*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp30*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp39*_s243 + _tmp44*_s245) - (-_tmp30 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp30*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp30*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp30*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp30 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp30*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp44
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp30*(_JT_2_2*_tmp44 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp30*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp39*_s264 + _tmp44*_s265) + (-_tmp30 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp30*_s267 + _JT_2_2*_tmp44 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp30*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp30*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp39*_s274 + _JT_4_3*_s276) - (-_tmp30 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp30*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp30*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp30*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp39*_s284 + _JT_4_3*_s285) + (-_tmp30 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp30*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp30*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp30*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp30 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp30*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp92*_s127 + _tmp97*_s163 + _tmp113*_s154 + _tmp109*_s184)
    _Z_0_1 = _inv*(_tmp92*_s90 + _Mr_1_1*_s127 + _tmp114*_s163 + _tmp116*_s154 + _tmp117*_s184)
    _Z_0_2 = _inv*(_tmp97*_s90 + _tmp114*_s127 + _Mr_2_2*_s163 + _tmp121*_s154 + _tmp122*_s184)
    _Z_0_3 = _inv*(_tmp113*_s90 + _tmp116*_s127 + _tmp121*_s163 + _Mr_3_3*_s154 + _tmp124*_s184)
    _Z_0_4 = _inv*(_tmp109*_s90 + _tmp117*_s127 + _tmp122*_s163 + _tmp124*_s154 + _tmp123*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp92*_s212 + _tmp97*_s195 + _tmp113*_s217 + _tmp109*_s210)
    _Z_1_1 = _inv*(_tmp92*_s37 + _Mr_1_1*_s212 + _tmp114*_s195 + _tmp116*_s217 + _tmp117*_s210)
    _Z_1_2 = _inv*(_tmp97*_s37 + _tmp114*_s212 + _Mr_2_2*_s195 + _tmp121*_s217 + _tmp122*_s210)
    _Z_1_3 = _inv*(_tmp113*_s37 + _tmp116*_s212 + _tmp121*_s195 + _Mr_3_3*_s217 + _tmp124*_s210)
    _Z_1_4 = _inv*(_tmp109*_s37 + _tmp117*_s212 + _tmp122*_s195 + _tmp124*_s217 + _tmp123*_s210)
    _Z_2_0 = _inv*(_Mr_0_0*_s100 + _tmp92*_s219 + _tmp97*_s235 + _tmp113*_s230 + _tmp109*_s239)
    _Z_2_1 = _inv*(_tmp92*_s100 + _Mr_1_1*_s219 + _tmp114*_s235 + _tmp116*_s230 + _tmp117*_s239)
    _Z_2_2 = _inv*(_tmp97*_s100 + _tmp114*_s219 + _Mr_2_2*_s235 + _tmp121*_s230 + _tmp122*_s239)
    _Z_2_3 = _inv*(_tmp113*_s100 + _tmp116*_s219 + _tmp121*_s235 + _Mr_3_3*_s230 + _tmp124*_s239)
    _Z_2_4 = _inv*(_tmp109*_s100 + _tmp117*_s219 + _tmp122*_s235 + _tmp124*_s230 + _tmp123*_s239)
    _Z_3_0 = _inv*(_Mr_0_0*_s71 + _tmp92*_s262 + _tmp97*_s250 + _tmp113*_s269 + _tmp109*_s261)
    _Z_3_1 = _inv*(_tmp92*_s71 + _Mr_1_1*_s262 + _tmp114*_s250 + _tmp116*_s269 + _tmp117*_s261)
    _Z_3_2 = _inv*(_tmp97*_s71 + _tmp114*_s262 + _Mr_2_2*_s250 + _tmp121*_s269 + _tmp122*_s261)
    _Z_3_3 = _inv*(_tmp113*_s71 + _tmp116*_s262 + _tmp121*_s250 + _Mr_3_3*_s269 + _tmp124*_s261)
    _Z_3_4 = _inv*(_tmp109*_s71 + _tmp117*_s262 + _tmp122*_s250 + _tmp124*_s269 + _tmp123*_s261)
    _Z_4_0 = _inv*(_Mr_0_0*_s124 + _tmp92*_s272 + _tmp97*_s287 + _tmp113*_s282 + _tmp109*_s294)
    _Z_4_1 = _inv*(_tmp92*_s124 + _Mr_1_1*_s272 + _tmp114*_s287 + _tmp116*_s282 + _tmp117*_s294)
    _Z_4_2 = _inv*(_tmp97*_s124 + _tmp114*_s272 + _Mr_2_2*_s287 + _tmp121*_s282 + _tmp122*_s294)
    _Z_4_3 = _inv*(_tmp113*_s124 + _tmp116*_s272 + _tmp121*_s287 + _Mr_3_3*_s282 + _tmp124*_s294)
    _Z_4_4 = _inv*(_tmp109*_s124 + _tmp117*_s272 + _tmp122*_s287 + _tmp124*_s282 + _tmp123*_s294)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp39
    _s11 = 0*_tmp44
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp39*_s4 + _JT_4_3*_s9 + _tmp44*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp44
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp39
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp44 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp39*_tmp44
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp44 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp39
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp39*_s44 + _tmp44*_s48
    _s52 = _tmp30*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp44
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp44 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp39
    _s66 = 0*_tmp44
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp44 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp30*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp30*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp39
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp39*_s75 + _JT_4_3*_s79 + _tmp44*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp30*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp44*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp30*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp30*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp39*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp39
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp30*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp30*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp30*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp30*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp30*_tmp39
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp30
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp44
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp39
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp44 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp44 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp39*_s131 + _JT_4_3*_s135 + _tmp44*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp30*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp39*_s155 + _JT_4_3*_s157 + _tmp44*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp39
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp39*_s186 + _JT_4_3*_s188 + _tmp44*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp39*_s213 + _JT_4_3*_s214 + _tmp44*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp30
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp30*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp30*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp44*_s227) - (-_tmp30 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp30*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp30*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp30*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp44*_s234) + (-_tmp30 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp30*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp30*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp30*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp30 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp30*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp30*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp30*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp39*_s243 + _tmp44*_s245) - (-_tmp30 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp30*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp30*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp30*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp30 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp30*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp44
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp30*(_JT_2_2*_tmp44 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp30*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp39*_s264 + _tmp44*_s265) + (-_tmp30 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp30*_s267 + _JT_2_2*_tmp44 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp30*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp30*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp39*_s274 + _JT_4_3*_s276) - (-_tmp30 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp30*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp30*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp30*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp39*_s284 + _JT_4_3*_s285) + (-_tmp30 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp30*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp30*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp30*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp30 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp30*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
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
    _Mbar_2_0 = _inv*(_Z_0_0*_s100 + _Z_0_1*_s219 + _Z_0_2*_s235 + _Z_0_3*_s230 + _Z_0_4*_s239)
    _Mbar_2_1 = _inv*(_Z_1_0*_s100 + _Z_1_1*_s219 + _Z_1_2*_s235 + _Z_1_3*_s230 + _Z_1_4*_s239)
    _Mbar_2_2 = _inv*(_Z_2_0*_s100 + _Z_2_1*_s219 + _Z_2_2*_s235 + _Z_2_3*_s230 + _Z_2_4*_s239)
    _Mbar_2_3 = _inv*(_Z_3_0*_s100 + _Z_3_1*_s219 + _Z_3_2*_s235 + _Z_3_3*_s230 + _Z_3_4*_s239)
    _Mbar_2_4 = _inv*(_Z_4_0*_s100 + _Z_4_1*_s219 + _Z_4_2*_s235 + _Z_4_3*_s230 + _Z_4_4*_s239)
    _Mbar_3_0 = _inv*(_Z_0_0*_s71 + _Z_0_1*_s262 + _Z_0_2*_s250 + _Z_0_3*_s269 + _Z_0_4*_s261)
    _Mbar_3_1 = _inv*(_Z_1_0*_s71 + _Z_1_1*_s262 + _Z_1_2*_s250 + _Z_1_3*_s269 + _Z_1_4*_s261)
    _Mbar_3_2 = _inv*(_Z_2_0*_s71 + _Z_2_1*_s262 + _Z_2_2*_s250 + _Z_2_3*_s269 + _Z_2_4*_s261)
    _Mbar_3_3 = _inv*(_Z_3_0*_s71 + _Z_3_1*_s262 + _Z_3_2*_s250 + _Z_3_3*_s269 + _Z_3_4*_s261)
    _Mbar_3_4 = _inv*(_Z_4_0*_s71 + _Z_4_1*_s262 + _Z_4_2*_s250 + _Z_4_3*_s269 + _Z_4_4*_s261)
    _Mbar_4_0 = _inv*(_Z_0_0*_s124 + _Z_0_1*_s272 + _Z_0_2*_s287 + _Z_0_3*_s282 + _Z_0_4*_s294)
    _Mbar_4_1 = _inv*(_Z_1_0*_s124 + _Z_1_1*_s272 + _Z_1_2*_s287 + _Z_1_3*_s282 + _Z_1_4*_s294)
    _Mbar_4_2 = _inv*(_Z_2_0*_s124 + _Z_2_1*_s272 + _Z_2_2*_s287 + _Z_2_3*_s282 + _Z_2_4*_s294)
    _Mbar_4_3 = _inv*(_Z_3_0*_s124 + _Z_3_1*_s272 + _Z_3_2*_s287 + _Z_3_3*_s282 + _Z_3_4*_s294)
    _Mbar_4_4 = _inv*(_Z_4_0*_s124 + _Z_4_1*_s272 + _Z_4_2*_s287 + _Z_4_3*_s282 + _Z_4_4*_s294)
    return [_Mbar_0_0, _Mbar_0_1, _Mbar_0_2, _Mbar_0_3, _Mbar_0_4, _Mbar_1_0, _Mbar_1_1, _Mbar_1_2, _Mbar_1_3, _Mbar_1_4, _Mbar_2_0, _Mbar_2_1, _Mbar_2_2, _Mbar_2_3, _Mbar_2_4, _Mbar_3_0, _Mbar_3_1, _Mbar_3_2, _Mbar_3_3, _Mbar_3_4, _Mbar_4_0, _Mbar_4_1, _Mbar_4_2, _Mbar_4_3, _Mbar_4_4]


def _task_operational_mass_rows(_q, _p):
    """task_operational_mass over states: each argument a list of one array (or scalar) per entry."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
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
    _tmp12 = _tmp11 + th2
    _tmp13 = np.sin(_tmp12)
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp16 = _tmp11 - th2
    _tmp17 = np.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = np.sin(_tmp19)
    _tmp21 = _tmp14*l2
    _tmp22 = _tmp16 - th3
    _tmp23 = np.sin(_tmp22)
    _tmp24 = _tmp13*_tmp15 + _tmp15*_tmp17 + _tmp20*_tmp21 + _tmp21*_tmp23
    _tmp25 = np.cos(_tmp12)
    _tmp26 = np.cos(_tmp16)
    _tmp27 = np.cos(_tmp19)
    _tmp28 = np.cos(_tmp22)
    _tmp29 = _tmp15*_tmp25 + _tmp15*_tmp26 + _tmp21*_tmp27 + _tmp21*_tmp28
    _tmp30 = _tmp10 + _tmp9
    _tmp31 = (1/2)*l1
    _tmp32 = _tmp13*_tmp31
    _tmp33 = (1/2)*l2
    _tmp34 = _tmp20*_tmp33
    _tmp35 = _tmp17*_tmp31
    _tmp36 = _tmp23*_tmp33
    _tmp37 = _tmp26*_tmp31
    _tmp38 = _tmp28*_tmp33
    _tmp39 = -_tmp34 + _tmp36
    _tmp40 = -1/2*_tmp27*l2 + _tmp38
    _tmp41 = np.cos(th2)
    _tmp42 = _tmp41*l1
    _tmp43 = np.cos(_tmp18)
    _tmp44 = _tmp43*l2
    _tmp45 = np.sin(th1)
    _tmp46 = l1*m2
    _tmp47 = _tmp46 + lc1*m1
    _tmp48 = _tmp41*_tmp47
    _tmp49 = _tmp45*_tmp48
    _tmp50 = r**2
    _tmp51 = _tmp4*_tmp50
    _tmp52 = _tmp49*_tmp51
    _tmp53 = lc2*m2
    _tmp54 = _tmp43*_tmp53
    _tmp55 = _tmp45*_tmp54
    _tmp56 = _tmp51*_tmp55
    _tmp57 = 1/b**2
    _tmp58 = (1/2)*I1_xx
    _tmp59 = (1/2)*I1_zz
    _tmp60 = (1/2)*I2_xx
    _tmp61 = (1/2)*I2_zz
    _tmp62 = _tmp57*l**2
    _tmp63 = lc1**2*m1
    _tmp64 = (1/2)*_tmp63
    _tmp65 = l1**2*m2
    _tmp66 = (1/2)*_tmp65
    _tmp67 = lc2**2*m2
    _tmp68 = (1/2)*_tmp67
    _tmp69 = I0_zz*_tmp57 + It_zz*_tmp57 + _tmp57*_tmp58 + _tmp57*_tmp59 + _tmp57*_tmp60 + _tmp57*_tmp61 + _tmp57*_tmp64 + _tmp57*_tmp66 + _tmp57*_tmp68 + _tmp62*m1 + _tmp62*m2 + _tmp62*mt
    _tmp70 = -I2_xx + I2_zz + _tmp67
    _tmp71 = 2*th2
    _tmp72 = _tmp71 + 2*th3
    _tmp73 = np.cos(_tmp72)
    _tmp74 = (1/2)*_tmp70*_tmp73
    _tmp75 = _tmp50*_tmp57
    _tmp76 = _tmp63 + _tmp65
    _tmp77 = -I1_xx + I1_zz + _tmp76
    _tmp78 = np.cos(_tmp71)
    _tmp79 = (1/2)*_tmp77*_tmp78
    _tmp80 = I1_xz*np.sin(_tmp71)
    _tmp81 = I2_xz*np.sin(_tmp72)
    _tmp82 = np.cos(th1)
    _tmp83 = _tmp48*_tmp82
    _tmp84 = 2*_tmp75
    _tmp85 = _tmp84*l
    _tmp86 = _tmp54*_tmp82
    _tmp87 = _tmp42*_tmp54
    _tmp88 = _tmp75*_tmp80 + _tmp75*_tmp81 + _tmp83*_tmp85 + _tmp84*_tmp87 + _tmp85*_tmp86
    _tmp89 = _tmp50*(_tmp69 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) + _tmp74*_tmp75 + _tmp75*_tmp79 + _tmp88
    _tmp90 = -_tmp70
    _tmp91 = -_tmp77
    _tmp92 = (1/2)*_tmp50*_tmp57*_tmp73*_tmp90 + (1/2)*_tmp50*_tmp57*_tmp78*_tmp91 + _tmp50*(-_tmp69 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp88
    _tmp93 = _tmp1*_tmp49
    _tmp94 = _tmp1*_tmp55
    _tmp95 = It_zz + _tmp58 + _tmp59 + _tmp60 + _tmp61 + _tmp64 + _tmp66 + _tmp68
    _tmp96 = _tmp5*_tmp80 + _tmp5*_tmp81 + 2*_tmp5*_tmp87 + _tmp5*_tmp95 + _tmp6*_tmp83 + _tmp6*_tmp86
    _tmp97 = (1/2)*_tmp4*_tmp73*_tmp90*r + (1/2)*_tmp4*_tmp78*_tmp91*r - _tmp93 - _tmp94 - _tmp96
    _tmp98 = _tmp1*_tmp82
    _tmp99 = np.sin(th2)
    _tmp100 = _tmp47*_tmp99
    _tmp101 = _tmp100*_tmp98
    _tmp102 = np.sin(_tmp18)
    _tmp103 = _tmp102*_tmp53
    _tmp104 = _tmp103*_tmp98
    _tmp105 = I2_xy*_tmp102
    _tmp106 = I2_yz*_tmp43
    _tmp107 = _tmp45*_tmp6
    _tmp108 = _tmp103*_tmp107 + _tmp105*_tmp5 + _tmp106*_tmp5
    _tmp109 = -_tmp104 + _tmp108
    _tmp110 = I1_xy*_tmp99
    _tmp111 = I1_yz*_tmp41
    _tmp112 = _tmp100*_tmp107 + _tmp110*_tmp5 + _tmp111*_tmp5
    _tmp113 = -_tmp101 + _tmp109 + _tmp112
    _tmp114 = _tmp14*_tmp70*_tmp73 + _tmp14*_tmp77*_tmp78 - _tmp93 - _tmp94 + _tmp96
    _tmp115 = _tmp104 + _tmp108
    _tmp116 = -_tmp101 - _tmp112 - _tmp115
    _tmp117 = -_tmp115
    _tmp118 = _tmp46*lc2
    _tmp119 = _tmp118*np.cos(th3)
    _tmp120 = _tmp105 + _tmp106
    _tmp121 = -_tmp110 - _tmp111 - _tmp120
    _tmp122 = -_tmp120
    _tmp123 = I2_yy + _tmp67
    _tmp124 = _tmp119 + _tmp123
    _JT_0_1 = -_tmp10 + _tmp9
    _JT_0_2 = _tmp24 + _tmp8
    _JT_0_3 = -_tmp10 - _tmp29 + (1/2)*_tmp3*r
    _JT_1_0 = _tmp2 - _tmp7
    _JT_1_2 = (1/2)*_tmp0*r - _tmp24 - _tmp7
    _JT_1_3 = _tmp29 + _tmp30
    _JT_2_2 = -_tmp32 - _tmp34 - _tmp35 - _tmp36
    _JT_2_3 = _tmp25*_tmp31 + _tmp27*_tmp33 + _tmp37 + _tmp38
    _JT_3_2 = -_tmp32 + _tmp35 + _tmp39
    _JT_3_3 = (1/2)*_tmp25*l1 - _tmp37 - _tmp40
    _JT_3_4 = _tmp42 + _tmp44
    _JT_4_3 = -_tmp40
    _Mr_0_0 = _tmp52 + _tmp56 + _tmp89
    _Mr_1_1 = -_tmp52 - _tmp56 + _tmp89
    _Mr_2_2 = _tmp118*np.cos(_tmp71 + th3) + _tmp119 + _tmp74 + _tmp79 + _tmp80 + _tmp81 + _tmp95
    _Mr_3_3 = I1_yy + 2*_tmp119 + _tmp123 + _tmp76
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp39
    _s11 = 0*_tmp44
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp39*_s4 + _JT_4_3*_s9 + _tmp44*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp44
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp39
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp44 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp39*_tmp44
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp44 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp39
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp39*_s44 + _tmp44*_s48
    _s52 = _tmp30*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp44
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp44 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp39
    _s66 = 0*_tmp44
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp44 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp30*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp30*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp39
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp39*_s75 + _JT_4_3*_s79 + _tmp44*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp30*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp44*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp30*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp30*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp39*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp39
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp30*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp30*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp30*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp30*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp30*_tmp39
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp30
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp44
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp39
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp44 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp44 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp39*_s131 + _JT_4_3*_s135 + _tmp44*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp30*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp39*_s155 + _JT_4_3*_s157 + _tmp44*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp39
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp39*_s186 + _JT_4_3*_s188 + _tmp44*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp39*_s213 + _JT_4_3*_s214 + _tmp44*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp30
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp30*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp30*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp44*_s227) - (-_tmp30 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp30*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp30*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp30*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp44*_s234) + (-_tmp30 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp30*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp30*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp30*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp30 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp30*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp30*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp30*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp39*_s243 + _tmp44*_s245) - (-_tmp30 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp30*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp30*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp30*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp30 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp30*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp44
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp30*(_JT_2_2*_tmp44 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp30*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp39*_s264 + _tmp44*_s265) + (-_tmp30 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp30*_s267 + _JT_2_2*_tmp44 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp30*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp30*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp39*_s274 + _JT_4_3*_s276) - (-_tmp30 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp30*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp30*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp30*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp39*_s284 + _JT_4_3*_s285) + (-_tmp30 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp30*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp30*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp30*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp30 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp30*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp92*_s127 + _tmp97*_s163 + _tmp113*_s154 + _tmp109*_s184)
    _Z_0_1 = _inv*(_tmp92*_s90 + _Mr_1_1*_s127 + _tmp114*_s163 + _tmp116*_s154 + _tmp117*_s184)
    _Z_0_2 = _inv*(_tmp97*_s90 + _tmp114*_s127 + _Mr_2_2*_s163 + _tmp121*_s154 + _tmp122*_s184)
    _Z_0_3 = _inv*(_tmp113*_s90 + _tmp116*_s127 + _tmp121*_s163 + _Mr_3_3*_s154 + _tmp124*_s184)
    _Z_0_4 = _inv*(_tmp109*_s90 + _tmp117*_s127 + _tmp122*_s163 + _tmp124*_s154 + _tmp123*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp92*_s212 + _tmp97*_s195 + _tmp113*_s217 + _tmp109*_s210)
    _Z_1_1 = _inv*(_tmp92*_s37 + _Mr_1_1*_s212 + _tmp114*_s195 + _tmp116*_s217 + _tmp117*_s210)
    _Z_1_2 = _inv*(_tmp97*_s37 + _tmp114*_s212 + _Mr_2_2*_s195 + _tmp121*_s217 + _tmp122*_s210)
    _Z_1_3 = _inv*(_tmp113*_s37 + _tmp116*_s212 + _tmp121*_s195 + _Mr_3_3*_s217 + _tmp124*_s210)
    _Z_1_4 = _inv*(_tmp109*_s37 + _tmp117*_s212 + _tmp122*_s195 + _tmp124*_s217 + _tmp123*_s210)
    _Z_2_0 = _inv*(_Mr_0_0*_s100 + _tmp92*_s219 + _tmp97*_s235 + _tmp113*_s230 + _tmp109*_s239)
    _Z_2_1 = _inv*(_tmp92*_s100 + _Mr_1_1*_s219 + _tmp114*_s235 + _tmp116*_s230 + _tmp117*_s239)
    _Z_2_2 = _inv*(_tmp97*_s100 + _tmp114*_s219 + _Mr_2_2*_s235 + _tmp121*_s230 + _tmp122*_s239)
    _Z_2_3 = _inv*(_tmp113*_s100 + _tmp116*_s219 + _tmp121*_s235 + _Mr_3_3*_s230 + _tmp124*_s239)
    _Z_2_4 = _inv*(_tmp109*_s100 + _tmp117*_s219 + _tmp122*_s235 + _tmp124*_s230 + _tmp123*_s239)
    _Z_3_0 = _inv*(_Mr_0_0*_s71 + _tmp92*_s262 + _tmp97*_s250 + _tmp113*_s269 + _tmp109*_s261)
    _Z_3_1 = _inv*(_tmp92*_s71 + _Mr_1_1*_s262 + _tmp114*_s250 + _tmp116*_s269 + _tmp117*_s261)
    _Z_3_2 = _inv*(_tmp97*_s71 + _tmp114*_s262 + _Mr_2_2*_s250 + _tmp121*_s269 + _tmp122*_s261)
    _Z_3_3 = _inv*(_tmp113*_s71 + _tmp116*_s262 + _tmp121*_s250 + _Mr_3_3*_s269 + _tmp124*_s261)
    _Z_3_4 = _inv*(_tmp109*_s71 + _tmp117*_s262 + _tmp122*_s250 + _tmp124*_s269 + _tmp123*_s261)
    _Z_4_0 = _inv*(_Mr_0_0*_s124 + _tmp92*_s272 + _tmp97*_s287 + _tmp113*_s282 + _tmp109*_s294)
    _Z_4_1 = _inv*(_tmp92*_s124 + _Mr_1_1*_s272 + _tmp114*_s287 + _tmp116*_s282 + _tmp117*_s294)
    _Z_4_2 = _inv*(_tmp97*_s124 + _tmp114*_s272 + _Mr_2_2*_s287 + _tmp121*_s282 + _tmp122*_s294)
    _Z_4_3 = _inv*(_tmp113*_s124 + _tmp116*_s272 + _tmp121*_s287 + _Mr_3_3*_s282 + _tmp124*_s294)
    _Z_4_4 = _inv*(_tmp109*_s124 + _tmp117*_s272 + _tmp122*_s287 + _tmp124*_s282 + _tmp123*_s294)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp39
    _s11 = 0*_tmp44
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp39*_s4 + _JT_4_3*_s9 + _tmp44*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp44
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp39
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp44 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp39
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp39*_tmp44
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp44 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp39
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp39*_s44 + _tmp44*_s48
    _s52 = _tmp30*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp44
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp44 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp39
    _s66 = 0*_tmp44
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp44 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp30*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp30*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp39
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp39*_s75 + _JT_4_3*_s79 + _tmp44*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp30*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp44*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp30*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp30*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp39*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp39
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp30*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp30*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp30*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp30*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp30*_tmp39
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp30
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp44
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp39
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp44 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp44 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp39*_s131 + _JT_4_3*_s135 + _tmp44*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp30*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp39*_s155 + _JT_4_3*_s157 + _tmp44*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp39
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp39*_s186 + _JT_4_3*_s188 + _tmp44*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp39*_s213 + _JT_4_3*_s214 + _tmp44*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp30
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp30*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp30*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp44*_s227) - (-_tmp30 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp30*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp30*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp30*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp44*_s234) + (-_tmp30 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp30*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp30*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp30*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp30 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp30*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp30*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp30*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp39*_s243 + _tmp44*_s245) - (-_tmp30 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp30*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp30*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp30*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp30 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp30*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp44
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp30*(_JT_2_2*_tmp44 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp30*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp39*_s264 + _tmp44*_s265) + (-_tmp30 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp30*_s267 + _JT_2_2*_tmp44 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp39
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp30*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp30*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp39*_s274 + _JT_4_3*_s276) - (-_tmp30 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp30*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp30*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp30*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp39*_s284 + _JT_4_3*_s285) + (-_tmp30 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp30*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp30*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp30*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp30 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp30*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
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
    _Mbar_2_0 = _inv*(_Z_0_0*_s100 + _Z_0_1*_s219 + _Z_0_2*_s235 + _Z_0_3*_s230 + _Z_0_4*_s239)
    _Mbar_2_1 = _inv*(_Z_1_0*_s100 + _Z_1_1*_s219 + _Z_1_2*_s235 + _Z_1_3*_s230 + _Z_1_4*_s239)
    _Mbar_2_2 = _inv*(_Z_2_0*_s100 + _Z_2_1*_s219 + _Z_2_2*_s235 + _Z_2_3*_s230 + _Z_2_4*_s239)
    _Mbar_2_3 = _inv*(_Z_3_0*_s100 + _Z_3_1*_s219 + _Z_3_2*_s235 + _Z_3_3*_s230 + _Z_3_4*_s239)
    _Mbar_2_4 = _inv*(_Z_4_0*_s100 + _Z_4_1*_s219 + _Z_4_2*_s235 + _Z_4_3*_s230 + _Z_4_4*_s239)
    _Mbar_3_0 = _inv*(_Z_0_0*_s71 + _Z_0_1*_s262 + _Z_0_2*_s250 + _Z_0_3*_s269 + _Z_0_4*_s261)
    _Mbar_3_1 = _inv*(_Z_1_0*_s71 + _Z_1_1*_s262 + _Z_1_2*_s250 + _Z_1_3*_s269 + _Z_1_4*_s261)
    _Mbar_3_2 = _inv*(_Z_2_0*_s71 + _Z_2_1*_s262 + _Z_2_2*_s250 + _Z_2_3*_s269 + _Z_2_4*_s261)
    _Mbar_3_3 = _inv*(_Z_3_0*_s71 + _Z_3_1*_s262 + _Z_3_2*_s250 + _Z_3_3*_s269 + _Z_3_4*_s261)
    _Mbar_3_4 = _inv*(_Z_4_0*_s71 + _Z_4_1*_s262 + _Z_4_2*_s250 + _Z_4_3*_s269 + _Z_4_4*_s261)
    _Mbar_4_0 = _inv*(_Z_0_0*_s124 + _Z_0_1*_s272 + _Z_0_2*_s287 + _Z_0_3*_s282 + _Z_0_4*_s294)
    _Mbar_4_1 = _inv*(_Z_1_0*_s124 + _Z_1_1*_s272 + _Z_1_2*_s287 + _Z_1_3*_s282 + _Z_1_4*_s294)
    _Mbar_4_2 = _inv*(_Z_2_0*_s124 + _Z_2_1*_s272 + _Z_2_2*_s287 + _Z_2_3*_s282 + _Z_2_4*_s294)
    _Mbar_4_3 = _inv*(_Z_3_0*_s124 + _Z_3_1*_s272 + _Z_3_2*_s287 + _Z_3_3*_s282 + _Z_3_4*_s294)
    _Mbar_4_4 = _inv*(_Z_4_0*_s124 + _Z_4_1*_s272 + _Z_4_2*_s287 + _Z_4_3*_s282 + _Z_4_4*_s294)
    return [_Mbar_0_0, _Mbar_0_1, _Mbar_0_2, _Mbar_0_3, _Mbar_0_4, _Mbar_1_0, _Mbar_1_1, _Mbar_1_2, _Mbar_1_3, _Mbar_1_4, _Mbar_2_0, _Mbar_2_1, _Mbar_2_2, _Mbar_2_3, _Mbar_2_4, _Mbar_3_0, _Mbar_3_1, _Mbar_3_2, _Mbar_3_3, _Mbar_3_4, _Mbar_4_0, _Mbar_4_1, _Mbar_4_2, _Mbar_4_3, _Mbar_4_4]


def task_operational_mass(q, p):
    r"""Mbar = J^-T M' J^-1 (task, eq. 24).

    Returns shape (..., 5, 5). Operations after CSE: 309.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float).reshape((5, 5))
    return _batched(_task_operational_mass_rows, (_q, _p,), (5, 5))


def _task_operational_bias_constants(_p):
    """The terms of task_operational_bias that read the parameters alone."""
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp1 = (1/2)*r
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp23 = _tmp14*l2
    _tmp33 = (1/2)*l1
    _tmp35 = (1/2)*l2
    _tmp48 = l1*m2
    _tmp49 = _tmp48 + lc1*m1
    _tmp52 = (r*r)
    _tmp53 = _tmp4*_tmp52
    _tmp55 = lc2*m2
    _tmp59 = 1/(b*b)
    _tmp60 = (1/2)*I1_xx
    _tmp61 = (1/2)*I1_zz
    _tmp62 = (1/2)*I2_xx
    _tmp63 = (1/2)*I2_zz
    _tmp64 = _tmp59*(l*l)
    _tmp65 = (lc1*lc1)*m1
    _tmp66 = (1/2)*_tmp65
    _tmp67 = (l1*l1)*m2
    _tmp68 = (1/2)*_tmp67
    _tmp69 = (lc2*lc2)*m2
    _tmp70 = (1/2)*_tmp69
    _tmp71 = I0_zz*_tmp59 + It_zz*_tmp59 + _tmp59*_tmp60 + _tmp59*_tmp61 + _tmp59*_tmp62 + _tmp59*_tmp63 + _tmp59*_tmp66 + _tmp59*_tmp68 + _tmp59*_tmp70 + _tmp64*m1 + _tmp64*m2 + _tmp64*mt
    _tmp72 = -I2_xx + I2_zz + _tmp69
    _k0 = 1 / 2 * _tmp72
    _tmp77 = _tmp52*_tmp59
    _tmp78 = _tmp65 + _tmp67
    _tmp79 = -I1_xx + I1_zz + _tmp78
    _k1 = 1 / 2 * _tmp79
    _tmp88 = 2*l
    _tmp89 = _tmp77*_tmp88
    _k2 = _tmp52 * (_tmp71 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp94 = -_tmp72
    _tmp95 = -_tmp79
    _k3 = 1 / 2 * _tmp52 * _tmp59
    _k4 = _tmp52 * (-_tmp71 + 1 / 4 * m0 + 1 / 4 * m1 + 1 / 4 * m2 + 1 / 4 * mt)
    _tmp99 = It_zz + _tmp60 + _tmp61 + _tmp62 + _tmp63 + _tmp66 + _tmp68 + _tmp70
    _k5 = _tmp5 * _tmp99
    _k6 = 1 / 2 * _tmp4
    _k7 = _tmp14 * _tmp72
    _k8 = _tmp14 * _tmp79
    _tmp123 = _tmp48*lc2
    _tmp129 = I2_yy + _tmp69
    _tmp131 = 2*_tmp4
    _tmp133 = _tmp4*_tmp88
    _k9 = -I2_yz
    _k10 = _tmp88 * (m1 + m2 + mt)
    _tmp157 = (1/2)*_tmp77
    _k11 = -I1_yz
    _tmp177 = 4*_tmp4
    _tmp179 = _tmp133*_tmp55
    _tmp199 = _tmp133*_tmp49
    _tmp226 = (1/2)*_tmp53
    _tmp231 = _tmp49*l
    _tmp232 = _tmp55*l
    _tmp234 = (1/4)*_tmp53
    _k12 = _tmp77 * l
    _k13 = _tmp4 * r
    _k14 = _tmp52 * _tmp59
    return (_tmp1, _tmp4, _tmp5, _tmp6, _tmp14, _tmp15, _tmp23, _tmp33, _tmp35, _tmp48, _tmp49, _tmp52, _tmp53, _tmp55, _tmp59, _tmp60, _tmp61, _tmp62, _tmp63, _tmp64, _tmp65, _tmp66, _tmp67, _tmp68, _tmp69, _tmp70, _tmp71, _tmp72, _k0, _tmp77, _tmp78, _tmp79, _k1, _tmp88, _tmp89, _k2, _tmp94, _tmp95, _k3, _k4, _tmp99, _k5, _k6, _k7, _k8, _tmp123, _tmp129, _tmp131, _tmp133, _k9, _k10, _tmp157, _k11, _tmp177, _tmp179, _tmp199, _tmp226, _tmp231, _tmp232, _tmp234, _k12, _k13, _k14,)


#: (p, _task_operational_bias_constants(p), p's bytes or None) of the latest parameter vector.
_TASK_OPERATIONAL_BIAS_CONSTANTS = [(None, (), None)]


def _task_operational_bias_single(_q, _eta, _p):
    """task_operational_bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _c = _TASK_OPERATIONAL_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _TASK_OPERATIONAL_BIAS_CONSTANTS[0] = (_p[:], _task_operational_bias_constants(_p), None)
    _tmp1, _tmp4, _tmp5, _tmp6, _tmp14, _tmp15, _tmp23, _tmp33, _tmp35, _tmp48, _tmp49, _tmp52, _tmp53, _tmp55, _tmp59, _tmp60, _tmp61, _tmp62, _tmp63, _tmp64, _tmp65, _tmp66, _tmp67, _tmp68, _tmp69, _tmp70, _tmp71, _tmp72, _k0, _tmp77, _tmp78, _tmp79, _k1, _tmp88, _tmp89, _k2, _tmp94, _tmp95, _k3, _k4, _tmp99, _k5, _k6, _k7, _k8, _tmp123, _tmp129, _tmp131, _tmp133, _k9, _k10, _tmp157, _k11, _tmp177, _tmp179, _tmp199, _tmp226, _tmp231, _tmp232, _tmp234, _k12, _k13, _k14, = _c[1]
    _tmp0 = math.cos(phi)
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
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
    _tmp26 = _tmp13*_tmp15 + _tmp15*_tmp18 + _tmp22*_tmp23 + _tmp23*_tmp25
    _tmp27 = math.cos(_tmp12)
    _tmp28 = math.cos(_tmp17)
    _tmp29 = math.cos(_tmp21)
    _tmp30 = math.cos(_tmp24)
    _tmp31 = _tmp15*_tmp27 + _tmp15*_tmp28 + _tmp23*_tmp29 + _tmp23*_tmp30
    _tmp32 = _tmp10 + _tmp9
    _tmp34 = _tmp13*_tmp33
    _tmp36 = _tmp22*_tmp35
    _tmp37 = _tmp18*_tmp33
    _tmp38 = _tmp25*_tmp35
    _tmp39 = _tmp28*_tmp33
    _tmp40 = _tmp30*_tmp35
    _tmp41 = -_tmp36 + _tmp38
    _tmp42 = -1/2*_tmp29*l2 + _tmp40
    _tmp43 = math.cos(th2)
    _tmp44 = _tmp43*l1
    _tmp45 = math.cos(_tmp19)
    _tmp46 = _tmp45*l2
    _tmp47 = math.sin(th1)
    _tmp50 = _tmp43*_tmp49
    _tmp51 = _tmp47*_tmp50
    _tmp54 = _tmp51*_tmp53
    _tmp56 = _tmp45*_tmp55
    _tmp57 = _tmp47*_tmp56
    _tmp58 = _tmp53*_tmp57
    _tmp73 = 2*th2
    _tmp74 = _tmp73 + 2*th3
    _tmp75 = math.cos(_tmp74)
    _tmp76 = _k0 * _tmp75
    _tmp80 = math.cos(_tmp73)
    _tmp81 = _k1 * _tmp80
    _tmp82 = math.sin(_tmp73)
    _tmp83 = I1_xz*_tmp82
    _tmp84 = math.sin(_tmp74)
    _tmp85 = I2_xz*_tmp84
    _tmp86 = math.cos(th1)
    _tmp87 = _tmp50*_tmp86
    _tmp90 = _tmp56*_tmp86
    _tmp91 = 2*_tmp44*_tmp56
    _tmp92 = _tmp77*_tmp83 + _tmp77*_tmp85 + _tmp77*_tmp91 + _tmp87*_tmp89 + _tmp89*_tmp90
    _tmp93 = _k2 + _tmp76 * _tmp77 + _tmp77 * _tmp81 + _tmp92
    _tmp96 = _k3 * _tmp75 * _tmp94 + _k3 * _tmp80 * _tmp95 + _k4 - _tmp92
    _tmp97 = _tmp1*_tmp51
    _tmp98 = _tmp1*_tmp57
    _tmp100 = _tmp5 * _tmp83 + _tmp5 * _tmp85 + _tmp5 * _tmp91 + _k5 + _tmp6 * _tmp87 + _tmp6 * _tmp90
    _tmp101 = -_tmp100 + _k6 * _tmp75 * _tmp94 * r + _k6 * _tmp80 * _tmp95 * r - _tmp97 - _tmp98
    _tmp102 = math.sin(th2)
    _tmp103 = _tmp102*_tmp49
    _tmp104 = _tmp1*_tmp86
    _tmp105 = _tmp103*_tmp104
    _tmp106 = math.sin(_tmp19)
    _tmp107 = _tmp106*_tmp55
    _tmp108 = _tmp104*_tmp107
    _tmp109 = I2_xy*_tmp106
    _tmp110 = I2_yz*_tmp45
    _tmp111 = _tmp107*_tmp47
    _tmp112 = _tmp109*_tmp5 + _tmp110*_tmp5 + _tmp111*_tmp6
    _tmp113 = -_tmp108 + _tmp112
    _tmp114 = I1_xy*_tmp102
    _tmp115 = I1_yz*_tmp43
    _tmp116 = _tmp103*_tmp47
    _tmp117 = _tmp114*_tmp5 + _tmp115*_tmp5 + _tmp116*_tmp6
    _tmp118 = -_tmp105 + _tmp113 + _tmp117
    _tmp119 = _tmp100 + _k7 * _tmp75 + _k8 * _tmp80 - _tmp97 - _tmp98
    _tmp120 = _tmp108 + _tmp112
    _tmp121 = -_tmp105 - _tmp117 - _tmp120
    _tmp122 = -_tmp120
    _tmp124 = _tmp123*math.cos(th3)
    _tmp125 = _tmp73 + th3
    _tmp126 = _tmp109 + _tmp110
    _tmp127 = -_tmp114 - _tmp115 - _tmp126
    _tmp128 = -_tmp126
    _tmp130 = _tmp124 + _tmp129
    _tmp132 = I2_xy*_tmp45
    _tmp134 = _tmp133*_tmp57
    _tmp135 = _k9 * _tmp106 * _tmp131 + _tmp131 * _tmp132 + _tmp134
    _tmp136 = _tmp135 - _tmp90
    _tmp137 = th2_dot*th3_dot
    _tmp138 = (th3_dot*th3_dot)
    _tmp139 = (1/2)*_tmp138
    _tmp140 = _tmp133*_tmp51
    _tmp141 = _tmp87 + _tmp90
    _tmp142 = -_tmp134 - _tmp140 + _tmp141
    _tmp143 = -_tmp142
    _tmp144 = (th1_dot*th1_dot)
    _tmp145 = (1/2)*_tmp144
    _tmp146 = _tmp5*th1_dot
    _tmp147 = _tmp146*theta_l_dot
    _tmp148 = _tmp49*math.cos(_tmp16)
    _tmp149 = _tmp19 - th1
    _tmp150 = _tmp55*math.cos(_tmp149)
    _tmp151 = _tmp148 + _tmp150
    _tmp152 = _tmp49*math.cos(_tmp11)
    _tmp153 = _tmp55*math.cos(_tmp20)
    _tmp154 = _tmp152 + _tmp153
    _tmp155 = _tmp151 + _tmp154 + _k10
    _tmp156 = theta_l_dot*theta_r_dot
    _tmp158 = _tmp155*_tmp156*_tmp157
    _tmp159 = _tmp146*theta_r_dot
    _tmp160 = (theta_r_dot*theta_r_dot)
    _tmp161 = _tmp157*_tmp160
    _tmp162 = _tmp107*_tmp44
    _tmp163 = _tmp131*_tmp162
    _tmp164 = _tmp72*_tmp84
    _tmp165 = _tmp164*_tmp4
    _tmp166 = I2_xz*_tmp75
    _tmp167 = 2*_tmp166
    _tmp168 = _tmp167*_tmp4
    _tmp169 = _tmp133*_tmp86
    _tmp170 = _tmp107*_tmp169
    _tmp171 = _tmp111 + _tmp165 - _tmp168 + _tmp170
    _tmp172 = th1_dot*th3_dot
    _tmp173 = I1_xy*_tmp43
    _tmp174 = _k11 * _tmp102 * _tmp131 + _tmp131 * _tmp173
    _tmp175 = (th2_dot*th2_dot)
    _tmp176 = (1/2)*_tmp175
    _tmp178 = math.sin(_tmp20)
    _tmp180 = math.sin(_tmp149)
    _tmp181 = 2*_tmp165 - _tmp166*_tmp177 + _tmp178*_tmp179 + _tmp179*_tmp180
    _tmp182 = -_tmp153 + _tmp181
    _tmp183 = _tmp123*math.sin(th3)
    _tmp184 = _tmp123*math.sin(_tmp125)
    _tmp185 = _tmp131*_tmp184
    _tmp186 = _tmp131*_tmp183 + _tmp185
    _tmp187 = _tmp150 + _tmp182 + _tmp186
    _tmp188 = _tmp187*th3_dot
    _tmp189 = _tmp14*theta_l_dot
    _tmp190 = _tmp14*theta_r_dot
    _tmp191 = _tmp79*_tmp82
    _tmp192 = _tmp191*_tmp4
    _tmp193 = I1_xz*_tmp80
    _tmp194 = 2*_tmp193
    _tmp195 = _tmp194*_tmp4
    _tmp196 = _tmp103*_tmp169
    _tmp197 = th1_dot*th2_dot
    _tmp198 = math.sin(_tmp16)
    _tmp200 = math.sin(_tmp11)
    _tmp201 = _tmp177*_tmp184 - _tmp177*_tmp193 + 2*_tmp192 - _tmp198*_tmp199 + _tmp199*_tmp200
    _tmp202 = _tmp151 - _tmp152 + _tmp182 + _tmp201
    _tmp203 = _tmp202*th2_dot
    _tmp204 = -_tmp135 - _tmp90
    _tmp205 = _tmp140 + _tmp141
    _tmp206 = _tmp134 + _tmp205
    _tmp207 = (theta_l_dot*theta_l_dot)
    _tmp208 = _tmp157*_tmp207
    _tmp209 = _tmp84*_tmp94
    _tmp210 = _tmp111 + _tmp168 - _tmp170 + _tmp209*_tmp4
    _tmp211 = -_tmp150 + _tmp181
    _tmp212 = _tmp153 + _tmp186 + _tmp211
    _tmp213 = _tmp212*th3_dot
    _tmp214 = -_tmp148 + _tmp154 + _tmp201 + _tmp211
    _tmp215 = _tmp214*th2_dot
    _tmp216 = _k9 * _tmp106 + _tmp132
    _tmp217 = -_tmp216
    _tmp218 = 2*_tmp137
    _tmp219 = _tmp156*_tmp77
    _tmp220 = 2*_tmp162
    _tmp221 = _tmp164 - _tmp167
    _tmp222 = _tmp183 + _tmp184 + _tmp221
    _tmp223 = _tmp5*th3_dot
    _tmp224 = _tmp223*theta_l_dot
    _tmp225 = _tmp223*theta_r_dot
    _tmp227 = 2*_tmp184 + _tmp191 - _tmp194 + _tmp221
    _tmp228 = _tmp5*th2_dot
    _tmp229 = _tmp228*theta_l_dot
    _tmp230 = _tmp228*theta_r_dot
    _tmp233 = _tmp178*_tmp232 + _tmp180*_tmp232
    _tmp235 = -_tmp160 + _tmp207
    _tmp236 = _k12 * (-_tmp160 - _tmp207 + 2 * theta_l_dot * theta_r_dot)
    _tmp237 = _tmp0*_tmp236 + _tmp226*_tmp235*_tmp3
    _tmp238 = -_tmp0*_tmp226*_tmp235 + _tmp236*_tmp3
    _tmp239 = _tmp145 + _tmp159 + _tmp161 + _tmp176 + _tmp208 - _k13 * th1_dot * theta_l_dot - _k14 * theta_l_dot * theta_r_dot
    _tmp240 = -_tmp197 + _tmp229 - _tmp230 + _tmp239
    _tmp241 = -_tmp240*l1
    _tmp242 = _tmp197 - _tmp229 + _tmp230 + _tmp239
    _tmp243 = -_tmp242*l1
    _tmp244 = _tmp137 + _tmp139
    _tmp245 = l2*(_tmp172 - _tmp224 + _tmp225 - _tmp240 - _tmp244)
    _tmp246 = l2*(-_tmp172 + _tmp224 - _tmp225 - _tmp242 - _tmp244)
    _JT_0_1 = -_tmp10 + _tmp9
    _JT_0_2 = _tmp26 + _tmp8
    _JT_0_3 = -_tmp10 + (1/2)*_tmp3*r - _tmp31
    _JT_1_0 = _tmp2 - _tmp7
    _JT_1_2 = (1/2)*_tmp0*r - _tmp26 - _tmp7
    _JT_1_3 = _tmp31 + _tmp32
    _JT_2_2 = -_tmp34 - _tmp36 - _tmp37 - _tmp38
    _JT_2_3 = _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40
    _JT_3_2 = -_tmp34 + _tmp37 + _tmp41
    _JT_3_3 = (1/2)*_tmp27*l1 - _tmp39 - _tmp42
    _JT_3_4 = _tmp44 + _tmp46
    _JT_4_3 = -_tmp42
    _Mr_0_0 = _tmp54 + _tmp58 + _tmp93
    _Mr_1_1 = -_tmp54 - _tmp58 + _tmp93
    _Mr_2_2 = _tmp123*math.cos(_tmp125) + _tmp124 + _tmp76 + _tmp81 + _tmp83 + _tmp85 + _tmp99
    _Mr_3_3 = I1_yy + 2*_tmp124 + _tmp129 + _tmp78
    _Vr_0_0 = r*(_tmp136*_tmp137 + _tmp136*_tmp139 + _tmp142*_tmp147 + _tmp143*_tmp145 + _tmp143*_tmp159 - _tmp155*_tmp161 + _tmp158 + _tmp172*(_tmp163 + _tmp171) + _tmp176*(_tmp136 + _tmp140 + _tmp174 - _tmp87) - _tmp188*_tmp189 + _tmp188*_tmp190 - _tmp189*_tmp203 + _tmp190*_tmp203 + _tmp197*(_tmp116 + _tmp171 + _tmp185 + _tmp192 - _tmp195 + _tmp196))
    _Vr_1_0 = r*(_tmp137*_tmp204 + _tmp139*_tmp204 - _tmp145*_tmp206 + _tmp147*_tmp206 - _tmp155*_tmp208 + _tmp158 - _tmp159*_tmp206 + _tmp172*(-_tmp163 + _tmp210) + _tmp176*(-_tmp135 - _tmp174 - _tmp205) + _tmp189*_tmp213 + _tmp189*_tmp215 - _tmp190*_tmp213 - _tmp190*_tmp215 + _tmp197*(_tmp116 - _tmp185 + _tmp195 - _tmp196 + _tmp210 + _tmp4*_tmp82*_tmp95))
    _Vr_2_0 = _tmp138*_tmp217 + _tmp143*_tmp207*_tmp226 + _tmp160*_tmp206*_tmp226 + _tmp172*(_tmp167 + _tmp209 - _tmp220) + _tmp175*(I1_yz*_tmp102 - _tmp173 - _tmp216) - _tmp197*_tmp227 + _tmp217*_tmp218 - _tmp219*_tmp47*_tmp88*(_tmp50 + _tmp56) + _tmp222*_tmp224 - _tmp222*_tmp225 + _tmp227*_tmp229 - _tmp227*_tmp230
    _Vr_3_0 = -_tmp138*_tmp183 + (1/2)*_tmp144*_tmp227 - _tmp147*_tmp227 + (1/4)*_tmp160*_tmp214*_tmp4*_tmp52 - _tmp183*_tmp218 + (1/4)*_tmp202*_tmp207*_tmp4*_tmp52 - _tmp219*(-_tmp198*_tmp231 + _tmp200*_tmp231 + _tmp227 + _tmp233) + _tmp227*_tmp4*r*th1_dot*theta_r_dot
    _Vr_4_0 = _tmp145*(_tmp220 + _tmp221) - _tmp147*_tmp222 + _tmp159*_tmp222 + _tmp160*_tmp212*_tmp234 + _tmp175*_tmp183 + _tmp187*_tmp207*_tmp234 - _tmp219*(_tmp222 + _tmp233)
    _Jdv_2_0 = _tmp237 + _tmp241*_tmp28 + _tmp243*_tmp27 + _tmp245*_tmp30 + _tmp246*_tmp29
    _Jdv_3_0 = _tmp13*_tmp243 + _tmp18*_tmp241 + _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25
    _Jdv_4_0 = -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp138 + _tmp175 + _tmp218)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp41
    _s11 = 0*_tmp46
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp41*_s4 + _JT_4_3*_s9 + _tmp46*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp41
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp46 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp41*_tmp46
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp46 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp41
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp41*_s44 + _tmp46*_s48
    _s52 = _tmp32*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp46 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp41
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp46 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp32*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp32*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp41
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp41*_s75 + _JT_4_3*_s79 + _tmp46*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp32*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp46*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp32*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp32*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp41*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp41
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp32*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp32*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp32*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp32*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp32*_tmp41
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp32
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp46
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp41
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp46 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp46 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp41*_s131 + _JT_4_3*_s135 + _tmp46*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp32*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp41*_s155 + _JT_4_3*_s157 + _tmp46*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp41
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp41*_s186 + _JT_4_3*_s188 + _tmp46*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp41*_s213 + _JT_4_3*_s214 + _tmp46*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp32
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp32*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp32*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp46*_s227) - (-_tmp32 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp32*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp32*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp32*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp46*_s234) + (-_tmp32 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp32*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp32*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp32*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp32 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp32*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp32*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp32*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp41*_s243 + _tmp46*_s245) - (-_tmp32 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp32*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp32*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp32*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp32 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp32*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp46
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp32*(_JT_2_2*_tmp46 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp32*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp41*_s264 + _tmp46*_s265) + (-_tmp32 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp32*_s267 + _JT_2_2*_tmp46 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp32*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp32*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp41*_s274 + _JT_4_3*_s276) - (-_tmp32 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp32*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp32*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp32*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp41*_s284 + _JT_4_3*_s285) + (-_tmp32 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp32*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp32*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp32*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp32 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp32*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp96*_s127 + _tmp101*_s163 + _tmp118*_s154 + _tmp113*_s184)
    _Z_0_1 = _inv*(_tmp96*_s90 + _Mr_1_1*_s127 + _tmp119*_s163 + _tmp121*_s154 + _tmp122*_s184)
    _Z_0_2 = _inv*(_tmp101*_s90 + _tmp119*_s127 + _Mr_2_2*_s163 + _tmp127*_s154 + _tmp128*_s184)
    _Z_0_3 = _inv*(_tmp118*_s90 + _tmp121*_s127 + _tmp127*_s163 + _Mr_3_3*_s154 + _tmp130*_s184)
    _Z_0_4 = _inv*(_tmp113*_s90 + _tmp122*_s127 + _tmp128*_s163 + _tmp130*_s154 + _tmp129*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp96*_s212 + _tmp101*_s195 + _tmp118*_s217 + _tmp113*_s210)
    _Z_1_1 = _inv*(_tmp96*_s37 + _Mr_1_1*_s212 + _tmp119*_s195 + _tmp121*_s217 + _tmp122*_s210)
    _Z_1_2 = _inv*(_tmp101*_s37 + _tmp119*_s212 + _Mr_2_2*_s195 + _tmp127*_s217 + _tmp128*_s210)
    _Z_1_3 = _inv*(_tmp118*_s37 + _tmp121*_s212 + _tmp127*_s195 + _Mr_3_3*_s217 + _tmp130*_s210)
    _Z_1_4 = _inv*(_tmp113*_s37 + _tmp122*_s212 + _tmp128*_s195 + _tmp130*_s217 + _tmp129*_s210)
    _Z_2_0 = _inv*(_Mr_0_0*_s100 + _tmp96*_s219 + _tmp101*_s235 + _tmp118*_s230 + _tmp113*_s239)
    _Z_2_1 = _inv*(_tmp96*_s100 + _Mr_1_1*_s219 + _tmp119*_s235 + _tmp121*_s230 + _tmp122*_s239)
    _Z_2_2 = _inv*(_tmp101*_s100 + _tmp119*_s219 + _Mr_2_2*_s235 + _tmp127*_s230 + _tmp128*_s239)
    _Z_2_3 = _inv*(_tmp118*_s100 + _tmp121*_s219 + _tmp127*_s235 + _Mr_3_3*_s230 + _tmp130*_s239)
    _Z_2_4 = _inv*(_tmp113*_s100 + _tmp122*_s219 + _tmp128*_s235 + _tmp130*_s230 + _tmp129*_s239)
    _Z_3_0 = _inv*(_Mr_0_0*_s71 + _tmp96*_s262 + _tmp101*_s250 + _tmp118*_s269 + _tmp113*_s261)
    _Z_3_1 = _inv*(_tmp96*_s71 + _Mr_1_1*_s262 + _tmp119*_s250 + _tmp121*_s269 + _tmp122*_s261)
    _Z_3_2 = _inv*(_tmp101*_s71 + _tmp119*_s262 + _Mr_2_2*_s250 + _tmp127*_s269 + _tmp128*_s261)
    _Z_3_3 = _inv*(_tmp118*_s71 + _tmp121*_s262 + _tmp127*_s250 + _Mr_3_3*_s269 + _tmp130*_s261)
    _Z_3_4 = _inv*(_tmp113*_s71 + _tmp122*_s262 + _tmp128*_s250 + _tmp130*_s269 + _tmp129*_s261)
    _Z_4_0 = _inv*(_Mr_0_0*_s124 + _tmp96*_s272 + _tmp101*_s287 + _tmp118*_s282 + _tmp113*_s294)
    _Z_4_1 = _inv*(_tmp96*_s124 + _Mr_1_1*_s272 + _tmp119*_s287 + _tmp121*_s282 + _tmp122*_s294)
    _Z_4_2 = _inv*(_tmp101*_s124 + _tmp119*_s272 + _Mr_2_2*_s287 + _tmp127*_s282 + _tmp128*_s294)
    _Z_4_3 = _inv*(_tmp118*_s124 + _tmp121*_s272 + _tmp127*_s287 + _Mr_3_3*_s282 + _tmp130*_s294)
    _Z_4_4 = _inv*(_tmp113*_s124 + _tmp122*_s272 + _tmp128*_s287 + _tmp130*_s282 + _tmp129*_s294)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp41
    _s11 = 0*_tmp46
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp41*_s4 + _JT_4_3*_s9 + _tmp46*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp41
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp46 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp41*_tmp46
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp46 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp41
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp41*_s44 + _tmp46*_s48
    _s52 = _tmp32*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp46 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp41
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp46 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp32*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp32*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp41
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp41*_s75 + _JT_4_3*_s79 + _tmp46*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp32*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp46*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp32*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp32*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp41*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp41
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp32*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp32*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp32*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp32*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp32*_tmp41
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp32
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp46
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp41
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp46 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp46 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp41*_s131 + _JT_4_3*_s135 + _tmp46*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp32*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp41*_s155 + _JT_4_3*_s157 + _tmp46*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp41
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp41*_s186 + _JT_4_3*_s188 + _tmp46*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp41*_s213 + _JT_4_3*_s214 + _tmp46*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp32
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp32*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp32*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp46*_s227) - (-_tmp32 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp32*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp32*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp32*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp46*_s234) + (-_tmp32 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp32*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp32*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp32*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp32 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp32*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp32*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp32*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp41*_s243 + _tmp46*_s245) - (-_tmp32 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp32*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp32*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp32*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp32 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp32*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp46
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp32*(_JT_2_2*_tmp46 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp32*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp41*_s264 + _tmp46*_s265) + (-_tmp32 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp32*_s267 + _JT_2_2*_tmp46 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp32*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp32*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp41*_s274 + _JT_4_3*_s276) - (-_tmp32 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp32*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp32*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp32*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp41*_s284 + _JT_4_3*_s285) + (-_tmp32 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp32*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp32*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp32*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp32 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp32*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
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
    _Mbar_2_0 = _inv*(_Z_0_0*_s100 + _Z_0_1*_s219 + _Z_0_2*_s235 + _Z_0_3*_s230 + _Z_0_4*_s239)
    _Mbar_2_1 = _inv*(_Z_1_0*_s100 + _Z_1_1*_s219 + _Z_1_2*_s235 + _Z_1_3*_s230 + _Z_1_4*_s239)
    _Mbar_2_2 = _inv*(_Z_2_0*_s100 + _Z_2_1*_s219 + _Z_2_2*_s235 + _Z_2_3*_s230 + _Z_2_4*_s239)
    _Mbar_2_3 = _inv*(_Z_3_0*_s100 + _Z_3_1*_s219 + _Z_3_2*_s235 + _Z_3_3*_s230 + _Z_3_4*_s239)
    _Mbar_2_4 = _inv*(_Z_4_0*_s100 + _Z_4_1*_s219 + _Z_4_2*_s235 + _Z_4_3*_s230 + _Z_4_4*_s239)
    _Mbar_3_0 = _inv*(_Z_0_0*_s71 + _Z_0_1*_s262 + _Z_0_2*_s250 + _Z_0_3*_s269 + _Z_0_4*_s261)
    _Mbar_3_1 = _inv*(_Z_1_0*_s71 + _Z_1_1*_s262 + _Z_1_2*_s250 + _Z_1_3*_s269 + _Z_1_4*_s261)
    _Mbar_3_2 = _inv*(_Z_2_0*_s71 + _Z_2_1*_s262 + _Z_2_2*_s250 + _Z_2_3*_s269 + _Z_2_4*_s261)
    _Mbar_3_3 = _inv*(_Z_3_0*_s71 + _Z_3_1*_s262 + _Z_3_2*_s250 + _Z_3_3*_s269 + _Z_3_4*_s261)
    _Mbar_3_4 = _inv*(_Z_4_0*_s71 + _Z_4_1*_s262 + _Z_4_2*_s250 + _Z_4_3*_s269 + _Z_4_4*_s261)
    _Mbar_4_0 = _inv*(_Z_0_0*_s124 + _Z_0_1*_s272 + _Z_0_2*_s287 + _Z_0_3*_s282 + _Z_0_4*_s294)
    _Mbar_4_1 = _inv*(_Z_1_0*_s124 + _Z_1_1*_s272 + _Z_1_2*_s287 + _Z_1_3*_s282 + _Z_1_4*_s294)
    _Mbar_4_2 = _inv*(_Z_2_0*_s124 + _Z_2_1*_s272 + _Z_2_2*_s287 + _Z_2_3*_s282 + _Z_2_4*_s294)
    _Mbar_4_3 = _inv*(_Z_3_0*_s124 + _Z_3_1*_s272 + _Z_3_2*_s287 + _Z_3_3*_s282 + _Z_3_4*_s294)
    _Mbar_4_4 = _inv*(_Z_4_0*_s124 + _Z_4_1*_s272 + _Z_4_2*_s287 + _Z_4_3*_s282 + _Z_4_4*_s294)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp41
    _s11 = 0*_tmp46
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp41*_s4 + _JT_4_3*_s9 + _tmp46*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp41
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp46 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp41*_tmp46
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp46 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp41
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp41*_s44 + _tmp46*_s48
    _s52 = _tmp32*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp46 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp41
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp46 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp32*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp32*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp41
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp41*_s75 + _JT_4_3*_s79 + _tmp46*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp32*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp46*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp32*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp32*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp41*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp41
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp32*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp32*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _tmp32*_JT_1_2
    _s128 = _JT_1_3*0
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _tmp32*_JT_2_2
    _s132 = 0*_JT_2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _tmp32*_tmp41
    _s136 = 0*_JT_4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _JT_0_2*_tmp32
    _s139 = _JT_0_3*0 + _s138
    _s140 = _JT_2_3 + _tmp46
    _s141 = -_s140
    _s142 = _JT_1_3*_JT_2_2
    _s143 = 0*_tmp41
    _s144 = _s142 + _s143
    _s145 = 0*_JT_4_3
    _s146 = -_JT_2_3*_tmp46 + _s145
    _s147 = -_JT_1_2*_s141 - _s144 - _s146
    _s148 = _JT_2_2*_JT_2_3
    _s149 = _JT_2_2*_JT_4_3
    _s150 = _JT_2_3*_tmp46 - _s145
    _s151 = -_JT_1_2*_s150 - _JT_1_3*(_s148 + _s24) - 0*(_s149 + _s32) - _s141*_s144
    _s152 = -_JT_1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _tmp32*_JT_3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _JT_1_3*_JT_3_2 + _s143
    _s158 = -_JT_1_2*_s22 - _s157 - _s27
    _s159 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s157*_s22
    _s160 = -_JT_1_2 - _s21
    _s161 = 0*0
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = 0*0
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = 0*_JT_3_4
    _s168 = 0*_JT_3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _JT_2_3 + _JT_3_4
    _s171 = -_s170
    _s172 = 0*_JT_3_2 + _s142
    _s173 = 0*_JT_3_3
    _s174 = -_JT_2_3*_JT_3_4 + _s173
    _s175 = -_JT_1_2*_s171 - _s172 - _s174
    _s176 = 0*_JT_3_2
    _s177 = _JT_2_2*_JT_3_3
    _s178 = _JT_2_3*_JT_3_4 - _s173
    _s179 = -_JT_1_2*_s178 - _JT_1_3*(_s148 + _s176) - 0*(_JT_3_2*_JT_3_4 + _s177) - _s171*_s172
    _s180 = -_JT_1_2 - _s170
    _s181 = _JT_1_0*_JT_1_2
    _s182 = _s181 + _s20
    _s183 = _JT_1_0*_JT_3_2
    _s184 = _s183 + _s8
    _s185 = _JT_1_0*_tmp41
    _s186 = _s12 + _s185
    _s187 = _JT_0_2*_JT_1_0
    _s188 = _JT_0_3*0
    _s189 = 0*0
    _s190 = _s188 + _s189
    _s191 = 0*0
    _s192 = _JT_1_3*0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = 0*0
    _s196 = 0*_JT_2_3
    _s197 = _JT_1_0*_JT_2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = 0*_JT_3_4
    _s200 = 0*_JT_3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = 0*0
    _s203 = _JT_0_3*0
    _s204 = _s187 + _s203
    _s205 = _JT_0_2*0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = 0*_JT_4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _JT_0_1*0
    _s211 = _JT_1_0*_tmp32
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _JT_1_0*0
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _JT_1_0*0
    _s218 = _s208 + _s217
    _s219 = _JT_0_1*_JT_1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _JT_1_0*0
    _s223 = _s222 + _s8
    _s224 = _s12 + _s217
    _s225 = _s191 + _s212
    _s226 = _s195 + _s215
    _s227 = _s200 + _s222
    _s228 = _s19 + _s211
    _s229 = _s228 + _s53
    _s230 = _s222 + _s42
    _s231 = _s230 + _s7
    _s232 = _s11 + _s217
    _s233 = _s232 + _s46
    _s234 = _JT_0_2*0
    _s235 = _s189 + _s234
    _s236 = _JT_1_2*0
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _JT_2_2 + _JT_3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _JT_2_2 + _tmp46
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _JT_0_3*0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _JT_2_2 + _JT_4_3
    _s261 = -_s260
    _s262 = _JT_2_3*_tmp41
    _s263 = _JT_1_3*0
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _JT_2_2 + _JT_3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
    _a_0_0 = _inv*(_Vr_0_0*_s90 + _Vr_1_0*(_JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)) + _Vr_2_0*(-_JT_0_1*_s159 - _JT_0_2*(_JT_1_2*_s153 + _JT_1_3*_s155 + 0*_s156) - _JT_0_3*(_JT_3_2*_s153 + _JT_3_3*_s155 + _JT_3_4*_s156) - 0*(_tmp41*_s153 + _JT_4_3*_s155 + _tmp46*_s156) + _s158*(-_s126 - _s138) + _s160*(-_JT_0_2*_s153 - _JT_0_3*_s155 - 0*_s156)) + _Vr_3_0*(_JT_0_1*_s151 + _JT_0_2*(_JT_1_2*_s130 + _JT_1_3*_s134 + 0*_s137) + _JT_0_3*(_JT_2_2*_s130 + _JT_2_3*_s134 + 0*_s137) + 0*(_tmp41*_s130 + _JT_4_3*_s134 + _tmp46*_s137) - _s147*(-_s125 - _s139) - _s152*(-_JT_0_2*_s130 - _JT_0_3*_s134 - 0*_s137)) + _Vr_4_0*(-_JT_0_1*_s179 - _JT_0_2*(_JT_1_2*_s163 + _JT_1_3*_s166 + 0*_s169) - _JT_0_3*(_JT_2_2*_s163 + _JT_2_3*_s166 + 0*_s169) - 0*(_JT_3_2*_s163 + _JT_3_3*_s166 + _JT_3_4*_s169) + _s175*(-0*0 - _s139) + _s180*(-_JT_0_2*_s163 - _JT_0_3*_s166 - 0*_s169)))
    _a_1_0 = _inv*(_Vr_0_0*_s37 + _Vr_1_0*(-_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s190 - _s205) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)) + _Vr_2_0*(_tmp8*_s159 + _JT_0_2*(_JT_1_2*_s182 + _JT_1_3*_s184 + 0*_s186) + _JT_0_3*(_JT_3_2*_s182 + _JT_3_3*_s184 + _JT_3_4*_s186) + 0*(_tmp41*_s182 + _JT_4_3*_s184 + _tmp46*_s186) - _s158*(-_s187 - _s190) - _s160*(-_JT_0_2*_s182 - _JT_0_3*_s184 - 0*_s186)) + _Vr_3_0*(-_tmp8*_s151 - _JT_0_2*(_JT_1_2*_s206 + _JT_1_3*_s207 + 0*_s209) - _JT_0_3*(_JT_2_2*_s206 + _JT_2_3*_s207 + 0*_s209) - 0*(_tmp41*_s206 + _JT_4_3*_s207 + _tmp46*_s209) + _s147*(-_s189 - _s204) + _s152*(-_JT_0_2*_s206 - _JT_0_3*_s207 - 0*_s209)) + _Vr_4_0*(_tmp8*_s179 + _JT_0_2*(_JT_1_2*_s194 + _JT_1_3*_s198 + 0*_s201) + _JT_0_3*(_JT_2_2*_s194 + _JT_2_3*_s198 + 0*_s201) + 0*(_JT_3_2*_s194 + _JT_3_3*_s198 + _JT_3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_JT_0_2*_s194 - _JT_0_3*_s198 - 0*_s201)))
    _a_2_0 = _inv*(_Vr_0_0*_s100 + _Vr_1_0*(_tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s190 - _s210) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)) + _Vr_2_0*(-_tmp8*(-_tmp32*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp32*_s221 + _JT_1_3*_s223 + 0*_s224) - _JT_0_3*(0*_s221 + _JT_3_3*_s223 + _JT_3_4*_s224) - 0*(0*_s221 + _JT_4_3*_s223 + _tmp46*_s224) + (-_tmp32 - _s21)*(-_JT_0_1*_s221 - _JT_0_3*_s223 - 0*_s224) + (-_s190 - _s219)*(-_tmp32*_s22 - _s27 - _s89)) + _Vr_3_0*(_tmp8*(-_tmp32*_s150 - _JT_1_3*_s133 - 0*_s136 - _s129*_s141) + _JT_0_1*(_tmp32*_s213 + _JT_1_3*_s216 + 0*_s218) + _JT_0_3*(0*_s213 + _JT_2_3*_s216 + 0*_s218) + 0*(0*_s213 + _JT_4_3*_s216 + _tmp46*_s218) - (-_tmp32 - _s140)*(-_JT_0_1*_s213 - _JT_0_3*_s216 - 0*_s218) - (-_s189 - _s220)*(-_tmp32*_s141 - _s129 - _s146)) + _Vr_4_0*(-_tmp8*(-_tmp32*_s178 - _JT_1_3*_s165 - 0*_s168 - _s162*_s171) - _JT_0_1*(_tmp32*_s225 + _JT_1_3*_s226 + 0*_s227) - _JT_0_3*(0*_s225 + _JT_2_3*_s226 + 0*_s227) - 0*(0*_s225 + _JT_3_3*_s226 + _JT_3_4*_s227) + (-_tmp32 - _s170)*(-_JT_0_1*_s225 - _JT_0_3*_s226 - 0*_s227) + (-_s202 - _s220)*(-_tmp32*_s171 - _s162 - _s174)))
    _a_3_0 = _inv*(_Vr_0_0*_s71 + _Vr_1_0*(-_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s210 - _s235) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)) + _Vr_2_0*(_tmp8*(-_tmp32*_s68 - _JT_1_2*_s64 - 0*_s67 - _s237*_s56) + _JT_0_1*(_tmp32*_s229 + _JT_1_2*_s231 + 0*_s233) + _JT_0_2*(0*_s229 + _JT_3_2*_s231 + _JT_3_4*_s233) + 0*(0*_s229 + _tmp41*_s231 + _tmp46*_s233) - (-_tmp32 - _s55)*(-_JT_0_1*_s229 - _JT_0_2*_s231 - 0*_s233) - (-_s219 - _s235)*(-_tmp32*_s56 - _s237 - _s60)) + _Vr_3_0*(-_tmp8*(-_tmp32*(_JT_2_2*_tmp46 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s252*_s253) - _JT_0_1*(_tmp32*_s248 + _JT_1_2*_s249 + 0*_s250) - _JT_0_2*(0*_s248 + _JT_2_2*_s249 + 0*_s250) - 0*(0*_s248 + _tmp41*_s249 + _tmp46*_s250) + (-_tmp32 - _s251)*(-_JT_0_1*_s248 - _JT_0_2*_s249 - 0*_s250) + (-_s189 - _s244)*(-_tmp32*_s252 + _JT_2_2*_tmp46 - _s24 - _s253)) + _Vr_4_0*(_tmp8*(-_tmp32*(_JT_2_2*_JT_3_4 - _s176) - _JT_1_2*(_s164 + _s72) - 0*(_s167 + _s76) - _s246*_s247) + _JT_0_1*(_tmp32*_s239 + _JT_1_2*_s241 + 0*_s243) + _JT_0_2*(0*_s239 + _JT_2_2*_s241 + 0*_s243) + 0*(0*_s239 + _JT_3_2*_s241 + _JT_3_4*_s243) - (-_tmp32 - _s245)*(-_JT_0_1*_s239 - _JT_0_2*_s241 - 0*_s243) - (-_s202 - _s244)*(-_tmp32*_s246 + _JT_2_2*_JT_3_4 - _s176 - _s247)))
    _a_4_0 = _inv*(_Vr_0_0*_s124 + _Vr_1_0*(_tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)) + _Vr_2_0*(-_tmp8*(-_tmp32*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s268) - _JT_0_1*(_tmp32*_s265 + _JT_1_2*_s266 + _JT_1_3*_s267) - _JT_0_2*(0*_s265 + _JT_3_2*_s266 + _JT_3_3*_s267) - _JT_0_3*(0*_s265 + _tmp41*_s266 + _JT_4_3*_s267) + (-_tmp32 - _s111)*(-_JT_0_1*_s265 - _JT_0_2*_s266 - _JT_0_3*_s267) + (-_s219 - _s255)*(-_tmp32*_s112 - _s116 - _s268)) + _Vr_3_0*(_tmp8*(-_tmp32*(_s149 - _s262) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s261*_s264) + _JT_0_1*(_tmp32*_s256 + _JT_1_2*_s257 + _JT_1_3*_s259) + _JT_0_2*(0*_s256 + _JT_2_2*_s257 + _JT_2_3*_s259) + _JT_0_3*(0*_s256 + _tmp41*_s257 + _JT_4_3*_s259) - (-_tmp32 - _s260)*(-_JT_0_1*_s256 - _JT_0_2*_s257 - _JT_0_3*_s259) - (-_s244 - _s254)*(-_tmp32*_s261 + _JT_2_2*_JT_4_3 - _s262 - _s264)) + _Vr_4_0*(-_tmp8*(-_tmp32*(_s177 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s273*_s274) - _JT_0_1*(_tmp32*_s269 + _JT_1_2*_s270 + _JT_1_3*_s271) - _JT_0_2*(0*_s269 + _JT_2_2*_s270 + _JT_2_3*_s271) - _JT_0_3*(0*_s269 + _JT_3_2*_s270 + _JT_3_3*_s271) + (-_tmp32 - _s272)*(-_JT_0_1*_s269 - _JT_0_2*_s270 - _JT_0_3*_s271) + (-_s188 - _s244)*(-_tmp32*_s273 + _JT_2_2*_JT_3_3 - _s23 - _s274)))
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
    _tmp11 = th1 + th2
    _tmp12 = _tmp11 + phi
    _tmp13 = np.sin(_tmp12)
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp16 = th1 - th2
    _tmp17 = _tmp16 + phi
    _tmp18 = np.sin(_tmp17)
    _tmp19 = th2 + th3
    _tmp20 = _tmp19 + th1
    _tmp21 = _tmp20 + phi
    _tmp22 = np.sin(_tmp21)
    _tmp23 = _tmp14*l2
    _tmp24 = _tmp17 - th3
    _tmp25 = np.sin(_tmp24)
    _tmp26 = _tmp13*_tmp15 + _tmp15*_tmp18 + _tmp22*_tmp23 + _tmp23*_tmp25
    _tmp27 = np.cos(_tmp12)
    _tmp28 = np.cos(_tmp17)
    _tmp29 = np.cos(_tmp21)
    _tmp30 = np.cos(_tmp24)
    _tmp31 = _tmp15*_tmp27 + _tmp15*_tmp28 + _tmp23*_tmp29 + _tmp23*_tmp30
    _tmp32 = _tmp10 + _tmp9
    _tmp33 = (1/2)*l1
    _tmp34 = _tmp13*_tmp33
    _tmp35 = (1/2)*l2
    _tmp36 = _tmp22*_tmp35
    _tmp37 = _tmp18*_tmp33
    _tmp38 = _tmp25*_tmp35
    _tmp39 = _tmp28*_tmp33
    _tmp40 = _tmp30*_tmp35
    _tmp41 = -_tmp36 + _tmp38
    _tmp42 = -1/2*_tmp29*l2 + _tmp40
    _tmp43 = np.cos(th2)
    _tmp44 = _tmp43*l1
    _tmp45 = np.cos(_tmp19)
    _tmp46 = _tmp45*l2
    _tmp47 = np.sin(th1)
    _tmp48 = l1*m2
    _tmp49 = _tmp48 + lc1*m1
    _tmp50 = _tmp43*_tmp49
    _tmp51 = _tmp47*_tmp50
    _tmp52 = r**2
    _tmp53 = _tmp4*_tmp52
    _tmp54 = _tmp51*_tmp53
    _tmp55 = lc2*m2
    _tmp56 = _tmp45*_tmp55
    _tmp57 = _tmp47*_tmp56
    _tmp58 = _tmp53*_tmp57
    _tmp59 = 1/b**2
    _tmp60 = (1/2)*I1_xx
    _tmp61 = (1/2)*I1_zz
    _tmp62 = (1/2)*I2_xx
    _tmp63 = (1/2)*I2_zz
    _tmp64 = _tmp59*l**2
    _tmp65 = lc1**2*m1
    _tmp66 = (1/2)*_tmp65
    _tmp67 = l1**2*m2
    _tmp68 = (1/2)*_tmp67
    _tmp69 = lc2**2*m2
    _tmp70 = (1/2)*_tmp69
    _tmp71 = I0_zz*_tmp59 + It_zz*_tmp59 + _tmp59*_tmp60 + _tmp59*_tmp61 + _tmp59*_tmp62 + _tmp59*_tmp63 + _tmp59*_tmp66 + _tmp59*_tmp68 + _tmp59*_tmp70 + _tmp64*m1 + _tmp64*m2 + _tmp64*mt
    _tmp72 = -I2_xx + I2_zz + _tmp69
    _tmp73 = 2*th2
    _tmp74 = _tmp73 + 2*th3
    _tmp75 = np.cos(_tmp74)
    _tmp76 = (1/2)*_tmp72*_tmp75
    _tmp77 = _tmp52*_tmp59
    _tmp78 = _tmp65 + _tmp67
    _tmp79 = -I1_xx + I1_zz + _tmp78
    _tmp80 = np.cos(_tmp73)
    _tmp81 = (1/2)*_tmp79*_tmp80
    _tmp82 = np.sin(_tmp73)
    _tmp83 = I1_xz*_tmp82
    _tmp84 = np.sin(_tmp74)
    _tmp85 = I2_xz*_tmp84
    _tmp86 = np.cos(th1)
    _tmp87 = _tmp50*_tmp86
    _tmp88 = 2*l
    _tmp89 = _tmp77*_tmp88
    _tmp90 = _tmp56*_tmp86
    _tmp91 = 2*_tmp44*_tmp56
    _tmp92 = _tmp77*_tmp83 + _tmp77*_tmp85 + _tmp77*_tmp91 + _tmp87*_tmp89 + _tmp89*_tmp90
    _tmp93 = _tmp52*(_tmp71 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) + _tmp76*_tmp77 + _tmp77*_tmp81 + _tmp92
    _tmp94 = -_tmp72
    _tmp95 = -_tmp79
    _tmp96 = (1/2)*_tmp52*_tmp59*_tmp75*_tmp94 + (1/2)*_tmp52*_tmp59*_tmp80*_tmp95 + _tmp52*(-_tmp71 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp92
    _tmp97 = _tmp1*_tmp51
    _tmp98 = _tmp1*_tmp57
    _tmp99 = It_zz + _tmp60 + _tmp61 + _tmp62 + _tmp63 + _tmp66 + _tmp68 + _tmp70
    _tmp100 = _tmp5*_tmp83 + _tmp5*_tmp85 + _tmp5*_tmp91 + _tmp5*_tmp99 + _tmp6*_tmp87 + _tmp6*_tmp90
    _tmp101 = -_tmp100 + (1/2)*_tmp4*_tmp75*_tmp94*r + (1/2)*_tmp4*_tmp80*_tmp95*r - _tmp97 - _tmp98
    _tmp102 = np.sin(th2)
    _tmp103 = _tmp102*_tmp49
    _tmp104 = _tmp1*_tmp86
    _tmp105 = _tmp103*_tmp104
    _tmp106 = np.sin(_tmp19)
    _tmp107 = _tmp106*_tmp55
    _tmp108 = _tmp104*_tmp107
    _tmp109 = I2_xy*_tmp106
    _tmp110 = I2_yz*_tmp45
    _tmp111 = _tmp107*_tmp47
    _tmp112 = _tmp109*_tmp5 + _tmp110*_tmp5 + _tmp111*_tmp6
    _tmp113 = -_tmp108 + _tmp112
    _tmp114 = I1_xy*_tmp102
    _tmp115 = I1_yz*_tmp43
    _tmp116 = _tmp103*_tmp47
    _tmp117 = _tmp114*_tmp5 + _tmp115*_tmp5 + _tmp116*_tmp6
    _tmp118 = -_tmp105 + _tmp113 + _tmp117
    _tmp119 = _tmp100 + _tmp14*_tmp72*_tmp75 + _tmp14*_tmp79*_tmp80 - _tmp97 - _tmp98
    _tmp120 = _tmp108 + _tmp112
    _tmp121 = -_tmp105 - _tmp117 - _tmp120
    _tmp122 = -_tmp120
    _tmp123 = _tmp48*lc2
    _tmp124 = _tmp123*np.cos(th3)
    _tmp125 = _tmp73 + th3
    _tmp126 = _tmp109 + _tmp110
    _tmp127 = -_tmp114 - _tmp115 - _tmp126
    _tmp128 = -_tmp126
    _tmp129 = I2_yy + _tmp69
    _tmp130 = _tmp124 + _tmp129
    _tmp131 = 2*_tmp4
    _tmp132 = I2_xy*_tmp45
    _tmp133 = _tmp4*_tmp88
    _tmp134 = _tmp133*_tmp57
    _tmp135 = -I2_yz*_tmp106*_tmp131 + _tmp131*_tmp132 + _tmp134
    _tmp136 = _tmp135 - _tmp90
    _tmp137 = th2_dot*th3_dot
    _tmp138 = th3_dot**2
    _tmp139 = (1/2)*_tmp138
    _tmp140 = _tmp133*_tmp51
    _tmp141 = _tmp87 + _tmp90
    _tmp142 = -_tmp134 - _tmp140 + _tmp141
    _tmp143 = -_tmp142
    _tmp144 = th1_dot**2
    _tmp145 = (1/2)*_tmp144
    _tmp146 = _tmp5*th1_dot
    _tmp147 = _tmp146*theta_l_dot
    _tmp148 = _tmp49*np.cos(_tmp16)
    _tmp149 = _tmp19 - th1
    _tmp150 = _tmp55*np.cos(_tmp149)
    _tmp151 = _tmp148 + _tmp150
    _tmp152 = _tmp49*np.cos(_tmp11)
    _tmp153 = _tmp55*np.cos(_tmp20)
    _tmp154 = _tmp152 + _tmp153
    _tmp155 = _tmp151 + _tmp154 + _tmp88*(m1 + m2 + mt)
    _tmp156 = theta_l_dot*theta_r_dot
    _tmp157 = (1/2)*_tmp77
    _tmp158 = _tmp155*_tmp156*_tmp157
    _tmp159 = _tmp146*theta_r_dot
    _tmp160 = theta_r_dot**2
    _tmp161 = _tmp157*_tmp160
    _tmp162 = _tmp107*_tmp44
    _tmp163 = _tmp131*_tmp162
    _tmp164 = _tmp72*_tmp84
    _tmp165 = _tmp164*_tmp4
    _tmp166 = I2_xz*_tmp75
    _tmp167 = 2*_tmp166
    _tmp168 = _tmp167*_tmp4
    _tmp169 = _tmp133*_tmp86
    _tmp170 = _tmp107*_tmp169
    _tmp171 = _tmp111 + _tmp165 - _tmp168 + _tmp170
    _tmp172 = th1_dot*th3_dot
    _tmp173 = I1_xy*_tmp43
    _tmp174 = -I1_yz*_tmp102*_tmp131 + _tmp131*_tmp173
    _tmp175 = th2_dot**2
    _tmp176 = (1/2)*_tmp175
    _tmp177 = 4*_tmp4
    _tmp178 = np.sin(_tmp20)
    _tmp179 = _tmp133*_tmp55
    _tmp180 = np.sin(_tmp149)
    _tmp181 = 2*_tmp165 - _tmp166*_tmp177 + _tmp178*_tmp179 + _tmp179*_tmp180
    _tmp182 = -_tmp153 + _tmp181
    _tmp183 = _tmp123*np.sin(th3)
    _tmp184 = _tmp123*np.sin(_tmp125)
    _tmp185 = _tmp131*_tmp184
    _tmp186 = _tmp131*_tmp183 + _tmp185
    _tmp187 = _tmp150 + _tmp182 + _tmp186
    _tmp188 = _tmp187*th3_dot
    _tmp189 = _tmp14*theta_l_dot
    _tmp190 = _tmp14*theta_r_dot
    _tmp191 = _tmp79*_tmp82
    _tmp192 = _tmp191*_tmp4
    _tmp193 = I1_xz*_tmp80
    _tmp194 = 2*_tmp193
    _tmp195 = _tmp194*_tmp4
    _tmp196 = _tmp103*_tmp169
    _tmp197 = th1_dot*th2_dot
    _tmp198 = np.sin(_tmp16)
    _tmp199 = _tmp133*_tmp49
    _tmp200 = np.sin(_tmp11)
    _tmp201 = _tmp177*_tmp184 - _tmp177*_tmp193 + 2*_tmp192 - _tmp198*_tmp199 + _tmp199*_tmp200
    _tmp202 = _tmp151 - _tmp152 + _tmp182 + _tmp201
    _tmp203 = _tmp202*th2_dot
    _tmp204 = -_tmp135 - _tmp90
    _tmp205 = _tmp140 + _tmp141
    _tmp206 = _tmp134 + _tmp205
    _tmp207 = theta_l_dot**2
    _tmp208 = _tmp157*_tmp207
    _tmp209 = _tmp84*_tmp94
    _tmp210 = _tmp111 + _tmp168 - _tmp170 + _tmp209*_tmp4
    _tmp211 = -_tmp150 + _tmp181
    _tmp212 = _tmp153 + _tmp186 + _tmp211
    _tmp213 = _tmp212*th3_dot
    _tmp214 = -_tmp148 + _tmp154 + _tmp201 + _tmp211
    _tmp215 = _tmp214*th2_dot
    _tmp216 = -I2_yz*_tmp106 + _tmp132
    _tmp217 = -_tmp216
    _tmp218 = 2*_tmp137
    _tmp219 = _tmp156*_tmp77
    _tmp220 = 2*_tmp162
    _tmp221 = _tmp164 - _tmp167
    _tmp222 = _tmp183 + _tmp184 + _tmp221
    _tmp223 = _tmp5*th3_dot
    _tmp224 = _tmp223*theta_l_dot
    _tmp225 = _tmp223*theta_r_dot
    _tmp226 = (1/2)*_tmp53
    _tmp227 = 2*_tmp184 + _tmp191 - _tmp194 + _tmp221
    _tmp228 = _tmp5*th2_dot
    _tmp229 = _tmp228*theta_l_dot
    _tmp230 = _tmp228*theta_r_dot
    _tmp231 = _tmp49*l
    _tmp232 = _tmp55*l
    _tmp233 = _tmp178*_tmp232 + _tmp180*_tmp232
    _tmp234 = (1/4)*_tmp53
    _tmp235 = -_tmp160 + _tmp207
    _tmp236 = _tmp77*l*(-_tmp160 - _tmp207 + 2*theta_l_dot*theta_r_dot)
    _tmp237 = _tmp0*_tmp236 + _tmp226*_tmp235*_tmp3
    _tmp238 = -_tmp0*_tmp226*_tmp235 + _tmp236*_tmp3
    _tmp239 = _tmp145 + _tmp159 + _tmp161 + _tmp176 + _tmp208 - _tmp4*r*th1_dot*theta_l_dot - _tmp52*_tmp59*theta_l_dot*theta_r_dot
    _tmp240 = -_tmp197 + _tmp229 - _tmp230 + _tmp239
    _tmp241 = -_tmp240*l1
    _tmp242 = _tmp197 - _tmp229 + _tmp230 + _tmp239
    _tmp243 = -_tmp242*l1
    _tmp244 = _tmp137 + _tmp139
    _tmp245 = l2*(_tmp172 - _tmp224 + _tmp225 - _tmp240 - _tmp244)
    _tmp246 = l2*(-_tmp172 + _tmp224 - _tmp225 - _tmp242 - _tmp244)
    _JT_0_1 = -_tmp10 + _tmp9
    _JT_0_2 = _tmp26 + _tmp8
    _JT_0_3 = -_tmp10 + (1/2)*_tmp3*r - _tmp31
    _JT_1_0 = _tmp2 - _tmp7
    _JT_1_2 = (1/2)*_tmp0*r - _tmp26 - _tmp7
    _JT_1_3 = _tmp31 + _tmp32
    _JT_2_2 = -_tmp34 - _tmp36 - _tmp37 - _tmp38
    _JT_2_3 = _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40
    _JT_3_2 = -_tmp34 + _tmp37 + _tmp41
    _JT_3_3 = (1/2)*_tmp27*l1 - _tmp39 - _tmp42
    _JT_3_4 = _tmp44 + _tmp46
    _JT_4_3 = -_tmp42
    _Mr_0_0 = _tmp54 + _tmp58 + _tmp93
    _Mr_1_1 = -_tmp54 - _tmp58 + _tmp93
    _Mr_2_2 = _tmp123*np.cos(_tmp125) + _tmp124 + _tmp76 + _tmp81 + _tmp83 + _tmp85 + _tmp99
    _Mr_3_3 = I1_yy + 2*_tmp124 + _tmp129 + _tmp78
    _Vr_0_0 = r*(_tmp136*_tmp137 + _tmp136*_tmp139 + _tmp142*_tmp147 + _tmp143*_tmp145 + _tmp143*_tmp159 - _tmp155*_tmp161 + _tmp158 + _tmp172*(_tmp163 + _tmp171) + _tmp176*(_tmp136 + _tmp140 + _tmp174 - _tmp87) - _tmp188*_tmp189 + _tmp188*_tmp190 - _tmp189*_tmp203 + _tmp190*_tmp203 + _tmp197*(_tmp116 + _tmp171 + _tmp185 + _tmp192 - _tmp195 + _tmp196))
    _Vr_1_0 = r*(_tmp137*_tmp204 + _tmp139*_tmp204 - _tmp145*_tmp206 + _tmp147*_tmp206 - _tmp155*_tmp208 + _tmp158 - _tmp159*_tmp206 + _tmp172*(-_tmp163 + _tmp210) + _tmp176*(-_tmp135 - _tmp174 - _tmp205) + _tmp189*_tmp213 + _tmp189*_tmp215 - _tmp190*_tmp213 - _tmp190*_tmp215 + _tmp197*(_tmp116 - _tmp185 + _tmp195 - _tmp196 + _tmp210 + _tmp4*_tmp82*_tmp95))
    _Vr_2_0 = _tmp138*_tmp217 + _tmp143*_tmp207*_tmp226 + _tmp160*_tmp206*_tmp226 + _tmp172*(_tmp167 + _tmp209 - _tmp220) + _tmp175*(I1_yz*_tmp102 - _tmp173 - _tmp216) - _tmp197*_tmp227 + _tmp217*_tmp218 - _tmp219*_tmp47*_tmp88*(_tmp50 + _tmp56) + _tmp222*_tmp224 - _tmp222*_tmp225 + _tmp227*_tmp229 - _tmp227*_tmp230
    _Vr_3_0 = -_tmp138*_tmp183 + (1/2)*_tmp144*_tmp227 - _tmp147*_tmp227 + (1/4)*_tmp160*_tmp214*_tmp4*_tmp52 - _tmp183*_tmp218 + (1/4)*_tmp202*_tmp207*_tmp4*_tmp52 - _tmp219*(-_tmp198*_tmp231 + _tmp200*_tmp231 + _tmp227 + _tmp233) + _tmp227*_tmp4*r*th1_dot*theta_r_dot
    _Vr_4_0 = _tmp145*(_tmp220 + _tmp221) - _tmp147*_tmp222 + _tmp159*_tmp222 + _tmp160*_tmp212*_tmp234 + _tmp175*_tmp183 + _tmp187*_tmp207*_tmp234 - _tmp219*(_tmp222 + _tmp233)
    _Jdv_2_0 = _tmp237 + _tmp241*_tmp28 + _tmp243*_tmp27 + _tmp245*_tmp30 + _tmp246*_tmp29
    _Jdv_3_0 = _tmp13*_tmp243 + _tmp18*_tmp241 + _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25
    _Jdv_4_0 = -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp138 + _tmp175 + _tmp218)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp41
    _s11 = 0*_tmp46
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp41*_s4 + _JT_4_3*_s9 + _tmp46*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp41
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp46 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp41*_tmp46
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp46 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp41
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp41*_s44 + _tmp46*_s48
    _s52 = _tmp32*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp46 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp41
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp46 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp32*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp32*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp41
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp41*_s75 + _JT_4_3*_s79 + _tmp46*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp32*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp46*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp32*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp32*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp41*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp41
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp32*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp32*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp32*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp32*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp32*_tmp41
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp32
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp46
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp41
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp46 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp46 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp41*_s131 + _JT_4_3*_s135 + _tmp46*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp32*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp41*_s155 + _JT_4_3*_s157 + _tmp46*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp41
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp41*_s186 + _JT_4_3*_s188 + _tmp46*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp41*_s213 + _JT_4_3*_s214 + _tmp46*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp32
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp32*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp32*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp46*_s227) - (-_tmp32 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp32*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp32*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp32*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp46*_s234) + (-_tmp32 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp32*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp32*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp32*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp32 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp32*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp32*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp32*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp41*_s243 + _tmp46*_s245) - (-_tmp32 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp32*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp32*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp32*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp32 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp32*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp46
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp32*(_JT_2_2*_tmp46 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp32*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp41*_s264 + _tmp46*_s265) + (-_tmp32 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp32*_s267 + _JT_2_2*_tmp46 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp32*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp32*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp41*_s274 + _JT_4_3*_s276) - (-_tmp32 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp32*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp32*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp32*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp41*_s284 + _JT_4_3*_s285) + (-_tmp32 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp32*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp32*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp32*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp32 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp32*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
    _Z_0_0 = _inv*(_Mr_0_0*_s90 + _tmp96*_s127 + _tmp101*_s163 + _tmp118*_s154 + _tmp113*_s184)
    _Z_0_1 = _inv*(_tmp96*_s90 + _Mr_1_1*_s127 + _tmp119*_s163 + _tmp121*_s154 + _tmp122*_s184)
    _Z_0_2 = _inv*(_tmp101*_s90 + _tmp119*_s127 + _Mr_2_2*_s163 + _tmp127*_s154 + _tmp128*_s184)
    _Z_0_3 = _inv*(_tmp118*_s90 + _tmp121*_s127 + _tmp127*_s163 + _Mr_3_3*_s154 + _tmp130*_s184)
    _Z_0_4 = _inv*(_tmp113*_s90 + _tmp122*_s127 + _tmp128*_s163 + _tmp130*_s154 + _tmp129*_s184)
    _Z_1_0 = _inv*(_Mr_0_0*_s37 + _tmp96*_s212 + _tmp101*_s195 + _tmp118*_s217 + _tmp113*_s210)
    _Z_1_1 = _inv*(_tmp96*_s37 + _Mr_1_1*_s212 + _tmp119*_s195 + _tmp121*_s217 + _tmp122*_s210)
    _Z_1_2 = _inv*(_tmp101*_s37 + _tmp119*_s212 + _Mr_2_2*_s195 + _tmp127*_s217 + _tmp128*_s210)
    _Z_1_3 = _inv*(_tmp118*_s37 + _tmp121*_s212 + _tmp127*_s195 + _Mr_3_3*_s217 + _tmp130*_s210)
    _Z_1_4 = _inv*(_tmp113*_s37 + _tmp122*_s212 + _tmp128*_s195 + _tmp130*_s217 + _tmp129*_s210)
    _Z_2_0 = _inv*(_Mr_0_0*_s100 + _tmp96*_s219 + _tmp101*_s235 + _tmp118*_s230 + _tmp113*_s239)
    _Z_2_1 = _inv*(_tmp96*_s100 + _Mr_1_1*_s219 + _tmp119*_s235 + _tmp121*_s230 + _tmp122*_s239)
    _Z_2_2 = _inv*(_tmp101*_s100 + _tmp119*_s219 + _Mr_2_2*_s235 + _tmp127*_s230 + _tmp128*_s239)
    _Z_2_3 = _inv*(_tmp118*_s100 + _tmp121*_s219 + _tmp127*_s235 + _Mr_3_3*_s230 + _tmp130*_s239)
    _Z_2_4 = _inv*(_tmp113*_s100 + _tmp122*_s219 + _tmp128*_s235 + _tmp130*_s230 + _tmp129*_s239)
    _Z_3_0 = _inv*(_Mr_0_0*_s71 + _tmp96*_s262 + _tmp101*_s250 + _tmp118*_s269 + _tmp113*_s261)
    _Z_3_1 = _inv*(_tmp96*_s71 + _Mr_1_1*_s262 + _tmp119*_s250 + _tmp121*_s269 + _tmp122*_s261)
    _Z_3_2 = _inv*(_tmp101*_s71 + _tmp119*_s262 + _Mr_2_2*_s250 + _tmp127*_s269 + _tmp128*_s261)
    _Z_3_3 = _inv*(_tmp118*_s71 + _tmp121*_s262 + _tmp127*_s250 + _Mr_3_3*_s269 + _tmp130*_s261)
    _Z_3_4 = _inv*(_tmp113*_s71 + _tmp122*_s262 + _tmp128*_s250 + _tmp130*_s269 + _tmp129*_s261)
    _Z_4_0 = _inv*(_Mr_0_0*_s124 + _tmp96*_s272 + _tmp101*_s287 + _tmp118*_s282 + _tmp113*_s294)
    _Z_4_1 = _inv*(_tmp96*_s124 + _Mr_1_1*_s272 + _tmp119*_s287 + _tmp121*_s282 + _tmp122*_s294)
    _Z_4_2 = _inv*(_tmp101*_s124 + _tmp119*_s272 + _Mr_2_2*_s287 + _tmp127*_s282 + _tmp128*_s294)
    _Z_4_3 = _inv*(_tmp118*_s124 + _tmp121*_s272 + _tmp127*_s287 + _Mr_3_3*_s282 + _tmp130*_s294)
    _Z_4_4 = _inv*(_tmp113*_s124 + _tmp122*_s272 + _tmp128*_s287 + _tmp130*_s282 + _tmp129*_s294)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp41
    _s11 = 0*_tmp46
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp41*_s4 + _JT_4_3*_s9 + _tmp46*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp41
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp46 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp41*_tmp46
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp46 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp41
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp41*_s44 + _tmp46*_s48
    _s52 = _tmp32*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp46 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp41
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp46 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp32*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp32*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp41
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp41*_s75 + _JT_4_3*_s79 + _tmp46*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp32*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp46*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp32*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp32*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp41*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp41
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp32*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp32*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)
    _s128 = _tmp32*_JT_1_2
    _s129 = _JT_1_3*0
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _tmp32*_JT_2_2
    _s133 = 0*_JT_2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _tmp32*_tmp41
    _s137 = 0*_JT_4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _JT_0_2*_tmp32
    _s140 = _JT_0_3*0 + _s139
    _s141 = _JT_2_3 + _tmp46
    _s142 = -_s141
    _s143 = _JT_1_3*_JT_2_2
    _s144 = 0*_tmp41
    _s145 = _s143 + _s144
    _s146 = 0*_JT_4_3
    _s147 = -_JT_2_3*_tmp46 + _s146
    _s148 = -_JT_1_2*_s142 - _s145 - _s147
    _s149 = _JT_2_2*_JT_2_3
    _s150 = _JT_2_2*_JT_4_3
    _s151 = _JT_2_3*_tmp46 - _s146
    _s152 = -_JT_1_2*_s151 - _JT_1_3*(_s149 + _s24) - 0*(_s150 + _s32) - _s142*_s145
    _s153 = -_JT_1_2 - _s141
    _s154 = _JT_0_1*_s152 + _JT_0_2*(_JT_1_2*_s131 + _JT_1_3*_s135 + 0*_s138) + _JT_0_3*(_JT_2_2*_s131 + _JT_2_3*_s135 + 0*_s138) + 0*(_tmp41*_s131 + _JT_4_3*_s135 + _tmp46*_s138) - _s148*(-_s125 - _s140) - _s153*(-_JT_0_2*_s131 - _JT_0_3*_s135 - 0*_s138)
    _s155 = _s128 + _s89
    _s156 = _tmp32*_JT_3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _JT_1_3*_JT_3_2 + _s144
    _s160 = -_JT_1_2*_s22 - _s159 - _s27
    _s161 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s159*_s22
    _s162 = -_JT_1_2 - _s21
    _s163 = -_JT_0_1*_s161 - _JT_0_2*(_JT_1_2*_s155 + _JT_1_3*_s157 + 0*_s158) - _JT_0_3*(_JT_3_2*_s155 + _JT_3_3*_s157 + _JT_3_4*_s158) - 0*(_tmp41*_s155 + _JT_4_3*_s157 + _tmp46*_s158) + _s160*(-_s126 - _s139) + _s162*(-_JT_0_2*_s155 - _JT_0_3*_s157 - 0*_s158)
    _s164 = 0*0
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = 0*0
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = 0*_JT_3_4
    _s171 = 0*_JT_3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _JT_2_3 + _JT_3_4
    _s174 = -_s173
    _s175 = 0*_JT_3_2 + _s143
    _s176 = 0*_JT_3_3
    _s177 = -_JT_2_3*_JT_3_4 + _s176
    _s178 = -_JT_1_2*_s174 - _s175 - _s177
    _s179 = 0*_JT_3_2
    _s180 = _JT_2_2*_JT_3_3
    _s181 = _JT_2_3*_JT_3_4 - _s176
    _s182 = -_JT_1_2*_s181 - _JT_1_3*(_s149 + _s179) - 0*(_JT_3_2*_JT_3_4 + _s180) - _s174*_s175
    _s183 = -_JT_1_2 - _s173
    _s184 = -_JT_0_1*_s182 - _JT_0_2*(_JT_1_2*_s166 + _JT_1_3*_s169 + 0*_s172) - _JT_0_3*(_JT_2_2*_s166 + _JT_2_3*_s169 + 0*_s172) - 0*(_JT_3_2*_s166 + _JT_3_3*_s169 + _JT_3_4*_s172) + _s178*(-0*0 - _s140) + _s183*(-_JT_0_2*_s166 - _JT_0_3*_s169 - 0*_s172)
    _s185 = _JT_1_0*_JT_1_2
    _s186 = _s185 + _s20
    _s187 = _JT_1_0*_JT_3_2
    _s188 = _s187 + _s8
    _s189 = _JT_1_0*_tmp41
    _s190 = _s12 + _s189
    _s191 = _JT_0_2*_JT_1_0
    _s192 = _JT_0_3*0
    _s193 = 0*0
    _s194 = _s192 + _s193
    _s195 = _tmp8*_s161 + _JT_0_2*(_JT_1_2*_s186 + _JT_1_3*_s188 + 0*_s190) + _JT_0_3*(_JT_3_2*_s186 + _JT_3_3*_s188 + _JT_3_4*_s190) + 0*(_tmp41*_s186 + _JT_4_3*_s188 + _tmp46*_s190) - _s160*(-_s191 - _s194) - _s162*(-_JT_0_2*_s186 - _JT_0_3*_s188 - 0*_s190)
    _s196 = 0*0
    _s197 = _JT_1_3*0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = 0*0
    _s201 = 0*_JT_2_3
    _s202 = _JT_1_0*_JT_2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = 0*_JT_3_4
    _s205 = 0*_JT_3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = 0*0
    _s208 = _JT_0_3*0
    _s209 = _s191 + _s208
    _s210 = _tmp8*_s182 + _JT_0_2*(_JT_1_2*_s199 + _JT_1_3*_s203 + 0*_s206) + _JT_0_3*(_JT_2_2*_s199 + _JT_2_3*_s203 + 0*_s206) + 0*(_JT_3_2*_s199 + _JT_3_3*_s203 + _JT_3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_JT_0_2*_s199 - _JT_0_3*_s203 - 0*_s206)
    _s211 = _JT_0_2*0
    _s212 = -_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s194 - _s211) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = 0*_JT_4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_tmp8*_s152 - _JT_0_2*(_JT_1_2*_s213 + _JT_1_3*_s214 + 0*_s216) - _JT_0_3*(_JT_2_2*_s213 + _JT_2_3*_s214 + 0*_s216) - 0*(_tmp41*_s213 + _JT_4_3*_s214 + _tmp46*_s216) + _s148*(-_s193 - _s209) + _s153*(-_JT_0_2*_s213 - _JT_0_3*_s214 - 0*_s216)
    _s218 = _JT_0_1*0
    _s219 = _tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s194 - _s218) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)
    _s220 = _JT_1_0*_tmp32
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _JT_1_0*0
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _JT_1_0*0
    _s227 = _s215 + _s226
    _s228 = _JT_0_1*_JT_1_0
    _s229 = _s208 + _s228
    _s230 = _tmp8*(-_tmp32*_s151 - _JT_1_3*_s134 - 0*_s137 - _s130*_s142) + _JT_0_1*(_tmp32*_s222 + _JT_1_3*_s225 + 0*_s227) + _JT_0_3*(0*_s222 + _JT_2_3*_s225 + 0*_s227) + 0*(0*_s222 + _JT_4_3*_s225 + _tmp46*_s227) - (-_tmp32 - _s141)*(-_JT_0_1*_s222 - _JT_0_3*_s225 - 0*_s227) - (-_s193 - _s229)*(-_tmp32*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _JT_1_0*0
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_tmp8*(-_tmp32*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp32*_s231 + _JT_1_3*_s233 + 0*_s234) - _JT_0_3*(0*_s231 + _JT_3_3*_s233 + _JT_3_4*_s234) - 0*(0*_s231 + _JT_4_3*_s233 + _tmp46*_s234) + (-_tmp32 - _s21)*(-_JT_0_1*_s231 - _JT_0_3*_s233 - 0*_s234) + (-_s194 - _s228)*(-_tmp32*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_tmp8*(-_tmp32*_s181 - _JT_1_3*_s168 - 0*_s171 - _s165*_s174) - _JT_0_1*(_tmp32*_s236 + _JT_1_3*_s237 + 0*_s238) - _JT_0_3*(0*_s236 + _JT_2_3*_s237 + 0*_s238) - 0*(0*_s236 + _JT_3_3*_s237 + _JT_3_4*_s238) + (-_tmp32 - _s173)*(-_JT_0_1*_s236 - _JT_0_3*_s237 - 0*_s238) + (-_s207 - _s229)*(-_tmp32*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _JT_0_2*0
    _s247 = _s193 + _s246
    _s248 = _JT_1_2*0
    _s249 = _s248 + _s88
    _s250 = _tmp8*(-_tmp32*_s68 - _JT_1_2*_s64 - 0*_s67 - _s249*_s56) + _JT_0_1*(_tmp32*_s241 + _JT_1_2*_s243 + 0*_s245) + _JT_0_2*(0*_s241 + _JT_3_2*_s243 + _JT_3_4*_s245) + 0*(0*_s241 + _tmp41*_s243 + _tmp46*_s245) - (-_tmp32 - _s55)*(-_JT_0_1*_s241 - _JT_0_2*_s243 - 0*_s245) - (-_s228 - _s247)*(-_tmp32*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _JT_2_2 + _JT_3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _tmp8*(-_tmp32*(_JT_2_2*_JT_3_4 - _s179) - _JT_1_2*(_s167 + _s72) - 0*(_s170 + _s76) - _s259*_s260) + _JT_0_1*(_tmp32*_s252 + _JT_1_2*_s254 + 0*_s256) + _JT_0_2*(0*_s252 + _JT_2_2*_s254 + 0*_s256) + 0*(0*_s252 + _JT_3_2*_s254 + _JT_3_4*_s256) - (-_tmp32 - _s258)*(-_JT_0_1*_s252 - _JT_0_2*_s254 - 0*_s256) - (-_s207 - _s257)*(-_tmp32*_s259 + _JT_2_2*_JT_3_4 - _s179 - _s260)
    _s262 = -_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s218 - _s247) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _JT_2_2 + _tmp46
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_tmp8*(-_tmp32*(_JT_2_2*_tmp46 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s267*_s268) - _JT_0_1*(_tmp32*_s263 + _JT_1_2*_s264 + 0*_s265) - _JT_0_2*(0*_s263 + _JT_2_2*_s264 + 0*_s265) - 0*(0*_s263 + _tmp41*_s264 + _tmp46*_s265) + (-_tmp32 - _s266)*(-_JT_0_1*_s263 - _JT_0_2*_s264 - 0*_s265) + (-_s193 - _s257)*(-_tmp32*_s267 + _JT_2_2*_tmp46 - _s24 - _s268)
    _s270 = _JT_0_3*0
    _s271 = _s246 + _s270
    _s272 = _tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _JT_2_2 + _JT_4_3
    _s278 = -_s277
    _s279 = _JT_2_3*_tmp41
    _s280 = _JT_1_3*0
    _s281 = _s280 + _s86
    _s282 = _tmp8*(-_tmp32*(_s150 - _s279) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s278*_s281) + _JT_0_1*(_tmp32*_s273 + _JT_1_2*_s274 + _JT_1_3*_s276) + _JT_0_2*(0*_s273 + _JT_2_2*_s274 + _JT_2_3*_s276) + _JT_0_3*(0*_s273 + _tmp41*_s274 + _JT_4_3*_s276) - (-_tmp32 - _s277)*(-_JT_0_1*_s273 - _JT_0_2*_s274 - _JT_0_3*_s276) - (-_s257 - _s270)*(-_tmp32*_s278 + _JT_2_2*_JT_4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_tmp8*(-_tmp32*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s286) - _JT_0_1*(_tmp32*_s283 + _JT_1_2*_s284 + _JT_1_3*_s285) - _JT_0_2*(0*_s283 + _JT_3_2*_s284 + _JT_3_3*_s285) - _JT_0_3*(0*_s283 + _tmp41*_s284 + _JT_4_3*_s285) + (-_tmp32 - _s111)*(-_JT_0_1*_s283 - _JT_0_2*_s284 - _JT_0_3*_s285) + (-_s228 - _s271)*(-_tmp32*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _JT_2_2 + _JT_3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_tmp8*(-_tmp32*(_s180 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s292*_s293) - _JT_0_1*(_tmp32*_s288 + _JT_1_2*_s289 + _JT_1_3*_s290) - _JT_0_2*(0*_s288 + _JT_2_2*_s289 + _JT_2_3*_s290) - _JT_0_3*(0*_s288 + _JT_3_2*_s289 + _JT_3_3*_s290) + (-_tmp32 - _s291)*(-_JT_0_1*_s288 - _JT_0_2*_s289 - _JT_0_3*_s290) + (-_s192 - _s257)*(-_tmp32*_s292 + _JT_2_2*_JT_3_3 - _s23 - _s293)
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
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
    _Mbar_2_0 = _inv*(_Z_0_0*_s100 + _Z_0_1*_s219 + _Z_0_2*_s235 + _Z_0_3*_s230 + _Z_0_4*_s239)
    _Mbar_2_1 = _inv*(_Z_1_0*_s100 + _Z_1_1*_s219 + _Z_1_2*_s235 + _Z_1_3*_s230 + _Z_1_4*_s239)
    _Mbar_2_2 = _inv*(_Z_2_0*_s100 + _Z_2_1*_s219 + _Z_2_2*_s235 + _Z_2_3*_s230 + _Z_2_4*_s239)
    _Mbar_2_3 = _inv*(_Z_3_0*_s100 + _Z_3_1*_s219 + _Z_3_2*_s235 + _Z_3_3*_s230 + _Z_3_4*_s239)
    _Mbar_2_4 = _inv*(_Z_4_0*_s100 + _Z_4_1*_s219 + _Z_4_2*_s235 + _Z_4_3*_s230 + _Z_4_4*_s239)
    _Mbar_3_0 = _inv*(_Z_0_0*_s71 + _Z_0_1*_s262 + _Z_0_2*_s250 + _Z_0_3*_s269 + _Z_0_4*_s261)
    _Mbar_3_1 = _inv*(_Z_1_0*_s71 + _Z_1_1*_s262 + _Z_1_2*_s250 + _Z_1_3*_s269 + _Z_1_4*_s261)
    _Mbar_3_2 = _inv*(_Z_2_0*_s71 + _Z_2_1*_s262 + _Z_2_2*_s250 + _Z_2_3*_s269 + _Z_2_4*_s261)
    _Mbar_3_3 = _inv*(_Z_3_0*_s71 + _Z_3_1*_s262 + _Z_3_2*_s250 + _Z_3_3*_s269 + _Z_3_4*_s261)
    _Mbar_3_4 = _inv*(_Z_4_0*_s71 + _Z_4_1*_s262 + _Z_4_2*_s250 + _Z_4_3*_s269 + _Z_4_4*_s261)
    _Mbar_4_0 = _inv*(_Z_0_0*_s124 + _Z_0_1*_s272 + _Z_0_2*_s287 + _Z_0_3*_s282 + _Z_0_4*_s294)
    _Mbar_4_1 = _inv*(_Z_1_0*_s124 + _Z_1_1*_s272 + _Z_1_2*_s287 + _Z_1_3*_s282 + _Z_1_4*_s294)
    _Mbar_4_2 = _inv*(_Z_2_0*_s124 + _Z_2_1*_s272 + _Z_2_2*_s287 + _Z_2_3*_s282 + _Z_2_4*_s294)
    _Mbar_4_3 = _inv*(_Z_3_0*_s124 + _Z_3_1*_s272 + _Z_3_2*_s287 + _Z_3_3*_s282 + _Z_3_4*_s294)
    _Mbar_4_4 = _inv*(_Z_4_0*_s124 + _Z_4_1*_s272 + _Z_4_2*_s287 + _Z_4_3*_s282 + _Z_4_4*_s294)
    _s0 = 0*_JT_2_2
    _s1 = _JT_2_3*0
    _s2 = 0*0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = 0*_JT_3_2
    _s6 = 0*_JT_3_3
    _s7 = _JT_3_4*0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = 0*_tmp41
    _s11 = 0*_tmp46
    _s12 = 0*_JT_4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _JT_2_2*_s4 + _JT_2_3*_s9 + 0*_s13
    _s15 = _JT_3_2*_s4 + _JT_3_3*_s9 + _JT_3_4*_s13
    _s16 = _tmp41*_s4 + _JT_4_3*_s9 + _tmp46*_s13
    _s17 = _JT_1_2*0
    _s18 = _JT_1_3*0
    _s19 = 0*0
    _s20 = _s18 + _s19
    _s21 = _JT_3_3 + _tmp46
    _s22 = -_s21
    _s23 = _JT_2_3*_JT_3_2
    _s24 = 0*_tmp41
    _s25 = _s23 + _s24
    _s26 = _JT_3_4*_JT_4_3
    _s27 = -_JT_3_3*_tmp46 + _s26
    _s28 = -_JT_2_2*_s22 - _s25 - _s27
    _s29 = _JT_3_4*_tmp41
    _s30 = _JT_3_2*_JT_3_3 + _s29
    _s31 = _JT_3_2*_JT_4_3
    _s32 = _tmp41*_tmp46
    _s33 = _s31 + _s32
    _s34 = _JT_3_3*_tmp46 - _s26
    _s35 = -_JT_2_2*_s34 - _JT_2_3*_s30 - 0*_s33 - _s22*_s25
    _s36 = -_JT_2_2 - _s21
    _s37 = _JT_1_0*_s35 + _JT_1_2*_s14 + _JT_1_3*_s15 + 0*_s16 - _s28*(-_s17 - _s20) - _s36*(-_JT_1_2*_s4 - _JT_1_3*_s9 - 0*_s13)
    _s38 = 0*0
    _s39 = _JT_2_2*0 + _s38
    _s40 = _s2 + _s39
    _s41 = 0*0
    _s42 = 0*_JT_3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = 0*0
    _s46 = 0*_tmp41
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = 0*_s40 + _JT_2_2*_s44 + 0*_s48
    _s50 = 0*_s40 + _JT_3_2*_s44 + _JT_3_4*_s48
    _s51 = 0*_s40 + _tmp41*_s44 + _tmp46*_s48
    _s52 = _tmp32*0
    _s53 = _JT_1_2*0
    _s54 = _s52 + _s53
    _s55 = _JT_3_2 + _tmp46
    _s56 = -_s55
    _s57 = _JT_2_2*0
    _s58 = 0*0
    _s59 = _s57 + _s58
    _s60 = -_JT_3_2*_tmp46 + _s29
    _s61 = -0*_s56 - _s59 - _s60
    _s62 = 0*_JT_3_2
    _s63 = _JT_3_4*0
    _s64 = _s62 + _s63
    _s65 = 0*_tmp41
    _s66 = 0*_tmp46
    _s67 = _s65 + _s66
    _s68 = _JT_3_2*_tmp46 - _s29
    _s69 = -0*_s68 - _JT_2_2*_s64 - 0*_s67 - _s56*_s59
    _s70 = -0 - _s55
    _s71 = _JT_1_0*_s69 + _tmp32*_s49 + _JT_1_2*_s50 + 0*_s51 - _s61*(-_s19 - _s54) - _s70*(-_tmp32*_s40 - _JT_1_2*_s44 - 0*_s48)
    _s72 = 0*_JT_2_2
    _s73 = _JT_2_3*0
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = 0*_JT_3_2
    _s77 = 0*_JT_3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = 0*_tmp41
    _s81 = 0*_JT_4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _JT_2_2*_s75 + _JT_2_3*_s79 + 0*_s82
    _s84 = _JT_3_2*_s75 + _JT_3_3*_s79 + _JT_3_4*_s82
    _s85 = _tmp41*_s75 + _JT_4_3*_s79 + _tmp46*_s82
    _s86 = _JT_1_2*0
    _s87 = _JT_1_3*0
    _s88 = 0*0
    _s89 = _s87 + _s88
    _s90 = -_tmp32*_s35 - _JT_1_2*_s83 - _JT_1_3*_s84 - 0*_s85 + _s28*(-_s86 - _s89) + _s36*(-_JT_1_2*_s75 - _JT_1_3*_s79 - 0*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = 0*_s91 + _JT_2_3*_s92 + 0*_s93
    _s95 = 0*_s91 + _JT_3_3*_s92 + _JT_3_4*_s93
    _s96 = 0*_s91 + _JT_4_3*_s92 + _tmp46*_s93
    _s97 = -0*_s22 - _s27 - _s74
    _s98 = -0*_s34 - _JT_2_3*_s78 - 0*_s81 - _s22*_s74
    _s99 = -0 - _s21
    _s100 = -_JT_1_0*_s98 - _tmp32*_s94 - _JT_1_3*_s95 - 0*_s96 + _s97*(-_s20 - _s52) + _s99*(-_tmp32*_s91 - _JT_1_3*_s92 - 0*_s93)
    _s101 = _JT_2_3*0
    _s102 = _s101 + _s39
    _s103 = _JT_3_3*0
    _s104 = _s103 + _s43
    _s105 = 0*_JT_4_3
    _s106 = _s105 + _s47
    _s107 = 0*_s102 + _JT_2_2*_s104 + _JT_2_3*_s106
    _s108 = 0*_s102 + _JT_3_2*_s104 + _JT_3_3*_s106
    _s109 = 0*_s102 + _tmp41*_s104 + _JT_4_3*_s106
    _s110 = _JT_1_3*0
    _s111 = _JT_3_2 + _JT_4_3
    _s112 = -_s111
    _s113 = _JT_2_3*0
    _s114 = _s113 + _s57
    _s115 = _JT_3_3*_tmp41
    _s116 = -_JT_3_2*_JT_4_3 + _s115
    _s117 = -0*_s112 - _s114 - _s116
    _s118 = _JT_3_3*0 + _s62
    _s119 = 0*_JT_4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -0*_s121 - _JT_2_2*_s118 - _JT_2_3*_s120 - _s112*_s114
    _s123 = -0 - _s111
    _s124 = -_JT_1_0*_s122 - _tmp32*_s107 - _JT_1_2*_s108 - _JT_1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_tmp32*_s102 - _JT_1_2*_s104 - _JT_1_3*_s106)
    _s125 = 0*0
    _s126 = _JT_0_3*0 + _s125
    _s127 = _tmp32*_JT_1_2
    _s128 = _JT_1_3*0
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _tmp32*_JT_2_2
    _s132 = 0*_JT_2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _tmp32*_tmp41
    _s136 = 0*_JT_4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _JT_0_2*_tmp32
    _s139 = _JT_0_3*0 + _s138
    _s140 = _JT_2_3 + _tmp46
    _s141 = -_s140
    _s142 = _JT_1_3*_JT_2_2
    _s143 = 0*_tmp41
    _s144 = _s142 + _s143
    _s145 = 0*_JT_4_3
    _s146 = -_JT_2_3*_tmp46 + _s145
    _s147 = -_JT_1_2*_s141 - _s144 - _s146
    _s148 = _JT_2_2*_JT_2_3
    _s149 = _JT_2_2*_JT_4_3
    _s150 = _JT_2_3*_tmp46 - _s145
    _s151 = -_JT_1_2*_s150 - _JT_1_3*(_s148 + _s24) - 0*(_s149 + _s32) - _s141*_s144
    _s152 = -_JT_1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _tmp32*_JT_3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _JT_1_3*_JT_3_2 + _s143
    _s158 = -_JT_1_2*_s22 - _s157 - _s27
    _s159 = -_JT_1_2*_s34 - _JT_1_3*_s30 - 0*_s33 - _s157*_s22
    _s160 = -_JT_1_2 - _s21
    _s161 = 0*0
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = 0*0
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = 0*_JT_3_4
    _s168 = 0*_JT_3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _JT_2_3 + _JT_3_4
    _s171 = -_s170
    _s172 = 0*_JT_3_2 + _s142
    _s173 = 0*_JT_3_3
    _s174 = -_JT_2_3*_JT_3_4 + _s173
    _s175 = -_JT_1_2*_s171 - _s172 - _s174
    _s176 = 0*_JT_3_2
    _s177 = _JT_2_2*_JT_3_3
    _s178 = _JT_2_3*_JT_3_4 - _s173
    _s179 = -_JT_1_2*_s178 - _JT_1_3*(_s148 + _s176) - 0*(_JT_3_2*_JT_3_4 + _s177) - _s171*_s172
    _s180 = -_JT_1_2 - _s170
    _s181 = _JT_1_0*_JT_1_2
    _s182 = _s181 + _s20
    _s183 = _JT_1_0*_JT_3_2
    _s184 = _s183 + _s8
    _s185 = _JT_1_0*_tmp41
    _s186 = _s12 + _s185
    _s187 = _JT_0_2*_JT_1_0
    _s188 = _JT_0_3*0
    _s189 = 0*0
    _s190 = _s188 + _s189
    _s191 = 0*0
    _s192 = _JT_1_3*0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = 0*0
    _s196 = 0*_JT_2_3
    _s197 = _JT_1_0*_JT_2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = 0*_JT_3_4
    _s200 = 0*_JT_3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = 0*0
    _s203 = _JT_0_3*0
    _s204 = _s187 + _s203
    _s205 = _JT_0_2*0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = 0*_JT_4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _JT_0_1*0
    _s211 = _JT_1_0*_tmp32
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _JT_1_0*0
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _JT_1_0*0
    _s218 = _s208 + _s217
    _s219 = _JT_0_1*_JT_1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _JT_1_0*0
    _s223 = _s222 + _s8
    _s224 = _s12 + _s217
    _s225 = _s191 + _s212
    _s226 = _s195 + _s215
    _s227 = _s200 + _s222
    _s228 = _s19 + _s211
    _s229 = _s228 + _s53
    _s230 = _s222 + _s42
    _s231 = _s230 + _s7
    _s232 = _s11 + _s217
    _s233 = _s232 + _s46
    _s234 = _JT_0_2*0
    _s235 = _s189 + _s234
    _s236 = _JT_1_2*0
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _JT_2_2 + _JT_3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _JT_2_2 + _tmp46
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _JT_0_3*0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _JT_2_2 + _JT_4_3
    _s261 = -_s260
    _s262 = _JT_2_3*_tmp41
    _s263 = _JT_1_3*0
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _JT_2_2 + _JT_3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _tmp8*_s90 + _JT_0_1*_s37 + _JT_0_2*_s100 + _JT_0_3*_s71 + 0*_s124
    _inv = 1/_det
    _a_0_0 = _inv*(_Vr_0_0*_s90 + _Vr_1_0*(_JT_0_1*_s35 + _JT_0_2*_s83 + _JT_0_3*_s84 + 0*_s85 - _s28*(-_JT_0_2*0 - _s126) - _s36*(-_JT_0_2*_s75 - _JT_0_3*_s79 - 0*_s82)) + _Vr_2_0*(-_JT_0_1*_s159 - _JT_0_2*(_JT_1_2*_s153 + _JT_1_3*_s155 + 0*_s156) - _JT_0_3*(_JT_3_2*_s153 + _JT_3_3*_s155 + _JT_3_4*_s156) - 0*(_tmp41*_s153 + _JT_4_3*_s155 + _tmp46*_s156) + _s158*(-_s126 - _s138) + _s160*(-_JT_0_2*_s153 - _JT_0_3*_s155 - 0*_s156)) + _Vr_3_0*(_JT_0_1*_s151 + _JT_0_2*(_JT_1_2*_s130 + _JT_1_3*_s134 + 0*_s137) + _JT_0_3*(_JT_2_2*_s130 + _JT_2_3*_s134 + 0*_s137) + 0*(_tmp41*_s130 + _JT_4_3*_s134 + _tmp46*_s137) - _s147*(-_s125 - _s139) - _s152*(-_JT_0_2*_s130 - _JT_0_3*_s134 - 0*_s137)) + _Vr_4_0*(-_JT_0_1*_s179 - _JT_0_2*(_JT_1_2*_s163 + _JT_1_3*_s166 + 0*_s169) - _JT_0_3*(_JT_2_2*_s163 + _JT_2_3*_s166 + 0*_s169) - 0*(_JT_3_2*_s163 + _JT_3_3*_s166 + _JT_3_4*_s169) + _s175*(-0*0 - _s139) + _s180*(-_JT_0_2*_s163 - _JT_0_3*_s166 - 0*_s169)))
    _a_1_0 = _inv*(_Vr_0_0*_s37 + _Vr_1_0*(-_tmp8*_s35 - _JT_0_2*_s14 - _JT_0_3*_s15 - 0*_s16 + _s28*(-_s190 - _s205) + _s36*(-_JT_0_2*_s4 - _JT_0_3*_s9 - 0*_s13)) + _Vr_2_0*(_tmp8*_s159 + _JT_0_2*(_JT_1_2*_s182 + _JT_1_3*_s184 + 0*_s186) + _JT_0_3*(_JT_3_2*_s182 + _JT_3_3*_s184 + _JT_3_4*_s186) + 0*(_tmp41*_s182 + _JT_4_3*_s184 + _tmp46*_s186) - _s158*(-_s187 - _s190) - _s160*(-_JT_0_2*_s182 - _JT_0_3*_s184 - 0*_s186)) + _Vr_3_0*(-_tmp8*_s151 - _JT_0_2*(_JT_1_2*_s206 + _JT_1_3*_s207 + 0*_s209) - _JT_0_3*(_JT_2_2*_s206 + _JT_2_3*_s207 + 0*_s209) - 0*(_tmp41*_s206 + _JT_4_3*_s207 + _tmp46*_s209) + _s147*(-_s189 - _s204) + _s152*(-_JT_0_2*_s206 - _JT_0_3*_s207 - 0*_s209)) + _Vr_4_0*(_tmp8*_s179 + _JT_0_2*(_JT_1_2*_s194 + _JT_1_3*_s198 + 0*_s201) + _JT_0_3*(_JT_2_2*_s194 + _JT_2_3*_s198 + 0*_s201) + 0*(_JT_3_2*_s194 + _JT_3_3*_s198 + _JT_3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_JT_0_2*_s194 - _JT_0_3*_s198 - 0*_s201)))
    _a_2_0 = _inv*(_Vr_0_0*_s100 + _Vr_1_0*(_tmp8*_s98 + _JT_0_1*_s94 + _JT_0_3*_s95 + 0*_s96 - _s97*(-_s190 - _s210) - _s99*(-_JT_0_1*_s91 - _JT_0_3*_s92 - 0*_s93)) + _Vr_2_0*(-_tmp8*(-_tmp32*_s34 - _JT_1_3*_s78 - 0*_s81 - _s22*_s89) - _JT_0_1*(_tmp32*_s221 + _JT_1_3*_s223 + 0*_s224) - _JT_0_3*(0*_s221 + _JT_3_3*_s223 + _JT_3_4*_s224) - 0*(0*_s221 + _JT_4_3*_s223 + _tmp46*_s224) + (-_tmp32 - _s21)*(-_JT_0_1*_s221 - _JT_0_3*_s223 - 0*_s224) + (-_s190 - _s219)*(-_tmp32*_s22 - _s27 - _s89)) + _Vr_3_0*(_tmp8*(-_tmp32*_s150 - _JT_1_3*_s133 - 0*_s136 - _s129*_s141) + _JT_0_1*(_tmp32*_s213 + _JT_1_3*_s216 + 0*_s218) + _JT_0_3*(0*_s213 + _JT_2_3*_s216 + 0*_s218) + 0*(0*_s213 + _JT_4_3*_s216 + _tmp46*_s218) - (-_tmp32 - _s140)*(-_JT_0_1*_s213 - _JT_0_3*_s216 - 0*_s218) - (-_s189 - _s220)*(-_tmp32*_s141 - _s129 - _s146)) + _Vr_4_0*(-_tmp8*(-_tmp32*_s178 - _JT_1_3*_s165 - 0*_s168 - _s162*_s171) - _JT_0_1*(_tmp32*_s225 + _JT_1_3*_s226 + 0*_s227) - _JT_0_3*(0*_s225 + _JT_2_3*_s226 + 0*_s227) - 0*(0*_s225 + _JT_3_3*_s226 + _JT_3_4*_s227) + (-_tmp32 - _s170)*(-_JT_0_1*_s225 - _JT_0_3*_s226 - 0*_s227) + (-_s202 - _s220)*(-_tmp32*_s171 - _s162 - _s174)))
    _a_3_0 = _inv*(_Vr_0_0*_s71 + _Vr_1_0*(-_tmp8*_s69 - _JT_0_1*_s49 - _JT_0_2*_s50 - 0*_s51 + _s61*(-_s210 - _s235) + _s70*(-_JT_0_1*_s40 - _JT_0_2*_s44 - 0*_s48)) + _Vr_2_0*(_tmp8*(-_tmp32*_s68 - _JT_1_2*_s64 - 0*_s67 - _s237*_s56) + _JT_0_1*(_tmp32*_s229 + _JT_1_2*_s231 + 0*_s233) + _JT_0_2*(0*_s229 + _JT_3_2*_s231 + _JT_3_4*_s233) + 0*(0*_s229 + _tmp41*_s231 + _tmp46*_s233) - (-_tmp32 - _s55)*(-_JT_0_1*_s229 - _JT_0_2*_s231 - 0*_s233) - (-_s219 - _s235)*(-_tmp32*_s56 - _s237 - _s60)) + _Vr_3_0*(-_tmp8*(-_tmp32*(_JT_2_2*_tmp46 - _s24) - _JT_1_2*(_s58 + _s72) - 0*(_s66 + _s80) - _s252*_s253) - _JT_0_1*(_tmp32*_s248 + _JT_1_2*_s249 + 0*_s250) - _JT_0_2*(0*_s248 + _JT_2_2*_s249 + 0*_s250) - 0*(0*_s248 + _tmp41*_s249 + _tmp46*_s250) + (-_tmp32 - _s251)*(-_JT_0_1*_s248 - _JT_0_2*_s249 - 0*_s250) + (-_s189 - _s244)*(-_tmp32*_s252 + _JT_2_2*_tmp46 - _s24 - _s253)) + _Vr_4_0*(_tmp8*(-_tmp32*(_JT_2_2*_JT_3_4 - _s176) - _JT_1_2*(_s164 + _s72) - 0*(_s167 + _s76) - _s246*_s247) + _JT_0_1*(_tmp32*_s239 + _JT_1_2*_s241 + 0*_s243) + _JT_0_2*(0*_s239 + _JT_2_2*_s241 + 0*_s243) + 0*(0*_s239 + _JT_3_2*_s241 + _JT_3_4*_s243) - (-_tmp32 - _s245)*(-_JT_0_1*_s239 - _JT_0_2*_s241 - 0*_s243) - (-_s202 - _s244)*(-_tmp32*_s246 + _JT_2_2*_JT_3_4 - _s176 - _s247)))
    _a_4_0 = _inv*(_Vr_0_0*_s124 + _Vr_1_0*(_tmp8*_s122 + _JT_0_1*_s107 + _JT_0_2*_s108 + _JT_0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_JT_0_1*_s102 - _JT_0_2*_s104 - _JT_0_3*_s106)) + _Vr_2_0*(-_tmp8*(-_tmp32*_s121 - _JT_1_2*_s118 - _JT_1_3*_s120 - _s112*_s268) - _JT_0_1*(_tmp32*_s265 + _JT_1_2*_s266 + _JT_1_3*_s267) - _JT_0_2*(0*_s265 + _JT_3_2*_s266 + _JT_3_3*_s267) - _JT_0_3*(0*_s265 + _tmp41*_s266 + _JT_4_3*_s267) + (-_tmp32 - _s111)*(-_JT_0_1*_s265 - _JT_0_2*_s266 - _JT_0_3*_s267) + (-_s219 - _s255)*(-_tmp32*_s112 - _s116 - _s268)) + _Vr_3_0*(_tmp8*(-_tmp32*(_s149 - _s262) - _JT_1_2*(_s113 + _s72) - _JT_1_3*(_s119 + _s80) - _s261*_s264) + _JT_0_1*(_tmp32*_s256 + _JT_1_2*_s257 + _JT_1_3*_s259) + _JT_0_2*(0*_s256 + _JT_2_2*_s257 + _JT_2_3*_s259) + _JT_0_3*(0*_s256 + _tmp41*_s257 + _JT_4_3*_s259) - (-_tmp32 - _s260)*(-_JT_0_1*_s256 - _JT_0_2*_s257 - _JT_0_3*_s259) - (-_s244 - _s254)*(-_tmp32*_s261 + _JT_2_2*_JT_4_3 - _s262 - _s264)) + _Vr_4_0*(-_tmp8*(-_tmp32*(_s177 - _s23) - _JT_1_2*(_s72 + _s73) - _JT_1_3*(_s76 + _s77) - _s273*_s274) - _JT_0_1*(_tmp32*_s269 + _JT_1_2*_s270 + _JT_1_3*_s271) - _JT_0_2*(0*_s269 + _JT_2_2*_s270 + _JT_2_3*_s271) - _JT_0_3*(0*_s269 + _JT_3_2*_s270 + _JT_3_3*_s271) + (-_tmp32 - _s272)*(-_JT_0_1*_s269 - _JT_0_2*_s270 - _JT_0_3*_s271) + (-_s188 - _s244)*(-_tmp32*_s273 + _JT_2_2*_JT_3_3 - _s23 - _s274)))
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


def task_operational_bias(q, eta, p):
    r"""Vbar = J^-T V' - Mbar J' eta (task, eq. 24).

    Returns shape (..., 5). Operations after CSE: 695.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = _asarray(q, _float)
    _eta = _asarray(eta, _float)
    _p = _asarray(p, _float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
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
        return _array(_res, _float)
    return _batched(_task_operational_bias_rows, (_q, _eta, _p,), (5,))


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
