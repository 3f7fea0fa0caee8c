# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6a2a0e0f2fa34c4f456a9b9bd43d2e43604c5ba3487b928148a06a94c4a8a3d
# content:  sha256:ac055b3e725d2133a7c12caedabbdbd76690400acda750370de756c2f98a2b96
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e0824c77a18444a979642e5029e5a4ed286f7df5f4231d1bcf7a76526444a197"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
