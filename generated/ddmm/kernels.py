# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:88b2d999950553bc4311a0631c2b3d27818af82feacc18da1d55ecb8c2bdec19
# content:  sha256:4bb79ce6f9431d7eaf934dd3f2da147514bbdcb65b6e3c4885944b240d72ae65
r"""Differential-drive mobile manipulator (DDMM), paper 001: NumPy kernels.

Source: paper 001 (planning and model-based control of mobile manipulators), eq. (1)-(27).
Wheels ordered [left, right]; $b$ is the full wheel track, $\dot\phi = (r/b)(\dot\theta_r - \dot\theta_l)$ (paper 001 eq. 3). Geometry (Fig. 1): $l_1 = 0.30$, $l_{c1} = 0.15$, $l_2 = 0.35$, $l_{c2} = 0.12\,\mathrm{m}$; the platform's centre of mass is the axle centre $G$ (eq. 17), $d_0 = 0$ by default.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "ddmm"
PARAMS = ("m0", "J0", "m1", "J1", "m2", "J2", "l1", "l2", "lc1", "lc2", "l", "b", "r", "d0", )
DEFAULTS = np.array([50.0, 1.417, 4.0, 0.03, 3.5, 0.036, 0.3, 0.35, 0.15, 0.12, 0.3, 0.3, 0.1, 0.0, ])
COORDINATES = ("x_F", "y_F", "phi", "th1", "th2", )
SPEEDS = ("theta_l_dot", "theta_r_dot", "th1_dot", "th2_dot", )
INPUTS = ("tau_l", "tau_r", "tau_1", "tau_2", )
FAMILIES = {
    "platform": {"outputs": ["x_F", "y_F"], "constants": [], "output_entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"]},
    "task": {"outputs": ["x_F", "y_F", "x_E", "y_E"], "constants": [], "output_entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"]},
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
    "mass_matrix": {"args": ["q", "p"], "shape": [5, 5], "meaning": "mass matrix M(q)", "ops": 57},
    "bias": {"args": ["q", "qd", "p"], "shape": [5], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 66},
    "input_matrix": {"args": ["q", "p"], "shape": [5, 4], "meaning": "input matrix E(q)", "ops": 8},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 5], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [5, 4], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 14},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "reduced mass matrix S^T M S", "ops": 109},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 176},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 134},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [9], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 277},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [4], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 257},
    "observables": {"args": ["q", "eta", "p"], "shape": [20], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "wheel_base", "axle_x", "axle_y", "platform_com_x", "platform_com_y", "shoulder_x", "shoulder_y", "elbow_x", "elbow_y", "tip_x", "tip_y", "forward_speed", "yaw_rate", "wheel_radius", "half_track", "wheel_left_x", "wheel_left_y", "wheel_right_x", "wheel_right_y"], "blocks": {"axle": {"offset": 2, "shape": [2]}, "elbow": {"offset": 8, "shape": [2]}, "forward_speed": {"offset": 12, "shape": []}, "half_track": {"offset": 15, "shape": []}, "heading": {"offset": 0, "shape": []}, "platform_com": {"offset": 4, "shape": [2]}, "shoulder": {"offset": 6, "shape": [2]}, "tip": {"offset": 10, "shape": [2]}, "wheel_base": {"offset": 1, "shape": []}, "wheel_left": {"offset": 16, "shape": [2]}, "wheel_radius": {"offset": 14, "shape": []}, "wheel_right": {"offset": 18, "shape": [2]}, "yaw_rate": {"offset": 13, "shape": []}}, "ops": 44},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map $[\\dot x_F, \\dot y_F]$ from the wheel rates: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"], "ops": 17},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)", "ops": 13},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)", "ops": 25},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)", "ops": 3},
    "platform_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (platform), ordered as the manifest\u0027s singular_set", "ops": 0},
    "platform_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 5], "meaning": "Jacobian of the det Phi factors (platform) with respect to q", "ops": 0},
    "task_output": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"], "ops": 45},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [4, 4], "meaning": "decoupling matrix Phi (task)", "ops": 43},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 75},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)", "ops": 7},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [6], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set", "ops": 1},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [6, 5], "meaning": "Jacobian of the det Phi factors (task) with respect to q", "ops": 1},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [4], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)", "ops": 351},
    "task_operational_mass": {"args": ["q", "p"], "shape": [4, 4], "meaning": "Mbar = J^-T M\u0027 J^-1 (task, eq. 24)", "ops": 149},
    "task_operational_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "Vbar = J^-T V\u0027 - Mbar J\u0027 eta (task, eq. 24)", "ops": 349},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, _, d0, = _p
    _tmp0 = m0 + m1 + m2
    _tmp1 = d0 - l
    _tmp2 = phi + th1
    _tmp3 = _tmp2 + th2
    _tmp4 = lc2*m2
    _tmp5 = _tmp4*math.sin(_tmp3)
    _tmp6 = l1*m2
    _tmp7 = _tmp6 + lc1*m1
    _tmp8 = _tmp5 + _tmp7*math.sin(_tmp2)
    _tmp9 = -_tmp1*m0*math.sin(phi) - _tmp8
    _tmp10 = -_tmp8
    _tmp11 = -_tmp5
    _tmp12 = _tmp4*math.cos(_tmp3)
    _tmp13 = _tmp12 + _tmp7*math.cos(_tmp2)
    _tmp14 = _tmp1*m0*math.cos(phi) + _tmp13
    _tmp15 = _tmp6*lc2*math.cos(th2)
    _tmp16 = J2 + lc2**2*m2
    _tmp17 = J1 + 2*_tmp15 + _tmp16 + l1**2*m2 + lc1**2*m1
    _tmp18 = _tmp15 + _tmp16
    _out = [[_tmp0, 0, _tmp9, _tmp10, _tmp11, ], [0, _tmp0, _tmp14, _tmp13, _tmp12, ], [_tmp9, _tmp14, J0 + _tmp17 + d0**2*m0 - 2*d0*l*m0 + l**2*m0, _tmp17, _tmp18, ], [_tmp10, _tmp13, _tmp17, _tmp17, _tmp18, ], [_tmp11, _tmp12, _tmp18, _tmp18, _tmp16, ], ]
    return _out


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 5, 5).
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
    _, _, phi, th1, th2, = _split(_q)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, _, d0, = _split(_p)
    # Intermediate terms (19)
    _tmp0 = m0 + m1 + m2
    _tmp1 = d0 - l
    _tmp2 = phi + th1
    _tmp3 = _tmp2 + th2
    _tmp4 = lc2*m2
    _tmp5 = _tmp4*np.sin(_tmp3)
    _tmp6 = l1*m2
    _tmp7 = _tmp6 + lc1*m1
    _tmp8 = _tmp5 + _tmp7*np.sin(_tmp2)
    _tmp9 = -_tmp1*m0*np.sin(phi) - _tmp8
    _tmp10 = -_tmp8
    _tmp11 = -_tmp5
    _tmp12 = _tmp4*np.cos(_tmp3)
    _tmp13 = _tmp12 + _tmp7*np.cos(_tmp2)
    _tmp14 = _tmp1*m0*np.cos(phi) + _tmp13
    _tmp15 = _tmp6*lc2*np.cos(th2)
    _tmp16 = J2 + lc2**2*m2
    _tmp17 = J1 + 2*_tmp15 + _tmp16 + l1**2*m2 + lc1**2*m1
    _tmp18 = _tmp15 + _tmp16
    # Outputs
    _out = np.zeros(_batch + (5, 5))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 2] = _tmp9
    _out[..., 0, 3] = _tmp10
    _out[..., 0, 4] = _tmp11
    _out[..., 1, 1] = _tmp0
    _out[..., 1, 2] = _tmp14
    _out[..., 1, 3] = _tmp13
    _out[..., 1, 4] = _tmp12
    _out[..., 2, 0] = _tmp9
    _out[..., 2, 1] = _tmp14
    _out[..., 2, 2] = J0 + _tmp17 + d0**2*m0 - 2*d0*l*m0 + l**2*m0
    _out[..., 2, 3] = _tmp17
    _out[..., 2, 4] = _tmp18
    _out[..., 3, 0] = _tmp10
    _out[..., 3, 1] = _tmp13
    _out[..., 3, 2] = _tmp17
    _out[..., 3, 3] = _tmp17
    _out[..., 3, 4] = _tmp18
    _out[..., 4, 0] = _tmp11
    _out[..., 4, 1] = _tmp12
    _out[..., 4, 2] = _tmp18
    _out[..., 4, 3] = _tmp18
    _out[..., 4, 4] = _tmp16
    # Total ops: 57
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    _, _, phi_dot, th1_dot, th2_dot, = _qd
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, _, d0, = _p
    _tmp0 = th2_dot**2
    _tmp1 = phi + th1
    _tmp2 = _tmp1 + th2
    _tmp3 = lc2*m2
    _tmp4 = _tmp3*math.cos(_tmp2)
    _tmp5 = 2*phi_dot
    _tmp6 = _tmp4*th2_dot
    _tmp7 = 2*th1_dot
    _tmp8 = th1_dot**2
    _tmp9 = l1*m2
    _tmp10 = _tmp9 + lc1*m1
    _tmp11 = _tmp10*math.cos(_tmp1) + _tmp4
    _tmp12 = _tmp5*th1_dot
    _tmp13 = phi_dot**2
    _tmp14 = -d0 + l
    _tmp15 = _tmp3*math.sin(_tmp2)
    _tmp16 = _tmp15*th2_dot
    _tmp17 = _tmp10*math.sin(_tmp1) + _tmp15
    _tmp18 = _tmp9*lc2*math.sin(th2)
    _tmp19 = -_tmp18*th2_dot*(_tmp5 + _tmp7 + th2_dot)
    _out = [-_tmp0*_tmp4 - _tmp11*_tmp12 - _tmp11*_tmp8 + _tmp13*(-_tmp11 + _tmp14*m0*math.cos(phi)) - _tmp5*_tmp6 - _tmp6*_tmp7, -_tmp0*_tmp15 - _tmp12*_tmp17 + _tmp13*(_tmp14*m0*math.sin(phi) - _tmp17) - _tmp16*_tmp5 - _tmp16*_tmp7 - _tmp17*_tmp8, _tmp19, _tmp19, _tmp18*(_tmp12 + _tmp13 + _tmp8), ]
    return _out


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 5).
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
    _, _, phi, th1, th2, = _split(_q)
    _, _, phi_dot, th1_dot, th2_dot, = _split(_qd)
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, _, d0, = _split(_p)
    # Intermediate terms (20)
    _tmp0 = th2_dot**2
    _tmp1 = phi + th1
    _tmp2 = _tmp1 + th2
    _tmp3 = lc2*m2
    _tmp4 = _tmp3*np.cos(_tmp2)
    _tmp5 = 2*phi_dot
    _tmp6 = _tmp4*th2_dot
    _tmp7 = 2*th1_dot
    _tmp8 = th1_dot**2
    _tmp9 = l1*m2
    _tmp10 = _tmp9 + lc1*m1
    _tmp11 = _tmp10*np.cos(_tmp1) + _tmp4
    _tmp12 = _tmp5*th1_dot
    _tmp13 = phi_dot**2
    _tmp14 = -d0 + l
    _tmp15 = _tmp3*np.sin(_tmp2)
    _tmp16 = _tmp15*th2_dot
    _tmp17 = _tmp10*np.sin(_tmp1) + _tmp15
    _tmp18 = _tmp9*lc2*np.sin(th2)
    _tmp19 = -_tmp18*th2_dot*(_tmp5 + _tmp7 + th2_dot)
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = -_tmp0*_tmp4 - _tmp11*_tmp12 - _tmp11*_tmp8 + _tmp13*(-_tmp11 + _tmp14*m0*np.cos(phi)) - _tmp5*_tmp6 - _tmp6*_tmp7
    _out[..., 1] = -_tmp0*_tmp15 - _tmp12*_tmp17 + _tmp13*(_tmp14*m0*np.sin(phi) - _tmp17) - _tmp16*_tmp5 - _tmp16*_tmp7 - _tmp17*_tmp8
    _out[..., 2] = _tmp19
    _out[..., 3] = _tmp19
    _out[..., 4] = _tmp18*(_tmp12 + _tmp13 + _tmp8)
    # Total ops: 66
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    _out = [[_tmp1, _tmp1, 0, 0, ], [_tmp2, _tmp2, 0, 0, ], [-_tmp3, _tmp3, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
    return _out


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 5, 4).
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
    _, _, phi, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, _, b, r, _, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = 1/r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = (1/2)*_tmp0*b
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 0, 0] = _tmp1
    _out[..., 0, 1] = _tmp1
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    _out[..., 2, 0] = -_tmp3
    _out[..., 2, 1] = _tmp3
    _out[..., 3, 2] = 1
    _out[..., 4, 3] = 1
    # Total ops: 8
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
    _out = [[math.sin(phi), -math.cos(phi), l, 0, 0, ], ]
    return _out


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 1, 5).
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
    _, _, phi, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1, 5))
    _out[..., 0, 0] = np.sin(phi)
    _out[..., 0, 1] = -np.cos(phi)
    _out[..., 0, 2] = l
    # Total ops: 3
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    x_F_dot, y_F_dot, phi_dot, _, _, = _qd
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _p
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
    _, _, phi, _, _, = _split(_q)
    x_F_dot, y_F_dot, phi_dot, _, _, = _split(_qd)
    _, _, _, _, _, _, _, _, _, _, l, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l*phi_dot + x_F_dot*np.sin(phi) - y_F_dot*np.cos(phi)
    # Total ops: 7
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp1*_tmp3
    _tmp8 = _tmp0*_tmp5
    _out = [[_tmp2 + _tmp6, _tmp2 - _tmp6, 0, 0, ], [_tmp7 - _tmp8, _tmp7 + _tmp8, 0, 0, ], [-_tmp4, _tmp4, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
    return _out


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 5, 4).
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
    _, _, phi, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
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
    _out = np.zeros(_batch + (5, 4))
    _out[..., 0, 0] = _tmp2 + _tmp6
    _out[..., 0, 1] = _tmp2 - _tmp6
    _out[..., 1, 0] = _tmp7 - _tmp8
    _out[..., 1, 1] = _tmp7 + _tmp8
    _out[..., 2, 0] = -_tmp4
    _out[..., 2, 1] = _tmp4
    _out[..., 3, 2] = 1
    _out[..., 4, 3] = 1
    # Total ops: 14
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = l1*m2
    _tmp1 = _tmp0 + lc1*m1
    _tmp2 = _tmp1*math.sin(th1)
    _tmp3 = r**2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp2*_tmp5
    _tmp7 = th1 + th2
    _tmp8 = lc2*m2
    _tmp9 = _tmp8*math.sin(_tmp7)
    _tmp10 = _tmp5*_tmp9
    _tmp11 = 1/b**2
    _tmp12 = _tmp11*l**2
    _tmp13 = lc1**2*m1
    _tmp14 = l1**2*m2
    _tmp15 = lc2**2*m2
    _tmp16 = J0*_tmp11 + J1*_tmp11 + J2*_tmp11 + _tmp11*_tmp13 + _tmp11*_tmp14 + _tmp11*_tmp15 + _tmp11*d0**2*m0 + _tmp12*m1 + _tmp12*m2
    _tmp17 = _tmp1*math.cos(th1)
    _tmp18 = _tmp11*_tmp3
    _tmp19 = 2*_tmp18*l
    _tmp20 = _tmp8*math.cos(_tmp7)
    _tmp21 = _tmp0*lc2*math.cos(th2)
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp17*_tmp19 + _tmp18*_tmp22 + _tmp19*_tmp20
    _tmp24 = _tmp23 + _tmp3*(_tmp16 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp25 = -_tmp23 + _tmp3*(-_tmp16 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp26 = (1/2)*r
    _tmp27 = _tmp2*_tmp26
    _tmp28 = _tmp26*_tmp9
    _tmp29 = _tmp4*r
    _tmp30 = _tmp29*l
    _tmp31 = _tmp20*_tmp30
    _tmp32 = _tmp28 + _tmp31
    _tmp33 = J2 + _tmp15
    _tmp34 = J1 + _tmp13 + _tmp14 + _tmp33
    _tmp35 = _tmp17*_tmp30 + _tmp22*_tmp29 + _tmp29*_tmp34
    _tmp36 = -_tmp27 - _tmp32 - _tmp35
    _tmp37 = _tmp21*_tmp29 + _tmp29*_tmp33
    _tmp38 = -_tmp32 - _tmp37
    _tmp39 = -_tmp28 + _tmp31
    _tmp40 = -_tmp27 + _tmp35 + _tmp39
    _tmp41 = _tmp37 + _tmp39
    _tmp42 = _tmp21 + _tmp33
    _out = [[_tmp10 + _tmp24 + _tmp6, _tmp25, _tmp36, _tmp38, ], [_tmp25, -_tmp10 + _tmp24 - _tmp6, _tmp40, _tmp41, ], [_tmp36, _tmp40, _tmp22 + _tmp34, _tmp42, ], [_tmp38, _tmp41, _tmp42, _tmp33, ], ]
    return _out


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 4, 4).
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
    _, _, _, th1, th2, = _split(_q)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (43)
    _tmp0 = l1*m2
    _tmp1 = _tmp0 + lc1*m1
    _tmp2 = _tmp1*np.sin(th1)
    _tmp3 = r**2
    _tmp4 = 1/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp2*_tmp5
    _tmp7 = th1 + th2
    _tmp8 = lc2*m2
    _tmp9 = _tmp8*np.sin(_tmp7)
    _tmp10 = _tmp5*_tmp9
    _tmp11 = 1/b**2
    _tmp12 = _tmp11*l**2
    _tmp13 = lc1**2*m1
    _tmp14 = l1**2*m2
    _tmp15 = lc2**2*m2
    _tmp16 = J0*_tmp11 + J1*_tmp11 + J2*_tmp11 + _tmp11*_tmp13 + _tmp11*_tmp14 + _tmp11*_tmp15 + _tmp11*d0**2*m0 + _tmp12*m1 + _tmp12*m2
    _tmp17 = _tmp1*np.cos(th1)
    _tmp18 = _tmp11*_tmp3
    _tmp19 = 2*_tmp18*l
    _tmp20 = _tmp8*np.cos(_tmp7)
    _tmp21 = _tmp0*lc2*np.cos(th2)
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp17*_tmp19 + _tmp18*_tmp22 + _tmp19*_tmp20
    _tmp24 = _tmp23 + _tmp3*(_tmp16 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp25 = -_tmp23 + _tmp3*(-_tmp16 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp26 = (1/2)*r
    _tmp27 = _tmp2*_tmp26
    _tmp28 = _tmp26*_tmp9
    _tmp29 = _tmp4*r
    _tmp30 = _tmp29*l
    _tmp31 = _tmp20*_tmp30
    _tmp32 = _tmp28 + _tmp31
    _tmp33 = J2 + _tmp15
    _tmp34 = J1 + _tmp13 + _tmp14 + _tmp33
    _tmp35 = _tmp17*_tmp30 + _tmp22*_tmp29 + _tmp29*_tmp34
    _tmp36 = -_tmp27 - _tmp32 - _tmp35
    _tmp37 = _tmp21*_tmp29 + _tmp29*_tmp33
    _tmp38 = -_tmp32 - _tmp37
    _tmp39 = -_tmp28 + _tmp31
    _tmp40 = -_tmp27 + _tmp35 + _tmp39
    _tmp41 = _tmp37 + _tmp39
    _tmp42 = _tmp21 + _tmp33
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp10 + _tmp24 + _tmp6
    _out[..., 0, 1] = _tmp25
    _out[..., 0, 2] = _tmp36
    _out[..., 0, 3] = _tmp38
    _out[..., 1, 0] = _tmp25
    _out[..., 1, 1] = -_tmp10 + _tmp24 - _tmp6
    _out[..., 1, 2] = _tmp40
    _out[..., 1, 3] = _tmp41
    _out[..., 2, 0] = _tmp36
    _out[..., 2, 1] = _tmp40
    _out[..., 2, 2] = _tmp22 + _tmp34
    _out[..., 2, 3] = _tmp42
    _out[..., 3, 0] = _tmp38
    _out[..., 3, 1] = _tmp41
    _out[..., 3, 2] = _tmp42
    _out[..., 3, 3] = _tmp33
    # Total ops: 109
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = th1 + th2
    _tmp1 = math.cos(_tmp0)
    _tmp2 = math.sin(_tmp0)
    _tmp3 = _tmp2*l
    _tmp4 = 1/b
    _tmp5 = 2*_tmp4
    _tmp6 = math.sin(th2)
    _tmp7 = _tmp6*l1
    _tmp8 = _tmp5*_tmp7
    _tmp9 = _tmp3*_tmp5 + _tmp8
    _tmp10 = -_tmp1 + _tmp9
    _tmp11 = lc2*m2
    _tmp12 = _tmp10*_tmp11
    _tmp13 = th1_dot*th2_dot
    _tmp14 = th2_dot**2
    _tmp15 = (1/2)*_tmp14
    _tmp16 = _tmp4*r
    _tmp17 = _tmp16*th2_dot
    _tmp18 = _tmp17*theta_r_dot
    _tmp19 = r**2
    _tmp20 = 1/b**2
    _tmp21 = l*m2
    _tmp22 = l1*m2
    _tmp23 = _tmp22 + lc1*m1
    _tmp24 = _tmp1*_tmp11 + _tmp23*math.cos(th1)
    _tmp25 = _tmp21 + _tmp24 + d0*m0 + l*m1
    _tmp26 = _tmp20*_tmp25
    _tmp27 = _tmp19*_tmp26
    _tmp28 = theta_l_dot*theta_r_dot
    _tmp29 = theta_r_dot**2
    _tmp30 = _tmp19*_tmp29
    _tmp31 = math.sin(th1)
    _tmp32 = -2*_tmp2*_tmp4*l*lc2*m2 - 2*_tmp23*_tmp31*_tmp4*l + _tmp24
    _tmp33 = -_tmp32
    _tmp34 = th1_dot**2
    _tmp35 = (1/2)*_tmp34
    _tmp36 = _tmp16*th1_dot
    _tmp37 = _tmp36*theta_r_dot
    _tmp38 = _tmp1 + _tmp9
    _tmp39 = _tmp11*_tmp38
    _tmp40 = theta_l_dot**2
    _tmp41 = _tmp23*_tmp31
    _tmp42 = _tmp2*_tmp21*_tmp5*lc2 + _tmp24 + _tmp41*_tmp5*l
    _tmp43 = _tmp22*_tmp6*lc2
    _tmp44 = r*theta_r_dot
    _tmp45 = 2*_tmp19*_tmp20*_tmp28
    _tmp46 = _tmp8*th1_dot
    _tmp47 = (1/2)*_tmp4
    _out = [r*(-_tmp10*_tmp11*_tmp17*theta_l_dot + _tmp12*_tmp13 + _tmp12*_tmp15 + _tmp12*_tmp18 - _tmp26*_tmp30 + _tmp27*_tmp28 + _tmp32*_tmp36*theta_l_dot + _tmp33*_tmp35 + _tmp33*_tmp37), r*(-_tmp13*_tmp39 - _tmp15*_tmp39 - _tmp18*_tmp39 + _tmp19*_tmp20*_tmp25*theta_l_dot*theta_r_dot - _tmp27*_tmp40 - _tmp35*_tmp42 - _tmp37*_tmp42 + _tmp38*_tmp4*lc2*m2*r*th2_dot*theta_l_dot + _tmp4*_tmp42*r*th1_dot*theta_l_dot), -2*_tmp13*_tmp43 - _tmp14*_tmp43 + (1/2)*_tmp19*_tmp29*_tmp4*_tmp42 + (1/2)*_tmp19*_tmp33*_tmp4*_tmp40 + 2*_tmp4*_tmp6*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp43*_tmp44*_tmp5*th2_dot - _tmp45*l*(_tmp11*_tmp2 + _tmp41), _tmp11*(_tmp10*_tmp19*_tmp40*_tmp47 + _tmp30*_tmp38*_tmp47 + _tmp34*_tmp7 + _tmp44*_tmp46 - _tmp45*(_tmp3 + _tmp7) - _tmp46*r*theta_l_dot), ]
    return _out


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 4).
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
    _, _, _, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (48)
    _tmp0 = th1 + th2
    _tmp1 = np.cos(_tmp0)
    _tmp2 = np.sin(_tmp0)
    _tmp3 = _tmp2*l
    _tmp4 = 1/b
    _tmp5 = 2*_tmp4
    _tmp6 = np.sin(th2)
    _tmp7 = _tmp6*l1
    _tmp8 = _tmp5*_tmp7
    _tmp9 = _tmp3*_tmp5 + _tmp8
    _tmp10 = -_tmp1 + _tmp9
    _tmp11 = lc2*m2
    _tmp12 = _tmp10*_tmp11
    _tmp13 = th1_dot*th2_dot
    _tmp14 = th2_dot**2
    _tmp15 = (1/2)*_tmp14
    _tmp16 = _tmp4*r
    _tmp17 = _tmp16*th2_dot
    _tmp18 = _tmp17*theta_r_dot
    _tmp19 = r**2
    _tmp20 = 1/b**2
    _tmp21 = l*m2
    _tmp22 = l1*m2
    _tmp23 = _tmp22 + lc1*m1
    _tmp24 = _tmp1*_tmp11 + _tmp23*np.cos(th1)
    _tmp25 = _tmp21 + _tmp24 + d0*m0 + l*m1
    _tmp26 = _tmp20*_tmp25
    _tmp27 = _tmp19*_tmp26
    _tmp28 = theta_l_dot*theta_r_dot
    _tmp29 = theta_r_dot**2
    _tmp30 = _tmp19*_tmp29
    _tmp31 = np.sin(th1)
    _tmp32 = -2*_tmp2*_tmp4*l*lc2*m2 - 2*_tmp23*_tmp31*_tmp4*l + _tmp24
    _tmp33 = -_tmp32
    _tmp34 = th1_dot**2
    _tmp35 = (1/2)*_tmp34
    _tmp36 = _tmp16*th1_dot
    _tmp37 = _tmp36*theta_r_dot
    _tmp38 = _tmp1 + _tmp9
    _tmp39 = _tmp11*_tmp38
    _tmp40 = theta_l_dot**2
    _tmp41 = _tmp23*_tmp31
    _tmp42 = _tmp2*_tmp21*_tmp5*lc2 + _tmp24 + _tmp41*_tmp5*l
    _tmp43 = _tmp22*_tmp6*lc2
    _tmp44 = r*theta_r_dot
    _tmp45 = 2*_tmp19*_tmp20*_tmp28
    _tmp46 = _tmp8*th1_dot
    _tmp47 = (1/2)*_tmp4
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = r*(-_tmp10*_tmp11*_tmp17*theta_l_dot + _tmp12*_tmp13 + _tmp12*_tmp15 + _tmp12*_tmp18 - _tmp26*_tmp30 + _tmp27*_tmp28 + _tmp32*_tmp36*theta_l_dot + _tmp33*_tmp35 + _tmp33*_tmp37)
    _out[..., 1] = r*(-_tmp13*_tmp39 - _tmp15*_tmp39 - _tmp18*_tmp39 + _tmp19*_tmp20*_tmp25*theta_l_dot*theta_r_dot - _tmp27*_tmp40 - _tmp35*_tmp42 - _tmp37*_tmp42 + _tmp38*_tmp4*lc2*m2*r*th2_dot*theta_l_dot + _tmp4*_tmp42*r*th1_dot*theta_l_dot)
    _out[..., 2] = -2*_tmp13*_tmp43 - _tmp14*_tmp43 + (1/2)*_tmp19*_tmp29*_tmp4*_tmp42 + (1/2)*_tmp19*_tmp33*_tmp4*_tmp40 + 2*_tmp4*_tmp6*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp43*_tmp44*_tmp5*th2_dot - _tmp45*l*(_tmp11*_tmp2 + _tmp41)
    _out[..., 3] = _tmp11*(_tmp10*_tmp19*_tmp40*_tmp47 + _tmp30*_tmp38*_tmp47 + _tmp34*_tmp7 + _tmp44*_tmp46 - _tmp45*(_tmp3 + _tmp7) - _tmp46*r*theta_l_dot)
    # Total ops: 176
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = lc2**2*m2
    _tmp1 = J2 + _tmp0
    _tmp2 = l1*m2
    _tmp3 = _tmp2*lc2*math.cos(th2)
    _tmp4 = lc1**2*m1
    _tmp5 = l1**2*m2
    _tmp6 = J1 + _tmp1 + _tmp4 + _tmp5
    _tmp7 = 1/b
    _tmp8 = 2*_tmp7
    _tmp9 = _tmp1*_tmp8 + _tmp3*_tmp8
    _tmp10 = th1 + th2
    _tmp11 = lc2*m2
    _tmp12 = _tmp11*l*math.cos(_tmp10)
    _tmp13 = _tmp12*_tmp8
    _tmp14 = _tmp11*math.sin(_tmp10)
    _tmp15 = _tmp13 + _tmp14
    _tmp16 = (1/2)*r
    _tmp17 = _tmp16*theta_l_dot
    _tmp18 = _tmp13 - _tmp14
    _tmp19 = _tmp16*theta_r_dot
    _tmp20 = _tmp2 + lc1*m1
    _tmp21 = _tmp20*math.sin(th1)
    _tmp22 = _tmp20*l*math.cos(th1)
    _tmp23 = 4*_tmp7
    _tmp24 = _tmp22*_tmp8 + _tmp23*_tmp3 + _tmp6*_tmp8
    _tmp25 = r**2
    _tmp26 = 1/b**2
    _tmp27 = 4*_tmp26
    _tmp28 = _tmp27*l**2
    _tmp29 = 8*_tmp26
    _tmp30 = J0*_tmp27 + J1*_tmp27 + J2*_tmp27 + _tmp0*_tmp27 + _tmp12*_tmp29 + _tmp22*_tmp29 + _tmp27*_tmp4 + _tmp27*_tmp5 + _tmp27*d0**2*m0 + _tmp28*m1 + _tmp28*m2 + _tmp29*_tmp3
    _tmp31 = _tmp21*_tmp23
    _tmp32 = _tmp14*_tmp23
    _tmp33 = _tmp30 + m0 + m1 + m2
    _tmp34 = (1/8)*_tmp25
    _out = [(1/2)*_tmp1*th2_dot**2 - _tmp17*th1_dot*(_tmp15 + _tmp21 + _tmp24) - _tmp17*th2_dot*(_tmp15 + _tmp9) + _tmp19*th1_dot*(_tmp18 - _tmp21 + _tmp24) + _tmp19*th2_dot*(_tmp18 + _tmp9) + (1/4)*_tmp25*theta_l_dot*theta_r_dot*(-_tmp30 + m0 + m1 + m2) + _tmp34*theta_l_dot**2*(_tmp31 + _tmp32 + _tmp33) + _tmp34*theta_r_dot**2*(-_tmp31 - _tmp32 + _tmp33) + (1/2)*th1_dot**2*(2*_tmp3 + _tmp6) + th1_dot*th2_dot*(_tmp1 + _tmp3), ]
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
    _, _, _, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (35)
    _tmp0 = lc2**2*m2
    _tmp1 = J2 + _tmp0
    _tmp2 = l1*m2
    _tmp3 = _tmp2*lc2*np.cos(th2)
    _tmp4 = lc1**2*m1
    _tmp5 = l1**2*m2
    _tmp6 = J1 + _tmp1 + _tmp4 + _tmp5
    _tmp7 = 1/b
    _tmp8 = 2*_tmp7
    _tmp9 = _tmp1*_tmp8 + _tmp3*_tmp8
    _tmp10 = th1 + th2
    _tmp11 = lc2*m2
    _tmp12 = _tmp11*l*np.cos(_tmp10)
    _tmp13 = _tmp12*_tmp8
    _tmp14 = _tmp11*np.sin(_tmp10)
    _tmp15 = _tmp13 + _tmp14
    _tmp16 = (1/2)*r
    _tmp17 = _tmp16*theta_l_dot
    _tmp18 = _tmp13 - _tmp14
    _tmp19 = _tmp16*theta_r_dot
    _tmp20 = _tmp2 + lc1*m1
    _tmp21 = _tmp20*np.sin(th1)
    _tmp22 = _tmp20*l*np.cos(th1)
    _tmp23 = 4*_tmp7
    _tmp24 = _tmp22*_tmp8 + _tmp23*_tmp3 + _tmp6*_tmp8
    _tmp25 = r**2
    _tmp26 = 1/b**2
    _tmp27 = 4*_tmp26
    _tmp28 = _tmp27*l**2
    _tmp29 = 8*_tmp26
    _tmp30 = J0*_tmp27 + J1*_tmp27 + J2*_tmp27 + _tmp0*_tmp27 + _tmp12*_tmp29 + _tmp22*_tmp29 + _tmp27*_tmp4 + _tmp27*_tmp5 + _tmp27*d0**2*m0 + _tmp28*m1 + _tmp28*m2 + _tmp29*_tmp3
    _tmp31 = _tmp21*_tmp23
    _tmp32 = _tmp14*_tmp23
    _tmp33 = _tmp30 + m0 + m1 + m2
    _tmp34 = (1/8)*_tmp25
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*_tmp1*th2_dot**2 - _tmp17*th1_dot*(_tmp15 + _tmp21 + _tmp24) - _tmp17*th2_dot*(_tmp15 + _tmp9) + _tmp19*th1_dot*(_tmp18 - _tmp21 + _tmp24) + _tmp19*th2_dot*(_tmp18 + _tmp9) + (1/4)*_tmp25*theta_l_dot*theta_r_dot*(-_tmp30 + m0 + m1 + m2) + _tmp34*theta_l_dot**2*(_tmp31 + _tmp32 + _tmp33) + _tmp34*theta_r_dot**2*(-_tmp31 - _tmp32 + _tmp33) + (1/2)*th1_dot**2*(2*_tmp3 + _tmp6) + th1_dot*th2_dot*(_tmp1 + _tmp3)
    # Total ops: 134
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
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
    _tmp12 = l1*m2
    _tmp13 = _tmp12 + lc1*m1
    _tmp14 = _tmp11*_tmp13
    _tmp15 = r**2
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp14*_tmp16
    _tmp18 = th1 + th2
    _tmp19 = math.sin(_tmp18)
    _tmp20 = lc2*m2
    _tmp21 = _tmp19*_tmp20
    _tmp22 = _tmp16*_tmp21
    _tmp23 = 1/b**2
    _tmp24 = _tmp23*l**2
    _tmp25 = lc1**2*m1
    _tmp26 = l1**2*m2
    _tmp27 = lc2**2*m2
    _tmp28 = J0*_tmp23 + J1*_tmp23 + J2*_tmp23 + _tmp23*_tmp25 + _tmp23*_tmp26 + _tmp23*_tmp27 + _tmp23*d0**2*m0 + _tmp24*m1 + _tmp24*m2
    _tmp29 = _tmp13*math.cos(th1)
    _tmp30 = _tmp15*_tmp23
    _tmp31 = 2*_tmp30
    _tmp32 = _tmp31*l
    _tmp33 = math.cos(_tmp18)
    _tmp34 = l*m2
    _tmp35 = _tmp34*lc2
    _tmp36 = _tmp33*_tmp35
    _tmp37 = _tmp12*lc2
    _tmp38 = _tmp37*math.cos(th2)
    _tmp39 = 2*_tmp38
    _tmp40 = _tmp29*_tmp32 + _tmp30*_tmp39 + _tmp31*_tmp36
    _tmp41 = _tmp15*(_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp40
    _tmp42 = _tmp15*(-_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp40
    _tmp43 = _tmp1*_tmp14
    _tmp44 = _tmp1*_tmp21
    _tmp45 = _tmp36*_tmp5
    _tmp46 = _tmp44 + _tmp45
    _tmp47 = J2 + _tmp27
    _tmp48 = J1 + _tmp25 + _tmp26 + _tmp47
    _tmp49 = _tmp29*_tmp6 + _tmp39*_tmp5 + _tmp48*_tmp5
    _tmp50 = -_tmp43 - _tmp46 - _tmp49
    _tmp51 = _tmp38*_tmp5 + _tmp47*_tmp5
    _tmp52 = -_tmp46 - _tmp51
    _tmp53 = -_tmp44 + _tmp45
    _tmp54 = -_tmp43 + _tmp49 + _tmp53
    _tmp55 = _tmp51 + _tmp53
    _tmp56 = _tmp38 + _tmp47
    _tmp57 = _tmp19*l
    _tmp58 = 2*_tmp4
    _tmp59 = math.sin(th2)
    _tmp60 = _tmp59*l1
    _tmp61 = _tmp57*_tmp58 + _tmp58*_tmp60
    _tmp62 = -_tmp33 + _tmp61
    _tmp63 = _tmp20*_tmp62
    _tmp64 = th1_dot*th2_dot
    _tmp65 = th2_dot**2
    _tmp66 = (1/2)*_tmp65
    _tmp67 = _tmp5*theta_r_dot
    _tmp68 = _tmp67*th2_dot
    _tmp69 = _tmp20*_tmp33 + _tmp29
    _tmp70 = _tmp34 + _tmp69 + d0*m0 + l*m1
    _tmp71 = _tmp30*_tmp70
    _tmp72 = theta_l_dot*theta_r_dot
    _tmp73 = theta_r_dot**2
    _tmp74 = -2*_tmp11*_tmp13*_tmp4*l - 2*_tmp19*_tmp4*l*lc2*m2 + _tmp69
    _tmp75 = -_tmp74
    _tmp76 = th1_dot**2
    _tmp77 = (1/2)*_tmp76
    _tmp78 = _tmp10*th1_dot
    _tmp79 = _tmp67*th1_dot
    _tmp80 = _tmp33 + _tmp61
    _tmp81 = _tmp20*_tmp80
    _tmp82 = theta_l_dot**2
    _tmp83 = _tmp14*_tmp58*l + _tmp19*_tmp35*_tmp58 + _tmp69
    _tmp84 = _tmp37*_tmp59
    _tmp85 = 2*_tmp84
    _tmp86 = 2*_tmp60
    _tmp87 = (1/2)*_tmp16
    _qdot = [theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7), theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9), -_tmp10 + _tmp4*r*theta_r_dot, th1_dot, th2_dot, ]
    _Mr = [[_tmp17 + _tmp22 + _tmp41, _tmp42, _tmp50, _tmp52, ], [_tmp42, -_tmp17 - _tmp22 + _tmp41, _tmp54, _tmp55, ], [_tmp50, _tmp54, _tmp39 + _tmp48, _tmp56, ], [_tmp52, _tmp55, _tmp56, _tmp47, ], ]
    _Vr = [r*(-_tmp10*_tmp20*_tmp62*th2_dot + _tmp63*_tmp64 + _tmp63*_tmp66 + _tmp63*_tmp68 + _tmp71*_tmp72 - _tmp71*_tmp73 + _tmp74*_tmp78 + _tmp75*_tmp77 + _tmp75*_tmp79), r*(_tmp15*_tmp23*_tmp70*theta_l_dot*theta_r_dot + _tmp4*_tmp80*lc2*m2*r*th2_dot*theta_l_dot + _tmp4*_tmp83*r*th1_dot*theta_l_dot - _tmp64*_tmp81 - _tmp66*_tmp81 - _tmp68*_tmp81 - _tmp71*_tmp82 - _tmp77*_tmp83 - _tmp79*_tmp83), (1/2)*_tmp15*_tmp4*_tmp73*_tmp83 + (1/2)*_tmp15*_tmp4*_tmp75*_tmp82 - _tmp32*_tmp72*(_tmp14 + _tmp21) + 2*_tmp4*_tmp59*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp64*_tmp85 - _tmp65*_tmp84 - _tmp68*_tmp85, _tmp20*(-_tmp31*_tmp72*(_tmp57 + _tmp60) + _tmp60*_tmp76 + _tmp62*_tmp82*_tmp87 + _tmp73*_tmp80*_tmp87 - _tmp78*_tmp86 + _tmp79*_tmp86), ]
    _rhs = _sub(_tau, _Vr)
    _a0_0 = _Mr[0][0]
    _a0_1 = _Mr[0][1]
    _a0_2 = _Mr[0][2]
    _a0_3 = _Mr[0][3]
    _b0_0 = _rhs[0]
    _a1_0 = _Mr[1][0]
    _a1_1 = _Mr[1][1]
    _a1_2 = _Mr[1][2]
    _a1_3 = _Mr[1][3]
    _b1_0 = _rhs[1]
    _a2_0 = _Mr[2][0]
    _a2_1 = _Mr[2][1]
    _a2_2 = _Mr[2][2]
    _a2_3 = _Mr[2][3]
    _b2_0 = _rhs[2]
    _a3_0 = _Mr[3][0]
    _a3_1 = _Mr[3][1]
    _a3_2 = _Mr[3][2]
    _a3_3 = _Mr[3][3]
    _b3_0 = _rhs[3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _etad = [_inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19)), _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19)), _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25)), _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25)), ]
    _out = _qdot + _etad
    return _out


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 9).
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
    _, _, phi, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (88)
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
    _tmp12 = l1*m2
    _tmp13 = _tmp12 + lc1*m1
    _tmp14 = _tmp11*_tmp13
    _tmp15 = r**2
    _tmp16 = _tmp15*_tmp4
    _tmp17 = _tmp14*_tmp16
    _tmp18 = th1 + th2
    _tmp19 = np.sin(_tmp18)
    _tmp20 = lc2*m2
    _tmp21 = _tmp19*_tmp20
    _tmp22 = _tmp16*_tmp21
    _tmp23 = 1/b**2
    _tmp24 = _tmp23*l**2
    _tmp25 = lc1**2*m1
    _tmp26 = l1**2*m2
    _tmp27 = lc2**2*m2
    _tmp28 = J0*_tmp23 + J1*_tmp23 + J2*_tmp23 + _tmp23*_tmp25 + _tmp23*_tmp26 + _tmp23*_tmp27 + _tmp23*d0**2*m0 + _tmp24*m1 + _tmp24*m2
    _tmp29 = _tmp13*np.cos(th1)
    _tmp30 = _tmp15*_tmp23
    _tmp31 = 2*_tmp30
    _tmp32 = _tmp31*l
    _tmp33 = np.cos(_tmp18)
    _tmp34 = l*m2
    _tmp35 = _tmp34*lc2
    _tmp36 = _tmp33*_tmp35
    _tmp37 = _tmp12*lc2
    _tmp38 = _tmp37*np.cos(th2)
    _tmp39 = 2*_tmp38
    _tmp40 = _tmp29*_tmp32 + _tmp30*_tmp39 + _tmp31*_tmp36
    _tmp41 = _tmp15*(_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp40
    _tmp42 = _tmp15*(-_tmp28 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp40
    _tmp43 = _tmp1*_tmp14
    _tmp44 = _tmp1*_tmp21
    _tmp45 = _tmp36*_tmp5
    _tmp46 = _tmp44 + _tmp45
    _tmp47 = J2 + _tmp27
    _tmp48 = J1 + _tmp25 + _tmp26 + _tmp47
    _tmp49 = _tmp29*_tmp6 + _tmp39*_tmp5 + _tmp48*_tmp5
    _tmp50 = -_tmp43 - _tmp46 - _tmp49
    _tmp51 = _tmp38*_tmp5 + _tmp47*_tmp5
    _tmp52 = -_tmp46 - _tmp51
    _tmp53 = -_tmp44 + _tmp45
    _tmp54 = -_tmp43 + _tmp49 + _tmp53
    _tmp55 = _tmp51 + _tmp53
    _tmp56 = _tmp38 + _tmp47
    _tmp57 = _tmp19*l
    _tmp58 = 2*_tmp4
    _tmp59 = np.sin(th2)
    _tmp60 = _tmp59*l1
    _tmp61 = _tmp57*_tmp58 + _tmp58*_tmp60
    _tmp62 = -_tmp33 + _tmp61
    _tmp63 = _tmp20*_tmp62
    _tmp64 = th1_dot*th2_dot
    _tmp65 = th2_dot**2
    _tmp66 = (1/2)*_tmp65
    _tmp67 = _tmp5*theta_r_dot
    _tmp68 = _tmp67*th2_dot
    _tmp69 = _tmp20*_tmp33 + _tmp29
    _tmp70 = _tmp34 + _tmp69 + d0*m0 + l*m1
    _tmp71 = _tmp30*_tmp70
    _tmp72 = theta_l_dot*theta_r_dot
    _tmp73 = theta_r_dot**2
    _tmp74 = -2*_tmp11*_tmp13*_tmp4*l - 2*_tmp19*_tmp4*l*lc2*m2 + _tmp69
    _tmp75 = -_tmp74
    _tmp76 = th1_dot**2
    _tmp77 = (1/2)*_tmp76
    _tmp78 = _tmp10*th1_dot
    _tmp79 = _tmp67*th1_dot
    _tmp80 = _tmp33 + _tmp61
    _tmp81 = _tmp20*_tmp80
    _tmp82 = theta_l_dot**2
    _tmp83 = _tmp14*_tmp58*l + _tmp19*_tmp35*_tmp58 + _tmp69
    _tmp84 = _tmp37*_tmp59
    _tmp85 = 2*_tmp84
    _tmp86 = 2*_tmp60
    _tmp87 = (1/2)*_tmp16
    # Outputs
    _qdot = np.zeros(_batch + (5,))
    _qdot[..., 0] = theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7)
    _qdot[..., 1] = theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9)
    _qdot[..., 2] = -_tmp10 + _tmp4*r*theta_r_dot
    _qdot[..., 3] = th1_dot
    _qdot[..., 4] = th2_dot
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp17 + _tmp22 + _tmp41
    _Mr[..., 0, 1] = _tmp42
    _Mr[..., 0, 2] = _tmp50
    _Mr[..., 0, 3] = _tmp52
    _Mr[..., 1, 0] = _tmp42
    _Mr[..., 1, 1] = -_tmp17 - _tmp22 + _tmp41
    _Mr[..., 1, 2] = _tmp54
    _Mr[..., 1, 3] = _tmp55
    _Mr[..., 2, 0] = _tmp50
    _Mr[..., 2, 1] = _tmp54
    _Mr[..., 2, 2] = _tmp39 + _tmp48
    _Mr[..., 2, 3] = _tmp56
    _Mr[..., 3, 0] = _tmp52
    _Mr[..., 3, 1] = _tmp55
    _Mr[..., 3, 2] = _tmp56
    _Mr[..., 3, 3] = _tmp47
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = r*(-_tmp10*_tmp20*_tmp62*th2_dot + _tmp63*_tmp64 + _tmp63*_tmp66 + _tmp63*_tmp68 + _tmp71*_tmp72 - _tmp71*_tmp73 + _tmp74*_tmp78 + _tmp75*_tmp77 + _tmp75*_tmp79)
    _Vr[..., 1] = r*(_tmp15*_tmp23*_tmp70*theta_l_dot*theta_r_dot + _tmp4*_tmp80*lc2*m2*r*th2_dot*theta_l_dot + _tmp4*_tmp83*r*th1_dot*theta_l_dot - _tmp64*_tmp81 - _tmp66*_tmp81 - _tmp68*_tmp81 - _tmp71*_tmp82 - _tmp77*_tmp83 - _tmp79*_tmp83)
    _Vr[..., 2] = (1/2)*_tmp15*_tmp4*_tmp73*_tmp83 + (1/2)*_tmp15*_tmp4*_tmp75*_tmp82 - _tmp32*_tmp72*(_tmp14 + _tmp21) + 2*_tmp4*_tmp59*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp64*_tmp85 - _tmp65*_tmp84 - _tmp68*_tmp85
    _Vr[..., 3] = _tmp20*(-_tmp31*_tmp72*(_tmp57 + _tmp60) + _tmp60*_tmp76 + _tmp62*_tmp82*_tmp87 + _tmp73*_tmp80*_tmp87 - _tmp78*_tmp86 + _tmp79*_tmp86)
    _rhs = _tau - _Vr
    # _etad = _Mr^-1 _rhs (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_Mr.reshape(_batch + (16,)))
    _b0_0, _b1_0, _b2_0, _b3_0, = _split(_rhs.reshape(_batch + (4,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _etad = np.zeros(_batch + (4,))
    _etad[..., 0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19))
    _etad[..., 1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19))
    _etad[..., 2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25))
    _etad[..., 3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25))
    _out = np.concatenate([_qdot, _etad], axis=-1)
    # Total ops: 277
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _p
    _tmp0 = math.sin(th1)
    _tmp1 = l1*m2
    _tmp2 = _tmp1 + lc1*m1
    _tmp3 = _tmp0*_tmp2
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = th1 + th2
    _tmp9 = math.sin(_tmp8)
    _tmp10 = lc2*m2
    _tmp11 = _tmp10*_tmp9
    _tmp12 = _tmp11*_tmp6
    _tmp13 = 1/b**2
    _tmp14 = _tmp13*l**2
    _tmp15 = lc1**2*m1
    _tmp16 = l1**2*m2
    _tmp17 = lc2**2*m2
    _tmp18 = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp13*_tmp15 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*d0**2*m0 + _tmp14*m1 + _tmp14*m2
    _tmp19 = _tmp2*math.cos(th1)
    _tmp20 = _tmp19*l
    _tmp21 = _tmp13*_tmp4
    _tmp22 = 2*_tmp21
    _tmp23 = math.cos(_tmp8)
    _tmp24 = l*m2
    _tmp25 = _tmp24*lc2
    _tmp26 = _tmp23*_tmp25
    _tmp27 = _tmp1*lc2
    _tmp28 = _tmp27*math.cos(th2)
    _tmp29 = 2*_tmp28
    _tmp30 = _tmp20*_tmp22 + _tmp21*_tmp29 + _tmp22*_tmp26
    _tmp31 = _tmp30 + _tmp4*(_tmp18 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp32 = -_tmp30 + _tmp4*(-_tmp18 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp33 = (1/2)*r
    _tmp34 = _tmp3*_tmp33
    _tmp35 = _tmp11*_tmp33
    _tmp36 = _tmp5*r
    _tmp37 = _tmp26*_tmp36
    _tmp38 = _tmp35 + _tmp37
    _tmp39 = J2 + _tmp17
    _tmp40 = J1 + _tmp15 + _tmp16 + _tmp39
    _tmp41 = _tmp20*_tmp36 + _tmp29*_tmp36 + _tmp36*_tmp40
    _tmp42 = -_tmp34 - _tmp38 - _tmp41
    _tmp43 = _tmp28*_tmp36 + _tmp36*_tmp39
    _tmp44 = -_tmp38 - _tmp43
    _tmp45 = -_tmp35 + _tmp37
    _tmp46 = -_tmp34 + _tmp41 + _tmp45
    _tmp47 = _tmp43 + _tmp45
    _tmp48 = _tmp28 + _tmp39
    _tmp49 = _tmp9*l
    _tmp50 = 2*_tmp5
    _tmp51 = math.sin(th2)
    _tmp52 = _tmp51*l1
    _tmp53 = _tmp49*_tmp50 + _tmp50*_tmp52
    _tmp54 = -_tmp23 + _tmp53
    _tmp55 = _tmp10*_tmp54
    _tmp56 = th1_dot*th2_dot
    _tmp57 = th2_dot**2
    _tmp58 = (1/2)*_tmp57
    _tmp59 = _tmp36*th2_dot
    _tmp60 = _tmp59*theta_r_dot
    _tmp61 = _tmp10*_tmp23 + _tmp19
    _tmp62 = _tmp24 + _tmp61 + d0*m0 + l*m1
    _tmp63 = _tmp21*_tmp62
    _tmp64 = theta_l_dot*theta_r_dot
    _tmp65 = theta_r_dot**2
    _tmp66 = -2*_tmp0*_tmp2*_tmp5*l - 2*_tmp5*_tmp9*l*lc2*m2 + _tmp61
    _tmp67 = -_tmp66
    _tmp68 = th1_dot**2
    _tmp69 = (1/2)*_tmp68
    _tmp70 = _tmp36*th1_dot
    _tmp71 = _tmp70*theta_l_dot
    _tmp72 = _tmp70*theta_r_dot
    _tmp73 = _tmp23 + _tmp53
    _tmp74 = _tmp10*_tmp73
    _tmp75 = theta_l_dot**2
    _tmp76 = _tmp25*_tmp50*_tmp9 + _tmp3*_tmp50*l + _tmp61
    _tmp77 = _tmp27*_tmp51
    _tmp78 = 2*_tmp77
    _tmp79 = _tmp22*_tmp64
    _tmp80 = 2*_tmp52
    _tmp81 = (1/2)*_tmp6
    _Mr = [[_tmp12 + _tmp31 + _tmp7, _tmp32, _tmp42, _tmp44, ], [_tmp32, -_tmp12 + _tmp31 - _tmp7, _tmp46, _tmp47, ], [_tmp42, _tmp46, _tmp29 + _tmp40, _tmp48, ], [_tmp44, _tmp47, _tmp48, _tmp39, ], ]
    _Vr = [r*(-_tmp10*_tmp54*_tmp59*theta_l_dot + _tmp55*_tmp56 + _tmp55*_tmp58 + _tmp55*_tmp60 + _tmp63*_tmp64 - _tmp63*_tmp65 + _tmp66*_tmp71 + _tmp67*_tmp69 + _tmp67*_tmp72), r*(_tmp13*_tmp4*_tmp62*theta_l_dot*theta_r_dot + _tmp5*_tmp73*lc2*m2*r*th2_dot*theta_l_dot + _tmp5*_tmp76*r*th1_dot*theta_l_dot - _tmp56*_tmp74 - _tmp58*_tmp74 - _tmp60*_tmp74 - _tmp63*_tmp75 - _tmp69*_tmp76 - _tmp72*_tmp76), (1/2)*_tmp4*_tmp5*_tmp65*_tmp76 + (1/2)*_tmp4*_tmp5*_tmp67*_tmp75 + 2*_tmp5*_tmp51*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp56*_tmp78 - _tmp57*_tmp77 - _tmp60*_tmp78 - _tmp79*l*(_tmp11 + _tmp3), _tmp10*(_tmp52*_tmp68 + _tmp54*_tmp75*_tmp81 + _tmp65*_tmp73*_tmp81 - _tmp71*_tmp80 + _tmp72*_tmp80 - _tmp79*(_tmp49 + _tmp52)), ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 4).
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
    _, _, _, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (82)
    _tmp0 = np.sin(th1)
    _tmp1 = l1*m2
    _tmp2 = _tmp1 + lc1*m1
    _tmp3 = _tmp0*_tmp2
    _tmp4 = r**2
    _tmp5 = 1/b
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = th1 + th2
    _tmp9 = np.sin(_tmp8)
    _tmp10 = lc2*m2
    _tmp11 = _tmp10*_tmp9
    _tmp12 = _tmp11*_tmp6
    _tmp13 = 1/b**2
    _tmp14 = _tmp13*l**2
    _tmp15 = lc1**2*m1
    _tmp16 = l1**2*m2
    _tmp17 = lc2**2*m2
    _tmp18 = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp13*_tmp15 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*d0**2*m0 + _tmp14*m1 + _tmp14*m2
    _tmp19 = _tmp2*np.cos(th1)
    _tmp20 = _tmp19*l
    _tmp21 = _tmp13*_tmp4
    _tmp22 = 2*_tmp21
    _tmp23 = np.cos(_tmp8)
    _tmp24 = l*m2
    _tmp25 = _tmp24*lc2
    _tmp26 = _tmp23*_tmp25
    _tmp27 = _tmp1*lc2
    _tmp28 = _tmp27*np.cos(th2)
    _tmp29 = 2*_tmp28
    _tmp30 = _tmp20*_tmp22 + _tmp21*_tmp29 + _tmp22*_tmp26
    _tmp31 = _tmp30 + _tmp4*(_tmp18 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp32 = -_tmp30 + _tmp4*(-_tmp18 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2)
    _tmp33 = (1/2)*r
    _tmp34 = _tmp3*_tmp33
    _tmp35 = _tmp11*_tmp33
    _tmp36 = _tmp5*r
    _tmp37 = _tmp26*_tmp36
    _tmp38 = _tmp35 + _tmp37
    _tmp39 = J2 + _tmp17
    _tmp40 = J1 + _tmp15 + _tmp16 + _tmp39
    _tmp41 = _tmp20*_tmp36 + _tmp29*_tmp36 + _tmp36*_tmp40
    _tmp42 = -_tmp34 - _tmp38 - _tmp41
    _tmp43 = _tmp28*_tmp36 + _tmp36*_tmp39
    _tmp44 = -_tmp38 - _tmp43
    _tmp45 = -_tmp35 + _tmp37
    _tmp46 = -_tmp34 + _tmp41 + _tmp45
    _tmp47 = _tmp43 + _tmp45
    _tmp48 = _tmp28 + _tmp39
    _tmp49 = _tmp9*l
    _tmp50 = 2*_tmp5
    _tmp51 = np.sin(th2)
    _tmp52 = _tmp51*l1
    _tmp53 = _tmp49*_tmp50 + _tmp50*_tmp52
    _tmp54 = -_tmp23 + _tmp53
    _tmp55 = _tmp10*_tmp54
    _tmp56 = th1_dot*th2_dot
    _tmp57 = th2_dot**2
    _tmp58 = (1/2)*_tmp57
    _tmp59 = _tmp36*th2_dot
    _tmp60 = _tmp59*theta_r_dot
    _tmp61 = _tmp10*_tmp23 + _tmp19
    _tmp62 = _tmp24 + _tmp61 + d0*m0 + l*m1
    _tmp63 = _tmp21*_tmp62
    _tmp64 = theta_l_dot*theta_r_dot
    _tmp65 = theta_r_dot**2
    _tmp66 = -2*_tmp0*_tmp2*_tmp5*l - 2*_tmp5*_tmp9*l*lc2*m2 + _tmp61
    _tmp67 = -_tmp66
    _tmp68 = th1_dot**2
    _tmp69 = (1/2)*_tmp68
    _tmp70 = _tmp36*th1_dot
    _tmp71 = _tmp70*theta_l_dot
    _tmp72 = _tmp70*theta_r_dot
    _tmp73 = _tmp23 + _tmp53
    _tmp74 = _tmp10*_tmp73
    _tmp75 = theta_l_dot**2
    _tmp76 = _tmp25*_tmp50*_tmp9 + _tmp3*_tmp50*l + _tmp61
    _tmp77 = _tmp27*_tmp51
    _tmp78 = 2*_tmp77
    _tmp79 = _tmp22*_tmp64
    _tmp80 = 2*_tmp52
    _tmp81 = (1/2)*_tmp6
    # Outputs
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp12 + _tmp31 + _tmp7
    _Mr[..., 0, 1] = _tmp32
    _Mr[..., 0, 2] = _tmp42
    _Mr[..., 0, 3] = _tmp44
    _Mr[..., 1, 0] = _tmp32
    _Mr[..., 1, 1] = -_tmp12 + _tmp31 - _tmp7
    _Mr[..., 1, 2] = _tmp46
    _Mr[..., 1, 3] = _tmp47
    _Mr[..., 2, 0] = _tmp42
    _Mr[..., 2, 1] = _tmp46
    _Mr[..., 2, 2] = _tmp29 + _tmp40
    _Mr[..., 2, 3] = _tmp48
    _Mr[..., 3, 0] = _tmp44
    _Mr[..., 3, 1] = _tmp47
    _Mr[..., 3, 2] = _tmp48
    _Mr[..., 3, 3] = _tmp39
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = r*(-_tmp10*_tmp54*_tmp59*theta_l_dot + _tmp55*_tmp56 + _tmp55*_tmp58 + _tmp55*_tmp60 + _tmp63*_tmp64 - _tmp63*_tmp65 + _tmp66*_tmp71 + _tmp67*_tmp69 + _tmp67*_tmp72)
    _Vr[..., 1] = r*(_tmp13*_tmp4*_tmp62*theta_l_dot*theta_r_dot + _tmp5*_tmp73*lc2*m2*r*th2_dot*theta_l_dot + _tmp5*_tmp76*r*th1_dot*theta_l_dot - _tmp56*_tmp74 - _tmp58*_tmp74 - _tmp60*_tmp74 - _tmp63*_tmp75 - _tmp69*_tmp76 - _tmp72*_tmp76)
    _Vr[..., 2] = (1/2)*_tmp4*_tmp5*_tmp65*_tmp76 + (1/2)*_tmp4*_tmp5*_tmp67*_tmp75 + 2*_tmp5*_tmp51*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp56*_tmp78 - _tmp57*_tmp77 - _tmp60*_tmp78 - _tmp79*l*(_tmp11 + _tmp3)
    _Vr[..., 3] = _tmp10*(_tmp52*_tmp68 + _tmp54*_tmp75*_tmp81 + _tmp65*_tmp73*_tmp81 - _tmp71*_tmp80 + _tmp72*_tmp80 - _tmp79*(_tmp49 + _tmp52))
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 257
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, d0, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = _tmp0*l
    _tmp2 = _tmp1 - x_F
    _tmp3 = math.sin(phi)
    _tmp4 = _tmp3*l
    _tmp5 = _tmp4 - y_F
    _tmp6 = -d0 + l
    _tmp7 = phi + th1
    _tmp8 = l1*math.cos(_tmp7) + x_F
    _tmp9 = l1*math.sin(_tmp7) + y_F
    _tmp10 = _tmp7 + th2
    _tmp11 = (1/2)*b
    _tmp12 = _tmp11*_tmp3
    _tmp13 = _tmp0*_tmp11
    _out = [phi, l, -_tmp2, -_tmp5, -_tmp0*_tmp6 + x_F, -_tmp3*_tmp6 + y_F, x_F, y_F, _tmp8, _tmp9, _tmp8 + l2*math.cos(_tmp10), _tmp9 + l2*math.sin(_tmp10), (1/2)*r*(theta_l_dot + theta_r_dot), r*(-theta_l_dot + theta_r_dot)/b, r, _tmp11, -_tmp12 - _tmp2, _tmp13 - _tmp4 + y_F, -_tmp1 + _tmp12 + x_F, -_tmp13 - _tmp5, ]
    return _out


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 20).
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
    x_F, y_F, phi, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, _, _, = _split(_eta)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, d0, = _split(_p)
    # Intermediate terms (14)
    _tmp0 = np.cos(phi)
    _tmp1 = _tmp0*l
    _tmp2 = _tmp1 - x_F
    _tmp3 = np.sin(phi)
    _tmp4 = _tmp3*l
    _tmp5 = _tmp4 - y_F
    _tmp6 = -d0 + l
    _tmp7 = phi + th1
    _tmp8 = l1*np.cos(_tmp7) + x_F
    _tmp9 = l1*np.sin(_tmp7) + y_F
    _tmp10 = _tmp7 + th2
    _tmp11 = (1/2)*b
    _tmp12 = _tmp11*_tmp3
    _tmp13 = _tmp0*_tmp11
    # Outputs
    _out = np.zeros(_batch + (20,))
    _out[..., 0] = phi
    _out[..., 1] = l
    _out[..., 2] = -_tmp2
    _out[..., 3] = -_tmp5
    _out[..., 4] = -_tmp0*_tmp6 + x_F
    _out[..., 5] = -_tmp3*_tmp6 + y_F
    _out[..., 6] = x_F
    _out[..., 7] = y_F
    _out[..., 8] = _tmp8
    _out[..., 9] = _tmp9
    _out[..., 10] = _tmp8 + l2*np.cos(_tmp10)
    _out[..., 11] = _tmp9 + l2*np.sin(_tmp10)
    _out[..., 12] = (1/2)*r*(theta_l_dot + theta_r_dot)
    _out[..., 13] = r*(-theta_l_dot + theta_r_dot)/b
    _out[..., 14] = r
    _out[..., 15] = _tmp11
    _out[..., 16] = -_tmp12 - _tmp2
    _out[..., 17] = _tmp13 - _tmp4 + y_F
    _out[..., 18] = -_tmp1 + _tmp12 + x_F
    _out[..., 19] = -_tmp13 - _tmp5
    # Total ops: 44
    return _out


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    x_F, y_F, phi, _, _, = _split(_q)
    theta_l_dot, theta_r_dot, _, _, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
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
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, phi, _, _, = _split(_q)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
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
    _, _, phi, _, _, = _q
    theta_l_dot, theta_r_dot, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, phi, _, _, = _split(_q)
    theta_l_dot, theta_r_dot, _, _, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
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
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l*r**2/b
    # Total ops: 3
    return _out[..., 0]


def _platform_det_factors_single(_q, _eta, _p):
    """platform_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, l, b, r, _, = _split(_p)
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
    _out = [[0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], ]
    return _out


