# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9c3ae8215a8572ed2e9786f39def204bad126dfc38d2857749c1a6c7497af8da
# content:  sha256:21512b8908b733c03184d7477b0256148b83a5b76fc78a70df4bad628de1c44a
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d5b5d8857bdaf966af42d94674f97815439bcf3cea23b207eb655f811c41c0cf"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
