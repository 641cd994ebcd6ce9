#!/usr/bin/env python3
"""Serial cost per parcel-step of fracturePICFoam with all of its physics, stage by stage, on
the laboratory case, measured in one run (not a timed test).

    .venv/bin/python benchmarks/parcel_cost.py [--case chun2020-slot] [--end-time 6]
        [--parcels-per-cell 40] [--cells NX NY] [--set NAME=VALUE ...] [--json]

The case (default: the Chun et al. 2020 slot, three ports, 0.45 mm sand) runs serially
through its own Allrun with OpenFOAM's profiling on. The solver's sections (cloud, projection,
particleFraction, fluid, balance, and its whole time loop) are divided by the parcel-steps,
the sum over the steps of the parcels in the slot (the balance file's nParcels), so each
figure is seconds per parcel per step; the mean and largest parcel counts say what the
figure is for. With --parcels-per-cell 40 the slot holds over 100,000 parcels after 5 s.
--set changes any other case parameter, e.g. cloudMaxCourant=1 (one tracking sub-step a
step instead of four: the README's "Tracking sub-steps" says what that changes).
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import concentration_cost

from harness.case.case import load_case, parse_assignment
from harness.case.render import render_case
from harness.errors import HarnessError
from harness.results.fields import read_balance
from harness.run.runner import run_case

STAGES = ("cloud", "projection", "particleFraction", "fluid", "balance")


def cost(case_dir: Path) -> dict:
    """Seconds per parcel-step of the time loop and of each stage, from a finished run."""
    balance = read_balance(case_dir)
    parcel_steps = float(balance["nParcels"].sum())
    if parcel_steps <= 0:
        raise SystemExit(f"{case_dir}: no parcels in the slot")
    found = {s["description"]: s["totalTime"] for s in concentration_cost.read_profiling(case_dir)}
    loop = [v for k, v in found.items() if k.startswith("time.run()")]
    if not loop:
        raise SystemExit(f"{case_dir}: the time loop's profiling is missing")
    stages = {s: found.get(f"fracturePIC::{s}", 0.0) / parcel_steps for s in STAGES}
    return {
        "steps": len(balance),
        "mean_parcels": float(balance["nParcels"].mean()),
        "max_parcels": int(balance["nParcels"].max()),
        "parcel_steps": parcel_steps,
        "loop_s": loop[0],
        "s_per_parcel_step": loop[0] / parcel_steps,
        "stage_s_per_parcel_step": stages,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="chun2020-slot", help="case file or a name under cases/")
    ap.add_argument("--end-time", type=float, default=6.0)
    ap.add_argument("--parcels-per-cell", type=float, default=40.0)
    ap.add_argument("--cells", type=int, nargs=2, metavar=("NX", "NY"))
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="any other case parameter (repeatable), e.g. cloudMaxCourant=1",
    )
    ap.add_argument("--keep", type=Path, help="keep the case in this folder")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    try:
        case = load_case(args.case)
        case.set("endTime", args.end_time)
        case.set("writeInterval", args.end_time)
        case.set("parcelsPerCell", args.parcels_per_cell)
        if args.cells:
            case.set("cellsX", args.cells[0])
            case.set("cellsY", args.cells[1])
        for item in args.set:
            case.set(*parse_assignment(item))
        case.validate(("mppic",))
    except HarnessError as exc:
        ap.error(str(exc))
    with tempfile.TemporaryDirectory() as tmp:
        case_dir = render_case(case, "mppic", (args.keep or Path(tmp)) / "mppic")
        control = case_dir / "system" / "controlDict"
        control.write_text(control.read_text() + concentration_cost.PROFILING)
        result = run_case(case_dir, watchdog=900)
        if not result.ok:
            raise SystemExit(f"{case_dir}: {result.message}\n" + "\n".join(result.log_tail))
        report = {"case": args.case, "end_time": args.end_time, **cost(case_dir)}
        report["parcels_per_cell"] = args.parcels_per_cell
        report["set"] = dict(parse_assignment(item) for item in args.set)
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(
            f"{report['case']}: {report['steps']} steps, parcels mean {report['mean_parcels']:.0f}"
            f" max {report['max_parcels']}: {report['s_per_parcel_step'] * 1e6:.2f} us per"
            " parcel-step"
        )
        for stage, value in report["stage_s_per_parcel_step"].items():
            print(f"  {stage:18s} {value * 1e6:7.3f} us")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
