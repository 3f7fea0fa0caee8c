# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:46f70d62fc1e26708edc09adc5b481f479e74bb10499533d62768cba7ec5e71a
# content:  sha256:eaef6441bbbb342654ace7a55169c99b602a969c6131e2e146bce7e284d18bac
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b066013998fb1a5a9f2c9db67f7a2722a70815e11b3017f15a3c29b09593041e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
