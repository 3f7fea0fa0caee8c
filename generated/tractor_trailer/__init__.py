# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2c3f09bb8589651bbb7e8292b6bf78e6f04338b424708bdc216d3bf73c2c2100
# content:  sha256:91ad9e014094a4946e22f48e2eba3bf46439f428c28d013c3556c27161328ceb
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "eb15d0b57d4a5caf8d5bfc84dc21c4a98ea341e1fc9089872ad25c800cdadc52"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
