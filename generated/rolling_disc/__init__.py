# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:454237025ecf9f35e840a689d914a40f00b1d402fc9142ec03110e3ca4e51c32
# content:  sha256:0f94e7131b99e3392e62f43e6eb9bc7235116aae46ea9d2a6fcf71bb912be9f6
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "380dfe29b9444e8fae7121412b1d308d1349b4626bfef0612ac1ff40b6c8e16e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
