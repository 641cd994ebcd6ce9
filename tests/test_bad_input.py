"""Bad input and faults, as a demanding user makes them: each is refused with one message
that names the entry, flag or path, the right exit code (1 for bad input, 2 for usage), no
traceback, and nothing outside the harness's own folders is touched (a sentinel tree is
hashed before and after every case)."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import textwrap
from collections.abc import Callable
from pathlib import Path

import pytest

from harness.cli import main
from harness.folders import MARKER

SMALL = ["--cells", "20", "5", "--end-time", "0.02", "--quiet"]


def tree_hash(root: Path) -> str:
    """Names, modes and contents of everything under root."""
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        h.update(str(p.relative_to(root)).encode())
        h.update(oct(p.lstat().st_mode).encode())
        if p.is_file() and not p.is_symlink():
            h.update(p.read_bytes())
    return h.hexdigest()


@pytest.fixture
def sentinel(tmp_path):
    """A tree of someone's files beside every run folder the tests name."""
    root = tmp_path / "sentinel"
    (root / "sub").mkdir(parents=True)
    (root / "keep.txt").write_text("keep me\n")
    (root / "sub" / "data.csv").write_text("1,2,3\n")
    return root


def cli(argv: list[str], capsys) -> tuple[int, str]:
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's own usage errors
        code = int(exc.code or 0)
    captured = capsys.readouterr()
    return code, captured.out + captured.err


def case_file(tmp_path: Path, text: str, name: str = "mycase") -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(textwrap.dedent(text))
    return path


def marked(tmp_path: Path, name: str = "old-run") -> Path:
    """A folder an earlier harness command made."""
    folder = tmp_path / name
    folder.mkdir()
    (folder / MARKER).write_text("{}")
    (folder / "index.html").write_text("old report")
    return folder


def user_folder(tmp_path: Path, name: str = "mine") -> Path:
    folder = tmp_path / name
    (folder / "sub").mkdir(parents=True)
    (folder / "keep.txt").write_text("k")
    return folder


