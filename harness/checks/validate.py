"""`harness validate`: every verification check for both methods (dense settling and batch
sedimentation included), a grid-convergence study of the key metrics (observed order and
Roache's GCI), MP-PIC's own grid study with the parcels refined with the cells (beside one
with fixed parcels per cell), a time-step study, and the paper-reproduction table with the
MP-PIC runs as seed ensembles (95 % confidence intervals).
Writes validation.json, index.html and report.md; a check that misses its tolerance makes the
command exit non-zero.

`--quick` runs the same sections on coarse grids and short times (inside `make test`).
"""

from __future__ import annotations

import json
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import paper
from ..case.case import paper_case
from ..case.methods import CONCENTRATION, KEYS, METHODS, MPPIC
from ..errors import HarnessError
from ..report.blocks import Block, Table, Text, fmt
from ..report.page import Section, write_page
from ..report.thumbnails import gallery
from ..results.ensemble import CI
from .study import (
    DIFFERENCE_METRIC,
    GRIDS,
    final_difference,
    folder_name,
    grid_study,
    run_reynolds,
    time_step_study,
)
from .verify import check_module

END_TIME = {"full": 4.0, "quick": 1.0}
#: MP-PIC seeds of the paper runs: the ensemble's 95 % confidence intervals.
SEEDS = {"full": 5, "quick": 2}
#: Dense suspensions (settling) and batch sedimentation, by mode: (viscosity, C0).
DENSE = {"full": [(1e-3, 0.4), (1e-2, 0.5)], "quick": [(1e-2, 0.4)]}
SEDIMENTATION = {"full": [(1e-2, 0.2), (1e-3, 0.45)], "quick": [(1e-2, 0.3)]}
#: The MP-PIC grid study that refines the parcels with the cells: parcels per cell grow like
#: refinement^2 (PARCEL_EXPONENT), so a cell's parcel noise 1/sqrt(N) falls like h, as fast
#: as the averaging's first-order error; beside it the same grids with fixed parcels per cell.
MPPIC_GRIDS = {"full": [(108, 27), (72, 18), (48, 12)], "quick": [(36, 9), (24, 6), (16, 4)]}
PARCEL_EXPONENT = 2.0
#: The time-step study: the paper case at Re 1000 on this grid at deltaT, /2, /4.
TIME_STEP_GRID = {"full": (100, 25), "quick": (32, 8)}
#: GCI targets of the refined-parcels MP-PIC study (enforced in full mode).
MPPIC_GCI_TARGET = {"bank_height_mean": 0.10, "bank_area": 0.10}
#: Paper runs for the reproduction table (Re 10, 100, 1000).
PAPER_RUN: dict[str, dict[str, Any]] = {
    "full": {"end_time": 4.0, "cells": (100, 25)},
    "quick": {"end_time": 2.0, "cells": (60, 15)},
}


@dataclass
class Row:
    section: str
    name: str
    measured: float | None
    expected: float | str | None
    rel_error: float | None
    tolerance: float | None
    passed: bool | None  # None: reported, not a check
    note: str = ""


@dataclass
class Validation:
    mode: str
    rows: list[Row] = field(default_factory=list)
    grid: list[dict[str, Any]] = field(default_factory=list)
    runtime_s: float = 0.0

    @property
    def passed(self) -> bool:
        return all(r.passed is not False for r in self.rows)

    @property
    def failures(self) -> list[Row]:
        return [r for r in self.rows if r.passed is False]

    def to_json(self) -> dict[str, Any]:
        return {
            "mode": self.mode,
            "passed": self.passed,
            "runtime_s": self.runtime_s,
            "checks": [r.__dict__ for r in self.rows],
            "grid_study": self.grid,
        }


# ------------------------------------------------------------------ verification checks


def check_list(mode: str) -> list[tuple[str, str, dict[str, Any]]]:
    quick = mode == "quick"
    c, m = CONCENTRATION.key, MPPIC.key
    checks: list[tuple[str, str, dict[str, Any]]] = [
        ("hele-shaw", c, {"viscosity": 1e-3}),
        ("hele-shaw", m, {"viscosity": 1e-3}),
        ("hele-shaw", c, {"aperture_profile": "linear"}),
        ("hele-shaw", m, {"aperture_profile": "linear"}),
        ("rest", c, {}),
    ]
    for mu in (1e-2,) if quick else (1e-3, 1e-2, 1e-1):
        checks += [("settling", c, {"viscosity": mu}), ("settling", m, {"viscosity": mu})]
    for mu, c0 in DENSE[mode]:
        options = {"viscosity": mu, "concentration": c0}
        checks += [("settling", c, options), ("settling", m, options)]
    for mu, c0 in SEDIMENTATION[mode]:
        options = {"viscosity": mu, "concentration": c0}
        checks += [("sedimentation", c, options), ("sedimentation", m, options)]
    checks += [
        ("mass", c, {"end_time": 1.0} if quick else {}),
        ("mass", m, {"end_time": 1.0, "cells": (50, 13)} if quick else {}),
    ]
    if not quick:
        checks.append(("gravity-current", c, {}))
    # quick: the three coarser grids (fifth order holds from 16 to 64 cells, as
    # tests/test_weno.py asserts); the 128-cell grid is four fifths of the check's cost
    advection = {"scheme": "WENO5", "cells": (16, 32, 64)} if quick else {"scheme": "WENO5"}
    checks.append(("advection", c, advection))
    return checks


