"""Fixtures of the C kernel tests; helpers live in ck_helpers.py."""

from __future__ import annotations

import pytest
from ck_helpers import GENERATED, compiler


@pytest.fixture(scope="session")
def cbuilt():
    """Build (if stale) and load the C backend of a model; fails if a compiler exists but the
    build does not work, skips only where there is no C compiler at all."""
    from runtime import cbackend, cbuild

    cache: dict[str, object] = {}

    def get(model: str):
        if model not in cache:
            path, what = cbuild.build(GENERATED / model)
            if path is None:
                if compiler() is None:
                    pytest.skip(f"no C compiler: {what}")
                pytest.fail(f"C build of {model} failed with a compiler present: {what}")
            cbackend.available.cache_clear()
            ok, reason = cbackend.available(model)
            assert ok, reason
            cache[model] = cbackend.load(model)
        return cache[model]

    return get
