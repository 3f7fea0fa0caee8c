# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8c93ca993ec066dce89f04e45496053905d0cfbde0fb8ab867d534423b3a808d
# content:  sha256:2bb9620c558769dd90ca46ea004204b3ca9c198326318c821ea6e3f5b09b44d0
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "596ee7d38e73ff13b1b01b2bf8b8b31e3330363ab4cbc277f44de4a288afebf6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
