# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d9740a75426a62496bbbe37efbdba565857e22e00f412f7ec2d9bfb9eb27d817
# content:  sha256:840aaad5bfbe010f1791931e1f84a86f2f913cf5786094546c99ad4153ab13af
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "45b237b68acdc48aa90c6aef02fbfe6b7b28225a47ede3a324a9e69cc543572a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
