# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:454b3e5b87829c2a4d638ebecf5c1db323d838da7266c2557bdee74c7daf8705
# content:  sha256:9e1c4b01b81a50bdb311de25989c0ac4306098788748dfe68d95f702f1d520e8
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "d1aa7ba688976e17f400c319bdd07f5569592fca850104e1976b8c9e89d64dac"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
