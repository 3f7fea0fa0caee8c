# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:8892c56ce1b3cc4f9c4340d4c686dd918000b7b718b20b8ddbfe46aa77b35f3b
# content:  sha256:60ab92ef4bbd77d9dbc1e9ddd21d384dbf243b53031eb986706f20f9f140ff8c
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "dee132f01f42e11c12bfd80b4cedc700bc44ff992c1170622019f70e9cce50bd"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
