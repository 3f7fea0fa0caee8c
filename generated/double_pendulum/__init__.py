# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ab7948d6826e95598bceb96532faf7700ee33c8871b73d23665db8e463c7699d
# content:  sha256:6be08bc65333c05a2a3be360edf4274c09f23d1163bfc7df16ddbf5a1cfbefde
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "93104b92e8946e16364c7a24579e36ebeb503aa1a17e16644a7b37bb4021f2af"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
