# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:57570e4f2259fc63a896c9eda1d2bf424a9efb0db28cae147c95c77f122a87d8
# content:  sha256:fbdffe51fe7fb5f36559db07512c9e71405fdb3bbcaf5733ef03fb22e4d4c321
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7c1a074f67fcdef4f6f102e0122d57a0ef2a8e1cb8466908a84b51894d8e8312"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
