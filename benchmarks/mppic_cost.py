#!/usr/bin/env python3
"""Cost per time step of fracturePICFoam relative to stock MPPICFoam on the same slot, mesh,
time step and parcels, plus the parcel density and parcel-basis sensitivity of our MP-PIC
case, measured in one run (not a timed test).

    .venv/bin/python benchmarks/mppic_cost.py [--re 1000] [--end-time 4] [--cells 100 25]
        [--repeat 1] [--keep DIR] [--json]

1. Our paper case at Re with wallFriction off and wallDampingScale 0 (the physics stock
   MPPICFoam has), run through harness.run.runner.run_case.
2. Stock MPPICFoam on the same blockMeshDict/caseParameters with the same parcels: our
   kinematicCloudProperties evaluated by `foamDictionary -expand` and written back with plain
   numbers (same patchInjection, nParticle, parcelsPerSecond, U0, d, SOI, duration; WenYuDrag,
   gravity, pressureGradient; the same packing model block; rebound walls and inlet,
   escape outlet); our own forces (packingBarrier, wallDamping) are left out, and our
   particleStress force, when the template uses it instead of a packing model, becomes
   stock's explicit packing with the same Harris-Crighton stress. Its kinematic
   pressure includes gravity, so the outlet pressure is the hydrostatic -|g| y of each face.
   The fluid-fraction floor (constantProperties alphaMax) is set to 1 - minFluidFraction, our
   cap. A log that stops advancing (stock MPPICFoam can spin silently in particle tracking)
   is killed by a watchdog and reported as hung, not fatal.
3. Per-step cost of each solver from its log: (ExecutionTime at the last step - at the first
   step)/(steps - 1), over the steps both solvers completed (ExecutionTime is CPU time; with
   --repeat N the pair runs N times and each solver's fastest run counts); parcel counts at
   the end and the injected parcel counts (must agree within 1 %).
4. Parcels per occupied cell (alphaP > 1e-3) at the end time, each parcel mapped to its cell
   of the structured grid.
5. Our default case (friction and damping on) with parcelsPerCell 10 and 20: bank height
   (mean and max of harness.results.metrics.bank_height_profile) at the end time.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from foamlib import FoamFile

from harness.case.case import paper_case
from harness.case.render import render_case
from harness.results.fields import read_cloud, read_field, read_grid, time_names
from harness.results.metrics import bank_height_profile
from harness.run.runner import run_case
from harness.toolchain import Toolchain

TARGET_RATIO = 1.10
INJECTED_TOLERANCE = 0.01
OCCUPIED = 1e-3
PHASE = "water"  # stock MPPICFoam's continuous-phase name

#: Particle forces stock OpenFOAM v1912 knows; the others in our template are ours only.
STOCK_FORCES = (
    "sphereDrag",
    "nonSphereDrag",
    "WenYuDrag",
    "ErgunWenYuDrag",
    "PlessisMasliyahDrag",
    "gravity",
    "pressureGradient",
    "virtualMass",
    "SaffmanMeiLiftForce",
    "TomiyamaLift",
    "paramagnetic",
    "nonInertialFrame",
)
#: Cloud functions of ours (libproppantParcels) that stock MPPICFoam cannot load.
OUR_CLOUD_FUNCTIONS = ("escapedMass",)
#: Stock explicit packing needs a correction limiter; this is what our template had with it.
STOCK_CORRECTION_LIMITING = {"type": "absolute", "e": 0.9}
#: Our solver's field names -> stock MPPICFoam's.
FIELD_NAMES = {
    "rho": f"rho.{PHASE}",
    "U": f"U.{PHASE}",
    "mu": f"mu.{PHASE}",
    "alpha.fluid": f"alpha.{PHASE}",
}

HEADER = """FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}
// Stock MPPICFoam counterpart of a harness MP-PIC case (benchmarks/mppic_cost.py).

