"""Batch sedimentation to a packed bed: a closed column of uniform suspension C0 settles
onto its bottom. Kynch's theory (checks/kynch.py) gives three numbers, each measured from the
column's fraction profile (averaged across the column) at the written times:

- interface_speed: the clear-fluid interface falls at (1 - C0) v(C0); measured without
  locating the interface: the clear-layer thickness above a fixed level y_b in the uniform
  suspension, delta(t) = integral from y_b to H of (1 - C/C0) dy, grows at exactly the
  interface speed (whatever the interface's shape: MP-PIC's top cell empties parcel by
  parcel, so a level crossing there jumps by a cell at a time). y_b is midway between the
  two fronts at the window's end; delta is fitted by a straight line over the window (the
  first half of the time before the interface meets the sediment);
- bed_rise_speed: the top of the sediment rises at Kynch's front speed (one shock C0 ->
  Ccp, F(C0)/(Ccp - C0), or a shock to C1 followed by a rarefaction to Ccp: the check says
  which construction applies); measured as the level where the profile, scanned from the
  bottom, first falls to (C0 + C1)/2, over the same window (the concentration method on a
  fine column, CELLS_Y: at 10 cP and C0 = 0.3 the flux lies within 0.5 % of the shock's
  chord, the shock is nearly a contact, and the scheme's smearing of it slows the measured
  rise by 3 % on 100 cells, 2 % on 400);
- final_bed_height: C0 H / Ccp once every particle is packed; measured as the level where
  the profile, scanned from the bottom, first falls below Ccp/2, at the end of the run
  (1.6 times the meeting time, when the rarefaction's tail has packed too).

`measured`/`expected` of the JSON are the interface speed; `quantities` lists all three.
Tolerances: 3 % each (5 % for the MP-PIC bed-rise speed: its front is the noisiest).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ...case.methods import method as method_record
from ...closures import Closures
from ...errors import HarnessError
from ...results.fields import read_field, read_grid, time_names
from ..kynch import sedimentation
from .core import CheckResult, run_check_case
from .settling import MIN_DURATION, column_case, min_height

TOLERANCE = {"interface_speed": 0.03, "bed_rise_speed": 0.03, "final_bed_height": 0.03}
MPPIC_BED_RISE_TOLERANCE = 0.05
#: The run lasts this many meeting times: the tail of the rarefaction packs after it.
SETTLE_FACTOR = 1.6
#: The fronts are fitted from this fraction of the meeting time ...
WINDOW = (0.1, 0.5)
#: Cells up the column (the concentration method's 1D column costs seconds even fine).
CELLS_Y = {"concentration": 400, "mppic": 40}


def crossing(y: np.ndarray, profile: np.ndarray, level: float, from_top: bool) -> float:
    """The height where the profile first reaches (from the top) or falls to (from the
    bottom) level, linear between cell centres; NaN if it never does."""
    order = range(len(y) - 1, 0, -1) if from_top else range(len(y) - 1)
    for k in order:
        j = k - 1 if from_top else k + 1
        a, b = profile[k] - level, profile[j] - level
        if (from_top and a < 0 <= b) or (not from_top and a > 0 >= b):
            return float(y[k] + (y[j] - y[k]) * a / (a - b))
    return float("nan")


def fit_speed(times: list[float], levels: list[float]) -> float:
    t, h = np.asarray(times), np.asarray(levels)
    ok = np.isfinite(h)
    if ok.sum() < 3:
        raise HarnessError(
            "sedimentation check: a front was found at fewer than three "
            "written times in the window; the run is too short or too coarse"
        )
    return float(np.polyfit(t[ok], h[ok], 1)[0])


def run(
    method: str,
    workdir: Path,
    viscosity: float = 1e-3,
    diameter: float = 6e-4,
    concentration: float = 0.2,
) -> CheckResult:
    cells = CELLS_Y[method]
    probe = column_case(
        "sedimentation", method, viscosity, diameter, concentration, 1.0, 1.0, cells=cells
    )
    closures = Closures.from_dictionary(probe.parameters)
    fronts = sedimentation(closures, concentration)
    speed = fronts.interface_speed + fronts.bed_rise_speed
    height = max(MIN_DURATION * speed, min_height(method, diameter))
    meeting = fronts.meeting_time(height)
    duration = SETTLE_FACTOR * meeting
    case = column_case(
        "sedimentation", method, viscosity, diameter, concentration, height, duration, cells=cells
    )
    case_dir = run_check_case(case, method, workdir)

    grid = read_grid(case_dir)
    field = method_record(method).fraction_field
    # the fixed level of the clear-layer integral: midway between the fronts at the window's end
    t_end = WINDOW[1] * meeting
    level = 0.5 * (height - fronts.interface_speed * t_end + fronts.bed_rise_speed * t_end)
    above = grid.y >= level
    times, clear, beds = [], [], []
    final: np.ndarray | None = None
    for name in time_names(case_dir)[1:]:
        profile = read_field(case_dir, name, field, grid).mean(axis=1)
        final = profile
        t = float(name)
        if WINDOW[0] * meeting <= t <= WINDOW[1] * meeting:
            times.append(t)
            clear.append(float(np.sum(1 - profile[above] / concentration) * grid.dy))
            beds.append(
                crossing(
                    grid.y,
                    profile,
                    (concentration + fronts.front_concentration) / 2,
                    from_top=False,
                )
            )
    if final is None:
        raise HarnessError(f"sedimentation check: no field written in {case_dir}")
    measured = {
        "interface_speed": fit_speed(times, clear),
        "bed_rise_speed": fit_speed(times, beds),
        "final_bed_height": crossing(grid.y, final, closures.close_packing / 2, from_top=False),
    }
    expected = {
        "interface_speed": fronts.interface_speed,
        "bed_rise_speed": fronts.bed_rise_speed,
        "final_bed_height": fronts.final_bed_height(height),
    }
    tolerance = dict(TOLERANCE)
    if method == "mppic":
        tolerance["bed_rise_speed"] = MPPIC_BED_RISE_TOLERANCE
    quantities: list[dict[str, Any]] = []
    for name, value in measured.items():
        rel = abs(value - expected[name]) / expected[name] if np.isfinite(value) else np.inf
        quantities.append(
            {
                "name": name,
                "measured": value,
                "expected": expected[name],
                "rel_error": rel,
                "tolerance": tolerance[name],
                "passed": bool(rel <= tolerance[name]),
            }
        )
    result = CheckResult.relative(
        "sedimentation",
        method,
        measured["interface_speed"],
        expected["interface_speed"],
        tolerance["interface_speed"],
        "m/s",
        case_dir=str(case_dir),
        details={
            "quantities": quantities,
            "construction": fronts.construction,
            "front_concentration": fronts.front_concentration,
            "box_height": height,
            "meeting_time": meeting,
            "duration": duration,
            "viscosity": viscosity,
            "diameter": diameter,
            "concentration": concentration,
        },
    )
    result.passed = all(q["passed"] for q in quantities)
    return result
