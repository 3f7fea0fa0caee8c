# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6dfb52d9e2afc1a38faac9538fbdf195dc6cb9496f3eda1d47112a215084c69e
# content:  sha256:e1fa67a06e628a563662c4b790ff66f219fe8c96a9c95162537afe2c53d5863d
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7f529ed0d1e561ada9584225c06e032d49082c0b58c02f075b7bea518708719b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
