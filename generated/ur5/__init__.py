# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:37341a664d5f04be0e056da695bf4824402d84a688807799ad6f7dfa645f575a
# content:  sha256:e48cea8067c7f7bc655183118feb6232f9f6ef062b01e69fd0ef32724b04f031
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "179fd05dc418f951f6065ae71d0f7fc696faef62aa7ecf0ceebfe010a8d936b4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
