# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:44d78d340aaa57810903c7b1ef9e5755e22c9086ab5cfc4f85598d4961482408
# content:  sha256:29decf505906b649acaeba078f62739b8104a4e4c01e28bdb0e9f2757df138c5
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "812f1a31249863f625130516297c090393d877e67bb14002648dfecca96d6e34"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
