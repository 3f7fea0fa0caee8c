"""The batched C entry point gives exactly the results of N single calls.

The batch loop is one template for every kernel, so a representative subset is tested: per
model one kernel of each emitted shape (a matrix block, a fused law, a Jacobian block, a
kernel with a linear solve, a scalar); what each kernel computes is checked against NumPy
in test_c_vs_numpy.py and against physics in tests/physics.
"""

from __future__ import annotations

import zlib

import numpy as np
import pytest
from ck_helpers import SEED, kernel_cases, manifest, random_args

#: One kernel per emitted shape (suffixes of kernel names; the first match per model).
SHAPES = ("mass_matrix", "forward_dynamics", "kinetic_energy", "_law",
          "_det_factors_D_q", "_linearizing_torque")


def representative_cases() -> list[tuple[str, str]]:
    out = []
    for suffix in SHAPES:
        seen = set()
        for model, kernel in kernel_cases():
            if model not in seen and kernel.endswith(suffix):
                out.append((model, kernel))
                seen.add(model)
    return out


@pytest.mark.parametrize(("model", "kernel"), representative_cases())
def test_batch_equals_single_calls(cbuilt, model, kernel):
    C = cbuilt(model)
    rng = np.random.default_rng([SEED, 7, zlib.crc32(kernel.encode())])
    n = 37  # not a multiple of the block size: exercises the partial last block
    args = random_args(manifest(model), kernel, n, rng)
    args[-1] = args[-1][0]  # one parameter vector for all states (stride 0)
    batch = getattr(C, f"{kernel}_batch")(*args, threads=1)
    single = np.array([getattr(C, kernel)(*[a[i] if a.ndim == 2 else a for a in args])
                       for i in range(n)])
    assert batch.shape == single.shape
    assert np.array_equal(batch, single, equal_nan=True), f"{model}.{kernel} (seed {SEED})"
    # the NumPy-signature function dispatches batches to the same entry point
    assert np.array_equal(getattr(C, kernel)(*args), single, equal_nan=True)


@pytest.mark.parametrize("model", sorted({m for m, _ in kernel_cases()}))
def test_threaded_batch_and_broadcasting(cbuilt, model):
    """Split over threads, with leading batch axes and broadcasting, still the same bits."""
    from runtime.package import cbackend

    C = cbuilt(model)
    man = manifest(model)
    rng = np.random.default_rng([SEED, 8])
    n = cbackend.PARALLEL_MIN + 5
    q, eta, tau, p = random_args(man, "forward_dynamics", n, rng)
    one = C.forward_dynamics_batch(q, eta, tau, p[0], threads=1)
    two = C.forward_dynamics_batch(q, eta, tau, p[0], threads=2)
    assert np.array_equal(one, two)
    # (a, b, size) batches broadcast against (b, size) and (size,) like the NumPy kernels
    q3 = q[:12].reshape(3, 4, -1)
    got = C.forward_dynamics(q3, eta[:4], tau[0], p[0])
    assert got.shape == (3, 4, one.shape[-1])
    assert np.array_equal(got[2, 1], C.forward_dynamics(q3[2, 1], eta[1], tau[0], p[0]))


def test_bad_shapes_raise(cbuilt):
    C = cbuilt("wmr") if "wmr" in {m for m, _ in kernel_cases()} else pytest.skip("no wmr")
    with pytest.raises(ValueError, match="last axis"):
        C.mass_matrix(np.zeros(3), C.DEFAULTS)
    with pytest.raises(ValueError):
        C.mass_matrix_batch(np.zeros((5, 4)), np.zeros((4, len(C.PARAMS))))
