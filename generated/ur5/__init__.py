# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:39bdfda40a4d81e38d705e2d2d2172972fa96706391921e6a7dd09c7fe3fc89a
# content:  sha256:17f29fc331de946fd44fe2cb0145572b2af0d27128b5e7211d30fdff8dee851d
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a2a4b47c195708a3034c123b8802924e0ef79caabb73dd310d2db8053f9aca36"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
