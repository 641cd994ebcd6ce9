#!/usr/bin/env python3
"""Cost per time step of concentrationTransportFoam relative to stock scalarTransportFoam on
the same mesh, same time step and number of steps, measured in one run (not a timed test).

    .venv/bin/python benchmarks/concentration_cost.py [--re 1000] [--cells 100 25] [--end-time 4]
        [--repeat 3] [--scheme WENO5] [--set NAME=VALUE ...]

The stock case transports T with the inlet slurry velocity (Gauss vanLeer, PBiCGStab,
tolerance 1e-12): scalarTransportFoam's whole work per step is one implicit scalar solve.
Ours runs the same convection scheme by default (vanLeer, forward Euler; --scheme WENO5
measures the paper default, WENO5 with SSPRK43 and the bounds limiter; --set
timeIntegration=RK3 the former default).
Per-step cost = the time loop's own timer (OpenFOAM's profiling, trigger `time.run()`) over
its N steps, so start-up and mesh reading are left out (wall-time differences of whole runs
were dominated by the start-up jitter of the 0.2 s stock run); both solvers run in
this one benchmark run, the pair --repeat times, alternating, each solver's fastest run
counting.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from pathlib import Path

from foamlib import FoamFile

from harness.case.case import paper_case, parse_assignment
from harness.case.render import render_case
from harness.run.runner import run_case
from harness.toolchain import Toolchain

HEADER = """FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}
"""

STOCK_FILES = {
    "0/T": (
        "volScalarField",
        "T",
        """#include "<constant>/caseParameters"
dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet { type fixedValue; value uniform $inletConcentration; }
    outlet { type zeroGradient; }
    top { type zeroGradient; }
    bottom { type zeroGradient; }
    frontAndBack { type empty; }
}
""",
    ),
    "0/U": (
        "volVectorField",
        "U",
        """#include "<constant>/caseParameters"
dimensions [0 1 -1 0 0 0 0];
internalField uniform ($inletVelocity 0 0);
boundaryField
{
    inlet { type fixedValue; value uniform ($inletVelocity 0 0); }
    outlet { type zeroGradient; }
    top { type slip; }
    bottom { type slip; }
    frontAndBack { type empty; }
}
""",
    ),
    "constant/transportProperties": ("dictionary", "transportProperties", "DT 0;\n"),
    "system/controlDict": (
        "dictionary",
        "controlDict",
        """#include "<constant>/caseParameters"
application scalarTransportFoam;
startFrom startTime; startTime 0; stopAt endTime;
writeControl adjustableRunTime; writeFormat ascii; writePrecision 10; timeFormat general;
runTimeModifiable false;
""",
    ),
    "system/fvSchemes": (
        "dictionary",
        "fvSchemes",
        """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,T) Gauss vanLeer; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
    ),
    "system/fvSolution": (
        "dictionary",
        "fvSolution",
        """solvers
{
    T { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }
}
SIMPLE { nNonOrthogonalCorrectors 0; }
""",
    ),
}

PROFILING = "\nprofiling { active true; cpuInfo false; memInfo false; sysInfo false; }\n"


def profile_run(
    app: str, case_dir: Path, steps: int, dt: float, toolchain: Toolchain
) -> list[dict]:
    """Run `steps` steps of app in case_dir from the initial fields with OpenFOAM's profiling
    on; its triggers (description, calls, totalTime [s]), read once."""
    for d in case_dir.iterdir():
        if d.is_dir() and d.name not in ("0", "0.orig", "constant", "system"):
            shutil.rmtree(d)
    for entry in ("endTime", "writeInterval"):
        toolchain.run(
            [
                "foamDictionary",
                "-entry",
                entry,
                "-set",
                repr(steps * dt),
                "constant/caseParameters",
            ],
            cwd=case_dir,
            check=True,
        )
    control = case_dir / "system" / "controlDict"
    if "profiling" not in control.read_text():
        control.write_text(control.read_text() + PROFILING)
    out = toolchain.run([app], cwd=case_dir)
    if out.returncode != 0:
        raise SystemExit(f"{app} failed in {case_dir}:\n{out.stdout[-2000:]}{out.stderr[-2000:]}")
    return read_profiling(case_dir)


def read_profiling(case_dir: Path) -> list[dict]:
    """The profiling triggers (description, calls, totalTime [s]) of a case's last written
    time."""
    written = sorted(
        (p for p in case_dir.glob("*/uniform/profiling")), key=lambda p: float(p.parts[-3])
    )
    if not written:
        raise SystemExit(f"no profiling written in {case_dir}")
    triggers = FoamFile(written[-1])["profiling"]
    return [
        {
            "description": str(triggers[k]["description"]).strip('"'),
            "calls": int(triggers[k]["calls"]),
            "totalTime": float(triggers[k]["totalTime"]),
        }
        for k in triggers
    ]


