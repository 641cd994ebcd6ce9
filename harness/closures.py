"""Python mirror of the C++ closure library (solvers/proppantModels/closures/).

The same equations, the same defaults and the same root-finding algorithm, so that the
tests in tests/test_closures.py can hold the two within 1e-10 relative. Nothing else in
the harness re-derives a closure: metrics, verification and reports call these.

Equations (Zeng & Li 2020):
- Barree-Conway slurry viscosity, Eq. (16): mu(C) = mu0 / (1 - C/Ccp)^1.82, capped at
  max_viscosity_ratio * mu0.
- Wen-Yu drag, Eqs. (17)-(18), in OpenFOAM's WenYuDrag form: drag per unit particle mass
  D = 0.75 CdRe(alpha_f Re) mu alpha_f^-3.65 / (rho_p d^2), Re = rho_f |slip| d / mu.
- Hindered terminal slip v(C): D(v) v = (1 - rho_f/rho_p) g.
- Packing cut-off: 1 below Ccp - width, cubic smooth step to 0 at Ccp.
- Kynch settling flux of the concentration method: F(C) = C (1 - C) v(C) cut-off(C)
  (C++: settling/kynchSettlingFlux, which tabulates it and takes its Godunov face flux).
- Several proppant classes (C++: settling/multiClassSettling): class i's slip v_i solves
  D_i(v_i) v_i = (rho_i - rho_s) g / (rho_i alpha_f), rho_s the suspension's density,
  alpha_f = 1 - sum C_j; relative to the slurry it moves at
  W_i = (v_i - sum_j C_j v_j) cut-off(sum C_j). One class: (1 - C) v(C) cut-off(C).
- Slot wall friction over its laminar value, phi(Re_w) at the gap Reynolds number
  Re_w = rho |u| w / mu: 1 for the laminar law (the cubic law 12 mu/w^2); for Dean's law
  the larger of the laminar and Dean's (1978) turbulent channel friction,
  c_f = max(12/Re_w, a Re_w^-b), phi = max(1, a Re_w^(1-b) / 12), a = 0.073, b = 0.25.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .case.parameters import PARAMETERS

#: The closure constants the C++ library may also take from the registry's defaults.
OPTIONAL = tuple(name for name, spec in PARAMETERS.items() if spec.optional and spec.numeric)
DEFAULTS = {name: float(PARAMETERS[name].default) for name in OPTIONAL}


def cd_re(re: float) -> float:
    """Wen-Yu (Schiller-Naumann) Cd * Re as a function of the particle Reynolds number."""
    if re > 1000.0:
        return 0.44 * re
    return 24.0 * (1.0 + 0.15 * re**0.687)


@dataclass(frozen=True)
class Closures:
    rho_fluid: float
    mu_fluid: float
    rho_particle: float
    d_particle: float
    close_packing: float = float(PARAMETERS["closePacking"].default)
    gravity: float = float(PARAMETERS["gravity"].default)
    viscosity_exponent: float = DEFAULTS["viscosityExponent"]
    max_viscosity_ratio: float = DEFAULTS["maxViscosityRatio"]
    packing_cutoff_width: float = DEFAULTS["packingCutoffWidth"]
    hindered_exponent: float = DEFAULTS["hinderedExponent"]
    wall_friction_law: str = str(PARAMETERS["wallFrictionLaw"].default)
    turbulent_friction_coefficient: float = DEFAULTS["turbulentFrictionCoefficient"]
    turbulent_friction_exponent: float = DEFAULTS["turbulentFrictionExponent"]

    @classmethod
    def from_dictionary(cls, d: Mapping[str, Any]) -> Closures:
        """From caseParameters keys (C++ names): the case dictionary or Case.parameters."""
        g = d["gravity"]
        return cls(
            rho_fluid=float(d["rhoFluid"]),
            mu_fluid=float(d["muFluid"]),
            rho_particle=float(d["rhoParticle"]),
            d_particle=float(d["dParticle"]),
            close_packing=float(d["closePacking"]),
            gravity=float(np.linalg.norm(np.asarray(g, dtype=float))),
            wall_friction_law=str(d.get("wallFrictionLaw", PARAMETERS["wallFrictionLaw"].default)),
            **{
                snake: float(d.get(key, DEFAULTS[key]))
                for key, snake in (
                    ("viscosityExponent", "viscosity_exponent"),
                    ("maxViscosityRatio", "max_viscosity_ratio"),
                    ("packingCutoffWidth", "packing_cutoff_width"),
                    ("hinderedExponent", "hindered_exponent"),
                    ("turbulentFrictionCoefficient", "turbulent_friction_coefficient"),
                    ("turbulentFrictionExponent", "turbulent_friction_exponent"),
                )
            },
        )

    @property
    def reduced_gravity(self) -> float:
        """(1 - rho_f/rho_p) g: the net downward acceleration on a particle in the fluid."""
        return (1.0 - self.rho_fluid / self.rho_particle) * self.gravity

    # -- point closures -------------------------------------------------------------------
    def viscosity(self, c: float) -> float:
        free = max(1.0 - c / self.close_packing, 0.0)
        cap_at = self.max_viscosity_ratio ** (-1.0 / self.viscosity_exponent)
        if free <= cap_at:
            return self.mu_fluid * self.max_viscosity_ratio
        return self.mu_fluid * free ** (-self.viscosity_exponent)

    def drag(self, slip: float, c: float, mu: float) -> float:
        """Wen-Yu drag per unit particle mass [1/s]."""
        alpha_f = 1.0 - c
        re = self.rho_fluid * abs(slip) * self.d_particle / mu
        return (
            0.75
            * cd_re(alpha_f * re)
            * mu
            * alpha_f ** (-self.hindered_exponent)
            / (self.rho_particle * self.d_particle**2)
        )

    def hindered_slip(self, c: float, mu: float | None = None) -> float:
        """Hindered terminal slip speed [m/s]: solves drag(v) v = reduced gravity."""
        return self.terminal_slip(c, self.mu_fluid if mu is None else mu, self.reduced_gravity)

    def terminal_slip(self, c: float, mu: float, g_prime: float) -> float:
        """The slip speed [m/s] at which drag(v) v = g_prime; 0 for g_prime <= 0."""
        if g_prime <= 0.0:
            return 0.0
        alpha_f = 1.0 - c
        a = (
            0.75
            * mu
            * alpha_f ** (-self.hindered_exponent)
            / (self.rho_particle * self.d_particle**2)
        )
        re_over_v = alpha_f * self.rho_fluid * self.d_particle / mu
        lo, hi = 0.0, g_prime / (24.0 * a)
        v = hi
        for _ in range(200):
            re = re_over_v * v
            f = a * cd_re(re) * v - g_prime
            if f > 0.0:
                hi = v
            else:
                lo = v
            dcd = 0.44 if re > 1000.0 else 24.0 * 0.15 * 0.687 * max(re, 1e-300) ** (-0.313)
            df = a * (cd_re(re) + v * dcd * re_over_v)
            v_new = v - f / df
            if not (lo < v_new < hi):
                v_new = 0.5 * (lo + hi)
            if abs(v_new - v) <= 1e-15 * v or hi - lo <= 1e-15 * hi:
                return v_new
            v = v_new
        return v

    def packing_ramp(self, c: float) -> float:
        """0 below Ccp - packingCutoffWidth, a cubic smooth step to 1 at Ccp: where MP-PIC's
        particle stress switches on and its packing barrier closes."""
        return packing_ramp(c, self.close_packing, self.packing_cutoff_width)

    def packing_cutoff(self, c: float) -> float:
        """The concentration method's settling cut-off, 1 - packing_ramp."""
        return 1.0 - self.packing_ramp(c)

    def settling_speed(self, c: float) -> float:
        """Settling (slip) speed of the concentration method at C [m/s]."""
        return self.hindered_slip(c) * self.packing_cutoff(c)

    def kynch_flux(self, c: float) -> float:
        """Kynch batch-settling flux C (1 - C) v(C) [m/s] of the concentration method."""
        if c <= 0.0 or c >= self.close_packing:
            return 0.0
        return c * (1.0 - c) * self.settling_speed(c)

    def friction_ratio(self, re_gap: float) -> float:
        """Wall friction over the laminar cubic law's at gap Reynolds number re_gap."""
        if self.wall_friction_law == "laminar" or re_gap <= 0.0:
            return 1.0
        a, b = self.turbulent_friction_coefficient, self.turbulent_friction_exponent
        return max(1.0, a * re_gap ** (1.0 - b) / 12.0)

    def friction_pressure_gradient(self, speed: float, aperture: float, mu: float) -> float:
        """-dp/dx [Pa/m] of clear flow at a mean speed in a slot of the given aperture:
        12 mu u / w^2 times friction_ratio."""
        re_gap = self.rho_fluid * speed * aperture / mu
        return 12.0 * mu * speed / aperture**2 * self.friction_ratio(re_gap)

    # -- array versions --------------------------------------------------------------------
    def viscosity_array(self, c: ArrayLike) -> np.ndarray:
        return np.vectorize(self.viscosity, otypes=[float])(c)


