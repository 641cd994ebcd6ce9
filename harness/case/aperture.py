"""The fracture aperture w(x, y): uniform, linear along x or y, or a table on a grid.

caseParameters says which (apertureProfile, apertureAxis, apertureEnd); a table's grid is
written to constant/apertureTable from a case file's CSV (aperture_table). Both solvers
evaluate the same profile at their cell and face centres (solvers/proppantModels/aperture/
slotAperture.C); aperture_at is its Python mirror, and the measurements read the aperture
field the solvers write. The mesh thickness stays `aperture` (the nominal aperture): the
local w enters as the ratio w / aperture.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import pandas as pd

from ..errors import HarnessError

#: The columns of an aperture CSV: one row per grid point, in metres.
CSV_COLUMNS = ("x", "y", "aperture")
#: A table's grid must reach the slot's edges to this fraction of a cell.
EDGE_TOLERANCE = 1e-9
#: The largest table the harness writes into a dictionary (points).
MAX_POINTS = 1_000_000


@dataclass
class ApertureTable:
    """w on the grid x (nx) by y (ny): w[j, i] at (x[i], y[j])."""

    x: np.ndarray
    y: np.ndarray
    w: np.ndarray
    source: str = ""

    def at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Bilinear in each grid cell; the edge values beyond the grid."""
        x = np.clip(np.asarray(x, dtype=float), self.x[0], self.x[-1])
        y = np.clip(np.asarray(y, dtype=float), self.y[0], self.y[-1])
        i = np.clip(np.searchsorted(self.x, x, side="right") - 1, 0, len(self.x) - 2)
        j = np.clip(np.searchsorted(self.y, y, side="right") - 1, 0, len(self.y) - 2)
        fx = (x - self.x[i]) / (self.x[i + 1] - self.x[i])
        fy = (y - self.y[j]) / (self.y[j + 1] - self.y[j])
        w = self.w
        return (
            (1 - fx) * (1 - fy) * w[j, i]
            + fx * (1 - fy) * w[j, i + 1]
            + (1 - fx) * fy * w[j + 1, i]
            + fx * fy * w[j + 1, i + 1]
        )


class Case(Protocol):
    """What the aperture rules read of a harness.case.case.Case (no import: a cycle)."""

    parameters: dict[str, Any]
    aperture_table: ApertureTable | None
    ports: list[Any]
    regions: list[Any]
    closed: bool
    periodic: bool


