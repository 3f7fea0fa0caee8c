# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2dfe775e19e4e028255fb5fa8ec1aa86eb1943a4222ef6a7dfab3b696b04eabe
# content:  sha256:ae511aee2e4065ad4cdeca33fb48dd8cbf0f5a9c6cd9c476709432b87710f831
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f1e084d3e4e76d735197677335d3f21918d8bec9b946acd06f103d5878155a29"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
