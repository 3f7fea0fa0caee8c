# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:27c6d0f4e5a0c67ca987683eef3b59f6400b0e8fcc702bd88ccabde4c412d2ce
# content:  sha256:46dd7d3c469ba06209de785f8edd6899749219710cb75bc3c066d91f323ed6a6
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "8133188c5c825e2ece26be417e4061dedca658781113048ce64e0279c5b90152"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
