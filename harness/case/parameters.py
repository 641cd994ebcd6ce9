"""The parameter registry: every entry of a case's constant/caseParameters, declared once.

A parameter's name, SI unit, allowed range, default, choices and meaning live here and
nowhere else. Everything else reads this module:
- harness/case/case.py validates cases against it;
- templates/common/constant/caseParameters.j2 renders every entry with its unit, range
  and meaning as the comment;
- harness/case/codegen.py writes the C++ header the solvers' start-up checks, the closure
  library and the solvers' option parsing (OpenFOAM Enum<>) read, at build time;
- harness/closures.py takes its defaults from it;
- the relations between parameters (RELATIONS) are checked by both the harness and the
  solvers from the same list.

Only the standard library: the build runs `python3 -m harness.case.codegen` before the
virtual environment exists.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeAlias

Value: TypeAlias = bool | int | float | str


@dataclass(frozen=True)
class Group:
    """A section of caseParameters: its title comment."""

    key: str
    title: str


GROUPS = (
    Group(
        "geometry",
        "Slot geometry and mesh: x along the slot (inlet at x = 0), y up, z across "
        "the aperture (the mesh is one cell thick).",
    ),
    Group(
        "fluid", "Carrier fluid. Reynolds number Re = rhoFluid inletVelocity aperture / muFluid."
    ),
    Group("proppant", "Proppant and closures (Zeng & Li 2020, Eqs. 16-18)."),
    Group("injection", "Injection through the inlet (x = 0) and leak-off."),
    Group("switches", "Physics switches (verification cases turn these off)."),
    Group("mppic", "MP-PIC method (fracturePICFoam, constant/kinematicCloudProperties)."),
    Group("numerics", "Time and numerics."),
)


@dataclass(frozen=True)
class Spec:
    """One caseParameters entry. `low`/`high` bound numbers (inclusive); `choices` list
    the allowed words; a bool is an OpenFOAM switch (on/off)."""

    name: str
    default: Value
    unit: str
    doc: str
    group: str
    low: float | None = None
    high: float | None = None
    choices: tuple[str, ...] = ()
    #: the solver may fall back to the default when the entry is absent (closure
    #: constants); every other entry must be in the dictionary
    optional: bool = False
    #: the solver parses this choice into an OpenFOAM Enum<> (the header has the enum)
    solver_enum: bool = False
    #: gravity: the magnitude here, the dictionary holds the vector (0 -g 0)
    downward_vector: bool = False
    #: caseParameters holds the entry only when a case sets another value (an option added
    #: after the paper's cases, whose dictionaries stay as they were; the solvers take the
    #: default where it is absent; needs optional)
    written_when_set: bool = False

    @property
    def kind(self) -> type:
        return type(self.default)

    @property
    def numeric(self) -> bool:
        return self.kind in (int, float)

    def describe_range(self) -> str:
        if self.kind is bool:
            return "on or off (true or false)"
        if self.choices:
            return "one of " + ", ".join(self.choices)
        return f"[{self.low:g}, {self.high:g}]" + (f" {self.unit}" if self.unit else "")

    def foam(self, value: Value) -> str:
        """The value as it is written into the dictionary."""
        if self.kind is bool:
            return "on" if value else "off"
        if self.downward_vector:
            return f"(0 {-float(value)!r} 0)"
        if isinstance(value, float):
            return repr(value)
        return str(value)

    def comment(self) -> str:
        """Meaning, range and unit: the entry's comment in caseParameters."""
        return f"{self.doc}; allowed: {self.describe_range()}"

    def coerce(self, value: object) -> Value:
        """The value as this entry's type, or ValueError (booleans only as booleans or
        the words OpenFOAM accepts for a switch)."""
        kind = self.kind
        if kind is bool:
            if isinstance(value, bool):
                return value
            if isinstance(value, str):
                word = value.strip().lower()
                if word in ("true", "on", "yes"):
                    return True
                if word in ("false", "off", "no"):
                    return False
            raise ValueError(value)
        if isinstance(value, bool):
            raise ValueError(value)
        if kind is int:
            number = float(value)  # type: ignore[arg-type]
            if not math.isfinite(number) or number != int(number):
                raise ValueError(value)
            return int(number)
        if kind is float:
            number = float(value)  # type: ignore[arg-type]
            if not math.isfinite(number):
                raise ValueError(value)
            return number
        if not isinstance(value, str):
            raise ValueError(value)
        return value.strip()

    def problem(self, value: Value) -> str | None:
        """Why value is not allowed for this entry, or None."""
        if self.choices and value not in self.choices:
            return (
                f"parameter '{self.name}' = {value!r} is not allowed; allowed: "
                f"{self.describe_range()}"
            )
        if self.numeric and not (self.low <= value <= self.high):  # type: ignore[operator]
            return (
                f"parameter '{self.name}' = {value!r} is outside the allowed range "
                f"{self.describe_range()}"
            )
        return None


