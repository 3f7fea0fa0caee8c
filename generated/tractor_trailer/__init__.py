# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2b0d172b285edb092f53f00494cc445b115efda66538faef4348ae7e98ff3cf0
# content:  sha256:528d5ff688ebf52acfa366b3acc393e4d09bc18e458c2488ab513fb6721d12cc
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c7fa207ca9110d20dce298a0d58b34e2e263460b93da37212f1bc2fd0cfb1478"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
