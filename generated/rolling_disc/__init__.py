# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a5796e793c6ee051b776586323c2c39c5dfc77deac99f1655147e4a2f329626c
# content:  sha256:692175149dc790acb8855d12b9e83b326e6449aa1b84c08010dca99b34b32a68
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "06a237d0dbb625c5526422cb896841ccdc64d04e1d967728d6a5856b1aa2d759"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
