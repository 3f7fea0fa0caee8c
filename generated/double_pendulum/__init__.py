# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d026db9b80003f05e6376aa0cd1b1aec6d37f56ca760d594048c1217e165700d
# content:  sha256:aa40841599e3842a43d8e19680097450dd80af7625f94a38656421656129a427
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dcdbd6861f4f5c45b89aa1468aa4e8a8d180476b19339f12edd59195f87d608f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
