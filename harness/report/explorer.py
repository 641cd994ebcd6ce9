"""The report's time explorer: every written time of each method and of their difference,
moved by a slider (or the arrow keys), inside the one self-contained index.html.

The fields travel as data, not pictures: each frame is the field quantised to one byte a
cell on the panel's fixed colour scale (0 to close packing for a fraction, +-D for the
difference, D its largest |value| over all frames), drawn by a few lines of JavaScript into a
canvas through the same colour map as the static figures. The plots beside them are SVG
(report/svg.py): the fronts and the bank height against time with a line at the slider's
time, and the bank height along the slot at that time.
"""

from __future__ import annotations

import base64
import html
import json
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..results import metrics
from ..results.fields import Grid
from ..results.remap import on_common_grid, remap
from ..results.store import Results
from . import figures, svg

#: More written times than this are thinned evenly (the first and last kept), so that a
#: long run's page stays small enough to mail.
MAX_FRAMES = 60
#: A panel of more cells is averaged (conservatively, results/remap.py) onto a coarser grid
#: of at most this many: the field stage's 10^5 cells a frame would make a 10 MB page.
MAX_PANEL_CELLS = 20_000
#: Levels of the one-byte quantisation (the error is half a level of the panel's scale);
#: even, so that the middle of a symmetric scale, a zero difference, is a level.
LEVELS = 254
#: The metrics plotted against time beside the fields, each with the slider's time marked.
TIME_PLOTS = {
    "fronts": (
        {"top_front": ("-", "top"), "bottom_front": ("--", "bottom")},
        "front position x [m]",
    ),
    "bank": (
        {
            "bank_height_equivalent_mean": ("-", "mean (area-equivalent)"),
            "bank_height_max": ("--", "max (bank cells)"),
        },
        "bank height [m]",
    ),
}


def frame_times(res: Results) -> list[float]:
    """The slider's times: every time a label wrote, thinned evenly to MAX_FRAMES."""
    times = sorted({float(t) for fields in res.fields.values() for t in fields})
    if len(times) <= MAX_FRAMES:
        return times
    picks = np.unique(np.round(np.linspace(0, len(times) - 1, MAX_FRAMES)).astype(int))
    return [times[i] for i in picks]


def nearest(names: list[str], t: float) -> str:
    return min(names, key=lambda n: abs(float(n) - t))


def quantise(c: np.ndarray, low: float, high: float) -> str:
    """A field as base64 bytes, one per cell, rows from the top (canvas order)."""
    scaled = np.clip((np.asarray(c, dtype=float) - low) / (high - low), 0.0, 1.0)
    levels = np.rint(np.nan_to_num(scaled) * LEVELS).astype(np.uint8)
    return base64.b64encode(levels[::-1].tobytes()).decode("ascii")


def dequantise(data: str, shape: tuple[int, int], low: float, high: float) -> np.ndarray:
    """The inverse of quantise (rows from the bottom again): what the page draws."""
    raw = np.frombuffer(base64.b64decode(data), dtype=np.uint8).reshape(shape)[::-1]
    return low + raw.astype(float) / LEVELS * (high - low)


def colour_table(cmap: str) -> str:
    """LEVELS + 1 RGB triples of a matplotlib colour map, as base64 bytes."""
    import matplotlib

    rgb = matplotlib.colormaps[cmap](np.linspace(0, 1, LEVELS + 1))[:, :3]
    return base64.b64encode(np.rint(rgb * 255).astype(np.uint8).tobytes()).decode("ascii")


def shown_shape(shape: tuple[int, ...]) -> tuple[int, int]:
    """The grid a panel is drawn on: its own, or coarsened to MAX_PANEL_CELLS."""
    ny, nx = int(shape[0]), int(shape[1])
    factor = int(np.ceil(np.sqrt(nx * ny / MAX_PANEL_CELLS)))
    if factor <= 1:
        return ny, nx
    return int(np.ceil(ny / factor)), int(np.ceil(nx / factor))


