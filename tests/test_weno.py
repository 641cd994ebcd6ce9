"""WENO5 for the concentration equation (issue 6): stencil cache, order on smooth data,
boundedness and sharpness on a square wave, the boundary fallback, the paper case with
WENO5 as its default (decomposed runs: test_parallel.py). Small meshes only."""

import math
import re
import shutil

import numpy as np
import pytest

from harness.case.case import paper_case
from harness.case.render import render_case
from harness.checks.verify import advection, mass, settling
from harness.checks.verify.core import base_case
from harness.results.fields import read_field, read_grid, time_names
from harness.run.runner import run_case

METHOD = "concentration"


def _log(case_dir):
    return (case_dir / "log.concentrationTransportFoam").read_text()


def test_paper_case_defaults_to_weno5_with_ssprk43():
    p = paper_case(1000).parameters
    assert p["convectionScheme"] == "WENO5"
    assert p["timeIntegration"] == "SSPRK43"
    assert p["boundedConvection"] == "auto"
    assert p["maxCourant"] == 0.6


def test_weno5_with_forward_euler_is_refused():
    case = paper_case(1000)
    case.set("timeIntegration", "Euler")
    with pytest.raises(Exception, match="WENO5 needs timeIntegration RK3 or SSPRK43"):
        case.validate()
    case.set("convectionScheme", "vanLeer")
    case.validate()  # TVD schemes may still use forward Euler


def test_stencils_are_built_once_per_mesh(tmp_path, toolchain):
    r = advection.run_advection(tmp_path, 16, "WENO5", advection.smooth_profile, 0.5)
    log = _log(r["case_dir"])
    steps = len(re.findall(r"^Time = ", log, flags=re.M))
    assert steps == r["steps"] == 64
    # The scheme is selected once for the run and its stencils are built once, not at each of
    # the 3 x 64 RK3 stages.
    assert log.count("WENO5: built the upwind stencils") == 1
    assert "stencil sets built: 1" in log
    # A periodic 16 x 16 box: every face has the full stencil, the seams included.
    assert "for 544 faces (544 with the full five-cell stencil" in log


def test_fifth_order_on_smooth_data(tmp_path, toolchain):
    result = advection.smooth_orders(tmp_path, "WENO5", (16, 32, 64))
    rows = result["rows"]
    assert rows[-1]["l1_error"] < 2e-6
    assert all(row["order"] >= 4.5 for row in rows[1:]), rows
    # The limiter keeps the solution within the profile's bounds without clipping it.
    assert all(row["overshoot"] <= 1e-6 for row in rows)


def test_square_wave_is_bounded_and_sharper_than_vanleer(tmp_path, toolchain):
    weno = advection.square_wave(tmp_path, "WENO5", 32)
    van_leer = advection.square_wave(tmp_path, "vanLeer", 32)
    assert weno["overshoot"] <= 1e-6, weno
    assert weno["front_width_cells"] < van_leer["front_width_cells"], (weno, van_leer)
    # Without the limiter WENO5 over- and undershoots: the check can fail.
    unlimited = advection.square_wave(tmp_path, "WENO5", 32, bounded="off")
    assert unlimited["overshoot"] > 1e-5


