"""Measure loaded cases with the same code for both methods: the metrics of every written
time, the solver's own balance at that time, and the difference between two cases."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..errors import HarnessError
from . import classes, metrics
from .casedata import CaseData
from .ensemble import Ensemble, aggregate
from .remap import on_common_grid

#: A case measured: one run, or an ensemble of runs differing in their seed.
Measured = CaseData | Ensemble


def balance_at(data: CaseData, t: float) -> tuple[float, float]:
    """(injected particle volume [m3], relative balance error) at time t, from the
    solver's balance file (its columns named by the case's Method)."""
    b = data.balance
    if b is None or b.empty:
        return float("nan"), float("nan")
    columns = data.method.balance
    row = b.iloc[int(np.argmin(np.abs(b["time"].to_numpy() - t)))]
    # kg -> m3 of particles for the MP-PIC mass balance
    density = float(data.params["rhoParticle"]) if columns.unit == "kg" else 1.0
    injected = float(row[columns.injected]) / density
    if injected <= 0:
        return injected, float("nan")
    return injected, float(row[columns.error]) / float(row[columns.injected])


def measure_case(data: Measured) -> pd.DataFrame:
    """One row per written time: every metric of metrics.measure, injected, balance error
    (for an ensemble: the members' means and 95 % half-widths)."""
    if isinstance(data, Ensemble):
        return aggregate([measure_case(m) for m in data.finished], data.label)
    grid = data.require_grid()
    rows = []
    for t, c in data.fractions.items():
        row: dict[str, object] = {"label": data.label, "time": float(t)}
        row.update(metrics.measure(c, grid, data.close_packing, data.threshold, data.aperture))
        row["injected"], row["balance_error"] = balance_at(data, float(t))
        if data.class_fractions:
            per_class = {name: f[t] for name, f in data.class_fractions.items()}
            row.update(classes.class_metrics(c, per_class, grid, data.close_packing, data.aperture))
        rows.append(row)
    return pd.DataFrame(rows)


def check_comparable(a: Measured, b: Measured) -> None:
    """Two cases can be compared when they describe the same slot (named where it
    differs); their meshes may differ (difference_table compares on the coarser)."""
    ga, gb = a.require_grid(), b.require_grid()
    differ = [
        f"{name} {getattr(ga, name):g} vs {getattr(gb, name):g}"
        for name in ("length", "height", "aperture")
        if getattr(ga, name) != getattr(gb, name)
    ]
    if differ:
        raise HarnessError(
            f"{a.label} and {b.label} describe different slots ("
            + ", ".join(differ)
            + "); compare needs the same length, height and aperture (the meshes may differ)"
        )


def difference_table(a: Measured, b: Measured) -> pd.DataFrame:
    """metrics.difference at every time both cases wrote, on the coarser of the two grids in
    each direction (remap.py; the grids themselves when equal). Against an ensemble: the
    mean over its members, each compared with the other case, and the 95 % half-width."""
    check_comparable(a, b)
    if isinstance(b, Ensemble):
        return aggregate([difference_table(a, m) for m in b.finished], "").drop(columns="label")
    if isinstance(a, Ensemble):
        return aggregate([difference_table(m, b) for m in a.finished], "").drop(columns="label")
    rows = []
    for t in a.times:
        match = [u for u in b.times if np.isclose(float(u), float(t))]
        if match:
            fa, fb = on_common_grid(a.fractions[t], b.fractions[match[0]])
            row = {"time": float(t), **metrics.difference(fa, fb, a.close_packing, a.threshold)}
            per_class = {
                name: on_common_grid(f[t], b.class_fractions[name][match[0]])
                for name, f in a.class_fractions.items()
                if name in b.class_fractions
            }
            if per_class:
                row.update(
                    classes.class_difference(
                        {n: pair[0] for n, pair in per_class.items()},
                        {n: pair[1] for n, pair in per_class.items()},
                    )
                )
            rows.append(row)
    return pd.DataFrame(rows)


def final_row(table: pd.DataFrame, label: str) -> pd.Series | None:
    """The last written time's metrics of one label."""
    rows = table[table["label"] == label] if "label" in table else table.iloc[0:0]
    return None if rows.empty else rows.sort_values("time").iloc[-1]