def _panel(
    title: str,
    frames: list[np.ndarray],
    shown: list[str],
    low: float,
    high: float,
    cmap: str,
) -> dict[str, Any]:
    own = frames[0].shape
    ny, nx = shown_shape(own)
    if (ny, nx) != own:
        title += f" (drawn on {nx} x {ny} of its {own[1]} x {own[0]} cells)"
        frames = [remap(f, (ny, nx)) for f in frames]
    return {
        "title": title,
        "nx": nx,
        "ny": ny,
        "low": low,
        "high": high,
        "colours": colour_table(cmap),
        "shown": [float(s) for s in shown],
        "frames": [quantise(f, low, high) for f in frames],
    }


def _nice_up(value: float) -> float:
    """value rounded up to two significant digits (a colour bar's end)."""
    if value <= 0 or not np.isfinite(value):
        return 1e-3
    exponent = np.floor(np.log10(value)) - 1
    return float(np.ceil(value / 10**exponent) * 10**exponent)


def panels(res: Results, times: list[float]) -> list[dict[str, Any]]:
    """One panel per finished label, and the difference of the first two."""
    cp = res.close_packing
    out = []
    for label, fields in res.fields.items():
        shown = [nearest(list(fields), t) for t in times]
        out.append(_panel(label, [fields[s] for s in shown], shown, 0.0, cp, figures.FRACTION_CMAP))
    if len(res.fields) == 2:
        a, b = res.fields
        common = [t for t in res.fields[a] if t in res.fields[b]]
        if common:
            shown = [nearest(common, t) for t in times]
            diffs = {
                s: np.subtract(*on_common_grid(res.fields[a][s], res.fields[b][s]))
                for s in dict.fromkeys(shown)
            }
            scale = _nice_up(max(float(np.nanmax(np.abs(d))) for d in diffs.values()))
            out.append(
                _panel(
                    f"{a} − {b}",
                    [diffs[s] for s in shown],
                    shown,
                    -scale,
                    scale,
                    figures.DIFFERENCE_CMAP,
                )
            )
    return out


def time_plots(res: Results, colours: dict[str, str]) -> list[svg.Plot]:
    """The metrics of TIME_PLOTS against time, the slider's time marked on each."""
    tables = {lb: res.rows_for(res.metrics, lb) for lb in res.fields}
    tables = {lb: df for lb, df in tables.items() if not df.empty}
    end = max((float(df["time"].max()) for df in tables.values()), default=0.0)
    if end <= 0:
        return []
    out = []
    for name, (keys, ylabel) in TIME_PLOTS.items():
        lines = [
            svg.Line(
                df["time"].tolist(),
                df[key].tolist(),
                colours[lb],
                "6 3" if style == "--" else "",
                f"{lb}, {legend}",
            )
            for lb, df in tables.items()
            for key, (style, legend) in keys.items()
            if key in df
        ]
        if not lines:
            continue
        if name == "fronts":
            top = float(res.grid.get("length", 1.0))
        else:
            highest = [float(np.nanmax(ln.y)) for ln in lines if np.isfinite(ln.y).any()]
            top = _nice_up(max(highest, default=0.0) * 1.1)
        # the curves rise to the right: the legend goes top left
        out.append(
            svg.Plot("t [s]", ylabel, (0.0, end), (0.0, top), lines, marker=True, legend="left")
        )
    return out


def profile_plot(res: Results, times: list[float], colours: dict[str, str]) -> svg.Plot:
    """Each label's area-equivalent bank height along the slot at every slider time."""
    cp = res.close_packing
    length = float(res.grid.get("length", 1.0))
    height = float(res.grid.get("height", 1.0))
    frames: list[list[svg.Line]] = [[] for _ in times]
    top = 0.0
    for label, fields in res.fields.items():
        ny, nx = next(iter(fields.values())).shape
        grid = Grid(length, height, 0.0, nx, ny)  # the aperture plays no part in a height
        shown = [nearest(list(fields), t) for t in times]
        profiles = {
            s: metrics.equivalent_height_profile(fields[s], grid, cp) for s in dict.fromkeys(shown)
        }
        top = max([top] + [float(p.max()) for p in profiles.values()])
        for k, s in enumerate(shown):
            frames[k].append(
                svg.Line(grid.x.tolist(), profiles[s].tolist(), colours[label], "", label)
            )
    return svg.Plot(
        "x [m]",
        "bank height, area-equivalent [m]",
        (0.0, length),
        (0.0, min(height, _nice_up(top * 1.1))),
        frames=frames,
    )


