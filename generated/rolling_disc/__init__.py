# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ea453cb4fab184e085578c71098d2ca994d9117c2d6a80997ffcbd420c9c74df
# content:  sha256:61d914dae4552aea551094a2770b9bb6c0dc6f726b313aa5fd711f87f6a852b1
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "632e492fcda43953220890190eeb485c684d743541d0a9c034e62d1851705905"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
