"""Clear fluid through the slot: the pressure drop must be Poiseuille's 12 mu U L / w^2.

Measured as the mean pressure gradient over the interior cells (a straight-line fit away
from the first and last INTERIOR_SKIP cells) times the slot length: the inlet and outlet
face values sit half a cell from the nearest cell centre, and MP-PIC's first cell also
carries the fixed-velocity inlet's start-up transient."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...case.methods import method as method_record
from ...results.fields import read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case

TOLERANCE = 0.01
INTERIOR_SKIP = 0.1  # of the cells at each end


def expected_drop(mu: float, u: float, length: float, aperture: float) -> float:
    return 12.0 * mu * u * length / aperture**2


def run(
    method: str, workdir: Path, viscosity: float = 1e-3, cells: tuple[int, int] = (50, 10)
) -> CheckResult:
    case = base_case("hele-shaw")
    p = case.parameters
    case.set("muFluid", viscosity)
    for name, value in (
        ("inletConcentration", 0.0),
        ("initialConcentration", 0.0),
        ("settling", False),
        ("cellsX", cells[0]),
        ("cellsY", cells[1]),
        ("endTime", 10 * p["deltaT"]),
        ("writeInterval", 5 * p["deltaT"]),
    ):
        case.set(name, value)
    case_dir = run_check_case(case, method, workdir)

    last = time_names(case_dir)[-1]
    record = method_record(method)
    to_pascal = p["rhoFluid"] if record.kinematic_pressure else 1.0
    grid = read_grid(case_dir)
    # Uniform density: p_rgh (or MP-PIC's net pressure) differs from p by rho g y only.
    pressure = read_field(case_dir, last, record.pressure_field, grid).mean(axis=0) * to_pascal
    skip = max(1, int(INTERIOR_SKIP * grid.nx))
    slope = np.polyfit(grid.x[skip:-skip], pressure[skip:-skip], 1)[0]
    drop = -slope * p["length"]
    expected = expected_drop(viscosity, p["inletVelocity"], p["length"], p["aperture"])
    return CheckResult.relative(
        "hele-shaw",
        method,
        drop,
        expected,
        TOLERANCE,
        "Pa",
        case_dir=str(case_dir),
        details={
            "viscosity": viscosity,
            "inlet_velocity": p["inletVelocity"],
            "length": p["length"],
            "aperture": p["aperture"],
        },
    )
