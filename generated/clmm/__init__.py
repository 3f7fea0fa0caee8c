# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:0923457ea606286853af96f0d484c210b067a6abd70d966490288d4ffdf2f61a
# content:  sha256:acca529b072fd2a4611e95e931e40128037211e1adeebb4b468828d59dc6737e
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dc620e81304e0b26fa57b3a29c49ae9134fbcdfa8a548cefaf9a80211d9c616e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
