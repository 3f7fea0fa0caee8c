# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a0d8e33d2de89685d34e3a533adb06b8502c55355282bc9f771c587a24daa8de
# content:  sha256:bcc4e34fa4f392ce5023847b7b80341639eb65d1d429400d681d1a4b6f24d11e
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "678875254eb606bcf1123f10dc5efdd621cd2a28843c02ed66536d7badb17e47"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
