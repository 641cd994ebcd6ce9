"""The time explorer's data, its SVG plots and the animation, from synthetic results (no
OpenFOAM); tests/test_browser.py drives the same page in Chromium."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from test_report import CP, TIMES, write_results

from harness.report import animation, explorer, svg
from harness.report.run_report import build_report
from harness.results.remap import on_common_grid
from harness.results.store import load_results


@pytest.fixture
def results(tmp_path: Path):
    out = write_results(tmp_path / "run", {"concentration": "ok", "MP-PIC": "ok"})
    return out, load_results(out / "results")


def test_quantised_fields_come_back_within_half_a_level():
    rng = np.random.default_rng(3)
    c = rng.uniform(0, CP, (7, 11))
    back = explorer.dequantise(explorer.quantise(c, 0.0, CP), c.shape, 0.0, CP)
    assert np.abs(back - c).max() <= 0.5 * CP / explorer.LEVELS + 1e-15
    # rows travel top first (canvas order): the bottom row is the last 11 bytes
    raw = np.frombuffer(__import__("base64").b64decode(explorer.quantise(c, 0, CP)), np.uint8)
    assert raw[-11:] == pytest.approx(np.rint(c[0] / CP * explorer.LEVELS))


def test_every_written_time_is_a_frame_and_long_runs_are_thinned(results):
    _, res = results
    assert explorer.frame_times(res) == [float(t) for t in TIMES]
    many = {f"{0.1 * k:.1f}": np.zeros((2, 4)) for k in range(1, 151)}
    res.fields = {"concentration": many}
    times = explorer.frame_times(res)
    assert len(times) == explorer.MAX_FRAMES
    assert times[0] == pytest.approx(0.1) and times[-1] == pytest.approx(15.0)
    assert all(np.diff(times) > 0)
    assert explorer.explorer_data(res)["thinned"] is True


def test_panels_show_each_method_and_the_difference_on_one_scale(results):
    _, res = results
    data = explorer.explorer_data(res)
    assert [p["title"] for p in data["panels"]] == [
        "concentration",
        "MP-PIC",
        "concentration − MP-PIC",
    ]
    conc, mppic, diff = data["panels"]
    assert (conc["low"], conc["high"]) == (0.0, CP) == (mppic["low"], mppic["high"])
    largest = max(
        np.abs(res.fields["concentration"][t] - res.fields["MP-PIC"][t]).max() for t in TIMES
    )
    assert diff["low"] == -diff["high"] and largest <= diff["high"] <= 1.1 * largest
    k = TIMES.index("3")
    shown = explorer.dequantise(
        diff["frames"][k], (diff["ny"], diff["nx"]), -diff["high"], diff["high"]
    )
    expected = res.fields["concentration"]["3"] - res.fields["MP-PIC"]["3"]
    assert np.abs(shown - expected).max() <= diff["high"] / explorer.LEVELS + 1e-12


def test_a_method_with_fewer_times_shows_its_nearest_and_meshes_may_differ(results):
    _, res = results
    fine = {
        t: np.kron(c, np.ones((2, 2))) for t, c in res.fields["MP-PIC"].items() if t in ("1", "3")
    }
    res.fields["MP-PIC"] = fine  # 50 x 200 cells, two times only
    data = explorer.explorer_data(res)
    conc, mppic, diff = data["panels"]
    assert (mppic["nx"], mppic["ny"]) == (200, 50) and (diff["nx"], diff["ny"]) == (100, 25)
    assert mppic["shown"] == [1.0, 1.0, 1.0, 1.0, 1.0, 3.0, 3.0, 3.0, 3.0]  # nearest of 1 and 3
    assert conc["shown"] == [float(t) for t in TIMES]
    a, b = on_common_grid(res.fields["concentration"]["3"], fine["3"])
    shown = explorer.dequantise(diff["frames"][-1], (25, 100), -diff["high"], diff["high"])
    assert np.abs(shown - (a - b)).max() <= diff["high"] / explorer.LEVELS + 1e-12
    assert shown[a == b] == pytest.approx(0.0, abs=1e-15)  # no difference reads exactly 0


def test_a_label_cannot_break_out_of_the_page(results):
    _, res = results
    evil = '</script><script>alert("x")</script>'
    res.fields = {evil: res.fields["concentration"]}
    res.summary["labels"] = [evil]
    page = explorer.explorer(res).html()
    assert evil not in page
    payload = re.search(r'id="explorer-data">(.*?)</script>', page, re.S).group(1)
    assert json.loads(payload)["panels"][0]["title"] == evil


def test_nice_ticks_are_round_and_cover_the_range():
    assert svg.nice_ticks(0, 4) == [0, 1, 2, 3, 4]
    assert svg.nice_ticks(0, 0.0796) == pytest.approx([0, 0.02, 0.04, 0.06])
    assert svg.nice_ticks(0.5, 30) == [10, 20, 30]
    assert "-0" not in [f"{t:g}" for t in svg.nice_ticks(0, 1)]


def test_the_marker_and_the_profiles_follow_the_frames(results):
    _, res = results
    block = explorer.explorer(res)
    fronts = block.plots[0].svg("fronts")
    assert 'class="marker"' in fronts and 'data-x1="4"' in fronts
    profiles = block.plots[-1].svg("profile")
    assert profiles.count('class="profile"') == len(TIMES)
    assert profiles.count("<polyline") >= 2 * (len(TIMES) - 1)  # both methods (t = 0 is empty)


def test_the_animation_has_a_frame_per_time_in_the_report_colours(results):
    out, res = results
    gif = animation.draw_animation(res, out / "movie.gif")
    with Image.open(gif) as im:
        assert im.n_frames == len(TIMES)
        im.seek(len(TIMES) - 1)
        rgb = np.asarray(im.convert("RGB")).astype(int)
    height = round(animation.WIDTH * 0.25 / 1.0)
    # the concentration panel at t = 4 s: bank (red) bottom left, clear fluid (blue) right
    bank = rgb[animation.TITLE + height - 2, 5]
    fluid = rgb[animation.TITLE + 5, animation.WIDTH - 5]
    assert bank[0] > 100 and bank[2] < 60, bank
    assert fluid[2] > 80 and fluid[0] < 40, fluid


def test_the_report_links_the_animation_and_report_md_points_to_the_page(results):
    out, _ = results
    html = build_report(out).read_text()
    assert 'href="figures/animation.gif"' in html and (out / "figures" / "animation.gif").is_file()
    assert "index.html" in (out / "report.md").read_text()
