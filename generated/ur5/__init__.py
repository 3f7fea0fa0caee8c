# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cfb47b1016a355a2b35cbbc27362660e14171187dd2629088411c81f22b47d7b
# content:  sha256:89e175bfda2ac048ae10cdd10c8d0f2b7c040b1d21b6deb55db84bced49a6f30
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "87e62d3ca3f0398ff2f5d67b12fce0d6ff13e101eb8ca2575cec2f009826528a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
