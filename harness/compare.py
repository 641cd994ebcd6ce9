"""Compare finished cases: measure each at every written time, the difference between two,
and write the results folder the report is built from.

out_dir/results/ holds summary.json (labels, per-case status and metadata, parameters, grid,
versions, metric definitions, the paper's numbers beside ours), metrics.csv (one row per label
and written time), difference.csv (two finished cases), bank_profile.csv (final time) and
fields.npz (the particle fraction of every label and time, keyed "label@time").
"""

from __future__ import annotations

import json
import platform
import time as clock
from dataclasses import dataclass, field
from importlib import metadata as importlib_metadata
from pathlib import Path

import numpy as np
import pandas as pd

from . import metrics
from .errors import HarnessError
from .fields import (PARTICLE_FRACTION, Grid, escaped_mass, parameters, read_balance,
                     read_field, read_grid, time_names)
from .render import SOLVERS

METHOD_OF_SOLVER = {solver: method for method, solver in SOLVERS.items()}
DISPLAY = {"concentration": "concentration", "mppic": "MP-PIC"}

#: Zeng & Li (2020), Section 3. Case II (Re 100) at 4 s: "the relative length of top and
#: bottom slurry fronts ... is 0.5 and 0.4 m". Read as the top and the bottom front positions
#: (as the project's issue does) or as the spread bottom - top of each method (concentration
#: 0.5 m, MP-PIC 0.4 m: the sentence follows "the gravity convection is a bit severe[r]" for
#: the concentration approach); the report shows both readings.
PAPER_CASE_II = {"reynolds": 100.0, "time": 4.0, "top_front": 0.5, "bottom_front": 0.4,
                 "front_spread": {"concentration": 0.5, "mppic": 0.4}}
#: Hindered settling speed at C = 0.2, d = 0.6 mm (Section 3) [m/s] by Reynolds number.
PAPER_SETTLING = {1000.0: 0.0532, 100.0: 0.0118, 10.0: 0.00128}


@dataclass
class CaseData:
    """One finished (or failed) case, read back from its folder."""

    label: str
    case_dir: Path
    method: str
    status: str = "ok"
    message: str = ""
    log_tail: list[str] = field(default_factory=list)
    runtime_s: float | None = None
    grid: Grid | None = None
    params: dict = field(default_factory=dict)
    fractions: dict[str, np.ndarray] = field(default_factory=dict)  # time name -> (ny, nx)
    aperture: np.ndarray | float = 0.0  # w per cell [m]; constant in time
    balance: np.ndarray | None = None
    parcels: int | None = None

    @property
    def ok(self) -> bool:
        return self.status == "ok" and bool(self.fractions)

    @property
    def times(self) -> list[str]:
        return list(self.fractions)

    @property
    def threshold(self) -> float:
        return metrics.slurry_threshold(float(self.params.get("inletConcentration", 0.0)),
                                        float(self.params.get("initialConcentration", 0.0)))


def method_of(case_dir: Path) -> str:
    from foamlib import FoamFile

    control = Path(case_dir) / "system" / "controlDict"
    if not control.is_file():
        raise HarnessError(f"{control} not found: not an OpenFOAM case folder")
    solver = str(FoamFile(control)["application"])
    if solver not in METHOD_OF_SOLVER:
        raise HarnessError(f"{case_dir} runs {solver}; the harness compares "
                           f"{', '.join(METHOD_OF_SOLVER)} cases")
    return METHOD_OF_SOLVER[solver]


