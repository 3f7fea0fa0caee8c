# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b10506bdf341da4ac116fed0abe1a5834128d6440cdb2f3e2fd3232d85731c69
# content:  sha256:2e120d0777cb5d5fd91be8a0972e814e6b45a73b9962e7e6bcddbad24e9f356b
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "af16853cdb5b207df441504f8e3f10ec82a43fcfd6f42e9ae8914473c7775735"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
