# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8193ce81b87e92d0268b703562b7717b116240682df3bd61b5e8c9d4da5139c3
# content:  sha256:797138b7b318e59d9617dfbaa8cc328c13712b54796978e26c35babfbb770469
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3eb76018e76ba759051406ba709f8543cb05f311b3435e4c3e310b2a6b94c4b4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
