# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6c1f93801a291ffb0f1d364b09b5a6990ba5cd76fe03a343b1fbbf967b4cf2b7
# content:  sha256:8aef6f008304c395d71b27e8f41f0a382dfd84c217508a126fdbd4c11bb74c62
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e7552b526deb069d4cf537b931715e9321282bbf8b96aabdf4567800039ed19a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
