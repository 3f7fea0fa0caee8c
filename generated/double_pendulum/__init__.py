# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c55f7321c677c4a92de52334133f96949754a47789171b230ecb2a9ca87d4a57
# content:  sha256:8897710fa24d1b73ddbfab925bbbd7a0fb946ee1d37838c0460dc7b38655e759
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "8f2fa9e1a6d5c5bccd60d0d7f60a746635c13fb460435d3d5dfcb9304ea27fa7"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