#: id -> (argv from tmp_path, exit code, words the message must hold). A setup may create
#: files first: it takes tmp_path and returns the argv.
Setup = Callable[[Path], list]
CASES: dict[str, tuple[Setup, int, str]] = {
    # -- folders: nothing the harness did not make is replaced or deleted ------------------
    "force-on-a-user-folder": (
        lambda t: ["run", *SMALL, "--out", user_folder(t), "--force"],
        1,
        "was not made by the harness",
    ),
    "user-folder-without-force": (
        lambda t: ["run", *SMALL, "--out", user_folder(t)],
        1,
        "was not made by the harness",
    ),
    "dot-dot-in-out": (
        lambda t: ["run", *SMALL, "--out", f"{user_folder(t)}/sub/..", "--force"],
        1,
        "without '..'",
    ),
    "out-is-a-file": (lambda t: ["run", *SMALL, "--out", _file(t)], 1, "is a file"),
    "out-is-a-symlink": (
        lambda t: ["run", *SMALL, "--out", _link(t, marked(t)), "--force"],
        1,
        "symbolic link",
    ),
    "out-in-a-read-only-place": (
        lambda t: ["run", *SMALL, "--out", "/sys/harness-test-run"],
        1,
        "permission denied",
    ),
    "out-with-a-space": (lambda t: ["run", *SMALL, "--out", t / "my runs" / "a"], 1, "spaces"),
    "out-with-a-newline": (lambda t: ["run", *SMALL, "--out", t / "a\nb"], 1, "control characters"),
    "marked-without-force": (lambda t: ["run", *SMALL, "--out", marked(t)], 1, "--force"),
    "verify-into-a-user-folder": (
        lambda t: ["verify", "hele-shaw", "--out", user_folder(t)],
        1,
        "was not made by the harness",
    ),
    "verify-into-a-run-without-force": (
        lambda t: ["verify", "hele-shaw", "--out", marked(t)],
        1,
        "--force",
    ),
    "validate-into-a-user-folder": (
        lambda t: ["validate", "--quick", "--out", user_folder(t)],
        1,
        "was not made by the harness",
    ),
    "sweep-into-a-user-folder": (
        lambda t: ["sweep", "--re", "10,100", *SMALL, "--out", user_folder(t), "--force"],
        1,
        "was not made by the harness",
    ),
    "report-of-a-user-folder": (lambda t: ["report", user_folder(t)], 1, "summary.json"),
    "report-of-nothing": (lambda t: ["report", t / "missing"], 1, "does not exist"),
    "rerun-of-a-user-folder": (
        lambda t: ["run", "--case-dir", user_folder(t)],
        1,
        "neither an OpenFOAM case",
    ),
    "rerun-with-a-space": (lambda t: ["run", "--case-dir", t / "a b"], 1, "spaces"),
    # -- strings that would reach a dictionary, a script or a shell -------------------------
    "description-with-a-newline": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, 'description = "x\\n#include \\"/etc/hostname\\""\n'),
        ],
        1,
        "description",
    ),
    "description-with-a-bell": (
        lambda t: ["run", *SMALL, "--case", case_file(t, 'description = "x\\u0007y"\n')],
        1,
        "description",
    ),
    "case-name-with-a-semicolon": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "", name="x;rm")],
        1,
        "case name",
    ),
    "case-name-with-quotes": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "", name="a'b")],
        1,
        "case name",
    ),
    "scheme-with-an-include": (
        lambda t: ["run", *SMALL, "--set", 'convectionScheme=upwind; #include "/etc/passwd"'],
        1,
        "'convectionScheme'",
    ),
    "switch-with-a-directive": (
        lambda t: ["run", *SMALL, "--set", "settling=on; #calc x"],
        1,
        "'settling'",
    ),
    "description-not-a-string": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "description = 5\n")],
        1,
        "'description' must be a string",
    ),
    # -- case files: types are what they say ------------------------------------------------
    "closed-as-a-string": (
        lambda t: ["run", *SMALL, "--case", case_file(t, 'closed = "false"\n')],
        1,
        "'closed'",
    ),
    "periodic-as-a-string": (
        lambda t: ["run", *SMALL, "--case", case_file(t, 'periodic = "yes"\n')],
        1,
        "'periodic'",
    ),
    "cells-as-a-boolean": (
        lambda t: ["run", "--quiet", "--case", case_file(t, "[parameters]\ncellsX = true\n")],
        1,
        "'cellsX'",
    ),
    "reynolds-not-a-number": (
        lambda t: ["run", *SMALL, "--case", case_file(t, 'reynolds = "abc"\n')],
        1,
        "'reynolds'",
    ),
    "reynolds-infinite": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "reynolds = inf\n")],
        1,
        "'reynolds'",
    ),
    "parameters-not-a-table": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "parameters = 5\n")],
        1,
        "[parameters]",
    ),
    "regions-not-tables": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "regions = 5\n")],
        1,
        "regions",
    ),
    "region-value-not-a-number": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, '[[regions]]\nx0 = 0\ny0 = 0\nx1 = 0.5\ny1 = 0.1\nC = "abc"\n'),
        ],
        1,
        "'C'",
    ),
    "region-missing-a-corner": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, "[[regions]]\nx0 = 0\ny0 = 0\nx1 = 0.5\nC = 0.1\n"),
        ],
        1,
        "region 1 needs",
    ),
    "region-with-an-extra-key": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, "[[regions]]\nx0 = 0\ny0 = 0\nx1 = 0.5\ny1 = 0.1\nC = 0.1\nz = 1\n"),
        ],
        1,
        "region 1 needs",
    ),
    "region-outside-the-slot": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, "[[regions]]\nx0 = 0\ny0 = 0\nx1 = 2.0\ny1 = 0.1\nC = 0.1\n"),
        ],
        1,
        "inside the slot",
    ),
    "region-upside-down": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, "[[regions]]\nx0 = 0.5\ny0 = 0\nx1 = 0.2\ny1 = 0.1\nC = 0.1\n"),
        ],
        1,
        "x0 < x1",
    ),
    "region-above-packing": (
        lambda t: [
            "run",
            *SMALL,
            "--case",
            case_file(t, "[[regions]]\nx0 = 0\ny0 = 0\nx1 = 0.5\ny1 = 0.1\nC = 0.7\n"),
        ],
        1,
        "closePacking",
    ),
    "unknown-key-in-a-case-file": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "reynold = 10\n")],
        1,
        "unknown keys ['reynold']",
    ),
    "unknown-parameter-in-a-case-file": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "[parameters]\nviscosity = 0.01\n")],
        1,
        "unknown parameter 'viscosity'",
    ),
    "toml-syntax-error": (
        lambda t: ["run", *SMALL, "--case", case_file(t, "[parameters\nmuFluid = 1\n")],
        1,
        "line 1",
    ),
    "missing-case-file": (
        lambda t: ["run", *SMALL, "--case", t / "none.toml"],
        1,
        "not found; known cases",
    ),
    # -- parameters: ranges, types and relations --------------------------------------------
    "unknown-parameter": (
        lambda t: ["run", *SMALL, "--set", "bogus=1"],
        1,
        "unknown parameter 'bogus'",
    ),
    "not-a-number": (lambda t: ["run", *SMALL, "--set", "muFluid=abc"], 1, "'muFluid'"),
    "nan": (lambda t: ["run", *SMALL, "--set", "muFluid=nan"], 1, "'muFluid'"),
    "infinity": (lambda t: ["run", *SMALL, "--set", "rhoParticle=inf"], 1, "'rhoParticle'"),
    "fraction-of-a-cell": (lambda t: ["run", "--quiet", "--set", "cellsX=2.5"], 1, "'cellsX'"),
    "switch-as-a-number": (lambda t: ["run", *SMALL, "--set", "settling=2"], 1, "'settling'"),
    "set-without-equals": (
        lambda t: ["run", *SMALL, "--set", "muFluid"],
        1,
        "--set expects name=value",
    ),
    "viscosity-out-of-range": (
        lambda t: ["run", *SMALL, "--set", "muFluid=-3"],
        1,
        "[1e-06, 1000] Pa s",
    ),
    "grain-wider-than-the-slot": (
        lambda t: ["run", *SMALL, "--set", "dParticle=0.01"],
        1,
        "'dParticle' = 0.01 must be below aperture",
    ),
    "grain-wider-than-a-cell": (
        lambda t: ["run", *SMALL, "--set", "aperture=0.05", "--set", "dParticle=0.06"],
        1,
        "'dParticle'",
    ),
    "grain-wider-than-an-mppic-cell": (
        lambda t: [
            "run",
            "--quiet",
            "--method",
            "mppic",
            "--cells",
            "400",
            "100",
            "--set",
            "aperture=0.02",
            "--set",
            "dParticle=0.004",
        ],
        1,
        "MP-PIC cell size",
    ),
    "inlet-above-packing": (
        lambda t: ["run", *SMALL, "--set", "inletConcentration=0.65"],
        1,
        "must be below closePacking",
    ),
    "packing-below-the-inlet": (
        lambda t: ["run", *SMALL, "--set", "closePacking=0.15"],
        1,
        "closePacking",
    ),
    "cutoff-wider-than-packing": (
        lambda t: ["run", *SMALL, "--set", "packingCutoffWidth=0.7"],
        1,
        "'packingCutoffWidth'",
    ),
    "weno-with-euler": (
        lambda t: ["run", *SMALL, "--set", "timeIntegration=Euler"],
        1,
        "WENO5 needs timeIntegration RK3 or SSPRK43",
    ),
    "unknown-scheme": (
        lambda t: ["run", *SMALL, "--set", "convectionScheme=linear"],
        1,
        "one of upwind",
    ),
    "write-interval-below-the-step": (
        lambda t: ["run", *SMALL, "--set", "writeInterval=1e-4"],
        1,
        "'writeInterval'",
    ),
    "write-interval-past-the-end": (
        lambda t: ["run", "--quiet", "--cells", "20", "5", "--set", "writeInterval=5"],
        1,
        "no field would be written",
    ),
    "end-before-the-first-step": (
        lambda t: ["run", "--quiet", "--end-time", "0.001"],
        1,
        "'endTime' = 0.001 must be at least deltaT",
    ),
    "absurd-time-step": (
        lambda t: ["run", "--quiet", "--set", "deltaT=1", "--set", "writeInterval=1"],
        1,
        "maxParticleCourant",
    ),
    "too-many-cells": (
        lambda t: ["run", "--quiet", "--method", "concentration", "--cells", "20000", "20000"],
        1,
        "this machine",
    ),
    "cells-zero": (lambda t: ["run", "--quiet", "--cells", "0", "5"], 2, "--cells"),
    "cells-not-a-number": (lambda t: ["run", "--quiet", "--cells", "a", "5"], 2, "--cells"),
    "particle-courant-out-of-range": (
        lambda t: ["run", *SMALL, "--set", "maxParticleCourant=1e6"],
        1,
        "'maxParticleCourant'",
    ),
    # -- one precedence: flags that set the same entry are refused ---------------------------
    "re-and-mu": (
        lambda t: ["run", *SMALL, "--re", "10", "--set", "muFluid=1e-3"],
        2,
        "--re and --set muFluid",
    ),
    "cells-and-set-cells": (
        lambda t: ["run", *SMALL, "--set", "cellsX=30"],
        2,
        "--cells and --set cellsX",
    ),
    "end-time-and-set-end-time": (
        lambda t: ["run", *SMALL, "--set", "endTime=2"],
        2,
        "--end-time and --set endTime",
    ),
    "set-twice": (
        lambda t: ["run", *SMALL, "--set", "muFluid=1", "--set", "muFluid=2"],
        2,
        "given twice",
    ),
    "re-too-large": (lambda t: ["run", *SMALL, "--re", "5e6"], 1, "Re can be 0.001 to 1e+06"),
    "re-too-small": (lambda t: ["run", *SMALL, "--re", "1e-4"], 1, "Re can be"),
    "re-not-a-number": (lambda t: ["run", *SMALL, "--re", "abc"], 2, "argument --re"),
    "re-negative": (lambda t: ["run", *SMALL, "--re", "-5"], 2, "argument --re"),
    "re-infinite": (lambda t: ["run", *SMALL, "--re", "inf"], 2, "argument --re"),
    "re-nan": (lambda t: ["run", *SMALL, "--re", "nan"], 2, "argument --re"),
    "watchdog-zero": (lambda t: ["run", *SMALL, "--watchdog", "0"], 2, "--watchdog"),
    "unknown-method": (lambda t: ["run", *SMALL, "--method", "dem"], 2, "--method"),
    "case-dir-with-set": (
        lambda t: ["run", "--case-dir", t, "--set", "muFluid=1"],
        2,
        "--case-dir reruns",
    ),
    "case-dir-with-force": (lambda t: ["run", "--case-dir", t, "--force"], 2, "--case-dir reruns"),
    # -- sweeps -----------------------------------------------------------------------------
    "sweep-negative-re": (
        lambda t: ["sweep", "--re", "10,-3", *SMALL],
        2,
        "Reynolds numbers must be",
    ),
    "sweep-negative-uncertainty": (
        lambda t: ["sweep", "--re", "10,100", "--uncertainty", "-5", *SMALL],
        2,
        "--uncertainty",
    ),
    "sweep-sets-mu": (
        lambda t: ["sweep", "--re", "10,100", "--set", "muFluid=1e-3", *SMALL],
        2,
        "--set muFluid does not apply",
    ),
    "sweep-re-out-of-range": (
        lambda t: ["sweep", "--re", "10,1e7", *SMALL, "--out", t / "sw"],
        1,
        "Re can be",
    ),
    # -- verify flags name themselves -------------------------------------------------------
    "verify-concentration-nan": (
        lambda t: ["verify", "settling", "--concentration", "nan"],
        2,
        "--concentration",
    ),
    "seeds-without-mppic": (
        lambda t: ["run", *SMALL, "--method", "concentration", "--seeds", "3"],
        2,
        "only MP-PIC has random seeds",
    ),
    "seeds-zero": (
        lambda t: ["run", *SMALL, "--seeds", "0"],
        2,
        "whole number of seeds from 1 to 100, got 0",
    ),
    "seeds-too-many": (
        lambda t: ["sweep", "--re", "10,100", "--seeds", "101"],
        2,
        "whole number of seeds from 1 to 100, got 101",
    ),
    "seeds-past-the-seed-range": (
        lambda t: ["run", *SMALL, "--set", "randomSeed=999999", "--seeds", "5"],
        1,
        "reaches seed 1000003, outside randomSeed's range",
    ),
    "verify-concentration-above-packing": (
        lambda t: ["verify", "settling", "--concentration", "0.9"],
        1,
        "--concentration 0.9 must be at most closePacking - packingCutoffWidth = 0.58",
    ),
    "verify-concentration-in-the-packing-band": (
        lambda t: ["verify", "sedimentation", "--method", "mppic", "--concentration", "0.59"],
        1,
        "the particles pack rather than settle",
    ),
    "verify-viscosity-out-of-range": (
        lambda t: ["verify", "settling", "--viscosity", "5000"],
        1,
        "--viscosity 5000",
    ),
    "verify-grain-wider-than-the-slot": (
        lambda t: ["verify", "settling", "--diameter", "0.01"],
        1,
        "--diameter 0.01",
    ),
    "verify-a-check-the-method-lacks": (
        lambda t: ["verify", "advection", "--method", "mppic"],
        2,
        "not a check of the MP-PIC",
    ),
    "verify-an-option-the-check-lacks": (
        lambda t: ["verify", "mass", "--viscosity", "0.01"],
        2,
        "--viscosity does not apply",
    ),
    "verify-scheme-elsewhere": (
        lambda t: ["verify", "hele-shaw", "--scheme", "WENO5"],
        2,
        "--scheme does not apply",
    ),
    "unknown-check": (lambda t: ["verify", "dem"], 2, "invalid choice"),
    "unknown-command": (lambda t: ["simulate"], 2, "invalid choice"),
}


