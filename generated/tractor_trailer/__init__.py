# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:642755371c1aac95ce4338858ba712b4e44b97c121ab0ec64315bd0c1c6bfa78
# content:  sha256:e912c7e3df01a124bae547e15741cba763ba799f699c947e6b1ccbfce3f998a3
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9bc56585d92d0051858ca6ef9bec6c782dbe18ab11d6a1f7baa2c42e5248a70d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
