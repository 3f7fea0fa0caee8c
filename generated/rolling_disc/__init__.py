# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bd7ebf0fcc303fbd2869eba501e5b34b6009a5f0e69eb5d977125e7e5a59eb54
# content:  sha256:318326b1ba69406a258a7fc18f0beea144db46987ffda0ede2ec1c9bf600d5ab
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "390fe8fdb01e8aa8a93351ff3f90077adb497a6565857c0953e72ed764a4f26b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
