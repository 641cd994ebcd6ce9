"""The runner reports failing and hung solvers instead of hanging or hiding them."""

import textwrap
from pathlib import Path

import pytest

from harness.run.runner import run_case

CONTROL = """FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application fakeSolver;
endTime 1;
"""


def fake_case(tmp_path, script: str):
    (tmp_path / "system").mkdir()
    (tmp_path / "system" / "controlDict").write_text(CONTROL)
    allrun = tmp_path / "Allrun"
    allrun.write_text('#!/bin/sh\ncd "${0%/*}" || exit 1\n' + textwrap.dedent(script))
    allrun.chmod(0o755)
    return tmp_path


def test_a_failing_solver_is_reported_with_its_log(tmp_path):
    case = fake_case(
        tmp_path,
        """
        echo "Time = 0.1" > log.fakeSolver
        echo "--> FOAM FATAL ERROR: something broke" >> log.fakeSolver
        exit 1
    """,
    )
    r = run_case(case, watchdog=30)
    assert r.status == "failed" and r.returncode == 1
    assert any("something broke" in line for line in r.log_tail)


def test_a_hung_solver_is_killed_and_reported(tmp_path):
    case = fake_case(
        tmp_path,
        """
        echo "Time = 0.1" > log.fakeSolver
        sleep 60
    """,
    )
    r = run_case(case, watchdog=1.0)
    assert r.status == "hung"
    assert r.elapsed < 20
    assert "did not advance" in r.message


def test_progress_follows_the_log(tmp_path):
    case = fake_case(
        tmp_path,
        """
        for t in 0.25 0.5 0.75 1; do echo "Time = $t" >> log.fakeSolver; sleep 0.3; done
    """,
    )
    seen = []
    r = run_case(case, watchdog=30, on_progress=seen.append, poll=0.05)
    assert r.ok
    times = [p.sim_time for p in seen]
    assert 0.25 in times and times[-1] == 1.0
    assert all(0 <= p.fraction <= 1 for p in seen)


def test_a_cancelled_run_kills_its_solver_promptly(tmp_path):
    import threading
    import time

    case = fake_case(
        tmp_path,
        """
        echo "Time = 0.1" > log.fakeSolver
        sleep 60 &
        echo $! > sleeper.pid
        wait
    """,
    )
    cancel = threading.Event()
    threading.Timer(1.0, cancel.set).start()
    start = time.monotonic()
    r = run_case(case, watchdog=300, cancel=cancel, poll=0.05)
    assert r.status == "cancelled" and time.monotonic() - start < 10
    assert "stopped on request" in r.message
    pid = int((case / "sleeper.pid").read_text())
    time.sleep(0.2)
    stat = Path(f"/proc/{pid}/stat")
    # gone, or a zombie waiting for init to reap it: either way no longer running
    state = stat.read_text().rsplit(")", 1)[1].split()[0] if stat.exists() else "gone"
    assert state in ("gone", "Z", "X"), f"the solver's process group survived ({state})"


def test_ctrl_c_stops_every_solver_of_a_parallel_batch(tmp_path):
    import subprocess
    import sys

    cases = []
    for name in ("a", "b"):
        (tmp_path / name).mkdir()
        cases.append(
            fake_case(
                tmp_path / name,
                """
            echo "Time = 0.1" > log.fakeSolver
            sleep 60 &
            echo $! > sleeper.pid
            wait
        """,
            )
        )
    script = f"""
import os, signal, threading
from pathlib import Path

import pytest
from harness.run import pipeline
from harness.toolchain import Toolchain
threading.Timer(1.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    pipeline.run_all({{"a": Path({str(cases[0])!r}), "b": Path({str(cases[1])!r})}},
                     Toolchain.locate(), 300.0, None)
except KeyboardInterrupt:
    print("interrupted")
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert "interrupted" in out.stdout, out.stderr
    for case in cases:
        pid = int((case / "sleeper.pid").read_text())
        stat = Path(f"/proc/{pid}/stat")
        state = stat.read_text().rsplit(")", 1)[1].split()[0] if stat.exists() else "gone"
        assert state in ("gone", "Z", "X"), f"{case.name}: solver survived Ctrl-C ({state})"


def _processes_in(folder: Path) -> list[int]:
    """Processes whose working directory is inside folder."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cwd = (proc / "cwd").resolve()
        except OSError:
            continue
        if cwd == folder or folder in cwd.parents:
            found.append(int(proc.name))
    return found


@pytest.mark.parametrize("signame", ["SIGTERM", "SIGHUP"])
def test_a_signal_stops_every_solver_and_says_so(tmp_path, signame):
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "run"
    harness = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "harness",
            "run",
            "--re",
            "1000",
            "--cells",
            "40",
            "10",
            "--end-time",
            "4",
            "--out",
            str(out),
            "--quiet",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    log = out / "mppic" / "log.fracturePICFoam"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and "Time = 0.1\n" not in (
        log.read_text() if log.is_file() else ""
    ):
        time.sleep(0.1)
    assert _processes_in(out.resolve()), "the solvers should be running by now"
    harness.send_signal(getattr(signal, signame))
    stdout, stderr = harness.communicate(timeout=60)
    assert harness.returncode == 128 + getattr(signal, signame), stdout + stderr
    assert f"stopped by {signame}" in stderr and "Traceback" not in stderr
    time.sleep(0.5)
    assert _processes_in(out.resolve()) == [], "a solver survived the signal"
    assert log.is_file(), "what the solver wrote is kept"


def test_the_watchdog_covers_every_step_of_allrun(tmp_path):
    # A mesher that hangs before the solver writes anything used to hang the harness.
    case = fake_case(
        tmp_path,
        """
        echo "Creating block mesh" > log.blockMesh
        sleep 60
        echo "Time = 0.1" > log.fakeSolver
    """,
    )
    r = run_case(case, watchdog=1.0)
    assert r.status == "hung" and r.elapsed < 20
    assert r.message.startswith("blockMesh hung"), r.message
    assert any("Creating block mesh" in line for line in r.log_tail)


def test_a_failure_shows_the_fatal_error_not_only_the_tail(tmp_path):
    lines = "\n".join(f"echo 'stack frame {k}' >> log.fakeSolver" for k in range(40))
    case = fake_case(
        tmp_path,
        f"""
        echo "Time = 0.1" > log.fakeSolver
        echo "--> FOAM FATAL IO ERROR: " >> log.fakeSolver
        echo "Unknown discretisation scheme linera" >> log.fakeSolver
        {lines}
        exit 1
    """,
    )
    r = run_case(case, watchdog=30)
    assert r.status == "failed"
    text = "\n".join(r.log_tail)
    assert "FOAM FATAL IO ERROR" in text and "Unknown discretisation scheme linera" in text
