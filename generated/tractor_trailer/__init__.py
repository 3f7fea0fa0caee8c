# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e3b386c41b33905db218f259ba4f8b229fc487ca932b335c7c4e22b9758b4242
# content:  sha256:859bebdf3c645b554381c9231560fc1d0c27ea7e82bd93a6eeb26d742e2999ef
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f6235eefa7266812ef50439a4e2fdbd3ef265203628bfcc8ed8e111b9b3c607c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
