"""`harness validate`: every verification check for both methods, a grid-convergence study
of the key metrics (observed order and Roache's GCI), and the paper-reproduction table.
Writes validation.json, index.html and report.md; a check that misses its tolerance makes the
command exit non-zero.

`--quick` runs the same sections on coarse grids and short times (inside `make test`).
"""

from __future__ import annotations

import copy
import json
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from . import gci, pipeline, sweep
from .closures import Closures
from .compare import PAPER_CASE_II, PAPER_SETTLING
from .config import Case, paper_case
from .errors import HarnessError

#: Refinement ratio 1.5 on square cells (nx = 4 ny, as the paper's 100 x 25).
GRIDS = {"full": [(180, 45), (120, 30), (80, 20)], "quick": [(72, 18), (48, 12), (32, 8)]}
END_TIME = {"full": 4.0, "quick": 1.0}
#: Paper runs for the reproduction table (Re 10, 100, 1000).
PAPER_RUN = {"full": {"end_time": 4.0, "cells": (100, 25)},
             "quick": {"end_time": 2.0, "cells": (100, 25)}}
GRID_METRICS = ("top_front", "bottom_front", "bank_height_mean", "bank_area", "inventory")
#: Formal orders for Roache's fallback: TVD (vanLeer) concentration transport is second
#: order on smooth data; MP-PIC's cell averaging of parcels, and so the method difference,
#: is first order.
FORMAL_ORDER = {"concentration": 2.0, "mppic": 1.0, "difference": 1.0}
#: The paper's hindered settling speeds are quoted to 3 digits from an unstated solver: 3 %.
PAPER_SETTLING_TOLERANCE = 0.03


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
    grid: list[dict] = field(default_factory=list)
    runtime_s: float = 0.0

    @property
    def passed(self) -> bool:
        return all(r.passed is not False for r in self.rows)

    @property
    def failures(self) -> list[Row]:
        return [r for r in self.rows if r.passed is False]

    def to_json(self) -> dict:
        return {"mode": self.mode, "passed": self.passed, "runtime_s": self.runtime_s,
                "checks": [r.__dict__ for r in self.rows], "grid_study": self.grid}


# ------------------------------------------------------------------ verification checks


def check_list(mode: str) -> list[tuple[str, str, dict]]:
    quick = mode == "quick"
    checks = [("hele-shaw", "concentration", {"viscosity": 1e-3}),
              ("hele-shaw", "mppic", {"viscosity": 1e-3}),
              ("rest", "concentration", {})]
    for mu in ((1e-2,) if quick else (1e-3, 1e-2, 1e-1)):
        checks += [("settling", "concentration", {"viscosity": mu}),
                   ("settling", "mppic", {"viscosity": mu})]
    checks += [("mass", "concentration", {"end_time": 1.0} if quick else {}),
               ("mass", "mppic", {"end_time": 1.0, "cells": (50, 13)} if quick else {})]
    if not quick:
        checks.append(("gravity-current", "concentration", {}))
    checks.append(("advection", "concentration", {"scheme": "WENO5"}))
    return checks


