# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:530814da6bb57b89ce07fa8e46487fa0e6e627717dc071ea0cfa8d763173a9a5
# content:  sha256:03fc01d58ab57735cf3ad15ea1b4b4637117ffadea4eef3ac4c5b451d3f33068
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dc0c15f60005df87af7e50a3f8aa1337b1e10bb70d4a1c709a89df4afa1a9eae"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
