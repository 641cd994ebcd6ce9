"""The sweep and validation pages from synthetic run folders (no OpenFOAM): a thumbnail per
finished Re linked to its report, a failed Re named without one, and the sweep figure's
crossover band and ensemble band."""

from __future__ import annotations

import base64
import io
import re
from pathlib import Path

import matplotlib.axes
import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest
from test_report import write_results

from harness.checks import sweep, validate
from harness.checks.study import DIFFERENCE_METRIC, folder_name
from harness.report import thumbnails
from harness.results.ensemble import CI
from harness.results.store import load_results

OK = {"concentration": "ok", "MP-PIC": "ok"}
FAILED = {"concentration": "ok", "MP-PIC": "failed"}
#: Re -> statuses of the synthetic sweep: Re 100's MP-PIC failed.
RUNS = {10.0: OK, 100.0: FAILED, 1000.0: OK}
TILE = re.compile(r'<figure class="thumbnail"[^>]*>(.*?)</figure>', re.S)


def run_folders(parent: Path, runs: dict[float, dict[str, str]]) -> None:
    """One run folder per Re, each with its results and its report (a stand-in: the run
    report takes seconds to draw and test_report tests it)."""
    for r, statuses in runs.items():
        folder = write_results(parent / folder_name(r), statuses)
        (folder / "index.html").write_text(f"<html>Re {r:g}</html>")


def sweep_result(half: float | None = None) -> sweep.SweepResult:
    """Re 10 and 1000 finished (0.01, 0.03), Re 100 failed; threshold 0.02 with a 10 %
    grid uncertainty: a crossover between 10 and 1000 with a band around it."""
    table = pd.DataFrame(
        {"reynolds": list(RUNS), DIFFERENCE_METRIC: [0.01, np.nan, 0.03], "time": 4.0}
    )
    if half is not None:
        table[f"{DIFFERENCE_METRIC}{CI}"] = [half, np.nan, half]
    return sweep.analyse_sweep(table, 0.02, relative_uncertainty=0.1, source="test grid study")


def decode(tile: str) -> np.ndarray:
    data = re.search(r'src="data:image/png;base64,([^"]+)"', tile)
    assert data, tile[:200]
    return mpimg.imread(io.BytesIO(base64.b64decode(data.group(1))), format="png")


def hrefs(tile: str) -> set[str]:
    return set(re.findall(r'href="([^"]+)"', tile))


def test_sweep_page_has_a_linked_thumbnail_per_finished_re(tmp_path):
    out = tmp_path / "sw"
    run_folders(out, RUNS)
    index = sweep.write(sweep_result(), out, "Reynolds sweep: synthetic")
    html = index.read_text()
    tiles = TILE.findall(html)
    assert len(tiles) == len(RUNS), "every swept Re is named on the page"
    drawn = [t for t in tiles if "<img" in t]
    assert len(drawn) == 2, "a thumbnail per finished Re, none for the failed one"
    for r, tile in zip(RUNS, tiles, strict=True):
        assert f"Re {r:g}" in tile
        # each tile links to that Re's own report, relative to the page
        assert hrefs(tile) == {f"{folder_name(r)}/index.html"}
        assert (index.parent / f"{folder_name(r)}/index.html").is_file()
    for tile in drawn:
        image = decode(tile)
        # 320 px wide, two methods and their difference: three slot rows
        assert image.shape[:2] == (305, 320)
        colours = np.unique(image.reshape(-1, image.shape[-1]).round(2), axis=0)
        assert len(colours) > 20, "a field, not a blank image"
    failed = tiles[1]
    assert "<img" not in failed and "MP-PIC failed" in failed
    md = (out / "report.md").read_text()
    assert "[![Re 10](thumbnails/re-10.png)](re-10/index.html)" in md
    assert (out / "thumbnails" / "re-10.png").is_file()
    assert not (out / "thumbnails" / "re-100.png").exists()


def test_a_failed_rerun_drops_its_stale_thumbnail(tmp_path):
    out = tmp_path / "sw"
    run_folders(out, {10.0: OK})
    thumbnails.gallery({"Re 10": out / "re-10"}, out)
    assert (out / "thumbnails" / "re-10.png").is_file()
    (out / "re-10" / "results" / "summary.json").unlink()
    tile = thumbnails.gallery({"Re 10": out / "re-10"}, out).tiles[0]
    assert tile.path is None and "no results" in tile.caption
    assert not (out / "thumbnails" / "re-10.png").exists()


