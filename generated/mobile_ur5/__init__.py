# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0a76281cc02b8ddc30953c5d4b6aa4436441ddeb705ea1e85a768c611e7c883b
# content:  sha256:09cbcd698b06a1ec81cf6652ca2151c5b5568fce082f26fdea5cc145a178da2f
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "99785685292765013fbecf48dc6b7215a1e8dd1bfc02248bae1ffee80b91f97f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
