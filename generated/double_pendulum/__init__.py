# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7c2a99a7e51b6d86ec9f8e628cbd76bae74737d5d4c5bf2cc967ed229576fe70
# content:  sha256:f266b4b916e5da3bb4266e54d8cc036de4dfb52e9da31b03b60eb88dfc5cdfdf
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "af70234322f2563efa93ffb0b9793c429278e0327458bd174cacb4277030e28b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
