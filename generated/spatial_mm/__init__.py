# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/spatial_mm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5a9d8efab28963b0d2c2ccfe2da20f512ee3f930f8c2a25207e4f825a4430bde
# content:  sha256:86fe6e73911c835d97c3732d483fb963c41302779c0b7efafb07a9f5a735c6b9
r"""Generated kernels of the `spatial_mm` model (Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "d91efd6cdf797cc81df6d1c0a9f40f329c09e11cb0dea041af5038a15f39224d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
