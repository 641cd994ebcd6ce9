"""One finished (or failed) case read back from its folder: its method, parameters, grid,
every written particle-fraction field and the solver's balance."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from foamlib import FoamFile

from ..case.methods import Method, by_solver
from ..case.ports import injected_concentration, injects_proppant, inlets_from_parameters
from ..errors import HarnessError
from . import classes as proppant_classes
from . import metrics
from .fields import (
    Grid,
    parameters,
    read_balance,
    read_field,
    read_grid,
    read_parcel_load,
    time_names,
)


@dataclass
class CaseData:
    label: str
    case_dir: Path
    method: Method
    status: str = "ok"
    message: str = ""
    log_tail: list[str] = field(default_factory=list)
    runtime_s: float | None = None
    grid: Grid | None = None
    params: dict[str, Any] = field(default_factory=dict)
    fractions: dict[str, np.ndarray] = field(default_factory=dict)  # time name -> (ny, nx)
    aperture: np.ndarray | float = 0.0  # w per cell [m]; constant in time
    balance: pd.DataFrame | None = None
    #: a parallel MP-PIC run's load imbalance at each written time (fields.read_parcel_load)
    load: pd.DataFrame | None = None
    #: proppant classes (results/classes.py): class name -> time name -> (ny, nx)
    class_fractions: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "ok" and bool(self.fractions)

    @property
    def times(self) -> list[str]:
        return list(self.fractions)

    @property
    def close_packing(self) -> float:
        return float(self.params["closePacking"])

    @property
    def threshold(self) -> float:
        return metrics.slurry_threshold(
            injected_concentration(self.params),
            float(self.params.get("initialConcentration", 0.0)),
        )

    @property
    def parcels(self) -> int | None:
        column = self.method.balance.parcels
        if column is None or self.balance is None or self.balance.empty:
            return None
        return int(self.balance[column].iloc[-1])

    @property
    def ranks(self) -> int:
        """The MPI ranks the solver ran on."""
        return int(self.params.get("numberOfSubdomains", 1))

    @property
    def parcel_imbalance(self) -> dict[str, Any] | None:
        """The busiest rank's parcels over the mean per rank, averaged over the steps with
        parcels (`mean`), weighted by their parcels (`weighted`: the busiest rank's
        parcel-steps over the mean rank's, what the imbalance costs the cloud stage, where
        the first steps' few parcels count for little) and at its worst (`max`; 1:
        balanced); with the solver's load imbalance of each
        write interval (`load`) and the times it stopped to be re-split (`rebalanced_at`);
        None for a serial or parcel-free run."""
        column, total = self.method.balance.rank_parcels, self.method.balance.parcels
        b = self.balance
        if self.ranks < 2 or column is None or total is None or b is None or column not in b:
            return None
        held = b[b[total] > 0]
        if held.empty:
            return None
        ratio = held[column] * self.ranks / held[total]
        found: dict[str, Any] = {
            "mean": float(ratio.mean()),
            "weighted": float(held[column].sum() * self.ranks / held[total].sum()),
            "max": float(ratio.max()),
        }
        if self.load is not None and not self.load.empty:
            stops = self.load[self.load["rebalance"] > 0]
            found["load"] = [float(x) for x in self.load["loadImbalance"]]
            found["rebalanced_at"] = [float(x) for x in stops["time"]]
        return found

    def require_grid(self) -> Grid:
        if self.grid is None:
            raise HarnessError(f"{self.case_dir}: no grid read")
        return self.grid


def method_of(case_dir: Path) -> Method:
    control = Path(case_dir) / "system" / "controlDict"
    if not control.is_file():
        raise HarnessError(f"{control} not found: not an OpenFOAM case folder")
    return by_solver(str(FoamFile(control)["application"]))


def _plain(value: Any) -> Any:
    """A dictionary value as JSON-ready Python (vectors as lists)."""
    if isinstance(value, (bool, int, float, str)):
        return value
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return str(value)


def load(
    case_dir: Path,
    label: str | None = None,
    status: str = "ok",
    message: str = "",
    log_tail: list[str] | None = None,
    runtime_s: float | None = None,
) -> CaseData:
    """Read a case's written particle fractions (all times after 0) and its balance."""
    case_dir = Path(case_dir)
    method = method_of(case_dir)
    data = CaseData(
        label or method.label, case_dir, method, status, message, list(log_tail or []), runtime_s
    )
    data.params = {k: _plain(v) for k, v in dict(parameters(case_dir)).items()}
    grid = data.grid = read_grid(case_dir)
    if status != "ok":
        return data
    name = method.fraction_field
    for t in time_names(case_dir):
        path = case_dir / t / name
        if float(t) <= 0 or not path.is_file():
            continue
        problem = _field_problem(case_dir, t, name, grid, data)
        if problem:
            data.status, data.message = "failed", problem
            data.fractions = {}
            return data
    if not data.fractions:
        data.status, data.message = "failed", f"no {name} field written in {case_dir}"
        return data
    # The concentration solver writes its aperture field (it may vary along the slot).
    last = data.times[-1]
    data.aperture = (
        read_field(case_dir, last, "aperture", grid)
        if (case_dir / last / "aperture").is_file()
        else grid.aperture
    )
    try:
        data.balance = read_balance(case_dir)
    except HarnessError:
        data.balance = None
    try:
        data.load = read_parcel_load(case_dir)
    except HarnessError:
        data.load = None
    missing = _missing_proppant(data)
    if missing:
        data.status, data.message, data.fractions = "failed", missing, {}
        return data
    classes = proppant_classes.case_classes(data.params)
    if classes:
        data.class_fractions = proppant_classes.class_fields(
            case_dir, method.lagrangian, classes, data.times, grid, data.aperture
        )
    return data


def _field_problem(case_dir: Path, t: str, name: str, grid: Grid, data: CaseData) -> str:
    """Read one written fraction field into data; what is wrong with it, or ''."""
    path = case_dir / t / name
    if path.stat().st_size == 0:
        return f"field {name} at t = {t} s is empty ({path}): was the disk full?"
    try:
        values = read_field(case_dir, t, name, grid)
    except HarnessError as exc:
        return f"field {name} at t = {t} s ({path}): {exc}"
    except Exception as exc:  # a truncated or garbled file: foamlib's parse error
        return f"field {name} at t = {t} s ({path}) cannot be read: {type(exc).__name__}: {exc}"
    bad = ~np.isfinite(values)
    if bad.any():
        return (
            f"field {name} at t = {t} s ({path}) has {int(bad.sum())} non-finite values "
            "(NaN or inf): the solver diverged"
        )
    data.fractions[t] = values
    return ""


def _missing_proppant(data: CaseData) -> str:
    """A case that should hold proppant but whose solver put none in: '' if fine."""
    p = data.params
    if data.balance is None or data.balance.empty:
        return ""
    injected = float(data.balance[data.method.balance.injected].iloc[-1])
    mesh = data.case_dir / "constant" / "polyMesh" / "boundary"
    has_inlet = mesh.is_file() and ("inlet" in mesh.read_text() or bool(inlets_from_parameters(p)))
    expected = float(p.get("initialConcentration", 0)) > 0 or (has_inlet and injects_proppant(p))
    if expected and injected <= 0 and all(float(c.max()) == 0 for c in data.fractions.values()):
        return (
            f"{data.method.solver} put no proppant into the slot although the case injects "
            "some (every parcel it made was dropped?): the results would describe clear "
            "fluid"
        )
    return ""
