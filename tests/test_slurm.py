"""The Slurm executor: its options and script without a cluster, then through a real
single-node Slurm (`make slurm`, started here): a sweep with the same results as a local
one, a failing job, a cancelled job, a job re-attached after the harness lost it."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from harness.case.case import paper_case
from harness.case.render import render_case
from harness.cli import main
from harness.errors import HarnessError
from harness.run import slurm
from harness.run.slurm import SlurmOptions
from harness.toolchain import Toolchain

REPO = Path(__file__).resolve().parents[1]


# -- without a cluster ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"partition": "a b"}, "--partition"),
        ({"partition": "x;rm -rf /"}, "--partition"),
        ({"account": "$(id)"}, "--account"),
        ({"time": "two hours"}, "--time"),
        ({"time": "1:2:3:4"}, "--time"),
        ({"extra": ("--qos=long; reboot",)}, "--sbatch-option"),
        ({"extra": ("-p x",)}, "--sbatch-option"),
        ({"extra": ("--output=/etc/x",)}, "sets --output itself"),
        ({"extra": ("--ntasks=8",)}, "sets --ntasks itself"),
        ({"setup": ("module load x; rm -rf ~",)}, "--setup-command"),
        ({"setup": ("echo $HOME",)}, "--setup-command"),
        ({"setup": ("cat > /etc/passwd",)}, "--setup-command"),
        ({"setup": ("-rf",)}, "--setup-command"),
    ],
)
def test_options_refuse_what_could_reach_the_script(kwargs, words):
    with pytest.raises(HarnessError, match=words.replace("-", r"\-")):
        SlurmOptions(**kwargs)


def test_script_has_standard_sbatch_lines_and_runs_allrun(tmp_path):
    case_dir = tmp_path / "run" / "mppic"
    case_dir.mkdir(parents=True)
    options = SlurmOptions(
        partition="short",
        time="1-02:00:00",
        account="frac",
        extra=("--qos=long", "--exclusive"),
        setup=("module load openmpi/4.1", "source /opt/site/env.sh"),
    )
    text = slurm.write_script(case_dir, options, ranks=4).read_text().splitlines()
    assert text[0] == "#!/bin/bash -l"  # setup commands: a login shell (`module`)
    assert [line for line in text if line.startswith("#SBATCH")] == [
        "#SBATCH --job-name=run-mppic",
        "#SBATCH --output=log.Allrun",
        "#SBATCH --ntasks=4",
        "#SBATCH --partition=short",
        "#SBATCH --time=1-02:00:00",
        "#SBATCH --account=frac",
        "#SBATCH --qos=long",
        "#SBATCH --exclusive",
    ]
    assert text[-3:] == [
        "module load openmpi/4.1 || exit 1",
        "source /opt/site/env.sh || exit 1",
        "exec ./Allrun",
    ]
    assert (case_dir / "sbatch.sh").stat().st_mode & 0o111


@pytest.mark.parametrize(
    "state, status",
    [
        ("COMPLETED", "ok"),
        ("FAILED", "failed"),
        ("TIMEOUT", "failed"),
        ("OUT_OF_MEMORY", "failed"),
        ("NODE_FAIL", "failed"),
        ("CANCELLED", "cancelled"),
    ],
)
def test_finished_states_map_to_run_statuses(state, status):
    assert slurm.FINISHED[state] == status
    assert "PENDING" in slurm.WAITING and "RUNNING" not in slurm.FINISHED


def test_slurm_flags_without_the_slurm_executor_are_refused(capsys):
    code = main(["run", "--partition", "short", "--quiet", "--out", "/tmp/never-made"])
    assert code == 2
    assert "--partition only apply with --executor slurm" in capsys.readouterr().err
    assert not Path("/tmp/never-made").exists()


def _options(*argv: str) -> SlurmOptions | None:
    from harness.cli import _slurm_options, build_parser

    args, _extra = build_parser().parse_known_args(["run", *argv])
    return _slurm_options(args)


def test_a_config_file_sets_the_options_and_flags_override_or_add(tmp_path):
    config = tmp_path / "site.toml"
    config.write_text(
        "[slurm]\n"
        'partition = "short"\n'
        'time = "2:00:00"\n'
        'account = "frac"\n'
        'sbatch_options = ["--qos=long"]\n'
        'setup_commands = ["module load openmpi"]\n'
    )
    flags = ["--time", "30", "--sbatch-option=--exclusive", "--setup-command", "module load fftw"]
    options = _options("--executor", "slurm", "--slurm-config", str(config), *flags)
    assert options == SlurmOptions(
        partition="short",
        time="30",
        account="frac",
        extra=("--qos=long", "--exclusive"),
        setup=("module load openmpi", "module load fftw"),
    )


@pytest.mark.parametrize(
    "text, words",
    [
        ('[slurm]\nqueue = "short"\n', "unknown key 'queue' in [slurm]; allowed: partition"),
        ("[slurm]\ntime = 30\n", "time must be a string"),
        ('[slurm]\nsbatch_options = "--qos=long"\n', "sbatch_options must be a list"),
        ('[slurm]\npartition = "a;b"\n', "--partition 'a;b'"),
        ('[slurm]\nsetup_commands = ["echo $HOME"]\n', "--setup-command"),
        ('partition = "short"\n', "one table, [slurm]"),
        ("[slurm\n", "not valid TOML"),
    ],
)
def test_a_bad_config_file_is_refused_naming_the_key(tmp_path, text, words):
    config = tmp_path / "site.toml"
    config.write_text(text)
    with pytest.raises(HarnessError) as err:
        _options("--executor", "slurm", "--slurm-config", str(config))
    assert words in str(err.value) and str(config) in str(err.value)


def test_a_bad_slurm_flag_is_a_usage_error_before_anything_is_written(tmp_path, capsys):
    out = tmp_path / "never"
    code = main(["run", "--executor", "slurm", "--time", "1 hour", "--out", str(out)])
    assert code == 2
    assert "--time '1 hour'" in capsys.readouterr().err
    assert not out.exists()


# -- through a real Slurm ---------------------------------------------------------------------


@pytest.fixture(scope="module")
def cluster():
    """`make slurm`: installs and starts a single-node Slurm (idempotent)."""
    done = subprocess.run(
        ["bash", str(REPO / "scripts" / "slurm.sh"), "start"],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    return True


def _sweep_args(end_time: float = 0.5) -> list[str]:
    """A two-Re sweep on 40 x 10 cells; the crossover's uncertainty given, so no grid
    study (the acceptance command's sweep runs one too; its cases take the same path)."""
    return [sys.executable, "-m", "harness", "sweep", "--re", "10,1000"] + [
        "--end-time", str(end_time), "--cells", "40", "10", "--uncertainty", "0.1", "--quiet"
    ]  # fmt: skip


def _sweep(out: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*_sweep_args(), "--out", str(out), *extra], capture_output=True, text=True, timeout=900
    )


