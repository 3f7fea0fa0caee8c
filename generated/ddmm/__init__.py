# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:541d4ddebd18b6cc0783d4e34e61e19083028c924a2d8377e048b2ba8f49bb27
# content:  sha256:5a2d2e846582c1264441f26cf29d883d02b1329f924184d2eb240de21fb81f54
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1406ebfecafef52aa71781a76c571bf8e64db8b30d0434175a4b480fcc562b67"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
