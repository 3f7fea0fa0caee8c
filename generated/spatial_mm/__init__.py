# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e2ded38bbf6b91b1a664efb562a69233e0887251a9d93c4eecabbdb9c82723b5
# content:  sha256:342ebf697db302ea87974a7843b269d833d700a1ec74c0369006f145db228c06
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2daf00829095c23bc9f44ffff65fbce5c8962e950f43f47db6f219862d04dde7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
