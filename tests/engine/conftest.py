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
def bicycle_rows():
    """The Whipple bicycle's constraint stage (tests/fixtures/constrained_models/bicycle.py:
    both wheels' rolling rows and the front contact's height; about 20 s), once for every
    bicycle test."""
    from derive.mechanics import constraints
    from derive.mechanics.planar import trig_form
    from derive.mechanics.trigform import choose
    from derive.models import load

    model = load("bicycle", CONSTRAINED)
    with trig_form(choose(model)):
        return constraints.all_constraints(model)


@pytest.fixture(scope="session")
def bicycle_assembly(bicycle_rows):
    """The bicycle's numerical assembly (derive/linearize.py _Assembly; about 20 s)."""
    from derive.linearize import _Assembly
    from derive.mechanics.planar import trig_form
    from derive.mechanics.trigform import choose
    from derive.models import load

    model = load("bicycle", CONSTRAINED)
    with trig_form(choose(model)):
        return _Assembly(model, bicycle_rows)
