# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6f83b9eadc49cbbb8cb0f69cc55209675bb34f34dfdda729bb6cba86f04137d6
# content:  sha256:da37c2b811e40d7d39e64d1b1f679c2f67f18ffacf7929c9d7a5e660e34ce8da
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2d4057ac4759eb2cda552b09a9cc0359e392b9de9d6eb1200ffa4bc5c77df845"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
