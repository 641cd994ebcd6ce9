"""The report builds from a results/ folder alone: a synthetic one here, no OpenFOAM."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest

from harness.errors import HarnessError
from harness.report.blocks import fmt
from harness.report.figures import nearest_times, target_times
from harness.report.run_report import build_report

NX, NY, LENGTH, HEIGHT, CP = 100, 25, 1.0, 0.25, 0.6
TIMES = ["0", "0.5", "1", "1.5", "2", "2.5", "3", "3.5", "4"]
LABELS = ["concentration", "MP-PIC"]
LOG_LAST = "--> FOAM FATAL ERROR: Maximum number of iterations exceeded (fracturePICFoam)"


def field(t: float, speed: float) -> np.ndarray:
    """A slurry step front at x = speed * t above a bank growing in the bottom rows."""
    x = (np.arange(NX) + 0.5) * LENGTH / NX
    c = np.zeros((NY, NX))
    c[:, x < speed * t] = 0.2
    c[: int(2 * t), x < 0.5 * speed * t] = CP
    return c


def metrics_rows(label: str, speed: float) -> list[dict]:
    rows = []
    for name in TIMES:
        t = float(name)
        rows.append(
            {
                "label": label,
                "time": t,
                "top_front": min(speed * t, LENGTH),
                "bottom_front": min(0.8 * speed * t, LENGTH),
                "bank_area": 0.01 * t,
                "bank_height_max": 0.02 * t,
                "bank_height_mean": 0.01 * t,
                "bank_upstream_slope": 0.05 if t else np.nan,
                "bank_downstream_slope": -0.1 if t else np.nan,
                "suspended_area": 0.03 * t,
                "inventory": 1.5e-5 * t,
                "injected": 1.6e-5 * t,
                "balance_error": 1e-4,
            }
        )
    return rows


def write_results(out: Path, statuses: dict[str, str]) -> Path:
    """A results/ folder as compare.py writes it; labels whose status is not ok get no data."""
    results = out / "results"
    results.mkdir(parents=True)
    speeds = {"concentration": 0.2, "MP-PIC": 0.23456}
    ok = [lb for lb in LABELS if statuses[lb] == "ok"]
    cases = {}
    for lb in LABELS:
        failed = statuses[lb] != "ok"
        cases[lb] = {
            "case_dir": str(out / lb),
            "method": "mppic" if lb == "MP-PIC" else "concentration",
            "solver": "fracturePICFoam" if lb == "MP-PIC" else "concentrationTransportFoam",
            "status": statuses[lb],
            "message": "fracturePICFoam exited with code 1 at t = 1.25 s" if failed else "",
            "log_tail": ["Time = 1.25", "Courant Number mean: 0.1", LOG_LAST] if failed else [],
            "runtime_s": 12.5 if not failed else None,
            "parcels": 40000 if lb == "MP-PIC" and not failed else None,
        }
    summary = {
        "title": "Re 1000: concentration vs MP-PIC",
        "created": "2026-12-13T02:00:00",
        "labels": LABELS,
        "cases": cases,
        "parameters": {"muFluid": 0.001, "inletVelocity": 0.2, "endTime": 4.0},
        "grid": {"length": LENGTH, "height": HEIGHT, "nx": NX, "ny": NY, "close_packing": CP},
        "versions": {"openfoam": "v1912", "harness": "0.1.0", "python": "3.11"},
        "definitions": {"top_front": "x [m] of the downstream edge of the slurry, top rows"},
        "paper": [
            {
                "quantity": "top front at t = 4 s",
                "paper": "0.5",
                "ours": {lb: (0.8 if lb in ok else None) for lb in LABELS},
                "unit": "m",
            }
        ],
    }
    (results / "summary.json").write_text(json.dumps(summary))
    pd.DataFrame([r for lb in ok for r in metrics_rows(lb, speeds[lb])]).to_csv(
        results / "metrics.csv", index=False
    )
    x = (np.arange(NX) + 0.5) * LENGTH / NX
    crest = {"concentration": 0.3, "MP-PIC": 0.35}
    pd.DataFrame(
        [
            {"label": lb, "x": xi, "height": 0.08 * max(0.0, 1 - abs(xi - crest[lb]) / 0.3)}
            for lb in ok
            for xi in x
        ]
    ).to_csv(results / "bank_profile.csv", index=False)
    if len(ok) == 2:
        pd.DataFrame(
            {
                "time": [float(t) for t in TIMES],
                "mean_abs_difference": 0.01,
                "bank_mean_abs_difference": 0.2,
                "suspended_mean_abs_difference": 0.05,
            }
        ).to_csv(results / "difference.csv", index=False)
    np.savez(
        results / "fields.npz",
        **{f"{lb}@{t}": field(float(t), speeds[lb]) for lb in ok for t in TIMES},
    )
    return out


def png(path: Path) -> np.ndarray:
    assert path.is_file(), path
    assert path.stat().st_size > 5000, f"{path} is nearly empty"
    return mpimg.imread(path)


def test_report_of_two_finished_methods(tmp_path):
    out = write_results(tmp_path / "run", {"concentration": "ok", "MP-PIC": "ok"})
    index = build_report(out)
    assert index == out / "index.html"
    html = index.read_text()
    md = (out / "report.md").read_text()

    for name in ("fields", "difference", "fronts", "bank_profile"):
        png(out / "figures" / f"{name}.png")
    fields = png(out / "figures" / "fields.png")
    assert fields.shape[1] > fields.shape[0]  # 4 panels of a 4:1 slot per row

    for label in LABELS:
        assert label in html and label in md
    # MP-PIC's final top front is min(0.23456 * 4, 1) = 0.9382 to 4 significant digits
    assert fmt(0.23456 * 4) == "0.9382"
    assert "0.9382" in html and "0.9382" in md
    assert "top front at t = 4 s" in html  # the paper table
    assert "mean |A - B|, bank cells" in html  # the difference.csv row
    assert "x [m] of the downstream edge" in html  # the definitions
    assert "v1912" in html and "40000" in html  # versions and parcel count
    assert html.count("data:image/png;base64,") == 4
    assert 'src="figures/' not in html  # self-contained
    assert "](figures/fields.png)" in md and "](figures/difference.png)" in md
    assert "| concentration | MP-PIC |" in md


def test_failed_method_is_shown_and_the_other_reported(tmp_path):
    both = build_report(write_results(tmp_path / "both", {"concentration": "ok", "MP-PIC": "ok"}))
    out = write_results(tmp_path / "run", {"concentration": "ok", "MP-PIC": "failed"})
    # a stale difference map from an earlier build must not survive the rebuild
    (out / "figures").mkdir()
    (out / "figures" / "difference.png").write_bytes(b"stale")

    html = build_report(out).read_text()
    md = (out / "report.md").read_text()
    for text in (html, md):
        assert "Methods that did not finish" in text
        assert "fracturePICFoam exited with code 1 at t = 1.25 s" in text
        assert "Maximum number of iterations exceeded" in text
    assert html.index("did not finish") < html.index("Fields")  # prominent: first section
    assert "0.8" in html and "concentration" in html  # the finished label is reported

    assert not (out / "figures" / "difference.png").exists()
    one_row = png(out / "figures" / "fields.png")
    two_rows = mpimg.imread(both.parent / "figures" / "fields.png")
    assert one_row.shape[1] == two_rows.shape[1]
    assert one_row.shape[0] < two_rows.shape[0]  # only the finished label's row
    assert html.count("data:image/png;base64,") == 3


def test_single_method_run(tmp_path):
    out = write_results(tmp_path / "run", {"concentration": "ok", "MP-PIC": "ok"})
    summary_path = out / "results" / "summary.json"
    summary = json.loads(summary_path.read_text())
    summary["labels"] = ["concentration"]
    del summary["cases"]["MP-PIC"]
    summary_path.write_text(json.dumps(summary))
    (out / "results" / "difference.csv").unlink()
    html = build_report(out).read_text()
    assert html.count("data:image/png;base64,") == 3
    assert "No difference map" not in html and "did not finish" not in html


def test_missing_summary_raises(tmp_path):
    (tmp_path / "results").mkdir()
    with pytest.raises(HarnessError, match=r"summary\.json"):
        build_report(tmp_path)


def test_panel_times():
    assert nearest_times(TIMES, target_times(4.0)) == ["1", "2", "3", "4"]
    # a run that ends at 2 s: four evenly spaced written times ending at the last, never 0
    assert nearest_times(["0", "0.5", "1", "1.5", "2"], target_times(2.0)) == [
        "0.5",
        "1",
        "1.5",
        "2",
    ]
    assert nearest_times(["0", "1"], target_times(1.0)) == ["1", "1", "1", "1"]
    # a 30 s run is shown over its own span; the paper's times only for its cases
    names = [str(t) for t in range(31)]
    assert nearest_times(names, target_times(30.0)) == ["7", "15", "22", "30"]  # 7.5: first
    assert nearest_times(names, target_times(30.0, paper=True)) == ["1", "2", "3", "4"]
    assert nearest_times(TIMES, target_times(4.0, paper=True)) == ["1", "2", "3", "4"]
