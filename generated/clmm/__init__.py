# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:de95d8d9517a90827de3b8ac93b6e028889dc4aa3e78f8fa15c28f30080de561
# content:  sha256:7e03aa65e01d33ad786456c9643ddac012415a89f8dcf8a135c6f1339a480aad
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "028de71ef31427eb3e65f7b95c1986933ef4b2ee4749a289bea9a62dd7df045c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
