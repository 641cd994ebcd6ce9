"""The results folder of a comparison, written once and read back by the report:

out_dir/results/
  summary.json       labels, per-case status and metadata, parameters, grid (and each
                     label's nx, ny: grids), versions, metric definitions, the paper's
                     numbers beside ours, each label's final metrics and written times;
                     versioned (schema_version), its schema in summary.schema.json
  metrics.csv        one row per label and written time (results.measure; with proppant
                     classes also <class>.<metric>, results/classes.py)
  difference.csv     two finished cases: metrics.difference at their common times, on
                     the coarser of their grids
  bank_profile.csv   the bank height along the slot at each label's final time (and with
                     proppant classes each class's share of the bank, share.<class>)
  fields.npz         the particle fraction of every label and time, keyed "label@time"
  class_fields.npz   with proppant classes: each class's fraction at each label's final
                     time, keyed "label@class"
"""

from __future__ import annotations

import json
import platform
import time as clock
import zipfile
from dataclasses import dataclass, field
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import experiments, paper
from ..errors import HarnessError
from ..toolchain import Toolchain
from . import classes, metrics
from .ensemble import Ensemble, aggregate
from .measure import Measured, difference_table, measure_case

#: summary.json's layout version: raised whenever a key changes meaning or goes away
#: (adding a key keeps it). Its JSON Schema is SCHEMA_FILE.
SUMMARY_SCHEMA_VERSION = 2
SCHEMA_FILE = Path(__file__).with_name("summary.schema.json")


def versions() -> dict[str, str]:
    try:
        harness_version = importlib_metadata.version("proppant-harness")
    except importlib_metadata.PackageNotFoundError:
        harness_version = "unknown"
    return {
        "openfoam": Toolchain.locate().version(),
        "harness": harness_version,
        "python": platform.python_version(),
    }


def _json_default(value: Any) -> Any:
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def _profile(c: Measured) -> pd.DataFrame:
    """The bank height along the slot at the final time (an ensemble: mean and 95 %)."""
    if isinstance(c, Ensemble):
        return aggregate([_profile(m) for m in c.finished], c.label, keys=("x",))
    grid, last = c.require_grid(), c.fractions[c.times[-1]]
    shares = classes.bank_composition(
        last, {name: f[c.times[-1]] for name, f in c.class_fractions.items()}, c.close_packing
    )
    return pd.DataFrame(
        {
            "label": c.label,
            "x": grid.x,
            "height": metrics.bank_height_profile(last, grid, c.close_packing),
            "height_equivalent": metrics.equivalent_height_profile(last, grid, c.close_packing),
            **shares,
        }
    )


def _strict(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_strict(v) for v in value]
    return _number_or_none(value)


def summary_json(summary: dict[str, Any]) -> str:
    """summary as strict JSON (NaN and infinities as null), as summary.json holds it."""
    return json.dumps(_strict(summary), indent=2, default=_json_default, allow_nan=False)


def _number_or_none(value: Any) -> Any:
    # strict JSON has no NaN: a metric that is undefined (no bank yet) is null
    if isinstance(value, (float, np.floating)) and not np.isfinite(value):
        return None
    return value.item() if isinstance(value, (np.floating, np.integer)) else value


def final_metrics(table: pd.DataFrame, labels: list[str]) -> dict[str, dict[str, Any]]:
    """Each label's metrics at its last written time (an ensemble's mean and its
    <metric>_ci95 half-widths), NaN as null."""
    out: dict[str, dict[str, Any]] = {}
    if table.empty or "label" not in table:
        return out
    for label in labels:
        rows = table[table["label"] == label].sort_values("time")
        if rows.empty:
            continue
        last = rows.iloc[-1].drop(labels=["label"])
        out[label] = {str(k): _number_or_none(v) for k, v in last.items()}
    return out


def _case_summary(c: Measured) -> dict[str, Any]:
    entry: dict[str, Any] = {
        "case_dir": str(c.case_dir),
        "method": c.method.key,
        "solver": c.method.solver,
        "status": c.status,
        "message": c.message,
        "log_tail": c.log_tail,
        "runtime_s": c.runtime_s,
        "parcels": c.parcels,
        "ranks": getattr(c, "ranks", 1),
        "parcel_imbalance": getattr(c, "parcel_imbalance", None),
    }
    if isinstance(c, Ensemble):
        entry["seeds"] = c.seeds
        entry["members"] = [
            {
                "seed": seed,
                "case_dir": str(m.case_dir),
                "status": m.status,
                "message": m.message,
                "parcels": m.parcels,
            }
            for seed, m in zip(c.seeds, c.members, strict=True)
        ]
    return entry


