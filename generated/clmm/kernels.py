# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2c2e797c4eff458c8e93e46b9f2afd0f42f2e3f271f92d7c9e212de38fe6c257
# content:  sha256:1e79b4e0e983a91858cbc3ad5d4a2eb33daa64402204544a1f7c4f03bf234006
r"""Car-like (tricycle) mobile manipulator (CLMM), paper 001: NumPy kernels.

Source: paper 001 (planning and model-based control of mobile manipulators), eq. (8)-(15).
Speeds $w$: $u_1$, $u_2$ are the platform-frame velocity of $F$ of eq. (11), then the joint rates; $\omega r = \sqrt{u_1^2 + u_2^2}$ and $\gamma$ is the angle of $(u_1, u_2)$. The inputs $f_1$, $f_2$ are the platform-frame components of the ground force on the front wheel at $F$: its drive force $f_w = \tau_\omega/r$ (wheel torque $\tau_\omega$) along the wheel plane and the lateral (no-slip) reaction $f_n$ across it, $f_1 = f_w\cos\gamma - f_n\sin\gamma$, $f_2 = f_w\sin\gamma + f_n\cos\gamma$; the steering servo, which keeps the wheel plane along $(u_1, u_2)$, is what makes the lateral reaction available as $f_2$ (the steering dynamics are not modelled). Geometry (Fig. 2): $l_1 = 0.30$, $l_{c1} = 0.15$, $l_2 = 0.35$, $l_{c2} = 0.12\,\mathrm{m}$; the platform's centre of mass is the rear axle centre $G$, $d_0 = 0$ by default.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "clmm"
PARAMS = ("m0", "J0", "m1", "J1", "m2", "J2", "l1", "l2", "lc1", "lc2", "l", "r", "d0", )
DEFAULTS = np.array([50.0, 1.417, 4.0, 0.03, 3.5, 0.036, 0.3, 0.35, 0.15, 0.12, 0.3, 0.1, 0.0, ])
COORDINATES = ("x_F", "y_F", "phi", "th1", "th2", )
SPEEDS = ("u1", "u2", "th1_dot", "th2_dot", )
INPUTS = ("f_1", "f_2", "tau_1", "tau_2", )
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
    "input_matrix": {"args": ["q", "p"], "shape": [5, 4], "meaning": "input matrix E(q)", "ops": 3},
    "constraint_matrix": {"args": ["q", "p"], "shape": [1, 5], "meaning": "constraint matrix A(q)", "ops": 3},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [1], "meaning": "constraint residual A(q) q\u0027", "ops": 7},
    "null_space": {"args": ["q", "p"], "shape": [5, 4], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 4},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "reduced mass matrix S^T M S", "ops": 73},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 89},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 100},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [9], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 149},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [4], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 143},
    "observables": {"args": ["q", "eta", "p"], "shape": [19], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "wheel_base", "axle_x", "axle_y", "platform_com_x", "platform_com_y", "shoulder_x", "shoulder_y", "elbow_x", "elbow_y", "tip_x", "tip_y", "forward_speed", "yaw_rate", "wheel_radius", "front_wheel_rate", "steering_angle", "front_wheel_x", "front_wheel_y"], "blocks": {"axle": {"offset": 2, "shape": [2]}, "elbow": {"offset": 8, "shape": [2]}, "forward_speed": {"offset": 12, "shape": []}, "front_wheel": {"offset": 17, "shape": [2]}, "front_wheel_rate": {"offset": 15, "shape": []}, "heading": {"offset": 0, "shape": []}, "platform_com": {"offset": 4, "shape": [2]}, "shoulder": {"offset": 6, "shape": [2]}, "steering_angle": {"offset": 16, "shape": []}, "tip": {"offset": 10, "shape": [2]}, "wheel_base": {"offset": 1, "shape": []}, "wheel_radius": {"offset": 14, "shape": []}, "yaw_rate": {"offset": 13, "shape": []}}, "ops": 33},
    "platform_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "platform map $[\\dot x_F, \\dot y_F] = R(\\phi)\\,[u_1, u_2]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_F_dot", "y_F_dot"], "ops": 8},
    "platform_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (platform)", "ops": 3},
    "platform_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (platform)", "ops": 14},
    "platform_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (platform)", "ops": 0},
    "task_output": {"args": ["q", "eta", "p"], "shape": [8], "meaning": "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r", "entries": ["x_F", "y_F", "x_E", "y_E", "x_F_dot", "y_F_dot", "x_E_dot", "y_E_dot"], "ops": 35},
    "task_decoupling": {"args": ["q", "eta", "p"], "shape": [4, 4], "meaning": "decoupling matrix Phi (task)", "ops": 27},
    "task_drift": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "drift of y^(r) = drift + Phi u (task)", "ops": 49},
    "task_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (task)", "ops": 3},
    "task_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (task), ordered as the manifest\u0027s singular_set", "ops": 1},
    "task_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 5], "meaning": "Jacobian of the det Phi factors (task) with respect to q", "ops": 1},
    "task_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [4], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (task)", "ops": 194},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(_p)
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _p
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
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _split(_p)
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
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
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
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = -_tmp1
    _out[..., 1, 0] = _tmp1
    _out[..., 1, 1] = _tmp0
    _out[..., 3, 2] = 1
    _out[..., 4, 3] = 1
    # Total ops: 3
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(_p)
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l*phi_dot + x_F_dot*np.sin(phi) - y_F_dot*np.cos(phi)
    # Total ops: 7
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [0, 1/l, 0, 0, ], [0, 0, 1, 0, ], [0, 0, 0, 1, ], ]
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
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = -_tmp1
    _out[..., 1, 0] = _tmp1
    _out[..., 1, 1] = _tmp0
    _out[..., 2, 1] = 1/l
    _out[..., 3, 2] = 1
    _out[..., 4, 3] = 1
    # Total ops: 4
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = th1 + th2
    _tmp3 = lc2*m2
    _tmp4 = _tmp3*math.sin(_tmp2)
    _tmp5 = l1*m2
    _tmp6 = _tmp5 + lc1*m1
    _tmp7 = _tmp6*math.sin(th1)
    _tmp8 = -_tmp1*_tmp4 - _tmp1*_tmp7
    _tmp9 = -_tmp4 - _tmp7
    _tmp10 = -_tmp4
    _tmp11 = 1/l**2
    _tmp12 = lc1**2*m1
    _tmp13 = l1**2*m2
    _tmp14 = lc2**2*m2
    _tmp15 = _tmp6*math.cos(th1)
    _tmp16 = 2*_tmp1
    _tmp17 = _tmp3*math.cos(_tmp2)
    _tmp18 = _tmp5*lc2*math.cos(th2)
    _tmp19 = 2*_tmp18
    _tmp20 = J2 + _tmp14
    _tmp21 = J1 + _tmp12 + _tmp13 + _tmp20
    _tmp22 = _tmp1*_tmp21 + _tmp15 + _tmp16*_tmp18 + _tmp17
    _tmp23 = _tmp1*_tmp18 + _tmp1*_tmp20 + _tmp17
    _tmp24 = _tmp18 + _tmp20
    _out = [[_tmp0 + m0, _tmp8, _tmp9, _tmp10, ], [_tmp8, J0*_tmp11 + J1*_tmp11 + J2*_tmp11 + _tmp0 + _tmp11*_tmp12 + _tmp11*_tmp13 + _tmp11*_tmp14 + _tmp11*_tmp19 + _tmp11*d0**2*m0 + _tmp15*_tmp16 + _tmp16*_tmp17, _tmp22, _tmp23, ], [_tmp9, _tmp22, _tmp19 + _tmp21, _tmp24, ], [_tmp10, _tmp23, _tmp24, _tmp20, ], ]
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
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(_p)
    # Intermediate terms (25)
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = th1 + th2
    _tmp3 = lc2*m2
    _tmp4 = _tmp3*np.sin(_tmp2)
    _tmp5 = l1*m2
    _tmp6 = _tmp5 + lc1*m1
    _tmp7 = _tmp6*np.sin(th1)
    _tmp8 = -_tmp1*_tmp4 - _tmp1*_tmp7
    _tmp9 = -_tmp4 - _tmp7
    _tmp10 = -_tmp4
    _tmp11 = 1/l**2
    _tmp12 = lc1**2*m1
    _tmp13 = l1**2*m2
    _tmp14 = lc2**2*m2
    _tmp15 = _tmp6*np.cos(th1)
    _tmp16 = 2*_tmp1
    _tmp17 = _tmp3*np.cos(_tmp2)
    _tmp18 = _tmp5*lc2*np.cos(th2)
    _tmp19 = 2*_tmp18
    _tmp20 = J2 + _tmp14
    _tmp21 = J1 + _tmp12 + _tmp13 + _tmp20
    _tmp22 = _tmp1*_tmp21 + _tmp15 + _tmp16*_tmp18 + _tmp17
    _tmp23 = _tmp1*_tmp18 + _tmp1*_tmp20 + _tmp17
    _tmp24 = _tmp18 + _tmp20
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp0 + m0
    _out[..., 0, 1] = _tmp8
    _out[..., 0, 2] = _tmp9
    _out[..., 0, 3] = _tmp10
    _out[..., 1, 0] = _tmp8
    _out[..., 1, 1] = J0*_tmp11 + J1*_tmp11 + J2*_tmp11 + _tmp0 + _tmp11*_tmp12 + _tmp11*_tmp13 + _tmp11*_tmp14 + _tmp11*_tmp19 + _tmp11*d0**2*m0 + _tmp15*_tmp16 + _tmp16*_tmp17
    _out[..., 1, 2] = _tmp22
    _out[..., 1, 3] = _tmp23
    _out[..., 2, 0] = _tmp9
    _out[..., 2, 1] = _tmp22
    _out[..., 2, 2] = _tmp19 + _tmp21
    _out[..., 2, 3] = _tmp24
    _out[..., 3, 0] = _tmp10
    _out[..., 3, 1] = _tmp23
    _out[..., 3, 2] = _tmp24
    _out[..., 3, 3] = _tmp20
    # Total ops: 73
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = th2_dot**2
    _tmp1 = th1 + th2
    _tmp2 = math.cos(_tmp1)
    _tmp3 = lc2*m2
    _tmp4 = _tmp2*_tmp3
    _tmp5 = 2*th1_dot
    _tmp6 = _tmp5*th2_dot
    _tmp7 = 1/l
    _tmp8 = _tmp4*_tmp7
    _tmp9 = 2*th2_dot
    _tmp10 = th1_dot**2
    _tmp11 = l1*m2
    _tmp12 = _tmp11 + lc1*m1
    _tmp13 = _tmp12*math.cos(th1)
    _tmp14 = _tmp13 + _tmp4
    _tmp15 = _tmp7*u2
    _tmp16 = _tmp15*_tmp5
    _tmp17 = _tmp13*_tmp7 + _tmp7*d0*m0 + _tmp8 + m1 + m2
    _tmp18 = u2**2
    _tmp19 = _tmp18*_tmp7
    _tmp20 = math.sin(_tmp1)
    _tmp21 = math.sin(th2)
    _tmp22 = _tmp21*l1
    _tmp23 = _tmp22*_tmp7
    _tmp24 = _tmp20 + _tmp23
    _tmp25 = _tmp24*_tmp3
    _tmp26 = _tmp15*_tmp9
    _tmp27 = _tmp12*math.sin(th1) + _tmp20*_tmp3
    _tmp28 = _tmp11*_tmp21*lc2
    _out = [-_tmp0*_tmp4 - _tmp10*_tmp14 - _tmp14*_tmp16 - _tmp17*_tmp19 - _tmp4*_tmp6 - _tmp8*_tmp9*u2, -_tmp0*_tmp25 - _tmp10*_tmp27 - _tmp16*_tmp27 + _tmp17*_tmp7*u1*u2 - _tmp25*_tmp26 - _tmp25*_tmp6, -_tmp0*_tmp28 + _tmp14*_tmp7*u1*u2 + _tmp18*_tmp27*_tmp7 - _tmp26*_tmp28 - _tmp28*_tmp6, _tmp3*(_tmp10*_tmp22 + _tmp15*_tmp2*u1 + _tmp19*_tmp24 + _tmp23*_tmp5*u2), ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    m0, _, m1, _, m2, _, l1, _, lc1, lc2, l, _, d0, = _split(_p)
    # Intermediate terms (29)
    _tmp0 = th2_dot**2
    _tmp1 = th1 + th2
    _tmp2 = np.cos(_tmp1)
    _tmp3 = lc2*m2
    _tmp4 = _tmp2*_tmp3
    _tmp5 = 2*th1_dot
    _tmp6 = _tmp5*th2_dot
    _tmp7 = 1/l
    _tmp8 = _tmp4*_tmp7
    _tmp9 = 2*th2_dot
    _tmp10 = th1_dot**2
    _tmp11 = l1*m2
    _tmp12 = _tmp11 + lc1*m1
    _tmp13 = _tmp12*np.cos(th1)
    _tmp14 = _tmp13 + _tmp4
    _tmp15 = _tmp7*u2
    _tmp16 = _tmp15*_tmp5
    _tmp17 = _tmp13*_tmp7 + _tmp7*d0*m0 + _tmp8 + m1 + m2
    _tmp18 = u2**2
    _tmp19 = _tmp18*_tmp7
    _tmp20 = np.sin(_tmp1)
    _tmp21 = np.sin(th2)
    _tmp22 = _tmp21*l1
    _tmp23 = _tmp22*_tmp7
    _tmp24 = _tmp20 + _tmp23
    _tmp25 = _tmp24*_tmp3
    _tmp26 = _tmp15*_tmp9
    _tmp27 = _tmp12*np.sin(th1) + _tmp20*_tmp3
    _tmp28 = _tmp11*_tmp21*lc2
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = -_tmp0*_tmp4 - _tmp10*_tmp14 - _tmp14*_tmp16 - _tmp17*_tmp19 - _tmp4*_tmp6 - _tmp8*_tmp9*u2
    _out[..., 1] = -_tmp0*_tmp25 - _tmp10*_tmp27 - _tmp16*_tmp27 + _tmp17*_tmp7*u1*u2 - _tmp25*_tmp26 - _tmp25*_tmp6
    _out[..., 2] = -_tmp0*_tmp28 + _tmp14*_tmp7*u1*u2 + _tmp18*_tmp27*_tmp7 - _tmp26*_tmp28 - _tmp28*_tmp6
    _out[..., 3] = _tmp3*(_tmp10*_tmp22 + _tmp15*_tmp2*u1 + _tmp19*_tmp24 + _tmp23*_tmp5*u2)
    # Total ops: 89
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = th1 + th2
    _tmp2 = lc2*m2
    _tmp3 = _tmp2*math.sin(_tmp1)
    _tmp4 = lc2**2*m2
    _tmp5 = J2 + _tmp4
    _tmp6 = l1*m2
    _tmp7 = _tmp6*lc2*math.cos(th2)
    _tmp8 = _tmp6 + lc1*m1
    _tmp9 = u1*(_tmp3 + _tmp8*math.sin(th1))
    _tmp10 = 1/l
    _tmp11 = 2*_tmp7
    _tmp12 = lc1**2*m1
    _tmp13 = l1**2*m2
    _tmp14 = J1 + _tmp12 + _tmp13 + _tmp5
    _tmp15 = _tmp2*math.cos(_tmp1)
    _tmp16 = _tmp8*math.cos(th1)
    _tmp17 = 2*_tmp10
    _tmp18 = 1/l**2
    _out = [-_tmp10*_tmp9*u2 - _tmp3*th2_dot*u1 + (1/2)*_tmp5*th2_dot**2 - _tmp9*th1_dot + (1/2)*th1_dot**2*(_tmp11 + _tmp14) + th1_dot*th2_dot*(_tmp5 + _tmp7) + th1_dot*u2*(_tmp10*_tmp14 + _tmp15 + _tmp16 + _tmp17*_tmp7) + th2_dot*u2*(_tmp10*_tmp5 + _tmp10*_tmp7 + _tmp15) + (1/2)*u1**2*(_tmp0 + m0) + (1/2)*u2**2*(J0*_tmp18 + J1*_tmp18 + J2*_tmp18 + _tmp0 + _tmp11*_tmp18 + _tmp12*_tmp18 + _tmp13*_tmp18 + _tmp15*_tmp17 + _tmp16*_tmp17 + _tmp18*_tmp4 + _tmp18*d0**2*m0), ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(_p)
    # Intermediate terms (19)
    _tmp0 = m1 + m2
    _tmp1 = th1 + th2
    _tmp2 = lc2*m2
    _tmp3 = _tmp2*np.sin(_tmp1)
    _tmp4 = lc2**2*m2
    _tmp5 = J2 + _tmp4
    _tmp6 = l1*m2
    _tmp7 = _tmp6*lc2*np.cos(th2)
    _tmp8 = _tmp6 + lc1*m1
    _tmp9 = u1*(_tmp3 + _tmp8*np.sin(th1))
    _tmp10 = 1/l
    _tmp11 = 2*_tmp7
    _tmp12 = lc1**2*m1
    _tmp13 = l1**2*m2
    _tmp14 = J1 + _tmp12 + _tmp13 + _tmp5
    _tmp15 = _tmp2*np.cos(_tmp1)
    _tmp16 = _tmp8*np.cos(th1)
    _tmp17 = 2*_tmp10
    _tmp18 = 1/l**2
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -_tmp10*_tmp9*u2 - _tmp3*th2_dot*u1 + (1/2)*_tmp5*th2_dot**2 - _tmp9*th1_dot + (1/2)*th1_dot**2*(_tmp11 + _tmp14) + th1_dot*th2_dot*(_tmp5 + _tmp7) + th1_dot*u2*(_tmp10*_tmp14 + _tmp15 + _tmp16 + _tmp17*_tmp7) + th2_dot*u2*(_tmp10*_tmp5 + _tmp10*_tmp7 + _tmp15) + (1/2)*u1**2*(_tmp0 + m0) + (1/2)*u2**2*(J0*_tmp18 + J1*_tmp18 + J2*_tmp18 + _tmp0 + _tmp11*_tmp18 + _tmp12*_tmp18 + _tmp13*_tmp18 + _tmp15*_tmp17 + _tmp16*_tmp17 + _tmp18*_tmp4 + _tmp18*d0**2*m0)
    # Total ops: 100
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/l
    _tmp3 = _tmp2*u2
    _tmp4 = m1 + m2
    _tmp5 = th1 + th2
    _tmp6 = math.sin(_tmp5)
    _tmp7 = lc2*m2
    _tmp8 = _tmp6*_tmp7
    _tmp9 = l1*m2
    _tmp10 = _tmp9 + lc1*m1
    _tmp11 = _tmp10*math.sin(th1)
    _tmp12 = -_tmp11*_tmp2 - _tmp2*_tmp8
    _tmp13 = _tmp11 + _tmp8
    _tmp14 = -_tmp13
    _tmp15 = -_tmp8
    _tmp16 = 1/l**2
    _tmp17 = lc1**2*m1
    _tmp18 = l1**2*m2
    _tmp19 = lc2**2*m2
    _tmp20 = _tmp10*math.cos(th1)
    _tmp21 = _tmp2*_tmp20
    _tmp22 = math.cos(_tmp5)
    _tmp23 = _tmp22*_tmp7
    _tmp24 = _tmp2*_tmp23
    _tmp25 = _tmp9*lc2
    _tmp26 = _tmp25*math.cos(th2)
    _tmp27 = 2*_tmp26
    _tmp28 = J2 + _tmp19
    _tmp29 = J1 + _tmp17 + _tmp18 + _tmp28
    _tmp30 = _tmp2*_tmp26
    _tmp31 = _tmp20 + _tmp23
    _tmp32 = _tmp2*_tmp29 + 2*_tmp30 + _tmp31
    _tmp33 = _tmp2*_tmp28 + _tmp23 + _tmp30
    _tmp34 = _tmp26 + _tmp28
    _tmp35 = th2_dot**2
    _tmp36 = 2*th1_dot
    _tmp37 = _tmp36*th2_dot
    _tmp38 = 2*_tmp3*th2_dot
    _tmp39 = th1_dot**2
    _tmp40 = _tmp3*_tmp36
    _tmp41 = _tmp2*d0*m0 + _tmp21 + _tmp24 + _tmp4
    _tmp42 = u2**2
    _tmp43 = _tmp2*_tmp42
    _tmp44 = math.sin(th2)
    _tmp45 = _tmp44*l1
    _tmp46 = _tmp2*_tmp45 + _tmp6
    _tmp47 = _tmp46*_tmp7
    _tmp48 = _tmp25*_tmp44
    _qdot = [_tmp0*u1 - _tmp1*u2, _tmp0*u2 + _tmp1*u1, _tmp3, th1_dot, th2_dot, ]
    _Mr = [[_tmp4 + m0, _tmp12, _tmp14, _tmp15, ], [_tmp12, J0*_tmp16 + J1*_tmp16 + J2*_tmp16 + _tmp16*_tmp17 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp27 + _tmp16*d0**2*m0 + 2*_tmp21 + 2*_tmp24 + _tmp4, _tmp32, _tmp33, ], [_tmp14, _tmp32, _tmp27 + _tmp29, _tmp34, ], [_tmp15, _tmp33, _tmp34, _tmp28, ], ]
    _Vr = [-_tmp23*_tmp35 - _tmp23*_tmp37 - _tmp23*_tmp38 - _tmp31*_tmp39 - _tmp31*_tmp40 - _tmp41*_tmp43, -_tmp13*_tmp39 - _tmp13*_tmp40 + _tmp2*_tmp41*u1*u2 - _tmp35*_tmp47 - _tmp37*_tmp47 - _tmp38*_tmp47, _tmp13*_tmp2*_tmp42 + _tmp2*_tmp31*u1*u2 - _tmp35*_tmp48 - _tmp37*_tmp48 - _tmp38*_tmp48, _tmp7*(_tmp22*_tmp3*u1 + _tmp39*_tmp45 + _tmp40*_tmp45 + _tmp43*_tmp46), ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(_p)
    # Intermediate terms (49)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = _tmp2*u2
    _tmp4 = m1 + m2
    _tmp5 = th1 + th2
    _tmp6 = np.sin(_tmp5)
    _tmp7 = lc2*m2
    _tmp8 = _tmp6*_tmp7
    _tmp9 = l1*m2
    _tmp10 = _tmp9 + lc1*m1
    _tmp11 = _tmp10*np.sin(th1)
    _tmp12 = -_tmp11*_tmp2 - _tmp2*_tmp8
    _tmp13 = _tmp11 + _tmp8
    _tmp14 = -_tmp13
    _tmp15 = -_tmp8
    _tmp16 = 1/l**2
    _tmp17 = lc1**2*m1
    _tmp18 = l1**2*m2
    _tmp19 = lc2**2*m2
    _tmp20 = _tmp10*np.cos(th1)
    _tmp21 = _tmp2*_tmp20
    _tmp22 = np.cos(_tmp5)
    _tmp23 = _tmp22*_tmp7
    _tmp24 = _tmp2*_tmp23
    _tmp25 = _tmp9*lc2
    _tmp26 = _tmp25*np.cos(th2)
    _tmp27 = 2*_tmp26
    _tmp28 = J2 + _tmp19
    _tmp29 = J1 + _tmp17 + _tmp18 + _tmp28
    _tmp30 = _tmp2*_tmp26
    _tmp31 = _tmp20 + _tmp23
    _tmp32 = _tmp2*_tmp29 + 2*_tmp30 + _tmp31
    _tmp33 = _tmp2*_tmp28 + _tmp23 + _tmp30
    _tmp34 = _tmp26 + _tmp28
    _tmp35 = th2_dot**2
    _tmp36 = 2*th1_dot
    _tmp37 = _tmp36*th2_dot
    _tmp38 = 2*_tmp3*th2_dot
    _tmp39 = th1_dot**2
    _tmp40 = _tmp3*_tmp36
    _tmp41 = _tmp2*d0*m0 + _tmp21 + _tmp24 + _tmp4
    _tmp42 = u2**2
    _tmp43 = _tmp2*_tmp42
    _tmp44 = np.sin(th2)
    _tmp45 = _tmp44*l1
    _tmp46 = _tmp2*_tmp45 + _tmp6
    _tmp47 = _tmp46*_tmp7
    _tmp48 = _tmp25*_tmp44
    # Outputs
    _qdot = np.zeros(_batch + (5,))
    _qdot[..., 0] = _tmp0*u1 - _tmp1*u2
    _qdot[..., 1] = _tmp0*u2 + _tmp1*u1
    _qdot[..., 2] = _tmp3
    _qdot[..., 3] = th1_dot
    _qdot[..., 4] = th2_dot
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp4 + m0
    _Mr[..., 0, 1] = _tmp12
    _Mr[..., 0, 2] = _tmp14
    _Mr[..., 0, 3] = _tmp15
    _Mr[..., 1, 0] = _tmp12
    _Mr[..., 1, 1] = J0*_tmp16 + J1*_tmp16 + J2*_tmp16 + _tmp16*_tmp17 + _tmp16*_tmp18 + _tmp16*_tmp19 + _tmp16*_tmp27 + _tmp16*d0**2*m0 + 2*_tmp21 + 2*_tmp24 + _tmp4
    _Mr[..., 1, 2] = _tmp32
    _Mr[..., 1, 3] = _tmp33
    _Mr[..., 2, 0] = _tmp14
    _Mr[..., 2, 1] = _tmp32
    _Mr[..., 2, 2] = _tmp27 + _tmp29
    _Mr[..., 2, 3] = _tmp34
    _Mr[..., 3, 0] = _tmp15
    _Mr[..., 3, 1] = _tmp33
    _Mr[..., 3, 2] = _tmp34
    _Mr[..., 3, 3] = _tmp28
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = -_tmp23*_tmp35 - _tmp23*_tmp37 - _tmp23*_tmp38 - _tmp31*_tmp39 - _tmp31*_tmp40 - _tmp41*_tmp43
    _Vr[..., 1] = -_tmp13*_tmp39 - _tmp13*_tmp40 + _tmp2*_tmp41*u1*u2 - _tmp35*_tmp47 - _tmp37*_tmp47 - _tmp38*_tmp47
    _Vr[..., 2] = _tmp13*_tmp2*_tmp42 + _tmp2*_tmp31*u1*u2 - _tmp35*_tmp48 - _tmp37*_tmp48 - _tmp38*_tmp48
    _Vr[..., 3] = _tmp7*(_tmp22*_tmp3*u1 + _tmp39*_tmp45 + _tmp40*_tmp45 + _tmp43*_tmp46)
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
    # Total ops: 149
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _p
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = th1 + th2
    _tmp3 = math.sin(_tmp2)
    _tmp4 = lc2*m2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = l1*m2
    _tmp7 = _tmp6 + lc1*m1
    _tmp8 = _tmp7*math.sin(th1)
    _tmp9 = -_tmp1*_tmp5 - _tmp1*_tmp8
    _tmp10 = _tmp5 + _tmp8
    _tmp11 = -_tmp10
    _tmp12 = -_tmp5
    _tmp13 = 1/l**2
    _tmp14 = lc1**2*m1
    _tmp15 = l1**2*m2
    _tmp16 = lc2**2*m2
    _tmp17 = _tmp7*math.cos(th1)
    _tmp18 = _tmp1*_tmp17
    _tmp19 = math.cos(_tmp2)
    _tmp20 = _tmp19*_tmp4
    _tmp21 = _tmp1*_tmp20
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp6*lc2
    _tmp24 = _tmp23*math.cos(th2)
    _tmp25 = 2*_tmp24
    _tmp26 = J2 + _tmp16
    _tmp27 = J1 + _tmp14 + _tmp15 + _tmp26
    _tmp28 = _tmp1*_tmp24
    _tmp29 = _tmp17 + _tmp20
    _tmp30 = _tmp1*_tmp27 + 2*_tmp28 + _tmp29
    _tmp31 = _tmp1*_tmp26 + _tmp20 + _tmp28
    _tmp32 = _tmp24 + _tmp26
    _tmp33 = th2_dot**2
    _tmp34 = 2*th1_dot
    _tmp35 = _tmp34*th2_dot
    _tmp36 = th1_dot**2
    _tmp37 = _tmp1*u2
    _tmp38 = _tmp34*_tmp37
    _tmp39 = _tmp0 + _tmp1*d0*m0 + _tmp18 + _tmp21
    _tmp40 = u2**2
    _tmp41 = _tmp1*_tmp40
    _tmp42 = math.sin(th2)
    _tmp43 = _tmp42*l1
    _tmp44 = _tmp1*_tmp43
    _tmp45 = _tmp3 + _tmp44
    _tmp46 = _tmp4*_tmp45
    _tmp47 = 2*_tmp37*th2_dot
    _tmp48 = _tmp23*_tmp42
    _Mr = [[_tmp0 + m0, _tmp9, _tmp11, _tmp12, ], [_tmp9, J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp0 + _tmp13*_tmp14 + _tmp13*_tmp15 + _tmp13*_tmp16 + _tmp13*_tmp25 + _tmp13*d0**2*m0 + 2*_tmp18 + _tmp22, _tmp30, _tmp31, ], [_tmp11, _tmp30, _tmp25 + _tmp27, _tmp32, ], [_tmp12, _tmp31, _tmp32, _tmp26, ], ]
    _Vr = [-_tmp20*_tmp33 - _tmp20*_tmp35 - _tmp22*th2_dot*u2 - _tmp29*_tmp36 - _tmp29*_tmp38 - _tmp39*_tmp41, _tmp1*_tmp39*u1*u2 - _tmp10*_tmp36 - _tmp10*_tmp38 - _tmp33*_tmp46 - _tmp35*_tmp46 - _tmp46*_tmp47, _tmp1*_tmp10*_tmp40 + _tmp1*_tmp29*u1*u2 - _tmp33*_tmp48 - _tmp35*_tmp48 - _tmp47*_tmp48, _tmp4*(_tmp19*_tmp37*u1 + _tmp34*_tmp44*u2 + _tmp36*_tmp43 + _tmp41*_tmp45), ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, _, lc1, lc2, l, _, d0, = _split(_p)
    # Intermediate terms (49)
    _tmp0 = m1 + m2
    _tmp1 = 1/l
    _tmp2 = th1 + th2
    _tmp3 = np.sin(_tmp2)
    _tmp4 = lc2*m2
    _tmp5 = _tmp3*_tmp4
    _tmp6 = l1*m2
    _tmp7 = _tmp6 + lc1*m1
    _tmp8 = _tmp7*np.sin(th1)
    _tmp9 = -_tmp1*_tmp5 - _tmp1*_tmp8
    _tmp10 = _tmp5 + _tmp8
    _tmp11 = -_tmp10
    _tmp12 = -_tmp5
    _tmp13 = 1/l**2
    _tmp14 = lc1**2*m1
    _tmp15 = l1**2*m2
    _tmp16 = lc2**2*m2
    _tmp17 = _tmp7*np.cos(th1)
    _tmp18 = _tmp1*_tmp17
    _tmp19 = np.cos(_tmp2)
    _tmp20 = _tmp19*_tmp4
    _tmp21 = _tmp1*_tmp20
    _tmp22 = 2*_tmp21
    _tmp23 = _tmp6*lc2
    _tmp24 = _tmp23*np.cos(th2)
    _tmp25 = 2*_tmp24
    _tmp26 = J2 + _tmp16
    _tmp27 = J1 + _tmp14 + _tmp15 + _tmp26
    _tmp28 = _tmp1*_tmp24
    _tmp29 = _tmp17 + _tmp20
    _tmp30 = _tmp1*_tmp27 + 2*_tmp28 + _tmp29
    _tmp31 = _tmp1*_tmp26 + _tmp20 + _tmp28
    _tmp32 = _tmp24 + _tmp26
    _tmp33 = th2_dot**2
    _tmp34 = 2*th1_dot
    _tmp35 = _tmp34*th2_dot
    _tmp36 = th1_dot**2
    _tmp37 = _tmp1*u2
    _tmp38 = _tmp34*_tmp37
    _tmp39 = _tmp0 + _tmp1*d0*m0 + _tmp18 + _tmp21
    _tmp40 = u2**2
    _tmp41 = _tmp1*_tmp40
    _tmp42 = np.sin(th2)
    _tmp43 = _tmp42*l1
    _tmp44 = _tmp1*_tmp43
    _tmp45 = _tmp3 + _tmp44
    _tmp46 = _tmp4*_tmp45
    _tmp47 = 2*_tmp37*th2_dot
    _tmp48 = _tmp23*_tmp42
    # Outputs
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp0 + m0
    _Mr[..., 0, 1] = _tmp9
    _Mr[..., 0, 2] = _tmp11
    _Mr[..., 0, 3] = _tmp12
    _Mr[..., 1, 0] = _tmp9
    _Mr[..., 1, 1] = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp0 + _tmp13*_tmp14 + _tmp13*_tmp15 + _tmp13*_tmp16 + _tmp13*_tmp25 + _tmp13*d0**2*m0 + 2*_tmp18 + _tmp22
    _Mr[..., 1, 2] = _tmp30
    _Mr[..., 1, 3] = _tmp31
    _Mr[..., 2, 0] = _tmp11
    _Mr[..., 2, 1] = _tmp30
    _Mr[..., 2, 2] = _tmp25 + _tmp27
    _Mr[..., 2, 3] = _tmp32
    _Mr[..., 3, 0] = _tmp12
    _Mr[..., 3, 1] = _tmp31
    _Mr[..., 3, 2] = _tmp32
    _Mr[..., 3, 3] = _tmp26
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = -_tmp20*_tmp33 - _tmp20*_tmp35 - _tmp22*th2_dot*u2 - _tmp29*_tmp36 - _tmp29*_tmp38 - _tmp39*_tmp41
    _Vr[..., 1] = _tmp1*_tmp39*u1*u2 - _tmp10*_tmp36 - _tmp10*_tmp38 - _tmp33*_tmp46 - _tmp35*_tmp46 - _tmp46*_tmp47
    _Vr[..., 2] = _tmp1*_tmp10*_tmp40 + _tmp1*_tmp29*u1*u2 - _tmp33*_tmp48 - _tmp35*_tmp48 - _tmp47*_tmp48
    _Vr[..., 3] = _tmp4*(_tmp19*_tmp37*u1 + _tmp34*_tmp44*u2 + _tmp36*_tmp43 + _tmp41*_tmp45)
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 143
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = _q
    u1, u2, _, _, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, r, d0, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = -d0 + l
    _tmp3 = phi + th1
    _tmp4 = l1*math.cos(_tmp3) + x_F
    _tmp5 = l1*math.sin(_tmp3) + y_F
    _tmp6 = _tmp3 + th2
    _out = [phi, l, -_tmp0*l + x_F, -_tmp1*l + y_F, -_tmp0*_tmp2 + x_F, -_tmp1*_tmp2 + y_F, x_F, y_F, _tmp4, _tmp5, _tmp4 + l2*math.cos(_tmp6), _tmp5 + l2*math.sin(_tmp6), u1, u2/l, r, math.sqrt(u1**2 + u2**2)/r, math.atan2(u2, u1), x_F, y_F, ]
    return _out


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 19).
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
    u1, u2, _, _, = _split(_eta)
    _, _, _, _, _, _, l1, l2, _, _, l, r, d0, = _split(_p)
    # Intermediate terms (7)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = -d0 + l
    _tmp3 = phi + th1
    _tmp4 = l1*np.cos(_tmp3) + x_F
    _tmp5 = l1*np.sin(_tmp3) + y_F
    _tmp6 = _tmp3 + th2
    # Outputs
    _out = np.zeros(_batch + (19,))
    _out[..., 0] = phi
    _out[..., 1] = l
    _out[..., 2] = -_tmp0*l + x_F
    _out[..., 3] = -_tmp1*l + y_F
    _out[..., 4] = -_tmp0*_tmp2 + x_F
    _out[..., 5] = -_tmp1*_tmp2 + y_F
    _out[..., 6] = x_F
    _out[..., 7] = y_F
    _out[..., 8] = _tmp4
    _out[..., 9] = _tmp5
    _out[..., 10] = _tmp4 + l2*np.cos(_tmp6)
    _out[..., 11] = _tmp5 + l2*np.sin(_tmp6)
    _out[..., 12] = u1
    _out[..., 13] = u2/l
    _out[..., 14] = r
    _out[..., 15] = np.sqrt(u1**2 + u2**2)/r
    _out[..., 16] = np.arctan2(u2, u1)
    _out[..., 17] = x_F
    _out[..., 18] = y_F
    # Total ops: 33
    return _out


def _platform_output_single(_q, _eta, _p):
    """platform_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, _, _, = _q
    u1, u2, _, _, = _eta
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out = [x_F, y_F, _tmp0*u1 - _tmp1*u2, _tmp0*u2 + _tmp1*u1, ]
    return _out


