# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8fe52eabfdb8ff4d69fb0d052e17bb1eaa84ebd9a37360c7744228a9bb555176
# content:  sha256:a5a2a46fe11def2aeea5dc069cca2fbfc963cd6b86afe6968e2506dd50f3b980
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


def _batch_shape(*arrays):
    """Broadcast shape of the leading (batch) axes; the common case of equal shapes is quick."""
    shapes = [a.shape[:-1] for a in arrays]
    if all(s == shapes[0] for s in shapes):
        return shapes[0]
    return np.broadcast_shapes(*shapes)


def _split(a):
    """The entries of the last axis, each with the batch shape (a 1-D array iterates directly)."""
    return a if a.ndim == 1 else np.moveaxis(a, -1, 0)


def _sign(x):
    return float((x > 0) - (x < 0))


def _add(a, b):
    return [x + y for x, y in zip(a, b)]


def _sub(a, b):
    return [x - y for x, y in zip(a, b)]


def _transpose(a):
    return [list(row) for row in zip(*a)]


def _matvec(a, x):
    """a x for a list-of-rows matrix and a vector, or a matrix (a list of rows)."""
    if x and isinstance(x[0], list):
        return [[sum(r * c for r, c in zip(row, col)) for col in zip(*x)] for row in a]
    return [sum(r * c for r, c in zip(row, x)) for row in a]


