# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dc94a8bf690cdd5f4b713c2cd189f1bccb3cadce078870c952b111dc11249c91
# content:  sha256:1677005b65af5782ee29a8080df440487875639078b108a5fe153847db7e1d36
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "27dbb0a74d088e8423548ba27fec9c5633692fc6d649b3d1ea69ac6253458c0f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
