"""The MP-PIC solver (fracturePICFoam) against its verification checks on coarse, short
cases, the wall-damping closure, and the packing guard on the paper case."""

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from harness.case.case import paper_case
from harness.case.render import render_case
from harness.checks.verify import hele_shaw, mass, settling
from harness.closures import Closures, closed_box_slip, faxen_factor, wall_damping_rate
from harness.results import metrics
from harness.results.fields import read_balance, read_cloud, read_field, read_grid, time_names
from harness.run.runner import run_case

METHOD = "mppic"


@pytest.mark.parametrize("mu", [1e-3, 1e-1])
def test_hele_shaw_pressure_drop_without_parcels(tmp_path, mu):
    r = hele_shaw.run(METHOD, tmp_path, viscosity=mu)
    assert r.expected == pytest.approx(12 * mu * 0.2 / 0.005**2)
    assert r.rel_error <= 0.01, r.summary()


@pytest.mark.parametrize("mu", [1e-3, 1e-2, 1e-1])
def test_parcels_settle_at_the_hindered_wen_yu_slip(tmp_path, mu):
    r = settling.run(METHOD, tmp_path, viscosity=mu)
    assert r.details["buoyancy"] == "fluid"
    assert r.expected == pytest.approx(
        Closures(1000.0, mu, 2500.0, 6e-4).hindered_slip(0.2), rel=1e-12
    )
    assert r.rel_error <= 0.03, r.summary()
    assert sum(r.details["parcels_measured"]) > 1000  # parcels followed over the window
    # The slip is also near the closure in the instantaneous parcel-fluid estimate.
    assert r.details["instantaneous_slip"] == pytest.approx(r.expected, rel=0.15)


@pytest.mark.parametrize("mu", [1e-3, 1e-2])
@pytest.mark.parametrize("c0", [0.001, 0.01, 0.1, 0.3, 0.4, 0.5])
def test_dilute_to_dense_suspensions_settle_at_the_closure(tmp_path, mu, c0):
    # Before the particle stress had its onset band and the fraction its smoothing, the
    # suspension settled 21 % slow at C0 = 0.3 and 19 % at 0.4 (the stress, 31 Pa at 0.5,
    # held a graded bed whose top overran the suspension), and parcels at 0.45 moved up.
    r = settling.run(METHOD, tmp_path, viscosity=mu, concentration=c0)
    assert r.rel_error <= 0.03, r.summary()
    assert sum(r.details["parcels_measured"]) > 200


def test_settling_at_the_edge_of_the_packing_band(tmp_path):
    # C0 = 0.55 lies 0.03 below the band in which the stress switches on; the sediment
    # rising below at 0.58-0.6 must not be counted as suspension (it was, 5 % band: -14 %).
    r = settling.run(METHOD, tmp_path, viscosity=1e-3, concentration=0.55)
    assert r.rel_error <= 0.03, r.summary()


@pytest.mark.parametrize(("mu", "c0"), [(1e-2, 0.3), (1e-3, 0.5)])
def test_batch_sedimentation_packs_a_bed_at_close_packing(tmp_path, mu, c0):
    from harness.checks.verify import sedimentation

    r = sedimentation.run(METHOD, tmp_path, viscosity=mu, concentration=c0)
    q = {item["name"]: item for item in r.details["quantities"]}
    for name, item in q.items():
        assert item["passed"], (name, item)
    assert q["bed_rise_speed"]["tolerance"] == 0.05
    assert q["final_bed_height"]["rel_error"] <= 0.03
    # the bed (below half its final height) compacted to within 0.01 of close packing
    case_dir = Path(r.case_dir)
    grid = read_grid(case_dir)
    alpha = read_field(case_dir, time_names(case_dir)[-1], "alphaP", grid)[:, 0]
    bed = grid.y < 0.5 * q["final_bed_height"]["expected"]
    assert np.median(alpha[bed]) >= 0.6 - 0.01, alpha[bed]
    assert alpha.max() <= 0.6 + 0.02
    # ... and stayed uniform once settled: with one tracking sub-step a step, parcels that
    # moved with the last step's velocity into cells packed since made the settled bed go
    # unstable (cells 0.54-0.66, spread 0.03-0.04) until the barrier also stopped them
    # before the move (0.001)
    assert np.std(alpha[bed]) <= 0.005, alpha[bed]


