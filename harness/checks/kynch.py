"""Kynch's theory of batch sedimentation (Kynch 1952) for the closures' settling flux: the
exact fronts of a uniform suspension C0 settling onto the bottom of a closed column.

With y up, the particles move down relative to the (resting) mixture with the Kynch flux
F(C) = C (1 - C) v(C) (closures.kynch_flux, the hindered slip times the packing cut-off), so
C_t - F(C)_y = 0. Above the suspension a clear layer opens: the interface C0 | 0 is a shock
falling at F(C0)/C0 = (1 - C0) v(C0). At the bottom the bed forms at close packing Ccp: the
Riemann problem Ccp (below) | C0 (above) is solved by the lower convex envelope of F on
[C0, Ccp] (Oleinik's entropy condition): where the envelope is the chord from C0 to Ccp the
sediment's top is one shock rising at F(C0)/(Ccp - C0); where F dips below that chord (F is
convex above its inflection near C = 0.35 and in the cut-off's lower half) the envelope
touches F at C1, the rising front is a shock C0 -> C1 at (F(C0) - F(C1))/(C1 - C0), and a
rarefaction from C1 to Ccp follows below it. At the end all particles are packed: the bed
is C0 H / Ccp high.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..closures import Closures

#: Samples of F on [C0, Ccp] for the envelope.
SAMPLES = 4001


@dataclass(frozen=True)
class Sedimentation:
    """The fronts of batch sedimentation from C0 in a column of height H."""

    concentration: float
    close_packing: float
    interface_speed: float  # the clear-fluid interface, downwards [m/s]
    bed_rise_speed: float  # the top of the sediment, upwards [m/s]
    front_concentration: float  # C1: the concentration just below the rising shock
    construction: str  # "shock" or "shock and rarefaction"

    def meeting_time(self, height: float) -> float:
        """When the falling interface meets the rising sediment [s]."""
        return height / (self.interface_speed + self.bed_rise_speed)

    def final_bed_height(self, height: float) -> float:
        return self.concentration * height / self.close_packing


def lower_convex_hull(x: np.ndarray, y: np.ndarray) -> list[int]:
    """Indices of the lower convex hull of the points (x sorted), left to right."""
    hull: list[int] = []
    for k in range(len(x)):
        while len(hull) >= 2:
            i, j = hull[-2], hull[-1]
            # keep j only if it lies below the segment i -> k
            cross = (x[j] - x[i]) * (y[k] - y[i]) - (y[j] - y[i]) * (x[k] - x[i])
            if cross > 0:
                break
            hull.pop()
        hull.append(k)
    return hull


def sedimentation(closures: Closures, c0: float) -> Sedimentation:
    ccp = closures.close_packing
    if not 0 < c0 < ccp:
        raise ValueError(f"C0 = {c0!r} must be in (0, {ccp!r})")
    f0 = closures.kynch_flux(c0)
    c = np.linspace(c0, ccp, SAMPLES)
    f = np.array([closures.kynch_flux(x) for x in c])
    f[0], f[-1] = f0, 0.0
    hull = lower_convex_hull(c, f)
    c1 = float(c[hull[1]])
    bed = (f0 - float(f[hull[1]])) / (c1 - c0)
    shock = hull[1] == len(c) - 1
    return Sedimentation(
        c0, ccp, f0 / c0, bed, ccp if shock else c1, "shock" if shock else "shock and rarefaction"
    )
