# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:730f0200ef3b8d9781f2d4eb1f8517b294e106b104c56124149ae408aea693d5
# content:  sha256:200b48fd7bc75091a53b132eca564aa035e7441eae19eaed9c43789add6cc226
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8fe0c21059ba5e2f87ae7147c564b9246677d03702fe3e52607da319ab9b5dbd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
