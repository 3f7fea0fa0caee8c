# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5ce5152d6443823a7f960c94de15348d4da3892c0ac4ac8737833f904d455afb
# content:  sha256:9ac5dce7fffae58168a5a951b8387d123b0b33fa53f423479f643def7d886ab9
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "09d77d5d7291bc0862adbd3be339f8b0bfa22c6e47f8bbb54cc208e3238d7cc1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
