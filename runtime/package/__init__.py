"""The runtime's access to a generated package (generated/<model>/ or a folder written by
``python -m derive --out DIR``): finding and loading its kernels (kernels.py, with the
folder-aware ``load(name, folder=DIR)``), its files' layout (layout.py), its staleness and
content-hash checks (integrity.py), and its C extension: build (cbuild.py) and backend
(cbackend.py)."""
