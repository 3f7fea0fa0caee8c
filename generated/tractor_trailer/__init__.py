# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:15acac207b8b44defe3078f808b4e79993e55d49e455bd7f3a5ddf0c1884e225
# content:  sha256:8b0e8b6a58a1a1e64e21c8de16dddb93233a1ba56e870403b45047d91df84779
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cb5d272baceaa49ea253ef72564b8124f631443d0dfa0f30848f3b9e0f9bf28f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
