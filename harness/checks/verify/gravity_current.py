"""Lock exchange in a long closed slot: heavy suspension (x < L/2) beside clear fluid,
settling and the viscosity contrast switched off in the case dictionary. The two noses
must follow the long-wave (Dupuit) similarity solution for exchange flow in a confined
porous layer (Huppert & Woods 1995) with permeability w^2/12, within 5 %, once the
current is long compared with the slot height.

With equal viscosities the similarity profile of the heavy fraction f = h/H is exactly
linear, f = (1 - eta)/2 for |eta| <= 1, eta = x/sqrt(D t), D = k drho g H / mu (see
harness/similarity.py). The noses are measured on the depth-averaged heavy fraction
f(x) = mean_y(C)/C0:
- nose (pass/fail): the straight line fitted to f over FIT_RANGE, extrapolated to f = 0
  (heavy nose, along the bottom) and f = 1 (light nose, along the top). It is insensitive
  to the numerical diffusion that rounds off the tips, which is a property of the
  advection scheme (checked by `verify advection`), not of the gravity current;
- tip (reported): where f crosses TIP_FRACTION and 1 - TIP_FRACTION.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...case.case import Region
from ...errors import HarnessError
from ...results.fields import read_field, read_grid, time_names
from .. import similarity
from .core import CheckResult, base_case, run_check_case

TOLERANCE = 0.05
FIT_RANGE = (0.2, 0.8)
TIP_FRACTION = 0.05
MIN_LENGTH_IN_HEIGHTS = 8.0  # the long-wave theory holds once the current is this long
MAX_REACH = 0.4  # of the slot length, from the lock: keep clear of the end walls


def crossing(x: np.ndarray, f: np.ndarray, level: float, from_left: bool) -> float:
    """x where the (roughly monotone, decreasing) profile f first crosses level."""
    order = range(len(x) - 1) if from_left else range(len(x) - 2, -1, -1)
    for i in order:
        a, b = f[i] - level, f[i + 1] - level
        if a == 0:
            return float(x[i])
        if a * b < 0:
            return float(x[i] + (x[i + 1] - x[i]) * a / (a - b))
    return float("nan")


def fitted_noses(x: np.ndarray, f: np.ndarray) -> tuple[float, float]:
    """x where the straight line through f in FIT_RANGE reaches f = 0 and f = 1."""
    inside = (f > FIT_RANGE[0]) & (f < FIT_RANGE[1])
    if inside.sum() < 3:
        return float("nan"), float("nan")
    slope, intercept = np.polyfit(x[inside], f[inside], 1)
    return -intercept / slope, (1 - intercept) / slope


def run(
    method: str,
    workdir: Path,
    viscosity: float = 1e-2,
    concentration: float = 0.2,
    cells: tuple[int, int] = (360, 30),
    length: float = 1.2,
    height: float = 0.04,
    end_time: float = 8.0,
) -> CheckResult:
    case = base_case("gravity-current")
    case.closed = True
    p = case.parameters
    for name, value in (
        ("length", length),
        ("height", height),
        ("cellsX", cells[0]),
        ("cellsY", cells[1]),
        ("muFluid", viscosity),
        ("settling", False),
        ("slurryViscosity", False),
        ("inletVelocity", 0.0),
        ("deltaT", 2e-3),
        ("endTime", end_time),
        ("writeInterval", end_time / 10),
    ):
        case.set(name, value)
    case.regions = [Region(0.0, 0.0, length / 2, height, concentration)]
    case_dir = run_check_case(case, method, workdir)

    grid = read_grid(case_dir)
    k = p["aperture"] ** 2 / 12
    drho = concentration * (p["rhoParticle"] - p["rhoFluid"])
    lock = length / 2
    rows = []
    for name in time_names(case_dir)[1:]:
        t = float(name)
        f = read_field(case_dir, name, "C", grid).mean(axis=0) / concentration
        heavy_x, light_x = fitted_noses(grid.x, f)
        tip = crossing(grid.x, f, TIP_FRACTION, from_left=False) - lock
        expected = similarity.nose_positions(
            t, k, drho, p["gravity"], height, viscosity, fraction=1e-12
        )[0]
        expected_tip = similarity.nose_positions(
            t, k, drho, p["gravity"], height, viscosity, fraction=TIP_FRACTION
        )[0]
        rows.append(
            {
                "time": t,
                "heavy": heavy_x - lock,
                "light": lock - light_x,
                "expected": expected,
                "tip": tip,
                "tip_expected": expected_tip,
            }
        )
    usable = [
        r for r in rows if MIN_LENGTH_IN_HEIGHTS * height <= r["expected"] <= MAX_REACH * length
    ]
    if not usable:
        raise HarnessError(
            "gravity-current check: no written time has a current long enough and clear of "
            f"the walls ({case_dir}); lengthen the run or the slot"
        )
    for r in usable:
        r["rel_error"] = (
            max(abs(r["heavy"] - r["expected"]), abs(r["light"] - r["expected"])) / r["expected"]
        )
        r["tip_rel_error"] = abs(r["tip"] - r["tip_expected"]) / r["tip_expected"]
    worst = max(usable, key=lambda r: r["rel_error"])
    result = CheckResult.relative(
        "gravity-current",
        method,
        worst["heavy"],
        worst["expected"],
        TOLERANCE,
        "m",
        case_dir=str(case_dir),
    )
    result.rel_error = worst["rel_error"]
    result.passed = result.rel_error <= TOLERANCE
    result.details = {
        "measured_is": "heavy-nose distance from the lock (fitted profile) at the worst time",
        "time": worst["time"],
        "light_nose": worst["light"],
        "tip": worst["tip"],
        "tip_expected": worst["tip_expected"],
        "tip_rel_error": worst["tip_rel_error"],
        "diffusivity": similarity.diffusivity(k, drho, p["gravity"], height, viscosity),
        "aspect_ratio": length / height,
        "times": rows,
    }
    return result
