# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:34ca55abda34e4584c8db8f13f3bbf03986ceb30384c0fba8acba7b57463c8eb
# content:  sha256:b8b54ba12de93eca1f262729f8b7c0c4c77aa5334344bb4e3274a39f6e6cbf43
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "38199d8c1740dd1d1a4b23f15d29f383fce93f964edf1fc88ca2c885a68c3818"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
