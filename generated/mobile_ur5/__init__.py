# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ad6d200632b4fbb1b2eeb3979633c504b997baec87d567b6be364ee2a2cc082d
# content:  sha256:df1cbc21ccfa093351f71686e7368c8394d532bec12a2728b2f0c7873ab44630
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6df53e0a98b832c2830d25df4a53adf4d106e3b63593fb4b4e182616a619c454"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
