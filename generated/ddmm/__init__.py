# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:62f1b2886177e5d6a2ef214e364d5046427079163e115b57d3cb84b8bbd331a4
# content:  sha256:7eb245f03f1739ecdc3ebdfa79d712a011c9d511101c42b0bee9c0ff828c4435
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "85345e160fbfc38d986f6da406f7c76cbd1ba61a0ffb213a3eff3e309508df45"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
