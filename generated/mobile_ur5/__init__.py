# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c0eb4bc40aca7c8688bed0270a2e4ee2d50bc852e61cd54b79ebdd722592857e
# content:  sha256:03288de85820352fe4e2a7c05ea81f42380b08729afb93edc5c8271934968027
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "bd8519f15f1c0beb8bdfad1bab95ee9ff0192ae41e523113dfd25fd340ef3764"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