"""


def log(msg: str) -> None:
    print(f"[mppic_cost] {msg}", file=sys.stderr, flush=True)


def write_dict(path: Path, cls: str, body: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER.format(cls=cls, obj=path.name) + body)


# -- logs ---------------------------------------------------------------------------------------
_TIME = re.compile(r"^Time = (\S+)\s*$", re.M)
_EXEC = re.compile(r"^ExecutionTime = (\S+) s", re.M)
_PARCELS = re.compile(r"Current number of parcels\s*=\s*(\d+)")
_ADDED = re.compile(r"- parcels added\s*=\s*(\d+)")
_MASS_IN = re.compile(r"- mass introduced\s*=\s*(\S+)")
_ESCAPED = re.compile(
    r"Parcel fate: patch outlet \(number, mass\)\s*\n"
    r"\s*- escape\s*(?:\(injector[^)]*\))?\s*=\s*(\d+),\s*(\S+)"
)


def parse_log(path: Path) -> list[dict]:
    """One record per completed step (its ExecutionTime line printed): time, execution time,
    parcels in the cloud, parcels added and mass introduced so far, parcels escaped."""
    text = path.read_text(errors="replace") if path.is_file() else ""
    marks = [(m.start(), float(m.group(1))) for m in _TIME.finditer(text)]
    steps = []
    for i, (start, t) in enumerate(marks):
        chunk = text[start : marks[i + 1][0] if i + 1 < len(marks) else len(text)]
        ex = _EXEC.search(chunk)
        if not ex:
            break  # an unfinished (hung or crashed) step

        def last(rx: re.Pattern, chunk: str = chunk) -> str | None:
            return (rx.findall(chunk) or [None])[-1]

        esc = _ESCAPED.findall(chunk)
        steps.append(
            {
                "time": t,
                "exec": float(ex.group(1)),
                "parcels": int(last(_PARCELS)) if last(_PARCELS) else None,
                "added": int(last(_ADDED)) if last(_ADDED) else None,
                "mass_in": float(last(_MASS_IN)) if last(_MASS_IN) else None,
                "escaped": int(esc[-1][0]) if esc else None,
            }
        )
    return steps


def per_step_cost(steps: list[dict], n: int) -> float | None:
    """(ExecutionTime at step n - at step 1) / (n - 1)."""
    if n < 2:
        return None
    return (steps[n - 1]["exec"] - steps[0]["exec"]) / (n - 1)


# -- running ------------------------------------------------------------------------------------
def run_watched(
    app: str, case_dir: Path, toolchain: Toolchain, watchdog: float, timeout: float
) -> dict:
    """Run app in case_dir with its output in log.<app>; kill it when the log stops advancing
    for `watchdog` s or the run exceeds `timeout` s. Never raises for a solver fault."""
    log_path = case_dir / f"log.{app}"
    start = time.monotonic()
    with open(log_path, "wb") as out:
        proc = subprocess.Popen(
            [app],
            cwd=case_dir,
            env=toolchain.environment_in(case_dir),
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    last_size, last_change, status = -1, start, None
    while proc.poll() is None:
        time.sleep(0.25)
        now = time.monotonic()
        size = log_path.stat().st_size
        if size != last_size:
            last_size, last_change = size, now
        elif now - last_change > watchdog:
            status = f"hung (log silent for {watchdog:g} s; killed)"
        if status is None and now - start > timeout:
            status = f"timed out (over {timeout:g} s; killed)"
        if status:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            break
    elapsed = time.monotonic() - start
    if status is None:
        status = "ok" if proc.returncode == 0 else f"failed (exit {proc.returncode})"
    return {"status": status, "elapsed": elapsed}


def run_ours(case, dest: Path, toolchain: Toolchain, watchdog: float) -> dict:
    render_case(case, "mppic", dest, toolchain)
    result = run_case(dest, toolchain=toolchain, watchdog=watchdog)
    status = "ok" if result.ok else f"{result.status}: {result.message}"
    return {
        "dir": dest,
        "status": status,
        "elapsed": result.elapsed,
        "steps": parse_log(dest / "log.fracturePICFoam"),
    }


# -- the stock case -----------------------------------------------------------------------------
def stock_cloud_properties(
    ours: Path, toolchain: Toolchain, alpha_max: float
) -> tuple[dict, list[str], str]:
    """Our kinematicCloudProperties, evaluated, with stock names and without our forces;
    also the forces left out and the packing model the stock case gets."""
    out = toolchain.run(
        ["foamDictionary", "-expand", "constant/kinematicCloudProperties"], cwd=ours, timeout=120
    )
    if out.returncode != 0:
        raise SystemExit(f"foamDictionary -expand failed in {ours}:\n{out.stderr[-2000:]}")
    expanded = ours / "kinematicCloudProperties.expanded"
    expanded.write_text(out.stdout)
    d = FoamFile(expanded).as_dict()
    expanded.unlink()

    solution = d["solution"]
    # Stock MPPICFoam has only OpenFOAM's averagings: ours (cloudInCell, the default, and
    # cachedDual) become its dual, the one that also spreads a parcel over its neighbours.
    if solution.get("averagingMethod") in ("cloudInCell", "cachedDual"):
        solution["averagingMethod"] = "dual"
    solution.pop("cloudInCellCoeffs", None)
    solution["interpolationSchemes"] = {
        FIELD_NAMES.get(k, k): v for k, v in solution["interpolationSchemes"].items()
    }
    constant = dict(d["constantProperties"])
    constant["alphaMax"] = alpha_max
    sub = d["subModels"]
    ours_forces = dict(sub["particleForces"])
    forces, dropped = {}, []
    for name, coeffs in sub["particleForces"].items():
        if name not in STOCK_FORCES:
            dropped.append(name)
            continue
        if isinstance(coeffs, dict):
            coeffs = {
                k: FIELD_NAMES.get(v, v) if isinstance(v, str) else v for k, v in coeffs.items()
            }
        forces[name] = coeffs
    sub["particleForces"] = forces
    packing = "as ours: " + str(sub.get("packingModel"))
    if str(sub.get("packingModel")) == "none" and "particleStress" in dropped:
        # Our Harris-Crighton particle-stress force has no stock twin; stock's nearest is the
        # explicit packing model with the same stress (stock over-compacts and hangs without).
        stress = {
            k: v
            for k, v in ours_forces["particleStress"].items()
            if k in ("alphaPacked", "pSolid", "beta", "eps")
        }
        sub["packingModel"] = "explicit"
        sub["explicitCoeffs"] = {
            "particleStressModel": {"type": "HarrisCrighton", **stress},
            "correctionLimitingMethod": dict(STOCK_CORRECTION_LIMITING),
        }
        packing = (
            "explicit HarrisCrighton (for our particleStress force: "
            + ", ".join(f"{k} {v:g}" for k, v in stress.items())
            + ")"
        )
    # The empty front and back are left out of the patch interaction list, as in ours. Our
    # outflow counter (a cloud function of ours) has no stock twin: stock's log reports the
    # escaped mass.
    functions = {
        k: v
        for k, v in dict(d.get("cloudFunctions", {})).items()
        if not (isinstance(v, dict) and v.get("type") in OUR_CLOUD_FUNCTIONS)
    }
    return (
        {
            "solution": solution,
            "constantProperties": constant,
            "subModels": sub,
            "cloudFunctions": functions,
        },
        dropped,
        packing,
    )


def outlet_face_heights(case_dir: Path) -> np.ndarray:
    """y of the outlet face centres, in patch order, from the polyMesh blockMesh wrote."""
    mesh = case_dir / "constant" / "polyMesh"
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=float)
    faces = FoamFile(mesh / "faces")[None]
    patches = dict(FoamFile(mesh / "boundary")[None])
    start, n = int(patches["outlet"]["startFace"]), int(patches["outlet"]["nFaces"])
    return np.array(
        [points[np.asarray(f, dtype=int)][:, 1].mean() for f in faces[start : start + n]]
    )


def stock_case(ours: Path, dest: Path, case, toolchain: Toolchain) -> tuple[Path, list[str], str]:
    p = case.parameters
    (dest / "system").mkdir(parents=True)
    (dest / "constant").mkdir()
    for rel in ("system/blockMeshDict", "constant/caseParameters"):
        (dest / rel).write_text((ours / rel).read_text())
    write_dict(
        dest / "system/controlDict",
        "dictionary",
        f"""application MPPICFoam;
