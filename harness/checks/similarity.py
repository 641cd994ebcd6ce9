"""Similarity solution of the viscous lock exchange in a confined porous layer / Hele-Shaw slot.

Huppert & Woods (1995), J. Fluid Mech. 292, "Gravity-driven flows in porous layers".
A layer of height H between impermeable horizontal walls, permeability k, equal
viscosities mu; at t = 0 heavy fluid (rho + drho) fills x < 0 and light fluid x > 0.
In the long-wave (Dupuit) limit the heavy fraction of the depth, f = h/H, obeys

    df/dt = d/dx( D f (1 - f) df/dx ),    D = k drho g H / mu,

(no porosity factor: a Hele-Shaw slot, k = b^2/12, has porosity 1; for a porous
medium of porosity phi divide D by phi). From the step f(x, 0) = 1 - H(x) the solution
is self-similar, f = F(eta) with eta = x / sqrt(D t), and

    -(eta/2) F' = ( F (1 - F) F' )',   F -> 1 (eta -> -inf),  F -> 0 (eta -> +inf).

Closed form. For equal viscosities this problem is solved exactly by the straight
interface

    F(eta) = (1 - eta) / 2   on |eta| <= 1,   F = 1 for eta <= -1,  F = 0 for eta >= 1,

so eta_N = 1 and F = fraction at eta = 1 - 2 fraction. Check by substitution: F' = -1/2,
so the left side is eta/4 and the right side is -(1/2)(1 - 2F) F' = (1 - 2F)/4 = eta/4.
The fronts are consistent with the nose condition: the heavy fluid moves with speed
-(1 - F) F' sqrt(D/t), which tends to sqrt(D/t)/2 as F -> 0, and the nose
x_N = eta_N sqrt(D t) moves at eta_N sqrt(D/t)/2, so -F'(eta_N) = eta_N/2, i.e. the
local behaviour F ~ (eta_N/2)(eta_N - eta) that a shooting method would start from;
the zero-flux conditions F(1 - F)F' = 0 hold at both noses and the profile is
continuous, so it is the (unique) weak solution of the Riemann problem. It has the
symmetry F(-eta) = 1 - F(eta) and conserves volume: the integral of F - (1 - H(eta))
is zero.

We therefore evaluate the exact profile rather than integrating the ODE: that is the
most robust method there is (eta_N exact to rounding). tests/test_similarity.py checks
it independently against an RK4 shooting solution of the ODE (from the nose, bisection
on eta_N for F(0) = 1/2) and against an explicit finite-volume solution of the PDE.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

#: Similarity position of the heavy nose (the light nose is at -NOSE_ETA); exact.
NOSE_ETA = 1.0


def similarity_f(eta):
    """F(eta): depth fraction of heavy fluid at eta = x / sqrt(D t) (array or scalar)."""
    eta = np.asarray(eta, dtype=float)
    # The clip puts the pure-fluid plateaux outside the noses.
    return np.clip(0.5 * (NOSE_ETA - eta) / NOSE_ETA, 0.0, 1.0)


@lru_cache(maxsize=8)
def _profile(n: int) -> tuple[np.ndarray, np.ndarray]:
    eta = np.linspace(-NOSE_ETA, NOSE_ETA, n)
    if n % 2:
        eta[n // 2] = 0.0  # linspace rounding; keep F(0) = 1/2 on the grid exactly
    f = similarity_f(eta)
    # Read-only so a cached array cannot be corrupted by a caller.
    eta.flags.writeable = False
    f.flags.writeable = False
    return eta, f


def lock_exchange_profile(n: int = 2001) -> tuple[np.ndarray, np.ndarray]:
    """(eta, f): the similarity profile at n equally spaced points on [-eta_N, eta_N].

    f decreases from 1 at the light nose (eta = -eta_N) to 0 at the heavy nose
    (eta = +eta_N). The arrays are fresh copies (the cached ones are read-only).
    """
    if int(n) != n or n < 2:
        raise ValueError(f"need an integer n >= 2, got {n!r}")
    eta, f = _profile(int(n))
    return eta.copy(), f.copy()


def nose_eta() -> float:
    """eta_N: the heavy nose is at x = eta_N sqrt(D t), the light nose at -eta_N sqrt(D t)."""
    return NOSE_ETA


def eta_at(fraction: float) -> float:
    """The eta where f = fraction, 0 < fraction < 1 (eta_at(0.5) == 0).

    Inverse of the profile. The profile is linear, so interpolating it on any grid gives
    the same value as this direct inversion.
    """
    fraction = float(fraction)
    if not 0.0 < fraction < 1.0:
        raise ValueError(f"fraction must be in (0, 1), got {fraction!r}")
    return NOSE_ETA * (1.0 - 2.0 * fraction)


def diffusivity(permeability: float, drho: float, g: float, height: float, mu: float) -> float:
    """D = k drho g H / mu in m^2/s (SI inputs: m^2, kg/m^3, m/s^2, m, Pa s).

    For a Hele-Shaw slot of aperture b use permeability = b^2 / 12.
    """
    for name, value in (
        ("permeability", permeability),
        ("drho", drho),
        ("g", g),
        ("height", height),
        ("mu", mu),
    ):
        if not value > 0.0:
            raise ValueError(f"{name} must be positive, got {value!r}")
    return permeability * drho * g * height / mu


def nose_positions(
    t: ArrayLike,
    permeability: float,
    drho: float,
    g: float,
    height: float,
    mu: float,
    fraction: float = 0.05,
) -> tuple[Any, Any]:
    """(x_heavy, x_light) relative to the lock at x = 0, at time t (s; scalar or array).

    x_heavy > 0: where the heavy depth fraction f falls to `fraction` (heavy nose, along
    the bottom); x_light < 0: where f rises to 1 - `fraction` (light nose, along the
    top). A fraction above 0 measures a front that a finite-resolution field can
    resolve; fraction -> 0 gives the true noses at +-eta_N sqrt(D t).
    """
    if not 0.0 < fraction <= 0.5:
        raise ValueError(f"fraction must be in (0, 0.5], got {fraction!r}")
    t = np.asarray(t, dtype=float)
    if np.any(t < 0.0):
        raise ValueError("t must be >= 0")
    scale = np.sqrt(diffusivity(permeability, drho, g, height, mu) * t)
    x_heavy = eta_at(fraction) * scale
    x_light = eta_at(1.0 - fraction) * scale
    if scale.ndim == 0:
        return float(x_heavy), float(x_light)
    return x_heavy, x_light
