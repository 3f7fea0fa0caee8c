"""Fixtures of the engine tests: derivations of the registry's and the tests' own models."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest

CONSTRAINED = Path(__file__).resolve().parents[1] / "fixtures" / "constrained_models"


@functools.cache
def stored(name: str):
    from derive.derivation import stored as _stored

    return _stored(name)


@pytest.fixture(scope="session")
def tt():
    """The tractor-trailer derivation (derive/models/tractor_trailer.py)."""
    return stored("tractor_trailer")


@pytest.fixture(scope="session")
def bicycle():
    """The Whipple bicycle's derivation (tests/fixtures/constrained_models/bicycle_tree.py:
    both wheels' rolling rows, the front contact's height, S as the named solve of its
    partition, M', V', G' by the tree's recursions; about 40 s, stored in .cache/derive),
    once for every bicycle test."""
    from derive.derivation import stored as _stored

    return _stored("bicycle_tree", folder=CONSTRAINED)


@pytest.fixture(scope="session")
def bicycle_rows(bicycle):
    """The bicycle's constraint stage (derive/mechanics/constraints.py all_constraints)."""
    return bicycle.constraints