startFrom startTime; startTime 0; stopAt endTime;
endTime {p["endTime"]!r}; deltaT {p["deltaT"]!r};
writeControl adjustableRunTime; writeInterval {p["writeInterval"]!r}; purgeWrite 0;
writeFormat ascii; writePrecision 10; writeCompression off;
timeFormat general; timePrecision 6; runTimeModifiable false;
adjustTimeStep no;
""",
    )
    out = toolchain.run(["blockMesh"], cwd=dest, timeout=300)
    (dest / "log.blockMesh").write_text(out.stdout + out.stderr)
    if out.returncode != 0:
        raise SystemExit(f"blockMesh failed in {dest}:\n{out.stdout[-2000:]}")

    g = p["gravity"]
    u_in = p["inletVelocity"]
    write_dict(
        dest / "constant/g",
        "uniformDimensionedVectorField",
        f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 {-g!r} 0);\n",
    )
    write_dict(
        dest / "constant/transportProperties",
        "dictionary",
        f"continuousPhase {PHASE};\nrho.{PHASE} {p['rhoFluid']!r};\n"
        f"transportModel Newtonian;\nnu {p['muFluid'] / p['rhoFluid']!r};\n",
    )
    write_dict(
        dest / f"constant/turbulenceProperties.{PHASE}", "dictionary", "simulationType laminar;\n"
    )
    cloud, dropped, packing = stock_cloud_properties(ours, toolchain, 1 - p["minFluidFraction"])
    write_dict(dest / "constant/kinematicCloudProperties", "dictionary", "")
    with FoamFile(dest / "constant/kinematicCloudProperties") as f:
        f.update(cloud)

    # Kinematic pressure with gravity in it: hydrostatic outlet, p = -|g| y.
    hydro = " ".join(repr(float(-g * y)) for y in outlet_face_heights(dest))
    n_out = len(hydro.split())
    write_dict(
        dest / f"0/U.{PHASE}",
        "volVectorField",
        f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    inlet {{ type fixedValue; value uniform ({u_in!r} 0 0); }}
    outlet {{ type pressureInletOutletVelocity; phi phi.{PHASE}; value uniform (0 0 0); }}
    top {{ type slip; }}
    bottom {{ type slip; }}
    frontAndBack {{ type empty; }}
}}
""",
    )
    write_dict(
        dest / "0/p",
        "volScalarField",
        f"""dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{{
    inlet {{ type fixedFluxPressure; value uniform 0; }}
    outlet {{ type fixedValue; value nonuniform List<scalar> {n_out}({hydro}); }}
    top {{ type fixedFluxPressure; value uniform 0; }}
    bottom {{ type fixedFluxPressure; value uniform 0; }}
    frontAndBack {{ type empty; }}
}}
""",
    )
    write_dict(
        dest / "system/fvSchemes",
        "dictionary",
        f"""ddtSchemes {{ default Euler; }}
gradSchemes {{ default Gauss linear; }}
divSchemes
{{
    default none;
    div(alphaPhi.{PHASE},U.{PHASE}) Gauss linearUpwindV grad(U.{PHASE});
    div(((alpha.{PHASE}*nuEff.{PHASE})*dev2(T(grad(U.{PHASE}))))) Gauss linear;
}}
laplacianSchemes {{ default Gauss linear corrected; }}
interpolationSchemes {{ default linear; }}
snGradSchemes {{ default corrected; }}
""",
    )
    write_dict(
        dest / "system/fvSolution",
        "dictionary",
        f"""solvers
{{
    p {{ solver GAMG; smoother DIC; tolerance 1e-9; relTol 0.01; }}
    pFinal {{ solver GAMG; smoother DIC; tolerance 1e-9; relTol 0; }}
    U.{PHASE} {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }}
    U.{PHASE}Final {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }}
    "kinematicCloud:alpha" {{ solver GAMG; smoother DIC; tolerance 1e-6; relTol 0; }}
}}
PIMPLE
{{
    nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; momentumPredictor yes;
    pRefCell 0; pRefValue 0;
}}
relaxationFactors {{ equations {{ ".*" 1; }} }}
""",
    )
    return dest, dropped, packing


