# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:19a30204780df2a92e6dcbba4a40e2de89404ccbe34f349cdf45af00cf84112e
# content:  sha256:0a274119b7332ce22a9a19dd569f81e67acac4f8aa79bb2ab173db9907e3eb87
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "74c8163b2162f1b1a4a981c461ebd89318527c29003d1c89d6c3c1537a98abbe"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
