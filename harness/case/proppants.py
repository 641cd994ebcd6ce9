"""Proppant classes: several sizes and densities of proppant in one case.

A case without classes carries one proppant, the registry's dParticle and rhoParticle (the
paper's cases). A case with classes lists two or more, each with its diameter, its
density and its share of the proppant volume; the share applies to the slurry every inlet
injects and to the initial suspension (initialConcentration and the regions give the
total, each class its share of it). In caseParameters a class is a sub-dictionary of
`proppantClasses` (its dParticle and rhoParticle, checked by the solvers against the
registry's ranges) that takes its values from the macros `<name>Diameter`,
`<name>Density` and `<name>Fraction`, which the fields' conditions and MP-PIC's injections
read too, so that an edit there carries through a rerun.

The fields of a class (unit, range, meaning) are declared once, in CLASS_FIELDS: the
diameter and the density take the registry's dParticle and rhoParticle ranges.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

from ..errors import HarnessError
from .parameters import PARAMETERS, Spec

#: A class name is a field-name suffix (C.<name>) and a macro prefix (<name>Fraction).
CLASS_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]{0,31}")
MAX_CLASSES = 8
#: caseParameters' macros of a class: <name>Diameter, <name>Density, <name>Fraction.
MACRO_SUFFIXES = ("Diameter", "Density", "Fraction")
#: The total may differ from 1 by this much (fractions written with 12 digits).
FRACTION_SUM_TOLERANCE = 1e-9


def _like(name: str, field: str, meaning: str) -> Spec:
    spec = PARAMETERS[name]
    return Spec(field, spec.default, spec.unit, meaning, "proppants", spec.low, spec.high)


#: The fields of a proppant class in a case file, each declared once.
CLASS_FIELDS: dict[str, Spec] = {
    s.name: s
    for s in (
        _like("dParticle", "diameter", "particle diameter of the class"),
        _like("rhoParticle", "density", "particle density of the class"),
        Spec(
            "fraction",
            0.0,
            "",
            "share of the proppant volume the class makes (the shares sum to 1)",
            "proppants",
            0.0,
            1.0,
        ),
    )
}
CLASS_KEYS = ("name", *CLASS_FIELDS)


@dataclass(frozen=True)
class ProppantClass:
    name: str
    diameter: float  # m
    density: float  # kg/m^3
    fraction: float  # of the proppant volume

    @property
    def field(self) -> str:
        """Its concentration field in the concentration method's case."""
        return f"C.{self.name}"


def parse_class(data: Any, where: str) -> ProppantClass:
    """One [[proppants]] table of a case file; errors name the field and its range."""
    if not isinstance(data, dict):
        raise HarnessError(f"{where}: a proppant class must be a [[proppants]] table")
    unknown = set(data) - set(CLASS_KEYS)
    if unknown:
        raise HarnessError(f"{where}: unknown keys {sorted(unknown)}; allowed: {list(CLASS_KEYS)}")
    missing = [k for k in CLASS_KEYS if k not in data]
    if missing:
        raise HarnessError(f"{where}: needs {', '.join(missing)}")
    name = data["name"]
    if not isinstance(name, str) or not CLASS_NAME.fullmatch(name):
        raise HarnessError(
            f"{where}: name = {name!r} must be a letter then letters or digits (at most 32)"
        )
    values = {}
    for key, spec in CLASS_FIELDS.items():
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise HarnessError(f"{where}: {key} = {value!r} must be a number ({spec.unit or '-'})")
        value = float(value)
        low, high = float(spec.low or 0.0), float(spec.high or math.inf)
        if not math.isfinite(value) or not low <= value <= high:
            unit = f" {spec.unit}" if spec.unit else ""
            raise HarnessError(
                f"{where}: {key} = {value!r} is outside [{low:g}, {high:g}]{unit} ({spec.doc})"
            )
        values[key] = value
    return ProppantClass(name=name, **values)


