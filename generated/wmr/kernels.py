# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:92cc3d93fd224c6c55102008d28eb01e63298df5787f305f78d59b2af916c44e
# content:  sha256:1edad5350bd314920784474c86d104806b6417a391912651de86b2a81e3d6a49
r"""Differential-drive platform (Sarkar-Yun-Kumar), paper 000: NumPy kernels.

Source: paper 000 (dynamic path following with a temporary path generator), eq. (1)-(31).
Wheels ordered [right, left]; $b$ is half the wheel track, $c = r/(2b)$.
Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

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
    "mass_matrix": {"args": ["q", "p"], "shape": [4, 4], "meaning": "mass matrix M(q)", "ops": 36},
    "bias": {"args": ["q", "qd", "p"], "shape": [4], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 17},
    "input_matrix": {"args": ["q", "p"], "shape": [4, 2], "meaning": "input matrix E(q)", "ops": 0},
    "constraint_matrix": {"args": ["q", "p"], "shape": [2, 4], "meaning": "constraint matrix A(q)", "ops": 5},
    "constraint_residual": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "constraint residual A(q) q\u0027", "ops": 13},
    "null_space": {"args": ["q", "p"], "shape": [4, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 5},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 25},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 12},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 38},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [6], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (tau - V\u0027)]", "ops": 47},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 (paper 000 eq. 12)", "ops": 36},
    "observables": {"args": ["q", "eta", "p"], "shape": [14], "meaning": "the model\u0027s observables and points (manifest observables), one flat vector", "entries": ["heading", "forward_speed", "yaw_rate", "wheel_radius", "half_track", "lookahead_distance", "axle_x", "axle_y", "lookahead_x", "lookahead_y", "wheel_right_x", "wheel_right_y", "wheel_left_x", "wheel_left_y"], "blocks": {"axle": {"offset": 6, "shape": [2]}, "forward_speed": {"offset": 1, "shape": []}, "half_track": {"offset": 4, "shape": []}, "heading": {"offset": 0, "shape": []}, "lookahead": {"offset": 8, "shape": [2]}, "lookahead_distance": {"offset": 5, "shape": []}, "wheel_left": {"offset": 12, "shape": [2]}, "wheel_radius": {"offset": 3, "shape": []}, "wheel_right": {"offset": 10, "shape": [2]}, "yaw_rate": {"offset": 2, "shape": []}}, "ops": 18},
    "state_from_pose": {"args": ["pose", "p"], "shape": [6], "meaning": "[q; eta] of a planar pose and speed", "ops": 9},
    "heading_turn": {"args": ["q", "p"], "shape": [4], "meaning": "dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading", "ops": 2},
    "lookahead_output": {"args": ["q", "eta", "p"], "shape": [4], "meaning": "the look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r", "entries": ["xL", "yL", "xL_dot", "yL_dot"], "ops": 19},
    "lookahead_decoupling": {"args": ["q", "eta", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (lookahead)", "ops": 16},
    "lookahead_drift": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (lookahead)", "ops": 24},
    "lookahead_det_decoupling": {"args": ["q", "eta", "p"], "shape": [], "meaning": "det Phi (lookahead)", "ops": 5},
    "lookahead_det_factors": {"args": ["q", "eta", "p"], "shape": [3], "meaning": "factors of det Phi (lookahead), ordered as the manifest\u0027s singular_set", "ops": 0},
    "lookahead_det_factors_D_q": {"args": ["q", "eta", "p"], "shape": [3, 4], "meaning": "Jacobian of the det Phi factors (lookahead) with respect to q", "ops": 0},
    "lookahead_terms": {"args": ["q", "eta", "p"], "shape": [25], "meaning": "what a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (lookahead; blocks output, decoupling, drift, det_factors, det_factors_D_q)", "entries": ["xL", "yL", "xL_dot", "yL_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l"], "blocks": {"decoupling": {"offset": 4, "shape": [2, 2]}, "det_factors": {"offset": 10, "shape": [3]}, "det_factors_D_q": {"offset": 13, "shape": [3, 4]}, "drift": {"offset": 8, "shape": [2]}, "output": {"offset": 0, "shape": [4]}}, "ops": 50},
    "lookahead_linearizing_torque": {"args": ["q", "eta", "v", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (lookahead)", "ops": 72},
    "circle_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 88},
    "circle_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle)", "ops": 54},
    "circle_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle)", "ops": 132},
    "circle_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle)", "ops": 45},
    "circle_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (circle), ordered as the manifest\u0027s singular_set", "ops": 36},
    "circle_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (circle) with respect to q", "ops": 40},
    "circle_terms": {"args": ["q", "eta", "c", "p"], "shape": [34], "meaning": "what a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (circle; blocks output, decoupling, drift, det_factors, det_factors_D_q)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "factor5", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l", "dfactor5_dx0", "dfactor5_dy0", "dfactor5_dtheta_r", "dfactor5_dtheta_l"], "blocks": {"decoupling": {"offset": 3, "shape": [2, 2]}, "det_factors": {"offset": 9, "shape": [5]}, "det_factors_D_q": {"offset": 14, "shape": [5, 4]}, "drift": {"offset": 7, "shape": [2]}, "output": {"offset": 0, "shape": [3]}}, "ops": 209},
    "circle_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 272},
    "circle_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle)", "ops": 188},
    "line_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a straight line and forward speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 41},
    "line_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line)", "ops": 24},
    "line_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line)", "ops": 41},
    "line_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line)", "ops": 17},
    "line_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [5], "meaning": "factors of det Phi (line), ordered as the manifest\u0027s singular_set", "ops": 8},
    "line_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [5, 4], "meaning": "Jacobian of the det Phi factors (line) with respect to q", "ops": 9},
    "line_terms": {"args": ["q", "eta", "c", "p"], "shape": [34], "meaning": "what a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (line; blocks output, decoupling, drift, det_factors, det_factors_D_q)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "factor5", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l", "dfactor5_dx0", "dfactor5_dy0", "dfactor5_dtheta_r", "dfactor5_dtheta_l"], "blocks": {"decoupling": {"offset": 3, "shape": [2, 2]}, "det_factors": {"offset": 9, "shape": [5]}, "det_factors_D_q": {"offset": 14, "shape": [5, 4]}, "drift": {"offset": 7, "shape": [2]}, "output": {"offset": 0, "shape": [3]}}, "ops": 76},
    "line_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 171},
    "line_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line)", "ops": 90},
    "circle_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a circle and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 95},
    "circle_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (circle_modified)", "ops": 61},
    "circle_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (circle_modified)", "ops": 132},
    "circle_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (circle_modified)", "ops": 68},
    "circle_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (circle_modified), ordered as the manifest\u0027s singular_set", "ops": 62},
    "circle_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (circle_modified) with respect to q", "ops": 84},
    "circle_modified_terms": {"args": ["q", "eta", "c", "p"], "shape": [29], "meaning": "what a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (circle_modified; blocks output, decoupling, drift, det_factors, det_factors_D_q)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l"], "blocks": {"decoupling": {"offset": 3, "shape": [2, 2]}, "det_factors": {"offset": 9, "shape": [4]}, "det_factors_D_q": {"offset": 13, "shape": [4, 4]}, "drift": {"offset": 7, "shape": [2]}, "output": {"offset": 0, "shape": [3]}}, "ops": 287},
    "circle_modified_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 358},
    "circle_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (circle_modified)", "ops": 195},
    "line_modified_output": {"args": ["q", "eta", "c", "p"], "shape": [3], "meaning": "distance to a line and modified speed: outputs and derivatives below r", "entries": ["y1", "y2", "y1_dot"], "ops": 48},
    "line_modified_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [2, 2], "meaning": "decoupling matrix Phi (line_modified)", "ops": 31},
    "line_modified_drift": {"args": ["q", "eta", "c", "p"], "shape": [2], "meaning": "drift of y^(r) = drift + Phi u (line_modified)", "ops": 41},
    "line_modified_det_decoupling": {"args": ["q", "eta", "c", "p"], "shape": [], "meaning": "det Phi (line_modified)", "ops": 36},
    "line_modified_det_factors": {"args": ["q", "eta", "c", "p"], "shape": [4], "meaning": "factors of det Phi (line_modified), ordered as the manifest\u0027s singular_set", "ops": 29},
    "line_modified_det_factors_D_q": {"args": ["q", "eta", "c", "p"], "shape": [4, 4], "meaning": "Jacobian of the det Phi factors (line_modified) with respect to q", "ops": 29},
    "line_modified_terms": {"args": ["q", "eta", "c", "p"], "shape": [29], "meaning": "what a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (line_modified; blocks output, decoupling, drift, det_factors, det_factors_D_q)", "entries": ["y1", "y2", "y1_dot", "Phi11", "Phi12", "Phi21", "Phi22", "drift1", "drift2", "factor1", "factor2", "factor3", "factor4", "dfactor1_dx0", "dfactor1_dy0", "dfactor1_dtheta_r", "dfactor1_dtheta_l", "dfactor2_dx0", "dfactor2_dy0", "dfactor2_dtheta_r", "dfactor2_dtheta_l", "dfactor3_dx0", "dfactor3_dy0", "dfactor3_dtheta_r", "dfactor3_dtheta_l", "dfactor4_dx0", "dfactor4_dy0", "dfactor4_dtheta_r", "dfactor4_dtheta_l"], "blocks": {"decoupling": {"offset": 3, "shape": [2, 2]}, "det_factors": {"offset": 9, "shape": [4]}, "det_factors_D_q": {"offset": 13, "shape": [4, 4]}, "drift": {"offset": 7, "shape": [2]}, "output": {"offset": 0, "shape": [3]}}, "ops": 126},
    "line_modified_law": {"args": ["q", "eta", "c", "g", "p"], "shape": [12], "meaning": "path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", "entries": ["y1", "y2", "y1_dot", "v1", "v2", "u1", "u2", "det", "cond", "factor1", "tau1", "tau2"], "blocks": {"accelerations": {"offset": 5, "shape": [2]}, "cond": {"offset": 8, "shape": [1]}, "designed": {"offset": 3, "shape": [2]}, "det": {"offset": 7, "shape": [1]}, "factors": {"offset": 9, "shape": [1]}, "output": {"offset": 0, "shape": [3]}, "tau": {"offset": 10, "shape": [2]}}, "ops": 227},
    "line_modified_linearizing_torque": {"args": ["q", "eta", "v", "c", "p"], "shape": [2], "meaning": "tau giving y^(r) = v: M\u0027 Phi^-1 (v - drift) + V\u0027 (line_modified)", "ops": 97},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 2*m_w
    _tmp1 = _tmp0 + m_c
    _tmp2 = (1/2)*d*m_c*r/b
    _tmp3 = _tmp2*math.sin(phi)
    _tmp4 = -_tmp3
    _tmp5 = _tmp2*math.cos(phi)
    _tmp6 = -_tmp5
    _tmp7 = r**2
    _tmp8 = (1/2)*_tmp7
    _tmp9 = 1/b**2
    _tmp10 = I_c*_tmp9
    _tmp11 = (1/4)*_tmp7
    _tmp12 = I_m*_tmp9
    _tmp13 = _tmp9*d**2*m_c
    _tmp14 = I_w + _tmp10*_tmp11 + _tmp11*_tmp13 + _tmp12*_tmp8 + _tmp8*m_w
    _tmp15 = -_tmp11*(_tmp0 + _tmp10 + 2*_tmp12 + _tmp13)
    _out = [[_tmp1, 0, _tmp4, _tmp3, ], [0, _tmp1, _tmp5, _tmp6, ], [_tmp4, _tmp5, _tmp14, _tmp15, ], [_tmp3, _tmp6, _tmp15, _tmp14, ], ]
    return _out


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 4, 4).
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
    _, _, theta_r, theta_l, = _split(_q)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = 2*m_w
    _tmp1 = _tmp0 + m_c
    _tmp2 = (1/2)*d*m_c*r/b
    _tmp3 = _tmp2*np.sin(phi)
    _tmp4 = -_tmp3
    _tmp5 = _tmp2*np.cos(phi)
    _tmp6 = -_tmp5
    _tmp7 = r**2
    _tmp8 = (1/2)*_tmp7
    _tmp9 = 1/b**2
    _tmp10 = I_c*_tmp9
    _tmp11 = (1/4)*_tmp7
    _tmp12 = I_m*_tmp9
    _tmp13 = _tmp9*d**2*m_c
    _tmp14 = I_w + _tmp10*_tmp11 + _tmp11*_tmp13 + _tmp12*_tmp8 + _tmp8*m_w
    _tmp15 = -_tmp11*(_tmp0 + _tmp10 + 2*_tmp12 + _tmp13)
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 0, 0] = _tmp1
    _out[..., 0, 2] = _tmp4
    _out[..., 0, 3] = _tmp3
    _out[..., 1, 1] = _tmp1
    _out[..., 1, 2] = _tmp5
    _out[..., 1, 3] = _tmp6
    _out[..., 2, 0] = _tmp4
    _out[..., 2, 1] = _tmp5
    _out[..., 2, 2] = _tmp14
    _out[..., 2, 3] = _tmp15
    _out[..., 3, 0] = _tmp3
    _out[..., 3, 1] = _tmp6
    _out[..., 3, 2] = _tmp15
    _out[..., 3, 3] = _tmp14
    # Total ops: 36
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, theta_r_dot, theta_l_dot, = _qd
    m_c, _, _, _, _, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/4)*d*m_c*r**2*(-theta_l_dot**2 + 2*theta_l_dot*theta_r_dot - theta_r_dot**2)/b**2
    _out = [_tmp0*math.cos(phi), _tmp0*math.sin(phi), 0, 0, ]
    return _out


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 4).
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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, theta_r_dot, theta_l_dot, = _split(_qd)
    m_c, _, _, _, _, d, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (1)
    _tmp0 = (1/4)*d*m_c*r**2*(-theta_l_dot**2 + 2*theta_l_dot*theta_r_dot - theta_r_dot**2)/b**2
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = _tmp0*np.cos(phi)
    _out[..., 1] = _tmp0*np.sin(phi)
    # Total ops: 17
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, ], [0, 0, ], [1, 0, ], [0, 1, ], ]
    return _out


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 4, 2).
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
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (4, 2))
    _out[..., 2, 0] = 1
    _out[..., 3, 1] = 1
    # Total ops: 0
    return _out


def _constraint_matrix_single(_q, _p):
    """constraint_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = -math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r
    _out = [[_tmp0, _tmp1, 0, 0, ], [-_tmp1, _tmp0, _tmp2, _tmp2, ], ]
    return _out


def constraint_matrix(q, p):
    r"""Constraint matrix A(q).

    Returns shape (..., 2, 4).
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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = -np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    # Outputs
    _out = np.zeros(_batch + (2, 4))
    _out[..., 0, 0] = _tmp0
    _out[..., 0, 1] = _tmp1
    _out[..., 1, 0] = -_tmp1
    _out[..., 1, 1] = _tmp0
    _out[..., 1, 2] = _tmp2
    _out[..., 1, 3] = _tmp2
    # Total ops: 5
    return _out


def _constraint_residual_single(_q, _qd, _p):
    """constraint_residual for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _qd
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r
    _out = [-_tmp0*x0_dot + _tmp1*y0_dot, -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*theta_l_dot + _tmp2*theta_r_dot, ]
    return _out


def constraint_residual(q, qd, p):
    r"""Constraint residual A(q) q'.

    Returns shape (..., 2).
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
    _, _, theta_r, theta_l, = _split(_q)
    x0_dot, y0_dot, theta_r_dot, theta_l_dot, = _split(_qd)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*x0_dot + _tmp1*y0_dot
    _out[..., 1] = -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*theta_l_dot + _tmp2*theta_r_dot
    # Total ops: 13
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _out = [[_tmp1, _tmp1, ], [_tmp2, _tmp2, ], [1, 0, ], [0, 1, ], ]
    return _out


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 4, 2).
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
    _, _, theta_r, theta_l, = _split(_q)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (4, 2))
    _out[..., 0, 0] = _tmp1
    _out[..., 0, 1] = _tmp1
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    _out[..., 2, 0] = 1
    _out[..., 3, 1] = 1
    # Total ops: 5
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    _out = [[_tmp7, _tmp8, ], [_tmp8, _tmp7, ], ]
    return _out


def reduced_mass_matrix(q, p):
    r"""Reduced mass matrix S^T M S.

    Returns shape (..., 2, 2).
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
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Intermediate terms (9)
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp7
    _out[..., 0, 1] = _tmp8
    _out[..., 1, 0] = _tmp8
    _out[..., 1, 1] = _tmp7
    # Total ops: 25
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, _, _, _, _, d, b, r, _, = _p
    _tmp0 = theta_l_dot - theta_r_dot
    _tmp1 = (1/4)*d*m_c*r**3/b**2
    _out = [-_tmp0*_tmp1*theta_l_dot, _tmp0*_tmp1*theta_r_dot, ]
    return _out


def reduced_bias(q, eta, p):
    r"""Reduced velocity terms S^T M S' eta + S^T V.

    Returns shape (..., 2).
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
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, _, _, _, _, d, b, r, _, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = theta_l_dot - theta_r_dot
    _tmp1 = (1/4)*d*m_c*r**3/b**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*_tmp1*theta_l_dot
    _out[..., 1] = _tmp0*_tmp1*theta_r_dot
    # Total ops: 12
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = 1/b**2
    _tmp2 = I_c*_tmp1
    _tmp3 = 2*I_m*_tmp1
    _tmp4 = _tmp1*d**2
    _tmp5 = _tmp0*m_c
    _tmp6 = (1/2)*I_w + (1/8)*_tmp0*_tmp2 + (1/8)*_tmp0*_tmp3 + (1/2)*_tmp0*m_w + (1/8)*_tmp4*_tmp5 + (1/8)*_tmp5
    _out = [(1/4)*_tmp0*theta_l_dot*theta_r_dot*(-_tmp2 - _tmp3 - _tmp4*m_c + m_c) + _tmp6*theta_l_dot**2 + _tmp6*theta_r_dot**2, ]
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
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Intermediate terms (7)
    _tmp0 = r**2
    _tmp1 = 1/b**2
    _tmp2 = I_c*_tmp1
    _tmp3 = 2*I_m*_tmp1
    _tmp4 = _tmp1*d**2
    _tmp5 = _tmp0*m_c
    _tmp6 = (1/2)*I_w + (1/8)*_tmp0*_tmp2 + (1/8)*_tmp0*_tmp3 + (1/2)*_tmp0*m_w + (1/8)*_tmp4*_tmp5 + (1/8)*_tmp5
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/4)*_tmp0*theta_l_dot*theta_r_dot*(-_tmp2 - _tmp3 - _tmp4*m_c + m_c) + _tmp6*theta_l_dot**2 + _tmp6*theta_r_dot**2
    # Total ops: 38
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*math.cos(phi)
    _tmp2 = _tmp0*math.sin(phi)
    _tmp3 = r**2
    _tmp4 = (1/4)*_tmp3
    _tmp5 = _tmp4*m_c
    _tmp6 = 1/b**2
    _tmp7 = I_c*_tmp6
    _tmp8 = I_m*_tmp6
    _tmp9 = _tmp6*d**2
    _tmp10 = I_w + (1/2)*_tmp3*_tmp8 + _tmp3*m_w + _tmp4*_tmp7 + _tmp5*_tmp9 + _tmp5
    _tmp11 = _tmp4*(-_tmp7 - 2*_tmp8 - _tmp9*m_c + m_c)
    _tmp12 = theta_l_dot - theta_r_dot
    _tmp13 = (1/4)*_tmp6*d*m_c*r**3
    _qdot = [_tmp1*theta_l_dot + _tmp1*theta_r_dot, _tmp2*theta_l_dot + _tmp2*theta_r_dot, theta_r_dot, theta_l_dot, ]
    _Mr = [[_tmp10, _tmp11, ], [_tmp11, _tmp10, ], ]
    _Vr = [-_tmp12*_tmp13*theta_l_dot, _tmp12*_tmp13*theta_r_dot, ]
    _rhs = _sub(_tau, _Vr)
    _a0_0 = _Mr[0][0]
    _a0_1 = _Mr[0][1]
    _b0_0 = _rhs[0]
    _a1_0 = _Mr[1][0]
    _a1_1 = _Mr[1][1]
    _b1_0 = _rhs[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _etad = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _out = _qdot + _etad
    return _out


def forward_dynamics(q, eta, tau, p):
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')].

    Returns shape (..., 6).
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
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (14)
    _tmp0 = (1/2)*r
    _tmp1 = _tmp0*np.cos(phi)
    _tmp2 = _tmp0*np.sin(phi)
    _tmp3 = r**2
    _tmp4 = (1/4)*_tmp3
    _tmp5 = _tmp4*m_c
    _tmp6 = 1/b**2
    _tmp7 = I_c*_tmp6
    _tmp8 = I_m*_tmp6
    _tmp9 = _tmp6*d**2
    _tmp10 = I_w + (1/2)*_tmp3*_tmp8 + _tmp3*m_w + _tmp4*_tmp7 + _tmp5*_tmp9 + _tmp5
    _tmp11 = _tmp4*(-_tmp7 - 2*_tmp8 - _tmp9*m_c + m_c)
    _tmp12 = theta_l_dot - theta_r_dot
    _tmp13 = (1/4)*_tmp6*d*m_c*r**3
    # Outputs
    _qdot = np.zeros(_batch + (4,))
    _qdot[..., 0] = _tmp1*theta_l_dot + _tmp1*theta_r_dot
    _qdot[..., 1] = _tmp2*theta_l_dot + _tmp2*theta_r_dot
    _qdot[..., 2] = theta_r_dot
    _qdot[..., 3] = theta_l_dot
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp10
    _Mr[..., 0, 1] = _tmp11
    _Mr[..., 1, 0] = _tmp11
    _Mr[..., 1, 1] = _tmp10
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp12*_tmp13*theta_l_dot
    _Vr[..., 1] = _tmp12*_tmp13*theta_r_dot
    _rhs = _tau - _Vr
    # _etad = _Mr^-1 _rhs (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Mr.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_rhs.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _etad = np.zeros(_batch + (2,))
    _etad[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _etad[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _out = np.concatenate([_qdot, _etad], axis=-1)
    # Total ops: 47
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _p
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp10 = (1/4)*_tmp3*d*m_c*r**3
    _Mr = [[_tmp7, _tmp8, ], [_tmp8, _tmp7, ], ]
    _Vr = [-_tmp10*_tmp9*theta_l_dot, _tmp10*_tmp9*theta_r_dot, ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' (paper 000 eq. 12).

    Returns shape (..., 2).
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
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, _, = _split(_p)
    # Intermediate terms (11)
    _tmp0 = r**2
    _tmp1 = (1/4)*_tmp0
    _tmp2 = _tmp1*m_c
    _tmp3 = 1/b**2
    _tmp4 = I_c*_tmp3
    _tmp5 = I_m*_tmp3
    _tmp6 = _tmp3*d**2
    _tmp7 = I_w + (1/2)*_tmp0*_tmp5 + _tmp0*m_w + _tmp1*_tmp4 + _tmp2*_tmp6 + _tmp2
    _tmp8 = _tmp1*(-_tmp4 - 2*_tmp5 - _tmp6*m_c + m_c)
    _tmp9 = theta_l_dot - theta_r_dot
    _tmp10 = (1/4)*_tmp3*d*m_c*r**3
    # Outputs
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp7
    _Mr[..., 0, 1] = _tmp8
    _Mr[..., 1, 0] = _tmp8
    _Mr[..., 1, 1] = _tmp7
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp10*_tmp9*theta_l_dot
    _Vr[..., 1] = _tmp10*_tmp9*theta_r_dot
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 36
    return _out


def _observables_single(_q, _eta, _p):
    """observables for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = _tmp2*b
    _tmp4 = _tmp1*b
    _out = [phi, _tmp0*(theta_l_dot + theta_r_dot), _tmp0*(-theta_l_dot + theta_r_dot)/b, r, b, L, x0, y0, L*_tmp1 + x0, L*_tmp2 + y0, _tmp3 + x0, -_tmp4 + y0, -_tmp3 + x0, _tmp4 + y0, ]
    return _out


