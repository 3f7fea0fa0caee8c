# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:26d7c043888b93fe758441215fec3394529cccbe7b05c70340fd19d800db8b3a
# content:  sha256:7d09223e327229990be695c72a5f2d29040f7920a997d897995ad719aaf25c1f
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e6ce4490dd58fbfb12b2191e5f4c3efd22da7408daf944e3ad618fb7eb6b752e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
