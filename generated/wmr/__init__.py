# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6754ca90437c56509a8ca6256116ef2965a353a2394f2299034de24a6769ab8
# content:  sha256:f4d3df96159eb736a8a0d610cf851665a700e0237d3cb9c0f187593a93ae6809
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2066d35ba4555cdb6712129c17bbe081836f294fd3ae2d8c6dc976ca280094f3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
