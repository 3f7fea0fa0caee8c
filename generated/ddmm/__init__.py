# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a2ddedb4dba3d956c3ba372cec71a42aabe24124eb09b91aafee6d391e08dd3b
# content:  sha256:e2463dee5abcee09991e6f1bc26f35ce3419ae5ec120d0a3387fbf1b60f1939e
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6ea6d7d4aa97bd590bc38fb292d68384088c216ae6578a9305ba030b37cb2548"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
