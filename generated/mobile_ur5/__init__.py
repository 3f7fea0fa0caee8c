# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4621af0dc9e9194cfb21cc3b421e788e08435bb2ae0ab210e30c65d46dc02f88
# content:  sha256:045b2f49a624d4d8980db852902ed8f449c4f87b1aaf397c42ecefc555399af2
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "62fd0e94ede5c823a22da2819fb97ffc234c47be428eabb930c649311fb01f13"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
