# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c4e039713cd5adcb7ef3635fba942ef3b69f3b4aa9356b959da27ec64ea16876
# content:  sha256:3705da039da4ce99b66e34d49fac941ccf587bc7cc04fbbeb951b41cb3d878f5
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "a485bbf60c1e20d05667f270df37e76e55ffa2235f9d40f5d1701fe547090cd4"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
