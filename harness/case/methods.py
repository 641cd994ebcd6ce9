"""The two methods, each described by one record: everything the harness needs to know
about a method (its templates, solver, fields, balance file, checks) is here.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import HarnessError

#: Both solvers write their proppant balance every step into
#: BALANCE_DIR/<start time>/BALANCE_FILE.
BALANCE_DIR = "postProcessing/proppantBalance"
BALANCE_FILE = "proppantBalance.dat"
#: fracturePICFoam's load imbalance at each written time of a parallel run (and whether it
#: stopped there to be re-split): PARCEL_LOAD_DIR/<start time>/PARCEL_LOAD_FILE.
PARCEL_LOAD_DIR = "postProcessing/parcelLoad"
PARCEL_LOAD_FILE = "parcelLoad.dat"


@dataclass(frozen=True)
class Balance:
    """The columns of a solver's balance file, by their header names. Amounts are in
    `unit`: particle volume (m3) or particle mass (kg)."""

    unit: str
    in_slot: str
    injected: str
    left: str  # through the outlets
    error: str  # in_slot + left - injected - initial, the solver's own
    parcels: str | None = None
    max_fraction: str | None = None
    #: the most parcels one MPI rank holds (its ratio to nParcels / ranks: the imbalance)
    rank_parcels: str | None = None


@dataclass(frozen=True)
class Method:
    key: str  # the name on the command line and in folder names
    label: str  # the name in reports
    solver: str  # the OpenFOAM application
    fraction_field: str  # the particle volume fraction cell field it writes
    balance: Balance
    #: Roache's fallback order of the method's spatial discretisation (grid studies)
    formal_order: float
    #: the verification checks this method has
    checks: tuple[str, ...]
    #: the pressure field of the Hele-Shaw check and whether it is kinematic (p / rho)
    pressure_field: str
    kinematic_pressure: bool
    #: Allrun steps between blockMesh and the solver
    preprocessing: tuple[str, ...] = ()
    #: parcels (an OpenFOAM cloud): the initial suspension is rendered as parcel groups
    lagrangian: bool = False
    #: its fluid momentum carries the convective acceleration (MP-PIC's Eq. 11); the
    #: concentration method's Darcy-type flow has none
    fluid_inertia: bool = False
    #: strips across x per MPI rank in its decomposition (slotStrips, dealt out in turn):
    #: 1 where the cost is the cells; several where moving parcels are (solvers/
    #: proppantDecompose/slotStrips.H says why and what was measured)
    strips_per_rank: int = 1
    #: the same when the strips are graded by the parcels' expected load (fewer strips
    #: then share them: harness/case/decomposition.py)
    graded_strips_per_rank: int = 1


CONCENTRATION = Method(
    key="concentration",
    label="concentration",
    solver="concentrationTransportFoam",
    fraction_field="C",
    balance=Balance(
        "m3",
        in_slot="inventory",
        injected="cumulativeIn",
        left="cumulativeOut",
        error="balanceError",
    ),
    # TVD (vanLeer) transport is second order on smooth data; WENO5's fifth order shows
    # only on smooth fields, and the bank's edges are not smooth
    formal_order=2.0,
    checks=(
        "hele-shaw",
        "settling",
        "sedimentation",
        "gravity-current",
        "mass",
        "rest",
        "advection",
    ),
    pressure_field="p_rgh",
    kinematic_pressure=False,
    preprocessing=("setFields",),
)

MPPIC = Method(
    key="mppic",
    label="MP-PIC",
    solver="fracturePICFoam",
    fraction_field="alphaP",
    balance=Balance(
        "kg",
        in_slot="massInSlot",
        injected="massInjected",
        left="massEscaped",
        error="balanceError",
        parcels="nParcels",
        max_fraction="maxParticleFraction",
        rank_parcels="maxParcelsPerRank",
    ),
    # the cell averaging of parcels is first order
    formal_order=1.0,
    checks=("hele-shaw", "settling", "sedimentation", "mass"),
    pressure_field="p",
    kinematic_pressure=True,
    fluid_inertia=True,
    lagrangian=True,
    strips_per_rank=10,
    graded_strips_per_rank=5,
)

#: key -> method, in the order reports show them.
METHODS: dict[str, Method] = {m.key: m for m in (CONCENTRATION, MPPIC)}
KEYS = tuple(METHODS)


def method(key: str) -> Method:
    try:
        return METHODS[key]
    except KeyError:
        raise HarnessError(f"method '{key}' is not one of {', '.join(KEYS)}") from None


def by_solver(solver: str) -> Method:
    for m in METHODS.values():
        if m.solver == solver:
            return m
    raise HarnessError(
        f"the harness compares {', '.join(m.solver for m in METHODS.values())} cases, not {solver}"
    )


def by_label(label: str) -> Method | None:
    for m in METHODS.values():
        if m.label == label:
            return m
    return None
