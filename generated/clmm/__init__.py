# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:666b4afa395661ce329bb02dc973d1c869bd64bfef78abac6bac749bee4eaa2a
# content:  sha256:06f913b64e799b846aee930448e45ef781bfca5d551042eaa00b06d52593787d
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "64bc816ba9d4ba5cfe2748f12fd986319c7b18868451acc177a9b46f67da5409"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
