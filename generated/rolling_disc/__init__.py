# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:baad414d93f8bbfb16caedff2dca05577be28837f2a83700c00d1c749cafeabc
# content:  sha256:570d89d56c1dd1b932e57c562705a57eefab67bae7212701d7860471c850c714
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "31d5a01033cc5d13f29806bc36ce2de82efc50df551b2fda37573e008bf9597f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
