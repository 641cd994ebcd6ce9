"""The `harness` command: parses arguments and calls the pipeline; no physics here."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from .case.methods import KEYS, METHODS
from .errors import HarnessError, UsageError

if TYPE_CHECKING:
    from .case.case import Case

SUBCOMMANDS = {
    "run": "render, mesh and run a case with one or both methods",
    "verify": "run one verification check and compare with its expected value",
    "report": "rebuild the comparison report of a finished run folder",
    "compare": "report two finished cases against each other",
    "validate": "run every verification check, a grid study and the paper table",
    "sweep": "run both methods over a list of Reynolds numbers",
    "doctor": "show what is installed and built (OpenFOAM, our solvers, Python packages)",
}


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}") from None
    if not 0 < value < math.inf:
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text}")
    return value


def _add_run(p: argparse.ArgumentParser) -> None:
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--re",
        type=_positive,
        metavar="N",
        help="paper case at Reynolds number N: muFluid = rhoFluid U w / N",
    )
    src.add_argument("--case", metavar="FILE", help="case file (TOML) or a name under cases/")
    src.add_argument(
        "--case-dir",
        type=Path,
        metavar="PATH",
        help="rerun a generated case (or run folder) exactly as it is on disk: "
        "./Allclean, ./Allrun, no re-rendering; the report goes into PATH",
    )
    p.add_argument("--method", choices=KEYS + ("both",), default="both")
    p.add_argument("--out", type=Path, metavar="DIR", help="run folder (default under reports/)")
    p.add_argument("--end-time", type=_positive, metavar="T", help="simulated time [s]")
    p.add_argument("--cells", type=int, nargs=2, metavar=("NX", "NY"), help="mesh cells")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override any case parameter (repeatable); see cases/*.toml",
    )
    p.add_argument("--force", action="store_true", help="replace an existing run folder")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument(
        "--watchdog",
        type=_positive,
        default=300.0,
        metavar="S",
        help="stop a solver whose log has not advanced for S seconds (default 300)",
    )


def _add_verify(p: argparse.ArgumentParser) -> None:
    from .checks.verify import CHECKS

    p.add_argument("check", choices=CHECKS)
    p.add_argument("--method", choices=KEYS, default="concentration")
    p.add_argument("--viscosity", type=_positive, metavar="MU", help="fluid viscosity [Pa s]")
    p.add_argument("--diameter", type=_positive, metavar="D", help="particle diameter [m]")
    p.add_argument(
        "--concentration",
        type=float,
        metavar="C0",
        help="particle volume fraction of the suspension",
    )
    p.add_argument(
        "--scheme",
        choices=("WENO5", "vanLeer", "upwind"),
        help="advection check: the div(phiS,C) scheme (default WENO5)",
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="work folder (default under reports/verify/)"
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _add_report(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "run_dir",
        type=Path,
        metavar="RUN_DIR",
        help="a run folder with results/ (from harness run or compare)",
    )


def _add_compare(p: argparse.ArgumentParser) -> None:
    p.add_argument("case_a", type=Path, metavar="DIR_A", help="a finished case folder")
    p.add_argument("case_b", type=Path, metavar="DIR_B", help="another finished case folder")
    p.add_argument(
        "--labels",
        nargs=2,
        metavar=("A", "B"),
        help="names in the report (default: the methods, or the folder names)",
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="report folder (default reports/compare-<time>)"
    )
    p.add_argument("--force", action="store_true", help="replace an existing report folder")


def _reynolds_list(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated numbers, got {text!r}"
        ) from None
    if not values or any(not (0 < v <= 1e7) for v in values):
        raise argparse.ArgumentTypeError(f"Reynolds numbers must be in (0, 1e7], got {text!r}")
    return sorted(set(values))


def _add_validate(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--quick", action="store_true", help="coarse grids and short times (what make test runs)"
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="output folder (default reports/validate-<time>)"
    )
    p.add_argument("--force", action="store_true", help="replace an existing output folder")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument("--watchdog", type=_positive, default=300.0, metavar="S")


def _add_sweep(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--re",
        type=_reynolds_list,
        required=True,
        metavar="LIST",
        help="comma-separated Reynolds numbers, e.g. 10,30,100,300,1000",
    )
    p.add_argument("--case", metavar="FILE", help="base case file (default: the paper case)")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override any case parameter (repeatable)",
    )
    p.add_argument("--end-time", type=_positive, metavar="T", help="simulated time [s]")
    p.add_argument("--cells", type=int, nargs=2, metavar=("NX", "NY"), help="mesh cells")
    p.add_argument(
        "--threshold",
        type=_positive,
        metavar="D",
        help="method-difference threshold for the crossover (default 0.02)",
    )
    p.add_argument(
        "--uncertainty",
        type=float,
        metavar="U",
        help="relative uncertainty of the difference (default: a grid study at the "
        "Re nearest the crossover; give 0 to skip it)",
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="output folder (default reports/sweep-<time>)"
    )
    p.add_argument("--force", action="store_true", help="replace an existing output folder")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument("--watchdog", type=_positive, default=300.0, metavar="S")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="harness",
        description="Proppant transport in a fracture slot: concentration transport vs MP-PIC "
        "(Zeng & Li 2020), on OpenFOAM. SI units everywhere.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    arguments = {
        "run": _add_run,
        "verify": _add_verify,
        "report": _add_report,
        "compare": _add_compare,
        "validate": _add_validate,
        "sweep": _add_sweep,
    }
    for name, help_text in SUBCOMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if name in arguments:
            arguments[name](p)
    return parser


def _case_from_args(args: argparse.Namespace, reynolds: float | None = None) -> Case:
    """The case of --case or the paper case at `reynolds` (default 1000), with --set,
    --end-time and --cells applied."""
    from .case.case import load_case, paper_case, parse_assignment

    if args.case:
        case = load_case(args.case)
    else:
        case = paper_case(reynolds if reynolds is not None else 1000.0)
    for text in args.set:
        name, value = parse_assignment(text)
        case.set(name, value)
    if args.end_time is not None:
        case.set("endTime", args.end_time)
        case.set("writeInterval", min(case.parameters["writeInterval"], args.end_time))
    if args.cells:
        case.set("cellsX", args.cells[0])
        case.set("cellsY", args.cells[1])
    return case.validate()


def _cmd_run(args: argparse.Namespace) -> int:
    from .run import pipeline

    if args.case_dir is not None:
        ignored = [
            flag
            for flag, value in (
                ("--end-time", args.end_time),
                ("--cells", args.cells),
                ("--set", args.set),
                ("--out", args.out),
            )
            if value
        ]
        if ignored or args.method != "both":
            raise UsageError(
                f"--case-dir reruns the case as it is on disk; edit its "
                f"dictionaries instead of {', '.join(ignored) or '--method'}"
            )
        outcome = pipeline.rerun(args.case_dir, args.quiet, args.watchdog)
    else:
        case = _case_from_args(args, args.re)
        outcome = pipeline.run(case, args.method, args.out, args.force, args.quiet, args.watchdog)
    print("\n".join(outcome.lines()))
    return 0 if outcome.ok and outcome.report else 1


def _cmd_report(args: argparse.Namespace) -> int:
    from .report.run_report import build_report

    print(build_report(args.run_dir))
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    import time

    from .case.case import REPO_ROOT
    from .report.run_report import build_report
    from .results.casedata import load
    from .results.store import write_results
    from .run.pipeline import prepare_run_dir

    a, b = load(args.case_a), load(args.case_b)
    if args.labels:
        a.label, b.label = args.labels
    elif a.label == b.label:
        a.label, b.label = _distinct_names(args.case_a, args.case_b)
    out = args.out or REPO_ROOT / "reports" / f"compare-{time.strftime('%Y%m%d-%H%M%S')}"
    out = prepare_run_dir(out, args.force)
    write_results([a, b], out, f"{a.label} vs {b.label}")
    print(build_report(out))
    return 0


def _cmd_validate(args: argparse.Namespace) -> int:
    import time

    from .case.case import REPO_ROOT
    from .checks.validate import validate
    from .run.pipeline import prepare_run_dir

    out = args.out or REPO_ROOT / "reports" / f"validate-{time.strftime('%Y%m%d-%H%M%S')}"
    out = prepare_run_dir(out, args.force)
    v, index = validate(out, quick=args.quick, quiet=args.quiet, watchdog=args.watchdog)
    for r in v.failures:
        print(
            f"FAIL {r.name}: measured {r.measured}, expected {r.expected}, "
            f"rel. error {r.rel_error} (tolerance {r.tolerance}) {r.note}"
        )
    print(
        f"validation ({v.mode}) {'passed' if v.passed else 'FAILED'}: "
        f"{len(v.rows) - len(v.failures)}/{len(v.rows)} rows ok in {v.runtime_s:.0f} s"
    )
    print(f"report: {index}")
    return 0 if v.passed else 1


def _cmd_sweep(args: argparse.Namespace) -> int:
    import time

    from .case.case import REPO_ROOT
    from .checks import study, sweep
    from .run.pipeline import prepare_run_dir

    case = _case_from_args(args)
    out = args.out or REPO_ROOT / "reports" / f"sweep-{time.strftime('%Y%m%d-%H%M%S')}"
    out = prepare_run_dir(out, args.force)
    result, index = sweep.sweep(
        case,
        args.re,
        out,
        args.quiet,
        args.watchdog,
        threshold=args.threshold or study.DIFFERENCE_THRESHOLD,
        relative_uncertainty=args.uncertainty,
    )
    print(result.table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    cross = "none in range" if result.crossover is None else f"Re {result.crossover:.3g}"
    lo, hi = result.crossover_range

    def show(v):
        return "beyond the swept range" if v is None else f"{v:.3g}"

    band = "" if lo is None and hi is None else f" (with its uncertainty: {show(lo)} to {show(hi)})"
    print(f"crossover of the method difference through {result.threshold:g}: {cross}{band}")
    print(f"report: {index}")
    return 0 if not result.failed else 1


def _distinct_names(a: Path, b: Path) -> tuple[str, str]:
    a, b = Path(a).resolve(), Path(b).resolve()
    for depth in range(1, len(a.parts)):
        na, nb = "/".join(a.parts[-depth:]), "/".join(b.parts[-depth:])
        if na != nb:
            return na, nb
    raise HarnessError(f"{a} and {b} are the same case")


def _cmd_verify(args: argparse.Namespace) -> int:
    from .checks.verify import check_module, core

    workdir = args.out or core.default_workdir(args.check, args.method)
    kwargs = {}
    if args.viscosity is not None:
        kwargs["viscosity"] = args.viscosity
    if args.check == "settling":
        if args.diameter is not None:
            kwargs["diameter"] = args.diameter
        if args.concentration is not None:
            kwargs["concentration"] = args.concentration
    if args.scheme is not None:
        if args.check != "advection":
            raise UsageError(f"--scheme applies to the advection check, not {args.check}")
        kwargs["scheme"] = args.scheme
    record = METHODS[args.method]
    if args.check not in record.checks:
        raise UsageError(
            f"`verify {args.check}` is not a check of the {record.label} "
            f"method; its checks are {', '.join(record.checks)}"
        )
    if args.check in ("mass", "gravity-current", "advection") and "viscosity" in kwargs:
        raise UsageError(f"--viscosity does not apply to the {args.check} check")
    result = check_module(args.check).run(args.method, Path(workdir), **kwargs)
    print(json.dumps(result.to_json(), indent=2) if args.json else result.summary())
    return 0 if result.passed else 1


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    try:
        if args.command is None:
            parser.print_help()
            return 2
        if extra:
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
        if args.command == "doctor":
            from . import doctor

            return doctor.main()
        commands = {
            "run": _cmd_run,
            "verify": _cmd_verify,
            "report": _cmd_report,
            "compare": _cmd_compare,
            "validate": _cmd_validate,
            "sweep": _cmd_sweep,
        }
        return commands[args.command](args)
    except HarnessError as exc:
        print(f"harness: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(
            "\nharness: interrupted; the solvers were stopped, and what they wrote is kept "
            "(rerun a case with `harness run --case-dir`)",
            file=sys.stderr,
        )
        return 130


if __name__ == "__main__":
    sys.exit(main())
