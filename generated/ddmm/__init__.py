# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f9f7e9c8e6fbd18de216fd6b03133165c0c4d1c9ddbba1baa34aa56e805a09ab
# content:  sha256:919dd6030996335ab3328feb5fba2b31982aa33a3bbd2200ae6cfe0a8095ba6e
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5641d7a2ae1bf5246422c3c5c413ff1ac5f5af927768deb2d8caf93514a6a22b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