def observables(q, eta, p):
    r"""The model's observables and points (manifest observables), one flat vector.

    Returns shape (..., 14).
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
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (5)
    _tmp0 = (1/2)*r
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = _tmp2*b
    _tmp4 = _tmp1*b
    # Outputs
    _out = np.zeros(_batch + (14,))
    _out[..., 0] = phi
    _out[..., 1] = _tmp0*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp0*(-theta_l_dot + theta_r_dot)/b
    _out[..., 3] = r
    _out[..., 4] = b
    _out[..., 5] = L
    _out[..., 6] = x0
    _out[..., 7] = y0
    _out[..., 8] = L*_tmp1 + x0
    _out[..., 9] = L*_tmp2 + y0
    _out[..., 10] = _tmp3 + x0
    _out[..., 11] = -_tmp4 + y0
    _out[..., 12] = -_tmp3 + x0
    _out[..., 13] = _tmp4 + y0
    # Total ops: 18
    return _out


def _state_from_pose_single(_pose, _p):
    """state_from_pose for one state, arguments as lists of floats (same CSE as below)."""
    pose_x, pose_y, pose_heading, pose_speed, pose_yaw_rate, = _pose
    _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = 1/r
    _tmp1 = _tmp0*b
    _tmp2 = _tmp1*pose_heading
    _tmp3 = _tmp1*pose_yaw_rate
    _out = [pose_x, pose_y, _tmp2, -_tmp2, _tmp0*pose_speed + _tmp3, _tmp0*pose_speed - _tmp3, ]
    return _out


def state_from_pose(pose, p):
    r"""[q; eta] of a planar pose and speed.

    Returns shape (..., 6).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _pose = np.asarray(pose, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _pose.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _state_from_pose_single(_pose.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_pose, _p)
    pose_x, pose_y, pose_heading, pose_speed, pose_yaw_rate, = _split(_pose)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Intermediate terms (4)
    _tmp0 = 1/r
    _tmp1 = _tmp0*b
    _tmp2 = _tmp1*pose_heading
    _tmp3 = _tmp1*pose_yaw_rate
    # Outputs
    _out = np.zeros(_batch + (6,))
    _out[..., 0] = pose_x
    _out[..., 1] = pose_y
    _out[..., 2] = _tmp2
    _out[..., 3] = -_tmp2
    _out[..., 4] = _tmp0*pose_speed + _tmp3
    _out[..., 5] = _tmp0*pose_speed - _tmp3
    # Total ops: 9
    return _out


def _heading_turn_single(_q, _p):
    """heading_turn for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, _, = _p
    _tmp0 = b/r
    _out = [0, 0, _tmp0, -_tmp0, ]
    return _out


def heading_turn(q, p):
    r"""Dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _heading_turn_single(_q.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _p)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = b/r
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 2] = _tmp0
    _out[..., 3] = -_tmp0
    # Total ops: 2
    return _out


def _lookahead_output_single(_q, _eta, _p):
    """lookahead_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = theta_l_dot - theta_r_dot
    _tmp7 = _tmp4/b
    _out = [_tmp1 + x0, _tmp3 + y0, _tmp0*_tmp5 + _tmp3*_tmp6*_tmp7, -_tmp1*_tmp6*_tmp7 + _tmp2*_tmp5, ]
    return _out


def lookahead_output(q, eta, p):
    r"""The look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_output_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = theta_l_dot - theta_r_dot
    _tmp7 = _tmp4/b
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = _tmp1 + x0
    _out[..., 1] = _tmp3 + y0
    _out[..., 2] = _tmp0*_tmp5 + _tmp3*_tmp6*_tmp7
    _out[..., 3] = -_tmp1*_tmp6*_tmp7 + _tmp2*_tmp5
    # Total ops: 19
    return _out


def _lookahead_decoupling_single(_q, _eta, _p):
    """lookahead_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = L/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp0*_tmp2
    _tmp7 = _tmp4*_tmp6
    _out = [[(1/2)*_tmp0*r - _tmp5, _tmp5 + _tmp6, ], [_tmp3 + _tmp7, (1/2)*_tmp1*r - _tmp7, ], ]
    return _out


def lookahead_decoupling(q, eta, p):
    r"""Decoupling matrix Phi (lookahead).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta_r, theta_l, = _split(_q)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = L/b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp0*_tmp2
    _tmp7 = _tmp4*_tmp6
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = (1/2)*_tmp0*r - _tmp5
    _out[..., 0, 1] = _tmp5 + _tmp6
    _out[..., 1, 0] = _tmp3 + _tmp7
    _out[..., 1, 1] = (1/2)*_tmp1*r - _tmp7
    # Total ops: 16
    return _out


def _lookahead_drift_single(_q, _eta, _p):
    """lookahead_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = (1/4)*r**2
    _tmp5 = _tmp4/b
    _tmp6 = math.cos(phi)
    _tmp7 = L*_tmp4*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    _out = [_tmp2*_tmp3*_tmp5 + _tmp6*_tmp7, -_tmp2*_tmp5*_tmp6 + _tmp3*_tmp7, ]
    return _out


def lookahead_drift(q, eta, p):
    r"""Drift of y^(r) = drift + Phi u (lookahead).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_drift_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = theta_l_dot**2
    _tmp1 = theta_r_dot**2
    _tmp2 = _tmp0 - _tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = (1/4)*r**2
    _tmp5 = _tmp4/b
    _tmp6 = np.cos(phi)
    _tmp7 = L*_tmp4*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/b**2
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = _tmp2*_tmp3*_tmp5 + _tmp6*_tmp7
    _out[..., 1] = -_tmp2*_tmp5*_tmp6 + _tmp3*_tmp7
    # Total ops: 24
    return _out


def _lookahead_det_decoupling_single(_q, _eta, _p):
    """lookahead_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, L, = _p
    _out = [-1/2*L*r**2/b, ]
    return _out


def lookahead_det_decoupling(q, eta, p):
    r"""Det Phi (lookahead).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_decoupling_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -1/2*L*r**2/b
    # Total ops: 5
    return _out[..., 0]


def _lookahead_det_factors_single(_q, _eta, _p):
    """lookahead_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, _, _, _, _, b, r, L, = _p
    _out = [L, r, b, ]
    return _out


def lookahead_det_factors(q, eta, p):
    r"""Factors of det Phi (lookahead), ordered as the manifest's singular_set.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_factors_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = L
    _out[..., 1] = r
    _out[..., 2] = b
    # Total ops: 0
    return _out


def _lookahead_det_factors_D_q_single(_q, _eta, _p):
    """lookahead_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return _out


def lookahead_det_factors_D_q(q, eta, p):
    r"""Jacobian of the det Phi factors (lookahead) with respect to q.

    Returns shape (..., 3, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (3, 4))
    # Total ops: 0
    return _out


def _lookahead_terms_single(_q, _eta, _p):
    """lookahead_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = theta_l_dot + theta_r_dot
    _tmp5 = (1/2)*r
    _tmp6 = _tmp0*_tmp5
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp8 = 1/b
    _tmp9 = _tmp5*_tmp8
    _tmp10 = _tmp3*_tmp9
    _tmp11 = _tmp2*_tmp5
    _tmp12 = _tmp1*_tmp9
    _tmp13 = theta_l_dot**2
    _tmp14 = theta_r_dot**2
    _tmp15 = _tmp13 - _tmp14
    _tmp16 = (1/4)*r**2
    _tmp17 = _tmp16*_tmp8
    _tmp18 = _tmp16*(-_tmp13 - _tmp14 + 2*theta_l_dot*theta_r_dot)/b**2
    _out = [_tmp1 + x0, _tmp3 + y0, _tmp10*_tmp7 + _tmp4*_tmp6, _tmp11*_tmp4 - _tmp12*_tmp7, (1/2)*_tmp0*r - _tmp10, _tmp10 + _tmp6, _tmp11 + _tmp12, -_tmp12 + (1/2)*_tmp2*r, _tmp1*_tmp18 + _tmp15*_tmp17*_tmp2, -_tmp0*_tmp15*_tmp17 + _tmp18*_tmp3, L, r, b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return _out


def lookahead_terms(q, eta, p):
    r"""What a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (lookahead; blocks output, decoupling, drift, det_factors, det_factors_D_q).

    Returns shape (..., 25).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_terms_single(_q.tolist(), _eta.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (19)
    _tmp0 = np.cos(phi)
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*_tmp2
    _tmp4 = theta_l_dot + theta_r_dot
    _tmp5 = (1/2)*r
    _tmp6 = _tmp0*_tmp5
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp8 = 1/b
    _tmp9 = _tmp5*_tmp8
    _tmp10 = _tmp3*_tmp9
    _tmp11 = _tmp2*_tmp5
    _tmp12 = _tmp1*_tmp9
    _tmp13 = theta_l_dot**2
    _tmp14 = theta_r_dot**2
    _tmp15 = _tmp13 - _tmp14
    _tmp16 = (1/4)*r**2
    _tmp17 = _tmp16*_tmp8
    _tmp18 = _tmp16*(-_tmp13 - _tmp14 + 2*theta_l_dot*theta_r_dot)/b**2
    # Outputs
    _out = np.zeros(_batch + (25,))
    _out[..., 0] = _tmp1 + x0
    _out[..., 1] = _tmp3 + y0
    _out[..., 2] = _tmp10*_tmp7 + _tmp4*_tmp6
    _out[..., 3] = _tmp11*_tmp4 - _tmp12*_tmp7
    _out[..., 4] = (1/2)*_tmp0*r - _tmp10
    _out[..., 5] = _tmp10 + _tmp6
    _out[..., 6] = _tmp11 + _tmp12
    _out[..., 7] = -_tmp12 + (1/2)*_tmp2*r
    _out[..., 8] = _tmp1*_tmp18 + _tmp15*_tmp17*_tmp2
    _out[..., 9] = -_tmp0*_tmp15*_tmp17 + _tmp18*_tmp3
    _out[..., 10] = L
    _out[..., 11] = r
    _out[..., 12] = b
    # Total ops: 50
    return _out


def _lookahead_linearizing_torque_single(_q, _eta, _v, _p):
    """lookahead_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = math.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp2
    _tmp8 = _tmp5*_tmp7
    _tmp9 = theta_l_dot**2
    _tmp10 = theta_r_dot**2
    _tmp11 = -_tmp10 + _tmp9
    _tmp12 = r**2
    _tmp13 = (1/4)*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = 1/b**2
    _tmp16 = L*_tmp13*_tmp15*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp17 = _tmp13*m_c
    _tmp18 = I_c*_tmp15
    _tmp19 = I_m*_tmp15
    _tmp20 = _tmp15*d**2
    _tmp21 = I_w + (1/2)*_tmp12*_tmp19 + _tmp12*m_w + _tmp13*_tmp18 + _tmp17*_tmp20 + _tmp17
    _tmp22 = _tmp13*(-_tmp18 - 2*_tmp19 - _tmp20*m_c + m_c)
    _tmp23 = theta_l_dot - theta_r_dot
    _tmp24 = (1/4)*_tmp15*d*m_c*r**3
    _Phi = [[(1/2)*_tmp0*r - _tmp6, _tmp6 + _tmp7, ], [_tmp3 + _tmp8, (1/2)*_tmp1*r - _tmp8, ], ]
    _drift = [_tmp0*_tmp16 + _tmp1*_tmp11*_tmp14, -_tmp0*_tmp11*_tmp14 + _tmp1*_tmp16, ]
    _Mr = [[_tmp21, _tmp22, ], [_tmp22, _tmp21, ], ]
    _Vr = [-_tmp23*_tmp24*theta_l_dot, _tmp23*_tmp24*theta_r_dot, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def lookahead_linearizing_torque(q, eta, v, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _lookahead_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (25)
    _tmp0 = np.cos(phi)
    _tmp1 = np.sin(phi)
    _tmp2 = (1/2)*r
    _tmp3 = _tmp1*_tmp2
    _tmp4 = 1/b
    _tmp5 = L*_tmp4
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp2
    _tmp8 = _tmp5*_tmp7
    _tmp9 = theta_l_dot**2
    _tmp10 = theta_r_dot**2
    _tmp11 = -_tmp10 + _tmp9
    _tmp12 = r**2
    _tmp13 = (1/4)*_tmp12
    _tmp14 = _tmp13*_tmp4
    _tmp15 = 1/b**2
    _tmp16 = L*_tmp13*_tmp15*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot)
    _tmp17 = _tmp13*m_c
    _tmp18 = I_c*_tmp15
    _tmp19 = I_m*_tmp15
    _tmp20 = _tmp15*d**2
    _tmp21 = I_w + (1/2)*_tmp12*_tmp19 + _tmp12*m_w + _tmp13*_tmp18 + _tmp17*_tmp20 + _tmp17
    _tmp22 = _tmp13*(-_tmp18 - 2*_tmp19 - _tmp20*m_c + m_c)
    _tmp23 = theta_l_dot - theta_r_dot
    _tmp24 = (1/4)*_tmp15*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = (1/2)*_tmp0*r - _tmp6
    _Phi[..., 0, 1] = _tmp6 + _tmp7
    _Phi[..., 1, 0] = _tmp3 + _tmp8
    _Phi[..., 1, 1] = (1/2)*_tmp1*r - _tmp8
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = _tmp0*_tmp16 + _tmp1*_tmp11*_tmp14
    _drift[..., 1] = -_tmp0*_tmp11*_tmp14 + _tmp1*_tmp16
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp21
    _Mr[..., 0, 1] = _tmp22
    _Mr[..., 1, 0] = _tmp22
    _Mr[..., 1, 1] = _tmp21
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp23*_tmp24*theta_l_dot
    _Vr[..., 1] = _tmp23*_tmp24*theta_r_dot
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 72
    return _out


def _circle_output_single(_q, _eta, _c, _p):
    """circle_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/math.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp7, L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0), ]
    return _out


def circle_output(q, eta, c, p):
    r"""Distance to a circle and forward speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/np.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp7
    _out[..., 2] = L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0)
    # Total ops: 88
    return _out


def _circle_decoupling_single(_q, _eta, _c, _p):
    """circle_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/math.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    _out = [[_tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7, _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7, ], [_tmp5, _tmp5, ], ]
    return _out


def circle_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (circle).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (13)
    _tmp0 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/np.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7
    _out[..., 0, 1] = _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7
    _out[..., 1, 0] = _tmp5
    _out[..., 1, 1] = _tmp5
    # Total ops: 54
    return _out


def _circle_drift_single(_q, _eta, _c, _p):
    """circle_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = theta_l_dot + theta_r_dot
    _tmp2 = (1/2)*r
    _tmp3 = L*_tmp1*_tmp2
    _tmp4 = x0 - xf
    _tmp5 = math.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = y0 - yf
    _tmp8 = math.sin(phi)
    _tmp9 = L*_tmp8
    _tmp10 = L**2 + 2*_tmp4*_tmp6 + 2*_tmp7*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = _tmp11*(_tmp4*_tmp9 - _tmp6*_tmp7)
    _tmp13 = theta_l_dot*y0
    _tmp14 = theta_r_dot*yf
    _tmp15 = L*_tmp0
    _tmp16 = theta_r_dot*xf
    _tmp17 = theta_l_dot*xf
    _tmp18 = _tmp13 - _tmp14 + _tmp15*_tmp16 - _tmp15*_tmp17 + _tmp15*theta_l_dot*x0 - _tmp15*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp19 = 1/math.sqrt(_tmp10)
    _tmp20 = _tmp2*_tmp5
    _tmp21 = _tmp19*_tmp20
    _tmp22 = L*_tmp0*theta_l_dot*yf + L*_tmp0*theta_r_dot*y0 - _tmp13*_tmp15 - _tmp14*_tmp15 - _tmp16 - _tmp17 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp23 = _tmp2*_tmp8
    _tmp24 = _tmp19*_tmp23
    _tmp25 = _tmp18*_tmp23
    _tmp26 = _tmp20*_tmp22
    _tmp27 = _tmp0*_tmp2*(_tmp12*_tmp25 + _tmp12*_tmp26 + _tmp12*_tmp3 + _tmp18*_tmp21 - _tmp22*_tmp24)
    _tmp28 = _tmp1*_tmp19
    _tmp29 = _tmp11*(-_tmp4 - _tmp6)
    _tmp30 = _tmp15*theta_l_dot - _tmp15*theta_r_dot
    _tmp31 = _tmp11*(-_tmp7 - _tmp9)
    _tmp32 = _tmp20*(_tmp20*_tmp28 + _tmp24*_tmp30 + _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp29*_tmp3) + _tmp23*(-_tmp21*_tmp30 + _tmp23*_tmp28 + _tmp25*_tmp31 + _tmp26*_tmp31 + _tmp3*_tmp31)
    _out = [theta_l_dot*(-_tmp27 + _tmp32) + theta_r_dot*(_tmp27 + _tmp32), 0, ]
    return _out


def circle_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (circle).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (33)
    _tmp0 = 1/b
    _tmp1 = theta_l_dot + theta_r_dot
    _tmp2 = (1/2)*r
    _tmp3 = L*_tmp1*_tmp2
    _tmp4 = x0 - xf
    _tmp5 = np.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = y0 - yf
    _tmp8 = np.sin(phi)
    _tmp9 = L*_tmp8
    _tmp10 = L**2 + 2*_tmp4*_tmp6 + 2*_tmp7*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = _tmp11*(_tmp4*_tmp9 - _tmp6*_tmp7)
    _tmp13 = theta_l_dot*y0
    _tmp14 = theta_r_dot*yf
    _tmp15 = L*_tmp0
    _tmp16 = theta_r_dot*xf
    _tmp17 = theta_l_dot*xf
    _tmp18 = _tmp13 - _tmp14 + _tmp15*_tmp16 - _tmp15*_tmp17 + _tmp15*theta_l_dot*x0 - _tmp15*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp19 = 1/np.sqrt(_tmp10)
    _tmp20 = _tmp2*_tmp5
    _tmp21 = _tmp19*_tmp20
    _tmp22 = L*_tmp0*theta_l_dot*yf + L*_tmp0*theta_r_dot*y0 - _tmp13*_tmp15 - _tmp14*_tmp15 - _tmp16 - _tmp17 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp23 = _tmp2*_tmp8
    _tmp24 = _tmp19*_tmp23
    _tmp25 = _tmp18*_tmp23
    _tmp26 = _tmp20*_tmp22
    _tmp27 = _tmp0*_tmp2*(_tmp12*_tmp25 + _tmp12*_tmp26 + _tmp12*_tmp3 + _tmp18*_tmp21 - _tmp22*_tmp24)
    _tmp28 = _tmp1*_tmp19
    _tmp29 = _tmp11*(-_tmp4 - _tmp6)
    _tmp30 = _tmp15*theta_l_dot - _tmp15*theta_r_dot
    _tmp31 = _tmp11*(-_tmp7 - _tmp9)
    _tmp32 = _tmp20*(_tmp20*_tmp28 + _tmp24*_tmp30 + _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp29*_tmp3) + _tmp23*(-_tmp21*_tmp30 + _tmp23*_tmp28 + _tmp25*_tmp31 + _tmp26*_tmp31 + _tmp3*_tmp31)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = theta_l_dot*(-_tmp27 + _tmp32) + theta_r_dot*(_tmp27 + _tmp32)
    # Total ops: 132
    return _out


def _circle_det_decoupling_single(_q, _eta, _c, _p):
    """circle_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    _out = [-1/2*L*r**2*(_tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf)/(b*math.sqrt(L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2)), ]
    return _out


