# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6e4aad39410e78adbcff702f8db0551ddf683a5dd01533eddb2b92919599d50
# content:  sha256:8a8f21d6c3eba0026d9b9930e26b5d61cb2c92cd058427211232bd560d0b8be6
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9983c43ada9077d8a3467220ce44060e41c32e0116654bf784ea4435e6020797"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
