# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:90b0f5f17e2bb906926f60ce4c9c042552731f735e35800783eff48ea56be6dd
# content:  sha256:36e30fd19f861a5eed57f5cf9b4df731d06cf449f108f1c48ef310949c710f05
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "ca7abade79d3fa62ff1d28b42065391953d7b11f49b2b9a26d142a641d516a46"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
