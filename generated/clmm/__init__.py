# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:edec36c41b7baf554386e58af9e9ce59f78256128c17d32a06cbce917c8bc756
# content:  sha256:31f6edebfb21c5df9eed0cc4cc20acf09f1cae98d1eef6db7cc8e0890553c1b1
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "43b1f27861bc0ab0763001f5ccbe71ee41a65265e9992605b430886c1d194a9b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
