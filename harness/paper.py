"""Zeng & Li (2020): the numbers the paper states, in one place, and the rows that set
ours beside them (the run report's paper table and `harness validate`)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .case.methods import METHODS
from .closures import Closures

#: The Reynolds numbers of the paper's cases I, II, III (Table 1, 1, 10, 100 cP).
REYNOLDS = (1000.0, 100.0, 10.0)
#: Hindered settling speed at C = 0.2, d = 0.6 mm (Section 3) [m/s] by Reynolds number.
SETTLING_SPEED = {1000.0: 0.0532, 100.0: 0.0118, 10.0: 0.00128}
#: The paper quotes them to 3 digits from an unstated solver: 3 %.
SETTLING_TOLERANCE = 0.03
#: The concentration of the quoted settling speeds.
SETTLING_CONCENTRATION = 0.2
#: Case II (Re 100) at 4 s: "the relative length of top and bottom slurry fronts ... is 0.5
#: and 0.4 m". Read as the top and the bottom front positions, or as the spread bottom - top
#: of each method (concentration 0.5 m, MP-PIC 0.4 m: the sentence follows "the gravity
#: convection is a bit severe[r]" for the concentration approach); both readings are shown.
CASE_II: dict[str, Any] = {
    "reynolds": 100.0,
    "time": 4.0,
    "top_front": 0.5,
    "bottom_front": 0.4,
    "front_spread": {"concentration": 0.5, "mppic": 0.4},
}


#: The paper's Table 1 slot, proppant and injection (SI); its cases differ only in muFluid.
TABLE_1: dict[str, float] = {
    "length": 1.0,
    "height": 0.25,
    "aperture": 0.005,
    "rhoFluid": 1000.0,
    "rhoParticle": 2500.0,
    "dParticle": 6e-4,
    "closePacking": 0.6,
    "inletVelocity": 0.2,
    "inletConcentration": 0.2,
}


def is_paper_case(params: dict[str, Any]) -> bool:
    """The paper's slot: Table 1's values, the inlet over the whole left wall (a case with
    ports writes <port>Start entries into caseParameters)."""
    try:
        same = all(np.isclose(float(params[k]), v, rtol=1e-9) for k, v in TABLE_1.items())
    except (KeyError, ValueError, TypeError):
        return False
    return same and not any(k.endswith("Start") and f"{k[:-5]}End" in params for k in params)


def reynolds_of(params: dict[str, Any]) -> float | None:
    try:
        return (
            float(params["rhoFluid"])
            * float(params["inletVelocity"])
            * float(params["aperture"])
            / float(params["muFluid"])
        )
    except (KeyError, ZeroDivisionError, ValueError, TypeError):
        return None


def settling_speed(params: dict[str, Any]) -> float:
    """Our hindered settling speed at the paper's concentration, for a case's parameters."""
    return Closures.from_dictionary(params).hindered_slip(SETTLING_CONCENTRATION)


def run_rows(
    params: dict[str, Any], labels: dict[str, str], table: pd.DataFrame
) -> list[dict[str, Any]]:
    """The paper's numbers beside ours for a run of one of the paper's cases; labels maps
    each report label to its method key. Empty for any other case."""
    re = reynolds_of(params)
    if re is None or not is_paper_case(params):
        return []
    rows: list[dict[str, Any]] = []
    for paper_re, speed in SETTLING_SPEED.items():
        if np.isclose(re, paper_re, rtol=1e-6):
            slip = settling_speed(params)
            rows.append(
                {
                    "quantity": f"hindered settling speed at C = 0.2 (Re {paper_re:g}; "
                    "the closure both methods use)",
                    "paper": f"{speed:g}",
                    "ours": {label: slip for label in labels},
                    "unit": "m/s",
                }
            )
    if not np.isclose(re, CASE_II["reynolds"], rtol=1e-6) or not len(table):
        return rows

    def at_end(label: str, key: str) -> float | None:
        sel = table[(table.label == label) & np.isclose(table.time, CASE_II["time"])]
        return float(sel[key].iloc[0]) if len(sel) else None

    for key, text in (
        ("top_front", "top slurry front at 4 s"),
        ("bottom_front", "bottom slurry front at 4 s"),
    ):
        rows.append(
            {
                "quantity": f"case II (Re 100): {text} (reading 1)",
                "paper": f"{CASE_II[key]:g}",
                "ours": {label: at_end(label, key) for label in labels},
                "unit": "m",
            }
        )
    spread: dict[str, float | None] = {}
    for label in labels:
        top, bottom = at_end(label, "top_front"), at_end(label, "bottom_front")
        spread[label] = None if top is None or bottom is None else bottom - top
    paper = ", ".join(f"{METHODS[m].label} {v:g}" for m, v in CASE_II["front_spread"].items())
    rows.append(
        {
            "quantity": "case II (Re 100): bottom front - top front at 4 s (reading 2)",
            "paper": paper,
            "ours": spread,
            "unit": "m",
        }
    )
    return rows
