# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f56eb04081b5ea781942ca1c25be25a70b41f856657dae969483f7677694e482
# content:  sha256:06e838864df8b44dc496721b7eb0bc45eb0d673ca8be1c29f5a9481c5724365b
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "af8b8551318ac6bc85f80da8be2afa31fa299b310198c4d1fbc864669be36a03"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
