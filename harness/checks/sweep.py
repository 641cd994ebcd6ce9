"""`harness sweep`: both methods over a list of Reynolds numbers, run side by side up to the
number of cores, then the method difference against Re and the Re where it crosses
DIFFERENCE_THRESHOLD.

The paper states that the concentration approach is good enough below Re of about 100; the
sweep answers where, for a stated threshold on the area-weighted mean |C - alpha_p| at the
end time, with an uncertainty from a grid study of that difference (relative GCI, Roache).
"""

from __future__ import annotations

import copy
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..case.case import Case
from ..report.blocks import Figure, Table, Text, fmt
from ..report.figures import DPI, pyplot
from ..report.page import Section, write_page
from ..report.thumbnails import gallery
from ..results.ensemble import CI
from ..results.metrics import DEFINITIONS
from .study import (
    DIFFERENCE_METRIC,
    DIFFERENCE_THRESHOLD,
    GRIDS,
    final_difference,
    folder_name,
    grid_study,
    run_reynolds,
)


def crossing(re: np.ndarray, values: np.ndarray, threshold: float) -> float | None:
    """The smallest Re where values first rise through threshold (log-linear between the
    bracketing Re); None if they never do."""
    order = np.argsort(re)
    re, values = np.asarray(re, float)[order], np.asarray(values, float)[order]
    if values[0] >= threshold:
        return float(re[0]) if len(re) else None
    for k in range(len(re) - 1):
        a, b = values[k], values[k + 1]
        if a < threshold <= b:
            f = (threshold - a) / (b - a)
            return float(math.exp(math.log(re[k]) + f * (math.log(re[k + 1]) - math.log(re[k]))))
    return None


@dataclass
class SweepResult:
    table: pd.DataFrame
    threshold: float
    crossover: float | None
    crossover_range: tuple[float | None, float | None]
    relative_uncertainty: float | None
    uncertainty_source: str
    failed: list[float] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d["table"] = self.table.to_dict(orient="records")
        return d


def combined_uncertainty(table: pd.DataFrame, grid: float | None) -> np.ndarray | None:
    """Relative uncertainty of the difference at each Re: the grid study's (one number) and
    an ensemble's 95 % half-width over its mean (per Re), added in quadrature; None when
    there is neither."""
    half = f"{DIFFERENCE_METRIC}{CI}"
    spread = (table[half] / table[DIFFERENCE_METRIC]).to_numpy() if half in table else None
    if spread is not None and not np.isfinite(spread).any():
        spread = None
    if grid is None and spread is None:
        return None
    g = grid or 0.0
    s = np.nan_to_num(spread) if spread is not None else 0.0
    return np.sqrt(g**2 + s**2) * np.ones(len(table))


def analyse_sweep(
    table: pd.DataFrame,
    threshold: float = DIFFERENCE_THRESHOLD,
    relative_uncertainty: float | None = None,
    source: str = "",
) -> SweepResult:
    ok = table.dropna(subset=[DIFFERENCE_METRIC])
    re, d = ok.reynolds.to_numpy(), ok[DIFFERENCE_METRIC].to_numpy()
    cross = crossing(re, d, threshold) if len(ok) else None
    band: tuple[float | None, float | None] = (None, None)
    u = combined_uncertainty(ok, relative_uncertainty)
    if u is not None and len(ok):
        # the upper curve crosses first (lower Re), the lower one last
        band = (crossing(re, d * (1 + u), threshold), crossing(re, d * (1 - u), threshold))
    failed = [float(r) for r in table.reynolds[table[DIFFERENCE_METRIC].isna()]]
    return SweepResult(table, threshold, cross, band, relative_uncertainty, source, failed)


def ensemble_half_width(table: pd.DataFrame) -> np.ndarray | None:
    """The seed ensembles' 95 % half-width of the difference at each Re; None without."""
    half = f"{DIFFERENCE_METRIC}{CI}"
    if half not in table:
        return None
    h = table[half].to_numpy(dtype=float)
    return h if np.isfinite(h).any() else None


