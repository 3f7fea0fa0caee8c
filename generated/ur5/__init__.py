# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:367ee514b754ae1fe1e1c488ffade005f0ace47f2cc64358d9b74d03ae98b59f
# content:  sha256:ce26811215cbebef22e97af6211a41d472d275f5d12d3ba55170044510194a62
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b47ee8562f9195acf823367c120ee8104093e4192643abe2009555c1394b8665"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
