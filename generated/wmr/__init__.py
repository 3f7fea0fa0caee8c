# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d39dc1cbd6827b85a177c00bd97379f01a52e9aab145047cbd36d69a04eb9f98
# content:  sha256:5e81aea836d8ba12b3dcebced30aef3c13b520c01829ef538841d58ebde5b8d3
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "d9a14f8d5e11d939d83b6d60f604e0e3c0f4063d23e419fbea54f8bfb51a136c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
