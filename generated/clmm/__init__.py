# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3ccd1ae50e7c066ae138e97475875d1571004c71ab324be4e09301bc1da24e3a
# content:  sha256:57519cc032fd8ee23e0ba0a6a8d932aa919455eb5d94186d052c8979110c9840
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7584b87737ae6c39a7aed840e0af1c42548df0a91f75854c260493f27fd95b47"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
