# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4e53495dd3ee07a9de6996fce8692aa2dabd978244f24c9080a073181c8aef4e
# content:  sha256:167debe663eddb2b8131c69e0890bccad1080b28d1ee8a2c6001594aa1fe8652
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "76aae986ab15d98fb7a8f6ecf03463219be9030b3fa2976459c043f1601bb4fa"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
