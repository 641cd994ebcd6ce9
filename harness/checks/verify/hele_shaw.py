"""Clear fluid through the slot: the pressure drop must be the slot friction's, Poiseuille's
12 mu U L / w^2 for the laminar law, times the friction ratio of the chosen law at the gap
Reynolds number rho U w / mu (harness.closures.Closures.friction_pressure_gradient: the
correlation itself) for another.

Measured as the mean pressure gradient over the interior cells (a straight-line fit away
from the first and last INTERIOR_SKIP cells) times the slot length: the inlet and outlet
face values sit half a cell from the nearest cell centre, and MP-PIC's first cell also
carries the fixed-velocity inlet's start-up transient.

With a linear aperture profile (apertureProfile linear along x, w from `aperture` at the
inlet to `apertureEnd` at the outlet) the slot tapers: the flow per unit height
q = U w(0) is the same at every x, the local speed q / w(x), and the pressure drop between
the first and last interior cell centres x_a, x_b is the integral of the local friction
gradient, for the laminar law 12 mu q (1/w_b^2 - 1/w_a^2) / (2 dw/dx) (measured as the
difference of the column means there), plus for a method whose fluid has inertia (MP-PIC)
the Bernoulli part rho (u_b^2 - u_a^2) / 2 of the speed-up."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...case.aperture import aperture_at
from ...case.methods import method as method_record
from ...closures import Closures
from ...results.fields import read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case

TOLERANCE = 0.01
INTERIOR_SKIP = 0.1  # of the cells at each end


def expected_drop(mu: float, u: float, length: float, aperture: float) -> float:
    return 12.0 * mu * u * length / aperture**2


def tapered_drop(mu: float, q: float, x_a: float, x_b: float, w_a: float, w_b: float) -> float:
    """Laminar pressure drop [Pa] from x_a to x_b of a slot whose aperture goes linearly
    from w_a to w_b, at the flow q per unit height [m^2/s]."""
    if w_a == w_b:
        return 12.0 * mu * q * (x_b - x_a) / w_a**3
    slope = (w_b - w_a) / (x_b - x_a)
    return 6.0 * mu * q * (1.0 / w_a**2 - 1.0 / w_b**2) / slope


#: Points of the trapezoidal integral of the local friction gradient along a taper.
TAPER_POINTS = 20001


#: The speed a gap Reynolds number sets may cross at most this many cells in a step.
COURANT = 0.5


def run(
    method: str,
    workdir: Path,
    viscosity: float = 1e-3,
    cells: tuple[int, int] = (50, 10),
    friction: str = "laminar",
    gap_reynolds: float | None = None,
    aperture_profile: str = "uniform",
    aperture_end: float | None = None,
) -> CheckResult:
    case = base_case("hele-shaw")
    p = case.parameters
    case.set("muFluid", viscosity)
    case.set("wallFrictionLaw", friction)
    if aperture_profile == "linear":
        case.set("apertureProfile", "linear")
        case.set("apertureAxis", "x")
        case.set("apertureEnd", 0.5 * p["aperture"] if aperture_end is None else aperture_end)
    elif aperture_profile != "uniform":
        raise ValueError(f"hele-shaw: aperture profile {aperture_profile!r}")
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
    closures = Closures.from_dictionary(p)
    span: dict[str, float] = {}
    if aperture_profile == "uniform":
        slope = np.polyfit(grid.x[skip:-skip], pressure[skip:-skip], 1)[0]
        drop = -slope * p["length"]
        expected = (
            closures.friction_pressure_gradient(p["inletVelocity"], p["aperture"], viscosity)
            * p["length"]
        )
    else:
        x_a, x_b = float(grid.x[skip]), float(grid.x[-1 - skip])
        drop = float(pressure[skip] - pressure[-1 - skip])
        q = p["inletVelocity"] * p["aperture"]
        x = np.linspace(x_a, x_b, TAPER_POINTS)
        w = np.asarray(aperture_at(case, x, np.zeros_like(x)))
        gradient = [closures.friction_pressure_gradient(q / wi, wi, viscosity) for wi in w]
        friction_drop = float(np.trapezoid(gradient, x))
        # With the fluid's inertia the speed-up q/w_a -> q/w_b costs rho (u_b^2 - u_a^2)/2
        # more (the depth-averaged convection carries the mean speed's momentum).
        inertial_drop = (
            0.5 * p["rhoFluid"] * ((q / w[-1]) ** 2 - (q / w[0]) ** 2)
            if record.fluid_inertia
            else 0.0
        )
        expected = friction_drop + inertial_drop
        span = {
            "friction_drop": friction_drop,
            "inertial_drop": inertial_drop,
            "x_a": x_a,
            "x_b": x_b,
            "aperture_a": float(w[0]),
            "aperture_b": float(w[-1]),
            "flow_per_height": q,
        }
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
            "aperture_profile": aperture_profile,
            **({"aperture_end": p["apertureEnd"], **span} if span else {}),
        },
    )
