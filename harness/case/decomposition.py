"""The parcels' expected load for MP-PIC's first decomposition (slotStrips' expectedLoad).

Before a parallel run has measured its load (parcelLoadBalance re-splits by the measured one
at written times when it has drifted), its strips are cut by the load the parcels are
expected to bring over the run [0, endTime]: they enter through the inlets of one side wall
and spread from it. A cell at distance d from that wall weighs 1 + peak exp(-d / length)
(slotStrips.H):

- length = half the distance the injected slurry travels in the run (the inlets' flow over
  height x aperture, integrated): the time-averaged parcels thin out from the wall over about
  that distance (paper case at Re 1000 on 200 x 50, 2 s: 460, 270, 171 and 105 parcels a
  column at 0, 0.1, 0.2 and 0.4 m; this rule gives 0.2 m);
- peak = rebalanceParcelWeight x the parcels in the slot, averaged over the run, spread over
  an exponential of that length: the parcels a cell beside the wall holds on average (10.1
  there; 460 parcels in a column of 50 cells).

Cases whose inlets are not on one side wall (bottom or top, or both sides) get no expected
load: their strips are of equal cells, as before.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .case import Case
from .schedule import flow_at, injected_volume

#: samples of [0, endTime] for the time averages (midpoints)
_SAMPLES = 32


class ExpectedLoad(NamedTuple):
    wall: str  # "left" or "right"
    peak: float  # extra weight of a cell at the wall (1 is a cell's own)
    length: float  # [m]


def expected_load(case: Case) -> ExpectedLoad | None:
    """The expected parcel load of case's run, or None (no model)."""
    v = case.value
    duration = v("endTime")
    reference = v("inletConcentration")
    if duration <= 0 or reference <= 0:
        return None
    inlets = [p for p in case.ports if p.inlet]
    if case.ports:
        walls = {p.wall for p in inlets}
        if len(walls) != 1 or not walls <= {"left", "right"}:
            return None
        wall = walls.pop()

        def flow(t: float) -> float:
            return sum(flow_at(case, p, t) for p in inlets)

        def proppant(t: float) -> float:
            return sum(injected_volume(case, p, t) for p in inlets)
    else:
        if case.stages:
            return None
        wall = "left"
        q = v("inletVelocity") * v("height") * v("aperture")

        def flow(t: float) -> float:
            return q

        def proppant(t: float) -> float:
            return q * reference * t

    times = (np.arange(_SAMPLES) + 0.5) * duration / _SAMPLES
    travel = sum(flow(t) for t in times) * duration / _SAMPLES / (v("height") * v("aperture"))
    cell = v("length") / v("cellsX") * v("height") / v("cellsY") * v("aperture")
    parcel = reference * cell / v("parcelsPerCell")  # the parcel basis: its proppant volume
    parcels = sum(proppant(t) for t in times) / _SAMPLES / parcel
    if travel <= 0 or parcels <= 0:
        return None
    length = 0.5 * travel
    per_length = parcels / (length * (1 - math.exp(-v("length") / length)))
    weight = v("rebalanceParcelWeight")
    # parcels of an initial suspension load every cell alike: the wall's share is relative
    uniform = 1 + weight * v("parcelsPerCell") * v("initialConcentration") / reference
    peak = weight * per_length * v("length") / v("cellsX") / v("cellsY") / uniform
    return ExpectedLoad(wall, peak, length)
