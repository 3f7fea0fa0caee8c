# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:98aede0d1c661448ffe1b4626c52c5257d42ea8fd8499b28ec89540710123899
# content:  sha256:ef0648d6ccaa494d3b628744be96e71c3cfd6730cbff916255d9288c18c0286a
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c330ffdc08612428d7185e0cca7787245d5ad5e604d7c1a24459750007296a18"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