def test_faxen_wall_damping_rate():
    # d/w = 0.12: the two-wall drag factor is 1.137 (Happel & Brenner), so
    # tau_w = 0.37 s at 1 cP and 3.7 ms at 100 cP for the paper's sand.
    assert faxen_factor(0.12) == pytest.approx(1.137, abs=1e-3)
    assert 1 / wall_damping_rate(1e-3, 2500.0, 6e-4, 0.005) == pytest.approx(0.37, rel=0.01)
    assert 1 / wall_damping_rate(1e-1, 2500.0, 6e-4, 0.005) == pytest.approx(3.7e-3, rel=0.01)
    assert wall_damping_rate(1e-3, 2500.0, 6e-4, 0.005, scale=0.0) == 0.0


def test_wall_damping_slows_the_parcels_as_predicted(tmp_path):
    # 20x the Faxen rate at 1 cP makes the damping comparable to the drag, so its effect
    # is far above the MP-PIC noise: the slip falls by the predicted amount.
    undamped = Closures(1000.0, 1e-3, 2500.0, 6e-4).hindered_slip(0.2)
    r = settling.run(METHOD, tmp_path, viscosity=1e-3, wall_damping=20.0)
    rate = wall_damping_rate(1e-3, 2500.0, 6e-4, 0.005, scale=20.0)
    assert r.expected == pytest.approx(
        closed_box_slip(Closures(1000.0, 1e-3, 2500.0, 6e-4), 0.2, rate), rel=1e-9
    )
    assert r.expected < 0.85 * undamped
    assert r.rel_error <= 0.03, r.summary()


@pytest.fixture(scope="module")
def paper_mass(tmp_path_factory):
    """The paper case at Re = 1000 for its 4 s on its mesh (a coarser one cannot resolve the
    bank: 2 cm cells hold the bed's top in half of its cells): parcels reach the outlet."""
    return mass.run(
        METHOD, tmp_path_factory.mktemp("mass"), reynolds=1000.0, end_time=4.0, cells=(100, 25)
    )


def test_mass_balance_and_walls(paper_mass):
    r = paper_mass
    assert r.rel_error <= 5e-3, r.summary()
    assert r.details["injection_rel_error"] <= 5e-3
    assert r.details["mass_escaped"] > 0, "the check must see parcels leave"
    assert r.details["parcels_outside_walls"] == 0
    assert r.passed


def test_parcel_basis_follows_parcels_per_cell(paper_mass):
    # 10 parcels in a cell at the inlet concentration: nParticle = C0 V_cell / (V_p 10).
    case_dir = paper_mass.case_dir
    grid = read_grid(case_dir)
    cloud = read_cloud(case_dir, time_names(case_dir)[-1])
    v_p = np.pi / 6 * 6e-4**3
    expected = 0.2 * grid.dx * grid.dy * grid.aperture / (v_p * 10)
    assert np.allclose(cloud.n_particle, expected, rtol=1e-5)
    # injection: U H w / V_cell * 10 parcels per second
    last = read_balance(case_dir).iloc[-1]
    t, n_parcels = last["time"], last["nParcels"]
    escaped = paper_mass.details["mass_escaped"] / (expected * v_p * 2500.0)
    assert n_parcels + escaped == pytest.approx(
        0.2 * 0.25 * 0.005 / (grid.dx * grid.dy * 0.005) * 10 * t, rel=5e-3
    )


def test_the_cloud_summary_is_printed_at_written_times_only(paper_mass):
    # slotCloud.H: the stock summary (its sums over every parcel and twenty reductions) once
    # per written time, not per step; at the end it holds the balance file's parcels.
    case_dir = Path(paper_mass.case_dir)
    log = (case_dir / "log.fracturePICFoam").read_text()
    counts = [int(n) for n in re.findall(r"Current number of parcels\s*=\s*(\d+)", log)]
    written = [t for t in time_names(case_dir) if float(t) > 0]
    assert len(written) >= 2
    assert len(counts) == len(written)
    assert len(re.findall(r"^Time = ", log, re.M)) > 10 * len(counts)
    assert counts[-1] == int(read_balance(case_dir).iloc[-1]["nParcels"]) > 0


