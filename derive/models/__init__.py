"""Robot model files, one per robot; each defines ``MODEL`` (a :class:`derive.spec.Model`)."""

import importlib

NAMES = ("wmr", "ddmm", "clmm")


def load(name: str):
    """The ``MODEL`` of ``derive/models/<name>.py``; an unknown name lists the known ones."""
    if name not in NAMES:
        raise KeyError(f"unknown model '{name}'; known models: {', '.join(NAMES)}")
    return importlib.import_module(f"derive.models.{name}").MODEL
