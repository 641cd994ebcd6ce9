"""A mesh per method ([concentration] and [mppic] tables of a case file) and comparing two
cases on different meshes (conservative remap onto the coarser grid)."""

import json
import tomllib

import numpy as np
import pandas as pd
import pytest
from foamlib import FoamFile

from harness.case.case import CASES_DIR, Case, Overrides, load_case
from harness.errors import HarnessError
from harness.results.fields import Grid
from harness.results.measure import check_comparable, difference_table
from harness.results.remap import overlap_weights, remap
from harness.run import pipeline

# -- the remap ------------------------------------------------------------------------------


@pytest.mark.parametrize("fine, coarse", [((25, 100), (10, 40)), ((25, 100), (7, 30))])
def test_remap_of_a_constant_field_is_the_constant(fine, coarse):
    assert remap(np.full(fine, 0.37), coarse) == pytest.approx(np.full(coarse, 0.37), rel=1e-14)


@pytest.mark.parametrize(
    "fine, coarse", [((25, 100), (10, 40)), ((25, 100), (7, 30)), ((10, 40), (25, 100))]
)
def test_remap_keeps_the_integral(fine, coarse):
    field = np.random.default_rng(1).random(fine)
    length, height = 1.0, 0.25

    def integral(f: np.ndarray) -> float:
        return float(f.sum()) * (length / f.shape[1]) * (height / f.shape[0])

    assert integral(remap(field, coarse)) == pytest.approx(integral(field), rel=1e-12)


def test_remap_to_the_same_shape_is_the_identity():
    field = np.random.default_rng(2).random((25, 100))
    assert np.array_equal(remap(field, (25, 100)), field)
    assert np.array_equal(overlap_weights(7, 7), np.eye(7))


def test_overlap_weights_average_the_covered_cells():
    # 3 cells onto 2: the first target cell is all of cell 0 and half of cell 1
    assert overlap_weights(3, 2) == pytest.approx(np.array([[2, 1, 0], [0, 1, 2]]) / 3)


# -- per-method parameters ------------------------------------------------------------------


def write_case(tmp_path, extra: str, name: str = "meshes"):
    """The paper case I's [parameters] on a small mesh, a short run, and extra tables."""
    data = tomllib.loads((CASES_DIR / "paper-re1000.toml").read_text())
    params = {
        **data["parameters"],
        "cellsX": 20,
        "cellsY": 5,
        "endTime": 0.4,
        "writeInterval": 0.2,
    }
    lines = [f"reynolds = {data['reynolds']}", "", "[parameters]"]
    lines += [f"{k} = {v!r}" for k, v in params.items()]
    path = tmp_path / f"{name}.toml"
    path.write_text("\n".join(lines) + "\n\n" + extra)
    return path


MPPIC_MESH = "[mppic]\ncellsX = 10\ncellsY = 4\n"


def test_a_method_table_gives_that_method_its_own_mesh(tmp_path):
    case = load_case(write_case(tmp_path, "[mppic]\ncellsX = 50\ncellsY = 12\n"))
    assert case.method_parameters == {"mppic": {"cellsX": 50, "cellsY": 12}}
    mppic, concentration = case.for_method("mppic"), case.for_method("concentration")
    assert (mppic.parameters["cellsX"], mppic.parameters["cellsY"]) == (50, 12)
    assert (concentration.parameters["cellsX"], concentration.parameters["cellsY"]) == (20, 5)
    assert mppic.method_parameters == {} and case.parameters["cellsX"] == 20
    case.validate()


def test_an_unknown_method_table_names_the_allowed_ones(tmp_path):
    with pytest.raises(HarnessError, match=r"unknown keys \['dem'\].*concentration, mppic"):
        load_case(write_case(tmp_path, "[dem]\ncellsX = 10\n"))


@pytest.mark.parametrize(
    "table, pattern",
    [
        (
            "cellsX = 0",
            r"\[mppic\] parameter 'cellsX' = 0 is outside the allowed range \[1, 100000\]",
        ),
        ("cellsX = 2.5", r"\[mppic\] parameter 'cellsX' = 2.5 is not a valid int; allowed: \[1, "),
        ("deltaT = -1.0", r"'deltaT' = -1.0 is outside the allowed range \[1e-08, 10\] s"),
        ("viscosity = 1.0", r"unknown parameter 'viscosity'; allowed names: .*muFluid"),
        ("length = 2.0", r"\[mppic\] 'length'.*same for both methods"),
    ],
)
def test_a_bad_value_in_a_method_table_names_the_parameter_and_range(tmp_path, table, pattern):
    with pytest.raises(HarnessError, match=pattern):
        load_case(write_case(tmp_path, f"[mppic]\n{table}\n"))