def parse_class_concentrations(
    text: str, where: str = "--classes"
) -> tuple[list[ProppantClass], float]:
    """`d1:rho1:c1,d2:rho2:c2` (diameter m, density kg/m^3, concentration): classes named
    p1, p2, ... whose fractions are their shares of the total concentration, and that
    total."""
    entries = [e.strip() for e in text.split(",") if e.strip()]
    if len(entries) < 2:
        raise HarnessError(f"{where}: give two or more classes as d:rho:c,d:rho:c (got {text!r})")
    rows = []
    for k, entry in enumerate(entries):
        parts = entry.split(":")
        if len(parts) != 3:
            raise HarnessError(
                f"{where}: class {k + 1} {entry!r} must be diameter:density:concentration "
                "(m, kg/m^3, volume fraction)"
            )
        try:
            d, rho, c = (float(x) for x in parts)
        except ValueError:
            raise HarnessError(
                f"{where}: class {k + 1} {entry!r} has a value that is not a number"
            ) from None
        close = float(PARAMETERS["closePacking"].default)
        if not (math.isfinite(c) and 0.0 < c < close):
            raise HarnessError(
                f"{where}: class {k + 1} concentration = {c!r} is outside (0, {close:g}) "
                "(particle volume fraction)"
            )
        rows.append((d, rho, c))
    total = sum(c for _, _, c in rows)
    classes = [
        parse_class(
            {"name": f"p{k + 1}", "diameter": d, "density": rho, "fraction": c / total},
            f"{where}: class {k + 1}",
        )
        for k, (d, rho, c) in enumerate(rows)
    ]
    return classes, total


def check_classes(classes: list[ProppantClass], where: str = "proppants") -> None:
    """Two or more classes, distinct names, shares that sum to 1."""
    if not classes:
        return
    if len(classes) < 2:
        raise HarnessError(
            f"{where}: one class is the default proppant; set dParticle and rhoParticle "
            "instead, or list two or more [[proppants]]"
        )
    if len(classes) > MAX_CLASSES:
        raise HarnessError(f"{where}: {len(classes)} classes; at most {MAX_CLASSES}")
    names = [c.name for c in classes]
    if len(set(names)) != len(names):
        raise HarnessError(f"{where}: class names must differ: {names}")
    for name in names:
        for macro in (f"{name}{suffix}" for suffix in MACRO_SUFFIXES):
            if macro in PARAMETERS:
                raise HarnessError(
                    f"{where}: class name {name!r} would make the macro {macro}, a "
                    "parameter's name; choose another"
                )
    kinds = [(c.diameter, c.density) for c in classes]
    if len(set(kinds)) != len(kinds):
        raise HarnessError(
            f"{where}: two classes have the same diameter and density; they are one "
            "proppant (MP-PIC tells its classes apart by their grains)"
        )
    total = sum(c.fraction for c in classes)
    if abs(total - 1.0) > FRACTION_SUM_TOLERANCE:
        raise HarnessError(
            f"{where}: the fractions sum to {total:.12g}; they are shares of the proppant "
            "volume and must sum to 1"
        )


def mixture_properties(classes: list[ProppantClass]) -> dict[str, float]:
    """What the single-proppant parameters become with classes: rhoParticle the mean
    density of the proppant volume (the slurry's density and the inventory's mass),
    dParticle the largest diameter (the fit in the aperture and the time-step check)."""
    return {
        "rhoParticle": sum(c.fraction * c.density for c in classes),
        "dParticle": max(c.diameter for c in classes),
    }


def check_port_shares(classes: list[ProppantClass], ports: list[Any]) -> None:
    """An inlet's own shares ([ports.proppants]) name every class and sum to 1."""
    names = sorted(c.name for c in classes)
    for port in ports:
        if port.proppants is None:
            continue
        if not classes:
            raise HarnessError(
                f"port {port.name}: proppants needs proppant classes ([[proppants]])"
            )
        check_shares(f"port {port.name}", port.proppants, names)


def check_shares(where: str, shares: dict[str, float], names: list[str]) -> None:
    """A mix (a stage's or a port's [..proppants]): one share per class, summing to 1."""
    if sorted(shares) != sorted(names):
        raise HarnessError(
            f"{where}: proppants must give the share of every proppant class "
            f"({', '.join(names) or 'the case has none: [[proppants]]'}); it gives "
            f"{', '.join(shares)}"
        )
    total = sum(shares.values())
    if abs(total - 1.0) > FRACTION_SUM_TOLERANCE:
        raise HarnessError(
            f"{where}: the proppants' shares sum to {total:.12g}; they must sum to 1"
        )
