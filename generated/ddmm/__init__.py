# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:682982e8f827ab717e9c775fe9fe7ad236d08c5ea3b96056e6610625d7c3d133
# content:  sha256:90c38459fd6f005708528fe23918a4f6fcb3470fa151aba42e84428f7b0595d5
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f4914589956ef47542aac23d2d3d48e4848e24a286ce5d3f4d68bacdfc09fd96"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
