"""Fixtures of the engine tests: derivations of the registry's and the tests' own models."""

from __future__ import annotations

import functools

import pytest


@functools.cache
def stored(name: str):
    from derive.derivation import stored as _stored

    return _stored(name)


@pytest.fixture(scope="session")
def tt():
    """The tractor-trailer derivation (derive/models/tractor_trailer.py)."""
    return stored("tractor_trailer")
