"""nhgen's numeric half: integrators, paths, controllers, plots and the ``runtime.sim`` CLI.

Imports NumPy, SciPy, matplotlib and ``generated/`` only, never SymPy or ``derive``.
"""
