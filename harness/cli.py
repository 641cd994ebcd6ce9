"""The `harness` command: parses arguments and calls the pipeline; no physics here."""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
import signal
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .case.methods import KEYS, METHODS
from .errors import HarnessError, Interrupted, UsageError

if TYPE_CHECKING:
    from .case.case import Case
    from .run.slurm import SlurmOptions

SUBCOMMANDS = {
    "run": "render, mesh and run a case with one or both methods",
    "render": "write a case's OpenFOAM folders (both methods or one) and stop",
    "verify": "run one verification check and compare with its expected value",
    "report": "rebuild the comparison report of a finished run folder",
    "compare": "report two finished cases against each other",
    "validate": "run every verification check, a grid study and the paper table",
    "sweep": "run both methods over a list of Reynolds numbers",
    "export": "write a finished run's fields as a ParaView time series (vtu + pvd, or xdmf)",
    "doctor": "show what is installed and built (OpenFOAM, our solvers, Python packages)",
}


def _number_flag(
    convert: Callable[[str], float], allowed: Callable[[float], bool], what: str
) -> Callable[[str], Any]:
    """An argparse type: text converted, then checked; the messages say what is expected."""

    def parse(text: str) -> Any:
        try:
            value = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if not allowed(value):
            raise argparse.ArgumentTypeError(f"must be {what}, got {text}")
        return value

    return parse


_positive = _number_flag(float, lambda v: 0 < v < math.inf, "a finite number > 0")
_non_negative = _number_flag(float, lambda v: 0 <= v < math.inf, "a finite number >= 0")
_fraction = _number_flag(float, lambda v: 0 < v < 1, "a volume fraction in (0, 1)")
_cells = _number_flag(int, lambda v: v >= 1, "a whole number of cells, at least 1")
#: An ensemble's size: each member is a full MP-PIC run.
MAX_SEEDS = 100
_seeds = _number_flag(
    int, lambda v: 1 <= v <= MAX_SEEDS, f"a whole number of seeds from 1 to {MAX_SEEDS}"
)


def _add_np(p: argparse.ArgumentParser) -> None:
    from .case.parameters import PARAMETERS

    spec = PARAMETERS["numberOfSubdomains"]
    low, high = int(spec.low or 1), int(spec.high or 1)
    p.add_argument(
        "--np",
        type=_number_flag(int, lambda v: low <= v <= high, f"a whole number from {low} to {high}"),
        metavar="N",
        help="run every solver on N MPI ranks (numberOfSubdomains; Allrun decomposes, runs "
        "mpirun -np N and reconstructs); a case narrower than N columns gets one rank per "
        "column. Rule: N = cores / cases running at once, and at least ~2,000 cells or "
        "~5,000 parcels per rank",
    )


