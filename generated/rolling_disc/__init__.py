# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d6c8b361244e2bac6078d5aec49fed4b07715f7b2db307646dade46add2ba058
# content:  sha256:48202cb564ca52bc3435e6ea209046fcf238e2bf8f273f376801d04d8901ea43
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "19ad68e9025f16fa866bfe8c34e0c24b6ccaefe089b02225f049cee051e7e58a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