def run_checks(mode: str, workdir: Path) -> list[Row]:
    rows: list[Row] = []
    for name, method, kwargs in check_list(mode):
        label = f"{name} ({method}" + "".join(f", {k}={v}" for k, v in kwargs.items()) + ")"
        folder = workdir / f"{name}-{method}-{len(rows)}"
        try:
            r = check_module(name).run(method, folder, **kwargs)
            quantities = r.details.get("quantities")
            if quantities:  # one row per quantity (sedimentation)
                rows += [
                    Row(
                        "verification",
                        f"{label}: {q['name']}",
                        q["measured"],
                        q["expected"],
                        q["rel_error"],
                        q["tolerance"],
                        bool(q["passed"]),
                        r.details.get("construction", ""),
                    )
                    for q in quantities
                ]
                continue
            rows.append(
                Row(
                    "verification",
                    label,
                    r.measured,
                    r.expected,
                    r.rel_error,
                    r.tolerance,
                    bool(r.passed),
                    r.unit,
                )
            )
        except Exception as exc:  # a check that cannot run is a failed check, not a crash
            rows.append(
                Row(
                    "verification",
                    label,
                    None,
                    None,
                    None,
                    None,
                    False,
                    f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}",
                )
            )
    return rows


# ------------------------------------------------------------------ paper reproduction


def paper_rows(mode: str, out_dir: Path, quiet: bool, watchdog: float, seeds: int = 1) -> list[Row]:
    rows = []
    tolerance = paper.SETTLING_TOLERANCE
    for re, speed in paper.SETTLING_SPEED.items():
        ours = paper.settling_speed(paper_case(re).parameters)
        rel = abs(ours - speed) / speed
        rows.append(
            Row(
                "paper",
                f"hindered settling speed at C = {paper.SETTLING_CONCENTRATION:g}, Re {re:g} [m/s]",
                ours,
                speed,
                rel,
                tolerance,
                rel <= tolerance,
                "the closure both solvers use; the settling checks measure it",
            )
        )
    setup = PAPER_RUN[mode]
    base = paper_case(1000)
    base.set("endTime", setup["end_time"])
    base.set("writeInterval", setup["end_time"] / 4)
    base.set("cellsX", setup["cells"][0])
    base.set("cellsY", setup["cells"][1])
    base.name = "paper"
    reynolds = sorted(paper.REYNOLDS)
    outcomes = run_reynolds(base, reynolds, out_dir, quiet, watchdog, seeds)
    diffs = {re: final_difference(o.run_dir) for re, o in outcomes.items()}
    rows += ensemble_rows(outcomes, diffs, seeds)
    case_ii = paper.CASE_II
    t_end = setup["end_time"]
    at = f"at {t_end:g} s" + (
        ""
        if np.isclose(t_end, case_ii["time"])
        else f" (quick: the paper's values are at {case_ii['time']:g} s)"
    )
    measured = diffs.get(case_ii["reynolds"], {})
    labels = {key: METHODS[key].label for key in KEYS}
    for metric in ("top_front", "bottom_front"):
        for label in labels.values():
            value = measured.get(f"{metric} ({label})")
            expected = case_ii[metric]
            rows.append(
                Row(
                    "paper",
                    f"case II {metric.replace('_', ' ')} {at}, {label} [m]",
                    value,
                    expected,
                    None if value is None else abs(value - expected) / expected,
                    None,
                    None,
                    "reading 1 of the paper's sentence; reported, not enforced",
                )
            )
    spread = {
        key: (
            measured.get(f"bottom_front ({label})", np.nan)
            - measured.get(f"top_front ({label})", np.nan)
        )
        for key, label in labels.items()
    }
    for key, label in labels.items():
        expected = case_ii["front_spread"][key]
        value = spread[key]
        rows.append(
            Row(
                "paper",
                f"case II bottom - top front {at}, {label} [m]",
                None if np.isnan(value) else value,
                expected,
                None if np.isnan(value) else abs(value - expected) / expected,
                None,
                None,
                "reading 2 of the paper's sentence; reported, not enforced",
            )
        )
    c, m = CONCENTRATION.key, MPPIC.key
    rows.append(
        Row(
            "paper",
            "case II: gravity convection stronger in the concentration "
            "method (front spread larger)",
            spread[c] - spread[m],
            "> 0",
            None,
            None,
            bool(spread[c] > spread[m]),
            "the paper's qualitative statement",
        )
    )
    d = [diffs.get(re, {}).get(DIFFERENCE_METRIC, np.nan) for re in reynolds]
    raw = [diffs.get(re, {}).get("mean_abs_difference", np.nan) for re in reynolds]
    rows.append(
        Row(
            "paper",
            "method difference ordered " + " < ".join(f"Re {re:g}" for re in reynolds),
            None,
            "increasing",
            None,
            None,
            bool(np.all(np.diff(d) > 0)),
            "smoothed mean |C - alpha_p| "
            + ", ".join(f"Re {re:g}: {v:.4g}" for re, v in zip(reynolds, d, strict=True))
            + "; raw "
            + ", ".join(f"{v:.4g}" for v in raw),
        )
    )
    return rows


