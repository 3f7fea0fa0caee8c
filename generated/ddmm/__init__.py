# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:6d9328509ee8de497ed4bb5020e94818ba61c45cf0c9de58e0dd4e0669db3a99
# content:  sha256:e7ad78f38203732c248426f910929be0500d4e538e0a3f23e3a950c075b96323
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/package/integrity.py.
MANIFEST_SHA256 = "89e10be4238aa998eca2ea4a9c59697a6516ee421e937410322dd85acdf52424"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
