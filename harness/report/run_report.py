"""The report of a run (or of `harness compare`), built from its results folder alone: no
OpenFOAM, no re-running. out_dir/figures/*.png, out_dir/report.md (figures linked) and
out_dir/index.html (figures embedded, so the one file can be moved and opened from disk).

A label that failed or hung is in summary.json only: its message and log tail go at the top
of the report, and every figure and table is drawn from the labels that have data.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..results.ensemble import CI
from ..results.store import Results, load_results
from . import animation
from .blocks import Block, Definitions, Failure, Figure, Link, Note, Table, Text, fmt
from .explorer import explorer
from .figures import CAPTIONS, draw_figures
from .page import Section, write_page

#: metrics.csv column -> (pretty name, unit); the unit goes into the table header.
METRIC_COLUMNS = {
    "top_front": ("top front", "m"),
    "bottom_front": ("bottom front", "m"),
    "bank_area": ("bank area", "m²"),
    "bank_height_max": ("bank height, max", "m"),
    "bank_height_mean": ("bank height, mean", "m"),
    "bank_height_equivalent_max": ("bank height (area-equivalent), max", "m"),
    "bank_height_equivalent_mean": ("bank height (area-equivalent), mean", "m"),
    "bed_median_fraction": ("settled bed, median particle fraction", "-"),
    "bank_upstream_slope": ("bank upstream slope dh/dx", "-"),
    "bank_downstream_slope": ("bank downstream slope dh/dx", "-"),
    "suspended_area": ("suspended area", "m²"),
    "max_fraction": ("largest particle fraction", "-"),
    "inventory": ("inventory", "m³"),
    "injected": ("injected", "m³"),
    "balance_error": ("balance error", "-"),
}
DIFFERENCE_COLUMNS = {
    "mean_abs_difference": ("mean |A - B|, whole slot", "-"),
    "bank_mean_abs_difference": ("mean |A - B|, bank cells", "-"),
    "suspended_mean_abs_difference": ("mean |A - B|, suspended cells", "-"),
    "smoothed_mean_abs_difference": ("mean |A - B|, 3 x 3-averaged fields", "-"),
}


def _with_band(row: Any, column: str) -> str:
    """A value, with its ensemble's 95 % half-width when the table has one."""
    half = row.get(f"{column}{CI}")
    if half is None or not np.isfinite(half):
        return fmt(row.get(column))
    return f"{fmt(row.get(column))} ± {fmt(half)}"


def metrics_table(res: Results) -> Table | None:
    """The final-time row per label, one metric per line so the labels sit side by side
    (an ensemble's mean ± the half-width of its 95 % confidence interval)."""
    finals = {
        lb: res.rows_for(res.metrics, lb).iloc[-1]
        for lb in res.labels
        if not res.rows_for(res.metrics, lb).empty
    }
    if not finals:
        return None
    rows = [["t [s]"] + [fmt(r["time"]) for r in finals.values()]]
    for col, (name, unit) in METRIC_COLUMNS.items():
        rows.append([f"{name} [{unit}]"] + [_with_band(r, col) for r in finals.values()])
    return Table(["quantity [unit]"] + list(finals), rows)


def difference_table(res: Results) -> Table | None:
    if res.difference.empty:
        return None
    last = res.difference.sort_values("time").iloc[-1]
    header = ["t [s]"] + [f"{name} [{unit}]" for name, unit in DIFFERENCE_COLUMNS.values()]
    return Table(header, [[fmt(last["time"])] + [_with_band(last, c) for c in DIFFERENCE_COLUMNS]])


#: A proppant class's final-time metrics (results/classes.py) -> (pretty name, unit).
CLASS_COLUMNS = {
    "inventory": ("inventory", "m³"),
    "banked_fraction": ("share of it in the bank", "-"),
    "bank_share": ("its share of the bank", "-"),
    "bank_centre_x": ("centre of its bank, x", "m"),
}


