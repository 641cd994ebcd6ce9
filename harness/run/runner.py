"""Run a rendered case: its own ./Allrun, so the harness and a user rerunning by hand run
exactly the same steps. The solver's log gives progress; a log that stops advancing for
`watchdog` seconds means a hung solver (MPPICFoam is known to spin silently), which is
killed and reported as hung.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import HarnessError
from ..toolchain import Toolchain

_TIME_LINE = re.compile(rb"^Time = ([0-9.eE+-]+)\s*$", re.MULTILINE)


@dataclass
class Progress:
    case: str  # the case folder, as "<run folder>/<method folder>"
    solver: str
    sim_time: float
    end_time: float
    elapsed: float

    @property
    def fraction(self) -> float:
        return min(max(self.sim_time / self.end_time, 0.0), 1.0) if self.end_time > 0 else 0.0

    @property
    def remaining(self) -> float | None:
        f = self.fraction
        return self.elapsed * (1 - f) / f if f > 0.01 else None


@dataclass
class RunResult:
    case_dir: Path
    solver: str
    status: str  # "ok", "failed", "hung", "cancelled"
    elapsed: float
    returncode: int | None = None
    message: str = ""
    log_tail: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.status == "ok"


def control_entry(
    case_dir: Path, entry: str, toolchain: Toolchain, dictionary: str = "system/controlDict"
) -> str:
    """An entry of a case dictionary with #include expanded, via foamDictionary."""
    out = toolchain.run(
        ["foamDictionary", "-entry", entry, "-value", dictionary],
        cwd=case_dir,
        timeout=60,
    )
    if out.returncode != 0:
        raise HarnessError(
            f"cannot read {entry} from {case_dir}/{dictionary}: "
            f"{out.stderr.strip().splitlines()[-1:]}"
        )
    return out.stdout.strip()


def case_ranks(case_dir: Path, toolchain: Toolchain) -> int:
    """The MPI ranks a case's Allrun runs its solver on: numberOfSubdomains of
    system/decomposeParDict (1 for a case without one)."""
    if not (Path(case_dir) / "system" / "decomposeParDict").is_file():
        return 1
    text = control_entry(case_dir, "numberOfSubdomains", toolchain, "system/decomposeParDict")
    try:
        return max(1, int(text))
    except ValueError:
        raise HarnessError(
            f"{case_dir}/system/decomposeParDict: numberOfSubdomains = {text!r} is not a "
            "whole number"
        ) from None


def tail(path: Path, lines: int = 25) -> list[str]:
    if not path.is_file():
        return []
    with open(path, "rb") as fh:
        fh.seek(0, os.SEEK_END)
        fh.seek(max(fh.tell() - 16384, 0))
        return fh.read().decode(errors="replace").splitlines()[-lines:]


def excerpt(path: Path, lines: int = 25) -> list[str]:
    """What a failed step's log says: OpenFOAM's FOAM FATAL block when there is one (it is
    often followed by a stack trace longer than any tail), else the last lines."""
    if not path.is_file():
        return []
    text = path.read_bytes()[-200_000:].decode(errors="replace").splitlines()
    marks = [k for k, line in enumerate(text) if "FOAM FATAL" in line]
    if not marks:
        return text[-lines:]
    start = max(marks[-1] - 1, 0)
    block: list[str] = []
    for line in text[start : start + 40]:
        if block and line.strip().startswith(("#0", "FOAM exiting", "FOAM aborting")):
            block.append(line)
            break
        block.append(line)
    return block


def _logs(case_dir: Path) -> list[Path]:
    """The case's logs, oldest first (Allrun's own last: it is written throughout)."""
    found = [p for p in case_dir.glob("log.*") if p.is_file() and p.name != "log.Allrun"]
    return sorted(found, key=lambda p: p.stat().st_mtime)


def _activity(case_dir: Path) -> int:
    """A number that grows whenever any step of Allrun writes to its log."""
    return sum(p.stat().st_size for p in case_dir.glob("log.*") if p.is_file())