def test_a_sweep_through_slurm_matches_the_local_sweep(cluster, tmp_path):
    local = _sweep(tmp_path / "local")
    assert local.returncode == 0, local.stdout + local.stderr
    on_slurm = _sweep(
        tmp_path / "slurm", "--executor", "slurm", "--time", "10", "--setup-command", "touch ran"
    )
    assert on_slurm.returncode == 0, on_slurm.stdout + on_slurm.stderr
    a = pd.read_csv(tmp_path / "local" / "sweep.csv")
    b = pd.read_csv(tmp_path / "slurm" / "sweep.csv")
    assert list(a.columns) == list(b.columns) and list(a.reynolds) == list(b.reynolds)
    numeric = a.select_dtypes("number").columns
    # the same solvers on the same cases: the same numbers (MP-PIC's seed is the case's)
    assert np.allclose(a[numeric], b[numeric], rtol=1e-9, atol=0, equal_nan=True)
    assert (
        json.loads((tmp_path / "slurm" / "sweep.json").read_text())["crossover"]
        == (json.loads((tmp_path / "local" / "sweep.json").read_text())["crossover"])
    )
    # every case ran as a job of its own, with its script next to Allrun
    jobs = sorted((tmp_path / "slurm").glob("re-*/*/" + slurm.JOB_FILE))
    assert len(jobs) == 4
    for job_file in jobs:
        state, code = slurm.job_state(job_file.read_text().strip())
        assert (state, code) == ("COMPLETED", "0:0")
        assert (job_file.parent / "sbatch.sh").is_file()
        assert (job_file.parent / "ran").is_file(), "the setup command ran in the job"
    # and plain `sacct` (the cluster's accounting database, not the harness) lists them
    ids = [job_file.read_text().strip() for job_file in jobs]
    listed = subprocess.run(
        ["sacct", "-X", "-n", "-P", "-o", "JobID,State,ExitCode", "-j", ",".join(ids)],
        capture_output=True, text=True, timeout=30, check=True,
    ).stdout.split()  # fmt: skip
    assert sorted(listed) == sorted(f"{i}|COMPLETED|0:0" for i in ids)


