# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ec4e3a7b833d4e241ebfab2bdf7b583ab588a5116611ec3eec5824a9b531cb67
# content:  sha256:c4b6590ef5daf1e872cf1769bd10e0811f7c05469873eaab3c55addd68dbbe7f
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "baa8ba8b9b7392454b5c027f2f7bdf9ee5b6c326a1d49f63025df1ce8e5c1a32"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
