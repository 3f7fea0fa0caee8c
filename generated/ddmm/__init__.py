# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ad0595b74f85ba999a288ae8a11965b5ccb74de7a91d52f84941512f6ff54ce2
# content:  sha256:363a23a26a672ad0bd23b39f4087627d690504521b03a1665626ad5ac15687c3
"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "610287494e6a28396215fe3c075fdfa2bd8f269f6f1e614534ecba9847131658"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
