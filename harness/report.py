"""Build the run report from a run folder's results/ alone (no OpenFOAM, no re-running).

out_dir/results/ (written by compare.py) holds summary.json, metrics.csv, difference.csv,
bank_profile.csv and fields.npz; this module turns them into out_dir/figures/*.png,
out_dir/report.md (images linked relatively) and out_dir/index.html (images embedded as
data URIs, so the one file can be moved and opened from disk without a server).

A label that failed or hung is in summary.json only: its message and log tail go at the top
of the report, and every figure and table is drawn from the labels that have data.
"""

from __future__ import annotations

import base64
import html
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import HarnessError

DPI = 110
#: The paper's Figures 3-5 show t = 1, 2, 3, 4 s.
PAPER_TIMES = (1.0, 2.0, 3.0, 4.0)
FIGURES = ("fields", "difference", "fronts", "bank_profile")

#: metrics.csv column -> (pretty name, unit); the unit goes into the table header.
METRIC_COLUMNS = {
    "top_front": ("top front", "m"),
    "bottom_front": ("bottom front", "m"),
    "bank_area": ("bank area", "m²"),
    "bank_height_max": ("bank height, max", "m"),
    "bank_height_mean": ("bank height, mean", "m"),
    "bank_upstream_slope": ("bank upstream slope dh/dx", "-"),
    "bank_downstream_slope": ("bank downstream slope dh/dx", "-"),
    "suspended_area": ("suspended area", "m²"),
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

CSS = """
body { font-family: sans-serif; max-width: 1200px; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: left; }
th { background: #eee; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
img { max-width: 100%; }
.failure { border: 3px solid #c00; background: #fee; padding: 0.5em 1em; margin: 1em 0; }
.failure pre { background: #fff; padding: 0.5em; overflow-x: auto; }
.note { color: #666; font-style: italic; }
"""


# ---------------------------------------------------------------- loading the results


@dataclass
class Results:
    summary: dict
    metrics: pd.DataFrame
    difference: pd.DataFrame
    bank_profile: pd.DataFrame
    #: label -> {time name: (ny, nx) array}, in summary label order, finished labels only.
    fields: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    @property
    def labels(self) -> list[str]:
        return list(self.summary.get("labels") or self.summary.get("cases", {}).keys())

    def case(self, label: str) -> dict:
        return self.summary.get("cases", {}).get(label, {})

    @property
    def grid(self) -> dict:
        return self.summary.get("grid", {})

    @property
    def close_packing(self) -> float:
        return float(self.grid.get("close_packing", 0.6))


def load_results(results: Path) -> Results:
    path = results / "summary.json"
    if not path.is_file():
        raise HarnessError(f"no {path}: this is not a finished run folder (summary.json is "
                           f"written by `harness run` / `harness compare`)")
    try:
        summary = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise HarnessError(f"{path} is not valid JSON ({e}); rerun the comparison") from e
    res = Results(summary, _read_csv(results / "metrics.csv"),
                  _read_csv(results / "difference.csv"), _read_csv(results / "bank_profile.csv"))
    res.fields = _read_fields(results / "fields.npz", res.labels)
    return res


def _read_csv(path: Path) -> pd.DataFrame:
    # A missing table is normal (difference.csv with one finished label): draw without it.
    return pd.read_csv(path) if path.is_file() else pd.DataFrame()


def _read_fields(path: Path, labels: list[str]) -> dict[str, dict[str, np.ndarray]]:
    found: dict[str, dict[str, np.ndarray]] = {}
    if not path.is_file():
        return found
    with np.load(path, allow_pickle=False) as npz:
        for key in npz.files:
            label, _, time = key.rpartition("@")
            found.setdefault(label, {})[time] = np.asarray(npz[key], dtype=float)
    # summary order, times in numeric order
    return {lb: dict(sorted(found[lb].items(), key=lambda kv: float(kv[0])))
            for lb in labels if lb in found}


def rows_for(df: pd.DataFrame, label: str) -> pd.DataFrame:
    if df.empty or "label" not in df:
        return pd.DataFrame()
    return df[df["label"] == label].sort_values("time") if "time" in df else df[df["label"] == label]


# ---------------------------------------------------------------- choosing panel times


def target_times(last: float) -> list[float]:
    """t = 1, 2, 3, 4 s like the paper; a run that ends earlier gets 4 evenly spaced times
    ending at its last written time."""
    if last >= PAPER_TIMES[-1] * (1 - 1e-6):
        return list(PAPER_TIMES)
    return [last * k / 4 for k in (1, 2, 3, 4)]


def nearest_times(names: list[str], targets: list[float]) -> list[str]:
    """The written time name nearest to each target, never t = 0 (the initial field)."""
    usable = [n for n in names if float(n) > 0] or list(names)
    return [min(usable, key=lambda n: abs(float(n) - t)) for t in targets]


def panel_times(fields: dict[str, dict[str, np.ndarray]]) -> dict[str, list[str]]:
    if not fields:
        return {}
    last = max(float(t) for times in fields.values() for t in times)
    targets = target_times(last)
    return {lb: nearest_times(list(times), targets) for lb, times in fields.items()}


def common_panel_times(fields: dict[str, dict[str, np.ndarray]], a: str, b: str) -> list[str]:
    common = [t for t in fields[a] if t in fields[b]]
    if not common:
        return []
    return nearest_times(common, target_times(max(float(t) for t in common)))


# ---------------------------------------------------------------- figures


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
    return plt


def _colour(res: Results, label: str):
    # one colour per label, the same in every figure
    plt = _pyplot()
    return plt.get_cmap("tab10")(res.labels.index(label) % 10)


def _extent(res: Results, shape: tuple[int, int]) -> list[float]:
    length = float(res.grid.get("length", shape[1]))
    height = float(res.grid.get("height", shape[0]))
    return [0.0, length, 0.0, height]


def _panel_grid(nrows: int, ncols: int):
    """A figure of nrows x ncols slot panels (the slot is 4:1) with room for one colour bar."""
    plt = _pyplot()
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols + 1.0, 0.75 + 1.05 * nrows),
                             squeeze=False, layout="constrained", sharex=True, sharey=True)
    return plt, fig, axes


