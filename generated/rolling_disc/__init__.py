# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:34f284c3ccc6493a58230e230f5eed3242ee58ce008c9dd70f4898e30f5852f0
# content:  sha256:5f43678d45cf0a1c0a9d22699fa964070653d8c84ae55ea43e090220cc1f615a
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "657397ae3487864dbeabd153c941022162737b8873c452017d446402633a1f3d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
