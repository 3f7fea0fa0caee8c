# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:51fc965a99ae69b16d1bd4f50cde6c6484e655898ad2882d7f28863135008d4e
# content:  sha256:bde2c4967c32ba4bcdf3406e7adb2eeb6d9f7eef7af3b2b78343409eaf7ba6b7
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "0e56e1efcee4864810df3b76e0a3fa7979ef2d67c8288cff8498665db855566f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
