"""Injection schedules: stages that change the inlets' flow and concentration in time.

A stage starts at `start` [s] and sets, for every inlet port, its slurry flow as `rate`
times the port's own flow (0: shut-in) and its proppant fraction `concentration`; a
`[stages.ports.<name>]` table sets one port's `flow` [m^3/s] or `concentration` instead.
What a stage leaves out carries over from the stage before (before the first stage, and
in a case without stages, each port's own values hold). A `ramp` stage goes linearly from
the previous stage's values at its start to its own at its end; every other change is a
step. Pad -> slurry -> ramp -> shut-in:

    [[stages]]             [[stages]]              [[stages]]           [[stages]]
    name = "pad"           name = "slurry"         name = "ramp"        name = "shut-in"
    start = 0              start = 5               start = 15           start = 25
    concentration = 0      concentration = 0.05    concentration = 0.1  rate = 0
                                                   ramp = true

Each port's flow and concentration become OpenFOAM Function1 tables in caseParameters
(`<port>Flow`, `<port>Concentration`), which the boundary conditions of both methods and
MP-PIC's portInjection read, so an edit there changes all of them together.

With proppant classes a stage may set each class's share of the proppant every inlet
injects, `[stages.proppants]` (`mesh100 = 1.0`, `mesh4070 = 0.0`: every class, shares
summing to 1), which carries over and ramps like the rest; each class's share becomes a
table `<class>Share` in caseParameters, by which its inflow scales the port's proppant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import HarnessError
from .parameters import Spec
from .ports import PORT_FIELDS, Case, Port, port_concentration, port_flow
from .proppants import CLASS_FIELDS, check_shares

#: The numbers of a stage, each declared once.
STAGE_FIELDS: dict[str, Spec] = {
    s.name: s
    for s in (
        Spec("start", 0.0, "s", "when the stage begins", "stages", 0.0, 1e7),
        Spec(
            "rate",
            1.0,
            "",
            "every inlet's flow as a multiple of its own flow (0: shut-in)",
            "stages",
            0.0,
            1e3,
        ),
        Spec(
            "concentration",
            0.0,
            "",
            "every inlet's proppant volume fraction",
            "stages",
            0.0,
            0.74,
        ),
    )
}
STAGE_KEYS = ("name", "ramp", "ports", "proppants", *STAGE_FIELDS)
#: A port's own entries in a stage (its flow in m^3/s, its concentration).
STAGE_PORT_KEYS = ("flow", "concentration")
#: A step at time t is written as two table points, t (1 - STEP) and t: OpenFOAM's
#: tables interpolate linearly and want increasing times.
STEP = 1e-9


@dataclass(frozen=True)
class Stage:
    start: float
    name: str = ""
    rate: float | None = None
    concentration: float | None = None
    ramp: bool = False
    #: port name -> {"flow": m^3/s, "concentration": fraction}
    ports: dict[str, dict[str, float]] = field(default_factory=dict)
    #: proppant class name -> its share of every inlet's proppant from this stage on
    #: (a case with [[proppants]]; empty: the shares carry over)
    proppants: dict[str, float] = field(default_factory=dict)


def _number(value: Any, spec: Spec, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise HarnessError(f"{where}: {spec.name} = {value!r} must be a number")
    if not (math.isfinite(value) and spec.low <= value <= spec.high):  # type: ignore[operator]
        raise HarnessError(
            f"{where}: {spec.name} = {value!r} is outside the allowed range "
            f"{spec.describe_range()} ({spec.doc})"
        )
    return float(value)


def parse_stage(data: Any, where: str) -> Stage:
    if not isinstance(data, dict):
        raise HarnessError(f"{where} must be a [[stages]] table")
    unknown = sorted(set(data) - set(STAGE_KEYS))
    if unknown:
        raise HarnessError(f"{where}: unknown keys {unknown}; allowed: {list(STAGE_KEYS)}")
    if "start" not in data:
        raise HarnessError(f"{where}: 'start' [s] is missing")
    name = data.get("name", "")
    if not isinstance(name, str) or any(not (ch.isalnum() or ch in " -_") for ch in name):
        raise HarnessError(f"{where}: name = {name!r} may hold letters, digits, spaces, - and _")
    ramp = data.get("ramp", False)
    if not isinstance(ramp, bool):
        raise HarnessError(f"{where}: ramp = {ramp!r} must be true or false")
    values = {
        key: _number(data[key], spec, where) for key, spec in STAGE_FIELDS.items() if key in data
    }
    ports: dict[str, dict[str, float]] = {}
    for port, entries in (data.get("ports") or {}).items():
        if not isinstance(entries, dict) or set(entries) - set(STAGE_PORT_KEYS) or not entries:
            raise HarnessError(
                f"{where}: ports.{port} must be a table of {' and/or '.join(STAGE_PORT_KEYS)}"
            )
        ports[port] = {
            key: _number(value, PORT_FIELDS[key], f"{where} ports.{port}")
            for key, value in entries.items()
        }
    shares = data.get("proppants") or {}
    if not isinstance(shares, dict):
        raise HarnessError(
            f"{where}: proppants must be a table of class name = share of the proppant"
        )
    proppants = {
        str(k): _number(v, CLASS_FIELDS["fraction"], f"{where} proppants.{k}")
        for k, v in shares.items()
    }
    return Stage(name=name, ramp=ramp, ports=ports, proppants=proppants, **values)


def check_stages(case: Case) -> None:
    """Stages in time order inside the run, naming inlet ports, at concentrations below
    the packing band."""
    stages = case.stages
    if not stages:
        return
    if not case.ports:
        raise HarnessError(
            "a schedule ([[stages]]) needs [[ports]]: for the paper's slot, an inlet port "
            "over the whole left wall (wall = 'left', start = 0, end = height) and an outlet "
            "over the whole right wall"
        )
    end = case.value("endTime")
    inlets = {p.name for p in case.ports if p.inlet}
    limit = case.value("closePacking") - case.value("packingCutoffWidth")
    for k, stage in enumerate(stages):
        where = f"stage {k + 1}" + (f" '{stage.name}'" if stage.name else "")
        if k and stage.start <= stages[k - 1].start:
            raise HarnessError(
                f"{where}: start = {stage.start:g} s must be after the stage before "
                f"({stages[k - 1].start:g} s)"
            )
        if stage.start >= end and not case.end_time_cuts_schedule:
            raise HarnessError(
                f"{where}: start = {stage.start:g} s is not before endTime = {end:g} s "
                "(to run only the stages before it, give --end-time)"
            )
        if k == 0 and stage.ramp:
            raise HarnessError(f"{where}: the first stage cannot ramp (there is nothing before)")
        for name, entries in stage.ports.items():
            if name not in inlets:
                raise HarnessError(
                    f"{where}: ports.{name} is not an inlet port; inlets: "
                    f"{', '.join(sorted(inlets))}"
                )
            c = entries.get("concentration")
            if c is not None and not c < limit:
                raise HarnessError(
                    f"{where}: ports.{name} concentration = {c!r} must be below closePacking "
                    f"- packingCutoffWidth = {limit:g}"
                )
        if stage.proppants:
            classes = [c.name for c in getattr(case, "proppants", [])]
            check_shares(where, stage.proppants, classes)
        if stage.concentration is not None and not stage.concentration < limit:
            raise HarnessError(
                f"{where}: concentration = {stage.concentration!r} must be below closePacking "
                f"- packingCutoffWidth = {limit:g}"
            )


def port_series(case: Case, port: Port) -> tuple[list[float], list[float], list[float]] | None:
    """The port's schedule as piecewise-linear points (times, flows, concentrations);
    None when its flow and concentration never change."""
    q0, c0 = port_flow(case, port), port_concentration(case, port)
    if not case.stages:
        return None
    end = case.value("endTime")
    points = [(0.0, q0, c0)]
    q, c = q0, c0
    last = len(case.stages) - 1
    for k, stage in enumerate(case.stages):
        own = stage.ports.get(port.name, {})
        new_q = own.get("flow", q0 * stage.rate if stage.rate is not None else q)
        new_c = own.get(
            "concentration", stage.concentration if stage.concentration is not None else c
        )
        if stage.ramp:
            # from the values held at its start; it ends where the next stage's first
            # point (or the end time) is
            points.append((stage.start, q, c))
            if k == last:
                points.append((end, new_q, new_c))
        else:
            if stage.start > 0:
                points.append((stage.start * (1 - STEP), q, c))
            points.append((stage.start, new_q, new_c))
        q, c = new_q, new_c
    points.append((2 * max(end, points[-1][0]), q, c))  # held to the end (and past it)
    # a stage at t = 0 replaces the port's own values there
    kept = [p for i, p in enumerate(points) if i + 1 == len(points) or points[i + 1][0] > p[0]]
    times, flows, concs = (list(v) for v in zip(*kept, strict=True))
    return times, flows, concs


def share_series(case: Case, name: str) -> tuple[list[float], list[float]] | None:
    """A proppant class's share of the injected proppant as piecewise-linear points
    (times, shares); None when no stage sets the shares. Before the first stage that sets
    them, the class's own fraction; a ramp stage goes linearly to its shares."""
    stages = [s for s in case.stages if s.proppants]
    if not stages:
        return None
    own = next(c.fraction for c in case.proppants if c.name == name)  # type: ignore[attr-defined]
    end = case.value("endTime")
    points = [(0.0, own)]
    share = own
    for stage in case.stages:
        if not stage.proppants:
            continue
        new = stage.proppants[name]
        if stage.ramp:
            points.append((stage.start, share))
            points.append((_next_start(case, stage, end), new))
        else:
            if stage.start > 0:
                points.append((stage.start * (1 - STEP), share))
            points.append((stage.start, new))
        share = new
    points.append((2 * max(end, points[-1][0]), share))
    kept = [p for i, p in enumerate(points) if i + 1 == len(points) or points[i + 1][0] > p[0]]
    times, shares = (list(v) for v in zip(*kept, strict=True))
    return times, shares


