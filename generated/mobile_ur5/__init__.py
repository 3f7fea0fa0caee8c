# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:81177d537a062649646b9c9cd7eac5959f3efb0dce4a9a9ad1878fb142a6829c
# content:  sha256:a7e374e09c9b9d82e56fc93e544d04f3333e061577061b9da037dace10b04841
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "53eb30ea9c427c9eaf6816bc51e579fcf779bcfec0f1aa08b5b0e41d225a5d91"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
