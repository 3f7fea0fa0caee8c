"""Emission, SymPy -> text, no physics: kernel descriptions, printers, Jinja2 rendering."""
