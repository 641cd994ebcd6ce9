"""Closed box of uniform suspension: the particles settle at the hindered Wen-Yu slip v
solving D(v) v = (1 - rho_f/rho_p) g ("buoyancy": "fluid": both methods count the fluid's
buoyancy in the gravity force; MP-PIC's pressure-gradient force is the undisturbed-flow
rho_f/rho_p Du_f/Dt, which vanishes in a box at rest).

- concentration (2 %): the top interface falls at (1 - C0) v, because the displaced fluid
  rises. The descent is measured without locating a smeared interface: the clear-layer
  thickness delta(t) = integral over the upper half of (1 - C/C0) dy grows at exactly the
  interface speed while the interface is in the upper half and the sediment in the lower
  half: the box and the run are sized from Kynch's fronts (checks/kynch.py) so that the
  sediment, which rises faster than the interface falls above C0 ~ 0.3, stays below.
- mppic (3 %): the mean slip u_f - u_p of the parcels in the uniform suspension (cells
  whose particle fraction is within SUSPENSION_BAND of C0; the MP-PIC sediment below is a
  graded layer, so a fixed height band would take in hindered cells). The parcels'
  settling velocity is their mean displacement between consecutive written times
  (followed by origId), and the mean fluid velocity of the closed one-column box is the
  one continuity gives, u_f = -C0 u_p / (1 - C0), so slip = -u_p / (1 - C0). The
  instantaneous fluid velocity of a cell is spiky in MP-PIC (parcels cross faces one by
  one: at 100 cP a parcel moves 6 um a step), which made the instantaneous estimate
  (still reported, `instantaneous_slip`) scatter by 90 % at 100 cP. The wall damping is
  off by default; with wallDampingScale > 0 the expected slip includes it
  (closures.closed_box_slip).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ...case.case import Case
from ...closures import Closures, closed_box_slip, wall_damping_rate
from ...errors import HarnessError
from ...results.fields import read_cloud, read_field, read_grid, time_names
from ..kynch import sedimentation
from .core import CheckResult, base_case, run_check_case

TOLERANCE = {"concentration": 0.02, "mppic": 0.03}
#: Relative deviation of a cell's particle fraction from C0 for its parcels to count as the
#: uniform suspension: with cloudInCell smoothing the suspension's scatter is ~0.3 %, and at
#: 5 % the compacting sediment's top cells (C0 + 0.02 at C0 = 0.55) counted as suspension.
SUSPENSION_BAND = 0.02
MIN_DURATION = 2.0  # simulated seconds
CELLS_Y = {"concentration": 100, "mppic": 40}
#: Box height floor [m]: 1 cm; for MP-PIC at least 2 grains a cell (and 5 cm).
MIN_HEIGHT = {"concentration": 0.01, "mppic": 0.05}
#: Measurement window, fractions of the run: after the start-up, while the uniform
#: suspension between the falling interface and the sediment is large.
WINDOW = {"concentration": (0.25, 1.0), "mppic": (0.2, 0.6)}
#: MP-PIC parcels per cell for this check (the slip average needs samples).
PARCELS_PER_CELL = 25.0
#: The paper's time step: a larger one coarsens the MP-PIC fluid-parcel coupling.
MAX_DELTA_T = 5e-3
#: Over the run the interface falls at most FALL_FRACTION of the box and the sediment's
#: top (Kynch's rising front, faster than the interface above C0 ~ 0.3) rises at most
#: RISE_FRACTION: the measurement stays in the uniform suspension between them.
FALL_FRACTION = 0.3
RISE_FRACTION = 0.4


def column_case(
    name: str,
    method: str,
    viscosity: float,
    diameter: float,
    concentration: float,
    height: float,
    duration: float,
    wall_damping: float = 0.0,
    parcels_per_cell: float = PARCELS_PER_CELL,
    cells: int | None = None,
) -> Case:
    """A closed column of uniform suspension, one cell wide for MP-PIC (a wider box lets the
    parcel noise seed convection cells, sinking dense columns beside rising ones, that are
    no longer the uniform suspension these checks are about), two for the concentration
    method; the time step keeps the fastest settling wave at Courant 0.2."""
    case = base_case(name)
    case.closed = True
    for entry, value in (
        ("wallDampingScale", wall_damping),
        ("parcelsPerCell", parcels_per_cell),
        ("muFluid", viscosity),
        ("dParticle", diameter),
    ):
        case.set(entry, value)
    closures = Closures.from_dictionary(case.parameters)
    cells_y = cells or CELLS_Y[method]
    dy = height / cells_y
    dt = min(0.2 * dy / closures.hindered_slip(0.0), MAX_DELTA_T)
    for entry, value in (
        ("height", height),
        ("length", height / 5),
        ("cellsX", 2 if method == "concentration" else 1),
        ("cellsY", cells_y),
        ("initialConcentration", concentration),
        ("inletConcentration", 0.0),
        ("inletVelocity", 0.0),
        ("deltaT", dt),
        ("endTime", duration),
        ("writeInterval", duration / 40),
    ):
        case.set(entry, value)
    return case


def min_height(method: str, diameter: float) -> float:
    return (
        max(MIN_HEIGHT[method], 2 * diameter * CELLS_Y[method])
        if method == "mppic"
        else MIN_HEIGHT[method]
    )


def run(
    method: str,
    workdir: Path,
    viscosity: float = 1e-3,
    diameter: float = 6e-4,
    concentration: float = 0.2,
    wall_damping: float = 0.0,
) -> CheckResult:
    case = column_case(
        "settling", method, viscosity, diameter, concentration, 1.0, 1.0, wall_damping
    )
    closures = Closures.from_dictionary(case.parameters)
    rate = wall_damping_rate(
        viscosity, case.value("rhoParticle"), diameter, case.value("aperture"), wall_damping
    )
    slip = closed_box_slip(closures, concentration, rate)
    fall_speed = (1 - concentration) * slip
    fronts = sedimentation(closures, concentration)
    # the run per metre of box: limited by the interface's fall or the sediment's rise
    per_height = min(FALL_FRACTION / fall_speed, RISE_FRACTION / fronts.bed_rise_speed)
    height = max(MIN_DURATION / per_height, min_height(method, diameter))
    duration = per_height * height
    case = column_case(
        "settling", method, viscosity, diameter, concentration, height, duration, wall_damping
    )
    case_dir = run_check_case(case, method, workdir)

    measure = _slip_from_interface if method == "concentration" else _slip_of_parcels
    window = (WINDOW[method][0] * duration, WINDOW[method][1] * duration)
    measured, extra = measure(case_dir, concentration, window)
    return CheckResult.relative(
        "settling",
        method,
        measured,
        slip,
        TOLERANCE[method],
        "m/s",
        case_dir=str(case_dir),
        details={
            **extra,
            "expected_interface_speed": fall_speed,
            "expected_bed_rise_speed": fronts.bed_rise_speed,
            "buoyancy": "fluid",
            "viscosity": viscosity,
            "diameter": diameter,
            "concentration": concentration,
            "box_height": height,
            "duration": duration,
            "wall_damping_rate": rate,
            "closure": "Wen-Yu drag (Cd at alpha_f Re) against (1 - rho_f/rho_p) g",
        },
    )


def _slip_from_interface(
    case_dir: Path, concentration: float, window: tuple[float, float]
) -> tuple[float, dict[str, Any]]:
    grid = read_grid(case_dir)
    upper = grid.y >= grid.height / 2
    times, delta = [], []
    for name in time_names(case_dir):
        t = float(name)
        if not window[0] <= t <= window[1] + 1e-9:
            continue
        c = read_field(case_dir, name, "C", grid).mean(axis=1)
        times.append(t)
        delta.append(np.sum(1 - c[upper] / concentration) * grid.dy)
    interface_speed = float(np.polyfit(times, delta, 1)[0])
    return interface_speed / (1 - concentration), {"interface_speed": interface_speed}


def _slip_of_parcels(
    case_dir: Path, concentration: float, window: tuple[float, float]
) -> tuple[float, dict[str, Any]]:
    grid = read_grid(case_dir)
    names = [n for n in time_names(case_dir) if window[0] <= float(n) <= window[1] + 1e-9]
    velocities, instantaneous, counts = [], [], []
    previous = None
    for name in names:
        cloud = read_cloud(case_dir, name)
        ix = np.clip((cloud.positions[:, 0] / grid.dx).astype(int), 0, grid.nx - 1)
        iy = np.clip((cloud.positions[:, 1] / grid.dy).astype(int), 0, grid.ny - 1)
        alpha = read_field(case_dir, name, "alphaP", grid)[iy, ix]
        uniform = np.abs(alpha - concentration) <= SUSPENSION_BAND * concentration
        if uniform.any():
            u_fluid = read_field(case_dir, name, "U", grid)[iy[uniform], ix[uniform], 1]
            instantaneous.append(float(np.mean(u_fluid - cloud.velocities[uniform, 1])))
        if previous is not None:
            t0, ids0, y0 = previous
            start = dict(zip(ids0.tolist(), y0.tolist(), strict=True))
            dy = [
                y - start[i]
                for i, y in zip(cloud.ids.tolist(), cloud.positions[:, 1].tolist(), strict=True)
                if i in start
            ]
            if dy:
                velocities.append(float(np.mean(dy)) / (float(name) - t0))
                counts.append(len(dy))
        previous = (float(name), cloud.ids[uniform], cloud.positions[uniform, 1])
    if not velocities:
        raise HarnessError(
            f"settling check: no parcel sits in a cell within {SUSPENSION_BAND:.0%} of the "
            f"initial concentration {concentration:g} during the measurement window "
            f"{window[0]:.3g}-{window[1]:.3g} s ({case_dir}); too few parcels per cell to "
            "measure (raise parcelsPerCell)"
        )
    u_particles = float(np.mean(velocities))
    return -u_particles / (1 - concentration), {
        "parcels_measured": counts,
        "parcel_velocity": u_particles,
        "slip_by_time": [-u / (1 - concentration) for u in velocities],
        "instantaneous_slip": float(np.mean(instantaneous)) if instantaneous else None,
    }
