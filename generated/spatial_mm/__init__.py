# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:fb58f7d181beb165673416c564f94a3ab38579daba00fc188f0388542e006038
# content:  sha256:844ff79365358e061598ac1572ffcd50643dc6c7dd2c8ea3239e67a61125d833
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "492cef15f1045acded3061fbea8ff37686f3bda79d84bbe437517610278185d1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
