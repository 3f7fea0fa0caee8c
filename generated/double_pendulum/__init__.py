# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0709fbe1cf186e30f51840eac0ad4d527534da595557c6e9d038c012e482ea56
# content:  sha256:425238219687b549b55df7d8350bf362689416ba205ff5895c1bc0f168e0a41e
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "321102e4ada6defba524ac32bcbf2a04960054c6da89e9f7617ff930a60a9faf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
