"""The compiled RK4 and tracking steppers against the Python loop over the same kernels."""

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


def test_track_matches_python_loop(cbuilt):
    """wmr circle family: the compiled closed loop = the same law written with the kernels."""
    if "wmr" not in c_models():
        pytest.skip("no wmr")
    C = cbuilt("wmr")
    p = C.DEFAULTS.copy()
    c = np.array([0.0, 0.0, 1.0])  # circle centre and radius
    entries = C.FAMILIES["circle"]["output_entries"]
    i1, i2, i1d = (entries.index(n) for n in ("y1", "y2", "y1_dot"))
    k1, k2, k3, speed = 40.0, 400.0, 4.0, 1.0
    G = np.zeros((2, len(entries)))
    G[0, i1d], G[0, i1], G[1, i2] = k1, k2, k3
    yref = np.zeros(len(entries))
    yref[i2] = speed
    x0 = np.array([0.0, -1.2, 0.0, 0.0, 2.0, 2.0])  # outside the CCW circle, heading along it
    steps, h = 400, 1e-3
    rec, xf, status = C.circle_rk4_track(x0, c, G, yref, p, p, h, steps)
    assert status == "ok" and len(rec["x"]) == steps
    x = x0.copy()
    for k in range(steps):
        q, eta = x[:4], x[4:]
        y = C.circle_output(q, eta, c, p)
        # v = -G (y - yref), summed in the C loop's order (BLAS may use another)
        v = -np.array([sum(G[i, j] * (y[j] - yref[j]) for j in range(len(y))) for i in range(2)])
        tau = C.circle_linearizing_torque(q, eta, v, c, p)
        assert np.array_equal(rec["x"][k], x) and np.array_equal(rec["tau"][k], tau)
        assert rec["det"][k] == C.circle_det_decoupling(q, eta, c, p)
        x = rk4_step(lambda t, xx, tau=tau: C.forward_dynamics(xx[:4], xx[4:], tau, p), 0.0,
                     x, h)
    assert np.array_equal(xf, x)
    # a torque bound stops the run at the first instant above it, with that row recorded
    rec, _, status = C.circle_rk4_track(x0, c, G, yref, p, p, h, steps, tau_max=1e-6)
    assert status == "torque" and len(rec["x"]) == 1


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
    for i, k in enumerate(man["kernels"]):
        m = getattr(lib, f"{model}_kernel_meta")(i)
        assert m == getattr(lib, f"{model}_{k['name']}_meta")()
        assert s(m.name).decode() == k["name"] and s(m.meaning).decode() == k["meaning"]
        assert [s(m.args[j].name).decode() for j in range(m.n_args)] == k["args"]
        assert m.ndim == len(k["shape"])
        assert m.out_size == int(np.prod(k["shape"]))
    assert getattr(lib, f"{model}_kernel_meta")(len(man["kernels"])) == ffi.NULL
