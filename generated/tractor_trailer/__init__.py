# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9c0171fda5a40e6caf3c7b1e235b18371ec4709cd8f0f971b8617d9b22f040bc
# content:  sha256:177543938fc598eb9c8fbe29896655b2dffa6e1aae7760d35a7fe23860b5f440
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9ad15f85782c176227ee700d46a523140fc8c5751197b963a505c0e44cdaacc2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
