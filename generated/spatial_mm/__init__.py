# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:10019ac1cc74f3cc104d7e91ca8f673b07c029a59a7967be9259f234e1f59e2e
# content:  sha256:99bf99d535addbb18024a5680a4eb951c9063100f4a8d872fb3bdedbf5a64dc0
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1fe97683260244ef9622114cfd4001b68680d3ff0c8cad2c3266331f459811c3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
