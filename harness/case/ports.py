"""Ports: openings in the slot's walls through which slurry enters or fluid leaves.

A case without ports is the paper's slot: the inlet is the whole left wall, the outlet
the whole right wall. A case with ports lists them; every other boundary face is wall.
The mesh stays the case's uniform grid: a boundary face belongs to a port when its centre
lies inside the port's interval (OpenFOAM's topoSet and createPatch carve the port patches
out of the wall patches, reading the intervals from caseParameters, so an edit there
carries through). The real port is therefore a whole number of faces; an inlet's flow is
kept exact (flowRateInletVelocity), only its area follows the grid.

The fields of a port (unit, range, meaning) are declared once, in PORT_FIELDS.
"""

from __future__ import annotations

import itertools
import math
import re
from dataclasses import dataclass
from typing import Any, Protocol

from ..errors import HarnessError
from .parameters import PARAMETERS, Spec

#: The four walls of the slot, as they are named as mesh patches.
WALLS = ("left", "right", "bottom", "top")
KINDS = ("inlet", "outlet")
#: A port's name is a patch name and an OpenFOAM macro prefix (<name>Start ...).
PORT_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]{0,31}")
#: Patch names a port may not take.
RESERVED = set(WALLS) | {"frontAndBack", "sides", "walls"}
#: caseParameters' entries of a port: <name>Start, <name>End, <name>Flow, <name>Concentration.
MACRO_SUFFIXES = ("Start", "End", "Flow", "Concentration")

#: The fields of a port in a case file, each declared once.
PORT_FIELDS: dict[str, Spec] = {
    s.name: s
    for s in (
        Spec("start", 0.0, "m", "where the port begins along its wall", "ports", 0.0, 1e4),
        Spec("end", 0.0, "m", "where the port ends along its wall", "ports", 0.0, 1e4),
        Spec(
            "flow",
            0.0,
            "m^3/s",
            "volumetric slurry flow into the slot through an inlet port",
            "ports",
            1e-12,
            10.0,
        ),
        Spec(
            "velocity",
            0.0,
            "m/s",
            "slurry speed through an inlet port (instead of flow)",
            "ports",
            1e-9,
            100.0,
        ),
        Spec(
            "concentration",
            0.0,
            "",
            "proppant volume fraction of an inlet port's slurry (default inletConcentration)",
            "ports",
            0.0,
            0.74,
        ),
    )
}
PORT_KEYS = ("name", "wall", "kind", "proppants", *PORT_FIELDS)


class Case(Protocol):
    """What the port rules read of a case (harness.case.case.Case)."""

    parameters: dict[str, Any]
    ports: list[Port]
    stages: list[Any]  # harness.case.schedule.Stage
    end_time_cuts_schedule: bool
    closed: bool
    periodic: bool

    def value(self, name: str) -> float: ...


@dataclass(frozen=True)
class Port:
    name: str
    wall: str
    kind: str
    start: float
    end: float
    flow: float | None = None  # m^3/s (inlets: this or velocity)
    velocity: float | None = None  # m/s
    concentration: float | None = None  # inlets; None: inletConcentration
    #: an inlet's own proppant class shares (class -> share; None: the case's, or the
    #: schedule's), harness/case/proppants.py checks them against the classes
    proppants: dict[str, float] | None = None

    @property
    def inlet(self) -> bool:
        return self.kind == "inlet"


def wall_length(case: Case, wall: str) -> float:
    return case.value("height") if wall in ("left", "right") else case.value("length")


def face_size(case: Case, wall: str) -> float:
    """The size of one boundary face along the wall."""
    if wall in ("left", "right"):
        return case.value("height") / int(case.parameters["cellsY"])
    return case.value("length") / int(case.parameters["cellsX"])


def port_faces(case: Case, port: Port) -> range:
    """Indices (along the wall, from its low end) of the faces whose centre lies in
    [start, end], the rule of topoSet's box."""
    h = face_size(case, port.wall)
    n = round(wall_length(case, port.wall) / h)
    first = max(0, math.ceil(port.start / h - 0.5))
    last = min(n - 1, math.floor(port.end / h - 0.5))
    return range(first, last + 1)


def edge_on_face_centre(case: Case, port: Port) -> bool:
    """An edge within round-off of a face centre: which side the face falls is a guess."""
    h = face_size(case, port.wall)
    return any(abs(x / h - 0.5 - round(x / h - 0.5)) < 1e-6 for x in (port.start, port.end))