KERNELS = {
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 131},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 189},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 5], "meaning": "input matrix E(q)", "ops": 8},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 6], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [6, 5], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 14},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "reduced mass matrix S^T M S", "ops": 263},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 358},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 266},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [11], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 585},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [5], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 562},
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
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [5], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)", "ops": 725},
    "task_operational_mass": {"args": ["q", "p"], "shape": [5, 5], "meaning": "Mbar = J^-T M\u0027 J^-1 (task, eq. 24)", "ops": 346},
    "task_operational_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "Vbar = J^-T V\u0027 - Mbar J\u0027 eta (task, eq. 24)", "ops": 726},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = m0 + m1 + m2 + mt
    _tmp1 = th2 + th3
    _tmp2 = phi + th1
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = (1/2)*lc2*m2
    _tmp5 = _tmp4*math.sin(_tmp3)
    _tmp6 = _tmp2 + th2
    _tmp7 = l1*m2
    _tmp8 = _tmp7 + lc1*m1
    _tmp9 = (1/2)*_tmp8
    _tmp10 = _tmp9*math.sin(_tmp6)
    _tmp11 = _tmp2 - th2
    _tmp12 = _tmp11 - th3
    _tmp13 = _tmp4*math.sin(_tmp12)
    _tmp14 = _tmp9*math.sin(_tmp11)
    _tmp15 = _tmp10 + _tmp13 + _tmp14 + _tmp5
    _tmp16 = -_tmp15 + l*m0*math.sin(phi)
    _tmp17 = -_tmp15
    _tmp18 = _tmp13 - _tmp5
    _tmp19 = -_tmp10 + _tmp14 + _tmp18
    _tmp20 = math.cos(_tmp3)
    _tmp21 = math.cos(_tmp6)
    _tmp22 = _tmp4*math.cos(_tmp12)
    _tmp23 = _tmp9*math.cos(_tmp11)
    _tmp24 = _tmp20*_tmp4 + _tmp21*_tmp9 + _tmp22 + _tmp23
    _tmp25 = _tmp24 - l*m0*math.cos(phi)
    _tmp26 = -1/2*_tmp20*lc2*m2 + _tmp22
    _tmp27 = (1/2)*_tmp21*_tmp8 - _tmp23 - _tmp26
    _tmp28 = -_tmp26
    _tmp29 = 2*th2
    _tmp30 = l1**2*m2
    _tmp31 = lc1**2*m1
    _tmp32 = lc2**2*m2
    _tmp33 = _tmp7*lc2
    _tmp34 = _tmp33*math.cos(th3)
    _tmp35 = _tmp29 + 2*th3
    _tmp36 = _tmp30 + _tmp31
    _tmp37 = (1/2)*I1_xx + I1_xz*math.sin(_tmp29) + (1/2)*I1_zz + (1/2)*I2_xx + I2_xz*math.sin(_tmp35) + (1/2)*I2_zz + It_zz + (1/2)*_tmp30 + (1/2)*_tmp31 + (1/2)*_tmp32 + _tmp33*math.cos(_tmp29 + th3) + _tmp34 + (1/2)*(-I1_xx + I1_zz + _tmp36)*math.cos(_tmp29) + (1/2)*(-I2_xx + I2_zz + _tmp32)*math.cos(_tmp35)
    _tmp38 = I2_xy*math.sin(_tmp1) + I2_yz*math.cos(_tmp1)
    _tmp39 = -I1_xy*math.sin(th2) - I1_yz*math.cos(th2) - _tmp38
    _tmp40 = -_tmp38
    _tmp41 = I2_yy + _tmp32
    _tmp42 = _tmp34 + _tmp41
    _out = [[_tmp0, 0, _tmp16, _tmp17, _tmp19, _tmp18, ], [0, _tmp0, _tmp25, _tmp24, _tmp27, _tmp28, ], [_tmp16, _tmp25, I0_zz + _tmp37 + l**2*m0, _tmp37, _tmp39, _tmp40, ], [_tmp17, _tmp24, _tmp37, _tmp37, _tmp39, _tmp40, ], [_tmp19, _tmp27, _tmp39, _tmp39, I1_yy + 2*_tmp34 + _tmp36 + _tmp41, _tmp42, ], [_tmp18, _tmp28, _tmp40, _tmp40, _tmp42, _tmp41, ], ]
    return _out


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 6, 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _mass_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _split(_p)
    # Intermediate terms (43)
    _tmp0 = m0 + m1 + m2 + mt
    _tmp1 = th2 + th3
    _tmp2 = phi + th1
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = (1/2)*lc2*m2
    _tmp5 = _tmp4*np.sin(_tmp3)
    _tmp6 = _tmp2 + th2
    _tmp7 = l1*m2
    _tmp8 = _tmp7 + lc1*m1
    _tmp9 = (1/2)*_tmp8
    _tmp10 = _tmp9*np.sin(_tmp6)
    _tmp11 = _tmp2 - th2
    _tmp12 = _tmp11 - th3
    _tmp13 = _tmp4*np.sin(_tmp12)
    _tmp14 = _tmp9*np.sin(_tmp11)
    _tmp15 = _tmp10 + _tmp13 + _tmp14 + _tmp5
    _tmp16 = -_tmp15 + l*m0*np.sin(phi)
    _tmp17 = -_tmp15
    _tmp18 = _tmp13 - _tmp5
    _tmp19 = -_tmp10 + _tmp14 + _tmp18
    _tmp20 = np.cos(_tmp3)
    _tmp21 = np.cos(_tmp6)
    _tmp22 = _tmp4*np.cos(_tmp12)
    _tmp23 = _tmp9*np.cos(_tmp11)
    _tmp24 = _tmp20*_tmp4 + _tmp21*_tmp9 + _tmp22 + _tmp23
    _tmp25 = _tmp24 - l*m0*np.cos(phi)
    _tmp26 = -1/2*_tmp20*lc2*m2 + _tmp22
    _tmp27 = (1/2)*_tmp21*_tmp8 - _tmp23 - _tmp26
    _tmp28 = -_tmp26
    _tmp29 = 2*th2
    _tmp30 = l1**2*m2
    _tmp31 = lc1**2*m1
    _tmp32 = lc2**2*m2
    _tmp33 = _tmp7*lc2
    _tmp34 = _tmp33*np.cos(th3)
    _tmp35 = _tmp29 + 2*th3
    _tmp36 = _tmp30 + _tmp31
    _tmp37 = (1/2)*I1_xx + I1_xz*np.sin(_tmp29) + (1/2)*I1_zz + (1/2)*I2_xx + I2_xz*np.sin(_tmp35) + (1/2)*I2_zz + It_zz + (1/2)*_tmp30 + (1/2)*_tmp31 + (1/2)*_tmp32 + _tmp33*np.cos(_tmp29 + th3) + _tmp34 + (1/2)*(-I1_xx + I1_zz + _tmp36)*np.cos(_tmp29) + (1/2)*(-I2_xx + I2_zz + _tmp32)*np.cos(_tmp35)
    _tmp38 = I2_xy*np.sin(_tmp1) + I2_yz*np.cos(_tmp1)
    _tmp39 = -I1_xy*np.sin(th2) - I1_yz*np.cos(th2) - _tmp38
    _tmp40 = -_tmp38
    _tmp41 = I2_yy + _tmp32
    _tmp42 = _tmp34 + _tmp41
    # Outputs
    _out = np.zeros(_batch + (6, 6))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 2] = _tmp16
    _out[..., 0, 3] = _tmp17
    _out[..., 0, 4] = _tmp19
    _out[..., 0, 5] = _tmp18
    _out[..., 1, 1] = _tmp0
    _out[..., 1, 2] = _tmp25
    _out[..., 1, 3] = _tmp24
    _out[..., 1, 4] = _tmp27
    _out[..., 1, 5] = _tmp28
    _out[..., 2, 0] = _tmp16
    _out[..., 2, 1] = _tmp25
    _out[..., 2, 2] = I0_zz + _tmp37 + l**2*m0
    _out[..., 2, 3] = _tmp37
    _out[..., 2, 4] = _tmp39
    _out[..., 2, 5] = _tmp40
    _out[..., 3, 0] = _tmp17
    _out[..., 3, 1] = _tmp24
    _out[..., 3, 2] = _tmp37
    _out[..., 3, 3] = _tmp37
    _out[..., 3, 4] = _tmp39
    _out[..., 3, 5] = _tmp40
    _out[..., 4, 0] = _tmp19
    _out[..., 4, 1] = _tmp27
    _out[..., 4, 2] = _tmp39
    _out[..., 4, 3] = _tmp39
    _out[..., 4, 4] = I1_yy + 2*_tmp34 + _tmp36 + _tmp41
    _out[..., 4, 5] = _tmp42
    _out[..., 5, 0] = _tmp18
    _out[..., 5, 1] = _tmp28
    _out[..., 5, 2] = _tmp40
    _out[..., 5, 3] = _tmp40
    _out[..., 5, 4] = _tmp42
    _out[..., 5, 5] = _tmp41
    # Total ops: 131
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _qd
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = th2_dot*th3_dot
    _tmp1 = th2 + th3
    _tmp2 = phi + th1
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = math.cos(_tmp3)
    _tmp5 = _tmp2 - th2
    _tmp6 = _tmp5 - th3
    _tmp7 = math.cos(_tmp6)
    _tmp8 = lc2*m2
    _tmp9 = _tmp8*(_tmp4 + _tmp7)
    _tmp10 = th3_dot**2
    _tmp11 = (1/2)*_tmp10
    _tmp12 = _tmp8*th3_dot
    _tmp13 = _tmp12*(-_tmp4 + _tmp7)
    _tmp14 = _tmp2 + th2
    _tmp15 = l1*m2
    _tmp16 = _tmp15 + lc1*m1
    _tmp17 = _tmp16*math.cos(_tmp14)
    _tmp18 = _tmp4*_tmp8
    _tmp19 = _tmp16*math.cos(_tmp5) + _tmp7*_tmp8
    _tmp20 = _tmp17 + _tmp18 + _tmp19
    _tmp21 = phi_dot*th1_dot
    _tmp22 = th1_dot**2
    _tmp23 = (1/2)*_tmp20
    _tmp24 = th2_dot**2
    _tmp25 = th2_dot*(-_tmp17 - _tmp18 + _tmp19)
    _tmp26 = (1/2)*phi_dot**2
    _tmp27 = math.sin(_tmp3)
    _tmp28 = math.sin(_tmp6)
    _tmp29 = _tmp8*(_tmp27 + _tmp28)
    _tmp30 = _tmp12*(-_tmp27 + _tmp28)
    _tmp31 = _tmp16*math.sin(_tmp14)
    _tmp32 = _tmp27*_tmp8
    _tmp33 = _tmp16*math.sin(_tmp5) + _tmp28*_tmp8
    _tmp34 = _tmp31 + _tmp32 + _tmp33
    _tmp35 = (1/2)*_tmp34
    _tmp36 = th2_dot*(-_tmp31 - _tmp32 + _tmp33)
    _tmp37 = I2_xy*math.cos(_tmp1) - I2_yz*math.sin(_tmp1)
    _tmp38 = -_tmp37
    _tmp39 = 2*_tmp0
    _tmp40 = _tmp15*lc2
    _tmp41 = _tmp40*math.sin(th3)
    _tmp42 = 2*th2
    _tmp43 = _tmp40*math.sin(_tmp42 + th3)
    _tmp44 = _tmp42 + 2*th3
    _tmp45 = -2*I2_xz*math.cos(_tmp44) + (-I2_xx + I2_zz + lc2**2*m2)*math.sin(_tmp44)
    _tmp46 = _tmp41 + _tmp43 + _tmp45
    _tmp47 = -_tmp46*th3_dot
    _tmp48 = -2*I1_xz*math.cos(_tmp42) + 2*_tmp43 + _tmp45 + (-I1_xx + I1_zz + l1**2*m2 + lc1**2*m1)*math.sin(_tmp42)
    _tmp49 = -_tmp48*th2_dot
    _tmp50 = _tmp10*_tmp38 + _tmp24*(-I1_xy*math.cos(th2) + I1_yz*math.sin(th2) - _tmp37) + _tmp38*_tmp39 + _tmp47*phi_dot + _tmp47*th1_dot + _tmp49*phi_dot + _tmp49*th1_dot
    _tmp51 = (1/2)*_tmp22
    _out = [-_tmp0*_tmp9 - _tmp11*_tmp9 + _tmp13*phi_dot + _tmp13*th1_dot - _tmp20*_tmp21 - _tmp22*_tmp23 - _tmp23*_tmp24 + _tmp25*phi_dot + _tmp25*th1_dot + _tmp26*(-_tmp20 + 2*l*m0*math.cos(phi)), -_tmp0*_tmp29 - _tmp11*_tmp29 - _tmp21*_tmp34 - _tmp22*_tmp35 - _tmp24*_tmp35 + _tmp26*(-_tmp34 + 2*l*m0*math.sin(phi)) + _tmp30*phi_dot + _tmp30*th1_dot + _tmp36*phi_dot + _tmp36*th1_dot, _tmp50, _tmp50, -_tmp10*_tmp41 + _tmp21*_tmp48 + _tmp26*_tmp48 - _tmp39*_tmp41 + _tmp48*_tmp51, _tmp21*_tmp46 + _tmp24*_tmp41 + _tmp26*_tmp46 + _tmp46*_tmp51, ]
    return _out


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _qd = np.asarray(qd, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _bias_single(_q.tolist(), _qd.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _qd, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _split(_qd)
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _split(_p)
    # Intermediate terms (52)
    _tmp0 = th2_dot*th3_dot
    _tmp1 = th2 + th3
    _tmp2 = phi + th1
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = np.cos(_tmp3)
    _tmp5 = _tmp2 - th2
    _tmp6 = _tmp5 - th3
    _tmp7 = np.cos(_tmp6)
    _tmp8 = lc2*m2
    _tmp9 = _tmp8*(_tmp4 + _tmp7)
    _tmp10 = th3_dot**2
    _tmp11 = (1/2)*_tmp10
    _tmp12 = _tmp8*th3_dot
    _tmp13 = _tmp12*(-_tmp4 + _tmp7)
    _tmp14 = _tmp2 + th2
    _tmp15 = l1*m2
    _tmp16 = _tmp15 + lc1*m1
    _tmp17 = _tmp16*np.cos(_tmp14)
    _tmp18 = _tmp4*_tmp8
    _tmp19 = _tmp16*np.cos(_tmp5) + _tmp7*_tmp8
    _tmp20 = _tmp17 + _tmp18 + _tmp19
    _tmp21 = phi_dot*th1_dot
    _tmp22 = th1_dot**2
    _tmp23 = (1/2)*_tmp20
    _tmp24 = th2_dot**2
    _tmp25 = th2_dot*(-_tmp17 - _tmp18 + _tmp19)
    _tmp26 = (1/2)*phi_dot**2
    _tmp27 = np.sin(_tmp3)
    _tmp28 = np.sin(_tmp6)
    _tmp29 = _tmp8*(_tmp27 + _tmp28)
    _tmp30 = _tmp12*(-_tmp27 + _tmp28)
    _tmp31 = _tmp16*np.sin(_tmp14)
    _tmp32 = _tmp27*_tmp8
    _tmp33 = _tmp16*np.sin(_tmp5) + _tmp28*_tmp8
    _tmp34 = _tmp31 + _tmp32 + _tmp33
    _tmp35 = (1/2)*_tmp34
    _tmp36 = th2_dot*(-_tmp31 - _tmp32 + _tmp33)
    _tmp37 = I2_xy*np.cos(_tmp1) - I2_yz*np.sin(_tmp1)
    _tmp38 = -_tmp37
    _tmp39 = 2*_tmp0
    _tmp40 = _tmp15*lc2
    _tmp41 = _tmp40*np.sin(th3)
    _tmp42 = 2*th2
    _tmp43 = _tmp40*np.sin(_tmp42 + th3)
    _tmp44 = _tmp42 + 2*th3
    _tmp45 = -2*I2_xz*np.cos(_tmp44) + (-I2_xx + I2_zz + lc2**2*m2)*np.sin(_tmp44)
    _tmp46 = _tmp41 + _tmp43 + _tmp45
    _tmp47 = -_tmp46*th3_dot
    _tmp48 = -2*I1_xz*np.cos(_tmp42) + 2*_tmp43 + _tmp45 + (-I1_xx + I1_zz + l1**2*m2 + lc1**2*m1)*np.sin(_tmp42)
    _tmp49 = -_tmp48*th2_dot
    _tmp50 = _tmp10*_tmp38 + _tmp24*(-I1_xy*np.cos(th2) + I1_yz*np.sin(th2) - _tmp37) + _tmp38*_tmp39 + _tmp47*phi_dot + _tmp47*th1_dot + _tmp49*phi_dot + _tmp49*th1_dot
    _tmp51 = (1/2)*_tmp22
    # Outputs
    _out = np.zeros(_batch + (6,))
    _out[..., 0] = -_tmp0*_tmp9 - _tmp11*_tmp9 + _tmp13*phi_dot + _tmp13*th1_dot - _tmp20*_tmp21 - _tmp22*_tmp23 - _tmp23*_tmp24 + _tmp25*phi_dot + _tmp25*th1_dot + _tmp26*(-_tmp20 + 2*l*m0*np.cos(phi))
    _out[..., 1] = -_tmp0*_tmp29 - _tmp11*_tmp29 - _tmp21*_tmp34 - _tmp22*_tmp35 - _tmp24*_tmp35 + _tmp26*(-_tmp34 + 2*l*m0*np.sin(phi)) + _tmp30*phi_dot + _tmp30*th1_dot + _tmp36*phi_dot + _tmp36*th1_dot
    _out[..., 2] = _tmp50
    _out[..., 3] = _tmp50
    _out[..., 4] = -_tmp10*_tmp41 + _tmp21*_tmp48 + _tmp26*_tmp48 - _tmp39*_tmp41 + _tmp48*_tmp51
    _out[..., 5] = _tmp21*_tmp46 + _tmp24*_tmp41 + _tmp26*_tmp46 + _tmp46*_tmp51
    # Total ops: 189
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    _out = [[_tmp1, _tmp1, 0, 0, 0, ], [_tmp2, _tmp2, 0, 0, 0, ], [-_tmp3, _tmp3, 0, 0, 0, ], [0, 0, 1, 0, 0, ], [0, 0, 0, 1, 0, ], [0, 0, 0, 0, 1, ], ]
    return _out


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 6, 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _input_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, phi, _, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = 1/r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    # Outputs
    _out = np.zeros(_batch + (6, 5))
    _out[..., 0, 0] = _tmp1
    _out[..., 0, 1] = _tmp1
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    _out[..., 2, 0] = -_tmp3
    _out[..., 2, 1] = _tmp3
    _out[..., 3, 2] = 1
    _out[..., 4, 3] = 1
    _out[..., 5, 4] = 1
    # Total ops: 8
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out = [[math.sin(phi), -math.cos(phi), l, 0, 0, 0, ], ]
    return _out


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 1, 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, phi, _, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1, 6))
    _out[..., 0, 0] = np.sin(phi)
    _out[..., 0, 1] = -np.cos(phi)
    _out[..., 0, 2] = l
    # Total ops: 3
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out = [l*phi_dot + x_F_dot*math.sin(phi) - y_F_dot*math.cos(phi), ]
    return _out


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 1).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _qd = np.asarray(qd, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _qd.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _qd, _p)
    _, _, phi, _, _, _, = _split(_q)
    x_F_dot, y_F_dot, phi_dot, _, _, _, = _split(_qd)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l*phi_dot + x_F_dot*np.sin(phi) - y_F_dot*np.cos(phi)
    # Total ops: 7
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    _out = [[_tmp2 + _tmp6, _tmp2 - _tmp6, 0, 0, 0, ], [_tmp7 - _tmp8, _tmp7 + _tmp8, 0, 0, 0, ], [-_tmp4, _tmp4, 0, 0, 0, ], [0, 0, 1, 0, 0, ], [0, 0, 0, 1, 0, ], [0, 0, 0, 0, 1, ], ]
    return _out


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 6, 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _null_space_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, phi, _, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (9)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    # Outputs
    _out = np.zeros(_batch + (6, 5))
    _out[..., 0, 0] = _tmp2 + _tmp6
    _out[..., 0, 1] = _tmp2 - _tmp6
    _out[..., 1, 0] = _tmp7 - _tmp8
    _out[..., 1, 1] = _tmp7 + _tmp8
    _out[..., 2, 0] = -_tmp4
    _out[..., 2, 1] = _tmp4
    _out[..., 3, 2] = 1
    _out[..., 4, 3] = 1
    _out[..., 5, 4] = 1
    # Total ops: 14
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = l1*m2
    _tmp1 = _tmp0 + lc1*m1
    _tmp2 = th1 + th2
    _tmp3 = _tmp1*math.sin(_tmp2)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = th1 - th2
    _tmp9 = _tmp1*math.sin(_tmp8)
    _tmp10 = _tmp6*_tmp9
    _tmp11 = _tmp2 + th3
    _tmp12 = lc2*math.sin(_tmp11)
    _tmp13 = _tmp6*m2
    _tmp14 = _tmp12*_tmp13
    _tmp15 = th2 + th3
    _tmp16 = _tmp15 - th1
    _tmp17 = lc2*math.sin(_tmp16)
    _tmp18 = _tmp13*_tmp17
    _tmp19 = (1/4)*m2
    _tmp20 = 1/b**2
    _tmp21 = (1/2)*I1_xx
    _tmp22 = (1/2)*I1_zz
    _tmp23 = (1/2)*I2_xx
    _tmp24 = (1/2)*I2_zz
    _tmp25 = _tmp20*l**2
    _tmp26 = lc1**2*m1
    _tmp27 = (1/2)*_tmp26
    _tmp28 = l1**2*m2
    _tmp29 = (1/2)*_tmp28
    _tmp30 = lc2**2*m2
    _tmp31 = (1/2)*_tmp30
    _tmp32 = I0_zz*_tmp20 + It_zz*_tmp20 + _tmp20*_tmp21 + _tmp20*_tmp22 + _tmp20*_tmp23 + _tmp20*_tmp24 + _tmp20*_tmp27 + _tmp20*_tmp29 + _tmp20*_tmp31 + _tmp25*m1 + _tmp25*m2 + _tmp25*mt
    _tmp33 = -I2_xx + I2_zz + _tmp30
    _tmp34 = 2*th2
    _tmp35 = _tmp34 + 2*th3
    _tmp36 = math.cos(_tmp35)
    _tmp37 = (1/2)*_tmp33*_tmp36
    _tmp38 = _tmp20*_tmp4
    _tmp39 = _tmp26 + _tmp28
    _tmp40 = -I1_xx + I1_zz + _tmp39
    _tmp41 = math.cos(_tmp34)
    _tmp42 = (1/2)*_tmp40*_tmp41
    _tmp43 = I1_xz*math.sin(_tmp34)
    _tmp44 = I2_xz*math.sin(_tmp35)
    _tmp45 = math.cos(_tmp2)
    _tmp46 = _tmp38*l
    _tmp47 = _tmp1*_tmp46
    _tmp48 = math.cos(_tmp8)
    _tmp49 = math.cos(_tmp11)
    _tmp50 = lc2*m2
    _tmp51 = _tmp46*_tmp50
    _tmp52 = math.cos(_tmp16)
    _tmp53 = _tmp0*lc2
    _tmp54 = _tmp53*math.cos(th3)
    _tmp55 = _tmp53*math.cos(_tmp34 + th3)
    _tmp56 = _tmp38*_tmp43 + _tmp38*_tmp44 + _tmp38*_tmp54 + _tmp38*_tmp55 + _tmp45*_tmp47 + _tmp47*_tmp48 + _tmp49*_tmp51 + _tmp51*_tmp52
    _tmp57 = _tmp37*_tmp38 + _tmp38*_tmp42 + _tmp4*(_tmp19 + _tmp32 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp56
    _tmp58 = -_tmp33
    _tmp59 = -_tmp40
    _tmp60 = (1/2)*_tmp20*_tmp36*_tmp4*_tmp58 + (1/2)*_tmp20*_tmp4*_tmp41*_tmp59 + _tmp4*(-_tmp32 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp56
    _tmp61 = _tmp19*r
    _tmp62 = _tmp12*_tmp61
    _tmp63 = (1/4)*r
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp17*_tmp61
    _tmp66 = _tmp5*r
    _tmp67 = (1/2)*_tmp66*l
    _tmp68 = _tmp50*_tmp67
    _tmp69 = _tmp52*_tmp68
    _tmp70 = -_tmp65 + _tmp69
    _tmp71 = _tmp63*_tmp9
    _tmp72 = _tmp1*_tmp67
    _tmp73 = _tmp48*_tmp72
    _tmp74 = _tmp71 + _tmp73
    _tmp75 = It_zz + _tmp21 + _tmp22 + _tmp23 + _tmp24 + _tmp27 + _tmp29 + _tmp31
    _tmp76 = _tmp45*_tmp72
    _tmp77 = _tmp49*_tmp68
    _tmp78 = _tmp43*_tmp66 + _tmp44*_tmp66 + _tmp54*_tmp66 + _tmp55*_tmp66 + _tmp66*_tmp75 + _tmp76 + _tmp77
    _tmp79 = (1/2)*_tmp36*_tmp5*_tmp58*r + (1/2)*_tmp41*_tmp5*_tmp59*r - _tmp62 - _tmp64 - _tmp70 - _tmp74 - _tmp78
    _tmp80 = -_tmp64
    _tmp81 = -_tmp62
    _tmp82 = I2_xy*math.sin(_tmp15)
    _tmp83 = I2_yz*math.cos(_tmp15)
    _tmp84 = _tmp66*_tmp82 + _tmp66*_tmp83 - _tmp77
    _tmp85 = _tmp70 + _tmp81 + _tmp84
    _tmp86 = I1_xy*math.sin(th2)
    _tmp87 = I1_yz*math.cos(th2)
    _tmp88 = _tmp66*_tmp86 + _tmp66*_tmp87 - _tmp76
    _tmp89 = _tmp74 + _tmp80 + _tmp85 + _tmp88
    _tmp90 = _tmp65 + _tmp69
    _tmp91 = -_tmp71 + _tmp73
    _tmp92 = _tmp37*_tmp66 + _tmp42*_tmp66 + _tmp78 + _tmp80 + _tmp81 + _tmp90 + _tmp91
    _tmp93 = _tmp62 + _tmp84 + _tmp90
    _tmp94 = -_tmp64 - _tmp88 - _tmp91 - _tmp93
    _tmp95 = -_tmp93
    _tmp96 = _tmp82 + _tmp83
    _tmp97 = -_tmp86 - _tmp87 - _tmp96
    _tmp98 = -_tmp96
    _tmp99 = I2_yy + _tmp30
    _tmp100 = _tmp54 + _tmp99
    _out = [[_tmp10 + _tmp14 - _tmp18 + _tmp57 + _tmp7, _tmp60, _tmp79, _tmp89, _tmp85, ], [_tmp60, -_tmp10 - _tmp14 + _tmp18 + _tmp57 - _tmp7, _tmp92, _tmp94, _tmp95, ], [_tmp79, _tmp92, _tmp37 + _tmp42 + _tmp43 + _tmp44 + _tmp54 + _tmp55 + _tmp75, _tmp97, _tmp98, ], [_tmp89, _tmp94, _tmp97, I1_yy + _tmp39 + 2*_tmp54 + _tmp99, _tmp100, ], [_tmp85, _tmp95, _tmp98, _tmp100, _tmp99, ], ]
    return _out


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 5, 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_mass_matrix_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, th1, th2, th3, = _split(_q)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _split(_p)
    # Intermediate terms (101)
    _tmp0 = l1*m2
    _tmp1 = _tmp0 + lc1*m1
    _tmp2 = th1 + th2
    _tmp3 = _tmp1*np.sin(_tmp2)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = th1 - th2
    _tmp9 = _tmp1*np.sin(_tmp8)
    _tmp10 = _tmp6*_tmp9
    _tmp11 = _tmp2 + th3
    _tmp12 = lc2*np.sin(_tmp11)
    _tmp13 = _tmp6*m2
    _tmp14 = _tmp12*_tmp13
    _tmp15 = th2 + th3
    _tmp16 = _tmp15 - th1
    _tmp17 = lc2*np.sin(_tmp16)
    _tmp18 = _tmp13*_tmp17
    _tmp19 = (1/4)*m2
    _tmp20 = 1/b**2
    _tmp21 = (1/2)*I1_xx
    _tmp22 = (1/2)*I1_zz
    _tmp23 = (1/2)*I2_xx
    _tmp24 = (1/2)*I2_zz
    _tmp25 = _tmp20*l**2
    _tmp26 = lc1**2*m1
    _tmp27 = (1/2)*_tmp26
    _tmp28 = l1**2*m2
    _tmp29 = (1/2)*_tmp28
    _tmp30 = lc2**2*m2
    _tmp31 = (1/2)*_tmp30
    _tmp32 = I0_zz*_tmp20 + It_zz*_tmp20 + _tmp20*_tmp21 + _tmp20*_tmp22 + _tmp20*_tmp23 + _tmp20*_tmp24 + _tmp20*_tmp27 + _tmp20*_tmp29 + _tmp20*_tmp31 + _tmp25*m1 + _tmp25*m2 + _tmp25*mt
    _tmp33 = -I2_xx + I2_zz + _tmp30
    _tmp34 = 2*th2
    _tmp35 = _tmp34 + 2*th3
    _tmp36 = np.cos(_tmp35)
    _tmp37 = (1/2)*_tmp33*_tmp36
    _tmp38 = _tmp20*_tmp4
    _tmp39 = _tmp26 + _tmp28
    _tmp40 = -I1_xx + I1_zz + _tmp39
    _tmp41 = np.cos(_tmp34)
    _tmp42 = (1/2)*_tmp40*_tmp41
    _tmp43 = I1_xz*np.sin(_tmp34)
    _tmp44 = I2_xz*np.sin(_tmp35)
    _tmp45 = np.cos(_tmp2)
    _tmp46 = _tmp38*l
    _tmp47 = _tmp1*_tmp46
    _tmp48 = np.cos(_tmp8)
    _tmp49 = np.cos(_tmp11)
    _tmp50 = lc2*m2
    _tmp51 = _tmp46*_tmp50
    _tmp52 = np.cos(_tmp16)
    _tmp53 = _tmp0*lc2
    _tmp54 = _tmp53*np.cos(th3)
    _tmp55 = _tmp53*np.cos(_tmp34 + th3)
    _tmp56 = _tmp38*_tmp43 + _tmp38*_tmp44 + _tmp38*_tmp54 + _tmp38*_tmp55 + _tmp45*_tmp47 + _tmp47*_tmp48 + _tmp49*_tmp51 + _tmp51*_tmp52
    _tmp57 = _tmp37*_tmp38 + _tmp38*_tmp42 + _tmp4*(_tmp19 + _tmp32 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp56
    _tmp58 = -_tmp33
    _tmp59 = -_tmp40
    _tmp60 = (1/2)*_tmp20*_tmp36*_tmp4*_tmp58 + (1/2)*_tmp20*_tmp4*_tmp41*_tmp59 + _tmp4*(-_tmp32 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp56
    _tmp61 = _tmp19*r
    _tmp62 = _tmp12*_tmp61
    _tmp63 = (1/4)*r
    _tmp64 = _tmp3*_tmp63
    _tmp65 = _tmp17*_tmp61
    _tmp66 = _tmp5*r
    _tmp67 = (1/2)*_tmp66*l
    _tmp68 = _tmp50*_tmp67
    _tmp69 = _tmp52*_tmp68
    _tmp70 = -_tmp65 + _tmp69
    _tmp71 = _tmp63*_tmp9
    _tmp72 = _tmp1*_tmp67
    _tmp73 = _tmp48*_tmp72
    _tmp74 = _tmp71 + _tmp73
    _tmp75 = It_zz + _tmp21 + _tmp22 + _tmp23 + _tmp24 + _tmp27 + _tmp29 + _tmp31
    _tmp76 = _tmp45*_tmp72
    _tmp77 = _tmp49*_tmp68
    _tmp78 = _tmp43*_tmp66 + _tmp44*_tmp66 + _tmp54*_tmp66 + _tmp55*_tmp66 + _tmp66*_tmp75 + _tmp76 + _tmp77
    _tmp79 = (1/2)*_tmp36*_tmp5*_tmp58*r + (1/2)*_tmp41*_tmp5*_tmp59*r - _tmp62 - _tmp64 - _tmp70 - _tmp74 - _tmp78
    _tmp80 = -_tmp64
    _tmp81 = -_tmp62
    _tmp82 = I2_xy*np.sin(_tmp15)
    _tmp83 = I2_yz*np.cos(_tmp15)
    _tmp84 = _tmp66*_tmp82 + _tmp66*_tmp83 - _tmp77
    _tmp85 = _tmp70 + _tmp81 + _tmp84
    _tmp86 = I1_xy*np.sin(th2)
    _tmp87 = I1_yz*np.cos(th2)
    _tmp88 = _tmp66*_tmp86 + _tmp66*_tmp87 - _tmp76
    _tmp89 = _tmp74 + _tmp80 + _tmp85 + _tmp88
    _tmp90 = _tmp65 + _tmp69
    _tmp91 = -_tmp71 + _tmp73
    _tmp92 = _tmp37*_tmp66 + _tmp42*_tmp66 + _tmp78 + _tmp80 + _tmp81 + _tmp90 + _tmp91
    _tmp93 = _tmp62 + _tmp84 + _tmp90
    _tmp94 = -_tmp64 - _tmp88 - _tmp91 - _tmp93
    _tmp95 = -_tmp93
    _tmp96 = _tmp82 + _tmp83
    _tmp97 = -_tmp86 - _tmp87 - _tmp96
    _tmp98 = -_tmp96
    _tmp99 = I2_yy + _tmp30
    _tmp100 = _tmp54 + _tmp99
    # Outputs
    _out = np.zeros(_batch + (5, 5))
    _out[..., 0, 0] = _tmp10 + _tmp14 - _tmp18 + _tmp57 + _tmp7
    _out[..., 0, 1] = _tmp60
    _out[..., 0, 2] = _tmp79
    _out[..., 0, 3] = _tmp89
    _out[..., 0, 4] = _tmp85
    _out[..., 1, 0] = _tmp60
    _out[..., 1, 1] = -_tmp10 - _tmp14 + _tmp18 + _tmp57 - _tmp7
    _out[..., 1, 2] = _tmp92
    _out[..., 1, 3] = _tmp94
    _out[..., 1, 4] = _tmp95
    _out[..., 2, 0] = _tmp79
    _out[..., 2, 1] = _tmp92
    _out[..., 2, 2] = _tmp37 + _tmp42 + _tmp43 + _tmp44 + _tmp54 + _tmp55 + _tmp75
    _out[..., 2, 3] = _tmp97
    _out[..., 2, 4] = _tmp98
    _out[..., 3, 0] = _tmp89
    _out[..., 3, 1] = _tmp94
    _out[..., 3, 2] = _tmp97
    _out[..., 3, 3] = I1_yy + _tmp39 + 2*_tmp54 + _tmp99
    _out[..., 3, 4] = _tmp100
    _out[..., 4, 0] = _tmp85
    _out[..., 4, 1] = _tmp95
    _out[..., 4, 2] = _tmp98
    _out[..., 4, 3] = _tmp100
    _out[..., 4, 4] = _tmp99
    # Total ops: 263
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = 1/b**2
    _tmp1 = r**2
    _tmp2 = 2*l
    _tmp3 = th1 + th2
    _tmp4 = l1*m2
    _tmp5 = lc1*m1
    _tmp6 = _tmp4 + _tmp5
    _tmp7 = _tmp6*math.cos(_tmp3)
    _tmp8 = th1 - th2
    _tmp9 = _tmp6*math.cos(_tmp8)
    _tmp10 = _tmp3 + th3
    _tmp11 = lc2*m2
    _tmp12 = _tmp11*math.cos(_tmp10)
    _tmp13 = th2 + th3
    _tmp14 = _tmp13 - th1
    _tmp15 = _tmp11*math.cos(_tmp14)
    _tmp16 = _tmp12 + _tmp15
    _tmp17 = _tmp16 + _tmp7 + _tmp9
    _tmp18 = _tmp17 + _tmp2*(m1 + m2 + mt)
    _tmp19 = -2*_tmp0*_tmp1*_tmp18*theta_l_dot*theta_r_dot
    _tmp20 = theta_r_dot**2
    _tmp21 = _tmp1*_tmp20
    _tmp22 = 2*_tmp0*_tmp18
    _tmp23 = th3_dot**2
    _tmp24 = I2_xy*math.cos(_tmp13)
    _tmp25 = 1/b
    _tmp26 = 4*_tmp25
    _tmp27 = _tmp24*_tmp26
    _tmp28 = math.sin(_tmp13)
    _tmp29 = I2_yz*_tmp26*_tmp28
    _tmp30 = math.sin(_tmp10)
    _tmp31 = _tmp2*_tmp25
    _tmp32 = _tmp11*_tmp31
    _tmp33 = _tmp30*_tmp32
    _tmp34 = math.sin(_tmp14)
    _tmp35 = _tmp32*_tmp34
    _tmp36 = -_tmp33 + _tmp35
    _tmp37 = -_tmp27 + _tmp29 + _tmp36
    _tmp38 = _tmp16 + _tmp37
    _tmp39 = 2*th2_dot
    _tmp40 = _tmp39*th3_dot
    _tmp41 = th1_dot**2
    _tmp42 = math.sin(_tmp3)
    _tmp43 = _tmp31*_tmp6
    _tmp44 = _tmp42*_tmp43
    _tmp45 = math.sin(_tmp8)
    _tmp46 = _tmp43*_tmp45
    _tmp47 = -_tmp46
    _tmp48 = _tmp17 - _tmp44 + _tmp47
    _tmp49 = _tmp36 + _tmp48
    _tmp50 = 2*_tmp25
    _tmp51 = math.sin(th3)
    _tmp52 = _tmp4*lc2
    _tmp53 = _tmp51*_tmp52
    _tmp54 = 2*th2
    _tmp55 = _tmp52*math.sin(_tmp54 + th3)
    _tmp56 = _tmp54 + 2*th3
    _tmp57 = I2_xz*math.cos(_tmp56)
    _tmp58 = (-I2_xx + I2_zz + lc2**2*m2)*math.sin(_tmp56)
    _tmp59 = -_tmp26*_tmp57 + _tmp33 + _tmp35 + _tmp50*_tmp58
    _tmp60 = _tmp50*_tmp53 + _tmp50*_tmp55 + _tmp59
    _tmp61 = -_tmp12 + _tmp15
    _tmp62 = _tmp60 + _tmp61
    _tmp63 = _tmp50*r
    _tmp64 = _tmp63*theta_r_dot
    _tmp65 = th2_dot**2
    _tmp66 = math.cos(th2)
    _tmp67 = I1_xy*_tmp66
    _tmp68 = _tmp26*_tmp67
    _tmp69 = math.sin(th2)
    _tmp70 = I1_yz*_tmp26*_tmp69
    _tmp71 = I1_xz*math.cos(_tmp54)
    _tmp72 = (-I1_xx + I1_zz + l1**2*m2 + lc1**2*m1)*math.sin(_tmp54)
    _tmp73 = _tmp26*_tmp55 - _tmp26*_tmp71 + _tmp44 + _tmp47 + _tmp50*_tmp72 + _tmp59
    _tmp74 = _tmp61 - _tmp7 + _tmp73 + _tmp9
    _tmp75 = _tmp25*r
    _tmp76 = _tmp75*theta_l_dot
    _tmp77 = (1/4)*r
    _tmp78 = theta_l_dot**2
    _tmp79 = _tmp1*_tmp78
    _tmp80 = _tmp33 - _tmp35
    _tmp81 = _tmp27 - _tmp29 + _tmp80
    _tmp82 = _tmp16 + _tmp81
    _tmp83 = _tmp17 + _tmp44 + _tmp46
    _tmp84 = _tmp80 + _tmp83
    _tmp85 = _tmp12 - _tmp15
    _tmp86 = _tmp60 + _tmp85
    _tmp87 = th1_dot*th3_dot
    _tmp88 = _tmp7 + _tmp73 + _tmp85 - _tmp9
    _tmp89 = th1_dot*th2_dot
    _tmp90 = _tmp75*theta_r_dot
    _tmp91 = -I2_yz*_tmp28 + _tmp24
    _tmp92 = -_tmp91
    _tmp93 = _tmp0*_tmp1*theta_l_dot*theta_r_dot
    _tmp94 = -2*_tmp57 + _tmp58
    _tmp95 = _tmp53 + _tmp55 + _tmp94
    _tmp96 = _tmp95*th3_dot
    _tmp97 = 2*_tmp55 - 2*_tmp71 + _tmp72 + _tmp94
    _tmp98 = _tmp97*th2_dot
    _tmp99 = (1/4)*_tmp25
    _tmp100 = _tmp79*_tmp99
    _tmp101 = _tmp21*_tmp99
    _tmp102 = _tmp6*l
    _tmp103 = _tmp11*l
    _tmp104 = _tmp103*_tmp30 + _tmp103*_tmp34
    _tmp105 = _tmp95*th1_dot
    _out = [_tmp77*(-_tmp19 - _tmp21*_tmp22 - _tmp23*_tmp38 + 2*_tmp25*_tmp49*r*th1_dot*theta_l_dot + 2*_tmp25*_tmp62*r*th3_dot*theta_r_dot + 2*_tmp25*_tmp74*r*th2_dot*theta_r_dot - _tmp38*_tmp40 - _tmp39*_tmp74*_tmp76 - _tmp41*_tmp49 - _tmp49*_tmp64*th1_dot - _tmp62*_tmp63*th3_dot*theta_l_dot + 2*_tmp62*th1_dot*th3_dot - _tmp65*(_tmp37 + _tmp48 - _tmp68 + _tmp70) + 2*_tmp74*th1_dot*th2_dot), _tmp77*(-_tmp19 - _tmp22*_tmp79 - _tmp23*_tmp82 + 2*_tmp25*_tmp84*r*th1_dot*theta_l_dot + 2*_tmp25*_tmp86*r*th3_dot*theta_l_dot + 2*_tmp25*_tmp88*r*th2_dot*theta_l_dot - _tmp39*_tmp88*_tmp90 - _tmp40*_tmp82 - _tmp41*_tmp84 - _tmp64*_tmp84*th1_dot - _tmp64*_tmp86*th3_dot - _tmp65*(_tmp68 - _tmp70 + _tmp81 + _tmp83) - 2*_tmp86*_tmp87 - 2*_tmp88*_tmp89), -_tmp100*_tmp49 + _tmp101*_tmp84 + _tmp2*_tmp93*(-_tmp11*_tmp66*math.cos(th3) - _tmp4*_tmp66 - _tmp5*_tmp66 + _tmp51*_tmp69*lc2*m2)*math.sin(th1) + _tmp23*_tmp92 + _tmp40*_tmp92 + _tmp65*(I1_yz*_tmp69 - _tmp67 - _tmp91) + _tmp76*_tmp96 + _tmp76*_tmp98 - _tmp87*_tmp95 - _tmp89*_tmp97 - _tmp90*_tmp96 - _tmp90*_tmp98, (1/4)*_tmp1*_tmp20*_tmp25*_tmp88 + (1/4)*_tmp1*_tmp25*_tmp74*_tmp78 - _tmp23*_tmp53 + _tmp25*_tmp97*r*th1_dot*theta_r_dot - _tmp40*_tmp53 + (1/2)*_tmp41*_tmp97 - _tmp76*_tmp97*th1_dot - _tmp93*(_tmp102*_tmp42 - _tmp102*_tmp45 + _tmp104 + _tmp97), _tmp100*_tmp62 + _tmp101*_tmp86 - _tmp105*_tmp76 + _tmp105*_tmp90 + (1/2)*_tmp41*_tmp95 + _tmp53*_tmp65 - _tmp93*(_tmp104 + _tmp95), ]
    return _out


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _split(_p)
    # Intermediate terms (106)
    _tmp0 = 1/b**2
    _tmp1 = r**2
    _tmp2 = 2*l
    _tmp3 = th1 + th2
    _tmp4 = l1*m2
    _tmp5 = lc1*m1
    _tmp6 = _tmp4 + _tmp5
    _tmp7 = _tmp6*np.cos(_tmp3)
    _tmp8 = th1 - th2
    _tmp9 = _tmp6*np.cos(_tmp8)
    _tmp10 = _tmp3 + th3
    _tmp11 = lc2*m2
    _tmp12 = _tmp11*np.cos(_tmp10)
    _tmp13 = th2 + th3
    _tmp14 = _tmp13 - th1
    _tmp15 = _tmp11*np.cos(_tmp14)
    _tmp16 = _tmp12 + _tmp15
    _tmp17 = _tmp16 + _tmp7 + _tmp9
    _tmp18 = _tmp17 + _tmp2*(m1 + m2 + mt)
    _tmp19 = -2*_tmp0*_tmp1*_tmp18*theta_l_dot*theta_r_dot
    _tmp20 = theta_r_dot**2
    _tmp21 = _tmp1*_tmp20
    _tmp22 = 2*_tmp0*_tmp18
    _tmp23 = th3_dot**2
    _tmp24 = I2_xy*np.cos(_tmp13)
    _tmp25 = 1/b
    _tmp26 = 4*_tmp25
    _tmp27 = _tmp24*_tmp26
    _tmp28 = np.sin(_tmp13)
    _tmp29 = I2_yz*_tmp26*_tmp28
    _tmp30 = np.sin(_tmp10)
    _tmp31 = _tmp2*_tmp25
    _tmp32 = _tmp11*_tmp31
    _tmp33 = _tmp30*_tmp32
    _tmp34 = np.sin(_tmp14)
    _tmp35 = _tmp32*_tmp34
    _tmp36 = -_tmp33 + _tmp35
    _tmp37 = -_tmp27 + _tmp29 + _tmp36
    _tmp38 = _tmp16 + _tmp37
    _tmp39 = 2*th2_dot
    _tmp40 = _tmp39*th3_dot
    _tmp41 = th1_dot**2
    _tmp42 = np.sin(_tmp3)
    _tmp43 = _tmp31*_tmp6
    _tmp44 = _tmp42*_tmp43
    _tmp45 = np.sin(_tmp8)
    _tmp46 = _tmp43*_tmp45
    _tmp47 = -_tmp46
    _tmp48 = _tmp17 - _tmp44 + _tmp47
    _tmp49 = _tmp36 + _tmp48
    _tmp50 = 2*_tmp25
    _tmp51 = np.sin(th3)
    _tmp52 = _tmp4*lc2
    _tmp53 = _tmp51*_tmp52
    _tmp54 = 2*th2
    _tmp55 = _tmp52*np.sin(_tmp54 + th3)
    _tmp56 = _tmp54 + 2*th3
    _tmp57 = I2_xz*np.cos(_tmp56)
    _tmp58 = (-I2_xx + I2_zz + lc2**2*m2)*np.sin(_tmp56)
    _tmp59 = -_tmp26*_tmp57 + _tmp33 + _tmp35 + _tmp50*_tmp58
    _tmp60 = _tmp50*_tmp53 + _tmp50*_tmp55 + _tmp59
    _tmp61 = -_tmp12 + _tmp15
    _tmp62 = _tmp60 + _tmp61
    _tmp63 = _tmp50*r
    _tmp64 = _tmp63*theta_r_dot
    _tmp65 = th2_dot**2
    _tmp66 = np.cos(th2)
    _tmp67 = I1_xy*_tmp66
    _tmp68 = _tmp26*_tmp67
    _tmp69 = np.sin(th2)
    _tmp70 = I1_yz*_tmp26*_tmp69
    _tmp71 = I1_xz*np.cos(_tmp54)
    _tmp72 = (-I1_xx + I1_zz + l1**2*m2 + lc1**2*m1)*np.sin(_tmp54)
    _tmp73 = _tmp26*_tmp55 - _tmp26*_tmp71 + _tmp44 + _tmp47 + _tmp50*_tmp72 + _tmp59
    _tmp74 = _tmp61 - _tmp7 + _tmp73 + _tmp9
    _tmp75 = _tmp25*r
    _tmp76 = _tmp75*theta_l_dot
    _tmp77 = (1/4)*r
    _tmp78 = theta_l_dot**2
    _tmp79 = _tmp1*_tmp78
    _tmp80 = _tmp33 - _tmp35
    _tmp81 = _tmp27 - _tmp29 + _tmp80
    _tmp82 = _tmp16 + _tmp81
    _tmp83 = _tmp17 + _tmp44 + _tmp46
    _tmp84 = _tmp80 + _tmp83
    _tmp85 = _tmp12 - _tmp15
    _tmp86 = _tmp60 + _tmp85
    _tmp87 = th1_dot*th3_dot
    _tmp88 = _tmp7 + _tmp73 + _tmp85 - _tmp9
    _tmp89 = th1_dot*th2_dot
    _tmp90 = _tmp75*theta_r_dot
    _tmp91 = -I2_yz*_tmp28 + _tmp24
    _tmp92 = -_tmp91
    _tmp93 = _tmp0*_tmp1*theta_l_dot*theta_r_dot
    _tmp94 = -2*_tmp57 + _tmp58
    _tmp95 = _tmp53 + _tmp55 + _tmp94
    _tmp96 = _tmp95*th3_dot
    _tmp97 = 2*_tmp55 - 2*_tmp71 + _tmp72 + _tmp94
    _tmp98 = _tmp97*th2_dot
    _tmp99 = (1/4)*_tmp25
    _tmp100 = _tmp79*_tmp99
    _tmp101 = _tmp21*_tmp99
    _tmp102 = _tmp6*l
    _tmp103 = _tmp11*l
    _tmp104 = _tmp103*_tmp30 + _tmp103*_tmp34
    _tmp105 = _tmp95*th1_dot
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = _tmp77*(-_tmp19 - _tmp21*_tmp22 - _tmp23*_tmp38 + 2*_tmp25*_tmp49*r*th1_dot*theta_l_dot + 2*_tmp25*_tmp62*r*th3_dot*theta_r_dot + 2*_tmp25*_tmp74*r*th2_dot*theta_r_dot - _tmp38*_tmp40 - _tmp39*_tmp74*_tmp76 - _tmp41*_tmp49 - _tmp49*_tmp64*th1_dot - _tmp62*_tmp63*th3_dot*theta_l_dot + 2*_tmp62*th1_dot*th3_dot - _tmp65*(_tmp37 + _tmp48 - _tmp68 + _tmp70) + 2*_tmp74*th1_dot*th2_dot)
    _out[..., 1] = _tmp77*(-_tmp19 - _tmp22*_tmp79 - _tmp23*_tmp82 + 2*_tmp25*_tmp84*r*th1_dot*theta_l_dot + 2*_tmp25*_tmp86*r*th3_dot*theta_l_dot + 2*_tmp25*_tmp88*r*th2_dot*theta_l_dot - _tmp39*_tmp88*_tmp90 - _tmp40*_tmp82 - _tmp41*_tmp84 - _tmp64*_tmp84*th1_dot - _tmp64*_tmp86*th3_dot - _tmp65*(_tmp68 - _tmp70 + _tmp81 + _tmp83) - 2*_tmp86*_tmp87 - 2*_tmp88*_tmp89)
    _out[..., 2] = -_tmp100*_tmp49 + _tmp101*_tmp84 + _tmp2*_tmp93*(-_tmp11*_tmp66*np.cos(th3) - _tmp4*_tmp66 - _tmp5*_tmp66 + _tmp51*_tmp69*lc2*m2)*np.sin(th1) + _tmp23*_tmp92 + _tmp40*_tmp92 + _tmp65*(I1_yz*_tmp69 - _tmp67 - _tmp91) + _tmp76*_tmp96 + _tmp76*_tmp98 - _tmp87*_tmp95 - _tmp89*_tmp97 - _tmp90*_tmp96 - _tmp90*_tmp98
    _out[..., 3] = (1/4)*_tmp1*_tmp20*_tmp25*_tmp88 + (1/4)*_tmp1*_tmp25*_tmp74*_tmp78 - _tmp23*_tmp53 + _tmp25*_tmp97*r*th1_dot*theta_r_dot - _tmp40*_tmp53 + (1/2)*_tmp41*_tmp97 - _tmp76*_tmp97*th1_dot - _tmp93*(_tmp102*_tmp42 - _tmp102*_tmp45 + _tmp104 + _tmp97)
    _out[..., 4] = _tmp100*_tmp62 + _tmp101*_tmp86 - _tmp105*_tmp76 + _tmp105*_tmp90 + (1/2)*_tmp41*_tmp95 + _tmp53*_tmp65 - _tmp93*(_tmp104 + _tmp95)
    # Total ops: 358
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = lc2**2*m2
    _tmp1 = I2_yy + _tmp0
    _tmp2 = l1*m2
    _tmp3 = _tmp2*lc2
    _tmp4 = _tmp3*math.cos(th3)
    _tmp5 = th2 + th3
    _tmp6 = I2_xy*math.sin(_tmp5)
    _tmp7 = I2_yz*math.cos(_tmp5)
    _tmp8 = _tmp6 + _tmp7
    _tmp9 = I1_xy*math.sin(th2)
    _tmp10 = I1_yz*math.cos(th2)
    _tmp11 = 2*_tmp4
    _tmp12 = lc1**2*m1
    _tmp13 = l1**2*m2
    _tmp14 = _tmp12 + _tmp13
    _tmp15 = _tmp5 - th1
    _tmp16 = lc2*m2
    _tmp17 = _tmp16*math.sin(_tmp15)
    _tmp18 = _tmp5 + th1
    _tmp19 = _tmp16*math.sin(_tmp18)
    _tmp20 = math.cos(_tmp15)
    _tmp21 = 1/b
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp16*l
    _tmp24 = _tmp22*_tmp23
    _tmp25 = _tmp20*_tmp24
    _tmp26 = _tmp19 + _tmp25
    _tmp27 = 4*_tmp21
    _tmp28 = math.cos(_tmp18)
    _tmp29 = _tmp24*_tmp28
    _tmp30 = _tmp27*_tmp6 + _tmp27*_tmp7 - _tmp29
    _tmp31 = _tmp17 + _tmp26 + _tmp30
    _tmp32 = (1/4)*r
    _tmp33 = _tmp32*theta_r_dot
    _tmp34 = -_tmp17
    _tmp35 = -_tmp19 + _tmp25
    _tmp36 = _tmp30 + _tmp34 + _tmp35
    _tmp37 = _tmp32*theta_l_dot
    _tmp38 = 2*th2
    _tmp39 = _tmp38 + 2*th3
    _tmp40 = I2_zz + _tmp0
    _tmp41 = (-I2_xx + _tmp40)*math.cos(_tmp39)
    _tmp42 = I1_zz + _tmp14
    _tmp43 = (-I1_xx + _tmp42)*math.cos(_tmp38)
    _tmp44 = I1_xz*math.sin(_tmp38)
    _tmp45 = I2_xz*math.sin(_tmp39)
    _tmp46 = _tmp3*math.cos(_tmp38 + th3)
    _tmp47 = I1_xx + I2_xx + 2*It_zz + _tmp40 + _tmp42
    _tmp48 = th1 - th2
    _tmp49 = _tmp2 + lc1*m1
    _tmp50 = _tmp49*math.sin(_tmp48)
    _tmp51 = -_tmp50
    _tmp52 = th1 + th2
    _tmp53 = _tmp49*math.sin(_tmp52)
    _tmp54 = math.cos(_tmp48)
    _tmp55 = _tmp49*l
    _tmp56 = _tmp22*_tmp55
    _tmp57 = _tmp54*_tmp56
    _tmp58 = _tmp53 + _tmp57
    _tmp59 = math.cos(_tmp52)
    _tmp60 = _tmp56*_tmp59
    _tmp61 = _tmp10*_tmp27 + _tmp27*_tmp9 - _tmp60
    _tmp62 = -_tmp53 + _tmp57
    _tmp63 = _tmp22*_tmp41 + _tmp22*_tmp43 + _tmp22*_tmp47 + _tmp27*_tmp4 + _tmp27*_tmp44 + _tmp27*_tmp45 + _tmp27*_tmp46 + _tmp29 + _tmp60
    _tmp64 = _tmp32*th1_dot
    _tmp65 = r**2
    _tmp66 = 1/b**2
    _tmp67 = 2*_tmp66
    _tmp68 = 4*_tmp66
    _tmp69 = _tmp68*l**2
    _tmp70 = _tmp55*_tmp68
    _tmp71 = _tmp23*_tmp68
    _tmp72 = I0_zz*_tmp68 + I1_xx*_tmp67 + I1_zz*_tmp67 + I2_xx*_tmp67 + I2_zz*_tmp67 + It_zz*_tmp68 + _tmp0*_tmp67 + _tmp12*_tmp67 + _tmp13*_tmp67 + _tmp20*_tmp71 + _tmp28*_tmp71 + _tmp4*_tmp68 + _tmp41*_tmp67 + _tmp43*_tmp67 + _tmp44*_tmp68 + _tmp45*_tmp68 + _tmp46*_tmp68 + _tmp54*_tmp70 + _tmp59*_tmp70 + _tmp69*m1 + _tmp69*m2 + _tmp69*mt
    _tmp73 = _tmp22*_tmp53
    _tmp74 = _tmp22*_tmp50
    _tmp75 = _tmp17*_tmp22
    _tmp76 = _tmp19*_tmp22
    _tmp77 = _tmp72 + m0 + m1 + m2 + mt
    _tmp78 = (1/8)*_tmp65
    _out = [(1/2)*_tmp1*th3_dot**2 - _tmp31*_tmp33*th3_dot - _tmp33*th2_dot*(_tmp31 + _tmp51 + _tmp58 + _tmp61) + _tmp36*_tmp37*th3_dot + _tmp37*th2_dot*(_tmp36 + _tmp50 + _tmp61 + _tmp62) - _tmp64*theta_l_dot*(_tmp26 + _tmp34 + _tmp50 + _tmp58 + _tmp63) + _tmp64*theta_r_dot*(_tmp17 + _tmp35 + _tmp51 + _tmp62 + _tmp63) - 1/4*_tmp65*theta_l_dot*theta_r_dot*(_tmp72 - m0 - m1 - m2 - mt) + _tmp78*theta_l_dot**2*(_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78*theta_r_dot**2*(-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) - _tmp8*th1_dot*th3_dot + (1/4)*th1_dot**2*(_tmp11 + _tmp41 + _tmp43 + 2*_tmp44 + 2*_tmp45 + 2*_tmp46 + _tmp47) - th1_dot*th2_dot*(_tmp10 + _tmp8 + _tmp9) + (1/2)*th2_dot**2*(I1_yy + _tmp1 + _tmp11 + _tmp14) + th2_dot*th3_dot*(_tmp1 + _tmp4), ]
    return _out


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _kinetic_energy_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _split(_p)
    # Intermediate terms (79)
    _tmp0 = lc2**2*m2
    _tmp1 = I2_yy + _tmp0
    _tmp2 = l1*m2
    _tmp3 = _tmp2*lc2
    _tmp4 = _tmp3*np.cos(th3)
    _tmp5 = th2 + th3
    _tmp6 = I2_xy*np.sin(_tmp5)
    _tmp7 = I2_yz*np.cos(_tmp5)
    _tmp8 = _tmp6 + _tmp7
    _tmp9 = I1_xy*np.sin(th2)
    _tmp10 = I1_yz*np.cos(th2)
    _tmp11 = 2*_tmp4
    _tmp12 = lc1**2*m1
    _tmp13 = l1**2*m2
    _tmp14 = _tmp12 + _tmp13
    _tmp15 = _tmp5 - th1
    _tmp16 = lc2*m2
    _tmp17 = _tmp16*np.sin(_tmp15)
    _tmp18 = _tmp5 + th1
    _tmp19 = _tmp16*np.sin(_tmp18)
    _tmp20 = np.cos(_tmp15)
    _tmp21 = 1/b
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp16*l
    _tmp24 = _tmp22*_tmp23
    _tmp25 = _tmp20*_tmp24
    _tmp26 = _tmp19 + _tmp25
    _tmp27 = 4*_tmp21
    _tmp28 = np.cos(_tmp18)
    _tmp29 = _tmp24*_tmp28
    _tmp30 = _tmp27*_tmp6 + _tmp27*_tmp7 - _tmp29
    _tmp31 = _tmp17 + _tmp26 + _tmp30
    _tmp32 = (1/4)*r
    _tmp33 = _tmp32*theta_r_dot
    _tmp34 = -_tmp17
    _tmp35 = -_tmp19 + _tmp25
    _tmp36 = _tmp30 + _tmp34 + _tmp35
    _tmp37 = _tmp32*theta_l_dot
    _tmp38 = 2*th2
    _tmp39 = _tmp38 + 2*th3
    _tmp40 = I2_zz + _tmp0
    _tmp41 = (-I2_xx + _tmp40)*np.cos(_tmp39)
    _tmp42 = I1_zz + _tmp14
    _tmp43 = (-I1_xx + _tmp42)*np.cos(_tmp38)
    _tmp44 = I1_xz*np.sin(_tmp38)
    _tmp45 = I2_xz*np.sin(_tmp39)
    _tmp46 = _tmp3*np.cos(_tmp38 + th3)
    _tmp47 = I1_xx + I2_xx + 2*It_zz + _tmp40 + _tmp42
    _tmp48 = th1 - th2
    _tmp49 = _tmp2 + lc1*m1
    _tmp50 = _tmp49*np.sin(_tmp48)
    _tmp51 = -_tmp50
    _tmp52 = th1 + th2
    _tmp53 = _tmp49*np.sin(_tmp52)
    _tmp54 = np.cos(_tmp48)
    _tmp55 = _tmp49*l
    _tmp56 = _tmp22*_tmp55
    _tmp57 = _tmp54*_tmp56
    _tmp58 = _tmp53 + _tmp57
    _tmp59 = np.cos(_tmp52)
    _tmp60 = _tmp56*_tmp59
    _tmp61 = _tmp10*_tmp27 + _tmp27*_tmp9 - _tmp60
    _tmp62 = -_tmp53 + _tmp57
    _tmp63 = _tmp22*_tmp41 + _tmp22*_tmp43 + _tmp22*_tmp47 + _tmp27*_tmp4 + _tmp27*_tmp44 + _tmp27*_tmp45 + _tmp27*_tmp46 + _tmp29 + _tmp60
    _tmp64 = _tmp32*th1_dot
    _tmp65 = r**2
    _tmp66 = 1/b**2
    _tmp67 = 2*_tmp66
    _tmp68 = 4*_tmp66
    _tmp69 = _tmp68*l**2
    _tmp70 = _tmp55*_tmp68
    _tmp71 = _tmp23*_tmp68
    _tmp72 = I0_zz*_tmp68 + I1_xx*_tmp67 + I1_zz*_tmp67 + I2_xx*_tmp67 + I2_zz*_tmp67 + It_zz*_tmp68 + _tmp0*_tmp67 + _tmp12*_tmp67 + _tmp13*_tmp67 + _tmp20*_tmp71 + _tmp28*_tmp71 + _tmp4*_tmp68 + _tmp41*_tmp67 + _tmp43*_tmp67 + _tmp44*_tmp68 + _tmp45*_tmp68 + _tmp46*_tmp68 + _tmp54*_tmp70 + _tmp59*_tmp70 + _tmp69*m1 + _tmp69*m2 + _tmp69*mt
    _tmp73 = _tmp22*_tmp53
    _tmp74 = _tmp22*_tmp50
    _tmp75 = _tmp17*_tmp22
    _tmp76 = _tmp19*_tmp22
    _tmp77 = _tmp72 + m0 + m1 + m2 + mt
    _tmp78 = (1/8)*_tmp65
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*_tmp1*th3_dot**2 - _tmp31*_tmp33*th3_dot - _tmp33*th2_dot*(_tmp31 + _tmp51 + _tmp58 + _tmp61) + _tmp36*_tmp37*th3_dot + _tmp37*th2_dot*(_tmp36 + _tmp50 + _tmp61 + _tmp62) - _tmp64*theta_l_dot*(_tmp26 + _tmp34 + _tmp50 + _tmp58 + _tmp63) + _tmp64*theta_r_dot*(_tmp17 + _tmp35 + _tmp51 + _tmp62 + _tmp63) - 1/4*_tmp65*theta_l_dot*theta_r_dot*(_tmp72 - m0 - m1 - m2 - mt) + _tmp78*theta_l_dot**2*(_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78*theta_r_dot**2*(-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) - _tmp8*th1_dot*th3_dot + (1/4)*th1_dot**2*(_tmp11 + _tmp41 + _tmp43 + 2*_tmp44 + 2*_tmp45 + 2*_tmp46 + _tmp47) - th1_dot*th2_dot*(_tmp10 + _tmp8 + _tmp9) + (1/2)*th2_dot**2*(I1_yy + _tmp1 + _tmp11 + _tmp14) + th2_dot*th3_dot*(_tmp1 + _tmp4)
    # Total ops: 266
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp6
    _tmp10 = _tmp5*theta_l_dot
    _tmp11 = th1 + th2
    _tmp12 = math.sin(_tmp11)
    _tmp13 = l1*m2
    _tmp14 = lc1*m1
    _tmp15 = _tmp13 + _tmp14
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp12*_tmp16
    _tmp18 = r**2
    _tmp19 = (1/2)*_tmp18
    _tmp20 = _tmp17*_tmp19
    _tmp21 = th1 - th2
    _tmp22 = math.sin(_tmp21)
    _tmp23 = _tmp16*_tmp22
    _tmp24 = _tmp19*_tmp23
    _tmp25 = _tmp11 + th3
    _tmp26 = math.sin(_tmp25)
    _tmp27 = lc2*m2
    _tmp28 = _tmp27*_tmp4
    _tmp29 = _tmp19*_tmp28
    _tmp30 = _tmp26*_tmp29
    _tmp31 = th2 + th3
    _tmp32 = _tmp31 - th1
    _tmp33 = math.sin(_tmp32)
    _tmp34 = _tmp29*_tmp33
    _tmp35 = (1/4)*m2
    _tmp36 = 1/b**2
    _tmp37 = (1/2)*I1_xx
    _tmp38 = (1/2)*I1_zz
    _tmp39 = (1/2)*I2_xx
    _tmp40 = (1/2)*I2_zz
    _tmp41 = _tmp36*l**2
    _tmp42 = lc1**2*m1
    _tmp43 = (1/2)*_tmp42
    _tmp44 = l1**2*m2
    _tmp45 = (1/2)*_tmp44
    _tmp46 = lc2**2*m2
    _tmp47 = (1/2)*_tmp46
    _tmp48 = I0_zz*_tmp36 + It_zz*_tmp36 + _tmp36*_tmp37 + _tmp36*_tmp38 + _tmp36*_tmp39 + _tmp36*_tmp40 + _tmp36*_tmp43 + _tmp36*_tmp45 + _tmp36*_tmp47 + _tmp41*m1 + _tmp41*m2 + _tmp41*mt
    _tmp49 = -I2_xx + I2_zz + _tmp46
    _tmp50 = 2*th2
    _tmp51 = _tmp50 + 2*th3
    _tmp52 = math.cos(_tmp51)
    _tmp53 = (1/2)*_tmp49*_tmp52
    _tmp54 = _tmp18*_tmp36
    _tmp55 = _tmp42 + _tmp44
    _tmp56 = -I1_xx + I1_zz + _tmp55
    _tmp57 = math.cos(_tmp50)
    _tmp58 = (1/2)*_tmp56*_tmp57
    _tmp59 = math.sin(_tmp50)
    _tmp60 = I1_xz*_tmp59
    _tmp61 = math.sin(_tmp51)
    _tmp62 = I2_xz*_tmp61
    _tmp63 = _tmp15*math.cos(_tmp11)
    _tmp64 = _tmp54*l
    _tmp65 = _tmp15*math.cos(_tmp21)
    _tmp66 = _tmp27*math.cos(_tmp25)
    _tmp67 = _tmp27*math.cos(_tmp32)
    _tmp68 = math.cos(th3)
    _tmp69 = _tmp13*lc2
    _tmp70 = _tmp68*_tmp69
    _tmp71 = _tmp50 + th3
    _tmp72 = _tmp69*math.cos(_tmp71)
    _tmp73 = _tmp54*_tmp60 + _tmp54*_tmp62 + _tmp54*_tmp70 + _tmp54*_tmp72 + _tmp63*_tmp64 + _tmp64*_tmp65 + _tmp64*_tmp66 + _tmp64*_tmp67
    _tmp74 = _tmp18*(_tmp35 + _tmp48 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp53*_tmp54 + _tmp54*_tmp58 + _tmp73
    _tmp75 = -_tmp49
    _tmp76 = -_tmp56
    _tmp77 = (1/2)*_tmp18*_tmp36*_tmp52*_tmp75 + (1/2)*_tmp18*_tmp36*_tmp57*_tmp76 + _tmp18*(-_tmp48 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp73
    _tmp78 = _tmp35*lc2*r
    _tmp79 = _tmp26*_tmp78
    _tmp80 = (1/4)*r
    _tmp81 = _tmp15*_tmp80
    _tmp82 = _tmp12*_tmp81
    _tmp83 = _tmp33*_tmp78
    _tmp84 = _tmp1*_tmp4
    _tmp85 = _tmp84*l
    _tmp86 = _tmp67*_tmp85
    _tmp87 = -_tmp83 + _tmp86
    _tmp88 = _tmp22*_tmp81
    _tmp89 = _tmp65*_tmp85
    _tmp90 = _tmp88 + _tmp89
    _tmp91 = It_zz + _tmp37 + _tmp38 + _tmp39 + _tmp40 + _tmp43 + _tmp45 + _tmp47
    _tmp92 = _tmp63*_tmp85
    _tmp93 = _tmp66*_tmp85
    _tmp94 = _tmp5*_tmp60 + _tmp5*_tmp62 + _tmp5*_tmp70 + _tmp5*_tmp72 + _tmp5*_tmp91 + _tmp92 + _tmp93
    _tmp95 = (1/2)*_tmp4*_tmp52*_tmp75*r + (1/2)*_tmp4*_tmp57*_tmp76*r - _tmp79 - _tmp82 - _tmp87 - _tmp90 - _tmp94
    _tmp96 = -_tmp82
    _tmp97 = -_tmp79
    _tmp98 = math.sin(_tmp31)
    _tmp99 = I2_xy*_tmp98
    _tmp100 = math.cos(_tmp31)
    _tmp101 = I2_yz*_tmp100
    _tmp102 = _tmp101*_tmp5 + _tmp5*_tmp99 - _tmp93
    _tmp103 = _tmp102 + _tmp87 + _tmp97
    _tmp104 = math.sin(th2)
    _tmp105 = I1_xy*_tmp104
    _tmp106 = math.cos(th2)
    _tmp107 = I1_yz*_tmp106
    _tmp108 = _tmp105*_tmp5 + _tmp107*_tmp5 - _tmp92
    _tmp109 = _tmp103 + _tmp108 + _tmp90 + _tmp96
    _tmp110 = _tmp83 + _tmp86
    _tmp111 = -_tmp88 + _tmp89
    _tmp112 = _tmp110 + _tmp111 + _tmp49*_tmp52*_tmp84 + _tmp56*_tmp57*_tmp84 + _tmp94 + _tmp96 + _tmp97
    _tmp113 = _tmp102 + _tmp110 + _tmp79
    _tmp114 = -_tmp108 - _tmp111 - _tmp113 - _tmp82
    _tmp115 = -_tmp113
    _tmp116 = _tmp101 + _tmp99
    _tmp117 = -_tmp105 - _tmp107 - _tmp116
    _tmp118 = -_tmp116
    _tmp119 = I2_yy + _tmp46
    _tmp120 = _tmp119 + _tmp70
    _tmp121 = 2*l
    _tmp122 = _tmp66 + _tmp67
    _tmp123 = _tmp122 + _tmp63 + _tmp65
    _tmp124 = _tmp121*(m1 + m2 + mt) + _tmp123
    _tmp125 = -2*_tmp124*_tmp18*_tmp36*theta_l_dot*theta_r_dot
    _tmp126 = theta_r_dot**2
    _tmp127 = 2*_tmp124*_tmp54
    _tmp128 = th3_dot**2
    _tmp129 = I2_xy*_tmp100
    _tmp130 = 4*_tmp4
    _tmp131 = _tmp129*_tmp130
    _tmp132 = I2_yz*_tmp130*_tmp98
    _tmp133 = _tmp121*_tmp28
    _tmp134 = _tmp133*_tmp26
    _tmp135 = _tmp133*_tmp33
    _tmp136 = -_tmp134 + _tmp135
    _tmp137 = -_tmp131 + _tmp132 + _tmp136
    _tmp138 = _tmp122 + _tmp137
    _tmp139 = 2*th2_dot
    _tmp140 = _tmp139*th3_dot
    _tmp141 = th1_dot**2
    _tmp142 = _tmp121*_tmp17
    _tmp143 = _tmp121*_tmp23
    _tmp144 = -_tmp143
    _tmp145 = _tmp123 - _tmp142 + _tmp144
    _tmp146 = _tmp136 + _tmp145
    _tmp147 = 2*_tmp4
    _tmp148 = math.sin(th3)
    _tmp149 = _tmp148*_tmp69
    _tmp150 = _tmp69*math.sin(_tmp71)
    _tmp151 = I2_xz*_tmp52
    _tmp152 = _tmp49*_tmp61
    _tmp153 = -_tmp130*_tmp151 + _tmp134 + _tmp135 + _tmp147*_tmp152
    _tmp154 = _tmp147*_tmp149 + _tmp147*_tmp150 + _tmp153
    _tmp155 = -_tmp66 + _tmp67
    _tmp156 = _tmp154 + _tmp155
    _tmp157 = _tmp5*theta_r_dot
    _tmp158 = 2*_tmp157
    _tmp159 = th2_dot**2
    _tmp160 = I1_xy*_tmp106
    _tmp161 = _tmp130*_tmp160
    _tmp162 = I1_yz*_tmp104*_tmp130
    _tmp163 = I1_xz*_tmp57
    _tmp164 = _tmp56*_tmp59
    _tmp165 = _tmp130*_tmp150 - _tmp130*_tmp163 + _tmp142 + _tmp144 + _tmp147*_tmp164 + _tmp153
    _tmp166 = _tmp155 + _tmp165 - _tmp63 + _tmp65
    _tmp167 = theta_l_dot**2
    _tmp168 = _tmp134 - _tmp135
    _tmp169 = _tmp131 - _tmp132 + _tmp168
    _tmp170 = _tmp122 + _tmp169
    _tmp171 = _tmp123 + _tmp142 + _tmp143
    _tmp172 = _tmp168 + _tmp171
    _tmp173 = _tmp66 - _tmp67
    _tmp174 = _tmp154 + _tmp173
    _tmp175 = th1_dot*th3_dot
    _tmp176 = _tmp165 + _tmp173 + _tmp63 - _tmp65
    _tmp177 = th1_dot*th2_dot
    _tmp178 = -I2_yz*_tmp98 + _tmp129
    _tmp179 = -_tmp178
    _tmp180 = _tmp54*theta_l_dot*theta_r_dot
    _tmp181 = -2*_tmp151 + _tmp152
    _tmp182 = _tmp149 + _tmp150 + _tmp181
    _tmp183 = _tmp182*th3_dot
    _tmp184 = 2*_tmp150 - 2*_tmp163 + _tmp164 + _tmp181
    _tmp185 = _tmp184*th2_dot
    _tmp186 = (1/4)*_tmp18*_tmp4
    _tmp187 = _tmp167*_tmp186
    _tmp188 = _tmp126*_tmp186
    _tmp189 = _tmp100*_tmp27*g
    _tmp190 = (1/2)*_tmp141
    _tmp191 = _tmp184*th1_dot
    _tmp192 = _tmp15*l
    _tmp193 = _tmp27*l
    _tmp194 = _tmp193*_tmp26 + _tmp193*_tmp33
    _tmp195 = _tmp182*th1_dot
    _qdot = [theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7), theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9), -_tmp10 + _tmp4*r*theta_r_dot, th1_dot, th2_dot, th3_dot, ]
    _Mr = [[_tmp20 + _tmp24 + _tmp30 - _tmp34 + _tmp74, _tmp77, _tmp95, _tmp109, _tmp103, ], [_tmp77, -_tmp20 - _tmp24 - _tmp30 + _tmp34 + _tmp74, _tmp112, _tmp114, _tmp115, ], [_tmp95, _tmp112, _tmp53 + _tmp58 + _tmp60 + _tmp62 + _tmp70 + _tmp72 + _tmp91, _tmp117, _tmp118, ], [_tmp109, _tmp114, _tmp117, I1_yy + _tmp119 + _tmp55 + 2*_tmp70, _tmp120, ], [_tmp103, _tmp115, _tmp118, _tmp120, _tmp119, ], ]
    _Vr = [_tmp80*(-_tmp10*_tmp139*_tmp166 - 2*_tmp10*_tmp156*th3_dot - _tmp125 - _tmp126*_tmp127 - _tmp128*_tmp138 - _tmp138*_tmp140 - _tmp141*_tmp146 - _tmp146*_tmp158*th1_dot + 2*_tmp146*_tmp4*r*th1_dot*theta_l_dot + 2*_tmp156*_tmp4*r*th3_dot*theta_r_dot + 2*_tmp156*th1_dot*th3_dot - _tmp159*(_tmp137 + _tmp145 - _tmp161 + _tmp162) + 2*_tmp166*_tmp4*r*th2_dot*theta_r_dot + 2*_tmp166*th1_dot*th2_dot), _tmp80*(-_tmp125 - _tmp127*_tmp167 - _tmp128*_tmp170 - _tmp139*_tmp157*_tmp176 - _tmp140*_tmp170 - _tmp141*_tmp172 - _tmp158*_tmp172*th1_dot - _tmp158*_tmp174*th3_dot - _tmp159*(_tmp161 - _tmp162 + _tmp169 + _tmp171) + 2*_tmp172*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp174*_tmp175 + 2*_tmp174*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp176*_tmp177 + 2*_tmp176*_tmp4*r*th2_dot*theta_l_dot), _tmp10*_tmp183 + _tmp10*_tmp185 + _tmp121*_tmp180*(_tmp104*_tmp148*lc2*m2 - _tmp106*_tmp13 - _tmp106*_tmp14 - _tmp106*_tmp27*_tmp68)*math.sin(th1) + _tmp128*_tmp179 + _tmp140*_tmp179 - _tmp146*_tmp187 - _tmp157*_tmp183 - _tmp157*_tmp185 + _tmp159*(I1_yz*_tmp104 - _tmp160 - _tmp178) + _tmp172*_tmp188 - _tmp175*_tmp182 - _tmp177*_tmp184, -_tmp10*_tmp191 + _tmp106*_tmp15*g - _tmp128*_tmp149 - _tmp140*_tmp149 + _tmp157*_tmp191 + _tmp166*_tmp187 + _tmp176*_tmp188 - _tmp180*(_tmp12*_tmp192 + _tmp184 - _tmp192*_tmp22 + _tmp194) + _tmp184*_tmp190 + _tmp189, -_tmp10*_tmp195 + _tmp149*_tmp159 + _tmp156*_tmp187 + _tmp157*_tmp195 + _tmp174*_tmp188 - _tmp180*(_tmp182 + _tmp194) + _tmp182*_tmp190 + _tmp189, ]
    _rhs = _sub(_tau, _Vr)
    _a0_0 = _Mr[0][0]
    _a0_1 = _Mr[0][1]
    _a0_2 = _Mr[0][2]
    _a0_3 = _Mr[0][3]
    _a0_4 = _Mr[0][4]
    _b0_0 = _rhs[0]
    _a1_0 = _Mr[1][0]
    _a1_1 = _Mr[1][1]
    _a1_2 = _Mr[1][2]
    _a1_3 = _Mr[1][3]
    _a1_4 = _Mr[1][4]
    _b1_0 = _rhs[1]
    _a2_0 = _Mr[2][0]
    _a2_1 = _Mr[2][1]
    _a2_2 = _Mr[2][2]
    _a2_3 = _Mr[2][3]
    _a2_4 = _Mr[2][4]
    _b2_0 = _rhs[2]
    _a3_0 = _Mr[3][0]
    _a3_1 = _Mr[3][1]
    _a3_2 = _Mr[3][2]
    _a3_3 = _Mr[3][3]
    _a3_4 = _Mr[3][4]
    _b3_0 = _rhs[3]
    _a4_0 = _Mr[4][0]
    _a4_1 = _Mr[4][1]
    _a4_2 = _Mr[4][2]
    _a4_3 = _Mr[4][3]
    _a4_4 = _Mr[4][4]
    _b4_0 = _rhs[4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a1_1*_a1_2
    _s128 = _a1_3*_a2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _a1_1*_a2_2
    _s132 = _a2_1*_a2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _a1_1*_a4_2
    _s136 = _a2_1*_a4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _a0_2*_a1_1
    _s139 = _a0_3*_a2_1 + _s138
    _s140 = _a2_3 + _a4_4
    _s141 = -_s140
    _s142 = _a1_3*_a2_2
    _s143 = _a1_4*_a4_2
    _s144 = _s142 + _s143
    _s145 = _a2_4*_a4_3
    _s146 = -_a2_3*_a4_4 + _s145
    _s147 = -_a1_2*_s141 - _s144 - _s146
    _s148 = _a2_2*_a2_3
    _s149 = _a2_2*_a4_3
    _s150 = _a2_3*_a4_4 - _s145
    _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144
    _s152 = -_a1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _a1_1*_a3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _a1_3*_a3_2 + _s143
    _s158 = -_a1_2*_s22 - _s157 - _s27
    _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22
    _s160 = -_a1_2 - _s21
    _s161 = _a1_4*_a3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _a2_4*_a3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _a3_1*_a3_4
    _s168 = _a2_1*_a3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _a2_3 + _a3_4
    _s171 = -_s170
    _s172 = _a1_4*_a3_2 + _s142
    _s173 = _a2_4*_a3_3
    _s174 = -_a2_3*_a3_4 + _s173
    _s175 = -_a1_2*_s171 - _s172 - _s174
    _s176 = _a2_4*_a3_2
    _s177 = _a2_2*_a3_3
    _s178 = _a2_3*_a3_4 - _s173
    _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172
    _s180 = -_a1_2 - _s170
    _s181 = _a1_0*_a1_2
    _s182 = _s181 + _s20
    _s183 = _a1_0*_a3_2
    _s184 = _s183 + _s8
    _s185 = _a1_0*_a4_2
    _s186 = _s12 + _s185
    _s187 = _a0_2*_a1_0
    _s188 = _a0_3*_a3_0
    _s189 = _a0_4*_a4_0
    _s190 = _s188 + _s189
    _s191 = _a1_4*_a3_0
    _s192 = _a1_3*_a2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _a2_4*_a3_0
    _s196 = _a2_0*_a2_3
    _s197 = _a1_0*_a2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _a3_0*_a3_4
    _s200 = _a2_0*_a3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = _a0_4*_a3_0
    _s203 = _a0_3*_a2_0
    _s204 = _s187 + _s203
    _s205 = _a0_2*_a2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _a2_0*_a4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _a0_1*_a2_0
    _s211 = _a1_0*_a1_1
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _a1_0*_a2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _a1_0*_a4_1
    _s218 = _s208 + _s217
    _s219 = _a0_1*_a1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _a1_0*_a3_1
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
    _s234 = _a0_2*_a3_0
    _s235 = _s189 + _s234
    _s236 = _a1_2*_a3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _a2_2 + _a3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _a2_2 + _a4_4
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _a0_3*_a4_0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _a2_2 + _a4_3
    _s261 = -_s260
    _s262 = _a2_3*_a4_2
    _s263 = _a1_3*_a4_1
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _a2_2 + _a3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _etad = [_inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169))), _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201))), _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174))), _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247))), _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274))), ]
    _out = _qdot + _etad
    return _out


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 11).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _tau = np.asarray(tau, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _tau.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _tau, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _split(_p)
    # Intermediate terms (196)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp6
    _tmp10 = _tmp5*theta_l_dot
    _tmp11 = th1 + th2
    _tmp12 = np.sin(_tmp11)
    _tmp13 = l1*m2
    _tmp14 = lc1*m1
    _tmp15 = _tmp13 + _tmp14
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp12*_tmp16
    _tmp18 = r**2
    _tmp19 = (1/2)*_tmp18
    _tmp20 = _tmp17*_tmp19
    _tmp21 = th1 - th2
    _tmp22 = np.sin(_tmp21)
    _tmp23 = _tmp16*_tmp22
    _tmp24 = _tmp19*_tmp23
    _tmp25 = _tmp11 + th3
    _tmp26 = np.sin(_tmp25)
    _tmp27 = lc2*m2
    _tmp28 = _tmp27*_tmp4
    _tmp29 = _tmp19*_tmp28
    _tmp30 = _tmp26*_tmp29
    _tmp31 = th2 + th3
    _tmp32 = _tmp31 - th1
    _tmp33 = np.sin(_tmp32)
    _tmp34 = _tmp29*_tmp33
    _tmp35 = (1/4)*m2
    _tmp36 = 1/b**2
    _tmp37 = (1/2)*I1_xx
    _tmp38 = (1/2)*I1_zz
    _tmp39 = (1/2)*I2_xx
    _tmp40 = (1/2)*I2_zz
    _tmp41 = _tmp36*l**2
    _tmp42 = lc1**2*m1
    _tmp43 = (1/2)*_tmp42
    _tmp44 = l1**2*m2
    _tmp45 = (1/2)*_tmp44
    _tmp46 = lc2**2*m2
    _tmp47 = (1/2)*_tmp46
    _tmp48 = I0_zz*_tmp36 + It_zz*_tmp36 + _tmp36*_tmp37 + _tmp36*_tmp38 + _tmp36*_tmp39 + _tmp36*_tmp40 + _tmp36*_tmp43 + _tmp36*_tmp45 + _tmp36*_tmp47 + _tmp41*m1 + _tmp41*m2 + _tmp41*mt
    _tmp49 = -I2_xx + I2_zz + _tmp46
    _tmp50 = 2*th2
    _tmp51 = _tmp50 + 2*th3
    _tmp52 = np.cos(_tmp51)
    _tmp53 = (1/2)*_tmp49*_tmp52
    _tmp54 = _tmp18*_tmp36
    _tmp55 = _tmp42 + _tmp44
    _tmp56 = -I1_xx + I1_zz + _tmp55
    _tmp57 = np.cos(_tmp50)
    _tmp58 = (1/2)*_tmp56*_tmp57
    _tmp59 = np.sin(_tmp50)
    _tmp60 = I1_xz*_tmp59
    _tmp61 = np.sin(_tmp51)
    _tmp62 = I2_xz*_tmp61
    _tmp63 = _tmp15*np.cos(_tmp11)
    _tmp64 = _tmp54*l
    _tmp65 = _tmp15*np.cos(_tmp21)
    _tmp66 = _tmp27*np.cos(_tmp25)
    _tmp67 = _tmp27*np.cos(_tmp32)
    _tmp68 = np.cos(th3)
    _tmp69 = _tmp13*lc2
    _tmp70 = _tmp68*_tmp69
    _tmp71 = _tmp50 + th3
    _tmp72 = _tmp69*np.cos(_tmp71)
    _tmp73 = _tmp54*_tmp60 + _tmp54*_tmp62 + _tmp54*_tmp70 + _tmp54*_tmp72 + _tmp63*_tmp64 + _tmp64*_tmp65 + _tmp64*_tmp66 + _tmp64*_tmp67
    _tmp74 = _tmp18*(_tmp35 + _tmp48 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp53*_tmp54 + _tmp54*_tmp58 + _tmp73
    _tmp75 = -_tmp49
    _tmp76 = -_tmp56
    _tmp77 = (1/2)*_tmp18*_tmp36*_tmp52*_tmp75 + (1/2)*_tmp18*_tmp36*_tmp57*_tmp76 + _tmp18*(-_tmp48 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp73
    _tmp78 = _tmp35*lc2*r
    _tmp79 = _tmp26*_tmp78
    _tmp80 = (1/4)*r
    _tmp81 = _tmp15*_tmp80
    _tmp82 = _tmp12*_tmp81
    _tmp83 = _tmp33*_tmp78
    _tmp84 = _tmp1*_tmp4
    _tmp85 = _tmp84*l
    _tmp86 = _tmp67*_tmp85
    _tmp87 = -_tmp83 + _tmp86
    _tmp88 = _tmp22*_tmp81
    _tmp89 = _tmp65*_tmp85
    _tmp90 = _tmp88 + _tmp89
    _tmp91 = It_zz + _tmp37 + _tmp38 + _tmp39 + _tmp40 + _tmp43 + _tmp45 + _tmp47
    _tmp92 = _tmp63*_tmp85
    _tmp93 = _tmp66*_tmp85
    _tmp94 = _tmp5*_tmp60 + _tmp5*_tmp62 + _tmp5*_tmp70 + _tmp5*_tmp72 + _tmp5*_tmp91 + _tmp92 + _tmp93
    _tmp95 = (1/2)*_tmp4*_tmp52*_tmp75*r + (1/2)*_tmp4*_tmp57*_tmp76*r - _tmp79 - _tmp82 - _tmp87 - _tmp90 - _tmp94
    _tmp96 = -_tmp82
    _tmp97 = -_tmp79
    _tmp98 = np.sin(_tmp31)
    _tmp99 = I2_xy*_tmp98
    _tmp100 = np.cos(_tmp31)
    _tmp101 = I2_yz*_tmp100
    _tmp102 = _tmp101*_tmp5 + _tmp5*_tmp99 - _tmp93
    _tmp103 = _tmp102 + _tmp87 + _tmp97
    _tmp104 = np.sin(th2)
    _tmp105 = I1_xy*_tmp104
    _tmp106 = np.cos(th2)
    _tmp107 = I1_yz*_tmp106
    _tmp108 = _tmp105*_tmp5 + _tmp107*_tmp5 - _tmp92
    _tmp109 = _tmp103 + _tmp108 + _tmp90 + _tmp96
    _tmp110 = _tmp83 + _tmp86
    _tmp111 = -_tmp88 + _tmp89
    _tmp112 = _tmp110 + _tmp111 + _tmp49*_tmp52*_tmp84 + _tmp56*_tmp57*_tmp84 + _tmp94 + _tmp96 + _tmp97
    _tmp113 = _tmp102 + _tmp110 + _tmp79
    _tmp114 = -_tmp108 - _tmp111 - _tmp113 - _tmp82
    _tmp115 = -_tmp113
    _tmp116 = _tmp101 + _tmp99
    _tmp117 = -_tmp105 - _tmp107 - _tmp116
    _tmp118 = -_tmp116
    _tmp119 = I2_yy + _tmp46
    _tmp120 = _tmp119 + _tmp70
    _tmp121 = 2*l
    _tmp122 = _tmp66 + _tmp67
    _tmp123 = _tmp122 + _tmp63 + _tmp65
    _tmp124 = _tmp121*(m1 + m2 + mt) + _tmp123
    _tmp125 = -2*_tmp124*_tmp18*_tmp36*theta_l_dot*theta_r_dot
    _tmp126 = theta_r_dot**2
    _tmp127 = 2*_tmp124*_tmp54
    _tmp128 = th3_dot**2
    _tmp129 = I2_xy*_tmp100
    _tmp130 = 4*_tmp4
    _tmp131 = _tmp129*_tmp130
    _tmp132 = I2_yz*_tmp130*_tmp98
    _tmp133 = _tmp121*_tmp28
    _tmp134 = _tmp133*_tmp26
    _tmp135 = _tmp133*_tmp33
    _tmp136 = -_tmp134 + _tmp135
    _tmp137 = -_tmp131 + _tmp132 + _tmp136
    _tmp138 = _tmp122 + _tmp137
    _tmp139 = 2*th2_dot
    _tmp140 = _tmp139*th3_dot
    _tmp141 = th1_dot**2
    _tmp142 = _tmp121*_tmp17
    _tmp143 = _tmp121*_tmp23
    _tmp144 = -_tmp143
    _tmp145 = _tmp123 - _tmp142 + _tmp144
    _tmp146 = _tmp136 + _tmp145
    _tmp147 = 2*_tmp4
    _tmp148 = np.sin(th3)
    _tmp149 = _tmp148*_tmp69
    _tmp150 = _tmp69*np.sin(_tmp71)
    _tmp151 = I2_xz*_tmp52
    _tmp152 = _tmp49*_tmp61
    _tmp153 = -_tmp130*_tmp151 + _tmp134 + _tmp135 + _tmp147*_tmp152
    _tmp154 = _tmp147*_tmp149 + _tmp147*_tmp150 + _tmp153
    _tmp155 = -_tmp66 + _tmp67
    _tmp156 = _tmp154 + _tmp155
    _tmp157 = _tmp5*theta_r_dot
    _tmp158 = 2*_tmp157
    _tmp159 = th2_dot**2
    _tmp160 = I1_xy*_tmp106
    _tmp161 = _tmp130*_tmp160
    _tmp162 = I1_yz*_tmp104*_tmp130
    _tmp163 = I1_xz*_tmp57
    _tmp164 = _tmp56*_tmp59
    _tmp165 = _tmp130*_tmp150 - _tmp130*_tmp163 + _tmp142 + _tmp144 + _tmp147*_tmp164 + _tmp153
    _tmp166 = _tmp155 + _tmp165 - _tmp63 + _tmp65
    _tmp167 = theta_l_dot**2
    _tmp168 = _tmp134 - _tmp135
    _tmp169 = _tmp131 - _tmp132 + _tmp168
    _tmp170 = _tmp122 + _tmp169
    _tmp171 = _tmp123 + _tmp142 + _tmp143
    _tmp172 = _tmp168 + _tmp171
    _tmp173 = _tmp66 - _tmp67
    _tmp174 = _tmp154 + _tmp173
    _tmp175 = th1_dot*th3_dot
    _tmp176 = _tmp165 + _tmp173 + _tmp63 - _tmp65
    _tmp177 = th1_dot*th2_dot
    _tmp178 = -I2_yz*_tmp98 + _tmp129
    _tmp179 = -_tmp178
    _tmp180 = _tmp54*theta_l_dot*theta_r_dot
    _tmp181 = -2*_tmp151 + _tmp152
    _tmp182 = _tmp149 + _tmp150 + _tmp181
    _tmp183 = _tmp182*th3_dot
    _tmp184 = 2*_tmp150 - 2*_tmp163 + _tmp164 + _tmp181
    _tmp185 = _tmp184*th2_dot
    _tmp186 = (1/4)*_tmp18*_tmp4
    _tmp187 = _tmp167*_tmp186
    _tmp188 = _tmp126*_tmp186
    _tmp189 = _tmp100*_tmp27*g
    _tmp190 = (1/2)*_tmp141
    _tmp191 = _tmp184*th1_dot
    _tmp192 = _tmp15*l
    _tmp193 = _tmp27*l
    _tmp194 = _tmp193*_tmp26 + _tmp193*_tmp33
    _tmp195 = _tmp182*th1_dot
    # Outputs
    _qdot = np.zeros(_batch + (6,))
    _qdot[..., 0] = theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7)
    _qdot[..., 1] = theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9)
    _qdot[..., 2] = -_tmp10 + _tmp4*r*theta_r_dot
    _qdot[..., 3] = th1_dot
    _qdot[..., 4] = th2_dot
    _qdot[..., 5] = th3_dot
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp20 + _tmp24 + _tmp30 - _tmp34 + _tmp74
    _Mr[..., 0, 1] = _tmp77
    _Mr[..., 0, 2] = _tmp95
    _Mr[..., 0, 3] = _tmp109
    _Mr[..., 0, 4] = _tmp103
    _Mr[..., 1, 0] = _tmp77
    _Mr[..., 1, 1] = -_tmp20 - _tmp24 - _tmp30 + _tmp34 + _tmp74
    _Mr[..., 1, 2] = _tmp112
    _Mr[..., 1, 3] = _tmp114
    _Mr[..., 1, 4] = _tmp115
    _Mr[..., 2, 0] = _tmp95
    _Mr[..., 2, 1] = _tmp112
    _Mr[..., 2, 2] = _tmp53 + _tmp58 + _tmp60 + _tmp62 + _tmp70 + _tmp72 + _tmp91
    _Mr[..., 2, 3] = _tmp117
    _Mr[..., 2, 4] = _tmp118
    _Mr[..., 3, 0] = _tmp109
    _Mr[..., 3, 1] = _tmp114
    _Mr[..., 3, 2] = _tmp117
    _Mr[..., 3, 3] = I1_yy + _tmp119 + _tmp55 + 2*_tmp70
    _Mr[..., 3, 4] = _tmp120
    _Mr[..., 4, 0] = _tmp103
    _Mr[..., 4, 1] = _tmp115
    _Mr[..., 4, 2] = _tmp118
    _Mr[..., 4, 3] = _tmp120
    _Mr[..., 4, 4] = _tmp119
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = _tmp80*(-_tmp10*_tmp139*_tmp166 - 2*_tmp10*_tmp156*th3_dot - _tmp125 - _tmp126*_tmp127 - _tmp128*_tmp138 - _tmp138*_tmp140 - _tmp141*_tmp146 - _tmp146*_tmp158*th1_dot + 2*_tmp146*_tmp4*r*th1_dot*theta_l_dot + 2*_tmp156*_tmp4*r*th3_dot*theta_r_dot + 2*_tmp156*th1_dot*th3_dot - _tmp159*(_tmp137 + _tmp145 - _tmp161 + _tmp162) + 2*_tmp166*_tmp4*r*th2_dot*theta_r_dot + 2*_tmp166*th1_dot*th2_dot)
    _Vr[..., 1] = _tmp80*(-_tmp125 - _tmp127*_tmp167 - _tmp128*_tmp170 - _tmp139*_tmp157*_tmp176 - _tmp140*_tmp170 - _tmp141*_tmp172 - _tmp158*_tmp172*th1_dot - _tmp158*_tmp174*th3_dot - _tmp159*(_tmp161 - _tmp162 + _tmp169 + _tmp171) + 2*_tmp172*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp174*_tmp175 + 2*_tmp174*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp176*_tmp177 + 2*_tmp176*_tmp4*r*th2_dot*theta_l_dot)
    _Vr[..., 2] = _tmp10*_tmp183 + _tmp10*_tmp185 + _tmp121*_tmp180*(_tmp104*_tmp148*lc2*m2 - _tmp106*_tmp13 - _tmp106*_tmp14 - _tmp106*_tmp27*_tmp68)*np.sin(th1) + _tmp128*_tmp179 + _tmp140*_tmp179 - _tmp146*_tmp187 - _tmp157*_tmp183 - _tmp157*_tmp185 + _tmp159*(I1_yz*_tmp104 - _tmp160 - _tmp178) + _tmp172*_tmp188 - _tmp175*_tmp182 - _tmp177*_tmp184
    _Vr[..., 3] = -_tmp10*_tmp191 + _tmp106*_tmp15*g - _tmp128*_tmp149 - _tmp140*_tmp149 + _tmp157*_tmp191 + _tmp166*_tmp187 + _tmp176*_tmp188 - _tmp180*(_tmp12*_tmp192 + _tmp184 - _tmp192*_tmp22 + _tmp194) + _tmp184*_tmp190 + _tmp189
    _Vr[..., 4] = -_tmp10*_tmp195 + _tmp149*_tmp159 + _tmp156*_tmp187 + _tmp157*_tmp195 + _tmp174*_tmp188 - _tmp180*(_tmp182 + _tmp194) + _tmp182*_tmp190 + _tmp189
    _rhs = _tau - _Vr
    # _etad = _Mr^-1 _rhs (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_Mr.reshape(_batch + (25,)))
    _b0_0, _b1_0, _b2_0, _b3_0, _b4_0, = _split(_rhs.reshape(_batch + (5,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a1_1*_a1_2
    _s128 = _a1_3*_a2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _a1_1*_a2_2
    _s132 = _a2_1*_a2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _a1_1*_a4_2
    _s136 = _a2_1*_a4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _a0_2*_a1_1
    _s139 = _a0_3*_a2_1 + _s138
    _s140 = _a2_3 + _a4_4
    _s141 = -_s140
    _s142 = _a1_3*_a2_2
    _s143 = _a1_4*_a4_2
    _s144 = _s142 + _s143
    _s145 = _a2_4*_a4_3
    _s146 = -_a2_3*_a4_4 + _s145
    _s147 = -_a1_2*_s141 - _s144 - _s146
    _s148 = _a2_2*_a2_3
    _s149 = _a2_2*_a4_3
    _s150 = _a2_3*_a4_4 - _s145
    _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144
    _s152 = -_a1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _a1_1*_a3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _a1_3*_a3_2 + _s143
    _s158 = -_a1_2*_s22 - _s157 - _s27
    _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22
    _s160 = -_a1_2 - _s21
    _s161 = _a1_4*_a3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _a2_4*_a3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _a3_1*_a3_4
    _s168 = _a2_1*_a3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _a2_3 + _a3_4
    _s171 = -_s170
    _s172 = _a1_4*_a3_2 + _s142
    _s173 = _a2_4*_a3_3
    _s174 = -_a2_3*_a3_4 + _s173
    _s175 = -_a1_2*_s171 - _s172 - _s174
    _s176 = _a2_4*_a3_2
    _s177 = _a2_2*_a3_3
    _s178 = _a2_3*_a3_4 - _s173
    _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172
    _s180 = -_a1_2 - _s170
    _s181 = _a1_0*_a1_2
    _s182 = _s181 + _s20
    _s183 = _a1_0*_a3_2
    _s184 = _s183 + _s8
    _s185 = _a1_0*_a4_2
    _s186 = _s12 + _s185
    _s187 = _a0_2*_a1_0
    _s188 = _a0_3*_a3_0
    _s189 = _a0_4*_a4_0
    _s190 = _s188 + _s189
    _s191 = _a1_4*_a3_0
    _s192 = _a1_3*_a2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _a2_4*_a3_0
    _s196 = _a2_0*_a2_3
    _s197 = _a1_0*_a2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _a3_0*_a3_4
    _s200 = _a2_0*_a3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = _a0_4*_a3_0
    _s203 = _a0_3*_a2_0
    _s204 = _s187 + _s203
    _s205 = _a0_2*_a2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _a2_0*_a4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _a0_1*_a2_0
    _s211 = _a1_0*_a1_1
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _a1_0*_a2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _a1_0*_a4_1
    _s218 = _s208 + _s217
    _s219 = _a0_1*_a1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _a1_0*_a3_1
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
    _s234 = _a0_2*_a3_0
    _s235 = _s189 + _s234
    _s236 = _a1_2*_a3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _a2_2 + _a3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _a2_2 + _a4_4
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _a0_3*_a4_0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _a2_2 + _a4_3
    _s261 = -_s260
    _s262 = _a2_3*_a4_2
    _s263 = _a1_3*_a4_1
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _a2_2 + _a3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _etad = np.zeros(_batch + (5,))
    _etad[..., 0] = _inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169)))
    _etad[..., 1] = _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201)))
    _etad[..., 2] = _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174)))
    _etad[..., 3] = _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247)))
    _etad[..., 4] = _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274)))
    _out = np.concatenate([_qdot, _etad], axis=-1)
    # Total ops: 585
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp0 = th1 + th2
    _tmp1 = math.sin(_tmp0)
    _tmp2 = l1*m2
    _tmp3 = lc1*m1
    _tmp4 = _tmp2 + _tmp3
    _tmp5 = 1/b
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp1*_tmp6
    _tmp8 = r**2
    _tmp9 = (1/2)*_tmp8
    _tmp10 = _tmp7*_tmp9
    _tmp11 = th1 - th2
    _tmp12 = math.sin(_tmp11)
    _tmp13 = _tmp12*_tmp6
    _tmp14 = _tmp13*_tmp9
    _tmp15 = _tmp0 + th3
    _tmp16 = math.sin(_tmp15)
    _tmp17 = lc2*m2
    _tmp18 = _tmp17*_tmp5
    _tmp19 = _tmp18*_tmp9
    _tmp20 = _tmp16*_tmp19
    _tmp21 = th2 + th3
    _tmp22 = _tmp21 - th1
    _tmp23 = math.sin(_tmp22)
    _tmp24 = _tmp19*_tmp23
    _tmp25 = (1/4)*m2
    _tmp26 = 1/b**2
    _tmp27 = (1/2)*I1_xx
    _tmp28 = (1/2)*I1_zz
    _tmp29 = (1/2)*I2_xx
    _tmp30 = (1/2)*I2_zz
    _tmp31 = _tmp26*l**2
    _tmp32 = lc1**2*m1
    _tmp33 = (1/2)*_tmp32
    _tmp34 = l1**2*m2
    _tmp35 = (1/2)*_tmp34
    _tmp36 = lc2**2*m2
    _tmp37 = (1/2)*_tmp36
    _tmp38 = I0_zz*_tmp26 + It_zz*_tmp26 + _tmp26*_tmp27 + _tmp26*_tmp28 + _tmp26*_tmp29 + _tmp26*_tmp30 + _tmp26*_tmp33 + _tmp26*_tmp35 + _tmp26*_tmp37 + _tmp31*m1 + _tmp31*m2 + _tmp31*mt
    _tmp39 = -I2_xx + I2_zz + _tmp36
    _tmp40 = 2*th2
    _tmp41 = _tmp40 + 2*th3
    _tmp42 = math.cos(_tmp41)
    _tmp43 = (1/2)*_tmp39*_tmp42
    _tmp44 = _tmp26*_tmp8
    _tmp45 = _tmp32 + _tmp34
    _tmp46 = -I1_xx + I1_zz + _tmp45
    _tmp47 = math.cos(_tmp40)
    _tmp48 = (1/2)*_tmp46*_tmp47
    _tmp49 = math.sin(_tmp40)
    _tmp50 = I1_xz*_tmp49
    _tmp51 = math.sin(_tmp41)
    _tmp52 = I2_xz*_tmp51
    _tmp53 = _tmp4*math.cos(_tmp0)
    _tmp54 = _tmp44*l
    _tmp55 = _tmp4*math.cos(_tmp11)
    _tmp56 = _tmp17*math.cos(_tmp15)
    _tmp57 = _tmp17*math.cos(_tmp22)
    _tmp58 = math.cos(th3)
    _tmp59 = _tmp2*lc2
    _tmp60 = _tmp58*_tmp59
    _tmp61 = _tmp40 + th3
    _tmp62 = _tmp59*math.cos(_tmp61)
    _tmp63 = _tmp44*_tmp50 + _tmp44*_tmp52 + _tmp44*_tmp60 + _tmp44*_tmp62 + _tmp53*_tmp54 + _tmp54*_tmp55 + _tmp54*_tmp56 + _tmp54*_tmp57
    _tmp64 = _tmp43*_tmp44 + _tmp44*_tmp48 + _tmp63 + _tmp8*(_tmp25 + _tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt)
    _tmp65 = -_tmp39
    _tmp66 = -_tmp46
    _tmp67 = (1/2)*_tmp26*_tmp42*_tmp65*_tmp8 + (1/2)*_tmp26*_tmp47*_tmp66*_tmp8 - _tmp63 + _tmp8*(-_tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp68 = _tmp25*lc2*r
    _tmp69 = _tmp16*_tmp68
    _tmp70 = (1/4)*r
    _tmp71 = _tmp4*_tmp70
    _tmp72 = _tmp1*_tmp71
    _tmp73 = _tmp23*_tmp68
    _tmp74 = _tmp5*r
    _tmp75 = (1/2)*_tmp74*l
    _tmp76 = _tmp57*_tmp75
    _tmp77 = -_tmp73 + _tmp76
    _tmp78 = _tmp12*_tmp71
    _tmp79 = _tmp55*_tmp75
    _tmp80 = _tmp78 + _tmp79
    _tmp81 = It_zz + _tmp27 + _tmp28 + _tmp29 + _tmp30 + _tmp33 + _tmp35 + _tmp37
    _tmp82 = _tmp53*_tmp75
    _tmp83 = _tmp56*_tmp75
    _tmp84 = _tmp50*_tmp74 + _tmp52*_tmp74 + _tmp60*_tmp74 + _tmp62*_tmp74 + _tmp74*_tmp81 + _tmp82 + _tmp83
    _tmp85 = (1/2)*_tmp42*_tmp5*_tmp65*r + (1/2)*_tmp47*_tmp5*_tmp66*r - _tmp69 - _tmp72 - _tmp77 - _tmp80 - _tmp84
    _tmp86 = -_tmp72
    _tmp87 = -_tmp69
    _tmp88 = math.sin(_tmp21)
    _tmp89 = I2_xy*_tmp88
    _tmp90 = math.cos(_tmp21)
    _tmp91 = I2_yz*_tmp90
    _tmp92 = _tmp74*_tmp89 + _tmp74*_tmp91 - _tmp83
    _tmp93 = _tmp77 + _tmp87 + _tmp92
    _tmp94 = math.sin(th2)
    _tmp95 = I1_xy*_tmp94
    _tmp96 = math.cos(th2)
    _tmp97 = I1_yz*_tmp96
    _tmp98 = _tmp74*_tmp95 + _tmp74*_tmp97 - _tmp82
    _tmp99 = _tmp80 + _tmp86 + _tmp93 + _tmp98
    _tmp100 = _tmp73 + _tmp76
    _tmp101 = -_tmp78 + _tmp79
    _tmp102 = _tmp100 + _tmp101 + _tmp43*_tmp74 + _tmp48*_tmp74 + _tmp84 + _tmp86 + _tmp87
    _tmp103 = _tmp100 + _tmp69 + _tmp92
    _tmp104 = -_tmp101 - _tmp103 - _tmp72 - _tmp98
    _tmp105 = -_tmp103
    _tmp106 = _tmp89 + _tmp91
    _tmp107 = -_tmp106 - _tmp95 - _tmp97
    _tmp108 = -_tmp106
    _tmp109 = I2_yy + _tmp36
    _tmp110 = _tmp109 + _tmp60
    _tmp111 = 2*l
    _tmp112 = _tmp56 + _tmp57
    _tmp113 = _tmp112 + _tmp53 + _tmp55
    _tmp114 = _tmp111*(m1 + m2 + mt) + _tmp113
    _tmp115 = -2*_tmp114*_tmp26*_tmp8*theta_l_dot*theta_r_dot
    _tmp116 = theta_r_dot**2
    _tmp117 = 2*_tmp114*_tmp44
    _tmp118 = th3_dot**2
    _tmp119 = I2_xy*_tmp90
    _tmp120 = 4*_tmp5
    _tmp121 = _tmp119*_tmp120
    _tmp122 = I2_yz*_tmp120*_tmp88
    _tmp123 = _tmp111*_tmp18
    _tmp124 = _tmp123*_tmp16
    _tmp125 = _tmp123*_tmp23
    _tmp126 = -_tmp124 + _tmp125
    _tmp127 = -_tmp121 + _tmp122 + _tmp126
    _tmp128 = _tmp112 + _tmp127
    _tmp129 = 2*th2_dot
    _tmp130 = _tmp129*th3_dot
    _tmp131 = th1_dot**2
    _tmp132 = _tmp111*_tmp7
    _tmp133 = _tmp111*_tmp13
    _tmp134 = -_tmp133
    _tmp135 = _tmp113 - _tmp132 + _tmp134
    _tmp136 = _tmp126 + _tmp135
    _tmp137 = 2*_tmp5
    _tmp138 = math.sin(th3)
    _tmp139 = _tmp138*_tmp59
    _tmp140 = _tmp59*math.sin(_tmp61)
    _tmp141 = I2_xz*_tmp42
    _tmp142 = _tmp39*_tmp51
    _tmp143 = -_tmp120*_tmp141 + _tmp124 + _tmp125 + _tmp137*_tmp142
    _tmp144 = _tmp137*_tmp139 + _tmp137*_tmp140 + _tmp143
    _tmp145 = -_tmp56 + _tmp57
    _tmp146 = _tmp144 + _tmp145
    _tmp147 = _tmp74*theta_r_dot
    _tmp148 = 2*_tmp147
    _tmp149 = _tmp74*theta_l_dot
    _tmp150 = th2_dot**2
    _tmp151 = I1_xy*_tmp96
    _tmp152 = _tmp120*_tmp151
    _tmp153 = I1_yz*_tmp120*_tmp94
    _tmp154 = I1_xz*_tmp47
    _tmp155 = _tmp46*_tmp49
    _tmp156 = _tmp120*_tmp140 - _tmp120*_tmp154 + _tmp132 + _tmp134 + _tmp137*_tmp155 + _tmp143
    _tmp157 = _tmp145 + _tmp156 - _tmp53 + _tmp55
    _tmp158 = theta_l_dot**2
    _tmp159 = _tmp124 - _tmp125
    _tmp160 = _tmp121 - _tmp122 + _tmp159
    _tmp161 = _tmp112 + _tmp160
    _tmp162 = _tmp113 + _tmp132 + _tmp133
    _tmp163 = _tmp159 + _tmp162
    _tmp164 = _tmp56 - _tmp57
    _tmp165 = _tmp144 + _tmp164
    _tmp166 = th1_dot*th3_dot
    _tmp167 = _tmp156 + _tmp164 + _tmp53 - _tmp55
    _tmp168 = th1_dot*th2_dot
    _tmp169 = -I2_yz*_tmp88 + _tmp119
    _tmp170 = -_tmp169
    _tmp171 = _tmp44*theta_l_dot*theta_r_dot
    _tmp172 = -2*_tmp141 + _tmp142
    _tmp173 = _tmp139 + _tmp140 + _tmp172
    _tmp174 = _tmp173*th3_dot
    _tmp175 = 2*_tmp140 - 2*_tmp154 + _tmp155 + _tmp172
    _tmp176 = _tmp175*th2_dot
    _tmp177 = (1/4)*_tmp5*_tmp8
    _tmp178 = _tmp158*_tmp177
    _tmp179 = _tmp116*_tmp177
    _tmp180 = _tmp17*_tmp90*g
    _tmp181 = (1/2)*_tmp131
    _tmp182 = _tmp175*th1_dot
    _tmp183 = _tmp4*l
    _tmp184 = _tmp17*l
    _tmp185 = _tmp16*_tmp184 + _tmp184*_tmp23
    _tmp186 = _tmp173*th1_dot
    _Mr = [[_tmp10 + _tmp14 + _tmp20 - _tmp24 + _tmp64, _tmp67, _tmp85, _tmp99, _tmp93, ], [_tmp67, -_tmp10 - _tmp14 - _tmp20 + _tmp24 + _tmp64, _tmp102, _tmp104, _tmp105, ], [_tmp85, _tmp102, _tmp43 + _tmp48 + _tmp50 + _tmp52 + _tmp60 + _tmp62 + _tmp81, _tmp107, _tmp108, ], [_tmp99, _tmp104, _tmp107, I1_yy + _tmp109 + _tmp45 + 2*_tmp60, _tmp110, ], [_tmp93, _tmp105, _tmp108, _tmp110, _tmp109, ], ]
    _Vr = [_tmp70*(-_tmp115 - _tmp116*_tmp117 - _tmp118*_tmp128 - _tmp128*_tmp130 - _tmp129*_tmp149*_tmp157 - _tmp131*_tmp136 - _tmp136*_tmp148*th1_dot + 2*_tmp136*_tmp5*r*th1_dot*theta_l_dot - 2*_tmp146*_tmp149*th3_dot + 2*_tmp146*_tmp5*r*th3_dot*theta_r_dot + 2*_tmp146*th1_dot*th3_dot - _tmp150*(_tmp127 + _tmp135 - _tmp152 + _tmp153) + 2*_tmp157*_tmp5*r*th2_dot*theta_r_dot + 2*_tmp157*th1_dot*th2_dot), _tmp70*(-_tmp115 - _tmp117*_tmp158 - _tmp118*_tmp161 - _tmp129*_tmp147*_tmp167 - _tmp130*_tmp161 - _tmp131*_tmp163 - _tmp148*_tmp163*th1_dot - _tmp148*_tmp165*th3_dot - _tmp150*(_tmp152 - _tmp153 + _tmp160 + _tmp162) + 2*_tmp163*_tmp5*r*th1_dot*theta_l_dot - 2*_tmp165*_tmp166 + 2*_tmp165*_tmp5*r*th3_dot*theta_l_dot - 2*_tmp167*_tmp168 + 2*_tmp167*_tmp5*r*th2_dot*theta_l_dot), _tmp111*_tmp171*(_tmp138*_tmp94*lc2*m2 - _tmp17*_tmp58*_tmp96 - _tmp2*_tmp96 - _tmp3*_tmp96)*math.sin(th1) + _tmp118*_tmp170 + _tmp130*_tmp170 - _tmp136*_tmp178 - _tmp147*_tmp174 - _tmp147*_tmp176 + _tmp149*_tmp174 + _tmp149*_tmp176 + _tmp150*(I1_yz*_tmp94 - _tmp151 - _tmp169) + _tmp163*_tmp179 - _tmp166*_tmp173 - _tmp168*_tmp175, -_tmp118*_tmp139 - _tmp130*_tmp139 + _tmp147*_tmp182 - _tmp149*_tmp182 + _tmp157*_tmp178 + _tmp167*_tmp179 - _tmp171*(_tmp1*_tmp183 - _tmp12*_tmp183 + _tmp175 + _tmp185) + _tmp175*_tmp181 + _tmp180 + _tmp4*_tmp96*g, _tmp139*_tmp150 + _tmp146*_tmp178 + _tmp147*_tmp186 - _tmp149*_tmp186 + _tmp165*_tmp179 - _tmp171*(_tmp173 + _tmp185) + _tmp173*_tmp181 + _tmp180, ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _u = np.asarray(u, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _u.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _u, _p)
    _, _, _, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _split(_p)
    # Intermediate terms (187)
    _tmp0 = th1 + th2
    _tmp1 = np.sin(_tmp0)
    _tmp2 = l1*m2
    _tmp3 = lc1*m1
    _tmp4 = _tmp2 + _tmp3
    _tmp5 = 1/b
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp1*_tmp6
    _tmp8 = r**2
    _tmp9 = (1/2)*_tmp8
    _tmp10 = _tmp7*_tmp9
    _tmp11 = th1 - th2
    _tmp12 = np.sin(_tmp11)
    _tmp13 = _tmp12*_tmp6
    _tmp14 = _tmp13*_tmp9
    _tmp15 = _tmp0 + th3
    _tmp16 = np.sin(_tmp15)
    _tmp17 = lc2*m2
    _tmp18 = _tmp17*_tmp5
    _tmp19 = _tmp18*_tmp9
    _tmp20 = _tmp16*_tmp19
    _tmp21 = th2 + th3
    _tmp22 = _tmp21 - th1
    _tmp23 = np.sin(_tmp22)
    _tmp24 = _tmp19*_tmp23
    _tmp25 = (1/4)*m2
    _tmp26 = 1/b**2
    _tmp27 = (1/2)*I1_xx
    _tmp28 = (1/2)*I1_zz
    _tmp29 = (1/2)*I2_xx
    _tmp30 = (1/2)*I2_zz
    _tmp31 = _tmp26*l**2
    _tmp32 = lc1**2*m1
    _tmp33 = (1/2)*_tmp32
    _tmp34 = l1**2*m2
    _tmp35 = (1/2)*_tmp34
    _tmp36 = lc2**2*m2
    _tmp37 = (1/2)*_tmp36
    _tmp38 = I0_zz*_tmp26 + It_zz*_tmp26 + _tmp26*_tmp27 + _tmp26*_tmp28 + _tmp26*_tmp29 + _tmp26*_tmp30 + _tmp26*_tmp33 + _tmp26*_tmp35 + _tmp26*_tmp37 + _tmp31*m1 + _tmp31*m2 + _tmp31*mt
    _tmp39 = -I2_xx + I2_zz + _tmp36
    _tmp40 = 2*th2
    _tmp41 = _tmp40 + 2*th3
    _tmp42 = np.cos(_tmp41)
    _tmp43 = (1/2)*_tmp39*_tmp42
    _tmp44 = _tmp26*_tmp8
    _tmp45 = _tmp32 + _tmp34
    _tmp46 = -I1_xx + I1_zz + _tmp45
    _tmp47 = np.cos(_tmp40)
    _tmp48 = (1/2)*_tmp46*_tmp47
    _tmp49 = np.sin(_tmp40)
    _tmp50 = I1_xz*_tmp49
    _tmp51 = np.sin(_tmp41)
    _tmp52 = I2_xz*_tmp51
    _tmp53 = _tmp4*np.cos(_tmp0)
    _tmp54 = _tmp44*l
    _tmp55 = _tmp4*np.cos(_tmp11)
    _tmp56 = _tmp17*np.cos(_tmp15)
    _tmp57 = _tmp17*np.cos(_tmp22)
    _tmp58 = np.cos(th3)
    _tmp59 = _tmp2*lc2
    _tmp60 = _tmp58*_tmp59
    _tmp61 = _tmp40 + th3
    _tmp62 = _tmp59*np.cos(_tmp61)
    _tmp63 = _tmp44*_tmp50 + _tmp44*_tmp52 + _tmp44*_tmp60 + _tmp44*_tmp62 + _tmp53*_tmp54 + _tmp54*_tmp55 + _tmp54*_tmp56 + _tmp54*_tmp57
    _tmp64 = _tmp43*_tmp44 + _tmp44*_tmp48 + _tmp63 + _tmp8*(_tmp25 + _tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt)
    _tmp65 = -_tmp39
    _tmp66 = -_tmp46
    _tmp67 = (1/2)*_tmp26*_tmp42*_tmp65*_tmp8 + (1/2)*_tmp26*_tmp47*_tmp66*_tmp8 - _tmp63 + _tmp8*(-_tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp68 = _tmp25*lc2*r
    _tmp69 = _tmp16*_tmp68
    _tmp70 = (1/4)*r
    _tmp71 = _tmp4*_tmp70
    _tmp72 = _tmp1*_tmp71
    _tmp73 = _tmp23*_tmp68
    _tmp74 = _tmp5*r
    _tmp75 = (1/2)*_tmp74*l
    _tmp76 = _tmp57*_tmp75
    _tmp77 = -_tmp73 + _tmp76
    _tmp78 = _tmp12*_tmp71
    _tmp79 = _tmp55*_tmp75
    _tmp80 = _tmp78 + _tmp79
    _tmp81 = It_zz + _tmp27 + _tmp28 + _tmp29 + _tmp30 + _tmp33 + _tmp35 + _tmp37
    _tmp82 = _tmp53*_tmp75
    _tmp83 = _tmp56*_tmp75
    _tmp84 = _tmp50*_tmp74 + _tmp52*_tmp74 + _tmp60*_tmp74 + _tmp62*_tmp74 + _tmp74*_tmp81 + _tmp82 + _tmp83
    _tmp85 = (1/2)*_tmp42*_tmp5*_tmp65*r + (1/2)*_tmp47*_tmp5*_tmp66*r - _tmp69 - _tmp72 - _tmp77 - _tmp80 - _tmp84
    _tmp86 = -_tmp72
    _tmp87 = -_tmp69
    _tmp88 = np.sin(_tmp21)
    _tmp89 = I2_xy*_tmp88
    _tmp90 = np.cos(_tmp21)
    _tmp91 = I2_yz*_tmp90
    _tmp92 = _tmp74*_tmp89 + _tmp74*_tmp91 - _tmp83
    _tmp93 = _tmp77 + _tmp87 + _tmp92
    _tmp94 = np.sin(th2)
    _tmp95 = I1_xy*_tmp94
    _tmp96 = np.cos(th2)
    _tmp97 = I1_yz*_tmp96
    _tmp98 = _tmp74*_tmp95 + _tmp74*_tmp97 - _tmp82
    _tmp99 = _tmp80 + _tmp86 + _tmp93 + _tmp98
    _tmp100 = _tmp73 + _tmp76
    _tmp101 = -_tmp78 + _tmp79
    _tmp102 = _tmp100 + _tmp101 + _tmp43*_tmp74 + _tmp48*_tmp74 + _tmp84 + _tmp86 + _tmp87
    _tmp103 = _tmp100 + _tmp69 + _tmp92
    _tmp104 = -_tmp101 - _tmp103 - _tmp72 - _tmp98
    _tmp105 = -_tmp103
    _tmp106 = _tmp89 + _tmp91
    _tmp107 = -_tmp106 - _tmp95 - _tmp97
    _tmp108 = -_tmp106
    _tmp109 = I2_yy + _tmp36
    _tmp110 = _tmp109 + _tmp60
    _tmp111 = 2*l
    _tmp112 = _tmp56 + _tmp57
    _tmp113 = _tmp112 + _tmp53 + _tmp55
    _tmp114 = _tmp111*(m1 + m2 + mt) + _tmp113
    _tmp115 = -2*_tmp114*_tmp26*_tmp8*theta_l_dot*theta_r_dot
    _tmp116 = theta_r_dot**2
    _tmp117 = 2*_tmp114*_tmp44
    _tmp118 = th3_dot**2
    _tmp119 = I2_xy*_tmp90
    _tmp120 = 4*_tmp5
    _tmp121 = _tmp119*_tmp120
    _tmp122 = I2_yz*_tmp120*_tmp88
    _tmp123 = _tmp111*_tmp18
    _tmp124 = _tmp123*_tmp16
    _tmp125 = _tmp123*_tmp23
    _tmp126 = -_tmp124 + _tmp125
    _tmp127 = -_tmp121 + _tmp122 + _tmp126
    _tmp128 = _tmp112 + _tmp127
    _tmp129 = 2*th2_dot
    _tmp130 = _tmp129*th3_dot
    _tmp131 = th1_dot**2
    _tmp132 = _tmp111*_tmp7
    _tmp133 = _tmp111*_tmp13
    _tmp134 = -_tmp133
    _tmp135 = _tmp113 - _tmp132 + _tmp134
    _tmp136 = _tmp126 + _tmp135
    _tmp137 = 2*_tmp5
    _tmp138 = np.sin(th3)
    _tmp139 = _tmp138*_tmp59
    _tmp140 = _tmp59*np.sin(_tmp61)
    _tmp141 = I2_xz*_tmp42
    _tmp142 = _tmp39*_tmp51
    _tmp143 = -_tmp120*_tmp141 + _tmp124 + _tmp125 + _tmp137*_tmp142
    _tmp144 = _tmp137*_tmp139 + _tmp137*_tmp140 + _tmp143
    _tmp145 = -_tmp56 + _tmp57
    _tmp146 = _tmp144 + _tmp145
    _tmp147 = _tmp74*theta_r_dot
    _tmp148 = 2*_tmp147
    _tmp149 = _tmp74*theta_l_dot
    _tmp150 = th2_dot**2
    _tmp151 = I1_xy*_tmp96
    _tmp152 = _tmp120*_tmp151
    _tmp153 = I1_yz*_tmp120*_tmp94
    _tmp154 = I1_xz*_tmp47
    _tmp155 = _tmp46*_tmp49
    _tmp156 = _tmp120*_tmp140 - _tmp120*_tmp154 + _tmp132 + _tmp134 + _tmp137*_tmp155 + _tmp143
    _tmp157 = _tmp145 + _tmp156 - _tmp53 + _tmp55
    _tmp158 = theta_l_dot**2
    _tmp159 = _tmp124 - _tmp125
    _tmp160 = _tmp121 - _tmp122 + _tmp159
    _tmp161 = _tmp112 + _tmp160
    _tmp162 = _tmp113 + _tmp132 + _tmp133
    _tmp163 = _tmp159 + _tmp162
    _tmp164 = _tmp56 - _tmp57
    _tmp165 = _tmp144 + _tmp164
    _tmp166 = th1_dot*th3_dot
    _tmp167 = _tmp156 + _tmp164 + _tmp53 - _tmp55
    _tmp168 = th1_dot*th2_dot
    _tmp169 = -I2_yz*_tmp88 + _tmp119
    _tmp170 = -_tmp169
    _tmp171 = _tmp44*theta_l_dot*theta_r_dot
    _tmp172 = -2*_tmp141 + _tmp142
    _tmp173 = _tmp139 + _tmp140 + _tmp172
    _tmp174 = _tmp173*th3_dot
    _tmp175 = 2*_tmp140 - 2*_tmp154 + _tmp155 + _tmp172
    _tmp176 = _tmp175*th2_dot
    _tmp177 = (1/4)*_tmp5*_tmp8
    _tmp178 = _tmp158*_tmp177
    _tmp179 = _tmp116*_tmp177
    _tmp180 = _tmp17*_tmp90*g
    _tmp181 = (1/2)*_tmp131
    _tmp182 = _tmp175*th1_dot
    _tmp183 = _tmp4*l
    _tmp184 = _tmp17*l
    _tmp185 = _tmp16*_tmp184 + _tmp184*_tmp23
    _tmp186 = _tmp173*th1_dot
    # Outputs
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp10 + _tmp14 + _tmp20 - _tmp24 + _tmp64
    _Mr[..., 0, 1] = _tmp67
    _Mr[..., 0, 2] = _tmp85
    _Mr[..., 0, 3] = _tmp99
    _Mr[..., 0, 4] = _tmp93
    _Mr[..., 1, 0] = _tmp67
    _Mr[..., 1, 1] = -_tmp10 - _tmp14 - _tmp20 + _tmp24 + _tmp64
    _Mr[..., 1, 2] = _tmp102
    _Mr[..., 1, 3] = _tmp104
    _Mr[..., 1, 4] = _tmp105
    _Mr[..., 2, 0] = _tmp85
    _Mr[..., 2, 1] = _tmp102
    _Mr[..., 2, 2] = _tmp43 + _tmp48 + _tmp50 + _tmp52 + _tmp60 + _tmp62 + _tmp81
    _Mr[..., 2, 3] = _tmp107
    _Mr[..., 2, 4] = _tmp108
    _Mr[..., 3, 0] = _tmp99
    _Mr[..., 3, 1] = _tmp104
    _Mr[..., 3, 2] = _tmp107
    _Mr[..., 3, 3] = I1_yy + _tmp109 + _tmp45 + 2*_tmp60
    _Mr[..., 3, 4] = _tmp110
    _Mr[..., 4, 0] = _tmp93
    _Mr[..., 4, 1] = _tmp105
    _Mr[..., 4, 2] = _tmp108
    _Mr[..., 4, 3] = _tmp110
    _Mr[..., 4, 4] = _tmp109
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = _tmp70*(-_tmp115 - _tmp116*_tmp117 - _tmp118*_tmp128 - _tmp128*_tmp130 - _tmp129*_tmp149*_tmp157 - _tmp131*_tmp136 - _tmp136*_tmp148*th1_dot + 2*_tmp136*_tmp5*r*th1_dot*theta_l_dot - 2*_tmp146*_tmp149*th3_dot + 2*_tmp146*_tmp5*r*th3_dot*theta_r_dot + 2*_tmp146*th1_dot*th3_dot - _tmp150*(_tmp127 + _tmp135 - _tmp152 + _tmp153) + 2*_tmp157*_tmp5*r*th2_dot*theta_r_dot + 2*_tmp157*th1_dot*th2_dot)
    _Vr[..., 1] = _tmp70*(-_tmp115 - _tmp117*_tmp158 - _tmp118*_tmp161 - _tmp129*_tmp147*_tmp167 - _tmp130*_tmp161 - _tmp131*_tmp163 - _tmp148*_tmp163*th1_dot - _tmp148*_tmp165*th3_dot - _tmp150*(_tmp152 - _tmp153 + _tmp160 + _tmp162) + 2*_tmp163*_tmp5*r*th1_dot*theta_l_dot - 2*_tmp165*_tmp166 + 2*_tmp165*_tmp5*r*th3_dot*theta_l_dot - 2*_tmp167*_tmp168 + 2*_tmp167*_tmp5*r*th2_dot*theta_l_dot)
    _Vr[..., 2] = _tmp111*_tmp171*(_tmp138*_tmp94*lc2*m2 - _tmp17*_tmp58*_tmp96 - _tmp2*_tmp96 - _tmp3*_tmp96)*np.sin(th1) + _tmp118*_tmp170 + _tmp130*_tmp170 - _tmp136*_tmp178 - _tmp147*_tmp174 - _tmp147*_tmp176 + _tmp149*_tmp174 + _tmp149*_tmp176 + _tmp150*(I1_yz*_tmp94 - _tmp151 - _tmp169) + _tmp163*_tmp179 - _tmp166*_tmp173 - _tmp168*_tmp175
    _Vr[..., 3] = -_tmp118*_tmp139 - _tmp130*_tmp139 + _tmp147*_tmp182 - _tmp149*_tmp182 + _tmp157*_tmp178 + _tmp167*_tmp179 - _tmp171*(_tmp1*_tmp183 - _tmp12*_tmp183 + _tmp175 + _tmp185) + _tmp175*_tmp181 + _tmp180 + _tmp4*_tmp96*g
    _Vr[..., 4] = _tmp139*_tmp150 + _tmp146*_tmp178 + _tmp147*_tmp186 - _tmp149*_tmp186 + _tmp165*_tmp179 - _tmp171*(_tmp173 + _tmp185) + _tmp173*_tmp181 + _tmp180
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 562
    return _out


def _potential_energy_single(_q, _p):
    """potential_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _out = [g*lc2*m2*math.sin(th2 + th3) + g*(l1*m2 + lc1*m1)*math.sin(th2) + g*(h*m1 + h*m2 + h0*m0 + ht*mt), ]
    return _out


def potential_energy(q, p):
    r"""Potential energy U(q) = -sum m g . p.

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _potential_energy_single(_q.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, _, th2, th3, = _split(_q)
    m0, _, _, _, h0, mt, _, _, _, ht, h, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = g*lc2*m2*np.sin(th2 + th3) + g*(l1*m2 + lc1*m1)*np.sin(th2) + g*(h*m1 + h*m2 + h0*m0 + ht*mt)
    # Total ops: 21
    return _out[..., 0]


def _gravity_single(_q, _p):
    """gravity for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _tmp0 = g*lc2*m2*math.cos(th2 + th3)
    _out = [0, 0, 0, 0, _tmp0 + g*(l1*m2 + lc1*m1)*math.cos(th2), _tmp0, ]
    return _out


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _gravity_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = g*lc2*m2*np.cos(th2 + th3)
    # Outputs
    _out = np.zeros(_batch + (6,))
    _out[..., 4] = _tmp0 + g*(l1*m2 + lc1*m1)*np.cos(th2)
    _out[..., 5] = _tmp0
    # Total ops: 12
    return _out


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _p
    _tmp0 = g*lc2*m2*math.cos(th2 + th3)
    _out = [0, 0, 0, _tmp0 + g*(l1*m2 + lc1*m1)*math.cos(th2), _tmp0, ]
    return _out


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _reduced_gravity_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, m1, _, _, _, _, _, _, l1, lc1, m2, _, _, _, _, _, _, _, lc2, _, _, _, g, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = g*lc2*m2*np.cos(th2 + th3)
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 3] = _tmp0 + g*(l1*m2 + lc1*m1)*np.cos(th2)
    _out[..., 4] = _tmp0
    # Total ops: 12
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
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
    _tmp15 = (1/2)*b
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp0*_tmp15
    _out = [phi, l, _tmp3, _tmp7, _tmp3, _tmp7, x_F, y_F, _tmp10*_tmp9 + x_F, _tmp10*_tmp11 + y_F, _tmp13*_tmp9 + x_F, _tmp11*_tmp13 + y_F, h, _tmp14, _tmp14 + l2*math.sin(_tmp12), (1/2)*r*(theta_l_dot + theta_r_dot), r*(-theta_l_dot + theta_r_dot)/b, r, _tmp15, -_tmp16 - _tmp2, _tmp17 - _tmp5 + y_F, -_tmp1 + _tmp16 + x_F, -_tmp17 - _tmp6, ]
    return _out


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 23).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _observables_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x_F, y_F, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, _, _, _, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (18)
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
    # Outputs
    _out = np.zeros(_batch + (23,))
    _out[..., 0] = phi
    _out[..., 1] = l
    _out[..., 2] = _tmp3
    _out[..., 3] = _tmp7
    _out[..., 4] = _tmp3
    _out[..., 5] = _tmp7
    _out[..., 6] = x_F
    _out[..., 7] = y_F
    _out[..., 8] = _tmp10*_tmp9 + x_F
    _out[..., 9] = _tmp10*_tmp11 + y_F
    _out[..., 10] = _tmp13*_tmp9 + x_F
    _out[..., 11] = _tmp11*_tmp13 + y_F
    _out[..., 12] = h
    _out[..., 13] = _tmp14
    _out[..., 14] = _tmp14 + l2*np.sin(_tmp12)
    _out[..., 15] = (1/2)*r*(theta_l_dot + theta_r_dot)
    _out[..., 16] = r*(-theta_l_dot + theta_r_dot)/b
    _out[..., 17] = r
    _out[..., 18] = _tmp15
    _out[..., 19] = -_tmp16 - _tmp2
    _out[..., 20] = _tmp17 - _tmp5 + y_F
    _out[..., 21] = -_tmp1 + _tmp16 + x_F
    _out[..., 22] = -_tmp17 - _tmp6
    # Total ops: 48
    return _out


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = r*math.cos(phi)
    _tmp1 = (1/2)*theta_l_dot + (1/2)*theta_r_dot
    _tmp2 = theta_l_dot - theta_r_dot
    _tmp3 = r*math.sin(phi)
    _tmp4 = l/b
    _out = [x_F, y_F, _tmp0*_tmp1 + _tmp2*_tmp3*_tmp4, -_tmp0*_tmp2*_tmp4 + _tmp1*_tmp3, ]
    return _out


def platform_output(q, eta, p):
    r"""Platform map $[\dot x_F, \dot y_F]$ from the wheel rates: outputs and derivatives below r.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x_F, y_F, phi, _, _, _, = _split(_q)
    theta_l_dot, theta_r_dot, _, _, _, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (5)
    _tmp0 = r*np.cos(phi)
    _tmp1 = (1/2)*theta_l_dot + (1/2)*theta_r_dot
    _tmp2 = theta_l_dot - theta_r_dot
    _tmp3 = r*np.sin(phi)
    _tmp4 = l/b
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = x_F
    _out[..., 1] = y_F
    _out[..., 2] = _tmp0*_tmp1 + _tmp2*_tmp3*_tmp4
    _out[..., 3] = -_tmp0*_tmp2*_tmp4 + _tmp1*_tmp3
    # Total ops: 17
    return _out


def _platform_decoupling_single(_q, _eta, _p):
    """platform_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = l*r/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _out = [[_tmp2 + _tmp5, _tmp2 - _tmp5, ], [_tmp6 - _tmp7, _tmp6 + _tmp7, ], ]
    return _out


def platform_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (platform).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, _, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = l*r/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp2 + _tmp5
    _out[..., 0, 1] = _tmp2 - _tmp5
    _out[..., 1, 0] = _tmp6 - _tmp7
    _out[..., 1, 1] = _tmp6 + _tmp7
    # Total ops: 13
    return _out


def _platform_drift_single(_q, _eta, _p):
    """platform_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = r**2
    _tmp4 = _tmp3*math.sin(phi)
    _tmp5 = (1/2)/b
    _tmp6 = _tmp3*math.cos(phi)
    _tmp7 = l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    _out = [_tmp2*_tmp4*_tmp5 + _tmp6*_tmp7, -_tmp2*_tmp5*_tmp6 + _tmp4*_tmp7, ]
    return _out


def platform_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (platform).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, _, _, _, = _split(_q)
    theta_l_dot, theta_r_dot, _, _, _, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (8)
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = r**2
    _tmp4 = _tmp3*np.sin(phi)
    _tmp5 = (1/2)/b
    _tmp6 = _tmp3*np.cos(phi)
    _tmp7 = l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp2*_tmp4*_tmp5 + _tmp6*_tmp7
    _out[..., 1] = -_tmp2*_tmp5*_tmp6 + _tmp4*_tmp7
    # Total ops: 25
    return _out


def _platform_det_decoupling_single(_q, _eta, _p):
    """platform_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _out = [l*r**2/b, ]
    return _out


def platform_det_decoupling(q, eta, p):
    r"""Det Phi (platform).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l*r**2/b
    # Total ops: 3
    return _out[..., 0]


def _platform_det_factors_single(_q, _eta, _p):
    """platform_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _out = [l, r, b, ]
    return _out


def platform_det_factors(q, eta, p):
    r"""Factors of det Phi (platform), ordered as the manifest's singular_set.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = l
    _out[..., 1] = r
    _out[..., 2] = b
    # Total ops: 0
    return _out


def _platform_det_factors_D_q_single(_q, _eta, _p):
    """platform_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, 0, ], ]
    return _out


def platform_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (platform) with respect to q.

    Returns shape (..., 3, 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _platform_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3, 6))
    # Total ops: 0
    return _out


def _arm_output_single(_q, _eta, _p):
    """arm_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp7 = math.sin(phi)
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
    _out = [_tmp4*math.cos(_tmp0) + x_F, _tmp4*math.sin(_tmp0) + y_F, h + l1*math.sin(th2) + l2*math.sin(_tmp2), _tmp10*_tmp7*_tmp8 - _tmp14*_tmp16*math.sin(_tmp15) - _tmp16*_tmp17*math.sin(_tmp18) - _tmp20*_tmp22*math.sin(_tmp21) + _tmp22*_tmp23*math.sin(_tmp24) + _tmp5*_tmp6, -_tmp10*_tmp5*_tmp8 + _tmp14*_tmp16*math.cos(_tmp15) + _tmp16*_tmp17*math.cos(_tmp18) + _tmp20*_tmp22*math.cos(_tmp21) - _tmp22*_tmp23*math.cos(_tmp24) + _tmp6*_tmp7, _tmp1*th2_dot + _tmp19*_tmp3, ]
    return _out


def arm_output(q, eta, p):
    r"""Tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r.

    Returns shape (..., 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x_F, y_F, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (25)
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
    # Outputs
    _out = np.zeros(_batch + (6,))
    _out[..., 0] = _tmp4*np.cos(_tmp0) + x_F
    _out[..., 1] = _tmp4*np.sin(_tmp0) + y_F
    _out[..., 2] = h + l1*np.sin(th2) + l2*np.sin(_tmp2)
    _out[..., 3] = _tmp10*_tmp7*_tmp8 - _tmp14*_tmp16*np.sin(_tmp15) - _tmp16*_tmp17*np.sin(_tmp18) - _tmp20*_tmp22*np.sin(_tmp21) + _tmp22*_tmp23*np.sin(_tmp24) + _tmp5*_tmp6
    _out[..., 4] = -_tmp10*_tmp5*_tmp8 + _tmp14*_tmp16*np.cos(_tmp15) + _tmp16*_tmp17*np.cos(_tmp18) + _tmp20*_tmp22*np.cos(_tmp21) - _tmp22*_tmp23*np.cos(_tmp24) + _tmp6*_tmp7
    _out[..., 5] = _tmp1*th2_dot + _tmp19*_tmp3
    # Total ops: 87
    return _out


def _arm_decoupling_single(_q, _eta, _p):
    """arm_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = _tmp0 + th2
    _tmp2 = (1/2)*l1
    _tmp3 = _tmp2*math.sin(_tmp1)
    _tmp4 = th2 + th3
    _tmp5 = _tmp0 + _tmp4
    _tmp6 = (1/2)*l2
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
    _out = [[-_tmp11 - _tmp3 - _tmp7 - _tmp9, _tmp12 - _tmp3 + _tmp9, _tmp12, ], [_tmp13*_tmp2 + _tmp14*_tmp6 + _tmp15 + _tmp16, (1/2)*_tmp13*l1 - _tmp15 - _tmp17, -_tmp17, ], [0, _tmp18 + l1*math.cos(th2), _tmp18, ], ]
    return _out


def arm_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (arm).

    Returns shape (..., 3, 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (19)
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
    # Outputs
    _out = np.zeros(_batch + (3, 3))
    _out[..., 0, 0] = -_tmp11 - _tmp3 - _tmp7 - _tmp9
    _out[..., 0, 1] = _tmp12 - _tmp3 + _tmp9
    _out[..., 0, 2] = _tmp12
    _out[..., 1, 0] = _tmp13*_tmp2 + _tmp14*_tmp6 + _tmp15 + _tmp16
    _out[..., 1, 1] = (1/2)*_tmp13*l1 - _tmp15 - _tmp17
    _out[..., 1, 2] = -_tmp17
    _out[..., 2, 1] = _tmp18 + l1*np.cos(th2)
    _out[..., 2, 2] = _tmp18
    # Total ops: 47
    return _out


def _arm_drift_single(_q, _eta, _p):
    """arm_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp7 = math.cos(phi)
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
    _out = [_tmp10*_tmp7 + _tmp2*_tmp3*_tmp6 + _tmp22*math.cos(_tmp12) + _tmp25*math.cos(_tmp23) + _tmp35*math.cos(_tmp27) + _tmp37*math.cos(_tmp36), _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7 + _tmp22*math.sin(_tmp12) + _tmp25*math.sin(_tmp23) + _tmp35*math.sin(_tmp27) + _tmp37*math.sin(_tmp36), -_tmp18*l1*math.sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp33)*math.sin(_tmp26), ]
    return _out


def arm_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (arm).

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (38)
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
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6 + _tmp22*np.cos(_tmp12) + _tmp25*np.cos(_tmp23) + _tmp35*np.cos(_tmp27) + _tmp37*np.cos(_tmp36)
    _out[..., 1] = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7 + _tmp22*np.sin(_tmp12) + _tmp25*np.sin(_tmp23) + _tmp35*np.sin(_tmp27) + _tmp37*np.sin(_tmp36)
    _out[..., 2] = -_tmp18*l1*np.sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp33)*np.sin(_tmp26)
    # Total ops: 121
    return _out


def _arm_det_decoupling_single(_q, _eta, _p):
    """arm_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _out = [-l1*l2*(l1*math.cos(th2) + l2*math.cos(th2 + th3))*math.sin(th3), ]
    return _out


def arm_det_decoupling(q, eta, p):
    r"""Det Phi (arm).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -l1*l2*(l1*np.cos(th2) + l2*np.cos(th2 + th3))*np.sin(th3)
    # Total ops: 11
    return _out[..., 0]


def _arm_det_factors_single(_q, _eta, _p):
    """arm_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _out = [l1, l2, math.sin(th3), l1*math.cos(th2) + l2*math.cos(th2 + th3), ]
    return _out


def arm_det_factors(q, eta, p):
    r"""Factors of det Phi (arm), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = l1
    _out[..., 1] = l2
    _out[..., 2] = np.sin(th3)
    _out[..., 3] = l1*np.cos(th2) + l2*np.cos(th2 + th3)
    # Total ops: 7
    return _out


def _arm_det_factors_D_q_single(_q, _eta, _p):
    """arm_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = l2*math.sin(th2 + th3)
    _out = [[0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, math.cos(th3), ], [0, 0, 0, 0, -_tmp0 - l1*math.sin(th2), -_tmp0, ], ]
    return _out


def arm_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (arm) with respect to q.

    Returns shape (..., 4, 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _arm_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = l2*np.sin(th2 + th3)
    # Outputs
    _out = np.zeros(_batch + (4, 6))
    _out[..., 2, 5] = np.cos(th3)
    _out[..., 3, 4] = -_tmp0 - l1*np.sin(th2)
    _out[..., 3, 5] = -_tmp0
    # Total ops: 9
    return _out


def _task_output_single(_q, _eta, _p):
    """task_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(th2)
    _tmp2 = th2 + th3
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = _tmp1 + _tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp7 = math.sin(phi)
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
    _out = [x_F, y_F, _tmp4*math.cos(_tmp0) + x_F, _tmp4*math.sin(_tmp0) + y_F, h + l1*math.sin(th2) + l2*math.sin(_tmp2), _tmp11, _tmp12, _tmp11 - _tmp16*_tmp18*math.sin(_tmp17) - _tmp18*_tmp19*math.sin(_tmp20) + _tmp22*_tmp24*math.sin(_tmp23) - _tmp24*_tmp25*math.sin(_tmp26), _tmp12 + _tmp16*_tmp18*math.cos(_tmp17) + _tmp18*_tmp19*math.cos(_tmp20) - _tmp22*_tmp24*math.cos(_tmp23) + _tmp24*_tmp25*math.cos(_tmp26), _tmp1*th2_dot + _tmp21*_tmp3, ]
    return _out


def task_output(q, eta, p):
    r"""Mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r.

    Returns shape (..., 10).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x_F, y_F, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, h, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (27)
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
    # Outputs
    _out = np.zeros(_batch + (10,))
    _out[..., 0] = x_F
    _out[..., 1] = y_F
    _out[..., 2] = _tmp4*np.cos(_tmp0) + x_F
    _out[..., 3] = _tmp4*np.sin(_tmp0) + y_F
    _out[..., 4] = h + l1*np.sin(th2) + l2*np.sin(_tmp2)
    _out[..., 5] = _tmp11
    _out[..., 6] = _tmp12
    _out[..., 7] = _tmp11 - _tmp16*_tmp18*np.sin(_tmp17) - _tmp18*_tmp19*np.sin(_tmp20) + _tmp22*_tmp24*np.sin(_tmp23) - _tmp24*_tmp25*np.sin(_tmp26)
    _out[..., 8] = _tmp12 + _tmp16*_tmp18*np.cos(_tmp17) + _tmp18*_tmp19*np.cos(_tmp20) - _tmp22*_tmp24*np.cos(_tmp23) + _tmp24*_tmp25*np.cos(_tmp26)
    _out[..., 9] = _tmp1*th2_dot + _tmp21*_tmp3
    # Total ops: 87
    return _out


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*l*r
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = phi + th1
    _tmp12 = _tmp11 + th2
    _tmp13 = math.sin(_tmp12)
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp16 = _tmp11 - th2
    _tmp17 = math.sin(_tmp16)
    _tmp18 = th2 + th3
    _tmp19 = _tmp11 + _tmp18
    _tmp20 = math.sin(_tmp19)
    _tmp21 = _tmp14*l2
    _tmp22 = _tmp16 - th3
    _tmp23 = math.sin(_tmp22)
    _tmp24 = _tmp13*_tmp15 + _tmp15*_tmp17 + _tmp20*_tmp21 + _tmp21*_tmp23
    _tmp25 = (1/2)*l1
    _tmp26 = _tmp13*_tmp25
    _tmp27 = (1/2)*l2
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
    _out = [[_tmp7, _tmp2 - _tmp6, 0, 0, 0, ], [_tmp8 - _tmp9, _tmp10, 0, 0, 0, ], [_tmp24 + _tmp7, (1/2)*_tmp0*r - _tmp24 - _tmp6, -_tmp26 - _tmp28 - _tmp29 - _tmp30, -_tmp26 + _tmp29 + _tmp31, _tmp31, ], [(1/2)*_tmp3*r - _tmp36 - _tmp9, _tmp10 + _tmp36, _tmp25*_tmp32 + _tmp27*_tmp34 + _tmp37 + _tmp38, (1/2)*_tmp32*l1 - _tmp37 - _tmp39, -_tmp39, ], [0, 0, 0, _tmp40 + l1*math.cos(th2), _tmp40, ], ]
    return _out


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 5, 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (41)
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
    # Outputs
    _out = np.zeros(_batch + (5, 5))
    _out[..., 0, 0] = _tmp7
    _out[..., 0, 1] = _tmp2 - _tmp6
    _out[..., 1, 0] = _tmp8 - _tmp9
    _out[..., 1, 1] = _tmp10
    _out[..., 2, 0] = _tmp24 + _tmp7
    _out[..., 2, 1] = (1/2)*_tmp0*r - _tmp24 - _tmp6
    _out[..., 2, 2] = -_tmp26 - _tmp28 - _tmp29 - _tmp30
    _out[..., 2, 3] = -_tmp26 + _tmp29 + _tmp31
    _out[..., 2, 4] = _tmp31
    _out[..., 3, 0] = (1/2)*_tmp3*r - _tmp36 - _tmp9
    _out[..., 3, 1] = _tmp10 + _tmp36
    _out[..., 3, 2] = _tmp25*_tmp32 + _tmp27*_tmp34 + _tmp37 + _tmp38
    _out[..., 3, 3] = (1/2)*_tmp32*l1 - _tmp37 - _tmp39
    _out[..., 3, 4] = -_tmp39
    _out[..., 4, 3] = _tmp40 + l1*np.cos(th2)
    _out[..., 4, 4] = _tmp40
    # Total ops: 88
    return _out


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp6 = (1/2)*_tmp4*_tmp5
    _tmp7 = math.cos(phi)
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
    _out = [_tmp11, _tmp12, _tmp11 + _tmp24*math.cos(_tmp14) + _tmp27*math.cos(_tmp25) + _tmp36*math.cos(_tmp28) + _tmp39*math.cos(_tmp38), _tmp12 + _tmp24*math.sin(_tmp14) + _tmp27*math.sin(_tmp25) + _tmp36*math.sin(_tmp28) + _tmp39*math.sin(_tmp38), -_tmp20*l1*math.sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp34)*math.sin(_tmp37), ]
    return _out


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (40)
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
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = _tmp11
    _out[..., 1] = _tmp12
    _out[..., 2] = _tmp11 + _tmp24*np.cos(_tmp14) + _tmp27*np.cos(_tmp25) + _tmp36*np.cos(_tmp28) + _tmp39*np.cos(_tmp38)
    _out[..., 3] = _tmp12 + _tmp24*np.sin(_tmp14) + _tmp27*np.sin(_tmp25) + _tmp36*np.sin(_tmp28) + _tmp39*np.sin(_tmp38)
    _out[..., 4] = -_tmp20*l1*np.sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp34)*np.sin(_tmp37)
    # Total ops: 121
    return _out


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _out = [-l*l1*l2*r**2*(l1*math.cos(th2) + l2*math.cos(th2 + th3))*math.sin(th3)/b, ]
    return _out


def task_det_decoupling(q, eta, p):
    r"""Det Phi (task).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -l*l1*l2*r**2*(l1*np.cos(th2) + l2*np.cos(th2 + th3))*np.sin(th3)/b
    # Total ops: 15
    return _out[..., 0]


def _task_det_factors_single(_q, _eta, _p):
    """task_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _p
    _out = [l, l1, l2, math.sin(th3), r, l1*math.cos(th2) + l2*math.cos(th2 + th3), b, ]
    return _out


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 7).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (7,))
    _out[..., 0] = l
    _out[..., 1] = l1
    _out[..., 2] = l2
    _out[..., 3] = np.sin(th3)
    _out[..., 4] = r
    _out[..., 5] = l1*np.cos(th2) + l2*np.cos(th2 + th3)
    _out[..., 6] = b
    # Total ops: 7
    return _out


def _task_det_factors_D_q_single(_q, _eta, _p):
    """task_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, th3, = _q
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _p
    _tmp0 = l2*math.sin(th2 + th3)
    _out = [[0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, math.cos(th3), ], [0, 0, 0, 0, 0, 0, ], [0, 0, 0, 0, -_tmp0 - l1*math.sin(th2), -_tmp0, ], [0, 0, 0, 0, 0, 0, ], ]
    return _out


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 7, 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, th2, th3, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, l1, _, _, _, _, _, _, _, _, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = l2*np.sin(th2 + th3)
    # Outputs
    _out = np.zeros(_batch + (7, 6))
    _out[..., 3, 5] = np.cos(th3)
    _out[..., 5, 4] = -_tmp0 - l1*np.sin(th2)
    _out[..., 5, 5] = -_tmp0
    # Total ops: 9
    return _out


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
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
    _tmp14 = math.sin(_tmp13)
    _tmp15 = _tmp1*_tmp4
    _tmp16 = _tmp15*l1
    _tmp17 = th1 - th2
    _tmp18 = _tmp17 + phi
    _tmp19 = math.sin(_tmp18)
    _tmp20 = th2 + th3
    _tmp21 = _tmp20 + th1
    _tmp22 = _tmp21 + phi
    _tmp23 = math.sin(_tmp22)
    _tmp24 = _tmp15*l2
    _tmp25 = _tmp18 - th3
    _tmp26 = math.sin(_tmp25)
    _tmp27 = _tmp14*_tmp16 + _tmp16*_tmp19 + _tmp23*_tmp24 + _tmp24*_tmp26
    _tmp28 = (1/2)*l1
    _tmp29 = _tmp14*_tmp28
    _tmp30 = (1/2)*l2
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
    _tmp66 = (1/2)*_tmp54
    _tmp67 = _tmp5*th1_dot
    _tmp68 = _tmp67*theta_r_dot
    _tmp69 = -_tmp4*r*th1_dot*theta_l_dot + _tmp47*_tmp66 + _tmp48*_tmp66 - _tmp50*_tmp53*theta_l_dot*theta_r_dot + _tmp64 + (1/2)*_tmp65 + _tmp68
    _tmp70 = -_tmp59 + _tmp61 - _tmp62 + _tmp69
    _tmp71 = -_tmp70*l1
    _tmp72 = _tmp59 - _tmp61 + _tmp62 + _tmp69
    _tmp73 = -_tmp72*l1
    _tmp74 = th1_dot*th3_dot
    _tmp75 = _tmp5*th3_dot
    _tmp76 = _tmp75*theta_l_dot
    _tmp77 = _tmp75*theta_r_dot
    _tmp78 = th3_dot**2
    _tmp79 = th2_dot*th3_dot
    _tmp80 = (1/2)*_tmp78 + _tmp79
    _tmp81 = l2*(-_tmp70 + _tmp74 - _tmp76 + _tmp77 - _tmp80)
    _tmp82 = l2*(-_tmp72 - _tmp74 + _tmp76 - _tmp77 - _tmp80)
    _tmp83 = math.sin(th2)
    _tmp84 = math.sin(_tmp20)
    _tmp85 = 2*_tmp79
    _tmp86 = math.sin(_tmp12)
    _tmp87 = l1*m2
    _tmp88 = lc1*m1
    _tmp89 = _tmp87 + _tmp88
    _tmp90 = _tmp52*_tmp89
    _tmp91 = _tmp86*_tmp90
    _tmp92 = math.sin(_tmp17)
    _tmp93 = _tmp90*_tmp92
    _tmp94 = math.sin(_tmp21)
    _tmp95 = lc2*m2
    _tmp96 = _tmp52*_tmp95
    _tmp97 = _tmp94*_tmp96
    _tmp98 = _tmp20 - th1
    _tmp99 = math.sin(_tmp98)
    _tmp100 = _tmp96*_tmp99
    _tmp101 = (1/4)*m2
    _tmp102 = (1/2)*I1_xx
    _tmp103 = (1/2)*I1_zz
    _tmp104 = (1/2)*I2_xx
    _tmp105 = (1/2)*I2_zz
    _tmp106 = _tmp53*l**2
    _tmp107 = lc1**2*m1
    _tmp108 = (1/2)*_tmp107
    _tmp109 = l1**2*m2
    _tmp110 = (1/2)*_tmp109
    _tmp111 = lc2**2*m2
    _tmp112 = (1/2)*_tmp111
    _tmp113 = I0_zz*_tmp53 + It_zz*_tmp53 + _tmp102*_tmp53 + _tmp103*_tmp53 + _tmp104*_tmp53 + _tmp105*_tmp53 + _tmp106*m1 + _tmp106*m2 + _tmp106*mt + _tmp108*_tmp53 + _tmp110*_tmp53 + _tmp112*_tmp53
    _tmp114 = -I2_xx + I2_zz + _tmp111
    _tmp115 = 2*th2
    _tmp116 = _tmp115 + 2*th3
    _tmp117 = math.cos(_tmp116)
    _tmp118 = (1/2)*_tmp114*_tmp117
    _tmp119 = _tmp107 + _tmp109
    _tmp120 = -I1_xx + I1_zz + _tmp119
    _tmp121 = math.cos(_tmp115)
    _tmp122 = (1/2)*_tmp120*_tmp121
    _tmp123 = math.sin(_tmp115)
    _tmp124 = I1_xz*_tmp123
    _tmp125 = math.sin(_tmp116)
    _tmp126 = I2_xz*_tmp125
    _tmp127 = _tmp89*math.cos(_tmp12)
    _tmp128 = _tmp89*math.cos(_tmp17)
    _tmp129 = _tmp95*math.cos(_tmp21)
    _tmp130 = _tmp95*math.cos(_tmp98)
    _tmp131 = math.cos(th3)
    _tmp132 = _tmp87*lc2
    _tmp133 = _tmp131*_tmp132
    _tmp134 = _tmp115 + th3
    _tmp135 = _tmp132*math.cos(_tmp134)
    _tmp136 = _tmp124*_tmp54 + _tmp126*_tmp54 + _tmp127*_tmp55 + _tmp128*_tmp55 + _tmp129*_tmp55 + _tmp130*_tmp55 + _tmp133*_tmp54 + _tmp135*_tmp54
    _tmp137 = _tmp118*_tmp54 + _tmp122*_tmp54 + _tmp136 + _tmp50*(_tmp101 + _tmp113 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt)
    _tmp138 = -_tmp114
    _tmp139 = -_tmp120
    _tmp140 = (1/2)*_tmp117*_tmp138*_tmp50*_tmp53 + (1/2)*_tmp121*_tmp139*_tmp50*_tmp53 - _tmp136 + _tmp50*(-_tmp113 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp141 = _tmp101*lc2*r
    _tmp142 = _tmp141*_tmp94
    _tmp143 = (1/4)*r
    _tmp144 = _tmp143*_tmp89
    _tmp145 = _tmp144*_tmp86
    _tmp146 = _tmp141*_tmp99
    _tmp147 = _tmp15*l
    _tmp148 = _tmp130*_tmp147
    _tmp149 = -_tmp146 + _tmp148
    _tmp150 = _tmp144*_tmp92
    _tmp151 = _tmp128*_tmp147
    _tmp152 = _tmp150 + _tmp151
    _tmp153 = It_zz + _tmp102 + _tmp103 + _tmp104 + _tmp105 + _tmp108 + _tmp110 + _tmp112
    _tmp154 = _tmp127*_tmp147
    _tmp155 = _tmp129*_tmp147
    _tmp156 = _tmp124*_tmp5 + _tmp126*_tmp5 + _tmp133*_tmp5 + _tmp135*_tmp5 + _tmp153*_tmp5 + _tmp154 + _tmp155
    _tmp157 = (1/2)*_tmp117*_tmp138*_tmp4*r + (1/2)*_tmp121*_tmp139*_tmp4*r - _tmp142 - _tmp145 - _tmp149 - _tmp152 - _tmp156
    _tmp158 = -_tmp145
    _tmp159 = -_tmp142
    _tmp160 = I2_xy*_tmp84
    _tmp161 = I2_yz*_tmp45
    _tmp162 = -_tmp155 + _tmp160*_tmp5 + _tmp161*_tmp5
    _tmp163 = _tmp149 + _tmp159 + _tmp162
    _tmp164 = I1_xy*_tmp83
    _tmp165 = I1_yz*_tmp43
    _tmp166 = -_tmp154 + _tmp164*_tmp5 + _tmp165*_tmp5
    _tmp167 = _tmp152 + _tmp158 + _tmp163 + _tmp166
    _tmp168 = _tmp146 + _tmp148
    _tmp169 = -_tmp150 + _tmp151
    _tmp170 = _tmp114*_tmp117*_tmp15 + _tmp120*_tmp121*_tmp15 + _tmp156 + _tmp158 + _tmp159 + _tmp168 + _tmp169
    _tmp171 = _tmp142 + _tmp162 + _tmp168
    _tmp172 = -_tmp145 - _tmp166 - _tmp169 - _tmp171
    _tmp173 = -_tmp171
    _tmp174 = _tmp160 + _tmp161
    _tmp175 = -_tmp164 - _tmp165 - _tmp174
    _tmp176 = -_tmp174
    _tmp177 = I2_yy + _tmp111
    _tmp178 = _tmp133 + _tmp177
    _tmp179 = 2*l
    _tmp180 = _tmp129 + _tmp130
    _tmp181 = _tmp127 + _tmp128 + _tmp180
    _tmp182 = _tmp179*(m1 + m2 + mt) + _tmp181
    _tmp183 = -2*_tmp182*_tmp50*_tmp53*theta_l_dot*theta_r_dot
    _tmp184 = 2*_tmp182*_tmp54
    _tmp185 = I2_xy*_tmp45
    _tmp186 = 4*_tmp4
    _tmp187 = _tmp185*_tmp186
    _tmp188 = I2_yz*_tmp186*_tmp84
    _tmp189 = _tmp179*_tmp4
    _tmp190 = _tmp189*_tmp95
    _tmp191 = _tmp190*_tmp94
    _tmp192 = _tmp190*_tmp99
    _tmp193 = -_tmp191 + _tmp192
    _tmp194 = -_tmp187 + _tmp188 + _tmp193
    _tmp195 = _tmp180 + _tmp194
    _tmp196 = _tmp189*_tmp89
    _tmp197 = _tmp196*_tmp86
    _tmp198 = _tmp196*_tmp92
    _tmp199 = -_tmp198
    _tmp200 = _tmp181 - _tmp197 + _tmp199
    _tmp201 = _tmp193 + _tmp200
    _tmp202 = 2*_tmp4
    _tmp203 = math.sin(th3)
    _tmp204 = _tmp132*_tmp203
    _tmp205 = _tmp132*math.sin(_tmp134)
    _tmp206 = I2_xz*_tmp117
    _tmp207 = _tmp114*_tmp125
    _tmp208 = -_tmp186*_tmp206 + _tmp191 + _tmp192 + _tmp202*_tmp207
    _tmp209 = _tmp202*_tmp204 + _tmp202*_tmp205 + _tmp208
    _tmp210 = -_tmp129 + _tmp130
    _tmp211 = _tmp209 + _tmp210
    _tmp212 = I1_xy*_tmp43
    _tmp213 = _tmp186*_tmp212
    _tmp214 = I1_yz*_tmp186*_tmp83
    _tmp215 = I1_xz*_tmp121
    _tmp216 = _tmp120*_tmp123
    _tmp217 = _tmp186*_tmp205 - _tmp186*_tmp215 + _tmp197 + _tmp199 + _tmp202*_tmp216 + _tmp208
    _tmp218 = -_tmp127 + _tmp128 + _tmp210 + _tmp217
    _tmp219 = _tmp191 - _tmp192
    _tmp220 = _tmp187 - _tmp188 + _tmp219
    _tmp221 = _tmp180 + _tmp220
    _tmp222 = _tmp181 + _tmp197 + _tmp198
    _tmp223 = _tmp219 + _tmp222
    _tmp224 = _tmp129 - _tmp130
    _tmp225 = _tmp209 + _tmp224
    _tmp226 = _tmp127 - _tmp128 + _tmp217 + _tmp224
    _tmp227 = -I2_yz*_tmp84 + _tmp185
    _tmp228 = -_tmp227
    _tmp229 = theta_l_dot*theta_r_dot
    _tmp230 = -2*_tmp206 + _tmp207
    _tmp231 = _tmp204 + _tmp205 + _tmp230
    _tmp232 = 2*_tmp205 - 2*_tmp215 + _tmp216 + _tmp230
    _tmp233 = (1/4)*_tmp51
    _tmp234 = _tmp233*_tmp47
    _tmp235 = _tmp233*_tmp48
    _tmp236 = _tmp67*theta_l_dot
    _tmp237 = _tmp89*l
    _tmp238 = _tmp95*l
    _tmp239 = _tmp238*_tmp94 + _tmp238*_tmp99
    _tmp240 = _tmp229*_tmp54
    _Phi = [[_tmp8, _tmp2 - _tmp7, 0, 0, 0, ], [-_tmp10 + _tmp9, _tmp11, 0, 0, 0, ], [_tmp27 + _tmp8, (1/2)*_tmp0*r - _tmp27 - _tmp7, -_tmp29 - _tmp31 - _tmp32 - _tmp33, -_tmp29 + _tmp32 + _tmp34, _tmp34, ], [-_tmp10 + (1/2)*_tmp3*r - _tmp39, _tmp11 + _tmp39, _tmp28*_tmp35 + _tmp30*_tmp37 + _tmp40 + _tmp41, (1/2)*_tmp35*l1 - _tmp40 - _tmp42, -_tmp42, ], [0, 0, 0, _tmp44 + _tmp46, _tmp46, ], ]
    _drift = [_tmp57, _tmp58, _tmp35*_tmp73 + _tmp36*_tmp71 + _tmp37*_tmp82 + _tmp38*_tmp81 + _tmp57, _tmp14*_tmp73 + _tmp19*_tmp71 + _tmp23*_tmp82 + _tmp26*_tmp81 + _tmp58, -_tmp65*_tmp83*l1 - _tmp84*l2*(_tmp65 + _tmp78 + _tmp85), ]
    _Mr = [[-_tmp100 + _tmp137 + _tmp91 + _tmp93 + _tmp97, _tmp140, _tmp157, _tmp167, _tmp163, ], [_tmp140, _tmp100 + _tmp137 - _tmp91 - _tmp93 - _tmp97, _tmp170, _tmp172, _tmp173, ], [_tmp157, _tmp170, _tmp118 + _tmp122 + _tmp124 + _tmp126 + _tmp133 + _tmp135 + _tmp153, _tmp175, _tmp176, ], [_tmp167, _tmp172, _tmp175, I1_yy + _tmp119 + 2*_tmp133 + _tmp177, _tmp178, ], [_tmp163, _tmp173, _tmp176, _tmp178, _tmp177, ], ]
    _Vr = [_tmp143*(-_tmp183 - _tmp184*_tmp48 - _tmp195*_tmp78 - _tmp195*_tmp85 + 2*_tmp201*_tmp4*r*th1_dot*theta_l_dot - _tmp201*_tmp63 - 2*_tmp201*_tmp68 + 2*_tmp211*_tmp4*r*th3_dot*theta_r_dot - 2*_tmp211*_tmp76 + 2*_tmp211*th1_dot*th3_dot + 2*_tmp218*_tmp4*r*th2_dot*theta_r_dot - 2*_tmp218*_tmp61 + 2*_tmp218*th1_dot*th2_dot - _tmp65*(_tmp194 + _tmp200 - _tmp213 + _tmp214)), _tmp143*(-_tmp183 - _tmp184*_tmp47 - _tmp221*_tmp78 - _tmp221*_tmp85 + 2*_tmp223*_tmp4*r*th1_dot*theta_l_dot - _tmp223*_tmp63 - 2*_tmp223*_tmp68 + 2*_tmp225*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp225*_tmp74 - 2*_tmp225*_tmp77 + 2*_tmp226*_tmp4*r*th2_dot*theta_l_dot - 2*_tmp226*_tmp59 - 2*_tmp226*_tmp62 - _tmp65*(_tmp213 - _tmp214 + _tmp220 + _tmp222)), -_tmp201*_tmp234 + _tmp223*_tmp235 + _tmp228*_tmp78 + _tmp228*_tmp85 + 2*_tmp229*_tmp55*(-_tmp131*_tmp43*_tmp95 + _tmp203*_tmp83*lc2*m2 - _tmp43*_tmp88 - _tmp44*m2)*math.sin(th1) - _tmp231*_tmp74 + _tmp231*_tmp76 - _tmp231*_tmp77 - _tmp232*_tmp59 + _tmp232*_tmp61 - _tmp232*_tmp62 + _tmp65*(I1_yz*_tmp83 - _tmp212 - _tmp227), -_tmp204*_tmp78 - _tmp204*_tmp85 + (1/4)*_tmp218*_tmp4*_tmp47*_tmp50 + (1/4)*_tmp226*_tmp4*_tmp48*_tmp50 - _tmp232*_tmp236 + _tmp232*_tmp4*r*th1_dot*theta_r_dot + (1/2)*_tmp232*_tmp63 - _tmp240*(_tmp232 + _tmp237*_tmp86 - _tmp237*_tmp92 + _tmp239), _tmp204*_tmp65 + _tmp211*_tmp234 + _tmp225*_tmp235 - _tmp231*_tmp236 + _tmp231*_tmp64 + _tmp231*_tmp68 - _tmp240*(_tmp231 + _tmp239), ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _a0_2 = _Phi[0][2]
    _a0_3 = _Phi[0][3]
    _a0_4 = _Phi[0][4]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _a1_2 = _Phi[1][2]
    _a1_3 = _Phi[1][3]
    _a1_4 = _Phi[1][4]
    _b1_0 = _e[1]
    _a2_0 = _Phi[2][0]
    _a2_1 = _Phi[2][1]
    _a2_2 = _Phi[2][2]
    _a2_3 = _Phi[2][3]
    _a2_4 = _Phi[2][4]
    _b2_0 = _e[2]
    _a3_0 = _Phi[3][0]
    _a3_1 = _Phi[3][1]
    _a3_2 = _Phi[3][2]
    _a3_3 = _Phi[3][3]
    _a3_4 = _Phi[3][4]
    _b3_0 = _e[3]
    _a4_0 = _Phi[4][0]
    _a4_1 = _Phi[4][1]
    _a4_2 = _Phi[4][2]
    _a4_3 = _Phi[4][3]
    _a4_4 = _Phi[4][4]
    _b4_0 = _e[4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a1_1*_a1_2
    _s128 = _a1_3*_a2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _a1_1*_a2_2
    _s132 = _a2_1*_a2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _a1_1*_a4_2
    _s136 = _a2_1*_a4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _a0_2*_a1_1
    _s139 = _a0_3*_a2_1 + _s138
    _s140 = _a2_3 + _a4_4
    _s141 = -_s140
    _s142 = _a1_3*_a2_2
    _s143 = _a1_4*_a4_2
    _s144 = _s142 + _s143
    _s145 = _a2_4*_a4_3
    _s146 = -_a2_3*_a4_4 + _s145
    _s147 = -_a1_2*_s141 - _s144 - _s146
    _s148 = _a2_2*_a2_3
    _s149 = _a2_2*_a4_3
    _s150 = _a2_3*_a4_4 - _s145
    _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144
    _s152 = -_a1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _a1_1*_a3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _a1_3*_a3_2 + _s143
    _s158 = -_a1_2*_s22 - _s157 - _s27
    _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22
    _s160 = -_a1_2 - _s21
    _s161 = _a1_4*_a3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _a2_4*_a3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _a3_1*_a3_4
    _s168 = _a2_1*_a3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _a2_3 + _a3_4
    _s171 = -_s170
    _s172 = _a1_4*_a3_2 + _s142
    _s173 = _a2_4*_a3_3
    _s174 = -_a2_3*_a3_4 + _s173
    _s175 = -_a1_2*_s171 - _s172 - _s174
    _s176 = _a2_4*_a3_2
    _s177 = _a2_2*_a3_3
    _s178 = _a2_3*_a3_4 - _s173
    _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172
    _s180 = -_a1_2 - _s170
    _s181 = _a1_0*_a1_2
    _s182 = _s181 + _s20
    _s183 = _a1_0*_a3_2
    _s184 = _s183 + _s8
    _s185 = _a1_0*_a4_2
    _s186 = _s12 + _s185
    _s187 = _a0_2*_a1_0
    _s188 = _a0_3*_a3_0
    _s189 = _a0_4*_a4_0
    _s190 = _s188 + _s189
    _s191 = _a1_4*_a3_0
    _s192 = _a1_3*_a2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _a2_4*_a3_0
    _s196 = _a2_0*_a2_3
    _s197 = _a1_0*_a2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _a3_0*_a3_4
    _s200 = _a2_0*_a3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = _a0_4*_a3_0
    _s203 = _a0_3*_a2_0
    _s204 = _s187 + _s203
    _s205 = _a0_2*_a2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _a2_0*_a4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _a0_1*_a2_0
    _s211 = _a1_0*_a1_1
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _a1_0*_a2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _a1_0*_a4_1
    _s218 = _s208 + _s217
    _s219 = _a0_1*_a1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _a1_0*_a3_1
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
    _s234 = _a0_2*_a3_0
    _s235 = _s189 + _s234
    _s236 = _a1_2*_a3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _a2_2 + _a3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _a2_2 + _a4_4
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _a0_3*_a4_0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _a2_2 + _a4_3
    _s261 = -_s260
    _s262 = _a2_3*_a4_2
    _s263 = _a1_3*_a4_1
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _a2_2 + _a3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _uu = [_inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169))), _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201))), _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174))), _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247))), _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274))), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def task_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task).

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _split(_p)
    # Intermediate terms (241)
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
    _tmp66 = (1/2)*_tmp54
    _tmp67 = _tmp5*th1_dot
    _tmp68 = _tmp67*theta_r_dot
    _tmp69 = -_tmp4*r*th1_dot*theta_l_dot + _tmp47*_tmp66 + _tmp48*_tmp66 - _tmp50*_tmp53*theta_l_dot*theta_r_dot + _tmp64 + (1/2)*_tmp65 + _tmp68
    _tmp70 = -_tmp59 + _tmp61 - _tmp62 + _tmp69
    _tmp71 = -_tmp70*l1
    _tmp72 = _tmp59 - _tmp61 + _tmp62 + _tmp69
    _tmp73 = -_tmp72*l1
    _tmp74 = th1_dot*th3_dot
    _tmp75 = _tmp5*th3_dot
    _tmp76 = _tmp75*theta_l_dot
    _tmp77 = _tmp75*theta_r_dot
    _tmp78 = th3_dot**2
    _tmp79 = th2_dot*th3_dot
    _tmp80 = (1/2)*_tmp78 + _tmp79
    _tmp81 = l2*(-_tmp70 + _tmp74 - _tmp76 + _tmp77 - _tmp80)
    _tmp82 = l2*(-_tmp72 - _tmp74 + _tmp76 - _tmp77 - _tmp80)
    _tmp83 = np.sin(th2)
    _tmp84 = np.sin(_tmp20)
    _tmp85 = 2*_tmp79
    _tmp86 = np.sin(_tmp12)
    _tmp87 = l1*m2
    _tmp88 = lc1*m1
    _tmp89 = _tmp87 + _tmp88
    _tmp90 = _tmp52*_tmp89
    _tmp91 = _tmp86*_tmp90
    _tmp92 = np.sin(_tmp17)
    _tmp93 = _tmp90*_tmp92
    _tmp94 = np.sin(_tmp21)
    _tmp95 = lc2*m2
    _tmp96 = _tmp52*_tmp95
    _tmp97 = _tmp94*_tmp96
    _tmp98 = _tmp20 - th1
    _tmp99 = np.sin(_tmp98)
    _tmp100 = _tmp96*_tmp99
    _tmp101 = (1/4)*m2
    _tmp102 = (1/2)*I1_xx
    _tmp103 = (1/2)*I1_zz
    _tmp104 = (1/2)*I2_xx
    _tmp105 = (1/2)*I2_zz
    _tmp106 = _tmp53*l**2
    _tmp107 = lc1**2*m1
    _tmp108 = (1/2)*_tmp107
    _tmp109 = l1**2*m2
    _tmp110 = (1/2)*_tmp109
    _tmp111 = lc2**2*m2
    _tmp112 = (1/2)*_tmp111
    _tmp113 = I0_zz*_tmp53 + It_zz*_tmp53 + _tmp102*_tmp53 + _tmp103*_tmp53 + _tmp104*_tmp53 + _tmp105*_tmp53 + _tmp106*m1 + _tmp106*m2 + _tmp106*mt + _tmp108*_tmp53 + _tmp110*_tmp53 + _tmp112*_tmp53
    _tmp114 = -I2_xx + I2_zz + _tmp111
    _tmp115 = 2*th2
    _tmp116 = _tmp115 + 2*th3
    _tmp117 = np.cos(_tmp116)
    _tmp118 = (1/2)*_tmp114*_tmp117
    _tmp119 = _tmp107 + _tmp109
    _tmp120 = -I1_xx + I1_zz + _tmp119
    _tmp121 = np.cos(_tmp115)
    _tmp122 = (1/2)*_tmp120*_tmp121
    _tmp123 = np.sin(_tmp115)
    _tmp124 = I1_xz*_tmp123
    _tmp125 = np.sin(_tmp116)
    _tmp126 = I2_xz*_tmp125
    _tmp127 = _tmp89*np.cos(_tmp12)
    _tmp128 = _tmp89*np.cos(_tmp17)
    _tmp129 = _tmp95*np.cos(_tmp21)
    _tmp130 = _tmp95*np.cos(_tmp98)
    _tmp131 = np.cos(th3)
    _tmp132 = _tmp87*lc2
    _tmp133 = _tmp131*_tmp132
    _tmp134 = _tmp115 + th3
    _tmp135 = _tmp132*np.cos(_tmp134)
    _tmp136 = _tmp124*_tmp54 + _tmp126*_tmp54 + _tmp127*_tmp55 + _tmp128*_tmp55 + _tmp129*_tmp55 + _tmp130*_tmp55 + _tmp133*_tmp54 + _tmp135*_tmp54
    _tmp137 = _tmp118*_tmp54 + _tmp122*_tmp54 + _tmp136 + _tmp50*(_tmp101 + _tmp113 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt)
    _tmp138 = -_tmp114
    _tmp139 = -_tmp120
    _tmp140 = (1/2)*_tmp117*_tmp138*_tmp50*_tmp53 + (1/2)*_tmp121*_tmp139*_tmp50*_tmp53 - _tmp136 + _tmp50*(-_tmp113 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp141 = _tmp101*lc2*r
    _tmp142 = _tmp141*_tmp94
    _tmp143 = (1/4)*r
    _tmp144 = _tmp143*_tmp89
    _tmp145 = _tmp144*_tmp86
    _tmp146 = _tmp141*_tmp99
    _tmp147 = _tmp15*l
    _tmp148 = _tmp130*_tmp147
    _tmp149 = -_tmp146 + _tmp148
    _tmp150 = _tmp144*_tmp92
    _tmp151 = _tmp128*_tmp147
    _tmp152 = _tmp150 + _tmp151
    _tmp153 = It_zz + _tmp102 + _tmp103 + _tmp104 + _tmp105 + _tmp108 + _tmp110 + _tmp112
    _tmp154 = _tmp127*_tmp147
    _tmp155 = _tmp129*_tmp147
    _tmp156 = _tmp124*_tmp5 + _tmp126*_tmp5 + _tmp133*_tmp5 + _tmp135*_tmp5 + _tmp153*_tmp5 + _tmp154 + _tmp155
    _tmp157 = (1/2)*_tmp117*_tmp138*_tmp4*r + (1/2)*_tmp121*_tmp139*_tmp4*r - _tmp142 - _tmp145 - _tmp149 - _tmp152 - _tmp156
    _tmp158 = -_tmp145
    _tmp159 = -_tmp142
    _tmp160 = I2_xy*_tmp84
    _tmp161 = I2_yz*_tmp45
    _tmp162 = -_tmp155 + _tmp160*_tmp5 + _tmp161*_tmp5
    _tmp163 = _tmp149 + _tmp159 + _tmp162
    _tmp164 = I1_xy*_tmp83
    _tmp165 = I1_yz*_tmp43
    _tmp166 = -_tmp154 + _tmp164*_tmp5 + _tmp165*_tmp5
    _tmp167 = _tmp152 + _tmp158 + _tmp163 + _tmp166
    _tmp168 = _tmp146 + _tmp148
    _tmp169 = -_tmp150 + _tmp151
    _tmp170 = _tmp114*_tmp117*_tmp15 + _tmp120*_tmp121*_tmp15 + _tmp156 + _tmp158 + _tmp159 + _tmp168 + _tmp169
    _tmp171 = _tmp142 + _tmp162 + _tmp168
    _tmp172 = -_tmp145 - _tmp166 - _tmp169 - _tmp171
    _tmp173 = -_tmp171
    _tmp174 = _tmp160 + _tmp161
    _tmp175 = -_tmp164 - _tmp165 - _tmp174
    _tmp176 = -_tmp174
    _tmp177 = I2_yy + _tmp111
    _tmp178 = _tmp133 + _tmp177
    _tmp179 = 2*l
    _tmp180 = _tmp129 + _tmp130
    _tmp181 = _tmp127 + _tmp128 + _tmp180
    _tmp182 = _tmp179*(m1 + m2 + mt) + _tmp181
    _tmp183 = -2*_tmp182*_tmp50*_tmp53*theta_l_dot*theta_r_dot
    _tmp184 = 2*_tmp182*_tmp54
    _tmp185 = I2_xy*_tmp45
    _tmp186 = 4*_tmp4
    _tmp187 = _tmp185*_tmp186
    _tmp188 = I2_yz*_tmp186*_tmp84
    _tmp189 = _tmp179*_tmp4
    _tmp190 = _tmp189*_tmp95
    _tmp191 = _tmp190*_tmp94
    _tmp192 = _tmp190*_tmp99
    _tmp193 = -_tmp191 + _tmp192
    _tmp194 = -_tmp187 + _tmp188 + _tmp193
    _tmp195 = _tmp180 + _tmp194
    _tmp196 = _tmp189*_tmp89
    _tmp197 = _tmp196*_tmp86
    _tmp198 = _tmp196*_tmp92
    _tmp199 = -_tmp198
    _tmp200 = _tmp181 - _tmp197 + _tmp199
    _tmp201 = _tmp193 + _tmp200
    _tmp202 = 2*_tmp4
    _tmp203 = np.sin(th3)
    _tmp204 = _tmp132*_tmp203
    _tmp205 = _tmp132*np.sin(_tmp134)
    _tmp206 = I2_xz*_tmp117
    _tmp207 = _tmp114*_tmp125
    _tmp208 = -_tmp186*_tmp206 + _tmp191 + _tmp192 + _tmp202*_tmp207
    _tmp209 = _tmp202*_tmp204 + _tmp202*_tmp205 + _tmp208
    _tmp210 = -_tmp129 + _tmp130
    _tmp211 = _tmp209 + _tmp210
    _tmp212 = I1_xy*_tmp43
    _tmp213 = _tmp186*_tmp212
    _tmp214 = I1_yz*_tmp186*_tmp83
    _tmp215 = I1_xz*_tmp121
    _tmp216 = _tmp120*_tmp123
    _tmp217 = _tmp186*_tmp205 - _tmp186*_tmp215 + _tmp197 + _tmp199 + _tmp202*_tmp216 + _tmp208
    _tmp218 = -_tmp127 + _tmp128 + _tmp210 + _tmp217
    _tmp219 = _tmp191 - _tmp192
    _tmp220 = _tmp187 - _tmp188 + _tmp219
    _tmp221 = _tmp180 + _tmp220
    _tmp222 = _tmp181 + _tmp197 + _tmp198
    _tmp223 = _tmp219 + _tmp222
    _tmp224 = _tmp129 - _tmp130
    _tmp225 = _tmp209 + _tmp224
    _tmp226 = _tmp127 - _tmp128 + _tmp217 + _tmp224
    _tmp227 = -I2_yz*_tmp84 + _tmp185
    _tmp228 = -_tmp227
    _tmp229 = theta_l_dot*theta_r_dot
    _tmp230 = -2*_tmp206 + _tmp207
    _tmp231 = _tmp204 + _tmp205 + _tmp230
    _tmp232 = 2*_tmp205 - 2*_tmp215 + _tmp216 + _tmp230
    _tmp233 = (1/4)*_tmp51
    _tmp234 = _tmp233*_tmp47
    _tmp235 = _tmp233*_tmp48
    _tmp236 = _tmp67*theta_l_dot
    _tmp237 = _tmp89*l
    _tmp238 = _tmp95*l
    _tmp239 = _tmp238*_tmp94 + _tmp238*_tmp99
    _tmp240 = _tmp229*_tmp54
    # Outputs
    _Phi = np.zeros(_batch + (5, 5))
    _Phi[..., 0, 0] = _tmp8
    _Phi[..., 0, 1] = _tmp2 - _tmp7
    _Phi[..., 1, 0] = -_tmp10 + _tmp9
    _Phi[..., 1, 1] = _tmp11
    _Phi[..., 2, 0] = _tmp27 + _tmp8
    _Phi[..., 2, 1] = (1/2)*_tmp0*r - _tmp27 - _tmp7
    _Phi[..., 2, 2] = -_tmp29 - _tmp31 - _tmp32 - _tmp33
    _Phi[..., 2, 3] = -_tmp29 + _tmp32 + _tmp34
    _Phi[..., 2, 4] = _tmp34
    _Phi[..., 3, 0] = -_tmp10 + (1/2)*_tmp3*r - _tmp39
    _Phi[..., 3, 1] = _tmp11 + _tmp39
    _Phi[..., 3, 2] = _tmp28*_tmp35 + _tmp30*_tmp37 + _tmp40 + _tmp41
    _Phi[..., 3, 3] = (1/2)*_tmp35*l1 - _tmp40 - _tmp42
    _Phi[..., 3, 4] = -_tmp42
    _Phi[..., 4, 3] = _tmp44 + _tmp46
    _Phi[..., 4, 4] = _tmp46
    _drift = np.zeros(_batch + (5,))
    _drift[..., 0] = _tmp57
    _drift[..., 1] = _tmp58
    _drift[..., 2] = _tmp35*_tmp73 + _tmp36*_tmp71 + _tmp37*_tmp82 + _tmp38*_tmp81 + _tmp57
    _drift[..., 3] = _tmp14*_tmp73 + _tmp19*_tmp71 + _tmp23*_tmp82 + _tmp26*_tmp81 + _tmp58
    _drift[..., 4] = -_tmp65*_tmp83*l1 - _tmp84*l2*(_tmp65 + _tmp78 + _tmp85)
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = -_tmp100 + _tmp137 + _tmp91 + _tmp93 + _tmp97
    _Mr[..., 0, 1] = _tmp140
    _Mr[..., 0, 2] = _tmp157
    _Mr[..., 0, 3] = _tmp167
    _Mr[..., 0, 4] = _tmp163
    _Mr[..., 1, 0] = _tmp140
    _Mr[..., 1, 1] = _tmp100 + _tmp137 - _tmp91 - _tmp93 - _tmp97
    _Mr[..., 1, 2] = _tmp170
    _Mr[..., 1, 3] = _tmp172
    _Mr[..., 1, 4] = _tmp173
    _Mr[..., 2, 0] = _tmp157
    _Mr[..., 2, 1] = _tmp170
    _Mr[..., 2, 2] = _tmp118 + _tmp122 + _tmp124 + _tmp126 + _tmp133 + _tmp135 + _tmp153
    _Mr[..., 2, 3] = _tmp175
    _Mr[..., 2, 4] = _tmp176
    _Mr[..., 3, 0] = _tmp167
    _Mr[..., 3, 1] = _tmp172
    _Mr[..., 3, 2] = _tmp175
    _Mr[..., 3, 3] = I1_yy + _tmp119 + 2*_tmp133 + _tmp177
    _Mr[..., 3, 4] = _tmp178
    _Mr[..., 4, 0] = _tmp163
    _Mr[..., 4, 1] = _tmp173
    _Mr[..., 4, 2] = _tmp176
    _Mr[..., 4, 3] = _tmp178
    _Mr[..., 4, 4] = _tmp177
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = _tmp143*(-_tmp183 - _tmp184*_tmp48 - _tmp195*_tmp78 - _tmp195*_tmp85 + 2*_tmp201*_tmp4*r*th1_dot*theta_l_dot - _tmp201*_tmp63 - 2*_tmp201*_tmp68 + 2*_tmp211*_tmp4*r*th3_dot*theta_r_dot - 2*_tmp211*_tmp76 + 2*_tmp211*th1_dot*th3_dot + 2*_tmp218*_tmp4*r*th2_dot*theta_r_dot - 2*_tmp218*_tmp61 + 2*_tmp218*th1_dot*th2_dot - _tmp65*(_tmp194 + _tmp200 - _tmp213 + _tmp214))
    _Vr[..., 1] = _tmp143*(-_tmp183 - _tmp184*_tmp47 - _tmp221*_tmp78 - _tmp221*_tmp85 + 2*_tmp223*_tmp4*r*th1_dot*theta_l_dot - _tmp223*_tmp63 - 2*_tmp223*_tmp68 + 2*_tmp225*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp225*_tmp74 - 2*_tmp225*_tmp77 + 2*_tmp226*_tmp4*r*th2_dot*theta_l_dot - 2*_tmp226*_tmp59 - 2*_tmp226*_tmp62 - _tmp65*(_tmp213 - _tmp214 + _tmp220 + _tmp222))
    _Vr[..., 2] = -_tmp201*_tmp234 + _tmp223*_tmp235 + _tmp228*_tmp78 + _tmp228*_tmp85 + 2*_tmp229*_tmp55*(-_tmp131*_tmp43*_tmp95 + _tmp203*_tmp83*lc2*m2 - _tmp43*_tmp88 - _tmp44*m2)*np.sin(th1) - _tmp231*_tmp74 + _tmp231*_tmp76 - _tmp231*_tmp77 - _tmp232*_tmp59 + _tmp232*_tmp61 - _tmp232*_tmp62 + _tmp65*(I1_yz*_tmp83 - _tmp212 - _tmp227)
    _Vr[..., 3] = -_tmp204*_tmp78 - _tmp204*_tmp85 + (1/4)*_tmp218*_tmp4*_tmp47*_tmp50 + (1/4)*_tmp226*_tmp4*_tmp48*_tmp50 - _tmp232*_tmp236 + _tmp232*_tmp4*r*th1_dot*theta_r_dot + (1/2)*_tmp232*_tmp63 - _tmp240*(_tmp232 + _tmp237*_tmp86 - _tmp237*_tmp92 + _tmp239)
    _Vr[..., 4] = _tmp204*_tmp65 + _tmp211*_tmp234 + _tmp225*_tmp235 - _tmp231*_tmp236 + _tmp231*_tmp64 + _tmp231*_tmp68 - _tmp240*(_tmp231 + _tmp239)
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_Phi.reshape(_batch + (25,)))
    _b0_0, _b1_0, _b2_0, _b3_0, _b4_0, = _split(_e.reshape(_batch + (5,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a1_1*_a1_2
    _s128 = _a1_3*_a2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _a1_1*_a2_2
    _s132 = _a2_1*_a2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _a1_1*_a4_2
    _s136 = _a2_1*_a4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _a0_2*_a1_1
    _s139 = _a0_3*_a2_1 + _s138
    _s140 = _a2_3 + _a4_4
    _s141 = -_s140
    _s142 = _a1_3*_a2_2
    _s143 = _a1_4*_a4_2
    _s144 = _s142 + _s143
    _s145 = _a2_4*_a4_3
    _s146 = -_a2_3*_a4_4 + _s145
    _s147 = -_a1_2*_s141 - _s144 - _s146
    _s148 = _a2_2*_a2_3
    _s149 = _a2_2*_a4_3
    _s150 = _a2_3*_a4_4 - _s145
    _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144
    _s152 = -_a1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _a1_1*_a3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _a1_3*_a3_2 + _s143
    _s158 = -_a1_2*_s22 - _s157 - _s27
    _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22
    _s160 = -_a1_2 - _s21
    _s161 = _a1_4*_a3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _a2_4*_a3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _a3_1*_a3_4
    _s168 = _a2_1*_a3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _a2_3 + _a3_4
    _s171 = -_s170
    _s172 = _a1_4*_a3_2 + _s142
    _s173 = _a2_4*_a3_3
    _s174 = -_a2_3*_a3_4 + _s173
    _s175 = -_a1_2*_s171 - _s172 - _s174
    _s176 = _a2_4*_a3_2
    _s177 = _a2_2*_a3_3
    _s178 = _a2_3*_a3_4 - _s173
    _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172
    _s180 = -_a1_2 - _s170
    _s181 = _a1_0*_a1_2
    _s182 = _s181 + _s20
    _s183 = _a1_0*_a3_2
    _s184 = _s183 + _s8
    _s185 = _a1_0*_a4_2
    _s186 = _s12 + _s185
    _s187 = _a0_2*_a1_0
    _s188 = _a0_3*_a3_0
    _s189 = _a0_4*_a4_0
    _s190 = _s188 + _s189
    _s191 = _a1_4*_a3_0
    _s192 = _a1_3*_a2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _a2_4*_a3_0
    _s196 = _a2_0*_a2_3
    _s197 = _a1_0*_a2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _a3_0*_a3_4
    _s200 = _a2_0*_a3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = _a0_4*_a3_0
    _s203 = _a0_3*_a2_0
    _s204 = _s187 + _s203
    _s205 = _a0_2*_a2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _a2_0*_a4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _a0_1*_a2_0
    _s211 = _a1_0*_a1_1
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _a1_0*_a2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _a1_0*_a4_1
    _s218 = _s208 + _s217
    _s219 = _a0_1*_a1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _a1_0*_a3_1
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
    _s234 = _a0_2*_a3_0
    _s235 = _s189 + _s234
    _s236 = _a1_2*_a3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _a2_2 + _a3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _a2_2 + _a4_4
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _a0_3*_a4_0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _a2_2 + _a4_3
    _s261 = -_s260
    _s262 = _a2_3*_a4_2
    _s263 = _a1_3*_a4_1
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _a2_2 + _a3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _uu = np.zeros(_batch + (5,))
    _uu[..., 0] = _inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169)))
    _uu[..., 1] = _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201)))
    _uu[..., 2] = _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174)))
    _uu[..., 3] = _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247)))
    _uu[..., 4] = _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274)))
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 725
    return _out


def _task_operational_mass_single(_q, _p):
    """task_operational_mass for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
    _tmp11 = th1 + th2
    _tmp12 = _tmp11 + phi
    _tmp13 = math.sin(_tmp12)
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp16 = th1 - th2
    _tmp17 = _tmp16 + phi
    _tmp18 = math.sin(_tmp17)
    _tmp19 = th2 + th3
    _tmp20 = _tmp19 + th1
    _tmp21 = _tmp20 + phi
    _tmp22 = math.sin(_tmp21)
    _tmp23 = _tmp14*l2
    _tmp24 = _tmp17 - th3
    _tmp25 = math.sin(_tmp24)
    _tmp26 = _tmp13*_tmp15 + _tmp15*_tmp18 + _tmp22*_tmp23 + _tmp23*_tmp25
    _tmp27 = math.cos(_tmp12)
    _tmp28 = math.cos(_tmp17)
    _tmp29 = math.cos(_tmp21)
    _tmp30 = math.cos(_tmp24)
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
    _tmp43 = math.cos(th2)
    _tmp44 = math.cos(_tmp19)
    _tmp45 = _tmp44*l2
    _tmp46 = l1*m2
    _tmp47 = _tmp46 + lc1*m1
    _tmp48 = _tmp47*math.sin(_tmp11)
    _tmp49 = r**2
    _tmp50 = (1/2)*_tmp4*_tmp49
    _tmp51 = _tmp48*_tmp50
    _tmp52 = _tmp47*math.sin(_tmp16)
    _tmp53 = _tmp50*_tmp52
    _tmp54 = lc2*math.sin(_tmp20)
    _tmp55 = _tmp50*m2
    _tmp56 = _tmp54*_tmp55
    _tmp57 = _tmp19 - th1
    _tmp58 = lc2*math.sin(_tmp57)
    _tmp59 = _tmp55*_tmp58
    _tmp60 = (1/4)*m2
    _tmp61 = 1/b**2
    _tmp62 = (1/2)*I1_xx
    _tmp63 = (1/2)*I1_zz
    _tmp64 = (1/2)*I2_xx
    _tmp65 = (1/2)*I2_zz
    _tmp66 = _tmp61*l**2
    _tmp67 = lc1**2*m1
    _tmp68 = (1/2)*_tmp67
    _tmp69 = l1**2*m2
    _tmp70 = (1/2)*_tmp69
    _tmp71 = lc2**2*m2
    _tmp72 = (1/2)*_tmp71
    _tmp73 = I0_zz*_tmp61 + It_zz*_tmp61 + _tmp61*_tmp62 + _tmp61*_tmp63 + _tmp61*_tmp64 + _tmp61*_tmp65 + _tmp61*_tmp68 + _tmp61*_tmp70 + _tmp61*_tmp72 + _tmp66*m1 + _tmp66*m2 + _tmp66*mt
    _tmp74 = -I2_xx + I2_zz + _tmp71
    _tmp75 = 2*th2
    _tmp76 = _tmp75 + 2*th3
    _tmp77 = math.cos(_tmp76)
    _tmp78 = (1/2)*_tmp74*_tmp77
    _tmp79 = _tmp49*_tmp61
    _tmp80 = _tmp67 + _tmp69
    _tmp81 = -I1_xx + I1_zz + _tmp80
    _tmp82 = math.cos(_tmp75)
    _tmp83 = (1/2)*_tmp81*_tmp82
    _tmp84 = I1_xz*math.sin(_tmp75)
    _tmp85 = I2_xz*math.sin(_tmp76)
    _tmp86 = math.cos(_tmp11)
    _tmp87 = _tmp79*l
    _tmp88 = _tmp47*_tmp87
    _tmp89 = math.cos(_tmp16)
    _tmp90 = math.cos(_tmp20)
    _tmp91 = lc2*m2
    _tmp92 = _tmp87*_tmp91
    _tmp93 = math.cos(_tmp57)
    _tmp94 = _tmp46*lc2
    _tmp95 = _tmp94*math.cos(th3)
    _tmp96 = _tmp94*math.cos(_tmp75 + th3)
    _tmp97 = _tmp79*_tmp84 + _tmp79*_tmp85 + _tmp79*_tmp95 + _tmp79*_tmp96 + _tmp86*_tmp88 + _tmp88*_tmp89 + _tmp90*_tmp92 + _tmp92*_tmp93
    _tmp98 = _tmp49*(_tmp60 + _tmp73 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp78*_tmp79 + _tmp79*_tmp83 + _tmp97
    _tmp99 = -_tmp74
    _tmp100 = -_tmp81
    _tmp101 = (1/2)*_tmp100*_tmp49*_tmp61*_tmp82 + (1/2)*_tmp49*_tmp61*_tmp77*_tmp99 + _tmp49*(-_tmp73 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp97
    _tmp102 = _tmp60*r
    _tmp103 = _tmp102*_tmp54
    _tmp104 = (1/4)*r
    _tmp105 = _tmp104*_tmp48
    _tmp106 = _tmp102*_tmp58
    _tmp107 = _tmp14*l
    _tmp108 = _tmp107*_tmp91
    _tmp109 = _tmp108*_tmp93
    _tmp110 = -_tmp106 + _tmp109
    _tmp111 = _tmp104*_tmp52
    _tmp112 = _tmp107*_tmp47
    _tmp113 = _tmp112*_tmp89
    _tmp114 = _tmp111 + _tmp113
    _tmp115 = It_zz + _tmp62 + _tmp63 + _tmp64 + _tmp65 + _tmp68 + _tmp70 + _tmp72
    _tmp116 = _tmp112*_tmp86
    _tmp117 = _tmp108*_tmp90
    _tmp118 = _tmp115*_tmp5 + _tmp116 + _tmp117 + _tmp5*_tmp84 + _tmp5*_tmp85 + _tmp5*_tmp95 + _tmp5*_tmp96
    _tmp119 = (1/2)*_tmp100*_tmp4*_tmp82*r - _tmp103 - _tmp105 - _tmp110 - _tmp114 - _tmp118 + (1/2)*_tmp4*_tmp77*_tmp99*r
    _tmp120 = -_tmp105
    _tmp121 = -_tmp103
    _tmp122 = I2_xy*math.sin(_tmp19)
    _tmp123 = I2_yz*_tmp44
    _tmp124 = -_tmp117 + _tmp122*_tmp5 + _tmp123*_tmp5
    _tmp125 = _tmp110 + _tmp121 + _tmp124
    _tmp126 = I1_xy*math.sin(th2)
    _tmp127 = I1_yz*_tmp43
    _tmp128 = -_tmp116 + _tmp126*_tmp5 + _tmp127*_tmp5
    _tmp129 = _tmp114 + _tmp120 + _tmp125 + _tmp128
    _tmp130 = _tmp106 + _tmp109
    _tmp131 = -_tmp111 + _tmp113
    _tmp132 = _tmp118 + _tmp120 + _tmp121 + _tmp130 + _tmp131 + _tmp14*_tmp74*_tmp77 + _tmp14*_tmp81*_tmp82
    _tmp133 = _tmp103 + _tmp124 + _tmp130
    _tmp134 = -_tmp105 - _tmp128 - _tmp131 - _tmp133
    _tmp135 = -_tmp133
    _tmp136 = _tmp122 + _tmp123
    _tmp137 = -_tmp126 - _tmp127 - _tmp136
    _tmp138 = -_tmp136
    _tmp139 = I2_yy + _tmp71
    _tmp140 = _tmp139 + _tmp95
    _JT = [[_tmp8, -_tmp10 + _tmp9, _tmp26 + _tmp8, -_tmp10 + (1/2)*_tmp3*r - _tmp31, 0, ], [_tmp2 - _tmp7, _tmp32, (1/2)*_tmp0*r - _tmp26 - _tmp7, _tmp31 + _tmp32, 0, ], [0, 0, -_tmp34 - _tmp36 - _tmp37 - _tmp38, _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40, 0, ], [0, 0, -_tmp34 + _tmp37 + _tmp41, (1/2)*_tmp27*l1 - _tmp39 - _tmp42, _tmp43*l1 + _tmp45, ], [0, 0, _tmp41, -_tmp42, _tmp45, ], ]
    _Mr = [[_tmp51 + _tmp53 + _tmp56 - _tmp59 + _tmp98, _tmp101, _tmp119, _tmp129, _tmp125, ], [_tmp101, -_tmp51 - _tmp53 - _tmp56 + _tmp59 + _tmp98, _tmp132, _tmp134, _tmp135, ], [_tmp119, _tmp132, _tmp115 + _tmp78 + _tmp83 + _tmp84 + _tmp85 + _tmp95 + _tmp96, _tmp137, _tmp138, ], [_tmp129, _tmp134, _tmp137, I1_yy + _tmp139 + _tmp80 + 2*_tmp95, _tmp140, ], [_tmp125, _tmp135, _tmp138, _tmp140, _tmp139, ], ]
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _a0_4 = _JT[0][4]
    _b0_0 = _Mr[0][0]
    _b0_1 = _Mr[0][1]
    _b0_2 = _Mr[0][2]
    _b0_3 = _Mr[0][3]
    _b0_4 = _Mr[0][4]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _a1_4 = _JT[1][4]
    _b1_0 = _Mr[1][0]
    _b1_1 = _Mr[1][1]
    _b1_2 = _Mr[1][2]
    _b1_3 = _Mr[1][3]
    _b1_4 = _Mr[1][4]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _a2_4 = _JT[2][4]
    _b2_0 = _Mr[2][0]
    _b2_1 = _Mr[2][1]
    _b2_2 = _Mr[2][2]
    _b2_3 = _Mr[2][3]
    _b2_4 = _Mr[2][4]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _a3_4 = _JT[3][4]
    _b3_0 = _Mr[3][0]
    _b3_1 = _Mr[3][1]
    _b3_2 = _Mr[3][2]
    _b3_3 = _Mr[3][3]
    _b3_4 = _Mr[3][4]
    _a4_0 = _JT[4][0]
    _a4_1 = _JT[4][1]
    _a4_2 = _JT[4][2]
    _a4_3 = _JT[4][3]
    _a4_4 = _JT[4][4]
    _b4_0 = _Mr[4][0]
    _b4_1 = _Mr[4][1]
    _b4_2 = _Mr[4][2]
    _b4_3 = _Mr[4][3]
    _b4_4 = _Mr[4][4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Z = [[_inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184), _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184), _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184), _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184), _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184), ], [_inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210), _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210), _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210), _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210), _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210), ], [_inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239), _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239), _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239), _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239), _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239), ], [_inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261), _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261), _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261), _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261), _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261), ], [_inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294), _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294), _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294), _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294), _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294), ], ]
    _ZT = _transpose(_Z)
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _a0_4 = _JT[0][4]
    _b0_0 = _ZT[0][0]
    _b0_1 = _ZT[0][1]
    _b0_2 = _ZT[0][2]
    _b0_3 = _ZT[0][3]
    _b0_4 = _ZT[0][4]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _a1_4 = _JT[1][4]
    _b1_0 = _ZT[1][0]
    _b1_1 = _ZT[1][1]
    _b1_2 = _ZT[1][2]
    _b1_3 = _ZT[1][3]
    _b1_4 = _ZT[1][4]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _a2_4 = _JT[2][4]
    _b2_0 = _ZT[2][0]
    _b2_1 = _ZT[2][1]
    _b2_2 = _ZT[2][2]
    _b2_3 = _ZT[2][3]
    _b2_4 = _ZT[2][4]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _a3_4 = _JT[3][4]
    _b3_0 = _ZT[3][0]
    _b3_1 = _ZT[3][1]
    _b3_2 = _ZT[3][2]
    _b3_3 = _ZT[3][3]
    _b3_4 = _ZT[3][4]
    _a4_0 = _JT[4][0]
    _a4_1 = _JT[4][1]
    _a4_2 = _JT[4][2]
    _a4_3 = _JT[4][3]
    _a4_4 = _JT[4][4]
    _b4_0 = _ZT[4][0]
    _b4_1 = _ZT[4][1]
    _b4_2 = _ZT[4][2]
    _b4_3 = _ZT[4][3]
    _b4_4 = _ZT[4][4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Mbar = [[_inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184), _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184), _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184), _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184), _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184), ], [_inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210), _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210), _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210), _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210), _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210), ], [_inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239), _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239), _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239), _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239), _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239), ], [_inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261), _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261), _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261), _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261), _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261), ], [_inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294), _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294), _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294), _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294), _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294), ], ]
    return _Mbar


