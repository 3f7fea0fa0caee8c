# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:2c2e797c4eff458c8e93e46b9f2afd0f42f2e3f271f92d7c9e212de38fe6c257
# content:  sha256:9afbb6181ed86fdaac3bf7a6679584bf7acb4271b5faad56473ca1071c47a794
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6d9387485dd6467a1923e3551ac45903b49815bc5df3fb36ea13b5cbcc2b2ff3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
