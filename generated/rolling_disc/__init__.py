# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:96cbf55779e17605226cc9d1a159fa52ccc26af3e2659a29429a4c12443766bd
# content:  sha256:f0dd0e0012d6060ca05ca5e0f82d2feacbe8b70c0cba35360115ad46bcf3a8b0
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "45cce9f337f53922c905e6ee93fa7f06d8e8c8c4621f84f5720d2400cb719936"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