def _specs(*specs: Spec) -> dict[str, Spec]:
    return {s.name: s for s in specs}


#: name -> spec, in the order of constant/caseParameters.
PARAMETERS: dict[str, Spec] = _specs(
    # slot geometry and mesh
    Spec("length", 1.0, "m", "slot length along x", "geometry", 1e-3, 1e4),
    Spec("height", 0.25, "m", "slot height along y (gravity along -y)", "geometry", 1e-3, 1e3),
    Spec("aperture", 0.005, "m", "fracture width w (the mesh thickness)", "geometry", 1e-5, 0.1),
    Spec(
        "apertureProfile",
        "uniform",
        "",
        "how the aperture varies over the slot: uniform, w = aperture everywhere (the "
        "concentration method's 0/aperture may still hold any field); linear, from aperture "
        "at 0 to apertureEnd at the far end of apertureAxis; table, bilinear in the grid of "
        "constant/apertureTable (a case file's aperture_table CSV). The mesh thickness stays "
        "aperture",
        "geometry",
        choices=("uniform", "linear", "table"),
        solver_enum=True,
        optional=True,
        written_when_set=True,
    ),
    Spec(
        "apertureAxis",
        "x",
        "",
        "the direction of a linear aperture profile: x (along the slot) or y (up)",
        "geometry",
        choices=("x", "y"),
        solver_enum=True,
        optional=True,
        written_when_set=True,
    ),
    Spec(
        "apertureEnd",
        0.005,
        "m",
        "a linear profile's aperture at x = length (apertureAxis x) or y = height (y)",
        "geometry",
        1e-5,
        0.1,
        optional=True,
        written_when_set=True,
    ),
    Spec("cellsX", 100, "", "cells along x", "geometry", 1, 100_000),
    Spec("cellsY", 25, "", "cells along y", "geometry", 1, 100_000),
    # fluid
    Spec("rhoFluid", 1000.0, "kg/m^3", "carrier fluid density", "fluid", 1.0, 1e5),
    Spec("muFluid", 1e-3, "Pa s", "carrier fluid dynamic viscosity", "fluid", 1e-6, 1e3),
    Spec(
        "wallFrictionLaw",
        "laminar",
        "",
        "friction of the fracture faces on the depth-averaged flow: laminar, the cubic law "
        "12 mu/w^2 at every speed (the paper's); dean, the laminar law up to the gap "
        "Reynolds number Re_w = rho |u| w / mu at which Dean's (1978) turbulent "
        "channel-flow friction c_f = turbulentFrictionCoefficient Re_w^-turbulentFriction"
        "Exponent exceeds it (900.5), Dean's above (continuous: the larger of the two)",
        "fluid",
        choices=("laminar", "dean"),
        solver_enum=True,
        optional=True,
        written_when_set=True,
    ),
    Spec(
        "turbulentFrictionCoefficient",
        0.073,
        "",
        "Dean (1978) skin friction c_f = 0.073 Re_w^-0.25 of fully developed turbulent flow "
        "between parallel plates (Re_w on the bulk speed and the gap)",
        "fluid",
        1e-4,
        1.0,
        optional=True,
        written_when_set=True,
    ),
    Spec(
        "turbulentFrictionExponent",
        0.25,
        "",
        "the exponent of Dean's correlation",
        "fluid",
        0.0,
        1.0,
        optional=True,
        written_when_set=True,
    ),
    # proppant and closures
    Spec("rhoParticle", 2500.0, "kg/m^3", "proppant particle density", "proppant", 1.0, 1e5),
    Spec("dParticle", 6e-4, "m", "proppant particle diameter", "proppant", 1e-7, 1e-1),
    Spec(
        "closePacking", 0.6, "", "close-packing particle volume fraction Ccp", "proppant", 0.1, 0.74
    ),
    Spec(
        "viscosityExponent",
        1.82,
        "",
        "Barree-Conway exponent n: mu = mu0/(1 - C/Ccp)^n (Eq. 16)",
        "proppant",
        0.0,
        10.0,
        optional=True,
    ),
    Spec(
        "maxViscosityRatio",
        1e4,
        "",
        "cap of mu(C)/mu0 in the bank",
        "proppant",
        1.0,
        1e12,
        optional=True,
    ),
    Spec(
        "packingCutoffWidth",
        0.02,
        "",
        "the packing band [Ccp - width, Ccp]: the concentration method's settling goes "
        "smoothly to 0 over it, MP-PIC's particle stress and packing barrier switch on over "
        "it (so a settled MP-PIC bed is at least Ccp - width dense)",
        "proppant",
        1e-6,
        0.74,
        optional=True,
    ),
    Spec(
        "hinderedExponent",
        3.65,
        "",
        "Wen-Yu voidage exponent: drag per particle mass ~ alpha_f^-3.65",
        "proppant",
        0.0,
        10.0,
        optional=True,
    ),
    Spec(
        "gravity",
        9.81,
        "m/s^2",
        "gravity magnitude (the vector points along -y)",
        "proppant",
        0.0,
        100.0,
        downward_vector=True,
    ),
    # injection and leak-off
    Spec("inletVelocity", 0.2, "m/s", "slurry speed through the inlet", "injection", 0.0, 100.0),
    Spec(
        "inletConcentration", 0.2, "", "particle volume fraction injected", "injection", 0.0, 0.74
    ),
    Spec(
        "initialConcentration",
        0.0,
        "",
        "uniform initial particle volume fraction",
        "injection",
        0.0,
        0.74,
    ),
    Spec(
        "leakOffRate", 0.0, "1/s", "fluid leak-off per unit aperture volume", "injection", 0.0, 1e3
    ),
    # physics switches
    Spec("settling", True, "", "hindered settling on/off", "switches"),
    Spec(
        "slurryViscosity",
        True,
        "",
        "Barree-Conway slurry viscosity on/off (off: mu = muFluid)",
        "switches",
    ),
    # MP-PIC
    Spec(
        "parcelsPerCell",
        10.0,
        "",
        "parcels in a cell at the inlet concentration (the parcel basis)",
        "mppic",
        0.1,
        1e4,
    ),
    Spec(
        "wallFriction",
        True,
        "",
        "Barree-Conway wall friction 12 mu(alpha_p)/(rho_f w^2) on the fluid, on/off",
        "mppic",
    ),
    Spec(
        "wallDampingScale",
        1.0,
        "",
        "multiplies the Faxen wall-damping rate 1/tauW (0 = off)",
        "mppic",
        0.0,
        1e3,
    ),
    Spec(
        "minFluidFraction",
        0.3,
        "",
        "floor of the fluid fraction in the fluid equations",
        "mppic",
        0.01,
        0.9,
    ),
    Spec(
        "particleStressPSolid",
        3.0,
        "Pa",
        "Harris-Crighton particle stress scale; the stress switches on over the packing band "
        "and, with eps 1e-4, carries a bed's weight (100 Pa for 1 cm of sand, 2400 Pa for "
        "25 cm) at 0.598 and 0.5999 of a 0.6 close packing",
        "mppic",
        1e-3,
        1e6,
    ),
    Spec(
        "particleStressBeta",
        5.0,
        "",
        "Harris-Crighton exponent: the stress is negligible far from packing",
        "mppic",
        1.0,
        10.0,
    ),
    Spec(
        "particleStressEps",
        1e-4,
        "",
        "Harris-Crighton regularisation at packing",
        "mppic",
        1e-9,
        1.0,
    ),
    Spec(
        "particleStressMaxCellFraction",
        0.25,
        "",
        "cap of the particle-stress acceleration: at most this fraction of a cell per step",
        "mppic",
        1e-3,
        1.0,
    ),
    Spec(
        "packingProjection",
        True,
        "",
        "move whole parcels out of cells past close "
        "packing into free neighbours after each step, on/off",
        "mppic",
    ),
    Spec(
        "wallContact",
        True,
        "",
        "a parcel whose centre is within its radius of a wall rests on it (the packing "
        "barrier blocks the wall as a packed neighbour), on/off; off: it only bounces, and "
        "the part of its weight its drag gives the fluid grows with the tracking sub-step",
        "mppic",
    ),
    Spec(
        "packingProjectionTolerance",
        0.02,
        "",
        "the projection acts on cells above closePacking + this",
        "mppic",
        0.0,
        0.5,
    ),
    Spec(
        "packingProjectionMaxSweeps",
        50,
        "",
        "largest number of projection sweeps per step",
        "mppic",
        1,
        10_000,
    ),
    Spec(
        "cloudMaxCourant",
        1.0,
        "",
        "largest fraction of a cell a parcel crosses, and of the time step it integrates, in "
        "one tracking sub-step (the cloud's maxCo): every parcel takes at least "
        "1/cloudMaxCourant sub-steps a step, each evaluating all its forces (1: one; 0.3: "
        "four, the cloud stage about 2.4x dearer, fronts, inventory and banks the same within "
        "the seeds' spread: README)",
        "mppic",
        1e-3,
        1.0,
    ),
    Spec(
        "particleAveraging",
        "cloudInCell",
        "",
        "how parcels make the particle volume fraction the fluid, the particle stress and "
        "the packing barrier see: cloudInCell (each parcel spread over the cells around it "
        "by its distance to their centres, so the fraction changes smoothly as it moves) or "
        "basic (each parcel in its own cell; OpenFOAM's theta)",
        "mppic",
        choices=("cloudInCell", "basic"),
    ),
    Spec(
        "particleSmoothingWidth",
        1.0,
        "",
        "with cloudInCell, the width in cells of an implicit diffusion smoothing of the "
        "fraction, (1 - (w dx)^2 laplacian) alpha_smooth = alpha (mass-conserving, "
        "bounded; 0 = none): it damps the parcel clustering that a dense suspension "
        "(C0 >= 0.3) otherwise grows at the grid scale",
        "mppic",
        0.0,
        10.0,
    ),
    Spec(
        "randomSeed",
        0,
        "",
        "seed of the cloud's random numbers (injection positions, the initial parcels' "
        "jitter): runs with different seeds are independent samples of the same MP-PIC case",
        "mppic",
        0,
        1_000_000,
    ),
    Spec(
        "rebalanceImbalance",
        1.2,
        "",
        "on several MPI ranks, the load imbalance (the busiest rank's cells + "
        "rebalanceParcelWeight x parcels, summed over the steps of a write interval, over "
        "the mean rank's) above which the solver stops at that written time so that Allrun "
        "re-splits the case with each cell weighted by its parcels and goes on from there; "
        "the imbalance cannot exceed the number of ranks, so a value at or above it never "
        "rebalances",
        "mppic",
        1.01,
        1024.0,
        optional=True,
        written_when_set=True,
    ),
    Spec(
        "rebalanceParcelWeight",
        1.0,
        "",
        "the cost of one parcel against one cell in the load that rebalancing evens out "
        "(cell weight 1 + this x the parcels in it; measured on the paper case at Re 1000: "
        "7.9 us per parcel-step in the cloud stages, 7.9 us per cell-step in the fluid)",
        "mppic",
        0.0,
        1000.0,
        optional=True,
        written_when_set=True,
    ),
    # time and numerics
    Spec("endTime", 4.0, "s", "simulated time", "numerics", 1e-6, 1e6),
    Spec("deltaT", 5e-3, "s", "time step", "numerics", 1e-8, 10.0),
    Spec("writeInterval", 0.5, "s", "interval between written fields", "numerics", 1e-6, 1e6),
    Spec(
        "maxParticleCourant",
        1.0,
        "",
        "largest distance, in cells, that the inlet flow or a single settling grain covers "
        "in one time step, deltaT max(inletVelocity, settling speed) / cell size: a longer "
        "step is refused (raise this to run one anyway)",
        "numerics",
        1e-3,
        1e3,
    ),
    Spec(
        "maxBuoyancyNumber",
        6.0,
        "",
        "the concentration method's step is split into pressure-and-concentration "
        "sub-steps so that dt times the buoyancy exchange rate stays below this: the rate "
        "2 (w^2/12 mu) g (rho_p - rho_f) |dC/dy| dy^2/dx^2 at which the flow that a density "
        "difference between side-by-side cells drives evens it out (fast where a steep bed "
        "top meets a low viscosity; an explicit step past it makes neighbouring columns "
        "alternate). The rate is an upper estimate: a 2D sedimentation box stays smooth "
        "at 7.9 and alternates at 15.8; at 6 the paper cases need no sub-step",
        "numerics",
        1e-3,
        100.0,
        optional=True,
        written_when_set=True,
    ),
    Spec(
        "numberOfSubdomains",
        1,
        "",
        "MPI ranks the solver runs on: above 1, Allrun decomposes the case "
        "(system/decomposeParDict), runs the solver with mpirun -parallel and reconstructs "
        "the fields; results equal the serial run's (concentration: to round-off with a "
        "prescribed flow, to the pressure solver's tolerance with Darcy flow; MP-PIC: "
        "statistically, another sample of its random injection)",
        "numerics",
        1,
        1024,
    ),
    Spec(
        "maxCourant",
        0.6,
        "",
        "concentration Courant limit of each forward-Euler stage of the explicit update, "
        "sub-cycled above (OpenFOAM's cell sense 0.5 sum|phi| dt/V; a step of RK3 or Euler "
        "is one such stage, one of SSPRK43 two: it runs to twice this). Linear WENO5 is "
        "stable to a step Courant number of 1.74 with SSPRK43 and 1.43 with RK3: the "
        "default 0.6 is 69 % and 42 % of those; 1 is the bound of the limiter's upwind step. "
        "A TVD scheme other than upwind without the limiter runs its stages at 0.5 at most "
        "(its TVD bound), WENO5 with SSPRK43 at 0.8 (a step of 1.6, inside its 1.74)",
        "numerics",
        1e-3,
        1.0,
    ),
    Spec(
        "convectionScheme",
        "WENO5",
        "",
        "face interpolation of C in div(phiS,C) (system/fvSchemes)",
        "numerics",
        choices=("upwind", "vanLeer", "MUSCL", "limitedLinear 1", "Minmod", "WENO5"),
    ),
    Spec(
        "timeIntegration",
        "SSPRK43",
        "",
        "explicit concentration update: SSP Runge-Kutta 3 (Shu-Osher, three stages of dt), "
        "SSPRK43 (four stages of dt/2, third order: twice RK3's step at the same stage "
        "Courant number, 2/3 of its cost) or forward Euler (TVD schemes; WENO5 needs one of "
        "the Runge-Kutta schemes)",
        "numerics",
        choices=("RK3", "SSPRK43", "Euler"),
        solver_enum=True,
    ),
    Spec(
        "boundedConvection",
        "auto",
        "",
        "global-bounds flux limiter toward upwind (auto: on for WENO5)",
        "numerics",
        choices=("auto", "on", "off"),
        solver_enum=True,
    ),
    Spec(
        "flowModel",
        "darcy",
        "",
        "slurry flux: darcy (the pressure equation) or prescribed "
        "(phiS from the initial Us, no pressure solve; verification)",
        "numerics",
        choices=("darcy", "prescribed"),
        solver_enum=True,
    ),
)


