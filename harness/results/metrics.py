"""Measurements on fields: pure functions of arrays on the structured (ny, nx) grid, the same
code for both methods. Row 0 of an array is the bottom of the slot, column 0 the inlet.

Definitions (the report quotes DEFINITIONS):
"""

from __future__ import annotations

import numpy as np

from .fields import Grid

#: A cell is in the sandbank at BANK_FRACTION of close packing or more.
BANK_FRACTION = 0.9
#: A cell holds slurry at SLURRY_FRACTION of the inlet concentration or more.
SLURRY_FRACTION = 0.5
#: The top and bottom fronts are averaged over this fraction of the slot height (>= 1 row).
FRONT_BAND = 0.1
#: The area-equivalent bank height of a column counts the cells from the bottom up while
#: their fraction is at least this fraction of close packing.
EQUIVALENT_FRACTION = 0.5
#: A bank face is fitted where the column height lies in this range of the crest height.
FACE_RANGE = (0.1, 0.9)
#: The laboratory metrics (slot experiments report these) count a cell as suspended at this
#: fraction of the injected concentration: a tracer-like threshold, ten times below the
#: slurry threshold, so the dilute cloud above a bank counts (suspended_area at
#: SLURRY_FRACTION is reported beside it).
LAB_SUSPENDED_FRACTION = 0.05
#: Stations (fractions of the slot length) where the bank height is reported in time.
STATIONS = (0.25, 0.5, 0.75)
#: Half-width (cells) of the box average behind the smoothed difference: MP-PIC's cell
#: fraction carries parcel noise (relative 1/sqrt(parcels per cell), about 0.3 at 10), which
#: alone makes mean |C - alpha_p| about 0.02 where the methods agree (Re 10); a 3 x 3 average
#: cuts that floor to about 0.008.
SMOOTHING_HALF_WIDTH = 1

DEFINITIONS = {
    "slurry": f"cells with particle fraction >= {SLURRY_FRACTION} x the inlet concentration",
    "bank": f"cells with particle fraction >= {BANK_FRACTION} x close packing",
    "suspended": "slurry cells that are not bank cells",
    "top_front": f"x [m] of the downstream edge of the slurry (threshold crossing, linear "
    f"between cells), averaged over the rows in the top {FRONT_BAND:.0%} of the slot",
    "bottom_front": f"the same over the rows in the bottom {FRONT_BAND:.0%} (bank cells count "
    f"as slurry)",
    "bank_height": "bank cells in a column times the cell height [m] (a cell count)",
    "bank_height_equivalent": f"the packed height of a column [m]: the sum of fraction/close "
    f"packing x cell height over its cells from the bottom up while the fraction is at least "
    f"{EQUIVALENT_FRACTION:g} x close packing (below cell resolution: a loose or partly filled "
    f"top cell counts by how full it is)",
    "bank_area": "area of the bank cells [m2]",
    "bed_median_fraction": "median particle fraction of the settled bed: the cells of each "
    "column's area-equivalent stack below its top cell (the top one is partly filled); a bed "
    "compacted under its weight sits near close packing, a loose one well below",
    "bank_upstream_slope": f"dh/dx of a straight-line fit to the bank height upstream of its "
    f"crest, where h is {FACE_RANGE[0]:.0%}-{FACE_RANGE[1]:.0%} of the crest",
    "bank_downstream_slope": "the same downstream of the crest (negative: the height falls)",
    "suspended_area": "area of the suspended cells [m2]",
    "bank_length_norm": "length along the bottom of the columns that hold bank cells, over "
    "the slot length",
    "bank_area_norm": "area of the bank cells over the slot's area",
    "suspended_area_norm": f"area of the cells at >= {LAB_SUSPENDED_FRACTION} x the injected "
    f"concentration that are not bank, over the slot's area (a laboratory threshold; "
    f"suspended_area uses {SLURRY_FRACTION} x)",
    **{
        f"bank_height_x{round(100 * s):02d}": f"area-equivalent bank height [m] of the "
        f"column at x = {s:g} x the slot length"
        for s in STATIONS
    },
    "max_fraction": "the largest particle fraction of a cell",
    "inventory": "particle volume in the slot, sum of fraction x aperture x cell area [m3]",
    "injected": "particle volume that entered through the inlet, from the solver's balance [m3]",
    "balance_error": "(inventory + particle volume that left - injected) / injected, from the "
    "solver's own balance",
    "mean_abs_difference": "area-weighted mean |fraction A - fraction B| over the whole slot",
    "bank_mean_abs_difference": "the same over the cells that either method has in its bank",
    "suspended_mean_abs_difference": "the same over the cells that either method has suspended",
    "smoothed_mean_abs_difference": f"mean |A - B| of the two fields each averaged over "
    f"{2 * SMOOTHING_HALF_WIDTH + 1} x "
    f"{2 * SMOOTHING_HALF_WIDTH + 1} cells (edges replicated): "
    f"the difference without most of the MP-PIC parcel noise",
}
__doc__ += "\n".join(f"- {k}: {v}" for k, v in DEFINITIONS.items())