def loop_cost(sections: list[dict], app: str, steps: int) -> float:
    """Seconds per step of the time loop's own timer (trigger `time.run()`), so start-up
    and mesh reading are left out."""
    loop = [s for s in sections if s["description"].startswith("time.run()")]
    if not loop or loop[0]["calls"] != steps:
        raise SystemExit(f"{app}: profiling of the time loop missing or not {steps} steps")
    return loop[0]["totalTime"] / steps


def per_step_cost(app: str, case_dir: Path, steps: int, dt: float, toolchain: Toolchain) -> float:
    """Seconds per step of `steps` steps of app in case_dir (profile_run, loop_cost)."""
    return loop_cost(profile_run(app, case_dir, steps, dt, toolchain), app, steps)


def stage_costs(sections: list[dict], steps: int) -> dict[str, float]:
    """Seconds per step in each of our solver's stages (its addProfiling sections)."""
    prefix = "concentrationTransport::"
    return {
        s["description"][len(prefix) :]: s["totalTime"] / steps
        for s in sections
        if s["description"].startswith(prefix)
    }


def add_case_arguments(ap: argparse.ArgumentParser) -> None:
    """The paper-case flags the concentration benchmarks share."""
    ap.add_argument("--re", type=float, default=1000.0)
    ap.add_argument("--cells", type=int, nargs=2, default=(100, 25))
    ap.add_argument("--end-time", type=float, default=4.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", action="store_true")


def stock_case(ours: Path, dest: Path, toolchain: Toolchain) -> Path:
    (dest / "system").mkdir(parents=True)
    (dest / "constant").mkdir()
    (dest / "0").mkdir()
    shutil.copy(ours / "constant" / "caseParameters", dest / "constant")
    shutil.copy(ours / "system" / "blockMeshDict", dest / "system")
    for rel, (cls, obj, body) in STOCK_FILES.items():
        (dest / rel).write_text(HEADER.format(cls=cls, obj=obj) + body)
    out = toolchain.run(["blockMesh"], cwd=dest)
    if out.returncode != 0:
        raise SystemExit(f"blockMesh failed in {dest}:\n{out.stdout[-2000:]}")
    return dest


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_case_arguments(ap)
    ap.add_argument(
        "--scheme",
        default="vanLeer",
        help="our div(phiS,C) scheme (default vanLeer, as the stock case)",
    )
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="any other case parameter of ours (repeatable), e.g. maxCourant=1",
    )
    args = ap.parse_args()

    toolchain = Toolchain.locate()
    case = paper_case(args.re)
    case.set("cellsX", args.cells[0])
    case.set("cellsY", args.cells[1])
    case.set("endTime", args.end_time)
    case.set("writeInterval", args.end_time)
    case.set("convectionScheme", args.scheme)
    if args.scheme != "WENO5":  # WENO5 runs the default Runge-Kutta scheme
        case.set("timeIntegration", "Euler")
    for item in args.set:
        case.set(*parse_assignment(item))
    with tempfile.TemporaryDirectory(prefix="bench-") as tmp:
        ours = render_case(case, "concentration", Path(tmp) / "concentration", toolchain)
        result = run_case(ours, toolchain=toolchain)  # mesh and initial fields via Allrun
        if not result.ok:
            raise SystemExit(result.message)
        stock = stock_case(ours, Path(tmp) / "stock", toolchain)
        dt = case.parameters["deltaT"]
        steps = round(args.end_time / dt)
        ours_runs, stock_runs = [], []
        stages = {}
        for _ in range(max(1, args.repeat)):
            app = "concentrationTransportFoam"
            sections = profile_run(app, ours, steps, dt, toolchain)
            ours_runs.append(loop_cost(sections, app, steps))
            if ours_runs[-1] == min(ours_runs):
                stages = stage_costs(sections, steps)
            stock_runs.append(per_step_cost("scalarTransportFoam", stock, steps, dt, toolchain))
        ours_cost, stock_cost = min(ours_runs), min(stock_runs)
    report = {
        "mesh": f"{args.cells[0]} x {args.cells[1]}",
        "reynolds": args.re,
        "steps": steps,
        "scheme": args.scheme,
        "settings": args.set,
        "time_integration": case.parameters["timeIntegration"],
        "concentrationTransportFoam_s_per_step": ours_cost,
        "scalarTransportFoam_s_per_step": stock_cost,
        "ratio": ours_cost / stock_cost,
        "target_ratio": 3.0,
        "repeats": len(ours_runs),
        "ratio_per_run": [o / s for o, s in zip(ours_runs, stock_runs, strict=True)],
        # where our fastest run spent its time (pEqn: pressure, CEqn: concentration update, and
        # of it CEqn::flux, ::settling, ::limiter and ::residual over all its Runge-Kutta stages;
        # properties: viscosity and density; buoyancyRate: the sub-step check; balance: the
        # balance file's row)
        "concentrationTransportFoam_stage_s_per_step": stages,
    }
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for k, v in report.items():
            if isinstance(v, dict):
                v = ", ".join(f"{name} {1e3 * s:.3f} ms" for name, s in v.items())
            print(f"{k:40s} {v:.4g}" if isinstance(v, float) else f"{k:40s} {v}")


if __name__ == "__main__":
    main()
