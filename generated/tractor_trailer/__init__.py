# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:310ce86859dacbed49069f9ac658e2479282e33c8b91df46d0902a3d17e95446
# content:  sha256:ea65b5f8b3c9829d49cc3271e9c8327454984ac59ca85acda3f4473e590f1307
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4c186c509fa2920d46a2302d2b8ea7888d01f428a42cf9081938573e92098d1e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
