# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7826e556595279e2cc5966ddc8f26c721a90e9251bc2ff1647c79582447d6939
# content:  sha256:104e4d597404492bd773207b491d98809f71fbe8e557b0e9165b3485499168b6
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c76a05bd5b7351709b9c313a121f155f23987e4ee4204c0c37065e1d3843f854"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
