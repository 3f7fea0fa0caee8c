# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:173d3c8f099a94a7c89ef990137f570bf35d8457c397c26c49ef4b853e2e1c0e
# content:  sha256:1b14a946dea7869fe4df88f6228337c64ed4186604c245d9d9e3ecaf92d069c5
r"""Differential-drive platform (Sarkar-Yun-Kumar), paper 000: NumPy kernels.

Source: paper 000 (dynamic path following with a temporary path generator), eq. (1)-(31).
Wheels ordered [right, left]; $b$ is half the wheel track, $c = r/(2b)$.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math
import struct

import numpy as np

MODEL = "wmr"
PARAMS = ("m_c", "m_w", "I_c", "I_w", "I_m", "d", "b", "r", "L", )
DEFAULTS = np.array([9.6, 0.5, 0.08, 0.0016, 0.0008, 0.05, 0.3, 0.08, 0.2, ])
COORDINATES = ("x0", "y0", "theta_r", "theta_l", )
SPEEDS = ("theta_r_dot", "theta_l_dot", )
INPUTS = ("tau_r", "tau_l", )
FAMILIES = {
    "lookahead": {"outputs": ["xL", "yL"], "constants": [], "output_entries": ["xL", "yL", "xL_dot", "yL_dot"]},
    "circle": {"outputs": ["y1", "y2"], "constants": ["xf", "yf", "R"], "output_entries": ["y1", "y2", "y1_dot"]},
    "line": {"outputs": ["y1", "y2"], "constants": ["A", "B", "C"], "output_entries": ["y1", "y2", "y1_dot"]},
    "circle_modified": {"outputs": ["y1", "y2"], "constants": ["xf", "yf", "R", "a1", "a2"], "output_entries": ["y1", "y2", "y1_dot"]},
    "line_modified": {"outputs": ["y1", "y2"], "constants": ["A", "B", "C", "a1", "a2"], "output_entries": ["y1", "y2", "y1_dot"]},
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
    "mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "mass matrix M(q)", "ops": 29},
    "bias": {"args": ["q", "qd", "p"], "shape": [4], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 16},
    "input_matrix": {"args": ["q", "p"], "shape": [4, 2], "meaning": "input matrix E(q)", "ops": 0},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 4], "meaning": "constraint matrix A(q)", "ops": 5},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 12},
    "null_space": {"args": ["q", "p"], "shape": [4, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 5},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 17},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 11},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 26},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [6], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 34},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 27},
    "observables": {"args": ["q", "eta", "p"], "shape": [14], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "forward_speed", "yaw_rate", "wheel_radius", "half_track", "lookahead_distance", "axle_x", "axle_y", "lookahead_x", "lookahead_y", "wheel_right_x", "wheel_right_y", "wheel_left_x", "wheel_left_y"], "blocks": {"axle": {"offset": 6, "shape": [2]}, "forward_speed": {"offset": 1, "shape": []}, "half_track": {"offset": 4, "shape": []}, "heading": {"offset": 0, "shape": []}, "lookahead": {"offset": 8, "shape": [2]}, "lookahead_distance": {"offset": 5, "shape": []}, "wheel_left": {"offset": 12, "shape": [2]}, "wheel_radius": {"offset": 3, "shape": []}, "wheel_right": {"offset": 10, "shape": [2]}, "yaw_rate": {"offset": 2, "shape": []}}, "ops": 18},
    "state_from_pose": {"args": ["pose", "p"], "shape": [6], "meaning": "[q; eta] of a planar pose and speed", "ops": 8},
    "heading_turn": {"args": ["q", "p"], "shape": [4], "meaning": "dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading", "ops": 2},
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "the look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"], "ops": 18},
    "lookahead_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (lookahead)", "ops": 12},
    "lookahead_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (lookahead)", "ops": 23},
    "lookahead_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (lookahead)", "ops": 5},
    "lookahead_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (lookahead), ordered as the manifest\u0027s singular_set", "ops": 0},
    "lookahead_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 4], "meaning": "Jacobian of the det Phi factors (lookahead) with respect to q", "ops": 0},
    "lookahead_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (lookahead)", "ops": 60},
    "circle_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 56},
    "circle_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle)", "ops": 46},
    "circle_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle)", "ops": 89},
    "circle_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle)", "ops": 35},
    "circle_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (circle), ordered as the manifest\u0027s singular_set", "ops": 26},
    "circle_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (circle) with respect to q", "ops": 29},
    "circle_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 204},
    "circle_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle)", "ops": 133},
    "line_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a straight line and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 35},
    "line_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line)", "ops": 24},
    "line_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line)", "ops": 28},
    "line_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line)", "ops": 17},
    "line_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (line), ordered as the manifest\u0027s singular_set", "ops": 8},
    "line_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (line) with respect to q", "ops": 9},
    "line_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 152},
    "line_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line)", "ops": 68},
    "circle_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 61},
    "circle_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle_modified)", "ops": 54},
    "circle_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle_modified)", "ops": 89},
    "circle_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle_modified)", "ops": 42},
    "circle_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (circle_modified), ordered as the manifest\u0027s singular_set", "ops": 35},
    "circle_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (circle_modified) with respect to q", "ops": 46},
    "circle_modified_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 244},
    "circle_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle_modified)", "ops": 141},
    "line_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a line and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 40},
    "line_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line_modified)", "ops": 31},
    "line_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line_modified)", "ops": 28},
    "line_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line_modified)", "ops": 29},
    "line_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (line_modified), ordered as the manifest\u0027s singular_set", "ops": 22},
    "line_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (line_modified) with respect to q", "ops": 23},
    "line_modified_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 181},
    "line_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line_modified)", "ops": 76},
}


def _mass_matrix_constants(_p):
    """The terms of mass_matrix that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp16 = 2.0*m_w
    _tmp1 = _tmp16 + m_c
    _tmp7 = (r*r)
    _tmp9 = 1.0/(b*b)
    _tmp17 = (1/4)*_tmp7*(_tmp16 + _tmp9*(I_c + 2.0*I_m + (d*d)*m_c))
    _tmp14 = I_w + _tmp17
    _tmp18 = (1/2)*d*m_c*r/b
    _out_2_3 = -_tmp17
    _out_3_2 = -_tmp17
    return (_k0, _tmp16, _tmp1, _tmp7, _tmp9, _tmp17, _tmp14, _tmp18, _out_2_3, _out_3_2,)


#: (p, _mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, _, _, = _p
    _c = _MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _MASS_MATRIX_CONSTANTS[0] = (_p[:], _mass_matrix_constants(_p), None)
    _k0, _tmp16, _tmp1, _tmp7, _tmp9, _tmp17, _tmp14, _tmp18, _out_2_3, _out_3_2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp19 = _tmp18*math.sin(phi)
    _tmp21 = _tmp18*math.cos(phi)
    _out_0_2 = -_tmp19
    _out_1_3 = -_tmp21
    _out_2_0 = -_tmp19
    _out_3_1 = -_tmp21
    return [_tmp1, 0, _out_0_2, _tmp19, 0, _tmp1, _tmp21, _out_1_3, _out_2_0, _tmp21, _tmp14, _out_2_3, _tmp19, _out_3_1, _out_3_2, _tmp14]


def _mass_matrix_rows(_q, _p):
    """mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp16 = 2*m_w
    _tmp1 = _tmp16 + m_c
    _tmp7 = r**2
    _tmp9 = 1/b**2
    _tmp17 = (1/4)*_tmp7*(_tmp16 + _tmp9*(I_c + 2*I_m + d**2*m_c))
    _tmp14 = I_w + _tmp17
    _tmp18 = (1/2)*d*m_c*r/b
    _tmp19 = _tmp18*np.sin(phi)
    _tmp21 = _tmp18*np.cos(phi)
    _out_0_2 = -_tmp19
    _out_1_3 = -_tmp21
    _out_2_0 = -_tmp19
    _out_2_3 = -_tmp17
    _out_3_1 = -_tmp21
    _out_3_2 = -_tmp17
    return [_tmp1, 0, _out_0_2, _tmp19, 0, _tmp1, _tmp21, _out_1_3, _out_2_0, _tmp21, _tmp14, _out_2_3, _tmp19, _out_3_1, _out_3_2, _tmp14]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_MASS_MATRIX_PACK = struct.Struct("16d").pack_into


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 4, 4). Operations after CSE: 29.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_mass_matrix_rows, (_q, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_mass_matrix_rows, (_q[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _MASS_MATRIX_CONSTANTS[0]
        _MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _bias_constants(_p):
    """The terms of bias that read the parameters alone."""
    m_c, _, _, _, _, d, b, r, _, = _p
    _k0 = 1 / 2 * r
    _k1 = 1 / 4 * d * m_c * (r * r)
    _k2 = b * b
    return (_k0, _k1, _k2,)


#: (p, _bias_constants(p), p's bytes or None) of the latest parameter vector.
_BIAS_CONSTANTS = [(None, (), None)]


def _bias_single(_q, _qd, _p):
    """bias for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    _, _, theta_r_dot, theta_l_dot, = _qd
    _, _, _, _, _, _, b, _, _, = _p
    _c = _BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _BIAS_CONSTANTS[0] = (_p[:], _bias_constants(_p), None)
    _k0, _k1, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = _k1 * (theta_l_dot * (2.0 * theta_r_dot - theta_l_dot) - theta_r_dot * theta_r_dot) / _k2
    _out_0_0 = _tmp0*math.cos(phi)
    _out_1_0 = _tmp0*math.sin(phi)
    return [_out_0_0, _out_1_0, 0, 0]


def _bias_rows(_q, _qd, _p):
    """bias over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    _, _, theta_r_dot, theta_l_dot, = _qd
    m_c, _, _, _, _, d, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1 / 4 * d * m_c * r ** 2 * (theta_l_dot * (2 * theta_r_dot - theta_l_dot) - theta_r_dot ** 2) / b ** 2
    _out_0_0 = _tmp0*np.cos(phi)
    _out_1_0 = _tmp0*np.sin(phi)
    return [_out_0_0, _out_1_0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_BIAS_PACK = struct.Struct("4d").pack_into


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 4). Operations after CSE: 16.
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
            return _batched(_bias_rows, (_q, _qd, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _bias_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_bias_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _BIAS_CONSTANTS[0]
        _BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _BIAS_PACK(_out, 0, *_res)
    return _out


def _input_matrix_constants(_p):
    """The terms of input_matrix that read the parameters alone."""
    _out_2_0 = 1.0
    _out_3_1 = 1.0
    return (_out_2_0, _out_3_1,)


#: (p, _input_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_INPUT_MATRIX_CONSTANTS = [(None, (), None)]


def _input_matrix_single(_q, _p):
    """input_matrix for one state: arguments lists of floats, a list of floats returned."""
    _c = _INPUT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _INPUT_MATRIX_CONSTANTS[0] = (_p[:], _input_matrix_constants(_p), None)
    _out_2_0, _out_3_1, = _c[1]
    return [0, 0, 0, 0, _out_2_0, 0, 0, _out_3_1]


def _input_matrix_rows(_q, _p):
    """input_matrix over states: each argument a list of one array (or scalar) per entry."""
    _out_2_0 = 1
    _out_3_1 = 1
    return [0, 0, 0, 0, _out_2_0, 0, 0, _out_3_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_INPUT_MATRIX_PACK = struct.Struct("8d").pack_into


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 4, 2). Operations after CSE: 0.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_input_matrix_rows, (_q, _p,), (4, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _INPUT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _input_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_input_matrix_rows, (_q[None, :], _p[None, :], ), (4, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _INPUT_MATRIX_CONSTANTS[0]
        _INPUT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 2))
    _INPUT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_matrix_constants(_p):
    """The terms of constraint_matrix that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp2 = (1/2)*r
    return (_k0, _tmp2,)


#: (p, _constraint_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_CONSTRAINT_MATRIX_CONSTANTS = [(None, (), None)]


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, _, _, = _p
    _c = _CONSTRAINT_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CONSTRAINT_MATRIX_CONSTANTS[0] = (_p[:], _constraint_matrix_constants(_p), None)
    _k0, _tmp2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = -math.sin(phi)
    _tmp1 = math.cos(phi)
    _out_1_0 = -_tmp1
    return [_tmp0, _tmp1, 0, 0, _out_1_0, _tmp0, _tmp2, _tmp2]


def _constraint_matrix_rows(_q, _p):
    """constraint_matrix over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = -np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    _out_1_0 = -_tmp1
    return [_tmp0, _tmp1, 0, 0, _out_1_0, _tmp0, _tmp2, _tmp2]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_MATRIX_PACK = struct.Struct("8d").pack_into


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 2, 4). Operations after CSE: 5.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_constraint_matrix_rows, (_q, _p,), (2, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _constraint_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_matrix_rows, (_q[None, :], _p[None, :], ), (2, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CONSTRAINT_MATRIX_CONSTANTS[0]
        _CONSTRAINT_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 4))
    _CONSTRAINT_MATRIX_PACK(_out, 0, *_res)
    return _out


def _constraint_residual_constants(_p):
    """The terms of constraint_residual that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp2 = (1/2)*r
    return (_k0, _tmp2,)


#: (p, _constraint_residual_constants(p), p's bytes or None) of the latest parameter vector.
_CONSTRAINT_RESIDUAL_CONSTANTS = [(None, (), None)]


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _qd
    _, _, _, _, _, _, b, _, _, = _p
    _c = _CONSTRAINT_RESIDUAL_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CONSTRAINT_RESIDUAL_CONSTANTS[0] = (_p[:], _constraint_residual_constants(_p), None)
    _k0, _tmp2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _out_0_0 = _tmp1 * y0_dot - _tmp0 * x0_dot
    _out_1_0 = -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*(theta_l_dot + theta_r_dot)
    return [_out_0_0, _out_1_0]


def _constraint_residual_rows(_q, _qd, _p):
    """constraint_residual over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _qd
    _, _, _, _, _, _, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    _out_0_0 = _tmp1 * y0_dot - _tmp0 * x0_dot
    _out_1_0 = -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*(theta_l_dot + theta_r_dot)
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CONSTRAINT_RESIDUAL_PACK = struct.Struct("2d").pack_into


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 2). Operations after CSE: 12.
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
            return _batched(_constraint_residual_rows, (_q, _qd, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CONSTRAINT_RESIDUAL_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _constraint_residual_single(_q.tolist(), _qd.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_constraint_residual_rows, (_q[None, :], _qd[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CONSTRAINT_RESIDUAL_CONSTANTS[0]
        _CONSTRAINT_RESIDUAL_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _CONSTRAINT_RESIDUAL_PACK(_out, 0, *_res)
    return _out


def _null_space_constants(_p):
    """The terms of null_space that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp0 = (1/2)*r
    _out_2_0 = 1.0
    _out_3_1 = 1.0
    return (_k0, _tmp0, _out_2_0, _out_3_1,)


#: (p, _null_space_constants(p), p's bytes or None) of the latest parameter vector.
_NULL_SPACE_CONSTANTS = [(None, (), None)]


def _null_space_single(_q, _p):
    """null_space for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, _, _, = _p
    _c = _NULL_SPACE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _NULL_SPACE_CONSTANTS[0] = (_p[:], _null_space_constants(_p), None)
    _k0, _tmp0, _out_2_0, _out_3_1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    return [_tmp1, _tmp1, _tmp2, _tmp2, _out_2_0, 0, 0, _out_3_1]


def _null_space_rows(_q, _p):
    """null_space over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _out_2_0 = 1
    _out_3_1 = 1
    return [_tmp1, _tmp1, _tmp2, _tmp2, _out_2_0, 0, 0, _out_3_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_NULL_SPACE_PACK = struct.Struct("8d").pack_into


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 4, 2). Operations after CSE: 5.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_null_space_rows, (_q, _p,), (4, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _NULL_SPACE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _null_space_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_null_space_rows, (_q[None, :], _p[None, :], ), (4, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _NULL_SPACE_CONSTANTS[0]
        _NULL_SPACE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 2))
    _NULL_SPACE_PACK(_out, 0, *_res)
    return _out


def _reduced_mass_matrix_constants(_p):
    """The terms of reduced_mass_matrix that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = (r*r)
    _tmp3 = 1.0/(b*b)
    _tmp9 = _tmp3*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp10 = (1/4)*_tmp0
    _tmp7 = I_w + _tmp10*(_tmp9 + m_c + 4.0*m_w)
    _tmp8 = _tmp10 * (m_c - _tmp9)
    return (_tmp0, _tmp3, _tmp9, _tmp10, _tmp7, _tmp8,)


#: (p, _reduced_mass_matrix_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_MASS_MATRIX_CONSTANTS = [(None, (), None)]


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state: arguments lists of floats, a list of floats returned."""
    _c = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_p[:], _reduced_mass_matrix_constants(_p), None)
    _tmp0, _tmp3, _tmp9, _tmp10, _tmp7, _tmp8, = _c[1]
    return [_tmp7, _tmp8, _tmp8, _tmp7]


def _reduced_mass_matrix_rows(_q, _p):
    """reduced_mass_matrix over states: each argument a list of one array (or scalar) per entry."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp3 = 1/b**2
    _tmp9 = _tmp3*(I_c + 2*I_m + d**2*m_c)
    _tmp10 = (1/4)*_tmp0
    _tmp7 = I_w + _tmp10*(_tmp9 + m_c + 4*m_w)
    _tmp8 = _tmp10 * (m_c - _tmp9)
    return [_tmp7, _tmp8, _tmp8, _tmp7]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_MASS_MATRIX_PACK = struct.Struct("4d").pack_into


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 2, 2). Operations after CSE: 17.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_reduced_mass_matrix_rows, (_q, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_mass_matrix_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_mass_matrix_rows, (_q[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_MASS_MATRIX_CONSTANTS[0]
        _REDUCED_MASS_MATRIX_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _REDUCED_MASS_MATRIX_PACK(_out, 0, *_res)
    return _out


def _reduced_bias_constants(_p):
    """The terms of reduced_bias that read the parameters alone."""
    m_c, _, _, _, _, d, b, r, _, = _p
    _tmp1 = (1/4)*d*m_c*r**3/(b*b)
    return (_tmp1,)


#: (p, _reduced_bias_constants(p), p's bytes or None) of the latest parameter vector.
_REDUCED_BIAS_CONSTANTS = [(None, (), None)]


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state: arguments lists of floats, a list of floats returned."""
    theta_r_dot, theta_l_dot, = _eta
    _c = _REDUCED_BIAS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _REDUCED_BIAS_CONSTANTS[0] = (_p[:], _reduced_bias_constants(_p), None)
    _tmp1, = _c[1]
    _tmp0 = theta_l_dot - theta_r_dot
    _tmp2 = _tmp0*_tmp1
    _out_0_0 = -_tmp2*theta_l_dot
    _out_1_0 = _tmp2*theta_r_dot
    return [_out_0_0, _out_1_0]


def _reduced_bias_rows(_q, _eta, _p):
    """reduced_bias over states: each argument a list of one array (or scalar) per entry."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, _, _, _, _, d, b, r, _, = _p
    _tmp0 = theta_l_dot - theta_r_dot
    _tmp1 = (1/4)*d*m_c*r**3/b**2
    _tmp2 = _tmp0*_tmp1
    _out_0_0 = -_tmp2*theta_l_dot
    _out_1_0 = _tmp2*theta_r_dot
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_REDUCED_BIAS_PACK = struct.Struct("2d").pack_into


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 2). Operations after CSE: 11.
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
            return _batched(_reduced_bias_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _REDUCED_BIAS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _reduced_bias_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_reduced_bias_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _REDUCED_BIAS_CONSTANTS[0]
        _REDUCED_BIAS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _REDUCED_BIAS_PACK(_out, 0, *_res)
    return _out


def _kinetic_energy_constants(_p):
    """The terms of kinetic_energy that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = (r*r)
    _tmp1 = 1.0/(b*b)
    _tmp7 = _tmp1*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp6 = (1/2)*I_w + (1/8)*_tmp0*(_tmp7 + m_c + 4.0*m_w)
    _k0 = 1 / 4 * _tmp0 * (m_c - _tmp7)
    return (_tmp0, _tmp1, _tmp7, _tmp6, _k0,)


#: (p, _kinetic_energy_constants(p), p's bytes or None) of the latest parameter vector.
_KINETIC_ENERGY_CONSTANTS = [(None, (), None)]


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state: arguments lists of floats, a list of floats returned."""
    theta_r_dot, theta_l_dot, = _eta
    _c = _KINETIC_ENERGY_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _KINETIC_ENERGY_CONSTANTS[0] = (_p[:], _kinetic_energy_constants(_p), None)
    _tmp0, _tmp1, _tmp7, _tmp6, _k0, = _c[1]
    _out_0_0 = _k0 * theta_l_dot * theta_r_dot + _tmp6 * (theta_l_dot * theta_l_dot + theta_r_dot * theta_r_dot)
    return [_out_0_0]


def _kinetic_energy_rows(_q, _eta, _p):
    """kinetic_energy over states: each argument a list of one array (or scalar) per entry."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = 1/b**2
    _tmp7 = _tmp1*(I_c + 2*I_m + d**2*m_c)
    _tmp6 = (1/2)*I_w + (1/8)*_tmp0*(_tmp7 + m_c + 4*m_w)
    _out_0_0 = 1 / 4 * _tmp0 * (m_c - _tmp7) * theta_l_dot * theta_r_dot + _tmp6 * (theta_l_dot ** 2 + theta_r_dot ** 2)
    return [_out_0_0]


