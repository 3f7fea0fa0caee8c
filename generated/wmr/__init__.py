# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:571464e9357a2425d4034e4145bd81c23e479b5aa05a64cc0727f41330d04f3b
# content:  sha256:d1bb102e60177ba4455d4373013c8907864ab979a7b39e0ca8621850f61b4609
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "aceb2a8d7dd367466df2ee180b1293eda6d35b40258c69e1123c47cef426533a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
