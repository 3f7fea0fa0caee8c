# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a6571e5f3afb48a4a23ff29e8b3ab9716124a3b5355a22e0c0c0cc7eff7299f3
# content:  sha256:9180b272266244762f2e4e77eb75bdb2f0905ac05fa1d3754840614fec53bc74
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5878dd8abd6f33744f07e3d4bf5a40896fde6bc81bddcb14b8d545b6f0d7b5f3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
