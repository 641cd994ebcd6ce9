"""Several proppant classes: the multi-class settling closure (C++ against its Python
mirror, and the single-class closure it must reduce to), the case file's [[proppants]],
their rendering, and the concentration method carrying them (the closed-column check:
each class's slip, its mass, the order of the layers; a slot's inflow by class)."""

import subprocess
import sys

import numpy as np
import pytest
from test_closures import PAPER, run_closure_table

from harness.case.case import load_case, paper_case
from harness.case.proppants import ProppantClass, parse_class_concentrations
from harness.case.render import render_case
from harness.checks.verify import class_settling
from harness.closures import Closures, class_closures, class_slips, class_velocities
from harness.errors import HarnessError
from harness.results.fields import read_cloud, read_field, read_grid, time_names

FINE = ProppantClass("fine", 1.5e-4, 2650.0, 0.5)
COARSE = ProppantClass("coarse", 3e-4, 2650.0, 0.5)


def _mixture(*classes: tuple[float, float]) -> list[Closures]:
    base = Closures(**PAPER)
    return [class_closures(base, d, rho) for d, rho in classes]


# -- the closure ------------------------------------------------------------------------------


def test_identical_classes_settle_as_the_single_class():
    base = Closures(**PAPER)
    twins = _mixture((6e-4, 2500.0), (6e-4, 2500.0), (6e-4, 2500.0))
    for total in (0.01, 0.2, 0.45, 0.58):
        w = class_velocities(twins, [total / 3] * 3)
        single = (1 - total) * base.hindered_slip(total) * base.packing_cutoff(total)
        assert np.allclose(w, single, rtol=1e-12, atol=0)
        assert base.kynch_flux(total) == pytest.approx(total * w[0], rel=1e-12)


def test_slips_balance_drag_against_the_buoyant_weight_in_the_suspension():
    classes = _mixture((2e-4, 2650.0), (4e-4, 3300.0), (3e-4, 1050.0))
    c = [0.1, 0.1, 0.05]
    v = class_slips(classes, c)
    alpha_f = 1 - sum(c)
    rho_s = 1000.0 * alpha_f + 2650.0 * 0.1 + 3300.0 * 0.1 + 1050.0 * 0.05
    for k, vk in zip(classes, v, strict=True):
        weight = (k.rho_particle - rho_s) * 9.81 / (k.rho_particle * alpha_f)
        assert k.drag(vk, sum(c), k.mu_fluid) * vk == pytest.approx(weight, rel=1e-10)
    # 1050 kg/m^3 is lighter than this suspension (1313 kg/m^3): that class rises
    assert v[2] < 0 < v[0] < v[1]
    # no net volume flux relative to the slurry: sum C_i W_i + alpha_f W_f = 0 with the
    # fluid's W_f = -sum_j C_j v_j
    w = class_velocities(classes, c)
    assert float(np.dot(c, w)) == pytest.approx(alpha_f * float(np.dot(c, v)), rel=1e-12)


def test_settling_stops_for_every_class_at_packing_of_the_total():
    classes = _mixture((1.5e-4, 2650.0), (3e-4, 2650.0))
    assert np.all(class_velocities(classes, [0.3, 0.3]) == 0.0)
    assert np.all(class_velocities(classes, [0.2, 0.2]) > 0.0)


def test_cxx_class_closure_agrees_with_python_within_1e10(toolchain, tmp_path):
    classes = [(2e-4, 2650.0), (4e-4, 3300.0), (3e-4, 1050.0)]
    entries = (
        "proppantClasses { "
        + " ".join(
            f"k{i} {{ dParticle {d!r}; rhoParticle {rho!r}; }}"
            for i, (d, rho) in enumerate(classes)
        )
        + " }"
    )
    rows = [(0.0, 0.0, 0.0), (0.1, 0.1, 0.05), (0.01, 0.3, 0.0), (0.2, 0.2, 0.17), (0.3, 0.2, 0.1)]
    text = "(" + " ".join("(" + " ".join(map(repr, r)) + ")" for r in rows) + ")"
    table = run_closure_table(toolchain, tmp_path, entries, "-classConcentrations", text)
    python = _mixture(*classes)
    assert table.shape == (len(rows), 12)
    for row, c in zip(table, rows, strict=True):
        assert np.allclose(row[:3], c)
        assert np.allclose(row[3:6], class_slips(python, c), rtol=1e-10, atol=1e-15)
        # the solver's slips (and so its velocities) come from its Re(Q) table
        assert np.allclose(row[9:], row[3:6], rtol=1e-6, atol=1e-12)
        assert np.allclose(row[6:9], class_velocities(python, c), rtol=1e-6, atol=1e-9)


