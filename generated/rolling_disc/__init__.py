# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b4021cea4a5ed4f4c8d2d34fd6681ef2f1c3dfd0923a280018d1a34d4067a84d
# content:  sha256:e4081703177f7c1a22a3dc49ed0f713ffa17163ae5e0d55b6556eb47cb10e230
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "ec6efa2bc2dda2d719674cdb319188d7568f8c094aff3be5feafa5788e1d82d2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