def slurry_threshold(inlet_concentration: float, initial_concentration: float = 0.0) -> float:
    reference = inlet_concentration if inlet_concentration > 0 else initial_concentration
    return SLURRY_FRACTION * reference if reference > 0 else 1e-3


def bank_mask(c: np.ndarray, close_packing: float) -> np.ndarray:
    return c >= BANK_FRACTION * close_packing


def slurry_mask(c: np.ndarray, threshold: float) -> np.ndarray:
    return c >= threshold


def suspended_mask(c: np.ndarray, threshold: float, close_packing: float) -> np.ndarray:
    return slurry_mask(c, threshold) & ~bank_mask(c, close_packing)


def bank_height_profile(c: np.ndarray, grid: Grid, close_packing: float) -> np.ndarray:
    """Bank height [m] of each column (x)."""
    return bank_mask(c, close_packing).sum(axis=0) * grid.dy


def equivalent_height_profile(c: np.ndarray, grid: Grid, close_packing: float) -> np.ndarray:
    """Area-equivalent bank height [m] of each column (DEFINITIONS)."""
    full = np.minimum(c / close_packing, 1.0)
    dense = c >= EQUIVALENT_FRACTION * close_packing
    # cells below the first non-dense cell of each column, counted from the bottom (row 0)
    contiguous = np.cumprod(dense, axis=0).astype(bool)
    return np.where(contiguous, full, 0.0).sum(axis=0) * grid.dy


def bed_mask(c: np.ndarray, close_packing: float) -> np.ndarray:
    """The settled bed's cells (DEFINITIONS["bed_median_fraction"])."""
    dense = c >= EQUIVALENT_FRACTION * close_packing
    contiguous = np.cumprod(dense, axis=0).astype(bool)
    below_top = np.zeros_like(contiguous)
    below_top[:-1] = contiguous[:-1] & contiguous[1:]
    return below_top


def bed_median_fraction(c: np.ndarray, close_packing: float) -> float:
    bed = bed_mask(c, close_packing)
    return float(np.median(c[bed])) if bed.any() else float("nan")


def inventory(c: np.ndarray, grid: Grid, aperture: np.ndarray | float | None = None) -> float:
    w = grid.aperture if aperture is None else aperture
    return float(np.sum(c * w) * grid.cell_area)


def row_front(row: np.ndarray, grid: Grid, threshold: float) -> float:
    """x [m] where a row's fraction last falls below threshold going downstream; 0 if the
    row holds no slurry, the slot length if the slurry reaches the outlet."""
    above = np.flatnonzero(row >= threshold)
    if above.size == 0:
        return 0.0
    i = int(above[-1])
    if i == grid.nx - 1:
        return grid.length
    c0, c1 = row[i], row[i + 1]
    return float(grid.x[i] + grid.dx * (c0 - threshold) / (c0 - c1))


def band_rows(grid: Grid, where: str) -> np.ndarray:
    n = max(1, round(FRONT_BAND * grid.ny))
    return np.arange(grid.ny - n, grid.ny) if where == "top" else np.arange(n)


def front(c: np.ndarray, grid: Grid, threshold: float, where: str) -> float:
    """Mean slurry-front position [m] over the top or bottom band of rows."""
    return float(np.mean([row_front(c[j], grid, threshold) for j in band_rows(grid, where)]))


