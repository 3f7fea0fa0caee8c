# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5dd7aeeff26ccb7acfb79d5774236394ff48242a4960c12ce12e3f0623d77a3e
# content:  sha256:9811319a24a4fb84d0c9fc274ba518d0a87806ad00cc919e91a5e06f86f30220
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8e67e33eabfeb35b498135bc05dc1a6845526dbf8d650ac7d39a789ee282db45"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
