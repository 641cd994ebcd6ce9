"""A closed box with a stable density stratification must stay at rest: max |u_s| below
1e-8 m/s, measured against the buoyancy velocity scale w^2 drho g / (12 mu)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...case.case import Region
from ...results.fields import read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case

TOLERANCE = 1e-8  # m/s, absolute


def run(
    method: str, workdir: Path, viscosity: float = 1e-3, tilted: bool = False, steps: int = 20
) -> CheckResult:
    """tilted=True makes the layers end half way along: that box must NOT stay at rest
    (used by the tests to show the measurement can fail)."""
    case = base_case("rest")
    case.closed = True
    p = case.parameters
    case.set("muFluid", viscosity)
    for name, value in (
        ("length", 0.25),
        ("cellsX", 10),
        ("cellsY", 25),
        ("settling", False),
        ("inletVelocity", 0.0),
        ("endTime", steps * p["deltaT"]),
        ("writeInterval", steps * p["deltaT"] / 4),
    ):
        case.set(name, value)
    x1 = p["length"] / 2 if tilted else p["length"]
    layers = [(0.0, 0.05, 0.4), (0.05, 0.10, 0.3), (0.10, 0.15, 0.2), (0.15, 0.20, 0.1)]
    case.regions = [Region(0.0, y0, x1, y1, c) for y0, y1, c in layers]
    case_dir = run_check_case(case, method, workdir)

    grid = read_grid(case_dir)
    speeds = [
        np.linalg.norm(read_field(case_dir, t, "Us", grid), axis=-1).max()
        for t in time_names(case_dir)[1:]
    ]
    measured = float(max(speeds))
    drho = 0.4 * (p["rhoParticle"] - p["rhoFluid"])
    scale = p["aperture"] ** 2 * drho * p["gravity"] / (12 * viscosity)
    return CheckResult(
        "rest",
        method,
        measured,
        0.0,
        TOLERANCE,
        "m/s",
        rel_error=measured / scale,
        passed=measured < TOLERANCE,
        case_dir=str(case_dir),
        details={
            "tolerance_kind": "absolute",
            "velocity_scale": scale,
            "rel_error_reference": "velocity_scale",
            "tilted": tilted,
        },
    )
