# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:598c4293d9911d88e78ff78a00852a77a73a9c2fbd77f31e3c8137f1b68217bf
# content:  sha256:152bb6d6da5400cd2338470716a7480988678442c57b45c5382cb07dfb10eaec
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "343fcde7bbf4b708b730584ce35e437a7cecd03e997abe78aea94224bc57acbb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
