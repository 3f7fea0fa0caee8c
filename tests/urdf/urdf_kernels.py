"""Generated kernels of the URDF robots: the registry's (generated/) or the tests' own model
files (tests/urdf/models/), derived once into .cache/urdf/generated (``python -m derive``
skips them while their inputs are unchanged)."""

from __future__ import annotations

import functools
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
MODELS = Path(__file__).resolve().parent / "models"
SCRATCH = ROOT / ".cache" / "urdf" / "generated"


@functools.cache
def _scratch() -> Path:
    subprocess.run([sys.executable, "-m", "derive", "--models", str(MODELS), "--out",
                    str(SCRATCH)], cwd=ROOT, check=True, capture_output=True)
    import generated

    if str(SCRATCH) not in generated.__path__:
        generated.__path__.append(str(SCRATCH))
    return SCRATCH


def derived(model: str) -> bool:
    """Whether generated/<model>/ exists (a registry model derived by `make derive`)."""
    return (ROOT / "generated" / model / "kernels.py").is_file()


@functools.cache
def kernels(model: str):
    """(kernel module, default parameter vector) of ``model``."""
    from derive.models import NAMES
    from runtime.package import kernels as rk

    if model not in NAMES:
        _scratch()
    k = rk.load(model)
    p = np.array([prm["default"] for prm in rk.manifest(model)["params"]], float)
    return k, p