# -- fields -------------------------------------------------------------------------------------
def end_time_name(case_dir: Path, end_time: float) -> str | None:
    names = [t for t in time_names(case_dir) if math.isclose(float(t), end_time, rel_tol=1e-9)]
    return names[-1] if names else None


def parcels_per_cell(case_dir: Path, tname: str) -> dict:
    grid = read_grid(case_dir)
    alpha_p = read_field(case_dir, tname, "alphaP", grid)
    xy = read_cloud(case_dir, tname).positions[:, :2]
    ix = np.clip(np.floor(xy[:, 0] / grid.dx).astype(int), 0, grid.nx - 1)
    iy = np.clip(np.floor(xy[:, 1] / grid.dy).astype(int), 0, grid.ny - 1)
    counts = np.zeros((grid.ny, grid.nx), dtype=int)
    np.add.at(counts, (iy, ix), 1)
    occupied = alpha_p > OCCUPIED
    n_occ = int(occupied.sum())
    per = counts[occupied]
    return {
        "parcels": len(xy),
        "occupied_cells": n_occ,
        "parcels_over_occupied_cells": len(xy) / n_occ if n_occ else None,
        "mean_per_occupied_cell": float(per.mean()) if n_occ else None,
        "median_per_occupied_cell": float(np.median(per)) if n_occ else None,
        "occupied_cells_without_parcels": int((per == 0).sum()),
    }


