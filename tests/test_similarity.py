"""harness/similarity.py (lock exchange in a confined porous layer / Hele-Shaw slot) against
two solvers written here, independently of the module: an RK4 shooting solution of the
similarity ODE and an explicit finite-volume solution of the PDE from the step."""

import math

import numpy as np
import pytest

from harness.checks.similarity import (
    diffusivity,
    eta_at,
    lock_exchange_profile,
    nose_eta,
    nose_positions,
    similarity_f,
)

# A slot with D = 1 m^2/s exactly, so x = eta at t = 1 s.
UNIT = dict(permeability=1.0, drho=1.0, g=1.0, height=1.0, mu=1.0)
# A realistic one: 1 mm slot (k = b^2/12), brine/water, 0.1 m high.
SLOT = dict(permeability=1e-6 / 12, drho=20.0, g=9.81, height=0.1, mu=1e-3)


# --- independent solver 1: shooting on the similarity ODE ------------------------------
# Integrating -(eta/2) F' = (F(1-F)F')' once from the heavy nose (zero flux, F = 0) gives
# F(1-F)F' = -(eta F + M)/2 with M(eta) = int_eta^eta_N F. In s = eta_N - eta:
#   dF/ds = (eta F + M) / (2 F (1 - F)),  dM/ds = F.
# The nose is singular (F = 0), so start at s0 from the series F = a s + b s^2,
# a = eta_N/2, b = (eta_N^2 - 1)/8 (obtained by substituting the series).


def _shoot(eta_n, s_out=(), h=1e-3, s0=1e-4):
    """F(0) for trial nose eta_n (F values at s_out too). F(0) > 1/2 means eta_n too big."""
    a, b = eta_n / 2, (eta_n**2 - 1) / 8
    s, f, m = s0, a * s0 + b * s0**2, a * s0**2 / 2 + b * s0**3 / 3

    def rhs(s, f, m):
        return (((eta_n - s) * f + m) / (2 * f * (1 - f)), f)

    marks = sorted(set(s_out) | {eta_n})
    out = {}
    for target in marks:
        nsub = max(1, math.ceil((target - s) / h))
        ds = (target - s) / nsub
        for _ in range(nsub):
            k1 = rhs(s, f, m)
            k2 = rhs(s + ds / 2, f + ds / 2 * k1[0], m + ds / 2 * k1[1])
            k3 = rhs(s + ds / 2, f + ds / 2 * k2[0], m + ds / 2 * k2[1])
            k4 = rhs(s + ds, f + ds * k3[0], m + ds * k3[1])
            f += ds / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            m += ds / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
            s += ds
            if f >= 0.5 and s < eta_n - 1e-12:
                return 1.0, out  # F passed 1/2 before eta = 0: overshoot, stop early
        out[target] = f
    return f, out


def _shooting_nose_eta():
    lo, hi = 0.5, 3.0
    assert _shoot(lo)[0] < 0.5 < _shoot(hi)[0]  # a genuine bracket
    while hi - lo > 1e-12:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _shoot(mid)[0] > 0.5 else (mid, hi)
    return 0.5 * (lo + hi)


def test_nose_eta_matches_shooting_to_1e6():
    eta_n = _shooting_nose_eta()
    # RK4 at h = 1e-3 and the O(s0^3) start error are ~1e-11; 1e-6 is the brief's target.
    assert abs(nose_eta() - eta_n) / eta_n < 1e-6


def test_profile_matches_shooting():
    eta_n = _shooting_nose_eta()
    s_out = np.linspace(0.05, 0.95, 10) * eta_n
    _, out = _shoot(eta_n, s_out=s_out)
    shot = np.array([out[s] for s in sorted(out) if s < eta_n])
    assert np.max(np.abs(similarity_f(eta_n - np.sort(s_out)) - shot)) < 1e-6


def test_profile_satisfies_the_ode_across_the_whole_range():
    # Central differences on the module's profile, including eta = 0 where the two
    # halves meet; the residual of -(eta/2)F' - (F(1-F)F')' must vanish.
    eta, f = lock_exchange_profile(4001)
    d = eta[1] - eta[0]
    fp = np.gradient(f, d)
    flux = f * (1 - f) * fp
    resid = -(eta / 2) * fp - np.gradient(flux, d)
    inner = slice(2, -2)  # one-sided differences at the ends
    assert np.max(np.abs(resid[inner])) < 1e-6
    # Nose condition: -F' = eta_N/2 where F -> 0 (front moves with the fluid).
    assert abs(-fp[-2] - nose_eta() / 2) < 1e-6


# --- independent solver 2: explicit finite volumes on the PDE --------------------------


def _finite_volume(ncell=400, half_width=1.5, times=(0.25, 1.0), cfl=0.9):
    """df/dt = (f(1-f) f_x)_x, D = 1, from the step f = 1 (x < 0), 0 (x > 0), no-flux walls.

    Face diffusivity from the face-averaged f: averaging f(1-f) instead would give zero
    flux between a cell with f = 1 and one with f = 0, and the step would never move.
    """
    dx = 2 * half_width / ncell
    x = -half_width + dx * (np.arange(ncell) + 0.5)
    f = np.where(x < 0, 1.0, 0.0)
    dt_max = cfl * dx**2 / (2 * 0.25)  # explicit limit, max f(1-f) = 1/4
    t, snapshots = 0.0, {}
    for t_end in times:
        nstep = math.ceil((t_end - t) / dt_max)
        r = (t_end - t) / nstep / dx**2
        for _ in range(nstep):
            ff = 0.5 * (f[1:] + f[:-1])
            flux = ff * (1 - ff) * (f[1:] - f[:-1])
            f[1:-1] += r * (flux[1:] - flux[:-1])
            f[0] += r * flux[0]
            f[-1] -= r * flux[-1]
        t = t_end
        snapshots[t] = f.copy()
    return x, dx, snapshots


