# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:44032c6d545fdd66ca620e907140881a645adc81792205c2da074da65cb5f6b7
# content:  sha256:70021b18bee7ca40fce9733e9e28060eb1dd1c9665245a8c58871cc99a8f564d
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "43a0a5679ef36ed0a965c828eb1f57c41f86635758c3933b252148050cee77b5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
