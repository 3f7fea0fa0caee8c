# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ced767c3f98c1a93cb18d5faf41c118621eb0b1681a45c0e7afd440f9f6d2ee3
# content:  sha256:b64dc4c0c7dde0d844ef7c12e88e3f7ba40705dd396ec0e0c27d2984dc713b70
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "01032a4e203dc3b35b62ab9d8c70d622bc139d1e27a112b23a9021815c847497"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
