# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d50e54dceb74d1140b73f5b412fe91f0fa5589a776c35897c037b016d3bc278d
# content:  sha256:7b455f2bc80c4bfd333a040e776983df2e3da2bc23fb0421467264dd883653c5
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "41a9ad3b68e29138f1932631d062a46620abfc83b0cecf655b7ccce7deac7769"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
