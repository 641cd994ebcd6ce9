"""Run a rendered case as a Slurm job: an `sbatch.sh` next to `Allrun` (standard `#SBATCH`
lines, so a user can resubmit it by hand with `sbatch sbatch.sh`) that runs `./Allrun`; the
job's state from the scheduler, its progress from the case's logs, as for local runs.

Plain `sbatch`, `squeue`, `sacct`, `scancel` calls: they are Slurm's own interface, present
wherever Slurm is, and need nothing installed on the login node (submitit pickles Python
callables to run on the nodes, psij-python and pyslurm add a layer or a compiled binding for
the same four commands).

Job states: `squeue` while the job is queued or running; once it has left the queue,
`sacct` (a cluster with accounting, like `make slurm`'s), else `sacct --completion` (a
cluster with only a job completion log), else `scontrol show job` (recently finished jobs).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import threading
import time
import tomllib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import HarnessError
from ..toolchain import Toolchain
from .runner import LogFollower, Progress, RunResult, _logs, control_entry, excerpt, tail

#: The job id of a submitted case, kept in the case folder (what --resume re-attaches to).
JOB_FILE = ".harness-slurm-job"
SCRIPT = "sbatch.sh"

_NAME = re.compile(r"^[A-Za-z0-9_.+-]{1,64}$")
# [days-]hours:minutes:seconds, minutes[:seconds], days-hours[:minutes]
_TIME = re.compile(r"^(\d+-)?\d+(:\d{1,2}){0,2}$")
# a plain command with arguments: no shell operators, quotes, expansions or redirections
_SETUP = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_./:=+,@% -]*$")
_OPTION = re.compile(r"^--[a-z][a-z0-9-]*(=[A-Za-z0-9_.,:=/@%+-]+)?$")
#: Options the harness sets itself: an extra option may not change them.
_OWN = {"--job-name", "--output", "--error", "--chdir", "--ntasks", "--parsable", "--wrap"}

#: Slurm job states -> the harness's run statuses (with what the message says).
FINISHED = {
    "COMPLETED": "ok",
    "FAILED": "failed",
    "NODE_FAIL": "failed",
    "BOOT_FAIL": "failed",
    "OUT_OF_MEMORY": "failed",
    "TIMEOUT": "failed",
    "DEADLINE": "failed",
    "PREEMPTED": "failed",
    "CANCELLED": "cancelled",
    "REVOKED": "cancelled",
}
#: Seconds a job may be unknown to squeue, sacct and scontrol (a restarting controller)
#: before its case is failed.
UNKNOWN_GRACE = 30.0
WAITING = {"PENDING", "CONFIGURING", "REQUEUED", "RESV_DEL_HOLD", "SUSPENDED", "STOPPED"}
_WHY = {
    "TIMEOUT": "the job reached its time limit (--time)",
    "DEADLINE": "the job reached its deadline",
    "OUT_OF_MEMORY": "the job ran out of memory",
    "NODE_FAIL": "its node failed",
    "BOOT_FAIL": "its node failed to boot",
    "PREEMPTED": "the job was preempted",
    "CANCELLED": "the job was cancelled (scancel)",
    "REVOKED": "the job was revoked",
}


@dataclass(frozen=True)
class SlurmOptions:
    """What each case's job asks of the scheduler (None: the cluster's default)."""

    partition: str | None = None
    time: str | None = None
    account: str | None = None
    extra: tuple[str, ...] = field(default_factory=tuple)
    #: Commands the job runs before ./Allrun (module loads, an environment script)
    setup: tuple[str, ...] = field(default_factory=tuple)
    poll: float = 1.0

    def __post_init__(self) -> None:
        for name in ("partition", "account"):
            value = getattr(self, name)
            if value is not None and not _NAME.match(value):
                raise HarnessError(
                    f"--{name} {value!r}: letters, digits and _.+- only (1-64 characters)"
                )
        if self.time is not None and not _TIME.match(self.time):
            raise HarnessError(
                f"--time {self.time!r}: minutes, minutes:seconds, hours:minutes:seconds or "
                "days-hours[:minutes[:seconds]] (Slurm's formats)"
            )
        for option in self.extra:
            if not _OPTION.match(option):
                raise HarnessError(
                    f"--sbatch-option {option!r}: one long sbatch option, --name or "
                    "--name=value (value of letters, digits and _.,:=/@%+-)"
                )
            if option.split("=", 1)[0] in _OWN:
                raise HarnessError(
                    f"--sbatch-option {option!r}: the harness sets {option.split('=', 1)[0]} itself"
                )

        for command in self.setup:
            if not _SETUP.match(command) or len(command) > 500:
                raise HarnessError(
                    f"--setup-command {command!r}: one plain command with arguments "
                    "(letters, digits, spaces and _./:=+,@%-; no ; & | $ quotes or "
                    "redirections), e.g. 'module load openmpi'"
                )

    def lines(self, job_name: str, ranks: int) -> list[str]:
        lines = [f"--job-name={job_name}", "--output=log.Allrun", f"--ntasks={ranks}"]
        if self.partition:
            lines.append(f"--partition={self.partition}")
        if self.time:
            lines.append(f"--time={self.time}")
        if self.account:
            lines.append(f"--account={self.account}")
        return lines + list(self.extra)


#: The keys of a Slurm config file's [slurm] table: key -> (SlurmOptions field, a list).
CONFIG_KEYS = {
    "partition": ("partition", False),
    "time": ("time", False),
    "account": ("account", False),
    "sbatch_options": ("extra", True),
    "setup_commands": ("setup", True),
}


def config_options(path: Path) -> SlurmOptions:
    """The [slurm] table of a config file (TOML), checked as the flags are: a site's
    partition, account, modules once, instead of flags on every command. For example

        [slurm]
        partition = "short"
        time = "2:00:00"
        sbatch_options = ["--qos=long"]
        setup_commands = ["module load openmpi"]
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except OSError as exc:
        raise HarnessError(f"Slurm config {path}: {exc.strerror or exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise HarnessError(f"Slurm config {path}: not valid TOML ({exc})") from None
    extra = sorted(set(data) - {"slurm"})
    table = data.get("slurm")
    if extra or not isinstance(table, dict):
        raise HarnessError(f"Slurm config {path}: one table, [slurm], and nothing else")
    values: dict[str, Any] = {}
    for key, value in table.items():
        if key not in CONFIG_KEYS:
            raise HarnessError(
                f"Slurm config {path}: unknown key {key!r} in [slurm]; allowed: "
                + ", ".join(CONFIG_KEYS)
            )
        name, is_list = CONFIG_KEYS[key]
        if is_list:
            if not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
                raise HarnessError(f"Slurm config {path}: {key} must be a list of strings")
            values[name] = tuple(value)
        else:
            if not isinstance(value, str):
                raise HarnessError(f"Slurm config {path}: {key} must be a string")
            values[name] = value
    try:
        return SlurmOptions(**values)
    except HarnessError as exc:
        raise HarnessError(f"Slurm config {path}: {exc}") from None


def require_slurm() -> None:
    missing = [c for c in ("sbatch", "squeue", "sacct", "scancel") if shutil.which(c) is None]
    if missing:
        raise HarnessError(
            f"--executor slurm needs Slurm's {', '.join(missing)} on PATH: run on a cluster's "
            "login node, or `make slurm` for a single-node Slurm on this machine"
        )


def write_script(case_dir: Path, options: SlurmOptions, ranks: int) -> Path:
    """case_dir/sbatch.sh: the #SBATCH lines and ./Allrun (which runs mpirun itself)."""
    name = re.sub(r"[^A-Za-z0-9_.+-]", "_", f"{case_dir.parent.name}-{case_dir.name}")[:64]
    body = [
        # a login shell where setup commands run: `module` is defined by the profile
        "#!/bin/bash -l" if options.setup else "#!/bin/sh",
        "# The harness submits this case as a Slurm job with this script; resubmit it by hand",
        "# with `sbatch sbatch.sh` from this folder (./Allclean first to start over).",
        *(f"#SBATCH {line}" for line in options.lines(name, ranks)),
        'cd "${SLURM_SUBMIT_DIR:-.}" || exit 1',
        *(f"{command} || exit 1" for command in options.setup),
        "exec ./Allrun",
        "",
    ]
    script = case_dir / SCRIPT
    script.write_text("\n".join(body))
    script.chmod(0o755)
    return script


def _command(args: list[str], timeout: float = 60, **kw: Any) -> subprocess.CompletedProcess[str]:
    try:
        return subprocess.run(args, capture_output=True, text=True, timeout=timeout, **kw)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise HarnessError(f"{args[0]} failed: {exc}") from None


def submit(case_dir: Path, toolchain: Toolchain) -> str:
    """sbatch the case's script from the case folder, in the environment a local run has
    (sbatch hands it to the job); the job id is kept in JOB_FILE."""
    done = _command(
        ["sbatch", "--parsable", SCRIPT],
        timeout=120,
        cwd=case_dir,
        env=toolchain.environment_in(case_dir),
    )
    if done.returncode != 0:
        raise HarnessError(f"sbatch refused {case_dir}/{SCRIPT}: {done.stderr.strip()}")
    job = done.stdout.strip().split(";")[0]
    if not job.isdigit():
        raise HarnessError(f"sbatch gave no job id for {case_dir}: {done.stdout.strip()!r}")
    (case_dir / JOB_FILE).write_text(job + "\n")
    return job


def _first_state(text: str) -> tuple[str, str] | None:
    for line in text.splitlines():
        parts = line.strip().split("|")
        if parts and parts[0]:
            state = parts[0].split()[0]  # "CANCELLED by 0" -> CANCELLED
            return state, parts[1] if len(parts) > 1 else ""
    return None


class _Queue:
    """This user's queued and running jobs, from one `squeue` call shared by every case's
    thread and refreshed at most once a second: a sweep of many jobs asks the controller
    once, not once per job (sites throttle clients that poll per job)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._when = -1e9
        self._states: dict[str, str] | None = None

    def state(self, job: str) -> str | None:
        with self._lock:
            now = time.monotonic()
            if now - self._when >= 1.0:
                listed = _command(["squeue", "--me", "-h", "-o", "%i|%T"])
                self._states = (
                    dict(line.split("|", 1) for line in listed.stdout.split() if "|" in line)
                    if listed.returncode == 0
                    else None  # the controller did not answer: ask per job below
                )
                self._when = now
            return None if self._states is None else self._states.get(job)

    def forget(self) -> None:
        with self._lock:
            self._when = -1e9


_QUEUE = _Queue()


def job_state(job: str) -> tuple[str, str]:
    """(state, exit code "N:signal" or "") of a job, from wherever the cluster keeps it."""
    queued = _QUEUE.state(job)
    if queued is not None:
        return queued, ""
    fields = ["-n", "-P", "-o", "State,ExitCode", "-j", job]
    for args in (["sacct", "-X", *fields], ["sacct", "--completion", *fields]):
        done = _command(args)
        found = _first_state(done.stdout) if done.returncode == 0 else None
        if found:
            return found
    shown = _command(["scontrol", "-o", "show", "job", job])
    state = re.search(r"\bJobState=(\S+)", shown.stdout)
    code = re.search(r"\bExitCode=(\S+)", shown.stdout)
    if state:
        return state.group(1), code.group(1) if code else ""
    return "UNKNOWN", ""


def cancel_job(job: str) -> None:
    _command(["scancel", job])


def run_case_slurm(
    case_dir: Path,
    *,
    options: SlurmOptions,
    watchdog: float = 300.0,
    on_progress: Callable[[Progress], None] | None = None,
    toolchain: Toolchain | None = None,
    cancel: threading.Event | None = None,
    ranks: int = 1,
    attach: bool = False,
) -> RunResult:
    """Submit case_dir as a Slurm job and wait for it (attach: wait for the job JOB_FILE
    names instead, as a resumed command does); never raises for a job's fault, reports it.
    `cancel` scancels the job. The watchdog counts only while the job runs (a queued job
    writes no log)."""
    case_dir = Path(case_dir)
    toolchain = toolchain or Toolchain.locate()
    solver = control_entry(case_dir, "application", toolchain)
    end_time = float(control_entry(case_dir, "endTime", toolchain))
    name = f"{case_dir.resolve().parent.name}/{case_dir.name}"
    job_file = case_dir / JOB_FILE
    if attach:
        if not job_file.is_file():
            raise HarnessError(f"{case_dir} has no {JOB_FILE}: it was never submitted")
        job = job_file.read_text().strip()
    else:
        write_script(case_dir, options, ranks)
        job = submit(case_dir, toolchain)  # replaces an earlier run's job id
        _QUEUE.forget()  # the last snapshot predates this job
    start = time.monotonic()
    follow = LogFollower(case_dir, solver, end_time, name, start, on_progress)
    state, code = "PENDING", ""
    known = start  # when the cluster last knew the job (a controller restart hides it)
    while True:
        state, code = job_state(job)
        now = time.monotonic()
        if state in FINISHED:
            break
        if state != "UNKNOWN":
            known = now
        elif now - known > UNKNOWN_GRACE:
            return RunResult(
                case_dir,
                solver,
                "failed",
                now - start,
                None,
                f"job {job}: the cluster has not known this job for {UNKNOWN_GRACE:g} s "
                "(purged, or another cluster's); run the case again",
                tail(case_dir / "log.Allrun"),
            )
        if state in WAITING or state == "UNKNOWN":
            follow.last_change = now  # queued (or not seen): no log to watch yet
        elif follow.idle_for(now) > watchdog:
            cancel_job(job)
            return RunResult(
                case_dir,
                solver,
                "hung",
                now - start,
                None,
                f"job {job}: its logs did not advance for {watchdog:g} s "
                f"(last simulated time {follow.sim_time:g} s); scancelled",
                tail(next(reversed(_logs(case_dir)), case_dir / "log.Allrun")),
            )
        follow.read(now)
        if cancel is not None and cancel.is_set():
            cancel_job(job)
            return RunResult(
                case_dir,
                solver,
                "cancelled",
                now - start,
                None,
                f"job {job} scancelled on request (last simulated time {follow.sim_time:g} s)",
                tail(case_dir / f"log.{solver}"),
            )
        time.sleep(options.poll)
    elapsed = time.monotonic() - start
    follow.read(time.monotonic())
    status = FINISHED[state]
    returncode = int(code.split(":")[0]) if code.split(":")[0].isdigit() else None
    if status == "ok":
        if on_progress:
            on_progress(Progress(name, solver, end_time, end_time, elapsed))
        return RunResult(
            case_dir,
            solver,
            "ok",
            elapsed,
            0,
            f"job {job} finished",
            tail(case_dir / f"log.{solver}", 5),
        )
    logs = _logs(case_dir)
    bad = logs[-1] if logs else case_dir / "log.Allrun"
    why = _WHY.get(state, f"{bad.name[4:]} failed (exit {returncode}); see {bad}")
    return RunResult(
        case_dir,
        solver,
        status,
        elapsed,
        returncode,
        f"job {job} {state}: {why}",
        excerpt(bad) or tail(case_dir / "log.Allrun"),
    )
