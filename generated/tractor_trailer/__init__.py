# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b40d3215336e681928fea31be6833b89677bc34bba17f902033741697ec04b75
# content:  sha256:4ebd8a0a260cfdad9efcbfd5d9c65f16dba72fa1e6a78872ed0bc14d77f63bd2
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "93f47b2a0e6825560996da93bd49b0a53842d69a36084b3eac5b65dd367d6446"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