def _crossing(x, f, level):
    i = np.nonzero((f[:-1] - level) * (f[1:] - level) <= 0)[0][0]
    return x[i] + (level - f[i]) * (x[i + 1] - x[i]) / (f[i + 1] - f[i])


@pytest.fixture(scope="module")
def pde():
    return _finite_volume()


def test_pde_solution_matches_similarity_profile(pde):
    x, dx, snaps = pde
    for t, f in snaps.items():
        exact = similarity_f(x / math.sqrt(t))
        # Tolerance: the scheme smears the degenerate fronts over about a cell, an error
        # of at most ~|F'| dx/2 = dx/4 (1.9e-3 here); measured 6e-4 (t = 0.25), 4e-4
        # (t = 1). A nose off by 1 % would show as 5e-3 near the fronts.
        assert np.max(np.abs(f - exact)) < dx / 4, t


def test_pde_front_positions_match_eta_at(pde):
    x, dx, snaps = pde
    f = snaps[1.0]
    for level in (0.05, 0.95):
        # Brief: within 1 %. Measured ~3e-5 relative; the front is resolved to well
        # below a cell (dx/0.9 = 0.8 %), so 1e-3 still has margin.
        got, want = _crossing(x, f, level), eta_at(level)
        assert abs(got - want) < 1e-3 * abs(want), level
    # Volume conservation of the scheme, and the noses did not reach the walls.
    assert abs(f.sum() * dx - 1.5) < 1e-10
    assert f[0] == 1.0 and f[-1] == 0.0


# --- properties of the module ---------------------------------------------------------


@pytest.mark.parametrize("n", [2001, 2000])
def test_symmetry(n):
    eta, f = lock_exchange_profile(n)
    assert eta[0] == -nose_eta() and eta[-1] == nose_eta()
    assert np.max(np.abs(eta + eta[::-1])) < 1e-12
    assert np.max(np.abs(f[::-1] - (1 - f))) < 1e-6
    assert f[0] == 1.0 and f[-1] == 0.0 and np.all(np.diff(f) < 0)
    p = np.linspace(0.01, 0.99, 99)
    assert max(abs(eta_at(q) + eta_at(1 - q)) for q in p) < 1e-6


def test_eta_at_inverts_profile():
    assert eta_at(0.5) == 0.0
    eta, f = lock_exchange_profile(20001)
    for q in (0.01, 0.05, 0.3, 0.7, 0.95):
        assert abs(eta_at(q) - np.interp(q, f[::-1], eta[::-1])) < 1e-9
        assert abs(similarity_f(eta_at(q)) - q) < 1e-12
    assert eta_at(0.05) == pytest.approx(0.9, abs=1e-12)
    for bad in (0.0, 1.0, -0.1, 1.5):
        with pytest.raises(ValueError):
            eta_at(bad)


def test_mass_is_conserved():
    # int (F - step) d eta = 0, step = 1 for eta < 0, 0 for eta > 0; trapezoid per half
    # (the step jumps at eta = 0, which is a grid point for odd n).
    eta, f = lock_exchange_profile(2001)
    mid = len(eta) // 2
    assert eta[mid] == 0.0

    def trapezoid(y, x):  # np.trapezoid needs numpy >= 2; pyproject allows 1.24
        return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))

    light = trapezoid(f[: mid + 1] - 1, eta[: mid + 1])
    heavy = trapezoid(f[mid:], eta[mid:])
    assert abs(heavy) > 0.2  # the integral is not trivially zero on each side
    assert abs(light + heavy) < 1e-10


def test_cached_profile_cannot_be_corrupted():
    _eta, f = lock_exchange_profile(101)
    f[:] = 7.0
    assert lock_exchange_profile(101)[1][0] == 1.0


def test_diffusivity_value():
    # 1e-6/12 m^2 * 20 kg/m^3 * 9.81 m/s^2 * 0.1 m / 1e-3 Pa s
    assert diffusivity(**SLOT) == pytest.approx(1.635e-3, rel=1e-12)
    with pytest.raises(ValueError):
        diffusivity(**{**SLOT, "mu": 0.0})


def test_nose_positions_values_and_scaling():
    xh, xl = nose_positions(1.0, **UNIT)
    assert (xh, xl) == pytest.approx((0.9, -0.9), abs=1e-12)
    assert nose_positions(1.0, **UNIT, fraction=0.25) == pytest.approx((0.5, -0.5), abs=1e-12)

    t = 30.0
    base = nose_positions(t, **SLOT)
    assert base[0] == pytest.approx(eta_at(0.05) * math.sqrt(diffusivity(**SLOT) * t))
    # sqrt(t)
    assert np.allclose(nose_positions(4 * t, **SLOT), 2 * np.array(base), rtol=1e-12)
    # sqrt(D), through each factor of D
    assert np.allclose(
        nose_positions(t, **{**SLOT, "permeability": 9 * SLOT["permeability"]}),
        3 * np.array(base),
        rtol=1e-12,
    )
    assert np.allclose(
        nose_positions(t, **{**SLOT, "drho": 4 * SLOT["drho"]}), 2 * np.array(base), rtol=1e-12
    )
    assert np.allclose(
        nose_positions(t, **{**SLOT, "mu": 4 * SLOT["mu"]}), 0.5 * np.array(base), rtol=1e-12
    )
    # array t
    ts = np.array([1.0, 4.0, 9.0])
    xh, xl = nose_positions(ts, **UNIT)
    assert np.allclose(xh, 0.9 * np.sqrt(ts)) and np.allclose(xl, -0.9 * np.sqrt(ts))
    with pytest.raises(ValueError):
        nose_positions(-1.0, **UNIT)
