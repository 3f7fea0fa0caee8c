# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7ea52ca345133c504dcdbcff2028d865de7f7fe3adcc179bca98b2ab938972ca
# content:  sha256:3c59d8c339f1e94a7045589fc4e7778b55371e770861c079566bbca85ef7bca2
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "186e00866d5d1db19ceca358f80f384ddefca9d9ae772c741b67d9ae56da6b7c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
