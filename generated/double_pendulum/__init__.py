# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7333e63655be1dd15933f8adaf3255e18021d47ab6e359c5b5714cb8c586a0e8
# content:  sha256:1dee15f9afd4c1e929681c7568ae3114ed75c9c0830ea4972099174dc4531620
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "85fef5dd94c307511ad631757b4636d7ad253554404c44ac824aa4bc2fab1269"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
