"""`harness sweep` and `harness validate`: the crossover analysis on known data, and both
commands end to end on coarse, short cases (validate --quick is what make test runs)."""

import json
import math
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from harness.checks import sweep


def test_crossing_interpolates_in_log_re():
    re = np.array([10.0, 100.0, 1000.0])
    d = np.array([0.01, 0.015, 0.03])
    # between 100 and 1000: 0.015 + f (0.015) = 0.02 -> f = 1/3 in log10
    assert sweep.crossing(re, d, 0.02) == pytest.approx(10 ** (2 + 1 / 3))
    assert sweep.crossing(re, d, 0.05) is None
    assert sweep.crossing(re, d, 0.005) == 10.0  # already above at the smallest Re


def test_uncertainty_band_brackets_the_crossover():
    table = pd.DataFrame(
        {"reynolds": [10.0, 100.0, 1000.0], sweep.DIFFERENCE_METRIC: [0.01, 0.015, 0.03]}
    )
    r = sweep.analyse_sweep(table, 0.02, relative_uncertainty=0.1, source="test")
    lo, hi = r.crossover_range
    assert lo < r.crossover < hi
    # upper curve 1.1 d: 0.0165 -> 0.033 crosses at f = 0.0035/0.0165
    assert lo == pytest.approx(10 ** (2 + 0.0035 / 0.0165))
    failed = sweep.analyse_sweep(table.assign(**{sweep.DIFFERENCE_METRIC: [0.01, np.nan, 0.03]}))
    assert failed.failed == [100.0]


def test_sweep_end_to_end(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "harness",
            "sweep",
            "--re",
            "10,1000",
            "--end-time",
            "0.5",
            "--cells",
            "40",
            "10",
            "--uncertainty",
            "0.1",
            "--quiet",
            "--out",
            str(tmp_path / "sw"),
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    table = pd.read_csv(tmp_path / "sw" / "sweep.csv")
    assert list(table.reynolds) == [10.0, 1000.0]
    d = table[sweep.DIFFERENCE_METRIC].to_numpy()
    assert (d > 0).all() and d[0] < d[1], "the methods differ more at Re 1000 than at Re 10"
    for re in ("re-10", "re-1000"):
        assert (tmp_path / "sw" / re / "index.html").is_file()
    assert "crossover" in out.stdout
    assert (tmp_path / "sw" / "sweep.png").stat().st_size > 5000
    assert json.loads((tmp_path / "sw" / "sweep.json").read_text())["threshold"] == 0.02


def test_validate_quick_passes_and_writes_its_report(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "harness",
            "validate",
            "--quick",
            "--quiet",
            "--out",
            str(tmp_path / "val"),
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    v = json.loads((tmp_path / "val" / "validation.json").read_text())
    assert v["passed"] and v["mode"] == "quick"
    names = [c["name"] for c in v["checks"]]
    for check in (
        "hele-shaw (concentration",
        "hele-shaw (mppic",
        "settling (concentration",
        "settling (mppic",
        "mass (concentration",
        "mass (mppic",
        "rest (concentration",
    ):
        assert any(n.startswith(check) for n in names), check
    assert any("ordered Re 10 < Re 100 < Re 1000" in n for n in names)
    settling = [c for c in v["checks"] if c["name"].startswith("hindered settling")]
    assert len(settling) == 3 and all(c["rel_error"] <= 0.03 for c in settling)
    metrics = {(g["method"], g["metric"]) for g in v["grid_study"]}
    assert ("concentration", "bottom_front") in metrics and ("mppic", "inventory") in metrics
    for g in v["grid_study"]:
        assert g["gci_fine"] >= 0 and not math.isnan(g["gci_fine"])
    html = (tmp_path / "val" / "index.html").read_text()
    assert "Grid convergence" in html and "PASSED" in html
    # the laboratory case: each method's injected proppant checked, the experiment reported
    lab = [c for c in v["checks"] if c["section"] == "laboratory"]
    assert sum(c["passed"] is True for c in lab) == 2
    assert any(c["passed"] is None and c["name"].startswith("bank_area_norm") for c in lab)
    assert "Laboratory experiment" in html
    # a study member's results are written without its page (the study reads metrics.csv);
    # the paper runs, which the page links, have theirs
    members = sorted((tmp_path / "val" / "grid-study").glob("grid-*"))
    assert len(members) == 3
    for member in members:
        assert (member / "results" / "metrics.csv").is_file()
        assert not (member / "index.html").exists()
    for re in (10, 100, 1000):
        assert (tmp_path / "val" / "paper" / f"re-{re}" / "index.html").is_file()


def test_validate_exits_non_zero_when_a_check_misses(tmp_path, monkeypatch, capsys):
    from harness.checks import validate
    from harness.cli import main

    missed = validate.Row(
        "verification", "settling (mppic)", 0.05, 0.054, 0.074, 0.03, False, "m/s"
    )
    monkeypatch.setattr(validate, "run_checks", lambda mode, workdir: [missed])
    monkeypatch.setattr(validate, "grid_study", lambda *a, **k: [])
    monkeypatch.setattr(validate, "paper_rows", lambda *a, **k: [])
    monkeypatch.setattr(validate, "laboratory_rows", lambda *a, **k: [])
    monkeypatch.setattr(validate, "mppic_grid_rows", lambda *a, **k: [])
    monkeypatch.setattr(validate, "time_step_rows", lambda *a, **k: [])
    assert main(["validate", "--quick", "--quiet", "--out", str(tmp_path / "v")]) == 1
    out = capsys.readouterr().out
    assert "FAIL settling (mppic)" in out and "FAILED" in out
    assert not json.loads((tmp_path / "v" / "validation.json").read_text())["passed"]
    assert "FAIL" in (tmp_path / "v" / "report.md").read_text()