def _add_executor(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("where the cases run")
    g.add_argument(
        "--executor",
        choices=("local", "slurm"),
        default="local",
        help="local: one solver per core on this machine (default); slurm: each case a "
        "Slurm job (sbatch.sh next to its Allrun), the harness waits for them",
    )
    g.add_argument(
        "--resume",
        type=Path,
        metavar="RUN_DIR",
        help="go on with an interrupted command's output folder (give the same command, "
        "--resume instead of --out): finished cases are read back, Slurm jobs still known "
        "are waited for again, the rest run again",
    )
    g.add_argument(
        "--slurm-config",
        type=Path,
        metavar="FILE",
        help="a TOML file with a [slurm] table (partition, time, account, sbatch_options, "
        "setup_commands); the flags below override its values, their lists add to its lists",
    )
    g.add_argument("--partition", metavar="NAME", help="Slurm partition (default: the cluster's)")
    g.add_argument(
        "--time", metavar="LIMIT", help="Slurm time limit of each job, e.g. 30, 2:00:00, 1-0"
    )
    g.add_argument("--account", metavar="NAME", help="Slurm account to charge")
    g.add_argument(
        "--sbatch-option",
        action="append",
        default=[],
        metavar="--NAME[=VALUE]",
        help="any other sbatch option for each job (repeatable), e.g. --sbatch-option=--qos=long",
    )
    g.add_argument(
        "--setup-command",
        action="append",
        default=[],
        metavar="COMMAND",
        help="a command each job runs before ./Allrun (repeatable), e.g. "
        "--setup-command 'module load openmpi'",
    )


def _slurm_options(args: argparse.Namespace) -> SlurmOptions | None:
    """The Slurm options of a command's flags (None: run locally); Slurm flags without
    --executor slurm are refused rather than ignored."""
    if getattr(args, "executor", "local") != "slurm":
        given = [
            flag
            for flag, value in (
                ("--partition", getattr(args, "partition", None)),
                ("--time", getattr(args, "time", None)),
                ("--account", getattr(args, "account", None)),
                ("--sbatch-option", getattr(args, "sbatch_option", None)),
                ("--setup-command", getattr(args, "setup_command", None)),
                ("--slurm-config", getattr(args, "slurm_config", None)),
            )
            if value
        ]
        if given:
            raise UsageError(f"{', '.join(given)} only apply with --executor slurm")
        return None
    from .run.slurm import SlurmOptions, config_options

    try:
        base = config_options(args.slurm_config) if args.slurm_config else SlurmOptions()
        return SlurmOptions(
            partition=args.partition or base.partition,
            time=args.time or base.time,
            account=args.account or base.account,
            extra=(*base.extra, *args.sbatch_option),
            setup=(*base.setup, *args.setup_command),
        )
    except HarnessError as exc:
        raise UsageError(str(exc)) from None


def _resume_target(args: argparse.Namespace) -> bool:
    """--resume DIR: the command writes into DIR again, keeping what it holds (refused with
    --out or --force, and for a folder the harness did not make)."""
    target = getattr(args, "resume", None)
    if target is None:
        return False
    from .folders import existing, is_marked

    if args.out is not None or getattr(args, "force", False):
        raise UsageError("--resume RUN_DIR writes into RUN_DIR: leave out --out and --force")
    folder = existing(target, "run folder")
    if not is_marked(folder):
        raise UsageError(f"--resume {folder}: not a folder the harness made")
    args.out = folder
    return True


def _add_run(p: argparse.ArgumentParser, runs: bool = True) -> None:
    """The flags of `run`; `render` takes those that shape the case (runs=False)."""
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--re",
        type=_positive,
        metavar="N",
        help="paper case at Reynolds number N: muFluid = rhoFluid U w / N, applied after "
        "--set (1e-3 to 1e6 for the paper's rhoFluid, U and w: muFluid's range)",
    )
    src.add_argument("--case", metavar="FILE", help="case file (TOML) or a name under cases/")
    if runs:
        src.add_argument(
            "--case-dir",
            type=Path,
            metavar="PATH",
            help="rerun a generated case (or run folder) exactly as it is on disk: "
            "./Allclean, ./Allrun, no re-rendering; the report goes into PATH",
        )
    p.add_argument("--method", choices=KEYS + ("both",), default="both")
    p.add_argument("--out", type=Path, metavar="DIR", help="run folder (default under reports/)")
    p.add_argument(
        "--end-time",
        type=_positive,
        metavar="T",
        help="simulated time [s] (sets endTime; lowers writeInterval to T if it is longer)",
    )
    p.add_argument("--cells", type=_cells, nargs=2, metavar=("NX", "NY"), help="mesh cells")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override any case parameter (repeatable); see constant/caseParameters",
    )
    p.add_argument(
        "--seeds",
        type=_seeds,
        default=1,
        metavar="N",
        help="run MP-PIC N times with the random seeds randomSeed .. randomSeed + N - 1 "
        "(randomSeed 0 unless set) and report each metric as the mean and its 95 %% "
        "confidence interval",
    )
    p.add_argument("--force", action="store_true", help="replace an existing run folder")
    _add_np(p)
    if runs:
        _add_executor(p)
        p.add_argument("--quiet", action="store_true", help="no progress display")
        p.add_argument(
            "--watchdog",
            type=_positive,
            default=300.0,
            metavar="S",
            help="stop a solver whose log has not advanced for S seconds (default 300)",
        )


