# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:92b4f659da5e835190783b6fa373346ab7bdcf6f9169dc5970972e6e0287d109
# content:  sha256:bb6378b8844dbe4536899eca890cb205489179dae38d39342156e8eafe2dc042
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "7d8b5080dca879fb8ec25dfdd81692d77df73095335bfaeb9d1308ceec55aaa5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
