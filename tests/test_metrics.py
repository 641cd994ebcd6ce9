"""Metrics on synthetic fields with known answers (no OpenFOAM)."""

import numpy as np
import pytest

from harness.results import metrics
from harness.results.fields import Grid

GRID = Grid(length=1.0, height=0.25, aperture=0.005, nx=100, ny=25)
CCP = 0.6
THRESHOLD = metrics.slurry_threshold(0.2)  # 0.1


def step_front(x_top: float, x_bottom: float) -> np.ndarray:
    """Slurry C = 0.2 upstream of a front that runs linearly from x_bottom to x_top."""
    c = np.zeros((GRID.ny, GRID.nx))
    for j, y in enumerate(GRID.y):
        xf = x_bottom + (x_top - x_bottom) * y / GRID.height
        c[j, GRID.x < xf] = 0.2
    return c


def test_threshold_is_half_the_inlet_concentration():
    assert pytest.approx(0.1) == THRESHOLD
    assert metrics.slurry_threshold(0.0, 0.3) == pytest.approx(0.15)


def test_vertical_step_front_is_located_to_the_cell_face():
    c = step_front(0.5, 0.5)
    assert metrics.front(c, GRID, THRESHOLD, "top") == pytest.approx(0.5, abs=1e-12)
    assert metrics.front(c, GRID, THRESHOLD, "bottom") == pytest.approx(0.5, abs=1e-12)


def test_inclined_front_gives_the_band_means():
    c = step_front(0.7, 0.3)
    # Bands are the top and bottom 10 % (3 rows of 25): fronts at their row centres'
    # heights, to within a cell (the step sits on cell faces).
    top_rows = GRID.y[metrics.band_rows(GRID, "top")]
    bottom_rows = GRID.y[metrics.band_rows(GRID, "bottom")]
    assert len(top_rows) == 2  # round(0.1 x 25)
    expected_top = np.mean(0.3 + 0.4 * top_rows / GRID.height)
    expected_bottom = np.mean(0.3 + 0.4 * bottom_rows / GRID.height)
    assert metrics.front(c, GRID, THRESHOLD, "top") == pytest.approx(expected_top, abs=GRID.dx)
    assert metrics.front(c, GRID, THRESHOLD, "bottom") == pytest.approx(
        expected_bottom, abs=GRID.dx
    )


def test_front_edge_cases():
    assert metrics.row_front(np.zeros(GRID.nx), GRID, THRESHOLD) == 0.0
    assert metrics.row_front(np.full(GRID.nx, 0.2), GRID, THRESHOLD) == GRID.length
    # a smeared front: C falls linearly 0.2 -> 0 across cells 40..49; crossing at C = 0.1
    row = np.zeros(GRID.nx)
    row[:40] = 0.2
    row[40:50] = np.linspace(0.2, 0.0, 12)[1:11]
    xf = metrics.row_front(row, GRID, THRESHOLD)
    assert np.interp(xf, GRID.x, row) == pytest.approx(THRESHOLD, abs=1e-12)


def triangle_bank(crest_x: float, crest_h: float, up: float, down: float) -> np.ndarray:
    """Packed cells (C = Ccp) under h(x) = crest_h - slope |x - crest_x|."""
    h = np.where(
        GRID.x < crest_x, crest_h - up * (crest_x - GRID.x), crest_h - down * (GRID.x - crest_x)
    )
    h = np.clip(h, 0, None)
    c = np.zeros((GRID.ny, GRID.nx))
    for i in range(GRID.nx):
        c[GRID.y < h[i], i] = CCP
    return c


def test_known_bank_height_area_and_slopes():
    c = triangle_bank(0.4, 0.1, up=0.5, down=0.25)
    h = metrics.bank_height_profile(c, GRID, CCP)
    assert h.max() == pytest.approx(0.1, abs=GRID.dy)
    up, down = metrics.bank_slopes(h, GRID)
    assert up == pytest.approx(0.5, rel=0.1)
    assert down == pytest.approx(-0.25, rel=0.1)
    # area of the triangle: crest_h^2 (1/up + 1/down) / 2
    m = metrics.measure(c, GRID, CCP, THRESHOLD)
    assert m["bank_area"] == pytest.approx(0.5 * 0.1**2 * (1 / 0.5 + 1 / 0.25), rel=0.05)
    assert m["suspended_area"] == 0.0
    assert m["inventory"] == pytest.approx(CCP * m["bank_area"] * GRID.aperture, rel=1e-12)


def test_no_bank_gives_nan_slopes():
    up, down = metrics.bank_slopes(np.zeros(GRID.nx), GRID)
    assert np.isnan(up) and np.isnan(down)


def test_suspended_excludes_bank_and_clear_fluid():
    c = step_front(0.5, 0.5)
    c[:5, :] = CCP  # a 5-row bank over the whole slot
    m = metrics.measure(c, GRID, CCP, THRESHOLD)
    assert m["bank_area"] == pytest.approx(5 * GRID.dy * GRID.length)
    assert m["suspended_area"] == pytest.approx((GRID.ny - 5) * GRID.dy * 0.5)


