# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:9b968a46af0f8171edf4d47fcd0fa683a76527915a32a127ff426cc3e6c17354
# content:  sha256:8018ba06ecc68c6381c79f4d7a594838ca2f29d6b15024899b58c06af4e058f2
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e03594774ca94b980b0546d89ff9e1fd2b775b416e4f5a09e7612ae99071cf7e"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
