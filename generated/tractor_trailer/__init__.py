# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1913a4a44b3c0a4027dbfe72da83ff0e828144b0145baf02b30ed8b40ea177af
# content:  sha256:5e299bfb9b5f3dc366419413dc62feec9b92b6d0a989b32e53fb73b38ca89acb
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2f6be1fa34f8303ac99b58e2483d62cf242a1112d43ac2d115e74a80dd5e9642"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
