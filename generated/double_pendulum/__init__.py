# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:67b3af65a36853bb8fbb75cb1c656382ca735089fe736f69bf17c99bf23d3fbd
# content:  sha256:6c773c93e6c8f50f3b57d9022a7395dfd2e5becded6365794c04d7b406dc41fe
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "657ad65722d5b448dc6500165d2c170e5eafdef031dc54d8d362c12fff628b02"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
