"""One module per scenario ``kind``; each exposes ``run(scenario, out_dir, backend, animate)``.

The registry mapping a kind to its module lives in :mod:`runtime.sim` (``EXPERIMENTS``).
"""
