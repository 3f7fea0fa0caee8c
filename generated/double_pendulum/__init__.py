# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b5e209a1149690ac34d8ff17f626ca7096cc3589f166f52338b13d2438906b65
# content:  sha256:f15b0177bba4bd84168b83662349fe32ac848f530dd4783a1c739b25e3060d87
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "e9601f1c7e1059ef50f1f026239f7038fc29002a3b93eef242f311c6f69470b1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
