# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:92cc3d93fd224c6c55102008d28eb01e63298df5787f305f78d59b2af916c44e
# content:  sha256:e3a3cacb95d7011221d7bd2bef9ca236ed351e066eb78e822967464b346df7ac
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4a484106b61365b1b3862d475d9106d71e15b28543d9a9249714c2555bfac921"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
