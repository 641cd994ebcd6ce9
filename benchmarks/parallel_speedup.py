#!/usr/bin/env python3
"""Speed-up of each method on N MPI ranks against one, for the paper case and a finer mesh,
measured in one run (ratios, not timed tests), with the parcel-load imbalance and a cost
model per cell-step and parcel-step.

    .venv/bin/python benchmarks/parallel_speedup.py [--re 1000] [--end-time 2]
        [--meshes 100x25,200x50] [--np 2] [--methods concentration,mppic] [--repeat 1]
        [--stock-fluid] [--json]

For every method and mesh the serial and the N-rank case are rendered from the same case
(numberOfSubdomains 1 and N; MP-PIC's decomposition is its interleaved slotStrips) and run
one after the other through their own Allrun. Times are the solver's own ExecutionTime at its
last step (decomposition and reconstruction left out; they are reported separately as the
Allrun overhead). Imbalance: as in the run summary (harness.results.casedata), the balance
file's busiest rank over the mean per rank, averaged over the steps that hold parcels and
weighted by their parcels.

The machine's ceiling: N copies of the serial case run at once, each on its own core. A
perfect N-rank run does 1/N of the work on every core at that shared pace, so its speed-up
is at most N T_alone / T_together (T_together the copies' mean); on a machine whose cores
share caches, memory bandwidth and a host, that is below N. Each row reports it and the
speed-up as a fraction of it (the parallel efficiency the code itself is responsible for).
The machine's speed drifts from run to run (a ceiling above N means the run alone was
slow): --repeat R runs the three kinds in turn R times and takes each one's median.

Reference (--stock-fluid): OpenFOAM's own icoFoam on each MP-PIC mesh, with MP-PIC's own
pressure and velocity solvers (system/fvSolution's solvers and nCorrectors), time step and
number of steps, serial and on N ranks of one strip each (simple (N 1 1)): what this machine
and OpenFOAM's linear solvers give a fluid step of that size, the bound MP-PIC's fluid stage
is measured against.

Cost model (README): serial seconds per cell-step (MP-PIC also per parcel-step) on the
largest mesh, and Amdahl's law through its measured speed-up for 16 and 64 ranks.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import statistics
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from concentration_cost import HEADER
from foamlib import FoamFile

from harness.case.case import paper_case
from harness.case.methods import METHODS
from harness.case.render import render_case
from harness.results.casedata import load
from harness.run.runner import run_case
from harness.toolchain import Toolchain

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
        data = load(case_dir)  # its balance and its imbalance, as the run summary's
        parcels = data.balance[columns.parcels]
        out["mean_parcels"] = float(parcels.mean())
        out["final_parcels"] = int(parcels.iloc[-1])
        imbalance = data.parcel_imbalance
        if imbalance is not None:
            for key in ("mean", "weighted", "max"):
                out[f"imbalance_{key}"] = imbalance[key]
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


_STOCK_FILES = {
    "0/U": (
        "volVectorField",
        """#include "<constant>/caseParameters"
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet { type fixedValue; value uniform ($inletVelocity 0 0); }
    outlet { type zeroGradient; }
    "(top|bottom)" { type noSlip; }
    frontAndBack { type empty; }
}
""",
    ),
    "0/p": (
        "volScalarField",
        """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    outlet { type fixedValue; value uniform 0; }
    "(inlet|top|bottom)" { type zeroGradient; }
    frontAndBack { type empty; }
}
""",
    ),
    "constant/transportProperties": ("dictionary", "nu [0 2 -1 0 0 0 0] 1e-4;\n"),
    "system/fvSchemes": (
        "dictionary",
        """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U); }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
    ),
}