def circle_det_decoupling(q, eta, c, p):
    r"""Det Phi (circle).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (6)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -1/2*L*r**2*(_tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf)/(b*np.sqrt(L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2))
    # Total ops: 45
    return _out[..., 0]


def _circle_det_factors_single(_q, _eta, _c, _p):
    """circle_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    _out = [L, r, _tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf, b, L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2, ]
    return _out


def circle_det_factors(q, eta, c, p):
    r"""Factors of det Phi (circle), ordered as the manifest's singular_set.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (6)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = 2*xf
    _tmp3 = 2*yf
    _tmp4 = L*_tmp1
    _tmp5 = L*_tmp0
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = L
    _out[..., 1] = r
    _out[..., 2] = _tmp0*x0 - _tmp0*xf - _tmp1*y0 + _tmp1*yf
    _out[..., 3] = b
    _out[..., 4] = L**2 - _tmp2*_tmp4 - _tmp2*x0 - _tmp3*_tmp5 - _tmp3*y0 + 2*_tmp4*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2
    # Total ops: 36
    return _out


def _circle_det_factors_D_q_single(_q, _eta, _c, _p):
    """circle_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = (1/2)*r/b
    _tmp3 = _tmp2*(_tmp0*y0 - _tmp0*yf + _tmp1*x0 - _tmp1*xf)
    _tmp4 = 2*x0
    _tmp5 = 2*L
    _tmp6 = 2*yf
    _tmp7 = _tmp2*(-L*_tmp0*_tmp4 + 2*L*_tmp0*xf - L*_tmp1*_tmp6 + 2*L*_tmp1*y0)
    _out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [_tmp0, -_tmp1, _tmp3, -_tmp3, ], [0, 0, 0, 0, ], [_tmp1*_tmp5 + _tmp4 - 2*xf, _tmp0*_tmp5 - _tmp6 + 2*y0, _tmp7, -_tmp7, ], ]
    return _out


def circle_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (circle) with respect to q.

    Returns shape (..., 5, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = (1/2)*r/b
    _tmp3 = _tmp2*(_tmp0*y0 - _tmp0*yf + _tmp1*x0 - _tmp1*xf)
    _tmp4 = 2*x0
    _tmp5 = 2*L
    _tmp6 = 2*yf
    _tmp7 = _tmp2*(-L*_tmp0*_tmp4 + 2*L*_tmp0*xf - L*_tmp1*_tmp6 + 2*L*_tmp1*y0)
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 2, 0] = _tmp0
    _out[..., 2, 1] = -_tmp1
    _out[..., 2, 2] = _tmp3
    _out[..., 2, 3] = -_tmp3
    _out[..., 4, 0] = _tmp1*_tmp5 + _tmp4 - 2*xf
    _out[..., 4, 1] = _tmp0*_tmp5 - _tmp6 + 2*y0
    _out[..., 4, 2] = _tmp7
    _out[..., 4, 3] = -_tmp7
    # Total ops: 40
    return _out


def _circle_terms_single(_q, _eta, _c, _p):
    """circle_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = math.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = (1/2)*r
    _tmp9 = _tmp8*(theta_l_dot + theta_r_dot)
    _tmp10 = 2*_tmp5
    _tmp11 = 2*_tmp1
    _tmp12 = 2*xf
    _tmp13 = 2*yf
    _tmp14 = L**2 - _tmp12*x0 - _tmp13*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp15 = _tmp10*_tmp6 + _tmp11*_tmp2 + _tmp14
    _tmp16 = 1/math.sqrt(_tmp15)
    _tmp17 = L*_tmp16
    _tmp18 = theta_l_dot*y0
    _tmp19 = theta_r_dot*yf
    _tmp20 = 1/b
    _tmp21 = L*_tmp20
    _tmp22 = theta_r_dot*xf
    _tmp23 = theta_l_dot*xf
    _tmp24 = _tmp18 - _tmp19 + _tmp21*_tmp22 - _tmp21*_tmp23 + _tmp21*theta_l_dot*x0 - _tmp21*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp25 = _tmp0*_tmp8
    _tmp26 = _tmp16*_tmp25
    _tmp27 = L*_tmp20*theta_l_dot*yf + L*_tmp20*theta_r_dot*y0 - _tmp18*_tmp21 - _tmp19*_tmp21 - _tmp22 - _tmp23 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp28 = _tmp4*_tmp8
    _tmp29 = _tmp16*_tmp28
    _tmp30 = _tmp17*_tmp8
    _tmp31 = _tmp21*x0 - _tmp21*xf
    _tmp32 = _tmp21*y0 - _tmp21*yf
    _tmp33 = L*_tmp9
    _tmp34 = _tmp15**(-3/2)
    _tmp35 = _tmp34*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp36 = _tmp24*_tmp25
    _tmp37 = _tmp27*_tmp28
    _tmp38 = _tmp20*_tmp8
    _tmp39 = _tmp38*(_tmp24*_tmp29 - _tmp26*_tmp27 + _tmp33*_tmp35 + _tmp35*_tmp36 + _tmp35*_tmp37)
    _tmp40 = _tmp16*_tmp9
    _tmp41 = -_tmp34*_tmp7
    _tmp42 = _tmp21*theta_l_dot - _tmp21*theta_r_dot
    _tmp43 = -_tmp3*_tmp34
    _tmp44 = _tmp25*(_tmp0*_tmp40 - _tmp29*_tmp42 + _tmp33*_tmp43 + _tmp36*_tmp43 + _tmp37*_tmp43) + _tmp28*(_tmp26*_tmp42 + _tmp33*_tmp41 + _tmp36*_tmp41 + _tmp37*_tmp41 + _tmp4*_tmp40)
    _tmp45 = 2*x0
    _tmp46 = 2*y0
    _tmp47 = _tmp38*(_tmp0*y0 - _tmp0*yf + _tmp4*x0 - _tmp4*xf)
    _tmp48 = _tmp38*(2*L*_tmp0*xf + 2*L*_tmp4*y0 - _tmp1*_tmp45 - _tmp13*_tmp5)
    _out = [-R + math.sqrt(_tmp3**2 + _tmp7**2), _tmp9, _tmp17*_tmp9 + _tmp24*_tmp26 + _tmp27*_tmp29, _tmp26*(-_tmp31 + y0 - yf) + _tmp29*(_tmp32 + _tmp6) + _tmp30, _tmp26*(_tmp2 + _tmp31) + _tmp29*(-_tmp32 + x0 - xf) + _tmp30, _tmp8, _tmp8, theta_l_dot*(-_tmp39 + _tmp44) + theta_r_dot*(_tmp39 + _tmp44), 0, L, r, _tmp0*x0 - _tmp0*xf - _tmp4*y0 + _tmp4*yf, b, -_tmp1*_tmp13 + _tmp1*_tmp46 - _tmp12*_tmp5 + _tmp14 + _tmp45*_tmp5, 0, 0, 0, 0, 0, 0, 0, 0, _tmp0, -_tmp4, _tmp47, -_tmp47, 0, 0, 0, 0, _tmp10 - _tmp12 + _tmp45, _tmp11 - _tmp13 + _tmp46, _tmp48, -_tmp48, ]
    return _out


def circle_terms(q, eta, c, p):
    r"""What a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (circle; blocks output, decoupling, drift, det_factors, det_factors_D_q).

    Returns shape (..., 34).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (49)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = np.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = (1/2)*r
    _tmp9 = _tmp8*(theta_l_dot + theta_r_dot)
    _tmp10 = 2*_tmp5
    _tmp11 = 2*_tmp1
    _tmp12 = 2*xf
    _tmp13 = 2*yf
    _tmp14 = L**2 - _tmp12*x0 - _tmp13*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp15 = _tmp10*_tmp6 + _tmp11*_tmp2 + _tmp14
    _tmp16 = 1/np.sqrt(_tmp15)
    _tmp17 = L*_tmp16
    _tmp18 = theta_l_dot*y0
    _tmp19 = theta_r_dot*yf
    _tmp20 = 1/b
    _tmp21 = L*_tmp20
    _tmp22 = theta_r_dot*xf
    _tmp23 = theta_l_dot*xf
    _tmp24 = _tmp18 - _tmp19 + _tmp21*_tmp22 - _tmp21*_tmp23 + _tmp21*theta_l_dot*x0 - _tmp21*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp25 = _tmp0*_tmp8
    _tmp26 = _tmp16*_tmp25
    _tmp27 = L*_tmp20*theta_l_dot*yf + L*_tmp20*theta_r_dot*y0 - _tmp18*_tmp21 - _tmp19*_tmp21 - _tmp22 - _tmp23 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp28 = _tmp4*_tmp8
    _tmp29 = _tmp16*_tmp28
    _tmp30 = _tmp17*_tmp8
    _tmp31 = _tmp21*x0 - _tmp21*xf
    _tmp32 = _tmp21*y0 - _tmp21*yf
    _tmp33 = L*_tmp9
    _tmp34 = _tmp15**(-3/2)
    _tmp35 = _tmp34*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp36 = _tmp24*_tmp25
    _tmp37 = _tmp27*_tmp28
    _tmp38 = _tmp20*_tmp8
    _tmp39 = _tmp38*(_tmp24*_tmp29 - _tmp26*_tmp27 + _tmp33*_tmp35 + _tmp35*_tmp36 + _tmp35*_tmp37)
    _tmp40 = _tmp16*_tmp9
    _tmp41 = -_tmp34*_tmp7
    _tmp42 = _tmp21*theta_l_dot - _tmp21*theta_r_dot
    _tmp43 = -_tmp3*_tmp34
    _tmp44 = _tmp25*(_tmp0*_tmp40 - _tmp29*_tmp42 + _tmp33*_tmp43 + _tmp36*_tmp43 + _tmp37*_tmp43) + _tmp28*(_tmp26*_tmp42 + _tmp33*_tmp41 + _tmp36*_tmp41 + _tmp37*_tmp41 + _tmp4*_tmp40)
    _tmp45 = 2*x0
    _tmp46 = 2*y0
    _tmp47 = _tmp38*(_tmp0*y0 - _tmp0*yf + _tmp4*x0 - _tmp4*xf)
    _tmp48 = _tmp38*(2*L*_tmp0*xf + 2*L*_tmp4*y0 - _tmp1*_tmp45 - _tmp13*_tmp5)
    # Outputs
    _out = np.zeros(_batch + (34,))
    _out[..., 0] = -R + np.sqrt(_tmp3**2 + _tmp7**2)
    _out[..., 1] = _tmp9
    _out[..., 2] = _tmp17*_tmp9 + _tmp24*_tmp26 + _tmp27*_tmp29
    _out[..., 3] = _tmp26*(-_tmp31 + y0 - yf) + _tmp29*(_tmp32 + _tmp6) + _tmp30
    _out[..., 4] = _tmp26*(_tmp2 + _tmp31) + _tmp29*(-_tmp32 + x0 - xf) + _tmp30
    _out[..., 5] = _tmp8
    _out[..., 6] = _tmp8
    _out[..., 7] = theta_l_dot*(-_tmp39 + _tmp44) + theta_r_dot*(_tmp39 + _tmp44)
    _out[..., 9] = L
    _out[..., 10] = r
    _out[..., 11] = _tmp0*x0 - _tmp0*xf - _tmp4*y0 + _tmp4*yf
    _out[..., 12] = b
    _out[..., 13] = -_tmp1*_tmp13 + _tmp1*_tmp46 - _tmp12*_tmp5 + _tmp14 + _tmp45*_tmp5
    _out[..., 22] = _tmp0
    _out[..., 23] = -_tmp4
    _out[..., 24] = _tmp47
    _out[..., 25] = -_tmp47
    _out[..., 30] = _tmp10 - _tmp12 + _tmp45
    _out[..., 31] = _tmp11 - _tmp13 + _tmp46
    _out[..., 32] = _tmp48
    _out[..., 33] = -_tmp48
    # Total ops: 209
    return _out


def _circle_law_single(_q, _eta, _c, _g, _p):
    """circle_law for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = math.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = -R + math.sqrt(_tmp3**2 + _tmp7**2)
    _tmp9 = (1/2)*r
    _tmp10 = _tmp9*(theta_l_dot + theta_r_dot)
    _tmp11 = L**2 + 2*_tmp1*_tmp2 + 2*_tmp5*_tmp6 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp12 = 1/math.sqrt(_tmp11)
    _tmp13 = L*_tmp12
    _tmp14 = theta_l_dot*y0
    _tmp15 = theta_r_dot*yf
    _tmp16 = 1/b
    _tmp17 = L*_tmp16
    _tmp18 = theta_r_dot*xf
    _tmp19 = theta_l_dot*xf
    _tmp20 = _tmp14 - _tmp15 + _tmp17*_tmp18 - _tmp17*_tmp19 + _tmp17*theta_l_dot*x0 - _tmp17*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp21 = _tmp0*_tmp9
    _tmp22 = _tmp12*_tmp21
    _tmp23 = L*_tmp16*theta_l_dot*yf + L*_tmp16*theta_r_dot*y0 - _tmp14*_tmp17 - _tmp15*_tmp17 - _tmp18 - _tmp19 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp24 = _tmp4*_tmp9
    _tmp25 = _tmp12*_tmp24
    _tmp26 = _tmp10*_tmp13 + _tmp20*_tmp22 + _tmp23*_tmp25
    _tmp27 = _tmp26*k1 + _tmp8*k2
    _tmp28 = k3*(_tmp10 - y2d)
    _tmp29 = _tmp13*_tmp9
    _tmp30 = _tmp17*x0 - _tmp17*xf
    _tmp31 = _tmp17*y0 - _tmp17*yf
    _tmp32 = _tmp22*(-_tmp30 + y0 - yf) + _tmp25*(_tmp31 + _tmp6) + _tmp29
    _tmp33 = _tmp22*(_tmp2 + _tmp30) + _tmp25*(-_tmp31 + x0 - xf) + _tmp29
    _tmp34 = _tmp32*_tmp9 - _tmp33*_tmp9
    _tmp35 = 1/_tmp34
    _tmp36 = L*_tmp10
    _tmp37 = _tmp11**(-3/2)
    _tmp38 = _tmp37*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp39 = _tmp20*_tmp21
    _tmp40 = _tmp23*_tmp24
    _tmp41 = _tmp16*_tmp9*(_tmp20*_tmp25 - _tmp22*_tmp23 + _tmp36*_tmp38 + _tmp38*_tmp39 + _tmp38*_tmp40)
    _tmp42 = _tmp10*_tmp12
    _tmp43 = -_tmp37*_tmp7
    _tmp44 = _tmp17*theta_l_dot - _tmp17*theta_r_dot
    _tmp45 = -_tmp3*_tmp37
    _tmp46 = _tmp21*(_tmp0*_tmp42 - _tmp25*_tmp44 + _tmp36*_tmp45 + _tmp39*_tmp45 + _tmp40*_tmp45) + _tmp24*(_tmp22*_tmp44 + _tmp36*_tmp43 + _tmp39*_tmp43 + _tmp4*_tmp42 + _tmp40*_tmp43)
    _tmp47 = _tmp9*(-_tmp27 - theta_l_dot*(-_tmp41 + _tmp46) - theta_r_dot*(_tmp41 + _tmp46))
    _tmp48 = _tmp35*(_tmp28*_tmp33 + _tmp47)
    _tmp49 = _tmp35*(-_tmp28*_tmp32 - _tmp47)
    _tmp50 = r**2
    _tmp51 = (1/2)*_tmp50
    _tmp52 = -_tmp9
    _tmp53 = _tmp0*x0 - _tmp0*xf - _tmp4*y0 + _tmp4*yf
    _tmp54 = theta_l_dot - theta_r_dot
    _tmp55 = 1/b**2
    _tmp56 = (1/4)*_tmp55*d*m_c*r**3
    _tmp57 = I_c*_tmp55
    _tmp58 = I_m*_tmp55
    _tmp59 = _tmp55*d**2
    _tmp60 = (1/4)*_tmp50
    _tmp61 = _tmp60*(-_tmp57 - 2*_tmp58 - _tmp59*m_c + m_c)
    _tmp62 = _tmp60*m_c
    _tmp63 = I_w + _tmp50*m_w + _tmp51*_tmp58 + _tmp57*_tmp60 + _tmp59*_tmp62 + _tmp62
    _out = [_tmp8, _tmp10, _tmp26, -_tmp27, -_tmp28, _tmp48, _tmp49, _tmp34, (1/2)*(_tmp32**2 + _tmp33**2 + _tmp51 + math.sqrt(((_tmp32 + _tmp52)**2 + (_tmp33 + _tmp9)**2)*((_tmp32 + _tmp9)**2 + (_tmp33 + _tmp52)**2)))/abs(_tmp34), abs(_tmp53)/math.sqrt(_tmp53**2 + (_tmp0*y0 - _tmp0*yf + _tmp4*x0 - _tmp4*xf)**2), _tmp48*_tmp63 + _tmp49*_tmp61 - _tmp54*_tmp56*theta_l_dot, _tmp48*_tmp61 + _tmp49*_tmp63 + _tmp54*_tmp56*theta_r_dot, ]
    return _out


def circle_law(q, eta, c, g, p):
    r"""Path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _g = np.asarray(g, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _g, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, = _split(_c)
    k1, k2, k3, y2d, = _split(_g)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (64)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = np.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = -R + np.sqrt(_tmp3**2 + _tmp7**2)
    _tmp9 = (1/2)*r
    _tmp10 = _tmp9*(theta_l_dot + theta_r_dot)
    _tmp11 = L**2 + 2*_tmp1*_tmp2 + 2*_tmp5*_tmp6 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp12 = 1/np.sqrt(_tmp11)
    _tmp13 = L*_tmp12
    _tmp14 = theta_l_dot*y0
    _tmp15 = theta_r_dot*yf
    _tmp16 = 1/b
    _tmp17 = L*_tmp16
    _tmp18 = theta_r_dot*xf
    _tmp19 = theta_l_dot*xf
    _tmp20 = _tmp14 - _tmp15 + _tmp17*_tmp18 - _tmp17*_tmp19 + _tmp17*theta_l_dot*x0 - _tmp17*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp21 = _tmp0*_tmp9
    _tmp22 = _tmp12*_tmp21
    _tmp23 = L*_tmp16*theta_l_dot*yf + L*_tmp16*theta_r_dot*y0 - _tmp14*_tmp17 - _tmp15*_tmp17 - _tmp18 - _tmp19 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp24 = _tmp4*_tmp9
    _tmp25 = _tmp12*_tmp24
    _tmp26 = _tmp10*_tmp13 + _tmp20*_tmp22 + _tmp23*_tmp25
    _tmp27 = _tmp26*k1 + _tmp8*k2
    _tmp28 = k3*(_tmp10 - y2d)
    _tmp29 = _tmp13*_tmp9
    _tmp30 = _tmp17*x0 - _tmp17*xf
    _tmp31 = _tmp17*y0 - _tmp17*yf
    _tmp32 = _tmp22*(-_tmp30 + y0 - yf) + _tmp25*(_tmp31 + _tmp6) + _tmp29
    _tmp33 = _tmp22*(_tmp2 + _tmp30) + _tmp25*(-_tmp31 + x0 - xf) + _tmp29
    _tmp34 = _tmp32*_tmp9 - _tmp33*_tmp9
    _tmp35 = 1/_tmp34
    _tmp36 = L*_tmp10
    _tmp37 = _tmp11**(-3/2)
    _tmp38 = _tmp37*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp39 = _tmp20*_tmp21
    _tmp40 = _tmp23*_tmp24
    _tmp41 = _tmp16*_tmp9*(_tmp20*_tmp25 - _tmp22*_tmp23 + _tmp36*_tmp38 + _tmp38*_tmp39 + _tmp38*_tmp40)
    _tmp42 = _tmp10*_tmp12
    _tmp43 = -_tmp37*_tmp7
    _tmp44 = _tmp17*theta_l_dot - _tmp17*theta_r_dot
    _tmp45 = -_tmp3*_tmp37
    _tmp46 = _tmp21*(_tmp0*_tmp42 - _tmp25*_tmp44 + _tmp36*_tmp45 + _tmp39*_tmp45 + _tmp40*_tmp45) + _tmp24*(_tmp22*_tmp44 + _tmp36*_tmp43 + _tmp39*_tmp43 + _tmp4*_tmp42 + _tmp40*_tmp43)
    _tmp47 = _tmp9*(-_tmp27 - theta_l_dot*(-_tmp41 + _tmp46) - theta_r_dot*(_tmp41 + _tmp46))
    _tmp48 = _tmp35*(_tmp28*_tmp33 + _tmp47)
    _tmp49 = _tmp35*(-_tmp28*_tmp32 - _tmp47)
    _tmp50 = r**2
    _tmp51 = (1/2)*_tmp50
    _tmp52 = -_tmp9
    _tmp53 = _tmp0*x0 - _tmp0*xf - _tmp4*y0 + _tmp4*yf
    _tmp54 = theta_l_dot - theta_r_dot
    _tmp55 = 1/b**2
    _tmp56 = (1/4)*_tmp55*d*m_c*r**3
    _tmp57 = I_c*_tmp55
    _tmp58 = I_m*_tmp55
    _tmp59 = _tmp55*d**2
    _tmp60 = (1/4)*_tmp50
    _tmp61 = _tmp60*(-_tmp57 - 2*_tmp58 - _tmp59*m_c + m_c)
    _tmp62 = _tmp60*m_c
    _tmp63 = I_w + _tmp50*m_w + _tmp51*_tmp58 + _tmp57*_tmp60 + _tmp59*_tmp62 + _tmp62
    # Outputs
    _out = np.zeros(_batch + (12,))
    _out[..., 0] = _tmp8
    _out[..., 1] = _tmp10
    _out[..., 2] = _tmp26
    _out[..., 3] = -_tmp27
    _out[..., 4] = -_tmp28
    _out[..., 5] = _tmp48
    _out[..., 6] = _tmp49
    _out[..., 7] = _tmp34
    _out[..., 8] = (1/2)*(_tmp32**2 + _tmp33**2 + _tmp51 + np.sqrt(((_tmp32 + _tmp52)**2 + (_tmp33 + _tmp9)**2)*((_tmp32 + _tmp9)**2 + (_tmp33 + _tmp52)**2)))/abs(_tmp34)
    _out[..., 9] = abs(_tmp53)/np.sqrt(_tmp53**2 + (_tmp0*y0 - _tmp0*yf + _tmp4*x0 - _tmp4*xf)**2)
    _out[..., 10] = _tmp48*_tmp63 + _tmp49*_tmp61 - _tmp54*_tmp56*theta_l_dot
    _out[..., 11] = _tmp48*_tmp61 + _tmp49*_tmp63 + _tmp54*_tmp56*theta_r_dot
    # Total ops: 272
    return _out


def _circle_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """circle_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = L**2 + 2*_tmp0*_tmp2 + 2*_tmp3*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp7 = (1/2)*r
    _tmp8 = _tmp7/math.sqrt(_tmp6)
    _tmp9 = L*_tmp8
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = _tmp11*x0 - _tmp11*xf
    _tmp13 = _tmp4*_tmp8
    _tmp14 = _tmp11*y0 - _tmp11*yf
    _tmp15 = _tmp1*_tmp8
    _tmp16 = theta_l_dot + theta_r_dot
    _tmp17 = L*_tmp16*_tmp7
    _tmp18 = _tmp6**(-3/2)
    _tmp19 = _tmp18*(_tmp0*_tmp5 - _tmp2*_tmp3)
    _tmp20 = theta_l_dot*y0
    _tmp21 = theta_r_dot*yf
    _tmp22 = theta_r_dot*xf
    _tmp23 = theta_l_dot*xf
    _tmp24 = _tmp11*_tmp22 - _tmp11*_tmp23 + _tmp11*theta_l_dot*x0 - _tmp11*theta_r_dot*x0 + _tmp20 - _tmp21 - theta_l_dot*yf + theta_r_dot*y0
    _tmp25 = L*_tmp10*theta_l_dot*yf + L*_tmp10*theta_r_dot*y0 - _tmp11*_tmp20 - _tmp11*_tmp21 - _tmp22 - _tmp23 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp26 = _tmp4*_tmp7
    _tmp27 = _tmp24*_tmp26
    _tmp28 = _tmp1*_tmp7
    _tmp29 = _tmp25*_tmp28
    _tmp30 = _tmp10*_tmp7*(-_tmp13*_tmp25 + _tmp15*_tmp24 + _tmp17*_tmp19 + _tmp19*_tmp27 + _tmp19*_tmp29)
    _tmp31 = _tmp18*(-_tmp0 - _tmp2)
    _tmp32 = _tmp11*theta_l_dot - _tmp11*theta_r_dot
    _tmp33 = _tmp18*(-_tmp3 - _tmp5)
    _tmp34 = _tmp26*(_tmp13*_tmp16 - _tmp15*_tmp32 + _tmp17*_tmp33 + _tmp27*_tmp33 + _tmp29*_tmp33) + _tmp28*(_tmp13*_tmp32 + _tmp15*_tmp16 + _tmp17*_tmp31 + _tmp27*_tmp31 + _tmp29*_tmp31)
    _tmp35 = r**2
    _tmp36 = (1/4)*_tmp35
    _tmp37 = _tmp36*m_c
    _tmp38 = 1/b**2
    _tmp39 = I_c*_tmp38
    _tmp40 = I_m*_tmp38
    _tmp41 = _tmp38*d**2
    _tmp42 = I_w + (1/2)*_tmp35*_tmp40 + _tmp35*m_w + _tmp36*_tmp39 + _tmp37*_tmp41 + _tmp37
    _tmp43 = _tmp36*(-_tmp39 - 2*_tmp40 - _tmp41*m_c + m_c)
    _tmp44 = theta_l_dot - theta_r_dot
    _tmp45 = (1/4)*_tmp38*d*m_c*r**3
    _Phi = [[_tmp13*(-_tmp12 + y0 - yf) + _tmp15*(_tmp0 + _tmp14) + _tmp9, _tmp13*(_tmp12 + _tmp3) + _tmp15*(-_tmp14 + x0 - xf) + _tmp9, ], [_tmp7, _tmp7, ], ]
    _drift = [theta_l_dot*(-_tmp30 + _tmp34) + theta_r_dot*(_tmp30 + _tmp34), 0, ]
    _Mr = [[_tmp42, _tmp43, ], [_tmp43, _tmp42, ], ]
    _Vr = [-_tmp44*_tmp45*theta_l_dot, _tmp44*_tmp45*theta_r_dot, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def circle_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (46)
    _tmp0 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = L**2 + 2*_tmp0*_tmp2 + 2*_tmp3*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp7 = (1/2)*r
    _tmp8 = _tmp7/np.sqrt(_tmp6)
    _tmp9 = L*_tmp8
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = _tmp11*x0 - _tmp11*xf
    _tmp13 = _tmp4*_tmp8
    _tmp14 = _tmp11*y0 - _tmp11*yf
    _tmp15 = _tmp1*_tmp8
    _tmp16 = theta_l_dot + theta_r_dot
    _tmp17 = L*_tmp16*_tmp7
    _tmp18 = _tmp6**(-3/2)
    _tmp19 = _tmp18*(_tmp0*_tmp5 - _tmp2*_tmp3)
    _tmp20 = theta_l_dot*y0
    _tmp21 = theta_r_dot*yf
    _tmp22 = theta_r_dot*xf
    _tmp23 = theta_l_dot*xf
    _tmp24 = _tmp11*_tmp22 - _tmp11*_tmp23 + _tmp11*theta_l_dot*x0 - _tmp11*theta_r_dot*x0 + _tmp20 - _tmp21 - theta_l_dot*yf + theta_r_dot*y0
    _tmp25 = L*_tmp10*theta_l_dot*yf + L*_tmp10*theta_r_dot*y0 - _tmp11*_tmp20 - _tmp11*_tmp21 - _tmp22 - _tmp23 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp26 = _tmp4*_tmp7
    _tmp27 = _tmp24*_tmp26
    _tmp28 = _tmp1*_tmp7
    _tmp29 = _tmp25*_tmp28
    _tmp30 = _tmp10*_tmp7*(-_tmp13*_tmp25 + _tmp15*_tmp24 + _tmp17*_tmp19 + _tmp19*_tmp27 + _tmp19*_tmp29)
    _tmp31 = _tmp18*(-_tmp0 - _tmp2)
    _tmp32 = _tmp11*theta_l_dot - _tmp11*theta_r_dot
    _tmp33 = _tmp18*(-_tmp3 - _tmp5)
    _tmp34 = _tmp26*(_tmp13*_tmp16 - _tmp15*_tmp32 + _tmp17*_tmp33 + _tmp27*_tmp33 + _tmp29*_tmp33) + _tmp28*(_tmp13*_tmp32 + _tmp15*_tmp16 + _tmp17*_tmp31 + _tmp27*_tmp31 + _tmp29*_tmp31)
    _tmp35 = r**2
    _tmp36 = (1/4)*_tmp35
    _tmp37 = _tmp36*m_c
    _tmp38 = 1/b**2
    _tmp39 = I_c*_tmp38
    _tmp40 = I_m*_tmp38
    _tmp41 = _tmp38*d**2
    _tmp42 = I_w + (1/2)*_tmp35*_tmp40 + _tmp35*m_w + _tmp36*_tmp39 + _tmp37*_tmp41 + _tmp37
    _tmp43 = _tmp36*(-_tmp39 - 2*_tmp40 - _tmp41*m_c + m_c)
    _tmp44 = theta_l_dot - theta_r_dot
    _tmp45 = (1/4)*_tmp38*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp13*(-_tmp12 + y0 - yf) + _tmp15*(_tmp0 + _tmp14) + _tmp9
    _Phi[..., 0, 1] = _tmp13*(_tmp12 + _tmp3) + _tmp15*(-_tmp14 + x0 - xf) + _tmp9
    _Phi[..., 1, 0] = _tmp7
    _Phi[..., 1, 1] = _tmp7
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = theta_l_dot*(-_tmp30 + _tmp34) + theta_r_dot*(_tmp30 + _tmp34)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp42
    _Mr[..., 0, 1] = _tmp43
    _Mr[..., 1, 0] = _tmp43
    _Mr[..., 1, 1] = _tmp42
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp44*_tmp45*theta_l_dot
    _Vr[..., 1] = _tmp44*_tmp45*theta_r_dot
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 188
    return _out


def _line_output_single(_q, _eta, _c, _p):
    """line_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    _out = [_tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C), _tmp3*(theta_l_dot + theta_r_dot), _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8), ]
    return _out


