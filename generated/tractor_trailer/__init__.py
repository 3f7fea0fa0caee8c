# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:91afe6e89ed7251835f1c3ffac6ff23e10baceb55c9b6f751693e1d5f3da90d4
# content:  sha256:c3830646ca59a1429df81c7bba951e52a5f2777d550b535b82a4070c0c28bf6f
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a947dfe82fb402be8dab9aef548c3a25be6759f17efe9fdb51bdd307edf16aa6"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
