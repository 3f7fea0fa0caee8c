# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b8a5c65926732cc287d531f210e19fc84ae385f66dbc3f42d4902d2de33de772
# content:  sha256:0903d4f24369b5e58534e169550f0cd86d22a697d5ac09d6385cd933d87d2e71
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "93c8517cb38d9cb13468604e4c29fcf23bfbf9c531e651ffdb0d181a8bbc6e12"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
