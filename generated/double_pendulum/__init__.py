# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:60399ef23274f09123c0173fa211d0e48ec6cde5843738ba92ffb2405588df70
# content:  sha256:5b9cd646f65ac4f522ec5e8453f94b3f8f76631e0cb49084d6666e8bb124a912
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "da0754ba18f0391da8eeaf9e552691752e682ebd304565fb7524c7e03e98ba2d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