def task_operational_mass(q, p):
    r"""Mbar = J^-T M' J^-1 (task, eq. 24).

    Returns shape (..., 5, 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_operational_mass_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _split(_p)
    # Intermediate terms (141)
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
    _tmp44 = np.cos(_tmp19)
    _tmp45 = _tmp44*l2
    _tmp46 = l1*m2
    _tmp47 = _tmp46 + lc1*m1
    _tmp48 = _tmp47*np.sin(_tmp11)
    _tmp49 = r**2
    _tmp50 = (1/2)*_tmp4*_tmp49
    _tmp51 = _tmp48*_tmp50
    _tmp52 = _tmp47*np.sin(_tmp16)
    _tmp53 = _tmp50*_tmp52
    _tmp54 = lc2*np.sin(_tmp20)
    _tmp55 = _tmp50*m2
    _tmp56 = _tmp54*_tmp55
    _tmp57 = _tmp19 - th1
    _tmp58 = lc2*np.sin(_tmp57)
    _tmp59 = _tmp55*_tmp58
    _tmp60 = (1/4)*m2
    _tmp61 = 1/b**2
    _tmp62 = (1/2)*I1_xx
    _tmp63 = (1/2)*I1_zz
    _tmp64 = (1/2)*I2_xx
    _tmp65 = (1/2)*I2_zz
    _tmp66 = _tmp61*l**2
    _tmp67 = lc1**2*m1
    _tmp68 = (1/2)*_tmp67
    _tmp69 = l1**2*m2
    _tmp70 = (1/2)*_tmp69
    _tmp71 = lc2**2*m2
    _tmp72 = (1/2)*_tmp71
    _tmp73 = I0_zz*_tmp61 + It_zz*_tmp61 + _tmp61*_tmp62 + _tmp61*_tmp63 + _tmp61*_tmp64 + _tmp61*_tmp65 + _tmp61*_tmp68 + _tmp61*_tmp70 + _tmp61*_tmp72 + _tmp66*m1 + _tmp66*m2 + _tmp66*mt
    _tmp74 = -I2_xx + I2_zz + _tmp71
    _tmp75 = 2*th2
    _tmp76 = _tmp75 + 2*th3
    _tmp77 = np.cos(_tmp76)
    _tmp78 = (1/2)*_tmp74*_tmp77
    _tmp79 = _tmp49*_tmp61
    _tmp80 = _tmp67 + _tmp69
    _tmp81 = -I1_xx + I1_zz + _tmp80
    _tmp82 = np.cos(_tmp75)
    _tmp83 = (1/2)*_tmp81*_tmp82
    _tmp84 = I1_xz*np.sin(_tmp75)
    _tmp85 = I2_xz*np.sin(_tmp76)
    _tmp86 = np.cos(_tmp11)
    _tmp87 = _tmp79*l
    _tmp88 = _tmp47*_tmp87
    _tmp89 = np.cos(_tmp16)
    _tmp90 = np.cos(_tmp20)
    _tmp91 = lc2*m2
    _tmp92 = _tmp87*_tmp91
    _tmp93 = np.cos(_tmp57)
    _tmp94 = _tmp46*lc2
    _tmp95 = _tmp94*np.cos(th3)
    _tmp96 = _tmp94*np.cos(_tmp75 + th3)
    _tmp97 = _tmp79*_tmp84 + _tmp79*_tmp85 + _tmp79*_tmp95 + _tmp79*_tmp96 + _tmp86*_tmp88 + _tmp88*_tmp89 + _tmp90*_tmp92 + _tmp92*_tmp93
    _tmp98 = _tmp49*(_tmp60 + _tmp73 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp78*_tmp79 + _tmp79*_tmp83 + _tmp97
    _tmp99 = -_tmp74
    _tmp100 = -_tmp81
    _tmp101 = (1/2)*_tmp100*_tmp49*_tmp61*_tmp82 + (1/2)*_tmp49*_tmp61*_tmp77*_tmp99 + _tmp49*(-_tmp73 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp97
    _tmp102 = _tmp60*r
    _tmp103 = _tmp102*_tmp54
    _tmp104 = (1/4)*r
    _tmp105 = _tmp104*_tmp48
    _tmp106 = _tmp102*_tmp58
    _tmp107 = _tmp14*l
    _tmp108 = _tmp107*_tmp91
    _tmp109 = _tmp108*_tmp93
    _tmp110 = -_tmp106 + _tmp109
    _tmp111 = _tmp104*_tmp52
    _tmp112 = _tmp107*_tmp47
    _tmp113 = _tmp112*_tmp89
    _tmp114 = _tmp111 + _tmp113
    _tmp115 = It_zz + _tmp62 + _tmp63 + _tmp64 + _tmp65 + _tmp68 + _tmp70 + _tmp72
    _tmp116 = _tmp112*_tmp86
    _tmp117 = _tmp108*_tmp90
    _tmp118 = _tmp115*_tmp5 + _tmp116 + _tmp117 + _tmp5*_tmp84 + _tmp5*_tmp85 + _tmp5*_tmp95 + _tmp5*_tmp96
    _tmp119 = (1/2)*_tmp100*_tmp4*_tmp82*r - _tmp103 - _tmp105 - _tmp110 - _tmp114 - _tmp118 + (1/2)*_tmp4*_tmp77*_tmp99*r
    _tmp120 = -_tmp105
    _tmp121 = -_tmp103
    _tmp122 = I2_xy*np.sin(_tmp19)
    _tmp123 = I2_yz*_tmp44
    _tmp124 = -_tmp117 + _tmp122*_tmp5 + _tmp123*_tmp5
    _tmp125 = _tmp110 + _tmp121 + _tmp124
    _tmp126 = I1_xy*np.sin(th2)
    _tmp127 = I1_yz*_tmp43
    _tmp128 = -_tmp116 + _tmp126*_tmp5 + _tmp127*_tmp5
    _tmp129 = _tmp114 + _tmp120 + _tmp125 + _tmp128
    _tmp130 = _tmp106 + _tmp109
    _tmp131 = -_tmp111 + _tmp113
    _tmp132 = _tmp118 + _tmp120 + _tmp121 + _tmp130 + _tmp131 + _tmp14*_tmp74*_tmp77 + _tmp14*_tmp81*_tmp82
    _tmp133 = _tmp103 + _tmp124 + _tmp130
    _tmp134 = -_tmp105 - _tmp128 - _tmp131 - _tmp133
    _tmp135 = -_tmp133
    _tmp136 = _tmp122 + _tmp123
    _tmp137 = -_tmp126 - _tmp127 - _tmp136
    _tmp138 = -_tmp136
    _tmp139 = I2_yy + _tmp71
    _tmp140 = _tmp139 + _tmp95
    # Outputs
    _JT = np.zeros(_batch + (5, 5))
    _JT[..., 0, 0] = _tmp8
    _JT[..., 0, 1] = -_tmp10 + _tmp9
    _JT[..., 0, 2] = _tmp26 + _tmp8
    _JT[..., 0, 3] = -_tmp10 + (1/2)*_tmp3*r - _tmp31
    _JT[..., 1, 0] = _tmp2 - _tmp7
    _JT[..., 1, 1] = _tmp32
    _JT[..., 1, 2] = (1/2)*_tmp0*r - _tmp26 - _tmp7
    _JT[..., 1, 3] = _tmp31 + _tmp32
    _JT[..., 2, 2] = -_tmp34 - _tmp36 - _tmp37 - _tmp38
    _JT[..., 2, 3] = _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40
    _JT[..., 3, 2] = -_tmp34 + _tmp37 + _tmp41
    _JT[..., 3, 3] = (1/2)*_tmp27*l1 - _tmp39 - _tmp42
    _JT[..., 3, 4] = _tmp43*l1 + _tmp45
    _JT[..., 4, 2] = _tmp41
    _JT[..., 4, 3] = -_tmp42
    _JT[..., 4, 4] = _tmp45
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp51 + _tmp53 + _tmp56 - _tmp59 + _tmp98
    _Mr[..., 0, 1] = _tmp101
    _Mr[..., 0, 2] = _tmp119
    _Mr[..., 0, 3] = _tmp129
    _Mr[..., 0, 4] = _tmp125
    _Mr[..., 1, 0] = _tmp101
    _Mr[..., 1, 1] = -_tmp51 - _tmp53 - _tmp56 + _tmp59 + _tmp98
    _Mr[..., 1, 2] = _tmp132
    _Mr[..., 1, 3] = _tmp134
    _Mr[..., 1, 4] = _tmp135
    _Mr[..., 2, 0] = _tmp119
    _Mr[..., 2, 1] = _tmp132
    _Mr[..., 2, 2] = _tmp115 + _tmp78 + _tmp83 + _tmp84 + _tmp85 + _tmp95 + _tmp96
    _Mr[..., 2, 3] = _tmp137
    _Mr[..., 2, 4] = _tmp138
    _Mr[..., 3, 0] = _tmp129
    _Mr[..., 3, 1] = _tmp134
    _Mr[..., 3, 2] = _tmp137
    _Mr[..., 3, 3] = I1_yy + _tmp139 + _tmp80 + 2*_tmp95
    _Mr[..., 3, 4] = _tmp140
    _Mr[..., 4, 0] = _tmp125
    _Mr[..., 4, 1] = _tmp135
    _Mr[..., 4, 2] = _tmp138
    _Mr[..., 4, 3] = _tmp140
    _Mr[..., 4, 4] = _tmp139
    # _Z = _JT^-1 _Mr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_JT.reshape(_batch + (25,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b0_4, _b1_0, _b1_1, _b1_2, _b1_3, _b1_4, _b2_0, _b2_1, _b2_2, _b2_3, _b2_4, _b3_0, _b3_1, _b3_2, _b3_3, _b3_4, _b4_0, _b4_1, _b4_2, _b4_3, _b4_4, = _split(_Mr.reshape(_batch + (25,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Z = np.zeros(_batch + (5, 5))
    _Z[..., 0, 0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184)
    _Z[..., 0, 1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184)
    _Z[..., 0, 2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184)
    _Z[..., 0, 3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184)
    _Z[..., 0, 4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184)
    _Z[..., 1, 0] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210)
    _Z[..., 1, 1] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210)
    _Z[..., 1, 2] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210)
    _Z[..., 1, 3] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210)
    _Z[..., 1, 4] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210)
    _Z[..., 2, 0] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239)
    _Z[..., 2, 1] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239)
    _Z[..., 2, 2] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239)
    _Z[..., 2, 3] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239)
    _Z[..., 2, 4] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239)
    _Z[..., 3, 0] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261)
    _Z[..., 3, 1] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261)
    _Z[..., 3, 2] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261)
    _Z[..., 3, 3] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261)
    _Z[..., 3, 4] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261)
    _Z[..., 4, 0] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294)
    _Z[..., 4, 1] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294)
    _Z[..., 4, 2] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294)
    _Z[..., 4, 3] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294)
    _Z[..., 4, 4] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294)
    _ZT = np.swapaxes(_Z, -1, -2)
    # _Mbar = _JT^-1 _ZT (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_JT.reshape(_batch + (25,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b0_4, _b1_0, _b1_1, _b1_2, _b1_3, _b1_4, _b2_0, _b2_1, _b2_2, _b2_3, _b2_4, _b3_0, _b3_1, _b3_2, _b3_3, _b3_4, _b4_0, _b4_1, _b4_2, _b4_3, _b4_4, = _split(_ZT.reshape(_batch + (25,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Mbar = np.zeros(_batch + (5, 5))
    _Mbar[..., 0, 0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184)
    _Mbar[..., 0, 1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184)
    _Mbar[..., 0, 2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184)
    _Mbar[..., 0, 3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184)
    _Mbar[..., 0, 4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184)
    _Mbar[..., 1, 0] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210)
    _Mbar[..., 1, 1] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210)
    _Mbar[..., 1, 2] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210)
    _Mbar[..., 1, 3] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210)
    _Mbar[..., 1, 4] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210)
    _Mbar[..., 2, 0] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239)
    _Mbar[..., 2, 1] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239)
    _Mbar[..., 2, 2] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239)
    _Mbar[..., 2, 3] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239)
    _Mbar[..., 2, 4] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239)
    _Mbar[..., 3, 0] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261)
    _Mbar[..., 3, 1] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261)
    _Mbar[..., 3, 2] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261)
    _Mbar[..., 3, 3] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261)
    _Mbar[..., 3, 4] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261)
    _Mbar[..., 4, 0] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294)
    _Mbar[..., 4, 1] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294)
    _Mbar[..., 4, 2] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294)
    _Mbar[..., 4, 3] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294)
    _Mbar[..., 4, 4] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294)
    # Total ops: 346
    return _Mbar


def _task_operational_bias_single(_q, _eta, _p):
    """task_operational_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = 1/b
    _tmp5 = _tmp4*r
    _tmp6 = _tmp5*l
    _tmp7 = _tmp3*_tmp6
    _tmp8 = _tmp2 + _tmp7
    _tmp9 = _tmp1*_tmp3
    _tmp10 = _tmp0*_tmp6
    _tmp11 = th1 + th2
    _tmp12 = _tmp11 + phi
    _tmp13 = math.sin(_tmp12)
    _tmp14 = _tmp1*_tmp4
    _tmp15 = _tmp14*l1
    _tmp16 = th1 - th2
    _tmp17 = _tmp16 + phi
    _tmp18 = math.sin(_tmp17)
    _tmp19 = th2 + th3
    _tmp20 = _tmp19 + th1
    _tmp21 = _tmp20 + phi
    _tmp22 = math.sin(_tmp21)
    _tmp23 = _tmp14*l2
    _tmp24 = _tmp17 - th3
    _tmp25 = math.sin(_tmp24)
    _tmp26 = _tmp13*_tmp15 + _tmp15*_tmp18 + _tmp22*_tmp23 + _tmp23*_tmp25
    _tmp27 = math.cos(_tmp12)
    _tmp28 = math.cos(_tmp17)
    _tmp29 = math.cos(_tmp21)
    _tmp30 = math.cos(_tmp24)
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
    _tmp43 = math.cos(th2)
    _tmp44 = _tmp43*l1
    _tmp45 = math.cos(_tmp19)
    _tmp46 = _tmp45*l2
    _tmp47 = math.sin(_tmp11)
    _tmp48 = l1*m2
    _tmp49 = lc1*m1
    _tmp50 = _tmp48 + _tmp49
    _tmp51 = _tmp4*_tmp50
    _tmp52 = _tmp47*_tmp51
    _tmp53 = r**2
    _tmp54 = (1/2)*_tmp53
    _tmp55 = _tmp52*_tmp54
    _tmp56 = math.sin(_tmp16)
    _tmp57 = _tmp51*_tmp56
    _tmp58 = _tmp54*_tmp57
    _tmp59 = math.sin(_tmp20)
    _tmp60 = lc2*m2
    _tmp61 = _tmp4*_tmp54
    _tmp62 = _tmp60*_tmp61
    _tmp63 = _tmp59*_tmp62
    _tmp64 = _tmp19 - th1
    _tmp65 = math.sin(_tmp64)
    _tmp66 = _tmp62*_tmp65
    _tmp67 = (1/4)*m2
    _tmp68 = 1/b**2
    _tmp69 = (1/2)*I1_xx
    _tmp70 = (1/2)*I1_zz
    _tmp71 = (1/2)*I2_xx
    _tmp72 = (1/2)*I2_zz
    _tmp73 = _tmp68*l**2
    _tmp74 = lc1**2*m1
    _tmp75 = (1/2)*_tmp74
    _tmp76 = l1**2*m2
    _tmp77 = (1/2)*_tmp76
    _tmp78 = lc2**2*m2
    _tmp79 = (1/2)*_tmp78
    _tmp80 = I0_zz*_tmp68 + It_zz*_tmp68 + _tmp68*_tmp69 + _tmp68*_tmp70 + _tmp68*_tmp71 + _tmp68*_tmp72 + _tmp68*_tmp75 + _tmp68*_tmp77 + _tmp68*_tmp79 + _tmp73*m1 + _tmp73*m2 + _tmp73*mt
    _tmp81 = -I2_xx + I2_zz + _tmp78
    _tmp82 = 2*th2
    _tmp83 = _tmp82 + 2*th3
    _tmp84 = math.cos(_tmp83)
    _tmp85 = (1/2)*_tmp81*_tmp84
    _tmp86 = _tmp53*_tmp68
    _tmp87 = _tmp74 + _tmp76
    _tmp88 = -I1_xx + I1_zz + _tmp87
    _tmp89 = math.cos(_tmp82)
    _tmp90 = (1/2)*_tmp88*_tmp89
    _tmp91 = math.sin(_tmp82)
    _tmp92 = I1_xz*_tmp91
    _tmp93 = math.sin(_tmp83)
    _tmp94 = I2_xz*_tmp93
    _tmp95 = _tmp50*math.cos(_tmp11)
    _tmp96 = _tmp86*l
    _tmp97 = _tmp50*math.cos(_tmp16)
    _tmp98 = _tmp60*math.cos(_tmp20)
    _tmp99 = _tmp60*math.cos(_tmp64)
    _tmp100 = math.cos(th3)
    _tmp101 = _tmp48*lc2
    _tmp102 = _tmp100*_tmp101
    _tmp103 = _tmp82 + th3
    _tmp104 = _tmp101*math.cos(_tmp103)
    _tmp105 = _tmp102*_tmp86 + _tmp104*_tmp86 + _tmp86*_tmp92 + _tmp86*_tmp94 + _tmp95*_tmp96 + _tmp96*_tmp97 + _tmp96*_tmp98 + _tmp96*_tmp99
    _tmp106 = _tmp105 + _tmp53*(_tmp67 + _tmp80 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp85*_tmp86 + _tmp86*_tmp90
    _tmp107 = -_tmp81
    _tmp108 = -_tmp88
    _tmp109 = -_tmp105 + (1/2)*_tmp107*_tmp53*_tmp68*_tmp84 + (1/2)*_tmp108*_tmp53*_tmp68*_tmp89 + _tmp53*(-_tmp80 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp110 = _tmp67*lc2*r
    _tmp111 = _tmp110*_tmp59
    _tmp112 = (1/4)*r
    _tmp113 = _tmp112*_tmp50
    _tmp114 = _tmp113*_tmp47
    _tmp115 = _tmp110*_tmp65
    _tmp116 = _tmp14*l
    _tmp117 = _tmp116*_tmp99
    _tmp118 = -_tmp115 + _tmp117
    _tmp119 = _tmp113*_tmp56
    _tmp120 = _tmp116*_tmp97
    _tmp121 = _tmp119 + _tmp120
    _tmp122 = It_zz + _tmp69 + _tmp70 + _tmp71 + _tmp72 + _tmp75 + _tmp77 + _tmp79
    _tmp123 = _tmp116*_tmp95
    _tmp124 = _tmp116*_tmp98
    _tmp125 = _tmp102*_tmp5 + _tmp104*_tmp5 + _tmp122*_tmp5 + _tmp123 + _tmp124 + _tmp5*_tmp92 + _tmp5*_tmp94
    _tmp126 = (1/2)*_tmp107*_tmp4*_tmp84*r + (1/2)*_tmp108*_tmp4*_tmp89*r - _tmp111 - _tmp114 - _tmp118 - _tmp121 - _tmp125
    _tmp127 = -_tmp114
    _tmp128 = -_tmp111
    _tmp129 = math.sin(_tmp19)
    _tmp130 = I2_xy*_tmp129
    _tmp131 = I2_yz*_tmp45
    _tmp132 = -_tmp124 + _tmp130*_tmp5 + _tmp131*_tmp5
    _tmp133 = _tmp118 + _tmp128 + _tmp132
    _tmp134 = math.sin(th2)
    _tmp135 = I1_xy*_tmp134
    _tmp136 = I1_yz*_tmp43
    _tmp137 = -_tmp123 + _tmp135*_tmp5 + _tmp136*_tmp5
    _tmp138 = _tmp121 + _tmp127 + _tmp133 + _tmp137
    _tmp139 = _tmp115 + _tmp117
    _tmp140 = -_tmp119 + _tmp120
    _tmp141 = _tmp125 + _tmp127 + _tmp128 + _tmp139 + _tmp14*_tmp81*_tmp84 + _tmp14*_tmp88*_tmp89 + _tmp140
    _tmp142 = _tmp111 + _tmp132 + _tmp139
    _tmp143 = -_tmp114 - _tmp137 - _tmp140 - _tmp142
    _tmp144 = -_tmp142
    _tmp145 = _tmp130 + _tmp131
    _tmp146 = -_tmp135 - _tmp136 - _tmp145
    _tmp147 = -_tmp145
    _tmp148 = I2_yy + _tmp78
    _tmp149 = _tmp102 + _tmp148
    _tmp150 = 2*l
    _tmp151 = _tmp98 + _tmp99
    _tmp152 = _tmp151 + _tmp95 + _tmp97
    _tmp153 = _tmp150*(m1 + m2 + mt) + _tmp152
    _tmp154 = -2*_tmp153*_tmp53*_tmp68*theta_l_dot*theta_r_dot
    _tmp155 = theta_r_dot**2
    _tmp156 = 2*_tmp153*_tmp86
    _tmp157 = th3_dot**2
    _tmp158 = I2_xy*_tmp45
    _tmp159 = 4*_tmp4
    _tmp160 = _tmp158*_tmp159
    _tmp161 = I2_yz*_tmp129*_tmp159
    _tmp162 = _tmp150*_tmp4*_tmp60
    _tmp163 = _tmp162*_tmp59
    _tmp164 = _tmp162*_tmp65
    _tmp165 = -_tmp163 + _tmp164
    _tmp166 = -_tmp160 + _tmp161 + _tmp165
    _tmp167 = _tmp151 + _tmp166
    _tmp168 = th2_dot*th3_dot
    _tmp169 = 2*_tmp168
    _tmp170 = th1_dot**2
    _tmp171 = _tmp150*_tmp52
    _tmp172 = _tmp150*_tmp57
    _tmp173 = -_tmp172
    _tmp174 = _tmp152 - _tmp171 + _tmp173
    _tmp175 = _tmp165 + _tmp174
    _tmp176 = 2*_tmp4
    _tmp177 = math.sin(th3)
    _tmp178 = _tmp101*_tmp177
    _tmp179 = _tmp101*math.sin(_tmp103)
    _tmp180 = I2_xz*_tmp84
    _tmp181 = _tmp81*_tmp93
    _tmp182 = -_tmp159*_tmp180 + _tmp163 + _tmp164 + _tmp176*_tmp181
    _tmp183 = _tmp176*_tmp178 + _tmp176*_tmp179 + _tmp182
    _tmp184 = -_tmp98 + _tmp99
    _tmp185 = _tmp183 + _tmp184
    _tmp186 = _tmp5*th1_dot
    _tmp187 = _tmp186*theta_r_dot
    _tmp188 = _tmp5*th3_dot
    _tmp189 = _tmp188*theta_l_dot
    _tmp190 = th2_dot**2
    _tmp191 = I1_xy*_tmp43
    _tmp192 = _tmp159*_tmp191
    _tmp193 = I1_yz*_tmp134*_tmp159
    _tmp194 = I1_xz*_tmp89
    _tmp195 = _tmp88*_tmp91
    _tmp196 = _tmp159*_tmp179 - _tmp159*_tmp194 + _tmp171 + _tmp173 + _tmp176*_tmp195 + _tmp182
    _tmp197 = _tmp184 + _tmp196 - _tmp95 + _tmp97
    _tmp198 = _tmp5*th2_dot
    _tmp199 = _tmp198*theta_l_dot
    _tmp200 = theta_l_dot**2
    _tmp201 = _tmp163 - _tmp164
    _tmp202 = _tmp160 - _tmp161 + _tmp201
    _tmp203 = _tmp151 + _tmp202
    _tmp204 = _tmp152 + _tmp171 + _tmp172
    _tmp205 = _tmp201 + _tmp204
    _tmp206 = _tmp98 - _tmp99
    _tmp207 = _tmp183 + _tmp206
    _tmp208 = th1_dot*th3_dot
    _tmp209 = _tmp188*theta_r_dot
    _tmp210 = _tmp196 + _tmp206 + _tmp95 - _tmp97
    _tmp211 = th1_dot*th2_dot
    _tmp212 = _tmp198*theta_r_dot
    _tmp213 = -I2_yz*_tmp129 + _tmp158
    _tmp214 = -_tmp213
    _tmp215 = _tmp86*theta_l_dot*theta_r_dot
    _tmp216 = -2*_tmp180 + _tmp181
    _tmp217 = _tmp178 + _tmp179 + _tmp216
    _tmp218 = 2*_tmp179 - 2*_tmp194 + _tmp195 + _tmp216
    _tmp219 = (1/4)*_tmp4*_tmp53
    _tmp220 = _tmp200*_tmp219
    _tmp221 = _tmp155*_tmp219
    _tmp222 = _tmp186*theta_l_dot
    _tmp223 = _tmp50*l
    _tmp224 = _tmp60*l
    _tmp225 = _tmp224*_tmp59 + _tmp224*_tmp65
    _tmp226 = (1/2)*_tmp170
    _tmp227 = -_tmp155 + _tmp200
    _tmp228 = _tmp96*(-_tmp155 - _tmp200 + 2*theta_l_dot*theta_r_dot)
    _tmp229 = _tmp0*_tmp228 + _tmp227*_tmp3*_tmp61
    _tmp230 = -_tmp0*_tmp227*_tmp61 + _tmp228*_tmp3
    _tmp231 = (1/2)*_tmp86
    _tmp232 = _tmp155*_tmp231 + _tmp187 + (1/2)*_tmp190 + _tmp200*_tmp231 + _tmp226 - _tmp4*r*th1_dot*theta_l_dot - _tmp53*_tmp68*theta_l_dot*theta_r_dot
    _tmp233 = _tmp199 - _tmp211 - _tmp212 + _tmp232
    _tmp234 = -_tmp233*l1
    _tmp235 = -_tmp199 + _tmp211 + _tmp212 + _tmp232
    _tmp236 = -_tmp235*l1
    _tmp237 = (1/2)*_tmp157 + _tmp168
    _tmp238 = l2*(-_tmp189 + _tmp208 + _tmp209 - _tmp233 - _tmp237)
    _tmp239 = l2*(_tmp189 - _tmp208 - _tmp209 - _tmp235 - _tmp237)
    _JT = [[_tmp8, -_tmp10 + _tmp9, _tmp26 + _tmp8, -_tmp10 + (1/2)*_tmp3*r - _tmp31, 0, ], [_tmp2 - _tmp7, _tmp32, (1/2)*_tmp0*r - _tmp26 - _tmp7, _tmp31 + _tmp32, 0, ], [0, 0, -_tmp34 - _tmp36 - _tmp37 - _tmp38, _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40, 0, ], [0, 0, -_tmp34 + _tmp37 + _tmp41, (1/2)*_tmp27*l1 - _tmp39 - _tmp42, _tmp44 + _tmp46, ], [0, 0, _tmp41, -_tmp42, _tmp46, ], ]
    _Mr = [[_tmp106 + _tmp55 + _tmp58 + _tmp63 - _tmp66, _tmp109, _tmp126, _tmp138, _tmp133, ], [_tmp109, _tmp106 - _tmp55 - _tmp58 - _tmp63 + _tmp66, _tmp141, _tmp143, _tmp144, ], [_tmp126, _tmp141, _tmp102 + _tmp104 + _tmp122 + _tmp85 + _tmp90 + _tmp92 + _tmp94, _tmp146, _tmp147, ], [_tmp138, _tmp143, _tmp146, I1_yy + 2*_tmp102 + _tmp148 + _tmp87, _tmp149, ], [_tmp133, _tmp144, _tmp147, _tmp149, _tmp148, ], ]
    _Vr = [_tmp112*(-_tmp154 - _tmp155*_tmp156 - _tmp157*_tmp167 - _tmp167*_tmp169 - _tmp170*_tmp175 - 2*_tmp175*_tmp187 + 2*_tmp175*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp185*_tmp189 + 2*_tmp185*_tmp4*r*th3_dot*theta_r_dot + 2*_tmp185*th1_dot*th3_dot - _tmp190*(_tmp166 + _tmp174 - _tmp192 + _tmp193) - 2*_tmp197*_tmp199 + 2*_tmp197*_tmp4*r*th2_dot*theta_r_dot + 2*_tmp197*th1_dot*th2_dot), _tmp112*(-_tmp154 - _tmp156*_tmp200 - _tmp157*_tmp203 - _tmp169*_tmp203 - _tmp170*_tmp205 - 2*_tmp187*_tmp205 - _tmp190*(_tmp192 - _tmp193 + _tmp202 + _tmp204) + 2*_tmp205*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp207*_tmp208 - 2*_tmp207*_tmp209 + 2*_tmp207*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp210*_tmp211 - 2*_tmp210*_tmp212 + 2*_tmp210*_tmp4*r*th2_dot*theta_l_dot), _tmp150*_tmp215*(-_tmp100*_tmp43*_tmp60 + _tmp134*_tmp177*lc2*m2 - _tmp43*_tmp49 - _tmp44*m2)*math.sin(th1) + _tmp157*_tmp214 + _tmp169*_tmp214 - _tmp175*_tmp220 + _tmp189*_tmp217 + _tmp190*(I1_yz*_tmp134 - _tmp191 - _tmp213) + _tmp199*_tmp218 + _tmp205*_tmp221 - _tmp208*_tmp217 - _tmp209*_tmp217 - _tmp211*_tmp218 - _tmp212*_tmp218, (1/4)*_tmp155*_tmp210*_tmp4*_tmp53 - _tmp157*_tmp178 - _tmp169*_tmp178 + (1/2)*_tmp170*_tmp218 + (1/4)*_tmp197*_tmp200*_tmp4*_tmp53 - _tmp215*(_tmp218 + _tmp223*_tmp47 - _tmp223*_tmp56 + _tmp225) - _tmp218*_tmp222 + _tmp218*_tmp4*r*th1_dot*theta_r_dot, _tmp178*_tmp190 + _tmp185*_tmp220 + _tmp187*_tmp217 + _tmp207*_tmp221 - _tmp215*(_tmp217 + _tmp225) - _tmp217*_tmp222 + _tmp217*_tmp226, ]
    _Jdv = [_tmp229, _tmp230, _tmp229 + _tmp234*_tmp28 + _tmp236*_tmp27 + _tmp238*_tmp30 + _tmp239*_tmp29, _tmp13*_tmp236 + _tmp18*_tmp234 + _tmp22*_tmp239 + _tmp230 + _tmp238*_tmp25, -_tmp129*l2*(_tmp157 + _tmp169 + _tmp190) - _tmp134*_tmp190*l1, ]
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _a0_4 = _JT[0][4]
    _b0_0 = _Mr[0][0]
    _b0_1 = _Mr[0][1]
    _b0_2 = _Mr[0][2]
    _b0_3 = _Mr[0][3]
    _b0_4 = _Mr[0][4]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _a1_4 = _JT[1][4]
    _b1_0 = _Mr[1][0]
    _b1_1 = _Mr[1][1]
    _b1_2 = _Mr[1][2]
    _b1_3 = _Mr[1][3]
    _b1_4 = _Mr[1][4]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _a2_4 = _JT[2][4]
    _b2_0 = _Mr[2][0]
    _b2_1 = _Mr[2][1]
    _b2_2 = _Mr[2][2]
    _b2_3 = _Mr[2][3]
    _b2_4 = _Mr[2][4]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _a3_4 = _JT[3][4]
    _b3_0 = _Mr[3][0]
    _b3_1 = _Mr[3][1]
    _b3_2 = _Mr[3][2]
    _b3_3 = _Mr[3][3]
    _b3_4 = _Mr[3][4]
    _a4_0 = _JT[4][0]
    _a4_1 = _JT[4][1]
    _a4_2 = _JT[4][2]
    _a4_3 = _JT[4][3]
    _a4_4 = _JT[4][4]
    _b4_0 = _Mr[4][0]
    _b4_1 = _Mr[4][1]
    _b4_2 = _Mr[4][2]
    _b4_3 = _Mr[4][3]
    _b4_4 = _Mr[4][4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Z = [[_inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184), _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184), _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184), _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184), _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184), ], [_inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210), _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210), _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210), _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210), _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210), ], [_inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239), _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239), _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239), _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239), _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239), ], [_inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261), _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261), _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261), _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261), _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261), ], [_inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294), _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294), _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294), _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294), _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294), ], ]
    _ZT = _transpose(_Z)
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _a0_4 = _JT[0][4]
    _b0_0 = _ZT[0][0]
    _b0_1 = _ZT[0][1]
    _b0_2 = _ZT[0][2]
    _b0_3 = _ZT[0][3]
    _b0_4 = _ZT[0][4]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _a1_4 = _JT[1][4]
    _b1_0 = _ZT[1][0]
    _b1_1 = _ZT[1][1]
    _b1_2 = _ZT[1][2]
    _b1_3 = _ZT[1][3]
    _b1_4 = _ZT[1][4]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _a2_4 = _JT[2][4]
    _b2_0 = _ZT[2][0]
    _b2_1 = _ZT[2][1]
    _b2_2 = _ZT[2][2]
    _b2_3 = _ZT[2][3]
    _b2_4 = _ZT[2][4]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _a3_4 = _JT[3][4]
    _b3_0 = _ZT[3][0]
    _b3_1 = _ZT[3][1]
    _b3_2 = _ZT[3][2]
    _b3_3 = _ZT[3][3]
    _b3_4 = _ZT[3][4]
    _a4_0 = _JT[4][0]
    _a4_1 = _JT[4][1]
    _a4_2 = _JT[4][2]
    _a4_3 = _JT[4][3]
    _a4_4 = _JT[4][4]
    _b4_0 = _ZT[4][0]
    _b4_1 = _ZT[4][1]
    _b4_2 = _ZT[4][2]
    _b4_3 = _ZT[4][3]
    _b4_4 = _ZT[4][4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Mbar = [[_inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184), _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184), _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184), _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184), _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184), ], [_inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210), _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210), _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210), _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210), _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210), ], [_inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239), _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239), _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239), _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239), _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239), ], [_inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261), _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261), _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261), _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261), _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261), ], [_inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294), _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294), _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294), _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294), _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294), ], ]
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _a0_4 = _JT[0][4]
    _b0_0 = _Vr[0]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _a1_4 = _JT[1][4]
    _b1_0 = _Vr[1]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _a2_4 = _JT[2][4]
    _b2_0 = _Vr[2]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _a3_4 = _JT[3][4]
    _b3_0 = _Vr[3]
    _a4_0 = _JT[4][0]
    _a4_1 = _JT[4][1]
    _a4_2 = _JT[4][2]
    _a4_3 = _JT[4][3]
    _a4_4 = _JT[4][4]
    _b4_0 = _Vr[4]
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a1_1*_a1_2
    _s128 = _a1_3*_a2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _a1_1*_a2_2
    _s132 = _a2_1*_a2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _a1_1*_a4_2
    _s136 = _a2_1*_a4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _a0_2*_a1_1
    _s139 = _a0_3*_a2_1 + _s138
    _s140 = _a2_3 + _a4_4
    _s141 = -_s140
    _s142 = _a1_3*_a2_2
    _s143 = _a1_4*_a4_2
    _s144 = _s142 + _s143
    _s145 = _a2_4*_a4_3
    _s146 = -_a2_3*_a4_4 + _s145
    _s147 = -_a1_2*_s141 - _s144 - _s146
    _s148 = _a2_2*_a2_3
    _s149 = _a2_2*_a4_3
    _s150 = _a2_3*_a4_4 - _s145
    _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144
    _s152 = -_a1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _a1_1*_a3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _a1_3*_a3_2 + _s143
    _s158 = -_a1_2*_s22 - _s157 - _s27
    _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22
    _s160 = -_a1_2 - _s21
    _s161 = _a1_4*_a3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _a2_4*_a3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _a3_1*_a3_4
    _s168 = _a2_1*_a3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _a2_3 + _a3_4
    _s171 = -_s170
    _s172 = _a1_4*_a3_2 + _s142
    _s173 = _a2_4*_a3_3
    _s174 = -_a2_3*_a3_4 + _s173
    _s175 = -_a1_2*_s171 - _s172 - _s174
    _s176 = _a2_4*_a3_2
    _s177 = _a2_2*_a3_3
    _s178 = _a2_3*_a3_4 - _s173
    _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172
    _s180 = -_a1_2 - _s170
    _s181 = _a1_0*_a1_2
    _s182 = _s181 + _s20
    _s183 = _a1_0*_a3_2
    _s184 = _s183 + _s8
    _s185 = _a1_0*_a4_2
    _s186 = _s12 + _s185
    _s187 = _a0_2*_a1_0
    _s188 = _a0_3*_a3_0
    _s189 = _a0_4*_a4_0
    _s190 = _s188 + _s189
    _s191 = _a1_4*_a3_0
    _s192 = _a1_3*_a2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _a2_4*_a3_0
    _s196 = _a2_0*_a2_3
    _s197 = _a1_0*_a2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _a3_0*_a3_4
    _s200 = _a2_0*_a3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = _a0_4*_a3_0
    _s203 = _a0_3*_a2_0
    _s204 = _s187 + _s203
    _s205 = _a0_2*_a2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _a2_0*_a4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _a0_1*_a2_0
    _s211 = _a1_0*_a1_1
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _a1_0*_a2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _a1_0*_a4_1
    _s218 = _s208 + _s217
    _s219 = _a0_1*_a1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _a1_0*_a3_1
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
    _s234 = _a0_2*_a3_0
    _s235 = _s189 + _s234
    _s236 = _a1_2*_a3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _a2_2 + _a3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _a2_2 + _a4_4
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _a0_3*_a4_0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _a2_2 + _a4_3
    _s261 = -_s260
    _s262 = _a2_3*_a4_2
    _s263 = _a1_3*_a4_1
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _a2_2 + _a3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _a = [_inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169))), _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201))), _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174))), _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247))), _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274))), ]
    _b = _matvec(_Mbar, _Jdv)
    _out = _sub(_a, _b)
    return _out


