# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5bb03665bbe66d88dd8b4e537c1c86f2073e7d8f54da3824e9474d6fd8c758b5
# content:  sha256:8156baa9c9a43093797325a5cd9174f8065dd078f148df0df3a3682d52eabbf4
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "6e3bcf110edca5100b4e5d3f53efb2bcf32409aa2a57e9f5d9370a678f24db0f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
