# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f18b97869121d419c15f32ab31b2f586f89ef2f36403b5cbc6c4e3c0a65a777a
# content:  sha256:0f87133a4d65ec400c3ba91c9f7e6aa18770bc67f2f9538fcd94cfa43f74bdc9
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "96ae4eea10ac5f209d29aa6777960984e8391d489a8816e5d006b572f98a8704"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
