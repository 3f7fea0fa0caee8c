# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:5be4aa77d68b7289c74f339961d70e8f4e1277627da5701cca595029df58b402
# content:  sha256:8df21bb78968640ea481bf8989e30146f816262311c179dd7d6d9db8b9945d39
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f2f0ef631ad0935162d771386b6962acfdf7862675ba1389037bbb348b3d92db"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