def load(case_dir: Path, label: str | None = None, status: str = "ok", message: str = "",
         log_tail: list[str] | None = None, runtime_s: float | None = None) -> CaseData:
    """Read a case's written particle fractions (all times after 0) and its balance."""
    case_dir = Path(case_dir)
    method = method_of(case_dir)
    data = CaseData(label or DISPLAY[method], case_dir, method, status, message,
                    list(log_tail or []), runtime_s)
    data.params = {k: _plain(v) for k, v in dict(parameters(case_dir)).items()}
    data.grid = read_grid(case_dir)
    if status != "ok":
        return data
    name = PARTICLE_FRACTION[method]
    for t in time_names(case_dir):
        if float(t) <= 0 or not (case_dir / t / name).is_file():
            continue
        data.fractions[t] = read_field(case_dir, t, name, data.grid)
    if not data.fractions:
        data.status, data.message = "failed", f"no {name} field written in {case_dir}"
        return data
    # The concentration solver writes its aperture field (it may vary along the slot).
    last = data.times[-1]
    data.aperture = (read_field(case_dir, last, "aperture", data.grid)
                     if (case_dir / last / "aperture").is_file() else data.grid.aperture)
    try:
        data.balance = read_balance(case_dir)
    except HarnessError:
        data.balance = None
    if method == "mppic" and data.balance is not None:
        data.parcels = int(data.balance[-1][3])
    return data


def _plain(value):
    """A dictionary value as JSON-ready Python (vectors as lists)."""
    if isinstance(value, (bool, int, float, str)):
        return value
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return str(value)


def _balance_at(data: CaseData, t: float) -> tuple[float, float]:
    """(injected particle volume [m3], balance error) at time t from the solver's balance."""
    b = data.balance
    if b is None or b.size == 0:
        return float("nan"), float("nan")
    row = b[int(np.argmin(np.abs(b[:, 0] - t)))]
    if data.method == "concentration":  # time, inventory, in, out, error [m3]
        injected = float(row[2])
        return injected, float(row[4] / injected) if injected > 0 else float("nan")
    rho_p = float(data.params["rhoParticle"])  # time, massInSlot, massInjected, ... [kg]
    injected = float(row[2]) / rho_p
    error = float("nan")
    if np.isclose(row[0], b[-1, 0]) and row[2] > 0:  # the escaped mass is known at the end
        error = (row[1] + escaped_mass(data.case_dir) - row[2]) / row[2]
    return injected, float(error)


def measure_case(data: CaseData) -> pd.DataFrame:
    rows = []
    ccp = float(data.params["closePacking"])
    for t, c in data.fractions.items():
        row = {"label": data.label, "time": float(t)}
        row.update(metrics.measure(c, data.grid, ccp, data.threshold, data.aperture))
        row["injected"], row["balance_error"] = _balance_at(data, float(t))
        rows.append(row)
    return pd.DataFrame(rows)


def difference_table(a: CaseData, b: CaseData) -> pd.DataFrame:
    if a.grid != b.grid:
        raise HarnessError(f"{a.label} ({a.grid.nx} x {a.grid.ny}) and {b.label} "
                           f"({b.grid.nx} x {b.grid.ny}) are on different grids")
    ccp = float(a.params["closePacking"])
    rows = []
    for t in a.times:
        match = [u for u in b.times if np.isclose(float(u), float(t))]
        if match:
            rows.append({"time": float(t), **metrics.difference(
                a.fractions[t], b.fractions[match[0]], ccp, a.threshold)})
    return pd.DataFrame(rows)


def _versions() -> dict[str, str]:
    from .openfoam import Toolchain

    try:
        harness_version = importlib_metadata.version("proppant-harness")
    except importlib_metadata.PackageNotFoundError:
        harness_version = "unknown"
    return {"openfoam": Toolchain.locate().version(), "harness": harness_version,
            "python": platform.python_version()}


def _reynolds(params: dict) -> float | None:
    try:
        return (float(params["rhoFluid"]) * float(params["inletVelocity"])
                * float(params["aperture"]) / float(params["muFluid"]))
    except (KeyError, ZeroDivisionError, ValueError):
        return None


