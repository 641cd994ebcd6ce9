"""MPI runs (numberOfSubdomains > 1, `--np`): Allrun decomposes, runs mpirun and
reconstructs; WENO5's stencils cross processor patches, so a decomposed run of the
concentration method equals the serial one to round-off (prescribed flow) or to the
pressure solver's tolerance (Darcy flow); MP-PIC keeps its proppant balance exact. Small
meshes and short times only; the speed-ups are benchmarks/parallel_speedup.py's."""

import os
import re
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from harness.case.case import paper_case
from harness.case.render import ranks, render_case
from harness.checks.verify import advection, settling
from harness.cli import main
from harness.errors import HarnessError
from harness.results.casedata import load
from harness.results.fields import read_balance
from harness.run.runner import case_ranks, run_case


def _advect(tmp_path, n, profile, np_ranks):
    with ranks(np_ranks):
        return advection.run_advection(
            tmp_path / f"np{np_ranks}", n, "WENO5", profile, advection.COURANT
        )


@pytest.mark.parametrize(
    ("cells", "np_ranks"),
    [
        (16, 2),  # 8 columns a rank: each stencil crosses at most one processor patch
        (16, 8),  # 2 columns a rank: N+2 lies two ranks away (a chain through a thin rank)
    ],
)
def test_weno5_decomposed_equals_serial_to_round_off(tmp_path, toolchain, cells, np_ranks):
    """Doubly periodic box (cyclic seams become processorCyclic patches), smooth and square
    profiles, one period: every cell of the decomposed run equals the serial run."""
    for profile in (advection.smooth_profile, advection.square_profile):
        serial = _advect(tmp_path / profile.name, cells, profile, 1)
        parallel = _advect(tmp_path / profile.name, cells, profile, np_ranks)
        log = (parallel["case_dir"] / "log.concentrationTransportFoam").read_text()
        assert f"with {np_ranks} ranks" in (parallel["case_dir"] / "log.Allrun").read_text()
        # every face has the full stencil: the serial faces plus one column for each cut
        # (a processor face counts on both sides; the x seam, cyclic serially, is a
        # processorCyclic pair here and counts twice either way)
        faces = 2 * cells * cells + 2 * cells + cells * (np_ranks - 1)
        assert f"for {faces} faces ({faces} with the full five-cell stencil" in log
        # the fields are written with 10 significant digits: round-off may flip the last
        assert np.max(np.abs(parallel["c"] - serial["c"])) <= 2e-10
        assert np.max(np.abs(serial["c"] - serial["c0"])) > 1e-4  # it did move


def test_weno5_order_check_passes_decomposed(tmp_path, toolchain):
    with ranks(2):
        result = advection.smooth_orders(tmp_path, "WENO5", (16, 32))
    assert result["order"] >= 4.5, result["rows"]
    case_dir = next(tmp_path.glob("*-N32-*/concentration"))
    assert case_ranks(case_dir, toolchain) == 2


def _slot(method, cells=(40, 10), end=0.4):
    case = paper_case(1000)
    case.set("cellsX", cells[0])
    case.set("cellsY", cells[1])
    case.set("endTime", end)
    case.set("writeInterval", end)
    return case


def _run(case, method, folder, np_ranks):
    case.set("numberOfSubdomains", np_ranks)
    case_dir = render_case(case, method, folder)
    result = run_case(case_dir, watchdog=120)
    assert result.ok, result.message + "\n".join(result.log_tail)
    return case_dir


def test_concentration_slot_on_two_ranks_matches_serial(tmp_path, toolchain):
    """The paper slot with the Darcy pressure solve: the inventory to 1e-6 and the field to
    the pressure solver's tolerance."""
    from foamlib import FoamFieldFile

    dirs = {
        n: _run(_slot("concentration"), "concentration", tmp_path / f"np{n}", n) for n in (1, 2)
    }
    b = {n: read_balance(d) for n, d in dirs.items()}
    inv1, inv2 = (float(b[n]["inventory"].iloc[-1]) for n in (1, 2))
    assert inv1 > 0
    assert abs(inv2 - inv1) <= 1e-6 * inv1
    c = {n: np.asarray(FoamFieldFile(d / "0.4" / "C").internal_field) for n, d in dirs.items()}
    assert np.max(np.abs(c[2] - c[1])) < 1e-4
    assert (dirs[2] / "processor1").is_dir() and (dirs[2] / "log.reconstructPar").is_file()


