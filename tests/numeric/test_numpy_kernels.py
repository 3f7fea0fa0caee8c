"""The NumPy backend's kernels (kernels.py: one body on floats for one state, the same body on
arrays for a batch; derive/emit/pybody.py), every model:

* the forward dynamics (LDL^T of S^T M S for three speeds or more) satisfy the reduced
  equations of motion written with the other kernels: M' eta' + V' (+ G') = S^T E tau, that
  is linearizing_torque(q, eta, eta') = S^T E tau;
* one state and a batch give the same numbers, whatever the batch's leading axes, and a
  batch larger than one pass (CHUNK) too; one state follows every change of the parameter
  vector (its parameter-only terms are reused while p's bytes are unchanged);
* where the floats raise (a parameter making M' singular), the kernel returns NumPy's inf
  or nan instead, as the array path does;
* the plant's RK4 (``rk4_forward_dynamics``) is runtime/integrate.py's rk4_step on the same
  kernel, to the bit.
"""

from __future__ import annotations

import importlib
import warnings

import numpy as np
import pytest

from runtime.integrate import rk4_step
from runtime.package.kernels import known_models

MODELS = [m for m in known_models() if m in ("wmr", "ddmm", "clmm", "tractor_trailer",
                                             "rolling_disc", "spatial_mm", "double_pendulum",
                                             "ur5")]


def kernels(model):
    return importlib.import_module(f"generated.{model}.kernels")


def states(K, n, seed=0):
    rng = np.random.default_rng(seed)
    shape = (n,) if n else ()
    return (rng.uniform(-1, 1, shape + (len(K.COORDINATES),)),
            rng.uniform(-1, 1, shape + (len(K.SPEEDS),)),
            rng.uniform(-1, 1, shape + (len(K.INPUTS),)))


def args_of(K, name, n, seed=0):
    """Random arguments of kernel ``name`` (constants near 1.5, gains positive)."""
    rng = np.random.default_rng(seed)
    fam = max((f for f in K.FAMILIES if name.startswith(f + "_")), key=len, default=None)
    size = {"q": len(K.COORDINATES), "qd": len(K.COORDINATES), "eta": len(K.SPEEDS),
            "u": len(K.SPEEDS), "tau": len(K.INPUTS), "pose": 5, "g": 4,
            "c": len(K.FAMILIES[fam]["constants"]) if fam else 0,
            "v": len(K.FAMILIES[fam]["outputs"]) if fam else 0}
    shape = (n,) if n else ()
    return [K.DEFAULTS.copy() if a == "p" else
            rng.uniform(-1, 1, shape + (size[a],)) + (1.5 if a in ("c", "g") else 0.0)
            for a in K.KERNELS[name]["args"]]


@pytest.mark.parametrize("model", MODELS)
def test_forward_dynamics_satisfy_the_reduced_equations_of_motion(model):
    K = kernels(model)
    q, eta, tau = states(K, 300)
    p = K.DEFAULTS
    nq = len(K.COORDINATES)
    S = K.null_space(q, p)
    E = K.input_matrix(q, p)
    generalized = np.einsum("nij,nik,nk->nj", S, E, tau)  # S^T E tau
    for got in (K.forward_dynamics(q, eta, tau, p),
                np.array([K.forward_dynamics(*a, p) for a in zip(q, eta, tau, strict=True)])):
        np.testing.assert_allclose(got[:, :nq], np.einsum("nij,nj->ni", S, eta), rtol=1e-12,
                                   atol=1e-12)
        back = K.linearizing_torque(q, eta, got[:, nq:], p)
        scale = np.abs(generalized).max() + np.abs(K.reduced_bias(q, eta, p)).max()
        np.testing.assert_allclose(back, generalized, rtol=0, atol=1e-10 * scale)


@pytest.mark.parametrize("model", MODELS)
def test_one_state_equals_the_batch_for_every_kernel(model):
    K = kernels(model)
    for name in K.KERNELS:
        f = getattr(K, name)
        batch = args_of(K, name, 5)
        with np.errstate(all="ignore"):
            B = f(*batch)
            for i in (0, 3):
                one = f(*[a if a.ndim == 1 else a[i] for a in batch])
                np.testing.assert_allclose(one, B[i], rtol=1e-14, atol=1e-14, err_msg=name)
        assert B.shape == (5, *K.KERNELS[name]["shape"]), name


