# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1ac928172d96be7443ce7a9aa14e3a8758022b880b5962ae6f4a00aaea2138d4
# content:  sha256:c374198b37c9709861ee9bdd2720cd39830fc9e21d210acefbaba52c99a03f54
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ede5c80c109ad92eb5c473adc6d144b33d0abb30cb681359ffc634fd30d329ab"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
