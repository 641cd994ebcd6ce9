"""Aperture fields (harness/case/aperture.py, solvers/proppantModels/aperture/slotAperture):
the profiles, the CSV table and its errors, what both solvers see, and the tapering
Hele-Shaw slot of both methods."""

import re

import numpy as np
import pytest

from harness.case.aperture import aperture_at, load_aperture_csv
from harness.case.case import load_case, paper_case
from harness.case.render import render_case
from harness.checks.verify import hele_shaw
from harness.checks.verify.core import run_check_case
from harness.errors import HarnessError
from harness.results.fields import read_field, read_grid, time_names


def write_csv(path, x, y, w):
    rows = ["x,y,aperture"] + [
        f"{float(xi)!r},{float(yj)!r},{float(w(xi, yj))!r}" for yj in y for xi in x
    ]
    path.write_text("\n".join(rows) + "\n")
    return path


def wavy(x, y):
    """A table that is neither linear nor separable."""
    return 0.004 + 0.001 * np.sin(3.0 * x) * np.cos(5.0 * y) + 0.0005 * x * y


def table_case(tmp_path, **extra):
    write_csv(tmp_path / "gap.csv", np.linspace(0, 1, 6), np.linspace(0, 0.25, 4), wavy)
    extras = "".join(f"{k} = {v!r}\n" for k, v in extra.items())
    (tmp_path / "slot.toml").write_text(
        'aperture_table = "gap.csv"\n' + extras + '[parameters]\napertureProfile = "table"\n'
    )
    return load_case(tmp_path / "slot.toml")


# -- the profiles -------------------------------------------------------------------------


def test_a_linear_profile_runs_from_the_aperture_to_its_end_along_its_axis():
    case = paper_case(1000)
    case.set("apertureProfile", "linear")
    case.set("apertureEnd", 0.003)
    assert aperture_at(case, [0.0, 0.25, 1.0], [0.1, 0.1, 0.1]) == pytest.approx(
        [0.005, 0.0045, 0.003], rel=1e-12
    )
    case.set("apertureAxis", "y")
    assert aperture_at(case, [0.7, 0.7], [0.0, 0.125]) == pytest.approx([0.005, 0.004])


def test_the_table_is_bilinear_and_exact_for_a_bilinear_aperture(tmp_path):
    def bilinear(x, y):
        return 0.003 + 0.001 * x + 0.004 * y + 0.002 * x * y

    table = load_aperture_csv(write_csv(tmp_path / "t.csv", [0, 0.3, 1], [0, 0.1, 0.25], bilinear))
    x, y = np.random.default_rng(1).uniform([0, 0], [1, 0.25], (200, 2)).T
    assert table.at(x, y) == pytest.approx(bilinear(x, y), rel=1e-12)
    # beyond the grid: the edge value
    assert table.at([-1.0, 2.0], [0.1, 0.1]) == pytest.approx([bilinear(0, 0.1), bilinear(1, 0.1)])


@pytest.mark.parametrize(
    "text, message",
    [
        ("x,y,w\n0,0,1\n", "lacks aperture"),
        ("x,y,aperture\n0,0,0.004\n1,0,0.004\n0,1,0.004\n", "not a full rectangular grid"),
        ("x,y,aperture\n0,0,0.004\n1,0,0.004\n", "at least 2 distinct x and 2 distinct y"),
        ("x,y,aperture\n0,0,0.004\n1,0,-1\n0,1,0.004\n1,1,0.004\n", "must be > 0"),
        ("x,y,aperture\n0,0,0.004\n1,0,abc\n0,1,0.004\n1,1,0.004\n", "row 3"),
        ("x,y,aperture\n0,0,0.004\n0,0,0.004\n", "row 3 repeats"),
    ],
)
def test_a_bad_table_is_refused_with_the_reason(tmp_path, text, message):
    (tmp_path / "t.csv").write_text(text)
    with pytest.raises(HarnessError, match=message):
        load_aperture_csv(tmp_path / "t.csv")


def test_a_table_must_cover_the_slot(tmp_path):
    write_csv(tmp_path / "gap.csv", [0, 0.5], [0, 0.25], wavy)
    (tmp_path / "slot.toml").write_text(
        'aperture_table = "gap.csv"\n[parameters]\napertureProfile = "table"\n'
    )
    case = load_case(tmp_path / "slot.toml")
    with pytest.raises(HarnessError, match=r"must cover the slot x \[0, 1\] m"):
        case.validate(("concentration",))


def test_the_profile_and_the_table_must_go_together(tmp_path):
    case = paper_case(1000)
    case.set("apertureProfile", "table")
    with pytest.raises(HarnessError, match="needs the aperture grid"):
        case.validate(("concentration",))
    write_csv(tmp_path / "gap.csv", [0, 1], [0, 0.25], wavy)
    (tmp_path / "slot.toml").write_text('aperture_table = "gap.csv"\n')
    with pytest.raises(HarnessError, match="set apertureProfile = 'table'"):
        load_case(tmp_path / "slot.toml").validate()


