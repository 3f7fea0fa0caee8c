# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5c445503dc9f84a8cd42fea02ec86b0d0bdafd9e073b55b1970fab7d74c0c55a
# content:  sha256:b3834069c182248e3c46ac8b9b40d174db9376047f127895683d60a03d32aca4
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "5e18eaea92c197f527b0bdb8f65d94897b39b413e96e31915d245d598d7035a1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