def platform_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (platform) with respect to q.

    Returns shape (..., 3, 5).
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
    _out = np.zeros(_batch + (3, 5))
    # Total ops: 0
    return _out


def _task_output_single(_q, _eta, _p):
    """task_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = l1*math.sin(_tmp0)
    _tmp5 = l2*math.sin(_tmp2)
    _tmp6 = math.cos(phi)
    _tmp7 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp8 = math.sin(phi)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp10 = 1/b
    _tmp11 = _tmp10*r
    _tmp12 = _tmp11*l
    _tmp13 = _tmp12*_tmp8*_tmp9 + _tmp6*_tmp7
    _tmp14 = -_tmp12*_tmp6*_tmp9 + _tmp7*_tmp8
    _tmp15 = -_tmp10*r*theta_l_dot + _tmp11*theta_r_dot + th1_dot
    _tmp16 = _tmp15 + th2_dot
    _out = [x_F, y_F, _tmp1 + _tmp3 + x_F, _tmp4 + _tmp5 + y_F, _tmp13, _tmp14, _tmp13 - _tmp15*_tmp4 - _tmp16*_tmp5, _tmp1*_tmp15 + _tmp14 + _tmp16*_tmp3, ]
    return _out


def task_output(q, eta, p):
    r"""Mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r.

    Returns shape (..., 8).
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
    x_F, y_F, phi, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (17)
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = l1*np.sin(_tmp0)
    _tmp5 = l2*np.sin(_tmp2)
    _tmp6 = np.cos(phi)
    _tmp7 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp8 = np.sin(phi)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp10 = 1/b
    _tmp11 = _tmp10*r
    _tmp12 = _tmp11*l
    _tmp13 = _tmp12*_tmp8*_tmp9 + _tmp6*_tmp7
    _tmp14 = -_tmp12*_tmp6*_tmp9 + _tmp7*_tmp8
    _tmp15 = -_tmp10*r*theta_l_dot + _tmp11*theta_r_dot + th1_dot
    _tmp16 = _tmp15 + th2_dot
    # Outputs
    _out = np.zeros(_batch + (8,))
    _out[..., 0] = x_F
    _out[..., 1] = y_F
    _out[..., 2] = _tmp1 + _tmp3 + x_F
    _out[..., 3] = _tmp4 + _tmp5 + y_F
    _out[..., 4] = _tmp13
    _out[..., 5] = _tmp14
    _out[..., 6] = _tmp13 - _tmp15*_tmp4 - _tmp16*_tmp5
    _out[..., 7] = _tmp1*_tmp15 + _tmp14 + _tmp16*_tmp3
    # Total ops: 45
    return _out


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = phi + th1
    _tmp12 = l1*math.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*math.sin(_tmp13)
    _tmp15 = _tmp12*_tmp4 + _tmp14*_tmp4
    _tmp16 = l1*math.cos(_tmp11)
    _tmp17 = l2*math.cos(_tmp13)
    _tmp18 = _tmp16*_tmp4 + _tmp17*_tmp4
    _out = [[_tmp7, _tmp2 - _tmp6, 0, 0, ], [_tmp8 - _tmp9, _tmp10, 0, 0, ], [_tmp15 + _tmp7, (1/2)*_tmp0*r - _tmp15 - _tmp6, -_tmp12 - _tmp14, -_tmp14, ], [-_tmp18 + (1/2)*_tmp3*r - _tmp9, _tmp10 + _tmp18, _tmp16 + _tmp17, _tmp17, ], ]
    return _out


