# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4672cd2b48fa400f07b457d2d35f469ebcebb6c89a0789ce22d4a2d1ca3aa803
# content:  sha256:f078a58ce28491d6dffe3351306e79abff0e2008e191fbc1ab3bc8dc42ca2ec0
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "828274de60f317bfa3d7991bd9e8f112d3c0c8f7b32e9a0144d57af5a07d0991"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
