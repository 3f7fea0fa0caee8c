# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a9f8dde4e1761d622b1fd0bbb1bfe13198caa613b23c2386ae8bff19f886d191
# content:  sha256:95d1313fbf621bef88819eb33c7373c4049c4ff037ea69ea0ff9e40b4cbca8cf
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "f3fbf5be6af9c7da033bf91f5bc186670bbe252947b921178bef9a70fa75f1ae"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
