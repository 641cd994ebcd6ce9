#!/usr/bin/env python3
"""Cost per time step of WENO5 (+ the bounded-flux limiter, with SSPRK43, the default, and
with SSP-RK3) against vanLeer with forward Euler and vanLeer with SSP-RK3 on the paper case,
and what WENO5 and the integrator change in its results at 4 s, measured in one run (not a
timed test).

    .venv/bin/python benchmarks/weno_cost.py [--re 1000] [--cells 100 25] [--end-time 4]
        [--repeat 3] [--json]

Per-step cost = the time loop's own profiler over its N steps (as in concentration_cost.py),
so start-up and mesh reading are left out; the variants run alternately --repeat times and
each variant's fastest run counts. The full runs (written every end-time/4) are measured
with harness.results.metrics.measure (bottom/top front at the slurry threshold, bank
height), and the end fields compared (L1).
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import concentration_cost

from harness.case.case import paper_case
from harness.case.render import render_case
from harness.results import metrics
from harness.results.fields import read_field, read_grid, time_names
from harness.run.runner import run_case
from harness.toolchain import Toolchain

VARIANTS = {
    "WENO5+SSPRK43+limiter": {"convectionScheme": "WENO5", "timeIntegration": "SSPRK43"},
    "WENO5+RK3+limiter": {"convectionScheme": "WENO5", "timeIntegration": "RK3"},
    "vanLeer+Euler": {"convectionScheme": "vanLeer", "timeIntegration": "Euler"},
    "vanLeer+RK3": {"convectionScheme": "vanLeer", "timeIntegration": "RK3"},
}
APP = "concentrationTransportFoam"


def per_step_cost(case_dir: Path, steps: int, dt: float, toolchain: Toolchain) -> float:
    """Seconds per step from the time loop's own profiler (concentration_cost.py)."""
    return concentration_cost.per_step_cost(APP, case_dir, steps, dt, toolchain)


KEYS = (
    "bottom_front",
    "top_front",
    "bank_height_max",
    "bank_height_mean",
    "bank_area",
    "inventory",
)


def fronts(case_dir: Path, close_packing: float, inlet: float) -> dict:
    """metrics.measure at every written time after 0 (the last one is the end time)."""
    grid = read_grid(case_dir)
    out = {}
    for t in time_names(case_dir)[1:]:
        c = read_field(case_dir, t, "C", grid)
        m = metrics.measure(c, grid, close_packing, metrics.slurry_threshold(inlet))
        out[t] = {k: m[k] for k in KEYS}
    return out


def field_difference(a: Path, b: Path) -> float:
    """L1 difference of the two C fields at the end, relative to the L1 norm of b's."""
    grid = read_grid(a)
    t = time_names(a)[-1]
    ca, cb = read_field(a, t, "C", grid), read_field(b, t, "C", grid)
    return float(abs(ca - cb).sum() / abs(cb).sum())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    concentration_cost.add_case_arguments(ap)
    args = ap.parse_args()

    toolchain = Toolchain.locate()
    report: dict = {"mesh": f"{args.cells[0]} x {args.cells[1]}", "reynolds": args.re}
    with tempfile.TemporaryDirectory(prefix="bench-weno-") as tmp:
        dirs = {}
        for name, settings in VARIANTS.items():
            case = paper_case(args.re)
            for key, value in {
                "cellsX": args.cells[0],
                "cellsY": args.cells[1],
                "endTime": args.end_time,
                "writeInterval": args.end_time / 4,
                **settings,
            }.items():
                case.set(key, value)
            dest = Path(tmp) / name.replace("+", "-")
            render_case(case, "concentration", dest, toolchain)
            result = run_case(dest, toolchain=toolchain)  # mesh, initial fields, full run
            if not result.ok:
                raise SystemExit(result.message)
            dirs[name] = dest
        p = case.parameters
        report["results"] = {
            name: fronts(dirs[name], p["closePacking"], p["inletConcentration"])
            for name in VARIANTS
        }
        report["l1_difference_WENO5_SSPRK43_vs_RK3_at_end"] = field_difference(
            dirs["WENO5+SSPRK43+limiter"], dirs["WENO5+RK3+limiter"]
        )
        report["l1_difference_WENO5_vs_vanLeer_Euler_at_end"] = field_difference(
            dirs["WENO5+RK3+limiter"], dirs["vanLeer+Euler"]
        )
        report["l1_difference_vanLeer_RK3_vs_Euler_at_end"] = field_difference(
            dirs["vanLeer+RK3"], dirs["vanLeer+Euler"]
        )

        dt = p["deltaT"]
        steps = round(args.end_time / dt)
        runs: dict[str, list[float]] = {name: [] for name in VARIANTS}
        for _ in range(max(1, args.repeat)):
            for name, case_dir in dirs.items():
                runs[name].append(per_step_cost(case_dir, steps, dt, toolchain))
    cost = {name: min(r) for name, r in runs.items()}
    report.update(
        {
            "steps": steps,
            "repeats": max(1, args.repeat),
            "s_per_step": cost,
            "ratio_WENO5_SSPRK43_to_RK3": cost["WENO5+SSPRK43+limiter"] / cost["WENO5+RK3+limiter"],
            "ratio_WENO5_to_vanLeer_Euler": cost["WENO5+RK3+limiter"] / cost["vanLeer+Euler"],
            "ratio_WENO5_to_vanLeer_RK3": cost["WENO5+RK3+limiter"] / cost["vanLeer+RK3"],
            "ratio_vanLeer_RK3_to_Euler": cost["vanLeer+RK3"] / cost["vanLeer+Euler"],
            "s_per_step_per_run": runs,
        }
    )
    if args.json:
        print(json.dumps(report, indent=2))
        return
    for name, c in cost.items():
        print(f"{name:20s} {c * 1e3:8.3f} ms/step")
    for key in (
        "ratio_WENO5_SSPRK43_to_RK3",
        "ratio_WENO5_to_vanLeer_Euler",
        "ratio_WENO5_to_vanLeer_RK3",
        "ratio_vanLeer_RK3_to_Euler",
    ):
        print(f"{key:30s} {report[key]:.3f}")
    for name, by_time in report["results"].items():
        for t, m in by_time.items():
            print(
                f"{name:20s} t={t} s: bottom front {m['bottom_front']:.4f} m, top front "
                f"{m['top_front']:.4f} m, bank height max {m['bank_height_max']:.4f} m, "
                f"mean {m['bank_height_mean']:.4f} m"
            )


if __name__ == "__main__":
    main()
