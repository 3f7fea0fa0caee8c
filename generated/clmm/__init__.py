# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:44bdd8de603e7f672deefe8782a8d3627be36f4462ffdc4a4d57dccc98c82839
# content:  sha256:96eb15d1423d816ac9394e8b993061d2922d455046138bc00fe0a57f6f84fafc
r"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "67916be056f52c92b04c54416423291f40be27e0310a053f89f42688a640f46f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