def ensemble_rows(
    outcomes: dict[float, Any], diffs: dict[float, dict[str, Any]], seeds: int
) -> list[Row]:
    """The paper runs' MP-PIC ensembles: each Re's bank height and method difference with
    its 95 % half-width (reported), and one check that the seeds give distinct samples
    (a zero spread means every member ran the same random numbers)."""
    if seeds < 2:
        return []
    rows = []
    spreads = []
    label = MPPIC.label
    for re, outcome in outcomes.items():
        final = pd.read_csv(Path(outcome.run_dir) / "results" / "metrics.csv")
        final = final[final.label == label]
        last = final[final.time == final.time.max()].iloc[0] if len(final) else None
        for metric, source in (
            ("bank_height_mean", last),
            (DIFFERENCE_METRIC, diffs.get(re, {})),
        ):
            mean = None if source is None else source.get(metric)
            half = None if source is None else source.get(f"{metric}{CI}")
            if half is not None and np.isfinite(half):
                spreads.append(half)
            rows.append(
                Row(
                    "ensemble",
                    f"Re {re:g}, {metric.replace('_', ' ')} ({label} {seeds} seeds)",
                    mean,
                    None,
                    None,
                    None,
                    None,
                    "" if half is None else f"95 % CI +- {fmt(half)}",
                )
            )
    rows.append(
        Row(
            "ensemble",
            f"the {seeds} seeds give distinct samples (some 95 % half-width > 0)",
            max(spreads) if spreads else None,
            "> 0",
            None,
            None,
            bool(spreads) and max(spreads) > 0,
            "",
        )
    )
    return rows


def mppic_grid_rows(mode: str, out_dir: Path, quiet: bool, watchdog: float) -> list[Row]:
    """The MP-PIC grid study with refined parcels (GCI targets in full mode) and, beside it,
    with fixed parcels per cell (reported)."""
    base = paper_case(1000)
    base.name = "mppic-grid"
    rows = []
    for exponent, folder in ((PARCEL_EXPONENT, "refined-parcels"), (0.0, "fixed-parcels")):
        study = grid_study(
            base,
            MPPIC_GRIDS[mode],
            END_TIME[mode],
            out_dir / folder,
            quiet,
            watchdog,
            parcel_exponent=exponent,
            methods=(MPPIC.key,),
        )
        for g in study:
            target = MPPIC_GCI_TARGET.get(g["metric"]) if exponent else None
            gci_fine = g.get("gci_fine")
            enforced = target is not None and mode == "full"
            rows.append(
                Row(
                    "mppic-grid",
                    f"{g['metric']}: GCI, parcels per cell x refinement^{exponent:g}",
                    gci_fine,
                    None,
                    None,
                    target,
                    (gci_fine is not None and gci_fine <= target) if enforced else None,
                    f"values {', '.join(fmt(x) for x in g.get('values', []))}; observed p "
                    f"{fmt(g.get('observed_order'))}{'' if enforced else '; reported'}"
                    + (f"; {g['note']}" if g.get("note") else ""),
                )
            )
    return rows


