# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:4cf16429fbfbd1e41554fbc1ff64ce56e78c7040fec86764868ae5b362e04494
# content:  sha256:f43ec7cdb9424b9023d6565f188e7a0f89b24df8328669554cb9eee2e49faca7
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cc59f78f4d6cf428bac9b79ad03c7a66e41383fe9bee20ee45bcf24265859f01"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
