"""Closed box of uniform suspension: the particles settle at the hindered Wen-Yu slip v
solving D(v) v = (1 - rho_f/rho_p) g ("buoyancy": "fluid": both methods count the fluid's
buoyancy in the gravity force; MP-PIC's pressure-gradient force is the undisturbed-flow
rho_f/rho_p Du_f/Dt, which vanishes in a box at rest).

- concentration (2 %): the top interface falls at (1 - C0) v, because the displaced fluid
  rises. The descent is measured without locating a smeared interface: the clear-layer
  thickness delta(t) = integral over the upper half of (1 - C/C0) dy grows at exactly the
  interface speed while the interface is in the upper half and the bank in the lower half.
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

from ...closures import Closures, closed_box_slip, wall_damping_rate
from ...errors import HarnessError
from ...results.fields import read_cloud, read_field, read_grid, time_names
from .core import CheckResult, base_case, run_check_case

TOLERANCE = {"concentration": 0.02, "mppic": 0.03}
SUSPENSION_BAND = 0.05  # relative deviation of a cell's particle fraction from C0
MIN_DURATION = 2.0  # simulated seconds
#: Box height floor [m]; MP-PIC cells must stay larger than the grains (40 cells of >= 2 d).
MIN_HEIGHT = {"concentration": 0.01, "mppic": 0.05}
#: Measurement window, fractions of the run: after the start-up, while the uniform
#: suspension between the falling interface and the graded MP-PIC sediment is large.
WINDOW = {"concentration": (0.25, 1.0), "mppic": (0.2, 0.6)}
#: MP-PIC parcels per cell for this check (the slip average needs samples).
PARCELS_PER_CELL = 25.0
#: The paper's time step: a larger one coarsens the MP-PIC fluid-parcel coupling.
MAX_DELTA_T = 5e-3
FALL_FRACTION = 0.3  # of the box height, over the run


def run(
    method: str,
    workdir: Path,
    viscosity: float = 1e-3,
    diameter: float = 6e-4,
    concentration: float = 0.2,
    cells_y: int | None = None,
    wall_damping: float = 0.0,
) -> CheckResult:
    cells_y = cells_y or (100 if method == "concentration" else 40)
    # One column for MP-PIC: a wider box lets the parcel noise seed convection cells
    # (sinking dense columns beside rising ones) that are no longer the uniform
    # suspension this check is about.
    cells_x = 2 if method == "concentration" else 1
    case = base_case("settling")
    case.closed = True
    case.set("wallDampingScale", wall_damping)
    case.set("parcelsPerCell", PARCELS_PER_CELL)
    case.set("muFluid", viscosity)
    case.set("dParticle", diameter)
    closures = Closures.from_dictionary(case.parameters)
    rate = wall_damping_rate(
        viscosity,
        case.parameters["rhoParticle"],
        diameter,
        case.parameters["aperture"],
        wall_damping,
    )
    slip = closed_box_slip(closures, concentration, rate)
    fall_speed = (1 - concentration) * slip
    # The interface falls FALL_FRACTION of the box height in the run: scale-free.
    height = max(fall_speed * MIN_DURATION / FALL_FRACTION, MIN_HEIGHT[method])
    duration = FALL_FRACTION * height / fall_speed
    dy = height / cells_y
    # Courant 0.2 on the fastest settling wave (the dilute slip bounds it).
    dt = min(0.2 * dy / closures.hindered_slip(0.0), MAX_DELTA_T)
    for name, value in (
        ("height", height),
        ("length", height / 5),
        ("cellsX", cells_x),
        ("cellsY", cells_y),
        ("initialConcentration", concentration),
        ("inletConcentration", 0.0),
        ("inletVelocity", 0.0),
        ("deltaT", dt),
        ("endTime", duration),
        ("writeInterval", duration / 40),
    ):
        case.set(name, value)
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
            "buoyancy": "fluid",
            "viscosity": viscosity,
            "diameter": diameter,
            "concentration": concentration,
            "box_height": height,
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
