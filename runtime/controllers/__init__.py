"""Controllers built on the generated kernels (one module per method)."""
