"""The imported double pendulum (derive/models/double_pendulum.py, from the URDF) and the same
pendulum written by hand from the file's numbers (tests/urdf/models/double_pendulum_by_hand.py)
give the same kernel values, to 1e-12, at 20 random states."""

from __future__ import annotations

import numpy as np
import pytest
from urdf_kernels import kernels

KERNELS = {"mass_matrix": "q", "gravity": "q", "potential_energy": "q",
           "reduced_mass_matrix": "q", "reduced_gravity": "q", "bias": "qd",
           "reduced_bias": "eta", "kinetic_energy": "eta", "forward_dynamics": "tau"}


@pytest.mark.slow  # derives the hand-written pendulum into its own package: ~25 s
def test_imported_equals_hand_written():
    imp, p = kernels("double_pendulum")
    hand, p_hand = kernels("double_pendulum_by_hand")
    assert list(p) == list(p_hand) == [9.81]
    rng = np.random.default_rng(12)
    for _ in range(20):
        q, qd, tau = (rng.uniform(-np.pi, np.pi, 2), rng.uniform(-3, 3, 2),
                      rng.uniform(-1, 1, 2))
        for name, kind in KERNELS.items():
            args = {"q": (q, p), "qd": (q, qd, p), "eta": (q, qd, p),
                    "tau": (q, qd, tau, p)}[kind]
            a, b = getattr(imp, name)(*args), getattr(hand, name)(*args)
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * np.abs(b).max(),
                                       err_msg=name)
    assert np.abs(imp.gravity(np.array([0.5, -1.0]), p)).max() > 0.1, "gravity acts"
