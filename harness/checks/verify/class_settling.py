"""Closed column of a uniform suspension of several proppant classes (`verify settling
--classes d1:rho1:c1,d2:rho2:c2`): each class settles at its own hindered slip in the
mixture, the multi-class closure (closures.class_slips: Wen-Yu drag at the total fluid
fraction against the class's buoyant weight in the suspension, "buoyancy": "suspension").

- The slip of each class: in the closed column the slurry is at rest, so class i crosses
  a fixed level inside the still-mixed suspension at W_i = v_i - sum_j C_j v_j; its amount
  above the column's mid-height falls at C_i0 W_i. The slope of that amount over the
  measurement window (while the mixed suspension covers the mid-height: the fastest
  class's clearing front above and the sediment below have not reached it) gives the
  measured W_i, and the slips follow exactly, v_i = W_i + sum_j C_j W_j / (1 - C).
- The mass of each class, start against end (0.1 %).
- The layers: the run goes on until the slowest class has settled; in the bed, the class
  that settles faster in the mixture lies lower (its centre of mass below the other's).

Only the concentration method carries classes so far; MP-PIC's classes are issue 18's
next step.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ...case.proppants import ProppantClass
from ...closures import Closures, class_closures, class_slips, class_velocities
from ...errors import HarnessError
from ...results.fields import read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case

TOLERANCE = {"concentration": 0.02}
MASS_TOLERANCE = {"concentration": 1e-3}
CELLS_Y = 100
MIN_HEIGHT = 0.02  # m
#: The mixed suspension must cover mid-height for at least this long [s].
MIN_WINDOW = 2.0
#: The measurement window, fractions of the time the mixed suspension covers mid-height.
WINDOW = (0.1, 0.8)
#: Sediment growth over the flux into it, so that its estimate errs on the early side.
BED_MARGIN = 2.0
MAX_DELTA_T = 5e-3
#: The run after the window: until the slowest class has crossed the box this many times.
CLEARING = 1.5
#: The column's bed: cells above this fraction of close packing.
BED_FRACTION = 0.9


def _expected(
    closures: Closures, classes: list[ProppantClass], total: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    per_class = [class_closures(closures, k.diameter, k.density) for k in classes]
    c0 = np.array([k.fraction * total for k in classes])
    return c0, class_slips(per_class, c0), class_velocities(per_class, c0)


def column_case(
    method: str, viscosity: float, classes: list[ProppantClass], total: float
) -> tuple[Any, dict[str, Any]]:
    """The column and the times it is measured at."""
    case = base_case("class-settling")
    case.closed = True
    case.set("muFluid", viscosity)
    case.set_classes(classes)
    closures = Closures.from_dictionary(case.parameters)
    c0, _v, w = _expected(closures, classes, total)
    fastest = float(np.max(np.abs(w)))
    slowest = float(np.min(np.abs(w[np.abs(w) > 0]))) if np.any(w) else fastest
    packing = case.value("closePacking")
    bed_rise = BED_MARGIN * float(np.sum(c0 * np.maximum(w, 0))) / max(packing - total, 1e-3)
    # the mixed suspension covers mid-height for H/2 / max(fastest, bed rise)
    height = max(MIN_HEIGHT, 2 * MIN_WINDOW * max(fastest, bed_rise))
    covered = 0.5 * height / max(fastest, bed_rise)
    end = covered + CLEARING * height / slowest
    dy = height / CELLS_Y
    dt = min(0.2 * dy / (1.5 * fastest), MAX_DELTA_T)
    window = (WINDOW[0] * covered, WINDOW[1] * covered)
    for entry, value in (
        ("height", height),
        ("length", height / 5),
        ("cellsX", 2),
        ("cellsY", CELLS_Y),
        ("initialConcentration", total),
        ("inletConcentration", 0.0),
        ("inletVelocity", 0.0),
        ("deltaT", dt),
        ("endTime", end),
        ("writeInterval", (window[1] - window[0]) / 20),
    ):
        case.set(entry, value)
    return case, {"window": window, "box_height": height, "duration": end}


def run(
    method: str, workdir: Path, classes: list[ProppantClass], total: float, viscosity: float = 1e-3
) -> CheckResult:
    if method != "concentration":
        raise HarnessError(
            "verify settling --classes runs the concentration method only: MP-PIC does not "
            "carry proppant classes yet"
        )
    case, times = column_case(method, viscosity, classes, total)
    closures = Closures.from_dictionary(case.parameters)
    c0, v_expected, w_expected = _expected(closures, classes, total)
    case_dir = run_check_case(case, method, workdir)

    grid = read_grid(case_dir)
    upper = grid.y >= grid.height / 2
    names = time_names(case_dir)
    lo, hi = times["window"]
    in_window = [n for n in names if lo <= float(n) <= hi + 1e-9]
    if len(in_window) < 3:
        raise HarnessError(f"class settling: only {len(in_window)} written times in the window")

    def profile(name: str, k: ProppantClass) -> np.ndarray:
        return read_field(case_dir, name, k.field, grid).mean(axis=1)

    slopes = []
    for k in classes:
        amounts = [float(np.sum(profile(n, k)[upper]) * grid.dy) for n in in_window]
        slope = float(np.polyfit([float(n) for n in in_window], amounts, 1)[0])
        slopes.append(-slope / (k.fraction * total))
    w_measured = np.array(slopes)
    v_measured = w_measured + float(c0 @ w_measured) / (1 - total)

    # mass of each class, first against last written time
    first, last = names[0], names[-1]
    mass_errors = []
    for k in classes:
        m0 = float(np.sum(profile(first, k)))
        m1 = float(np.sum(profile(last, k)))
        mass_errors.append(abs(m1 - m0) / m0)
    # the layers of the bed: centre of mass of each class in the bed cells
    packing = case.value("closePacking")
    total_end = sum(profile(last, k) for k in classes)
    bed = total_end >= BED_FRACTION * packing
    centres = []
    for k in classes:
        c = profile(last, k)
        weight = np.where(bed, c, 0.0)
        centres.append(
            float(np.sum(weight * grid.y) / np.sum(weight)) if weight.any() else math.nan
        )
    order = np.argsort(-w_expected)  # fastest first: lowest in the bed
    layered = bool(np.all(np.diff(np.array(centres)[order]) > 0))

    entries = []
    tolerance = TOLERANCE[method]
    for k, c, meas, exp, wm, we, merr, centre in zip(
        classes,
        c0,
        v_measured,
        v_expected,
        w_measured,
        w_expected,
        mass_errors,
        centres,
        strict=True,
    ):
        rel = abs(meas - exp) / abs(exp)
        entries.append(
            {
                "name": k.name,
                "diameter": k.diameter,
                "density": k.density,
                "concentration": float(c),
                "measured": float(meas),
                "expected": float(exp),
                "rel_error": rel,
                "passed": bool(rel <= tolerance and merr <= MASS_TOLERANCE[method]),
                "velocity_in_slurry": float(wm),
                "expected_velocity_in_slurry": float(we),
                "mass_rel_error": merr,
                "bed_centre_height": centre,
            }
        )
    worst = max(entries, key=lambda e: e["rel_error"])
    result = CheckResult.relative(
        "settling",
        method,
        worst["measured"],
        worst["expected"],
        tolerance,
        "m/s",
        case_dir=str(case_dir),
        details={
            "classes": entries,
            "buoyancy": "suspension",
            "closure": (
                "Wen-Yu drag per class at the total fluid fraction against its buoyant "
                "weight in the suspension, (rho_i - rho_s) g / (rho_i alpha_f)"
            ),
            "viscosity": viscosity,
            "concentration": total,
            "layers_in_order": layered,
            "mass_tolerance": MASS_TOLERANCE[method],
            **times,
        },
    )
    result.passed = bool(all(e["passed"] for e in entries) and layered)
    return result
