"""An independent check of every model's dynamics: sympy.physics.mechanics' KanesMethod on the
same bodies and velocity constraints (dependent speeds, derive/emit/kanes.py) against the generated
reduced_mass_matrix, reduced_bias (+ reduced_gravity) and forward_dynamics kernels at random
states; spatial bodies, gravity and wheels as derive/emit/kanes.py builds them from mechanics' own
frames and points."""

from __future__ import annotations

import numpy as np
import pytest

from derive.emit import kanes
from derive.models import NAMES
from runtime.package.kernels import load

from .conftest import stored

#: KanesMethod on a six-joint URDF arm takes minutes: `make test-all` (tests/urdf/ checks
#: them against Pinocchio in `make test`).
SLOW = ("ur5", "mobile_ur5")


@pytest.fixture(scope="module", params=[pytest.param(n, marks=pytest.mark.slow) if n in SLOW
                                        else n for n in NAMES])
def case(request):
    dv = stored(request.param)
    return dv, kanes.build(dv.model, dv.S), load(request.param)


def test_reduced_dynamics_match_kanes_method(case):
    dv, kane, K = case
    rng = np.random.default_rng(11)
    n, m = len(dv.model.q), len(dv.model.eta)
    for _ in range(4):
        q, eta = rng.uniform(-2, 2, n), rng.uniform(-2, 2, m)
        p = K.DEFAULTS * rng.uniform(0.8, 1.2, len(K.DEFAULTS))
        MK, VK = kanes.reduced(kane, dv.S, q, eta, p)
        Mr, Vr = K.reduced_mass_matrix(q, p), K.reduced_bias(q, eta, p)
        if "reduced_gravity" in K.KERNELS:  # KanesMethod's forcing holds the weights too
            Vr = Vr + K.reduced_gravity(q, p)
        scale = np.abs(MK).max()
        assert np.abs(Mr - MK).max() <= 1e-12 * scale
        assert np.abs(Vr - VK).max() <= 1e-12 * max(scale * (eta @ eta), 1.0)
        # forward dynamics with no input: eta' = -M'^-1 V' from KanesMethod's equations
        etad = K.forward_dynamics(q, eta, np.zeros(m), p)[n:]
        assert etad == pytest.approx(np.linalg.solve(MK, -VK), rel=1e-9, abs=1e-12)