def _label_panel_axes(axes) -> None:
    for ax in axes[-1, :]:
        ax.set_xlabel("x [m]")
    for ax in axes[:, 0]:
        ax.set_ylabel("y [m]")


def _save(plt, fig, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def draw_fields(res: Results, path: Path) -> Path | None:
    """Figures 3-5 of the paper: one row per finished label, columns t ~ 1, 2, 3, 4 s."""
    times = panel_times(res.fields)
    if not times:
        return None
    cp = res.close_packing
    plt, fig, axes = _panel_grid(len(times), 4)
    for row, (label, names) in enumerate(times.items()):
        for col, name in enumerate(names):
            ax = axes[row, col]
            c = res.fields[label][name]
            # RdBu_r from 0 to close packing is white at cp/2: blue fluid, red bank, as the paper
            im = ax.imshow(c, origin="lower", extent=_extent(res, c.shape), cmap="RdBu_r",
                           vmin=0.0, vmax=cp, interpolation="nearest", aspect="equal")
            ax.set_title(f"{label}, t = {name} s", fontsize=10)
    _label_panel_axes(axes)
    fig.colorbar(im, ax=axes, label="particle volume fraction", shrink=0.9)
    return _save(plt, fig, path)


def draw_difference(res: Results, path: Path) -> Path | None:
    """(first label - second label) at common written times; only with two finished labels."""
    if len(res.fields) != 2:
        return None
    a, b = res.fields
    names = common_panel_times(res.fields, a, b)
    names = [n for n in names if res.fields[a][n].shape == res.fields[b][n].shape]
    if not names:
        return None
    cp = res.close_packing
    plt, fig, axes = _panel_grid(1, len(names))
    for col, name in enumerate(names):
        d = res.fields[a][name] - res.fields[b][name]
        ax = axes[0, col]
        im = ax.imshow(d, origin="lower", extent=_extent(res, d.shape), cmap="PuOr_r",
                       vmin=-cp, vmax=cp, interpolation="nearest", aspect="equal")
        ax.set_title(f"{a} − {b}, t = {name} s", fontsize=10)
    _label_panel_axes(axes)
    fig.colorbar(im, ax=axes, label="fraction difference", shrink=0.9)
    return _save(plt, fig, path)


def draw_fronts(res: Results, path: Path) -> Path | None:
    """Top (solid) and bottom (dashed) slurry fronts against time, one colour per label."""
    series = [(lb, rows_for(res.metrics, lb)) for lb in res.labels]
    series = [(lb, df) for lb, df in series if not df.empty]
    if not series:
        return None
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
    for label, df in series:
        colour = _colour(res, label)
        ax.plot(df["time"], df["top_front"], "-", color=colour, label=f"{label}, top")
        ax.plot(df["time"], df["bottom_front"], "--", color=colour, label=f"{label}, bottom")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("front position x [m]")
    ax.set_ylim(0, float(res.grid.get("length", ax.get_ylim()[1])) * 1.02)
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax.legend()
    return _save(plt, fig, path)


def draw_bank_profile(res: Results, path: Path) -> Path | None:
    """Bank height against x at each label's final time."""
    series = [(lb, rows_for(res.bank_profile, lb)) for lb in res.labels]
    series = [(lb, df.sort_values("x")) for lb, df in series if not df.empty]
    if not series:
        return None
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.2), layout="constrained")
    for label, df in series:
        # heights are per cell column: steps show the cells, not a smoothed line
        ax.plot(df["x"], df["height"], "-", drawstyle="steps-mid", color=_colour(res, label),
                label=f"{label}{_final_time_suffix(res, label)}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("bank height [m]")
    if "length" in res.grid:
        ax.set_xlim(0, float(res.grid["length"]))
    top = max(float(df["height"].max()) for _, df in series)
    ax.set_ylim(0, max(top * 1.15, 1e-3) if not math.isnan(top) else 1.0)
    ax.grid(alpha=0.3)
    ax.legend()
    return _save(plt, fig, path)


def _final_time_suffix(res: Results, label: str) -> str:
    df = rows_for(res.metrics, label)
    return f", t = {fmt(df['time'].iloc[-1])} s" if not df.empty else ""


def draw_figures(res: Results, figures: Path) -> dict[str, Path]:
    figures.mkdir(parents=True, exist_ok=True)
    for name in FIGURES:
        # a rebuild must not keep a figure that no longer applies (e.g. a stale difference map)
        (figures / f"{name}.png").unlink(missing_ok=True)
    drawers = {"fields": draw_fields, "difference": draw_difference,
               "fronts": draw_fronts, "bank_profile": draw_bank_profile}
    drawn = {name: drawers[name](res, figures / f"{name}.png") for name in FIGURES}
    return {name: p for name, p in drawn.items() if p is not None}


# ---------------------------------------------------------------- tables (format-neutral)


def fmt(value) -> str:
    """Numbers to 4 significant digits; None and NaN as 'n/a'."""
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return "n/a" if math.isnan(value) else f"{float(value):.4g}"
    return str(value)


@dataclass
class Table:
    header: list[str]
    rows: list[list[str]]


def metrics_table(res: Results) -> Table | None:
    """The final-time row per label, one metric per line so the labels sit side by side."""
    finals = {lb: rows_for(res.metrics, lb).iloc[-1] for lb in res.labels
              if not rows_for(res.metrics, lb).empty}
    if not finals:
        return None
    header = ["quantity [unit]"] + list(finals)
    rows = [["t [s]"] + [fmt(r["time"]) for r in finals.values()]]
    for col, (name, unit) in METRIC_COLUMNS.items():
        rows.append([f"{name} [{unit}]"] + [fmt(r.get(col)) for r in finals.values()])
    return Table(header, rows)


def difference_table(res: Results) -> Table | None:
    if res.difference.empty:
        return None
    last = res.difference.sort_values("time").iloc[-1]
    header = ["t [s]"] + [f"{name} [{unit}]" for name, unit in DIFFERENCE_COLUMNS.values()]
    return Table(header, [[fmt(last["time"])] + [fmt(last.get(c)) for c in DIFFERENCE_COLUMNS]])


def paper_table(res: Results) -> Table | None:
    entries = res.summary.get("paper") or []
    if not entries:
        return None
    labels = res.labels
    header = ["quantity", "unit", "paper"] + [f"ours: {lb}" for lb in labels]
    rows = [[str(e.get("quantity", "")), str(e.get("unit", "")), fmt(e.get("paper"))]
            + [fmt((e.get("ours") or {}).get(lb)) for lb in labels] for e in entries]
    return Table(header, rows)


def cases_table(res: Results) -> Table:
    header = ["label", "method", "solver", "status", "runtime [s]", "parcels", "case folder"]
    rows = []
    for lb in res.labels:
        c = res.case(lb)
        rows.append([lb, str(c.get("method", "")), str(c.get("solver", "")),
                     str(c.get("status", "")), fmt(c.get("runtime_s")), fmt(c.get("parcels")),
                     str(c.get("case_dir", ""))])
    return Table(header, rows)


def mapping_table(mapping: dict, key: str = "name") -> Table | None:
    if not mapping:
        return None
    return Table([key, "value"], [[str(k), fmt(v)] for k, v in mapping.items()])


def failures(res: Results) -> list[tuple[str, dict]]:
    return [(lb, res.case(lb)) for lb in res.labels if res.case(lb).get("status", "ok") != "ok"]


# ---------------------------------------------------------------- the report's sections


FIGURE_CAPTIONS = {
    "fields": "Particle volume fraction, one row per method, columns nearest t = 1, 2, 3, 4 s "
              "(blue: fluid, white: suspension, red: bank), as the paper's Figures 3-5.",
    "difference": "Difference of the two methods' fractions at common times.",
    "fronts": "Slurry fronts against time: solid = top front, dashed = bottom front.",
    "bank_profile": "Bank height along the slot at each method's final time.",
}


@dataclass
class Section:
    title: str
    #: ("text", str) | ("note", str) | ("table", Table) | ("figure", name) | ("failure", ...)
    #: | ("definitions", dict)
    blocks: list[tuple]


def sections(res: Results, figures: dict[str, Path]) -> list[Section]:
    out: list[Section] = []
    failed = failures(res)
    if failed:
        out.append(Section("Methods that did not finish", [("failure", lb, c) for lb, c in failed]))

    missing = [lb for lb in res.labels if lb not in res.fields]
    field_blocks: list[tuple] = [("figure", n) for n in ("fields", "difference") if n in figures]
    if missing:
        field_blocks.append(("note", "No fields for: " + ", ".join(missing) + "."))
    if len(res.labels) == 2 and "difference" not in figures:
        field_blocks.append(("note", "No difference map: it needs both methods finished."))
    out.append(Section("Fields", field_blocks))
    out.append(Section("Fronts and bank", [("figure", n) for n in ("fronts", "bank_profile")
                                          if n in figures]
                       or [("note", "No metrics to plot.")]))

    blocks: list[tuple] = []
    for t, intro in ((metrics_table(res), "Final-time metrics per method:"),
                     (difference_table(res), "Difference between the methods at the final common time:")):
        if t is not None:
            blocks += [("text", intro), ("table", t)]
    if not blocks:
        blocks.append(("note", "No metrics (no method finished)."))
    if res.summary.get("definitions"):
        blocks.append(("definitions", res.summary["definitions"]))
    out.append(Section("Metrics", blocks))

    paper = paper_table(res)
    out.append(Section("Paper comparison", [("table", paper)] if paper else
                       [("note", "The paper gives no numbers for this case.")]))

    meta: list[tuple] = [("table", cases_table(res))]
    for title, mapping, key in (("Parameters (SI)", res.summary.get("parameters"), "parameter"),
                                ("Grid", res.grid, "grid"),
                                ("Versions", res.summary.get("versions"), "software")):
        t = mapping_table(mapping or {}, key)
        if t is not None:
            meta += [("text", title + ":"), ("table", t)]
    out.append(Section("Run metadata", meta))
    return out


# ---------------------------------------------------------------- HTML


def _is_number(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def html_table(t: Table) -> str:
    e = html.escape
    head = "".join(f"<th>{e(h)}</th>" for h in t.header)
    body = "".join(
        "<tr>" + "".join(f'<td class="num">{e(c)}</td>' if _is_number(c) else f"<td>{e(c)}</td>"
                         for c in row) + "</tr>"
        for row in t.rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def html_block(block: tuple, figures: dict[str, Path]) -> str:
    e = html.escape
    kind = block[0]
    if kind == "text":
        return f"<p>{e(block[1])}</p>"
    if kind == "note":
        return f'<p class="note">{e(block[1])}</p>'
    if kind == "table":
        return html_table(block[1])
    if kind == "figure":
        name = block[1]
        return (f'<figure><img src="{data_uri(figures[name])}" alt="{e(name)}">'
                f"<figcaption>{e(FIGURE_CAPTIONS[name])}</figcaption></figure>")
    if kind == "image":  # ("image", path, caption): any PNG, embedded
        return (f'<figure><img src="{data_uri(block[1])}" alt="{e(block[1].stem)}">'
                f"<figcaption>{e(block[2])}</figcaption></figure>")
    if kind == "definitions":
        items = "".join(f"<dt>{e(str(k))}</dt><dd>{e(str(v))}</dd>" for k, v in block[1].items())
        return f"<p>Definitions:</p><dl>{items}</dl>"
    if kind == "failure":
        label, case = block[1], block[2]
        tail = "\n".join(str(x) for x in case.get("log_tail") or [])
        return (f'<div class="failure"><h3>{e(label)}: {e(str(case.get("status", "")))}</h3>'
                f"<p><strong>{e(str(case.get('message', '')))}</strong></p>"
                f"<p>Case folder: <code>{e(str(case.get('case_dir', '')))}</code></p>"
                f"<p>Last lines of the log:</p><pre>{e(tail)}</pre></div>")
    raise ValueError(kind)


# ---------------------------------------------------------------- Markdown


def _md_cell(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def md_table(t: Table) -> str:
    """GitHub table without tabulate (not a dependency)."""
    lines = ["| " + " | ".join(_md_cell(h) for h in t.header) + " |",
             "|" + "|".join("---:" if all(_is_number(r[i]) for r in t.rows) and t.rows else "---"
                            for i in range(len(t.header))) + "|"]
    lines += ["| " + " | ".join(_md_cell(c) for c in row) + " |" for row in t.rows]
    return "\n".join(lines)


def _fence(text: str) -> str:
    # a fence longer than any backtick run inside, so a log cannot close it early
    longest = max((len(run) for run in re.findall(r"`+", text)), default=0)
    return "`" * max(3, longest + 1)


def md_block(block: tuple) -> str:
    kind = block[0]
    if kind == "text":
        return block[1]
    if kind == "note":
        return f"_{block[1]}_"
    if kind == "table":
        return md_table(block[1])
    if kind == "figure":
        name = block[1]
        return f"![{name}](figures/{name}.png)\n\n{FIGURE_CAPTIONS[name]}"
    if kind == "image":
        return f"![{block[1].stem}]({block[3] if len(block) > 3 else block[1].name})\n\n{block[2]}"
    if kind == "definitions":
        return "Definitions:\n\n" + "\n".join(f"- **{k}**: {v}" for k, v in block[1].items())
    if kind == "failure":
        label, case = block[1], block[2]
        tail = "\n".join(str(x) for x in case.get("log_tail") or [])
        fence = _fence(tail)
        return (f"### {label}: {case.get('status', '')}\n\n**{case.get('message', '')}**\n\n"
                f"Case folder: `{case.get('case_dir', '')}`\n\nLast lines of the log:\n\n"
                f"{fence}\n{tail}\n{fence}")
    raise ValueError(kind)


# ---------------------------------------------------------------- entry point


def build_report(out_dir: Path) -> Path:
    """Build out_dir/index.html, out_dir/report.md and out_dir/figures/*.png from
    out_dir/results/; return the path of index.html."""
    out_dir = Path(out_dir)
    res = load_results(out_dir / "results")
    figures = draw_figures(res, out_dir / "figures")
    title = str(res.summary.get("title", "proppant transport report"))
    subtitle = (f"Created {res.summary.get('created', '')}; methods: "
                f"{', '.join(res.labels)}.")
    return write_page(out_dir, title, sections(res, figures), subtitle, figures)


def write_page(out_dir: Path, title: str, secs: list[Section], subtitle: str = "",
               figures: dict[str, Path] | None = None) -> Path:
    """A standalone index.html (images embedded) + report.md from sections: the run report,
    sweeps and validation. ("figure", name) blocks take their PNG from `figures`."""
    out_dir = Path(out_dir)
    e = html.escape
    parts = [f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
             f"<title>{e(title)}</title><style>{CSS}</style></head><body>",
             f"<h1>{e(title)}</h1>"] + ([f"<p>{e(subtitle)}</p>"] if subtitle else [])
    md = [f"# {title}"] + ([subtitle] if subtitle else [])
    for sec in secs:
        parts.append(f"<section><h2>{e(sec.title)}</h2>")
        parts += [html_block(b, figures or {}) for b in sec.blocks]
        parts.append("</section>")
        md.append(f"## {sec.title}")
        md += [md_block(b) for b in sec.blocks]
    parts.append("</body></html>\n")
    (out_dir / "report.md").write_text("\n\n".join(md) + "\n", encoding="utf-8")
    index = out_dir / "index.html"
    index.write_text("\n".join(parts), encoding="utf-8")
    return index
