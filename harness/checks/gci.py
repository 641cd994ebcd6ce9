"""Grid convergence: observed order and Roache's grid convergence index (GCI).

Three solutions f1 (fine), f2, f3 (coarse) on grids refined by a constant ratio r > 1:
    observed order  p = ln((f3 - f2) / (f2 - f1)) / ln r,
    GCI (fine)      = Fs |(f2 - f1) / f1| / (r^p - 1),  Fs = 1.25 for three grids.
When the observed order is not credible (oscillatory or no convergence: (f3 - f2)/(f2 - f1)
<= 0; or p outside [P_MIN, formal order + P_MARGIN]), Roache prescribes the conservative
form: the formal order of the scheme with the two-grid safety factor Fs = 3
(Roache 1998, Verification and Validation in Computational Science and Engineering, ch. 5).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

SAFETY_THREE_GRIDS = 1.25
SAFETY_FALLBACK = 3.0
P_MIN = 0.5
P_MARGIN = 1.0


@dataclass
class GridStudy:
    values: tuple[float, float, float]  # fine, medium, coarse
    ratio: float
    observed_order: float | None
    order_used: float
    safety_factor: float
    gci_fine: float  # relative (fraction of |f1|)
    credible: bool
    note: str

    def to_json(self) -> dict:
        return asdict(self)


def observed_order(f1: float, f2: float, f3: float, r: float) -> float | None:
    """Observed order from three grids, or None when the differences do not converge
    monotonically."""
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0 or e32 / e21 <= 0:
        return None
    return math.log(e32 / e21) / math.log(r)


def grid_convergence(f1: float, f2: float, f3: float, r: float, formal_order: float) -> GridStudy:
    if not r > 1:
        raise ValueError(f"refinement ratio must be > 1, got {r}")
    if f1 == f2 == f3:
        return GridStudy(
            (f1, f2, f3),
            r,
            None,
            formal_order,
            SAFETY_THREE_GRIDS,
            0.0,
            True,
            "identical on all grids",
        )
    p = observed_order(f1, f2, f3, r)
    credible = p is not None and P_MIN <= p <= formal_order + P_MARGIN
    order: float
    if p is not None and credible:
        order, fs, note = p, SAFETY_THREE_GRIDS, "observed order"
    else:
        order, fs = formal_order, SAFETY_FALLBACK
        note = (
            "no monotonic convergence"
            if p is None
            else f"observed order {p:.2f} outside [{P_MIN}, {formal_order + P_MARGIN}]"
        )
        note += f": formal order {formal_order:g} with Fs = {SAFETY_FALLBACK:g}"
    scale = abs(f1) if f1 != 0 else max(abs(f2), abs(f3))
    gci = fs * abs(f2 - f1) / scale / (r**order - 1) if scale > 0 else float("inf")
    return GridStudy((f1, f2, f3), r, p, order, fs, gci, credible, note)
