# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:49775267bbe85cfe998a975328c98bb3eb932c9a44a452db4a4cb1ca9e351d34
# content:  sha256:19e836309f6f18cb7bb3dcc9c864285f9edf815be096e811b407384010f13f4c
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "cb6b9126f68534ea85178b2f6a0a16d56d5e8c459f8be25ac89d90995c70d968"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