def _add_render(p: argparse.ArgumentParser) -> None:
    _add_run(p, runs=False)


def _add_verify(p: argparse.ArgumentParser) -> None:
    from .case.parameters import PARAMETERS
    from .checks.verify import CHECKS

    p.add_argument("check", choices=CHECKS)
    p.add_argument("--method", choices=KEYS, default="concentration")
    p.add_argument("--viscosity", type=_positive, metavar="MU", help="fluid viscosity [Pa s]")
    p.add_argument("--diameter", type=_positive, metavar="D", help="particle diameter [m]")
    p.add_argument(
        "--concentration",
        type=_fraction,
        metavar="C0",
        help="particle volume fraction of the suspension (below closePacking)",
    )
    p.add_argument(
        "--classes",
        metavar="D:RHO:C,...",
        help="settling check: several proppant classes, each diameter [m]:density "
        "[kg/m^3]:concentration (volume fraction), comma-separated (concentration "
        "method)",
    )
    p.add_argument(
        "--friction",
        choices=tuple(PARAMETERS["wallFrictionLaw"].choices),
        help="hele-shaw check: the wall friction law (default laminar)",
    )
    p.add_argument(
        "--gap-reynolds",
        type=_positive,
        metavar="RE",
        help="hele-shaw check: the gap Reynolds number rho U w / mu of the flow (sets "
        "the inlet speed; default: the paper's 0.2 m/s)",
    )
    p.add_argument(
        "--aperture-profile",
        choices=("uniform", "linear"),
        help="hele-shaw check: uniform slot (default) or one tapering linearly along the "
        "flow from the aperture to --aperture-end",
    )
    p.add_argument(
        "--aperture-end",
        type=_positive,
        metavar="W",
        help="hele-shaw check: the tapering slot's aperture at the outlet [m] (default half "
        "the inlet's)",
    )
    p.add_argument(
        "--scheme",
        choices=("WENO5", "vanLeer", "upwind"),
        help="advection check: the div(phiS,C) scheme (default WENO5)",
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="work folder (default under reports/verify/)"
    )
    p.add_argument("--force", action="store_true", help="replace an existing work folder")
    _add_np(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _add_run_dir(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "run_dir",
        type=Path,
        metavar="RUN_DIR",
        help="a run folder with results/ (from harness run or compare)",
    )


def _add_report(p: argparse.ArgumentParser) -> None:
    _add_run_dir(p)
    p.add_argument(
        "--json",
        action="store_true",
        help="print the run's summary (results/summary.json: final metrics, run facts; "
        "schema in harness/results/summary.schema.json) instead of rebuilding the report",
    )


def _add_export(p: argparse.ArgumentParser) -> None:
    _add_run_dir(p)
    p.add_argument(
        "--format",
        # checked by results/export.py, which declares the formats (a usage error)
        default="vtu",
        help="vtu: one .vtu per time and a .pvd collection (default); xdmf: one .xdmf file",
    )
    p.add_argument("--out", type=Path, metavar="DIR", help="export folder (default RUN_DIR/export)")
    p.add_argument("--force", action="store_true", help="replace an export folder an export made")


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
    if not values or any(not (0 < v < math.inf) for v in values):
        raise argparse.ArgumentTypeError(
            f"Reynolds numbers must be finite numbers > 0, got {text!r}"
        )
    return sorted(set(values))


def _add_validate(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--quick", action="store_true", help="coarse grids and short times (what make test runs)"
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="output folder (default reports/validate-<time>)"
    )
    p.add_argument(
        "--seeds",
        type=_seeds,
        default=None,
        metavar="N",
        help="MP-PIC seeds of the paper runs (default 5, --quick 2): their metrics and the "
        "method difference get 95 %% confidence intervals",
    )
    p.add_argument("--force", action="store_true", help="replace an existing output folder")
    _add_np(p)
    _add_executor(p)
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
    p.add_argument("--cells", type=_cells, nargs=2, metavar=("NX", "NY"), help="mesh cells")
    p.add_argument(
        "--threshold",
        type=_positive,
        metavar="D",
        help="method-difference threshold for the crossover (default 0.02)",
    )
    p.add_argument(
        "--uncertainty",
        type=_non_negative,
        metavar="U",
        help="relative uncertainty of the difference (default: a grid study at the "
        "Re nearest the crossover; give 0 to skip it)",
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="output folder (default reports/sweep-<time>)"
    )
    p.add_argument(
        "--seeds",
        type=_seeds,
        default=1,
        metavar="N",
        help="MP-PIC N times per Re (seeds randomSeed .. randomSeed + N - 1): the "
        "difference's 95 %% confidence interval joins the crossover's uncertainty",
    )
    p.add_argument("--force", action="store_true", help="replace an existing output folder")
    _add_np(p)
    _add_executor(p)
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
        "render": _add_render,
        "verify": _add_verify,
        "report": _add_report,
        "compare": _add_compare,
        "export": _add_export,
        "validate": _add_validate,
        "sweep": _add_sweep,
    }
    for name, help_text in SUBCOMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if name in arguments:
            arguments[name](p)
    return parser


