# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:93a52f96d5695ff1ca4a3269fc35f3a1aa5c61da6e7a7198254878a5295fca95
# content:  sha256:d399cab14947af8eb03af82e93f886f0989135d6fbf0878cf028ef8fd3bf0289
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "99f62874816353cafff07a8b967683e2810fe4f3f1d52aa1d596501aa79331fe"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
