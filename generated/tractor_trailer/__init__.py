# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f8b2d3a0e5d99295f2348d97547223b679619918bc1914a9e5b9c4470b636461
# content:  sha256:831c46379da4b52a3cda8cb28f65b4a113cded04d193d3cba07b1af2c35d068a
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "177e1c4e674aef3aec572dfc0a45aabe47f725a589a04e6b27d43a3ffb3c5276"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
