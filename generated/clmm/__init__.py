# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ebcbdec93c043647b44b79aacdd632bbeecc0622bbfd8217fbcbb6bf6926910c
# content:  sha256:a55b982ed2320100155333ceebcba331d0793545a2248f801b714197a4b10914
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ec8df341e9a4a46fa9561c546f24b04645d75a63efa921ab8fe87ad61b73fd25"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
