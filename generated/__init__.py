# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:d586b537c5ef93d432036d1a2cfbe3c1b532d57f8b4a8c4c119c8d53fff1efa3
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, rolling_disc, tractor_trailer, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