def test_difference_is_zero_for_equal_fields_and_exact_for_a_shift():
    a = step_front(0.5, 0.5)
    d = metrics.difference(a, a, CCP, THRESHOLD)
    assert d["mean_abs_difference"] == 0.0
    assert np.isnan(d["bank_mean_abs_difference"])  # no bank in either
    b = step_front(0.6, 0.6)  # 10 more columns of slurry
    d = metrics.difference(a, b, CCP, THRESHOLD)
    assert d["mean_abs_difference"] == pytest.approx(0.2 * 10 / GRID.nx)
    # suspended cells of either: the 60 columns; 10 of them differ by 0.2
    assert d["suspended_mean_abs_difference"] == pytest.approx(0.2 * 10 / 60)


def test_smoothed_difference_removes_most_parcel_noise_but_keeps_real_differences():
    rng = np.random.default_rng(1)
    a = step_front(0.5, 0.5)
    noisy = a * (1 + 0.3 * rng.standard_normal(a.shape))  # 10 parcels per cell
    d = metrics.difference(a, noisy, CCP, THRESHOLD)
    assert d["mean_abs_difference"] > 0.02
    assert d["smoothed_mean_abs_difference"] < 0.45 * d["mean_abs_difference"]
    shifted = metrics.difference(a, step_front(0.6, 0.6), CCP, THRESHOLD)
    # a front 10 columns further: the box average spreads but keeps the difference
    assert shifted["smoothed_mean_abs_difference"] == pytest.approx(0.2 * 10 / GRID.nx, rel=1e-12)
    assert np.allclose(metrics.box_average(np.full((5, 7), 0.3)), 0.3)


def test_area_equivalent_bank_height_counts_partly_filled_cells():
    c = np.zeros((GRID.ny, GRID.nx))
    c[:3, 10] = CCP  # three packed cells
    c[3, 10] = 0.75 * CCP  # a top cell three quarters full
    c[4:, 10] = 0.2  # suspension above: not bank
    c[:5, 20] = 0.52  # a loose bed: five cells at 0.87 of packing, no bank cell at all
    c[0, 30], c[2, 30] = CCP, CCP  # a packed cell above a gap does not count
    h = metrics.equivalent_height_profile(c, GRID, CCP)
    assert h[10] == pytest.approx(3.75 * GRID.dy)
    assert h[20] == pytest.approx(5 * 0.52 / CCP * GRID.dy)
    assert h[30] == pytest.approx(GRID.dy)
    # the cell count sees the packed cells only
    counted = metrics.bank_height_profile(c, GRID, CCP)
    assert counted[10] == pytest.approx(3 * GRID.dy) and counted[20] == 0.0
    m = metrics.measure(c, GRID, CCP, THRESHOLD)
    assert m["bank_height_equivalent_max"] == pytest.approx(5 * 0.52 / CCP * GRID.dy)


def test_bed_median_fraction_sees_a_loose_bed():
    c = np.zeros((GRID.ny, GRID.nx))
    c[:4, :10] = CCP  # a packed bed, 4 cells high
    c[4, :10] = 0.4  # its partly filled top cell: not part of the median
    assert metrics.bed_median_fraction(c, CCP) == pytest.approx(CCP)
    c[:4, :10] = 0.52  # a loose bed, as the lab-slot run had: no cell at 0.9 Ccp
    assert metrics.bed_median_fraction(c, CCP) == pytest.approx(0.52)
    assert metrics.bed_mask(c, CCP).sum() == 4 * 10  # the 0.4 cell tops each stack
    assert np.isnan(metrics.bed_median_fraction(np.zeros_like(c), CCP))
    assert not np.isnan(metrics.measure(c, GRID, CCP, THRESHOLD)["bed_median_fraction"])


def test_laboratory_metrics():
    """A bank 4 cells high over the first 30 columns, slurry at 0.2 to x = 0.6 above it,
    a dilute cloud at 0.015 (7.5 % of the injected 0.2) from 0.6 to 0.8 m."""
    c = np.zeros((GRID.ny, GRID.nx))
    c[:, :60] = 0.2
    c[:, 60:80] = 0.015
    c[:4, :30] = CCP
    m = metrics.measure(c, GRID, CCP, THRESHOLD)
    assert m["bank_length_norm"] == pytest.approx(0.3)
    assert m["bank_area_norm"] == pytest.approx(4 * 30 / (25 * 100))
    # the lab threshold 0.05 x 0.2 = 0.01 counts the cloud; suspended_area (0.1) does not
    assert m["suspended_area_norm"] == pytest.approx((25 * 80 - 4 * 30) / (25 * 100))
    assert m["suspended_area"] == pytest.approx((25 * 60 - 4 * 30) * GRID.cell_area)
    # stations: x = 0.25 m holds the bank (4 cells, then 0.2/0.6 of a cell: 0.2 < 0.5 Ccp
    # ends the stack), x = 0.5 and 0.75 m none
    assert m["bank_height_x25"] == pytest.approx(4 * GRID.dy)
    assert m["bank_height_x50"] == 0 and m["bank_height_x75"] == 0
