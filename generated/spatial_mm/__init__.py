# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:461bd74047aad8a83062e29926bff1716d18bf46a23e490afde9f1ac1bcc60fe
# content:  sha256:256202e1e303ff1f104c118be12889e5e4aa5995f7c44d31c5befe7fa70df258
"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "22237e8617bc36873c20431aaccedd52ead64e691440354b4ece98fe0df5760a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