def line_output(q, eta, c, p):
    r"""Distance to a straight line and forward speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (10)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out[..., 1] = _tmp3*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8)
    # Total ops: 41
    return _out


def _line_decoupling_single(_q, _eta, _c, _p):
    """line_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/math.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*math.sin(phi)
    _out = [[_tmp4*(A + _tmp1) + _tmp6*(B - _tmp5), _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5), ], [_tmp2, _tmp2, ], ]
    return _out


def line_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (line).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (7)
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/np.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*np.sin(phi)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out[..., 0, 1] = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = _tmp2
    # Total ops: 24
    return _out


def _line_drift_single(_q, _eta, _c, _p):
    """line_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = A*theta_l_dot
    _tmp2 = A*theta_r_dot
    _tmp3 = B*theta_r_dot
    _tmp4 = L*_tmp0
    _tmp5 = B*theta_l_dot
    _tmp6 = 1/math.sqrt(A**2 + B**2)
    _tmp7 = (1/2)*r
    _tmp8 = -_tmp6*_tmp7*(_tmp1 + _tmp2 + _tmp3*_tmp4 - _tmp4*_tmp5)*math.sin(phi) + (1/2)*_tmp6*r*(_tmp1*_tmp4 - _tmp2*_tmp4 + _tmp3 + _tmp5)*math.cos(phi)
    _out = [-_tmp0*_tmp7*_tmp8*theta_l_dot + (1/2)*_tmp0*_tmp8*r*theta_r_dot, 0, ]
    return _out


def line_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (line).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (9)
    _tmp0 = 1/b
    _tmp1 = A*theta_l_dot
    _tmp2 = A*theta_r_dot
    _tmp3 = B*theta_r_dot
    _tmp4 = L*_tmp0
    _tmp5 = B*theta_l_dot
    _tmp6 = 1/np.sqrt(A**2 + B**2)
    _tmp7 = (1/2)*r
    _tmp8 = -_tmp6*_tmp7*(_tmp1 + _tmp2 + _tmp3*_tmp4 - _tmp4*_tmp5)*np.sin(phi) + (1/2)*_tmp6*r*(_tmp1*_tmp4 - _tmp2*_tmp4 + _tmp3 + _tmp5)*np.cos(phi)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*_tmp7*_tmp8*theta_l_dot + (1/2)*_tmp0*_tmp8*r*theta_r_dot
    # Total ops: 41
    return _out


def _line_det_decoupling_single(_q, _eta, _c, _p):
    """line_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _out = [-1/2*L*r**2*(A*math.sin(phi) - B*math.cos(phi))/(b*math.sqrt(A**2 + B**2)), ]
    return _out


def line_det_decoupling(q, eta, c, p):
    r"""Det Phi (line).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = -1/2*L*r**2*(A*np.sin(phi) - B*np.cos(phi))/(b*np.sqrt(A**2 + B**2))
    # Total ops: 17
    return _out[..., 0]


def _line_det_factors_single(_q, _eta, _c, _p):
    """line_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _out = [L, r, A*math.sin(phi) - B*math.cos(phi), b, A**2 + B**2, ]
    return _out


