# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d828ed8a62ee6958b465ebc6dc595df0c449bbc53d30a5acc2097d3fe943c93f
# content:  sha256:4e47af5c598ec0b324c1a26120041319a0fa02315ee264e3bad1c5c0d15b0912
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c759654ddaf4d57e1009bf0806efddec3fe83f36276478a1743c4cfabe268adb"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