def test_a_rerun_of_allrun_starts_from_zero(tmp_path):
    # A user who edits a dictionary, removes the solver's log and reruns ./Allrun gets a new
    # run from 0/ with the edit, not a continuation from the last written time (that is for
    # the runs Allrun goes on with after a re-split only: system/continuation, which a run
    # killed in the middle of that leaves behind).
    case = paper_case(1000)
    for key, value in (("cellsX", 20), ("cellsY", 5), ("endTime", 0.05), ("writeInterval", 0.05)):
        case.set(key, value)
    case_dir = render_case(case, METHOD, tmp_path / "case")
    assert run_case(case_dir, watchdog=120).ok
    params = case_dir / "constant" / "caseParameters"
    text = params.read_text()
    assert re.search(r"^endTime\s+0\.05;", text, re.M)
    params.write_text(re.sub(r"^endTime\s+0\.05;", "endTime 0.1;", text, flags=re.M))
    (case_dir / "log.fracturePICFoam").unlink()
    # as a parallel run killed while going on after a re-split leaves it
    (case_dir / "system" / "continuation").write_text("startFrom latestTime;\n")
    assert run_case(case_dir, watchdog=120).ok
    steps = re.findall(r"^Time = (\S+)", (case_dir / "log.fracturePICFoam").read_text(), re.M)
    assert [float(t) for t in steps[:2]] == pytest.approx([0.005, 0.01]) and len(steps) == 20
    assert time_names(case_dir) == ["0", "0.05", "0.1"]


def _one_step_drag_on_the_fluid(state: Path, where: Path, sub_step: float, contact: str):
    """The vertical momentum the parcels hand the fluid (the cloud's UTrans, summed) in one
    step from the last written time of `state`, with that tracking sub-step and wallContact."""
    shutil.copytree(state, where)
    params = where / "constant" / "caseParameters"
    text = params.read_text()
    start = float(time_names(where)[-1])
    for name, value in (
        ("endTime", f"{start + 0.005:.6g}"),
        ("writeInterval", "0.005"),
        ("cloudMaxCourant", f"{sub_step:g}"),
        ("wallContact", contact),
    ):
        text, n = re.subn(rf"^{name}\s+\S+;", f"{name} {value};", text, flags=re.M)
        assert n == 1, name
    params.write_text(text)
    control = where / "system" / "controlDict"
    text, n = re.subn(
        r"^startFrom\s+startTime;", "startFrom latestTime;", control.read_text(), flags=re.M
    )
    assert n == 1
    control.write_text(text)
    (where / "log.fracturePICFoam").unlink()
    result = run_case(where, watchdog=120)
    assert result.ok, result.message
    utrans = FoamFile(where / time_names(where)[-1] / "kinematicCloud:UTrans")["value"]
    return float(np.asarray(utrans, dtype=float)[:, 1].sum())


def test_parcels_resting_on_the_bottom_give_the_fluid_the_same_drag_at_any_sub_step(
    tmp_path,
):
    # A parcel on the bottom wall used to only bounce (rebound, e = 1) and fall back, so its
    # mean velocity into the wall, and the part of its weight its drag handed to the fluid,
    # grew with the tracking sub-step: from one state of the laboratory slot, one step gave
    # the fluid 13 % more downward drag with one sub-step than with ten, and the slurry front
    # ran 1-1.5 % ahead. With wallContact the wall carries a parcel that touches it.
    # The state: parcels bouncing on the bottom, as they did (wallContact off).
    case = paper_case(1000)
    for key, value in (
        ("cellsX", 40),
        ("cellsY", 10),
        ("endTime", 2.0),
        ("writeInterval", 2.0),
        ("wallContact", False),
        ("cloudMaxCourant", 0.3),
    ):
        case.set(key, value)
    state = render_case(case, METHOD, tmp_path / "state")
    assert run_case(state, watchdog=300).ok
    drag = {
        (sub_step, contact): _one_step_drag_on_the_fluid(
            state, tmp_path / f"{contact}-{sub_step}", sub_step, contact
        )
        for sub_step in (0.1, 1.0)
        for contact in ("on", "off")
    }
    assert all(v < 0 for v in drag.values()), drag  # the suspension's weight, downwards
    off = drag[(1.0, "off")] / drag[(0.1, "off")]
    on = drag[(1.0, "on")] / drag[(0.1, "on")]
    # bouncing: one sub-step hands the fluid more weight (here 7 % more); resting on the
    # wall: 1.1 % less (the laboratory slot: 13 % against 1.2 %)
    assert off > 1.03, drag
    assert abs(on - 1) < 0.02, drag


def test_packing_guard_keeps_cells_near_close_packing(paper_mass):
    # The solver records each step's largest particle fraction before any cap. Without
    # the packing barrier and the capped particle stress, cells jumped to 0.96-3.4 and the
    # run hung in particle tracking; with them alone cells still sat at 1.06-1.1 for
    # seconds and peaked at 1.48 (100x25, Re 1000). The packing projection (parcels of a
    # cell past close packing + 0.02 moved into free neighbours, upwards first) keeps
    # every cell within one parcel of close packing.
    max_fraction = read_balance(paper_mass.case_dir)["maxParticleFraction"].to_numpy()
    assert max_fraction.max() > 0.55  # a bank did form
    assert np.median(max_fraction[max_fraction > 0.5]) < 0.65
    assert max_fraction.max() < 0.7