def load_aperture_csv(path: Path) -> ApertureTable:
    """A CSV with the columns x, y, aperture [m] holding every point of a rectangular
    grid (at least 2 x 2) once, in any order."""
    where = f"aperture table {path}"
    try:
        frame = pd.read_csv(path)
    except FileNotFoundError:
        raise HarnessError(f"{where} not found") from None
    except (OSError, UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise HarnessError(f"{where} cannot be read as CSV: {exc}") from None
    frame.columns = [str(c).strip() for c in frame.columns]
    missing = [c for c in CSV_COLUMNS if c not in frame.columns]
    if missing:
        raise HarnessError(
            f"{where}: needs the columns {', '.join(CSV_COLUMNS)} (metres); it lacks "
            f"{', '.join(missing)} (it has {', '.join(map(str, frame.columns)) or 'none'})"
        )
    values = frame[list(CSV_COLUMNS)].apply(pd.to_numeric, errors="coerce")
    bad = values.index[~np.isfinite(values.to_numpy()).all(axis=1)]
    if len(bad):
        raise HarnessError(
            f"{where}: row {int(bad[0]) + 2} holds a value that is not a finite number"
        )
    if len(values) > MAX_POINTS:
        raise HarnessError(f"{where}: {len(values)} points, at most {MAX_POINTS}")
    if values.duplicated(["x", "y"]).any():
        row = int(values.index[values.duplicated(["x", "y"])][0]) + 2
        raise HarnessError(f"{where}: row {row} repeats a point (x, y) given before")
    grid = values.pivot(index="y", columns="x", values="aperture")
    if grid.shape[0] < 2 or grid.shape[1] < 2:
        raise HarnessError(
            f"{where}: needs at least 2 distinct x and 2 distinct y (a grid), got "
            f"{grid.shape[1]} x {grid.shape[0]}"
        )
    if grid.isna().to_numpy().any():
        raise HarnessError(
            f"{where}: the points are not a full rectangular grid ({len(values)} points for "
            f"{grid.shape[1]} distinct x and {grid.shape[0]} distinct y)"
        )
    w = grid.to_numpy(dtype=float)
    if (w <= 0).any():
        raise HarnessError(f"{where}: every aperture must be > 0 m (the smallest is {w.min():g})")
    return ApertureTable(
        grid.columns.to_numpy(dtype=float), grid.index.to_numpy(dtype=float), w, str(path)
    )


def aperture_at(case: Case, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """w [m] at the points (x, y) of the case's slot."""
    p = case.parameters
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    profile = p["apertureProfile"]
    if profile == "uniform":
        return np.full(np.broadcast(x, y).shape, float(p["aperture"]))
    if profile == "linear":
        along, span = (x, p["length"]) if p["apertureAxis"] == "x" else (y, p["height"])
        s = np.clip(along / float(span), 0.0, 1.0)
        w0, w1 = float(p["aperture"]), float(p["apertureEnd"])
        return w0 + (w1 - w0) * s
    if case.aperture_table is None:
        raise HarnessError("apertureProfile table needs a table (a case file's aperture_table)")
    return case.aperture_table.at(x, y)


def aperture_range(case: Case) -> tuple[float, float]:
    """The smallest and largest aperture over the slot [m]."""
    p = case.parameters
    if p["apertureProfile"] == "uniform":
        return float(p["aperture"]), float(p["aperture"])
    if p["apertureProfile"] == "linear":
        ends = (float(p["aperture"]), float(p["apertureEnd"]))
        return min(ends), max(ends)
    if case.aperture_table is None:
        return float(p["aperture"]), float(p["aperture"])
    return float(case.aperture_table.w.min()), float(case.aperture_table.w.max())


def inlet_aperture_uniform(case: Case) -> bool:
    """Whether w is the same over the whole inlet (the left wall)."""
    p = case.parameters
    if p["apertureProfile"] == "uniform":
        return True
    if p["apertureProfile"] == "linear":
        return p["apertureAxis"] == "x" or p["apertureEnd"] == p["aperture"]
    if case.aperture_table is None:
        return True
    y = np.linspace(0.0, float(p["height"]), 101)
    w = case.aperture_table.at(np.zeros_like(y), y)
    return bool(np.all(w == float(p["aperture"])))


def check_aperture(case: Case, methods: tuple[str, ...] = ()) -> None:
    """Refuse a profile no method can run: a table profile without its table, a table
    that misses part of the slot, a grain wider than the narrowest aperture; and what is
    not built for a varying aperture (ports; MP-PIC's initial suspension and an inlet
    whose aperture varies, whose parcels would not follow w)."""
    p = case.parameters
    profile = p["apertureProfile"]
    table = case.aperture_table
    if profile == "table" and table is None:
        raise HarnessError(
            "apertureProfile table needs the aperture grid: give aperture_table = "
            "'<file>.csv' in the case file (columns x, y, aperture in m)"
        )
    if table is not None and profile != "table":
        raise HarnessError(
            f"the case file gives an aperture_table but apertureProfile is {profile}; set "
            "apertureProfile = 'table' to use it (or drop the table)"
        )
    if profile == "table" and table is not None:
        tol_x = EDGE_TOLERANCE * float(p["length"])
        tol_y = EDGE_TOLERANCE * float(p["height"])
        if (
            table.x[0] > tol_x
            or table.x[-1] < float(p["length"]) - tol_x
            or table.y[0] > tol_y
            or table.y[-1] < float(p["height"]) - tol_y
        ):
            raise HarnessError(
                f"aperture table {table.source}: its grid x [{table.x[0]:g}, {table.x[-1]:g}]"
                f" m, y [{table.y[0]:g}, {table.y[-1]:g}] m must cover the slot x [0, "
                f"{float(p['length']):g}] m, y [0, {float(p['height']):g}] m"
            )
    if profile != "uniform":
        _check_not_built(case, methods or ("concentration", "mppic"))
    low, _ = aperture_range(case)
    if float(p["dParticle"]) >= low:
        raise HarnessError(
            f"dParticle = {float(p['dParticle']):g} m must be smaller than the narrowest "
            f"aperture of the {profile} profile, {low:g} m (a grain must fit in the fracture)"
        )


def _check_not_built(case: Case, methods: tuple[str, ...]) -> None:
    profile = case.parameters["apertureProfile"]
    if case.ports:
        raise HarnessError(
            f"apertureProfile {profile} with [[ports]] is not supported yet (the ports' flow "
            "conditions set the flux of the mesh, not of the gap): use the uniform aperture "
            "with ports, or the paper's inlet and outlet with a varying aperture"
        )
    if "mppic" not in methods:
        return
    p = case.parameters
    if p["initialConcentration"] > 0 or case.regions:
        raise HarnessError(
            f"apertureProfile {profile}: MP-PIC's initial suspension (initialConcentration, "
            "[[regions]]) is placed for the uniform aperture; with a varying aperture run "
            "it from a clear slot, or use --method concentration"
        )
    injects = not case.closed and not case.periodic and p["inletConcentration"] > 0
    if injects and not inlet_aperture_uniform(case):
        raise HarnessError(
            f"apertureProfile {profile}: the aperture varies over the inlet (the left wall), "
            "and MP-PIC injects its parcels evenly over the inlet's faces, not in proportion "
            "to w; use apertureAxis x (w = aperture at the inlet) for MP-PIC, or --method "
            "concentration"
        )


def table_entries(table: ApertureTable) -> dict[str, str]:
    """constant/apertureTable's entries as OpenFOAM lists: x, y and the apertures row by
    row (y outer, x inner)."""

    def foam_list(values: np.ndarray) -> str:
        return f"{len(values)}(" + " ".join(f"{v:.12g}" for v in values) + ")"

    return {"x": foam_list(table.x), "y": foam_list(table.y), "w": foam_list(table.w.ravel())}
