# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:67bbfba8de067ede83510f12e4a402f184a4cf86c4cf07dc3ffd6705e40ae328
# content:  sha256:d9de01031e6a3f6cf89ee1e2e477d65220da93e50a3ee7581eb0645d03e2983c
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "bb85d6aefd7bf0511b87ee63ffaca73c849cfe6af8efdae1e31935c37f5b9cae"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
