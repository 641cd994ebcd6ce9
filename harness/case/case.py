"""A case: validated parameters (the registry's names and SI units), its geometry kind,
initial regions, and the case files under cases/ that describe one.

A case file (TOML) names a starting point and overrides; `--set name=value` overrides on
the command line; `--re N` sets muFluid = rhoFluid U w / N. Its `[concentration]` and
`[mppic]` tables override parameters for that method only (say, a mesh per method).
"""

from __future__ import annotations

import copy
import math
import re
import tomllib
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..closures import Closures
from ..errors import HarnessError, UsageError
from ..experiments import EXPERIMENTS
from .aperture import ApertureTable, check_aperture, load_aperture_csv
from .methods import KEYS, METHODS
from .parameters import PARAMETERS, defaults, problems
from .ports import Port, check_ports, parse_port, port_area
from .proppants import (
    ProppantClass,
    check_classes,
    check_port_shares,
    mixture_properties,
    parse_class,
)
from .schedule import Stage, check_stages, parse_stage, peak_flow

REPO_ROOT = Path(__file__).resolve().parents[2]
CASES_DIR = REPO_ROOT / "cases"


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
    #: openings in the walls (harness/case/ports.py); empty: the paper's slot, inlet over
    #: the whole left wall, outlet over the whole right wall
    ports: list[Port] = field(default_factory=list)
    #: the injection schedule (harness/case/schedule.py); empty: constant injection
    stages: list[Stage] = field(default_factory=list)
    #: set by --end-time: the run may end before some stages start (they stay in the
    #: tables, so that the stages before them, a ramp toward one included, run as written)
    end_time_cuts_schedule: bool = False
    #: proppant classes (harness/case/proppants.py); empty: one proppant, dParticle and
    #: rhoParticle
    proppants: list[ProppantClass] = field(default_factory=list)
    #: the aperture grid of apertureProfile table (harness/case/aperture.py)
    aperture_table: ApertureTable | None = None
    #: laboratory measurements the report shows beside the results (harness/experiments.py)
    experiment: str = ""
    #: method key -> name -> value for that method only (a case file's [concentration] and
    #: [mppic] tables), over `parameters`; for_method applies them
    method_parameters: dict[str, dict[str, Any]] = field(default_factory=dict)

    # -- building -----------------------------------------------------------------------------
    @classmethod
    def paper(cls, re: float = 1000.0) -> Case:
        """The paper's Table 1 slot at Reynolds number re (muFluid follows re)."""
        return paper_case(re)

    @classmethod
    def from_file(cls, path: str | Path) -> Case:
        """A case file (cases/*.toml), checked as `harness run --case` checks it."""
        return load_case(path)

    def set(self, name: str, value: Any) -> None:
        """One registry entry (SI units) of its registry type; its range and relations are
        checked by validate(), which every run calls before it writes anything."""
        self.parameters[name] = coerce(name, value)

    def set_classes(self, classes: list[ProppantClass]) -> None:
        """Carry these proppant classes (two or more; [] for one proppant): dParticle and
        rhoParticle become the mixture's (mixture_properties)."""
        check_classes(classes)
        self.proppants = list(classes)
        if classes:
            for name, value in mixture_properties(classes).items():
                self.set(name, value)

    def set_for_method(self, method: str, name: str, value: Any) -> None:
        """Override one parameter for one method only."""
        known_method(method)
        if name in SHARED:
            raise HarnessError(
                f"[{method}] '{name}': the slot ({', '.join(SHARED)}) is the same for both "
                "methods (they are compared over it); set it in [parameters]"
            )
        try:
            value = coerce(name, value)
        except HarnessError as exc:
            raise HarnessError(f"[{method}] {exc}") from None
        problem = PARAMETERS[name].problem(value)
        if problem:
            raise HarnessError(f"[{method}] {problem}")
        self.method_parameters.setdefault(method, {})[name] = value

    def for_method(self, method: str) -> Case:
        """The case as `method` runs it: a copy with that method's overrides applied (and
        none left, so it renders and validates as a plain case)."""
        known_method(method)
        case = copy.deepcopy(self)
        case.method_parameters = {}
        for name, value in self.method_parameters.get(method, {}).items():
            case.set(name, value)
        return case

    def drop_method_overrides(self, names: tuple[str, ...]) -> list[str]:
        """Remove these names from every method's overrides; '[method] name' of each
        removed."""
        dropped = []
        for method, values in self.method_parameters.items():
            for name in names:
                if values.pop(name, None) is not None:
                    dropped.append(f"[{method}] {name}")
        self.method_parameters = {m: v for m, v in self.method_parameters.items() if v}
        return dropped

    def set_reynolds(self, re: float) -> None:
        """muFluid = rhoFluid * inletVelocity * aperture / Re (the paper's definition); the
        Re that puts muFluid outside its range is refused with the range Re may take."""
        if not (isinstance(re, (int, float)) and math.isfinite(re) and re > 0):
            raise HarnessError(f"Reynolds number {re!r} must be a finite number > 0")
        scale = self.value("rhoFluid") * self.value("inletVelocity") * self.value("aperture")
        spec = PARAMETERS["muFluid"]
        mu = scale / re
        if not (spec.low <= mu <= spec.high):  # type: ignore[operator]
            raise HarnessError(
                f"Reynolds number {re:g} needs muFluid = {mu:.3g} Pa s, outside its range "
                f"{spec.describe_range()}: with rhoFluid {self.value('rhoFluid'):g} kg/m^3, "
                f"inletVelocity {self.value('inletVelocity'):g} m/s and aperture "
                f"{self.value('aperture'):g} m, Re can be {scale / spec.high:.3g} to "  # type: ignore[operator]
                f"{scale / spec.low:.3g}"  # type: ignore[operator]
            )
        self.set("muFluid", mu)

    @property
    def reynolds(self) -> float:
        p = self.parameters
        return (
            float(p["rhoFluid"])
            * float(p["inletVelocity"])
            * float(p["aperture"])
            / float(p["muFluid"])
        )

    @property
    def inlet_speed(self) -> float:
        """The fastest slurry speed through an inlet at any time of its schedule [m/s]."""
        if not self.ports:
            return self.value("inletVelocity")
        return max(peak_flow(self, p) / port_area(self, p) for p in self.ports if p.inlet)

    def value(self, name: str) -> float:
        """A numeric parameter as a float."""
        return float(self.parameters[name])

    @property
    def cells(self) -> int:
        return int(self.parameters["cellsX"]) * int(self.parameters["cellsY"])

    # -- checking -----------------------------------------------------------------------------
    def validate(self, methods: tuple[str, ...] = ()) -> Case:
        """Refuse what no method can run (and, for the methods given, their own relations;
        empty: every method's). With per-method overrides, each method's own case is
        checked (for_method)."""
        if self.method_parameters:
            for m in methods or KEYS:
                self._validate_method(m)
            return self
        if not NAME.fullmatch(self.name):
            raise HarnessError(
                f"case name {self.name!r} may hold only letters, digits and . _ - (it names "
                "folders and goes into the case dictionaries)"
            )
        if "\n" in self.description or any(
            unicodedata.category(ch) == "Cc" for ch in self.description
        ):
            raise HarnessError(
                "case 'description' must be one line of text without control characters "
                "(it goes into a comment of constant/caseParameters)"
            )
        check_port_shares(self.proppants, self.ports)
        scheduled = any(stage.proppants for stage in self.stages) or any(
            p.proppants for p in self.ports
        )
        for k in self.proppants:
            if k.fraction == 0 and not scheduled:
                raise HarnessError(
                    f"proppant class {k.name}: fraction = 0 and no stage gives it a share "
                    "([stages.proppants]): it would never be in the slot"
                )
        for k in self.proppants:  # (before the mixture's dParticle says it less plainly)
            if not k.diameter < self.value("aperture"):
                raise HarnessError(
                    f"proppant class {k.name}: diameter = {k.diameter:g} m must be below "
                    f"aperture = {self.value('aperture'):g} m (a grain must fit in the fracture)"
                )
        found = problems(self.parameters, methods)
        if found:
            raise HarnessError(found[0])
        if self.closed and self.periodic:
            raise HarnessError("a case is either closed or periodic, not both")
        self._check_regions()
        check_classes(self.proppants)
        if self.proppants and "C" in self.initial_fields:
            raise HarnessError(
                "an explicit initial C field (a verification case's) with proppant classes: "
                "give the classes' initial suspension as initialConcentration and regions"
            )
        check_ports(self)
        check_stages(self)
        check_aperture(self, methods)
        self._check_size()
        self._check_time_step()
        return self

    def _validate_method(self, method: str) -> None:
        try:
            self.for_method(method).validate((method,))
        except HarnessError as exc:
            own = self.method_parameters.get(method)
            if not own:
                raise
            # say which method's case broke it: its overrides may be the cause
            raise type(exc)(
                f"{exc} (the {method} case, with its [{method}] {', '.join(own)})"
            ) from None

    def _check_regions(self) -> None:
        packing = self.value("closePacking")
        length, height = self.value("length"), self.value("height")
        for k, r in enumerate(self.regions):
            where = f"region {k + 1} ({r.x0:g}, {r.y0:g}) - ({r.x1:g}, {r.y1:g})"
            if not (0 <= r.C < packing):
                raise HarnessError(
                    f"{where}: concentration C = {r.C!r} must be in [0, closePacking = {packing!r})"
                )
            if not (0 <= r.x0 < r.x1 <= length and 0 <= r.y0 < r.y1 <= height):
                raise HarnessError(
                    f"{where} must lie inside the slot [0, {length:g}] x [0, {height:g}] m "
                    "with x0 < x1 and y0 < y1"
                )

    def _check_time_step(self) -> None:
        """deltaT against maxParticleCourant: the solvers check the same at start-up."""
        speed = max(
            self.inlet_speed,
            Closures.from_dictionary(self.parameters).hindered_slip(0.0),
        )
        cell = min(
            self.value("length") / self.value("cellsX"), self.value("height") / self.value("cellsY")
        )
        limit, dt = self.value("maxParticleCourant"), self.value("deltaT")
        cells = speed * dt / cell
        if cells > limit:
            raise HarnessError(
                f"parameter 'deltaT' = {dt!r} moves the inlet flow or a settling grain "
                f"{cells:.3g} cells in one step, more than maxParticleCourant = {limit:g}: "
                f"shorten deltaT (to at most {limit * cell / speed:.3g} s) or raise "
                "maxParticleCourant"
            )

    def _check_size(self) -> None:
        """Refuse a mesh that cannot fit in this machine's memory."""
        need = self.cells * BYTES_PER_CELL
        have = machine_memory()
        if have and need > 0.8 * have:
            raise HarnessError(
                f"cellsX x cellsY = {self.cells:,} cells need about {need / 2**30:.3g} GiB "
                f"(about {BYTES_PER_CELL / 1024:g} KiB a cell), more than this machine's "
                f"{have / 2**30:.3g} GiB can hold; use fewer cells"
            )