def class_table(res: Results) -> Table | None:
    """Per proppant class and method, at the final time: where the class ends up; and the
    methods' difference class by class."""
    names = [str(k["name"]) for k in res.summary.get("proppant_classes") or []]
    finals = {
        lb: res.rows_for(res.metrics, lb).iloc[-1]
        for lb in res.labels
        if not res.rows_for(res.metrics, lb).empty
    }
    if not names or not finals:
        return None
    last = None if res.difference.empty else res.difference.sort_values("time").iloc[-1]
    header = ["class", "quantity [unit]", *finals]
    if last is not None:
        header.append("method difference, mean |A - B| (3 x 3-averaged)")
    rows = []
    for name in names:
        for j, (col, (pretty, unit)) in enumerate(CLASS_COLUMNS.items()):
            row = [name if j == 0 else "", f"{pretty} [{unit}]"]
            row += [_with_band(r, f"{name}.{col}") for r in finals.values()]
            if last is not None:
                row.append(fmt(last.get(f"{name}.smoothed_mean_abs_difference")) if j == 0 else "")
            rows.append(row)
    return Table(header, rows)


def _meshes(res: Results) -> dict[str, str]:
    return {lb: f"{g['nx']} x {g['ny']}" for lb, g in res.grids.items()}


def _meshes_differ(res: Results) -> bool:
    return len(set(_meshes(res).values())) > 1


def _mesh_note(res: Results) -> str:
    """Where the methods ran on different meshes, the grid their difference is taken on."""
    if not _meshes_differ(res):
        return ""
    nx = min(int(g["nx"]) for g in res.grids.values())
    ny = min(int(g["ny"]) for g in res.grids.values())
    return (
        f" (on the common {nx} x {ny} grid: each field averaged conservatively onto the "
        "coarser mesh in each direction)"
    )


def paper_table(res: Results) -> Table | None:
    entries = res.summary.get("paper") or []
    if not entries:
        return None
    labels = res.labels
    header = ["quantity", "unit", "paper"] + [f"ours: {lb}" for lb in labels]
    rows = [
        [str(e.get("quantity", "")), str(e.get("unit", "")), fmt(e.get("paper"))]
        + [fmt((e.get("ours") or {}).get(lb)) for lb in labels]
        for e in entries
    ]
    return Table(header, rows)


def experiment_table(res: Results) -> Table | None:
    """Each laboratory measurement beside each label's metric at the nearest written time."""
    experiment = res.summary.get("experiment") or {}
    rows = experiment.get("rows") or []
    if not rows:
        return None
    labels = res.labels
    header = ["metric", "t [s]", "measured"] + [f"ours: {lb}" for lb in labels]
    return Table(
        header,
        [
            [str(r["metric"]), fmt(r["time"]), fmt(r["measured"])]
            + [fmt((r.get("ours") or {}).get(lb)) for lb in labels]
            for r in rows
        ],
    )


def cases_table(res: Results) -> Table:
    header = ["label", "method", "solver", "status", "runtime [s]", "parcels", "case folder"]
    rows = []
    for lb in res.labels:
        c = res.case(lb)
        rows.append(
            [
                lb,
                str(c.get("method", "")),
                str(c.get("solver", "")),
                str(c.get("status", "")),
                fmt(c.get("runtime_s")),
                fmt(c.get("parcels")),
                str(c.get("case_dir", "")),
            ]
        )
    return Table(header, rows)


def mapping_table(mapping: dict[str, Any], key: str) -> Table | None:
    if not mapping:
        return None
    return Table([key, "value"], [[str(k), fmt(v)] for k, v in mapping.items()])


def failures(res: Results) -> list[Failure]:
    out = []
    for lb in res.labels:
        c = res.case(lb)
        if c.get("status", "ok") != "ok":
            out.append(
                Failure(
                    lb,
                    str(c.get("status", "")),
                    str(c.get("message", "")),
                    str(c.get("case_dir", "")),
                    tuple(str(x) for x in c.get("log_tail") or []),
                )
            )
    return out


def _size(path: Path) -> str:
    return f"{path.stat().st_size / 1024:.0f} kB"


