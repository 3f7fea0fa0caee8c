# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a2631e361e6d1c36f18b9e0539ec36b171989a3b259b9b6a8df0615c54f9e63d
# content:  sha256:9a6b6949f660e51f8dda4b64893dbeca80f737e64113530086de7985e836f9b1
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "18607fc8856969c9ce4c6b299753e966c19480f5ad648b45633724f5cf4034e1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
