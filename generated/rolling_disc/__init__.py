# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:71633a050702df27896d4bbea3125fadcb77c1ca106cbdfd764e296eb469b98e
# content:  sha256:2aba17b88659a1f73ca058fd57b20110b45093916a043a7d5830e57b7aa87169
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "91e1a4a6c7283ebf2fc23c8974737575dad5dfc0998581181b15c51ee63e5f96"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