def _case_from_args(args: argparse.Namespace, reynolds: float | None = None) -> Case:
    """The case of --case or the paper case, with --set, --cells, --end-time and --re in
    the order Overrides documents; notes on what a flag changed go to stderr."""
    from .case.case import Overrides, build_case

    overrides = Overrides(
        reynolds=reynolds,
        assignments=list(args.set),
        end_time=args.end_time,
        cells=tuple(args.cells) if args.cells else None,
    )
    case, notes = build_case(args.case, overrides)
    for note in notes:
        print(f"harness: note: {note}", file=sys.stderr)
    return case


def _default_out(kind: str) -> Path:
    import time

    from .case.case import REPO_ROOT

    return REPO_ROOT / "reports" / f"{kind}-{time.strftime('%Y%m%d-%H%M%S')}"


def _check_seeds(case: Any, methods: tuple[str, ...], seeds: int) -> None:
    """--seeds N needs a Lagrangian method, and every member's randomSeed in its range."""
    if seeds == 1:
        return
    if not any(METHODS[m].lagrangian for m in methods):
        raise UsageError(
            f"--seeds {seeds}: only MP-PIC has random seeds; --method {methods[0]} runs once"
        )
    from .case.parameters import PARAMETERS

    last = int(case.value("randomSeed")) + seeds - 1
    spec = PARAMETERS["randomSeed"]
    if spec.high is not None and last > spec.high:
        raise HarnessError(
            f"--seeds {seeds} from randomSeed {int(case.value('randomSeed'))} reaches seed "
            f"{last}, outside randomSeed's range {spec.describe_range()}"
        )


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
                ("--force", args.force),
                ("--seeds", args.seeds != 1),
                ("--np", args.np),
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
        from . import api

        case = _case_from_args(args, args.re)
        methods = KEYS if args.method == "both" else (args.method,)
        case.validate(methods)
        _check_seeds(case, methods, args.seeds)
        result = api.simulate(
            case,
            args.out,
            method=args.method,
            seeds=args.seeds,
            force=args.force,
            quiet=args.quiet,
            watchdog=args.watchdog,
        )
        assert result.outcome is not None  # a run, not a folder read back
        outcome = result.outcome
    print("\n".join(outcome.lines()))
    return 0 if outcome.ok and outcome.report else 1


