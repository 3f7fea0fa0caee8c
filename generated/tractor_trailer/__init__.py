# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8f40415ef65cffbd00f1ec535bae15fdf4457bfc1f17d607d9ed274b6b15e1b3
# content:  sha256:58de11e99c963ef047300225fb9a696777ba0a56e1d8384aed1f81560a41a5c3
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e94d6bec0b61b93c96b5574d0894e9901ac82931fa4758b0c12f03919874511a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
