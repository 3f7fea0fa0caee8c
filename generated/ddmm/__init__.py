# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e852f2004eef0713ed0572f2cb1c5f82714048a548a862b1f8d8a653101b28a3
# content:  sha256:1dd5698df2db5f886cbe36761e2eb09a82247d91f4bb26ede8cca5dc23ece640
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "17dc1504979f04ac40c99e1e1c99d7704ff9a80e219d73f13a4604c385c4a35b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