#: Letters, digits, '.', '_', '-': what a case name (a folder name) may hold.
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*")
#: Memory per cell, measured with the solvers' peak resident size on 2,500 and 40,000 cells
#: (paper case): 1.4 KiB for concentrationTransportFoam, 2.5 KiB for fracturePICFoam plus
#: about 2 KiB of parcels at 10 per cell; twice that, for the analysis and a margin.
BYTES_PER_CELL = 8 * 1024


def machine_memory() -> int | None:
    """Total memory of this machine in bytes (None if unknown)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemTotal:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


#: Parameters both methods must share: the slot they are compared over.
SHARED = ("length", "height", "aperture", "apertureProfile", "apertureAxis", "apertureEnd")


def coerce(name: str, value: Any) -> Any:
    """value as parameter name's registry type; unknown names and bad types refused."""
    spec = PARAMETERS.get(name)
    if spec is None:
        raise HarnessError(
            f"unknown parameter '{name}'; allowed names: {', '.join(sorted(PARAMETERS))}"
        )
    try:
        return spec.coerce(value)
    except (TypeError, ValueError):
        raise HarnessError(
            f"parameter '{name}' = {value!r} is not a valid {spec.kind.__name__}; "
            f"allowed: {spec.describe_range()}"
        ) from None


def known_method(method: str) -> None:
    if method not in METHODS:
        raise HarnessError(f"method '{method}' is not one of {', '.join(KEYS)}")