def run_checks(mode: str, workdir: Path) -> list[Row]:
    from .verify import check_module

    rows = []
    for name, method, kwargs in check_list(mode):
        label = f"{name} ({method}" + "".join(f", {k}={v}" for k, v in kwargs.items()) + ")"
        folder = workdir / f"{name}-{method}-{len(rows)}"
        try:
            r = check_module(name).run(method, folder, **kwargs)
            rows.append(Row("verification", label, r.measured, r.expected, r.rel_error,
                            r.tolerance, bool(r.passed), r.unit))
        except Exception as exc:  # a check that cannot run is a failed check, not a crash
            rows.append(Row("verification", label, None, None, None, None, False,
                            f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"))
    return rows


# ------------------------------------------------------------------ grid convergence


def grid_study(base: Case, grids: list[tuple[int, int]], end_time: float, out_dir: Path,
               quiet: bool = True, watchdog: float = 300.0) -> list[dict]:
    """Both methods on three grids (fine first); observed order and GCI of each key metric
    at the end time, and of the method difference."""
    if len(grids) != 3:
        raise HarnessError("a grid study needs three grids")
    ratios = [grids[i][1] / grids[i + 1][1] for i in range(2)]
    if not np.isclose(ratios[0], ratios[1], rtol=1e-6) or ratios[0] < 1.3:
        raise HarnessError(f"grids must be refined by one constant ratio >= 1.3, got {ratios}")
    r = ratios[0]
    cases = {}
    for nx, ny in grids:
        case = copy.deepcopy(base)
        for name, value in (("cellsX", nx), ("cellsY", ny), ("endTime", end_time),
                            ("writeInterval", end_time)):
            case.set(name, value)
        cases[f"grid-{nx}x{ny}"] = case
    pipeline.run_batch(cases, out_dir, quiet, watchdog)
    finals = []
    for nx, ny in grids:
        folder = Path(out_dir) / f"grid-{nx}x{ny}"
        final = {f"{m}:{k}": float("nan") for m in ("concentration", "mppic")
                 for k in GRID_METRICS}
        table = folder / "results" / "metrics.csv"
        metrics = pd.read_csv(table) if table.is_file() else pd.DataFrame(columns=["label"])
        for label, g in metrics.groupby("label"):
            method = "concentration" if label == "concentration" else "mppic"
            last = g[g.time == g.time.max()].iloc[0]
            final.update({f"{method}:{k}": float(last[k]) for k in GRID_METRICS})
        diff = sweep.final_difference(folder)
        final[f"difference:{sweep.DIFFERENCE_METRIC}"] = diff.get(sweep.DIFFERENCE_METRIC,
                                                                 float("nan"))
        finals.append(final)
    studies = []
    for key in finals[0]:
        values = [f[key] for f in finals]
        method, metric = key.split(":")
        entry = {"method": method, "metric": metric, "grids": [f"{nx}x{ny}" for nx, ny in grids]}
        if any(np.isnan(values)):
            entry.update({"values": values, "note": "a run failed"})
        else:
            entry.update(gci.grid_convergence(*values, r, FORMAL_ORDER[method]).to_json())
        studies.append(entry)
    return studies


# ------------------------------------------------------------------ paper reproduction


def paper_rows(mode: str, out_dir: Path, quiet: bool, watchdog: float) -> list[Row]:
    rows = []
    for re, speed in PAPER_SETTLING.items():
        ours = Closures.from_dictionary(paper_case(re).parameters).hindered_slip(0.2)
        rel = abs(ours - speed) / speed
        rows.append(Row("paper", f"hindered settling speed at C = 0.2, Re {re:g} [m/s]", ours,
                        speed, rel, PAPER_SETTLING_TOLERANCE, rel <= PAPER_SETTLING_TOLERANCE,
                        "the closure both solvers use; the settling checks measure it"))
    setup = PAPER_RUN[mode]
    base = paper_case(1000)
    base.set("endTime", setup["end_time"])
    base.set("writeInterval", setup["end_time"] / 4)
    base.set("cellsX", setup["cells"][0])
    base.set("cellsY", setup["cells"][1])
    base.name = "paper"
    outcomes = sweep.run_reynolds(base, [10.0, 100.0, 1000.0], out_dir, quiet, watchdog)
    diffs = {re: sweep.final_difference(o.run_dir) for re, o in outcomes.items()}
    t_end = setup["end_time"]
    at = f"at {t_end:g} s" + ("" if np.isclose(t_end, PAPER_CASE_II["time"]) else
                              f" (quick: the paper's values are at {PAPER_CASE_II['time']:g} s)")
    case_ii = diffs.get(100.0, {})
    for key in ("top_front", "bottom_front"):
        for label in ("concentration", "MP-PIC"):
            value = case_ii.get(f"{key} ({label})")
            expected = PAPER_CASE_II[key]
            rows.append(Row("paper", f"case II {key.replace('_', ' ')} {at}, {label} [m]",
                            value, expected,
                            None if value is None else abs(value - expected) / expected, None,
                            None, "reading 1 of the paper's sentence; reported, not enforced"))
    spread = {label: (case_ii.get(f"bottom_front ({label})", np.nan)
                      - case_ii.get(f"top_front ({label})", np.nan))
              for label in ("concentration", "MP-PIC")}
    for label, method in (("concentration", "concentration"), ("MP-PIC", "mppic")):
        expected = PAPER_CASE_II["front_spread"][method]
        value = spread[label]
        rows.append(Row("paper", f"case II bottom - top front {at}, {label} [m]",
                        None if np.isnan(value) else value, expected,
                        None if np.isnan(value) else abs(value - expected) / expected, None,
                        None, "reading 2 of the paper's sentence; reported, not enforced"))
    stronger = bool(spread["concentration"] > spread["MP-PIC"])
    rows.append(Row("paper", "case II: gravity convection stronger in the concentration "
                    "method (front spread larger)", spread["concentration"] - spread["MP-PIC"],
                    "> 0", None, None, stronger, "the paper's qualitative statement"))
    res = (10.0, 100.0, 1000.0)
    d = [diffs.get(re, {}).get(sweep.DIFFERENCE_METRIC, np.nan) for re in res]
    raw = [diffs.get(re, {}).get("mean_abs_difference", np.nan) for re in res]
    rows.append(Row("paper", "method difference ordered Re 10 < Re 100 < Re 1000",
                    None, "increasing", None, None, bool(d[0] < d[1] < d[2]),
                    "smoothed mean |C - alpha_p| " + ", ".join(
                        f"Re {re:g}: {v:.4g}" for re, v in zip(res, d))
                    + "; raw " + ", ".join(f"{v:.4g}" for v in raw)))
    return rows


# ------------------------------------------------------------------ report


def write(v: Validation, out_dir: Path) -> Path:
    from .report import Section, Table, fmt, write_page

    (out_dir / "validation.json").write_text(json.dumps(v.to_json(), indent=2, default=float))

    def mark(r: Row) -> str:
        return "report" if r.passed is None else ("PASS" if r.passed else "FAIL")

    secs = []
    for section, title in (("verification", "Verification checks"),
                           ("paper", "Paper reproduction (Zeng & Li 2020)")):
        rows = [r for r in v.rows if r.section == section]
        secs.append(Section(title, [("table", Table(
            ["result", "check", "measured", "expected", "rel. error", "tolerance", "note"],
            [[mark(r), r.name, fmt(r.measured), fmt(r.expected), fmt(r.rel_error),
              fmt(r.tolerance), r.note] for r in rows]))]))
    grid_rows = [[g["method"], g["metric"], ", ".join(fmt(x) for x in g.get("values", [])),
                  fmt(g.get("observed_order")), fmt(g.get("order_used")),
                  fmt(g.get("safety_factor")), fmt(g.get("gci_fine")), g.get("note", "")]
                 for g in v.grid]
    secs.append(Section("Grid convergence", [
        ("text", "Three grids refined by a constant ratio (fine, medium, coarse), values at the "
                 "end time. GCI (Roache): Fs |f2 - f1| / |f1| / (r^p - 1), Fs = 1.25 with the "
                 "observed order p when it is credible, otherwise the formal order with "
                 "Fs = 3."),
        ("table", Table(["method", "metric", "values (fine, medium, coarse)", "observed p",
                         "p used", "Fs", "GCI (fine)", "note"], grid_rows))]))
    status = "PASSED" if v.passed else f"FAILED ({len(v.failures)} checks)"
    return write_page(out_dir, f"Validation ({v.mode}): {status}", secs,
                      f"Runtime {v.runtime_s:.0f} s; created {time.strftime('%Y-%m-%dT%H:%M:%S')}.")


def validate(out_dir: Path, quick: bool = False, quiet: bool = True,
             watchdog: float = 300.0) -> tuple[Validation, Path]:
    mode = "quick" if quick else "full"
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    v = Validation(mode)
    v.rows += run_checks(mode, out_dir / "checks")
    base = paper_case(1000)
    base.name = "grid"
    try:
        v.grid = grid_study(base, GRIDS[mode], END_TIME[mode], out_dir / "grid-study", quiet,
                            watchdog)
    except HarnessError as exc:
        v.rows.append(Row("grid", "grid study", None, None, None, None, False, str(exc)))
    try:
        v.rows += paper_rows(mode, out_dir / "paper", quiet, watchdog)
    except HarnessError as exc:
        v.rows.append(Row("paper", "paper runs", None, None, None, None, False, str(exc)))
    except Exception:
        v.rows.append(Row("paper", "paper runs", None, None, None, None, False,
                          traceback.format_exc().splitlines()[-1]))
    v.runtime_s = time.monotonic() - start
    return v, write(v, out_dir)
