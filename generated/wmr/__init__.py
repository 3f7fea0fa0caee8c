# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:510eab165dc790aca21104c2ee5599af024bcdbd0d649bce24fcf97fd9c3d4da
# content:  sha256:36deb964fcc0365c82b67fd5649967c87c4a7c9d8335e59347d49485efd4995e
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2c9cf6ea918c84cf05bd80831c61d9058ecb3e8a258142262a40a568c526e6b6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
