# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d75b6a418407ee5ab1dcd115143f02e3d7583295e0f93ec2f05a438bdcd0c425
# content:  sha256:34299b64b73bedc93e36d7b6709c1b5ee0331ed285ff81528410f657496c32af
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6cc05ef40feb3171d00f07c1baa5fe1edd20e08f18a194cbf4ec0397d0c5283c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
