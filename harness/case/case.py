"""A case: validated parameters (the registry's names and SI units), its geometry kind,
initial regions, and the case files under cases/ that describe one.

A case file (TOML) names a starting point and overrides; `--set name=value` overrides on
the command line; `--re N` sets muFluid = rhoFluid U w / N.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import HarnessError
from .parameters import PARAMETERS, defaults, problems

REPO_ROOT = Path(__file__).resolve().parents[2]
CASES_DIR = REPO_ROOT / "cases"
#: --re N: Re = rhoFluid inletVelocity aperture / muFluid.
REYNOLDS_RANGE = (0.0, 1e7)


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
    #: name -> value, each of its registry type (validated by set and validate)
    parameters: dict[str, Any] = field(default_factory=defaults)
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
        spec = PARAMETERS.get(name)
        if spec is None:
            raise HarnessError(
                f"unknown parameter '{name}'; allowed names: {', '.join(sorted(PARAMETERS))}"
            )
        try:
            self.parameters[name] = spec.coerce(value)
        except (TypeError, ValueError):
            raise HarnessError(
                f"parameter '{name}' = {value!r} is not a valid {spec.kind.__name__}; "
                f"allowed: {spec.describe_range()}"
            ) from None

    def set_reynolds(self, re: float) -> None:
        """muFluid = rhoFluid * inletVelocity * aperture / Re (the paper's definition)."""
        low, high = REYNOLDS_RANGE
        if not (low < re <= high):
            raise HarnessError(
                f"Reynolds number {re!r} is outside the allowed range ({low:g}, {high:g}]"
            )
        p = self.parameters
        self.set(
            "muFluid", float(p["rhoFluid"]) * float(p["inletVelocity"]) * float(p["aperture"]) / re
        )

    @property
    def reynolds(self) -> float:
        p = self.parameters
        return (
            float(p["rhoFluid"])
            * float(p["inletVelocity"])
            * float(p["aperture"])
            / float(p["muFluid"])
        )

    def value(self, name: str) -> float:
        """A numeric parameter as a float."""
        return float(self.parameters[name])

    # -- checking -----------------------------------------------------------------------------
    def validate(self) -> Case:
        found = problems(self.parameters)
        if found:
            raise HarnessError(found[0])
        if self.closed and self.periodic:
            raise HarnessError("a case is either closed or periodic, not both")
        packing = self.value("closePacking")
        for r in self.regions:
            if not (0 <= r.C < packing):
                raise HarnessError(
                    f"region concentration C = {r.C!r} must be in [0, closePacking = {packing!r})"
                )
        return self


def parse_assignment(text: str) -> tuple[str, str]:
    if "=" not in text:
        raise HarnessError(f"--set expects name=value, got {text!r}")
    name, value = text.split("=", 1)
    return name.strip(), value.strip()


CASE_FILE_KEYS = ("description", "reynolds", "closed", "periodic", "parameters", "regions")


def load_case(path: str | Path) -> Case:
    """Read a case file: optional `description`, `reynolds`, `closed`, `periodic`,
    [parameters], [[regions]]."""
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
    unknown = set(data) - set(CASE_FILE_KEYS)
    if unknown:
        raise HarnessError(
            f"case file {path}: unknown keys {sorted(unknown)}; allowed: {sorted(CASE_FILE_KEYS)}"
        )
    case = Case(
        name=path.stem,
        description=str(data.get("description", "")),
        closed=bool(data.get("closed", False)),
        periodic=bool(data.get("periodic", False)),
    )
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
