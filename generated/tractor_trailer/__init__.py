# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bb0140950add91ff7fa80840516b6a00e6f0435c5a864a364834cabe1ba7eb52
# content:  sha256:25ae739a559223dd443cbe502dcb8635403cd4cde8a16c07ca54dac6212f3d20
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5f8c54bd11b45bd821ab8d2bad72f1ee1d3d10b09f23337efcd738e2d88a87e3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
