# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bf3039cae7c5731bcc4424264ed6b7e223c55a275371b27212877d885842dbf3
# content:  sha256:57b416711f43ef0120ef2ce5cae3f0abbcb9456611259cc3e1debadd8ec85a07
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a6e13f5e1c1bb4b36e4cdcc70d93c6902c495e0393b8d5910994a6437c39bf7a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
