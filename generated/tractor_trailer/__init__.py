# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a0bd344bde6b0c6138b6e9f86b03825e9d8de2350addb8bdaf62eb8cd9743ea7
# content:  sha256:053cb0afd3029c10897145eeee7feb8ddd79eea271ef4be99730309a3bfdf2af
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4cd90741ce4139001d28e7c9690139eccd983e88e445e5cf4d6a4a9d798e9116"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
