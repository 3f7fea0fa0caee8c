# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/mobile_ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:19b03a00e115de1675d35bba16dd110d1cbf11f31d8e7aefb88be9252858a051
# content:  sha256:969140bc115be890518aeb646ff4749a5fd575518b61e393a361e6df015d483e
r"""Generated kernels of the `mobile_ur5` model (UR5 on a differential-drive base (URDF assembly)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d32af0525f344a43599d10a275d4b62747222f56703f1dfeb233f6c185179087"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
