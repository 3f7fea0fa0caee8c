# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:44b56a079a09cd60a0036c3015fcce201fc35a124423291a0db6ac6daa2beb30
# content:  sha256:10cbc8679fbe858933ed0a710385a996509752d4ac4ffa14a88292b5d2d7c96b
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "803a6cdd621c9a6452d50c9cbbffbacc6f7400395b7674fcbf5aeb952c5bcec5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