# -- the case file ----------------------------------------------------------------------------

BIDISPERSE = """
reynolds = 1000
[parameters]
cellsX = 30
cellsY = 8
endTime = 0.3
writeInterval = 0.1
[[proppants]]
name = "fine"
diameter = 1.5e-4
density = 2650
fraction = 0.25
[[proppants]]
name = "coarse"
diameter = 3e-4
density = 2650
fraction = 0.75
"""


def _case_file(tmp_path, text=BIDISPERSE, name="bi.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_a_case_file_carries_classes_and_the_mixture_parameters(tmp_path):
    case = load_case(_case_file(tmp_path))
    assert [c.name for c in case.proppants] == ["fine", "coarse"]
    assert case.value("dParticle") == 3e-4
    assert case.value("rhoParticle") == pytest.approx(2650.0)


@pytest.mark.parametrize(
    ("change", "words"),
    [
        (("fraction = 0.75", "fraction = 0.7"), ["sum to 0.95", "must sum to 1"]),
        (("diameter = 3e-4", "diameter = 3.0"), ["diameter = 3.0", "outside", "m"]),
        (
            ("density = 2650\nfraction = 0.75", "density = -1\nfraction = 0.75"),
            ["density", "outside"],
        ),
        (('name = "coarse"', 'name = "fine"'), ["names must differ"]),
        (('name = "coarse"', 'name = "co arse"'), ["name", "letter"]),
        (("[parameters]", "[parameters]\ndParticle = 2e-4"), ["dParticle", "own diameter"]),
        (("fraction = 0.25", "fraction = 0.25\ncolour = 1"), ["unknown keys", "colour"]),
        (("diameter = 3e-4", "diameter = 6e-3"), ["class coarse", "below aperture"]),
    ],
)
def test_bad_classes_are_refused_naming_the_field(tmp_path, change, words):
    text = BIDISPERSE.replace(*change)
    assert text != BIDISPERSE
    with pytest.raises(HarnessError) as err:
        load_case(_case_file(tmp_path, text)).validate(("concentration",))
    for word in words:
        assert word in str(err.value)


def test_an_explicit_initial_field_with_classes_is_refused():
    case = paper_case(1000)
    case.set_classes([FINE, COARSE])
    case.initial_fields["C"] = np.zeros(case.cells)
    with pytest.raises(HarnessError, match="initial C field"):
        case.validate(("concentration",))


def test_a_class_with_no_share_anywhere_is_refused(tmp_path):
    text = BIDISPERSE.replace("fraction = 0.25", "fraction = 0.0").replace(
        "fraction = 0.75", "fraction = 1.0"
    )
    with pytest.raises(HarnessError, match="fine: fraction = 0 and no stage"):
        load_case(_case_file(tmp_path, text)).validate(("mppic",))


def test_one_class_alone_is_refused():
    case = paper_case(1000)
    with pytest.raises(HarnessError, match="one class is the default proppant"):
        case.set_classes([FINE])


def test_mppic_injects_each_class_with_its_grain_and_density(tmp_path):
    case = load_case(_case_file(tmp_path))
    case.set("initialConcentration", 0.05)
    dest = render_case(case, "mppic", tmp_path / "mppic")
    cloud = (dest / "constant" / "kinematicCloudProperties").read_text()
    for name in ("fine", "coarse"):
        assert f"inlet_{name}" in cloud and f"initial0_{name}" in cloud
        assert f"rhoParticle     ${name}Density;" in cloud
        assert f"scale       ${name}Fraction;" in cloud
    assert "suspensionBuoyancy" in cloud and "referenceDiameter" in cloud
    assert "patchInjection" not in cloud  # the whole-wall inlet is a portInjection per class
    assert subprocess.run(["./Allrun"], cwd=dest, capture_output=True).returncode == 0
    last = time_names(dest)[-1]
    parcels = read_cloud(dest, last)
    total = parcels.particle_volume()
    # the balance file's mass in the slot (both classes 2650 kg/m^3) is the parcels'
    balance = np.loadtxt(dest / "postProcessing" / "proppantBalance" / "0" / "proppantBalance.dat")
    assert balance[-1, 1] / 2650.0 == pytest.approx(total, rel=1e-5)
    for k in case.proppants:
        mine = parcels.subset(parcels.of_class(k.diameter, k.density))
        assert mine.particle_volume() / total == pytest.approx(k.fraction, rel=0.02)
        assert len(mine.ids) > 100


def test_class_fields_render_with_the_total_and_the_shares(tmp_path):
    case = load_case(_case_file(tmp_path))
    dest = render_case(case, "concentration", tmp_path / "run")
    params = (dest / "constant" / "caseParameters").read_text()
    assert "proppantClasses" in params and "fineFraction        0.25;" in params
    fine = (dest / "0.orig" / "C.fine").read_text()
    assert "object      C.fine;" in fine and "$fineFraction" in fine
    assert "C.coarse" in (dest / "system" / "setFieldsDict").read_text()
    # the total keeps its own conditions
    assert "$inletConcentration" in (dest / "0.orig" / "C").read_text()


def test_the_classes_check_parses_concentrations():
    classes, total = parse_class_concentrations("1e-4:2650:0.1,2e-4:3000:0.3")
    assert total == pytest.approx(0.4)
    assert [c.fraction for c in classes] == pytest.approx([0.25, 0.75])
    for bad, word in (("1e-4:2650:0.1", "two or more"), ("1e-4:2650,2e-4:1:1", "diameter:density")):
        with pytest.raises(HarnessError, match=word):
            parse_class_concentrations(bad)


# -- the concentration method with classes ----------------------------------------------------


def _inventory(case_dir, name, field):
    """The particle volume of a fraction field [m3] (a uniform aperture)."""
    grid = read_grid(case_dir)
    return float(np.sum(read_field(case_dir, name, field, grid)) * grid.cell_area * grid.aperture)


def test_the_slot_injects_each_class_its_share_and_an_edited_share_carries_through(tmp_path):
    case = load_case(_case_file(tmp_path))
    dest = render_case(case, "concentration", tmp_path / "run")
    assert subprocess.run(["./Allrun"], cwd=dest, capture_output=True).returncode == 0
    last = time_names(dest)[-1]
    fine, coarse = (_inventory(dest, last, f) for f in ("C.fine", "C.coarse"))
    total = _inventory(dest, last, "C")
    assert total > 0
    assert fine / total == pytest.approx(0.25, rel=1e-6)
    assert fine + coarse == pytest.approx(total, rel=1e-8)
    # the user edits the shares in caseParameters and reruns with plain OpenFOAM
    params = dest / "constant" / "caseParameters"
    text = params.read_text()
    text = text.replace("fineFraction        0.25;", "fineFraction        0.6;")
    text = text.replace("coarseFraction      0.75;", "coarseFraction      0.4;")
    params.write_text(text)
    subprocess.run(["./Allclean"], cwd=dest, check=True, capture_output=True)
    assert subprocess.run(["./Allrun"], cwd=dest, capture_output=True).returncode == 0
    fine = _inventory(dest, last, "C.fine")
    assert fine / _inventory(dest, last, "C") == pytest.approx(0.6, rel=1e-6)


@pytest.mark.parametrize(
    ("viscosity", "mixture"),
    [(1e-3, "1.5e-4:2650:0.1,3e-4:2650:0.1"), (1e-2, "3e-4:2650:0.15,3e-4:3300:0.1")],
)
def test_closed_column_classes_settle_at_their_slips_and_layer_in_order(
    tmp_path, monkeypatch, viscosity, mixture
):
    monkeypatch.setitem(class_settling.CELLS_Y, "concentration", 50)
    classes, total = parse_class_concentrations(mixture)
    result = class_settling.run("concentration", tmp_path, classes, total, viscosity)
    out = result.to_json()
    assert out["buoyancy"] == "suspension" and len(out["classes"]) == 2
    for entry in out["classes"]:
        assert entry["rel_error"] <= 0.02, entry
        assert entry["mass_rel_error"] <= 1e-3, entry
    assert out["layers_in_order"] and result.passed
    # every class stays non-negative and the total within close packing, bed included
    case_dir = tmp_path / "concentration"
    grid = read_grid(case_dir)
    for name in time_names(case_dir):
        fields = [read_field(case_dir, name, f"C.p{k}", grid) for k in (1, 2)]
        assert min(float(f.min()) for f in fields) >= -1e-12
        assert float(sum(fields).max()) <= 0.6 + 1e-9
    assert float(sum(fields).max()) > 0.59  # the bed did pack
    # the faster class (the coarser, or the denser) lies lower in the bed
    fast, slow = sorted(out["classes"], key=lambda e: -e["expected"])
    assert fast["bed_centre_height"] < slow["bed_centre_height"]


@pytest.mark.parametrize("mixture", ["4e-4:2650:0.15,4e-4:3300:0.1"])
def test_mppic_classes_settle_at_the_closures_slips_and_layer_in_order(
    tmp_path, monkeypatch, mixture
):
    """Two densities: without the suspension's buoyancy (SuspensionBuoyancyForce) the
    slips missed the closure by +4.4 % and -4.1 %; with it, 0.03 % and 0.04 %."""
    monkeypatch.setattr(class_settling, "MIN_WINDOW", 1.0)
    monkeypatch.setattr(class_settling, "CLEARING", 1.0)
    monkeypatch.setitem(class_settling.CELLS_Y, "mppic", 20)
    classes, total = parse_class_concentrations(mixture)
    out = class_settling.run("mppic", tmp_path, classes, total, 1e-3).to_json()
    for entry in out["classes"]:
        assert entry["rel_error"] <= 0.03, entry
        assert entry["mass_rel_error"] <= 5e-3, entry
    assert out["layers_in_order"] and out["passed"]


def test_verify_settling_classes_json_and_wrong_input(tmp_path):
    base = [sys.executable, "-m", "harness", "verify", "settling"]
    done = subprocess.run(
        [*base, "--classes", "3e-4:2650:0.3,2e-4:2650:0.3", "--out", str(tmp_path / "a")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode != 0 and "sum to 0.6" in done.stderr
    done = subprocess.run(
        [*base, "--classes", "3e-4:2650:0.1,3e-4:2650:0.1", "--method", "mppic"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode != 0 and "same diameter and density" in done.stderr
    done = subprocess.run(
        [*base, "--classes", "3e-4:2650:0.1,2e-4:2650:0.1", "--diameter", "1e-4"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode == 2 and "--diameter and --classes" in done.stderr
    assert not (tmp_path / "a").exists()


# -- where each class ends up: metrics, report ------------------------------------------------


def test_class_metrics_split_the_bank_and_the_inventory():
    from harness.results.classes import bank_composition, class_metrics
    from harness.results.fields import Grid

    grid = Grid(length=1.0, height=0.25, nx=4, ny=2, aperture=0.005)
    fine = np.array([[0.1, 0.3, 0.5, 0.0], [0.05, 0.0, 0.0, 0.0]])
    coarse = np.array([[0.5, 0.3, 0.1, 0.0], [0.0, 0.0, 0.0, 0.0]])
    total = fine + coarse  # bottom row: three packed cells
    out = class_metrics(total, {"fine": fine, "coarse": coarse}, grid, 0.6, 0.005)
    cell = grid.cell_area * 0.005
    assert out["fine.inventory"] == pytest.approx(0.95 * cell)
    assert out["fine.bank_volume"] == pytest.approx(0.9 * cell)
    assert out["fine.bank_share"] + out["coarse.bank_share"] == pytest.approx(1.0)
    assert out["coarse.banked_fraction"] == pytest.approx(1.0)
    # the coarse class banks nearer the inlet than the fine one
    assert out["coarse.bank_centre_x"] < out["fine.bank_centre_x"]
    shares = bank_composition(total, {"fine": fine, "coarse": coarse}, 0.6)
    assert shares["share.fine"][:3] == pytest.approx([1 / 6, 0.5, 5 / 6])
    assert np.isnan(shares["share.fine"][3])


def test_a_classes_run_reports_where_each_class_ends_up(tmp_path):
    import pandas as pd

    path = _case_file(tmp_path)
    out = tmp_path / "run"
    done = subprocess.run(
        [sys.executable, "-m", "harness", "run", "--case", str(path), "--out", str(out), "--quiet"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(out / "results" / "metrics.csv")
    assert table["label"].nunique() == 2  # both methods
    for label in table["label"].unique():
        final = table[table["label"] == label].iloc[-1]
        fine, coarse = final["fine.inventory"], final["coarse.inventory"]
        assert fine + coarse == pytest.approx(final["inventory"], rel=0.01)
        assert fine / (fine + coarse) == pytest.approx(0.25, rel=0.05)
    difference = pd.read_csv(out / "results" / "difference.csv")
    assert {"fine.smoothed_mean_abs_difference", "coarse.mean_abs_difference"} <= set(difference)
    profile = pd.read_csv(out / "results" / "bank_profile.csv")
    assert {"share.fine", "share.coarse"} <= set(profile)
    page = (out / "index.html").read_text()
    assert "Proppant classes" in page and "its share of the bank" in page
    assert (out / "figures" / "class_fields.png").is_file()
    assert (out / "figures" / "bank_composition.png").is_file()
    with np.load(out / "results" / "class_fields.npz") as fields:
        assert len(fields.files) == 4  # two methods x two classes


AHEAD = """
reynolds = 1000
[parameters]
cellsX = 30
cellsY = 8
endTime = 0.4
writeInterval = 0.4
inletConcentration = 0.1
[[ports]]
name = "feed"
wall = "left"
kind = "inlet"
start = 0.0
end = 0.25
velocity = 0.2
[[ports]]
name = "outlet"
wall = "right"
kind = "outlet"
start = 0.0
end = 0.25
[[proppants]]
name = "fine"
diameter = 1.5e-4
density = 2650
fraction = 0.5
[[proppants]]
name = "coarse"
diameter = 3e-4
density = 2650
fraction = 0.5
[[stages]]
name = "fine ahead"
start = 0.0
[stages.proppants]
fine = 1.0
coarse = 0.0
[[stages]]
name = "coarse tail-in"
start = 0.2
[stages.proppants]
fine = 0.0
coarse = 1.0
"""


@pytest.mark.parametrize("method", ["concentration", "mppic"])
def test_a_schedule_pumps_one_class_ahead_of_the_other(tmp_path, method):
    case = load_case(_case_file(tmp_path, AHEAD, "ahead.toml"))
    dest = render_case(case, method, tmp_path / method)
    assert "fineShare" in (dest / "constant" / "caseParameters").read_text()
    assert subprocess.run(["./Allrun"], cwd=dest, capture_output=True).returncode == 0
    # 0.2 s of each at 0.1 of 0.2 m/s through the 0.25 m x 5 mm inlet; none out yet
    each = 0.1 * 0.2 * 0.25 * 0.005 * 0.2
    if method == "concentration":
        volumes = {k: _inventory(dest, "0.4", f"C.{k}") for k in ("fine", "coarse")}
    else:
        cloud = read_cloud(dest, "0.4")
        volumes = {
            k.name: cloud.subset(cloud.of_class(k.diameter, k.density)).particle_volume()
            for k in case.proppants
        }
    assert volumes["fine"] == pytest.approx(each, rel=0.03)
    assert volumes["coarse"] == pytest.approx(each, rel=0.03)


def test_a_port_whose_entries_would_replace_a_parameter_is_refused(tmp_path):
    """A port named "inlet" made caseParameters' inletConcentration its own entry: with a
    schedule, a table where the solver reads a number (it stopped at start-up)."""
    with pytest.raises(HarnessError, match="inletConcentration, a parameter's own name"):
        load_case(_case_file(tmp_path, AHEAD.replace('name = "feed"', 'name = "inlet"')))


def test_stage_shares_must_name_every_class_and_sum_to_one(tmp_path):
    for bad, words in (
        (AHEAD.replace("fine = 1.0\ncoarse = 0.0", "fine = 1.0"), "every proppant class"),
        (AHEAD.replace("fine = 1.0\ncoarse = 0.0", "fine = 0.7\ncoarse = 0.0"), "sum to 0.7"),
        (AHEAD.replace("fine = 1.0\ncoarse = 0.0", "fine = 2.0\ncoarse = -1.0"), "outside"),
    ):
        with pytest.raises(HarnessError, match=words):
            load_case(_case_file(tmp_path, bad, "bad.toml")).validate(("concentration",))


def test_classes_on_two_ranks_give_the_serial_result(tmp_path):
    """Every class and the limiter across processor patches (the strips are columns)."""
    import pandas as pd

    path = _case_file(
        tmp_path, BIDISPERSE.replace("[parameters]", "[parameters]\ninitialConcentration = 0.05")
    )
    finals = []
    for extra in ([], ["--np", "2"]):
        out = tmp_path / f"run{len(extra)}"
        done = subprocess.run(
            [sys.executable, "-m", "harness", "run", "--case", str(path), "--method",
             "concentration", "--out", str(out), "--quiet", *extra],
            capture_output=True, text=True, timeout=600,
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        finals.append(pd.read_csv(out / "results" / "metrics.csv").iloc[-1])
    for column in ("fine.inventory", "coarse.inventory", "fine.bank_volume", "max_fraction"):
        # (the pressure solve on two ranks differs in round-off)
        assert finals[1][column] == pytest.approx(finals[0][column], rel=1e-5, abs=1e-15)


def test_a_periodic_column_of_classes_stays_uniform_while_each_class_settles(tmp_path):
    """Top and bottom cyclic: every class's settling flux crosses the coupled patch (the
    neighbour's classes), so a uniform suspension stays uniform to round-off; a missing
    or wrong coupled flux would empty the top row or fill the bottom one."""
    case = paper_case(1000)
    case.name = "periodic-classes"
    case.periodic = True
    case.set_classes(
        [ProppantClass("fine", 1.5e-4, 2650.0, 0.4), ProppantClass("coarse", 3e-4, 2650.0, 0.6)]
    )
    for name, value in (
        ("length", 0.02), ("height", 0.05), ("cellsX", 2), ("cellsY", 10),
        ("flowModel", "prescribed"), ("inletVelocity", 0.0), ("inletConcentration", 0.0),
        ("initialConcentration", 0.2), ("deltaT", 1e-3), ("endTime", 0.2), ("writeInterval", 0.2),
    ):  # fmt: skip
        case.set(name, value)
    dest = render_case(case, "concentration", tmp_path / "periodic")
    assert subprocess.run(["./Allrun"], cwd=dest, capture_output=True).returncode == 0
    grid = read_grid(dest)
    for k, share in (("fine", 0.4), ("coarse", 0.6)):
        c = read_field(dest, "0.2", f"C.{k}", grid)
        assert np.allclose(c, 0.2 * share, rtol=1e-9, atol=0)
    log = (dest / "log.concentrationTransportFoam").read_text()
    assert "Courant" in log and "sub-steps" in log


def test_each_inlet_can_inject_its_own_mix(tmp_path):
    """Two inlets, the lower (0.1 m) all coarse, the upper (0.05 m) all fine: each class's
    inventory is what its port put in."""
    text = AHEAD.split("[[stages]]")[0].replace(
        """[[ports]]
name = "feed"
wall = "left"
kind = "inlet"
start = 0.0
end = 0.25
velocity = 0.2""",
        """[[ports]]
name = "low"
wall = "left"
kind = "inlet"
start = 0.0
end = 0.1
velocity = 0.2
[ports.proppants]
fine = 0.0
coarse = 1.0
[[ports]]
name = "high"
wall = "left"
kind = "inlet"
start = 0.2
end = 0.25
velocity = 0.2
[ports.proppants]
fine = 1.0
coarse = 0.0""",
    )
    case = load_case(_case_file(tmp_path, text, "mix.toml"))
    per_metre = 0.1 * 0.2 * 0.005 * 0.4  # concentration x speed x aperture x time
    for method in ("concentration", "mppic"):
        dest = render_case(case, method, tmp_path / method)
        assert "low_coarseShare" in (dest / "constant" / "caseParameters").read_text()
        assert subprocess.run(["./Allrun"], cwd=dest, capture_output=True).returncode == 0
        if method == "concentration":
            volumes = {k.name: _inventory(dest, "0.4", k.field) for k in case.proppants}
        else:
            cloud = read_cloud(dest, "0.4")
            volumes = {
                k.name: cloud.subset(cloud.of_class(k.diameter, k.density)).particle_volume()
                for k in case.proppants
            }
        # the ports are whole faces: 0.1 m and 0.05 m on 8 cells of 0.03125 m
        assert volumes["coarse"] == pytest.approx(3 * 0.03125 * per_metre, rel=0.03), method
        assert volumes["fine"] == pytest.approx(2 * 0.03125 * per_metre, rel=0.03), method
    for bad, words in (
        (text.replace("fine = 0.0\ncoarse = 1.0", "fine = 0.5\ncoarse = 1.0"), "sum to 1.5"),
        (text.replace("fine = 0.0\ncoarse = 1.0", "coarse = 1.0"), "every proppant class"),
    ):
        with pytest.raises(HarnessError, match=words):
            load_case(_case_file(tmp_path, bad, "bad.toml")).validate(("concentration",))
