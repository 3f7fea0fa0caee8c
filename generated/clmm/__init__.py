# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8f1b1dfe0f94e2c4d30c58f0dc901e725fa36d8145b5a47ed46fd34902a8cdc9
# content:  sha256:5b2a3497b18c95ef98d01b11501920d5ecbefc183b7accf5c9b16702f51ef115
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "95dec3ba3c4709df9a69e4a69188c57470997ece883fd741bbb4ce246486418f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