def _file(tmp_path: Path) -> Path:
    path = tmp_path / "afile"
    path.write_text("x")
    return path


def _link(tmp_path: Path, target: Path) -> Path:
    link = tmp_path / "link"
    link.symlink_to(target)
    return link


@pytest.mark.parametrize("name", list(CASES))
def test_bad_input_is_refused_cleanly(name, tmp_path, sentinel, capsys, monkeypatch):
    setup, code, words = CASES[name]
    monkeypatch.setenv("HOME", str(sentinel))
    before = tree_hash(sentinel)
    argv = setup(tmp_path)
    watched = [Path(a) for a in argv if isinstance(a, Path) and Path(a).exists()]
    watched_before = {p: tree_hash(p) for p in watched if p.is_dir()}
    got, text = cli(argv, capsys)
    assert got == code, text
    assert words in text, text
    assert "Traceback" not in text
    assert tree_hash(sentinel) == before
    for p, h in watched_before.items():
        assert tree_hash(p) == h, f"{p} changed"


def test_home_and_the_repository_are_never_replaced(tmp_path, sentinel, capsys, monkeypatch):
    # `--out ~ --force` and `--out . --force` used to wipe the folder.
    monkeypatch.setenv("HOME", str(sentinel))
    before = tree_hash(sentinel)
    code, text = cli(["run", *SMALL, "--out", "~", "--force"], capsys)
    assert code == 1 and "was not made by the harness" in text
    monkeypatch.chdir(sentinel)
    code, text = cli(["run", *SMALL, "--out", ".", "--force"], capsys)
    assert code == 1 and "was not made by the harness" in text
    assert tree_hash(sentinel) == before


