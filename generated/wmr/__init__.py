# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:56f40885f10a21188e00243f05fbbd7af7d840c57f27e07de50aa9499a627602
# content:  sha256:af6503a235843d58622de6b76ef49164a95015bf283b38444331bf7196163f1c
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "3692325f0013075ba275a2311c5d68bc527c1ed51592d3b420049e75a718737f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
