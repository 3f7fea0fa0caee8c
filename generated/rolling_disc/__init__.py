# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dab5fd8b1345cba452d267d4a4c1a9aae3f200675562dde583f1a026a64c65c7
# content:  sha256:9eaa4c3f70be22f9e471c3d975bd9967d2c54b2ba2d2a534d56ab47968ffe507
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d34f87365b50652f92bd2bbd8c4b883c0a8709b726a7f452b728e957f2fe9b75"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
