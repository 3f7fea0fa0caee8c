# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8e1c6cfc3323de62ce6724402918f1f9369bf6febcdb870ea8e2f8a8b11e20c1
# content:  sha256:9b42286d33deeaabed102c6f650fa35842b347100105cc98583286bcd78d3e88
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8f0826655578c98438d58ec2da7a90fd622644d855d5008f36086f82783f818b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