def _cmd_render(args: argparse.Namespace) -> int:
    from .run import pipeline

    case = _case_from_args(args, args.re)
    methods = KEYS if args.method == "both" else (args.method,)
    case.validate(methods)
    _check_seeds(case, methods, args.seeds)
    folders = pipeline.render(case, args.method, args.out, args.force, args.seeds)
    for path in folders.values():
        print(path)
    first = next(iter(folders.values()))
    print(
        f"run each with its ./Allrun (plain OpenFOAM), or all of them and the report with "
        f"harness run --case-dir {first.parent}",
        file=sys.stderr,
    )
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from .folders import existing

    run_dir = existing(args.run_dir)
    if args.json:
        from .results.store import load_summary, summary_json

        print(summary_json(load_summary(run_dir / "results")))
        return 0
    from .report.run_report import build_report

    print(build_report(run_dir))
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    from .folders import claim
    from .report.run_report import build_report
    from .results.casedata import load
    from .results.measure import check_comparable
    from .results.store import write_results

    a, b = load(args.case_a), load(args.case_b)
    if args.labels:
        a.label, b.label = args.labels
    elif a.label == b.label:
        a.label, b.label = _distinct_names(args.case_a, args.case_b)
    check_comparable(a, b)  # before anything is written
    out = claim(args.out or _default_out("compare"), args.force, "compare", "report folder")
    write_results([a, b], out, f"{a.label} vs {b.label}")
    print(build_report(out))
    failed = [c for c in (a, b) if not c.ok]
    for c in failed:
        print(f"harness: {c.label} ({c.case_dir}) has no results: {c.message}", file=sys.stderr)
    return 1 if failed else 0


def _cmd_export(args: argparse.Namespace) -> int:
    from .results.export import export

    print(export(args.run_dir, args.format, args.out, args.force))
    return 0