def write_results(cases: list[Measured], out_dir: Path, title: str) -> pd.DataFrame:
    """Measure, compare and write out_dir/results/; returns the metrics table written."""
    if not cases:
        raise HarnessError("nothing to compare")
    labels = [c.label for c in cases]
    if len(set(labels)) != len(labels):
        raise HarnessError(f"labels must differ: {labels}")
    results = Path(out_dir) / "results"
    results.mkdir(parents=True, exist_ok=True)
    finished = [c for c in cases if c.ok]

    table = (
        pd.concat([measure_case(c) for c in finished], ignore_index=True)
        if finished
        else pd.DataFrame(columns=["label", "time"])
    )
    table.to_csv(results / "metrics.csv", index=False)
    difference = difference_table(*finished) if len(finished) == 2 else pd.DataFrame()
    if len(finished) == 2:
        difference.to_csv(results / "difference.csv", index=False)
    else:
        (results / "difference.csv").unlink(missing_ok=True)
    profiles = [_profile(c) for c in finished]
    (
        pd.concat(profiles, ignore_index=True)
        if profiles
        else pd.DataFrame(columns=["label", "x", "height", "height_equivalent"])
    ).to_csv(results / "bank_profile.csv", index=False)
    arrays: dict[str, Any] = {f"{c.label}@{t}": c.fractions[t] for c in finished for t in c.times}
    np.savez_compressed(results / "fields.npz", **arrays)
    # proppant classes: each class's fraction at each label's final time
    class_arrays: dict[str, Any] = {
        f"{c.label}@{name}": fields[c.times[-1]]
        for c in finished
        for name, fields in getattr(c, "class_fractions", {}).items()
    }
    if class_arrays:
        np.savez_compressed(results / "class_fields.npz", **class_arrays)
    else:
        (results / "class_fields.npz").unlink(missing_ok=True)

    grid = cases[0].require_grid()
    params = cases[0].params
    summary = {
        "schema_version": SUMMARY_SCHEMA_VERSION,
        "title": title,
        "created": clock.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "labels": labels,
        "cases": {c.label: _case_summary(c) for c in cases},
        "parameters": {**params, "reynolds": paper.reynolds_of(params)},
        "grid": {
            "length": grid.length,
            "height": grid.height,
            "nx": grid.nx,
            "ny": grid.ny,
            "close_packing": cases[0].close_packing,
        },
        # each label's own mesh (the methods may run on different ones)
        "grids": {c.label: {"nx": c.grid.nx, "ny": c.grid.ny} for c in cases if c.grid},
        "versions": versions(),
        "definitions": {
            **metrics.DEFINITIONS,
            **(
                classes.DEFINITIONS
                if any(getattr(c, "class_fractions", None) for c in finished)
                else {}
            ),
        },
        "proppant_classes": [vars(k) for k in classes.case_classes(params)],
        "paper_case": paper.is_paper_case(params),
        "experiment": {
            "key": str(params.get("experiment", "")),
            "source": experiments.EXPERIMENTS[str(params["experiment"])].source,
            "rows": experiments.comparison_rows(str(params["experiment"]), table, labels),
        }
        if str(params.get("experiment", "")) in experiments.EXPERIMENTS
        else None,
        "paper": paper.run_rows(params, {c.label: c.method.key for c in cases}, table),
        # what a script wants without parsing the CSVs
        "final": final_metrics(table, labels),
        "final_difference": _final_difference(difference),
        "written_times": {c.label: [float(t) for t in c.times] for c in finished},
    }
    (results / "summary.json").write_text(summary_json(summary))
    return table


def _final_difference(table: pd.DataFrame) -> dict[str, Any] | None:
    """The methods' difference at their last common time (None with one method)."""
    if table.empty:
        return None
    last = table.sort_values("time").iloc[-1]
    return {str(k): _number_or_none(v) for k, v in last.items()}


@dataclass
class Results:
    """A results folder read back."""

    summary: dict[str, Any]
    metrics: pd.DataFrame
    difference: pd.DataFrame
    bank_profile: pd.DataFrame
    #: label -> {time name: (ny, nx) array}, in summary label order, finished labels only.
    fields: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    #: label -> {proppant class: (ny, nx) array at the label's final time}
    class_fields: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    @property
    def labels(self) -> list[str]:
        return list(self.summary.get("labels") or self.summary.get("cases", {}).keys())

    def case(self, label: str) -> dict[str, Any]:
        return dict(self.summary.get("cases", {}).get(label, {}))

    @property
    def grid(self) -> dict[str, Any]:
        return dict(self.summary.get("grid", {}))

    @property
    def grids(self) -> dict[str, dict[str, Any]]:
        """Each label's mesh (nx, ny); none in results folders written before it was kept."""
        return dict(self.summary.get("grids") or {})

    @property
    def close_packing(self) -> float:
        return float(self.grid.get("close_packing", 0.6))

    def rows_for(self, table: pd.DataFrame, label: str) -> pd.DataFrame:
        """One label's rows of a table, in time order."""
        if table.empty or "label" not in table:
            return pd.DataFrame()
        rows = table[table["label"] == label]
        return rows.sort_values("time") if "time" in rows else rows


