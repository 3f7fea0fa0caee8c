# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c0698c92b69afbb85bfdd370fe2c53e1b05776993bd72aa485f0ab293aa86f66
# content:  sha256:8ca68f60cf35d1f6fb31e9ef56a7bcf365d16bdc044d6a203ca0d82055b0fe16
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c9b620e04c1bad5df57d4e4a87c599d568558500c49c89ba21dae171b6a2cc78"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
