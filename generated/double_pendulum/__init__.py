# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:47263778dfb210d286aee45f406f2783ba4fd31e0ea03e4cd4262c66c6bd81b8
# content:  sha256:d133766f3580dd41bd59b8de0a8031b297dae256441e20ef3ffe071c673305b7
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "88fa1f431ca3748465bfaff7ebee468c7dd6aaac5b3a041539fb3353ae7128a2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
