# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c748e22908a6c1fdaa0e9f6c33fa2dc4917897204829b19777e4262d5d243f26
# content:  sha256:59b984c293a454e3013184c7fe6c1c10cdea2e5b79454222a7bdfbc20562998d
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "07c41c226e3eb81576c0f9299c23cb1ce0d51509a24c623b9dca02548d16e6c6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
