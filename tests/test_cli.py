import subprocess
import sys

import pytest

from harness.cli import main


def test_help_lists_the_subcommands():
    out = subprocess.run(
        [sys.executable, "-m", "harness", "--help"], capture_output=True, text=True, check=True
    ).stdout
    for name in ("run", "verify", "report", "validate", "sweep", "doctor"):
        assert name in out


@pytest.mark.parametrize(
    "command", ["run", "verify", "report", "compare", "validate", "sweep", "doctor"]
)
def test_every_subcommand_has_its_help(command):
    out = run_cli(command, "--help")
    assert out.returncode == 0, out.stderr
    assert f"usage: harness {command}" in out.stdout


def test_a_check_the_method_does_not_have_is_a_usage_error():
    out = run_cli("verify", "rest", "--method", "mppic")
    assert out.returncode == 2
    assert "not a check of the MP-PIC method" in out.stderr and "hele-shaw" in out.stderr
    assert "Traceback" not in out.stderr


def test_bad_reynolds_list_is_refused_clearly():
    out = run_cli("sweep", "--re", "10,-3")
    assert out.returncode == 2 and "Reynolds numbers must be finite numbers > 0" in out.stderr


def test_doctor_passes_on_a_set_up_machine(capsys):
    assert main(["doctor"]) == 0
    out = capsys.readouterr().out
    assert "openfoam 1912" in out
    assert "proppantClosureTable" in out


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "harness", *args], capture_output=True, text=True)


def test_run_concentration_end_to_end(tmp_path):
    out = run_cli(
        "run",
        "--re",
        "100",
        "--method",
        "concentration",
        "--end-time",
        "0.1",
        "--cells",
        "20",
        "5",
        "--out",
        str(tmp_path / "run"),
        "--quiet",
    )
    assert out.returncode == 0, out.stderr
    assert "concentration: ok" in out.stdout
    assert (tmp_path / "run" / "concentration" / "0.1" / "C").is_file()
    # Never overwrites without --force.
    again = run_cli(
        "run",
        "--re",
        "100",
        "--method",
        "concentration",
        "--end-time",
        "0.1",
        "--out",
        str(tmp_path / "run"),
        "--quiet",
    )
    assert again.returncode == 1 and "--force" in again.stderr


def test_run_rejects_bad_parameters_clearly(tmp_path):
    out = run_cli("run", "--set", "muFluid=-3", "--out", str(tmp_path / "x"))
    assert out.returncode == 1
    assert "'muFluid' = -3.0 is outside the allowed range [1e-06, 1000] Pa s" in out.stderr
    out = run_cli("run", "--set", "bogus=1", "--out", str(tmp_path / "x"))
    assert out.returncode == 1 and "allowed names:" in out.stderr
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize(
    "value, message",
    [
        ("abc", "argument --re: expected a finite number > 0, got 'abc'"),
        ("-5", "argument --re: must be a finite number > 0, got -5"),
        ("inf", "argument --re: must be a finite number > 0, got inf"),
    ],
)
def test_bad_flag_values_name_the_flag_and_the_range(tmp_path, value, message):
    out = run_cli("run", "--re", value, "--out", str(tmp_path / "x"))
    assert out.returncode == 2 and message in out.stderr
    assert not (tmp_path / "x").exists()


def test_output_cut_short_by_a_pipe_is_not_an_internal_error(tmp_path):
    """`harness report RUN --json | head`: the reader leaves; the harness exits quietly
    with SIGPIPE's status instead of reporting a bug of its own."""
    from test_report import write_results

    run = write_results(tmp_path / "run", {"concentration": "ok", "MP-PIC": "ok"})
    proc = subprocess.Popen(
        [sys.executable, "-m", "harness", "report", str(run), "--json"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    proc.stdout.close()  # before the harness writes a byte
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 141, err
    assert b"internal error" not in err and b"Traceback" not in err