def test_boundary_fallback_in_an_open_channel(tmp_path, toolchain):
    """A 1D-like channel with an inlet of C_in and an outlet, a slab of higher C near the
    outlet: the walk stops at inlet, outlet and walls (WENO3/upwind there)."""
    case = base_case("channel")
    c_in = 0.2
    for name, value in (
        ("length", 0.5),
        ("height", 0.02),
        ("cellsX", 50),
        ("cellsY", 2),
        ("settling", False),
        ("slurryViscosity", False),
        ("flowModel", "prescribed"),
        ("inletVelocity", 0.2),
        ("inletConcentration", c_in),
        ("initialConcentration", 0.0),
        ("deltaT", 0.01),
        ("endTime", 1.5),
        ("writeInterval", 0.25),
    ):
        case.set(name, value)
    from harness.case.case import Region

    case.regions = [Region(0.42, 0.0, 0.47, 0.02, 0.1)]
    case_dir = tmp_path / "channel"
    render_case(case, METHOD, case_dir)
    result = run_case(case_dir)
    assert result.ok, result.message
    log = _log(case_dir)
    assert "bounded-flux limiter on with global bounds [0, 0.2]" in log
    # 2 rows x 49 internal x-faces + 50 internal y-faces; 2 x 45 x-faces have all five cells
    assert "for 148 faces (90 with the full five-cell stencil" in log
    grid = read_grid(case_dir)
    for t in time_names(case_dir):
        c = read_field(case_dir, t, "C", grid)
        assert np.all(np.isfinite(c)), t
        assert c.min() >= -1e-9 and c.max() <= c_in + 1e-9, (t, c.min(), c.max())
    c = read_field(case_dir, time_names(case_dir)[-1], "C", grid)
    # The inlet front (0.2 m/s x 1.5 s = 0.3 m) has entered; the slab has left.
    assert c[:, grid.x < 0.25].min() > 0.99 * c_in
    assert c[:, grid.x > 0.35].max() < 1e-3


def test_paper_case_mass_balance_with_weno5(tmp_path):
    r = mass.run(METHOD, tmp_path, reynolds=1000.0, end_time=0.5, cells=(50, 13))
    assert r.passed, r.summary()
    log = (tmp_path / METHOD / "log.concentrationTransportFoam").read_text()
    assert (
        "Convection: WENO5 (Gauss WENO5), SSP-RK(4,3), bounded-flux limiter on with global "
        "bounds [0, 0.6]; stages at Courant <= 0.6;"
    ) in log
    grid = read_grid(tmp_path / METHOD)
    c = read_field(tmp_path / METHOD, time_names(tmp_path / METHOD)[-1], "C", grid)
    assert c.min() >= -1e-12 and c.max() <= 0.6 + 1e-9


def test_settling_check_with_weno5(tmp_path):
    r = settling.run(METHOD, tmp_path, viscosity=1e-2)
    assert "Convection: WENO5" in (tmp_path / METHOD / "log.concentrationTransportFoam").read_text()
    assert r.rel_error <= 0.02, r.summary()
    assert r.passed


def test_non_hexahedral_cells_are_refused_by_name(tmp_path, toolchain):
    """A closed box whose top edge is collapsed to a point: the top row becomes prisms."""
    case = base_case("nonhex")
    case.closed = True
    for name, value in (
        ("length", 0.25),
        ("cellsX", 4),
        ("cellsY", 4),
        ("endTime", 0.01),
        ("writeInterval", 0.01),
    ):
        case.set(name, value)
    case_dir = tmp_path / "nonhex"
    render_case(case, METHOD, case_dir)
    mesh = case_dir / "system" / "blockMeshDict"
    text = mesh.read_text()
    for z in ("0", "$aperture"):
        for x in ("$length", "0      "):
            text = text.replace(f"({x} $height {z})", f"(0.125 $height {z})")
    mesh.write_text(text)
    result = run_case(case_dir)
    assert not result.ok
    assert re.search(
        r"WENO5 needs a hexahedral mesh: cell \d+ at \(.*\) is a prism", _log(case_dir)
    )


