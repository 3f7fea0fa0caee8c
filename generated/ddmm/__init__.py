# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:12e0156d8d7c453981098f54bed6c04838e6c1b02347229460f77f4602e33325
# content:  sha256:11d50ba2caffba81c80cca2b1ae4f90055ab10d200a800315f0036bf4e2d8638
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "432fdef3abc12fb4aae7e9d150b93a590ce872627dc96248fe8d76b866aae248"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
