# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0b4b5a9153aa2217f1f306db50bb2582ca4797c02c56c56c4ff57901572404f0
# content:  sha256:589eb506a404642a9376b6fe99f4e03adabd5cd4c1c8bfb7fe10a02e728fa461
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "324fd6918d7eab3e5e06ce1c839c2988a0d4778f80235b3908a2fc9ae091f2b1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
