# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a4f68373346c09e2d9497e4310468a73377d102486ded2123dc109c1b7b98070
# content:  sha256:e43b93c7d48846756067eb157e11c7569e871bd7919cba1e2c97742073491356
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c172544fdb7bc124141392b9d4b39f774e574e4c0e4e764890efb328f93ded19"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