def test_mppic_slot_on_two_ranks_keeps_the_balance(tmp_path, toolchain):
    """Parcels cross the processor patch without loss or duplication: the solver's balance
    (in slot + escaped - injected) stays at round-off, the injection is the serial run's,
    and the balance file records the busiest rank's parcels."""
    dirs = {n: _run(_slot("mppic"), "mppic", tmp_path / f"np{n}", n) for n in (1, 2)}
    b = {n: read_balance(d) for n, d in dirs.items()}
    injected = float(b[2]["massInjected"].iloc[-1])
    assert injected > 0
    assert abs(injected - float(b[1]["massInjected"].iloc[-1])) <= 1e-9 * injected
    assert float(b[2]["balanceError"].abs().max()) <= 1e-10 * injected
    last = b[2].iloc[-1]
    assert last["nParcels"] > 100
    # both ranks hold parcels by the end: the interleaved strips share the inlet's
    assert last["nParcels"] / 2 <= last["maxParcelsPerRank"] < last["nParcels"]
    serial = b[1].iloc[-1]
    assert serial["maxParcelsPerRank"] == serial["nParcels"]
    # the run's summary figure: the busiest rank over the mean, between 1 and 2
    data = load(dirs[2])
    assert data.ranks == 2
    imbalance = data.parcel_imbalance
    assert imbalance is not None
    assert 1 <= imbalance["mean"] <= imbalance["max"] <= 2
    assert imbalance["mean"] < 2
    # weighted by the parcels: the busiest rank's parcel-steps over the mean rank's
    held = b[2][b[2]["nParcels"] > 0]
    by_hand = 2 * held["maxParcelsPerRank"].sum() / held["nParcels"].sum()
    assert imbalance["weighted"] == pytest.approx(by_hand, rel=1e-12)
    assert 1 <= imbalance["weighted"] <= imbalance["max"]
    assert load(dirs[1]).parcel_imbalance is None


def test_np_on_the_command_line(tmp_path, toolchain, capsys):
    out = tmp_path / "render"
    assert main(["render", "--re", "100", "--np", "2", "--out", str(out)]) == 0
    for method in ("concentration", "mppic"):
        text = (out / method / "constant" / "caseParameters").read_text()
        assert re.search(r"^numberOfSubdomains\s+2;", text, re.M)
        assert case_ranks(out / method, toolchain) == 2
    # a case narrower than N columns: one rank per column
    narrow = tmp_path / "narrow"
    args = ["render", "--re", "100", "--np", "8", "--cells", "4", "4", "--out", str(narrow)]
    capsys.readouterr()
    assert main([*args, "--method", "concentration"]) == 0
    text = (narrow / "concentration" / "constant" / "caseParameters").read_text()
    assert re.search(r"^numberOfSubdomains\s+4;", text, re.M)
    # and says so, once per command
    err = capsys.readouterr().err
    assert err.count("8 ranks asked for, but the slot of case 'paper-re100' has 4 columns") == 1
    assert "it runs on 4 ranks" in err
    # so does a check, whose case the command line never sees: MP-PIC's settling column
    # is one cell wide
    notes: list[str] = []
    column = settling.column_case("column", "mppic", 1e-3, 6e-4, 0.1, 0.1, 0.5)
    with ranks(2, notes.append):
        render_case(column, "mppic", tmp_path / "column")
    assert notes == [
        "2 ranks asked for, but the slot of case 'column' has 1 column (cellsX) and each "
        "rank takes whole columns: it runs on 1 rank"
    ]
    # from Python (harness.simulate(ranks=...)), a warning
    with ranks(2), pytest.warns(UserWarning, match="'column' has 1 column .* runs on 1 rank"):
        render_case(column, "mppic", tmp_path / "column-py")


