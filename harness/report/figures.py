"""The figures of a run report, drawn from a results folder alone (results.store), and
the matplotlib set-up every report figure uses."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..results.ensemble import CI
from ..results.remap import on_common_grid
from ..results.store import Results
from .blocks import fmt

DPI = 110
#: Colour maps of every fraction and difference picture (static figures, the time explorer,
#: the animation): RdBu_r from 0 to close packing is white at cp/2, blue fluid and red bank
#: as in the paper.
FRACTION_CMAP = "RdBu_r"
DIFFERENCE_CMAP = "PuOr_r"
#: The paper's Figures 3-5 show t = 1, 2, 3, 4 s.
PAPER_TIMES = (1.0, 2.0, 3.0, 4.0)
#: name -> caption of every figure of a run report, in page order.
CAPTIONS = {
    "fields": "Particle volume fraction, one row per method, columns at four times spread "
    "over the run (t = 1, 2, 3, 4 s in the paper's cases, as its Figures 3-5; blue: fluid, "
    "white: suspension, red: bank).",
    "difference": "Difference of the two methods' fractions at common times (on the coarser "
    "of their grids in each direction where their meshes differ).",
    "fronts": "Slurry fronts against time: solid = top front, dashed = bottom front; shaded, "
    "the 95 % confidence band of an ensemble's mean.",
    "bank_profile": "Bank height along the slot at each method's final time: steps, the bank "
    "cells per column; lines, the area-equivalent packed height.",
    "class_fields": "Proppant classes: each class's particle volume fraction at each "
    "method's final time, one row per method, one column per class.",
    "bank_composition": "Proppant classes: each class's share of the bank along the slot at "
    "each method's final time (solid: the first method, dashed: the second; a colour per "
    "class).",
    "laboratory": "What slot experiments measure, against time: the bank's length along the "
    "bottom (solid), the bank's area (dashed) and the suspension's area (dotted), each over "
    "the slot's length or area (definitions under Metrics); open markers, a laboratory "
    "experiment's measurements where the case names one.",
}
#: The laboratory figure's series: metric -> line style.
LAB_SERIES = {"bank_length_norm": "-", "bank_area_norm": "--", "suspended_area_norm": ":"}
#: ... and the marker of each measured series.
LAB_MARKERS = {"bank_length_norm": "o", "bank_area_norm": "s", "suspended_area_norm": "^"}


def target_times(last: float, paper: bool = False) -> list[float]:
    """Four evenly spaced times ending at the last written time; a paper case that runs to
    4 s or longer shows t = 1, 2, 3, 4 s like the paper's figures."""
    if paper and last >= PAPER_TIMES[-1] * (1 - 1e-6):
        return list(PAPER_TIMES)
    return [last * k / 4 for k in (1, 2, 3, 4)]


def nearest_times(names: list[str], targets: list[float]) -> list[str]:
    """The written time name nearest to each target, never t = 0 (the initial field)."""
    usable = [n for n in names if float(n) > 0] or list(names)
    return [min(usable, key=lambda n: abs(float(n) - t)) for t in targets]


def panel_times(
    fields: dict[str, dict[str, np.ndarray]], paper: bool = False
) -> dict[str, list[str]]:
    if not fields:
        return {}
    last = max(float(t) for times in fields.values() for t in times)
    targets = target_times(last, paper)
    return {lb: nearest_times(list(times), targets) for lb, times in fields.items()}


def common_panel_times(
    fields: dict[str, dict[str, np.ndarray]], a: str, b: str, paper: bool = False
) -> list[str]:
    common = [t for t in fields[a] if t in fields[b]]
    if not common:
        return []
    return nearest_times(common, target_times(max(float(t) for t in common), paper))


