# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0deaf4d3f90c03f39a673d98c97658f0d7f726a3dfb15e6756bd5dae8244421b
# content:  sha256:19e70530ee72854fa3a5f45f0f3aa9ddda88eb1441dd606a7c7f8e65ed88f643
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "676a8b0d7a0728dc8d9d1298612008de46e7524192a91e2214d00c4c5ac7aec9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