def test_thumbnail_of_one_method_has_no_difference_row(tmp_path):
    run = write_results(tmp_path / "run", OK)
    res = load_results(run / "results")
    both = mpimg.imread(thumbnails.draw_thumbnail(res, tmp_path / "both.png", "Re 10"))
    del res.fields["MP-PIC"]
    one = mpimg.imread(thumbnails.draw_thumbnail(res, tmp_path / "one.png", "Re 10"))
    assert one.shape[1] == both.shape[1] == 320
    assert one.shape[0] < both.shape[0] / 2  # one row against three


def test_crossover_band_extent():
    r = sweep_result()
    lo, hi = r.crossover_range
    assert lo is not None and hi is not None and lo < r.crossover < hi
    assert sweep.crossover_band(r) == pytest.approx((lo, hi))
    # an end whose curve never crosses inside the sweep is the swept range's edge
    r.crossover_range = (lo, None)
    assert sweep.crossover_band(r) == pytest.approx((lo, 1000.0))
    assert "beyond the swept Re" in sweep.caption(r)
    # no uncertainty: no band
    plain = sweep.analyse_sweep(r.table, 0.02)
    assert plain.crossover is not None and sweep.crossover_band(plain) is None
    assert "red span" not in sweep.caption(plain) and "red line" in sweep.caption(plain)


def test_sweep_figure_draws_the_crossover_band_and_the_ensemble_band(tmp_path, monkeypatch):
    spans: list[tuple[float, float]] = []
    fills: list[tuple[np.ndarray, np.ndarray]] = []
    axvspan, fill_between = matplotlib.axes.Axes.axvspan, matplotlib.axes.Axes.fill_between

    def spy_span(self, lo, hi, *args, **kwargs):
        spans.append((lo, hi))
        return axvspan(self, lo, hi, *args, **kwargs)

    def spy_fill(self, x, y1, y2, *args, **kwargs):
        fills.append((np.asarray(y1), np.asarray(y2)))
        return fill_between(self, x, y1, y2, *args, **kwargs)

    monkeypatch.setattr(matplotlib.axes.Axes, "axvspan", spy_span)
    monkeypatch.setattr(matplotlib.axes.Axes, "fill_between", spy_fill)
    r = sweep_result(half=0.002)
    with_band = mpimg.imread(sweep.draw(r, tmp_path / "band.png"))
    assert spans == [pytest.approx(r.crossover_range)]
    # the ensembles' 95 % CI around the finished Re's differences
    assert len(fills) == 1
    assert fills[0][0] == pytest.approx([0.008, 0.028])
    assert fills[0][1] == pytest.approx([0.012, 0.032])
    caption = sweep.caption(r)
    assert "red span" in caption and "95 % confidence interval" in caption

    spans.clear()
    r.crossover_range = (None, None)
    without = mpimg.imread(sweep.draw(r, tmp_path / "plain.png"))
    assert spans == []
    assert with_band.shape == without.shape
    assert np.abs(with_band - without).max() > 0.05, "the shaded span shows in the image"


def test_validation_page_has_the_paper_runs_thumbnails(tmp_path):
    out = tmp_path / "val"
    run_folders(out / "paper", {10.0: OK, 100.0: OK, 1000.0: OK})
    v = validate.Validation("quick", [validate.Row("paper", "x", 1.0, 1.0, 0.0, 0.1, True)])
    html = validate.write(v, out).read_text()
    paper = html[html.index("Paper reproduction") : html.index("MP-PIC ensembles")]
    tiles = TILE.findall(paper)
    assert len(tiles) == 3
    for r, tile in zip((10, 100, 1000), tiles, strict=True):
        assert hrefs(tile) == {f"paper/re-{r}/index.html"}
        assert (out / "paper" / f"re-{r}" / "index.html").is_file()
        assert decode(tile).shape[:2] == (305, 320)
    # no paper runs (they did not start): no thumbnails
    bare = tmp_path / "bare"
    bare.mkdir()
    assert 'class="thumbnail"' not in validate.write(validate.Validation("quick"), bare).read_text()