@dataclass(frozen=True)
class Relation:
    """left OP right (OP one of <, <=, >=) between two numeric parameters, or between one
    and another divided by a third (right / per: a cell size, length / cellsX). `methods`
    limits it to the cases of those methods (empty: every method)."""

    left: str
    op: str
    right: str
    per: str = ""
    methods: tuple[str, ...] = ()
    why: str = ""

    def bound(self, values: dict[str, Value]) -> float:
        right = float(values[self.right])
        return right / float(values[self.per]) if self.per else right

    def applies(self, methods: tuple[str, ...]) -> bool:
        return not self.methods or any(m in self.methods for m in methods)

    def holds(self, values: dict[str, Value]) -> bool:
        a, b = float(values[self.left]), self.bound(values)
        return {"<": a < b, "<=": a <= b, ">=": a >= b}[self.op]

    def message(self, values: dict[str, Value]) -> str:
        words = {"<": "must be below", "<=": "must be at most", ">=": "must be at least"}
        right = f"{self.right}/{self.per}" if self.per else self.right
        why = f" ({self.why})" if self.why else ""
        return (
            f"parameter '{self.left}' = {values[self.left]!r} {words[self.op]} "
            f"{right} = {self.bound(values):.6g}{why}"
        )


@dataclass(frozen=True)
class Requires:
    """A choice that needs another: name = value only with required one of required_values."""

    name: str
    value: str
    required: str
    required_values: tuple[str, ...]
    why: str

    def applies(self, methods: tuple[str, ...]) -> bool:
        return True

    def holds(self, values: dict[str, Value]) -> bool:
        return values[self.name] != self.value or values[self.required] in self.required_values

    def message(self, values: dict[str, Value]) -> str:
        return (
            f"parameter '{self.name}' = {self.value} needs {self.required} "
            f"{' or '.join(self.required_values)} ({self.why}), not {values[self.required]}"
        )