def bank_height(case_dir: Path, tname: str, field: str, close_packing: float) -> dict:
    grid = read_grid(case_dir)
    c = read_field(case_dir, tname, field, grid)
    if field.startswith("alpha."):  # the stock case writes the fluid fraction
        c = 1 - c
    h = bank_height_profile(c, grid, close_packing)
    return {"mean_m": float(h.mean()), "max_m": float(h.max())}


# -- main ---------------------------------------------------------------------------------------
def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--re", type=float, default=1000.0)
    ap.add_argument("--cells", type=int, nargs=2, default=(100, 25))
    ap.add_argument("--end-time", type=float, default=4.0)
    ap.add_argument(
        "--watchdog",
        type=float,
        default=120.0,
        help="kill a solver whose log is silent this long [s] (default 120)",
    )
    ap.add_argument(
        "--stock-timeout",
        type=float,
        default=3600.0,
        help="kill stock MPPICFoam after this long [s] (default 3600)",
    )
    ap.add_argument(
        "--keep", type=Path, default=None, help="build the cases in this (new) folder and keep them"
    )
    ap.add_argument(
        "--repeat",
        type=int,
        default=1,
        help="run the ours/stock cost pair this many times, keep the fastest "
        "per-step cost of each (default 1)",
    )
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    if args.repeat < 1:
        ap.error("--repeat must be at least 1")

    toolchain = Toolchain.locate()
    toolchain.require_openfoam()

    def make_case(**settings):
        case = paper_case(args.re)
        case.set("cellsX", args.cells[0])
        case.set("cellsY", args.cells[1])
        case.set("endTime", args.end_time)
        case.set("writeInterval", args.end_time)
        for k, v in settings.items():
            case.set(k, v)
        return case

    wall_start = time.monotonic()
    load_start = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="bench-mppic-") as tmp:
        root = args.keep or Path(tmp)
        root.mkdir(parents=True, exist_ok=True)
        case = make_case(wallFriction=False, wallDampingScale=0.0)
        p = case.parameters
        total_steps = round(args.end_time / p["deltaT"])

        # 1.-3. Ours with only the physics stock MPPICFoam has, then stock MPPICFoam on the
        # same mesh and parcels; per-step cost over the steps both completed. Repeats
        # alternate the two solvers; the cost is the smallest of the repeats.
        ours_costs, stock_costs, runs = [], [], []
        for rep in range(args.repeat):
            tag = "" if rep == 0 else f"-{rep + 1}"
            log(
                f"fracturePICFoam, no wall friction/damping, Re {args.re:g}, "
                f"{args.end_time:g} s (run {rep + 1}/{args.repeat}) ..."
            )
            o = run_ours(
                copy.deepcopy(case), root / f"ours-nofriction{tag}", toolchain, args.watchdog
            )
            log(f"  {o['status']}, {o['elapsed']:.1f} s")
            if not o["steps"]:
                raise SystemExit(f"fracturePICFoam completed no step: {o['status']}")
            sdir, dropped, packing = stock_case(o["dir"], root / f"stock{tag}", case, toolchain)
            log(f"MPPICFoam (stock) in {sdir} ...")
            s_ = run_watched("MPPICFoam", sdir, toolchain, args.watchdog, args.stock_timeout)
            s_["dir"], s_["steps"] = sdir, parse_log(sdir / "log.MPPICFoam")
            log(f"  {s_['status']}, {s_['elapsed']:.1f} s, {len(s_['steps'])} steps")
            n_rep = min(len(o["steps"]), len(s_["steps"]))
            ours_costs.append(per_step_cost(o["steps"], n_rep))
            stock_costs.append(per_step_cost(s_["steps"], n_rep))
            runs.append((o, s_, n_rep))
        # Runs where a solver hung or failed count only when no run finished on both sides.
        finished = [i for i, (o, s_, _) in enumerate(runs) if o["status"] == s_["status"] == "ok"]
        ours, stock, n = runs[finished[0] if finished else 0]
        stock_dir = stock["dir"]
        valid = [
            (a, b)
            for i, (a, b) in enumerate(zip(ours_costs, stock_costs, strict=True))
            if a and b and (i in finished or not finished)
        ]
        ours_cost = min(a for a, _ in valid) if valid else None
        stock_cost = min(b for _, b in valid) if valid else None
        ratio = ours_cost / stock_cost if valid else None
        o_last = ours["steps"][n - 1] if n else {}
        s_last = stock["steps"][n - 1] if n else {}
        added_o, added_s = o_last.get("added"), s_last.get("added")
        injected_diff = (
            abs(added_o - added_s) / max(added_s, 1)
            if added_o is not None and added_s is not None
            else None
        )

        # 4. Parcels per occupied cell; 5. parcel-basis sensitivity (friction and damping on).
        density, banks = {}, {}
        tname = end_time_name(ours["dir"], args.end_time)
        if tname:
            density["no friction/damping, parcelsPerCell 10"] = parcels_per_cell(ours["dir"], tname)
            banks["ours, no friction/damping"] = bank_height(
                ours["dir"], tname, "alphaP", p["closePacking"]
            )
        stname = end_time_name(stock_dir, args.end_time) if stock["status"] == "ok" else None
        if stname:
            banks["stock MPPICFoam"] = bank_height(
                stock_dir, stname, f"alpha.{PHASE}", p["closePacking"]
            )
        sensitivity = {}
        for ppc in (10.0, 20.0):
            log(f"fracturePICFoam, default physics, parcelsPerCell {ppc:g} ...")
            run = run_ours(
                make_case(parcelsPerCell=ppc), root / f"ours-ppc{ppc:g}", toolchain, args.watchdog
            )
            log(f"  {run['status']}, {run['elapsed']:.1f} s")
            entry = {
                "status": run["status"],
                "wall_s": run["elapsed"],
                "parcels_end": run["steps"][-1]["parcels"] if run["steps"] else None,
            }
            tn = end_time_name(run["dir"], args.end_time) if run["status"] == "ok" else None
            if tn:
                entry.update(bank_height(run["dir"], tn, "alphaP", p["closePacking"]))
                density[f"default physics, parcelsPerCell {ppc:g}"] = parcels_per_cell(
                    run["dir"], tn
                )
            sensitivity[f"parcelsPerCell {ppc:g}"] = entry
        s10, s20 = sensitivity["parcelsPerCell 10"], sensitivity["parcelsPerCell 20"]
        diff = (
            {"mean_m": s20["mean_m"] - s10["mean_m"], "max_m": s20["max_m"] - s10["max_m"]}
            if "mean_m" in s10 and "mean_m" in s20
            else None
        )

    report = {
        "mesh": f"{args.cells[0]} x {args.cells[1]}",
        "reynolds": args.re,
        "end_time_s": args.end_time,
        "deltaT_s": p["deltaT"],
        "steps": total_steps,
        "steps_compared": n,
        "fracturePICFoam": {
            "status": ours["status"],
            "wall_s": ours["elapsed"],
            "steps": len(ours["steps"]),
            "s_per_step": ours_cost,
            "parcels_end": o_last.get("parcels"),
            "parcels_injected": added_o,
            "mass_injected_kg": o_last.get("mass_in"),
            "parcels_escaped": o_last.get("escaped"),
        },
        "MPPICFoam": {
            "status": stock["status"],
            "wall_s": stock["elapsed"],
            "steps": len(stock["steps"]),
            "s_per_step": stock_cost,
            "parcels_end": s_last.get("parcels"),
            "parcels_injected": added_s,
            "mass_injected_kg": s_last.get("mass_in"),
            "parcels_escaped": s_last.get("escaped"),
            "forces_left_out": dropped,
            "packing_model": packing,
        },
        "ratio": ratio,
        "target_ratio": TARGET_RATIO,
        "ratio_per_run": [
            a / b if a and b else None for a, b in zip(ours_costs, stock_costs, strict=True)
        ],
        "s_per_step_per_run": {"fracturePICFoam": ours_costs, "MPPICFoam": stock_costs},
        "ratio_ok": ratio is not None and ratio <= TARGET_RATIO,
        "injected_relative_difference": injected_diff,
        "injected_match": injected_diff is not None and injected_diff <= INJECTED_TOLERANCE,
        "parcels_per_occupied_cell": density,
        "bank_height_end": banks,
        "sensitivity_parcelsPerCell": sensitivity,
        "bank_height_difference_20_minus_10": diff,
        "load_average_start": load_start,
        "load_average_end": os.getloadavg()[0],
        "benchmark_wall_s": time.monotonic() - wall_start,
    }
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print_table(report)


