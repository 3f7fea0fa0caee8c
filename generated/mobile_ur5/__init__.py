# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1333931beba31f4e8e436afb67a2ceef7f01fe2cc610892d35a6a2fcf6d16b35
# content:  sha256:b87986be2a9bb724b7d2acfd3e0064321bbe916acb2360cbe1a0f25f38f02c42
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0f9f1701a86878043d2335aa3ae56ce040da8b6dc94f1ed480520a6547fd9888"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