def load_results(results: Path) -> Results:
    """Read a results folder, refusing one that is missing pieces or corrupt (the report
    must never be built from half of it)."""
    path = Path(results) / "summary.json"
    if not path.is_file():
        raise HarnessError(
            f"no {path}: this is not a finished run folder (summary.json is "
            f"written by `harness run` / `harness compare`)"
        )
    try:
        summary = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise HarnessError(f"{path} is not valid JSON ({e}); rerun the comparison") from None
    if (
        not isinstance(summary, dict)
        or not isinstance(summary.get("labels"), list)
        or not isinstance(summary.get("cases"), dict)
    ):
        raise HarnessError(
            f"{path} is not a harness summary (no labels and cases); rerun the comparison"
        )
    finished = [
        lb
        for lb in summary["labels"]
        if isinstance(summary["cases"].get(lb), dict) and summary["cases"][lb].get("status") == "ok"
    ]
    folder = path.parent
    res = Results(
        summary,
        _read_csv(folder / "metrics.csv", required=bool(finished)),
        _read_csv(folder / "difference.csv", required=len(finished) == 2),
        _read_csv(folder / "bank_profile.csv", required=bool(finished)),
    )
    for name, table in (("metrics.csv", res.metrics), ("bank_profile.csv", res.bank_profile)):
        if finished and not {"label"} <= set(table.columns):
            raise HarnessError(f"{folder / name} has no label column; rerun the comparison")
        missing = [lb for lb in finished if table.empty or lb not in set(table["label"])]
        if missing:
            raise HarnessError(
                f"{folder / name} has no rows for {', '.join(missing)} (a "
                "truncated file?); rerun the comparison"
            )
    res.fields = _read_fields(folder / "fields.npz", res.labels)
    res.class_fields = _read_keyed_fields(folder / "class_fields.npz")
    missing = [lb for lb in finished if lb not in res.fields]
    if missing:
        raise HarnessError(
            f"{folder / 'fields.npz'} holds no fields of {', '.join(missing)}; rerun the comparison"
        )
    return res


def _read_csv(path: Path, required: bool) -> pd.DataFrame:
    # A missing table is normal where no case needs it (difference.csv with one label).
    if not path.is_file():
        if required:
            raise HarnessError(f"{path} is missing; rerun the comparison")
        return pd.DataFrame()
    try:
        return pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise HarnessError(f"{path} cannot be read ({exc}); rerun the comparison") from None


def _read_keyed_fields(path: Path) -> dict[str, dict[str, np.ndarray]]:
    """An npz of 2-D fields keyed "label@name" (a time or a proppant class), as
    label -> name -> field; none when the file is absent."""
    found: dict[str, dict[str, np.ndarray]] = {}
    if not path.is_file():
        return found
    try:
        with np.load(path, allow_pickle=False) as npz:
            for key in npz.files:
                label, _, name = key.rpartition("@")
                values = np.asarray(npz[key], dtype=float)
                if values.ndim != 2:
                    raise ValueError(f"{key} is not a 2-D field")
                found.setdefault(label, {})[name] = values
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise HarnessError(
            f"{path} is not a valid fields file ({exc}); rerun the comparison"
        ) from None
    return found


def _read_fields(path: Path, labels: list[str]) -> dict[str, dict[str, np.ndarray]]:
    found = _read_keyed_fields(path)
    # summary order, times in numeric order
    return {
        lb: dict(sorted(found[lb].items(), key=lambda kv: float(kv[0])))
        for lb in labels
        if lb in found
    }


def load_summary(results: Path) -> dict[str, Any]:
    """summary.json of a results folder as the current schema has it: a folder written
    before version 2 gets its final metrics and written times from metrics.csv and
    fields.npz (what `harness report --json` prints)."""
    res = load_results(results)
    summary = dict(res.summary)
    if summary.get("schema_version") == SUMMARY_SCHEMA_VERSION:
        return summary
    summary["schema_version"] = SUMMARY_SCHEMA_VERSION
    summary["final"] = final_metrics(res.metrics, res.labels)
    summary["final_difference"] = _final_difference(res.difference)
    summary["written_times"] = {lb: [float(t) for t in times] for lb, times in res.fields.items()}
    return summary
