# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d188b4718bbe4971f01b71d263da61dbcfa24d42c2cd7c98dd2960e064f78364
# content:  sha256:25a3c02892e7abe1d6dd887ff148f3b5836cb94d315b7b582597e9dd0be3bcc8
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64ddc848674e775884375c2d9d1a524fcae684b702b1e799adf6a63b6aeee508"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