def line_det_factors(q, eta, c, p):
    r"""Factors of det Phi (line), ordered as the manifest's singular_set.

    Returns shape (..., 5).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (5,))
    _out[..., 0] = L
    _out[..., 1] = r
    _out[..., 2] = A*np.sin(phi) - B*np.cos(phi)
    _out[..., 3] = b
    _out[..., 4] = A**2 + B**2
    # Total ops: 8
    return _out


def _line_det_factors_D_q_single(_q, _eta, _c, _p):
    """line_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, = _c
    _, _, _, _, _, _, b, r, _, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = (1/2)*r*(A*math.cos(phi) + B*math.sin(phi))/b
    _out = [[0, 0, 0, 0, ], [0, 0, 0, 0, ], [0, 0, _tmp0, -_tmp0, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return _out


def line_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (line) with respect to q.

    Returns shape (..., 5, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, = _split(_c)
    _, _, _, _, _, _, b, r, _, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (1)
    _tmp0 = (1/2)*r*(A*np.cos(phi) + B*np.sin(phi))/b
    # Outputs
    _out = np.zeros(_batch + (5, 4))
    _out[..., 2, 2] = _tmp0
    _out[..., 2, 3] = -_tmp0
    # Total ops: 9
    return _out


def _line_terms_single(_q, _eta, _c, _p):
    """line_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A**2 + B**2
    _tmp1 = 1/math.sqrt(_tmp0)
    _tmp2 = math.cos(phi)
    _tmp3 = math.sin(phi)
    _tmp4 = (1/2)*r
    _tmp5 = A*theta_l_dot
    _tmp6 = A*theta_r_dot
    _tmp7 = B*theta_r_dot
    _tmp8 = 1/b
    _tmp9 = L*_tmp8
    _tmp10 = B*theta_l_dot
    _tmp11 = -_tmp10*_tmp9 + _tmp5 + _tmp6 + _tmp7*_tmp9
    _tmp12 = _tmp1*_tmp4
    _tmp13 = _tmp12*_tmp2
    _tmp14 = _tmp10 + _tmp5*_tmp9 - _tmp6*_tmp9 + _tmp7
    _tmp15 = _tmp12*_tmp3
    _tmp16 = B*_tmp9
    _tmp17 = A*_tmp9
    _tmp18 = (1/2)*_tmp1*_tmp14*_tmp2*r - _tmp11*_tmp15
    _tmp19 = _tmp4*_tmp8
    _tmp20 = _tmp19*(A*_tmp2 + B*_tmp3)
    _out = [_tmp1*(A*(L*_tmp2 + x0) + B*(L*_tmp3 + y0) + C), _tmp4*(theta_l_dot + theta_r_dot), _tmp11*_tmp13 + _tmp14*_tmp15, _tmp13*(A + _tmp16) + _tmp15*(B - _tmp17), _tmp13*(A - _tmp16) + _tmp15*(B + _tmp17), _tmp4, _tmp4, -_tmp18*_tmp19*theta_l_dot + (1/2)*_tmp18*_tmp8*r*theta_r_dot, 0, L, r, A*_tmp3 - B*_tmp2, b, _tmp0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, _tmp20, -_tmp20, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return _out


def line_terms(q, eta, c, p):
    r"""What a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (line; blocks output, decoupling, drift, det_factors, det_factors_D_q).

    Returns shape (..., 34).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (21)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = np.sin(phi)
    _tmp4 = (1/2)*r
    _tmp5 = A*theta_l_dot
    _tmp6 = A*theta_r_dot
    _tmp7 = B*theta_r_dot
    _tmp8 = 1/b
    _tmp9 = L*_tmp8
    _tmp10 = B*theta_l_dot
    _tmp11 = -_tmp10*_tmp9 + _tmp5 + _tmp6 + _tmp7*_tmp9
    _tmp12 = _tmp1*_tmp4
    _tmp13 = _tmp12*_tmp2
    _tmp14 = _tmp10 + _tmp5*_tmp9 - _tmp6*_tmp9 + _tmp7
    _tmp15 = _tmp12*_tmp3
    _tmp16 = B*_tmp9
    _tmp17 = A*_tmp9
    _tmp18 = (1/2)*_tmp1*_tmp14*_tmp2*r - _tmp11*_tmp15
    _tmp19 = _tmp4*_tmp8
    _tmp20 = _tmp19*(A*_tmp2 + B*_tmp3)
    # Outputs
    _out = np.zeros(_batch + (34,))
    _out[..., 0] = _tmp1*(A*(L*_tmp2 + x0) + B*(L*_tmp3 + y0) + C)
    _out[..., 1] = _tmp4*(theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp11*_tmp13 + _tmp14*_tmp15
    _out[..., 3] = _tmp13*(A + _tmp16) + _tmp15*(B - _tmp17)
    _out[..., 4] = _tmp13*(A - _tmp16) + _tmp15*(B + _tmp17)
    _out[..., 5] = _tmp4
    _out[..., 6] = _tmp4
    _out[..., 7] = -_tmp18*_tmp19*theta_l_dot + (1/2)*_tmp18*_tmp8*r*theta_r_dot
    _out[..., 9] = L
    _out[..., 10] = r
    _out[..., 11] = A*_tmp3 - B*_tmp2
    _out[..., 12] = b
    _out[..., 13] = _tmp0
    _out[..., 24] = _tmp20
    _out[..., 25] = -_tmp20
    # Total ops: 76
    return _out


def _line_law_single(_q, _eta, _c, _g, _p):
    """line_law for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = A*theta_l_dot
    _tmp7 = A*theta_r_dot
    _tmp8 = B*theta_r_dot
    _tmp9 = 1/b
    _tmp10 = L*_tmp9
    _tmp11 = B*theta_l_dot
    _tmp12 = -_tmp10*_tmp11 + _tmp10*_tmp8 + _tmp6 + _tmp7
    _tmp13 = _tmp0*_tmp4
    _tmp14 = _tmp1*_tmp13
    _tmp15 = _tmp10*_tmp6 - _tmp10*_tmp7 + _tmp11 + _tmp8
    _tmp16 = _tmp13*_tmp2
    _tmp17 = _tmp12*_tmp14 + _tmp15*_tmp16
    _tmp18 = _tmp17*k1 + _tmp3*k2
    _tmp19 = k3*(_tmp5 - y2d)
    _tmp20 = A*_tmp10
    _tmp21 = B*_tmp10
    _tmp22 = _tmp14*(A - _tmp21) + _tmp16*(B + _tmp20)
    _tmp23 = _tmp22*_tmp4
    _tmp24 = _tmp14*(A + _tmp21)
    _tmp25 = -B + _tmp20
    _tmp26 = -_tmp16*_tmp25 + _tmp24
    _tmp27 = -_tmp23 + (1/2)*_tmp26*r
    _tmp28 = 1/_tmp27
    _tmp29 = (1/2)*_tmp0*_tmp1*_tmp15*r - _tmp12*_tmp16
    _tmp30 = _tmp4*(-_tmp18 - _tmp29*_tmp4*_tmp9*theta_r_dot + (1/2)*_tmp29*_tmp9*r*theta_l_dot)
    _tmp31 = _tmp28*(_tmp19*_tmp22 + _tmp30)
    _tmp32 = _tmp28*(-_tmp19*_tmp26 - _tmp30)
    _tmp33 = r**2
    _tmp34 = (1/2)*_tmp33
    _tmp35 = -_tmp4
    _tmp36 = A*_tmp2 - B*_tmp1
    _tmp37 = theta_l_dot - theta_r_dot
    _tmp38 = 1/b**2
    _tmp39 = (1/4)*_tmp38*d*m_c*r**3
    _tmp40 = I_c*_tmp38
    _tmp41 = I_m*_tmp38
    _tmp42 = _tmp38*d**2
    _tmp43 = (1/4)*_tmp33
    _tmp44 = _tmp43*(-_tmp40 - 2*_tmp41 - _tmp42*m_c + m_c)
    _tmp45 = _tmp43*m_c
    _tmp46 = I_w + _tmp33*m_w + _tmp34*_tmp41 + _tmp40*_tmp43 + _tmp42*_tmp45 + _tmp45
    _out = [_tmp3, _tmp5, _tmp17, -_tmp18, -_tmp19, _tmp31, _tmp32, _tmp27, (1/2)*(_tmp22**2 + _tmp26**2 + _tmp34 + math.sqrt(((_tmp22 + _tmp35)**2 + (_tmp26 + _tmp4)**2)*((_tmp22 + _tmp4)**2 + (_tmp26 + _tmp35)**2)))/abs(_tmp23 - _tmp4*(-_tmp16*_tmp25 + _tmp24)), abs(_tmp36)/math.sqrt(_tmp36**2 + (A*_tmp1 + B*_tmp2)**2), _tmp31*_tmp46 + _tmp32*_tmp44 - _tmp37*_tmp39*theta_l_dot, _tmp31*_tmp44 + _tmp32*_tmp46 + _tmp37*_tmp39*theta_r_dot, ]
    return _out


def line_law(q, eta, c, g, p):
    r"""Path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _g = np.asarray(g, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _g, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, = _split(_c)
    k1, k2, k3, y2d, = _split(_g)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (47)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _tmp4 = (1/2)*r
    _tmp5 = _tmp4*(theta_l_dot + theta_r_dot)
    _tmp6 = A*theta_l_dot
    _tmp7 = A*theta_r_dot
    _tmp8 = B*theta_r_dot
    _tmp9 = 1/b
    _tmp10 = L*_tmp9
    _tmp11 = B*theta_l_dot
    _tmp12 = -_tmp10*_tmp11 + _tmp10*_tmp8 + _tmp6 + _tmp7
    _tmp13 = _tmp0*_tmp4
    _tmp14 = _tmp1*_tmp13
    _tmp15 = _tmp10*_tmp6 - _tmp10*_tmp7 + _tmp11 + _tmp8
    _tmp16 = _tmp13*_tmp2
    _tmp17 = _tmp12*_tmp14 + _tmp15*_tmp16
    _tmp18 = _tmp17*k1 + _tmp3*k2
    _tmp19 = k3*(_tmp5 - y2d)
    _tmp20 = A*_tmp10
    _tmp21 = B*_tmp10
    _tmp22 = _tmp14*(A - _tmp21) + _tmp16*(B + _tmp20)
    _tmp23 = _tmp22*_tmp4
    _tmp24 = _tmp14*(A + _tmp21)
    _tmp25 = -B + _tmp20
    _tmp26 = -_tmp16*_tmp25 + _tmp24
    _tmp27 = -_tmp23 + (1/2)*_tmp26*r
    _tmp28 = 1/_tmp27
    _tmp29 = (1/2)*_tmp0*_tmp1*_tmp15*r - _tmp12*_tmp16
    _tmp30 = _tmp4*(-_tmp18 - _tmp29*_tmp4*_tmp9*theta_r_dot + (1/2)*_tmp29*_tmp9*r*theta_l_dot)
    _tmp31 = _tmp28*(_tmp19*_tmp22 + _tmp30)
    _tmp32 = _tmp28*(-_tmp19*_tmp26 - _tmp30)
    _tmp33 = r**2
    _tmp34 = (1/2)*_tmp33
    _tmp35 = -_tmp4
    _tmp36 = A*_tmp2 - B*_tmp1
    _tmp37 = theta_l_dot - theta_r_dot
    _tmp38 = 1/b**2
    _tmp39 = (1/4)*_tmp38*d*m_c*r**3
    _tmp40 = I_c*_tmp38
    _tmp41 = I_m*_tmp38
    _tmp42 = _tmp38*d**2
    _tmp43 = (1/4)*_tmp33
    _tmp44 = _tmp43*(-_tmp40 - 2*_tmp41 - _tmp42*m_c + m_c)
    _tmp45 = _tmp43*m_c
    _tmp46 = I_w + _tmp33*m_w + _tmp34*_tmp41 + _tmp40*_tmp43 + _tmp42*_tmp45 + _tmp45
    # Outputs
    _out = np.zeros(_batch + (12,))
    _out[..., 0] = _tmp3
    _out[..., 1] = _tmp5
    _out[..., 2] = _tmp17
    _out[..., 3] = -_tmp18
    _out[..., 4] = -_tmp19
    _out[..., 5] = _tmp31
    _out[..., 6] = _tmp32
    _out[..., 7] = _tmp27
    _out[..., 8] = (1/2)*(_tmp22**2 + _tmp26**2 + _tmp34 + np.sqrt(((_tmp22 + _tmp35)**2 + (_tmp26 + _tmp4)**2)*((_tmp22 + _tmp4)**2 + (_tmp26 + _tmp35)**2)))/abs(_tmp23 - _tmp4*(-_tmp16*_tmp25 + _tmp24))
    _out[..., 9] = abs(_tmp36)/np.sqrt(_tmp36**2 + (A*_tmp1 + B*_tmp2)**2)
    _out[..., 10] = _tmp31*_tmp46 + _tmp32*_tmp44 - _tmp37*_tmp39*theta_l_dot
    _out[..., 11] = _tmp31*_tmp44 + _tmp32*_tmp46 + _tmp37*_tmp39*theta_r_dot
    # Total ops: 171
    return _out


def _line_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = math.cos(phi)
    _tmp4 = 1/math.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = _tmp6*math.sin(phi)
    _tmp10 = A*theta_l_dot
    _tmp11 = A*theta_r_dot
    _tmp12 = B*theta_r_dot
    _tmp13 = B*theta_l_dot
    _tmp14 = (1/2)*_tmp3*_tmp4*r*(_tmp1*_tmp10 - _tmp1*_tmp11 + _tmp12 + _tmp13) - _tmp9*(_tmp1*_tmp12 - _tmp1*_tmp13 + _tmp10 + _tmp11)
    _tmp15 = r**2
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp16*m_c
    _tmp18 = 1/b**2
    _tmp19 = I_c*_tmp18
    _tmp20 = I_m*_tmp18
    _tmp21 = _tmp18*d**2
    _tmp22 = I_w + (1/2)*_tmp15*_tmp20 + _tmp15*m_w + _tmp16*_tmp19 + _tmp17*_tmp21 + _tmp17
    _tmp23 = _tmp16*(-_tmp19 - 2*_tmp20 - _tmp21*m_c + m_c)
    _tmp24 = theta_l_dot - theta_r_dot
    _tmp25 = (1/4)*_tmp18*d*m_c*r**3
    _Phi = [[_tmp7*(A + _tmp2) + _tmp9*(B - _tmp8), _tmp7*(A - _tmp2) + _tmp9*(B + _tmp8), ], [_tmp5, _tmp5, ], ]
    _drift = [-_tmp0*_tmp14*_tmp5*theta_l_dot + (1/2)*_tmp0*_tmp14*r*theta_r_dot, 0, ]
    _Mr = [[_tmp22, _tmp23, ], [_tmp23, _tmp22, ], ]
    _Vr = [-_tmp24*_tmp25*theta_l_dot, _tmp24*_tmp25*theta_r_dot, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def line_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (26)
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = np.cos(phi)
    _tmp4 = 1/np.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = _tmp6*np.sin(phi)
    _tmp10 = A*theta_l_dot
    _tmp11 = A*theta_r_dot
    _tmp12 = B*theta_r_dot
    _tmp13 = B*theta_l_dot
    _tmp14 = (1/2)*_tmp3*_tmp4*r*(_tmp1*_tmp10 - _tmp1*_tmp11 + _tmp12 + _tmp13) - _tmp9*(_tmp1*_tmp12 - _tmp1*_tmp13 + _tmp10 + _tmp11)
    _tmp15 = r**2
    _tmp16 = (1/4)*_tmp15
    _tmp17 = _tmp16*m_c
    _tmp18 = 1/b**2
    _tmp19 = I_c*_tmp18
    _tmp20 = I_m*_tmp18
    _tmp21 = _tmp18*d**2
    _tmp22 = I_w + (1/2)*_tmp15*_tmp20 + _tmp15*m_w + _tmp16*_tmp19 + _tmp17*_tmp21 + _tmp17
    _tmp23 = _tmp16*(-_tmp19 - 2*_tmp20 - _tmp21*m_c + m_c)
    _tmp24 = theta_l_dot - theta_r_dot
    _tmp25 = (1/4)*_tmp18*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp7*(A + _tmp2) + _tmp9*(B - _tmp8)
    _Phi[..., 0, 1] = _tmp7*(A - _tmp2) + _tmp9*(B + _tmp8)
    _Phi[..., 1, 0] = _tmp5
    _Phi[..., 1, 1] = _tmp5
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = -_tmp0*_tmp14*_tmp5*theta_l_dot + (1/2)*_tmp0*_tmp14*r*theta_r_dot
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp22
    _Mr[..., 0, 1] = _tmp23
    _Mr[..., 1, 0] = _tmp23
    _Mr[..., 1, 1] = _tmp22
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp24*_tmp25*theta_l_dot
    _Vr[..., 1] = _tmp24*_tmp25*theta_r_dot
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 90
    return _out


def _circle_modified_output_single(_q, _eta, _c, _p):
    """circle_modified_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = math.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/math.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    _out = [-R + math.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2), _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1, L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0), ]
    return _out


def circle_modified_output(q, eta, c, p):
    r"""Distance to a circle and modified speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = np.cos(phi)
    _tmp4 = L*_tmp3
    _tmp5 = x0 - xf
    _tmp6 = (1/2)*r
    _tmp7 = _tmp6*(theta_l_dot + theta_r_dot)
    _tmp8 = 1/np.sqrt(L**2 + 2*_tmp1*_tmp2 + 2*_tmp4*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp9 = theta_l_dot*y0
    _tmp10 = theta_r_dot*yf
    _tmp11 = 1/b
    _tmp12 = L*_tmp11
    _tmp13 = theta_r_dot*xf
    _tmp14 = theta_l_dot*xf
    _tmp15 = _tmp6*_tmp8
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = -R + np.sqrt((_tmp1 + _tmp2)**2 + (_tmp4 + _tmp5)**2)
    _out[..., 1] = _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp7*a1
    _out[..., 2] = L*_tmp7*_tmp8 + _tmp0*_tmp15*(-_tmp10 + _tmp12*_tmp13 - _tmp12*_tmp14 + _tmp12*theta_l_dot*x0 - _tmp12*theta_r_dot*x0 + _tmp9 - theta_l_dot*yf + theta_r_dot*y0) + _tmp15*_tmp3*(L*_tmp11*theta_l_dot*yf + L*_tmp11*theta_r_dot*y0 - _tmp10*_tmp12 - _tmp12*_tmp9 - _tmp13 - _tmp14 + theta_l_dot*x0 + theta_r_dot*x0)
    # Total ops: 95
    return _out


def _circle_modified_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/math.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    _tmp13 = a1*a2
    _out = [[_tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7, _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7, ], [_tmp5*(-_tmp13 + a1 + a2), _tmp5*(_tmp13 + a1 - a2), ], ]
    return _out


def circle_modified_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (circle_modified).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (14)
    _tmp0 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = 2*L
    _tmp3 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp5/np.sqrt(L**2 + _tmp0*_tmp1*_tmp2 + _tmp2*_tmp3*_tmp4 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2)
    _tmp7 = L*_tmp6
    _tmp8 = L/b
    _tmp9 = _tmp8*x0 - _tmp8*xf
    _tmp10 = _tmp4*_tmp6
    _tmp11 = _tmp8*y0 - _tmp8*yf
    _tmp12 = _tmp1*_tmp6
    _tmp13 = a1*a2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp0 + _tmp11) + _tmp7
    _out[..., 0, 1] = _tmp10*(_tmp3 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7
    _out[..., 1, 0] = _tmp5*(-_tmp13 + a1 + a2)
    _out[..., 1, 1] = _tmp5*(_tmp13 + a1 - a2)
    # Total ops: 61
    return _out


def _circle_modified_drift_single(_q, _eta, _c, _p):
    """circle_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = theta_l_dot + theta_r_dot
    _tmp2 = (1/2)*r
    _tmp3 = L*_tmp1*_tmp2
    _tmp4 = x0 - xf
    _tmp5 = math.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = y0 - yf
    _tmp8 = math.sin(phi)
    _tmp9 = L*_tmp8
    _tmp10 = L**2 + 2*_tmp4*_tmp6 + 2*_tmp7*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = _tmp11*(_tmp4*_tmp9 - _tmp6*_tmp7)
    _tmp13 = theta_l_dot*y0
    _tmp14 = theta_r_dot*yf
    _tmp15 = L*_tmp0
    _tmp16 = theta_r_dot*xf
    _tmp17 = theta_l_dot*xf
    _tmp18 = _tmp13 - _tmp14 + _tmp15*_tmp16 - _tmp15*_tmp17 + _tmp15*theta_l_dot*x0 - _tmp15*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp19 = 1/math.sqrt(_tmp10)
    _tmp20 = _tmp2*_tmp5
    _tmp21 = _tmp19*_tmp20
    _tmp22 = L*_tmp0*theta_l_dot*yf + L*_tmp0*theta_r_dot*y0 - _tmp13*_tmp15 - _tmp14*_tmp15 - _tmp16 - _tmp17 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp23 = _tmp2*_tmp8
    _tmp24 = _tmp19*_tmp23
    _tmp25 = _tmp18*_tmp23
    _tmp26 = _tmp20*_tmp22
    _tmp27 = _tmp0*_tmp2*(_tmp12*_tmp25 + _tmp12*_tmp26 + _tmp12*_tmp3 + _tmp18*_tmp21 - _tmp22*_tmp24)
    _tmp28 = _tmp1*_tmp19
    _tmp29 = _tmp11*(-_tmp4 - _tmp6)
    _tmp30 = _tmp15*theta_l_dot - _tmp15*theta_r_dot
    _tmp31 = _tmp11*(-_tmp7 - _tmp9)
    _tmp32 = _tmp20*(_tmp20*_tmp28 + _tmp24*_tmp30 + _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp29*_tmp3) + _tmp23*(-_tmp21*_tmp30 + _tmp23*_tmp28 + _tmp25*_tmp31 + _tmp26*_tmp31 + _tmp3*_tmp31)
    _out = [theta_l_dot*(-_tmp27 + _tmp32) + theta_r_dot*(_tmp27 + _tmp32), 0, ]
    return _out


def circle_modified_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (circle_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, _, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (33)
    _tmp0 = 1/b
    _tmp1 = theta_l_dot + theta_r_dot
    _tmp2 = (1/2)*r
    _tmp3 = L*_tmp1*_tmp2
    _tmp4 = x0 - xf
    _tmp5 = np.cos(phi)
    _tmp6 = L*_tmp5
    _tmp7 = y0 - yf
    _tmp8 = np.sin(phi)
    _tmp9 = L*_tmp8
    _tmp10 = L**2 + 2*_tmp4*_tmp6 + 2*_tmp7*_tmp9 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp11 = _tmp10**(-3/2)
    _tmp12 = _tmp11*(_tmp4*_tmp9 - _tmp6*_tmp7)
    _tmp13 = theta_l_dot*y0
    _tmp14 = theta_r_dot*yf
    _tmp15 = L*_tmp0
    _tmp16 = theta_r_dot*xf
    _tmp17 = theta_l_dot*xf
    _tmp18 = _tmp13 - _tmp14 + _tmp15*_tmp16 - _tmp15*_tmp17 + _tmp15*theta_l_dot*x0 - _tmp15*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp19 = 1/np.sqrt(_tmp10)
    _tmp20 = _tmp2*_tmp5
    _tmp21 = _tmp19*_tmp20
    _tmp22 = L*_tmp0*theta_l_dot*yf + L*_tmp0*theta_r_dot*y0 - _tmp13*_tmp15 - _tmp14*_tmp15 - _tmp16 - _tmp17 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp23 = _tmp2*_tmp8
    _tmp24 = _tmp19*_tmp23
    _tmp25 = _tmp18*_tmp23
    _tmp26 = _tmp20*_tmp22
    _tmp27 = _tmp0*_tmp2*(_tmp12*_tmp25 + _tmp12*_tmp26 + _tmp12*_tmp3 + _tmp18*_tmp21 - _tmp22*_tmp24)
    _tmp28 = _tmp1*_tmp19
    _tmp29 = _tmp11*(-_tmp4 - _tmp6)
    _tmp30 = _tmp15*theta_l_dot - _tmp15*theta_r_dot
    _tmp31 = _tmp11*(-_tmp7 - _tmp9)
    _tmp32 = _tmp20*(_tmp20*_tmp28 + _tmp24*_tmp30 + _tmp25*_tmp29 + _tmp26*_tmp29 + _tmp29*_tmp3) + _tmp23*(-_tmp21*_tmp30 + _tmp23*_tmp28 + _tmp25*_tmp31 + _tmp26*_tmp31 + _tmp3*_tmp31)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = theta_l_dot*(-_tmp27 + _tmp32) + theta_r_dot*(_tmp27 + _tmp32)
    # Total ops: 132
    return _out


def _circle_modified_det_decoupling_single(_q, _eta, _c, _p):
    """circle_modified_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 2*xf
    _tmp1 = 2*yf
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = a2*b
    _tmp7 = L*_tmp6
    _tmp8 = _tmp5*a1
    _tmp9 = _tmp3*a1
    _tmp10 = _tmp2*_tmp6
    _tmp11 = _tmp10*xf
    _tmp12 = _tmp4*_tmp6
    _tmp13 = _tmp12*yf
    _tmp14 = _tmp10*x0
    _tmp15 = _tmp12*y0
    _out = [(1/2)*r**2*(-_tmp11*a1 + _tmp11 - _tmp13*a1 + _tmp13 + _tmp14*a1 - _tmp14 + _tmp15*a1 - _tmp15 + _tmp7*a1 - _tmp7 - _tmp8*x0 + _tmp8*xf + _tmp9*y0 - _tmp9*yf)/(b*math.sqrt(L**2 - _tmp0*_tmp3 - _tmp0*x0 - _tmp1*_tmp5 - _tmp1*y0 + 2*_tmp3*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2)), ]
    return _out


def circle_modified_det_decoupling(q, eta, c, p):
    r"""Det Phi (circle_modified).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (16)
    _tmp0 = 2*xf
    _tmp1 = 2*yf
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = a2*b
    _tmp7 = L*_tmp6
    _tmp8 = _tmp5*a1
    _tmp9 = _tmp3*a1
    _tmp10 = _tmp2*_tmp6
    _tmp11 = _tmp10*xf
    _tmp12 = _tmp4*_tmp6
    _tmp13 = _tmp12*yf
    _tmp14 = _tmp10*x0
    _tmp15 = _tmp12*y0
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*r**2*(-_tmp11*a1 + _tmp11 - _tmp13*a1 + _tmp13 + _tmp14*a1 - _tmp14 + _tmp15*a1 - _tmp15 + _tmp7*a1 - _tmp7 - _tmp8*x0 + _tmp8*xf + _tmp9*y0 - _tmp9*yf)/(b*np.sqrt(L**2 - _tmp0*_tmp3 - _tmp0*x0 - _tmp1*_tmp5 - _tmp1*y0 + 2*_tmp3*x0 + 2*_tmp5*y0 + x0**2 + xf**2 + y0**2 + yf**2))
    # Total ops: 68
    return _out[..., 0]


def _circle_modified_det_factors_single(_q, _eta, _c, _p):
    """circle_modified_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = a2*b
    _tmp1 = L*_tmp0
    _tmp2 = math.sin(phi)
    _tmp3 = L*a1
    _tmp4 = _tmp2*_tmp3
    _tmp5 = math.cos(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp5
    _tmp8 = _tmp7*xf
    _tmp9 = _tmp0*_tmp2
    _tmp10 = _tmp9*yf
    _tmp11 = _tmp7*x0
    _tmp12 = _tmp9*y0
    _tmp13 = 2*xf
    _tmp14 = 2*yf
    _tmp15 = L*_tmp5
    _tmp16 = L*_tmp2
    _out = [r, _tmp1*a1 - _tmp1 - _tmp10*a1 + _tmp10 + _tmp11*a1 - _tmp11 + _tmp12*a1 - _tmp12 - _tmp4*x0 + _tmp4*xf + _tmp6*y0 - _tmp6*yf - _tmp8*a1 + _tmp8, b, L**2 - _tmp13*_tmp15 - _tmp13*x0 - _tmp14*_tmp16 - _tmp14*y0 + 2*_tmp15*x0 + 2*_tmp16*y0 + x0**2 + xf**2 + y0**2 + yf**2, ]
    return _out


def circle_modified_det_factors(q, eta, c, p):
    r"""Factors of det Phi (circle_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (17)
    _tmp0 = a2*b
    _tmp1 = L*_tmp0
    _tmp2 = np.sin(phi)
    _tmp3 = L*a1
    _tmp4 = _tmp2*_tmp3
    _tmp5 = np.cos(phi)
    _tmp6 = _tmp3*_tmp5
    _tmp7 = _tmp0*_tmp5
    _tmp8 = _tmp7*xf
    _tmp9 = _tmp0*_tmp2
    _tmp10 = _tmp9*yf
    _tmp11 = _tmp7*x0
    _tmp12 = _tmp9*y0
    _tmp13 = 2*xf
    _tmp14 = 2*yf
    _tmp15 = L*_tmp5
    _tmp16 = L*_tmp2
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = r
    _out[..., 1] = _tmp1*a1 - _tmp1 - _tmp10*a1 + _tmp10 + _tmp11*a1 - _tmp11 + _tmp12*a1 - _tmp12 - _tmp4*x0 + _tmp4*xf + _tmp6*y0 - _tmp6*yf - _tmp8*a1 + _tmp8
    _out[..., 2] = b
    _out[..., 3] = L**2 - _tmp13*_tmp15 - _tmp13*x0 - _tmp14*_tmp16 - _tmp14*y0 + 2*_tmp15*x0 + 2*_tmp16*y0 + x0**2 + xf**2 + y0**2 + yf**2
    # Total ops: 62
    return _out


def _circle_modified_det_factors_D_q_single(_q, _eta, _c, _p):
    """circle_modified_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    xf, yf, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*a1
    _tmp2 = _tmp0*_tmp1
    _tmp3 = math.cos(phi)
    _tmp4 = a2*b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _tmp8 = _tmp7*a1
    _tmp9 = (1/2)*r/b
    _tmp10 = _tmp9*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp2*y0 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf - _tmp5*a1*yf - _tmp5*y0 - _tmp6*x0 - _tmp7*xf - _tmp8*x0)
    _tmp11 = 2*x0
    _tmp12 = 2*L
    _tmp13 = 2*yf
    _tmp14 = _tmp9*(-L*_tmp0*_tmp11 + 2*L*_tmp0*xf - L*_tmp13*_tmp3 + 2*L*_tmp3*y0)
    _out = [[0, 0, 0, 0, ], [-_tmp2 + _tmp3*a1*a2*b - _tmp5, _tmp6 - _tmp7 + _tmp8, _tmp10, -_tmp10, ], [0, 0, 0, 0, ], [_tmp11 + _tmp12*_tmp3 - 2*xf, _tmp0*_tmp12 - _tmp13 + 2*y0, _tmp14, -_tmp14, ], ]
    return _out


def circle_modified_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (circle_modified) with respect to q.

    Returns shape (..., 4, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    xf, yf, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (15)
    _tmp0 = np.sin(phi)
    _tmp1 = L*a1
    _tmp2 = _tmp0*_tmp1
    _tmp3 = np.cos(phi)
    _tmp4 = a2*b
    _tmp5 = _tmp3*_tmp4
    _tmp6 = _tmp1*_tmp3
    _tmp7 = _tmp0*_tmp4
    _tmp8 = _tmp7*a1
    _tmp9 = (1/2)*r/b
    _tmp10 = _tmp9*(L*_tmp0*a1*yf + L*_tmp3*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 - _tmp2*y0 + _tmp3*a1*a2*b*y0 + _tmp3*a2*b*yf - _tmp5*a1*yf - _tmp5*y0 - _tmp6*x0 - _tmp7*xf - _tmp8*x0)
    _tmp11 = 2*x0
    _tmp12 = 2*L
    _tmp13 = 2*yf
    _tmp14 = _tmp9*(-L*_tmp0*_tmp11 + 2*L*_tmp0*xf - L*_tmp13*_tmp3 + 2*L*_tmp3*y0)
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 1, 0] = -_tmp2 + _tmp3*a1*a2*b - _tmp5
    _out[..., 1, 1] = _tmp6 - _tmp7 + _tmp8
    _out[..., 1, 2] = _tmp10
    _out[..., 1, 3] = -_tmp10
    _out[..., 3, 0] = _tmp11 + _tmp12*_tmp3 - 2*xf
    _out[..., 3, 1] = _tmp0*_tmp12 - _tmp13 + 2*y0
    _out[..., 3, 2] = _tmp14
    _out[..., 3, 3] = -_tmp14
    # Total ops: 84
    return _out


def _circle_modified_terms_single(_q, _eta, _c, _p):
    """circle_modified_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = math.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = (1/2)*r
    _tmp9 = _tmp8*(theta_l_dot + theta_r_dot)
    _tmp10 = 2*_tmp5
    _tmp11 = 2*_tmp1
    _tmp12 = 2*xf
    _tmp13 = 2*yf
    _tmp14 = L**2 - _tmp12*x0 - _tmp13*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp15 = _tmp10*_tmp6 + _tmp11*_tmp2 + _tmp14
    _tmp16 = 1/math.sqrt(_tmp15)
    _tmp17 = L*_tmp16
    _tmp18 = theta_l_dot*y0
    _tmp19 = theta_r_dot*yf
    _tmp20 = 1/b
    _tmp21 = L*_tmp20
    _tmp22 = theta_r_dot*xf
    _tmp23 = theta_l_dot*xf
    _tmp24 = _tmp18 - _tmp19 + _tmp21*_tmp22 - _tmp21*_tmp23 + _tmp21*theta_l_dot*x0 - _tmp21*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp25 = _tmp0*_tmp8
    _tmp26 = _tmp16*_tmp25
    _tmp27 = L*_tmp20*theta_l_dot*yf + L*_tmp20*theta_r_dot*y0 - _tmp18*_tmp21 - _tmp19*_tmp21 - _tmp22 - _tmp23 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp28 = _tmp4*_tmp8
    _tmp29 = _tmp16*_tmp28
    _tmp30 = _tmp17*_tmp8
    _tmp31 = _tmp21*x0 - _tmp21*xf
    _tmp32 = _tmp21*y0 - _tmp21*yf
    _tmp33 = a1*a2
    _tmp34 = L*_tmp9
    _tmp35 = _tmp15**(-3/2)
    _tmp36 = _tmp35*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp37 = _tmp24*_tmp25
    _tmp38 = _tmp27*_tmp28
    _tmp39 = _tmp20*_tmp8
    _tmp40 = _tmp39*(_tmp24*_tmp29 - _tmp26*_tmp27 + _tmp34*_tmp36 + _tmp36*_tmp37 + _tmp36*_tmp38)
    _tmp41 = _tmp16*_tmp9
    _tmp42 = -_tmp35*_tmp7
    _tmp43 = _tmp21*theta_l_dot - _tmp21*theta_r_dot
    _tmp44 = -_tmp3*_tmp35
    _tmp45 = _tmp25*(_tmp0*_tmp41 - _tmp29*_tmp43 + _tmp34*_tmp44 + _tmp37*_tmp44 + _tmp38*_tmp44) + _tmp28*(_tmp26*_tmp43 + _tmp34*_tmp42 + _tmp37*_tmp42 + _tmp38*_tmp42 + _tmp4*_tmp41)
    _tmp46 = a2*b
    _tmp47 = _tmp33*b
    _tmp48 = _tmp1*a1
    _tmp49 = _tmp5*a1
    _tmp50 = _tmp4*_tmp46
    _tmp51 = _tmp0*_tmp46
    _tmp52 = _tmp4*_tmp47
    _tmp53 = _tmp0*_tmp47
    _tmp54 = 2*x0
    _tmp55 = 2*y0
    _tmp56 = _tmp39*(L*_tmp0*a1*yf + L*_tmp4*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 + _tmp4*a1*a2*b*y0 + _tmp4*a2*b*yf - _tmp48*y0 - _tmp49*x0 - _tmp50*y0 - _tmp51*xf - _tmp52*yf - _tmp53*x0)
    _tmp57 = _tmp39*(2*L*_tmp0*xf + 2*L*_tmp4*y0 - _tmp1*_tmp54 - _tmp13*_tmp5)
    _out = [-R + math.sqrt(_tmp3**2 + _tmp7**2), _tmp8*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp9*a1, _tmp17*_tmp9 + _tmp24*_tmp26 + _tmp27*_tmp29, _tmp26*(-_tmp31 + y0 - yf) + _tmp29*(_tmp32 + _tmp6) + _tmp30, _tmp26*(_tmp2 + _tmp31) + _tmp29*(-_tmp32 + x0 - xf) + _tmp30, _tmp8*(-_tmp33 + a1 + a2), _tmp8*(_tmp33 + a1 - a2), theta_l_dot*(-_tmp40 + _tmp45) + theta_r_dot*(_tmp40 + _tmp45), 0, r, -L*_tmp46 + L*_tmp47 - _tmp48*x0 + _tmp48*xf + _tmp49*y0 - _tmp49*yf - _tmp50*x0 + _tmp50*xf - _tmp51*y0 + _tmp51*yf + _tmp52*x0 - _tmp52*xf + _tmp53*y0 - _tmp53*yf, b, -_tmp1*_tmp13 + _tmp1*_tmp55 - _tmp12*_tmp5 + _tmp14 + _tmp5*_tmp54, 0, 0, 0, 0, _tmp4*a1*a2*b - _tmp48 - _tmp50, _tmp49 - _tmp51 + _tmp53, _tmp56, -_tmp56, 0, 0, 0, 0, _tmp10 - _tmp12 + _tmp54, _tmp11 - _tmp13 + _tmp55, _tmp57, -_tmp57, ]
    return _out


def circle_modified_terms(q, eta, c, p):
    r"""What a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (circle_modified; blocks output, decoupling, drift, det_factors, det_factors_D_q).

    Returns shape (..., 29).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (58)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = np.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = (1/2)*r
    _tmp9 = _tmp8*(theta_l_dot + theta_r_dot)
    _tmp10 = 2*_tmp5
    _tmp11 = 2*_tmp1
    _tmp12 = 2*xf
    _tmp13 = 2*yf
    _tmp14 = L**2 - _tmp12*x0 - _tmp13*y0 + x0**2 + xf**2 + y0**2 + yf**2
    _tmp15 = _tmp10*_tmp6 + _tmp11*_tmp2 + _tmp14
    _tmp16 = 1/np.sqrt(_tmp15)
    _tmp17 = L*_tmp16
    _tmp18 = theta_l_dot*y0
    _tmp19 = theta_r_dot*yf
    _tmp20 = 1/b
    _tmp21 = L*_tmp20
    _tmp22 = theta_r_dot*xf
    _tmp23 = theta_l_dot*xf
    _tmp24 = _tmp18 - _tmp19 + _tmp21*_tmp22 - _tmp21*_tmp23 + _tmp21*theta_l_dot*x0 - _tmp21*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp25 = _tmp0*_tmp8
    _tmp26 = _tmp16*_tmp25
    _tmp27 = L*_tmp20*theta_l_dot*yf + L*_tmp20*theta_r_dot*y0 - _tmp18*_tmp21 - _tmp19*_tmp21 - _tmp22 - _tmp23 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp28 = _tmp4*_tmp8
    _tmp29 = _tmp16*_tmp28
    _tmp30 = _tmp17*_tmp8
    _tmp31 = _tmp21*x0 - _tmp21*xf
    _tmp32 = _tmp21*y0 - _tmp21*yf
    _tmp33 = a1*a2
    _tmp34 = L*_tmp9
    _tmp35 = _tmp15**(-3/2)
    _tmp36 = _tmp35*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp37 = _tmp24*_tmp25
    _tmp38 = _tmp27*_tmp28
    _tmp39 = _tmp20*_tmp8
    _tmp40 = _tmp39*(_tmp24*_tmp29 - _tmp26*_tmp27 + _tmp34*_tmp36 + _tmp36*_tmp37 + _tmp36*_tmp38)
    _tmp41 = _tmp16*_tmp9
    _tmp42 = -_tmp35*_tmp7
    _tmp43 = _tmp21*theta_l_dot - _tmp21*theta_r_dot
    _tmp44 = -_tmp3*_tmp35
    _tmp45 = _tmp25*(_tmp0*_tmp41 - _tmp29*_tmp43 + _tmp34*_tmp44 + _tmp37*_tmp44 + _tmp38*_tmp44) + _tmp28*(_tmp26*_tmp43 + _tmp34*_tmp42 + _tmp37*_tmp42 + _tmp38*_tmp42 + _tmp4*_tmp41)
    _tmp46 = a2*b
    _tmp47 = _tmp33*b
    _tmp48 = _tmp1*a1
    _tmp49 = _tmp5*a1
    _tmp50 = _tmp4*_tmp46
    _tmp51 = _tmp0*_tmp46
    _tmp52 = _tmp4*_tmp47
    _tmp53 = _tmp0*_tmp47
    _tmp54 = 2*x0
    _tmp55 = 2*y0
    _tmp56 = _tmp39*(L*_tmp0*a1*yf + L*_tmp4*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 + _tmp4*a1*a2*b*y0 + _tmp4*a2*b*yf - _tmp48*y0 - _tmp49*x0 - _tmp50*y0 - _tmp51*xf - _tmp52*yf - _tmp53*x0)
    _tmp57 = _tmp39*(2*L*_tmp0*xf + 2*L*_tmp4*y0 - _tmp1*_tmp54 - _tmp13*_tmp5)
    # Outputs
    _out = np.zeros(_batch + (29,))
    _out[..., 0] = -R + np.sqrt(_tmp3**2 + _tmp7**2)
    _out[..., 1] = _tmp8*a2*(1 - a1)*(-theta_l_dot + theta_r_dot) + _tmp9*a1
    _out[..., 2] = _tmp17*_tmp9 + _tmp24*_tmp26 + _tmp27*_tmp29
    _out[..., 3] = _tmp26*(-_tmp31 + y0 - yf) + _tmp29*(_tmp32 + _tmp6) + _tmp30
    _out[..., 4] = _tmp26*(_tmp2 + _tmp31) + _tmp29*(-_tmp32 + x0 - xf) + _tmp30
    _out[..., 5] = _tmp8*(-_tmp33 + a1 + a2)
    _out[..., 6] = _tmp8*(_tmp33 + a1 - a2)
    _out[..., 7] = theta_l_dot*(-_tmp40 + _tmp45) + theta_r_dot*(_tmp40 + _tmp45)
    _out[..., 9] = r
    _out[..., 10] = -L*_tmp46 + L*_tmp47 - _tmp48*x0 + _tmp48*xf + _tmp49*y0 - _tmp49*yf - _tmp50*x0 + _tmp50*xf - _tmp51*y0 + _tmp51*yf + _tmp52*x0 - _tmp52*xf + _tmp53*y0 - _tmp53*yf
    _out[..., 11] = b
    _out[..., 12] = -_tmp1*_tmp13 + _tmp1*_tmp55 - _tmp12*_tmp5 + _tmp14 + _tmp5*_tmp54
    _out[..., 17] = _tmp4*a1*a2*b - _tmp48 - _tmp50
    _out[..., 18] = _tmp49 - _tmp51 + _tmp53
    _out[..., 19] = _tmp56
    _out[..., 20] = -_tmp56
    _out[..., 25] = _tmp10 - _tmp12 + _tmp54
    _out[..., 26] = _tmp11 - _tmp13 + _tmp55
    _out[..., 27] = _tmp57
    _out[..., 28] = -_tmp57
    # Total ops: 287
    return _out


def _circle_modified_law_single(_q, _eta, _c, _g, _p):
    """circle_modified_law for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, R, a1, a2, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = math.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = -R + math.sqrt(_tmp3**2 + _tmp7**2)
    _tmp9 = (1/2)*r
    _tmp10 = _tmp9*(theta_l_dot + theta_r_dot)
    _tmp11 = theta_l_dot - theta_r_dot
    _tmp12 = -_tmp11
    _tmp13 = _tmp10*a1 + _tmp12*_tmp9*a2*(1 - a1)
    _tmp14 = L**2 + 2*_tmp1*_tmp2 + 2*_tmp5*_tmp6 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp15 = 1/math.sqrt(_tmp14)
    _tmp16 = L*_tmp15
    _tmp17 = theta_l_dot*y0
    _tmp18 = theta_r_dot*yf
    _tmp19 = 1/b
    _tmp20 = L*_tmp19
    _tmp21 = theta_r_dot*xf
    _tmp22 = theta_l_dot*xf
    _tmp23 = _tmp17 - _tmp18 + _tmp20*_tmp21 - _tmp20*_tmp22 + _tmp20*theta_l_dot*x0 - _tmp20*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp24 = _tmp0*_tmp9
    _tmp25 = _tmp15*_tmp24
    _tmp26 = L*_tmp19*theta_l_dot*yf + L*_tmp19*theta_r_dot*y0 - _tmp17*_tmp20 - _tmp18*_tmp20 - _tmp21 - _tmp22 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp27 = _tmp4*_tmp9
    _tmp28 = _tmp15*_tmp27
    _tmp29 = _tmp10*_tmp16 + _tmp23*_tmp25 + _tmp26*_tmp28
    _tmp30 = _tmp29*k1 + _tmp8*k2
    _tmp31 = k3*(_tmp13 - y2d)
    _tmp32 = _tmp20*y0 - _tmp20*yf
    _tmp33 = _tmp32 - x0 + xf
    _tmp34 = _tmp16*_tmp9
    _tmp35 = _tmp20*x0 - _tmp20*xf
    _tmp36 = _tmp25*(_tmp2 + _tmp35) + _tmp34
    _tmp37 = -_tmp28*_tmp33 + _tmp36
    _tmp38 = a1*a2
    _tmp39 = -_tmp38 + a1 + a2
    _tmp40 = _tmp39*_tmp9
    _tmp41 = _tmp38 + a1 - a2
    _tmp42 = _tmp35 - y0 + yf
    _tmp43 = _tmp28*(_tmp32 + _tmp6) + _tmp34
    _tmp44 = -_tmp25*_tmp42 + _tmp43
    _tmp45 = -_tmp37*_tmp40 + (1/2)*_tmp41*_tmp44*r
    _tmp46 = 1/_tmp45
    _tmp47 = L*_tmp10
    _tmp48 = _tmp14**(-3/2)
    _tmp49 = _tmp48*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp50 = _tmp23*_tmp24
    _tmp51 = _tmp26*_tmp27
    _tmp52 = _tmp19*_tmp9*(_tmp23*_tmp28 - _tmp25*_tmp26 + _tmp47*_tmp49 + _tmp49*_tmp50 + _tmp49*_tmp51)
    _tmp53 = _tmp10*_tmp15
    _tmp54 = -_tmp48*_tmp7
    _tmp55 = _tmp20*theta_l_dot - _tmp20*theta_r_dot
    _tmp56 = -_tmp3*_tmp48
    _tmp57 = _tmp24*(_tmp0*_tmp53 - _tmp28*_tmp55 + _tmp47*_tmp56 + _tmp50*_tmp56 + _tmp51*_tmp56) + _tmp27*(_tmp25*_tmp55 + _tmp4*_tmp53 + _tmp47*_tmp54 + _tmp50*_tmp54 + _tmp51*_tmp54)
    _tmp58 = -_tmp30 - theta_l_dot*(-_tmp52 + _tmp57) - theta_r_dot*(_tmp52 + _tmp57)
    _tmp59 = _tmp41*_tmp9
    _tmp60 = _tmp46*(_tmp31*_tmp37 + _tmp58*_tmp59)
    _tmp61 = _tmp46*(-_tmp31*_tmp44 - _tmp40*_tmp58)
    _tmp62 = r**2
    _tmp63 = (1/4)*_tmp62
    _tmp64 = a2*b
    _tmp65 = _tmp38*b
    _tmp66 = _tmp1*a1
    _tmp67 = _tmp5*a1
    _tmp68 = _tmp4*_tmp64
    _tmp69 = _tmp0*_tmp64
    _tmp70 = _tmp4*_tmp65
    _tmp71 = _tmp0*_tmp65
    _tmp72 = -L*_tmp64 + L*_tmp65 - _tmp66*x0 + _tmp66*xf + _tmp67*y0 - _tmp67*yf - _tmp68*x0 + _tmp68*xf - _tmp69*y0 + _tmp69*yf + _tmp70*x0 - _tmp70*xf + _tmp71*y0 - _tmp71*yf
    _tmp73 = 1/b**2
    _tmp74 = (1/4)*_tmp73*d*m_c*r**3
    _tmp75 = I_c*_tmp73
    _tmp76 = I_m*_tmp73
    _tmp77 = _tmp73*d**2
    _tmp78 = _tmp63*(-_tmp75 - 2*_tmp76 - _tmp77*m_c + m_c)
    _tmp79 = _tmp63*m_c
    _tmp80 = I_w + (1/2)*_tmp62*_tmp76 + _tmp62*m_w + _tmp63*_tmp75 + _tmp77*_tmp79 + _tmp79
    _out = [_tmp8, _tmp13, _tmp29, -_tmp30, -_tmp31, _tmp60, _tmp61, _tmp45, (1/2)*(_tmp37**2 + _tmp39**2*_tmp63 + _tmp41**2*_tmp63 + _tmp44**2 + math.sqrt(((_tmp37 - _tmp40)**2 + (_tmp44 + _tmp59)**2)*((_tmp37 + _tmp40)**2 + (_tmp44 - _tmp59)**2)))/abs(_tmp40*(_tmp28*_tmp33 - _tmp36) - _tmp59*(_tmp25*_tmp42 - _tmp43)), abs(_tmp72)/math.sqrt(_tmp72**2 + (L*_tmp0*a1*yf + L*_tmp4*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 + _tmp4*a1*a2*b*y0 + _tmp4*a2*b*yf - _tmp66*y0 - _tmp67*x0 - _tmp68*y0 - _tmp69*xf - _tmp70*yf - _tmp71*x0)**2), _tmp12*_tmp74*theta_l_dot + _tmp60*_tmp80 + _tmp61*_tmp78, _tmp11*_tmp74*theta_r_dot + _tmp60*_tmp78 + _tmp61*_tmp80, ]
    return _out


def circle_modified_law(q, eta, c, g, p):
    r"""Path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _g = np.asarray(g, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _g, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, R, a1, a2, = _split(_c)
    k1, k2, k3, y2d, = _split(_g)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (81)
    _tmp0 = np.sin(phi)
    _tmp1 = L*_tmp0
    _tmp2 = y0 - yf
    _tmp3 = _tmp1 + _tmp2
    _tmp4 = np.cos(phi)
    _tmp5 = L*_tmp4
    _tmp6 = x0 - xf
    _tmp7 = _tmp5 + _tmp6
    _tmp8 = -R + np.sqrt(_tmp3**2 + _tmp7**2)
    _tmp9 = (1/2)*r
    _tmp10 = _tmp9*(theta_l_dot + theta_r_dot)
    _tmp11 = theta_l_dot - theta_r_dot
    _tmp12 = -_tmp11
    _tmp13 = _tmp10*a1 + _tmp12*_tmp9*a2*(1 - a1)
    _tmp14 = L**2 + 2*_tmp1*_tmp2 + 2*_tmp5*_tmp6 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp15 = 1/np.sqrt(_tmp14)
    _tmp16 = L*_tmp15
    _tmp17 = theta_l_dot*y0
    _tmp18 = theta_r_dot*yf
    _tmp19 = 1/b
    _tmp20 = L*_tmp19
    _tmp21 = theta_r_dot*xf
    _tmp22 = theta_l_dot*xf
    _tmp23 = _tmp17 - _tmp18 + _tmp20*_tmp21 - _tmp20*_tmp22 + _tmp20*theta_l_dot*x0 - _tmp20*theta_r_dot*x0 - theta_l_dot*yf + theta_r_dot*y0
    _tmp24 = _tmp0*_tmp9
    _tmp25 = _tmp15*_tmp24
    _tmp26 = L*_tmp19*theta_l_dot*yf + L*_tmp19*theta_r_dot*y0 - _tmp17*_tmp20 - _tmp18*_tmp20 - _tmp21 - _tmp22 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp27 = _tmp4*_tmp9
    _tmp28 = _tmp15*_tmp27
    _tmp29 = _tmp10*_tmp16 + _tmp23*_tmp25 + _tmp26*_tmp28
    _tmp30 = _tmp29*k1 + _tmp8*k2
    _tmp31 = k3*(_tmp13 - y2d)
    _tmp32 = _tmp20*y0 - _tmp20*yf
    _tmp33 = _tmp32 - x0 + xf
    _tmp34 = _tmp16*_tmp9
    _tmp35 = _tmp20*x0 - _tmp20*xf
    _tmp36 = _tmp25*(_tmp2 + _tmp35) + _tmp34
    _tmp37 = -_tmp28*_tmp33 + _tmp36
    _tmp38 = a1*a2
    _tmp39 = -_tmp38 + a1 + a2
    _tmp40 = _tmp39*_tmp9
    _tmp41 = _tmp38 + a1 - a2
    _tmp42 = _tmp35 - y0 + yf
    _tmp43 = _tmp28*(_tmp32 + _tmp6) + _tmp34
    _tmp44 = -_tmp25*_tmp42 + _tmp43
    _tmp45 = -_tmp37*_tmp40 + (1/2)*_tmp41*_tmp44*r
    _tmp46 = 1/_tmp45
    _tmp47 = L*_tmp10
    _tmp48 = _tmp14**(-3/2)
    _tmp49 = _tmp48*(_tmp1*_tmp6 - _tmp2*_tmp5)
    _tmp50 = _tmp23*_tmp24
    _tmp51 = _tmp26*_tmp27
    _tmp52 = _tmp19*_tmp9*(_tmp23*_tmp28 - _tmp25*_tmp26 + _tmp47*_tmp49 + _tmp49*_tmp50 + _tmp49*_tmp51)
    _tmp53 = _tmp10*_tmp15
    _tmp54 = -_tmp48*_tmp7
    _tmp55 = _tmp20*theta_l_dot - _tmp20*theta_r_dot
    _tmp56 = -_tmp3*_tmp48
    _tmp57 = _tmp24*(_tmp0*_tmp53 - _tmp28*_tmp55 + _tmp47*_tmp56 + _tmp50*_tmp56 + _tmp51*_tmp56) + _tmp27*(_tmp25*_tmp55 + _tmp4*_tmp53 + _tmp47*_tmp54 + _tmp50*_tmp54 + _tmp51*_tmp54)
    _tmp58 = -_tmp30 - theta_l_dot*(-_tmp52 + _tmp57) - theta_r_dot*(_tmp52 + _tmp57)
    _tmp59 = _tmp41*_tmp9
    _tmp60 = _tmp46*(_tmp31*_tmp37 + _tmp58*_tmp59)
    _tmp61 = _tmp46*(-_tmp31*_tmp44 - _tmp40*_tmp58)
    _tmp62 = r**2
    _tmp63 = (1/4)*_tmp62
    _tmp64 = a2*b
    _tmp65 = _tmp38*b
    _tmp66 = _tmp1*a1
    _tmp67 = _tmp5*a1
    _tmp68 = _tmp4*_tmp64
    _tmp69 = _tmp0*_tmp64
    _tmp70 = _tmp4*_tmp65
    _tmp71 = _tmp0*_tmp65
    _tmp72 = -L*_tmp64 + L*_tmp65 - _tmp66*x0 + _tmp66*xf + _tmp67*y0 - _tmp67*yf - _tmp68*x0 + _tmp68*xf - _tmp69*y0 + _tmp69*yf + _tmp70*x0 - _tmp70*xf + _tmp71*y0 - _tmp71*yf
    _tmp73 = 1/b**2
    _tmp74 = (1/4)*_tmp73*d*m_c*r**3
    _tmp75 = I_c*_tmp73
    _tmp76 = I_m*_tmp73
    _tmp77 = _tmp73*d**2
    _tmp78 = _tmp63*(-_tmp75 - 2*_tmp76 - _tmp77*m_c + m_c)
    _tmp79 = _tmp63*m_c
    _tmp80 = I_w + (1/2)*_tmp62*_tmp76 + _tmp62*m_w + _tmp63*_tmp75 + _tmp77*_tmp79 + _tmp79
    # Outputs
    _out = np.zeros(_batch + (12,))
    _out[..., 0] = _tmp8
    _out[..., 1] = _tmp13
    _out[..., 2] = _tmp29
    _out[..., 3] = -_tmp30
    _out[..., 4] = -_tmp31
    _out[..., 5] = _tmp60
    _out[..., 6] = _tmp61
    _out[..., 7] = _tmp45
    _out[..., 8] = (1/2)*(_tmp37**2 + _tmp39**2*_tmp63 + _tmp41**2*_tmp63 + _tmp44**2 + np.sqrt(((_tmp37 - _tmp40)**2 + (_tmp44 + _tmp59)**2)*((_tmp37 + _tmp40)**2 + (_tmp44 - _tmp59)**2)))/abs(_tmp40*(_tmp28*_tmp33 - _tmp36) - _tmp59*(_tmp25*_tmp42 - _tmp43))
    _out[..., 9] = abs(_tmp72)/np.sqrt(_tmp72**2 + (L*_tmp0*a1*yf + L*_tmp4*a1*xf + _tmp0*a1*a2*b*xf + _tmp0*a2*b*x0 + _tmp4*a1*a2*b*y0 + _tmp4*a2*b*yf - _tmp66*y0 - _tmp67*x0 - _tmp68*y0 - _tmp69*xf - _tmp70*yf - _tmp71*x0)**2)
    _out[..., 10] = _tmp12*_tmp74*theta_l_dot + _tmp60*_tmp80 + _tmp61*_tmp78
    _out[..., 11] = _tmp11*_tmp74*theta_r_dot + _tmp60*_tmp78 + _tmp61*_tmp80
    # Total ops: 358
    return _out


def _circle_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """circle_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    xf, yf, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = x0 - xf
    _tmp1 = math.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = y0 - yf
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = L**2 + 2*_tmp0*_tmp2 + 2*_tmp3*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp7 = (1/2)*r
    _tmp8 = _tmp7/math.sqrt(_tmp6)
    _tmp9 = L*_tmp8
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = _tmp11*x0 - _tmp11*xf
    _tmp13 = _tmp4*_tmp8
    _tmp14 = _tmp11*y0 - _tmp11*yf
    _tmp15 = _tmp1*_tmp8
    _tmp16 = a1*a2
    _tmp17 = theta_l_dot + theta_r_dot
    _tmp18 = L*_tmp17*_tmp7
    _tmp19 = _tmp6**(-3/2)
    _tmp20 = _tmp19*(_tmp0*_tmp5 - _tmp2*_tmp3)
    _tmp21 = theta_l_dot*y0
    _tmp22 = theta_r_dot*yf
    _tmp23 = theta_r_dot*xf
    _tmp24 = theta_l_dot*xf
    _tmp25 = _tmp11*_tmp23 - _tmp11*_tmp24 + _tmp11*theta_l_dot*x0 - _tmp11*theta_r_dot*x0 + _tmp21 - _tmp22 - theta_l_dot*yf + theta_r_dot*y0
    _tmp26 = L*_tmp10*theta_l_dot*yf + L*_tmp10*theta_r_dot*y0 - _tmp11*_tmp21 - _tmp11*_tmp22 - _tmp23 - _tmp24 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp27 = _tmp4*_tmp7
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp1*_tmp7
    _tmp30 = _tmp26*_tmp29
    _tmp31 = _tmp10*_tmp7*(-_tmp13*_tmp26 + _tmp15*_tmp25 + _tmp18*_tmp20 + _tmp20*_tmp28 + _tmp20*_tmp30)
    _tmp32 = _tmp19*(-_tmp0 - _tmp2)
    _tmp33 = _tmp11*theta_l_dot - _tmp11*theta_r_dot
    _tmp34 = _tmp19*(-_tmp3 - _tmp5)
    _tmp35 = _tmp27*(_tmp13*_tmp17 - _tmp15*_tmp33 + _tmp18*_tmp34 + _tmp28*_tmp34 + _tmp30*_tmp34) + _tmp29*(_tmp13*_tmp33 + _tmp15*_tmp17 + _tmp18*_tmp32 + _tmp28*_tmp32 + _tmp30*_tmp32)
    _tmp36 = r**2
    _tmp37 = (1/4)*_tmp36
    _tmp38 = _tmp37*m_c
    _tmp39 = 1/b**2
    _tmp40 = I_c*_tmp39
    _tmp41 = I_m*_tmp39
    _tmp42 = _tmp39*d**2
    _tmp43 = I_w + (1/2)*_tmp36*_tmp41 + _tmp36*m_w + _tmp37*_tmp40 + _tmp38*_tmp42 + _tmp38
    _tmp44 = _tmp37*(-_tmp40 - 2*_tmp41 - _tmp42*m_c + m_c)
    _tmp45 = theta_l_dot - theta_r_dot
    _tmp46 = (1/4)*_tmp39*d*m_c*r**3
    _Phi = [[_tmp13*(-_tmp12 + y0 - yf) + _tmp15*(_tmp0 + _tmp14) + _tmp9, _tmp13*(_tmp12 + _tmp3) + _tmp15*(-_tmp14 + x0 - xf) + _tmp9, ], [_tmp7*(-_tmp16 + a1 + a2), _tmp7*(_tmp16 + a1 - a2), ], ]
    _drift = [theta_l_dot*(-_tmp31 + _tmp35) + theta_r_dot*(_tmp31 + _tmp35), 0, ]
    _Mr = [[_tmp43, _tmp44, ], [_tmp44, _tmp43, ], ]
    _Vr = [-_tmp45*_tmp46*theta_l_dot, _tmp45*_tmp46*theta_r_dot, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def circle_modified_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _circle_modified_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    xf, yf, _, a1, a2, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (47)
    _tmp0 = x0 - xf
    _tmp1 = np.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = y0 - yf
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = L**2 + 2*_tmp0*_tmp2 + 2*_tmp3*_tmp5 + x0**2 - 2*x0*xf + xf**2 + y0**2 - 2*y0*yf + yf**2
    _tmp7 = (1/2)*r
    _tmp8 = _tmp7/np.sqrt(_tmp6)
    _tmp9 = L*_tmp8
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = _tmp11*x0 - _tmp11*xf
    _tmp13 = _tmp4*_tmp8
    _tmp14 = _tmp11*y0 - _tmp11*yf
    _tmp15 = _tmp1*_tmp8
    _tmp16 = a1*a2
    _tmp17 = theta_l_dot + theta_r_dot
    _tmp18 = L*_tmp17*_tmp7
    _tmp19 = _tmp6**(-3/2)
    _tmp20 = _tmp19*(_tmp0*_tmp5 - _tmp2*_tmp3)
    _tmp21 = theta_l_dot*y0
    _tmp22 = theta_r_dot*yf
    _tmp23 = theta_r_dot*xf
    _tmp24 = theta_l_dot*xf
    _tmp25 = _tmp11*_tmp23 - _tmp11*_tmp24 + _tmp11*theta_l_dot*x0 - _tmp11*theta_r_dot*x0 + _tmp21 - _tmp22 - theta_l_dot*yf + theta_r_dot*y0
    _tmp26 = L*_tmp10*theta_l_dot*yf + L*_tmp10*theta_r_dot*y0 - _tmp11*_tmp21 - _tmp11*_tmp22 - _tmp23 - _tmp24 + theta_l_dot*x0 + theta_r_dot*x0
    _tmp27 = _tmp4*_tmp7
    _tmp28 = _tmp25*_tmp27
    _tmp29 = _tmp1*_tmp7
    _tmp30 = _tmp26*_tmp29
    _tmp31 = _tmp10*_tmp7*(-_tmp13*_tmp26 + _tmp15*_tmp25 + _tmp18*_tmp20 + _tmp20*_tmp28 + _tmp20*_tmp30)
    _tmp32 = _tmp19*(-_tmp0 - _tmp2)
    _tmp33 = _tmp11*theta_l_dot - _tmp11*theta_r_dot
    _tmp34 = _tmp19*(-_tmp3 - _tmp5)
    _tmp35 = _tmp27*(_tmp13*_tmp17 - _tmp15*_tmp33 + _tmp18*_tmp34 + _tmp28*_tmp34 + _tmp30*_tmp34) + _tmp29*(_tmp13*_tmp33 + _tmp15*_tmp17 + _tmp18*_tmp32 + _tmp28*_tmp32 + _tmp30*_tmp32)
    _tmp36 = r**2
    _tmp37 = (1/4)*_tmp36
    _tmp38 = _tmp37*m_c
    _tmp39 = 1/b**2
    _tmp40 = I_c*_tmp39
    _tmp41 = I_m*_tmp39
    _tmp42 = _tmp39*d**2
    _tmp43 = I_w + (1/2)*_tmp36*_tmp41 + _tmp36*m_w + _tmp37*_tmp40 + _tmp38*_tmp42 + _tmp38
    _tmp44 = _tmp37*(-_tmp40 - 2*_tmp41 - _tmp42*m_c + m_c)
    _tmp45 = theta_l_dot - theta_r_dot
    _tmp46 = (1/4)*_tmp39*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp13*(-_tmp12 + y0 - yf) + _tmp15*(_tmp0 + _tmp14) + _tmp9
    _Phi[..., 0, 1] = _tmp13*(_tmp12 + _tmp3) + _tmp15*(-_tmp14 + x0 - xf) + _tmp9
    _Phi[..., 1, 0] = _tmp7*(-_tmp16 + a1 + a2)
    _Phi[..., 1, 1] = _tmp7*(_tmp16 + a1 - a2)
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = theta_l_dot*(-_tmp31 + _tmp35) + theta_r_dot*(_tmp31 + _tmp35)
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp43
    _Mr[..., 0, 1] = _tmp44
    _Mr[..., 1, 0] = _tmp44
    _Mr[..., 1, 1] = _tmp43
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp45*_tmp46*theta_l_dot
    _Vr[..., 1] = _tmp45*_tmp46*theta_r_dot
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 195
    return _out


def _line_modified_output_single(_q, _eta, _c, _p):
    """line_modified_output for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = math.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    _out = [_tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C), _tmp3*a1*(theta_l_dot + theta_r_dot) + _tmp3*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8), ]
    return _out


def line_modified_output(q, eta, c, p):
    r"""Distance to a line and modified speed: outputs and derivatives below r.

    Returns shape (..., 3).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_output_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (10)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = np.sin(phi)
    _tmp3 = (1/2)*r
    _tmp4 = A*theta_l_dot
    _tmp5 = A*theta_r_dot
    _tmp6 = B*theta_r_dot
    _tmp7 = L/b
    _tmp8 = B*theta_l_dot
    _tmp9 = _tmp0*_tmp3
    # Outputs
    _out = np.zeros(_batch + (3,))
    _out[..., 0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C)
    _out[..., 1] = _tmp3*a1*(theta_l_dot + theta_r_dot) + _tmp3*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp1*_tmp9*(_tmp4 + _tmp5 + _tmp6*_tmp7 - _tmp7*_tmp8) + _tmp2*_tmp9*(_tmp4*_tmp7 - _tmp5*_tmp7 + _tmp6 + _tmp8)
    # Total ops: 48
    return _out


def _line_modified_decoupling_single(_q, _eta, _c, _p):
    """line_modified_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/math.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*math.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*math.sin(phi)
    _tmp7 = a1*a2
    _out = [[_tmp4*(A + _tmp1) + _tmp6*(B - _tmp5), _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5), ], [_tmp2*(-_tmp7 + a1 + a2), _tmp2*(_tmp7 + a1 - a2), ], ]
    return _out


def line_modified_decoupling(q, eta, c, p):
    r"""Decoupling matrix Phi (line_modified).

    Returns shape (..., 2, 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (8)
    _tmp0 = L/b
    _tmp1 = B*_tmp0
    _tmp2 = (1/2)*r
    _tmp3 = _tmp2/np.sqrt(A**2 + B**2)
    _tmp4 = _tmp3*np.cos(phi)
    _tmp5 = A*_tmp0
    _tmp6 = _tmp3*np.sin(phi)
    _tmp7 = a1*a2
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5)
    _out[..., 0, 1] = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5)
    _out[..., 1, 0] = _tmp2*(-_tmp7 + a1 + a2)
    _out[..., 1, 1] = _tmp2*(_tmp7 + a1 - a2)
    # Total ops: 31
    return _out


def _line_modified_drift_single(_q, _eta, _c, _p):
    """line_modified_drift for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, _, _, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = A*theta_l_dot
    _tmp2 = A*theta_r_dot
    _tmp3 = B*theta_r_dot
    _tmp4 = L*_tmp0
    _tmp5 = B*theta_l_dot
    _tmp6 = 1/math.sqrt(A**2 + B**2)
    _tmp7 = (1/2)*r
    _tmp8 = -_tmp6*_tmp7*(_tmp1 + _tmp2 + _tmp3*_tmp4 - _tmp4*_tmp5)*math.sin(phi) + (1/2)*_tmp6*r*(_tmp1*_tmp4 - _tmp2*_tmp4 + _tmp3 + _tmp5)*math.cos(phi)
    _out = [-_tmp0*_tmp7*_tmp8*theta_l_dot + (1/2)*_tmp0*_tmp8*r*theta_r_dot, 0, ]
    return _out


def line_modified_drift(q, eta, c, p):
    r"""Drift of y^(r) = drift + Phi u (line_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_drift_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, _, _, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (9)
    _tmp0 = 1/b
    _tmp1 = A*theta_l_dot
    _tmp2 = A*theta_r_dot
    _tmp3 = B*theta_r_dot
    _tmp4 = L*_tmp0
    _tmp5 = B*theta_l_dot
    _tmp6 = 1/np.sqrt(A**2 + B**2)
    _tmp7 = (1/2)*r
    _tmp8 = -_tmp6*_tmp7*(_tmp1 + _tmp2 + _tmp3*_tmp4 - _tmp4*_tmp5)*np.sin(phi) + (1/2)*_tmp6*r*(_tmp1*_tmp4 - _tmp2*_tmp4 + _tmp3 + _tmp5)*np.cos(phi)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp0*_tmp7*_tmp8*theta_l_dot + (1/2)*_tmp0*_tmp8*r*theta_r_dot
    # Total ops: 41
    return _out


def _line_modified_det_decoupling_single(_q, _eta, _c, _p):
    """line_modified_det_decoupling for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = a2*b
    _out = [(1/2)*r**2*(-A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b)/(b*math.sqrt(A**2 + B**2)), ]
    return _out


def line_modified_det_decoupling(q, eta, c, p):
    r"""Det Phi (line_modified).

    Returns shape (...).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_decoupling_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res[0], dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = a2*b
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/2)*r**2*(-A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b)/(b*np.sqrt(A**2 + B**2))
    # Total ops: 36
    return _out[..., 0]


def _line_modified_det_factors_single(_q, _eta, _c, _p):
    """line_modified_det_factors for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.sin(phi)
    _tmp1 = math.cos(phi)
    _tmp2 = a2*b
    _out = [r, -A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b, b, A**2 + B**2, ]
    return _out


def line_modified_det_factors(q, eta, c, p):
    r"""Factors of det Phi (line_modified), ordered as the manifest's singular_set.

    Returns shape (..., 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_factors_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (3)
    _tmp0 = np.sin(phi)
    _tmp1 = np.cos(phi)
    _tmp2 = a2*b
    # Outputs
    _out = np.zeros(_batch + (4,))
    _out[..., 0] = r
    _out[..., 1] = -A*L*_tmp0*a1 - A*_tmp1*_tmp2 + A*_tmp1*a1*a2*b + B*L*_tmp1*a1 - B*_tmp0*_tmp2 + B*_tmp0*a1*a2*b
    _out[..., 2] = b
    _out[..., 3] = A**2 + B**2
    # Total ops: 29
    return _out


def _line_modified_det_factors_D_q_single(_q, _eta, _c, _p):
    """line_modified_det_factors_D_q for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    A, B, _, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = math.cos(phi)
    _tmp1 = L*a1
    _tmp2 = math.sin(phi)
    _tmp3 = a2*b
    _tmp4 = (1/2)*r*(-A*_tmp0*_tmp1 - A*_tmp2*_tmp3*a1 + A*_tmp2*a2*b - B*_tmp0*_tmp3 + B*_tmp0*a1*a2*b - B*_tmp1*_tmp2)/b
    _out = [[0, 0, 0, 0, ], [0, 0, _tmp4, -_tmp4, ], [0, 0, 0, 0, ], [0, 0, 0, 0, ], ]
    return _out


def line_modified_det_factors_D_q(q, eta, c, p):
    r"""Jacobian of the det Phi factors (line_modified) with respect to q.

    Returns shape (..., 4, 4).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_det_factors_D_q_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    A, B, _, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (5)
    _tmp0 = np.cos(phi)
    _tmp1 = L*a1
    _tmp2 = np.sin(phi)
    _tmp3 = a2*b
    _tmp4 = (1/2)*r*(-A*_tmp0*_tmp1 - A*_tmp2*_tmp3*a1 + A*_tmp2*a2*b - B*_tmp0*_tmp3 + B*_tmp0*a1*a2*b - B*_tmp1*_tmp2)/b
    # Outputs
    _out = np.zeros(_batch + (4, 4))
    _out[..., 1, 2] = _tmp4
    _out[..., 1, 3] = -_tmp4
    # Total ops: 29
    return _out


def _line_modified_terms_single(_q, _eta, _c, _p):
    """line_modified_terms for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    _, _, _, _, _, _, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = A**2 + B**2
    _tmp1 = 1/math.sqrt(_tmp0)
    _tmp2 = math.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = math.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*theta_l_dot
    _tmp8 = A*theta_r_dot
    _tmp9 = B*theta_r_dot
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = B*theta_l_dot
    _tmp13 = -_tmp11*_tmp12 + _tmp11*_tmp9 + _tmp7 + _tmp8
    _tmp14 = _tmp1*_tmp6
    _tmp15 = _tmp14*_tmp2
    _tmp16 = _tmp11*_tmp7 - _tmp11*_tmp8 + _tmp12 + _tmp9
    _tmp17 = _tmp14*_tmp4
    _tmp18 = B*_tmp11
    _tmp19 = A*_tmp11
    _tmp20 = a1*a2
    _tmp21 = (1/2)*_tmp1*_tmp16*_tmp2*r - _tmp13*_tmp17
    _tmp22 = _tmp10*_tmp6
    _tmp23 = _tmp5*a1
    _tmp24 = a2*b
    _tmp25 = B*_tmp24
    _tmp26 = _tmp22*(-A*_tmp20*_tmp4*b - A*_tmp3*a1 + A*_tmp4*a2*b + B*_tmp2*a1*a2*b - B*_tmp23 - _tmp2*_tmp25)
    _out = [_tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C), _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot), _tmp13*_tmp15 + _tmp16*_tmp17, _tmp15*(A + _tmp18) + _tmp17*(B - _tmp19), _tmp15*(A - _tmp18) + _tmp17*(B + _tmp19), _tmp6*(-_tmp20 + a1 + a2), _tmp6*(_tmp20 + a1 - a2), (1/2)*_tmp10*_tmp21*r*theta_r_dot - _tmp21*_tmp22*theta_l_dot, 0, r, -A*_tmp2*_tmp24 + A*_tmp2*a1*a2*b - A*_tmp23 + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp25*_tmp4, b, _tmp0, 0, 0, 0, 0, 0, 0, _tmp26, -_tmp26, 0, 0, 0, 0, 0, 0, 0, 0, ]
    return _out


def line_modified_terms(q, eta, c, p):
    r"""What a tracking controller needs at a control instant: outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major) (line_modified; blocks output, decoupling, drift, det_factors, det_factors_D_q).

    Returns shape (..., 29).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_terms_single(_q.tolist(), _eta.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, a1, a2, = _split(_c)
    _, _, _, _, _, _, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (27)
    _tmp0 = A**2 + B**2
    _tmp1 = 1/np.sqrt(_tmp0)
    _tmp2 = np.cos(phi)
    _tmp3 = L*_tmp2
    _tmp4 = np.sin(phi)
    _tmp5 = L*_tmp4
    _tmp6 = (1/2)*r
    _tmp7 = A*theta_l_dot
    _tmp8 = A*theta_r_dot
    _tmp9 = B*theta_r_dot
    _tmp10 = 1/b
    _tmp11 = L*_tmp10
    _tmp12 = B*theta_l_dot
    _tmp13 = -_tmp11*_tmp12 + _tmp11*_tmp9 + _tmp7 + _tmp8
    _tmp14 = _tmp1*_tmp6
    _tmp15 = _tmp14*_tmp2
    _tmp16 = _tmp11*_tmp7 - _tmp11*_tmp8 + _tmp12 + _tmp9
    _tmp17 = _tmp14*_tmp4
    _tmp18 = B*_tmp11
    _tmp19 = A*_tmp11
    _tmp20 = a1*a2
    _tmp21 = (1/2)*_tmp1*_tmp16*_tmp2*r - _tmp13*_tmp17
    _tmp22 = _tmp10*_tmp6
    _tmp23 = _tmp5*a1
    _tmp24 = a2*b
    _tmp25 = B*_tmp24
    _tmp26 = _tmp22*(-A*_tmp20*_tmp4*b - A*_tmp3*a1 + A*_tmp4*a2*b + B*_tmp2*a1*a2*b - B*_tmp23 - _tmp2*_tmp25)
    # Outputs
    _out = np.zeros(_batch + (29,))
    _out[..., 0] = _tmp1*(A*(_tmp3 + x0) + B*(_tmp5 + y0) + C)
    _out[..., 1] = _tmp6*a1*(theta_l_dot + theta_r_dot) + _tmp6*a2*(1 - a1)*(-theta_l_dot + theta_r_dot)
    _out[..., 2] = _tmp13*_tmp15 + _tmp16*_tmp17
    _out[..., 3] = _tmp15*(A + _tmp18) + _tmp17*(B - _tmp19)
    _out[..., 4] = _tmp15*(A - _tmp18) + _tmp17*(B + _tmp19)
    _out[..., 5] = _tmp6*(-_tmp20 + a1 + a2)
    _out[..., 6] = _tmp6*(_tmp20 + a1 - a2)
    _out[..., 7] = (1/2)*_tmp10*_tmp21*r*theta_r_dot - _tmp21*_tmp22*theta_l_dot
    _out[..., 9] = r
    _out[..., 10] = -A*_tmp2*_tmp24 + A*_tmp2*a1*a2*b - A*_tmp23 + B*L*_tmp2*a1 + B*_tmp4*a1*a2*b - _tmp25*_tmp4
    _out[..., 11] = b
    _out[..., 12] = _tmp0
    _out[..., 19] = _tmp26
    _out[..., 20] = -_tmp26
    # Total ops: 126
    return _out


def _line_modified_law_single(_q, _eta, _c, _g, _p):
    """line_modified_law for one state, arguments as lists of floats (same CSE as below)."""
    x0, y0, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, C, a1, a2, = _c
    k1, k2, k3, y2d, = _g
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/math.sqrt(A**2 + B**2)
    _tmp1 = math.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = math.sin(phi)
    _tmp4 = L*_tmp3
    _tmp5 = _tmp0*(A*(_tmp2 + x0) + B*(_tmp4 + y0) + C)
    _tmp6 = (1/2)*r
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp8 = -_tmp7
    _tmp9 = _tmp6*_tmp8*a2*(1 - a1) + _tmp6*a1*(theta_l_dot + theta_r_dot)
    _tmp10 = A*theta_l_dot
    _tmp11 = A*theta_r_dot
    _tmp12 = B*theta_r_dot
    _tmp13 = 1/b
    _tmp14 = L*_tmp13
    _tmp15 = B*theta_l_dot
    _tmp16 = _tmp10 + _tmp11 + _tmp12*_tmp14 - _tmp14*_tmp15
    _tmp17 = _tmp0*_tmp6
    _tmp18 = _tmp1*_tmp17
    _tmp19 = _tmp10*_tmp14 - _tmp11*_tmp14 + _tmp12 + _tmp15
    _tmp20 = _tmp17*_tmp3
    _tmp21 = _tmp16*_tmp18 + _tmp19*_tmp20
    _tmp22 = _tmp21*k1 + _tmp5*k2
    _tmp23 = k3*(_tmp9 - y2d)
    _tmp24 = A*_tmp14
    _tmp25 = B*_tmp14
    _tmp26 = _tmp18*(A - _tmp25) + _tmp20*(B + _tmp24)
    _tmp27 = a1*a2
    _tmp28 = -_tmp27 + a1 + a2
    _tmp29 = _tmp28*_tmp6
    _tmp30 = _tmp26*_tmp29
    _tmp31 = _tmp27 + a1 - a2
    _tmp32 = _tmp18*(A + _tmp25)
    _tmp33 = -B + _tmp24
    _tmp34 = -_tmp20*_tmp33 + _tmp32
    _tmp35 = -_tmp30 + (1/2)*_tmp31*_tmp34*r
    _tmp36 = 1/_tmp35
    _tmp37 = (1/2)*_tmp0*_tmp1*_tmp19*r - _tmp16*_tmp20
    _tmp38 = -_tmp13*_tmp37*_tmp6*theta_r_dot + (1/2)*_tmp13*_tmp37*r*theta_l_dot - _tmp22
    _tmp39 = _tmp31*_tmp6
    _tmp40 = _tmp36*(_tmp23*_tmp26 + _tmp38*_tmp39)
    _tmp41 = _tmp36*(-_tmp23*_tmp34 - _tmp29*_tmp38)
    _tmp42 = r**2
    _tmp43 = (1/4)*_tmp42
    _tmp44 = _tmp4*a1
    _tmp45 = a2*b
    _tmp46 = B*_tmp45
    _tmp47 = A*_tmp1*_tmp45 - A*_tmp1*a1*a2*b + A*_tmp44 - B*L*_tmp1*a1 - B*_tmp3*a1*a2*b + _tmp3*_tmp46
    _tmp48 = 1/b**2
    _tmp49 = (1/4)*_tmp48*d*m_c*r**3
    _tmp50 = I_c*_tmp48
    _tmp51 = I_m*_tmp48
    _tmp52 = _tmp48*d**2
    _tmp53 = _tmp43*(-_tmp50 - 2*_tmp51 - _tmp52*m_c + m_c)
    _tmp54 = _tmp43*m_c
    _tmp55 = I_w + (1/2)*_tmp42*_tmp51 + _tmp42*m_w + _tmp43*_tmp50 + _tmp52*_tmp54 + _tmp54
    _out = [_tmp5, _tmp9, _tmp21, -_tmp22, -_tmp23, _tmp40, _tmp41, _tmp35, (1/2)*(_tmp26**2 + _tmp28**2*_tmp43 + _tmp31**2*_tmp43 + _tmp34**2 + math.sqrt(((_tmp26 - _tmp29)**2 + (_tmp34 + _tmp39)**2)*((_tmp26 + _tmp29)**2 + (_tmp34 - _tmp39)**2)))/abs(_tmp30 - _tmp39*(-_tmp20*_tmp33 + _tmp32)), abs(_tmp47)/math.sqrt(_tmp47**2 + (-A*_tmp2*a1 - A*_tmp27*_tmp3*b + A*_tmp3*a2*b + B*_tmp1*a1*a2*b - B*_tmp44 - _tmp1*_tmp46)**2), _tmp40*_tmp55 + _tmp41*_tmp53 + _tmp49*_tmp8*theta_l_dot, _tmp40*_tmp53 + _tmp41*_tmp55 + _tmp49*_tmp7*theta_r_dot, ]
    return _out


def line_modified_law(q, eta, c, g, p):
    r"""Path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque.

    Returns shape (..., 12).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _c = np.asarray(c, dtype=float)
    _g = np.asarray(g, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _c.ndim == 1 and _g.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_law_single(_q.tolist(), _eta.tolist(), _c.tolist(), _g.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _c, _g, _p)
    x0, y0, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, C, a1, a2, = _split(_c)
    k1, k2, k3, y2d, = _split(_g)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (56)
    _tmp0 = 1/np.sqrt(A**2 + B**2)
    _tmp1 = np.cos(phi)
    _tmp2 = L*_tmp1
    _tmp3 = np.sin(phi)
    _tmp4 = L*_tmp3
    _tmp5 = _tmp0*(A*(_tmp2 + x0) + B*(_tmp4 + y0) + C)
    _tmp6 = (1/2)*r
    _tmp7 = theta_l_dot - theta_r_dot
    _tmp8 = -_tmp7
    _tmp9 = _tmp6*_tmp8*a2*(1 - a1) + _tmp6*a1*(theta_l_dot + theta_r_dot)
    _tmp10 = A*theta_l_dot
    _tmp11 = A*theta_r_dot
    _tmp12 = B*theta_r_dot
    _tmp13 = 1/b
    _tmp14 = L*_tmp13
    _tmp15 = B*theta_l_dot
    _tmp16 = _tmp10 + _tmp11 + _tmp12*_tmp14 - _tmp14*_tmp15
    _tmp17 = _tmp0*_tmp6
    _tmp18 = _tmp1*_tmp17
    _tmp19 = _tmp10*_tmp14 - _tmp11*_tmp14 + _tmp12 + _tmp15
    _tmp20 = _tmp17*_tmp3
    _tmp21 = _tmp16*_tmp18 + _tmp19*_tmp20
    _tmp22 = _tmp21*k1 + _tmp5*k2
    _tmp23 = k3*(_tmp9 - y2d)
    _tmp24 = A*_tmp14
    _tmp25 = B*_tmp14
    _tmp26 = _tmp18*(A - _tmp25) + _tmp20*(B + _tmp24)
    _tmp27 = a1*a2
    _tmp28 = -_tmp27 + a1 + a2
    _tmp29 = _tmp28*_tmp6
    _tmp30 = _tmp26*_tmp29
    _tmp31 = _tmp27 + a1 - a2
    _tmp32 = _tmp18*(A + _tmp25)
    _tmp33 = -B + _tmp24
    _tmp34 = -_tmp20*_tmp33 + _tmp32
    _tmp35 = -_tmp30 + (1/2)*_tmp31*_tmp34*r
    _tmp36 = 1/_tmp35
    _tmp37 = (1/2)*_tmp0*_tmp1*_tmp19*r - _tmp16*_tmp20
    _tmp38 = -_tmp13*_tmp37*_tmp6*theta_r_dot + (1/2)*_tmp13*_tmp37*r*theta_l_dot - _tmp22
    _tmp39 = _tmp31*_tmp6
    _tmp40 = _tmp36*(_tmp23*_tmp26 + _tmp38*_tmp39)
    _tmp41 = _tmp36*(-_tmp23*_tmp34 - _tmp29*_tmp38)
    _tmp42 = r**2
    _tmp43 = (1/4)*_tmp42
    _tmp44 = _tmp4*a1
    _tmp45 = a2*b
    _tmp46 = B*_tmp45
    _tmp47 = A*_tmp1*_tmp45 - A*_tmp1*a1*a2*b + A*_tmp44 - B*L*_tmp1*a1 - B*_tmp3*a1*a2*b + _tmp3*_tmp46
    _tmp48 = 1/b**2
    _tmp49 = (1/4)*_tmp48*d*m_c*r**3
    _tmp50 = I_c*_tmp48
    _tmp51 = I_m*_tmp48
    _tmp52 = _tmp48*d**2
    _tmp53 = _tmp43*(-_tmp50 - 2*_tmp51 - _tmp52*m_c + m_c)
    _tmp54 = _tmp43*m_c
    _tmp55 = I_w + (1/2)*_tmp42*_tmp51 + _tmp42*m_w + _tmp43*_tmp50 + _tmp52*_tmp54 + _tmp54
    # Outputs
    _out = np.zeros(_batch + (12,))
    _out[..., 0] = _tmp5
    _out[..., 1] = _tmp9
    _out[..., 2] = _tmp21
    _out[..., 3] = -_tmp22
    _out[..., 4] = -_tmp23
    _out[..., 5] = _tmp40
    _out[..., 6] = _tmp41
    _out[..., 7] = _tmp35
    _out[..., 8] = (1/2)*(_tmp26**2 + _tmp28**2*_tmp43 + _tmp31**2*_tmp43 + _tmp34**2 + np.sqrt(((_tmp26 - _tmp29)**2 + (_tmp34 + _tmp39)**2)*((_tmp26 + _tmp29)**2 + (_tmp34 - _tmp39)**2)))/abs(_tmp30 - _tmp39*(-_tmp20*_tmp33 + _tmp32))
    _out[..., 9] = abs(_tmp47)/np.sqrt(_tmp47**2 + (-A*_tmp2*a1 - A*_tmp27*_tmp3*b + A*_tmp3*a2*b + B*_tmp1*a1*a2*b - B*_tmp44 - _tmp1*_tmp46)**2)
    _out[..., 10] = _tmp40*_tmp55 + _tmp41*_tmp53 + _tmp49*_tmp8*theta_l_dot
    _out[..., 11] = _tmp40*_tmp53 + _tmp41*_tmp55 + _tmp49*_tmp7*theta_r_dot
    # Total ops: 227
    return _out


def _line_modified_linearizing_torque_single(_q, _eta, _v, _c, _p):
    """line_modified_linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    _, _, theta_r, theta_l, = _q
    theta_r_dot, theta_l_dot, = _eta
    A, B, _, a1, a2, = _c
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _p
    phi = (1/2)*r*(-theta_l + theta_r)/b
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = math.cos(phi)
    _tmp4 = 1/math.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = _tmp6*math.sin(phi)
    _tmp10 = a1*a2
    _tmp11 = A*theta_l_dot
    _tmp12 = A*theta_r_dot
    _tmp13 = B*theta_r_dot
    _tmp14 = B*theta_l_dot
    _tmp15 = (1/2)*_tmp3*_tmp4*r*(_tmp1*_tmp11 - _tmp1*_tmp12 + _tmp13 + _tmp14) - _tmp9*(_tmp1*_tmp13 - _tmp1*_tmp14 + _tmp11 + _tmp12)
    _tmp16 = r**2
    _tmp17 = (1/4)*_tmp16
    _tmp18 = _tmp17*m_c
    _tmp19 = 1/b**2
    _tmp20 = I_c*_tmp19
    _tmp21 = I_m*_tmp19
    _tmp22 = _tmp19*d**2
    _tmp23 = I_w + (1/2)*_tmp16*_tmp21 + _tmp16*m_w + _tmp17*_tmp20 + _tmp18*_tmp22 + _tmp18
    _tmp24 = _tmp17*(-_tmp20 - 2*_tmp21 - _tmp22*m_c + m_c)
    _tmp25 = theta_l_dot - theta_r_dot
    _tmp26 = (1/4)*_tmp19*d*m_c*r**3
    _Phi = [[_tmp7*(A + _tmp2) + _tmp9*(B - _tmp8), _tmp7*(A - _tmp2) + _tmp9*(B + _tmp8), ], [_tmp5*(-_tmp10 + a1 + a2), _tmp5*(_tmp10 + a1 - a2), ], ]
    _drift = [-_tmp0*_tmp15*_tmp5*theta_l_dot + (1/2)*_tmp0*_tmp15*r*theta_r_dot, 0, ]
    _Mr = [[_tmp23, _tmp24, ], [_tmp24, _tmp23, ], ]
    _Vr = [-_tmp25*_tmp26*theta_l_dot, _tmp25*_tmp26*theta_r_dot, ]
    _e = _sub(_v, _drift)
    _a0_0 = _Phi[0][0]
    _a0_1 = _Phi[0][1]
    _b0_0 = _e[0]
    _a1_0 = _Phi[1][0]
    _a1_1 = _Phi[1][1]
    _b1_0 = _e[1]
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = [_inv*(-_a0_1*_b1_0 + _a1_1*_b0_0), _inv*(_a0_0*_b1_0 - _a1_0*_b0_0), ]
    _Mu = _matvec(_Mr, _uu)
    _out = _add(_Mu, _Vr)
    return _out


def line_modified_linearizing_torque(q, eta, v, c, p):
    r"""Tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified).

    Returns shape (..., 2).
    """
    # Inputs (bound to _-prefixed locals: model names cannot shadow them)
    _q = np.asarray(q, dtype=float)
    _eta = np.asarray(eta, dtype=float)
    _v = np.asarray(v, dtype=float)
    _c = np.asarray(c, dtype=float)
    _p = np.asarray(p, dtype=float)
    if _q.ndim == 1 and _eta.ndim == 1 and _v.ndim == 1 and _c.ndim == 1 and _p.ndim == 1:
        # one state: plain floats are several times faster than NumPy scalars
        try:
            _res = _line_modified_linearizing_torque_single(_q.tolist(), _eta.tolist(), _v.tolist(), _c.tolist(), _p.tolist())
            return np.asarray(_res, dtype=float)
        except (ZeroDivisionError, ValueError, OverflowError):
            pass  # the array path below returns inf or nan there, as NumPy does
    _batch = _batch_shape(_q, _eta, _v, _c, _p)
    _, _, theta_r, theta_l, = _split(_q)
    theta_r_dot, theta_l_dot, = _split(_eta)
    A, B, _, a1, a2, = _split(_c)
    m_c, m_w, I_c, I_w, I_m, d, b, r, L, = _split(_p)
    # Abbreviations
    phi = (1/2)*r*(-theta_l + theta_r)/b
    # Intermediate terms (27)
    _tmp0 = 1/b
    _tmp1 = L*_tmp0
    _tmp2 = B*_tmp1
    _tmp3 = np.cos(phi)
    _tmp4 = 1/np.sqrt(A**2 + B**2)
    _tmp5 = (1/2)*r
    _tmp6 = _tmp4*_tmp5
    _tmp7 = _tmp3*_tmp6
    _tmp8 = A*_tmp1
    _tmp9 = _tmp6*np.sin(phi)
    _tmp10 = a1*a2
    _tmp11 = A*theta_l_dot
    _tmp12 = A*theta_r_dot
    _tmp13 = B*theta_r_dot
    _tmp14 = B*theta_l_dot
    _tmp15 = (1/2)*_tmp3*_tmp4*r*(_tmp1*_tmp11 - _tmp1*_tmp12 + _tmp13 + _tmp14) - _tmp9*(_tmp1*_tmp13 - _tmp1*_tmp14 + _tmp11 + _tmp12)
    _tmp16 = r**2
    _tmp17 = (1/4)*_tmp16
    _tmp18 = _tmp17*m_c
    _tmp19 = 1/b**2
    _tmp20 = I_c*_tmp19
    _tmp21 = I_m*_tmp19
    _tmp22 = _tmp19*d**2
    _tmp23 = I_w + (1/2)*_tmp16*_tmp21 + _tmp16*m_w + _tmp17*_tmp20 + _tmp18*_tmp22 + _tmp18
    _tmp24 = _tmp17*(-_tmp20 - 2*_tmp21 - _tmp22*m_c + m_c)
    _tmp25 = theta_l_dot - theta_r_dot
    _tmp26 = (1/4)*_tmp19*d*m_c*r**3
    # Outputs
    _Phi = np.zeros(_batch + (2, 2))
    _Phi[..., 0, 0] = _tmp7*(A + _tmp2) + _tmp9*(B - _tmp8)
    _Phi[..., 0, 1] = _tmp7*(A - _tmp2) + _tmp9*(B + _tmp8)
    _Phi[..., 1, 0] = _tmp5*(-_tmp10 + a1 + a2)
    _Phi[..., 1, 1] = _tmp5*(_tmp10 + a1 - a2)
    _drift = np.zeros(_batch + (2,))
    _drift[..., 0] = -_tmp0*_tmp15*_tmp5*theta_l_dot + (1/2)*_tmp0*_tmp15*r*theta_r_dot
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = _tmp23
    _Mr[..., 0, 1] = _tmp24
    _Mr[..., 1, 0] = _tmp24
    _Mr[..., 1, 1] = _tmp23
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -_tmp25*_tmp26*theta_l_dot
    _Vr[..., 1] = _tmp25*_tmp26*theta_r_dot
    _e = _v - _drift
    # _uu = _Phi^-1 _e (adjugate over determinant)
    _a0_0, _a0_1, _a1_0, _a1_1, = _split(_Phi.reshape(_batch + (4,)))
    _b0_0, _b1_0, = _split(_e.reshape(_batch + (2,)))
    _det = _a0_0*_a1_1 - _a0_1*_a1_0
    _inv = 1/_det
    _uu = np.zeros(_batch + (2,))
    _uu[..., 0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0)
    _uu[..., 1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0)
    _Mu = np.matmul(_Mr, _uu[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 97
    return _out
