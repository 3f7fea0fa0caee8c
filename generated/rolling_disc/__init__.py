# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8f5a9d94cb1597b606bd429c5b87df5f508607ce1a89924a238c3b4ceea6e561
# content:  sha256:2ee7e6609d231ef3223a6a50b1319081736ba741187499dc74f2d2fa0cee26dd
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f726b825c52e0e26d4195e6799305f16716a1a2b48e94d85edba8f6941953efb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
