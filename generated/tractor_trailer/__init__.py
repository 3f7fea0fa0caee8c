# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6823c70ee86c3097899ade85d5573d685305e4633f9caa1db2f637bc6fcc4f7c
# content:  sha256:ac5445938283b72ee147fafeda05fb8607c11f5664188cf40622927934933173
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1c68a2e244cc130454582e1de0c6bef545e2f90405b33fe4202609a355914d9b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
