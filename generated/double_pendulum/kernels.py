# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: kernels.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c0698c92b69afbb85bfdd370fe2c53e1b05776993bd72aa485f0ab293aa86f66
# content:  sha256:d02c5856b468ff1602603e46ba9953286865fc0c4d471290a458ccacc623e9ac
r"""Double pendulum (example-robot-data URDF): NumPy kernels.

Source: URDF double_pendulum.urdf (robot '2dof_planar'), imported by derive/urdf.

Arguments are arrays whose last axis is the vector; leading axes are a batch and broadcast.
The parameter vector p is the last argument, ordered as PARAMS. No SymPy needed.
"""
# ruff: noqa: E501, F841

import math

import numpy as np

MODEL = "double_pendulum"
PARAMS = ("g", )
DEFAULTS = np.array([9.81, ])
COORDINATES = ("joint1", "joint2", )
SPEEDS = ("joint1_dot", "joint2_dot", )
INPUTS = ("tau_joint1", "tau_joint2", )
FAMILIES = {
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
    "mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "mass matrix M(q)", "ops": 17},
    "bias": {"args": ["q", "qd", "p"], "shape": [2], "meaning": "velocity terms V(q, q\u0027) (Christoffel form)", "ops": 16},
    "input_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "input matrix E(q)", "ops": 0},
    "null_space": {"args": ["q", "p"], "shape": [2, 2], "meaning": "null-space basis S(q), q\u0027 = S eta", "ops": 0},
    "reduced_mass_matrix": {"args": ["q", "p"], "shape": [2, 2], "meaning": "reduced mass matrix S^T M S", "ops": 17},
    "reduced_bias": {"args": ["q", "eta", "p"], "shape": [2], "meaning": "reduced velocity terms S^T M S\u0027 eta + S^T V", "ops": 16},
    "kinetic_energy": {"args": ["q", "eta", "p"], "shape": [], "meaning": "kinetic energy 1/2 eta^T S^T M S eta", "ops": 21},
    "forward_dynamics": {"args": ["q", "eta", "tau", "p"], "shape": [4], "meaning": "[q\u0027, eta\u0027] = [S eta, (S^T M S)^-1 (S^T E tau - V\u0027 - G\u0027)]", "ops": 52},
    "linearizing_torque": {"args": ["q", "eta", "u", "p"], "shape": [2], "meaning": "tau = S^T M S u + V\u0027 + G\u0027", "ops": 52},
    "potential_energy": {"args": ["q", "p"], "shape": [], "meaning": "potential energy U(q) = -sum m g . p", "ops": 23},
    "gravity": {"args": ["q", "p"], "shape": [2], "meaning": "generalized gravity forces G(q) = dU/dq", "ops": 21},
    "reduced_gravity": {"args": ["q", "p"], "shape": [2], "meaning": "reduced gravity forces G\u0027 = S^T G", "ops": 21},
}


def _mass_matrix_single(_q, _p):
    """mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, joint2, = _q
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _out = [[(321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000, _tmp2, ], [_tmp2, 2278928137536000006236041117779/500000000000000000000000000000000, ], ]
    return _out


def mass_matrix(q, p):
    r"""Mass matrix M(q).

    Returns shape (..., 2, 2).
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
    _, joint2, = _split(_q)
    # Intermediate terms (3)
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _out[..., 0, 1] = _tmp2
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = 2278928137536000006236041117779/500000000000000000000000000000000
    # Total ops: 17
    return _out


