#!/usr/bin/env python3
"""What rebalancing a parallel MP-PIC run by its parcel load gains, measured in one run (a
ratio of whole runs, not a timed test).

    .venv/bin/python benchmarks/rebalance_gain.py [--re 1000] [--end-time 4] [--np 2]
        [--write-interval 0.5] [--cells 100 25] [--repeat 1] [--json]

The paper case on N ranks, run through its own Allrun (so the re-splits' reconstructPar,
decomposePar and the extra mpirun launches count), in three decompositions:
- `strips1`: one strip a rank of equal cells, rebalancing off (rebalanceImbalance = N):
  the inlet rank holds the parcels, the load drifts;
- `strips1-rebalanced`: the same, with the default rebalanceImbalance: the solver stops
  where the load has drifted and Allrun re-splits it by parcelLoad;
- `default`: the default interleaved strips (five a rank, graded by the parcels' expected
  load: harness/case/decomposition.py), default rebalancing.
Reported for each: wall time of Allrun (with --repeat R, each case's fastest), the solver's
load imbalance of each write interval, the parcel imbalance over the run, the re-split
times; and the ratio strips1 / strips1-rebalanced.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
from pathlib import Path

from harness.case.case import paper_case
from harness.case.parameters import PARAMETERS
from harness.case.render import render_case
from harness.results.casedata import load
from harness.run.runner import run_case


def render(name: str, args: argparse.Namespace, root: Path) -> Path:
    case = paper_case(args.re)
    for key, value in (
        ("endTime", args.end_time),
        ("writeInterval", args.write_interval),
        ("numberOfSubdomains", args.np),
        ("cellsX", args.cells[0]),
        ("cellsY", args.cells[1]),
    ):
        case.set(key, value)
    if name == "strips1":
        case.set("rebalanceImbalance", float(args.np))
    case_dir = render_case(case, "mppic", root / name)
    if name in ("strips1", "strips1-rebalanced"):
        path = case_dir / "system" / "decomposeParDict"
        text = re.sub(r"stripsPerRank\s+\d+;", "stripsPerRank   1;", path.read_text())
        path.write_text(re.sub(r"\n\s*expectedLoad\s*\{[^}]*\}", "", text))  # equal cells
    return case_dir


def measure(name: str, args: argparse.Namespace, root: Path) -> dict:
    best = None
    for i in range(args.repeat):
        case_dir = render(name, args, root / f"run{i}")
        result = run_case(case_dir, watchdog=600)
        if not result.ok:
            raise SystemExit(f"{name}: {result.message}\n" + "\n".join(result.log_tail))
        if best is None or result.elapsed < best[0]:
            best = (result.elapsed, case_dir)
    elapsed, case_dir = best
    data = load(case_dir)
    imbalance = data.parcel_imbalance or {}
    return {
        "case": name,
        "wall_s": elapsed,
        "parcels": data.parcels,
        "load_imbalance": imbalance.get("load", []),
        "parcel_imbalance_mean": imbalance.get("mean"),
        "rebalanced_at": imbalance.get("rebalanced_at", []),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--re", type=float, default=1000.0)
    parser.add_argument("--end-time", type=float, default=4.0)
    parser.add_argument("--write-interval", type=float, default=0.5)
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--cells", type=int, nargs=2, default=(100, 25), metavar=("NX", "NY"))
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if args.np < 2:
        parser.error("--np: rebalancing needs at least 2 ranks")
    with tempfile.TemporaryDirectory(prefix="rebalance-") as tmp:
        rows = [
            measure(name, args, Path(tmp)) for name in ("strips1", "strips1-rebalanced", "default")
        ]
    by = {r["case"]: r for r in rows}
    gain = by["strips1"]["wall_s"] / by["strips1-rebalanced"]["wall_s"]
    out = {
        "re": args.re,
        "end_time": args.end_time,
        "np": args.np,
        "rebalanceImbalance": PARAMETERS["rebalanceImbalance"].default,
        "rows": rows,
        "ratio_strips1_over_rebalanced": gain,
    }
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    for r in rows:
        loads = " ".join(f"{x:.2f}" for x in r["load_imbalance"])
        at = ", ".join(f"{t:g}" for t in r["rebalanced_at"]) or "-"
        mean = r["parcel_imbalance_mean"]
        print(
            f"{r['case']:20s} {r['wall_s']:7.1f} s  parcels {r['parcels']}  parcel imbalance "
            f"{mean:.2f}  re-split at {at}  load per interval: {loads}"
        )
    print(f"strips1 / strips1-rebalanced wall time: {gain:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
