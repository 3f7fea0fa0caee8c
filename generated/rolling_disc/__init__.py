# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4d72bbd9eeaba753b66618c1eaadfcf074b35ac7d5be01e7f20050833961c5d8
# content:  sha256:474aed698768e9501afbb94939edebe5f3a38396ca4e20649eeb4ce44cc02875
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "74442542cd0d91eb431bd40659f12a19a98e758d7c97326b49bf986a96889c58"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
