# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5b4d997f9904b33fd38ccd5ad516e36484e98ca53105ceac5aeecdb71d870440
# content:  sha256:38b41403772832498f1142c4551a59ebc3ed3577e2a5505d3f4f1fb36fb100b7
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1143a0b78fd060c399d7662428ff36863c9ce22665021f88e1f5aba042cf0278"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
