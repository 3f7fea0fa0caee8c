"""nhgen's build-time half: model specs -> SymPy derivation -> emitted kernels.

The only part of nhgen that imports SymPy.
"""

__version__ = "0.1.0"