def stock_fluid_case(mppic_case: Path, dest: Path, ranks: int, toolchain: Toolchain) -> Path:
    """icoFoam on the MP-PIC case's mesh with its solvers, time step and end time."""
    for sub in ("0", "constant", "system"):
        (dest / sub).mkdir(parents=True)
    shutil.copy(mppic_case / "constant" / "caseParameters", dest / "constant")
    shutil.copy(mppic_case / "system" / "blockMeshDict", dest / "system")
    for rel, (cls, body) in _STOCK_FILES.items():
        (dest / rel).write_text(HEADER.format(cls=cls, obj=Path(rel).name) + body)
    # its fvSolution as OpenFOAM reads it (#include, #eval and $ expanded), for foamlib
    expanded = toolchain.run(["foamDictionary", "-expand", "system/fvSolution"], cwd=mppic_case)
    if expanded.returncode != 0:
        raise SystemExit(f"foamDictionary failed in {mppic_case}:\n{expanded.stdout[-2000:]}")
    (dest / "fvSolution.mppic").write_text(expanded.stdout)
    ours = FoamFile(dest / "fvSolution.mppic")
    solvers = ours["solvers"]
    n_correctors = int(ours["PIMPLE"]["nCorrectors"])
    lines = []
    for name in ("p", "pFinal", "U"):
        key = next(
            k for k in solvers if k == name or (name == "U" and "U" in k.strip('"').split("|"))
        )
        entries = " ".join(f"{k} {v};" for k, v in solvers[key].items())
        lines.append(f"    {name} {{ {entries} }}")
    (dest / "system" / "fvSolution").write_text(
        HEADER.format(cls="dictionary", obj="fvSolution")
        + "solvers\n{\n"
        + "\n".join(lines)
        + f"\n}}\nPISO {{ nCorrectors {n_correctors}; nNonOrthogonalCorrectors 0; }}\n"
    )
    (dest / "system" / "controlDict").write_text(
        HEADER.format(cls="dictionary", obj="controlDict")
        + """#include "<constant>/caseParameters"
application icoFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $endTime; deltaT $deltaT; writeControl timeStep; writeInterval 1000000;
writeFormat binary; runTimeModifiable false;
"""
    )
    (dest / "system" / "decomposeParDict").write_text(
        HEADER.format(cls="dictionary", obj="decomposeParDict")
        + f"numberOfSubdomains {ranks}; method simple; coeffs {{ n ({ranks} 1 1); }}\n"
    )
    for args in [["blockMesh"]] + ([["decomposePar", "-force"]] if ranks > 1 else []):
        out = toolchain.run(args, cwd=dest)
        if out.returncode != 0:
            raise SystemExit(f"{args[0]} failed in {dest}:\n{out.stdout[-2000:]}")
    return dest


def run_stock_fluid(mppic_case: Path, dest: Path, ranks: int) -> float:
    """icoFoam's own ExecutionTime at its last step, serial or on `ranks` ranks."""
    toolchain = Toolchain.locate()
    case_dir = stock_fluid_case(mppic_case, dest, ranks, toolchain)
    cmd = ["icoFoam"]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--bind-to", "none", "icoFoam", "-parallel"]
    out = toolchain.run(cmd, cwd=case_dir)
    if out.returncode != 0:
        raise SystemExit(f"icoFoam failed in {case_dir}:\n{out.stdout[-2000:]}")
    return float(_EXEC.findall(out.stdout)[-1])


def stock_fluid_reference(mppic_case: Path, args: argparse.Namespace, root: Path) -> dict:
    """icoFoam's speed-up on the mesh of mppic_case: serial and N ranks in turn --repeat
    times, medians."""
    serial, parallel = [], []
    for k in range(args.repeat):
        serial.append(run_stock_fluid(mppic_case, root / f"{mppic_case.name}-icoFoam-np1-{k}", 1))
        parallel.append(
            run_stock_fluid(
                mppic_case, root / f"{mppic_case.name}-icoFoam-np{args.np}-{k}", args.np
            )
        )
    s, p = statistics.median(serial), statistics.median(parallel)
    return {
        "serial_s": s,
        "parallel_s": p,
        "serial_runs": serial,
        "parallel_runs": parallel,
        "speedup": s / p,
    }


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
    ap.add_argument(
        "--stock-fluid",
        action="store_true",
        help="also time stock icoFoam on each MP-PIC mesh with MP-PIC's solvers (reference)",
    )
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
                reference = (
                    stock_fluid_reference(Path(serial["case_dir"]), args, root)
                    if args.stock_fluid and METHODS[method].lagrangian
                    else None
                )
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
                        **({"stock_fluid": reference} if reference else {}),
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
            par = r["parallel"]
            extra = (
                f", parcel imbalance {par['imbalance_mean']:.2f} "
                f"({par['imbalance_weighted']:.2f} weighted by the parcels)"
                if "imbalance_mean" in par
                else ""
            )
            print(
                f"{method} {r['mesh']}: serial {r['serial']['solver_s']:.1f} s, {args.np} ranks "
                f"{r['parallel']['solver_s']:.1f} s, speed-up {r['speedup']:.2f}{extra}; "
                f"{args.np} serial copies at once: ceiling {r['machine_ceiling']:.2f}, "
                f"speed-up {r['fraction_of_ceiling']:.0%} of it"
            )
            ref = r.get("stock_fluid")
            if ref:
                print(
                    f"  stock icoFoam on that mesh with these solvers: serial "
                    f"{ref['serial_s']:.1f} s, {args.np} ranks {ref['parallel_s']:.1f} s, "
                    f"speed-up {ref['speedup']:.2f}"
                )
        print(f"  cost model: {data['cost_model']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
