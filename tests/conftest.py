"""Shared fixtures: one derivation per model per session (SymPy is slow; the tests are not)."""

import functools
import os

import pytest
from hypothesis import settings

# Derandomized everywhere (CI, `make test`, a bare pytest): the same examples every run, so a
# failure reproduces and consecutive runs agree. HYPOTHESIS_PROFILE=explore draws new ones.
settings.register_profile("fixed", derandomize=True, deadline=None, max_examples=25,
                          database=None, print_blob=True)
settings.register_profile("explore", deadline=None, max_examples=200)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "fixed"))


@functools.cache
def derivation(name: str):
    from derive.derivation import derive
    from derive.models import load

    return derive(load(name))


@pytest.fixture(scope="session")
def wmr_derivation():
    return derivation("wmr")
