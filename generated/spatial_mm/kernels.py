# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:39a3cc80548a3c0429c3ea876f2b7830e94dae0df8a61f11b7d633047ec57eb5
# content:  sha256:f5ae0c87769f9a718626cc08420ad43f4b930bd48fe542e93fdcaf6b24c735f5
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
    "mass_matrix": {"args": ["q", "p"], "shape": [6, 6], "meaning": "mass matrix M(q)", "ops": 113},
    "bias": {"args": ["q", "qd", "p"], "shape": [6], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 170},
    "input_matrix": {"args": ["q", "p"], "shape": [6, 5], "meaning": "input matrix E(q)", "ops": 8},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 6], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [6, 5], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 14},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "reduced mass matrix S^T M S", "ops": 227},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [5], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 362},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 270},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [11], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 556},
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


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = m0 + m1 + m2 + mt
    _tmp1 = phi + th1
    _tmp2 = math.sin(_tmp1)
    _tmp3 = th2 + th3
    _tmp4 = math.cos(_tmp3)
    _tmp5 = lc2*m2
    _tmp6 = _tmp4*_tmp5
    _tmp7 = math.cos(th2)
    _tmp8 = l1*m2
    _tmp9 = _tmp8 + lc1*m1
    _tmp10 = _tmp7*_tmp9
    _tmp11 = _tmp10*_tmp2 + _tmp2*_tmp6
    _tmp12 = -_tmp11 + l*m0*math.sin(phi)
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
    _tmp23 = _tmp22 - l*m0*math.cos(phi)
    _tmp24 = _tmp16*_tmp2
    _tmp25 = -_tmp19*_tmp2 - _tmp24
    _tmp26 = -_tmp24
    _tmp27 = 2*th2
    _tmp28 = l1**2*m2
    _tmp29 = lc1**2*m1
    _tmp30 = lc2**2*m2
    _tmp31 = _tmp8*lc2
    _tmp32 = _tmp31*math.cos(th3)
    _tmp33 = _tmp27 + 2*th3
    _tmp34 = _tmp28 + _tmp29
    _tmp35 = (1/2)*I1_xx + I1_xz*math.sin(_tmp27) + (1/2)*I1_zz + (1/2)*I2_xx + I2_xz*math.sin(_tmp33) + (1/2)*I2_zz + It_zz + (1/2)*_tmp28 + (1/2)*_tmp29 + (1/2)*_tmp30 + _tmp31*math.cos(_tmp27 + th3) + _tmp32 + (1/2)*(-I1_xx + I1_zz + _tmp34)*math.cos(_tmp27) + (1/2)*(-I2_xx + I2_zz + _tmp30)*math.cos(_tmp33)
    _tmp36 = I2_xy*_tmp15 + I2_yz*_tmp4
    _tmp37 = -I1_xy*_tmp18 - I1_yz*_tmp7 - _tmp36
    _tmp38 = -_tmp36
    _tmp39 = I2_yy + _tmp30
    _tmp40 = _tmp32 + _tmp39
    _out = [[_tmp0, 0, _tmp12, _tmp13, _tmp20, _tmp21, ], [0, _tmp0, _tmp23, _tmp22, _tmp25, _tmp26, ], [_tmp12, _tmp23, I0_zz + _tmp35 + l**2*m0, _tmp35, _tmp37, _tmp38, ], [_tmp13, _tmp22, _tmp35, _tmp35, _tmp37, _tmp38, ], [_tmp20, _tmp25, _tmp37, _tmp37, I1_yy + 2*_tmp32 + _tmp34 + _tmp39, _tmp40, ], [_tmp21, _tmp26, _tmp38, _tmp38, _tmp40, _tmp39, ], ]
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
    # Intermediate terms (41)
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
    # Outputs
    _out = np.zeros(_batch + (6, 6))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 2] = _tmp12
    _out[..., 0, 3] = _tmp13
    _out[..., 0, 4] = _tmp20
    _out[..., 0, 5] = _tmp21
    _out[..., 1, 1] = _tmp0
    _out[..., 1, 2] = _tmp23
    _out[..., 1, 3] = _tmp22
    _out[..., 1, 4] = _tmp25
    _out[..., 1, 5] = _tmp26
    _out[..., 2, 0] = _tmp12
    _out[..., 2, 1] = _tmp23
    _out[..., 2, 2] = I0_zz + _tmp35 + l**2*m0
    _out[..., 2, 3] = _tmp35
    _out[..., 2, 4] = _tmp37
    _out[..., 2, 5] = _tmp38
    _out[..., 3, 0] = _tmp13
    _out[..., 3, 1] = _tmp22
    _out[..., 3, 2] = _tmp35
    _out[..., 3, 3] = _tmp35
    _out[..., 3, 4] = _tmp37
    _out[..., 3, 5] = _tmp38
    _out[..., 4, 0] = _tmp20
    _out[..., 4, 1] = _tmp25
    _out[..., 4, 2] = _tmp37
    _out[..., 4, 3] = _tmp37
    _out[..., 4, 4] = I1_yy + 2*_tmp32 + _tmp34 + _tmp39
    _out[..., 4, 5] = _tmp40
    _out[..., 5, 0] = _tmp21
    _out[..., 5, 1] = _tmp26
    _out[..., 5, 2] = _tmp38
    _out[..., 5, 3] = _tmp38
    _out[..., 5, 4] = _tmp40
    _out[..., 5, 5] = _tmp39
    # Total ops: 113
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, th3, = _q
    _, _, phi_dot, th1_dot, th2_dot, th3_dot, = _qd
    m0, _, _, _, _, _, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, _, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = math.sin(_tmp0)
    _tmp2 = _tmp1*phi_dot
    _tmp3 = th2 + th3
    _tmp4 = math.sin(_tmp3)
    _tmp5 = lc2*m2
    _tmp6 = _tmp4*_tmp5
    _tmp7 = 2*_tmp6*th3_dot
    _tmp8 = _tmp7*th1_dot
    _tmp9 = math.cos(_tmp0)
    _tmp10 = math.cos(_tmp3)
    _tmp11 = _tmp10*_tmp5
    _tmp12 = _tmp11*_tmp9
    _tmp13 = 2*th2_dot
    _tmp14 = _tmp13*th3_dot
    _tmp15 = th3_dot**2
    _tmp16 = math.cos(th2)
    _tmp17 = l1*m2
    _tmp18 = _tmp17 + lc1*m1
    _tmp19 = _tmp16*_tmp18
    _tmp20 = _tmp11 + _tmp19
    _tmp21 = _tmp20*_tmp9
    _tmp22 = phi_dot*th1_dot
    _tmp23 = 2*_tmp22
    _tmp24 = math.sin(th2)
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
    _tmp37 = 2*I2_xz*math.cos(_tmp36)
    _tmp38 = _tmp17*lc2
    _tmp39 = 2*_tmp38
    _tmp40 = _tmp16*_tmp39*_tmp4
    _tmp41 = math.sin(_tmp36)
    _tmp42 = -I2_xx + I2_zz + lc2**2*m2
    _tmp43 = th3_dot*(_tmp37 - _tmp40 - _tmp41*_tmp42)
    _tmp44 = -_tmp37 + _tmp41*_tmp42
    _tmp45 = -2*I1_xz*math.cos(_tmp35) + _tmp39*math.sin(_tmp35 + th3) + _tmp44 + (-I1_xx + I1_zz + l1**2*m2 + lc1**2*m1)*math.sin(_tmp35)
    _tmp46 = -_tmp45*th2_dot
    _tmp47 = _tmp14*_tmp34 + _tmp15*_tmp34 + _tmp28*(-I1_xy*_tmp16 + I1_yz*_tmp24 - _tmp33) + _tmp43*phi_dot + _tmp43*th1_dot + _tmp46*phi_dot + _tmp46*th1_dot
    _tmp48 = _tmp38*math.sin(th3)
    _tmp49 = (1/2)*_tmp45
    _tmp50 = _tmp40 + _tmp44
    _tmp51 = (1/2)*_tmp50
    _out = [_tmp1*_tmp26 + _tmp1*_tmp8 - _tmp12*_tmp14 - _tmp12*_tmp15 + _tmp2*_tmp25 + _tmp2*_tmp7 - _tmp21*_tmp23 - _tmp21*_tmp27 - _tmp21*_tmp28 + _tmp29*(-_tmp12 - _tmp19*_tmp9 + l*m0*math.cos(phi)), -_tmp14*_tmp30 - _tmp15*_tmp30 - _tmp23*_tmp32 - _tmp25*_tmp31 - _tmp26*_tmp9 - _tmp27*_tmp32 - _tmp28*_tmp32 + _tmp29*(-_tmp1*_tmp19 - _tmp30 + l*m0*math.sin(phi)) - _tmp31*_tmp7 - _tmp8*_tmp9, _tmp47, _tmp47, -_tmp14*_tmp48 - _tmp15*_tmp48 + _tmp22*_tmp45 + _tmp27*_tmp49 + _tmp29*_tmp49, _tmp22*_tmp50 + _tmp27*_tmp51 + _tmp28*_tmp48 + _tmp29*_tmp51, ]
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
    # Outputs
    _out = np.zeros(_batch + (6,))
    _out[..., 0] = _tmp1*_tmp26 + _tmp1*_tmp8 - _tmp12*_tmp14 - _tmp12*_tmp15 + _tmp2*_tmp25 + _tmp2*_tmp7 - _tmp21*_tmp23 - _tmp21*_tmp27 - _tmp21*_tmp28 + _tmp29*(-_tmp12 - _tmp19*_tmp9 + l*m0*np.cos(phi))
    _out[..., 1] = -_tmp14*_tmp30 - _tmp15*_tmp30 - _tmp23*_tmp32 - _tmp25*_tmp31 - _tmp26*_tmp9 - _tmp27*_tmp32 - _tmp28*_tmp32 + _tmp29*(-_tmp1*_tmp19 - _tmp30 + l*m0*np.sin(phi)) - _tmp31*_tmp7 - _tmp8*_tmp9
    _out[..., 2] = _tmp47
    _out[..., 3] = _tmp47
    _out[..., 4] = -_tmp14*_tmp48 - _tmp15*_tmp48 + _tmp22*_tmp45 + _tmp27*_tmp49 + _tmp29*_tmp49
    _out[..., 5] = _tmp22*_tmp50 + _tmp27*_tmp51 + _tmp28*_tmp48 + _tmp29*_tmp51
    # Total ops: 170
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
    _tmp0 = math.sin(th1)
    _tmp1 = math.cos(th2)
    _tmp2 = l1*m2
    _tmp3 = _tmp2 + lc1*m1
    _tmp4 = _tmp1*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = r**2
    _tmp7 = 1/b
    _tmp8 = _tmp6*_tmp7
    _tmp9 = _tmp5*_tmp8
    _tmp10 = th2 + th3
    _tmp11 = math.cos(_tmp10)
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
    _tmp32 = math.cos(_tmp31)
    _tmp33 = (1/2)*_tmp29*_tmp32
    _tmp34 = _tmp16*_tmp6
    _tmp35 = _tmp22 + _tmp24
    _tmp36 = -I1_xx + I1_zz + _tmp35
    _tmp37 = math.cos(_tmp30)
    _tmp38 = (1/2)*_tmp36*_tmp37
    _tmp39 = I1_xz*math.sin(_tmp30)
    _tmp40 = I2_xz*math.sin(_tmp31)
    _tmp41 = math.cos(th1)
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
    _tmp85 = I2_yy + _tmp26
    _tmp86 = _tmp81 + _tmp85
    _out = [[_tmp15 + _tmp49 + _tmp9, _tmp52, _tmp60, _tmp76, _tmp72, ], [_tmp52, -_tmp15 + _tmp49 - _tmp9, _tmp77, _tmp79, _tmp80, ], [_tmp60, _tmp77, _tmp33 + _tmp38 + _tmp39 + _tmp40 + _tmp46*math.cos(_tmp30 + th3) + _tmp56 + _tmp81, _tmp83, _tmp84, ], [_tmp76, _tmp79, _tmp83, I1_yy + _tmp35 + 2*_tmp81 + _tmp85, _tmp86, ], [_tmp72, _tmp80, _tmp84, _tmp86, _tmp85, ], ]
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
    # Intermediate terms (87)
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
    # Outputs
    _out = np.zeros(_batch + (5, 5))
    _out[..., 0, 0] = _tmp15 + _tmp49 + _tmp9
    _out[..., 0, 1] = _tmp52
    _out[..., 0, 2] = _tmp60
    _out[..., 0, 3] = _tmp76
    _out[..., 0, 4] = _tmp72
    _out[..., 1, 0] = _tmp52
    _out[..., 1, 1] = -_tmp15 + _tmp49 - _tmp9
    _out[..., 1, 2] = _tmp77
    _out[..., 1, 3] = _tmp79
    _out[..., 1, 4] = _tmp80
    _out[..., 2, 0] = _tmp60
    _out[..., 2, 1] = _tmp77
    _out[..., 2, 2] = _tmp33 + _tmp38 + _tmp39 + _tmp40 + _tmp46*np.cos(_tmp30 + th3) + _tmp56 + _tmp81
    _out[..., 2, 3] = _tmp83
    _out[..., 2, 4] = _tmp84
    _out[..., 3, 0] = _tmp76
    _out[..., 3, 1] = _tmp79
    _out[..., 3, 2] = _tmp83
    _out[..., 3, 3] = I1_yy + _tmp35 + 2*_tmp81 + _tmp85
    _out[..., 3, 4] = _tmp86
    _out[..., 4, 0] = _tmp72
    _out[..., 4, 1] = _tmp80
    _out[..., 4, 2] = _tmp84
    _out[..., 4, 3] = _tmp86
    _out[..., 4, 4] = _tmp85
    # Total ops: 227
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    _, _, _, _, _, mt, _, _, _, _, _, m1, I1_xx, _, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, _, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, _, = _p
    _tmp0 = math.cos(th1)
    _tmp1 = th2 + th3
    _tmp2 = math.cos(_tmp1)
    _tmp3 = lc2*m2
    _tmp4 = _tmp2*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = math.sin(_tmp1)
    _tmp7 = 1/b
    _tmp8 = 2*_tmp7
    _tmp9 = I2_xy*_tmp2
    _tmp10 = math.sin(th1)
    _tmp11 = 2*l
    _tmp12 = _tmp11*_tmp7
    _tmp13 = _tmp10*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = -I2_yz*_tmp6*_tmp8 + _tmp14 + _tmp8*_tmp9
    _tmp16 = _tmp15 - _tmp5
    _tmp17 = th2_dot*th3_dot
    _tmp18 = th3_dot**2
    _tmp19 = (1/2)*_tmp18
    _tmp20 = math.cos(th2)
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
    _tmp38 = _tmp22*math.cos(_tmp37)
    _tmp39 = _tmp1 - th1
    _tmp40 = _tmp3*math.cos(_tmp39)
    _tmp41 = _tmp38 + _tmp40
    _tmp42 = th1 + th2
    _tmp43 = _tmp22*math.cos(_tmp42)
    _tmp44 = _tmp1 + th1
    _tmp45 = _tmp3*math.cos(_tmp44)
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
    _tmp58 = math.sin(_tmp57)
    _tmp59 = -I2_xx + I2_zz + lc2**2*m2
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
    _tmp73 = -I1_yz*_tmp71*_tmp8 + _tmp72*_tmp8
    _tmp74 = th2_dot**2
    _tmp75 = (1/2)*_tmp74
    _tmp76 = 4*_tmp7
    _tmp77 = math.sin(_tmp44)
    _tmp78 = _tmp12*_tmp3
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
    _tmp93 = -I1_xx + I1_zz + l1**2*m2 + lc1**2*m1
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
    _tmp104 = _tmp12*_tmp22
    _tmp105 = math.sin(_tmp42)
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
    _out = [r*(_tmp102*(-_tmp100 + _tmp101 + _tmp69 + _tmp84 + _tmp95 + _tmp97) - _tmp108*_tmp89 + _tmp108*_tmp91 + _tmp16*_tmp17 + _tmp16*_tmp19 + _tmp27*_tmp33 + _tmp28*_tmp30 + _tmp28*_tmp50 - _tmp47*_tmp52 + _tmp49 + _tmp70*(_tmp55 + _tmp69) + _tmp75*(_tmp16 + _tmp24 - _tmp25 + _tmp73) - _tmp87*_tmp89 + _tmp87*_tmp91), r*(_tmp102*(_tmp100 - _tmp101 + _tmp115 - _tmp7*_tmp92*_tmp93 - _tmp84 + _tmp97) + _tmp109*_tmp17 + _tmp109*_tmp19 - _tmp111*_tmp30 + _tmp111*_tmp33 - _tmp111*_tmp50 - _tmp113*_tmp47 + _tmp118*_tmp89 - _tmp118*_tmp91 + _tmp120*_tmp89 - _tmp120*_tmp91 + _tmp49 + _tmp70*(_tmp115 - _tmp55) + _tmp75*(-_tmp110 - _tmp15 - _tmp73)), -_tmp10*_tmp11*_tmp124*(_tmp23 + _tmp4) - _tmp102*_tmp129 + _tmp111*_tmp52*_tmp7 + _tmp113*_tmp28*_tmp7 + _tmp122*_tmp123 + _tmp122*_tmp18 + _tmp128*_tmp88 - _tmp128*_tmp90 + _tmp130*_tmp88 - _tmp130*_tmp90 + _tmp70*(_tmp114 - _tmp125 + _tmp63) + _tmp74*(I1_yz*_tmp71 - _tmp121 - _tmp72), (1/4)*_tmp107*_tmp112*_tmp34*_tmp7 + (1/4)*_tmp119*_tmp34*_tmp51*_tmp7 - _tmp123*_tmp82 - _tmp124*(-_tmp103*_tmp131 + _tmp105*_tmp131 + _tmp129 + _tmp133) + (1/2)*_tmp129*_tmp29 - _tmp129*_tmp33 + _tmp129*_tmp7*r*th1_dot*theta_r_dot - _tmp18*_tmp82, _tmp112*_tmp134*_tmp86 + _tmp117*_tmp134*_tmp51 - _tmp124*(_tmp127 + _tmp133) - _tmp127*_tmp33 + _tmp127*_tmp50 + _tmp30*(_tmp125 + _tmp126) + _tmp74*_tmp82, ]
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
    # Intermediate terms (135)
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
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = r*(_tmp102*(-_tmp100 + _tmp101 + _tmp69 + _tmp84 + _tmp95 + _tmp97) - _tmp108*_tmp89 + _tmp108*_tmp91 + _tmp16*_tmp17 + _tmp16*_tmp19 + _tmp27*_tmp33 + _tmp28*_tmp30 + _tmp28*_tmp50 - _tmp47*_tmp52 + _tmp49 + _tmp70*(_tmp55 + _tmp69) + _tmp75*(_tmp16 + _tmp24 - _tmp25 + _tmp73) - _tmp87*_tmp89 + _tmp87*_tmp91)
    _out[..., 1] = r*(_tmp102*(_tmp100 - _tmp101 + _tmp115 - _tmp7*_tmp92*_tmp93 - _tmp84 + _tmp97) + _tmp109*_tmp17 + _tmp109*_tmp19 - _tmp111*_tmp30 + _tmp111*_tmp33 - _tmp111*_tmp50 - _tmp113*_tmp47 + _tmp118*_tmp89 - _tmp118*_tmp91 + _tmp120*_tmp89 - _tmp120*_tmp91 + _tmp49 + _tmp70*(_tmp115 - _tmp55) + _tmp75*(-_tmp110 - _tmp15 - _tmp73))
    _out[..., 2] = -_tmp10*_tmp11*_tmp124*(_tmp23 + _tmp4) - _tmp102*_tmp129 + _tmp111*_tmp52*_tmp7 + _tmp113*_tmp28*_tmp7 + _tmp122*_tmp123 + _tmp122*_tmp18 + _tmp128*_tmp88 - _tmp128*_tmp90 + _tmp130*_tmp88 - _tmp130*_tmp90 + _tmp70*(_tmp114 - _tmp125 + _tmp63) + _tmp74*(I1_yz*_tmp71 - _tmp121 - _tmp72)
    _out[..., 3] = (1/4)*_tmp107*_tmp112*_tmp34*_tmp7 + (1/4)*_tmp119*_tmp34*_tmp51*_tmp7 - _tmp123*_tmp82 - _tmp124*(-_tmp103*_tmp131 + _tmp105*_tmp131 + _tmp129 + _tmp133) + (1/2)*_tmp129*_tmp29 - _tmp129*_tmp33 + _tmp129*_tmp7*r*th1_dot*theta_r_dot - _tmp18*_tmp82
    _out[..., 4] = _tmp112*_tmp134*_tmp86 + _tmp117*_tmp134*_tmp51 - _tmp124*(_tmp127 + _tmp133) - _tmp127*_tmp33 + _tmp127*_tmp50 + _tmp30*(_tmp125 + _tmp126) + _tmp74*_tmp82
    # Total ops: 362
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
    _tmp6 = math.sin(_tmp5)
    _tmp7 = I2_xy*_tmp6
    _tmp8 = math.cos(_tmp5)
    _tmp9 = I2_yz*_tmp8
    _tmp10 = _tmp7 + _tmp9
    _tmp11 = math.sin(th2)
    _tmp12 = I1_xy*_tmp11
    _tmp13 = math.cos(th2)
    _tmp14 = I1_yz*_tmp13
    _tmp15 = lc1**2*m1
    _tmp16 = l1**2*m2
    _tmp17 = _tmp15 + _tmp16
    _tmp18 = math.cos(th1)
    _tmp19 = lc2*m2
    _tmp20 = _tmp19*_tmp6
    _tmp21 = _tmp18*_tmp20
    _tmp22 = 1/b
    _tmp23 = 2*_tmp22
    _tmp24 = _tmp23*l*math.sin(th1)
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
    _tmp38 = (-I2_xx + _tmp37)*math.cos(_tmp36)
    _tmp39 = I1_zz + _tmp17
    _tmp40 = (-I1_xx + _tmp39)*math.cos(_tmp35)
    _tmp41 = I1_xz*math.sin(_tmp35)
    _tmp42 = I2_xz*math.sin(_tmp36)
    _tmp43 = I1_xx + I2_xx + 2*It_zz + _tmp37 + _tmp39
    _tmp44 = th1 + th2
    _tmp45 = _tmp31*math.sin(_tmp44)
    _tmp46 = th1 - th2
    _tmp47 = _tmp31*math.sin(_tmp46)
    _tmp48 = _tmp5 + th1
    _tmp49 = _tmp19*math.sin(_tmp48)
    _tmp50 = _tmp5 - th1
    _tmp51 = _tmp19*math.sin(_tmp50)
    _tmp52 = 4*_tmp22
    _tmp53 = math.cos(_tmp44)
    _tmp54 = _tmp31*l
    _tmp55 = _tmp23*_tmp54
    _tmp56 = math.cos(_tmp46)
    _tmp57 = math.cos(_tmp48)
    _tmp58 = _tmp19*l
    _tmp59 = _tmp23*_tmp58
    _tmp60 = math.cos(_tmp50)
    _tmp61 = _tmp3*math.cos(_tmp35 + th3)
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
    _out = [(1/2)*_tmp1*th3_dot**2 - _tmp10*th1_dot*th3_dot - _tmp26*_tmp28*th3_dot - _tmp28*th2_dot*(_tmp26 + _tmp33 + _tmp34) + _tmp29*_tmp30*th3_dot + _tmp30*th2_dot*(_tmp29 - _tmp33 + _tmp34) - _tmp63*_tmp64*(_tmp45 + _tmp47 + _tmp49 - _tmp51 + _tmp62) - _tmp63*_tmp65*theta_r_dot*(_tmp72 - m0 - m1 - m2 - mt) + (1/4)*_tmp64*theta_r_dot*(-_tmp45 - _tmp47 - _tmp49 + _tmp51 + _tmp62) + _tmp78*theta_l_dot**2*(_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78*theta_r_dot**2*(-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) + (1/4)*th1_dot**2*(4*_tmp13*_tmp3*_tmp8 + _tmp38 + _tmp40 + 2*_tmp41 + 2*_tmp42 + _tmp43) - th1_dot*th2_dot*(_tmp10 + _tmp12 + _tmp14) + (1/2)*th2_dot**2*(I1_yy + _tmp1 + _tmp17 + 2*_tmp4) + th2_dot*th3_dot*(_tmp1 + _tmp4), ]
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
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*_tmp1*th3_dot**2 - _tmp10*th1_dot*th3_dot - _tmp26*_tmp28*th3_dot - _tmp28*th2_dot*(_tmp26 + _tmp33 + _tmp34) + _tmp29*_tmp30*th3_dot + _tmp30*th2_dot*(_tmp29 - _tmp33 + _tmp34) - _tmp63*_tmp64*(_tmp45 + _tmp47 + _tmp49 - _tmp51 + _tmp62) - _tmp63*_tmp65*theta_r_dot*(_tmp72 - m0 - m1 - m2 - mt) + (1/4)*_tmp64*theta_r_dot*(-_tmp45 - _tmp47 - _tmp49 + _tmp51 + _tmp62) + _tmp78*theta_l_dot**2*(_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78*theta_r_dot**2*(-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) + (1/4)*th1_dot**2*(4*_tmp13*_tmp3*_tmp8 + _tmp38 + _tmp40 + 2*_tmp41 + 2*_tmp42 + _tmp43) - th1_dot*th2_dot*(_tmp10 + _tmp12 + _tmp14) + (1/2)*th2_dot**2*(I1_yy + _tmp1 + _tmp17 + 2*_tmp4) + th2_dot*th3_dot*(_tmp1 + _tmp4)
    # Total ops: 270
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
    _tmp11 = math.sin(th1)
    _tmp12 = math.cos(th2)
    _tmp13 = l1*m2
    _tmp14 = _tmp13 + lc1*m1
    _tmp15 = _tmp12*_tmp14
    _tmp16 = _tmp11*_tmp15
    _tmp17 = r**2
    _tmp18 = _tmp17*_tmp4
    _tmp19 = _tmp16*_tmp18
    _tmp20 = th2 + th3
    _tmp21 = math.cos(_tmp20)
    _tmp22 = lc2*m2
    _tmp23 = _tmp21*_tmp22
    _tmp24 = _tmp11*_tmp23
    _tmp25 = _tmp18*_tmp24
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
    _tmp44 = _tmp17*_tmp26
    _tmp45 = _tmp32 + _tmp34
    _tmp46 = -I1_xx + I1_zz + _tmp45
    _tmp47 = math.cos(_tmp40)
    _tmp48 = (1/2)*_tmp46*_tmp47
    _tmp49 = math.sin(_tmp40)
    _tmp50 = I1_xz*_tmp49
    _tmp51 = math.sin(_tmp41)
    _tmp52 = I2_xz*_tmp51
    _tmp53 = math.cos(th1)
    _tmp54 = _tmp15*_tmp53
    _tmp55 = 2*l
    _tmp56 = _tmp44*_tmp55
    _tmp57 = _tmp23*_tmp53
    _tmp58 = _tmp13*lc2
    _tmp59 = 2*_tmp12*_tmp21*_tmp58
    _tmp60 = _tmp44*_tmp50 + _tmp44*_tmp52 + _tmp44*_tmp59 + _tmp54*_tmp56 + _tmp56*_tmp57
    _tmp61 = _tmp17*(_tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) + _tmp43*_tmp44 + _tmp44*_tmp48 + _tmp60
    _tmp62 = -_tmp39
    _tmp63 = -_tmp46
    _tmp64 = (1/2)*_tmp17*_tmp26*_tmp42*_tmp62 + (1/2)*_tmp17*_tmp26*_tmp47*_tmp63 + _tmp17*(-_tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp60
    _tmp65 = _tmp1*_tmp16
    _tmp66 = _tmp1*_tmp24
    _tmp67 = It_zz + _tmp27 + _tmp28 + _tmp29 + _tmp30 + _tmp33 + _tmp35 + _tmp37
    _tmp68 = _tmp5*_tmp50 + _tmp5*_tmp52 + _tmp5*_tmp59 + _tmp5*_tmp67 + _tmp54*_tmp6 + _tmp57*_tmp6
    _tmp69 = (1/2)*_tmp4*_tmp42*_tmp62*r + (1/2)*_tmp4*_tmp47*_tmp63*r - _tmp65 - _tmp66 - _tmp68
    _tmp70 = math.sin(th2)
    _tmp71 = _tmp14*_tmp70
    _tmp72 = _tmp1*_tmp53
    _tmp73 = _tmp71*_tmp72
    _tmp74 = math.sin(_tmp20)
    _tmp75 = _tmp22*_tmp74
    _tmp76 = _tmp72*_tmp75
    _tmp77 = I2_xy*_tmp74
    _tmp78 = I2_yz*_tmp21
    _tmp79 = _tmp11*_tmp75
    _tmp80 = _tmp5*_tmp77 + _tmp5*_tmp78 + _tmp6*_tmp79
    _tmp81 = -_tmp76 + _tmp80
    _tmp82 = I1_xy*_tmp70
    _tmp83 = I1_yz*_tmp12
    _tmp84 = _tmp11*_tmp71
    _tmp85 = _tmp5*_tmp82 + _tmp5*_tmp83 + _tmp6*_tmp84
    _tmp86 = -_tmp73 + _tmp81 + _tmp85
    _tmp87 = _tmp1*_tmp4
    _tmp88 = _tmp39*_tmp42*_tmp87 + _tmp46*_tmp47*_tmp87 - _tmp65 - _tmp66 + _tmp68
    _tmp89 = _tmp76 + _tmp80
    _tmp90 = -_tmp73 - _tmp85 - _tmp89
    _tmp91 = -_tmp89
    _tmp92 = _tmp58*math.cos(th3)
    _tmp93 = _tmp40 + th3
    _tmp94 = _tmp77 + _tmp78
    _tmp95 = -_tmp82 - _tmp83 - _tmp94
    _tmp96 = -_tmp94
    _tmp97 = I2_yy + _tmp36
    _tmp98 = _tmp92 + _tmp97
    _tmp99 = 2*_tmp4
    _tmp100 = I2_xy*_tmp21
    _tmp101 = _tmp4*_tmp55
    _tmp102 = _tmp101*_tmp24
    _tmp103 = -I2_yz*_tmp74*_tmp99 + _tmp100*_tmp99 + _tmp102
    _tmp104 = _tmp103 - _tmp57
    _tmp105 = th2_dot*th3_dot
    _tmp106 = th3_dot**2
    _tmp107 = (1/2)*_tmp106
    _tmp108 = _tmp101*_tmp16
    _tmp109 = _tmp54 + _tmp57
    _tmp110 = -_tmp102 - _tmp108 + _tmp109
    _tmp111 = -_tmp110
    _tmp112 = (1/2)*th1_dot**2
    _tmp113 = _tmp10*th1_dot
    _tmp114 = th1 - th2
    _tmp115 = _tmp14*math.cos(_tmp114)
    _tmp116 = _tmp20 - th1
    _tmp117 = _tmp22*math.cos(_tmp116)
    _tmp118 = _tmp115 + _tmp117
    _tmp119 = th1 + th2
    _tmp120 = _tmp14*math.cos(_tmp119)
    _tmp121 = _tmp20 + th1
    _tmp122 = _tmp22*math.cos(_tmp121)
    _tmp123 = _tmp120 + _tmp122
    _tmp124 = _tmp44*(_tmp118 + _tmp123 + _tmp55*(m1 + m2 + mt))
    _tmp125 = theta_l_dot*theta_r_dot
    _tmp126 = (1/2)*_tmp124*_tmp125
    _tmp127 = _tmp5*theta_r_dot
    _tmp128 = _tmp127*th1_dot
    _tmp129 = theta_r_dot**2
    _tmp130 = (1/2)*_tmp129
    _tmp131 = _tmp12*_tmp58*_tmp74
    _tmp132 = _tmp131*_tmp99
    _tmp133 = _tmp39*_tmp51
    _tmp134 = _tmp133*_tmp4
    _tmp135 = I2_xz*_tmp42
    _tmp136 = 2*_tmp135
    _tmp137 = _tmp136*_tmp4
    _tmp138 = _tmp101*_tmp53
    _tmp139 = _tmp138*_tmp75
    _tmp140 = _tmp134 - _tmp137 + _tmp139 + _tmp79
    _tmp141 = th1_dot*th3_dot
    _tmp142 = I1_xy*_tmp12
    _tmp143 = -I1_yz*_tmp70*_tmp99 + _tmp142*_tmp99
    _tmp144 = th2_dot**2
    _tmp145 = (1/2)*_tmp144
    _tmp146 = 4*_tmp4
    _tmp147 = math.sin(_tmp121)
    _tmp148 = _tmp101*_tmp22
    _tmp149 = math.sin(_tmp116)
    _tmp150 = 2*_tmp134 - _tmp135*_tmp146 + _tmp147*_tmp148 + _tmp148*_tmp149
    _tmp151 = -_tmp122 + _tmp150
    _tmp152 = _tmp58*math.sin(th3)
    _tmp153 = _tmp58*math.sin(_tmp93)
    _tmp154 = _tmp153*_tmp99
    _tmp155 = _tmp152*_tmp99 + _tmp154
    _tmp156 = _tmp117 + _tmp151 + _tmp155
    _tmp157 = _tmp156*th3_dot
    _tmp158 = _tmp87*theta_l_dot
    _tmp159 = _tmp87*theta_r_dot
    _tmp160 = _tmp46*_tmp49
    _tmp161 = _tmp160*_tmp4
    _tmp162 = I1_xz*_tmp47
    _tmp163 = 2*_tmp162
    _tmp164 = _tmp163*_tmp4
    _tmp165 = _tmp138*_tmp71
    _tmp166 = th1_dot*th2_dot
    _tmp167 = math.sin(_tmp114)
    _tmp168 = _tmp101*_tmp14
    _tmp169 = math.sin(_tmp119)
    _tmp170 = _tmp146*_tmp153 - _tmp146*_tmp162 + 2*_tmp161 - _tmp167*_tmp168 + _tmp168*_tmp169
    _tmp171 = _tmp118 - _tmp120 + _tmp151 + _tmp170
    _tmp172 = _tmp171*th2_dot
    _tmp173 = -_tmp103 - _tmp57
    _tmp174 = _tmp108 + _tmp109
    _tmp175 = _tmp102 + _tmp174
    _tmp176 = theta_l_dot**2
    _tmp177 = (1/2)*_tmp176
    _tmp178 = _tmp51*_tmp62
    _tmp179 = _tmp137 - _tmp139 + _tmp178*_tmp4 + _tmp79
    _tmp180 = -_tmp117 + _tmp150
    _tmp181 = _tmp122 + _tmp155 + _tmp180
    _tmp182 = _tmp181*th3_dot
    _tmp183 = -_tmp115 + _tmp123 + _tmp170 + _tmp180
    _tmp184 = _tmp183*th2_dot
    _tmp185 = -I2_yz*_tmp74 + _tmp100
    _tmp186 = -_tmp185
    _tmp187 = 2*_tmp105
    _tmp188 = _tmp125*_tmp44
    _tmp189 = 2*_tmp131
    _tmp190 = _tmp133 - _tmp136
    _tmp191 = _tmp152 + _tmp153 + _tmp190
    _tmp192 = _tmp191*th3_dot
    _tmp193 = 2*_tmp153 + _tmp160 - _tmp163 + _tmp190
    _tmp194 = _tmp193*th2_dot
    _tmp195 = _tmp23*g
    _tmp196 = _tmp14*l
    _tmp197 = _tmp22*l
    _tmp198 = _tmp147*_tmp197 + _tmp149*_tmp197
    _tmp199 = (1/4)*_tmp18
    _tmp200 = _tmp176*_tmp199
    _tmp201 = _tmp129*_tmp199
    _qdot = [theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7), theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9), -_tmp10 + _tmp4*r*theta_r_dot, th1_dot, th2_dot, th3_dot, ]
    _Mr = [[_tmp19 + _tmp25 + _tmp61, _tmp64, _tmp69, _tmp86, _tmp81, ], [_tmp64, -_tmp19 - _tmp25 + _tmp61, _tmp88, _tmp90, _tmp91, ], [_tmp69, _tmp88, _tmp43 + _tmp48 + _tmp50 + _tmp52 + _tmp58*math.cos(_tmp93) + _tmp67 + _tmp92, _tmp95, _tmp96, ], [_tmp86, _tmp90, _tmp95, I1_yy + _tmp45 + 2*_tmp92 + _tmp97, _tmp98, ], [_tmp81, _tmp91, _tmp96, _tmp98, _tmp97, ], ]
    _Vr = [r*(_tmp104*_tmp105 + _tmp104*_tmp107 + _tmp110*_tmp113 + _tmp111*_tmp112 + _tmp111*_tmp128 - _tmp124*_tmp130 + _tmp126 + _tmp141*(_tmp132 + _tmp140) + _tmp145*(_tmp104 + _tmp108 + _tmp143 - _tmp54) - _tmp157*_tmp158 + _tmp157*_tmp159 - _tmp158*_tmp172 + _tmp159*_tmp172 + _tmp166*(_tmp140 + _tmp154 + _tmp161 - _tmp164 + _tmp165 + _tmp84)), r*(_tmp105*_tmp173 + _tmp107*_tmp173 - _tmp112*_tmp175 + _tmp113*_tmp175 - _tmp124*_tmp177 + _tmp126 - _tmp128*_tmp175 + _tmp141*(-_tmp132 + _tmp179) + _tmp145*(-_tmp103 - _tmp143 - _tmp174) + _tmp158*_tmp182 + _tmp158*_tmp184 - _tmp159*_tmp182 - _tmp159*_tmp184 + _tmp166*(-_tmp154 + _tmp164 - _tmp165 + _tmp179 + _tmp4*_tmp49*_tmp63 + _tmp84)), _tmp10*_tmp192 + _tmp10*_tmp194 + _tmp106*_tmp186 - _tmp11*_tmp188*_tmp55*(_tmp15 + _tmp23) + _tmp111*_tmp177*_tmp18 - _tmp127*_tmp192 - _tmp127*_tmp194 + _tmp130*_tmp175*_tmp18 + _tmp141*(_tmp136 + _tmp178 - _tmp189) + _tmp144*(I1_yz*_tmp70 - _tmp142 - _tmp185) - _tmp166*_tmp193 + _tmp186*_tmp187, -_tmp106*_tmp152 + _tmp112*_tmp193 - _tmp113*_tmp193 + _tmp128*_tmp193 + _tmp15*g - _tmp152*_tmp187 + _tmp171*_tmp200 + _tmp183*_tmp201 - _tmp188*(-_tmp167*_tmp196 + _tmp169*_tmp196 + _tmp193 + _tmp198) + _tmp195, _tmp112*(_tmp189 + _tmp190) - _tmp113*_tmp191 + _tmp128*_tmp191 + _tmp144*_tmp152 + _tmp156*_tmp200 + _tmp181*_tmp201 - _tmp188*(_tmp191 + _tmp198) + _tmp195, ]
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
    # Intermediate terms (202)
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
    _tmp11 = np.sin(th1)
    _tmp12 = np.cos(th2)
    _tmp13 = l1*m2
    _tmp14 = _tmp13 + lc1*m1
    _tmp15 = _tmp12*_tmp14
    _tmp16 = _tmp11*_tmp15
    _tmp17 = r**2
    _tmp18 = _tmp17*_tmp4
    _tmp19 = _tmp16*_tmp18
    _tmp20 = th2 + th3
    _tmp21 = np.cos(_tmp20)
    _tmp22 = lc2*m2
    _tmp23 = _tmp21*_tmp22
    _tmp24 = _tmp11*_tmp23
    _tmp25 = _tmp18*_tmp24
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
    _tmp44 = _tmp17*_tmp26
    _tmp45 = _tmp32 + _tmp34
    _tmp46 = -I1_xx + I1_zz + _tmp45
    _tmp47 = np.cos(_tmp40)
    _tmp48 = (1/2)*_tmp46*_tmp47
    _tmp49 = np.sin(_tmp40)
    _tmp50 = I1_xz*_tmp49
    _tmp51 = np.sin(_tmp41)
    _tmp52 = I2_xz*_tmp51
    _tmp53 = np.cos(th1)
    _tmp54 = _tmp15*_tmp53
    _tmp55 = 2*l
    _tmp56 = _tmp44*_tmp55
    _tmp57 = _tmp23*_tmp53
    _tmp58 = _tmp13*lc2
    _tmp59 = 2*_tmp12*_tmp21*_tmp58
    _tmp60 = _tmp44*_tmp50 + _tmp44*_tmp52 + _tmp44*_tmp59 + _tmp54*_tmp56 + _tmp56*_tmp57
    _tmp61 = _tmp17*(_tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) + _tmp43*_tmp44 + _tmp44*_tmp48 + _tmp60
    _tmp62 = -_tmp39
    _tmp63 = -_tmp46
    _tmp64 = (1/2)*_tmp17*_tmp26*_tmp42*_tmp62 + (1/2)*_tmp17*_tmp26*_tmp47*_tmp63 + _tmp17*(-_tmp38 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2 + (1/4)*mt) - _tmp60
    _tmp65 = _tmp1*_tmp16
    _tmp66 = _tmp1*_tmp24
    _tmp67 = It_zz + _tmp27 + _tmp28 + _tmp29 + _tmp30 + _tmp33 + _tmp35 + _tmp37
    _tmp68 = _tmp5*_tmp50 + _tmp5*_tmp52 + _tmp5*_tmp59 + _tmp5*_tmp67 + _tmp54*_tmp6 + _tmp57*_tmp6
    _tmp69 = (1/2)*_tmp4*_tmp42*_tmp62*r + (1/2)*_tmp4*_tmp47*_tmp63*r - _tmp65 - _tmp66 - _tmp68
    _tmp70 = np.sin(th2)
    _tmp71 = _tmp14*_tmp70
    _tmp72 = _tmp1*_tmp53
    _tmp73 = _tmp71*_tmp72
    _tmp74 = np.sin(_tmp20)
    _tmp75 = _tmp22*_tmp74
    _tmp76 = _tmp72*_tmp75
    _tmp77 = I2_xy*_tmp74
    _tmp78 = I2_yz*_tmp21
    _tmp79 = _tmp11*_tmp75
    _tmp80 = _tmp5*_tmp77 + _tmp5*_tmp78 + _tmp6*_tmp79
    _tmp81 = -_tmp76 + _tmp80
    _tmp82 = I1_xy*_tmp70
    _tmp83 = I1_yz*_tmp12
    _tmp84 = _tmp11*_tmp71
    _tmp85 = _tmp5*_tmp82 + _tmp5*_tmp83 + _tmp6*_tmp84
    _tmp86 = -_tmp73 + _tmp81 + _tmp85
    _tmp87 = _tmp1*_tmp4
    _tmp88 = _tmp39*_tmp42*_tmp87 + _tmp46*_tmp47*_tmp87 - _tmp65 - _tmp66 + _tmp68
    _tmp89 = _tmp76 + _tmp80
    _tmp90 = -_tmp73 - _tmp85 - _tmp89
    _tmp91 = -_tmp89
    _tmp92 = _tmp58*np.cos(th3)
    _tmp93 = _tmp40 + th3
    _tmp94 = _tmp77 + _tmp78
    _tmp95 = -_tmp82 - _tmp83 - _tmp94
    _tmp96 = -_tmp94
    _tmp97 = I2_yy + _tmp36
    _tmp98 = _tmp92 + _tmp97
    _tmp99 = 2*_tmp4
    _tmp100 = I2_xy*_tmp21
    _tmp101 = _tmp4*_tmp55
    _tmp102 = _tmp101*_tmp24
    _tmp103 = -I2_yz*_tmp74*_tmp99 + _tmp100*_tmp99 + _tmp102
    _tmp104 = _tmp103 - _tmp57
    _tmp105 = th2_dot*th3_dot
    _tmp106 = th3_dot**2
    _tmp107 = (1/2)*_tmp106
    _tmp108 = _tmp101*_tmp16
    _tmp109 = _tmp54 + _tmp57
    _tmp110 = -_tmp102 - _tmp108 + _tmp109
    _tmp111 = -_tmp110
    _tmp112 = (1/2)*th1_dot**2
    _tmp113 = _tmp10*th1_dot
    _tmp114 = th1 - th2
    _tmp115 = _tmp14*np.cos(_tmp114)
    _tmp116 = _tmp20 - th1
    _tmp117 = _tmp22*np.cos(_tmp116)
    _tmp118 = _tmp115 + _tmp117
    _tmp119 = th1 + th2
    _tmp120 = _tmp14*np.cos(_tmp119)
    _tmp121 = _tmp20 + th1
    _tmp122 = _tmp22*np.cos(_tmp121)
    _tmp123 = _tmp120 + _tmp122
    _tmp124 = _tmp44*(_tmp118 + _tmp123 + _tmp55*(m1 + m2 + mt))
    _tmp125 = theta_l_dot*theta_r_dot
    _tmp126 = (1/2)*_tmp124*_tmp125
    _tmp127 = _tmp5*theta_r_dot
    _tmp128 = _tmp127*th1_dot
    _tmp129 = theta_r_dot**2
    _tmp130 = (1/2)*_tmp129
    _tmp131 = _tmp12*_tmp58*_tmp74
    _tmp132 = _tmp131*_tmp99
    _tmp133 = _tmp39*_tmp51
    _tmp134 = _tmp133*_tmp4
    _tmp135 = I2_xz*_tmp42
    _tmp136 = 2*_tmp135
    _tmp137 = _tmp136*_tmp4
    _tmp138 = _tmp101*_tmp53
    _tmp139 = _tmp138*_tmp75
    _tmp140 = _tmp134 - _tmp137 + _tmp139 + _tmp79
    _tmp141 = th1_dot*th3_dot
    _tmp142 = I1_xy*_tmp12
    _tmp143 = -I1_yz*_tmp70*_tmp99 + _tmp142*_tmp99
    _tmp144 = th2_dot**2
    _tmp145 = (1/2)*_tmp144
    _tmp146 = 4*_tmp4
    _tmp147 = np.sin(_tmp121)
    _tmp148 = _tmp101*_tmp22
    _tmp149 = np.sin(_tmp116)
    _tmp150 = 2*_tmp134 - _tmp135*_tmp146 + _tmp147*_tmp148 + _tmp148*_tmp149
    _tmp151 = -_tmp122 + _tmp150
    _tmp152 = _tmp58*np.sin(th3)
    _tmp153 = _tmp58*np.sin(_tmp93)
    _tmp154 = _tmp153*_tmp99
    _tmp155 = _tmp152*_tmp99 + _tmp154
    _tmp156 = _tmp117 + _tmp151 + _tmp155
    _tmp157 = _tmp156*th3_dot
    _tmp158 = _tmp87*theta_l_dot
    _tmp159 = _tmp87*theta_r_dot
    _tmp160 = _tmp46*_tmp49
    _tmp161 = _tmp160*_tmp4
    _tmp162 = I1_xz*_tmp47
    _tmp163 = 2*_tmp162
    _tmp164 = _tmp163*_tmp4
    _tmp165 = _tmp138*_tmp71
    _tmp166 = th1_dot*th2_dot
    _tmp167 = np.sin(_tmp114)
    _tmp168 = _tmp101*_tmp14
    _tmp169 = np.sin(_tmp119)
    _tmp170 = _tmp146*_tmp153 - _tmp146*_tmp162 + 2*_tmp161 - _tmp167*_tmp168 + _tmp168*_tmp169
    _tmp171 = _tmp118 - _tmp120 + _tmp151 + _tmp170
    _tmp172 = _tmp171*th2_dot
    _tmp173 = -_tmp103 - _tmp57
    _tmp174 = _tmp108 + _tmp109
    _tmp175 = _tmp102 + _tmp174
    _tmp176 = theta_l_dot**2
    _tmp177 = (1/2)*_tmp176
    _tmp178 = _tmp51*_tmp62
    _tmp179 = _tmp137 - _tmp139 + _tmp178*_tmp4 + _tmp79
    _tmp180 = -_tmp117 + _tmp150
    _tmp181 = _tmp122 + _tmp155 + _tmp180
    _tmp182 = _tmp181*th3_dot
    _tmp183 = -_tmp115 + _tmp123 + _tmp170 + _tmp180
    _tmp184 = _tmp183*th2_dot
    _tmp185 = -I2_yz*_tmp74 + _tmp100
    _tmp186 = -_tmp185
    _tmp187 = 2*_tmp105
    _tmp188 = _tmp125*_tmp44
    _tmp189 = 2*_tmp131
    _tmp190 = _tmp133 - _tmp136
    _tmp191 = _tmp152 + _tmp153 + _tmp190
    _tmp192 = _tmp191*th3_dot
    _tmp193 = 2*_tmp153 + _tmp160 - _tmp163 + _tmp190
    _tmp194 = _tmp193*th2_dot
    _tmp195 = _tmp23*g
    _tmp196 = _tmp14*l
    _tmp197 = _tmp22*l
    _tmp198 = _tmp147*_tmp197 + _tmp149*_tmp197
    _tmp199 = (1/4)*_tmp18
    _tmp200 = _tmp176*_tmp199
    _tmp201 = _tmp129*_tmp199
    # Outputs
    _qdot = np.zeros(_batch + (6,))
    _qdot[..., 0] = theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7)
    _qdot[..., 1] = theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9)
    _qdot[..., 2] = -_tmp10 + _tmp4*r*theta_r_dot
    _qdot[..., 3] = th1_dot
    _qdot[..., 4] = th2_dot
    _qdot[..., 5] = th3_dot
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp19 + _tmp25 + _tmp61
    _Mr[..., 0, 1] = _tmp64
    _Mr[..., 0, 2] = _tmp69
    _Mr[..., 0, 3] = _tmp86
    _Mr[..., 0, 4] = _tmp81
    _Mr[..., 1, 0] = _tmp64
    _Mr[..., 1, 1] = -_tmp19 - _tmp25 + _tmp61
    _Mr[..., 1, 2] = _tmp88
    _Mr[..., 1, 3] = _tmp90
    _Mr[..., 1, 4] = _tmp91
    _Mr[..., 2, 0] = _tmp69
    _Mr[..., 2, 1] = _tmp88
    _Mr[..., 2, 2] = _tmp43 + _tmp48 + _tmp50 + _tmp52 + _tmp58*np.cos(_tmp93) + _tmp67 + _tmp92
    _Mr[..., 2, 3] = _tmp95
    _Mr[..., 2, 4] = _tmp96
    _Mr[..., 3, 0] = _tmp86
    _Mr[..., 3, 1] = _tmp90
    _Mr[..., 3, 2] = _tmp95
    _Mr[..., 3, 3] = I1_yy + _tmp45 + 2*_tmp92 + _tmp97
    _Mr[..., 3, 4] = _tmp98
    _Mr[..., 4, 0] = _tmp81
    _Mr[..., 4, 1] = _tmp91
    _Mr[..., 4, 2] = _tmp96
    _Mr[..., 4, 3] = _tmp98
    _Mr[..., 4, 4] = _tmp97
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = r*(_tmp104*_tmp105 + _tmp104*_tmp107 + _tmp110*_tmp113 + _tmp111*_tmp112 + _tmp111*_tmp128 - _tmp124*_tmp130 + _tmp126 + _tmp141*(_tmp132 + _tmp140) + _tmp145*(_tmp104 + _tmp108 + _tmp143 - _tmp54) - _tmp157*_tmp158 + _tmp157*_tmp159 - _tmp158*_tmp172 + _tmp159*_tmp172 + _tmp166*(_tmp140 + _tmp154 + _tmp161 - _tmp164 + _tmp165 + _tmp84))
    _Vr[..., 1] = r*(_tmp105*_tmp173 + _tmp107*_tmp173 - _tmp112*_tmp175 + _tmp113*_tmp175 - _tmp124*_tmp177 + _tmp126 - _tmp128*_tmp175 + _tmp141*(-_tmp132 + _tmp179) + _tmp145*(-_tmp103 - _tmp143 - _tmp174) + _tmp158*_tmp182 + _tmp158*_tmp184 - _tmp159*_tmp182 - _tmp159*_tmp184 + _tmp166*(-_tmp154 + _tmp164 - _tmp165 + _tmp179 + _tmp4*_tmp49*_tmp63 + _tmp84))
    _Vr[..., 2] = _tmp10*_tmp192 + _tmp10*_tmp194 + _tmp106*_tmp186 - _tmp11*_tmp188*_tmp55*(_tmp15 + _tmp23) + _tmp111*_tmp177*_tmp18 - _tmp127*_tmp192 - _tmp127*_tmp194 + _tmp130*_tmp175*_tmp18 + _tmp141*(_tmp136 + _tmp178 - _tmp189) + _tmp144*(I1_yz*_tmp70 - _tmp142 - _tmp185) - _tmp166*_tmp193 + _tmp186*_tmp187
    _Vr[..., 3] = -_tmp106*_tmp152 + _tmp112*_tmp193 - _tmp113*_tmp193 + _tmp128*_tmp193 + _tmp15*g - _tmp152*_tmp187 + _tmp171*_tmp200 + _tmp183*_tmp201 - _tmp188*(-_tmp167*_tmp196 + _tmp169*_tmp196 + _tmp193 + _tmp198) + _tmp195
    _Vr[..., 4] = _tmp112*(_tmp189 + _tmp190) - _tmp113*_tmp191 + _tmp128*_tmp191 + _tmp144*_tmp152 + _tmp156*_tmp200 + _tmp181*_tmp201 - _tmp188*(_tmp191 + _tmp198) + _tmp195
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
    # Total ops: 556
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, th3, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, th3_dot, = _eta
    m0, _, _, I0_zz, _, mt, _, _, It_zz, _, _, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, _, lc2, l, b, r, g, = _p
    _tmp0 = math.sin(th1)
    _tmp1 = math.cos(th2)
    _tmp2 = l1*m2
    _tmp3 = _tmp2 + lc1*m1
    _tmp4 = _tmp1*_tmp3
    _tmp5 = _tmp0*_tmp4
    _tmp6 = r**2
    _tmp7 = 1/b
    _tmp8 = _tmp6*_tmp7
    _tmp9 = _tmp5*_tmp8
    _tmp10 = th2 + th3
    _tmp11 = math.cos(_tmp10)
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
    _tmp32 = math.cos(_tmp31)
    _tmp33 = (1/2)*_tmp29*_tmp32
    _tmp34 = _tmp16*_tmp6
    _tmp35 = _tmp22 + _tmp24
    _tmp36 = -I1_xx + I1_zz + _tmp35
    _tmp37 = math.cos(_tmp30)
    _tmp38 = (1/2)*_tmp36*_tmp37
    _tmp39 = math.sin(_tmp30)
    _tmp40 = I1_xz*_tmp39
    _tmp41 = math.sin(_tmp31)
    _tmp42 = I2_xz*_tmp41
    _tmp43 = math.cos(th1)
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
    _tmp108 = _tmp3*math.cos(_tmp107)
    _tmp109 = _tmp10 - th1
    _tmp110 = _tmp12*math.cos(_tmp109)
    _tmp111 = _tmp108 + _tmp110
    _tmp112 = th1 + th2
    _tmp113 = _tmp3*math.cos(_tmp112)
    _tmp114 = _tmp10 + th1
    _tmp115 = _tmp12*math.cos(_tmp114)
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
    _tmp139 = math.sin(_tmp114)
    _tmp140 = _tmp12*_tmp93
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
    _tmp162 = _tmp3*_tmp93
    _tmp163 = math.sin(_tmp112)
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
    _Mr = [[_tmp15 + _tmp51 + _tmp9, _tmp54, _tmp62, _tmp79, _tmp74, ], [_tmp54, -_tmp15 + _tmp51 - _tmp9, _tmp80, _tmp82, _tmp83, ], [_tmp62, _tmp80, _tmp33 + _tmp38 + _tmp40 + _tmp42 + _tmp48*math.cos(_tmp85) + _tmp58 + _tmp84, _tmp87, _tmp88, ], [_tmp79, _tmp82, _tmp87, I1_yy + _tmp35 + 2*_tmp84 + _tmp89, _tmp90, ], [_tmp74, _tmp83, _tmp88, _tmp90, _tmp89, ], ]
    _Vr = [r*(_tmp102*_tmp106 + _tmp103*_tmp104 + _tmp103*_tmp120 - _tmp117*_tmp122 + _tmp119 + _tmp133*(_tmp124 + _tmp132) + _tmp137*(_tmp100 + _tmp135 - _tmp44 + _tmp96) - _tmp149*_tmp151 + _tmp149*_tmp153 - _tmp151*_tmp166 + _tmp153*_tmp166 + _tmp160*(_tmp132 + _tmp146 + _tmp155 - _tmp158 + _tmp159 + _tmp77) + _tmp96*_tmp97 + _tmp96*_tmp99), r*(-_tmp104*_tmp169 + _tmp106*_tmp169 - _tmp117*_tmp171 + _tmp119 - _tmp120*_tmp169 + _tmp133*(-_tmp124 + _tmp173) + _tmp137*(-_tmp135 - _tmp168 - _tmp95) + _tmp151*_tmp176 + _tmp151*_tmp178 - _tmp153*_tmp176 - _tmp153*_tmp178 + _tmp160*(-_tmp146 + _tmp158 - _tmp159 + _tmp173 + _tmp39*_tmp53*_tmp7 + _tmp77) + _tmp167*_tmp97 + _tmp167*_tmp99), -_tmp0*_tmp182*_tmp45*(_tmp13 + _tmp4) + _tmp103*_tmp171*_tmp8 + _tmp122*_tmp169*_tmp8 + _tmp133*(_tmp128 + _tmp172 - _tmp183) + _tmp136*(I1_yz*_tmp63 - _tmp134 - _tmp179) + _tmp150*_tmp186 + _tmp150*_tmp188 - _tmp152*_tmp186 - _tmp152*_tmp188 - _tmp160*_tmp187 + _tmp180*_tmp181 + _tmp180*_tmp98, _tmp104*_tmp187 - _tmp106*_tmp187 + _tmp120*_tmp187 - _tmp144*_tmp181 - _tmp144*_tmp98 + _tmp165*_tmp194 + _tmp177*_tmp195 - _tmp182*(-_tmp161*_tmp190 + _tmp163*_tmp190 + _tmp187 + _tmp192) + _tmp189 + _tmp4*g, _tmp104*(_tmp183 + _tmp184) - _tmp106*_tmp185 + _tmp120*_tmp185 + _tmp136*_tmp144 + _tmp148*_tmp194 + _tmp175*_tmp195 - _tmp182*(_tmp185 + _tmp192) + _tmp189, ]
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
    # Intermediate terms (196)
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
    # Outputs
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp15 + _tmp51 + _tmp9
    _Mr[..., 0, 1] = _tmp54
    _Mr[..., 0, 2] = _tmp62
    _Mr[..., 0, 3] = _tmp79
    _Mr[..., 0, 4] = _tmp74
    _Mr[..., 1, 0] = _tmp54
    _Mr[..., 1, 1] = -_tmp15 + _tmp51 - _tmp9
    _Mr[..., 1, 2] = _tmp80
    _Mr[..., 1, 3] = _tmp82
    _Mr[..., 1, 4] = _tmp83
    _Mr[..., 2, 0] = _tmp62
    _Mr[..., 2, 1] = _tmp80
    _Mr[..., 2, 2] = _tmp33 + _tmp38 + _tmp40 + _tmp42 + _tmp48*np.cos(_tmp85) + _tmp58 + _tmp84
    _Mr[..., 2, 3] = _tmp87
    _Mr[..., 2, 4] = _tmp88
    _Mr[..., 3, 0] = _tmp79
    _Mr[..., 3, 1] = _tmp82
    _Mr[..., 3, 2] = _tmp87
    _Mr[..., 3, 3] = I1_yy + _tmp35 + 2*_tmp84 + _tmp89
    _Mr[..., 3, 4] = _tmp90
    _Mr[..., 4, 0] = _tmp74
    _Mr[..., 4, 1] = _tmp83
    _Mr[..., 4, 2] = _tmp88
    _Mr[..., 4, 3] = _tmp90
    _Mr[..., 4, 4] = _tmp89
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = r*(_tmp102*_tmp106 + _tmp103*_tmp104 + _tmp103*_tmp120 - _tmp117*_tmp122 + _tmp119 + _tmp133*(_tmp124 + _tmp132) + _tmp137*(_tmp100 + _tmp135 - _tmp44 + _tmp96) - _tmp149*_tmp151 + _tmp149*_tmp153 - _tmp151*_tmp166 + _tmp153*_tmp166 + _tmp160*(_tmp132 + _tmp146 + _tmp155 - _tmp158 + _tmp159 + _tmp77) + _tmp96*_tmp97 + _tmp96*_tmp99)
    _Vr[..., 1] = r*(-_tmp104*_tmp169 + _tmp106*_tmp169 - _tmp117*_tmp171 + _tmp119 - _tmp120*_tmp169 + _tmp133*(-_tmp124 + _tmp173) + _tmp137*(-_tmp135 - _tmp168 - _tmp95) + _tmp151*_tmp176 + _tmp151*_tmp178 - _tmp153*_tmp176 - _tmp153*_tmp178 + _tmp160*(-_tmp146 + _tmp158 - _tmp159 + _tmp173 + _tmp39*_tmp53*_tmp7 + _tmp77) + _tmp167*_tmp97 + _tmp167*_tmp99)
    _Vr[..., 2] = -_tmp0*_tmp182*_tmp45*(_tmp13 + _tmp4) + _tmp103*_tmp171*_tmp8 + _tmp122*_tmp169*_tmp8 + _tmp133*(_tmp128 + _tmp172 - _tmp183) + _tmp136*(I1_yz*_tmp63 - _tmp134 - _tmp179) + _tmp150*_tmp186 + _tmp150*_tmp188 - _tmp152*_tmp186 - _tmp152*_tmp188 - _tmp160*_tmp187 + _tmp180*_tmp181 + _tmp180*_tmp98
    _Vr[..., 3] = _tmp104*_tmp187 - _tmp106*_tmp187 + _tmp120*_tmp187 - _tmp144*_tmp181 - _tmp144*_tmp98 + _tmp165*_tmp194 + _tmp177*_tmp195 - _tmp182*(-_tmp161*_tmp190 + _tmp163*_tmp190 + _tmp187 + _tmp192) + _tmp189 + _tmp4*g
    _Vr[..., 4] = _tmp104*(_tmp183 + _tmp184) - _tmp106*_tmp185 + _tmp120*_tmp185 + _tmp136*_tmp144 + _tmp148*_tmp194 + _tmp175*_tmp195 - _tmp182*(_tmp185 + _tmp192) + _tmp189
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 535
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
    _tmp87 = math.sin(th2)
    _tmp88 = math.sin(_tmp20)
    _tmp89 = 2*_tmp83
    _tmp90 = math.sin(th1)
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
    _tmp115 = math.cos(_tmp114)
    _tmp116 = (1/2)*_tmp112*_tmp115
    _tmp117 = _tmp105 + _tmp107
    _tmp118 = -I1_xx + I1_zz + _tmp117
    _tmp119 = math.cos(_tmp113)
    _tmp120 = (1/2)*_tmp118*_tmp119
    _tmp121 = math.sin(_tmp113)
    _tmp122 = I1_xz*_tmp121
    _tmp123 = math.sin(_tmp114)
    _tmp124 = I2_xz*_tmp123
    _tmp125 = math.cos(th1)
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
    _tmp161 = _tmp160*math.cos(th3)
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
    _tmp179 = _tmp92*math.cos(_tmp17)
    _tmp180 = _tmp20 - th1
    _tmp181 = _tmp96*math.cos(_tmp180)
    _tmp182 = _tmp179 + _tmp181
    _tmp183 = _tmp92*math.cos(_tmp12)
    _tmp184 = _tmp96*math.cos(_tmp21)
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
    _tmp202 = math.sin(_tmp21)
    _tmp203 = _tmp170*_tmp96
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
    _tmp222 = _tmp170*_tmp92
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
    _Phi = [[_tmp8, _tmp2 - _tmp7, 0, 0, 0, ], [-_tmp10 + _tmp9, _tmp11, 0, 0, 0, ], [_tmp27 + _tmp8, (1/2)*_tmp0*r - _tmp27 - _tmp7, -_tmp29 - _tmp31 - _tmp32 - _tmp33, -_tmp29 + _tmp32 + _tmp34, _tmp34, ], [-_tmp10 + (1/2)*_tmp3*r - _tmp39, _tmp11 + _tmp39, _tmp28*_tmp35 + _tmp30*_tmp37 + _tmp40 + _tmp41, (1/2)*_tmp35*l1 - _tmp40 - _tmp42, -_tmp42, ], [0, 0, 0, _tmp44 + _tmp46, _tmp46, ], ]
    _drift = [_tmp57, _tmp58, _tmp35*_tmp76 + _tmp36*_tmp74 + _tmp37*_tmp86 + _tmp38*_tmp85 + _tmp57, _tmp14*_tmp76 + _tmp19*_tmp74 + _tmp23*_tmp86 + _tmp26*_tmp85 + _tmp58, -_tmp65*_tmp87*l1 - _tmp88*l2*(_tmp65 + _tmp81 + _tmp89), ]
    _Mr = [[_tmp132 + _tmp95 + _tmp99, _tmp135, _tmp140, _tmp155, _tmp150, ], [_tmp135, _tmp132 - _tmp95 - _tmp99, _tmp156, _tmp158, _tmp159, ], [_tmp140, _tmp156, _tmp116 + _tmp120 + _tmp122 + _tmp124 + _tmp138 + _tmp160*math.cos(_tmp162) + _tmp161, _tmp164, _tmp165, ], [_tmp155, _tmp158, _tmp164, I1_yy + _tmp117 + 2*_tmp161 + _tmp166, _tmp167, ], [_tmp150, _tmp159, _tmp165, _tmp167, _tmp166, ], ]
    _Vr = [r*(_tmp173*_tmp82 + _tmp173*_tmp83 + _tmp176*_tmp178 + _tmp177*_tmp64 + _tmp177*_tmp71 - _tmp186*_tmp69 + _tmp188 - _tmp212*_tmp213 + _tmp212*_tmp214 - _tmp213*_tmp226 + _tmp214*_tmp226 + _tmp59*(_tmp153 + _tmp198 + _tmp209 + _tmp216 - _tmp219 + _tmp220) + _tmp66*(-_tmp126 + _tmp173 + _tmp174 + _tmp200) + _tmp77*(_tmp190 + _tmp198)), r*(_tmp178*_tmp229 - _tmp186*_tmp68 + _tmp188 + _tmp213*_tmp234 + _tmp213*_tmp236 - _tmp214*_tmp234 - _tmp214*_tmp236 + _tmp227*_tmp82 + _tmp227*_tmp83 - _tmp229*_tmp64 - _tmp229*_tmp71 + _tmp59*(_tmp121*_tmp134*_tmp4 + _tmp153 - _tmp209 + _tmp219 - _tmp220 + _tmp231) + _tmp66*(-_tmp172 - _tmp200 - _tmp228) + _tmp77*(-_tmp190 + _tmp231)), _tmp177*_tmp47*_tmp52 - 2*_tmp187*_tmp55*_tmp90*(_tmp93 + _tmp97) + _tmp229*_tmp48*_tmp52 + _tmp238*_tmp81 + _tmp238*_tmp89 + _tmp241*_tmp79 - _tmp241*_tmp80 - _tmp242*_tmp59 + _tmp242*_tmp61 - _tmp242*_tmp62 + _tmp65*(I1_yz*_tmp87 - _tmp199 - _tmp237) + _tmp77*(_tmp194 + _tmp230 - _tmp239), -_tmp178*_tmp242 - _tmp207*_tmp81 - _tmp207*_tmp89 + (1/4)*_tmp225*_tmp4*_tmp47*_tmp50 + (1/4)*_tmp235*_tmp4*_tmp48*_tmp50 + _tmp242*_tmp4*r*th1_dot*theta_r_dot + (1/2)*_tmp242*_tmp63 - _tmp246*(-_tmp221*_tmp243 + _tmp223*_tmp243 + _tmp242 + _tmp245), -_tmp178*_tmp241 + _tmp207*_tmp65 + _tmp211*_tmp247*_tmp47 + _tmp233*_tmp247*_tmp48 + _tmp241*_tmp71 - _tmp246*(_tmp241 + _tmp245) + _tmp64*(_tmp239 + _tmp240), ]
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
    # Intermediate terms (248)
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
    _drift[..., 2] = _tmp35*_tmp76 + _tmp36*_tmp74 + _tmp37*_tmp86 + _tmp38*_tmp85 + _tmp57
    _drift[..., 3] = _tmp14*_tmp76 + _tmp19*_tmp74 + _tmp23*_tmp86 + _tmp26*_tmp85 + _tmp58
    _drift[..., 4] = -_tmp65*_tmp87*l1 - _tmp88*l2*(_tmp65 + _tmp81 + _tmp89)
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp132 + _tmp95 + _tmp99
    _Mr[..., 0, 1] = _tmp135
    _Mr[..., 0, 2] = _tmp140
    _Mr[..., 0, 3] = _tmp155
    _Mr[..., 0, 4] = _tmp150
    _Mr[..., 1, 0] = _tmp135
    _Mr[..., 1, 1] = _tmp132 - _tmp95 - _tmp99
    _Mr[..., 1, 2] = _tmp156
    _Mr[..., 1, 3] = _tmp158
    _Mr[..., 1, 4] = _tmp159
    _Mr[..., 2, 0] = _tmp140
    _Mr[..., 2, 1] = _tmp156
    _Mr[..., 2, 2] = _tmp116 + _tmp120 + _tmp122 + _tmp124 + _tmp138 + _tmp160*np.cos(_tmp162) + _tmp161
    _Mr[..., 2, 3] = _tmp164
    _Mr[..., 2, 4] = _tmp165
    _Mr[..., 3, 0] = _tmp155
    _Mr[..., 3, 1] = _tmp158
    _Mr[..., 3, 2] = _tmp164
    _Mr[..., 3, 3] = I1_yy + _tmp117 + 2*_tmp161 + _tmp166
    _Mr[..., 3, 4] = _tmp167
    _Mr[..., 4, 0] = _tmp150
    _Mr[..., 4, 1] = _tmp159
    _Mr[..., 4, 2] = _tmp165
    _Mr[..., 4, 3] = _tmp167
    _Mr[..., 4, 4] = _tmp166
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = r*(_tmp173*_tmp82 + _tmp173*_tmp83 + _tmp176*_tmp178 + _tmp177*_tmp64 + _tmp177*_tmp71 - _tmp186*_tmp69 + _tmp188 - _tmp212*_tmp213 + _tmp212*_tmp214 - _tmp213*_tmp226 + _tmp214*_tmp226 + _tmp59*(_tmp153 + _tmp198 + _tmp209 + _tmp216 - _tmp219 + _tmp220) + _tmp66*(-_tmp126 + _tmp173 + _tmp174 + _tmp200) + _tmp77*(_tmp190 + _tmp198))
    _Vr[..., 1] = r*(_tmp178*_tmp229 - _tmp186*_tmp68 + _tmp188 + _tmp213*_tmp234 + _tmp213*_tmp236 - _tmp214*_tmp234 - _tmp214*_tmp236 + _tmp227*_tmp82 + _tmp227*_tmp83 - _tmp229*_tmp64 - _tmp229*_tmp71 + _tmp59*(_tmp121*_tmp134*_tmp4 + _tmp153 - _tmp209 + _tmp219 - _tmp220 + _tmp231) + _tmp66*(-_tmp172 - _tmp200 - _tmp228) + _tmp77*(-_tmp190 + _tmp231))
    _Vr[..., 2] = _tmp177*_tmp47*_tmp52 - 2*_tmp187*_tmp55*_tmp90*(_tmp93 + _tmp97) + _tmp229*_tmp48*_tmp52 + _tmp238*_tmp81 + _tmp238*_tmp89 + _tmp241*_tmp79 - _tmp241*_tmp80 - _tmp242*_tmp59 + _tmp242*_tmp61 - _tmp242*_tmp62 + _tmp65*(I1_yz*_tmp87 - _tmp199 - _tmp237) + _tmp77*(_tmp194 + _tmp230 - _tmp239)
    _Vr[..., 3] = -_tmp178*_tmp242 - _tmp207*_tmp81 - _tmp207*_tmp89 + (1/4)*_tmp225*_tmp4*_tmp47*_tmp50 + (1/4)*_tmp235*_tmp4*_tmp48*_tmp50 + _tmp242*_tmp4*r*th1_dot*theta_r_dot + (1/2)*_tmp242*_tmp63 - _tmp246*(-_tmp221*_tmp243 + _tmp223*_tmp243 + _tmp242 + _tmp245)
    _Vr[..., 4] = -_tmp178*_tmp241 + _tmp207*_tmp65 + _tmp211*_tmp247*_tmp47 + _tmp233*_tmp247*_tmp48 + _tmp241*_tmp71 - _tmp246*(_tmp241 + _tmp245) + _tmp64*(_tmp239 + _tmp240)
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
    # Total ops: 696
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
    _tmp25 = math.cos(_tmp12)
    _tmp26 = math.cos(_tmp16)
    _tmp27 = math.cos(_tmp19)
    _tmp28 = math.cos(_tmp22)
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
    _tmp41 = math.cos(th2)
    _tmp42 = _tmp41*l1
    _tmp43 = math.cos(_tmp18)
    _tmp44 = _tmp43*l2
    _tmp45 = math.sin(th1)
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
    _tmp73 = math.cos(_tmp72)
    _tmp74 = (1/2)*_tmp70*_tmp73
    _tmp75 = _tmp50*_tmp57
    _tmp76 = _tmp63 + _tmp65
    _tmp77 = -I1_xx + I1_zz + _tmp76
    _tmp78 = math.cos(_tmp71)
    _tmp79 = (1/2)*_tmp77*_tmp78
    _tmp80 = I1_xz*math.sin(_tmp71)
    _tmp81 = I2_xz*math.sin(_tmp72)
    _tmp82 = math.cos(th1)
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
    _tmp114 = _tmp14*_tmp70*_tmp73 + _tmp14*_tmp77*_tmp78 - _tmp93 - _tmp94 + _tmp96
    _tmp115 = _tmp104 + _tmp108
    _tmp116 = -_tmp101 - _tmp112 - _tmp115
    _tmp117 = -_tmp115
    _tmp118 = _tmp46*lc2
    _tmp119 = _tmp118*math.cos(th3)
    _tmp120 = _tmp105 + _tmp106
    _tmp121 = -_tmp110 - _tmp111 - _tmp120
    _tmp122 = -_tmp120
    _tmp123 = I2_yy + _tmp67
    _tmp124 = _tmp119 + _tmp123
    _JT = [[_tmp8, -_tmp10 + _tmp9, _tmp24 + _tmp8, -_tmp10 - _tmp29 + (1/2)*_tmp3*r, 0, ], [_tmp2 - _tmp7, _tmp30, (1/2)*_tmp0*r - _tmp24 - _tmp7, _tmp29 + _tmp30, 0, ], [0, 0, -_tmp32 - _tmp34 - _tmp35 - _tmp36, _tmp25*_tmp31 + _tmp27*_tmp33 + _tmp37 + _tmp38, 0, ], [0, 0, -_tmp32 + _tmp35 + _tmp39, (1/2)*_tmp25*l1 - _tmp37 - _tmp40, _tmp42 + _tmp44, ], [0, 0, _tmp39, -_tmp40, _tmp44, ], ]
    _Mr = [[_tmp52 + _tmp56 + _tmp89, _tmp92, _tmp97, _tmp113, _tmp109, ], [_tmp92, -_tmp52 - _tmp56 + _tmp89, _tmp114, _tmp116, _tmp117, ], [_tmp97, _tmp114, _tmp118*math.cos(_tmp71 + th3) + _tmp119 + _tmp74 + _tmp79 + _tmp80 + _tmp81 + _tmp95, _tmp121, _tmp122, ], [_tmp113, _tmp116, _tmp121, I1_yy + 2*_tmp119 + _tmp123 + _tmp76, _tmp124, ], [_tmp109, _tmp117, _tmp122, _tmp124, _tmp123, ], ]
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
    # Intermediate terms (125)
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
    # Outputs
    _JT = np.zeros(_batch + (5, 5))
    _JT[..., 0, 0] = _tmp8
    _JT[..., 0, 1] = -_tmp10 + _tmp9
    _JT[..., 0, 2] = _tmp24 + _tmp8
    _JT[..., 0, 3] = -_tmp10 - _tmp29 + (1/2)*_tmp3*r
    _JT[..., 1, 0] = _tmp2 - _tmp7
    _JT[..., 1, 1] = _tmp30
    _JT[..., 1, 2] = (1/2)*_tmp0*r - _tmp24 - _tmp7
    _JT[..., 1, 3] = _tmp29 + _tmp30
    _JT[..., 2, 2] = -_tmp32 - _tmp34 - _tmp35 - _tmp36
    _JT[..., 2, 3] = _tmp25*_tmp31 + _tmp27*_tmp33 + _tmp37 + _tmp38
    _JT[..., 3, 2] = -_tmp32 + _tmp35 + _tmp39
    _JT[..., 3, 3] = (1/2)*_tmp25*l1 - _tmp37 - _tmp40
    _JT[..., 3, 4] = _tmp42 + _tmp44
    _JT[..., 4, 2] = _tmp39
    _JT[..., 4, 3] = -_tmp40
    _JT[..., 4, 4] = _tmp44
    _Mr = np.zeros(_batch + (5, 5))
    _Mr[..., 0, 0] = _tmp52 + _tmp56 + _tmp89
    _Mr[..., 0, 1] = _tmp92
    _Mr[..., 0, 2] = _tmp97
    _Mr[..., 0, 3] = _tmp113
    _Mr[..., 0, 4] = _tmp109
    _Mr[..., 1, 0] = _tmp92
    _Mr[..., 1, 1] = -_tmp52 - _tmp56 + _tmp89
    _Mr[..., 1, 2] = _tmp114
    _Mr[..., 1, 3] = _tmp116
    _Mr[..., 1, 4] = _tmp117
    _Mr[..., 2, 0] = _tmp97
    _Mr[..., 2, 1] = _tmp114
    _Mr[..., 2, 2] = _tmp118*np.cos(_tmp71 + th3) + _tmp119 + _tmp74 + _tmp79 + _tmp80 + _tmp81 + _tmp95
    _Mr[..., 2, 3] = _tmp121
    _Mr[..., 2, 4] = _tmp122
    _Mr[..., 3, 0] = _tmp113
    _Mr[..., 3, 1] = _tmp116
    _Mr[..., 3, 2] = _tmp121
    _Mr[..., 3, 3] = I1_yy + 2*_tmp119 + _tmp123 + _tmp76
    _Mr[..., 3, 4] = _tmp124
    _Mr[..., 4, 0] = _tmp109
    _Mr[..., 4, 1] = _tmp117
    _Mr[..., 4, 2] = _tmp122
    _Mr[..., 4, 3] = _tmp124
    _Mr[..., 4, 4] = _tmp123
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
    # Total ops: 309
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
    _tmp47 = math.sin(th1)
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
    _tmp75 = math.cos(_tmp74)
    _tmp76 = (1/2)*_tmp72*_tmp75
    _tmp77 = _tmp52*_tmp59
    _tmp78 = _tmp65 + _tmp67
    _tmp79 = -I1_xx + I1_zz + _tmp78
    _tmp80 = math.cos(_tmp73)
    _tmp81 = (1/2)*_tmp79*_tmp80
    _tmp82 = math.sin(_tmp73)
    _tmp83 = I1_xz*_tmp82
    _tmp84 = math.sin(_tmp74)
    _tmp85 = I2_xz*_tmp84
    _tmp86 = math.cos(th1)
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
    _tmp119 = _tmp100 + _tmp14*_tmp72*_tmp75 + _tmp14*_tmp79*_tmp80 - _tmp97 - _tmp98
    _tmp120 = _tmp108 + _tmp112
    _tmp121 = -_tmp105 - _tmp117 - _tmp120
    _tmp122 = -_tmp120
    _tmp123 = _tmp48*lc2
    _tmp124 = _tmp123*math.cos(th3)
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
    _tmp148 = _tmp49*math.cos(_tmp16)
    _tmp149 = _tmp19 - th1
    _tmp150 = _tmp55*math.cos(_tmp149)
    _tmp151 = _tmp148 + _tmp150
    _tmp152 = _tmp49*math.cos(_tmp11)
    _tmp153 = _tmp55*math.cos(_tmp20)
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
    _tmp178 = math.sin(_tmp20)
    _tmp179 = _tmp133*_tmp55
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
    _tmp199 = _tmp133*_tmp49
    _tmp200 = math.sin(_tmp11)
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
    _JT = [[_tmp8, -_tmp10 + _tmp9, _tmp26 + _tmp8, -_tmp10 + (1/2)*_tmp3*r - _tmp31, 0, ], [_tmp2 - _tmp7, _tmp32, (1/2)*_tmp0*r - _tmp26 - _tmp7, _tmp31 + _tmp32, 0, ], [0, 0, -_tmp34 - _tmp36 - _tmp37 - _tmp38, _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40, 0, ], [0, 0, -_tmp34 + _tmp37 + _tmp41, (1/2)*_tmp27*l1 - _tmp39 - _tmp42, _tmp44 + _tmp46, ], [0, 0, _tmp41, -_tmp42, _tmp46, ], ]
    _Mr = [[_tmp54 + _tmp58 + _tmp93, _tmp96, _tmp101, _tmp118, _tmp113, ], [_tmp96, -_tmp54 - _tmp58 + _tmp93, _tmp119, _tmp121, _tmp122, ], [_tmp101, _tmp119, _tmp123*math.cos(_tmp125) + _tmp124 + _tmp76 + _tmp81 + _tmp83 + _tmp85 + _tmp99, _tmp127, _tmp128, ], [_tmp118, _tmp121, _tmp127, I1_yy + 2*_tmp124 + _tmp129 + _tmp78, _tmp130, ], [_tmp113, _tmp122, _tmp128, _tmp130, _tmp129, ], ]
    _Vr = [r*(_tmp136*_tmp137 + _tmp136*_tmp139 + _tmp142*_tmp147 + _tmp143*_tmp145 + _tmp143*_tmp159 - _tmp155*_tmp161 + _tmp158 + _tmp172*(_tmp163 + _tmp171) + _tmp176*(_tmp136 + _tmp140 + _tmp174 - _tmp87) - _tmp188*_tmp189 + _tmp188*_tmp190 - _tmp189*_tmp203 + _tmp190*_tmp203 + _tmp197*(_tmp116 + _tmp171 + _tmp185 + _tmp192 - _tmp195 + _tmp196)), r*(_tmp137*_tmp204 + _tmp139*_tmp204 - _tmp145*_tmp206 + _tmp147*_tmp206 - _tmp155*_tmp208 + _tmp158 - _tmp159*_tmp206 + _tmp172*(-_tmp163 + _tmp210) + _tmp176*(-_tmp135 - _tmp174 - _tmp205) + _tmp189*_tmp213 + _tmp189*_tmp215 - _tmp190*_tmp213 - _tmp190*_tmp215 + _tmp197*(_tmp116 - _tmp185 + _tmp195 - _tmp196 + _tmp210 + _tmp4*_tmp82*_tmp95)), _tmp138*_tmp217 + _tmp143*_tmp207*_tmp226 + _tmp160*_tmp206*_tmp226 + _tmp172*(_tmp167 + _tmp209 - _tmp220) + _tmp175*(I1_yz*_tmp102 - _tmp173 - _tmp216) - _tmp197*_tmp227 + _tmp217*_tmp218 - _tmp219*_tmp47*_tmp88*(_tmp50 + _tmp56) + _tmp222*_tmp224 - _tmp222*_tmp225 + _tmp227*_tmp229 - _tmp227*_tmp230, -_tmp138*_tmp183 + (1/2)*_tmp144*_tmp227 - _tmp147*_tmp227 + (1/4)*_tmp160*_tmp214*_tmp4*_tmp52 - _tmp183*_tmp218 + (1/4)*_tmp202*_tmp207*_tmp4*_tmp52 - _tmp219*(-_tmp198*_tmp231 + _tmp200*_tmp231 + _tmp227 + _tmp233) + _tmp227*_tmp4*r*th1_dot*theta_r_dot, _tmp145*(_tmp220 + _tmp221) - _tmp147*_tmp222 + _tmp159*_tmp222 + _tmp160*_tmp212*_tmp234 + _tmp175*_tmp183 + _tmp187*_tmp207*_tmp234 - _tmp219*(_tmp222 + _tmp233), ]
    _Jdv = [_tmp237, _tmp238, _tmp237 + _tmp241*_tmp28 + _tmp243*_tmp27 + _tmp245*_tmp30 + _tmp246*_tmp29, _tmp13*_tmp243 + _tmp18*_tmp241 + _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25, -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp138 + _tmp175 + _tmp218), ]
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
    # Intermediate terms (247)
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
    _Mr[..., 0, 0] = _tmp54 + _tmp58 + _tmp93
    _Mr[..., 0, 1] = _tmp96
    _Mr[..., 0, 2] = _tmp101
    _Mr[..., 0, 3] = _tmp118
    _Mr[..., 0, 4] = _tmp113
    _Mr[..., 1, 0] = _tmp96
    _Mr[..., 1, 1] = -_tmp54 - _tmp58 + _tmp93
    _Mr[..., 1, 2] = _tmp119
    _Mr[..., 1, 3] = _tmp121
    _Mr[..., 1, 4] = _tmp122
    _Mr[..., 2, 0] = _tmp101
    _Mr[..., 2, 1] = _tmp119
    _Mr[..., 2, 2] = _tmp123*np.cos(_tmp125) + _tmp124 + _tmp76 + _tmp81 + _tmp83 + _tmp85 + _tmp99
    _Mr[..., 2, 3] = _tmp127
    _Mr[..., 2, 4] = _tmp128
    _Mr[..., 3, 0] = _tmp118
    _Mr[..., 3, 1] = _tmp121
    _Mr[..., 3, 2] = _tmp127
    _Mr[..., 3, 3] = I1_yy + 2*_tmp124 + _tmp129 + _tmp78
    _Mr[..., 3, 4] = _tmp130
    _Mr[..., 4, 0] = _tmp113
    _Mr[..., 4, 1] = _tmp122
    _Mr[..., 4, 2] = _tmp128
    _Mr[..., 4, 3] = _tmp130
    _Mr[..., 4, 4] = _tmp129
    _Vr = np.zeros(_batch + (5,))
    _Vr[..., 0] = r*(_tmp136*_tmp137 + _tmp136*_tmp139 + _tmp142*_tmp147 + _tmp143*_tmp145 + _tmp143*_tmp159 - _tmp155*_tmp161 + _tmp158 + _tmp172*(_tmp163 + _tmp171) + _tmp176*(_tmp136 + _tmp140 + _tmp174 - _tmp87) - _tmp188*_tmp189 + _tmp188*_tmp190 - _tmp189*_tmp203 + _tmp190*_tmp203 + _tmp197*(_tmp116 + _tmp171 + _tmp185 + _tmp192 - _tmp195 + _tmp196))
    _Vr[..., 1] = r*(_tmp137*_tmp204 + _tmp139*_tmp204 - _tmp145*_tmp206 + _tmp147*_tmp206 - _tmp155*_tmp208 + _tmp158 - _tmp159*_tmp206 + _tmp172*(-_tmp163 + _tmp210) + _tmp176*(-_tmp135 - _tmp174 - _tmp205) + _tmp189*_tmp213 + _tmp189*_tmp215 - _tmp190*_tmp213 - _tmp190*_tmp215 + _tmp197*(_tmp116 - _tmp185 + _tmp195 - _tmp196 + _tmp210 + _tmp4*_tmp82*_tmp95))
    _Vr[..., 2] = _tmp138*_tmp217 + _tmp143*_tmp207*_tmp226 + _tmp160*_tmp206*_tmp226 + _tmp172*(_tmp167 + _tmp209 - _tmp220) + _tmp175*(I1_yz*_tmp102 - _tmp173 - _tmp216) - _tmp197*_tmp227 + _tmp217*_tmp218 - _tmp219*_tmp47*_tmp88*(_tmp50 + _tmp56) + _tmp222*_tmp224 - _tmp222*_tmp225 + _tmp227*_tmp229 - _tmp227*_tmp230
    _Vr[..., 3] = -_tmp138*_tmp183 + (1/2)*_tmp144*_tmp227 - _tmp147*_tmp227 + (1/4)*_tmp160*_tmp214*_tmp4*_tmp52 - _tmp183*_tmp218 + (1/4)*_tmp202*_tmp207*_tmp4*_tmp52 - _tmp219*(-_tmp198*_tmp231 + _tmp200*_tmp231 + _tmp227 + _tmp233) + _tmp227*_tmp4*r*th1_dot*theta_r_dot
    _Vr[..., 4] = _tmp145*(_tmp220 + _tmp221) - _tmp147*_tmp222 + _tmp159*_tmp222 + _tmp160*_tmp212*_tmp234 + _tmp175*_tmp183 + _tmp187*_tmp207*_tmp234 - _tmp219*(_tmp222 + _tmp233)
    _Jdv = np.zeros(_batch + (5,))
    _Jdv[..., 0] = _tmp237
    _Jdv[..., 1] = _tmp238
    _Jdv[..., 2] = _tmp237 + _tmp241*_tmp28 + _tmp243*_tmp27 + _tmp245*_tmp30 + _tmp246*_tmp29
    _Jdv[..., 3] = _tmp13*_tmp243 + _tmp18*_tmp241 + _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25
    _Jdv[..., 4] = -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp138 + _tmp175 + _tmp218)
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
    # Total ops: 695
    return _out