def crossover_band(result: SweepResult) -> tuple[float, float] | None:
    """The span the crossover's uncertainty shades: crossover_range, with an end whose curve
    never crosses inside the sweep put at the swept range's edge (the band is open there);
    None without an uncertainty or a crossing."""
    lo, hi = result.crossover_range
    swept = result.table.dropna(subset=[DIFFERENCE_METRIC]).reynolds
    if (lo is None and hi is None) or swept.empty:
        return None
    return (
        float(lo) if lo is not None else float(swept.min()),
        float(hi) if hi is not None else float(swept.max()),
    )


def _grid_source(result: SweepResult) -> str:
    return "given" if result.uncertainty_source.startswith("given") else "grid-study"


def caption(result: SweepResult) -> str:
    """What draw shows, in the order of its legend."""
    t = result.table.dropna(subset=[DIFFERENCE_METRIC])
    parts = ["Method difference against Re, log scale"]
    if result.relative_uncertainty:
        parts.append(
            f"bars: the {_grid_source(result)} relative uncertainty "
            f"(±{result.relative_uncertainty:.2g})"
        )
    if ensemble_half_width(t) is not None:
        parts.append("shaded around the curve: the seed ensembles' 95 % confidence interval")
    parts.append(f"dashed: the threshold {result.threshold:g}")
    if result.crossover is not None:
        parts.append(f"red line: the crossover, Re {result.crossover:.3g}")
    band = crossover_band(result)
    if band is not None:
        open_end = (
            " (open: its upper end is beyond the swept Re)"
            if result.crossover_range[1] is None
            else ""
        )
        parts.append(
            f"red span: the crossover's range, Re {band[0]:.3g} to {band[1]:.3g}{open_end}, "
            "the uncertainties in quadrature"
        )
    return "; ".join(parts) + "."


