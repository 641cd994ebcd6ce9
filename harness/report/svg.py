"""Small SVG line plots for the time explorer: drawn in microseconds (matplotlib takes a
second a figure), scalable, and scriptable: a <line class="marker"> the page moves to the
slider's time, and <g class="profile" data-frame=k> groups the page shows one at a time."""

from __future__ import annotations

import html
from dataclasses import dataclass, field

import numpy as np

WIDTH, HEIGHT = 560, 220
LEFT, RIGHT, TOP, BOTTOM = 58, 12, 12, 36


def nice_ticks(lo: float, hi: float, target: int = 5) -> list[float]:
    """Round tick values (1, 2, 2.5 or 5 times a power of ten) covering [lo, hi]."""
    span = hi - lo
    if not np.isfinite(span) or span <= 0:
        return [lo]
    raw = span / max(1, target - 1)
    power = 10.0 ** np.floor(np.log10(raw))
    step = next(m * power for m in (1, 2, 2.5, 5, 10) if m * power >= raw * (1 - 1e-9))
    first = np.ceil(lo / step - 1e-9) * step
    ticks = np.arange(first, hi + step * 1e-6, step)
    return [float(round(v, 12)) + 0.0 for v in ticks]  # + 0.0: no "-0" label


@dataclass(frozen=True)
class Line:
    x: list[float]
    y: list[float]
    colour: str
    dash: str = ""  # an SVG stroke-dasharray, "" solid
    name: str = ""


@dataclass
class Plot:
    xlabel: str
    ylabel: str
    xlim: tuple[float, float]
    ylim: tuple[float, float]
    lines: list[Line] = field(default_factory=list)
    #: frame -> lines shown only at that frame (the bank profile at each slider time)
    frames: list[list[Line]] = field(default_factory=list)
    #: a vertical line at the slider's time (x is time)
    marker: bool = False
    #: the legend's corner: "left" or "right" (top either way), where the lines are not
    legend: str = "right"

    def px(self, x: float) -> float:
        lo, hi = self.xlim
        return LEFT + (WIDTH - LEFT - RIGHT) * (x - lo) / (hi - lo)

    def py(self, y: float) -> float:
        lo, hi = self.ylim
        return HEIGHT - BOTTOM - (HEIGHT - TOP - BOTTOM) * (y - lo) / (hi - lo)

    def _polyline(self, line: Line) -> str:
        # NaN (a front not yet formed) breaks the line
        runs, run = [], []
        for x, y in zip(line.x, line.y, strict=True):
            if np.isfinite(x) and np.isfinite(y):
                run.append(f"{self.px(x):.1f},{self.py(y):.1f}")
            elif run:
                runs.append(run)
                run = []
        if run:
            runs.append(run)
        dash = f' stroke-dasharray="{line.dash}"' if line.dash else ""
        return "".join(
            f'<polyline points="{" ".join(r)}" fill="none" stroke="{line.colour}" '
            f'stroke-width="1.5"{dash}/>'
            for r in runs
        )

    def svg(self, label: str) -> str:
        e = html.escape
        w, h = WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM
        parts = [
            f'<svg viewBox="0 0 {WIDTH} {HEIGHT}" role="img" aria-label="{e(label)}" '
            f'data-x0="{self.xlim[0]:.9g}" data-x1="{self.xlim[1]:.9g}" '
            f'data-left="{LEFT}" data-width="{w}">',
            f'<rect x="{LEFT}" y="{TOP}" width="{w}" height="{h}" fill="none" stroke="#444"/>',
        ]
        for x in nice_ticks(*self.xlim):
            parts.append(
                f'<line x1="{self.px(x):.1f}" x2="{self.px(x):.1f}" y1="{TOP}" '
                f'y2="{TOP + h}" stroke="#ddd"/><text x="{self.px(x):.1f}" '
                f'y="{HEIGHT - BOTTOM + 14}" font-size="11" text-anchor="middle">{x:g}</text>'
            )
        for y in nice_ticks(*self.ylim):
            parts.append(
                f'<line x1="{LEFT}" x2="{LEFT + w}" y1="{self.py(y):.1f}" y2="{self.py(y):.1f}" '
                f'stroke="#ddd"/><text x="{LEFT - 4}" y="{self.py(y) + 4:.1f}" font-size="11" '
                f'text-anchor="end">{y:g}</text>'
            )
        parts.append(
            f'<text x="{LEFT + w / 2}" y="{HEIGHT - 4}" font-size="11" '
            f'text-anchor="middle">{e(self.xlabel)}</text>'
            f'<text x="12" y="{TOP + h / 2}" font-size="11" text-anchor="middle" '
            f'transform="rotate(-90 12 {TOP + h / 2})">{e(self.ylabel)}</text>'
        )
        parts += [self._polyline(line) for line in self.lines]
        for k, lines in enumerate(self.frames):
            parts.append(
                f'<g class="profile" data-frame="{k}" style="display:none">'
                + "".join(self._polyline(line) for line in lines)
                + "</g>"
            )
        legend = [
            line for line in self.lines or (self.frames[0] if self.frames else []) if line.name
        ]
        # about 6 px a character at 11 px
        width = 34 + 6 * max((len(line.name) for line in legend), default=0)
        x0 = LEFT + 8 if self.legend == "left" else LEFT + w - width
        for i, line in enumerate(legend):
            y = TOP + 14 + 14 * i
            dash = f' stroke-dasharray="{line.dash}"' if line.dash else ""
            parts.append(
                f'<line x1="{x0}" x2="{x0 + 22}" y1="{y - 4}" y2="{y - 4}" '
                f'stroke="{line.colour}" stroke-width="1.5"{dash}/><text x="{x0 + 26}" '
                f'y="{y}" font-size="11">{e(line.name)}</text>'
            )
        if self.marker:
            parts.append(
                f'<line class="marker" x1="{LEFT}" x2="{LEFT}" y1="{TOP}" y2="{TOP + h}" '
                'stroke="#d62728" stroke-width="2"/>'
            )
        parts.append("</svg>")
        return "".join(parts)