def parse_assignment(text: str) -> tuple[str, str]:
    if "=" not in text:
        raise HarnessError(f"--set expects name=value, got {text!r}")
    name, value = text.split("=", 1)
    return name.strip(), value.strip()


CASE_FILE_KEYS = (
    "description",
    "reynolds",
    "closed",
    "periodic",
    "parameters",
    "regions",
    "ports",
    "stages",
    "proppants",
    "experiment",
    "aperture_table",
    *KEYS,  # [concentration], [mppic]: that method's parameter overrides
)
REGION_KEYS = ("x0", "y0", "x1", "y1", "C")


def _number(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise HarnessError(f"{what} = {value!r} must be a finite number")
    return float(value)


def load_case(path: str | Path) -> Case:
    """Read a case file: optional `description`, `reynolds`, `closed`, `periodic`,
    [parameters], [[regions]], [[ports]], [[stages]], [[proppants]], and a table per method
    ([concentration], [mppic]) of parameters for that method only."""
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
    except (OSError, UnicodeDecodeError) as exc:
        raise HarnessError(f"case file {path} cannot be read: {exc}") from None
    unknown = set(data) - set(CASE_FILE_KEYS)
    if unknown:
        raise HarnessError(
            f"case file {path}: unknown keys {sorted(unknown)}; allowed: {sorted(CASE_FILE_KEYS)} "
            f"(a table of one method's own parameters is named by its key: {', '.join(KEYS)})"
        )
    for key in ("closed", "periodic"):
        if key in data and not isinstance(data[key], bool):
            raise HarnessError(
                f"case file {path}: '{key}' = {data[key]!r} must be true or "
                "false (a TOML boolean, not a string)"
            )
    if not isinstance(data.get("description", ""), str):
        raise HarnessError(f"case file {path}: 'description' must be a string")
    parameters = data.get("parameters", {})
    if not isinstance(parameters, dict):
        raise HarnessError(f"case file {path}: [parameters] must be a table of name = value")
    regions = data.get("regions", [])
    if not isinstance(regions, list) or not all(isinstance(r, dict) for r in regions):
        raise HarnessError(f"case file {path}: regions must be [[regions]] tables")
    ports = data.get("ports", [])
    if not isinstance(ports, list):
        raise HarnessError(f"case file {path}: ports must be [[ports]] tables")
    stages = data.get("stages", [])
    if not isinstance(stages, list):
        raise HarnessError(f"case file {path}: stages must be [[stages]] tables")
    proppants = data.get("proppants", [])
    if not isinstance(proppants, list):
        raise HarnessError(f"case file {path}: proppants must be [[proppants]] tables")
    case = Case(
        name=path.stem,
        description=data.get("description", ""),
        closed=data.get("closed", False),
        periodic=data.get("periodic", False),
    )
    for name, value in parameters.items():
        case.set(name, value)
    if "reynolds" in data:
        case.set_reynolds(_number(data["reynolds"], f"case file {path}: 'reynolds'"))
    for k, r in enumerate(regions):
        if sorted(r) != sorted(REGION_KEYS):
            raise HarnessError(
                f"case file {path}: region {k + 1} needs exactly "
                f"{', '.join(REGION_KEYS)}; it has {', '.join(r) or 'nothing'}"
            )
        case.regions.append(
            Region(
                **{
                    key: _number(r[key], f"case file {path}: region {k + 1} '{key}'")
                    for key in REGION_KEYS
                }
            )
        )
    case.ports = [parse_port(p, f"case file {path}: port {k + 1}") for k, p in enumerate(ports)]
    if proppants:
        given = sorted({"dParticle", "rhoParticle"} & set(parameters))
        if given:
            raise HarnessError(
                f"case file {path}: [parameters] {', '.join(given)} with [[proppants]]: the "
                "classes give each its own diameter and density"
            )
        case.set_classes(
            [parse_class(c, f"case file {path}: proppant {k + 1}") for k, c in enumerate(proppants)]
        )
    experiment = data.get("experiment", "")
    if experiment and experiment not in EXPERIMENTS:
        raise HarnessError(
            f"case file {path}: experiment = {experiment!r} is not one we hold; known: "
            f"{', '.join(sorted(EXPERIMENTS))}"
        )
    case.experiment = experiment
    if "aperture_table" in data:
        case.aperture_table = _load_aperture_table(data["aperture_table"], path)
    case.stages = [parse_stage(s, f"case file {path}: stage {k + 1}") for k, s in enumerate(stages)]
    _load_method_tables(case, data, path)
    return case


def _load_aperture_table(value: Any, path: Path) -> ApertureTable:
    """aperture_table = '<file>.csv', relative to the case file's folder."""
    if not isinstance(value, str) or not value.strip():
        raise HarnessError(
            f"case file {path}: aperture_table = {value!r} must be the path of a CSV file "
            "(columns x, y, aperture in m), relative to the case file"
        )
    return load_aperture_csv(path.parent / value)


def _load_method_tables(case: Case, data: dict[str, Any], path: Path) -> None:
    for method in KEYS:
        table = data.get(method, {})
        if not isinstance(table, dict):
            raise HarnessError(
                f"case file {path}: [{method}] must be a table of name = value (parameters "
                f"for the {method} method only); allowed tables: "
                + ", ".join(f"[{k}]" for k in KEYS)
            )
        for name, value in table.items():
            try:
                case.set_for_method(method, name, value)
            except HarnessError as exc:
                raise HarnessError(f"case file {path}: {exc}") from None


PAPER_CASE = "paper-re1000"


def paper_case(re: float) -> Case:
    """The paper's Table 1 case at Reynolds number re."""
    case = load_case(CASES_DIR / f"{PAPER_CASE}.toml")
    case.set_reynolds(re)
    name_paper_case(case)
    return case


def name_paper_case(case: Case) -> None:
    """A paper case is named by its effective Reynolds number."""
    re = case.reynolds
    case.name = "paper-re" + f"{re:.6g}".replace("+", "")
    case.description = f"Zeng & Li (2020) Table 1 slot at Re = {re:.4g}"


@dataclass
class Overrides:
    """What the command line changes in a case, applied in one documented order: --set,
    then --cells and --end-time, then --re (last, so that muFluid follows the density,
    speed and aperture the case ends up with). A flag and a --set of the same entry are
    refused, not ranked."""

    reynolds: float | None = None
    assignments: list[str] = field(default_factory=list)
    end_time: float | None = None
    cells: tuple[int, int] | None = None

    def apply(self, case: Case, paper: bool) -> list[str]:
        """Change case; return notes on what changed that was not asked for."""
        given: dict[str, str] = {}
        for text in self.assignments:
            name, value = parse_assignment(text)
            if name in given:
                raise UsageError(f"--set {name} is given twice ({given[name]}, {value})")
            given[name] = value
        flags: tuple[tuple[str, tuple[str, ...], object], ...] = (
            ("--cells", ("cellsX", "cellsY"), self.cells),
            ("--end-time", ("endTime",), self.end_time),
            ("--re", ("muFluid",), self.reynolds),
        )
        for flag, entries, flag_value in flags:
            clash = [e for e in entries if e in given]
            if flag_value is not None and clash:
                raise UsageError(f"{flag} and --set {clash[0]} both set {clash[0]}; give one")
        notes = []
        # The command line sets both methods: a per-method override of the same entry
        # would otherwise silently win over it.
        for name, value in given.items():
            case.set(name, value)
            notes += _drop_overrides(case, (name,), f"--set {name}")
        if self.cells is not None:
            case.set("cellsX", self.cells[0])
            case.set("cellsY", self.cells[1])
            notes += _drop_overrides(case, ("cellsX", "cellsY"), "--cells")
        if self.end_time is not None:
            case.set("endTime", self.end_time)
            notes += _drop_overrides(case, ("endTime",), "--end-time")
            notes += _cut_schedule(case, self.end_time)
            if "writeInterval" not in given:
                notes += _lower_write_interval(case, self.end_time)
        if self.reynolds is not None:
            case.set_reynolds(self.reynolds)
            notes += _drop_overrides(case, ("muFluid",), "--re")
        if paper:
            name_paper_case(case)
        return notes


def _drop_overrides(case: Case, names: tuple[str, ...], flag: str) -> list[str]:
    dropped = case.drop_method_overrides(names)
    if not dropped:
        return []
    return [f"{flag} sets both methods: the case file's {', '.join(dropped)} no longer apply"]


def _cut_schedule(case: Case, end_time: float) -> list[str]:
    """--end-time may end a scheduled case early: the stages from it on do not happen."""
    later = [s for s in case.stages if s.start >= end_time]
    if not later:
        return []
    case.end_time_cuts_schedule = True
    first = later[0]
    named = f"stage '{first.name}'" if first.name else f"stage {case.stages.index(first) + 1}"
    more = f" and {len(later) - 1} later" if len(later) > 1 else ""
    return [
        f"--end-time {end_time:g} s ends the run before {named} (from {first.start:g} s)"
        f"{more}: not in this run"
    ]


def _lower_write_interval(case: Case, end_time: float) -> list[str]:
    """--end-time lowers a longer writeInterval (the case's and each method's) to it."""
    notes = []
    if case.value("writeInterval") > end_time:
        case.set("writeInterval", end_time)
        notes.append(
            f"writeInterval lowered to the end time {end_time:g} s "
            "(--end-time; give --set writeInterval=... to choose it)"
        )
    for method, values in case.method_parameters.items():
        if float(values.get("writeInterval", 0.0)) > end_time:
            values["writeInterval"] = coerce("writeInterval", end_time)
            notes.append(f"[{method}] writeInterval lowered to the end time {end_time:g} s")
    return notes


def build_case(
    case_file: str | None, overrides: Overrides, default_reynolds: float = 1000.0
) -> tuple[Case, list[str]]:
    """The case of a case file, or the paper case, with the command line's overrides."""
    if case_file:
        case = load_case(case_file)
    else:
        case = paper_case(default_reynolds)
    notes = overrides.apply(case, paper=not case_file)
    return case, notes