def draw(result: SweepResult, path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    t = result.table.dropna(subset=[DIFFERENCE_METRIC]).sort_values("reynolds")
    d = t[DIFFERENCE_METRIC].to_numpy()
    # the bars are the grid study's alone: the ensembles' part has its own band below
    err = d * result.relative_uncertainty if result.relative_uncertainty else None
    ax.errorbar(
        t.reynolds,
        d,
        yerr=err,
        marker="o",
        capsize=3,
        label="smoothed mean |C - alpha_p| at the end",
    )
    half = ensemble_half_width(t)
    if half is not None:
        ax.fill_between(
            t.reynolds, d - half, d + half, color="C0", alpha=0.2, label="95 % CI (seeds)"
        )
    ax.axhline(result.threshold, color="grey", ls="--", label=f"threshold {result.threshold:g}")
    if result.crossover is not None:
        ax.axvline(result.crossover, color="C3", label=f"crossover Re {result.crossover:.3g}")
    band = crossover_band(result)
    if band is not None:
        ax.axvspan(*band, color="C3", alpha=0.15, label="crossover uncertainty")
    if len(t):
        ax.set_xscale("log")
    else:  # no Re has both methods finished: say so instead of an empty log axis
        ax.text(
            0.5,
            0.5,
            "no Reynolds number has both methods finished",
            ha="center",
            va="center",
            transform=ax.transAxes,
        )
    ax.set_xlabel("Re = rho_f U w / mu_f")
    ax.set_ylabel("method difference [-]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def _range_text(result: SweepResult) -> str:
    """The crossover's range for the page's text; there is one with a grid study, with seed
    ensembles or with both."""
    lo, hi = result.crossover_range
    if lo is None and hi is None:
        return ""
    relative = (
        f"relative {result.relative_uncertainty:.2g}, "
        if result.relative_uncertainty is not None
        else ""
    )
    upper = fmt(hi) if hi is not None else "beyond the swept range"
    return (
        f", between Re {fmt(lo)} and {upper} with its uncertainty "
        f"({relative}{result.uncertainty_source})"
    )


def write(result: SweepResult, out_dir: Path, title: str) -> Path:
    out_dir = Path(out_dir)
    result.table.to_csv(out_dir / "sweep.csv", index=False)
    (out_dir / "sweep.json").write_text(json.dumps(result.to_json(), indent=2, default=float))
    figure = draw(result, out_dir / "sweep.png")
    cols = [
        "reynolds",
        DIFFERENCE_METRIC,
        "mean_abs_difference",
        "bank_mean_abs_difference",
        "suspended_mean_abs_difference",
    ]
    cols += [c for c in result.table.columns if c.startswith(("top_front", "bottom_front"))]
    table = Table(
        cols, [[fmt(r.get(c)) for c in cols] for r in result.table.to_dict(orient="records")]
    )
    text = (
        f"Crossover (method difference rises through {result.threshold:g}): "
        + (
            f"Re = {result.crossover:.3g}"
            if result.crossover is not None
            else "not within the swept range"
        )
        + _range_text(result)
        + "."
    )
    secs = [
        Section(
            "Method difference against Re",
            [
                Text(
                    f"{DIFFERENCE_METRIC}: {DEFINITIONS[DIFFERENCE_METRIC]}, at the last common "
                    f"written time; threshold {result.threshold:g} (10 % of the paper's inlet "
                    "concentration)."
                ),
                Text(text),
                Figure(figure, caption(result), "sweep.png"),
                table,
            ],
        )
    ]
    if result.failed:
        secs.append(
            Section(
                "Runs without a comparison",
                [
                    Text(
                        "Re "
                        + ", ".join(f"{r:g}" for r in result.failed)
                        + ": a method failed or hung; see its folder's report."
                    )
                ],
            )
        )
    # every swept Re by name, a thumbnail for each that finished, each linked to its report
    runs = {f"Re {r:g}": out_dir / folder_name(r) for r in result.table.reynolds}
    secs.append(Section("Per-Re reports", [gallery(runs, out_dir)]))
    return write_page(out_dir, title, secs)


def sweep(
    base: Case,
    reynolds: list[float],
    out_dir: Path,
    quiet: bool = False,
    watchdog: float = 300.0,
    relative_uncertainty: float | None = None,
    uncertainty_source: str = "",
    threshold: float = DIFFERENCE_THRESHOLD,
    seeds: int = 1,
) -> tuple[SweepResult, Path]:
    outcomes = run_reynolds(base, reynolds, out_dir, quiet, watchdog, seeds)
    rows = []
    for re, outcome in outcomes.items():
        rows.append({"reynolds": re, **final_difference(outcome.run_dir)})
    table = pd.DataFrame(rows)
    if DIFFERENCE_METRIC not in table:
        table[DIFFERENCE_METRIC] = np.nan
    result = analyse_sweep(table, threshold)
    if relative_uncertainty is None:
        relative_uncertainty, uncertainty_source = grid_uncertainty(
            base, result, out_dir / "grid-study", quiet, watchdog
        )
    elif not uncertainty_source:
        uncertainty_source = "given"
    if seeds > 1:
        uncertainty_source += (
            f"{'; ' if uncertainty_source else ''}the {seeds}-seed "
            "ensembles' 95 % half-widths, in quadrature"
        )
    if relative_uncertainty or seeds > 1:
        result = analyse_sweep(table, threshold, relative_uncertainty, uncertainty_source)
    return result, write(result, out_dir, f"Reynolds sweep: {base.name}")


def grid_uncertainty(
    base: Case, result: SweepResult, out_dir: Path, quiet: bool, watchdog: float
) -> tuple[float | None, str]:
    """Relative GCI of the method difference from a three-grid study at the swept Re nearest
    the crossover (the middle one if there is none)."""
    ok = result.table.dropna(subset=[DIFFERENCE_METRIC])
    if ok.empty:
        return None, "no finished comparison"
    res = ok.reynolds.to_numpy()
    target = result.crossover if result.crossover is not None else float(np.median(res))
    re = float(res[np.argmin(np.abs(np.log(res) - math.log(target)))])
    case = copy.deepcopy(base)
    case.set_reynolds(re)
    study = [
        s
        for s in grid_study(
            case, GRIDS["full"], case.parameters["endTime"], out_dir, quiet, watchdog
        )
        if s["method"] == "difference"
    ]
    if not study or "gci_fine" not in study[0]:
        return None, f"grid study at Re {re:g} failed"
    grids = ", ".join(study[0]["grids"])
    return float(study[0]["gci_fine"]), f"GCI of a grid study at Re {re:g} ({grids})"
