# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:eb1916ebda43bce0d3305125e4dea0aea662252404b9f2ecaa7011069b0e6c19
# content:  sha256:e7179300607db2638fe4789bc7ef6375600cdf34bd8ec1f5b8f8e6f76fbb5d1e
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "4e960d17c290843c169c60f6ba4f9b27d78abb0394a3e8104115b74b12fa2e10"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
