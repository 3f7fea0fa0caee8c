# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a4eaea6a3cab3378cfd53f10c71f8b709f25b387a06d43687fea43f15dc02b66
# content:  sha256:0bd24952888f6427af09143ba14628e05531e96cb26d4f221722093cb9b713d7
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2b8b927c4055dc0ece329d5fbffa45167c16cd2394ea72bba452b56476a76fa1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
