# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:58f91918fd531c8cecf1503fc253cfaaa384b613eec479b727a0cc2a734602ed
# content:  sha256:fd6e00ce3269d1f08bcf0e93be06d339c55408cf094e2b12986d658a1787ce64
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "285d990c3cc49da2099fb6855de578e0b5571b1522c7adf939e83c0b38e17a82"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
