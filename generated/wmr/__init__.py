# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:70a932d783cc9be768750eadb99b5981c6911c6dc95d691c21bac7afc401344c
# content:  sha256:6e8ba75ea9a915d0f04c3baabb82c7be89dba7ae15aef8e919d42d688c87d8b3
"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b4b9461a963a35511a2d67d7b469fa7f1bb0bf40ece58643dbbe10552a480480"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