def test_a_convection_scheme_without_a_face_interpolation_is_refused_by_name(tmp_path, toolchain):
    """The concentration update needs the face values of `Gauss <scheme>`; a user who edits
    div(phiS,C) to another convection scheme is told so at start-up, with the entry's name."""
    case = base_case("bounded")
    case.closed = True
    for name, value in (("cellsX", 4), ("cellsY", 4), ("endTime", 0.01), ("writeInterval", 0.01)):
        case.set(name, value)
    case_dir = tmp_path / "bounded"
    render_case(case, METHOD, case_dir)
    schemes = case_dir / "system" / "fvSchemes"
    text = schemes.read_text()
    assert "Gauss $convectionScheme" in text
    schemes.write_text(text.replace("Gauss $convectionScheme", "bounded Gauss $convectionScheme"))
    result = run_case(case_dir)
    assert not result.ok
    log = _log(case_dir)
    assert "divSchemes div(phiS,C): 'bounded' is not supported" in log
    assert "Gauss <scheme>" in log


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="mpirun not installed")
def test_cost_benchmark_reports_ratios_and_fronts():
    import json
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "benchmarks" / "weno_cost.py"
    # 400 steps: shorter runs drown in start-up jitter on a shared machine.
    out = subprocess.run(
        [
            sys.executable,
            str(script),
            "--cells",
            "20",
            "5",
            "--end-time",
            "2",
            "--repeat",
            "1",
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr[-3000:]
    r = json.loads(out.stdout)
    assert r["steps"] == 400
    assert set(r["s_per_step"]) == {
        "WENO5+SSPRK43+limiter",
        "WENO5+RK3+limiter",
        "vanLeer+Euler",
        "vanLeer+RK3",
    }
    assert r["ratio_WENO5_to_vanLeer_Euler"] > 0
    assert r["ratio_WENO5_SSPRK43_to_RK3"] > 0
    # the two third-order integrators give the same field to well below the schemes' gap
    assert r["l1_difference_WENO5_SSPRK43_vs_RK3_at_end"] < 1e-3
    assert r["l1_difference_WENO5_SSPRK43_vs_RK3_at_end"] < (
        0.1 * r["l1_difference_WENO5_vs_vanLeer_Euler_at_end"]
    )
    end = r["results"]["WENO5+RK3+limiter"]["2"]
    assert end["bottom_front"] > 0 and "bank_height_max" in end


def test_time_integrators_are_third_order(tmp_path, toolchain):
    """The stage tables (sspRungeKutta.H) integrate to third order: on one mesh the error
    against a run at a small Courant number falls about 8x per halving of the step
    (measured: orders 2.5-2.9; a wrong stage weight gives 2 or less).
    SSPRK43 (four stages of dt/2) runs to twice RK3's step in one sub-step, and at the same
    step its error is about half of RK3's."""
    rk43 = advection.temporal_order(tmp_path / "rk43", "SSPRK43", (1.5, 0.75, 0.375, 0.05))
    rk3 = advection.temporal_order(tmp_path / "rk3", "RK3", (0.8, 0.4, 0.2, 0.05))
    for rows in (rk43["rows"], rk3["rows"]):
        assert all(row["order"] >= 2.4 for row in rows[1:]), rows
        assert all(row["overshoot"] <= 1e-6 for row in rows), rows
    # a step Courant number of 1.5 is one sub-step of SSPRK43
    assert rk43["rows"][0]["steps"] == math.ceil(1.0 / (1.5 * (1 / 32) / 2))
    assert "sub-steps 2" not in _log(next((tmp_path / "rk43").glob("*-Co1.5/concentration")))
    # at a step Courant number of 0.75 against RK3's at 0.8
    e43 = rk43["rows"][1]["l1_error_vs_finest"]
    e3 = rk3["rows"][0]["l1_error_vs_finest"]
    assert e43 < 0.7 * e3, (rk43, rk3)
    # Past the linear stability limit (a step Courant number of 1.74 with SSPRK43) the
    # solver splits the step even at maxCourant 1: at 1.95 in one step the error was 0.023
    past = advection.temporal_order(tmp_path / "past", "SSPRK43", (1.95, 0.05))["rows"][0]
    assert past["l1_error_vs_finest"] < 2e-4, past
    log = _log(next((tmp_path / "past").glob("*-Co1.95/concentration")))
    assert "stages at Courant <= 0.8;" in log and "sub-steps 2" in log


def test_a_tvd_scheme_without_the_limiter_keeps_its_stages_at_its_tvd_bound(tmp_path, toolchain):
    """vanLeer with forward Euler is TVD only to a stage Courant number of 0.5: at a step of
    0.9 with maxCourant 1 the solver splits it in two (unsplit, the square wave blew up to
    C = -27 ... 26 and the run died)."""
    r = advection.run_advection(
        tmp_path, 32, "vanLeer", advection.square_profile, 0.9, time_integration="Euler"
    )
    log = _log(r["case_dir"])
    assert "stages at Courant <= 0.5;" in log
    assert re.findall(r"sub-steps (\d+)", log)[-1] == "2"
    assert advection.overshoot(r["c"], 0.0, advection.SQUARE_HIGH) <= 1e-9