def platform_output(q, eta, p):
    r"""Platform map $[\dot x_F, \dot y_F] = R(\phi)\,[u_1, u_2]$: outputs and derivatives below r.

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
    u1, u2, _, _, = _split(_eta)
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = x_F
    _out[..., 1] = y_F
    _out[..., 2] = _tmp0*u1 - _tmp1*u2
    _out[..., 3] = _tmp0*u2 + _tmp1*u1
    # Total ops: 8
    return _out


def _platform_decoupling_single(_q, _eta, _p):
    """platform_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _out = [[_tmp0, -_tmp1, ], [_tmp1, _tmp0, ], ]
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
    # Intermediate terms (2)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = -_tmp1
    _out[..., 1, 0] = _tmp1
    _out[..., 1, 1] = _tmp0
    # Total ops: 3
    return _out


def _platform_drift_single(_q, _eta, _p):
    """platform_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, _, _, = _q
    u1, u2, _, _, = _eta
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _p
    _tmp0 = math.sin(phi)
    _tmp1 = 1/l
    _tmp2 = _tmp1*u1*u2
    _tmp3 = math.cos(phi)
    _tmp4 = _tmp1*u2**2
    _out = [-_tmp0*_tmp2 - _tmp3*_tmp4, -_tmp0*_tmp4 + _tmp2*_tmp3, ]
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
    u1, u2, _, _, = _split(_eta)
    _, _, _, _, _, _, _, _, _, _, l, _, _, = _split(_p)
    # Intermediate terms (5)
    _tmp0 = np.sin(phi)
    _tmp1 = 1/l
    _tmp2 = _tmp1*u1*u2
    _tmp3 = np.cos(phi)
    _tmp4 = _tmp1*u2**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*_tmp2 - _tmp3*_tmp4
    _out[..., 1] = -_tmp0*_tmp4 + _tmp2*_tmp3
    # Total ops: 14
    return _out


def _platform_det_decoupling_single(_q, _eta, _p):
    """platform_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _out = [1, ]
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
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = 1
    # Total ops: 0
    return _out[..., 0]


