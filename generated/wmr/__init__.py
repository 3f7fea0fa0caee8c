# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9d9d0df1d2b22ca70398d70ea5ec8a851fa515ce7a6cc8baef2375534f84dea5
# content:  sha256:98e506f2352544dc174b4a8de2cd0a2e33126b46725577beee9e64a8e5fd5d22
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "400b0c5b023225003bd096d0965e8013f95da817c7e6a0e1aa3473815ef1c7a1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
