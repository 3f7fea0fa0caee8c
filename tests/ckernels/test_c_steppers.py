"""The compiled RK4 steppers against the Python loop over the same kernels."""

from __future__ import annotations

import importlib

import numpy as np
import pytest
from ck_helpers import SEED, c_models, manifest, random_args

from runtime.integrate import rk4_step


def _state(man, rng):
    q, eta, tau, p = random_args(man, "forward_dynamics", 1, rng)
    return q[0], 0.3 * eta[0], 0.2 * tau[0], np.array([d["default"] for d in man["params"]])


@pytest.mark.parametrize("model", c_models())
def test_rk4_matches_python_rk4(cbuilt, model):
    """Same operation order as runtime.integrate.rk4_step: identical bits on the C kernels,
    1e-12 from the NumPy kernels."""
    C = cbuilt(model)
    N = importlib.import_module(f"generated.{model}.kernels")
    man = manifest(model)
    rng = np.random.default_rng([SEED, 11])
    q, eta, _, p = _state(man, rng)
    nq, steps, h = len(q), 50, 1e-3
    taus = 0.2 * rng.normal(size=(steps, len(man["inputs"])))
    got = C.rk4_forward_dynamics(q, eta, taus, p, h, steps)
    for K, exact in ((C, True), (N, False)):
        x = np.r_[q, eta]
        ref = []
        for k in range(steps):
            x = rk4_step(lambda t, xx, k=k, K=K: K.forward_dynamics(xx[:nq], xx[nq:], taus[k], p),
                         0.0, x, h)
            ref.append(x)
        ref = np.array(ref)
        if exact:
            assert np.array_equal(got, ref)
        else:
            np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
    # one torque held over the whole horizon = the same torque given per step
    held = C.rk4_forward_dynamics(q, eta, taus[0], p, h, steps)
    assert np.array_equal(held, C.rk4_forward_dynamics(q, eta, np.tile(taus[0], (steps, 1)),
                                                       p, h, steps))


@pytest.mark.parametrize("model", c_models())
def test_rk4_batch_equals_single(cbuilt, model):
    C = cbuilt(model)
    man = manifest(model)
    rng = np.random.default_rng([SEED, 12])
    n, steps, h = 21, 30, 1e-3
    q, eta, tau, p = random_args(man, "forward_dynamics", n, rng)
    x0, tau = np.c_[q, 0.3 * eta], 0.2 * tau
    traj = C.rk4_forward_dynamics_batch(x0, tau, p, h, steps, trajectory=True, threads=1)
    final = C.rk4_forward_dynamics_batch(x0, tau, p, h, steps, threads=1)
    nq = q.shape[1]
    for i in range(n):
        one = C.rk4_forward_dynamics(x0[i, :nq], x0[i, nq:], tau[i], p[i], h, steps)
        assert np.array_equal(traj[i], one)
        assert np.array_equal(final[i], one[-1])


@pytest.mark.parametrize("model", c_models())
def test_metadata_matches_manifest(cbuilt, model):
    """<kernel>_meta() and <model>_model_meta() describe the kernels as manifest.json does."""
    C = cbuilt(model)
    man = manifest(model)
    ffi, lib = C.ffi, C.lib
    s = ffi.string
    mm = getattr(lib, f"{model}_model_meta")()
    assert s(mm.name).decode() == model
    assert s(mm.params).decode().split(",") == [p["name"] for p in man["params"]]
    assert [mm.defaults[i] for i in range(mm.np)] == [p["default"] for p in man["params"]]
    assert mm.n_kernels == len(man["kernels"])
    names = [s(getattr(lib, f"{model}_kernel_meta")(i).name).decode()
             for i in range(mm.n_kernels)]
    assert sorted(names) == sorted(man["kernels"])
    for i, name in enumerate(names):
        k = man["kernels"][name]
        m = getattr(lib, f"{model}_kernel_meta")(i)
        assert m == getattr(lib, f"{model}_{k['name']}_meta")()
        assert s(m.name).decode() == k["name"] and s(m.meaning).decode() == k["meaning"]
        assert [s(m.args[j].name).decode() for j in range(m.n_args)] == k["args"]
        assert m.ndim == len(k["shape"])
        assert m.out_size == int(np.prod(k["shape"]))
    assert getattr(lib, f"{model}_kernel_meta")(len(man["kernels"])) == ffi.NULL
