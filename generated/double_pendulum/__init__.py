# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0c3b7f0fc095083936b800ef0156d107f5421c0ff700e7e0e9c50fd1285e85d5
# content:  sha256:e4b7f095c2bbf08056bb7b2b2c3331f226511666c7af2f7ea6933dbce6488566
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "add17ed863da49d68e5024a747eb43afed513fe8b00c67a0d2c19318020eb752"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
