"""Laboratory measurements the report sets beside a case's results, one record each.

A case file names one with `experiment = "<key>"`; the harness writes it into the case's
constant/caseParameters (`experiment <key>;`), so a rerun from disk still finds it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class Experiment:
    key: str
    source: str
    #: metric name (harness.results.metrics) -> (times [s], measured values)
    series: dict[str, tuple[tuple[float, ...], tuple[float, ...]]]


EXPERIMENTS = {
    "chun2020": Experiment(
        key="chun2020",
        source="Chun, Li & Wu (2020), Comprehensive experimental study of proppant "
        "transport in an inclined fracture, J. Pet. Sci. Eng. 184, 106523 (slot 1.219 m x "
        "0.3048 m x 7.62 mm, 30/50 sand, 6 gpm slickwater at 1.5 ppg); values digitised "
        "from its figures as published with GEOS's proppant slot validation "
        "(GEOS-DEV/GEOS src/docs/sphinx/advancedExamples/validationStudies/"
        "hydraulicFracture/proppantSlotTest/experiment-data*.txt)",
        series={
            "bank_length_norm": (
                (10, 12.5, 15, 17.5, 20, 22.5, 25, 27.5, 30),
                (0.55, 0.56, 0.57, 0.60, 0.63, 0.65, 0.674, 0.71, 0.748),
            ),
            "bank_area_norm": (
                (10, 12.5, 15, 17.5, 20, 22.5, 25, 27.5, 30),
                (0.10, 0.135, 0.183, 0.23, 0.273, 0.31, 0.355, 0.393, 0.424),
            ),
            "suspended_area_norm": (
                (10, 12.5, 16, 17.5, 20, 23.5, 25.4, 27.2, 29.5),
                (0.074, 0.075, 0.075, 0.073, 0.068, 0.063, 0.063, 0.069, 0.079),
            ),
        },
    ),
}


def comparison_rows(key: str, table: pd.DataFrame, labels: list[str]) -> list[dict[str, Any]]:
    """Each measured point beside each label's metric at the written time nearest to it
    (within half a write interval), for the summary and the report."""
    experiment = EXPERIMENTS.get(key)
    if experiment is None or table.empty:
        return []
    rows = []
    for metric, (times, values) in experiment.series.items():
        for t, value in zip(times, values, strict=True):
            ours: dict[str, float | None] = {}
            for label in labels:
                sel = table[table["label"] == label]
                if sel.empty or metric not in sel:
                    ours[label] = None
                    continue
                written = sel["time"].to_numpy()
                k = int(np.argmin(np.abs(written - t)))
                spacing = np.min(np.diff(np.unique(written))) if len(written) > 1 else np.inf
                near = abs(written[k] - t) <= 0.5 * spacing + 1e-9
                ours[label] = float(sel[metric].iloc[k]) if near else None
            rows.append({"metric": metric, "time": float(t), "measured": value, "ours": ours})
    return rows
