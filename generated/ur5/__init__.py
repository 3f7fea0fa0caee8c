# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:88acf44be7c48da68c8bb3de5b1192851f05c3d857f81a8777d1305ad96d564e
# content:  sha256:45d81686397076623b69cd5f2863839ab35ae040113ca04664b5c2011371cf54
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0536af0148c8e5b3f405081486539031ad12e173c9b6143812c555d45470a575"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
