# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4a95da02f5e6ed304dd24cb12fb877f285d4e54978cc8118fb956b97ba79bba7
# content:  sha256:1b46bcf40148c011c47dcd849efb861a7466f217588e508a886621a0aa98415c
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b43d89d2de4410ca0e7f2335abfe20fd14ffd092707d2e3755535d9180aeddff"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
