# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1db518f436abca21245319f595a6d1611d5ea710a3c6d9b0f182f99670e0af3c
# content:  sha256:53a2e5c8d76ac1b5e695840b3ce6658e7e6e99887a671e6ed81b8eee17c9afd6
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5ec1903aef84eabc5bc512c3bdeb71a363f767b7c64e19f4a48785976e657df2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
