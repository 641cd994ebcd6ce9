"""One animated figure per run: both methods stacked (and their difference), a frame per
time of the time explorer, as a GIF written by Pillow (it comes with matplotlib; no codec
needed). The frames are the fields through the report's colour maps, pixel for pixel:
drawing them with matplotlib took 2 s a frame. The report links the file."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..results.remap import on_common_grid
from ..results.store import Results
from . import figures
from .explorer import frame_times, nearest

FILE = "animation.gif"
#: Frames a second: the paper case's 8 written times take 2 s.
FPS = 4
#: Width of a panel [px]; its height follows the slot's aspect ratio.
WIDTH = 480
TITLE = 16  # px of caption above each panel


def _rgb(c: np.ndarray, low: float, high: float, cmap: str) -> np.ndarray:
    """(ny, nx) values -> (ny, nx, 3) uint8, the top row first (image order)."""
    import matplotlib

    scaled = np.clip((np.nan_to_num(c) - low) / (high - low), 0.0, 1.0)
    rgba = matplotlib.colormaps[cmap](scaled[::-1])
    return np.asarray(np.rint(rgba[..., :3] * 255), dtype=np.uint8)


def _scaled(rgb: np.ndarray, width: int, height: int) -> np.ndarray:
    """Nearest-cell upscaling, so a cell stays a sharp block."""
    rows = np.minimum((np.arange(height) * rgb.shape[0]) // height, rgb.shape[0] - 1)
    cols = np.minimum((np.arange(width) * rgb.shape[1]) // width, rgb.shape[1] - 1)
    return rgb[rows][:, cols]


def draw_animation(res: Results, path: Path) -> Path | None:
    """path (a GIF) with a frame per explorer time; None when no label has fields."""
    if not res.fields:
        return None
    from PIL import Image, ImageDraw

    times = frame_times(res)
    labels = list(res.fields)
    length = float(res.grid.get("length", 4.0))
    height = round(WIDTH * float(res.grid.get("height", 1.0)) / length)
    cp = res.close_packing
    common = (
        [t for t in res.fields[labels[0]] if t in res.fields[labels[1]]] if len(labels) == 2 else []
    )
    rows = len(labels) + (1 if common else 0)
    frames = []
    for t in times:
        image = Image.new("RGB", (WIDTH, rows * (height + TITLE)), "white")
        draw = ImageDraw.Draw(image)
        panels: list[tuple[str, np.ndarray]] = []
        for label in labels:
            shown = nearest(list(res.fields[label]), t)
            rgb = _rgb(res.fields[label][shown], 0.0, cp, figures.FRACTION_CMAP)
            panels.append((f"{label}, t = {float(shown):g} s", rgb))
        if common:
            shown = nearest(common, t)
            a, b = (res.fields[lb][shown] for lb in labels)
            d = np.subtract(*on_common_grid(a, b))
            title = f"{labels[0]} - {labels[1]} (-{cp:g} to {cp:g}), t = {float(shown):g} s"
            panels.append((title, _rgb(d, -cp, cp, figures.DIFFERENCE_CMAP)))
        for row, (title, rgb) in enumerate(panels):
            top = row * (height + TITLE)
            draw.text((4, top + 2), title, fill="black")
            image.paste(Image.fromarray(_scaled(rgb, WIDTH, height)), (0, top + TITLE))
        frames.append(image.convert("P", palette=Image.Palette.ADAPTIVE))
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=int(1000 / FPS), loop=0)
    return path