def task_operational_bias(q, eta, p):
    r"""Vbar = J^-T V' - Mbar J' eta (task, eq. 24).

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _task_operational_bias_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, phi, th1, th2, th3, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _split(_eta)
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, _, = _split(_p)
    # Intermediate terms (240)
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
    _tmp47 = np.sin(_tmp11)
    _tmp48 = l1*m2
    _tmp49 = lc1*m1
    _tmp50 = _tmp48 + _tmp49
    _tmp51 = _tmp4*_tmp50
    _tmp52 = _tmp47*_tmp51
    _tmp53 = r**2
    _tmp54 = (1/2)*_tmp53
    _tmp55 = _tmp52*_tmp54
    _tmp56 = np.sin(_tmp16)
    _tmp57 = _tmp51*_tmp56
    _tmp58 = _tmp54*_tmp57
    _tmp59 = np.sin(_tmp20)
    _tmp60 = lc2*m2
    _tmp61 = _tmp4*_tmp54
    _tmp62 = _tmp60*_tmp61
    _tmp63 = _tmp59*_tmp62
    _tmp64 = _tmp19 - th1
    _tmp65 = np.sin(_tmp64)
    _tmp66 = _tmp62*_tmp65
    _tmp67 = (1/4)*m2
    _tmp68 = 1/b**2
    _tmp69 = (1/2)*I1_xx
    _tmp70 = (1/2)*I1_zz
    _tmp71 = (1/2)*I2_xx
    _tmp72 = (1/2)*I2_zz
    _tmp73 = _tmp68*l**2
    _tmp74 = lc1**2*m1
    _tmp75 = (1/2)*_tmp74
    _tmp76 = l1**2*m2
    _tmp77 = (1/2)*_tmp76
    _tmp78 = lc2**2*m2
    _tmp79 = (1/2)*_tmp78
    _tmp80 = I0_zz*_tmp68 + It_zz*_tmp68 + _tmp68*_tmp69 + _tmp68*_tmp70 + _tmp68*_tmp71 + _tmp68*_tmp72 + _tmp68*_tmp75 + _tmp68*_tmp77 + _tmp68*_tmp79 + _tmp73*m1 + _tmp73*m2 + _tmp73*mt
    _tmp81 = -I2_xx + I2_zz + _tmp78
    _tmp82 = 2*th2
    _tmp83 = _tmp82 + 2*th3
    _tmp84 = np.cos(_tmp83)
    _tmp85 = (1/2)*_tmp81*_tmp84
    _tmp86 = _tmp53*_tmp68
    _tmp87 = _tmp74 + _tmp76
    _tmp88 = -I1_xx + I1_zz + _tmp87
    _tmp89 = np.cos(_tmp82)
    _tmp90 = (1/2)*_tmp88*_tmp89
    _tmp91 = np.sin(_tmp82)
    _tmp92 = I1_xz*_tmp91
    _tmp93 = np.sin(_tmp83)
    _tmp94 = I2_xz*_tmp93
    _tmp95 = _tmp50*np.cos(_tmp11)
    _tmp96 = _tmp86*l
    _tmp97 = _tmp50*np.cos(_tmp16)
    _tmp98 = _tmp60*np.cos(_tmp20)
    _tmp99 = _tmp60*np.cos(_tmp64)
    _tmp100 = np.cos(th3)
    _tmp101 = _tmp48*lc2
    _tmp102 = _tmp100*_tmp101
    _tmp103 = _tmp82 + th3
    _tmp104 = _tmp101*np.cos(_tmp103)
    _tmp105 = _tmp102*_tmp86 + _tmp104*_tmp86 + _tmp86*_tmp92 + _tmp86*_tmp94 + _tmp95*_tmp96 + _tmp96*_tmp97 + _tmp96*_tmp98 + _tmp96*_tmp99
    _tmp106 = _tmp105 + _tmp53*(_tmp67 + _tmp80 + (1/4)*m0 + (1/4)*m1 + (1/4)*mt) + _tmp85*_tmp86 + _tmp86*_tmp90
    _tmp107 = -_tmp81
    _tmp108 = -_tmp88
    _tmp109 = -_tmp105 + (1/2)*_tmp107*_tmp53*_tmp68*_tmp84 + (1/2)*_tmp108*_tmp53*_tmp68*_tmp89 + _tmp53*(-_tmp80 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt)
    _tmp110 = _tmp67*lc2*r
    _tmp111 = _tmp110*_tmp59
    _tmp112 = (1/4)*r
    _tmp113 = _tmp112*_tmp50
    _tmp114 = _tmp113*_tmp47
    _tmp115 = _tmp110*_tmp65
    _tmp116 = _tmp14*l
    _tmp117 = _tmp116*_tmp99
    _tmp118 = -_tmp115 + _tmp117
    _tmp119 = _tmp113*_tmp56
    _tmp120 = _tmp116*_tmp97
    _tmp121 = _tmp119 + _tmp120
    _tmp122 = It_zz + _tmp69 + _tmp70 + _tmp71 + _tmp72 + _tmp75 + _tmp77 + _tmp79
    _tmp123 = _tmp116*_tmp95
    _tmp124 = _tmp116*_tmp98
    _tmp125 = _tmp102*_tmp5 + _tmp104*_tmp5 + _tmp122*_tmp5 + _tmp123 + _tmp124 + _tmp5*_tmp92 + _tmp5*_tmp94
    _tmp126 = (1/2)*_tmp107*_tmp4*_tmp84*r + (1/2)*_tmp108*_tmp4*_tmp89*r - _tmp111 - _tmp114 - _tmp118 - _tmp121 - _tmp125
    _tmp127 = -_tmp114
    _tmp128 = -_tmp111
    _tmp129 = np.sin(_tmp19)
    _tmp130 = I2_xy*_tmp129
    _tmp131 = I2_yz*_tmp45
    _tmp132 = -_tmp124 + _tmp130*_tmp5 + _tmp131*_tmp5
    _tmp133 = _tmp118 + _tmp128 + _tmp132
    _tmp134 = np.sin(th2)
    _tmp135 = I1_xy*_tmp134
    _tmp136 = I1_yz*_tmp43
    _tmp137 = -_tmp123 + _tmp135*_tmp5 + _tmp136*_tmp5
    _tmp138 = _tmp121 + _tmp127 + _tmp133 + _tmp137
    _tmp139 = _tmp115 + _tmp117
    _tmp140 = -_tmp119 + _tmp120
    _tmp141 = _tmp125 + _tmp127 + _tmp128 + _tmp139 + _tmp14*_tmp81*_tmp84 + _tmp14*_tmp88*_tmp89 + _tmp140
    _tmp142 = _tmp111 + _tmp132 + _tmp139
    _tmp143 = -_tmp114 - _tmp137 - _tmp140 - _tmp142
    _tmp144 = -_tmp142
    _tmp145 = _tmp130 + _tmp131
    _tmp146 = -_tmp135 - _tmp136 - _tmp145
    _tmp147 = -_tmp145
    _tmp148 = I2_yy + _tmp78
    _tmp149 = _tmp102 + _tmp148
    _tmp150 = 2*l
    _tmp151 = _tmp98 + _tmp99
    _tmp152 = _tmp151 + _tmp95 + _tmp97
    _tmp153 = _tmp150*(m1 + m2 + mt) + _tmp152
    _tmp154 = -2*_tmp153*_tmp53*_tmp68*theta_l_dot*theta_r_dot
    _tmp155 = theta_r_dot**2
    _tmp156 = 2*_tmp153*_tmp86
    _tmp157 = th3_dot**2
    _tmp158 = I2_xy*_tmp45
    _tmp159 = 4*_tmp4
    _tmp160 = _tmp158*_tmp159
    _tmp161 = I2_yz*_tmp129*_tmp159
    _tmp162 = _tmp150*_tmp4*_tmp60
    _tmp163 = _tmp162*_tmp59
    _tmp164 = _tmp162*_tmp65
    _tmp165 = -_tmp163 + _tmp164
    _tmp166 = -_tmp160 + _tmp161 + _tmp165
    _tmp167 = _tmp151 + _tmp166
    _tmp168 = th2_dot*th3_dot
    _tmp169 = 2*_tmp168
    _tmp170 = th1_dot**2
    _tmp171 = _tmp150*_tmp52
    _tmp172 = _tmp150*_tmp57
    _tmp173 = -_tmp172
    _tmp174 = _tmp152 - _tmp171 + _tmp173
    _tmp175 = _tmp165 + _tmp174
    _tmp176 = 2*_tmp4
    _tmp177 = np.sin(th3)
    _tmp178 = _tmp101*_tmp177
    _tmp179 = _tmp101*np.sin(_tmp103)
    _tmp180 = I2_xz*_tmp84
    _tmp181 = _tmp81*_tmp93
    _tmp182 = -_tmp159*_tmp180 + _tmp163 + _tmp164 + _tmp176*_tmp181
    _tmp183 = _tmp176*_tmp178 + _tmp176*_tmp179 + _tmp182
    _tmp184 = -_tmp98 + _tmp99
    _tmp185 = _tmp183 + _tmp184
    _tmp186 = _tmp5*th1_dot
    _tmp187 = _tmp186*theta_r_dot
    _tmp188 = _tmp5*th3_dot
    _tmp189 = _tmp188*theta_l_dot
    _tmp190 = th2_dot**2
    _tmp191 = I1_xy*_tmp43
    _tmp192 = _tmp159*_tmp191
    _tmp193 = I1_yz*_tmp134*_tmp159
    _tmp194 = I1_xz*_tmp89
    _tmp195 = _tmp88*_tmp91
    _tmp196 = _tmp159*_tmp179 - _tmp159*_tmp194 + _tmp171 + _tmp173 + _tmp176*_tmp195 + _tmp182
    _tmp197 = _tmp184 + _tmp196 - _tmp95 + _tmp97
    _tmp198 = _tmp5*th2_dot
    _tmp199 = _tmp198*theta_l_dot
    _tmp200 = theta_l_dot**2
    _tmp201 = _tmp163 - _tmp164
    _tmp202 = _tmp160 - _tmp161 + _tmp201
    _tmp203 = _tmp151 + _tmp202
    _tmp204 = _tmp152 + _tmp171 + _tmp172
    _tmp205 = _tmp201 + _tmp204
    _tmp206 = _tmp98 - _tmp99
    _tmp207 = _tmp183 + _tmp206
    _tmp208 = th1_dot*th3_dot
    _tmp209 = _tmp188*theta_r_dot
    _tmp210 = _tmp196 + _tmp206 + _tmp95 - _tmp97
    _tmp211 = th1_dot*th2_dot
    _tmp212 = _tmp198*theta_r_dot
    _tmp213 = -I2_yz*_tmp129 + _tmp158
    _tmp214 = -_tmp213
    _tmp215 = _tmp86*theta_l_dot*theta_r_dot
    _tmp216 = -2*_tmp180 + _tmp181
    _tmp217 = _tmp178 + _tmp179 + _tmp216
    _tmp218 = 2*_tmp179 - 2*_tmp194 + _tmp195 + _tmp216
    _tmp219 = (1/4)*_tmp4*_tmp53
    _tmp220 = _tmp200*_tmp219
    _tmp221 = _tmp155*_tmp219
    _tmp222 = _tmp186*theta_l_dot
    _tmp223 = _tmp50*l
    _tmp224 = _tmp60*l
    _tmp225 = _tmp224*_tmp59 + _tmp224*_tmp65
    _tmp226 = (1/2)*_tmp170
    _tmp227 = -_tmp155 + _tmp200
    _tmp228 = _tmp96*(-_tmp155 - _tmp200 + 2*theta_l_dot*theta_r_dot)
    _tmp229 = _tmp0*_tmp228 + _tmp227*_tmp3*_tmp61
    _tmp230 = -_tmp0*_tmp227*_tmp61 + _tmp228*_tmp3
    _tmp231 = (1/2)*_tmp86
    _tmp232 = _tmp155*_tmp231 + _tmp187 + (1/2)*_tmp190 + _tmp200*_tmp231 + _tmp226 - _tmp4*r*th1_dot*theta_l_dot - _tmp53*_tmp68*theta_l_dot*theta_r_dot
    _tmp233 = _tmp199 - _tmp211 - _tmp212 + _tmp232
    _tmp234 = -_tmp233*l1
    _tmp235 = -_tmp199 + _tmp211 + _tmp212 + _tmp232
    _tmp236 = -_tmp235*l1
    _tmp237 = (1/2)*_tmp157 + _tmp168
    _tmp238 = l2*(-_tmp189 + _tmp208 + _tmp209 - _tmp233 - _tmp237)
    _tmp239 = l2*(_tmp189 - _tmp208 - _tmp209 - _tmp235 - _tmp237)
    # Outputs
    _JT = np.zeros(_batch + (5, 5))
    _JT[..., 0, 0] = _tmp8
    _JT[..., 0, 1] = -_tmp10 + _tmp9
    _JT[..., 0, 2] = _tmp26 + _tmp8
    _JT[..., 0, 3] = -_tmp10 + (1/2)*_tmp3*r - _tmp31
    _JT[..., 1, 0] = _tmp2 - _tmp7
    _JT[..., 1, 1] = _tmp32
    _JT[..., 1, 2] = (1/2)*_tmp0*r - _tmp26 - _tmp7
    _JT[..., 1, 3] = _tmp31 + _tmp32
    _JT[..., 2, 2] = -_tmp34 - _tmp36 - _tmp37 - _tmp38
    _JT[..., 2, 3] = _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40
    _JT[..., 3, 2] = -_tmp34 + _tmp37 + _tmp41
    _JT[..., 3, 3] = (1/2)*_tmp27*l1 - _tmp39 - _tmp42
    _JT[..., 3, 4] = _tmp44 + _tmp46
    _JT[..., 4, 2] = _tmp41
    _JT[..., 4, 3] = -_tmp42
    _JT[..., 4, 4] = _tmp46
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp106 + _tmp55 + _tmp58 + _tmp63 - _tmp66
    _Mr[..., 0, 1] = _tmp109
    _Mr[..., 0, 2] = _tmp126
    _Mr[..., 0, 3] = _tmp138
    _Mr[..., 0, 4] = _tmp133
    _Mr[..., 1, 0] = _tmp109
    _Mr[..., 1, 1] = _tmp106 - _tmp55 - _tmp58 - _tmp63 + _tmp66
    _Mr[..., 1, 2] = _tmp141
    _Mr[..., 1, 3] = _tmp143
    _Mr[..., 1, 4] = _tmp144
    _Mr[..., 2, 0] = _tmp126
    _Mr[..., 2, 1] = _tmp141
    _Mr[..., 2, 2] = _tmp102 + _tmp104 + _tmp122 + _tmp85 + _tmp90 + _tmp92 + _tmp94
    _Mr[..., 2, 3] = _tmp146
    _Mr[..., 2, 4] = _tmp147
    _Mr[..., 3, 0] = _tmp138
    _Mr[..., 3, 1] = _tmp143
    _Mr[..., 3, 2] = _tmp146
    _Mr[..., 3, 3] = I1_yy + 2*_tmp102 + _tmp148 + _tmp87
    _Mr[..., 3, 4] = _tmp149
    _Mr[..., 4, 0] = _tmp133
    _Mr[..., 4, 1] = _tmp144
    _Mr[..., 4, 2] = _tmp147
    _Mr[..., 4, 3] = _tmp149
    _Mr[..., 4, 4] = _tmp148
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = _tmp112*(-_tmp154 - _tmp155*_tmp156 - _tmp157*_tmp167 - _tmp167*_tmp169 - _tmp170*_tmp175 - 2*_tmp175*_tmp187 + 2*_tmp175*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp185*_tmp189 + 2*_tmp185*_tmp4*r*th3_dot*theta_r_dot + 2*_tmp185*th1_dot*th3_dot - _tmp190*(_tmp166 + _tmp174 - _tmp192 + _tmp193) - 2*_tmp197*_tmp199 + 2*_tmp197*_tmp4*r*th2_dot*theta_r_dot + 2*_tmp197*th1_dot*th2_dot)
    _Vr[..., 1] = _tmp112*(-_tmp154 - _tmp156*_tmp200 - _tmp157*_tmp203 - _tmp169*_tmp203 - _tmp170*_tmp205 - 2*_tmp187*_tmp205 - _tmp190*(_tmp192 - _tmp193 + _tmp202 + _tmp204) + 2*_tmp205*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp207*_tmp208 - 2*_tmp207*_tmp209 + 2*_tmp207*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp210*_tmp211 - 2*_tmp210*_tmp212 + 2*_tmp210*_tmp4*r*th2_dot*theta_l_dot)
    _Vr[..., 2] = _tmp150*_tmp215*(-_tmp100*_tmp43*_tmp60 + _tmp134*_tmp177*lc2*m2 - _tmp43*_tmp49 - _tmp44*m2)*np.sin(th1) + _tmp157*_tmp214 + _tmp169*_tmp214 - _tmp175*_tmp220 + _tmp189*_tmp217 + _tmp190*(I1_yz*_tmp134 - _tmp191 - _tmp213) + _tmp199*_tmp218 + _tmp205*_tmp221 - _tmp208*_tmp217 - _tmp209*_tmp217 - _tmp211*_tmp218 - _tmp212*_tmp218
    _Vr[..., 3] = (1/4)*_tmp155*_tmp210*_tmp4*_tmp53 - _tmp157*_tmp178 - _tmp169*_tmp178 + (1/2)*_tmp170*_tmp218 + (1/4)*_tmp197*_tmp200*_tmp4*_tmp53 - _tmp215*(_tmp218 + _tmp223*_tmp47 - _tmp223*_tmp56 + _tmp225) - _tmp218*_tmp222 + _tmp218*_tmp4*r*th1_dot*theta_r_dot
    _Vr[..., 4] = _tmp178*_tmp190 + _tmp185*_tmp220 + _tmp187*_tmp217 + _tmp207*_tmp221 - _tmp215*(_tmp217 + _tmp225) - _tmp217*_tmp222 + _tmp217*_tmp226
    _Jdv = np.zeros(_batch + (5,))
    _Jdv[..., 0] = _tmp229
    _Jdv[..., 1] = _tmp230
    _Jdv[..., 2] = _tmp229 + _tmp234*_tmp28 + _tmp236*_tmp27 + _tmp238*_tmp30 + _tmp239*_tmp29
    _Jdv[..., 3] = _tmp13*_tmp236 + _tmp18*_tmp234 + _tmp22*_tmp239 + _tmp230 + _tmp238*_tmp25
    _Jdv[..., 4] = -_tmp129*l2*(_tmp157 + _tmp169 + _tmp190) - _tmp134*_tmp190*l1
    # _Z = _JT^-1 _Mr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_JT.reshape(_batch + (25,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b0_4, _b1_0, _b1_1, _b1_2, _b1_3, _b1_4, _b2_0, _b2_1, _b2_2, _b2_3, _b2_4, _b3_0, _b3_1, _b3_2, _b3_3, _b3_4, _b4_0, _b4_1, _b4_2, _b4_3, _b4_4, = _split(_Mr.reshape(_batch + (25,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Z = np.zeros(_batch + (5, 5))
    _Z[..., 0, 0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184)
    _Z[..., 0, 1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184)
    _Z[..., 0, 2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184)
    _Z[..., 0, 3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184)
    _Z[..., 0, 4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184)
    _Z[..., 1, 0] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210)
    _Z[..., 1, 1] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210)
    _Z[..., 1, 2] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210)
    _Z[..., 1, 3] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210)
    _Z[..., 1, 4] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210)
    _Z[..., 2, 0] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239)
    _Z[..., 2, 1] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239)
    _Z[..., 2, 2] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239)
    _Z[..., 2, 3] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239)
    _Z[..., 2, 4] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239)
    _Z[..., 3, 0] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261)
    _Z[..., 3, 1] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261)
    _Z[..., 3, 2] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261)
    _Z[..., 3, 3] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261)
    _Z[..., 3, 4] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261)
    _Z[..., 4, 0] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294)
    _Z[..., 4, 1] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294)
    _Z[..., 4, 2] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294)
    _Z[..., 4, 3] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294)
    _Z[..., 4, 4] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294)
    _ZT = np.swapaxes(_Z, -1, -2)
    # _Mbar = _JT^-1 _ZT (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_JT.reshape(_batch + (25,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b0_4, _b1_0, _b1_1, _b1_2, _b1_3, _b1_4, _b2_0, _b2_1, _b2_2, _b2_3, _b2_4, _b3_0, _b3_1, _b3_2, _b3_3, _b3_4, _b4_0, _b4_1, _b4_2, _b4_3, _b4_4, = _split(_ZT.reshape(_batch + (25,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)
    _s128 = _a1_1*_a1_2
    _s129 = _a1_3*_a2_1
    _s130 = _s129 + _s88
    _s131 = _s128 + _s130
    _s132 = _a1_1*_a2_2
    _s133 = _a2_1*_a2_3
    _s134 = _s133 + _s58
    _s135 = _s132 + _s134
    _s136 = _a1_1*_a4_2
    _s137 = _a2_1*_a4_3 + _s66
    _s138 = _s136 + _s137
    _s139 = _a0_2*_a1_1
    _s140 = _a0_3*_a2_1 + _s139
    _s141 = _a2_3 + _a4_4
    _s142 = -_s141
    _s143 = _a1_3*_a2_2
    _s144 = _a1_4*_a4_2
    _s145 = _s143 + _s144
    _s146 = _a2_4*_a4_3
    _s147 = -_a2_3*_a4_4 + _s146
    _s148 = -_a1_2*_s142 - _s145 - _s147
    _s149 = _a2_2*_a2_3
    _s150 = _a2_2*_a4_3
    _s151 = _a2_3*_a4_4 - _s146
    _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145
    _s153 = -_a1_2 - _s141
    _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138)
    _s155 = _s128 + _s89
    _s156 = _a1_1*_a3_2
    _s157 = _s156 + _s78
    _s158 = _s136 + _s81
    _s159 = _a1_3*_a3_2 + _s144
    _s160 = -_a1_2*_s22 - _s159 - _s27
    _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22
    _s162 = -_a1_2 - _s21
    _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158)
    _s164 = _a1_4*_a3_1
    _s165 = _s129 + _s164
    _s166 = _s128 + _s165
    _s167 = _a2_4*_a3_1
    _s168 = _s133 + _s167
    _s169 = _s132 + _s168
    _s170 = _a3_1*_a3_4
    _s171 = _a2_1*_a3_3 + _s170
    _s172 = _s156 + _s171
    _s173 = _a2_3 + _a3_4
    _s174 = -_s173
    _s175 = _a1_4*_a3_2 + _s143
    _s176 = _a2_4*_a3_3
    _s177 = -_a2_3*_a3_4 + _s176
    _s178 = -_a1_2*_s174 - _s175 - _s177
    _s179 = _a2_4*_a3_2
    _s180 = _a2_2*_a3_3
    _s181 = _a2_3*_a3_4 - _s176
    _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175
    _s183 = -_a1_2 - _s173
    _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172)
    _s185 = _a1_0*_a1_2
    _s186 = _s185 + _s20
    _s187 = _a1_0*_a3_2
    _s188 = _s187 + _s8
    _s189 = _a1_0*_a4_2
    _s190 = _s12 + _s189
    _s191 = _a0_2*_a1_0
    _s192 = _a0_3*_a3_0
    _s193 = _a0_4*_a4_0
    _s194 = _s192 + _s193
    _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190)
    _s196 = _a1_4*_a3_0
    _s197 = _a1_3*_a2_0
    _s198 = _s185 + _s197
    _s199 = _s196 + _s198
    _s200 = _a2_4*_a3_0
    _s201 = _a2_0*_a2_3
    _s202 = _a1_0*_a2_2 + _s201
    _s203 = _s200 + _s202
    _s204 = _a3_0*_a3_4
    _s205 = _a2_0*_a3_3 + _s204
    _s206 = _s187 + _s205
    _s207 = _a0_4*_a3_0
    _s208 = _a0_3*_a2_0
    _s209 = _s191 + _s208
    _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206)
    _s211 = _a0_2*_a2_0
    _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)
    _s213 = _s19 + _s198
    _s214 = _s2 + _s202
    _s215 = _a2_0*_a4_3 + _s11
    _s216 = _s189 + _s215
    _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216)
    _s218 = _a0_1*_a2_0
    _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)
    _s220 = _a1_0*_a1_1
    _s221 = _s197 + _s220
    _s222 = _s19 + _s221
    _s223 = _a1_0*_a2_1
    _s224 = _s201 + _s223
    _s225 = _s2 + _s224
    _s226 = _a1_0*_a4_1
    _s227 = _s215 + _s226
    _s228 = _a0_1*_a1_0
    _s229 = _s208 + _s228
    _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147)
    _s231 = _s20 + _s220
    _s232 = _a1_0*_a3_1
    _s233 = _s232 + _s8
    _s234 = _s12 + _s226
    _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89)
    _s236 = _s196 + _s221
    _s237 = _s200 + _s224
    _s238 = _s205 + _s232
    _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177)
    _s240 = _s19 + _s220
    _s241 = _s240 + _s53
    _s242 = _s232 + _s42
    _s243 = _s242 + _s7
    _s244 = _s11 + _s226
    _s245 = _s244 + _s46
    _s246 = _a0_2*_a3_0
    _s247 = _s193 + _s246
    _s248 = _a1_2*_a3_1
    _s249 = _s248 + _s88
    _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60)
    _s251 = _s17 + _s220
    _s252 = _s196 + _s251
    _s253 = _s0 + _s223
    _s254 = _s200 + _s253
    _s255 = _s232 + _s5
    _s256 = _s204 + _s255
    _s257 = _s211 + _s228
    _s258 = _a2_2 + _a3_4
    _s259 = -_s258
    _s260 = _s164 + _s86
    _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260)
    _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)
    _s263 = _s17 + _s240
    _s264 = _s2 + _s253
    _s265 = _s10 + _s244
    _s266 = _a2_2 + _a4_4
    _s267 = -_s266
    _s268 = _s86 + _s88
    _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268)
    _s270 = _a0_3*_a4_0
    _s271 = _s246 + _s270
    _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)
    _s273 = _s110 + _s251
    _s274 = _s101 + _s253
    _s275 = _s105 + _s226
    _s276 = _s10 + _s275
    _s277 = _a2_2 + _a4_3
    _s278 = -_s277
    _s279 = _a2_3*_a4_2
    _s280 = _a1_3*_a4_1
    _s281 = _s280 + _s86
    _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281)
    _s283 = _s110 + _s220 + _s53
    _s284 = _s103 + _s242
    _s285 = _s275 + _s46
    _s286 = _s248 + _s280
    _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286)
    _s288 = _s18 + _s251
    _s289 = _s1 + _s253
    _s290 = _s255 + _s6
    _s291 = _a2_2 + _a3_3
    _s292 = -_s291
    _s293 = _s86 + _s87
    _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293)
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _Mbar = np.zeros(_batch + (5, 5))
    _Mbar[..., 0, 0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184)
    _Mbar[..., 0, 1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184)
    _Mbar[..., 0, 2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184)
    _Mbar[..., 0, 3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184)
    _Mbar[..., 0, 4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184)
    _Mbar[..., 1, 0] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210)
    _Mbar[..., 1, 1] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210)
    _Mbar[..., 1, 2] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210)
    _Mbar[..., 1, 3] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210)
    _Mbar[..., 1, 4] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210)
    _Mbar[..., 2, 0] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239)
    _Mbar[..., 2, 1] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239)
    _Mbar[..., 2, 2] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239)
    _Mbar[..., 2, 3] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239)
    _Mbar[..., 2, 4] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239)
    _Mbar[..., 3, 0] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261)
    _Mbar[..., 3, 1] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261)
    _Mbar[..., 3, 2] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261)
    _Mbar[..., 3, 3] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261)
    _Mbar[..., 3, 4] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261)
    _Mbar[..., 4, 0] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294)
    _Mbar[..., 4, 1] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294)
    _Mbar[..., 4, 2] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294)
    _Mbar[..., 4, 3] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294)
    _Mbar[..., 4, 4] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294)
    # _a = _JT^-1 _Vr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a0_4, _a1_0, _a1_1, _a1_2, _a1_3, _a1_4, _a2_0, _a2_1, _a2_2, _a2_3, _a2_4, _a3_0, _a3_1, _a3_2, _a3_3, _a3_4, _a4_0, _a4_1, _a4_2, _a4_3, _a4_4, = _split(_JT.reshape(_batch + (25,)))
    _b0_0, _b1_0, _b2_0, _b3_0, _b4_0, = _split(_Vr.reshape(_batch + (5,)))
    _s0 = _a2_0*_a2_2
    _s1 = _a2_3*_a3_0
    _s2 = _a2_4*_a4_0
    _s3 = _s1 + _s2
    _s4 = _s0 + _s3
    _s5 = _a2_0*_a3_2
    _s6 = _a3_0*_a3_3
    _s7 = _a3_4*_a4_0
    _s8 = _s6 + _s7
    _s9 = _s5 + _s8
    _s10 = _a2_0*_a4_2
    _s11 = _a4_0*_a4_4
    _s12 = _a3_0*_a4_3 + _s11
    _s13 = _s10 + _s12
    _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13
    _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13
    _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13
    _s17 = _a1_2*_a2_0
    _s18 = _a1_3*_a3_0
    _s19 = _a1_4*_a4_0
    _s20 = _s18 + _s19
    _s21 = _a3_3 + _a4_4
    _s22 = -_s21
    _s23 = _a2_3*_a3_2
    _s24 = _a2_4*_a4_2
    _s25 = _s23 + _s24
    _s26 = _a3_4*_a4_3
    _s27 = -_a3_3*_a4_4 + _s26
    _s28 = -_a2_2*_s22 - _s25 - _s27
    _s29 = _a3_4*_a4_2
    _s30 = _a3_2*_a3_3 + _s29
    _s31 = _a3_2*_a4_3
    _s32 = _a4_2*_a4_4
    _s33 = _s31 + _s32
    _s34 = _a3_3*_a4_4 - _s26
    _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25
    _s36 = -_a2_2 - _s21
    _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13)
    _s38 = _a2_0*_a2_1
    _s39 = _a2_2*_a3_0 + _s38
    _s40 = _s2 + _s39
    _s41 = _a2_0*_a3_1
    _s42 = _a3_0*_a3_2
    _s43 = _s41 + _s42
    _s44 = _s43 + _s7
    _s45 = _a2_0*_a4_1
    _s46 = _a3_0*_a4_2
    _s47 = _s45 + _s46
    _s48 = _s11 + _s47
    _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48
    _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48
    _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48
    _s52 = _a1_1*_a2_0
    _s53 = _a1_2*_a3_0
    _s54 = _s52 + _s53
    _s55 = _a3_2 + _a4_4
    _s56 = -_s55
    _s57 = _a2_2*_a3_1
    _s58 = _a2_4*_a4_1
    _s59 = _s57 + _s58
    _s60 = -_a3_2*_a4_4 + _s29
    _s61 = -_a2_1*_s56 - _s59 - _s60
    _s62 = _a3_1*_a3_2
    _s63 = _a3_4*_a4_1
    _s64 = _s62 + _s63
    _s65 = _a3_1*_a4_2
    _s66 = _a4_1*_a4_4
    _s67 = _s65 + _s66
    _s68 = _a3_2*_a4_4 - _s29
    _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59
    _s70 = -_a2_1 - _s55
    _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48)
    _s72 = _a2_1*_a2_2
    _s73 = _a2_3*_a3_1
    _s74 = _s58 + _s73
    _s75 = _s72 + _s74
    _s76 = _a2_1*_a3_2
    _s77 = _a3_1*_a3_3
    _s78 = _s63 + _s77
    _s79 = _s76 + _s78
    _s80 = _a2_1*_a4_2
    _s81 = _a3_1*_a4_3 + _s66
    _s82 = _s80 + _s81
    _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82
    _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82
    _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82
    _s86 = _a1_2*_a2_1
    _s87 = _a1_3*_a3_1
    _s88 = _a1_4*_a4_1
    _s89 = _s87 + _s88
    _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82)
    _s91 = _s3 + _s38
    _s92 = _s41 + _s8
    _s93 = _s12 + _s45
    _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93
    _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93
    _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93
    _s97 = -_a2_1*_s22 - _s27 - _s74
    _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74
    _s99 = -_a2_1 - _s21
    _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93)
    _s101 = _a2_3*_a4_0
    _s102 = _s101 + _s39
    _s103 = _a3_3*_a4_0
    _s104 = _s103 + _s43
    _s105 = _a4_0*_a4_3
    _s106 = _s105 + _s47
    _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106
    _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106
    _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106
    _s110 = _a1_3*_a4_0
    _s111 = _a3_2 + _a4_3
    _s112 = -_s111
    _s113 = _a2_3*_a4_1
    _s114 = _s113 + _s57
    _s115 = _a3_3*_a4_2
    _s116 = -_a3_2*_a4_3 + _s115
    _s117 = -_a2_1*_s112 - _s114 - _s116
    _s118 = _a3_3*_a4_1 + _s62
    _s119 = _a4_1*_a4_3
    _s120 = _s119 + _s65
    _s121 = -_s115 + _s31
    _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114
    _s123 = -_a2_1 - _s111
    _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106)
    _s125 = _a0_4*_a4_1
    _s126 = _a0_3*_a3_1 + _s125
    _s127 = _a1_1*_a1_2
    _s128 = _a1_3*_a2_1
    _s129 = _s128 + _s88
    _s130 = _s127 + _s129
    _s131 = _a1_1*_a2_2
    _s132 = _a2_1*_a2_3
    _s133 = _s132 + _s58
    _s134 = _s131 + _s133
    _s135 = _a1_1*_a4_2
    _s136 = _a2_1*_a4_3 + _s66
    _s137 = _s135 + _s136
    _s138 = _a0_2*_a1_1
    _s139 = _a0_3*_a2_1 + _s138
    _s140 = _a2_3 + _a4_4
    _s141 = -_s140
    _s142 = _a1_3*_a2_2
    _s143 = _a1_4*_a4_2
    _s144 = _s142 + _s143
    _s145 = _a2_4*_a4_3
    _s146 = -_a2_3*_a4_4 + _s145
    _s147 = -_a1_2*_s141 - _s144 - _s146
    _s148 = _a2_2*_a2_3
    _s149 = _a2_2*_a4_3
    _s150 = _a2_3*_a4_4 - _s145
    _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144
    _s152 = -_a1_2 - _s140
    _s153 = _s127 + _s89
    _s154 = _a1_1*_a3_2
    _s155 = _s154 + _s78
    _s156 = _s135 + _s81
    _s157 = _a1_3*_a3_2 + _s143
    _s158 = -_a1_2*_s22 - _s157 - _s27
    _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22
    _s160 = -_a1_2 - _s21
    _s161 = _a1_4*_a3_1
    _s162 = _s128 + _s161
    _s163 = _s127 + _s162
    _s164 = _a2_4*_a3_1
    _s165 = _s132 + _s164
    _s166 = _s131 + _s165
    _s167 = _a3_1*_a3_4
    _s168 = _a2_1*_a3_3 + _s167
    _s169 = _s154 + _s168
    _s170 = _a2_3 + _a3_4
    _s171 = -_s170
    _s172 = _a1_4*_a3_2 + _s142
    _s173 = _a2_4*_a3_3
    _s174 = -_a2_3*_a3_4 + _s173
    _s175 = -_a1_2*_s171 - _s172 - _s174
    _s176 = _a2_4*_a3_2
    _s177 = _a2_2*_a3_3
    _s178 = _a2_3*_a3_4 - _s173
    _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172
    _s180 = -_a1_2 - _s170
    _s181 = _a1_0*_a1_2
    _s182 = _s181 + _s20
    _s183 = _a1_0*_a3_2
    _s184 = _s183 + _s8
    _s185 = _a1_0*_a4_2
    _s186 = _s12 + _s185
    _s187 = _a0_2*_a1_0
    _s188 = _a0_3*_a3_0
    _s189 = _a0_4*_a4_0
    _s190 = _s188 + _s189
    _s191 = _a1_4*_a3_0
    _s192 = _a1_3*_a2_0
    _s193 = _s181 + _s192
    _s194 = _s191 + _s193
    _s195 = _a2_4*_a3_0
    _s196 = _a2_0*_a2_3
    _s197 = _a1_0*_a2_2 + _s196
    _s198 = _s195 + _s197
    _s199 = _a3_0*_a3_4
    _s200 = _a2_0*_a3_3 + _s199
    _s201 = _s183 + _s200
    _s202 = _a0_4*_a3_0
    _s203 = _a0_3*_a2_0
    _s204 = _s187 + _s203
    _s205 = _a0_2*_a2_0
    _s206 = _s19 + _s193
    _s207 = _s197 + _s2
    _s208 = _a2_0*_a4_3 + _s11
    _s209 = _s185 + _s208
    _s210 = _a0_1*_a2_0
    _s211 = _a1_0*_a1_1
    _s212 = _s192 + _s211
    _s213 = _s19 + _s212
    _s214 = _a1_0*_a2_1
    _s215 = _s196 + _s214
    _s216 = _s2 + _s215
    _s217 = _a1_0*_a4_1
    _s218 = _s208 + _s217
    _s219 = _a0_1*_a1_0
    _s220 = _s203 + _s219
    _s221 = _s20 + _s211
    _s222 = _a1_0*_a3_1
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
    _s234 = _a0_2*_a3_0
    _s235 = _s189 + _s234
    _s236 = _a1_2*_a3_1
    _s237 = _s236 + _s88
    _s238 = _s17 + _s211
    _s239 = _s191 + _s238
    _s240 = _s0 + _s214
    _s241 = _s195 + _s240
    _s242 = _s222 + _s5
    _s243 = _s199 + _s242
    _s244 = _s205 + _s219
    _s245 = _a2_2 + _a3_4
    _s246 = -_s245
    _s247 = _s161 + _s86
    _s248 = _s17 + _s228
    _s249 = _s2 + _s240
    _s250 = _s10 + _s232
    _s251 = _a2_2 + _a4_4
    _s252 = -_s251
    _s253 = _s86 + _s88
    _s254 = _a0_3*_a4_0
    _s255 = _s234 + _s254
    _s256 = _s110 + _s238
    _s257 = _s101 + _s240
    _s258 = _s105 + _s217
    _s259 = _s10 + _s258
    _s260 = _a2_2 + _a4_3
    _s261 = -_s260
    _s262 = _a2_3*_a4_2
    _s263 = _a1_3*_a4_1
    _s264 = _s263 + _s86
    _s265 = _s110 + _s211 + _s53
    _s266 = _s103 + _s230
    _s267 = _s258 + _s46
    _s268 = _s236 + _s263
    _s269 = _s18 + _s238
    _s270 = _s1 + _s240
    _s271 = _s242 + _s6
    _s272 = _a2_2 + _a3_3
    _s273 = -_s272
    _s274 = _s86 + _s87
    _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124
    _inv = 1/_det
    _a = np.zeros(_batch + (5,))
    _a[..., 0] = _inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169)))
    _a[..., 1] = _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201)))
    _a[..., 2] = _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174)))
    _a[..., 3] = _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247)))
    _a[..., 4] = _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274)))
    _b = np.matmul(_Mbar, _Jdv[..., None])[..., 0]
    _out = _a - _b
    # Total ops: 726
    return _out
