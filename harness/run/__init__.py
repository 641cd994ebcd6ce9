"""Running cases: each case's own Allrun (runner.py) with a progress display (progress.py),
and the pipeline of `harness run` (pipeline.py)."""
