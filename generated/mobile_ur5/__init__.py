# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f16138c4919d013cb5b5c315dc59cca8d37793b8ab4a2733347fcea65518da34
# content:  sha256:18b4627cbe5f8be54a4d5a91db5be381382ed70fc0b0f32cdf7489d3ec7ca66c
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1b5aac3af31ed5580ea481802dbb69b30aa9d822db1d5374bfda6121334b8666"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
