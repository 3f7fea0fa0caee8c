# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:604a89cfd60cf8f984f962bbbd20292863cf9a91d1bf9addc169ba32d33d38e2
# content:  sha256:8188a52f591400e1feda8574790c89bcfa0db4a85e77ccd6076b4efc523914b8
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c50ed5699bad161cc07e40d7830e184047fa7ef320bc9a06163433b4ccee6b3d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