def _fmt(v) -> str:
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "NO"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def print_table(r: dict) -> None:
    print(
        f"MP-PIC cost benchmark: {r['mesh']} cells, Re {r['reynolds']:g}, "
        f"{r['end_time_s']:g} s at dt {r['deltaT_s']:g} ({r['steps']} steps; "
        f"{r['steps_compared']} compared)\n"
    )
    rows = [
        ("status", "status"),
        ("wall time [s]", "wall_s"),
        ("steps completed", "steps"),
        ("cost per step [s]", "s_per_step"),
        ("parcels at the end", "parcels_end"),
        ("parcels injected", "parcels_injected"),
        ("mass injected [kg]", "mass_injected_kg"),
        ("parcels escaped", "parcels_escaped"),
    ]
    a, b = r["fracturePICFoam"], r["MPPICFoam"]
    print(f"{'':28s} {'fracturePICFoam':>18s} {'MPPICFoam':>18s}")

    def short(status: str) -> str:
        return status.split(":")[0].split(" (")[0]

    for label, key in rows:
        if key == "status":
            print(f"{label:28s} {short(a[key]):>18s} {short(b[key]):>18s}")
        else:
            print(f"{label:28s} {_fmt(a[key]):>18s} {_fmt(b[key]):>18s}")
    for name, d in (("fracturePICFoam", a), ("MPPICFoam", b)):
        if d["status"] != "ok":
            print(f"  {name}: {d['status']}")
    print(
        f"\n{'cost ratio ours/stock':40s} {_fmt(r['ratio'])}  "
        f"(target <= {r['target_ratio']:g}: {_fmt(r['ratio_ok'])})"
    )
    print(
        f"{'injected parcels, relative difference':40s} {_fmt(r['injected_relative_difference'])}  "
        f"(within 1 %: {_fmt(r['injected_match'])})"
    )
    if len(r["ratio_per_run"]) > 1:
        print(
            f"{'ratio of each run (cost: fastest run)':40s} "
            + " ".join(_fmt(x) for x in r["ratio_per_run"])
        )
    if b["forces_left_out"]:
        print(f"{'forces only ours has (left out of stock)':40s} {', '.join(b['forces_left_out'])}")
    print(f"{'stock packing model':40s} {b['packing_model']}")
    load = r["load_average_start"]
    if load > 0.5:
        print(
            f"note: load average {load:.2f} at the start: other processes share the CPUs, "
            f"timings are noisy (try --repeat)"
        )
    print("\nParcels per occupied cell (alphaP > 1e-3) at the end time")
    print(f"{'run':40s} {'parcels':>8s} {'cells':>6s} {'N/cells':>8s} {'mean':>7s} {'median':>7s}")
    for name, d in r["parcels_per_occupied_cell"].items():
        print(
            f"{name:40s} {d['parcels']:8d} {d['occupied_cells']:6d} "
            f"{_fmt(d['parcels_over_occupied_cells']):>8s} "
            f"{_fmt(d['mean_per_occupied_cell']):>7s} {_fmt(d['median_per_occupied_cell']):>7s}"
        )
    print("\nBank height at the end time (cells with alphaP >= 0.9 Ccp) [m]")
    print(f"{'run':40s} {'mean':>9s} {'max':>9s}")
    for name, d in r["bank_height_end"].items():
        print(f"{name:40s} {_fmt(d['mean_m']):>9s} {_fmt(d['max_m']):>9s}")
    for name, d in r["sensitivity_parcelsPerCell"].items():
        label = f"ours, default physics, {name}"
        if "mean_m" in d:
            print(f"{label:40s} {_fmt(d['mean_m']):>9s} {_fmt(d['max_m']):>9s}")
        else:
            print(f"{label:40s} {short(d['status'])}: {d['status']}")
    diff = r["bank_height_difference_20_minus_10"]
    if diff:
        print(f"{'difference (20 - 10)':40s} {_fmt(diff['mean_m']):>9s} {_fmt(diff['max_m']):>9s}")
    print(f"\nbenchmark wall time {r['benchmark_wall_s']:.0f} s")


if __name__ == "__main__":
    main()
