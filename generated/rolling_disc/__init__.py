# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8896ef20992432ab82d6acd586a6ef8411b83b9ee83fddff631ad638eb8d35a1
# content:  sha256:7251cdca14cbfa1b687bc59b18afad738416a0315adbbfe26010bd8134948261
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "fd46e1dc785a5b8b215d03cf2f08546c33db786b5296ebab55a4d08bb22eafcb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
