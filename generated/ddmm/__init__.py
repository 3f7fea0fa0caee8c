# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b8535684ddff03e3ad864ace83e5ced7b50af9f70b18a1403eca6d35766e14c3
# content:  sha256:52a2b5ad200baf204e86df45ba8100491bdf2c98959d723c7b1b7fc51591784f
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "c290f23191f8498f0770b9131d78f4b3ef560bcb439a30ec42f6b97e80258c28"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
