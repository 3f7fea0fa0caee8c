# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:86bbbb162ff307dc1e492776a20d79824aa4cea2aacc642e8f341e62cad04c9a
# content:  sha256:25eabff24a44c334dde074858b1fc6ba13d0bb891161805d5387231c9737898e
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3bc3289264c25c876da80628cc295302d08dff14464ce0065e0933cbd17d6a9f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
