"""MP-PIC ensembles (`harness run --seeds N`): the confidence interval arithmetic, and a small
run whose members differ only in their seed, aggregated into mean and 95 % half-width."""

import json
import math

import numpy as np
import pandas as pd
import pytest

from harness.case.case import paper_case
from harness.checks.sweep import analyse_sweep, combined_uncertainty
from harness.results.ensemble import CI, aggregate, ci95, t975
from harness.results.fields import read_cloud, time_names
from harness.run import pipeline


def test_ci95_is_students_half_width():
    x = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    # s = sqrt(2.5), t(4) = 2.776: 2.776 * 1.5811 / sqrt(5)
    assert ci95(x) == pytest.approx(2.776 * math.sqrt(2.5) / math.sqrt(5), rel=1e-12)
    assert t975(1) == 12.706 and t975(30) == 2.042 and t975(200) == 1.96
    assert np.isnan(ci95(np.array([3.0])))
    assert ci95(np.full(4, 0.7)) == 0.0
    columns = ci95(np.array([[1.0, 10.0], [3.0, 10.0]]), axis=0)
    assert columns == pytest.approx([12.706 * math.sqrt(2) / math.sqrt(2), 0.0])


def test_aggregate_matches_rows_by_time_and_skips_text():
    a = pd.DataFrame({"label": "x", "time": [0.5, 1.0], "h": [1.0, 2.0], "note": ["a", "b"]})
    b = pd.DataFrame({"label": "y", "time": [1.0, 0.5], "h": [4.0, 3.0], "note": ["c", "d"]})
    out = aggregate([a, b], "MP-PIC")
    assert list(out.columns) == ["label", "time", "h", f"h{CI}"]
    assert list(out.time) == [0.5, 1.0]
    assert list(out.h) == pytest.approx([2.0, 3.0])
    assert list(out[f"h{CI}"]) == pytest.approx([12.706 * 1.0 / 1.0] * 2)
    assert (out.label == "MP-PIC").all()


def test_the_crossover_band_adds_grid_and_ensemble_uncertainty_in_quadrature():
    table = pd.DataFrame(
        {
            "reynolds": [10.0, 100.0, 1000.0],
            "smoothed_mean_abs_difference": [0.01, 0.015, 0.04],
            f"smoothed_mean_abs_difference{CI}": [0.004, 0.0045, 0.004],
        }
    )
    u = combined_uncertainty(table, 0.3)
    assert u == pytest.approx(np.sqrt(0.3**2 + np.array([0.4, 0.3, 0.1]) ** 2))
    grid_only = table.drop(columns=f"smoothed_mean_abs_difference{CI}")
    assert combined_uncertainty(grid_only, None) is None
    wide = analyse_sweep(table, 0.02, 0.3, "grid")
    narrow = analyse_sweep(grid_only, 0.02, 0.3)
    assert wide.crossover == pytest.approx(narrow.crossover)
    (w0, w1), (n0, n1) = wide.crossover_range, narrow.crossover_range
    assert w0 is not None and n0 is not None and w1 is not None and n1 is not None
    assert w0 < n0 < narrow.crossover < n1 <= w1
    assert w0 < 100 < n0, "the spread at Re 100 lifts it over the threshold"


def small_case():
    case = paper_case(1000)
    for name, value in (("cellsX", 20), ("cellsY", 5), ("endTime", 0.4), ("writeInterval", 0.2)):
        case.set(name, value)
    return case


@pytest.fixture(scope="module")
def ensemble_run(tmp_path_factory):
    root = tmp_path_factory.mktemp("ensemble")
    case = small_case()
    case.set("randomSeed", 3)
    single = pipeline.run(small_case(), method="mppic", out=root / "single", quiet=True)
    seeded = pipeline.run(case, out=root / "seeds", quiet=True, seeds=3)
    return single, seeded


def test_members_differ_only_in_their_seed(ensemble_run):
    single, seeded = ensemble_run
    assert single.ok and seeded.ok, "\n".join(seeded.lines())
    run_dir = seeded.run_dir
    folders = sorted(p.name for p in run_dir.iterdir() if p.name.startswith("mppic"))
    assert folders == ["mppic-seed3", "mppic-seed4", "mppic-seed5"]
    assert (run_dir / "concentration").is_dir(), "the concentration method runs once"
    clouds = [read_cloud(run_dir / f, time_names(run_dir / f)[-1]) for f in folders]
    # the same parcel basis and about the same count (the fraction of a parcel due in a
    # step is injected at random), other positions
    counts = [c.positions.shape[0] for c in clouds]
    assert max(counts) - min(counts) <= 2, counts
    assert np.allclose(clouds[0].n_particle[0], clouds[1].n_particle)
    n = min(counts)
    assert not np.allclose(clouds[0].positions[:n], clouds[1].positions[:n])
    for f in folders:
        log = (run_dir / f / "log.fracturePICFoam").read_text()
        seed = int(f.removeprefix("mppic-seed"))
        assert f"(randomSeed {seed})" in log


def test_the_seed_reproduces_a_run(tmp_path, ensemble_run):
    # seed 0 is OpenFOAM's own default: a plain run and a --set randomSeed=0 run agree
    single, _ = ensemble_run
    case = small_case()
    case.set("randomSeed", 0)
    again = pipeline.run(case, method="mppic", out=tmp_path / "again", quiet=True)
    a = read_cloud(single.run_dir / "mppic", "0.4")
    b = read_cloud(again.run_dir / "mppic", "0.4")
    assert np.array_equal(a.positions, b.positions)


def test_metrics_carry_the_ensembles_mean_and_half_width(ensemble_run):
    _, seeded = ensemble_run
    results = seeded.run_dir / "results"
    table = pd.read_csv(results / "metrics.csv")
    mppic = table[table.label == "MP-PIC"]
    assert f"bank_height_mean{CI}" in mppic and f"inventory{CI}" in mppic
    assert list(mppic.time) == pytest.approx([0.2, 0.4])
    assert np.isfinite(mppic[f"bottom_front{CI}"]).all()
    assert (mppic[f"bottom_front{CI}"] > 0).any(), "three seeds, three different fronts"
    # the concentration method ran once: no interval
    conc = table[table.label == "concentration"]
    assert conc[f"bottom_front{CI}"].isna().all()
    summary = json.loads((results / "summary.json").read_text())
    entry = summary["cases"]["MP-PIC"]
    assert entry["seeds"] == [3, 4, 5]
    assert [m["seed"] for m in entry["members"]] == [3, 4, 5]
    diff = pd.read_csv(results / "difference.csv")
    assert f"smoothed_mean_abs_difference{CI}" in diff
    profile = pd.read_csv(results / "bank_profile.csv")
    assert f"height_equivalent{CI}" in profile
    assert "+-" in "\n".join(seeded.lines())
    assert "±" in (seeded.run_dir / "report.md").read_text()