def test_each_method_is_validated_with_its_own_parameters(tmp_path):
    # MP-PIC's own 0.1 s step moves the inlet flow 2 of its 1 cm cells: refused for it only
    case = load_case(write_case(tmp_path, "[mppic]\ncellsX = 100\ndeltaT = 0.1\n"))
    case.for_method("concentration").validate(("concentration",))
    case.validate(("concentration",))
    with pytest.raises(HarnessError, match=r"'deltaT' = 0.1.*the mppic case"):
        case.validate(("mppic",))
    with pytest.raises(HarnessError, match=r"method 'dem' is not one of concentration, mppic"):
        case.for_method("dem")


def test_cells_on_the_command_line_set_both_methods_meshes(tmp_path):
    case = load_case(write_case(tmp_path, "[mppic]\ncellsX = 10\ncellsY = 4\nparcelsPerCell = 5\n"))
    notes = Overrides(cells=(20, 5)).apply(case, paper=False)
    assert case.method_parameters == {"mppic": {"parcelsPerCell": 5}}
    for m in ("concentration", "mppic"):
        assert case.for_method(m).parameters["cellsX"] == 20
    assert any("--cells" in n and "[mppic] cellsX, [mppic] cellsY" in n for n in notes), notes
    # nothing dropped: no note
    assert Overrides(cells=(40, 10)).apply(case, paper=False) == []


# -- comparing across meshes ----------------------------------------------------------------


class Fake:
    """What check_comparable and difference_table read of a measured case."""

    def __init__(self, label: str, grid: Grid, fields: dict[str, np.ndarray]):
        self.label, self.grid, self.fractions = label, grid, fields
        self.close_packing, self.threshold = 0.6, 0.1
        self.class_fractions: dict[str, dict[str, np.ndarray]] = {}  # one proppant

    @property
    def times(self):
        return list(self.fractions)

    def require_grid(self) -> Grid:
        return self.grid


def test_different_meshes_are_compared_on_the_coarser_grid():
    fine = np.random.default_rng(3).random((25, 100)) * 0.5
    a = Fake("a", Grid(1.0, 0.25, 0.005, 100, 25), {"1": fine})
    b = Fake("b", Grid(1.0, 0.25, 0.005, 40, 10), {"1": remap(fine, (10, 40))})
    table = difference_table(a, b)  # type: ignore[arg-type]
    # the fine field averaged onto the coarse grid is the coarse field: no difference
    assert table.mean_abs_difference.iloc[0] == pytest.approx(0.0, abs=1e-12)
    other = Fake("c", Grid(2.0, 0.25, 0.005, 40, 10), {"1": fine})
    with pytest.raises(HarnessError, match=r"different slots \(length 1 vs 2\)"):
        check_comparable(a, other)  # type: ignore[arg-type]


# -- end to end -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def mesh_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("meshes")
    case: Case = load_case(write_case(folder, MPPIC_MESH))
    return pipeline.run(case, "both", out=folder / "r", quiet=True)


def test_each_method_runs_on_its_own_mesh_and_they_are_compared(mesh_run):
    assert mesh_run.ok, "\n".join(mesh_run.lines())
    for method, cells in (("concentration", (20, 5)), ("mppic", (10, 4))):
        params = FoamFile(mesh_run.run_dir / method / "constant" / "caseParameters")
        assert (params["cellsX"], params["cellsY"]) == cells
    results = mesh_run.run_dir / "results"
    diff = pd.read_csv(results / "difference.csv")
    assert list(diff.time) == pytest.approx([0.2, 0.4])
    assert np.isfinite(diff.mean_abs_difference).all()
    assert (diff.mean_abs_difference >= 0).all() and (diff.mean_abs_difference < 0.2).all()
    summary = json.loads((results / "summary.json").read_text())
    assert summary["grids"] == {
        "concentration": {"nx": 20, "ny": 5},
        "MP-PIC": {"nx": 10, "ny": 4},
    }
    assert "grid" in summary
    assert (mesh_run.run_dir / "figures" / "difference.png").is_file()
    report = (mesh_run.run_dir / "report.md").read_text()
    assert "common 10 x 4 grid" in report and "10 x 4" in report and "20 x 5" in report
