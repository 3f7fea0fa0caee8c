"""``python -m bench``: nhgen's kernels, derivation and scenarios timed beside the peers.

Build-time/dev tool (imports SymPy, the peers of the ``bench`` extra); never imported by the
runtime. See ``bench/__main__.py``.
"""