def explorer_data(res: Results) -> dict[str, Any] | None:
    """Everything the page's script draws; None when no label has fields."""
    if not res.fields:
        return None
    times = frame_times(res)
    return {
        "times": times,
        "aspect": float(res.grid.get("length", 4.0)) / float(res.grid.get("height", 1.0)),
        "panels": panels(res, times),
        "thinned": len(times) < len({float(t) for f in res.fields.values() for t in f}),
    }


STYLE = """
.explorer .controls { display: flex; gap: 1em; align-items: center; margin: 0.5em 0; }
.explorer input[type=range] { flex: 1; }
.explorer .panels { display: grid; gap: 0.6em 1.2em;
  grid-template-columns: repeat(auto-fit, minmax(460px, 1fr)); }
.explorer canvas.field { width: 100%; image-rendering: pixelated; display: block; }
.explorer canvas.bar { width: 100%; height: 10px; display: block; }
.explorer .bar-labels { display: flex; justify-content: space-between; font-size: 0.8em; }
.explorer .plots { display: grid; grid-template-columns: repeat(auto-fit, minmax(420px, 1fr));
  gap: 0.6em; }
.explorer svg { width: 100%; height: auto; }
"""

#: Draws the frame the slider picks. No library: the page opens from disk with no network.
SCRIPT = r"""
(function () {
  const root = document.getElementById("explorer");
  const data = JSON.parse(document.getElementById("explorer-data").textContent);
  const slider = document.getElementById("explorer-slider");
  const label = document.getElementById("explorer-time");
  const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const fmt = (t) => Number(t.toPrecision(4)).toString();
  const panels = data.panels.map((p, i) => {
    const canvas = root.querySelector('canvas.field[data-panel="' + i + '"]');
    canvas.width = p.nx; canvas.height = p.ny;
    const colours = bytes(p.colours);
    const bar = root.querySelector('canvas.bar[data-panel="' + i + '"]');
    bar.width = colours.length / 3; bar.height = 1;
    const barImage = bar.getContext("2d").createImageData(bar.width, 1);
    for (let k = 0; k < bar.width; k++) {
      barImage.data.set([colours[3 * k], colours[3 * k + 1], colours[3 * k + 2], 255], 4 * k);
    }
    bar.getContext("2d").putImageData(barImage, 0, 0);
    return { p, canvas, colours, frames: p.frames.map(bytes),
             title: root.querySelector('.panel-title[data-panel="' + i + '"]') };
  });
  function draw(k) {
    label.textContent = "t = " + fmt(data.times[k]) + " s";
    slider.setAttribute("aria-valuetext", label.textContent);
    for (const q of panels) {
      const ctx = q.canvas.getContext("2d");
      const image = ctx.createImageData(q.p.nx, q.p.ny);
      const f = q.frames[k];
      for (let j = 0; j < f.length; j++) {
        const c = 3 * f[j];
        image.data[4 * j] = q.colours[c];
        image.data[4 * j + 1] = q.colours[c + 1];
        image.data[4 * j + 2] = q.colours[c + 2];
        image.data[4 * j + 3] = 255;
      }
      ctx.putImageData(image, 0, 0);
      q.title.textContent = q.p.title + ", t = " + fmt(q.p.shown[k]) + " s";
    }
    for (const m of root.querySelectorAll("line.marker")) {
      const s = m.ownerSVGElement.dataset;
      const u = Math.min(1, Math.max(0, (data.times[k] - s.x0) / (s.x1 - s.x0)));
      const x = String(+s.left + u * +s.width);
      m.setAttribute("x1", x);
      m.setAttribute("x2", x);
    }
    for (const g of root.querySelectorAll("g.profile")) {
      g.style.display = (+g.dataset.frame === k) ? "" : "none";
    }
    root.dataset.frame = String(k);
  }
  slider.addEventListener("input", () => draw(+slider.value));
  document.addEventListener("keydown", (e) => {
    if (e.target === slider || !["ArrowLeft", "ArrowRight"].includes(e.key)) return;
    const k = +slider.value + (e.key === "ArrowRight" ? 1 : -1);
    if (k < 0 || k > +slider.max) return;
    slider.value = String(k);
    draw(k);
    e.preventDefault();
  });
  const play = document.getElementById("explorer-play");
  let timer = null;
  play.addEventListener("click", () => {
    if (timer) { clearInterval(timer); timer = null; play.textContent = "Play"; return; }
    play.textContent = "Pause";
    timer = setInterval(() => {
      const k = (+slider.value + 1) % (+slider.max + 1);
      slider.value = String(k);
      draw(k);
    }, 400);
  });
  draw(+slider.value);
})();
"""


