# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:62becd7f9cee967cdf7ad9b2bf11de23ddbf137e44d819470819a1bd30f954e8
# content:  sha256:32dc5bdaa3d7119f0db5af9a278dac06fc93fc702371d25e6ed26a7cef9e9cc7
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "de773defcf060e614a055760daa1bedfc074c710f4c2ca56616fac37f45bb7a6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
