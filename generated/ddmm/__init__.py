# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9e8c36e56927248d5285633e56e986da99c229fc783910c7ed9ace3dc99864c5
# content:  sha256:7d55b9cda3add281a448dde45a66a474c54ead0a74b8bfc2ea331424497aa75f
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4ecb142ad15196b802b534746477bf1bdc248708092eee296da99db002d0e4ef"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
