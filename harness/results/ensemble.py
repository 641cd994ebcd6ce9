"""MP-PIC ensembles: one case run with several random seeds (injection positions, the initial
parcels' jitter) is several samples of one random process. Every metric is measured on each
member and reported as the members' mean with the half-width of its 95 % confidence interval
(Student's t), as `<metric>_ci95` columns beside the mean."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..case.methods import Method
from ..errors import HarnessError
from .casedata import CaseData
from .fields import Grid

#: Student's t, two-sided 95 %, by degrees of freedom (1-30); above 30 the normal 1.96.
T975 = (
    12.706,
    4.303,
    3.182,
    2.776,
    2.571,
    2.447,
    2.365,
    2.306,
    2.262,
    2.228,
    2.201,
    2.179,
    2.160,
    2.145,
    2.131,
    2.120,
    2.110,
    2.101,
    2.093,
    2.086,
    2.080,
    2.074,
    2.069,
    2.064,
    2.060,
    2.056,
    2.052,
    2.048,
    2.045,
    2.042,
)
CI = "_ci95"


def t975(dof: int) -> float:
    return T975[dof - 1] if dof <= len(T975) else 1.96


def ci95(values: np.ndarray, axis: int = 0) -> np.ndarray:
    """Half-width of the 95 % confidence interval of the mean (NaN for one sample)."""
    values = np.asarray(values, dtype=float)
    n = values.shape[axis]
    if n < 2:
        return np.full(np.delete(values.shape, axis), np.nan)
    return t975(n - 1) * values.std(axis=axis, ddof=1) / math.sqrt(n)


@dataclass
class Ensemble:
    """Members of one method and case differing only in their seed; presents the members'
    mean fields where a single case's fields are read."""

    label: str
    members: list[CaseData]
    seeds: list[int]
    fractions: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.members:
            raise HarnessError("an ensemble needs members")
        ok = [m for m in self.members if m.ok]
        common = [t for t in ok[0].times if all(t in m.fractions for m in ok)] if ok else []
        self.fractions = {t: np.mean([m.fractions[t] for m in ok], axis=0) for t in common}

    # -- what a CaseData offers ------------------------------------------------------------
    @property
    def finished(self) -> list[CaseData]:
        return [m for m in self.members if m.ok]

    @property
    def method(self) -> Method:
        return self.members[0].method

    @property
    def case_dir(self) -> Path:
        return self.members[0].case_dir.parent

    @property
    def status(self) -> str:
        # the ensemble needs two finished members for a confidence interval
        return "ok" if len(self.finished) >= 2 and self.fractions else "failed"

    @property
    def message(self) -> str:
        failed = [
            f"seed {s}: {m.message}"
            for s, m in zip(self.seeds, self.members, strict=True)
            if not m.ok
        ]
        return "; ".join(failed)

    @property
    def log_tail(self) -> list[str]:
        return next((m.log_tail for m in self.members if not m.ok), [])

    @property
    def runtime_s(self) -> float | None:
        times = [m.runtime_s for m in self.members if m.runtime_s is not None]
        return float(sum(times)) if times else None

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def times(self) -> list[str]:
        return list(self.fractions)

    @property
    def grid(self) -> Grid | None:
        return self.members[0].grid

    def require_grid(self) -> Grid:
        return self.members[0].require_grid()

    @property
    def params(self) -> dict[str, Any]:
        return self.members[0].params

    @property
    def close_packing(self) -> float:
        return self.members[0].close_packing

    @property
    def threshold(self) -> float:
        return self.members[0].threshold

    @property
    def parcels(self) -> int | None:
        counts = [m.parcels for m in self.finished if m.parcels is not None]
        return round(float(np.mean(counts))) if counts else None


def aggregate(
    tables: list[pd.DataFrame], label: str, keys: tuple[str, ...] = ("time",)
) -> pd.DataFrame:
    """Mean and 95 % half-width of every numeric column over the members' tables, row by row
    (the rows are matched by keys)."""
    joined = pd.concat(tables, ignore_index=True)
    numeric = [
        c
        for c in joined.columns
        if c not in (*keys, "label") and pd.api.types.is_numeric_dtype(joined[c])
    ]
    groups = joined.groupby(list(keys), sort=True)
    mean = groups[numeric].mean()

    def half_width(column: pd.Series) -> float:
        return float(ci95(column.to_numpy()))

    half = groups[numeric].agg(half_width)
    half.columns = [f"{c}{CI}" for c in numeric]
    out = pd.concat([mean, half], axis=1).reset_index()
    out.insert(0, "label", label)
    return out