def time_step_rows(mode: str, out_dir: Path, quiet: bool, watchdog: float) -> list[Row]:
    """Both methods at the paper's deltaT, deltaT/2 and deltaT/4: observed order and GCI of
    each key metric (reported)."""
    base = paper_case(1000)
    base.name = "time-step"
    base.set("cellsX", TIME_STEP_GRID[mode][0])
    base.set("cellsY", TIME_STEP_GRID[mode][1])
    return [
        Row(
            "time-step",
            f"{g['method']} {g['metric']}: GCI over deltaT, /2, /4",
            g.get("gci_fine"),
            None,
            None,
            None,
            None,
            f"values {', '.join(fmt(x) for x in g.get('values', []))}; observed p "
            f"{fmt(g.get('observed_order'))}" + (f"; {g['note']}" if g.get("note") else ""),
        )
        for g in time_step_study(base, END_TIME[mode], out_dir, quiet, watchdog)
    ]


# ------------------------------------------------------------------ laboratory

#: The laboratory case: the Chun et al. (2020) slot; --quick runs it shortened and coarse.
LAB_CASE = "chun2020-slot"
LAB_RUN: dict[str, dict[str, Any]] = {
    "full": {},
    # quick: to the experiment's first measured time (10 s) with half the parcels (2.5, 5
    # and 10 parcels per cell agree within 3 % on this slot)
    "quick": {"cells": (60, 15), "end_time": 10.0, "write_interval": 2.5, "parcelsPerCell": 2.5},
}
#: The injected proppant of each port against its schedule's (MP-PIC: within half a
#: parcel, which is far below this at the case's parcel counts).
LAB_MASS_TOLERANCE = 1e-3


def laboratory_rows(mode: str, out_dir: Path, quiet: bool, watchdog: float) -> list[Row]:
    """The laboratory case, both methods: each port's injected proppant against its
    schedule (checked), and each measured point of the experiment beside ours (reported:
    the experiment states no uncertainty, and no closure constant is fitted to it)."""
    from ..case.case import load_case
    from ..case.schedule import injected_volume
    from ..experiments import comparison_rows
    from ..results.fields import read_balance
    from ..run import pipeline

    case = load_case(LAB_CASE)
    setup = LAB_RUN[mode]
    if setup:
        case.set("cellsX", setup["cells"][0])
        case.set("cellsY", setup["cells"][1])
        case.set("endTime", setup["end_time"])
        case.set("writeInterval", setup["write_interval"])
        case.set("parcelsPerCell", setup["parcelsPerCell"])
    outcome = pipeline.run_batch({"laboratory": case}, out_dir, quiet, watchdog)["laboratory"]
    rows: list[Row] = []
    end = case.value("endTime")
    for summary in outcome.summaries:
        method = summary.method
        if not summary.ok:
            message = "; ".join(r.message for r in summary.results if r.message)
            rows.append(
                Row("laboratory", f"{method.label}: run", None, None, None, None, False, message)
            )
            continue
        case_dir = outcome.run_dir / method.key
        expected = sum(injected_volume(case, p, end) for p in case.ports if p.inlet)
        balance = read_balance(case_dir)
        injected = float(balance[method.balance.injected].iloc[-1])
        if method.balance.unit == "kg":
            injected /= case.value("rhoParticle")
        rel = abs(injected - expected) / expected
        rows.append(
            Row(
                "laboratory",
                f"{method.label}: proppant injected by {end:g} s [m3]",
                injected,
                expected,
                rel,
                LAB_MASS_TOLERANCE,
                rel <= LAB_MASS_TOLERANCE,
                "the ports' schedules integrated",
            )
        )
    metrics_csv = outcome.run_dir / "results" / "metrics.csv"
    if metrics_csv.is_file():
        table = pd.read_csv(metrics_csv)
        labels = [str(x) for x in table["label"].unique()]
        for r in comparison_rows(case.experiment, table, labels):
            for label, ours in r["ours"].items():
                if ours is None:
                    continue
                rows.append(
                    Row(
                        "laboratory",
                        f"{r['metric']} at {r['time']:g} s, {label}",
                        ours,
                        r["measured"],
                        abs(ours - r["measured"]) / r["measured"],
                        None,
                        None,
                        "Chun et al. (2020) measured; reported, not enforced",
                    )
                )
    return rows


# ------------------------------------------------------------------ report


def paper_thumbnails(out_dir: Path) -> list[Block]:
    """The paper runs' thumbnails (paper_rows runs them into out_dir/paper/re-N/), each
    linked to its run's report; none when the paper runs did not start."""
    runs = out_dir / "paper"
    if not runs.is_dir():
        return []
    named = {f"Re {re:g}": runs / folder_name(re) for re in sorted(paper.REYNOLDS)}
    return [gallery(named, out_dir)]