def test_the_bank_compacts_to_close_packing(paper_mass):
    # The bed used to stay loose (median 0.52 in a lab slot: the stress held it up); with
    # the stress switched on only over the packing band it is packed, but never past
    # close packing + 0.02 in the fraction the fluid sees.
    case_dir = paper_mass.case_dir
    grid = read_grid(case_dir)
    alpha = read_field(case_dir, time_names(case_dir)[-1], "alphaP", grid)
    assert metrics.bed_mask(alpha, 0.6).sum() >= 10
    assert metrics.bed_median_fraction(alpha, 0.6) >= 0.6 - 0.03
    assert alpha.max() <= 0.6 + 0.02


def test_cached_dual_averaging_equals_openfoams_dual(tmp_path):
    # cachedDual (still selectable) only caches the point volumes that dual recomputes for
    # every average: the same arithmetic, so the same fields and parcels.
    case = paper_case(1000)
    for name, value in (("endTime", 0.5), ("writeInterval", 0.5), ("cellsX", 20), ("cellsY", 5)):
        case.set(name, value)
    runs = {}
    for method in ("cachedDual", "dual"):
        case_dir = render_case(case, METHOD, tmp_path / method)
        cloud = case_dir / "constant" / "kinematicCloudProperties"
        text = cloud.read_text()
        assert "averagingMethod $particleAveraging;" in text
        cloud.write_text(
            text.replace("averagingMethod $particleAveraging;", f"averagingMethod {method};")
        )
        assert run_case(case_dir).ok
        runs[method] = case_dir
    grid = read_grid(runs["dual"])
    a = read_field(runs["cachedDual"], "0.5", "alphaP", grid)
    b = read_field(runs["dual"], "0.5", "alphaP", grid)
    assert a.max() > 0.1  # parcels are in the slot
    assert np.array_equal(a, b)
    ca, cb = read_cloud(runs["cachedDual"], "0.5"), read_cloud(runs["dual"], "0.5")
    assert len(ca.n_particle) == len(cb.n_particle) >= 100
    assert np.array_equal(ca.positions, cb.positions)


def test_a_dilute_suspension_injects_parcels_and_balances(tmp_path):
    # At C = 0.0005 at the inlet and 0.001 initially a parcel of the default basis holds
    # less than one particle; OpenFOAM's default drops such parcels, and the run used to
    # report "ok" with an empty slot.
    r = mass.run(
        METHOD,
        tmp_path,
        reynolds=1000.0,
        end_time=0.2,
        cells=(100, 25),
        inlet_concentration=0.0005,
        initial_concentration=0.001,
    )
    assert r.details["parcels"] > 100
    assert r.rel_error <= 5e-3, r.summary()
    assert r.details["injection_rel_error"] <= 5e-3
    cloud = read_cloud(r.case_dir, time_names(r.case_dir)[-1])
    assert cloud.n_particle.min() < 1, "the parcels carry fractions of a particle"
    assert r.passed


def test_cloud_in_cell_keeps_the_parcel_volume_and_basic_is_theta(tmp_path):
    # The fraction the fluid sees holds exactly the parcels' volume, and moves smoothly: in
    # the one-column settling box the written fraction of the suspension scatters far less
    # than the raw per-cell count (basic, OpenFOAM's theta), whose face-by-face jumps used to
    # make the fluid velocity spike.
    scatter = {}
    for averaging in ("cloudInCell", "basic"):
        case = settling.column_case("cic", METHOD, 1e-2, 6e-4, 0.3, 0.05, 0.5)
        case.set("particleAveraging", averaging)
        case_dir = render_case(case, METHOD, tmp_path / averaging)
        assert run_case(case_dir).ok
        grid = read_grid(case_dir)
        t = time_names(case_dir)[-1]
        alpha = read_field(case_dir, t, "alphaP", grid)[:, 0]
        volume = read_cloud(case_dir, t).particle_volume()
        assert np.sum(alpha) * grid.cell_area * grid.aperture == pytest.approx(volume, rel=1e-9)
        scatter[averaging] = float(np.std(alpha[10:30]))  # the uniform suspension's middle
    assert scatter["cloudInCell"] < 0.5 * scatter["basic"], scatter
