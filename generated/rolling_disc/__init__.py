# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:04864f514ce017b0e715e2502ac89b9a8e0f5082fb0aa4d027229c038648ed3a
# content:  sha256:a43e1148fb3dbaa391f9891145d7f66b59a64da98a57e9fec0a01cff2e53128d
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ced30c6056b3ba375c6e7dd63936a21b116e2d544faf8fed09d2ba80f414ec70"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
