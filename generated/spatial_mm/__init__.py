# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b64b7722856bd1f98bca78b556a36e4aa4f1268fbca3b708af7f4a7dadcd5c03
# content:  sha256:858e87ed4880b04e4c566271b0254988a16180adc7c52d478bc5f1b98ce94f02
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "92d580b0eaf98f118b73b8255be7fd1e7cc1eeab5c411690fac84406b5801333"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