def bank_slopes(height: np.ndarray, grid: Grid) -> tuple[float, float]:
    """(upstream, downstream) dh/dx of the bank faces; NaN where a face has < 2 points."""
    crest = float(height.max())
    if crest <= 0:
        return float("nan"), float("nan")
    k = int(np.argmax(height))
    lo, hi = FACE_RANGE[0] * crest, FACE_RANGE[1] * crest
    on_face = (height >= lo) & (height <= hi)

    def fit(sel: np.ndarray) -> float:
        idx = np.flatnonzero(sel)
        if idx.size < 2:
            return float("nan")
        return float(np.polyfit(grid.x[idx], height[idx], 1)[0])

    cols = np.arange(grid.nx)
    return fit(on_face & (cols < k)), fit(on_face & (cols > k))


def measure(
    c: np.ndarray,
    grid: Grid,
    close_packing: float,
    threshold: float,
    aperture: np.ndarray | float | None = None,
) -> dict[str, float]:
    """Every per-time metric of one field."""
    height = bank_height_profile(c, grid, close_packing)
    equivalent = equivalent_height_profile(c, grid, close_packing)
    up, down = bank_slopes(height, grid)
    bank = bank_mask(c, close_packing)
    lab_threshold = threshold / SLURRY_FRACTION * LAB_SUSPENDED_FRACTION
    slot_area = grid.nx * grid.ny * grid.cell_area
    stations = {
        f"bank_height_x{round(100 * s):02d}": float(equivalent[min(grid.nx - 1, int(s * grid.nx))])
        for s in STATIONS
    }
    return {
        "top_front": front(c, grid, threshold, "top"),
        "bottom_front": front(c, grid, threshold, "bottom"),
        "bank_area": float(bank_mask(c, close_packing).sum() * grid.cell_area),
        "bank_height_max": float(height.max()),
        "bank_height_mean": float(height.mean()),
        "bank_height_equivalent_max": float(equivalent.max()),
        "bank_height_equivalent_mean": float(equivalent.mean()),
        "bed_median_fraction": bed_median_fraction(c, close_packing),
        "bank_upstream_slope": up,
        "bank_downstream_slope": down,
        "suspended_area": float(suspended_mask(c, threshold, close_packing).sum() * grid.cell_area),
        "bank_length_norm": float(bank.any(axis=0).sum() / grid.nx),
        "bank_area_norm": float(bank.sum() * grid.cell_area / slot_area),
        "suspended_area_norm": float(
            suspended_mask(c, lab_threshold, close_packing).sum() * grid.cell_area / slot_area
        ),
        **stations,
        "max_fraction": float(c.max()),
        "inventory": inventory(c, grid, aperture),
    }


def box_average(c: np.ndarray, half_width: int = SMOOTHING_HALF_WIDTH) -> np.ndarray:
    """Mean over the (2k+1) x (2k+1) cells around each cell, edge cells replicated."""
    k = half_width
    if k <= 0:
        return c
    padded = np.pad(c, k, mode="edge")
    n = 2 * k + 1
    total = np.zeros_like(c, dtype=float)
    for i in range(n):
        for j in range(n):
            total += padded[i : i + c.shape[0], j : j + c.shape[1]]
    return total / n**2


def difference(
    a: np.ndarray, b: np.ndarray, close_packing: float, threshold: float
) -> dict[str, float]:
    """Area-weighted mean |a - b| over the slot, the bank cells and the suspended cells
    (a cell counts when either field has it in the mask); NaN for an empty mask."""
    diff = np.abs(a - b)

    def mean_over(mask: np.ndarray) -> float:
        return float(diff[mask].mean()) if mask.any() else float("nan")

    return {
        "mean_abs_difference": float(diff.mean()),
        "bank_mean_abs_difference": mean_over(
            bank_mask(a, close_packing) | bank_mask(b, close_packing)
        ),
        "suspended_mean_abs_difference": mean_over(
            suspended_mask(a, threshold, close_packing)
            | suspended_mask(b, threshold, close_packing)
        ),
        "smoothed_mean_abs_difference": float(np.abs(box_average(a) - box_average(b)).mean()),
    }
