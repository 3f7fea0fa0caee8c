# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:596bc082ac9c94520c5f58aae2137bcef5d28b1381f4fa109c3c34f056a09741
# content:  sha256:60d0f77b83b206fdf95eb1175611c46426fd5be8a2da0e550f8c20918a43dca6
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "569ad2474ab92ce7bbb5695017e33eeaaf4ff61ff8d6901429cca52676fa4462"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