def test_a_grain_must_fit_the_narrowest_aperture():
    case = paper_case(1000)
    case.set("apertureProfile", "linear")
    case.set("apertureEnd", 5e-4)
    case.set("dParticle", 6e-4)
    with pytest.raises(HarnessError, match=r"narrowest aperture of the linear profile, 0\.0005 m"):
        case.validate(("concentration",))


def test_what_a_varying_aperture_does_not_support_is_refused_by_name():
    case = paper_case(1000)
    case.set("apertureProfile", "linear")
    case.set("apertureEnd", 0.003)
    case.set("apertureAxis", "y")
    case.validate(("concentration",))  # the concentration method takes any inlet
    with pytest.raises(HarnessError, match="varies over the inlet"):
        case.validate(("mppic",))
    case.set("apertureAxis", "x")
    case.validate(("mppic",))
    case.set("initialConcentration", 0.1)
    with pytest.raises(HarnessError, match="MP-PIC's initial suspension"):
        case.validate(("mppic",))
    ported = load_case("two-port-slot")
    ported.set("apertureProfile", "linear")
    ported.set("apertureEnd", 0.003)
    with pytest.raises(HarnessError, match="with \\[\\[ports\\]\\] is not supported"):
        ported.validate()


def test_a_varying_aperture_is_written_where_a_user_edits_it(tmp_path):
    case = table_case(tmp_path)
    case.set("inletConcentration", 0.0)  # MP-PIC's inlet needs a uniform inlet aperture
    out = render_case(case, "mppic", tmp_path / "mppic")
    parameters = (out / "constant" / "caseParameters").read_text()
    assert re.search(r"\napertureProfile\s+table;", parameters)
    table = (out / "constant" / "apertureTable").read_text()
    assert "x   6(0 0.2 0.4 0.6 0.8 1);" in table and "w   24(" in table
    assert "fluidVolume*nuFluid" in (out / "system" / "fvSchemes").read_text()
    plain = render_case(paper_case(1000), "mppic", tmp_path / "plain")
    assert not (plain / "constant" / "apertureTable").exists()
    assert "apertureProfile" not in (plain / "constant" / "caseParameters").read_text()


# -- the solvers ---------------------------------------------------------------------------


@pytest.mark.parametrize("method", ["concentration", "mppic"])
def test_both_solvers_use_the_profile_python_computes(tmp_path, method):
    """The aperture field each solver writes is the table, bilinear at its cell centres
    (C++ slotAperture = Python aperture_at)."""
    case = table_case(tmp_path)
    case.name = "table-aperture"
    for name, value in (
        ("cellsX", 20),
        ("cellsY", 5),
        ("inletConcentration", 0.0),
        ("endTime", 0.01),
        ("writeInterval", 0.01),
    ):
        case.set(name, value)
    case_dir = run_check_case(case, method, tmp_path / "run")
    grid = read_grid(case_dir)
    written = read_field(case_dir, time_names(case_dir)[-1], "aperture", grid)
    xx, yy = np.meshgrid(grid.x, grid.y)
    assert written == pytest.approx(aperture_at(case, xx, yy), rel=1e-9)


@pytest.mark.parametrize("method", ["concentration", "mppic"])
@pytest.mark.parametrize("end", [0.0025, 0.008])
def test_the_pressure_drop_of_a_tapering_slot(tmp_path, method, end):
    """Narrowing (5 -> 2.5 mm) and widening (5 -> 8 mm) along the flow: the drop between
    the interior cell centres is the integral of 12 mu q / w^3 (MP-PIC: plus its fluid's
    Bernoulli term), within 1 %."""
    r = hele_shaw.run(method, tmp_path, aperture_profile="linear", aperture_end=end)
    d = r.details
    laminar = hele_shaw.tapered_drop(
        1e-3, d["flow_per_height"], d["x_a"], d["x_b"], d["aperture_a"], d["aperture_b"]
    )
    assert d["friction_drop"] == pytest.approx(laminar, rel=1e-6)
    assert (d["inertial_drop"] != 0) == (method == "mppic")
    assert r.rel_error <= 0.01, r.summary()


def test_a_table_file_name_reaches_the_dictionary_only_as_plain_text(tmp_path):
    write_csv(tmp_path / "gap;#include x.csv", [0, 1], [0, 0.25], wavy)
    (tmp_path / "slot.toml").write_text(
        'aperture_table = "gap;#include x.csv"\n[parameters]\napertureProfile = "table"\n'
        "inletConcentration = 0.0\n"
    )
    out = render_case(load_case(tmp_path / "slot.toml"), "mppic", tmp_path / "mppic")
    text = (out / "constant" / "apertureTable").read_text()
    assert "#include x" not in text and "From the case file's aperture_table." in text
