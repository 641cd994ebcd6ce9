"""`harness run`: render the case for each method into one run folder, run, summarise."""

from __future__ import annotations

import os
import shutil
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from . import metrics
from .config import REPO_ROOT, Case
from .errors import HarnessError
from .openfoam import Toolchain
from .render import SOLVERS, render_case
from .runner import Progress, RunResult, run_case


def default_run_dir(case: Case) -> Path:
    return REPO_ROOT / "reports" / f"{case.name}-{time.strftime('%Y%m%d-%H%M%S')}"


def prepare_run_dir(path: Path, force: bool) -> Path:
    path = Path(path)
    if path.exists() and any(path.iterdir()):
        if not force:
            raise HarnessError(f"{path} exists and is not empty; use --force to replace it")
        shutil.rmtree(path)
    path.mkdir(parents=True, exist_ok=True)
    return path


class ProgressPrinter:
    """One status line per solver; on a terminal all lines are redrawn in place (solvers run
    at the same time), otherwise a line is printed at every tenth of a run."""

    def __init__(self, stream=sys.stderr, width: int = 30):
        self.stream = stream
        self.width = width
        self.tty = stream.isatty()
        self._lines: dict[str, str] = {}
        self._drawn = 0
        self._last_decile: dict[str, int] = {}
        self._lock = threading.Lock()

    def line(self, p: Progress) -> str:
        filled = int(round(p.fraction * self.width))
        bar = "#" * filled + "." * (self.width - filled)
        remaining = f"{p.remaining:.0f} s" if p.remaining is not None else "?"
        return (f"{p.solver:28s} [{bar}] {100 * p.fraction:5.1f}%  t = {p.sim_time:.4g}/"
                f"{p.end_time:g} s  elapsed {p.elapsed:.0f} s  remaining {remaining}")

    def __call__(self, p: Progress) -> None:
        with self._lock:
            text = self.line(p)
            if self.tty:
                self._lines[p.solver] = text
                up = f"\x1b[{self._drawn}F" if self._drawn else ""
                self.stream.write(up + "".join(f"\x1b[2K{t}\n" for t in self._lines.values()))
                self._drawn = len(self._lines)
            else:
                decile = int(p.fraction * 10)
                if self._last_decile.get(p.solver) != decile:
                    self._last_decile[p.solver] = decile
                    self.stream.write(text + "\n")
            self.stream.flush()


@dataclass
class MethodSummary:
    method: str
    result: RunResult
    final_time: str = ""
    inventory: float = float("nan")
    c_max: float = float("nan")
    bank_height_max: float = float("nan")
    bank_height_mean: float = float("nan")
    parcels: int | None = None

    def lines(self) -> list[str]:
        r = self.result
        out = [f"{self.method}: {r.status} in {r.elapsed:.1f} s ({r.case_dir})"]
        if r.ok:
            parcels = f", {self.parcels} parcels" if self.parcels is not None else ""
            out.append(f"  t = {self.final_time} s: proppant {self.inventory:.4e} m^3, max "
                       f"particle fraction {self.c_max:.3f}, bank height max "
                       f"{self.bank_height_max:.4f} m, mean {self.bank_height_mean:.4f} m{parcels}")
        else:
            out.append("  " + r.message)
            out.extend("  | " + line for line in r.log_tail[-15:])
        return out


def summarise(result: RunResult, data) -> MethodSummary:
    """The final state of a finished case, from its loaded fields (compare.CaseData)."""
    s = MethodSummary(data.method, result)
    if not (result.ok and data.ok):
        return s
    last = data.times[-1]
    c = data.fractions[last]
    bank = metrics.bank_height_profile(c, data.grid, float(data.params["closePacking"]))
    s.final_time = last
    s.inventory = metrics.inventory(c, data.grid, data.aperture)
    s.parcels = data.parcels
    s.c_max = float(c.max())
    s.bank_height_max = float(bank.max())
    s.bank_height_mean = float(bank.mean())
    return s


def parallel_jobs(n: int) -> int:
    """Solvers to run at once: one per core, at most n."""
    return max(1, min(n, os.cpu_count() or 1))


def run_all(case_dirs: dict[str, Path], toolchain: Toolchain, watchdog: float,
            progress: ProgressPrinter | None) -> dict[str, RunResult]:
    """Run each case's Allrun, as many at once as there are cores; never raises for a
    solver fault (each result says ok, failed or hung)."""
    cancel = threading.Event()
    pool = ThreadPoolExecutor(max_workers=parallel_jobs(len(case_dirs)))
    futures = {m: pool.submit(run_case, d, watchdog=watchdog, on_progress=progress,
                              toolchain=toolchain, cancel=cancel)
               for m, d in case_dirs.items()}
    try:
        return {m: f.result() for m, f in futures.items()}
    except KeyboardInterrupt:
        # Ctrl-C: stop every solver of the batch (each runs in its own session) and
        # those not started yet; what is already written stays on disk.
        cancel.set()
        for f in futures.values():
            f.cancel()
        raise
    finally:
        pool.shutdown(wait=True)


