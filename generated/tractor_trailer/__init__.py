# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:32f0198723c5130720c90ea30c80d57a5165627fd1434386f6f70a25d2c00140
# content:  sha256:3e6a180298a88376e280894962c094c25686e4e20e05791e11c7ba831f3732ae
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e968c80260f7c352752cb2cee17805c59f59f53126666a48fd9f683463a2f5fc"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