def pyplot() -> Any:
    """matplotlib's pyplot drawing into files only (no display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def label_colour(res: Results, label: str) -> Any:
    # one colour per label, the same in every figure
    plt = pyplot()
    return plt.get_cmap("tab10")(res.labels.index(label) % 10)


def _extent(res: Results, shape: tuple[int, int]) -> list[float]:
    length = float(res.grid.get("length", shape[1]))
    height = float(res.grid.get("height", shape[0]))
    return [0.0, length, 0.0, height]


def _panel_grid(nrows: int, ncols: int) -> tuple[Any, Any, Any]:
    """A figure of nrows x ncols slot panels (the slot is 4:1) with room for one colour bar."""
    plt = pyplot()
    width, height = 3.4 * ncols + 1.0, 0.75 + 1.05 * nrows
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(width, height), squeeze=False, sharex=True, sharey=True
    )
    # fixed margins in inches, not a layout engine: constrained layout took half of the
    # report's drawing time (a second per figure of panels)
    fig.subplots_adjust(
        left=0.6 / width,
        right=1 - 0.85 / width,  # the colour bar's ticks and label
        bottom=0.45 / height,
        top=1 - 0.25 / height,
        wspace=0.12,
        hspace=0.3 / 1.05 * nrows / max(nrows - 1, 1) if nrows > 1 else 0.2,
    )
    return plt, fig, axes


def _label_panel_axes(axes: Any) -> None:
    for ax in axes[-1, :]:
        ax.set_xlabel("x [m]")
    for ax in axes[:, 0]:
        ax.set_ylabel("y [m]")


def save(plt: Any, fig: Any, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def fraction_panel(ax: Any, res: Results, c: np.ndarray) -> Any:
    """One slot panel of a particle fraction. RdBu_r from 0 to close packing is white at
    cp/2: blue fluid, red bank, as the paper."""
    return ax.imshow(
        c,
        origin="lower",
        extent=_extent(res, c.shape),
        cmap=FRACTION_CMAP,
        vmin=0.0,
        vmax=res.close_packing,
        interpolation="nearest",
        aspect="equal",
    )


def draw_fields(res: Results, path: Path) -> Path | None:
    """Figures 3-5 of the paper: one row per finished label, columns t ~ 1, 2, 3, 4 s."""
    times = panel_times(res.fields, bool(res.summary.get("paper_case")))
    if not times:
        return None
    plt, fig, axes = _panel_grid(len(times), 4)
    for row, (label, names) in enumerate(times.items()):
        for col, name in enumerate(names):
            ax = axes[row, col]
            im = fraction_panel(ax, res, res.fields[label][name])
            ax.set_title(f"{label}, t = {name} s", fontsize=10)
    _label_panel_axes(axes)
    fig.colorbar(im, ax=axes, label="particle volume fraction", shrink=0.9, fraction=0.03, pad=0.02)
    return save(plt, fig, path)


def draw_difference(res: Results, path: Path) -> Path | None:
    """(first label - second label) at common written times, on the coarser of the two grids
    in each direction (as difference.csv); only with two finished labels."""
    if len(res.fields) != 2:
        return None
    a, b = res.fields
    names = common_panel_times(res.fields, a, b, bool(res.summary.get("paper_case")))
    if not names:
        return None
    cp = res.close_packing
    plt, fig, axes = _panel_grid(1, len(names))
    for col, name in enumerate(names):
        fa, fb = on_common_grid(res.fields[a][name], res.fields[b][name])
        d = fa - fb
        ax = axes[0, col]
        im = ax.imshow(
            d,
            origin="lower",
            extent=_extent(res, d.shape),
            cmap=DIFFERENCE_CMAP,
            vmin=-cp,
            vmax=cp,
            interpolation="nearest",
            aspect="equal",
        )
        ax.set_title(f"{a} − {b}, t = {name} s", fontsize=10)
    _label_panel_axes(axes)
    fig.colorbar(im, ax=axes, label="fraction difference", shrink=0.9, fraction=0.03, pad=0.02)
    return save(plt, fig, path)


def _band(ax: Any, df: Any, x: str, key: str, colour: Any) -> None:
    """An ensemble's 95 % confidence band around its mean, where the table has one."""
    half = f"{key}{CI}"
    if half in df and np.isfinite(df[half]).any():
        ax.fill_between(
            df[x], df[key] - df[half], df[key] + df[half], color=colour, alpha=0.2, linewidth=0
        )


def time_series_figure(
    res: Results,
    lines: dict[str, tuple[str, str]],
    ylabel: str,
    top: float,
    extra: Any = None,
    size: tuple[float, float] = (7, 4),
) -> tuple[Any, Any, Any] | None:
    """(plt, fig, ax) of metrics against time, one colour per label, one style per metric
    (key -> (style, legend name)), with an ensemble's 95 % bands; extra(ax) draws anything
    more. None when no label has the metrics."""
    series = [(lb, res.rows_for(res.metrics, lb)) for lb in res.labels]
    series = [(lb, df) for lb, df in series if not df.empty and all(k in df for k in lines)]
    if not series:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=size, layout="constrained")
    for label, df in series:
        colour = label_colour(res, label)
        for key, (style, name) in lines.items():
            ax.plot(df["time"], df[key], style, color=colour, label=f"{label}, {name}")
            _band(ax, df, "time", key, colour)
    if extra is not None:
        extra(ax)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.set_ylim(0, top)
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small" if len(lines) > 2 else None)
    return plt, fig, ax


def _time_series(
    res: Results,
    path: Path,
    lines: dict[str, tuple[str, str]],
    ylabel: str,
    top: float,
    extra: Any = None,
) -> Path | None:
    drawn = time_series_figure(res, lines, ylabel, top, extra)
    if drawn is None:
        return None
    plt, fig, _ = drawn
    return save(plt, fig, path)


def draw_fronts(res: Results, path: Path) -> Path | None:
    """Top (solid) and bottom (dashed) slurry fronts against time, one colour per label."""
    return _time_series(
        res,
        path,
        {"top_front": ("-", "top"), "bottom_front": ("--", "bottom")},
        "front position x [m]",
        float(res.grid.get("length", 1.0)) * 1.02,
    )


