"""Reports: typed blocks (blocks.py) on pages (page.py), the run report's figures
(figures.py) and sections (run_report.py)."""
