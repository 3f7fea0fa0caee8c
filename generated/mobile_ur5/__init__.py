# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f64ee67278b9ad3c5d1df8ce6161572c14c04fe640d6deee7465ae426229d479
# content:  sha256:ec3e1730dee04f27082edbb6dffd9f0251b6d904e3b3fef1713ca4d63b513432
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0597100f05d6a01321b0ff8279589f9eedbc853b5f069e2b3ecd744706eac3d9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