def _cmd_validate(args: argparse.Namespace) -> int:
    from .checks.validate import validate
    from .folders import claim

    out = claim(args.out or _default_out("validate"), args.force, "validate", "output folder")
    v, index = validate(
        out, quick=args.quick, quiet=args.quiet, watchdog=args.watchdog, seeds=args.seeds
    )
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
    from .case.case import parse_assignment
    from .checks import study, sweep
    from .folders import claim

    if any(parse_assignment(text)[0] == "muFluid" for text in args.set):
        raise UsageError(
            "a sweep sets muFluid from each Reynolds number of --re; --set muFluid does not apply"
        )
    case = _case_from_args(args)
    for re in args.re:  # every Re of the sweep must be a valid case, before anything runs
        probe = copy.deepcopy(case)
        probe.set_reynolds(re)
        probe.validate()
    _check_seeds(case, KEYS, args.seeds)
    out = claim(args.out or _default_out("sweep"), args.force, "sweep", "output folder")
    result, index = sweep.sweep(
        case,
        args.re,
        out,
        args.quiet,
        args.watchdog,
        threshold=args.threshold or study.DIFFERENCE_THRESHOLD,
        relative_uncertainty=args.uncertainty,
        seeds=args.seeds,
    )
    print(result.table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    cross = "none in range" if result.crossover is None else f"Re {result.crossover:.3g}"
    lo, hi = result.crossover_range

    def show(v: float | None) -> str:
        return "beyond the swept range" if v is None else f"{v:.3g}"

    band = "" if lo is None and hi is None else f" (with its uncertainty: {show(lo)} to {show(hi)})"
    print(f"crossover of the method difference through {result.threshold:g}: {cross}{band}")
    if result.failed:
        print(
            "no comparison at Re "
            + ", ".join(f"{r:g}" for r in result.failed)
            + ": a method failed or hung (see each Re's report)"
        )
    print(f"report: {index}")
    return 0 if not result.failed else 1


def _distinct_names(a: Path, b: Path) -> tuple[str, str]:
    a, b = Path(a).resolve(), Path(b).resolve()
    for depth in range(1, len(a.parts)):
        na, nb = "/".join(a.parts[-depth:]), "/".join(b.parts[-depth:])
        if na != nb:
            return na, nb
    raise HarnessError(f"{a} and {b} are the same case")


def _verify_options(args: argparse.Namespace) -> dict[str, float | str]:
    """The check's options from the flags, each checked against what the check's case
    allows, with the flag's name in the message."""
    from .case.case import paper_case
    from .case.parameters import PARAMETERS

    base = paper_case(1000)
    record = METHODS[args.method]
    if args.check not in record.checks:
        raise UsageError(
            f"`verify {args.check}` is not a check of the {record.label} "
            f"method; its checks are {', '.join(record.checks)}"
        )
    options: dict[str, float | str] = {}
    takes = {
        "viscosity": ("hele-shaw", "settling", "sedimentation", "rest"),
        "diameter": ("settling", "sedimentation"),
        "concentration": ("settling", "sedimentation"),
        "classes": ("settling",),
        "scheme": ("advection",),
        "friction": ("hele-shaw",),
        "gap_reynolds": ("hele-shaw",),
        "aperture_profile": ("hele-shaw",),
        "aperture_end": ("hele-shaw",),
    }
    for flag, checks in takes.items():
        value = getattr(args, flag)
        if value is None:
            continue
        if args.check not in checks:
            raise UsageError(
                f"--{flag.replace('_', '-')} does not apply to the {args.check} check (it "
                f"is an option of: {', '.join(checks)})"
            )
        options[flag] = value
    if "gap_reynolds" in options:
        speed_spec = PARAMETERS["inletVelocity"]
        mu_value = float(options.get("viscosity", base.value("muFluid")))
        speed = (
            float(options["gap_reynolds"])
            * mu_value
            / (base.value("rhoFluid") * base.value("aperture"))
        )
        top = float(speed_spec.high)  # type: ignore[arg-type]
        if speed > top:
            most = top * base.value("rhoFluid") * base.value("aperture") / mu_value
            raise HarnessError(
                f"--gap-reynolds {options['gap_reynolds']:g} needs an inlet speed of "
                f"{speed:.3g} m/s at muFluid {mu_value:g} Pa s, above inletVelocity's "
                f"range {speed_spec.describe_range()}: at most {most:.3g}"
            )
    if "aperture_end" in options:
        if options.get("aperture_profile") != "linear":
            raise UsageError("--aperture-end needs --aperture-profile linear")
        w_spec = PARAMETERS["apertureEnd"]
        w_end = float(options["aperture_end"])
        grain = base.value("dParticle")
        if not (max(float(w_spec.low), grain) < w_end <= float(w_spec.high)):  # type: ignore[arg-type]
            raise HarnessError(
                f"--aperture-end {w_end:g} m must be above the grain diameter dParticle = "
                f"{grain:g} m and within apertureEnd's range {w_spec.describe_range()}"
            )
    mu = PARAMETERS["muFluid"]
    if "viscosity" in options and not mu.low <= float(options["viscosity"]) <= mu.high:  # type: ignore[operator]
        raise HarnessError(
            f"--viscosity {options['viscosity']:g} is outside the allowed range "
            f"{mu.describe_range()}"
        )
    aperture = base.value("aperture")
    d = PARAMETERS["dParticle"]
    if "diameter" in options and not d.low <= float(options["diameter"]) < aperture:  # type: ignore[operator]
        raise HarnessError(
            f"--diameter {options['diameter']:g} m must be in [{d.low:g}, "
            f"aperture = {aperture:g}) m"
        )
    packing = base.value("closePacking")
    band = packing - base.value("packingCutoffWidth")
    if "concentration" in options and not float(options["concentration"]) <= band:
        raise HarnessError(
            f"--concentration {options['concentration']:g} must be at most closePacking - "
            f"packingCutoffWidth = {band:g}: above it (the packing band, up to closePacking "
            f"= {packing:g}) the particles pack rather than settle"
        )
    if "classes" in options:
        from .case.proppants import check_classes

        classes, total = _classes(options)
        check_classes(classes, "--classes")
        for flag in ("diameter", "concentration"):
            if flag in options:
                raise UsageError(f"--{flag} and --classes: the classes give each its own")
        if total > band:
            raise HarnessError(
                f"--classes: the concentrations sum to {total:g}; the total must be at most "
                f"closePacking - packingCutoffWidth = {band:g}"
            )
        for k, c in enumerate(classes):
            if c.diameter >= aperture:
                raise HarnessError(
                    f"--classes: class {k + 1} diameter {c.diameter:g} m must be below the "
                    f"aperture {aperture:g} m"
                )
    return options


def _classes(options: dict[str, float | str]) -> tuple[list[Any], float]:
    from .case.proppants import parse_class_concentrations

    return parse_class_concentrations(str(options["classes"]), "--classes")


def _cmd_verify(args: argparse.Namespace) -> int:
    from .checks.verify import check_module, core
    from .folders import claim

    options = _verify_options(args)
    workdir = claim(
        args.out or core.default_workdir(args.check, args.method),
        args.force,
        "verify",
        "work folder",
    )
    if "classes" in options:
        from .checks.verify import class_settling

        classes, total = _classes(options)
        result = class_settling.run(
            args.method, workdir, classes, total, float(options.get("viscosity", 1e-3))
        )
    else:
        result = check_module(args.check).run(args.method, workdir, **options)
    print(json.dumps(result.to_json(), indent=2) if args.json else result.summary())
    return 0 if result.passed else 1


COMMANDS = {
    "run": _cmd_run,
    "render": _cmd_render,
    "verify": _cmd_verify,
    "report": _cmd_report,
    "compare": _cmd_compare,
    "export": _cmd_export,
    "validate": _cmd_validate,
    "sweep": _cmd_sweep,
}


def _note_once() -> Callable[[str], None]:
    """A note to stderr, each text once (a sweep renders many cases alike)."""
    said: set[str] = set()

    def note(text: str) -> None:
        if text not in said:
            said.add(text)
            print(f"harness: note: {text}", file=sys.stderr)

    return note


def _on_signal(signum: int, frame: object) -> None:
    raise Interrupted(signum)


def _internal_error(exc: BaseException) -> int:
    """An error that is the harness's own fault: say so, keep the traceback in a file."""
    import tempfile
    import traceback

    with tempfile.NamedTemporaryFile(
        "w", prefix="harness-error-", suffix=".log", delete=False
    ) as log:
        traceback.print_exception(exc, file=log)
    print(
        f"harness: internal error (a bug in the harness, not in your input): "
        f"{type(exc).__name__}: {exc}; the traceback is in {log.name}",
        file=sys.stderr,
    )
    return 70


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    if extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    # SIGTERM (timeout, a CI cancel) and SIGHUP stop the solvers as Ctrl-C does.
    previous = {s: signal.signal(s, _on_signal) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        if args.command == "doctor":
            from . import doctor

            return doctor.main()
        from .case.render import ranks
        from .folders import resuming
        from .run.pipeline import executor

        with (
            ranks(getattr(args, "np", None), _note_once()),
            executor(_slurm_options(args)),
            resuming(_resume_target(args)),
        ):
            return COMMANDS[args.command](args)
    except HarnessError as exc:
        print(f"harness: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt as exc:
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        name = signal.Signals(signum).name
        print(
            f"\nharness: stopped by {name}; the solvers were stopped, and what they wrote is "
            "kept (rerun a case with `harness run --case-dir`)",
            file=sys.stderr,
        )
        return 128 + int(signum)
    except BrokenPipeError:
        # whoever read our output stopped (`| head`): not a failure of ours; stdout goes to
        # /dev/null so that the interpreter's last flush does not fail again
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + int(signal.SIGPIPE)
    except Exception as exc:
        return _internal_error(exc)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


if __name__ == "__main__":
    sys.exit(main())