def task_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (task).

    Returns shape (..., 4, 4).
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
    _, _, phi, th1, th2, = _split(_q)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (19)
    _tmp0 = np.cos(phi)
    _tmp1 = (1/2)*r
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = r/b
    _tmp5 = _tmp4*l
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp2 + _tmp6
    _tmp8 = _tmp1*_tmp3
    _tmp9 = _tmp0*_tmp5
    _tmp10 = _tmp8 + _tmp9
    _tmp11 = phi + th1
    _tmp12 = l1*np.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*np.sin(_tmp13)
    _tmp15 = _tmp12*_tmp4 + _tmp14*_tmp4
    _tmp16 = l1*np.cos(_tmp11)
    _tmp17 = l2*np.cos(_tmp13)
    _tmp18 = _tmp16*_tmp4 + _tmp17*_tmp4
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp7
    _out[..., 0, 1] = _tmp2 - _tmp6
    _out[..., 1, 0] = _tmp8 - _tmp9
    _out[..., 1, 1] = _tmp10
    _out[..., 2, 0] = _tmp15 + _tmp7
    _out[..., 2, 1] = (1/2)*_tmp0*r - _tmp15 - _tmp6
    _out[..., 2, 2] = -_tmp12 - _tmp14
    _out[..., 2, 3] = -_tmp14
    _out[..., 3, 0] = -_tmp18 + (1/2)*_tmp3*r - _tmp9
    _out[..., 3, 1] = _tmp10 + _tmp18
    _out[..., 3, 2] = _tmp16 + _tmp17
    _out[..., 3, 3] = _tmp17
    # Total ops: 43
    return _out


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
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
    _tmp14 = 2*_tmp5*r*theta_r_dot
    _tmp15 = _tmp0*_tmp9 + _tmp1*_tmp9 + _tmp14*th1_dot - 2*_tmp4*_tmp8*theta_l_dot*theta_r_dot - 2*_tmp5*r*th1_dot*theta_l_dot + th1_dot**2
    _tmp16 = -_tmp15*l1
    _tmp17 = _tmp13 + th2
    _tmp18 = l2*(-_tmp14*th2_dot - _tmp15 + 2*_tmp5*r*th2_dot*theta_l_dot - 2*th1_dot*th2_dot - th2_dot**2)
    _out = [_tmp11, _tmp12, _tmp11 + _tmp16*math.cos(_tmp13) + _tmp18*math.cos(_tmp17), _tmp12 + _tmp16*math.sin(_tmp13) + _tmp18*math.sin(_tmp17), ]
    return _out


