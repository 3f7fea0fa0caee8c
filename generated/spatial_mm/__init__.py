# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:25b09de0e9a5a7a502a37019149585047fa4618a3b93176da9ae11633262beee
# content:  sha256:c6c4f2d897d74ad569f5471ee030e424e1a34e94fb06444bc99a59a8c60a066e
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "3fba7ee23b5323faca31faf6c3670f9fbb26e8ac3eeadc6d788f5c3681be400b"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
