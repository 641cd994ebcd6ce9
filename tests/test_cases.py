"""Case parameters, rendering and the OpenFOAM-native workflow (edit, rerun)."""

import subprocess

import pytest
from foamlib import FoamFile

from harness.case.case import load_case, paper_case
from harness.case.parameters import PARAMETERS
from harness.case.render import render_case
from harness.errors import HarnessError
from harness.results.fields import read_balance
from harness.run.runner import run_case


@pytest.mark.parametrize("re, mu", [(10, 0.1), (100, 0.01), (1000, 0.001)])
def test_reynolds_sets_the_viscosity(re, mu):
    case = paper_case(re)
    assert case.parameters["muFluid"] == pytest.approx(mu)
    assert case.reynolds == pytest.approx(re)


@pytest.mark.parametrize("name", ["paper-re10", "paper-re100", "paper-re1000"])
def test_paper_case_files(name):
    case = load_case(name).validate()
    assert case.parameters["cellsX"] == 100 and case.parameters["cellsY"] == 25
    assert case.parameters["deltaT"] == 5e-3 and case.parameters["endTime"] == 4.0


def test_unknown_parameter_lists_the_allowed_names():
    with pytest.raises(HarnessError, match=r"unknown parameter 'viscosity'.*muFluid"):
        paper_case(100).set("viscosity", 0.01)


@pytest.mark.parametrize(
    "name, value, pattern",
    [
        ("muFluid", -1.0, r"'muFluid' = -1.0 is outside the allowed range \[1e-06, 1000\] Pa s"),
        ("cellsX", 0, r"'cellsX' = 0 is outside the allowed range"),
        ("inletConcentration", 0.65, r"'inletConcentration' = 0.65 must be below closePacking"),
        ("convectionScheme", "linear", r"allowed: one of upwind, vanLeer"),
    ],
)
def test_out_of_range_values_name_the_field_and_range(name, value, pattern):
    case = paper_case(100)
    case.set(name, value)
    with pytest.raises(HarnessError, match=pattern):
        case.validate()


def test_bad_types_are_rejected():
    with pytest.raises(HarnessError, match=r"'cellsX' = '2\.5' is not a valid int"):
        paper_case(100).set("cellsX", "2.5")
    with pytest.raises(HarnessError, match="'settling'"):
        paper_case(100).set("settling", "maybe")


def test_every_parameter_reaches_the_case_dictionary(tmp_path):
    case = paper_case(100)
    case_dir = render_case(case, "concentration", tmp_path / "c")
    d = FoamFile(case_dir / "constant" / "caseParameters")
    for name, spec in PARAMETERS.items():
        # an option added after the paper's cases is written once a case sets it
        assert (name in d) != (spec.written_when_set and case.parameters[name] == spec.default), (
            name
        )
    assert float(d["muFluid"]) == pytest.approx(0.01)
    assert list(d["gravity"]) == [0, -9.81, 0]


def test_case_tree_is_idiomatic(tmp_path):
    case_dir = render_case(paper_case(100), "concentration", tmp_path / "c")
    for rel in (
        "0.orig/C",
        "0.orig/p_rgh",
        "0.orig/Us",
        "constant/caseParameters",
        "system/blockMeshDict",
        "system/controlDict",
        "system/fvSchemes",
        "system/fvSolution",
        "Allrun",
        "Allclean",
        "case.foam",
    ):
        assert (case_dir / rel).exists(), rel
    for rel in ("system/blockMeshDict", "system/controlDict", "0.orig/C"):
        text = (case_dir / rel).read_text()
        assert "FoamFile" in text and '#include "<constant>/caseParameters"' in text


def test_render_refuses_a_non_empty_folder(tmp_path):
    render_case(paper_case(100), "concentration", tmp_path / "c")
    with pytest.raises(HarnessError, match="not empty"):
        render_case(paper_case(100), "concentration", tmp_path / "c")


def test_a_user_edit_of_the_dictionary_is_what_reruns(tmp_path):
    case = paper_case(100)
    case.set("endTime", 0.1)
    case.set("writeInterval", 0.05)
    case.set("cellsX", 20)
    case.set("cellsY", 5)
    case_dir = render_case(case, "concentration", tmp_path / "c")
    assert run_case(case_dir).ok
    first_in = read_balance(case_dir)["cumulativeIn"].iloc[-1]
    # An OpenFOAM user halves the inlet concentration and reruns with plain Allrun.
    subprocess.run(["./Allclean"], cwd=case_dir, check=True)
    FoamFile(case_dir / "constant" / "caseParameters")["inletConcentration"] = 0.1
    assert run_case(case_dir).ok
    assert read_balance(case_dir)["cumulativeIn"].iloc[-1] == pytest.approx(first_in / 2, rel=1e-9)


@pytest.mark.parametrize("method", ["concentration", "mppic"])
@pytest.mark.parametrize(
    "entry, value, message",
    [
        (
            "inletConcentration",
            0.65,
            "Parameter 'inletConcentration' = 0.65 must be below closePacking = 0.6",
        ),
        ("deltaT", 0, "Parameter 'deltaT' = 0 is outside the allowed range [1e-08, 10]"),
        ("leakOffRate", -1, "Parameter 'leakOffRate' = -1 is outside the allowed range [0, 1000]"),
    ],
)
def test_a_hand_edited_value_out_of_range_stops_the_solver_clearly(
    tmp_path, method, entry, value, message
):
    # The harness checks its own parameters; these checks are the solvers' own, for a user
    # who edits caseParameters and reruns ./Allrun (deltaT 0 used to loop at t = 0 forever,
    # a concentration above packing used to run).
    case = paper_case(100)
    case.set("endTime", 0.02)
    case.set("writeInterval", 0.02)
    case.set("cellsX", 20)
    case.set("cellsY", 5)
    case_dir = render_case(case, method, tmp_path / method)
    FoamFile(case_dir / "constant" / "caseParameters")[entry] = value
    result = run_case(case_dir, watchdog=60)
    assert result.status == "failed", result
    log = next(case_dir.glob("log.*Foam")).read_text()
    assert message in log


def test_a_volume_fraction_above_packing_in_0_stops_the_solver(tmp_path):
    case = paper_case(100)
    case.set("endTime", 0.02)
    case.set("writeInterval", 0.02)
    case.set("cellsX", 20)
    case.set("cellsY", 5)
    case_dir = render_case(case, "concentration", tmp_path / "c")
    # A user adds a setFields box of C = 0.7, above close packing (0.6).
    set_fields = case_dir / "system" / "setFieldsDict"
    text = set_fields.read_text()
    assert "regions\n(\n);" in text
    set_fields.write_text(
        text.replace(
            "regions\n(\n);",
            """regions
(
    boxToCell { box (0 0 -1) (0.2 0.1 1); fieldValues ( volScalarFieldValue C 0.7 ); }
);""",
        )
    )
    result = run_case(case_dir, watchdog=60)
    assert result.status == "failed", result
    assert (
        "Field C at time 0, cells: values in [0, 0.7] are outside the allowed range "
        "[0, 0.6] (closePacking)"
    ) in (case_dir / "log.concentrationTransportFoam").read_text()
