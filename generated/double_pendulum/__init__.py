# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7b76ac3e56c6ab71323b15618b202bf28e4e4a36dd38a04386f12cede9477a67
# content:  sha256:7d6b65b61b79f76927e11dbae943656d4bf1cff3401bb58629069df2f9913adc
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cc925b2086c9a386185f7743c216c4c7956cd0d9ce352c8b558de2af425d20a3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
