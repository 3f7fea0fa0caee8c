# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:dd01f182c24540f48d23177dc3516e7f6acca7c89177eab37ac26937eccc9039
# content:  sha256:42dc7e9de821247f432a3da2ff56917fa436a33f26a776b21353054a7331d87e
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a22abc6b694954de46458a2a3e9c593d7e272d6f41dcb0903e7b886bf1fb207c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