def task_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (task).

    Returns shape (..., 4).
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
    _, _, phi, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (19)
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
    _tmp14 = 2*_tmp5*r*theta_r_dot
    _tmp15 = _tmp0*_tmp9 + _tmp1*_tmp9 + _tmp14*th1_dot - 2*_tmp4*_tmp8*theta_l_dot*theta_r_dot - 2*_tmp5*r*th1_dot*theta_l_dot + th1_dot**2
    _tmp16 = -_tmp15*l1
    _tmp17 = _tmp13 + th2
    _tmp18 = l2*(-_tmp14*th2_dot - _tmp15 + 2*_tmp5*r*th2_dot*theta_l_dot - 2*th1_dot*th2_dot - th2_dot**2)
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = _tmp11
    _out[..., 1] = _tmp12
    _out[..., 2] = _tmp11 + _tmp16*np.cos(_tmp13) + _tmp18*np.cos(_tmp17)
    _out[..., 3] = _tmp12 + _tmp16*np.sin(_tmp13) + _tmp18*np.sin(_tmp17)
    # Total ops: 75
    return _out


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _out = [l*l1*l2*r**2*math.sin(th2)/b, ]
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
    _, _, _, _, th2, = _split(_q)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l*l1*l2*r**2*np.sin(th2)/b
    # Total ops: 7
    return _out[..., 0]