@pytest.mark.parametrize("model", ["wmr", "ddmm"])
def test_leading_axes_broadcast_and_long_batches_span_passes(model):
    K = kernels(model)
    n = K.CHUNK * 2 + 17
    q, eta, tau = states(K, n, seed=1)
    P = np.tile(K.DEFAULTS, (n, 1)) * np.random.default_rng(2).uniform(0.9, 1.1, (n, 1))
    flat = K.forward_dynamics(q, eta, tau, P)
    rows = np.array([K.forward_dynamics(q[i], eta[i], tau[i], P[i]) for i in range(0, n, 97)])
    np.testing.assert_allclose(flat[::97], rows, rtol=1e-14, atol=1e-14)
    m = 3 * 5
    grid = K.forward_dynamics(q[:m].reshape(3, 5, -1), eta[:1], tau[:m].reshape(3, 5, -1),
                              K.DEFAULTS)
    assert grid.shape == (3, 5, len(K.COORDINATES) + len(K.SPEEDS))
    np.testing.assert_allclose(grid.reshape(m, -1),
                               K.forward_dynamics(q[:m], np.tile(eta[0], (m, 1)), tau[:m],
                                                  K.DEFAULTS), rtol=1e-14, atol=1e-14)


@pytest.mark.parametrize("model", ["clmm", "spatial_mm"])
def test_one_state_follows_every_change_of_the_parameters(model):
    # one state reuses the parameter-only terms while p's bytes are those they were computed
    # from (kernels.py.jinja); a vector changed in place, a new one, and the plant's RK4 (the
    # same terms, from a list) in between must each give the batch path's numbers
    K = kernels(model)
    q, eta, tau = states(K, 0, seed=3)

    def batch(p):
        return K.forward_dynamics(q[None, :], eta[None, :], tau[None, :], p)[0]

    p = K.DEFAULTS.copy()
    for change in (None, "in place", "new", "rk4 between", "back"):
        if change == "in place":
            p *= np.linspace(0.8, 1.2, len(p))
        elif change == "new":
            p = p * 1.1
        elif change == "rk4 between":
            K.rk4_forward_dynamics(q, eta, tau, K.DEFAULTS, 1e-3, 1)
        elif change == "back":
            p = K.DEFAULTS.copy()
        for _ in range(2):  # computing the terms, then reusing them
            np.testing.assert_allclose(K.forward_dynamics(q, eta, tau, p), batch(p),
                                       rtol=1e-12, atol=1e-12, err_msg=change)


def test_a_singular_parameter_gives_inf_or_nan_not_an_exception():
    K = kernels("ddmm")
    q, eta, tau = states(K, 0)
    p = K.DEFAULTS.copy()
    p[list(K.PARAMS).index("b")] = 0.0  # half the wheel track: M' has 1/b^2 terms
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        one = K.forward_dynamics(q, eta, tau, p)
        many = K.forward_dynamics(q[None, :], eta[None, :], tau[None, :], p)
    assert one.shape == many[0].shape and not np.isfinite(one).all()
    np.testing.assert_array_equal(np.isfinite(one), np.isfinite(many[0]))


@pytest.mark.parametrize("model", ["wmr", "ddmm", "spatial_mm"])
def test_rk4_is_integrate_rk4_step_on_the_same_kernel(model):
    K = kernels(model)
    q, eta, tau = states(K, 0, seed=4)
    p, h, nq = K.DEFAULTS, 1e-3, len(K.COORDINATES)
    taus = np.random.default_rng(5).uniform(-1, 1, (20, len(K.INPUTS)))
    got = K.rk4_forward_dynamics(q, eta, taus, p, h, 20)
    x = np.concatenate([q, eta])
    for k in range(20):
        x = rk4_step(lambda t, y, k=k: K.forward_dynamics(y[:nq], y[nq:], taus[k], p), 0.0, x, h)
        assert np.array_equal(got[k], x), k
    held = K.rk4_forward_dynamics(q, eta, taus[0], p, h, 5)
    np.testing.assert_array_equal(held, K.rk4_forward_dynamics(q, eta, np.tile(taus[0], (5, 1)),
                                                               p, h, 5))
