# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c7e934d8f86b61cb087526fd1b8b93f8496b75bdefc3bd4db1698df80772afe1
# content:  sha256:c65e916ec0f92cc5d817d11d5b21cde9877ee5ca435ae4842b5cacf2660f1283
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "264299488703d9bd1788ffb0bacb44b5bf20f6ac54ab78f38d85a127b2812f90"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