def _task_det_factors_single(_q, _eta, _p):
    """task_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _p
    _out = [l, l1, l2, math.sin(th2), r, b, ]
    return _out


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 6).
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
    _, _, _, _, th2, = _split(_q)
    _, _, _, _, _, _, l1, l2, _, _, l, b, r, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (6,))
    _out[..., 0] = l
    _out[..., 1] = l1
    _out[..., 2] = l2
    _out[..., 3] = np.sin(th2)
    _out[..., 4] = r
    _out[..., 5] = b
    # Total ops: 1
    return _out


def _task_det_factors_D_q_single(_q, _eta, _p):
    """task_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = _q
    _out = [[0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, math.cos(th2), ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], ]
    return _out


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 6, 5).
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
    _, _, _, _, th2, = _split(_q)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (6, 5))
    _out[..., 3, 4] = np.cos(th2)
    # Total ops: 1
    return _out


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _p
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
    _tmp12 = phi + th1
    _tmp13 = l1*math.sin(_tmp12)
    _tmp14 = _tmp12 + th2
    _tmp15 = l2*math.sin(_tmp14)
    _tmp16 = _tmp13*_tmp5 + _tmp15*_tmp5
    _tmp17 = l1*math.cos(_tmp12)
    _tmp18 = l2*math.cos(_tmp14)
    _tmp19 = _tmp17*_tmp5 + _tmp18*_tmp5
    _tmp20 = theta_l_dot**2
    _tmp21 = theta_r_dot**2
    _tmp22 = _tmp20 - _tmp21
    _tmp23 = r**2
    _tmp24 = _tmp23*_tmp4
    _tmp25 = (1/2)*_tmp24
    _tmp26 = 1/b**2
    _tmp27 = _tmp23*_tmp26
    _tmp28 = _tmp27*l
    _tmp29 = _tmp28*(-_tmp20 - _tmp21 + 2*theta_l_dot*theta_r_dot)
    _tmp30 = _tmp0*_tmp29 + _tmp22*_tmp25*_tmp3
    _tmp31 = -_tmp0*_tmp22*_tmp25 + _tmp29*_tmp3
    _tmp32 = th1_dot**2
    _tmp33 = 2*theta_r_dot
    _tmp34 = _tmp33*_tmp5
    _tmp35 = _tmp34*th1_dot
    _tmp36 = _tmp20*_tmp27
    _tmp37 = _tmp21*_tmp27
    _tmp38 = -2*_tmp23*_tmp26*theta_l_dot*theta_r_dot + _tmp32 + _tmp35 + _tmp36 + _tmp37 - 2*_tmp4*r*th1_dot*theta_l_dot
    _tmp39 = -_tmp38
    _tmp40 = th2_dot**2
    _tmp41 = 2*th1_dot
    _tmp42 = _tmp41*th2_dot
    _tmp43 = _tmp34*th2_dot
    _tmp44 = -_tmp38 + 2*_tmp4*r*th2_dot*theta_l_dot - _tmp40 - _tmp42 - _tmp43
    _tmp45 = math.sin(th1)
    _tmp46 = l1*m2
    _tmp47 = _tmp46 + lc1*m1
    _tmp48 = _tmp45*_tmp47
    _tmp49 = _tmp24*_tmp48
    _tmp50 = th1 + th2
    _tmp51 = math.sin(_tmp50)
    _tmp52 = lc2*m2
    _tmp53 = _tmp51*_tmp52
    _tmp54 = _tmp24*_tmp53
    _tmp55 = _tmp26*l**2
    _tmp56 = lc1**2*m1
    _tmp57 = l1**2*m2
    _tmp58 = lc2**2*m2
    _tmp59 = J0*_tmp26 + J1*_tmp26 + J2*_tmp26 + _tmp26*_tmp56 + _tmp26*_tmp57 + _tmp26*_tmp58 + _tmp26*d0**2*m0 + _tmp55*m1 + _tmp55*m2
    _tmp60 = _tmp47*math.cos(th1)
    _tmp61 = math.cos(_tmp50)
    _tmp62 = l*m2
    _tmp63 = _tmp62*lc2
    _tmp64 = _tmp61*_tmp63
    _tmp65 = _tmp46*lc2
    _tmp66 = _tmp65*math.cos(th2)
    _tmp67 = 2*_tmp66
    _tmp68 = 2*_tmp27*_tmp64 + _tmp27*_tmp67 + 2*_tmp28*_tmp60
    _tmp69 = _tmp23*(_tmp59 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp68
    _tmp70 = _tmp23*(-_tmp59 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp68
    _tmp71 = _tmp1*_tmp48
    _tmp72 = _tmp1*_tmp53
    _tmp73 = _tmp5*_tmp64
    _tmp74 = _tmp72 + _tmp73
    _tmp75 = J2 + _tmp58
    _tmp76 = J1 + _tmp56 + _tmp57 + _tmp75
    _tmp77 = _tmp5*_tmp67 + _tmp5*_tmp76 + _tmp6*_tmp60
    _tmp78 = -_tmp71 - _tmp74 - _tmp77
    _tmp79 = _tmp5*_tmp66 + _tmp5*_tmp75
    _tmp80 = -_tmp74 - _tmp79
    _tmp81 = -_tmp72 + _tmp73
    _tmp82 = -_tmp71 + _tmp77 + _tmp81
    _tmp83 = _tmp79 + _tmp81
    _tmp84 = _tmp66 + _tmp75
    _tmp85 = _tmp51*l
    _tmp86 = 2*_tmp4
    _tmp87 = math.sin(th2)
    _tmp88 = _tmp87*l1
    _tmp89 = _tmp85*_tmp86 + _tmp86*_tmp88
    _tmp90 = -_tmp61 + _tmp89
    _tmp91 = _tmp52*_tmp90
    _tmp92 = th1_dot*th2_dot
    _tmp93 = (1/2)*_tmp40
    _tmp94 = _tmp5*theta_l_dot
    _tmp95 = _tmp5*theta_r_dot
    _tmp96 = _tmp95*th2_dot
    _tmp97 = _tmp52*_tmp61 + _tmp60
    _tmp98 = _tmp62 + _tmp97 + d0*m0 + l*m1
    _tmp99 = -2*_tmp4*_tmp45*_tmp47*l - 2*_tmp4*_tmp51*l*lc2*m2 + _tmp97
    _tmp100 = -_tmp99
    _tmp101 = (1/2)*_tmp32
    _tmp102 = _tmp95*th1_dot
    _tmp103 = _tmp61 + _tmp89
    _tmp104 = _tmp103*_tmp52
    _tmp105 = _tmp48*_tmp86*l + _tmp51*_tmp63*_tmp86 + _tmp97
    _tmp106 = _tmp65*_tmp87
    _tmp107 = _tmp33*theta_l_dot
    _Phi = [[_tmp8, _tmp2 - _tmp7, 0, 0, ], [-_tmp10 + _tmp9, _tmp11, 0, 0, ], [_tmp16 + _tmp8, (1/2)*_tmp0*r - _tmp16 - _tmp7, -_tmp13 - _tmp15, -_tmp15, ], [-_tmp10 - _tmp19 + (1/2)*_tmp3*r, _tmp11 + _tmp19, _tmp17 + _tmp18, _tmp18, ], ]
    _drift = [_tmp30, _tmp31, _tmp17*_tmp39 + _tmp18*_tmp44 + _tmp30, _tmp13*_tmp39 + _tmp15*_tmp44 + _tmp31, ]
    _Mr = [[_tmp49 + _tmp54 + _tmp69, _tmp70, _tmp78, _tmp80, ], [_tmp70, -_tmp49 - _tmp54 + _tmp69, _tmp82, _tmp83, ], [_tmp78, _tmp82, _tmp67 + _tmp76, _tmp84, ], [_tmp80, _tmp83, _tmp84, _tmp75, ], ]
    _Vr = [r*(_tmp100*_tmp101 + _tmp100*_tmp102 + _tmp27*_tmp98*theta_l_dot*theta_r_dot - _tmp37*_tmp98 - _tmp52*_tmp90*_tmp94*th2_dot + _tmp91*_tmp92 + _tmp91*_tmp93 + _tmp91*_tmp96 + _tmp94*_tmp99*th1_dot), r*(-_tmp101*_tmp105 - _tmp102*_tmp105 + _tmp103*_tmp4*lc2*m2*r*th2_dot*theta_l_dot - _tmp104*_tmp92 - _tmp104*_tmp93 - _tmp104*_tmp96 + _tmp105*_tmp4*r*th1_dot*theta_l_dot + _tmp23*_tmp26*_tmp98*theta_l_dot*theta_r_dot - _tmp36*_tmp98), (1/2)*_tmp100*_tmp20*_tmp23*_tmp4 + (1/2)*_tmp105*_tmp21*_tmp23*_tmp4 - _tmp106*_tmp40 - _tmp106*_tmp42 - _tmp106*_tmp43 - _tmp107*_tmp28*(_tmp48 + _tmp53) + 2*_tmp4*_tmp87*l1*lc2*m2*r*th2_dot*theta_l_dot, _tmp52*(_tmp103*_tmp21*_tmp25 - _tmp107*_tmp27*(_tmp85 + _tmp88) + _tmp20*_tmp25*_tmp90 + _tmp32*_tmp88 + _tmp35*_tmp88 - _tmp41*_tmp88*_tmp94), ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _a0_2 = _Phi[0][2]
    _a0_3 = _Phi[0][3]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _a1_2 = _Phi[1][2]
    _a1_3 = _Phi[1][3]
    _b1_0 = _e[1]
    _a2_0 = _Phi[2][0]
    _a2_1 = _Phi[2][1]
    _a2_2 = _Phi[2][2]
    _a2_3 = _Phi[2][3]
    _b2_0 = _e[2]
    _a3_0 = _Phi[3][0]
    _a3_1 = _Phi[3][1]
    _a3_2 = _Phi[3][2]
    _a3_3 = _Phi[3][3]
    _b3_0 = _e[3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _uu = [_inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19)), _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19)), _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25)), _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25)), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def task_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task).

    Returns shape (..., 4).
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
    _, _, phi, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (108)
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
    _tmp12 = phi + th1
    _tmp13 = l1*np.sin(_tmp12)
    _tmp14 = _tmp12 + th2
    _tmp15 = l2*np.sin(_tmp14)
    _tmp16 = _tmp13*_tmp5 + _tmp15*_tmp5
    _tmp17 = l1*np.cos(_tmp12)
    _tmp18 = l2*np.cos(_tmp14)
    _tmp19 = _tmp17*_tmp5 + _tmp18*_tmp5
    _tmp20 = theta_l_dot**2
    _tmp21 = theta_r_dot**2
    _tmp22 = _tmp20 - _tmp21
    _tmp23 = r**2
    _tmp24 = _tmp23*_tmp4
    _tmp25 = (1/2)*_tmp24
    _tmp26 = 1/b**2
    _tmp27 = _tmp23*_tmp26
    _tmp28 = _tmp27*l
    _tmp29 = _tmp28*(-_tmp20 - _tmp21 + 2*theta_l_dot*theta_r_dot)
    _tmp30 = _tmp0*_tmp29 + _tmp22*_tmp25*_tmp3
    _tmp31 = -_tmp0*_tmp22*_tmp25 + _tmp29*_tmp3
    _tmp32 = th1_dot**2
    _tmp33 = 2*theta_r_dot
    _tmp34 = _tmp33*_tmp5
    _tmp35 = _tmp34*th1_dot
    _tmp36 = _tmp20*_tmp27
    _tmp37 = _tmp21*_tmp27
    _tmp38 = -2*_tmp23*_tmp26*theta_l_dot*theta_r_dot + _tmp32 + _tmp35 + _tmp36 + _tmp37 - 2*_tmp4*r*th1_dot*theta_l_dot
    _tmp39 = -_tmp38
    _tmp40 = th2_dot**2
    _tmp41 = 2*th1_dot
    _tmp42 = _tmp41*th2_dot
    _tmp43 = _tmp34*th2_dot
    _tmp44 = -_tmp38 + 2*_tmp4*r*th2_dot*theta_l_dot - _tmp40 - _tmp42 - _tmp43
    _tmp45 = np.sin(th1)
    _tmp46 = l1*m2
    _tmp47 = _tmp46 + lc1*m1
    _tmp48 = _tmp45*_tmp47
    _tmp49 = _tmp24*_tmp48
    _tmp50 = th1 + th2
    _tmp51 = np.sin(_tmp50)
    _tmp52 = lc2*m2
    _tmp53 = _tmp51*_tmp52
    _tmp54 = _tmp24*_tmp53
    _tmp55 = _tmp26*l**2
    _tmp56 = lc1**2*m1
    _tmp57 = l1**2*m2
    _tmp58 = lc2**2*m2
    _tmp59 = J0*_tmp26 + J1*_tmp26 + J2*_tmp26 + _tmp26*_tmp56 + _tmp26*_tmp57 + _tmp26*_tmp58 + _tmp26*d0**2*m0 + _tmp55*m1 + _tmp55*m2
    _tmp60 = _tmp47*np.cos(th1)
    _tmp61 = np.cos(_tmp50)
    _tmp62 = l*m2
    _tmp63 = _tmp62*lc2
    _tmp64 = _tmp61*_tmp63
    _tmp65 = _tmp46*lc2
    _tmp66 = _tmp65*np.cos(th2)
    _tmp67 = 2*_tmp66
    _tmp68 = 2*_tmp27*_tmp64 + _tmp27*_tmp67 + 2*_tmp28*_tmp60
    _tmp69 = _tmp23*(_tmp59 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp68
    _tmp70 = _tmp23*(-_tmp59 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp68
    _tmp71 = _tmp1*_tmp48
    _tmp72 = _tmp1*_tmp53
    _tmp73 = _tmp5*_tmp64
    _tmp74 = _tmp72 + _tmp73
    _tmp75 = J2 + _tmp58
    _tmp76 = J1 + _tmp56 + _tmp57 + _tmp75
    _tmp77 = _tmp5*_tmp67 + _tmp5*_tmp76 + _tmp6*_tmp60
    _tmp78 = -_tmp71 - _tmp74 - _tmp77
    _tmp79 = _tmp5*_tmp66 + _tmp5*_tmp75
    _tmp80 = -_tmp74 - _tmp79
    _tmp81 = -_tmp72 + _tmp73
    _tmp82 = -_tmp71 + _tmp77 + _tmp81
    _tmp83 = _tmp79 + _tmp81
    _tmp84 = _tmp66 + _tmp75
    _tmp85 = _tmp51*l
    _tmp86 = 2*_tmp4
    _tmp87 = np.sin(th2)
    _tmp88 = _tmp87*l1
    _tmp89 = _tmp85*_tmp86 + _tmp86*_tmp88
    _tmp90 = -_tmp61 + _tmp89
    _tmp91 = _tmp52*_tmp90
    _tmp92 = th1_dot*th2_dot
    _tmp93 = (1/2)*_tmp40
    _tmp94 = _tmp5*theta_l_dot
    _tmp95 = _tmp5*theta_r_dot
    _tmp96 = _tmp95*th2_dot
    _tmp97 = _tmp52*_tmp61 + _tmp60
    _tmp98 = _tmp62 + _tmp97 + d0*m0 + l*m1
    _tmp99 = -2*_tmp4*_tmp45*_tmp47*l - 2*_tmp4*_tmp51*l*lc2*m2 + _tmp97
    _tmp100 = -_tmp99
    _tmp101 = (1/2)*_tmp32
    _tmp102 = _tmp95*th1_dot
    _tmp103 = _tmp61 + _tmp89
    _tmp104 = _tmp103*_tmp52
    _tmp105 = _tmp48*_tmp86*l + _tmp51*_tmp63*_tmp86 + _tmp97
    _tmp106 = _tmp65*_tmp87
    _tmp107 = _tmp33*theta_l_dot
    # Outputs
    _Phi = np.zeros(_batch + (4, 4))
    _Phi[..., 0, 0] = _tmp8
    _Phi[..., 0, 1] = _tmp2 - _tmp7
    _Phi[..., 1, 0] = -_tmp10 + _tmp9
    _Phi[..., 1, 1] = _tmp11
    _Phi[..., 2, 0] = _tmp16 + _tmp8
    _Phi[..., 2, 1] = (1/2)*_tmp0*r - _tmp16 - _tmp7
    _Phi[..., 2, 2] = -_tmp13 - _tmp15
    _Phi[..., 2, 3] = -_tmp15
    _Phi[..., 3, 0] = -_tmp10 - _tmp19 + (1/2)*_tmp3*r
    _Phi[..., 3, 1] = _tmp11 + _tmp19
    _Phi[..., 3, 2] = _tmp17 + _tmp18
    _Phi[..., 3, 3] = _tmp18
    _drift = np.zeros(_batch + (4,))
    _drift[..., 0] = _tmp30
    _drift[..., 1] = _tmp31
    _drift[..., 2] = _tmp17*_tmp39 + _tmp18*_tmp44 + _tmp30
    _drift[..., 3] = _tmp13*_tmp39 + _tmp15*_tmp44 + _tmp31
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp49 + _tmp54 + _tmp69
    _Mr[..., 0, 1] = _tmp70
    _Mr[..., 0, 2] = _tmp78
    _Mr[..., 0, 3] = _tmp80
    _Mr[..., 1, 0] = _tmp70
    _Mr[..., 1, 1] = -_tmp49 - _tmp54 + _tmp69
    _Mr[..., 1, 2] = _tmp82
    _Mr[..., 1, 3] = _tmp83
    _Mr[..., 2, 0] = _tmp78
    _Mr[..., 2, 1] = _tmp82
    _Mr[..., 2, 2] = _tmp67 + _tmp76
    _Mr[..., 2, 3] = _tmp84
    _Mr[..., 3, 0] = _tmp80
    _Mr[..., 3, 1] = _tmp83
    _Mr[..., 3, 2] = _tmp84
    _Mr[..., 3, 3] = _tmp75
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = r*(_tmp100*_tmp101 + _tmp100*_tmp102 + _tmp27*_tmp98*theta_l_dot*theta_r_dot - _tmp37*_tmp98 - _tmp52*_tmp90*_tmp94*th2_dot + _tmp91*_tmp92 + _tmp91*_tmp93 + _tmp91*_tmp96 + _tmp94*_tmp99*th1_dot)
    _Vr[..., 1] = r*(-_tmp101*_tmp105 - _tmp102*_tmp105 + _tmp103*_tmp4*lc2*m2*r*th2_dot*theta_l_dot - _tmp104*_tmp92 - _tmp104*_tmp93 - _tmp104*_tmp96 + _tmp105*_tmp4*r*th1_dot*theta_l_dot + _tmp23*_tmp26*_tmp98*theta_l_dot*theta_r_dot - _tmp36*_tmp98)
    _Vr[..., 2] = (1/2)*_tmp100*_tmp20*_tmp23*_tmp4 + (1/2)*_tmp105*_tmp21*_tmp23*_tmp4 - _tmp106*_tmp40 - _tmp106*_tmp42 - _tmp106*_tmp43 - _tmp107*_tmp28*(_tmp48 + _tmp53) + 2*_tmp4*_tmp87*l1*lc2*m2*r*th2_dot*theta_l_dot
    _Vr[..., 3] = _tmp52*(_tmp103*_tmp21*_tmp25 - _tmp107*_tmp27*(_tmp85 + _tmp88) + _tmp20*_tmp25*_tmp90 + _tmp32*_tmp88 + _tmp35*_tmp88 - _tmp41*_tmp88*_tmp94)
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_Phi.reshape(_batch + (16,)))
    _b0_0, _b1_0, _b2_0, _b3_0, = _split(_e.reshape(_batch + (4,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _uu = np.zeros(_batch + (4,))
    _uu[..., 0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19))
    _uu[..., 1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19))
    _uu[..., 2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25))
    _uu[..., 3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25))
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 351
    return _out


