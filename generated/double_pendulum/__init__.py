# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:58d2cdf695083f6307fc2c2a153f01d76d24f03f93d67ac11d7c3ec53c798ccf
# content:  sha256:543958dad708b0b14f89df02199a1d8401913c6fbf74b34b417508d4c59a30f9
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f95c5402d20fa0cb7f1f6ecc3482c08eb8b9959551458278af3d2eff79907256"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
