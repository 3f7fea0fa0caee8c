# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d88537db5b6d0dab7294a839ccc1b30bb1c8c8bc5f972caf0902fcea81670d53
# content:  sha256:2dab3ce139129dd33a2c386ea56f1c93e423cd3af2417bc6886f6217c50befb0
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "be3472f1ec0e08937a226bbea60b95184b84fefc133215682135462692f39517"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
