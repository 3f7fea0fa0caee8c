# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:05aa34668180592d4cb34580dbb90a69d3f554ff1155a984b611b71bc326b7f2
# content:  sha256:3f3c8e5242c778455863fd8f1c6d9a7f37348bb7a67330b7f326b7147eb9b640
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0583cd060247af4df87d04dfc7f3009a16e0e6d5d485036ff39726fd3356a38c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