def paper_rows(cases: list[CaseData], table: pd.DataFrame) -> list[dict]:
    """The paper's stated numbers beside ours, where the case is one of the paper's."""
    from .closures import Closures

    re = _reynolds(cases[0].params)
    if re is None:
        return []
    rows = []
    for paper_re, speed in PAPER_SETTLING.items():
        if np.isclose(re, paper_re, rtol=1e-6):
            slip = Closures.from_dictionary(cases[0].params).hindered_slip(0.2)
            rows.append({"quantity": f"hindered settling speed at C = 0.2 (Re {paper_re:g}; "
                                     "the closure both methods use)",
                         "paper": f"{speed:g}", "ours": {c.label: slip for c in cases},
                         "unit": "m/s"})
    if not np.isclose(re, PAPER_CASE_II["reynolds"], rtol=1e-6) or not len(table):
        return rows

    def at_end(label: str, key: str) -> float | None:
        sel = table[(table.label == label) & np.isclose(table.time, PAPER_CASE_II["time"])]
        return float(sel[key].iloc[0]) if len(sel) else None

    for key, text in (("top_front", "top slurry front at 4 s"),
                      ("bottom_front", "bottom slurry front at 4 s")):
        rows.append({"quantity": f"case II (Re 100): {text} (reading 1)",
                     "paper": f"{PAPER_CASE_II[key]:g}",
                     "ours": {c.label: at_end(c.label, key) for c in cases}, "unit": "m"})
    spread = {}
    for c in cases:
        top, bottom = at_end(c.label, "top_front"), at_end(c.label, "bottom_front")
        spread[c.label] = None if top is None or bottom is None else bottom - top
    paper = ", ".join(f"{DISPLAY[m]} {v:g}" for m, v in PAPER_CASE_II["front_spread"].items())
    rows.append({"quantity": "case II (Re 100): bottom front - top front at 4 s (reading 2)",
                 "paper": paper, "ours": spread, "unit": "m"})
    return rows


def write_results(cases: list[CaseData], out_dir: Path, title: str) -> Path:
    """Measure, compare and write out_dir/results/; returns that folder."""
    if not cases:
        raise HarnessError("nothing to compare")
    labels = [c.label for c in cases]
    if len(set(labels)) != len(labels):
        raise HarnessError(f"labels must differ: {labels}")
    results = Path(out_dir) / "results"
    results.mkdir(parents=True, exist_ok=True)
    finished = [c for c in cases if c.ok]

    table = pd.concat([measure_case(c) for c in finished], ignore_index=True) if finished \
        else pd.DataFrame(columns=["label", "time"])
    table.to_csv(results / "metrics.csv", index=False)
    diff = pd.DataFrame()
    if len(finished) == 2:
        diff = difference_table(*finished)
        diff.to_csv(results / "difference.csv", index=False)
    elif (results / "difference.csv").exists():
        (results / "difference.csv").unlink()
    profiles = []
    for c in finished:
        last = c.times[-1]
        height = metrics.bank_height_profile(c.fractions[last], c.grid,
                                             float(c.params["closePacking"]))
        profiles.append(pd.DataFrame({"label": c.label, "x": c.grid.x, "height": height}))
    (pd.concat(profiles, ignore_index=True) if profiles
     else pd.DataFrame(columns=["label", "x", "height"])).to_csv(
        results / "bank_profile.csv", index=False)
    np.savez_compressed(results / "fields.npz", **{f"{c.label}@{t}": c.fractions[t]
                                                   for c in finished for t in c.times})

    grid = cases[0].grid
    summary = {
        "title": title,
        "created": clock.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "labels": labels,
        "cases": {c.label: {"case_dir": str(c.case_dir), "method": c.method,
                            "solver": SOLVERS[c.method], "status": c.status,
                            "message": c.message, "log_tail": c.log_tail,
                            "runtime_s": c.runtime_s, "parcels": c.parcels}
                  for c in cases},
        "parameters": {**cases[0].params, "reynolds": _reynolds(cases[0].params)},
        "grid": {"length": grid.length, "height": grid.height, "nx": grid.nx, "ny": grid.ny,
                 "close_packing": float(cases[0].params["closePacking"])},
        "versions": _versions(),
        "definitions": metrics.DEFINITIONS,
        "paper": paper_rows(cases, table),
    }
    (results / "summary.json").write_text(json.dumps(summary, indent=2, default=_json_default))
    return results


def _json_default(value):
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
