# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e6dbeb9d1c0b94e36f9018b768486b33f944214b57e3964941dece568c03b4ae
# content:  sha256:6b9eab8373de1cba20d17eb875cd48e20faa2a4685bcf5a06e437fd433d1e209
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "aa0a637d38c81ec809fadf33889764b764a396efd88edee6cdc47a2098c4d0d3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
