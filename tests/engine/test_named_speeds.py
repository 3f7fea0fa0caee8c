"""Model names cannot collide with the kernels' own: the tractor-trailer's speed is named
``v`` (the argument of ``<family>_linearizing_torque(q, eta, v, p)``) and a variant's is named
``u`` (the argument of ``linearizing_torque(q, eta, u, p)``). Both derive, build in C, and their
torque kernels give the commanded derivative, batched and single-state, NumPy and C."""

from __future__ import annotations

import dataclasses
import importlib
from pathlib import Path

import numpy as np
import pytest

from derive.derivation import derive
from derive.emit.render import render_model
from derive.models.tractor_trailer import MODEL
from derive.spec import Var

GENERATED = Path(__file__).resolve().parents[2] / "generated"
U_MODEL = dataclasses.replace(MODEL, name="tt_u", speeds=(Var("u", "m/s", "forward speed"),
                                                           MODEL.speeds[1]))


@pytest.fixture(scope="module")
def kernels(tmp_path_factory):
    """{model: {"numpy": module, "c": module}} for tractor_trailer (generated/) and tt_u
    (derived here into a scratch folder added to the ``generated`` package)."""
    import generated
    from runtime.package import cbackend, cbuild
    from tests.ckernels.ck_helpers import compiler

    root = tmp_path_factory.mktemp("generated")
    (root / "tt_u").mkdir()
    for fname, text in render_model(derive(U_MODEL), "test").items():
        (root / "tt_u" / fname).write_text(text)
    generated.__path__.append(str(root))
    out = {}
    try:
        for name, folder in (("tractor_trailer", GENERATED / "tractor_trailer"),
                             ("tt_u", root / "tt_u")):
            path, what = cbuild.build(folder)
            if path is None:
                if compiler() is None:
                    pytest.skip(f"no C compiler: {what}")
                pytest.fail(f"C build of {name} failed with a compiler present: {what}")
            cbackend.available.cache_clear()
            out[name] = {"numpy": importlib.import_module(f"generated.{name}.kernels"),
                         "c": cbackend.load(name)}
        yield out
    finally:
        generated.__path__.remove(str(root))


CASES = [(m, b, n) for m in ("tractor_trailer", "tt_u") for b in ("numpy", "c")
         for n in (None, 16)]


def _states(K, n, seed=5):
    rng = np.random.default_rng(seed)
    shape = () if n is None else (n,)
    q = rng.uniform(-2, 2, shape + (4,))
    q[..., 2] = q[..., 3] + rng.uniform(0.3, 1.2, shape)  # trailer bent: headings steerable
    eta = rng.uniform(-2, 2, shape + (2,))
    cmd = rng.normal(size=shape + (2,))
    p = np.broadcast_to(K.DEFAULTS, shape + (len(K.DEFAULTS),))
    return q, eta, cmd, p


@pytest.mark.parametrize("model, backend, n", CASES)
def test_linearizing_torque_gives_the_commanded_speed_derivative(kernels, model, backend, n):
    K = kernels[model][backend]
    assert K.SPEEDS[0] == ("v" if model == "tractor_trailer" else "u")
    q, eta, u, p = _states(K, n)
    tau = K.linearizing_torque(q, eta, u, p)
    etad = K.forward_dynamics(q, eta, tau, p)[..., 4:]
    assert np.allclose(etad, u, rtol=1e-10, atol=1e-10)
    other = K.linearizing_torque(q, eta, u + 1.0, p)
    assert not np.allclose(other, tau)  # the command is used, not a speed of the same name


@pytest.mark.parametrize("family", ["lookahead", "headings"])
@pytest.mark.parametrize("model, backend, n", CASES)
def test_family_torque_gives_the_commanded_output_derivative(kernels, model, backend, n,
                                                             family):
    K = kernels[model][backend]
    q, eta, v, p = _states(K, n)
    tau = getattr(K, f"{family}_linearizing_torque")(q, eta, v, p)
    etad = K.forward_dynamics(q, eta, tau, p)[..., 4:]
    Phi = getattr(K, f"{family}_decoupling")(q, eta, p)
    drift = getattr(K, f"{family}_drift")(q, eta, p)
    ydd = drift + np.einsum("...ij,...j->...i", Phi, etad)
    assert np.allclose(ydd, v, rtol=1e-9, atol=1e-9)
    other = getattr(K, f"{family}_linearizing_torque")(q, eta, v + 1.0, p)
    assert not np.allclose(other, tau)