def class_closures(mixture: Closures, diameter: float, density: float) -> Closures:
    """One proppant class of a mixture: the mixture's fluid and constants, the class's
    particle diameter and density (proppantClosures' class constructor)."""
    return replace(mixture, d_particle=diameter, rho_particle=density)


def class_slips(classes: Sequence[Closures], concentrations: ArrayLike) -> np.ndarray:
    """Slip of each class relative to the fluid, along g [m/s] (negative: it rises), at
    the class concentrations: D_i(v_i) v_i = (rho_i - rho_s) g / (rho_i alpha_f)."""
    cs = np.asarray(concentrations, dtype=float)
    c = float(cs.sum())
    alpha_f = 1.0 - c
    rho_s = classes[0].rho_fluid * alpha_f + float(np.dot([k.rho_particle for k in classes], cs))
    slips = []
    for k in classes:
        g_prime = (k.rho_particle - rho_s) * k.gravity / (k.rho_particle * alpha_f)
        v = k.terminal_slip(c, k.mu_fluid, abs(g_prime))
        slips.append(v if g_prime >= 0.0 else -v)
    return np.array(slips)


def class_velocities(classes: Sequence[Closures], concentrations: ArrayLike) -> np.ndarray:
    """Settling velocity of each class relative to the slurry, along g, with the packing
    cut-off of the total [m/s]: W_i = (v_i - sum_j C_j v_j) cut-off(C)."""
    v = class_slips(classes, concentrations)
    c = np.asarray(concentrations, dtype=float)
    return (v - float(c @ v)) * classes[0].packing_cutoff(float(c.sum()))


