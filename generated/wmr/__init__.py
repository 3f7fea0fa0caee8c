# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b9cc72bfde8a441493c5b18df20e4f8ecf3296e3df15b74eaa5c0f5cd12fabca
# content:  sha256:5128afb4aea029114acf470962c92d11d907d64b00546a2d0451ee744474fb4d
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3c89b96cc8223b45f9c69488f488a4beda2438cf6e753731980b76519099d887"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
