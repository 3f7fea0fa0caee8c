# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:189d157194f16d2b7f60956f48d3018cc61341cecd3a8c4db7f35a905b708382
# content:  sha256:35561cc8651bc323fcba7e29edb694c4b85d9d01e22ac12d2f534fc2f1a6fb64
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "13d0f05430385c9f26488194dbdd489a5659c13ef76fa559eb1a74db4c1253d9"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
