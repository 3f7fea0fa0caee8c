# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c01551c49cb8faf74b2237488d185ca6ae4149a769ebdeb69fee1ac4fd5a3ca9
# content:  sha256:5e9ff45800d0a98ecb7f7dac7cd6113fde85eec12d855a823580b124ce1d8773
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "508bb0a0c00eb057e618630bdc3009aeeba318c6d9e092bf6ca8b8106c381df6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
