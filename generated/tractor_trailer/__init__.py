# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2dc797ea7234c4b8eaf663625baca8e70aefa06e1df033423b50eac1042259eb
# content:  sha256:22d21fe6661d53c3a2746715d5d0c6803312da9746a6a1e5b8d0a5fae77ee583
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "10824ea6189db6c24aa6818a50df6cb8e502afabb2422e63eccf87797012e044"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
