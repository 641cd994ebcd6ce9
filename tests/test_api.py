"""The Python API as README shows it: the example runs as written (both solvers, a coarse
mesh), and what it returns agrees with the results folder, summary.json's schema and
`harness report --json`."""

from __future__ import annotations

import contextlib
import io
import json
import re
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import pytest
from PIL import Image
from test_browser import browser, open_page  # noqa: F401  (browser: a fixture)

import harness
from harness.cli import main
from harness.errors import HarnessError
from harness.report import explorer
from harness.results.store import SCHEMA_FILE, SUMMARY_SCHEMA_VERSION, load_results

README = Path(__file__).resolve().parents[1] / "README.md"
#: The example's written times (writeInterval 0.5 s to its endTime 2 s)
WRITTEN = [0.5, 1.0, 1.5, 2.0]


def readme_example() -> str:
    """The first python block under README's "From Python" heading."""
    text = README.read_text()
    section = text[text.index("### From Python") :]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    """(stdout, run folder) of the README example, run in a fresh folder."""
    cwd = tmp_path_factory.mktemp("api")
    out = io.StringIO()
    with contextlib.chdir(cwd), contextlib.redirect_stdout(out):
        exec(compile(readme_example(), str(README), "exec"), {})
    return out.getvalue(), cwd / "reports" / "api-example"


def test_the_readme_example_runs_as_written(example):
    printed, folder = example
    lines = printed.splitlines()
    assert len(lines) == 3, printed
    for line, method in zip(lines, ("concentration", "mppic"), strict=False):
        m = re.fullmatch(rf"{method}: bank height (\S+) m at t = 2.0 s", line)
        assert m, line
        # a bank has begun: 10-15 mm packed (the paper case at its own mesh: 14 mm at 1.5 s)
        assert 0.005 < float(m.group(1)) < 0.03
    assert lines[2] == f"report: {folder / 'index.html'}"
    assert (folder / "index.html").is_file()


def test_run_and_load_read_the_same_folder(example):
    _, folder = example
    result = harness.load(folder)
    assert result.ok and result.labels == ["concentration", "MP-PIC"]
    table = pd.read_csv(folder / "results" / "metrics.csv")
    for method, label in (("concentration", "concentration"), ("mppic", "MP-PIC")):
        last = table[table.label == label].sort_values("time").iloc[-1]
        final = result.final(method)
        assert final == result.final(label)  # a method by key or by label
        assert final["time"] == pytest.approx(2.0)
        for key in ("inventory", "bank_height_mean", "bank_area", "max_fraction"):
            assert final[key] == pytest.approx(last[key], rel=1e-12)
        fields = result.fields(method)
        assert sorted(fields) == pytest.approx(WRITTEN)
        assert fields[2.0].shape == (10, 40)
    # the inventory is what the slot holds: sum C dA w, from the fields
    c = result.fields("concentration")[2.0]
    volume = c.sum() * (1.0 / 40) * (0.25 / 10) * 0.005
    assert result.final("concentration")["inventory"] == pytest.approx(volume, rel=1e-6)


def test_summary_json_follows_its_schema_and_report_json_prints_it(example, capsys):
    _, folder = example
    summary = json.loads((folder / "results" / "summary.json").read_text())
    jsonschema.validate(summary, json.loads(SCHEMA_FILE.read_text()))
    assert summary["schema_version"] == SUMMARY_SCHEMA_VERSION
    assert summary["written_times"]["MP-PIC"] == pytest.approx(WRITTEN)
    assert summary["cases"]["MP-PIC"]["parcels"] > 0
    assert summary["final_difference"]["time"] == pytest.approx(2.0)

    assert main(["report", str(folder), "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == summary

    # a folder written before version 2 gets final and written_times from its tables
    old = dict(summary)
    for key in ("schema_version", "final", "final_difference", "written_times"):
        old.pop(key)
    (folder / "results" / "summary.json").write_text(json.dumps(old))
    try:
        assert main(["report", str(folder), "--json"]) == 0
        upgraded = json.loads(capsys.readouterr().out)
        assert upgraded["final"] == summary["final"]
        assert upgraded["written_times"] == summary["written_times"]
        jsonschema.validate(upgraded, json.loads(SCHEMA_FILE.read_text()))
    finally:
        (folder / "results" / "summary.json").write_text(json.dumps(summary, indent=2))


def test_the_explorer_and_the_animation_hold_every_written_time(example):
    _, folder = example
    res = load_results(folder / "results")
    data = explorer.explorer_data(res)
    assert data["times"] == pytest.approx(WRITTEN)
    # each panel decodes back to its field within half a level of its scale
    for panel, label in zip(data["panels"], res.fields, strict=False):
        for k, t in enumerate(("0.5", "1", "1.5", "2")):
            shown = explorer.dequantise(
                panel["frames"][k], (panel["ny"], panel["nx"]), panel["low"], panel["high"]
            )
            step = (panel["high"] - panel["low"]) / explorer.LEVELS
            assert np.abs(shown - res.fields[label][t]).max() <= 0.5 * step + 1e-12
    html = (folder / "index.html").read_text()
    assert 'id="explorer-slider"' in html and 'max="3"' in html
    gif = Image.open(folder / "figures" / "animation.gif")
    assert gif.n_frames == 4
    assert 'href="figures/animation.gif"' in html


def test_the_real_report_opens_cleanly_in_chromium(example, browser):  # noqa: F811
    _, folder = example
    page, errors, outside = open_page(browser, folder / "index.html")
    assert errors == [] and outside == []
    assert page.locator("#explorer-time").text_content() == "t = 2 s"
    page.locator("#explorer-slider").fill("0")
    assert page.locator("#explorer-time").text_content() == "t = 0.5 s"
    broken = page.evaluate(
        "() => Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
        ".map(i => i.alt)"
    )
    assert broken == []
    page.screenshot(path=str(folder / "report-screenshot.png"), full_page=True)
    page.close()


def test_api_errors_name_what_is_wrong(example, tmp_path):
    _, folder = example
    result = harness.load(folder)
    with pytest.raises(HarnessError, match="has concentration, MP-PIC"):
        result.final("dpm")
    case = harness.Case.paper(re=100)
    with pytest.raises(HarnessError, match="unknown parameter 'cellX'"):
        case.set("cellX", 40)
    case.set("muFluid", 2000.0)  # above muFluid's range: refused before anything is written
    with pytest.raises(HarnessError, match=r"muFluid.*\[1e-06, 1000\]"):
        harness.simulate(case, tmp_path / "bad")
    assert not (tmp_path / "bad").exists()
    with pytest.raises(HarnessError, match="not a finished run folder"):
        harness.load(tmp_path)


def test_a_run_exports_its_fields_and_rebuilds_its_report(example, tmp_path):
    import meshio

    _, folder = example
    result = harness.load(folder)
    pvd = result.export(out=tmp_path / "paraview")
    assert pvd == tmp_path / "paraview" / "fields.pvd"
    last = meshio.read(sorted((tmp_path / "paraview").glob("*.vtu"))[-1])
    exported = last.cell_data["fraction.mppic"][0]
    assert exported.size == 400
    assert sorted(exported) == pytest.approx(sorted(result.fields("mppic")[2.0].ravel()))
    (folder / "index.html").unlink()
    assert result.rebuild_report() == folder / "index.html" and result.report.is_file()
