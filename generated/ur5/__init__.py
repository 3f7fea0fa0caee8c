# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9fc7049c5dd347c71186749bec24dae164ed1e8bc38024b58d0a5b008708380f
# content:  sha256:a4e12e3d3ca0016850500e13c090ea08e5837f3935959ee8b69c023e9c6f5c0a
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5b25c4882465600c2b7aff64ca4f9707a4f66757dec7e7fcf3c9c8e16e42775b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
