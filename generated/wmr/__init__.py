# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:838654bfd7b7ea2444d352652a088bb6f3e3b934749be96fb7f6ede770bb46d4
# content:  sha256:e647084cc5ddbd91fa89268e5aec86992e432fb782f49b4808a131bbd2afb7d1
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b98a911ac840b90c5721e3ab438cf211d177eb5ad6c8c0965dbeee55a9798489"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