def _next_start(case: Case, stage: Stage, end: float) -> float:
    """Where a ramp stage ends: the next stage's start, or the end time."""
    later = [s.start for s in case.stages if s.start > stage.start]
    return min(later) if later else end


def table_text(times: list[float], values: list[float]) -> str:
    """An OpenFOAM Function1 table."""
    points = " ".join(f"({t:.12g} {v:.12g})" for t, v in zip(times, values, strict=True))
    return f"table ({points})"


def injected_volume(case: Case, port: Port, t: float) -> float:
    """Proppant volume [m^3] the port's schedule injects over [0, t]: the integral of
    flow x concentration (Simpson on each linear piece: exact for their product)."""
    series = port_series(case, port)
    if series is None:
        return port_flow(case, port) * port_concentration(case, port) * t
    times, flows, concs = series
    total = 0.0
    for i in range(len(times) - 1):
        a, b = times[i], min(times[i + 1], t)
        if b <= a:
            break

        def at(x: float, i: int = i) -> float:
            w = (x - times[i]) / (times[i + 1] - times[i])
            return (flows[i] + w * (flows[i + 1] - flows[i])) * (
                concs[i] + w * (concs[i + 1] - concs[i])
            )

        total += (b - a) / 6 * (at(a) + 4 * at((a + b) / 2) + at(b))
    return total


def flow_at(case: Case, port: Port, t: float) -> float:
    """The port's slurry flow at time t [m^3/s] (its schedule's piecewise-linear value)."""
    series = port_series(case, port)
    if series is None:
        return port_flow(case, port)
    times, flows, _ = series  # increasing times
    return float(np.interp(t, times, flows))


def peak_flow(case: Case, port: Port) -> float:
    """The largest flow the port's schedule reaches [m^3/s]."""
    series = port_series(case, port)
    return max(series[1]) if series else port_flow(case, port)
