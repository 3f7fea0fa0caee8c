# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e23805504a61b0e81776db2db0b1c9fe238b17c09448d173de2e7e754d56827a
# content:  sha256:c814164d5595ae49563f514061bddcc015378d2247cdf947c2f25ffca3fe21b1
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4e1276cf4ca05bb906b7d7e3de4da3c35e8c54891d542b346d92d7efbde08051"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