@dataclass(frozen=True)
class Explorer:
    """The time explorer as a report block; Markdown has no slider, so report.md points
    to index.html."""

    data: dict[str, Any]
    plots: tuple[svg.Plot, ...]

    def html(self) -> str:
        e = html.escape
        d = self.data
        last = len(d["times"]) - 1
        cells = []
        for i, p in enumerate(d["panels"]):
            cells.append(
                f'<div class="panel"><div class="panel-title" data-panel="{i}">{e(p["title"])}'
                f'</div><canvas class="field" data-panel="{i}" '
                f'style="aspect-ratio: {d["aspect"]:.6g}"></canvas>'
                f'<canvas class="bar" data-panel="{i}"></canvas><div class="bar-labels">'
                f"<span>{p['low']:.3g}</span><span>{(p['low'] + p['high']) / 2:.3g}</span>"
                f"<span>{p['high']:.3g}</span></div></div>"
            )
        plots = "".join(f"<div>{plot.svg(plot.ylabel)}</div>" for plot in self.plots)
        thinned = (
            f'<p class="note">{len(d["times"])} of the written times are shown (evenly '
            "thinned, the first and last kept).</p>"
            if d["thinned"]
            else ""
        )
        # JSON inside <script>: "</" must not end the element early
        payload = json.dumps(d, separators=(",", ":")).replace("</", "<\\/")
        return (
            f"<style>{STYLE}</style>"
            f'<div class="explorer" id="explorer" data-frame="{last}">'
            '<div class="controls"><button type="button" id="explorer-play">Play</button>'
            f'<input type="range" id="explorer-slider" min="0" max="{last}" value="{last}" '
            'step="1" aria-label="written time">'
            f'<output id="explorer-time">t = {d["times"][last]:.4g} s</output></div>'
            f"{thinned}"
            '<div class="panels">' + "".join(cells) + "</div>"
            '<p class="note">Fractions from 0 to close packing (blue fluid, white suspension, '
            "red bank); the difference on its own symmetric scale. Each title gives the time "
            "its panel shows (the nearest it wrote). The arrow keys step through the times."
            "</p>"
            f'<div class="plots">{plots}</div>'
            '<p class="note">Red line: the slider\'s time. The last plot: the area-equivalent '
            "bank height along the slot at that time.</p></div>"
            f'<script type="application/json" id="explorer-data">{payload}</script>'
            f"<script>{SCRIPT}</script>"
        )

    def markdown(self) -> str:
        return (
            "_The time explorer (a slider through every written time of each method and "
            "their difference) is in index.html._"
        )


def explorer(res: Results) -> Explorer | None:
    data = explorer_data(res)
    if data is None:
        return None
    import matplotlib.colors

    colours = {lb: matplotlib.colors.to_hex(figures.label_colour(res, lb)) for lb in res.fields}
    plots = time_plots(res, colours) + [profile_plot(res, data["times"], colours)]
    return Explorer(data, tuple(plots))
