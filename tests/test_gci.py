"""Observed order and GCI on synthetic grid sequences with known answers."""

import math

import pytest

from harness.checks.gci import SAFETY_FALLBACK, SAFETY_THREE_GRIDS, grid_convergence, observed_order


def sequence(exact: float, c: float, p: float, h: float, r: float):
    return tuple(exact + c * (h * r**k) ** p for k in range(3))  # fine, medium, coarse


@pytest.mark.parametrize("p", [1.0, 2.0, 2.7])
def test_observed_order_recovers_the_exponent(p):
    f1, f2, f3 = sequence(1.0, 0.3, p, 0.01, 1.5)
    assert observed_order(f1, f2, f3, 1.5) == pytest.approx(p, rel=1e-10)


def test_gci_bounds_the_true_error_of_the_fine_grid():
    exact, r, p = 2.0, 1.5, 2.0
    f1, f2, f3 = sequence(exact, 5.0, p, 0.02, r)
    study = grid_convergence(f1, f2, f3, r, formal_order=2.0)
    assert study.credible and study.safety_factor == SAFETY_THREE_GRIDS
    true_error = abs(f1 - exact) / abs(f1)
    # For an exact power law the Richardson estimate is exact: GCI = 1.25 x true error.
    assert study.gci_fine == pytest.approx(SAFETY_THREE_GRIDS * true_error, rel=1e-9)


def test_oscillatory_convergence_falls_back_to_formal_order_and_fs3():
    study = grid_convergence(1.00, 1.02, 0.99, 1.5, formal_order=2.0)
    assert not study.credible and study.observed_order is None
    assert study.order_used == 2.0 and study.safety_factor == SAFETY_FALLBACK
    assert study.gci_fine == pytest.approx(3.0 * 0.02 / (1.5**2 - 1))
    assert "no monotonic convergence" in study.note


def test_implausible_order_is_not_credible():
    # p = ln(0.5/0.001)/ln 2 ~ 9: far beyond a second-order scheme
    study = grid_convergence(1.0, 1.001, 1.501, 2.0, formal_order=2.0)
    assert not study.credible and study.observed_order == pytest.approx(math.log(500) / math.log(2))
    assert study.safety_factor == SAFETY_FALLBACK


def test_identical_values_give_zero_gci_and_bad_ratio_is_refused():
    assert grid_convergence(0.5, 0.5, 0.5, 1.5, 2.0).gci_fine == 0.0
    with pytest.raises(ValueError, match="ratio"):
        grid_convergence(1, 2, 3, 1.0, 2.0)
