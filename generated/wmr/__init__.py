# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f08fe0bc18f9dfd5d9a408bbcf234272bbb0a413bbddef08238369d70e9ac41a
# content:  sha256:609039c66233ee43bdabcb87eb08ac32c7e8b31115e3311d199a89f37a966ee9
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d939755fe5b615484489c8cc7920353090f50377dab40f17873772961efc8ef6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
