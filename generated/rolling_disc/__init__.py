# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ede7ec0c7b250d672dda88926943e5f0be3c05e80621cf25f0a8283c7f74da08
# content:  sha256:136dfab68f5fd4dc2a3c62bc6b740118773fa3e9a744b8250474e85a899771d3
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "f54d80f32543f591955104c0e40a3895a11402fe32d198c4bf39d8c42b5425b5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
