#!/usr/bin/env python3
"""Speed-up of each method on N MPI ranks against one, for the paper case and a finer mesh,
measured in one run (ratios, not timed tests), with the parcel-load imbalance and a cost
model per cell-step and parcel-step.

    .venv/bin/python benchmarks/parallel_speedup.py [--re 1000] [--end-time 2]
        [--meshes 100x25,200x50] [--np 2] [--methods concentration,mppic] [--repeat 1]
        [--json]

For every method and mesh the serial and the N-rank case are rendered from the same case
(numberOfSubdomains 1 and N; MP-PIC's decomposition is its interleaved slotStrips) and run
one after the other through their own Allrun. Times are the solver's own ExecutionTime at its
last step (decomposition and reconstruction left out; they are reported separately as the
Allrun overhead). Imbalance: the balance file's busiest rank over the mean per rank,
averaged over the steps that hold parcels.

The machine's ceiling: N copies of the serial case run at once, each on its own core. A
perfect N-rank run does 1/N of the work on every core at that shared pace, so its speed-up
is at most N T_alone / T_together (T_together the copies' mean); on a machine whose cores
share caches, memory bandwidth and a host, that is below N. Each row reports it and the
speed-up as a fraction of it (the parallel efficiency the code itself is responsible for).
The machine's speed drifts from run to run (a ceiling above N means the run alone was
slow): --repeat R runs the three kinds in turn R times and takes each one's median.

Cost model (README): serial seconds per cell-step (MP-PIC also per parcel-step) on the
largest mesh, and Amdahl's law through its measured speed-up for 16 and 64 ranks.
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from harness.case.case import paper_case
from harness.case.methods import METHODS
from harness.case.render import render_case
from harness.results.fields import read_balance
from harness.run.runner import run_case

#: ExecutionTime is rank 0's CPU time, to 0.01 s: Open MPI's ranks busy-wait, so it is
#: their wall time too; ClockTime is whole seconds only.
_EXEC = re.compile(r"ExecutionTime = ([0-9.eE+-]+) s")
_TIME = re.compile(r"^Time = ", re.M)


def _mesh(text: str) -> tuple[int, int]:
    try:
        nx, ny = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"a mesh is NXxNY, e.g. 100x25; got {text!r}") from None
    return nx, ny


def run_one(
    method: str,
    re_: float,
    mesh: tuple[int, int],
    end: float,
    ranks: int,
    root: Path,
    tag: str = "",
):
    case = paper_case(re_)
    for name, value in (
        ("cellsX", mesh[0]),
        ("cellsY", mesh[1]),
        ("endTime", end),
        ("writeInterval", end),
        ("numberOfSubdomains", ranks),
    ):
        case.set(name, value)
    case_dir = render_case(case, method, root / f"{method}-{mesh[0]}x{mesh[1]}-np{ranks}{tag}")
    result = run_case(case_dir, watchdog=600)
    if not result.ok:
        raise SystemExit(f"{case_dir}: {result.message}\n" + "\n".join(result.log_tail))
    log = (case_dir / f"log.{METHODS[method].solver}").read_text()
    clock = float(_EXEC.findall(log)[-1])
    balance = read_balance(case_dir)
    out = {
        "case_dir": str(case_dir),
        "ranks": ranks,
        "cells": mesh[0] * mesh[1],
        "steps": len(_TIME.findall(log)),
        "solver_s": clock,
        "allrun_s": result.elapsed,
    }
    columns = METHODS[method].balance
    if columns.parcels:
        held = balance[balance[columns.parcels] > 0]
        out["mean_parcels"] = float(balance[columns.parcels].mean())
        out["final_parcels"] = int(balance[columns.parcels].iloc[-1])
        if ranks > 1 and not held.empty:
            ratio = held[columns.rank_parcels] * ranks / held[columns.parcels]
            out["imbalance_mean"] = float(ratio.mean())
            out["imbalance_max"] = float(ratio.max())
    return out


def serial_copies_at_once(
    method: str, re_: float, mesh: tuple[int, int], end: float, copies: int, root: Path, tag: str
) -> list[float]:
    """Solver times of the serial case run `copies` times at once."""
    with ThreadPoolExecutor(max_workers=copies) as pool:
        runs = pool.map(
            lambda k: run_one(method, re_, mesh, end, 1, root, tag=f"{tag}-copy{k}"),
            range(copies),
        )
        return [r["solver_s"] for r in runs]


def measure_mesh(
    method: str, mesh: tuple[int, int], args: argparse.Namespace, root: Path
) -> tuple[dict, dict, dict]:
    """The serial run, the N-rank run and N serial copies at once, in turn --repeat times
    (the machine's speed drifts between runs): each time is the median of its repeats, the
    single runs' times are kept beside it."""
    serial_runs, parallel_runs, together_runs = [], [], []
    for k in range(args.repeat):
        tag = f"-r{k}" if args.repeat > 1 else ""
        serial_runs.append(run_one(method, args.re, mesh, args.end_time, 1, root, tag))
        parallel_runs.append(run_one(method, args.re, mesh, args.end_time, args.np, root, tag))
        together_runs.append(
            serial_copies_at_once(method, args.re, mesh, args.end_time, args.np, root, tag)
        )

    def median_of(runs: list[dict]) -> dict:
        out = dict(runs[0])
        for key in ("solver_s", "allrun_s"):
            out[f"{key}_runs"] = [r[key] for r in runs]
            out[key] = statistics.median(out[f"{key}_runs"])
        return out

    means = [sum(t) / len(t) for t in together_runs]
    mid = means.index(statistics.median_low(means))
    together = {"copies": args.np, "solver_s": together_runs[mid], "solver_s_runs": together_runs}
    return median_of(serial_runs), median_of(parallel_runs), together


def ceiling_of(alone_s: float, together_s: list[float]) -> float:
    """Speed-up bound on len(together_s) cores: N T_alone / mean(T_together)."""
    return len(together_s) * alone_s / (sum(together_s) / len(together_s))


def cost_model(method: str, rows: list[dict], ranks: int) -> dict:
    """Serial seconds per cell-step (and for MP-PIC per parcel-step, all of its step counted
    per parcel: the way its cost is quoted), and Amdahl's law through the measured N-rank
    speed-up: the serial fraction f = (N/S - 1)/(N - 1) of the largest mesh, and what it
    predicts for 16 and 64 ranks, S = 1/(f + (1 - f)/N)."""
    serial = rows[-1]["serial"]
    per_step = serial["solver_s"] / serial["steps"]
    model: dict = {"s_per_cell_step": per_step / serial["cells"]}
    if serial.get("mean_parcels"):
        model["s_per_parcel_step"] = per_step / serial["mean_parcels"]
    speedup = rows[-1]["speedup"]
    f = min(max((ranks / speedup - 1) / (ranks - 1), 0.0), 1.0)
    model["serial_fraction"] = f
    model["predicted_speedup"] = {n: 1 / (f + (1 - f) / n) for n in (16, 64)}
    return model


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--re", type=float, default=1000.0)
    ap.add_argument("--end-time", type=float, default=2.0)
    ap.add_argument("--meshes", default="100x25,200x50")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--methods", default="concentration,mppic")
    ap.add_argument(
        "--repeat", type=int, default=1, help="runs of each kind, in turn; medians count"
    )
    ap.add_argument("--keep", type=Path, help="keep the cases in this folder")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    meshes = [_mesh(m) for m in args.meshes.split(",") if m]
    methods = [m for m in args.methods.split(",") if m]
    for m in methods:
        if m not in METHODS:
            ap.error(f"--methods: {m!r} is not one of {', '.join(METHODS)}")
    if args.np < 2:
        ap.error("--np must be at least 2 (the speed-up is against one rank)")
    if args.repeat < 1:
        ap.error(f"--repeat must be at least 1, got {args.repeat}")
    with tempfile.TemporaryDirectory() as tmp:
        root = args.keep or Path(tmp)
        report: dict = {"re": args.re, "end_time": args.end_time, "np": args.np, "methods": {}}
        for method in methods:
            rows = []
            for mesh in meshes:
                serial, parallel, together = measure_mesh(method, mesh, args, root)
                ceiling = ceiling_of(serial["solver_s"], together["solver_s"])
                speedup = serial["solver_s"] / parallel["solver_s"]
                rows.append(
                    {
                        "mesh": f"{mesh[0]}x{mesh[1]}",
                        "serial": serial,
                        "parallel": parallel,
                        "speedup": speedup,
                        "speedup_allrun": serial["allrun_s"] / parallel["allrun_s"],
                        "serial_copies_at_once": together,
                        "machine_ceiling": ceiling,
                        "fraction_of_ceiling": speedup / ceiling,
                    }
                )
            report["methods"][method] = {
                "rows": rows,
                "cost_model": cost_model(method, rows, args.np),
            }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    for method, data in report["methods"].items():
        for r in data["rows"]:
            imb = r["parallel"].get("imbalance_mean")
            extra = f", parcel imbalance {imb:.2f}" if imb is not None else ""
            print(
                f"{method} {r['mesh']}: serial {r['serial']['solver_s']:.1f} s, {args.np} ranks "
                f"{r['parallel']['solver_s']:.1f} s, speed-up {r['speedup']:.2f}{extra}; "
                f"{args.np} serial copies at once: ceiling {r['machine_ceiling']:.2f}, "
                f"speed-up {r['fraction_of_ceiling']:.0%} of it"
            )
        print(f"  cost model: {data['cost_model']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