def _task_operational_mass_single(_q, _p):
    """task_operational_mass for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _p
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
    _tmp12 = l1*math.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*math.sin(_tmp13)
    _tmp15 = _tmp12*_tmp5 + _tmp14*_tmp5
    _tmp16 = l1*math.cos(_tmp11)
    _tmp17 = l2*math.cos(_tmp13)
    _tmp18 = _tmp16*_tmp5 + _tmp17*_tmp5
    _tmp19 = _tmp10 + _tmp9
    _tmp20 = l1*m2
    _tmp21 = _tmp20 + lc1*m1
    _tmp22 = _tmp21*math.sin(th1)
    _tmp23 = r**2
    _tmp24 = _tmp23*_tmp4
    _tmp25 = _tmp22*_tmp24
    _tmp26 = th1 + th2
    _tmp27 = lc2*m2
    _tmp28 = _tmp27*math.sin(_tmp26)
    _tmp29 = _tmp24*_tmp28
    _tmp30 = 1/b**2
    _tmp31 = _tmp30*l**2
    _tmp32 = lc1**2*m1
    _tmp33 = l1**2*m2
    _tmp34 = lc2**2*m2
    _tmp35 = J0*_tmp30 + J1*_tmp30 + J2*_tmp30 + _tmp30*_tmp32 + _tmp30*_tmp33 + _tmp30*_tmp34 + _tmp30*d0**2*m0 + _tmp31*m1 + _tmp31*m2
    _tmp36 = _tmp21*math.cos(th1)
    _tmp37 = _tmp23*_tmp30
    _tmp38 = 2*_tmp37*l
    _tmp39 = _tmp27*math.cos(_tmp26)
    _tmp40 = _tmp20*lc2*math.cos(th2)
    _tmp41 = 2*_tmp40
    _tmp42 = _tmp36*_tmp38 + _tmp37*_tmp41 + _tmp38*_tmp39
    _tmp43 = _tmp23*(_tmp35 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp42
    _tmp44 = _tmp23*(-_tmp35 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp42
    _tmp45 = _tmp1*_tmp22
    _tmp46 = _tmp1*_tmp28
    _tmp47 = _tmp39*_tmp6
    _tmp48 = _tmp46 + _tmp47
    _tmp49 = J2 + _tmp34
    _tmp50 = J1 + _tmp32 + _tmp33 + _tmp49
    _tmp51 = _tmp36*_tmp6 + _tmp41*_tmp5 + _tmp5*_tmp50
    _tmp52 = -_tmp45 - _tmp48 - _tmp51
    _tmp53 = _tmp40*_tmp5 + _tmp49*_tmp5
    _tmp54 = -_tmp48 - _tmp53
    _tmp55 = -_tmp46 + _tmp47
    _tmp56 = -_tmp45 + _tmp51 + _tmp55
    _tmp57 = _tmp53 + _tmp55
    _tmp58 = _tmp40 + _tmp49
    _JT = [[_tmp8, -_tmp10 + _tmp9, _tmp15 + _tmp8, -_tmp10 - _tmp18 + (1/2)*_tmp3*r, ], [_tmp2 - _tmp7, _tmp19, (1/2)*_tmp0*r - _tmp15 - _tmp7, _tmp18 + _tmp19, ], [0, 0, -_tmp12 - _tmp14, _tmp16 + _tmp17, ], [0, 0, -_tmp14, _tmp17, ], ]
    _Mr = [[_tmp25 + _tmp29 + _tmp43, _tmp44, _tmp52, _tmp54, ], [_tmp44, -_tmp25 - _tmp29 + _tmp43, _tmp56, _tmp57, ], [_tmp52, _tmp56, _tmp41 + _tmp50, _tmp58, ], [_tmp54, _tmp57, _tmp58, _tmp49, ], ]
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _b0_0 = _Mr[0][0]
    _b0_1 = _Mr[0][1]
    _b0_2 = _Mr[0][2]
    _b0_3 = _Mr[0][3]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _b1_0 = _Mr[1][0]
    _b1_1 = _Mr[1][1]
    _b1_2 = _Mr[1][2]
    _b1_3 = _Mr[1][3]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _b2_0 = _Mr[2][0]
    _b2_1 = _Mr[2][1]
    _b2_2 = _Mr[2][2]
    _b2_3 = _Mr[2][3]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _b3_0 = _Mr[3][0]
    _b3_1 = _Mr[3][1]
    _b3_2 = _Mr[3][2]
    _b3_3 = _Mr[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Z = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    _ZT = _transpose(_Z)
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _b0_0 = _ZT[0][0]
    _b0_1 = _ZT[0][1]
    _b0_2 = _ZT[0][2]
    _b0_3 = _ZT[0][3]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _b1_0 = _ZT[1][0]
    _b1_1 = _ZT[1][1]
    _b1_2 = _ZT[1][2]
    _b1_3 = _ZT[1][3]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _b2_0 = _ZT[2][0]
    _b2_1 = _ZT[2][1]
    _b2_2 = _ZT[2][2]
    _b2_3 = _ZT[2][3]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _b3_0 = _ZT[3][0]
    _b3_1 = _ZT[3][1]
    _b3_2 = _ZT[3][2]
    _b3_3 = _ZT[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Mbar = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    return _Mbar


def task_operational_mass(q, p):
    r"""Mbar = J^-T M' J^-1 (task, eq. 24).

    Returns shape (..., 4, 4).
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
    _, _, phi, th1, th2, = _split(_q)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (59)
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
    _tmp12 = l1*np.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*np.sin(_tmp13)
    _tmp15 = _tmp12*_tmp5 + _tmp14*_tmp5
    _tmp16 = l1*np.cos(_tmp11)
    _tmp17 = l2*np.cos(_tmp13)
    _tmp18 = _tmp16*_tmp5 + _tmp17*_tmp5
    _tmp19 = _tmp10 + _tmp9
    _tmp20 = l1*m2
    _tmp21 = _tmp20 + lc1*m1
    _tmp22 = _tmp21*np.sin(th1)
    _tmp23 = r**2
    _tmp24 = _tmp23*_tmp4
    _tmp25 = _tmp22*_tmp24
    _tmp26 = th1 + th2
    _tmp27 = lc2*m2
    _tmp28 = _tmp27*np.sin(_tmp26)
    _tmp29 = _tmp24*_tmp28
    _tmp30 = 1/b**2
    _tmp31 = _tmp30*l**2
    _tmp32 = lc1**2*m1
    _tmp33 = l1**2*m2
    _tmp34 = lc2**2*m2
    _tmp35 = J0*_tmp30 + J1*_tmp30 + J2*_tmp30 + _tmp30*_tmp32 + _tmp30*_tmp33 + _tmp30*_tmp34 + _tmp30*d0**2*m0 + _tmp31*m1 + _tmp31*m2
    _tmp36 = _tmp21*np.cos(th1)
    _tmp37 = _tmp23*_tmp30
    _tmp38 = 2*_tmp37*l
    _tmp39 = _tmp27*np.cos(_tmp26)
    _tmp40 = _tmp20*lc2*np.cos(th2)
    _tmp41 = 2*_tmp40
    _tmp42 = _tmp36*_tmp38 + _tmp37*_tmp41 + _tmp38*_tmp39
    _tmp43 = _tmp23*(_tmp35 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp42
    _tmp44 = _tmp23*(-_tmp35 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp42
    _tmp45 = _tmp1*_tmp22
    _tmp46 = _tmp1*_tmp28
    _tmp47 = _tmp39*_tmp6
    _tmp48 = _tmp46 + _tmp47
    _tmp49 = J2 + _tmp34
    _tmp50 = J1 + _tmp32 + _tmp33 + _tmp49
    _tmp51 = _tmp36*_tmp6 + _tmp41*_tmp5 + _tmp5*_tmp50
    _tmp52 = -_tmp45 - _tmp48 - _tmp51
    _tmp53 = _tmp40*_tmp5 + _tmp49*_tmp5
    _tmp54 = -_tmp48 - _tmp53
    _tmp55 = -_tmp46 + _tmp47
    _tmp56 = -_tmp45 + _tmp51 + _tmp55
    _tmp57 = _tmp53 + _tmp55
    _tmp58 = _tmp40 + _tmp49
    # Outputs
    _JT = np.zeros(_batch + (4, 4))
    _JT[..., 0, 0] = _tmp8
    _JT[..., 0, 1] = -_tmp10 + _tmp9
    _JT[..., 0, 2] = _tmp15 + _tmp8
    _JT[..., 0, 3] = -_tmp10 - _tmp18 + (1/2)*_tmp3*r
    _JT[..., 1, 0] = _tmp2 - _tmp7
    _JT[..., 1, 1] = _tmp19
    _JT[..., 1, 2] = (1/2)*_tmp0*r - _tmp15 - _tmp7
    _JT[..., 1, 3] = _tmp18 + _tmp19
    _JT[..., 2, 2] = -_tmp12 - _tmp14
    _JT[..., 2, 3] = _tmp16 + _tmp17
    _JT[..., 3, 2] = -_tmp14
    _JT[..., 3, 3] = _tmp17
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp25 + _tmp29 + _tmp43
    _Mr[..., 0, 1] = _tmp44
    _Mr[..., 0, 2] = _tmp52
    _Mr[..., 0, 3] = _tmp54
    _Mr[..., 1, 0] = _tmp44
    _Mr[..., 1, 1] = -_tmp25 - _tmp29 + _tmp43
    _Mr[..., 1, 2] = _tmp56
    _Mr[..., 1, 3] = _tmp57
    _Mr[..., 2, 0] = _tmp52
    _Mr[..., 2, 1] = _tmp56
    _Mr[..., 2, 2] = _tmp41 + _tmp50
    _Mr[..., 2, 3] = _tmp58
    _Mr[..., 3, 0] = _tmp54
    _Mr[..., 3, 1] = _tmp57
    _Mr[..., 3, 2] = _tmp58
    _Mr[..., 3, 3] = _tmp49
    # _Z = _JT^-1 _Mr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(_Mr.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Z = np.zeros(_batch + (4, 4))
    _Z[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    _Z[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    _Z[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    _Z[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    _Z[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    _Z[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    _Z[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    _Z[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    _Z[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    _Z[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    _Z[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    _Z[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    _Z[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    _Z[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    _Z[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    _Z[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    _ZT = np.swapaxes(_Z, -1, -2)
    # _Mbar = _JT^-1 _ZT (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(_ZT.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Mbar = np.zeros(_batch + (4, 4))
    _Mbar[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    _Mbar[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    _Mbar[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    _Mbar[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    _Mbar[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    _Mbar[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    _Mbar[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    _Mbar[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    _Mbar[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    _Mbar[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    _Mbar[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    _Mbar[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    _Mbar[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    _Mbar[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    _Mbar[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    _Mbar[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    # Total ops: 149
    return _Mbar


def _task_operational_bias_single(_q, _eta, _p):
    """task_operational_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _p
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
    _tmp12 = l1*math.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*math.sin(_tmp13)
    _tmp15 = _tmp12*_tmp5 + _tmp14*_tmp5
    _tmp16 = l1*math.cos(_tmp11)
    _tmp17 = l2*math.cos(_tmp13)
    _tmp18 = _tmp16*_tmp5 + _tmp17*_tmp5
    _tmp19 = _tmp10 + _tmp9
    _tmp20 = math.sin(th1)
    _tmp21 = l1*m2
    _tmp22 = _tmp21 + lc1*m1
    _tmp23 = _tmp20*_tmp22
    _tmp24 = r**2
    _tmp25 = _tmp24*_tmp4
    _tmp26 = _tmp23*_tmp25
    _tmp27 = th1 + th2
    _tmp28 = math.sin(_tmp27)
    _tmp29 = lc2*m2
    _tmp30 = _tmp28*_tmp29
    _tmp31 = _tmp25*_tmp30
    _tmp32 = 1/b**2
    _tmp33 = _tmp32*l**2
    _tmp34 = lc1**2*m1
    _tmp35 = l1**2*m2
    _tmp36 = lc2**2*m2
    _tmp37 = J0*_tmp32 + J1*_tmp32 + J2*_tmp32 + _tmp32*_tmp34 + _tmp32*_tmp35 + _tmp32*_tmp36 + _tmp32*d0**2*m0 + _tmp33*m1 + _tmp33*m2
    _tmp38 = _tmp22*math.cos(th1)
    _tmp39 = _tmp24*_tmp32
    _tmp40 = _tmp39*l
    _tmp41 = math.cos(_tmp27)
    _tmp42 = l*m2
    _tmp43 = _tmp42*lc2
    _tmp44 = _tmp41*_tmp43
    _tmp45 = _tmp21*lc2
    _tmp46 = _tmp45*math.cos(th2)
    _tmp47 = 2*_tmp46
    _tmp48 = 2*_tmp38*_tmp40 + 2*_tmp39*_tmp44 + _tmp39*_tmp47
    _tmp49 = _tmp24*(_tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp48
    _tmp50 = _tmp24*(-_tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp48
    _tmp51 = _tmp1*_tmp23
    _tmp52 = _tmp1*_tmp30
    _tmp53 = _tmp44*_tmp5
    _tmp54 = _tmp52 + _tmp53
    _tmp55 = J2 + _tmp36
    _tmp56 = J1 + _tmp34 + _tmp35 + _tmp55
    _tmp57 = _tmp38*_tmp6 + _tmp47*_tmp5 + _tmp5*_tmp56
    _tmp58 = -_tmp51 - _tmp54 - _tmp57
    _tmp59 = _tmp46*_tmp5 + _tmp5*_tmp55
    _tmp60 = -_tmp54 - _tmp59
    _tmp61 = -_tmp52 + _tmp53
    _tmp62 = -_tmp51 + _tmp57 + _tmp61
    _tmp63 = _tmp59 + _tmp61
    _tmp64 = _tmp46 + _tmp55
    _tmp65 = th1_dot*th2_dot
    _tmp66 = _tmp28*l
    _tmp67 = 2*_tmp4
    _tmp68 = math.sin(th2)
    _tmp69 = _tmp68*l1
    _tmp70 = _tmp66*_tmp67 + _tmp67*_tmp69
    _tmp71 = -_tmp41 + _tmp70
    _tmp72 = _tmp29*_tmp71
    _tmp73 = th2_dot**2
    _tmp74 = (1/2)*_tmp73
    _tmp75 = _tmp5*th2_dot
    _tmp76 = _tmp75*theta_r_dot
    _tmp77 = _tmp29*_tmp41 + _tmp38
    _tmp78 = _tmp42 + _tmp77 + d0*m0 + l*m1
    _tmp79 = theta_l_dot*theta_r_dot
    _tmp80 = theta_r_dot**2
    _tmp81 = _tmp39*_tmp80
    _tmp82 = -2*_tmp20*_tmp22*_tmp4*l - 2*_tmp28*_tmp4*l*lc2*m2 + _tmp77
    _tmp83 = -_tmp82
    _tmp84 = th1_dot**2
    _tmp85 = (1/2)*_tmp84
    _tmp86 = _tmp5*th1_dot
    _tmp87 = _tmp86*theta_l_dot
    _tmp88 = _tmp86*theta_r_dot
    _tmp89 = _tmp41 + _tmp70
    _tmp90 = _tmp29*_tmp89
    _tmp91 = theta_l_dot**2
    _tmp92 = _tmp39*_tmp91
    _tmp93 = _tmp23*_tmp67*l + _tmp28*_tmp43*_tmp67 + _tmp77
    _tmp94 = _tmp45*_tmp68
    _tmp95 = 2*_tmp65
    _tmp96 = 2*_tmp75*theta_r_dot
    _tmp97 = 2*_tmp79
    _tmp98 = 2*_tmp88
    _tmp99 = (1/2)*_tmp25
    _tmp100 = -_tmp80 + _tmp91
    _tmp101 = _tmp40*(-_tmp80 - _tmp91 + 2*theta_l_dot*theta_r_dot)
    _tmp102 = _tmp0*_tmp101 + _tmp100*_tmp3*_tmp99
    _tmp103 = -_tmp0*_tmp100*_tmp99 + _tmp101*_tmp3
    _tmp104 = -2*_tmp24*_tmp32*theta_l_dot*theta_r_dot - 2*_tmp4*r*th1_dot*theta_l_dot + _tmp81 + _tmp84 + _tmp92 + _tmp98
    _tmp105 = -_tmp104
    _tmp106 = -_tmp104 + 2*_tmp4*r*th2_dot*theta_l_dot - _tmp73 - _tmp95 - _tmp96
    _JT = [[_tmp8, -_tmp10 + _tmp9, _tmp15 + _tmp8, -_tmp10 - _tmp18 + (1/2)*_tmp3*r, ], [_tmp2 - _tmp7, _tmp19, (1/2)*_tmp0*r - _tmp15 - _tmp7, _tmp18 + _tmp19, ], [0, 0, -_tmp12 - _tmp14, _tmp16 + _tmp17, ], [0, 0, -_tmp14, _tmp17, ], ]
    _Mr = [[_tmp26 + _tmp31 + _tmp49, _tmp50, _tmp58, _tmp60, ], [_tmp50, -_tmp26 - _tmp31 + _tmp49, _tmp62, _tmp63, ], [_tmp58, _tmp62, _tmp47 + _tmp56, _tmp64, ], [_tmp60, _tmp63, _tmp64, _tmp55, ], ]
    _Vr = [r*(-_tmp29*_tmp71*_tmp75*theta_l_dot + _tmp39*_tmp78*_tmp79 + _tmp65*_tmp72 + _tmp72*_tmp74 + _tmp72*_tmp76 - _tmp78*_tmp81 + _tmp82*_tmp87 + _tmp83*_tmp85 + _tmp83*_tmp88), r*(_tmp24*_tmp32*_tmp78*theta_l_dot*theta_r_dot + _tmp4*_tmp89*lc2*m2*r*th2_dot*theta_l_dot + _tmp4*_tmp93*r*th1_dot*theta_l_dot - _tmp65*_tmp90 - _tmp74*_tmp90 - _tmp76*_tmp90 - _tmp78*_tmp92 - _tmp85*_tmp93 - _tmp88*_tmp93), (1/2)*_tmp24*_tmp4*_tmp80*_tmp93 + (1/2)*_tmp24*_tmp4*_tmp83*_tmp91 + 2*_tmp4*_tmp68*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp40*_tmp97*(_tmp23 + _tmp30) - _tmp73*_tmp94 - _tmp94*_tmp95 - _tmp94*_tmp96, _tmp29*(-_tmp39*_tmp97*(_tmp66 + _tmp69) + _tmp69*_tmp84 - 2*_tmp69*_tmp87 + _tmp69*_tmp98 + _tmp71*_tmp91*_tmp99 + _tmp80*_tmp89*_tmp99), ]
    _Jdv = [_tmp102, _tmp103, _tmp102 + _tmp105*_tmp16 + _tmp106*_tmp17, _tmp103 + _tmp105*_tmp12 + _tmp106*_tmp14, ]
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _b0_0 = _Mr[0][0]
    _b0_1 = _Mr[0][1]
    _b0_2 = _Mr[0][2]
    _b0_3 = _Mr[0][3]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _b1_0 = _Mr[1][0]
    _b1_1 = _Mr[1][1]
    _b1_2 = _Mr[1][2]
    _b1_3 = _Mr[1][3]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _b2_0 = _Mr[2][0]
    _b2_1 = _Mr[2][1]
    _b2_2 = _Mr[2][2]
    _b2_3 = _Mr[2][3]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _b3_0 = _Mr[3][0]
    _b3_1 = _Mr[3][1]
    _b3_2 = _Mr[3][2]
    _b3_3 = _Mr[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Z = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    _ZT = _transpose(_Z)
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _b0_0 = _ZT[0][0]
    _b0_1 = _ZT[0][1]
    _b0_2 = _ZT[0][2]
    _b0_3 = _ZT[0][3]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _b1_0 = _ZT[1][0]
    _b1_1 = _ZT[1][1]
    _b1_2 = _ZT[1][2]
    _b1_3 = _ZT[1][3]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _b2_0 = _ZT[2][0]
    _b2_1 = _ZT[2][1]
    _b2_2 = _ZT[2][2]
    _b2_3 = _ZT[2][3]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _b3_0 = _ZT[3][0]
    _b3_1 = _ZT[3][1]
    _b3_2 = _ZT[3][2]
    _b3_3 = _ZT[3][3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Mbar = [[_inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23), _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23), _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23), _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23), ], [_inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27), _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27), _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27), _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27), ], [_inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35), _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35), _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35), _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35), ], [_inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39), _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39), _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39), _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39), ], ]
    _a0_0 = _JT[0][0]
    _a0_1 = _JT[0][1]
    _a0_2 = _JT[0][2]
    _a0_3 = _JT[0][3]
    _b0_0 = _Vr[0]
    _a1_0 = _JT[1][0]
    _a1_1 = _JT[1][1]
    _a1_2 = _JT[1][2]
    _a1_3 = _JT[1][3]
    _b1_0 = _Vr[1]
    _a2_0 = _JT[2][0]
    _a2_1 = _JT[2][1]
    _a2_2 = _JT[2][2]
    _a2_3 = _JT[2][3]
    _b2_0 = _Vr[2]
    _a3_0 = _JT[3][0]
    _a3_1 = _JT[3][1]
    _a3_2 = _JT[3][2]
    _a3_3 = _JT[3][3]
    _b3_0 = _Vr[3]
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _a = [_inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19)), _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19)), _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25)), _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25)), ]
    _b = _matvec(_Mbar, _Jdv)
    _out = _sub(_a, _b)
    return _out


def task_operational_bias(q, eta, p):
    r"""Vbar = J^-T V' - Mbar J' eta (task, eq. 24).

    Returns shape (..., 4).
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
    _, _, phi, th1, th2, = _split(_q)
    theta_l_dot, theta_r_dot, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0, = _split(_p)
    # Intermediate terms (107)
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
    _tmp12 = l1*np.sin(_tmp11)
    _tmp13 = _tmp11 + th2
    _tmp14 = l2*np.sin(_tmp13)
    _tmp15 = _tmp12*_tmp5 + _tmp14*_tmp5
    _tmp16 = l1*np.cos(_tmp11)
    _tmp17 = l2*np.cos(_tmp13)
    _tmp18 = _tmp16*_tmp5 + _tmp17*_tmp5
    _tmp19 = _tmp10 + _tmp9
    _tmp20 = np.sin(th1)
    _tmp21 = l1*m2
    _tmp22 = _tmp21 + lc1*m1
    _tmp23 = _tmp20*_tmp22
    _tmp24 = r**2
    _tmp25 = _tmp24*_tmp4
    _tmp26 = _tmp23*_tmp25
    _tmp27 = th1 + th2
    _tmp28 = np.sin(_tmp27)
    _tmp29 = lc2*m2
    _tmp30 = _tmp28*_tmp29
    _tmp31 = _tmp25*_tmp30
    _tmp32 = 1/b**2
    _tmp33 = _tmp32*l**2
    _tmp34 = lc1**2*m1
    _tmp35 = l1**2*m2
    _tmp36 = lc2**2*m2
    _tmp37 = J0*_tmp32 + J1*_tmp32 + J2*_tmp32 + _tmp32*_tmp34 + _tmp32*_tmp35 + _tmp32*_tmp36 + _tmp32*d0**2*m0 + _tmp33*m1 + _tmp33*m2
    _tmp38 = _tmp22*np.cos(th1)
    _tmp39 = _tmp24*_tmp32
    _tmp40 = _tmp39*l
    _tmp41 = np.cos(_tmp27)
    _tmp42 = l*m2
    _tmp43 = _tmp42*lc2
    _tmp44 = _tmp41*_tmp43
    _tmp45 = _tmp21*lc2
    _tmp46 = _tmp45*np.cos(th2)
    _tmp47 = 2*_tmp46
    _tmp48 = 2*_tmp38*_tmp40 + 2*_tmp39*_tmp44 + _tmp39*_tmp47
    _tmp49 = _tmp24*(_tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) + _tmp48
    _tmp50 = _tmp24*(-_tmp37 + (1/4)*m0 + (1/4)*m1 + (1/4)*m2) - _tmp48
    _tmp51 = _tmp1*_tmp23
    _tmp52 = _tmp1*_tmp30
    _tmp53 = _tmp44*_tmp5
    _tmp54 = _tmp52 + _tmp53
    _tmp55 = J2 + _tmp36
    _tmp56 = J1 + _tmp34 + _tmp35 + _tmp55
    _tmp57 = _tmp38*_tmp6 + _tmp47*_tmp5 + _tmp5*_tmp56
    _tmp58 = -_tmp51 - _tmp54 - _tmp57
    _tmp59 = _tmp46*_tmp5 + _tmp5*_tmp55
    _tmp60 = -_tmp54 - _tmp59
    _tmp61 = -_tmp52 + _tmp53
    _tmp62 = -_tmp51 + _tmp57 + _tmp61
    _tmp63 = _tmp59 + _tmp61
    _tmp64 = _tmp46 + _tmp55
    _tmp65 = th1_dot*th2_dot
    _tmp66 = _tmp28*l
    _tmp67 = 2*_tmp4
    _tmp68 = np.sin(th2)
    _tmp69 = _tmp68*l1
    _tmp70 = _tmp66*_tmp67 + _tmp67*_tmp69
    _tmp71 = -_tmp41 + _tmp70
    _tmp72 = _tmp29*_tmp71
    _tmp73 = th2_dot**2
    _tmp74 = (1/2)*_tmp73
    _tmp75 = _tmp5*th2_dot
    _tmp76 = _tmp75*theta_r_dot
    _tmp77 = _tmp29*_tmp41 + _tmp38
    _tmp78 = _tmp42 + _tmp77 + d0*m0 + l*m1
    _tmp79 = theta_l_dot*theta_r_dot
    _tmp80 = theta_r_dot**2
    _tmp81 = _tmp39*_tmp80
    _tmp82 = -2*_tmp20*_tmp22*_tmp4*l - 2*_tmp28*_tmp4*l*lc2*m2 + _tmp77
    _tmp83 = -_tmp82
    _tmp84 = th1_dot**2
    _tmp85 = (1/2)*_tmp84
    _tmp86 = _tmp5*th1_dot
    _tmp87 = _tmp86*theta_l_dot
    _tmp88 = _tmp86*theta_r_dot
    _tmp89 = _tmp41 + _tmp70
    _tmp90 = _tmp29*_tmp89
    _tmp91 = theta_l_dot**2
    _tmp92 = _tmp39*_tmp91
    _tmp93 = _tmp23*_tmp67*l + _tmp28*_tmp43*_tmp67 + _tmp77
    _tmp94 = _tmp45*_tmp68
    _tmp95 = 2*_tmp65
    _tmp96 = 2*_tmp75*theta_r_dot
    _tmp97 = 2*_tmp79
    _tmp98 = 2*_tmp88
    _tmp99 = (1/2)*_tmp25
    _tmp100 = -_tmp80 + _tmp91
    _tmp101 = _tmp40*(-_tmp80 - _tmp91 + 2*theta_l_dot*theta_r_dot)
    _tmp102 = _tmp0*_tmp101 + _tmp100*_tmp3*_tmp99
    _tmp103 = -_tmp0*_tmp100*_tmp99 + _tmp101*_tmp3
    _tmp104 = -2*_tmp24*_tmp32*theta_l_dot*theta_r_dot - 2*_tmp4*r*th1_dot*theta_l_dot + _tmp81 + _tmp84 + _tmp92 + _tmp98
    _tmp105 = -_tmp104
    _tmp106 = -_tmp104 + 2*_tmp4*r*th2_dot*theta_l_dot - _tmp73 - _tmp95 - _tmp96
    # Outputs
    _JT = np.zeros(_batch + (4, 4))
    _JT[..., 0, 0] = _tmp8
    _JT[..., 0, 1] = -_tmp10 + _tmp9
    _JT[..., 0, 2] = _tmp15 + _tmp8
    _JT[..., 0, 3] = -_tmp10 - _tmp18 + (1/2)*_tmp3*r
    _JT[..., 1, 0] = _tmp2 - _tmp7
    _JT[..., 1, 1] = _tmp19
    _JT[..., 1, 2] = (1/2)*_tmp0*r - _tmp15 - _tmp7
    _JT[..., 1, 3] = _tmp18 + _tmp19
    _JT[..., 2, 2] = -_tmp12 - _tmp14
    _JT[..., 2, 3] = _tmp16 + _tmp17
    _JT[..., 3, 2] = -_tmp14
    _JT[..., 3, 3] = _tmp17
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp26 + _tmp31 + _tmp49
    _Mr[..., 0, 1] = _tmp50
    _Mr[..., 0, 2] = _tmp58
    _Mr[..., 0, 3] = _tmp60
    _Mr[..., 1, 0] = _tmp50
    _Mr[..., 1, 1] = -_tmp26 - _tmp31 + _tmp49
    _Mr[..., 1, 2] = _tmp62
    _Mr[..., 1, 3] = _tmp63
    _Mr[..., 2, 0] = _tmp58
    _Mr[..., 2, 1] = _tmp62
    _Mr[..., 2, 2] = _tmp47 + _tmp56
    _Mr[..., 2, 3] = _tmp64
    _Mr[..., 3, 0] = _tmp60
    _Mr[..., 3, 1] = _tmp63
    _Mr[..., 3, 2] = _tmp64
    _Mr[..., 3, 3] = _tmp55
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = r*(-_tmp29*_tmp71*_tmp75*theta_l_dot + _tmp39*_tmp78*_tmp79 + _tmp65*_tmp72 + _tmp72*_tmp74 + _tmp72*_tmp76 - _tmp78*_tmp81 + _tmp82*_tmp87 + _tmp83*_tmp85 + _tmp83*_tmp88)
    _Vr[..., 1] = r*(_tmp24*_tmp32*_tmp78*theta_l_dot*theta_r_dot + _tmp4*_tmp89*lc2*m2*r*th2_dot*theta_l_dot + _tmp4*_tmp93*r*th1_dot*theta_l_dot - _tmp65*_tmp90 - _tmp74*_tmp90 - _tmp76*_tmp90 - _tmp78*_tmp92 - _tmp85*_tmp93 - _tmp88*_tmp93)
    _Vr[..., 2] = (1/2)*_tmp24*_tmp4*_tmp80*_tmp93 + (1/2)*_tmp24*_tmp4*_tmp83*_tmp91 + 2*_tmp4*_tmp68*l1*lc2*m2*r*th2_dot*theta_l_dot - _tmp40*_tmp97*(_tmp23 + _tmp30) - _tmp73*_tmp94 - _tmp94*_tmp95 - _tmp94*_tmp96
    _Vr[..., 3] = _tmp29*(-_tmp39*_tmp97*(_tmp66 + _tmp69) + _tmp69*_tmp84 - 2*_tmp69*_tmp87 + _tmp69*_tmp98 + _tmp71*_tmp91*_tmp99 + _tmp80*_tmp89*_tmp99)
    _Jdv = np.zeros(_batch + (4,))
    _Jdv[..., 0] = _tmp102
    _Jdv[..., 1] = _tmp103
    _Jdv[..., 2] = _tmp102 + _tmp105*_tmp16 + _tmp106*_tmp17
    _Jdv[..., 3] = _tmp103 + _tmp105*_tmp12 + _tmp106*_tmp14
    # _Z = _JT^-1 _Mr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(_Mr.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Z = np.zeros(_batch + (4, 4))
    _Z[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    _Z[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    _Z[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    _Z[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    _Z[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    _Z[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    _Z[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    _Z[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    _Z[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    _Z[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    _Z[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    _Z[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    _Z[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    _Z[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    _Z[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    _Z[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    _ZT = np.swapaxes(_Z, -1, -2)
    # _Mbar = _JT^-1 _ZT (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_JT.reshape(_batch + (16,)))
    _b0_0, _b0_1, _b0_2, _b0_3, _b1_0, _b1_1, _b1_2, _b1_3, _b2_0, _b2_1, _b2_2, _b2_3, _b3_0, _b3_1, _b3_2, _b3_3, = _split(_ZT.reshape(_batch + (16,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16
    _s19 = _a0_2*_a3_3
    _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16
    _s21 = _a0_2*_a1_3
    _s22 = _a0_3*_a2_2
    _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21
    _s24 = _a0_2*_a2_3
    _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24
    _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21
    _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21
    _s28 = _a0_0*_a3_3
    _s29 = _a0_1*_a3_0
    _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29
    _s31 = _a0_0*_a3_1
    _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31
    _s33 = _a0_0*_a1_1
    _s34 = _a0_1*_a2_0
    _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33
    _s36 = _a0_0*_a2_1
    _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36
    _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33
    _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _Mbar = np.zeros(_batch + (4, 4))
    _Mbar[..., 0, 0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23)
    _Mbar[..., 0, 1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23)
    _Mbar[..., 0, 2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23)
    _Mbar[..., 0, 3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23)
    _Mbar[..., 1, 0] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27)
    _Mbar[..., 1, 1] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27)
    _Mbar[..., 1, 2] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27)
    _Mbar[..., 1, 3] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27)
    _Mbar[..., 2, 0] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35)
    _Mbar[..., 2, 1] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35)
    _Mbar[..., 2, 2] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35)
    _Mbar[..., 2, 3] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35)
    _Mbar[..., 3, 0] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39)
    _Mbar[..., 3, 1] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39)
    _Mbar[..., 3, 2] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39)
    _Mbar[..., 3, 3] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39)
    # _a = _JT^-1 _Vr (adjugate over determinant)
    _a0_0, _a0_1, _a0_2, _a0_3, _a1_0, _a1_1, _a1_2, _a1_3, _a2_0, _a2_1, _a2_2, _a2_3, _a3_0, _a3_1, _a3_2, _a3_3, = _split(_JT.reshape(_batch + (16,)))
    _b0_0, _b1_0, _b2_0, _b3_0, = _split(_Vr.reshape(_batch + (4,)))
    _s0 = _a2_2*_a3_3
    _s1 = _a1_2*_a2_3
    _s2 = _a1_3*_a3_2
    _s3 = _a2_3*_a3_2
    _s4 = _a1_2*_a3_3
    _s5 = _a1_3*_a2_2
    _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5
    _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1
    _s8 = _a1_0*_a2_1
    _s9 = _a1_1*_a3_0
    _s10 = _a2_0*_a3_1
    _s11 = _a1_0*_a3_1
    _s12 = _a1_1*_a2_0
    _s13 = _a2_1*_a3_0
    _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8
    _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8
    _s16 = _a0_2*_a3_1
    _s17 = _a0_3*_a3_2
    _s18 = _a0_2*_a3_3
    _s19 = _a0_2*_a1_3
    _s20 = _a0_3*_a2_2
    _s21 = _a0_2*_a2_3
    _s22 = _a0_0*_a3_3
    _s23 = _a0_1*_a3_0
    _s24 = _a0_0*_a3_1
    _s25 = _a0_0*_a1_1
    _s26 = _a0_1*_a2_0
    _s27 = _a0_0*_a2_1
    _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15
    _inv = 1/_det
    _a = np.zeros(_batch + (4,))
    _a[..., 0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19))
    _a[..., 1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19))
    _a[..., 2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25))
    _a[..., 3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25))
    _b = np.matmul(_Mbar, _Jdv[..., None])[..., 0]
    _out = _a - _b
    # Total ops: 349
    return _out
