"""Clear fluid through the slot: the pressure drop must be the slot friction's, Poiseuille's
12 mu U L / w^2 for the laminar law, times the friction ratio of the chosen law at the gap
Reynolds number rho U w / mu (harness.closures.Closures.friction_pressure_gradient: the
correlation itself) for another.

Measured as the mean pressure gradient over the interior cells (a straight-line fit away
from the first and last INTERIOR_SKIP cells) times the slot length: the inlet and outlet
face values sit half a cell from the nearest cell centre, and MP-PIC's first cell also
carries the fixed-velocity inlet's start-up transient."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...case.methods import method as method_record
from ...closures import Closures
from ...results.fields import read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case

TOLERANCE = 0.01
INTERIOR_SKIP = 0.1  # of the cells at each end


def expected_drop(mu: float, u: float, length: float, aperture: float) -> float:
    return 12.0 * mu * u * length / aperture**2


#: The speed a gap Reynolds number sets may cross at most this many cells in a step.
COURANT = 0.5


def run(
    method: str,
    workdir: Path,
    viscosity: float = 1e-3,
    cells: tuple[int, int] = (50, 10),
    friction: str = "laminar",
    gap_reynolds: float | None = None,
) -> CheckResult:
    case = base_case("hele-shaw")
    p = case.parameters
    case.set("muFluid", viscosity)
    case.set("wallFrictionLaw", friction)
    if gap_reynolds is not None:
        case.set("inletVelocity", gap_reynolds * viscosity / (p["rhoFluid"] * p["aperture"]))
        cell = p["length"] / cells[0]
        case.set("deltaT", min(p["deltaT"], COURANT * cell / p["inletVelocity"]))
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
    closures = Closures.from_dictionary(p)
    expected = (
        closures.friction_pressure_gradient(p["inletVelocity"], p["aperture"], viscosity)
        * p["length"]
    )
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
            "friction": friction,
            "gap_reynolds": p["rhoFluid"] * p["inletVelocity"] * p["aperture"] / viscosity,
            "friction_ratio": closures.friction_ratio(
                p["rhoFluid"] * p["inletVelocity"] * p["aperture"] / viscosity
            ),
            "length": p["length"],
            "aperture": p["aperture"],
        },
    )