def test_bad_rank_counts_are_refused_by_name(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        main(["render", "--re", "100", "--np", "0", "--out", str(tmp_path / "a")])
    assert stop.value.code == 2
    assert "--np: must be a whole number from 1 to 1024, got 0" in capsys.readouterr().err
    case = paper_case(100)
    case.set("numberOfSubdomains", 101)
    too_many = r"'numberOfSubdomains' = 101 must be at most cellsX = 100 \("
    with pytest.raises(HarnessError, match=too_many):
        case.validate()
    assert main(["run", "--case-dir", str(tmp_path), "--np", "2"]) != 0
    assert "--np" in capsys.readouterr().err


def _ranks_of(case_dir):
    """PIDs of the solver ranks running in case_dir (their cwd)."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().split(b"\0")
            cwd = (proc / "cwd").resolve()
        except OSError:
            continue
        if b"-parallel" in cmd and cwd == case_dir.resolve() and b"mpirun" not in cmd[0]:
            found.append(int(proc.name))
    return found


def test_a_dead_rank_fails_the_run_and_leaves_no_rank_behind(tmp_path, toolchain):
    case = _slot("concentration", cells=(40, 10), end=200.0)
    case.set("writeInterval", 100.0)
    case.set("numberOfSubdomains", 2)
    case_dir = render_case(case, "concentration", tmp_path / "dead")
    outcome = {}
    runner = threading.Thread(target=lambda: outcome.update(r=run_case(case_dir, watchdog=60)))
    runner.start()
    # A rank that dies in its time loop (a rank killed while MPI starts can leave mpirun
    # waiting on PMIx, "PMIX ERROR: UNREACHABLE", one start in about eight on a loaded
    # machine: the watchdog ends that run as hung)
    log = case_dir / "log.concentrationTransportFoam"
    deadline = time.monotonic() + 60
    pids = []

    def in_time_loop():
        return log.is_file() and log.read_text().count("\nTime = ") >= 2

    while time.monotonic() < deadline and (len(pids) < 2 or not in_time_loop()):
        time.sleep(0.05)
        pids = _ranks_of(case_dir)
    assert len(pids) == 2 and in_time_loop(), "both ranks should be running their time loop"
    os.kill(max(pids), signal.SIGKILL)
    runner.join(timeout=60)
    result = outcome["r"]
    assert result.status == "failed", result
    assert result.message.startswith("concentrationTransportFoam failed"), result.message
    assert any("signal 9" in line or "Killed" in line for line in result.log_tail), result.log_tail
    time.sleep(0.5)
    assert _ranks_of(case_dir) == []


def _closed_box(folder, cells, concentration, steps, dt, n_ranks):
    """The paper slot closed (no inlet, no outlet) on cells = (nx, ny), initial suspension
    `concentration` and no injection, `steps` steps of dt on n_ranks ranks: rendered, not
    run."""
    case = paper_case(100)
    case.closed = True
    for name, value in (
        ("cellsX", cells[0]),
        ("cellsY", cells[1]),
        ("initialConcentration", concentration),
        ("inletConcentration", 0.0),
        ("deltaT", dt),
        ("endTime", steps * dt),
        ("writeInterval", steps * dt),
        ("numberOfSubdomains", n_ranks),
    ):
        case.set(name, value)
    return case, render_case(case, "mppic", folder)


def test_mppic_averaging_crosses_processor_patches(tmp_path, toolchain):
    """The same initial parcels (written positions, no injection) on one rank and on two
    ranks of one-column strips (every cell beside a processor patch): the particle fraction
    after two steps is the same to the written digits, so the cloud-in-cell weights that
    cross a processor face reach the cell across (folded back, as before the halo, the
    cells beside the cut differed by 8e-3)."""
    from foamlib import FoamFieldFile

    fields = {}
    for n in (1, 2):
        _, case_dir = _closed_box(tmp_path / f"np{n}", (20, 10), 0.3, 2, 0.002, n)
        result = run_case(case_dir, watchdog=60)
        assert result.ok, result.message + "\n".join(result.log_tail)
        fields[n] = np.asarray(FoamFieldFile(case_dir / "0.004" / "alphaP").internal_field)
    log = (tmp_path / "np2" / "log.fracturePICFoam").read_text()
    assert "halo cells across processor patches: 200" in log  # 20 strips of one column
    assert fields[1].max() > 0.3
    assert np.max(np.abs(fields[2] - fields[1])) <= 2e-10


def _write_weights(case_dir, left, right):
    """0/w on the paper mesh (100 x 25): `left` in the left half, `right` in the right."""
    weights = " ".join(str(left if ix < 50 else right) for _ in range(25) for ix in range(100))
    (case_dir / "0" / "w").write_text(
        "FoamFile { version 2.0; format ascii; class volScalarField; object w; }\n"
        "dimensions [0 0 0 0 0 0 0];\n"
        f"internalField nonuniform List<scalar> 2500({weights});\n"
        'boundaryField { ".*" { type zeroGradient; } frontAndBack { type empty; } }\n'
    )


def _paper_on(cells, end):
    case = paper_case(1000)
    for key, value in (("cellsX", cells[0]), ("cellsY", cells[1]), ("endTime", end)):
        case.set(key, value)
    case.set("writeInterval", end)
    return case


def test_the_expected_parcel_load_follows_the_injection():
    """harness/case/decomposition.py: the paper case injects R = U h w C / V_parcel parcels
    a second through the left wall; over a run of T they average R T / 2 in the slot,
    spread from the wall over half the slurry's travel U T / 2, so a cell beside the wall
    holds R T / 2 / (U T / 2) x dx / cellsY of them (x rebalanceParcelWeight); an initial
    suspension loads every cell alike and lowers that share; inlets on the bottom wall
    have no model."""
    from dataclasses import replace

    from harness.case.decomposition import expected_load

    case = _paper_on((200, 50), 2.0)
    v = case.value
    cell = v("length") / 200 * v("height") / 50 * v("aperture")
    rate = v("inletVelocity") * v("height") * v("aperture") * v("inletConcentration")
    rate /= v("inletConcentration") * cell / v("parcelsPerCell")
    length = v("inletVelocity") * 2.0 / 2
    held = rate * 2.0 / 2 / length * (v("length") / 200) / 50
    tail = 1 - np.exp(-v("length") / length)  # the exponential's share inside the slot
    load = expected_load(case)
    assert load.wall == "left"
    assert load.length == pytest.approx(length, rel=1e-12)
    assert load.peak == pytest.approx(held / tail, rel=1e-9)
    assert 9 < load.peak < 11  # the measured run: 460 parcels in a column of 50 beside the wall
    case.set("rebalanceParcelWeight", 2.0)
    assert expected_load(case).peak == pytest.approx(2 * held / tail, rel=1e-9)
    case.set("rebalanceParcelWeight", 1.0)
    case.set("initialConcentration", 0.1)  # half the inlet's: 5 parcels a cell everywhere
    assert expected_load(case).peak == pytest.approx(held / tail / 6, rel=1e-9)
    # a port on the bottom wall: no model; on the right wall: mirrored
    from harness.case.case import load_case

    two_port = load_case("two-port-slot")
    assert expected_load(two_port).wall == "left"
    two_port.ports = [replace(p, wall="bottom") if p.inlet else p for p in two_port.ports]
    assert expected_load(two_port) is None


def _cell_ranks(case_dir, toolchain):
    from foamlib import FoamFieldFile

    for args in (["blockMesh"], ["decomposePar", "-force", "-cellDist"]):
        out = toolchain.run(args, cwd=case_dir)
        assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    field = FoamFieldFile(case_dir / "0" / "cellDist").internal_field
    return np.asarray(field, dtype=int)


def test_slot_strips_grade_by_the_expected_load(tmp_path, toolchain):
    """With expectedLoad, slotStrips cuts strips of equal weight 1 + peak exp(-x/length):
    the 10 strips of MP-PIC's 2 ranks (5 a rank) are narrow at the inlet and wide at the
    outlet, each holding a tenth of the weight to one column's, dealt out in turn; a
    weightField supersedes the expected load; from the right wall the strips mirror."""
    case = _paper_on((100, 25), 4.0)
    case.set("numberOfSubdomains", 2)
    case_dir = render_case(case, "mppic", tmp_path / "graded")
    text = (case_dir / "system" / "decomposeParDict").read_text()
    peak = float(re.search(r"peak\s+([0-9.e+-]+);", text)[1])
    length = float(re.search(r"length\s+([0-9.e+-]+);", text)[1])
    rank = _cell_ranks(case_dir, toolchain).reshape(25, 100)
    assert (rank == rank[0]).all()  # whole columns
    columns = rank[0]
    cuts = np.flatnonzero(np.diff(columns)) + 1
    widths = np.diff(np.concatenate(([0], cuts, [100])))
    assert len(widths) == 10, widths
    assert (np.diff(widths) >= 0).all() and widths[-1] >= 4 * widths[0], widths
    graded = widths
    assert list(columns[np.concatenate(([0], cuts))]) == [0, 1] * 5
    x = (np.arange(100) + 0.5) / 100
    weight = 1 + peak * np.exp(-(x - x[0]) / length)
    strip = np.repeat(np.arange(10), widths)
    per_strip = np.bincount(strip, weights=weight)
    assert np.abs(per_strip - weight.sum() / 10).max() <= weight.max()
    # a measured load (a weightField, as rebalanceParDict's parcelLoad) supersedes the
    # expected one: equal weights give equal strips
    (case_dir / "0").mkdir(exist_ok=True)
    _write_weights(case_dir, left=1, right=1)
    with open(case_dir / "system" / "decomposeParDict", "a") as fh:
        fh.write("weightField w;\n")
    columns = _cell_ranks(case_dir, toolchain).reshape(25, 100)[0]
    widths = np.diff(np.concatenate(([0], np.flatnonzero(np.diff(columns)) + 1, [100])))
    assert list(widths) == [10] * 10, widths
    # parcels entering through the right wall: the same strips, mirrored
    path = case_dir / "system" / "decomposeParDict"
    text = path.read_text().replace("weightField w;\n", "")
    path.write_text(re.sub(r"wall\s+left;", "wall right;", text))
    columns = _cell_ranks(case_dir, toolchain).reshape(25, 100)[0]
    mirrored = np.diff(np.concatenate(([0], np.flatnonzero(np.diff(columns)) + 1, [100])))
    assert list(mirrored) == list(graded[::-1]), (mirrored, graded)


@pytest.mark.parametrize(
    ("n_ranks", "strips", "graded", "within"),
    [(3, 10, False, 1.03), (4, 10, False, 1.03), (6, 5, True, 1.03), (32, 1, True, None)],
)
def test_slot_strips_give_every_rank_its_share(
    tmp_path, toolchain, n_ranks, strips, graded, within
):
    """Each rank ends with its share of the slot's weight to about one column's, whatever
    the rounding of the strips' widths: cut at equal weights and dealt out in turn, the
    strips gave 30, 40 and 30 of 100 equal columns to 3 ranks of 10 strips, 20 and 30 to
    4, 1.24x the mean weight to the busiest of 6 graded ranks, and no column at all to 2
    of 32 graded ranks (there a cell beside the wall alone outweighs 1.7 shares, so only
    the one-column bound holds)."""
    case = _paper_on((100, 25), 4.0)
    case.set("numberOfSubdomains", n_ranks)
    case_dir = render_case(case, "mppic", tmp_path / "strips")
    path = case_dir / "system" / "decomposeParDict"
    text = re.sub(r"stripsPerRank\s+\d+;", f"stripsPerRank {strips};", path.read_text())
    if graded:
        text = re.sub(r"peak\s+[0-9.e+-]+;", "peak 10;", text)
        text = re.sub(r"length\s+[0-9.e+-]+;", "length 0.1;", text)
    else:
        text = re.sub(r"expectedLoad\s*\{[^}]*\}", "", text)
    path.write_text(text)
    columns = _cell_ranks(case_dir, toolchain).reshape(25, 100)[0]
    x = (np.arange(100) + 0.5) / 100
    weight = 1 + 10 * np.exp(-(x - x[0]) / 0.1) if graded else np.ones(100)
    per_rank = np.bincount(columns, weights=weight, minlength=n_ranks)
    share = weight.sum() / n_ranks
    assert (per_rank > 0).all(), per_rank
    assert np.abs(per_rank - share).max() <= weight.max(), (per_rank, share)
    if within is not None:
        assert per_rank.max() / share < within
    # still n_ranks x strips strips, dealt out in turn
    starts = np.concatenate(([0], np.flatnonzero(np.diff(columns)) + 1))
    assert len(starts) == n_ranks * strips
    assert list(columns[starts]) == list(range(n_ranks)) * strips


def test_slot_strips_refuse_a_bad_expected_load(tmp_path, toolchain):
    """A wall other than left or right, or a length <= 0: decomposePar stops naming it."""
    case = paper_case(1000)
    case.set("numberOfSubdomains", 2)
    for name, edit, words in (
        ("wall", ("wall        left;", "wall        top;"), "wall must be left or right, got top"),
        ("length", (r"length\s+[0-9.e+-]+;", "length 0;"), "length > 0 [m], got peak"),
    ):
        case_dir = render_case(case, "mppic", tmp_path / name)
        path = case_dir / "system" / "decomposeParDict"
        path.write_text(re.sub(edit[0], edit[1], path.read_text()))
        assert toolchain.run(["blockMesh"], cwd=case_dir).returncode == 0
        out = toolchain.run(["decomposePar", "-force"], cwd=case_dir)
        assert out.returncode != 0
        assert words in out.stdout + out.stderr, (out.stdout + out.stderr)[-1500:]


def test_slot_strips_follow_a_weight_field(tmp_path, toolchain):
    """decomposePar's weightField reaches slotStrips: cells of weight 3 in the left half and
    1 in the right put the cut of two strips at a third of the slot (33 of 100 columns)."""
    case = paper_case(1000)
    case.set("numberOfSubdomains", 2)
    case_dir = render_case(case, "concentration", tmp_path / "weighted")
    (case_dir / "0").mkdir()
    _write_weights(case_dir, left=3, right=1)
    with open(case_dir / "system" / "decomposeParDict", "a") as fh:
        fh.write("weightField w;\n")
    for args in (["blockMesh"], ["decomposePar", "-force"]):
        out = toolchain.run(args, cwd=case_dir)
        assert out.returncode == 0, out.stdout[-2000:]
    assert re.findall(r"Number of cells = (\d+)", out.stdout) == ["825", "1675"]


def test_slot_strips_refuse_a_negative_weight(tmp_path, toolchain):
    """A weightField below 0 would pull the cut across the heavy columns: slotStrips stops
    with the count of such cells and the lowest value."""
    case = paper_case(1000)
    case.set("numberOfSubdomains", 2)
    case_dir = render_case(case, "concentration", tmp_path / "negative")
    (case_dir / "0").mkdir()
    _write_weights(case_dir, left=3, right=-1)
    with open(case_dir / "system" / "decomposeParDict", "a") as fh:
        fh.write("weightField w;\n")
    for args in (["blockMesh"], ["decomposePar", "-force"]):
        out = toolchain.run(args, cwd=case_dir)
    assert out.returncode != 0
    assert "has 1250 cells below 0 or not a number (lowest -1)" in out.stdout + out.stderr


def _packed_columns(tmp_path, n_ranks):
    """A closed 20 x 2 box at C 0.5 whose even columns are made to hold 0.8 and odd ones
    0.2 (60 % of an odd column's parcels moved one column left in the written positions),
    run one step; returns the case folder. On two ranks of one-column strips every side
    neighbour of a packed column is across a processor patch."""
    case, case_dir = _closed_box(tmp_path / f"np{n_ranks}", (20, 2), 0.5, 1, 0.001, n_ranks)
    positions = case_dir / "constant" / "kinematicCloudPositions0"
    text = positions.read_text()
    dx = case.parameters["length"] / 20
    rng = np.random.default_rng(7)

    def shift(match):
        x, y, z = (float(v) for v in match.groups())
        if int(x // dx) % 2 == 1 and rng.uniform() < 0.6:
            x -= dx
        return f"({x!r} {y!r} {z!r})"

    positions.write_text(
        re.sub(r"^\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)$", shift, text, flags=re.M)
    )
    result = run_case(case_dir, watchdog=60)
    assert result.ok, result.message + "\n".join(result.log_tail)
    return case_dir


def _log(case_dir):
    return (case_dir / "log.fracturePICFoam").read_text()


def _projection_lines(case_dir):
    log = _log(case_dir)
    return [
        (int(m[1]), float(m[3]), float(m[4]))
        for m in re.finditer(
            r"Packing projection: (\d+) parcels moved in (\d+) sweeps, largest particle "
            r"fraction ([0-9.e+-]+) -> ([0-9.e+-]+)",
            log,
        )
    ]


def test_packing_projection_crosses_processor_patches(tmp_path, toolchain):
    """Packed columns whose only room is across a processor face: on two ranks the
    projection hands their excess across, as the serial run hands it to its side
    neighbours, so no cell stays past close packing + tolerance and no parcel is lost or
    duplicated (before, the moves skipped processor faces and cells stayed at 0.8)."""
    limit = 0.6 + 0.02  # closePacking + packingProjectionTolerance (the defaults)
    runs = {n: _packed_columns(tmp_path, n) for n in (1, 2)}
    lines = {n: _projection_lines(d) for n, d in runs.items()}
    for n in (1, 2):
        assert lines[n], f"no projection on {n} rank(s)"
        _, before, after = lines[n][0]
        assert before > 0.75, (n, before)
        assert after <= limit + 1e-9, (n, after)
    # about the same number of parcels moved either way (a packed column's excess), on two
    # ranks all of them across the cut
    assert abs(lines[2][0][0] - lines[1][0][0]) <= 0.15 * lines[1][0][0], lines
    crossed = re.search(r"\((\d+) of them across processor faces\)", _log(runs[2]))
    assert crossed and int(crossed[1]) == lines[2][0][0], crossed
    assert "across processor faces" not in _log(runs[1])
    balances = {n: read_balance(d) for n, d in runs.items()}
    for column in ("nParcels", "massInSlot"):
        assert balances[2][column].iloc[-1] == pytest.approx(
            balances[1][column].iloc[-1], rel=1e-12
        ), column


def test_redistribute_par_resplits_strips_by_a_weight_field(tmp_path, toolchain):
    """slotStrips is parallel-aware: a case decomposed into two equal strips (1250 cells
    each) and then given a weightField of 3 in the left half and 1 in the right is
    re-split by `redistributePar -parallel` as decomposePar would split it (825 / 1675),
    and the redistributed fields still hold every cell once."""
    case = paper_case(1000)
    case.set("numberOfSubdomains", 2)
    case_dir = render_case(case, "concentration", tmp_path / "redistribute")
    for args in (["blockMesh"], ["sh", "-c", "rm -rf 0 && cp -r 0.orig 0"]):
        assert toolchain.run(args, cwd=case_dir).returncode == 0
    _write_weights(case_dir, left=3, right=1)
    out = toolchain.run(["decomposePar", "-force"], cwd=case_dir)
    assert re.findall(r"Number of cells = (\d+)", out.stdout) == ["1250", "1250"]
    with open(case_dir / "system" / "decomposeParDict", "a") as fh:
        fh.write("weightField w;\n")
    out = toolchain.run(
        ["mpirun", "-np", "2", "redistributePar", "-parallel", "-overwrite"], cwd=case_dir
    )
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    assert "which does\nnot synchronise" not in out.stdout  # parallel-aware: no warning
    from foamlib import FoamFieldFile

    cells, weight = [], []
    for rank in (0, 1):
        processor = case_dir / f"processor{rank}"
        owner = (processor / "constant" / "polyMesh" / "owner").read_text()
        n = int(re.search(r"nCells:\s*(\d+)", owner)[1])
        field = np.asarray(FoamFieldFile(processor / "0" / "w").internal_field, dtype=float)
        cells.append(n)
        weight.append(float(field.sum()) if field.ndim else float(field) * n)
    assert cells == [825, 1675]
    # equal weights either side to one column (25 cells of weight 3), and the slot's total
    # weight unchanged (each cell once)
    assert sum(weight) == pytest.approx(3 * 1250 + 1250)
    assert abs(weight[0] - weight[1]) <= 75


def _one_strip_a_rank(case_dir):
    """One strip a rank of equal cells: the parcels enter on rank 0's side and the load
    drifts."""
    path = case_dir / "system" / "decomposeParDict"
    text = re.sub(r"stripsPerRank\s+\d+;", "stripsPerRank   1;", path.read_text())
    path.write_text(re.sub(r"\n\s*expectedLoad\s*\{[^}]*\}", "", text))


def _cells_per_rank(log):
    return [int(n) for n in re.findall(r"Number of cells = (\d+)", log.read_text())]


def test_a_drifting_parcel_load_is_re_split_and_the_run_goes_on(tmp_path, toolchain, capsys):
    """The solver stops at a written time once the load imbalance of the last write
    interval passes rebalanceImbalance; Allrun reconstructs, decomposes again with the
    cells weighted by their parcels and goes on from there, into the same log. Against the
    same case with rebalancing off (rebalanceImbalance = the rank count): the same parcels
    injected and held (to the injection's random rounding), the balance joined across the
    re-splits and closed at the written digits,
    every written time reconstructed on the original mesh, the interval after the re-split
    more even than the one that stopped the run, and the summary says where."""
    from foamlib import FoamFieldFile

    from harness.results.fields import read_parcel_load

    dirs = {}
    for name, threshold in (("rebalanced", 1.15), ("kept", 2.0)):
        case = paper_case(1000)
        for key, value in (
            ("cellsX", 50),  # 2 cm columns: half the paper mesh's cells and parcels
            ("endTime", 1.0),
            ("writeInterval", 0.25),
            ("numberOfSubdomains", 2),
            ("rebalanceImbalance", threshold),
        ):
            case.set(key, value)
        dirs[name] = render_case(case, "mppic", tmp_path / name)
        _one_strip_a_rank(dirs[name])
    kept = run_case(dirs["kept"], watchdog=120)
    assert kept.ok, kept.message + "\n".join(kept.log_tail)
    assert main(["run", "--case-dir", str(dirs["rebalanced"]), "--quiet"]) == 0
    summary = capsys.readouterr().out
    case_dir = dirs["rebalanced"]

    load_rows = read_parcel_load(case_dir)
    stops = load_rows[load_rows["rebalance"] > 0]
    assert len(stops) >= 1, load_rows
    first = stops.index[0]
    assert load_rows["loadImbalance"][first] > 1.15
    assert load_rows["loadImbalance"][first + 1] < load_rows["loadImbalance"][first], load_rows
    never = read_parcel_load(dirs["kept"])
    assert (never["rebalance"] == 0).all() and never["loadImbalance"].max() > 1.15
    at = ", ".join(f"{t:g}" for t in stops["time"])
    assert f"re-split by load at {at} s" in summary, summary
    # the re-split moved cells to the rank without the inlet, each cell once
    assert _cells_per_rank(case_dir / "log.decomposePar") == [625, 625]
    resplit = _cells_per_rank(case_dir / "log.decomposePar.1")
    assert sum(resplit) == 1250 and resplit[0] < 625, resplit
    log = (case_dir / "log.fracturePICFoam").read_text()
    assert log.count("Starting time loop") == len(stops) + 1
    seeds = re.findall(r"Random seed of the cloud: (\d+)", log)
    assert len(set(seeds)) == len(seeds), seeds  # each part draws its own numbers
    assert not (case_dir / "rebalanceRequest").exists()
    # the going-on runs' startFrom latestTime is gone with them: a rerun starts from 0/
    assert not (case_dir / "system" / "continuation").exists()

    b, k = read_balance(case_dir), read_balance(dirs["kept"])
    assert np.allclose(np.diff(b["time"]), 5e-3) and b["time"].iloc[-1] == pytest.approx(1.0)
    # the same injection rate (a part that goes on draws its own random rounding of a
    # step's fractional parcel: 12.5 a step here), and no parcel lost at a re-split: the
    # balance closes at the written digits
    for column in ("massInjected", "nParcels"):
        assert b[column].iloc[-1] == pytest.approx(k[column].iloc[-1], rel=0.01), column
    # (d, nParticle and rho are read back with their 10 written digits: a parcel is 2e-4
    # of the mass here)
    injected = float(b["massInjected"].iloc[-1])
    assert injected > 0 and b["balanceError"].abs().max() <= 1e-9 * injected
    # every written time in the serial case, on blockMesh's cell order
    owner = "constant/polyMesh/owner"
    assert (case_dir / owner).read_bytes() == (dirs["kept"] / owner).read_bytes()
    for t in ("0.25", "0.5", "0.75", "1"):
        alpha = np.asarray(FoamFieldFile(case_dir / t / "alphaP").internal_field, dtype=float)
        assert alpha.shape == (1250,), t
    kept_alpha = np.asarray(FoamFieldFile(dirs["kept"] / "1" / "alphaP").internal_field)
    alpha = np.asarray(FoamFieldFile(case_dir / "1" / "alphaP").internal_field)
    # another sample of the same injection, on the same cells: the bank in the same place
    assert np.abs(alpha - kept_alpha).sum() <= 0.1 * np.abs(kept_alpha).sum()


def test_the_balance_files_of_a_run_that_went_on_are_joined(tmp_path):
    """A run that went on from written times (a re-split) starts a balance file at each:
    they are read as one series in time order, each up to the next one's start (its later
    rows were superseded), and files whose columns differ are refused by name."""
    folder = tmp_path / "postProcessing" / "proppantBalance"
    header = "# units\n# time massInSlot nParcels\n"
    rows = {
        "0": [(0.1, 1.0, 10), (0.2, 2.0, 20), (0.3, 3.0, 30)],  # 0.3: superseded by 0.2/
        "0.2": [(0.3, 3.5, 35), (0.4, 4.0, 40)],
        "0.4": [],  # stopped before its first row
    }
    for start, lines in rows.items():
        (folder / start).mkdir(parents=True)
        body = "".join(f"{t} {m} {n}\n" for t, m, n in lines)
        (folder / start / "proppantBalance.dat").write_text(header + body)
    b = read_balance(tmp_path)
    assert b["time"].tolist() == [0.1, 0.2, 0.3, 0.4]
    assert b["massInSlot"].tolist() == [1.0, 2.0, 3.5, 4.0]
    (folder / "0.4" / "proppantBalance.dat").write_text("# units\n# time massInSlot\n")
    with pytest.raises(HarnessError, match=r"0\.4/proppantBalance\.dat: columns"):
        read_balance(tmp_path)


SHUT_IN_AT_A_WRITE = """
[parameters]
cellsX = 50
endTime = 1.6
writeInterval = 0.75
numberOfSubdomains = 2
rebalanceImbalance = 1.01

[[ports]]
name = "lower"
wall = "left"
kind = "inlet"
start = 0.03
end = 0.08
flow = 1.5e-4

[[ports]]
name = "outlet"
wall = "right"
kind = "outlet"
start = 0.2
end = 0.25

[[stages]]
name = "slurry"
start = 0.0
concentration = 0.1

[[stages]]
name = "shut-in"
start = 1.5
rate = 0.0
"""


def test_a_re_split_on_a_schedule_step_goes_on(tmp_path, toolchain):
    """Re-split at 1.5 s, where the shut-in starts: the run wrote that time at
    1.49999999999999 s (300 steps of 5 ms), on the flowing side of the step, and goes on
    at 1.5 s, where the port is shut. The start-up check of the injection rates compares
    the port's rate with its boundary condition evaluated at that time (it read the
    written value of the flowing side and stopped the run: 0 m^3/s injected against
    1e-10 m^3/s carried)."""
    from foamlib import FoamFile

    from harness.case.case import load_case

    path = tmp_path / "shut-in.toml"
    path.write_text(SHUT_IN_AT_A_WRITE)
    case_dir = render_case(load_case(path), "mppic", tmp_path / "run")
    result = run_case(case_dir, watchdog=120)
    assert result.ok, result.message + "\n".join(result.log_tail)
    data = load(case_dir)
    assert 1.5 in data.parcel_imbalance["rebalanced_at"], data.parcel_imbalance
    written = FoamFile(case_dir / "1.5" / "uniform" / "time")["value"]
    assert written < 1.5  # the premise: the written time lies before the step
    b = data.balance
    injected = float(b["massInjected"].iloc[-1])
    assert injected > 0 and abs(float(b["balanceError"].iloc[-1])) <= 1e-9 * injected
    # nothing injected after the shut-in
    after = b[b["time"] > 1.5 + 1e-9]
    assert (after["massInjected"] == b["massInjected"][b["time"] <= 1.5].iloc[-1]).all()
