# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f626e0c6eb56ea1129954eb5d9aec4151af0b0f1ab9211405ce7a9099a729203
# content:  sha256:3d86dfc2e5d3df58e732072ac5a8a22a073e85f0e08353edd143bd65252c50eb
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "756f53885c2437011fc4bf8c8c9011899b45b506003bea17b9b5cd5af4bbff6c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