def sections(res: Results, figures: dict[str, Path], movie: Path | None = None) -> list[Section]:
    def figure(name: str) -> Figure:
        return Figure(figures[name], CAPTIONS[name], f"figures/{name}.png")

    out: list[Section] = []
    failed = failures(res)
    if failed:
        out.append(Section("Methods that did not finish", list(failed)))

    missing = [lb for lb in res.labels if lb not in res.fields]
    field_blocks: list[Block] = [figure(n) for n in ("fields", "difference") if n in figures]
    if missing:
        field_blocks.append(Note("No fields for: " + ", ".join(missing) + "."))
    if len(res.labels) == 2 and "difference" not in figures:
        field_blocks.append(Note("No difference map: it needs both methods finished."))
    out.append(Section("Fields", field_blocks))
    timeline = explorer(res)
    if timeline is not None:
        blocks_in_time: list[Block] = [timeline]
        if movie is not None:
            blocks_in_time.append(
                Link(
                    "Animation of the run",
                    f"figures/{movie.name}",
                    f"(GIF, {_size(movie)}: both methods stacked, and their difference).",
                )
            )
        out.append(Section("Through time", blocks_in_time))
    out.append(
        Section(
            "Fronts and bank",
            [figure(n) for n in ("fronts", "bank_profile", "laboratory") if n in figures]
            or [Note("No metrics to plot.")],
        )
    )

    blocks: list[Block] = []
    for table, intro in (
        (metrics_table(res), "Final-time metrics per method:"),
        (
            difference_table(res),
            "Difference between the methods at the final common time" + _mesh_note(res) + ":",
        ),
    ):
        if table is not None:
            blocks += [Text(intro), table]
    if not blocks:
        blocks.append(Note("No metrics (no method finished)."))
    if res.summary.get("definitions"):
        blocks.append(Definitions(dict(res.summary["definitions"])))
    out.append(Section("Metrics", blocks))

    classes = class_table(res)
    if classes is not None:
        out.append(
            Section(
                "Proppant classes",
                [
                    Text("Where each class ends up, per method, at the final time:"),
                    classes,
                    *[figure(n) for n in ("class_fields", "bank_composition") if n in figures],
                ],
            )
        )

    paper = paper_table(res)
    if paper:  # only the paper's own cases
        out.append(Section("Paper comparison", [paper]))
    experiment = experiment_table(res)
    if experiment is not None:
        source = str((res.summary.get("experiment") or {}).get("source", ""))
        out.append(
            Section(
                "Experiment",
                [
                    Text(
                        f"Measured: {source}. Ours: each method's metric at the written time "
                        "nearest to the measurement (also drawn in the laboratory figure)."
                    ),
                    experiment,
                ],
            )
        )

    meta: list[Block] = [cases_table(res)]
    for title, mapping, key in (
        ("Parameters (SI)", res.summary.get("parameters"), "parameter"),
        ("Grid", res.grid, "grid"),
        ("Mesh of each method (nx x ny)", _meshes(res) if _meshes_differ(res) else {}, "label"),
        ("Versions", res.summary.get("versions"), "software"),
    ):
        table = mapping_table(mapping or {}, key)
        if table is not None:
            meta += [Text(title + ":"), table]
    out.append(Section("Run metadata", meta))
    return out


def build_report(out_dir: Path) -> Path:
    """Build out_dir/index.html, out_dir/report.md and out_dir/figures/*.png from
    out_dir/results/; return the path of index.html."""
    out_dir = Path(out_dir)
    if not (out_dir / "results" / "summary.json").is_file():
        load_results(out_dir / "results")  # says what is missing
    # An earlier report goes first: a failed rebuild must not leave it looking current.
    for old in (out_dir / "index.html", out_dir / "report.md"):
        old.unlink(missing_ok=True)
    for name in CAPTIONS:
        (out_dir / "figures" / f"{name}.png").unlink(missing_ok=True)
    (out_dir / "figures" / animation.FILE).unlink(missing_ok=True)
    res = load_results(out_dir / "results")
    figures = draw_figures(res, out_dir / "figures")
    movie = animation.draw_animation(res, out_dir / "figures" / animation.FILE)
    title = str(res.summary.get("title", "proppant transport report"))
    subtitle = f"Created {res.summary.get('created', '')}; methods: {', '.join(res.labels)}."
    return write_page(out_dir, title, sections(res, figures, movie), subtitle)