def write(v: Validation, out_dir: Path) -> Path:
    (out_dir / "validation.json").write_text(json.dumps(v.to_json(), indent=2, default=float))

    def mark(r: Row) -> str:
        return "report" if r.passed is None else ("PASS" if r.passed else "FAIL")

    secs = []
    for section, title in (
        ("verification", "Verification checks"),
        ("paper", "Paper reproduction (Zeng & Li 2020)"),
        ("ensemble", "MP-PIC ensembles of the paper runs"),
        ("mppic-grid", "MP-PIC grid convergence: parcels refined with the cells, and fixed"),
        ("time-step", "Time-step convergence (both methods)"),
        ("laboratory", "Laboratory experiment: the Chun et al. (2020) slot"),
    ):
        rows = [r for r in v.rows if r.section == section]
        secs.append(
            Section(
                title,
                [
                    Table(
                        [
                            "result",
                            "check",
                            "measured",
                            "expected",
                            "rel. error",
                            "tolerance",
                            "note",
                        ],
                        [
                            [
                                mark(r),
                                r.name,
                                fmt(r.measured),
                                fmt(r.expected),
                                fmt(r.rel_error),
                                fmt(r.tolerance),
                                r.note,
                            ]
                            for r in rows
                        ],
                    )
                ],
            )
        )
        if section == "paper":
            secs[-1].blocks += paper_thumbnails(out_dir)
    grid_rows = [
        [
            g["method"],
            g["metric"],
            ", ".join(fmt(x) for x in g.get("values", [])),
            fmt(g.get("observed_order")),
            fmt(g.get("order_used")),
            fmt(g.get("safety_factor")),
            fmt(g.get("gci_fine")),
            g.get("note", ""),
        ]
        for g in v.grid
    ]
    secs.append(
        Section(
            "Grid convergence",
            [
                Text(
                    "Three grids refined by a constant ratio (fine, medium, coarse), values at the "
                    "end time. GCI (Roache): Fs |f2 - f1| / |f1| / (r^p - 1), Fs = 1.25 with the "
                    "observed order p when it is credible, otherwise the formal order with Fs = 3."
                ),
                Table(
                    [
                        "method",
                        "metric",
                        "values (fine, medium, coarse)",
                        "observed p",
                        "p used",
                        "Fs",
                        "GCI (fine)",
                        "note",
                    ],
                    grid_rows,
                ),
            ],
        )
    )
    status = "PASSED" if v.passed else f"FAILED ({len(v.failures)} checks)"
    return write_page(
        out_dir,
        f"Validation ({v.mode}): {status}",
        secs,
        f"Runtime {v.runtime_s:.0f} s; created {time.strftime('%Y-%m-%dT%H:%M:%S')}.",
    )


def validate(
    out_dir: Path,
    quick: bool = False,
    quiet: bool = True,
    watchdog: float = 300.0,
    seeds: int | None = None,
) -> tuple[Validation, Path]:
    mode = "quick" if quick else "full"
    seeds = SEEDS[mode] if seeds is None else seeds
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    v = Validation(mode)
    v.rows += run_checks(mode, out_dir / "checks")
    base = paper_case(1000)
    base.name = "grid"
    try:
        v.grid = grid_study(
            base, GRIDS[mode], END_TIME[mode], out_dir / "grid-study", quiet, watchdog
        )
    except HarnessError as exc:
        v.rows.append(Row("grid", "grid study", None, None, None, None, False, str(exc)))
    try:
        v.rows += mppic_grid_rows(mode, out_dir / "mppic-grid-study", quiet, watchdog)
    except HarnessError as exc:
        v.rows.append(
            Row("mppic-grid", "MP-PIC grid study", None, None, None, None, False, str(exc))
        )
    try:
        v.rows += time_step_rows(mode, out_dir / "time-step-study", quiet, watchdog)
    except HarnessError as exc:
        v.rows.append(Row("time-step", "time-step study", None, None, None, None, False, str(exc)))
    try:
        v.rows += laboratory_rows(mode, out_dir / "laboratory", quiet, watchdog)
    except HarnessError as exc:
        v.rows.append(Row("laboratory", "laboratory case", None, None, None, None, False, str(exc)))
    try:
        v.rows += paper_rows(mode, out_dir / "paper", quiet, watchdog, seeds)
    except HarnessError as exc:
        v.rows.append(Row("paper", "paper runs", None, None, None, None, False, str(exc)))
    except Exception:
        v.rows.append(
            Row(
                "paper",
                "paper runs",
                None,
                None,
                None,
                None,
                False,
                traceback.format_exc().splitlines()[-1],
            )
        )
    v.runtime_s = time.monotonic() - start
    return v, write(v, out_dir)
