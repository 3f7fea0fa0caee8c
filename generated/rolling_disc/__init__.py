# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1c2506ab42bef8ae97aebd06063b3c287773e8f602c53d6a1da06f8313205658
# content:  sha256:1aeb91d88f0c99d7d2342d20fbd76a1909cab170f46a4de5ec41e740335902db
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f437a8f78ad62df5598f1fa5c2c4ce70c25b04f939d75de006333c0d60c57ea5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
