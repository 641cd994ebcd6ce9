"""What sweeps and validation share: the method difference they follow, runs of one case at
several Reynolds numbers, and grid-convergence studies (observed order, Roache's GCI)."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..case.case import Case
from ..case.methods import KEYS, METHODS, by_label
from ..errors import HarnessError
from ..run import pipeline
from . import gci

#: The method difference followed against Re and in grid studies: mean |C - alpha_p| of
#: the 3 x 3-averaged fields over the slot at the end time (metrics.DEFINITIONS; the raw
#: mean is reported beside it).
DIFFERENCE_METRIC = "smoothed_mean_abs_difference"
#: A difference of 10 % of the paper's inlet concentration (0.2) counts as "the methods differ".
DIFFERENCE_THRESHOLD = 0.02
#: The cell averaging behind the difference is first order, as MP-PIC's.
DIFFERENCE_FORMAL_ORDER = 1.0
#: Refinement ratio 1.5 on square cells (nx = 4 ny, as the paper's 100 x 25).
GRIDS = {"full": [(180, 45), (120, 30), (80, 20)], "quick": [(72, 18), (48, 12), (32, 8)]}
GRID_METRICS = (
    "top_front",
    "bottom_front",
    "bank_height_mean",
    "bank_height_max",
    "bank_height_equivalent_mean",
    "bank_area",
    "inventory",
)


def folder_name(re: float) -> str:
    return f"re-{re:g}"


def run_reynolds(
    base: Case,
    reynolds: list[float],
    out_dir: Path,
    quiet: bool = False,
    watchdog: float = 300.0,
    seeds: int = 1,
) -> dict[float, pipeline.RunOutcome]:
    """Both methods at every Re, each into out_dir/re-N/ with its own report; all solvers of
    the batch in one queue with one per core."""
    if not reynolds:
        raise HarnessError("no Reynolds numbers given")
    cases = {}
    for re in reynolds:
        case = copy.deepcopy(base)
        case.set_reynolds(re)
        case.name = f"{base.name}-{folder_name(re)}"
        cases[folder_name(re)] = case
    outcomes = pipeline.run_batch(cases, out_dir, quiet, watchdog, seeds=seeds)
    return {re: outcomes[folder_name(re)] for re in reynolds}


def final_difference(run_dir: Path) -> dict[str, Any]:
    """The method difference at the last common time and, for each method, its fronts, mean
    bank height and suspended area then (keys "<metric> (<method label>)")."""
    results = Path(run_dir) / "results"
    diff_path = results / "difference.csv"
    if not diff_path.is_file():
        return {}
    diff = pd.read_csv(diff_path)
    if diff.empty:
        return {}
    row: dict[str, Any] = {str(k): v for k, v in diff.iloc[-1].to_dict().items()}
    table = pd.read_csv(results / "metrics.csv")
    for label, g in table[np.isclose(table.time, row["time"])].groupby("label"):
        for key in ("top_front", "bottom_front", "bank_height_mean", "suspended_area"):
            row[f"{key} ({label})"] = float(g[key].iloc[0])
    return row


def refinement_study(
    cases: dict[str, Case],
    ratio: float,
    formal_order: dict[str, float],
    out_dir: Path,
    quiet: bool = True,
    watchdog: float = 300.0,
    methods: tuple[str, ...] = KEYS,
    metrics: tuple[str, ...] = GRID_METRICS,
) -> list[dict[str, Any]]:
    """Three cases refined by one ratio (finest first; by folder name), both methods: the
    observed order and Roache's GCI of each metric at the end time, and of the method
    difference. formal_order: Roache's fallback order by method key and "difference"."""
    if len(cases) != 3:
        raise HarnessError("a refinement study needs three cases")
    if ratio < 1.3:
        raise HarnessError(f"a refinement study needs a ratio of at least 1.3, got {ratio:g}")
    # the study reads each member's metrics.csv: a page per member would cost seconds each
    pipeline.run_batch(cases, out_dir, quiet, watchdog, methods=methods, report=False)
    finals = []
    for folder_name_ in cases:
        folder = Path(out_dir) / folder_name_
        final = {f"{m}:{k}": float("nan") for m in methods for k in metrics}
        path = folder / "results" / "metrics.csv"
        table = pd.read_csv(path) if path.is_file() else pd.DataFrame(columns=["label"])
        for label, g in table.groupby("label"):
            method = by_label(str(label))
            if method is None:
                continue
            last = g[g.time == g.time.max()].iloc[0]
            final.update({f"{method.key}:{k}": float(last[k]) for k in metrics})
        if len(methods) == 2:
            diff = final_difference(folder)
            final[f"difference:{DIFFERENCE_METRIC}"] = diff.get(DIFFERENCE_METRIC, float("nan"))
        finals.append(final)
    studies = []
    for key in finals[0]:
        values = [f[key] for f in finals]
        kind, metric = key.split(":")
        entry: dict[str, Any] = {"method": kind, "metric": metric, "grids": list(cases)}
        if any(np.isnan(values)):
            entry.update({"values": values, "note": "a run failed"})
        else:
            entry.update(
                gci.grid_convergence(
                    values[0], values[1], values[2], ratio, formal_order[kind]
                ).to_json()
            )
        studies.append(entry)
    return studies


