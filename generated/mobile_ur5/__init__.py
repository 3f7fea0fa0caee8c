# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:30ab2052df9536bd3f65ef01e98705b6edbc8457ec799c65a7e240fc117d1672
# content:  sha256:e0be8212e4d7d74d11e0d93485ea58c0875326647736b4ba7040867b3c94ec2f
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ab1d83219483ca50b29f5c6bcdc1505b96b0875cfbb58298704f3e7e926b1be4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