#: Relations between parameters, checked by the harness and (codegen) by the solvers.
RELATIONS: tuple[Relation | Requires, ...] = (
    Relation("inletConcentration", "<", "closePacking"),
    Relation("initialConcentration", "<", "closePacking"),
    Relation("packingCutoffWidth", "<", "closePacking"),
    Relation(
        "numberOfSubdomains",
        "<=",
        "cellsX",
        why="the slot is split into strips across x, at least one column of cells each",
    ),
    Relation("endTime", ">=", "deltaT"),
    Relation("writeInterval", ">=", "deltaT"),
    Relation("writeInterval", "<=", "endTime", why="no field would be written before the end"),
    Relation("dParticle", "<", "aperture", why="a grain must fit in the fracture"),
    Relation(
        "dParticle",
        "<",
        "length",
        per="cellsX",
        methods=("mppic",),
        why="the MP-PIC cell size: parcels are averaged over cells larger than a grain",
    ),
    Relation(
        "dParticle",
        "<",
        "height",
        per="cellsY",
        methods=("mppic",),
        why="the MP-PIC cell size: parcels are averaged over cells larger than a grain",
    ),
    Requires(
        "convectionScheme",
        "WENO5",
        "timeIntegration",
        ("RK3", "SSPRK43"),
        "an SSP Runge-Kutta scheme; forward Euler is unstable with WENO5",
    ),
)


def defaults() -> dict[str, Value]:
    return {name: spec.default for name, spec in PARAMETERS.items()}


def problems(values: dict[str, Value], methods: tuple[str, ...] = ()) -> list[str]:
    """Every range, choice and relation (of these methods; empty: of every method) that
    values break; empty: all allowed."""
    found = [m for name, spec in PARAMETERS.items() if (m := spec.problem(values[name]))]
    if not found:
        found = [
            r.message(values)
            for r in RELATIONS
            if (not methods or r.applies(methods)) and not r.holds(values)
        ]
    return found
