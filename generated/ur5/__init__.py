# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ur5.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:28c007d147ae4caf9d128be7165a1de508e4c4c60377971b66fd5be2e2b40236
# content:  sha256:e844643ad772d5e250b93365c62471227ef97c4d68ff8f3bd758f7266245a207
r"""Generated kernels of the `ur5` model (UR5 arm (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "ce1e42b2963e6c8ee7c406a51cee3c8d6ad2c326b8b8617ca4af3e8efcc49fba"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
