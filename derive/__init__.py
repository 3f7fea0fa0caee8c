"""nhgen's build-time half: model specs -> SymPy derivation -> emitted kernels (the only SymPy user)."""

__version__ = "0.1.0"
