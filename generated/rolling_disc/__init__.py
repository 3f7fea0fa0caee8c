# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:cff0417101f27bf710515d86a4e420e0d37e4b1a71d6312d4fb389df2267b7c7
# content:  sha256:5cf74702091852c2b956cb91fce90511858fe52ed6eb7a2c1793ce4cfa519a44
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f626957cdfe0e7caabb0481efc4bae789930ead0cf230b4adc20d773b408e79a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
