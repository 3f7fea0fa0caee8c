# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b7005ea8e025e2aabf58d82c3faf729eab6cd09beb504c23a125e203c579c207
# content:  sha256:5202835eb3af6ca73cdc5314b18ffa6c3e58d9e4696ad5e0315d92722ad72d0c
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "78e8f97613056a17b5e70dc16ee8f1a4acad1bae8cc511c605279e968bd8fef1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
