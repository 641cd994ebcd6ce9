"""The concentration-transport solver against its verification checks (coarse, short
cases), its invariants (boundedness, mass, rest), and the user-facing CLI."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from harness.checks.verify import gravity_current, hele_shaw, mass, rest, settling
from harness.closures import Closures
from harness.results.fields import read_balance, read_field, read_grid, time_names

METHOD = "concentration"


@pytest.mark.parametrize("mu", [1e-3, 1e-1])
def test_hele_shaw_pressure_drop(tmp_path, mu):
    r = hele_shaw.run(METHOD, tmp_path, viscosity=mu)
    assert r.expected == pytest.approx(12 * mu * 0.2 * 1.0 / 0.005**2)
    assert r.measured == pytest.approx(r.expected, rel=0.01)
    assert r.passed


@pytest.mark.parametrize("mu", [1e-3, 1e-2, 1e-1])
def test_settling_speed_in_a_closed_box(tmp_path, mu):
    r = settling.run(METHOD, tmp_path, viscosity=mu)
    hindered = Closures(1000.0, mu, 2500.0, 6e-4).hindered_slip(0.2)
    assert r.expected == pytest.approx(hindered, rel=1e-12)
    assert r.measured == pytest.approx(hindered, rel=0.02)
    # The interface falls at (1 - C0) times the slip: displaced fluid rises.
    assert r.details["interface_speed"] == pytest.approx(0.8 * r.measured, rel=1e-12)
    assert r.passed


def test_settling_at_another_diameter_and_concentration(tmp_path):
    r = settling.run(METHOD, tmp_path, viscosity=1e-2, diameter=3e-4, concentration=0.1)
    assert r.expected == pytest.approx(
        Closures(1000.0, 1e-2, 2500.0, 3e-4).hindered_slip(0.1), rel=1e-12
    )
    assert r.passed, r.summary()


def test_gravity_current_follows_the_similarity_solution(tmp_path):
    r = gravity_current.run(METHOD, tmp_path)
    assert r.details["aspect_ratio"] >= 10
    assert r.rel_error <= 0.05, r.summary()
    # Heavy and light noses run symmetrically, as the theory says.
    assert r.details["light_nose"] == pytest.approx(r.measured, rel=0.01)
    # The fronts keep spreading like sqrt(t): 4x the time, about 2x the distance.
    rows = {round(row["time"], 6): row for row in r.details["times"]}
    assert rows[6.4]["heavy"] / rows[1.6]["heavy"] == pytest.approx(2.0, rel=0.1)


@pytest.fixture(scope="module")
def paper_short(tmp_path_factory):
    """The paper case at Re = 1000 for 1 s on a coarser mesh (mass check)."""
    workdir = tmp_path_factory.mktemp("mass")
    return mass.run(METHOD, workdir, reynolds=1000.0, end_time=1.0, cells=(50, 13))


def test_mass_balance_of_the_paper_case(paper_short):
    r = paper_short
    assert r.rel_error <= 1e-3, r.summary()
    assert r.details["injection_rel_error"] <= 1e-3
    # 0.2 m/s x 0.25 m x 5 mm x 20 % for 1 s
    assert r.details["proppant_in"] == pytest.approx(5e-5, rel=1e-6)
    assert r.passed


def test_concentration_stays_within_zero_and_close_packing(paper_short):
    case_dir = paper_short.case_dir
    grid = read_grid(case_dir)
    for t in time_names(case_dir):
        c = read_field(case_dir, t, "C", grid)
        assert c.min() >= -1e-12 and c.max() <= 0.6 + 1e-9, t
    # The solver's own bookkeeping closes to round-off every step.
    balance = read_balance(case_dir)
    assert np.max(np.abs(balance["balanceError"])) < 1e-12


def test_stratified_fluid_at_rest_stays_at_rest(tmp_path):
    r = rest.run(METHOD, tmp_path)
    assert r.measured < 1e-8, r.summary()
    assert r.passed


def test_rest_check_fails_when_layers_are_not_level(tmp_path):
    # The measurement can fail: layers that end half way along slump and flow.
    r = rest.run(METHOD, tmp_path, tilted=True)
    assert r.measured > 1e-3
    assert not r.passed


def test_verify_json_has_the_required_keys(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "harness",
            "verify",
            "hele-shaw",
            "--method",
            METHOD,
            "--viscosity",
            "0.01",
            "--json",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    for key in ("measured", "expected", "rel_error", "tolerance", "passed"):
        assert key in data
    assert data["passed"] is True
    assert data["expected"] == pytest.approx(960.0)


@pytest.mark.parametrize("mu", [1e-3, 1e-1])
@pytest.mark.parametrize("c0", [0.001, 0.01, 0.1, 0.3, 0.4, 0.5])
def test_settling_over_the_whole_range_of_concentrations(tmp_path, mu, c0):
    # Dense suspensions used to be measured while the rising sediment crossed the window
    # (-68 % at C0 = 0.45); the box is now sized from Kynch's fronts.
    r = settling.run(METHOD, tmp_path, viscosity=mu, concentration=c0)
    assert r.rel_error <= 0.02, r.summary()
    assert r.details["expected_bed_rise_speed"] > 0


@pytest.mark.parametrize("c0", [0.2, 0.45])
def test_batch_sedimentation_follows_kynch(tmp_path, c0):
    from harness.checks.verify import sedimentation

    r = sedimentation.run(METHOD, tmp_path, viscosity=1e-2, concentration=c0)
    q = {item["name"]: item for item in r.details["quantities"]}
    assert set(q) == {"interface_speed", "bed_rise_speed", "final_bed_height"}
    for name, item in q.items():
        assert item["rel_error"] <= 0.03, (name, item)
    assert r.passed and r.measured == q["interface_speed"]["measured"]


def test_a_settled_bed_stays_at_close_packing_in_a_closed_box(tmp_path):
    # The pressure reference of a closed box was cell 0, the bottom corner under the bed:
    # setReference replaces that cell's equation, so the solver's residual became a source
    # there and packed the bed past close packing (C = 0.71 after 20 s at 100 cP on 400
    # cells, then 1.05 and a SIGFPE). The reference is now the top cell, in clear fluid.
    from harness.checks.verify import sedimentation

    r = sedimentation.run(METHOD, tmp_path, viscosity=0.1, concentration=0.5)
    assert r.passed, r.details["quantities"]
    log = (Path(r.case_dir) / "log.concentrationTransportFoam").read_text()
    largest = max(float(line.split()[4]) for line in log.splitlines() if line.startswith("C: min"))
    assert largest <= 0.6 + 0.005, largest
    fv = (Path(r.case_dir) / "system" / "fvSolution").read_text()
    assert "p_rghRefPoint" in fv and "p_rghRefCell" not in fv


BOX = """
description = "closed box: a 2D sedimentation in the Chun et al. slot's gap"
closed = true
[parameters]
length = 0.6
height = 0.3048
aperture = 0.00762
cellsX = 80
cellsY = 40
rhoParticle = 2550.0
dParticle = 4.5e-4
closePacking = 0.62
inletConcentration = 0.0
inletVelocity = 0.0
initialConcentration = 0.07
endTime = 8.0
writeInterval = 2.0
"""


def alternations(c: np.ndarray, jump: float = 0.01) -> int:
    """The most sign changes of the x-difference in any row, counting steps > jump: a row
    whose neighbouring columns alternate has one per column."""
    d = np.diff(c, axis=1)
    flips = (d[:, 1:] * d[:, :-1] < 0) & (np.minimum(abs(d[:, 1:]), abs(d[:, :-1])) > jump)
    return int(flips.sum(axis=1).max())


@pytest.mark.parametrize("buoyancy_number, smooth", [(None, True), (100.0, False)])
def test_a_settling_bed_top_does_not_alternate_between_columns(tmp_path, buoyancy_number, smooth):
    """The bed top in a 7.6 mm gap at 1 mPa s: the buoyancy exchange between side-by-side
    cells evens out a density difference at about 1e3 1/s, faster than the 5 ms step. The
    solver splits such steps (maxBuoyancyNumber); without the split (a limit of 100) the
    columns alternate, as on the old solver (71 of 80 columns in a row)."""
    from harness.case.case import load_case
    from harness.results.casedata import load
    from harness.run import pipeline

    path = tmp_path / "box.toml"
    path.write_text(BOX)
    case = load_case(path)
    if buoyancy_number is not None:
        case.set("maxBuoyancyNumber", buoyancy_number)
    outcome = pipeline.run(case, METHOD, tmp_path / "run", quiet=True)
    assert outcome.ok
    data = load(tmp_path / "run" / METHOD)
    final = data.fractions[data.times[-1]]
    # a settled bed at close packing under the clear fluid in both
    assert final[0].min() > 0.6 and final[-1].max() < 1e-3
    if smooth:
        assert alternations(final) <= 4
    else:
        assert alternations(final) > 40
