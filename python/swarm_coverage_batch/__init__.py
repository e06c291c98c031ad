"""The batch runner of scripts/batch (README, "Batches"): experiment files, isolated launch runs on Dask,
the results table and its progress line."""
