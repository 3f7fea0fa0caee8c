# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b6a8dd217104cf43259711cf5f508c2e7934e504fd336328b4f9c12f4fa0e325
# content:  sha256:c34c3e1099ef132043770501fe3c175724f0649b776cbd52158954f024d4f885
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "af1c6cce27be53297a7a84d84f36cc5f6fa181e2e637385c99395506bcc5cbd2"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
