"""`harness run`: render the case for each method into one run folder, run them at the
same time, then read, measure, compare and report. Also batches (sweeps, grid studies) and
reruns of cases as they are on disk."""

from __future__ import annotations

import copy
import json
import os
import shutil
import threading
import time
from collections.abc import Callable, Hashable, Iterator, Mapping
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager, nullcontext
from contextvars import ContextVar
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import pandas as pd

from ..case.case import REPO_ROOT, Case
from ..case.methods import KEYS, METHODS, Method
from ..case.render import render_case
from ..errors import HarnessError
from ..folders import RESUMING, claim, existing, release
from ..report.run_report import build_report
from ..results.casedata import load, method_of
from ..results.ensemble import CI, Ensemble
from ..results.measure import Measured, final_row
from ..results.store import write_results
from ..toolchain import Toolchain
from .progress import ProgressDisplay
from .runner import Progress, RunResult, case_ranks, run_case
from .slurm import JOB_FILE, SlurmOptions, require_slurm, run_case_slurm

K = TypeVar("K", bound=Hashable)


def default_run_dir(case: Case) -> Path:
    return REPO_ROOT / "reports" / f"{case.name}-{time.strftime('%Y%m%d-%H%M%S')}"


@dataclass
class MethodSummary:
    """A method's outcome (every run of it: one, or an ensemble's members) and its final
    state, for the terminal."""

    method: Method
    results: list[RunResult]
    final: pd.Series | None = None
    parcels: int | None = None
    ranks: int = 1
    imbalance: dict[str, Any] | None = None

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.results)

    def lines(self) -> list[str]:
        runs = self.results
        elapsed = sum(r.elapsed for r in runs)
        status = "ok" if self.ok else next(r.status for r in runs if not r.ok)
        where = runs[0].case_dir if len(runs) == 1 else runs[0].case_dir.parent
        seeds = f", {len(runs)} seeds" if len(runs) > 1 else ""
        on = f" on {self.ranks} ranks" if self.ranks > 1 else ""
        out = [f"{self.method.key}: {status} in {elapsed:.1f} s{on}{seeds} ({where})"]
        if self.ok and self.final is not None:
            f = self.final

            def show(key: str, form: str) -> str:
                half = f.get(f"{key}{CI}")
                band = f" +- {half:{form}}" if half is not None and np.isfinite(half) else ""
                return f"{f[key]:{form}}{band}"

            parcels = f", {self.parcels} parcels" if self.parcels is not None else ""
            out.append(
                f"  t = {f['time']:g} s: proppant {show('inventory', '.4e')} m^3, max "
                f"particle fraction {show('max_fraction', '.3f')}, bank height max "
                f"{show('bank_height_max', '.4f')} m, mean {show('bank_height_mean', '.4f')} m"
                f"{parcels}"
            )
            if self.imbalance:
                out.append(
                    f"  parcel load: busiest rank / mean {self.imbalance['mean']:.2f} over the "
                    f"steps, {self.imbalance['weighted']:.2f} weighted by their parcels (worst "
                    f"step {self.imbalance['max']:.2f})" + _rebalances(self.imbalance)
                )
        for r in runs:
            if not r.ok:
                out.append("  " + r.message)
                out.extend("  | " + line for line in r.log_tail)
        return out


def _rebalances(imbalance: dict[str, Any]) -> str:
    """'; re-split by load at 1.5, 3 s' when the run stopped to be re-split, else ''."""
    times = imbalance.get("rebalanced_at") or []
    if not times:
        return ""
    return "; re-split by load at " + ", ".join(f"{t:g}" for t in times) + " s"


@dataclass
class RunOutcome:
    run_dir: Path
    summaries: list[MethodSummary]
    report: Path | None = None
    report_error: str = ""
    #: the results were written without their page (a study member)
    skipped_report: bool = False

    @property
    def ok(self) -> bool:
        return all(s.ok for s in self.summaries)

    def lines(self) -> list[str]:
        out = [line for s in self.summaries for line in s.lines()]
        if self.report:
            out.append(f"report: {self.report}")
        elif self.report_error:
            out.append(f"report not built: {self.report_error}")
        elif self.skipped_report:
            out.append(f"report: not built (a study member; harness report {self.run_dir})")
        out.append(f"run folder: {self.run_dir}")
        return out


