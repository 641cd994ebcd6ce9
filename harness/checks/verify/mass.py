"""Proppant balance of the paper case.

- concentration (0.1 %): what came in minus what went out (the solver's boundary fluxes)
  equals the change of the inventory integrated from the written C fields, and what came
  in equals the injected U H w C0 t.
- mppic (0.5 %): the mass of the written parcels plus the mass that escaped through the
  outlet (counted by the solver's outflow cloud function, in its balance file) equals the
  injected mass, which equals U H w C0 rho_p t; and no parcel is outside the slot's walls
  at any written time.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...case.case import Case, paper_case
from ...case.methods import CONCENTRATION, MPPIC
from ...errors import HarnessError
from ...results import metrics
from ...results.fields import read_balance, read_cloud, read_field, read_grid, time_names
from .core import CheckResult, run_check_case

TOLERANCE = {"concentration": 1e-3, "mppic": 5e-3}


def run(
    method: str,
    workdir: Path,
    reynolds: float = 1000.0,
    end_time: float = 2.0,
    cells: tuple[int, int] = (100, 25),
    inlet_concentration: float | None = None,
    initial_concentration: float = 0.0,
) -> CheckResult:
    """The balance of the paper case, or of the same slot with another inlet or initial
    (uniform) concentration: a dilute suspension must inject, and balance, too."""
    case = paper_case(reynolds)
    case.name = "mass"
    for name, value in (
        ("endTime", end_time),
        ("writeInterval", end_time / 4),
        ("cellsX", cells[0]),
        ("cellsY", cells[1]),
        ("initialConcentration", initial_concentration),
    ):
        case.set(name, value)
    if inlet_concentration is not None:
        case.set("inletConcentration", inlet_concentration)
    case_dir = run_check_case(case, method, workdir)
    if method == "mppic":
        return _mppic_balance(case, case_dir, reynolds)

    times = time_names(case_dir)
    columns = CONCENTRATION.balance
    last = read_balance(case_dir).iloc[-1]
    t, cum_in, cum_out = last["time"], last[columns.injected], last[columns.left]
    if not np.isclose(t, float(times[-1])):
        raise HarnessError(
            f"mass check: the balance file ends at t = {t}, the fields at "
            f"{times[-1]} ({case_dir}): the run did not finish writing"
        )
    net = cum_in - cum_out
    # The aperture does not change in time; the solver writes it expanded.
    grid = read_grid(case_dir)
    aperture = read_field(case_dir, times[-1], "aperture", grid)
    change = metrics.inventory(
        read_field(case_dir, times[-1], "C", grid), grid, aperture
    ) - metrics.inventory(read_field(case_dir, times[0], "C", grid), grid, aperture)
    p = case.parameters
    injected = p["inletVelocity"] * p["height"] * p["aperture"] * p["inletConcentration"] * t
    if injected <= 0:
        raise HarnessError(
            "mass check: the case injects nothing (inletConcentration or "
            "inletVelocity is 0): there is no balance to check"
        )
    result = CheckResult.relative(
        "mass", method, net, change, TOLERANCE[method], "m^3", case_dir=str(case_dir)
    )
    injection_error = abs(cum_in - injected) / injected
    result.passed = result.passed and injection_error <= TOLERANCE[method]
    result.details = {
        "time": float(t),
        "proppant_in": float(cum_in),
        "proppant_out": float(cum_out),
        "inventory_change": change,
        "injected_expected": injected,
        "injection_rel_error": injection_error,
        "mass_in_kg": float(cum_in) * p["rhoParticle"],
        "mass_out_kg": float(cum_out) * p["rhoParticle"],
        "reynolds": reynolds,
    }
    return result


def _mppic_balance(case: Case, case_dir: Path, reynolds: float) -> CheckResult:
    p = case.parameters
    grid = read_grid(case_dir)
    times = time_names(case_dir)
    outside = 0
    for name in times[1:]:
        xy = read_cloud(case_dir, name).positions[:, :2]
        tol = 1e-9 * max(grid.length, grid.height)
        outside += int(
            np.sum(
                (xy[:, 0] < -tol)
                | (xy[:, 0] > grid.length + tol)
                | (xy[:, 1] < -tol)
                | (xy[:, 1] > grid.height + tol)
            )
        )
    columns = MPPIC.balance
    assert columns.parcels and columns.max_fraction  # the MP-PIC balance has both
    last = read_balance(case_dir).iloc[-1]
    t, mass_in_slot_solver, injected = last["time"], last[columns.in_slot], last[columns.injected]
    n_parcels, max_alpha, escaped = (
        last[columns.parcels],
        last[columns.max_fraction],
        float(last[columns.left]),
    )
    in_slot = read_cloud(case_dir, times[-1]).particle_volume() * p["rhoParticle"]
    # through the inlet, and the initial suspension (its parcels are injected at t = 0)
    expected_injected = (
        p["inletVelocity"] * p["height"] * p["aperture"] * p["inletConcentration"] * t
        + p["initialConcentration"] * p["length"] * p["height"] * p["aperture"]
    ) * p["rhoParticle"]
    result = CheckResult.relative(
        "mass",
        "mppic",
        in_slot + escaped,
        injected,
        TOLERANCE["mppic"],
        "kg",
        case_dir=str(case_dir),
    )
    injection_error = abs(injected - expected_injected) / expected_injected
    result.passed = result.passed and injection_error <= TOLERANCE["mppic"] and outside == 0
    result.details = {
        "measured_is": "mass of the written parcels + mass escaped through the outlet",
        "time": float(t),
        "mass_in_slot": in_slot,
        "mass_in_slot_solver": mass_in_slot_solver,
        "mass_escaped": escaped,
        "mass_injected": float(injected),
        "injected_expected": expected_injected,
        "injection_rel_error": injection_error,
        "parcels": int(n_parcels),
        "parcels_outside_walls": outside,
        "max_particle_fraction": float(max_alpha),
        "reynolds": reynolds,
    }
    return result