@dataclass
class RunOutcome:
    run_dir: Path
    summaries: list[MethodSummary]
    report: Path | None = None
    report_error: str = ""

    @property
    def ok(self) -> bool:
        return all(s.result.ok for s in self.summaries)

    def lines(self) -> list[str]:
        out = [line for s in self.summaries for line in s.lines()]
        if self.report:
            out.append(f"report: {self.report}")
        elif self.report_error:
            out.append(f"report not built: {self.report_error}")
        out.append(f"run folder: {self.run_dir}")
        return out


def analyse(case_dirs: dict[str, Path], results: dict[str, RunResult], out_dir: Path,
            title: str) -> RunOutcome:
    """Read, measure, compare and report finished cases into out_dir; a failure here keeps
    every computed result on disk and is reported in the outcome."""
    from . import compare, report

    summaries = {m: MethodSummary(m, results[m]) for m in case_dirs}
    try:
        cases = []
        for method, case_dir in case_dirs.items():
            r = results[method]
            data = compare.load(case_dir, status=r.status, message=r.message,
                                log_tail=r.log_tail, runtime_s=r.elapsed)
            summaries[method] = summarise(r, data)
            cases.append(data)
        compare.write_results(cases, out_dir, title)
        return RunOutcome(Path(out_dir), list(summaries.values()), report.build_report(out_dir))
    except (HarnessError, OSError, ValueError, KeyError) as exc:
        return RunOutcome(Path(out_dir), list(summaries.values()), None,
                          f"{type(exc).__name__}: {exc}")


def _solvers_ready(methods, toolchain: Toolchain) -> None:
    toolchain.require_openfoam()
    for m in methods:
        toolchain.solver(SOLVERS[m])  # a clear error naming `make setup` if not built


def run(case: Case, method: str = "both", out: Path | None = None, force: bool = False,
        quiet: bool = False, watchdog: float = 300.0) -> RunOutcome:
    toolchain = Toolchain.locate()
    methods = ["concentration", "mppic"] if method == "both" else [method]
    _solvers_ready(methods, toolchain)
    case.validate()
    run_dir = prepare_run_dir(out or default_run_dir(case), force)
    case_dirs = {m: render_case(case, m, run_dir / m, toolchain) for m in methods}
    results = run_all(case_dirs, toolchain, watchdog, None if quiet else ProgressPrinter())
    return analyse(case_dirs, results, run_dir, _title(case))


def run_batch(cases: dict[str, Case], out_dir: Path, quiet: bool = True,
              watchdog: float = 300.0, methods: tuple[str, ...] = ("concentration", "mppic"),
              ) -> dict[str, RunOutcome]:
    """Several cases (sweeps, grid studies): each into out_dir/<key>/ (replaced), every
    solver of the batch in one queue with one per core, then each folder analysed."""
    toolchain = Toolchain.locate()
    _solvers_ready(methods, toolchain)
    jobs: dict[tuple[str, str], Path] = {}
    for key, case in cases.items():
        case.validate()
        folder = prepare_run_dir(Path(out_dir) / key, force=True)
        for m in methods:
            jobs[(key, m)] = render_case(case, m, folder / m, toolchain)
    results = run_all(jobs, toolchain, watchdog, None if quiet else ProgressPrinter())
    return {key: analyse({m: jobs[(key, m)] for m in methods},
                         {m: results[(key, m)] for m in methods}, Path(out_dir) / key,
                         _title(case))
            for key, case in cases.items()}


def _title(case: Case) -> str:
    return f"{case.name}: Re = {case.reynolds:.4g}"


def cases_in(path: Path) -> dict[str, Path]:
    """The harness cases in a folder: the folder itself, or its method subfolders."""
    from .compare import method_of

    path = Path(path)
    if (path / "system" / "controlDict").is_file():
        return {method_of(path): path}
    found = {}
    for sub in sorted(p for p in path.iterdir() if (p / "system" / "controlDict").is_file()) \
            if path.is_dir() else []:
        method = method_of(sub)
        if method in found:
            raise HarnessError(f"{path} holds two {method} cases ({found[method].name}, "
                               f"{sub.name}); use `harness compare` for them")
        found[method] = sub
    if not found:
        raise HarnessError(f"{path} is neither an OpenFOAM case nor a run folder of cases")
    return found


def rerun(path: Path, quiet: bool = False, watchdog: float = 300.0) -> RunOutcome:
    """Rerun generated cases exactly as they are on disk (./Allclean, then ./Allrun; nothing
    is re-rendered) and report on them in that folder."""
    toolchain = Toolchain.locate()
    toolchain.require_openfoam()
    case_dirs = cases_in(path)
    for case_dir in case_dirs.values():
        if (case_dir / "Allclean").is_file():
            done = toolchain.run(["./Allclean"], cwd=case_dir)
            if done.returncode != 0:
                raise HarnessError(f"{case_dir}/Allclean failed: {done.stderr.strip()}")
    results = run_all(case_dirs, toolchain, watchdog, None if quiet else ProgressPrinter())
    return analyse(case_dirs, results, Path(path), f"{Path(path).name} (rerun)")