#: Where the cases of a command run: None locally, else as Slurm jobs with these options
#: (set for a whole command by `executor()`, as `render.ranks()` sets the ranks).
EXECUTOR: ContextVar[SlurmOptions | None] = ContextVar("EXECUTOR", default=None)


@contextmanager
def executor(options: SlurmOptions | None) -> Iterator[None]:
    """Run every case inside as a Slurm job with options (None: locally)."""
    if options is not None:
        require_slurm()
    token = EXECUTOR.set(options)
    try:
        yield
    finally:
        EXECUTOR.reset(token)


#: A finished case's outcome, kept in its folder: a resumed command reads it back.
RESULT_FILE = ".harness-result.json"


def save_result(result: RunResult) -> None:
    record = {
        "status": result.status,
        "solver": result.solver,
        "elapsed": result.elapsed,
        "returncode": result.returncode,
        "message": result.message,
        "log_tail": result.log_tail,
    }
    (Path(result.case_dir) / RESULT_FILE).write_text(json.dumps(record, indent=1) + "\n")


def stored_result(case_dir: Path) -> RunResult | None:
    try:
        record = json.loads((Path(case_dir) / RESULT_FILE).read_text())
        return RunResult(
            Path(case_dir),
            str(record["solver"]),
            str(record["status"]),
            float(record["elapsed"]),
            record["returncode"],
            str(record["message"]),
            [str(line) for line in record["log_tail"]],
        )
    except (OSError, ValueError, KeyError, TypeError):
        return None


def prepare_case(case: Case, method: str, dest: Path, toolchain: Toolchain | None = None) -> Path:
    """Render case for method into dest; when resuming, a case already rendered there is
    taken as it is on disk (a half-written one is rendered again)."""
    dest = Path(dest)
    if RESUMING.get():
        if (dest / "system" / "controlDict").is_file() and (dest / "Allrun").is_file():
            return dest
        if dest.is_dir() and not dest.is_symlink():
            shutil.rmtree(dest)  # inside a folder the harness made and claimed
    return render_case(case, method, dest, toolchain)


def run_one(
    case_dir: Path,
    toolchain: Toolchain,
    watchdog: float,
    progress: Callable[[Progress], None] | None = None,
    cancel: threading.Event | None = None,
    context: tuple[SlurmOptions | None, bool] | None = None,
) -> RunResult:
    """One case on the command's executor (local or Slurm). Resuming: a case that finished
    is read back, a Slurm job still known is waited for again, anything else is cleaned
    and run again. The outcome is kept in the case folder either way. `context` is
    (executor, resuming) as the command set them, for a caller in a worker thread (a
    thread does not see the command's context variables); None reads them here."""
    slurm, resuming = context if context is not None else (EXECUTOR.get(), RESUMING.get())
    stored = stored_result(case_dir) if resuming else None
    if stored is not None and stored.ok:
        return stored
    attach = resuming and slurm is not None and stored is None and (case_dir / JOB_FILE).is_file()
    if resuming and not attach and any(case_dir.glob("log.*")):
        done = toolchain.run(["./Allclean"], cwd=case_dir)
        if done.returncode != 0:
            raise HarnessError(f"{case_dir}/Allclean failed: {done.stderr.strip()}")
    if slurm is None:
        result = run_case(
            case_dir, watchdog=watchdog, on_progress=progress, toolchain=toolchain, cancel=cancel
        )
    else:
        result = run_case_slurm(
            case_dir,
            options=slurm,
            watchdog=watchdog,
            on_progress=progress,
            toolchain=toolchain,
            cancel=cancel,
            ranks=case_ranks(case_dir, toolchain),
            attach=attach,
        )
    if result.status != "cancelled":
        save_result(result)
    return result


