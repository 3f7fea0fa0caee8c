# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:48f8a86e864cd79b765b9338f9e82de48908d82b30269d3416f494a3579c2097
# content:  sha256:d505c954ca56b7c319b69353332e8c6d7f1472e8b75026fc619a61970fc746db
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5a7d84c72c5676b9c90ee38a361093ce34db1b6b2aa225115502e146ea216ec9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
