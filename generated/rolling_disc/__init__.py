# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:741cd02f4d7a466ee6ede3f2ced4ce54373496fee02321f770506bd707c92950
# content:  sha256:ed1e920ed82147f23b6117460b854ed3bfb4e1af45c6171804d9ee663edc5cc9
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4b7fa29c8f87dbb430148b5a238b037431c2297dcfeab5a0517a939e50c9fb64"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
