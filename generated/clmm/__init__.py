# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5a5c3ec984b8dee47a8a8c157ba3ddce5cee1f4a0de8b40509fa00b607ce6171
# content:  sha256:9f6948b16e7fd8471180c953adac4d4dd1efeedee19e2d888bf326b4af8c80cf
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f12cccf9479cb50fbf10266214f0bce879cd4ba0a79580cac6a5673bb0f22b59"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