def test_a_second_writer_is_refused(tmp_path, capsys):
    folder = marked(tmp_path)
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time; from harness.folders import lock; "
            f"lock({str(folder)!r}); print('held', flush=True); time.sleep(30)",
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "held"
        code, text = cli(["run", *SMALL, "--out", folder, "--force"], capsys)
        assert code == 1 and "being written by another harness command" in text, text
        assert (folder / "index.html").read_text() == "old report"  # nothing replaced
    finally:
        holder.kill()
        holder.wait()


# -- results that cannot be trusted ------------------------------------------------------------


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A tiny run of both methods, finished, to break afterwards."""
    out = tmp_path_factory.mktemp("fin") / "run"
    assert main(["run", *SMALL, "--out", str(out)]) == 0
    return out


def copy_case(finished: Path, tmp_path: Path, method: str) -> Path:
    import shutil

    dest = tmp_path / method
    shutil.copytree(finished / method, dest)
    return dest


@pytest.mark.parametrize(
    "damage, words",
    [
        ("nan", "non-finite values"),
        ("empty", "is empty"),
        ("truncated", "is truncated"),
    ],
)
def test_a_broken_field_makes_the_method_failed(finished, tmp_path, capsys, damage, words):
    case = copy_case(finished, tmp_path, "concentration")
    field = case / "0.02" / "C"
    text = field.read_text()
    if damage == "nan":
        # the first cell value of the internal field becomes NaN
        start = text.index("(\n", text.index("internalField")) + 2
        end = text.index("\n", start)
        field.write_text(text[:start] + "nan" + text[end:])
    elif damage == "empty":
        field.write_text("")
    else:
        field.write_text(text[: len(text) // 2])
    other = copy_case(finished, tmp_path, "mppic")
    code, out = cli(["compare", case, other, "--out", tmp_path / "cmp"], capsys)
    assert code == 1, out
    assert words in out and "C at t = 0.02 s" in out and str(field) in out
    assert "Traceback" not in out
    summary = json.loads((tmp_path / "cmp" / "results" / "summary.json").read_text())
    assert summary["cases"]["concentration"]["status"] == "failed"


@pytest.mark.parametrize(
    "damage, words",
    [
        ("metrics-truncated", "metrics.csv has no rows"),
        ("metrics-garbage", "metrics.csv"),
        ("fields-missing", "fields.npz holds no fields"),
        ("fields-garbage", "is not a valid fields file"),
        ("summary-garbage", "is not valid JSON"),
        ("summary-list", "is not a harness summary"),
    ],
)
def test_report_refuses_missing_or_corrupt_results(finished, tmp_path, capsys, damage, words):
    import shutil

    run = tmp_path / "run"
    shutil.copytree(finished, run)
    results = run / "results"
    if damage == "metrics-truncated":
        lines = (results / "metrics.csv").read_text().splitlines()
        (results / "metrics.csv").write_text("\n".join(lines[:2]) + "\n")
    elif damage == "metrics-garbage":
        (results / "metrics.csv").write_bytes(b"\x00\xff\x00garbage")
    elif damage == "fields-missing":
        (results / "fields.npz").unlink()
    elif damage == "fields-garbage":
        (results / "fields.npz").write_bytes(b"not a zip file at all")
    elif damage == "summary-garbage":
        (results / "summary.json").write_text("{not json")
    else:
        (results / "summary.json").write_text("[]")
    code, out = cli(["report", run], capsys)
    assert code == 1, out
    assert words in out and "Traceback" not in out
    # no stale report left looking current
    assert not (run / "index.html").exists()
    assert not (run / "figures" / "fields.png").exists()


def test_a_hand_edit_that_breaks_the_dictionary_is_reported(finished, tmp_path, capsys):
    case = copy_case(finished, tmp_path, "concentration")
    params = case / "constant" / "caseParameters"
    params.write_text(
        params.read_text().replace("muFluid             0.001;", "muFluid             0.001")
    )
    code, out = cli(["run", "--case-dir", case, "--quiet"], capsys)
    assert code == 1, out
    assert "caseParameters" in out or "controlDict" in out, out
    assert "Traceback" not in out


def test_compare_of_different_apertures_writes_nothing(finished, tmp_path, capsys):
    a = copy_case(finished, tmp_path, "concentration")
    b = copy_case(finished, tmp_path, "mppic")
    params = b / "constant" / "caseParameters"
    params.write_text(
        params.read_text().replace("aperture            0.005;", "aperture            0.006;")
    )
    code, out = cli(["compare", a, b, "--out", tmp_path / "cmp"], capsys)
    assert code == 1 and "aperture 0.005 vs 0.006" in out, out
    assert not (tmp_path / "cmp").exists()


def test_internal_errors_say_they_are_bugs(monkeypatch, capsys):
    from harness import cli as cli_module

    def broken(args):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setitem(cli_module.COMMANDS, "report", broken)
    code, out = cli(["report", "x"], capsys)
    assert code == 70
    assert "internal error (a bug in the harness" in out and "ZeroDivisionError" in out
    log = out.split("the traceback is in ")[1].strip()
    assert "Traceback" in Path(log).read_text() and "Traceback" not in out
    os.unlink(log)


def test_the_case_name_follows_the_effective_reynolds_number(tmp_path, capsys):
    from harness.case.case import Overrides, build_case

    case, _ = build_case(None, Overrides(reynolds=10.0, assignments=["aperture=0.01"]))
    # --re is applied last: the case is at Re 10 with the new aperture, and says so
    assert case.reynolds == pytest.approx(10.0) and case.name == "paper-re10"
    case, _ = build_case(None, Overrides(assignments=["muFluid=0.01"]))
    assert case.name == "paper-re100" and "Re = 100" in case.description
    case, notes = build_case(None, Overrides(end_time=0.2))
    assert case.parameters["writeInterval"] == 0.2 and "writeInterval lowered" in notes[0]
