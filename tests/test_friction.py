"""The regime-aware wall friction (wallFrictionLaw dean) in both solvers, against the
correlation itself: clear flow through the slot at gap Reynolds numbers below, near and far
above the laminar range."""

import pytest

from harness.checks.verify import hele_shaw


@pytest.mark.parametrize("method", ["concentration", "mppic"])
@pytest.mark.parametrize("re", [100.0, 3000.0, 30000.0])
def test_the_pressure_drop_follows_deans_law(tmp_path, method, re):
    """Laminar at Re_w 100; Dean's c_f = 0.073 Re_w^-1/4 at 3000 and 30000
    (-dp/dx = c_f rho U^2 / w over the two faces), within 1 %."""
    r = hele_shaw.run(method, tmp_path, friction="dean", gap_reynolds=re)
    u = re * 1e-3 / (1000.0 * 0.005)
    cf = max(12 / re, 0.073 * re**-0.25)
    assert r.expected == pytest.approx(cf * 1000.0 * u**2 / 0.005 * 1.0, rel=1e-9)
    assert (r.details["friction_ratio"] > 1) == (re > 1000)
    assert r.rel_error <= 0.01, r.summary()
