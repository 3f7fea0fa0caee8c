# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:bb33977c9e2b36f3eecb9f8f8a71a54402da2460b6b620008858b1df90ca51f9
# content:  sha256:92efe6c3d7fc5b38c7fe960b9dec35a170b43f1adb3dd84c75f4eb8f101e15a6
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "aeb063d1e15362bbe2cec1aa02f04d7aca46a974afbfb6f46fb4152830ee7cd3"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
