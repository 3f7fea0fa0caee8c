"""``python -m runtime.sweep``: see runtime/sweep/cli.py."""

import sys

from runtime.sweep.cli import main

if __name__ == "__main__":  # a spawned Dask worker imports this module as __mp_main__
    sys.exit(main())
