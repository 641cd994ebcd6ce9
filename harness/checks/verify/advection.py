"""Advection of a passive concentration by a uniform diagonal flow in a doubly periodic box:
the observed order of accuracy of the div(phiS,C) scheme on smooth data, and the overshoot
and front width on a square wave.

Cases: the concentration solver with `flowModel prescribed` (phiS from the initial Us, no
pressure solve), settling and the viscosity contrast off, a periodic unit square (cyclic
left/right, top/bottom) of N x N cells, velocity (u, u) with u = 1 m/s, one period (t = 1 s:
the exact solution is the initial field again), the default time integration (SSPRK43;
`time_integration` picks another).

- Smooth: C = 0.3 + 0.2 sin(2 pi x) sin(2 pi y), written by the renderer into 0.orig/C
  (Case.initial_fields; setFields then leaves C alone) as POINT values at the cell centres
  (on this uniform mesh the face-value scheme is then the conservative finite-difference
  WENO of Shu & Osher, fifth order in 2D), on N = 16, 32, 64,
  128. L1 error = mean |C(T) - C(0)| over the cells; order between successive grids
  log2(e(N)/e(2N)); `measured` is the order of the two finest grids.
  Time step: SSPRK43 and SSP-RK3 are third order in time, so at one fixed Courant number
  their O(dt^3) error hides any fifth-order spatial error on fine grids (WENO5 at a fixed
  Courant number 0.5: orders 4.59, 3.94, 3.32 with SSPRK43, 4.30, 3.53, 3.17 with RK3). As
  in Jiang & Shu (1996) the time step shrinks like
  h^(5/3): Courant number (OpenFOAM's cell sense, 0.5 sum|phi| dt / V = 2 u dt / h here)
  0.5 on the coarsest grid and 0.5 (N0/N)^(2/3) on the others, for every scheme. For WENO5
  the details also give the same grids at Courant 0.5 throughout (`smooth_fixed_courant`).
- Square wave: C = 0.5 in [0.25, 0.75]^2, 0 outside, N = 64, Courant number 0.5, one
  period. Overshoot = max(max C - 0.5, 0 - min C, 0) (bounds of the initial data). Front
  width = cells with 0.05 < C/0.5 < 0.95 along each row that crosses the square's middle
  half (0.375 < y < 0.625), averaged over those rows and divided by the two fronts a row
  crosses.

Expected order: WENO5 4.5 (passed if the order >= 4.5, the overshoot <= 1e-6 and the front
is narrower than vanLeer's, which is run alongside); vanLeer 2, upwind 1 (passed if the
order >= expected - 0.5; their square-wave numbers are reported, not judged).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ...case.case import Case
from ...case.parameters import PARAMETERS
from ...errors import HarnessError
from ...results.fields import read_field, read_grid, time_names
from ...run.pipeline import prepare_case, run_one
from ...toolchain import Toolchain
from .core import CheckResult, base_case

SCHEMES = ("WENO5", "vanLeer", "upwind")
EXPECTED_ORDER = {"WENO5": 4.5, "vanLeer": 2.0, "upwind": 1.0}
SMOOTH_CELLS = (16, 32, 64, 128)
SQUARE_CELLS = 64
COURANT = 0.5
VELOCITY = 1.0
MAX_OVERSHOOT = 1e-6
SQUARE_HIGH = 0.5
DEFAULT_TIME_INTEGRATION = str(PARAMETERS["timeIntegration"].default)


@dataclass(frozen=True)
class Profile:
    """An initial C(x, y) and the bounds of the profile itself."""

    name: str
    values: Callable[[np.ndarray, np.ndarray], np.ndarray]
    bounds: tuple[float, float]

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return self.values(x, y)


def _smooth(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return 0.3 + 0.2 * np.sin(2 * np.pi * x) * np.sin(2 * np.pi * y)


def _square(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    inside = (x > 0.25) & (x < 0.75) & (y > 0.25) & (y < 0.75)
    return np.where(inside, SQUARE_HIGH, 0.0)


smooth_profile = Profile("smooth_profile", _smooth, (0.1, 0.5))
square_profile = Profile("square_profile", _square, (0.0, SQUARE_HIGH))


def advection_case(
    n: int,
    scheme: str,
    courant: float,
    bounded: str = "auto",
    bounds: tuple[float, float] | None = None,
    time_integration: str = DEFAULT_TIME_INTEGRATION,
) -> tuple[Case, int]:
    """The periodic advection case on n x n cells, one period, at the given Courant number;
    bounds: those of the profile (not of its samples at the cell centres, which a moving
    smooth extremum exceeds)."""
    case = base_case(f"advection-{scheme}-{n}")
    case.periodic = True
    case.convection_bounds = bounds
    h = 1.0 / n
    steps = math.ceil(1.0 / (courant * h / (2 * VELOCITY)))
    dt = 1.0 / steps
    for name, value in (
        ("length", 1.0),
        ("height", 1.0),
        ("cellsX", n),
        ("cellsY", n),
        ("settling", False),
        ("slurryViscosity", False),
        ("flowModel", "prescribed"),
        ("convectionScheme", scheme),
        ("timeIntegration", time_integration),
        ("boundedConvection", bounded),
        ("initialConcentration", 0.0),
        ("deltaT", dt),
        ("endTime", 1.0),
        ("writeInterval", 1.0),
        ("maxCourant", 1.0),
    ):
        case.set(name, value)
    return case, steps


def run_advection(
    workdir: Path,
    n: int,
    scheme: str,
    profile: Profile,
    courant: float,
    bounded: str = "auto",
    watchdog: float = 300.0,
    time_integration: str = DEFAULT_TIME_INTEGRATION,
) -> dict[str, Any]:
    """Render, initialise C (point values at the cell centres) and Us = (u, u), run one
    period; return the initial and final fields and the solver log."""
    case, steps = advection_case(n, scheme, courant, bounded, profile.bounds, time_integration)
    case_dir = (
        Path(workdir)
        / f"{profile.name}-{scheme}-{bounded}-{time_integration}-N{n}-Co{courant:g}"
        / "concentration"
    )
    xc = (np.arange(n) + 0.5) / n
    X, Y = np.meshgrid(xc, xc)  # cell = ix + n iy
    c0 = profile(X, Y).ravel()
    case.initial_fields = {"C": c0, "Us": (VELOCITY, VELOCITY, 0.0)}
    toolchain = Toolchain.locate()
    prepare_case(case, "concentration", case_dir, toolchain)
    result = run_one(case_dir, toolchain, watchdog)
    if not result.ok:
        raise HarnessError(result.message + "\n" + "\n".join(result.log_tail))
    grid = read_grid(case_dir)
    final = time_names(case_dir)[-1]
    c = read_field(case_dir, final, "C", grid).ravel()
    return {
        "case_dir": case_dir,
        "c0": c0,
        "c": c,
        "steps": steps,
        "courant": courant,
        "time": final,
        "grid": grid,
    }


def front_width(c: np.ndarray, n: int) -> float:
    """Mean cells per front with 0.05 < C/0.5 < 0.95 along the rows crossing the middle half
    of the square (two fronts a row)."""
    field = np.asarray(c).reshape(n, n) / SQUARE_HIGH
    y = (np.arange(n) + 0.5) / n
    rows = field[(y > 0.375) & (y < 0.625)]
    return float(np.mean(np.sum((rows > 0.05) & (rows < 0.95), axis=1)) / 2)


def overshoot(c: np.ndarray, low: float, high: float) -> float:
    return float(max(np.max(c) - high, low - np.min(c), 0.0))


def smooth_orders(
    workdir: Path,
    scheme: str,
    cells: tuple[int, ...] = SMOOTH_CELLS,
    courant: float = COURANT,
    refine_dt: bool = True,
) -> dict[str, Any]:
    rows = []
    for n in cells:
        co = courant * (cells[0] / n) ** (2.0 / 3.0) if refine_dt else courant
        r = run_advection(workdir, n, scheme, smooth_profile, co)
        err = float(np.mean(np.abs(r["c"] - r["c0"])))
        rows.append(
            {
                "cells": n,
                "courant": co,
                "steps": r["steps"],
                "l1_error": err,
                "max_error": float(np.max(np.abs(r["c"] - r["c0"]))),
                "overshoot": overshoot(r["c"], 0.1, 0.5),
            }
        )
    for a, b in itertools.pairwise(rows):
        b["order"] = math.log(a["l1_error"] / b["l1_error"]) / math.log(b["cells"] / a["cells"])
    return {"rows": rows, "order": rows[-1]["order"] if len(rows) > 1 else math.nan}


def temporal_order(
    workdir: Path,
    time_integration: str,
    courants: tuple[float, ...],
    n: int = 32,
    scheme: str = "WENO5",
) -> dict[str, Any]:
    """The time integrator's own order: the smooth profile on one n x n mesh at the step
    Courant numbers `courants` (decreasing; one sub-step a step while a step's Courant
    number is within maxCourant, 1 here, times the scheme's SSP coefficient: 1 for RK3, 2
    for SSPRK43), the error of each run against the run at the last, smallest one, which
    has the same spatial error; the order between successive Courant numbers is
    log(e1/e2)/log(Co1/Co2)."""
    runs = [
        run_advection(
            Path(workdir), n, scheme, smooth_profile, co, time_integration=time_integration
        )
        for co in courants
    ]
    reference = runs[-1]["c"]
    rows = [
        {
            "courant": co,
            "steps": r["steps"],
            "l1_error_vs_finest": float(np.mean(np.abs(r["c"] - reference))),
            "overshoot": overshoot(r["c"], 0.1, 0.5),
        }
        for co, r in zip(courants[:-1], runs[:-1], strict=True)
    ]
    for a, b in itertools.pairwise(rows):
        b["order"] = math.log(a["l1_error_vs_finest"] / b["l1_error_vs_finest"]) / math.log(
            a["courant"] / b["courant"]
        )
    return {"time_integration": time_integration, "cells": n, "rows": rows}


def square_wave(
    workdir: Path,
    scheme: str,
    n: int = SQUARE_CELLS,
    courant: float = COURANT,
    bounded: str = "auto",
) -> dict:
    r = run_advection(workdir, n, scheme, square_profile, courant, bounded)
    return {
        "scheme": scheme,
        "cells": n,
        "courant": courant,
        "bounded_convection": bounded,
        "overshoot": overshoot(r["c"], 0.0, SQUARE_HIGH),
        "min": float(np.min(r["c"])),
        "max": float(np.max(r["c"])),
        "front_width_cells": front_width(r["c"], n),
        "initial_front_width_cells": front_width(r["c0"], n),
        "case_dir": str(r["case_dir"]),
    }


def run(
    method: str,
    workdir: Path,
    scheme: str = "WENO5",
    cells: tuple[int, ...] = SMOOTH_CELLS,
    square_cells: int = SQUARE_CELLS,
) -> CheckResult:
    if method != "concentration":
        raise HarnessError("the advection check is for the concentration method")
    if scheme not in SCHEMES:
        raise HarnessError(f"scheme '{scheme}' is not one of {', '.join(SCHEMES)}")
    workdir = Path(workdir)
    smooth = smooth_orders(workdir, scheme, tuple(cells))
    square = square_wave(workdir, scheme, square_cells)
    details = {
        "scheme": scheme,
        "smooth": smooth["rows"],
        "square_wave": square,
        "profile": "C = 0.3 + 0.2 sin(2 pi x) sin(2 pi y), point values at cell centres",
        "velocity": [VELOCITY, VELOCITY],
        "period": 1.0,
        "time_step": "Courant 0.5 (N0/N)^(2/3): dt ~ h^(5/3) so that RK3's O(dt^3) "
        "error does not mask the spatial order",
        "time_integration": DEFAULT_TIME_INTEGRATION,
        "tolerance_kind": "one-sided: order >= expected - tolerance*expected",
    }
    expected = EXPECTED_ORDER[scheme]
    measured = smooth["order"]
    if scheme == "WENO5":
        # Why dt ~ h^(5/3): the same grids at one fixed Courant number (RK3's error shows).
        fixed = smooth_orders(workdir / "fixed-courant", scheme, tuple(cells), refine_dt=False)
        details["smooth_fixed_courant"] = fixed["rows"]
        reference = square_wave(workdir, "vanLeer", square_cells)
        details["square_wave_vanLeer"] = reference
        details["front_width_ratio_to_vanLeer"] = (
            square["front_width_cells"] / reference["front_width_cells"]
        )
        tolerance = 0.0
        passed = (
            measured >= expected
            and square["overshoot"] <= MAX_OVERSHOOT
            and square["front_width_cells"] < reference["front_width_cells"]
        )
        details["passed_order"] = measured >= expected
        details["passed_overshoot"] = square["overshoot"] <= MAX_OVERSHOOT
        details["passed_narrower_than_vanLeer"] = (
            square["front_width_cells"] < reference["front_width_cells"]
        )
    else:
        tolerance = 0.5 / expected
        passed = measured >= expected - 0.5
    rel_error = max(0.0, (expected - measured) / expected)
    return CheckResult(
        "advection",
        method,
        measured,
        expected,
        tolerance,
        "order",
        rel_error=rel_error,
        passed=bool(passed),
        case_dir=str(workdir),
        details=details,
    )
