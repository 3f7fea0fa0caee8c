# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2f05afc224cffa913c45eca01e5b515030169b4cc32278eb0f675a0627fee817
# content:  sha256:c7d31930bbed00cfa8b2c0f9996476f767bc565c23640fab1b349ace5f0db2c5
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a5d2b84a7dc40ba05bddf7f040a2e598a0b2ede70ef618a44e64ef03a4461156"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
