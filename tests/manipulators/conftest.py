"""Fixtures of the mobile-manipulator tests; helpers live in mm_helpers.py."""

import numpy as np
import pytest


@pytest.fixture
def rng() -> np.random.Generator:
    """A seeded generator; the seed is printed so a failure can be replayed."""
    seed = 20240401
    print(f"random seed {seed}")
    return np.random.default_rng(seed)
