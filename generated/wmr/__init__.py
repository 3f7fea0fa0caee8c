# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6c202a7bae967ee82e7c3db8186139566eb0f559177a4117b17f0b87f8de5746
# content:  sha256:2e1b272dafa1f82a329c5dfbd6bc70a400188446c21d99a7abe5c81f525329ea
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1766b2b433d0da53d1d7218b27a9142a63e6de414e8b5810fcd1d85ec4fdd5db"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
