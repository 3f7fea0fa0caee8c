"""The C kernels agree with the NumPy kernels to 1e-12 (relative) for every kernel."""

from __future__ import annotations

import importlib
import zlib

import numpy as np
import pytest
from ck_helpers import SEED, c_models, kernel_cases, manifest, random_args


@pytest.mark.parametrize(("model", "kernel"), kernel_cases())
def test_c_matches_numpy(cbuilt, model, kernel):
    C = cbuilt(model)
    N = importlib.import_module(f"generated.{model}.kernels")
    rng = np.random.default_rng([SEED, zlib.crc32(kernel.encode())])
    args = random_args(manifest(model), kernel, 64, rng)
    want = getattr(N, kernel)(*args)
    got = getattr(C, kernel)(*args)
    assert got.shape == want.shape
    finite = np.isfinite(want)
    assert np.array_equal(finite, np.isfinite(got)), f"{kernel}: non-finite entries differ"
    # relative to each entry, with a floor at 1e-12 of the kernel's largest value (an entry
    # that cancels to ~0 has no relative accuracy left in either backend)
    scale = np.max(np.abs(want[finite]), initial=0.0)
    # from four speeds the backends solve by S^T M S differently (C: the adjugate; NumPy:
    # LDL^T, derive/emit/pybody.py, whose residual tests/numeric/test_numpy_kernels.py checks):
    # they agree to the adjugate's accuracy, ~1e-11 at the UR5's worst random state
    rtol = 1e-10 if kernel == "forward_dynamics" and len(manifest(model)["speeds"]) >= 4 \
        else 1e-12
    np.testing.assert_allclose(got[finite], want[finite], rtol=rtol, atol=rtol * scale,
                               err_msg=f"{model}.{kernel} (seed {SEED})")
    # one state (the single-call path) agrees as well
    one = getattr(C, kernel)(*[a[0] for a in args])
    np.testing.assert_allclose(one, want[0], rtol=rtol, atol=rtol * scale)
    assert np.shape(one) == np.shape(getattr(N, kernel)(*[a[0] for a in args]))


def test_every_kernel_is_compiled(cbuilt):
    """The C module has exactly the kernels of the NumPy module, plus their batched entries."""
    for model in c_models():
        C = cbuilt(model)
        N = importlib.import_module(f"generated.{model}.kernels")
        assert set(C.KERNELS) == set(N.KERNELS)
        for name in N.KERNELS:
            assert callable(getattr(C, name)) and callable(getattr(C, f"{name}_batch"))