def draw_laboratory(res: Results, path: Path) -> Path | None:
    """The normalised bank length, bank area and suspended area against time, and a
    laboratory experiment's measurements where the case names one."""
    rows = (res.summary.get("experiment") or {}).get("rows") or []

    def measured(ax: Any) -> None:
        for key, marker in LAB_MARKERS.items():
            points = [(r["time"], r["measured"]) for r in rows if r["metric"] == key]
            if points:
                t, v = zip(*points, strict=True)
                ax.plot(t, v, marker, color="black", fillstyle="none", label=f"measured, {key}")

    return _time_series(
        res,
        path,
        {key: (style, key) for key, style in LAB_SERIES.items()},
        "fraction of the slot's length or area",
        1.02,
        measured,
    )


def draw_bank_profile(res: Results, path: Path) -> Path | None:
    """Bank height against x at each label's final time."""
    series = [(lb, res.rows_for(res.bank_profile, lb)) for lb in res.labels]
    series = [(lb, df.sort_values("x")) for lb, df in series if not df.empty]
    if not series:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.2), layout="constrained")
    for label, df in series:
        colour = label_colour(res, label)
        # the cell count per column as steps (the cells), the area-equivalent height as a line
        ax.plot(
            df["x"],
            df["height"],
            "-",
            drawstyle="steps-mid",
            color=colour,
            alpha=0.5,
            label=f"{label}, bank cells{_final_time_suffix(res, label)}",
        )
        if "height_equivalent" in df:
            ax.plot(
                df["x"],
                df["height_equivalent"],
                "-",
                color=colour,
                label=f"{label}, area-equivalent",
            )
            _band(ax, df, "x", "height_equivalent", colour)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("bank height [m]")
    if "length" in res.grid:
        ax.set_xlim(0, float(res.grid["length"]))
    top = max(
        float(df[[c for c in ("height", "height_equivalent") if c in df]].max().max())
        for _, df in series
    )
    ax.set_ylim(0, max(top * 1.15, 1e-3) if not math.isnan(top) else 1.0)
    ax.grid(alpha=0.3)
    ax.legend()
    return save(plt, fig, path)


def draw_class_fields(res: Results, path: Path) -> Path | None:
    """Each class's fraction at each label's final time (proppant classes only)."""
    rows = [(lb, res.class_fields[lb]) for lb in res.labels if res.class_fields.get(lb)]
    if not rows:
        return None
    names = list(rows[0][1])
    plt, fig, axes = _panel_grid(len(rows), len(names))
    for r, (label, fields) in enumerate(rows):
        for k, name in enumerate(names):
            ax = axes[r, k]
            im = fraction_panel(ax, res, fields[name])
            ax.set_title(f"{label}, {name}{_final_time_suffix(res, label)}", fontsize=10)
    _label_panel_axes(axes)
    fig.colorbar(
        im, ax=axes, label="class particle volume fraction", shrink=0.9, fraction=0.03, pad=0.02
    )
    return save(plt, fig, path)


def draw_bank_composition(res: Results, path: Path) -> Path | None:
    """Each class's share of the bank against x, per label (proppant classes only)."""
    shares = [c for c in res.bank_profile.columns if str(c).startswith("share.")]
    series = [(lb, res.rows_for(res.bank_profile, lb)) for lb in res.labels]
    series = [(lb, df.sort_values("x")) for lb, df in series if not df.empty]
    if not shares or not series:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.2), layout="constrained")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (label, df) in enumerate(series):
        for j, column in enumerate(shares):
            ax.plot(
                df["x"],
                df[column],
                "-" if k == 0 else "--",
                color=colours[j % len(colours)],
                label=f"{column.removeprefix('share.')}, {label}",
            )
    ax.set_xlabel("x [m]")
    ax.set_ylabel("share of the bank [-]")
    ax.set_ylim(0, 1)
    if "length" in res.grid:
        ax.set_xlim(0, float(res.grid["length"]))
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    return save(plt, fig, path)


def _final_time_suffix(res: Results, label: str) -> str:
    df = res.rows_for(res.metrics, label)
    return f", t = {fmt(df['time'].iloc[-1])} s" if not df.empty else ""


def draw_figures(res: Results, figures: Path) -> dict[str, Path]:
    figures.mkdir(parents=True, exist_ok=True)
    for name in CAPTIONS:
        # a rebuild must not keep a figure that no longer applies (e.g. a stale difference map)
        (figures / f"{name}.png").unlink(missing_ok=True)
    drawers = {
        "fields": draw_fields,
        "difference": draw_difference,
        "fronts": draw_fronts,
        "bank_profile": draw_bank_profile,
        "class_fields": draw_class_fields,
        "bank_composition": draw_bank_composition,
        "laboratory": draw_laboratory,
    }
    drawn = {name: drawers[name](res, figures / f"{name}.png") for name in CAPTIONS}
    return {name: p for name, p in drawn.items() if p is not None}
