# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6a903496ea8528352d8eb07e44dadbdca2536d9e351b89d6ef4102431eb9189
# content:  sha256:b12377a88e7ef02d21c2f4fa4aefd7f5a40c0b97bf0067f37d381e59b5018947
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e1aa7b43ec3536b894231d69c4275602b78af6804832d3d9636d7d0d76b775f2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