def spatial_orders() -> dict[str, float]:
    return {
        **{k: m.formal_order for k, m in METHODS.items()},
        "difference": DIFFERENCE_FORMAL_ORDER,
    }


def grid_study(
    base: Case,
    grids: list[tuple[int, int]],
    end_time: float,
    out_dir: Path,
    quiet: bool = True,
    watchdog: float = 300.0,
    parcel_exponent: float = 0.0,
    methods: tuple[str, ...] = KEYS,
) -> list[dict[str, Any]]:
    """Both methods on three grids (fine first); observed order and GCI of each key metric
    at the end time, and of the method difference. With parcel_exponent q the MP-PIC
    parcels per cell grow like (refinement)^q from the coarsest grid: q = 0 keeps them (the
    parcel noise of a cell, 1/sqrt(parcels per cell), then never falls), q = 2 shrinks the
    noise like the cell size h, as fast as the averaging's first-order error."""
    if len(grids) != 3:
        raise HarnessError("a grid study needs three grids")
    ratios = [grids[i][1] / grids[i + 1][1] for i in range(2)]
    if not np.isclose(ratios[0], ratios[1], rtol=1e-6) or ratios[0] < 1.3:
        raise HarnessError(f"grids must be refined by one constant ratio >= 1.3, got {ratios}")
    coarse = grids[-1][1]
    cases = {}
    for nx, ny in grids:
        case = copy.deepcopy(base)
        for name, value in (
            ("cellsX", nx),
            ("cellsY", ny),
            ("endTime", end_time),
            ("writeInterval", end_time),
            ("parcelsPerCell", base.value("parcelsPerCell") * (ny / coarse) ** parcel_exponent),
        ):
            case.set(name, value)
        # the study sets these for both methods: a case file's [method] tables would win
        case.drop_method_overrides(
            ("cellsX", "cellsY", "endTime", "writeInterval", "parcelsPerCell")
        )
        cases[f"grid-{nx}x{ny}"] = case
    return refinement_study(cases, ratios[0], spatial_orders(), out_dir, quiet, watchdog, methods)


#: Time integration: the concentration update is third order (SSPRK43 or RK3), MP-PIC's
#: fluid and parcels first-order implicit Euler.
TIME_ORDER = {"concentration": 3.0, "mppic": 1.0, "difference": 1.0}


def time_step_study(
    base: Case,
    end_time: float,
    out_dir: Path,
    quiet: bool = True,
    watchdog: float = 300.0,
) -> list[dict[str, Any]]:
    """Both methods at deltaT, deltaT/2 and deltaT/4 (smallest first) on the base grid."""
    dt = base.value("deltaT")
    cases = {}
    for k in (4, 2, 1):
        case = copy.deepcopy(base)
        for name, value in (("deltaT", dt / k), ("endTime", end_time), ("writeInterval", end_time)):
            case.set(name, value)
        case.drop_method_overrides(("deltaT", "endTime", "writeInterval"))
        cases[f"dt-{dt / k:g}"] = case
    return refinement_study(cases, 2.0, TIME_ORDER, out_dir, quiet, watchdog)
