"""Closed column of a uniform suspension of several proppant classes (`verify settling
--classes d1:rho1:c1,d2:rho2:c2`): each class settles at its own hindered slip in the
mixture, the multi-class closure (closures.class_slips: Wen-Yu drag at the total fluid
fraction against the class's buoyant weight in the suspension, "buoyancy": "suspension").

- The slip of each class: in the closed column the slurry is at rest, so class i moves
  through the still-mixed suspension at W_i = v_i - sum_j C_j v_j. Concentration method:
  its amount above mid-height falls at C_i0 W_i while the mixed suspension covers
  mid-height (the fastest class's clearing front above and the sediment below have not
  reached it); the slope over the measurement window gives W_i. MP-PIC: the mean
  displacement rate of the class's parcels in cells whose particle fraction is within
  2 % of C0 (settling.SUSPENSION_BAND), followed by origId between written times. The
  slips follow exactly, v_i = W_i + sum_j C_j W_j / (1 - C).
  MP-PIC's wall damping is off (the closure has no walls), as in the single-class check;
  with it on (the default 1), the slips came out 1-3.6 % slower.
- The mass of each class, start against end (0.1 % concentration, 0.5 % MP-PIC).
- The layers: the run goes on until the slowest class has settled; in the bed, the class
  that settles faster in the mixture lies lower (its centre of mass below the other's).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ...case.proppants import ProppantClass
from ...closures import Closures, class_closures, class_slips, class_velocities
from ...errors import HarnessError
from ...results.fields import Cloud, read_cloud, read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case
from .settling import PARCELS_PER_CELL, SUSPENSION_BAND

TOLERANCE = {"concentration": 0.02, "mppic": 0.03}
MASS_TOLERANCE = {"concentration": 1e-3, "mppic": 5e-3}
#: Cells up the column (MP-PIC: one column of them, as settling.column_case).
CELLS_Y = {"concentration": 100, "mppic": 40}
CELLS_X = {"concentration": 2, "mppic": 1}
MIN_HEIGHT = {"concentration": 0.02, "mppic": 0.05}  # m
#: The mixed suspension must cover mid-height for at least this long [s].
MIN_WINDOW = 2.0
#: The measurement window, fractions of the time the mixed suspension covers mid-height.
WINDOW = {"concentration": (0.1, 0.8), "mppic": (0.2, 0.6)}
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
    case.set("parcelsPerCell", PARCELS_PER_CELL)
    # the closure has no walls: MP-PIC's wall damping off, as in the single-class check
    case.set("wallDampingScale", 0.0)
    case.set_classes(classes)
    closures = Closures.from_dictionary(case.parameters)
    c0, _v, w = _expected(closures, classes, total)
    fastest = float(np.max(np.abs(w)))
    slowest = float(np.min(np.abs(w[np.abs(w) > 0]))) if np.any(w) else fastest
    packing = case.value("closePacking")
    bed_rise = BED_MARGIN * float(np.sum(c0 * np.maximum(w, 0))) / max(packing - total, 1e-3)
    # the mixed suspension covers mid-height for H/2 / max(fastest, bed rise)
    grains = 2 * max(k.diameter for k in classes) * CELLS_Y[method]  # MP-PIC: 2 a cell
    floor = max(MIN_HEIGHT[method], grains if method == "mppic" else 0.0)
    height = max(floor, 2 * MIN_WINDOW * max(fastest, bed_rise))
    covered = 0.5 * height / max(fastest, bed_rise)
    end = covered + CLEARING * height / slowest
    dy = height / CELLS_Y[method]
    dt = min(0.2 * dy / (1.5 * fastest), MAX_DELTA_T)
    start, stop = WINDOW[method]
    window = (start * covered, stop * covered)
    for entry, value in (
        ("height", height),
        ("length", height / 5),
        ("cellsX", CELLS_X[method]),
        ("cellsY", CELLS_Y[method]),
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
    case, times = column_case(method, viscosity, classes, total)
    closures = Closures.from_dictionary(case.parameters)
    c0, v_expected, w_expected = _expected(closures, classes, total)
    case_dir = run_check_case(case, method, workdir)
    names = time_names(case_dir)
    lo, hi = times["window"]
    in_window = [n for n in names if lo <= float(n) <= hi + 1e-9]
    if len(in_window) < 3:
        raise HarnessError(f"class settling: only {len(in_window)} written times in the window")
    measure = _from_fields if method == "concentration" else _from_parcels
    w_measured, amounts = measure(case_dir, classes, total, in_window)
    v_measured = w_measured + float(c0 @ w_measured) / (1 - total)

    # (MP-PIC's initial parcels enter in the first step: time 0 has none)
    first = names[1] if method == "mppic" else names[0]
    last = names[-1]
    mass_errors = []
    centres = []
    packing = case.value("closePacking")
    for k in classes:
        m0, m1 = amounts(first, k).sum(), amounts(last, k).sum()
        mass_errors.append(float(abs(m1 - m0) / m0))
    # the layers of the bed: each class's centre of mass in the bed's cells
    grid = read_grid(case_dir)
    volume = grid.dx * grid.dy * case.value("aperture")
    bed = sum(amounts(last, k) for k in classes) / volume >= BED_FRACTION * packing
    for k in classes:
        weight = np.where(bed, amounts(last, k), 0.0)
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


#: A class's proppant volume per row of cells (bottom to top) at a written time [m3]
Amounts = Callable[[str, ProppantClass], np.ndarray]


def _from_fields(
    case_dir: Path, classes: list[ProppantClass], total: float, window: list[str]
) -> tuple[np.ndarray, Amounts]:
    """The concentration method: W_i from the fall of the class's amount above
    mid-height."""
    grid = read_grid(case_dir)
    upper = grid.y >= grid.height / 2
    aperture = float(read_field(case_dir, window[0], "aperture", grid).mean())

    def amounts(name: str, k: ProppantClass) -> np.ndarray:
        c = read_field(case_dir, name, k.field, grid)
        return np.asarray(c.sum(axis=1) * grid.dx * grid.dy * aperture)

    w = []
    area = grid.nx * grid.dx * aperture
    for k in classes:
        above = [float(amounts(n, k)[upper].sum()) / area for n in window]
        slope = float(np.polyfit([float(n) for n in window], above, 1)[0])
        w.append(-slope / (k.fraction * total))
    return np.array(w), amounts


def _from_parcels(
    case_dir: Path, classes: list[ProppantClass], total: float, window: list[str]
) -> tuple[np.ndarray, Amounts]:
    """MP-PIC: W_i from the displacement of the class's parcels in the uniform
    suspension between consecutive written times."""
    grid = read_grid(case_dir)
    clouds: dict[str, Cloud] = {}

    def cloud(name: str) -> Cloud:  # cached per time
        if name not in clouds:
            clouds[name] = read_cloud(case_dir, name)
        return clouds[name]

    def amounts(name: str, k: ProppantClass) -> np.ndarray:
        c = cloud(name).subset(cloud(name).of_class(k.diameter, k.density))
        iy = np.clip((c.positions[:, 1] / grid.dy).astype(int), 0, grid.ny - 1)
        volume = c.n_particle * np.pi / 6 * c.diameter**3
        return np.bincount(iy, weights=volume, minlength=grid.ny)

    w = []
    for k in classes:
        rates = []
        previous = None
        for name in window:
            every = cloud(name)
            ix = np.clip((every.positions[:, 0] / grid.dx).astype(int), 0, grid.nx - 1)
            iy = np.clip((every.positions[:, 1] / grid.dy).astype(int), 0, grid.ny - 1)
            alpha = read_field(case_dir, name, "alphaP", grid)[iy, ix]
            uniform = np.abs(alpha - total) <= SUSPENSION_BAND * total
            mine = uniform & every.of_class(k.diameter, k.density)
            if previous is not None:
                t0, start = previous
                dy = [
                    y - start[i]
                    for i, y in zip(
                        every.ids[mine].tolist(), every.positions[mine, 1].tolist(), strict=True
                    )
                    if i in start
                ]
                if dy:
                    rates.append(float(np.mean(dy)) / (float(name) - t0))
            previous = (
                float(name),
                dict(zip(every.ids[mine].tolist(), every.positions[mine, 1].tolist(), strict=True)),
            )
        if not rates:
            raise HarnessError(
                f"class settling: no parcel of class {k.name} sits in a cell within "
                f"{SUSPENSION_BAND:.0%} of the initial concentration {total:g} during the "
                f"measurement window ({case_dir}); raise parcelsPerCell"
            )
        w.append(-float(np.mean(rates)))
    return np.array(w), amounts
