"""Thumbnails of several runs for one page (a sweep's Reynolds numbers, the validation's
paper runs): each run's final particle fraction, one row per method, and the methods'
difference, small, each linking to the run's own report. Drawn from the results folders
alone (results.store)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import HarnessError
from ..results.remap import on_common_grid
from ..results.store import Results, load_results
from .blocks import Gallery, Thumbnail
from .figures import DIFFERENCE_CMAP, FRACTION_CMAP, pyplot

#: 3.2 in at 100 dpi: 320 px wide; a row (a 4:1 slot and its title) is 95 px high, so two
#: methods and their difference make 320 x 305 px, some 15-30 kB.
WIDTH_IN = 3.2
ROW_IN = 0.95
TITLE_IN = 0.2
THUMBNAIL_DPI = 100
CAPTION = (
    "Each run's particle volume fraction at each method's final time (one row per method) "
    "and the first method minus the second at their last common time, in the run reports' "
    "colours (fraction: blue fluid, white suspension, red bank; difference: purple-orange "
    "over ± close packing); 320 px wide. A thumbnail links to its run's report; a run "
    "without one is named with what went wrong."
)


def _rows(res: Results) -> list[tuple[str, np.ndarray, str]]:
    """(title, field, kind) of each row: the final field of each label,
    then the difference at the last common time when there are two labels."""
    rows = []
    for label, times in res.fields.items():
        last = list(times)[-1]
        rows.append((f"{label}, t = {last} s", times[last], "fraction"))
    if len(res.fields) == 2:
        a, b = res.fields
        common = [t for t in res.fields[a] if t in res.fields[b]]
        if common:
            t = max(common, key=float)
            fa, fb = on_common_grid(res.fields[a][t], res.fields[b][t])
            rows.append((f"{a} − {b}, t = {t} s", fa - fb, "difference"))
    return rows


def draw_thumbnail(res: Results, path: Path, title: str) -> Path | None:
    """The thumbnail of one results folder; None when it holds no fields."""
    rows = _rows(res)
    if not rows:
        return None
    cp = res.close_packing
    extent = [
        0.0,
        float(res.grid.get("length", 1.0)),
        0.0,
        float(res.grid.get("height", 0.25)),
    ]
    plt = pyplot()
    fig, axes = plt.subplots(
        len(rows),
        1,
        figsize=(WIDTH_IN, TITLE_IN + ROW_IN * len(rows)),
        squeeze=False,
        layout="constrained",
    )
    for ax, (name, values, kind) in zip(axes[:, 0], rows, strict=True):
        # the run report's colour scales: the fraction from 0 to close packing, the
        # difference symmetric about 0
        cmap, lo = (FRACTION_CMAP, 0.0) if kind == "fraction" else (DIFFERENCE_CMAP, -cp)
        ax.imshow(
            values,
            origin="lower",
            extent=extent,
            cmap=cmap,
            vmin=lo,
            vmax=cp,
            interpolation="nearest",
            aspect="equal",
        )
        ax.set_title(name, fontsize=7, pad=2)
        # no ticks: at this size they would crowd out the field; the report has the axes
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(title, fontsize=8)
    fig.savefig(path, dpi=THUMBNAIL_DPI)
    plt.close(fig)
    return path


def _not_finished(res: Results) -> list[str]:
    return [
        f"{lb} {res.case(lb).get('status', 'missing')}"
        for lb in res.labels
        if res.case(lb).get("status") != "ok"
    ]


def _relative(path: Path, page_dir: Path) -> str:
    return Path(os.path.relpath(path, page_dir)).as_posix()


def thumbnail(name: str, run_dir: Path, page_dir: Path, thumbs: Path) -> Thumbnail:
    """The tile of one run folder: its thumbnail if every method finished, else its name and
    what went wrong; linked to the run's index.html where there is one."""
    run_dir, page_dir = Path(run_dir), Path(page_dir)
    index = run_dir / "index.html"
    link = _relative(index, page_dir) if index.is_file() else None
    png = thumbs / f"{_relative(run_dir, page_dir).replace('/', '-')}.png"
    # a rebuild must not show a thumbnail of an earlier, since failed, run
    png.unlink(missing_ok=True)
    try:
        res = load_results(run_dir / "results")
    except HarnessError as exc:
        return Thumbnail(None, f"{name}: no results ({str(exc).splitlines()[0]})", link)
    missing = _not_finished(res)
    if missing:
        return Thumbnail(None, f"{name}: {', '.join(missing)}, no comparison", link)
    drawn = draw_thumbnail(res, png, name)
    if drawn is None:
        return Thumbnail(None, f"{name}: no fields written", link)
    return Thumbnail(drawn, name, link, _relative(drawn, page_dir))


def gallery(runs: dict[str, Path], page_dir: Path, folder: str = "thumbnails") -> Gallery:
    """One tile per run (name -> run folder), the PNGs in page_dir/folder/."""
    thumbs = Path(page_dir) / folder
    thumbs.mkdir(parents=True, exist_ok=True)
    return Gallery(
        tuple(thumbnail(name, run, page_dir, thumbs) for name, run in runs.items()), CAPTION
    )
