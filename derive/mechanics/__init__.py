"""Derivation, spec -> SymPy, no file I/O."""
