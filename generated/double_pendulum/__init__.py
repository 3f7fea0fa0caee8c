# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:76ee9f96424a2fab3e9adc695b4bee65eaf59a723889a88d0f8074fe2cd5ef6f
# content:  sha256:f849653e25c3f5ade16cb0a906eb122c7bd9b128b29f3dcbd81e4264ed3f4add
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "37681dee230ac80b8353f2a7394009e81a2ef1375b9e6bdb96d96e20fdc4f0b9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