def parallel_jobs(n: int, ranks: int = 1) -> int:
    """Solvers to run at once: one per core (a solver on several MPI ranks takes as many),
    at most n."""
    return max(1, min(n, (os.cpu_count() or 1) // max(ranks, 1)))


def run_all(
    case_dirs: Mapping[K, Path],
    toolchain: Toolchain,
    watchdog: float,
    progress: Callable[[Progress], None] | None,
) -> dict[K, RunResult]:
    """Run each case's Allrun, as many at once as there are cores; never raises for a
    solver fault (each result says ok, failed or hung)."""
    cancel = threading.Event()
    if EXECUTOR.get() is None:
        ranks = max((case_ranks(d, toolchain) for d in case_dirs.values()), default=1)
        workers = parallel_jobs(len(case_dirs), ranks)
    else:
        # every case is a job at once: the scheduler queues them
        workers = max(len(case_dirs), 1)
    pool = ThreadPoolExecutor(max_workers=workers)

    context = (EXECUTOR.get(), RESUMING.get())  # read here: worker threads do not see them

    def one(k: K, d: Path) -> RunResult:
        return run_one(d, toolchain, watchdog, progress, cancel, context)

    futures = {k: pool.submit(one, k, d) for k, d in case_dirs.items()}
    try:
        return {k: f.result() for k, f in futures.items()}
    except BaseException:
        # Ctrl-C, or a case that could not be started (sbatch refused it): stop every
        # solver or job of the batch (each runs in its own session) and those not started
        # yet; what is already written stays on disk.
        cancel.set()
        for f in futures.values():
            f.cancel()
        raise
    finally:
        pool.shutdown(wait=True)


def _run_with_display(
    case_dirs: Mapping[K, Path], toolchain: Toolchain, watchdog: float, quiet: bool
) -> dict[K, RunResult]:
    display = None if quiet else ProgressDisplay()
    with display if display is not None else nullcontext():
        return run_all(case_dirs, toolchain, watchdog, display)


def analyse(
    case_dirs: dict[str, Path],
    results: dict[str, RunResult],
    out_dir: Path,
    title: str,
    report: bool = True,
) -> RunOutcome:
    """Read, measure, compare and report finished cases into out_dir: the cases of one
    method are its ensemble's members (one case: no ensemble). report=False writes the
    results only (a study member: `harness report` builds its page). A failure here keeps
    every computed result on disk and is reported in the outcome."""
    by_method: dict[str, list[str]] = {}
    for folder, path in case_dirs.items():
        by_method.setdefault(method_of(path).key, []).append(folder)
    summaries = {
        k: MethodSummary(METHODS[k], [results[f] for f in folders])
        for k, folders in by_method.items()
    }
    try:
        cases: list[Measured] = []
        for key, folders in by_method.items():
            members = [
                load(
                    case_dirs[f],
                    status=results[f].status,
                    message=results[f].message,
                    log_tail=results[f].log_tail,
                    runtime_s=results[f].elapsed,
                )
                for f in folders
            ]
            if len(members) == 1:
                cases.append(members[0])
            else:
                seeds = [int(m.params.get("randomSeed", 0)) for m in members]
                cases.append(Ensemble(METHODS[key].label, members, seeds))
        table = write_results(cases, out_dir, title)
        for key, data in zip(by_method, cases, strict=True):
            summaries[key].final = final_row(table, data.label) if data.ok else None
            summaries[key].parcels = data.parcels
            summaries[key].ranks = getattr(data, "ranks", 1)
            summaries[key].imbalance = getattr(data, "parcel_imbalance", None)
        if not report:
            return RunOutcome(
                Path(out_dir), list(summaries.values()), None, "", skipped_report=True
            )
        return RunOutcome(Path(out_dir), list(summaries.values()), build_report(out_dir))
    except (HarnessError, OSError, ValueError, KeyError) as exc:
        return RunOutcome(
            Path(out_dir), list(summaries.values()), None, f"{type(exc).__name__}: {exc}"
        )


def member_cases(case: Case, method: str, seeds: int) -> dict[str, Case]:
    """Folder name -> case of one method: the case as that method runs it (its own
    overrides applied), or one per seed s0 .. s0 + seeds - 1 for a Lagrangian method, s0
    the case's randomSeed (so the first member is the single run's)."""
    case = case.for_method(method)
    if seeds <= 1 or not METHODS[method].lagrangian:
        return {method: case}
    first = int(case.value("randomSeed"))
    members = {}
    for seed in range(first, first + seeds):
        member = copy.deepcopy(case)
        member.set("randomSeed", seed)
        members[f"{method}-seed{seed}"] = member
    return members


def _solvers_ready(methods: tuple[str, ...], toolchain: Toolchain) -> None:
    toolchain.require_openfoam()
    for m in methods:
        toolchain.solver(METHODS[m].solver)  # a clear error naming `make setup` if not built


def _title(case: Case) -> str:
    return f"{case.name}: Re = {case.reynolds:.4g}"


def render(
    case: Case,
    method: str = "both",
    out: Path | None = None,
    force: bool = False,
    seeds: int = 1,
) -> dict[str, Path]:
    """Write the OpenFOAM cases of a run folder and stop: folder name -> case folder,
    each run with its ./Allrun (or `harness run --case-dir`)."""
    toolchain = Toolchain.locate()
    methods = KEYS if method == "both" else (method,)
    case.validate(methods)
    run_dir = claim(out or default_run_dir(case), force)
    try:
        return {
            folder: prepare_case(member, m, run_dir / folder, toolchain)
            for m in methods
            for folder, member in member_cases(case, m, seeds).items()
        }
    finally:
        release(run_dir)


def run(
    case: Case,
    method: str = "both",
    out: Path | None = None,
    force: bool = False,
    quiet: bool = False,
    watchdog: float = 300.0,
    seeds: int = 1,
) -> RunOutcome:
    """Both methods (or one) of a case into one run folder; with seeds > 1 MP-PIC runs once
    per seed and reports the ensemble."""
    toolchain = Toolchain.locate()
    methods = KEYS if method == "both" else (method,)
    _solvers_ready(methods, toolchain)
    case.validate(methods)
    run_dir = claim(out or default_run_dir(case), force)
    try:
        case_dirs = {
            folder: prepare_case(member, m, run_dir / folder, toolchain)
            for m in methods
            for folder, member in member_cases(case, m, seeds).items()
        }
        results = _run_with_display(case_dirs, toolchain, watchdog, quiet)
        return analyse(case_dirs, results, run_dir, _title(case))
    finally:
        release(run_dir)


def run_batch(
    cases: dict[str, Case],
    out_dir: Path,
    quiet: bool = True,
    watchdog: float = 300.0,
    methods: tuple[str, ...] = KEYS,
    seeds: int = 1,
    report: bool = True,
) -> dict[str, RunOutcome]:
    """Several cases (sweeps, grid studies): each into out_dir/<key>/ (replaced), every
    solver of the batch in one queue with one per core, then each folder analysed (and
    reported, unless report=False)."""
    toolchain = Toolchain.locate()
    _solvers_ready(methods, toolchain)
    jobs: dict[tuple[str, str], Path] = {}
    for case in cases.values():
        case.validate(methods)
    folders = [claim(Path(out_dir) / key, force=True, command="batch") for key in cases]
    try:
        for folder, case in zip(folders, cases.values(), strict=True):
            for m in methods:
                for name, member in member_cases(case, m, seeds).items():
                    jobs[(folder.name, name)] = prepare_case(member, m, folder / name, toolchain)
        results = _run_with_display(jobs, toolchain, watchdog, quiet)
        return {
            key: analyse(
                {name: path for (k, name), path in jobs.items() if k == key},
                {name: r for (k, name), r in results.items() if k == key},
                Path(out_dir) / key,
                _title(case),
                report,
            )
            for key, case in cases.items()
        }
    finally:
        for folder in folders:
            release(folder)


def cases_in(path: Path) -> dict[str, Path]:
    """The harness cases in a folder, by folder name: the folder itself, or the case
    subfolders of a run folder (several of one method: an ensemble's members)."""
    path = Path(path)
    if (path / "system" / "controlDict").is_file():
        method_of(path)  # one of ours
        return {path.name: path}
    subfolders = (
        sorted(p for p in path.iterdir() if (p / "system" / "controlDict").is_file())
        if path.is_dir()
        else []
    )
    found = {sub.name: sub for sub in subfolders if method_of(sub)}
    if not found:
        raise HarnessError(f"{path} is neither an OpenFOAM case nor a run folder of cases")
    return found


def rerun(path: Path, quiet: bool = False, watchdog: float = 300.0) -> RunOutcome:
    """Rerun generated cases exactly as they are on disk (./Allclean, then ./Allrun; nothing
    is re-rendered) and report on them in that folder."""
    toolchain = Toolchain.locate()
    toolchain.require_openfoam()
    path = existing(path, "case folder")
    try:
        case_dirs = cases_in(path)
        for case_dir in case_dirs.values():
            if (case_dir / "Allclean").is_file():
                done = toolchain.run(["./Allclean"], cwd=case_dir)
                if done.returncode != 0:
                    raise HarnessError(f"{case_dir}/Allclean failed: {done.stderr.strip()}")
        results = _run_with_display(case_dirs, toolchain, watchdog, quiet)
        return analyse(case_dirs, results, Path(path), f"{Path(path).name} (rerun)")
    finally:
        release(path)