def _task_output_single(_q, _eta, _p):
    """task_output for one state, arguments as lists of floats (same CSE as below)."""
    x_F, y_F, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
    _tmp0 = phi + th1
    _tmp1 = l1*math.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*math.cos(_tmp2)
    _tmp4 = l1*math.sin(_tmp0)
    _tmp5 = l2*math.sin(_tmp2)
    _tmp6 = math.cos(phi)
    _tmp7 = math.sin(phi)
    _tmp8 = _tmp7*u2
    _tmp9 = _tmp6*u2 + _tmp7*u1
    _tmp10 = th1_dot + u2/l
    _tmp11 = _tmp10 + th2_dot
    _out = [x_F, y_F, _tmp1 + _tmp3 + x_F, _tmp4 + _tmp5 + y_F, _tmp6*u1 - _tmp8, _tmp9, -_tmp10*_tmp4 - _tmp11*_tmp5 + _tmp6*u1 - _tmp8, _tmp1*_tmp10 + _tmp11*_tmp3 + _tmp9, ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(_p)
    # Intermediate terms (12)
    _tmp0 = phi + th1
    _tmp1 = l1*np.cos(_tmp0)
    _tmp2 = _tmp0 + th2
    _tmp3 = l2*np.cos(_tmp2)
    _tmp4 = l1*np.sin(_tmp0)
    _tmp5 = l2*np.sin(_tmp2)
    _tmp6 = np.cos(phi)
    _tmp7 = np.sin(phi)
    _tmp8 = _tmp7*u2
    _tmp9 = _tmp6*u2 + _tmp7*u1
    _tmp10 = th1_dot + u2/l
    _tmp11 = _tmp10 + th2_dot
    # Outputs
    _out = np.zeros(_batch + (8,))
    _out[..., 0] = x_F
    _out[..., 1] = y_F
    _out[..., 2] = _tmp1 + _tmp3 + x_F
    _out[..., 3] = _tmp4 + _tmp5 + y_F
    _out[..., 4] = _tmp6*u1 - _tmp8
    _out[..., 5] = _tmp9
    _out[..., 6] = -_tmp10*_tmp4 - _tmp11*_tmp5 + _tmp6*u1 - _tmp8
    _out[..., 7] = _tmp1*_tmp10 + _tmp11*_tmp3 + _tmp9
    # Total ops: 35
    return _out


def _task_decoupling_single(_q, _eta, _p):
    """task_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*math.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*math.sin(_tmp5)
    _tmp7 = l1*math.cos(_tmp3)
    _tmp8 = l2*math.cos(_tmp5)
    _out = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [_tmp0, -_tmp1 - _tmp2*_tmp4 - _tmp2*_tmp6, -_tmp4 - _tmp6, -_tmp6, ], [_tmp1, _tmp0 + _tmp2*_tmp7 + _tmp2*_tmp8, _tmp7 + _tmp8, _tmp8, ], ]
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
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(_p)
    # Intermediate terms (9)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*np.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*np.sin(_tmp5)
    _tmp7 = l1*np.cos(_tmp3)
    _tmp8 = l2*np.cos(_tmp5)
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = -_tmp1
    _out[..., 1, 0] = _tmp1
    _out[..., 1, 1] = _tmp0
    _out[..., 2, 0] = _tmp0
    _out[..., 2, 1] = -_tmp1 - _tmp2*_tmp4 - _tmp2*_tmp6
    _out[..., 2, 2] = -_tmp4 - _tmp6
    _out[..., 2, 3] = -_tmp6
    _out[..., 3, 0] = _tmp1
    _out[..., 3, 1] = _tmp0 + _tmp2*_tmp7 + _tmp2*_tmp8
    _out[..., 3, 2] = _tmp7 + _tmp8
    _out[..., 3, 3] = _tmp8
    # Total ops: 27
    return _out


def _task_drift_single(_q, _eta, _p):
    """task_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _p
    _tmp0 = math.sin(phi)
    _tmp1 = 1/l
    _tmp2 = _tmp1*u2
    _tmp3 = _tmp2*u1
    _tmp4 = math.cos(phi)
    _tmp5 = u2**2
    _tmp6 = _tmp1*_tmp5
    _tmp7 = _tmp0*_tmp3 + _tmp4*_tmp6
    _tmp8 = _tmp0*_tmp6
    _tmp9 = phi + th1
    _tmp10 = 2*th1_dot
    _tmp11 = _tmp10*_tmp2 + _tmp5/l**2 + th1_dot**2
    _tmp12 = _tmp11*l1
    _tmp13 = _tmp9 + th2
    _tmp14 = l2*(_tmp10*th2_dot + _tmp11 + 2*_tmp2*th2_dot + th2_dot**2)
    _out = [-_tmp7, _tmp3*_tmp4 - _tmp8, -_tmp12*math.cos(_tmp9) - _tmp14*math.cos(_tmp13) - _tmp7, _tmp1*_tmp4*u1*u2 - _tmp12*math.sin(_tmp9) - _tmp14*math.sin(_tmp13) - _tmp8, ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    _, _, _, _, _, _, l1, l2, _, _, l, _, _, = _split(_p)
    # Intermediate terms (15)
    _tmp0 = np.sin(phi)
    _tmp1 = 1/l
    _tmp2 = _tmp1*u2
    _tmp3 = _tmp2*u1
    _tmp4 = np.cos(phi)
    _tmp5 = u2**2
    _tmp6 = _tmp1*_tmp5
    _tmp7 = _tmp0*_tmp3 + _tmp4*_tmp6
    _tmp8 = _tmp0*_tmp6
    _tmp9 = phi + th1
    _tmp10 = 2*th1_dot
    _tmp11 = _tmp10*_tmp2 + _tmp5/l**2 + th1_dot**2
    _tmp12 = _tmp11*l1
    _tmp13 = _tmp9 + th2
    _tmp14 = l2*(_tmp10*th2_dot + _tmp11 + 2*_tmp2*th2_dot + th2_dot**2)
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = -_tmp7
    _out[..., 1] = _tmp3*_tmp4 - _tmp8
    _out[..., 2] = -_tmp12*np.cos(_tmp9) - _tmp14*np.cos(_tmp13) - _tmp7
    _out[..., 3] = _tmp1*_tmp4*u1*u2 - _tmp12*np.sin(_tmp9) - _tmp14*np.sin(_tmp13) - _tmp8
    # Total ops: 49
    return _out


def _task_det_decoupling_single(_q, _eta, _p):
    """task_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _out = [l1*l2*math.sin(th2), ]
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
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = l1*l2*np.sin(th2)
    # Total ops: 3
    return _out[..., 0]


def _task_det_factors_single(_q, _eta, _p):
    """task_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = _q
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _p
    _out = [l1, l2, math.sin(th2), ]
    return _out


def task_det_factors(q, eta, p):
    r"""Factors of det Phi (task), ordered as the manifest's singular_set.

    Returns shape (..., 3).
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
    _, _, _, _, _, _, l1, l2, _, _, _, _, _, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = l1
    _out[..., 1] = l2
    _out[..., 2] = np.sin(th2)
    # Total ops: 1
    return _out


def _task_det_factors_D_q_single(_q, _eta, _p):
    """task_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, th2, = _q
    _out = [[0, 0, 0, 0, 0, ], [0, 0, 0, 0, 0, ], [0, 0, 0, 0, math.cos(th2), ], ]
    return _out


def task_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (task) with respect to q.

    Returns shape (..., 3, 5).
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
    _out = np.zeros(_batch + (3, 5))
    _out[..., 2, 4] = np.cos(th2)
    # Total ops: 1
    return _out


def _task_linearizing_torque_single(_q, _eta, _v, _p):
    """task_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, phi, th1, th2, = _q
    u1, u2, th1_dot, th2_dot, = _eta
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, _, d0, = _p
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*math.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*math.sin(_tmp5)
    _tmp7 = l1*math.cos(_tmp3)
    _tmp8 = l2*math.cos(_tmp5)
    _tmp9 = _tmp2*u2
    _tmp10 = _tmp9*u1
    _tmp11 = u2**2
    _tmp12 = _tmp11*_tmp2
    _tmp13 = _tmp0*_tmp12 + _tmp1*_tmp10
    _tmp14 = _tmp1*_tmp12
    _tmp15 = th1_dot**2
    _tmp16 = 1/l**2
    _tmp17 = 2*th1_dot
    _tmp18 = _tmp17*_tmp9
    _tmp19 = _tmp11*_tmp16 + _tmp15 + _tmp18
    _tmp20 = th2_dot**2
    _tmp21 = _tmp17*th2_dot
    _tmp22 = 2*_tmp9*th2_dot
    _tmp23 = _tmp19 + _tmp20 + _tmp21 + _tmp22
    _tmp24 = m1 + m2
    _tmp25 = th1 + th2
    _tmp26 = math.sin(_tmp25)
    _tmp27 = lc2*m2
    _tmp28 = _tmp26*_tmp27
    _tmp29 = l1*m2
    _tmp30 = _tmp29 + lc1*m1
    _tmp31 = _tmp30*math.sin(th1)
    _tmp32 = -_tmp2*_tmp28 - _tmp2*_tmp31
    _tmp33 = _tmp28 + _tmp31
    _tmp34 = -_tmp33
    _tmp35 = -_tmp28
    _tmp36 = lc1**2*m1
    _tmp37 = l1**2*m2
    _tmp38 = lc2**2*m2
    _tmp39 = _tmp30*math.cos(th1)
    _tmp40 = _tmp2*_tmp39
    _tmp41 = math.cos(_tmp25)
    _tmp42 = _tmp27*_tmp41
    _tmp43 = _tmp2*_tmp42
    _tmp44 = _tmp29*lc2
    _tmp45 = _tmp44*math.cos(th2)
    _tmp46 = 2*_tmp45
    _tmp47 = J2 + _tmp38
    _tmp48 = J1 + _tmp36 + _tmp37 + _tmp47
    _tmp49 = _tmp2*_tmp45
    _tmp50 = _tmp39 + _tmp42
    _tmp51 = _tmp2*_tmp48 + 2*_tmp49 + _tmp50
    _tmp52 = _tmp2*_tmp47 + _tmp42 + _tmp49
    _tmp53 = _tmp45 + _tmp47
    _tmp54 = _tmp2*d0*m0 + _tmp24 + _tmp40 + _tmp43
    _tmp55 = math.sin(th2)
    _tmp56 = _tmp55*l1
    _tmp57 = _tmp2*_tmp56
    _tmp58 = _tmp26 + _tmp57
    _tmp59 = _tmp27*_tmp58
    _tmp60 = _tmp44*_tmp55
    _Phi = [[_tmp0, -_tmp1, 0, 0, ], [_tmp1, _tmp0, 0, 0, ], [_tmp0, -_tmp1 - _tmp2*_tmp4 - _tmp2*_tmp6, -_tmp4 - _tmp6, -_tmp6, ], [_tmp1, _tmp0 + _tmp2*_tmp7 + _tmp2*_tmp8, _tmp7 + _tmp8, _tmp8, ], ]
    _drift = [-_tmp13, _tmp0*_tmp10 - _tmp14, -_tmp13 - _tmp19*_tmp7 - _tmp23*_tmp8, _tmp0*_tmp2*u1*u2 - _tmp14 - _tmp19*_tmp4 - _tmp23*_tmp6, ]
    _Mr = [[_tmp24 + m0, _tmp32, _tmp34, _tmp35, ], [_tmp32, J0*_tmp16 + J1*_tmp16 + J2*_tmp16 + _tmp16*_tmp36 + _tmp16*_tmp37 + _tmp16*_tmp38 + _tmp16*_tmp46 + _tmp16*d0**2*m0 + _tmp24 + 2*_tmp40 + 2*_tmp43, _tmp51, _tmp52, ], [_tmp34, _tmp51, _tmp46 + _tmp48, _tmp53, ], [_tmp35, _tmp52, _tmp53, _tmp47, ], ]
    _Vr = [-_tmp12*_tmp54 - _tmp15*_tmp50 - _tmp18*_tmp50 - _tmp20*_tmp42 - _tmp21*_tmp42 - _tmp22*_tmp42, -_tmp15*_tmp33 - _tmp18*_tmp33 + _tmp2*_tmp54*u1*u2 - _tmp20*_tmp59 - _tmp21*_tmp59 - _tmp22*_tmp59, _tmp11*_tmp2*_tmp33 + _tmp2*_tmp50*u1*u2 - _tmp20*_tmp60 - _tmp21*_tmp60 - _tmp22*_tmp60, _tmp27*(_tmp10*_tmp41 + _tmp12*_tmp58 + _tmp15*_tmp56 + _tmp17*_tmp57*u2), ]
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
    u1, u2, th1_dot, th2_dot, = _split(_eta)
    m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, _, d0, = _split(_p)
    # Intermediate terms (61)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = 1/l
    _tmp3 = phi + th1
    _tmp4 = l1*np.sin(_tmp3)
    _tmp5 = _tmp3 + th2
    _tmp6 = l2*np.sin(_tmp5)
    _tmp7 = l1*np.cos(_tmp3)
    _tmp8 = l2*np.cos(_tmp5)
    _tmp9 = _tmp2*u2
    _tmp10 = _tmp9*u1
    _tmp11 = u2**2
    _tmp12 = _tmp11*_tmp2
    _tmp13 = _tmp0*_tmp12 + _tmp1*_tmp10
    _tmp14 = _tmp1*_tmp12
    _tmp15 = th1_dot**2
    _tmp16 = 1/l**2
    _tmp17 = 2*th1_dot
    _tmp18 = _tmp17*_tmp9
    _tmp19 = _tmp11*_tmp16 + _tmp15 + _tmp18
    _tmp20 = th2_dot**2
    _tmp21 = _tmp17*th2_dot
    _tmp22 = 2*_tmp9*th2_dot
    _tmp23 = _tmp19 + _tmp20 + _tmp21 + _tmp22
    _tmp24 = m1 + m2
    _tmp25 = th1 + th2
    _tmp26 = np.sin(_tmp25)
    _tmp27 = lc2*m2
    _tmp28 = _tmp26*_tmp27
    _tmp29 = l1*m2
    _tmp30 = _tmp29 + lc1*m1
    _tmp31 = _tmp30*np.sin(th1)
    _tmp32 = -_tmp2*_tmp28 - _tmp2*_tmp31
    _tmp33 = _tmp28 + _tmp31
    _tmp34 = -_tmp33
    _tmp35 = -_tmp28
    _tmp36 = lc1**2*m1
    _tmp37 = l1**2*m2
    _tmp38 = lc2**2*m2
    _tmp39 = _tmp30*np.cos(th1)
    _tmp40 = _tmp2*_tmp39
    _tmp41 = np.cos(_tmp25)
    _tmp42 = _tmp27*_tmp41
    _tmp43 = _tmp2*_tmp42
    _tmp44 = _tmp29*lc2
    _tmp45 = _tmp44*np.cos(th2)
    _tmp46 = 2*_tmp45
    _tmp47 = J2 + _tmp38
    _tmp48 = J1 + _tmp36 + _tmp37 + _tmp47
    _tmp49 = _tmp2*_tmp45
    _tmp50 = _tmp39 + _tmp42
    _tmp51 = _tmp2*_tmp48 + 2*_tmp49 + _tmp50
    _tmp52 = _tmp2*_tmp47 + _tmp42 + _tmp49
    _tmp53 = _tmp45 + _tmp47
    _tmp54 = _tmp2*d0*m0 + _tmp24 + _tmp40 + _tmp43
    _tmp55 = np.sin(th2)
    _tmp56 = _tmp55*l1
    _tmp57 = _tmp2*_tmp56
    _tmp58 = _tmp26 + _tmp57
    _tmp59 = _tmp27*_tmp58
    _tmp60 = _tmp44*_tmp55
    # Outputs
    _Phi = np.zeros(_batch + (4, 4))
    _Phi[..., 0, 0] = _tmp0
    _Phi[..., 0, 1] = -_tmp1
    _Phi[..., 1, 0] = _tmp1
    _Phi[..., 1, 1] = _tmp0
    _Phi[..., 2, 0] = _tmp0
    _Phi[..., 2, 1] = -_tmp1 - _tmp2*_tmp4 - _tmp2*_tmp6
    _Phi[..., 2, 2] = -_tmp4 - _tmp6
    _Phi[..., 2, 3] = -_tmp6
    _Phi[..., 3, 0] = _tmp1
    _Phi[..., 3, 1] = _tmp0 + _tmp2*_tmp7 + _tmp2*_tmp8
    _Phi[..., 3, 2] = _tmp7 + _tmp8
    _Phi[..., 3, 3] = _tmp8
    _drift = np.zeros(_batch + (4,))
    _drift[..., 0] = -_tmp13
    _drift[..., 1] = _tmp0*_tmp10 - _tmp14
    _drift[..., 2] = -_tmp13 - _tmp19*_tmp7 - _tmp23*_tmp8
    _drift[..., 3] = _tmp0*_tmp2*u1*u2 - _tmp14 - _tmp19*_tmp4 - _tmp23*_tmp6
    _Mr = np.zeros(_batch + (4, 4))
    _Mr[..., 0, 0] = _tmp24 + m0
    _Mr[..., 0, 1] = _tmp32
    _Mr[..., 0, 2] = _tmp34
    _Mr[..., 0, 3] = _tmp35
    _Mr[..., 1, 0] = _tmp32
    _Mr[..., 1, 1] = J0*_tmp16 + J1*_tmp16 + J2*_tmp16 + _tmp16*_tmp36 + _tmp16*_tmp37 + _tmp16*_tmp38 + _tmp16*_tmp46 + _tmp16*d0**2*m0 + _tmp24 + 2*_tmp40 + 2*_tmp43
    _Mr[..., 1, 2] = _tmp51
    _Mr[..., 1, 3] = _tmp52
    _Mr[..., 2, 0] = _tmp34
    _Mr[..., 2, 1] = _tmp51
    _Mr[..., 2, 2] = _tmp46 + _tmp48
    _Mr[..., 2, 3] = _tmp53
    _Mr[..., 3, 0] = _tmp35
    _Mr[..., 3, 1] = _tmp52
    _Mr[..., 3, 2] = _tmp53
    _Mr[..., 3, 3] = _tmp47
    _Vr = np.zeros(_batch + (4,))
    _Vr[..., 0] = -_tmp12*_tmp54 - _tmp15*_tmp50 - _tmp18*_tmp50 - _tmp20*_tmp42 - _tmp21*_tmp42 - _tmp22*_tmp42
    _Vr[..., 1] = -_tmp15*_tmp33 - _tmp18*_tmp33 + _tmp2*_tmp54*u1*u2 - _tmp20*_tmp59 - _tmp21*_tmp59 - _tmp22*_tmp59
    _Vr[..., 2] = _tmp11*_tmp2*_tmp33 + _tmp2*_tmp50*u1*u2 - _tmp20*_tmp60 - _tmp21*_tmp60 - _tmp22*_tmp60
    _Vr[..., 3] = _tmp27*(_tmp10*_tmp41 + _tmp12*_tmp58 + _tmp15*_tmp56 + _tmp17*_tmp57*u2)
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
    # Total ops: 194
    return _out
