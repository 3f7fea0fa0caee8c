# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:773f120214983e962ceb61dbdfa939f4e8ad13f0e2ccb9728f05dbd5ddcc5296
# content:  sha256:239b2c5b21686e4d7a2036df69ec0d16ac425b8959da03a7406c69945cb7a803
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2e813526f9d00ea71a478e03d431df7c920be8f5a2c5cca97b4bb782d4e19406"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