def _rendered(tmp_path: Path, method: str, **params: float) -> Path:
    case = paper_case(1000)
    case.set("cellsX", 20)
    case.set("cellsY", 5)
    for key, value in params.items():
        case.set(key, value)
    case.set("writeInterval", min(float(case.value("endTime")), 0.5))
    return render_case(case, method, tmp_path / "run" / method)


def test_a_failing_job_is_failed_with_the_solvers_error(cluster, tmp_path):
    case_dir = _rendered(tmp_path, "concentration", endTime=0.05)
    field = case_dir / "0.orig" / "C"
    good = field.read_text()
    field.write_text("this is not a field\n")
    r = slurm.run_case_slurm(case_dir, options=SlurmOptions(poll=0.2))
    assert r.status == "failed"
    assert "FAILED" in r.message
    assert any("FOAM FATAL" in line for line in r.log_tail), r.log_tail
    failed_job = (case_dir / slurm.JOB_FILE).read_text()
    # fixed and rerun: a new job runs the case (not the old job's state read back)
    field.write_text(good)
    subprocess.run(["./Allclean"], cwd=case_dir, check=True)
    r = slurm.run_case_slurm(case_dir, options=SlurmOptions(poll=0.2))
    assert r.status == "ok", r.message
    assert (case_dir / slurm.JOB_FILE).read_text() != failed_job
    assert (case_dir / "0.05" / "C").is_file()


def test_a_cancelled_sweep_scancels_its_job(cluster, tmp_path):
    case_dir = _rendered(tmp_path, "concentration", endTime=500.0)
    cancel = threading.Event()
    result = {}
    runner = threading.Thread(
        target=lambda: result.update(
            r=slurm.run_case_slurm(case_dir, options=SlurmOptions(poll=0.2), cancel=cancel)
        )
    )
    runner.start()
    deadline = time.monotonic() + 120
    while not (case_dir / "log.concentrationTransportFoam").is_file():
        assert time.monotonic() < deadline, "the job never started"
        time.sleep(0.2)
    job = (case_dir / slurm.JOB_FILE).read_text().strip()
    cancel.set()
    runner.join(60)
    assert result["r"].status == "cancelled" and job in result["r"].message
    for _ in range(50):
        state, _code = slurm.job_state(job)
        if state in slurm.FINISHED:
            break
        time.sleep(0.2)
    assert state == "CANCELLED"


def test_a_job_cancelled_outside_the_harness_is_reported_cancelled(cluster, tmp_path):
    case_dir = _rendered(tmp_path, "concentration", endTime=500.0)
    (case_dir / "sbatch.sh").unlink(missing_ok=True)
    slurm.write_script(case_dir, SlurmOptions(), ranks=1)
    job = slurm.submit(case_dir, Toolchain.locate())
    subprocess.run(["scancel", job], check=True)
    # re-attached through the job file, as a resumed sweep does
    r = slurm.run_case_slurm(case_dir, options=SlurmOptions(poll=0.2), attach=True)
    assert r.status == "cancelled" and "scancel" in r.message


# -- resume -----------------------------------------------------------------------------------

SMALL = ["--re", "1000", "--cells", "20", "5", "--end-time", "0.05", "--quiet"]


