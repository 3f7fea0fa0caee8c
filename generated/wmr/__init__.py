# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:72897d3897a4ec8464ead36c0c86d4f7a2f23e78ccaedf4a47601e9a4a0ed808
# content:  sha256:a9cd17289e929071e4dc27e1d55de7777f64104103391e484b2a554efc2cdc36
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5e7e356c62e66fcba92ec30933d3d14f1a1ba3ea1d79ad67b1406a1a9588c26c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
