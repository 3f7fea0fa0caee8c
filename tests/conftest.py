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


@pytest.fixture(scope="session")
def cbuilt():
    """``cbuilt(model)``: build the model's C extension if stale and load the C backend.

    Fails if a C compiler exists but the build does not work; skips only where there is no
    C compiler at all (never because an extension is merely stale or missing).
    """
    import shutil
    import sysconfig
    from pathlib import Path

    from runtime.package import cbackend, cbuild

    generated = Path(__file__).resolve().parents[1] / "generated"
    cache: dict[str, object] = {}

    def get(model: str):
        if model not in cache:
            path, what = cbuild.build(generated / model)
            if path is None:
                cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
                if not (shutil.which(cc) or shutil.which("cc") or shutil.which("gcc")):
                    pytest.skip(f"no C compiler: {what}")
                pytest.fail(f"C build of {model} failed with a compiler present: {what}")
            cbackend.available.cache_clear()
            ok, reason = cbackend.available(model)
            assert ok, reason
            cache[model] = cbackend.load(model)
        return cache[model]

    return get


@pytest.fixture(scope="session")
def diffdrive_kernels():
    """The NumPy kernels of tests/fixtures/models/diffdrive.py (wmr's physics, renamed and
    reordered), derived once into .cache/fixtures/generated (``python -m derive`` skips it
    while its inputs are unchanged); ``runtime.package.kernels.load("diffdrive")`` and
    ``runtime.package.kernels.manifest("diffdrive")`` find it from then on."""
    import subprocess
    import sys
    from pathlib import Path

    import generated
    from runtime.package import kernels

    root = Path(__file__).resolve().parents[1]
    out = root / ".cache" / "fixtures" / "generated"
    subprocess.run([sys.executable, "-m", "derive", "--models",
                    str(root / "tests" / "fixtures" / "models"), "--out", str(out)],
                   cwd=root, check=True, capture_output=True)
    if str(out) not in generated.__path__:
        generated.__path__.append(str(out))
    return kernels.load("diffdrive")
