# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:08a5411b7cfa9777b32307f5fb226c157ead779c6d011bf8db450aad30a9c99e
# content:  sha256:237a193b16133b4694d929974230af1ce50b74220f8aa411c10fe6ca3f94f352
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "841aa28d748a3daf553258a6d881161925b6b302e49218bfd0499904112bdd24"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
