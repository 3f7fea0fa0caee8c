# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:92d7cd804d9778f31125e29d976611a2a4079c32adac46ca4ea57207f09bed3c
# content:  sha256:af240e5af75ac4cdf3733d6a2141330a657490ffb87cff59b46c69b01f97762a
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0d41ff7100198be46703e198bf58f51c176762ef100458da532a9d4494c845dd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
