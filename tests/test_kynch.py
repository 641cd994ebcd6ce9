"""Kynch's batch sedimentation for the closures' flux (harness/checks/kynch.py), checked
against hand-computable cases and against a direct solution of C_t - F(C)_y = 0."""

import numpy as np
import pytest

from harness.checks.kynch import lower_convex_hull, sedimentation
from harness.closures import Closures

PAPER = Closures(1000.0, 1e-2, 2500.0, 6e-4)


def test_the_interface_falls_at_the_hindered_speed_of_the_suspension():
    for c0 in (0.001, 0.2, 0.5):
        s = sedimentation(PAPER, c0)
        assert s.interface_speed == pytest.approx((1 - c0) * PAPER.settling_speed(c0), rel=1e-12)


def test_a_concave_flux_gives_one_shock_to_close_packing():
    # Without a convex part the lower convex envelope is the chord: Kynch's single shock.
    class Concave:
        close_packing = 0.6

        def kynch_flux(self, c):
            return c * (0.6 - c) if 0 < c < 0.6 else 0.0

    s = sedimentation(Concave(), 0.2)  # type: ignore[arg-type]
    assert s.construction == "shock" and s.front_concentration == 0.6
    assert s.bed_rise_speed == pytest.approx(0.2 * 0.4 / (0.6 - 0.2), rel=1e-12)


def test_the_hull_is_the_lower_convex_envelope():
    x = np.linspace(0, 1, 11)
    y = np.array([1, 0.2, 0.5, 0.1, 0.6, 0.0, 0.4, 0.3, 0.9, 0.05, 0.5])
    hull = lower_convex_hull(x, y)
    assert hull[0] == 0 and hull[-1] == 10
    for i in range(len(x)):  # every point lies on or above the envelope
        assert y[i] >= np.interp(x[i], x[hull], y[hull]) - 1e-12


def test_the_rising_front_matches_a_direct_solution_of_the_conservation_law():
    # Godunov on a fine column: the level where C falls to (C0 + C1)/2 rises at Kynch's speed.
    c0, n, height = 0.2, 2000, 0.05
    s = sedimentation(PAPER, c0)
    dy = height / n
    grid = np.linspace(0, 0.6, 2001)
    flux = np.array([PAPER.kynch_flux(c) for c in grid])
    peak = grid[np.argmax(flux)]
    fpeak = flux.max()

    def F(c):
        return np.interp(c, grid, flux)

    def godunov(up, down):  # from the cell above (up) into the cell below (down)
        f_up, f_down = F(up), F(down)
        out = np.where(up <= down, np.minimum(f_up, f_down), np.maximum(f_up, f_down))
        return np.where((up > down) & (down <= peak) & (peak <= up), fpeak, out)

    c = np.full(n, c0)
    dt = 0.4 * dy / 0.05
    t, levels, times = 0.0, [], []
    level = (c0 + s.front_concentration) / 2
    while t < 0.4 * s.meeting_time(height):
        face = godunov(c[1:], c[:-1])  # flux down through the faces between cells
        c[:-1] += dt / dy * face
        c[1:] -= dt / dy * face
        t += dt
        k = int(np.argmax(c < level))
        times.append(t)
        levels.append((k + 0.5) * dy)
    speed = np.polyfit(times[len(times) // 4 :], levels[len(levels) // 4 :], 1)[0]
    assert speed == pytest.approx(s.bed_rise_speed, rel=0.02)


def test_the_final_bed_holds_every_particle_at_close_packing():
    s = sedimentation(PAPER, 0.3)
    assert s.final_bed_height(0.1) == pytest.approx(0.3 * 0.1 / 0.6)
    assert s.meeting_time(0.1) == pytest.approx(0.1 / (s.interface_speed + s.bed_rise_speed))
