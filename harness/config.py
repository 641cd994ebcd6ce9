"""Case parameters: one validated object, SI units, the same names as the case dictionary.

Every number a case needs lives here with its unit and allowed range; templates only place
them. A case file (TOML, under cases/) names a starting point and overrides; `--set
name=value` overrides on the command line; `--re N` sets muFluid = rhoFluid U w / N.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import HarnessError

REPO_ROOT = Path(__file__).resolve().parents[1]
CASES_DIR = REPO_ROOT / "cases"
METHODS = ("concentration", "mppic")


@dataclass(frozen=True)
class Spec:
    default: Any
    unit: str
    low: float | None = None
    high: float | None = None
    doc: str = ""
    choices: tuple[str, ...] = ()

    @property
    def kind(self) -> type:
        return type(self.default)

    def describe_range(self) -> str:
        if self.kind is bool:
            return "true or false"
        if self.choices:
            return "one of " + ", ".join(self.choices)
        return f"[{self.low:g}, {self.high:g}]" + (f" {self.unit}" if self.unit else "")


#: name -> spec. Names are those of constant/caseParameters.
PARAMETERS: dict[str, Spec] = {
    # slot geometry and mesh
    "length": Spec(1.0, "m", 1e-3, 1e4, "slot length along x (inlet at x = 0)"),
    "height": Spec(0.25, "m", 1e-3, 1e3, "slot height along y (gravity along -y)"),
    "aperture": Spec(0.005, "m", 1e-5, 0.1, "fracture width w (mesh thickness)"),
    "cellsX": Spec(100, "", 1, 100_000, "cells along x"),
    "cellsY": Spec(25, "", 1, 100_000, "cells along y"),
    # fluid
    "rhoFluid": Spec(1000.0, "kg/m^3", 1.0, 1e5, "carrier fluid density"),
    "muFluid": Spec(1e-3, "Pa s", 1e-6, 1e3, "carrier fluid dynamic viscosity"),
    # proppant
    "rhoParticle": Spec(2500.0, "kg/m^3", 1.0, 1e5, "proppant particle density"),
    "dParticle": Spec(6e-4, "m", 1e-7, 1e-1, "proppant particle diameter"),
    "closePacking": Spec(0.6, "", 0.1, 0.74, "close-packing particle volume fraction Ccp"),
    "viscosityExponent": Spec(1.82, "", 0.0, 10.0, "Barree-Conway exponent (Eq. 16)"),
    "maxViscosityRatio": Spec(1e4, "", 1.0, 1e12, "cap of mu(C)/mu0 at packing"),
    "packingCutoffWidth": Spec(0.05, "", 1e-6, 0.74, "width of the settling cut-off below Ccp"),
    "hinderedExponent": Spec(3.65, "", 0.0, 10.0, "Wen-Yu voidage exponent of the drag per mass"),
    "gravity": Spec(9.81, "m/s^2", 0.0, 100.0, "gravity magnitude (along -y)"),
    # injection and leak-off
    "inletVelocity": Spec(0.2, "m/s", 0.0, 100.0, "slurry speed through the inlet"),
    "inletConcentration": Spec(0.2, "", 0.0, 0.74, "particle volume fraction injected"),
    "initialConcentration": Spec(0.0, "", 0.0, 0.74, "uniform initial particle volume fraction"),
    "leakOffRate": Spec(0.0, "1/s", 0.0, 1e3, "fluid leak-off per unit aperture volume"),
    # physics switches (for verification cases)
    "settling": Spec(True, "", doc="hindered settling on/off"),
    "slurryViscosity": Spec(True, "", doc="Barree-Conway viscosity on/off (off: mu = muFluid)"),
    # MP-PIC method
    "parcelsPerCell": Spec(10.0, "", 0.1, 1e4, "target parcels in a cell at the inlet concentration"),
    "wallFriction": Spec(True, "", doc="Barree-Conway wall friction 12 mu(alpha_p)/(rho_f w^2) on/off"),
    "wallDampingScale": Spec(1.0, "", 0.0, 1e3, "multiplies the Faxen wall-damping rate 1/tauW (0 = off)"),
    "minFluidFraction": Spec(0.3, "", 0.01, 0.9, "floor of the fluid fraction in the fluid equations"),
    "particleStressPSolid": Spec(100.0, "Pa", 1e-3, 1e6, "Harris-Crighton particle stress scale"),
    "particleStressBeta": Spec(5.0, "", 1.0, 10.0, "Harris-Crighton exponent: stress negligible far from packing"),
    "particleStressEps": Spec(1e-2, "", 1e-9, 1.0, "Harris-Crighton regularisation"),
    # time and numerics
    "endTime": Spec(4.0, "s", 1e-6, 1e6, "simulated time"),
    "deltaT": Spec(5e-3, "s", 1e-8, 10.0, "time step"),
    "writeInterval": Spec(0.5, "s", 1e-6, 1e6, "interval between written fields"),
    "maxCourant": Spec(0.5, "", 1e-3, 1.0, "concentration Courant limit (sub-cycles above); "
                       "0.5 in OpenFOAM's cell sense (0.5 sum|phi| dt/V) is safe for WENO5 + "
                       "SSP-RK3, and 1 is the bound the limiter's upwind step needs"),
    "timeIntegration": Spec("RK3", "", doc="explicit concentration update: SSP Runge-Kutta 3 "
                            "(required by WENO5) or forward Euler (TVD schemes)",
                            choices=("RK3", "Euler")),
    "convectionScheme": Spec("WENO5", "", doc="face interpolation of C in div(phiS,C)",
                             choices=("upwind", "vanLeer", "MUSCL", "limitedLinear 1", "Minmod",
                                      "WENO5")),
    "boundedConvection": Spec("auto", "", doc="global-bounds flux limiter toward upwind "
                              "(auto: on for WENO5)", choices=("auto", "on", "off")),
    "flowModel": Spec("darcy", "", doc="slurry flux: darcy (pressure equation) or prescribed "
                      "(from the initial Us field, no pressure solve; verification)",
                      choices=("darcy", "prescribed")),
}

#: Parameters with their own ceilings tied to another parameter.
_BELOW_PACKING = ("inletConcentration", "initialConcentration")


def _coerce(name: str, value: Any) -> Any:
    spec = PARAMETERS[name]
    kind = spec.kind
    try:
        if kind is bool:
            if isinstance(value, str):
                low = value.strip().lower()
                if low in ("true", "on", "yes", "1"):
                    return True
                if low in ("false", "off", "no", "0"):
                    return False
                raise ValueError(value)
            if isinstance(value, (bool, int)):
                return bool(value)
            raise ValueError(value)
        if kind is int:
            as_float = float(value)
            if as_float != int(as_float):
                raise ValueError(value)
            return int(as_float)
        if kind is float:
            return float(value)
        return str(value)
    except (TypeError, ValueError):
        raise HarnessError(
            f"parameter '{name}' = {value!r} is not a valid {kind.__name__}; "
            f"allowed: {spec.describe_range()}"
        ) from None


@dataclass
class Region:
    """A box [x0, x1] x [y0, y1] in which the initial concentration is C."""

    x0: float
    y0: float
    x1: float
    y1: float
    C: float


@dataclass
class Case:
    name: str
    description: str = ""
    parameters: dict[str, Any] = field(default_factory=lambda: {k: s.default for k, s in PARAMETERS.items()})
    closed: bool = False  # closed box (walls all round) instead of inlet/outlet
    periodic: bool = False  # doubly periodic box (cyclic left/right, top/bottom)
    #: (low, high) of the bounded-convection limiter; None: the solver's rule ([0, Ccp] with
    #: settling, else the range of the initial and boundary values)
    convection_bounds: tuple[float, float] | None = None
    #: initial fields written into 0.orig by the renderer instead of the uniform values
    #: (verification): "C" -> cell values (cell = ix + nx iy), "Us" -> one vector
    initial_fields: dict[str, Any] = field(default_factory=dict)
    regions: list[Region] = field(default_factory=list)

    # -- building -----------------------------------------------------------------------------
    def set(self, name: str, value: Any) -> None:
        if name not in PARAMETERS:
            raise HarnessError(
                f"unknown parameter '{name}'; allowed names: {', '.join(sorted(PARAMETERS))}"
            )
        self.parameters[name] = _coerce(name, value)

    def set_reynolds(self, re: float) -> None:
        """muFluid = rhoFluid * inletVelocity * aperture / Re (the paper's definition)."""
        if not (re > 0 and re <= 1e7):
            raise HarnessError(f"Reynolds number {re!r} is outside the allowed range (0, 1e7]")
        p = self.parameters
        self.set("muFluid", p["rhoFluid"] * p["inletVelocity"] * p["aperture"] / re)

    @property
    def reynolds(self) -> float:
        p = self.parameters
        return p["rhoFluid"] * p["inletVelocity"] * p["aperture"] / p["muFluid"]

    # -- checking -----------------------------------------------------------------------------
    def validate(self) -> "Case":
        p = self.parameters
        for name, spec in PARAMETERS.items():
            value = p[name]
            if spec.choices and value not in spec.choices:
                raise HarnessError(
                    f"parameter '{name}' = {value!r} is not allowed; allowed: {spec.describe_range()}"
                )
            if spec.low is not None and not (spec.low <= value <= spec.high):
                raise HarnessError(
                    f"parameter '{name}' = {value!r} is outside the allowed range "
                    f"{spec.describe_range()}"
                )
        for name in _BELOW_PACKING:
            if p[name] >= p["closePacking"]:
                raise HarnessError(
                    f"parameter '{name}' = {p[name]!r} must be below closePacking = "
                    f"{p['closePacking']!r} (allowed: [0, closePacking))"
                )
        if p["convectionScheme"] == "WENO5" and p["timeIntegration"] != "RK3":
            raise HarnessError(
                "convectionScheme WENO5 needs timeIntegration RK3 (SSP Runge-Kutta 3; forward "
                "Euler is unstable with WENO5); allowed with Euler: upwind, vanLeer, MUSCL, "
                "limitedLinear 1, Minmod")
        if self.closed and self.periodic:
            raise HarnessError("a case is either closed or periodic, not both")
        if p["packingCutoffWidth"] >= p["closePacking"]:
            raise HarnessError("parameter 'packingCutoffWidth' must be below closePacking")
        if p["writeInterval"] < p["deltaT"]:
            raise HarnessError(
                f"parameter 'writeInterval' = {p['writeInterval']!r} must be at least deltaT = "
                f"{p['deltaT']!r}"
            )
        for r in self.regions:
            if not (0 <= r.C < p["closePacking"]):
                raise HarnessError(f"region concentration C = {r.C!r} must be in [0, closePacking)")
        return self


def parse_assignment(text: str) -> tuple[str, str]:
    if "=" not in text:
        raise HarnessError(f"--set expects name=value, got {text!r}")
    name, value = text.split("=", 1)
    return name.strip(), value.strip()


def load_case(path: str | Path) -> Case:
    """Read a case file: optional `description`, `reynolds`, `closed`, [parameters], [[regions]]."""
    path = Path(path)
    if not path.is_file():
        candidate = CASES_DIR / f"{path}.toml" if path.suffix != ".toml" else CASES_DIR / path.name
        if candidate.is_file():
            path = candidate
        else:
            known = ", ".join(sorted(p.stem for p in CASES_DIR.glob("*.toml")))
            raise HarnessError(f"case file '{path}' not found; known cases: {known}")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise HarnessError(f"case file {path}: {exc}") from None
    allowed = {"description", "reynolds", "closed", "periodic", "parameters", "regions"}
    unknown = set(data) - allowed
    if unknown:
        raise HarnessError(f"case file {path}: unknown keys {sorted(unknown)}; allowed: {sorted(allowed)}")
    case = Case(name=path.stem, description=data.get("description", ""),
                closed=bool(data.get("closed", False)),
                periodic=bool(data.get("periodic", False)))
    for name, value in data.get("parameters", {}).items():
        case.set(name, value)
    if "reynolds" in data:
        case.set_reynolds(float(data["reynolds"]))
    for r in data.get("regions", []):
        try:
            case.regions.append(Region(**{k: float(v) for k, v in r.items()}))
        except TypeError:
            raise HarnessError(f"case file {path}: a region needs x0, y0, x1, y1, C") from None
    return case


def paper_case(re: float) -> Case:
    """The paper's Table 1 case at Reynolds number re."""
    case = load_case(CASES_DIR / "paper-re1000.toml")
    case.set_reynolds(re)
    case.name = f"paper-re{re:g}"
    case.description = f"Zeng & Li (2020) Table 1 slot at Re = {re:g}"
    return case
