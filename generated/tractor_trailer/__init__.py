# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c8aa428cd09b3c0d5fc23866262c3b39bf19feabb01d7b3e7a7fccd8021a133e
# content:  sha256:6edf3bf03d002c0e3cd443b9f6701a796fe9f5f724c6583a4be11ec80495d5f3
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ac26c41f4532724b254ece65c80ed71954eead0068d9dd71bde11cb31fc41d88"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