class LogFollower:
    """Progress of a running case from its logs: the solver's last `Time =` line, read in
    whole lines as the log grows, and how long no log of the case has grown (the
    watchdog's measure). Local and Slurm runs follow a case the same way."""

    def __init__(
        self,
        case_dir: Path,
        solver: str,
        end_time: float,
        name: str,
        start: float,
        on_progress: Callable[[Progress], None] | None,
    ) -> None:
        self.case_dir, self.solver, self.end_time, self.name = case_dir, solver, end_time, name
        self.start, self.on_progress = start, on_progress
        self.log = case_dir / f"log.{solver}"
        self.offset = 0
        self.sim_time = 0.0
        self.last_activity = -1
        self.last_change = start

    def idle_for(self, now: float) -> float:
        """Seconds since any log of the case last grew."""
        activity = _activity(self.case_dir)
        if activity != self.last_activity:
            self.last_activity, self.last_change = activity, now
        return now - self.last_change

    def read(self, now: float) -> None:
        size = self.log.stat().st_size if self.log.is_file() else 0
        if size <= self.offset:
            return
        with open(self.log, "rb") as fh:
            fh.seek(self.offset)
            chunk = fh.read()
        # Only whole lines: keep a partial last line for the next read.
        cut = chunk.rfind(b"\n") + 1
        self.offset += cut
        times = _TIME_LINE.findall(chunk[:cut])
        if times:
            self.sim_time = float(times[-1])
            if self.on_progress:
                self.on_progress(
                    Progress(self.name, self.solver, self.sim_time, self.end_time, now - self.start)
                )


def run_case(
    case_dir: Path,
    *,
    watchdog: float = 300.0,
    on_progress: Callable[[Progress], None] | None = None,
    toolchain: Toolchain | None = None,
    poll: float = 0.25,
    cancel: threading.Event | None = None,
) -> RunResult:
    """Run case_dir/Allrun to the end; never raises for a solver fault, reports it.
    Setting `cancel` (e.g. on Ctrl-C while several cases run) kills the case's process
    group: the solvers run in their own sessions, so a terminal's interrupt never reaches
    them by itself."""
    case_dir = Path(case_dir)
    toolchain = toolchain or Toolchain.locate()
    if not (case_dir / "Allrun").is_file():
        raise HarnessError(f"{case_dir}/Allrun not found: not a case folder")
    solver = control_entry(case_dir, "application", toolchain)
    end_time = float(control_entry(case_dir, "endTime", toolchain))
    log = case_dir / f"log.{solver}"
    name = f"{case_dir.resolve().parent.name}/{case_dir.name}"

    start = time.monotonic()
    with open(case_dir / "log.Allrun", "wb") as out:
        proc = subprocess.Popen(
            ["./Allrun"],
            cwd=case_dir,
            env=toolchain.environment_in(case_dir),
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    follow = LogFollower(case_dir, solver, end_time, name, start, on_progress)
    status = None
    while proc.poll() is None:
        time.sleep(poll)
        now = time.monotonic()
        # The watchdog watches every step of Allrun (blockMesh, setFields, the solver).
        if follow.idle_for(now) > watchdog:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            status = "hung"
            break
        follow.read(now)
        if cancel is not None and cancel.is_set():
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            status = "cancelled"
            break
    elapsed = time.monotonic() - start
    sim_time = follow.sim_time

    if status == "cancelled":
        return RunResult(
            case_dir,
            solver,
            "cancelled",
            elapsed,
            None,
            f"{solver} stopped on request (last simulated time {sim_time:g} s)",
            tail(log),
        )
    if status == "hung":
        logs = _logs(case_dir)
        stuck = logs[-1] if logs else case_dir / "log.Allrun"
        step = stuck.name[4:] if logs else "Allrun"
        where = f" (last simulated time {sim_time:g} s)" if step == solver else ""
        return RunResult(
            case_dir,
            solver,
            "hung",
            elapsed,
            None,
            f"{step} hung: its log did not advance for {watchdog:g} s{where}; killed",
            tail(stuck),
        )
    if proc.returncode != 0:
        failed = _logs(case_dir)
        bad = failed[-1] if failed else case_dir / "log.Allrun"
        return RunResult(
            case_dir,
            solver,
            "failed",
            elapsed,
            proc.returncode,
            f"{bad.name[4:]} failed (exit {proc.returncode}); see {bad}",
            excerpt(bad),
        )
    if on_progress:
        on_progress(Progress(name, solver, end_time, end_time, elapsed))
    return RunResult(case_dir, solver, "ok", elapsed, 0, "finished", tail(log, 5))
