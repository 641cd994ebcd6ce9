"""The harness from Python: build a case, run it, read what it measured.

    from harness import Case, simulate, load

    case = Case.paper(re=100)                 # the paper's slot (Table 1) at Re = 100
    case.set("endTime", 1.0)                  # any registry entry, SI units
    result = simulate(case, "reports/demo")   # both methods, as `harness run` does
    result.final("mppic")["bank_height_mean"]

`harness run` is `simulate` with its flags (the name `harness.run` is the subpackage that
runs cases); `load` reads any finished run folder (from the CLI, the API, a sweep member
or `harness compare`) without rerunning anything.
"""

from __future__ import annotations

from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .case.case import Case
from .case.methods import METHODS
from .errors import HarnessError
from .results.store import Results, load_results, load_summary
from .run.pipeline import RunOutcome

__all__ = ["Case", "Run", "load", "simulate"]


@dataclass
class Run:
    """A finished run folder read back: its summary (results/summary.json, schema in
    harness/results/summary.schema.json), metrics and fields. Methods are named by key
    ("concentration", "mppic") or by their report label ("MP-PIC")."""

    folder: Path
    results: Results
    summary: dict[str, Any]
    #: how the run went, as `harness run` prints it (None for a folder read with load)
    outcome: RunOutcome | None = None

    @property
    def ok(self) -> bool:
        """Every method finished."""
        return all(c.get("status") == "ok" for c in self.summary["cases"].values())

    @property
    def labels(self) -> list[str]:
        return list(self.summary["labels"])

    @property
    def report(self) -> Path:
        return self.folder / "index.html"

    @property
    def metrics(self) -> pd.DataFrame:
        """Every metric of every label at every written time (metrics.csv)."""
        return self.results.metrics

    def label(self, method: str) -> str:
        """The report label of a method key or label; an error naming the labels run."""
        if method in self.labels:
            return method
        if method in METHODS and METHODS[method].label in self.labels:
            return METHODS[method].label
        raise HarnessError(f"method {method!r} is not in this run; it has {', '.join(self.labels)}")

    def final(self, method: str) -> dict[str, float | None]:
        """The method's metrics at its last written time (SI; an ensemble's mean, with
        <metric>_ci95); None where undefined. Definitions: summary["definitions"]."""
        label = self.label(method)
        final = self.summary.get("final", {}).get(label)
        if final is None:
            status = self.summary["cases"][label].get("status")
            raise HarnessError(f"{label} has no results (status {status})")
        return dict(final)

    def fields(self, method: str) -> dict[float, np.ndarray]:
        """time [s] -> particle volume fraction, shape (ny, nx), row 0 at the bottom."""
        return {float(t): c for t, c in self.results.fields.get(self.label(method), {}).items()}

    def export(self, fmt: str = "vtu", out: str | Path | None = None, force: bool = False) -> Path:
        """The fields as a ParaView time series (`harness export`): the file to open."""
        from .results.export import export

        return export(self.folder, fmt, Path(out) if out is not None else None, force)

    def rebuild_report(self) -> Path:
        """index.html, report.md and the figures again from results/ (`harness report`)."""
        from .report.run_report import build_report

        return build_report(self.folder)


def load(folder: str | Path) -> Run:
    """A finished run folder (it holds results/)."""
    folder = Path(folder)
    return Run(folder, load_results(folder / "results"), load_summary(folder / "results"))


def simulate(
    case: Case,
    out: str | Path | None = None,
    *,
    method: str = "both",
    seeds: int = 1,
    ranks: int | None = None,
    force: bool = False,
    quiet: bool = True,
    watchdog: float = 300.0,
) -> Run:
    """Render, mesh and run `case` with both methods (or method="concentration" |
    "mppic") into `out` (default reports/<case>-<time>), then measure, compare and build
    the report, exactly as `harness run`. seeds > 1 runs MP-PIC once per seed (an
    ensemble); ranks runs each case on that many MPI ranks. A method that fails is in the
    result (run.ok is False) with its log; a bad case raises HarnessError before anything
    runs."""
    from .case.render import ranks as rendered_on
    from .run import pipeline

    with ExitStack() as stack:
        if ranks is not None:  # else as the case (or an enclosing `harness --np`) says
            stack.enter_context(rendered_on(ranks))
        outcome = pipeline.run(
            case, method, Path(out) if out is not None else None, force, quiet, watchdog, seeds
        )
    if not (outcome.run_dir / "results" / "summary.json").is_file():
        # nothing was measured (e.g. the results could not be read): say why, keep the folder
        raise HarnessError("; ".join(outcome.lines()))
    result = load(outcome.run_dir)
    result.outcome = outcome
    return result