def packing_ramp(c: float, close_packing: float, width: float) -> float:
    """The packing ramp of solvers/proppantModels/closures/packingRamp.H."""
    xi = (c - (close_packing - width)) / width
    if xi <= 0.0:
        return 0.0
    if xi >= 1.0:
        return 1.0
    return xi * xi * (3.0 - 2.0 * xi)


def stokes_speed(
    rho_fluid: float, mu: float, rho_particle: float, d: float, g: float = 9.81
) -> float:
    """Stokes terminal speed (rho_p - rho_f) g d^2 / (18 mu): a sanity bound for tests."""
    return (rho_particle - rho_fluid) * g * d * d / (18.0 * mu)


def faxen_factor(d_over_w: float) -> float:
    """Faxen's drag increase on a sphere midway between two parallel walls (Happel &
    Brenner 1965): f = 1 / (1 - 1.004 r + 0.418 r^3 + 0.21 r^4 - 0.169 r^5), r = d/w."""
    r = d_over_w
    return 1.0 / (1.0 - 1.004 * r + 0.418 * r**3 + 0.21 * r**4 - 0.169 * r**5)


def wall_damping_rate(
    mu: float, rho_particle: float, d: float, aperture: float, scale: float = 1.0
) -> float:
    """1/tau_w [1/s] of the MP-PIC wall damping: the part of Faxen's two-wall drag above
    Stokes acts on the parcel velocity itself, (f - 1) 18 mu / (rho_p d^2). Mirrors the
    dampingRate #eval of templates/mppic/constant/kinematicCloudProperties.j2."""
    return scale * (faxen_factor(d / aperture) - 1.0) * 18.0 * mu / (rho_particle * d * d)


def closed_box_slip(closures: Closures, c: float, damping_rate: float = 0.0) -> float:
    """Settling slip s = u_p - u_f in a closed box of uniform suspension when the parcels
    also feel the wall damping -u_p/tau_w: the fluid rises to keep the mixture at rest,
    so u_p = (1 - C) s and D(s) s + (1 - C) s / tau_w = (1 - rho_f/rho_p) g."""
    g_prime = closures.reduced_gravity
    lo, hi = 0.0, closures.hindered_slip(c)
    if damping_rate <= 0.0:
        return hi
    for _ in range(200):  # bisection: the left side grows with s
        s = 0.5 * (lo + hi)
        if closures.drag(s, c, closures.mu_fluid) * s + damping_rate * (1 - c) * s > g_prime:
            hi = s
        else:
            lo = s
        if hi - lo <= 1e-15 * hi:
            break
    return 0.5 * (lo + hi)
