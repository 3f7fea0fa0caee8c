# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7b4363a9804c98c1408800b18735e45ae9ffe7456a7a2099a9d4b6dee25c8ab1
# content:  sha256:e312ff2945bd4770887322d2a4689d974f17d69ed907f0da7d2d642757254690
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7d364fe8b249bd724227745e4a3b44418eef4b256a2ad719744bcfb68de68eeb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