def real_interval(case: Case, port: Port) -> tuple[float, float]:
    """The port as the mesh holds it: from the first face's low edge to the last's high."""
    faces = port_faces(case, port)
    h = face_size(case, port.wall)
    return faces.start * h, faces.stop * h


def port_area(case: Case, port: Port) -> float:
    """The port's real area [m^2]: its faces times the aperture."""
    low, high = real_interval(case, port)
    return (high - low) * case.value("aperture")


def port_flow(case: Case, port: Port) -> float:
    """The slurry flow of an inlet [m^3/s]: as given, or its speed times its real area."""
    if port.flow is not None:
        return port.flow
    return float(port.velocity or 0.0) * port_area(case, port)


def port_concentration(case: Case, port: Port) -> float:
    if port.concentration is None:
        return case.value("inletConcentration")
    return port.concentration


def wall_patches(case: Case) -> tuple[str, ...]:
    """The wall patches that keep faces once the ports are carved out."""
    kept = []
    for wall in WALLS:
        h = face_size(case, wall)
        n = round(wall_length(case, wall) / h)
        taken = sum(len(port_faces(case, p)) for p in case.ports if p.wall == wall)
        if taken < n:
            kept.append(wall)
    return tuple(kept)


def parse_port(data: Any, where: str) -> Port:
    """A port from its case-file table; the shape is checked here, the geometry against
    the case in check_ports."""
    if not isinstance(data, dict):
        raise HarnessError(f"{where} must be a [[ports]] table")
    unknown = sorted(set(data) - set(PORT_KEYS))
    if unknown:
        raise HarnessError(f"{where}: unknown keys {unknown}; allowed: {list(PORT_KEYS)}")
    for key in ("name", "wall", "kind", "start", "end"):
        if key not in data:
            raise HarnessError(f"{where}: '{key}' is missing")
    name, wall, kind = data["name"], data["wall"], data["kind"]
    if not (isinstance(name, str) and PORT_NAME.fullmatch(name)) or name in RESERVED:
        raise HarnessError(
            f"{where}: name = {name!r} must be a letter then up to 31 letters or digits "
            f"(it names a mesh patch), not one of {sorted(RESERVED)}"
        )
    clash = [m for m in (f"{name}{suffix}" for suffix in MACRO_SUFFIXES) if m in PARAMETERS]
    if clash:
        raise HarnessError(
            f"{where}: name = {name!r} would make the caseParameters entry {clash[0]}, a "
            "parameter's own name (a schedule's table would replace it); choose another"
        )
    if wall not in WALLS:
        raise HarnessError(f"{where} '{name}': wall = {wall!r} must be one of {', '.join(WALLS)}")
    if kind not in KINDS:
        raise HarnessError(f"{where} '{name}': kind = {kind!r} must be one of {', '.join(KINDS)}")
    values: dict[str, float | None] = {}
    for key, spec in PORT_FIELDS.items():
        if key not in data:
            values[key] = None
            continue
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise HarnessError(f"{where} '{name}': {key} = {value!r} must be a number")
        problem = (
            None
            if math.isfinite(value) and spec.low <= value <= spec.high  # type: ignore[operator]
            else f"{key} = {value!r} is outside the allowed range {spec.describe_range()}"
        )
        if problem:
            raise HarnessError(f"{where} '{name}': {problem} ({spec.doc})")
        values[key] = float(value)
    if kind == "inlet":
        if (values["flow"] is None) == (values["velocity"] is None):
            raise HarnessError(
                f"{where} '{name}': an inlet needs exactly one of flow [m^3/s] or velocity [m/s]"
            )
    else:
        given = [k for k in ("flow", "velocity", "concentration") if values[k] is not None]
        if given:
            raise HarnessError(
                f"{where} '{name}': an outlet takes no {', '.join(given)} (the fluid leaves "
                "at the outlet pressure)"
            )
    shares = data.get("proppants")
    if shares is not None:
        if kind != "inlet":
            raise HarnessError(f"{where} '{name}': an outlet takes no proppants (it injects none)")
        if not isinstance(shares, dict) or not shares:
            raise HarnessError(
                f"{where} '{name}': proppants must be a table of class name = share of the "
                "port's proppant"
            )
        for key, share in shares.items():
            if isinstance(share, bool) or not isinstance(share, (int, float)):
                raise HarnessError(
                    f"{where} '{name}': proppants.{key} = {share!r} must be a number"
                )
            if not (math.isfinite(share) and 0.0 <= share <= 1.0):
                raise HarnessError(
                    f"{where} '{name}': proppants.{key} = {share!r} is outside [0, 1] (a share of "
                    "the port's proppant)"
                )
        shares = {str(k): float(v) for k, v in shares.items()}
    return Port(name=name, wall=wall, kind=kind, proppants=shares, **values)  # type: ignore[arg-type]


