# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c21ddd874ce79b4cb83b28b4b074ad082af8cc5d6237ace171b6e2bf41acc84e
# content:  sha256:f95c1254652f801e0db86d8a608f8978624c8c0c8a246a886daa853b815358eb
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ee09591740e9357f5ed16c4da1617b99667ed9f037c94f070226903649950dd2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
