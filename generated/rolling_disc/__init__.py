# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:615a82d1d6928fcba4bf6fe008f446da1fa6f6664c41e54a33913d83f60a220b
# content:  sha256:f29fb00d5dccc8a73153c395abad1df5b4a7cdf8d36cb0a47545181a68db649e
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ca09d27f6772be5248198227741ca23f46776999208e9814bfe8b0ab03a0a274"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