def test_resume_reads_finished_cases_back_and_runs_the_rest(tmp_path):
    out = tmp_path / "run"
    assert main(["run", *SMALL, "--out", str(out)]) == 0
    kept = out / "concentration" / "log.concentrationTransportFoam"
    before = kept.stat().st_mtime_ns
    # MP-PIC as if the harness had been killed mid-run: no outcome, a partial log
    (out / "mppic" / ".harness-result.json").unlink()
    (out / "mppic" / "log.fracturePICFoam").write_text("Time = 0.01\n")
    assert main(["run", *SMALL, "--resume", str(out)]) == 0
    assert kept.stat().st_mtime_ns == before, "a finished case was run again"
    assert "End" in (out / "mppic" / "log.fracturePICFoam").read_text()
    assert json.loads((out / "mppic" / ".harness-result.json").read_text())["status"] == "ok"
    assert (out / "index.html").is_file()


def test_resume_refuses_out_force_and_foreign_folders(tmp_path, capsys):
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep me")
    assert main(["run", *SMALL, "--resume", str(foreign)]) == 2
    assert "not a folder the harness made" in capsys.readouterr().err
    assert main(["run", *SMALL, "--resume", str(foreign), "--force"]) == 2
    assert "leave out --out and --force" in capsys.readouterr().err
    assert (foreign / "notes.txt").read_text() == "keep me"


def test_a_killed_slurm_sweep_resumes_on_its_own_jobs(cluster, tmp_path):
    out = tmp_path / "sw"
    args = [*_sweep_args(end_time=2.0), "--executor", "slurm"]
    first = subprocess.Popen([*args, "--out", str(out)])
    deadline = time.monotonic() + 120
    while len(list(out.glob("re-*/*/" + slurm.JOB_FILE))) < 4:
        assert time.monotonic() < deadline and first.poll() is None, "the jobs were not submitted"
        time.sleep(0.2)
    first.kill()  # the harness dies; its jobs go on
    first.wait()
    jobs = {p: p.read_text() for p in out.glob("re-*/*/" + slurm.JOB_FILE)}
    done = subprocess.run(
        [*args, "--resume", str(out)], capture_output=True, text=True, timeout=900
    )
    assert done.returncode == 0, done.stdout + done.stderr
    # re-attached: the same four jobs, none submitted again
    assert {p: p.read_text() for p in out.glob("re-*/*/" + slurm.JOB_FILE)} == jobs
    assert len(pd.read_csv(out / "sweep.csv")) == 2


def test_a_job_sbatch_refuses_fails_the_command_with_sbatchs_words(cluster, tmp_path, capsys):
    out = tmp_path / "run"
    args = ["run", *SMALL, "--executor", "slurm", "--partition", "nosuch", "--out", str(out)]
    assert main(args) == 1
    assert "invalid partition" in capsys.readouterr().err.lower()
    assert (out / "concentration" / "Allrun").is_file(), "the rendered cases are kept"
    assert not list(out.glob("*/" + slurm.JOB_FILE))


def test_np_runs_mpirun_inside_the_jobs_allocation(cluster, tmp_path):
    out = tmp_path / "run"
    args = ["run", *SMALL, "--method", "concentration", "--np", "2", "--executor", "slurm"]
    assert main([*args, "--out", str(out)]) == 0
    case_dir = out / "concentration"
    assert "#SBATCH --ntasks=2" in (case_dir / "sbatch.sh").read_text().splitlines()
    assert "with 2 ranks" in (case_dir / "log.Allrun").read_text()
    assert (case_dir / "processor1").is_dir()
    assert slurm.job_state((case_dir / slurm.JOB_FILE).read_text().strip()) == ("COMPLETED", "0:0")


def test_the_daemons_do_not_hold_the_start_lock(cluster):
    # The daemons once inherited the lock's descriptor from `slurm.sh start`: every later
    # start then waited on it for good. Another test's start may hold it for a moment.
    done = subprocess.run(
        ["flock", "-w", "30", "/var/lock/harness-slurm.lock", "true"], capture_output=True
    )
    assert done.returncode == 0, "the start lock is held (by a daemon?)"
