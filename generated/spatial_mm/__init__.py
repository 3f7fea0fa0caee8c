# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:417a3472bedf7a763d969e0d50b4cfae8fa6d03e3a0a73f6d537ae64fb5de8e4
# content:  sha256:900ca2b66ba52be34a0c948a1da93823495f7ab7251113ee156bbb0474715e7f
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a17279ae1c0b1c5856cbe3b88b743f16087d31a87e8df0535f3e3f2e0b902219"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
