"""Shared fixtures: one derivation per model per session (SymPy is slow; the tests are not)."""

import functools
import os

import pytest
from hypothesis import settings

settings.register_profile("ci", derandomize=True, deadline=None, max_examples=25)
settings.register_profile("dev", deadline=None, max_examples=25)
settings.load_profile("ci" if os.environ.get("CI") else "dev")


@functools.cache
def derivation(name: str):
    from derive.derivation import derive
    from derive.models import load

    return derive(load(name))


@pytest.fixture(scope="session")
def wmr_derivation():
    return derivation("wmr")
