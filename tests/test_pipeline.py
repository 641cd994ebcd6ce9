"""`harness run` end to end on a small, short case: both methods at once, results, report,
a failing solver, rerunning an edited case, and `harness compare`."""

import json
import subprocess
import sys

import pandas as pd
import pytest

from harness.case.case import paper_case
from harness.case.render import render_case as real_render_case
from harness.results.fields import time_names
from harness.run import pipeline

#: Long enough for the slurry to fill more than the first 5 cm cell: MP-PIC's fraction is
#: smoothed over a cell (particleSmoothingWidth), so a front inside the first cell reads 0.
END_TIME = 0.4
WRITE = 0.2


def small_case(re: float = 1000.0):
    case = paper_case(re)
    for name, value in (
        ("cellsX", 20),
        ("cellsY", 5),
        ("endTime", END_TIME),
        ("writeInterval", WRITE),
    ):
        case.set(name, value)
    return case


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "paper"
    return pipeline.run(small_case(), out=out, quiet=True)


def test_both_methods_finish_into_one_folder_with_their_logs(finished_run):
    assert finished_run.ok, "\n".join(finished_run.lines())
    for method, solver in (
        ("concentration", "concentrationTransportFoam"),
        ("mppic", "fracturePICFoam"),
    ):
        case_dir = finished_run.run_dir / method
        assert (case_dir / f"log.{solver}").is_file()
        assert (case_dir / "log.blockMesh").is_file()
        assert float(time_names(case_dir)[-1]) == pytest.approx(END_TIME)


def test_results_hold_every_written_time_of_both_methods(finished_run):
    results = finished_run.run_dir / "results"
    table = pd.read_csv(results / "metrics.csv")
    assert sorted(table.label.unique()) == ["MP-PIC", "concentration"]
    for label in ("MP-PIC", "concentration"):
        assert list(table[table.label == label].time) == pytest.approx([WRITE, END_TIME])
    # X
    final = table[table.time == END_TIME].set_index("label")
    assert (final.bottom_front > 0.04).all() and (final.bottom_front < 0.4).all()
    # Injected volume U H w C t, from each solver's own balance.
    injected = 0.2 * 0.25 * 0.005 * 0.2 * END_TIME
    assert final.injected.to_numpy() == pytest.approx([injected, injected], rel=0.02)
    diff = pd.read_csv(results / "difference.csv")
    assert list(diff.time) == pytest.approx([WRITE, END_TIME])
    assert (diff.mean_abs_difference >= 0).all() and (diff.mean_abs_difference < 0.2).all()
    summary = json.loads((results / "summary.json").read_text())
    assert summary["cases"]["MP-PIC"]["parcels"] > 0
    assert summary["cases"]["concentration"]["status"] == "ok"


def test_report_is_built_and_can_be_rebuilt_without_rerunning(finished_run):
    assert finished_run.report == finished_run.run_dir / "index.html"
    html = finished_run.report.read_text()
    assert "MP-PIC" in html and "concentration" in html
    assert (finished_run.run_dir / "report.md").is_file()
    finished_run.report.unlink()
    out = subprocess.run(
        [sys.executable, "-m", "harness", "report", str(finished_run.run_dir)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    assert finished_run.report.is_file()


def test_a_failing_solver_is_reported_and_does_not_hide_the_other(tmp_path, monkeypatch):
    def render_broken_mppic(case, method, dest, toolchain=None):
        case_dir = real_render_case(case, method, dest, toolchain)
        if method == "mppic":  # a dictionary the solver cannot read
            (case_dir / "constant" / "kinematicCloudProperties").write_text("FoamFile {\n")
        return case_dir

    monkeypatch.setattr(pipeline, "render_case", render_broken_mppic)
    outcome = pipeline.run(small_case(), out=tmp_path / "broken", quiet=True)
    assert not outcome.ok
    status = {s.method.key: s.results[0] for s in outcome.summaries}
    assert status["concentration"].ok
    assert status["mppic"].status == "failed"
    assert "fracturePICFoam failed" in status["mppic"].message
    assert status["mppic"].log_tail, "the failure shows the tail of the solver's log"
    text = "\n".join(outcome.lines())
    assert "mppic: failed" in text and "concentration: ok" in text
    summary = json.loads((tmp_path / "broken" / "results" / "summary.json").read_text())
    assert summary["cases"]["MP-PIC"]["status"] == "failed"
    table = pd.read_csv(tmp_path / "broken" / "results" / "metrics.csv")
    assert set(table.label) == {"concentration"}
    assert outcome.report is not None and "fracturePICFoam failed" in outcome.report.read_text()


def test_case_dir_reruns_the_case_as_edited(finished_run, tmp_path):
    import shutil

    case_dir = tmp_path / "edited"
    shutil.copytree(finished_run.run_dir / "concentration", case_dir)
    params = case_dir / "constant" / "caseParameters"
    params.write_text(
        params.read_text().replace(f"endTime             {END_TIME};", "endTime             0.6;")
    )
    assert "endTime             0.6;" in params.read_text()
    out = subprocess.run(
        [sys.executable, "-m", "harness", "run", "--case-dir", str(case_dir), "--quiet"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    assert time_names(case_dir)[-1] == "0.6"
    assert (case_dir / "index.html").is_file()
    table = pd.read_csv(case_dir / "results" / "metrics.csv")
    assert table.time.max() == pytest.approx(0.6)


def test_compare_reports_two_finished_cases(finished_run, tmp_path):
    a = finished_run.run_dir / "concentration"
    b = finished_run.run_dir / "mppic"
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "harness",
            "compare",
            str(a),
            str(b),
            "--labels",
            "Euler",
            "Lagrange",
            "--out",
            str(tmp_path / "cmp"),
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    table = pd.read_csv(tmp_path / "cmp" / "results" / "metrics.csv")
    assert set(table.label) == {"Euler", "Lagrange"}
    assert (tmp_path / "cmp" / "index.html").is_file()


def _progress_output(tty: bool) -> str:
    import io

    from harness.run.progress import ProgressDisplay
    from harness.run.runner import Progress

    class Stream(io.StringIO):
        def isatty(self):
            return tty

    out = Stream()
    with ProgressDisplay(out) as display:
        for t in (0.5, 1.0, 2.5, 4.0):
            display(Progress("run/concentration", "concentrationTransportFoam", t, 4.0, t))
        display(Progress("run/mppic", "fracturePICFoam", 2.0, 4.0, 10.0))
    return out.getvalue()


def test_progress_on_a_terminal_draws_one_bar_per_case():
    text = _progress_output(tty=True)
    assert "run/concentration" in text and "run/mppic" in text
    assert "100%" in text and "50%" in text
    assert "t = 4/4 s" in text and "t = 2/4 s" in text


def test_progress_without_a_terminal_prints_a_line_per_tenth():
    lines = _progress_output(tty=False).splitlines()
    ours = [line for line in lines if line.startswith("run/concentration")]
    # 0.5/4 (12.5 %), 1/4, 2.5/4, 4/4 fall in four different tenths: four lines, no redraws
    assert len(ours) == 4 and "\x1b" not in "".join(lines)
    assert "100.0%" in ours[-1] and "t = 4/4 s" in ours[-1]
    assert any("remaining 10 s" in line for line in lines if line.startswith("run/mppic"))
