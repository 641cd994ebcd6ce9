"""Proppant classes in a finished case, measured the same way for both methods: each
class's particle fraction field (the concentration method's C.<class>; MP-PIC's parcels of
the class, told apart by their grain and density, binned into the cells), and where each
class ends up: its inventory, how much of it lies in the bank, its share of the bank, the
centre of its bank along the slot, and the bank's composition column by column.

Metric columns are `<class>.<metric>` in metrics.csv and `share.<class>` in
bank_profile.csv; the difference between the methods per class is
`<class>.mean_abs_difference` and `<class>.smoothed_mean_abs_difference`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import metrics
from .fields import Grid, read_cloud, read_field

#: The metrics of a class at one time (column suffixes).
CLASS_METRICS = ("inventory", "bank_volume", "banked_fraction", "bank_share", "bank_centre_x")
DEFINITIONS = {
    "<class>.inventory": "the class's particle volume in the slot [m3]",
    "<class>.bank_volume": "its particle volume in the bank's cells [m3]",
    "<class>.banked_fraction": "its bank volume over its inventory: how much of it has settled",
    "<class>.bank_share": "its share of the bank's particle volume (the bank's composition)",
    "<class>.bank_centre_x": "the centre of its bank volume along the slot [m]",
}


@dataclass(frozen=True)
class ClassInfo:
    name: str
    diameter: float  # m
    density: float  # kg/m^3
    fraction: float  # share of the proppant volume


def case_classes(params: dict[str, Any]) -> list[ClassInfo]:
    """The classes of a case from its caseParameters (the <class>Diameter, <class>Density
    and <class>Fraction macros, in the file's order); [] for one proppant."""
    names = [
        key[: -len("Fraction")]
        for key in params
        if key.endswith("Fraction")
        and f"{key[: -len('Fraction')]}Diameter" in params
        and f"{key[: -len('Fraction')]}Density" in params
    ]
    return [
        ClassInfo(
            n,
            float(params[f"{n}Diameter"]),
            float(params[f"{n}Density"]),
            float(params[f"{n}Fraction"]),
        )
        for n in names
    ]


def class_fields(
    case_dir: Path,
    lagrangian: bool,
    classes: list[ClassInfo],
    times: list[str],
    grid: Grid,
    aperture: np.ndarray | float,
) -> dict[str, dict[str, np.ndarray]]:
    """class name -> time -> (ny, nx) particle fraction of that class."""
    out: dict[str, dict[str, np.ndarray]] = {k.name: {} for k in classes}
    for t in times:
        if not lagrangian:
            for k in classes:
                out[k.name][t] = read_field(case_dir, t, f"C.{k.name}", grid)
            continue
        cloud = read_cloud(case_dir, t)
        ix = np.clip((cloud.positions[:, 0] / grid.dx).astype(int), 0, grid.nx - 1)
        iy = np.clip((cloud.positions[:, 1] / grid.dy).astype(int), 0, grid.ny - 1)
        cell_volume = grid.cell_area * np.broadcast_to(aperture, (grid.ny, grid.nx))
        for k in classes:
            mine = cloud.of_class(k.diameter, k.density)
            volume = np.zeros((grid.ny, grid.nx))
            np.add.at(
                volume,
                (iy[mine], ix[mine]),
                cloud.n_particle[mine] * np.pi / 6 * cloud.diameter[mine] ** 3,
            )
            out[k.name][t] = volume / cell_volume
    return out


def class_metrics(
    total: np.ndarray,
    fields: dict[str, np.ndarray],
    grid: Grid,
    close_packing: float,
    aperture: np.ndarray | float,
) -> dict[str, float]:
    """`<class>.<metric>` of every class at one time (total: the sum of the classes)."""
    bank = metrics.bank_mask(total, close_packing)
    w = np.broadcast_to(aperture, total.shape)
    # each class's particle volume in the bank, per column [m3]
    columns = {
        name: (np.where(bank, c, 0.0) * w).sum(axis=0) * grid.cell_area
        for name, c in fields.items()
    }
    banked = float(sum(col.sum() for col in columns.values()))
    out: dict[str, float] = {}
    for name, c in fields.items():
        inventory = metrics.inventory(c, grid, aperture)
        volume = float(columns[name].sum())
        out[f"{name}.inventory"] = inventory
        out[f"{name}.bank_volume"] = volume
        out[f"{name}.banked_fraction"] = volume / inventory if inventory > 0 else np.nan
        out[f"{name}.bank_share"] = volume / banked if banked > 0 else np.nan
        out[f"{name}.bank_centre_x"] = (
            float(np.sum(columns[name] * grid.x) / volume) if volume > 0 else np.nan
        )
    return out


def bank_composition(
    total: np.ndarray, fields: dict[str, np.ndarray], close_packing: float
) -> dict[str, np.ndarray]:
    """`share.<class>` along the slot: each class's share of the bank in every column
    (NaN where the column has no bank)."""
    bank = metrics.bank_mask(total, close_packing)
    banked = np.where(bank, total, 0.0).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return {
            f"share.{name}": np.where(
                banked > 0, np.where(bank, c, 0.0).sum(axis=0) / banked, np.nan
            )
            for name, c in fields.items()
        }


def class_difference(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> dict[str, float]:
    """Per class: the mean |A - B| of its fraction over the slot, raw and 3 x 3-averaged
    (the fields already on one grid)."""
    out = {}
    for name in a:
        if name in b:
            out[f"{name}.mean_abs_difference"] = float(np.abs(a[name] - b[name]).mean())
            out[f"{name}.smoothed_mean_abs_difference"] = float(
                np.abs(metrics.box_average(a[name]) - metrics.box_average(b[name])).mean()
            )
    return out
