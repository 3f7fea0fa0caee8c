# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d0d7f9190b10c4e49732852c7b5d07bf624adcc42839eb4c3a7e2415622248cb
# content:  sha256:8e44ed61779cf935c87b07da16097856b448964d95e7fd2f65dbe28115f36890
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "42b3b1d8fd8e27f35b5dd120487510711c9db7dd7b793c2255bbdb4acb26df4e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
