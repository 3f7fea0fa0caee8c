# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bc8f5600e192e7feb7cbebfc76e41aae61972adaaedb52dde01f2036d6a8b929
# content:  sha256:0fad8ec6c9354dcb9682b23a1241e2d572cc08d489e997c28ee914f20e38c447
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "115ac1e7a959517c6523f3b30625c1681733b28ac8867f4cf52a220a3cf4429c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
