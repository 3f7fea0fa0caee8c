# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8e03b1f1c7da42697043ff61d16304540cae79f73e67f57a55437c9c0b327574
# content:  sha256:52e5e8f751b02f49482cb4360a4427f78784232bc187c54ac271920e5c8d0218
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1b66d49585c624b04709413da9766546131b37d31c308df56ec80966a9d5fe69"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
