# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ea5e1185efabb7191c03fbfe4f97d80818b325875972f88536b772f02e2e5854
# content:  sha256:f06bd8dbc47faaf88e269de6972a42fe514659dac547c3f0818a0634df7f1fad
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b50ccab49c2db070fb1492f0835be5e7e2643cebc4c08bd285c351128c837cea"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