def check_ports(case: Case) -> None:
    """Refuse ports no mesh can hold: outside their wall, narrower than a face, sharing
    faces, an inlet at or past packing, a slot with ports but no outlet."""
    if not case.ports:
        return
    if case.closed or case.periodic:
        raise HarnessError("a closed or periodic box has no ports; remove [[ports]] or closed")
    names = [p.name for p in case.ports]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise HarnessError(f"port names must differ; given twice: {', '.join(dup)}")
    limit = case.value("closePacking") - case.value("packingCutoffWidth")
    for port in case.ports:
        where = f"port '{port.name}' ({port.wall} wall, {port.start:g}-{port.end:g} m)"
        length = wall_length(case, port.wall)
        if not (0 <= port.start < port.end <= length):
            raise HarnessError(
                f"{where} lies outside its wall: need 0 <= start < end <= {length:g} m "
                f"(the {port.wall} wall's length)"
            )
        if edge_on_face_centre(case, port):
            raise HarnessError(
                f"{where}: an edge lies on a boundary face centre, so whether that face "
                "belongs to the port is a matter of round-off; move the edge"
            )
        if len(port_faces(case, port)) == 0:
            h = face_size(case, port.wall)
            cells = math.ceil(length / (port.end - port.start) - 1e-9)
            raise HarnessError(
                f"{where} holds no boundary face centre on a {h:g} m grid: widen it or use "
                f"more cells (at least {cells:d} along the wall)"
            )
        c = port_concentration(case, port)
        if port.inlet and not (0 <= c < limit):
            raise HarnessError(
                f"{where}: concentration = {c!r} must be in [0, closePacking - "
                f"packingCutoffWidth = {limit:g})"
            )
    for wall in WALLS:
        on_wall = sorted((p for p in case.ports if p.wall == wall), key=lambda p: p.start)
        for a, b in itertools.combinations(on_wall, 2):
            if set(port_faces(case, a)) & set(port_faces(case, b)):
                raise HarnessError(
                    f"ports '{a.name}' ({a.start:g}-{a.end:g} m) and '{b.name}' "
                    f"({b.start:g}-{b.end:g} m) on the {wall} wall overlap (they share "
                    "mesh faces): move one, or use more cells"
                )
    if not any(p.kind == "outlet" for p in case.ports):
        raise HarnessError(
            "the ports have no outlet: the fluid is incompressible, so a slot that slurry "
            "enters needs an outlet port"
        )
    if not any(p.inlet for p in case.ports):
        raise HarnessError("the ports have no inlet: add an inlet port")


def function1_values(value: Any) -> list[float]:
    """The values an OpenFOAM Function1 entry takes: a number, or a `table ((t v) ...)`
    as foamlib reads it."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return [float(value)]
    if isinstance(value, (tuple, list)) and len(value) == 2 and value[0] in ("table", "constant"):
        body = value[1]
        if value[0] == "constant":
            return [float(body)]
        return [float(point[1]) for point in body]
    raise HarnessError(f"cannot read {value!r} as a number or a Function1 table")


def inlets_from_parameters(params: dict[str, Any]) -> list[tuple[str, float, float]]:
    """(name, peak flow, peak concentration) of each inlet port of a rendered case, read
    from its caseParameters (so an edit there counts); [] for the paper's slot."""
    inlets = []
    for key in params:
        if key.endswith("Start") and f"{key[:-5]}End" in params:
            name = key[:-5]
            if f"{name}Flow" in params:
                inlets.append(
                    (
                        name,
                        max(function1_values(params[f"{name}Flow"])),
                        max(function1_values(params.get(f"{name}Concentration", 0.0))),
                    )
                )
    return inlets


def injected_concentration(params: dict[str, Any]) -> float:
    """The largest proppant fraction any inlet injects (the paper's slot: its inlet's)."""
    inlets = inlets_from_parameters(params)
    if not inlets:
        return float(params.get("inletConcentration", 0.0))
    return max(c for _, _, c in inlets)


def injects_proppant(params: dict[str, Any]) -> bool:
    inlets = inlets_from_parameters(params)
    if not inlets:
        return (
            float(params.get("inletConcentration", 0)) * float(params.get("inletVelocity", 0)) > 0
        )
    return any(q * c > 0 for _, q, c in inlets)