def kinetic_energy(q, eta, p):
    r"""Kinetic energy 1/2 eta^T S^T M S eta.

    Returns shape (...). Operations after CSE: 26.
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
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp3 = (r*r)
    _tmp6 = 1.0/(b*b)
    _tmp13 = _tmp6*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp14 = (1/4)*_tmp3
    _tmp10 = I_w + _tmp14*(_tmp13 + m_c + 4.0*m_w)
    _tmp11 = _tmp14 * (m_c - _tmp13)
    _k1 = 1 / 4 * _tmp6 * d * m_c * r ** 3
    _det = _tmp10*_tmp10 - _tmp11*_tmp11
    _inv = 1.0/_det
    return (_k0, _tmp3, _tmp6, _tmp13, _tmp14, _tmp10, _tmp11, _k1, _det, _inv,)


#: (p, _forward_dynamics_constants(p), p's bytes or None) of the latest parameter vector.
_FORWARD_DYNAMICS_CONSTANTS = [(None, (), None)]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, _, _, = _p
    _c = _FORWARD_DYNAMICS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _FORWARD_DYNAMICS_CONSTANTS[0] = (_p[:], _forward_dynamics_constants(_p), None)
    _k0, _tmp3, _tmp6, _tmp13, _tmp14, _tmp10, _tmp11, _k1, _det, _inv, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp12 = theta_l_dot - theta_r_dot
    _tmp15 = _k0 * (theta_l_dot + theta_r_dot)
    _tmp16 = _k1 * _tmp12
    _qdot_0_0 = _tmp15*math.cos(phi)
    _qdot_1_0 = _tmp15*math.sin(phi)
    _Vr_0_0 = -_tmp16*theta_l_dot
    _Vr_1_0 = _tmp16*theta_r_dot
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _etad_0_0 = _inv * (_tmp10 * _rhs_0_0 - _tmp11 * _rhs_1_0)
    _etad_1_0 = _inv*(_tmp10*_rhs_1_0 - _tmp11*_rhs_0_0)
    return [_qdot_0_0, _qdot_1_0, theta_r_dot, theta_l_dot, _etad_0_0, _etad_1_0]


def _forward_dynamics_rows(_q, _eta, _tau, _p):
    """forward_dynamics over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp3 = r**2
    _tmp6 = 1/b**2
    _tmp13 = _tmp6*(I_c + 2*I_m + d**2*m_c)
    _tmp14 = (1/4)*_tmp3
    _tmp10 = I_w + _tmp14*(_tmp13 + m_c + 4*m_w)
    _tmp11 = _tmp14 * (m_c - _tmp13)
    _tmp12 = theta_l_dot - theta_r_dot
    _tmp15 = (1/2)*r*(theta_l_dot + theta_r_dot)
    _tmp16 = 1 / 4 * _tmp6 * d * m_c * r ** 3 * _tmp12
    _qdot_0_0 = _tmp15*np.cos(phi)
    _qdot_1_0 = _tmp15*np.sin(phi)
    _Vr_0_0 = -_tmp16*theta_l_dot
    _Vr_1_0 = _tmp16*theta_r_dot
    _rhs_0_0 = _tau[0] - _Vr_0_0
    _rhs_1_0 = _tau[1] - _Vr_1_0
    _det = _tmp10*_tmp10 - _tmp11*_tmp11
    _inv = 1.0/_det
    _etad_0_0 = _inv * (_tmp10 * _rhs_0_0 - _tmp11 * _rhs_1_0)
    _etad_1_0 = _inv*(_tmp10*_rhs_1_0 - _tmp11*_rhs_0_0)
    return [_qdot_0_0, _qdot_1_0, theta_r_dot, theta_l_dot, _etad_0_0, _etad_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_FORWARD_DYNAMICS_PACK = struct.Struct("6d").pack_into


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 6). Operations after CSE: 34.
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
            return _batched(_forward_dynamics_rows, (_q, _eta, _tau, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _forward_dynamics_single(_q.tolist(), _eta.tolist(), _tau.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_forward_dynamics_rows, (_q[None, :], _eta[None, :], _tau[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _FORWARD_DYNAMICS_CONSTANTS[0]
        _FORWARD_DYNAMICS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _FORWARD_DYNAMICS_PACK(_out, 0, *_res)
    return _out


def _linearizing_torque_constants(_p):
    """The terms of linearizing_torque that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = (r*r)
    _tmp3 = 1.0/(b*b)
    _tmp10 = _tmp3*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp11 = (1/4)*_tmp0
    _tmp7 = I_w + _tmp11*(_tmp10 + m_c + 4.0*m_w)
    _tmp8 = _tmp11 * (m_c - _tmp10)
    _k0 = 1 / 4 * _tmp3 * d * m_c * r ** 3
    return (_tmp0, _tmp3, _tmp10, _tmp11, _tmp7, _tmp8, _k0,)


#: (p, _linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    theta_r_dot, theta_l_dot, = _eta
    _c = _LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _linearizing_torque_constants(_p), None)
    _tmp0, _tmp3, _tmp10, _tmp11, _tmp7, _tmp8, _k0, = _c[1]
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp12 = _k0 * _tmp9
    _Vr_0_0 = -_tmp12*theta_l_dot
    _Vr_1_0 = _tmp12*theta_r_dot
    _Mu_0_0 = _tmp7*_u[0] + _tmp8*_u[1]
    _Mu_1_0 = _tmp8*_u[0] + _tmp7*_u[1]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _linearizing_torque_rows(_q, _eta, _u, _p):
    """linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp3 = 1/b**2
    _tmp10 = _tmp3*(I_c + 2*I_m + d**2*m_c)
    _tmp11 = (1/4)*_tmp0
    _tmp7 = I_w + _tmp11*(_tmp10 + m_c + 4*m_w)
    _tmp8 = _tmp11 * (m_c - _tmp10)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp12 = 1 / 4 * _tmp3 * d * m_c * r ** 3 * _tmp9
    _Vr_0_0 = -_tmp12*theta_l_dot
    _Vr_1_0 = _tmp12*theta_r_dot
    _Mu_0_0 = _tmp7*_u[0] + _tmp8*_u[1]
    _Mu_1_0 = _tmp8*_u[0] + _tmp7*_u[1]
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 2). Operations after CSE: 27.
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
            return _batched(_linearizing_torque_rows, (_q, _eta, _u, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _linearizing_torque_single(_q.tolist(), _eta.tolist(), _u.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_linearizing_torque_rows, (_q[None, :], _eta[None, :], _u[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINEARIZING_TORQUE_CONSTANTS[0]
        _LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _observables_constants(_p):
    """The terms of observables that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp0 = (1/2)*r
    return (_k0, _tmp0,)


#: (p, _observables_constants(p), p's bytes or None) of the latest parameter vector.
_OBSERVABLES_CONSTANTS = [(None, (), None)]


def _observables_single(_q, _eta, _p):
    """observables for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    _c = _OBSERVABLES_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _OBSERVABLES_CONSTANTS[0] = (_p[:], _observables_constants(_p), None)
    _k0, _tmp0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = _tmp2*b
    _tmp4 = _tmp1*b
    _out_1_0 = _tmp0*(theta_l_dot + theta_r_dot)
    _out_2_0 = _tmp0 * (theta_r_dot - theta_l_dot) / b
    _out_8_0 = L*_tmp1 + x0
    _out_9_0 = L*_tmp2 + y0
    _out_10_0 = _tmp3 + x0
    _out_11_0 = y0 - _tmp4
    _out_12_0 = x0 - _tmp3
    _out_13_0 = _tmp4 + y0
    return [phi, _out_1_0, _out_2_0, r, b, L, x0, y0, _out_8_0, _out_9_0, _out_10_0, _out_11_0, _out_12_0, _out_13_0]


def _observables_rows(_q, _eta, _p):
    """observables over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = (1/2)*r
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = _tmp2*b
    _tmp4 = _tmp1*b
    _out_1_0 = _tmp0*(theta_l_dot + theta_r_dot)
    _out_2_0 = _tmp0 * (theta_r_dot - theta_l_dot) / b
    _out_8_0 = L*_tmp1 + x0
    _out_9_0 = L*_tmp2 + y0
    _out_10_0 = _tmp3 + x0
    _out_11_0 = y0 - _tmp4
    _out_12_0 = x0 - _tmp3
    _out_13_0 = _tmp4 + y0
    return [phi, _out_1_0, _out_2_0, r, b, L, x0, y0, _out_8_0, _out_9_0, _out_10_0, _out_11_0, _out_12_0, _out_13_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_OBSERVABLES_PACK = struct.Struct("14d").pack_into


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 14). Operations after CSE: 18.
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
            return _batched(_observables_rows, (_q, _eta, _p,), (14,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _OBSERVABLES_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _observables_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_observables_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (14,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _OBSERVABLES_CONSTANTS[0]
        _OBSERVABLES_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((14,))
    _OBSERVABLES_PACK(_out, 0, *_res)
    return _out


def _state_from_pose_constants(_p):
    """The terms of state_from_pose that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1.0/r
    _tmp1 = _tmp0*b
    return (_tmp0, _tmp1,)


#: (p, _state_from_pose_constants(p), p's bytes or None) of the latest parameter vector.
_STATE_FROM_POSE_CONSTANTS = [(None, (), None)]


def _state_from_pose_single(_pose, _p):
    """state_from_pose for one state: arguments lists of floats, a list of floats returned."""
    pose_x, pose_y, pose_heading, pose_speed, pose_yaw_rate, = _pose
    _c = _STATE_FROM_POSE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _STATE_FROM_POSE_CONSTANTS[0] = (_p[:], _state_from_pose_constants(_p), None)
    _tmp0, _tmp1, = _c[1]
    _tmp2 = _tmp1*pose_heading
    _tmp3 = _tmp1*pose_yaw_rate
    _tmp4 = _tmp0*pose_speed
    _out_3_0 = -_tmp2
    _out_4_0 = _tmp3 + _tmp4
    _out_5_0 = _tmp4 - _tmp3
    return [pose_x, pose_y, _tmp2, _out_3_0, _out_4_0, _out_5_0]


def _state_from_pose_rows(_pose, _p):
    """state_from_pose over states: each argument a list of one array (or scalar) per entry."""
    pose_x, pose_y, pose_heading, pose_speed, pose_yaw_rate, = _pose
    _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp1 = _tmp0*b
    _tmp2 = _tmp1*pose_heading
    _tmp3 = _tmp1*pose_yaw_rate
    _tmp4 = _tmp0*pose_speed
    _out_3_0 = -_tmp2
    _out_4_0 = _tmp3 + _tmp4
    _out_5_0 = _tmp4 - _tmp3
    return [pose_x, pose_y, _tmp2, _out_3_0, _out_4_0, _out_5_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_STATE_FROM_POSE_PACK = struct.Struct("6d").pack_into


def state_from_pose(pose, p):
    r"""[q; eta] of a planar pose and speed.

    Returns shape (..., 6). Operations after CSE: 8.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _pose = pose
    _p = p
    if not (type(_pose) is _ndarray and type(_p) is _ndarray and _pose.dtype is _float64 and _p.dtype is _float64 and _pose.ndim == 1 and _p.ndim == 1):
        _pose = _asarray(pose, _float)
        _p = _asarray(p, _float)
        if not (_pose.ndim == 1 and _p.ndim == 1):
            return _batched(_state_from_pose_rows, (_pose, _p,), (6,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _STATE_FROM_POSE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _state_from_pose_single(_pose.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_state_from_pose_rows, (_pose[None, :], _p[None, :], ), (6,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _STATE_FROM_POSE_CONSTANTS[0]
        _STATE_FROM_POSE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((6,))
    _STATE_FROM_POSE_PACK(_out, 0, *_res)
    return _out


def _heading_turn_constants(_p):
    """The terms of heading_turn that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = b/r
    _out_3_0 = -_tmp0
    return (_tmp0, _out_3_0,)


#: (p, _heading_turn_constants(p), p's bytes or None) of the latest parameter vector.
_HEADING_TURN_CONSTANTS = [(None, (), None)]


def _heading_turn_single(_q, _p):
    """heading_turn for one state: arguments lists of floats, a list of floats returned."""
    _c = _HEADING_TURN_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _HEADING_TURN_CONSTANTS[0] = (_p[:], _heading_turn_constants(_p), None)
    _tmp0, _out_3_0, = _c[1]
    return [0, 0, _tmp0, _out_3_0]


def _heading_turn_rows(_q, _p):
    """heading_turn over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = b/r
    _out_3_0 = -_tmp0
    return [0, 0, _tmp0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_HEADING_TURN_PACK = struct.Struct("4d").pack_into


def heading_turn(q, p):
    r"""Dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading.

    Returns shape (..., 4). Operations after CSE: 2.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _p = p
    if not (type(_q) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _p.ndim == 1):
            return _batched(_heading_turn_rows, (_q, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _HEADING_TURN_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _heading_turn_single(_q.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_heading_turn_rows, (_q[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _HEADING_TURN_CONSTANTS[0]
        _HEADING_TURN_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _HEADING_TURN_PACK(_out, 0, *_res)
    return _out


def _lookahead_output_constants(_p):
    """The terms of lookahead_output that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp4 = (1/2)*r
    _tmp7 = _tmp4/b
    return (_k0, _tmp4, _tmp7,)


#: (p, _lookahead_output_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_OUTPUT_CONSTANTS = [(None, (), None)]


def _lookahead_output_single(_q, _eta, _p):
    """lookahead_output for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LOOKAHEAD_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_OUTPUT_CONSTANTS[0] = (_p[:], _lookahead_output_constants(_p), None)
    _k0, _tmp4, _tmp7, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = theta_l_dot - theta_r_dot
    _tmp8 = _tmp6*_tmp7
    _out_0_0 = _tmp1 + x0
    _out_1_0 = _tmp3 + y0
    _out_2_0 = _tmp0*_tmp5 + _tmp3*_tmp8
    _out_3_0 = _tmp2 * _tmp5 - _tmp1 * _tmp8
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


def _lookahead_output_rows(_q, _eta, _p):
    """lookahead_output over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = theta_l_dot - theta_r_dot
    _tmp7 = _tmp4/b
    _tmp8 = _tmp6*_tmp7
    _out_0_0 = _tmp1 + x0
    _out_1_0 = _tmp3 + y0
    _out_2_0 = _tmp0*_tmp5 + _tmp3*_tmp8
    _out_3_0 = _tmp2 * _tmp5 - _tmp1 * _tmp8
    return [_out_0_0, _out_1_0, _out_2_0, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_OUTPUT_PACK = struct.Struct("4d").pack_into


def lookahead_output(q, eta, p):
    r"""The look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r.

    Returns shape (..., 4). Operations after CSE: 18.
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
            return _batched(_lookahead_output_rows, (_q, _eta, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_output_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_output_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_OUTPUT_CONSTANTS[0]
        _LOOKAHEAD_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _LOOKAHEAD_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _lookahead_decoupling_constants(_p):
    """The terms of lookahead_decoupling that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp8 = (1/2)*r
    _tmp4 = L/b
    return (_k0, _tmp8, _tmp4,)


#: (p, _lookahead_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_DECOUPLING_CONSTANTS = [(None, (), None)]


def _lookahead_decoupling_single(_q, _eta, _p):
    """lookahead_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LOOKAHEAD_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_DECOUPLING_CONSTANTS[0] = (_p[:], _lookahead_decoupling_constants(_p), None)
    _k0, _tmp8, _tmp4, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp9 = _tmp1*_tmp8
    _tmp5 = _tmp4*_tmp9
    _tmp10 = _tmp0*_tmp8
    _tmp7 = _tmp10*_tmp4
    _out_0_0 = _tmp10 - _tmp5
    _out_0_1 = _tmp10 + _tmp5
    _out_1_0 = _tmp7 + _tmp9
    _out_1_1 = _tmp9 - _tmp7
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


def _lookahead_decoupling_rows(_q, _eta, _p):
    """lookahead_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp8 = (1/2)*r
    _tmp9 = _tmp1*_tmp8
    _tmp4 = L/b
    _tmp5 = _tmp4*_tmp9
    _tmp10 = _tmp0*_tmp8
    _tmp7 = _tmp10*_tmp4
    _out_0_0 = _tmp10 - _tmp5
    _out_0_1 = _tmp10 + _tmp5
    _out_1_0 = _tmp7 + _tmp9
    _out_1_1 = _tmp9 - _tmp7
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DECOUPLING_PACK = struct.Struct("4d").pack_into


def lookahead_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (lookahead).

    Returns shape (..., 2, 2). Operations after CSE: 12.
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
            return _batched(_lookahead_decoupling_rows, (_q, _eta, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_DECOUPLING_CONSTANTS[0]
        _LOOKAHEAD_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _LOOKAHEAD_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _lookahead_drift_constants(_p):
    """The terms of lookahead_drift that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp4 = (1/4)*(r*r)
    _tmp5 = _tmp4/b
    _k1 = L * _tmp4
    _k2 = b * b
    return (_k0, _tmp4, _tmp5, _k1, _k2,)


#: (p, _lookahead_drift_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_DRIFT_CONSTANTS = [(None, (), None)]


def _lookahead_drift_single(_q, _eta, _p):
    """lookahead_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LOOKAHEAD_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_DRIFT_CONSTANTS[0] = (_p[:], _lookahead_drift_constants(_p), None)
    _k0, _tmp4, _tmp5, _k1, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = (theta_l_dot*theta_l_dot)
    _tmp1 = (theta_r_dot*theta_r_dot)
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp6 = math.cos(phi)
    _tmp7 = _k1 * (-_tmp0 - _tmp1 + 2.0 * theta_l_dot * theta_r_dot) / _k2
    _tmp8 = _tmp2*_tmp5
    _out_0_0 = _tmp3*_tmp8 + _tmp6*_tmp7
    _out_1_0 = _tmp3*_tmp7 - _tmp6*_tmp8
    return [_out_0_0, _out_1_0]


def _lookahead_drift_rows(_q, _eta, _p):
    """lookahead_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = (1/4)*r**2
    _tmp5 = _tmp4/b
    _tmp6 = np.cos(phi)
    _tmp7 = L*_tmp4*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    _tmp8 = _tmp2*_tmp5
    _out_0_0 = _tmp3*_tmp8 + _tmp6*_tmp7
    _out_1_0 = _tmp3*_tmp7 - _tmp6*_tmp8
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DRIFT_PACK = struct.Struct("2d").pack_into


def lookahead_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (lookahead).

    Returns shape (..., 2). Operations after CSE: 23.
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
            return _batched(_lookahead_drift_rows, (_q, _eta, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_drift_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_drift_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_DRIFT_CONSTANTS[0]
        _LOOKAHEAD_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LOOKAHEAD_DRIFT_PACK(_out, 0, *_res)
    return _out


def _lookahead_det_decoupling_constants(_p):
    """The terms of lookahead_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _out_0_0 = -1/2*L*(r*r)/b
    return (_out_0_0,)


#: (p, _lookahead_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _lookahead_det_decoupling_single(_q, _eta, _p):
    """lookahead_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _c = _LOOKAHEAD_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _lookahead_det_decoupling_constants(_p), None)
    _out_0_0, = _c[1]
    return [_out_0_0]


def _lookahead_det_decoupling_rows(_q, _eta, _p):
    """lookahead_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, b, r, L, = _p
    _out_0_0 = -1/2*L*r**2/b
    return [_out_0_0]


def lookahead_det_decoupling(q, eta, p):
    r"""Det Phi (lookahead).

    Returns shape (...). Operations after CSE: 5.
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
            return _batched(_lookahead_det_decoupling_rows, (_q, _eta, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_det_decoupling_single(_q.tolist(), _eta.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_det_decoupling_rows, (_q[None, :], _eta[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_DET_DECOUPLING_CONSTANTS[0]
        _LOOKAHEAD_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _lookahead_det_factors_single(_q, _eta, _p):
    """lookahead_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, _, _, _, _, b, r, L, = _p
    return [L, r, b]


def _lookahead_det_factors_rows(_q, _eta, _p):
    """lookahead_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, _, _, _, _, b, r, L, = _p
    return [L, r, b]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DET_FACTORS_PACK = struct.Struct("3d").pack_into


def lookahead_det_factors(q, eta, p):
    r"""Factors of det Phi (lookahead), ordered as the manifest's singular_set.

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
            return _batched(_lookahead_det_factors_rows, (_q, _eta, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_det_factors_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3,))[0]
    _out = _empty((3,))
    _LOOKAHEAD_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _lookahead_det_factors_D_q_single(_q, _eta, _p):
    """lookahead_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def _lookahead_det_factors_D_q_rows(_q, _eta, _p):
    """lookahead_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_DET_FACTORS_D_Q_PACK = struct.Struct("12d").pack_into


def lookahead_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (lookahead) with respect to q.

    Returns shape (..., 3, 4). Operations after CSE: 0.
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
            return _batched(_lookahead_det_factors_D_q_rows, (_q, _eta, _p,), (3, 4))
    # one state: plain floats are several times faster than NumPy scalars
    try:
        _res = _lookahead_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _p[None, :], ), (3, 4))[0]
    _out = _empty((3, 4))
    _LOOKAHEAD_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _lookahead_linearizing_torque_constants(_p):
    """The terms of lookahead_linearizing_torque that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp4 = 1.0/b
    _tmp12 = (r*r)
    _tmp15 = 1.0/(b*b)
    _tmp24 = (1/4)*_tmp12
    _k1 = L * _tmp15 * _tmp24
    _tmp25 = _tmp15*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp21 = I_w + _tmp24*(_tmp25 + m_c + 4.0*m_w)
    _tmp22 = _tmp24 * (m_c - _tmp25)
    _tmp26 = L*_tmp4
    _tmp28 = (1/2)*r
    _k2 = _tmp24 * _tmp4
    _k3 = 1 / 4 * _tmp15 * d * m_c * r ** 3
    return (_k0, _tmp4, _tmp12, _tmp15, _tmp24, _k1, _tmp25, _tmp21, _tmp22, _tmp26, _tmp28, _k2, _k3,)


#: (p, _lookahead_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _lookahead_linearizing_torque_single(_q, _eta, _v, _p):
    """lookahead_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _lookahead_linearizing_torque_constants(_p), None)
    _k0, _tmp4, _tmp12, _tmp15, _tmp24, _k1, _tmp25, _tmp21, _tmp22, _tmp26, _tmp28, _k2, _k3, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp9 = (theta_l_dot*theta_l_dot)
    _tmp10 = (theta_r_dot*theta_r_dot)
    _tmp11 = _tmp9 - _tmp10
    _tmp16 = _k1 * (-_tmp10 - _tmp9 + 2.0 * theta_l_dot * theta_r_dot)
    _tmp23 = theta_l_dot - theta_r_dot
    _tmp27 = _tmp1*_tmp26
    _tmp29 = _tmp0*_tmp26
    _tmp30 = _k2 * _tmp11
    _tmp31 = _k3 * _tmp23
    _Phi_0_0 = _tmp28*(_tmp0 - _tmp27)
    _Phi_0_1 = _tmp28*(_tmp0 + _tmp27)
    _Phi_1_0 = _tmp28*(_tmp1 + _tmp29)
    _Phi_1_1 = _tmp28*(_tmp1 - _tmp29)
    _drift_0_0 = _tmp0*_tmp16 + _tmp1*_tmp30
    _drift_1_0 = _tmp1 * _tmp16 - _tmp0 * _tmp30
    _Vr_0_0 = -_tmp31*theta_l_dot
    _Vr_1_0 = _tmp31*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1] - _drift_1_0
    _det = _Phi_0_0*_Phi_1_1 - _Phi_0_1*_Phi_1_0
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _Phi_1_0*_e_0_0)
    _Mu_0_0 = _tmp21*_uu_0_0 + _tmp22*_uu_1_0
    _Mu_1_0 = _tmp22*_uu_0_0 + _tmp21*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _lookahead_linearizing_torque_rows(_q, _eta, _v, _p):
    """lookahead_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp4 = 1/b
    _tmp9 = theta_l_dot**2
    _tmp10 = theta_r_dot**2
    _tmp11 = _tmp9 - _tmp10
    _tmp12 = r**2
    _tmp15 = 1/b**2
    _tmp24 = (1/4)*_tmp12
    _tmp16 = L*_tmp15*_tmp24*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp25 = _tmp15*(I_c + 2*I_m + d**2*m_c)
    _tmp21 = I_w + _tmp24*(_tmp25 + m_c + 4*m_w)
    _tmp22 = _tmp24 * (m_c - _tmp25)
    _tmp23 = theta_l_dot - theta_r_dot
    _tmp26 = L*_tmp4
    _tmp27 = _tmp1*_tmp26
    _tmp28 = (1/2)*r
    _tmp29 = _tmp0*_tmp26
    _tmp30 = _tmp24 * _tmp4 * _tmp11
    _tmp31 = 1 / 4 * _tmp15 * d * m_c * r ** 3 * _tmp23
    _Phi_0_0 = _tmp28*(_tmp0 - _tmp27)
    _Phi_0_1 = _tmp28*(_tmp0 + _tmp27)
    _Phi_1_0 = _tmp28*(_tmp1 + _tmp29)
    _Phi_1_1 = _tmp28*(_tmp1 - _tmp29)
    _drift_0_0 = _tmp0*_tmp16 + _tmp1*_tmp30
    _drift_1_0 = _tmp1 * _tmp16 - _tmp0 * _tmp30
    _Vr_0_0 = -_tmp31*theta_l_dot
    _Vr_1_0 = _tmp31*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1] - _drift_1_0
    _det = _Phi_0_0*_Phi_1_1 - _Phi_0_1*_Phi_1_0
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _Phi_1_0*_e_0_0)
    _Mu_0_0 = _tmp21*_uu_0_0 + _tmp22*_uu_1_0
    _Mu_1_0 = _tmp22*_uu_0_0 + _tmp21*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LOOKAHEAD_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def lookahead_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead).

    Returns shape (..., 2). Operations after CSE: 60.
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
            return _batched(_lookahead_linearizing_torque_rows, (_q, _eta, _v, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _lookahead_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_lookahead_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0]
        _LOOKAHEAD_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LOOKAHEAD_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _circle_output_constants(_p):
    """The terms of circle_output that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp11 = 1.0/b
    _tmp16 = (1/2)*r
    _k1 = L * _tmp11
    return (_k0, _tmp11, _tmp16, _k1,)


#: (p, _circle_output_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_OUTPUT_CONSTANTS = [(None, (), None)]


def _circle_output_single(_q, _eta, _c, _p):
    """circle_output for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_OUTPUT_CONSTANTS[0] = (_p[:], _circle_output_constants(_p), None)
    _k0, _tmp11, _tmp16, _k1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp12 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp13 = x0 - xf
    _tmp14 = theta_l_dot + theta_r_dot
    _tmp8 = 1.0/math.sqrt(L*(L + 2.0*_tmp0*_tmp12 + 2.0*_tmp13*_tmp3) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf))
    _tmp15 = theta_l_dot - theta_r_dot
    _tmp17 = _k1 * _tmp15
    _out_0_0 = math.sqrt((L * _tmp0 + _tmp12) ** 2 + (L * _tmp3 + _tmp13) ** 2) - R
    _out_1_0 = _tmp14*_tmp16
    _out_2_0 = _tmp16 * _tmp8 * (L * _tmp14 + _tmp0 * (_tmp12 * _tmp14 + _tmp13 * _tmp17) + _tmp3 * (_tmp13 * _tmp14 - _tmp12 * _tmp17))
    return [_out_0_0, _out_1_0, _out_2_0]


def _circle_output_rows(_q, _eta, _c, _p):
    """circle_output over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp12 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp13 = x0 - xf
    _tmp14 = theta_l_dot + theta_r_dot
    _tmp8 = 1/np.sqrt(L*(L + 2*_tmp0*_tmp12 + 2*_tmp13*_tmp3) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2)
    _tmp11 = 1/b
    _tmp15 = theta_l_dot - theta_r_dot
    _tmp16 = (1/2)*r
    _tmp17 = L*_tmp11*_tmp15
    _out_0_0 = np.sqrt((L * _tmp0 + _tmp12) ** 2 + (L * _tmp3 + _tmp13) ** 2) - R
    _out_1_0 = _tmp14*_tmp16
    _out_2_0 = _tmp16 * _tmp8 * (L * _tmp14 + _tmp0 * (_tmp12 * _tmp14 + _tmp13 * _tmp17) + _tmp3 * (_tmp13 * _tmp14 - _tmp12 * _tmp17))
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_OUTPUT_PACK = struct.Struct("3d").pack_into


def circle_output(q, eta, c, p):
    r"""Distance to a circle and forward speed: outputs and derivatives below r.

    Returns shape (..., 3). Operations after CSE: 56.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_output_rows, (_q, _eta, _c, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_output_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_OUTPUT_CONSTANTS[0]
        _CIRCLE_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _CIRCLE_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _circle_decoupling_constants(_p):
    """The terms of circle_decoupling that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp15 = (1/2)*r
    _tmp16 = L/b
    return (_k0, _tmp15, _tmp16,)


#: (p, _circle_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_DECOUPLING_CONSTANTS = [(None, (), None)]


def _circle_decoupling_single(_q, _eta, _c, _p):
    """circle_decoupling for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_DECOUPLING_CONSTANTS[0] = (_p[:], _circle_decoupling_constants(_p), None)
    _k0, _tmp15, _tmp16, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp13 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp14 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp6 = _tmp15/math.sqrt(L*(L + 2.0*_tmp1*_tmp13 + 2.0*_tmp14*_tmp4) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf))
    _tmp17 = _tmp14*_tmp16
    _tmp18 = _tmp13*_tmp16
    _out_0_0 = _tmp6 * (L + _tmp1 * (_tmp13 + _tmp17) + _tmp4 * (y0 - _tmp18 - yf))
    _out_0_1 = _tmp6 * (L + _tmp1 * (x0 - _tmp17 - xf) + _tmp4 * (_tmp14 + _tmp18))
    return [_out_0_0, _out_0_1, _tmp15, _tmp15]


def _circle_decoupling_rows(_q, _eta, _c, _p):
    """circle_decoupling over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp13 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp14 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp15 = (1/2)*r
    _tmp6 = _tmp15/np.sqrt(L*(L + 2*_tmp1*_tmp13 + 2*_tmp14*_tmp4) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2)
    _tmp16 = L/b
    _tmp17 = _tmp14*_tmp16
    _tmp18 = _tmp13*_tmp16
    _out_0_0 = _tmp6 * (L + _tmp1 * (_tmp13 + _tmp17) + _tmp4 * (y0 - _tmp18 - yf))
    _out_0_1 = _tmp6 * (L + _tmp1 * (x0 - _tmp17 - xf) + _tmp4 * (_tmp14 + _tmp18))
    return [_out_0_0, _out_0_1, _tmp15, _tmp15]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_DECOUPLING_PACK = struct.Struct("4d").pack_into


def circle_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (circle).

    Returns shape (..., 2, 2). Operations after CSE: 46.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_decoupling_rows, (_q, _eta, _c, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_DECOUPLING_CONSTANTS[0]
        _CIRCLE_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _CIRCLE_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _circle_drift_constants(_p):
    """The terms of circle_drift that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp0 = 1.0/b
    _tmp41 = L*_tmp0
    _tmp43 = (1/4)*(r*r)
    _k1 = _tmp0 * _tmp43
    _k2 = -L
    return (_k0, _tmp0, _tmp41, _tmp43, _k1, _k2,)


#: (p, _circle_drift_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_DRIFT_CONSTANTS = [(None, (), None)]


def _circle_drift_single(_q, _eta, _c, _p):
    """circle_drift for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_DRIFT_CONSTANTS[0] = (_p[:], _circle_drift_constants(_p), None)
    _k0, _tmp0, _tmp41, _tmp43, _k1, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp39 = theta_l_dot + theta_r_dot
    _tmp33 = x0 - xf
    _tmp5 = math.cos(phi)
    _tmp34 = y0 - yf
    _tmp8 = math.sin(phi)
    _tmp10 = L*(L + 2.0*_tmp33*_tmp5 + 2.0*_tmp34*_tmp8) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = L*_tmp11*(_tmp33*_tmp8 - _tmp34*_tmp5)
    _tmp40 = theta_l_dot - theta_r_dot
    _tmp44 = _tmp40*_tmp41
    _tmp18 = _tmp33*_tmp44 + _tmp34*_tmp39
    _tmp19 = 1.0/math.sqrt(_tmp10)
    _tmp22 = _tmp33*_tmp39 - _tmp34*_tmp44
    _tmp38 = L*_tmp39 + _tmp18*_tmp8 + _tmp22*_tmp5
    _tmp27 = _k1 * (_tmp12 * _tmp38 + _tmp19 * (_tmp18 * _tmp5 - _tmp22 * _tmp8))
    _tmp29 = _tmp11 * (_k2 * _tmp5 - _tmp33)
    _tmp31 = _tmp11 * (_k2 * _tmp8 - _tmp34)
    _tmp32 = _tmp43*(_tmp5*(_tmp19*(_tmp39*_tmp5 + _tmp44*_tmp8) + _tmp29*_tmp38) + _tmp8*(_tmp19*(_tmp39*_tmp8 - _tmp44*_tmp5) + _tmp31*_tmp38))
    _out_0_0 = theta_l_dot * (_tmp32 - _tmp27) + theta_r_dot * (_tmp27 + _tmp32)
    return [_out_0_0, 0]


def _circle_drift_rows(_q, _eta, _c, _p):
    """circle_drift over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/b
    _tmp39 = theta_l_dot + theta_r_dot
    _tmp33 = x0 - xf
    _tmp5 = np.cos(phi)
    _tmp34 = y0 - yf
    _tmp8 = np.sin(phi)
    _tmp10 = L*(L + 2*_tmp33*_tmp5 + 2*_tmp34*_tmp8) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = L*_tmp11*(_tmp33*_tmp8 - _tmp34*_tmp5)
    _tmp40 = theta_l_dot - theta_r_dot
    _tmp41 = L*_tmp0
    _tmp44 = _tmp40*_tmp41
    _tmp18 = _tmp33*_tmp44 + _tmp34*_tmp39
    _tmp19 = 1/np.sqrt(_tmp10)
    _tmp22 = _tmp33*_tmp39 - _tmp34*_tmp44
    _tmp38 = L*_tmp39 + _tmp18*_tmp8 + _tmp22*_tmp5
    _tmp43 = (1/4)*r**2
    _tmp27 = _tmp0*_tmp43*(_tmp12*_tmp38 + _tmp19*(_tmp18*_tmp5 - _tmp22*_tmp8))
    _tmp29 = _tmp11*(-L*_tmp5 - _tmp33)
    _tmp31 = _tmp11*(-L*_tmp8 - _tmp34)
    _tmp32 = _tmp43*(_tmp5*(_tmp19*(_tmp39*_tmp5 + _tmp44*_tmp8) + _tmp29*_tmp38) + _tmp8*(_tmp19*(_tmp39*_tmp8 - _tmp44*_tmp5) + _tmp31*_tmp38))
    _out_0_0 = theta_l_dot * (_tmp32 - _tmp27) + theta_r_dot * (_tmp27 + _tmp32)
    return [_out_0_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_DRIFT_PACK = struct.Struct("2d").pack_into


def circle_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (circle).

    Returns shape (..., 2). Operations after CSE: 89.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_drift_rows, (_q, _eta, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_drift_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_DRIFT_CONSTANTS[0]
        _CIRCLE_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _CIRCLE_DRIFT_PACK(_out, 0, *_res)
    return _out


def _circle_det_decoupling_constants(_p):
    """The terms of circle_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, r, L, = _p
    _k0 = 1 / 2 * r
    _k1 = -1 / 2 * L * (r * r)
    return (_k0, _k1,)


#: (p, _circle_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _circle_det_decoupling_single(_q, _eta, _c, _p):
    """circle_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _circle_det_decoupling_constants(_p), None)
    _k0, _k1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = x0 - xf
    _tmp3 = y0 - yf
    _out_0_0 = _k1 * (_tmp0 * _tmp2 - _tmp1 * _tmp3) / (b * math.sqrt(L * (L + 2.0 * _tmp0 * _tmp3 + 2.0 * _tmp1 * _tmp2) + x0 * (x0 - 2.0 * xf) + xf * xf + y0 * (y0 - 2.0 * yf) + yf * yf))
    return [_out_0_0]


def _circle_det_decoupling_rows(_q, _eta, _c, _p):
    """circle_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = x0 - xf
    _tmp3 = y0 - yf
    _out_0_0 = -1/2*L*r**2*(_tmp0*_tmp2 - _tmp1*_tmp3)/(b*np.sqrt(L*(L + 2*_tmp0*_tmp3 + 2*_tmp1*_tmp2) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2))
    return [_out_0_0]


def circle_det_decoupling(q, eta, c, p):
    r"""Det Phi (circle).

    Returns shape (...). Operations after CSE: 35.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_det_decoupling_rows, (_q, _eta, _c, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_det_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_DET_DECOUPLING_CONSTANTS[0]
        _CIRCLE_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _circle_det_factors_constants(_p):
    """The terms of circle_det_factors that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    return (_k0,)


#: (p, _circle_det_factors_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_DET_FACTORS_CONSTANTS = [(None, (), None)]


def _circle_det_factors_single(_q, _eta, _c, _p):
    """circle_det_factors for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    _c = _CIRCLE_DET_FACTORS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_DET_FACTORS_CONSTANTS[0] = (_p[:], _circle_det_factors_constants(_p), None)
    _k0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = x0 - xf
    _tmp3 = y0 - yf
    _out_2_0 = _tmp0*_tmp2 - _tmp1*_tmp3
    _out_4_0 = L*(L + 2.0*_tmp0*_tmp3 + 2.0*_tmp1*_tmp2) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    return [L, r, _out_2_0, b, _out_4_0]


def _circle_det_factors_rows(_q, _eta, _c, _p):
    """circle_det_factors over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = x0 - xf
    _tmp3 = y0 - yf
    _out_2_0 = _tmp0*_tmp2 - _tmp1*_tmp3
    _out_4_0 = L*(L + 2*_tmp0*_tmp3 + 2*_tmp1*_tmp2) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    return [L, r, _out_2_0, b, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_DET_FACTORS_PACK = struct.Struct("5d").pack_into


def circle_det_factors(q, eta, c, p):
    r"""Factors of det Phi (circle), ordered as the manifest's singular_set.

    Returns shape (..., 5). Operations after CSE: 26.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_det_factors_rows, (_q, _eta, _c, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_DET_FACTORS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_det_factors_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_DET_FACTORS_CONSTANTS[0]
        _CIRCLE_DET_FACTORS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _CIRCLE_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _circle_det_factors_D_q_constants(_p):
    """The terms of circle_det_factors_D_q that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp10 = r/b
    _k1 = 1 / 2 * _tmp10
    _k2 = L * _tmp10
    _tmp11 = 2.0*L
    return (_k0, _tmp10, _k1, _k2, _tmp11,)


#: (p, _circle_det_factors_D_q_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_DET_FACTORS_D_Q_CONSTANTS = [(None, (), None)]


def _circle_det_factors_D_q_single(_q, _eta, _c, _p):
    """circle_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _CIRCLE_DET_FACTORS_D_Q_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_DET_FACTORS_D_Q_CONSTANTS[0] = (_p[:], _circle_det_factors_D_q_constants(_p), None)
    _k0, _tmp10, _k1, _k2, _tmp11, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp8 = y0 - yf
    _tmp9 = x0 - xf
    _tmp3 = _k1 * (_tmp0 * _tmp8 + _tmp1 * _tmp9)
    _tmp7 = _k2 * (_tmp1 * _tmp8 - _tmp0 * _tmp9)
    _out_2_1 = -_tmp1
    _out_2_3 = -_tmp3
    _out_4_0 = _tmp1*_tmp11 + 2.0*x0 - 2.0*xf
    _out_4_1 = _tmp0*_tmp11 + 2.0*y0 - 2.0*yf
    _out_4_3 = -_tmp7
    return [0, 0, 0, 0, 0, 0, 0, 0, _tmp0, _out_2_1, _tmp3, _out_2_3, 0, 0, 0, 0, _out_4_0, _out_4_1, _tmp7, _out_4_3]


def _circle_det_factors_D_q_rows(_q, _eta, _c, _p):
    """circle_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp8 = y0 - yf
    _tmp9 = x0 - xf
    _tmp10 = r/b
    _tmp3 = (1/2)*_tmp10*(_tmp0*_tmp8 + _tmp1*_tmp9)
    _tmp7 = L * _tmp10 * (_tmp1 * _tmp8 - _tmp0 * _tmp9)
    _tmp11 = 2*L
    _out_2_1 = -_tmp1
    _out_2_3 = -_tmp3
    _out_4_0 = _tmp1*_tmp11 + 2*x0 - 2*xf
    _out_4_1 = _tmp0*_tmp11 + 2*y0 - 2*yf
    _out_4_3 = -_tmp7
    return [0, 0, 0, 0, 0, 0, 0, 0, _tmp0, _out_2_1, _tmp3, _out_2_3, 0, 0, 0, 0, _out_4_0, _out_4_1, _tmp7, _out_4_3]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_DET_FACTORS_D_Q_PACK = struct.Struct("20d").pack_into


def circle_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (circle) with respect to q.

    Returns shape (..., 5, 4). Operations after CSE: 29.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_det_factors_D_q_rows, (_q, _eta, _c, _p,), (5, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_DET_FACTORS_D_Q_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (5, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_DET_FACTORS_D_Q_CONSTANTS[0]
        _CIRCLE_DET_FACTORS_D_Q_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 4))
    _CIRCLE_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _circle_law_constants(_p):
    """The terms of circle_law that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp16 = 1.0/b
    _tmp100 = L*_tmp16
    _tmp105 = (1/2)*r
    _tmp108 = (r*r)
    _tmp117 = (1/4)*_tmp108
    _k1 = _tmp117 * _tmp16
    _k2 = L * L
    _tmp55 = 1.0/(b*b)
    _tmp80 = _tmp55*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp61 = _tmp117 * (m_c - _tmp80)
    _tmp63 = I_w + _tmp117*(_tmp80 + m_c + 4.0*m_w)
    _k3 = 1 / 4 * _tmp55 * d * m_c * r ** 3
    _k4 = 1 / 2 * _tmp108
    return (_k0, _tmp16, _tmp100, _tmp105, _tmp108, _tmp117, _k1, _k2, _tmp55, _tmp80, _tmp61, _tmp63, _k3, _k4,)


#: (p, _circle_law_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_LAW_CONSTANTS = [(None, (), None)]


def _circle_law_single(_q, _eta, _c, _g, _p):
    """circle_law for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    k1, k2, k3, y2d, = _g
    _, _, _, _, _, _, b, r, L, = _p
    _c = _CIRCLE_LAW_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_LAW_CONSTANTS[0] = (_p[:], _circle_law_constants(_p), None)
    _k0, _tmp16, _tmp100, _tmp105, _tmp108, _tmp117, _k1, _k2, _tmp55, _tmp80, _tmp61, _tmp63, _k3, _k4, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp64 = y0 - yf
    _tmp96 = L*_tmp0
    _tmp3 = _tmp64 + _tmp96
    _tmp4 = math.cos(phi)
    _tmp65 = x0 - xf
    _tmp97 = L*_tmp4
    _tmp7 = _tmp65 + _tmp97
    _tmp8 = math.sqrt(_tmp3 * _tmp3 + _tmp7 * _tmp7) - R
    _tmp83 = theta_l_dot + theta_r_dot
    _tmp98 = _tmp0*_tmp64
    _tmp99 = _tmp4*_tmp65
    _tmp11 = L*(L + 2.0*_tmp98 + 2.0*_tmp99) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    _tmp12 = 1.0/math.sqrt(_tmp11)
    _tmp87 = theta_l_dot - theta_r_dot
    _tmp101 = _tmp100*_tmp65
    _tmp20 = _tmp101*_tmp87 + _tmp64*_tmp83
    _tmp102 = _tmp100*_tmp64
    _tmp23 = _tmp65 * _tmp83 - _tmp102 * _tmp87
    _tmp74 = r*(L*_tmp83 + _tmp0*_tmp20 + _tmp23*_tmp4)
    _tmp103 = (1/2)*_tmp74
    _tmp104 = _tmp103*_tmp12
    _tmp27 = _tmp104*k1 + _tmp8*k2
    _tmp106 = _tmp105*_tmp83
    _tmp28 = k3*(_tmp106 - y2d)
    _tmp107 = _tmp105*_tmp12
    _tmp32 = _tmp107 * (L + _tmp0 * (y0 - _tmp101 - yf) + _tmp4 * (_tmp102 + _tmp65))
    _tmp33 = _tmp107 * (L + _tmp0 * (_tmp101 + _tmp64) + _tmp4 * (x0 - _tmp102 - xf))
    _tmp34 = _tmp105*(_tmp32 - _tmp33)
    _tmp35 = 1.0/_tmp34
    _tmp37 = _tmp11**(-3/2)
    _tmp95 = _tmp0*_tmp65 - _tmp4*_tmp64
    _tmp109 = _tmp37*_tmp95
    _tmp110 = L*_tmp109
    _tmp41 = _k1 * (_k2 * _tmp109 * _tmp83 + _tmp0 * (_tmp110 * _tmp20 - _tmp12 * _tmp23) + _tmp4 * (_tmp110 * _tmp23 + _tmp12 * _tmp20))
    _tmp111 = _tmp103*_tmp37
    _tmp112 = _tmp16*_tmp87
    _tmp46 = _tmp105*(_tmp0*(_tmp107*(_tmp0*_tmp83 - _tmp112*_tmp97) - _tmp111*_tmp3) + _tmp4*(_tmp107*(_tmp112*_tmp96 + _tmp4*_tmp83) - _tmp111*_tmp7))
    _tmp47 = _tmp105 * (-_tmp27 - theta_l_dot * (_tmp46 - _tmp41) - theta_r_dot * (_tmp41 + _tmp46))
    _tmp48 = _tmp35*(_tmp28*_tmp33 + _tmp47)
    _tmp49 = _tmp35*(-_tmp28*_tmp32 - _tmp47)
    _tmp115 = _k3 * _tmp87
    _out_3_0 = -_tmp27
    _out_4_0 = -_tmp28
    _out_8_0 = 1 / 2 * (_k4 + _tmp32 * _tmp32 + _tmp33 * _tmp33 + math.sqrt(((_tmp32 - _tmp105) ** 2 + (_tmp105 + _tmp33) ** 2) * ((_tmp33 - _tmp105) ** 2 + (_tmp105 + _tmp32) ** 2))) / abs(_tmp34)
    _out_9_0 = abs(_tmp95)/math.sqrt((_tmp95*_tmp95) + (_tmp98 + _tmp99)**2)
    _out_10_0 = _tmp48 * _tmp63 - _tmp115 * theta_l_dot + _tmp49 * _tmp61
    _out_11_0 = _tmp115*theta_r_dot + _tmp48*_tmp61 + _tmp49*_tmp63
    return [_tmp8, _tmp106, _tmp104, _out_3_0, _out_4_0, _tmp48, _tmp49, _tmp34, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


def _circle_law_rows(_q, _eta, _c, _g, _p):
    """circle_law over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp64 = y0 - yf
    _tmp96 = L*_tmp0
    _tmp3 = _tmp64 + _tmp96
    _tmp4 = np.cos(phi)
    _tmp65 = x0 - xf
    _tmp97 = L*_tmp4
    _tmp7 = _tmp65 + _tmp97
    _tmp8 = np.sqrt(_tmp3 ** 2 + _tmp7 ** 2) - R
    _tmp83 = theta_l_dot + theta_r_dot
    _tmp98 = _tmp0*_tmp64
    _tmp99 = _tmp4*_tmp65
    _tmp11 = L*(L + 2*_tmp98 + 2*_tmp99) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    _tmp12 = 1/np.sqrt(_tmp11)
    _tmp16 = 1/b
    _tmp87 = theta_l_dot - theta_r_dot
    _tmp100 = L*_tmp16
    _tmp101 = _tmp100*_tmp65
    _tmp20 = _tmp101*_tmp87 + _tmp64*_tmp83
    _tmp102 = _tmp100*_tmp64
    _tmp23 = _tmp65 * _tmp83 - _tmp102 * _tmp87
    _tmp74 = r*(L*_tmp83 + _tmp0*_tmp20 + _tmp23*_tmp4)
    _tmp103 = (1/2)*_tmp74
    _tmp104 = _tmp103*_tmp12
    _tmp27 = _tmp104*k1 + _tmp8*k2
    _tmp105 = (1/2)*r
    _tmp106 = _tmp105*_tmp83
    _tmp28 = k3*(_tmp106 - y2d)
    _tmp107 = _tmp105*_tmp12
    _tmp32 = _tmp107 * (L + _tmp0 * (y0 - _tmp101 - yf) + _tmp4 * (_tmp102 + _tmp65))
    _tmp33 = _tmp107 * (L + _tmp0 * (_tmp101 + _tmp64) + _tmp4 * (x0 - _tmp102 - xf))
    _tmp34 = _tmp105*(_tmp32 - _tmp33)
    _tmp35 = 1/_tmp34
    _tmp37 = _tmp11**(-3/2)
    _tmp95 = _tmp0*_tmp65 - _tmp4*_tmp64
    _tmp108 = r**2
    _tmp109 = _tmp37*_tmp95
    _tmp110 = L*_tmp109
    _tmp117 = (1/4)*_tmp108
    _tmp41 = _tmp117*_tmp16*(L**2*_tmp109*_tmp83 + _tmp0*(_tmp110*_tmp20 - _tmp12*_tmp23) + _tmp4*(_tmp110*_tmp23 + _tmp12*_tmp20))
    _tmp111 = _tmp103*_tmp37
    _tmp112 = _tmp16*_tmp87
    _tmp46 = _tmp105*(_tmp0*(_tmp107*(_tmp0*_tmp83 - _tmp112*_tmp97) - _tmp111*_tmp3) + _tmp4*(_tmp107*(_tmp112*_tmp96 + _tmp4*_tmp83) - _tmp111*_tmp7))
    _tmp47 = _tmp105 * (-_tmp27 - theta_l_dot * (_tmp46 - _tmp41) - theta_r_dot * (_tmp41 + _tmp46))
    _tmp48 = _tmp35*(_tmp28*_tmp33 + _tmp47)
    _tmp49 = _tmp35*(-_tmp28*_tmp32 - _tmp47)
    _tmp55 = 1/b**2
    _tmp80 = _tmp55*(I_c + 2*I_m + d**2*m_c)
    _tmp61 = _tmp117 * (m_c - _tmp80)
    _tmp63 = I_w + _tmp117*(_tmp80 + m_c + 4*m_w)
    _tmp115 = 1 / 4 * _tmp55 * d * m_c * r ** 3 * _tmp87
    _out_3_0 = -_tmp27
    _out_4_0 = -_tmp28
    _out_8_0 = 1 / 2 * (1 / 2 * _tmp108 + _tmp32 ** 2 + _tmp33 ** 2 + np.sqrt(((_tmp32 - _tmp105) ** 2 + (_tmp105 + _tmp33) ** 2) * ((_tmp33 - _tmp105) ** 2 + (_tmp105 + _tmp32) ** 2))) / abs(_tmp34)
    _out_9_0 = abs(_tmp95)/np.sqrt(_tmp95**2 + (_tmp98 + _tmp99)**2)
    _out_10_0 = _tmp48 * _tmp63 - _tmp115 * theta_l_dot + _tmp49 * _tmp61
    _out_11_0 = _tmp115*theta_r_dot + _tmp48*_tmp61 + _tmp49*_tmp63
    return [_tmp8, _tmp106, _tmp104, _out_3_0, _out_4_0, _tmp48, _tmp49, _tmp34, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_LAW_PACK = struct.Struct("12d").pack_into


def circle_law(q, eta, c, g, p):
    r"""Path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12). Operations after CSE: 204.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _g = g
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_g) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _g.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _g = _asarray(g, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_law_rows, (_q, _eta, _c, _g, _p,), (12,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_LAW_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_law_rows, (_q[None, :], _eta[None, :], _c[None, :], _g[None, :], _p[None, :], ), (12,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_LAW_CONSTANTS[0]
        _CIRCLE_LAW_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((12,))
    _CIRCLE_LAW_PACK(_out, 0, *_res)
    return _out


def _circle_linearizing_torque_constants(_p):
    """The terms of circle_linearizing_torque that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp10 = 1.0/b
    _tmp60 = L*_tmp10
    _tmp54 = (r*r)
    _tmp63 = (1/4)*_tmp54
    _k1 = _tmp10 * _tmp63
    _tmp38 = 1.0/(b*b)
    _tmp57 = _tmp38*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp42 = I_w + _tmp63*(_tmp57 + m_c + 4.0*m_w)
    _tmp43 = _tmp63 * (m_c - _tmp57)
    _tmp67 = (1/2)*r
    _k2 = 1 / 4 * _tmp38 * d * m_c * r ** 3
    return (_k0, _tmp10, _tmp60, _tmp54, _tmp63, _k1, _tmp38, _tmp57, _tmp42, _tmp43, _tmp67, _k2,)


#: (p, _circle_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _circle_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """circle_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _circle_linearizing_torque_constants(_p), None)
    _k0, _tmp10, _tmp60, _tmp54, _tmp63, _k1, _tmp38, _tmp57, _tmp42, _tmp43, _tmp67, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp45 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp46 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp6 = L*(L + 2.0*_tmp1*_tmp45 + 2.0*_tmp4*_tmp46) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    _tmp58 = theta_l_dot + theta_r_dot
    _tmp18 = _tmp6**(-3/2)
    _tmp19 = L * _tmp18 * (_tmp4 * _tmp45 - _tmp1 * _tmp46)
    _tmp59 = theta_l_dot - theta_r_dot
    _tmp61 = _tmp45*_tmp60
    _tmp24 = _tmp46*_tmp58 + _tmp59*_tmp61
    _tmp62 = _tmp46*_tmp60
    _tmp25 = _tmp45*_tmp58 - _tmp59*_tmp62
    _tmp50 = 1.0/math.sqrt(_tmp6)
    _tmp53 = L*_tmp58 + _tmp1*_tmp25 + _tmp24*_tmp4
    _tmp30 = _k1 * (_tmp19 * _tmp53 + _tmp50 * (_tmp1 * _tmp24 - _tmp25 * _tmp4))
    _tmp64 = L*_tmp1
    _tmp31 = _tmp18*(-_tmp45 - _tmp64)
    _tmp65 = L*_tmp4
    _tmp33 = _tmp18*(-_tmp46 - _tmp65)
    _tmp66 = _tmp10*_tmp59
    _tmp34 = _tmp63*(_tmp1*(_tmp31*_tmp53 + _tmp50*(_tmp1*_tmp58 + _tmp65*_tmp66)) + _tmp4*(_tmp33*_tmp53 + _tmp50*(_tmp4*_tmp58 - _tmp64*_tmp66)))
    _tmp68 = _tmp50*_tmp67
    _tmp69 = _k2 * _tmp59
    _Phi_0_0 = _tmp68 * (L + _tmp1 * (_tmp45 + _tmp62) + _tmp4 * (y0 - _tmp61 - yf))
    _Phi_0_1 = _tmp68 * (L + _tmp1 * (x0 - _tmp62 - xf) + _tmp4 * (_tmp46 + _tmp61))
    _drift_0_0 = theta_l_dot * (_tmp34 - _tmp30) + theta_r_dot * (_tmp30 + _tmp34)
    _Vr_0_0 = -_tmp69*theta_l_dot
    _Vr_1_0 = _tmp69*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_tmp67 - _Phi_0_1*_tmp67
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_tmp67 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _tmp67*_e_0_0)
    _Mu_0_0 = _tmp42*_uu_0_0 + _tmp43*_uu_1_0
    _Mu_1_0 = _tmp43*_uu_0_0 + _tmp42*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _circle_linearizing_torque_rows(_q, _eta, _v, _c, _p):
    """circle_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp45 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp46 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp6 = L*(L + 2*_tmp1*_tmp45 + 2*_tmp4*_tmp46) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    _tmp10 = 1/b
    _tmp58 = theta_l_dot + theta_r_dot
    _tmp18 = _tmp6**(-3/2)
    _tmp19 = L * _tmp18 * (_tmp4 * _tmp45 - _tmp1 * _tmp46)
    _tmp59 = theta_l_dot - theta_r_dot
    _tmp60 = L*_tmp10
    _tmp61 = _tmp45*_tmp60
    _tmp24 = _tmp46*_tmp58 + _tmp59*_tmp61
    _tmp62 = _tmp46*_tmp60
    _tmp25 = _tmp45*_tmp58 - _tmp59*_tmp62
    _tmp50 = 1/np.sqrt(_tmp6)
    _tmp53 = L*_tmp58 + _tmp1*_tmp25 + _tmp24*_tmp4
    _tmp54 = r**2
    _tmp63 = (1/4)*_tmp54
    _tmp30 = _tmp10*_tmp63*(_tmp19*_tmp53 + _tmp50*(_tmp1*_tmp24 - _tmp25*_tmp4))
    _tmp64 = L*_tmp1
    _tmp31 = _tmp18*(-_tmp45 - _tmp64)
    _tmp65 = L*_tmp4
    _tmp33 = _tmp18*(-_tmp46 - _tmp65)
    _tmp66 = _tmp10*_tmp59
    _tmp34 = _tmp63*(_tmp1*(_tmp31*_tmp53 + _tmp50*(_tmp1*_tmp58 + _tmp65*_tmp66)) + _tmp4*(_tmp33*_tmp53 + _tmp50*(_tmp4*_tmp58 - _tmp64*_tmp66)))
    _tmp38 = 1/b**2
    _tmp57 = _tmp38*(I_c + 2*I_m + d**2*m_c)
    _tmp42 = I_w + _tmp63*(_tmp57 + m_c + 4*m_w)
    _tmp43 = _tmp63 * (m_c - _tmp57)
    _tmp67 = (1/2)*r
    _tmp68 = _tmp50*_tmp67
    _tmp69 = 1 / 4 * _tmp38 * d * m_c * r ** 3 * _tmp59
    _Phi_0_0 = _tmp68 * (L + _tmp1 * (_tmp45 + _tmp62) + _tmp4 * (y0 - _tmp61 - yf))
    _Phi_0_1 = _tmp68 * (L + _tmp1 * (x0 - _tmp62 - xf) + _tmp4 * (_tmp46 + _tmp61))
    _drift_0_0 = theta_l_dot * (_tmp34 - _tmp30) + theta_r_dot * (_tmp30 + _tmp34)
    _Vr_0_0 = -_tmp69*theta_l_dot
    _Vr_1_0 = _tmp69*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_tmp67 - _Phi_0_1*_tmp67
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_tmp67 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _tmp67*_e_0_0)
    _Mu_0_0 = _tmp42*_uu_0_0 + _tmp43*_uu_1_0
    _Mu_1_0 = _tmp43*_uu_0_0 + _tmp42*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def circle_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle).

    Returns shape (..., 2). Operations after CSE: 133.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _v = v
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_v) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _v.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _v = _asarray(v, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_linearizing_torque_rows, (_q, _eta, _v, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_LINEARIZING_TORQUE_CONSTANTS[0]
        _CIRCLE_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _CIRCLE_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _line_output_constants(_p):
    """The terms of line_output that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp4 = (1/2)*r
    _tmp5 = 1.0/b
    return (_k0, _tmp4, _tmp5,)


#: (p, _line_output_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_OUTPUT_CONSTANTS = [(None, (), None)]


def _line_output_single(_q, _eta, _c, _p):
    """line_output for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LINE_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_OUTPUT_CONSTANTS[0] = (_p[:], _line_output_constants(_p), None)
    _k0, _tmp4, _tmp5, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = theta_l_dot + theta_r_dot
    _tmp6 = _tmp5*(theta_l_dot - theta_r_dot)
    _tmp7 = L*_tmp6
    _out_0_0 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out_1_0 = _tmp3*_tmp4
    _out_2_0 = _tmp0*_tmp4*(_tmp1*(A*_tmp3 - B*_tmp7) + _tmp2*(A*_tmp7 + B*_tmp3))
    return [_out_0_0, _out_1_0, _out_2_0]


def _line_output_rows(_q, _eta, _c, _p):
    """line_output over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = theta_l_dot + theta_r_dot
    _tmp4 = (1/2)*r
    _tmp5 = 1/b
    _tmp6 = _tmp5*(theta_l_dot - theta_r_dot)
    _tmp7 = L*_tmp6
    _out_0_0 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out_1_0 = _tmp3*_tmp4
    _out_2_0 = _tmp0*_tmp4*(_tmp1*(A*_tmp3 - B*_tmp7) + _tmp2*(A*_tmp7 + B*_tmp3))
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_OUTPUT_PACK = struct.Struct("3d").pack_into


def line_output(q, eta, c, p):
    r"""Distance to a straight line and forward speed: outputs and derivatives below r.

    Returns shape (..., 3). Operations after CSE: 35.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_output_rows, (_q, _eta, _c, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_output_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_OUTPUT_CONSTANTS[0]
        _LINE_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _LINE_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _line_decoupling_constants(_p):
    """The terms of line_decoupling that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp0 = L/b
    _tmp2 = (1/2)*r
    return (_k0, _tmp0, _tmp2,)


#: (p, _line_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_DECOUPLING_CONSTANTS = [(None, (), None)]


def _line_decoupling_single(_q, _eta, _c, _p):
    """line_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LINE_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_DECOUPLING_CONSTANTS[0] = (_p[:], _line_decoupling_constants(_p), None)
    _k0, _tmp0, _tmp2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp1 = B*_tmp0
    _tmp3 = _tmp2/math.sqrt((A*A) + (B*B))
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*math.sin(phi)
    _out_0_0 = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out_0_1 = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    return [_out_0_0, _out_0_1, _tmp2, _tmp2]


def _line_decoupling_rows(_q, _eta, _c, _p):
    """line_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/np.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*np.sin(phi)
    _out_0_0 = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out_0_1 = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    return [_out_0_0, _out_0_1, _tmp2, _tmp2]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_DECOUPLING_PACK = struct.Struct("4d").pack_into


def line_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (line).

    Returns shape (..., 2, 2). Operations after CSE: 24.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_decoupling_rows, (_q, _eta, _c, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_DECOUPLING_CONSTANTS[0]
        _LINE_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _LINE_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _line_drift_constants(_p):
    """The terms of line_drift that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp0 = 1.0/b
    _tmp13 = (1/2)*r
    return (_k0, _tmp0, _tmp13,)


#: (p, _line_drift_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_DRIFT_CONSTANTS = [(None, (), None)]


def _line_drift_single(_q, _eta, _c, _p):
    """line_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LINE_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_DRIFT_CONSTANTS[0] = (_p[:], _line_drift_constants(_p), None)
    _k0, _tmp0, _tmp13, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp6 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp9 = theta_l_dot + theta_r_dot
    _tmp10 = theta_l_dot - theta_r_dot
    _tmp11 = _tmp0*_tmp10
    _tmp12 = L*_tmp11
    _tmp8 = _tmp13*_tmp6*((A*_tmp12 + B*_tmp9)*math.cos(phi) - (A*_tmp9 - B*_tmp12)*math.sin(phi))
    _out_0_0 = -_tmp11*_tmp13*_tmp8
    return [_out_0_0, 0]


def _line_drift_rows(_q, _eta, _c, _p):
    """line_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/b
    _tmp6 = 1/np.sqrt(A**2 + B**2)
    _tmp9 = theta_l_dot + theta_r_dot
    _tmp10 = theta_l_dot - theta_r_dot
    _tmp11 = _tmp0*_tmp10
    _tmp12 = L*_tmp11
    _tmp13 = (1/2)*r
    _tmp8 = _tmp13*_tmp6*((A*_tmp12 + B*_tmp9)*np.cos(phi) - (A*_tmp9 - B*_tmp12)*np.sin(phi))
    _out_0_0 = -_tmp11*_tmp13*_tmp8
    return [_out_0_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_DRIFT_PACK = struct.Struct("2d").pack_into


def line_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (line).

    Returns shape (..., 2). Operations after CSE: 28.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_drift_rows, (_q, _eta, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_drift_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_DRIFT_CONSTANTS[0]
        _LINE_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LINE_DRIFT_PACK(_out, 0, *_res)
    return _out


def _line_det_decoupling_constants(_p):
    """The terms of line_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, r, L, = _p
    _k0 = 1 / 2 * r
    _k1 = -1 / 2 * L * (r * r)
    return (_k0, _k1,)


#: (p, _line_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _line_det_decoupling_single(_q, _eta, _c, _p):
    """line_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LINE_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _line_det_decoupling_constants(_p), None)
    _k0, _k1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _out_0_0 = _k1 * (A * math.sin(phi) - B * math.cos(phi)) / (b * math.sqrt(A * A + B * B))
    return [_out_0_0]


def _line_det_decoupling_rows(_q, _eta, _c, _p):
    """line_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _out_0_0 = -1/2*L*r**2*(A*np.sin(phi) - B*np.cos(phi))/(b*np.sqrt(A**2 + B**2))
    return [_out_0_0]


def line_det_decoupling(q, eta, c, p):
    r"""Det Phi (line).

    Returns shape (...). Operations after CSE: 17.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_det_decoupling_rows, (_q, _eta, _c, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_det_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_DET_DECOUPLING_CONSTANTS[0]
        _LINE_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _line_det_factors_constants(_p):
    """The terms of line_det_factors that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    return (_k0,)


#: (p, _line_det_factors_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_DET_FACTORS_CONSTANTS = [(None, (), None)]


def _line_det_factors_single(_q, _eta, _c, _p):
    """line_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    _c = _LINE_DET_FACTORS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_DET_FACTORS_CONSTANTS[0] = (_p[:], _line_det_factors_constants(_p), None)
    _k0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _out_2_0 = A*math.sin(phi) - B*math.cos(phi)
    _out_4_0 = (A*A) + (B*B)
    return [L, r, _out_2_0, b, _out_4_0]


def _line_det_factors_rows(_q, _eta, _c, _p):
    """line_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _out_2_0 = A*np.sin(phi) - B*np.cos(phi)
    _out_4_0 = A**2 + B**2
    return [L, r, _out_2_0, b, _out_4_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_DET_FACTORS_PACK = struct.Struct("5d").pack_into


def line_det_factors(q, eta, c, p):
    r"""Factors of det Phi (line), ordered as the manifest's singular_set.

    Returns shape (..., 5). Operations after CSE: 8.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_det_factors_rows, (_q, _eta, _c, _p,), (5,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_DET_FACTORS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_det_factors_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (5,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_DET_FACTORS_CONSTANTS[0]
        _LINE_DET_FACTORS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5,))
    _LINE_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _line_det_factors_D_q_constants(_p):
    """The terms of line_det_factors_D_q that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    return (_k0,)


#: (p, _line_det_factors_D_q_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_DET_FACTORS_D_Q_CONSTANTS = [(None, (), None)]


def _line_det_factors_D_q_single(_q, _eta, _c, _p):
    """line_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LINE_DET_FACTORS_D_Q_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_DET_FACTORS_D_Q_CONSTANTS[0] = (_p[:], _line_det_factors_D_q_constants(_p), None)
    _k0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = _k0 * (A * math.cos(phi) + B * math.sin(phi)) / b
    _out_2_3 = -_tmp0
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp0, _out_2_3, 0, 0, 0, 0, 0, 0, 0, 0]


def _line_det_factors_D_q_rows(_q, _eta, _c, _p):
    """line_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, _, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = (1/2)*r*(A*np.cos(phi) + B*np.sin(phi))/b
    _out_2_3 = -_tmp0
    return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp0, _out_2_3, 0, 0, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_DET_FACTORS_D_Q_PACK = struct.Struct("20d").pack_into


def line_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (line) with respect to q.

    Returns shape (..., 5, 4). Operations after CSE: 9.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_det_factors_D_q_rows, (_q, _eta, _c, _p,), (5, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_DET_FACTORS_D_Q_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (5, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_DET_FACTORS_D_Q_CONSTANTS[0]
        _LINE_DET_FACTORS_D_Q_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((5, 4))
    _LINE_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _line_law_constants(_p):
    """The terms of line_law that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp48 = (1/2)*r
    _tmp9 = 1.0/b
    _tmp50 = L*_tmp9
    _k1 = 1 / 2 * _tmp9 * r
    _tmp33 = (r*r)
    _tmp38 = 1.0/(b*b)
    _tmp55 = _tmp38*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp56 = (1/4)*_tmp33
    _tmp44 = _tmp56 * (m_c - _tmp55)
    _tmp46 = I_w + _tmp56*(_tmp55 + m_c + 4.0*m_w)
    _k2 = 1 / 4 * _tmp38 * d * m_c * r ** 3
    _k3 = 1 / 2 * _tmp33
    return (_k0, _tmp48, _tmp9, _tmp50, _k1, _tmp33, _tmp38, _tmp55, _tmp56, _tmp44, _tmp46, _k2, _k3,)


#: (p, _line_law_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_LAW_CONSTANTS = [(None, (), None)]


def _line_law_single(_q, _eta, _c, _g, _p):
    """line_law for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    k1, k2, k3, y2d, = _g
    _, _, _, _, _, _, b, r, L, = _p
    _c = _LINE_LAW_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_LAW_CONSTANTS[0] = (_p[:], _line_law_constants(_p), None)
    _k0, _tmp48, _tmp9, _tmp50, _k1, _tmp33, _tmp38, _tmp55, _tmp56, _tmp44, _tmp46, _k2, _k3, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _tmp47 = theta_l_dot + theta_r_dot
    _tmp5 = _tmp47*_tmp48
    _tmp49 = theta_l_dot - theta_r_dot
    _tmp51 = B*_tmp50
    _tmp12 = A*_tmp47 - _tmp49*_tmp51
    _tmp52 = A*_tmp50
    _tmp15 = B*_tmp47 + _tmp49*_tmp52
    _tmp53 = _tmp0*_tmp48
    _tmp17 = _tmp53*(_tmp1*_tmp12 + _tmp15*_tmp2)
    _tmp18 = _tmp17*k1 + _tmp3*k2
    _tmp19 = k3*(_tmp5 - y2d)
    _tmp22 = _tmp53*(_tmp1*(A - _tmp51) + _tmp2*(B + _tmp52))
    _tmp24 = _tmp1*_tmp53*(A + _tmp51)
    _tmp25 = _tmp52 - B
    _tmp54 = _tmp2*_tmp25
    _tmp26 = _tmp24 - _tmp53*_tmp54
    _tmp27 = _tmp48 * (_tmp26 - _tmp22)
    _tmp28 = 1.0/_tmp27
    _tmp29 = _tmp53*(_tmp1*_tmp15 - _tmp12*_tmp2)
    _tmp30 = _tmp48 * (_k1 * _tmp29 * _tmp49 - _tmp18)
    _tmp31 = _tmp28*(_tmp19*_tmp22 + _tmp30)
    _tmp32 = _tmp28*(-_tmp19*_tmp26 - _tmp30)
    _tmp36 = A*_tmp2 - B*_tmp1
    _tmp58 = _k2 * _tmp49
    _out_3_0 = -_tmp18
    _out_4_0 = -_tmp19
    _out_8_0 = 2.0 * (_tmp22 * _tmp22 + _tmp26 * _tmp26 + _k3 + math.sqrt(((_tmp22 - _tmp48) ** 2 + (_tmp26 + _tmp48) ** 2) * ((_tmp22 + _tmp48) ** 2 + (_tmp26 - _tmp48) ** 2))) / abs(r * (_tmp0 * _tmp54 * r + 2.0 * _tmp22 - 2.0 * _tmp24))
    _out_9_0 = abs(_tmp36)/math.sqrt((_tmp36*_tmp36) + (A*_tmp1 + B*_tmp2)**2)
    _out_10_0 = _tmp31*_tmp46 + _tmp32*_tmp44 - _tmp58*theta_l_dot
    _out_11_0 = _tmp31*_tmp44 + _tmp32*_tmp46 + _tmp58*theta_r_dot
    return [_tmp3, _tmp5, _tmp17, _out_3_0, _out_4_0, _tmp31, _tmp32, _tmp27, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


def _line_law_rows(_q, _eta, _c, _g, _p):
    """line_law over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _tmp47 = theta_l_dot + theta_r_dot
    _tmp48 = (1/2)*r
    _tmp5 = _tmp47*_tmp48
    _tmp9 = 1/b
    _tmp49 = theta_l_dot - theta_r_dot
    _tmp50 = L*_tmp9
    _tmp51 = B*_tmp50
    _tmp12 = A*_tmp47 - _tmp49*_tmp51
    _tmp52 = A*_tmp50
    _tmp15 = B*_tmp47 + _tmp49*_tmp52
    _tmp53 = _tmp0*_tmp48
    _tmp17 = _tmp53*(_tmp1*_tmp12 + _tmp15*_tmp2)
    _tmp18 = _tmp17*k1 + _tmp3*k2
    _tmp19 = k3*(_tmp5 - y2d)
    _tmp22 = _tmp53*(_tmp1*(A - _tmp51) + _tmp2*(B + _tmp52))
    _tmp24 = _tmp1*_tmp53*(A + _tmp51)
    _tmp25 = _tmp52 - B
    _tmp54 = _tmp2*_tmp25
    _tmp26 = _tmp24 - _tmp53*_tmp54
    _tmp27 = _tmp48 * (_tmp26 - _tmp22)
    _tmp28 = 1/_tmp27
    _tmp29 = _tmp53*(_tmp1*_tmp15 - _tmp12*_tmp2)
    _tmp30 = _tmp48 * (1 / 2 * _tmp9 * r * _tmp29 * _tmp49 - _tmp18)
    _tmp31 = _tmp28*(_tmp19*_tmp22 + _tmp30)
    _tmp32 = _tmp28*(-_tmp19*_tmp26 - _tmp30)
    _tmp33 = r**2
    _tmp36 = A*_tmp2 - B*_tmp1
    _tmp38 = 1/b**2
    _tmp55 = _tmp38*(I_c + 2*I_m + d**2*m_c)
    _tmp56 = (1/4)*_tmp33
    _tmp44 = _tmp56 * (m_c - _tmp55)
    _tmp46 = I_w + _tmp56*(_tmp55 + m_c + 4*m_w)
    _tmp58 = 1 / 4 * _tmp38 * d * m_c * r ** 3 * _tmp49
    _out_3_0 = -_tmp18
    _out_4_0 = -_tmp19
    _out_8_0 = 2*(_tmp22**2 + _tmp26**2 + (1/2)*_tmp33 + np.sqrt(((_tmp22 - _tmp48)**2 + (_tmp26 + _tmp48)**2)*((_tmp22 + _tmp48)**2 + (_tmp26 - _tmp48)**2)))/abs(r*(_tmp0*_tmp54*r + 2*_tmp22 - 2*_tmp24))
    _out_9_0 = abs(_tmp36)/np.sqrt(_tmp36**2 + (A*_tmp1 + B*_tmp2)**2)
    _out_10_0 = _tmp31*_tmp46 + _tmp32*_tmp44 - _tmp58*theta_l_dot
    _out_11_0 = _tmp31*_tmp44 + _tmp32*_tmp46 + _tmp58*theta_r_dot
    return [_tmp3, _tmp5, _tmp17, _out_3_0, _out_4_0, _tmp31, _tmp32, _tmp27, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_LAW_PACK = struct.Struct("12d").pack_into


def line_law(q, eta, c, g, p):
    r"""Path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12). Operations after CSE: 152.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _g = g
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_g) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _g.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _g = _asarray(g, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
            return _batched(_line_law_rows, (_q, _eta, _c, _g, _p,), (12,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_LAW_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_law_rows, (_q[None, :], _eta[None, :], _c[None, :], _g[None, :], _p[None, :], ), (12,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_LAW_CONSTANTS[0]
        _LINE_LAW_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((12,))
    _LINE_LAW_PACK(_out, 0, *_res)
    return _out


def _line_linearizing_torque_constants(_p):
    """The terms of line_linearizing_torque that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp0 = 1.0/b
    _tmp27 = L*_tmp0
    _tmp32 = (1/2)*r
    _tmp15 = (r*r)
    _tmp18 = 1.0/(b*b)
    _tmp34 = _tmp18*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp35 = (1/4)*_tmp15
    _tmp22 = I_w + _tmp35*(_tmp34 + m_c + 4.0*m_w)
    _tmp23 = _tmp35 * (m_c - _tmp34)
    _k1 = 1 / 4 * _tmp18 * d * m_c * r ** 3
    _k2 = -_tmp0 * _tmp32
    return (_k0, _tmp0, _tmp27, _tmp32, _tmp15, _tmp18, _tmp34, _tmp35, _tmp22, _tmp23, _k1, _k2,)


#: (p, _line_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _line_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LINE_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _line_linearizing_torque_constants(_p), None)
    _k0, _tmp0, _tmp27, _tmp32, _tmp15, _tmp18, _tmp34, _tmp35, _tmp22, _tmp23, _k1, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp3 = math.cos(phi)
    _tmp4 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp25 = theta_l_dot + theta_r_dot
    _tmp26 = theta_l_dot - theta_r_dot
    _tmp28 = A*_tmp27
    _tmp29 = math.sin(phi)
    _tmp31 = B*_tmp27
    _tmp33 = _tmp32*_tmp4
    _tmp14 = _tmp33 * (_tmp3 * (B * _tmp25 + _tmp26 * _tmp28) - _tmp29 * (A * _tmp25 - _tmp26 * _tmp31))
    _tmp36 = _k1 * _tmp26
    _Phi_0_0 = _tmp33*(_tmp29*(B - _tmp28) + _tmp3*(A + _tmp31))
    _Phi_0_1 = _tmp33*(_tmp29*(B + _tmp28) + _tmp3*(A - _tmp31))
    _drift_0_0 = _k2 * _tmp14 * _tmp26
    _Vr_0_0 = -_tmp36*theta_l_dot
    _Vr_1_0 = _tmp36*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_tmp32 - _Phi_0_1*_tmp32
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_tmp32 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _tmp32*_e_0_0)
    _Mu_0_0 = _tmp22*_uu_0_0 + _tmp23*_uu_1_0
    _Mu_1_0 = _tmp23*_uu_0_0 + _tmp22*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _line_linearizing_torque_rows(_q, _eta, _v, _c, _p):
    """line_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/b
    _tmp3 = np.cos(phi)
    _tmp4 = 1/np.sqrt(A**2 + B**2)
    _tmp25 = theta_l_dot + theta_r_dot
    _tmp26 = theta_l_dot - theta_r_dot
    _tmp27 = L*_tmp0
    _tmp28 = A*_tmp27
    _tmp29 = np.sin(phi)
    _tmp31 = B*_tmp27
    _tmp32 = (1/2)*r
    _tmp33 = _tmp32*_tmp4
    _tmp14 = _tmp33 * (_tmp3 * (B * _tmp25 + _tmp26 * _tmp28) - _tmp29 * (A * _tmp25 - _tmp26 * _tmp31))
    _tmp15 = r**2
    _tmp18 = 1/b**2
    _tmp34 = _tmp18*(I_c + 2*I_m + d**2*m_c)
    _tmp35 = (1/4)*_tmp15
    _tmp22 = I_w + _tmp35*(_tmp34 + m_c + 4*m_w)
    _tmp23 = _tmp35 * (m_c - _tmp34)
    _tmp36 = 1 / 4 * _tmp18 * d * m_c * r ** 3 * _tmp26
    _Phi_0_0 = _tmp33*(_tmp29*(B - _tmp28) + _tmp3*(A + _tmp31))
    _Phi_0_1 = _tmp33*(_tmp29*(B + _tmp28) + _tmp3*(A - _tmp31))
    _drift_0_0 = -_tmp0 * _tmp32 * _tmp14 * _tmp26
    _Vr_0_0 = -_tmp36*theta_l_dot
    _Vr_1_0 = _tmp36*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_tmp32 - _Phi_0_1*_tmp32
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_tmp32 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _tmp32*_e_0_0)
    _Mu_0_0 = _tmp22*_uu_0_0 + _tmp23*_uu_1_0
    _Mu_1_0 = _tmp23*_uu_0_0 + _tmp22*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def line_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line).

    Returns shape (..., 2). Operations after CSE: 68.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _v = v
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_v) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _v.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _v = _asarray(v, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_linearizing_torque_rows, (_q, _eta, _v, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_LINEARIZING_TORQUE_CONSTANTS[0]
        _LINE_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LINE_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _circle_modified_output_constants(_p):
    """The terms of circle_modified_output that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp11 = 1.0/b
    _tmp17 = (1/2)*r
    _k1 = L * _tmp11
    return (_k0, _tmp11, _tmp17, _k1,)


#: (p, _circle_modified_output_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_OUTPUT_CONSTANTS = [(None, (), None)]


def _circle_modified_output_single(_q, _eta, _c, _p):
    """circle_modified_output for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_MODIFIED_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_OUTPUT_CONSTANTS[0] = (_p[:], _circle_modified_output_constants(_p), None)
    _k0, _tmp11, _tmp17, _k1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp12 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp13 = x0 - xf
    _tmp14 = theta_l_dot + theta_r_dot
    _tmp8 = 1.0/math.sqrt(L*(L + 2.0*_tmp0*_tmp12 + 2.0*_tmp13*_tmp3) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf))
    _tmp16 = theta_l_dot - theta_r_dot
    _tmp18 = _k1 * _tmp16
    _out_0_0 = math.sqrt((L * _tmp0 + _tmp12) ** 2 + (L * _tmp3 + _tmp13) ** 2) - R
    _out_1_0 = _tmp17*(_tmp14*a1 - _tmp16*a2*(1.0 - a1))
    _out_2_0 = _tmp17 * _tmp8 * (L * _tmp14 + _tmp0 * (_tmp12 * _tmp14 + _tmp13 * _tmp18) + _tmp3 * (_tmp13 * _tmp14 - _tmp12 * _tmp18))
    return [_out_0_0, _out_1_0, _out_2_0]


def _circle_modified_output_rows(_q, _eta, _c, _p):
    """circle_modified_output over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp12 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp13 = x0 - xf
    _tmp14 = theta_l_dot + theta_r_dot
    _tmp8 = 1/np.sqrt(L*(L + 2*_tmp0*_tmp12 + 2*_tmp13*_tmp3) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2)
    _tmp11 = 1/b
    _tmp16 = theta_l_dot - theta_r_dot
    _tmp17 = (1/2)*r
    _tmp18 = L*_tmp11*_tmp16
    _out_0_0 = np.sqrt((L * _tmp0 + _tmp12) ** 2 + (L * _tmp3 + _tmp13) ** 2) - R
    _out_1_0 = _tmp17*(_tmp14*a1 - _tmp16*a2*(1 - a1))
    _out_2_0 = _tmp17 * _tmp8 * (L * _tmp14 + _tmp0 * (_tmp12 * _tmp14 + _tmp13 * _tmp18) + _tmp3 * (_tmp13 * _tmp14 - _tmp12 * _tmp18))
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_OUTPUT_PACK = struct.Struct("3d").pack_into


def circle_modified_output(q, eta, c, p):
    r"""Distance to a circle and modified speed: outputs and derivatives below r.

    Returns shape (..., 3). Operations after CSE: 61.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_output_rows, (_q, _eta, _c, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_output_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_OUTPUT_CONSTANTS[0]
        _CIRCLE_MODIFIED_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _CIRCLE_MODIFIED_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _circle_modified_decoupling_constants(_p):
    """The terms of circle_modified_decoupling that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp2 = 2.0*L
    _tmp5 = (1/2)*r
    _k1 = L * L
    _tmp8 = L/b
    return (_k0, _tmp2, _tmp5, _k1, _tmp8,)


#: (p, _circle_modified_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_DECOUPLING_CONSTANTS = [(None, (), None)]


def _circle_modified_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_decoupling for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_MODIFIED_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_DECOUPLING_CONSTANTS[0] = (_p[:], _circle_modified_decoupling_constants(_p), None)
    _k0, _tmp2, _tmp5, _k1, _tmp8, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp14 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp15 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp6 = _tmp5 / math.sqrt(_k1 + _tmp2 * (_tmp1 * _tmp14 + _tmp15 * _tmp4) + x0 * (x0 - 2.0 * xf) + xf * xf + y0 * (y0 - 2.0 * yf) + yf * yf)
    _tmp7 = L*_tmp6
    _tmp9 = _tmp14*_tmp8
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp15*_tmp8
    _tmp12 = _tmp1*_tmp6
    _tmp13 = a1*a2
    _out_0_0 = _tmp10 * (y0 - _tmp9 - yf) + _tmp12 * (_tmp11 + _tmp14) + _tmp7
    _out_0_1 = _tmp10 * (_tmp15 + _tmp9) + _tmp12 * (x0 - _tmp11 - xf) + _tmp7
    _out_1_0 = _tmp5 * (a1 - _tmp13 + a2)
    _out_1_1 = _tmp5*(_tmp13 + a1 - a2)
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


def _circle_modified_decoupling_rows(_q, _eta, _c, _p):
    """circle_modified_decoupling over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp14 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = 2*L
    _tmp15 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/np.sqrt(L**2 + _tmp2*(_tmp1*_tmp14 + _tmp15*_tmp4) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp14*_tmp8
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp15*_tmp8
    _tmp12 = _tmp1*_tmp6
    _tmp13 = a1*a2
    _out_0_0 = _tmp10 * (y0 - _tmp9 - yf) + _tmp12 * (_tmp11 + _tmp14) + _tmp7
    _out_0_1 = _tmp10 * (_tmp15 + _tmp9) + _tmp12 * (x0 - _tmp11 - xf) + _tmp7
    _out_1_0 = _tmp5 * (a1 - _tmp13 + a2)
    _out_1_1 = _tmp5*(_tmp13 + a1 - a2)
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_DECOUPLING_PACK = struct.Struct("4d").pack_into


def circle_modified_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (circle_modified).

    Returns shape (..., 2, 2). Operations after CSE: 54.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_decoupling_rows, (_q, _eta, _c, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_DECOUPLING_CONSTANTS[0]
        _CIRCLE_MODIFIED_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _CIRCLE_MODIFIED_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _circle_modified_drift_constants(_p):
    """The terms of circle_modified_drift that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp0 = 1.0/b
    _tmp41 = L*_tmp0
    _tmp43 = (1/4)*(r*r)
    _k1 = _tmp0 * _tmp43
    _k2 = -L
    return (_k0, _tmp0, _tmp41, _tmp43, _k1, _k2,)


#: (p, _circle_modified_drift_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_DRIFT_CONSTANTS = [(None, (), None)]


def _circle_modified_drift_single(_q, _eta, _c, _p):
    """circle_modified_drift for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, _, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_MODIFIED_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_DRIFT_CONSTANTS[0] = (_p[:], _circle_modified_drift_constants(_p), None)
    _k0, _tmp0, _tmp41, _tmp43, _k1, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp39 = theta_l_dot + theta_r_dot
    _tmp33 = x0 - xf
    _tmp5 = math.cos(phi)
    _tmp34 = y0 - yf
    _tmp8 = math.sin(phi)
    _tmp10 = L*(L + 2.0*_tmp33*_tmp5 + 2.0*_tmp34*_tmp8) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = L*_tmp11*(_tmp33*_tmp8 - _tmp34*_tmp5)
    _tmp40 = theta_l_dot - theta_r_dot
    _tmp44 = _tmp40*_tmp41
    _tmp18 = _tmp33*_tmp44 + _tmp34*_tmp39
    _tmp19 = 1.0/math.sqrt(_tmp10)
    _tmp22 = _tmp33*_tmp39 - _tmp34*_tmp44
    _tmp38 = L*_tmp39 + _tmp18*_tmp8 + _tmp22*_tmp5
    _tmp27 = _k1 * (_tmp12 * _tmp38 + _tmp19 * (_tmp18 * _tmp5 - _tmp22 * _tmp8))
    _tmp29 = _tmp11 * (_k2 * _tmp5 - _tmp33)
    _tmp31 = _tmp11 * (_k2 * _tmp8 - _tmp34)
    _tmp32 = _tmp43*(_tmp5*(_tmp19*(_tmp39*_tmp5 + _tmp44*_tmp8) + _tmp29*_tmp38) + _tmp8*(_tmp19*(_tmp39*_tmp8 - _tmp44*_tmp5) + _tmp31*_tmp38))
    _out_0_0 = theta_l_dot * (_tmp32 - _tmp27) + theta_r_dot * (_tmp27 + _tmp32)
    return [_out_0_0, 0]


def _circle_modified_drift_rows(_q, _eta, _c, _p):
    """circle_modified_drift over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/b
    _tmp39 = theta_l_dot + theta_r_dot
    _tmp33 = x0 - xf
    _tmp5 = np.cos(phi)
    _tmp34 = y0 - yf
    _tmp8 = np.sin(phi)
    _tmp10 = L*(L + 2*_tmp33*_tmp5 + 2*_tmp34*_tmp8) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = L*_tmp11*(_tmp33*_tmp8 - _tmp34*_tmp5)
    _tmp40 = theta_l_dot - theta_r_dot
    _tmp41 = L*_tmp0
    _tmp44 = _tmp40*_tmp41
    _tmp18 = _tmp33*_tmp44 + _tmp34*_tmp39
    _tmp19 = 1/np.sqrt(_tmp10)
    _tmp22 = _tmp33*_tmp39 - _tmp34*_tmp44
    _tmp38 = L*_tmp39 + _tmp18*_tmp8 + _tmp22*_tmp5
    _tmp43 = (1/4)*r**2
    _tmp27 = _tmp0*_tmp43*(_tmp12*_tmp38 + _tmp19*(_tmp18*_tmp5 - _tmp22*_tmp8))
    _tmp29 = _tmp11*(-L*_tmp5 - _tmp33)
    _tmp31 = _tmp11*(-L*_tmp8 - _tmp34)
    _tmp32 = _tmp43*(_tmp5*(_tmp19*(_tmp39*_tmp5 + _tmp44*_tmp8) + _tmp29*_tmp38) + _tmp8*(_tmp19*(_tmp39*_tmp8 - _tmp44*_tmp5) + _tmp31*_tmp38))
    _out_0_0 = theta_l_dot * (_tmp32 - _tmp27) + theta_r_dot * (_tmp27 + _tmp32)
    return [_out_0_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_DRIFT_PACK = struct.Struct("2d").pack_into


def circle_modified_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (circle_modified).

    Returns shape (..., 2). Operations after CSE: 89.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_drift_rows, (_q, _eta, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_drift_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_DRIFT_CONSTANTS[0]
        _CIRCLE_MODIFIED_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _CIRCLE_MODIFIED_DRIFT_PACK(_out, 0, *_res)
    return _out


def _circle_modified_det_decoupling_constants(_p):
    """The terms of circle_modified_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    _k1 = 1 / 2 * (r * r)
    return (_k0, _k1,)


#: (p, _circle_modified_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _circle_modified_det_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_MODIFIED_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _circle_modified_det_decoupling_constants(_p), None)
    _k0, _k1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp2 = math.cos(phi)
    _tmp4 = math.sin(phi)
    _tmp5 = x0 - xf
    _tmp7 = y0 - yf
    _tmp8 = _tmp2*_tmp5
    _tmp9 = _tmp4*_tmp7
    _tmp10 = L + _tmp8 + _tmp9
    _out_0_0 = _k1 * (L * a1 * (_tmp2 * _tmp7 - _tmp4 * _tmp5) + _tmp10 * a2 * b * (a1 - 1.0)) / (b * math.sqrt(L * (L + 2.0 * _tmp8 + 2.0 * _tmp9) + x0 * (x0 - 2.0 * xf) + xf * xf + y0 * (y0 - 2.0 * yf) + yf * yf))
    return [_out_0_0]


def _circle_modified_det_decoupling_rows(_q, _eta, _c, _p):
    """circle_modified_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp2 = np.cos(phi)
    _tmp4 = np.sin(phi)
    _tmp5 = x0 - xf
    _tmp7 = y0 - yf
    _tmp8 = _tmp2*_tmp5
    _tmp9 = _tmp4*_tmp7
    _tmp10 = L + _tmp8 + _tmp9
    _out_0_0 = (1/2)*r**2*(L*a1*(_tmp2*_tmp7 - _tmp4*_tmp5) + _tmp10*a2*b*(a1 - 1))/(b*np.sqrt(L*(L + 2*_tmp8 + 2*_tmp9) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2))
    return [_out_0_0]


def circle_modified_det_decoupling(q, eta, c, p):
    r"""Det Phi (circle_modified).

    Returns shape (...). Operations after CSE: 42.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_det_decoupling_rows, (_q, _eta, _c, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_det_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_DET_DECOUPLING_CONSTANTS[0]
        _CIRCLE_MODIFIED_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _circle_modified_det_factors_constants(_p):
    """The terms of circle_modified_det_factors that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    return (_k0,)


#: (p, _circle_modified_det_factors_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_DET_FACTORS_CONSTANTS = [(None, (), None)]


def _circle_modified_det_factors_single(_q, _eta, _c, _p):
    """circle_modified_det_factors for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    _c = _CIRCLE_MODIFIED_DET_FACTORS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_DET_FACTORS_CONSTANTS[0] = (_p[:], _circle_modified_det_factors_constants(_p), None)
    _k0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp2 = math.sin(phi)
    _tmp5 = math.cos(phi)
    _tmp6 = x0 - xf
    _tmp8 = y0 - yf
    _tmp9 = _tmp2*_tmp8
    _tmp10 = _tmp5*_tmp6
    _tmp11 = L + _tmp10 + _tmp9
    _out_1_0 = L * a1 * (_tmp5 * _tmp8 - _tmp2 * _tmp6) + _tmp11 * a2 * b * (a1 - 1.0)
    _out_3_0 = L*(L + 2.0*_tmp10 + 2.0*_tmp9) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    return [r, _out_1_0, b, _out_3_0]


def _circle_modified_det_factors_rows(_q, _eta, _c, _p):
    """circle_modified_det_factors over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp2 = np.sin(phi)
    _tmp5 = np.cos(phi)
    _tmp6 = x0 - xf
    _tmp8 = y0 - yf
    _tmp9 = _tmp2*_tmp8
    _tmp10 = _tmp5*_tmp6
    _tmp11 = L + _tmp10 + _tmp9
    _out_1_0 = L * a1 * (_tmp5 * _tmp8 - _tmp2 * _tmp6) + _tmp11 * a2 * b * (a1 - 1)
    _out_3_0 = L*(L + 2*_tmp10 + 2*_tmp9) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    return [r, _out_1_0, b, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_DET_FACTORS_PACK = struct.Struct("4d").pack_into


def circle_modified_det_factors(q, eta, c, p):
    r"""Factors of det Phi (circle_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4). Operations after CSE: 35.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_det_factors_rows, (_q, _eta, _c, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_DET_FACTORS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_det_factors_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_DET_FACTORS_CONSTANTS[0]
        _CIRCLE_MODIFIED_DET_FACTORS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _CIRCLE_MODIFIED_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _circle_modified_det_factors_D_q_constants(_p):
    """The terms of circle_modified_det_factors_D_q that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp28 = r/b
    _k1 = 1 / 2 * _tmp28
    _tmp30 = 2.0*L
    _k2 = L * _tmp28
    return (_k0, _tmp28, _k1, _tmp30, _k2,)


#: (p, _circle_modified_det_factors_D_q_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS = [(None, (), None)]


def _circle_modified_det_factors_D_q_single(_q, _eta, _c, _p):
    """circle_modified_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0] = (_p[:], _circle_modified_det_factors_D_q_constants(_p), None)
    _k0, _tmp28, _k1, _tmp30, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp3 = math.cos(phi)
    _tmp15 = x0 - xf
    _tmp16 = y0 - yf
    _tmp25 = _tmp0*_tmp15 - _tmp16*_tmp3
    _tmp26 = a2*b
    _tmp27 = _tmp25*_tmp26
    _tmp10 = _k1 * (_tmp27 + a1 * (L * (-_tmp0 * _tmp16 - _tmp15 * _tmp3) - _tmp27))
    _tmp23 = a1 - 1.0
    _tmp29 = L*a1
    _tmp31 = _k2 * _tmp25
    _out_1_0 = _tmp23 * _tmp3 * a2 * b - _tmp0 * _tmp29
    _out_1_1 = _tmp0*_tmp23*_tmp26 + _tmp29*_tmp3
    _out_1_3 = -_tmp10
    _out_3_0 = _tmp3*_tmp30 + 2.0*x0 - 2.0*xf
    _out_3_1 = _tmp0*_tmp30 + 2.0*y0 - 2.0*yf
    _out_3_2 = -_tmp31
    return [0, 0, 0, 0, _out_1_0, _out_1_1, _tmp10, _out_1_3, 0, 0, 0, 0, _out_3_0, _out_3_1, _out_3_2, _tmp31]


def _circle_modified_det_factors_D_q_rows(_q, _eta, _c, _p):
    """circle_modified_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp3 = np.cos(phi)
    _tmp15 = x0 - xf
    _tmp16 = y0 - yf
    _tmp25 = _tmp0*_tmp15 - _tmp16*_tmp3
    _tmp26 = a2*b
    _tmp27 = _tmp25*_tmp26
    _tmp28 = r/b
    _tmp10 = (1/2)*_tmp28*(_tmp27 + a1*(L*(-_tmp0*_tmp16 - _tmp15*_tmp3) - _tmp27))
    _tmp23 = a1 - 1
    _tmp29 = L*a1
    _tmp30 = 2*L
    _tmp31 = L * _tmp28 * _tmp25
    _out_1_0 = _tmp23 * _tmp3 * a2 * b - _tmp0 * _tmp29
    _out_1_1 = _tmp0*_tmp23*_tmp26 + _tmp29*_tmp3
    _out_1_3 = -_tmp10
    _out_3_0 = _tmp3*_tmp30 + 2*x0 - 2*xf
    _out_3_1 = _tmp0*_tmp30 + 2*y0 - 2*yf
    _out_3_2 = -_tmp31
    return [0, 0, 0, 0, _out_1_0, _out_1_1, _tmp10, _out_1_3, 0, 0, 0, 0, _out_3_0, _out_3_1, _out_3_2, _tmp31]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_DET_FACTORS_D_Q_PACK = struct.Struct("16d").pack_into


def circle_modified_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (circle_modified) with respect to q.

    Returns shape (..., 4, 4). Operations after CSE: 46.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_det_factors_D_q_rows, (_q, _eta, _c, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0]
        _CIRCLE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _CIRCLE_MODIFIED_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _circle_modified_law_constants(_p):
    """The terms of circle_modified_law that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp109 = (1/2)*r
    _tmp19 = 1.0/b
    _tmp113 = L*_tmp19
    _k1 = _tmp109 * _tmp19
    _k2 = _tmp19 * r
    _tmp62 = (r*r)
    _tmp73 = 1.0/(b*b)
    _tmp105 = _tmp73*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp127 = (1/4)*_tmp62
    _tmp78 = _tmp127 * (m_c - _tmp105)
    _tmp80 = I_w + _tmp127*(_tmp105 + m_c + 4.0*m_w)
    _k3 = 1 / 4 * _tmp73 * d * m_c * r ** 3
    _k4 = -L
    return (_k0, _tmp109, _tmp19, _tmp113, _k1, _k2, _tmp62, _tmp73, _tmp105, _tmp127, _tmp78, _tmp80, _k3, _k4,)


#: (p, _circle_modified_law_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_LAW_CONSTANTS = [(None, (), None)]


def _circle_modified_law_single(_q, _eta, _c, _g, _p):
    """circle_modified_law for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    k1, k2, k3, y2d, = _g
    _, _, _, _, _, _, b, r, L, = _p
    _c = _CIRCLE_MODIFIED_LAW_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_LAW_CONSTANTS[0] = (_p[:], _circle_modified_law_constants(_p), None)
    _k0, _tmp109, _tmp19, _tmp113, _k1, _k2, _tmp62, _tmp73, _tmp105, _tmp127, _tmp78, _tmp80, _k3, _k4, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp81 = y0 - yf
    _tmp106 = L*_tmp0
    _tmp3 = _tmp106 + _tmp81
    _tmp4 = math.cos(phi)
    _tmp82 = x0 - xf
    _tmp107 = L*_tmp4
    _tmp7 = _tmp107 + _tmp82
    _tmp8 = math.sqrt(_tmp3 * _tmp3 + _tmp7 * _tmp7) - R
    _tmp108 = theta_l_dot + theta_r_dot
    _tmp10 = _tmp108*_tmp109
    _tmp110 = theta_l_dot - theta_r_dot
    _tmp134 = a1 - 1.0
    _tmp13 = _tmp10*a1 + _tmp109*_tmp110*_tmp134*a2
    _tmp111 = _tmp0*_tmp81
    _tmp112 = _tmp4*_tmp82
    _tmp14 = L*(L + 2.0*_tmp111 + 2.0*_tmp112) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    _tmp15 = 1.0/math.sqrt(_tmp14)
    _tmp114 = _tmp113*_tmp82
    _tmp23 = _tmp108*_tmp81 + _tmp110*_tmp114
    _tmp115 = _tmp113*_tmp81
    _tmp26 = _tmp108*_tmp82 - _tmp110*_tmp115
    _tmp116 = L*_tmp10
    _tmp93 = 2.0*_tmp116 + r*(_tmp0*_tmp23 + _tmp26*_tmp4)
    _tmp117 = (1/2)*_tmp15
    _tmp118 = _tmp117*_tmp93
    _tmp30 = _tmp118*k1 + _tmp8*k2
    _tmp31 = k3*(_tmp13 - y2d)
    _tmp33 = _tmp115 - x0 + xf
    _tmp119 = _tmp109*_tmp15
    _tmp36 = _tmp119*(L + _tmp0*(_tmp114 + _tmp81))
    _tmp96 = _tmp119*_tmp33*_tmp4 - _tmp36
    _tmp39 = a1*(1.0 - a2) + a2
    _tmp41 = a1*(a2 + 1.0) - a2
    _tmp42 = _tmp114 - y0 + yf
    _tmp43 = _tmp119*(L + _tmp4*(_tmp115 + _tmp82))
    _tmp97 = _tmp0*_tmp119*_tmp42 - _tmp43
    _tmp120 = r*(_tmp39*_tmp96 - _tmp41*_tmp97)
    _tmp45 = (1/2)*_tmp120
    _tmp46 = 1.0/_tmp45
    _tmp48 = _tmp14**(-3/2)
    _tmp121 = _tmp0*_tmp82 - _tmp4*_tmp81
    _tmp130 = L*_tmp121
    _tmp49 = _tmp130*_tmp48
    _tmp52 = _k1 * (_tmp109 * (_tmp0 * (_tmp23 * _tmp49 - _tmp15 * _tmp26) + _tmp4 * (_tmp15 * _tmp23 + _tmp26 * _tmp49)) + _tmp116 * _tmp49)
    _tmp122 = (1/2)*_tmp48*_tmp93
    _tmp123 = _k2 * _tmp110
    _tmp131 = 2.0*_tmp10
    _tmp57 = _tmp109*(_tmp0*(_tmp117*(_tmp0*_tmp131 - _tmp107*_tmp123) - _tmp122*_tmp3) + _tmp4*(_tmp117*(_tmp106*_tmp123 + _tmp131*_tmp4) - _tmp122*_tmp7))
    _tmp58 = -_tmp30 - theta_l_dot * (_tmp57 - _tmp52) - theta_r_dot * (_tmp52 + _tmp57)
    _tmp60 = _tmp46 * (_k0 * _tmp41 * _tmp58 - _tmp31 * _tmp96)
    _tmp124 = _tmp109*_tmp39
    _tmp61 = _tmp46 * (_tmp31 * _tmp97 - _tmp124 * _tmp58)
    _tmp125 = _tmp111 + _tmp112
    _tmp126 = a2*b
    _tmp132 = L + _tmp125
    _tmp72 = _tmp126*_tmp132*_tmp134 - _tmp130*a1
    _tmp128 = _tmp109*_tmp41
    _tmp129 = _k3 * _tmp110
    _tmp133 = _tmp121*_tmp126
    _out_3_0 = -_tmp30
    _out_4_0 = -_tmp31
    _out_8_0 = (_tmp127*((_tmp39*_tmp39) + (_tmp41*_tmp41)) + (_tmp96*_tmp96) + (_tmp97*_tmp97) + math.sqrt(((-_tmp124 - _tmp96)**2 + (_tmp128 - _tmp97)**2)*((_tmp124 - _tmp96)**2 + (-_tmp128 - _tmp97)**2)))/abs(_tmp120)
    _out_9_0 = abs(_tmp72) / math.sqrt(_tmp72 * _tmp72 + (_tmp133 + a1 * (_k4 * _tmp125 - _tmp133)) ** 2)
    _out_10_0 = _tmp60 * _tmp80 - _tmp129 * theta_l_dot + _tmp61 * _tmp78
    _out_11_0 = _tmp129*theta_r_dot + _tmp60*_tmp78 + _tmp61*_tmp80
    return [_tmp8, _tmp13, _tmp118, _out_3_0, _out_4_0, _tmp60, _tmp61, _tmp45, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


def _circle_modified_law_rows(_q, _eta, _c, _g, _p):
    """circle_modified_law over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp81 = y0 - yf
    _tmp106 = L*_tmp0
    _tmp3 = _tmp106 + _tmp81
    _tmp4 = np.cos(phi)
    _tmp82 = x0 - xf
    _tmp107 = L*_tmp4
    _tmp7 = _tmp107 + _tmp82
    _tmp8 = np.sqrt(_tmp3 ** 2 + _tmp7 ** 2) - R
    _tmp108 = theta_l_dot + theta_r_dot
    _tmp109 = (1/2)*r
    _tmp10 = _tmp108*_tmp109
    _tmp110 = theta_l_dot - theta_r_dot
    _tmp134 = a1 - 1
    _tmp13 = _tmp10*a1 + _tmp109*_tmp110*_tmp134*a2
    _tmp111 = _tmp0*_tmp81
    _tmp112 = _tmp4*_tmp82
    _tmp14 = L*(L + 2*_tmp111 + 2*_tmp112) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    _tmp15 = 1/np.sqrt(_tmp14)
    _tmp19 = 1/b
    _tmp113 = L*_tmp19
    _tmp114 = _tmp113*_tmp82
    _tmp23 = _tmp108*_tmp81 + _tmp110*_tmp114
    _tmp115 = _tmp113*_tmp81
    _tmp26 = _tmp108*_tmp82 - _tmp110*_tmp115
    _tmp116 = L*_tmp10
    _tmp93 = 2*_tmp116 + r*(_tmp0*_tmp23 + _tmp26*_tmp4)
    _tmp117 = (1/2)*_tmp15
    _tmp118 = _tmp117*_tmp93
    _tmp30 = _tmp118*k1 + _tmp8*k2
    _tmp31 = k3*(_tmp13 - y2d)
    _tmp33 = _tmp115 - x0 + xf
    _tmp119 = _tmp109*_tmp15
    _tmp36 = _tmp119*(L + _tmp0*(_tmp114 + _tmp81))
    _tmp96 = _tmp119*_tmp33*_tmp4 - _tmp36
    _tmp39 = a1*(1 - a2) + a2
    _tmp41 = a1*(a2 + 1) - a2
    _tmp42 = _tmp114 - y0 + yf
    _tmp43 = _tmp119*(L + _tmp4*(_tmp115 + _tmp82))
    _tmp97 = _tmp0*_tmp119*_tmp42 - _tmp43
    _tmp120 = r*(_tmp39*_tmp96 - _tmp41*_tmp97)
    _tmp45 = (1/2)*_tmp120
    _tmp46 = 1/_tmp45
    _tmp48 = _tmp14**(-3/2)
    _tmp121 = _tmp0*_tmp82 - _tmp4*_tmp81
    _tmp130 = L*_tmp121
    _tmp49 = _tmp130*_tmp48
    _tmp52 = _tmp109 * _tmp19 * (_tmp109 * (_tmp0 * (_tmp23 * _tmp49 - _tmp15 * _tmp26) + _tmp4 * (_tmp15 * _tmp23 + _tmp26 * _tmp49)) + _tmp116 * _tmp49)
    _tmp122 = (1/2)*_tmp48*_tmp93
    _tmp123 = _tmp19 * r * _tmp110
    _tmp131 = 2*_tmp10
    _tmp57 = _tmp109*(_tmp0*(_tmp117*(_tmp0*_tmp131 - _tmp107*_tmp123) - _tmp122*_tmp3) + _tmp4*(_tmp117*(_tmp106*_tmp123 + _tmp131*_tmp4) - _tmp122*_tmp7))
    _tmp58 = -_tmp30 - theta_l_dot * (_tmp57 - _tmp52) - theta_r_dot * (_tmp52 + _tmp57)
    _tmp60 = _tmp46 * (1 / 2 * r * _tmp41 * _tmp58 - _tmp31 * _tmp96)
    _tmp124 = _tmp109*_tmp39
    _tmp61 = _tmp46 * (_tmp31 * _tmp97 - _tmp124 * _tmp58)
    _tmp62 = r**2
    _tmp125 = _tmp111 + _tmp112
    _tmp126 = a2*b
    _tmp132 = L + _tmp125
    _tmp72 = _tmp126*_tmp132*_tmp134 - _tmp130*a1
    _tmp73 = 1/b**2
    _tmp105 = _tmp73*(I_c + 2*I_m + d**2*m_c)
    _tmp127 = (1/4)*_tmp62
    _tmp78 = _tmp127 * (m_c - _tmp105)
    _tmp80 = I_w + _tmp127*(_tmp105 + m_c + 4*m_w)
    _tmp128 = _tmp109*_tmp41
    _tmp129 = 1 / 4 * _tmp73 * d * m_c * r ** 3 * _tmp110
    _tmp133 = _tmp121*_tmp126
    _out_3_0 = -_tmp30
    _out_4_0 = -_tmp31
    _out_8_0 = (_tmp127*(_tmp39**2 + _tmp41**2) + _tmp96**2 + _tmp97**2 + np.sqrt(((-_tmp124 - _tmp96)**2 + (_tmp128 - _tmp97)**2)*((_tmp124 - _tmp96)**2 + (-_tmp128 - _tmp97)**2)))/abs(_tmp120)
    _out_9_0 = abs(_tmp72)/np.sqrt(_tmp72**2 + (_tmp133 + a1*(-L*_tmp125 - _tmp133))**2)
    _out_10_0 = _tmp60 * _tmp80 - _tmp129 * theta_l_dot + _tmp61 * _tmp78
    _out_11_0 = _tmp129*theta_r_dot + _tmp60*_tmp78 + _tmp61*_tmp80
    return [_tmp8, _tmp13, _tmp118, _out_3_0, _out_4_0, _tmp60, _tmp61, _tmp45, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_LAW_PACK = struct.Struct("12d").pack_into


def circle_modified_law(q, eta, c, g, p):
    r"""Path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12). Operations after CSE: 244.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _g = g
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_g) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _g.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _g = _asarray(g, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_law_rows, (_q, _eta, _c, _g, _p,), (12,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_LAW_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_law_rows, (_q[None, :], _eta[None, :], _c[None, :], _g[None, :], _p[None, :], ), (12,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_LAW_CONSTANTS[0]
        _CIRCLE_MODIFIED_LAW_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((12,))
    _CIRCLE_MODIFIED_LAW_PACK(_out, 0, *_res)
    return _out


def _circle_modified_linearizing_torque_constants(_p):
    """The terms of circle_modified_linearizing_torque that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp10 = 1.0/b
    _tmp61 = L*_tmp10
    _tmp55 = (r*r)
    _tmp64 = (1/4)*_tmp55
    _k1 = _tmp10 * _tmp64
    _tmp39 = 1.0/(b*b)
    _tmp58 = _tmp39*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp43 = I_w + _tmp64*(_tmp58 + m_c + 4.0*m_w)
    _tmp44 = _tmp64 * (m_c - _tmp58)
    _tmp68 = (1/2)*r
    _k2 = 1 / 4 * _tmp39 * d * m_c * r ** 3
    return (_k0, _tmp10, _tmp61, _tmp55, _tmp64, _k1, _tmp39, _tmp58, _tmp43, _tmp44, _tmp68, _k2,)


#: (p, _circle_modified_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_CIRCLE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _circle_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """circle_modified_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _CIRCLE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _CIRCLE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _circle_modified_linearizing_torque_constants(_p), None)
    _k0, _tmp10, _tmp61, _tmp55, _tmp64, _k1, _tmp39, _tmp58, _tmp43, _tmp44, _tmp68, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp46 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp47 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp6 = L*(L + 2.0*_tmp1*_tmp46 + 2.0*_tmp4*_tmp47) + x0*(x0 - 2.0*xf) + (xf*xf) + y0*(y0 - 2.0*yf) + (yf*yf)
    _tmp59 = theta_l_dot + theta_r_dot
    _tmp19 = _tmp6**(-3/2)
    _tmp20 = L * _tmp19 * (_tmp4 * _tmp46 - _tmp1 * _tmp47)
    _tmp60 = theta_l_dot - theta_r_dot
    _tmp62 = _tmp46*_tmp61
    _tmp25 = _tmp47*_tmp59 + _tmp60*_tmp62
    _tmp63 = _tmp47*_tmp61
    _tmp26 = _tmp46*_tmp59 - _tmp60*_tmp63
    _tmp51 = 1.0/math.sqrt(_tmp6)
    _tmp54 = L*_tmp59 + _tmp1*_tmp26 + _tmp25*_tmp4
    _tmp31 = _k1 * (_tmp20 * _tmp54 + _tmp51 * (_tmp1 * _tmp25 - _tmp26 * _tmp4))
    _tmp65 = L*_tmp1
    _tmp32 = _tmp19*(-_tmp46 - _tmp65)
    _tmp66 = L*_tmp4
    _tmp34 = _tmp19*(-_tmp47 - _tmp66)
    _tmp67 = _tmp10*_tmp60
    _tmp35 = _tmp64*(_tmp1*(_tmp32*_tmp54 + _tmp51*(_tmp1*_tmp59 + _tmp66*_tmp67)) + _tmp4*(_tmp34*_tmp54 + _tmp51*(_tmp4*_tmp59 - _tmp65*_tmp67)))
    _tmp69 = _tmp51*_tmp68
    _tmp70 = _k2 * _tmp60
    _Phi_0_0 = _tmp69 * (L + _tmp1 * (_tmp46 + _tmp63) + _tmp4 * (y0 - _tmp62 - yf))
    _Phi_0_1 = _tmp69 * (L + _tmp1 * (x0 - _tmp63 - xf) + _tmp4 * (_tmp47 + _tmp62))
    _Phi_1_0 = _tmp68*(a1*(1.0 - a2) + a2)
    _Phi_1_1 = _tmp68*(a1*(a2 + 1.0) - a2)
    _drift_0_0 = theta_l_dot * (_tmp35 - _tmp31) + theta_r_dot * (_tmp31 + _tmp35)
    _Vr_0_0 = -_tmp70*theta_l_dot
    _Vr_1_0 = _tmp70*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_Phi_1_1 - _Phi_0_1*_Phi_1_0
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _Phi_1_0*_e_0_0)
    _Mu_0_0 = _tmp43*_uu_0_0 + _tmp44*_uu_1_0
    _Mu_1_0 = _tmp44*_uu_0_0 + _tmp43*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _circle_modified_linearizing_torque_rows(_q, _eta, _v, _c, _p):
    """circle_modified_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp46 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp47 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp6 = L*(L + 2*_tmp1*_tmp46 + 2*_tmp4*_tmp47) + x0*(x0 - 2*xf) + xf**2 + y0*(y0 - 2*yf) + yf**2
    _tmp10 = 1/b
    _tmp59 = theta_l_dot + theta_r_dot
    _tmp19 = _tmp6**(-3/2)
    _tmp20 = L * _tmp19 * (_tmp4 * _tmp46 - _tmp1 * _tmp47)
    _tmp60 = theta_l_dot - theta_r_dot
    _tmp61 = L*_tmp10
    _tmp62 = _tmp46*_tmp61
    _tmp25 = _tmp47*_tmp59 + _tmp60*_tmp62
    _tmp63 = _tmp47*_tmp61
    _tmp26 = _tmp46*_tmp59 - _tmp60*_tmp63
    _tmp51 = 1/np.sqrt(_tmp6)
    _tmp54 = L*_tmp59 + _tmp1*_tmp26 + _tmp25*_tmp4
    _tmp55 = r**2
    _tmp64 = (1/4)*_tmp55
    _tmp31 = _tmp10*_tmp64*(_tmp20*_tmp54 + _tmp51*(_tmp1*_tmp25 - _tmp26*_tmp4))
    _tmp65 = L*_tmp1
    _tmp32 = _tmp19*(-_tmp46 - _tmp65)
    _tmp66 = L*_tmp4
    _tmp34 = _tmp19*(-_tmp47 - _tmp66)
    _tmp67 = _tmp10*_tmp60
    _tmp35 = _tmp64*(_tmp1*(_tmp32*_tmp54 + _tmp51*(_tmp1*_tmp59 + _tmp66*_tmp67)) + _tmp4*(_tmp34*_tmp54 + _tmp51*(_tmp4*_tmp59 - _tmp65*_tmp67)))
    _tmp39 = 1/b**2
    _tmp58 = _tmp39*(I_c + 2*I_m + d**2*m_c)
    _tmp43 = I_w + _tmp64*(_tmp58 + m_c + 4*m_w)
    _tmp44 = _tmp64 * (m_c - _tmp58)
    _tmp68 = (1/2)*r
    _tmp69 = _tmp51*_tmp68
    _tmp70 = 1 / 4 * _tmp39 * d * m_c * r ** 3 * _tmp60
    _Phi_0_0 = _tmp69 * (L + _tmp1 * (_tmp46 + _tmp63) + _tmp4 * (y0 - _tmp62 - yf))
    _Phi_0_1 = _tmp69 * (L + _tmp1 * (x0 - _tmp63 - xf) + _tmp4 * (_tmp47 + _tmp62))
    _Phi_1_0 = _tmp68*(a1*(1 - a2) + a2)
    _Phi_1_1 = _tmp68*(a1*(a2 + 1) - a2)
    _drift_0_0 = theta_l_dot * (_tmp35 - _tmp31) + theta_r_dot * (_tmp31 + _tmp35)
    _Vr_0_0 = -_tmp70*theta_l_dot
    _Vr_1_0 = _tmp70*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_Phi_1_1 - _Phi_0_1*_Phi_1_0
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _Phi_1_0*_e_0_0)
    _Mu_0_0 = _tmp43*_uu_0_0 + _tmp44*_uu_1_0
    _Mu_1_0 = _tmp44*_uu_0_0 + _tmp43*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_CIRCLE_MODIFIED_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def circle_modified_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified).

    Returns shape (..., 2). Operations after CSE: 141.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _v = v
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_v) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _v.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _v = _asarray(v, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_circle_modified_linearizing_torque_rows, (_q, _eta, _v, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _CIRCLE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _circle_modified_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_circle_modified_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _CIRCLE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0]
        _CIRCLE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _CIRCLE_MODIFIED_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _line_modified_output_constants(_p):
    """The terms of line_modified_output that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp4 = (1/2)*r
    _tmp5 = 1.0/b
    return (_k0, _tmp4, _tmp5,)


#: (p, _line_modified_output_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_OUTPUT_CONSTANTS = [(None, (), None)]


def _line_modified_output_single(_q, _eta, _c, _p):
    """line_modified_output for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LINE_MODIFIED_OUTPUT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_OUTPUT_CONSTANTS[0] = (_p[:], _line_modified_output_constants(_p), None)
    _k0, _tmp4, _tmp5, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = theta_l_dot + theta_r_dot
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp6 = _tmp5*_tmp7
    _tmp8 = L*_tmp6
    _out_0_0 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out_1_0 = _tmp4*(_tmp3*a1 - _tmp7*a2*(1.0 - a1))
    _out_2_0 = _tmp0*_tmp4*(_tmp1*(A*_tmp3 - B*_tmp8) + _tmp2*(A*_tmp8 + B*_tmp3))
    return [_out_0_0, _out_1_0, _out_2_0]


def _line_modified_output_rows(_q, _eta, _c, _p):
    """line_modified_output over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = theta_l_dot + theta_r_dot
    _tmp4 = (1/2)*r
    _tmp5 = 1/b
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp6 = _tmp5*_tmp7
    _tmp8 = L*_tmp6
    _out_0_0 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out_1_0 = _tmp4*(_tmp3*a1 - _tmp7*a2*(1 - a1))
    _out_2_0 = _tmp0*_tmp4*(_tmp1*(A*_tmp3 - B*_tmp8) + _tmp2*(A*_tmp8 + B*_tmp3))
    return [_out_0_0, _out_1_0, _out_2_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_OUTPUT_PACK = struct.Struct("3d").pack_into


def line_modified_output(q, eta, c, p):
    r"""Distance to a line and modified speed: outputs and derivatives below r.

    Returns shape (..., 3). Operations after CSE: 40.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_output_rows, (_q, _eta, _c, _p,), (3,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_OUTPUT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_output_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (3,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_OUTPUT_CONSTANTS[0]
        _LINE_MODIFIED_OUTPUT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((3,))
    _LINE_MODIFIED_OUTPUT_PACK(_out, 0, *_res)
    return _out


def _line_modified_decoupling_constants(_p):
    """The terms of line_modified_decoupling that read the parameters alone."""
    _, _, _, _, _, _, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp0 = L/b
    _tmp2 = (1/2)*r
    return (_k0, _tmp0, _tmp2,)


#: (p, _line_modified_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_DECOUPLING_CONSTANTS = [(None, (), None)]


def _line_modified_decoupling_single(_q, _eta, _c, _p):
    """line_modified_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LINE_MODIFIED_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_DECOUPLING_CONSTANTS[0] = (_p[:], _line_modified_decoupling_constants(_p), None)
    _k0, _tmp0, _tmp2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp1 = B*_tmp0
    _tmp3 = _tmp2/math.sqrt((A*A) + (B*B))
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*math.sin(phi)
    _tmp7 = a1*a2
    _out_0_0 = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out_0_1 = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    _out_1_0 = _tmp2 * (a1 - _tmp7 + a2)
    _out_1_1 = _tmp2*(_tmp7 + a1 - a2)
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


def _line_modified_decoupling_rows(_q, _eta, _c, _p):
    """line_modified_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/np.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*np.sin(phi)
    _tmp7 = a1*a2
    _out_0_0 = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out_0_1 = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    _out_1_0 = _tmp2 * (a1 - _tmp7 + a2)
    _out_1_1 = _tmp2*(_tmp7 + a1 - a2)
    return [_out_0_0, _out_0_1, _out_1_0, _out_1_1]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_DECOUPLING_PACK = struct.Struct("4d").pack_into


def line_modified_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (line_modified).

    Returns shape (..., 2, 2). Operations after CSE: 31.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_decoupling_rows, (_q, _eta, _c, _p,), (2, 2))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2, 2))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_DECOUPLING_CONSTANTS[0]
        _LINE_MODIFIED_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2, 2))
    _LINE_MODIFIED_DECOUPLING_PACK(_out, 0, *_res)
    return _out


def _line_modified_drift_constants(_p):
    """The terms of line_modified_drift that read the parameters alone."""
    _, _, _, _, _, _, b, r, _, = _p
    _k0 = 1 / 2 * r
    _tmp0 = 1.0/b
    _tmp13 = (1/2)*r
    return (_k0, _tmp0, _tmp13,)


#: (p, _line_modified_drift_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_DRIFT_CONSTANTS = [(None, (), None)]


def _line_modified_drift_single(_q, _eta, _c, _p):
    """line_modified_drift for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, _, _, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LINE_MODIFIED_DRIFT_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_DRIFT_CONSTANTS[0] = (_p[:], _line_modified_drift_constants(_p), None)
    _k0, _tmp0, _tmp13, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp6 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp9 = theta_l_dot + theta_r_dot
    _tmp10 = theta_l_dot - theta_r_dot
    _tmp11 = _tmp0*_tmp10
    _tmp12 = L*_tmp11
    _tmp8 = _tmp13*_tmp6*((A*_tmp12 + B*_tmp9)*math.cos(phi) - (A*_tmp9 - B*_tmp12)*math.sin(phi))
    _out_0_0 = -_tmp11*_tmp13*_tmp8
    return [_out_0_0, 0]


def _line_modified_drift_rows(_q, _eta, _c, _p):
    """line_modified_drift over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/b
    _tmp6 = 1/np.sqrt(A**2 + B**2)
    _tmp9 = theta_l_dot + theta_r_dot
    _tmp10 = theta_l_dot - theta_r_dot
    _tmp11 = _tmp0*_tmp10
    _tmp12 = L*_tmp11
    _tmp13 = (1/2)*r
    _tmp8 = _tmp13*_tmp6*((A*_tmp12 + B*_tmp9)*np.cos(phi) - (A*_tmp9 - B*_tmp12)*np.sin(phi))
    _out_0_0 = -_tmp11*_tmp13*_tmp8
    return [_out_0_0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_DRIFT_PACK = struct.Struct("2d").pack_into


def line_modified_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (line_modified).

    Returns shape (..., 2). Operations after CSE: 28.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_drift_rows, (_q, _eta, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_DRIFT_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_drift_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_DRIFT_CONSTANTS[0]
        _LINE_MODIFIED_DRIFT_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LINE_MODIFIED_DRIFT_PACK(_out, 0, *_res)
    return _out


def _line_modified_det_decoupling_constants(_p):
    """The terms of line_modified_det_decoupling that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    _k1 = 1 / 2 * (r * r)
    return (_k0, _k1,)


#: (p, _line_modified_det_decoupling_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_DET_DECOUPLING_CONSTANTS = [(None, (), None)]


def _line_modified_det_decoupling_single(_q, _eta, _c, _p):
    """line_modified_det_decoupling for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LINE_MODIFIED_DET_DECOUPLING_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_DET_DECOUPLING_CONSTANTS[0] = (_p[:], _line_modified_det_decoupling_constants(_p), None)
    _k0, _k1, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp3 = a2*b
    _out_0_0 = _k1 * (a1 * (A * (_tmp1 * a2 * b - L * _tmp0) + B * (L * _tmp1 + _tmp0 * _tmp3)) - _tmp3 * (A * _tmp1 + B * _tmp0)) / (b * math.sqrt(A * A + B * B))
    return [_out_0_0]


def _line_modified_det_decoupling_rows(_q, _eta, _c, _p):
    """line_modified_det_decoupling over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp3 = a2*b
    _out_0_0 = 1 / 2 * r ** 2 * (a1 * (A * (_tmp1 * a2 * b - L * _tmp0) + B * (L * _tmp1 + _tmp0 * _tmp3)) - _tmp3 * (A * _tmp1 + B * _tmp0)) / (b * np.sqrt(A ** 2 + B ** 2))
    return [_out_0_0]


def line_modified_det_decoupling(q, eta, c, p):
    r"""Det Phi (line_modified).

    Returns shape (...). Operations after CSE: 29.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_det_decoupling_rows, (_q, _eta, _c, _p,), ())
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_DET_DECOUPLING_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_det_decoupling_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), ())[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_DET_DECOUPLING_CONSTANTS[0]
        _LINE_MODIFIED_DET_DECOUPLING_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    return _array(_res[0], _float)


def _line_modified_det_factors_constants(_p):
    """The terms of line_modified_det_factors that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    return (_k0,)


#: (p, _line_modified_det_factors_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_DET_FACTORS_CONSTANTS = [(None, (), None)]


def _line_modified_det_factors_single(_q, _eta, _c, _p):
    """line_modified_det_factors for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    _c = _LINE_MODIFIED_DET_FACTORS_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_DET_FACTORS_CONSTANTS[0] = (_p[:], _line_modified_det_factors_constants(_p), None)
    _k0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp3 = a2*b
    _out_1_0 = a1 * (A * (_tmp1 * a2 * b - L * _tmp0) + B * (L * _tmp1 + _tmp0 * _tmp3)) - _tmp3 * (A * _tmp1 + B * _tmp0)
    _out_3_0 = (A*A) + (B*B)
    return [r, _out_1_0, b, _out_3_0]


def _line_modified_det_factors_rows(_q, _eta, _c, _p):
    """line_modified_det_factors over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp3 = a2*b
    _out_1_0 = a1 * (A * (_tmp1 * a2 * b - L * _tmp0) + B * (L * _tmp1 + _tmp0 * _tmp3)) - _tmp3 * (A * _tmp1 + B * _tmp0)
    _out_3_0 = A**2 + B**2
    return [r, _out_1_0, b, _out_3_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_DET_FACTORS_PACK = struct.Struct("4d").pack_into


def line_modified_det_factors(q, eta, c, p):
    r"""Factors of det Phi (line_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4). Operations after CSE: 22.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_det_factors_rows, (_q, _eta, _c, _p,), (4,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_DET_FACTORS_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_det_factors_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (4,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_DET_FACTORS_CONSTANTS[0]
        _LINE_MODIFIED_DET_FACTORS_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4,))
    _LINE_MODIFIED_DET_FACTORS_PACK(_out, 0, *_res)
    return _out


def _line_modified_det_factors_D_q_constants(_p):
    """The terms of line_modified_det_factors_D_q that read the parameters alone."""
    _, _, _, _, _, _, _, r, _, = _p
    _k0 = 1 / 2 * r
    return (_k0,)


#: (p, _line_modified_det_factors_D_q_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS = [(None, (), None)]


def _line_modified_det_factors_D_q_single(_q, _eta, _c, _p):
    """line_modified_det_factors_D_q for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, L, = _p
    _c = _LINE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0] = (_p[:], _line_modified_det_factors_D_q_constants(_p), None)
    _k0, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp5 = a2*b
    _tmp4 = _k0 * (_tmp5 * (A * _tmp2 - B * _tmp0) + a1 * (B * (_tmp0 * a2 * b - L * _tmp2) - A * (L * _tmp0 + _tmp2 * _tmp5))) / b
    _out_1_3 = -_tmp4
    return [0, 0, 0, 0, 0, 0, _tmp4, _out_1_3, 0, 0, 0, 0, 0, 0, 0, 0]


def _line_modified_det_factors_D_q_rows(_q, _eta, _c, _p):
    """line_modified_det_factors_D_q over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp5 = a2*b
    _tmp4 = 1 / 2 * r * (_tmp5 * (A * _tmp2 - B * _tmp0) + a1 * (B * (_tmp0 * a2 * b - L * _tmp2) - A * (L * _tmp0 + _tmp2 * _tmp5))) / b
    _out_1_3 = -_tmp4
    return [0, 0, 0, 0, 0, 0, _tmp4, _out_1_3, 0, 0, 0, 0, 0, 0, 0, 0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_DET_FACTORS_D_Q_PACK = struct.Struct("16d").pack_into


def line_modified_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (line_modified) with respect to q.

    Returns shape (..., 4, 4). Operations after CSE: 23.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_det_factors_D_q_rows, (_q, _eta, _c, _p,), (4, 4))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_det_factors_D_q_rows, (_q[None, :], _eta[None, :], _c[None, :], _p[None, :], ), (4, 4))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0]
        _LINE_MODIFIED_DET_FACTORS_D_Q_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((4, 4))
    _LINE_MODIFIED_DET_FACTORS_D_Q_PACK(_out, 0, *_res)
    return _out


def _line_modified_law_constants(_p):
    """The terms of line_modified_law that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp60 = (1/2)*r
    _tmp13 = 1.0/b
    _tmp61 = L*_tmp13
    _k1 = -_tmp60
    _k2 = _tmp13 * _tmp60
    _tmp42 = (r*r)
    _tmp48 = 1.0/(b*b)
    _tmp73 = _tmp48*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp74 = (1/4)*_tmp42
    _tmp53 = _tmp74 * (m_c - _tmp73)
    _tmp55 = I_w + _tmp74*(_tmp73 + m_c + 4.0*m_w)
    _k3 = 1 / 4 * _tmp48 * d * m_c * r ** 3
    return (_k0, _tmp60, _tmp13, _tmp61, _k1, _k2, _tmp42, _tmp48, _tmp73, _tmp74, _tmp53, _tmp55, _k3,)


#: (p, _line_modified_law_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_LAW_CONSTANTS = [(None, (), None)]


def _line_modified_law_single(_q, _eta, _c, _g, _p):
    """line_modified_law for one state: arguments lists of floats, a list of floats returned."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    k1, k2, k3, y2d, = _g
    _, _, _, _, _, _, b, r, L, = _p
    _c = _LINE_MODIFIED_LAW_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_LAW_CONSTANTS[0] = (_p[:], _line_modified_law_constants(_p), None)
    _k0, _tmp60, _tmp13, _tmp61, _k1, _k2, _tmp42, _tmp48, _tmp73, _tmp74, _tmp53, _tmp55, _k3, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp0 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp1 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp56 = L*_tmp1
    _tmp57 = L*_tmp3
    _tmp5 = _tmp0*(A*(_tmp56 + x0) + B*(_tmp57 + y0) + C)
    _tmp58 = theta_l_dot - theta_r_dot
    _tmp59 = theta_l_dot + theta_r_dot
    _tmp9 = _tmp60 * (_tmp59 * a1 - _tmp58 * a2 * (1.0 - a1))
    _tmp62 = B*_tmp61
    _tmp16 = A*_tmp59 - _tmp58*_tmp62
    _tmp63 = A*_tmp61
    _tmp19 = B*_tmp59 + _tmp58*_tmp63
    _tmp64 = _tmp0*_tmp60
    _tmp21 = _tmp64*(_tmp1*_tmp16 + _tmp19*_tmp3)
    _tmp22 = _tmp21*k1 + _tmp5*k2
    _tmp23 = k3*(_tmp9 - y2d)
    _tmp26 = _tmp64*(_tmp1*(A - _tmp62) + _tmp3*(B + _tmp63))
    _tmp28 = a1*(1.0 - a2) + a2
    _tmp31 = a1*(a2 + 1.0) - a2
    _tmp32 = _tmp1*_tmp64*(A + _tmp62)
    _tmp33 = _tmp63 - B
    _tmp65 = _tmp3*_tmp33*_tmp64 - _tmp32
    _tmp66 = _tmp26*_tmp28
    _tmp76 = _tmp31*_tmp65 + _tmp66
    _tmp35 = _k1 * _tmp76
    _tmp36 = 1.0/_tmp35
    _tmp37 = _tmp64*(_tmp1*_tmp19 - _tmp16*_tmp3)
    _tmp38 = _k2 * _tmp37 * _tmp58 - _tmp22
    _tmp68 = _tmp31*_tmp60
    _tmp40 = _tmp36*(_tmp23*_tmp26 + _tmp38*_tmp68)
    _tmp69 = _tmp28*_tmp60
    _tmp41 = _tmp36*(_tmp23*_tmp65 - _tmp38*_tmp69)
    _tmp70 = a2*b
    _tmp71 = _tmp57 - _tmp1 * _tmp70
    _tmp72 = _tmp3*_tmp70 + _tmp56
    _tmp47 = _tmp70*(A*_tmp1 + B*_tmp3) + a1*(A*_tmp71 - B*_tmp72)
    _tmp75 = _k3 * _tmp58
    _out_3_0 = -_tmp22
    _out_4_0 = -_tmp23
    _out_8_0 = (_tmp26 * _tmp26 + _tmp65 * _tmp65 + _tmp74 * (_tmp28 * _tmp28 + _tmp31 * _tmp31) + math.sqrt(((_tmp26 - _tmp69) ** 2 + (_tmp68 - _tmp65) ** 2) * ((_tmp26 + _tmp69) ** 2 + (-_tmp65 - _tmp68) ** 2))) / abs(_tmp76 * r)
    _out_9_0 = abs(_tmp47)/math.sqrt((_tmp47*_tmp47) + (_tmp70*(A*_tmp3 - B*_tmp1) + a1*(-A*_tmp72 - B*_tmp71))**2)
    _out_10_0 = _tmp40*_tmp55 + _tmp41*_tmp53 - _tmp75*theta_l_dot
    _out_11_0 = _tmp40*_tmp53 + _tmp41*_tmp55 + _tmp75*theta_r_dot
    return [_tmp5, _tmp9, _tmp21, _out_3_0, _out_4_0, _tmp40, _tmp41, _tmp35, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


def _line_modified_law_rows(_q, _eta, _c, _g, _p):
    """line_modified_law over states: each argument a list of one array (or scalar) per entry."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp56 = L*_tmp1
    _tmp57 = L*_tmp3
    _tmp5 = _tmp0*(A*(_tmp56 + x0) + B*(_tmp57 + y0) + C)
    _tmp58 = theta_l_dot - theta_r_dot
    _tmp59 = theta_l_dot + theta_r_dot
    _tmp60 = (1/2)*r
    _tmp9 = _tmp60 * (_tmp59 * a1 - _tmp58 * a2 * (1 - a1))
    _tmp13 = 1/b
    _tmp61 = L*_tmp13
    _tmp62 = B*_tmp61
    _tmp16 = A*_tmp59 - _tmp58*_tmp62
    _tmp63 = A*_tmp61
    _tmp19 = B*_tmp59 + _tmp58*_tmp63
    _tmp64 = _tmp0*_tmp60
    _tmp21 = _tmp64*(_tmp1*_tmp16 + _tmp19*_tmp3)
    _tmp22 = _tmp21*k1 + _tmp5*k2
    _tmp23 = k3*(_tmp9 - y2d)
    _tmp26 = _tmp64*(_tmp1*(A - _tmp62) + _tmp3*(B + _tmp63))
    _tmp28 = a1*(1 - a2) + a2
    _tmp31 = a1*(a2 + 1) - a2
    _tmp32 = _tmp1*_tmp64*(A + _tmp62)
    _tmp33 = _tmp63 - B
    _tmp65 = _tmp3*_tmp33*_tmp64 - _tmp32
    _tmp66 = _tmp26*_tmp28
    _tmp76 = _tmp31*_tmp65 + _tmp66
    _tmp35 = -_tmp60*_tmp76
    _tmp36 = 1/_tmp35
    _tmp37 = _tmp64*(_tmp1*_tmp19 - _tmp16*_tmp3)
    _tmp38 = _tmp13 * _tmp60 * _tmp37 * _tmp58 - _tmp22
    _tmp68 = _tmp31*_tmp60
    _tmp40 = _tmp36*(_tmp23*_tmp26 + _tmp38*_tmp68)
    _tmp69 = _tmp28*_tmp60
    _tmp41 = _tmp36*(_tmp23*_tmp65 - _tmp38*_tmp69)
    _tmp42 = r**2
    _tmp70 = a2*b
    _tmp71 = _tmp57 - _tmp1 * _tmp70
    _tmp72 = _tmp3*_tmp70 + _tmp56
    _tmp47 = _tmp70*(A*_tmp1 + B*_tmp3) + a1*(A*_tmp71 - B*_tmp72)
    _tmp48 = 1/b**2
    _tmp73 = _tmp48*(I_c + 2*I_m + d**2*m_c)
    _tmp74 = (1/4)*_tmp42
    _tmp53 = _tmp74 * (m_c - _tmp73)
    _tmp55 = I_w + _tmp74*(_tmp73 + m_c + 4*m_w)
    _tmp75 = 1 / 4 * _tmp48 * d * m_c * r ** 3 * _tmp58
    _out_3_0 = -_tmp22
    _out_4_0 = -_tmp23
    _out_8_0 = (_tmp26 ** 2 + _tmp65 ** 2 + _tmp74 * (_tmp28 ** 2 + _tmp31 ** 2) + np.sqrt(((_tmp26 - _tmp69) ** 2 + (_tmp68 - _tmp65) ** 2) * ((_tmp26 + _tmp69) ** 2 + (-_tmp65 - _tmp68) ** 2))) / abs(_tmp76 * r)
    _out_9_0 = abs(_tmp47)/np.sqrt(_tmp47**2 + (_tmp70*(A*_tmp3 - B*_tmp1) + a1*(-A*_tmp72 - B*_tmp71))**2)
    _out_10_0 = _tmp40*_tmp55 + _tmp41*_tmp53 - _tmp75*theta_l_dot
    _out_11_0 = _tmp40*_tmp53 + _tmp41*_tmp55 + _tmp75*theta_r_dot
    return [_tmp5, _tmp9, _tmp21, _out_3_0, _out_4_0, _tmp40, _tmp41, _tmp35, _out_8_0, _out_9_0, _out_10_0, _out_11_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_LAW_PACK = struct.Struct("12d").pack_into


def line_modified_law(q, eta, c, g, p):
    r"""Path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12). Operations after CSE: 181.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _c = c
    _g = g
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_c) is _ndarray and type(_g) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _c.dtype is _float64 and _g.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _c = _asarray(c, _float)
        _g = _asarray(g, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_law_rows, (_q, _eta, _c, _g, _p,), (12,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_LAW_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_law_rows, (_q[None, :], _eta[None, :], _c[None, :], _g[None, :], _p[None, :], ), (12,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_LAW_CONSTANTS[0]
        _LINE_MODIFIED_LAW_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((12,))
    _LINE_MODIFIED_LAW_PACK(_out, 0, *_res)
    return _out


def _line_modified_linearizing_torque_constants(_p):
    """The terms of line_modified_linearizing_torque that read the parameters alone."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    _k0 = 1 / 2 * r
    _tmp0 = 1.0/b
    _tmp28 = L*_tmp0
    _tmp33 = (1/2)*r
    _tmp16 = (r*r)
    _tmp19 = 1.0/(b*b)
    _tmp35 = _tmp19*(I_c + 2.0*I_m + (d*d)*m_c)
    _tmp36 = (1/4)*_tmp16
    _tmp23 = I_w + _tmp36*(_tmp35 + m_c + 4.0*m_w)
    _tmp24 = _tmp36 * (m_c - _tmp35)
    _k1 = 1 / 4 * _tmp19 * d * m_c * r ** 3
    _k2 = -_tmp0 * _tmp33
    return (_k0, _tmp0, _tmp28, _tmp33, _tmp16, _tmp19, _tmp35, _tmp36, _tmp23, _tmp24, _k1, _k2,)


#: (p, _line_modified_linearizing_torque_constants(p), p's bytes or None) of the latest parameter vector.
_LINE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS = [(None, (), None)]


def _line_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_modified_linearizing_torque for one state: arguments lists of floats, a list of floats returned."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, _, _, = _p
    _c = _LINE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0]
    if _p is not _c[0] and _p != _c[0]:
        _c = _LINE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0] = (_p[:], _line_modified_linearizing_torque_constants(_p), None)
    _k0, _tmp0, _tmp28, _tmp33, _tmp16, _tmp19, _tmp35, _tmp36, _tmp23, _tmp24, _k1, _k2, = _c[1]
    phi = _k0 * (theta_r - theta_l) / b
    _tmp3 = math.cos(phi)
    _tmp4 = 1.0/math.sqrt((A*A) + (B*B))
    _tmp26 = theta_l_dot + theta_r_dot
    _tmp27 = theta_l_dot - theta_r_dot
    _tmp29 = A*_tmp28
    _tmp30 = math.sin(phi)
    _tmp32 = B*_tmp28
    _tmp34 = _tmp33*_tmp4
    _tmp15 = _tmp34*(_tmp3*(B*_tmp26 + _tmp27*_tmp29) - _tmp30*(A*_tmp26 - _tmp27*_tmp32))
    _tmp37 = _k1 * _tmp27
    _Phi_0_0 = _tmp34*(_tmp3*(A + _tmp32) + _tmp30*(B - _tmp29))
    _Phi_0_1 = _tmp34*(_tmp3*(A - _tmp32) + _tmp30*(B + _tmp29))
    _Phi_1_0 = _tmp33*(a1*(1.0 - a2) + a2)
    _Phi_1_1 = _tmp33*(a1*(a2 + 1.0) - a2)
    _drift_0_0 = _k2 * _tmp15 * _tmp27
    _Vr_0_0 = -_tmp37*theta_l_dot
    _Vr_1_0 = _tmp37*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_Phi_1_1 - _Phi_0_1*_Phi_1_0
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _Phi_1_0*_e_0_0)
    _Mu_0_0 = _tmp23*_uu_0_0 + _tmp24*_uu_1_0
    _Mu_1_0 = _tmp24*_uu_0_0 + _tmp23*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


def _line_modified_linearizing_torque_rows(_q, _eta, _v, _c, _p):
    """line_modified_linearizing_torque over states: each argument a list of one array (or scalar) per entry."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = 1 / 2 * r * (theta_r - theta_l) / b
    _tmp0 = 1/b
    _tmp3 = np.cos(phi)
    _tmp4 = 1/np.sqrt(A**2 + B**2)
    _tmp26 = theta_l_dot + theta_r_dot
    _tmp27 = theta_l_dot - theta_r_dot
    _tmp28 = L*_tmp0
    _tmp29 = A*_tmp28
    _tmp30 = np.sin(phi)
    _tmp32 = B*_tmp28
    _tmp33 = (1/2)*r
    _tmp34 = _tmp33*_tmp4
    _tmp15 = _tmp34*(_tmp3*(B*_tmp26 + _tmp27*_tmp29) - _tmp30*(A*_tmp26 - _tmp27*_tmp32))
    _tmp16 = r**2
    _tmp19 = 1/b**2
    _tmp35 = _tmp19*(I_c + 2*I_m + d**2*m_c)
    _tmp36 = (1/4)*_tmp16
    _tmp23 = I_w + _tmp36*(_tmp35 + m_c + 4*m_w)
    _tmp24 = _tmp36 * (m_c - _tmp35)
    _tmp37 = 1 / 4 * _tmp19 * d * m_c * r ** 3 * _tmp27
    _Phi_0_0 = _tmp34*(_tmp3*(A + _tmp32) + _tmp30*(B - _tmp29))
    _Phi_0_1 = _tmp34*(_tmp3*(A - _tmp32) + _tmp30*(B + _tmp29))
    _Phi_1_0 = _tmp33*(a1*(1 - a2) + a2)
    _Phi_1_1 = _tmp33*(a1*(a2 + 1) - a2)
    _drift_0_0 = -_tmp0 * _tmp33 * _tmp15 * _tmp27
    _Vr_0_0 = -_tmp37*theta_l_dot
    _Vr_1_0 = _tmp37*theta_r_dot
    _e_0_0 = _v[0] - _drift_0_0
    _e_1_0 = _v[1]
    _det = _Phi_0_0*_Phi_1_1 - _Phi_0_1*_Phi_1_0
    _inv = 1.0/_det
    _uu_0_0 = _inv * (_Phi_1_1 * _e_0_0 - _Phi_0_1 * _e_1_0)
    _uu_1_0 = _inv*(_Phi_0_0*_e_1_0 - _Phi_1_0*_e_0_0)
    _Mu_0_0 = _tmp23*_uu_0_0 + _tmp24*_uu_1_0
    _Mu_1_0 = _tmp24*_uu_0_0 + _tmp23*_uu_1_0
    _out_0_0 = _Mu_0_0 + _Vr_0_0
    _out_1_0 = _Mu_1_0 + _Vr_1_0
    return [_out_0_0, _out_1_0]


#: The one-state result's floats into a fresh array (cheaper than np.array of their list).
_LINE_MODIFIED_LINEARIZING_TORQUE_PACK = struct.Struct("2d").pack_into


def line_modified_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified).

    Returns shape (..., 2). Operations after CSE: 76.
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = q
    _eta = eta
    _v = v
    _c = c
    _p = p
    if not (type(_q) is _ndarray and type(_eta) is _ndarray and type(_v) is _ndarray and type(_c) is _ndarray and type(_p) is _ndarray and _q.dtype is _float64 and _eta.dtype is _float64 and _v.dtype is _float64 and _c.dtype is _float64 and _p.dtype is _float64 and _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
        _q = _asarray(q, _float)
        _eta = _asarray(eta, _float)
        _v = _asarray(v, _float)
        _c = _asarray(c, _float)
        _p = _asarray(p, _float)
        if not (_q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1):
            return _batched(_line_modified_linearizing_torque_rows, (_q, _eta, _v, _c, _p,), (2,))
    # one state: plain floats are several times faster than NumPy scalars
    # the same parameter bytes as the constants' last computation: their own list, which
    # the single body knows by identity (no list conversion, no float-by-float compare)
    _pk = _LINE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0]
    _pb = _p.tobytes()
    _pl = _pk[0] if _pb == _pk[2] else _p.tolist()
    try:
        _res = _line_modified_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _pl)
    except (ZeroDivisionError, ValueError, OverflowError):  # NumPy's inf and nan instead
        return _batched(_line_modified_linearizing_torque_rows, (_q[None, :], _eta[None, :], _v[None, :], _c[None, :], _p[None, :], ), (2,))[0]
    if _pb != _pk[2]:  # the constants now hold this parameter vector
        _pk = _LINE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0]
        _LINE_MODIFIED_LINEARIZING_TORQUE_CONSTANTS[0] = (_pk[0], _pk[1], _pb)
    _out = _empty((2,))
    _LINE_MODIFIED_LINEARIZING_TORQUE_PACK(_out, 0, *_res)
    return _out


def _rk4_step(_x, _tau, _p, _h):
    """One classical RK4 step of h of [q', eta'] = forward_dynamics(q, eta, tau, p), tau held:
    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
    x + h/6 (k1 + 2 k2 + 2 k3 + k4), in runtime/integrate.py:rk4_step's order of operations."""
    _x0, _x1, _x2, _x3, _x4, _x5, = _x
    _h2 = 0.5 * _h
    _h6 = _h / 6.0
    _a0, _a1, _a2, _a3, _a4, _a5, = _forward_dynamics_single(_x[:4], _x[4:], _tau, _p)
    _b0, _b1, _b2, _b3, _b4, _b5, = _forward_dynamics_single([_x0 + _h2 * _a0, _x1 + _h2 * _a1, _x2 + _h2 * _a2, _x3 + _h2 * _a3, ], [_x4 + _h2 * _a4, _x5 + _h2 * _a5, ], _tau, _p)
    _c0, _c1, _c2, _c3, _c4, _c5, = _forward_dynamics_single([_x0 + _h2 * _b0, _x1 + _h2 * _b1, _x2 + _h2 * _b2, _x3 + _h2 * _b3, ], [_x4 + _h2 * _b4, _x5 + _h2 * _b5, ], _tau, _p)
    _d0, _d1, _d2, _d3, _d4, _d5, = _forward_dynamics_single([_x0 + _h * _c0, _x1 + _h * _c1, _x2 + _h * _c2, _x3 + _h * _c3, ], [_x4 + _h * _c4, _x5 + _h * _c5, ], _tau, _p)
    return [_x0 + _h6 * (_a0 + 2.0 * _b0 + 2.0 * _c0 + _d0), _x1 + _h6 * (_a1 + 2.0 * _b1 + 2.0 * _c1 + _d1), _x2 + _h6 * (_a2 + 2.0 * _b2 + 2.0 * _c2 + _d2), _x3 + _h6 * (_a3 + 2.0 * _b3 + 2.0 * _c3 + _d3), _x4 + _h6 * (_a4 + 2.0 * _b4 + 2.0 * _c4 + _d4), _x5 + _h6 * (_a5 + 2.0 * _b5 + 2.0 * _c5 + _d5), ]


def rk4_forward_dynamics(q, eta, tau, p, dt, nsteps):
    """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, 6), as the C
    backend's: ``tau`` is (2,) (held over the whole horizon) or (nsteps, 2) (held per
    step); ``k`` is ``nsteps`` unless the state became non-finite (then the finite rows only).
    """
    _x = np.concatenate([np.asarray(q, dtype=float), np.asarray(eta, dtype=float)]).tolist()
    _tau = np.asarray(tau, dtype=float)
    _taus = [_tau.tolist()] * nsteps if _tau.ndim == 1 else _tau.tolist()
    _p = np.asarray(p, dtype=float).tolist()
    _out = np.empty((nsteps, 6))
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


# ------------------------------------------------------------------ path-following stepper
# Rows through control instants with the continuous part of the law (derive/emit/law.py) in
# Python floats, as kernels.c's path_following_run does in C: observables; the hand-back test
# of a temporary path; the segment-end test; y1 to the desired path and the generator's
# trigger; a1, a2 of the modified output; the generated <family>_law; the monitor's tests and
# the torque bound; RK4 of the plant over the period with tau held. An instant at which
# Python has a decision to take, or might have one (a test within _PF_MARGIN of its
# threshold), is not applied: the row stops there with why[i] saying which test, and the
# runtime takes that instant itself (runtime/controllers/stepper.py). NumPy's hypot and
# arctan2 where the runtime's controller uses them, so the values are the same bits.

#: The stepper's memory fields, settings, reasons to stop and recorded diagnostics.
PATH_FOLLOWING_LAYOUT = {"memory": ["segment", "dk", "da", "db", "dc", "dd", "dthr", "temp", "tx", "ty", "tR", "ts", "t_angle", "case", "sigma", "a1", "a2", "det_prev", "n_temporary", "n_hand_back"], "settings": ["k1", "k2", "k3", "y2d", "a1_min", "gen", "mod", "hand_back", "cond_max", "factor_min", "torque_max", "end_kind", "end1", "end2", "end3", "end4", "end5", "end6", "end7"], "stops": ["end", "segment", "hand_back", "trigger", "turn_side", "monitor", "torque", "non_finite", "full", "far"], "diag": ["y1", "y1_active", "y1_dot_active", "y2_active", "det_phi", "cond_phi", "mode", "segment", "case", "a1", "a2", "v1", "v2"]}
PATH_FOLLOWING_LAYOUT = {k: tuple(v) for k, v in PATH_FOLLOWING_LAYOUT.items()}
#: A test closer than this (relative) to its threshold goes to Python.
_PF_MARGIN = 1e-9
_PF_TWO_PI = 6.283185307179586
_PF_INF = math.inf


def _pf_project(kind, a, b, c, d, px, py):
    """runtime/paths.py:project for one primitive (kind, a, b, c, d): distance, xi."""
    if kind == 1.0:
        return -(px - a) * d + (py - b) * c, c, d
    ex = px - a
    ey = py - b
    rho = float(np.hypot(ex, ey))
    if rho > 0.0:
        return rho - c, -d * (ey / rho), d * (ex / rho)
    return rho - c, -d * (ey / 1.0), d * 1.0


def _pf_past_end(s, px, py):
    """Progress along the active segment minus its length (>= 0: the end is reached), as
    runtime/paths.py:Segment.progress (settings end_kind, end1..end7)."""
    if s[11] == 1.0:  # line: point, direction, start abscissa; length end7
        return (((px - s[12]) * s[14] + (py - s[13]) * s[15]) - s[16]) - s[18]
    # arc: centre, sense, start angle, gap, radius; length end7
    da = s[14] * (math.atan2(py - s[13], px - s[12]) - s[15])
    gap = s[16]
    m = math.fmod(da + gap, _PF_TWO_PI)
    if m < 0.0:
        m += _PF_TWO_PI
    return (m - gap) * s[17] - s[18]


#: The law of each (line, modified) pair, indexed 2 line + modified.
_PF_LAWS = (_circle_law_single, _circle_modified_law_single, _line_law_single, _line_modified_law_single, )


def path_following_run(x, mem, pc, pp, settings, k, kend, h, substeps, every, rec, nrec,
                       last, why):
    """Advance the rows of ``x`` (n, 6) in place from their instants ``k`` (n,) towards
    ``kend``; ``mem`` (fields, n), ``nrec``, ``last`` and ``why`` are updated, records (every
    ``every``-th instant: state, torque, diagnostics) appended to ``rec`` (n, cap, 21).
    Returns the rows stopped early (kernels.c's path_following_run, in Python)."""
    n = x.shape[0]
    cap = rec.shape[1]
    hsub = h / substeps
    stopped = 0
    for i in range(n):
        xi = x[i].tolist()
        pci = pc[i].tolist()
        ppi = pp[i].tolist()
        s = settings[i].tolist()
        m = mem[:, i].tolist()
        g = [s[0], s[1], s[2], s[3]]
        gen = s[5] != 0.0
        mod = s[6] != 0.0
        hand_back = s[7] + _PF_MARGIN
        ends = s[11] != 0.0
        end_margin = -_PF_MARGIN * (1.0 + s[18])
        a1_min = s[4]
        cond_max = s[8] * (1.0 - _PF_MARGIN)
        factor_min = s[9] * (1.0 + _PF_MARGIN)
        torque_max = s[10] * (1.0 - _PF_MARGIN)
        ki = int(k[i])
        nr = int(nrec[i])
        r = None
        stop = 0
        while ki < kend:
            keep = ki % every == 0
            if keep and nr >= cap:
                stop = 8
                break
            q = xi[:4]
            eta = xi[4:]
            ob = _observables_single(q, eta, pci)
            phi = ob[0]
            px = ob[8]
            py = ob[9]
            T = m[7] == 1.0
            sigma = m[14]
            if T:  # runtime/temporary_path.py:arc_to and the hand-back rule
                s_new = (m[11] * (m[12] - float(np.arctan2(py - m[9], px - m[8])))) % _PF_TWO_PI
                if s_new <= hand_back or s_new - sigma > math.pi - _PF_MARGIN:
                    stop = 2
                    break
                sigma = s_new
            elif ends and _pf_past_end(s, px, py) >= end_margin:
                stop = 1
                break
            y1d, xix, xiy = _pf_project(m[1], m[2], m[3], m[4], m[5], px, py)
            if not T and gen and not (abs(y1d) <= m[6] * (1.0 - _PF_MARGIN)):
                stop = 3
                break
            if T:
                active = (0.0, m[8], m[9], m[10], m[11])
            else:
                active = (m[1], m[2], m[3], m[4], m[5])
            if mod:  # a1 at the axle's closest point, a2 at the look-ahead point's
                ux = math.cos(phi)
                uy = math.sin(phi)
                _, x0x, x0y = _pf_project(*active, ob[6], ob[7])
                a1 = 0.5 * (1.0 + x0x * ux + x0y * uy)
                if a1 < a1_min:
                    a1 = a1_min
                if T:
                    _, xix, xiy = _pf_project(*active, px, py)
                cross = ux * xiy - uy * xix
                if abs(cross) < _PF_MARGIN:
                    stop = 4
                    break
                a2 = 1.0 if cross >= 0.0 else -1.0
            else:
                a1 = m[15]
                a2 = m[16]
            line = active[0] == 1.0
            # runtime/paths.py:kernel_constants, then a1, a2
            if line:
                c = [-active[4], active[3], active[4] * active[1] - active[3] * active[2]]
            else:
                c = [active[1], active[2], active[3]]
            if mod:
                c += [a1, a2]
            fam = 2 * line + mod
            try:
                out = _PF_LAWS[fam](q, eta, c, g, pci)
            except (ZeroDivisionError, ValueError, OverflowError):  # det Phi = 0: inf, nan
                stop = 5
                break
            if fam == 0:
                det, cond, fac, tau, y1a, y2a, y1da, v1, v2 = out[7], out[8], out[9:10], out[10:12], out[0], out[1], out[2], out[3], out[4]
            elif fam == 1:
                det, cond, fac, tau, y1a, y2a, y1da, v1, v2 = out[7], out[8], out[9:10], out[10:12], out[0], out[1], out[2], out[3], out[4]
            elif fam == 2:
                det, cond, fac, tau, y1a, y2a, y1da, v1, v2 = out[7], out[8], out[9:10], out[10:12], out[0], out[1], out[2], out[3], out[4]
            elif fam == 3:
                det, cond, fac, tau, y1a, y2a, y1da, v1, v2 = out[7], out[8], out[9:10], out[10:12], out[0], out[1], out[2], out[3], out[4]
            # runtime/singularity.py:SingularityMonitor.codes, with the margin; a factor
            # 0/0 or inf/inf (nan) has vanished
            smin = min([0.0 if f != f else f for f in fac], default=_PF_INF)
            dp = m[17]
            if (not (det - det == 0.0) or det == 0.0
                    or (dp == dp and dp != 0.0 and (det > 0.0) != (dp > 0.0))
                    or not (cond <= cond_max) or not (smin >= factor_min)):
                stop = 5
                break
            if not all(abs(t) <= torque_max for t in tau):
                stop = 6
                break
            xn = xi
            try:
                for _ in range(substeps):
                    xn = _rk4_step(xn, tau, ppi, hsub)
            except (ZeroDivisionError, ValueError, OverflowError):
                stop = 7
                break
            total = sum(xn)
            if total - total != 0.0:  # a non-finite entry (or an overflowing sum: Python)
                stop = 7
                break
            # the instant is applied: record it, then commit memory and state
            m[14] = sigma
            m[15] = a1
            m[16] = a2
            r = xi + tau
            r += [y1d, y1a, y1da, y2a, det, cond, m[7], m[0], m[13], a1, a2, v1, v2]
            if keep:
                rec[i, nr] = r
                nr += 1
            m[17] = det
            xi = xn
            ki += 1
        x[i] = xi
        mem[:, i] = m
        k[i] = ki
        nrec[i] = nr
        if r is not None:
            last[i] = r
        why[i] = stop
        stopped += stop != 0
    return stopped
