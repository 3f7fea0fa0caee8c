# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:4e7f2670eccd22b22ab6b8723c4ed1ed191d60a56930ddaf74e668d69219bae0
"""Generated model packages (do not edit; `make derive` writes them): wmr, ddmm, clmm.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
