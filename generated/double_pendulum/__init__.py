# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6aec63688462aecf2f343669689fb450ffaa6e957db0d8fd6804f09ddcf118f0
# content:  sha256:a3a0b071139deacc9b33570fa05b1c17e08cf93947e34f2e1184ff51715ec827
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e38e6bcdf1b424c8538f5bd2603ca13f1afefe4252cf76606e617dd426b5f78e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
