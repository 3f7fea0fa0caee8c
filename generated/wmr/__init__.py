# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:793f15ea942aad57b32687ca619cc44a29083d38071f286dfb8e1204ceb49e31
# content:  sha256:93af458a3b288a674ef84151d5fe081cbbdcbb28c270c46773c9752a923c0966
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1ee788aa6caa17ccf8e41614e92e7aec9128a6be43695b56ad1645078a1c39b4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
