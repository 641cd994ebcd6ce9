"""Results: fields read from finished cases (fields.py, casedata.py), measured with the same
code for both methods (metrics.py, measure.py), and the results folder (store.py)."""
