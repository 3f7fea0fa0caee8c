# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:1230ba7d2b5e92c771f2cce3382dd6d5a96af0e590257540931ec2a43a0bf101
# content:  sha256:3062f403483ece302fb3ecede2613d3e74c6029dbe775cbe9c13ff32375256fe
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "766c9a797e20ef1dc9eaec258818e5cee524350dc0e6756c832097ca13305c60"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
