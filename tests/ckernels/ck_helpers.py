"""Helpers of the C kernel tests: which models have C sources, the compiler, and random
arguments for any kernel (seeded; the seed is in every failure message)."""

from __future__ import annotations

import json
import shutil
import sysconfig
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
SEED = 20240501


def c_models() -> list[str]:
    """Generated models that ship kernels.c."""
    return sorted(p.parent.name for p in GENERATED.glob("*/kernels.c"))


def manifest(model: str) -> dict:
    return json.loads((GENERATED / model / "manifest.json").read_text())


def kernel_cases() -> list[tuple[str, str]]:
    return [(m, k["name"]) for m in c_models() for k in manifest(m)["kernels"].values()]


def compiler() -> str | None:
    """The C compiler Python's build would use, if it is on PATH."""
    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    return shutil.which(cc) or shutil.which("cc") or shutil.which("gcc")


def family_of(man: dict, kernel: str) -> str | None:
    fams = sorted(man["families"], key=len, reverse=True)
    return next((f for f in fams if kernel.startswith(f + "_")), None)


def random_args(man: dict, kernel: str, n: int, rng: np.random.Generator) -> list[np.ndarray]:
    """Arguments of shape (n, size) for ``kernel``: coordinates and speeds in [-2, 2],
    parameters within +-20 % of their defaults, family constants and inputs normal, the law's
    gains g (k1, k2, k3, y2d) in [-2, 2]."""
    spec = man["kernels"][kernel]
    fam = family_of(man, kernel)
    sizes = {"q": len(man["coordinates"]), "qd": len(man["coordinates"]),
             "eta": len(man["speeds"]), "tau": len(man["inputs"]), "u": len(man["speeds"]),
             "pose": 5, "g": 4}
    defaults = np.array([p["default"] for p in man["params"]], dtype=float)
    out = []
    for a in spec["args"]:
        if a == "p":
            out.append(defaults * rng.uniform(0.8, 1.2, size=(n, len(defaults))))
        elif a == "c":
            out.append(rng.normal(size=(n, len(man["families"][fam]["constants"]))))
        elif a == "v":
            out.append(rng.normal(size=(n, len(man["families"][fam]["outputs"]))))
        else:
            out.append(rng.uniform(-2.0, 2.0, size=(n, sizes[a])))
    return out
