# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:841818f87e1aa0ab6a0035e124e27d28cc6b892a8dec60685e7e0bb2ecdb4d94
# content:  sha256:d57934da634898ed2a032f9e579b9afc8875867edd686e3ff225bbd9166e516a
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "993d65894ade67807dd0b7b4b98d9ae3faeceba3d884ec530414f411ed9955d7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