def _bias_single(_q, _qd, _p):
    """bias for one state, arguments as lists of floats (same CSE as below)."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _qd
    _tmp0 = 10088000000000*math.sin(joint2) - 19371*math.cos(joint2)
    _out = [-16619/50000000000000000000*_tmp0*joint2_dot*(2*joint1_dot + joint2_dot), (16619/50000000000000000000)*_tmp0*joint1_dot**2, ]
    return _out


def bias(q, qd, p):
    r"""Velocity terms V(q, q') (Christoffel form).

    Returns shape (..., 2).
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
    _, joint2, = _split(_q)
    joint1_dot, joint2_dot, = _split(_qd)
    # Intermediate terms (1)
    _tmp0 = 10088000000000*np.sin(joint2) - 19371*np.cos(joint2)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -16619/50000000000000000000*_tmp0*joint2_dot*(2*joint1_dot + joint2_dot)
    _out[..., 1] = (16619/50000000000000000000)*_tmp0*joint1_dot**2
    # Total ops: 16
    return _out


def _input_matrix_single(_q, _p):
    """input_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[1, 0, ], [0, 1, ], ]
    return _out


def input_matrix(q, p):
    r"""Input matrix E(q).

    Returns shape (..., 2, 2).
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
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = 1
    _out[..., 1, 1] = 1
    # Total ops: 0
    return _out


def _null_space_single(_q, _p):
    """null_space for one state, arguments as lists of floats (same CSE as below)."""
    _out = [[1, 0, ], [0, 1, ], ]
    return _out


def null_space(q, p):
    r"""Null-space basis S(q), q' = S eta.

    Returns shape (..., 2, 2).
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
    # Intermediate terms (0)
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = 1
    _out[..., 1, 1] = 1
    # Total ops: 0
    return _out


def _reduced_mass_matrix_single(_q, _p):
    """reduced_mass_matrix for one state, arguments as lists of floats (same CSE as below)."""
    _, joint2, = _q
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _out = [[(321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000, _tmp2, ], [_tmp2, 2278928137536000006236041117779/500000000000000000000000000000000, ], ]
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
    _, joint2, = _split(_q)
    # Intermediate terms (3)
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    # Outputs
    _out = np.zeros(_batch + (2, 2))
    _out[..., 0, 0] = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _out[..., 0, 1] = _tmp2
    _out[..., 1, 0] = _tmp2
    _out[..., 1, 1] = 2278928137536000006236041117779/500000000000000000000000000000000
    # Total ops: 17
    return _out


def _reduced_bias_single(_q, _eta, _p):
    """reduced_bias for one state, arguments as lists of floats (same CSE as below)."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _tmp0 = 10088000000000*math.sin(joint2) - 19371*math.cos(joint2)
    _out = [-16619/50000000000000000000*_tmp0*joint2_dot*(2*joint1_dot + joint2_dot), (16619/50000000000000000000)*_tmp0*joint1_dot**2, ]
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
    _, joint2, = _split(_q)
    joint1_dot, joint2_dot, = _split(_eta)
    # Intermediate terms (1)
    _tmp0 = 10088000000000*np.sin(joint2) - 19371*np.cos(joint2)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -16619/50000000000000000000*_tmp0*joint2_dot*(2*joint1_dot + joint2_dot)
    _out[..., 1] = (16619/50000000000000000000)*_tmp0*joint1_dot**2
    # Total ops: 16
    return _out


def _kinetic_energy_single(_q, _eta, _p):
    """kinetic_energy for one state, arguments as lists of floats (same CSE as below)."""
    _, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _out = [(1/1000000000000000000000000000000000)*joint1_dot**2*(6438532980000000000000*_tmp0 + 3353049440000000000000000000000*_tmp1 + 4318113954352434291830391117779) + (1/500000000000000000000000000000000)*joint1_dot*joint2_dot*(3219266490000000000000*_tmp0 + 1676524720000000000000000000000*_tmp1 + 2278928137536000006236041117779) + (2278928137536000006236041117779/1000000000000000000000000000000000)*joint2_dot**2, ]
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
    _, joint2, = _split(_q)
    joint1_dot, joint2_dot, = _split(_eta)
    # Intermediate terms (2)
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (1/1000000000000000000000000000000000)*joint1_dot**2*(6438532980000000000000*_tmp0 + 3353049440000000000000000000000*_tmp1 + 4318113954352434291830391117779) + (1/500000000000000000000000000000000)*joint1_dot*joint2_dot*(3219266490000000000000*_tmp0 + 1676524720000000000000000000000*_tmp1 + 2278928137536000006236041117779) + (2278928137536000006236041117779/1000000000000000000000000000000000)*joint2_dot**2
    # Total ops: 21
    return _out[..., 0]


def _forward_dynamics_single(_q, _eta, _tau, _p):
    """forward_dynamics for one state, arguments as lists of floats (same CSE as below)."""
    joint1, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    g, = _p
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000*_tmp0 - 19371*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = -20956559/625000000*g*math.sin(_tmp4) + (321926649/5000000000000000000)*g*math.cos(_tmp4)
    _qdot = [joint1_dot, joint2_dot, ]
    _Mr = [[(321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000, _tmp2, ], [_tmp2, 2278928137536000006236041117779/500000000000000000000000000000000, ], ]
    _Vr = [-16619/50000000000000000000*_tmp3*joint2_dot*(2*joint1_dot + joint2_dot) + _tmp5 - 1071357109/25000000000*g*math.sin(joint1) + (580176081/1000000000000000)*g*math.cos(joint1), (16619/50000000000000000000)*_tmp3*joint1_dot**2 + _tmp5, ]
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
    r"""[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')].

    Returns shape (..., 4).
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
    joint1, joint2, = _split(_q)
    joint1_dot, joint2_dot, = _split(_eta)
    g, = _split(_p)
    # Intermediate terms (6)
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000*_tmp0 - 19371*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = -20956559/625000000*g*np.sin(_tmp4) + (321926649/5000000000000000000)*g*np.cos(_tmp4)
    # Outputs
    _qdot = np.zeros(_batch + (2,))
    _qdot[..., 0] = joint1_dot
    _qdot[..., 1] = joint2_dot
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _Mr[..., 0, 1] = _tmp2
    _Mr[..., 1, 0] = _tmp2
    _Mr[..., 1, 1] = 2278928137536000006236041117779/500000000000000000000000000000000
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -16619/50000000000000000000*_tmp3*joint2_dot*(2*joint1_dot + joint2_dot) + _tmp5 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _Vr[..., 1] = (16619/50000000000000000000)*_tmp3*joint1_dot**2 + _tmp5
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
    # Total ops: 52
    return _out


def _linearizing_torque_single(_q, _eta, _u, _p):
    """linearizing_torque for one state, arguments as lists of floats (same CSE as below)."""
    joint1, joint2, = _q
    joint1_dot, joint2_dot, = _eta
    g, = _p
    _tmp0 = math.sin(joint2)
    _tmp1 = math.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000*_tmp0 - 19371*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = -20956559/625000000*g*math.sin(_tmp4) + (321926649/5000000000000000000)*g*math.cos(_tmp4)
    _Mr = [[(321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000, _tmp2, ], [_tmp2, 2278928137536000006236041117779/500000000000000000000000000000000, ], ]
    _Vr = [-16619/50000000000000000000*_tmp3*joint2_dot*(2*joint1_dot + joint2_dot) + _tmp5 - 1071357109/25000000000*g*math.sin(joint1) + (580176081/1000000000000000)*g*math.cos(joint1), (16619/50000000000000000000)*_tmp3*joint1_dot**2 + _tmp5, ]
    _Mu = _matvec(_Mr, _u)
    _out = _add(_Mu, _Vr)
    return _out


def linearizing_torque(q, eta, u, p):
    r"""Tau = S^T M S u + V' + G'.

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
    joint1, joint2, = _split(_q)
    joint1_dot, joint2_dot, = _split(_eta)
    g, = _split(_p)
    # Intermediate terms (6)
    _tmp0 = np.sin(joint2)
    _tmp1 = np.cos(joint2)
    _tmp2 = (321926649/50000000000000000000)*_tmp0 + (20956559/6250000000)*_tmp1 + 2278928137536000006236041117779/500000000000000000000000000000000
    _tmp3 = 10088000000000*_tmp0 - 19371*_tmp1
    _tmp4 = joint1 + joint2
    _tmp5 = -20956559/625000000*g*np.sin(_tmp4) + (321926649/5000000000000000000)*g*np.cos(_tmp4)
    # Outputs
    _Mr = np.zeros(_batch + (2, 2))
    _Mr[..., 0, 0] = (321926649/25000000000000000000)*_tmp0 + (20956559/3125000000)*_tmp1 + 4318113954352434291830391117779/500000000000000000000000000000000
    _Mr[..., 0, 1] = _tmp2
    _Mr[..., 1, 0] = _tmp2
    _Mr[..., 1, 1] = 2278928137536000006236041117779/500000000000000000000000000000000
    _Vr = np.zeros(_batch + (2,))
    _Vr[..., 0] = -16619/50000000000000000000*_tmp3*joint2_dot*(2*joint1_dot + joint2_dot) + _tmp5 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _Vr[..., 1] = (16619/50000000000000000000)*_tmp3*joint1_dot**2 + _tmp5
    _Mu = np.matmul(_Mr, _u[..., None])[..., 0]
    _out = _Mu + _Vr
    # Total ops: 52
    return _out


def _potential_energy_single(_q, _p):
    """potential_energy for one state, arguments as lists of floats (same CSE as below)."""
    joint1, joint2, = _q
    g, = _p
    _tmp0 = joint1 + joint2
    _out = [(321926649/5000000000000000000)*g*math.sin(_tmp0) + (580176081/1000000000000000)*g*math.sin(joint1) + (20956559/625000000)*g*math.cos(_tmp0) + (1071357109/25000000000)*g*math.cos(joint1) + (419587/20000000)*g, ]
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
    joint1, joint2, = _split(_q)
    g, = _split(_p)
    # Intermediate terms (1)
    _tmp0 = joint1 + joint2
    # Outputs
    _out = np.zeros(_batch + (1,))
    _out[..., 0] = (321926649/5000000000000000000)*g*np.sin(_tmp0) + (580176081/1000000000000000)*g*np.sin(joint1) + (20956559/625000000)*g*np.cos(_tmp0) + (1071357109/25000000000)*g*np.cos(joint1) + (419587/20000000)*g
    # Total ops: 23
    return _out[..., 0]


def _gravity_single(_q, _p):
    """gravity for one state, arguments as lists of floats (same CSE as below)."""
    joint1, joint2, = _q
    g, = _p
    _tmp0 = joint1 + joint2
    _tmp1 = (20956559/625000000)*g*math.sin(_tmp0) - 321926649/5000000000000000000*g*math.cos(_tmp0)
    _out = [-_tmp1 - 1071357109/25000000000*g*math.sin(joint1) + (580176081/1000000000000000)*g*math.cos(joint1), -_tmp1, ]
    return _out


def gravity(q, p):
    r"""Generalized gravity forces G(q) = dU/dq.

    Returns shape (..., 2).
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
    joint1, joint2, = _split(_q)
    g, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = joint1 + joint2
    _tmp1 = (20956559/625000000)*g*np.sin(_tmp0) - 321926649/5000000000000000000*g*np.cos(_tmp0)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp1 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _out[..., 1] = -_tmp1
    # Total ops: 21
    return _out


def _reduced_gravity_single(_q, _p):
    """reduced_gravity for one state, arguments as lists of floats (same CSE as below)."""
    joint1, joint2, = _q
    g, = _p
    _tmp0 = joint1 + joint2
    _tmp1 = (20956559/625000000)*g*math.sin(_tmp0) - 321926649/5000000000000000000*g*math.cos(_tmp0)
    _out = [-_tmp1 - 1071357109/25000000000*g*math.sin(joint1) + (580176081/1000000000000000)*g*math.cos(joint1), -_tmp1, ]
    return _out


def reduced_gravity(q, p):
    r"""Reduced gravity forces G' = S^T G.

    Returns shape (..., 2).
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
    joint1, joint2, = _split(_q)
    g, = _split(_p)
    # Intermediate terms (2)
    _tmp0 = joint1 + joint2
    _tmp1 = (20956559/625000000)*g*np.sin(_tmp0) - 321926649/5000000000000000000*g*np.cos(_tmp0)
    # Outputs
    _out = np.zeros(_batch + (2,))
    _out[..., 0] = -_tmp1 - 1071357109/25000000000*g*np.sin(joint1) + (580176081/1000000000000000)*g*np.cos(joint1)
    _out[..., 1] = -_tmp1
    # Total ops: 21
    return _out
