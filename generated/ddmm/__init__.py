# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3a711e493890477a49046e42b8a6fb2feabefa0cb63181e06286d47127eaff09
# content:  sha256:81884af9df34475ef53a7b0c0e4ea831abc43032d6e400e82f578fc3b15575a7
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "115e024da72fe0303a864adf51f835847ef55307abb6852d707f3024eec8cc0a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
