# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:75bb9cfb4d605da5544185494e64d2904cb10ea18a734929fcd2bff6eaf6ba93
# content:  sha256:a6fa60bb1f0106597f0ca4a005dc723bc2a63a84c9c09d199fa402360ecb46af
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "c9787c55a1483d6976313d766ec2b3df989292fe38819df1d0b7c92bee979ff1"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
