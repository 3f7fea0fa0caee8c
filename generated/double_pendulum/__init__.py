# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:54bc61f6a36c949f24001e1901e2f251d156f5731272720f9a5107fd7f255d6e
# content:  sha256:30597f82290b6c1b97463a68078394f817f50bc3e7d9bfaa959023ecf7147b88
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c6c98768db5db3abd083b2190dab46ec270764e1ccd7d9f8882cb486eff8fc9d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
